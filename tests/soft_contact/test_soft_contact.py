"""Soft-contact models of a patch: torsion against the textbook constants (with the
convergence in the number of samples), an LP oracle (HiGHS) with polygonal friction discs, the
NumPy reference, invariance under rigid motions, monotonicity, the limit surface and its fit,
the load laws and the errors of bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog
from scipy.spatial.transform import Rotation

import softgrasp_rs as sg
from softgrasp_rs import patch_law, thesis
from softgrasp_rs import soft_contact as sc
from softgrasp_rs.patch import SpatialPatch
from softgrasp_rs.reference import limit_surface as ref

BIG = 1e3  # object radius of a "flat" cap: curvature a/R ≈ 6e-4


def flat_disc(profile: str, rings: int, sectors: int, depth: float = 0.19):
    p = sg.thesis.contact_patch_sphere(BIG, 1.0, 0.3, depth, rings, sectors, profile)
    d = BIG + 1.0 - depth
    cos_a = (BIG**2 + d**2 - 1.0) / (2 * BIG * d)
    return p, BIG * math.sqrt(1 - cos_a**2)


def winkler_ball_on_flat(depth: float) -> float:
    """τ_max/(μNa) of Winkler's overlap under a unit ball, 1 − √((1 − δ)² + ρ²): the
    paraboloid's 8/15 only as δ → 0."""
    from scipy.integrate import quad

    a = math.sqrt(depth * (2 - depth))

    def w(rho: float) -> float:
        return 1 - math.sqrt((1 - depth) ** 2 + rho**2)

    return quad(lambda x: w(x) * x * x, 0, a)[0] / quad(lambda x: w(x) * x, 0, a)[0] / a


@pytest.mark.parametrize(
    ("profile", "textbook"),
    [("uniform", "uniform"), ("hertz", "hertz"), ("winkler", "paraboloidal")],
)
def test_flat_disc_matches_the_textbook_constants(profile, textbook):
    mu, n = 0.7, 2.5
    depth = 0.19 if profile != "winkler" else 0.002
    for rings in (1, 2, 4, 8, 32):
        p, a = flat_disc(profile, rings, 16, depth)
        exact = ref.torsion_flat_disc(textbook, a, mu, n)
        tol = 1e-4 if profile != "winkler" else 2e-3  # Winkler: the ball's profile, O(δ)
        assert sg.max_torsion(p, mu, n) == pytest.approx(exact, rel=tol), rings


def test_winkler_ball_profile_is_exact_at_any_depth():
    p, a = flat_disc("winkler", 4, 16, 0.19)
    assert sg.max_torsion(p, 1.0) / a == pytest.approx(winkler_ball_on_flat(0.19), rel=1e-4)


def test_convergence_in_sectors():
    """Rings only need the lever linear along a radius (exact); the sectors set how round the
    patch is: a lopsided one (1 or 2 sectors per ring) slips about a shifted centre."""
    errors = []
    for sectors in (1, 2, 3, 4, 8, 16):
        p, a = flat_disc("hertz", 4, sectors)
        errors.append(abs(sg.max_torsion(p, 1.0) / (ref.TEXTBOOK_TORSION["hertz"] * a) - 1))
    assert errors[0] > 0.01
    assert max(errors[1:]) < 1e-4


def polygon_lp_bounds(patch, mu: float, n: float, m: int = 64) -> tuple[float, float]:
    """τ_max by HiGHS with each disc replaced by its inscribed and circumscribed m-gons
    (bounds from below and above), in the frame of the kernel."""
    t = sc.torsion(patch, mu, n)
    f = t.frame
    x, normals, w = patch.points, patch.normals, patch.weights / patch.weights.sum()
    lever = np.cross(f.normal, x - f.centre)
    out = []
    for radius in (math.cos(math.pi / m), 1.0):
        cols, cost, eq = [], [], [[], []]
        for i in range(len(w)):
            t1, t2 = sg.tangent_basis(normals[i])
            for k in range(m):
                phi = 2 * math.pi * (k + 0.5) / m
                v = (math.cos(phi) * np.array(t1) + math.sin(phi) * np.array(t2)) * mu * n * w[i]
                v /= radius
                cols.append(i)
                cost.append(-lever[i] @ v)
                eq[0].append(f.e1 @ v)
                eq[1].append(f.e2 @ v)
        # Σ_k λ_ik ≤ 1 per sample: a convex combination of the polygon's vertices.
        a_ub = np.zeros((len(w), len(cols)))
        a_ub[cols, np.arange(len(cols))] = 1
        res = linprog(cost, A_ub=a_ub, b_ub=np.ones(len(w)), A_eq=np.array(eq), b_eq=[0, 0])
        assert res.status == 0
        out.append(-res.fun)
    outer, inner = out  # vertices at μp/cos(π/m), then on the disc's rim
    return inner, outer


