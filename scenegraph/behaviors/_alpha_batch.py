"""Many Alphas evaluated at one clock time with numpy, bit-identical to :meth:`Alpha.value`.

:class:`AlphaBatch` snapshots the parameters of a list of Alphas into float32
arrays and evaluates Java3D's ``Alpha.value(long)``
(:func:`scenegraph.behaviors._alpha_math.alpha_value`) for all of them at once.
Every float32 expression is the scalar one with the same operands in the same
order (numpy's elementwise float32 array operations are IEEE single
operations, as are its float32 scalars); sub-expressions that do not depend on
the time (``trig + phase``, ``SIX * (inc + at_one)``, the ramp's ``a1`` ...)
are computed once in ``__init__`` with the very scalar expressions of the
scalar code.  The branches of the scalar code become masks (``np.where``),
taken in the scalar code's order.  What every mode shares (the elapsed time,
``mfmod``, the before-start and after-stop values) is computed for all lanes
at once; the last steps are grouped by case (mode, zero/non-zero ramps) in
``__init__``, so ``values`` computes only the branches that occur.

The Java casts are ported exactly:

* ``(float)(atTime - startTime)``: the long difference wraps at 64 bits (int64
  arithmetic) and is rounded once to float32 (:func:`_long_to_float`: exact
  in float64 below 2**53; above, the bits under the 53rd are folded into a
  sticky bit, so the final float64-to-float32 rounding is the single rounding
  of the exact value; when no difference exceeds 2**53, the float64 is exact
  without folding).  numpy's own int64-to-float32 cast is not guaranteed to
  round once.
* ``(int)`` of a float in ``mfmod``: toward zero, NaN gives 0, saturating at
  the int range, then back to float32 (``(float)Integer.MAX_VALUE`` is 2**31).

The snapshot is not updated when an Alpha changes: rebuild the batch when
:func:`scenegraph.behaviors.alpha.alpha_epoch` moves.
"""

from __future__ import annotations

import numpy as np

from . import _alpha_math as m

__all__ = ["AlphaBatch"]

_F32 = np.float32
_TWO53 = np.uint64(1 << 53)
_SHIFT = np.uint64(11)
_LOW11 = np.uint64((1 << 11) - 1)
_INT_LOW = _F32(-2147483648.0)   # (float)Integer.MIN_VALUE
_INT_HIGH = _F32(2147483648.0)   # (float)Integer.MAX_VALUE (rounds up to 2**31)

# The cases of Alpha.value(long) after the mode test; each has its own evaluator.
_NONE, _INC_LINEAR, _INC_RAMP, _DEC_LINEAR, _DEC_RAMP, _BOTH_LINEAR, _BOTH_RAMP = range(7)


def _long_to_float(n: np.ndarray) -> np.ndarray:
    """Java's ``(float)`` of each ``long`` of the int64 array ``n``: one rounding to nearest-even."""
    negative = n < 0
    bits = n.view(np.uint64)
    magnitude = np.where(negative, np.negative(bits), bits)      # |LONG_MIN| = 2**63 as uint64
    big = magnitude >= _TWO53
    if big.any():
        # Truncate to 53 bits with a sticky bit: the round and sticky bits of the float32 rounding
        # (bit L-25 and below, L >= 54) are kept, so rounding the result once gives RN(magnitude).
        folded = ((magnitude >> _SHIFT) | ((magnitude & _LOW11) != 0).astype(np.uint64)) << _SHIFT
        magnitude = np.where(big, folded, magnitude)
    value = magnitude.astype(np.float64).astype(_F32)           # exact, then one rounding
    return np.where(negative, -value, value)


