"""Java3D ``Transform3D``: a 4x4 double matrix with lazy type classification.

Storage: ``t._m`` is a C-contiguous numpy float64 ``(4, 4)`` array, row-major
like Java's ``mat[16]``, for column vectors (translation in ``_m[:3, 3]``).
Other modules read ``t._m`` directly; code that writes into it must call
``t._invalidate()`` afterwards (the cached type, scale and rotation are then
recomputed), or better build a new ``Transform3D(array)``.

The classification state machine (type bits, dirty bits, cached SVD scale and
rotation) is a port of ``Transform3D.java`` 1.6.2, including its quirks, so
``get_type()``, ``get_scale()``, ``get(Quat4d)`` and friends return what Java
returns for the same sequence of calls: e.g. ``set(-1.0)`` is SCALE but not
RIGID while the same matrix loaded with ``set(double[16])`` is ORTHOGONAL|RIGID.
Checked against the Java classes (Debian's Java3D 1.5.2 jars, same algorithms):
classification, SVD scale/rotation factoring, products, inverses and
normalization agree bit for bit on random and degenerate matrices.

The module stays whole (~1,100 lines) because it mirrors one Java class file,
``Transform3D.java``: the classification state machine, the setters that mark it
dirty and the getters that read it share the same private fields; the numeric
kernels it calls live in :mod:`._java_scalars`, :mod:`._svd` and :mod:`._linalg`.
"""

from __future__ import annotations

import math

import numpy as np

from . import vecmath as _vm
from ._java_scalars import as_float, f32, jcos, jdiv, jsin, jsqrt, to_floats
from ._linalg import axis_angle_to_rot, lu_invert, quat_to_rot
from ._matrices import _length, _Matrix, _quat_from_rot
from ._svd import compute_svd, max3, t3d_almost_equal
from .._numbers import is_number as _is_number
from .._naming import JavaNames, java_property
from ..exceptions import SingularMatrixException

__all__ = ["Transform3D"]

ZERO, IDENTITY, SCALE, TRANSLATION = 0x01, 0x02, 0x04, 0x08
ORTHOGONAL, RIGID, CONGRUENT, AFFINE, NEGATIVE_DETERMINANT = 0x10, 0x20, 0x40, 0x80, 0x100
_ORTHO = 0x40000000  # internal: upper 3x3 columns mutually orthogonal
_NOT_SPECIAL = ~(ORTHOGONAL | IDENTITY | SCALE | TRANSLATION | ZERO)

# dirty bits
_AFFINE_BIT, _ORTHO_BIT, _CONGRUENT_BIT, _RIGID_BIT, _CLASSIFY_BIT = 0x01, 0x02, 0x04, 0x08, 0x10
_SCALE_BIT, _ROTATION_BIT, _SVD_BIT = 0x20, 0x40, 0x80
_ROTSCALESVD_DIRTY = _SCALE_BIT | _ROTATION_BIT | _SVD_BIT
_ALL_DIRTY = 0xFF
_AFFINE_PRODUCT_DIRTY = _ORTHO_BIT | _CONGRUENT_BIT | _RIGID_BIT | _CLASSIFY_BIT | _ROTSCALESVD_DIRTY

_EPS = 1.110223024e-16
_EPSILON = 1.0e-10
_IDENTITY16 = (1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)


def _zero(a: float) -> bool:
    return -1.0e-5 < a < 1.0e-5


def _one(a: float) -> bool:
    return 1.0 - 1.0e-5 < a < 1.0 + 1.0e-5


def _finite(values) -> bool:
    # a finite sum means every value is finite; a sum that overflowed to inf is checked value by value
    return math.isfinite(sum(values)) or all(map(math.isfinite, values))


def affine_last_row(m12: float, m13: float, m14: float, m15: float) -> bool:
    """Whether ``(m12, m13, m14, m15)`` is the last row of an affine transform, as ``isAffine`` tests it
    (the values being finite): 0, 0, 0, 1 within 1e-5."""
    return (-1.0e-5 < m12 < 1.0e-5 and -1.0e-5 < m13 < 1.0e-5 and -1.0e-5 < m14 < 1.0e-5
            and 1.0 - 1.0e-5 < m15 < 1.0 + 1.0e-5)


def _zero_translation(m) -> bool:
    return _zero(m[3]) and _zero(m[7]) and _zero(m[11])


def _rotate_zero(m) -> bool:
    return all(_zero(m[i]) for i in (1, 2, 4, 6, 8, 9))


def _with_upper(m, rot9):
    """Copy of the flat matrix ``m`` with its upper 3x3 replaced by ``rot9``."""
    out = list(m)
    out[0:3], out[4:7], out[8:11] = rot9[0:3], rot9[3:6], rot9[6:9]
    return out


def _rotation_matrix(rot9):
    return [*rot9[0:3], 0.0, *rot9[3:6], 0.0, *rot9[6:9], 0.0, 0.0, 0.0, 0.0, 1.0]


def _product(a, b, a_affine: bool, b_affine: bool):
    """a·b the way Transform3D.mul evaluates it (affine last rows taken as exactly 0,0,0,1)."""
    out = [0.0] * 16
    rows = (0, 4, 8) if a_affine else (0, 4, 8, 12)
    for r in rows:
        a0, a1, a2, a3 = a[r], a[r + 1], a[r + 2], a[r + 3]
        if b_affine:
            out[r] = a0 * b[0] + a1 * b[4] + a2 * b[8]
            out[r + 1] = a0 * b[1] + a1 * b[5] + a2 * b[9]
            out[r + 2] = a0 * b[2] + a1 * b[6] + a2 * b[10]
            out[r + 3] = a0 * b[3] + a1 * b[7] + a2 * b[11] + a3
        else:
            for c in range(4):
                out[r + c] = a0 * b[c] + a1 * b[4 + c] + a2 * b[8 + c] + a3 * b[12 + c]
    if a_affine:
        out[12:16] = [0.0, 0.0, 0.0, 1.0] if b_affine else b[12:16]
    return out


_EYE = np.eye(4)
_F64 = np.dtype(np.float64)  # native float64: the dtype object numpy gives every such array
_IDENTITY_TYPE = IDENTITY | SCALE | ORTHOGONAL | RIGID | CONGRUENT | AFFINE | TRANSLATION | _ORTHO


