"""Least squeeze force, slip angle and contact forces (softgrasp_rs.forces) against the
closed forms of eq. 28–30 (softgrasp_rs.reference.forces), an independent derivation of the
free set of cones, and a SciPy HiGHS oracle of the equilibrium linear program."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog

import softgrasp_rs
from softgrasp_rs import forces
from softgrasp_rs.reference import forces as ref

W = 0.0255 * 9.81  # the thesis's cylinder, section 7.1
R = 3.0


def test_contract_names_are_exported():
    assert softgrasp_rs.min_normal_force is forces.min_normal_force
    assert softgrasp_rs.slip_angle is forces.slip_angle
    for m in ("centre", "resultant", "set_of_cones"):
        assert math.isfinite(softgrasp_rs.min_normal_force(1.0, 0.8, 0.1, 0.3, R, model=m))


@pytest.mark.parametrize("mu", [0.2, 0.831, 1.1509, 2.5])
@pytest.mark.parametrize("s", [0.0, 0.399, 0.634, 2.0])
def test_closed_forms_match_eq_28_30(mu, s):
    alpha, omega = math.atan(mu), s / (2 * R)
    for theta in np.linspace(-0.6, alpha - omega - 1e-3, 7):
        got = forces.min_normal_force(W, mu, theta, s, R, "resultant")
        if alpha < omega:
            # The intersection of the arc's cones is empty: nothing holds. (Eq. 28 read as a
            # formula would still give a number with a negative half-angle α − ω.)
            assert got == math.inf
            continue
        want = float(ref.resultant_cone_normal_force(W, mu, theta, s, R))  # eq. 28–29
        assert got == pytest.approx(want, rel=1e-12, abs=0)
    for theta in np.linspace(-0.6, alpha - 1e-3, 7):
        got = forces.min_normal_force(W, mu, theta, s, R, "centre")
        want = float(ref.centre_point_normal_force(W, mu, theta))  # eq. 30, two fingers
        assert got == pytest.approx(want, rel=1e-12, abs=0)


def test_thesis_table_5_and_section_7_1():
    cases = {"30A": (0.8310, 17.2, 0.399, 0.316, 0.251), "15A": (1.1509, 24.5, 0.634, 0.289, 0.198)}
    for mu, deg, s, n_res, n_cen in cases.values():
        th = math.radians(deg)
        assert forces.min_normal_force(W, mu, th, s, R, "resultant") == pytest.approx(
            n_res, abs=5e-4
        )
        assert forces.min_normal_force(W, mu, th, s, R, "centre") == pytest.approx(n_cen, abs=5e-4)
    # "the excel model calculates the maximum angle as approximately 29.9 degrees"
    t = forces.slip_angle(W, 1.1509, 0.251, 0.634, R, "centre")
    assert math.degrees(t) == pytest.approx(29.9, abs=0.05)
    assert t == pytest.approx(float(ref.centre_point_slip_angle(W, 1.1509, 0.251)), rel=1e-12)


@pytest.mark.parametrize("n_points", [2, 5, 33])
def test_free_set_of_cones_is_the_alpha_plus_omega_cone(n_points):
    # Independent derivation: the Minkowski sum of the arc's cones is bounded by the bottom
    # point's upper edge, half-angle α + ω about the centre normal (see forces module doc).
    for mu, s, th in [(0.831, 0.399, 0.3), (1.1509, 0.634, 0.43), (0.5, 1.2, -0.2)]:
        beta = math.atan(mu) + s / (2 * R)
        want = 0.5 * W * math.cos(beta) / math.sin(beta - th)
        got = forces.min_normal_force(W, mu, th, s, R, "set_of_cones_free", n_points=n_points)
        assert got == pytest.approx(want, rel=1e-12, abs=0)
        t = forces.slip_angle(W, mu, want, s, R, "set_of_cones_free", n_points=n_points)
        assert t == pytest.approx(th, abs=1e-9)


def test_arrays_broadcast():
    th = np.linspace(0.0, 0.4, 5)
    out = forces.min_normal_force(W, 0.831, th, 0.399, R, "centre")
    assert out.shape == (5,)
    assert np.all(np.diff(out) > 0)
    grid = forces.min_normal_force(W, np.array([[0.5], [1.0]]), th, 0.399, R, "set_of_cones")
    assert grid.shape == (2, 5)
    assert forces.min_normal_force(W, 0.3, 0.5, 0.0, R, "centre") == math.inf


# --- the HiGHS oracle ---------------------------------------------------------------------


def _oracle(points, normals, mu, weights, axes, load):
    """min N* s.t. Σ f + f_ext = 0, Σ p×f + τ_ext = 0, |t_i| ≤ μ n_i, axis_k·F_k ≤ N*, and
    n_i = w_i P_k when weights are given. Variables: (n_i, t_i) per point, P_k, N*; t free."""
    n_f = len(points)
    counts = [len(p) for p in points]
    n_pts = sum(counts)
    nv = 2 * n_pts + n_f + 1
    c = np.zeros(nv)
    c[-1] = 1.0
    a_eq, b_eq, a_ub, b_ub = [], [], [], []
    rows = np.zeros((3, nv))
    sq = np.zeros((n_f, nv))
    col = 0
    for k in range(n_f):
        for i in range(counts[k]):
            p, nu = points[k][i], normals[k][i]
            tau = np.array([-nu[1], nu[0]])
            jn, jt = 2 * col, 2 * col + 1
            for j, d in ((jn, nu), (jt, tau)):
                rows[0, j], rows[1, j] = d
                rows[2, j] = p[0] * d[1] - p[1] * d[0]
                sq[k, j] = axes[k] @ d
            for sign in (1.0, -1.0):  # ±t − μ n ≤ 0
                r = np.zeros(nv)
                r[jt], r[jn] = sign, -mu[k]
                a_ub.append(r)
                b_ub.append(0.0)
            if weights is not None:
                r = np.zeros(nv)
                r[jn], r[2 * n_pts + k] = 1.0, -weights[k][i]
                a_eq.append(r)
                b_eq.append(0.0)
            col += 1
        sq[k, -1] = -1.0
        a_ub.append(sq[k])
        b_ub.append(0.0)
    a_eq += list(rows)
    b_eq += [-load[0], -load[1], 0.0]
    bounds = []
    for _ in range(n_pts):
        bounds += [(0, None), (None, None)]
    bounds += [(0, None)] * (n_f + 1)
    res = linprog(c, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq, bounds=bounds, method="highs")
    return res.fun if res.status == 0 else math.inf


@pytest.mark.parametrize("model", forces.FORCE_MODELS)
@pytest.mark.parametrize("load_deg", [-90.0, -60.0, 10.0, 180.0])
def test_lp_agrees_with_highs(model, load_deg):
    psi = math.radians(load_deg)
    load = W * np.array([math.cos(psi), math.sin(psi)])
    for mu, s, th in [(0.831, 0.399, 0.3), (1.1509, 0.634, -0.2), (0.4, 1.5, 0.1)]:
        got = forces.min_normal_force(W, mu, th, s, R, model, load_angle=psi, n_points=7)
        cf = forces.contact_forces(W, mu, th, s, R, model, load_angle=psi, n_points=7)
        if cf is None:
            assert got == math.inf
        else:
            assert got == pytest.approx(cf.min_squeeze, rel=1e-9, abs=1e-15)
        # The oracle is given the contacts only (points, normals, μ of the cone, axes); the
        # prescribed weights are computed here: uniform cells, or (Hertz/Winkler) read back
        # from the kernel's normal forces, n_i / Σ n.
        geo = forces.contact_forces(W, mu, th, s, R, model, load_angle=-0.5 * math.pi, n_points=7)
        if geo is None:
            continue
        weights = None
        if model == "set_of_cones":
            weights = [np.full(7, 1 / 7)] * 2  # equal arc samples, equal shares
        elif model in ("set_of_cones_hertz", "set_of_cones_winkler"):
            weights = [geo.normal[k] / geo.normal[k].sum() for k in range(2)]
        axes = [-geo.points[k][len(geo.points[k]) // 2] / R for k in range(2)]
        want = _oracle(geo.points, geo.normals, geo.mu, weights, axes, load)
        if math.isinf(want):
            assert got == math.inf
        else:
            assert got == pytest.approx(want, rel=1e-7, abs=1e-12), (mu, s, th)


def test_contact_forces_are_in_equilibrium_and_in_their_cones():
    psi = -1.1
    cf = forces.contact_forces(W, 0.9, 0.3, 0.8, R, "set_of_cones_hertz", load_angle=psi)
    assert cf is not None
    total = cf.forces.sum(axis=(0, 1)) + W * np.array([math.cos(psi), math.sin(psi)])
    torque = np.sum(cf.points[..., 0] * cf.forces[..., 1] - cf.points[..., 1] * cf.forces[..., 0])
    assert np.abs(total).max() < 1e-12 and abs(torque) < 1e-12
    assert np.all(cf.normal >= 0)
    assert np.all(np.abs(cf.tangential) <= cf.mu[:, None] * cf.normal * (1 + 1e-12) + 1e-15)
    assert cf.squeeze.max() == pytest.approx(cf.min_squeeze, rel=1e-12)
    assert forces.contact_forces(W, 0.3, 0.5, 0.0, R, "centre") is None


@settings(max_examples=60, deadline=None)
@given(
    mu=st.floats(0.05, 2.0),
    s=st.floats(0.0, 2.0),
    frac=st.floats(-1.0, 0.98),
    load_deg=st.floats(-135.0, -45.0),
    profile=st.sampled_from(["set_of_cones", "set_of_cones_hertz", "set_of_cones_winkler"]),
    n_points=st.sampled_from([1, 3, 4, 5, 8, 12]),  # n = 2 has no Hertz/Winkler pressure
)
def test_free_pressure_never_needs_more_than_prescribed(mu, s, frac, load_deg, profile, n_points):
    omega = s / (2 * R)
    theta = frac * (0.5 * math.pi - omega) * 0.999
    kw = dict(load_angle=math.radians(load_deg), n_points=n_points)
    free = forces.min_normal_force(W, mu, theta, s, R, "set_of_cones_free", **kw)
    pres = forces.min_normal_force(W, mu, theta, s, R, profile, **kw)
    assert free <= pres * (1 + 1e-9) + 1e-15


def test_ordering_of_the_models_under_a_vertical_load():
    # β: resultant α − ω < centre α < free α + ω, so N_free < N_centre < N_resultant.
    th = math.radians(17.2)
    n = {m: forces.min_normal_force(W, 0.831, th, 0.399, R, m) for m in forces.FORCE_MODELS}
    assert n["set_of_cones_free"] < n["centre"] < n["resultant"]
    # A symmetric prescribed pressure at full friction everywhere gives the centre answer.
    for m in ("set_of_cones", "set_of_cones_hertz", "set_of_cones_winkler"):
        assert n[m] == pytest.approx(n["centre"], rel=1e-9)


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        (dict(weight=-1.0), ValueError, "weight"),
        (dict(mu=float("nan")), ValueError, "mu"),
        (dict(theta=1.6), ValueError, "theta"),
        (dict(arc_length=-0.1), ValueError, "arc_length"),
        (dict(arc_length=10.0), ValueError, "arc_length"),
        (dict(radius=0.0), ValueError, "radius"),
        (dict(model="hertz"), ValueError, "unknown model"),
        (dict(model=3), TypeError, "model"),
        (dict(n_points=0), ValueError, "n_points"),
        (dict(n_points=2.5), TypeError, "n_points"),
        (dict(mu="high"), TypeError, "mu"),
        (dict(load_angle=float("inf")), ValueError, "load_angle"),
    ],
)
def test_bad_input_is_a_clear_error(kwargs, exc, match):
    args = dict(weight=W, mu=0.8, theta=0.2, arc_length=0.4, radius=R, model="set_of_cones")
    args.update(kwargs)
    with pytest.raises(exc, match=match):
        forces.min_normal_force(**args)


def test_slip_angle_errors_and_nan_option():
    with pytest.raises(ValueError, match="cannot hold"):
        forces.slip_angle(W, 0.8, 1e-4, 0.4, R, "set_of_cones_free", n_points=5)
    with pytest.raises(ValueError, match="normal_force"):
        forces.slip_angle(W, 0.8, 0.0, 0.4, R, "centre")
    out = forces.slip_angle(W, 0.8, np.array([1e-4, 1.0]), 0.4, R, "centre", on_fail="nan")
    assert math.isnan(out[0]) and 0 < out[1] < math.atan(0.8)
    with pytest.raises(ValueError, match="on_fail"):
        forces.slip_angle(W, 0.8, 1.0, 0.4, R, on_fail="ignore")


def test_maps_equal_per_cell_calls_and_scale_with_weight():
    th = np.array([0.0, 0.2, 0.4])
    mu = np.array([0.5, 1.0])
    s = np.array([0.0, 0.5])
    for model in ("resultant", "set_of_cones_free"):
        grid = forces.squeeze_force_map(th, mu, s, R, model, n_points=5)
        assert grid.shape == (3, 2, 2)
        for i, j, k in np.ndindex(grid.shape):
            one = forces.min_normal_force(W, mu[j], th[i], s[k], R, model, n_points=5)
            assert W * grid[i, j, k] == pytest.approx(one, rel=1e-12)
        q = np.array([0.5, 1.0, 10.0])
        slip = forces.slip_angle_map(mu, s, q, R, model, n_points=5)
        assert slip.shape == (2, 2, 3)
        for i, j, k in np.ndindex(slip.shape):
            got = slip[i, j, k]
            want = forces.slip_angle(q[k] * W, mu[i], W, s[j], R, model, n_points=5, on_fail="nan")
            assert (math.isnan(got) and math.isnan(want)) or got == pytest.approx(want, abs=1e-9)
    assert np.isnan(forces.slip_angle_map([0.1], [0.0], [100.0], R, "centre")).all()
    with pytest.raises(ValueError, match="theta"):
        forces.squeeze_force_map([], mu, s, R)


@pytest.mark.parametrize("model", ["set_of_cones", "set_of_cones_hertz", "set_of_cones_free"])
def test_huge_weights_scale_linearly(model):
    # The LP is solved at unit load and scaled back: W = 1e200 used to give NaN (|W|² overflowed).
    unit = forces.min_normal_force(1.0, 0.5, 0.2, 0.1, R, model, n_points=5)
    big = forces.min_normal_force(1e200, 0.5, 0.2, 0.1, R, model, n_points=5)
    assert big == pytest.approx(1e200 * unit, rel=1e-9)
    c = forces.contact_forces(1e200, 0.5, 0.2, 0.1, R, model, n_points=5)
    assert c is not None and c.min_squeeze == pytest.approx(big, rel=1e-9)
    for a in (c.normal, c.tangential, c.forces, c.squeeze):
        assert np.all(np.isfinite(a))
    # Equilibrium of the (scaled) point forces: they hold the weight W (eq. 28–30 frame).
    total = c.forces.sum(axis=(0, 1))
    assert total == pytest.approx([0.0, 1e200], rel=1e-9, abs=1e191)


@pytest.mark.parametrize("n_points", [5, 33])
def test_huge_friction_is_finite_and_never_needs_more_squeeze(n_points):
    # More friction never needs more squeeze; mu = 1e200 used to answer inf ("nothing holds").
    prev = math.inf
    for mu in [1.0, 1e3, 1e6, 1e160, 1e200, 1e300]:
        n = forces.min_normal_force(1.0, mu, 0.2, 0.1, R, "set_of_cones", n_points=n_points)
        assert math.isfinite(n) and 0.0 <= n <= prev * (1 + 1e-9) + 1e-12, (mu, n)
        prev = n


def test_lp_matches_eq_30_over_six_decades_of_mu():
    # One point per finger: the LP must give eq. 30, (W/2)/(μ cos θ − sin θ). The simplex used
    # to return 0, tiny values or "nothing holds" for some μ in [4e4, 1e6] (tableau round-off).
    for th in (-0.5, 0.2, 1.2, 1.4):
        for mu in np.logspace(0.0, 6.0, 49):
            got = forces.min_normal_force(1.0, mu, th, 0.0, R, "set_of_cones", n_points=1)
            den = mu * math.cos(th) - math.sin(th)
            want = 0.5 / den if den > 0 else math.inf
            assert got == pytest.approx(want, rel=1e-6), (th, mu)


@pytest.mark.parametrize(("mu", "th"), [(17.78, -0.5), (56.23, 0.6), (133.35, 0.6)])
def test_lp_holds_where_highs_holds_on_degenerate_hertz_patches(mu, th):
    # 33 Hertz points (zero pressure at the arc ends: degenerate rows). The simplex used to
    # stall in phase 1 here and answer "nothing holds" (inf) although HiGHS finds N* > 0.
    geo = forces.contact_forces(1.0, 1.0, th, 0.1, R, "set_of_cones_hertz", n_points=33)
    assert geo is not None
    weights = [geo.normal[k] / geo.normal[k].sum() for k in range(2)]
    axes = [-geo.points[k][16] / R for k in range(2)]
    want = _oracle(geo.points, geo.normals, [mu, mu], weights, axes, np.array([0.0, -1.0]))
    got = forces.min_normal_force(1.0, mu, th, 0.1, R, "set_of_cones_hertz", n_points=33)
    assert math.isfinite(want) and got == pytest.approx(want, rel=1e-7, abs=1e-12)


@pytest.mark.parametrize("profile", ["", "_hertz", "_winkler"])
def test_elastic_patch_names_the_prescribed_pressure_set_of_cones(profile):
    """Section 7.1's set of cones with prescribed pressure is the elastic patch (pressure fixed
    by the profile, per-point friction): the force API takes ``elastic_patch[_profile]`` for it,
    as everywhere ``set_of_cones`` is accepted, and the free-pressure bound stays below it."""
    for th in (0.1, 0.3):
        named = forces.min_normal_force(W, 0.8, th, 0.6, R, "elastic_patch" + profile)
        assert named == forces.min_normal_force(W, 0.8, th, 0.6, R, "set_of_cones" + profile)
        assert forces.min_normal_force(W, 0.8, th, 0.6, R, "set_of_cones_free") <= named
