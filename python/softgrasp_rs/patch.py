"""Contact patches: where a soft fingertip overlaps a curved object (section 4 of the thesis).

A soft fingertip pressed into an object touches it over a *patch*, not a point. The
set-of-cones model puts one Coulomb friction cone at every patch point (figure 19). These
functions sample patches with the Rust kernel (geometry from parry's queries):

- :func:`contact_patch_2d` -- a disk fingertip pressed ``depth`` into a disk object;
- :func:`contact_patch_arc` -- an arc of given length on a disk (the thesis's ``s``);
- :func:`contact_patch_sphere`, :func:`contact_patch_cylinder` -- a ball fingertip on a
  sphere or on a cylinder's side (the thesis's experiment).

Conventions (shared with :mod:`softgrasp_rs.reference.patch`):

- the object is centred at the origin (its centre of mass); a cylinder's axis is z;
- the contact centre is at polar angle θ in the x–y plane, ``R (cos θ, sin θ)``; in the
  thesis's symmetric grasp the right finger is at θ (above the horizontal) and the left
  finger at π − θ, i.e. ``R (−cos θ, sin θ)``;
- the undeformed fingertip of radius r is centred at ``(R + r − δ)(cos θ, sin θ)``, so it
  indents the object by δ along the normal at θ; the patch is the part of the object's
  surface inside it. The planar arc has half-angle β with
  ``cos β = (R² + d² − r²)/(2Rd)``, ``d = R + r − δ``, and length ``s = 2Rβ``;
- planar samples are evenly spaced in angle *including both arc ends*, counter-clockwise
  (``n_points = 1`` gives the centre point only);
- normals are unit vectors pointing *into* the object;
- weights are each sample's share of the normal force, summing to 1: planar
  ``w_i ∝ p(u_i)``, spatial ``w_i ∝ ∫ p L_i dA`` (consistent loads: ``L_i`` the sample's
  piecewise-linear hat, so the weights integrate the pressure exactly), for the
  pressure profiles ``"uniform"``, ``"hertz"`` (semi-elliptic, eq. 14–15, zero at the patch
  edge) and ``"winkler"`` (proportional to the local overlap depth: how far the point lies
  inside the undeformed fingertip, eq. 16).

Angles in radians; lengths in any consistent unit (the thesis: cm, R = 3, r = 1).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import real
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError

__all__ = [
    "PATCH_PROFILES",
    "PlanarPatch",
    "SpatialPatch",
    "contact_patch_2d",
    "contact_patch_arc",
    "contact_patch_cylinder",
    "contact_patch_sphere",
    "cylinder_patch_extent",
]

#: Pressure profiles of the patch weights: uniform, Hertz (eq. 14–15), Winkler (eq. 16).
PATCH_PROFILES: tuple[str, ...] = _core.PATCH_PROFILES


def _frozen(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a.flags.writeable = False
    return a


@dataclass(frozen=True)
class _Samples:
    """What a planar and a spatial patch share: the samples' points, normals and weights."""

    points: NDArray[np.float64]
    normals: NDArray[np.float64]
    weights: NDArray[np.float64]

    def __len__(self) -> int:
        return int(self.points.shape[0])


_PatchArrays = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], float]


@dataclass(frozen=True)
class PlanarPatch(_Samples):
    """A sampled planar contact patch (an arc of the object's boundary).

    Attributes:
        points: (n, 2) sample points on the object's boundary, counter-clockwise.
        normals: (n, 2) unit normals at ``points``, pointing into the object.
        weights: (n,) each point's share of the normal force (non-negative, sum 1).
        arc_length: length s of the contact arc.
    """

    arc_length: float

    def mirrored(self) -> PlanarPatch:
        """The mirror image in the vertical axis (x → −x): the left finger's patch of a
        symmetric grasp from the right finger's (point order kept, so it is clockwise)."""
        flip = np.array([-1.0, 1.0])
        return PlanarPatch(
            _frozen(self.points * flip),
            _frozen(self.normals * flip),
            self.weights,
            self.arc_length,
        )


@dataclass(frozen=True)
class SpatialPatch(_Samples):
    """A sampled spatial contact patch (a piece of the object's surface).

    Attributes:
        points: (n, 3) sample points on the object's surface.
        normals: (n, 3) unit normals at ``points``, pointing into the object.
        weights: (n,) each point's share of the normal force (non-negative, sum 1).
        area: the patch's area.
    """

    area: float


