"""Objects, fingertips, patches and grasps on any shape (the "bring your own object" issue).

Oracles are independent of the kernel: closed forms (spherical cap, cylinder patch), trimesh's
mesh volume and centre of mass, SciPy's HiGHS LP for force closure, and the antipodal test of
two soft-finger contacts (Nguyen) computed here from the contact geometry.
"""

from __future__ import annotations

import itertools
import math
import os

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial.transform import Rotation

import softgrasp_rs as sg

trimesh = pytest.importorskip("trimesh")
pybullet_data = pytest.importorskip("pybullet_data")
DATA = pybullet_data.getDataPath()


def approach(position, direction, roll: float = 0.0) -> np.ndarray:
    """A 4 × 4 pose at ``position`` whose +z axis is ``direction``."""
    z = np.asarray(direction, float)
    z = z / np.linalg.norm(z)
    a = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    c, s = math.cos(roll), math.sin(roll)
    x, y = c * x + s * y, -s * x + c * y
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = x, y, z, position
    return pose


def aimed(centre, direction, distance) -> np.ndarray:
    """A pose ``distance`` from ``centre`` along ``direction``, approaching the centre."""
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    return approach(np.asarray(centre) + distance * d, -d)


def load(name: str):
    return trimesh.load(os.path.join(DATA, name), force="mesh")


def cap_area(big_r: float, r: float, depth: float) -> float:
    d = big_r + r - depth
    cos_a = (big_r**2 + d**2 - r**2) / (2 * big_r * d)
    return 2 * math.pi * big_r**2 * (1 - cos_a)


def highs_force_closure(w: np.ndarray) -> bool:
    """Origin strictly inside conv(w): rank 6 and max t s.t. Σλw = 0, Σλ = 1, λ ≥ t has t > 0."""
    m = len(w)
    if np.linalg.matrix_rank(w, tol=1e-9) < w.shape[1]:
        return False
    c = np.zeros(m + 1)
    c[-1] = -1.0
    a_eq = np.zeros((w.shape[1] + 1, m + 1))
    a_eq[:-1, :m] = w.T
    a_eq[-1, :m] = 1.0
    b_eq = np.zeros(w.shape[1] + 1)
    b_eq[-1] = 1.0
    a_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    res = linprog(
        c,
        A_ub=a_ub,
        b_ub=np.zeros(m),
        A_eq=a_eq,
        b_eq=b_eq,
        bounds=[(0, None)] * m + [(None, None)],
        method="highs",
    )
    return bool(res.status == 0 and -res.fun > 1e-9)


# --- objects -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name", ["bunny.obj", "random_urdfs/000/000.obj", "random_urdfs/123/123.obj"]
)
def test_closed_meshes_get_trimeshs_volume_and_centre_of_mass(name):
    mesh = load(name)
    assert mesh.is_watertight
    obj = sg.Object.from_trimesh(mesh)
    assert obj.kind == "mesh" and obj.closed
    assert obj.volume == pytest.approx(mesh.volume, rel=1e-9)
    np.testing.assert_allclose(obj.centre, mesh.center_mass, atol=1e-9 * obj.length)
    assert obj.length == pytest.approx(np.linalg.norm(mesh.vertices - obj.centre, axis=1).max())


def test_an_open_mesh_needs_its_centre():
    mug = load("objects/mug.obj")  # a real mug, in metres, open at the top
    with pytest.raises(ValueError, match="centre="):
        sg.Object.from_trimesh(mug)
    obj = sg.Object.from_trimesh(mug, centre=mug.bounds.mean(axis=0))
    assert obj.volume is None and obj.closed is False


def test_primitives_have_closed_form_volumes():
    assert sg.Object.sphere(2.0).volume == pytest.approx(32 / 3 * math.pi)
    assert sg.Object.cylinder(1.0, 2.0).volume == pytest.approx(4 * math.pi)
    assert sg.Object.box([1, 2, 3]).volume == pytest.approx(48.0)
    assert sg.Object.capsule(1.0, 1.0).volume == pytest.approx(2 * math.pi + 4 / 3 * math.pi)
    cube = np.array([[x, y, z] for x in (0, 2) for y in (0, 2) for z in (0, 2)], float)
    hull = sg.Object.convex_hull(cube)
    assert hull.volume == pytest.approx(8.0) and np.allclose(hull.centre, 1.0)


