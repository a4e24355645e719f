"""A progress callback that presses Ctrl-C: shared by the sweep and θ_max map tests."""

from __future__ import annotations

from collections.abc import Callable


def interrupt_after_first(calls: list[int]) -> Callable[[int, int], None]:
    """A progress callback recording each ``done`` in ``calls`` and raising KeyboardInterrupt
    at the first report after the start (``done > 0``)."""

    def progress(done: int, total: int) -> None:
        calls.append(done)
        if done > 0:
            raise KeyboardInterrupt

    return progress
