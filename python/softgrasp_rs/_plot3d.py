"""A grasp drawn in 3-D: the object, each fingertip's patch and a few cone edges per patch.

Used through :func:`softgrasp_rs.plot.plot_grasp` (matplotlib, the ``plot`` extra).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from softgrasp_rs.grasp import contact_patch
from softgrasp_rs.objects import Fingertip, Object
from softgrasp_rs.wrench import cone_edges


def plot_grasp(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    mu: float,
    path: str | Path,
    *,
    max_points: int = 33,
    cones_per_patch: int = 6,
    title: str | None = None,
    dpi: int = 150,
) -> Path:
    """Draws the grasp of ``tip`` at ``poses`` (F, 4, 4), pressed ``depth`` into ``obj``, to a
    PNG: the mesh (if ``obj`` was built from one) or its patches alone, every patch sample,
    the first-touch points and normals, and the friction cones (half-angle atan μ) of
    ``cones_per_patch`` samples per patch. Returns the path."""
    try:
        import matplotlib
    except ModuleNotFoundError:
        raise ValueError("plot_grasp needs matplotlib: pip install 'softgrasp_rs[plot]'") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 4, 4)
    patches = [contact_patch(obj, tip, p, depth, max_points=max_points) for p in poses]
    fig = plt.figure(figsize=(6.4, 5.6))
    ax: Any = fig.add_subplot(projection="3d")
    if obj.mesh is not None:
        v, f = obj.mesh
        ax.add_collection3d(
            Poly3DCollection(v[f], facecolor="0.8", edgecolor="0.6", linewidth=0.1, alpha=0.35)
        )
        lo, hi = v.min(axis=0), v.max(axis=0)
    else:
        pts = np.concatenate([p.points for p in patches])
        lo, hi = pts.min(axis=0) - obj.length * 0.2, pts.max(axis=0) + obj.length * 0.2
    size = float(np.max(hi - lo))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    cone_len = 0.12 * size
    for i, p in enumerate(patches):
        c = colours[i % len(colours)]
        ax.scatter(
            *p.points.T, s=6, color=c, depthshade=False, label=f"finger {i + 1}: {len(p)} cones"
        )
        step = max(1, len(p) // cones_per_patch)
        for q, n in zip(p.points[::step], p.normals[::step], strict=True):
            for e in cone_edges(n, mu, 8):
                e = e / np.linalg.norm(e) * cone_len
                ax.plot(*np.stack([q - e, q]).T, color=c, lw=0.5, alpha=0.7)
        cp, cn = p.contact_point, p.contact_normal
        ax.plot(*np.stack([cp - 2 * cone_len * cn, cp]).T, color="k", lw=1.2)
    mid = 0.5 * (lo + hi)
    for set_lim, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid, strict=True):
        set_lim(m - 0.55 * size, m + 0.55 * size)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.legend(loc="upper left", fontsize=8)
    if title:
        ax.set_title(title, fontsize=9)
    out = Path(path)
    fig.savefig(out, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return out
