"""Java ``float`` / ``double`` scalar semantics for javax.vecmath and Transform3D.

``(float) x`` rounding, division and ``Math.sqrt``/``sin``/``cos``/``acos`` that return
NaN/Infinity where Python raises, and the argument checks every vecmath setter uses.
"""

from __future__ import annotations

import math
import numbers
import struct

import numpy as np

_F32 = struct.Struct("<f")
_NAN = float("nan")
_INF = float("inf")


def f32(value: float) -> float:
    """``(float) value`` in Java: round a double to the nearest float32."""
    try:
        return _F32.unpack(_F32.pack(value))[0]
    except OverflowError:
        return math.copysign(_INF, value)


def jdiv(a: float, b: float) -> float:
    """Java double division: x/0 is +-Infinity and 0/0 is NaN instead of an exception."""
    try:
        return a / b
    except ZeroDivisionError:
        if a != a or a == 0.0:
            return _NAN
        return math.copysign(_INF, a) * math.copysign(1.0, b)


def jsqrt(value: float) -> float:
    """``Math.sqrt``: NaN for a negative argument instead of an exception."""
    return math.sqrt(value) if value >= 0.0 else _NAN


def jsin(a: float) -> float:
    """``Math.sin``: NaN for an infinite argument instead of an exception."""
    return math.sin(a) if math.isfinite(a) else _NAN


def jcos(a: float) -> float:
    """``Math.cos``: NaN for an infinite argument instead of an exception."""
    return math.cos(a) if math.isfinite(a) else _NAN


def jacos(a: float) -> float:
    """``Math.acos``: NaN outside [-1, 1] instead of an exception."""
    return math.acos(a) if -1.0 <= a <= 1.0 else _NAN


def jmax(a: float, b: float) -> float:
    return a if a > b else b


# The numbers the fast paths take as they are: Python's (not bool) and numpy's float64 (a float subclass,
# so float() of it is exact; what indexing a float64 array hands user code).
_PLAIN = frozenset({float, int, np.float64})


def jmin(a: float, b: float) -> float:
    return a if a < b else b


def as_float(value, what: str) -> float:
    """One number as a Python float; TypeError naming ``what`` otherwise."""
    if type(value) is float:
        return value
    if isinstance(value, numbers.Real) and not isinstance(value, (str, bytes)):
        return float(value)
    if isinstance(value, np.ndarray) and value.shape == () and value.dtype.kind in "biuf":
        return float(value)
    raise TypeError(f"{what} must be a number, got {type(value).__name__} {value!r}")


def to_floats(value, n: int, what: str, *, finite: bool = False) -> tuple:
    """``value`` as a tuple of ``n`` floats.

    Accepts a vecmath tuple/matrix, a Transform3D (n=16), any sequence of
    numbers or a numpy array of shape ``(n,)`` (or ``(k, k)`` with ``k*k == n``).
    Raises TypeError (not a sequence / not numbers) or ValueError (wrong length,
    or a NaN/Infinity when ``finite`` is true); the message names ``what``.
    """
    vals = getattr(value, "_v", None)
    if vals is not None and len(vals) == n:
        out = tuple(vals)
    elif type(value) in (list, tuple) and len(value) == n and all(type(v) in _PLAIN for v in value):
        out = tuple(map(float, value))
    else:
        out = _to_floats_slow(value, n, what)
    if finite and not all(math.isfinite(v) for v in out):
        raise ValueError(f"{what} must be finite numbers, got {out}")
    return out


def _to_floats_slow(value, n, what):
    if isinstance(value, (str, bytes)) or isinstance(value, numbers.Number) or value is None:
        raise TypeError(f"{what} must be a sequence of {n} numbers, got {type(value).__name__} {value!r}")
    flat = getattr(value, "_a", None)
    if flat is None:
        flat = getattr(value, "_m", None)
    try:
        arr = np.asarray(value if flat is None else flat, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be a sequence of {n} numbers, got {value!r}") from exc
    k = math.isqrt(n)
    if arr.shape != (n,) and not (k * k == n and arr.shape == (k, k)):
        got = f"shape {arr.shape}" if arr.ndim != 1 else f"{arr.shape[0]} components"
        raise ValueError(f"{what} must have {n} components, got {got}")
    return tuple(arr.ravel().tolist())
