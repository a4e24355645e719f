"""The exceptions of softgrasp_rs, in one place.

Bad arguments raise the built-in :class:`ValueError` (a value outside its domain, with what
was wrong and what is allowed) or :class:`TypeError` (not a number, not an int, ...), from
the kernel or from the Python layer's array coercion alike. The package's own classes:

- :class:`SoftgraspError`: the base of every exception class defined here.
- :class:`InvalidInputError`: an argument the kernel refuses (outside its domain: NaN, a
  coordinate beyond ``MAX_COORDINATE``, an edge count above ``MAX_CONE_EDGES``, ...) or an
  impossible geometry. It is a :class:`ValueError`.
- :class:`TooLargeError`: a request refused *before* anything is allocated because its
  output (a patch, a sweep grid, a θ_max map) would be too large. It is both a
  :class:`ValueError` (a bad argument) and a :class:`MemoryError`.
- :data:`GridTooLargeError`: the former name of :class:`TooLargeError` for sweeps, the same
  class.
- :class:`softgrasp_rs.thesis_data.ThesisDataError`: a malformed raw-data CSV file (a
  ValueError naming the file and line), also a :class:`SoftgraspError`.

This module imports nothing from the package (the kernel raises :class:`TooLargeError` by
importing it from here).
"""

from __future__ import annotations

__all__ = ["GridTooLargeError", "InvalidInputError", "SoftgraspError", "TooLargeError"]


class SoftgraspError(Exception):
    """Base of the exception classes defined by softgrasp_rs."""


class InvalidInputError(SoftgraspError, ValueError):
    """An argument the kernel refuses, or an impossible geometry: a ValueError whose message
    says what was wrong and what is allowed."""


class TooLargeError(SoftgraspError, ValueError, MemoryError):
    """A request refused before allocating: its output (a patch, a grid) would be too large.

    Both a ValueError and a MemoryError; the message says how large it would have been and
    which argument (``max_bytes``, ``n_points``, ...) limits it.
    """

    __module__ = "softgrasp_rs"


#: The same class as :class:`TooLargeError` (the sweep's former name for it).
GridTooLargeError = TooLargeError
