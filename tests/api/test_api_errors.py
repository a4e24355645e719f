"""Audit of the public API's error handling: bad input gives a ValueError/TypeError naming
the argument, never a Rust panic (``pyo3_runtime.PanicException``), a hang, a silent NaN or an
allocation of an absurd output.

Cases marked ``xfail(strict=True, reason="BUG: ...")`` are known bugs, reported to the owners
of the code: when one is fixed, its test starts passing and the strict xfail turns red, so the
mark must then be removed.
"""

from __future__ import annotations

import numpy as np
import pytest
from _audit import INF, NAN, W2, call

import softgrasp_rs as sg
from softgrasp_rs import reference as ref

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


def _sweep(**kw):
    """A call of :func:`softgrasp_rs.sweep` on the one-cell grid (0.1, 0.5, 0.1), radius 3,
    with the keywords ``kw``."""
    return lambda: sg.sweep([0.1], [0.5], [0.1], **{"radius": 3.0, **kw})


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
    ("sweep model", _sweep(model="x"), ValueError, "model"),
    ("sweep mu NaN", lambda: sg.sweep([0.1], [NAN], [0.1], radius=3.0), ValueError, "mu"),
    ("sweep mu<0", lambda: sg.sweep([0.1], [-0.5], [0.1], radius=3.0), ValueError, "mu"),
    ("sweep s<0", lambda: sg.sweep([0.1], [0.5], [-0.1], radius=3.0), ValueError, "arc_length"),
    ("sweep n=1", _sweep(n_points=1), ValueError, "n_points"),
    ("sweep n float", _sweep(n_points=8.0), TypeError, "n_points"),
    ("sweep n huge", _sweep(n_points=10**6), ValueError, "n_points"),
    ("sweep R NaN", _sweep(radius=NAN), ValueError, "radius"),
    ("sweep threads=0", _sweep(n_threads=0), ValueError, "n_threads"),
    ("sweep threads 2^40", _sweep(n_threads=2**40), ValueError, "n_threads"),
    ("sweep threads str", _sweep(n_threads="2"), TypeError, "n_threads"),
    ("sweep axis str", lambda: sg.sweep(["a"], [0.5], [0.1], radius=3.0), TypeError, "theta"),
    ("sweep axis complex", lambda: sg.sweep([0.1], [0.5j], [0.1], radius=3.0), TypeError, "mu"),
    ("sweep out shape", _sweep(out=np.zeros((2, 1, 1), bool)), ValueError, "out"),
    (
        "sweep out read-only",
        _sweep(out=np.broadcast_to(np.zeros((1, 1, 1), bool), (1, 1, 1))),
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
            ("batch approach", lambda: sg.approach_pose([0, 0, 0], [0, 0, 0]), ValueError, "zero"),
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
        "approach_pose": "batch approach",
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
