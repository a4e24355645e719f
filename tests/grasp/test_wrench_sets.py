"""Set-of-cones wrench sets of the kernel vs a NumPy construction in this file, Table 1's
contact models, and force closure of the thesis's grasp vs eq. 19, 21, 22 (and Qhull)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import softgrasp_rs as sg
from softgrasp_rs.reference import cones as ref_cones


def planar_rows(points, normals, mu, centre, scale):
    """Rows (f_x, f_y, τ/L) of the edges n ± μt, t = n rotated +90°, +μ first."""
    rows = []
    for p, n in zip(points, normals, strict=True):
        t = np.array([-n[1], n[0]])
        for sign in (1.0, -1.0):
            f = n + sign * mu * t
            r = p - centre
            rows.append([f[0], f[1], (r[0] * f[1] - r[1] * f[0]) / scale])
    return np.array(rows)


def basis(n):
    """Tangent basis rule of the docs: axis of smallest |n_k|, Gram–Schmidt, t2 = n × t1."""
    k = int(np.argmin(np.abs(n)))
    e = np.eye(3)[k]
    t1 = e - e.dot(n) * n
    t1 /= np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def spatial_rows(points, normals, mu, m, gamma, centre, scale):
    rows = []
    for p, n in zip(points, normals, strict=True):
        t1, t2 = basis(n)
        for k in range(m):
            phi = 2 * math.pi * k / m
            f = n + mu * (math.cos(phi) * t1 + math.sin(phi) * t2)
            w = np.concatenate([f, np.cross(p - centre, f) / scale])
            if gamma > 0:
                rows.append(w + np.concatenate([np.zeros(3), gamma * n / scale]))
                rows.append(w - np.concatenate([np.zeros(3), gamma * n / scale]))
            else:
                rows.append(w)
    return np.array(rows)


def test_planar_set_of_cones_matches_numpy():
    right = sg.thesis.contact_patch_2d(3.0, 1.0, 0.4, 0.3, 6, profile="hertz")
    left = right.mirrored()
    centre = np.array([0.1, -0.2])
    w = sg.set_of_cones_wrenches([right, left], 0.6, centre=centre, torque_scale=2.5)
    pts = np.concatenate([right.points, left.points])
    nrm = np.concatenate([right.normals, left.normals])
    np.testing.assert_allclose(w, planar_rows(pts, nrm, 0.6, centre, 2.5), atol=1e-13)
    # Default torque scale: the largest |p − c| (R = 3 about the disk's centre).
    w0 = sg.set_of_cones_wrenches([right, left], 0.6)
    np.testing.assert_allclose(w0, planar_rows(pts, nrm, 0.6, np.zeros(2), 3.0), atol=1e-13)


@pytest.mark.parametrize("gamma", [0.0, 0.15])
@pytest.mark.parametrize("m", [3, 8])
def test_spatial_set_of_cones_matches_numpy(gamma, m):
    a = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.3, 0.2, rings=2, sectors=5)
    b = sg.thesis.contact_patch_cylinder(3.0, 1.0, math.pi - 0.3, 0.2, n_angle=5, n_axial=3)
    # Mixing a sphere and a cylinder patch is fine for the wrench construction.
    w = sg.set_of_cones_wrenches([a, b], 0.4, edges=m, torsion=gamma, torque_scale=3.0)
    pts = np.concatenate([a.points, b.points])
    nrm = np.concatenate([a.normals, b.normals])
    expected = spatial_rows(pts, nrm, 0.4, m, gamma, np.zeros(3), 3.0)
    np.testing.assert_allclose(w, expected, atol=1e-12)


def test_cone_edges_match_reference_and_the_friction_angle():
    for n in ([0.0, 0.0, 1.0], [0.6, 0.0, -0.8], [1 / math.sqrt(3)] * 3):
        e = sg.cone_edges(n, 0.7, edges=6)
        np.testing.assert_allclose(e, ref_cones.cone_edges_3d(np.array(n), 0.7, 6), atol=1e-13)
        t1, t2 = sg.tangent_basis(n)
        r1, r2 = ref_cones.tangent_basis(np.array(n))
        np.testing.assert_allclose(t1, r1, atol=1e-14)
        np.testing.assert_allclose(t2, r2, atol=1e-14)
    e2 = sg.cone_edges([0.0, -1.0], 0.5)
    np.testing.assert_allclose(e2, ref_cones.cone_edges_2d(np.array([0.0, -1.0]), 0.5))
    angles = np.arccos(e2 @ np.array([0.0, -1.0]) / np.linalg.norm(e2, axis=1))
    np.testing.assert_allclose(angles, math.atan(0.5))


def test_table_1_contact_models():
    p, n = np.array([[3.0, 0.0, 0.0]]), np.array([[-1.0, 0.0, 0.0]])
    fl = sg.contact_wrenches(p, n, 0.5, "frictionless")
    np.testing.assert_allclose(fl, [[-1.0, 0, 0, 0, 0, 0]])
    pwf = sg.contact_wrenches(p, n, 0.5, "point_with_friction", edges=4)
    assert pwf.shape == (4, 6)
    soft = sg.contact_wrenches(p, n, 0.5, "soft_finger", edges=4, torsion=0.2)
    assert soft.shape == (8, 6)
    # Torsion about the normal is ±γ/L at every edge (lever arm along n).
    np.testing.assert_allclose(soft[:, 3:] @ n[0], np.tile([0.2 / 3, -0.2 / 3], 4), atol=1e-15)
    dec = sg.contact_wrenches(p, n, 0.5, "soft_finger_decoupled", edges=4, torsion=0.2)
    assert dec.shape == (6, 6)
    np.testing.assert_allclose(dec[-2:, :3], 0.0)
    # In the plane, soft fingers are points with friction.
    p2, n2 = p[:, :2], n[:, :2]
    np.testing.assert_array_equal(
        sg.contact_wrenches(p2, n2, 0.5, "soft_finger", torsion=0.2),
        sg.contact_wrenches(p2, n2, 0.5, "point_with_friction"),
    )


def test_symmetric_grasp_is_both_patches():
    theta, s, n, mu = 0.45, 1.2, 9, 0.5
    w = sg.thesis.grasp_wrenches_2d(theta, mu, s, radius=3.0, n_points=n)
    right = sg.thesis.contact_patch_arc(3.0, theta, s, n)
    left = sg.thesis.contact_patch_arc(3.0, math.pi - theta, s, n)
    np.testing.assert_allclose(w, sg.set_of_cones_wrenches([right, left], mu), atol=1e-13)
    assert sg.thesis.grasp_wrenches_2d(theta, mu, s, model="centre", radius=3.0).shape == (4, 3)


def qhull_strictly_inside(w: np.ndarray) -> bool:
    u = w / np.linalg.norm(w, axis=1, keepdims=True)
    hull = ConvexHull(u)
    return bool(np.max(hull.equations[:, -1]) < -1e-9)


@pytest.mark.parametrize("mu", [0.2, 0.5, 1.0])
@pytest.mark.parametrize("s", [0.3, 1.0, 2.0])
def test_grasp_models_follow_the_closed_forms(mu, s):
    """θ_max: centre eq. 19 (atan μ), top eq. 21 (− s/2R), bottom and set of cones eq. 22
    (+ s/2R). Checked 0.01 rad either side of each limit, and against Qhull."""
    beta = s / 6.0
    limits = {
        "centre": math.atan(mu),
        "top": math.atan(mu) - beta,
        "bottom": math.atan(mu) + beta,
        "set_of_cones": math.atan(mu) + beta,
    }
    for model, limit in limits.items():
        for theta, expect in ((limit - 0.01, True), (limit + 0.01, False)):
            if theta < 0 or theta > math.pi / 2:
                continue
            w = sg.thesis.grasp_wrenches_2d(theta, mu, s, n_points=17, model=model, radius=3.0)
            assert sg.force_closure(w) is expect, (model, theta)
            assert qhull_strictly_inside(w) is expect, (model, theta)
            assert (sg.epsilon_quality(w) > 0) is expect


def test_frictionless_grasp_is_never_force_closure():
    for theta in (0.0, 0.3):
        w = sg.thesis.grasp_wrenches_2d(theta, 0.5, 1.0, model="frictionless", radius=3.0)
        assert w.shape == (2, 3)
        assert not sg.force_closure(w)


def test_worked_example():
    """The README example: patch → wrenches → force closure → ε."""
    right = sg.thesis.contact_patch_2d(3.0, 1.0, theta=0.55, depth=0.2, n_points=17)
    left = right.mirrored()
    w = sg.set_of_cones_wrenches([right, left], mu=0.5)
    assert w.shape == (68, 3)
    # θ = 0.55 > atan 0.5 = 0.464: the centre-point model says no, the set of cones says yes
    # (bottom point at θ − s/2R = 0.55 − 0.162 = 0.388 < 0.464).
    assert sg.force_closure(w)
    assert not sg.force_closure(
        sg.thesis.grasp_wrenches_2d(0.55, 0.5, right.arc_length, model="centre", radius=3.0)
    )
    assert 0 < sg.epsilon_quality(w) < 1


def test_readme_worked_example_shows_what_the_kernel_returns():
    """The values printed in the worked example (docs/thesis.md, moved there from the README
    by issue 19) are the kernel's (to their digits)."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    readme = (root / "docs" / "thesis.md").read_text(encoding="utf-8")
    right = sg.thesis.contact_patch_2d(
        3.0, 1.0, theta=0.55, depth=0.2, n_points=17, profile="hertz"
    )
    w = sg.set_of_cones_wrenches([right, right.mirrored()], mu=0.5)
    w3 = sg.thesis.grasp_wrenches_3d(0.55, 0.5, depth=0.2, radius=3.0, finger_radius=1.0)
    shown = [  # (text in the README, the number it shows, the kernel's value)
        ("arc ends included\n1.0676\n", 1.0676, right.arc_length),
        ("w.shape\n(68, 3)\n", 68, w.shape[0]),
        ("epsilon_quality(w), 4)\n0.0648\n", 0.0648, sg.epsilon_quality(w)),
        ("((592, 6), True, 0.0243)", 592, w3.shape[0]),
        ("((592, 6), True, 0.0243)", 0.0243, sg.epsilon_quality(w3)),
    ]
    for text, number, value in shown:
        assert text in readme, text
        assert value == pytest.approx(number, abs=5e-5), (text, value)
    assert sg.force_closure(w) and sg.force_closure(w3)


