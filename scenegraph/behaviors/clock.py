"""Time for behaviors and Alpha: the clock a VirtualUniverse owns.

Java3D reads one process-wide clock (``J3dClock.currentTimeMillis()``) and
starts every Alpha at ``MasterControl.systemStartTime``.  Here each
:class:`~scenegraph.nodes.universe.VirtualUniverse` owns a clock whose time is
milliseconds since the clock's start, so an Alpha whose start time is 0 (the
default) starts with the clock, as Java3D's starts with MasterControl:

* :class:`ManualClock` (the default): time moves only when told
  (:meth:`ManualClock.advance`, :meth:`ManualClock.set_time`), so an offscreen
  render or a test gets the same frame for the same time every run;
* :class:`RealTimeClock`: wall time since the clock was made, for windows.
  It is the only code in the library that reads the wall clock.

Differences from Java3D
    Times are float milliseconds (Java uses long); a clock never runs
    backwards: :meth:`ManualClock.set_time` to an earlier time raises
    IllegalArgumentException.
"""

from __future__ import annotations

import abc
import math
import time

from .._naming import JavaNames
from ..exceptions import IllegalArgumentException

__all__ = ["Clock", "ManualClock", "RealTimeClock"]


class Clock(JavaNames, abc.ABC):
    """What behaviors and Alpha read: ``current_time_millis()``, ms since the clock's start."""

    @abc.abstractmethod
    def current_time_millis(self) -> float:
        """Milliseconds since this clock started (Java3D ``J3dClock.currentTimeMillis``, rebased to 0)."""


class ManualClock(Clock):
    """A clock that moves only when told: tests and offscreen rendering.

    Parameters
    ----------
    start_ms : float, optional
        The time it shows at first (default 0, the clock's start).
    """

    def __init__(self, start_ms: float = 0.0) -> None:
        self._now = _time(start_ms, "ManualClock(start_ms)")

    def current_time_millis(self) -> float:
        """The time it was set to, in ms since its start."""
        return self._now

    def set_time(self, ms: float) -> None:
        """Show ``ms`` from now on (not earlier than the current time: IllegalArgumentException)."""
        ms = _time(ms, "ManualClock.set_time")
        if ms < self._now:
            raise IllegalArgumentException(
                f"ManualClock.set_time({ms}): a clock does not run backwards (it shows {self._now} ms)"
            )
        self._now = ms

    def advance(self, ms: float) -> float:
        """Move ``ms`` (>= 0) forward; returns the new time."""
        step = _time(ms, "ManualClock.advance")
        self._now += step
        return self._now


class RealTimeClock(Clock):
    """Wall time since the clock was made (``time.monotonic``), for windows running in real time."""

    def __init__(self) -> None:
        self._origin = time.monotonic()

    def current_time_millis(self) -> float:
        """Milliseconds of wall time since this clock was made."""
        return (time.monotonic() - self._origin) * 1000.0


def _time(value, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise TypeError(f"{what}: expects a time in ms, got {type(value).__name__} {value!r}")
    value = float(value)
    if not math.isfinite(value) or value < 0:
        raise IllegalArgumentException(f"{what}: a time must be finite and >= 0 ms, got {value!r}")
    return value
