"""Hypothesis: random garbage floats never panic, and results have the promised type."""

from __future__ import annotations

import math

import numpy as np
from _audit import call
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import softgrasp_rs as sg
from softgrasp_rs.sweep import MODELS

# --- hypothesis: random garbage floats never panic, and results have the promised type

GARBAGE = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True),
    st.sampled_from(
        [0.0, -0.0, 1e308, -1e308, 5e-324, -5e-324, 2.2250738585072014e-308, 1.0, 0.5, 3.0]
    ),
)
FAST = settings(
    max_examples=300, deadline=None, database=None, suppress_health_check=list(HealthCheck)
)


def moderate(*xs: float) -> bool:
    """All values zero or of magnitude in [1e-100, 1e100]: outside, known overflow bugs apply."""
    return all(x == 0.0 or 1e-100 <= abs(x) <= 1e100 for x in xs)


def attempt(f):
    """``f()``, or None if it raised ValueError/TypeError; a panic or anything else fails."""
    try:
        return call(f)
    except (ValueError, TypeError):
        return None


@FAST
@given(st.integers(1, 8), st.sampled_from([3, 6]), st.data())
def test_closure_on_garbage(m, d, data):
    w = np.array(data.draw(st.lists(GARBAGE, min_size=m * d, max_size=m * d))).reshape(m, d)
    fc = attempt(lambda: sg.force_closure(w))
    eps = attempt(lambda: sg.epsilon_quality(w))
    cm = attempt(lambda: sg.closure_margin(w))
    finite = bool(np.all(np.isfinite(w)))
    assert (fc is None) == (eps is None) == (cm is None) == (not finite)
    if fc is None:
        return
    assert type(fc) is bool and type(eps) is float and type(cm) is float
    assert 0.0 <= cm <= 1.0 + 1e-12
    if np.all(np.abs(w) < 1e300):  # beyond: test_epsilon_quality_when_a_row_norm_overflows
        assert math.isfinite(eps) and eps >= 0.0
    if not fc:
        assert eps == 0.0
    if abs(cm - sg.FC_TOL) > 1e-12:
        assert fc == (cm > sg.FC_TOL)
    batch = np.stack([w, w])
    np.testing.assert_array_equal(sg.force_closure_batch(batch), [fc, fc])
    np.testing.assert_array_equal(sg.epsilon_quality_batch(batch), [eps, eps])  # NaN == NaN here


@FAST
@given(
    *[GARBAGE] * 4,
    st.integers(-2, 12),
    st.sampled_from(sg.patch.PATCH_PROFILES),
)
def test_contact_patch_2d_on_garbage(big_r, small_r, theta, depth, n, profile):
    p = attempt(lambda: sg.thesis.contact_patch_2d(big_r, small_r, theta, depth, n, profile))
    if p is None:
        return
    assert isinstance(p, sg.thesis.PlanarPatch)
    assert p.points.shape == p.normals.shape == (n, 2) and p.weights.shape == (n,)
    if moderate(big_r, small_r, theta, depth):
        for a in (p.points, p.normals, p.weights):
            assert np.all(np.isfinite(a))
        assert math.isfinite(p.arc_length) and p.arc_length >= 0.0
        assert np.all(p.weights >= 0.0) and math.isclose(p.weights.sum(), 1.0, rel_tol=1e-9)


@FAST
@given(GARBAGE, GARBAGE, st.sampled_from(MODELS), st.floats(0.0, 1.6))
def test_theta_max_and_sweep_on_garbage(mu, s, model, theta):
    r = attempt(lambda: sg.theta_max([mu], [s], 3.0, model, tol=1e-3, n_points=3))
    if r is not None:
        assert r.shape == (1, 1) and r.dtype == np.float64
        if model not in ("set_of_cones", "elastic_patch"):  # the closed forms
            assert np.isfinite(r).all()
        elif 1e-6 < mu < 1e8 and moderate(s):
            # NaN means "not even θ = 0 holds": that needs μ = 0 (documented) or μ below the
            # closure tolerance; μ > 1e8 is refused (test_theta_max_refuses_mu_beyond_its_range).
            assert np.isfinite(r).all()
    f = attempt(lambda: sg.sweep([0.0, min(theta, math.pi / 2)], [mu], [s], 3.0, model, n_points=3))
    if f is not None:
        assert f.force_closure.shape == (2, 1, 1) and f.force_closure.dtype == np.bool_


@FAST
@given(
    *[GARBAGE] * 5,
    st.sampled_from(sg.forces.FORCE_MODELS),
    st.integers(-1, 9),
)
def test_min_normal_force_on_garbage(weight, mu, theta, s, radius, model, n):
    r = attempt(lambda: sg.min_normal_force(weight, mu, theta, s, radius, model, n_points=n))
    if r is None:
        return
    assert type(r) is float and not r < 0.0
    if moderate(weight, mu, theta, s, radius) and (weight == 0 or abs(weight / radius) < 1e100):
        assert not math.isnan(r), "NaN squeeze force (documented: a number, or inf)"
