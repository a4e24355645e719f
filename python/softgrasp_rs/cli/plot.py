"""``softgrasp plot FILE``: PNG figures from a sweep file (``softgrasp sweep`` or
:meth:`softgrasp_rs.sweep.SweepResult.save`: θ_max against μ and the force-closure region) or
a label file (``softgrasp grasp``: the least-μ histogram with the counts of the reasons
grasps are not valid, and the best grasps on the mesh, one panel each); the figures are
:mod:`softgrasp_rs.plot`'s. Any other file is refused in one line saying what it is."""

from __future__ import annotations

import argparse
from pathlib import Path

from softgrasp_rs.errors import ArgumentError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``softgrasp plot``."""
    parser.add_argument(
        "file",
        type=Path,
        help="a .npz file written by 'softgrasp sweep' (a sweep) or 'softgrasp grasp' (labels)",
    )
    parser.add_argument("--out-dir", type=Path, default=Path("."), help="folder for the PNGs")
    parser.add_argument("--dpi", type=int, default=150, help="resolution, dots per inch")
    parser.add_argument(
        "--best", type=int, default=3, help="label files: how many best grasps to draw"
    )


def run(args: argparse.Namespace) -> int:
    """Write the figures; exit status 0."""
    from softgrasp_rs.plot import _npz, plot_labels, write_figures

    if args.best < 1:
        raise ArgumentError(f"--best must be >= 1, got {args.best}")
    data = _npz(args.file, "sweep or label file")
    if "valid" in data and "poses" in data:
        paths = plot_labels(args.file, args.out_dir, args.dpi, n_best=args.best)
    else:
        paths = write_figures(args.file, args.out_dir, args.dpi)
    for p in paths:
        print(f"wrote {p}")
    return 0
