"""vecmath's Matrix3f/3d/4f/4d.

Private module: import the public names from :mod:`scenegraph.math.vecmath`.  The
numeric kernels live below: Java scalar semantics in :mod:`._java_scalars`, the
Givens-rotation SVD in :mod:`._svd`, the LU inverse and rotation formulas in
:mod:`._linalg`; they are re-exported here for ``scenegraph._matrices`` users.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from ._java_scalars import as_float, f32, jacos, jcos, jdiv, jsin, jsqrt, to_floats  # noqa: F401  (re-exported)
from ._linalg import axis_angle_to_rot, lu_invert, quat_to_rot  # noqa: F401  (re-exported)
from ._rotations import AxisAngle4d, SquareMatrixKind, _AxisAngleBase, _QuatBase
from ._svd import _EPS, compute_svd, m3d_almost_equal, max3, t3d_almost_equal  # noqa: F401  (re-exported)
from ._tuples import Vector3d, Vector3f, Vector4d
from .._numbers import is_number
from .._naming import JavaNames
from ..exceptions import SingularMatrixException

__all__ = ["Matrix3f", "Matrix3d", "Matrix4f", "Matrix4d", "to_floats"]


# -- matrices --------------------------------------------------------------------
class _Matrix(SquareMatrixKind, JavaNames):
    """Shared implementation of vecmath's square matrices (storage: numpy ``_a``)."""

    __slots__ = ("_a",)
    _N = 3
    _F = False  # float32 storage

    def __init__(self, *args):
        self._a = np.zeros((self._N, self._N))
        if args:
            self.set(*args)

    # storage ------------------------------------------------------------------
    def _store(self, values) -> None:
        arr = np.asarray(values, dtype=np.float64).reshape(self._N, self._N)
        self._a[...] = arr.astype(np.float32) if self._F else arr

    def _flat(self) -> list:
        return self._a.ravel().tolist()

    def _r(self, v: float) -> float:
        return f32(v) if self._F else v

    def _other(self, m, what="m1") -> list:
        return list(to_floats(m, self._N * self._N, what))

    def _index(self, i, what) -> int:
        if not isinstance(i, numbers.Integral) or not 0 <= i < self._N:
            raise IndexError(f"{type(self).__name__}: {what} must be 0..{self._N - 1}, got {i!r}")
        return int(i)

    # Python protocol ------------------------------------------------------------
    def to_array(self) -> np.ndarray:
        """A ``(N, N)`` float64 numpy copy."""
        return self._a.copy()

    def __array__(self, dtype=None, copy=None):
        return self._a.astype(dtype or np.float64, copy=True)

    def __getitem__(self, rc):
        r, c = rc
        return float(self._a[self._index(r, "row"), self._index(c, "column")])

    def __setitem__(self, rc, value):
        self.set_element(rc[0], rc[1], value)

    def __eq__(self, other):
        if isinstance(other, _Matrix) and other._N == self._N and other._F == self._F:
            return bool(np.array_equal(self._a, other._a))
        return NotImplemented

    __hash__ = None

    def __repr__(self):
        return f"{type(self).__name__}({self._a.tolist()!r})"

    def __str__(self):
        return "".join(", ".join(repr(v) for v in row) + "\n" for row in self._a.tolist())

    def copy(self):
        """A new matrix with the same values (Java ``clone()``)."""
        new = type(self).__new__(type(self))
        new._a = self._a.copy()
        return new

    __copy__ = clone = copy

    def __deepcopy__(self, memo):
        return self.copy()

    # elements, rows, columns --------------------------------------------------
    def get_element(self, row, column) -> float:
        """Element (row, column); IndexError outside 0..N-1."""
        return self[row, column]

    def set_element(self, row, column, value) -> None:
        """Set element (row, column)."""
        self._a[self._index(row, "row"), self._index(column, "column")] = self._r(as_float(value, "value"))

    def _fill(self, values, out):
        if out is None:
            return (Vector3d if self._N == 3 else Vector4d)(values)
        if isinstance(out, list):
            out[: self._N] = values
        elif isinstance(out, np.ndarray):
            out[: self._N] = values
        else:
            out.set(values)
        return out

    def get_row(self, row, v=None):
        """Copy a row into ``v`` (vector or list) and return it; a new Vector3d/4d without ``v``."""
        return self._fill(self._a[self._index(row, "row")].tolist(), v)

    def get_column(self, column, v=None):
        """Copy a column into ``v`` and return it (a new vector without ``v``)."""
        return self._fill(self._a[:, self._index(column, "column")].tolist(), v)

    def _vals(self, args, what):
        return to_floats(args[0] if len(args) == 1 else args, self._N, what)

    def set_row(self, row, *values) -> None:
        """``set_row(row, x, y, z[, w])`` or ``set_row(row, vector_or_sequence)``."""
        i = self._index(row, "row")
        self._a[i] = np.asarray(self._vals(values, "row values"), dtype=np.float32 if self._F else None)

    def set_column(self, column, *values) -> None:
        """``set_column(col, x, y, z[, w])`` or ``set_column(col, vector_or_sequence)``."""
        j = self._index(column, "column")
        self._a[:, j] = np.asarray(self._vals(values, "column values"), dtype=np.float32 if self._F else None)

    # whole-matrix operations --------------------------------------------------
    def set_identity(self) -> None:
        """Identity."""
        self._a[...] = np.eye(self._N)

    def set_zero(self) -> None:
        """All zeros."""
        self._a[...] = 0.0

    def _pair(self, args, name):
        if len(args) == 1:
            return self._a, np.asarray(self._other(args[0])).reshape(self._N, self._N)
        if len(args) == 2:
            return (np.asarray(self._other(args[0])).reshape(self._N, self._N),
                    np.asarray(self._other(args[1], "m2")).reshape(self._N, self._N))
        raise TypeError(f"{type(self).__name__}.{name} takes 1 or 2 arguments, got {len(args)}")

    def _scalar_or_pair(self, args, name, op):
        if args and is_number(args[0]):
            s = float(args[0])
            base = self._a if len(args) == 1 else np.asarray(self._other(args[1])).reshape(self._N, -1)
            self._store(op(base, s))
        else:
            a, b = self._pair(args, name)
            self._store(op(a, b))

    def add(self, *args) -> None:
        """``add(m1)``, ``add(m1, m2)``, ``add(scalar)``, ``add(scalar, m1)``."""
        self._scalar_or_pair(args, "add", np.add)

    def sub(self, *args) -> None:
        """``sub(m1)``: this -= m1; ``sub(m1, m2)``: this = m1 - m2."""
        a, b = self._pair(args, "sub")
        self._store(a - b)

    def mul(self, *args) -> None:
        """``mul(m1)``: this = this*m1; ``mul(m1, m2)``: this = m1*m2; ``mul(s)`` / ``mul(s, m1)`` scale."""
        if args and is_number(args[0]):
            self._scalar_or_pair(args, "mul", np.multiply)
        else:
            a, b = self._pair(args, "mul")
            self._store(a @ b)

    def mul_transpose_both(self, m1, m2) -> None:
        """this = m1ᵀ · m2ᵀ."""
        a, b = self._pair((m1, m2), "mul_transpose_both")
        self._store(a.T @ b.T)

    def mul_transpose_right(self, m1, m2) -> None:
        """this = m1 · m2ᵀ."""
        a, b = self._pair((m1, m2), "mul_transpose_right")
        self._store(a @ b.T)

    def mul_transpose_left(self, m1, m2) -> None:
        """this = m1ᵀ · m2."""
        a, b = self._pair((m1, m2), "mul_transpose_left")
        self._store(a.T @ b)

    def negate(self, m1=None) -> None:
        """this = -this, or -m1."""
        src = self._a if m1 is None else np.asarray(self._other(m1)).reshape(self._N, self._N)
        self._store(-src)

    def transpose(self, m1=None) -> None:
        """Transpose in place, or set to the transpose of m1."""
        src = self._a if m1 is None else np.asarray(self._other(m1)).reshape(self._N, self._N)
        self._store(src.T.copy())

    def invert(self, m1=None) -> None:
        """Invert in place (or set to m1⁻¹); SingularMatrixException when singular."""
        src = self._flat() if m1 is None else self._other(m1)
        inv = lu_invert(src, self._N)
        if inv is None:
            raise SingularMatrixException(f"{type(self).__name__}: matrix is singular\n{self}")
        self._store(inv)

    def epsilon_equals(self, m1, epsilon) -> bool:
        """True when every element differs by at most ``epsilon`` (L-infinity distance)."""
        other = self._other(m1)
        eps = as_float(epsilon, "epsilon")
        return all(not abs(a - b) > eps for a, b in zip(self._flat(), other))

    def equals(self, m1) -> bool:
        """Java ``equals``: exact element comparison."""
        return self.__eq__(m1) is True

    def _set_rot3(self, rot9) -> None:
        """Upper 3x3 = rot9 (row-major)."""
        self._a[:3, :3] = np.asarray(rot9, dtype=np.float64).reshape(3, 3).astype(
            np.float32 if self._F else np.float64)

    def rot_x(self, angle) -> None:
        """Counter-clockwise rotation about X (replaces the whole matrix)."""
        s, c = jsin(angle), jcos(angle)
        self.set_identity()
        self._set_rot3([1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c])

    def rot_y(self, angle) -> None:
        """Counter-clockwise rotation about Y (replaces the whole matrix)."""
        s, c = jsin(angle), jcos(angle)
        self.set_identity()
        self._set_rot3([c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c])

    def rot_z(self, angle) -> None:
        """Counter-clockwise rotation about Z (replaces the whole matrix)."""
        s, c = jsin(angle), jcos(angle)
        self.set_identity()
        self._set_rot3([c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0])

    def _scale_rotate(self):
        return compute_svd(self._a[:3, :3].ravel().tolist())

    def get_scale(self) -> float:
        """Largest of the SVD scale factors of the upper 3x3."""
        return max3(self._scale_rotate()[0])

    def _rotation_source(self, value):
        """Row-major 3x3 rotation from a quaternion, axis-angle or 3x3 matrix."""
        if isinstance(value, _QuatBase):
            return quat_to_rot(*value._v)
        if isinstance(value, _AxisAngleBase):
            raw = type(self) is Matrix3d and isinstance(value, AxisAngle4d)
            return _axis_angle_rot_vecmath(value._v, normalized_products=not raw)
        return list(to_floats(value, 9, "m1"))

    def _set_common(self, a):
        """set() overloads shared by Matrix3 and Matrix4; False when not handled."""
        n = self._N
        if is_number(a):
            self.set_zero()
            self._set_rot3([float(a), 0, 0, 0, float(a), 0, 0, 0, float(a)])
            if n == 4:
                self._a[3, 3] = 1.0
        elif isinstance(a, (_QuatBase, _AxisAngleBase)):
            self.set_identity()
            self._set_rot3(self._rotation_source(a))
        elif isinstance(a, _Matrix) and a._N == 3 and n == 4:
            self.set_identity()
            self._set_rot3(a._flat())
        else:
            return False
        return True


