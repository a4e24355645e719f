"""Issue 9, "one source of truth": every check lives in the kernel, so the compiled module
``_core`` refuses bad input with the same messages as the public API, and the constants the
Python layer shows are the kernel's."""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import _core

NAN = float("nan")


@pytest.mark.parametrize(
    ("wrenches", "message"),
    [
        (
            np.zeros(3),
            r"wrenches must have shape \(M, 3\) or \(M, 6\), got an array of shape \(3,\)",
        ),
        (np.zeros((5, 4)), "rows of 3 .* or 6 .* entries, got 4"),
        (np.zeros((0, 6)), r"empty wrench set \(M = 0\)"),
        (np.array([[0.0, NAN, 0.0]]), "wrenches must be finite, got NaN in row 0"),
    ],
)
def test_compiled_closure_checks_shapes_like_the_api(wrenches, message):
    for f in (sg.force_closure, _core.force_closure, _core.epsilon_quality, _core.closure_margin):
        with pytest.raises(ValueError, match=message):
            f(wrenches)


def test_compiled_batch_checks_shapes_like_the_api():
    for f in (sg.force_closure_batch, _core.force_closure_batch, _core.epsilon_quality_batch):
        with pytest.raises(ValueError, match=r"\(B, M, 3\) or \(B, M, 6\)"):
            f(np.zeros((4, 3)))
        with pytest.raises(ValueError, match="empty wrench set"):
            f(np.zeros((0, 0, 3)))
    assert _core.force_closure_batch(np.zeros((0, 4, 3))).shape == (0,)


def test_compiled_closure_reads_any_layout_in_row_order():
    w = sg.grasp_wrenches_2d(0.2, 0.5, 0.5, 3.0, n_points=4)
    for layout in (np.asfortranarray(w), np.repeat(w, 2, axis=0)[::2]):
        assert _core.epsilon_quality(layout) == _core.epsilon_quality(w)
    with pytest.raises(TypeError, match="float64"):
        _core.force_closure(w.astype(np.float32))


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (((0, 0), (1, 0), (1, 0), (-1, 0), -0.5), "mu must be >= 0"),
        (((0, 0), (1, 0), (1, 0), (-1, 0), NAN), "mu must be finite"),
        (((0, 0), (0, 0), (1, 0), (-1, 0), 0.5), "n1 must be a non-zero normal vector"),
        (((1, 0), (1, 0), (1, 0), (-1, 0), 0.5), "p1 and p2 must be distinct contact points"),
        (((0, NAN), (1, 0), (1, 0), (-1, 0), 0.5), "p1 must be finite"),
    ],
)
def test_nguyen_refuses_bad_input_in_the_kernel(args, message):
    # The kernel used to answer False here, while the Python layer raised.
    for f in (sg.nguyen_two_contacts, _core.nguyen_two_contacts):
        with pytest.raises(ValueError, match=message):
            f(*args)
    assert not sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), 0.0)
    assert sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), 0.1)


def test_fc_tol_is_the_kernels():
    assert sg.FC_TOL == _core.closure_tolerance() == 1e-9
    assert not math.isnan(sg.FC_TOL)
