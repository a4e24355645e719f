"""evaluate_grasps on a Dask cluster: the batch in blocks, gathered in order (identical labels).

Each block runs the private runner it is given (``softgrasp_rs.batch._run_block``) on poses
already checked by the caller, so this module never imports :mod:`softgrasp_rs.batch`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: Grasps per Dask task.
BLOCK = 4096


def evaluate_on_cluster(
    scheduler: Any,
    runner: Callable[..., Sequence[NDArray[Any]]],
    objects: tuple[Any, Any],
    poses: NDArray[np.float64],
    args: tuple[Any, ...],
    progress: Callable[[int, int], object] | None,
) -> list[NDArray[Any]]:
    """The label arrays of ``poses`` from ``runner(obj, tip, block, args)`` on the blocks of
    :data:`BLOCK` grasps, each array assembled in grasp order."""
    try:
        from dask.distributed import Client, as_completed
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("scheduler= needs dask: pip install 'softgrasp_rs[dask]'") from e

    if poses.shape[0] == 0:
        return list(runner(*objects, poses, args))  # (the kernel's error for an empty batch)
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    obj, tip = objects
    b = poses.shape[0]
    out: list[NDArray[Any]] | None = None
    futures = {
        client.submit(runner, obj, tip, poses[s : s + BLOCK], args, pure=False): s
        for s in range(0, b, BLOCK)
    }
    done = 0
    try:
        for fut in as_completed(futures):
            s = futures[fut]
            block = fut.result()
            if out is None:
                out = [np.empty(b, dtype=a.dtype) for a in block]
            n = block[0].shape[0]
            for whole, part in zip(out, block, strict=True):
                whole[s : s + n] = part
            done += n
            if progress is not None:
                progress(done, b)
    finally:
        if client is not scheduler:
            client.close()
    return out or []
