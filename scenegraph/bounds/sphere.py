"""Java3D's ``BoundingSphere``: a centre and a radius.

Private module of :mod:`scenegraph.bounds` (import ``BoundingSphere`` from there).
It mirrors one Java class file, ``BoundingSphere.java``: its constructors, ``set``, ``combine``,
``intersect`` and ``closestIntersection`` against each other shape and the picking forms; what the
shapes share is in :mod:`.bounds` (the base class) and :mod:`._kernels`.
"""

from __future__ import annotations

from ..exceptions import IllegalArgumentException
from ._kernels import (
    _BOX, _INF, _POLYTOPE, _SPHERE, _box_corners, _dist2, _intersect_ptope_sphere, _sphere_box_meet, _sqrt,
)
from .bounds import (
    Bounds, _check_bounds_arg, _describe, _distance_scale, _finite_xyz, _is_bounds_seq, _keyword_args,
    _looks_like_point, _radius,
)
from .box import _intersect_as_boxes

# ---------------------------------------------------------------------------
# BoundingSphere
# ---------------------------------------------------------------------------


class BoundingSphere(Bounds):
    """Java3D ``BoundingSphere``: a spherical region given by a center and a radius.

    Parameters
    ----------
    *args
        * ``()``: center (0, 0, 0), radius 1;
        * ``(center, radius)``: center is a Point3d / 3-sequence / ndarray;
          a negative radius is allowed and means *empty*; ``math.inf`` means
          *infinite*;
        * ``(bounds)``: a sphere enclosing ``bounds`` (``None``: empty);
        * ``(list_of_bounds)``: a sphere enclosing all of them.
    center, radius : optional keywords
        ``BoundingSphere(center=(0, 0, 0), radius=100)`` is the same as the
        positional form (missing center: origin; missing radius: 1).

    Notes
    -----
    Empty means radius < 0 (the operations that produce an empty sphere use
    center (0, 0, 0) and radius -1) or any NaN in center / radius; infinite
    means radius = +inf.

    Differences from Java3D
    -----------------------
    * A NaN radius, or a NaN or infinite center component, given to the
      constructor, ``set_radius`` or ``set_center`` raises
      IllegalArgumentException (the sphere is left as it was); Java3D makes
      the sphere empty.  NaN reached by arithmetic (a transform holding NaN)
      still makes it empty.
    * ``BoundingSphere(emptyBox)`` / ``BoundingSphere(emptyPolytope)`` give an
      empty sphere; Java3D builds a sphere around the empty box's corner data
      (radius 1.73 for a default-empty box) or fails on a polytope without
      vertices.
    * ``BoundingSphere(list)`` skips empty items like ``combine(list)`` does;
      Java3D's constructor combines against an empty first item's (0, 0, 0, -1)
      data.
    """

    __slots__ = ("_cx", "_cy", "_cz", "_r")

    _kind = _SPHERE
    _java_class = "BoundingSphere"

    def __init__(self, *args, **kwargs):
        self._empty = False
        self._infinite = False
        if kwargs:
            args = _keyword_args(
                "BoundingSphere() takes (), (center, radius), (bounds) or (list of bounds)",
                args, kwargs, {"center": (0.0, 0.0, 0.0), "radius": 1.0},
            )
        n = len(args)
        if n == 0:
            self._cx = self._cy = self._cz = 0.0
            self._r = 1.0
            return
        if n == 1:
            a = args[0]
            if a is None or isinstance(a, Bounds):
                self._from_bounds(a)
                return
            if _is_bounds_seq(a):
                self._cx = self._cy = self._cz = 0.0
                self._r = -1.0
                self._empty = True
                self._from_bounds_list(a)
                return
            if _looks_like_point(a):
                raise TypeError("BoundingSphere(center) needs a radius: use BoundingSphere(center, radius)")
            raise TypeError(
                "BoundingSphere: expected a Bounds, a list of Bounds or (center, radius), got "
                f"{_describe(a)}"
            )
        if n == 2:
            center, radius = args
            self._cx, self._cy, self._cz = _finite_xyz(center, "BoundingSphere center")
            self._r = _radius(radius, "BoundingSphere")
            self._update()
            return
        raise TypeError(f"BoundingSphere() takes at most 2 arguments ({n} given)")

    def _from_bounds(self, b):
        _check_bounds_arg(b, "BoundingSphere(bounds)")
        if b is not None and b._kind == _SPHERE:
            # Java copies the data as is, even for an empty sphere.
            self._cx, self._cy, self._cz, self._r = b._cx, b._cy, b._cz, b._r
            self._update()
            return
        self._cx = self._cy = self._cz = 0.0
        self._r = -1.0
        self.set(b)

    def _from_bounds_list(self, arr):
        """Java's ``BoundingSphere(Bounds[])``: like combine, but boxes are taken as 8 corner points."""
        items = [b for b in arr if b is not None and not b._empty]
        if not items:
            self._make_empty()
            return
        self.set(items[0])
        for b in items[1:]:
            if self._infinite:
                return
            if b._infinite:
                self._make_infinite()
                return
            if b._kind == _BOX:
                self._combine_points(_box_corners(b._lx, b._ly, b._lz, b._ux, b._uy, b._uz))
            else:
                self._combine_bounds(b)

    # -- internal state -----------------------------------------------------

    def _update(self):
        """Java's ``updateBoundsStates``."""
        r = self._r
        s = r + self._cx + self._cy + self._cz
        if s != s:
            self._empty = True
            self._infinite = False
        elif r == _INF:
            self._empty = False
            self._infinite = True
        else:
            self._infinite = False
            self._empty = r < 0.0

    def _make_empty(self):
        self._cx = self._cy = self._cz = 0.0
        self._r = -1.0
        self._empty = True
        self._infinite = False

    def _make_infinite(self):
        self._cx = self._cy = self._cz = 0.0
        self._r = _INF
        self._empty = False
        self._infinite = True

    def _copy_shape(self, b):
        self._cx, self._cy, self._cz, self._r = b._cx, b._cy, b._cz, b._r

    def _copy_from(self, other):
        self._cx, self._cy, self._cz, self._r = other._cx, other._cy, other._cz, other._r
        self._empty = other._empty
        self._infinite = other._infinite

    def _same_data(self, other):
        return (
            self._cx == other._cx and self._cy == other._cy and self._cz == other._cz and self._r == other._r
        )

    def _data_key(self):
        return (self._cx, self._cy, self._cz, self._r)

    def _center(self):
        return self._cx, self._cy, self._cz

    # -- fast helpers for the scene-graph core --------------------------------

    def _set_sphere(self, cx, cy, cz, r):
        """Set center and radius from floats and refresh the empty/infinite flags.

        Parameters
        ----------
        cx, cy, cz, r : float
            Plain Python floats (no checking).
        """
        self._cx = cx
        self._cy = cy
        self._cz = cz
        self._r = r
        self._update()

    def _combine_sphere(self, cx, cy, cz, r):
        """In-place ``combine`` with the sphere (cx, cy, cz, r), pure float math.

        Parameters
        ----------
        cx, cy, cz, r : float
            The other sphere.  ``r < 0`` or NaN is an empty sphere (no-op),
            ``r == inf`` an infinite one.

        Notes
        -----
        Same algorithm and float order as ``BoundingSphere.combine(Bounds)``
        for a sphere argument; this is what :meth:`combine` runs.
        """
        if r < 0.0 or r != r or self._infinite:
            return
        if r == _INF:
            self._make_infinite()
            return
        if self._empty:
            self._cx, self._cy, self._cz, self._r = cx, cy, cz, r
            self._update()
            return
        x, y, z, R = self._cx, self._cy, self._cz, self._r
        dis = _sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz))
        if R > r:
            if dis + r > R:
                d1 = 0.5 * (R - r + dis)
                t = d1 / dis
                self._r = d1 + r
                self._cx = cx + (x - cx) * t
                self._cy = cy + (y - cy) * t
                self._cz = cz + (z - cz) * t
        elif dis + R <= r:
            self._cx, self._cy, self._cz, self._r = cx, cy, cz, r
        else:
            d1 = 0.5 * (r - R + dis)
            t = d1 / dis
            self._r = d1 + R
            self._cx = x + (cx - x) * t
            self._cy = y + (cy - y) * t
            self._cz = z + (cz - z) * t
        self._update()

    def _grow_to(self, px, py, pz):
        """Java's private ``combinePoint``: grow a non-empty sphere to reach a point (flags untouched)."""
        x, y, z = self._cx, self._cy, self._cz
        dis = _sqrt((px - x) * (px - x) + (py - y) * (py - y) + (pz - z) * (pz - z))
        if dis > self._r:
            r = (dis + self._r) * 0.5
            oc = dis - r
            self._r = r
            self._cx = (r * x + oc * px) / dis
            self._cy = (r * y + oc * py) / dis
            self._cz = (r * z + oc * pz) / dis

    def _combine_xyz(self, px, py, pz):
        """In-place ``combine(Point3d)`` with a point given as three floats."""
        if self._infinite:
            return
        if self._empty:
            self._r = 0.0
            self._cx, self._cy, self._cz = px, py, pz
        else:
            self._grow_to(px, py, pz)
        self._update()

    def _transform_m(self, m):
        """In-place ``transform(Transform3D)`` with ``m`` the 16 row-major floats (see :func:`_mat16`).

        Notes
        -----
        The center is transformed as a point; the radius is multiplied by
        ``Transform3D.getDistanceScale()`` -- the largest column length of the
        upper 3x3 (so a non-uniform scale (1, 2, 3) multiplies the radius by 3).
        As in Java3D an infinite sphere is untouched, the empty/infinite flags
        are kept, and a NaN radius makes the sphere empty.
        """
        if self._infinite:
            return
        x, y, z = self._cx, self._cy, self._cz
        self._cx = m[0] * x + m[1] * y + m[2] * z + m[3]
        self._cy = m[4] * x + m[5] * y + m[6] * z + m[7]
        self._cz = m[8] * x + m[9] * y + m[10] * z + m[11]
        r = self._r * _distance_scale(m)
        if r != r:
            self._make_empty()
        else:
            self._r = r

    # -- public accessors -----------------------------------------------------

    def get_radius(self) -> float:
        """Return the radius (Java ``getRadius()``).

        Returns
        -------
        float
        """
        return self._r

    def set_radius(self, r) -> None:
        """Set the radius (Java ``setRadius(double)``); negative makes the sphere empty.

        Parameters
        ----------
        r : float
        """
        self._r = _radius(r, "BoundingSphere.set_radius")
        self._update()

    def set_center(self, center) -> None:
        """Set the center (Java ``setCenter(Point3d)``).

        Parameters
        ----------
        center : Point3d-like
            A Point3d, 3-sequence or ndarray.

        Notes
        -----
        Differences from Java3D: a NaN or infinite component raises
        IllegalArgumentException and leaves the sphere as it was; Java3D's
        ``setCenter`` stores it (its NaN test keeps the old empty/infinite state).
        """
        self._cx, self._cy, self._cz = _finite_xyz(center, "BoundingSphere.set_center")
        self._update()

    # -- set ----------------------------------------------------------------------

    def set(self, bounds) -> None:
        """Set this sphere from another bounds (Java ``set(Bounds)``).

        Parameters
        ----------
        bounds : Bounds or None
            ``None`` or empty: this becomes empty (0, 0, 0, -1); infinite:
            infinite; a box: its center and half its diagonal; a sphere: a
            copy; a polytope: a sphere grown over the polytope's vertices
            starting at its centroid.
        """
        _check_bounds_arg(bounds, "BoundingSphere.set")
        if bounds is None or bounds._empty:
            self._make_empty()
            return
        if bounds._infinite:
            self._make_infinite()
            return
        k = bounds._kind
        if k == _BOX:
            b = bounds
            self._cx = (b._ux + b._lx) / 2.0
            self._cy = (b._uy + b._ly) / 2.0
            self._cz = (b._uz + b._lz) / 2.0
            dx = b._ux - b._lx
            dy = b._uy - b._ly
            dz = b._uz - b._lz
            self._r = 0.5 * _sqrt(dx * dx + dy * dy + dz * dz)
        elif k == _SPHERE:
            self._cx, self._cy, self._cz, self._r = bounds._cx, bounds._cy, bounds._cz, bounds._r
        elif k == _POLYTOPE:
            self._set_from_polytope(bounds)
        else:
            raise IllegalArgumentException(
                f"BoundingSphere.set: unsupported bounds type {type(bounds).__name__}"
            )
        self._update()

    def _set_from_polytope(self, poly):
        verts = poly._verts
        cx, cy, cz = poly._centroid
        v = verts[0]
        r = _sqrt((v[0] - cx) * (v[0] - cx) + (v[1] - cy) * (v[1] - cy) + (v[2] - cz) * (v[2] - cz))
        for vx, vy, vz in verts[1:]:
            dis_sq = (vx - cx) * (vx - cx) + (vy - cy) * (vy - cy) + (vz - cz) * (vz - cz)
            if dis_sq > r * r:
                dis = _sqrt(dis_sq)
                r = (r + dis) * 0.5
                t = (dis - r) / dis
                cx = cx + (vx - cx) * t
                cy = cy + (vy - cy) * t
                cz = cz + (vz - cz) * t
        self._cx, self._cy, self._cz, self._r = cx, cy, cz, r

    # -- combine ---------------------------------------------------------------

    def _combine_bounds(self, b):
        if b._empty or self._infinite:
            return
        if self._empty or b._infinite:
            self.set(b)
            return
        k = b._kind
        if k == _SPHERE:
            self._combine_sphere(b._cx, b._cy, b._cz, b._r)
        elif k == _BOX:
            self._combine_box(b._lx, b._ly, b._lz, b._ux, b._uy, b._uz)
        elif k == _POLYTOPE:
            self._combine_points(b._verts)
        else:
            raise IllegalArgumentException(
                f"BoundingSphere.combine: unsupported bounds type {type(b).__name__}"
            )

    def _combine_box(self, lx, ly, lz, ux, uy, uz):
        """Java's sphere+box combine: grow toward the farthest corner, then over all 8 corners."""
        cx, cy, cz = self._cx, self._cy, self._cz
        u = ux - cx
        l = lx - cx
        x = ux if u * u > l * l else lx
        u = uy - cy
        l = ly - cy
        y = uy if u * u > l * l else ly
        u = uz - cz
        l = lz - cz
        z = uz if u * u > l * l else lz
        dis = _sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz))
        if dis > self._r:
            r = (dis + self._r) * 0.5
            oc = dis - r
            self._r = r
            self._cx = (r * cx + oc * x) / dis
            self._cy = (r * cy + oc * y) / dis
            self._cz = (r * cz + oc * z) / dis
            grow = self._grow_to
            grow(ux, uy, uz)
            grow(ux, uy, lz)
            grow(ux, ly, uz)
            grow(ux, ly, lz)
            grow(lx, uy, uz)
            grow(lx, uy, lz)
            grow(lx, ly, uz)
            grow(lx, ly, lz)
        self._update()

    def _combine_points(self, pts):
        """Java's ``combine(Point3d[])``."""
        if self._infinite or not pts:
            return
        if self._empty:
            self._cx, self._cy, self._cz = pts[0]
            self._r = 0.0
        cx, cy, cz, r = self._cx, self._cy, self._cz, self._r
        for px, py, pz in pts:
            dis_sq = (px - cx) * (px - cx) + (py - cy) * (py - cy) + (pz - cz) * (pz - cz)
            if dis_sq > r * r:
                dis = _sqrt(dis_sq)
                r = (r + dis) * 0.5
                oc = dis - r
                cx = (r * cx + oc * px) / dis
                cy = (r * cy + oc * py) / dis
                cz = (r * cz + oc * pz) / dis
        self._cx, self._cy, self._cz, self._r = cx, cy, cz, r
        self._update()

    # -- transform ----------------------------------------------------------

    # -- intersect ------------------------------------------------------------

    def _intersect_point(self, x, y, z):
        if self._empty:
            return False
        if self._infinite:
            return True
        dx = x - self._cx
        dy = y - self._cy
        dz = z - self._cz
        return not (dx * dx + dy * dy + dz * dz > self._r * self._r)

    def _intersect_ray(self, ox, oy, oz, dx, dy, dz):
        """Java ``intersect(Point3d origin, Vector3d direction)``."""
        if self._empty:
            return False
        if self._infinite:
            return True
        ocx = self._cx - ox
        ocy = self._cy - oy
        ocz = self._cz - oz
        l2oc = ocx * ocx + ocy * ocy + ocz * ocz
        rad2 = self._r * self._r
        if l2oc < rad2:
            return True
        mag = _sqrt(dx * dx + dy * dy + dz * dz)
        if mag == 0.0:
            return False  # Java divides by zero: NaN comparisons, result false
        tca = ocx * (dx / mag) + ocy * (dy / mag) + ocz * (dz / mag)
        if tca <= 0.0:
            return False
        return rad2 - l2oc + tca * tca > 0.0

    def _meets_finite(self, b):
        """The finite case of :meth:`Bounds._intersect_bounds` (Java ``intersect(Bounds)``)."""
        k = b._kind
        if k == _SPHERE:
            rs = self._r + b._r
            return _dist2(self._cx, self._cy, self._cz, b._cx, b._cy, b._cz) <= rs * rs
        if k == _BOX:
            return _sphere_box_meet(self, b)
        if k == _POLYTOPE:
            return _intersect_ptope_sphere(b, self)
        raise IllegalArgumentException(
            f"BoundingSphere.intersect: unsupported bounds type {type(b).__name__}"
        )

    def _intersect_finite_into(self, b, new):
        """The finite case of Java ``intersect(Bounds, BoundingSphere newBoundSphere)``."""
        k = b._kind
        if k == _BOX:
            if self._intersect_bounds(b):
                _intersect_as_boxes(self, b, new)
                return True
            new._make_empty()
            return False
        if k == _SPHERE:
            cx, cy, cz, r = self._cx, self._cy, self._cz, self._r
            sx, sy, sz, sr = b._cx, b._cy, b._cz, b._r
            dis = _sqrt(_dist2(cx, cy, cz, sx, sy, sz))
            if dis > r + sr:
                new._make_empty()
                return False
            if dis + r <= sr:
                new._cx, new._cy, new._cz, new._r = cx, cy, cz, r
            elif dis + sr <= r:
                new._cx, new._cy, new._cz, new._r = sx, sy, sz, sr
            else:
                d2 = (dis * dis + r * r - sr * sr) / (2.0 * dis)
                new._r = _sqrt(r * r - d2 * d2)
                t = d2 / dis
                new._cx = cx + (sx - cx) * t
                new._cy = cy + (sy - cy) * t
                new._cz = cz + (sz - cz) * t
            new._update()
            return True
        if k == _POLYTOPE:
            if self._intersect_bounds(b):
                _intersect_as_boxes(self, b, new)
                return True
            new._make_empty()
            return False
        raise IllegalArgumentException(
            f"BoundingSphere.intersect: unsupported bounds type {type(b).__name__}"
        )

    def _closest_measure(self, b):
        """Distance between centers and containment, as BoundingSphere.closestIntersection measures them."""
        cx, cy, cz, r = self._cx, self._cy, self._cz, self._r
        k = b._kind
        if k == _BOX:
            bx = (b._ux + b._lx) / 2.0
            by = (b._uy + b._ly) / 2.0
            bz = (b._uz + b._lz) / 2.0
            dis = _sqrt(_dist2(cx, cy, cz, bx, by, bz))
            far = 0.0
            for c, lo, hi in ((cx, b._lx, b._ux), (cy, b._ly, b._uy), (cz, b._lz, b._uz)):
                a = (c - lo) * (c - lo)
                e = (c - hi) * (c - hi)
                far += a if a > e else e
            return dis, far <= r * r
        if k == _SPHERE:
            dis = _sqrt(_dist2(cx, cy, cz, b._cx, b._cy, b._cz))
            return dis, dis + b._r <= r
        if k == _POLYTOPE:
            px, py, pz = b._centroid
            dis = _sqrt(_dist2(cx, cy, cz, px, py, pz))
            inside = True
            for vx, vy, vz in b._verts or ():
                if _dist2(vx, vy, vz, cx, cy, cz) > r * r:
                    inside = False
            return dis, inside
        raise IllegalArgumentException(
            f"BoundingSphere.closest_intersection: unsupported type {type(b).__name__}"
        )

    # -- picking helpers (Java's package-private Point4d forms) ----------------

    def _pick_point(self, x, y, z):
        """``intersect(Point3d, Point4d)``: ``(x, y, z, distance to center)`` or None."""
        if self._empty:
            return None
        if self._infinite:
            return (x, y, z, 0.0)
        d = _dist2(x, y, z, self._cx, self._cy, self._cz)
        if d > self._r * self._r:
            return None
        return (x, y, z, _sqrt(d))

    def _pick_ray(self, ox, oy, oz, dx, dy, dz):
        """``intersect(Point3d, Vector3d, Point4d)``: first hit ``(x, y, z, t)`` or None.

        Notes
        -----
        An origin inside the sphere gives ``(origin, 0.0)`` (Java3D returns
        true without filling the position).
        """
        if self._empty:
            return None
        if self._infinite:
            return (ox, oy, oz, 0.0)
        ocx, ocy, ocz = self._cx - ox, self._cy - oy, self._cz - oz
        l2oc = ocx * ocx + ocy * ocy + ocz * ocz
        rad2 = self._r * self._r
        if l2oc < rad2:
            return (ox, oy, oz, 0.0)
        mag2 = dx * dx + dy * dy + dz * dz
        if mag2 == 0.0:
            return None
        inv = 1.0 / _sqrt(mag2)
        ux, uy, uz = dx * inv, dy * inv, dz * inv
        tca = ocx * ux + ocy * uy + ocz * uz
        if tca <= 0.0:
            return None
        t2hc = rad2 - l2oc + tca * tca
        if t2hc > 0.0:
            t = tca - _sqrt(t2hc)
            return (ox + ux * t, oy + uy * t, oz + uz * t, t)
        return None

    def _pick_segment(self, sx, sy, sz, ex, ey, ez):
        """``intersect(Point3d start, Point3d end, Point4d)``: first hit on the segment or None.

        Notes
        -----
        Differences from Java3D: the hit point uses each axis' own direction
        component (Java3D uses dir.x for y and z too).
        """
        dx, dy, dz = ex - sx, ey - sy, ez - sz
        hit = self._pick_ray(sx, sy, sz, dx, dy, dz)
        if hit is None or hit[3] == 0.0:
            return hit
        if hit[3] * hit[3] <= dx * dx + dy * dy + dz * dz:
            return hit
        return None

    # -- text -------------------------------------------------------------------

    def __repr__(self):
        return f"BoundingSphere(center=({self._cx!r}, {self._cy!r}, {self._cz!r}), radius={self._r!r})"

    def __str__(self):
        return f"Center=({self._cx}, {self._cy}, {self._cz})  Radius={self._r}"
