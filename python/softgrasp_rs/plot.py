"""PNG figures from a sweep file (``softgrasp sweep`` or
:meth:`softgrasp_rs.sweep.SweepResult.save`).

- ``theta_max.png``: θ_max against μ, one panel per arc length s (the fingertips' and the
  largest of the file), one curve per model; the thesis's fingertips at their μ with their
  measured slip angles (table 4) marked.
- ``force_closure_region.png``: the force-closure region in the (μ, θ) plane for each of
  those s, the closed-form limits drawn over it.

matplotlib is the optional extra ``plot``; figures are drawn with the Agg backend. The
command line is ``softgrasp plot FILE`` (:mod:`softgrasp_rs.cli.plot`).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from softgrasp_rs import thesis

MODEL_STYLE: dict[str, dict[str, Any]] = {
    # the rigorous curve first, wide and pale, so the closed forms stay visible on top of it
    "set_of_cones": dict(color="0.55", ls="-", lw=5, alpha=0.6, label="set of cones (rigorous)"),
    "centre": dict(color="tab:blue", ls="--", lw=1.5, label="centre point (eq. 19)"),
    "top": dict(color="tab:orange", ls=":", lw=1.8, label="top point (eq. 21)"),
    "bottom": dict(color="tab:green", ls="-.", lw=1.5, label="bottom point (eq. 22)"),
}


def fingertip_arrays() -> dict[str, NDArray[Any]]:
    """The thesis fingertips (:data:`softgrasp_rs.thesis.FINGERTIPS`) as the arrays of a
    sweep file: names, μ, arc lengths and measured slip angles (radians)."""
    tips = thesis.FINGERTIPS
    return {
        "fingertip_names": np.array([t.name for t in tips]),
        "fingertip_mu": np.array([t.mu for t in tips]),
        "fingertip_arc_length": np.array([t.arc_length for t in tips]),
        "fingertip_slip_angle": np.array([t.slip_angle for t in tips]),
    }


def _pyplot() -> Any:
    try:
        import matplotlib
    except ModuleNotFoundError:
        raise ValueError(
            "softgrasp plot needs matplotlib: pip install 'softgrasp_rs[plot]'"
        ) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def load(path: Path) -> dict[str, Any]:
    """Read a sweep file into a dict of arrays (single-model files are lifted to one model)."""
    if not path.is_file():
        raise ValueError(f"no such sweep file: {path}")
    with np.load(path, allow_pickle=False) as f:
        data = {k: f[k] for k in f.files}
    if "models" not in data:  # SweepResult.save: one model
        from softgrasp_rs.sweep import theta_max

        data["models"] = np.array([str(data["model"])])
        data["force_closure"] = data["force_closure"][np.newaxis]
        data["theta_max"] = theta_max(
            data["mu"],
            data["arc_length"],
            float(data["radius"]),
            str(data["model"]),
            n_points=int(data["n_points"]),
        )[np.newaxis]
    if "fingertip_names" not in data:
        data.update(fingertip_arrays())
    return data


def _panels(arc: NDArray[np.float64], tips: NDArray[np.float64]) -> list[int]:
    """Indices of the s axis nearest each fingertip's arc length, and of the largest s."""
    picks = [int(np.argmin(np.abs(arc - s))) for s in tips] + [int(np.argmax(arc))]
    return sorted(set(picks))


