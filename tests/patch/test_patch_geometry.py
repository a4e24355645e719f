"""Planar contact patches of the kernel vs closed-form circle–circle intersection, the NumPy
reference (``softgrasp_rs.reference.patch``), and invariants (hypothesis)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import softgrasp_rs as sg
from softgrasp_rs.reference import patch as ref_patch

PROFILES = ("uniform", "hertz", "winkler")


def circle_intersection(big_r: float, c: np.ndarray, small_r: float) -> np.ndarray:
    """The two intersection points of the circle |x| = R and the circle |x − c| = r,
    solved directly (radical line), independent of the kernel's law-of-cosines form."""
    d = float(np.linalg.norm(c))
    u = c / d
    a = (big_r**2 - small_r**2 + d**2) / (2.0 * d)  # distance of the radical line from 0
    h = math.sqrt(big_r**2 - a**2)
    perp = np.array([-u[1], u[0]])
    return np.array([a * u - h * perp, a * u + h * perp])  # clockwise end first


@pytest.mark.parametrize("theta", [0.0, 0.3, 1.2, -2.5])
@pytest.mark.parametrize(
    ("big_r", "small_r", "depth"),
    [(3.0, 1.0, 0.2), (3.0, 1.0, 1.0), (1.0, 2.0, 0.5), (3.0, 1.0, 1.9)],
)
def test_arc_ends_are_the_circle_circle_intersection(theta, big_r, small_r, depth):
    p = sg.thesis.contact_patch_2d(big_r, small_r, theta, depth, 7)
    u = np.array([math.cos(theta), math.sin(theta)])
    c = (big_r + small_r - depth) * u
    ends = circle_intersection(big_r, c, small_r)
    np.testing.assert_allclose(p.points[0], ends[0], atol=1e-12)
    np.testing.assert_allclose(p.points[-1], ends[1], atol=1e-12)
    # Arc length from the chord between the intersection points: s = 2R asin(|chord|/2R),
    # unless the arc is more than a half circle.
    chord = np.linalg.norm(ends[1] - ends[0])
    beta = math.asin(min(1.0, chord / (2 * big_r)))
    if np.dot(ends[0] + ends[1], u) < 0:
        beta = math.pi - beta
    assert p.arc_length == pytest.approx(2 * big_r * beta, rel=1e-12)
    # Every sample is on the object's circle and inside the fingertip.
    np.testing.assert_allclose(np.linalg.norm(p.points, axis=1), big_r, rtol=1e-13)
    assert np.all(np.linalg.norm(p.points - c, axis=1) <= small_r * (1 + 1e-12))
    # Normals point into the object.
    np.testing.assert_allclose(p.normals, -p.points / big_r, atol=1e-13)


def test_thesis_fingertip_example():
    """R = 3 cm, 20 mm fingertip (r = 1 cm) pressed 2 mm in: a 1.07 cm arc."""
    p = sg.thesis.contact_patch_2d(3.0, 1.0, 0.5, 0.2, 5)
    d = 3.8
    beta = math.acos((9 + d * d - 1) / (2 * 3 * d))
    assert p.arc_length == pytest.approx(6 * beta, rel=1e-13)
    assert 1.06 < p.arc_length < 1.08
    np.testing.assert_array_equal(p.weights, np.full(5, 0.2))


@pytest.mark.parametrize("profile", PROFILES)
@pytest.mark.parametrize("n", [1, 3, 8, 33])
def test_kernel_matches_reference(profile, n):
    for theta, depth in [(0.4, 0.1), (1.0, 0.5), (-0.3, 1.5)]:
        k = sg.thesis.contact_patch_2d(3.0, 1.0, theta, depth, n, profile=profile)
        r = ref_patch.contact_patch_2d(3.0, 1.0, theta, depth, n, profile=profile)
        np.testing.assert_allclose(k.points, r.points, atol=1e-12)
        np.testing.assert_allclose(k.normals, r.normals, atol=1e-12)
        np.testing.assert_allclose(k.weights, r.weights, atol=1e-9)
        assert k.arc_length == pytest.approx(r.arc_length, rel=1e-12)


