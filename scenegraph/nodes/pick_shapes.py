"""Java3D pick shapes (``javax.media.j3d.PickShape`` and subclasses): the regions picking tests against bounds.

PickRay, PickSegment, PickPoint, PickBounds, PickCylinderRay, PickCylinderSegment, PickConeRay and
PickConeSegment, with Java3D's constructors, ``set``/``get`` methods and the package-private
``intersect(Bounds, Point4d)`` each class uses to test a shape's world bounds (here ``_intersect(bounds)``
returning ``(hit, distance)``, distance None where Java leaves ``pickPos`` untouched).

Numbers are float64 (Java ``double``).  Points and vectors are accepted as any 3-sequence (Point3d,
Vector3d, tuple, ndarray); getters fill a given tuple and always return the value.

Differences from Java3D
-----------------------
* Java's ``BoundingPolytope`` edge test of the cylinders and cones walks only the edges ending at the first
  vertex (a loop bug); here every pair of polytope vertices whose midpoint lies on the polytope is tested,
  as its comment intends.
* A shape given a non-finite number raises IllegalArgumentException naming the call (Java stores it).
"""

from __future__ import annotations

import math

from .._naming import JavaNames
from ..bounds._bounds import Bounds
from ..bounds.box import BoundingBox
from ..bounds.polytope import BoundingPolytope
from ..bounds.sphere import BoundingSphere
from ..exceptions import IllegalArgumentException
from ..math.vecmath import Point3d, Vector3d
from ._pick_math import point_segment_sq, segment_segment_sq

__all__ = [
    "PickShape", "PickRay", "PickSegment", "PickPoint", "PickBounds", "PickCylinder", "PickCylinderRay",
    "PickCylinderSegment", "PickCone", "PickConeRay", "PickConeSegment",
]

_INF = math.inf
_EPSILON = 1.0e-6  # Bounds.EPSILON (PickCylinder.pointInPolytope)


def _vec3(value, what: str) -> tuple[float, float, float]:
    try:
        x, y, z = (float(v) for v in value)
    except (TypeError, ValueError):
        raise TypeError(f"{what}: expected 3 numbers (a Point3d/Vector3d or a 3-sequence), got {value!r}") from None
    if not all(math.isfinite(v) for v in (x, y, z)):
        raise IllegalArgumentException(f"{what}: non-finite value {(x, y, z)!r}")
    return (x, y, z)


def _number(value, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"{what}: expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise IllegalArgumentException(f"{what}: non-finite value {value!r}")
    return value


def _fill(out, values, cls):
    """Java getters that fill an argument: fill ``out`` when given; return it or a new ``cls``."""
    if out is None:
        return cls(*values)
    if hasattr(out, "set"):
        out.set(*values)
    else:
        out[0:3] = values
    return out


class PickShape(JavaNames):
    """Java3D ``PickShape`` (abstract): a region of the virtual world tested against bounds and geometry."""

    def __init__(self) -> None:
        if type(self) is PickShape or type(self) in _ABSTRACT:
            raise TypeError(f"{type(self).__name__} is abstract: use one of its subclasses")

    def _intersect(self, bounds: Bounds):  # pragma: no cover - abstract
        """Java ``intersect(Bounds, Point4d)``: ``(hit, distance or None)``."""
        raise NotImplementedError

    def _start(self) -> tuple[float, float, float]:  # pragma: no cover - abstract
        """Java ``getStartPoint()``."""
        raise NotImplementedError

    def _meets(self, bounds) -> bool:
        if bounds is None or bounds._empty:
            return False
        return self._intersect(bounds)[0]

    def __repr__(self) -> str:
        fields = ", ".join(f"{k.lstrip('_')}={v!r}" for k, v in vars(self).items())
        return f"{type(self).__name__}({fields})"


class PickRay(PickShape):
    """Java3D ``PickRay``: ``()``, ``(origin, direction)``; an infinite ray (origin and direction start at 0)."""

    def __init__(self, origin=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 0.0)) -> None:
        super().__init__()
        self.set(origin, direction)

    def set(self, origin, direction) -> None:
        """Java ``set(Point3d origin, Vector3d direction)``."""
        self._origin = _vec3(origin, "PickRay.set origin")
        self._direction = _vec3(direction, "PickRay.set direction")

    def get(self, origin=None, direction=None):
        """Java ``get(Point3d origin, Vector3d direction)``: fills the given tuples; returns ``(origin, direction)``."""
        return _fill(origin, self._origin, Point3d), _fill(direction, self._direction, Vector3d)

    def _start(self):
        return self._origin

    def _intersect(self, bounds):
        hit = bounds._pick_ray(*self._origin, *self._direction)
        return (False, None) if hit is None else (True, hit[3])


