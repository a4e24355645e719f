"""Grasp datasets: labels of many grasps at once, least friction, graspnetAPI adapters.

- :func:`evaluate_grasps` — force closure and ε of ``B`` grasps of ``F`` fingertips, in the
  Rust kernel on all cores (deterministic: the same bits for any thread count), in chunks with
  ``progress(done, total)`` and Ctrl-C between them; a grasp that cannot be evaluated (a
  fingertip that misses, a degenerate patch) is marked in ``valid``, with a code from
  :data:`REASON_CODES` in ``reason``, and never fails the batch.
- :func:`min_friction` — the least friction coefficient for force closure of each grasp, by
  model, to ``tol``; :func:`graspnet_labels` bins it like graspnetAPI.
- :func:`poses_from_graspnet` — graspnetAPI ``GraspGroup`` rows as two pad poses.
- :func:`sample_antipodal` — antipodal candidate grasps on a mesh.

Lengths in the object's unit, angles in radians.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import as_float_array, finite, integer, real
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError
from softgrasp_rs.grasp import DEFAULT_MAX_POINTS, _grasp_group, _poses
from softgrasp_rs.objects import Fingertip, Object

__all__ = [
    "GRASPNET_MU",
    "REASON_CODES",
    "GraspLabels",
    "approach_pose",
    "cast_rays",
    "evaluate_grasps",
    "graspnet_fingertip",
    "graspnet_labels",
    "min_friction",
    "poses_from_graspnet",
    "sample_antipodal",
]

#: graspnetAPI's friction coefficients (``fc_list`` of its ``eval_utils.py``), descending.
GRASPNET_MU = (1.2, 1.0, 0.8, 0.6, 0.4, 0.2)

#: Why a grasp is not valid, the kernel's codes (``rust/softgrasp-core/src/reason.rs``):
#: ``""`` (valid), then ``"miss"`` (a fingertip never touches the object along its approach),
#: ``"starts_inside"`` (it overlaps the object at its starting pose), ``"degenerate_patch"``
#: (the surface below the first touch is not inside the pressed fingertip),
#: ``"empty_patch"`` (a patch with no area), ``"no_normal"`` (no surface normal at the first
#: touch), ``"cast_failed"`` (the shape cast failed), ``"overflow"`` (the patch or its
#: wrenches left the floating-point range), ``"other"`` and ``"slides_past"`` (a grazing touch:
#: once pressed, the fingertip no longer overlaps the object). ``REASON_CODES[k]`` is code ``k``.
REASON_CODES: tuple[str, ...] = tuple(_core.REASON_CODES)
_REASONS = np.array(REASON_CODES)


@dataclass(frozen=True)
class GraspLabels:
    """Labels of a batch of grasps.

    Attributes:
        valid: (B,) the grasp could be evaluated (every fingertip touches, patches sound).
        force_closure: (B,) in force closure (False where not valid).
        epsilon: (B,) Ferrari–Canny ε: 0 where not in closure, NaN where not valid.
        complete: False if interrupted; then only the first ``cells_done`` grasps are set.
        cells_done: number of finished grasps.
        reason: (B,) ``str``: ``""`` exactly where ``valid``, else why not, one of
            :data:`REASON_CODES` (``"other"`` where not given).
    """

    valid: NDArray[np.bool_]
    force_closure: NDArray[np.bool_]
    epsilon: NDArray[np.float64]
    complete: bool = True
    cells_done: int = field(default=-1)
    reason: NDArray[Any] = field(default=None)  # type: ignore[arg-type]  # (B,) str

    def __post_init__(self) -> None:
        if self.reason is None:
            codes = np.where(self.valid, 0, REASON_CODES.index("other"))
            object.__setattr__(self, "reason", _REASONS[codes])

    def __len__(self) -> int:
        return int(self.valid.shape[0])

    def reason_counts(self) -> dict[str, int]:
        """How many grasps are not valid for each reason (codes that occur, by count)."""
        codes, counts = np.unique(self.reason[~self.valid], return_counts=True)
        order = np.argsort(-counts, kind="stable")
        return {str(codes[k]): int(counts[k]) for k in order}


def _batch_poses(poses: ArrayLike) -> NDArray[np.float64]:
    return _poses(poses, batched=True)


def _progress(progress: object) -> Callable[[int, int], object] | None:
    if progress is not None and not callable(progress):
        raise ArgumentTypeError(
            "progress must be None or a callable progress(done, total), got "
            f"{type(progress).__name__}"
        )
    return progress  # type: ignore[return-value]


def evaluate_grasps(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    mu: float,
    *,
    model: str = "set_of_cones",
    edges: int = 8,
    max_points: int = DEFAULT_MAX_POINTS,
    epsilon: bool = True,
    n_threads: int | None = None,
    progress: Callable[[int, int], object] | None = None,
    scheduler: Any = None,
) -> GraspLabels:
    """Force closure and ε of ``B`` grasps of ``F`` fingertips (all ``tip``) on ``obj``.

    Args:
        poses: (B, F, 4, 4) fingertip poses (see :func:`softgrasp_rs.contact_patch`).
        depth: every fingertip's indentation; mu: friction coefficient ≥ 0.
        model: ``"point"``, ``"soft_finger"``, ``"set_of_cones"`` or ``"elastic_patch"``
            (:mod:`softgrasp_rs.grasp`).
        edges, max_points: cone edges per contact, most samples per patch.
        epsilon: also compute ε (costlier than force closure alone).
        n_threads: threads (default: all cores); the labels do not depend on it.
        progress: ``progress(done, total)`` called between chunks.
        scheduler: a Dask ``Client`` or scheduler address: the batch is split into blocks
            evaluated on the cluster, with identical labels.

    Returns:
        :class:`GraspLabels`.

    Raises:
        ValueError: wrong pose shapes, non-rigid or non-finite poses, μ < 0, depth outside
            ``(0, tip.thickness)``, an empty batch.
        KeyboardInterrupt: Ctrl-C (or raised by ``progress``) between chunks; it carries
            ``partial``, the :class:`GraspLabels` of the grasps finished so far.
    """
    # the grasp group bar the object and fingertip, which a Dask block receives on their own
    options = _grasp_group(obj, tip, depth, model, edges, max_points)[2:]
    p = _batch_poses(poses)
    args = (options, mu, epsilon, n_threads)
    if scheduler is not None:
        _progress(progress)  # (the local path's kernel checks it)
        from softgrasp_rs._dask_batch import evaluate_on_cluster

        remote = evaluate_on_cluster(scheduler, _run_block, (obj, tip), p, args, progress)
        valid, fc, eps, codes = remote
        return GraspLabels(valid, fc, eps, cells_done=p.shape[0], reason=_REASONS[codes])
    b = p.shape[0]
    arrays = _empty(b)
    try:
        _run(obj, tip, p, args, progress, arrays)
    except KeyboardInterrupt as e:
        done = int(getattr(e, "cells_done", 0))
        e.partial = _labels(arrays, complete=False, cells_done=done)  # type: ignore[attr-defined]
        raise
    return _labels(arrays, cells_done=b)


_Arrays = tuple[NDArray[np.bool_], NDArray[np.bool_], NDArray[np.float64], NDArray[np.uint8]]


def _empty(b: int) -> _Arrays:
    return (
        np.zeros(b, dtype=np.bool_),
        np.zeros(b, dtype=np.bool_),
        np.full(b, np.nan),
        np.full(b, REASON_CODES.index("other"), dtype=np.uint8),
    )


def _labels(arrays: _Arrays, **kw: Any) -> GraspLabels:
    valid, fc, eps, codes = arrays
    return GraspLabels(valid, fc, eps, reason=_REASONS[codes], **kw)


def _run(
    obj: Object,
    tip: Fingertip,
    p: NDArray[np.float64],
    args: tuple[Any, ...],
    progress: Callable[[int, int], object] | None,
    arrays: _Arrays,
) -> None:
    """The kernel on checked poses ``p``; ``args`` = (the grasp group's options after
    ``obj, tip``, mu, epsilon, n_threads)."""
    options, mu, epsilon, n_threads = args
    valid, fc, eps, codes = arrays
    grasp = (obj, tip, *options)
    _core.evaluate_grasps_into(valid, fc, eps, grasp, p, mu, epsilon, n_threads, progress, codes)


def _run_block(
    obj: Object, tip: Fingertip, p: NDArray[np.float64], args: tuple[Any, ...]
) -> _Arrays:
    """One Dask block: the kernel's label arrays of poses ``p`` (already checked)."""
    arrays = _empty(p.shape[0])
    _run(obj, tip, p, args, None, arrays)
    return arrays


