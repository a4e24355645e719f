"""Wrench bases, the hat operator and grasp maps (eq. 10–13, 33–36, Table 1, appendices 1–3).

Spatial conventions (Murray et al., 1994, as in the thesis). A wrench is the 6-vector
``(f_x, f_y, f_z, τ_x, τ_y, τ_z)`` of eq. 11. Contact ``i`` has a frame with rotation
``R_ci`` (its columns are the contact axes in object coordinates; the third column is the
contact normal pointing *into* the object) and origin ``p_ci``. The grasp map of one
contact is eq. 34/36,

    G_i = [[R_ci, 0], [p̂_ci R_ci, R_ci]] · B_i,

and the grasp map is ``G = [G_1 … G_k]`` (eq. 33: F_0 = G f_c).

Planar conventions (appendix 3). A planar wrench is ``(f_x, f_y, τ_z)``; contact ``i`` has a
2×2 rotation ``R_ci`` and origin ``p_ci``, and ``G_i = [[R_ci, 0], [[−p_y, p_x] R_ci, 1]] B_i``.

Torque scale. Mixing forces (N) and torques (N·length) in one hull test depends on the
length unit; every function taking ``torque_scale`` divides the torque rows by that
characteristic length ``L > 0`` (e.g. the object radius), so torques are in N.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, positive
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference.cones import CONTACT_MODELS, unit_vectors

__all__ = [
    "contact_adjoint",
    "grasp_map",
    "hat",
    "planar_contact_adjoint",
    "planar_grasp_map",
    "planar_wrench",
    "planar_wrench_basis",
    "spatial_wrench",
    "symmetric_grasp_frames",
    "wrench_basis",
]


def _vectors(name: str, value: ArrayLike, dim: int) -> NDArray[np.float64]:
    arr = finite(name, as_float_array(name, value))
    if arr.ndim == 0 or arr.shape[-1] != dim:
        raise ArgumentError(f"{name} must have shape (..., {dim}), got {arr.shape}")
    return arr


def _matrices(name: str, value: ArrayLike, dim: int) -> NDArray[np.float64]:
    arr = finite(name, as_float_array(name, value))
    if arr.ndim < 2 or arr.shape[-2:] != (dim, dim):
        raise ArgumentError(f"{name} must have shape (..., {dim}, {dim}), got {arr.shape}")
    return arr


def _model(model: str) -> str:
    if model not in CONTACT_MODELS:
        raise ArgumentError(f"unknown contact model {model!r}: expected one of {CONTACT_MODELS}")
    return model


def hat(v: ArrayLike) -> NDArray[np.float64]:
    """The hat (cross-product) operator of eq. 35: ``hat(v) @ w == v × w``.

    ``v = (x, y, z)`` ↦ ``[[0, −z, y], [z, 0, −x], [−y, x, 0]]``; broadcasts (..., 3) →
    (..., 3, 3).
    """
    a = _vectors("v", v, 3)
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    zero = np.zeros_like(x)
    return np.stack(
        [
            np.stack([zero, -z, y], axis=-1),
            np.stack([z, zero, -x], axis=-1),
            np.stack([-y, x, zero], axis=-1),
        ],
        axis=-2,
    )


def wrench_basis(model: str) -> NDArray[np.float64]:
    """The spatial wrench basis B_i of Table 1 (eq. 12 for friction, eq. 13 soft finger).

    Returns:
        ``(6, 1)`` frictionless (normal force f_z only), ``(6, 3)`` point contact with
        friction (f_x, f_y, f_z), ``(6, 4)`` soft finger (adds τ_z about the normal).
    """
    columns = {
        "frictionless": [2],
        "point_with_friction": [0, 1, 2],
        "soft_finger": [0, 1, 2, 5],
    }[_model(model)]
    return np.eye(6)[:, columns]


def planar_wrench_basis(model: str) -> NDArray[np.float64]:
    """The planar wrench basis used in appendix 3, acting on ``(f_1, f_2, τ)``.

    In the planar contact frame the *first* axis is the inward normal and the second the
    tangent (appendix 3: F^1 normal, F^2 tangential). Returns ``(3, 1)`` frictionless
    (normal only), ``(3, 2)`` point contact with friction, ``(3, 3)`` soft finger (adds τ).
    """
    columns = {
        "frictionless": [0],
        "point_with_friction": [0, 1],
        "soft_finger": [0, 1, 2],
    }[_model(model)]
    return np.eye(3)[:, columns]


def contact_adjoint(rotation: ArrayLike, position: ArrayLike) -> NDArray[np.float64]:
    """The 6×6 map of a contact wrench to the object frame, ``[[R, 0], [p̂ R, R]]`` (eq. 34).

    This is Murray's ``Ad^T`` of the inverse contact transform; broadcasts over leading
    axes: rotation (..., 3, 3), position (..., 3) → (..., 6, 6).
    """
    r = _matrices("rotation", rotation, 3)
    p = _vectors("position", position, 3)
    r, p_hat = np.broadcast_arrays(r, hat(p))
    top = np.concatenate([r, np.zeros_like(r)], axis=-1)
    bottom = np.concatenate([p_hat @ r, r], axis=-1)
    return np.concatenate([top, bottom], axis=-2)


def grasp_map(rotations: ArrayLike, positions: ArrayLike, model: str) -> NDArray[np.float64]:
    """The grasp map G = [G_1 … G_k], G_i = Ad^T_i B_i (eq. 33, 34 soft, 36 hard).

    Args:
        rotations: (k, 3, 3) contact frames R_ci (third column = inward normal).
        positions: (k, 3) contact points p_ci, relative to the chosen origin (e.g. the
            centre of mass, appendix 2, or any other point, appendix 1).
        model: a Table 1 contact model, the same for every contact.

    Returns:
        (6, k·m) with m = 1, 3, 4 columns per contact.
    """
    r = _matrices("rotations", rotations, 3)
    p = _vectors("positions", positions, 3)
    if r.ndim != 3 or p.ndim != 2 or r.shape[0] != p.shape[0]:
        raise ArgumentError(
            f"rotations (k, 3, 3) and positions (k, 3) must list the same k contacts, "
            f"got {r.shape} and {p.shape}"
        )
    basis = wrench_basis(model)
    return np.concatenate([contact_adjoint(r[i], p[i]) @ basis for i in range(len(p))], axis=1)


def planar_contact_adjoint(rotation: ArrayLike, position: ArrayLike) -> NDArray[np.float64]:
    """The 3×3 planar map ``[[R, 0], [[−p_y, p_x] R, 1]]`` of appendix 3; broadcasts."""
    r = _matrices("rotation", rotation, 2)
    p = _vectors("position", position, 2)
    r, p = np.broadcast_arrays(r, p[..., np.newaxis, :])
    p = p[..., 0, :]
    arm = np.stack([-p[..., 1], p[..., 0]], axis=-1)[..., np.newaxis, :] @ r
    top = np.concatenate([r, np.zeros((*r.shape[:-1], 1))], axis=-1)
    bottom = np.concatenate([arm, np.ones((*arm.shape[:-1], 1))], axis=-1)
    return np.concatenate([top, bottom], axis=-2)


def planar_grasp_map(
    normals: ArrayLike, positions: ArrayLike, model: str, torque_scale: float = 1.0
) -> NDArray[np.float64]:
    """The planar grasp map of appendix 3 for contacts with given inward normals.

    The planar contact frame of contact i is ``R_ci = [n_i, t_i]`` with ``t_i`` the normal
    turned by +90°, so contact forces are ``(normal, tangential[, τ])`` as in appendix 3.
    The torque row is divided by ``torque_scale``.

    Args:
        normals: (k, 2) inward normals (normalised here).
        positions: (k, 2) contact points relative to the reference point.
        model: a Table 1 contact model.
        torque_scale: characteristic length L > 0 dividing torques.

    Returns:
        (3, k·m) with m = 1, 2, 3 columns per contact.
    """
    n = unit_vectors("normals", normals, 2)
    p = _vectors("positions", positions, 2)
    if n.ndim != 2 or n.shape != p.shape:
        raise ArgumentError(f"normals and positions must both be (k, 2), got {n.shape}, {p.shape}")
    length = float(positive("torque_scale", torque_scale))
    t = np.stack([-n[:, 1], n[:, 0]], axis=-1)
    frames = np.stack([n, t], axis=-1)
    basis = planar_wrench_basis(model)
    g = np.concatenate([planar_contact_adjoint(frames[i], p[i]) @ basis for i in range(len(p))], 1)
    g[2] /= length
    return g


def planar_wrench(
    force: ArrayLike,
    point: ArrayLike,
    reference: ArrayLike = (0.0, 0.0),
    torque_scale: ArrayLike = 1.0,
) -> NDArray[np.float64]:
    """The planar wrench ``(f_x, f_y, τ/L)`` of a force at a point, eq. 2 / appendix 3.

    ``τ = (p − o)_x f_y − (p − o)_y f_x`` about the reference point ``o``, divided by the
    torque scale ``L > 0``. Broadcasts: force, point, reference (..., 2) → (..., 3).
    """
    f = _vectors("force", force, 2)
    arm = _vectors("point", point, 2) - _vectors("reference", reference, 2)
    length = positive("torque_scale", torque_scale)
    tau = (arm[..., 0] * f[..., 1] - arm[..., 1] * f[..., 0]) / length
    f = np.broadcast_to(f, (*tau.shape, 2))
    return np.concatenate([f, tau[..., np.newaxis]], axis=-1)


def spatial_wrench(
    force: ArrayLike,
    point: ArrayLike,
    reference: ArrayLike = (0.0, 0.0, 0.0),
    torque_scale: ArrayLike = 1.0,
) -> NDArray[np.float64]:
    """The spatial wrench ``(f, (p − o) × f / L)`` of a force at a point (eq. 1–2, 11).

    Appendix 1's weight torque is an example: ``spatial_wrench((0, 0, −mg), (r_1, 0, 0))``
    has ``τ_y = +mg r_1``. Broadcasts (..., 3) → (..., 6).
    """
    f = _vectors("force", force, 3)
    arm = _vectors("point", point, 3) - _vectors("reference", reference, 3)
    length = positive("torque_scale", torque_scale)
    f, arm = np.broadcast_arrays(f, arm)
    tau = np.cross(arm, f) / length[..., np.newaxis]
    f = np.broadcast_to(f, tau.shape)
    return np.concatenate([f, tau], axis=-1)


def symmetric_grasp_frames(radius: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The two contact frames of appendices 1–2 (Murray's notation), for radius ``r``.

    Contact 1 at ``p_c1 = (0, −r, 0)`` with ``R_c1 = [[0,1,0],[0,0,1],[1,0,0]]``; contact 2
    at ``p_c2 = (0, r, 0)`` with ``R_c2 = [[1,0,0],[0,0,−1],[0,1,0]]``. The normals (third
    columns) point into the object, along +y and −y.

    Returns:
        ``(rotations (2, 3, 3), positions (2, 3))``, ready for :func:`grasp_map`.
    """
    r = float(positive("radius", radius))
    rotations = np.array(
        [
            [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]],
            [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]],
        ]
    )
    positions = np.array([[0.0, -r, 0.0], [0.0, r, 0.0]])
    return rotations, positions
