"""Objects and fingertips are the kernel's classes, checked and pickled there (issue 18)."""

from __future__ import annotations

import numpy as np
import pytest

import softgrasp_rs as sg
from softgrasp_rs import _core, errors

_SPHERE = sg.Object.sphere(3.0)
# A fingertip above the sphere, approaching it straight down.
_DOWN = np.array([[1.0, 0, 0, 0], [0, -1.0, 0, 0], [0, 0, -1.0, 10.0], [0, 0, 0, 1.0]])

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
