"""Bad input to the patch and wrench API raises a clear ValueError/TypeError, never a panic."""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import _core
from softgrasp_rs.soft_finger import compare_grasp_models

NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        ({"object_radius": NAN}, ValueError, "object_radius must be finite"),
        ({"object_radius": 0.0}, ValueError, "object_radius must be > 0"),
        ({"finger_radius": -1.0}, ValueError, "finger_radius must be > 0"),
        ({"theta": INF}, ValueError, "theta must be finite"),
        ({"depth": 0.0}, ValueError, r"depth must be in \(0, 2r\]"),
        ({"depth": -0.1}, ValueError, r"depth must be in \(0, 2r\]"),
        ({"depth": 2.5}, ValueError, "beyond|cannot indent"),
        ({"depth": NAN}, ValueError, "depth must be finite"),
        ({"n_points": 0}, ValueError, "n_points must be >= 1"),
        ({"n_points": -3}, ValueError, "n_points must be >= 1"),
        ({"n_points": 2.0}, TypeError, "n_points must be an integer"),
        ({"n_points": True}, TypeError, "n_points must be an integer"),
        ({"theta": "0.1"}, TypeError, "theta must be a real number"),
        ({"profile": "gauss"}, ValueError, "unknown profile"),
    ],
)
def test_contact_patch_2d_errors(kwargs, exc, match):
    args = {"object_radius": 3.0, "finger_radius": 1.0, "theta": 0.2, "depth": 0.3, "n_points": 5}
    args.update(kwargs)
    with pytest.raises(exc, match=match):
        sg.thesis.contact_patch_2d(**args)


def test_depth_past_the_object_centre_is_rejected_by_the_kernel():
    # δ ≤ 2r but the fingertip centre would pass the object's centre (R + r − δ ≤ 0).
    with pytest.raises(ValueError, match="R \\+ r"):
        sg.thesis.contact_patch_2d(0.5, 1.0, 0.0, 1.6, 3)


def test_compiled_functions_validate_too():
    # The Rust core checks its inputs even when the Python layer is bypassed.
    with pytest.raises(ValueError, match="depth"):
        _core.contact_patch_2d(3.0, 1.0, 0.0, 5.0, 3, "uniform")
    with pytest.raises(ValueError, match="n_points"):
        _core.contact_patch_arc(3.0, 0.0, 1.0, 0, "uniform")
    with pytest.raises(ValueError, match="mu"):
        _core.symmetric_grasp_2d(3.0, 0.1, 1.0, 3, -1.0, 3.0)
    with pytest.raises(ValueError, match="arc_length"):
        _core.symmetric_grasp_2d(3.0, 0.1, 100.0, 3, 0.5, 3.0)
    with pytest.raises(ValueError, match="theta"):
        _core.symmetric_grasp_2d(3.0, NAN, 1.0, 3, 0.5, 3.0)
    pts = np.array([[3.0, 0.0]])
    with pytest.raises(ValueError, match="unit"):
        _core.contact_wrenches_2d(
            (pts, np.array([[-2.0, 0.0]])), 0.5, "point_with_friction", (0, 0), 1.0
        )
    with pytest.raises(ValueError, match="points"):
        _core.contact_wrenches_2d(
            (np.array([[NAN, 0.0]]), -pts / 3), 0.5, "frictionless", (0, 0), 1.0
        )


def test_arc_errors():
    with pytest.raises(ValueError, match="circumference"):
        sg.thesis.contact_patch_arc(3.0, 0.0, 2 * math.pi * 3.0 + 1e-6, 3)
    with pytest.raises(ValueError, match="arc_length"):
        sg.thesis.contact_patch_arc(3.0, 0.0, -0.5, 3)
    with pytest.raises(ValueError, match="circumference"):
        sg.thesis.grasp_wrenches_2d(0.1, 0.5, 19.0, radius=3.0)


def test_spatial_errors():
    with pytest.raises(ValueError, match="sectors must be >= 1"):
        sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, rings=2, sectors=0)
    with pytest.raises(ValueError, match="rings must be >= 0"):
        sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, rings=-1)
    with pytest.raises(ValueError, match="depth"):
        sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 2.1)
    with pytest.raises(ValueError, match="n_axial must be >= 1"):
        sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, 0.2, n_axial=0)
    with pytest.raises(ValueError, match="encloses"):
        sg.thesis.contact_patch_cylinder(0.2, 1.0, 0.0, 1.1)


