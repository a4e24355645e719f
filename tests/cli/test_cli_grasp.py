"""``softgrasp grasp`` and ``softgrasp plot`` of its labels, on a mesh shipped by pybullet."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs.cli import main

pybullet_data = pytest.importorskip("pybullet_data")
pytest.importorskip("trimesh")
BUNNY = os.path.join(pybullet_data.getDataPath(), "bunny.obj")


def test_grasp_labels_a_sampled_dataset(tmp_path, capsys):
    out = tmp_path / "labels.npz"
    args = ["grasp", BUNNY, "--sample", "40", "--fingertip", "ball:0.05", "--depth", "0.02"]
    args += ["--mu", "0.4", "0.8", "--min-mu", "--out", str(out), "--quiet"]
    assert main(args) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["grasps"] == 40 and summary["fingers"] == 2
    with np.load(out) as f:
        assert f["force_closure"].shape == (2, 40)
        assert int(f["force_closure"][0].sum()) == summary["force_closure"]["0.4"]
        # More friction closes at least the same grasps; the least μ agrees with the labels.
        assert np.all(f["force_closure"][1] >= f["force_closure"][0])
        m = f["min_friction"]
        ok = f["valid"] & np.isfinite(m)
        assert np.all(f["force_closure"][1][ok] == (m[ok] <= 0.8))
        # The same labels as the Python API on the same poses, with the API's defaults, at
        # every μ (force closure and ε).
        obj = sg.Object.from_file(BUNNY)
        tip = sg.Fingertip.ball(0.05, "hertz")
        for k, mu in enumerate((0.4, 0.8)):
            lab = sg.evaluate_grasps(obj, tip, f["poses"], 0.02, mu)
            np.testing.assert_array_equal(lab.force_closure, f["force_closure"][k])
            np.testing.assert_array_equal(lab.epsilon, f["epsilon_by_mu"][k])
        np.testing.assert_array_equal(f["epsilon"], f["epsilon_by_mu"][0])
    assert main(["plot", str(out), "--out-dir", str(tmp_path)]) == 0
    assert (tmp_path / "labels_histogram.png").stat().st_size > 0
    assert (tmp_path / "best_grasps.png").stat().st_size > 0


def test_grasp_reads_graspnet_rows(tmp_path, capsys):
    rows = np.zeros((3, 17))
    rows[:, 1] = 2.5  # wide open around the bunny (units of the file)
    rows[:, 2] = rows[:, 3] = 0.1
    rows[:, 4:13] = np.eye(3).ravel()
    rows[:, 13:16] = [[0, 0, 0], [0, 0, 0.3], [0, 0, -0.3]]
    src = tmp_path / "grasps.npz"
    np.savez(src, grasps=rows)
    out = tmp_path / "l.npz"
    args = ["grasp", BUNNY, "--grasps", str(src), "--fingertip", "box:0.1:0.05:0.02"]
    assert main([*args, "--depth", "0.01", "--out", str(out), "--quiet"]) == 0
    assert json.loads(capsys.readouterr().out)["fingers"] == 2
    with np.load(out) as f:
        assert f["poses"].shape == (3, 2, 4, 4)


def test_bad_grasp_arguments_exit_with_a_message(tmp_path, capsys):
    args = ["grasp", BUNNY, "--sample", "5", "--fingertip", "cone:1", "--depth", "0.02"]
    assert main([*args, "--out", str(tmp_path / "x.npz")]) == 2
    assert "expected ball:R" in capsys.readouterr().err
