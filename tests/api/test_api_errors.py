"""Audit of the public API's error handling: bad input gives a ValueError/TypeError naming
the argument, never a Rust panic (``pyo3_runtime.PanicException``), a hang, a silent NaN or an
allocation of an absurd output.

Cases marked ``xfail(strict=True, reason="BUG: ...")`` are known bugs, reported to the owners
of the code: when one is fixed, its test starts passing and the strict xfail turns red, so the
mark must then be removed.
"""

from __future__ import annotations

import math
import tracemalloc

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import softgrasp_rs as sg
from softgrasp_rs import _core, errors
from softgrasp_rs import reference as ref
from softgrasp_rs.sweep import MODELS, GridTooLargeError

NAN, INF = float("nan"), float("inf")
W2 = sg.thesis.grasp_wrenches_2d(
    0.2, 0.5, 0.5, n_points=4, radius=3.0
)  # a planar grasp in force closure


def call(f):
    """Run ``f``; re-raise a PanicException as a test failure with a clear message."""
    try:
        return f()
    except (ValueError, TypeError):
        raise
    except BaseException as exc:
        if type(exc).__name__ == "PanicException":
            pytest.fail(f"Rust panic crossed into Python: {exc}")
        raise


# --- Table: every public callable, bad input -> (exception type, message naming the argument)

P2D = {"object_radius": 3.0, "finger_radius": 1.0, "theta": 0.2, "depth": 0.3, "n_points": 5}


def patch_2d(**kw):
    return sg.thesis.contact_patch_2d(**{**P2D, **kw})


