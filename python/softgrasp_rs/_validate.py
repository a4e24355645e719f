"""The Python layer's array coercion: numbers and arrays in, float64 out, or a clear error.

Range checks of the kernel's arguments live in the kernel; these only turn Python objects into
what the bindings take, raising :class:`~softgrasp_rs.errors.ArgumentError` or
:class:`~softgrasp_rs.errors.ArgumentTypeError` with the argument's name."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from softgrasp_rs.errors import ArgumentError, ArgumentTypeError


def as_float_array(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float64 array, or raise TypeError naming ``name``."""
    try:
        arr = np.asarray(value)
    except Exception as exc:  # pragma: no cover - numpy raises many kinds here
        raise ArgumentTypeError(f"{name} must be a number or an array of numbers: {exc}") from None
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.floating)
        or np.issubdtype(arr.dtype, np.integer)
        or arr.dtype == np.bool_
    ):
        raise ArgumentTypeError(f"{name} must be real numbers, got dtype {arr.dtype}")
    return np.asarray(arr, dtype=np.float64, order="C")


def finite(name: str, arr: NDArray[np.float64]) -> NDArray[np.float64]:
    """Raise ValueError if ``arr`` holds NaN or infinity."""
    if not np.all(np.isfinite(arr)):
        raise ArgumentError(f"{name} must be finite (got NaN or inf)")
    return arr


def non_negative(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a finite float64 array, rejecting negatives."""
    arr = finite(name, as_float_array(name, value))
    if np.any(arr < 0):
        raise ArgumentError(f"{name} must be >= 0, got min {arr.min()}")
    return arr


def positive(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a finite float64 array, rejecting values <= 0."""
    arr = finite(name, as_float_array(name, value))
    if np.any(arr <= 0):
        raise ArgumentError(f"{name} must be > 0, got min {arr.min()}")
    return arr


def scalar(name: str, value: ArrayLike) -> float:
    """Return ``value`` as a Python float, rejecting arrays of one or more dimensions."""
    arr = as_float_array(name, value)
    if arr.ndim != 0:
        raise ArgumentError(f"{name} must be a single number, got an array of shape {arr.shape}")
    return float(arr)


def real(name: str, value: object) -> float:
    """``value`` as a Python float (TypeError naming ``name`` unless a real number; the
    kernel checks its range, NaN and infinity included)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ArgumentTypeError(f"{name} must be a real number, got {type(value).__name__}")
    return float(value)


class _NotAnInteger(ArgumentTypeError, ArgumentError):
    """A count that is not an integer: an ArgumentTypeError, and an ArgumentError too, since
    several counts refused it as a ValueError before they shared :func:`integer`."""


def integer(name: str, value: object, minimum: int) -> int:
    """``value`` as a Python int: integers and NumPy integers (bools refused, as a TypeError
    that is also a ValueError), ``minimum`` or more (ValueError)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise _NotAnInteger(f"{name} must be an integer, got {type(value).__name__}")
    if value < minimum:
        raise ArgumentError(f"{name} must be an integer >= {minimum}, got {int(value)}")
    return int(value)


def broadcast(**arrays: ArrayLike) -> tuple[tuple[int, ...], list[NDArray[np.float64]]]:
    """The named arguments as float64 arrays (TypeError naming a non-number), broadcast
    together (ValueError if they do not): their shape, and each one flattened C-contiguous,
    in the order given."""
    as_float = [as_float_array(name, value) for name, value in arrays.items()]
    try:
        b = np.broadcast_arrays(*as_float)
    except ValueError as exc:
        raise ArgumentError(f"arguments do not broadcast together: {exc}") from None
    return b[0].shape, [np.ascontiguousarray(x.ravel(), dtype=np.float64) for x in b]
