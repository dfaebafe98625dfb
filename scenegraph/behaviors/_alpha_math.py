"""The arithmetic of Java3D ``Alpha``, ported step for step in float32.

Java3D's ``Alpha`` keeps every duration as a ``float`` of seconds and
evaluates ``value(long)`` in ``float`` arithmetic, left to right.  Each
expression here is the Java expression with the same operand order, on
``numpy.float32`` scalars (IEEE single precision, round to nearest, as Java's
``float``), so the results are bit-identical to Java3D's.  The Java casts are
ported too: ``(float)`` of a ``long`` rounds once to nearest-even
(:func:`long_to_float`), ``(int)``/``(long)`` of a ``float`` truncate toward
zero, give 0 for NaN and saturate (:func:`float_to_int`, :func:`float_to_long`),
and ``long`` arithmetic wraps at 64 bits (:func:`wrap_long`).
"""

from __future__ import annotations

import math
import operator

import numpy as np

from ..exceptions import IllegalArgumentException

__all__ = [
    "F", "MS", "ramp", "mfmod", "long_to_float", "float_to_int", "float_to_long", "wrap_long",
    "INT_MIN", "INT_MAX", "LONG_MIN", "LONG_MAX", "java_int", "java_long", "java_time", "seconds",
    "clamp_ramp", "positive_time",
]

F = np.float32
#: Java's ``.001f`` (the ms-to-seconds factor).
MS = F(0.001)
THOUSAND = F(1000.0)
HALF = F(0.5)
ONE = F(1.0)
TWO = F(2.0)
SIX = F(6.0)
ZERO = F(0.0)
#: Java3D's "work around for bug 4308308": the ramp used for a zero ramp of an INC|DEC alpha.
TINY_RAMP = F(0.00001)

INT_MIN, INT_MAX = -(1 << 31), (1 << 31) - 1
LONG_MIN, LONG_MAX = -(1 << 63), (1 << 63) - 1


def wrap_long(n: int) -> int:
    """A Python int wrapped to a Java ``long`` (two's complement, 64 bits), as Java's overflow does."""
    n &= (1 << 64) - 1
    return n - (1 << 64) if n >= 1 << 63 else n


def long_to_float(n: int) -> np.float32:
    """Java's ``(float)`` of a ``long``: one rounding to nearest-even (no detour through double)."""
    magnitude = abs(n)
    shift = magnitude.bit_length() - 24
    if shift > 0:
        q, r = divmod(magnitude, 1 << shift)
        half = 1 << (shift - 1)
        if r > half or (r == half and q & 1):
            q += 1
        magnitude = q << shift
    return F(-float(magnitude) if n < 0 else float(magnitude))


def _float_to_integer(x: np.float32, low: int, high: int) -> int:
    if math.isnan(x):
        return 0
    if math.isinf(x):
        return high if x > 0 else low
    return min(high, max(low, int(x)))


def float_to_int(x: np.float32) -> int:
    """Java's ``(int)`` of a ``float``: toward zero, NaN gives 0, saturating at Integer.MIN/MAX_VALUE."""
    return _float_to_integer(x, INT_MIN, INT_MAX)


def float_to_long(x: np.float32) -> int:
    """Java's ``(long)`` of a ``float``: toward zero, NaN gives 0, saturating at Long.MIN/MAX_VALUE."""
    return _float_to_integer(x, LONG_MIN, LONG_MAX)


def mfmod(a: np.float32, b: np.float32) -> np.float32:
    """Java3D ``Alpha.mfmod(float a, float b)``: the float remainder Alpha loops with."""
    ta, tb = a, b
    if tb < ZERO:
        tb = -tb
    if ta < ZERO:
        ta = -ta
    fmint = float_to_int(ta / tb)
    fm = ta - F(fmint) * tb
    if a < ZERO:
        return b - fm
    return fm


def ramp(dt: np.float32, duration: np.float32, ramp_duration: np.float32) -> np.float32:
    """The accelerated 0-to-1 ramp of ``Alpha.value(long)`` (constant acceleration, cruise, deceleration).

    ``a1 = 1/(D*R - R*R)``; the three branches of Java3D's code, same operand order.
    """
    r = ramp_duration
    a1 = ONE / (duration * r - r * r)
    if dt < r:
        return HALF * a1 * dt * dt
    if dt < duration - r:
        return HALF * a1 * r * r + (dt - r) * a1 * r
    return a1 * r * r + (duration - TWO * r) * a1 * r - HALF * a1 * (duration - dt) * (duration - dt)


