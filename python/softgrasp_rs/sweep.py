"""Dense force-closure sweeps and θ_max maps of the thesis's symmetric two-finger grasp.

The grasp (thesis chapter 4): a disk of radius R held by two fingers mirror-symmetrically at
contact angle θ above the horizontal, each touching it over an arc of length s. For every
cell of a grid θ × μ × s the kernel decides force closure under one contact model:

- ``"centre"``, ``"top"``, ``"bottom"``: Nguyen's condition on one cone per arc, the closed
  forms θ < θ_max with θ_max = atan μ (eq. 19), atan μ − s/2R (eq. 21), atan μ + s/2R (eq. 22);
- ``"set_of_cones"``: the rigorous test, a Coulomb cone at each of ``n_points`` points of each
  arc (ends included), force closure iff their wrenches positively span the planar wrench space;
- ``"elastic_patch"``: the same points with the pressure fixed (uniform, one magnitude per
  finger) and Coulomb friction at each point (``n_points`` ≤ 64). Its θ_max is eq. 19's
  atan μ for every arc: a fixed symmetric pressure does not widen the range (docs: "The
  elastic patch"); the widening of eq. 22 needs the pressure free to move to the arc's ends.

Units: radians (θ, θ_max), lengths in any unit consistent with ``radius`` (thesis: cm).
The radius is a scalar, not an axis: force closure depends on s and R only through s/R (the
arc's half-angle s/2R), so a sweep over R is a sweep over s; call once per R if needed.

:func:`sweep` fills the whole grid; :func:`theta_max` finds, for each (μ, s), the largest θ in
force closure without filling the θ axis. Both run the Rust kernel on ``n_threads`` threads
(default: all cores) in chunks; the output is bit-identical for any thread count. Between
chunks the kernel calls ``progress(done, total)`` and checks Ctrl-C (KeyboardInterrupt).
With ``scheduler=`` the grid is split across a Dask cluster (:mod:`softgrasp_rs.distributed`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs import _core
from softgrasp_rs._validate import as_float_array, scalar
from softgrasp_rs.errors import ArgumentError, GridTooLargeError, TooLargeError

__all__ = [
    "DEFAULT_MAX_BYTES",
    "DEFAULT_N_POINTS",
    "DEFAULT_TOL",
    "MODELS",
    "THESIS_MODELS",
    "GridTooLargeError",
    "SweepResult",
    "TooLargeError",
    "check_size",
    "load_sweep",
    "sweep",
    "theta_max",
]

#: contact models understood by :func:`sweep` and :func:`theta_max` (the kernel's)
MODELS: tuple[str, ...] = _core.SWEEP_MODELS
#: the thesis's own models (its tables and figures), the kernel's: the closed forms and the
#: set of cones; :data:`MODELS` adds the elastic patch
THESIS_MODELS: tuple[str, ...] = _core.SWEEP_THESIS_MODELS
#: closed-form models (eq. 19, 21, 22)
CLOSED_FORMS: tuple[str, ...] = _core.CLOSED_FORM_MODELS
#: patch points per finger of the set-of-cones model (arc ends included)
DEFAULT_N_POINTS: int = _core.SWEEP_DEFAULT_N_POINTS
#: smallest patch size of a sweep: both arc ends (one point would be the centre model)
MIN_N_POINTS: int = _core.SWEEP_MIN_N_POINTS
#: largest patch size accepted
MAX_N_POINTS: int = _core.SWEEP_MAX_N_POINTS
#: largest μ of the set-of-cones model: its closure margin is ≈ 1/(√2 μ) at best (the cones
#: are nearly half-planes), and θ_max is resolved to ≈ 16·μ·1e-15 rad at best
SET_OF_CONES_MU_MAX: float = _core.SET_OF_CONES_MU_MAX

#: tolerance of bisected θ_max values, radians (≈ 6e-5 degrees)
DEFAULT_TOL: float = _core.SWEEP_DEFAULT_TOL
#: ceiling on the bytes of one output array (4 GiB)
DEFAULT_MAX_BYTES: int = _core.SWEEP_DEFAULT_MAX_BYTES

Progress = Callable[[int, int], object]


def check_size(shape: tuple[int, ...], bytes_per_cell: int, max_bytes: int) -> None:
    """Raise :class:`TooLargeError` if an array of ``shape`` exceeds ``max_bytes`` (the
    kernel's check, with its message)."""
    _core.check_output_size(list(shape), bytes_per_cell, max_bytes)


def _axis(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """A 1-D float64 axis (a scalar becomes a length-1 axis); the kernel checks its values."""
    arr = as_float_array(name, value)
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ArgumentError(f"{name} must be a 1-D axis, got an array of shape {arr.shape}")
    # A fresh aligned C-contiguous copy (axes are small; arrays from pickles or memoryviews
    # may be unaligned or read-only).
    return np.array(arr, dtype=np.float64, order="C", copy=True)


@dataclass(frozen=True)
class SweepResult:
    """A force-closure sweep: the verdicts and everything needed to interpret them.

    Attributes:
        force_closure: bool array of shape (len θ, len μ, len s); True = force closure.
        theta: contact angles θ, radians (strictly increasing).
        mu: friction coefficients μ.
        arc_length: contact arc lengths s (unit of ``radius``).
        radius: object radius R.
        model: contact model name (see :data:`MODELS`).
        n_points: patch points per finger (set-of-cones model).
        complete: False if the sweep was interrupted; then only ``cells_done`` cells (in C
            order, i.e. the first ``cells_done // (len μ · len s)`` θ rows) are filled.
        cells_done: number of finished cells.
    """

    force_closure: NDArray[np.bool_]
    theta: NDArray[np.float64]
    mu: NDArray[np.float64]
    arc_length: NDArray[np.float64]
    radius: float
    model: str
    n_points: int = DEFAULT_N_POINTS
    complete: bool = True
    cells_done: int = field(default=-1)

    def __post_init__(self) -> None:
        if self.cells_done < 0:
            object.__setattr__(self, "cells_done", int(self.force_closure.size))

    @property
    def shape(self) -> tuple[int, ...]:
        """(len θ, len μ, len s)."""
        return tuple(self.force_closure.shape)

    def theta_max_on_axis(self) -> NDArray[np.float64]:
        """For each (μ, s), the largest θ of the axis in force closure (NaN if none).

        Resolution is the θ spacing; :func:`theta_max` is the precise search.
        """
        fc = self.force_closure
        any_fc = fc.any(axis=0)
        last = fc.shape[0] - 1 - np.argmax(fc[::-1], axis=0)
        return np.where(any_fc, self.theta[last], np.nan)

    def save(self, path: str | Path) -> Path:
        """Write the arrays, axes and parameters to a compressed ``.npz`` file."""
        path = Path(path)
        np.savez_compressed(
            path,
            force_closure=self.force_closure,
            theta=self.theta,
            mu=self.mu,
            arc_length=self.arc_length,
            radius=np.float64(self.radius),
            model=np.str_(self.model),
            n_points=np.int64(self.n_points),
            complete=np.bool_(self.complete),
            cells_done=np.int64(self.cells_done),
        )
        return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")


def load_sweep(path: str | Path) -> SweepResult:
    """Read a file written by :meth:`SweepResult.save`."""
    with np.load(path, allow_pickle=False) as f:
        return SweepResult(
            force_closure=f["force_closure"],
            theta=f["theta"],
            mu=f["mu"],
            arc_length=f["arc_length"],
            radius=float(f["radius"]),
            model=str(f["model"]),
            n_points=int(f["n_points"]),
            complete=bool(f["complete"]),
            cells_done=int(f["cells_done"]),
        )


class _Counter:
    """Forwards progress to the user's callback and remembers how far the kernel got."""

    def __init__(self, progress: Progress | None, offset: int = 0, total: int | None = None):
        self.progress = progress
        self.offset = offset
        self.total = total
        self.done = 0

    def __call__(self, done: int, total: int) -> None:
        self.done = done
        if self.progress is not None:
            self.progress(self.offset + done, self.total if self.total is not None else total)


def sweep(
    theta: ArrayLike,
    mu: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "set_of_cones",
    n_points: int = DEFAULT_N_POINTS,
    n_threads: int | None = None,
    progress: Progress | None = None,
    *,
    scheduler: Any = None,
    out: NDArray[np.bool_] | None = None,
    max_bytes: int = DEFAULT_MAX_BYTES,
) -> SweepResult:
    """Force closure of the symmetric two-finger grasp on every cell of θ × μ × s.

    Args:
        theta: contact angles θ in radians, 1-D, strictly increasing, within [0, π/2].
        mu: friction coefficients μ ≥ 0, 1-D (any order); ≤ 1e8 for set-of-cones.
        arc_length: contact arc lengths s, 0 ≤ s ≤ 2πR, 1-D (any order), unit of ``radius``.
        radius: object radius R > 0 (the thesis: ``thesis.RADIUS``, 3 cm).
        model: ``"centre"``, ``"top"``, ``"bottom"`` (closed forms) or ``"set_of_cones"``.
        n_points: patch points per finger for ``"set_of_cones"``, arc ends included:
            ``2 <= n_points <= 4096`` (:data:`MIN_N_POINTS`, :data:`MAX_N_POINTS`), checked for
            every model; one point would be the arc centre, i.e. ``model="centre"``.
        n_threads: kernel threads; None = all cores. Results do not depend on it.
        progress: called as ``progress(cells_done, cells_total)`` between chunks.
        scheduler: a Dask scheduler address (``"tcp://host:port"``) or a
            ``dask.distributed.Client``: split the grid across the cluster.
        out: optional preallocated C-contiguous bool array of shape (len θ, len μ, len s)
            (e.g. ``numpy.lib.format.open_memmap``): filled in place, so finished chunks
            (with ``scheduler``, finished blocks) survive an interruption.
        max_bytes: refuse (with :class:`~softgrasp_rs.errors.TooLargeError`) an output larger
            than this.

    Returns:
        A :class:`SweepResult` whose ``force_closure`` has shape (len θ, len μ, len s).

    Raises:
        ValueError: bad axes or parameters (GridTooLargeError for oversized grids).
        KeyboardInterrupt: Ctrl-C, or raised by ``progress``; the sweep stops between chunks.
            Any exception leaving the kernel carries ``cells_done``: the first that many cells
            (C order) of ``out`` are finished.
    """
    th, m, s = _axis("theta", theta), _axis("mu", mu), _axis("arc_length", arc_length)
    r = scalar("radius", radius)
    # Every argument (and ``out``) is checked by the kernel, before anything is allocated.
    kernel_args = (th, m, s, r, model, n_points, n_threads, progress, max_bytes)
    _core.sweep(out, *kernel_args, check_only=True)
    if scheduler is not None:
        from softgrasp_rs.distributed import sweep_distributed

        fc = sweep_distributed(
            scheduler, th, m, s, r, model, n_points, n_threads=n_threads, progress=progress, out=out
        )
        return SweepResult(fc, th, m, s, r, model, int(n_points))
    if out is None:
        out = np.zeros((th.size, m.size, s.size), dtype=np.bool_)
    _core.sweep(out, *kernel_args)
    return SweepResult(out, th, m, s, r, model, int(n_points))


def sweep_partial(
    theta: ArrayLike,
    mu: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "set_of_cones",
    n_points: int = DEFAULT_N_POINTS,
    n_threads: int | None = None,
    progress: Progress | None = None,
    *,
    max_bytes: int = DEFAULT_MAX_BYTES,
) -> tuple[SweepResult, BaseException | None]:
    """Like :func:`sweep` (local only), but an interruption returns what was finished.

    Returns:
        ``(result, interruption)``: on KeyboardInterrupt ``result.complete`` is False, its
        ``cells_done`` first cells are filled, and the exception is returned for re-raising.
    """
    th, m, s = _axis("theta", theta), _axis("mu", mu), _axis("arc_length", arc_length)
    r = scalar("radius", radius)
    _core.sweep(None, th, m, s, r, model, n_points, n_threads, progress, max_bytes, check_only=True)
    out = np.zeros((th.size, m.size, s.size), dtype=np.bool_)
    counter = _Counter(progress)
    try:
        res = sweep(th, m, s, r, model, n_points, n_threads, counter, out=out, max_bytes=max_bytes)
    except KeyboardInterrupt as exc:
        # The kernel attaches the exact count of finished cells to the exception.
        done = int(getattr(exc, "cells_done", counter.done))
        return SweepResult(out, th, m, s, r, model, int(n_points), False, done), exc
    return res, None


def theta_max(
    mu: ArrayLike,
    arc_length: ArrayLike,
    radius: float,
    model: str = "set_of_cones",
    tol: float = DEFAULT_TOL,
    n_points: int = DEFAULT_N_POINTS,
    n_threads: int | None = None,
    progress: Progress | None = None,
    *,
    scheduler: Any = None,
    max_bytes: int = DEFAULT_MAX_BYTES,
) -> NDArray[np.float64]:
    """θ_max (radians): for each (μ, s) the largest contact angle still in force closure.

    Closed forms are exact (eq. 19, 21, 22; not clipped, so the top model may be negative).
    ``"set_of_cones"`` brackets and bisects θ ∈ [0, π/2] with the rigorous test, assuming the
    force-closure set in θ is an interval starting at 0 (checked on coarse scans in the tests);
    the value returned is in force closure (closure margin above τ, below) and within ``tol``
    below the true limit; it is π/2 if π/2 is in force closure, and NaN where even θ = 0 is
    not (e.g. μ = 0).

    Closure is decided here by a closure margin above ``tol/(8·max(1, μ))`` rather than
    ``FC_TOL`` (the margin of the unit-scaled cone edges vanishes like (θ_max − θ)/(2μ)), so
    the promise holds for every accepted input: μ ≤ :data:`SET_OF_CONES_MU_MAX` (1e8) and
    ``tol ≥ 16·max(1, μ)·1e-15`` rad (1.6e-6 at μ = 1e8); larger μ or smaller ``tol`` are a
    ValueError. (:func:`sweep` cells use ``FC_TOL``, like :func:`force_closure`, so near the
    limit a cell can be False at θ ≤ θ_max by up to ≈ 2·FC_TOL·μ rad.)

    Args:
        mu: friction coefficients μ ≥ 0, 1-D (a scalar counts as a length-1 axis); ≤ 1e8
            for set-of-cones.
        arc_length: arc lengths 0 ≤ s ≤ 2πR, 1-D, unit of ``radius``.
        radius: object radius R > 0 (the thesis: ``thesis.RADIUS``, 3 cm).
        model: one of :data:`MODELS`.
        tol: accuracy of set-of-cones values in radians (ignored by closed forms), > 0; at
            least 16·max(1, μ)·1e-15 for set-of-cones.
        n_points: patch points per finger (set-of-cones only; ``2 <= n_points <= 4096`` as in
            :func:`sweep`).
        n_threads, progress, scheduler, max_bytes: as in :func:`sweep`.

    Returns:
        float64 array of shape (len μ, len s), radians.
    """
    m, s = _axis("mu", mu), _axis("arc_length", arc_length)
    r, tol_f = scalar("radius", radius), scalar("tol", tol)
    kernel_args = (m, s, r, model, tol_f, n_points, n_threads, progress, max_bytes)
    _core.theta_max_map(None, *kernel_args, check_only=True)
    if scheduler is not None:
        from softgrasp_rs.distributed import theta_max_distributed

        return theta_max_distributed(
            scheduler, m, s, r, model, tol_f, n_points, n_threads=n_threads, progress=progress
        )
    out = np.full((m.size, s.size), np.nan)
    _core.theta_max_map(out, *kernel_args)
    return out
