"""Grasps per second on a real mesh: set-of-cones labels against a Dex-Net-style baseline.

Object: pybullet's ``duck.obj`` (4 212 triangles). Grasps: two Hertz ball fingertips
(16 samples each, 8 cone edges) aimed at random points near the centre from opposite sides,
and parallel-jaw pads from random graspnetAPI rows. Measured in one run, ratios against:

- a Dex-Net-style Python baseline on the same grasps: contacts by vectorised ray casting
  (trimesh's numpy ray–triangle test), point contacts, the antipodal (Nguyen) test — what
  graspnetAPI's force-closure label does per μ;
- Dex-Net's own Ferrari–Canny code, ≈ 164 ms per grasp on this machine
  (``../shared/research/peers.md``, measured there; not re-run here).

Run: ``python benchmarks/bench_grasps.py [--grasps 2000]`` (release build: ``make bench``).
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import pybullet_data
import trimesh

import softgrasp_rs as sg

DEXNET_EPSILON_S = 0.164  # per grasp, peers.md


def aimed(centre: np.ndarray, direction: np.ndarray, distance: float) -> np.ndarray:
    z = -direction / np.linalg.norm(direction)
    a = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2] = x, np.cross(z, x), z
    pose[:3, 3] = centre - distance * z
    return pose


def ball_grasps(obj: sg.Object, n: int, rng: np.random.Generator) -> np.ndarray:
    out = np.zeros((n, 2, 4, 4))
    for b in range(n):
        d = rng.normal(size=3)
        c = obj.centre + rng.normal(scale=0.15, size=3)
        out[b, 0], out[b, 1] = aimed(c, d, 3.0), aimed(c, -d, 3.0)
    return out


def graspnet_rows(obj: sg.Object, n: int, rng: np.random.Generator) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    rows = np.zeros((n, 17))
    rows[:, 1] = 2.2 * obj.length  # open wide enough to start outside
    rows[:, 2], rows[:, 3] = 0.1, 0.1
    rows[:, 4:13] = Rotation.random(n, random_state=rng).as_matrix().reshape(n, 9)
    rows[:, 13:16] = obj.centre + rng.normal(scale=0.15, size=(n, 3))
    return rows


def ray_cast(tris: np.ndarray, normals: np.ndarray, origins: np.ndarray, dirs: np.ndarray):
    """First hits of rays on triangles, vectorised over all triangles (Möller–Trumbore):
    points and face normals, NaN where a ray misses."""
    v0, e1, e2 = tris[:, 0], tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]
    pts = np.full(origins.shape, np.nan)
    nrm = np.full(origins.shape, np.nan)
    for i, (o, d) in enumerate(zip(origins, dirs, strict=True)):
        p = np.cross(d, e2)
        det = np.einsum("ij,ij->i", e1, p)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / det
            s = o - v0
            u = np.einsum("ij,ij->i", s, p) * inv
            q = np.cross(s, e1)
            v = (q @ d) * inv
            t = np.einsum("ij,ij->i", e2, q) * inv
        ok = (np.abs(det) > 1e-12) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        if ok.any():
            k = np.flatnonzero(ok)[np.argmin(t[ok])]
            pts[i], nrm[i] = o + t[k] * d, normals[k]
    return pts, nrm


def baseline_antipodal(mesh: trimesh.Trimesh, poses: np.ndarray, mu: float) -> np.ndarray:
    """Dex-Net style: each fingertip's contact by a ray along its approach (numpy ray–triangle
    tests), point contacts, the antipodal test at friction μ."""
    tris = np.asarray(mesh.triangles)
    pts, nrm = ray_cast(
        tris,
        np.asarray(mesh.face_normals),
        poses[:, :, :3, 3].reshape(-1, 3),
        poses[:, :, :3, 2].reshape(-1, 3),
    )
    pts, nrm = pts.reshape(-1, 2, 3), -nrm.reshape(-1, 2, 3)  # normals into the object
    line = pts[:, 1] - pts[:, 0]
    line /= np.linalg.norm(line, axis=1, keepdims=True)
    half = np.arctan(mu)
    with np.errstate(invalid="ignore"):
        a1 = np.arccos(np.clip(np.sum(nrm[:, 0] * line, axis=1), -1, 1))
        a2 = np.arccos(np.clip(np.sum(-nrm[:, 1] * line, axis=1), -1, 1))
    return (a1 < half) & (a2 < half)


def rate(fn, n: int, reps: int = 3) -> float:
    best = np.inf
    for _ in range(reps):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return n / best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--grasps", type=int, default=2000)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), "duck.obj"), force="mesh")
    duck = sg.Object.from_trimesh(mesh)
    tip = sg.Fingertip.ball(0.1, "hertz")
    n = args.grasps
    balls = ball_grasps(duck, n, rng)
    rows = graspnet_rows(duck, n, rng)
    pads = sg.poses_from_graspnet(rows)
    pad = sg.graspnet_fingertip(height=0.1, depth=0.1, finger_width=0.05)
    mu, depth = 0.5, 0.03
    base = rate(lambda: baseline_antipodal(mesh, balls, mu), n)
    print(f"duck.obj: {duck.n_faces} faces; {n} grasps; 16 samples per patch, 8 cone edges")
    print("baseline (Dex-Net style: numpy ray casts, point contacts, antipodal test):")
    print(f"  {base:,.0f} grasps/s\n")
    print(f"{'job':<44} {'threads':>7} {'grasps/s':>10} {'× baseline':>11}")
    jobs = [
        (
            "balls, set of cones, force closure",
            lambda t: sg.evaluate_grasps(
                duck, tip, balls, depth, mu, max_points=16, epsilon=False, n_threads=t
            ),
        ),
        (
            "balls, set of cones, force closure + ε",
            lambda t: sg.evaluate_grasps(duck, tip, balls, depth, mu, max_points=16, n_threads=t),
        ),
        (
            "balls, set of cones, min μ (tol 1e-4)",
            lambda t: sg.min_friction(duck, tip, balls, depth, max_points=16, n_threads=t),
        ),
        (
            "balls, point contacts, force closure",
            lambda t: sg.evaluate_grasps(
                duck, tip, balls, depth, mu, model="point", epsilon=False, n_threads=t
            ),
        ),
        (
            "pads, set of cones, force closure",
            lambda t: sg.evaluate_grasps(
                duck, pad, pads, 0.01, mu, max_points=16, epsilon=False, n_threads=t
            ),
        ),
        (
            "pads, set of cones, force closure + ε",
            lambda t: sg.evaluate_grasps(duck, pad, pads, 0.01, mu, max_points=16, n_threads=t),
        ),
    ]
    eps_rate = 0.0
    for name, job in jobs:
        for t in (1, 2):
            r = rate(lambda job=job, t=t: job(t), n)
            if "ε" in name and name.startswith("balls") and t == 2:
                eps_rate = r
            print(f"{name:<44} {t:>7} {r:>10,.0f} {r / base:>10.1f}×")
    valid = sg.evaluate_grasps(duck, tip, balls, depth, mu, max_points=16).valid.mean()
    print(
        f"\nvalid ball grasps: {valid:.0%}; ε per grasp vs Dex-Net's ferrari_canny_L1 "
        f"(164 ms, peers.md): {DEXNET_EPSILON_S * eps_rate:,.0f}×"
    )


if __name__ == "__main__":
    main()
