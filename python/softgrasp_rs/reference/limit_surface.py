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
from softgrasp_rs.errors import ArgumentError

__all__ = [
    "TEXTBOOK_TORSION",
    "limit_surface_value",
    "patch_support",
    "torsion_flat_disc",
    "torsion_symmetric_patch",
    "within_limit_surface",
]

#: τ_max / (μ N a) on a flat circular patch of radius a under each pressure profile
#: (Johnson, *Contact Mechanics*, 1985, §5.8): uniform 2/3, Hertz 3π/16, paraboloidal 8/15.
TEXTBOOK_TORSION = {"uniform": 2.0 / 3.0, "hertz": 3.0 * np.pi / 16.0, "paraboloidal": 8.0 / 15.0}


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


def torsion_flat_disc(profile: str, radius: float, mu: float, normal_force: float) -> float:
    """τ_max = μ N ∫ p(ρ) ρ dA / ∫ p dA on a flat disc of radius a: ``TEXTBOOK_TORSION[profile]
    · μ N a`` (``"uniform"``, ``"hertz"`` for ``√(1 − ρ²/a²)``, ``"paraboloidal"`` for
    ``1 − ρ²/a²``, Winkler's foundation under a sphere)."""
    if profile not in TEXTBOOK_TORSION:
        raise ArgumentError(f"profile must be one of {tuple(TEXTBOOK_TORSION)}, got {profile!r}")
    return TEXTBOOK_TORSION[profile] * mu * normal_force * radius


def _frame(points, normals, weights):
    w = np.asarray(weights, dtype=np.float64)
    w = w / w.sum()
    x = np.asarray(points, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    c = w @ x
    m = w @ n
    nbar = m / np.linalg.norm(m)
    return x, n, w, c, nbar


def torsion_symmetric_patch(points, normals, weights, mu: float, normal_force: float) -> float:
    """``μ N Σ w_i |P_i (n̄ × (x_i − c))|``: τ_max of a patch symmetric about its mean normal
    ``n̄`` through its centre of pressure ``c = Σ w_i x_i`` (then the tangential force
    multiplier of the exact program is 0), ``P_i = I − n_i n_iᵀ``. On a flat patch it is the
    classic ``μ Σ p_i r_i``."""
    x, n, w, c, nbar = _frame(points, normals, weights)
    t = np.cross(nbar, x - c)
    pt = t - n * np.sum(n * t, axis=1, keepdims=True)
    return float(mu * normal_force * w @ np.linalg.norm(pt, axis=1))


def patch_support(points, normals, weights, mu, normal_force, e1, e2, direction):
    """Support function ``h(d) = μN Σ w_i |P_i (d_x e_1 + d_y e_2 + d_τ n̄ × (x_i − c))|`` of a
    patch's friction loads ``(f_x, f_y, τ_n)`` (each sample's Coulomb disc of radius
    ``μ N w_i`` in its tangent plane, Minkowski-summed)."""
    x, n, w, c, nbar = _frame(points, normals, weights)
    d = np.asarray(direction, dtype=np.float64)
    g = d[0] * np.asarray(e1) + d[1] * np.asarray(e2) + d[2] * np.cross(nbar, x - c)
    pg = g - n * np.sum(n * g, axis=1, keepdims=True)
    return float(mu * normal_force * w @ np.linalg.norm(pg, axis=1))
