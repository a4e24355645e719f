"""``softgrasp sweep`` and ``softgrasp plot`` end to end on small grids."""

from __future__ import annotations

import numpy as np
import pytest

import softgrasp_rs
from softgrasp_rs.cli import main


def test_sweep_cli_writes_npz_and_summary(tmp_path, capsys) -> None:
    out = tmp_path / "s.npz"
    status = main(
        [
            "sweep",
            "--theta-deg",
            "0 90 31",
            "--mu",
            "0.05 1.5 12",
            "--arc-length",
            "0 1 5",
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    assert status == 0
    text = capsys.readouterr().out
    assert "30A" in text and "15A" in text and "PLA" in text and "set_of_cones" in text
    with np.load(out) as f:
        models = list(f["models"])
        assert models == ["centre", "top", "bottom", "set_of_cones"]
        assert f["force_closure"].shape == (4, 31, 12, 5)
        assert f["theta_max"].shape == (4, 12, 5)
        assert bool(f["complete"])
        theta, mu, s = f["theta"], f["mu"], f["arc_length"]
        np.testing.assert_allclose(theta[-1], np.pi / 2)
        for i, m in enumerate(models):
            direct = softgrasp_rs.sweep(theta, mu, s, model=m, radius=3.0).force_closure
            np.testing.assert_array_equal(f["force_closure"][i], direct)
        np.testing.assert_allclose(np.degrees(f["fingertip_slip_angle"]), [6.4, 17.2, 24.5])
        np.testing.assert_allclose(f["fingertip_mu"], [0.11687, 0.8310, 1.1509])


def test_sweep_cli_zarr_equals_npz(tmp_path) -> None:
    zarr = pytest.importorskip("zarr")
    out, store = tmp_path / "s.npz", tmp_path / "s.zarr"
    status = main(
        [
            "sweep",
            "--theta-deg",
            "0 90 19",
            "--mu",
            "0.1 1.2 7",
            "--arc-length",
            "0 1 3",
            "--models",
            "bottom,set_of_cones",
            "--out",
            str(out),
            "--zarr",
            str(store),
            "--no-progress",
        ]
    )
    assert status == 0
    group = zarr.open_group(str(store), mode="r")
    assert group.attrs["complete"] is True
    with np.load(out) as f:
        np.testing.assert_array_equal(group["bottom"][:], f["force_closure"][0])
        np.testing.assert_array_equal(group["set_of_cones"][:], f["force_closure"][1])


def test_sweep_cli_rejects_bad_axes(tmp_path, capsys) -> None:
    status = main(["sweep", "--mu", "-1 1 5", "--out", str(tmp_path / "x.npz"), "--no-progress"])
    assert status == 2
    assert "mu must be >= 0" in capsys.readouterr().err
    status = main(["sweep", "--models", "middle", "--out", str(tmp_path / "x.npz")])
    assert status == 2
    with pytest.raises(SystemExit):
        main(["sweep", "--theta-deg", "0 90"])
    status = main(["sweep", "--mu", "0 1 100000", "--arc-length", "0 1 100000"])
    assert status == 2
    assert "GiB" in capsys.readouterr().err


def test_plot_cli_writes_pngs(tmp_path) -> None:
    pytest.importorskip("matplotlib")
    out = tmp_path / "s.npz"
    assert (
        main(
            [
                "sweep",
                "--theta-deg",
                "0 90 31",
                "--mu",
                "0.05 1.5 15",
                "--arc-length",
                "0 1 5",
                "--out",
                str(out),
                "--no-progress",
            ]
        )
        == 0
    )
    figs = tmp_path / "figs"
    assert main(["plot", str(out), "--out-dir", str(figs)]) == 0
    pngs = sorted(p.name for p in figs.glob("*.png"))
    assert pngs == ["force_closure_region.png", "theta_max.png"]
    for p in figs.glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 10_000


def test_plot_cli_missing_file(tmp_path, capsys) -> None:
    assert main(["plot", str(tmp_path / "nope.npz")]) == 2
    assert "nope.npz" in capsys.readouterr().err


def test_ctrl_c_keeps_finished_chunks_in_the_file(tmp_path) -> None:
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "partial.npz"
    # 91 x 600 x 600 = 32.8 M rigorous cells on one thread: many seconds, many chunks.
    axes = ["--theta-deg", "0 90 91", "--mu", "0.05 1.5 600", "--arc-length", "0 1 600"]
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "softgrasp_rs.cli",
            "sweep",
            *axes,
            "--models",
            "set_of_cones",
            "--threads",
            "1",
            "--out",
            str(out),
            "--no-progress",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    time.sleep(3.0)  # imports done, the sweep under way
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "partial results saved" in err
    with np.load(out) as f:
        assert not bool(f["complete"])
        done = int(f["cells_done"][0])
        assert 0 < done < 91 * 600 * 600, "stopped mid-way, with finished chunks"
        rows = done // (600 * 600)
        theta, mu, s = f["theta"], f["mu"], f["arc_length"]
        if rows:
            direct = softgrasp_rs.sweep(theta[:1], mu, s, radius=3.0).force_closure
            np.testing.assert_array_equal(f["force_closure"][0, :1], direct)
        flat = f["force_closure"][0].reshape(-1)
        assert not flat[done:].any(), "nothing written past the finished chunks"


def test_plot_without_matplotlib_says_how_to_get_it(tmp_path, monkeypatch, capsys) -> None:
    import sys

    res = softgrasp_rs.sweep(np.linspace(0, 1.5, 5), [0.5], [0.0, 0.4], model="bottom", radius=3.0)
    path = res.save(tmp_path / "one.npz")
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    assert main(["plot", str(path), "--out-dir", str(tmp_path)]) == 2
    assert "softgrasp_rs[plot]" in capsys.readouterr().err


def test_plot_reads_a_single_model_sweep_file(tmp_path) -> None:
    pytest.importorskip("matplotlib")
    res = softgrasp_rs.sweep(
        np.linspace(0, np.pi / 2, 19), np.linspace(0.1, 1.2, 6), [0.0, 0.4], radius=3.0
    )
    path = res.save(tmp_path / "soc.npz")
    assert main(["plot", str(path), "--out-dir", str(tmp_path / "f")]) == 0
    assert (tmp_path / "f" / "theta_max.png").stat().st_size > 10_000