@pytest.mark.parametrize(
    "patch",
    [
        sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.4, 0.3, 5, 3, "winkler"),
        sg.thesis.contact_patch_sphere(3.0, 1.0, 0.1, 0.4, 2, 3, "hertz"),
        flat_disc("uniform", 3, 1)[0],  # lopsided: λ* ≠ 0
    ],
)
def test_torsion_is_between_polygonal_lp_bounds(patch):
    lo, hi = polygon_lp_bounds(patch, 0.6, 1.5)
    tau = sg.max_torsion(patch, 0.6, 1.5)
    assert lo * (1 - 1e-9) <= tau <= hi * (1 + 1e-9)
    assert hi / lo - 1 < 2e-3


@pytest.mark.parametrize("profile", ["uniform", "hertz", "winkler"])
def test_symmetric_patches_match_the_reference(profile):
    for p in (
        sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.7, 0.3, profile=profile),
        sg.thesis.contact_patch_sphere(3.0, 1.0, -0.4, 0.5, profile=profile),
    ):
        exact = ref.torsion_symmetric_patch(p.points, p.normals, p.weights, 0.8, 3.0)
        assert sg.max_torsion(p, 0.8, 3.0) == pytest.approx(exact, rel=1e-10)


def moved(p: SpatialPatch, rot: Rotation, shift) -> SpatialPatch:
    points, normals = rot.apply(np.array(p.points)), rot.apply(np.array(p.normals))
    return SpatialPatch(points + shift, normals, p.weights, p.area)


@settings(max_examples=30, deadline=None)
@given(
    depth=st.floats(0.02, 1.0),
    theta=st.floats(-3.0, 3.0),
    profile=st.sampled_from(["uniform", "hertz", "winkler"]),
    rot=st.integers(0, 2**31),
    mu=st.floats(0.05, 2.0),
    n=st.floats(0.01, 100.0),
)
def test_invariant_under_rigid_motions_and_monotone(depth, theta, profile, rot, mu, n):
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, theta, depth, profile=profile)
    q = moved(p, Rotation.random(random_state=rot), np.array([1.0, -2.0, 5.0]))
    tau = sg.max_torsion(p, mu, n)
    assert sg.max_torsion(q, mu, n) == pytest.approx(tau, rel=1e-9)
    assert sg.max_torsion(p, 1.1 * mu, n) > tau and sg.max_torsion(p, mu, 1.1 * n) > tau
    a, b = sg.limit_surface(p, mu, n, 32), sg.limit_surface(q, mu, n, 32)
    assert b.torque_max == pytest.approx(a.torque_max, rel=1e-7)
    assert b.fit_error == pytest.approx(a.fit_error, abs=1e-7)
    assert sg.mujoco_friction(q, mu) == pytest.approx(sg.mujoco_friction(p, mu), rel=1e-9)


def test_limit_surface_samples_are_support_points():
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.2, 0.4, profile="hertz")
    ls = sg.limit_surface(p, 0.5, 2.0, n_directions=64)
    assert ls.samples.shape == (64, 3)
    f = ls.frame
    # Each sample's load lies inside every supporting half-space of the reference h(d).
    rng = np.random.default_rng(3)
    for d in rng.normal(size=(40, 3)):
        h = ref.patch_support(p.points, p.normals, p.weights, 0.5, 2.0, f.e1, f.e2, d)
        assert np.all(ls.samples @ d <= h * (1 + 1e-12) + 1e-15)
    # The pure-torque samples reach τ_max, the force ones μN; the ellipsoid is close to both.
    assert np.max(np.abs(ls.samples[:, 2])) == pytest.approx(ls.tau_max, rel=0.02)
    assert np.max(np.hypot(ls.samples[:, 0], ls.samples[:, 1])) <= 0.5 * 2.0 * (1 + 1e-12)
    assert ls.force_max == pytest.approx(1.0, rel=0.05)
    assert ls.torque_max == pytest.approx(ls.tau_max, rel=0.05)
    assert 0 < ls.fit_error < 0.05
    radial = np.sqrt(
        (ls.samples[:, 0] ** 2 + ls.samples[:, 1] ** 2) / ls.force_max**2
        + ls.samples[:, 2] ** 2 / ls.torque_max**2
    )
    assert np.max(np.abs(radial - 1)) == pytest.approx(ls.fit_error, rel=1e-9)


