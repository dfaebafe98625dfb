"""javax.vecmath's tuples, points, vectors, texture coordinates and colours.

Private module: import the public names from :mod:`scenegraph.math.vecmath`, whose
docstring lists the differences from Java3D.  ``Tuple2f`` ... ``Color4f`` mirror their
javax.vecmath namesakes; the quaternions and axis-angles build on them in
:mod:`scenegraph.math._rotations`.
"""

from __future__ import annotations

import numpy as np

from ._java_scalars import _PLAIN, as_float, f32, jacos, jdiv, jsqrt, to_floats
from .._naming import JavaNames, java_property


def _dot(a, b, r) -> float:
    """a·b summed left to right, every operation rounded with ``r``."""
    acc = r(a[0] * b[0])
    for i in range(1, len(a)):
        acc = r(acc + r(a[i] * b[i]))
    return acc


class _Component:
    """Descriptor for one public field (x, y, z, w, angle): rounds on store."""

    __slots__ = ("i", "name")

    def __init__(self, i: int, name: str):
        self.i, self.name = i, name

    def __get__(self, obj, owner=None):
        return self if obj is None else obj._v[self.i]

    def __set__(self, obj, value):
        obj._v[self.i] = obj._r(as_float(value, f"{type(obj).__name__}.{self.name}"))


class _Values(JavaNames):
    """Storage and Python protocol shared by tuples and axis-angles."""

    __slots__ = ("_v",)
    _N = 3
    _r = staticmethod(float)  # rounding applied to every stored value
    _FAMILY = ("d", 3)  # Java equals() compares within one family (Tuple3d, Tuple3f, ...)
    _NAMES = ("x", "y", "z")

    def __init__(self, *args):
        if len(args) == self._N and set(map(type, args)) <= _PLAIN and type(self).set is _Values.set:
            # set()'s fast path, without the call (a class with its own set() goes through it)
            r = self._r
            self._v = list(map(float, args)) if r is float else [r(float(a)) for a in args]
            return
        self._v = [0.0] * self._N
        if args:
            self.set(*args)

    def _put(self, vals) -> None:
        r = self._r
        self._v = [r(v) for v in vals]

    def _vals(self, value, what="t1") -> tuple:
        return to_floats(value, self._N, what)

    def _scalar(self, value, what) -> float:
        return self._r(as_float(value, what))

    def set(self, *args) -> None:
        """Set from N numbers, or from one tuple / sequence / numpy array of N numbers."""
        if len(args) == self._N:
            if all(type(a) in _PLAIN for a in args):
                r = self._r
                self._v = [r(float(a)) for a in args]
            else:
                self._put(to_floats(args, self._N, f"{type(self).__name__} components"))
        elif len(args) == 1:
            self._set1(args[0])
        else:
            raise TypeError(f"{type(self).__name__}.set takes 1 or {self._N} arguments, got {len(args)}")

    def _set1(self, value) -> None:
        self._put(self._vals(value, "t1"))

    def get(self, t=None):
        """Copy the values into ``t`` (a tuple of this size, a list or an array) and return it.

        Without ``t`` return a plain Python tuple of floats.
        """
        if t is None:
            return tuple(self._v)
        if isinstance(t, _Values):
            t.set(self._v)
        else:
            t[: self._N] = self._v
        return t

    def epsilon_equals(self, t1, epsilon) -> bool:
        """True when no component differs by more than ``epsilon`` (Java: NaN differences pass)."""
        if t1 is None:
            return False
        eps = as_float(epsilon, "epsilon")
        return all(not abs(self._r(a - b)) > eps for a, b in zip(self._v, self._vals(t1)))

    def equals(self, t1) -> bool:
        """Java ``equals``: same tuple family and exactly equal components."""
        return self.__eq__(t1) is True

    # Python protocol ---------------------------------------------------------------
    def __eq__(self, other):
        if isinstance(other, _Values) and other._FAMILY == self._FAMILY:
            return all(a == b for a, b in zip(self._v, other._v))
        return NotImplemented

    __hash__ = None

    def __len__(self):
        return self._N

    def __iter__(self):
        return iter(list(self._v))

    def __getitem__(self, index):
        return self._v[index]

    def __setitem__(self, index, value):
        if isinstance(index, slice):
            raise TypeError(f"{type(self).__name__} does not support slice assignment")
        self._v[index] = self._r(as_float(value, f"{type(self).__name__}[{index}]"))

    def __array__(self, dtype=None, copy=None):
        return np.array(self._v, dtype=dtype or np.float64)

    def __repr__(self):
        return f"{type(self).__name__}({', '.join(repr(v) for v in self._v)})"

    def __str__(self):
        return "(" + ", ".join(repr(v) for v in self._v) + ")"

    def copy(self):
        """A new object of the same class with the same values (Java ``clone()``)."""
        new = type(self).__new__(type(self))
        new._v = list(self._v)
        return new

    __copy__ = clone = copy

    def __deepcopy__(self, memo):
        return self.copy()

    def __reduce__(self):
        return (_rebuild, (type(self), tuple(self._v)))

    # Java 1.5 accessors ----------------------------------------------------------
    def get_x(self) -> float:
        """Value of x."""
        return self._v[0]

    def set_x(self, x) -> None:
        """Set x."""
        self._v[0] = self._scalar(x, "x")

    def get_y(self) -> float:
        """Value of y."""
        return self._v[1]

    def set_y(self, y) -> None:
        """Set y."""
        self._v[1] = self._scalar(y, "y")


