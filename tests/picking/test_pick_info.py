"""Java3D 1.4 PickInfo picking: BranchGroup / Locale pickAll, pickAllSorted, pickClosest, pickAny(mode, flags, shape)."""

import itertools

import pytest

from scenegraph import (
    BoundingSphere, BranchGroup, CapabilityNotSetException, Geometry, GeometryArray, IllegalArgumentException,
    IllegalStateException, IndexedGeometryArray, IndexedTriangleArray, Locale, PickBounds, PickConeRay, PickInfo,
    PickPoint, PickRay, PickSegment, Point3d, SceneGraphPath, Shape3D, Transform3D, TriangleArray, Vector3d,
    VirtualUniverse,
)

from conftest import at_z, triangle

DOWN = Vector3d(0, 0, -1)
GEOM = PickInfo.PICK_GEOMETRY
BOUNDS = PickInfo.PICK_BOUNDS
BASIC = PickInfo.SCENEGRAPHPATH | PickInfo.NODE | PickInfo.LOCAL_TO_VWORLD
GEOM_FLAGS = (PickInfo.CLOSEST_INTERSECTION_POINT, PickInfo.CLOSEST_DISTANCE, PickInfo.CLOSEST_GEOM_INFO,
              PickInfo.ALL_GEOM_INFO)

GEOMETRY_BITS = (Geometry.ALLOW_INTERSECT, GeometryArray.ALLOW_COORDINATE_READ, GeometryArray.ALLOW_COUNT_READ,
                 GeometryArray.ALLOW_FORMAT_READ)


def readable(shape, skip=None):
    """Set the bits PICK_GEOMETRY needs on ``shape`` and its geometries, and clear ``skip`` (most are set by
    default, as in Java3D 1.4)."""
    shape.setCapability(Shape3D.ALLOW_GEOMETRY_READ)
    if skip == Shape3D.ALLOW_GEOMETRY_READ:
        shape.clearCapability(skip)
    for g in shape.getAllGeometries():
        indexed = isinstance(g, IndexedGeometryArray)
        for bit in GEOMETRY_BITS + ((IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ,) if indexed else ()):
            g.setCapability(bit)
        if skip in GEOMETRY_BITS or (indexed and skip == IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ):
            g.clearCapability(skip)
    return shape


def ray(x=0.25, y=-0.5):
    return PickRay(Point3d(x, y, 0), DOWN)


@pytest.fixture
def live(scene):
    readable(scene.near)
    readable(scene.far)
    scene.locale.addBranchGraph(scene.root)
    return scene


def live_shape(shape, z=-5.0):
    root = BranchGroup()
    root.addChild(at_z(z, shape))
    Locale(VirtualUniverse()).addBranchGraph(root)
    return root


def test_constants_are_java3d_values():
    assert (PickInfo.PICK_BOUNDS, PickInfo.PICK_GEOMETRY) == (1, 2)
    assert [PickInfo.SCENEGRAPHPATH, PickInfo.NODE, PickInfo.LOCAL_TO_VWORLD, PickInfo.CLOSEST_INTERSECTION_POINT,
            PickInfo.CLOSEST_DISTANCE, PickInfo.CLOSEST_GEOM_INFO, PickInfo.ALL_GEOM_INFO] == [
        0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40]


def test_pick_closest_geometry_fills_every_requested_field(live):
    flags = BASIC | PickInfo.CLOSEST_INTERSECTION_POINT | PickInfo.CLOSEST_DISTANCE | PickInfo.CLOSEST_GEOM_INFO
    info = live.root.pickClosest(GEOM, flags, ray())
    assert isinstance(info, PickInfo)
    assert info.getNode() is live.near
    path = info.getSceneGraphPath()
    assert isinstance(path, SceneGraphPath) and path.getObject() is live.near and path.getLocale() is live.locale
    assert info.getLocalToVWorld().equals(live.near.getLocalToVworld())
    assert tuple(info.getClosestIntersectionPoint()) == pytest.approx((0.25, -0.5, 0.0))  # local coordinates
    assert info.getClosestDistance() == pytest.approx(5.0)
    (hit,) = info.getIntersectionInfos()
    assert isinstance(hit, PickInfo.IntersectionInfo)
    assert hit.getGeometryIndex() == 0
    assert hit.getGeometry() is live.near.getGeometry()
    assert hit.getVertexIndices() == [0, 1, 2]
    assert hit.getDistance() == pytest.approx(5.0)
    assert tuple(hit.getIntersectionPoint()) == pytest.approx((0.25, -0.5, 0.0))