def min_friction(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    *,
    model: str = "set_of_cones",
    mu_max: float = 2.0,
    tol: float = 1e-4,
    edges: int = 8,
    max_points: int = DEFAULT_MAX_POINTS,
    n_threads: int | None = None,
    progress: Callable[[int, int], object] | None = None,
) -> NDArray[np.float64]:
    """The least friction coefficient at which each grasp is in force closure.

    Bisection on the monotone force-closure answer (cones, and a soft finger's torsion
    γ = μ × lever, only grow with μ), patches computed once per grasp: the returned μ is in
    force closure and ``μ − tol`` is not (0 if the grasp closes without friction).

    Returns:
        (B,) floats: μ, ``inf`` where not in closure up to ``mu_max``, NaN where not valid.

    Raises:
        ValueError: bad poses, ``mu_max`` ≤ 0 or above ``_core.MAX_FRICTION`` (1e8),
            ``tol > mu_max`` or ``tol < mu_max × _core.MIN_FRICTION_REL_TOL`` (1e-15: finer
            than float64 resolves near ``mu_max``), an empty batch.
    """
    grasp = _grasp_group(obj, tip, depth, model, edges, max_points)
    p = _batch_poses(poses)
    out = np.full(p.shape[0], np.nan)
    try:
        _core.min_friction_into(out, grasp, p, mu_max, tol, n_threads, progress)
    except KeyboardInterrupt as e:
        e.partial = out  # type: ignore[attr-defined]
        raise
    return out


