"""The ``softgrasp`` command line: ``softgrasp reproduce | sweep | plot | forces | grasp``.

Each sub-command lives in its own module of this package (``reproduce`` in
:mod:`softgrasp_rs.reproduce.cli`), which provides two functions:

- ``add_arguments(parser: argparse.ArgumentParser) -> None``
- ``run(args: argparse.Namespace) -> int``  (the exit status)

Degrees appear only here and in printed tables; the Python API speaks radians.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

#: sub-command -> (module implementing it, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "reproduce": (
        "softgrasp_rs.reproduce.cli",
        "recompute every derived number of the thesis from its raw data",
    ),
    "sweep": ("softgrasp_rs.cli.sweep", "force-closure sweep over a (theta, mu, s) grid"),
    "plot": (
        "softgrasp_rs.cli.plot",
        "PNG figures from a sweep file or a 'softgrasp grasp' label file",
    ),
    "forces": ("softgrasp_rs.cli.forces", "squeeze force and slip angle under each model"),
    "grasp": ("softgrasp_rs.cli.grasp", "label a grasp dataset on a mesh (set of cones)"),
}


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every option's default in ``--help``: appended as ``(default: X)`` unless the help
    text already says it."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        unset = action.default is None or action.default is False  # flags, no value
        if "default" in text.lower() or unset or action.default is argparse.SUPPRESS:
            return text
        return super()._get_help_string(action)


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every available sub-command."""
    parser = argparse.ArgumentParser(
        prog="softgrasp",
        description="Set-of-cones soft-finger grasp analysis (thesis: 'Incorporating contact "
        "area in soft finger grasp models').",
    )
    from softgrasp_rs import __version__

    parser.add_argument("--version", action="version", version=f"softgrasp_rs {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module_name, help_text) in COMMANDS.items():
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if exc.name is not None and exc.name.startswith("softgrasp_rs"):
                continue  # sub-command not available in this build
            raise
        p = sub.add_parser(
            name, help=help_text, description=help_text, formatter_class=HelpFormatter
        )
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``softgrasp`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "_run", None) is None:
        parser.print_help()
        return 2
    try:
        return int(args._run(args))
    except (ValueError, TypeError, OSError) as exc:
        print(f"softgrasp {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"softgrasp {args.command}: interrupted", file=sys.stderr)
        return 130