# --- patches: mesh vs analytic ---------------------------------------------------------------


def test_ball_on_sphere_primitive_matches_the_cap_closed_form():
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    errors = []
    for n in (9, 33, 129, 513):
        p = sg.contact_patch(obj, tip, aimed([0, 0, 0], [0.3, -0.2, 1.0], 10.0), 0.2, max_points=n)
        errors.append(abs(p.area / cap_area(3.0, 1.0, 0.2) - 1))
        np.testing.assert_allclose(np.linalg.norm(p.points, axis=1), 3.0, atol=1e-9)
        np.testing.assert_allclose(p.normals, -p.points / 3.0, atol=1e-9)
    assert errors[-1] < 1e-3
    assert all(b < a for a, b in itertools.pairwise(errors)), errors


def test_mesh_sphere_patches_converge_to_the_analytic_cap():
    tip = sg.Fingertip.ball(1.0)
    pose = aimed([0, 0, 0], [0.3, -0.2, 1.0], 10.0)
    exact = cap_area(3.0, 1.0, 0.4)
    area_err, normal_err = [], []
    for k in (2, 3, 4, 5):
        ico = trimesh.creation.icosphere(subdivisions=k, radius=3.0)
        obj = sg.Object.from_trimesh(ico)
        p = sg.contact_patch(obj, tip, pose, 0.4, max_points=129)
        area_err.append(abs(p.area / exact - 1))
        radial = p.points / np.linalg.norm(p.points, axis=1, keepdims=True)
        normal_err.append(float(np.max(np.linalg.norm(p.normals + radial, axis=1))))
    assert area_err[-1] < 1e-2 and normal_err[-1] < 0.03
    assert area_err[-1] < area_err[0] / 4 and normal_err[-1] < normal_err[0] / 4, (
        area_err,
        normal_err,
    )


def test_mesh_cylinder_patch_converges_to_the_kernels_cylinder_patch():
    tip = sg.Fingertip.ball(1.0)
    theta = 0.55
    u = np.array([math.cos(theta), math.sin(theta), 0.0])
    exact = sg.thesis.contact_patch_cylinder(3.0, 1.0, theta, 0.3, 33, 17).area
    prim = sg.contact_patch(
        sg.Object.cylinder(3.0, 5.0), tip, aimed([0, 0, 0], u, 10), 0.3, max_points=513
    )
    assert prim.area == pytest.approx(exact, rel=2e-3)
    errs = []
    for sections in (64, 256, 1024):
        mesh = trimesh.creation.cylinder(radius=3.0, height=10.0, sections=sections)
        p = sg.contact_patch(
            sg.Object.from_trimesh(mesh), tip, aimed([0, 0, 0], u, 10), 0.3, max_points=513
        )
        errs.append(abs(p.area / exact - 1))
    assert errs[-1] < 3e-3 and errs[-1] < errs[0], errs


def test_patch_edges_lie_on_the_fingertip_and_weights_sum_to_one():
    obj = sg.Object.from_trimesh(load("bunny.obj"))
    for profile in ("uniform", "hertz", "winkler"):
        tip = sg.Fingertip.ball(0.1, profile)
        pose = aimed(obj.centre, [0.2, 0.3, 1.0], 3.0)
        p = sg.contact_patch(obj, tip, pose, 0.03, max_points=33)
        assert len(p) == 33 and p.weights.sum() == pytest.approx(1.0)
        centre = p.pose[:3, 3]
        edge = np.linalg.norm(p.points[-8:] - centre, axis=1)
        np.testing.assert_allclose(edge, 0.1, atol=1e-9)
        assert np.all(np.linalg.norm(p.points - centre, axis=1) <= 0.1 + 1e-9)
        np.testing.assert_allclose(np.linalg.norm(p.normals, axis=1), 1.0)
        # the pressed fingertip went `depth` past the first touch along its approach
        assert np.dot(p.contact_normal, pose[:3, 2]) > 0
        if profile == "hertz":  # consistent loads: the edge ring carries less than the next
            assert 0 < p.weights[-8:].sum() < p.weights[-16:-8].sum()


