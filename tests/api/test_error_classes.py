"""Every error the library raises is a SoftgraspError and the built-in class it refines
(issue 18)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import errors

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
    # μ and s that do not broadcast (was numpy's plain ValueError)
    "closed form broadcast": (
        lambda: sg.thesis.theta_max_closed_form([0.1, 0.2], [0.1, 0.2, 0.3], 3.0),
        ValueError,
    ),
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
    # a batch's depth goes through the same conversion as a single grasp's (was a plain
    # TypeError from PyO3, and True was taken for 1.0)
    "batch depth type": (
        lambda: sg.evaluate_grasps(_SPHERE, _BALL, _DOWN[None, None], "x", 0.5),
        TypeError,
    ),
    "batch depth bool": (
        lambda: sg.evaluate_grasps(_SPHERE, _BALL, _DOWN[None, None], True, 0.5),
        TypeError,
    ),
    "batch model": (
        lambda: sg.evaluate_grasps(_SPHERE, _BALL, _DOWN[None, None], 0.2, 0.5, model="x"),
        ValueError,
    ),
    "sweep elastic size": (
        lambda: sg.sweep([0.1], [0.5], [0.1], 3.0, "elastic_patch", n_points=100),
        ValueError,
    ),
    "squeeze gravity": (
        lambda: sg.squeeze_forces(_SPHERE, _BALL, _DOWN, 0.2, 0.5, gravity=(0, 0, 0)),
        ValueError,
    ),
    # raised by the Python layer itself (were plain ValueError / TypeError)
    "graspnet rows shape": (lambda: sg.poses_from_graspnet(np.zeros((2, 16))), ValueError),
    "graspnet rows width": (
        lambda: sg.poses_from_graspnet(np.r_[0.0, -1.0, np.zeros(15)][None]),
        ValueError,
    ),
    "graspnet mu_list": (lambda: sg.graspnet_labels([0.5], mu_list=[]), ValueError),
    "antipodal n": (lambda: sg.sample_antipodal(_SPHERE, 0), ValueError),
    # one integer check (_validate.integer): a non-integer count is a TypeError, bools refused
    "antipodal n float": (lambda: sg.sample_antipodal(_SPHERE, 2.5), TypeError),
    # (a non-integer count stays a ValueError too, as these counts raised it before)
    "antipodal n float is a ValueError": (lambda: sg.sample_antipodal(_SPHERE, 2.5), ValueError),
    "antipodal n numpy bool": (lambda: sg.sample_antipodal(_SPHERE, np.bool_(True)), TypeError),
    "grasp model type": (
        lambda: sg.grasp_wrenches(_SPHERE, _BALL, _DOWN, 0.2, 0.5, model=3),
        TypeError,
    ),
    "batch model type": (
        lambda: sg.min_friction(_SPHERE, _BALL, _DOWN[None, None], 0.2, model=None),
        TypeError,
    ),
    "reference fingers bool": (
        lambda: sg.reference.forces.resultant_force(1.0, 0.5, 0.1, 0.1, 3.0, fingers=True),
        TypeError,
    ),
    "reference fingers 0": (
        lambda: sg.reference.forces.resultant_force(1.0, 0.5, 0.1, 0.1, 3.0, fingers=0),
        ValueError,
    ),
    "cast_rays obj type": (lambda: sg.cast_rays("sphere", np.zeros(3), np.ones(3)), TypeError),
    "batch progress type": (
        lambda: sg.evaluate_grasps(_SPHERE, _BALL, _DOWN[None, None], 0.2, 0.5, progress=3),
        TypeError,
    ),
    "reference cone edges type": (
        lambda: sg.reference.cone_edges_3d((0, 0, 1), 0.5, 3.0),
        TypeError,
    ),
    "reference unit vectors": (lambda: sg.reference.cone_edges_3d((0, 0, 0), 0.5, 4), ValueError),
    "reference nguyen points": (
        lambda: sg.reference.nguyen_angles((0,), (1,), (1,), (1,)),
        ValueError,
    ),
    "reference wrench model": (lambda: sg.reference.in_contact_cone("x", (0, 1), 0.5), ValueError),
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


# Built-in exceptions the package may still raise by name, each for a reason: the module
# protocol (``__getattr__`` must raise AttributeError), internal invariants of the findings
# report (never an argument of a public call) and a missing optional dependency (ImportError,
# as Python raises it for a missing module).
_BUILTIN_RAISES_ALLOWED = {
    ("__init__.py", "AttributeError"),
    ("reproduce/records.py", "KeyError"),
    ("reproduce/simulation.py", "KeyError"),
    ("reproduce/conventions.py", "AssertionError"),
    ("_dask_batch.py", "ImportError"),
}


def test_the_package_raises_no_bare_builtin_exception():
    """An AST scan of every module: ``raise ValueError(...)`` and the like are
    SoftgraspError subclasses instead (the issue 18 contract), bar the listed reasons."""
    import ast
    import builtins
    from pathlib import Path

    root = Path(sg.__file__).parent
    found = []
    for path in sorted(root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.Raise) or node.exc is None:
                continue
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            name = exc.id if isinstance(exc, ast.Name) else None
            cls = getattr(builtins, name, None) if name else None
            if not (isinstance(cls, type) and issubclass(cls, BaseException)):
                continue
            rel = path.relative_to(root).as_posix()
            if (rel, name) not in _BUILTIN_RAISES_ALLOWED:
                found.append(f"{rel}:{node.lineno} raise {name}")
    assert not found, found


def test_a_wrong_type_model_is_named():
    with pytest.raises(errors.ArgumentTypeError, match="model must be a string, got int"):
        sg.grasp_wrenches(_SPHERE, _BALL, _DOWN, 0.2, 0.5, model=3)


def test_integer_counts_accept_numpy_integers_and_check_the_minimum():
    from softgrasp_rs._validate import integer

    assert integer("n", np.int64(3), 3) == 3 and type(integer("n", np.int64(3), 3)) is int
    with pytest.raises(errors.ArgumentError, match=r"n must be an integer >= 4, got 3$"):
        integer("n", np.int64(3), 4)
    for bad in (True, np.bool_(False), 3.0, "3", None):
        with pytest.raises(errors.ArgumentTypeError) as info:
            integer("n", bad, 0)
        assert isinstance(info.value, ValueError)  # (as these counts raised it before)
