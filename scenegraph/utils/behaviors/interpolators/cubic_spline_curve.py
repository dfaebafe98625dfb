"""Java3D ``CubicSplineCurve``: the chain of CubicSplineSegments of a TCB spline path."""

from __future__ import annotations

from ....exceptions import IllegalArgumentException
from ....math._java_scalars import f32
from ...._naming import JavaNames
from .cubic_spline_segment import CubicSplineSegment
from .tcb_key_frame import TCBKeyFrame

__all__ = ["CubicSplineCurve"]


class _SegmentChain(JavaNames):
    """The chain of segments shared by CubicSplineCurve and KBCubicSplineCurve (``_KEY``, ``_SEGMENT``)."""

    _KEY = TCBKeyFrame
    _SEGMENT = CubicSplineSegment

    def __init__(self, items=None) -> None:
        self.num_segments = 0
        self._segments: list[CubicSplineSegment] = []
        self._total_curve_length = 0.0
        if items is None:
            return
        items = list(items)
        if items and all(isinstance(s, self._SEGMENT) for s in items):
            self.set_segments(items)
            return
        name = type(self).__name__
        for i, kf in enumerate(items):
            if not isinstance(kf, self._KEY):
                raise TypeError(f"{name}: item {i} must be a {self._KEY.__name__} or a "
                                f"{self._SEGMENT.__name__}, got {type(kf).__name__}")
        if len(items) < 4:
            raise IllegalArgumentException(f"{name} needs at least 4 key frames")
        self.num_segments = len(items) - 3
        self._segments = [self._SEGMENT(*items[k:k + 4]) for k in range(self.num_segments)]
        self._compute_total_curve_length()

    def set_segments(self, segments) -> None:
        """Java3D ``setSegments``: replace the segments and recompute the length."""
        segments = list(segments)
        for i, s in enumerate(segments):
            if not isinstance(s, self._SEGMENT):
                raise TypeError(f"{type(self).__name__}.setSegments: item {i} must be a "
                                f"{self._SEGMENT.__name__}, got {type(s).__name__}")
        self._segments = segments
        self.num_segments = len(segments)
        self._compute_total_curve_length()

    def get_segment(self, index: int):
        """Java3D ``getSegment``: the segment at ``index`` (IndexError naming the curve when out of range)."""
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < self.num_segments:
            raise IndexError(f"{type(self).__name__}.getSegment: index {index!r} "
                             f"out of range 0..{self.num_segments - 1}")
        return self._segments[index]

    def _compute_total_curve_length(self) -> None:
        total = 0.0
        for s in self._segments:
            total = f32(total + s.length)
        self._total_curve_length = total

    def get_total_curve_length(self) -> float:
        """Java3D ``getTotalCurveLength``: the sum of the segments' lengths (float)."""
        return self._total_curve_length


class CubicSplineCurve(_SegmentChain):
    """Java3D ``CubicSplineCurve(keys)`` or ``CubicSplineCurve(segments)``.

    n ≥ 4 TCBKeyFrames make n − 3 segments.
    ``CubicSplineCurve()`` is Java's package default constructor: no
    segments.  ``num_segments`` is Java3D's public ``numSegments`` field.
    """
