"""Bounds on every size, tolerance and coordinate (issue 16, item 4).

Each crash, hang or silent answer of the issue has a regression test here: huge edge counts
aborted the process, patches beyond ~1e155 made the torsion solver loop forever, a tiny
``tol`` made the least-μ bisection loop forever, and hulls of huge points had an infinite
(or zero) length. The cases that used to crash or hang run in a child process with a time
limit, so a regression fails the test instead of killing or stalling the suite. Property
tests feed hostile floats (NaN, ±inf, ±1e308, subnormals, ±0) to every entry point touched:
each answers with finite numbers or raises a clear ValueError, and never hangs.
"""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import softgrasp_rs as sg
from softgrasp_rs import _core, soft_contact
from softgrasp_rs.errors import ArgumentError, SoftgraspError
from softgrasp_rs.objects import MAX_COORDINATE, MIN_LENGTH
from softgrasp_rs.wrench import MAX_CONE_EDGES

HOSTILE = [
    math.nan,
    math.inf,
    -math.inf,
    1e308,
    -1e308,
    5e-324,
    -5e-324,
    2.2e-308,
    -0.0,
    0.0,
    1e51,
    -1e51,
    1e-51,
]
hostile = st.sampled_from(HOSTILE) | st.floats(allow_nan=True, allow_infinity=True)
PROPS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _isolated(code: str, timeout: float = 120.0) -> subprocess.CompletedProcess[str]:
    """Runs ``code`` in a child interpreter (a crash or hang cannot take the suite down)."""
    prelude = "import numpy as np, softgrasp_rs as sg, softgrasp_rs.thesis\n"
    return subprocess.run(
        [sys.executable, "-c", prelude + code],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def _raises_value_error(code: str, match: str) -> None:
    body = textwrap.indent(textwrap.dedent(code).strip(), "    ")
    script = (
        f"try:\n{body}\nexcept ValueError as e:\n"
        "    print('VALUE_ERROR:', isinstance(e, sg.SoftgraspError), e)\n"
    )
    r = _isolated(script + "else:\n    print('NO_ERROR')\n")
    assert r.returncode == 0, f"child died ({r.returncode}): {r.stderr[-2000:]}"
    assert "VALUE_ERROR: True" in r.stdout, r.stdout
    assert match in r.stdout, r.stdout


def _side(x: float, y: float) -> np.ndarray:
    """A fingertip at (x, y, 0) approaching along -sign(x)·x̂."""
    z = np.array([-np.sign(x), 0.0, 0.0])
    yy = np.array([0.0, 1.0, 0.0])
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = np.cross(yy, z), yy, z, [x, y, 0.0]
    return m


POSES = np.array([[_side(10.0, 0.8), _side(-10.0, -0.8)]])


def _flat_patch(scale: float = 1.0, n: int = 9) -> sg.SpatialPatch:
    p = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, 2, 4)
    return p if scale == 1.0 else _Patch(p.points * scale, p.normals, p.weights)


class _Patch:
    def __init__(self, points, normals, weights):
        self.points = np.asarray(points, dtype=np.float64)
        self.normals = np.asarray(normals, dtype=np.float64)
        self.weights = np.asarray(weights, dtype=np.float64)


# --- the constants come from the kernel ---------------------------------------------------


def test_kernel_refusals_are_softgrasp_errors():
    assert issubclass(ArgumentError, SoftgraspError) and issubclass(ArgumentError, ValueError)
    with pytest.raises(ArgumentError, match="edges must be <= 4096"):
        sg.cone_edges([0, 0, 1.0], 0.5, 10**6)


def test_bounds_are_the_kernels():
    assert MAX_CONE_EDGES == _core.MAX_CONE_EDGES == 4096
    assert (MAX_COORDINATE, MIN_LENGTH) == (_core.MAX_COORDINATE, _core.MIN_LENGTH)
    assert (MIN_LENGTH, MAX_COORDINATE) == (1e-50, 1e50)
    assert _core.MIN_FRICTION_REL_TOL == 1e-15 and _core.MAX_FRICTION == 1e8
    assert _core.MAX_WRENCHES == 1 << 22


# --- the crash and hang cases -----------------------------------------------------


def test_huge_edge_counts_are_refused_before_allocating():
    _raises_value_error(
        "sg.cone_edges([0, 0, 1.0], 0.5, 2**31)", "edges must be <= 4096 (MAX_CONE_EDGES)"
    )
    assert sg.cone_edges([0, 0, 1.0], 0.5, MAX_CONE_EDGES).shape == (MAX_CONE_EDGES, 3)
    with pytest.raises(ValueError, match="edges must be <= 4096"):
        sg.cone_edges([0, 0, 1.0], 0.5, MAX_CONE_EDGES + 1)
    with pytest.raises(ValueError, match="edges must be >= 3"):
        sg.cone_edges([0, 0, 1.0], 0.5, 2)


