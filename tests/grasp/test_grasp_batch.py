"""Batched grasp labels, least friction and the graspnetAPI adapter (the "grasp datasets" issue).

Cross-checks: a batch equals the loop of single-grasp calls bit for bit, for any thread count
and on a Dask cluster; least-friction brackets are verified with the single-grasp test at μ and
μ − tol; graspnetAPI's frame conventions on a sphere whose contacts are known.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

import softgrasp_rs as sg

trimesh = pytest.importorskip("trimesh")
pybullet_data = pytest.importorskip("pybullet_data")


def aimed(centre, direction, distance: float, roll: float = 0.0) -> np.ndarray:
    """A pose ``distance`` from ``centre`` along ``direction``, approaching the centre (the
    library's own approach frame, as :func:`softgrasp_rs.sample_antipodal` builds it)."""
    return sg.approach_pose(centre, -np.asarray(direction, float), standoff=distance, roll=roll)


@pytest.fixture(scope="module")
def bunny():
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), "bunny.obj"), force="mesh")
    return sg.Object.from_trimesh(mesh)


def random_grasps(obj, n: int, fingers: int, seed: int, spread: float = 0.1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    out = np.zeros((n, fingers, 4, 4))
    for b in range(n):
        d = rng.normal(size=3)
        off = rng.normal(scale=spread, size=3)
        dirs = [d, -d + rng.normal(scale=0.3, size=3)] + [
            rng.normal(size=3) for _ in range(fingers - 2)
        ]
        for f in range(fingers):
            out[b, f] = aimed(obj.centre + off, dirs[f], 4.0, roll=rng.uniform(0, 6.3))
    return out


def test_batch_is_the_loop_of_single_grasps_bit_for_bit(bunny):
    tip = sg.Fingertip.ball(0.08, "hertz")
    poses = random_grasps(bunny, 24, 3, seed=1)
    for model in sg.GRASP_CONTACT_MODELS:
        lab = sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.5, model=model, max_points=17)
        for b in range(len(poses)):
            try:
                w = sg.grasp_wrenches(bunny, tip, poses[b], 0.03, 0.5, model=model, max_points=17)
            except ValueError:
                assert not lab.valid[b] and np.isnan(lab.epsilon[b])
                continue
            assert lab.valid[b]
            assert lab.force_closure[b] == sg.force_closure(w)
            assert lab.epsilon[b] == sg.epsilon_quality(w)  # same bits
        assert lab.valid.sum() >= 12 and lab.force_closure.any()


def test_any_thread_count_gives_the_same_bits(bunny):
    tip = sg.Fingertip.ball(0.08, "winkler")
    poses = random_grasps(bunny, 300, 2, seed=2)
    runs = [sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.8, n_threads=n) for n in (1, 2, 3)]
    for r in runs[1:]:
        np.testing.assert_array_equal(r.valid, runs[0].valid)
        np.testing.assert_array_equal(r.force_closure, runs[0].force_closure)
        assert r.epsilon.tobytes() == runs[0].epsilon.tobytes()
    mf = [sg.min_friction(bunny, tip, poses[:60], 0.03, n_threads=n) for n in (1, 2)]
    assert mf[0].tobytes() == mf[1].tobytes()


def test_min_friction_brackets_the_single_grasp_test(bunny):
    tip = sg.Fingertip.ball(0.08, "hertz")
    poses = random_grasps(bunny, 30, 2, seed=3, spread=0.05)
    tol = 1e-3
    for model in ("soft_finger", "set_of_cones"):
        m = sg.min_friction(bunny, tip, poses, 0.03, model=model, tol=tol, mu_max=2.0)
        finite = np.flatnonzero(np.isfinite(m))
        assert finite.size >= 5, m
        for b in finite:
            if m[b] == 0:
                continue
            at = sg.evaluate_grasps(
                bunny, tip, poses[b : b + 1], 0.03, m[b], model=model, epsilon=False
            )
            below = sg.evaluate_grasps(
                bunny, tip, poses[b : b + 1], 0.03, m[b] - tol, model=model, epsilon=False
            )
            assert at.force_closure[0] and not below.force_closure[0], (model, b, m[b])
        for b in np.flatnonzero(np.isinf(m)):
            lab = sg.evaluate_grasps(
                bunny, tip, poses[b : b + 1], 0.03, 2.0, model=model, epsilon=False
            )
            assert lab.valid[0] and not lab.force_closure[0]
        lab = sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.5, model=model)
        np.testing.assert_array_equal(np.isnan(m), ~lab.valid)
    point = sg.min_friction(bunny, tip, poses, 0.03, model="point")
    assert np.all(np.isinf(point) | np.isnan(point))  # two point contacts never close in 3-D


