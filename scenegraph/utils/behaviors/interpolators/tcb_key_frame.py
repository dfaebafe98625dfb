"""Java3D ``TCBKeyFrame``: one key frame of a Kochanek-Bartels (TCB) spline path."""

from __future__ import annotations

from ....exceptions import IllegalArgumentException
from ....math._java_scalars import as_float, f32
from ....math.vecmath import Point3f, Quat4f
from ...._naming import JavaNames

__all__ = ["TCBKeyFrame"]


def _copy_quat(q) -> Quat4f:
    """Java ``new Quat4f(q)``: the four components as given (the copy is not normalized)."""
    out = Quat4f()
    out.set(*(f32(as_float(c, "TCBKeyFrame: quat component")) for c in _four(q)))
    return out


def _four(q) -> tuple:
    try:
        values = tuple(q)
    except TypeError:
        values = ()
    if len(values) != 4:
        raise TypeError(f"TCBKeyFrame: quat takes a Quat4f (or 4 numbers x, y, z, w), got {q!r}")
    return values


def _point(p, owner: str, what: str) -> Point3f:
    """Java ``new Point3f(p)``: a float copy (TypeError naming the key frame class otherwise)."""
    try:
        return Point3f(p)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{owner}: {what} takes a Point3f (or 3 numbers), got {p!r}") from exc


def _tcb(owner: str, t, c, b) -> tuple:
    """Tension, continuity and bias as floats, each in [-1, 1] (Java's checks, in its order)."""
    t = f32(as_float(t, f"{owner}: tension"))
    c = f32(as_float(c, f"{owner}: continuity"))
    b = f32(as_float(b, f"{owner}: bias"))
    if t < -1.0 or t > 1.0:
        raise IllegalArgumentException(f"{owner}: tension value should be between -1 and 1")
    if b < -1.0 or b > 1.0:
        raise IllegalArgumentException(f"{owner}: bias value should be between -1 and 1")
    if c < -1.0 or c > 1.0:
        raise IllegalArgumentException(f"{owner}: continuity value should be between -1 and 1")
    return t, c, b


def _linear(owner: str, value) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{owner}: linear must be an int (0 spline, 1 linear), got {value!r}")
    return value


def _debug_print(frame, tag: str) -> None:
    """What Java3D's ``TCBKeyFrame.debugPrint`` and ``KBKeyFrame.debugPrint`` print (the same lines)."""
    p = frame.position
    print(f"\n{tag}")
    print(f" knot = {frame.knot}")
    print(f" linear = {frame.linear}")
    print(f" position(x,y,z) = {p.x} {p.y} {p.z}")
    print(f" tension = {frame.tension}")
    print(f" continuity = {frame.continuity}")
    print(f" bias = {frame.bias}")


class TCBKeyFrame(JavaNames):
    """Java3D ``TCBKeyFrame(k, l, pos, q, s, t, c, b)`` or the copy ``TCBKeyFrame(kf)``.

    Public fields as in Java: ``knot`` (float), ``linear`` (int: 0 spline,
    1 linear interpolation into this key frame), ``position`` and ``scale``
    (Point3f copies), ``quat`` (a Quat4f copy, not normalized), ``tension``,
    ``continuity`` and ``bias`` (floats in [-1, 1]; IllegalArgumentException
    otherwise, checked in Java's order: tension, bias, continuity).
    ``TCBKeyFrame()`` is Java's package default constructor: knot 0, linear 0,
    position and scale (0, 0, 0), quat (0, 0, 0, 0), tension, continuity and
    bias 0.
    """

    def __init__(self, k=None, l=None, pos=None, q=None, s=None, t=0.0, c=0.0, b=0.0) -> None:  # noqa: E741
        if isinstance(k, TCBKeyFrame) and l is None:
            kf = k
            k, l, pos, q, s, t, c, b = (kf.knot, kf.linear, kf.position, kf.quat, kf.scale,
                                        kf.tension, kf.continuity, kf.bias)
        elif k is None:
            self.knot, self.linear = 0.0, 0
            self.position, self.quat, self.scale = Point3f(), Quat4f(), Point3f()
            self.quat.set(0.0, 0.0, 0.0, 0.0)
            self.tension = self.continuity = self.bias = 0.0
            return
        if pos is None or q is None or s is None:
            raise TypeError("TCBKeyFrame(k, l, pos, q, s, t, c, b): pos, q and s are required")
        self.linear = _linear("TCBKeyFrame", l)
        self.knot = f32(as_float(k, "TCBKeyFrame: knot"))
        self.position = _point(pos, "TCBKeyFrame", "position")
        self.quat = _copy_quat(q)
        self.scale = _point(s, "TCBKeyFrame", "scale")
        self.tension, self.continuity, self.bias = _tcb("TCBKeyFrame", t, c, b)

    def debug_print(self, tag: str) -> None:
        """Java3D ``debugPrint``: print the tag, knot, linear flag, position and TCB values."""
        _debug_print(self, tag)

    def __repr__(self) -> str:
        return (f"TCBKeyFrame(knot={self.knot}, linear={self.linear}, position={tuple(self.position)}, "
                f"quat={tuple(self.quat)}, scale={tuple(self.scale)}, tension={self.tension}, "
                f"continuity={self.continuity}, bias={self.bias})")
