"""The experiment's measurement formulas: μ from an incline, angles and arc lengths from heights.

Thesis section 5.2 (eq. 23), section 5.3 (eq. 24–27), appendix 6 (eq. 40–44), section 6
(Table 4's standard errors) and appendix 8 (scale readings, figure 38).

Conventions: angles in radians; heights ``d`` are signed distances (above > 0) from the
horizontal mid-line of the cylinder's cross-section (radius ``R``) to a contact point, in
the unit of ``radius`` (the thesis: cm, R = 3 cm). Every function broadcasts over arrays.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, non_negative, positive
from softgrasp_rs.errors import ArgumentError

__all__ = [
    "arc_length_from_heights",
    "contact_angle",
    "grams_from_newtons",
    "mid_angle",
    "mu_from_incline",
    "percentage_error",
    "scale_normal_force",
    "standard_error",
    "weight_force",
]

#: standard gravity used by the thesis (0.3159 N = 32.20 g, appendix 8), m/s²
GRAVITY = 9.81


def mu_from_incline(angle: ArrayLike) -> NDArray[np.float64]:
    """Coefficient of static friction from the incline angle just before sliding (eq. 23).

    μ = tan θ. Table 10 averages μ over trials as the mean of tan θ_i, which is what its
    printed 0.8310 (30A) and 1.1509 (15A) are (tan of the mean angle would give 0.8292, 1.1504).

    Args:
        angle: incline angle θ in radians, 0 ≤ θ < π/2.
    """
    theta = non_negative("angle", angle)
    if np.any(theta >= np.pi / 2):
        raise ArgumentError(f"angle must be < pi/2 rad (90°), got max {theta.max()}")
    return np.tan(theta)


def _heights(name: str, d: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """d/R after checking R > 0 and |d| ≤ R (a point on the cross-section)."""
    h = finite(name, as_float_array(name, d))
    r = positive("radius", radius)
    ratio = h / r
    if np.any(np.abs(ratio) > 1.0):
        raise ArgumentError(f"{name} must satisfy |d| <= radius (a point on the cylinder)")
    return ratio


def contact_angle(height: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """Angle above the horizontal of a contact point at height ``d``: asin(d/R).

    Eq. 25 (θ_top, from d1), eq. 26 (θ_bottom, from d2), eq. 40 (the PLA point contact,
    appendix 6: d = 0.3528 cm → 0.1179 rad = 6.754°), eq. 41–42.

    Args:
        height: signed height d of the point above the mid-line, |d| ≤ R.
        radius: cylinder radius R > 0, same unit as ``height``.
    """
    return np.arcsin(_heights("height", height, radius))


def mid_angle(d1: ArrayLike, d2: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """Angle of the centre of the contact arc: (θ_top + θ_bottom)/2 (eq. 27, eq. 43).

    Args:
        d1: height of the top point of the arc; d2: height of the bottom point (|d| ≤ R).
        radius: cylinder radius R > 0.
    """
    return 0.5 * (contact_angle(d1, radius) + contact_angle(d2, radius))


def arc_length_from_heights(d1: ArrayLike, d2: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """Contact arc length s = R (asin(d1/R) − asin(d2/R)) (eq. 24, eq. 44).

    Args:
        d1: height of the top point of the arc; d2: of the bottom point; d2 ≤ d1, |d| ≤ R.
        radius: cylinder radius R > 0.

    Returns:
        s in the unit of ``radius`` (≥ 0).
    """
    top = contact_angle(d1, radius)
    bottom = contact_angle(d2, radius)
    if np.any(top < bottom):
        raise ArgumentError("d1 (top of the arc) must be >= d2 (bottom of the arc)")
    return np.asarray(radius, dtype=np.float64) * (top - bottom)


def standard_error(values: ArrayLike, axis: int = -1) -> NDArray[np.float64]:
    """Standard error of the mean: sample standard deviation (n − 1) over √n.

    Section 6 ("the standard error (SE) of the population", Table 4) and appendix 8. Table 4's
    error bars are the SE of the 20 per-trial averages (both fingers averaged per trial).

    Args:
        values: at least two finite samples along ``axis``.
    """
    x = finite("values", as_float_array("values", values))
    n = x.shape[axis] if x.ndim else 1
    if n < 2:
        raise ArgumentError(f"standard_error needs at least 2 values along axis {axis}, got {n}")
    return np.std(x, axis=axis, ddof=1) / np.sqrt(n)


def weight_force(mass: ArrayLike, gravity: float = GRAVITY) -> NDArray[np.float64]:
    """Weight W = m g in newtons, from a mass in kg (section 7.1: 0.0255 kg → 0.2502 N)."""
    return non_negative("mass", mass) * float(positive("gravity", gravity))


def scale_normal_force(
    scale_mass_g: ArrayLike, fingertip_mass_g: ArrayLike, gravity: float = GRAVITY
) -> NDArray[np.float64]:
    """Normal force (N) from a scale reading that includes the fingertip (figure 38).

    N = (m_scale − m_fingertip) g, masses in grams (appendix 8: fingertip 2.38 g).
    """
    m = non_negative("scale_mass_g", scale_mass_g)
    tip = non_negative("fingertip_mass_g", fingertip_mass_g)
    return (m - tip) * 1e-3 * float(positive("gravity", gravity))


def grams_from_newtons(force: ArrayLike, gravity: float = GRAVITY) -> NDArray[np.float64]:
    """A force in newtons as the scale reading in grams (appendix 8: 0.3159 N = 32.20 g)."""
    return (
        finite("force", as_float_array("force", force)) / float(positive("gravity", gravity)) * 1e3
    )


def percentage_error(reference: ArrayLike, measured: ArrayLike) -> NDArray[np.float64]:
    """Relative difference 100 |reference − measured| / reference, in percent (section 7.1).

    Used by the thesis for the test arc lengths against the slipping-experiment arc lengths
    (5.01 %, 5.67 %, 16.04 %, 19.09 %).
    """
    ref = positive("reference", reference)
    meas = finite("measured", as_float_array("measured", measured))
    return 100.0 * np.abs(ref - meas) / ref
