"""Java3D's ``BoundingBox``: an axis-aligned box between a lower and an upper corner.

Private module of :mod:`scenegraph.bounds` (import ``BoundingBox`` from there).
It mirrors one Java class file, ``BoundingBox.java``: its constructors, ``set``, ``combine``,
``intersect`` and ``closestIntersection`` against each other shape and the picking forms; what the
shapes share is in :mod:`.bounds` (the base class) and :mod:`._kernels`.
"""

from __future__ import annotations

from ..exceptions import IllegalArgumentException
from ..math.vecmath import Point3d
from ._kernels import (
    _BOX, _BOX_EPS, _INF, _MAX, _POLYTOPE, _SPHERE, _box_planes, _dist2, _intersect_ptope_ptope,
    _sphere_box_meet, _sqrt,
)
from .bounds import (
    Bounds, _check_bounds_arg, _describe, _fill_point, _is_bounds_seq, _keyword_args, _looks_like_point,
    _no_nan, _xyz,
)

# ---------------------------------------------------------------------------
# BoundingBox
# ---------------------------------------------------------------------------


class BoundingBox(Bounds):
    """Java3D ``BoundingBox``: an axis-aligned box given by its lower and upper corners.

    Parameters
    ----------
    *args
        * ``()``: lower (-1, -1, -1), upper (1, 1, 1);
        * ``(lower, upper)``: Point3d / 3-sequences / ndarrays;
        * ``(bounds)``: the box enclosing ``bounds`` (``None``: empty);
        * ``(list_of_bounds)``: the box enclosing all of them.
    lower, upper : optional keywords
        Same as the positional form (missing corners: the defaults).

    Notes
    -----
    Empty means lower > upper on some axis (operations that produce an empty
    box use lower (1, 1, 1), upper (-1, -1, -1)) or any NaN; infinite means
    lower = (-inf, -inf, -inf) and upper = (inf, inf, inf).

    Differences from Java3D
    -----------------------
    * A NaN corner component given to the constructor, ``set_lower`` or
      ``set_upper`` raises IllegalArgumentException (the box is left as it
      was); Java3D makes the box empty.  Infinite components are allowed.
    * ``BoundingBox(polytope)`` of a polytope without vertices is empty;
      Java3D returns the default (-1..1) box.
    * Combining a box with a polytope uses all the polytope's vertices
      (Java3D skips the first one), and ``BoundingBox(list)`` /
      ``combine(list)`` continue after a polytope item (Java3D reuses the
      loop index there).
    """

    __slots__ = ("_lx", "_ly", "_lz", "_ux", "_uy", "_uz")

    _kind = _BOX
    _java_class = "BoundingBox"

    def __init__(self, *args, **kwargs):
        self._empty = False
        self._infinite = False
        if kwargs:
            args = _keyword_args(
                "BoundingBox() takes (), (lower, upper), (bounds) or (list of bounds)",
                args, kwargs, {"lower": (-1.0, -1.0, -1.0), "upper": (1.0, 1.0, 1.0)},
            )
        n = len(args)
        if n == 0:
            self._lx = self._ly = self._lz = -1.0
            self._ux = self._uy = self._uz = 1.0
            return
        if n == 1:
            a = args[0]
            if a is None or isinstance(a, Bounds):
                self._from_bounds(a)
                return
            if _is_bounds_seq(a):
                self._make_empty()
                self._combine_list(a)
                return
            if _looks_like_point(a):
                raise TypeError("BoundingBox(lower) needs an upper corner: use BoundingBox(lower, upper)")
            raise TypeError(
                f"BoundingBox: expected a Bounds, a list of Bounds or (lower, upper), got {_describe(a)}"
            )
        if n == 2:
            self._lx, self._ly, self._lz = _no_nan(_xyz(args[0], "BoundingBox lower"), "BoundingBox lower")
            self._ux, self._uy, self._uz = _no_nan(_xyz(args[1], "BoundingBox upper"), "BoundingBox upper")
            self._update()
            return
        raise TypeError(f"BoundingBox() takes at most 2 arguments ({n} given)")

    def _from_bounds(self, b):
        _check_bounds_arg(b, "BoundingBox(bounds)")
        if b is None:
            self._make_empty()
        elif b._infinite:
            self._make_infinite()
        elif b._kind == _BOX:
            self._lx, self._ly, self._lz = b._lx, b._ly, b._lz
            self._ux, self._uy, self._uz = b._ux, b._uy, b._uz
            self._update()
        elif b._kind == _SPHERE:
            self._set_from_sphere(b)
            self._update()
        else:
            self._make_empty()
            self.set(b)

    def _combine_list(self, arr):
        for b in arr:
            if b is not None:
                self._combine_bounds(b)

    # -- internal state -------------------------------------------------------

    def _update(self):
        """Java's ``updateBoundsStates``."""
        lx, ly, lz, ux, uy, uz = self._lx, self._ly, self._lz, self._ux, self._uy, self._uz
        if lx == -_INF and ly == -_INF and lz == -_INF and ux == _INF and uy == _INF and uz == _INF:
            self._empty = False
            self._infinite = True
            return
        s = lx + ly + lz + ux + uy + uz
        self._infinite = False
        if s != s:
            self._empty = True
        else:
            self._empty = lx > ux or ly > uy or lz > uz

    def _make_empty(self):
        self._lx = self._ly = self._lz = 1.0
        self._ux = self._uy = self._uz = -1.0
        self._empty = True
        self._infinite = False

    def _make_infinite(self):
        self._lx = self._ly = self._lz = -_INF
        self._ux = self._uy = self._uz = _INF
        self._empty = False
        self._infinite = True

    def _copy_from(self, other):
        self._lx, self._ly, self._lz = other._lx, other._ly, other._lz
        self._ux, self._uy, self._uz = other._ux, other._uy, other._uz
        self._empty = other._empty
        self._infinite = other._infinite

    def _same_data(self, o):
        return (
            self._lx == o._lx
            and self._ly == o._ly
            and self._lz == o._lz
            and self._ux == o._ux
            and self._uy == o._uy
            and self._uz == o._uz
        )

    def _data_key(self):
        return (self._lx, self._ly, self._lz, self._ux, self._uy, self._uz)

    def _center(self):
        return (self._ux + self._lx) * 0.5, (self._uy + self._ly) * 0.5, (self._uz + self._lz) * 0.5

    # -- fast helpers -----------------------------------------------------------

    def _set_box(self, lx, ly, lz, ux, uy, uz):
        """Set both corners from six floats and refresh the empty/infinite flags."""
        self._lx, self._ly, self._lz = lx, ly, lz
        self._ux, self._uy, self._uz = ux, uy, uz
        self._update()

    def _combine_box(self, lx, ly, lz, ux, uy, uz):
        """In-place ``combine`` with a non-empty, non-infinite box given as six floats."""
        if self._infinite:
            return
        if self._empty:
            self._set_box(lx, ly, lz, ux, uy, uz)
            return
        if self._lx > lx:
            self._lx = lx
        if self._ly > ly:
            self._ly = ly
        if self._lz > lz:
            self._lz = lz
        if self._ux < ux:
            self._ux = ux
        if self._uy < uy:
            self._uy = uy
        if self._uz < uz:
            self._uz = uz
        self._update()

    def _combine_xyz(self, x, y, z):
        """In-place ``combine(Point3d)`` with a point given as three floats."""
        if self._infinite:
            return
        if self._empty:
            self._lx = self._ux = x
            self._ly = self._uy = y
            self._lz = self._uz = z
        else:
            if x > self._ux:
                self._ux = x
            if y > self._uy:
                self._uy = y
            if z > self._uz:
                self._uz = z
            if x < self._lx:
                self._lx = x
            if y < self._ly:
                self._ly = y
            if z < self._lz:
                self._lz = z
        self._update()

    def _transform_m(self, m):
        """In-place ``transform(Transform3D)``: the box becomes the AABB of its 8 transformed corners.

        Parameters
        ----------
        m : sequence of 16 floats
            Row-major matrix (see :func:`_mat16`).

        Notes
        -----
        Computed per axis as ``t_i + sum_j min/max(m_ij * l_j, m_ij * u_j)``,
        which equals, bit for bit, the min/max over the 8 corners transformed
        the way Java3D does (same products, same summation order).  As in
        Java3D an infinite box is untouched and the flags are kept.
        """
        if self._infinite:
            return
        lo = (self._lx, self._ly, self._lz)
        hi = (self._ux, self._uy, self._uz)
        out_lo = [0.0, 0.0, 0.0]
        out_hi = [0.0, 0.0, 0.0]
        for i in range(3):
            row = 4 * i
            a = m[row] * lo[0]
            b = m[row] * hi[0]
            mn, mx = (a, b) if a <= b else (b, a)
            a = m[row + 1] * lo[1]
            b = m[row + 1] * hi[1]
            if a <= b:
                mn = mn + a
                mx = mx + b
            else:
                mn = mn + b
                mx = mx + a
            a = m[row + 2] * lo[2]
            b = m[row + 2] * hi[2]
            if a <= b:
                mn = mn + a
                mx = mx + b
            else:
                mn = mn + b
                mx = mx + a
            out_lo[i] = mn + m[row + 3]
            out_hi[i] = mx + m[row + 3]
        self._lx, self._ly, self._lz = out_lo
        self._ux, self._uy, self._uz = out_hi

    # -- public accessors ------------------------------------------------------------

    def get_lower(self, p=None):
        """Return the lower corner as a new Point3d (Java ``getLower(Point3d)``).

        Parameters
        ----------
        p : Point3d-like, optional
            Also receives the corner when given.

        Returns
        -------
        Point3d
        """
        _fill_point(p, self._lx, self._ly, self._lz, "BoundingBox.get_lower")
        return Point3d(self._lx, self._ly, self._lz)

    def get_upper(self, p=None):
        """Return the upper corner as a new Point3d (Java ``getUpper(Point3d)``).

        Parameters
        ----------
        p : Point3d-like, optional
            Also receives the corner when given.

        Returns
        -------
        Point3d
        """
        _fill_point(p, self._ux, self._uy, self._uz, "BoundingBox.get_upper")
        return Point3d(self._ux, self._uy, self._uz)

    def set_lower(self, *args) -> None:
        """Set the lower corner: ``set_lower(point)`` or ``set_lower(xmin, ymin, zmin)``."""
        self._lx, self._ly, self._lz = self._corner_args(args, "BoundingBox.set_lower")
        self._update()

    def set_upper(self, *args) -> None:
        """Set the upper corner: ``set_upper(point)`` or ``set_upper(xmax, ymax, zmax)``."""
        self._ux, self._uy, self._uz = self._corner_args(args, "BoundingBox.set_upper")
        self._update()

    @staticmethod
    def _corner_args(args, what):
        if len(args) == 1:
            return _no_nan(_xyz(args[0], what), what)
        if len(args) == 3:
            return _no_nan(_xyz(args, what), what)
        raise TypeError(f"{what} takes a point or three numbers ({len(args)} arguments given)")

    # -- set ----------------------------------------------------------------------

    def set(self, bounds) -> None:
        """Set this box from another bounds (Java ``set(Bounds)``).

        Parameters
        ----------
        bounds : Bounds or None
            ``None`` or empty: empty box; infinite: infinite box; a sphere:
            center -/+ radius; a polytope: the AABB of its vertices.
        """
        _check_bounds_arg(bounds, "BoundingBox.set")
        if bounds is None or bounds._empty:
            self._make_empty()
            return
        if bounds._infinite:
            self._make_infinite()
            return
        k = bounds._kind
        if k == _BOX:
            self._copy_corners(bounds)
        elif k == _SPHERE:
            self._set_from_sphere(bounds)
        elif k == _POLYTOPE:
            verts = bounds._verts
            xs = [v[0] for v in verts]
            ys = [v[1] for v in verts]
            zs = [v[2] for v in verts]
            self._lx, self._ly, self._lz = min(xs), min(ys), min(zs)
            self._ux, self._uy, self._uz = max(xs), max(ys), max(zs)
        else:
            raise IllegalArgumentException(
                f"BoundingBox.set: unsupported bounds type {type(bounds).__name__}"
            )
        self._update()

    def _copy_corners(self, b):
        self._lx, self._ly, self._lz = b._lx, b._ly, b._lz
        self._ux, self._uy, self._uz = b._ux, b._uy, b._uz

    _copy_shape = _copy_corners

    def _set_from_sphere(self, s):
        r = s._r
        self._lx, self._ly, self._lz = s._cx - r, s._cy - r, s._cz - r
        self._ux, self._uy, self._uz = s._cx + r, s._cy + r, s._cz + r

    # -- combine --------------------------------------------------------------------

    def _combine_bounds(self, b):
        if b._empty or self._infinite:
            return
        if self._empty or b._infinite:
            self.set(b)
            return
        k = b._kind
        if k == _BOX:
            self._combine_box(b._lx, b._ly, b._lz, b._ux, b._uy, b._uz)
        elif k == _SPHERE:
            r = b._r
            self._combine_box(b._cx - r, b._cy - r, b._cz - r, b._cx + r, b._cy + r, b._cz + r)
        elif k == _POLYTOPE:
            self._combine_points(b._verts)
        else:
            raise IllegalArgumentException(f"BoundingBox.combine: unsupported bounds type {type(b).__name__}")

    def _combine_points(self, pts):
        if self._infinite or not pts:
            return
        if self._empty:
            x, y, z = pts[0]
            self._lx = self._ux = x
            self._ly = self._uy = y
            self._lz = self._uz = z
        lx, ly, lz, ux, uy, uz = self._lx, self._ly, self._lz, self._ux, self._uy, self._uz
        for x, y, z in pts:
            if x > ux:
                ux = x
            if y > uy:
                uy = y
            if z > uz:
                uz = z
            if x < lx:
                lx = x
            if y < ly:
                ly = y
            if z < lz:
                lz = z
        self._set_box(lx, ly, lz, ux, uy, uz)

    # -- transform ----------------------------------------------------------------

    # -- intersect ---------------------------------------------------------------

    def _intersect_point(self, x, y, z):
        if self._empty:
            return False
        if self._infinite:
            return True
        return (
            x <= self._ux
            and x >= self._lx
            and y <= self._uy
            and y >= self._ly
            and z <= self._uz
            and z >= self._lz
        )

    def _intersect_ray(self, ox, oy, oz, dx, dy, dz):
        """Java ``intersect(Point3d origin, Vector3d direction)`` (entry-point method, tolerance 1e-8)."""
        if self._empty:
            return False
        if self._infinite:
            return True
        lo = (self._lx, self._ly, self._lz)
        hi = (self._ux, self._uy, self._uz)
        o = (ox, oy, oz)
        d = (dx, dy, dz)
        theta = 0.0
        for i in range(3):
            if d[i] > 0.0:
                theta = max(theta, (lo[i] - o[i]) / d[i])
            if d[i] < 0.0:
                theta = max(theta, (hi[i] - o[i]) / d[i])
        eps = _BOX_EPS
        for i in range(3):
            p = o[i] + theta * d[i]
            if p < lo[i] - eps or p > hi[i] + eps:
                return False
        return True

    def _meets_finite(self, b):
        """The finite case of :meth:`Bounds._intersect_bounds` (Java ``intersect(Bounds)``)."""
        k = b._kind
        if k == _BOX:
            return (
                self._ux > b._lx
                and b._ux > self._lx
                and self._uy > b._ly
                and b._uy > self._ly
                and self._uz > b._lz
                and b._uz > self._lz
            )
        if k == _SPHERE:
            return _sphere_box_meet(b, self)
        if k == _POLYTOPE:
            return _intersect_ptope_ptope(b._planes, _box_planes(self))
        raise IllegalArgumentException(f"BoundingBox.intersect: unsupported bounds type {type(b).__name__}")

    def _intersect_finite_into(self, b, new):
        """The finite case of Java ``intersect(Bounds, BoundingBox newBoundBox)``."""
        k = b._kind
        if k == _BOX:
            if self._intersect_bounds(b):
                new._ux = b._ux if self._ux > b._ux else self._ux
                new._uy = b._uy if self._uy > b._uy else self._uy
                new._uz = b._uz if self._uz > b._uz else self._uz
                new._lx = b._lx if self._lx < b._lx else self._lx
                new._ly = b._ly if self._ly < b._ly else self._ly
                new._lz = b._lz if self._lz < b._lz else self._lz
                new._update()
                return True
            new._make_empty()
            return False
        if k in (_SPHERE, _POLYTOPE):
            if self._intersect_bounds(b):
                self._intersect_into(BoundingBox(b), new)
                return True
            new._make_empty()
            return False
        raise IllegalArgumentException(f"BoundingBox.intersect: unsupported bounds type {type(b).__name__}")

    def _closest_measure(self, b):
        """Distance between centers and containment, as BoundingBox.closestIntersection measures them."""
        cx, cy, cz = self._center()
        lx, ly, lz, ux, uy, uz = self._lx, self._ly, self._lz, self._ux, self._uy, self._uz
        k = b._kind
        if k == _BOX:
            bx = (b._ux + b._lx) / 2.0
            by = (b._uy + b._ly) / 2.0
            bz = (b._uz + b._lz) / 2.0
            dis = _sqrt(_dist2(cx, cy, cz, bx, by, bz))
            inside = (
                lx <= b._lx and ly <= b._ly and lz <= b._lz and ux >= b._ux and uy >= b._uy and uz >= b._uz
            )
            return dis, inside
        if k == _SPHERE:
            sx, sy, sz, r = b._cx, b._cy, b._cz, b._r
            dis = _sqrt(_dist2(cx, cy, cz, sx, sy, sz))
            inside = (
                lx <= sx <= ux
                and ly <= sy <= uy
                and lz <= sz <= uz
                and sx - lx >= r
                and ux - sx >= r
                and sy - ly >= r
                and uy - sy >= r
                and sz - lz >= r
                and uz - sz >= r
            )
            return dis, inside
        if k == _POLYTOPE:
            px, py, pz = b._centroid
            dis = _sqrt(_dist2(cx, cy, cz, px, py, pz))
            inside = True
            for vx, vy, vz in b._verts or ():
                if vx < lx or vy < ly or vz < lz or vx > ux or vy > uy or vz > uz:
                    inside = False
            return dis, inside
        raise IllegalArgumentException(
            f"BoundingBox.closest_intersection: unsupported type {type(b).__name__}"
        )

    # -- picking helpers --------------------------------------------------------

    def _slab(self, ox, oy, oz, ux, uy, uz):
        """Slab test on a unit direction: ``(tnear, tfar)`` or None (Java's Point4d ray form)."""
        lo = (self._lx, self._ly, self._lz)
        hi = (self._ux, self._uy, self._uz)
        o = (ox, oy, oz)
        d = (ux, uy, uz)
        tnear = -_MAX
        tfar = _MAX
        for i in range(3):
            if d[i] == 0.0:
                if o[i] < lo[i] or o[i] > hi[i]:
                    return None
                continue
            inv = 1.0 / d[i]
            t1 = (lo[i] - o[i]) * inv
            t2 = (hi[i] - o[i]) * inv
            if t1 > t2:
                t1, t2 = t2, t1
            if i == 0:
                tnear, tfar = t1, t2
                if tfar < 0.0:
                    return None
                continue
            if t1 > tnear:
                tnear = t1
            if t2 < tfar:
                tfar = t2
            if tfar < 0.0 or tnear > tfar:
                return None
        return tnear, tfar

    def _pick_ray(self, ox, oy, oz, dx, dy, dz):
        """``intersect(Point3d, Vector3d, Point4d)``: ``(x, y, z, t)`` where the ray enters (or leaves) the "
        "box."""
        if self._empty:
            return None
        if self._infinite:
            return (ox, oy, oz, 0.0)
        mag2 = dx * dx + dy * dy + dz * dz
        if mag2 == 0.0:
            return self._pick_point(ox, oy, oz)
        inv = 1.0 / _sqrt(mag2)
        ux, uy, uz = dx * inv, dy * inv, dz * inv
        slab = self._slab(ox, oy, oz, ux, uy, uz)
        if slab is None:
            return None
        tnear, tfar = slab
        t = tfar if (tnear < 0.0 and tfar >= 0.0) else tnear
        return (ox + ux * t, oy + uy * t, oz + uz * t, t)

    def _pick_segment(self, sx, sy, sz, ex, ey, ez):
        """``intersect(Point3d start, Point3d end, Point4d)``."""
        if self._empty:
            return None
        if self._infinite:
            return (sx, sy, sz, 0.0)
        dx, dy, dz = ex - sx, ey - sy, ez - sz
        mag2 = dx * dx + dy * dy + dz * dz
        if mag2 == 0.0:
            return self._pick_point(sx, sy, sz)
        length = _sqrt(mag2)
        inv = 1.0 / length
        ux, uy, uz = dx * inv, dy * inv, dz * inv
        slab = self._slab(sx, sy, sz, ux, uy, uz)
        if slab is None:
            return None
        tnear, tfar = slab
        if tnear < 0.0 and tfar >= 0.0:
            t = tfar
        else:
            if tnear > length:
                return None
            t = tnear
        return (sx + ux * t, sy + uy * t, sz + uz * t, t)

    # -- text ---------------------------------------------------------------------

    def __repr__(self):
        return (
            f"BoundingBox(lower=({self._lx!r}, {self._ly!r}, {self._lz!r}), "
            f"upper=({self._ux!r}, {self._uy!r}, {self._uz!r}))"
        )

    def __str__(self):
        return (
            f"Bounding box: Lower={self._lx} {self._ly} {self._lz} "
            f"Upper={self._ux} {self._uy} {self._uz}"
        )


def _intersect_as_boxes(a, b, new) -> None:
    """``new`` := the box of ``a`` intersected with the box of ``b`` (a sphere's or a polytope's
    ``intersect(Bounds, newBounds)`` with a box or a polytope, as in Java3D)."""
    tbox = BoundingBox()
    BoundingBox(a)._intersect_into(b if b._kind == _BOX else BoundingBox(b), tbox)
    new.set(tbox)
