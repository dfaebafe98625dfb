"""Java3D pick shapes: constructors, getters, and their intersect(Bounds) rules."""

import math

import pytest

from scenegraph import (
    BoundingBox, BoundingPolytope, BoundingSphere, IllegalArgumentException, PickBounds, PickCone, PickConeRay,
    PickConeSegment, PickCylinder, PickCylinderRay, PickCylinderSegment, PickPoint, PickRay, PickSegment,
    PickShape, Point3d, Vector3d,
)


def test_defaults_match_java3d():
    o, d = PickRay().get()
    assert tuple(o) == (0.0, 0.0, 0.0) and tuple(d) == (0.0, 0.0, 0.0)
    assert PickConeRay().getSpreadAngle() == math.pi / 64.0
    assert PickCylinderRay().getRadius() == 0.0
    assert PickBounds().get() is None


def test_getters_fill_their_argument_and_return_it():
    ray = PickRay(Point3d(1, 2, 3), Vector3d(0, 0, -1))
    origin, direction = Point3d(), Vector3d()
    got = ray.get(origin, direction)
    assert got[0] is origin and tuple(origin) == (1.0, 2.0, 3.0) and tuple(direction) == (0.0, 0.0, -1.0)
    seg = PickCylinderSegment(Point3d(0, 0, 0), Point3d(0, 0, -4), 0.5)
    assert tuple(seg.getEnd()) == (0.0, 0.0, -4.0)
    assert tuple(seg.getDirection()) == (0.0, 0.0, -4.0)
    cone = PickConeSegment(Point3d(1, 0, 0), Point3d(1, 0, -2), 0.25)
    assert cone.getSpreadAngle() == 0.25 and tuple(cone.getOrigin()) == (1.0, 0.0, 0.0)
    bounds = BoundingSphere()
    assert PickBounds(bounds).get() is bounds  # kept by reference, as in Java


def test_set_replaces_the_values():
    seg = PickSegment()
    seg.set(Point3d(1, 1, 1), Point3d(2, 2, 2))
    assert [tuple(p) for p in seg.get()] == [(1.0, 1.0, 1.0), (2.0, 2.0, 2.0)]
    point = PickPoint(Point3d(3, 0, 0))
    assert tuple(point.get()) == (3.0, 0.0, 0.0)


def test_abstract_classes_and_bad_input():
    for cls in (PickShape, PickCylinder, PickCone):
        with pytest.raises(TypeError, match="abstract"):
            cls()
    with pytest.raises(TypeError, match="PickRay.set origin"):
        PickRay("abc", (0, 0, 1))
    with pytest.raises(IllegalArgumentException, match="PickConeRay.set spreadAngle"):
        PickConeRay((0, 0, 0), (0, 0, 1), float("nan"))
    with pytest.raises(TypeError, match="PickBounds.set"):
        PickBounds("sphere")


def _box():
    return BoundingBox(Point3d(-1, -1, -6), Point3d(1, 1, -4))


def test_ray_and_segment_give_the_bounds_distance():
    ray = PickRay(Point3d(0, 0, 0), Vector3d(0, 0, -1))
    assert ray._intersect(_box()) == (True, 4.0)
    assert ray._intersect(BoundingSphere(Point3d(0, 0, -5), 1.0)) == (True, 4.0)
    assert PickRay(Point3d(0, 0, 0), Vector3d(0, 0, 1))._intersect(_box())[0] is False
    assert PickSegment(Point3d(0, 0, 0), Point3d(0, 0, -3))._intersect(_box())[0] is False
    hit, dist = PickSegment(Point3d(0, 0, 0), Point3d(0, 0, -10))._intersect(_box())
    assert hit and dist == 4.0
    assert PickPoint(Point3d(0, 0, -5))._intersect(_box()) == (True, 0.0)
    assert PickPoint(Point3d(0, 0, -5.5))._intersect(BoundingSphere(Point3d(0, 0, -5), 1.0)) == (True, 0.5)


def test_pick_bounds_uses_bounds_intersect():
    assert PickBounds(BoundingSphere(Point3d(0, 0, -3.5), 0.6))._intersect(_box()) == (True, None)
    assert PickBounds(BoundingSphere(Point3d(0, 0, -3.0), 0.6))._intersect(_box()) == (False, None)


@pytest.mark.parametrize("bounds", [
    BoundingSphere(Point3d(0, 0, -5), 1.0),
    BoundingBox(Point3d(-1, -1, -6), Point3d(1, 1, -4)),
    BoundingPolytope(BoundingBox(Point3d(-1, -1, -6), Point3d(1, 1, -4))),
])
def test_cylinder_reaches_bounds_its_axis_misses(bounds):
    # axis 1.3 to the side of the region: met with radius 0.5, not with radius 0.2
    start, direction = Point3d(1.3, 0, 0), Vector3d(0, 0, -1)
    assert PickCylinderRay(start, direction, 0.5)._intersect(bounds)[0]
    assert not PickCylinderRay(start, direction, 0.2)._intersect(bounds)[0]
    assert PickCylinderSegment(start, Point3d(1.3, 0, -10), 0.5)._intersect(bounds)[0]
    assert not PickCylinderSegment(start, Point3d(1.3, 0, -2), 0.5)._intersect(bounds)[0]


@pytest.mark.parametrize("bounds", [
    BoundingSphere(Point3d(0, 0, -5), 1.0),
    BoundingBox(Point3d(-1, -1, -6), Point3d(1, 1, -4)),
    BoundingPolytope(BoundingBox(Point3d(-1, -1, -6), Point3d(1, 1, -4))),
])
def test_cone_radius_grows_with_distance(bounds):
    # 1.3 to the side at distance ~4-5: tan(0.1) * 4 = 0.40 reaches (gap 0.3), tan(0.02) * 4 = 0.08 does not
    start, direction = Point3d(1.3, 0, 0), Vector3d(0, 0, -1)
    assert PickConeRay(start, direction, 0.1)._intersect(bounds)[0]
    assert not PickConeRay(start, direction, 0.02)._intersect(bounds)[0]
    assert PickConeSegment(start, Point3d(1.3, 0, -10), 0.1)._intersect(bounds)[0]
