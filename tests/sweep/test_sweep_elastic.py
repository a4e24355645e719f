"""The elastic patch on the thesis's symmetric disk grasp (``model="elastic_patch"`` in
:func:`softgrasp_rs.thesis.grasp_wrenches_2d`, sweeps and θ_max maps) against two oracles
outside the kernel: SciPy's Qhull for force closure of the wrenches, and the closed form
θ_max = atan μ (eq. 19) that a fixed symmetric pressure gives (docs: "The elastic patch")."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import softgrasp_rs as sg
from softgrasp_rs import thesis

R = 3.0


def qhull_closes(w: np.ndarray) -> bool:
    """Force closure by Qhull: the origin strictly inside the hull of the wrenches."""
    hull = ConvexHull(w)
    return bool(np.all(hull.equations[:, -1] < -1e-9))


def limit_set_lp(theta: float, mu: float, s: float, n: int, d: np.ndarray) -> float:
    """max d·z over one finger's elastic limit set, by HiGHS: z = Σ w_i ŵ(p_i, n_i + f_i t_i)
    with |f_i| ≤ μ and w_i = 1/n on n evenly spaced arc samples (built here, not by the kernel)."""
    beta = s / (2 * R)
    angles = theta + (np.linspace(-beta, beta, n) if n > 1 else np.zeros(1))
    rows = []
    base = np.zeros(3)
    for a in angles:
        p = R * np.array([math.cos(a), math.sin(a)])
        nrm, t = -p / R, np.array([-math.sin(a), math.cos(a)])
        base += np.array([*nrm, (p[0] * nrm[1] - p[1] * nrm[0]) / R]) / n
        rows.append(np.array([*t, (p[0] * t[1] - p[1] * t[0]) / R]) / n)
    g = np.array(rows)
    res = linprog(-(g @ d), bounds=[(-mu, mu)] * n, method="highs")
    assert res.status == 0
    return float(base @ d - res.fun)


@pytest.mark.parametrize("n", [1, 2, 5, 8])
def test_elastic_generators_span_the_limit_set(n):
    """Every generator lies in one finger's limit set, and the generators reach its support
    function (HiGHS) in random directions: the cone they span is the elastic patch's."""
    rng = np.random.default_rng(n)
    theta, mu, s = 0.4, 0.7, 0.9
    w = thesis.grasp_wrenches_2d(theta, mu, s, R, "elastic_patch", n_points=n)
    right = w[: len(w) // 2]
    for d in rng.normal(size=(40, 3)):
        support = limit_set_lp(theta, mu, s, n, d)
        assert np.max(right @ d) == pytest.approx(support, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("mu", [0.3, 0.8, 1.5])
@pytest.mark.parametrize("s", [0.2, 0.9, 2.5])
def test_elastic_force_closure_is_eq_19_by_qhull(mu, s):
    """Qhull on the kernel's elastic wrenches: closure below atan μ, none above, whatever
    the arc; the set of cones' range is wider (eq. 22)."""
    for frac, want in ((0.9, True), (1.1, False)):
        theta = frac * math.atan(mu)
        if theta + s / (2 * R) >= math.pi / 2:
            continue
        w = thesis.grasp_wrenches_2d(theta, mu, s, R, "elastic_patch", n_points=6)
        assert qhull_closes(w) is want
        assert sg.force_closure(w) is want
    theta = math.atan(mu) + 0.5 * s / (2 * R)  # between eq. 19 and eq. 22
    cones, elastic = (
        thesis.grasp_wrenches_2d(theta, mu, s, R, m, n_points=6)
        for m in ("set_of_cones", "elastic_patch")
    )
    assert sg.force_closure(cones) and qhull_closes(cones)
    assert not sg.force_closure(elastic) and not qhull_closes(elastic)


def test_elastic_theta_max_map_and_sweep_are_atan_mu():
    mu = np.array([0.25, 0.6, 1.2])
    s = np.array([0.0, 0.3, 1.2])
    t = sg.theta_max(mu, s, R, "elastic_patch", tol=1e-8, n_points=5)
    np.testing.assert_allclose(t, np.arctan(mu)[:, None] * np.ones((1, 3)), atol=2e-8)
    theta = np.linspace(0.0, 1.2, 13)
    fc = sg.sweep(theta, mu, s, R, "elastic_patch", n_points=5).force_closure
    margin = np.abs(theta[:, None] - np.arctan(mu)[None, :]) > 1e-6
    want = theta[:, None, None] < np.arctan(mu)[None, :, None]
    assert np.array_equal(fc[margin], np.broadcast_to(want, fc.shape)[margin])


def test_elastic_patch_size_is_bounded():
    with pytest.raises(ValueError, match=r"n_points must be <= 64 for model 'elastic_patch'"):
        sg.sweep([0.1], [0.5], [0.3], R, "elastic_patch", n_points=65)
    with pytest.raises(ValueError, match=r"n_points must be <= 64"):
        thesis.grasp_wrenches_2d(0.1, 0.5, 0.3, R, "elastic_patch", n_points=65)
