"""The kernel's map calls with ``check_only``: every argument (and ``out``) checked, nothing
computed or written, no progress reported."""

from __future__ import annotations

import numpy as np
import pytest

from softgrasp_rs import _core, errors

TH, MU, S = np.linspace(0.1, 1.0, 4), np.linspace(0.2, 1.0, 3), np.linspace(0.1, 1.0, 2)


@pytest.mark.parametrize("model", ["centre", "set_of_cones", "elastic_patch"])
def test_check_only_writes_nothing_and_reports_no_progress(model):
    calls: list[int] = []
    out = np.ones((4, 3, 2), dtype=np.bool_)
    _core.sweep(out, TH, MU, S, 3.0, model, 4, None, lambda d, t: calls.append(d), None, True)
    assert out.all() and calls == []
    tmax = np.full((3, 2), 7.0)
    _core.theta_max_map(
        tmax, MU, S, 3.0, model, 1e-6, 4, None, lambda d, t: calls.append(d), None, True
    )
    assert (tmax == 7.0).all() and calls == []
    # without check_only the same calls fill them (and report progress)
    _core.sweep(out, TH, MU, S, 3.0, model, 4, None, lambda d, t: calls.append(d))
    assert not out.all() and calls[-1] == out.size


def test_check_only_checks_a_given_out_and_accepts_none():
    _core.sweep(None, TH, MU, S, 3.0, "centre", 4, check_only=True)
    _core.theta_max_map(None, MU, S, 3.0, "centre", 1e-6, 4, check_only=True)
    with pytest.raises(errors.ArgumentError, match="out"):
        _core.sweep(np.zeros((4, 3), np.bool_), TH, MU, S, 3.0, "centre", 4, check_only=True)
    with pytest.raises(errors.ArgumentError, match="out"):
        _core.theta_max_map(np.zeros((2, 3)), MU, S, 3.0, "centre", 1e-6, 4, check_only=True)
    # the arguments are checked as a real call checks them
    with pytest.raises(errors.ArgumentError, match="radius"):
        _core.sweep(None, TH, MU, S, -3.0, "centre", 4, check_only=True)


def test_a_real_call_needs_out():
    with pytest.raises(errors.ArgumentError, match="out"):
        _core.sweep(None, TH, MU, S, 3.0, "centre", 4)
    with pytest.raises(errors.ArgumentError, match="out"):
        _core.theta_max_map(None, MU, S, 3.0, "centre", 1e-6, 4)
