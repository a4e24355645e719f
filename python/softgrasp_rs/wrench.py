"""Primitive wrenches of contacts: cone edges, Table 1's contact models, set-of-cones sets.

The wrench sets feed :func:`softgrasp_rs.force_closure`.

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
from softgrasp_rs._validate import as_float_array, real
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError
from softgrasp_rs.patch import PlanarPatch, SpatialPatch, _ball_patch

__all__ = [
    "CONTACT_MODELS",
    "GRASP_MODELS",
    "MAX_CONE_EDGES",
    "MAX_WRENCHES",
    "cone_edges",
    "contact_wrenches",
    "grasp_wrenches_2d",
    "grasp_wrenches_3d",
    "set_of_cones_wrenches",
    "tangent_basis",
]

#: Contact models of Table 1 accepted by :func:`contact_wrenches` (the kernel's names).
CONTACT_MODELS: tuple[str, ...] = _core.CONTACT_MODELS

#: Patch points per arc of :func:`grasp_wrenches_2d` by default: the sweeps' default.
DEFAULT_N_POINTS: int = _core.SWEEP_DEFAULT_N_POINTS

#: Grasp models of :func:`grasp_wrenches_2d` (the kernel's names).
GRASP_MODELS: tuple[str, ...] = _core.GRASP_MODELS

#: Most edges of a linearised spatial cone (the kernel's bound; ``edges`` of every function).
MAX_CONE_EDGES: int = _core.MAX_CONE_EDGES

#: Most primitive wrenches of one wrench set (fingers × patch points × wrenches per point);
#: a larger request raises :class:`softgrasp_rs.TooLargeError` before allocating.
MAX_WRENCHES: int = _core.MAX_WRENCHES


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
        raise ArgumentError(f"{name} must have shape {want}, got {arr.shape}")
    return np.ascontiguousarray(arr)


def tangent_basis(normal: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The kernel's tangent basis ``(t₁, t₂)`` of a unit normal (3,): with ``e_k`` the axis of
    the smallest ``|n_k|`` (lowest k on ties), ``t₁ = normalise(e_k − (e_k·n)n)``,
    ``t₂ = n × t₁`` (same rule as :func:`softgrasp_rs.reference.cones.tangent_basis`)."""
    n = _rows("normal", normal, (3,))[0]  # the kernel checks it is a finite unit vector
    t1, t2 = _core.tangent_basis((float(n[0]), float(n[1]), float(n[2])))
    return np.array(t1), np.array(t2)


def cone_edges(normal: ArrayLike, mu: float, edges: int = 8) -> NDArray[np.float64]:
    """The edges of the linearised Coulomb cone at a contact with unit inward normal.

    Args:
        normal: (2,) or (3,) unit normal pointing into the object.
        mu: coefficient of static friction ≥ 0.
        edges: number m of edges of a spatial cone, 3 to :data:`MAX_CONE_EDGES` (ignored in
            the plane).

    Returns:
        (2, 2) ``[n + μt, n − μt]`` for a planar normal, (m, 3) for a spatial one.
    """
    n = _rows("normal", normal, (2, 3))[0]  # the kernel checks it is a finite unit vector
    m = real("mu", mu)
    if n.shape[0] == 2:
        return _core.cone_edges_2d((float(n[0]), float(n[1])), m)
    return _core.cone_edges_3d((float(n[0]), float(n[1]), float(n[2])), m, edges)


def _centre(centre: ArrayLike | None, dim: int) -> list[float]:
    if centre is None:
        return [0.0] * dim
    c = as_float_array("centre", centre)
    if c.shape != (dim,):
        raise ArgumentError(f"centre must have shape ({dim},), got {c.shape}")
    return [float(x) for x in c]


