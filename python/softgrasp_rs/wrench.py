"""Primitive wrenches of contacts: friction-cone edges, Table 1's contact models and the
set-of-cones wrench sets that feed :func:`softgrasp_rs.force_closure`.

A primitive wrench is a friction-cone edge ``f`` applied at a contact point ``p``, about a
reference point ``c`` (the object's centre of mass, by default the origin):

- planar rows ``(f_x, f_y, τ/L)`` with ``τ = (p − c) × f``;
- spatial rows ``(f, (p − c) × f / L)``.

``L`` is the *torque scale*, a characteristic length that makes torques commensurate with
forces (default: the largest ``|p − c|`` over the contacts, which is the radius R for
contacts on a disk, sphere or cylinder centred at c). Cone edges have unit normal
component: planar ``n ± μt`` (``t`` = n rotated by +90°); spatial
``n + μ(cos φ_k t₁ + sin φ_k t₂)``, ``φ_k = 2πk/m`` (``edges`` = m ≥ 3), with the tangent
basis of :func:`tangent_basis`.

Contact models (Table 1): ``"frictionless"`` (the normal only), ``"point_with_friction"``
(the Coulomb cone; the set of cones is this at every patch point), ``"soft_finger"`` (the cone
plus torsion ``|f₄| ≤ γ f₃``, eq. 6, γ = ``torsion`` in length units: every edge paired with
torques ``±γn``, 2m wrenches, the exact linearisation) and ``"soft_finger_decoupled"`` (the m
edges plus two pure torques ``±γn``, as in Dex-Net-style libraries: looser, it admits
torsion without normal force). In the plane the torsion is about an in-plane normal, outside
``(f_x, f_y, τ_z)``, so both soft-finger models equal the point with friction there.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import as_float_array, finite
from softgrasp_rs.patch import (
    PlanarPatch,
    SpatialPatch,
    _count,
    _number,
    _positive,
    contact_patch_cylinder,
    contact_patch_sphere,
)

__all__ = [
    "CONTACT_MODELS",
    "GRASP_MODELS",
    "cone_edges",
    "contact_wrenches",
    "grasp_wrenches_2d",
    "grasp_wrenches_3d",
    "set_of_cones_wrenches",
    "tangent_basis",
]

#: Contact models of Table 1 accepted by :func:`contact_wrenches`.
CONTACT_MODELS = ("frictionless", "point_with_friction", "soft_finger", "soft_finger_decoupled")

#: Grasp models of :func:`grasp_wrenches_2d`.
GRASP_MODELS = ("set_of_cones", "centre", "top", "bottom", "frictionless")


def _mu(mu: object) -> float:
    x = _number("mu", mu)
    if x < 0.0:
        raise ValueError(f"mu (coefficient of static friction) must be >= 0, got {x}")
    return x


def _rows(name: str, value: ArrayLike, dims: tuple[int, ...]) -> NDArray[np.float64]:
    """(n, d) C-contiguous float64 rows, d in ``dims`` (finiteness is checked by the kernel)."""
    if isinstance(value, np.ndarray) and value.dtype == np.float64:
        arr = value
    else:
        arr = as_float_array(name, value)
    if arr.ndim == 1 and arr.shape[0] in dims:
        arr = arr[np.newaxis, :]
    if arr.ndim != 2 or arr.shape[1] not in dims:
        want = " or ".join(f"(n, {d})" for d in dims)
        raise ValueError(f"{name} must have shape {want}, got {arr.shape}")
    return np.ascontiguousarray(arr)


def _unit_normals(normals: NDArray[np.float64]) -> NDArray[np.float64]:
    lengths = np.linalg.norm(normals, axis=1)
    if np.any(np.abs(lengths - 1.0) > 1e-6):
        bad = lengths[np.argmax(np.abs(lengths - 1.0))]
        raise ValueError(f"normals must be unit vectors (to 1e-6), got one of length {bad}")
    return normals


def tangent_basis(normal: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The kernel's tangent basis ``(t₁, t₂)`` of a unit normal (3,): with ``e_k`` the axis of
    the smallest ``|n_k|`` (lowest k on ties), ``t₁ = normalise(e_k − (e_k·n)n)``,
    ``t₂ = n × t₁`` (same rule as :func:`softgrasp_rs.reference.cones.tangent_basis`)."""
    n = _unit_normals(finite("normal", _rows("normal", normal, (3,))))[0]
    t1, t2 = _core.tangent_basis((float(n[0]), float(n[1]), float(n[2])))
    return np.array(t1), np.array(t2)


