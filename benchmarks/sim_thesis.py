"""The thesis's experiments simulated in Drake, next to every model's prediction.

The symmetric two-finger grasp of a free cylinder (sections 6–7): R = 3 cm, 25.5 g, two
20 mm ball fingertips at ±θ above the horizontal on prismatic joints, each pushed with a
constant force; Drake's hydroelastic contact (compliant fingertips, SAP solver, 1 ms steps)
and its point contact as the control. The fingertips' hydroelastic modulus is calibrated per
material so that the patch's arc is the thesis's measured arc (table 4) at the resultant-cone
force of table 5 (``softgrasp_rs.sim.calibrate_modulus``) and then kept: at other forces the
patch grows or shrinks as the material's would.

1. **Coulomb slip test** (tables 4–7): the simulated slip angle (bisection on θ) at the
   forces the thesis derives from the measured angles, by the resultant cone (eq. 28–29,
   table 5: 0.316 N / 0.289 N) and by the centre-point cone (eq. 30: 0.251 N / 0.198 N),
   against the kernel's ``slip_angle`` under every force model and the measured angle.
2. **Least holding force** at the measured angles 17.2° / 24.5° (bisection on the force)
   against the kernel's ``min_normal_force`` under every model.
3. **Nguyen squeeze test** (section 7.3, table 8): no gravity; does the cylinder stay
   between the fingers at θ between atan μ (eq. 19) and atan μ + s/2R (eq. 22)? Verdicts on
   a grid of θ and the simulated limit (bisection), for the thesis's patches and patches 3×
   larger (3× the fingertip radius and the arc: the same shape, scaled), against each model's
   θ_max (``softgrasp_rs.theta_max``).

Writes ``benchmarks/results/sim_thesis.json`` and ``sim_thesis.md`` (with provenance), and
the copy ``softgrasp reproduce`` cites (``python/softgrasp_rs/reproduce/evidence/``).
Run: ``python benchmarks/sim_thesis.py`` (about 4–20 minutes on 2 cores; ``--quick`` for a
coarse check in a few minutes). ``--models-only`` recomputes only the models' columns from
the committed results file's inputs (no Drake, seconds): the simulated values and their
provenance are kept, the models' recomputation gets its own. SI units in the simulation;
angles printed in degrees.

The ``elastic_patch`` columns come from the kernel where it accepts the model name (``theta_max``
does not yet) and otherwise from the closed forms of ``softgrasp_rs.reference.elastic``
(docs/elastic-patch.md): θ_max = min(atan μ, π/2 − s/2R) (E3), the least squeeze eq. 30 (E5,
where (E6) holds) and its slip angle (E8); ``model_sources`` in the JSON says which.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
import time
from typing import Any

import numpy as np
from sim_common import git_commit, now, provenance  # benchmarks/, on sys.path as a script

import softgrasp_rs as sg
from softgrasp_rs import sim, thesis
from softgrasp_rs.forces import FORCE_MODELS
from softgrasp_rs.reference import elastic

R = thesis.RADIUS / 100.0  # m
r = thesis.FINGER_RADIUS / 100.0  # m
MASS = thesis.CYLINDER_MASS_KG
W = thesis.WEIGHT
HALF_HEIGHT = 0.05  # m: the cylinder's half length (long enough for the 3x patches)
#: θ_max models of the squeeze test (softgrasp_rs.theta_max); a model the kernel gains later
#: (e.g. "elastic_patch") gets its column when it is listed here and the kernel accepts it.
SQUEEZE_MODELS = ("centre", "top", "bottom", "set_of_cones", "elastic_patch")
#: the squeeze test's grid: θ = atan μ + k·s/(2R)
SQUEEZE_GRID = (-0.5, 0.25, 0.5, 0.75, 1.25)
#: the slip and holding-force tables' models: the kernel's force models and the elastic patch
SLIP_MODELS = (*FORCE_MODELS, "elastic_patch")
#: where a model's column comes from when the kernel does not take its name
REFERENCE_SOURCES = {
    "elastic_patch": {
        "theta_max": "softgrasp_rs.reference.elastic.elastic_theta_max (E3)",
        "slip_angle": "softgrasp_rs.reference.elastic.elastic_slip_angle (E8)",
        "holding_force": "softgrasp_rs.reference.elastic.elastic_squeeze_force (E5)",
    }
}
HERE = os.path.dirname(os.path.abspath(__file__))
#: the copy of the results file that ``softgrasp reproduce`` reads (package data)
EVIDENCE = os.path.join(
    HERE, "..", "python", "softgrasp_rs", "reproduce", "evidence", "sim_thesis.json"
)


def deg(x: float | None) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{math.degrees(x):.2f}"


def _kernel_or_reference(model: str, kernel, reference) -> tuple[float | None, str]:
    """The kernel's value, or the reference's where the kernel refuses the model's name
    (None where neither has it); and which of the two answered."""
    try:
        return float(kernel()), "kernel"
    except ValueError:
        if reference is None:
            return None, "none"
        try:
            return float(reference()), "reference"
        except ValueError:  # outside the closed form's condition (E6)
            return None, "none"


def _elastic_slip(mu: float, force: float, s: float) -> float:
    theta = float(elastic.elastic_slip_angle(W, mu, force))
    elastic.elastic_squeeze_force(W, mu, theta, s, R)  # raises outside (E6)
    return theta


def predict_slip(mu: float, force: float, s: float) -> dict[str, float | None]:
    """Every model's slip angle (rad) at squeeze ``force`` per finger, arc ``s`` (m)."""
    ref = {"elastic_patch": lambda: _elastic_slip(mu, force, s)}
    return {
        m: _kernel_or_reference(m, lambda m=m: sg.slip_angle(W, mu, force, s, R, m), ref.get(m))[0]
        for m in SLIP_MODELS
    }


