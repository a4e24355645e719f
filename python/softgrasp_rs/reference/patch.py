"""Closed-form contact patches: a round fingertip pressed into a round object (chapter 4).

The set-of-cones model (section 4, figure 19) puts a friction cone at every point of the
contact arc. This module gives the arc in closed form so the kernel can be checked.

Planar convention (:func:`contact_patch_2d`). The object is the disk of radius ``R``
centred at the origin. The contact point is on the object at angle θ above the horizontal,
on the right-hand side: ``p = R (cos θ, sin θ)``; the normal *into the object* is
``−p / R``. The undeformed fingertip is a disk of radius ``r`` whose centre is placed so
that it indents the object by ``δ`` along that inward normal:

    c = (R + r − δ) (cos θ, sin θ),   d = |c| = R + r − δ.

The patch is the arc of the object's circle inside the fingertip disk, ``θ ± β``, with β
from the circle–circle intersection (law of cosines)

    cos β = (R² + d² − r²) / (2 R d),   arc length s = 2 R β.

Angles in radians; lengths in any consistent unit (the thesis: cm, R = 3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, integer, non_negative, positive
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference.cones import tangent_basis

__all__ = [
    "PATCH_PROFILES",
    "ContactPatch2D",
    "SpherePatch",
    "arc_half_angle",
    "contact_patch_2d",
    "contact_patch_sphere",
]

#: Pressure profiles for the patch weights: uniform, Hertz (eq. 15), Winkler (eq. 16).
PATCH_PROFILES = ("uniform", "hertz", "winkler")


def _geometry(
    object_radius: ArrayLike, finger_radius: ArrayLike, depth: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    big_r = positive("object_radius", object_radius)
    small_r = positive("finger_radius", finger_radius)
    delta = non_negative("depth", depth)
    big_r, small_r, delta = np.broadcast_arrays(big_r, small_r, delta)
    limit = 2.0 * np.minimum(big_r, small_r)
    if np.any(delta >= limit):
        raise ArgumentError(
            "depth must be < 2*min(object_radius, finger_radius) (beyond that one disk "
            f"swallows the other), got depth {delta.max():.6g} with limit {limit.min():.6g}"
        )
    return big_r, small_r, delta


def arc_half_angle(
    object_radius: ArrayLike, finger_radius: ArrayLike, depth: ArrayLike
) -> NDArray[np.float64]:
    """Half-angle β (radians) of the contact arc, seen from the object's centre.

    ``cos β = (R² + d² − r²) / (2 R d)`` with ``d = R + r − δ`` (module docstring),
    evaluated as ``1 − cos β = δ (2r − δ) / (2 R d)`` and ``β = 2 asin √((1 − cos β)/2)``,
    which does not cancel for shallow depths (the textbook form gives β = 0 for δ = 1e-15 R,
    where β ≈ √(δ(2r − δ)/(R d)) ≈ 1.3e-8 at R = 3, r = 1). The arc length is
    ``s = 2 R β``. ``depth = 0`` (touching) gives β = 0. β grows with δ while
    ``d² > R² − r²`` (for r < R: up to δ = R + r − √(R² − r²)), then shrinks again as the
    fingertip sinks past its equator. Broadcasts.

    Args:
        object_radius: R > 0.
        finger_radius: r > 0.
        depth: indentation δ, 0 ≤ δ < 2 min(R, r).
    """
    big_r, small_r, delta = _geometry(object_radius, finger_radius, depth)
    d = big_r + small_r - delta
    one_minus_cos = delta * (2.0 * small_r - delta) / (2.0 * big_r * d)
    return 2.0 * np.arcsin(np.sqrt(np.clip(one_minus_cos / 2.0, 0.0, 1.0)))


@dataclass(frozen=True)
class ContactPatch2D:
    """A sampled planar contact arc (see :func:`contact_patch_2d`).

    Attributes:
        points: (n, 2) points on the object's circle, from the bottom end (θ − β) to the
            top end (θ + β), evenly spaced in angle.
        normals: (n, 2) unit normals into the object at those points, ``−points / R``.
        weights: (n,) pressure weights, non-negative, summing to 1.
        angles: (n,) the points' polar angles φ_k.
        arc_length: s = 2 R β.
        half_angle: β.
        finger_centre: (2,) centre of the undeformed fingertip disk.
    """

    points: NDArray[np.float64]
    normals: NDArray[np.float64]
    weights: NDArray[np.float64]
    angles: NDArray[np.float64]
    arc_length: float
    half_angle: float
    finger_centre: NDArray[np.float64]


def _count(n_points: int, minimum: int) -> int:
    return integer("n_points", n_points, minimum)


def contact_patch_2d(
    object_radius: float,
    finger_radius: float,
    theta: float,
    depth: float,
    n_points: int,
    profile: str = "uniform",
) -> ContactPatch2D:
    """Sample the planar contact arc with pressure weights (section 4, eq. 15–16).

    Points ``φ_k = θ − β + 2βk/(n − 1)``, k = 0 … n − 1, *including both arc ends*
    (``n_points = 1`` gives the centre point alone, the centre-point model). Weights, before
    normalising to sum 1:

    - ``"uniform"``: 1 at every point;
    - ``"hertz"``: semi-elliptic in arc length from the patch centre (eq. 15),
      ``√(1 − u²)`` with ``u = (φ − θ)/β``; zero at both ends;
    - ``"winkler"``: the local overlap depth (eq. 16, q = k w): ``r − |q_k − c|``, how far
      the object point q_k lies inside the undeformed fingertip disk; δ at the centre, zero
      at both ends.

    When β = 0 (depth 0) every point is the contact point and the weights are uniform.

    Args:
        object_radius: R > 0.
        finger_radius: r > 0.
        theta: contact angle θ above the horizontal, radians (finite).
        depth: indentation δ, 0 ≤ δ < 2 min(R, r).
        n_points: number of samples, ≥ 1 (≥ 3 for "hertz"/"winkler" with δ > 0, whose
            pressure vanishes at both ends).
        profile: one of :data:`PATCH_PROFILES`.
    """
    if profile not in PATCH_PROFILES:
        raise ArgumentError(f"unknown profile {profile!r}: expected one of {PATCH_PROFILES}")
    n = _count(n_points, 1)
    th = float(finite("theta", as_float_array("theta", theta)))
    big_r, small_r, delta = (float(x) for x in _geometry(object_radius, finger_radius, depth))
    beta = float(arc_half_angle(big_r, small_r, delta))
    d = big_r + small_r - delta

    u = np.linspace(-1.0, 1.0, n) if n > 1 else np.zeros(1)
    angles = th + beta * u
    radial = np.stack([np.cos(angles), np.sin(angles)], axis=-1)

    if beta == 0.0 or profile == "uniform":
        raw = np.ones(n)
    elif profile == "hertz":
        raw = np.sqrt(np.clip(1.0 - u**2, 0.0, None))
    else:  # winkler: overlap depth r − |q − c|, |q − c|² = R² + d² − 2Rd cos(φ − θ)
        gap = np.sqrt(big_r**2 + d**2 - 2.0 * big_r * d * np.cos(angles - th))
        raw = np.clip(small_r - gap, 0.0, None)
    total = raw.sum()
    if total <= 0.0:
        raise ArgumentError(
            f"profile {profile!r} is zero at both arc ends: use n_points >= 3, got {n}"
        )
    return ContactPatch2D(
        points=big_r * radial,
        normals=-radial,
        weights=raw / total,
        angles=angles,
        arc_length=2.0 * big_r * beta,
        half_angle=beta,
        finger_centre=d * np.array([np.cos(th), np.sin(th)]),
    )


@dataclass(frozen=True)
class SpherePatch:
    """Boundary of a spherical fingertip's patch on a sphere or a cylinder's side.

    Attributes:
        boundary: (m, 3) closed loop of boundary points on the object's surface, in order
            (the last point connects back to the first).
        contact_point: (3,) the patch centre on the object, ``R (cos θ, sin θ, 0)``.
        normal: (3,) unit normal into the object at the contact point.
        half_angle: β, the patch's angular half-width in the x–y cross-section (the 2-D arc
            of :func:`arc_half_angle`).
        axial_half_length: the largest |z| on the boundary (sphere: R sin β; cylinder:
            √(δ (2r − δ))).
        finger_centre: (3,) centre of the undeformed fingertip sphere.
    """

    boundary: NDArray[np.float64]
    contact_point: NDArray[np.float64]
    normal: NDArray[np.float64]
    half_angle: float
    axial_half_length: float
    finger_centre: NDArray[np.float64]


def contact_patch_sphere(
    object_radius: float,
    finger_radius: float,
    depth: float,
    n_points: int,
    theta: float = 0.0,
    object_shape: str = "sphere",
) -> SpherePatch:
    """Closed-form patch boundary of a spherical fingertip pressed into a sphere or cylinder.

    The 3-D version of :func:`contact_patch_2d`: the object (radius R, centre the origin;
    a cylinder has its axis along z) is touched at ``p = R (cos θ, sin θ, 0)``; the
    fingertip sphere of radius r has centre ``c = (R + r − δ)(cos θ, sin θ, 0)``. The
    boundary is where the fingertip sphere meets the object surface.

    - ``object_shape="sphere"``: a circle of angular radius β around p (the same β as in
      2-D): centre ``R cos β û``, radius ``R sin β``, in the plane normal to
      ``û = p / R``; ``n_points`` (≥ 3) points ``ψ_k = 2πk/n`` from the
      :func:`~softgrasp_rs.reference.cones.tangent_basis` of û.
    - ``object_shape="cylinder"``: points ``(R cos φ, R sin φ, ±z(φ))`` with
      ``z(φ)² = r² − (R² + d² − 2Rd cos(φ − θ))`` for φ in θ ± β (``n_points`` ≥ 2 values
      including the ends, where z = 0): the upper branch from θ − β to θ + β then the
      lower branch back, without repeating the ends (2n − 2 points).
    """
    if object_shape not in ("sphere", "cylinder"):
        raise ArgumentError(f"object_shape must be 'sphere' or 'cylinder', got {object_shape!r}")
    n = _count(n_points, 3 if object_shape == "sphere" else 2)
    th = float(finite("theta", as_float_array("theta", theta)))
    big_r, small_r, delta = (float(x) for x in _geometry(object_radius, finger_radius, depth))
    beta = float(arc_half_angle(big_r, small_r, delta))
    d = big_r + small_r - delta
    u_hat = np.array([np.cos(th), np.sin(th), 0.0])

    if object_shape == "sphere":
        t1, t2 = tangent_basis(u_hat)
        psi = 2.0 * np.pi * np.arange(n) / n
        ring = np.cos(psi)[:, np.newaxis] * t1 + np.sin(psi)[:, np.newaxis] * t2
        boundary = big_r * (np.cos(beta) * u_hat + np.sin(beta) * ring)
        axial = big_r * np.sin(beta)
    else:
        phi = th + beta * np.linspace(-1.0, 1.0, n)
        z = np.sqrt(
            np.clip(small_r**2 - (big_r**2 + d**2 - 2.0 * big_r * d * np.cos(phi - th)), 0, None)
        )
        upper = np.stack([big_r * np.cos(phi), big_r * np.sin(phi), z], axis=-1)
        lower = upper[-2:0:-1] * np.array([1.0, 1.0, -1.0])
        boundary = np.concatenate([upper, lower], axis=0)
        axial = float(np.sqrt(delta * (2.0 * small_r - delta)))
    return SpherePatch(
        boundary=boundary,
        contact_point=big_r * u_hat,
        normal=-u_hat,
        half_angle=beta,
        axial_half_length=float(axial),
        finger_centre=d * u_hat,
    )
