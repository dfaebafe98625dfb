"""Java3D ``KBCubicSplineSegment``: the Kochanek-Bartels Hermite cubic between two KBKeyFrames.

As :class:`~.cubic_spline_segment.CubicSplineSegment` (the same tangents and
quirks, float arithmetic step for step), with heading, pitch and bank
interpolated as cubics (or linearly) like the position instead of a
quaternion.
"""

from __future__ import annotations

from ....math._java_scalars import f32, jdiv
from ....math.vecmath import Point3f, Vector3f
from ...._naming import JavaNames
from .cubic_spline_segment import _coefficients, _cubic, _length, _lerp, _weights
from .kb_key_frame import KBKeyFrame

__all__ = ["KBCubicSplineSegment"]


def _angles(kf) -> tuple:
    return kf.heading, kf.pitch, kf.bank


class KBCubicSplineSegment(JavaNames):
    """Java3D ``KBCubicSplineSegment(kf0, kf1, kf2, kf3)``: the piece of curve from ``kf1`` to ``kf2``.

    The four KBKeyFrames are copied.  ``KBCubicSplineSegment()`` is Java's
    package default constructor: an empty segment of length 0.  ``u`` runs
    from 0 (at ``kf1``) to 1 (at ``kf2``).
    """

    def __init__(self, kf0: KBKeyFrame | None = None, kf1: KBKeyFrame | None = None,
                 kf2: KBKeyFrame | None = None, kf3: KBKeyFrame | None = None) -> None:
        self.length = 0.0
        self.linear = 0
        self.key_frame = [None, None, None, None]
        self._c = self._e = self._hpb = None
        frames = (kf0, kf1, kf2, kf3)
        if all(kf is None for kf in frames):
            return
        for i, kf in enumerate(frames):
            if not isinstance(kf, KBKeyFrame):
                raise TypeError(f"KBCubicSplineSegment: key frame {i} must be a KBKeyFrame, "
                                f"got {type(kf).__name__}")
        self.key_frame = [KBKeyFrame(kf) for kf in frames]
        if kf2.linear == 1:
            self.linear = 1
        else:
            weights = _weights(kf1)
            self._c = _coefficients(frames, weights, lambda kf: kf.position)
            self._e = _coefficients(frames, weights, lambda kf: kf.scale)
            self._hpb = _coefficients(frames, weights, _angles)
        self.length = self.compute_length(1.0)

    def position_coefficients(self) -> tuple | None:
        """The cubic's coefficients ``(c0, c1, c2, c3)`` of position (Java3D's fields; None when linear)."""
        return None if self._c is None else tuple(tuple(c) for c in self._c)

    def compute_length(self, u: float) -> float:
        """Java3D ``computeLength``: the arc length from ``kf1`` to ``u`` (quadrature; exact if linear)."""
        return _length(self, u)

    def get_interpolated_scale(self, u: float, new_scale: Point3f | None = None) -> Point3f:
        """Java3D ``getInterpolatedScale``: fill ``new_scale`` (or a new Point3f) at ``u`` and return it."""
        out = Point3f() if new_scale is None else new_scale
        out.set(*self._values(self.key_frame[1].scale, self.key_frame[2].scale, self._e, u))
        return out

    def get_interpolated_position(self, u: float, new_pos: Point3f | None = None) -> Point3f:
        """Java3D ``getInterpolatedPosition``: fill ``new_pos`` (or a new Point3f) at ``u`` and return it."""
        out = Point3f() if new_pos is None else new_pos
        out.set(*self._values(self.key_frame[1].position, self.key_frame[2].position, self._c, u))
        return out

    def get_interpolated_position_vector(self, u: float, new_pos: Vector3f | None = None) -> Vector3f:
        """Java3D ``getInterpolatedPositionVector``: as :meth:`get_interpolated_position`, into a Vector3f."""
        out = Vector3f() if new_pos is None else new_pos
        out.set(*self._values(self.key_frame[1].position, self.key_frame[2].position, self._c, u))
        return out

    def get_interpolated_heading(self, u: float) -> float:
        """Java3D ``getInterpolatedHeading``: the heading at ``u`` (float radians)."""
        return self._angles(u)[0]

    def get_interpolated_pitch(self, u: float) -> float:
        """Java3D ``getInterpolatedPitch``: the pitch at ``u`` (float radians)."""
        return self._angles(u)[1]

    def get_interpolated_bank(self, u: float) -> float:
        """Java3D ``getInterpolatedBank``: the bank at ``u`` (float radians)."""
        return self._angles(u)[2]

    def get_interpolated_value(self, u: float) -> float:
        """Java3D ``getInterpolatedValue``: ``computeLength(u) / length`` (float)."""
        return f32(jdiv(self.compute_length(u), self.length))

    def _angles(self, u: float) -> list:
        return self._values(_angles(self.key_frame[1]), _angles(self.key_frame[2]), self._hpb, u)

    def _values(self, a, b, coefficients, u) -> list:
        u = f32(u)
        return _lerp(a, b, u) if self.linear == 1 else _cubic(coefficients, u)
