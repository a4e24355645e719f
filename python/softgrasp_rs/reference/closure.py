"""Force closure: the convex-hull test (eq. 7–8), Nguyen's two-finger test, appendix 3.

A grasp is in force closure when the origin lies *strictly inside* the convex hull of its
primitive wrenches (eq. 7; Murray et al.: equivalently the wrenches positively span the
wrench space, or no v ≠ 0 has v·w_i ≥ 0 for all i). Boundary cases (the origin on a facet,
e.g. exactly at θ = θ_max) are *not* force closure.

Planar wrenches are ``(f_x, f_y, τ/L)`` (see :mod:`softgrasp_rs.reference.wrench`); lengths in
any unit, angles in radians.
"""

from __future__ import annotations

from itertools import combinations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs._validate import as_float_array, finite, non_negative
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.reference.cones import cone_edges_2d, friction_half_angle, unit_vectors
from softgrasp_rs.reference.wrench import planar_wrench

__all__ = [
    "eq8_wrench_matrix",
    "force_closure_hull",
    "nguyen_angles",
    "nguyen_set_of_cones",
    "nguyen_two_finger",
    "planar_force_balance",
    "planar_primitive_wrenches",
    "separating_direction",
]


def _wrench_rows(wrenches: ArrayLike) -> NDArray[np.float64]:
    w = finite("wrenches", as_float_array("wrenches", wrenches))
    if w.ndim != 2 or w.shape[1] < 1:
        raise ArgumentError(
            f"wrenches must be a 2-D array (k wrenches, d components), got {w.shape}"
        )
    return w


def _normal_to(rows: NDArray[np.float64]) -> NDArray[np.float64]:
    """The generalised cross product of d−1 vectors in R^d (a vector orthogonal to all).

    Component k is (−1)^k times the minor of ``rows`` without column k; it is zero iff the
    rows are linearly dependent. For d = 3 this is the ordinary cross product.
    """
    d = rows.shape[1]
    return np.array([(-1) ** k * np.linalg.det(np.delete(rows, k, axis=1)) for k in range(d)])


def separating_direction(wrenches: ArrayLike, tol: float = 1e-9) -> NDArray[np.float64] | None:
    """A direction v ≠ 0 with v·w_i ≥ 0 for every wrench, or None if there is none.

    The readable algorithm behind :func:`force_closure_hull`. Zero wrenches are dropped and
    each other one is scaled to unit length (this does not change the cone they span, and
    makes the test independent of the wrench sizes). Then:

    1. rank check: if the wrenches span less than R^d, any normal of their span separates;
    2. facet check: if the cone they span is not all of R^d, it has a facet, and a facet is
       spanned by d − 1 independent wrenches; so try the normal v of every (d−1)-subset
       and return it (or −v) if every wrench lies on one side of it.

    Cost: about C(k, d−1)·k dot products, meant for planar sets (d = 3) of up to a few
    hundred wrenches; the Rust kernel is the fast path.

    Args:
        wrenches: (k, d) primitive wrenches.
        tol: tolerance on unit vectors: singular values below it count as rank loss, and
            v·w ≥ −tol counts as "on the non-negative side" (so borderline → separated).
    """
    w = _wrench_rows(wrenches)
    tol = float(non_negative("tol", tol))
    d = w.shape[1]
    # Closure depends only on directions: drop zero wrenches and scale every other one to unit
    # length on its own (as the kernel does), so the test is the same whatever the wrench
    # sizes, even spanning hundreds of decades. Dividing by the largest entry first keeps
    # the norm from overflowing or underflowing.
    peak = np.abs(w).max(axis=1, initial=0.0)
    keep = peak > 0.0
    v = w[keep] / peak[keep, np.newaxis]
    u = v / np.linalg.norm(v, axis=1)[:, np.newaxis]
    if len(u) == 0:
        return np.eye(d)[0]
    _, sv, vt = np.linalg.svd(u, full_matrices=True)
    rank = int(np.sum(sv > tol))
    if rank < d:
        return vt[-1]  # orthogonal to every wrench: v·w_i = 0 for all i
    for subset in combinations(range(len(u)), d - 1):
        v = _normal_to(u[list(subset)])
        length = np.linalg.norm(v)
        if length <= tol:
            continue  # dependent subset: spans no facet
        v /= length
        dots = u @ v
        if np.all(dots >= -tol):
            return v
        if np.all(dots <= tol):
            return -v
    return None