def alpha_value(t: np.float32, mode: int, loop: int, stop: np.float32, trig: np.float32,
                phase: np.float32, inc: np.float32, inc_ramp: np.float32, at_one: np.float32,
                dec: np.float32, dec_ramp: np.float32, at_zero: np.float32) -> np.float32:
    """Java3D ``Alpha.value(long)`` after its first line: ``t`` is the float32 seconds since the start time.

    ``inc_ramp``/``dec_ramp`` are the clamped ramps (``incAlphaRampInternal``,
    ``decAlphaRampInternal``), ``stop`` is ``stopTime``.
    """
    increasing = (mode & 1) != 0
    decreasing = (mode & 2) != 0
    if increasing and not decreasing:
        # Case of {constantly} moving forward, snap back, forward again
        if t <= trig + phase:
            return ZERO
        if loop != -1 and t >= stop:
            return ONE
        if inc_ramp == ZERO:
            alpha = mfmod((t - trig - phase) + SIX * (inc + at_one), (inc + at_one)) / inc
            return ONE if alpha > ONE else alpha
        dt = mfmod((t - trig - phase) + SIX * (inc + at_one), (inc + at_one))
        if dt >= inc:
            return ONE
        return ramp(dt, inc, inc_ramp)
    if decreasing and not increasing:
        # Case of {constantly} moving backward, snap forward, backward again
        if t <= trig + phase:
            return ONE
        if loop != -1 and t >= stop:
            return ZERO
        if dec_ramp == ZERO:
            alpha = mfmod((t - trig - phase) + SIX * (dec + at_zero), (dec + at_zero)) / dec
            if alpha > ONE:
                return ZERO
            return ONE - alpha
        dt = mfmod((t - trig - phase) + SIX * (dec + at_zero), (dec + at_zero))
        if dt >= dec:
            return ZERO
        return ONE - ramp(dt, dec, dec_ramp)
    if increasing and decreasing:
        # Case of {oscillating} increasing and decreasing alpha; a finished alpha ends at zero
        if t <= trig + phase:
            return ZERO
        if loop != -1 and t >= stop:
            return ZERO
        period = inc + at_one + dec + at_zero
        if inc_ramp == ZERO and dec_ramp == ZERO:
            dt = mfmod(t - trig - phase + SIX * period, period)
            alpha = dt / inc
            if alpha < ONE:
                return alpha
            dt = dt - inc
            if dt < at_one:
                return ONE
            dt = dt - at_one
            alpha = dt / dec
            return ONE - alpha if alpha < ONE else ZERO
        r = inc_ramp if inc_ramp != ZERO else TINY_RAMP
        dt = mfmod(t - trig - phase + SIX * period, period)
        if dt <= inc:
            return ramp(dt, inc, r)
        if dt <= inc + at_one:
            return ONE
        if dt >= inc + at_one + dec:
            return ZERO
        dt = dt - (inc + at_one)
        r = dec_ramp if dec_ramp != ZERO else TINY_RAMP
        return ONE - ramp(dt, dec, r)
    return ZERO


# -- Java parameters ---------------------------------------------------------------------------
def _integer(value, what: str, low: int, high: int, kind: str) -> int:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{what}: expects a Java {kind}, got bool {value!r}")
    try:
        n = operator.index(value)
    except TypeError:
        if isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer():
            n = int(value)
        else:
            raise TypeError(
                f"{what}: expects a Java {kind} (an integer), got {type(value).__name__} {value!r}"
            ) from None
    if not low <= n <= high:
        raise IllegalArgumentException(f"{what}: {n} is outside the range of a Java {kind}")
    return n


def java_long(value, what: str) -> int:
    """A Java ``long`` parameter: an integer (or an integral float) in Java's range."""
    return _integer(value, what, LONG_MIN, LONG_MAX, "long")


def java_int(value, what: str) -> int:
    """A Java ``int`` parameter: an integer (or an integral float) in Java's range."""
    return _integer(value, what, INT_MIN, INT_MAX, "int")


def java_time(value, what: str) -> int:
    """A time in ms as a Java long: ints as they are, floats floored to whole ms."""
    if isinstance(value, (float, np.floating)) and not isinstance(value, bool):
        if not math.isfinite(value):
            raise IllegalArgumentException(f"{what}: a time must be finite, got {value!r}")
        value = math.floor(value)
    return java_long(value, what)


def seconds(ms: int) -> np.float32:
    """Java3D's ``(float) ms * .001f``."""
    return long_to_float(ms) * MS


def clamp_ramp(ramp: np.float32, duration: np.float32) -> np.float32:
    """Java3D's ramp clamp: ``if (ramp > 0.5f * duration) ramp = 0.5f * duration``."""
    half = HALF * duration
    return half if ramp > half else ramp


def positive_time(time, what: str) -> int:
    """A time for ``pause(long)``/``resume(long)``: Java3D refuses time <= 0 ("Alpha: time <= 0")."""
    at = java_time(time, what)
    if at <= 0:
        raise IllegalArgumentException("Alpha: time <= 0")
    return at