def _mfmod(a, b, tb):
    """Java3D ``Alpha.mfmod(a, b)`` elementwise; ``tb`` is ``|b|`` as the scalar code makes it."""
    negative = a < m.ZERO
    ta = np.where(negative, -a, a)                               # -0.0 and NaN stay as they are
    q = ta / tb
    fmint = np.trunc(q)                                          # (int): toward zero ...
    fmint += m.ZERO                                              # ... (float)(int)-0.5f is +0.0, not -0.0
    np.minimum(fmint, _INT_HIGH, out=fmint)                      # ... saturating (NaN stays NaN here)
    np.maximum(fmint, _INT_LOW, out=fmint)
    fmint = np.where(q == q, fmint, m.ZERO)                      # (int)NaN == 0
    fm = ta - fmint * tb
    return np.where(negative, b - fm, fm)


def _ramp(dt, duration, c):
    """``_alpha_math.ramp`` elementwise; ``c`` holds its time-independent parts (see ``_ramp_constants``)."""
    r, half_a1, a1, first, d_minus_r, last = c
    accelerating = half_a1 * dt * dt
    cruising = first + (dt - r) * a1 * r
    decelerating = last - half_a1 * (duration - dt) * (duration - dt)
    return np.where(dt < r, accelerating, np.where(dt < d_minus_r, cruising, decelerating))


def _ramp_constants(duration, r):
    """The parts of ``ramp(dt, duration, r)`` that do not depend on ``dt``, by the scalar expressions."""
    a1 = m.ONE / (duration * r - r * r)
    half_a1 = m.HALF * a1
    return (half_a1, a1, m.HALF * a1 * r * r, duration - r, a1 * r * r + (duration - m.TWO * r) * a1 * r)


def _case(alpha) -> int:
    increasing = (alpha._mode & 1) != 0
    decreasing = (alpha._mode & 2) != 0
    if increasing and not decreasing:
        return _INC_LINEAR if alpha._inc_ramp_internal == m.ZERO else _INC_RAMP
    if decreasing and not increasing:
        return _DEC_LINEAR if alpha._dec_ramp_internal == m.ZERO else _DEC_RAMP
    if increasing and decreasing:
        if alpha._inc_ramp_internal == m.ZERO and alpha._dec_ramp_internal == m.ZERO:
            return _BOTH_LINEAR
        return _BOTH_RAMP
    return _NONE


def _array(values) -> np.ndarray:
    return np.array(values, dtype=_F32)


def _ramps(durations, ramps):
    """The float32 arrays of ``r`` and of the time-independent parts of ``ramp(dt, duration, r)``."""
    return (_array(ramps),) + tuple(_array(c) for c in zip(*(
        _ramp_constants(d, r) for d, r in zip(durations, ramps))))


def _span(alpha, case: int):
    """``inc + at_one``, ``dec + at_zero`` or ``inc + at_one + dec + at_zero``: the period mfmod loops by."""
    if case in (_INC_LINEAR, _INC_RAMP):
        return alpha._inc + alpha._at_one
    if case in (_DEC_LINEAR, _DEC_RAMP):
        return alpha._dec + alpha._at_zero
    if case in (_BOTH_LINEAR, _BOTH_RAMP):
        return alpha._inc + alpha._at_one + alpha._dec + alpha._at_zero
    return m.ONE                                                 # mode 0: the value is 0, dt unused


# (value before startTime + trigger + phase, value after the last loop) of each case
_ENDS = {_NONE: (m.ZERO, m.ZERO), _INC_LINEAR: (m.ZERO, m.ONE), _INC_RAMP: (m.ZERO, m.ONE),
         _DEC_LINEAR: (m.ONE, m.ZERO), _DEC_RAMP: (m.ONE, m.ZERO), _BOTH_LINEAR: (m.ZERO, m.ZERO),
         _BOTH_RAMP: (m.ZERO, m.ZERO)}