# Fixtures of the object/fingertip cases: a tetrahedron and a fingertip above a sphere.
_TET = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
_TRI = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
_BAD_V = np.array([[0.0, 0.0, 0.0], [np.nan, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
_SPH = sg.Object.sphere(3.0)
_TIP = sg.Fingertip.ball(1.0)


def _down(x: float = 0.0, z: float = 10.0, last: float = 1.0) -> np.ndarray:
    """A fingertip at (x, 0, z) looking down (approach −z); ``last`` its (3, 3) entry."""
    return np.array([[1.0, 0, 0, x], [0, -1.0, 0, 0], [0, 0, -1.0, z], [0, 0, 0, last]])


_DOWN = _down()

CASES = [
    # closure
    ("fc NaN", lambda: sg.force_closure([[NAN, 0, 0], [1, 0, 0]]), ValueError, "wrenches.*finite"),
    ("fc inf", lambda: sg.force_closure([[0, INF, 0], [1, 0, 0]]), ValueError, "wrenches.*finite"),
    ("fc 1-D", lambda: sg.force_closure(np.zeros(3)), ValueError, r"wrenches must have shape"),
    ("fc 3-D", lambda: sg.force_closure(np.zeros((2, 2, 3))), ValueError, "wrenches must have"),
    ("fc d=4", lambda: sg.force_closure(np.zeros((5, 4))), ValueError, "wrenches.*got 4"),
    ("fc empty", lambda: sg.force_closure(np.zeros((0, 3))), ValueError, "wrenches.*empty"),
    ("fc str", lambda: sg.force_closure([["a", "b", "c"]]), TypeError, "wrenches.*real"),
    ("fc object", lambda: sg.force_closure(np.array([[1, 2, None]])), TypeError, "wrenches"),
    ("fc complex", lambda: sg.force_closure(np.ones((4, 3), complex)), TypeError, "wrenches"),
    ("fc ragged", lambda: sg.force_closure([[1, 2, 3], [1, 2]]), TypeError, "wrenches"),
    ("fc None", lambda: sg.force_closure(None), TypeError, "wrenches"),
    ("eps NaN", lambda: sg.epsilon_quality(np.full((4, 6), NAN)), ValueError, "wrenches.*finite"),
    ("eps empty", lambda: sg.epsilon_quality(np.zeros((0, 6))), ValueError, "wrenches.*empty"),
    ("margin str", lambda: sg.closure_margin("abc"), TypeError, "wrenches"),
    ("fc batch 2-D", lambda: sg.force_closure_batch(W2), ValueError, r"\(B, M, 3\)"),
    ("fc batch inf", lambda: sg.force_closure_batch(np.full((2, 4, 3), INF)), ValueError, "finite"),
    ("eps batch M=0", lambda: sg.epsilon_quality_batch(np.zeros((2, 0, 3))), ValueError, "empty"),
    ("margin batch", lambda: sg.closure_margin_batch(np.zeros((2, 4, 5))), ValueError, "got 5"),
    (
        "nguyen mu<0",
        lambda: sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), -0.5),
        ValueError,
        "mu must be >= 0",
    ),
    (
        "nguyen mu NaN",
        lambda: sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), NAN),
        ValueError,
        "mu must be finite",
    ),
    (
        "nguyen 3-D point",
        lambda: sg.nguyen_two_contacts((0, 0, 0), (1, 0), (1, 0), (-1, 0), 0.5),
        ValueError,
        "p1",
    ),
    (
        "nguyen zero normal",
        lambda: sg.nguyen_two_contacts((0, 0), (0, 0), (1, 0), (-1, 0), 0.5),
        ValueError,
        "n1",
    ),
    (
        "nguyen same points",
        lambda: sg.nguyen_two_contacts((1, 0), (1, 0), (1, 0), (-1, 0), 0.5),
        ValueError,
        "distinct",
    ),
    # patches
    ("patch NaN R", lambda: patch_2d(object_radius=NAN), ValueError, "object_radius"),
    ("patch r<0", lambda: patch_2d(finger_radius=-1.0), ValueError, "finger_radius"),
    ("patch depth>2r", lambda: patch_2d(depth=2.5), ValueError, "depth"),
    ("patch depth=0", lambda: patch_2d(depth=0.0), ValueError, "depth"),
    ("patch depth>R+r", lambda: patch_2d(object_radius=0.5, depth=1.6), ValueError, "depth"),
    ("patch n=0", lambda: patch_2d(n_points=0), ValueError, "n_points"),
    ("patch n float", lambda: patch_2d(n_points=5.0), TypeError, "n_points"),
    ("patch n huge", lambda: patch_2d(n_points=10**30), ValueError, "n_points"),
    ("patch theta str", lambda: patch_2d(theta="0.2"), TypeError, "theta"),
    ("patch theta cplx", lambda: patch_2d(theta=0.2j), TypeError, "theta"),
    ("patch profile", lambda: patch_2d(profile="gauss"), ValueError, "profile"),
    ("patch hertz n=2", lambda: patch_2d(n_points=2, profile="hertz"), ValueError, "n_points"),
    ("arc s<0", lambda: sg.thesis.contact_patch_arc(3.0, 0.2, -1.0, 5), ValueError, "arc_length"),
    (
        "arc s>2piR",
        lambda: sg.thesis.contact_patch_arc(3.0, 0.2, 100.0, 5),
        ValueError,
        "arc_length",
    ),
    (
        "sphere rings<0",
        lambda: sg.thesis.contact_patch_sphere(3, 1, 0.2, 0.3, -1),
        ValueError,
        "rings",
    ),
    (
        "sphere sectors=0",
        lambda: sg.thesis.contact_patch_sphere(3, 1, 0.2, 0.3, 2, 0),
        ValueError,
        "sectors",
    ),
    ("sphere depth", lambda: sg.thesis.contact_patch_sphere(3, 1, 0.2, 3.0), ValueError, "depth"),
    (
        "cylinder half_height",
        lambda: sg.thesis.contact_patch_cylinder(3, 1, 0.2, 0.3, half_height=0.01),
        ValueError,
        "half_height",
    ),
    (
        "cylinder n_axial",
        lambda: sg.thesis.contact_patch_cylinder(3, 1, 0.2, 0.3, 9, 0),
        ValueError,
        "n_axial",
    ),
    ("extent depth NaN", lambda: sg.thesis.cylinder_patch_extent(3, 1, NAN), ValueError, "depth"),
    # wrenches
    ("cone NaN", lambda: sg.cone_edges([NAN, 1.0], 0.5), ValueError, "normal"),
    ("cone non-unit", lambda: sg.cone_edges([2.0, 0.0], 0.5), ValueError, "unit"),
    ("cone mu<0", lambda: sg.cone_edges([1.0, 0.0], -0.5), ValueError, "mu"),
    ("cone mu inf", lambda: sg.cone_edges([1.0, 0.0], INF), ValueError, "mu"),
    ("cone edges=2", lambda: sg.cone_edges([0, 0, 1.0], 0.5, 2), ValueError, "edges"),
    ("cone 4-D", lambda: sg.cone_edges([1.0, 0, 0, 0], 0.5), ValueError, "normal"),
    ("cone str", lambda: sg.cone_edges("abc", 0.5), TypeError, "normal"),
    ("tangent zero", lambda: sg.tangent_basis([0.0, 0.0, 0.0]), ValueError, "unit"),
    ("tangent 2-D", lambda: sg.tangent_basis([1.0, 0.0]), ValueError, "normal"),
    ("cw NaN", lambda: sg.contact_wrenches([[NAN, 0]], [[-1, 0]], 0.5), ValueError, "finite"),
    (
        "cw shapes",
        lambda: sg.contact_wrenches([[1, 0]], [[-1, 0, 0]], 0.5),
        ValueError,
        "points and normals",
    ),
    (
        "cw model",
        lambda: sg.contact_wrenches([[1, 0]], [[-1, 0]], 0.5, "hard"),
        ValueError,
        "model",
    ),
    ("cw non-unit", lambda: sg.contact_wrenches([[1, 0]], [[-2, 0]], 0.5), ValueError, "normals"),
    (
        "cw torsion<0",
        lambda: sg.contact_wrenches([[1, 0, 0]], [[-1, 0, 0]], 0.5, "soft_finger", torsion=-1),
        ValueError,
        "torsion",
    ),
    (
        "cw centre",
        lambda: sg.contact_wrenches([[1, 0]], [[-1, 0]], 0.5, centre=[0, 0, 0]),
        ValueError,
        "centre",
    ),
    (
        "cw no length",
        lambda: sg.contact_wrenches([[0, 0]], [[-1, 0]], 0.5),
        ValueError,
        "torque_scale",
    ),
    ("soc empty", lambda: sg.set_of_cones_wrenches([], 0.5), ValueError, "patches"),
    ("soc junk", lambda: sg.set_of_cones_wrenches([1, 2], 0.5), TypeError, "patches"),
    (
        "g2d model",
        lambda: sg.thesis.grasp_wrenches_2d(0.2, 0.5, 0.5, model="x", radius=3.0),
        ValueError,
        "model",
    ),
    (
        "g2d n=0",
        lambda: sg.thesis.grasp_wrenches_2d(0.2, 0.5, 0.5, n_points=0, radius=3.0),
        ValueError,
        "n_points",
    ),
    (
        "g2d n float",
        lambda: sg.thesis.grasp_wrenches_2d(0.2, 0.5, 0.5, n_points=3.0, radius=3.0),
        TypeError,
        "n_points",
    ),
    ("g2d mu<0", lambda: sg.thesis.grasp_wrenches_2d(0.2, -0.5, 0.5, radius=3.0), ValueError, "mu"),
    (
        "g2d theta NaN",
        lambda: sg.thesis.grasp_wrenches_2d(NAN, 0.5, 0.5, radius=3.0),
        ValueError,
        "theta",
    ),
    (
        "g2d s>2piR",
        lambda: sg.thesis.grasp_wrenches_2d(0.2, 0.5, 20.0, radius=3.0),
        ValueError,
        "arc_length",
    ),
    (
        "g3d shape",
        lambda: sg.thesis.grasp_wrenches_3d(
            0.2, 0.5, 0.3, object_shape="box", radius=3.0, finger_radius=1.0
        ),
        ValueError,
        "object_shape",
    ),
    (
        "g3d depth",
        lambda: sg.thesis.grasp_wrenches_3d(0.2, 0.5, 5.0, radius=3.0, finger_radius=1.0),
        ValueError,
        "depth",
    ),
    (
        "g3d theta str",
        lambda: sg.thesis.grasp_wrenches_3d("0.2", 0.5, 0.3, radius=3.0, finger_radius=1.0),
        TypeError,
        "theta",
    ),
    # theta_max closed forms
    ("cf model", lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, 3.0, "x"), ValueError, "model"),
    ("cf mu NaN", lambda: sg.thesis.theta_max_closed_form(NAN, 0.1, radius=3.0), ValueError, "mu"),
    ("cf mu<0", lambda: sg.thesis.theta_max_closed_form(-1.0, 0.1, radius=3.0), ValueError, "mu"),
    ("cf mu str", lambda: sg.thesis.theta_max_closed_form("a", 0.1, radius=3.0), TypeError, "mu"),
    (
        "cf s>2piR",
        lambda: sg.thesis.theta_max_closed_form(0.5, 100.0, 3.0, "top"),
        ValueError,
        "arc_length",
    ),
    ("cf R=0", lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, 0.0), ValueError, "radius"),
    # pyo3 names the argument in a note ("while processing 'asymmetric'"), which pytest matches
    (
        "cf asymmetric str",
        lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, asymmetric="yes", radius=3.0),
        TypeError,
        "asymmetric",
    ),
    # sweep and theta_max
    (
        "sweep unsorted",
        lambda: sg.sweep([0.2, 0.1], [0.5], [0.1], radius=3.0),
        ValueError,
        "theta.*increasing",
    ),
    (
        "sweep repeated",
        lambda: sg.sweep([0.1, 0.1], [0.5], [0.1], radius=3.0),
        ValueError,
        "theta.*increasing",
    ),
    (
        "sweep theta>pi/2",
        lambda: sg.sweep([0.1, 2.0], [0.5], [0.1], radius=3.0),
        ValueError,
        "theta",
    ),
    ("sweep empty", lambda: sg.sweep([], [0.5], [0.1], radius=3.0), ValueError, "theta.*empty"),
    ("sweep 2-D axis", lambda: sg.sweep([0.1], [[0.5]], [0.1], radius=3.0), ValueError, "mu"),
    (
        "sweep model",
        lambda: sg.sweep([0.1], [0.5], [0.1], model="x", radius=3.0),
        ValueError,
        "model",
    ),
    ("sweep mu NaN", lambda: sg.sweep([0.1], [NAN], [0.1], radius=3.0), ValueError, "mu"),
    ("sweep mu<0", lambda: sg.sweep([0.1], [-0.5], [0.1], radius=3.0), ValueError, "mu"),
    ("sweep s<0", lambda: sg.sweep([0.1], [0.5], [-0.1], radius=3.0), ValueError, "arc_length"),
    (
        "sweep n=1",
        lambda: sg.sweep([0.1], [0.5], [0.1], n_points=1, radius=3.0),
        ValueError,
        "n_points",
    ),
    (
        "sweep n float",
        lambda: sg.sweep([0.1], [0.5], [0.1], n_points=8.0, radius=3.0),
        TypeError,
        "n_points",
    ),
    (
        "sweep n huge",
        lambda: sg.sweep([0.1], [0.5], [0.1], n_points=10**6, radius=3.0),
        ValueError,
        "n_points",
    ),
    ("sweep R NaN", lambda: sg.sweep([0.1], [0.5], [0.1], radius=NAN), ValueError, "radius"),
    (
        "sweep threads=0",
        lambda: sg.sweep([0.1], [0.5], [0.1], n_threads=0, radius=3.0),
        ValueError,
        "n_threads",
    ),
    (
        "sweep threads 2^40",
        lambda: sg.sweep([0.1], [0.5], [0.1], n_threads=2**40, radius=3.0),
        ValueError,
        "n_threads",
    ),
    (
        "sweep threads str",
        lambda: sg.sweep([0.1], [0.5], [0.1], n_threads="2", radius=3.0),
        TypeError,
        "n_threads",
    ),
    ("sweep axis str", lambda: sg.sweep(["a"], [0.5], [0.1], radius=3.0), TypeError, "theta"),
    ("sweep axis complex", lambda: sg.sweep([0.1], [0.5j], [0.1], radius=3.0), TypeError, "mu"),
    (
        "sweep out shape",
        lambda: sg.sweep([0.1], [0.5], [0.1], out=np.zeros((2, 1, 1), bool), radius=3.0),
        ValueError,
        "out",
    ),
    (
        "sweep out read-only",
        lambda: sg.sweep(
            [0.1],
            [0.5],
            [0.1],
            out=np.broadcast_to(np.zeros((1, 1, 1), bool), (1, 1, 1)),
            radius=3.0,
        ),
        ValueError,
        "out",
    ),
    ("tm tol=0", lambda: sg.theta_max([0.5], [0.1], tol=0.0, radius=3.0), ValueError, "tol"),
    ("tm tol NaN", lambda: sg.theta_max([0.5], [0.1], tol=NAN, radius=3.0), ValueError, "tol"),
    (
        "tm model",
        lambda: sg.theta_max([0.5], [0.1], model="resultant", radius=3.0),
        ValueError,
        "model",
    ),
    ("tm mu inf", lambda: sg.theta_max([INF], [0.1], radius=3.0), ValueError, "mu"),
    # forces
    ("mnf W NaN", lambda: sg.min_normal_force(NAN, 0.5, 0.2, 0.1, 3.0), ValueError, "weight"),
    ("mnf mu<0", lambda: sg.min_normal_force(1, -0.5, 0.2, 0.1, 3.0), ValueError, "mu"),
    ("mnf theta", lambda: sg.min_normal_force(1, 0.5, 2.0, 0.1, 3.0), ValueError, "theta"),
    ("mnf theta 1e308", lambda: sg.min_normal_force(1, 0.5, 1e308, 0.1, 3.0), ValueError, "theta"),
    ("mnf s", lambda: sg.min_normal_force(1, 0.5, 0.2, 100.0, 3.0), ValueError, "arc_length"),
    ("mnf model", lambda: sg.min_normal_force(1, 0.5, 0.2, 0.1, 3.0, "x"), ValueError, "model"),
    ("mnf model int", lambda: sg.min_normal_force(1, 0.5, 0.2, 0.1, 3.0, 3), TypeError, "model"),
    (
        "mnf n=0",
        lambda: sg.min_normal_force(1, 0.5, 0.2, 0.1, 3.0, n_points=0),
        ValueError,
        "n_points",
    ),
    (
        "mnf n float",
        lambda: sg.min_normal_force(1, 0.5, 0.2, 0.1, 3.0, n_points=3.0),
        TypeError,
        "n_points",
    ),
    (
        "mnf R array",
        lambda: sg.min_normal_force(1, 0.5, 0.2, 0.1, [3.0, 3.0]),
        ValueError,
        "radius",
    ),
    (
        "mnf broadcast",
        lambda: sg.min_normal_force([1, 2], [0.5, 0.3, 0.2], 0.2, 0.1, 3.0),
        ValueError,
        "broadcast",
    ),
    (
        "mnf load NaN",
        lambda: sg.min_normal_force(1, 0.5, 0.2, 0.1, 3.0, load_angle=NAN),
        ValueError,
        "load_angle",
    ),
    ("mnf W str", lambda: sg.min_normal_force("1", 0.5, 0.2, 0.1, 3.0), TypeError, "weight"),
    ("slip N NaN", lambda: sg.slip_angle(1, 0.5, NAN, 0.1, 3.0), ValueError, "normal_force"),
    ("slip N=0", lambda: sg.slip_angle(1, 0.5, 0.0, 0.1, 3.0), ValueError, "normal_force"),
    ("slip cannot hold", lambda: sg.slip_angle(1, 0.5, 0.01, 0.1, 3.0), ValueError, "cannot hold"),
    (
        "slip on_fail",
        lambda: sg.slip_angle(1, 0.5, 1.0, 0.1, 3.0, on_fail="x"),
        ValueError,
        "on_fail",
    ),
    ("forces W NaN", lambda: sg.contact_forces(NAN, 0.5, 0.2, 0.1, 3.0), ValueError, "weight"),
    ("forces W array", lambda: sg.contact_forces([1, 2], 0.5, 0.2, 0.1, 3.0), ValueError, "weight"),
    (
        "forces n=0",
        lambda: sg.contact_forces(1, 0.5, 0.2, 0.1, 3.0, n_points=0),
        ValueError,
        "n_points",
    ),
    # the reference (a sample)
    ("ref theta_max_centre", lambda: ref.theta_max_centre(-1.0), ValueError, "mu"),
    ("ref theta_max_top R", lambda: ref.theta_max_top(0.5, 0.1, 0.0), ValueError, "radius"),
    (
        "ref theta_max_bottom s",
        lambda: ref.theta_max_bottom(0.5, 100.0, 3.0),
        ValueError,
        "arc_length",
    ),
    ("ref hull NaN", lambda: ref.force_closure_hull(np.full((4, 3), NAN)), ValueError, "wrenches"),
    ("ref hull str", lambda: ref.force_closure_hull([["a"] * 3]), TypeError, "wrenches"),
    ("ref cone m=2", lambda: ref.cone_edges_3d([0, 0, 1.0], 0.5, 2), ValueError, "edges"),
    ("ref tangent zero", lambda: ref.tangent_basis([0.0, 0.0, 0.0]), ValueError, "normal"),
    ("ref patch depth", lambda: ref.contact_patch_2d(3, 1, 0.2, 2.5, 5), ValueError, "depth"),
    ("ref patch n float", lambda: ref.contact_patch_2d(3, 1, 0.2, 0.3, 2.5), TypeError, "n_points"),
    (
        "ref hertz radius",
        lambda: ref.hertz_contact_radius(-1.0, 1.0, 1.0),
        ValueError,
        "normal_force",
    ),
    ("ref incline", lambda: ref.experiment.mu_from_incline(2.0), ValueError, "angle"),
    (
        "ref grasp_map",
        lambda: ref.grasp_map(np.eye(3)[None], np.zeros((1, 3)), "x"),
        ValueError,
        "model",
    ),
    # objects, fingertips, patches and grasps on any shape (issue "bring your own object")
    *[
        (f"obj {label}", f, exc, match)
        for label, f, exc, match in [
            ("mesh NaN", lambda: sg.Object.from_mesh(_BAD_V, _TRI), ValueError, "row 1"),
            (
                "mesh inf",
                lambda: sg.Object.from_mesh(np.where(_TET == 1, np.inf, _TET), _TRI),
                ValueError,
                "finite",
            ),
            (
                "mesh index",
                lambda: sg.Object.from_mesh(_TET, [[0, 1, 7]], centre=[0, 0, 0]),
                ValueError,
                r"\[0, 4\)",
            ),
            (
                "mesh negative index",
                lambda: sg.Object.from_mesh(_TET, [[0, -1, 2]], centre=[0, 0, 0]),
                ValueError,
                "faces",
            ),
            (
                "mesh float faces",
                lambda: sg.Object.from_mesh(_TET, [[0.0, 1.0, 2.0]]),
                TypeError,
                "integer",
            ),
            ("mesh shape", lambda: sg.Object.from_mesh(_TET[:, :2], _TRI), ValueError, r"\(n, 3\)"),
            (
                "mesh zero area",
                lambda: sg.Object.from_mesh(_TET, [[0, 0, 1]], centre=[0, 0, 0]),
                ValueError,
                "zero area",
            ),
            (
                "mesh collinear",
                lambda: sg.Object.from_mesh(
                    np.eye(3) * [1, 0, 0] + [[0, 0, 0], [1, 0, 0], [2, 0, 0]],
                    [[0, 1, 2]],
                    centre=[0, 0, 0],
                ),
                ValueError,
                "zero area",
            ),
            (
                "mesh open no centre",
                lambda: sg.Object.from_mesh(_TET, _TRI[:3]),
                ValueError,
                "centre=",
            ),
            (
                "mesh centre NaN",
                lambda: sg.Object.from_mesh(_TET, _TRI, centre=[0, NAN, 0]),
                ValueError,
                "centre",
            ),
            ("sphere radius", lambda: sg.Object.sphere(-1.0), ValueError, "radius"),
            ("box extents", lambda: sg.Object.box([1.0, 0.0, 1.0]), ValueError, "half_extents"),
            ("box shape", lambda: sg.Object.box([1.0, 1.0]), ValueError, "half_extents"),
            (
                "hull flat",
                lambda: sg.Object.convex_hull(_TET * [1, 1, 0]),
                ValueError,
                "degenerate|volume",
            ),
            ("tip radius", lambda: sg.Fingertip.ball(0.0), ValueError, "radius"),
            ("tip profile", lambda: sg.Fingertip.ball(1.0, "soft"), ValueError, "profile"),
            ("tip capsule", lambda: sg.Fingertip.capsule(1.0, -0.5), ValueError, "half_length"),
            (
                "patch depth 0",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN, 0.0),
                ValueError,
                "depth",
            ),
            (
                "patch depth deep",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN, 2.0),
                ValueError,
                r"depth.*\(0, 2\)",
            ),
            (
                "patch depth NaN",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN, NAN),
                ValueError,
                "depth",
            ),
            (
                "patch scaled pose",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN * [[2], [2], [2], [1]], 0.2),
                ValueError,
                "rigid",
            ),
            (
                "patch mirror pose",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN * [[-1], [1], [1], [1]], 0.2),
                ValueError,
                "rigid",
            ),
            (
                "patch pose row",
                lambda: sg.contact_patch(_SPH, _TIP, _down(last=2.0), 0.2),
                ValueError,
                "last row",
            ),
            (
                "patch pose NaN",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN * NAN, 0.2),
                ValueError,
                "finite",
            ),
            (
                "patch pose shape",
                lambda: sg.contact_patch(_SPH, _TIP, np.eye(3), 0.2),
                ValueError,
                r"\(F, 4, 4\)",
            ),
            (
                "patch miss",
                lambda: sg.contact_patch(_SPH, _TIP, _down(x=9.0), 0.2),
                ValueError,
                "misses",
            ),
            (
                "patch inside",
                lambda: sg.contact_patch(_SPH, _TIP, _down(z=2.0), 0.2),
                ValueError,
                "overlaps",
            ),
            (
                "patch max_points",
                lambda: sg.contact_patch(_SPH, _TIP, _DOWN, 0.2, max_points=0),
                ValueError,
                "max_points",
            ),
            (
                "patch obj type",
                lambda: sg.contact_patch("sphere", _TIP, _DOWN, 0.2),
                TypeError,
                "Object",
            ),
            (
                "grasp model",
                lambda: sg.grasp_wrenches(_SPH, _TIP, [_DOWN], 0.2, 0.5, model="hard"),
                ValueError,
                "set_of_cones",
            ),
            (
                "grasp mu",
                lambda: sg.grasp_wrenches(_SPH, _TIP, [_DOWN], 0.2, -0.5),
                ValueError,
                "mu",
            ),
            (
                "grasp edges",
                lambda: sg.grasp_wrenches(_SPH, _TIP, [_DOWN], 0.2, 0.5, edges=2),
                ValueError,
                "edges",
            ),
            (
                "grasp no poses",
                lambda: sg.grasp_wrenches(_SPH, _TIP, np.zeros((0, 4, 4)), 0.2, 0.5),
                ValueError,
                "poses",
            ),
            (
                "grasp tip type",
                lambda: sg.grasp_wrenches(_SPH, _SPH, [_DOWN], 0.2, 0.5),
                TypeError,
                "Fingertip",
            ),
            (
                "squeeze load",
                lambda: sg.squeeze_forces(_SPH, _TIP, [_DOWN], 0.2, 0.5, load=[1.0, 2.0]),
                ValueError,
                "load",
            ),
            (
                "squeeze gravity",
                lambda: sg.squeeze_forces(_SPH, _TIP, [_DOWN], 0.2, 0.5, gravity=[0, 0, 0]),
                ValueError,
                "gravity",
            ),
            (
                "batch eval shape",
                lambda: sg.evaluate_grasps(_SPH, _TIP, [_DOWN], 0.2, 0.5),
                ValueError,
                r"\(B, F, 4, 4\)",
            ),
            (
                "batch minmu tol",
                lambda: sg.min_friction(_SPH, _TIP, [[_DOWN]], 0.2, mu_max=0.1, tol=1.0),
                ValueError,
                "tol",
            ),
            (
                "batch labels",
                lambda: sg.graspnet_labels([0.5], mu_list=[-1.0]),
                ValueError,
                "mu_list",
            ),
            ("batch graspnet", lambda: sg.poses_from_graspnet(np.zeros((1, 9))), ValueError, "17"),
            ("batch pad", lambda: sg.graspnet_fingertip(height=-0.02), ValueError, "half_extents"),
            (
                "batch rays",
                lambda: sg.cast_rays(_SPH, [[0, 0, NAN]], [[0, 0, -1.0]]),
                ValueError,
                "finite",
            ),
            ("batch antipodal", lambda: sg.sample_antipodal(_SPH, 0), ValueError, "n must"),
        ]
    ],
    # soft contact (tests/soft_contact/test_soft_contact.py has the full set)
    (
        "torsion planar",
        lambda: sg.max_torsion(sg.thesis.contact_patch_2d(3, 1, 0, 0.2, 5), 0.5),
        TypeError,
        "planar",
    ),
    (
        "torsion mu<0",
        lambda: sg.max_torsion(sg.thesis.contact_patch_sphere(3, 1, 0, 0.2), -1),
        ValueError,
        "mu",
    ),
    (
        "torsion N=0",
        lambda: sg.max_torsion(sg.thesis.contact_patch_sphere(3, 1, 0, 0.2), 0.5, 0.0),
        ValueError,
        "normal_force",
    ),
    (
        "limit surface K",
        lambda: sg.limit_surface(sg.thesis.contact_patch_sphere(3, 1, 0, 0.2), 0.5, 1.0, 2),
        ValueError,
        "n_directions",
    ),
    (
        "mujoco NaN",
        lambda: sg.mujoco_friction(sg.thesis.contact_patch_sphere(3, 1, 0, 0.2), NAN),
        ValueError,
        "mu",
    ),
]


