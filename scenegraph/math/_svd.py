"""The Givens-rotation singular value decomposition of javax.vecmath and Java3D.

``compute_svd`` of ``Transform3D.java`` and ``Matrix3d.java`` (the two copies differ
only in their tolerance tests), used to factor the scale out of a matrix.
Arithmetic is IEEE double like Java's, so results agree to the last bits.
"""

from __future__ import annotations

import math

from ._java_scalars import jdiv, jmax, jmin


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
    fhmn, fhmx = jmin(fa, ha), jmax(fa, ha)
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
        scale = jmax(abs(f1), abs(g1))
        count, factor = 0, 1.0
        if scale >= _SAFMX2:
            while scale >= _SAFMX2 and count < 64:  # Java loops forever on Infinity
                count += 1
                f1, g1 = f1 * _SAFMN2, g1 * _SAFMN2
                scale = jmax(abs(f1), abs(g1))
            factor = _SAFMX2
        elif scale <= _SAFMN2:
            while scale <= _SAFMN2 and count < 64:
                count += 1
                f1, g1 = f1 * _SAFMX2, g1 * _SAFMX2
                scale = jmax(abs(f1), abs(g1))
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