class PickSegment(PickShape):
    """Java3D ``PickSegment``: ``()``, ``(start, end)``; a line segment."""

    def __init__(self, start=(0.0, 0.0, 0.0), end=(0.0, 0.0, 0.0)) -> None:
        super().__init__()
        self.set(start, end)

    def set(self, start, end) -> None:
        """Java ``set(Point3d start, Point3d end)``."""
        self._start_pt = _vec3(start, "PickSegment.set start")
        self._end = _vec3(end, "PickSegment.set end")

    def get(self, start=None, end=None):
        """Java ``get(Point3d start, Point3d end)``: returns ``(start, end)``."""
        return _fill(start, self._start_pt, Point3d), _fill(end, self._end, Point3d)

    def _start(self):
        return self._start_pt

    def _intersect(self, bounds):
        hit = bounds._pick_segment(*self._start_pt, *self._end)
        return (False, None) if hit is None else (True, hit[3])


class PickPoint(PickShape):
    """Java3D ``PickPoint`` (deprecated in Java3D 1.4): ``()``, ``(location)``."""

    def __init__(self, location=(0.0, 0.0, 0.0)) -> None:
        super().__init__()
        self.set(location)

    def set(self, location) -> None:
        """Java ``set(Point3d location)``."""
        self._location = _vec3(location, "PickPoint.set location")

    def get(self, location=None):
        """Java ``get(Point3d location)``."""
        return _fill(location, self._location, Point3d)

    def _start(self):
        return self._location

    def _intersect(self, bounds):
        hit = bounds._pick_point(*self._location)
        return (False, None) if hit is None else (True, hit[3])


class PickBounds(PickShape):
    """Java3D ``PickBounds``: ``()``, ``(bounds)``; the Bounds object is kept by reference, as in Java."""

    def __init__(self, bounds: Bounds | None = None) -> None:
        super().__init__()
        self.set(bounds)

    def set(self, bounds: Bounds | None) -> None:
        """Java ``set(Bounds)``."""
        if bounds is not None and not isinstance(bounds, Bounds):
            raise TypeError(f"PickBounds.set takes a Bounds or None, got {type(bounds).__name__}")
        self._bounds = bounds

    def get(self) -> Bounds | None:
        """Java ``get()``: the Bounds object itself."""
        return self._bounds

    def _start(self):
        if self._bounds is None:
            return (0.0, 0.0, 0.0)
        return tuple(self._bounds.get_center())

    def _intersect(self, bounds):
        return (self._bounds is not None and bounds.intersect(self._bounds)), None


# -- cylinders and cones ---------------------------------------------------------------------------------------