def test_box_pad_on_a_box_gives_the_overlap_rectangle():
    obj = sg.Object.box([2.0, 2.0, 2.0])
    pad = sg.Fingertip.box([0.5, 0.25, 0.2])
    p = sg.contact_patch(obj, pad, approach([0.3, 0.1, 5.0], [0, 0, -1]), 0.1, max_points=257)
    assert np.allclose(p.points[:, 2], 2.0) and np.allclose(p.normals, [0, 0, -1])
    # The flat face inside the pad: its 1 × 0.5 face; polar cells cover it to a few 1e-3.
    assert p.area == pytest.approx(1.0 * 0.5, rel=5e-3)
    # approach() puts the pad's x axis (half-extent 0.5) along the object's y.
    assert np.ptp(p.points[:, 1]) == pytest.approx(1.0, abs=1e-8)
    assert np.ptp(p.points[:, 0]) == pytest.approx(0.5, abs=1e-8)


# --- grasps -------------------------------------------------------------------------------


def _random_rigid(seed: int):
    rng = np.random.default_rng(seed)
    t = np.eye(4)
    t[:3, :3] = Rotation.random(random_state=rng).as_matrix()
    t[:3, 3] = rng.normal(size=3)
    return t


def test_answers_are_invariant_under_rigid_motions_and_units():
    mesh = load("random_urdfs/000/000.obj")
    obj = sg.Object.from_trimesh(mesh)
    tip = sg.Fingertip.ball(1.0, "hertz")
    dirs = [[1, 0, 0.2], [-0.5, 0.87, 0.1], [-0.5, -0.87, -0.1]]
    poses = np.array([aimed(obj.centre, d, 20.0) for d in dirs])
    ref_w = sg.grasp_wrenches(obj, tip, poses, 0.3, 0.5)
    ref = (sg.force_closure(ref_w), sg.epsilon_quality(ref_w))
    for seed in range(3):
        t = _random_rigid(seed)
        moved = mesh.copy().apply_transform(t)
        o2 = sg.Object.from_trimesh(moved)
        w = sg.grasp_wrenches(o2, tip, t @ poses, 0.3, 0.5)
        assert sg.force_closure(w) == ref[0]
        assert sg.epsilon_quality(w) == pytest.approx(ref[1], rel=1e-6, abs=1e-9)
        p1 = sg.contact_patch(obj, tip, poses[0], 0.3)
        p2 = sg.contact_patch(o2, tip, t @ poses[0], 0.3)
        assert p2.area == pytest.approx(p1.area, rel=1e-6)
        # parry's shape cast converges to ~1e-7 of the object's size
        np.testing.assert_allclose(p2.points, p1.points @ t[:3, :3].T + t[:3, 3], atol=1e-6)
    # Millimetres instead of centimetres: areas × 100, the answers unchanged.
    k = 10.0
    mm = sg.Object.from_mesh(mesh.vertices * k, mesh.faces)
    scaled = poses.copy()
    scaled[:, :3, 3] *= k
    w = sg.grasp_wrenches(mm, sg.Fingertip.ball(k, "hertz"), scaled, 0.3 * k, 0.5)
    assert sg.force_closure(w) == ref[0]
    assert sg.epsilon_quality(w) == pytest.approx(ref[1], rel=1e-6, abs=1e-9)


def _antipodal(p1, n1, p2, n2, half_angle: float) -> bool:
    """Nguyen: two soft-finger contacts are in force closure iff the line between them lies
    strictly inside both friction cones (half-angle ``half_angle``, normals into the object)."""
    d = (p2 - p1) / np.linalg.norm(p2 - p1)
    a1 = np.arccos(np.clip(n1 @ d, -1, 1))
    a2 = np.arccos(np.clip(-n2 @ d, -1, 1))
    return bool(a1 < half_angle and a2 < half_angle)


