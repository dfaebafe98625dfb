"""Exact geometry picking: PickTool modes, PickResult, PickIntersection (distance, point, indices, interpolation)."""

import numpy as np
import pytest

from scenegraph import (
    BoundingBox, BoundingSphere, CapabilityNotSetException, Geometry, GeometryArray,
    IllegalArgumentException, IndexedQuadArray, IndexedTriangleStripArray, LineArray, Node, PickConeRay, PickCylinderRay,
    PickIntersection, PickPoint, PickRay, PickResult, PickTool, Point3d, PointArray, Shape3D, TransformGroup,
    TriangleFanArray, Vector3d,
)
from scenegraph.nodes import _pick_geometry

from conftest import at_z, triangle

DOWN = Vector3d(0, 0, -1)


def live_tool(scene, mode=PickTool.GEOMETRY_INTERSECT_INFO):
    scene.locale.addBranchGraph(scene.root)
    tool = PickTool(scene.root)
    tool.setMode(mode)
    return tool


def test_ray_hit_gives_distance_point_indices_and_interpolated_values(scene):
    tool = live_tool(scene)
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    result = tool.pickClosest()
    assert isinstance(result, PickResult) and result.getObject() is scene.near
    assert result.numIntersections() == 1
    hit = result.getIntersection(0)
    assert isinstance(hit, PickIntersection)
    assert hit.getDistance() == pytest.approx(5.0)
    assert tuple(hit.getPointCoordinatesVW()) == pytest.approx((0.0, 0.0, -5.0))
    assert tuple(hit.getPointCoordinates()) == pytest.approx((0.0, 0.0, 0.0))
    assert hit.getPrimitiveVertexIndices() == [0, 1, 2]
    assert [tuple(p) for p in hit.getPrimitiveCoordinatesVW()] == [(-1, -1, -5), (1, -1, -5), (0, 1, -5)]
    # (0, 0) = 0.25 a + 0.25 b + 0.5 c
    assert hit.get_interp_weights() == pytest.approx([0.25, 0.25, 0.5])
    assert tuple(hit.getPointNormal()) == pytest.approx((0.25, 0.25, 0.5))
    assert tuple(hit.getPointColor()) == pytest.approx((0.25, 0.25, 0.5, 1.0))
    assert tuple(hit.getPointTextureCoordinate(0)) == pytest.approx((0.5, 0.5, 0.0))
    assert hit.getClosestVertexIndex() == 2
    assert tuple(hit.getClosestVertexCoordinatesVW()) == (0.0, 1.0, -5.0)
    assert hit.getGeometryArrayIndex() == 0 and not hit.geometryIsIndexed()


def test_geometry_sorting_uses_the_primitive_distance(scene):
    # the big far triangle's bounds start nearer than the near triangle's, its geometry is farther
    big = triangle()
    big.setCoordinates(0, [-30, -30, 0, 30, -30, 0, 0, 30, 4.9])
    tilted = Shape3D(big)
    scene.root.addChild(at_z(-9, tilted))
    tool = live_tool(scene, PickTool.BOUNDS)
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    assert tool.pickClosest().getObject() is tilted  # bounds: its sphere reaches nearest
    tool.setMode(PickTool.GEOMETRY)
    assert tool.pickClosest().getObject() is scene.near
    tool.setMode(PickTool.GEOMETRY_INTERSECT_INFO)
    ordered = [r.getObject() for r in tool.pickAllSorted()]
    assert ordered[0] is scene.near and set(ordered) == {scene.near, scene.far, tilted}


def test_geometry_mode_drops_shapes_whose_bounds_only_are_hit(scene):
    tool = live_tool(scene, PickTool.BOUNDS)
    tool.setShapeRay(Point3d(0.9, 0.9, 0), DOWN)  # inside the bounds, outside the triangles
    assert len(tool.pickAll()) == 2
    tool.setMode(PickTool.GEOMETRY)
    assert tool.pickAll() is None and tool.pickAny() is None and tool.pickClosest() is None
    tool.setMode(PickTool.GEOMETRY_INTERSECT_INFO)
    assert tool.pickAllSorted() is None


def test_any_with_intersect_info_stops_at_first_primitive(scene):
    tool = live_tool(scene)
    tool.setShapeSegment(Point3d(0, 0, 0), Point3d(0, 0, -20))
    result = tool.pickAny()
    assert result.getFirstPickEnable() and result.numIntersections() == 1


def test_segment_stops_at_its_end(scene):
    tool = live_tool(scene)
    tool.setShapeSegment(Point3d(0, 0, 0), Point3d(0, 0, -7))
    assert [r.getObject() for r in tool.pickAll()] == [scene.near]


