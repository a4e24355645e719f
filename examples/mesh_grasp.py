"""A worked example on a real mesh: three soft ball fingertips grasp pybullet's duck.

Run ``python examples/mesh_grasp.py`` (needs the ``test`` or ``mesh`` + ``plot`` extras and
pybullet, whose wheel ships the duck). Prints the numbers of the docs' objects page
(docs/objects.md) and writes ``docs/figures/grasp_duck.png``. The gallery's
``plot_mesh_grasp.py`` is the same on a mesh built from trimesh's primitives.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pybullet_data
import trimesh

import softgrasp_rs as sg
from softgrasp_rs.plot import plot_grasp

UP = (0.0, 0.0, 1.0)


def main() -> None:
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), "duck.obj"), force="mesh")
    duck = sg.Object.from_trimesh(mesh)  # closed: volume and centre of mass computed
    print(f"duck: {duck.n_faces} faces, volume {duck.volume:.4f}, length {duck.length:.4f}")
    tip = sg.Fingertip.ball(0.1, profile="hertz")  # the file's units
    angles = np.radians([0.0, 120.0, 240.0])
    # each fingertip 2 from the centre, approaching it horizontally (y up)
    poses = np.array(
        [
            sg.approach_pose(duck.centre, [-math.cos(a), -math.sin(a), 0.0], standoff=2.0, up=UP)
            for a in angles
        ]
    )
    depth, mu = 0.03, 0.5
    patch = sg.contact_patch(duck, tip, poses[0], depth)
    print(f"patch: {len(patch)} samples, area {patch.area:.5f}")
    for model in ("point", "soft_finger", "set_of_cones"):
        w = sg.grasp_wrenches(duck, tip, poses, depth, mu, model=model)
        print(
            f"{model:>12}: {w.shape[0]:4d} wrenches, force closure {sg.force_closure(w)}, "
            f"eps {sg.epsilon_quality(w):.4f}"
        )
    for model in ("point", "set_of_cones"):
        f = sg.squeeze_forces(duck, tip, poses, depth, mu, weight=1.0, model=model)
        print(
            f"least squeeze for 1 N of weight ({model}): "
            + (
                "none holds it"
                if f is None
                else f"{f.total:.4f} N, per finger {np.round(f.per_finger, 4)}"
            )
        )
    out = Path(__file__).resolve().parents[1] / "docs" / "figures" / "grasp_duck.png"
    plot_grasp(duck, tip, poses, depth, mu, out, title="duck.obj: three Hertz ball fingertips")
    print(f"figure: {out.name}")


if __name__ == "__main__":
    main()
