"""Force closure of a grasp from its primitive wrenches: the rigorous test and ε quality.

A grasp is in *force closure* when its contacts can resist any external wrench: the origin
lies strictly inside the convex hull of the primitive wrenches (thesis eq. 7–8), i.e. the
wrenches positively span the wrench space. Planar wrenches are rows ``(f_x, f_y, τ)``,
spatial ones ``(f_x, f_y, f_z, τ_x, τ_y, τ_z)``; forces in newtons, torques in N·(length)
or divided by a characteristic length -- any consistent torque scale.

The kernel decides force closure with the scale-free tolerance :data:`FC_TOL`: every non-zero
wrench is scaled to unit length, and the grasp is in force closure iff the largest
origin-centred ball inside the hull of those unit wrenches (the *closure margin*,
:func:`closure_margin`) has radius ``> FC_TOL``. Sets with the origin on the hull's boundary,
flat (rank-deficient) sets and one-sided sets are never in force closure.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import as_float_array, scalar
from softgrasp_rs.errors import ArgumentError

FC_TOL: float = _core.FC_TOL
"""Tolerance of the rigorous test on the closure margin (unit-free), see the module docs."""

_F64 = np.dtype(np.float64)


def _wrench_set(value: ArrayLike) -> NDArray[np.float64]:
    """``value`` as a float64 array (TypeError naming ``wrenches`` if it is not numeric).

    Only coercion: the kernel checks the shape ((M, d) or (B, M, d), d in (3, 6), M >= 1)
    and the values (NaN and infinity, a ValueError naming the row), in the pass that reads
    the data. A float64 ndarray is handed on as it is (the per-call fast path).
    """
    if type(value) is np.ndarray and value.dtype is _F64:
        return value
    return as_float_array("wrenches", value)


def force_closure(wrenches: ArrayLike) -> bool:
    """Whether the primitive wrenches put the grasp in force closure (rigorous test).

    Args:
        wrenches: array of shape (M, 3) (planar ``f_x, f_y, τ``) or (M, 6) (spatial
            ``f, τ``), e.g. the edges of every friction cone of the grasp.

    Returns:
        True iff the origin is strictly inside the hull with closure margin > :data:`FC_TOL`.

    Raises:
        ValueError: wrong shape, empty set, NaN or infinity. TypeError: non-numeric data.
    """
    return bool(_core.force_closure(_wrench_set(wrenches)))


def epsilon_quality(wrenches: ArrayLike) -> float:
    """Ferrari–Canny ε: radius of the largest origin-centred ball inside the wrench hull.

    Exact (the hull's smallest facet distance, to about 1e-13 relative to the largest
    wrench), in the wrenches' own units; 0.0 when :func:`force_closure` is False (and when
    ε is below that resolution, e.g. when a single tiny wrench is essential).
    """
    return float(_core.epsilon_quality(_wrench_set(wrenches)))


def closure_margin(wrenches: ArrayLike) -> float:
    """Unit-free closure margin: ε of the unit-scaled wrenches (0.0 if the origin is outside).

    ``force_closure(w)`` is ``closure_margin(w) > FC_TOL`` (up to about 1e-13).
    """
    return float(_core.closure_margin(_wrench_set(wrenches)))


def force_closure_batch(wrenches: ArrayLike) -> NDArray[np.bool_]:
    """:func:`force_closure` of each of B wrench sets of equal size, shape (B, M, d).

    Runs in parallel in the kernel (same answers for any thread count).
    """
    return _core.force_closure_batch(_wrench_set(wrenches))


def epsilon_quality_batch(wrenches: ArrayLike) -> NDArray[np.float64]:
    """:func:`epsilon_quality` of each of B wrench sets of equal size, shape (B, M, d)."""
    return _core.epsilon_quality_batch(_wrench_set(wrenches))


def closure_margin_batch(wrenches: ArrayLike) -> NDArray[np.float64]:
    """:func:`closure_margin` of each of B wrench sets of equal size, shape (B, M, d)."""
    return _core.closure_margin_batch(_wrench_set(wrenches))


def _point(name: str, value: ArrayLike | Sequence[float]) -> tuple[float, float]:
    arr = as_float_array(name, value)
    if arr.shape != (2,):
        raise ArgumentError(f"{name} must be a 2-D point or vector (x, y), got shape {arr.shape}")
    return float(arr[0]), float(arr[1])


def nguyen_two_contacts(
    p1: ArrayLike, n1: ArrayLike, p2: ArrayLike, n2: ArrayLike, mu: float
) -> bool:
    """Nguyen's planar two-contact condition (thesis figure 8 (i), eq. 7–8).

    Two hard point contacts with friction are in force closure iff the segment joining them
    lies strictly inside both friction cones (half-angle ``atan μ``).

    Args:
        p1, p2: contact points (x, y), any length unit; distinct.
        n1, n2: inward surface normals at the contacts (need not be unit length, not zero).
        mu: coefficient of static friction, >= 0.

    Raises:
        ValueError: non-finite input, a zero normal, ``mu < 0`` or ``p1 == p2`` (checked by
            the kernel). TypeError: non-numeric input.
    """
    a1, b1, a2, b2 = (_point(k, v) for k, v in (("p1", p1), ("n1", n1), ("p2", p2), ("n2", n2)))
    return bool(_core.nguyen_two_contacts(((a1, b1), (a2, b2)), scalar("mu", mu)))
