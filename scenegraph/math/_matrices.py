"""vecmath's Matrix3f/3d/4f/4d and the numeric kernels vecmath and Transform3D share.

Private module: import the public names from :mod:`scenegraph.vecmath`.

The kernels follow javax.vecmath / Java3D where the algorithm decides the
result: the Givens-rotation SVD used to factor scale out of a matrix
(``compute_svd`` of ``Transform3D.java`` and ``Matrix3d.java``, whose two
copies differ only in their tolerance tests) and the Crout LU inverse.
Arithmetic is IEEE double like Java's, so results agree to the last bits.
"""

from __future__ import annotations

import math
import numbers
import struct

import numpy as np

from .._naming import JavaNames
from ..exceptions import SingularMatrixException

__all__ = ["Matrix3f", "Matrix3d", "Matrix4f", "Matrix4d", "to_floats"]

_F32 = struct.Struct("<f")
_NAN = float("nan")
_INF = float("inf")


# -- scalar helpers: Java float/double semantics --------------------------------
def f32(value: float) -> float:
    """``(float) value`` in Java: round a double to the nearest float32."""
    try:
        return _F32.unpack(_F32.pack(value))[0]
    except OverflowError:
        return math.copysign(_INF, value)


def jdiv(a: float, b: float) -> float:
    """Java double division: x/0 is +-Infinity and 0/0 is NaN instead of an exception."""
    try:
        return a / b
    except ZeroDivisionError:
        if a != a or a == 0.0:
            return _NAN
        return math.copysign(_INF, a) * math.copysign(1.0, b)


def jsqrt(value: float) -> float:
    """``Math.sqrt``: NaN for a negative argument instead of an exception."""
    return math.sqrt(value) if value >= 0.0 else _NAN


def jsin(a: float) -> float:
    """``Math.sin``: NaN for an infinite argument instead of an exception."""
    return math.sin(a) if math.isfinite(a) else _NAN


def jcos(a: float) -> float:
    """``Math.cos``: NaN for an infinite argument instead of an exception."""
    return math.cos(a) if math.isfinite(a) else _NAN


def jacos(a: float) -> float:
    """``Math.acos``: NaN outside [-1, 1] instead of an exception."""
    return math.acos(a) if -1.0 <= a <= 1.0 else _NAN


def _jmax(a: float, b: float) -> float:
    return a if a > b else b


def _jmin(a: float, b: float) -> float:
    return a if a < b else b


def as_float(value, what: str) -> float:
    """One number as a Python float; TypeError naming ``what`` otherwise."""
    if type(value) is float:
        return value
    if isinstance(value, numbers.Real) and not isinstance(value, (str, bytes)):
        return float(value)
    if isinstance(value, np.ndarray) and value.shape == () and value.dtype.kind in "biuf":
        return float(value)
    raise TypeError(f"{what} must be a number, got {type(value).__name__} {value!r}")


def to_floats(value, n: int, what: str, *, finite: bool = False) -> tuple:
    """``value`` as a tuple of ``n`` floats.

    Accepts a vecmath tuple/matrix, a Transform3D (n=16), any sequence of
    numbers or a numpy array of shape ``(n,)`` (or ``(k, k)`` with ``k*k == n``).
    Raises TypeError (not a sequence / not numbers) or ValueError (wrong length,
    or a NaN/Infinity when ``finite`` is true); the message names ``what``.
    """
    vals = getattr(value, "_v", None)
    if vals is not None and len(vals) == n:
        out = tuple(vals)
    elif type(value) in (list, tuple) and len(value) == n and all(type(v) in (float, int) for v in value):
        out = tuple(map(float, value))
    else:
        out = _to_floats_slow(value, n, what)
    if finite and not all(math.isfinite(v) for v in out):
        raise ValueError(f"{what} must be finite numbers, got {out}")
    return out