class Transform3D(JavaNames):
    """Java3D ``Transform3D``: a general 4x4 transform (row-major, column vectors).

    Constructors: ``Transform3D()`` identity; ``Transform3D(t1)`` copy;
    ``Transform3D(Matrix4d | Matrix4f)``; ``Transform3D(sequence of 16 | (4, 4)
    array)`` or 16 numbers; ``Transform3D(Quat4d | Matrix3d, Vector3d, scale)``.

    Python extras: ``to_array()``, ``numpy.asarray(t)``, ``copy()``, ``==``
    (exact, like Java ``equals``), properties ``matrix`` (numpy copy, settable),
    ``translation`` (Vector3d) and ``rotation`` (Quat4d), ``transform_point``,
    ``transform_vector`` and ``transform_normal``.

    Differences from Java3D: a plain length-4 sequence is refused where Java
    would distinguish Quat4d from AxisAngle4d by type (TypeError: pass a
    Quat4d or AxisAngle4d); ``transform`` of a plain sequence returns a new
    numpy array (length 3 = point, 4 = homogeneous, (N, 3) / (N, 4) batches).
    Transform3D is mutable, so it is unhashable.
    """

    ZERO = ZERO
    IDENTITY = IDENTITY
    SCALE = SCALE
    TRANSLATION = TRANSLATION
    ORTHOGONAL = ORTHOGONAL
    RIGID = RIGID
    CONGRUENT = CONGRUENT
    AFFINE = AFFINE
    NEGATIVE_DETERMINANT = NEGATIVE_DETERMINANT

    def __init__(self, *args):
        self._rot = None  # cached normalized rotation (row-major 3x3 list)
        self._scales = None  # cached scale factors (3 floats)
        self._auto_normalize = False
        if not args:  # set_identity's state, the matrix being the identity already
            self._m = _EYE.copy()
            self._type = _IDENTITY_TYPE
            self._dirty = _SCALE_BIT | _ROTATION_BIT
            return
        a = args[0] if len(args) == 1 else None
        if type(a) is np.ndarray and a.shape == (4, 4) and a.dtype == np.float64:
            self._m = a.copy()  # fast path used by the scene graph (a C-ordered copy)
            self._type, self._dirty = 0, _ALL_DIRTY
            return
        self._m = _EYE.copy()
        self._type = 0
        self._dirty = _ALL_DIRTY
        if len(args) == 1:
            if isinstance(a, Transform3D):
                self._set_copy(a)
            else:
                self._set_array(to_floats(a, 16, "matrix"))
        elif len(args) in (3, 16):
            self.set(*args)
        else:
            raise TypeError(f"Transform3D() takes 0, 1, 3 or 16 arguments, got {len(args)}")

    @classmethod
    def _from_array(cls, arr: np.ndarray) -> "Transform3D":
        """Wrap a C-contiguous float64 (4, 4) array without copying or checking it."""
        t = cls.__new__(cls)
        t._m, t._type, t._dirty, t._rot, t._scales, t._auto_normalize = arr, 0, _ALL_DIRTY, None, None, False
        return t

    @classmethod
    def _from_affine_array(cls, arr: np.ndarray) -> "Transform3D":
        """:meth:`_from_array` for an array the caller has found finite with :func:`affine_last_row`:
        its classification starts with what ``isAffine`` would find (the rest computed when asked)."""
        t = cls.__new__(cls)
        t._m, t._type, t._dirty, t._rot, t._scales, t._auto_normalize = (
            arr, AFFINE, _ALL_DIRTY & ~_AFFINE_BIT, None, None, False)
        return t

    # -- storage ---------------------------------------------------------------------------
    def _mat(self) -> list:
        return self._m.ravel().tolist()

    def _write(self, values) -> None:
        self._m[...] = np.asarray(values, dtype=np.float64).reshape(4, 4)

    def _invalidate(self) -> None:
        """Forget the cached classification after ``_m`` was written directly."""
        self._dirty, self._type = _ALL_DIRTY, 0

    def _after_general_set(self) -> None:
        self._dirty = _ALL_DIRTY
        if self._auto_normalize:
            self.normalize()

    # -- classification (Transform3D.java classify / classifyRigid / isOrtho ...) ------------
    def _is_ortho(self) -> bool:
        if self._dirty & _ORTHO_BIT:
            m = self._mat()
            ok = (_zero(m[0] * m[2] + m[4] * m[6] + m[8] * m[10])
                  and _zero(m[0] * m[1] + m[4] * m[5] + m[8] * m[9])
                  and _zero(m[1] * m[2] + m[5] * m[6] + m[9] * m[10]))
            self._type = (self._type | _ORTHO) if ok else (self._type & ~_ORTHO)
            self._dirty &= ~_ORTHO_BIT
            return ok
        return bool(self._type & _ORTHO)

    def _is_congruent(self) -> bool:
        if self._dirty & _CONGRUENT_BIT:
            self._classify_rigid()
        return bool(self._type & CONGRUENT)

    def is_affine(self) -> bool:
        """True when the last row is (0, 0, 0, 1) within 1e-5 and nothing is Inf/NaN (cached)."""
        if self._dirty & _AFFINE_BIT:
            self._classify_affine()
        return bool(self._type & AFFINE)

    def _classify_affine(self) -> None:
        m = self._mat()
        if affine_last_row(m[12], m[13], m[14], m[15]) and _finite(m):
            self._type |= AFFINE
        else:
            self._type &= ~AFFINE
        self._dirty &= ~_AFFINE_BIT

    def _classify_rigid(self) -> None:
        if self._dirty & _AFFINE_BIT:
            self._type &= _ORTHO
            self._classify_affine()
        else:
            self._type &= _ORTHO | AFFINE
        if self._type & AFFINE and self._is_ortho():
            if self._dirty & _SCALE_BIT:
                m = self._mat()
                s0 = m[0] * m[0] + m[4] * m[4] + m[8] * m[8]
                s1 = m[1] * m[1] + m[5] * m[5] + m[9] * m[9]
                if t3d_almost_equal(s0, s1):
                    s2 = m[2] * m[2] + m[6] * m[6] + m[10] * m[10]
                    if t3d_almost_equal(s2, s0):
                        self._type |= CONGRUENT | (RIGID if _one(s0) else 0)
            else:
                sc = self._scales if self._scales is not None else [0.0, 0.0, 0.0]
                if t3d_almost_equal(sc[0], sc[1]) and t3d_almost_equal(sc[0], sc[2]):
                    self._type |= CONGRUENT | (RIGID if _one(sc[0]) else 0)
        # Java's "dirtyBits &= (~RIGID_BIT | ~CONGRUENT_BIT)" clears nothing: the bits stay dirty.

    def _classify(self) -> None:
        if self._dirty & (_RIGID_BIT | _AFFINE_BIT | _CONGRUENT_BIT):
            self._classify_rigid()
        m, t = self._mat(), self._type
        if t & AFFINE:
            if t & CONGRUENT:
                if t & RIGID:
                    if _zero_translation(m):
                        t |= ORTHOGONAL
                        if _rotate_zero(m) and m[0] > 0 and m[5] > 0 and m[10] > 0:
                            t |= IDENTITY | SCALE | TRANSLATION
                    elif _rotate_zero(m):
                        t |= TRANSLATION
                elif _zero_translation(m) and _rotate_zero(m):
                    t |= SCALE
        elif (all(_zero(m[i]) for i in (12, 13, 14, 15)) and _zero_translation(m) and _rotate_zero(m)
              and _zero(m[0]) and _zero(m[5]) and _zero(m[10])):
            t |= ZERO
        self._type = t
        if not self.get_determinant_sign():
            self._type |= NEGATIVE_DETERMINANT
        self._dirty &= ~_CLASSIFY_BIT

    def get_type(self) -> int:
        """OR of every type flag this matrix belongs to (ZERO, IDENTITY, SCALE, ...)."""
        if self._dirty & _CLASSIFY_BIT:
            self._classify()
        return self._type & ~_ORTHO

    def get_best_type(self) -> int:
        """The least general type: first of ZERO, IDENTITY, SCALE, TRANSLATION, ORTHOGONAL,
        RIGID, CONGRUENT, AFFINE, NEGATIVE_DETERMINANT that applies (0 if none)."""
        t = self.get_type()
        for flag in (ZERO, IDENTITY, SCALE, TRANSLATION, ORTHOGONAL, RIGID, CONGRUENT, AFFINE,
                     NEGATIVE_DETERMINANT):
            if t & flag:
                return flag
        return 0

    def get_determinant_sign(self) -> bool:
        """True for a non-negative (or NaN) determinant."""
        det = self.determinant()
        return det != det or det >= 0

    def determinant(self) -> float:
        """Determinant (3x3 expansion when affine, full cofactor expansion otherwise)."""
        m = self._mat()
        if self.is_affine():
            return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) \
                + m[2] * (m[4] * m[9] - m[5] * m[8])
        return (m[0] * (m[5] * (m[10] * m[15] - m[11] * m[14]) - m[6] * (m[9] * m[15] - m[11] * m[13])
                        + m[7] * (m[9] * m[14] - m[10] * m[13]))
                - m[1] * (m[4] * (m[10] * m[15] - m[11] * m[14]) - m[6] * (m[8] * m[15] - m[11] * m[12])
                          + m[7] * (m[8] * m[14] - m[10] * m[12]))
                + m[2] * (m[4] * (m[9] * m[15] - m[11] * m[13]) - m[5] * (m[8] * m[15] - m[11] * m[12])
                          + m[7] * (m[8] * m[13] - m[9] * m[12]))
                - m[3] * (m[4] * (m[9] * m[14] - m[10] * m[13]) - m[5] * (m[8] * m[14] - m[10] * m[12])
                          + m[6] * (m[8] * m[13] - m[9] * m[12])))

    # -- cached scale / rotation (computeScales / computeScaleRotation) -------------------------
    def _svd(self) -> None:
        m = self._mat()
        self._scales, self._rot = compute_svd(m[0:3] + m[4:7] + m[8:11], transform3d=True)
        self._dirty &= ~_ROTSCALESVD_DIRTY

    def _compute_scales(self, force_svd: bool) -> None:
        if self._scales is None:
            self._scales = [0.0, 0.0, 0.0]
        if (not force_svd or not self._dirty & _SVD_BIT) and self.is_affine():
            if self._is_congruent():
                if not self._dirty & _RIGID_BIT and self._type & RIGID:
                    self._scales = [1.0, 1.0, 1.0]
                else:
                    m = self._mat()
                    self._scales = [math.sqrt(m[0] * m[0] + m[4] * m[4] + m[8] * m[8])] * 3
                self._dirty &= ~_SCALE_BIT
                return
            if self._is_ortho():
                self._scales = self._column_norms()
                self._dirty &= ~_SCALE_BIT
                return
        self._svd()

    def _column_norms(self) -> list:
        m = self._mat()
        return [math.sqrt(m[c] * m[c] + m[c + 4] * m[c + 4] + m[c + 8] * m[c + 8]) for c in range(3)]

    def _compute_scale_rotation(self, force_svd: bool) -> None:
        # Java's "dirtyBits &= (~ROTATION_BIT | ~SCALE_BIT)" is a no-op: only the SVD path clears bits.
        if (not force_svd or not self._dirty & _SVD_BIT) and self.is_affine():
            m = self._mat()
            upper = m[0:3] + m[4:7] + m[8:11]
            if self._is_congruent():
                if not self._dirty & _RIGID_BIT and self._type & RIGID:
                    self._rot, self._scales = upper, [1.0, 1.0, 1.0]
                    return
                s = math.sqrt(m[0] * m[0] + m[4] * m[4] + m[8] * m[8])
                if s == 0:
                    self._scales, self._rot = compute_svd(upper, transform3d=True)
                    return
                self._scales, inv = [s, s, s], 1.0 / s
                self._rot = [v * inv for v in upper]
                return
            if self._is_ortho():
                sc = self._column_norms()
                if 0.0 in sc:
                    self._scales, self._rot = compute_svd(upper, transform3d=True)
                    return
                inv = [1.0 / s for s in sc]
                self._scales, self._rot = sc, [upper[k] * inv[k % 3] for k in range(9)]
                return
        self._svd()

    def _rotation(self) -> list:
        if self._dirty & _ROTATION_BIT or self._rot is None:
            self._compute_scale_rotation(False)
        return self._rot

    def _scale_values(self) -> list:
        if self._dirty & _SCALE_BIT or self._scales is None:
            self._compute_scales(False)
        return self._scales

    # -- setters -------------------------------------------------------------------------
    def set_identity(self) -> None:
        """Identity matrix."""
        self._write(_IDENTITY16)
        self._type = IDENTITY | SCALE | ORTHOGONAL | RIGID | CONGRUENT | AFFINE | TRANSLATION | _ORTHO
        self._dirty = _SCALE_BIT | _ROTATION_BIT

    def set_zero(self) -> None:
        """All zeros."""
        self._m[...] = 0.0
        self._type = ZERO | _ORTHO
        self._dirty = _SCALE_BIT | _ROTATION_BIT

    def _set_rigid(self, values, inputs) -> None:
        """Whole-matrix rotation/translation setters: known RIGID unless an input is Inf/NaN."""
        self._write(values)
        if not _finite(inputs):
            self._dirty = _ALL_DIRTY
            return
        self._type = CONGRUENT | AFFINE | RIGID | _ORTHO
        self._dirty = _CLASSIFY_BIT | _ROTATION_BIT | _SCALE_BIT

    def rot_x(self, angle) -> None:
        """Replace with a counter-clockwise rotation of ``angle`` radians about X."""
        a = as_float(angle, "angle")
        s, c = jsin(a), jcos(a)
        self._set_rigid(_rotation_matrix([1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c]), (a,))

    def rot_y(self, angle) -> None:
        """Replace with a counter-clockwise rotation of ``angle`` radians about Y."""
        a = as_float(angle, "angle")
        s, c = jsin(a), jcos(a)
        self._set_rigid(_rotation_matrix([c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c]), (a,))

    def rot_z(self, angle) -> None:
        """Replace with a counter-clockwise rotation of ``angle`` radians about Z."""
        a = as_float(angle, "angle")
        s, c = jsin(a), jcos(a)
        self._set_rigid(_rotation_matrix([c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0]), (a,))

    def set_euler(self, euler) -> None:
        """Replace with the rotation Rz(euler.z) · Ry(euler.y) · Rx(euler.x) (static axes, X first)."""
        ex, ey, ez = to_floats(euler, 3, "euler")
        sa, sb, sc, ca, cb, cc = jsin(ex), jsin(ey), jsin(ez), jcos(ex), jcos(ey), jcos(ez)
        rot = [cb * cc, -(ca * sc) + (sa * sb * cc), (sa * sc) + (ca * sb * cc),
               cb * sc, (ca * cc) + (sa * sb * sc), -(sa * cc) + (ca * sb * sc),
               -sb, sa * cb, ca * cb]
        self._set_rigid(_rotation_matrix(rot), (ex, ey, ez))

    def set(self, *args) -> None:
        """Every Java3D ``set`` overload, chosen by argument count and type.

        ``set(t1)`` copy; ``set(Matrix4d/4f | 16 numbers | sequence of 16 | (4, 4)
        array)``; ``set(Matrix3d/3f | sequence of 9)`` upper 3x3, rest identity;
        ``set(Quat4d/4f)`` and ``set(AxisAngle4d/4f)`` rotation, rest identity;
        ``set(Vector3d | sequence of 3)`` pure translation; ``set(scale)`` uniform
        scale; ``set(scale, v)`` scale and translation v; ``set(v, scale)``
        translation v*scale; ``set(Quat | Matrix3, v, scale)``.
        """
        n = len(args)
        if n == 1:
            a = args[0]
            if type(a) is np.ndarray and a.dtype is _F64 and a.shape == (4, 4):
                # fast path (what _set_array does for these 16 values): one copy, classification reset
                self._m[...] = a
                self._dirty = _ALL_DIRTY
                if self._auto_normalize:
                    self.normalize()
                return
            self._set1(a)
        elif n == 2:
            a, b = args
            if _is_number(a):
                x, y, z = to_floats(b, 3, "v1")
                self._set_scale_translation(x, y, z, float(a))
            else:
                s = as_float(b, "scale")
                x, y, z = to_floats(a, 3, "v1")
                self._set_scale_translation(x * s, y * s, z * s, s)
        elif n == 3:
            self._set3(*args)
        elif n == 16:
            self._set_array(to_floats(args, 16, "matrix elements"))
        else:
            raise TypeError(f"Transform3D.set takes 1, 2, 3 or 16 arguments, got {n}")

    def _set1(self, a) -> None:
        if isinstance(a, Transform3D):
            self._set_copy(a)
        elif isinstance(a, _Matrix):
            (self._set_array if a._N == 4 else self._set_matrix3)(a._a.ravel().tolist())
        elif isinstance(a, _vm._QuatBase):
            self._set_quat(a)
        elif isinstance(a, _vm._AxisAngleBase):
            self._set_axis_angle(a)
        elif _is_number(a):
            self._set_scale_translation(0.0, 0.0, 0.0, float(a))
        else:
            size = _length(a)
            if size == 3:
                self._set_rigid(self._translation_matrix(to_floats(a, 3, "trans")), to_floats(a, 3, "trans"))
            elif size == 9:
                self._set_matrix3(list(to_floats(a, 9, "m1")))
            elif size == 4:
                raise TypeError("Transform3D.set: a plain 4-sequence is ambiguous; "
                                "pass a Quat4d or an AxisAngle4d")
            else:
                self._set_array(to_floats(a, 16, "matrix"))

    @staticmethod
    def _translation_matrix(v):
        return [1.0, 0.0, 0.0, v[0], 0.0, 1.0, 0.0, v[1], 0.0, 0.0, 1.0, v[2], 0.0, 0.0, 0.0, 1.0]

    def _set_copy(self, t1: "Transform3D") -> None:
        self._m[...] = t1._m
        self._type = t1._type
        self._dirty = t1._dirty | _ROTATION_BIT | _SCALE_BIT  # rot[] and scales[] are not copied
        self._auto_normalize = t1._auto_normalize

    def _set_array(self, values) -> None:
        self._write(values)
        self._after_general_set()

    def _set_matrix3(self, m9) -> None:
        self._write(_rotation_matrix(list(m9)))
        self._after_general_set()

    def _set_quat(self, q) -> None:
        vals = q._v
        rot9 = quat_to_rot(*vals, r=f32 if isinstance(q, _vm.Quat4f) else None)
        self._set_rigid(_rotation_matrix(rot9), vals)

    def _axis_angle_mag(self, a) -> float:
        x, y, z = a._v[0:3]
        if isinstance(a, _vm.AxisAngle4f):  # Java evaluates a1.x*a1.x + ... in float
            return math.sqrt(f32(f32(f32(x * x) + f32(y * y)) + f32(z * z)))
        return math.sqrt(x * x + y * y + z * z)

    def _set_axis_angle(self, a) -> None:
        mag = self._axis_angle_mag(a)
        if _zero(mag):
            self.set_identity()
            return
        x, y, z, angle = a._v
        mag = 1.0 / mag
        self._set_rigid(_rotation_matrix(axis_angle_to_rot(x * mag, y * mag, z * mag, angle)), a._v)

    def _set_scale_translation(self, x, y, z, scale) -> None:
        self._write([scale, 0.0, 0.0, x, 0.0, scale, 0.0, y, 0.0, 0.0, scale, z, 0.0, 0.0, 0.0, 1.0])
        self._scales = [scale, scale, scale]
        if not _finite((x, y, z, scale)):
            self._dirty = _ALL_DIRTY
            return
        self._type = AFFINE | CONGRUENT | _ORTHO
        self._dirty = _CLASSIFY_BIT | _ROTATION_BIT | _RIGID_BIT

    def _set3(self, rot, t1, s) -> None:
        t = to_floats(t1, 3, "t1")
        s = as_float(s, "s")
        if isinstance(rot, _vm._QuatBase) or (not isinstance(rot, _Matrix) and _length(rot) == 4):
            is_f = isinstance(rot, _vm.Quat4f)
            r9 = quat_to_rot(*to_floats(rot, 4, "q1"), r=f32 if is_f else None)
            floats = is_f and isinstance(t1, _vm.Vector3f)  # set(Quat4f, Vector3f, float): float products
            self._scales = [s, s, s]
            auto = False
        else:
            r9 = list(to_floats(rot, 9, "m1"))
            floats = isinstance(rot, _vm.Matrix3f) and isinstance(t1, _vm.Vector3f)
            auto = True
        if floats:
            s = f32(s)
        upper = [f32(v * s) if floats else v * s for v in r9]
        self._write([*upper[0:3], t[0], *upper[3:6], t[1], *upper[6:9], t[2], 0.0, 0.0, 0.0, 1.0])
        self._dirty = _ALL_DIRTY
        if auto and self._auto_normalize:
            self.normalize()

    def set_translation(self, trans) -> None:
        """Replace only the translation (m03, m13, m23); rotation and scale are kept."""
        vals = getattr(trans, "_v", None)  # a vecmath tuple (to_floats' first case, inlined: a move path)
        x, y, z = vals if vals is not None and len(vals) == 3 else to_floats(trans, 3, "trans")
        m = self._m
        m[0, 3] = x
        m[1, 3] = y
        m[2, 3] = z
        if not (math.isfinite(x + y + z) or (math.isfinite(x) and math.isfinite(y) and math.isfinite(z))):
            self._dirty = _ALL_DIRTY
            return
        self._type &= _NOT_SPECIAL
        self._dirty |= _CLASSIFY_BIT

    def set_rotation(self, value) -> None:
        """Replace the rotation (Quat4d/4f, AxisAngle4d/4f or Matrix3d/3f | 9-sequence),
        keeping the existing scale and translation."""
        sc = self._scale_values()
        m = self._mat()
        if isinstance(value, _vm._QuatBase):
            r9 = quat_to_rot(*value._v)
            self._write(_with_upper(m, [r9[k] * sc[k % 3] for k in range(9)]))
            self._rotation_set(value._v, clear_ortho_bit=True)
        elif isinstance(value, _vm._AxisAngleBase):
            mag = self._axis_angle_mag(value)
            if _zero(mag):
                r9 = [sc[0], 0.0, 0.0, 0.0, sc[1], 0.0, 0.0, 0.0, sc[2]]
            else:
                x, y, z, angle = value._v
                mag = 1.0 / mag
                r9 = axis_angle_to_rot(x * mag, y * mag, z * mag, angle)
                r9 = [r9[k] * sc[k % 3] for k in range(9)]
            self._write(_with_upper(m, r9))
            # Java's AxisAngle4f variant clears no bit ("&= (~ORTHO_BIT | ~SVD_BIT)").
            self._rotation_set(value._v, clear_ortho_bit=isinstance(value, _vm.AxisAngle4d))
        elif _length(value) == 4:
            raise TypeError("Transform3D.set_rotation: a plain 4-sequence is ambiguous; "
                            "pass a Quat4d or an AxisAngle4d")
        else:
            r9 = to_floats(value, 9, "m1")
            self._write(_with_upper(m, [r9[k] * sc[k % 3] for k in range(9)]))
            self._after_general_set()

    def _rotation_set(self, inputs, clear_ortho_bit: bool) -> None:
        if not _finite(inputs):
            self._dirty = _ALL_DIRTY
            return
        self._dirty |= _CLASSIFY_BIT | _ROTATION_BIT
        if clear_ortho_bit:
            self._dirty &= ~_ORTHO_BIT
        self._type = (self._type | _ORTHO) & _NOT_SPECIAL

    def set_rotation_scale(self, m1) -> None:
        """Replace the upper 3x3 with ``m1`` (Matrix3d/3f or 9 values)."""
        self._write(_with_upper(self._mat(), to_floats(m1, 9, "m1")))
        self._after_general_set()

    def get_rotation_scale(self, m1=None):
        """Copy the upper 3x3 into ``m1`` (a new Matrix3d without it) and return it."""
        m1 = _vm.Matrix3d() if m1 is None else m1
        m1.set(self._m[:3, :3].ravel().tolist())
        return m1

    def set_scale(self, scale) -> None:
        """Factor out the existing scale (SVD) and apply ``scale`` (a number or a 3-vector);
        rotation and translation are kept."""
        rot = self._rotation()
        if _is_number(scale):
            sc = [float(scale)] * 3
        else:
            sc = list(to_floats(scale, 3, "scale"))
        self._scales = sc
        self._write(_with_upper(self._mat(), [rot[k] * sc[k % 3] for k in range(9)]))
        if not _finite(sc):
            self._dirty = _ALL_DIRTY
            return
        self._dirty = (self._dirty | _CLASSIFY_BIT | _RIGID_BIT | _CONGRUENT_BIT | _SVD_BIT) & ~_SCALE_BIT

    def set_non_uniform_scale(self, x_scale, y_scale, z_scale) -> None:
        """Replace with diag(x, y, z, 1) (deprecated in Java3D: use set_scale(Vector3d))."""
        x, y, z = (as_float(v, n) for v, n in ((x_scale, "xScale"), (y_scale, "yScale"), (z_scale, "zScale")))
        self._scales = [x, y, z]
        self._write([x, 0.0, 0.0, 0.0, 0.0, y, 0.0, 0.0, 0.0, 0.0, z, 0.0, 0.0, 0.0, 0.0, 1.0])
        self._dirty = _ALL_DIRTY

    def set_auto_normalize(self, auto_normalize) -> None:
        """Normalize (SVD) after every later operation that changes the matrix; normalizes now."""
        self._auto_normalize = bool(auto_normalize)
        if self._auto_normalize:
            self.normalize()

    def get_auto_normalize(self) -> bool:
        """The auto-normalize flag (default False)."""
        return self._auto_normalize

    # -- getters ---------------------------------------------------------------------------
    def get(self, *args):
        """Fill the argument by its type and return it (Java's ``get`` overloads).

        ``get()`` a new Matrix4d; ``get(Matrix4d/4f)`` the matrix; ``get(Matrix3d/3f)``
        and ``get(Quat4d/4f)`` the normalized rotation; ``get(Vector3d/3f)`` the
        translation; ``get(list or array of 16)`` row-major values;
        ``get(q_or_m3, t)`` fills rotation and translation and returns the scale.
        """
        if not args:
            return _vm.Matrix4d(self._mat())
        if len(args) == 2:
            return self._get_rotation_translation(*args)
        if len(args) != 1:
            raise TypeError(f"Transform3D.get takes 0, 1 or 2 arguments, got {len(args)}")
        out = args[0]
        if isinstance(out, _Matrix):
            out.set(self._mat() if out._N == 4 else self._rotation())
        elif isinstance(out, _vm._QuatBase):
            _quat_from_rot(out, self._rotation(), _EPSILON)
        elif isinstance(out, _vm._Values):
            out.set(self._m[:3, 3].tolist())
        elif isinstance(out, (list, np.ndarray)):
            if _length(out) != 16:
                raise ValueError(f"Transform3D.get: matrix must have 16 components, got {_length(out)}")
            if isinstance(out, list):
                out[:] = self._mat()
            else:
                out.reshape(-1)[:] = self._mat()
        else:
            raise TypeError("Transform3D.get: pass a Matrix4d/3d, Quat4d, Vector3d or a list/array of 16, "
                            f"got {type(out).__name__}")
        return out

    def _get_rotation_translation(self, rot_out, trans_out) -> float:
        if self._dirty & _ROTATION_BIT or self._rot is None:
            self._compute_scale_rotation(False)
        elif self._dirty & _SCALE_BIT or self._scales is None:
            self._compute_scales(False)
        _fill(trans_out, self._m[:3, 3].tolist())
        scale = max3(self._scales)
        if isinstance(rot_out, _vm._QuatBase):
            _quat_from_rot(rot_out, self._rot, _EPSILON)
        else:
            rot_out.set(self._rot)
        if isinstance(trans_out, _vm.Vector3f) and isinstance(rot_out, (_vm.Quat4f, _vm.Matrix3f)):
            return f32(scale)
        return scale

    def get_scale(self, scale=None):
        """Largest SVD scale factor; with a 3-vector (or list) fill all three and return it."""
        sc = self._scale_values()
        if scale is None:
            return max3(sc)
        _fill(scale, list(sc))
        return scale

    def _distance_scale(self) -> float:
        """Java3D's package-private ``getDistanceScale()`` (used to scale bounding-sphere radii).

        The largest column length of the upper 3x3, or the cached scale when known.
        """
        if self._dirty & _SCALE_BIT or self._scales is None:
            m = self._mat()
            big = m[0] * m[0] + m[4] * m[4] + m[8] * m[8]
            if not self._dirty & _CONGRUENT_BIT and self._type & CONGRUENT:
                return math.sqrt(big)
            tmp = m[1] * m[1] + m[5] * m[5] + m[9] * m[9]
            big = tmp if tmp > big else big
            tmp = m[2] * m[2] + m[6] * m[6] + m[10] * m[10]
            return math.sqrt(tmp if tmp > big else big)
        return max3(self._scales)

    def _get_translation(self):
        return _vm.Vector3d(self._m[:3, 3].tolist())

    def _get_rotation_quat(self):
        return self.get(_vm.Quat4d())

    def to_array(self) -> np.ndarray:
        """The matrix as a new (4, 4) float64 numpy array."""
        return self._m.copy()

    matrix = java_property("to_array", "set", "The matrix as a (4, 4) numpy copy; assigning calls set().")
    translation = java_property("_get_translation", "set_translation", "Translation (Vector3d); settable.")
    rotation = java_property("_get_rotation_quat", "set_rotation", "Normalized rotation (Quat4d); settable.")

    # -- arithmetic ------------------------------------------------------------------------
    def _coerce(self, value, what) -> "Transform3D":
        return value if isinstance(value, Transform3D) else Transform3D._from_array(
            np.array(to_floats(value, 16, what), dtype=np.float64).reshape(4, 4))

    def _elementwise(self, values) -> None:
        self._write(values)
        self._after_general_set()

    def add(self, t1, t2=None) -> None:
        """``add(t1)``: this += t1; ``add(t1, t2)``: this = t1 + t2 (element-wise)."""
        a = self._mat() if t2 is None else self._coerce(t1, "t1")._mat()
        b = self._coerce(t1 if t2 is None else t2, "t1" if t2 is None else "t2")._mat()
        self._elementwise([x + y for x, y in zip(a, b)])

    def sub(self, t1, t2=None) -> None:
        """``sub(t1)``: this -= t1; ``sub(t1, t2)``: this = t1 - t2."""
        a = self._mat() if t2 is None else self._coerce(t1, "t1")._mat()
        b = self._coerce(t1 if t2 is None else t2, "t1" if t2 is None else "t2")._mat()
        self._elementwise([x - y for x, y in zip(a, b)])

    def scale_add(self, s, t1, t2=None) -> None:
        """``scale_add(s, t1)``: this = s*this + t1; ``scale_add(s, t1, t2)``: this = s*t1 + t2."""
        s = as_float(s, "s")
        a = self._mat() if t2 is None else self._coerce(t1, "t1")._mat()
        b = self._coerce(t1 if t2 is None else t2, "t1" if t2 is None else "t2")._mat()
        self._elementwise([s * x + y for x, y in zip(a, b)])

    def mul(self, *args) -> None:
        """``mul(t1)``: this = this · t1; ``mul(t1, t2)``: this = t1 · t2;
        ``mul(scalar)`` / ``mul(scalar, t1)`` multiply every element."""
        if len(args) == 1 and _is_number(args[0]):
            s = float(args[0])
            self._write([v * s for v in self._mat()])
            self._dirty = _ALL_DIRTY
        elif len(args) == 1:
            self._mul2(self, self._coerce(args[0], "t1"))
        elif len(args) == 2 and _is_number(args[0]):
            s = float(args[0])
            self._elementwise([v * s for v in self._coerce(args[1], "t1")._mat()])
        elif len(args) == 2:
            self._mul2(self._coerce(args[0], "t1"), self._coerce(args[1], "t2"))
        else:
            raise TypeError(f"Transform3D.mul takes 1 or 2 arguments, got {len(args)}")

    def _mul2(self, t1: "Transform3D", t2: "Transform3D") -> None:
        b_affine = t2.is_affine()
        a_affine = t1.is_affine()
        self._write(_product(t1._mat(), t2._mat(), a_affine, b_affine))
        if (not t1._dirty & _CONGRUENT_BIT and t1._type & CONGRUENT
                and not t2._dirty & _CONGRUENT_BIT and t2._type & CONGRUENT):
            self._type = t1._type & t2._type
            self._dirty = t1._dirty | t2._dirty | _CLASSIFY_BIT | _ROTSCALESVD_DIRTY | _RIGID_BIT
        else:
            self._dirty = _AFFINE_PRODUCT_DIRTY if (a_affine and b_affine) else _ALL_DIRTY
        if self._auto_normalize:
            self.normalize()

    def mul_inverse(self, t1, t2=None) -> None:
        """``mul_inverse(t1)``: this = this · t1⁻¹; ``mul_inverse(t1, t2)``: this = t1 · t2⁻¹."""
        inv = Transform3D()
        inv.invert(self._coerce(t1 if t2 is None else t2, "t1" if t2 is None else "t2"))
        if t2 is None:
            self.mul(inv)
        else:
            self.mul(t1, inv)

    def _transposed(self, t, what) -> "Transform3D":
        out = Transform3D()
        out.transpose(self._coerce(t, what))
        return out

    def mul_transpose_right(self, t1, t2) -> None:
        """this = t1 · t2ᵀ."""
        self.mul(t1, self._transposed(t2, "t2"))

    def mul_transpose_left(self, t1, t2) -> None:
        """this = t1ᵀ · t2."""
        self.mul(self._transposed(t1, "t1"), t2)

    def mul_transpose_both(self, t1, t2) -> None:
        """this = t1ᵀ · t2ᵀ."""
        self.mul(self._transposed(t1, "t1"), self._transposed(t2, "t2"))

    def transpose(self, t1=None) -> None:
        """Transpose in place, or set to the transpose of t1."""
        src = self if t1 is None else self._coerce(t1, "t1")
        self._elementwise(src._m.T.ravel().tolist())

    def invert(self, t1=None) -> None:
        """Invert in place, or set to the inverse of t1.

        Raises SingularMatrixException when the matrix is singular.
        """
        src = self if t1 is None else self._coerce(t1, "t1")
        if src.is_affine():
            self._invert_affine(src)
        else:
            self._invert_general(src)

    def _invert_affine(self, src: "Transform3D") -> None:
        m = src._mat()
        det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) \
            + m[2] * (m[4] * m[9] - m[5] * m[8])
        if det == 0.0:
            raise SingularMatrixException(f"Transform3D: matrix is singular\n{src}")
        s = ((m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3])
             * (m[4] * m[4] + m[5] * m[5] + m[6] * m[6] + m[7] * m[7])
             * (m[8] * m[8] + m[9] * m[9] + m[10] * m[10] + m[11] * m[11]))
        if det * det < _EPS * s:  # nearly singular: LU is more stable (Java bug 4227733)
            self._invert_general(src)
            return
        s = 1.0 / det
        r = [(m[5] * m[10] - m[9] * m[6]) * s, -(m[1] * m[10] - m[9] * m[2]) * s,
             (m[1] * m[6] - m[5] * m[2]) * s, -(m[4] * m[10] - m[8] * m[6]) * s,
             (m[0] * m[10] - m[8] * m[2]) * s, -(m[0] * m[6] - m[4] * m[2]) * s,
             (m[4] * m[9] - m[8] * m[5]) * s, -(m[0] * m[9] - m[8] * m[1]) * s,
             (m[0] * m[5] - m[4] * m[1]) * s]
        t = [-(m[3] * r[i] + m[7] * r[i + 1] + m[11] * r[i + 2]) for i in (0, 3, 6)]
        self._write([*r[0:3], t[0], *r[3:6], t[1], *r[6:9], t[2], 0.0, 0.0, 0.0, 1.0])
        if src is self:
            self._dirty |= _ROTSCALESVD_DIRTY | _CLASSIFY_BIT | _ORTHO_BIT
        else:
            self._dirty = src._dirty | _ROTSCALESVD_DIRTY | _CLASSIFY_BIT | _ORTHO_BIT
            self._type = src._type

    def _invert_general(self, src: "Transform3D") -> None:
        inv = lu_invert(src._mat(), 4)
        if inv is None:
            raise SingularMatrixException(f"Transform3D: matrix is singular\n{src}")
        self._write(inv)
        self._type, self._dirty = 0, _ALL_DIRTY

    def normalize(self, t1=None) -> None:
        """SVD-normalize the upper 3x3 (of this, or set to normalized t1), keeping the scale."""
        if t1 is not None:
            self.set(self._coerce(t1, "t1"))
        if not self.is_affine() and not _finite(self._mat()):
            return
        if self._dirty & (_ROTATION_BIT | _SVD_BIT) or self._rot is None:
            self._compute_scale_rotation(True)
        elif self._dirty & _SCALE_BIT or self._scales is None:
            self._compute_scales(True)
        rot, sc = self._rot, self._scales
        self._write(_with_upper(self._mat(), [rot[k] * sc[k % 3] for k in range(9)]))
        self._dirty = (self._dirty | _CLASSIFY_BIT) & ~_ORTHO_BIT
        self._type |= _ORTHO

    def normalize_cp(self, t1=None) -> None:
        """Cross-product normalization of the upper 3x3 (of this, or of t1), as Java3D does it."""
        if t1 is not None:
            self.set(self._coerce(t1, "t1"))
        if not self.is_affine() and not _finite(self._mat()):
            return
        sc = self._scale_values()
        m = self._mat()
        for c in (0, 1):
            mag = m[c] * m[c] + m[c + 4] * m[c + 4] + m[c + 8] * m[c + 8]
            if mag != 0:
                mag = 1.0 / math.sqrt(mag)
                m[c], m[c + 4], m[c + 8] = m[c] * mag, m[c + 4] * mag, m[c + 8] * mag
        m[2] = (m[4] * m[9] - m[5] * m[8]) * sc[0]
        m[6] = (m[1] * m[8] - m[0] * m[9]) * sc[1]
        m[10] = (m[0] * m[5] - m[1] * m[4]) * sc[2]
        m[0], m[1], m[4], m[5], m[8], m[9] = (m[0] * sc[0], m[1] * sc[0], m[4] * sc[1], m[5] * sc[1],
                                              m[8] * sc[2], m[9] * sc[2])
        self._write(m)
        self._dirty = (self._dirty | _CONGRUENT_BIT | _RIGID_BIT | _CLASSIFY_BIT | _ROTATION_BIT
                       | _SVD_BIT) & ~_ORTHO_BIT
        self._type |= _ORTHO

    # -- transforming points, vectors, normals ---------------------------------------------------
    def transform(self, src, out=None):
        """Transform a point (w = 1), a vector (w = 0, upper 3x3 only) or a 4-vector (full).

        With vecmath tuples: Point3d/3f as points, Vector3d/3f as vectors (not
        inverse-transpose: see ``transform_normal``), 4-tuples homogeneous; the
        result goes into ``out`` or back into ``src`` and is returned.  A plain
        sequence of 3 is a point, of 4 homogeneous; (N, 3) and (N, 4) arrays are
        batches; these return a new numpy array (or fill ``out``).
        """
        if isinstance(src, _vm._Tuple):
            n = src._N
            if n == 4:
                return _deliver(src, out, self._apply(src._v, 4))
            if n != 3:
                raise ValueError(f"Transform3D.transform: {type(src).__name__} has {n} components, "
                                 "not 3 or 4")
            is_vector = isinstance(src, (_vm.Vector3d, _vm.Vector3f))
            return _deliver(src, out, self._apply(src._v, 0 if is_vector else 1))
        return self._transform_plain(src, out, 1)

    def transform_point(self, point, out=None):
        """Transform as a point (w = 1) whatever the input type; plain input returns numpy."""
        if isinstance(point, _vm._Values):
            return _deliver(point, out, self._apply(to_floats(point, 3, "point"), 1))
        return self._transform_plain(point, out, 1)

    def transform_vector(self, vector, out=None):
        """Transform as a direction (w = 0: upper 3x3 only) whatever the input type."""
        if isinstance(vector, _vm._Values):
            return _deliver(vector, out, self._apply(to_floats(vector, 3, "vector"), 0))
        return self._transform_plain(vector, out, 0)

    def transform_normal(self, normal, out=None):
        """Transform a surface normal by the inverse transpose of the upper 3x3.

        Python extra: Java3D's ``transform(Vector3f normal)`` uses the plain upper
        3x3, which is wrong for non-uniform scales.  The result is not
        re-normalized.  SingularMatrixException when the upper 3x3 is singular.
        """
        m = self._mat()
        inv = lu_invert(m[0:3] + m[4:7] + m[8:11], 3)
        if inv is None:
            raise SingularMatrixException(f"Transform3D.transform_normal: singular upper 3x3\n{self}")
        it = np.array(inv).reshape(3, 3).T  # inverse transpose
        if isinstance(normal, _vm._Values):
            x, y, z = to_floats(normal, 3, "normal")
            return _deliver(normal, out, (it @ np.array([x, y, z])).tolist())
        arr = _as_points(normal, "normal", (3,))
        res = arr @ it.T
        return _fill_plain(out, res)

    def _apply(self, v, w):
        m = self._mat()
        if w == 4:
            x, y, z, w4 = v
            return [m[r] * x + m[r + 1] * y + m[r + 2] * z + m[r + 3] * w4 for r in (0, 4, 8, 12)]
        x, y, z = v
        if w:
            return [m[r] * x + m[r + 1] * y + m[r + 2] * z + m[r + 3] for r in (0, 4, 8)]
        return [m[r] * x + m[r + 1] * y + m[r + 2] * z for r in (0, 4, 8)]

    def _transform_plain(self, src, out, w):
        arr = _as_points(src, "point", (3, 4))
        if arr.ndim == 1:
            res = np.array(self._apply(arr.tolist(), 4 if arr.shape[0] == 4 else w))
        elif arr.shape[1] == 4:
            res = arr @ self._m.T
        else:
            res = arr @ self._m[:3, :3].T + (self._m[:3, 3] if w else 0.0)
        return _fill_plain(out, res)

    # -- view and projection helpers ------------------------------------------------------------
    def look_at(self, eye, center, up) -> None:
        """Replace with the view matrix (world -> eye) of an eye at ``eye`` looking at ``center``.

        Invert it to place a ViewPlatform.
        """
        ex, ey, ez = to_floats(eye, 3, "eye")
        cx, cy, cz = to_floats(center, 3, "center")
        ux, uy, uz = to_floats(up, 3, "up")
        fx, fy, fz = ex - cx, ey - cy, ez - cz
        inv = jdiv(1.0, jsqrt(fx * fx + fy * fy + fz * fz))
        fx, fy, fz = fx * inv, fy * inv, fz * inv
        inv = jdiv(1.0, jsqrt(ux * ux + uy * uy + uz * uz))
        ux, uy, uz = ux * inv, uy * inv, uz * inv
        sx, sy, sz = uy * fz - fy * uz, uz * fx - ux * fz, ux * fy - uy * fx
        inv = jdiv(1.0, jsqrt(sx * sx + sy * sy + sz * sz))
        sx, sy, sz = sx * inv, sy * inv, sz * inv
        ux, uy, uz = fy * sz - sy * fz, fz * sx - fx * sz, fx * sy - fy * sx
        rows = ((sx, sy, sz), (ux, uy, uz), (fx, fy, fz))
        vals = []
        for a, b, c in rows:
            vals += [a, b, c, -ex * a + -ey * b + -ez * c]
        self._write(vals + [0.0, 0.0, 0.0, 1.0])
        self._dirty = _ALL_DIRTY

    def frustum(self, left, right, bottom, top, near, far) -> None:
        """Replace with a perspective projection to right-handed clip coordinates (m22, m23 > 0)."""
        l, r, b, t, n, f = _box(left, right, bottom, top, near, far)
        dx, dy, dz = jdiv(1.0, r - l), jdiv(1.0, t - b), jdiv(1.0, f - n)
        self._write([(2.0 * n) * dx, 0.0, (r + l) * dx, 0.0, 0.0, (2.0 * n) * dy, (t + b) * dy, 0.0,
                     0.0, 0.0, (f + n) * dz, (2.0 * f * n) * dz, 0.0, 0.0, -1.0, 0.0])
        self._type, self._dirty = 0, _ALL_DIRTY

    def perspective(self, fovx, aspect, z_near, z_far) -> None:
        """Replace with a symmetric perspective projection; ``fovx`` is the horizontal field of view."""
        fov, a, n, f = (as_float(v, k) for v, k in zip((fovx, aspect, z_near, z_far),
                                                        ("fovx", "aspect", "zNear", "zFar")))
        half = fov * 0.5
        dz = f - n
        cot = jdiv(jcos(half), jsin(half))
        self._write([cot, 0.0, 0.0, 0.0, 0.0, cot * a, 0.0, 0.0,
                     0.0, 0.0, jdiv(f + n, dz), jdiv(2.0 * n * f, dz), 0.0, 0.0, -1.0, 0.0])
        self._type, self._dirty = 0, _ALL_DIRTY

    def ortho(self, left, right, bottom, top, near, far) -> None:
        """Replace with a parallel projection to right-handed clip coordinates."""
        l, r, b, t, n, f = _box(left, right, bottom, top, near, far)
        dx, dy, dz = jdiv(1.0, r - l), jdiv(1.0, t - b), jdiv(1.0, f - n)
        self._write([2.0 * dx, 0.0, 0.0, -(r + l) * dx, 0.0, 2.0 * dy, 0.0, -(t + b) * dy,
                     0.0, 0.0, 2.0 * dz, (f + n) * dz, 0.0, 0.0, 0.0, 1.0])
        self._dirty = _ALL_DIRTY

    # -- comparison and Python protocol -------------------------------------------------------
    def epsilon_equals(self, t1, epsilon) -> bool:
        """True when no element differs by more than ``epsilon`` (L-infinity distance)."""
        eps = as_float(epsilon, "epsilon")
        return all(not abs(a - b) > eps for a, b in zip(self._mat(), self._coerce(t1, "t1")._mat()))

    def equals(self, t1) -> bool:
        """Java ``equals``: every element exactly equal."""
        return isinstance(t1, Transform3D) and self.__eq__(t1) is True

    def __eq__(self, other):
        if isinstance(other, Transform3D):
            return bool(np.array_equal(self._m, other._m))
        return NotImplemented

    __hash__ = None

    def __array__(self, dtype=None, copy=None):
        return self._m.astype(dtype or np.float64, copy=True)

    def copy(self) -> "Transform3D":
        """A new Transform3D equal to this one (``Transform3D(self)``)."""
        return Transform3D(self)

    __copy__ = copy

    def __deepcopy__(self, memo):
        return Transform3D(self)

    def __reduce__(self):  # keeps the classification state, so a pickled copy classifies like the original
        state = (self._type, self._dirty, self._rot, self._scales, self._auto_normalize)
        return (_restore, (type(self), self._mat(), state))

    def __repr__(self):
        return f"Transform3D({self._m.tolist()!r})"

    def __str__(self):
        return "".join(", ".join(repr(v) for v in row) + "\n" for row in self._m.tolist())