@pytest.mark.parametrize(("label", "f", "exc", "match"), CASES, ids=[c[0] for c in CASES])
def test_bad_input_is_a_clear_error(label, f, exc, match):
    with pytest.raises(exc, match=match):
        call(f)


def test_every_public_callable_is_covered():
    covered = " ".join(c[0] for c in CASES)
    short = {
        "force_closure": "fc",
        "epsilon_quality": "eps",
        "closure_margin": "margin",
        "force_closure_batch": "fc batch",
        "epsilon_quality_batch": "eps batch",
        "closure_margin_batch": "margin batch",
        "nguyen_two_contacts": "nguyen",
        "contact_patch_2d": "patch",
        "contact_patch_arc": "arc",
        "contact_patch_sphere": "sphere",
        "contact_patch_cylinder": "cylinder",
        "cylinder_patch_extent": "extent",
        "cone_edges": "cone",
        "tangent_basis": "tangent",
        "contact_wrenches": "cw",
        "set_of_cones_wrenches": "soc",
        "grasp_wrenches_2d": "g2d",
        "grasp_wrenches_3d": "g3d",
        "theta_max_closed_form": "cf",
        "sweep": "sweep",
        "theta_max": "tm",
        "min_normal_force": "mnf",
        "slip_angle": "slip",
        "contact_forces": "forces",
        "contact_patch": "obj patch",
        "grasp_wrenches": "obj grasp",
        "squeeze_forces": "obj squeeze",
        "evaluate_grasps": "batch eval",
        "min_friction": "batch minmu",
        "graspnet_labels": "batch labels",
        "poses_from_graspnet": "batch graspnet",
        "graspnet_fingertip": "batch pad",
        "cast_rays": "batch rays",
        "sample_antipodal": "batch antipodal",
        "max_torsion": "torsion",
        "limit_surface": "limit surface",
        "mujoco_friction": "mujoco",
    }
    public = [
        n
        for n in sg.__all__
        if callable(getattr(sg, n)) and not isinstance(getattr(sg, n), type) and n != "reference"
    ]
    missing = [n for n in public if n not in short or short[n] not in covered]
    assert not missing, f"public callables without an error case: {missing}"