def _number(name: str, value: object) -> float:
    """``value`` as a float (TypeError unless a real number); the kernel checks its range."""
    return real(name, value)


#: Most samples a patch may have (the kernel's ``MAX_PATCH_SAMPLES``, which checks counts).
MAX_PATCH_SAMPLES: int = _core.MAX_PATCH_SAMPLES


def _profile(profile: object) -> str:
    if not isinstance(profile, str):
        raise ArgumentTypeError(f"profile must be a string, got {type(profile).__name__}")
    return profile  # the kernel checks the name


def _patch_2d(arrays: _PatchArrays) -> PlanarPatch:
    points, normals, weights, arc = arrays
    return PlanarPatch(_frozen(points), _frozen(normals), _frozen(weights), float(arc))


def _patch_3d(arrays: _PatchArrays) -> SpatialPatch:
    points, normals, weights, area = arrays
    return SpatialPatch(_frozen(points), _frozen(normals), _frozen(weights), float(area))


def contact_patch_2d(
    object_radius: float,
    finger_radius: float,
    theta: float,
    depth: float,
    n_points: int,
    profile: str = "uniform",
) -> PlanarPatch:
    """The planar patch of a disk fingertip pressed ``depth`` into a disk object.

    The kernel poses parry ``Ball`` shapes for the object (radius R, at the origin) and the
    fingertip (radius r, centre ``(R + r − δ)(cos θ, sin θ)``), takes the patch centre,
    normal and depth from parry's contact query, and samples the arc of the object inside
    the fingertip (arc ends checked to lie on the fingertip's boundary).

    Args:
        object_radius: R > 0 (thesis: 3 cm).
        finger_radius: r > 0 (thesis: 1 cm, a 20 mm fingertip).
        theta: polar angle of the contact centre, radians.
        depth: indentation δ, ``0 < δ ≤ 2r`` and ``δ < R + r``.
        n_points: samples ≥ 1, evenly spaced in angle, both arc ends included (1: the centre
            point). Hertz and Winkler vanish at the ends, so they need ``n_points != 2``.
        profile: ``"uniform"``, ``"hertz"`` or ``"winkler"``.

    Returns:
        A :class:`PlanarPatch` (read-only arrays).

    Raises:
        ValueError: a value outside its domain (the message says which and what is allowed).
        TypeError: a non-number, or a non-integer ``n_points``.
    """
    # Values (radii > 0, 0 < δ ≤ 2r, δ < R + r, the profile) are checked by the kernel.
    r_obj, r_tip = _number("object_radius", object_radius), _number("finger_radius", finger_radius)
    th, d = _number("theta", theta), _number("depth", depth)
    return _patch_2d(_core.contact_patch_2d(r_obj, r_tip, th, d, n_points, _profile(profile)))


def contact_patch_arc(
    object_radius: float,
    theta: float,
    arc_length: float,
    n_points: int,
    profile: str = "uniform",
) -> PlanarPatch:
    """The planar patch of given arc length s on a disk: the arc ``θ ± s/(2R)``.

    Without a fingertip shape, ``"winkler"`` uses a flat indenter whose face is the chord
    between the arc ends (overlap ``R (cos(φ − θ) − cos β)``).

    Args:
        object_radius: R > 0.
        theta: polar angle of the contact centre, radians.
        arc_length: s, ``0 ≤ s ≤ 2πR``.
        n_points: samples ≥ 1 (both arc ends included), as in :func:`contact_patch_2d`.
        profile: ``"uniform"``, ``"hertz"`` or ``"winkler"``.
    """
    r_obj, th = _number("object_radius", object_radius), _number("theta", theta)
    s = _number("arc_length", arc_length)  # 0 <= s <= 2πR: checked by the kernel
    return _patch_2d(_core.contact_patch_arc(r_obj, th, s, n_points, _profile(profile)))