def force_closure_hull(wrenches: ArrayLike, tol: float = 1e-9) -> bool:
    """Force closure by the convex-hull test of eq. 7–8: origin strictly inside co(S).

    Args:
        wrenches: (k, d) primitive wrenches, e.g. from :func:`planar_primitive_wrenches`
            (d = 3) or the columns of eq. 8's matrix (transpose it first).
        tol: see :func:`separating_direction`.

    Returns:
        True iff the wrenches positively span R^d (no separating direction exists).
    """
    return separating_direction(wrenches, tol) is None


def planar_primitive_wrenches(
    points: ArrayLike,
    normals: ArrayLike,
    mu: float,
    reference: ArrayLike = (0.0, 0.0),
    torque_scale: float = 1.0,
) -> NDArray[np.float64]:
    """The primitive wrenches of planar point contacts with friction (eq. 4, 7).

    Each contact contributes its two cone edges ``n ± μ t`` (see
    :func:`~softgrasp_rs.reference.cones.cone_edges_2d`) applied at its point.

    Args:
        points: (k, 2) contact points.
        normals: (k, 2) inward normals (normalised here).
        mu: coefficient of static friction ≥ 0.
        reference: point about which torques are taken (e.g. the centre of mass).
        torque_scale: characteristic length L > 0 dividing torques.

    Returns:
        (2k, 3): rows ``2i`` and ``2i + 1`` are the edges ``n_i + μ t_i``, ``n_i − μ t_i``.
    """
    p = finite("points", as_float_array("points", points))
    n = unit_vectors("normals", normals, 2)
    if p.ndim != 2 or p.shape != n.shape:
        raise ArgumentError(f"points and normals must both be (k, 2), got {p.shape}, {n.shape}")
    edges = cone_edges_2d(n, mu)  # (k, 2, 2)
    at = np.repeat(p[:, np.newaxis, :], 2, axis=1)
    return planar_wrench(edges, at, reference, torque_scale).reshape(-1, 3)


def eq8_wrench_matrix(
    theta1: float, theta2: float, theta3: float, theta4: float
) -> NDArray[np.float64]:
    """The 3×4 matrix of eq. 8 (figure 8): the four cone-edge wrenches of two contacts.

    The frame has its origin at the midpoint of the connecting line, y along it; contact 1
    at (0, −1) with edges (−sin θ1, cos θ1), (sin θ2, cos θ2), contact 2 at (0, 1) with
    edges (−sin θ3, −cos θ3), (sin θ4, −cos θ4); θ_j is the angle from the connecting line
    to edge j, positive when the line is inside that side of the cone. Columns are the
    wrenches ``(f_x, f_y, τ)``; the grasp is in force closure iff ``G x = b`` has x ≥ 0 for
    every b, i.e. ``force_closure_hull(eq8_wrench_matrix(...).T)``.
    """
    angles = finite("theta", as_float_array("theta", [theta1, theta2, theta3, theta4]))
    if angles.shape != (4,):
        raise ArgumentError(f"theta1..theta4 must be four scalars, got shape {angles.shape}")
    s, c = np.sin(angles), np.cos(angles)
    return np.array(
        [
            [-s[0], s[1], -s[2], s[3]],
            [c[0], c[1], -c[2], -c[3]],
            [-s[0], s[1], s[2], -s[3]],
        ]
    )


