"""Mesh patches against the analytic ones as the mesh is refined (the README's table).

A ball fingertip (r = 1) pressed 0.4 into a sphere (R = 3) — trimesh icospheres against the
closed-form spherical cap — and 0.3 into a cylinder's side (R = 3) — trimesh cylinders of n
sections against the kernel's analytic cylinder patch.

Run: ``python benchmarks/mesh_convergence.py``.
"""

from __future__ import annotations

import math

import numpy as np
import trimesh

import softgrasp_rs as sg


def aimed(direction, distance: float) -> np.ndarray:
    z = -np.asarray(direction, float) / np.linalg.norm(direction)
    a = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(a, z)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = x, np.cross(z, x), z, -distance * z
    return pose


def main() -> None:
    tip = sg.Fingertip.ball(1.0)
    d = 3.0 + 1.0 - 0.4
    cap = 2 * math.pi * 9.0 * (1 - (9.0 + d * d - 1.0) / (2 * 3.0 * d))
    pose = aimed([0.3, -0.2, 1.0], 10.0)
    print("sphere R=3, ball r=1, depth 0.4, 129 samples; exact cap area", f"{cap:.6f}")
    print(f"{'mesh':>22} {'faces':>7} {'area rel. err':>14} {'max normal err (rad)':>21}")
    rows = [("Object.sphere", sg.Object.sphere(3.0), 0)]
    for k in range(1, 6):
        ico = trimesh.creation.icosphere(subdivisions=k, radius=3.0)
        rows.append((f"icosphere({k})", sg.Object.from_trimesh(ico), len(ico.faces)))
    for name, obj, faces in rows:
        p = sg.contact_patch(obj, tip, pose, 0.4, max_points=129)
        radial = p.points / np.linalg.norm(p.points, axis=1, keepdims=True)
        nerr = np.max(np.arccos(np.clip(np.sum(-p.normals * radial, axis=1), -1, 1)))
        print(f"{name:>22} {faces:>7} {abs(p.area / cap - 1):>14.2e} {nerr:>21.2e}")
    theta = 0.55
    u = [math.cos(theta), math.sin(theta), 0.0]
    exact = sg.thesis.contact_patch_cylinder(3.0, 1.0, theta, 0.3, 33, 17).area
    print(f"\ncylinder R=3, ball r=1, depth 0.3, 129 samples; analytic patch area {exact:.6f}")
    print(f"{'mesh':>22} {'faces':>7} {'area rel. err':>14}")
    rows = [("Object.cylinder", sg.Object.cylinder(3.0, 5.0), 0)]
    for n in (32, 64, 128, 256, 512, 1024):
        m = trimesh.creation.cylinder(radius=3.0, height=10.0, sections=n)
        rows.append((f"cylinder({n} sections)", sg.Object.from_trimesh(m), len(m.faces)))
    for name, obj, faces in rows:
        p = sg.contact_patch(obj, tip, aimed(u, 10.0), 0.3, max_points=129)
        print(f"{name:>22} {faces:>7} {abs(p.area / exact - 1):>14.2e}")


if __name__ == "__main__":
    main()
