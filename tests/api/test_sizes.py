"""Absurd sizes are refused before anything is allocated; axes in any order and any memory
layout give the same answers."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest
from _audit import W2, call

import softgrasp_rs as sg
from softgrasp_rs.sweep import MODELS, GridTooLargeError

# --- absurd sizes are refused before anything is allocated


@pytest.mark.parametrize(
    "f",
    [
        lambda: sg.sweep(
            np.linspace(0, 1, 10**4), np.linspace(0, 1, 10**4), np.linspace(0, 1, 10**5), radius=3.0
        ),
        lambda: sg.sweep([0.1, 0.2], [0.5] * 10**4, [0.1] * 10**4, max_bytes=10**6, radius=3.0),
        lambda: sg.theta_max(np.linspace(0, 1, 10**6), np.linspace(0, 1, 10**6), radius=3.0),
    ],
    ids=["sweep 9 TiB", "sweep over max_bytes", "theta_max 7 TiB"],
)
def test_oversized_grids_are_refused_up_front(f):
    tracemalloc.start()
    try:
        with pytest.raises(GridTooLargeError, match="max_bytes"):
            call(f)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 64 << 20, f"{peak} bytes allocated before refusing"


def test_grid_too_large_is_a_value_error():
    assert issubclass(GridTooLargeError, ValueError)


@pytest.mark.parametrize("model", MODELS)
def test_unordered_mu_and_s_axes_are_allowed_and_permute_the_result(model):
    # Only θ must be increasing; μ and s may come in any order, with repeats (documented).
    th = np.linspace(0.0, 1.5, 9)
    mu, s = np.array([0.9, 0.2, 0.5, 0.5]), np.array([1.5, 0.0, 0.7, 0.0])
    a = sg.sweep(th, mu, s, model=model, n_points=4, radius=3.0).force_closure
    i, j = np.argsort(mu, kind="stable"), np.argsort(s, kind="stable")
    b = sg.sweep(th, mu[i], s[j], model=model, n_points=4, radius=3.0).force_closure
    np.testing.assert_array_equal(a[:, i][:, :, j], b)
    assert a.any() and not a.all()


@pytest.mark.parametrize(
    "layout",
    [
        lambda a: a.astype(">f8"),
        lambda a: np.repeat(a, 2, axis=0)[::2],
        np.asfortranarray,
        lambda a: a.astype(np.float32).astype(np.float64),
        lambda a: np.require(a, requirements="C").copy().view(np.ndarray),
    ],
    ids=["big-endian", "strided", "fortran", "via float32", "plain copy"],
)
def test_memory_layouts_give_the_same_answers(layout):
    w = layout(W2)
    assert sg.force_closure(w) == sg.force_closure(W2)
    assert sg.epsilon_quality(w) == pytest.approx(sg.epsilon_quality(W2), rel=1e-6)
    np.testing.assert_array_equal(sg.force_closure_batch(np.stack([w, w])), [True, True])
    ro = np.array(w)
    ro.flags.writeable = False
    assert sg.closure_margin(ro) == pytest.approx(sg.closure_margin(W2), rel=1e-6)
    assert sg.sweep(layout(np.array([[0.1, 0.2]]))[0], [0.5], [0.1], radius=3.0).force_closure.all()
