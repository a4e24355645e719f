"""evaluate_grasps on a Dask cluster: the batch in blocks, gathered in order (identical labels)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: Grasps per Dask task.
BLOCK = 4096


def _block(obj: Any, tip: Any, poses: NDArray[np.float64], kwargs: dict[str, Any]) -> Any:
    from softgrasp_rs.batch import evaluate_grasps

    return evaluate_grasps(obj, tip, poses, **kwargs)


def evaluate_on_cluster(
    scheduler: Any,
    obj: Any,
    tip: Any,
    poses: NDArray[np.float64],
    depth: float,
    mu: float,
    model: str,
    edges: int,
    max_points: int,
    epsilon: bool,
    n_threads: int | None,
    progress: Callable[[int, int], object] | None,
) -> Any:
    try:
        from dask.distributed import Client, as_completed
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("scheduler= needs dask: pip install 'softgrasp_rs[dask]'") from e
    from softgrasp_rs.batch import GraspLabels

    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    kwargs = dict(
        depth=depth,
        mu=mu,
        model=model,
        edges=edges,
        max_points=max_points,
        epsilon=epsilon,
        n_threads=n_threads,
    )
    b = poses.shape[0]
    valid = np.zeros(b, dtype=np.bool_)
    fc = np.zeros(b, dtype=np.bool_)
    eps = np.full(b, np.nan)
    starts = list(range(0, b, BLOCK))
    futures = {
        client.submit(_block, obj, tip, poses[s : s + BLOCK], kwargs, pure=False): s for s in starts
    }
    done = 0
    try:
        for fut in as_completed(futures):
            s = futures[fut]
            lab = fut.result()
            n = len(lab)
            valid[s : s + n], fc[s : s + n], eps[s : s + n] = (
                lab.valid,
                lab.force_closure,
                lab.epsilon,
            )
            done += n
            if progress is not None:
                progress(done, b)
    finally:
        if client is not scheduler:
            client.close()
    return GraspLabels(valid, fc, eps, cells_done=b)
