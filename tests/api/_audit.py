"""Helpers the API audits share: hostile floats, a planar grasp in force closure, and a call
that turns a Rust panic into a clear test failure."""

from __future__ import annotations

import pytest

import softgrasp_rs as sg

NAN, INF = float("nan"), float("inf")
W2 = sg.thesis.grasp_wrenches_2d(
    0.2, 0.5, 0.5, n_points=4, radius=3.0
)  # a planar grasp in force closure


def call(f):
    """Run ``f``; re-raise a PanicException as a test failure with a clear message."""
    try:
        return f()
    except (ValueError, TypeError):
        raise
    except BaseException as exc:
        if type(exc).__name__ == "PanicException":
            pytest.fail(f"Rust panic crossed into Python: {exc}")
        raise