class _Axis(PickShape):
    """Origin, direction and (for the segment forms) end, shared by the cylinders and the cones."""

    _segment = False

    def get_origin(self, origin=None):
        """Java ``getOrigin(Point3d)``."""
        return _fill(origin, self._origin, Point3d)

    def get_direction(self, direction=None):
        """Java ``getDirection(Vector3d)`` (for the segment forms: end - start)."""
        return _fill(direction, self._direction, Vector3d)

    def _start(self):
        return self._origin

    def _set_axis(self, origin, second, what: str) -> None:
        self._origin = _vec3(origin, f"{what} origin")
        if self._segment:
            self._end = _vec3(second, f"{what} end")
            self._direction = tuple(e - o for e, o in zip(self._end, self._origin))
        else:
            self._direction = _vec3(second, f"{what} direction")

    def get_end(self, end=None):
        """Java ``getEnd(Point3d)`` (segment forms)."""
        if not self._segment:
            raise AttributeError(f"{type(self).__name__} has no end (it is a ray)")
        return _fill(end, self._end, Point3d)

    def _axis_extent(self) -> float:
        return 1.0 if self._segment else _INF

    def _dist_sq(self, point):
        """Squared distance from ``point`` to the axis and the axis parameter of the closest point."""
        return point_segment_sq(point, self._origin, self._direction, self._axis_extent())

    def _edge_sq(self, a, b):
        return segment_segment_sq(self._origin, self._direction, self._axis_extent(), a, b)

    def _axis_hits(self, bounds) -> bool:
        if self._segment:
            return bounds._pick_segment(*self._origin, *self._end) is not None
        return bounds._pick_ray(*self._origin, *self._direction) is not None

    def _radius_at(self, t: float) -> float:  # pragma: no cover - abstract
        raise NotImplementedError

    def _within(self, sq: float, t: float, extra: float = 0.0) -> bool:
        r = self._radius_at(t) + extra
        return sq <= r * r

    def _intersect(self, bounds):
        """PickCylinderRay/Segment and PickConeRay/Segment ``intersect(Bounds, Point4d)``; no distance."""
        if bounds._infinite:
            return True, None
        if isinstance(bounds, BoundingSphere):
            sq, t = self._dist_sq((bounds._cx, bounds._cy, bounds._cz))
            return self._within(sq, t, bounds._r), None
        if isinstance(bounds, BoundingBox):
            return self._box(bounds), None
        if isinstance(bounds, BoundingPolytope):
            return self._polytope(bounds), None
        return False, None

    def _box(self, box) -> bool:
        lower = (box._lx, box._ly, box._lz)
        upper = (box._ux, box._uy, box._uz)
        center = tuple((lo + up) * 0.5 for lo, up in zip(lower, upper))
        sq, t = self._dist_sq(center)
        r = self._radius_at(t)
        box_r2 = sum((c - lo + r) ** 2 for c, lo in zip(center, lower))
        if sq > box_r2:
            return False
        if sq < r * r or self._axis_hits(box):
            return True
        for a, b in _box_edges(lower, upper):
            esq, et = self._edge_sq(a, b)
            if self._within(esq, et):
                return True
        return False

    def _polytope(self, ptope) -> bool:
        sphere = BoundingSphere(ptope)
        sq, t = self._dist_sq((sphere._cx, sphere._cy, sphere._cz))
        if not self._within(sq, t, sphere._r):
            return False
        if self._axis_hits(ptope):
            return True
        verts = [tuple(v) for v in ptope._verts]
        for i, a in enumerate(verts):
            for b in verts[i + 1:]:
                mid = tuple((p + q) * 0.5 for p, q in zip(a, b))
                if not _point_in_polytope(ptope, mid):
                    continue
                esq, et = self._edge_sq(a, b)
                if self._within(esq, et):
                    return True
        return False


class PickCylinder(_Axis):
    """Java3D ``PickCylinder`` (abstract): a cylinder of constant radius around a ray or a segment."""

    def get_radius(self) -> float:
        """Java ``getRadius()``."""
        return self._radius

    def _radius_at(self, t: float) -> float:
        return self._radius


