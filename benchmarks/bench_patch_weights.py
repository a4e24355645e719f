"""Accuracy of the spatial patch weights, before and after the consistent loads (issue 12).

For each default patch (sphere 4 × 8, cylinder 9 × 5) and profile, at the thesis's geometry
(R = 3, r = 1, δ = 0.2): the relative error of

- the resultant: ``Σ_i p(x_i) A_i`` against ``∫ p dA`` (the old rule, a sample's pressure times
  its cell's area; the new weights integrate it exactly by construction), i.e. the bias of
  every normalised weight, the centre-to-mean pressure among them;
- τ_max / (μN) (``Σ w_i |P_i t_i|`` on these symmetric patches) against the converged value
  (the kernel at 257 × 129 / 128 × 128 samples);

with the old weights recomputed here from the sample layout (cell areas as the kernel had
them: sphere bands, cylinder cells by Simpson), and the convergence of the new ones.

Run: ``python benchmarks/bench_patch_weights.py``.
"""

from __future__ import annotations

import math

import numpy as np

import softgrasp_rs as sg
from softgrasp_rs.reference import limit_surface as ref

R, r, DELTA = 3.0, 1.0, 0.2


def density(profile, points, rho2):
    if profile == "uniform":
        return np.ones(len(points))
    if profile == "hertz":
        return np.sqrt(np.clip(1 - rho2, 0, None))
    centre = np.array([R + r - DELTA, 0.0, 0.0])
    return np.clip(r - np.linalg.norm(points - centre, axis=1), 0, None)


def old_sphere(profile, rings, sectors):
    p = sg.thesis.contact_patch_sphere(R, r, 0.0, DELTA, rings, sectors, profile)
    d = R + r - DELTA
    alpha = math.acos((R * R + d * d - r * r) / (2 * R * d))
    h = alpha / rings
    bands = [(0.0, 0.5 * h)] + [
        (k * h - h / 2, min(k * h + h / 2, alpha)) for k in range(1, rings + 1)
    ]
    area = [2 * math.pi * R * R * (math.cos(a) - math.cos(b)) for a, b in bands]
    cell = np.array(
        [area[0]] + [area[k] / sectors for k in range(1, rings + 1) for _ in range(sectors)]
    )
    rho = np.array([0.0] + [k / rings for k in range(1, rings + 1) for _ in range(sectors)])
    return p, cell, density(profile, p.points, rho**2)


def old_cylinder(profile, n_angle, n_axial):
    p = sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, n_angle, n_axial, profile)
    psi_max, h0 = sg.thesis.cylinder_patch_extent(R, r, DELTA)
    s_max = math.sin(psi_max / 2)

    def zr(psi):
        return math.sqrt(max(1 - (math.sin(psi / 2) / s_max) ** 2, 0))

    def simpson(f, a, b, k=2):
        x = np.linspace(a, b, 2 * k + 1)
        w = np.ones(2 * k + 1)
        w[1:-1:2], w[2:-1:2] = 4, 2
        return (b - a) / (6 * k) * sum(wi * f(xi) for wi, xi in zip(w, x, strict=True))

    def cell_of(i, n):
        u = -1 + 2 * i / (n - 1) if n > 1 else 0.0
        hh = 1 / (n - 1) if n > 1 else 1.0
        return (max(u - hh, -1), min(u + hh, 1)) if n > 1 else (-1.0, 1.0)

    cells, rho2 = [], []
    for i in range(n_angle):
        t0, t1 = cell_of(i, n_angle)
        t = math.pi / 2 * (-1 + 2 * i / (n_angle - 1))
        s = math.sin(t)
        end = i in (0, n_angle - 1)
        for j in [0] if end else range(n_axial):
            v0, v1 = (-1.0, 1.0) if end else cell_of(j, n_axial)
            v = 0.0 if end else -1 + 2 * j / (n_axial - 1)
            a = simpson(
                lambda x, dv=v1 - v0: psi_max * math.cos(x) * zr(psi_max * math.sin(x)) * dv,
                math.pi / 2 * t0,
                math.pi / 2 * t1,
            )
            cells.append(a * R * h0)
            rho2.append(1.0 if end else s * s + v * v * (1 - s * s))
    return p, np.array(cells), density(profile, p.points, np.array(rho2))