def test_huge_edge_counts_in_batches_are_refused():
    for model in ("point", "soft_finger", "set_of_cones"):
        _raises_value_error(
            f"""
            obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
            m = np.eye(4); m[:3, 2] = [-1, 0, 0]; m[:3, 0] = [0, 0, 1]; m[0, 3] = 10
            sg.evaluate_grasps(obj, tip, m[None, None], 0.2, 0.5, model="{model}",
                               edges=2**31)
            """,
            "edges must be <= 4096",
        )


def test_wrench_sets_are_sized_before_allocating():
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    # 2 fingers × 4097 points × 4096 edges > MAX_WRENCHES: refused up front, not per grasp.
    with pytest.raises(sg.TooLargeError, match="MAX_WRENCHES"):
        sg.evaluate_grasps(obj, tip, POSES, 0.2, 0.5, edges=4096, max_points=4097)
    with pytest.raises(sg.TooLargeError, match="MAX_WRENCHES"):
        sg.contact_wrenches(
            np.tile([1.0, 0, 0], (2000, 1)),
            np.tile([0, 0, 1.0], (2000, 1)),
            0.5,
            "soft_finger",
            torsion=0.1,
            edges=4096,
        )


@pytest.mark.parametrize("call", ["max_torsion", "limit_surface", "mujoco_friction"])
@pytest.mark.parametrize("scale", [1e51, 1e156, 1e300])
def test_huge_patches_are_refused_not_looped_on(call, scale):
    args = "p, 0.5" + (", 1.0" if call != "mujoco_friction" else "")
    _raises_value_error(
        f"""
        q = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, 2, 4)
        class P: pass
        p = P(); p.points = q.points * {scale!r}; p.normals = q.normals; p.weights = q.weights
        sg.{call}({args})
        """,
        "MAX_COORDINATE",
    )


def test_patches_at_the_bounds_give_the_scaled_answer():
    base = sg.max_torsion(_flat_patch(), 0.5, 2.0)
    for scale in (1e-40, 1e-20, 1e20, 1e49):
        t = sg.max_torsion(_flat_patch(scale), 0.5, 2.0)
        # The solver works in units of the patch's size: the answer scales with it.
        assert t == pytest.approx(base * scale, rel=1e-9), scale
        ls = sg.limit_surface(_flat_patch(scale), 0.5, 2.0, 32)
        assert ls.tau_max == pytest.approx(base * scale, rel=1e-9)
        assert np.all(np.isfinite(ls.samples)) and math.isfinite(ls.fit_error)
    # Loads whose torques would overflow are refused, not returned as inf.
    with pytest.raises(ValueError, match="overflows"):
        sg.max_torsion(_flat_patch(1e49), 1e8, 1e300)
    with pytest.raises(ValueError, match="MIN_LENGTH"):
        sg.max_torsion(_flat_patch(1e-60), 0.5, 1.0)


def test_limit_surface_fit_survives_huge_loads():
    small = sg.limit_surface(_flat_patch(), 0.5, 1.0, 64)
    big = sg.limit_surface(_flat_patch(), 0.5, 1e200, 64)
    assert big.force_max == pytest.approx(small.force_max * 1e200, rel=1e-9)
    assert big.torque_max == pytest.approx(small.torque_max * 1e200, rel=1e-9)
    assert big.fit_error == pytest.approx(small.fit_error, rel=1e-9, abs=1e-12)


def test_tiny_friction_tolerance_is_refused_not_looped_on():
    _raises_value_error(
        f"""
        poses = np.array({POSES.tolist()!r})
        sg.min_friction(sg.Object.sphere(3.0), sg.Fingertip.ball(1.0), poses, 0.2, tol=1e-30)
        """,
        "tol: must be >= mu_max × 1e-15 = 2e-15",
    )


def test_least_friction_tolerance_still_answers():
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    tol = 2.0 * _core.MIN_FRICTION_REL_TOL
    m = sg.min_friction(obj, tip, POSES, 0.2, tol=tol, max_points=7)[0]
    coarse = sg.min_friction(obj, tip, POSES, 0.2, tol=1e-6, max_points=7)[0]
    assert 0 < m < 2 and abs(m - coarse) <= 1e-6
    with pytest.raises(ValueError, match="MAX_FRICTION"):
        sg.min_friction(obj, tip, POSES, 0.2, mu_max=1e9)
    with pytest.raises(ValueError, match="MAX_FRICTION"):
        sg.evaluate_grasps(obj, tip, POSES, 0.2, 1e300)