def test_a_flat_disc_limit_surface_is_not_quite_an_ellipsoid():
    # A flat uniform disc: the exact limit surface is known not to be an ellipsoid (Howe &
    # Cutkosky): the minimax fit's error is a few per cent, not zero.
    p, _ = flat_disc("uniform", 8, 16)
    assert 0.01 < sg.limit_surface(p, 1.0).fit_error < 0.1


def test_mujoco_friction_and_attributes():
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, 0.2, profile="hertz")
    s, t, r = sg.mujoco_friction(p, 0.8)
    assert s == 0.8 and r == 0.0
    assert t == pytest.approx(sg.max_torsion(p, 0.8, 5.0) / 5.0, rel=1e-12)
    assert sc.mujoco_attributes(p, 0.8) == f'condim="4" friction="0.8 {t:.6g} 0"'
    pair = sc.mujoco_attributes(p, 0.8, 6, "pair", ("tip", "obj"))
    assert pair.startswith('<pair geom1="tip" geom2="obj" condim="6" friction="0.8 0.8 ')
    with pytest.raises(ValueError, match="condim"):
        sc.mujoco_attributes(p, 0.8, 5)


@pytest.mark.parametrize("tip", ["30A", "15A"])
def test_torsion_grows_as_n_to_one_plus_p(tip):
    fit = patch_law.thesis_fits()[tip]["power"]
    mu = thesis.fingertip(tip).mu
    law = sc.torsion_law(fit, mu, np.geomspace(0.15, 0.4, 6), thesis.RADIUS, thesis.FINGER_RADIUS)
    # γ grows like the patch: q within a few per cent of the law's p.
    assert law.q == pytest.approx(fit.p, rel=0.05)
    assert np.all(np.diff(law.gamma) > 0) and np.all(np.diff(law.tau_max) > 0)
    np.testing.assert_allclose(law.gamma, law.gamma_1 * law.normal_force**law.q, rtol=0.01)
    # δ(s) inverts the section arc of the patch.
    for d, s in zip(law.depth, law.arc_length, strict=True):
        psi, _ = sg.thesis.cylinder_patch_extent(3.0, 1.0, float(d))
        assert 2 * 3.0 * psi == pytest.approx(s, rel=1e-10)


PLANAR = sg.thesis.contact_patch_2d(3.0, 1.0, 0.0, 0.2, 5)
SPATIAL = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2)
EMPTY = SpatialPatch(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0), 0.0)
NAN_PATCH = SpatialPatch(SPATIAL.points * np.nan, SPATIAL.normals, SPATIAL.weights, 1.0)


@pytest.mark.parametrize(
    ("call", "exc", "match"),
    [
        (lambda: sg.max_torsion(PLANAR, 0.5), TypeError, "planar patch"),
        (lambda: sg.limit_surface(PLANAR, 0.5), TypeError, "planar patch"),
        (lambda: sg.mujoco_friction(PLANAR, 0.5), TypeError, "planar patch"),
        (lambda: sg.max_torsion("patch", 0.5), TypeError, "spatial patch"),
        (lambda: sg.max_torsion(SPATIAL, -0.1), ValueError, "mu"),
        (lambda: sg.max_torsion(SPATIAL, math.nan), ValueError, "mu"),
        (lambda: sg.max_torsion(SPATIAL, "0.5"), TypeError, "mu"),
        (lambda: sg.max_torsion(SPATIAL, 0.5, 0.0), ValueError, "normal_force"),
        (lambda: sg.max_torsion(SPATIAL, 0.5, -1.0), ValueError, "normal_force"),
        (lambda: sg.max_torsion(SPATIAL, 0.5, math.inf), ValueError, "normal_force"),
        (lambda: sg.max_torsion(EMPTY, 0.5), ValueError, "no sample"),
        (lambda: sg.max_torsion(NAN_PATCH, 0.5), ValueError, "finite"),
        (lambda: sg.limit_surface(SPATIAL, 0.5, 1.0, 3), ValueError, "n_directions"),
        (lambda: sg.limit_surface(SPATIAL, 0.5, 1.0, -1), ValueError, "n_directions"),
        (lambda: sg.limit_surface(SPATIAL, 0.5, 1.0, 2.5), TypeError, "n_directions"),
        (lambda: sg.mujoco_friction(SPATIAL, -1.0), ValueError, "mu"),
    ],
)
def test_bad_input_is_a_clear_error(call, exc, match):
    with pytest.raises(exc, match=match):
        call()


