"""Contact deformation: Hertz (eq. 14–15) and the Winkler foundation (eq. 16).

Units: forces in N, lengths in one consistent unit (the thesis uses cm), pressures in
N/length², elastic moduli in N/length², Winkler stiffness in N/length³ (pressure per
deflection).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, non_negative, positive
from softgrasp_rs.errors import ArgumentError

__all__ = [
    "effective_modulus",
    "effective_radius",
    "hertz_contact_radius",
    "hertz_max_pressure",
    "hertz_pressure",
    "hertz_radius_scaling",
    "winkler_pressure",
]


def hertz_radius_scaling(
    normal_force: ArrayLike, reference_force: ArrayLike, reference_radius: ArrayLike
) -> NDArray[np.float64]:
    """Eq. 14, a ∝ N^(1/3): the contact radius at force N from one measured pair.

    ``a = a_ref · (N / N_ref)^(1/3)``.
    """
    n = non_negative("normal_force", normal_force)
    n_ref = positive("reference_force", reference_force)
    a_ref = non_negative("reference_radius", reference_radius)
    return a_ref * np.cbrt(n / n_ref)


def effective_radius(radius_1: ArrayLike, radius_2: ArrayLike) -> NDArray[np.float64]:
    """Hertz's effective radius ``R* = (1/R_1 + 1/R_2)^(-1)`` (use ``np.inf`` for a plane)."""
    r1 = positive("radius_1", as_float_array("radius_1", radius_1).clip(max=np.finfo(float).max))
    r2 = positive("radius_2", as_float_array("radius_2", radius_2).clip(max=np.finfo(float).max))
    return 1.0 / (1.0 / r1 + 1.0 / r2)


def effective_modulus(
    young_1: ArrayLike, poisson_1: ArrayLike, young_2: ArrayLike, poisson_2: ArrayLike
) -> NDArray[np.float64]:
    """Hertz's effective modulus ``1/E* = (1 − ν_1²)/E_1 + (1 − ν_2²)/E_2``.

    A rigid body has ``E = np.inf``; Poisson ratios must lie in [0, 0.5].
    """
    e1 = positive("young_1", as_float_array("young_1", young_1).clip(max=np.finfo(float).max))
    e2 = positive("young_2", as_float_array("young_2", young_2).clip(max=np.finfo(float).max))
    nus = []
    for name, nu in (("poisson_1", poisson_1), ("poisson_2", poisson_2)):
        v = non_negative(name, nu)
        if np.any(v > 0.5):
            raise ArgumentError(f"{name} (Poisson's ratio) must lie in [0, 0.5], got max {v.max()}")
        nus.append(v)
    return 1.0 / ((1.0 - nus[0] ** 2) / e1 + (1.0 - nus[1] ** 2) / e2)


def hertz_contact_radius(
    normal_force: ArrayLike, radius: ArrayLike, modulus: ArrayLike
) -> NDArray[np.float64]:
    """Hertz radius of two spheres' circular contact, ``a = (3 N R* / (4 E*))^(1/3)``.

    The classical form of eq. 14's ``a ∝ N^(1/3)`` (the thesis prints only the
    proportionality).

    Args:
        normal_force: N ≥ 0, newtons.
        radius: effective radius R* > 0 (:func:`effective_radius`).
        modulus: effective modulus E* > 0 (:func:`effective_modulus`).
    """
    n = non_negative("normal_force", normal_force)
    r = positive("radius", radius)
    e = positive("modulus", modulus)
    return np.cbrt(3.0 * n * r / (4.0 * e))


def hertz_max_pressure(force: ArrayLike, contact_radius: ArrayLike) -> NDArray[np.float64]:
    """Eq. 15: the peak Hertz pressure at the centre of a circular contact, 3F/(2πa²)."""
    f = non_negative("force", force)
    a = positive("contact_radius", contact_radius)
    return 3.0 * f / (2.0 * np.pi * a**2)


def hertz_pressure(
    distance: ArrayLike, force: ArrayLike, contact_radius: ArrayLike
) -> NDArray[np.float64]:
    """Hertz's semi-elliptic pressure (after eq. 15): ``P_max √(1 − ρ²/a²)``, 0 for ρ ≥ a.

    Args:
        distance: distance ρ from the contact centre (any sign; |ρ| is used).
        force: total normal force F ≥ 0 (its integral over the disk of radius a is F).
        contact_radius: a > 0.
    """
    rho = finite("distance", as_float_array("distance", distance))
    a = positive("contact_radius", contact_radius)
    p_max = hertz_max_pressure(force, a)
    return p_max * np.sqrt(np.clip(1.0 - (rho / a) ** 2, 0.0, None))


def winkler_pressure(
    deflection: ArrayLike, stiffness: ArrayLike, *, tensionless: bool = True
) -> NDArray[np.float64]:
    """Eq. 16, the Winkler foundation: restoring pressure ``q = k w``.

    Args:
        deflection: local deflection (compression) w of the foundation, length.
        stiffness: foundation modulus k ≥ 0, pressure per unit deflection.
        tensionless: a contact cannot pull, so by default ``q = k · max(w, 0)``; pass
            False for the literal linear law q = k w.
    """
    w = finite("deflection", as_float_array("deflection", deflection))
    k = non_negative("stiffness", stiffness)
    return k * (np.clip(w, 0.0, None) if tensionless else w)