def test_graspnet_labels_bin_the_least_friction():
    m = np.array([0.05, 0.2, 0.35, 1.0, 1.19, 1.3, np.inf, np.nan])
    np.testing.assert_array_equal(
        sg.graspnet_labels(m), [0.2, 0.2, 0.4, 1.0, 1.2, -1.0, -1.0, np.nan]
    )
    np.testing.assert_array_equal(sg.graspnet_labels([0.5], mu_list=[0.8, 0.6, 0.4, 0.2]), [0.6])
    with pytest.raises(ValueError, match="mu_list"):
        sg.graspnet_labels([0.5], mu_list=[])


def graspnet_row(width, rotation, translation, depth=0.02, height=0.02):
    return np.concatenate(
        [[1.0, width, height, depth], np.asarray(rotation).ravel(), translation, [0]]
    )


def test_graspnet_rows_close_two_pads_along_the_gripper_y_axis():
    # A 2 cm sphere; the gripper at its centre, approach x, closing direction y.
    ball = sg.Object.sphere(0.02)
    pad = sg.graspnet_fingertip(height=0.02, depth=0.02)
    rot = np.eye(3)
    poses = sg.poses_from_graspnet([graspnet_row(0.06, rot, [0, 0, 0])])
    assert poses.shape == (1, 2, 4, 4)
    p0 = sg.contact_patch(ball, pad, poses[0, 0], 0.002)
    p1 = sg.contact_patch(ball, pad, poses[0, 1], 0.002)
    np.testing.assert_allclose(p0.contact_point, [0, -0.02, 0], atol=1e-9)
    np.testing.assert_allclose(p0.contact_normal, [0, 1, 0], atol=1e-9)
    np.testing.assert_allclose(p1.contact_point, [0, 0.02, 0], atol=1e-9)
    # Rotated gripper: closing along the rotated y.
    rz = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])  # x → y, y → −x
    q = sg.poses_from_graspnet([graspnet_row(0.06, rz, [0.0, 0.0, 0.0])])
    c = sg.contact_patch(ball, pad, q[0, 0], 0.002).contact_point
    np.testing.assert_allclose(c, [0.02, 0, 0], atol=1e-9)
    # A pinch of the sphere by two pads closes with friction (patches resist the spin).
    lab = sg.evaluate_grasps(ball, pad, poses, 0.002, 0.5)
    assert lab.valid[0] and lab.force_closure[0]
    # Too narrow an opening: the jaws start inside the sphere, the grasp is not valid.
    narrow = sg.poses_from_graspnet([graspnet_row(0.01, rot, [0, 0, 0])])
    assert not sg.evaluate_grasps(ball, pad, narrow, 0.002, 0.5).valid[0]
    with pytest.raises(ValueError, match="17"):
        sg.poses_from_graspnet(np.zeros((2, 16)))


def test_ctrl_c_keeps_the_finished_grasps(bunny):
    tip = sg.Fingertip.ball(0.08)
    poses = random_grasps(bunny, 2000, 2, seed=4)
    full = sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.5, n_threads=1, epsilon=False)
    calls = []

    def stop(done, total):
        calls.append(done)
        if done > 0:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt) as info:
        sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.5, n_threads=1, epsilon=False, progress=stop)
    part = info.value.partial
    assert not part.complete and 0 < part.cells_done < len(poses)
    k = part.cells_done
    np.testing.assert_array_equal(part.force_closure[:k], full.force_closure[:k])
    np.testing.assert_array_equal(part.valid[:k], full.valid[:k])