def test_patches_of_any_object_are_accepted():
    """``contact_patch(obj, tip, pose, depth)`` patches (duck-typed: points, normals, weights)."""
    obj = sg.Object.box([0.05, 0.05, 0.05])
    tip = sg.Fingertip.ball(0.01, "hertz")
    pose = np.eye(4)
    pose[:3, 3] = [0.0, 0.0, 0.07]
    pose[:3, :3] = np.diag([1.0, -1.0, -1.0])  # approach along −z onto the top face
    p = sg.contact_patch(obj, tip, pose, 0.001)
    a = math.sqrt(0.001 * (0.02 - 0.001))
    tau = sg.max_torsion(p, 0.5)
    # That sampler's own weights set the accuracy (its layout and pressure rule, not these).
    assert tau == pytest.approx(ref.torsion_flat_disc("hertz", a, 0.5, 1.0), rel=0.15)
    assert sg.limit_surface(p, 0.5).fit_error < 0.1


def test_planar_patches_get_a_limit_curve():
    p = sg.thesis.contact_patch_2d(3.0, 1.0, 0.3, 0.2, 33, "hertz")
    c = sc.limit_curve(p, 0.5, 2.0, 64)
    assert c.samples.shape == (64, 2)
    # Each sample attains the zonotope's support function in its direction.
    t = np.stack([-p.normals[:, 1], p.normals[:, 0]], axis=1)
    ebar = np.array([-c.normal[1], c.normal[0]])
    r = p.points - c.centre
    a, m = t @ ebar, r[:, 0] * t[:, 1] - r[:, 1] * t[:, 0]
    for phi in np.linspace(0, 2 * np.pi, 17):
        d = np.array([math.cos(phi), math.sin(phi) / c.tau_max])
        h = 0.5 * 2.0 * p.weights @ np.abs(d[0] * a + d[1] * m)
        assert np.all(c.samples @ d <= h * (1 + 1e-12))
    # The arc resists a twist only through its curvature: τ_max = O(μN R β²).
    beta = p.arc_length / 6.0
    assert 0 < c.tau_max < 0.5 * 2.0 * 3.0 * beta**2
    with pytest.raises(TypeError, match="planar"):
        sc.limit_curve(sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2), 0.5)
    with pytest.raises(ValueError, match="mu"):
        sc.limit_curve(p, -0.5)


def test_hertz_law_from_youngs_modulus():
    """A sphere: s = 2a, a = (3NR_e/4E*)^(1/3); the torsion then grows as N^(4/3)."""
    e, nu, big_r, r = 100.0, 0.5, 3.0, 1.0  # N/cm²: a soft rubber
    law = sc.hertz_patch_law(e, big_r, r, nu, "sphere")
    re = big_r * r / (big_r + r)
    n = 0.5
    a = (3 * n * re / (4 * e / (1 - nu**2))) ** (1 / 3)
    assert law.k * n**law.p == pytest.approx(2 * a, rel=1e-12)
    tl = sc.torsion_law(law, 1.0, [0.2, 0.5, 1.0, 2.0], big_r, r, object_shape="sphere")
    assert tl.q == pytest.approx(1 / 3, abs=0.01)
    # Hertz's own torsion on the contact disc: (3π/16) μ N a.
    assert tl.tau_max[1] == pytest.approx(3 * math.pi / 16 * n * a, rel=0.02)
    cyl = sc.hertz_patch_law(e, big_r, r, nu, "cylinder")
    assert cyl.k < law.k  # flat along its axis: the ellipse spreads along z, narrower across
    with pytest.raises(ValueError, match="young_modulus"):
        sc.hertz_patch_law(-1.0, big_r, r)
    with pytest.raises(ValueError, match="poisson"):
        sc.hertz_patch_law(1.0, big_r, r, poisson=0.7)


def test_readme_soft_contact_example():
    """The values printed in the docs' soft-contact page (moved from the README by issue 19)
    are the kernel's."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    text = (root / "docs" / "soft-contact.md").read_text(encoding="utf-8")
    p = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, 0.2, profile="hertz")
    tau = f"{round(sg.max_torsion(p, 0.8, normal_force=2.0), 4)}"
    err = f"{round(sg.limit_surface(p, 0.8, 2.0).fit_error, 3)}"
    assert f"# N·cm\n{tau}\n" in text
    assert f"round(ls.fit_error, 3)\n{err}\n" in text