def nguyen_angles(
    p1: ArrayLike, n1: ArrayLike, p2: ArrayLike, n2: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Angles (radians) between the connecting line and each contact's inward normal.

    Returns ``(angle(p2 − p1, n1), angle(p1 − p2, n2))``, each in [0, π]; broadcasts over
    (..., d) with d = 2 or 3.
    """
    a = finite("p1", as_float_array("p1", p1))
    b = finite("p2", as_float_array("p2", p2))
    d = a.shape[-1] if a.ndim else 0
    if d not in (2, 3):
        raise ArgumentError(f"p1 must have shape (..., 2) or (..., 3), got {a.shape}")
    m1 = unit_vectors("n1", n1, d)
    m2 = unit_vectors("n2", n2, d)
    line = b - a
    length = np.linalg.norm(line, axis=-1, keepdims=True)
    if np.any(length == 0):
        raise ArgumentError("p1 and p2 must be distinct contact points")
    u = line / length

    def angle(x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.float64]:
        cos = np.sum(x * y, axis=-1)
        sin = np.sqrt(np.clip(np.sum(x * x, axis=-1) * np.sum(y * y, axis=-1) - cos**2, 0, None))
        return np.arctan2(sin, cos)

    return angle(u, m1), angle(-u, m2)


def nguyen_two_finger(
    p1: ArrayLike, n1: ArrayLike, p2: ArrayLike, n2: ArrayLike, mu: ArrayLike
) -> NDArray[np.bool_]:
    """Nguyen's two-finger condition (section 2.3, figure 8 case i).

    Two point contacts with friction are in force closure iff the line between them lies
    strictly inside both friction cones: each angle of :func:`nguyen_angles` < α = atan μ
    (the fingers squeeze, as on any convex object). The hull test is symmetric under
    w → −w, so the mirror case, both cones containing the line pointing *away* from the
    other contact (an expanding grasp, each angle > π − α), is force closure too and is
    included; it cannot occur with inward normals on a convex object.
    """
    alpha = friction_half_angle(mu)
    a1, a2 = nguyen_angles(p1, n1, p2, n2)
    squeeze = (a1 < alpha) & (a2 < alpha)
    expand = (np.pi - a1 < alpha) & (np.pi - a2 < alpha)
    return squeeze | expand


def nguyen_set_of_cones(
    points1: ArrayLike, normals1: ArrayLike, points2: ArrayLike, normals2: ArrayLike, mu: float
) -> bool:
    """Set-of-cones Nguyen test (Caraza & Yun; section 4.2): some pair of patch points,
    one in each patch, has its connecting line inside both of their friction cones.

    Args:
        points1, normals1: (k1, 2|3) points and inward normals of finger 1's patch.
        points2, normals2: (k2, 2|3) the same for finger 2.
        mu: coefficient of static friction ≥ 0.
    """
    arrays = {}
    for name, value in (
        ("points1", points1),
        ("normals1", normals1),
        ("points2", points2),
        ("normals2", normals2),
    ):
        arr = finite(name, as_float_array(name, value))
        if arr.ndim != 2 or arr.shape[1] not in (2, 3):
            raise ArgumentError(f"{name} must have shape (k, 2) or (k, 3), got {arr.shape}")
        arrays[name] = arr
    p1 = arrays["points1"][:, np.newaxis]
    q1 = arrays["normals1"][:, np.newaxis]
    p2 = arrays["points2"][np.newaxis]
    q2 = arrays["normals2"][np.newaxis]
    return bool(np.any(nguyen_two_finger(p1, q1, p2, q2, mu)))


def planar_force_balance(
    theta: ArrayLike,
    radius: ArrayLike,
    f1: ArrayLike,
    f2: ArrayLike,
    weight: ArrayLike = 0.0,
) -> NDArray[np.float64]:
    """The net planar wrench of the symmetric two-finger grasp, appendix 3, as printed.

    ``f1 = (F_c1^1, F_c1^2)`` and ``f2`` are (normal, tangential) contact forces (N) of the
    left and right fingers at angle θ above the horizontal. Appendix 3 gives

        f_x = F1¹ cos θ + F1² sin θ − F2¹ cos θ − F2² sin θ
        f_y = −F1¹ sin θ + F1² cos θ − F2¹ sin θ + F2² cos θ − mg
        τ_z = R cos θ (F1¹ sin θ − F1² cos θ − F2¹ sin θ + F2² cos θ)

    Note: the thesis takes ``p_c = (∓R cos θ, 0)``, i.e. it drops the contacts' height
    R sin θ from the moment arm; τ_z here follows the thesis literally. It equals the true
    torque when the horizontal components balance (f_x = 0 and F1x = −F2x). Zero in all
    three components means equilibrium.

    Returns:
        (..., 3) array ``(f_x, f_y, τ_z)``.
    """
    t = finite("theta", as_float_array("theta", theta))
    r = non_negative("radius", radius)
    a = finite("f1", as_float_array("f1", f1))
    b = finite("f2", as_float_array("f2", f2))
    for name, arr in (("f1", a), ("f2", b)):
        if arr.ndim == 0 or arr.shape[-1] != 2:
            raise ArgumentError(
                f"{name} must have shape (..., 2) (normal, tangential), got {arr.shape}"
            )
    mg = finite("weight", as_float_array("weight", weight))
    c, s = np.cos(t), np.sin(t)
    fx = a[..., 0] * c + a[..., 1] * s - b[..., 0] * c - b[..., 1] * s
    fy = -a[..., 0] * s + a[..., 1] * c - b[..., 0] * s + b[..., 1] * c - mg
    tau = r * c * (a[..., 0] * s - a[..., 1] * c - b[..., 0] * s + b[..., 1] * c)
    return np.stack(np.broadcast_arrays(fx, fy, tau), axis=-1)
