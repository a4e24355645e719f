"""``softgrasp grasp MESH``: label a grasp dataset on a mesh with the set-of-cones model.

Grasps come from ``--grasps FILE.npz`` (an array ``poses`` of shape (B, F, 4, 4), or
graspnetAPI rows ``grasps`` of shape (B, 17), which become two pads each) or from
``--sample N`` antipodal candidates. For each grasp: validity, force closure at each ``--mu``
(and ε at the first), and with ``--min-mu`` the least friction coefficient for force closure
and graspnetAPI's binned label. Writes ``--out labels.npz`` and prints a JSON summary.

Example::

    softgrasp grasp duck.obj --sample 2000 --fingertip ball:0.1 --depth 0.03 --mu 0.5 \\
        --min-mu --out labels.npz
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np


def _fingertip(spec: str, profile: str) -> Any:
    from softgrasp_rs import Fingertip

    kind, _, rest = spec.partition(":")
    try:
        values = [float(x) for x in rest.split(":")] if rest else []
    except ValueError:
        raise ValueError(f"--fingertip {spec!r}: sizes must be numbers") from None
    if kind == "ball" and len(values) == 1:
        return Fingertip.ball(values[0], profile)
    if kind == "capsule" and len(values) == 2:
        return Fingertip.capsule(values[0], values[1], profile)
    if kind == "box" and len(values) == 3:
        return Fingertip.box(values, profile)
    raise ValueError(
        f"--fingertip {spec!r}: expected ball:R, capsule:R:HALF_LENGTH or box:A:B:C "
        "(half-extents), in the mesh's units"
    )


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``softgrasp grasp``."""
    parser.add_argument("mesh", type=Path, help="a mesh file (OBJ, STL, PLY, …; needs trimesh)")
    parser.add_argument("--scale", type=float, default=1.0, help="multiply the mesh's vertices")
    parser.add_argument(
        "--centre", type=float, nargs=3, default=None, help="centre of an open mesh"
    )
    src = parser.add_mutually_exclusive_group(required=True)
    src.add_argument(
        "--grasps", type=Path, help="npz with 'poses' (B,F,4,4) or graspnetAPI 'grasps' (B,17)"
    )
    src.add_argument("--sample", type=int, help="sample N antipodal two-finger candidates")
    parser.add_argument("--seed", type=int, default=0, help="seed of --sample (default 0)")
    parser.add_argument("--fingertip", default="ball:0.01", help="ball:R | capsule:R:H | box:A:B:C")
    parser.add_argument("--profile", default="hertz", help="uniform | hertz | winkler")
    parser.add_argument("--depth", type=float, required=True, help="indentation past first touch")
    parser.add_argument("--mu", type=float, nargs="+", default=[0.5], help="friction coefficients")
    parser.add_argument(
        "--model", default="set_of_cones", help="point | soft_finger | set_of_cones"
    )
    parser.add_argument("--max-points", type=int, default=16, help="samples per patch (default 16)")
    parser.add_argument("--edges", type=int, default=8, help="cone edges (default 8)")
    parser.add_argument("--min-mu", action="store_true", help="least μ for force closure too")
    parser.add_argument("--mu-max", type=float, default=2.0, help="upper end of the μ search")
    parser.add_argument("--threads", type=int, default=None, help="threads (default: all cores)")
    parser.add_argument("--out", type=Path, default=Path("labels.npz"), help="output .npz")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")


def _progress(quiet: bool, what: str) -> Any:
    if quiet:
        return None

    def report(done: int, total: int) -> None:
        print(f"\r{what}: {done}/{total}", end="" if done < total else "\n", file=sys.stderr)

    return report


def run(args: argparse.Namespace) -> int:
    """Label the grasps; exit status 0."""
    import softgrasp_rs as sg

    obj = sg.Object.from_file(str(args.mesh), scale=args.scale, centre=args.centre)
    tip = _fingertip(args.fingertip, args.profile)
    if args.grasps is not None:
        with np.load(args.grasps, allow_pickle=False) as f:
            if "poses" in f.files:
                poses = np.asarray(f["poses"], dtype=np.float64)
            elif "grasps" in f.files:
                poses = sg.poses_from_graspnet(f["grasps"])
            else:
                raise ValueError(f"{args.grasps}: expected an array 'poses' or 'grasps'")
    else:
        poses = sg.sample_antipodal(obj, args.sample, mu=max(args.mu), seed=args.seed)
    t0 = time.perf_counter()
    common = dict(
        model=args.model, edges=args.edges, max_points=args.max_points, n_threads=args.threads
    )
    out: dict[str, Any] = {"poses": poses, "mu": np.asarray(args.mu, dtype=np.float64)}
    fc = []
    reasons: dict[str, int] = {}
    for k, mu in enumerate(args.mu):
        lab = sg.evaluate_grasps(
            obj,
            tip,
            poses,
            args.depth,
            mu,
            epsilon=(k == 0),
            progress=_progress(args.quiet, f"force closure at mu={mu:g}"),
            **common,
        )
        fc.append(lab.force_closure)
        if k == 0:
            out["valid"], out["epsilon"], out["reason"] = lab.valid, lab.epsilon, lab.reason
            reasons = lab.reason_counts()
    out["force_closure"] = np.stack(fc)
    summary: dict[str, Any] = {
        "mesh": str(args.mesh),
        "faces": obj.n_faces,
        "grasps": int(poses.shape[0]),
        "fingers": int(poses.shape[1]),
        "model": args.model,
        "valid": int(out["valid"].sum()),
        "reasons": reasons,
        "force_closure": {f"{mu:g}": int(c.sum()) for mu, c in zip(args.mu, fc, strict=True)},
    }
    if args.min_mu:
        m = sg.min_friction(
            obj,
            tip,
            poses,
            args.depth,
            mu_max=args.mu_max,
            progress=_progress(args.quiet, "least mu"),
            **common,
        )
        out["min_friction"], out["graspnet_label"] = m, sg.graspnet_labels(m)
        finite = m[np.isfinite(m)]
        summary["min_friction"] = {
            "closing": int(finite.size),
            "median": float(np.median(finite)) if finite.size else None,
        }
    out["mesh_path"] = np.array(str(args.mesh))
    out["scale"] = np.float64(args.scale)
    out["depth"] = np.float64(args.depth)
    out["fingertip"] = np.array(args.fingertip)
    out["profile"] = np.array(args.profile)
    np.savez_compressed(args.out, **out)
    summary["seconds"] = round(time.perf_counter() - t0, 3)
    summary["out"] = str(args.out)
    print(json.dumps(summary, indent=2))
    return 0
