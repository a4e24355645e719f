"""Invariants of force_closure / epsilon_quality (hypothesis), and bad-input errors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial import ConvexHull, QhullError

import softgrasp_rs as sg

# Entries below 1e-150 are flushed to 0: rotating them would underflow (subnormal products),
# so the rotated array would no longer be the rotation of the set and the property is moot.
finite = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False).map(
    lambda x: 0.0 if abs(x) < 1e-150 else x
)


def wrench_sets(d: int, lo: int, hi: int) -> st.SearchStrategy[np.ndarray]:
    return st.integers(lo, hi).flatmap(lambda m: arrays(np.float64, (m, d), elements=finite))


def rotation(seed: int, d: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(d, d)))
    return q * np.sign(np.diag(r))


def qhull_eps(w: np.ndarray) -> float:
    try:
        return float(max(np.min(-ConvexHull(w).equations[:, -1]), 0.0))
    except QhullError:
        return 0.0


def clear_of_tolerance(w: np.ndarray) -> bool:
    """The answer cannot flip under rounding: margin far from FC_TOL (or exactly 0)."""
    m = sg.closure_margin(w)
    return m == 0.0 or abs(m - sg.FC_TOL) > 1e-10


@settings(max_examples=150, deadline=None)
@given(w=st.one_of(wrench_sets(3, 1, 30), wrench_sets(6, 1, 24)), seed=st.integers(0, 2**31))
def test_rotation_invariance(w: np.ndarray, seed: int) -> None:
    q = rotation(seed, w.shape[1])
    v = w @ q.T
    if clear_of_tolerance(w):
        assert sg.force_closure(v) == sg.force_closure(w)
    assert sg.epsilon_quality(v) == pytest.approx(sg.epsilon_quality(w), abs=1e-10)
    assert sg.closure_margin(v) == pytest.approx(sg.closure_margin(w), abs=1e-10)


@settings(max_examples=150, deadline=None)
@given(
    w=st.one_of(wrench_sets(3, 1, 30), wrench_sets(6, 1, 24)),
    exponent=st.floats(-9, 9),
    per_row=st.integers(0, 2**31),
)
def test_positive_scaling(w: np.ndarray, exponent: float, per_row: int) -> None:
    c = 10.0**exponent
    assert sg.force_closure(c * w) == sg.force_closure(w) or not clear_of_tolerance(w)
    eps = sg.epsilon_quality(w)
    # ε below 1e-10 of the largest wrench comes from the clipped sets (documented: a lower
    # bound within ≈1e-4 relative there); otherwise it is exact to rounding.
    rel = 1e-4 if eps <= 1e-10 * np.abs(w).max(initial=0.0) else 1e-9
    assert sg.epsilon_quality(c * w) == pytest.approx(c * eps, rel=rel, abs=1e-300)
    # Force closure only depends on directions: scaling single wrenches keeps it.
    k = 10.0 ** np.random.default_rng(per_row).uniform(-6, 6, size=(len(w), 1))
    if clear_of_tolerance(w):
        assert sg.force_closure(k * w) == sg.force_closure(w)


def check_adding_wrenches(w: np.ndarray, extra: np.ndarray) -> None:
    """Adding ``extra`` to ``w`` keeps force closure and never lowers ε or the margin."""
    v = np.vstack([w, extra])
    if sg.force_closure(w):
        assert sg.force_closure(v)
    assert sg.epsilon_quality(v) >= sg.epsilon_quality(w) - 1e-12
    assert sg.closure_margin(v) >= sg.closure_margin(w) - 1e-12


@settings(max_examples=150, deadline=None)
@given(w=wrench_sets(3, 1, 25), extra=wrench_sets(3, 1, 10))
def test_adding_wrenches_never_destroys_closure_planar(w: np.ndarray, extra: np.ndarray) -> None:
    check_adding_wrenches(w, extra)


@settings(max_examples=100, deadline=None)
@given(w=wrench_sets(6, 1, 20), extra=wrench_sets(6, 1, 8))
def test_adding_wrenches_never_destroys_closure_spatial(w: np.ndarray, extra: np.ndarray) -> None:
    check_adding_wrenches(w, extra)


@settings(max_examples=100, deadline=None)
@given(w=st.one_of(wrench_sets(3, 1, 20), wrench_sets(6, 1, 16)))
def test_duplicates_zero_rows_and_order_change_nothing(w: np.ndarray) -> None:
    v = np.vstack([w[::-1], w, np.zeros((3, w.shape[1]))])
    if clear_of_tolerance(w):
        assert sg.force_closure(v) == sg.force_closure(w)
    assert sg.epsilon_quality(v) == pytest.approx(sg.epsilon_quality(w), abs=1e-12)
    # Consistency: ε > 0 only in force closure; in force closure ε > 0 unless it is below the
    # kernel's resolution (1e-13 of the largest wrench), e.g. when one tiny wrench is essential.
    eps = sg.epsilon_quality(w)
    if eps > 0:
        assert sg.force_closure(w)
    elif sg.force_closure(w):
        assert eps == 0.0 and qhull_eps(w) <= 1e-13 * np.abs(w).max() * np.sqrt(w.shape[1])


def test_integer_input_is_accepted() -> None:
    w = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
    assert sg.force_closure(w)
    assert sg.epsilon_quality(w) == pytest.approx(1 / np.sqrt(3))


@pytest.mark.parametrize(
    ("value", "exc", "match"),
    [
        (np.zeros((0, 3)), ValueError, "empty"),
        (np.zeros((5, 4)), ValueError, "3 .*or 6"),
        (np.zeros(6), ValueError, "shape"),
        (np.zeros((2, 5, 3)), ValueError, "shape"),
        (np.array([[np.nan, 0, 0]] * 4), ValueError, "finite"),
        (np.array([[np.inf, 0, 0]] * 4), ValueError, "finite"),
        (np.array([["a", "b", "c"]]), TypeError, "real numbers"),
        ([[1, 2, 3], [4, 5]], TypeError, "numbers"),
    ],
)
def test_bad_input_raises(value: object, exc: type[Exception], match: str) -> None:
    for f in (sg.force_closure, sg.epsilon_quality, sg.closure_margin):
        with pytest.raises(exc, match=match):
            f(value)  # type: ignore[arg-type]


def test_bad_batch_input_raises() -> None:
    with pytest.raises(ValueError, match="shape"):
        sg.force_closure_batch(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="empty"):
        sg.force_closure_batch(np.zeros((4, 0, 3)))
    with pytest.raises(ValueError, match="finite"):
        sg.epsilon_quality_batch(np.full((2, 4, 6), np.nan))
    assert sg.force_closure_batch(np.zeros((0, 4, 3))).shape == (0,)


def test_nguyen_bad_input_raises() -> None:
    p1, n1, p2, n2 = (-1.0, 0.0), (1.0, 0.0), (1.0, 0.0), (-1.0, 0.0)
    assert sg.nguyen_two_contacts(p1, n1, p2, n2, 0.1)
    with pytest.raises(ValueError, match="mu"):
        sg.nguyen_two_contacts(p1, n1, p2, n2, -0.1)
    with pytest.raises(ValueError, match="n1"):
        sg.nguyen_two_contacts(p1, (0, 0), p2, n2, 0.1)
    with pytest.raises(ValueError, match="distinct"):
        sg.nguyen_two_contacts(p1, n1, p1, n2, 0.1)
    with pytest.raises(ValueError, match="p2"):
        sg.nguyen_two_contacts(p1, n1, (1.0, 0.0, 0.0), n2, 0.1)
    with pytest.raises(ValueError, match="finite"):
        sg.nguyen_two_contacts(p1, n1, p2, n2, float("nan"))


@pytest.mark.parametrize("size", [1e9, 1e100, 1e250, 1.49e308])
def test_epsilon_when_one_wrench_is_astronomically_large(size: float) -> None:
    """A wrench of norm up to ~1.8e308 (its squared norm overflows) far out along a fixed
    direction: ε tends to that of the direction's limit, which Qhull gives at size 1e9."""
    far = np.array([-1.49, 0.0, 1.0]) / 1.49
    base = np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    w = np.vstack([base[:2], size * far, base[2:]])
    oracle = qhull_eps(np.vstack([base, 1e9 * far]))
    assert sg.force_closure(w)
    eps = sg.epsilon_quality(w)
    assert eps == pytest.approx(oracle, rel=2e-6)
    assert sg.epsilon_quality_batch(np.stack([w, w])).tolist() == [eps, eps]


@settings(max_examples=60, deadline=None, database=None)
@given(st.integers(0, 2**32 - 1))
def test_epsilon_is_a_lower_bound_when_sizes_span_many_decades(seed: int) -> None:
    """Sizes spanning ~200 decades: pushing the largest wrench 1e190 times further out can only
    grow ε, and the clipped lower bound given then is within 1e-4 of the original ε or above."""
    rng = np.random.default_rng(seed)
    w = rng.normal(size=(10, 3)) * 10.0 ** rng.uniform(0, 12, size=(10, 1))
    if not sg.force_closure(w):
        return
    exact = qhull_eps(w)
    huge = w.copy()
    huge[np.argmax(np.linalg.norm(w, axis=1))] *= 1e190  # pushes one vertex out: ε can only grow
    eps = sg.epsilon_quality(huge)
    assert np.isfinite(eps) and eps > 0.0
    assert eps >= exact * (1 - 2e-4)
