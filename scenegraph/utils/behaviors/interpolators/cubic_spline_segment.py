"""Java3D ``CubicSplineSegment``: the TCB Hermite cubic between two key frames.

Built from four key frames (the (i-1)th, ith, (i+1)th and (i+2)th) for the
piece between the ith and the (i+1)th.  When the (i+1)th key frame's
``linear`` flag is 1 the position, scale and quaternion are blended linearly;
otherwise the Hermite coefficients of position and scale are computed once in
the constructor, with the Kochanek-Bartels tangents of Java3D, and the
quaternion is blended along the great circle (``Quat4f.interpolate``), as in
Java3D whatever the flag.  Every step is Java's float arithmetic.

Java3D's arithmetic is kept as it is, including its quirks:

* the outgoing tangent's coefficients ``dsa``/``dsb`` use the *ith* key
  frame's tension, continuity and bias (Java3D computes the (i+1)th frame's
  values and leaves them unused);
* at the ends of the curve (a duplicated key frame, equal knots) the tangent
  is ``0.5·(dda + ddb)·ΔP`` instead of the knot-adjusted sum.
"""

from __future__ import annotations

from ....math._java_scalars import f32, jdiv, jsqrt
from ....math.vecmath import Point3f, Quat4f, Vector3f
from ...._naming import JavaNames
from .tcb_key_frame import TCBKeyFrame

__all__ = ["CubicSplineSegment"]

#: Legendre roots mapped to (root + 1) / 2, for the Gaussian quadrature of the speed on [0, u].
_MOD_ROOT = (0.046910077, 0.230765345, 0.5, 0.769234655, 0.953089922)
#: The Gauss-Legendre weights divided by 2.
_MOD_COEFF = (0.118463442, 0.239314335, 0.284444444, 0.239314335, 0.118463442)


def _sub(a, b) -> list:
    return [f32(a[k] - b[k]) for k in range(3)]


def _tangent(adj, wa, da, wb, db) -> list:
    """``adj * ((wa * da) + (wb * db))`` per component, in float."""
    return [f32(adj * f32(f32(wa * da[k]) + f32(wb * db[k]))) for k in range(3)]


def _hermite(p0, delta, dd, ds) -> tuple:
    """Java's c0..c3 from the start value, the difference and the two tangents (float)."""
    c0 = list(p0)
    c1 = list(dd)
    c2 = [f32(f32(f32(3 * delta[k]) - f32(2 * dd[k])) - ds[k]) for k in range(3)]
    c3 = [f32(f32(f32(-2 * delta[k]) + dd[k]) + ds[k]) for k in range(3)]
    return c0, c1, c2, c3


def _cubic(c, u: float) -> list:
    """``c0 + u * (c1 + u * (c2 + u * c3))`` per component, in float."""
    c0, c1, c2, c3 = c
    return [f32(c0[k] + f32(u * f32(c1[k] + f32(u * f32(c2[k] + f32(u * c3[k])))))) for k in range(3)]


def _lerp(a, b, u: float) -> list:
    """``a + ((b - a) * u)`` per component, in float."""
    return [f32(a[k] + f32(f32(b[k] - a[k]) * u)) for k in range(3)]


def _weights(kf1) -> tuple:
    """Java's ``(ddb, dda, dsb, dsa)``: the tangent weights, all from ``kf1``'s tension, continuity and bias.

    (Java3D computes ``1 - kf2.tension`` ... for the outgoing tangent and leaves them unused.)
    """
    one_minus_t_in = f32(1.0 - kf1.tension)
    one_minus_c_in = f32(1.0 - kf1.continuity)
    one_minus_b_in = f32(1.0 - kf1.bias)
    one_plus_c_in = f32(1.0 + kf1.continuity)
    one_plus_b_in = f32(1.0 + kf1.bias)
    ddb = f32(f32(one_minus_t_in * one_minus_c_in) * one_minus_b_in)
    dda = f32(f32(one_minus_t_in * one_plus_c_in) * one_plus_b_in)
    dsb = f32(f32(one_minus_t_in * one_plus_c_in) * one_minus_b_in)
    dsa = f32(f32(one_minus_t_in * one_minus_c_in) * one_plus_b_in)
    return ddb, dda, dsb, dsa


def _coefficients(frames, weights, value) -> tuple:
    """Java's ``computeHermiteCoefficients`` for one quantity (``value(kf)``: 3 floats): ``(c0, .., c3)``."""
    kf0, kf1, kf2, kf3 = frames
    ddb, dda, dsb, dsa = weights
    v0, v1, v2, v3 = (value(kf) for kf in frames)
    delta = _sub(v2, v1)
    if kf0.knot == kf1.knot:  # the first key frame of the animation
        ddab = f32(0.5 * f32(dda + ddb))
        dd = [f32(ddab * d) for d in delta]
    else:
        adj0 = f32(jdiv(f32(kf1.knot - kf0.knot), f32(kf2.knot - kf0.knot)))
        dd = _tangent(adj0, ddb, delta, dda, _sub(v1, v0))
    if kf2.knot == kf3.knot:  # the last key frame of the animation
        dsab = f32(0.5 * f32(dsa + dsb))
        ds = [f32(dsab * d) for d in delta]
    else:
        adj1 = f32(jdiv(f32(kf2.knot - kf1.knot), f32(kf3.knot - kf1.knot)))
        ds = _tangent(adj1, dsb, _sub(v3, v2), dsa, delta)
    return _hermite(v1, delta, dd, ds)


