"""Sweeps in blocks: on a Dask distributed cluster, and/or written block by block to Zarr.

A sweep's output ``(len θ, len μ, len s)`` is cut along θ into blocks (a θ_max map along μ);
each block is an ordinary kernel call on a sub-grid (this module calls the kernel directly;
:mod:`softgrasp_rs.sweep` imports it, never the other way round). Every cell is a pure
function of its axis values, so the gathered result equals the single-machine one bit for bit.

``scheduler`` is a scheduler address (``"tcp://host:port"``, a client is opened and closed
for the call) or a ``dask.distributed.Client``. Dask is the optional extra ``dask``; each task
uses ``n_threads`` kernel threads (default 1: Dask's workers provide the parallelism).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
from numpy.typing import NDArray

from softgrasp_rs import _core
from softgrasp_rs.errors import ArgumentError, ArgumentTypeError

__all__ = ["sweep_blocks", "sweep_distributed", "theta_max_distributed"]

#: target cells of one block (4 Mi: 4 MiB of bools)
BLOCK_CELLS = 1 << 22

Progress = Callable[[int, int], object]


def _aligned(axis: NDArray[np.float64]) -> NDArray[np.float64]:
    """A fresh aligned C-contiguous copy (arrays unpickled on a worker may be unaligned)."""
    return np.array(axis, dtype=np.float64, order="C", copy=True)


#: a block's kernel map (it fills a fresh array in place) and that array's initial value
_KERNEL: dict[str, tuple[Callable[..., None], Any]] = {
    "sweep": (_core.sweep, False),
    "theta_max": (_core.theta_max_map, np.nan),
}


def _block(kind: str, axes: tuple[NDArray[np.float64], ...], *rest: Any) -> NDArray[Any]:
    """One block, run on a worker: the ``kind`` kernel call on the grid ``axes`` (aligned
    copies) with the other arguments ``rest`` (checked by the caller, and again by the
    kernel)."""
    run, fill = _KERNEL[kind]
    axes = tuple(_aligned(a) for a in axes)
    out = np.full(tuple(a.size for a in axes), fill)
    run(out, *axes, *rest)
    return out


@contextmanager
def _client(scheduler: Any) -> Iterator[Any]:
    """A ``dask.distributed.Client`` for ``scheduler`` (closed afterwards if opened here)."""
    try:
        from dask.distributed import Client
    except ModuleNotFoundError:
        raise ArgumentError(
            "scheduler= needs dask.distributed: pip install 'softgrasp_rs[dask]'"
        ) from None
    if isinstance(scheduler, str):
        client = Client(scheduler)
        try:
            yield client
        finally:
            client.close()
    elif isinstance(scheduler, Client):
        yield scheduler
    else:
        raise ArgumentTypeError(
            "scheduler must be an address like 'tcp://host:port' or a dask.distributed.Client, "
            f"got {type(scheduler).__name__}"
        )


def _blocks(n: int, per_block: int) -> list[tuple[int, int]]:
    per_block = max(1, per_block)
    return [(a, min(n, a + per_block)) for a in range(0, n, per_block)]


def _n_workers(client: Any) -> int:
    try:
        return max(1, len(client.scheduler_info().get("workers", {})))
    except Exception:  # pragma: no cover - scheduler_info is best effort
        return 1


def _run_blocks(
    client: Any,
    task: Callable[..., Any],
    n: int,
    per_block: int,
    args: Callable[[int, int], tuple[Any, ...]],
    on_block: Callable[[int, int, Any], None],
) -> None:
    """Submit ``task(*args(a, b))`` for every block [a, b) of ``range(n)`` and hand each result
    to ``on_block(a, b, result)`` as it finishes; on Ctrl-C cancel the rest and re-raise."""
    from dask.distributed import as_completed

    ranges = {}
    futures = []
    for a, b in _blocks(n, per_block):
        f = client.submit(task, *args(a, b), pure=False)
        ranges[f.key] = (a, b)
        futures.append(f)
    try:
        # Not ``with_results=True``: that path of as_completed can wait forever on a future
        # that has finished (dask/distributed#7331; seen here about once in 12 runs).
        for f in as_completed(futures):
            a, b = ranges[f.key]
            on_block(a, b, f.result())
    except KeyboardInterrupt:
        client.cancel(futures)
        raise


def sweep_blocks(
    theta: NDArray[np.float64],
    mu: NDArray[np.float64],
    arc_length: NDArray[np.float64],
    radius: float,
    model: str,
    n_points: int,
    out: NDArray[np.bool_],
    *,
    scheduler: Any = None,
    n_threads: int | None = None,
    progress: Progress | None = None,
    zarr_array: Any = None,
) -> int:
    """Fill ``out`` (and ``zarr_array``, if given) block by block along θ.

    Blocks run locally (``scheduler=None``) or as Dask tasks. A finished block is written to
    ``out`` and to the Zarr array at once, so Ctrl-C loses only unfinished blocks.

    Returns:
        The number of cells of the longest finished prefix in C order (``out.size`` when
        complete); less than that after Ctrl-C, which is not re-raised here.
    """
    shape = (theta.size, mu.size, arc_length.size)
    row = mu.size * arc_length.size
    total = math.prod(shape)
    per_block = max(1, BLOCK_CELLS // max(1, row))
    if zarr_array is not None:
        per_block = int(zarr_array.chunks[0])
    finished = np.zeros(theta.size, dtype=np.bool_)

    def prefix() -> int:
        return int(np.argmin(finished) if not finished.all() else theta.size) * row

    def store(a: int, b: int, block: NDArray[np.bool_] | None) -> None:
        if block is not None:
            out[a:b] = block
        if zarr_array is not None:
            zarr_array[a:b] = out[a:b]
        finished[a:b] = True

    if scheduler is None:
        try:
            for a, b in _blocks(theta.size, per_block):

                def sub(done: int, _total: int, a: int = a) -> None:
                    if progress is not None:
                        progress(a * row + done, total)

                _core.sweep(
                    out[a:b], theta[a:b], mu, arc_length, radius, model, n_points, n_threads, sub
                )
                store(a, b, None)  # the kernel filled out[a:b] in place
        except KeyboardInterrupt:
            return prefix()
        return total

    with _client(scheduler) as client:
        per_block = min(per_block, max(1, math.ceil(theta.size / (4 * _n_workers(client)))))
        if zarr_array is not None:
            per_block = int(zarr_array.chunks[0])
        threads = 1 if n_threads is None else n_threads
        done = 0

        def on_block(a: int, b: int, block: NDArray[np.bool_]) -> None:
            nonlocal done
            store(a, b, block)
            done += (b - a) * row
            if progress is not None:
                progress(done, total)

        def args(a: int, b: int) -> tuple[Any, ...]:
            return ("sweep", (theta[a:b], mu, arc_length), radius, model, n_points, threads)

        try:
            _run_blocks(client, _block, theta.size, per_block, args, on_block)
        except KeyboardInterrupt:
            return prefix()
    return total


def sweep_distributed(
    scheduler: Any,
    theta: NDArray[np.float64],
    mu: NDArray[np.float64],
    arc_length: NDArray[np.float64],
    radius: float,
    model: str,
    n_points: int,
    *,
    n_threads: int | None = None,
    progress: Progress | None = None,
    out: NDArray[np.bool_] | None = None,
) -> NDArray[np.bool_]:
    """The force-closure array of :func:`softgrasp_rs.sweep` computed on a Dask cluster.

    Finished blocks are written to ``out`` (allocated if None) as they arrive; on Ctrl-C the
    rest are cancelled and KeyboardInterrupt is raised with ``cells_done``: the first that many
    cells (C order) of ``out`` are finished.
    """
    if out is None:
        out = np.zeros((theta.size, mu.size, arc_length.size), dtype=np.bool_)
    done = sweep_blocks(
        theta,
        mu,
        arc_length,
        radius,
        model,
        n_points,
        out,
        scheduler=scheduler,
        n_threads=n_threads,
        progress=progress,
    )
    if done < out.size:
        exc = KeyboardInterrupt()
        exc.cells_done = done  # type: ignore[attr-defined]
        raise exc
    return out


def theta_max_distributed(
    scheduler: Any,
    mu: NDArray[np.float64],
    arc_length: NDArray[np.float64],
    radius: float,
    model: str,
    tol: float,
    n_points: int,
    *,
    n_threads: int | None = None,
    progress: Progress | None = None,
) -> NDArray[np.float64]:
    """The θ_max map of :func:`softgrasp_rs.theta_max` computed on a Dask cluster (μ blocks)."""
    out = np.full((mu.size, arc_length.size), np.nan)
    total = out.size
    with _client(scheduler) as client:
        per_block = max(1, math.ceil(mu.size / (4 * _n_workers(client))))
        threads = 1 if n_threads is None else n_threads
        done = 0

        def on_block(a: int, b: int, block: NDArray[np.float64]) -> None:
            nonlocal done
            out[a:b] = block
            done += block.size
            if progress is not None:
                progress(done, total)

        def args(a: int, b: int) -> tuple[Any, ...]:
            return ("theta_max", (mu[a:b], arc_length), radius, model, tol, n_points, threads)

        _run_blocks(client, _block, mu.size, per_block, args, on_block)
    return out
