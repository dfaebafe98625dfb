"""Java3D's ``Bounds``: what every bounding volume does (combine, intersect, transform, closestIntersection).

Private module of :mod:`scenegraph.bounds`, whose docstring (in :mod:`._bounds`)
describes the overload folding and the departures from Java3D.  The shape
classes live in :mod:`.sphere`, :mod:`.box` and :mod:`.polytope`; this module
holds their base class and the argument checks they share.
"""

from __future__ import annotations

import math

import numpy as np

from .._numbers import is_number as _is_number
from .._naming import JavaNames
from ..exceptions import IllegalArgumentException
from ..math.vecmath import Point3d, to_floats
from ._kernels import _BOX, _MAX, _MISSING, _POLYTOPE, _SPHERE, _sqrt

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


def _keyword_args(forms: str, args, kwargs, defaults: dict) -> tuple:
    """The two-argument constructor from keywords (``BoundingSphere(center=..., radius=...)``).

    ``defaults`` maps each keyword, in the Java argument order, to its default; any other
    keyword, or keywords mixed with positional arguments, raise ``TypeError`` naming ``forms``.
    """
    if set(kwargs) - set(defaults) or args:
        raise TypeError(
            f"{forms}; keywords: {', '.join(defaults)} (got {sorted(kwargs)} with {len(args)} positional)"
        )
    return tuple(kwargs.get(name, default) for name, default in defaults.items())


def _check_bounds_arg(value, what):
    if value is not None and not isinstance(value, Bounds):
        raise TypeError(f"{what}: expected a Bounds or None, got {_describe(value)}")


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

    def _intersect_bounds(self, b):
        """Java ``intersect(Bounds)``: False when either is empty, True when either is infinite,
        else the shape's :meth:`_meets_finite`."""
        if self._empty or b._empty:
            return False
        if self._infinite or b._infinite:
            return True
        return self._meets_finite(b)

    def _meets_finite(self, b):  # pragma: no cover - abstract
        raise NotImplementedError

    def _intersect_into(self, b, new):
        """Java ``intersect(Bounds, newBounds)``: ``new`` := this bounds meet ``b``; True when they meet.

        The empty and infinite cases are the same for every shape; the finite
        one is the shape's :meth:`_intersect_finite_into`.
        """
        if b is None or self._empty or b._empty:
            new._make_empty()
            return False
        if self._infinite and not b._infinite:
            new.set(b)
            return True
        if b._infinite:
            new.set(self)
            return True
        return self._intersect_finite_into(b, new)

    def _intersect_finite_into(self, b, new):  # pragma: no cover - abstract
        raise NotImplementedError

    def _pick_point(self, x, y, z):
        """``intersect(Point3d, Point4d)``: ``(x, y, z, 0.0)`` inside, else None.

        The box's and the polytope's form; the sphere's gives the distance to its centre.
        """
        if self._empty:
            return None
        if self._infinite or self._intersect_point(x, y, z):
            return (x, y, z, 0.0)
        return None

    #: Copy the shape's numbers (not its flags) from a bounds of the same kind; None: go through a copy.
    _copy_shape = None
    #: The Java3D class name used in messages.
    _java_class = "Bounds"

    def _transform_from(self, b, m):
        """``transform(Bounds, Transform3D)`` for a non-empty, finite ``b``.

        A sphere given a sphere, or a box given a box, takes its numbers and
        transforms them in place; otherwise a copy of ``b`` is transformed and
        this bounds is ``set`` from it, as Java3D does.

        Notes
        -----
        Differences from Java3D: when taking the numbers in place, the
        empty/infinite flags of this bounds are refreshed; Java3D keeps the
        old flags (an empty sphere stays "empty" although it received data).
        """
        k = b._kind
        if k not in (_SPHERE, _BOX, _POLYTOPE):
            raise IllegalArgumentException(
                f"{self._java_class}.transform: unsupported bounds type {type(b).__name__}"
            )
        if k == self._kind and self._copy_shape is not None:
            self._copy_shape(b)
            self._empty = False
            self._infinite = False
            self._transform_m(m)
            self._update()
        else:
            tmp = b.clone()
            tmp._transform_m(m)
            self.set(tmp)

    def _same_data(self, other):  # pragma: no cover - abstract
        raise NotImplementedError

    def _data_key(self):  # pragma: no cover - abstract
        raise NotImplementedError