def _length(segment, u: float) -> float:
    """Java's ``computeLength(u)``: exact when linear, else 5-point Gauss-Legendre of the speed (float)."""
    u = f32(u)
    kf = segment.key_frame
    if segment.linear == 1:
        return f32(u * kf[2].position.distance(kf[1].position))
    _, c1, c2, c3 = segment._c
    result = 0.0
    for root, coeff in zip(_MOD_ROOT, _MOD_COEFF):
        x = f32(u * f32(root))
        v = [f32(c1[k] + f32(x * f32(f32(2 * c2[k]) + f32(f32(3 * x) * c3[k])))) for k in range(3)]
        speed = f32(jsqrt(f32(f32(f32(v[0] * v[0]) + f32(v[1] * v[1])) + f32(v[2] * v[2]))))
        result = f32(result + f32(f32(coeff) * speed))
    return f32(result * u)


class CubicSplineSegment(JavaNames):
    """Java3D ``CubicSplineSegment(kf0, kf1, kf2, kf3)``: the piece of curve from ``kf1`` to ``kf2``.

    The four key frames are copied.  ``CubicSplineSegment()`` is Java's
    package default constructor: an empty segment of length 0.  ``u`` runs
    from 0 (at ``kf1``) to 1 (at ``kf2``).
    """

    def __init__(self, kf0: TCBKeyFrame | None = None, kf1: TCBKeyFrame | None = None,
                 kf2: TCBKeyFrame | None = None, kf3: TCBKeyFrame | None = None) -> None:
        self.length = 0.0
        self.linear = 0
        self.key_frame = [None, None, None, None]
        self._c = self._e = None
        frames = (kf0, kf1, kf2, kf3)
        if all(kf is None for kf in frames):
            return
        for i, kf in enumerate(frames):
            if not isinstance(kf, TCBKeyFrame):
                raise TypeError(f"CubicSplineSegment: key frame {i} must be a TCBKeyFrame, "
                                f"got {type(kf).__name__}")
        self.key_frame = [TCBKeyFrame(kf) for kf in frames]
        if kf2.linear == 1:
            self.linear = 1
        else:
            self.linear = 0
            weights = _weights(kf1)
            self._c = _coefficients(frames, weights, lambda kf: kf.position)
            self._e = _coefficients(frames, weights, lambda kf: kf.scale)
        self.length = self.compute_length(1.0)

    def position_coefficients(self) -> tuple | None:
        """The cubic's coefficients ``(c0, c1, c2, c3)`` of position (Java3D's fields; None when linear)."""
        return None if self._c is None else tuple(tuple(c) for c in self._c)

    def scale_coefficients(self) -> tuple | None:
        """The cubic's coefficients ``(e0, e1, e2, e3)`` of scale (Java3D's fields; None when linear)."""
        return None if self._e is None else tuple(tuple(e) for e in self._e)

    def compute_length(self, u: float) -> float:
        """Java3D ``computeLength``: the arc length from ``kf1`` to ``u`` (quadrature; exact if linear)."""
        return _length(self, u)

    def get_interpolated_quaternion(self, u: float, new_quat: Quat4f | None = None) -> Quat4f:
        """Java3D ``getInterpolatedQuaternion``: fill ``new_quat`` (or a new Quat4f) at ``u`` and return it.

        Linear: ``q1 + (±q2 - q1)·u`` (q2 negated when ``q1·q2 < 0``), not
        normalized; spline: ``Quat4f.interpolate(q1, q2, u)``.
        """
        u = f32(u)
        out = Quat4f() if new_quat is None else new_quat
        q1, q2 = self.key_frame[1].quat, self.key_frame[2].quat
        if self.linear == 1:
            dot = f32(f32(f32(f32(q1.x * q2.x) + f32(q1.y * q2.y)) + f32(q1.z * q2.z)) + f32(q1.w * q2.w))
            a, b = tuple(q1), tuple(q2)
            if dot < 0:
                b = tuple(-c for c in b)
            out.set(*(f32(a[k] + f32(f32(b[k] - a[k]) * u)) for k in range(4)))
        else:
            out.interpolate(q1, q2, u)
        return out

    def get_interpolated_scale(self, u: float, new_scale: Point3f | None = None) -> Point3f:
        """Java3D ``getInterpolatedScale``: fill ``new_scale`` (or a new Point3f) at ``u`` and return it."""
        return self._fill(self.key_frame[1].scale, self.key_frame[2].scale, self._e, u,
                          Point3f() if new_scale is None else new_scale)

    def get_interpolated_position(self, u: float, new_pos: Point3f | None = None) -> Point3f:
        """Java3D ``getInterpolatedPosition``: fill ``new_pos`` (or a new Point3f) at ``u`` and return it."""
        return self._fill(self.key_frame[1].position, self.key_frame[2].position, self._c, u,
                          Point3f() if new_pos is None else new_pos)

    def get_interpolated_position_vector(self, u: float, new_pos: Vector3f | None = None) -> Vector3f:
        """Java3D ``getInterpolatedPositionVector``: as :meth:`get_interpolated_position`, into a Vector3f."""
        return self._fill(self.key_frame[1].position, self.key_frame[2].position, self._c, u,
                          Vector3f() if new_pos is None else new_pos)

    def get_interpolated_value(self, u: float) -> float:
        """Java3D ``getInterpolatedValue``: ``computeLength(u) / length`` (float)."""
        return f32(jdiv(self.compute_length(u), self.length))

    def _fill(self, a, b, coefficients, u, out):
        u = f32(u)
        values = _lerp(a, b, u) if self.linear == 1 else _cubic(coefficients, u)
        out.set(*values)
        return out