# --- absurd sizes are refused before anything is allocated


@pytest.mark.parametrize(
    "f",
    [
        lambda: sg.sweep(
            np.linspace(0, 1, 10**4), np.linspace(0, 1, 10**4), np.linspace(0, 1, 10**5), radius=3.0
        ),
        lambda: sg.sweep([0.1, 0.2], [0.5] * 10**4, [0.1] * 10**4, max_bytes=10**6, radius=3.0),
        lambda: sg.theta_max(np.linspace(0, 1, 10**6), np.linspace(0, 1, 10**6), radius=3.0),
    ],
    ids=["sweep 9 TiB", "sweep over max_bytes", "theta_max 7 TiB"],
)
def test_oversized_grids_are_refused_up_front(f):
    tracemalloc.start()
    try:
        with pytest.raises(GridTooLargeError, match="max_bytes"):
            call(f)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 64 << 20, f"{peak} bytes allocated before refusing"


def test_grid_too_large_is_a_value_error():
    assert issubclass(GridTooLargeError, ValueError)


@pytest.mark.parametrize("model", MODELS)
def test_unordered_mu_and_s_axes_are_allowed_and_permute_the_result(model):
    # Only θ must be increasing; μ and s may come in any order, with repeats (documented).
    th = np.linspace(0.0, 1.5, 9)
    mu, s = np.array([0.9, 0.2, 0.5, 0.5]), np.array([1.5, 0.0, 0.7, 0.0])
    a = sg.sweep(th, mu, s, model=model, n_points=4, radius=3.0).force_closure
    i, j = np.argsort(mu, kind="stable"), np.argsort(s, kind="stable")
    b = sg.sweep(th, mu[i], s[j], model=model, n_points=4, radius=3.0).force_closure
    np.testing.assert_array_equal(a[:, i][:, :, j], b)
    assert a.any() and not a.all()