def test_the_same_batch_on_a_dask_cluster(bunny):
    distributed = pytest.importorskip("dask.distributed")
    tip = sg.Fingertip.ball(0.08, "hertz")
    poses = random_grasps(bunny, 50, 2, seed=5)
    local = sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.5)
    with distributed.Client(
        processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None
    ) as client:
        remote = sg.evaluate_grasps(bunny, tip, poses, 0.03, 0.5, scheduler=client)
    np.testing.assert_array_equal(remote.valid, local.valid)
    np.testing.assert_array_equal(remote.force_closure, local.force_closure)
    assert remote.epsilon.tobytes() == local.epsilon.tobytes()


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        (dict(poses=np.zeros((2, 4, 4))), ValueError, r"\(B, F, 4, 4\)"),
        (dict(poses=np.zeros((0, 2, 4, 4))), ValueError, "empty"),
        (dict(mu=0.0), ValueError, "mu"),
        (dict(mu=-1.0), ValueError, "mu"),
        (dict(mu=math.nan), ValueError, "mu"),
        (dict(depth=0.0), ValueError, "depth"),
        (dict(model="hard"), ValueError, "model"),
        (dict(progress=3), TypeError, "progress"),
        (dict(n_threads=0), ValueError, "n_threads"),
    ],
)
def test_bad_batches_are_refused(kwargs, exc, match):
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    args = dict(
        poses=np.array([[aimed([0, 0, 0], [1, 0, 0], 10), aimed([0, 0, 0], [-1, 0, 0], 10)]]),
        depth=0.2,
        mu=0.5,
    )
    args.update(kwargs)
    p, d, m = args.pop("poses"), args.pop("depth"), args.pop("mu")
    with pytest.raises(exc, match=match):
        sg.evaluate_grasps(obj, tip, p, d, m, **args)


def test_bad_poses_and_friction_searches_are_refused():
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    good = np.array([[aimed([0, 0, 0], [1, 0, 0], 10), aimed([0, 0, 0], [-1, 0, 0], 10)]])
    scaled = good.copy()
    scaled[0, 1, :3, :3] *= 2
    with pytest.raises(ValueError, match=r"grasp 0, fingertip 1.*rigid"):
        sg.evaluate_grasps(obj, tip, scaled, 0.2, 0.5)
    nan = good.copy()
    nan[0, 0, 0, 3] = np.nan
    with pytest.raises(ValueError, match="finite"):
        sg.min_friction(obj, tip, nan, 0.2)
    with pytest.raises(ValueError, match="tol"):
        sg.min_friction(obj, tip, good, 0.2, mu_max=1e-5, tol=1e-4)
    with pytest.raises(ValueError, match="mu_max"):
        sg.min_friction(obj, tip, good, 0.2, mu_max=0.0)
    with pytest.raises(ValueError, match="tol"):
        sg.min_friction(obj, tip, good, 0.2, tol=-1.0)


def test_antipodal_samples_are_antipodal_and_mostly_in_closure(bunny):
    poses = sg.sample_antipodal(bunny, 60, mu=0.4, seed=1)
    assert poses.shape == (60, 2, 4, 4)
    # Fingers face each other along one line.
    z0, z1 = poses[:, 0, :3, 2], poses[:, 1, :3, 2]
    np.testing.assert_allclose(np.sum(z0 * z1, axis=1), -1.0, atol=1e-12)
    tip = sg.Fingertip.ball(0.05, "hertz")
    soft = sg.evaluate_grasps(bunny, tip, poses, 0.02, 0.4, model="soft_finger")
    assert soft.valid.mean() > 0.9
    # Antipodal at μ with point contacts is Nguyen's soft-finger closure (8-edge cones are
    # slightly smaller than the circular ones, so a few on the edge may fail).
    assert soft.force_closure[soft.valid].mean() > 0.6
    rays = sg.cast_rays(bunny, poses[:, 0, :3, 3], poses[:, 0, :3, 2])
    assert rays[2].all()
