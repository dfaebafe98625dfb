"""Java3D's ``BoundingPolytope``: the intersection of half-spaces ax + by + cz + d <= 0.

Private module of :mod:`scenegraph.bounds` (import ``BoundingPolytope`` from there).
It mirrors one Java class file, ``BoundingPolytope.java``: its constructors, ``set``, ``combine``,
``intersect`` and ``closestIntersection`` against each other shape and the picking forms; what the
shapes share is in :mod:`.bounds` (the base class) and :mod:`._kernels`.
"""

from __future__ import annotations

import numpy as np

from ..exceptions import IllegalArgumentException, SingularMatrixException
from ..math.vecmath import Vector4d, to_floats
from ._kernels import (
    _BOX, _EPSILON, _INF, _NAN, _POLYTOPE, _SPHERE, _box_corners, _box_planes, _dist2, _intersect_ptope_ptope,
    _intersect_ptope_sphere, _invert4, _point_in_planes, _sqrt,
)
from .bounds import Bounds, _check_bounds_arg, _describe, _is_bounds_seq
from .box import _intersect_as_boxes

# ---------------------------------------------------------------------------
# BoundingPolytope
# ---------------------------------------------------------------------------


def _unit_cube_planes():
    return [
        [1.0, 0.0, 0.0, -1.0],
        [-1.0, 0.0, 0.0, -1.0],
        [0.0, 1.0, 0.0, -1.0],
        [0.0, -1.0, 0.0, -1.0],
        [0.0, 0.0, 1.0, -1.0],
        [0.0, 0.0, -1.0, -1.0],
    ]


def _aabb_planes(lx, ly, lz, ux, uy, uz):
    return [
        [1.0, 0.0, 0.0, -ux],
        [-1.0, 0.0, 0.0, lx],
        [0.0, 1.0, 0.0, -uy],
        [0.0, -1.0, 0.0, ly],
        [0.0, 0.0, 1.0, -uz],
        [0.0, 0.0, -1.0, lz],
    ]


def _plane4(value, what):
    return to_floats(value, 4, what)