def graspnet_labels(
    min_mu: ArrayLike, mu_list: Sequence[float] = GRASPNET_MU
) -> NDArray[np.float64]:
    """graspnetAPI's friction labels from least friction coefficients: for each grasp the
    smallest μ of ``mu_list`` at which it is in force closure (graspnetAPI walks the list
    downwards and keeps the last μ that closes), −1 where none does, NaN where not valid.
    With ``tol`` of :func:`min_friction` below the list's spacing the label is exact except
    within ``tol`` of a list value."""
    m = np.asarray(min_mu, dtype=np.float64)
    mus = np.sort(np.asarray(mu_list, dtype=np.float64))
    if mus.ndim != 1 or mus.size == 0 or not np.all(mus > 0):
        raise ArgumentError(
            f"mu_list must be a non-empty list of positive numbers, got {mu_list!r}"
        )
    idx = np.searchsorted(mus, m, side="left")
    out = np.where(idx < mus.size, mus[np.minimum(idx, mus.size - 1)], -1.0)
    return np.where(np.isnan(m), np.nan, out)


#: graspnetAPI's gripper: finger width and the depth of the gripper's base behind the grasp
#: point (``plot_gripper_pro_max`` in its ``utils/utils.py``), metres.
GRASPNET_FINGER_WIDTH = 0.01
GRASPNET_DEPTH_BASE = 0.02


def graspnet_fingertip(
    height: float = 0.02,
    depth: float = 0.02,
    *,
    finger_width: float = GRASPNET_FINGER_WIDTH,
    depth_base: float = GRASPNET_DEPTH_BASE,
    profile: str = "uniform",
) -> Fingertip:
    """The pad of a graspnetAPI jaw as a :meth:`~softgrasp_rs.Fingertip.box`: half-extents
    ``((depth + depth_base)/2, height/2, finger_width/2)`` in the pad frame of
    :func:`poses_from_graspnet` (x along the gripper's approach, z the closing direction)."""
    return Fingertip.box([(depth + depth_base) / 2, height / 2, finger_width / 2], profile)


