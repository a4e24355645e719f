"""
A mesh grasp: patches and cones
===============================

Three soft ball fingertips (Hertz pressure) 120° apart press into a triangle mesh, an
ellipsoid built from trimesh's icosphere. Each fingertip is placed by a pose whose +z axis is
its approach: it moves along +z until it touches, then presses ``depth`` further; its patch is
the part of the surface inside it, one friction cone per sample (:func:`softgrasp_rs.contact_patch`,
:func:`softgrasp_rs.grasp_wrenches`). Lengths are the mesh's units.

Extras: ``mesh`` and ``plot``.
"""

import numpy as np
import trimesh

import softgrasp_rs as sg
from softgrasp_rs.plot import grasp_figure

mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
mesh.apply_scale([1.5, 1.0, 0.8])  # an ellipsoid, 3 × 2 × 1.6 units
obj = sg.Object.from_trimesh(mesh)  # closed: volume and centre of mass computed
print(obj)


tip = sg.Fingertip.ball(0.2, profile="hertz")
# three fingertips 120° apart, each 3 from the centre and approaching it (y up)
poses = np.array(
    [
        sg.approach_pose(obj.centre, [-np.cos(a), -np.sin(a), 0.0], standoff=3.0, up=(0, 0, 1))
        for a in np.radians([0, 120, 240])
    ]
)
depth, mu = 0.05, 0.5
for model in ("point", "soft_finger", "set_of_cones"):
    w = sg.grasp_wrenches(obj, tip, poses, depth, mu, model=model)
    print(f"{model:>12}: {len(w):4d} wrenches, eps = {sg.epsilon_quality(w):.4f}")
w = sg.grasp_wrenches(obj, tip, poses, depth, mu)
title = f"force closure {sg.force_closure(w)}, ε = {sg.epsilon_quality(w):.4f} at μ = {mu}"
fig = grasp_figure(obj, tip, poses, depth, mu, titles=[title])
