"""What set-of-cones labels change against point-contact labels, on pybullet's meshes.

Antipodal candidates (``sample_antipodal``) on ``duck.obj`` and ``bunny.obj``; two Hertz ball
fingertips. Two point contacts never close a 3-D grasp (nothing resists the spin about the
grasp line), so the point-contact label of Dex-Net and graspnetAPI is the antipodal test,
i.e. ``"soft_finger"`` closure (Nguyen). Prints, per mesh, how many grasps each model closes at
μ = 0.5, how many the set of cones gains or loses against the soft finger, and how far the
least μ moves. Run: ``python benchmarks/label_changes.py``.
"""

from __future__ import annotations

import os

import numpy as np
import pybullet_data
import trimesh

import softgrasp_rs as sg


def main() -> None:
    for name, radius, depth in (("duck.obj", 0.1, 0.03), ("bunny.obj", 0.08, 0.03)):
        mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), name), force="mesh")
        obj = sg.Object.from_trimesh(mesh)
        tip = sg.Fingertip.ball(radius, "hertz")
        poses = sg.sample_antipodal(obj, 1000, mu=1.0, seed=0)
        fc = {}
        mins = {}
        for model in ("soft_finger", "set_of_cones"):
            lab = sg.evaluate_grasps(
                obj, tip, poses, depth, 0.5, model=model, max_points=16, epsilon=False
            )
            fc[model] = lab.force_closure & lab.valid
            mins[model] = sg.min_friction(
                obj, tip, poses, depth, model=model, max_points=16, tol=1e-4
            )
        valid = np.isfinite(mins["soft_finger"]) | np.isinf(mins["soft_finger"])
        gain = int(np.sum(fc["set_of_cones"] & ~fc["soft_finger"]))
        lose = int(np.sum(~fc["set_of_cones"] & fc["soft_finger"]))
        both = np.isfinite(mins["soft_finger"]) & np.isfinite(mins["set_of_cones"])
        shift = mins["set_of_cones"][both] - mins["soft_finger"][both]
        print(f"{name}: {len(poses)} antipodal candidates, {int(valid.sum())} valid, μ = 0.5")
        n_soft, n_soc = int(fc["soft_finger"].sum()), int(fc["set_of_cones"].sum())
        print(f"  in closure: soft finger (point + torsion) {n_soft}, set of cones {n_soc}")
        print(f"  set of cones gains {gain}, loses {lose}")
        lo, hi = np.percentile(shift, [5, 95])
        print(
            f"  least μ, set of cones − soft finger: median {np.median(shift):+.4f}, "
            f"mean {np.mean(shift):+.4f}, 5–95 % [{lo:+.4f}, {hi:+.4f}]"
        )


if __name__ == "__main__":
    main()
