"""The LU inverse and the rotation formulas shared by matrices, quaternions and Transform3D.

The Crout LU inverse of Numerical Recipes, as in ``Transform3D.invert`` and
``Matrix3d``/``Matrix4d.invert``; quaternion and axis-angle to rotation matrix as in
``Matrix3d.set(Quat4d)`` / ``set(AxisAngle4d)``.
"""

from __future__ import annotations

from ._java_scalars import jcos, jsin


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
