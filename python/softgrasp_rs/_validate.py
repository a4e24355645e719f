"""Argument checks shared by the Python layer: clear ValueError/TypeError messages."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def as_float_array(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a float64 array, or raise TypeError naming ``name``."""
    try:
        arr = np.asarray(value)
    except Exception as exc:  # pragma: no cover - numpy raises many kinds here
        raise TypeError(f"{name} must be a number or an array of numbers: {exc}") from None
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.floating)
        or np.issubdtype(arr.dtype, np.integer)
        or arr.dtype == np.bool_
    ):
        raise TypeError(f"{name} must be real numbers, got dtype {arr.dtype}")
    return np.asarray(arr, dtype=np.float64, order="C")


def finite(name: str, arr: NDArray[np.float64]) -> NDArray[np.float64]:
    """Raise ValueError if ``arr`` holds NaN or infinity."""
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (got NaN or inf)")
    return arr


def non_negative(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a finite float64 array, rejecting negatives."""
    arr = finite(name, as_float_array(name, value))
    if np.any(arr < 0):
        raise ValueError(f"{name} must be >= 0, got min {arr.min()}")
    return arr


def positive(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """Return ``value`` as a finite float64 array, rejecting values <= 0."""
    arr = finite(name, as_float_array(name, value))
    if np.any(arr <= 0):
        raise ValueError(f"{name} must be > 0, got min {arr.min()}")
    return arr


def scalar(name: str, value: ArrayLike) -> float:
    """Return ``value`` as a Python float, rejecting arrays of one or more dimensions."""
    arr = as_float_array(name, value)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a single number, got an array of shape {arr.shape}")
    return float(arr)


def real(name: str, value: object) -> float:
    """``value`` as a Python float (TypeError naming ``name`` unless a real number; the
    kernel checks its range, NaN and infinity included)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    return float(value)
