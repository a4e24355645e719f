"""approach_pose: a fingertip pose from a target point, an approach direction and a stand-off."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import softgrasp_rs as sg

_SPHERE, _BALL = sg.Object.sphere(1.0), sg.Fingertip.ball(0.1)
unit = st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 0.1)


@settings(max_examples=200, deadline=None)
@given(
    point=st.tuples(*[st.floats(-1e3, 1e3)] * 3),
    approach=unit,
    standoff=st.floats(0, 1e3),
    roll=st.floats(-7, 7),
)
def test_a_rigid_pose_reaching_the_point_along_its_z(point, approach, standoff, roll):
    pose = sg.approach_pose(point, approach, standoff=standoff, roll=roll)
    r, t = pose[:3, :3], pose[:3, 3]
    np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
    assert np.linalg.det(r) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])
    z = np.asarray(approach) / np.linalg.norm(approach)
    np.testing.assert_allclose(r[:, 2], z, atol=1e-15)
    # moving `standoff` along +z from the origin reaches the point
    np.testing.assert_allclose(t + standoff * r[:, 2], point, atol=1e-12 * (1 + standoff))
    # a pose the kernel accepts (its own rigidity check; a miss is a label, not an error)
    sg.evaluate_grasps(_SPHERE, _BALL, pose[None, None], 0.05, 0.5)


@settings(max_examples=100, deadline=None)
@given(approach=unit, up=unit, roll=st.floats(-7, 7), seed=st.integers(0, 2**32 - 1))
def test_y_leans_to_up_and_the_pose_moves_with_the_frame(approach, up, roll, seed):
    z = np.asarray(approach) / np.linalg.norm(approach)
    u = np.asarray(up)
    if np.linalg.norm(np.cross(u, z)) < 0.05 * np.linalg.norm(u):
        return  # (up nearly along the approach: refused, tested below)
    pose = sg.approach_pose([1.0, 2.0, 3.0], approach, up=up)
    y = pose[:3, 1]
    assert y @ u > 0 and abs(y @ z) < 1e-12
    np.testing.assert_allclose(np.cross(y, u / np.linalg.norm(u)) @ z, 0, atol=1e-12)
    # roll turns x and y about z by the angle
    rolled = sg.approach_pose([1.0, 2.0, 3.0], approach, up=up, roll=roll)
    turn = pose[:3, :3].T @ rolled[:3, :3]
    c, s = np.cos(roll), np.sin(roll)
    np.testing.assert_allclose(turn, [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-12)
    # covariance: rotating point, approach and up rotates the pose
    q = Rotation.random(random_state=seed).as_matrix()
    moved = sg.approach_pose(q @ [1.0, 2.0, 3.0], q @ z, up=q @ u)
    np.testing.assert_allclose(moved[:3, :3], q @ pose[:3, :3], atol=1e-12)
    np.testing.assert_allclose(moved[:3, 3], q @ pose[:3, 3], atol=1e-12)
    # units: lengths (point, stand-off) scaled by k scale the translation, not the rotation
    for k in (1e-3, 10.0, 1e6):
        scaled = sg.approach_pose(k * np.array([1.0, 2.0, 3.0]), approach, standoff=2.0 * k, up=up)
        straight = sg.approach_pose([1.0, 2.0, 3.0], approach, standoff=2.0, up=up)
        np.testing.assert_array_equal(scaled[:3, :3], straight[:3, :3])
        np.testing.assert_allclose(scaled[:3, 3], k * straight[:3, 3], rtol=1e-12, atol=1e-12 * k)


def test_the_default_up_is_world_x_or_y_near_it():
    assert sg.approach_pose([0, 0, 0], [0, 0, -1])[:3, 1] @ [1, 0, 0] == pytest.approx(1.0)
    near_x = sg.approach_pose([0, 0, 0], [1, 0.1, 0])
    assert near_x[:3, 1] @ [0, 1, 0] > 0.99


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"approach": [0, 0, 0]}, "non-zero"),
        ({"approach": [0, 0, np.nan]}, "finite"),
        ({"approach": [0, 0, 1], "up": [0, 0, 2]}, "parallel"),
        ({"approach": [0, 1]}, "3-vectors"),
        ({"approach": [0, 0, 1], "up": [1, 0]}, "3-vector"),
        ({"approach": [0, 0, 1], "standoff": "far"}, "standoff"),
    ],
)
def test_bad_input_is_refused_saying_what(kwargs, match):
    with pytest.raises(sg.SoftgraspError, match=match):
        sg.approach_pose([0.0, 0.0, 0.0], **kwargs)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"standoff": float("nan")},
        {"standoff": float("inf")},
        {"roll": float("nan")},
        {"up": [0.0, 0.0, 0.0]},
    ],
)
def test_non_finite_standoff_roll_and_a_zero_up_are_refused(kwargs):
    with pytest.raises(sg.SoftgraspError):
        sg.approach_pose([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], **kwargs)


def test_sample_antipodal_frames_are_the_original_formula_bit_for_bit():
    """sample_antipodal's poses come from ``batch._frame`` on its already-unit grasp line;
    that frame is the formula the sampler always used (no renormalisation), so seeded
    candidate sets stay bit-reproducible."""
    from softgrasp_rs.batch import _frame

    rng = np.random.default_rng(5)
    for _ in range(200):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        position, roll = rng.normal(size=3) * 10, rng.uniform(0, 2 * np.pi)
        a = np.array([1.0, 0, 0]) if abs(u[0]) < 0.9 else np.array([0, 1.0, 0])
        x = np.cross(a, u)
        x /= np.linalg.norm(x)
        y = np.cross(u, x)
        c, s = np.cos(roll), np.sin(roll)
        old = np.eye(4)
        old[:3, 0], old[:3, 1], old[:3, 2], old[:3, 3] = c * x + s * y, -s * x + c * y, u, position
        np.testing.assert_array_equal(_frame(position, u, None, roll), old)