def predict_force(mu: float, theta: float, s: float) -> dict[str, float | None]:
    """Every model's least squeeze per finger (N) at contact angle ``theta``."""
    ref = {"elastic_patch": lambda: elastic.elastic_squeeze_force(W, mu, theta, s, R)}
    return {
        m: _kernel_or_reference(
            m, lambda m=m: sg.min_normal_force(W, mu, theta, s, R, m), ref.get(m)
        )[0]
        for m in SLIP_MODELS
    }


def predict_theta_max(mu: float, s: float) -> dict[str, float | None]:
    """Every squeeze-test model's θ_max (rad): the kernel's ``theta_max``, or the reference's
    closed form for a model the kernel does not have yet."""
    ref = {"elastic_patch": lambda: elastic.elastic_theta_max(mu, s, R)}
    return {
        m: _kernel_or_reference(
            m, lambda m=m: np.asarray(sg.theta_max([mu], [s], R, m)).ravel()[0], ref.get(m)
        )[0]
        for m in SQUEEZE_MODELS
    }


def _degrees(d: dict[str, float | None]) -> dict[str, float | None]:
    return {m: (None if v is None else math.degrees(v)) for m, v in d.items()}


def model_sources(mu: float, s: float) -> dict[str, str]:
    """Which models' columns the kernel gives and which the reference (probed at one grasp)."""
    out = {}
    for m in SQUEEZE_MODELS:
        _, src = _kernel_or_reference(
            m, lambda m=m: np.asarray(sg.theta_max([mu], [s], R, m)).ravel()[0], lambda: 0.0
        )
        kernel = "softgrasp_rs.theta_max (kernel)"
        out[f"theta_max {m}"] = REFERENCE_SOURCES[m]["theta_max"] if src == "reference" else kernel
    for m in SLIP_MODELS:
        _, src = _kernel_or_reference(
            m, lambda m=m: sg.min_normal_force(W, mu, 0.1, s, R, m), lambda: 0.0
        )
        out[f"forces {m}"] = (
            "; ".join(REFERENCE_SOURCES[m][k] for k in ("slip_angle", "holding_force"))
            if src == "reference"
            else "softgrasp_rs.forces (kernel)"
        )
    return out


def fill_models(out: dict[str, Any]) -> None:
    """(Re)compute every model column of ``out`` from its rows' inputs (tip, force, arc, θ)."""
    tips = {t.name: t for t in thesis.FINGERTIPS}
    for row in out["slip"]:
        mu = tips[row["tip"]].mu
        row["kernel_deg"] = _degrees(predict_slip(mu, row["force_N"], row["arc_m"]))
    for row in out["holding_force"]:
        tip = tips[row["tip"]]
        row["kernel_N"] = predict_force(tip.mu, tip.slip_angle, row["arc_m"])
    for row in out["squeeze"]:
        mu = tips[row["tip"]].mu
        row["kernel_theta_max_deg"] = _degrees(predict_theta_max(mu, row["arc_m"]))
    t0 = tips[out["squeeze"][0]["tip"]]
    out["model_sources"] = model_sources(t0.mu, t0.arc_length / 100.0)


