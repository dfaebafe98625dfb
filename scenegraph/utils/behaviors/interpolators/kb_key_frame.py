"""Java3D ``KBKeyFrame``: a Kochanek-Bartels key frame, its rotation as heading, pitch and bank."""

from __future__ import annotations

from ....math._java_scalars import as_float, f32
from ....math.vecmath import Point3f
from ...._naming import JavaNames
from .tcb_key_frame import _debug_print, _linear, _point, _tcb

__all__ = ["KBKeyFrame"]


class KBKeyFrame(JavaNames):
    """Java3D ``KBKeyFrame(k, l, pos, hd, pi, bk, s, t, c, b)`` or the copy ``KBKeyFrame(kf)``.

    Public fields as in Java: ``knot`` (float), ``linear`` (int: 0 spline,
    1 linear interpolation into this key frame), ``position`` and ``scale``
    (Point3f copies), ``heading``, ``pitch`` and ``bank`` (radians, floats),
    ``tension``, ``continuity`` and ``bias`` (floats in [-1, 1];
    IllegalArgumentException otherwise, checked in Java's order: tension,
    bias, continuity).  ``KBKeyFrame()`` is Java's package default
    constructor: every number 0, position and scale (0, 0, 0).
    """

    def __init__(self, k=None, l=None, pos=None, hd=0.0, pi=0.0, bk=0.0, s=None,  # noqa: E741
                 t=0.0, c=0.0, b=0.0) -> None:
        if isinstance(k, KBKeyFrame) and l is None:
            kf = k
            k, l, pos, s = kf.knot, kf.linear, kf.position, kf.scale
            hd, pi, bk, t, c, b = kf.heading, kf.pitch, kf.bank, kf.tension, kf.continuity, kf.bias
        elif k is None:
            self.knot, self.linear = 0.0, 0
            self.position, self.scale = Point3f(), Point3f()
            self.heading = self.pitch = self.bank = 0.0
            self.tension = self.continuity = self.bias = 0.0
            return
        if pos is None or s is None:
            raise TypeError("KBKeyFrame(k, l, pos, hd, pi, bk, s, t, c, b): pos and s are required")
        self.linear = _linear("KBKeyFrame", l)
        self.knot = f32(as_float(k, "KBKeyFrame: knot"))
        self.position = _point(pos, "KBKeyFrame", "position")
        self.heading = f32(as_float(hd, "KBKeyFrame: heading"))
        self.pitch = f32(as_float(pi, "KBKeyFrame: pitch"))
        self.bank = f32(as_float(bk, "KBKeyFrame: bank"))
        self.scale = _point(s, "KBKeyFrame", "scale")
        self.tension, self.continuity, self.bias = _tcb("KBKeyFrame", t, c, b)

    def debug_print(self, tag: str) -> None:
        """Java3D ``debugPrint``: print the tag, knot, linear flag, position and TCB values."""
        _debug_print(self, tag)

    def __repr__(self) -> str:
        return (f"KBKeyFrame(knot={self.knot}, linear={self.linear}, position={tuple(self.position)}, "
                f"heading={self.heading}, pitch={self.pitch}, bank={self.bank}, scale={tuple(self.scale)}, "
                f"tension={self.tension}, continuity={self.continuity}, bias={self.bias})")