def test_local_to_vworld_is_a_copy(live):
    info = live.root.pickClosest(GEOM, PickInfo.LOCAL_TO_VWORLD, ray())
    t = info.getLocalToVWorld()
    t.setIdentity()
    assert not live.near.getLocalToVworld().equals(t)
    assert info.get_local_to_vworld() is t  # both spellings, one value


def test_sorted_geometry_pick_orders_by_distance_and_fills_the_distance(live):
    infos = live.root.pickAllSorted(GEOM, PickInfo.NODE, ray())
    assert [i.getNode() for i in infos] == [live.near, live.far]
    assert [i.getClosestDistance() for i in infos] == pytest.approx([5.0, 10.0])  # Java adds CLOSEST_DISTANCE
    up = PickRay(Point3d(0.25, -0.5, -20), Vector3d(0, 0, 1))
    infos = live.root.pickAllSorted(GEOM, PickInfo.NODE, up)
    assert [i.getNode() for i in infos] == [live.far, live.near]
    assert [i.getClosestDistance() for i in infos] == pytest.approx([10.0, 15.0])
    assert live.root.pickClosest(GEOM, PickInfo.NODE, up).getNode() is live.far


def test_pick_all_geometry_keeps_walk_order_and_leaves_unrequested_fields_none(live):
    infos = live.root.pickAll(GEOM, PickInfo.NODE, ray())
    assert [i.getNode() for i in infos] == [live.far, live.near]
    for info in infos:
        assert info.getSceneGraphPath() is None
        assert info.getLocalToVWorld() is None
        assert info.getClosestIntersectionPoint() is None
        assert info.getClosestDistance() is None
        assert info.getIntersectionInfos() is None


@pytest.mark.parametrize("flags", [sum(c) for n in range(1, 6) for c in itertools.combinations(
    (PickInfo.SCENEGRAPHPATH, PickInfo.NODE, PickInfo.LOCAL_TO_VWORLD, PickInfo.CLOSEST_INTERSECTION_POINT,
     PickInfo.CLOSEST_DISTANCE), n)] + [PickInfo.CLOSEST_GEOM_INFO, PickInfo.ALL_GEOM_INFO,
                                        BASIC | PickInfo.ALL_GEOM_INFO])
def test_each_flag_combination_fills_exactly_its_fields(live, flags):
    (info,) = live.root.pickAll(GEOM, flags, PickSegment(Point3d(0.25, -0.5, 0), Point3d(0.25, -0.5, -7)))
    assert (info.getSceneGraphPath() is not None) == bool(flags & PickInfo.SCENEGRAPHPATH)
    assert (info.getNode() is live.near) == bool(flags & PickInfo.NODE)
    assert (info.getNode() is None) == (not flags & PickInfo.NODE)
    assert (info.getLocalToVWorld() is not None) == bool(flags & PickInfo.LOCAL_TO_VWORLD)
    assert (info.getClosestIntersectionPoint() is not None) == bool(flags & PickInfo.CLOSEST_INTERSECTION_POINT)
    assert (info.getClosestDistance() is not None) == bool(flags & PickInfo.CLOSEST_DISTANCE)
    geom_info = flags & (PickInfo.CLOSEST_GEOM_INFO | PickInfo.ALL_GEOM_INFO)
    assert (info.getIntersectionInfos() is not None) == bool(geom_info)
    if flags & PickInfo.CLOSEST_DISTANCE:
        assert info.getClosestDistance() == pytest.approx(5.0)


