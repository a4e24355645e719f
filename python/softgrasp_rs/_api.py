"""The θ_max closed forms' Python front: coercion and broadcasting, then one kernel call.

The kernel (``_core``) checks every value."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import broadcast, scalar

CLOSED_FORM_MODELS: tuple[str, ...] = _core.CLOSED_FORM_MODELS


def theta_max_closed_form(
    mu: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "bottom",
    *,
    asymmetric: bool = False,
) -> NDArray[np.float64]:
    """θ_max (radians) of the thesis's closed forms, computed by the Rust kernel.

    Symmetric grasp: centre eq. 19 (atan μ), top eq. 21 (atan μ − s/2R), bottom eq. 22
    (atan μ + s/2R). ``asymmetric=True``: eq. 31 (2 atan μ) and eq. 32 (2 atan μ + s/R).

    Args:
        mu: coefficient of static friction (>= 0), scalar or array.
        arc_length: contact arc length s, same length unit as ``radius``; broadcasts with mu.
        radius: object radius R > 0, a single number (the thesis: ``thesis.RADIUS``, 3 cm).
        model: ``"centre"``, ``"top"`` or ``"bottom"``.
        asymmetric: use the one-finger-fixed grasp of section 8.
    """
    # The model name and every value (μ ≥ 0, 0 ≤ s ≤ 2πR, R > 0) are checked by the kernel.
    shape, (m, s) = broadcast(mu=mu, arc_length=arc_length)
    r = scalar("radius", radius)
    return _core.theta_max_closed_form(m, s, r, model, asymmetric).reshape(shape)