def _scale(torque_scale: float | None) -> float | None:
    return None if torque_scale is None else real("torque_scale", torque_scale)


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
    # Model, μ, γ, finite entries, unit normals and the default torque scale: the kernel.
    p = _rows("points", points, (2, 3))
    n = _rows("normals", normals, (2, 3))
    if p.shape != n.shape:
        raise ArgumentError(
            f"points and normals must have the same shape, got {p.shape} and {n.shape}"
        )
    m, g, scale = real("mu", mu), real("torsion", torsion), _scale(torque_scale)
    c = _centre(centre, p.shape[1])
    if p.shape[1] == 2:
        return _core.contact_wrenches_2d((p, n), m, model, (c[0], c[1]), scale, g)
    return _core.contact_wrenches_3d((p, n), m, model, g, edges, (c[0], c[1], c[2]), scale)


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
        raise ArgumentError("patches is empty: need at least one contact patch")
    if not all(isinstance(p, (PlanarPatch, SpatialPatch)) for p in items):
        raise ArgumentTypeError("patches must be PlanarPatch or SpatialPatch objects")
    if len({type(p) for p in items}) != 1:
        raise ArgumentError("patches must be all planar or all spatial")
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
    radius: float,
    model: str = "set_of_cones",
    n_points: int = DEFAULT_N_POINTS,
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
        radius: R > 0 (the thesis: ``thesis.RADIUS``, 3 cm).
        model: ``"set_of_cones"`` (a cone at every sample: 4·n_points wrenches),
            ``"centre"`` (one cone at each arc's centre, eq. 19), ``"top"`` / ``"bottom"`` (one
            cone at each arc's top / bottom end, eq. 21 / 22), ``"frictionless"`` (the
            centre normals) or ``"elastic_patch"`` (uniform fixed pressure over the samples with
            per-point friction: the vertices of each arc's limit zonotope, at most
            2·(n² − n + 2) wrenches per arc with duplicates, ``n_points`` ≤ 64).
        n_points: samples per arc for ``"set_of_cones"`` and ``"elastic_patch"`` (≥ 1, both
            arc ends included;
            default :data:`~softgrasp_rs.sweep.DEFAULT_N_POINTS`, as in the sweeps).
        torque_scale: L > 0 (default: R).

    Returns:
        (M, 3) rows ``(f_x, f_y, τ/L)``, right finger first; feed them to
        :func:`softgrasp_rs.force_closure` / :func:`softgrasp_rs.epsilon_quality`.
    """
    # The geometry of every grasp model and all the checks are the kernel's.
    return _core.grasp_wrenches_2d(
        model,
        real("radius", radius),
        real("theta", theta),
        real("arc_length", arc_length),
        n_points,
        real("mu", mu),
        _scale(torque_scale),
    )


def grasp_wrenches_3d(
    theta: float,
    mu: float,
    depth: float,
    radius: float,
    finger_radius: float,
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
        radius: object radius R; finger_radius: r (the thesis: ``thesis.RADIUS`` = 3 cm and
            ``thesis.FINGER_RADIUS`` = 1 cm).
        object_shape: ``"cylinder"`` (:func:`~softgrasp_rs.patch.contact_patch_cylinder`,
            ``n_angle`` × ``n_axial`` samples) or ``"sphere"``
            (:func:`~softgrasp_rs.patch.contact_patch_sphere`, ``rings`` × ``sectors``).
        edges: m ≥ 3 edges per cone; torsion: γ ≥ 0 added at every patch point.
        profile: pressure profile of the patches (weights do not enter the wrenches).
        torque_scale: L > 0 (default: R).

    Returns:
        (M, 6) rows ``(f, τ/L)``, right finger first.
    """
    patch = _ball_patch(object_shape)
    counts = (n_angle, n_axial) if object_shape == "cylinder" else (rings, sectors)
    patches = [
        patch(radius, finger_radius, t, depth, *counts, profile)
        for t in (theta, math.pi - real("theta", theta))
    ]
    scale = real("radius", radius) if torque_scale is None else torque_scale
    return set_of_cones_wrenches(patches, mu, torque_scale=scale, edges=edges, torsion=torsion)
