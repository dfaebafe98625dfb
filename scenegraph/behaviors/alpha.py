"""Java3D ``Alpha``: a function of time giving values in [0, 1] for interpolators.

The arithmetic is Java3D's ``Alpha.java`` ported step for step in float32
(:mod:`scenegraph.behaviors._alpha_math`): every duration is kept as float32
seconds (``(float)ms * .001f``), ramps are clamped to half their duration, and
``value(long)`` evaluates Java's expressions in Java's order, so each value is
bit-identical to the real Java3D's (held against tens of thousands of values
dumped from Java3D 1.5.2, ``tools/java3d_dump/DumpAlpha.java``).

Time
    Times are Java ``long`` milliseconds.  An ``int`` is taken as is; a
    ``float`` (a clock's reading) is first floored to whole milliseconds, the
    ``long`` that ``J3dClock.currentTimeMillis()`` would have given, and the
    difference to the start time is then rounded to float32 as Java's
    ``(float)(atTime - startTime) * .001f`` does.  A NaN or an infinite time
    raises IllegalArgumentException.

Clock
    ``value()``, ``finished()``, ``pause()`` and ``resume()`` without a time
    read a clock (:class:`~scenegraph.behaviors.clock.Clock`, ms since the
    clock's start; start time 0 = the clock's start, as Java3D's default start
    time is ``MasterControl.systemStartTime``).  An Alpha used by a live
    behavior reads its universe's clock: the interpolator or the scheduler
    hands it over with :meth:`Alpha._set_clock`.  A non-live Alpha reads the
    module's default :class:`~scenegraph.behaviors.clock.ManualClock`
    (:func:`default_alpha_clock`), which shows 0 until advanced.

Differences from Java3D
    Java3D's start time is a wall-clock value; here it is clock time (0 by
    default).  ``pause()``/``resume()`` without a time may be called at clock
    time 0 (the clock's start, which Java3D's clock never shows); with an
    explicit time, ``time <= 0`` raises IllegalArgumentException("Alpha: time
    <= 0") as in Java3D.  Durations, loop count and mode must be integers
    (Java ``long``/``int``; an integral float is accepted): anything else
    raises TypeError, a value outside Java's range IllegalArgumentException.
    Like Java3D, negative durations and modes other than 1, 2, 3 are stored
    and evaluated as Java3D evaluates them; so is a zero increasing
    (decreasing) duration with a non-zero at-one (at-zero) duration, whose
    value is NaN at the period boundaries (0/0), exactly as in Java3D.
"""

from __future__ import annotations

import numpy as np

from .._naming import java_property
from ..core import NodeComponent
from ..exceptions import IllegalArgumentException
from . import _alpha_math as m
from .clock import Clock, ManualClock

__all__ = ["Alpha", "default_alpha_clock"]

_DEFAULT_CLOCK = ManualClock()

#: Bumped by every method that changes an existing Alpha (setters, start time, pause/resume, clock): a
#: cache built from Alphas' state (``_alpha_batch.AlphaBatch``) is stale once it moves.  Making a new
#: Alpha (or a copy) does not move it: no cache holds that Alpha yet.
_EPOCH = [0]


def alpha_epoch() -> int:
    """A counter that changes whenever any Alpha's state changes (for caches of Alpha parameters)."""
    return _EPOCH[0]


def default_alpha_clock() -> ManualClock:
    """The clock a non-live Alpha reads (``value()``, ``finished()``, ``pause()``, ``resume()``).

    A :class:`~scenegraph.behaviors.clock.ManualClock` at 0 until advanced;
    advance it to sample a free-standing Alpha through ``value()``.
    """
    return _DEFAULT_CLOCK


_PARAMETERS = (
    "loop_count", "mode", "trigger_time", "phase_delay_duration", "increasing_alpha_duration",
    "increasing_alpha_ramp_duration", "alpha_at_one_duration", "decreasing_alpha_duration",
    "decreasing_alpha_ramp_duration", "alpha_at_zero_duration",
)
_OVERLOADS = {
    0: (),
    2: ("loop_count", "increasing_alpha_duration"),
    6: ("loop_count", "trigger_time", "phase_delay_duration", "increasing_alpha_duration",
        "increasing_alpha_ramp_duration", "alpha_at_one_duration"),
    10: _PARAMETERS,
}
_DEFAULTS = dict.fromkeys(_PARAMETERS, 0)
_DEFAULTS.update(loop_count=-1, mode=1, increasing_alpha_duration=1000)


