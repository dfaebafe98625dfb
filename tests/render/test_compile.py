"""The compile seam: live graph -> DrawItems, kept current by FrameDiffs (pure, no GL)."""

import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    ColoringAttributes,
    GeometryArray,
    Group,
    Link,
    Locale,
    PolygonAttributes,
    RenderingAttributes,
    Shape3D,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    TransparencyAttributes,
    TriangleArray,
    VirtualUniverse,
)
from scenegraph.render.extract import SceneExtractor, resolve_appearance


def tri():
    geom = TriangleArray(3, GeometryArray.COORDINATES)
    geom.set_capability(GeometryArray.ALLOW_COORDINATE_WRITE)
    geom.set_coordinates(0, [0, 0, 0, 1, 0, 0, 0, 1, 0])
    return geom


def moved_to(x):
    t = Transform3D()
    t.set_translation([x, 0, 0])
    return t


def writable_tg(x=0.0):
    tg = TransformGroup(moved_to(x))
    tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    return tg


@pytest.fixture
def world():
    universe = VirtualUniverse()
    locale = Locale(universe)
    root = BranchGroup()
    for cap in (Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE):
        root.set_capability(cap)
    return universe, locale, root


def test_first_sync_adds_every_instance_with_world_matrix(world):
    universe, locale, root = world
    tg = writable_tg(2.0)
    shape = Shape3D(tri())
    tg.add_child(shape)
    root.add_child(tg)
    root.add_child(Shape3D(tri()))
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    diff = compiler.sync()
    assert len(diff.added) == 2 and not diff.removed and not diff.moved
    item = compiler.items[(id(shape),)]
    assert item.world[0, 3] == 2.0 and item.visible and item.geometries == [shape._geometries[0]]
    assert compiler.sync().is_empty()


def test_moving_a_transform_group_moves_only_its_subtree(world):
    universe, locale, root = world
    tgs = []
    for i in range(50):
        tg = writable_tg(i)
        tg.add_child(Shape3D(tri()))
        root.add_child(tg)
        tgs.append(tg)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    tgs[7].set_transform(moved_to(100.0))
    diff = compiler.sync()
    assert [i.shape for i in diff.moved] == [tgs[7]._children[0]]
    assert diff.moved[0].world[0, 3] == 100.0
    assert not diff.added and not diff.removed and not diff.restyled


def test_nested_transforms_compose(world):
    universe, locale, root = world
    outer, inner = writable_tg(1.0), writable_tg(10.0)
    shape = Shape3D(tri())
    inner.add_child(shape)
    outer.add_child(inner)
    root.add_child(outer)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    assert compiler.items[(id(shape),)].world[0, 3] == 11.0
    outer.set_transform(moved_to(5.0))
    diff = compiler.sync()
    assert diff.moved[0].world[0, 3] == 15.0


def test_switch_flip_only_toggles_visibility(world):
    universe, locale, root = world
    sw = Switch(0)
    sw.set_capability(Switch.ALLOW_SWITCH_WRITE)
    a, b = Shape3D(tri()), Shape3D(tri())
    sw.add_child(a)
    sw.add_child(b)
    root.add_child(sw)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    first = compiler.sync()
    assert {i.shape: i.visible for i in first.added} == {a: True, b: False}
    sw.set_which_child(1)
    diff = compiler.sync()
    assert {i.shape: i.visible for i in diff.visibility} == {a: False, b: True}
    assert not diff.added and not diff.removed and not diff.moved


def test_shared_group_is_drawn_once_per_link(world):
    universe, locale, root = world
    sg = SharedGroup()
    shape = Shape3D(tri())
    sg.add_child(shape)
    left, right = writable_tg(-1), writable_tg(1)
    l1, l2 = Link(sg), Link(sg)
    left.add_child(l1)
    right.add_child(l2)
    root.add_child(left)
    root.add_child(right)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    worlds = {k: i.world[0, 3] for k, i in compiler.items.items()}
    assert worlds == {(id(l1), id(shape)): -1.0, (id(l2), id(shape)): 1.0}
    right.set_transform(moved_to(3))
    diff = compiler.sync()
    assert [i.key for i in diff.moved] == [(id(l2), id(shape))]