def cone_edges(normal: ArrayLike, mu: float, edges: int = 8) -> NDArray[np.float64]:
    """The edges of the linearised Coulomb cone at a contact with unit inward normal.

    Args:
        normal: (2,) or (3,) unit normal pointing into the object.
        mu: coefficient of static friction ≥ 0.
        edges: number m ≥ 3 of edges of a spatial cone (ignored in the plane).

    Returns:
        (2, 2) ``[n + μt, n − μt]`` for a planar normal, (m, 3) for a spatial one.
    """
    n = _unit_normals(finite("normal", _rows("normal", normal, (2, 3))))[0]
    m = _mu(mu)
    if n.shape[0] == 2:
        t = np.array([-n[1], n[0]])
        return np.stack([n + m * t, n - m * t])
    k = _count("edges", edges, 3)
    return _core.cone_edges_3d((float(n[0]), float(n[1]), float(n[2])), m, k)


def _centre(centre: ArrayLike | None, dim: int) -> NDArray[np.float64]:
    if centre is None:
        return np.zeros(dim)
    c = finite("centre", as_float_array("centre", centre))
    if c.shape != (dim,):
        raise ValueError(f"centre must have shape ({dim},), got {c.shape}")
    return c


def _torque_scale(
    torque_scale: float | None, points: NDArray[np.float64], c: NDArray[np.float64]
) -> float:
    if torque_scale is not None:
        return _positive("torque_scale", torque_scale)
    if not (np.all(np.isfinite(points)) and np.all(np.isfinite(c))):
        raise ValueError("points and centre must be finite (got NaN or inf)")
    d = points - c
    # max |p − c| without squaring (|p|² overflows for |p| > 1e154): scale by max |d_k|.
    big = float(np.max(np.abs(d))) if len(points) else 0.0
    reach = big * math.sqrt(float(np.max(np.einsum("ij,ij->i", d / big, d / big)))) if big else 0.0
    if not math.isfinite(reach):
        raise ValueError(
            "points are too far from the centre: |p − c| overflows the floating-point range; "
            "rescale the lengths or pass torque_scale"
        )
    if reach <= 0.0:
        raise ValueError(
            "torque_scale: every contact is at the reference point, so there is no "
            "characteristic length; pass torque_scale > 0"
        )
    return reach


def contact_wrenches(
    points: ArrayLike,
    normals: ArrayLike,
    mu: float,
    model: str = "point_with_friction",
    *,
    centre: ArrayLike | None = None,
    torque_scale: float | None = None,
    edges: int = 8,
    torsion: float = 0.0,
) -> NDArray[np.float64]:
    """Primitive wrenches of point contacts under one of Table 1's contact models.

    Args:
        points: (n, 2) or (n, 3) contact points (one contact: (2,) or (3,)).
        normals: same shape, unit normals pointing into the object.
        mu: coefficient of static friction ≥ 0.
        model: one of :data:`CONTACT_MODELS`.
        centre: reference point c (default: the origin).
        torque_scale: L > 0 (default: the largest ``|p − c|``).
        edges: m ≥ 3 edges per spatial cone.
        torsion: γ ≥ 0, torsional friction coefficient of the soft-finger models (length).

    Returns:
        Planar (M, 3) rows ``(f_x, f_y, τ/L)``: per contact 1 (frictionless) or 2 wrenches.
        Spatial (M, 6) rows ``(f, τ/L)``: per contact 1, m, 2m (soft finger with γ > 0) or
        m + 2 (decoupled soft finger) wrenches. Contacts in input order, ``+μ`` edge first.
    """
    if model not in CONTACT_MODELS:
        raise ValueError(f"unknown contact model {model!r}: expected one of {CONTACT_MODELS}")
    # Finite entries and unit normals are checked by the kernel (ValueError naming them).
    p = _rows("points", points, (2, 3))
    n = _rows("normals", normals, (2, 3))
    if p.shape != n.shape:
        raise ValueError(
            f"points and normals must have the same shape, got {p.shape} and {n.shape}"
        )
    m = _mu(mu)
    g = _number("torsion", torsion)
    if g < 0.0:
        raise ValueError(f"torsion (γ) must be >= 0, got {g}")
    dim = p.shape[1]
    c = _centre(centre, dim)
    scale = _torque_scale(torque_scale, p, c)
    if dim == 2:
        return _core.contact_wrenches_2d(p, n, m, model, (float(c[0]), float(c[1])), scale)
    k = _count("edges", edges, 3)
    cc = (float(c[0]), float(c[1]), float(c[2]))
    return _core.contact_wrenches_3d(p, n, m, model, g, k, cc, scale)