class Alpha(NodeComponent):
    """Java3D ``Alpha``: maps a time to a value in [0, 1] (loops, trigger, phase, ramps).

    ``Alpha()``, ``Alpha(loopCount, increasingAlphaDuration)``,
    ``Alpha(loopCount, triggerTime, phaseDelayDuration, increasingAlphaDuration,
    increasingAlphaRampDuration, alphaAtOneDuration)`` (mode INCREASING_ENABLE) and
    ``Alpha(loopCount, mode, triggerTime, phaseDelayDuration, increasingAlphaDuration,
    increasingAlphaRampDuration, alphaAtOneDuration, decreasingAlphaDuration,
    decreasingAlphaRampDuration, alphaAtZeroDuration)``, as in Java3D; the
    parameters may also be given by their snake_case names (``loop_count``,
    ``mode``, ``trigger_time``, ...), the others keeping the defaults of
    ``Alpha()``: loop count -1 (forever), mode INCREASING_ENABLE, increasing
    duration 1000 ms, every other duration 0.  Durations are ms; the start time
    is 0 (the clock's start) until :meth:`set_start_time`.
    """

    #: Java3D ``Alpha.INCREASING_ENABLE``: the increasing part (increasing duration, ramp, at-one) is used.
    INCREASING_ENABLE = 1
    #: Java3D ``Alpha.DECREASING_ENABLE``: the decreasing part (decreasing duration, ramp, at-zero) is used.
    DECREASING_ENABLE = 2

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        if len(args) not in _OVERLOADS:
            raise TypeError(
                f"Alpha() takes 0, 2, 6 or 10 positional arguments (Java3D's constructors), got {len(args)}"
            )
        given = dict(zip(_OVERLOADS[len(args)], args))
        for key, value in kwargs.items():
            if key not in _DEFAULTS:
                raise TypeError(
                    f"Alpha(): unknown parameter {key!r}; the parameters are {', '.join(_PARAMETERS)}"
                )
            if key in given:
                raise TypeError(f"Alpha(): parameter {key!r} given twice (by position and by name)")
            given[key] = value
        self._clock: Clock | None = None
        self._pause_time = 0
        self._paused = False
        self._start_time = 0
        self._stop_time = m.ZERO
        self._trigger = self._phase = self._inc = self._at_one = m.ZERO
        self._dec = self._at_zero = self._inc_ramp_internal = self._dec_ramp_internal = m.ZERO
        self._inc_ramp = self._dec_ramp = 0
        if not given:                          # Alpha()
            self._loop_count, self._mode, self._inc = -1, self.INCREASING_ENABLE, m.ONE
        elif len(args) == 2 and not kwargs:    # Alpha(int loopCount, long increasingAlphaDuration)
            self._mode = self.INCREASING_ENABLE
            self._inc = m.seconds(m.java_long(args[1], "Alpha: increasingAlphaDuration"))
            self._loop_count = m.java_int(args[0], "Alpha: loopCount")
            if self._loop_count >= 0:
                self._stop_time = m.F(self._loop_count) * self._inc
        else:
            p = {key: given.get(key, default) for key, default in _DEFAULTS.items()}
            self._init_all(*(p[key] for key in _PARAMETERS))

    def _init_all(self, loop_count, mode, trigger, phase, inc, inc_ramp, at_one, dec, dec_ramp,
                  at_zero) -> None:
        """Java3D's ten-argument constructor, line for line."""
        self._loop_count = m.java_int(loop_count, "Alpha: loopCount")
        self._mode = m.java_int(mode, "Alpha: mode")
        self._trigger = m.seconds(m.java_long(trigger, "Alpha: triggerTime"))
        self._phase = m.seconds(m.java_long(phase, "Alpha: phaseDelayDuration"))
        self._inc = m.seconds(m.java_long(inc, "Alpha: increasingAlphaDuration"))
        self._at_one = m.seconds(m.java_long(at_one, "Alpha: alphaAtOneDuration"))
        self._inc_ramp = m.java_long(inc_ramp, "Alpha: increasingAlphaRampDuration")
        self._inc_ramp_internal = m.clamp_ramp(m.seconds(self._inc_ramp), self._inc)
        self._dec = m.seconds(m.java_long(dec, "Alpha: decreasingAlphaDuration"))
        self._at_zero = m.seconds(m.java_long(at_zero, "Alpha: alphaAtZeroDuration"))
        self._dec_ramp = m.java_long(dec_ramp, "Alpha: decreasingAlphaRampDuration")
        self._dec_ramp_internal = m.clamp_ramp(m.seconds(self._dec_ramp), self._dec)
        self._compute_stop_time()

    def _compute_stop_time(self) -> None:
        """Java3D ``Alpha.computeStopTime()``: trigger + phase + loopCount * (enabled parts of a period)."""
        if self._loop_count >= 0:
            total = m.ZERO
            if self._mode & self.INCREASING_ENABLE:
                total = self._inc + self._at_one
            if self._mode & self.DECREASING_ENABLE:
                total = total + (self._dec + self._at_zero)
            self._stop_time = self._trigger + self._phase + m.F(self._loop_count) * total
        else:
            self._stop_time = m.ZERO

    def _duplicate_attributes(self, original, force_duplicate: bool) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._clock = None                     # a copy reads a clock once a live behavior uses it

    # -- the clock ------------------------------------------------------------------------------
    def _set_clock(self, clock: Clock | None) -> None:
        """Read ``clock`` in ``value()``, ``finished()``, ``pause()`` and ``resume()`` from now on.

        Called by the interpolators and the behavior scheduler when a live
        behavior uses this Alpha (with its universe's clock); ``None`` goes back
        to :func:`default_alpha_clock`.  The start time is not touched.
        """
        if clock is not None and not isinstance(clock, Clock):
            raise TypeError(f"Alpha._set_clock: expects a Clock or None, got {type(clock).__name__}")
        self._clock = clock
        _EPOCH[0] += 1

    def _now(self) -> int:
        clock = self._clock if self._clock is not None else _DEFAULT_CLOCK
        now = clock.current_time_millis()
        if type(now) is int and m.LONG_MIN <= now <= m.LONG_MAX:  # the usual case: already a Java long
            return now
        return m.java_time(now, "Alpha: clock time")

    # -- value ------------------------------------------------------------------------------------
    def value(self, time=None) -> np.float32:
        """Java3D ``value()`` / ``value(long atTime)``: the alpha value (a numpy float32) at ``time`` ms.

        Without ``time``: at the pause time if paused, else at the clock's
        time.  Before ``startTime + triggerTime + phaseDelayDuration`` (``<=``)
        the starting value (0, or 1 for DECREASING_ENABLE alone); after the last
        loop the ending value (1 for INCREASING_ENABLE alone, else 0).
        """
        if time is None:
            at = self._pause_time if self._paused else self._now()
        else:
            at = m.java_time(time, "Alpha.value")
        with np.errstate(all="ignore"):
            t = m.long_to_float(m.wrap_long(at - self._start_time)) * m.MS
            return m.alpha_value(
                t, self._mode, self._loop_count, self._stop_time, self._trigger, self._phase, self._inc,
                self._inc_ramp_internal, self._at_one, self._dec, self._dec_ramp_internal, self._at_zero,
            )

    def finished(self) -> bool:
        """Java3D ``finished()``: a finite loop count whose last loop ended (strictly) before now.

        Now is the pause time if paused, else the clock's time.
        """
        if self._loop_count == -1:  # loops forever: never finished, whatever the time
            return False
        at = self._pause_time if self._paused else self._now()
        with np.errstate(all="ignore"):
            elapsed = m.long_to_float(m.wrap_long(at - self._start_time)) * m.MS
            return bool(self._loop_count != -1 and elapsed > self._stop_time)

    # -- pause / resume ---------------------------------------------------------------------------
    def pause(self, time=None) -> None:
        """Java3D ``pause()`` / ``pause(long time)``: freeze the value at ``time`` (default: the clock's).

        Raises IllegalArgumentException("Alpha: time <= 0") for an explicit ``time <= 0``.
        """
        at = self._now() if time is None else m.positive_time(time, "Alpha.pause")
        self._paused = True
        self._pause_time = at
        _EPOCH[0] += 1

    def resume(self, time=None) -> None:
        """Java3D ``resume()`` / ``resume(long time)``: if paused, move the start by ``time - pauseTime``.

        Default time: the clock's.  Not paused: nothing happens.  Raises
        IllegalArgumentException("Alpha: time <= 0") for an explicit ``time <= 0``.
        """
        at = self._now() if time is None else m.positive_time(time, "Alpha.resume")
        if self._paused:
            new_start = m.wrap_long(self._start_time + at - self._pause_time)
            self._paused = False
            self._pause_time = 0
            _EPOCH[0] += 1
            self.set_start_time(new_start)

    def is_paused(self) -> bool:
        """Java3D ``isPaused()``."""
        return self._paused

    def get_pause_time(self) -> int:
        """Java3D ``getPauseTime()``: the time it was paused at; 0 when not paused."""
        return self._pause_time

    # -- getters and setters ----------------------------------------------------------------------
    def get_start_time(self) -> int:
        """Java3D ``getStartTime()``: the base of all relative times, in ms of clock time (default 0)."""
        return self._start_time

    def set_start_time(self, start_time) -> None:
        """Java3D ``setStartTime(long)``: the base (time zero) of all relative times; a float is floored."""
        self._start_time = m.java_time(start_time, "Alpha.setStartTime")
        _EPOCH[0] += 1

    def get_loop_count(self) -> int:
        """Java3D ``getLoopCount()``: the number of loops, -1 for forever."""
        return self._loop_count

    def set_loop_count(self, loop_count) -> None:
        """Java3D ``setLoopCount(int)``."""
        self._loop_count = m.java_int(loop_count, "Alpha.setLoopCount")
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_mode(self) -> int:
        """Java3D ``getMode()``: INCREASING_ENABLE, DECREASING_ENABLE or both or'ed."""
        return self._mode

    def set_mode(self, mode) -> None:
        """Java3D ``setMode(int)``."""
        self._mode = m.java_int(mode, "Alpha.setMode")
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_trigger_time(self) -> int:
        """Java3D ``getTriggerTime()``: ``(long)(seconds * 1000f)`` of the stored float32 seconds."""
        return m.float_to_long(self._trigger * m.THOUSAND)

    def set_trigger_time(self, trigger_time) -> None:
        """Java3D ``setTriggerTime(long)``."""
        self._trigger = m.seconds(m.java_long(trigger_time, "Alpha.setTriggerTime"))
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_phase_delay_duration(self) -> int:
        """Java3D ``getPhaseDelayDuration()`` (from the stored float32 seconds, truncated)."""
        return m.float_to_long(self._phase * m.THOUSAND)

    def set_phase_delay_duration(self, phase_delay_duration) -> None:
        """Java3D ``setPhaseDelayDuration(long)``."""
        self._phase = m.seconds(m.java_long(phase_delay_duration, "Alpha.setPhaseDelayDuration"))
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_increasing_alpha_duration(self) -> int:
        """Java3D ``getIncreasingAlphaDuration()`` (from the stored float32 seconds, truncated)."""
        return m.float_to_long(self._inc * m.THOUSAND)

    def set_increasing_alpha_duration(self, increasing_alpha_duration) -> None:
        """Java3D ``setIncreasingAlphaDuration(long)``; like Java3D it does not re-clamp the ramp."""
        self._inc = m.seconds(m.java_long(increasing_alpha_duration, "Alpha.setIncreasingAlphaDuration"))
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_increasing_alpha_ramp_duration(self) -> int:
        """Java3D ``getIncreasingAlphaRampDuration()``: the value as set (not the clamped one used)."""
        return self._inc_ramp

    def set_increasing_alpha_ramp_duration(self, increasing_alpha_ramp_duration) -> None:
        """Java3D ``setIncreasingAlphaRampDuration(long)``: clamped to half the increasing duration."""
        self._inc_ramp = m.java_long(increasing_alpha_ramp_duration, "Alpha.setIncreasingAlphaRampDuration")
        self._inc_ramp_internal = m.clamp_ramp(m.seconds(self._inc_ramp), self._inc)
        _EPOCH[0] += 1

    def get_alpha_at_one_duration(self) -> int:
        """Java3D ``getAlphaAtOneDuration()`` (from the stored float32 seconds, truncated)."""
        return m.float_to_long(self._at_one * m.THOUSAND)

    def set_alpha_at_one_duration(self, alpha_at_one_duration) -> None:
        """Java3D ``setAlphaAtOneDuration(long)``."""
        self._at_one = m.seconds(m.java_long(alpha_at_one_duration, "Alpha.setAlphaAtOneDuration"))
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_decreasing_alpha_duration(self) -> int:
        """Java3D ``getDecreasingAlphaDuration()`` (from the stored float32 seconds, truncated)."""
        return m.float_to_long(self._dec * m.THOUSAND)

    def set_decreasing_alpha_duration(self, decreasing_alpha_duration) -> None:
        """Java3D ``setDecreasingAlphaDuration(long)``; like Java3D it does not re-clamp the ramp."""
        self._dec = m.seconds(m.java_long(decreasing_alpha_duration, "Alpha.setDecreasingAlphaDuration"))
        self._compute_stop_time()
        _EPOCH[0] += 1

    def get_decreasing_alpha_ramp_duration(self) -> int:
        """Java3D ``getDecreasingAlphaRampDuration()``: the value as set (not the clamped one used)."""
        return self._dec_ramp

    def set_decreasing_alpha_ramp_duration(self, decreasing_alpha_ramp_duration) -> None:
        """Java3D ``setDecreasingAlphaRampDuration(long)``: clamped to half the decreasing duration."""
        self._dec_ramp = m.java_long(decreasing_alpha_ramp_duration, "Alpha.setDecreasingAlphaRampDuration")
        self._dec_ramp_internal = m.clamp_ramp(m.seconds(self._dec_ramp), self._dec)
        _EPOCH[0] += 1

    def get_alpha_at_zero_duration(self) -> int:
        """Java3D ``getAlphaAtZeroDuration()`` (from the stored float32 seconds, truncated)."""
        return m.float_to_long(self._at_zero * m.THOUSAND)

    def set_alpha_at_zero_duration(self, alpha_at_zero_duration) -> None:
        """Java3D ``setAlphaAtZeroDuration(long)``."""
        self._at_zero = m.seconds(m.java_long(alpha_at_zero_duration, "Alpha.setAlphaAtZeroDuration"))
        self._compute_stop_time()
        _EPOCH[0] += 1

    start_time = java_property("get_start_time", "set_start_time")
    loop_count = java_property("get_loop_count", "set_loop_count")
    mode = java_property("get_mode", "set_mode")
    trigger_time = java_property("get_trigger_time", "set_trigger_time")
    phase_delay_duration = java_property("get_phase_delay_duration", "set_phase_delay_duration")
    increasing_alpha_duration = java_property(
        "get_increasing_alpha_duration", "set_increasing_alpha_duration")
    increasing_alpha_ramp_duration = java_property(
        "get_increasing_alpha_ramp_duration", "set_increasing_alpha_ramp_duration")
    alpha_at_one_duration = java_property("get_alpha_at_one_duration", "set_alpha_at_one_duration")
    decreasing_alpha_duration = java_property(
        "get_decreasing_alpha_duration", "set_decreasing_alpha_duration")
    decreasing_alpha_ramp_duration = java_property(
        "get_decreasing_alpha_ramp_duration", "set_decreasing_alpha_ramp_duration")
    alpha_at_zero_duration = java_property("get_alpha_at_zero_duration", "set_alpha_at_zero_duration")

    def __repr__(self) -> str:
        return (
            f"Alpha(loopCount={self._loop_count}, mode={self._mode}, trigger={self.get_trigger_time()}, "
            f"phase={self.get_phase_delay_duration()}, inc={self.get_increasing_alpha_duration()}/"
            f"ramp {self._inc_ramp}/one {self.get_alpha_at_one_duration()}, "
            f"dec={self.get_decreasing_alpha_duration()}/ramp {self._dec_ramp}/zero "
            f"{self.get_alpha_at_zero_duration()}, start={self._start_time})"
        )