def poses_from_graspnet(
    rows: ArrayLike,
    *,
    finger_width: float = GRASPNET_FINGER_WIDTH,
    depth_base: float = GRASPNET_DEPTH_BASE,
) -> NDArray[np.float64]:
    """The two jaw pads of each graspnetAPI grasp, as fingertip poses.

    graspnetAPI's ``GraspGroup`` rows are 17 floats: score, width, height, depth, rotation
    (9, row-major), translation (3), object id. Its gripper frame has **x the approach** and
    **y the closing direction**, origin at the grasp point; each jaw is a box spanning
    ``x ∈ [−depth_base, depth]``, ``|z| ≤ height/2`` and, across, ``width/2 ≤ |y| ≤
    width/2 + finger_width`` (graspnetAPI's ``plot_gripper_pro_max``). Each pad here starts
    at that open position and closes along ∓y onto the object (contacts by casting each jaw
    along the closing direction, as Dex-Net and graspnetAPI do); a jaw that already overlaps
    the object when open makes the grasp not valid.

    Pad frame: z the closing direction (the pad's approach), x the gripper's approach, y = z × x.
    Use it with :func:`graspnet_fingertip` (one pad size for the batch).

    Returns:
        (B, 2, 4, 4): per grasp the jaw at −y (closing along +y), then the jaw at +y.
    """
    r = np.asarray(rows, dtype=np.float64)
    if r.ndim != 2 or r.shape[1] != 17:
        raise ArgumentError(f"rows must have shape (B, 17) (graspnetAPI GraspGroup), got {r.shape}")
    if not np.all(np.isfinite(r[:, 1:16])):
        raise ArgumentError("rows must be finite (width, height, depth, rotation, translation)")
    if np.any(r[:, 1] < 0):
        raise ArgumentError("rows: gripper widths (column 1) must be >= 0")
    width, depth = r[:, 1], r[:, 3]
    rot = r[:, 4:13].reshape(-1, 3, 3)
    t = r[:, 13:16]
    x, y = rot[:, :, 0], rot[:, :, 1]
    out = np.zeros((r.shape[0], 2, 4, 4))
    for k, side in enumerate((-1.0, 1.0)):
        z = -side * y
        out[:, k, :3, 0], out[:, k, :3, 1], out[:, k, :3, 2] = x, np.cross(z, x), z
        centre = (0.5 * (depth - depth_base))[:, None] * x + (
            side * (0.5 * width + 0.5 * finger_width)
        )[:, None] * y
        out[:, k, :3, 3] = t + centre
        out[:, k, 3, 3] = 1.0
    return out


