"""softgrasp_rs.sim: the Drake simulation (one short run) and its argument checks.

Drake is the optional ``sim`` extra; the simulation tests are skipped, with the reason, only
when it cannot be imported. The checks of bad input that need no Drake run everywhere.
"""

from __future__ import annotations

import importlib.util
import math
import sys

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import sim
from softgrasp_rs.errors import SoftgraspError

HAVE_DRAKE = importlib.util.find_spec("pydrake") is not None
needs_drake = pytest.mark.skipif(
    not HAVE_DRAKE, reason='Drake is not installed (pip install "softgrasp_rs[sim]")'
)

R, r = 0.03, 0.01  # the thesis's cylinder and fingertip, metres
OBJ = sg.Object.cylinder(R, R)
TIP = sg.Fingertip.ball(r)


def test_missing_drake_names_the_extra(monkeypatch):
    # hide Drake (installed or not): importing pydrake then fails as it does without it
    monkeypatch.setitem(sys.modules, "pydrake", None)
    with pytest.raises(sim.SimUnavailableError, match=r"softgrasp_rs\[sim\]") as info:
        sim.simulate_grasp(OBJ, TIP, sim.cylinder_poses(0.2, R, r), 0.3, 0.8)
    assert isinstance(info.value, SoftgraspError) and isinstance(info.value, ImportError)
    with pytest.raises(sim.SimUnavailableError):
        sim.slip_angle(0.8, 0.3, R, r)


def test_cylinder_poses_touch_where_the_thesis_says():
    theta = math.radians(17.2)
    poses = sim.cylinder_poses(theta, R, r)
    for k, sx in enumerate((1.0, -1.0)):
        patch = sg.contact_patch(OBJ, TIP, poses[k], 1e-4)
        want = R * np.array([sx * math.cos(theta), math.sin(theta), 0.0])
        np.testing.assert_allclose(patch.contact_point, want, atol=1e-9)


def test_asymmetric_poses_touch_where_section_8_says():
    theta = math.radians(95)  # past the top: finger 1 right of the axis
    poses = sim.cylinder_poses(theta, R, r, layout="asymmetric")
    for k, want in enumerate(([R, 0.0, 0.0], [-R * math.cos(theta), R * math.sin(theta), 0.0])):
        patch = sg.contact_patch(OBJ, TIP, poses[k], 1e-4)
        np.testing.assert_allclose(patch.contact_point, want, atol=1e-9)
    with pytest.raises(ValueError, match="layout must be one of"):
        sim.cylinder_poses(theta, R, r, layout="tilted")


@needs_drake
def test_asymmetric_squeeze_holds_past_90_degrees():
    """Section 8's grasp, 15A fingertip (μ = 1.1509), no gravity: the squeeze holds at 95°
    (the thesis, line 1106: "impossible" past 90°) and squirts out at 101°, past eq. 31's
    2 atan μ = 98°, with both fingers pushing (hydroelastic, 0.4 s each)."""
    mu, f = 1.1509, 0.289
    kw = {"modulus": 2.4e5, "half_height": 0.05, "duration": 0.4, "layout": "asymmetric"}
    held = sim.squeeze_test(mu, f, R, r, math.radians(95), **kw)
    assert held.held is True and held.drift < sim.HOLD_DRIFT
    np.testing.assert_allclose(held.contact_force, f, rtol=0.05)  # both push
    assert sim.squeeze_test(mu, f, R, r, math.radians(101), **kw).held is False


@needs_drake
@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"normal_force": 0.0}, "normal_force"),
        ({"normal_force": -1.0}, "normal_force"),
        ({"mu": 0.0}, "mu"),
        ({"mass": -0.1}, "mass"),
        ({"mass": 0.0}, "mass"),
        ({"normal_force": [0.3, 0.3, 0.3]}, "one per fingertip"),
        ({"normal_force": [0.3, -0.3]}, "normal_force"),
        ({"mu": -0.5}, "mu"),
        ({"contact": "point", "modulus": 1e6}, "hydroelastic"),
        ({"modulus": 1e6, "arc_length": 4e-3}, "not both"),
        ({"contact": "soft"}, "contact"),
        ({"gravity": (0, 1)}, "gravity"),
    ],
)
def test_bad_input_is_a_clear_error(kwargs, match):
    args = {"normal_force": 0.3, "mu": 0.8, **kwargs}
    f, mu = args.pop("normal_force"), args.pop("mu")
    with pytest.raises(ValueError, match=match):
        sim.simulate_grasp(OBJ, TIP, sim.cylinder_poses(0.2, R, r), f, mu, **args)