def test_two_finger_grasps_on_a_real_mesh_match_the_independent_tests():
    mesh = load("random_urdfs/000/000.obj")  # a procedurally generated object, ~6 × 8 × 2
    obj = sg.Object.from_trimesh(mesh)
    tip = sg.Fingertip.ball(0.5, "hertz")
    rng = np.random.default_rng(7)
    mu, edges = 0.4, 8
    # The 8-edge pyramid lies between the cones of half-angles atan(μ cos(π/8)) and atan(μ).
    inner, outer = math.atan(mu * math.cos(math.pi / edges)), math.atan(mu)
    n = decided = 0
    for _ in range(40):
        d = rng.normal(size=3)
        d[2] *= 0.3
        d /= np.linalg.norm(d)
        off = rng.normal(scale=0.8, size=3)
        poses = np.array([aimed(obj.centre + off, d, 30.0), aimed(obj.centre + off, -d, 30.0)])
        try:
            pts = [sg.contact_patch(obj, tip, p, 0.1) for p in poses]
        except ValueError:
            continue  # a fingertip that misses the object
        n += 1
        point = sg.grasp_wrenches(obj, tip, poses, 0.1, mu, model="point", edges=edges)
        assert not sg.force_closure(point)  # two point contacts never resist the spin
        assert not highs_force_closure(point)
        soft = sg.grasp_wrenches(obj, tip, poses, 0.1, mu, model="soft_finger", edges=edges)
        fc = sg.force_closure(soft)
        assert fc == highs_force_closure(soft)
        geo = (
            pts[0].contact_point,
            pts[0].contact_normal,
            pts[1].contact_point,
            pts[1].contact_normal,
        )
        if _antipodal(*geo, inner):
            assert fc
            decided += 1
        if not _antipodal(*geo, outer):
            assert not fc
            decided += 1
        soc = sg.grasp_wrenches(obj, tip, poses, 0.1, mu, model="set_of_cones", edges=edges)
        assert sg.force_closure(soc) == highs_force_closure(soc)
        if fc:
            assert sg.force_closure(soc)
    assert n >= 20 and decided >= n - 3


def test_point_closure_implies_patch_closure_with_three_fingers():
    obj = sg.Object.from_trimesh(load("bunny.obj"))
    tip = sg.Fingertip.ball(0.08, "hertz")
    rng = np.random.default_rng(3)
    checked = 0
    for _ in range(30):
        dirs = rng.normal(size=(3, 3))
        poses = np.array([aimed(obj.centre + rng.normal(scale=0.05, size=3), d, 5.0) for d in dirs])
        try:
            point = sg.grasp_wrenches(obj, tip, poses, 0.03, 0.5, model="point")
            soc = sg.grasp_wrenches(obj, tip, poses, 0.03, 0.5, model="set_of_cones")
        except ValueError:
            continue
        checked += 1
        assert sg.force_closure(point) == highs_force_closure(point)
        if sg.force_closure(point):
            assert sg.force_closure(soc)
            assert sg.epsilon_quality(soc) >= sg.epsilon_quality(point) - 1e-12
    assert checked >= 15


def test_squeeze_forces_of_an_antipodal_pinch():
    obj, tip = sg.Object.sphere(3.0), sg.Fingertip.ball(1.0)
    poses = np.array([aimed([0, 0, 0], [1, 0, 0], 10), aimed([0, 0, 0], [-1, 0, 0], 10)])
    # Point contacts: friction alone carries the weight: 2 fingers × N × μ = W.
    f = sg.squeeze_forces(obj, tip, poses, 0.2, 0.5, weight=2.0, model="point")
    assert f.total == pytest.approx(4.0, rel=1e-6)
    np.testing.assert_allclose(f.per_finger, 2.0, rtol=1e-6)
    # Patches wrap the sphere: their lower samples push up, so less squeeze is needed.
    g = sg.squeeze_forces(obj, tip, poses, 0.2, 0.5, weight=2.0)
    assert 0 < g.total < f.total
    # Linear in the weight; no friction → a pinch at the equator cannot hold it.
    assert sg.squeeze_forces(obj, tip, poses, 0.2, 0.5, weight=4.0).total == pytest.approx(
        2 * g.total, rel=1e-6
    )
    assert sg.squeeze_forces(obj, tip, poses, 0.2, 0.0, weight=2.0, model="point") is None