def test_attach_and_detach_live_branch_touch_only_it(world):
    universe, locale, root = world
    root.add_child(Shape3D(tri()))
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    bg = BranchGroup()
    bg.set_capability(BranchGroup.ALLOW_DETACH)
    new_shape = Shape3D(tri())
    bg.add_child(new_shape)
    root.add_child(bg)
    diff = compiler.sync()
    assert [i.shape for i in diff.added] == [new_shape] and not diff.removed
    bg.detach()
    diff = compiler.sync()
    assert diff.removed == [(id(new_shape),)] and not diff.added
    assert len(compiler.items) == 1


def test_branch_attached_and_detached_between_syncs_is_invisible_to_backend(world):
    universe, locale, root = world
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    bg = BranchGroup()
    bg.set_capability(BranchGroup.ALLOW_DETACH)
    bg.add_child(Shape3D(tri()))
    root.add_child(bg)
    bg.detach()
    assert compiler.sync().is_empty()


def test_locale_branch_graphs_come_and_go(world):
    universe, locale, root = world
    compiler = SceneExtractor(universe)
    compiler.sync()
    root.set_capability(BranchGroup.ALLOW_DETACH)
    root.add_child(Shape3D(tri()))
    locale.add_branch_graph(root)
    assert len(compiler.sync().added) == 1
    locale.remove_branch_graph(root)
    assert len(compiler.sync().removed) == 1
    other = VirtualUniverse()
    Locale(other).add_branch_graph(BranchGroup())  # another universe: not ours
    assert compiler.sync().is_empty()


def test_relinking_replaces_instances(world):
    universe, locale, root = world
    first, second = SharedGroup(), SharedGroup()
    a, b = Shape3D(tri()), Shape3D(tri())
    first.add_child(a)
    second.add_child(b)
    link = Link(first)
    link.set_capability(Link.ALLOW_SHARED_GROUP_WRITE)
    root.add_child(link)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    link.set_shared_group(second)
    diff = compiler.sync()
    assert diff.removed == [(id(link), id(a))] and [i.shape for i in diff.added] == [b]


def test_geometry_change_restyles_its_users_only(world):
    universe, locale, root = world
    shared, alone = tri(), tri()
    users = [Shape3D(shared), Shape3D(shared)]
    other = Shape3D(alone)
    for s in (*users, other):
        root.add_child(s)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    shared.set_coordinates(0, [0, 0, 0, 2, 0, 0, 0, 2, 0])
    diff = compiler.sync()
    assert {i.shape for i in diff.restyled} == set(users)


def test_appearance_changes_restyle(world):
    universe, locale, root = world
    coloring = ColoringAttributes()
    coloring.set_capability(ColoringAttributes.ALLOW_COLOR_WRITE)
    appearance = Appearance()
    appearance.set_coloring_attributes(coloring)
    shape = Shape3D(tri(), appearance)
    shape.set_capability(Shape3D.ALLOW_APPEARANCE_WRITE)
    root.add_child(shape)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    coloring.set_color(1, 0, 0)
    diff = compiler.sync()
    assert [i.appearance.color for i in diff.restyled] == [(1.0, 0.0, 0.0)]
    shape.set_appearance(None)
    diff = compiler.sync()
    assert [i.appearance.color for i in diff.restyled] == [(1.0, 1.0, 1.0)]
    coloring.set_color(0, 1, 0)  # no longer used by any shape
    assert compiler.sync().is_empty()


def test_resolve_appearance_defaults_and_rules():
    assert resolve_appearance(None).color == (1.0, 1.0, 1.0)
    ap = Appearance()
    ap.set_coloring_attributes(ColoringAttributes(0.5, 0.25, 1.0, ColoringAttributes.SHADE_FLAT))
    ra = RenderingAttributes()
    ra.set_ignore_vertex_colors(True)
    ra.set_visible(False)
    ap.set_rendering_attributes(ra)
    ap.set_polygon_attributes(PolygonAttributes(PolygonAttributes.POLYGON_LINE, PolygonAttributes.CULL_NONE, 0.0))
    ap.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.SCREEN_DOOR, 0.5))
    r = resolve_appearance(ap)
    assert r.color == (0.5, 0.25, 1.0) and not r.use_vertex_colors and not r.visible
    assert r.cull == PolygonAttributes.CULL_NONE and r.polygon_mode == PolygonAttributes.POLYGON_LINE
    assert r.transparency == 0.0  # SCREEN_DOOR does not blend
    ap.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.5))
    assert resolve_appearance(ap).transparency == 0.5