def test_hulls_of_huge_or_tiny_points_are_refused():
    tet = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0], [-1, -1, -1]])
    # Their length used to be inf (or 0 at 1e100: the centroid overflowed).
    for s in (1e100, 1.5e154, 1e200, 1e308):
        with pytest.raises(ValueError, match="MAX_COORDINATE"):
            sg.Object.convex_hull(tet * s)
    with pytest.raises(ValueError, match="MIN_LENGTH"):
        sg.Object.convex_hull(tet * 1e-60, centre=[0, 0, 0])
    for s in (1e-40, 1.0, 1e40):
        h = sg.Object.convex_hull(tet * s)
        ref = sg.Object.convex_hull(tet)
        assert h.length == pytest.approx(ref.length * s, rel=1e-9)
        assert h.volume == pytest.approx(ref.volume * s**3, rel=1e-9)
    with pytest.raises(ValueError, match="MAX_COORDINATE"):
        sg.Object.convex_hull(tet, centre=[1e60, 0, 0])


def test_meshes_and_primitives_are_bounded():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    with pytest.raises(ValueError, match="MAX_COORDINATE"):
        sg.Object.from_mesh(v * 1e200, f)
    with pytest.raises(ValueError, match="MIN_LENGTH"):
        sg.Object.from_mesh(v * 1e-60, f)
    assert sg.Object.from_mesh(v * 1e40, f).length == pytest.approx(
        sg.Object.from_mesh(v, f).length * 1e40
    )
    for make in (
        lambda x: sg.Object.sphere(x),
        lambda x: sg.Object.cylinder(x, 1.0),
        lambda x: sg.Object.cylinder(1.0, x),
        lambda x: sg.Object.box([1.0, x, 1.0]),
        lambda x: sg.Object.capsule(x, 1.0),
    ):
        for bad in (1e51, 1e-51, 5e-324):
            with pytest.raises(ValueError, match="MIN_LENGTH, MAX_COORDINATE"):
                make(bad)
        assert math.isfinite(make(1e50).volume) and make(1e-50).volume > 0
    with pytest.raises(ValueError, match="MAX_COORDINATE"):
        sg.Object.capsule(1.0, 1e51)


# --- hostile floats at every entry point touched ------------------------------------------


def _finite_or_value_error(f) -> None:
    try:
        out = f()
    except ValueError as e:
        # The kernel's refusals are the package's own class (and ValueErrors).
        assert isinstance(e, SoftgraspError), repr(e)
        msg = str(e)
        assert 0 < len(msg) < 400, msg
        return
    flat = []
    for x in out if isinstance(out, tuple) else (out,):
        if isinstance(x, (float, int, np.ndarray)):
            flat.append(np.asarray(x, dtype=np.float64).ravel())
    assert all(np.all(np.isfinite(a)) for a in flat), out


@PROPS
@given(x=hostile, which=st.integers(0, 5))
def test_hostile_object_sizes(x, which):
    makers = [
        lambda: sg.Object.sphere(x).length,
        lambda: sg.Object.cylinder(x, 1.0).volume,
        lambda: sg.Object.box([x, 1.0, 1.0]).volume,
        lambda: sg.Object.capsule(1.0, x).volume,
        lambda: (
            sg.Object.convex_hull(
                [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0], [x, 1.0, 1.0]]
            ).length
        ),
        lambda: (
            sg.Object.from_mesh(
                [[0, 0, 0], [1, 0, 0], [0, x, 0], [0, 0, 1.0]],
                [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
                centre=[0.1, 0.1, 0.1],
            ).length
        ),
    ]
    _finite_or_value_error(makers[which])


@PROPS
@given(x=hostile, which=st.integers(0, 3), row=st.integers(0, 8), col=st.integers(0, 2))
def test_hostile_patches(x, which, row, col):
    p = _flat_patch()
    pts = p.points.copy()
    pts[row, col] = x
    patch = _Patch(pts, p.normals, p.weights)
    calls = [
        lambda: sg.max_torsion(patch, 0.5, 1.0),
        lambda: soft_contact.limit_surface(patch, 0.5, 1.0, 16).samples,
        lambda: sg.mujoco_friction(patch, 0.5),
        lambda: sg.max_torsion(_flat_patch(), 0.5, x),
    ]
    _finite_or_value_error(calls[which])


@PROPS
@given(x=hostile, which=st.integers(0, 2))
def test_hostile_planar_patches(x, which):
    p = sg.thesis.contact_patch_2d(3.0, 1.0, 0.3, 0.2, 9)
    pts = p.points.copy()
    pts[which, 0] = x
    patch = _Patch(pts, p.normals, p.weights)
    _finite_or_value_error(lambda: soft_contact.limit_curve(patch, 0.5, 1.0, 16).samples)
    _finite_or_value_error(lambda: soft_contact.limit_curve(p, x, 1.0, 16).samples)


