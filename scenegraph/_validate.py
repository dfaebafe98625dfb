"""Checks for NaN and infinity, shared by every setter that takes floats.

Java3D stores a NaN or an infinity wherever it takes a float or a double and
leaves the result undefined: the shape renders black, vanishes, or the
renderer fails frames later in the words of a dependency.  This library
refuses such values at the call that receives them, with an
:class:`~scenegraph.exceptions.IllegalArgumentException` naming the call,
the parameter or array, and (for arrays) the first bad element.

A Java ``float`` parameter is checked *after* rounding to float32, as Java's
cast would round it: ``1e39`` is finite as a double but infinite as a float.
"""

from __future__ import annotations

import math

import numpy as np

from .exceptions import IllegalArgumentException

__all__ = ["check_finite_rows", "finite_double", "finite_float", "finite_floats", "to_float32"]


def to_float32(values) -> np.ndarray:
    """``values`` as a float32 array, as Java's ``(float)`` cast rounds them (overflow gives infinity)."""
    with np.errstate(over="ignore"):
        return np.asarray(values, dtype=np.float64).astype(np.float32)


_F32_MAX = float(np.finfo(np.float32).max)


def _surely_finite(rows: np.ndarray, float32: bool) -> bool:
    """Fast path: the sum of squares (a BLAS dot) is finite and bounds every ``|x|``.

    NaN and infinities propagate into the sum; a sum that overflows only
    sends the caller to the exact element-wise test.
    """
    flat = rows.reshape(-1)
    with np.errstate(over="ignore", invalid="ignore"):
        total = float(np.dot(flat, flat))
    return math.isfinite(total) and (not float32 or math.sqrt(total) <= _F32_MAX)


def check_finite_rows(rows, what: str, noun: str, start: int = 0, *, float32: bool = False) -> None:
    """Raise IllegalArgumentException if ``rows`` holds a NaN or an infinity.

    ``rows`` is an ``(n, width)`` or ``(n,)`` array of elements (vertices,
    colours...); the message names ``what`` (the call or array), ``noun`` and
    the first bad element's number, ``start + i``, and its values.  With
    ``float32`` the values are tested as float32 (what Java stores and GL
    draws), so a finite double past float32's range counts as infinite.
    Integer arrays pass without a look.
    """
    rows = np.asarray(rows)
    if rows.dtype.kind != "f" or rows.size == 0 or _surely_finite(rows, float32):
        return
    bad = ~np.isfinite(to_float32(rows) if float32 and rows.dtype != np.float32 else rows)
    if not bad.any():
        return
    i = int(np.argwhere(bad)[0][0])
    tested = "; tested as float32" if float32 else ""
    values = np.atleast_1d(rows[i]).tolist()
    raise IllegalArgumentException(
        f"{what}: {noun} {start + i} {values} is not finite (NaN or infinity{tested})"
    )


def finite_floats(values, what: str) -> tuple[float, ...]:
    """Java ``float`` values (a Color3f, Point3f, Vector3f ...): rounded to float32, all finite."""
    rounded = to_float32(values).tolist()
    if not all(math.isfinite(v) for v in rounded):
        shown = tuple(float(v) for v in values)
        raise IllegalArgumentException(f"{what}: {shown} is not finite as Java floats (NaN or infinity)")
    return tuple(rounded)


def finite_float(value: float, what: str) -> float:
    """One Java ``float`` parameter: rounded to float32 and finite."""
    rounded = float(to_float32(value))
    if not math.isfinite(rounded):
        raise IllegalArgumentException(
            f"{what}: {float(value)!r} is not finite as a Java float (NaN or infinity)"
        )
    return rounded


def finite_double(value: float, what: str) -> float:
    """One Java ``double`` parameter: a finite float."""
    value = float(value)
    if not math.isfinite(value):
        raise IllegalArgumentException(f"{what}: {value!r} is not finite (NaN or infinity)")
    return value