@pytest.mark.parametrize("mu", [0.3, 0.8])
def test_spatial_cylinder_grasp_is_bounded_by_the_planar_limit(mu):
    """Two ball fingertips on a cylinder's side. Projected onto (f_x, f_y, τ_z) the spatial
    cones are planar cones (μ ≤ the planar one) at the patch's column angles, which span the
    planar arc θ ± ψ_max: past the planar set-of-cones limit atan μ + ψ_max the spatial grasp
    cannot be in force closure; well inside it, it is."""
    depth = 0.3
    psi_max, _ = sg.thesis.cylinder_patch_extent(3.0, 1.0, depth)
    limit = math.atan(mu) + psi_max
    inside = sg.thesis.grasp_wrenches_3d(
        limit - 0.05, mu, depth, n_angle=7, n_axial=5, radius=3.0, finger_radius=1.0
    )
    outside = sg.thesis.grasp_wrenches_3d(
        limit + 0.01, mu, depth, n_angle=7, n_axial=5, radius=3.0, finger_radius=1.0
    )
    assert inside.shape == (2 * (2 + 5 * 5) * 8, 6)
    # The same holds on a sphere, whose cap has the same angular half-width in the section.
    in_sphere = sg.thesis.grasp_wrenches_3d(
        limit - 0.05, mu, depth, object_shape="sphere", radius=3.0, finger_radius=1.0
    )
    out_sphere = sg.thesis.grasp_wrenches_3d(
        limit + 0.01, mu, depth, object_shape="sphere", radius=3.0, finger_radius=1.0
    )
    for w, expect in ((inside, True), (outside, False), (in_sphere, True), (out_sphere, False)):
        assert qhull_strictly_inside(w) is expect  # the oracle
        assert sg.force_closure(w) is expect  # the kernel


