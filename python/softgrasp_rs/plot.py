"""PNG figures from a sweep file (``softgrasp sweep`` or
:meth:`softgrasp_rs.sweep.SweepResult.save`) and from a ``softgrasp grasp`` label file.

- ``theta_max.png``: θ_max against μ, one panel per arc length s (the fingertips' and the
  largest of the file), one curve per model; the thesis's fingertips at their μ with their
  measured slip angles (table 4) marked.
- ``force_closure_region.png``: the force-closure region in the (μ, θ) plane for each of
  those s, the closed-form limits drawn over it.
- ``labels_histogram.png`` and ``best_grasps.png`` (:func:`plot_labels`): a label file's
  least-μ (or ε) histogram and its best grasps, one 3-D panel each.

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
from softgrasp_rs.errors import ArgumentError

MODEL_STYLE: dict[str, dict[str, Any]] = {
    # the rigorous curve first, wide and pale, so the closed forms stay visible on top of it
    "set_of_cones": dict(color="0.55", ls="-", lw=5, alpha=0.6, label="set of cones (rigorous)"),
    "centre": dict(color="tab:blue", ls="--", lw=1.5, label="centre point (eq. 19)"),
    "top": dict(color="tab:orange", ls=":", lw=1.8, label="top point (eq. 21)"),
    "bottom": dict(color="tab:green", ls="-.", lw=1.5, label="bottom point (eq. 22)"),
}

#: ``imshow`` keywords of a force-closure region (θ rows, μ columns): green where closed
REGION_STYLE: dict[str, Any] = dict(
    origin="lower", aspect="auto", cmap="Greens", vmin=0, vmax=1.6, interpolation="nearest"
)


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
        raise ArgumentError(
            "softgrasp plot needs matplotlib: pip install 'softgrasp_rs[plot]'"
        ) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _npz(path: Path, what: str) -> dict[str, Any]:
    """The arrays of the ``.npz`` file ``path``, or a one-line ``ValueError`` saying why it
    cannot be read as the ``what`` expected."""
    path = Path(path)
    if not path.is_file():
        raise ArgumentError(f"no such {what}: {path}")
    import zipfile

    if not zipfile.is_zipfile(path):
        raise ArgumentError(
            f"{path}: not a {what} (expected a .npz written by 'softgrasp sweep' or "
            f"'softgrasp grasp'; this file is {_kind(path)})"
        )
    try:
        with np.load(path, allow_pickle=False) as f:
            return {k: f[k] for k in f.files}
    except (ValueError, OSError, zipfile.BadZipFile) as exc:
        raise ArgumentError(f"{path}: not a readable {what}: {str(exc).splitlines()[0]}") from None


def _require(
    data: dict[str, Any], path: Path, keys: tuple[str, ...], what: str, hint: str = ""
) -> None:
    """A one-line ``ValueError`` unless ``data`` (read from ``path``) has every array of
    ``keys``: which are missing, which arrays the file has, and ``hint``."""
    missing = [k for k in keys if k not in data]
    if missing:
        raise ArgumentError(
            f"{path}: not a {what} (no {', '.join(missing)}); found arrays "
            f"{', '.join(sorted(data)) or 'none'}{hint}"
        )


def _kind(path: Path) -> str:
    """A few words on what a file is, from its first bytes (for error messages)."""
    with open(path, "rb") as f:
        head = f.read(512)
    if head.startswith(b"\x89PNG"):
        return "a PNG image"
    if head.startswith(b"\x93NUMPY"):
        return "a single .npy array"
    if head.startswith(b"solid") or path.suffix.lower() in (".stl", ".obj", ".ply", ".off"):
        return "a mesh"
    if b"\0" not in head:
        return "a text file"
    return "not a NumPy archive"


def load(path: Path) -> dict[str, Any]:
    """Read a sweep file into a dict of arrays (single-model files are lifted to one model)."""
    data = _npz(path, "sweep file")
    hint = "; it looks like a 'softgrasp grasp' label file" if "valid" in data else ""
    _require(
        data, path, ("force_closure", "theta", "mu", "arc_length", "radius"), "sweep file", hint
    )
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


def _unit(data: dict[str, Any]) -> str:
    """The length unit of a sweep file (``length_unit``, written by ``softgrasp sweep``), or
    words saying lengths are in R's unit."""
    return str(data["length_unit"]) if "length_unit" in data else "(units of R)"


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
        u = _unit(data)
        ax.set_title(f"arc length s = {arc[k]:.3g} {u} (R = {float(data['radius']):g} {u})")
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
        ax.imshow(region, extent=extent, **REGION_STYLE)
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
        ax.set_title(
            f"s = {arc[k]:.3g} {_unit(data)}: green = force closure ({models[show]})", fontsize=9
        )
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
    """One grasp in 3-D to PNG (object, patches, cone edges): see
    :func:`softgrasp_rs._plot3d.plot_grasp`."""
    from softgrasp_rs._plot3d import plot_grasp as draw

    return draw(*args, **kwargs)


