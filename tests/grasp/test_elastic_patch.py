"""The elastic patch contact model (issue 17, item 0): the patch's pressure is fixed by the
fingertip's elasticity, per-point Coulomb friction acts on it, one magnitude per contact.

Oracles: the flat patch, where the model is the point cone at the pressure's centroid plus
the patch's torsion; the set of cones, whose wrench cone contains the elastic patch's (each
term of a generator lies in its point's cone); the frame test of the mesh-robustness suite.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

import softgrasp_rs as sg

trimesh = pytest.importorskip("trimesh")
pybullet_data = pytest.importorskip("pybullet_data")


def down(z: float, x: float = 0.0) -> np.ndarray:
    p = np.eye(4)
    p[:3, :3] = np.diag([1.0, -1.0, -1.0])
    p[0, 3], p[2, 3] = x, z
    return p


def test_elastic_patch_is_a_grasp_model_everywhere():
    assert "elastic_patch" in sg.GRASP_CONTACT_MODELS
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0, "hertz")
    up = down(10.0)
    below = up.copy()
    below[:3, :3] = np.diag([1.0, 1.0, 1.0])
    below[2, 3] = -10.0
    poses = np.stack([up, below])
    w = sg.grasp_wrenches(obj, tip, poses, 0.2, 0.5, model="elastic_patch", edges=8)
    assert w.shape == (2 * (8 + 2), 6)
    lab = sg.evaluate_grasps(obj, tip, poses[None], 0.2, 0.5, model="elastic_patch")
    assert lab.valid.all()
    m = sg.min_friction(obj, tip, poses[None], 0.2, model="elastic_patch")
    assert m.shape == (1,)
    sq = sg.squeeze_forces(obj, tip, poses, 0.2, 1.0, weight=0.1, model="elastic_patch")
    assert np.isfinite(sq.total) and sq.total > 0


@pytest.mark.parametrize("profile", ["uniform", "hertz"])
def test_on_a_flat_patch_it_is_the_centroid_cone_and_the_patch_torsion(profile):
    box = sg.Object.box([5.0, 5.0, 1.0])
    tip = sg.Fingertip.ball(1.0, profile)
    pose = down(4.0, x=0.7)
    mu, edges = 0.4, 12
    p = sg.contact_patch(box, tip, pose, 0.2, max_points=65)
    w = sg.grasp_wrenches(
        box, tip, pose, 0.2, mu, model="elastic_patch", edges=edges, max_points=65, torque_scale=1.0
    )
    pts, wts = np.asarray(p.points), np.asarray(p.weights)
    centroid = wts @ pts
    n = np.array([0.0, 0.0, -1.0])
    x = np.array([1.0, 0.0, 0.0])
    y = np.cross(n, x)
    for k in range(edges):
        a = 2 * np.pi * k / edges
        f = n + mu * (np.cos(a) * x + np.sin(a) * y)
        np.testing.assert_allclose(w[k, :3], f, atol=1e-12)
        np.testing.assert_allclose(w[k, 3:], np.cross(centroid - box.centre, f), atol=1e-12)
    # The torsion generators: the patch's torsion about its normal (per unit normal force).
    gamma = sg.max_torsion(p, mu, 1.0)
    tau_n = (w[edges:, 3:] - np.cross(centroid - box.centre, w[edges:, :3])) @ n
    np.testing.assert_allclose(np.abs(tau_n), gamma, rtol=1e-3)


def test_its_cone_is_inside_the_set_of_cones():
    """Elastic-patch force closure implies set-of-cones force closure, and its least μ is no
    smaller, on antipodal grasps of the duck."""
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), "duck.obj"), force="mesh")
    obj = sg.Object.from_trimesh(mesh)
    poses = sg.sample_antipodal(obj, 300, seed=4)
    r = 0.08 * obj.length
    tip = sg.Fingertip.ball(r, "hertz")
    kw = {"max_points": 16}
    el = sg.evaluate_grasps(obj, tip, poses, 0.3 * r, 0.4, model="elastic_patch", **kw)
    sc = sg.evaluate_grasps(obj, tip, poses, 0.3 * r, 0.4, model="set_of_cones", **kw)
    assert el.valid.mean() > 0.95
    both = el.valid & sc.valid
    assert not (el.force_closure[both] & ~sc.force_closure[both]).any()
    assert (sc.force_closure[both] & ~el.force_closure[both]).any()  # strictly smaller
    m_el = sg.min_friction(obj, tip, poses, 0.3 * r, model="elastic_patch", tol=1e-4, **kw)
    m_sc = sg.min_friction(obj, tip, poses, 0.3 * r, model="set_of_cones", tol=1e-4, **kw)
    ok = both & np.isfinite(m_el) & np.isfinite(m_sc)
    assert ok.sum() > 50
    assert (m_el[ok] >= m_sc[ok] - 2e-4).all()
