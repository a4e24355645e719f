"""Friction cones: Coulomb (eq. 4–5), soft finger with torsion (eq. 6), Table 1, eq. 20.

Conventions. Contact forces are written in the *contact frame* of Table 1 / eq. 11: in 3-D
``f = (f_1, f_2, f_3)`` with ``f_1, f_2`` tangential and ``f_3`` the normal component
(pushing into the object is ``f_3 > 0``); the soft finger adds ``f_4``, the torque about the
normal. Forces in newtons, torques in N·(length unit). Angles in radians.

Linearised cones: in 2-D the two edges are ``n + μ t`` and ``n − μ t`` where ``n`` is the
unit inward normal and ``t`` is ``n`` turned by +90° (counter-clockwise), ``t = (−n_y, n_x)``.
In 3-D the ``m`` edges ``n + μ (cos φ_k t_1 + sin φ_k t_2)``, ``φ_k = 2πk/m``, lie on the
circular cone (an inscribed polyhedral cone); the tangent basis is fixed by
:func:`tangent_basis`. Edges are *not* normalised (their normal component is exactly 1).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, integer
from softgrasp_rs.errors import ArgumentError

__all__ = [
    "CONTACT_MODELS",
    "check_mu",
    "cone_edges_2d",
    "cone_edges_3d",
    "coulomb_condition",
    "friction_half_angle",
    "in_contact_cone",
    "in_frictionless_cone",
    "in_point_contact_cone",
    "in_soft_finger_cone",
    "tangent_basis",
    "unit_vectors",
]

#: The contact models of Table 1 (Murray et al., 1994), in the thesis's order.
CONTACT_MODELS = ("frictionless", "point_with_friction", "soft_finger")


def check_mu(mu: ArrayLike, name: str = "mu") -> NDArray[np.float64]:
    """μ (or γ) as a float array: finite and ≥ 0, else ValueError/TypeError."""
    arr = finite(name, as_float_array(name, mu))
    if np.any(arr < 0):
        raise ArgumentError(f"{name} (a friction coefficient) must be >= 0, got min {arr.min()}")
    return arr


def unit_vectors(name: str, vectors: ArrayLike, dim: int) -> NDArray[np.float64]:
    """``vectors`` (..., dim) scaled to unit length; rejects zero vectors and wrong shapes."""
    v = finite(name, as_float_array(name, vectors))
    if v.ndim == 0 or v.shape[-1] != dim:
        raise ArgumentError(f"{name} must have shape (..., {dim}), got {v.shape}")
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(norm == 0):
        raise ArgumentError(f"{name} must be non-zero vectors (a direction is needed)")
    return v / norm


def friction_half_angle(mu: ArrayLike) -> NDArray[np.float64]:
    """Half-angle of the Coulomb friction cone, α = atan μ (eq. 20), radians."""
    return np.arctan(check_mu(mu))


def coulomb_condition(tangential: ArrayLike, normal: ArrayLike, mu: ArrayLike) -> NDArray[np.bool_]:
    """Coulomb's law, eq. 4: no slip iff |F_t| ≤ μ F_n, with a pushing normal F_n ≥ 0.

    Args:
        tangential: tangential (friction) force F_t, signed or magnitude, N.
        normal: normal force F_n, N.
        mu: coefficient of static friction, ≥ 0.

    Returns:
        Boolean array, broadcast shape of the inputs.
    """
    ft = finite("tangential", as_float_array("tangential", tangential))
    fn = finite("normal", as_float_array("normal", normal))
    m = check_mu(mu)
    return (fn >= 0) & (np.abs(ft) <= m * fn)


def _contact_forces(name: str, f: ArrayLike, width: int) -> NDArray[np.float64]:
    arr = finite(name, as_float_array(name, f))
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ArgumentError(f"{name} must have shape (..., {width}), got {arr.shape}")
    return arr


def in_frictionless_cone(f: ArrayLike) -> NDArray[np.bool_]:
    """Frictionless point contact, Table 1: the single normal component f_1 ≥ 0.

    Args:
        f: contact force(s) of shape (..., 1): the normal component only.
    """
    arr = _contact_forces("f", f, 1)
    return arr[..., 0] >= 0


def in_point_contact_cone(f: ArrayLike, mu: ArrayLike) -> NDArray[np.bool_]:
    """Point contact with friction, eq. 5 / Table 1: √(f_1² + f_2²) ≤ μ f_3, f_3 ≥ 0.

    Eq. 5 prints the cone with unit slope; Table 1 gives the general μ used here.

    Args:
        f: contact forces (..., 3) in the contact frame, f_3 normal.
        mu: coefficient of static friction ≥ 0, broadcasting with ``f[..., 0]``.
    """
    arr = _contact_forces("f", f, 3)
    m = check_mu(mu)
    tangential = np.hypot(arr[..., 0], arr[..., 1])
    return (arr[..., 2] >= 0) & (tangential <= m * arr[..., 2])


def in_soft_finger_cone(f: ArrayLike, mu: ArrayLike, gamma: ArrayLike) -> NDArray[np.bool_]:
    """Soft finger, eq. 5–6 / Table 1: the Coulomb cone plus torsion |f_4| ≤ γ f_3.

    Args:
        f: contact wrenches (..., 4) in the contact frame: (f_1, f_2, f_3, f_4), f_4 the
            torque about the normal (N·length).
        mu: coefficient of static friction ≥ 0.
        gamma: torsional friction coefficient γ ≥ 0 (unit: length).
    """
    arr = _contact_forces("f", f, 4)
    g = check_mu(gamma, "gamma")
    coulomb = in_point_contact_cone(arr[..., :3], mu)
    return coulomb & (np.abs(arr[..., 3]) <= g * arr[..., 2])


def in_contact_cone(
    model: str, f: ArrayLike, mu: ArrayLike = 0.0, gamma: ArrayLike = 0.0
) -> NDArray[np.bool_]:
    """Membership in the friction cone FC of a Table 1 contact model.

    Args:
        model: one of :data:`CONTACT_MODELS`.
        f: contact forces with 1, 3 or 4 components (the width of the model's basis).
        mu: coefficient of static friction (ignored when frictionless).
        gamma: torsional coefficient (soft finger only).
    """
    if model == "frictionless":
        return in_frictionless_cone(f)
    if model == "point_with_friction":
        return in_point_contact_cone(f, mu)
    if model == "soft_finger":
        return in_soft_finger_cone(f, mu, gamma)
    raise ArgumentError(f"unknown contact model {model!r}: expected one of {CONTACT_MODELS}")


def cone_edges_2d(normal: ArrayLike, mu: ArrayLike) -> NDArray[np.float64]:
    """The two edges of a planar friction cone, ``n + μ t`` and ``n − μ t`` (eq. 4, 20).

    Args:
        normal: inward normal(s) (..., 2); normalised here, must be non-zero.
        mu: coefficient of static friction ≥ 0, broadcasting with ``normal[..., 0]``.

    Returns:
        Array (..., 2, 2): ``[..., 0, :] = n + μ t``, ``[..., 1, :] = n − μ t`` with
        ``t = (−n_y, n_x)``. Each edge makes the angle α = atan μ with ``n``.
    """
    n = unit_vectors("normal", normal, 2)
    m = check_mu(mu)[..., np.newaxis]
    t = np.stack([-n[..., 1], n[..., 0]], axis=-1)
    return np.stack(np.broadcast_arrays(n + m * t, n - m * t), axis=-2)


def tangent_basis(normal: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """A right-handed orthonormal tangent pair (t_1, t_2) for unit normals (..., 3).

    Rule (deterministic, documented for cross-checks): take the coordinate axis ``e_k``
    where ``|n_k|`` is smallest (lowest k on ties), ``t_1 = normalise(e_k − (e_k·n) n)``,
    ``t_2 = n × t_1``. Then ``(t_1, t_2, n)`` is a right-handed frame.
    """
    n = unit_vectors("normal", normal, 3)
    k = np.argmin(np.abs(n), axis=-1)
    helper = np.eye(3)[k]
    t1 = helper - np.sum(helper * n, axis=-1, keepdims=True) * n
    t1 /= np.linalg.norm(t1, axis=-1, keepdims=True)
    t2 = np.cross(n, t1)
    return t1, t2


def cone_edges_3d(normal: ArrayLike, mu: ArrayLike, m: int) -> NDArray[np.float64]:
    """The ``m`` edges of the linearised (inscribed polyhedral) spatial friction cone.

    Edge k is ``n + μ (cos φ_k t_1 + sin φ_k t_2)``, ``φ_k = 2πk/m``, with (t_1, t_2) from
    :func:`tangent_basis`; it lies on the boundary of the circular cone of eq. 5.

    Args:
        normal: inward normal(s) (..., 3); normalised here.
        mu: coefficient of static friction ≥ 0, broadcasting with ``normal[..., 0]``.
        m: number of edges, ≥ 3.

    Returns:
        Array (..., m, 3).
    """
    m = integer("m (number of cone edges)", m, 3)
    n = unit_vectors("normal", normal, 3)
    t1, t2 = tangent_basis(n)
    mu_a = check_mu(mu)[..., np.newaxis, np.newaxis]
    phi = 2.0 * np.pi * np.arange(m) / m
    ring = (
        np.cos(phi)[:, np.newaxis] * t1[..., np.newaxis, :]
        + np.sin(phi)[:, np.newaxis] * t2[..., np.newaxis, :]
    )
    return n[..., np.newaxis, :] + mu_a * ring
