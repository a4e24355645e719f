"""Soft-contact models from a contact patch: torsion, limit surfaces, load laws, simulators.

A spatial patch's set of cones (section 4 of the thesis) already contains the soft-finger
model of Table 1: at normal force N every sample i carries the normal load ``p_i = N w_i``
and a friction force in its tangent plane inside its Coulomb disc ``|f_i| ≤ μ p_i``. In the
patch frame (centre of pressure ``c = Σ w_i x_i``, mean normal ``n̄``, tangents ``e_1, e_2``)
the friction loads ``(f_x, f_y, τ_n)`` it carries form a convex body, the *limit surface*
(eq. 9, figure 9), with support function ``h(d) = μN Σ w_i |P_i g_i(d)|`` (``P_i`` the
projection on sample i's tangent plane, ``g_i = d_x e_1 + d_y e_2 + d_τ n̄ × (x_i − c)``).

- :func:`max_torsion` -- the exact τ_max at zero net tangential force (a convex program in
  two variables, solved by the kernel), and the torsional coefficient ``γ = τ_max / N``
  (eq. 6, Table 1) of :func:`torsion`;
- :func:`limit_surface` -- points of the surface and the best-fit ellipsoid
  ``(f_x² + f_y²)/F² + τ²/T² = 1`` with its worst relative radial error; planar patches get
  the analogous curve of ``(f_t, τ_z)`` (:func:`limit_curve`);
- :func:`torsion_law` -- τ_max(N) and γ(N) as the patch grows with the squeeze (a fitted
  :mod:`~softgrasp_rs.patch_law` or Hertz), and the exponent of ``τ ∝ N^(1+q)``;
- :func:`mujoco_friction`, :func:`mujoco_attributes` -- MuJoCo ``condim`` 4/6 coefficients.

The textbook values on a flat circular patch of radius a -- uniform pressure (2/3)μNa,
Hertz (3π/16)μNa, paraboloidal (8/15)μNa -- are reproduced to 1e-4 (tests). Units: lengths
of the patch, forces in newtons, torques in N × length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import real
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError
from softgrasp_rs.patch_law import PatchLawFit

__all__ = [
    "LimitCurve",
    "LimitSurface",
    "PatchFrame",
    "Torsion",
    "TorsionLaw",
    "depth_from_arc_length",
    "hertz_patch_law",
    "limit_curve",
    "limit_surface",
    "max_torsion",
    "mujoco_attributes",
    "mujoco_friction",
    "torsion",
    "torsion_law",
]


@dataclass(frozen=True)
class PatchFrame:
    """The frame of a patch's friction loads.

    Attributes:
        centre: centre of pressure ``c = Σ w_i x_i`` (the torque's reference point).
        normal: unit mean normal ``n̄`` into the object (the torsion axis).
        e1, e2: tangents, ``e1`` towards the first sample off the axis, ``e2 = n̄ × e1``.
    """

    centre: NDArray[np.float64]
    normal: NDArray[np.float64]
    e1: NDArray[np.float64]
    e2: NDArray[np.float64]


@dataclass(frozen=True)
class Torsion:
    """The torsion a patch resists at a normal force.

    Attributes:
        tau_max: the largest torque about ``frame.normal`` with zero net tangential force.
        gamma: ``τ_max / N`` (a length): Table 1's torsional coefficient, MuJoCo's torsional
            friction.
        centre_of_rotation: the point the patch slips about when twisted to ``τ_max`` (the
            centre of pressure on a symmetric patch).
        frame: the patch frame.
    """

    tau_max: float
    gamma: float
    centre_of_rotation: NDArray[np.float64]
    frame: PatchFrame


@dataclass(frozen=True)
class LimitSurface:
    """A patch's friction limit surface and its fitted ellipsoid.

    Attributes:
        samples: (K, 3) loads ``(f_x, f_y, τ_n)`` on the surface, in :attr:`frame` (exact:
            each is the support point in its direction).
        force_max: the fitted ellipsoid's force semi-axis F.
        torque_max: its torque semi-axis T.
        fit_error: the largest relative radial error of the fit over the samples.
        tau_max: the exact τ_max (at zero tangential force), for comparison with T.
        frame: the patch frame.
    """

    samples: NDArray[np.float64]
    force_max: float
    torque_max: float
    fit_error: float
    tau_max: float
    frame: PatchFrame


def _arrays(patch: object) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """(points, normals, weights) of a spatial patch: any object with those attributes
    (``SpatialPatch``, or the patches of other samplers)."""
    if not all(hasattr(patch, a) for a in ("points", "normals", "weights")):
        raise ArgumentTypeError(
            "patch must be a spatial patch with points, normals and weights (e.g. from "
            f"contact_patch_sphere or contact_patch_cylinder), got {type(patch).__name__}"
        )
    arrays = []
    for name in ("points", "normals", "weights"):
        try:
            a = np.ascontiguousarray(getattr(patch, name), dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise ArgumentTypeError(f"patch.{name} must be an array of numbers: {e}") from None
        arrays.append(a)
    points, normals, weights = arrays
    if points.ndim == 2 and points.shape[1] == 2:
        raise ArgumentTypeError(
            "a planar patch (points of shape (n, 2)) has no torsion about its normal: pass a "
            "spatial patch (contact_patch_sphere, contact_patch_cylinder); "
            "soft_contact.limit_curve takes planar ones"
        )
    for name, a in (("points", points), ("normals", normals)):
        if a.ndim != 2 or a.shape[1] != 3:
            raise ArgumentError(f"patch.{name} must have shape (n, 3), got {a.shape}")
    if weights.ndim != 1:
        raise ArgumentError(f"patch.weights must have shape (n,), got {weights.shape}")
    return points, normals, weights


def _frame(f: tuple) -> PatchFrame:
    c, n, e1, e2 = (np.array(v, dtype=np.float64) for v in f)
    return PatchFrame(c, n, e1, e2)


def torsion(patch: object, mu: float, normal_force: float = 1.0) -> Torsion:
    """The torsion a spatial patch resists (see :func:`max_torsion`), with γ and the frame."""
    p, n, w = _arrays(patch)
    tau, gamma, cor, frame = _core.max_torsion(
        (p, n, w), real("mu", mu), real("normal_force", normal_force)
    )
    return Torsion(float(tau), float(gamma), np.array(cor), _frame(frame))


def max_torsion(patch: object, mu: float, normal_force: float = 1.0) -> float:
    """The largest torque about the patch normal that a spatial patch resists at normal force N
    with zero net tangential force (N × length unit).

    Exactly ``min_λ μN Σ w_i |P_i(t_i − λ)|`` over tangential λ, ``t_i = n̄ × (x_i − c)``: the
    dual of maximising ``Σ t_i · f_i`` over friction forces in their discs that cancel
    tangentially. ``μ Σ p_i r_i`` on a flat patch symmetric about its centre.

    Args:
        patch: a spatial patch (``SpatialPatch`` or any object with ``points`` (n, 3),
            inward unit ``normals`` (n, 3) and ``weights`` (n,) ≥ 0).
        mu: friction coefficient μ ≥ 0.
        normal_force: N > 0.

    Raises:
        TypeError: a planar patch, or non-numeric arguments.
        ValueError: μ < 0, N ≤ 0, NaN, an empty or malformed patch.
    """
    return torsion(patch, mu, normal_force).tau_max


def limit_surface(
    patch: object, mu: float, normal_force: float = 1.0, n_directions: int = 64
) -> LimitSurface:
    """The friction limit surface of a spatial patch at normal force N, sampled in
    ``n_directions`` (4 to 2²⁰) directions of a Fibonacci lattice on the sphere of scaled
    loads ``(f/μN, τ/τ_max)``, and the axisymmetric ellipsoid minimising the largest
    relative radial error (errors as for :func:`max_torsion`)."""
    p, n, w = _arrays(patch)
    samples, f, t, err, tau, frame = _core.limit_surface(
        (p, n, w), real("mu", mu), real("normal_force", normal_force), n_directions
    )
    samples.flags.writeable = False
    return LimitSurface(samples, float(f), float(t), float(err), float(tau), _frame(frame))


@dataclass(frozen=True)
class LimitCurve:
    """A planar patch's friction limit curve of ``(f_t, τ_z)`` and its fitted ellipse.

    Attributes:
        samples: (K, 2) loads ``(f_t, τ_z)`` on the curve: ``f_t`` along the mean tangent
            (the mean inward normal turned by +90°), ``τ_z`` about the out-of-plane axis
            through :attr:`centre`.
        force_max, torque_max: the minimax ellipse's semi-axes; fit_error: its worst
            relative radial error (large: on an arc f_t and τ_z are coupled).
        tau_max: the exact largest τ_z at f_t = 0 (``O(μN R β²)`` on a disk).
        centre: centre of pressure; normal: mean inward normal.
    """

    samples: NDArray[np.float64]
    force_max: float
    torque_max: float
    fit_error: float
    tau_max: float
    centre: NDArray[np.float64]
    normal: NDArray[np.float64]


def limit_curve(
    patch: object, mu: float, normal_force: float = 1.0, n_directions: int = 64
) -> LimitCurve:
    """The planar analogue of :func:`limit_surface` for a ``PlanarPatch``: every sample's
    friction is a segment ``|s_i| ≤ μ N w_i`` along its tangent, their loads ``(f_t, τ_z)``
    a convex polygon, sampled in ``n_directions`` directions of scaled loads
    ``(f_t/μN, τ_z/τ_max)``. Friction along a straight patch has no in-plane moment; an arc's
    comes from its curvature."""
    arrays = []
    for name in ("points", "normals", "weights"):
        if not hasattr(patch, name):
            raise ArgumentTypeError(f"patch must be a planar patch, got {type(patch).__name__}")
        arrays.append(np.ascontiguousarray(getattr(patch, name), dtype=np.float64))
    p, n, w = arrays
    if p.ndim != 2 or p.shape[1] != 2:
        raise ArgumentTypeError(
            f"limit_curve needs a planar patch (points of shape (n, 2)), got {p.shape}: use "
            "limit_surface for a spatial one"
        )
    samples, f, t, err, tau, c, nn = _core.limit_curve(
        (p, n, w), real("mu", mu), real("normal_force", normal_force), n_directions
    )
    samples.flags.writeable = False
    return LimitCurve(
        samples, float(f), float(t), float(err), float(tau), np.array(c), np.array(nn)
    )


def mujoco_friction(patch: object, mu: float) -> tuple[float, float, float]:
    """MuJoCo ``friction`` ``(sliding, torsional, rolling)`` of a spatial patch.

    ``sliding = μ``; ``torsional = γ = τ_max / N`` (a length: MuJoCo's torsional coefficient
    is the torque about the normal per newton of normal force, and its elliptic cone is the
    limit-surface ellipsoid with semi-axes ``μN`` and ``γN``); ``rolling = 0``: the set of
    cones carries no rolling moment beyond its fixed normal loads' (MuJoCo clamps it to 1e-5).
    """
    p, n, w = _arrays(patch)
    s, t, r = _core.mujoco_friction((p, n, w), real("mu", mu))
    return float(s), float(t), float(r)


def mujoco_attributes(
    patch: object,
    mu: float,
    condim: int = 4,
    element: str = "geom",
    geoms: tuple[str, str] | None = None,
) -> str:
    """MuJoCo XML attributes for the patch's friction: ``condim="4" friction="μ γ ρ"`` for a
    ``<geom>``, or a full ``<pair geom1=… geom2=… condim=… friction="μ μ γ ρ ρ"/>`` element
    (``element="pair"``, with ``geoms`` its two geom names). ``condim`` 3, 4 or 6."""
    if condim not in (3, 4, 6):
        raise ArgumentError(f"condim must be 3, 4 or 6, got {condim!r}")
    s, t, r = mujoco_friction(patch, mu)
    if element == "geom":
        return f'condim="{condim}" friction="{s:.6g} {t:.6g} {r:.6g}"'
    if element == "pair":
        if geoms is None or len(geoms) != 2:
            raise ArgumentError("element='pair' needs geoms=(geom1, geom2)")
        return (
            f'<pair geom1="{geoms[0]}" geom2="{geoms[1]}" condim="{condim}" '
            f'friction="{s:.6g} {s:.6g} {t:.6g} {r:.6g} {r:.6g}"/>'
        )
    raise ArgumentError(f"element must be 'geom' or 'pair', got {element!r}")


def depth_from_arc_length(
    arc_length: ArrayLike, radius: float, finger_radius: float
) -> NDArray[np.float64]:
    """The indentation δ of a ball fingertip (radius r) into a cylinder or sphere (radius R)
    whose section arc is ``s``: ``β = s/(2R)`` and ``d = R cos β + √(r² − R² sin² β)``,
    ``δ = R + r − d`` (the circle–circle intersection, inverted)."""
    s = np.asarray(arc_length, dtype=np.float64)
    big_r, r = float(radius), float(finger_radius)
    beta = s / (2.0 * big_r)
    disc = r * r - (big_r * np.sin(beta)) ** 2
    if np.any(disc < 0) or np.any(s < 0):
        raise ArgumentError(f"arc length longer than a fingertip of radius {r} can make")
    return big_r + r - (big_r * np.cos(beta) + np.sqrt(disc))


def hertz_patch_law(
    young_modulus: float,
    object_radius: float,
    finger_radius: float,
    poisson: float = 0.5,
    object_shape: str = "cylinder",
) -> PatchLawFit:
    """The patch-size law ``s = k N^(1/3)`` of Hertz's theory (eq. 14) for an elastic ball
    fingertip (Young's modulus E, Poisson's ratio ν; ``E* = E/(1 − ν²)``) on a rigid sphere or
    cylinder's side: ``s`` is the section arc ``2a_x`` of the contact ellipse.

    Sphere: ``a = (3 N R_e / 4E*)^(1/3)``, ``R_e = R r/(R + r)``. Cylinder: principal relative
    radii ``R'_x = R r/(R + r)`` (the section) and ``R'_y = r`` (along the axis), Greenwood's
    equivalent radius ``√(R'_x R'_y)`` for ``√(a_x a_y)`` and ``a_x/a_y ≈ (R'_x/R'_y)^(2/3)``
    (Johnson, *Contact Mechanics*, §4.2; within a few per cent for these ratios). Units: E in
    force per length², lengths in the unit of the radii.
    """
    e = float(young_modulus)
    nu = float(poisson)
    if not (math.isfinite(e) and e > 0):
        raise ArgumentError(f"young_modulus must be finite and > 0, got {young_modulus}")
    if not -1.0 < nu <= 0.5:
        raise ArgumentError(f"poisson must be in (-1, 0.5], got {poisson}")
    big_r, r = float(object_radius), float(finger_radius)
    if not (big_r > 0 and r > 0 and math.isfinite(big_r) and math.isfinite(r)):
        raise ArgumentError("object_radius and finger_radius must be finite and > 0")
    from softgrasp_rs.patch import _ball_patch

    _ball_patch(object_shape)  # the shape's name: "cylinder" or "sphere"
    e_star = e / (1.0 - nu * nu)
    rx = big_r * r / (big_r + r)
    if object_shape == "sphere":
        a1 = (3.0 * rx / (4.0 * e_star)) ** (1.0 / 3.0)
    else:
        re = math.sqrt(rx * r)
        a1 = (3.0 * re / (4.0 * e_star)) ** (1.0 / 3.0) * (rx / r) ** (1.0 / 3.0)
    k = 2.0 * a1
    third = 1.0 / 3.0
    return PatchLawFit(k, third, (third, third), (k, k), 1.0, 0, 0, 0.0, 0.0, True)


@dataclass(frozen=True)
class TorsionLaw:
    """τ_max and γ against the squeeze force, and their power law ``γ = γ_1 N^q``.

    Attributes:
        normal_force: (m,) forces N.
        arc_length: (m,) section arc lengths s(N) of the patch law.
        depth: (m,) indentations δ(N).
        tau_max: (m,) τ_max(N); gamma: (m,) γ(N) = τ_max/N.
        gamma_1: γ at N = 1 of the fitted law; q: its exponent (τ ∝ N^(1+q)).
    """

    normal_force: NDArray[np.float64]
    arc_length: NDArray[np.float64]
    depth: NDArray[np.float64]
    tau_max: NDArray[np.float64]
    gamma: NDArray[np.float64]
    gamma_1: float
    q: float


def torsion_law(
    fit: PatchLawFit,
    mu: float,
    normal_force: ArrayLike,
    radius: float,
    finger_radius: float,
    object_shape: str = "cylinder",
    profile: str = "hertz",
    **patch_kwargs: int,
) -> TorsionLaw:
    """τ_max(N) and γ(N) of a ball fingertip on a cylinder's side or a sphere as the patch
    grows with the squeeze: the section arc ``s = k N^p`` of a fitted law
    (:class:`~softgrasp_rs.patch_law.PatchLawFit`, e.g. ``patch_law.thesis_fits()["30A"]
    ["power"]``, its Hertz form, or :func:`hertz_patch_law` from Young's modulus) gives
    δ(N) (:func:`depth_from_arc_length`), the patch at δ its γ. ``γ = γ_1 N^q`` is fitted in
    log space; the patch grows like ``s`` so ``q ≈ p`` and ``τ_max ∝ N^(1+p)`` (the power law
    of Xydas & Kao, 1999). Extra keyword arguments (sample counts) go to the patch."""
    from softgrasp_rs.patch import _ball_patch

    forces = np.atleast_1d(np.asarray(normal_force, dtype=np.float64))
    if forces.ndim != 1 or forces.size < 2 or not np.all(np.isfinite(forces) & (forces > 0)):
        raise ArgumentError("normal_force must be at least two finite forces > 0")
    k, p = float(fit.k), float(fit.p)
    arcs = k * forces**p
    depths = depth_from_arc_length(arcs, radius, finger_radius)
    on_shape = _ball_patch(object_shape)
    gammas = []
    for d in depths:
        patch = on_shape(radius, finger_radius, 0.0, float(d), profile=profile, **patch_kwargs)
        gammas.append(torsion(patch, mu, 1.0).gamma)
    g = np.array(gammas)
    q, log_g1 = np.polyfit(np.log(forces), np.log(g), 1)
    return TorsionLaw(forces, arcs, depths, g * forces, g, float(math.exp(log_g1)), float(q))