def write(out: dict[str, Any], directory: str, stem: str) -> str:
    """The results as ``stem``.json and .md in ``directory`` (and, for the full study, the
    package's evidence copy); returns the Markdown."""
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, stem + ".json")
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    md = markdown(out)
    with open(os.path.join(directory, stem + ".md"), "w", encoding="utf-8") as fh:
        fh.write(md)
    if stem == "sim_thesis":
        os.makedirs(os.path.dirname(EVIDENCE), exist_ok=True)
        shutil.copyfile(path, EVIDENCE)
    return md


def models_only(directory: str) -> None:
    """``--models-only``: the committed simulation, its model columns recomputed."""
    with open(os.path.join(directory, "sim_thesis.json"), encoding="utf-8") as fh:
        out = json.load(fh)
    fill_models(out)
    out["provenance"]["models"] = {
        "command": "python benchmarks/sim_thesis.py --models-only",
        "date": now(),
        "softgrasp_rs": sg.__version__,
        "git_commit": git_commit(),
    }
    print(write(out, directory, "sim_thesis"))


def arc_at(mu: float, force: float, modulus: float, radius_tip: float) -> float:
    """The simulated patch's arc (m) at ``force`` with ``modulus`` (fingers horizontal, no
    gravity: a short run)."""
    res = sim.simulate_grasp(
        sg.Object.cylinder(R, HALF_HEIGHT), sg.Fingertip.ball(radius_tip),
        sim.cylinder_poses(0.0, R, radius_tip), force, mu, gravity=(0.0, 0.0, 0.0), mass=MASS,
        duration=0.1, modulus=modulus,
    )  # fmt: skip
    return float(np.mean(res.arc_length))


def timed(fn, *args, **kwargs) -> tuple[Any, float, str | None]:
    t0 = time.perf_counter()
    try:
        value = fn(*args, **kwargs)
        err = None
    except sim.SimulationNotSettledError as exc:
        value, err = None, f"unsettled: {exc}"
    return value, time.perf_counter() - t0, err


