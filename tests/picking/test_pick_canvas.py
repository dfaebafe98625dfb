"""PickCanvas: a pixel of an off-screen canvas -> the pick shape through it, and the shape it hits."""

import math

import numpy as np
import pytest

from scenegraph import (
    BranchGroup, Canvas3D, GeometryArray, IllegalArgumentException, ImageComponent, ImageComponent2D,
    MouseEvent, PickCanvas, PickConeRay, PickCylinderRay, PickRay, PickTool, Shape3D, SimpleUniverse,
    TriangleArray, View,
)

SIZE = 32


def make_universe():
    """A SimpleUniverse with a 32x32 off-screen canvas; the eye at (0, 0, 2.41) looking down -z."""
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, SIZE, SIZE))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    return universe, canvas


def square(x0, y0, x1, y1, z=0.0):
    ta = TriangleArray(6, GeometryArray.COORDINATES)
    ta.setCoordinates(0, [x0, y0, z, x1, y0, z, x1, y1, z, x0, y0, z, x1, y1, z, x0, y1, z])
    return Shape3D(ta)


@pytest.fixture
def picked_scene():
    universe, canvas = make_universe()
    root = BranchGroup()
    centre, corner = square(-0.1, -0.1, 0.1, 0.1), square(-2, -2, 2, 2, z=-1.0)
    root.addChild(centre)
    root.addChild(corner)
    universe.addBranchGraph(root)
    return canvas, root, centre, corner


def test_default_tolerance_gives_a_cone_from_the_eye(picked_scene):
    canvas, root, centre, corner = picked_scene
    pc = PickCanvas(canvas, root)
    assert pc.getTolerance() == 2.0 and pc.getCanvas() is canvas
    pc.setShapeLocation(SIZE // 2, SIZE // 2 - 1)
    shape = pc.getPickShape()
    assert isinstance(shape, PickConeRay)
    assert tuple(shape.getOrigin()) == pytest.approx((0.0, 0.0, 2.414213562373095))
    assert tuple(shape.getDirection()) == pytest.approx((0.0, 0.0, -1.0), abs=1e-12)
    # spread = atan(2 pixels / eye-to-pixel distance), both in image-plate meters
    g = canvas._geometry()
    mpp = (g.window[1] - g.window[0]) / SIZE
    eye_z = g.eye[2]
    assert shape.getSpreadAngle() == pytest.approx(math.atan(2 * mpp / math.hypot(eye_z, 0.0)), rel=1e-6)


def test_centre_pixel_picks_the_centre_square_first(picked_scene):
    canvas, root, centre, corner = picked_scene
    pc = PickCanvas(canvas, root)
    pc.setMode(PickTool.GEOMETRY_INTERSECT_INFO)
    pc.setShapeLocation(SIZE // 2, SIZE // 2)
    result = pc.pickClosest()
    assert result.getObject() is centre
    assert result.getIntersection(0).getDistance() == pytest.approx(2.414, abs=0.01)
    assert [r.getObject() for r in pc.pickAllSorted()] == [centre, corner]


def test_corner_pixel_misses_the_centre_square(picked_scene):
    canvas, root, centre, corner = picked_scene
    pc = PickCanvas(canvas, root)
    pc.setMode(PickTool.GEOMETRY)
    pc.setShapeLocation(2, 2)
    assert [r.getObject() for r in pc.pickAll()] == [corner]


def test_mouse_event_and_zero_tolerance_ray(picked_scene):
    canvas, root, centre, corner = picked_scene
    pc = PickCanvas(canvas, root)
    pc.setTolerance(0.0)
    event = MouseEvent(canvas, MouseEvent.MOUSE_CLICKED, 0, 0, 5, 7, 1, False)
    pc.setShapeLocation(event)
    ray = pc.getPickShape()
    assert isinstance(ray, PickRay)
    origin, direction = (np.array(tuple(v)) for v in ray.get())
    # where the ray meets the corner square's plane (z = -1), projected by the canvas's own projection,
    # lands on Java's pixel location: x at the pixel's left edge, y at its lower edge (Java's height - 1 - y)
    t = (-1.0 - origin[2]) / direction[2]
    hit = np.append(origin + t * direction, 1.0)
    clip = canvas.getVworldProjection()[0]._m @ hit
    ndc = clip[:2] / clip[3]
    px, py = (ndc[0] + 1) / 2 * SIZE, (1 - ndc[1]) / 2 * SIZE
    assert (px, py) == pytest.approx((5.0, 8.0), abs=1e-6)
    assert pc.pickClosest().getObject() is corner


def test_tolerance_rules(picked_scene):
    canvas, root, _, _ = picked_scene
    pc = PickCanvas(canvas, root)
    with pytest.raises(IllegalArgumentException, match="setTolerance"):
        pc.setTolerance(-1.0)
    pc.setShapeLocation(3, 4)
    pc.setTolerance(0.0)  # redoes the last location as a ray
    assert isinstance(pc.getPickShape(), PickRay)


def test_parallel_projection_gives_a_cylinder(picked_scene):
    canvas, root, centre, _ = picked_scene
    canvas.getView().setProjectionPolicy(View.PARALLEL_PROJECTION)
    pc = PickCanvas(canvas, root)
    pc.setShapeLocation(SIZE // 2, SIZE // 2)
    shape = pc.getPickShape()
    assert isinstance(shape, PickCylinderRay) and shape.getRadius() > 0
    assert pc.pickClosest().getObject() is centre