@pytest.mark.parametrize(
    "layout",
    [
        lambda a: a.astype(">f8"),
        lambda a: np.repeat(a, 2, axis=0)[::2],
        np.asfortranarray,
        lambda a: a.astype(np.float32).astype(np.float64),
        lambda a: np.require(a, requirements="C").copy().view(np.ndarray),
    ],
    ids=["big-endian", "strided", "fortran", "via float32", "plain copy"],
)
def test_memory_layouts_give_the_same_answers(layout):
    w = layout(W2)
    assert sg.force_closure(w) == sg.force_closure(W2)
    assert sg.epsilon_quality(w) == pytest.approx(sg.epsilon_quality(W2), rel=1e-6)
    np.testing.assert_array_equal(sg.force_closure_batch(np.stack([w, w])), [True, True])
    ro = np.array(w)
    ro.flags.writeable = False
    assert sg.closure_margin(ro) == pytest.approx(sg.closure_margin(W2), rel=1e-6)
    assert sg.sweep(layout(np.array([[0.1, 0.2]]))[0], [0.5], [0.1], radius=3.0).force_closure.all()


# --- known bugs (xfail strict: the mark must go when the bug is fixed)


@pytest.mark.parametrize("shape", ["sphere", "cylinder"])
def test_spatial_patch_at_full_depth_is_finite_or_refused(shape):
    try:
        if shape == "sphere":
            p = call(lambda: sg.thesis.contact_patch_sphere(3.0, 1.0, 0.2, 2.0, 2, 4))
        else:
            p = call(lambda: sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.2, 2.0, 3, 3))
    except ValueError as exc:
        assert "depth" in str(exc)
        return
    assert np.all(np.isfinite(p.weights)) and math.isclose(p.weights.sum(), 1.0)


@pytest.mark.parametrize("model", ["set_of_cones", "set_of_cones_hertz", "set_of_cones_free"])
def test_min_normal_force_is_linear_in_a_huge_weight(model):
    w = 1e200
    unit = sg.min_normal_force(1.0, 0.5, 0.2, 0.1, 3.0, model, n_points=5)
    big = call(lambda: sg.min_normal_force(w, 0.5, 0.2, 0.1, 3.0, model, n_points=5))
    assert math.isclose(big, w * unit, rel_tol=1e-6)


def test_min_normal_force_huge_mu_is_not_inf():
    r = call(lambda: sg.min_normal_force(1.0, 1e200, 0.2, 0.1, 3.0, "set_of_cones", n_points=33))
    assert math.isfinite(r)


@pytest.mark.parametrize(
    "what",
    [
        "wrenches",
        "sweep",
        "theta_max",
    ],
)
def test_huge_mu_is_refused_or_right(what):
    mu = 1e308
    try:
        if what == "wrenches":
            w = call(lambda: sg.thesis.grasp_wrenches_2d(0.1, mu, 0.1, radius=3.0))
            assert np.all(np.isfinite(w))
        elif what == "sweep":
            assert bool(
                call(lambda: sg.sweep([0.1], [mu], [0.1], n_points=4, radius=3.0)).force_closure[
                    0, 0, 0
                ]
            )
        else:
            assert call(lambda: sg.theta_max([mu], [0.1], n_points=4, radius=3.0))[
                0, 0
            ] == pytest.approx(math.pi / 2)
    except ValueError as exc:
        assert "mu" in str(exc)


@pytest.mark.parametrize("depth", [1e-15, 1e-12])
def test_shallow_patch_arc_length(depth):
    big_r, small_r = 3.0, 1.0
    d = big_r + small_r - depth
    one_minus_cos = depth * (2.0 * small_r - depth) / (2.0 * big_r * d)
    exact = 2.0 * big_r * 2.0 * math.asin(math.sqrt(one_minus_cos / 2.0))
    try:
        p = call(lambda: sg.thesis.contact_patch_2d(big_r, small_r, 0.2, depth, 3))
    except ValueError as exc:
        assert "depth" in str(exc)
        return
    assert p.arc_length == pytest.approx(exact, rel=1e-6)


def test_arc_patch_at_huge_scale_is_finite_or_refused():
    try:
        p = call(lambda: sg.thesis.contact_patch_arc(1e308, 0.0, 1e308, 5))
    except ValueError:
        return
    assert math.isfinite(p.arc_length)


def test_cylinder_patch_at_tiny_scale_is_finite_or_refused():
    try:
        p = call(lambda: sg.thesis.contact_patch_cylinder(1e-300, 1e-300, 0.0, 1e-300, 4, 5))
    except ValueError:
        return
    assert np.all(np.isfinite(p.points)) and math.isfinite(p.area)