def simulate_into(
    row: dict[str, Any], key: str, scale: float, label: str, fn, *args,
    modulus: float, contacts: tuple[str, ...] = sim.CONTACT_MODELS, **kw,
) -> None:  # fmt: skip
    """Run ``fn`` (a bisection of ``softgrasp_rs.sim``) under each of ``contacts`` (the
    hydroelastic one with ``modulus``) and store its value × ``scale`` as
    ``row["sim_<contact>_<key>"]``, its wall time and any error."""
    for contact in contacts:
        hydro = modulus if contact == "hydroelastic" else None
        v, secs, err = timed(fn, *args, contact=contact, modulus=hydro, **kw)
        row[f"sim_{contact}_{key}"] = None if v is None else v * scale
        row[f"sim_{contact}_seconds"] = secs
        if err:
            row[f"sim_{contact}_error"] = err
        shown = "—" if v is None else f"{v * scale:.4g}"
        print(f"  {label} {contact}: {shown} ({secs:.0f} s)", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="coarse tolerances, fewer rows")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "results"))
    ap.add_argument("--verbose", action="store_true", help="print every simulation")
    ap.add_argument(
        "--models-only", action="store_true",
        help="recompute only the models' columns of the committed results (no Drake)",
    )  # fmt: skip
    args = ap.parse_args()
    if args.models_only:
        models_only(args.out)
        return
    tol_theta = math.radians(0.5 if args.quick else 0.05)
    tol_force = 0.01 if args.quick else 0.001
    duration = 0.6
    t_start = time.perf_counter()
    out: dict[str, Any] = {
        "provenance": provenance(
            "python benchmarks/sim_thesis.py" + (" --quick" if args.quick else ""),
            {
                "time_step_s": 1e-3,
                "duration_s": duration,
                "tol_theta_deg": math.degrees(tol_theta),
                "tol_force_N": tol_force,
                "hold_drift_m": sim.HOLD_DRIFT,
                "hold_speed_m_s": sim.HOLD_SPEED,
                "slip_drift_m": sim.SLIP_DRIFT,
                "slip_speed_m_s": sim.SLIP_SPEED,
                "point_stiffness_N_m": sim.POINT_STIFFNESS,
                "cylinder": {"R_m": R, "half_height_m": HALF_HEIGHT, "mass_kg": MASS},
                "finger_radius_m": r,
            },
        ),
        "calibration": [],
        "slip": [],
        "holding_force": [],
        "squeeze": [],
    }
    obj = sg.Object.cylinder(R, HALF_HEIGHT)
    tips = [t for t in thesis.FINGERTIPS if t.arc_length > 0]
    kw = {"duration": duration, "half_height": HALF_HEIGHT, "mass": MASS}
    for tip in tips:
        mu, s = tip.mu, tip.arc_length / 100.0
        theta_meas = tip.slip_angle
        f_res = float(sg.min_normal_force(W, mu, theta_meas, s, R, "resultant"))
        f_cen = float(sg.min_normal_force(W, mu, theta_meas, s, R, "centre"))
        cal = sim.calibrate_modulus(
            obj, sg.Fingertip.ball(r), sim.cylinder_poses(0.0, R, r)[0], f_res, arc_length=s,
            mu=mu,
        )  # fmt: skip
        sim_arc = arc_at(mu, f_res, cal.modulus, r)
        out["calibration"].append({
            "tip": tip.name, "force_N": f_res, "target_arc_m": s, "modulus_Pa": cal.modulus,
            "static_error": cal.error, "simulated_arc_m": sim_arc,
            "simulated_error": sim_arc / s - 1.0,
        })  # fmt: skip
        print(
            f"{tip.name}: E = {cal.modulus:.4g} Pa (arc {s * 1e3:.2f} mm at {f_res:.3f} N; "
            f"static error {cal.error:+.2e}, simulated {sim_arc / s - 1:+.2e})",
            flush=True,
        )
        # 1. slip angle at the thesis's two implied forces
        forces = [("resultant cone (table 5)", f_res), ("centre cone (eq. 30)", f_cen)]
        if args.quick:
            forces = forces[:1]
        for label, force in forces:
            s_here = s if force == f_res else arc_at(mu, force, cal.modulus, r)
            row: dict[str, Any] = {
                "tip": tip.name, "force_from": label, "force_N": force, "arc_m": s_here,
                "measured_deg": tip.slip_angle_deg,
            }  # fmt: skip
            simulate_into(
                row, "deg", 180.0 / math.pi, f"slip {tip.name} {force:.3f} N (deg)",
                sim.slip_angle, mu, force, R, r, tol=tol_theta, modulus=cal.modulus,
                verbose=args.verbose, **kw,
            )  # fmt: skip
            out["slip"].append(row)
        # 2. least holding force at the measured angle
        row = {"tip": tip.name, "theta_deg": tip.slip_angle_deg, "arc_m": s}
        simulate_into(
            row, "N", 1.0, f"holding force {tip.name} at {tip.slip_angle_deg} deg (N)",
            sim.holding_force, mu, theta_meas, R, r, tol=tol_force, modulus=cal.modulus,
            verbose=args.verbose, **kw,
        )  # fmt: skip
        out["holding_force"].append(row)
        # 3. the squeeze test, no gravity
        for scale in (1.0,) if args.quick else (1.0, 3.0):
            rt, st = scale * r, scale * s
            cal_k = sim.calibrate_modulus(
                obj, sg.Fingertip.ball(rt), sim.cylinder_poses(0.0, R, rt)[0], f_res,
                arc_length=st, mu=mu,
            )  # fmt: skip
            omega = st / (2 * R)
            row = {
                "tip": tip.name, "scale": scale, "finger_radius_m": rt, "arc_m": st,
                "omega_deg": math.degrees(omega), "force_N": f_res, "modulus_Pa": cal_k.modulus,
                "calibration_error": cal_k.error,
                "grid": [],
            }  # fmt: skip
            for k in SQUEEZE_GRID:
                theta = math.atan(mu) + k * omega
                res = sim.squeeze_test(
                    mu, f_res, R, rt, theta, modulus=cal_k.modulus, duration=duration,
                    half_height=HALF_HEIGHT, mass=MASS,
                )  # fmt: skip
                row["grid"].append({
                    "k": k, "theta_deg": math.degrees(theta), "verdict": res.verdict,
                    "drift_m": res.drift, "seconds": res.wall_time,
                })  # fmt: skip
                print(f"  squeeze {tip.name} x{scale:g} at atan mu {k:+.2f} omega "
                      f"({math.degrees(theta):.2f} deg): {res.verdict}", flush=True)  # fmt: skip
            simulate_into(
                row, "theta_max_deg", 180.0 / math.pi, f"squeeze limit {tip.name} x{scale:g} (deg)",
                sim.slip_angle, mu, f_res, R, rt, tol=tol_theta, g=0.0, modulus=cal_k.modulus,
                contacts=sim.CONTACT_MODELS if scale == 1.0 else ("hydroelastic",),
                verbose=args.verbose, bracket=(0.0, min(math.atan(mu) + 2 * omega + 0.1, 1.4)),
                **kw,
            )  # fmt: skip
            out["squeeze"].append(row)
    out["provenance"]["seconds"] = time.perf_counter() - t_start
    fill_models(out)
    print(write(out, args.out, "sim_thesis_quick" if args.quick else "sim_thesis"))