def plot_grasps(*args: Any, **kwargs: Any) -> Path:
    """Several grasps to PNG, one 3-D panel each: see :func:`softgrasp_rs._plot3d.plot_grasps`."""
    from softgrasp_rs._plot3d import plot_grasps as draw

    return draw(*args, **kwargs)


def grasp_figure(*args: Any, **kwargs: Any) -> Any:
    """A matplotlib figure, one 3-D panel per grasp: see
    :func:`softgrasp_rs._plot3d.grasp_figure`."""
    from softgrasp_rs._plot3d import grasp_figure as draw

    return draw(*args, **kwargs)


def reason_counts(reason: NDArray[Any]) -> dict[str, int]:
    """How many grasps have each non-empty reason code (``GraspLabels.reason``), most
    frequent first."""
    codes, counts = np.unique(np.asarray(reason).astype(str), return_counts=True)
    pairs = sorted(
        ((str(c), int(n)) for c, n in zip(codes, counts, strict=True) if c),
        key=lambda cn: (-cn[1], cn[0]),
    )
    return dict(pairs)


def load_labels(path: Path) -> dict[str, Any]:
    """Read a ``softgrasp grasp`` label file into a dict of arrays (a one-line ``ValueError``
    when it is not one)."""
    data = _npz(path, "label file")
    keys = ("valid", "poses", "epsilon", "mu", "mesh_path")
    _require(data, path, keys, "'softgrasp grasp' label file")
    return data


def plot_labels(path: Path, out_dir: Path, dpi: int = 150, n_best: int = 3) -> list[Path]:
    """Figures of a ``softgrasp grasp`` label file: ``labels_histogram.png`` (the least μ for
    force closure, or ε, over the valid grasps; the counts of the reasons grasps are not
    valid, when the file has them) and ``best_grasps.png`` (the ``n_best`` grasps of largest
    ε, one panel each, with ε and the least μ in its title)."""
    import softgrasp_rs as sg
    from softgrasp_rs._plot3d import DEFAULT_EDGES, plot_grasps
    from softgrasp_rs._tipspec import parse_fingertip
    from softgrasp_rs.grasp import DEFAULT_MAX_POINTS

    plt = _pyplot()
    data = load_labels(path)
    out_dir.mkdir(parents=True, exist_ok=True)
    valid = np.asarray(data["valid"], dtype=bool)
    mu0 = float(np.atleast_1d(data["mu"])[0])
    fig, ax = plt.subplots(figsize=(5.4, 3.6))
    if "min_friction" in data:
        m = data["min_friction"][valid]
        finite = m[np.isfinite(m)]
        ax.hist(finite, bins=40, color="0.4")
        mu_max = f" ≤ {float(data['mu_max']):g}" if "mu_max" in data else ""
        ax.set_xlabel(
            f"least μ for force closure (dimensionless; {int(np.isinf(m).sum())} never close"
            f"{' at μ' + mu_max if mu_max else ''})"
        )
    else:
        ax.hist(data["epsilon"][valid], bins=40, color="0.4")
        ax.set_xlabel(f"ε (Ferrari–Canny) at μ = {mu0:g}")
    ax.set_ylabel("grasps (count)")
    title = f"{Path(str(data['mesh_path'])).name}: {int(valid.sum())} of {valid.size} grasps valid"
    if "reason" in data:
        counts = reason_counts(data["reason"])
        if counts:
            text = "not valid:\n" + "\n".join(f"{c}: {n}" for c, n in counts.items())
            ax.text(
                0.98,
                0.97,
                text,
                transform=ax.transAxes,
                ha="right",
                va="top",
                fontsize=7,
                bbox=dict(boxstyle="round", facecolor="white", alpha=0.8),
            )
    ax.set_title(title, fontsize=9)
    hist = out_dir / "labels_histogram.png"
    fig.savefig(hist, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    obj = sg.Object.from_file(str(data["mesh_path"]), scale=float(data["scale"]))
    tip = parse_fingertip(str(data["fingertip"]), str(data["profile"]))
    eps = np.where(valid, data["epsilon"], -1.0)
    best = np.argsort(-eps, kind="stable")[:n_best]
    titles = []
    for i in best:
        t = f"grasp {int(i)}: ε = {float(data['epsilon'][i]):.4g} at μ = {mu0:g}"
        if "min_friction" in data:
            t += f"\nleast μ = {float(data['min_friction'][i]):.4g}"
        titles.append(t)
    out = plot_grasps(
        obj,
        tip,
        data["poses"][best],
        float(data["depth"]),
        mu0,
        out_dir / "best_grasps.png",
        titles=titles,
        max_points=int(data["max_points"]) if "max_points" in data else DEFAULT_MAX_POINTS,
        edges=int(data["edges"]) if "edges" in data else DEFAULT_EDGES,
        suptitle=f"best {len(best)} grasps by ε",
        dpi=dpi,
    )
    return [hist, out]
