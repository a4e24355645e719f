"""What the Drake benchmarks share: their provenance record (command, date, versions)."""

from __future__ import annotations

import datetime as dt
import os
import platform
import subprocess
from typing import Any

import softgrasp_rs as sg


def git_commit() -> str:
    """The short commit of this checkout, or "unknown"."""
    try:
        here = os.path.dirname(os.path.abspath(__file__))
        return subprocess.check_output(
            ["git", "rev-parse", "--short", "HEAD"], cwd=here, text=True
        ).strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def now() -> str:
    """The UTC time, to the second, ISO 8601."""
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")


def provenance(command: str, settings: dict[str, Any], *, drake: bool = True) -> dict[str, Any]:
    """The provenance of a results file: the command, date, package version and commit,
    Drake's version (``drake=True``), Python, machine and the run's ``settings``."""
    out: dict[str, Any] = {
        "command": command,
        "date": now(),
        "softgrasp_rs": sg.__version__,
        "git_commit": git_commit(),
    }
    if drake:
        from softgrasp_rs import sim

        out["drake"] = sim.drake_version()
    out |= {
        "python": platform.python_version(),
        "machine": f"{platform.machine()}, {os.cpu_count()} cpus",
        "settings": settings,
    }
    return out
