"""Grasps drawn in 3-D: the object, each fingertip's patch and a few cone edges per patch,
one panel per grasp, seen from the side where every finger shows.

Used through :func:`softgrasp_rs.plot.plot_grasp`, :func:`softgrasp_rs.plot.plot_grasps` and
:func:`softgrasp_rs.plot.grasp_figure` (matplotlib, the ``plot`` extra).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.grasp import DEFAULT_MAX_POINTS, ObjectPatch, contact_patch
from softgrasp_rs.objects import Fingertip, Object
from softgrasp_rs.wrench import cone_edges

#: cone edges of a linearised friction cone, as :func:`softgrasp_rs.evaluate_grasps` uses
#: by default (its ``edges=``)
DEFAULT_EDGES = 8


def _pyplot() -> Any:
    try:
        import matplotlib
    except ModuleNotFoundError:
        raise ArgumentError(
            "grasp figures need matplotlib: pip install 'softgrasp_rs[plot]'"
        ) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _view(patches: Sequence[ObjectPatch]) -> tuple[float, float]:
    """(elevation, azimuth) in degrees of a view direction perpendicular to the fingers'
    approach directions, so that no finger hides behind the object."""
    normals = np.array([p.contact_normal for p in patches])
    # the direction least aligned with every approach: the last right singular vector; when
    # the approaches span a line only (two opposed fingers), the level one of the plane
    # perpendicular to it
    _, sv, vt = np.linalg.svd(normals)
    v = vt[-1]
    if sv.size < 2 or sv[1] < 0.3 * sv[0]:
        level = vt[1] * vt[2][2] - vt[2] * vt[1][2]
        if np.linalg.norm(level) > 1e-6:
            v = level / np.linalg.norm(level)
    if v[2] < 0:
        v = -v
    v = v + 0.35 * np.array([0.0, 0.0, 1.0])  # tilted up a little: the object reads as solid
    v = v / np.linalg.norm(v)
    # at most 50° up: from straight above the axes' labels collapse; fingers on the rim of
    # a plane still show
    elev = min(50.0, math.degrees(math.asin(float(np.clip(v[2], -1.0, 1.0)))))
    azim = math.degrees(math.atan2(float(v[1]), float(v[0])))
    return elev, azim


def draw_grasp(
    ax: Any,
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    mu: float,
    *,
    max_points: int = DEFAULT_MAX_POINTS,
    edges: int = DEFAULT_EDGES,
    cones_per_patch: int = 6,
    unit: str = "mesh units",
    legend: bool = True,
) -> list[ObjectPatch]:
    """Draws one grasp (``poses`` (F, 4, 4)) on the 3-D axes ``ax``: the mesh (if ``obj`` was
    built from one), every patch sample, the first-touch normals and the friction cones
    (half-angle atan μ, ``edges`` edges) of ``cones_per_patch`` samples per patch. Returns
    the patches (``max_points`` samples each at most)."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    plt = _pyplot()
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 4, 4)
    patches = [contact_patch(obj, tip, p, depth, max_points=max_points) for p in poses]
    if obj.mesh is not None:
        v, f = obj.mesh
        ax.add_collection3d(
            Poly3DCollection(v[f], facecolor="0.85", edgecolor="0.7", linewidth=0.05, alpha=0.2)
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
            *p.points.T,
            s=8,
            color=c,
            depthshade=False,
            zorder=5,
            label=f"finger {i + 1}: {len(p)} samples × {edges} cone edges",
        )
        step = max(1, len(p) // cones_per_patch)
        for q, n in zip(p.points[::step], p.normals[::step], strict=True):
            for e in cone_edges(n, mu, edges):
                e = e / np.linalg.norm(e) * cone_len
                ax.plot(*np.stack([q - e, q]).T, color=c, lw=0.6, alpha=0.8, zorder=4)
        cp, cn = p.contact_point, p.contact_normal
        ax.plot(*np.stack([cp - 2 * cone_len * cn, cp]).T, color=c, lw=2.0, zorder=6)
    mid = 0.5 * (lo + hi)
    for set_lim, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid, strict=True):
        set_lim(m - 0.55 * size, m + 0.55 * size)
    ax.set_box_aspect((1, 1, 1))
    from matplotlib.ticker import MaxNLocator

    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(4))
        axis.set_tick_params(labelsize=7)
    ax.set_xlabel(f"x ({unit})", fontsize=8)
    ax.set_ylabel(f"y ({unit})", fontsize=8)
    ax.set_zlabel(f"z ({unit})", fontsize=8)
    ax.view_init(*_view(patches))
    if legend:
        ax.legend(loc="upper left", fontsize=7)
    return patches


