"""Resultant and normal finger forces at the maximum contact angle (thesis section 7.1).

Eq. 28–29 (resultant-cone model) and eq. 30 (centre-point model, Coulomb's law with one cone
at the centre of the arc). Every function returns the force on **one finger** of a grasp in
which ``fingers`` fingers share the weight W of the cylinder equally.

Which convention reproduces which printed number:

- Eq. 28 is printed with the two-finger factor (W / 2 sin ...): ``fingers=2`` gives Table 5
  (0.390 N / 0.316 N for 30A, 0.395 N / 0.289 N for 15A) with W = 0.0255 kg × 9.81 = 0.2502 N.
- Eq. 30 is printed for one finger (W + N sin θ = μ N cos θ), but the thesis's numbers
  (0.251 N for 30A, 0.198 N for 15A, appendix 8's 0.2512 N and 0.1977 N, and the 29.9° of
  section 7.1) use two fingers: ``fingers=2``. ``fingers=1`` (eq. 30 as printed) gives twice
  that (0.502 N, 0.395 N).
- The text's "weight force of approximately 0.245 N" is not what any printed force uses:
  all of them need W = 0.2502 N.

Angles in radians, forces in newtons, ``arc_length`` in the unit of ``radius``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, integer, non_negative, positive
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference.cones import friction_half_angle
from softgrasp_rs.reference.theta_max import theta_max_top

__all__ = [
    "centre_point_normal_force",
    "centre_point_slip_angle",
    "resultant_cone_normal_force",
    "resultant_force",
]


def _fingers(fingers: int) -> int:
    return integer("fingers", fingers, 1)


def resultant_force(
    weight: ArrayLike,
    mu: ArrayLike,
    theta_max: ArrayLike,
    arc_length: ArrayLike,
    radius: ArrayLike,
    *,
    fingers: int = 2,
) -> NDArray[np.float64]:
    """Resultant contact force R on one finger, resultant-cone model (eq. 28).

    R = W / (fingers · sin(α − ω − θ_max)), α = atan μ, ω = s/(2R). At θ_max the resultant
    lies on the upper edge of the resultant cone; α − ω − θ_max is that edge's angle below
    the horizontal inward normal. The printed eq. 28 is ``fingers=2``.

    Args:
        weight: weight W of the object in N (≥ 0).
        mu: coefficient of static friction (≥ 0).
        theta_max: contact angle θ_max of the arc centre above the horizontal, radians.
        arc_length: contact arc length s (0 ≤ s ≤ 2πR); radius: object radius R > 0.
        fingers: number of fingers sharing W (keyword).

    Raises:
        ValueError: bad input, or α − ω − θ_max ≤ 0 (no friction left to hold the weight).
    """
    w = non_negative("weight", weight)
    theta = finite("theta_max", as_float_array("theta_max", theta_max))
    edge = theta_max_top(mu, arc_length, radius) - theta  # α − ω − θ_max
    if np.any(edge <= 0):
        raise ArgumentError(
            "theta_max must be below atan(mu) - arc_length/(2*radius): the resultant cone "
            "cannot hold the weight there (eq. 28 has no finite force)"
        )
    return w / (_fingers(fingers) * np.sin(edge))


def resultant_cone_normal_force(
    weight: ArrayLike,
    mu: ArrayLike,
    theta_max: ArrayLike,
    arc_length: ArrayLike,
    radius: ArrayLike,
    *,
    fingers: int = 2,
) -> NDArray[np.float64]:
    """Normal force N on one finger, resultant-cone model: N = R cos(α − ω) (eq. 29).

    R from :func:`resultant_force` (eq. 28); α − ω = atan μ − s/(2R) is the half-angle of
    the resultant cone. Arguments as in :func:`resultant_force`.
    """
    r = resultant_force(weight, mu, theta_max, arc_length, radius, fingers=fingers)
    return r * np.cos(theta_max_top(mu, arc_length, radius))


def centre_point_normal_force(
    weight: ArrayLike, mu: ArrayLike, theta_max: ArrayLike, *, fingers: int = 2
) -> NDArray[np.float64]:
    """Normal force N on one finger, centre-point cone at the limit of slipping (eq. 30).

    fingers · N (μ cos θ − sin θ) = W. Eq. 30 as printed (W + N sin θ = μ N cos θ) is
    ``fingers=1``; the thesis's numbers (0.251 N, 0.198 N) are ``fingers=2``.

    Raises:
        ValueError: bad input, or θ ≥ atan μ (outside the cone: no normal force suffices).
    """
    w = non_negative("weight", weight)
    theta = finite("theta_max", as_float_array("theta_max", theta_max))
    alpha = friction_half_angle(mu)
    if np.any(theta >= alpha):
        raise ArgumentError("theta_max must be below atan(mu): beyond it no normal force holds W")
    mu_a = np.tan(alpha)
    return w / (_fingers(fingers) * (mu_a * np.cos(theta) - np.sin(theta)))


def centre_point_slip_angle(
    weight: ArrayLike, mu: ArrayLike, normal_force: ArrayLike, *, fingers: int = 2
) -> NDArray[np.float64]:
    """Largest contact angle θ held by a given normal force: eq. 30 solved for θ.

    fingers · N (μ cos θ − sin θ) = W ⇔ √(1+μ²) cos(θ + atan(1/μ)) = W/(fingers · N), so
    θ = acos(W / (fingers N √(1+μ²))) − atan(1/μ). Section 7.1: 15A (μ = 1.1509) held by the
    30A normal force 0.251 N gives ≈ 29.9°, with ``fingers=2`` and W = 0.2502 N.

    Raises:
        ValueError: bad input, or the force cannot hold W even at θ = 0 (N μ fingers < W).
    """
    w = non_negative("weight", weight)
    n = positive("normal_force", normal_force)
    alpha = friction_half_angle(mu)
    mu_a = np.tan(alpha)
    ratio = w / (_fingers(fingers) * n * np.sqrt(1.0 + mu_a**2))
    if np.any(ratio > np.sin(alpha)):
        raise ArgumentError("normal_force too small: it cannot hold the weight even at theta = 0")
    return np.arccos(ratio) - (0.5 * np.pi - alpha)