def _axis_angle_rot_vecmath(v, normalized_products: bool, zero_check: bool = True):
    """Matrix3d/4d.set(AxisAngle): identity under 1.11e-16 axis length.

    Matrix3d.set(AxisAngle4d) in Java forms the off-diagonal products from the
    raw axis (a1.x*a1.z ...), not the normalized one; that is reproduced when
    ``normalized_products`` is false (it only matters for non-unit axes).
    """
    x, y, z, angle = v
    mag = math.sqrt(x * x + y * y + z * z)
    if zero_check and mag < _EPS:
        return [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    mag = jdiv(1.0, mag)
    ax, ay, az = x * mag, y * mag, z * mag
    if normalized_products:
        return axis_angle_to_rot(ax, ay, az, angle)
    s, c = jsin(angle), jcos(angle)
    t = 1.0 - c
    xz, xy, yz = x * z, x * y, y * z
    return [t * ax * ax + c, t * xy - s * az, t * xz + s * ay,
            t * xy + s * az, t * ay * ay + c, t * yz - s * ax,
            t * xz - s * ay, t * yz + s * ax, t * az * az + c]


def _add_element_properties(cls, n):
    for i in range(n):
        for j in range(n):
            def fget(self, i=i, j=j):
                return float(self._a[i, j])

            def fset(self, value, i=i, j=j):
                self._a[i, j] = self._r(as_float(value, f"m{i}{j}"))

            setattr(cls, f"m{i}{j}", property(fget, fset, doc=f"Element row {i}, column {j}."))


class _Matrix3(_Matrix):
    __slots__ = ()
    _N = 3

    def set(self, *args) -> None:
        """``set(m1)`` copy; ``set(9 numbers | sequence | (3,3) array)``; ``set(scale)``;
        ``set(Quat4d/f)``; ``set(AxisAngle4d/f)``."""
        if len(args) == 9:
            self._store(to_floats(args, 9, "matrix elements"))
        elif len(args) != 1:
            raise TypeError(f"{type(self).__name__}.set takes 1 or 9 arguments, got {len(args)}")
        elif not self._set_common(args[0]):
            self._store(self._other(args[0], "matrix"))

    def set_scale(self, scale) -> None:
        """Factor out the current scale (SVD) and apply ``scale``."""
        _, rot = self._scale_rotate()
        self._store([v * as_float(scale, "scale") for v in rot])

    def normalize(self, m1=None) -> None:
        """SVD normalization: keep only the rotation (of this or of m1)."""
        src = self._flat() if m1 is None else self._other(m1)
        self._store(compute_svd(src)[1])

    def normalize_cp(self, m1=None) -> None:
        """Cross-product normalization (columns 0 and 1 normalized, column 2 = c0 x c1)."""
        m = self._flat() if m1 is None else self._other(m1)
        mag = jdiv(1.0, math.sqrt(m[0] * m[0] + m[3] * m[3] + m[6] * m[6]))
        m[0], m[3], m[6] = m[0] * mag, m[3] * mag, m[6] * mag
        mag = jdiv(1.0, math.sqrt(m[1] * m[1] + m[4] * m[4] + m[7] * m[7]))
        m[1], m[4], m[7] = m[1] * mag, m[4] * mag, m[7] * mag
        m[2] = m[3] * m[7] - m[4] * m[6]
        m[5] = m[1] * m[6] - m[0] * m[7]
        m[8] = m[0] * m[4] - m[1] * m[3]
        self._store(m)

    def determinant(self) -> float:
        """Determinant (Java's expansion)."""
        m = self._flat()
        return self._r(m[0] * (m[4] * m[8] - m[5] * m[7]) + m[1] * (m[5] * m[6] - m[3] * m[8])
                       + m[2] * (m[3] * m[7] - m[4] * m[6]))

    def transform(self, t, result=None):
        """result = this · t (t in place without ``result``); plain sequences give a new numpy array."""
        m = self._flat()
        x, y, z = to_floats(t, 3, "t")
        out = [m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z, m[6] * x + m[7] * y + m[8] * z]
        return _deliver(t, result, out)


def _deliver(src, result, values):
    """Write ``values`` into ``result`` (or back into ``src`` when it is a vecmath tuple)."""
    target = result if result is not None else src
    if hasattr(target, "_v"):
        target.set(values)
        return target
    if result is not None and isinstance(result, (list, np.ndarray)):
        result[:] = values
        return result
    return np.array(values)


class _Matrix4(_Matrix):
    __slots__ = ()
    _N = 4

    def set(self, *args) -> None:
        """Overloads of Matrix4d.set: ``(m1)``, ``(16 numbers | sequence | (4,4) array)``,
        ``(scale)``, ``(Quat)``, ``(AxisAngle)``, ``(Matrix3)``, ``(Vector3d)`` translation,
        ``(scale, Vector3d)``, ``(Vector3d, scale)``, ``(Quat|Matrix3, Vector3d, scale)``."""
        if len(args) == 16:
            self._store(to_floats(args, 16, "matrix elements"))
        elif len(args) == 1:
            self._set1(args[0])
        elif len(args) == 2:
            self._set2(*args)
        elif len(args) == 3:
            rot = self._rotation_source(args[0])
            t = to_floats(args[1], 3, "t1")
            s = as_float(args[2], "s")
            self.set_identity()
            self._set_rot3([v * s for v in rot])
            self._a[:3, 3] = t
        else:
            raise TypeError(f"{type(self).__name__}.set takes 1, 2, 3 or 16 arguments, got {len(args)}")

    def _set1(self, a):
        if self._set_common(a):
            return
        if _length(a) == 9:
            self.set_identity()
            self._set_rot3(to_floats(a, 9, "m1"))
            return
        vals = to_floats(a, 3, "trans") if (hasattr(a, "_v") and len(a._v) == 3) or _length(a) == 3 else None
        if vals is not None:
            self.set_identity()
            self._a[:3, 3] = vals
        else:
            self._store(self._other(a, "matrix"))

    def _set2(self, a, b):
        if isinstance(a, numbers.Real):
            s, t = as_float(a, "scale"), to_floats(b, 3, "v1")
        else:
            s, t = as_float(b, "scale"), to_floats(a, 3, "v1")
            t = tuple(v * s for v in t)
        self.set(s)
        self._a[:3, 3] = t

    def set_translation(self, trans) -> None:
        """Replace only the translation (m03, m13, m23)."""
        self._a[:3, 3] = [self._r(v) for v in to_floats(trans, 3, "trans")]

    def set_rotation_scale(self, m1) -> None:
        """Replace the upper 3x3."""
        self._set_rot3(self._other_n(m1, 9))

    def _other_n(self, m, n):
        return list(to_floats(m, n, "m1"))

    def get_rotation_scale(self, m1=None):
        """Copy the upper 3x3 into ``m1`` (a new Matrix3d without it) and return it."""
        m1 = Matrix3d() if m1 is None else m1
        m1.set(self._a[:3, :3].ravel().tolist())
        return m1

    def set_rotation(self, value) -> None:
        """Replace the rotation, keeping the SVD scale (Quat, AxisAngle or Matrix3).

        As in Java, the AxisAngle form has no zero-axis test and uses the raw
        axis in its off-diagonal products.
        """
        scales, _ = self._scale_rotate()
        if isinstance(value, _AxisAngleBase):
            rot = _axis_angle_rot_vecmath(value._v, normalized_products=False, zero_check=False)
        else:
            rot = self._rotation_source(value)
        self._set_rot3([rot[k] * scales[k % 3] for k in range(9)])

    def set_scale(self, scale) -> None:
        """Factor out the current scale (SVD) and apply ``scale``."""
        _, rot = self._scale_rotate()
        self._set_rot3([v * as_float(scale, "scale") for v in rot])

    def get(self, *args):
        """``get(Matrix3)`` normalized rotation; ``get(Quat)``; ``get(Vector3)`` translation;
        ``get(Matrix3, Vector3)`` returns the scale.  Fills and returns the argument."""
        if len(args) == 2:
            scales, rot = self._scale_rotate()
            args[0].set(rot)
            args[1].set(self._a[:3, 3].tolist())
            return max3(scales)
        if len(args) != 1:
            raise TypeError(f"{type(self).__name__}.get takes 1 or 2 arguments, got {len(args)}")
        out = args[0]
        if isinstance(out, _QuatBase):
            _quat_from_rot(out, self._scale_rotate()[1], 1.0e-30)
        elif isinstance(out, _Matrix):
            out.set(self._scale_rotate()[1])
        else:
            out.set(self._a[:3, 3].tolist())
        return out

    def determinant(self) -> float:
        """Determinant (Java's cofactor expansion along the first row)."""
        (m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33) = self._flat()
        det = m00 * (m11 * m22 * m33 + m12 * m23 * m31 + m13 * m21 * m32
                     - m13 * m22 * m31 - m11 * m23 * m32 - m12 * m21 * m33)
        det -= m01 * (m10 * m22 * m33 + m12 * m23 * m30 + m13 * m20 * m32
                      - m13 * m22 * m30 - m10 * m23 * m32 - m12 * m20 * m33)
        det += m02 * (m10 * m21 * m33 + m11 * m23 * m30 + m13 * m20 * m31
                      - m13 * m21 * m30 - m10 * m23 * m31 - m11 * m20 * m33)
        det -= m03 * (m10 * m21 * m32 + m11 * m22 * m30 + m12 * m20 * m31
                      - m12 * m21 * m30 - m10 * m22 * m31 - m11 * m20 * m32)
        return self._r(det)

    def transform(self, t, result=None):
        """Point3 (w=1), Vector3 (w=0) or 4-tuple (full) times this matrix.

        In place without ``result``.  A plain length-3 sequence is a point, a
        length-4 one homogeneous; both give a new numpy array.
        """
        m = self._flat()
        if _length(t) == 4:
            x, y, z, w = to_floats(t, 4, "vec")
            out = [m[r] * x + m[r + 1] * y + m[r + 2] * z + m[r + 3] * w for r in (0, 4, 8, 12)]
        else:
            x, y, z = to_floats(t, 3, "point")
            w = 0.0 if isinstance(t, (Vector3d, Vector3f)) else 1.0
            out = [m[r] * x + m[r + 1] * y + m[r + 2] * z + m[r + 3] * w for r in (0, 4, 8)]
        return _deliver(t, result, out)


def _length(value) -> int:
    vals = getattr(value, "_v", None)
    if vals is not None:
        return len(vals)
    try:
        return int(np.size(value)) if not isinstance(value, (str, bytes)) else -1
    except Exception:  # noqa: BLE001 - anything unsized
        return -1


def _quat_from_rot(q, rot, eps):
    """Java's get(Quat) branch structure from a row-major rotation ``rot``.

    The quaternion's own (possibly float32) fields are read back between steps,
    exactly as Java reads ``q1.w`` after storing it.
    """
    ww = 0.25 * (1.0 + rot[0] + rot[4] + rot[8])
    if not abs(ww) < eps:
        q.w = jsqrt(ww)
        ww = jdiv(0.25, q.w)
        q.x, q.y, q.z = (rot[7] - rot[5]) * ww, (rot[2] - rot[6]) * ww, (rot[3] - rot[1]) * ww
        return
    q.w = 0.0
    ww = -0.5 * (rot[4] + rot[8])
    if not abs(ww) < eps:
        q.x = jsqrt(ww)
        ww = jdiv(0.5, q.x)
        q.y, q.z = rot[3] * ww, rot[6] * ww
        return
    q.x = 0.0
    ww = 0.5 * (1.0 - rot[8])
    if not abs(ww) < eps:
        q.y = jsqrt(ww)
        q.z = jdiv(rot[7], 2.0 * q.y)
        return
    q.y, q.z = 0.0, 1.0


class Matrix3f(_Matrix3):
    """javax.vecmath ``Matrix3f``: a 3x3 matrix whose elements are float32 values.

    Fields ``m00`` .. ``m22`` are properties over a numpy array.  Constructors:
    ``()`` zeros, ``(9 numbers)``, ``(sequence of 9 | (3,3) array)``, ``(Matrix3d/3f)``.

    Differences from Java3D: arithmetic is done in double and rounded to float32
    when stored, so multi-step results can differ from Java's float arithmetic
    by one float ulp.
    """

    __slots__ = ()
    _F = True


class Matrix3d(_Matrix3):
    """javax.vecmath ``Matrix3d``: a 3x3 double matrix (rotations and scales).

    Constructors: ``()`` zeros, ``(9 numbers)``, ``(sequence of 9 | (3,3) array)``,
    ``(Matrix3d/3f)``.  ``set(AxisAngle4d)`` reproduces Java's use of the raw
    (unnormalized) axis in the off-diagonal terms.
    """

    __slots__ = ()


class Matrix4f(_Matrix4):
    """javax.vecmath ``Matrix4f``: a 4x4 matrix whose elements are float32 values.

    Constructors as Matrix4d.  Differences from Java3D: computed in double,
    rounded to float32 on store.
    """

    __slots__ = ()
    _F = True


class Matrix4d(_Matrix4):
    """javax.vecmath ``Matrix4d``: a 4x4 double matrix (row-major, column vectors).

    Constructors: ``()`` zeros, ``(16 numbers)``, ``(sequence of 16 | (4,4) array)``,
    ``(Matrix4d/4f)``, ``(Quat4d, Vector3d, scale)``, ``(Matrix3d, Vector3d, scale)``.
    ``get(Matrix3d)`` / ``get(Quat4d)`` return the SVD-normalized rotation, as in Java.
    """

    __slots__ = ()


for _cls, _n in ((Matrix3f, 3), (Matrix3d, 3), (Matrix4f, 4), (Matrix4d, 4)):
    _add_element_properties(_cls, _n)