def _restore(cls, values, state):
    t = cls._from_array(np.array(values, dtype=np.float64).reshape(4, 4))
    t._type, t._dirty, t._rot, t._scales, t._auto_normalize = state
    return t


def _box(*values):
    names = ("left", "right", "bottom", "top", "near", "far")
    return tuple(as_float(v, k) for v, k in zip(values, names))


def _fill(target, values) -> None:
    if isinstance(target, (_vm._Values, _Matrix)):
        target.set(values)
    elif isinstance(target, list):
        target[: len(values)] = values
    elif isinstance(target, np.ndarray):
        target.reshape(-1)[: len(values)] = values
    else:
        raise TypeError(f"cannot fill a {type(target).__name__}")


def _deliver(src, out, values):
    target = src if out is None else out
    _fill(target, values)
    return target


def _as_points(value, what, sizes):
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be a sequence of numbers, got {value!r}") from exc
    if arr.ndim not in (1, 2) or arr.shape[-1] not in sizes:
        want = " or ".join(str(s) for s in sizes)
        raise ValueError(f"{what} must have {want} components (or be an (N, {want}) array), "
                         f"got shape {arr.shape}")
    return arr


def _fill_plain(out, res):
    if out is None:
        return res
    if isinstance(out, np.ndarray):
        out[...] = res
    elif isinstance(out, list):
        out[:] = res.tolist()
    else:
        out.set(res.tolist())
    return out
