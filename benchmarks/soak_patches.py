"""Soak test: a patch at every touch on convex meshes, and the invalid grasps of real meshes.

    python benchmarks/soak_patches.py [--n 10000] [--meshes ico80,...] [--real 20000]

Convex meshes (icospheres of 80 to 81 920 faces, a box and a 32-sided cylinder), ball, capsule
and box-pad fingertips, placements aimed at vertices, edge midpoints and random directions
(``feature_poses`` of ``tests/grasp/test_mesh_robustness.py``): every placement whose fingertip
reaches the mesh must give a patch (area > 0, weights ≥ 0 summing to 1, points inside the
pressed fingertip). Then pybullet's duck and bunny, ``--real`` random two-finger grasps
(``opposed_poses``) per mesh and fingertip: the share of invalid grasps by reason. Exits 1 on
a failure on a convex mesh. Not part of CI: minutes at the defaults.
"""

from __future__ import annotations

import argparse
import collections
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "grasp"))

import pybullet_data
import trimesh
from test_mesh_robustness import TIPS, check_patch, feature_poses, opposed_poses

import softgrasp_rs as sg

CONVEX = {
    "ico80": lambda: trimesh.creation.icosphere(1, 3.0),
    "ico1280": lambda: trimesh.creation.icosphere(3, 3.0),
    "ico20480": lambda: trimesh.creation.icosphere(5, 3.0),
    "ico81920": lambda: trimesh.creation.icosphere(6, 3.0),
    "box": lambda: trimesh.creation.box([4.0, 3.0, 2.0]),
    "cylinder": lambda: trimesh.creation.cylinder(2.0, 5.0, sections=32),
}


def convex(n: int, names: list[str]) -> int:
    failures = 0
    for name in names:
        mesh = CONVEX[name]()
        obj = sg.Object.from_trimesh(mesh)
        for tip_name, (dims, make) in sorted(TIPS.items()):
            tip = make()
            poses = feature_poses(mesh, n, np.random.default_rng(1), 2.0 * obj.length)
            depth = 0.1 * tip.thickness
            t0 = time.perf_counter()
            bad: collections.Counter[str] = collections.Counter()
            misses = 0
            for pose in poses:
                try:
                    check_patch(
                        sg.contact_patch(obj, tip, pose, depth, max_points=16),
                        tip_name,
                        dims,
                        tip.thickness,
                    )
                except ValueError as e:
                    if "misses" in str(e):
                        misses += 1
                    else:
                        bad[str(e)[:100]] += 1
                except AssertionError:
                    bad["patch fails its checks"] += 1
            failures += sum(bad.values())
            print(
                f"{name:9s} {tip_name:8s} {n} placements: {sum(bad.values())} failures, "
                f"{misses} misses ({time.perf_counter() - t0:.1f} s)"
            )
            for msg, k in bad.most_common(3):
                print(f"    {k}  {msg}")
    return failures


def real(n: int) -> None:
    for name in ("duck.obj", "bunny.obj"):
        mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), name), force="mesh")
        obj = sg.Object.from_trimesh(mesh)
        poses = opposed_poses(obj, n, np.random.default_rng(3))
        for frac in (0.03, 0.1):
            r = frac * obj.length
            tip = sg.Fingertip.ball(r)
            lab = sg.evaluate_grasps(obj, tip, poses, 0.3 * r, 0.5, max_points=16, epsilon=False)
            reasons = getattr(lab, "reason", None)
            if reasons is None:  # before GraspLabels.reason: the patch errors, by message
                reasons = np.array([""] * len(poses), dtype=object)
                for i in np.flatnonzero(~lab.valid):
                    for pose in poses[i]:
                        try:
                            sg.contact_patch(obj, tip, pose, 0.3 * r, max_points=16)
                        except ValueError as e:
                            reasons[i] = str(e).split(":")[1].strip()[:40]
                            break
            counts = collections.Counter(reasons[~lab.valid].tolist())
            shares = ", ".join(f"{k}: {100 * v / n:.2f} %" for k, v in counts.most_common())
            print(
                f"{name:9s} ball r={frac}·L  {n} grasps, invalid {100 * (~lab.valid).mean():.2f} %"
                f" ({shares or 'none'})"
            )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=10_000, help="placements per mesh and fingertip")
    ap.add_argument("--meshes", default=",".join(CONVEX))
    ap.add_argument("--real", type=int, default=20_000, help="grasps per real mesh")
    args = ap.parse_args(argv)
    failures = convex(args.n, args.meshes.split(","))
    real(args.real)
    print(f"{failures} failures on convex meshes")
    return 1 if failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