@pytest.mark.parametrize("batched", [False, True])
def test_epsilon_quality_when_a_row_norm_overflows(batched):
    w = np.array(
        [
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [-1.49e308, 0.0, 1e308],
            [1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0],
        ]
    )
    assert sg.force_closure(w)
    try:
        eps = call(
            lambda: sg.epsilon_quality_batch(w[None])[0] if batched else sg.epsilon_quality(w)
        )
    except ValueError as exc:
        assert "wrenches" in str(exc)
        return
    assert math.isfinite(eps) and eps > 0.0


@pytest.mark.parametrize("mu", [1e4, 1e7, 5e7])
def test_theta_max_for_large_mu(mu):
    # s = 0: every patch point is the arc centre, so the set of cones is the centre model.
    got = call(lambda: sg.theta_max([mu], [0.0], n_points=3, tol=1e-6, radius=3.0))[0, 0]
    assert math.atan(mu) - 1e-6 - 1e-12 <= got <= math.atan(mu)


def test_theta_max_refuses_mu_beyond_its_range():
    # Above SET_OF_CONES_MU_MAX = 1e8 the closure margin near θ_max (≈ (θ_max − θ)/2μ) falls
    # below rounding, so the rigorous θ_max cannot keep tol = 1e-6: refused, naming mu.
    with pytest.raises(ValueError, match="mu"):
        sg.theta_max([1e9], [0.0], n_points=3, tol=1e-6, radius=3.0)


UNHELPFUL = [
    ("theta_max tol str", lambda: sg.theta_max([0.5], [0.1], tol="x", radius=3.0), "tol"),
    (
        "sweep max_bytes str",
        lambda: sg.sweep([0.1], [0.5], [0.1], max_bytes="big", radius=3.0),
        "max_bytes",
    ),
    (
        "sweep max_bytes 2^70",
        lambda: sg.sweep([0.1], [0.5], [0.1], max_bytes=2**70, radius=3.0),
        "max_bytes",
    ),
    (
        "sweep progress int",
        lambda: sg.sweep([0.1], [0.5], [0.1], progress=3, radius=3.0),
        "progress",
    ),
    ("sweep radius array", lambda: sg.sweep([0.1], [0.5], [0.1], radius=[3.0, 4.0]), "radius"),
    (
        "nguyen mu array",
        lambda: sg.nguyen_two_contacts((0, 0), (1, 0), (1, 0), (-1, 0), [0.5, 0.5]),
        "mu",
    ),
]


@pytest.mark.parametrize(("label", "f", "name"), UNHELPFUL, ids=[u[0] for u in UNHELPFUL])
def test_unhelpful_messages_name_the_argument(label, f, name):
    with pytest.raises((ValueError, TypeError), match=name):
        call(f)


def test_closed_form_radius_must_be_a_single_number():
    with pytest.raises(ValueError, match="radius must be a single number"):
        call(lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, [3.0, 4.0]))
    with pytest.raises(TypeError, match="radius"):
        call(lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, "3"))


@pytest.mark.parametrize("f", [sg.sweep, sg.theta_max], ids=["sweep", "theta_max"])
def test_string_radius_is_refused(f):
    args = ([0.1], [0.5], [0.1]) if f is sg.sweep else ([0.5], [0.1])
    with pytest.raises(TypeError, match="radius"):
        call(lambda: f(*args, radius="3", n_points=4))


@pytest.mark.parametrize(
    "f",
    [
        lambda: sg.min_normal_force(1.0, 0.5, 0.2, 0.1, 3.0, "set_of_cones", n_points=10**9),
        lambda: sg.contact_forces(1.0, 0.5, 0.2, 0.1, 3.0, "set_of_cones", n_points=10**9),
        lambda: sg.thesis.contact_patch_sphere(3, 1, 0.2, 0.3, 2**19, 2**19),
        lambda: sg.thesis.contact_patch_cylinder(3, 1, 0.2, 0.3, 2**11, 2**11),
    ],
    ids=["mnf", "forces", "sphere", "cylinder"],
)
def test_over_cap_patch_size_is_a_value_error(f):
    with pytest.raises(ValueError, match=r"too large|n_points|rings|n_angle"):
        call(f)


def test_default_torque_scale_of_far_points():
    try:
        w = call(lambda: sg.contact_wrenches([[1e200, 1e200]], [[-1.0, 0.0]], 0.5))
    except ValueError as exc:
        assert "NaN or inf" not in str(exc), str(exc)
        return
    assert np.all(np.isfinite(w))


def test_kernel_messages_stay_short_for_extreme_values():
    with pytest.raises(ValueError) as info:
        call(lambda: sg.thesis.contact_patch_2d(1e308, 1e308, 0.2, 1e308, 5))
    assert len(str(info.value)) < 200, str(info.value)


@pytest.mark.parametrize(
    "f",
    [
        lambda: _core.tangent_basis((NAN, 0.0, 0.0)),
        lambda: _core.tangent_basis((0.0, 0.0, 0.0)),
        lambda: _core.nguyen_two_contacts((0, 0), (0, 0), (1, 0), (-1, 0), 0.5),
        lambda: _core.nguyen_two_contacts((0, 0), (NAN, 0), (1, 0), (-1, 0), 0.5),
    ],
    ids=["tangent NaN", "tangent zero", "nguyen zero normal", "nguyen NaN normal"],
)
def test_compiled_functions_validate_normals(f):
    with pytest.raises(ValueError, match=r"normal|n1"):
        call(f)


@pytest.mark.parametrize("n", [-1, -(2**70), 2**70])
def test_compiled_negative_or_huge_count_is_a_value_error(n):
    # PyO3 would raise OverflowError converting these to usize; the bindings name the argument.
    with pytest.raises(ValueError, match=r"n_points (must be >= 1|is too large)"):
        call(lambda: _core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, n))
    with pytest.raises(ValueError, match=r"edges (must be >= \d|is too large)"):
        call(
            lambda: _core.contact_wrenches_3d(
                np.zeros((1, 3)),
                np.array([[1.0, 0, 0]]),
                0.5,
                "point",
                0.0,
                n,
                (0.0, 0.0, 0.0),
                1.0,
            )
        )


@pytest.mark.parametrize("n", [2.0, "3", True, None])
def test_compiled_count_of_another_type_is_a_type_error(n):
    with pytest.raises(TypeError, match="n_points must be an integer"):
        call(lambda: _core.contact_patch_2d(3.0, 1.0, 0.2, 0.3, n))


# --- hypothesis: random garbage floats never panic, and results have the promised type

GARBAGE = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, allow_subnormal=True),
    st.sampled_from(
        [0.0, -0.0, 1e308, -1e308, 5e-324, -5e-324, 2.2250738585072014e-308, 1.0, 0.5, 3.0]
    ),
)
FAST = settings(
    max_examples=300, deadline=None, database=None, suppress_health_check=list(HealthCheck)
)


def moderate(*xs: float) -> bool:
    """All values zero or of magnitude in [1e-100, 1e100]: outside, known overflow bugs apply."""
    return all(x == 0.0 or 1e-100 <= abs(x) <= 1e100 for x in xs)


def attempt(f):
    """``f()``, or None if it raised ValueError/TypeError; a panic or anything else fails."""
    try:
        return call(f)
    except (ValueError, TypeError):
        return None


