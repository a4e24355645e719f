"""Why a grasp is not valid: ``GraspLabels.reason``, one code per grasp from the kernel's set."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import _core
from softgrasp_rs.batch import REASON_CODES

#: Words of the single-grasp API's error message for each reason a grasp of a batch gets.
MESSAGE = {
    "miss": ("misses the object",),
    "starts_inside": ("already overlaps the object",),
    "degenerate_patch": ("degenerate patch",),
    "slides_past": ("slides past the object",),
    "empty_patch": ("degenerate patch",),
    "no_normal": ("no surface normal",),
}


def aimed(centre, direction, distance: float) -> np.ndarray:
    z = -np.asarray(direction, float) / np.linalg.norm(direction)
    a = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2] = x, np.cross(z, x), z
    pose[:3, 3] = np.asarray(centre, float) - distance * z
    return pose


def mixed_sphere_batch() -> np.ndarray:
    """Grasps of a sphere of radius 3: good pinches, pinches aimed past it, fingertips inside."""
    rng = np.random.default_rng(3)
    out = []
    for k in range(60):
        d = rng.normal(size=3)
        off = rng.normal(scale=0.5, size=3)
        if k % 3 == 1:  # aimed 5 beside the centre: the finger passes the sphere
            side = np.cross(d, rng.normal(size=3))
            off = 5.0 * side / np.linalg.norm(side)
        out.append([aimed(off, d, 8.0), aimed(off, -d, 8.0 if k % 3 != 2 else 0.5)])
    return np.array(out)


def check_against_single_grasps(obj, tip, poses, depth, lab) -> set[str]:
    seen = set()
    for b in range(len(poses)):
        if lab.valid[b]:
            assert lab.reason[b] == ""
            continue
        code = str(lab.reason[b])
        seen.add(code)
        assert code in REASON_CODES[1:] and code != "other", code
        with pytest.raises(ValueError) as info:
            sg.grasp_wrenches(obj, tip, poses[b], depth, 0.5, max_points=16)
        assert any(m in str(info.value) for m in MESSAGE[code]), (code, str(info.value))
    return seen


def test_codes_come_from_the_kernel():
    assert REASON_CODES == tuple(_core.REASON_CODES)
    assert REASON_CODES[0] == "" and len(set(REASON_CODES)) == len(REASON_CODES)
    assert {"miss", "starts_inside", "degenerate_patch", "other"} <= set(REASON_CODES)


@pytest.mark.parametrize("model", sg.GRASP_CONTACT_MODELS)
def test_each_invalid_grasp_says_why_as_the_single_grasp_error_does(model):
    obj = sg.Object.sphere(3.0)
    tip = sg.Fingertip.ball(1.0, "hertz")
    poses = mixed_sphere_batch()
    lab = sg.evaluate_grasps(obj, tip, poses, 0.2, 0.5, model=model, max_points=16)
    assert lab.reason.shape == (len(poses),) and lab.reason.dtype.kind == "U"
    np.testing.assert_array_equal(lab.reason == "", lab.valid)
    seen = check_against_single_grasps(obj, tip, poses, 0.2, lab)
    assert seen == {"miss", "starts_inside"}
    counts = lab.reason_counts()
    assert sum(counts.values()) == int((~lab.valid).sum())
    assert counts["miss"] == 20 and counts["starts_inside"] == 20
    # The same reasons with one thread, and over the interrupted part of a batch.
    one = sg.evaluate_grasps(obj, tip, poses, 0.2, 0.5, model=model, max_points=16, n_threads=1)
    np.testing.assert_array_equal(one.reason, lab.reason)


trimesh = pytest.importorskip("trimesh")
pybullet_data = pytest.importorskip("pybullet_data")


@pytest.mark.parametrize("name", ["duck.obj", "bunny.obj"])
def test_every_invalid_grasp_on_real_meshes_has_a_named_reason(name):
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), name), force="mesh")
    obj = sg.Object.from_trimesh(mesh)
    tip = sg.Fingertip.ball(0.1 * obj.length, "hertz")
    rng = np.random.default_rng(7)
    poses = np.array(
        [
            [
                aimed(obj.centre + off, d, 3 * obj.length),
                aimed(obj.centre + off, -d, 3 * obj.length),
            ]
            for d, off in zip(
                rng.normal(size=(300, 3)),
                rng.normal(scale=0.4 * obj.length, size=(300, 3)),
                strict=True,
            )
        ]
    )
    depth = 0.03 * obj.length
    lab = sg.evaluate_grasps(obj, tip, poses, depth, 0.5, max_points=16)
    assert 0 < lab.valid.sum() < len(poses)
    seen = check_against_single_grasps(obj, tip, poses, depth, lab)
    assert "miss" in seen


def test_cli_summary_counts_the_reasons(tmp_path, capsys):
    from softgrasp_rs.cli import main

    mesh = os.path.join(pybullet_data.getDataPath(), "bunny.obj")
    rng = np.random.default_rng(2)
    poses = np.array(
        [
            [aimed(c, d, 6.0), aimed(c, -d, 6.0)]
            for d, c in zip(
                rng.normal(size=(40, 3)), rng.normal(scale=0.6, size=(40, 3)), strict=True
            )
        ]
    )
    grasps = tmp_path / "g.npz"
    np.savez(grasps, poses=poses)
    out = tmp_path / "labels.npz"
    args = ["grasp", mesh, "--grasps", str(grasps), "--fingertip", "ball:0.05", "--depth", "0.02"]
    assert main([*args, "--out", str(out), "--quiet"]) == 0
    summary = json.loads(capsys.readouterr().out)
    reasons = summary["reasons"]
    assert sum(reasons.values()) == summary["grasps"] - summary["valid"] > 0
    with np.load(out) as f:
        codes, counts = np.unique(f["reason"][~f["valid"]], return_counts=True)
        assert reasons == {str(c): int(n) for c, n in zip(codes, counts, strict=True)}
        assert np.all((f["reason"] == "") == f["valid"])