def _size(value) -> int:
    vals = getattr(value, "_v", None)
    if vals is not None:
        return len(vals)
    try:
        return len(value)
    except TypeError:
        return -1


def _rebuild(cls, values):
    obj = cls.__new__(cls)
    obj._v = list(values)
    return obj


class _Tuple(_Values):
    """Arithmetic of javax.vecmath ``Tuple2/3/4``."""

    __slots__ = ()
    _W_FROM3 = None  # w filled in when set from a 3-tuple (Point4: 1, Vector4: 0)

    def _set1(self, value) -> None:
        if self._W_FROM3 is not None and _size(value) == 3:
            self._put((*to_floats(value, 3, "t1"), self._W_FROM3))
        else:
            self._put(self._vals(value, "t1"))

    def _operands(self, t1, t2):
        if t2 is None:
            return self._v, self._vals(t1, "t1")
        return self._vals(t1, "t1"), self._vals(t2, "t2")

    def add(self, t1, t2=None) -> None:
        """``add(t1)``: this += t1; ``add(t1, t2)``: this = t1 + t2."""
        a, b = self._operands(t1, t2)
        self._put([x + y for x, y in zip(a, b)])

    def sub(self, t1, t2=None) -> None:
        """``sub(t1)``: this -= t1; ``sub(t1, t2)``: this = t1 - t2."""
        a, b = self._operands(t1, t2)
        self._put([x - y for x, y in zip(a, b)])

    def negate(self, t1=None) -> None:
        """this = -this, or -t1."""
        self._put([-x for x in (self._v if t1 is None else self._vals(t1))])

    def scale(self, s, t1=None) -> None:
        """``scale(s)``: this *= s; ``scale(s, t1)``: this = s * t1."""
        s = self._scalar(s, "s")
        self._put([s * x for x in (self._v if t1 is None else self._vals(t1))])

    def scale_add(self, s, t1, t2=None) -> None:
        """``scale_add(s, t1)``: this = s*this + t1; ``scale_add(s, t1, t2)``: this = s*t1 + t2."""
        s, r = self._scalar(s, "s"), self._r
        a, b = self._operands(t1, t2)
        self._put([r(s * x) + y for x, y in zip(a, b)])

    def absolute(self, t=None) -> None:
        """Each component to its absolute value (of this, or of t)."""
        self._put([abs(x) for x in (self._v if t is None else self._vals(t, "t"))])

    def clamp(self, min, max, t=None) -> None:  # noqa: A002 - Java parameter names
        """Clamp every component to [min, max] (of this, or of t)."""
        lo, hi = self._scalar(min, "min"), self._scalar(max, "max")
        src = self._v if t is None else self._vals(t, "t")
        self._put([hi if x > hi else lo if x < lo else x for x in src])

    def clamp_min(self, min, t=None) -> None:  # noqa: A002
        """Raise every component to at least ``min``."""
        lo = self._scalar(min, "min")
        self._put([lo if x < lo else x for x in (self._v if t is None else self._vals(t, "t"))])

    def clamp_max(self, max, t=None) -> None:  # noqa: A002
        """Lower every component to at most ``max``."""
        hi = self._scalar(max, "max")
        self._put([hi if x > hi else x for x in (self._v if t is None else self._vals(t, "t"))])

    def interpolate(self, t1, t2, alpha=None) -> None:
        """``interpolate(t1, alpha)``: this = (1-a)*this + a*t1;
        ``interpolate(t1, t2, alpha)``: this = (1-a)*t1 + a*t2."""
        if alpha is None:
            a, b, alpha = self._v, self._vals(t1, "t1"), t2
        else:
            a, b = self._vals(t1, "t1"), self._vals(t2, "t2")
        al, r = self._scalar(alpha, "alpha"), self._r
        one = r(1.0 - al)
        self._put([r(one * x) + r(al * y) for x, y in zip(a, b)])