@FAST
@given(st.integers(1, 8), st.sampled_from([3, 6]), st.data())
def test_closure_on_garbage(m, d, data):
    w = np.array(data.draw(st.lists(GARBAGE, min_size=m * d, max_size=m * d))).reshape(m, d)
    fc = attempt(lambda: sg.force_closure(w))
    eps = attempt(lambda: sg.epsilon_quality(w))
    cm = attempt(lambda: sg.closure_margin(w))
    finite = bool(np.all(np.isfinite(w)))
    assert (fc is None) == (eps is None) == (cm is None) == (not finite)
    if fc is None:
        return
    assert type(fc) is bool and type(eps) is float and type(cm) is float
    assert 0.0 <= cm <= 1.0 + 1e-12
    if np.all(np.abs(w) < 1e300):  # beyond: test_epsilon_quality_when_a_row_norm_overflows
        assert math.isfinite(eps) and eps >= 0.0
    if not fc:
        assert eps == 0.0
    if abs(cm - sg.FC_TOL) > 1e-12:
        assert fc == (cm > sg.FC_TOL)
    batch = np.stack([w, w])
    np.testing.assert_array_equal(sg.force_closure_batch(batch), [fc, fc])
    np.testing.assert_array_equal(sg.epsilon_quality_batch(batch), [eps, eps])  # NaN == NaN here


@FAST
@given(
    GARBAGE,
    GARBAGE,
    GARBAGE,
    GARBAGE,
    st.integers(-2, 12),
    st.sampled_from(sg.patch.PATCH_PROFILES),
)
def test_contact_patch_2d_on_garbage(big_r, small_r, theta, depth, n, profile):
    p = attempt(lambda: sg.thesis.contact_patch_2d(big_r, small_r, theta, depth, n, profile))
    if p is None:
        return
    assert isinstance(p, sg.thesis.PlanarPatch)
    assert p.points.shape == p.normals.shape == (n, 2) and p.weights.shape == (n,)
    if moderate(big_r, small_r, theta, depth):
        for a in (p.points, p.normals, p.weights):
            assert np.all(np.isfinite(a))
        assert math.isfinite(p.arc_length) and p.arc_length >= 0.0
        assert np.all(p.weights >= 0.0) and math.isclose(p.weights.sum(), 1.0, rel_tol=1e-9)


@FAST
@given(GARBAGE, GARBAGE, st.sampled_from(MODELS), st.floats(0.0, 1.6))
def test_theta_max_and_sweep_on_garbage(mu, s, model, theta):
    r = attempt(lambda: sg.theta_max([mu], [s], 3.0, model, tol=1e-3, n_points=3))
    if r is not None:
        assert r.shape == (1, 1) and r.dtype == np.float64
        if model != "set_of_cones":
            assert np.isfinite(r).all()
        elif 1e-6 < mu < 1e8 and moderate(s):
            # NaN means "not even θ = 0 holds": that needs μ = 0 (documented) or μ below the
            # closure tolerance; μ > 1e8 is refused (test_theta_max_refuses_mu_beyond_its_range).
            assert np.isfinite(r).all()
    f = attempt(lambda: sg.sweep([0.0, min(theta, math.pi / 2)], [mu], [s], 3.0, model, n_points=3))
    if f is not None:
        assert f.force_closure.shape == (2, 1, 1) and f.force_closure.dtype == np.bool_


@FAST
@given(
    GARBAGE,
    GARBAGE,
    GARBAGE,
    GARBAGE,
    GARBAGE,
    st.sampled_from(sg.forces.FORCE_MODELS),
    st.integers(-1, 9),
)
def test_min_normal_force_on_garbage(weight, mu, theta, s, radius, model, n):
    r = attempt(lambda: sg.min_normal_force(weight, mu, theta, s, radius, model, n_points=n))
    if r is None:
        return
    assert type(r) is float and not r < 0.0
    if moderate(weight, mu, theta, s, radius) and (weight == 0 or abs(weight / radius) < 1e100):
        assert not math.isnan(r), "NaN squeeze force (documented: a number, or inf)"


# --- issue 18: every error the library raises is a SoftgraspError (and its built-in class)

_SPHERE = sg.Object.sphere(3.0)
_BALL = sg.Fingertip.ball(1.0)
_DOWN = np.array([[1.0, 0, 0, 0], [0, -1.0, 0, 0], [0, 0, -1.0, 10.0], [0, 0, 0, 1.0]])

BAD_CALLS = {
    # the example: the oversized patch request (was a plain ValueError from patch.py)
    "patch 10**9 samples": (
        lambda: sg.thesis.contact_patch_2d(3.0, 1.0, 0.5, 0.2, 10**9),
        sg.TooLargeError,
    ),
    "patch n_points 0": (lambda: sg.thesis.contact_patch_2d(3.0, 1.0, 0.5, 0.2, 0), ValueError),
    "patch n_points float": (
        lambda: sg.thesis.contact_patch_2d(3.0, 1.0, 0.5, 0.2, 2.0),
        TypeError,
    ),
    "patch theta str": (lambda: sg.thesis.contact_patch_arc(3.0, "0", 1.0, 3), TypeError),
    "patch profile": (lambda: sg.thesis.contact_patch_2d(3.0, 1.0, 0.5, 0.2, 3, "x"), ValueError),
    "sphere rings": (lambda: sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, -1), ValueError),
    "wrench 2d model": (lambda: sg.thesis.grasp_wrenches_2d(0.1, 0.5, 1.0, 3.0, "x"), ValueError),
    "wrench 3d shape": (
        lambda: sg.thesis.grasp_wrenches_3d(0.1, 0.5, 0.2, 3.0, 1.0, object_shape="cube"),
        ValueError,
    ),
    "closed form model": (lambda: sg.thesis.theta_max_closed_form(0.5, 0.1, 3.0, "x"), ValueError),
    "cone edges": (lambda: sg.cone_edges([0.0, 0.0, 0.0], 0.5), ValueError),
    "set of cones empty": (lambda: sg.set_of_cones_wrenches([], 0.5), ValueError),
    "set of cones type": (lambda: sg.set_of_cones_wrenches([1], 0.5), TypeError),
    "force closure shape": (lambda: sg.force_closure(np.zeros((3, 5))), ValueError),
    "nguyen shape": (
        lambda: sg.nguyen_two_contacts((0, 0, 0), (1, 0), (0, 1), (1, 0), 0.5),
        ValueError,
    ),
    "sweep axis": (lambda: sg.sweep([0.5], [[0.1]], [0.1], 3.0), ValueError),
    "theta_max radius": (lambda: sg.theta_max([0.5], [0.1], -3.0), ValueError),
    "forces model": (lambda: sg.min_normal_force(0.25, 0.8, 0.2, 0.4, 3.0, "x"), ValueError),
    "forces model type": (lambda: sg.min_normal_force(0.25, 0.8, 0.2, 0.4, 3.0, 3), TypeError),
    "slip on_fail": (lambda: sg.slip_angle(0.25, 0.8, 1.0, 0.4, 3.0, on_fail="x"), ValueError),
    "torsion patch": (lambda: sg.max_torsion(object(), 0.5), TypeError),
    "mujoco condim": (
        lambda: sg.soft_contact.mujoco_attributes(
            sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2), 0.5, condim=5
        ),
        ValueError,
    ),
    "patch law confidence": (
        lambda: sg.patch_law.fit_power_law([1.0, 2.0, 3.0], [0.1, 0.2, 0.3], confidence=2.0),
        ValueError,
    ),
    "thesis fingertip": (lambda: sg.thesis.fingertip("40A"), ValueError),
    "object radius": (lambda: sg.Object.sphere(-1.0), ValueError),
    "object radius type": (lambda: sg.Object.sphere("1"), TypeError),
    "object constructor": (lambda: sg.Object(), TypeError),
    "tip constructor": (lambda: sg.Fingertip(), TypeError),
    "tip profile type": (lambda: sg.Fingertip.ball(1.0, 3), TypeError),
    "box extents": (lambda: sg.Object.box([1.0, 2.0]), ValueError),
    "hull points": (lambda: sg.Object.convex_hull([[0.0, 0.0]]), ValueError),
    "mesh faces dtype": (lambda: sg.Object.from_mesh(np.eye(3), [[0.0, 1.0, 2.0]]), TypeError),
    "trimesh type": (lambda: sg.Object.from_trimesh(3), TypeError),
    "grasp obj type": (lambda: sg.grasp_wrenches("sphere", _BALL, _DOWN, 0.2, 0.5), TypeError),
    "grasp pose shape": (
        lambda: sg.grasp_wrenches(_SPHERE, _BALL, np.eye(3), 0.2, 0.5),
        ValueError,
    ),
    "grasp depth type": (lambda: sg.grasp_wrenches(_SPHERE, _BALL, _DOWN, "x", 0.5), TypeError),
    "grasp model": (
        lambda: sg.grasp_wrenches(_SPHERE, _BALL, _DOWN, 0.2, 0.5, model="x"),
        ValueError,
    ),
    "patch pose": (lambda: sg.contact_patch(_SPHERE, _BALL, np.zeros((2, 4, 4)), 0.2), ValueError),
    "squeeze gravity": (
        lambda: sg.squeeze_forces(_SPHERE, _BALL, _DOWN, 0.2, 0.5, gravity=(0, 0, 0)),
        ValueError,
    ),
}


