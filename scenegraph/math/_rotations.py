"""javax.vecmath's quaternions (Quat4f/4d) and axis-angles (AxisAngle4f/4d).

Private module: import the public names from :mod:`scenegraph.math.vecmath`.  Both
convert from and to the square matrices of :mod:`scenegraph.math._matrices`, which
sits above this module: the matrices subclass :class:`SquareMatrixKind`, so a
quaternion recognises one (``Quat4d.set(Matrix3d)``) without importing it.
"""

from __future__ import annotations

import math

from ._java_scalars import as_float, f32, jcos, jdiv, jsin, jsqrt, to_floats
from ._svd import compute_svd
from ._tuples import Tuple4d, Tuple4f, _Component, _dot, _Values
from .._naming import JavaNames


class SquareMatrixKind:
    """Base of vecmath's square matrices (Matrix3f/3d/4f/4d): row-major ``_a`` and size ``_N``.

    Lets the quaternion and axis-angle ``set(Matrix...)`` overloads recognise a
    matrix while :mod:`scenegraph.math._matrices` imports this module, not the reverse.
    """

    __slots__ = ()


# -- quaternions -----------------------------------------------------------------------
_QUAT_EPS = 0.000001
_QUAT_EPS2 = 1.0e-30


def _signed_sum(terms, r) -> float:
    """sum of ±a*b evaluated left to right with every operation rounded by ``r``."""
    sign, a, b = terms[0]
    acc = r(a * b) if sign > 0 else -r(a * b)
    for sign, a, b in terms[1:]:
        p = r(a * b)
        acc = r(acc + p) if sign > 0 else r(acc - p)
    return acc


def _quat_product(p, q, r):
    (x1, y1, z1, w1), (x2, y2, z2, w2) = p, q
    w = _signed_sum([(1, w1, w2), (-1, x1, x2), (-1, y1, y2), (-1, z1, z2)], r)
    x = _signed_sum([(1, w1, x2), (1, w2, x1), (1, y1, z2), (-1, z1, y2)], r)
    y = _signed_sum([(1, w1, y2), (1, w2, y1), (-1, x1, z2), (1, z1, x2)], r)
    z = _signed_sum([(1, w1, z2), (1, w2, z1), (1, x1, y2), (-1, y1, x2)], r)
    return [x, y, z, w]