class _Group:
    """The lanes of one case: their indices and the per-lane constants of that case's last steps."""

    def __init__(self, case: int, lanes: list[int], group: list, count: int) -> None:
        self.case = case
        # None: the group is every lane in order, so no gather/scatter is needed
        self.index = None if len(lanes) == count else np.array(lanes, dtype=np.intp)
        if case in (_INC_LINEAR, _INC_RAMP):
            durations = [a._inc for a in group]
            self.duration = _array(durations)
            if case == _INC_RAMP:
                self.ramp = _ramps(durations, [a._inc_ramp_internal for a in group])
        elif case in (_DEC_LINEAR, _DEC_RAMP):
            durations = [a._dec for a in group]
            self.duration = _array(durations)
            if case == _DEC_RAMP:
                self.ramp = _ramps(durations, [a._dec_ramp_internal for a in group])
        elif case in (_BOTH_LINEAR, _BOTH_RAMP):
            self.inc = _array([a._inc for a in group])
            self.at_one = _array([a._at_one for a in group])
            self.dec = _array([a._dec for a in group])
            if case == _BOTH_RAMP:
                self.inc_at_one = _array([a._inc + a._at_one for a in group])
                self.inc_at_one_dec = _array([a._inc + a._at_one + a._dec for a in group])
                tiny = m.TINY_RAMP                            # Java3D's work around for bug 4308308
                self.inc_ramp = _ramps([a._inc for a in group], [
                    a._inc_ramp_internal if a._inc_ramp_internal != m.ZERO else tiny for a in group])
                self.dec_ramp = _ramps([a._dec for a in group], [
                    a._dec_ramp_internal if a._dec_ramp_internal != m.ZERO else tiny for a in group])

    def evaluate(self, dt):
        """The value of this group's lanes past the start and before the stop, ``dt`` their mfmod."""
        case = self.case
        if case == _INC_LINEAR:
            alpha = dt / self.duration
            return np.where(alpha > m.ONE, m.ONE, alpha)
        if case == _INC_RAMP:
            return np.where(dt >= self.duration, m.ONE, _ramp(dt, self.duration, self.ramp))
        if case == _DEC_LINEAR:
            alpha = dt / self.duration
            return np.where(alpha > m.ONE, m.ZERO, m.ONE - alpha)
        if case == _DEC_RAMP:
            return np.where(dt >= self.duration, m.ZERO, m.ONE - _ramp(dt, self.duration, self.ramp))
        if case == _BOTH_LINEAR:
            alpha = dt / self.inc
            dt = dt - self.inc
            alpha2 = (dt - self.at_one) / self.dec
            return np.where(alpha < m.ONE, alpha, np.where(
                dt < self.at_one, m.ONE, np.where(alpha2 < m.ONE, m.ONE - alpha2, m.ZERO)))
        # _BOTH_RAMP
        rising = _ramp(dt, self.inc, self.inc_ramp)
        falling = m.ONE - _ramp(dt - self.inc_at_one, self.dec, self.dec_ramp)
        return np.where(dt <= self.inc, rising, np.where(
            dt <= self.inc_at_one, m.ONE, np.where(dt >= self.inc_at_one_dec, m.ZERO, falling)))