def set_of_cones_wrenches(
    patches: PlanarPatch | SpatialPatch | Sequence[PlanarPatch | SpatialPatch],
    mu: float,
    *,
    centre: ArrayLike | None = None,
    torque_scale: float | None = None,
    edges: int = 8,
    torsion: float = 0.0,
) -> NDArray[np.float64]:
    """The set-of-cones wrenches of contact patches (section 4): a Coulomb cone at every
    patch point, as primitive wrenches about ``centre``.

    Args:
        patches: one patch or a sequence of patches (all planar or all spatial), e.g. both
            fingers' patches of a grasp.
        mu: coefficient of static friction ≥ 0.
        centre: reference point (default: the origin, the object's centre).
        torque_scale: L > 0 (default: the largest ``|p − c|``, R for a disk or sphere).
        edges: m ≥ 3 edges per spatial cone.
        torsion: γ ≥ 0; with γ > 0 every spatial edge is paired with torsions ``±γn``.

    Returns:
        (2·N, 3) planar or (m·N, 6) / (2m·N, 6) spatial wrenches, N the total number of patch
        points, patch by patch and point by point.
    """
    items = [patches] if isinstance(patches, (PlanarPatch, SpatialPatch)) else list(patches)
    if not items:
        raise ValueError("patches is empty: need at least one contact patch")
    if not all(isinstance(p, (PlanarPatch, SpatialPatch)) for p in items):
        raise TypeError("patches must be PlanarPatch or SpatialPatch objects")
    if len({type(p) for p in items}) != 1:
        raise ValueError("patches must be all planar or all spatial")
    points = np.concatenate([p.points for p in items])
    normals = np.concatenate([p.normals for p in items])
    model = "soft_finger" if isinstance(items[0], SpatialPatch) else "point_with_friction"
    return contact_wrenches(
        points,
        normals,
        mu,
        model,
        centre=centre,
        torque_scale=torque_scale,
        edges=edges,
        torsion=torsion,
    )


