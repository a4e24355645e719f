"""The exceptions of softgrasp_rs: every error the package raises is a SoftgraspError.

Each class also is the built-in exception it refines, so ``except ValueError`` keeps working:

- :class:`SoftgraspError`: the base of them all (``except SoftgraspError`` catches anything
  the package raises about its arguments or data).
- :class:`ArgumentError`: a value outside its domain (a :class:`ValueError`); the message
  says which argument, what was wrong and what is allowed. The kernel's checks raise it.
- :class:`ArgumentTypeError`: an argument of the wrong type (a :class:`TypeError`): not a
  number, not an int, not an :class:`~softgrasp_rs.Object`, ...
- :class:`TooLargeError`: a request refused *before* anything is allocated because its
  output (a patch, a sweep grid, a θ_max map) would be too large. It is an
  :class:`ArgumentError` and a :class:`MemoryError`.
- :data:`GridTooLargeError`: the former name of :class:`TooLargeError` for sweeps, the same
  class.
- :class:`softgrasp_rs.thesis_data.ThesisDataError`: a malformed raw-data CSV file (a
  ValueError naming the file and line), also a :class:`SoftgraspError`.

Ctrl-C during a long call raises the built-in :class:`KeyboardInterrupt` (not an error).

This module imports nothing from the package (the kernel raises these classes by importing
them from here, so ``except`` clauses and the kernel name the same classes).
"""

from __future__ import annotations

__all__ = [
    "ArgumentError",
    "ArgumentTypeError",
    "GridTooLargeError",
    "SoftgraspError",
    "TooLargeError",
]


class SoftgraspError(Exception):
    """Base of every exception softgrasp_rs raises."""


class ArgumentError(SoftgraspError, ValueError):
    """An argument outside its domain; the message says which, what was wrong and what is
    allowed (a ValueError)."""

    __module__ = "softgrasp_rs.errors"


class ArgumentTypeError(SoftgraspError, TypeError):
    """An argument of the wrong type: not a number, not an int, not a softgrasp_rs object
    (a TypeError)."""

    __module__ = "softgrasp_rs.errors"


class TooLargeError(ArgumentError, MemoryError):
    """A request refused before allocating: its output (a patch, a grid) would be too large.

    An ArgumentError (so a ValueError) and a MemoryError; the message says how large it would
    have been and which argument (``max_bytes``, ``n_points``, ...) limits it.
    """

    __module__ = "softgrasp_rs"


#: The same class as :class:`TooLargeError` (the sweep's former name for it).
GridTooLargeError = TooLargeError