class _QuatBase(JavaNames):
    """Quaternion operations of javax.vecmath ``Quat4f`` / ``Quat4d`` (layout x, y, z, w)."""

    __slots__ = ()

    def __init__(self, *args):
        self._v = [0.0] * 4
        if len(args) == 1 and isinstance(args[0], _QuatBase):
            self._put(args[0]._v)  # copy constructor: no normalization
        elif args:
            r = self._r
            vals = [r(v) for v in to_floats(args[0] if len(args) == 1 else args, 4, "quaternion")]
            mag = r(jdiv(1.0, jsqrt(_dot(vals, vals, r))))
            self._put([v * mag for v in vals])

    def _set1(self, value) -> None:
        if isinstance(value, SquareMatrixKind):
            self._set_matrix(value)
        elif isinstance(value, _AxisAngleBase):
            self._set_axis_angle(value._v)
        else:
            self._put(self._vals(value, "q1"))

    def _set_matrix(self, m) -> None:
        a = m._a
        m33 = float(a[3, 3]) if m._N == 4 else 1.0
        m00, m11, m22 = float(a[0, 0]), float(a[1, 1]), float(a[2, 2])
        ww = 0.25 * (m00 + m11 + m22 + m33)
        if ww >= 0:
            if ww >= _QUAT_EPS2:
                self.w = math.sqrt(ww)
                ww = 0.25 / self.w
                self.x = (float(a[2, 1]) - float(a[1, 2])) * ww
                self.y = (float(a[0, 2]) - float(a[2, 0])) * ww
                self.z = (float(a[1, 0]) - float(a[0, 1])) * ww
                return
        else:
            self._put((0.0, 0.0, 1.0, 0.0))
            return
        self.w = 0.0
        ww = -0.5 * (m11 + m22)
        if ww >= 0:
            if ww >= _QUAT_EPS2:
                self.x = math.sqrt(ww)
                ww = 0.5 / self.x
                self.y, self.z = float(a[1, 0]) * ww, float(a[2, 0]) * ww
                return
        else:
            self.x, self.y, self.z = 0.0, 0.0, 1.0
            return
        self.x = 0.0
        ww = 0.5 * (1.0 - m22)
        if ww >= _QUAT_EPS2:
            self.y = math.sqrt(ww)
            self.z = float(a[2, 1]) / (2.0 * self.y)
            return
        self.y, self.z = 0.0, 1.0

    def _set_axis_angle(self, v) -> None:
        x, y, z, angle = v
        amag = math.sqrt(x * x + y * y + z * z)
        if amag < _QUAT_EPS:
            self._put((0.0, 0.0, 0.0, 0.0))
            return
        amag = 1.0 / amag
        mag = jsin(angle / 2.0)
        self._put((x * amag * mag, y * amag * mag, z * amag * mag, jcos(angle / 2.0)))

    def conjugate(self, q1=None) -> None:
        """Negate x, y, z (of this, or set to the conjugate of q1)."""
        x, y, z, w = self._v if q1 is None else self._vals(q1, "q1")
        self._put((-x, -y, -z, w))

    def mul(self, q1, q2=None) -> None:
        """``mul(q1)``: this = this * q1; ``mul(q1, q2)``: this = q1 * q2 (Hamilton product)."""
        a, b = (self._v, self._vals(q1, "q1")) if q2 is None else (self._vals(q1, "q1"), self._vals(q2, "q2"))
        self._put(_quat_product(a, b, self._r))

    def mul_inverse(self, q1, q2=None) -> None:
        """``mul_inverse(q1)``: this = this * q1⁻¹; ``mul_inverse(q1, q2)``: this = q1 * q2⁻¹."""
        inv = type(self).__new__(type(self))
        inv._put(self._vals(q1 if q2 is None else q2, "q1" if q2 is None else "q2"))
        inv.inverse()
        if q2 is None:
            self.mul(inv)
        else:
            self.mul(q1, inv)

    def inverse(self, q1=None) -> None:
        """Quaternion inverse (of this, or of q1): conjugate / |q|²."""
        x, y, z, w = self._v if q1 is None else self._vals(q1, "q1")
        r = self._r
        norm = r(jdiv(1.0, _dot((w, x, y, z), (w, x, y, z), r)))
        self._put((-norm * x, -norm * y, -norm * z, norm * w))

    def normalize(self, q1=None) -> None:
        """Normalize (this, or set to normalized q1); a zero quaternion stays zero."""
        vals = self._v if q1 is None else self._vals(q1, "q1")
        r = self._r
        norm = _dot(vals, vals, r)
        if norm > 0.0:
            norm = r(jdiv(1.0, r(math.sqrt(norm))))
            self._put([norm * v for v in vals])
        else:
            self._put((0.0, 0.0, 0.0, 0.0))

    def interpolate(self, q1, q2, alpha=None) -> None:
        """Spherical linear interpolation (slerp).

        ``interpolate(q1, alpha)`` goes from this to q1; ``interpolate(q1, q2,
        alpha)`` from q1 to q2.  Like Java, the shorter arc is taken by negating
        q1 when the dot product is negative, but the argument itself is not
        modified (Java negates the caller's quaternion).
        """
        r = self._r
        towards_arg = alpha is None  # interpolate(q1, alpha): this -> q1
        if towards_arg:
            a, b, alpha = list(self._v), list(self._vals(q1, "q1")), q2
        else:
            a, b = list(self._vals(q1, "q1")), list(self._vals(q2, "q2"))
        al = self._scalar(alpha, "alpha")
        dot = _dot(a, b, r)
        if dot < 0:  # Java negates its argument q1 (b in the 2-argument form, a in the 3-argument one)
            if towards_arg:
                b = [-v for v in b]
            else:
                a = [-v for v in a]
            dot = -dot
        if (1.0 - dot) > _QUAT_EPS:
            om = math.acos(dot)
            sinom = math.sin(om)
            s1, s2 = math.sin((1.0 - al) * om) / sinom, math.sin(al * om) / sinom
        else:
            s1, s2 = 1.0 - al, al
        self._put([s1 * x + s2 * y for x, y in zip(a, b)])


class Quat4f(_QuatBase, Tuple4f):
    """javax.vecmath ``Quat4f``: a quaternion (x, y, z, w) stored as float32.

    ``Quat4f(x, y, z, w)`` and ``Quat4f(sequence)`` normalize, as in Java;
    ``Quat4f()`` is (0, 0, 0, 0); ``Quat4f(q)`` copies.  ``set`` never normalizes.
    """

    __slots__ = ()