class PickCylinderRay(PickCylinder):
    """Java3D ``PickCylinderRay``: ``()``, ``(origin, direction, radius)``; origin, direction 0 and radius 0 by default."""

    def __init__(self, origin=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 0.0), radius: float = 0.0) -> None:
        super().__init__()
        self.set(origin, direction, radius)

    def set(self, origin, direction, radius: float) -> None:
        """Java ``set(Point3d origin, Vector3d direction, double radius)``."""
        self._set_axis(origin, direction, "PickCylinderRay.set")
        self._radius = _number(radius, "PickCylinderRay.set radius")


class PickCylinderSegment(PickCylinder):
    """Java3D ``PickCylinderSegment``: ``()``, ``(start, end, radius)``."""

    _segment = True

    def __init__(self, start=(0.0, 0.0, 0.0), end=(0.0, 0.0, 0.0), radius: float = 0.0) -> None:
        super().__init__()
        self.set(start, end, radius)

    def set(self, start, end, radius: float) -> None:
        """Java ``set(Point3d start, Point3d end, double radius)``."""
        self._set_axis(start, end, "PickCylinderSegment.set")
        self._radius = _number(radius, "PickCylinderSegment.set radius")


class PickCone(_Axis):
    """Java3D ``PickCone`` (abstract): a cone from its origin; radius ``distance * tan(spreadAngle)``."""

    def get_spread_angle(self) -> float:
        """Java ``getSpreadAngle()`` (radians; PI/64 by default)."""
        return self._spread

    def _radius_at(self, t: float) -> float:
        d = self._direction
        distance = t * math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
        return distance * math.tan(self._spread)


class PickConeRay(PickCone):
    """Java3D ``PickConeRay``: ``()``, ``(origin, direction, spreadAngle)``; spread angle PI/64 by default."""

    def __init__(self, origin=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 0.0), spread_angle: float = math.pi / 64.0):
        super().__init__()
        self.set(origin, direction, spread_angle)

    def set(self, origin, direction, spread_angle: float) -> None:
        """Java ``set(Point3d origin, Vector3d direction, double spreadAngle)``."""
        self._set_axis(origin, direction, "PickConeRay.set")
        self._spread = _number(spread_angle, "PickConeRay.set spreadAngle")


class PickConeSegment(PickCone):
    """Java3D ``PickConeSegment``: ``()``, ``(origin, end, spreadAngle)``."""

    _segment = True

    def __init__(self, origin=(0.0, 0.0, 0.0), end=(0.0, 0.0, 0.0), spread_angle: float = math.pi / 64.0):
        super().__init__()
        self.set(origin, end, spread_angle)

    def set(self, origin, end, spread_angle: float) -> None:
        """Java ``set(Point3d origin, Point3d end, double spreadAngle)``."""
        self._set_axis(origin, end, "PickConeSegment.set")
        self._spread = _number(spread_angle, "PickConeSegment.set spreadAngle")


_ABSTRACT = (PickCylinder, PickCone, _Axis)


def _box_edges(lower, upper):
    lx, ly, lz = lower
    ux, uy, uz = upper
    return (
        ((ux, uy, uz), (lx, uy, uz)), ((lx, uy, uz), (lx, ly, uz)), ((lx, ly, uz), (ux, ly, uz)),
        ((ux, ly, uz), (ux, uy, uz)), ((lx, ly, lz), (lx, uy, lz)), ((lx, uy, lz), (ux, uy, lz)),
        ((ux, uy, lz), (ux, ly, lz)), ((ux, ly, lz), (lx, ly, lz)), ((lx, ly, lz), (lx, ly, uz)),
        ((lx, uy, lz), (lx, uy, uz)), ((ux, uy, lz), (ux, uy, uz)), ((ux, ly, lz), (ux, ly, uz)),
    )


def _point_in_polytope(ptope, point) -> bool:
    """Java ``PickCylinder.pointInPolytope`` (tolerance Bounds.EPSILON)."""
    x, y, z = point
    return all(x * p[0] + y * p[1] + z * p[2] + p[3] <= _EPSILON for p in ptope._planes)
