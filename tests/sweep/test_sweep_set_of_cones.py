"""The rigorous set-of-cones sweep and θ_max map: against per-cell kernel calls, against an
independent SciPy Qhull oracle, thread-count independence and prompt Ctrl-C."""

from __future__ import annotations

import os
import signal
import threading

import numpy as np
import pytest
from _interrupt import interrupt_after_first

import softgrasp_rs
from softgrasp_rs import _core, reference

R = 3.0
THETA = np.linspace(0.0, np.pi / 2, 16)
MU = np.array([0.0, 0.05, 0.11687, 0.4, 0.8310, 1.1509, 1.5])
S = np.array([0.0, 0.2, 0.399, 0.634, 1.0])


def grasp_wrenches(theta: float, mu: float, s: float, n: int = 8) -> np.ndarray:
    """The symmetric grasp's wrenches from the kernel's builder (bit for bit the sweep's)."""
    build = getattr(_core, "symmetric_grasp_2d", None)
    if build is None:
        pytest.skip("the wrench kernel's Python binding is not in this build")
    return build(R, theta, s, n, mu, R)


def reference_wrenches(theta: float, mu: float, s: float, n: int = 8) -> np.ndarray:
    """The same wrenches from the NumPy reference (arc ends included, torques over L = R)."""
    beta = s / (2 * R)
    u = np.linspace(-1.0, 1.0, n) if n > 1 else np.zeros(1)
    phis = np.concatenate([theta + beta * u, np.pi - theta + beta * u])
    points = R * np.stack([np.cos(phis), np.sin(phis)], axis=1)
    return reference.planar_primitive_wrenches(points, -points / R, mu, torque_scale=R)


def kernel_cell(theta: float, mu: float, s: float, n: int = 8) -> bool:
    return softgrasp_rs.force_closure(grasp_wrenches(theta, mu, s, n))


def qhull_cell(theta: float, mu: float, s: float, n: int = 8) -> bool:
    """Oracle: the origin strictly inside the convex hull of the unit wrench directions."""
    from scipy.spatial import ConvexHull, QhullError

    w = reference_wrenches(theta, mu, s, n)
    w = w / np.linalg.norm(w, axis=1, keepdims=True)
    try:
        hull = ConvexHull(w)
    except QhullError:
        return False  # flat hull: not force closure
    return bool(np.all(hull.equations[:, -1] < -1e-9))


def test_theta_max_is_bracketed_by_kernel_calls() -> None:
    tol = 1e-7
    tmax = softgrasp_rs.theta_max(MU[1:], S, radius=R, tol=tol)
    for j, m in enumerate(MU[1:]):
        for k, s in enumerate(S):
            assert kernel_cell(tmax[j, k], m, s)
            assert not kernel_cell(tmax[j, k] + tol, m, s)


def test_sweep_equals_per_cell_kernel_calls() -> None:
    for n in (2, 8):
        fc = softgrasp_rs.sweep(THETA, MU, S, radius=R, n_points=n).force_closure
        assert fc.shape == (16, 7, 5)
        want = np.array(
            [[[kernel_cell(t, m, s, n) for s in S] for m in MU] for t in THETA], dtype=bool
        )
        np.testing.assert_array_equal(fc, want)
        assert fc.any() and not fc.all()


def test_sweep_equals_force_closure_of_reference_wrenches() -> None:
    fc = softgrasp_rs.sweep(THETA, MU, S, radius=R).force_closure
    bottom = reference.theta_max_bottom(MU[:, None], S[None, :], R)
    for i, t in enumerate(THETA):
        for j, m in enumerate(MU):
            for k, s in enumerate(S):
                if abs(t - bottom[j, k]) > 1e-9:  # rounding may differ exactly on the limit
                    want = softgrasp_rs.force_closure(reference_wrenches(t, m, s))
                    assert fc[i, j, k] == want, (t, m, s)