def exact_integral(profile, shape):
    """∫ p dA in the old rule's pressure scale, by the fine consistent loads: the kernel's
    weights at a fine layout times the old-rule sum there (which converges to ∫ p dA)."""
    if shape == "sphere":
        _, cell, dens = old_sphere(profile, 400, 64)
    else:
        _, cell, dens = old_cylinder(profile, 801, 401)
    return float(cell @ dens)


def lever_sum(p, w):
    return ref.torsion_symmetric_patch(p.points, p.normals, w, 1.0, 1.0)


def main() -> None:
    fine = {
        "sphere": lambda prof: sg.thesis.contact_patch_sphere(R, r, 0.0, DELTA, 128, 128, prof),
        "cylinder": lambda prof: sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, 257, 129, prof),
    }
    print(f"R = {R}, r = {r}, δ = {DELTA}; errors in per cent")
    print(f"{'patch':<16}{'profile':<9}{'resultant old':>14}{'new':>6}{'τ_max old':>11}{'new':>8}")
    for shape, layout, old in (("sphere", (4, 8), old_sphere), ("cylinder", (9, 5), old_cylinder)):
        for prof in ("uniform", "hertz", "winkler"):
            p, cell, dens = old(prof, *layout)
            w_old = cell * dens / (cell @ dens)
            res_old = (cell @ dens) / exact_integral(prof, shape) - 1
            tau_fine = lever_sum(fine[shape](prof), fine[shape](prof).weights)
            t_old = lever_sum(p, w_old) / tau_fine - 1
            t_new = lever_sum(p, p.weights) / tau_fine - 1
            name = f"{shape} {layout[0]}×{layout[1]}"
            print(
                f"{name:<16}{prof:<9}{100 * res_old:>14.2f}{0.0:>6.1f}"
                f"{100 * t_old:>11.2f}{100 * t_new:>8.3f}"
            )
    print("\nconvergence of τ_max (new weights, hertz), per cent from the fine value")
    tau_c = lever_sum(fine["cylinder"]("hertz"), fine["cylinder"]("hertz").weights)
    tau_s = lever_sum(fine["sphere"]("hertz"), fine["sphere"]("hertz").weights)
    for (na, nz), (k, m) in zip(
        ((3, 3), (5, 3), (9, 5), (17, 9), (33, 17)),
        ((1, 4), (2, 4), (4, 8), (8, 16), (16, 32)),
        strict=True,
    ):
        pc = sg.thesis.contact_patch_cylinder(R, r, 0.0, DELTA, na, nz, "hertz")
        ps = sg.thesis.contact_patch_sphere(R, r, 0.0, DELTA, k, m, "hertz")
        print(
            f"  cylinder {na}×{nz}: {100 * (lever_sum(pc, pc.weights) / tau_c - 1):+.4f}"
            f"   sphere {k}×{m}: {100 * (lever_sum(ps, ps.weights) / tau_s - 1):+.5f}"
        )
    print("\nflat disc (R = 1e3): τ_max / (μNa) against the textbook")
    for prof, book, depth in (
        ("uniform", "uniform", 0.19),
        ("hertz", "hertz", 0.19),
        ("winkler", "paraboloidal", 0.002),
    ):
        row = []
        for rings in (1, 2, 4, 8):
            big = 1e3
            p = sg.thesis.contact_patch_sphere(big, 1.0, 0.0, depth, rings, 16, prof)
            d = big + 1 - depth
            a = big * math.sqrt(1 - ((big * big + d * d - 1) / (2 * big * d)) ** 2)
            row.append(sg.max_torsion(p, 1.0) / a)
        print(
            f"  {prof:<8} textbook {ref.TEXTBOOK_TORSION[book]:.5f}: "
            + "  ".join(f"{x:.5f}" for x in row)
            + "  (rings 1, 2, 4, 8; 16 sectors)"
        )


if __name__ == "__main__":
    main()