def test_the_docs_mesh_example_prints_the_kernels_numbers():
    import importlib.util

    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    spec = importlib.util.spec_from_file_location(
        "mesh_grasp", os.path.join(root, "examples", "mesh_grasp.py")
    )
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    # the example's text moved from the README to the docs' objects page (issue 19)
    with open(os.path.join(root, "docs", "objects.md"), encoding="utf-8") as f:
        readme = f.read()
    duck = sg.Object.from_trimesh(load("duck.obj"))
    tip = sg.Fingertip.ball(0.1, profile="hertz")
    poses = np.array(
        [
            sg.approach_pose(
                duck.centre, [-math.cos(a), -math.sin(a), 0.0], standoff=2.0, up=example.UP
            )
            for a in np.radians([0, 120, 240])
        ]
    )
    w = sg.grasp_wrenches(duck, tip, poses, 0.03, 0.5)
    point = sg.grasp_wrenches(duck, tip, poses, 0.03, 0.5, model="point")
    patch = sg.contact_patch(duck, tip, poses[0], 0.03)
    shown = [
        f"{duck.n_faces}, {duck.volume:.4f}, {duck.length:.4f}",
        f"{len(patch)} samples, area {patch.area:.5f}",
        f"({w.shape[0]}, 6)",
        f"({sg.force_closure(w)}, {sg.epsilon_quality(w):.4f}); "
        f"point contacts: {sg.epsilon_quality(point):.4f}",
        f"{sg.squeeze_forces(duck, tip, poses, 0.03, 0.5).total:.4f} N (point contacts: "
        f"{sg.squeeze_forces(duck, tip, poses, 0.03, 0.5, model='point').total:.4f} N)",
    ]
    for s in shown:
        assert s in readme, s


def test_capsule_fingertips_touch_along_their_side():
    # A capsule of zero length is a ball: the same patch.
    obj = sg.Object.from_trimesh(load("bunny.obj"))
    pose = aimed(obj.centre, [0.2, 0.3, 1.0], 3.0)
    ball = sg.contact_patch(obj, sg.Fingertip.ball(0.1), pose, 0.03)
    cap0 = sg.contact_patch(obj, sg.Fingertip.capsule(0.1, 0.0), pose, 0.03)
    # (parry's iterative shape cast for capsules vs the closed-form ball sweep: ~1e-6)
    np.testing.assert_allclose(cap0.points, ball.points, atol=1e-5)
    assert cap0.area == pytest.approx(ball.area, rel=1e-4)
    # A capsule across a cylinder's axis (its x axis along z) touches a longer strip than a
    # ball does; every sample is inside it and the edge ring on its surface.
    cyl = sg.Object.cylinder(3.0, 5.0)
    across = approach([10.0, 0, 0], [-1.0, 0, 0])
    assert abs(across[2, 0]) > 0.99 or abs(across[1, 0]) > 0.99
    cap = sg.Fingertip.capsule(0.5, 1.0)
    p = sg.contact_patch(cyl, cap, across, 0.2, max_points=129)
    b = sg.contact_patch(cyl, sg.Fingertip.ball(0.5), across, 0.2, max_points=129)
    assert p.area > 2 * b.area
    x_axis, centre = p.pose[:3, 0], p.pose[:3, 3]

    def dist(q):  # distance to the capsule's segment
        t = np.clip((q - centre) @ x_axis, -1.0, 1.0)
        return np.linalg.norm(q - centre - np.outer(t, x_axis), axis=1)

    assert np.all(dist(p.points) <= 0.5 + 1e-8)
    np.testing.assert_allclose(np.sort(dist(p.points))[-8:], 0.5, atol=1e-6)