def cast_rays(
    obj: Object, origins: ArrayLike, directions: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
    """First hits of rays on ``obj``: ``(points, normals, hit)`` for ``origins`` and
    ``directions`` of shape (n, 3); normals point into the object as seen from the ray; rows
    that miss are NaN with ``hit`` False."""
    if not isinstance(obj, Object):
        raise ArgumentTypeError(f"obj must be a softgrasp_rs.Object, got {type(obj).__name__}")
    # (one ray may be given as a (3,) pair; the kernel checks the shapes)
    o = np.atleast_2d(as_float_array("origins", origins))
    d = np.atleast_2d(as_float_array("directions", directions))
    return _core.cast_rays(obj._core, o, d)


def sample_antipodal(
    obj: Object,
    n: int,
    *,
    mu: float = 0.5,
    distance: float | None = None,
    seed: int = 0,
    max_tries: int = 50,
) -> NDArray[np.float64]:
    """Antipodal two-finger grasp candidates on ``obj`` (as Dex-Net samples them): a random
    surface point ``p₁`` (a ray at a random direction and offset hitting the object), the ray
    back through the object along its inward normal to the far surface point ``p₂``, kept if
    the line ``p₁p₂`` lies inside both friction cones (half-angle ``atan μ``, point contacts).

    Returns:
        (n', 2, 4, 4) fingertip poses, ``n' ≤ n`` (fewer if ``max_tries·n`` rays find fewer):
        each fingertip ``distance`` (default ``obj.length``) outside its contact, approaching
        it along the grasp line (its +z), with a random roll about it.
    """
    n = integer("n", n, 1)
    if not (isinstance(mu, (int, float)) and mu > 0 and np.isfinite(mu)):
        raise ArgumentError(f"mu must be a finite number > 0, got {mu!r}")
    rng = np.random.default_rng(seed)
    length = obj.length
    far = 3.0 * length
    dist = length if distance is None else float(distance)
    half = np.arctan(mu)
    out: list[NDArray[np.float64]] = []
    for _ in range(max_tries):
        m = 4 * n
        d = rng.normal(size=(m, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        off = rng.normal(scale=0.5 * length, size=(m, 3))
        off -= np.sum(off * d, axis=1, keepdims=True) * d
        p1, n1, hit1 = cast_rays(obj, obj.centre + off - far * d, d)
        k = np.flatnonzero(hit1)
        p1, n1 = p1[k], n1[k]
        p2, n2, hit2 = cast_rays(obj, p1 + 2.0 * far * n1, -n1)
        k2 = np.flatnonzero(hit2)
        p1, n1, p2, n2 = p1[k2], n1[k2], p2[k2], n2[k2]
        line = p2 - p1
        lengths = np.linalg.norm(line, axis=1)
        ok = lengths > 1e-9 * length
        line = line[ok] / lengths[ok, None]
        p1, n1, p2, n2 = p1[ok], n1[ok], p2[ok], n2[ok]
        a1 = np.arccos(np.clip(np.sum(n1 * line, axis=1), -1, 1))
        a2 = np.arccos(np.clip(np.sum(n2 * -line, axis=1), -1, 1))
        good = (a1 < half) & (a2 < half)
        for q1, q2, u in zip(p1[good], p2[good], line[good], strict=True):
            roll = rng.uniform(0, 2 * np.pi)
            out.append(
                np.stack(
                    [_frame(q1 - dist * u, u, None, roll), _frame(q2 + dist * u, -u, None, roll)]
                )
            )
            if len(out) == n:
                return np.array(out)
    return np.array(out).reshape(-1, 2, 4, 4)


def approach_pose(
    point: ArrayLike,
    approach: ArrayLike,
    *,
    standoff: float = 0.0,
    up: ArrayLike | None = None,
    roll: float = 0.0,
) -> NDArray[np.float64]:
    """A fingertip pose (4 × 4) whose approach axis (+z) is ``approach``, placed ``standoff``
    behind ``point`` along it: the fingertip starts there and moves along +z to reach
    ``point``.

    The pose's y axis is ``up`` made perpendicular to the approach (default the world x axis,
    or the world y axis when the approach lies within 25.8° of ±x), x = y × z; ``roll``
    (radians) then turns x and y about the approach. Lengths in the object's unit. Linearised
    cones are attached to the pose's x axis, so fix ``up`` (or ``roll``) to compare grasps
    edge for edge.
    """
    z = finite("approach", as_float_array("approach", approach))
    p = finite("point", as_float_array("point", point))
    if z.shape != (3,) or p.shape != (3,):
        raise ArgumentError(f"point and approach must be 3-vectors, got {p.shape} and {z.shape}")
    norm = float(np.linalg.norm(z))
    if not norm > 0.0:
        raise ArgumentError("approach must be a non-zero direction")
    z = z / norm
    a = None
    if up is not None:
        a = finite("up", as_float_array("up", up))
        if a.shape != (3,) or not np.linalg.norm(a) > 0.0:
            raise ArgumentError(f"up must be a non-zero 3-vector, got {up!r}")
        if not np.linalg.norm(np.cross(a, z)) > 1e-9 * np.linalg.norm(a):
            raise ArgumentError("up must not be parallel to approach")
    standoff, roll = real("standoff", standoff), real("roll", roll)
    if not (math.isfinite(standoff) and math.isfinite(roll)):
        raise ArgumentError(f"standoff and roll must be finite, got {standoff} and {roll}")
    return _frame(p - standoff * z, z, a, roll)


def _frame(
    origin: NDArray[np.float64],
    z: NDArray[np.float64],
    up: NDArray[np.float64] | None,
    roll: float,
) -> NDArray[np.float64]:
    """The pose at ``origin`` with unit approach ``z`` (see :func:`approach_pose`; checked)."""
    if up is None:
        up = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    c, s = np.cos(roll), np.sin(roll)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = c * x + s * y, -s * x + c * y, z, origin
    return pose
