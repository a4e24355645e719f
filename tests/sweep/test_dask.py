"""The same sweep on a Dask LocalCluster (two worker processes) equals the local one exactly."""

from __future__ import annotations

import numpy as np
import pytest

import softgrasp_rs
from softgrasp_rs.sweep import MODELS

distributed = pytest.importorskip("dask.distributed")

THETA = np.linspace(0.0, np.pi / 2, 46)
MU = np.linspace(0.05, 1.5, 30)
S = np.linspace(0.0, 1.0, 11)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory: pytest.TempPathFactory):
    # A scratch directory of its own: concurrent test runs must not share dask's lock files.
    with distributed.LocalCluster(
        n_workers=2,
        processes=True,
        threads_per_worker=1,
        dashboard_address=None,
        local_directory=str(tmp_path_factory.mktemp("dask")),
    ) as cluster:
        yield cluster


@pytest.fixture(scope="module")
def client(cluster):
    with distributed.Client(cluster) as client:
        yield client


@pytest.mark.parametrize("model", MODELS)
def test_dask_sweep_equals_local(client, model: str) -> None:
    local = softgrasp_rs.sweep(THETA, MU, S, model=model, radius=3.0).force_closure
    calls: list[tuple[int, int]] = []
    remote = softgrasp_rs.sweep(
        THETA,
        MU,
        S,
        model=model,
        scheduler=client,
        progress=lambda d, t: calls.append((d, t)),
        radius=3.0,
    ).force_closure
    assert remote.shape == local.shape and remote.dtype == np.bool_
    assert np.array_equal(remote, local)
    assert local.any() and not local.all()
    assert calls[-1] == (local.size, local.size) and len(calls) > 1, "several blocks"


def test_dask_sweep_into_out_keeps_finished_blocks_on_ctrl_c(client) -> None:
    local = softgrasp_rs.sweep(THETA, MU, S, radius=3.0).force_closure
    out = np.zeros(local.shape, dtype=np.bool_)
    res = softgrasp_rs.sweep(THETA, MU, S, scheduler=client, out=out, radius=3.0)
    assert res.force_closure is out and np.array_equal(out, local)

    def stop(done: int, total: int) -> None:
        raise KeyboardInterrupt

    out = np.zeros(local.shape, dtype=np.bool_)
    with pytest.raises(KeyboardInterrupt) as info:
        softgrasp_rs.sweep(THETA, MU, S, scheduler=client, out=out, progress=stop, radius=3.0)
    done = info.value.cells_done
    assert 0 <= done < local.size
    # The finished prefix is in out, and so is every other block that arrived (rows with a
    # True in them come from blocks that arrived: they equal the local rows).
    assert np.array_equal(out.reshape(-1)[:done], local.reshape(-1)[:done])
    rows = np.flatnonzero(out.reshape(len(THETA), -1).any(axis=1))
    assert np.array_equal(out[rows], local[rows])


def test_dask_by_address_and_theta_max(cluster) -> None:
    address = cluster.scheduler_address
    for model in ("bottom", "set_of_cones"):
        local = softgrasp_rs.theta_max(MU, S, model=model, radius=3.0)
        remote = softgrasp_rs.theta_max(MU, S, model=model, scheduler=address, radius=3.0)
        assert remote.tobytes() == local.tobytes()


def test_bad_scheduler_type() -> None:
    with pytest.raises(TypeError, match="scheduler"):
        softgrasp_rs.sweep(THETA, MU, S, model="centre", scheduler=42, radius=3.0)


def test_cli_sweep_with_scheduler_equals_local(cluster, tmp_path) -> None:
    from softgrasp_rs.cli import main

    axes = ["--theta-deg", "0 90 19", "--mu", "0.1 1.2 7", "--arc-length", "0 1 3"]
    remote, local = tmp_path / "remote.npz", tmp_path / "local.npz"
    assert (
        main(
            [
                "sweep",
                *axes,
                "--out",
                str(remote),
                "--no-progress",
                "--scheduler",
                cluster.scheduler_address,
            ]
        )
        == 0
    )
    assert main(["sweep", *axes, "--out", str(local), "--no-progress"]) == 0
    with np.load(remote) as r, np.load(local) as lo:
        assert bool(r["complete"])
        np.testing.assert_array_equal(r["force_closure"], lo["force_closure"])
        np.testing.assert_array_equal(r["theta_max"], lo["theta_max"])