@needs_drake
def test_a_pose_that_misses_is_an_error():
    poses = sim.cylinder_poses(0.2, R, r)
    poses[0, :3, 3] += [0.0, 0.0, 0.1]  # 10 cm along the axis: past the cylinder's end
    with pytest.raises(ValueError, match="pose 0"):
        sim.simulate_grasp(OBJ, TIP, poses, 0.3, 0.8)


@needs_drake
def test_calibration_needs_one_target():
    pose = sim.cylinder_poses(0.0, R, r)[0]
    with pytest.raises(ValueError, match="exactly one"):
        sim.calibrate_modulus(OBJ, TIP, pose, 0.3)
    with pytest.raises(ValueError, match="exactly one"):
        sim.calibrate_modulus(OBJ, TIP, pose, 0.3, arc_length=4e-3, area=1e-5)
    with pytest.raises(ValueError, match="cylinder"):
        sim.calibrate_modulus(sg.Object.sphere(R), TIP, pose, 0.3, arc_length=4e-3)


@needs_drake
def test_calibration_hits_the_target_arc():
    cal = sim.calibrate_modulus(OBJ, TIP, sim.cylinder_poses(0.0, R, r)[0], 0.316, arc_length=4e-3)
    assert cal.metric == "arc_length" and cal.modulus > 0
    assert abs(cal.error) < 0.02
    # twice the force at the same modulus presses deeper: the patch grows
    cal2 = sim.calibrate_modulus(OBJ, TIP, sim.cylinder_poses(0.0, R, r)[0], 0.632, arc_length=4e-3)
    assert cal2.modulus > 1.5 * cal.modulus


@needs_drake
def test_short_simulation_holds_below_and_slips_above_the_centre_cone():
    """The thesis's 30A grasp at 0.316 N per finger: the centre-point cone (eq. 30) puts the
    slip angle at 22.0 deg; the simulation holds well below it and drops the cylinder well
    above it, and its patch matches the calibration target."""
    mu, f = 0.8310, 0.316
    common = {"gravity": (0.0, -9.81, 0.0), "mass": 0.0255, "duration": 0.3}
    low = sim.simulate_grasp(
        OBJ, TIP, sim.cylinder_poses(math.radians(12), R, r), f, mu, arc_length=3.99e-3, **common
    )
    assert low.held is True
    assert low.drift < sim.HOLD_DRIFT
    assert low.modulus is not None and low.calibration is not None
    np.testing.assert_allclose(low.contact_force, f, rtol=0.02)
    np.testing.assert_allclose(low.arc_length, 3.99e-3, rtol=0.05)
    assert np.all(low.patch_area > 0)
    high = sim.simulate_grasp(
        OBJ, TIP, sim.cylinder_poses(math.radians(32), R, r), f, mu, modulus=low.modulus, **common
    )
    assert high.held is False and high.drift > sim.SLIP_DRIFT
    point = sim.simulate_grasp(
        OBJ, TIP, sim.cylinder_poses(math.radians(12), R, r), f, mu, contact="point", **common
    )
    assert point.held is True and point.modulus is None
    np.testing.assert_array_equal(point.patch_area, 0.0)


@pytest.mark.parametrize(
    ("drift", "window", "speed", "verdict"),
    [
        (1e-6, 1e-7, 1e-5, "held"),
        (sim.SLIP_DRIFT * 1.01, 1e-7, 1e-5, "slipped"),
        (1e-4, 1e-5, sim.SLIP_SPEED * 1.01, "slipped"),
        (1e-3, sim.HOLD_DRIFT * 2, 1e-3, "unsettled"),  # creeping: neither
        (1e-4, 1e-5, sim.HOLD_SPEED * 2, "unsettled"),
        (1e-4, math.nan, 0.0, "unsettled"),
    ],
)
def test_thresholds(drift, window, speed, verdict):
    assert sim.classify(drift, window, speed) == verdict


def test_an_unsettled_result_gives_no_verdict():
    res = sim.SimResult(
        verdict=sim.classify(1e-3, 1e-3, 1e-3), drift=1e-3, window_drift=1e-3, max_speed=1e-3,
        rotation=0.0, patch_area=np.zeros(2), arc_length=np.zeros(2), contact_force=np.zeros(2),
        modulus=1e6, mass=0.0255, duration=0.5, time_step=1e-3, wall_time=1.0,
    )  # fmt: skip
    with pytest.raises(sim.SimulationNotSettledError, match="did not settle"):
        _ = res.held
