"""Java3D's bounding volumes: ``Bounds``, ``BoundingSphere``, ``BoundingBox``, ``BoundingPolytope``.

A mirror of ``javax.media.j3d.Bounds`` and its three subclasses.  The
algorithms (combine, transform, intersect, closestIntersection) follow
Java3D 1.6 step by step, in the same floating-point order, so the numbers a
Java3D program prints are the numbers this module computes.

Every method is written once in snake_case; :class:`~scenegraph._naming.JavaNames`
adds the Java3D spelling (``is_empty`` / ``isEmpty``,
``closest_intersection`` / ``closestIntersection``, ``get_num_planes`` /
``getNumPlanes`` ...).

Java overloads become one Python method that looks at its arguments:

=====================================  ===========================================
Java3D                                 here
=====================================  ===========================================
``combine(Bounds)``                    ``combine(bounds)``
``combine(Bounds[])``                  ``combine([b1, b2, ...])``
``combine(Point3d)``                   ``combine(point)`` (Point3d, 3-sequence, ndarray)
``combine(Point3d[])``                 ``combine([p1, p2, ...])`` or an (n, 3) ndarray
``intersect(Point3d)``                 ``intersect(point)``
``intersect(Bounds)``                  ``intersect(bounds)`` (``None`` gives False)
``intersect(Bounds[])``                ``intersect([b1, b2, ...])``
``intersect(Point3d, Vector3d)``       ``intersect(origin, direction)`` (ray)
``intersect(Bounds, BoundingSphere)``  ``intersect(bounds, new_bounds)`` (and Box/Polytope)
``intersect(Bounds[], BoundingBox)``   ``intersect([b1, ...], new_bounds)``
``transform(Transform3D)``             ``transform(t3d)`` (Transform3D or (4, 4) ndarray)
``transform(Bounds, Transform3D)``     ``transform(bounds, t3d)``
=====================================  ===========================================

Package-internal fast paths (used by the scene-graph core for world bounds;
all take plain floats, allocate nothing and skip argument checking):

* :func:`_mat16` -- the 16 row-major floats of a Transform3D / (4, 4) array.
* :meth:`BoundingSphere._set_sphere`, :meth:`BoundingSphere._combine_sphere`,
  :meth:`BoundingSphere._combine_xyz`, :meth:`BoundingSphere._transform_m`.
* :meth:`BoundingBox._set_box`, :meth:`BoundingBox._combine_box`,
  :meth:`BoundingBox._combine_xyz`, :meth:`BoundingBox._transform_m`.
* ``Bounds._infinite`` / ``Bounds._empty`` -- Java3D's ``boundsIsInfinite`` /
  ``boundsIsEmpty`` flags, readable directly.
* ``_pick_ray`` / ``_pick_segment`` / ``_pick_point`` on every class -- Java3D's
  package-private ``intersect(..., Point4d position)`` used by picking: they
  return ``None`` or ``(x, y, z, distance)``.

Differences from Java3D (all classes)
-------------------------------------
* Where Java3D has an evident slip, this module does what the code plainly
  meant; each case is listed in the class or method docstring ("Differences
  from Java3D").  Spheres and boxes give Java3D's numbers on all ordinary
  input; a polytope's centroid is kept up to date through ``transform`` and
  ``set``, where Java3D keeps a stale one (this changes the sphere fitted
  around a transformed polytope).
* ``transform`` scales a sphere's radius by the largest column length of the
  matrix's upper 3x3, which is ``Transform3D.getDistanceScale()`` for a
  transform whose scale Java3D has not cached; with a cached SVD scale (after
  ``getScale()``) Java3D can differ in the last bits, or more for a sheared
  matrix.
* Bad arguments raise ``TypeError`` / ``ValueError`` (``IllegalArgumentException``)
  naming the method and the offending value, where Java would throw a
  ``NullPointerException`` / ``ClassCastException`` or compute NaNs.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .._naming import JavaNames
from ..exceptions import IllegalArgumentException, SingularMatrixException
from ..math.vecmath import Point3d, to_floats

try:  # the LU inverse Transform3D uses (shared with vecmath); numpy otherwise
    from ..math._matrices import lu_invert as _lu_invert
except ImportError:  # pragma: no cover
    _lu_invert = None

try:  # Vector4d is optional in the vecmath mirror; fall back to tuples.
    from ..math.vecmath import Vector4d
except ImportError:  # pragma: no cover - depends on the vecmath module
    Vector4d = None

__all__ = ["Bounds", "BoundingSphere", "BoundingBox", "BoundingPolytope"]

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

    Uses ``Transform3D.invert`` (Java's affine / LU inverse, so the numbers
    match Java3D's), falling back to the shared LU kernel.
    """
    try:
        from ..math.transform3d import Transform3D
    except ImportError:  # pragma: no cover - transform3d is part of the package
        Transform3D = None
    if Transform3D is not None:
        t = Transform3D._from_array(np.array(m, dtype=np.float64).reshape(4, 4))
        try:
            t.invert()
        except SingularMatrixException:
            return None
        return t._m.ravel().tolist()
    if _lu_invert is not None:
        return _lu_invert(m, 4)
    try:
        return np.linalg.inv(np.array(m, dtype=np.float64).reshape(4, 4)).ravel().tolist()
    except np.linalg.LinAlgError:
        return None


