"""θ_max: the largest contact angle still in force closure (Nguyen's two-finger condition).

Thesis section 4.2 (eq. 19–22), appendix 4 (eq. 37–39), section 8 (eq. 31–32) and
appendix 9 (eq. 45–46).

Conventions. All angles are in radians, measured from the horizontal mid-plane of the
cylinder (disk of radius ``R``) up to the *centre point* of the contact arc. ``arc_length``
is the contact arc length ``s`` seen in 2-D, in the same length unit as ``radius`` (the
thesis uses cm and R = 3 cm). Every function broadcasts over NumPy arrays.

The symmetric grasp (chapter 4) holds the disk with two fingers placed mirror-symmetrically
at angle θ above the horizontal. The asymmetric grasp (chapter 8) keeps the right finger on
the horizontal and raises the left one.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import non_negative, positive
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference.cones import friction_half_angle

__all__ = [
    "theta_max_asymmetric_bottom",
    "theta_max_asymmetric_centre",
    "theta_max_bottom",
    "theta_max_centre",
    "theta_max_top",
]


def _arc_over_radius(arc_length: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """s/R, after checking 0 ≤ s ≤ 2πR and R > 0 (broadcast together)."""
    s = non_negative("arc_length", arc_length)
    r = positive("radius", radius)
    s, r = np.broadcast_arrays(s, r)
    too_long = s > 2.0 * np.pi * r
    if np.any(too_long):
        worst = s[too_long].flat[0]
        circ = (2.0 * np.pi * r[too_long]).flat[0]
        raise ArgumentError(
            f"arc_length must not exceed the circumference 2*pi*R = {circ:.6g} "
            f"(same unit as radius), got {worst:.6g}"
        )
    return s / r


def theta_max_centre(mu: ArrayLike) -> NDArray[np.float64]:
    """Centre-point model of the symmetric grasp: θ_max = atan μ (eq. 19, eq. 37).

    Args:
        mu: coefficient of static friction, ≥ 0 (scalar or array).

    Returns:
        θ_max in radians, same shape as ``mu``.
    """
    return friction_half_angle(mu)


def theta_max_top(mu: ArrayLike, arc_length: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """Top-point model of the symmetric grasp: θ_max = atan μ − s/(2R) (eq. 21, eq. 39).

    The cone at the top end of the arc (angle θ + s/2R on the disk) is the first to break
    Nguyen's condition.

    Args:
        mu: coefficient of static friction, ≥ 0.
        arc_length: contact arc length s, 0 ≤ s ≤ 2πR (unit of ``radius``).
        radius: object radius R > 0 (thesis: 3 cm).

    Returns:
        θ_max in radians, broadcast shape of the inputs. May be negative for long arcs.
    """
    alpha = friction_half_angle(mu)
    return alpha - 0.5 * _arc_over_radius(arc_length, radius)


def theta_max_bottom(
    mu: ArrayLike, arc_length: ArrayLike, radius: ArrayLike
) -> NDArray[np.float64]:
    """Bottom-point (set-of-cones) model of the symmetric grasp: θ_max = atan μ + s/(2R).

    Eq. 22 and appendix 4.2 eq. 38: the bottom point of the arc sits at θ_bottom = α when
    Nguyen's condition is last met, and the arc centre is half an arc, s/(2R), above it.

    Arguments as in :func:`theta_max_top`; θ_max in radians, broadcast shape of the inputs.
    """
    alpha = friction_half_angle(mu)
    return alpha + 0.5 * _arc_over_radius(arc_length, radius)


def theta_max_asymmetric_centre(mu: ArrayLike) -> NDArray[np.float64]:
    """Centre-point model of the asymmetric grasp: θ_max = 2α = 2 atan μ (eq. 31, eq. 45).

    The right finger stays on the horizontal; θ_max is the angle of the left finger's arc
    centre above the horizontal.
    """
    return 2.0 * friction_half_angle(mu)


def theta_max_asymmetric_bottom(
    mu: ArrayLike, arc_length: ArrayLike, radius: ArrayLike
) -> NDArray[np.float64]:
    """Bottom-point model of the asymmetric grasp: θ_max = 2 atan μ + s/R (eq. 32, eq. 46).

    Eq. 32 is printed as ``2α + S/r`` and appendix 9 eq. 46 as ``2α + s/R``; both mean the
    contact arc length over the *object* radius. Table 9 (30A: 79.5° → 87.7° with
    s = 0.430 cm; 15A: 98.0° → 109.4° with s = 0.596 cm) is reproduced with s/R and
    R = 3 cm, i.e. a full s/R (not s/2R as in the symmetric eq. 22).

    Arguments as in :func:`theta_max_top`; θ_max in radians, broadcast shape of the inputs.
    """
    alpha = friction_half_angle(mu)
    return 2.0 * alpha + _arc_over_radius(arc_length, radius)
