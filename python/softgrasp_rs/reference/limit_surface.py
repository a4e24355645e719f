"""The friction limit surface of a soft contact (eq. 9, figure 9).

The ellipsoid ``F_x²/(F_t)max² + F_y²/(F_t)max² + τ²/τ_max² = 1`` bounds the friction
forces and the torque about the normal that a soft contact can carry before slipping
(Xydias & Kao, 1999). ``(F_t)max = μ N`` is Coulomb's bound (eq. 4); ``τ_max`` the largest
torsional friction (in the thesis's notation ``γ N``, eq. 6). Forces in N, torques in
N·length, consistent with ``tau_max``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, positive

__all__ = ["limit_surface_value", "within_limit_surface"]


def limit_surface_value(
    fx: ArrayLike, fy: ArrayLike, tau: ArrayLike, ft_max: ArrayLike, tau_max: ArrayLike
) -> NDArray[np.float64]:
    """The left-hand side of eq. 9: ``(F_x² + F_y²)/(F_t)max² + τ²/τ_max²``.

    1 on the limit surface, < 1 inside (no slip), > 1 outside (slip). With τ = 0 it is
    Coulomb's circle ``√(F_x² + F_y²) = (F_t)max`` (the thesis's remark after eq. 9).

    Args:
        fx, fy: friction force components, N.
        tau: torque about the contact normal, N·length.
        ft_max: largest friction force (F_t)max > 0, N (μ N).
        tau_max: largest torsional friction τ_max > 0, N·length.

    Returns:
        Broadcast array of the ellipsoid's value.
    """
    x = finite("fx", as_float_array("fx", fx))
    y = finite("fy", as_float_array("fy", fy))
    t = finite("tau", as_float_array("tau", tau))
    f_max = positive("ft_max", ft_max)
    t_max = positive("tau_max", tau_max)
    return (x**2 + y**2) / f_max**2 + t**2 / t_max**2


def within_limit_surface(
    fx: ArrayLike, fy: ArrayLike, tau: ArrayLike, ft_max: ArrayLike, tau_max: ArrayLike
) -> NDArray[np.bool_]:
    """True where the friction load lies inside or on the limit surface of eq. 9 (≤ 1)."""
    return limit_surface_value(fx, fy, tau, ft_max, tau_max) <= 1.0
