"""Patches and labels you can trust on meshes: a patch at every touch, one answer in every frame.

Placements are aimed where the code breaks: through mesh vertices and edge midpoints along
their normals (so the first touch lands exactly on an edge or vertex), plus random directions.
Oracles are the geometry itself (the patch is inside the pressed fingertip, its weights a
partition of unity) and the same question asked in another frame or unit.
"""

from __future__ import annotations

import math
import os
import zlib

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import softgrasp_rs as sg

trimesh = pytest.importorskip("trimesh")
pybullet_data = pytest.importorskip("pybullet_data")
DATA = pybullet_data.getDataPath()


def frame(z: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A random rotation whose third column is ``z``."""
    z = z / np.linalg.norm(z)
    a = rng.normal(size=3)
    x = a - z * (a @ z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def pose_at(origin: np.ndarray, rot: np.ndarray) -> np.ndarray:
    p = np.eye(4)
    p[:3, :3], p[:3, 3] = rot, origin
    return p


def feature_poses(mesh, n: int, rng: np.random.Generator, distance: float) -> np.ndarray:
    """Poses approaching mesh vertices and edge midpoints along their outward normals (the
    first touch lands on the feature), and random directions at the centre."""
    out = []
    verts, vnorm = mesh.vertices, mesh.vertex_normals
    edges = mesh.edges_unique
    emid = verts[edges].mean(axis=1)
    fa = mesh.face_adjacency
    # Edge normals: the mean of the two faces' normals.
    enorm = np.zeros_like(emid)
    if len(fa):
        adj_edges = mesh.face_adjacency_edges
        key = {tuple(sorted(e)): i for i, e in enumerate(edges)}
        for (f1, f2), e in zip(fa, adj_edges, strict=True):
            enorm[key[tuple(sorted(e))]] = mesh.face_normals[f1] + mesh.face_normals[f2]
    for k in range(n):
        kind = k % 3
        if kind == 0:
            i = rng.integers(len(verts))
            p, d = verts[i], vnorm[i]
        elif kind == 1:
            i = rng.integers(len(emid))
            p, d = emid[i], enorm[i]
            if np.linalg.norm(d) == 0:
                d = p - mesh.centroid
        else:
            d = rng.normal(size=3)
            p = mesh.centroid + rng.normal(scale=0.05, size=3) * mesh.scale
        d = d / np.linalg.norm(d)
        far = distance if kind < 2 else 2.0 * distance
        out.append(pose_at(p + far * d, frame(-d, rng)))
    return np.array(out)


def inside_margin(tip_kind: str, dims: tuple[float, ...], q: np.ndarray) -> np.ndarray:
    """Signed distance (negative inside) of points ``q`` (fingertip frame) to the fingertip."""
    if tip_kind == "ball":
        return np.linalg.norm(q, axis=1) - dims[0]
    if tip_kind == "capsule":
        r, h = dims
        axis = np.column_stack([np.clip(q[:, 0], -h, h), np.zeros(len(q)), np.zeros(len(q))])
        return np.linalg.norm(q - axis, axis=1) - r
    half = np.asarray(dims)
    outside = np.abs(q) - half
    return np.maximum(outside.max(axis=1), -np.inf)


TIPS = {
    "ball": ((1.0,), lambda: sg.Fingertip.ball(1.0)),
    "capsule": ((0.5, 1.0), lambda: sg.Fingertip.capsule(0.5, 1.0)),
    "box": ((0.8, 0.5, 0.5), lambda: sg.Fingertip.box([0.8, 0.5, 0.5])),
}
CONVEX = {
    "ico80": lambda: trimesh.creation.icosphere(1, 3.0),
    "ico5120": lambda: trimesh.creation.icosphere(4, 3.0),
    "box": lambda: trimesh.creation.box([4.0, 3.0, 2.0]),
    "cylinder": lambda: trimesh.creation.cylinder(2.0, 5.0, sections=32),
}


def check_patch(p, tip_kind: str, dims: tuple[float, ...], size: float) -> None:
    w = np.asarray(p.weights)
    assert p.area > 0 and np.isfinite(p.area)
    assert np.all(w >= 0) and abs(w.sum() - 1) < 1e-12
    pose = np.asarray(p.pose)
    q = (np.asarray(p.points) - pose[:3, 3]) @ pose[:3, :3]
    assert inside_margin(tip_kind, dims, q).max() <= 1e-11 * size


@pytest.mark.parametrize("mesh_name", sorted(CONVEX))
@pytest.mark.parametrize("tip_name", sorted(TIPS))
def test_every_touch_on_a_convex_mesh_has_a_patch(mesh_name, tip_name):
    mesh = CONVEX[mesh_name]()
    obj = sg.Object.from_trimesh(mesh)
    dims, make = TIPS[tip_name]
    tip = make()
    rng = np.random.default_rng(zlib.crc32(f"{mesh_name}-{tip_name}".encode()))
    poses = feature_poses(mesh, 240, rng, distance=2.0 * obj.length)
    depth = 0.2 * tip.thickness / 2
    for pose in poses:
        try:
            p = sg.contact_patch(obj, tip, pose, depth, max_points=16)
        except ValueError as e:
            # Only a fingertip that never reaches the object may fail.
            assert "misses" in str(e), str(e)
            continue
        check_patch(p, tip_name, dims, tip.thickness)


def octahedron():
    v = 3.0 * np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1.0]])
    faces = []
    for sx in (0, 1):
        for sy in (2, 3):
            for sz in (4, 5):
                a, b, c = v[sx], v[sy], v[sz]
                outward = np.cross(b - a, c - a) @ (a + b + c) > 0
                faces.append([sx, sy, sz] if outward else [sx, sz, sy])
    return v, np.array(faces)


ISSUE_POSE = np.array(
    [
        [0.19611613513818404, 0.6052275326688024, -0.7715167498104595, 7.715167498104595],
        [-0.9805806756909201, 0.12104550653376049, -0.1543033499620919, 1.5430334996209192],
        [0.0, 0.786795792469443, 0.6172133998483676, -6.172133998483677],
        [0, 0, 0, 1],
    ]
)


@pytest.mark.parametrize("shift", [0.0, 1e-15, -1e-15, 1e-12])
def test_the_octahedron_vertex_touch_of_the_issue_has_a_patch(shift):
    v, f = octahedron()
    obj = sg.Object.from_mesh(v, f)
    pose = ISSUE_POSE.copy()
    pose[:3, 3] += shift
    p = sg.contact_patch(obj, sg.Fingertip.ball(1.0), pose, 0.2)
    check_patch(p, "ball", (1.0,), 2.0)


def test_a_nearly_rigid_pose_keeps_the_patch_inside_the_ball():
    """A rotation 5e-7 off orthonormal is accepted (within the rigidity tolerance) and
    re-orthonormalised: the patch stays inside the ball to round-off."""
    obj = sg.Object.from_trimesh(trimesh.creation.icosphere(3, 3.0))
    rng = np.random.default_rng(5)
    for _ in range(20):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        pose = pose_at(5.0 * d, frame(-d, rng))
        pose[:3, :3] += rng.uniform(-2.5e-7, 2.5e-7, size=(3, 3))
        p = sg.contact_patch(obj, sg.Fingertip.ball(1.0), pose, 0.2)
        check_patch(p, "ball", (1.0,), 2.0)
        r = np.asarray(p.pose)[:3, :3]
        assert np.abs(r.T @ r - np.eye(3)).max() < 1e-14


@pytest.mark.parametrize("profile", ["uniform", "hertz", "winkler"])
@pytest.mark.parametrize("max_points", [1, 2, 3])
def test_a_centre_only_patch_has_unit_weight_and_its_area(profile, max_points):
    obj = sg.Object.sphere(3.0)
    tip = sg.Fingertip.ball(1.0, profile)
    pose = pose_at(np.array([0, 0, 6.0]), np.diag([1.0, -1.0, -1.0]))
    fine = sg.contact_patch(obj, tip, pose, 0.2, max_points=400)
    p = sg.contact_patch(obj, tip, pose, 0.2, max_points=max_points)
    assert np.asarray(p.weights).tolist() == [1.0]
    # (the one-ring estimate of the area, on 8 sectors)
    assert p.area == pytest.approx(fine.area, rel=5e-3)
    assert np.allclose(p.points[0], fine.points[0])


@pytest.mark.parametrize("depth", [1e-10, 1e-13])
def test_a_depth_below_the_patch_resolution_is_refused(depth):
    obj = sg.Object.sphere(3.0)
    pose = pose_at(np.array([0, 0, 6.0]), np.diag([1.0, -1.0, -1.0]))
    with pytest.raises(sg.SoftgraspError, match="resolution"):
        sg.contact_patch(obj, sg.Fingertip.ball(1.0), pose, depth)


def test_shallow_depths_above_the_resolution_give_the_cap():
    """Down to 1e-8 of the fingertip, the patch is the spherical cap, not a zero-area
    answer."""
    big = 1e3
    obj = sg.Object.sphere(big)
    pose = pose_at(np.array([0, 0, big + 3.0]), np.diag([1.0, -1.0, -1.0]))
    for depth in [1e-8, 1e-6, 1e-3]:
        p = sg.contact_patch(obj, sg.Fingertip.ball(1.0), pose, depth, max_points=100)
        # 2πR²(1 − cos α) with 1 − cos α = (r² − (d − R)²)/(2Rd), d − R = r − δ: stable.
        cap = math.pi * big * (2 * depth - depth**2) / (big + 1.0 - depth)
        assert p.area == pytest.approx(cap, rel=1e-4), depth


@pytest.mark.parametrize("mesh", [False, True])
def test_a_pad_pressed_on_a_box_edge_gets_the_strip_or_an_error(mesh):
    """A flat pad pressed onto a box's edge, pad face parallel to it: the surface inside the
    pad is two strips along the edge, never identical samples with zero area."""
    box = (
        sg.Object.from_trimesh(trimesh.creation.box([2.0, 2.0, 2.0]))
        if mesh
        else sg.Object.box([1.0, 1.0, 1.0])
    )
    tip = sg.Fingertip.box([0.5, 0.5, 0.25])
    d = np.array([1.0, 0.0, 1.0]) / math.sqrt(2)
    rot = np.column_stack([np.array([0, 1.0, 0]), np.cross(-d, [0, 1.0, 0]), -d])
    pose = pose_at(np.array([1.0, 0.0, 1.0]) + 2.0 * d, rot)
    p = sg.contact_patch(box, tip, pose, 0.1, max_points=33)
    pts = np.asarray(p.points)
    assert p.area > 0
    assert np.ptp(pts, axis=0).max() > 0.1
    # Both faces of the edge are in the patch.
    normals = np.asarray(p.normals)
    assert (normals[:, 0] < -0.9).any() and (normals[:, 2] < -0.9).any()


def rigid(rng: np.random.Generator, scale: float) -> tuple[np.ndarray, float]:
    t = np.eye(4)
    t[:3, :3] = Rotation.random(random_state=rng).as_matrix()
    t[:3, 3] = rng.normal(size=3) * 0.1
    return t, scale


def opposed_poses(obj, n: int, rng: np.random.Generator) -> np.ndarray:
    """Two fingers on a random line near the centre, approaching from opposite sides."""
    c, length = np.asarray(obj.centre), obj.length
    out = np.zeros((n, 2, 4, 4))
    for i in range(n):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        c0 = c + rng.normal(scale=0.15 * length, size=3)
        out[i, 0] = pose_at(c0 + 2.5 * length * d, frame(-d, rng))
        out[i, 1] = pose_at(c0 - 2.5 * length * d, frame(d, rng))
    return out


def frame_case(name: str):
    """The frame and unit tests' case on mesh ``name``: vertices, faces, the object, the random
    generator (after drawing), 2 500 poses (antipodal candidates whose first touches are inside
    faces, and random opposed ones on edges and vertices) and the fingertip radius."""
    mesh = trimesh.load(os.path.join(DATA, name), force="mesh")
    v, f = np.asarray(mesh.vertices, float), np.asarray(mesh.faces)
    obj = sg.Object.from_mesh(v, f)
    rng = np.random.default_rng(11)
    poses = np.concatenate(
        [sg.sample_antipodal(obj, 1250, seed=2), opposed_poses(obj, 1250, rng)], axis=0
    )
    return v, f, obj, rng, poses, 0.06 * obj.length


@pytest.mark.parametrize(
    ("name", "model"),
    [(n, m) for n in ("duck.obj", "bunny.obj") for m in ("point", "soft_finger", "set_of_cones")]
    + [("duck.obj", "elastic_patch"), ("bunny.obj", "elastic_patch")],
)
def test_labels_are_the_same_in_every_frame_and_unit(name, model):
    """Force closure identical and ε to 1e-9 relative under a rigid motion and a unit change
    (×1000, metres → millimetres) of object and poses, over 2 500 grasps per mesh: antipodal
    candidates (first touches inside faces) and random opposed ones (on edges and vertices)."""
    v, f, obj, rng, poses, r = frame_case(name)
    base = sg.evaluate_grasps(
        obj, sg.Fingertip.ball(r), poses, 0.3 * r, 0.5, model=model, max_points=16
    )
    assert base.valid.mean() > 0.9
    for scale in (1.0, 1000.0):
        t, s = rigid(rng, scale)
        obj2 = sg.Object.from_mesh((v @ t[:3, :3].T + t[:3, 3]) * s, f)
        p2 = np.einsum("ij,bfjk->bfik", t, poses)
        p2[..., :3, 3] *= s
        lab = sg.evaluate_grasps(
            obj2, sg.Fingertip.ball(r * s), p2, 0.3 * r * s, 0.5, model=model, max_points=16
        )
        np.testing.assert_array_equal(lab.valid, base.valid)
        np.testing.assert_array_equal(lab.force_closure, base.force_closure)
        ok = base.valid
        np.testing.assert_allclose(lab.epsilon[ok], base.epsilon[ok], rtol=1e-9, atol=1e-300)


@pytest.mark.parametrize("name", ["duck.obj", "bunny.obj"])
def test_elastic_patch_closure_is_the_same_in_every_frame_and_unit(name):
    v, f, obj, rng, poses, r = frame_case(name)
    kw = {"model": "elastic_patch", "max_points": 16, "epsilon": False}
    base = sg.evaluate_grasps(obj, sg.Fingertip.ball(r), poses, 0.3 * r, 0.5, **kw)
    for scale in (1.0, 1000.0):
        t, s = rigid(rng, scale)
        obj2 = sg.Object.from_mesh((v @ t[:3, :3].T + t[:3, 3]) * s, f)
        p2 = np.einsum("ij,bfjk->bfik", t, poses)
        p2[..., :3, 3] *= s
        lab = sg.evaluate_grasps(obj2, sg.Fingertip.ball(r * s), p2, 0.3 * r * s, 0.5, **kw)
        np.testing.assert_array_equal(lab.valid, base.valid)
        np.testing.assert_array_equal(lab.force_closure, base.force_closure)