def test_compiler_stops_watching_when_closed(world):
    universe, locale, root = world
    tg = writable_tg()
    tg.add_child(Shape3D(tri()))
    root.add_child(tg)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    compiler.close()
    tg.set_transform(moved_to(4))
    assert compiler.sync().is_empty()


# -- the render contract: what the seam and the backend read ---------------------------------------------
def test_render_arrays_gives_the_drawable_arrays_of_plain_and_indexed_geometry():
    import numpy as np

    from scenegraph import IndexedQuadArray, PointArray, QuadArray

    quad = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
    quad.set_coordinates(0, [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0])
    quad.set_colors(0, [1, 0, 0] * 4)
    data = quad.render_arrays()
    assert data["kind"] == "polygon" and data["quads"] and data["vertex_map"] is None
    assert data["primitives"].tolist() == [[0, 1, 2], [0, 2, 3]] and data["texcoord_map"] == ()
    assert data["arrays"]["coords"].shape == (4, 3) and data["arrays"]["colors"].shape == (4, 3)
    assert data["arrays"]["normals"] is None and data["arrays"]["texcoords"] == []

    indexed = IndexedQuadArray(4, GeometryArray.COORDINATES, 8)
    indexed.set_coordinates(0, [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0])
    indexed.set_coordinate_indices(0, [0, 1, 2, 3, 3, 2, 1, 0])
    data = indexed.render_arrays()
    assert data["quads"] and len(data["arrays"]["coords"]) == 4  # the vertex array kept whole
    expanded = data["arrays"]["coords"][data["vertex_map"]]
    np.testing.assert_array_equal(expanded[data["primitives"][2]], [[0, 1, 0], [1, 1, 0], [1, 0, 0]])

    points = PointArray(2, GeometryArray.COORDINATES)
    points.set_coordinates(0, [0, 0, 0, 1, 1, 1])
    data = points.render_arrays()
    assert data["kind"] == "point" and not data["quads"] and data["primitives"].tolist() == [0, 1]


def test_the_seam_reads_a_live_graph_whose_read_capabilities_are_all_off(world):
    # the render contract is Java3D's retained-side read: no capability bit is needed to draw
    universe, locale, root = world
    appearance = Appearance()
    appearance.set_coloring_attributes(ColoringAttributes(0.2, 0.4, 0.6, ColoringAttributes.SHADE_FLAT))
    appearance.set_polygon_attributes(PolygonAttributes(PolygonAttributes.POLYGON_LINE,
                                                        PolygonAttributes.CULL_NONE, 0.0))
    switch = Switch(0)
    link_target = SharedGroup()
    link_target.add_child(Shape3D(tri(), appearance))
    switch.add_child(Link(link_target))
    tg = TransformGroup(moved_to(3.0))
    tg.add_child(switch)
    root.add_child(tg)
    for node in (tg, switch, appearance):
        for bit in range(64):
            if node.get_capability(bit):
                node.clear_capability(bit)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    (item,) = compiler.sync().added
    assert item.world[0, 3] == 3.0 and item.visible
    assert item.appearance.color == pytest.approx((0.2, 0.4, 0.6)) and item.appearance.flat
    assert item.appearance.polygon_mode == PolygonAttributes.POLYGON_LINE and item.appearance.cull == 0
    compiler.close()


def test_background_for_picks_the_background_a_camera_sees(world):
    import numpy as np

    from scenegraph import Background, BoundingSphere, Color3f, Point3d
    from scenegraph.render.data import CameraData

    universe, locale, root = world
    background = Background(Color3f(0.1, 0.2, 0.3))
    background.set_application_bounds(BoundingSphere(Point3d(0, 0, 0), 10.0))
    root.add_child(background)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    near = CameraData("perspective", 1.0, 1.0, 1.0, 1.0, 0.1, 10.0, np.eye(4), 8, 8, activation=(0, 0, 0, 1))
    far = CameraData("perspective", 1.0, 1.0, 1.0, 1.0, 0.1, 10.0, np.eye(4), 8, 8, activation=(500, 0, 0, 1))
    assert compiler.background_for(near).color == pytest.approx((0.1, 0.2, 0.3))
    assert compiler.background_for(far) is None
    compiler.close()
