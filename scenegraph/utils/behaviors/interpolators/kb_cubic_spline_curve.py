"""Java3D ``KBCubicSplineCurve``: the chain of KBCubicSplineSegments of a Kochanek-Bartels spline path."""

from __future__ import annotations

from .cubic_spline_curve import _SegmentChain
from .kb_cubic_spline_segment import KBCubicSplineSegment
from .kb_key_frame import KBKeyFrame

__all__ = ["KBCubicSplineCurve"]


class KBCubicSplineCurve(_SegmentChain):
    """Java3D ``KBCubicSplineCurve(keys)`` or ``KBCubicSplineCurve(segments)``.

    n ≥ 4 KBKeyFrames make n − 3 segments.
    ``KBCubicSplineCurve()`` is Java's package default constructor: no
    segments.  ``num_segments`` is Java3D's public ``numSegments`` field.
    """

    _KEY = KBKeyFrame
    _SEGMENT = KBCubicSplineSegment