def test_sweep_agrees_with_qhull_oracle_away_from_the_limit() -> None:
    pytest.importorskip("scipy")
    fc = softgrasp_rs.sweep(THETA, MU, S, radius=R).force_closure
    bottom = reference.theta_max_bottom(MU[:, None], S[None, :], R)
    checked = 0
    for i, t in enumerate(THETA):
        for j, m in enumerate(MU):
            for k, s in enumerate(S):
                if abs(t - bottom[j, k]) < 1e-6:
                    continue  # on the boundary both answers are legitimately "not strictly"
                assert fc[i, j, k] == qhull_cell(t, m, s), (t, m, s)
                checked += 1
    assert checked > 500


def test_rigorous_limit_is_eq_22_and_map_is_bracketed() -> None:
    tol = 1e-7
    mu = MU[1:]
    tmax = softgrasp_rs.theta_max(mu, S, radius=R, tol=tol)
    assert tmax.shape == (6, 5)
    np.testing.assert_allclose(tmax, reference.theta_max_bottom(mu[:, None], S, R), atol=2 * tol)
    for j, m in enumerate(mu):
        for k, s in enumerate(S):
            assert softgrasp_rs.force_closure(reference_wrenches(tmax[j, k] - tol, m, s))
            assert not softgrasp_rs.force_closure(reference_wrenches(tmax[j, k] + 2 * tol, m, s))
    frictionless = softgrasp_rs.theta_max([0.0], S, radius=R)
    assert np.all(np.isnan(frictionless)), "never in force closure without friction"


def test_theta_max_of_the_sweep_axis_is_below_the_bisected_one() -> None:
    theta = np.linspace(0, np.pi / 2, 181)
    res = softgrasp_rs.sweep(theta, MU[1:], S, radius=3.0)
    on_axis = res.theta_max_on_axis()
    exact = softgrasp_rs.theta_max(MU[1:], S, radius=3.0)
    assert np.all(on_axis <= exact) and np.all(exact - on_axis < theta[1])


def test_identical_for_one_two_four_threads() -> None:
    theta = np.linspace(0, np.pi / 2, 46)
    mu = np.linspace(0.0, 1.5, 31)
    s = np.linspace(0.0, 1.0, 9)
    one = softgrasp_rs.sweep(theta, mu, s, n_threads=1, radius=3.0).force_closure
    for n in (2, 4):
        assert np.array_equal(
            softgrasp_rs.sweep(theta, mu, s, n_threads=n, radius=3.0).force_closure, one
        )
    m1 = softgrasp_rs.theta_max(mu, s, n_threads=1, radius=3.0)
    for n in (2, 4):
        assert softgrasp_rs.theta_max(mu, s, n_threads=n, radius=3.0).tobytes() == m1.tobytes()


# A rigorous grid of ~14.6 M cells: many seconds of work, many chunks.
BIG = (np.linspace(0, np.pi / 2, 91), np.linspace(0.05, 1.5, 400), np.linspace(0.0, 1.0, 400))


