"""Grasps per second: set-of-cones labels on three objects against a Dex-Net-style baseline.

Objects: pybullet's ``duck.obj`` (4 212 triangles), a 20 480-face icosphere (trimesh, the
radius of the duck's characteristic length) and ``Object.cylinder`` of the duck's size.
Grasps: two Hertz ball fingertips (16 samples each, 8 cone edges) aimed at random points near
the centre from opposite sides (the same random draws on every object), 1 and 2 threads.
Measured in one run, ratios against:

- a Dex-Net-style Python baseline on the duck's grasps: contacts by vectorised ray casting
  (numpy ray–triangle tests), point contacts, the antipodal (Nguyen) test — what
  graspnetAPI's force-closure label does per μ;
- Dex-Net's own Ferrari–Canny code, ≈ 164 ms per grasp on this machine
  (``../shared/research/peers.md``, measured there; not re-run here).

Jobs: set-of-cones force closure; force closure and ε (one pass); the exact least μ for
force closure (bisection to 1e-4); on the duck also point contacts and graspnetAPI pads.
Each figure is the best of ``--reps`` runs; ``--check`` prints which of issue 16's speed
targets the run meets.

Run: ``python benchmarks/bench_grasps.py [--grasps 2000] [--reps 3]`` (release build:
``maturin develop --release``).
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
    """Grasps per second: the best of ``reps`` runs of ``fn`` (``n`` grasps)."""
    return timed(fn, n, reps)[0]


def timed(fn, n: int, reps: int = 3) -> tuple[float, float]:
    """Grasps per second (wall clock, best of ``reps``) and the CPU time per grasp (µs, all
    threads, the least of ``reps``: what the work costs whatever the neighbours' load)."""
    best, cpu = np.inf, np.inf
    for _ in range(reps):
        t, c = time.perf_counter(), time.process_time()
        fn()
        best = min(best, time.perf_counter() - t)
        cpu = min(cpu, time.process_time() - c)
    return n / best, 1e6 * cpu / n


#: Issue 16's targets on this 2-core machine (grasps/s at 2 threads, duck).
TARGETS = {"fc": 50_000.0, "eps": 20_000.0, "mu": 5_000.0}
TARGET_VS_BASELINE = 30.0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--grasps", type=int, default=2000)
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), "duck.obj"), force="mesh")
    duck = sg.Object.from_trimesh(mesh)
    size = duck.length
    ico = trimesh.creation.icosphere(subdivisions=5, radius=size)
    objects = {
        "duck": duck,
        f"icosphere {len(ico.faces)}": sg.Object.from_trimesh(ico),
        "Object.cylinder": sg.Object.cylinder(0.6 * size, 0.6 * size),
    }
    tip = sg.Fingertip.ball(0.1, "hertz")
    n = args.grasps
    draws = ball_grasps(duck, n, rng)
    rows = graspnet_rows(duck, n, rng)
    pads = sg.poses_from_graspnet(rows)
    pad = sg.graspnet_fingertip(height=0.1, depth=0.1, finger_width=0.05)
    mu, depth = 0.5, 0.03
    base = rate(lambda: baseline_antipodal(mesh, draws, mu), n, args.reps)
    print(f"{n} grasps per job, best of {args.reps}; 16 samples per patch, 8 cone edges")
    print("baseline (duck; Dex-Net style: numpy ray casts, point contacts, antipodal test):")
    print(f"  {base:,.0f} grasps/s\n")
    print(
        f"{'object':<18} {'job':<36} {'threads':>7} {'grasps/s':>10} {'× baseline':>11}"
        f" {'CPU µs/grasp':>13}"
    )
    found: dict[tuple[str, str, int], float] = {}
    for oname, obj in objects.items():
        # The duck's draws moved onto each object's centre: the same directions and offsets.
        balls = draws.copy()
        balls[:, :, :3, 3] += obj.centre - duck.centre
        jobs = {
            "fc": (
                "set of cones, force closure",
                lambda t, o=obj, b=balls: sg.evaluate_grasps(
                    o, tip, b, depth, mu, max_points=16, epsilon=False, n_threads=t
                ),
            ),
            "eps": (
                "set of cones, force closure + ε",
                lambda t, o=obj, b=balls: sg.evaluate_grasps(
                    o, tip, b, depth, mu, max_points=16, n_threads=t
                ),
            ),
            "mu": (
                "set of cones, exact least μ (1e-4)",
                lambda t, o=obj, b=balls: sg.min_friction(
                    o, tip, b, depth, max_points=16, n_threads=t
                ),
            ),
        }
        if obj is duck:
            jobs["point"] = (
                "point contacts, force closure",
                lambda t, b=balls: sg.evaluate_grasps(
                    duck, tip, b, depth, mu, model="point", epsilon=False, n_threads=t
                ),
            )
            jobs["pads"] = (
                "pads, set of cones, force closure",
                lambda t: sg.evaluate_grasps(
                    duck, pad, pads, 0.01, mu, max_points=16, epsilon=False, n_threads=t
                ),
            )
        for key, (name, job) in jobs.items():
            for t in (1, 2):
                r, cpu = timed(lambda job=job, t=t: job(t), n, args.reps)
                found[(oname, key, t)] = r
                print(f"{oname:<18} {name:<36} {t:>7} {r:>10,.0f} {r / base:>10.1f}× {cpu:>13.1f}")
        lab = sg.evaluate_grasps(obj, tip, balls, depth, mu, max_points=16)
        print(
            f"{oname:<18} valid {lab.valid.mean():.1%}, in closure {lab.force_closure.mean():.1%},"
            f" not valid: {lab.reason_counts()}"
        )
    eps_rate = found[("duck", "eps", 2)]
    print(
        f"\nε per grasp vs Dex-Net's ferrari_canny_L1 (164 ms, peers.md): "
        f"{DEXNET_EPSILON_S * eps_rate:,.0f}×"
    )
    print("\ntargets (2 threads):")
    for key, target in TARGETS.items():
        r = found[("duck", key, 2)]
        print(f"  duck {key}: {r:,.0f}/s vs {target:,.0f}/s: {'met' if r >= target else 'NOT met'}")
    r = found[("duck", "fc", 2)] / base
    print(
        f"  duck fc vs baseline: {r:.1f}× vs {TARGET_VS_BASELINE:.0f}×: "
        f"{'met' if r >= TARGET_VS_BASELINE else 'NOT met'}"
    )
    for oname in list(objects)[1:]:
        for key in TARGETS:
            ratio = found[("duck", key, 2)] / found[(oname, key, 2)]
            verdict = "met" if ratio <= 2.0 else "NOT met"
            print(f"  {oname} {key}: duck / it = {ratio:.2f} (within 2×: {verdict})")


if __name__ == "__main__":
    main()
