"""Figure of the soft-contact models for the thesis's 30A and 15A fingertips (issue 12):
the (f_t, τ_n) section of each limit surface at N = 0.3 N with its fitted ellipse, and γ(N)
with the power law ``γ = γ_1 N^q`` from the fitted patch-size laws.

Run: ``python benchmarks/fig_limit_surface.py`` (writes ``docs/figures/limit_surface.png``).
"""

from __future__ import annotations

import itertools
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import softgrasp_rs as sg
from softgrasp_rs import patch_law, thesis
from softgrasp_rs import soft_contact as sc
from softgrasp_rs.reference import limit_surface as ref

OUT = Path(__file__).resolve().parents[1] / "docs" / "figures" / "limit_surface.png"
N = 0.3  # newtons, in the scale tests' range


def section(patch, mu, n, k=181):
    """Exact (f_x, τ_n) boundary of the f_y = 0 section, by support points in the plane."""
    f = sc.torsion(patch, mu, n).frame
    pts = []
    for phi in np.linspace(0, 2 * np.pi, k, endpoint=False):
        d = np.array([np.cos(phi), 0.0, np.sin(phi) / sc.max_torsion(patch, mu, n)])
        # d_y = 0: the support of the projection on (f_x, τ_n), which is the f_y = 0 section
        # for a body symmetric under f_y → −f_y (convexity; these patches are)
        h = ref.patch_support(patch.points, patch.normals, patch.weights, mu, n, f.e1, f.e2, d)
        pts.append((d, h))
    # the boundary as the envelope of the supporting lines, by their pairwise intersections
    out: list = []
    for (d0, h0), (d1, h1) in itertools.pairwise([*pts, pts[0]]):
        a = np.array([[d0[0], d0[2]], [d1[0], d1[2]]])
        out.append(np.linalg.solve(a, [h0, h1]))
    return np.array(out)


def main() -> None:
    fits = patch_law.thesis_fits()
    mus = {tip.name: tip.mu for tip in thesis.FINGERTIPS}
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, tip in zip(axes[:2], ("30A", "15A"), strict=True):
        fit = fits[tip]["power"]
        depth = float(sc.depth_from_arc_length(fit.k * N**fit.p, 3.0, 1.0))
        patch = sg.thesis.contact_patch_cylinder(3.0, 1.0, 0.0, depth, profile="hertz")
        ls = sg.limit_surface(patch, mus[tip], N, n_directions=256)
        sec = section(patch, mus[tip], N)
        ax.plot(sec[:, 0], sec[:, 1], "k-", lw=1.5, label="exact (set of cones)")
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(
            ls.force_max * np.cos(t),
            ls.torque_max * np.sin(t),
            "C1--",
            label=f"ellipse fit (error {100 * ls.fit_error:.1f} %)",
        )
        ax.plot([0, 0], [-ls.tau_max, ls.tau_max], "C0o", ms=4, label="τ_max")
        ax.set_title(f"{tip}, μ = {mus[tip]:.2f}, N = {N} N, δ = {depth:.3f} cm")
        ax.set_xlabel("f_t (N)")
        ax.set_ylabel("τ_n (N·cm)")
        ax.legend(fontsize=8)
    ax = axes[2]
    forces = np.geomspace(0.1, 1.0, 12)
    for tip, colour in (("30A", "C0"), ("15A", "C3")):
        for kind, style in (("power", "-"), ("hertz", ":")):
            law = sc.torsion_law(fits[tip][kind], mus[tip], forces, 3.0, 1.0)
            ax.loglog(
                forces,
                law.gamma,
                style,
                color=colour,
                label=f"{tip} {kind}: γ = {law.gamma_1:.3f} N^{law.q:.3f} cm",
            )
    ax.set_xlabel("N (N)")
    ax.set_ylabel("γ = τ_max / N (cm)")
    ax.set_title("γ(N), Hertz pressure, fitted patch laws")
    ax.legend(fontsize=7)
    fig.tight_layout()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=110)
    print(OUT)


if __name__ == "__main__":
    main()