@pytest.mark.parametrize("name", sorted(BAD_CALLS))
def test_every_error_is_a_softgrasp_error_and_its_builtin(name):
    f, builtin = BAD_CALLS[name]
    with pytest.raises(sg.SoftgraspError) as info:
        f()
    assert isinstance(info.value, builtin), type(info.value).__mro__
    assert str(info.value), "the message says what was wrong"


def test_cast_rays_shape_error_is_a_softgrasp_error():
    with pytest.raises(sg.SoftgraspError):
        sg.cast_rays(_SPHERE, np.zeros((2, 2)), np.zeros((2, 2)))


def test_the_error_classes():
    assert issubclass(errors.ArgumentError, ValueError)
    assert issubclass(errors.ArgumentTypeError, TypeError)
    assert issubclass(errors.TooLargeError, errors.ArgumentError)
    assert issubclass(errors.TooLargeError, MemoryError)
    for cls in (errors.ArgumentError, errors.ArgumentTypeError, errors.TooLargeError):
        assert issubclass(cls, errors.SoftgraspError)


@pytest.mark.parametrize(
    "call",
    [
        lambda: sg.thesis.grasp_wrenches_2d(30, 0.5, 0.5, 3.0),
        lambda: sg.thesis.grasp_wrenches_2d(-30, 0.5, 0.5, 3.0, "centre"),
        lambda: sg.thesis.grasp_wrenches_3d(30, 0.5, 0.2, 3.0, 1.0),
        lambda: sg.thesis.contact_patch_2d(3.0, 1.0, 30, 0.2, 5),
        lambda: sg.thesis.contact_patch_arc(3.0, 90, 0.5, 5),
        lambda: sg.thesis.contact_patch_sphere(3.0, 1.0, 45, 0.2),
        lambda: sg.thesis.contact_patch_cylinder(3.0, 1.0, 45, 0.2),
        lambda: sg.min_normal_force(0.25, 0.8, 30, 0.4, 3.0),
        lambda: sg.min_normal_force(0.25, 0.8, 0.2, 0.4, 3.0, load_angle=-90),
        lambda: sg.contact_forces(0.25, 0.8, 17.2, 0.4, 3.0),
    ],
)
def test_angles_in_degrees_are_refused_saying_radians(call):
    with pytest.raises(errors.ArgumentError, match="radians"):
        call()


def test_angles_up_to_two_pi_are_accepted():
    # |θ| ≤ 2π is a valid radian value (a patch anywhere on the disk).
    p = sg.thesis.contact_patch_2d(3.0, 1.0, 2 * math.pi - 0.1, 0.2, 5)
    q = sg.thesis.contact_patch_2d(3.0, 1.0, -0.1, 0.2, 5)
    np.testing.assert_allclose(p.points, q.points, atol=1e-12)


# --- issue 18: the classes are the kernel's, checked and pickled there


def _objects():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return [
        sg.Object.sphere(2.0),
        sg.Object.cylinder(1.0, 2.0),
        sg.Object.box((1.0, 2.0, 0.5)),
        sg.Object.capsule(0.5, 1.0),
        sg.Object.convex_hull(v * 3.0),
        sg.Object.convex_hull(v * 3.0, centre=(0.5, 0.5, 0.5)),
        sg.Object.from_mesh(v, f),
        sg.Object.from_mesh(v, f[:3], centre=(0.2, 0.2, 0.2)),  # open: centre required
    ]


def test_objects_and_fingertips_are_the_kernels_classes():
    from softgrasp_rs import objects

    assert sg.Object is objects.Object is _core.Object
    assert sg.Fingertip is objects.Fingertip is _core.Fingertip
    assert set(objects.__all__) == {"Object", "Fingertip"}


@pytest.mark.parametrize("i", range(8))
def test_objects_pickle_round_trip(i):
    import pickle

    obj = _objects()[i]
    back = pickle.loads(pickle.dumps(obj))
    assert type(back) is sg.Object and back.kind == obj.kind
    assert back.length == obj.length and back.volume == obj.volume
    np.testing.assert_array_equal(back.centre, obj.centre)
    assert back.closed == obj.closed and back.n_faces == obj.n_faces
    if obj.mesh is not None:
        for a, b in zip(obj.mesh, back.mesh, strict=True):
            np.testing.assert_array_equal(a, b)
    # The same answers: a ray from outside hits both at the same point.
    o, d = np.array([[0.1, 0.2, 10.0]]), np.array([[0.0, 0.0, -1.0]])
    np.testing.assert_array_equal(sg.cast_rays(obj, o, d)[0], sg.cast_rays(back, o, d)[0])


@pytest.mark.parametrize(
    "tip",
    [
        lambda: sg.Fingertip.ball(1.0),
        lambda: sg.Fingertip.ball(0.5, "hertz"),
        lambda: sg.Fingertip.capsule(0.5, 1.0, "winkler"),
        lambda: sg.Fingertip.box((1.0, 0.5, 0.25)),
    ],
)
def test_fingertips_pickle_round_trip(tip):
    import pickle

    t = tip()
    back = pickle.loads(pickle.dumps(t))
    assert (back.kind, back.profile, back.thickness) == (t.kind, t.profile, t.thickness)
    assert repr(back) == repr(t)
    w = sg.grasp_wrenches(_SPHERE, t, _DOWN, 0.1, 0.5)
    np.testing.assert_array_equal(w, sg.grasp_wrenches(_SPHERE, back, _DOWN, 0.1, 0.5))


def test_object_arguments_are_checked_by_the_class():
    # Array-likes are converted by the class itself (lists, tuples, int arrays).
    a = sg.Object.box([1, 2, 3])
    b = sg.Object.box(np.array([1.0, 2.0, 3.0]))
    assert a.volume == b.volume == 48.0
    with pytest.raises(errors.ArgumentError, match=r"half_extents must have shape \(3,\)"):
        sg.Object.box([[1.0, 2.0, 3.0]])
    with pytest.raises(errors.ArgumentError, match=r"vertices must have shape \(n, 3\)"):
        sg.Object.from_mesh(np.zeros((4, 2)), [[0, 1, 2]])
    with pytest.raises(errors.ArgumentTypeError, match="points must be an array of real"):
        sg.Object.convex_hull([["a", "b", "c"]])


def test_pickles_of_the_former_python_wrappers_still_load():
    # The recipes the former objects.py wrote: (rebuilder, (constructor name, args[, kwargs])).
    from softgrasp_rs import objects

    v = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]
    f = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    m = objects._rebuild_object("from_mesh", (v, f), {"centre": None})
    assert m.kind == "mesh" and m.closed
    assert objects._rebuild_object("sphere", (2.0,), {}).length == 2.0
    assert objects._rebuild_tip("ball", (1.0, "hertz")).profile == "hertz"