def grasp_figure(
    obj: Object,
    tip: Fingertip,
    grasps: ArrayLike,
    depth: float,
    mu: float,
    *,
    titles: Sequence[str] | None = None,
    max_points: int = DEFAULT_MAX_POINTS,
    edges: int = DEFAULT_EDGES,
    cones_per_patch: int = 6,
    unit: str = "mesh units",
    suptitle: str | None = None,
) -> Any:
    """A matplotlib figure with one 3-D panel per grasp of ``grasps`` (G, F, 4, 4) (or one
    grasp (F, 4, 4)); ``titles`` one per grasp. Returns the figure (not closed)."""
    plt = _pyplot()
    g = np.asarray(grasps, dtype=np.float64)
    if g.ndim == 3:
        g = g[np.newaxis]
    if g.ndim != 4 or g.shape[2:] != (4, 4) or g.shape[0] < 1:
        raise ArgumentError(f"grasps must have shape (G, F, 4, 4), got {np.shape(grasps)}")
    if titles is not None and len(titles) != g.shape[0]:
        raise ArgumentError(f"titles: expected {g.shape[0]} (one per grasp), got {len(titles)}")
    fig = plt.figure(figsize=(4.6 * g.shape[0], 4.8))
    for k, poses in enumerate(g):
        ax: Any = fig.add_subplot(1, g.shape[0], k + 1, projection="3d")
        draw_grasp(
            ax,
            obj,
            tip,
            poses,
            depth,
            mu,
            max_points=max_points,
            edges=edges,
            cones_per_patch=cones_per_patch,
            unit=unit,
        )
        if titles is not None:
            ax.set_title(titles[k], fontsize=9)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.92 if suptitle else 1.0))
    return fig


def plot_grasps(
    obj: Object,
    tip: Fingertip,
    grasps: ArrayLike,
    depth: float,
    mu: float,
    path: str | Path,
    *,
    dpi: int = 150,
    **kwargs: Any,
) -> Path:
    """:func:`grasp_figure` written to the PNG ``path``; returns the path."""
    plt = _pyplot()
    fig = grasp_figure(obj, tip, grasps, depth, mu, **kwargs)
    out = Path(path)
    fig.savefig(out, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return out


def plot_grasp(
    obj: Object,
    tip: Fingertip,
    poses: ArrayLike,
    depth: float,
    mu: float,
    path: str | Path,
    *,
    max_points: int = DEFAULT_MAX_POINTS,
    edges: int = DEFAULT_EDGES,
    cones_per_patch: int = 6,
    title: str | None = None,
    dpi: int = 150,
    unit: str = "mesh units",
) -> Path:
    """Draws the grasp of ``tip`` at ``poses`` (F, 4, 4), pressed ``depth`` into ``obj``, to a
    PNG: the mesh (if ``obj`` was built from one) or its patches alone, every patch sample,
    the first-touch points and normals, and the friction cones (half-angle atan μ) of
    ``cones_per_patch`` samples per patch. Returns the path."""
    return plot_grasps(
        obj,
        tip,
        np.asarray(poses, dtype=np.float64).reshape(1, -1, 4, 4),
        depth,
        mu,
        path,
        dpi=dpi,
        titles=None if title is None else [title],
        max_points=max_points,
        edges=edges,
        cones_per_patch=cones_per_patch,
        unit=unit,
    )