class Quat4d(_QuatBase, Tuple4d):
    """javax.vecmath ``Quat4d``: a quaternion (x, y, z, w), w the scalar part.

    ``Quat4d(x, y, z, w)`` and ``Quat4d(sequence)`` normalize, as in Java;
    ``Quat4d()`` is (0, 0, 0, 0); ``Quat4d(q)`` copies.  ``set(...)`` takes 4
    numbers / a 4-tuple (not normalized), a Matrix3/4 or an AxisAngle4.
    """

    __slots__ = ()


# -- axis-angle ------------------------------------------------------------------------
_AA_EPS = 0.000001


class _AxisAngleBase(_Values):
    """Shared implementation of AxisAngle4f / AxisAngle4d (fields x, y, z, angle)."""

    __slots__ = ()
    _N = 4
    _NAMES = ("x", "y", "z", "angle")
    x = _Component(0, "x")
    y = _Component(1, "y")
    z = _Component(2, "z")
    angle = _Component(3, "angle")

    def __init__(self, *args):
        self._v = [0.0, 0.0, 1.0, 0.0]
        if args:
            self.set(*args)

    def set(self, *args) -> None:
        """``set(x, y, z, angle)``, ``set(axis, angle)``, ``set(AxisAngle | 4-sequence)``,
        ``set(Quat4d/f)``, ``set(Matrix3d/3f/4d/4f)``."""
        if len(args) == 2:
            self._put((*to_floats(args[0], 3, "axis"), as_float(args[1], "angle")))
        else:
            super().set(*args)

    def _set1(self, value) -> None:
        if isinstance(value, _QuatBase):
            self._set_quat(value._v)
        elif isinstance(value, SquareMatrixKind):
            a = value._a
            rot = a[:3, :3].ravel().tolist()
            if value._N == 4:
                rot = compute_svd(rot)[1]  # Matrix4d.get(Matrix3d): SVD-normalized rotation
            self._set_rot(rot)
        else:
            self._put(self._vals(value, "a1"))

    def _set_quat(self, q) -> None:
        qx, qy, qz, qw = q
        mag = qx * qx + qy * qy + qz * qz
        if mag > _AA_EPS:
            mag = math.sqrt(mag)
            inv = 1.0 / mag
            self._put((qx * inv, qy * inv, qz * inv, 2.0 * math.atan2(mag, qw)))
        else:
            self._put((0.0, 1.0, 0.0, 0.0))

    def _set_rot(self, m) -> None:
        # Java casts the axis differences and the angle to float even in AxisAngle4d.
        x, y, z = f32(m[7] - m[5]), f32(m[2] - m[6]), f32(m[3] - m[1])
        mag = x * x + y * y + z * z
        if mag > _AA_EPS:
            mag = math.sqrt(mag)
            angle = f32(math.atan2(0.5 * mag, 0.5 * (m[0] + m[4] + m[8] - 1.0)))
            inv = 1.0 / mag
            self._put((x * inv, y * inv, z * inv, angle))
        else:
            self._put((0.0, 1.0, 0.0, 0.0))

    def get_angle(self) -> float:
        """The angle in radians."""
        return self._v[3]

    def set_angle(self, angle) -> None:
        """Set the angle in radians."""
        self._v[3] = self._scalar(angle, "angle")

    def get_z(self) -> float:
        """Value of z."""
        return self._v[2]

    def set_z(self, z) -> None:
        """Set z."""
        self._v[2] = self._scalar(z, "z")


class AxisAngle4f(_AxisAngleBase):
    """javax.vecmath ``AxisAngle4f``: rotation of ``angle`` radians about (x, y, z), float32.

    ``AxisAngle4f()`` is axis (0, 0, 1), angle 0.
    """

    __slots__ = ()
    _r = staticmethod(f32)
    _FAMILY = ("axis-angle-f", 4)


class AxisAngle4d(_AxisAngleBase):
    """javax.vecmath ``AxisAngle4d``: rotation of ``angle`` radians about (x, y, z).

    ``AxisAngle4d()`` is axis (0, 0, 1), angle 0.  ``set(Matrix)`` rounds the
    axis differences and the angle to float32 exactly as Java does, so it is
    accurate to about 1e-7; ``set(Quat4d)`` is full precision.
    """

    __slots__ = ()
    _FAMILY = ("axis-angle-d", 4)