def plot_theta_max(data: dict[str, Any], path: Path, dpi: int = 150) -> Path:
    """θ_max (degrees) against μ, one panel per selected s, one curve per model."""
    plt = _pyplot()
    mu, arc = data["mu"], data["arc_length"]
    order = np.argsort(mu)
    panels = _panels(arc, data["fingertip_arc_length"])
    fig, axes = plt.subplots(
        1, len(panels), figsize=(4.2 * len(panels), 4.2), sharey=True, squeeze=False
    )
    for ax, k in zip(axes[0], panels, strict=True):
        models = [str(m) for m in data["models"]]
        drawing = sorted(range(len(models)), key=lambda i: models[i] != "set_of_cones")
        for i in drawing:
            style = MODEL_STYLE.get(models[i], dict(label=models[i]))
            ax.plot(mu[order], np.degrees(data["theta_max"][i][order, k]), **style)
        for name, tmu, ts, slip in zip(
            data["fingertip_names"],
            data["fingertip_mu"],
            data["fingertip_arc_length"],
            data["fingertip_slip_angle"],
            strict=True,
        ):
            near = abs(arc[k] - ts) <= 0.5 * (np.ptp(arc) / max(1, arc.size - 1) or 1e-9)
            ax.plot(
                tmu,
                math.degrees(slip),
                marker="o" if near else "x",
                color="tab:red" if near else "0.6",
                ms=7 if near else 5,
                ls="none",
            )
            ax.annotate(
                f"{name}: slip {math.degrees(slip):.1f}°",
                (tmu, math.degrees(slip)),
                textcoords="offset points",
                xytext=(4, -12 if near else 6),
                fontsize=8,
                color="tab:red" if near else "0.5",
            )
        ax.set_title(f"s = {arc[k]:.3g} (R = {float(data['radius']):g})")
        ax.set_xlabel("friction coefficient μ")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("θ_max (degrees)")
    axes[0][-1].legend(fontsize=8, loc="upper left")
    title = "Largest contact angle in force closure, symmetric two-finger grasp"
    if not bool(data.get("complete", True)):
        title += " (PARTIAL sweep)"
    fig.suptitle(title + "; dots: measured slip angles (thesis table 4)")
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def plot_region(data: dict[str, Any], path: Path, dpi: int = 150) -> Path:
    """Force-closure region in (μ, θ) for each selected s (last model), closed forms on top."""
    plt = _pyplot()
    models = [str(m) for m in data["models"]]
    show = models.index("set_of_cones") if "set_of_cones" in models else len(models) - 1
    mu, arc, theta = data["mu"], data["arc_length"], data["theta"]
    order = np.argsort(mu)
    panels = _panels(arc, data["fingertip_arc_length"])
    fig, axes = plt.subplots(
        1, len(panels), figsize=(4.2 * len(panels), 4.2), sharey=True, squeeze=False
    )
    extent = (mu.min(), mu.max(), math.degrees(theta[0]), math.degrees(theta[-1]))
    for ax, k in zip(axes[0], panels, strict=True):
        region = data["force_closure"][show][:, order, k]
        ax.imshow(
            region,
            origin="lower",
            aspect="auto",
            extent=extent,
            cmap="Greens",
            vmin=0,
            vmax=1.6,
            interpolation="nearest",
        )
        for i, m in enumerate(models):
            if m != models[show]:
                ax.plot(
                    mu[order],
                    np.degrees(data["theta_max"][i][order, k]),
                    **MODEL_STYLE.get(m, dict(label=m)),
                )
        ax.scatter(
            data["fingertip_mu"],
            np.degrees(data["fingertip_slip_angle"]),
            color="tab:red",
            zorder=3,
            label="measured slip (table 4)",
        )
        ax.set_ylim(extent[2], extent[3])
        ax.set_title(f"s = {arc[k]:.3g}: green = force closure ({models[show]})")
        ax.set_xlabel("friction coefficient μ")
    axes[0][0].set_ylabel("contact angle θ (degrees)")
    axes[0][-1].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path


def write_figures(path: Path, out_dir: Path, dpi: int = 150) -> list[Path]:
    """Both figures of the sweep file ``path``, written to ``out_dir`` (created if needed)."""
    data = load(path)
    _pyplot()
    out_dir.mkdir(parents=True, exist_ok=True)
    return [
        plot_theta_max(data, out_dir / "theta_max.png", dpi),
        plot_region(data, out_dir / "force_closure_region.png", dpi),
    ]


def plot_grasp(*args: Any, **kwargs: Any) -> Path:
    """A grasp in 3-D to PNG (object, patches, cone edges): see
    :func:`softgrasp_rs._plot3d.plot_grasp`."""
    from softgrasp_rs._plot3d import plot_grasp as draw

    return draw(*args, **kwargs)


def plot_labels(path: Path, out_dir: Path, dpi: int = 150, n_best: int = 3) -> list[Path]:
    """Figures of a ``softgrasp grasp`` label file: ``labels_histogram.png`` (the least μ for
    force closure, or ε, over the valid grasps) and ``best_grasps.png`` (the ``n_best``
    grasps of largest ε drawn on the mesh)."""
    import softgrasp_rs as sg
    from softgrasp_rs.cli.grasp import _fingertip

    plt = _pyplot()
    with np.load(path, allow_pickle=False) as f:
        data = {k: f[k] for k in f.files}
    out_dir.mkdir(parents=True, exist_ok=True)
    valid = data["valid"]
    fig, ax = plt.subplots(figsize=(5.0, 3.4))
    if "min_friction" in data:
        m = data["min_friction"][valid]
        finite = m[np.isfinite(m)]
        ax.hist(finite, bins=40, color="0.4")
        ax.set_xlabel(f"least μ for force closure ({np.isinf(m).sum()} never close)")
    else:
        ax.hist(data["epsilon"][valid], bins=40, color="0.4")
        ax.set_xlabel("ε (Ferrari–Canny)")
    ax.set_ylabel("grasps")
    ax.set_title(
        f"{Path(str(data['mesh_path'])).name}: {int(valid.sum())} valid grasps", fontsize=9
    )
    hist = out_dir / "labels_histogram.png"
    fig.savefig(hist, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    obj = sg.Object.from_file(str(data["mesh_path"]), scale=float(data["scale"]))
    tip = _fingertip(str(data["fingertip"]), str(data["profile"]))
    eps = np.where(valid, data["epsilon"], -1.0)
    best = np.argsort(-eps)[:n_best]
    poses = data["poses"][best].reshape(-1, 4, 4)
    out = plot_grasp(
        obj,
        tip,
        poses,
        float(data["depth"]),
        float(data["mu"][0]),
        out_dir / "best_grasps.png",
        title=f"best {len(best)} grasps by ε",
        dpi=dpi,
    )
    return [hist, out]
