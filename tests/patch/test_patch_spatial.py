"""Spatial contact patches of the kernel vs closed forms: the sphere–sphere cap and the
ball–cylinder-side patch (extents, area by SciPy quadrature), and the reference boundary."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

import softgrasp_rs as sg
from softgrasp_rs.reference import patch as ref_patch


def cap_cos(big_r: float, small_r: float, depth: float) -> float:
    """cos α of the cap where the sphere |x − c| = r cuts the sphere |x| = R (radical plane)."""
    d = big_r + small_r - depth
    a = (big_r**2 - small_r**2 + d**2) / (2 * d)
    return a / big_r


@pytest.mark.parametrize(
    ("big_r", "small_r", "depth"), [(3.0, 1.0, 0.2), (3.0, 1.0, 1.2), (1.0, 2.0, 0.4)]
)
@pytest.mark.parametrize("theta", [0.0, 0.8, -2.0])
def test_sphere_cap_area_and_points(big_r, small_r, depth, theta):
    p = sg.thesis.contact_patch_sphere(big_r, small_r, theta, depth, rings=5, sectors=10)
    cos_a = cap_cos(big_r, small_r, depth)
    assert p.area == pytest.approx(2 * math.pi * big_r**2 * (1 - cos_a), rel=1e-12)
    assert len(p) == 1 + 5 * 10
    u = np.array([math.cos(theta), math.sin(theta), 0.0])
    c = (big_r + small_r - depth) * u
    np.testing.assert_allclose(np.linalg.norm(p.points, axis=1), big_r, rtol=1e-13)
    assert np.all(np.linalg.norm(p.points - c, axis=1) <= small_r * (1 + 1e-12))
    np.testing.assert_allclose(p.normals, -p.points / big_r, atol=1e-13)
    # The outer ring is the cap's edge: on the fingertip sphere.
    np.testing.assert_allclose(np.linalg.norm(p.points[-10:] - c, axis=1), small_r, rtol=1e-10)
    # Uniform weights are consistent area loads ∫ L_k dA (hats in the polar angle a), split
    # evenly among sectors.
    assert p.weights.sum() == pytest.approx(1.0, abs=1e-13)
    alpha = math.acos(cos_a)
    h = alpha / 5
    hat, _ = quad(lambda a: (1 - abs(a - 3 * h) / h) * math.sin(a), 2 * h, 4 * h)
    band = 2 * math.pi * big_r**2 * hat
    assert p.weights[1 + 2 * 10] == pytest.approx(band / 10 / p.area, rel=1e-10)


def test_sphere_edge_matches_reference_boundary():
    p = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.4, 0.3, rings=3, sectors=6)
    ref = ref_patch.contact_patch_sphere(3.0, 1.0, 0.3, 6, theta=0.4, object_shape="sphere")
    edge = p.points[-6:]
    # Same circle (the reference's azimuth origin may differ): each edge point is on the
    # reference's boundary circle, whose centre is R cos β û and radius R sin β.
    u = ref.contact_point / 3.0
    centre = 3.0 * math.cos(ref.half_angle) * u
    np.testing.assert_allclose((edge - centre) @ u, 0.0, atol=1e-12)
    np.testing.assert_allclose(
        np.linalg.norm(edge - centre, axis=1), 3.0 * math.sin(ref.half_angle)
    )
    np.testing.assert_allclose(p.points[0], ref.contact_point, atol=1e-13)


@pytest.mark.parametrize("depth", [0.05, 0.3, 1.0, 1.7])
@pytest.mark.parametrize("profile", ["uniform", "hertz", "winkler"])
def test_cylinder_patch_extents_and_area(depth, profile):
    big_r, small_r, theta = 3.0, 1.0, 0.35
    p = sg.thesis.contact_patch_cylinder(
        big_r, small_r, theta, depth, n_angle=11, n_axial=7, profile=profile
    )
    d = big_r + small_r - depth
    psi_max = math.acos((big_r**2 + d**2 - small_r**2) / (2 * big_r * d))
    z_max = math.sqrt(depth * (2 * small_r - depth))
    assert sg.thesis.cylinder_patch_extent(big_r, small_r, depth) == pytest.approx((psi_max, z_max))

    def zh(psi: float) -> float:
        return math.sqrt(max(0.0, small_r**2 - big_r**2 - d**2 + 2 * big_r * d * math.cos(psi)))

    area, _ = quad(lambda s: 2 * big_r * zh(s), -psi_max, psi_max, epsabs=1e-13, limit=200)
    assert p.area == pytest.approx(area, rel=1e-8)
    # Points on the side, inside the fingertip, spanning exactly the closed-form extents.
    np.testing.assert_allclose(np.hypot(p.points[:, 0], p.points[:, 1]), big_r, rtol=1e-13)
    c = d * np.array([math.cos(theta), math.sin(theta), 0.0])
    assert np.all(np.linalg.norm(p.points - c, axis=1) <= small_r * (1 + 1e-12))
    assert np.abs(p.points[:, 2]).max() == pytest.approx(z_max, rel=1e-12)
    psi = np.arctan2(p.points[:, 1], p.points[:, 0]) - theta
    assert psi.min() == pytest.approx(-psi_max, abs=1e-12)
    assert psi.max() == pytest.approx(psi_max, abs=1e-12)
    np.testing.assert_allclose(p.normals[:, 2], 0.0)
    np.testing.assert_allclose(p.normals[:, :2], -p.points[:, :2] / big_r, atol=1e-13)
    assert p.weights.sum() == pytest.approx(1.0, abs=1e-13)
    assert np.all(p.weights >= 0)


def test_cylinder_matches_reference_boundary_extent():
    ref = ref_patch.contact_patch_sphere(3.0, 1.0, 0.4, 9, theta=0.2, object_shape="cylinder")
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.2, 0.4, n_angle=9, n_axial=3)
    assert np.abs(p.points[:, 2]).max() == pytest.approx(ref.axial_half_length, rel=1e-12)
    psi = np.arctan2(p.points[:, 1], p.points[:, 0]) - 0.2
    assert psi.max() == pytest.approx(ref.half_angle, rel=1e-12)
    # The patch's edge columns (z = ±z_h) lie on the reference boundary curve.
    top = p.points[np.isclose(p.points[:, 2], p.points[:, 2].max())]
    dist = np.min(np.linalg.norm(ref.boundary[:, None, :] - top[None], axis=2), axis=0)
    assert dist.max() < 1e-12


def test_small_cylinder_patch_is_nearly_an_ellipse():
    psi_max, z_max = sg.thesis.cylinder_patch_extent(3.0, 1.0, 0.01)
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, 0.01)
    assert p.area == pytest.approx(math.pi * 3.0 * psi_max * z_max, rel=0.01)


def test_cylinder_rejects_a_patch_past_the_cap():
    with pytest.raises(ValueError, match="half_height"):
        sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, 0.5, half_height=0.2)


def test_hertz_and_winkler_need_interior_samples():
    # Spatial weights are consistent loads ∫ p L_i dA: edge-only grids still carry the force.
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, 0.5, n_angle=2, profile="hertz")
    assert p.weights.sum() == pytest.approx(1.0) and np.all(p.weights > 0)
    with pytest.raises(ValueError, match=r"patch.s edge"):
        sg.thesis.contact_patch_2d(3.0, 1.0, 0.0, 0.5, 2, profile="winkler")
