"""``softgrasp sweep``: force-closure sweeps of the thesis's symmetric grasp, saved to a file.

With no arguments it sweeps the thesis scenario: R = 3 cm, θ 0–90° (1° steps), μ 0.05–1.5,
s 0–1 cm, every model, and marks the three fingertips of tables 3, 4 and 8 (PLA, 30A, 15A).
Degrees appear only here; the arrays in the file are in radians.

The ``.npz`` file holds, for the models ``models`` (in that order):

- ``force_closure`` bool (n_models, len θ, len μ, len s), ``theta`` (rad), ``mu``,
  ``arc_length``, ``radius``, ``n_points``;
- ``theta_max`` float64 (n_models, len μ, len s), radians (``tol`` for set-of-cones);
- ``fingertip_*``: the thesis fingertips' names, μ, arc lengths and measured slip angles (rad);
- ``complete`` (False after Ctrl-C: finished chunks are kept, ``cells_done`` per model).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from softgrasp_rs import thesis
from softgrasp_rs.cli._common import add_max_gib, add_n_points
from softgrasp_rs.errors import ArgumentError
from softgrasp_rs.plot import fingertip_arrays
from softgrasp_rs.sweep import (
    DEFAULT_N_POINTS,
    MODELS,
    THESIS_MODELS,
    check_size,
    sweep_partial,
    theta_max,
)

# The thesis's four models by default (its tables and figures; the kernel's table says which);
# the elastic patch, whose θ_max is eq. 19's, on request (``--models ...,elastic_patch``).
DEFAULT_MODELS: tuple[str, ...] = THESIS_MODELS


def _axis_spec(text: str) -> tuple[float, float, int]:
    parts = text.replace(",", " ").split()
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"expected 'START STOP NUM', got {text!r}")
    try:
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected numbers 'START STOP NUM', got {text!r}"
        ) from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"NUM must be >= 1, got {n}")
    return lo, hi, n


#: the grid's axes: flag, default (START, STOP, NUM) and help (the thesis scenario)
_AXES = (
    ("--theta-deg", (0.0, 90.0, 91), "contact angles in degrees (default: '0 90 91')"),
    ("--mu", (0.05, 1.5, 146), "friction coefficients (default: '0.05 1.5 146')"),
    (
        "--arc-length",
        (0.0, 1.0, 101),
        "contact arc lengths, unit of --radius (default: '0 1 101', cm)",
    ),
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``softgrasp sweep`` (defaults: the thesis scenario)."""
    for flag, default, text in _AXES:
        parser.add_argument(
            flag, type=_axis_spec, default=default, metavar="'START STOP NUM'", help=text
        )
    parser.add_argument(
        "--radius",
        type=float,
        default=thesis.RADIUS,
        help=f"object radius (default: the thesis's {thesis.RADIUS:g} cm)",
    )
    parser.add_argument(
        "--models",
        default=",".join(DEFAULT_MODELS),
        help=f"comma-separated models, some of {','.join(MODELS)} "
        f"(default: {','.join(DEFAULT_MODELS)})",
    )
    add_n_points(parser, DEFAULT_N_POINTS, "set-of-cones points per finger, arc ends included")
    parser.add_argument(
        "--tol-deg",
        type=float,
        default=1e-4,
        help="tolerance of set-of-cones theta_max, degrees (default 1e-4)",
    )
    parser.add_argument("--threads", type=int, default=None, help="kernel threads (default: all)")
    parser.add_argument("--out", type=Path, default=Path("sweep.npz"), help="output .npz file")
    parser.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    parser.add_argument(
        "--length-unit",
        default="cm",
        help="unit of --radius and --arc-length, written to the file for the figures' labels",
    )
    parser.add_argument(
        "--zarr",
        type=Path,
        default=None,
        metavar="PATH",
        help="also write force_closure chunk by chunk to a Zarr store (needs zarr)",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDR",
        help="Dask scheduler address (tcp://host:port): run the sweep on that cluster",
    )
    add_max_gib(parser, "refuse grids whose arrays exceed this many GiB (default 4)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def _linspace(spec: tuple[float, float, int], scale: float = 1.0) -> np.ndarray:
    lo, hi, n = spec
    return np.linspace(lo * scale, hi * scale, n)


class _Bar:
    """A tqdm progress bar over all models' cells, or nothing if tqdm is missing."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.bar: Any = None
        self.offset = 0
        if enabled:
            try:
                from tqdm import tqdm
            except ModuleNotFoundError:
                return
            self.bar = tqdm(total=total, unit="cell", unit_scale=True, file=sys.stderr)

    def model(self, offset: int) -> Any:
        self.offset = offset

        def update(done: int, total: int) -> None:
            if self.bar is not None:
                self.bar.n = self.offset + done
                self.bar.refresh()

        return update

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _fingertip_table(models: list[str], radius: float, n_points: int, tol: float) -> str:
    header = f"{'fingertip':<10}{'mu':>8}{'s':>7}{'slip':>7}" + "".join(f"{m:>14}" for m in models)
    lines = [header, "-" * len(header)]
    for tip in thesis.FINGERTIPS:
        row = f"{tip.name:<10}{tip.mu:>8.4f}{tip.arc_length:>7.3f}{tip.slip_angle_deg:>7.1f}"
        for m in models:
            t = theta_max([tip.mu], [tip.arc_length], radius, m, tol=tol, n_points=n_points)
            row += f"{math.degrees(t[0, 0]):>14.2f}"
        lines.append(row)
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Run the sweep, write the file, print a summary. Exit status 0 (130 after Ctrl-C)."""
    from softgrasp_rs.cli._common import refuse_overwrite

    refuse_overwrite(args.out, args.force)
    models = [m.strip() for m in args.models.split(",") if m.strip()]
    for m in models:
        if m not in MODELS:
            raise ArgumentError(f"unknown model {m!r}: expected some of {MODELS}")
    theta = _linspace(args.theta_deg, math.pi / 180)
    mu = _linspace(args.mu)
    s = _linspace(args.arc_length)
    tol = math.radians(args.tol_deg)
    shape = (theta.size, mu.size, s.size)
    n_cells = math.prod(shape)
    max_bytes = int(args.max_gib * 2**30)
    check_size((len(models), *shape), 1, max_bytes)
    check_size((len(models), mu.size, s.size), 8, max_bytes)
    fc = np.zeros((len(models), *shape), dtype=np.bool_)
    tmax = np.full((len(models), mu.size, s.size), np.nan)
    cells_done = np.zeros(len(models), dtype=np.int64)
    zgroup = _open_zarr(args.zarr, models, shape) if args.zarr is not None else None
    bar = _Bar(n_cells * len(models), not args.no_progress)
    interrupted: BaseException | None = None
    t0 = time.perf_counter()
    try:
        for i, m in enumerate(models):
            progress = bar.model(i * n_cells)
            if zgroup is not None or args.scheduler is not None:
                from softgrasp_rs.distributed import sweep_blocks

                done = sweep_blocks(
                    theta,
                    mu,
                    s,
                    args.radius,
                    m,
                    args.n_points,
                    fc[i],
                    scheduler=args.scheduler,
                    n_threads=args.threads,
                    progress=progress,
                    zarr_array=None if zgroup is None else zgroup[m],
                )
                cells_done[i] = done
                if done < n_cells:
                    interrupted = KeyboardInterrupt()
                    break
            else:
                res, interrupted = sweep_partial(
                    theta, mu, s, args.radius, m, args.n_points, args.threads, progress
                )
                fc[i] = res.force_closure
                cells_done[i] = res.cells_done
                if interrupted is not None:
                    break
            tmax[i] = theta_max(
                mu, s, args.radius, m, tol=tol, n_points=args.n_points, n_threads=args.threads
            )
    except KeyboardInterrupt as exc:
        interrupted = exc
    finally:
        bar.close()
    elapsed = time.perf_counter() - t0
    complete = interrupted is None
    if zgroup is not None:
        zgroup.attrs["complete"] = complete
    arrays: dict[str, Any] = dict(
        force_closure=fc,
        theta_max=tmax,
        models=np.array(models),
        theta=theta,
        mu=mu,
        arc_length=s,
        radius=np.float64(args.radius),
        n_points=np.int64(args.n_points),
        tol=np.float64(tol),
        complete=np.bool_(complete),
        cells_done=cells_done,
        length_unit=np.array(args.length_unit),
        **fingertip_arrays(),
    )
    np.savez_compressed(args.out, **arrays)
    out = args.out if str(args.out).endswith(".npz") else Path(f"{args.out}.npz")
    total_done = int(cells_done.sum())
    print(
        f"grid: theta {theta.size} x mu {mu.size} x s {s.size} = {n_cells:,} cells per model, "
        f"R = {args.radius:g}, models: {', '.join(models)}"
    )
    rate = total_done / elapsed if elapsed > 0 else float("inf")
    print(
        f"swept {total_done:,} cells and the theta_max maps in {elapsed:.2f} s "
        f"({rate:,.0f} cells/s)"
    )
    if not complete:
        print(f"interrupted: partial results saved to {out} (complete=False)", file=sys.stderr)
        return 130
    for i, m in enumerate(models):
        print(f"  {m:<13} force closure in {fc[i].mean():6.1%} of cells")
    print("theta_max at the thesis fingertips (degrees; slip = measured, table 4):")
    print(_fingertip_table(models, args.radius, args.n_points, tol))
    print(f"wrote {out}" + (f" and {args.zarr}" if args.zarr is not None else ""))
    return 0


def _open_zarr(path: Path, models: list[str], shape: tuple[int, int, int]) -> Any:
    try:
        import zarr
    except ModuleNotFoundError:
        raise ArgumentError(
            "--zarr needs the zarr package: pip install 'softgrasp_rs[zarr]'"
        ) from None
    group = zarr.open_group(str(path), mode="w")
    block = max(1, min(shape[0], (1 << 22) // max(1, shape[1] * shape[2])))
    for m in models:
        group.create_array(
            m, shape=shape, chunks=(block, shape[1], shape[2]), dtype=bool, fill_value=False
        )
    group.attrs["complete"] = False
    return group