class AlphaBatch:
    """The Alphas of many interpolators evaluated at one time with numpy, bit-identical to Alpha.value()."""

    def __init__(self, alphas: list) -> None:
        alphas = list(alphas)
        self._count = n = len(alphas)
        with np.errstate(all="ignore"):
            # -- the times: a paused lane has a fixed elapsed time, the others one per distinct start
            # slots: one per distinct start time of the running lanes, then one per paused Alpha
            paused = {id(a): a for a in alphas if a._paused}     # each shared Alpha once
            starts = sorted({a._start_time for a in alphas if not a._paused})
            self._starts = np.array(starts, dtype=np.int64)
            self._start_range = (starts[0], starts[-1]) if starts else None
            start_slot = {s: k for k, s in enumerate(starts)}
            paused_slot = {key: len(starts) + k for k, key in enumerate(paused)}
            self._slots = np.array(
                [paused_slot[id(a)] if a._paused else start_slot[a._start_time] for a in alphas],
                dtype=np.intp)
            self._elapsed_slots = np.zeros(len(starts) + len(paused), dtype=_F32)
            for key, a in paused.items():
                self._elapsed_slots[paused_slot[key]] = (
                    m.long_to_float(m.wrap_long(a._pause_time - a._start_time)) * m.MS)
            # the usual case: every lane reads the same start time, so one scalar elapsed time
            self._scalar_start = starts[0] if len(starts) == 1 and not paused else None
            # -- what every case shares: ((t - trig) - phase) + SIX * span, mfmod by span, the ends
            cases = [_case(a) for a in alphas]
            spans = [_span(a, c) for a, c in zip(alphas, cases)]
            self._trig = _array([a._trigger for a in alphas])
            self._phase = _array([a._phase for a in alphas])
            self._offset = _array([m.SIX * s for s in spans])
            self._period = _array(spans)
            self._abs_period = np.where(self._period < m.ZERO, -self._period, self._period)
            self._begin = _array([a._trigger + a._phase for a in alphas])
            self._finite = np.array([a._loop_count != -1 for a in alphas], dtype=bool)
            self._any_finite = bool(self._finite.any())
            self._stop = _array([a._stop_time for a in alphas])
            present = sorted(set(cases))
            self._before: np.ndarray | np.float32
            self._after: np.ndarray | np.float32
            if len(present) == 1:       # one case: the ends are scalars
                self._before, self._after = _ENDS[present[0]]
            else:
                self._before = _array([_ENDS[c][0] for c in cases])
                self._after = _array([_ENDS[c][1] for c in cases])
            # -- the last steps, case by case (mode 0 and the like stay 0)
            self._groups = []
            for case in present:
                if case != _NONE:
                    lanes = [i for i, c in enumerate(cases) if c == case]
                    self._groups.append(_Group(case, lanes, [alphas[i] for i in lanes], n))

    def __len__(self) -> int:
        return self._count

    def _elapsed(self, now: int):
        """The float32 ``(float)(at - startTime) * .001f`` of each lane (a scalar if all share it)."""
        if self._scalar_start is not None:
            return m.long_to_float(m.wrap_long(now - self._scalar_start)) * m.MS
        slots = self._elapsed_slots
        if self._start_range is not None:
            low, high = self._start_range
            diff = np.int64(now) - self._starts                    # wraps as Java's long does
            if -(1 << 53) <= now - high and now - low <= 1 << 53:  # no wrap, exact in float64
                converted = diff.astype(np.float64).astype(_F32)   # so one rounding to float
            else:
                converted = _long_to_float(diff)
            slots[:len(diff)] = converted * m.MS
        return slots[self._slots]

    def values(self, now: int) -> np.ndarray:
        """Element i is ``alphas[i].value()`` when the clock reads ``now`` ms (paused: at the pause time)."""
        now = m.java_time(now, "AlphaBatch.values")
        n = self._count
        with np.errstate(all="ignore"):
            t = self._elapsed(now)
            dt = _mfmod(t - self._trig - self._phase + self._offset, self._period, self._abs_period)
            groups = self._groups
            if len(groups) == 1 and groups[0].index is None:
                out = groups[0].evaluate(dt)
            else:
                out = np.zeros(n, dtype=_F32)
                for group in groups:
                    out[group.index] = group.evaluate(dt[group.index])
            if self._any_finite:
                out = np.where(self._finite & (t >= self._stop), self._after, out)
            out = np.where(t <= self._begin, self._before, out)
            return out

    def finished(self, now: int) -> np.ndarray:
        """Element i is ``alphas[i].finished()`` when the clock reads ``now`` ms (paused: its pause time)."""
        now = m.java_time(now, "AlphaBatch.finished")
        with np.errstate(all="ignore"):
            return self._finite & (self._elapsed(now) > self._stop)
