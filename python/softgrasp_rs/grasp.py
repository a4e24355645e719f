"""Patches and grasps on any object: fingertip poses → patches → set-of-cones wrenches.

A fingertip's *pose* is a 4 × 4 homogeneous rigid transform from its frame to the object's;
its +z axis (third column) is the approach. The kernel moves it along +z until it first
touches the object (a parry shape cast), then presses it ``depth`` further. Its *patch* is
the part of the object's surface inside the undeformed fingertip (section 4 of the thesis),
sampled in a polar layout around the first-touch point whose last ring lies on the patch's
edge (see ``rust/softgrasp-core/src/patch/surface.rs``).

Contact models (``model=``): ``"point"`` — a friction cone at each first-touch point (the
model of Dex-Net and graspnetAPI); ``"soft_finger"`` — that point plus torsion ``|τ_n| ≤ γ
f_n`` (Table 1) with γ from the patch; ``"set_of_cones"`` — a cone at every patch sample;
``"elastic_patch"`` — the patch's pressure fixed by elasticity (its weights), per-point
friction on it, one magnitude per contact: ``edges`` support points of its limit set plus its
two torsions (the kernel's ``grasp::elastic_generators``), a cone inside the set of cones'.

Lengths in the object's unit, forces in newtons, angles in radians.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError
from softgrasp_rs.objects import Fingertip, Object
from softgrasp_rs.patch import SpatialPatch, _frozen

__all__ = [
    "GRASP_CONTACT_MODELS",
    "ObjectPatch",
    "SqueezeForces",
    "contact_patch",
    "grasp_wrenches",
    "squeeze_forces",
]

#: The contact models of grasps on objects (read from the kernel).
GRASP_CONTACT_MODELS: tuple[str, ...] = tuple(_core.GRASP_CONTACT_MODELS)

#: Default upper bound on a patch's samples: the centre and 4 rings of 8 (the layout
#: ``PatchLayout::from_max_points`` picks; read from the kernel).
DEFAULT_MAX_POINTS: int = _core.DEFAULT_MAX_POINTS


@dataclass(frozen=True)
class ObjectPatch(SpatialPatch):
    """A fingertip's patch on an object (a :class:`~softgrasp_rs.SpatialPatch`) with its
    placement.

    Attributes:
        points, normals, weights, area: as :class:`~softgrasp_rs.SpatialPatch` (normals into
            the object, weights summing to 1), in the object's frame.
        contact_point: (3,) the first-touch point (the point-contact model).
        contact_normal: (3,) the object's unit normal there, into the object.
        pose: (4, 4) the fingertip's pose once pressed in.
    """

    contact_point: NDArray[np.float64]
    contact_normal: NDArray[np.float64]
    pose: NDArray[np.float64]


@dataclass(frozen=True)
class SqueezeForces:
    """The least total normal force that holds a load (newtons), and each finger's share."""

    total: float
    per_finger: NDArray[np.float64]


def _check(obj: object, tip: object) -> None:
    if not isinstance(obj, Object):
        raise ArgumentTypeError(f"obj must be a softgrasp_rs.Object, got {type(obj).__name__}")
    if not isinstance(tip, Fingertip):
        raise ArgumentTypeError(f"tip must be a softgrasp_rs.Fingertip, got {type(tip).__name__}")


def _poses(value: ArrayLike, name: str = "poses", *, batched: bool = False) -> NDArray[np.float64]:
    """Fingertip poses as a contiguous float64 array: (F, 4, 4) — a single (4, 4) pose is
    lifted — or, ``batched``, (B, F, 4, 4). The shape check is the kernel's (one place)."""
    return _core.pose_array(value, name, batched)


def _layout(max_points: int) -> tuple[int, int]:
    return _core.patch_layout(max_points)


def _grasp_group(
    obj: Object, tip: Fingertip, depth: float, model: str, edges: int, max_points: int
) -> tuple[Any, ...]:
    """The grasp bindings' argument group ``(obj, tip, depth, model, edges, rings, sectors)``
    (the kernel's ``GraspArgs``), after the object and fingertip type checks."""
    _check(obj, tip)
    rings, sectors = _layout(max_points)
    return (obj, tip, depth, model, edges, rings, sectors)