# ---------------------------------------------------------------------------
# argument helpers
# ---------------------------------------------------------------------------


def _describe(value) -> str:
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{type(value).__name__} {text}"


def _xyz(value, what: str):
    """Three floats from a point-like value (Point3d, sequence, ndarray); errors name ``what``."""
    return to_floats(value, 3, what)


def _no_nan(values, what: str):
    """``values`` (floats), or IllegalArgumentException if one is NaN."""
    if any(v != v for v in values):
        raise IllegalArgumentException(f"{what}: {tuple(values)} has a NaN component")
    return values


def _finite_xyz(value, what: str):
    """Three finite floats from a point-like value (NaN or infinity: IllegalArgumentException)."""
    xyz = _xyz(value, what)
    if not all(math.isfinite(v) for v in xyz):
        raise IllegalArgumentException(f"{what}: {xyz} is not finite (NaN or infinity)")
    return xyz


def _radius(value, what: str) -> float:
    """A radius: any number but NaN (negative: empty; +inf: infinite)."""
    if not _is_number(value):
        raise TypeError(f"{what}: radius must be a number, got {_describe(value)}")
    value = float(value)
    if value != value:
        raise IllegalArgumentException(f"{what}: the radius is NaN")
    return value


def _is_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _looks_like_point(value) -> bool:
    """True for one point: a vecmath tuple, a 1-D ndarray, or a flat sequence of numbers."""
    if isinstance(value, Bounds) or value is None:
        return False
    if isinstance(value, np.ndarray):
        return value.ndim == 1
    if isinstance(value, (list, tuple)):
        return len(value) > 0 and all(_is_number(v) for v in value)
    if hasattr(value, "x") and hasattr(value, "y") and hasattr(value, "z"):
        return True
    try:
        iter(value)
    except TypeError:
        return False
    return not isinstance(value, (str, bytes))


def _is_bounds_seq(value) -> bool:
    """True for a list/tuple whose items are all Bounds or None (an empty list counts)."""
    return isinstance(value, (list, tuple)) and all(v is None or isinstance(v, Bounds) for v in value)