class _Tuple2(_Tuple):
    __slots__ = ()
    _N = 2
    _NAMES = ("x", "y")
    x = _Component(0, "x")
    y = _Component(1, "y")


class _Tuple3(_Tuple):
    __slots__ = ()
    _N = 3
    x = _Component(0, "x")
    y = _Component(1, "y")
    z = _Component(2, "z")

    def get_z(self) -> float:
        """Value of z."""
        return self._v[2]

    def set_z(self, z) -> None:
        """Set z."""
        self._v[2] = self._scalar(z, "z")


class _Tuple4(_Tuple3):
    __slots__ = ()
    _N = 4
    _NAMES = ("x", "y", "z", "w")
    w = _Component(3, "w")

    def get_w(self) -> float:
        """Value of w."""
        return self._v[3]

    def set_w(self, w) -> None:
        """Set w."""
        self._v[3] = self._scalar(w, "w")


class Tuple2f(_Tuple2):
    """javax.vecmath ``Tuple2f``: x, y stored as float32."""

    __slots__ = ()
    _r = staticmethod(f32)
    _FAMILY = ("f", 2)


class Tuple2d(_Tuple2):
    """javax.vecmath ``Tuple2d``: x, y doubles."""

    __slots__ = ()
    _FAMILY = ("d", 2)


class Tuple3f(_Tuple3):
    """javax.vecmath ``Tuple3f``: x, y, z stored as float32."""

    __slots__ = ()
    _r = staticmethod(f32)
    _FAMILY = ("f", 3)


class Tuple3d(_Tuple3):
    """javax.vecmath ``Tuple3d``: x, y, z doubles."""

    __slots__ = ()
    _FAMILY = ("d", 3)


class Tuple4f(_Tuple4):
    """javax.vecmath ``Tuple4f``: x, y, z, w stored as float32."""

    __slots__ = ()
    _r = staticmethod(f32)
    _FAMILY = ("f", 4)


class Tuple4d(_Tuple4):
    """javax.vecmath ``Tuple4d``: x, y, z, w doubles."""

    __slots__ = ()
    _FAMILY = ("d", 4)


# -- points and vectors -------------------------------------------------------------
class _PointOps(JavaNames):
    __slots__ = ()

    def _diffs(self, p1):
        r = self._r
        return [r(a - b) for a, b in zip(self._v, self._vals(p1, "p1"))]

    def distance_squared(self, p1) -> float:
        """Squared Euclidean distance to p1."""
        d = self._diffs(p1)
        return _dot(d, d, self._r)

    def distance(self, p1) -> float:
        """Euclidean distance to p1."""
        return self._r(jsqrt(self.distance_squared(p1)))

    def distance_l1(self, p1) -> float:
        """Sum of the absolute component differences."""
        acc = 0.0
        for d in self._diffs(p1):
            acc = self._r(acc + abs(d))
        return acc

    def distance_linf(self, p1) -> float:
        """Largest absolute component difference."""
        best = 0.0
        for d in self._diffs(p1):
            best = best if best > abs(d) else abs(d)
        return best

    def project(self, p1) -> None:
        """Set to the projection of the 4D point p1: (x/w, y/w, z/w[, 1])."""
        x, y, z, w = to_floats(p1, 4, "p1")
        inv = self._r(jdiv(1.0, w))
        vals = [x * inv, y * inv, z * inv]
        self._put(vals if self._N == 3 else vals + [1.0])


class _VectorOps(JavaNames):
    __slots__ = ()

    def dot(self, v1) -> float:
        """Dot product with v1."""
        return _dot(self._v, self._vals(v1, "v1"), self._r)

    def length_squared(self) -> float:
        """Squared length."""
        return _dot(self._v, self._v, self._r)

    def length(self) -> float:
        """Length."""
        return self._r(jsqrt(self.length_squared()))

    def normalize(self, v1=None) -> None:
        """Normalize in place (or set to normalized v1); a zero vector becomes NaN as in Java."""
        src = self._v if v1 is None else self._vals(v1, "v1")
        norm = self._r(jdiv(1.0, jsqrt(_dot(src, src, self._r))))
        self._put([x * norm for x in src])

    def angle(self, v1) -> float:
        """Angle to v1 in radians, in [0, pi]."""
        other = type(self)(self._vals(v1, "v1"))
        v = self._r(jdiv(self.dot(other), self._r(self.length() * other.length())))
        v = -1.0 if v < -1.0 else 1.0 if v > 1.0 else v
        return self._r(jacos(v))


