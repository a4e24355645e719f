"""The Rust closed forms of θ_max (eq. 19, 21, 22, 31, 32) against the NumPy reference."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

import softgrasp_rs as sg
from softgrasp_rs import reference as ref

R = 3.0
SYMMETRIC = {
    "centre": lambda mu, s: ref.theta_max_centre(mu) + 0.0 * s,
    "top": lambda mu, s: ref.theta_max_top(mu, s, R),
    "bottom": lambda mu, s: ref.theta_max_bottom(mu, s, R),
}
ASYMMETRIC = {
    "centre": lambda mu, s: ref.theta_max_asymmetric_centre(mu) + 0.0 * s,
    "bottom": lambda mu, s: ref.theta_max_asymmetric_bottom(mu, s, R),
}


@pytest.mark.parametrize("model", sorted(SYMMETRIC))
def test_symmetric_grid_matches_reference(model: str) -> None:
    mu = np.linspace(0.0, 2.0, 201)[:, None]
    s = np.linspace(0.0, 2.0, 51)[None, :]
    got = sg.thesis.theta_max_closed_form(mu, s, R, model)
    assert got.shape == (201, 51)
    np.testing.assert_allclose(got, SYMMETRIC[model](mu, s), rtol=0, atol=1e-15)


@pytest.mark.parametrize("model", sorted(ASYMMETRIC))
def test_asymmetric_matches_reference(model: str) -> None:
    mu = np.linspace(0.0, 2.0, 101)
    s = np.linspace(0.0, 1.0, 101)
    got = sg.thesis.theta_max_closed_form(mu, s, R, model, asymmetric=True)
    np.testing.assert_allclose(got, ASYMMETRIC[model](mu, s), rtol=0, atol=1e-15)


def test_thesis_table_8() -> None:
    # Thesis section 7.3 / table 8: mu = 0.8310 and 1.1509, s = 0.39919 and 0.63380 cm, R = 3 cm.
    mu = np.array([0.8310, 1.1509])
    s = np.array([0.39919, 0.63380])
    printed = {
        "centre": [39.7, 49.0],
        "bottom": [43.5, 55.1],
        "top": [35.9, 43.0],
    }
    for model, degrees in printed.items():
        got = np.degrees(sg.thesis.theta_max_closed_form(mu, s, R, model))
        np.testing.assert_allclose(got, degrees, atol=0.05)


@given(
    st.floats(0.0, 10.0),
    st.floats(0.0, 5.0),
    st.floats(0.5, 10.0),
)
def test_ordering_top_centre_bottom(mu: float, s: float, radius: float) -> None:
    assume(s <= 2.0 * np.pi * radius)
    top, centre, bottom = (
        float(sg.thesis.theta_max_closed_form(mu, s, radius, m))
        for m in ("top", "centre", "bottom")
    )
    assert top <= centre <= bottom


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"mu": -0.1}, "mu"),
        ({"mu": float("nan")}, "finite"),
        ({"mu": 0.5, "arc_length": 19.0}, "circumference"),
        ({"mu": 0.5, "radius": 0.0}, "radius"),
        ({"mu": 0.5, "model": "middle"}, "unknown model"),
        ({"mu": "abc"}, "real numbers"),
    ],
)
def test_bad_input_is_a_clear_error(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises((ValueError, TypeError), match=message):
        # arc_length and radius have no defaults (no thesis defaults in the general API).
        sg.thesis.theta_max_closed_form(**{"arc_length": 0.0, "radius": 3.0, **kwargs})  # type: ignore[arg-type]