class BoundingPolytope(Bounds):
    """Java3D ``BoundingPolytope``: a convex region, the intersection of half-spaces.

    Each plane ``(A, B, C, D)`` keeps the points with ``A x + B y + C z + D <= 0``.

    Parameters
    ----------
    *args
        * ``()``: the cube -1 <= x, y, z <= 1 as 6 planes
          (1,0,0,-1), (-1,0,0,-1), (0,1,0,-1), (0,-1,0,-1), (0,0,1,-1), (0,0,-1,-1);
        * ``(planes)``: 4 or more planes (Vector4d, 4-sequences, or an (n, 4)
          array); normals are normalized (``get_planes`` gives them back as
          passed);
        * ``(bounds)``: the polytope circumscribing ``bounds`` (an
          axis-aligned 6-plane box for a sphere or box; ``None``: empty);
        * ``(list_of_bounds)``: circumscribing all of them (an empty list
          gives an empty polytope).

    Notes
    -----
    The vertices (every feasible intersection of three planes) and their
    centroid are computed eagerly, as in Java3D.

    Differences from Java3D
    -----------------------
    * A polytope whose planes enclose no vertex (infeasible or open) is empty
      everywhere (``intersect`` is False, it converts to an empty sphere /
      box); Java3D reports it only through ``isEmpty()`` and may fail or give
      a default box elsewhere.
    * A plane with a zero normal raises ``IllegalArgumentException``
      (Java3D computes NaNs).
    * ``clone()`` keeps the planes' original magnitudes and the empty /
      infinite state (Java3D's clone rebuilds from the normalized planes).
    * ``transform`` updates the centroid; ``set(polytope)`` copies it
      (Java3D keeps a stale centroid in both).
    * ``intersect(list)`` tests spheres properly (Java3D's array form
      compares a sphere's center with itself); ``closest_intersection`` uses
      each plane's own offset and returns None when nothing intersects
      (Java3D indexes the wrong plane and returns the first item).
    """

    __slots__ = ("_planes", "_mag", "_verts", "_centroid")

    _kind = _POLYTOPE
    _java_class = "BoundingPolytope"

    def __init__(self, *args):
        self._empty = False
        self._infinite = False
        self._verts = None
        self._centroid = [0.0, 0.0, 0.0]
        n = len(args)
        if n == 0:
            self._planes = _unit_cube_planes()
            self._mag = [1.0] * 6
            self._compute_verts()
            return
        if n > 1:
            raise TypeError(f"BoundingPolytope() takes at most 1 argument ({n} given)")
        a = args[0]
        if a is None or isinstance(a, Bounds):
            self._from_bounds(a)
            return
        if _is_bounds_seq(a):
            self._from_bounds_list(a)
            return
        if isinstance(a, np.ndarray) or isinstance(a, (list, tuple)):
            self._set_planes(a, "BoundingPolytope")
            return
        raise TypeError(
            f"BoundingPolytope: expected planes, a Bounds or a list of Bounds, got {_describe(a)}"
        )

    def _from_bounds(self, b):
        _check_bounds_arg(b, "BoundingPolytope(bounds)")
        if b is None:
            self._init_empty()
            self._empty = True
            self._compute_verts()
            return
        self._empty = b._empty
        self._infinite = b._infinite
        k = b._kind
        if k == _SPHERE:
            r = b._r
            self._planes = _aabb_planes(b._cx - r, b._cy - r, b._cz - r, b._cx + r, b._cy + r, b._cz + r)
            self._mag = [1.0] * 6
            self._compute_verts()
        elif k == _BOX:
            self._planes = _aabb_planes(b._lx, b._ly, b._lz, b._ux, b._uy, b._uz)
            self._mag = [1.0] * 6
            self._compute_verts()
        elif k == _POLYTOPE:
            self._copy_from(b)
        else:
            raise IllegalArgumentException(f"BoundingPolytope: unsupported bounds type {type(b).__name__}")

    def _from_bounds_list(self, arr):
        items = [b for b in arr if b is not None]
        if not items:
            self._init_empty()
            self._empty = True
            self._compute_verts()
            return
        self._from_bounds(items[0])
        for b in items[1:]:
            self._combine_bounds(b)

    # -- internal state ------------------------------------------------------------

    def _init_empty(self):
        """Java's ``initEmptyPolytope``: the unit cube planes (state flags set by the caller)."""
        self._planes = _unit_cube_planes()
        self._mag = [1.0] * 6
        self._verts = None

    def _make_empty(self):
        self._empty = True
        self._infinite = False
        self._compute_verts()

    def _set_planes(self, planes, what):
        if isinstance(planes, np.ndarray):
            if planes.ndim != 2 or planes.shape[1] != 4:
                raise ValueError(f"{what}: planes must have shape (n, 4), got {planes.shape}")
            rows = [tuple(map(float, r)) for r in planes.tolist()]
        else:
            rows = [_plane4(p, f"{what} plane {i}") for i, p in enumerate(planes)]
        if len(rows) < 4:
            raise IllegalArgumentException(f"{what}: a polytope needs at least 4 planes, got {len(rows)}")
        new_planes = []
        mags = []
        for i, (a, b, c, d) in enumerate(rows):
            mag = _sqrt(a * a + b * b + c * c)
            if mag == 0.0 or mag != mag:
                raise IllegalArgumentException(f"{what}: plane {i} {(a, b, c, d)} has no normal direction")
            inv = 1.0 / mag
            new_planes.append([a * inv, b * inv, c * inv, d * inv])
            mags.append(mag)
        self._planes = new_planes
        self._mag = mags
        self._empty = False
        self._infinite = False
        self._compute_verts()

    def _compute_verts(self):
        """Java's ``computeAllVerts``: every feasible triple-plane intersection, and the centroid."""
        if self._empty:
            self._verts = None
            return
        planes = self._planes
        n = len(planes)
        pdn = [-(p[0] * p[3] * p[0]) - p[1] * p[3] * p[1] - p[2] * p[3] * p[2] for p in planes]
        verts = []
        eps = _EPSILON
        for ia in range(n - 2):
            a = planes[ia]
            for ib in range(ia + 1, n - 1):
                b = planes[ib]
                for ic in range(ib + 1, n):
                    c = planes[ic]
                    det = (
                        a[0] * b[1] * c[2]
                        + a[1] * b[2] * c[0]
                        + a[2] * b[0] * c[1]
                        - a[2] * b[1] * c[0]
                        - a[1] * b[0] * c[2]
                        - a[0] * b[2] * c[1]
                    )
                    if det * det < eps:
                        continue
                    det = 1.0 / det
                    pa, pb, pc = pdn[ia], pdn[ib], pdn[ic]
                    x = (b[1] * c[2] - b[2] * c[1]) * pa
                    y = (b[2] * c[0] - b[0] * c[2]) * pa
                    z = (b[0] * c[1] - b[1] * c[0]) * pa
                    x += (c[1] * a[2] - c[2] * a[1]) * pb
                    y += (c[2] * a[0] - c[0] * a[2]) * pb
                    z += (c[0] * a[1] - c[1] * a[0]) * pb
                    x += (a[1] * b[2] - a[2] * b[1]) * pc
                    y += (a[2] * b[0] - a[0] * b[2]) * pc
                    z += (a[0] * b[1] - a[1] * b[0]) * pc
                    x = x * det
                    y = y * det
                    z = z * det
                    if _point_in_planes(planes, x, y, z):
                        verts.append((x, y, z))
        self._verts = verts
        self._update_centroid()
        if not verts and not self._infinite:
            self._empty = True

    def _update_centroid(self):
        verts = self._verts
        if not verts:
            self._centroid = [_NAN, _NAN, _NAN]
            return
        x = y = z = 0.0
        for vx, vy, vz in verts:
            x += vx
            y += vy
            z += vz
        n = len(verts)
        self._centroid = [x / n, y / n, z / n]

    def _copy_from(self, other):
        self._planes = [list(p) for p in other._planes]
        self._mag = list(other._mag)
        self._verts = None if other._verts is None else list(other._verts)
        self._centroid = list(other._centroid)
        self._empty = other._empty
        self._infinite = other._infinite

    def _same_data(self, other):
        return self._planes == other._planes

    def _data_key(self):
        return tuple(tuple(p) for p in self._planes)

    def _center(self):
        return tuple(self._centroid)

    # -- public accessors -------------------------------------------------------------

    def get_num_planes(self) -> int:
        """Return the number of planes (Java ``getNumPlanes()``).

        Returns
        -------
        int
        """
        return len(self._planes)

    def get_planes(self, planes=None):
        """Return the planes as passed in (normal times its original length).

        Parameters
        ----------
        planes : list of Vector4d-like, optional
            If given, its items receive the planes (Java's
            ``getPlanes(Vector4d[])``; items need ``.x .y .z .w`` or item
            assignment).  It may not be longer than :meth:`get_num_planes`.

        Returns
        -------
        list of Vector4d
            New objects.
        """
        out = [(p[0] * m, p[1] * m, p[2] * m, p[3] * m) for p, m in zip(self._planes, self._mag)]
        if planes is not None:
            if len(planes) > len(out):
                raise ValueError(
                    f"BoundingPolytope.get_planes: the array has {len(planes)} items, the polytope "
                    f"{len(out)} planes"
                )
            for i, (target, (a, b, c, d)) in enumerate(zip(planes, out)):
                if hasattr(target, "w") and hasattr(target, "x"):
                    target.x, target.y, target.z, target.w = a, b, c, d
                else:
                    try:
                        target[0], target[1], target[2], target[3] = a, b, c, d
                    except (TypeError, IndexError):
                        raise TypeError(
                            f"BoundingPolytope.get_planes: cannot store plane {i} into {_describe(target)}"
                        ) from None
        return [Vector4d(*p) for p in out]

    def set_planes(self, planes) -> None:
        """Replace the planes (Java ``setPlanes(Vector4d[])``).

        Parameters
        ----------
        planes : sequence of Vector4d-like or (n, 4) array
            At least 4 planes.

        Raises
        ------
        IllegalArgumentException
            Fewer than 4 planes, or a plane with a zero normal.
        """
        if planes is None or isinstance(planes, Bounds):
            raise TypeError(
                f"BoundingPolytope.set_planes: expected a list of planes, got {_describe(planes)}"
            )
        self._set_planes(planes, "BoundingPolytope.set_planes")

    # -- set ----------------------------------------------------------------------

    def set(self, bounds) -> None:
        """Fit this polytope around another bounds (Java ``set(Bounds)``).

        Parameters
        ----------
        bounds : Bounds or None
            A sphere or box: the current plane *normals* are kept and each
            plane is moved to touch the sphere / box (an empty polytope first
            takes the unit-cube normals); a polytope: a copy of its planes;
            ``None``: empty.
        """
        _check_bounds_arg(bounds, "BoundingPolytope.set")
        if bounds is None:
            self._empty = True
            self._infinite = False
            self._compute_verts()
            return
        k = bounds._kind
        if k == _SPHERE:
            if self._empty:
                self._init_empty()
            cx, cy, cz, r = bounds._cx, bounds._cy, bounds._cz, bounds._r
            for p in self._planes:
                p[3] = -(cx * p[0] + cy * p[1] + cz * p[2] + r)
            self._empty = bounds._empty
            self._infinite = bounds._infinite
            self._compute_verts()
        elif k == _BOX:
            if self._empty:
                self._init_empty()
            for p in self._planes:
                ux = bounds._ux * p[0]
                uy = bounds._uy * p[1]
                uz = bounds._uz * p[2]
                lx = bounds._lx * p[0]
                ly = bounds._ly * p[1]
                lz = bounds._lz * p[2]
                w = -(ux + uy + uz)
                corners = (
                    ux + uy + lz, ux + ly + uz, ux + ly + lz, lx + uy + uz,
                    lx + uy + lz, lx + ly + uz, lx + ly + lz,
                )
                for nd in corners:
                    if nd + w > 0.0:
                        w = -nd
                p[3] = w
            self._empty = bounds._empty
            self._infinite = bounds._infinite
            self._compute_verts()
        elif k == _POLYTOPE:
            self._copy_from(bounds)
        else:
            raise IllegalArgumentException(
                f"BoundingPolytope.set: unsupported bounds type {type(bounds).__name__}"
            )

    # -- combine -------------------------------------------------------------------

    def _combine_bounds(self, b):
        if b._empty or self._infinite:
            return
        if self._empty or b._infinite:
            self.set(b)
            return
        k = b._kind
        if k == _SPHERE:
            cx, cy, cz, r = b._cx, b._cy, b._cz, b._r
            for p in self._planes:
                dis = r + cx * p[0] + cy * p[1] + cz * p[2] + p[3]
                if dis > 0.0:
                    p[3] += -dis
            self._compute_verts()
        elif k == _BOX:
            self._combine_points(_box_corners(b._lx, b._ly, b._lz, b._ux, b._uy, b._uz))
        elif k == _POLYTOPE:
            self._combine_points(b._verts)
        else:
            raise IllegalArgumentException(
                f"BoundingPolytope.combine: unsupported bounds type {type(b).__name__}"
            )

    def _combine_points(self, pts):
        """Java's ``combine(Point3d[])``: push each plane out to the farthest point."""
        if self._infinite or not pts:
            return
        if self._empty:
            x, y, z = pts[0]
            self._planes = _aabb_planes(x, y, z, x, y, z)
            self._mag = [1.0] * 6
            self._empty = False
            self._infinite = False
            if len(pts) == 1:
                # Java's combine(Point3d) on an empty polytope: one vertex, no recomputation.
                self._verts = [(x, y, z)]
                self._centroid = [x, y, z]
                return
        for x, y, z in pts:
            for p in self._planes:
                dis = x * p[0] + y * p[1] + z * p[2] + p[3]
                if dis > 0.0:
                    p[3] += -dis
        self._compute_verts()

    # -- transform -----------------------------------------------------------------

    def _transform_m(self, m):
        """In-place transform: planes by the inverse transpose, vertices by the matrix.

        Raises
        ------
        SingularMatrixException
            If the matrix cannot be inverted.
        """
        if self._infinite:
            return
        inv = _invert4(m)
        if inv is None:
            raise SingularMatrixException("BoundingPolytope.transform: the matrix is singular")
        i0, i1, i2, i3, i4, i5, i6, i7, i8, i9, i10, i11, i12, i13, i14, i15 = inv
        planes = []
        mags = []
        for p, g in zip(self._planes, self._mag):
            a, b, c, d = p[0] * g, p[1] * g, p[2] * g, p[3] * g
            # (M^-1)^T applied to the plane, in Transform3D.transform(Vector4d) order
            x = i0 * a + i4 * b + i8 * c + i12 * d
            y = i1 * a + i5 * b + i9 * c + i13 * d
            z = i2 * a + i6 * b + i10 * c + i14 * d
            w = i3 * a + i7 * b + i11 * c + i15 * d
            mag = _sqrt(x * x + y * y + z * z)
            inv_mag = 1.0 / mag if mag != 0.0 else _INF
            planes.append([x * inv_mag, y * inv_mag, z * inv_mag, w * inv_mag])
            mags.append(mag)
        self._planes = planes
        self._mag = mags
        if self._verts:
            self._verts = [
                (
                    m[0] * x + m[1] * y + m[2] * z + m[3],
                    m[4] * x + m[5] * y + m[6] * z + m[7],
                    m[8] * x + m[9] * y + m[10] * z + m[11],
                )
                for x, y, z in self._verts
            ]
            self._update_centroid()

    # -- intersect ----------------------------------------------------------------

    def _intersect_point(self, x, y, z):
        if self._empty:
            return False
        if self._infinite:
            return True
        for a, b, c, d in self._planes:
            if x * a + y * b + z * c + d > 0.0:
                return False
        return True

    def _intersect_ray(self, ox, oy, oz, dx, dy, dz):
        """Java ``intersect(Point3d origin, Vector3d direction)``: the ray meets a face."""
        if self._empty:
            return False
        if self._infinite:
            return True
        planes = self._planes
        for a, b, c, d in planes:
            vd = a * dx + b * dy + c * dz
            v0 = -(a * ox + b * oy + c * oz + d)
            if vd != 0.0:
                t = v0 / vd
                if t >= 0.0 and _point_in_planes(planes, ox + dx * t, oy + dy * t, oz + dz * t):
                    return True
        return False

    def _meets_finite(self, b):
        """The finite case of :meth:`Bounds._intersect_bounds` (Java ``intersect(Bounds)``)."""
        k = b._kind
        if k == _SPHERE:
            return _intersect_ptope_sphere(self, b)
        if k == _BOX:
            return _intersect_ptope_ptope(self._planes, _box_planes(b))
        if k == _POLYTOPE:
            return _intersect_ptope_ptope(self._planes, b._planes)
        raise IllegalArgumentException(
            f"BoundingPolytope.intersect: unsupported bounds type {type(b).__name__}"
        )

    def _intersect_finite_into(self, b, new):
        """The finite case of Java ``intersect(Bounds, BoundingPolytope newBoundPolytope)``."""
        k = b._kind
        if k in (_SPHERE, _BOX):
            if self._intersect_bounds(b):
                _intersect_as_boxes(self, b, new)
                return True
        elif k == _POLYTOPE:
            if self._intersect_bounds(b):
                new.set(BoundingPolytope([list(p) for p in self._planes] + [list(p) for p in b._planes]))
                return True
        else:
            raise IllegalArgumentException(
                f"BoundingPolytope.intersect: unsupported bounds type {type(b).__name__}"
            )
        new._make_empty()
        return False

    def _closest_measure(self, b):
        """Distance between centroid and candidate center, and containment (BoundingPolytope rules)."""
        cx, cy, cz = self._centroid
        planes = self._planes
        k = b._kind
        if k == _SPHERE:
            sx, sy, sz, r = b._cx, b._cy, b._cz, b._r
            dis = _sqrt(_dist2(cx, cy, cz, sx, sy, sz))
            inside = True
            for a, bb, c, d in planes:
                dtp = sx * a + sy * bb + sz * c + d
                if dtp > 0.0 and dtp > r:
                    inside = False
            return dis, inside
        if k == _BOX:
            bx = (b._ux + b._lx) / 2.0
            by = (b._uy + b._ly) / 2.0
            bz = (b._uz + b._lz) / 2.0
            dis = _sqrt(_dist2(cx, cy, cz, bx, by, bz))
            corners = _box_corners(b._lx, b._ly, b._lz, b._ux, b._uy, b._uz)
            inside = all(_point_in_planes(planes, x, y, z) for x, y, z in corners)
            return dis, inside
        if k == _POLYTOPE:
            px, py, pz = b._centroid
            dis = _sqrt(_dist2(cx, cy, cz, px, py, pz))
            inside = all(_point_in_planes(planes, x, y, z) for x, y, z in b._verts or ())
            return dis, inside
        raise IllegalArgumentException(
            f"BoundingPolytope.closest_intersection: unsupported type {type(b).__name__}"
        )

    # -- picking helpers -------------------------------------------------------------

    def _face_hits(self, ox, oy, oz, dx, dy, dz, tmax):
        """Nearest ``(x, y, z, t)`` with 0 <= t <= tmax where the line o + t d crosses a face, or None."""
        planes = self._planes
        best = None
        for a, b, c, d in planes:
            vd = a * dx + b * dy + c * dz
            v0 = -(a * ox + b * oy + c * oz + d)
            if vd != 0.0:
                t = v0 / vd
                if 0.0 <= t <= tmax and (best is None or t < best[3]):
                    x, y, z = ox + dx * t, oy + dy * t, oz + dz * t
                    if _point_in_planes(planes, x, y, z):
                        best = (x, y, z, t)
        return best

    def _pick_ray(self, ox, oy, oz, dx, dy, dz):
        """``intersect(Point3d, Vector3d, Point4d)``: the nearest face hit, ``(x, y, z, t)``.

        Notes
        -----
        Differences from Java3D: the nearest face crossing is returned (Java3D
        returns the crossing on the first plane, in plane order, that lies on
        the polytope, which may be the far side).
        """
        if self._empty:
            return None
        if self._infinite:
            return (ox, oy, oz, 0.0)
        mag2 = dx * dx + dy * dy + dz * dz
        if mag2 == 0.0:
            return self._pick_point(ox, oy, oz)
        inv = 1.0 / _sqrt(mag2)
        return self._face_hits(ox, oy, oz, dx * inv, dy * inv, dz * inv, _INF)

    def _pick_segment(self, sx, sy, sz, ex, ey, ez):
        """``intersect(Point3d start, Point3d end, Point4d)``: the nearest face hit on the segment.

        Notes
        -----
        The fourth value is the distance from ``start`` (Java3D stores the
        segment parameter in [0, 1] here, unlike its other shapes, and takes
        the first plane in order rather than the nearest crossing).
        """
        if self._empty:
            return None
        if self._infinite:
            return (sx, sy, sz, 0.0)
        dx, dy, dz = ex - sx, ey - sy, ez - sz
        hit = self._face_hits(sx, sy, sz, dx, dy, dz, 1.0)
        if hit is None:
            return None
        return (hit[0], hit[1], hit[2], hit[3] * _sqrt(dx * dx + dy * dy + dz * dz))

    # -- text ---------------------------------------------------------------------

    def __repr__(self):
        planes = ", ".join(
            "(" + ", ".join(repr(v * m) for v in p) + ")" for p, m in zip(self._planes, self._mag)
        )
        return f"BoundingPolytope([{planes}])"

    def __str__(self):
        lines = [f"BoundingPolytope:\n Num Planes ={len(self._planes)}"]
        for p, m in zip(self._planes, self._mag):
            lines.append(f"{m * p[0]} {m * p[1]} {m * p[2]} {m * p[3]}")
        return "\n".join(lines)