class _CrossOps(JavaNames):
    __slots__ = ()

    def cross(self, v1, v2) -> None:
        """this = v1 × v2."""
        (ax, ay, az), (bx, by, bz), r = self._vals(v1, "v1"), self._vals(v2, "v2"), self._r
        self._put([r(ay * bz) - r(az * by), r(bx * az) - r(bz * ax), r(ax * by) - r(ay * bx)])


class Point2f(_PointOps, Tuple2f):
    """javax.vecmath ``Point2f``: a 2D point (float32)."""

    __slots__ = ()


class Point2d(_PointOps, Tuple2d):
    """javax.vecmath ``Point2d``: a 2D point (double)."""

    __slots__ = ()


class Vector2f(_VectorOps, Tuple2f):
    """javax.vecmath ``Vector2f``: a 2D vector (float32)."""

    __slots__ = ()


class Vector2d(_VectorOps, Tuple2d):
    """javax.vecmath ``Vector2d``: a 2D vector (double)."""

    __slots__ = ()


class TexCoord2f(Tuple2f):
    """javax.vecmath ``TexCoord2f``: a 2D texture coordinate (s, t as x, y)."""

    __slots__ = ()


class Point3f(_PointOps, Tuple3f):
    """javax.vecmath ``Point3f``: a 3D point (float32); transformed with w = 1."""

    __slots__ = ()


class Point3d(_PointOps, Tuple3d):
    """javax.vecmath ``Point3d``: a 3D point (double); transformed with w = 1."""

    __slots__ = ()


class Vector3f(_CrossOps, _VectorOps, Tuple3f):
    """javax.vecmath ``Vector3f``: a 3D vector (float32); transformed with w = 0."""

    __slots__ = ()


class Vector3d(_CrossOps, _VectorOps, Tuple3d):
    """javax.vecmath ``Vector3d``: a 3D vector (double); transformed with w = 0."""

    __slots__ = ()


class TexCoord3f(Tuple3f):
    """javax.vecmath ``TexCoord3f``: a 3D texture coordinate."""

    __slots__ = ()


class Point4f(_PointOps, Tuple4f):
    """javax.vecmath ``Point4f``: a homogeneous point (float32); set from a 3-tuple gives w = 1."""

    __slots__ = ()
    _W_FROM3 = 1.0


class Point4d(_PointOps, Tuple4d):
    """javax.vecmath ``Point4d``: a homogeneous point (double); set from a 3-tuple gives w = 1."""

    __slots__ = ()
    _W_FROM3 = 1.0


class Vector4f(_VectorOps, Tuple4f):
    """javax.vecmath ``Vector4f``: a 4D vector (float32); set from a 3-tuple gives w = 0."""

    __slots__ = ()
    _W_FROM3 = 0.0


class Vector4d(_VectorOps, Tuple4d):
    """javax.vecmath ``Vector4d``: a 4D vector (double); set from a 3-tuple gives w = 0."""

    __slots__ = ()
    _W_FROM3 = 0.0


class TexCoord4f(Tuple4f):
    """javax.vecmath ``TexCoord4f``: a 4D texture coordinate."""

    __slots__ = ()


class Color3f(Tuple3f):
    """javax.vecmath ``Color3f``: an RGB color in x, y, z (floats, normally 0..1).

    Differences from Java3D: ``r``, ``g``, ``b`` are Python aliases of x, y, z;
    there is no java.awt.Color conversion.
    """

    __slots__ = ()
    r = java_property("get_x", "set_x", "Red (alias of x).")
    g = java_property("get_y", "set_y", "Green (alias of y).")
    b = java_property("get_z", "set_z", "Blue (alias of z).")


class Color4f(Tuple4f):
    """javax.vecmath ``Color4f``: an RGBA color in x, y, z, w.

    Differences from Java3D: ``r``, ``g``, ``b``, ``a`` are Python aliases of x, y, z, w.
    """

    __slots__ = ()
    r = java_property("get_x", "set_x", "Red (alias of x).")
    g = java_property("get_y", "set_y", "Green (alias of y).")
    b = java_property("get_z", "set_z", "Blue (alias of z).")
    a = java_property("get_w", "set_w", "Alpha (alias of w).")
