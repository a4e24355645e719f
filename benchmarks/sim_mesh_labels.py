"""Mesh grasps labelled by the kernel and simulated in Drake: do the labels' forces hold?

Objects: the convex hulls of pybullet's ``duck.obj`` (scaled ×0.05: about 8 cm) and
``bunny.obj`` (×0.04: about 8 cm), each a free 50 g rigid body under gravity (−z). The kernel
and Drake then see the *same* surface: Drake's point contact treats a mesh as its convex hull
and its rigid-hydroelastic contact uses the mesh's own surface, so simulating a non-convex
mesh would compare the kernel's patches on one surface with the simulation's on another; the
hull removes that difference (the kernel's mesh path is labelled on the same hull).

Candidates: ``sample_antipodal`` (two 1 cm ball fingertips, μ = 0.8); the kernel's patches at
a 1 mm indentation. For each candidate and each contact model, ``squeeze_forces`` gives the
least squeeze that holds the weight, per finger. Each candidate is simulated
(``softgrasp_rs.sim.simulate_grasp``, hydroelastic, 0.6 s) with each finger pushing its
predicted share × 1.15 (the label says: holds) and × 0.85 (the label says: does not). Finger
0 is a gripper's fixed jaw (``jaw_stiffness`` 10⁴ N/m): two collinear force-controlled
fingers alone have no stiffness along their common axis. Where a model finds no holding force
(``None``: two point contacts cannot resist the spin about the grasp line), its label is "no
squeeze holds" and the candidate is simulated at the soft finger's force × 1.15 instead.

One hydroelastic modulus for the whole study, calibrated on the first candidate so that
Drake's patch at the soft finger's force has the kernel's patch area.

Writes ``benchmarks/results/sim_mesh_labels.{json,md}`` and a figure of the disagreements,
``sim_mesh_labels.png``. Run: ``python benchmarks/sim_mesh_labels.py [--n 100]``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import Any

import numpy as np
import pybullet_data
import trimesh
from sim_common import provenance  # benchmarks/, on sys.path when run as a script

import softgrasp_rs as sg
from softgrasp_rs import sim

MU = 0.8
DEPTH = 1e-3  # m
MASS = 0.05  # kg
TIP_RADIUS = 0.01  # m
FACTORS = (1.15, 0.85)
OBJECTS = (("duck.obj", 0.05), ("bunny.obj", 0.04))
JAW = 1e4  # N/m


def hull(name: str, scale: float) -> sg.Object:
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), name), force="mesh")
    return sg.Object.convex_hull(np.asarray(mesh.vertices, dtype=np.float64) * scale)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100, help="candidates per object")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    ap.add_argument(
        "--figure-only", action="store_true", help="redraw the figure from the results file"
    )
    args = ap.parse_args()
    if args.figure_only:
        with open(os.path.join(args.out, "sim_mesh_labels.json"), encoding="utf-8") as fh:
            figure(json.load(fh), os.path.join(args.out, "sim_mesh_labels.png"))
        return
    models = list(sg.GRASP_CONTACT_MODELS)  # a model the kernel gains gets its rows
    tip = sg.Fingertip.ball(TIP_RADIUS)
    t_start = time.perf_counter()
    out: dict[str, Any] = {
        "provenance": provenance(
            f"python benchmarks/sim_mesh_labels.py --n {args.n}",
            {
                "mu": MU,
                "depth_m": DEPTH,
                "mass_kg": MASS,
                "tip_radius_m": TIP_RADIUS,
                "factors": FACTORS,
                "jaw_stiffness_N_m": JAW,
                "duration_s": 0.6,
                "time_step_s": 1e-3,
                "objects": OBJECTS,
                "n_per_object": args.n,
            },
        ),
        "objects": [],
        "grasps": [],
    }
    modulus = None
    for name, scale in OBJECTS:
        obj = hull(name, scale)
        poses = sg.sample_antipodal(obj, args.n, mu=1.0, seed=0)
        out["objects"].append({"name": name, "scale": scale, "candidates": len(poses)})
        for k, pose in enumerate(poses):
            try:
                forces = {
                    m: sg.squeeze_forces(obj, tip, pose, DEPTH, MU, weight=MASS * 9.81, model=m)
                    for m in models
                }
                area = sg.contact_patch(obj, tip, pose[0], DEPTH).area
            except ValueError as exc:  # a candidate the kernel cannot evaluate
                out["grasps"].append({"object": name, "index": k, "error": str(exc)})
                continue
            soft = forces.get("soft_finger")
            if modulus is None and soft is not None:
                cal = sim.calibrate_modulus(obj, tip, pose[0], soft.per_finger[0], area=area)
                modulus = cal.modulus
                out["calibration"] = {
                    "object": name, "index": k, "force_N": float(soft.per_finger[0]),
                    "kernel_area_m2": area, "modulus_Pa": modulus, "error": cal.error,
                }  # fmt: skip
                print(f"modulus {modulus:.4g} Pa (calibration error {cal.error:+.1e})")
            rec: dict[str, Any] = {"object": name, "index": k, "pose": pose.tolist(), "labels": {}}
            for m in models:
                fm = forces[m]
                runs = []
                if fm is None:
                    plan = [] if soft is None else [(1.15, soft.per_finger * 1.15, "soft_finger")]
                else:
                    plan = [(f, fm.per_finger * f, m) for f in FACTORS]
                for factor, push, basis in plan:
                    try:
                        res = sim.simulate_grasp(
                            obj, tip, pose, push, MU, mass=MASS, duration=0.6, modulus=modulus,
                            jaw_stiffness=JAW,
                        )  # fmt: skip
                        verdict, drift, secs = res.verdict, res.drift, res.wall_time
                    except ValueError as exc:
                        verdict, drift, secs = f"error: {exc}", float("nan"), 0.0
                    runs.append({
                        "factor": factor, "force_basis": basis, "push_N": push.tolist(),
                        "verdict": verdict, "drift_m": drift, "seconds": secs,
                    })  # fmt: skip
                rec["labels"][m] = {
                    "per_finger_N": None if fm is None else fm.per_finger.tolist(),
                    "runs": runs,
                }
            out["grasps"].append(rec)
            print(
                f"{name} {k}: "
                + "; ".join(
                    f"{m} " + ",".join(f"{r['factor']}:{r['verdict'][:1]}" for r in v["runs"])
                    for m, v in rec["labels"].items()
                ),
                flush=True,
            )
    out["provenance"]["seconds"] = time.perf_counter() - t_start
    out["agreement"] = agreement(out, models)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "sim_mesh_labels.json"), "w", encoding="utf-8") as fh:
        json.dump(out, fh, indent=1)
    md = markdown(out, models)
    with open(os.path.join(args.out, "sim_mesh_labels.md"), "w", encoding="utf-8") as fh:
        fh.write(md)
    figure(out, os.path.join(args.out, "sim_mesh_labels.png"))
    print(md)


def agreement(out: dict[str, Any], models: list[str]) -> list[dict[str, Any]]:
    rows = []
    for obj in [o["name"] for o in out["objects"]] + ["all"]:
        for m in models:
            for factor in FACTORS:
                n = held = unsettled = 0
                label_holds = None
                for g in out["grasps"]:
                    if "labels" not in g or (obj != "all" and g["object"] != obj):
                        continue
                    lab = g["labels"][m]
                    for r in lab["runs"]:
                        if r["factor"] != factor:
                            continue
                        # the label's claim: holds at ×1.15 of its own force, not at ×0.85;
                        # no force at all: never holds
                        label_holds = lab["per_finger_N"] is not None and factor > 1
                        n += 1
                        held += r["verdict"] == "held"
                        unsettled += r["verdict"] == "unsettled"
                if n == 0:
                    continue
                agree = held if label_holds else n - held - unsettled
                rows.append({
                    "object": obj, "model": m, "factor": factor,
                    "label": "holds" if label_holds else "does not hold",
                    "simulated": n, "sim_held": held, "sim_unsettled": unsettled,
                    "agree": agree, "agreement": agree / n,
                })  # fmt: skip
    return rows


def markdown(out: dict[str, Any], models: list[str]) -> str:
    p = out["provenance"]
    cal = out.get("calibration", {})
    lines = [
        "# Mesh grasp labels against Drake",
        "",
        f"Command: `{p['command']}`; {p['date']}; softgrasp_rs {p['softgrasp_rs']} "
        f"({p['git_commit']}), Drake {p['drake']}, Python {p['python']}, {p['machine']}; "
        f"{p['seconds'] / 60:.1f} min.",
        "",
        f"Modulus {cal.get('modulus_Pa', float('nan')):.4g} Pa (calibration error "
        f"{cal.get('error', float('nan')):+.1e} against the kernel's patch area).",
        "",
        "| object | model | force | label says | simulated | sim held | unsettled | agree |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in out["agreement"]:
        basis = f"×{r['factor']:g} own" if r["label"] == "holds" or r["factor"] < 1 else ""
        if r["label"] == "does not hold" and r["factor"] > 1:
            basis = "×1.15 soft finger's (no own force)"
        lines.append(
            f"| {r['object']} | {r['model']} | {basis} | {r['label']} | {r['simulated']} | "
            f"{r['sim_held']} | {r['sim_unsettled']} | "
            f"{r['agree']} ({100 * r['agreement']:.0f} %) |"
        )
    return "\n".join(lines) + "\n"


def figure(out: dict[str, Any], path: str) -> None:
    """The disagreements per model: the grasp line between the two first-touch points of each
    candidate the simulation dropped at ×1.15 (red) or held at ×0.85 (blue), on the mesh's
    vertices (grey)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    objs = [o["name"] for o in out["objects"]]
    models = [m for m in out["grasps"][0].get("labels", {}) if m != "point"]
    fig = plt.figure(figsize=(5 * len(models), 4.5 * len(objs)))
    for i, name in enumerate(objs):
        scale = dict(OBJECTS)[name]
        mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), name), force="mesh")
        v = np.asarray(mesh.vertices) * scale
        obj = hull(name, scale)
        tip = sg.Fingertip.ball(TIP_RADIUS)
        for j, m in enumerate(models):
            ax = fig.add_subplot(len(objs), len(models), i * len(models) + j + 1, projection="3d")
            ax.scatter(v[::3, 0], v[::3, 1], v[::3, 2], s=0.3, c="0.7")
            for g in out["grasps"]:
                if g.get("object") != name or "labels" not in g:
                    continue
                lab = g["labels"][m]
                for r in lab["runs"]:
                    if lab["per_finger_N"] is None or r["verdict"] == "unsettled":
                        continue
                    wrong = (r["factor"] > 1) != (r["verdict"] == "held")
                    if not wrong:
                        continue
                    c = np.array(
                        [sg.contact_patch(obj, tip, P, DEPTH).contact_point for P in g["pose"]]
                    )
                    ax.plot(c[:, 0], c[:, 1], c[:, 2], "r-" if r["factor"] > 1 else "b-", lw=1)
            ax.set_title(f"{name}, {m}: red ×1.15 dropped, blue ×0.85 held", fontsize=8)
            ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, dpi=90)


if __name__ == "__main__":
    sys.exit(main())