def _mat16(t, what: str = "transform"):
    """The 16 row-major floats of ``t``.

    Parameters
    ----------
    t : Transform3D or array_like
        A ``Transform3D`` (its ``_m`` (4, 4) float64 array is read), a (4, 4)
        array, or 16 numbers in row-major order.
    what : str
        Name used in error messages.

    Returns
    -------
    list of float
        ``[m00, m01, m02, m03, m10, ..., m33]`` (Java's ``mat[16]``).
    """
    m = getattr(t, "_m", None)
    if m is None:
        if t is None:
            raise TypeError(f"{what}: expected a Transform3D or a (4, 4) array, got None")
        if isinstance(t, (str, bytes, Bounds)):
            raise TypeError(f"{what}: expected a Transform3D or a (4, 4) array, got {_describe(t)}")
        try:
            m = np.asarray(t, dtype=np.float64)
        except (TypeError, ValueError):
            raise TypeError(f"{what}: expected a Transform3D or a (4, 4) array, got {_describe(t)}") from None
    if not isinstance(m, np.ndarray):
        m = np.asarray(m, dtype=np.float64)
    if m.size != 16 or m.shape not in ((4, 4), (16,)):
        raise ValueError(f"{what}: a transform matrix must be 4x4, got shape {m.shape}")
    return m.ravel().tolist()


def _distance_scale(m) -> float:
    """``Transform3D.getDistanceScale``: the largest column length of the upper 3x3."""
    a = m[0] * m[0] + m[4] * m[4] + m[8] * m[8]
    b = m[1] * m[1] + m[5] * m[5] + m[9] * m[9]
    c = m[2] * m[2] + m[6] * m[6] + m[10] * m[10]
    if b > a:
        a = b
    return _sqrt(c if c > a else a)


def _fill_point(target, x, y, z, what):
    """Write x, y, z into a caller's point (Point3d-like or mutable sequence)."""
    if target is None:
        return
    if hasattr(target, "x") and hasattr(target, "y") and hasattr(target, "z"):
        target.x = x
        target.y = y
        target.z = z
        return
    try:
        target[0] = x
        target[1] = y
        target[2] = z
    except (TypeError, IndexError):
        raise TypeError(f"{what}: cannot store a point into {_describe(target)}") from None


def _check_bounds_arg(value, what):
    if value is not None and not isinstance(value, Bounds):
        raise TypeError(f"{what}: expected a Bounds or None, got {_describe(value)}")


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


# ---------------------------------------------------------------------------
# Bounds
# ---------------------------------------------------------------------------