def test_sigint_stops_a_running_sweep_with_keyboard_interrupt() -> None:
    seen: list[tuple[int, int]] = []
    timer = threading.Timer(0.3, os.kill, args=(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            softgrasp_rs.sweep(*BIG, R, n_threads=2, progress=lambda d, t: seen.append((d, t)))
    finally:
        timer.cancel()
    done, total = seen[-1]
    assert done < total, "stopped before completing"


def test_sigint_stops_a_running_theta_max_map() -> None:
    seen: list[int] = []
    timer = threading.Timer(0.3, signal.raise_signal, args=(signal.SIGINT,))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            softgrasp_rs.theta_max(
                np.linspace(0.05, 1.5, 2000),
                np.linspace(0, 1, 2000),
                n_threads=1,
                progress=lambda d, t: seen.append(d),
                radius=3.0,
            )
    finally:
        timer.cancel()
    assert seen[-1] < 2000 * 2000


def test_progress_raising_stops_the_map() -> None:
    calls: list[int] = []
    progress = interrupt_after_first(calls)

    with pytest.raises(KeyboardInterrupt):
        softgrasp_rs.theta_max(
            np.linspace(0.05, 1.5, 500), np.linspace(0, 1, 500), progress=progress, radius=3.0
        )
    assert len(calls) == 2 and calls[-1] < 250_000


def test_bad_n_points() -> None:
    with pytest.raises(ValueError, match="n_points"):
        softgrasp_rs.sweep(THETA, MU, S, n_points=0, radius=3.0)
    with pytest.raises(ValueError, match="n_points"):
        softgrasp_rs.theta_max(MU, S, n_points=100_000, radius=3.0)
    with pytest.raises(TypeError, match="n_points"):
        softgrasp_rs.theta_max(MU, S, n_points=2.5, radius=3.0)


def qhull_limit(mu: float, s: float, n: int, eps: float = 1e-11) -> float:
    """Oracle θ_max: bisection of 'Qhull depth of the unit wrench directions > 0' to ``eps``."""
    from scipy.spatial import ConvexHull, QhullError

    def inside(theta: float) -> bool:
        w = reference_wrenches(theta, mu, s, n)
        w = w / np.linalg.norm(w, axis=1, keepdims=True)
        try:
            return bool(np.all(ConvexHull(w).equations[:, -1] < 0.0))
        except QhullError:
            return False

    lo, hi = 0.0, np.pi / 2
    assert inside(lo) and not inside(hi)
    while hi - lo > eps:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if inside(mid) else (lo, mid)
    return lo


@pytest.mark.parametrize("mu", [0.01, 0.5, 1.0, 10.0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8])
def test_theta_max_meets_tol_against_eq_19_for_any_accepted_mu(mu: float) -> None:
    # s = 0: every patch point is the arc centre, so the limit is atan μ exactly (eq. 19).
    exact = np.arctan(mu)
    for tol in (1e-6, 1e-7, 1e-9, 1e-11):
        if tol < 16 * max(mu, 1.0) * 1e-15:
            with pytest.raises(ValueError, match="tol"):
                softgrasp_rs.theta_max([mu], [0.0], radius=R, tol=tol, n_points=3)
            continue
        got = softgrasp_rs.theta_max([mu], [0.0], radius=R, tol=tol, n_points=3)[0, 0]
        assert exact - tol - 1e-15 <= got <= exact, (tol, exact - got)


@pytest.mark.parametrize(("mu", "s"), [(0.3, 0.4), (0.8310, 1.0), (5.0, 0.634), (8.0, 0.3)])
def test_theta_max_meets_tol_against_a_qhull_bisection(mu: float, s: float) -> None:
    exact = qhull_limit(mu, s, 8)
    for tol in (1e-6, 1e-9):
        got = softgrasp_rs.theta_max([mu], [s], radius=R, tol=tol, n_points=8)[0, 0]
        assert exact - tol - 2e-11 <= got <= exact + 2e-11, (tol, exact - got)


def test_set_of_cones_refuses_mu_above_its_range() -> None:
    from softgrasp_rs.sweep import SET_OF_CONES_MU_MAX

    big = 1.01 * SET_OF_CONES_MU_MAX
    with pytest.raises(ValueError, match="mu must be <= 1e"):
        softgrasp_rs.sweep([0.1], [0.5, big], [0.1], n_points=4, radius=3.0)
    with pytest.raises(ValueError, match="mu must be <= 1e"):
        softgrasp_rs.theta_max([big], [0.1], n_points=4, radius=3.0)
    # The compiled layer refuses too (for callers that skip the Python checks).
    with pytest.raises(ValueError, match="mu"):
        _core.theta_max_map(
            np.zeros((1, 1)), np.array([big]), np.zeros(1), R, "set_of_cones", 1e-3, 4
        )
    # Closed forms have no such limit: eq. 19 at μ = 1e308 is π/2 to rounding.
    t = softgrasp_rs.theta_max([1e308], [0.0], model="centre", radius=3.0)[0, 0]
    assert t == pytest.approx(np.pi / 2)
    assert softgrasp_rs.sweep([1.5], [1e308], [0.0], model="centre", radius=3.0).force_closure.all()
