"""The arithmetic the four Java3D bounds classes share: tolerances, plane and corner kernels, 4x4 inverse.

Private module of :mod:`scenegraph.bounds`.  The functions work on plain
floats and on the shapes' fields (``_cx .. _r`` of a sphere, ``_lx .. _uz`` of a
box, the planes of a polytope), so each bounds module can use them without
importing another; they follow Java3D 1.6 step by step (``Bounds.closestPoint``,
``BoundingPolytope.intersect``, ``BoundingBox.intersect(BoundingSphere)`` ...).
"""

from __future__ import annotations

import math

import numpy as np

from ..exceptions import SingularMatrixException
from ..math.transform3d import Transform3D


#: ``Bounds.EPSILON`` (polytope tolerances).
_EPSILON = 0.000001
#: ``BoundingBox.EPS`` (ray test tolerance).
_BOX_EPS = 1.0e-8
_INF = math.inf
_NAN = math.nan
_MAX = 1.7976931348623157e308  # Double.MAX_VALUE
_sqrt = math.sqrt

# Java3D's boundId values.
_BOX = 0x1
_SPHERE = 0x2
_POLYTOPE = 0x4

_MISSING = object()


def _invert4(m):
    """Row-major inverse of a 4x4 (16 floats), or None if singular.

    Uses ``Transform3D.invert`` (Java's affine / LU inverse), so the numbers
    match Java3D's.
    """
    t = Transform3D._from_array(np.array(m, dtype=np.float64).reshape(4, 4))
    try:
        t.invert()
    except SingularMatrixException:
        return None
    return t._m.ravel().tolist()


# ---------------------------------------------------------------------------
# polytope geometry shared by all classes (Java's Bounds.closest_point & co.)
# ---------------------------------------------------------------------------


def _closest_point(gx, gy, gz, planes):
    """``Bounds.closest_point``: penalty-method projection of g onto a polytope.

    Returns ``(first_inside, x, y, z)``: whether g itself was inside, and the
    point found.
    """
    eps = _EPSILON
    w = 100.0 / eps
    px, py, pz = gx, gy, gz
    count = 0
    first_point = True
    first_inside = False
    while True:
        inside = True
        aa = bb = cc = ab = ac = bc = ad = bd = cd = 0.0
        for a, b, c, d in planes:
            dist = px * a + py * b + pz * c + d
            if dist > -eps:
                aa = aa + a * a
                bb = bb + b * b
                cc = cc + c * c
                ab = ab + a * b
                ac = ac + a * c
                bc = bc + b * c
                ad = ad + a * d
                bd = bd + b * d
                cd = cd + c * d
            if dist > eps:
                inside = False
        if inside:
            if first_point:
                first_inside = True
            return first_inside, px, py, pz
        first_point = False
        h11 = 1.0 + aa * w
        h12 = ab * w
        h13 = ac * w
        h22 = 1.0 + bb * w
        h23 = bc * w
        h33 = 1.0 + cc * w
        b1 = gx - w * ad
        b2 = gy - w * bd
        b3 = gz - w * cd
        d1 = 1 / h11
        l12 = d1 * h12
        l13 = d1 * h13
        s = h22 - l12 * h12
        d2 = 1 / s
        t = h23 - h12 * l13
        l23 = d2 * t
        d3 = 1 / (h33 - h13 * l13 - t * l23)
        y1 = d1 * b1
        y2 = d2 * (b2 - h12 * y1)
        y3 = d3 * (b3 - h13 * y1 - t * y2)
        nz = y3
        ny = y2 - l23 * nz
        nx = y1 - l13 * nz - l12 * ny
        dist = (px - nx) * (px - nx) + (py - ny) * (py - ny) + (pz - nz) * (pz - nz)
        if dist < eps:
            return first_inside, nx, ny, nz
        px, py, pz = nx, ny, nz
        count += 1
        if count > 4:
            return first_inside, nx, ny, nz


def _dist2(ax, ay, az, bx, by, bz):
    return (ax - bx) * (ax - bx) + (ay - by) * (ay - by) + (az - bz) * (az - bz)


def _intersect_ptope_sphere(poly, sphere):
    """``Bounds.intersect_ptope_sphere``."""
    cx, cy, cz, r = sphere._cx, sphere._cy, sphere._cz, sphere._r
    inside, px, py, pz = _closest_point(cx, cy, cz, poly._planes)
    if not inside:
        return not (_dist2(px, py, pz, cx, cy, cz) > r * r)
    return True


def _box_planes(box):
    """The 6 planes Java's ``intersect_ptope_abox`` builds for a box (unit normals)."""
    return [
        [-1.0, 0.0, 0.0, box._lx],
        [1.0, 0.0, 0.0, -box._ux],
        [0.0, -1.0, 0.0, box._ly],
        [0.0, 1.0, 0.0, -box._uy],
        [0.0, 0.0, -1.0, box._lz],
        [0.0, 0.0, 1.0, -box._uz],
    ]


def _intersect_ptope_ptope(planes1, planes2):
    """``Bounds.intersect_ptope_ptope``: alternating closest points between two polytopes."""
    _, gx, gy, gz = _closest_point(0.0, 0.0, 0.0, planes1)
    hit, px, py, pz = _closest_point(gx, gy, gz, planes2)
    if hit:
        return True
    hit, nx, ny, nz = _closest_point(px, py, pz, planes1)  # gnew
    prev = _dist2(px, py, pz, gx, gy, gz)
    qx = qy = qz = 0.0  # pnew
    while not hit:
        dist = _dist2(px, py, pz, nx, ny, nz)
        gx, gy, gz = nx, ny, nz
        if dist < prev:
            hit, qx, qy, qz = _closest_point(gx, gy, gz, planes2)
        else:
            break
        prev = dist
        dist = _dist2(qx, qy, qz, gx, gy, gz)
        px, py, pz = qx, qy, qz
        if dist < prev:
            if not hit:
                hit, nx, ny, nz = _closest_point(px, py, pz, planes1)
        else:
            break
        prev = dist
    return hit


def _point_in_planes(planes, x, y, z):
    """``BoundingPolytope.pointInPolytope`` (tolerance EPSILON)."""
    eps = _EPSILON
    for a, b, c, d in planes:
        if x * a + y * b + z * c + d > eps:
            return False
    return True


def _box_corners(lx, ly, lz, ux, uy, uz):
    """The 8 corners in the order Java3D's BoundingSphere/BoundingPolytope use (boxVerts)."""
    return (
        (lx, ly, lz),
        (lx, uy, lz),
        (ux, ly, lz),
        (ux, uy, lz),
        (lx, ly, uz),
        (lx, uy, uz),
        (ux, ly, uz),
        (ux, uy, uz),
    )


def _sphere_box_meet(s, b):
    """Sphere/box test: squared distance from the center to the box <= r^2."""
    cx, cy, cz = s._cx, s._cy, s._cz
    dis = 0.0
    if cx < b._lx:
        dis = (cx - b._lx) * (cx - b._lx)
    elif cx > b._ux:
        dis = (cx - b._ux) * (cx - b._ux)
    if cy < b._ly:
        dis += (cy - b._ly) * (cy - b._ly)
    elif cy > b._uy:
        dis += (cy - b._uy) * (cy - b._uy)
    if cz < b._lz:
        dis += (cz - b._lz) * (cz - b._lz)
    elif cz > b._uz:
        dis += (cz - b._uz) * (cz - b._uz)
    return dis <= s._r * s._r