class Bounds(JavaNames):
    """Java3D ``Bounds``: the abstract base of the bounding volumes.

    A Bounds is a convex, closed region of space used for culling, picking,
    and the influence / scheduling / application regions of lights, fogs,
    behaviors and backgrounds.  It is *empty* (a null region, e.g. the result
    of combining nothing) or *infinite* (everything), or an ordinary region.

    Notes
    -----
    ``Bounds`` itself cannot be instantiated; use :class:`BoundingSphere`,
    :class:`BoundingBox` or :class:`BoundingPolytope`.  ``None`` stands for
    Java's ``null`` bounds: ``intersect(None)`` is False and
    ``combine(None)`` changes nothing.
    """

    __slots__ = ("_empty", "_infinite")

    _kind = 0

    def __init__(self):
        if type(self) is Bounds:
            raise TypeError("Bounds is abstract: use BoundingSphere, BoundingBox or BoundingPolytope")
        self._empty = False
        self._infinite = False

    # -- copy / compare -----------------------------------------------------

    def clone(self):
        """Return a copy of this bounds object (Java ``clone()``).

        Returns
        -------
        Bounds
            A new object of the same class with the same data.
        """
        new = type(self).__new__(type(self))
        new._empty = False
        new._infinite = False
        new._copy_from(self)
        return new

    def __copy__(self):
        return self.clone()

    def __deepcopy__(self, memo):
        return self.clone()

    def equals(self, other) -> bool:
        """Java ``equals(Object)``: same class and the same data members.

        Parameters
        ----------
        other : object
            Anything; non-Bounds compare unequal.

        Returns
        -------
        bool
        """
        return type(other) is type(self) and self._same_data(other)

    def __eq__(self, other):
        if not isinstance(other, Bounds):
            return NotImplemented
        return self.equals(other)

    def __ne__(self, other):
        result = self.__eq__(other)
        return result if result is NotImplemented else not result

    def __hash__(self):
        return hash((type(self).__name__,) + self._data_key())

    # -- state --------------------------------------------------------------

    def is_empty(self) -> bool:
        """Return True if this bounds is empty (Java ``isEmpty()``).

        A bounds is empty when it is null (by construction or as the result
        of a null intersection) or its volume is negative.  A bounds of zero
        volume (a point) is *not* empty.

        Returns
        -------
        bool
        """
        return self._empty

    # -- combine ------------------------------------------------------------

    def combine(self, other) -> None:
        """Enlarge this bounds, in place, to enclose ``other`` as well.

        Parameters
        ----------
        other : Bounds, point-like, sequence or None
            A Bounds; a point (``Point3d``, 3-sequence, 1-D array); a list of
            Bounds and/or points; or an (n, 3) array of points.  ``None``
            items and empty bounds are skipped.

        Notes
        -----
        Combining with an empty bounds changes nothing; combining into an
        empty bounds copies (converts) the other; an infinite bounds stays
        infinite and makes this infinite.  The result has this object's type
        (a sphere combined with a box is still a sphere).
        """
        if other is None:
            return
        if isinstance(other, Bounds):
            self._combine_bounds(other)
            return
        if isinstance(other, np.ndarray):
            if other.ndim == 1:
                self._combine_points([_xyz(other, f"{type(self).__name__}.combine point")])
                return
            if other.ndim == 2 and other.shape[1] == 3:
                if other.shape[0]:
                    self._combine_points([tuple(map(float, row)) for row in other.tolist()])
                return
            raise ValueError(
                f"{type(self).__name__}.combine: an array of points must have shape (n, 3), got {other.shape}"
            )
        if _looks_like_point(other):
            self._combine_points([_xyz(other, f"{type(self).__name__}.combine point")])
            return
        if isinstance(other, (list, tuple)):
            batch = []
            for i, item in enumerate(other):
                if item is None:
                    continue
                if isinstance(item, Bounds):
                    if batch:
                        self._combine_points(batch)
                        batch = []
                    self._combine_bounds(item)
                elif _looks_like_point(item):
                    batch.append(_xyz(item, f"{type(self).__name__}.combine item {i}"))
                else:
                    raise TypeError(
                        f"{type(self).__name__}.combine: item {i} is neither a Bounds nor a point: "
                        f"{_describe(item)}"
                    )
            if batch:
                self._combine_points(batch)
            return
        raise TypeError(
            f"{type(self).__name__}.combine: expected a Bounds, a point or a list of them, got "
            f"{_describe(other)}"
        )

    # -- intersect ----------------------------------------------------------

    def intersect(self, a, b=_MISSING):
        """Test for intersection (Java's ``intersect`` overloads).

        Parameters
        ----------
        a : Bounds, point-like, sequence of Bounds, or None
            * a Bounds: True if the two regions meet;
            * ``None``: False (Java's null region);
            * a list/tuple of Bounds: True if this meets any of them;
            * a point: True if the point lies in this region (boundary included);
            * with ``b`` a direction: the ray origin.
        b : Vector3d-like or Bounds, optional
            * a direction (3 numbers): ray test ``intersect(origin, direction)``;
            * a Bounds of this object's class: Java's
              ``intersect(Bounds, BoundingSphere newBoundSphere)`` (and the
              Box / Polytope forms): the intersection region is stored into
              ``b``; ``a`` may also be a list of Bounds.

        Returns
        -------
        bool
        """
        name = type(self).__name__
        if b is _MISSING:
            if a is None:
                return False
            if isinstance(a, Bounds):
                return self._intersect_bounds(a)
            if isinstance(a, (list, tuple)) and (
                len(a) == 0 or not all(_is_number(v) for v in a)
            ):
                if not _is_bounds_seq(a):
                    bad = next(v for v in a if v is not None and not isinstance(v, Bounds))
                    raise TypeError(
                        f"{name}.intersect: a list must hold Bounds or None, found {_describe(bad)}"
                    )
                if self._empty:
                    return False
                for item in a:
                    if item is not None and self._intersect_bounds(item):
                        return True
                return False
            if _looks_like_point(a):
                x, y, z = _xyz(a, f"{name}.intersect point")
                return self._intersect_point(x, y, z)
            raise TypeError(
                f"{name}.intersect: expected a Bounds, a point, a list of Bounds or None, got {_describe(a)}"
            )
        if isinstance(b, Bounds):
            if type(b) is not type(self):
                raise TypeError(
                    f"{name}.intersect(bounds, new_bounds): new_bounds must be a {name}, got "
                    f"{type(b).__name__}"
                )
            if a is None or isinstance(a, Bounds):
                return self._intersect_into(a, b)
            if _is_bounds_seq(a):
                return self._intersect_array_into(a, b)
            raise TypeError(
                f"{name}.intersect(bounds, new_bounds): bounds must be a Bounds, a list of Bounds or None, "
                f"got {_describe(a)}"
            )
        if b is None:
            raise TypeError(f"{name}.intersect: the second argument (ray direction or new_bounds) is None")
        ox, oy, oz = _xyz(a, f"{name}.intersect ray origin")
        dx, dy, dz = _xyz(b, f"{name}.intersect ray direction")
        return self._intersect_ray(ox, oy, oz, dx, dy, dz)

    def _intersect_array_into(self, arr, new):
        """Java's ``intersect(Bounds[], newBounds)``: union of the pairwise intersections."""
        if len(arr) == 0 or self._empty or all(v is None for v in arr):
            new._make_empty()
            return False
        status = False
        tmp = type(self)()
        for item in arr:
            if item is None or item._empty:
                continue
            if self._intersect_into(item, tmp):
                if status:
                    new._combine_bounds(tmp)
                else:
                    new.set(tmp)
                    status = True
            if new._infinite:
                break
        if not status:
            new._make_empty()
        return status

    # -- transform ----------------------------------------------------------

    def transform(self, a, b=_MISSING) -> None:
        """Transform this bounds, in place (Java ``transform`` overloads).

        Parameters
        ----------
        a : Transform3D, (4, 4) array, or Bounds
            ``transform(t3d)``: transform this bounds by the matrix.
            ``transform(bounds, t3d)``: set this to ``bounds`` transformed
            (``bounds`` is left unchanged; it may be of another class).
        b : Transform3D or (4, 4) array, optional
            The matrix of the two-argument form.

        Notes
        -----
        An infinite bounds stays infinite; transforming an empty or null
        ``bounds`` gives an empty result.
        """
        name = type(self).__name__
        if b is _MISSING:
            if isinstance(a, Bounds):
                raise TypeError(f"{name}.transform(bounds, t3d): the transform is missing")
            self._transform_m(_mat16(a, f"{name}.transform"))
            return
        _check_bounds_arg(a, f"{name}.transform(bounds, t3d)")
        m = _mat16(b, f"{name}.transform")
        if a is None or a._empty:
            self._make_empty()
            return
        if a._infinite:
            self.set(a)
            return
        self._transform_from(a, m)

    # -- closest intersection ---------------------------------------------

    def closest_intersection(self, bounds_list):
        """Return the bounds in ``bounds_list`` that Java3D considers closest, or None.

        Parameters
        ----------
        bounds_list : sequence of Bounds or None
            Candidates; ``None`` items are skipped.

        Returns
        -------
        Bounds or None
            Among the candidates that intersect this bounds, those entirely
            *contained* in it win over the others; within the winning group
            the one whose center (sphere center, box center, polytope
            centroid) is nearest this bounds' center is returned (first one
            on ties).  ``None`` when nothing intersects, the list is empty or
            this bounds is empty.

        Notes
        -----
        As in Java3D, when candidates intersect but no distance compares
        (centers at infinity), the *first* list element is returned.
        """
        name = type(self).__name__
        if bounds_list is None:
            return None
        if isinstance(bounds_list, Bounds) or not isinstance(bounds_list, (list, tuple)):
            raise TypeError(
                f"{name}.closest_intersection: expected a list of Bounds, got {_describe(bounds_list)}"
            )
        if not _is_bounds_seq(bounds_list):
            bad = next(v for v in bounds_list if v is not None and not isinstance(v, Bounds))
            raise TypeError(f"{name}.closest_intersection: the list holds a non-Bounds {_describe(bad)}")
        if len(bounds_list) == 0 or self._empty:
            return None
        contains = False
        hit = False
        smallest = _MAX
        index = 0
        for i, cand in enumerate(bounds_list):
            if cand is None or not self._intersect_bounds(cand):
                continue
            hit = True
            dis, inside = self._closest_measure(cand)
            if inside:
                if not contains:
                    index = i
                    smallest = dis
                    contains = True
                elif dis < smallest:
                    index = i
                    smallest = dis
            elif not contains and dis < smallest:
                index = i
                smallest = dis
        return bounds_list[index] if hit else None

    # -- centre ---------------------------------------------------------------

    def get_center(self, point=None):
        """Return the center of this bounds as a new Point3d.

        Parameters
        ----------
        point : Point3d-like, optional
            If given, also receives the center (Java's ``getCenter(Point3d)``).

        Returns
        -------
        Point3d
        """
        x, y, z = self._center()
        _fill_point(point, x, y, z, f"{type(self).__name__}.get_center")
        return Point3d(x, y, z)

    # -- hooks each subclass provides ----------------------------------------

    def set(self, bounds) -> None:  # pragma: no cover - abstract
        """Set this bounds from another one (Java ``set(Bounds)``)."""
        raise NotImplementedError

    def _copy_from(self, other):  # pragma: no cover - abstract
        raise NotImplementedError

    def _same_data(self, other):  # pragma: no cover - abstract
        raise NotImplementedError

    def _data_key(self):  # pragma: no cover - abstract
        raise NotImplementedError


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

    def __init__(self, *args, **kwargs):
        self._empty = False
        self._infinite = False
        if kwargs:
            unknown = set(kwargs) - {"center", "radius"}
            if unknown or args:
                raise TypeError(
                    "BoundingSphere() takes (), (center, radius), (bounds) or (list of bounds); "
                    f"keywords: center, radius (got {sorted(kwargs)} with {len(args)} positional)"
                )
            args = (kwargs.get("center", (0.0, 0.0, 0.0)), kwargs.get("radius", 1.0))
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

    def _transform_from(self, b, m):
        """``transform(Bounds, Transform3D)`` for a non-empty, finite ``b``.

        Notes
        -----
        Differences from Java3D: for a sphere argument the empty/infinite
        flags of this sphere are refreshed; Java3D keeps this sphere's old
        flags (an empty sphere stays "empty" although it received data).
        """
        k = b._kind
        if k == _SPHERE:
            self._cx, self._cy, self._cz, self._r = b._cx, b._cy, b._cz, b._r
            self._empty = False
            self._infinite = False
            self._transform_m(m)
            self._update()
        elif k == _BOX:
            tmp = BoundingBox(b)
            tmp._transform_m(m)
            self.set(tmp)
        elif k == _POLYTOPE:
            tmp = b.clone()
            tmp._transform_m(m)
            self.set(tmp)
        else:
            raise IllegalArgumentException(
                f"BoundingSphere.transform: unsupported bounds type {type(b).__name__}"
            )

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

    def _intersect_bounds(self, b):
        if self._empty or b._empty:
            return False
        if self._infinite or b._infinite:
            return True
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

    def _intersect_into(self, b, new):
        """Java ``intersect(Bounds, BoundingSphere newBoundSphere)``."""
        if b is None or self._empty or b._empty:
            new._make_empty()
            return False
        if self._infinite and not b._infinite:
            new.set(b)
            return True
        if b._infinite:
            new.set(self)
            return True
        k = b._kind
        if k == _BOX:
            if self._intersect_bounds(b):
                tbox = BoundingBox()
                BoundingBox(self)._intersect_into(b, tbox)
                new.set(tbox)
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
                tbox = BoundingBox()
                BoundingBox(self)._intersect_into(BoundingBox(b), tbox)
                new.set(tbox)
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

    def __init__(self, *args, **kwargs):
        self._empty = False
        self._infinite = False
        if kwargs:
            unknown = set(kwargs) - {"lower", "upper"}
            if unknown or args:
                raise TypeError(
                    "BoundingBox() takes (), (lower, upper), (bounds) or (list of bounds); "
                    f"keywords: lower, upper (got {sorted(kwargs)} with {len(args)} positional)"
                )
            args = (kwargs.get("lower", (-1.0, -1.0, -1.0)), kwargs.get("upper", (1.0, 1.0, 1.0)))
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

    def _transform_from(self, b, m):
        k = b._kind
        if k == _BOX:
            self._copy_corners(b)
            self._empty = False
            self._infinite = False
            self._transform_m(m)
            self._update()
        elif k == _SPHERE:
            tmp = BoundingSphere(b)
            tmp._transform_m(m)
            self.set(tmp)
        elif k == _POLYTOPE:
            tmp = b.clone()
            tmp._transform_m(m)
            self.set(tmp)
        else:
            raise IllegalArgumentException(
                f"BoundingBox.transform: unsupported bounds type {type(b).__name__}"
            )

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

    def _intersect_bounds(self, b):
        if self._empty or b._empty:
            return False
        if self._infinite or b._infinite:
            return True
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

    def _intersect_into(self, b, new):
        """Java ``intersect(Bounds, BoundingBox newBoundBox)``."""
        if b is None or self._empty or b._empty:
            new._make_empty()
            return False
        if self._infinite and not b._infinite:
            new.set(b)
            return True
        if b._infinite:
            new.set(self)
            return True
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

    def _pick_point(self, x, y, z):
        """``intersect(Point3d, Point4d)``: ``(x, y, z, 0.0)`` inside the box, else None."""
        if self._empty:
            return None
        if self._infinite or self._intersect_point(x, y, z):
            return (x, y, z, 0.0)
        return None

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
            New objects (tuples if the vecmath module has no Vector4d).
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
        if Vector4d is not None:
            return [Vector4d(*p) for p in out]
        return out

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

    def _transform_from(self, b, m):
        k = b._kind
        if k == _SPHERE:
            tmp = BoundingSphere(b)
        elif k == _BOX:
            tmp = BoundingBox(b)
        elif k == _POLYTOPE:
            tmp = b.clone()
        else:
            raise IllegalArgumentException(
                f"BoundingPolytope.transform: unsupported bounds type {type(b).__name__}"
            )
        tmp._transform_m(m)
        self.set(tmp)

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

    def _intersect_bounds(self, b):
        if self._empty or b._empty:
            return False
        if self._infinite or b._infinite:
            return True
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

    def _intersect_into(self, b, new):
        """Java ``intersect(Bounds, BoundingPolytope newBoundPolytope)``."""
        if b is None or self._empty or b._empty:
            new._make_empty()
            return False
        if self._infinite and not b._infinite:
            new.set(b)
            return True
        if b._infinite:
            new.set(self)
            return True
        k = b._kind
        if k in (_SPHERE, _BOX):
            if self._intersect_bounds(b):
                tbox = BoundingBox()
                BoundingBox(self)._intersect_into(b if k == _BOX else BoundingBox(b), tbox)
                new.set(tbox)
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

    def _pick_point(self, x, y, z):
        """``intersect(Point3d, Point4d)``: ``(x, y, z, 0.0)`` inside, else None."""
        if self._empty:
            return None
        if self._infinite or self._intersect_point(x, y, z):
            return (x, y, z, 0.0)
        return None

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