def test_wrench_errors():
    p = sg.thesis.contact_patch_arc(3.0, 0.2, 1.0, 3)
    with pytest.raises(ValueError, match="mu"):
        sg.set_of_cones_wrenches(p, -0.1)
    with pytest.raises(ValueError, match="mu"):
        sg.set_of_cones_wrenches(p, NAN)
    with pytest.raises(ValueError, match="empty"):
        sg.set_of_cones_wrenches([], 0.5)
    with pytest.raises(TypeError, match="PlanarPatch"):
        sg.set_of_cones_wrenches([np.zeros((3, 2))], 0.5)
    s = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, rings=1, sectors=3)
    with pytest.raises(ValueError, match="all planar or all spatial"):
        sg.set_of_cones_wrenches([p, s], 0.5)
    with pytest.raises(ValueError, match="edges must be >= 3"):
        sg.set_of_cones_wrenches(s, 0.5, edges=2)
    with pytest.raises(ValueError, match="torsion"):
        sg.set_of_cones_wrenches(s, 0.5, torsion=-0.1)
    with pytest.raises(ValueError, match="torque_scale"):
        sg.set_of_cones_wrenches(p, 0.5, torque_scale=0.0)
    with pytest.raises(ValueError, match="unknown contact model"):
        sg.contact_wrenches([[3.0, 0.0]], [[-1.0, 0.0]], 0.5, "sticky")
    with pytest.raises(ValueError, match="unit vectors"):
        sg.contact_wrenches([[3.0, 0.0]], [[-2.0, 0.0]], 0.5)
    with pytest.raises(ValueError, match="same shape"):
        sg.contact_wrenches([[3.0, 0.0]], [[-1.0, 0.0, 0.0]], 0.5)
    with pytest.raises(ValueError, match="shape"):
        sg.contact_wrenches(np.zeros((2, 4)), np.zeros((2, 4)), 0.5)
    with pytest.raises(ValueError, match="finite"):
        sg.contact_wrenches([[INF, 0.0]], [[-1.0, 0.0]], 0.5)
    with pytest.raises(ValueError, match="characteristic length"):
        sg.contact_wrenches([[0.0, 0.0]], [[-1.0, 0.0]], 0.5)
    with pytest.raises(ValueError, match="unknown grasp model"):
        sg.thesis.grasp_wrenches_2d(0.1, 0.5, 1.0, model="middle", radius=3.0)
    with pytest.raises(ValueError, match="n_points must be >= 1"):
        sg.thesis.grasp_wrenches_2d(0.1, 0.5, 1.0, n_points=0, radius=3.0)
    with pytest.raises(ValueError, match="radius must be > 0"):
        sg.thesis.grasp_wrenches_2d(0.1, 0.5, 1.0, radius=-3.0)
    with pytest.raises(ValueError, match="unit vectors"):
        sg.cone_edges([0.0, 0.0, 0.0], 0.5)


def test_too_many_samples_is_a_value_error():
    with pytest.raises(sg.TooLargeError, match=r"n_points: a patch of \d+ samples \(at most"):
        sg.thesis.contact_patch_arc(3.0, 0.0, 1.0, 10**12)
    with pytest.raises(ValueError, match="object_shape"):
        sg.thesis.grasp_wrenches_3d(
            0.1, 0.5, 0.2, object_shape="cube", radius=3.0, finger_radius=1.0
        )


def test_over_cap_patch_sizes_are_value_and_memory_errors():
    # Error::TooLarge maps to TooLargeError(ValueError, MemoryError), naming the counts.
    for f, name in [
        (lambda: sg.thesis.contact_patch_sphere(3, 1, 0.2, 0.3, 2**19, 2**19), "rings"),
        (lambda: sg.thesis.contact_patch_cylinder(3, 1, 0.2, 0.3, 2**11, 2**11), "n_angle"),
        (lambda: _core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, 2**21, "uniform"), "n_points"),
    ]:
        with pytest.raises(ValueError, match=name) as info:
            f()
        assert isinstance(info.value, MemoryError) and "too large" in str(info.value)


def test_kernel_messages_print_extreme_floats_short():
    with pytest.raises(ValueError) as info:
        _core.contact_patch_arc(3.0, 0.0, -1e300, 3, "uniform")
    assert "-1e300" in str(info.value) and len(str(info.value)) < 120


def test_patch_at_out_of_range_scales_is_finite_or_refused():
    # 2πR overflows at R = 1e308, but s/R does not: the arc patch is finite.
    p = sg.thesis.contact_patch_arc(1e308, 0.0, 1e308, 5, "winkler")
    assert p.arc_length == 1e308 and np.all(np.isfinite(p.points))
    assert math.isclose(p.weights.sum(), 1.0)
    # A sphere patch whose area R²(1 − cos α) overflows is refused naming the scale.
    with pytest.raises(ValueError, match="floating-point range"):
        sg.thesis.contact_patch_sphere(1e200, 1e200, 0.0, 1e200, 2, 4)
    # Lengths of 1e-300: squares underflow; the answer is finite or a clear ValueError.
    try:
        q = sg.thesis.contact_patch_cylinder(1e-300, 1e-300, 0.0, 1e-300, 4, 5)
    except ValueError:
        return
    assert np.all(np.isfinite(q.points)) and np.all(np.isfinite(q.weights))


def _hertz_fit():
    return sg.soft_contact.hertz_patch_law(1e5, 3.0, 1.0)


@pytest.mark.parametrize(
    "call",
    [
        lambda: sg.thesis.grasp_wrenches_3d(0.1, 0.5, 0.2, 3.0, 1.0, object_shape="cube"),
        lambda: compare_grasp_models(0.1, 0.5, 0.2, 3.0, 1.0, object_shape="cube"),
        lambda: sg.soft_contact.hertz_patch_law(1e5, 3.0, 1.0, object_shape="cube"),
        lambda: sg.soft_contact.torsion_law(_hertz_fit(), 0.5, [0.1, 0.2], 3.0, 1.0, "cube"),
    ],
    ids=["grasp_wrenches_3d", "compare_grasp_models", "hertz_patch_law", "torsion_law"],
)
def test_every_ball_patch_function_names_the_two_shapes(call):
    with pytest.raises(
        sg.SoftgraspError, match=r"^object_shape must be 'cylinder' or 'sphere', got 'cube'$"
    ):
        call()