def test_cylinder_and_cone_reach_an_edge_the_axis_misses(scene):
    tool = live_tool(scene)
    tool.setShapeCylinderRay(Point3d(1.2, -1.0, 0), DOWN, 0.3)  # 0.2 right of corner (1,-1)
    hit = tool.pickClosest().getIntersection(0)
    assert tuple(hit.getPointCoordinatesVW()) == pytest.approx((1.0, -1.0, -5.0))
    assert hit.getDistance() == pytest.approx(5.0)
    tool.setShapeCylinderRay(Point3d(1.2, -1.0, 0), DOWN, 0.1)
    assert tool.pickAll() is None
    tool.setShapeConeRay(Point3d(1.2, -1.0, 0), DOWN, 0.05)  # tan(0.05)*5 = 0.25 > 0.2
    assert tool.pickClosest().getObject() is scene.near


def test_pick_bounds_on_geometry(scene):
    tool = live_tool(scene)
    tool.setShapeBounds(BoundingSphere(Point3d(0, 0, -5.5), 0.6), Point3d(0, 0, 0))
    assert [r.getObject() for r in tool.pickAll()] == [scene.near]
    tool.setShapeBounds(BoundingSphere(Point3d(0.9, 0.9, -5), 0.3), Point3d(0, 0, 0))  # in bounds, off triangle
    assert tool.pickAll() is None
    tool.setShapeBounds(BoundingBox(Point3d(-0.1, -0.1, -11), Point3d(0.1, 0.1, -9)), Point3d(0, 0, 0))
    assert [r.getObject() for r in tool.pickAll()] == [scene.far]


def test_indexed_quads_report_their_four_indices():
    quads = IndexedQuadArray(5, GeometryArray.COORDINATES, 4)
    quads.setCoordinates(0, [9, 9, 9, -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0])
    quads.setCoordinateIndices(0, [1, 2, 3, 4])
    data = _pick_geometry.primitives(quads)
    hits = _pick_geometry.intersect(data, np.eye(4), PickRay(Point3d(-0.5, 0.5, 1), Vector3d(0, 0, -2)))
    assert len(hits) == 1 and hits[0].distance == pytest.approx(1.0)  # t = 0.5 of a length-2 direction
    assert list(data["coord_index"][data["corners"][hits[0].row]]) == [1, 2, 3, 4]
    assert list(data["vertex_index"][data["corners"][hits[0].row]]) == [0, 1, 2, 3]
    assert hits[0].weights @ data["coords"][data["corners"][0]] == pytest.approx([-0.5, 0.5, 0.0])


def test_strips_and_fans_are_split_as_drawn():
    strip = IndexedTriangleStripArray(4, GeometryArray.COORDINATES, 4, [4])
    strip.setCoordinates(0, [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0])
    strip.setCoordinateIndices(0, [0, 1, 2, 3])
    data = _pick_geometry.primitives(strip)
    hits = _pick_geometry.intersect(data, np.eye(4), PickRay(Point3d(0.8, 0.8, 1), DOWN))
    assert [list(data["coord_index"][data["corners"][h.row]]) for h in hits] == [[2, 1, 3]]
    fan = TriangleFanArray(4, GeometryArray.COORDINATES, [4])
    fan.setCoordinates(0, [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0])
    data = _pick_geometry.primitives(fan)
    hits = _pick_geometry.intersect(data, np.eye(4), PickRay(Point3d(0.2, 0.8, 1), DOWN))
    assert [list(data["corners"][h.row]) for h in hits] == [[0, 2, 3]]


def test_lines_and_points_on_the_ray():
    lines = LineArray(2, GeometryArray.COORDINATES)
    lines.setCoordinates(0, [-1, 0, 0, 1, 0, 0])
    data = _pick_geometry.primitives(lines)
    (hit,) = _pick_geometry.intersect(data, np.eye(4), PickRay(Point3d(0.5, 0, 3), DOWN))
    assert hit.distance == pytest.approx(3.0) and hit.weights == pytest.approx([0.25, 0.75])
    assert _pick_geometry.intersect(data, np.eye(4), PickRay(Point3d(0.5, 0.01, 3), DOWN)) == []
    assert len(_pick_geometry.intersect(data, np.eye(4), PickCylinderRay(Point3d(0.5, 0.01, 3), DOWN, 0.02))) == 1
    points = PointArray(2, GeometryArray.COORDINATES)
    points.setCoordinates(0, [0, 0, 0, 2, 0, 0])
    data = _pick_geometry.primitives(points)
    hits = _pick_geometry.intersect(data, np.eye(4), PickConeRay(Point3d(2.05, 0, 1), DOWN, 0.1))
    assert [h.row for h in hits] == [1]