def test_no_flag_gives_no_pick_info(live):
    # Java creates a PickInfo only for a requested field: with none, every pick returns null
    for mode in (BOUNDS, GEOM):
        assert live.root.pickAll(mode, 0, ray()) is None
        assert live.root.pickAny(mode, 0, ray()) is None
    assert live.root.pickAllSorted(BOUNDS, 0, ray()) is None
    # ... except the sorted geometry picks, to which Java adds CLOSEST_DISTANCE
    info = live.root.pickClosest(GEOM, 0, ray())
    assert info.getClosestDistance() == pytest.approx(5.0) and info.getNode() is None


def two_triangles():
    """One TriangleArray: triangle 0 at z=0 and triangle 1 at z=1, both over the origin."""
    ta = TriangleArray(6, GeometryArray.COORDINATES)
    ta.setCoordinates(0, [-1, -1, 0, 1, -1, 0, 0, 1, 0, -1, -1, 1, 1, -1, 1, 0, 1, 1])
    return ta


def test_all_geom_info_lists_every_primitive_closest_first():
    shape = readable(Shape3D(two_triangles()))
    root = live_shape(shape, z=0.0)
    down = PickRay(Point3d(0, 0, 5), DOWN)
    info = root.pickClosest(GEOM, PickInfo.ALL_GEOM_INFO | PickInfo.CLOSEST_INTERSECTION_POINT, down)
    hits = info.getIntersectionInfos()
    assert [h.getVertexIndices() for h in hits] == [[3, 4, 5], [0, 1, 2]]
    assert [h.getDistance() for h in hits] == pytest.approx([4.0, 5.0])
    assert [tuple(h.getIntersectionPoint()) for h in hits] == [pytest.approx((0, 0, 1)), pytest.approx((0, 0, 0))]
    assert tuple(info.getClosestIntersectionPoint()) == pytest.approx((0, 0, 1))
    (closest,) = root.pickAny(GEOM, PickInfo.CLOSEST_GEOM_INFO, down).getIntersectionInfos()
    assert closest.getVertexIndices() == [3, 4, 5] and closest.getDistance() == pytest.approx(4.0)


def test_geometry_index_and_indexed_vertex_indices():
    plain = TriangleArray(3, GeometryArray.COORDINATES)
    plain.setCoordinates(0, [5, 5, 0, 6, 5, 0, 5, 6, 0])  # off the ray
    indexed = IndexedTriangleArray(4, GeometryArray.COORDINATES, 3)
    indexed.setCoordinates(0, [9, 9, 9, -1, -1, 0, 1, -1, 0, 0, 1, 0])
    indexed.setCoordinateIndices(0, [3, 1, 2])
    shape = Shape3D(plain)
    shape.addGeometry(indexed)
    readable(shape)
    root = live_shape(shape)
    info = root.pickClosest(GEOM, PickInfo.ALL_GEOM_INFO | PickInfo.NODE, ray(0, 0))
    (hit,) = info.getIntersectionInfos()
    assert hit.getGeometryIndex() == 1 and hit.getGeometry() is indexed
    assert hit.getVertexIndices() == [3, 1, 2]  # coordinate indices, as Java's indexCoord[i]


def test_geometry_mode_drops_shapes_whose_bounds_but_not_geometry_are_hit(live):
    corner = ray(0.9, 0.9)  # inside the triangles' bounds, outside the triangles
    assert [i.getNode() for i in live.root.pickAll(BOUNDS, PickInfo.NODE, corner)] == [live.far, live.near]
    assert live.root.pickAll(GEOM, PickInfo.NODE, corner) is None
    assert live.root.pickClosest(GEOM, PickInfo.NODE, corner) is None
    assert live.root.pickAny(GEOM, PickInfo.NODE, corner) is None