def contact_patch(
    obj: Object,
    tip: Fingertip,
    pose: ArrayLike,
    depth: float,
    *,
    max_points: int = DEFAULT_MAX_POINTS,
) -> ObjectPatch:
    """The patch of ``tip`` placed at ``pose`` and pressed ``depth`` into ``obj``.

    Args:
        obj: the object; tip: the fingertip.
        pose: (4, 4) rigid transform of the fingertip in the object's frame; it approaches
            along its +z axis and must start outside the object.
        depth: indentation past the first touch, ``0 < depth < tip.thickness``.
        max_points: most samples (≥ 1): the centre and as many full rings as fit, the last on
            the patch's edge.

    Returns:
        An :class:`ObjectPatch`.

    Raises:
        ValueError: a fingertip that misses or starts inside the object, a pose that is not
            rigid, a depth outside ``(0, thickness)``, a degenerate patch.
    """
    _check(obj, tip)
    rings, sectors = _layout(max_points)
    p, n, w, area, cp, cn, pressed = _core.contact_patch(obj, tip, pose, depth, rings, sectors)
    return ObjectPatch(
        _frozen(p), _frozen(n), _frozen(w), float(area), _frozen(cp), _frozen(cn), _frozen(pressed)
    )


def grasp_wrenches(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    mu: float,
    *,
    model: str = "set_of_cones",
    edges: int = 8,
    max_points: int = DEFAULT_MAX_POINTS,
    torque_scale: float | None = None,
) -> NDArray[np.float64]:
    """Primitive wrenches of a grasp by F fingertips (all ``tip``), about ``obj.centre``.

    Args:
        poses: (F, 4, 4) fingertip poses (see :func:`contact_patch`).
        depth: every fingertip's indentation; mu: friction coefficient ≥ 0.
        model: ``"point"``, ``"soft_finger"``, ``"set_of_cones"`` or ``"elastic_patch"``
            (module docs).
        edges: m ≥ 3 cone edges per contact point.
        torque_scale: L > 0 (default ``obj.length``).

    Returns:
        (M, 6) rows ``(f, (p − c) × f / L)``, fingertip by fingertip; feed them to
        :func:`softgrasp_rs.force_closure` / :func:`softgrasp_rs.epsilon_quality`.
    """
    grasp = _grasp_group(obj, tip, depth, model, edges, max_points)
    return _core.grasp_wrenches(grasp, poses, mu, torque_scale)


def squeeze_forces(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    mu: float,
    *,
    weight: float = 1.0,
    gravity: ArrayLike = (0.0, 0.0, -1.0),
    load: ArrayLike | None = None,
    model: str = "set_of_cones",
    edges: int = 8,
    max_points: int = DEFAULT_MAX_POINTS,
) -> SqueezeForces | None:
    """The least total normal force with which the fingertips hold ``obj`` under a load: the
    linear program ``min Σλ`` over non-negative cone-edge forces that balance it (the
    thesis's squeeze-force LP, on any patch set in 3-D).

    Args:
        weight: the object's weight (N), acting at ``obj.centre`` along ``gravity`` (a unit
            vector in the object's frame; default −z). Forces scale linearly with it.
        load: instead of the weight, any external wrench ``(f_x, f_y, f_z, τ_x, τ_y, τ_z)``
            (N, N·length) about ``obj.centre``.
        Others as in :func:`grasp_wrenches`.

    Returns:
        :class:`SqueezeForces`, or None when no contact forces hold the load.
    """
    grasp = _grasp_group(obj, tip, depth, model, edges, max_points)
    if load is None:
        g = np.asarray(gravity, dtype=np.float64)
        if g.shape != (3,) or not np.all(np.isfinite(g)) or not np.linalg.norm(g) > 0:
            raise ArgumentError(f"gravity must be a finite non-zero (3,) vector, got {gravity!r}")
        ext = [*(float(weight) * g / np.linalg.norm(g)), 0.0, 0.0, 0.0]
    else:
        ext = [float(x) for x in np.asarray(load, dtype=np.float64).ravel()]
    out = _core.grasp_squeeze(grasp, poses, mu, ext)
    if out is None:
        return None
    total, per = out
    return SqueezeForces(float(total), _frozen(per))
