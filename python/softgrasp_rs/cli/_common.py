"""What the sub-commands share: the progress bar, the overwrite guard, file-type checks."""

from __future__ import annotations

import argparse
import sys
import time
import zipfile
from pathlib import Path
from typing import Any

from softgrasp_rs.errors import ArgumentError


class Progress:
    """A progress bar with rate and ETA on stderr: tqdm's when the ``progress`` extra is
    installed, else one line rewritten in place. Call it as ``progress(done, total)``."""

    def __init__(self, what: str, total: int, *, enabled: bool = True, unit: str = "grasp"):
        self.what, self.total, self.enabled, self.unit = what, int(total), enabled, unit
        self.bar: Any = None
        self.start = time.perf_counter()
        self.last = -1.0
        if not enabled:
            return
        try:
            from tqdm import tqdm
        except ModuleNotFoundError:
            return
        self.bar = tqdm(total=self.total, desc=what, unit=unit, unit_scale=True, file=sys.stderr)

    def __call__(self, done: int, total: int | None = None) -> None:
        if not self.enabled:
            return
        if self.bar is not None:
            self.bar.n = int(done)
            self.bar.refresh()
            return
        now = time.perf_counter()
        if done < self.total and now - self.last < 0.5:
            return
        self.last = now
        elapsed = now - self.start
        eta = elapsed / done * (self.total - done) if done else float("nan")
        print(
            f"\r{self.what}: {done}/{self.total} {self.unit}s, {elapsed:.0f} s elapsed, "
            f"ETA {eta:.0f} s",
            end="",
            file=sys.stderr,
        )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.enabled:
            print(file=sys.stderr)


def add_max_gib(parser: argparse.ArgumentParser, text: str) -> None:
    """The option ``--max-gib`` (help ``text``): the memory limit of a command's arrays, by
    default the library's (:data:`softgrasp_rs.sweep.DEFAULT_MAX_BYTES`)."""
    from softgrasp_rs.sweep import DEFAULT_MAX_BYTES

    parser.add_argument("--max-gib", type=float, default=DEFAULT_MAX_BYTES / 2**30, help=text)


def add_n_points(parser: argparse.ArgumentParser, default: int, text: str) -> None:
    """The option ``--n-points`` (help ``text``, then the default): patch points per finger
    of the set-of-cones models, by default the command's library default ``default``."""
    parser.add_argument("--n-points", type=int, default=default, help=f"{text} (default {default})")


def refuse_overwrite(path: Path, force: bool, flag: str = "--out") -> None:
    """``ValueError`` if ``path`` (or ``path.npz``, which NumPy writes for a name without the
    suffix) exists and ``force`` is not set: no silent overwrite."""
    written = path if path.suffix == ".npz" else path.with_name(path.name + ".npz")
    if (path.exists() or written.exists()) and not force:
        raise ArgumentError(
            f"{flag} {path} exists: pass --force to overwrite it, or another {flag}"
        )


def npz_members(path: Path, what: str) -> dict[str, tuple[tuple[int, ...], str]]:
    """The arrays of the ``.npz`` file ``path`` as ``{name: (shape, dtype)}``, read from the
    headers alone (nothing is loaded); a one-line ``ValueError`` when it is not one."""
    import numpy as np

    if not path.is_file():
        raise ArgumentError(f"no such {what}: {path}")
    if not zipfile.is_zipfile(path):
        raise ArgumentError(f"{path}: not a {what} (expected a .npz NumPy archive)")
    out: dict[str, tuple[tuple[int, ...], str]] = {}
    with zipfile.ZipFile(path) as z:
        for name in z.namelist():
            if not name.endswith(".npy"):
                continue
            with z.open(name) as f:
                try:
                    version = np.lib.format.read_magic(f)
                    read = (
                        np.lib.format.read_array_header_1_0
                        if version == (1, 0)
                        else np.lib.format.read_array_header_2_0
                    )
                    header = read(f)
                except ValueError as exc:
                    raise ArgumentError(f"{path}: {name} is not a NumPy array: {exc}") from None
            shape, _, dtype = header
            out[name[: -len(".npy")]] = (tuple(shape), str(dtype))
    return out