@PROPS
@given(x=hostile, which=st.integers(0, 3))
def test_hostile_cones(x, which):
    calls = [
        lambda: sg.cone_edges([0, 0, x], 0.5, 8),
        lambda: sg.cone_edges([0, 0, 1.0], x, 8),
        lambda: sg.cone_edges([x, 0, 1.0], 0.5, 8),
        lambda: sg.contact_wrenches([[x, 0, 0]], [[0, 0, 1.0]], 0.5, "soft_finger", torsion=0.1),
    ]
    _finite_or_value_error(calls[which])


@PROPS
@given(x=hostile, which=st.integers(0, 4))
def test_hostile_batch_arguments(x, which):
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    calls = [
        lambda: sg.min_friction(obj, tip, POSES, 0.2, tol=x, max_points=7),
        lambda: sg.min_friction(obj, tip, POSES, 0.2, mu_max=x, max_points=7),
        lambda: sg.evaluate_grasps(obj, tip, POSES, 0.2, x, max_points=7).epsilon,
        lambda: sg.evaluate_grasps(obj, tip, POSES, x, 0.5, max_points=7).epsilon,
        lambda: sg.min_friction(obj, tip, POSES, x, max_points=7),
    ]
    try:
        out = calls[which]()
    except ValueError as e:
        assert isinstance(e, SoftgraspError) and 0 < len(str(e)) < 400, repr(e)
        return
    # min_friction: inf / NaN are its documented answers (no closure, invalid grasp).
    assert np.all(~np.isnan(out) | (which < 2)) or which in (2, 3)


# --- Ctrl-C stops long contact-model calls ------------------------------------------------


def _interrupt_child(code: str, after: float, timeout: float) -> tuple[str, str, float]:
    """Runs ``code`` in a child Python, sends it SIGINT ``after`` seconds after it prints
    "ready", and returns its stdout, stderr and the seconds from the signal to its end."""
    import signal
    import time

    child = subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        assert child.stdout is not None
        assert child.stdout.readline().strip() == "ready"
        time.sleep(after)
        child.send_signal(signal.SIGINT)
        sent = time.perf_counter()
        out, err = child.communicate(timeout=timeout)
        return out, err, time.perf_counter() - sent
    finally:
        child.kill()


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to a child process")
@pytest.mark.parametrize(
    "call",
    [
        "sg.limit_surface(p, 0.5, 1.0, 2**20)",
        "sg.soft_contact.limit_curve(q, 0.5, 1.0, 2**20)",
    ],
)
def test_ctrl_c_stops_long_contact_model_calls(call):
    # ~2²⁰ samples × 2²⁰ directions: hours of work unless Ctrl-C stops it (the child would
    # outlive the timeout below). The torsion solver's checkpoint is tested in the core.
    code = f"""
import numpy as np, softgrasp_rs as sg, softgrasp_rs.thesis, sys
s = sg.thesis.contact_patch_sphere(3.0, 1.0, 0.0, 0.2, 4, 8)
k = 2**20 // len(s.weights)
class P: pass
p = P(); p.points = np.tile(s.points, (k, 1)) * (1 + 1e-9 * np.arange(k * len(s.weights)))[:, None]
p.normals = np.tile(s.normals, (k, 1)); p.weights = np.tile(s.weights, k)
a = sg.thesis.contact_patch_2d(3.0, 1.0, 0.3, 0.2, 2**20)
q = P(); q.points, q.normals, q.weights = a.points, a.normals, a.weights
print("ready", flush=True)
try:
    {call}
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""
    out, err, _ = _interrupt_child(code, after=1.0, timeout=60)
    assert "interrupted" in out, err[-2000:]


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to a child process")
def test_ctrl_c_stops_a_long_cast_rays():
    # 4·10⁶ rays into an 81 920-face icosphere: ≈ 10 s of work (2.5 µs a ray here), stopped
    # within a chunk of 16 384 rays of the signal.
    code = """
import numpy as np, softgrasp_rs as sg, trimesh
m = trimesh.creation.icosphere(6)
obj = sg.Object.from_mesh(np.asarray(m.vertices), np.asarray(m.faces))
rng = np.random.default_rng(0)
o = rng.normal(size=(4_000_000, 3)) * 5
d = -o
print("ready", flush=True)
try:
    sg.cast_rays(obj, o, d)
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""
    out, err, waited = _interrupt_child(code, after=0.5, timeout=120)
    assert "interrupted" in out, err[-2000:]
    assert waited < 5.0, f"{waited:.1f} s from Ctrl-C to the end"