def test_hertz_weights_are_semi_elliptic_and_winkler_follow_the_overlap():
    n = 9
    p = sg.thesis.contact_patch_2d(3.0, 1.0, 0.2, 0.4, n, profile="hertz")
    u = np.linspace(-1, 1, n)
    raw = np.sqrt(1 - u**2)
    np.testing.assert_allclose(p.weights, raw / raw.sum(), atol=1e-14)
    w = sg.thesis.contact_patch_2d(3.0, 1.0, 0.2, 0.4, n, profile="winkler")
    c = 3.6 * np.array([math.cos(0.2), math.sin(0.2)])  # d = R + r − δ
    overlap = 1.0 - np.linalg.norm(w.points - c, axis=1)
    overlap[[0, -1]] = 0.0
    np.testing.assert_allclose(w.weights, overlap / overlap.sum(), atol=1e-9)
    assert w.weights[n // 2] == w.weights.max()


def test_arc_patch_is_the_arc_of_given_length():
    p = sg.thesis.contact_patch_arc(3.0, 0.7, 1.5, 4)
    angles = np.arctan2(p.points[:, 1], p.points[:, 0])
    np.testing.assert_allclose(angles, 0.7 + 0.25 * np.linspace(-1, 1, 4), atol=1e-14)
    assert p.arc_length == 1.5
    centre = sg.thesis.contact_patch_arc(3.0, 0.7, 1.5, 1)
    np.testing.assert_allclose(centre.points, [[3 * math.cos(0.7), 3 * math.sin(0.7)]])


def test_mirrored_is_the_left_finger():
    right = sg.thesis.contact_patch_arc(3.0, 0.3, 1.0, 5)
    left = sg.thesis.contact_patch_arc(3.0, math.pi - 0.3, 1.0, 5)
    np.testing.assert_allclose(right.mirrored().points, left.points[::-1], atol=1e-13)
    np.testing.assert_allclose(right.mirrored().normals, left.normals[::-1], atol=1e-13)


def test_patch_arrays_are_read_only():
    p = sg.thesis.contact_patch_2d(3.0, 1.0, 0.0, 0.1, 3)
    with pytest.raises(ValueError):
        p.points[0, 0] = 1.0


@settings(max_examples=60, deadline=None)
@given(
    theta=st.floats(-3.0, 3.0),
    alpha=st.floats(-3.0, 3.0),
    depth=st.floats(0.01, 1.9),
    n=st.integers(3, 25),
    profile=st.sampled_from(PROFILES),
)
def test_rotation_equivariance_and_symmetry(theta, alpha, depth, n, profile):
    a = sg.thesis.contact_patch_2d(3.0, 1.0, theta, depth, n, profile=profile)
    b = sg.thesis.contact_patch_2d(3.0, 1.0, theta + alpha, depth, n, profile=profile)
    rot = np.array([[math.cos(alpha), -math.sin(alpha)], [math.sin(alpha), math.cos(alpha)]])
    np.testing.assert_allclose(a.points @ rot.T, b.points, atol=1e-10)
    np.testing.assert_allclose(a.normals @ rot.T, b.normals, atol=1e-10)
    np.testing.assert_allclose(a.weights, b.weights, atol=1e-10)
    assert a.weights.sum() == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(a.weights, a.weights[::-1], atol=1e-10)
    np.testing.assert_allclose(np.linalg.norm(a.normals, axis=1), 1.0, atol=1e-13)


@settings(max_examples=40, deadline=None)
@given(scale=st.floats(0.01, 100.0), theta=st.floats(-3, 3), depth=st.floats(0.01, 1.9))
def test_scale_invariance(scale, theta, depth):
    a = sg.thesis.contact_patch_2d(3.0, 1.0, theta, depth, 7, profile="winkler")
    b = sg.thesis.contact_patch_2d(3.0 * scale, scale, theta, depth * scale, 7, profile="winkler")
    np.testing.assert_allclose(a.points * scale, b.points, rtol=1e-9, atol=1e-12 * scale)
    np.testing.assert_allclose(a.weights, b.weights, atol=1e-9)
    assert b.arc_length == pytest.approx(a.arc_length * scale, rel=1e-10)


@pytest.mark.parametrize("profile", PROFILES)
@pytest.mark.parametrize("n", [1, 3, 6])
def test_vanishingly_small_patches_still_have_weights(profile, n):
    # Overlap depths of a 1e-170 arc round to zero: uniform weights, not an error.
    p = sg.thesis.contact_patch_arc(3.0, 0.2, 5.6e-173, n, profile=profile)
    np.testing.assert_allclose(p.weights.sum(), 1.0)
    q = sg.thesis.contact_patch_2d(3.0, 1.0, 0.2, 1e-12, n, profile=profile)
    np.testing.assert_allclose(q.weights.sum(), 1.0)
    assert q.arc_length > 0
    with pytest.raises(ValueError, match="resolution"):
        sg.thesis.contact_patch_2d(3.0, 1.0, 0.2, 1e-300, n, profile=profile)


@pytest.mark.parametrize("depth", [1e-15, 1e-12, 1e-8, 1e-4])
def test_shallow_depth_arc_matches_the_exact_half_angle(depth):
    # 1 − cos β = δ(2r − δ)/(2Rd) (the circle-circle intersection without cancellation);
    # β = acos of the textbook form gave s = 0 at δ = 1e-15 and 2.7e-4 relative error at 1e-12.
    big_r, small_r = 3.0, 1.0
    d = big_r + small_r - depth
    beta = 2.0 * math.asin(math.sqrt(depth * (2.0 * small_r - depth) / (4.0 * big_r * d)))
    p = sg.thesis.contact_patch_2d(big_r, small_r, 0.2, depth, 3)
    assert p.arc_length == pytest.approx(2.0 * big_r * beta, rel=1e-12)
    assert float(ref_patch.arc_half_angle(big_r, small_r, depth)) == pytest.approx(beta, rel=1e-12)
    # Small-angle limit β² ≈ δ(2r − δ)/(R d): an independent check of the formula.
    assert beta == pytest.approx(math.sqrt(depth * (2 - depth) / (big_r * d)), rel=1e-3)