def _to_floats_slow(value, n, what):
    if isinstance(value, (str, bytes)) or isinstance(value, numbers.Number) or value is None:
        raise TypeError(f"{what} must be a sequence of {n} numbers, got {type(value).__name__} {value!r}")
    flat = getattr(value, "_a", None)
    if flat is None:
        flat = getattr(value, "_m", None)
    try:
        arr = np.asarray(value if flat is None else flat, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{what} must be a sequence of {n} numbers, got {value!r}") from exc
    k = math.isqrt(n)
    if arr.shape != (n,) and not (k * k == n and arr.shape == (k, k)):
        got = f"shape {arr.shape}" if arr.ndim != 1 else f"{arr.shape[0]} components"
        raise ValueError(f"{what} must have {n} components, got {got}")
    return tuple(arr.ravel().tolist())


# -- singular value decomposition (compute_svd of Transform3D / Matrix3d) --------
_EPS = 1.110223024e-16
_CONVERGE_TOL = 4.89e-15
_SAFMN2 = 2.002083095183101e-146
_SAFMX2 = 4.994797680505588e145


def t3d_almost_equal(a: float, b: float) -> bool:
    """Transform3D.almostEqual: absolute 1e-10, else relative 1e-4 (Java's branch structure)."""
    diff = a - b
    if diff >= 0:
        if diff < 1.0e-10:
            return True
        if b > 0 or a > -b:
            return diff < 1.0e-4 * a
        return diff < -1.0e-4 * b
    if diff > -1.0e-10:
        return True
    if b < 0 or -a > b:
        return diff > 1.0e-4 * a
    return diff > -1.0e-4 * b


def m3d_almost_equal(a: float, b: float) -> bool:
    """Matrix3d.almostEqual: absolute 1e-6, else relative 1e-4."""
    if a == b:
        return True
    diff = abs(a - b)
    if diff < 1.0e-6:
        return True
    abs_a, abs_b = abs(a), abs(b)
    big = abs_a if abs_a >= abs_b else abs_b
    return (diff / big) < 1.0e-4


def _d_sign(a: float, b: float) -> float:
    x = a if a >= 0 else -a
    return x if b >= 0 else -x


def _compute_shift(f: float, g: float, h: float) -> float:
    fa, ga, ha = abs(f), abs(g), abs(h)
    fhmn, fhmx = _jmin(fa, ha), _jmax(fa, ha)
    if fhmn == 0.0:
        return 0.0
    if ga < fhmx:
        as_ = fhmn / fhmx + 1.0
        at = (fhmx - fhmn) / fhmx
        d1 = ga / fhmx
        au = d1 * d1
        c = 2.0 / (math.sqrt(as_ * as_ + au) + math.sqrt(at * at + au))
        return fhmn * c
    au = fhmx / ga
    if au == 0.0:
        return fhmn * fhmx / ga
    as_ = fhmn / fhmx + 1.0
    at = (fhmx - fhmn) / fhmx
    d1, d2 = as_ * au, at * au
    c = 1.0 / (math.sqrt(d1 * d1 + 1.0) + math.sqrt(d2 * d2 + 1.0))
    ssmin = fhmn * c * au
    return ssmin + ssmin


def _compute_rot(f: float, g: float, sin: list, cos: list, index: int) -> float:
    if g == 0.0:
        cs, sn, r = 1.0, 0.0, f
    elif f == 0.0:
        cs, sn, r = 0.0, 1.0, g
    else:
        f1, g1 = f, g
        scale = _jmax(abs(f1), abs(g1))
        count, factor = 0, 1.0
        if scale >= _SAFMX2:
            while scale >= _SAFMX2 and count < 64:  # Java loops forever on Infinity
                count += 1
                f1, g1 = f1 * _SAFMN2, g1 * _SAFMN2
                scale = _jmax(abs(f1), abs(g1))
            factor = _SAFMX2
        elif scale <= _SAFMN2:
            while scale <= _SAFMN2 and count < 64:
                count += 1
                f1, g1 = f1 * _SAFMX2, g1 * _SAFMX2
                scale = _jmax(abs(f1), abs(g1))
            factor = _SAFMN2
        r = math.sqrt(f1 * f1 + g1 * g1)
        cs, sn = f1 / r, g1 / r
        for _ in range(count):
            r *= factor
        if abs(f) > abs(g) and cs < 0.0:
            cs, sn, r = -cs, -sn, -r
    sin[index] = sn
    cos[index] = cs
    return r


def _compute_2x2(f, g, h, sv, snl, csl, snr, csr, index) -> None:
    """LAPACK dlasv2 as ported in vecmath: singular values of [[f, g], [0, h]]."""
    ssmax, ssmin = sv[0], sv[1]
    clt = crt = slt = srt = 0.0
    ft, fa, ht, ha = f, abs(f), h, abs(h)
    pmax = 1
    swap = ha > fa
    if swap:
        pmax = 3
        ft, ht = ht, ft
        fa, ha = ha, fa
    gt, ga = g, abs(g)
    if ga == 0.0:
        sv[1], sv[0] = ha, fa
        return
    gasmal = True
    if ga > fa:
        pmax = 2
        if fa / ga < _EPS:
            gasmal = False
            ssmax = ga
            ssmin = fa / (ga / ha) if ha > 1.0 else fa / ga * ha
            clt, slt, srt, crt = 1.0, ht / gt, 1.0, ft / gt
    if gasmal:
        d = fa - ha
        l = 1.0 if d == fa else d / fa
        m = gt / ft
        t = 2.0 - l
        mm, tt = m * m, t * t
        s = math.sqrt(tt + mm)
        r = abs(m) if l == 0.0 else math.sqrt(l * l + mm)
        a = (s + r) * 0.5
        ssmin, ssmax = ha / a, fa * a
        if mm == 0.0:
            t = _d_sign(2.0, ft) * _d_sign(1.0, gt) if l == 0.0 else gt / _d_sign(d, ft) + m / t
        else:
            t = (m / (s + t) + m / (r + l)) * (a + 1.0)
        l = math.sqrt(t * t + 4.0)
        crt, srt = 2.0 / l, t / l
        clt = (crt + srt * m) / a
        slt = ht / ft * srt / a
    if swap:
        csl[0], snl[0], csr[0], snr[0] = srt, crt, slt, clt
    else:
        csl[0], snl[0], csr[0], snr[0] = clt, slt, crt, srt
    if pmax == 1:
        tsign = _d_sign(1.0, csr[0]) * _d_sign(1.0, csl[0]) * _d_sign(1.0, f)
    elif pmax == 2:
        tsign = _d_sign(1.0, snr[0]) * _d_sign(1.0, csl[0]) * _d_sign(1.0, g)
    else:
        tsign = _d_sign(1.0, snr[0]) * _d_sign(1.0, snl[0]) * _d_sign(1.0, h)
    sv[index] = _d_sign(ssmax, tsign)
    sv[index + 1] = _d_sign(ssmin, tsign * _d_sign(1.0, f) * _d_sign(1.0, h))


def _rot_rows(u, c, s, r0, r1):
    """Apply a Givens rotation to rows r0, r1 (offsets into a row-major 3x3 list)."""
    for j in range(3):
        ut = u[r0 + j]
        u[r0 + j] = c * ut + s * u[r1 + j]
        u[r1 + j] = -s * ut + c * u[r1 + j]


def _rot_cols(v, c, s, c0):
    """Apply a Givens rotation to columns c0, c0+1 of a row-major 3x3 list."""
    for r in (0, 3, 6):
        vt = v[r + c0]
        v[r + c0] = c * vt + s * v[r + c0 + 1]
        v[r + c0 + 1] = -s * vt + c * v[r + c0 + 1]


def _compute_qr(s: list, e: list, u: list, v: list) -> None:
    cosl, cosr, sinl, sinr = [0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]
    converged = abs(e[1]) < _CONVERGE_TOL or abs(e[0]) < _CONVERGE_TOL
    k = 0
    while k < 10 and not converged:
        shift = _compute_shift(s[1], e[1], s[2])
        f = (abs(s[0]) - shift) * (_d_sign(1.0, s[0]) + jdiv(shift, s[0]))
        _compute_rot(f, e[0], sinr, cosr, 0)
        f = cosr[0] * s[0] + sinr[0] * e[0]
        e[0] = cosr[0] * e[0] - sinr[0] * s[0]
        g = sinr[0] * s[1]
        s[1] = cosr[0] * s[1]
        s[0] = _compute_rot(f, g, sinl, cosl, 0)
        f = cosl[0] * e[0] + sinl[0] * s[1]
        s[1] = cosl[0] * s[1] - sinl[0] * e[0]
        g = sinl[0] * e[1]
        e[1] = cosl[0] * e[1]
        e[0] = _compute_rot(f, g, sinr, cosr, 1)
        f = cosr[1] * s[1] + sinr[1] * e[1]
        e[1] = cosr[1] * e[1] - sinr[1] * s[1]
        g = sinr[1] * s[2]
        s[2] = cosr[1] * s[2]
        s[1] = _compute_rot(f, g, sinl, cosl, 1)
        f = cosl[1] * e[1] + sinl[1] * s[2]
        s[2] = cosl[1] * s[2] - sinl[1] * e[1]
        e[1] = f
        _rot_rows(u, cosl[0], sinl[0], 0, 3)
        _rot_rows(u, cosl[1], sinl[1], 3, 6)
        _rot_cols(v, cosr[0], sinr[0], 0)
        _rot_cols(v, cosr[1], sinr[1], 1)
        converged = abs(e[1]) < _CONVERGE_TOL or abs(e[0]) < _CONVERGE_TOL
        k += 1
    if abs(e[1]) < _CONVERGE_TOL:
        _compute_2x2(s[0], e[0], s[1], s, sinl, cosl, sinr, cosr, 0)
        _rot_rows(u, cosl[0], sinl[0], 0, 3)
        _rot_cols(v, cosr[0], sinr[0], 0)
    else:
        _compute_2x2(s[1], e[1], s[2], s, sinl, cosl, sinr, cosr, 1)
        _rot_rows(u, cosl[0], sinl[0], 3, 6)
        _rot_cols(v, cosr[0], sinr[0], 1)


def _givens_u1(m):
    if m[3] * m[3] < _EPS:
        return [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    if m[0] * m[0] < _EPS:
        m[0:3], m[3:6] = m[3:6], [-m[0], -m[1], -m[2]]
        return [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    g = 1.0 / math.sqrt(m[0] * m[0] + m[3] * m[3])
    c, s = m[0] * g, m[3] * g
    top = [c * m[0] + s * m[3], c * m[1] + s * m[4], c * m[2] + s * m[5]]
    m[3:6] = [-s * m[0] + c * m[3], -s * m[1] + c * m[4], -s * m[2] + c * m[5]]
    m[0:3] = top
    return [c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0]


def _givens_u2(m, u):
    if m[6] * m[6] < _EPS:
        return
    if m[0] * m[0] < _EPS:
        m[0:3], m[6:9] = m[6:9], [-m[0], -m[1], -m[2]]
        u[0:3], u[6:9] = u[6:9], [-u[0], -u[1], -u[2]]
        return
    g = 1.0 / math.sqrt(m[0] * m[0] + m[6] * m[6])
    c, s = m[0] * g, m[6] * g
    top = [c * m[0] + s * m[6], c * m[1] + s * m[7], c * m[2] + s * m[8]]
    m[6:9] = [-s * m[0] + c * m[6], -s * m[1] + c * m[7], -s * m[2] + c * m[8]]
    m[0:3] = top
    u0, u1 = u[0], u[1]
    u[0], u[1], u[2] = c * u0, c * u1, s
    u[6], u[7], u[8] = -u0 * s, -u1 * s, c


def _givens_v1(m):
    if m[2] * m[2] < _EPS:
        return [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    if m[1] * m[1] < _EPS:
        m[1], m[4], m[7], m[2], m[5], m[8] = m[2], m[5], m[8], -m[1], -m[4], -m[7]
        return [1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]
    g = 1.0 / math.sqrt(m[1] * m[1] + m[2] * m[2])
    c, s = m[1] * g, m[2] * g
    for i in (1, 4, 7):
        a, b = m[i], m[i + 1]
        m[i], m[i + 1] = c * a + s * b, -s * a + c * b
    return [1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c]


def _givens_u3(m, u):
    if m[7] * m[7] < _EPS:
        return
    if m[4] * m[4] < _EPS:
        m[3:6], m[6:9] = m[6:9], [-m[3], -m[4], -m[5]]
        u[3:6], u[6:9] = u[6:9], [-u[3], -u[4], -u[5]]
        return
    g = 1.0 / math.sqrt(m[4] * m[4] + m[7] * m[7])
    c, s = m[4] * g, m[7] * g
    for arr in (m, u):
        for i in (3, 4, 5):
            a, b = arr[i], arr[i + 3]
            arr[i], arr[i + 3] = c * a + s * b, -s * a + c * b


def _transpose9(a):
    return [a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]]


def _mat_mul9(a, b):
    return [a[r] * b[c] + a[r + 1] * b[c + 3] + a[r + 2] * b[c + 6] for r in (0, 3, 6) for c in (0, 1, 2)]


def _order3(v):
    """Java's sort of three values (strict comparisons), as output slots."""
    if v[0] > v[1]:
        if v[0] > v[2]:
            return (0, 2, 1) if v[2] > v[1] else (0, 1, 2)
        return (2, 0, 1)
    if v[1] > v[2]:
        return (1, 2, 0) if v[2] > v[0] else (1, 0, 2)
    return (2, 1, 0)


def compute_svd(a9, transform3d: bool = False):
    """Factor a row-major 3x3 into ``(scales[3], rot[9])`` the way vecmath does.

    ``transform3d`` selects Transform3D's copy of the algorithm (its unity and
    equal-scale tolerances); otherwise Matrix3d's.  As in Java, a matrix whose
    singular values are all +-1 (an even number negative) returns scales 1 and
    the *unnormalized* input as rotation.
    """
    m = list(a9)
    u = _givens_u1(m)
    _givens_u2(m, u)
    v = _givens_v1(m)
    _givens_u3(m, u)
    s = [m[0], m[4], m[8]]
    e = [m[1], m[5]]
    if transform3d:
        if e[0] * e[0] > _EPS or e[1] * e[1] > _EPS:
            _compute_qr(s, e, u, v)
        unity = all(1.0 - 1.0e-5 < abs(x) < 1.0 + 1.0e-5 for x in s)
        equal = t3d_almost_equal
    else:
        if not (e[0] * e[0] < _EPS and e[1] * e[1] < _EPS):
            _compute_qr(s, e, u, v)
        unity = all(m3d_almost_equal(abs(x), 1.0) for x in s)
        equal = m3d_almost_equal
    if unity and sum(1 for x in s if x < 0.0) in (0, 2):
        return [1.0, 1.0, 1.0], list(a9)
    t1, t2 = _transpose9(u), _transpose9(v)
    for i in range(3):
        if s[i] < 0.0:
            s[i] = -s[i]
            t2[3 * i:3 * i + 3] = [-x for x in t2[3 * i:3 * i + 3]]
    rot = _mat_mul9(t1, t2)
    if equal(abs(s[0]), abs(s[1])) and equal(abs(s[1]), abs(s[2])):
        return s, rot
    out = _order3(s)
    mag = [m[0] * m[0] + m[1] * m[1] + m[2] * m[2], m[3] * m[3] + m[4] * m[4] + m[5] * m[5],
           m[6] * m[6] + m[7] * m[7] + m[8] * m[8]]
    rank = _order3(mag)  # rank[k] = input index placed k-th
    slot = [0, 0, 0]
    for k, idx in enumerate(rank):
        slot[idx] = k  # in0/in1/in2 of the Java code
    scales = [s[out[slot[i]]] for i in range(3)]
    rot_out = [0.0] * 9
    for col in range(3):
        src = out[slot[col]]
        rot_out[col], rot_out[col + 3], rot_out[col + 6] = rot[src], rot[src + 3], rot[src + 6]
    return scales, rot_out


def max3(v) -> float:
    """vecmath's max3 (strict comparisons, NaN falls through to the last value)."""
    if v[0] > v[1]:
        return v[0] if v[0] > v[2] else v[2]
    return v[1] if v[1] > v[2] else v[2]


# -- LU inverse (Numerical Recipes, as in Transform3D / Matrix3d / Matrix4d) -----
def lu_invert(flat, n: int):
    """Inverse of a row-major n x n list, or None when vecmath calls it singular."""
    a = list(flat)
    row_scale = []
    for i in range(n):
        big = 0.0
        for j in range(n):
            t = abs(a[i * n + j])
            if t > big:
                big = t
        if big == 0.0:
            return None
        row_scale.append(1.0 / big)
    perm = [0] * n
    for j in range(n):
        for i in range(j):
            s = a[i * n + j]
            for k in range(i):
                s -= a[i * n + k] * a[k * n + j]
            a[i * n + j] = s
        big, imax = 0.0, -1
        for i in range(j, n):
            s = a[i * n + j]
            for k in range(j):
                s -= a[i * n + k] * a[k * n + j]
            a[i * n + j] = s
            t = row_scale[i] * abs(s)
            if t >= big:
                big, imax = t, i
        if imax < 0:
            return None
        if j != imax:
            a[imax * n:imax * n + n], a[j * n:j * n + n] = a[j * n:j * n + n], a[imax * n:imax * n + n]
            row_scale[imax] = row_scale[j]
        perm[j] = imax
        if a[j * n + j] == 0.0:
            return None
        if j != n - 1:
            t = 1.0 / a[j * n + j]
            for i in range(j + 1, n):
                a[i * n + j] *= t
    return _lu_back(a, perm, n)


def _lu_back(lu, perm, n):
    b = [1.0 if i == j else 0.0 for i in range(n) for j in range(n)]
    for k in range(n):
        ii = -1
        for i in range(n):
            ip = perm[i]
            s = b[ip * n + k]
            b[ip * n + k] = b[i * n + k]
            if ii >= 0:
                for j in range(ii, i):
                    s -= lu[i * n + j] * b[j * n + k]
            elif s != 0.0:
                ii = i
            b[i * n + k] = s
        for i in range(n - 1, -1, -1):
            s = b[i * n + k]
            for j in range(i + 1, n):
                s -= lu[i * n + j] * b[j * n + k]
            b[i * n + k] = s / lu[i * n + i]
    return b


# -- rotation formulas shared by matrices, quaternions and Transform3D -----------
def quat_to_rot(x, y, z, w, r=None):
    """Row-major 3x3 of a (not necessarily unit) quaternion.

    With ``r`` (a float32 rounding function) every operation is rounded, which
    reproduces Java's ``1.0f - 2.0f*q1.y*q1.y ...`` float arithmetic exactly.
    """
    if r is None:
        return [1.0 - 2.0 * y * y - 2.0 * z * z, 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
                2.0 * (x * y + w * z), 1.0 - 2.0 * x * x - 2.0 * z * z, 2.0 * (y * z - w * x),
                2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * x * x - 2.0 * y * y]

    def diag(a, b):
        return r(r(1.0 - r(r(2.0 * a) * a)) - r(r(2.0 * b) * b))

    def plus(a, b, c, d):
        return r(2.0 * r(r(a * b) + r(c * d)))

    def minus(a, b, c, d):
        return r(2.0 * r(r(a * b) - r(c * d)))

    return [diag(y, z), minus(x, y, w, z), plus(x, z, w, y),
            plus(x, y, w, z), diag(x, z), minus(y, z, w, x),
            minus(x, z, w, y), plus(y, z, w, x), diag(x, y)]


def axis_angle_to_rot(ax, ay, az, angle):
    """Row-major 3x3 of a rotation about the unit axis (ax, ay, az)."""
    s, c = jsin(angle), jcos(angle)
    t = 1.0 - c
    xz, xy, yz = ax * az, ax * ay, ay * az
    return [t * ax * ax + c, t * xy - s * az, t * xz + s * ay,
            t * xy + s * az, t * ay * ay + c, t * yz - s * ax,
            t * xz - s * ay, t * yz + s * ax, t * az * az + c]


def _vm():
    from . import vecmath  # lazy: vecmath imports this module

    return vecmath


# -- matrices --------------------------------------------------------------------
class _Matrix(JavaNames):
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
            vm = _vm()
            return (vm.Vector3d if self._N == 3 else vm.Vector4d)(values)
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
        if args and isinstance(args[0], numbers.Real) and not isinstance(args[0], bool):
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
        if args and isinstance(args[0], numbers.Real) and not isinstance(args[0], bool):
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
        vm = _vm()
        if isinstance(value, vm._QuatBase):
            return quat_to_rot(*value._v)
        if isinstance(value, vm._AxisAngleBase):
            raw = type(self) is Matrix3d and isinstance(value, vm.AxisAngle4d)
            return _axis_angle_rot_vecmath(value._v, normalized_products=not raw)
        return list(to_floats(value, 9, "m1"))

    def _set_common(self, a):
        """set() overloads shared by Matrix3 and Matrix4; False when not handled."""
        vm = _vm()
        n = self._N
        if isinstance(a, numbers.Real) and not isinstance(a, bool):
            self.set_zero()
            self._set_rot3([float(a), 0, 0, 0, float(a), 0, 0, 0, float(a)])
            if n == 4:
                self._a[3, 3] = 1.0
        elif isinstance(a, (vm._QuatBase, vm._AxisAngleBase)):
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
        m1 = _vm().Matrix3d() if m1 is None else m1
        m1.set(self._a[:3, :3].ravel().tolist())
        return m1

    def set_rotation(self, value) -> None:
        """Replace the rotation, keeping the SVD scale (Quat, AxisAngle or Matrix3).

        As in Java, the AxisAngle form has no zero-axis test and uses the raw
        axis in its off-diagonal products.
        """
        scales, _ = self._scale_rotate()
        if isinstance(value, _vm()._AxisAngleBase):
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
        vm = _vm()
        if len(args) == 2:
            scales, rot = self._scale_rotate()
            args[0].set(rot)
            args[1].set(self._a[:3, 3].tolist())
            return max3(scales)
        if len(args) != 1:
            raise TypeError(f"{type(self).__name__}.get takes 1 or 2 arguments, got {len(args)}")
        out = args[0]
        if isinstance(out, vm._QuatBase):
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
        vm = _vm()
        m = self._flat()
        if _length(t) == 4:
            x, y, z, w = to_floats(t, 4, "vec")
            out = [m[r] * x + m[r + 1] * y + m[r + 2] * z + m[r + 3] * w for r in (0, 4, 8, 12)]
        else:
            x, y, z = to_floats(t, 3, "point")
            w = 0.0 if isinstance(t, (vm.Vector3d, vm.Vector3f)) else 1.0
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
