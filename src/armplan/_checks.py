"""Input checks shared by the value types and the robot model (private)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import NonFiniteError, ShapeError

Shape = Sequence[int | None]


def numeric(value: ArrayLike, name: str) -> NDArray[np.float64]:
    """``value`` as a float64 array of any shape; ShapeError naming ``name`` if it is not
    numbers (a string, a mapping, ragged lists)."""
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ShapeError(f"{name} must be numbers, got {_short(value)}: {exc}") from None


def _short(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def as_array(value: ArrayLike, shape: Shape, name: str) -> NDArray[np.float64]:
    """Return ``value`` as a float64 array of ``shape`` (``None`` = any size), checked finite.

    Raises:
        ShapeError: the array does not have the expected shape.
        NonFiniteError: the array holds NaN or infinity.
    """
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ShapeError(f"{name} must be numeric with shape {_fmt(shape)}: {exc}") from None
    if arr.ndim != len(shape) or not _shape_matches(arr.shape, shape):
        raise ShapeError(f"{name} must have shape {_fmt(shape)}, got {arr.shape}")
    # small arrays (configurations, poses) are checked in pure Python: numpy's reductions cost
    # ~2 µs each, more than the forward kinematics they guard
    finite = (
        all(map(math.isfinite, arr.ravel().tolist()))
        if arr.size <= 64
        else bool(np.isfinite(arr).all())
    )
    if not finite:
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        where = f"{name}[{', '.join(map(str, bad))}]"
        raise NonFiniteError(f"{name} must be finite, got {where} = {float(arr[bad])}")
    return arr


def _shape_matches(actual: tuple[int, ...], wanted: Shape) -> bool:
    for got, want in zip(actual, wanted, strict=True):
        if want is not None and got != want:
            return False
    return True


def frozen(arr: NDArray[np.float64]) -> NDArray[np.float64]:
    """Return a read-only copy of ``arr``."""
    out = np.array(arr, dtype=np.float64, copy=True)
    out.setflags(write=False)
    return out


def _fmt(shape: Shape) -> str:
    inner = ", ".join("N" if s is None else str(s) for s in shape)
    return f"({inner},)" if len(shape) == 1 else f"({inner})"