def test_bounds_mode_paths_and_sorting(live):
    infos = live.root.pickAllSorted(BOUNDS, PickInfo.SCENEGRAPHPATH, ray())
    assert [i.getSceneGraphPath().getObject() for i in infos] == [live.near, live.far]
    assert all(i.getNode() is None and i.getClosestDistance() is None for i in infos)
    closest = live.root.pickClosest(BOUNDS, PickInfo.SCENEGRAPHPATH | PickInfo.LOCAL_TO_VWORLD, ray())
    assert closest.getSceneGraphPath().getObject() is live.near
    assert closest.getLocalToVWorld().equals(live.near.getLocalToVworld())
    assert live.root.pickAny(BOUNDS, PickInfo.NODE, ray()).getNode() is live.far  # first in walk order
    # the same paths as the one-argument form
    old = live.root.pickAllSorted(ray())
    assert [p.getObject() for p in old] == [i.getSceneGraphPath().getObject() for i in infos]


def test_bounds_shape_with_geometry_mode(live):
    shape = PickBounds(BoundingSphere(Point3d(0, 0, -5), 0.5))
    (info,) = live.root.pickAll(GEOM, PickInfo.NODE, shape)
    assert info.getNode() is live.near


def test_locale_forms(live):
    infos = live.locale.pickAllSorted(GEOM, PickInfo.NODE | PickInfo.SCENEGRAPHPATH, ray())
    assert [i.getNode() for i in infos] == [live.near, live.far]
    assert infos[0].getSceneGraphPath().getLocale() is live.locale
    assert live.locale.pickClosest(GEOM, PickInfo.NODE, ray()).getNode() is live.near
    assert [i.getNode() for i in live.locale.pickAll(BOUNDS, PickInfo.NODE, ray())] == [live.far, live.near]
    assert live.locale.pickAny(GEOM, PickInfo.NODE, ray()).getNode() in (live.near, live.far)


def test_cone_closest_distance_is_from_the_start(live):
    cone = PickConeRay(Point3d(0, 0, 0), DOWN, 0.01)
    info = live.root.pickClosest(GEOM, PickInfo.CLOSEST_DISTANCE | PickInfo.NODE, cone)
    assert info.getNode() is live.near and info.getClosestDistance() == pytest.approx(5.0)


def test_scaled_shape_point_is_local_and_distance_virtual_world():
    shape = readable(Shape3D(triangle()))
    tg = at_z(-5, shape)
    t = Transform3D()
    t.setScale(2.0)
    t.setTranslation(Vector3d(0, 0, -5))
    tg.setTransform(t)
    root = BranchGroup()
    root.addChild(tg)
    Locale(VirtualUniverse()).addBranchGraph(root)
    info = root.pickClosest(GEOM, PickInfo.CLOSEST_INTERSECTION_POINT | PickInfo.CLOSEST_DISTANCE,
                            PickRay(Point3d(0.5, -1, 0), DOWN))
    assert tuple(info.getClosestIntersectionPoint()) == pytest.approx((0.25, -0.5, 0.0))
    assert info.getClosestDistance() == pytest.approx(5.0)


# -- argument errors ---------------------------------------------------------------------------------------------
def test_not_live_raises_illegal_state(scene):
    for name in ("pickAll", "pickAllSorted", "pickClosest", "pickAny"):
        with pytest.raises(IllegalStateException, match="BranchGroup.*live"):
            getattr(scene.root, name)(BOUNDS, PickInfo.NODE, ray())


def test_removed_locale_raises_illegal_state(live):
    live.universe.removeLocale(live.locale)
    with pytest.raises(IllegalStateException, match="Locale.pickAll"):
        live.locale.pickAll(BOUNDS, PickInfo.NODE, ray())


@pytest.mark.parametrize("mode", [0, 3, -1])
def test_bad_mode(live, mode):
    for root in (live.root, live.locale):
        with pytest.raises(IllegalArgumentException, match="PICK_BOUNDS or PickInfo.PICK_GEOMETRY"):
            root.pickAll(mode, PickInfo.NODE, ray())