def contact_patch_sphere(
    object_radius: float,
    finger_radius: float,
    theta: float,
    depth: float,
    rings: int = 4,
    sectors: int = 8,
    profile: str = "uniform",
) -> SpatialPatch:
    """The spherical-cap patch of a ball fingertip pressed into a sphere.

    The cap has half-angle α (about the object centre), ``cos α = (R² + d² − r²)/(2Rd)``,
    and area ``2πR²(1 − cos α)``. Samples: the cap centre, then ``rings`` rings at polar
    angles ``α k / rings`` (the last on the cap's edge), each of ``sectors`` points at
    azimuths ``2πj / sectors`` from the tangent ``(−sin θ, cos θ, 0)`` towards +z.

    Args:
        object_radius: R > 0; finger_radius: r > 0.
        theta: polar angle of the contact in the x–y plane, radians.
        depth: indentation δ, ``0 < δ ≤ 2r`` and ``δ < R + r``. At ``δ = 2r`` with r < R the
            fingertip touches the object at one point from inside: a zero-area patch with
            uniform weights (as for the planar patch).
        rings: ≥ 0 (0: the centre point only); sectors: ≥ 1.
        profile: ``"uniform"``, ``"hertz"`` or ``"winkler"``.
    """
    r_obj, r_tip = _number("object_radius", object_radius), _number("finger_radius", finger_radius)
    th, d = _number("theta", theta), _number("depth", depth)
    return _patch_3d(
        _core.contact_patch_sphere(r_obj, r_tip, th, d, rings, sectors, _profile(profile))
    )


def contact_patch_cylinder(
    object_radius: float,
    finger_radius: float,
    theta: float,
    depth: float,
    n_angle: int = 9,
    n_axial: int = 5,
    profile: str = "uniform",
    half_height: float | None = None,
) -> SpatialPatch:
    """The patch of a ball fingertip pressed into a cylinder's side (axis z, at z = 0).

    A surface point at angle θ + ψ and height z is in the patch iff it lies within r of the
    fingertip centre: ``|z| ≤ z_h(ψ) = √(r² − R² − d² + 2Rd cos ψ)``, ``|ψ| ≤ ψ_max`` (the
    planar β). Samples: ``n_angle`` columns at ``ψ_i = ψ_max sin(π u_i / 2)`` (``u_i`` evenly
    spaced in [−1, 1], ends included: clustered towards the narrow ends), each of
    ``n_axial`` points at ``z = z_h(ψ_i) v_j`` (``v_j`` evenly spaced in [−1, 1]); the two
    end columns are one point each. The area is ``∫ 2R z_h(ψ) dψ``.

    Args:
        object_radius: R > 0; finger_radius: r > 0.
        theta: polar angle of the contact in the x–y plane, radians.
        depth: indentation δ, ``0 < δ ≤ 2r``, ``δ < R + r``, and the fingertip must not
            enclose the whole cross-section.
        n_angle, n_axial: ≥ 1 (both 1: the centre point only).
        profile: ``"uniform"``, ``"hertz"`` or ``"winkler"``.
        half_height: the cylinder's half-height (must exceed the patch's axial half-extent
            ``√(δ(2r − δ))``); default: long enough, ``R + 2r``.
    """
    r_obj, r_tip = _number("object_radius", object_radius), _number("finger_radius", finger_radius)
    th, d = _number("theta", theta), _number("depth", depth)
    h = r_obj + 2.0 * r_tip if half_height is None else _number("half_height", half_height)
    return _patch_3d(
        _core.contact_patch_cylinder(r_obj, h, r_tip, th, d, n_angle, n_axial, _profile(profile))
    )


def _ball_patch(object_shape: object) -> Callable[..., SpatialPatch]:
    """The patch function of a ball fingertip on the thesis's ``object_shape``:
    :func:`contact_patch_cylinder` (``"cylinder"``, its side) or :func:`contact_patch_sphere`
    (``"sphere"``); a ValueError naming both for anything else."""
    if object_shape == "cylinder":
        return contact_patch_cylinder
    if object_shape == "sphere":
        return contact_patch_sphere
    raise ArgumentError(f"object_shape must be 'cylinder' or 'sphere', got {object_shape!r}")


def cylinder_patch_extent(
    object_radius: float, finger_radius: float, depth: float
) -> tuple[float, float]:
    """Closed-form ``(ψ_max, z_max)`` of a ball fingertip's patch on a cylinder's side:
    ``cos ψ_max = (R² + d² − r²)/(2Rd)`` and ``z_max = √(δ(2r − δ))``."""
    r_obj, r_tip = _number("object_radius", object_radius), _number("finger_radius", finger_radius)
    return _core.cylinder_patch_extent(r_obj, r_tip, _number("depth", depth))