def _f(x: float | None, nd: int = 2) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.{nd}f}"


def markdown(out: dict[str, Any]) -> str:
    p = out["provenance"]
    lines = [
        "# The thesis's experiments in Drake",
        "",
        f"Command: `{p['command']}`; {p['date']}; softgrasp_rs {p['softgrasp_rs']} "
        f"({p['git_commit']}), Drake {p['drake']}, Python {p['python']}, {p['machine']}; "
        f"{p['seconds'] / 60:.1f} min."
        + (
            f" Models' columns: `{p['models']['command']}`; {p['models']['date']}; "
            f"softgrasp_rs {p['models']['softgrasp_rs']} ({p['models']['git_commit']})."
            if "models" in p
            else ""
        ),
        "",
        "`elastic_patch` columns: "
        + "; ".join(
            f"{k.split()[0]} from {v}"
            for k, v in out.get("model_sources", {}).items()
            if k.endswith("elastic_patch")
        )
        + ".",
        "",
        "## Calibration (hydroelastic modulus to the thesis's arc at the table 5 force)",
        "",
        "| tip | force (N) | target arc (mm) | E (Pa) | static error | simulated arc (mm) |",
        "|---|---|---|---|---|---|",
    ]
    for c in out["calibration"]:
        lines.append(
            f"| {c['tip']} | {c['force_N']:.3f} | {c['target_arc_m'] * 1e3:.2f} | "
            f"{c['modulus_Pa']:.4g} | {c['static_error']:+.1e} | {c['simulated_arc_m'] * 1e3:.3f} |"
        )
    models = list(SLIP_MODELS)
    lines += [
        "",
        "## Coulomb slip test: slip angle (°)",
        "",
        "| tip | force (N), from | arc (mm) | measured | sim hydroelastic | sim point | "
        + " | ".join(models)
        + " |",
        "|---|---|---|---|---|---|" + "---|" * len(models),
    ]
    for row in out["slip"]:
        lines.append(
            f"| {row['tip']} | {row['force_N']:.3f}, {row['force_from']} | "
            f"{row['arc_m'] * 1e3:.2f} | {row['measured_deg']} | "
            f"{_f(row.get('sim_hydroelastic_deg'))} | {_f(row.get('sim_point_deg'))} | "
            + " | ".join(_f(row["kernel_deg"].get(m)) for m in models)
            + " |"
        )
    lines += [
        "",
        "## Least holding force at the measured angle (N per finger)",
        "",
        "| tip | θ (°) | sim hydroelastic | sim point | " + " | ".join(models) + " |",
        "|---|---|---|---|" + "---|" * len(models),
    ]
    for row in out["holding_force"]:
        lines.append(
            f"| {row['tip']} | {row['theta_deg']} | {_f(row.get('sim_hydroelastic_N'), 3)} | "
            f"{_f(row.get('sim_point_N'), 3)} | "
            + " | ".join(_f(row["kernel_N"].get(m), 3) for m in models)
            + " |"
        )
    sq = list(SQUEEZE_MODELS)
    lines += [
        "",
        "## Nguyen squeeze test (no gravity): θ_max (°)",
        "",
        "Grid: θ = atan μ + k·ω, ω = s/2R; H = held (stays), S = slipped (squirts out), "
        "U = unsettled.",
        "",
        "| tip | patch | ω (°) | sim hydroelastic | sim point | "
        + " | ".join(sq)
        + " | grid k: verdict |",
        "|---|---|---|---|---|" + "---|" * len(sq) + "---|",
    ]
    for row in out["squeeze"]:
        grid = ", ".join(f"{g['k']:+g}: {g['verdict'][0].upper()}" for g in row["grid"])
        lines.append(
            f"| {row['tip']} | ×{row['scale']:g} (s = {row['arc_m'] * 1e3:.1f} mm) | "
            f"{row['omega_deg']:.2f} | {_f(row.get('sim_hydroelastic_theta_max_deg'))} | "
            f"{_f(row.get('sim_point_theta_max_deg'))} | "
            + " | ".join(_f(row["kernel_theta_max_deg"].get(m)) for m in sq)
            + f" | {grid} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