def test_pick_point_with_geometry_mode(live):
    point = PickPoint(Point3d(0, 0, -5))
    with pytest.raises(IllegalArgumentException, match="PickPoint"):
        live.root.pickAny(GEOM, PickInfo.NODE, point)
    assert live.root.pickAny(BOUNDS, PickInfo.NODE, point).getNode() is live.near


def test_closest_and_all_geom_info_together(live):
    with pytest.raises(IllegalArgumentException, match="CLOSEST_GEOM_INFO and ALL_GEOM_INFO"):
        live.locale.pickClosest(GEOM, PickInfo.CLOSEST_GEOM_INFO | PickInfo.ALL_GEOM_INFO, ray())


@pytest.mark.parametrize("flag", GEOM_FLAGS)
def test_geometry_flags_with_bounds_mode_or_pick_bounds(live, flag):
    with pytest.raises(IllegalArgumentException, match="PICK_BOUNDS gives no"):
        live.root.pickAll(BOUNDS, PickInfo.NODE | flag, ray())
    shape = PickBounds(BoundingSphere(Point3d(0, 0, -5), 1))
    with pytest.raises(IllegalArgumentException, match="a PickBounds gives no"):
        live.root.pickAllSorted(GEOM, flag, shape)


def test_wrong_argument_types_and_counts(live):
    with pytest.raises(TypeError, match="takes a PickShape"):
        live.root.pickAll(GEOM, PickInfo.NODE, "ray")
    with pytest.raises(TypeError, match="mode must be an int"):
        live.root.pickAll("geometry", PickInfo.NODE, ray())
    with pytest.raises(TypeError, match=r"\(pickShape\) or \(mode, flags, pickShape\)"):
        live.root.pickAll(GEOM, ray())


@pytest.mark.parametrize("missing, name", [
    (Shape3D.ALLOW_GEOMETRY_READ, "Shape3D.ALLOW_GEOMETRY_READ"),
    (Geometry.ALLOW_INTERSECT, "Geometry.ALLOW_INTERSECT"),
    (GeometryArray.ALLOW_COORDINATE_READ, "GeometryArray.ALLOW_COORDINATE_READ"),
    (GeometryArray.ALLOW_COUNT_READ, "GeometryArray.ALLOW_COUNT_READ"),
    (GeometryArray.ALLOW_FORMAT_READ, "GeometryArray.ALLOW_FORMAT_READ"),
])
def test_geometry_mode_capabilities(missing, name):
    shape = Shape3D(triangle())
    shape.setName("target")
    readable(shape, skip=missing)
    root = live_shape(shape)
    for kind in ("pickAll", "pickAllSorted", "pickClosest", "pickAny"):
        with pytest.raises(CapabilityNotSetException, match=f"target.*needs {name}"):
            getattr(root, kind)(GEOM, PickInfo.NODE, ray())
    assert root.pickAll(BOUNDS, PickInfo.NODE, ray())[0].getNode() is shape  # bounds need none


def test_indexed_geometry_needs_coordinate_index_read():
    indexed = IndexedTriangleArray(3, GeometryArray.COORDINATES, 3)
    indexed.setCoordinates(0, [-1, -1, 0, 1, -1, 0, 0, 1, 0])
    indexed.setCoordinateIndices(0, [0, 1, 2])
    shape = readable(Shape3D(indexed), skip=IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ)
    root = live_shape(shape)
    with pytest.raises(CapabilityNotSetException, match="IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ"):
        root.pickAll(GEOM, PickInfo.NODE, ray())
    indexed2 = IndexedTriangleArray(3, GeometryArray.COORDINATES, 3)
    indexed2.setCoordinates(0, [-1, -1, 0, 1, -1, 0, 0, 1, 0])
    indexed2.setCoordinateIndices(0, [2, 0, 1])
    root2 = live_shape(readable(Shape3D(indexed2)))
    (hit,) = root2.pickClosest(GEOM, PickInfo.CLOSEST_GEOM_INFO, ray()).getIntersectionInfos()
    assert hit.getVertexIndices() == [2, 0, 1]