def test_bad_mode_and_missing_shape_raise_illegal_argument(scene):
    tool = PickTool(scene.root)
    with pytest.raises(IllegalArgumentException, match="setMode"):
        tool.setMode(0x300)
    assert tool.getMode() == PickTool.BOUNDS
    with pytest.raises(IllegalArgumentException, match="no pick shape"):
        tool.pickAll()
    with pytest.raises(TypeError, match="BranchGroup or a Locale"):
        PickTool(Shape3D())


def test_pick_point_has_no_geometry_intersection(scene):
    tool = live_tool(scene, PickTool.GEOMETRY)
    tool.setShape(PickPoint(Point3d(0, 0, -5)), Point3d(0, 0, -5))
    with pytest.raises(IllegalArgumentException, match="PickPoint"):
        tool.pickAll()


def test_geometry_mode_needs_allow_intersect(scene):
    scene.near.getGeometry().clearCapability(Geometry.ALLOW_INTERSECT)
    tool = live_tool(scene, PickTool.GEOMETRY)
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_INTERSECT"):
        tool.pickAll()


def test_intersect_info_needs_coordinate_read(scene):
    scene.near.getGeometry().clearCapability(GeometryArray.ALLOW_COORDINATE_READ)
    tool = live_tool(scene)
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_COORDINATE_READ"):
        tool.pickAll()


def test_set_capabilities_sets_java3d_bits():
    shape = Shape3D(triangle())
    ga = shape.getGeometry()
    for bit in (Geometry.ALLOW_INTERSECT, GeometryArray.ALLOW_COORDINATE_READ, GeometryArray.ALLOW_NORMAL_READ):
        ga.clearCapability(bit)
    shape.clearCapability(Shape3D.ALLOW_GEOMETRY_READ)
    PickTool.setCapabilities(shape, PickTool.INTERSECT_TEST)
    assert ga.getCapability(Geometry.ALLOW_INTERSECT) and not ga.getCapability(GeometryArray.ALLOW_COORDINATE_READ)
    assert not shape.getCapability(Shape3D.ALLOW_GEOMETRY_READ)
    PickTool.setCapabilities(shape, PickTool.INTERSECT_COORD)
    assert ga.getCapability(GeometryArray.ALLOW_COORDINATE_READ) and shape.getCapability(Shape3D.ALLOW_GEOMETRY_READ)
    assert not ga.getCapability(GeometryArray.ALLOW_NORMAL_READ)
    PickTool.setCapabilities(shape, PickTool.INTERSECT_FULL)
    assert ga.getCapability(GeometryArray.ALLOW_NORMAL_READ)
    with pytest.raises(IllegalArgumentException, match="improper level"):
        PickTool.setCapabilities(shape, 7)
    with pytest.raises(IllegalArgumentException, match="improper node type"):
        PickTool.setCapabilities(TransformGroup(), PickTool.INTERSECT_TEST)


def test_pick_result_get_node_walks_the_path(scene):
    scene.tg_near.setCapability(Node.ENABLE_PICK_REPORTING)
    scene.root.setCapability(Node.ENABLE_PICK_REPORTING)
    tool = live_tool(scene, PickTool.BOUNDS)
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    result = tool.pickClosest()
    assert result.getNode(PickResult.SHAPE3D) is scene.near
    assert result.getNode(PickResult.TRANSFORM_GROUP) is scene.tg_near
    assert result.getNode(PickResult.BRANCH_GROUP) is scene.root
    assert result.getNode(PickResult.GROUP) is scene.tg_near
    assert result.getNode(PickResult.LINK) is None
    assert result.getLocalToVworld()._m[2, 3] == -5.0
    assert result.getSceneGraphPath().getObject() is scene.near
    close = result.getClosestIntersection(Point3d(0, 0, -5))
    assert close.getDistance() == pytest.approx(5.0)


def test_locale_tool(scene):
    scene.locale.addBranchGraph(scene.root)
    tool = PickTool(scene.locale)
    assert tool.getLocale() is scene.locale and tool.getBranchGroup() is None
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    assert tool.pickClosest().getObject() is scene.near



def test_a_changed_geometry_is_picked_anew(scene):
    geometry = scene.near.getGeometry()
    geometry.setCapability(GeometryArray.ALLOW_COORDINATE_WRITE)
    tool = live_tool(scene)
    tool.setShapeRay(Point3d(0, 0, 0), DOWN)
    assert tool.pickClosest().getIntersection(0).getDistance() == pytest.approx(5.0)
    geometry.setCoordinates(0, [-1, -1, 1, 1, -1, 1, 0, 1, 1])  # one unit nearer
    assert tool.pickClosest().getIntersection(0).getDistance() == pytest.approx(4.0)
