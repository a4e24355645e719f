"""``softgrasp plot FILE``: PNG figures from a sweep file (``softgrasp sweep`` or
:meth:`softgrasp_rs.sweep.SweepResult.save`) or a label file (``softgrasp grasp``: the
least-μ histogram and the best grasps on the mesh); the figures are
:mod:`softgrasp_rs.plot`'s."""

from __future__ import annotations

import argparse
from pathlib import Path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``softgrasp plot``."""
    parser.add_argument(
        "file", type=Path, help="a .npz file written by 'softgrasp sweep' or 'softgrasp grasp'"
    )
    parser.add_argument(
        "--out-dir", type=Path, default=Path("."), help="folder for the PNGs (default: .)"
    )
    parser.add_argument("--dpi", type=int, default=150, help="resolution (default 150)")


def run(args: argparse.Namespace) -> int:
    """Write the figures; exit status 0."""
    import numpy as np

    from softgrasp_rs.plot import plot_labels, write_figures

    with np.load(args.file, allow_pickle=False) as f:
        labels = "valid" in f.files and "poses" in f.files
    draw = plot_labels if labels else write_figures
    for p in draw(args.file, args.out_dir, args.dpi):
        print(f"wrote {p}")
    return 0