def grasp_wrenches_2d(
    theta: float,
    mu: float,
    arc_length: float,
    radius: float = 3.0,
    n_points: int = 33,
    model: str = "set_of_cones",
    *,
    torque_scale: float | None = None,
) -> NDArray[np.float64]:
    """Primitive wrenches of the thesis's symmetric two-finger grasp of a disk (figure 19).

    The right finger's contact arc is centred at ``R (cos θ, sin θ)``, the left finger's at
    ``R (−cos θ, sin θ)``, both of length s (half-angle β = s/(2R)); wrenches are about the
    disk's centre.

    Args:
        theta: contact angle above the horizontal, radians.
        mu: coefficient of static friction ≥ 0.
        arc_length: s, ``0 ≤ s ≤ 2πR``.
        radius: R > 0 (thesis: 3 cm).
        n_points: samples per arc for ``"set_of_cones"`` (≥ 1, both arc ends included).
        model: ``"set_of_cones"`` (a cone at every sample: 4·n_points wrenches),
            ``"centre"`` (one cone at each arc's centre, eq. 19), ``"top"`` / ``"bottom"`` (one
            cone at each arc's top / bottom end, eq. 21 / 22) or ``"frictionless"`` (the
            centre normals).
        torque_scale: L > 0 (default: R).

    Returns:
        (M, 3) rows ``(f_x, f_y, τ/L)``, right finger first; feed them to
        :func:`softgrasp_rs.force_closure` / :func:`softgrasp_rs.epsilon_quality`.
    """
    if model not in GRASP_MODELS:
        raise ValueError(f"unknown grasp model {model!r}: expected one of {GRASP_MODELS}")
    th = _number("theta", theta)
    m = _mu(mu)
    r = _positive("radius", radius)
    s = _number("arc_length", arc_length)
    if not 0.0 <= s <= 2.0 * math.pi * r:
        raise ValueError(
            f"arc_length must be in [0, 2πR] = [0, {2.0 * math.pi * r:g}] (at most the "
            f"circumference), got {s}"
        )
    scale = r if torque_scale is None else _positive("torque_scale", torque_scale)
    if model in ("set_of_cones", "centre"):
        n = _count("n_points", n_points, 1) if model == "set_of_cones" else 1
        return _core.symmetric_grasp_2d(r, th, s, n, m, scale)
    beta = s / (2.0 * r)
    offset = {"top": beta, "bottom": -beta, "frictionless": 0.0}[model]
    angles = np.array([th + offset, math.pi - th - offset])
    radial = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    kind = "frictionless" if model == "frictionless" else "point_with_friction"
    return _core.contact_wrenches_2d(
        np.ascontiguousarray(r * radial), np.ascontiguousarray(-radial), m, kind, (0.0, 0.0), scale
    )


def grasp_wrenches_3d(
    theta: float,
    mu: float,
    depth: float,
    radius: float = 3.0,
    finger_radius: float = 1.0,
    object_shape: str = "cylinder",
    *,
    n_angle: int = 9,
    n_axial: int = 5,
    rings: int = 4,
    sectors: int = 8,
    edges: int = 8,
    torsion: float = 0.0,
    profile: str = "uniform",
    torque_scale: float | None = None,
) -> NDArray[np.float64]:
    """Set-of-cones wrenches of the thesis's experiment: two ball fingertips pressed ``depth``
    into a cylinder's side (axis z) or a sphere, at polar angles θ and π − θ in the x–y plane.

    Args:
        theta: contact angle above the horizontal, radians.
        mu: coefficient of static friction ≥ 0.
        depth: indentation δ of each fingertip, ``0 < δ ≤ 2r``.
        radius: object radius R (thesis: 3 cm); finger_radius: r (thesis: 1 cm).
        object_shape: ``"cylinder"`` (:func:`~softgrasp_rs.patch.contact_patch_cylinder`,
            ``n_angle`` × ``n_axial`` samples) or ``"sphere"``
            (:func:`~softgrasp_rs.patch.contact_patch_sphere`, ``rings`` × ``sectors``).
        edges: m ≥ 3 edges per cone; torsion: γ ≥ 0 added at every patch point.
        profile: pressure profile of the patches (weights do not enter the wrenches).
        torque_scale: L > 0 (default: R).

    Returns:
        (M, 6) rows ``(f, τ/L)``, right finger first.
    """
    if object_shape == "cylinder":
        patches = [
            contact_patch_cylinder(radius, finger_radius, t, depth, n_angle, n_axial, profile)
            for t in (theta, math.pi - _number("theta", theta))
        ]
    elif object_shape == "sphere":
        patches = [
            contact_patch_sphere(radius, finger_radius, t, depth, rings, sectors, profile)
            for t in (theta, math.pi - _number("theta", theta))
        ]
    else:
        raise ValueError(f"object_shape must be 'cylinder' or 'sphere', got {object_shape!r}")
    scale = _positive("radius", radius) if torque_scale is None else torque_scale
    return set_of_cones_wrenches(patches, mu, torque_scale=scale, edges=edges, torsion=torsion)
