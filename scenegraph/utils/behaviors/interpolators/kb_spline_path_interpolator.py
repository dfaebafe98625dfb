"""Java3D ``KBSplinePathInterpolator``: the abstract base of the Kochanek-Bartels path interpolators."""

from __future__ import annotations

from ....core.scene_graph_object import describe
from .kb_key_frame import KBKeyFrame
from .tcb_spline_path_interpolator import _SplinePath

__all__ = ["KBSplinePathInterpolator"]


class KBSplinePathInterpolator(_SplinePath):
    """Java3D ``KBSplinePathInterpolator(alpha, target[, axisOfTransform], keys)`` (abstract).

    As :class:`~.tcb_spline_path_interpolator.TCBSplinePathInterpolator` with
    KBKeyFrames (the same knot checks, Java3D's ``KBSplinePathInterpolator``
    messages), plus Java3D 1.3's :meth:`set_key_frame` and
    :meth:`set_key_frames`.
    """

    _ABSTRACT = True
    _KEY = KBKeyFrame
    _NAME = "KBSplinePathInterpolator"

    def set_key_frame(self, index: int, key_frame: KBKeyFrame) -> None:
        """Java3D ``setKeyFrame``: replace the key frame given at ``index`` (no knot checks, as in Java3D).

        As in Java3D the repeated end copies are not replaced: setting index 0
        leaves the leading copy the old first key frame.  An index outside
        ``0 .. getArrayLength() - 1`` raises IndexError naming the interpolator.
        """
        if not isinstance(key_frame, KBKeyFrame):
            raise TypeError(f"{describe(self)}: setKeyFrame takes a KBKeyFrame, "
                            f"got {type(key_frame).__name__}")
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < self.get_array_length():
            raise IndexError(f"{describe(self)}: setKeyFrame index {index!r} out of range "
                             f"0..{self.get_array_length() - 1}")
        self.key_frames[index + 1] = key_frame

    def set_key_frames(self, key_frames) -> None:
        """Java3D ``setKeyFrames``: replace all the key frames (checked as in the constructor)."""
        self._process_key_frames(key_frames)