def test_torsion_never_hurts_and_enlarges_epsilon():
    w0 = sg.thesis.grasp_wrenches_3d(0.3, 0.5, 0.3, torsion=0.0, radius=3.0, finger_radius=1.0)
    w1 = sg.thesis.grasp_wrenches_3d(0.3, 0.5, 0.3, torsion=0.2, radius=3.0, finger_radius=1.0)
    assert w1.shape[0] == 2 * w0.shape[0]
    assert sg.epsilon_quality(w1) >= sg.epsilon_quality(w0) > 0


def test_overflowing_wrenches_are_refused_naming_mu():
    # R·mu overflows for mu = 1e308: the rows would be ±inf.
    with pytest.raises(ValueError, match="mu"):
        sg.thesis.grasp_wrenches_2d(0.1, 1e308, 0.1, radius=3.0)
    with pytest.raises(ValueError, match="mu"):
        sg.contact_wrenches([[3.0, 0.0]], [[-1.0, 0.0]], 1e308, torque_scale=1.0)
    w = sg.thesis.grasp_wrenches_2d(0.1, 1e300, 0.1, n_points=3, radius=3.0)
    assert np.all(np.isfinite(w))


def test_default_torque_scale_of_far_points_is_their_distance():
    # |p|² overflows for |p| > 1e154; the default L = max |p − c| must not.
    p = np.array([[1e200, 1e200], [0.0, -2e200]])
    n = np.array([[-1.0, 0.0], [0.0, 1.0]])
    w = sg.contact_wrenches(p, n, 0.5)
    near = sg.contact_wrenches(p / 1e200, n, 0.5)
    np.testing.assert_allclose(w, near, rtol=1e-12, atol=1e-15)  # L scales with the lengths
    with pytest.raises(ValueError, match="finite"):
        sg.contact_wrenches([[math.inf, 0.0]], [[-1.0, 0.0]], 0.5)


def test_compiled_tangent_basis_validates_the_normal():
    with pytest.raises(ValueError, match="normal"):
        sg._core.tangent_basis((math.nan, 0.0, 0.0))
    with pytest.raises(ValueError, match="unit"):
        sg._core.tangent_basis((0.0, 0.0, 0.0))
    t1, t2 = sg._core.tangent_basis((0.0, 0.0, 1.0))
    assert np.dot(t1, t2) == 0.0 and np.cross(t1, t2) == pytest.approx([0.0, 0.0, 1.0])
