"""Auto-computed bounds of shapes and groups, local and world, and localToVworld (Java3D's GroupRetained, TransformGroupRetained, Shape3DRetained)."""

import math

import numpy as np
import pytest

from scenegraph import (
    BadTransformException,
    BoundingBox,
    BoundingSphere,
    BranchGroup,
    CapabilityNotSetException,
    GeometryArray,
    Group,
    IllegalSharingException,
    Link,
    Node,
    PointArray,
    RestrictedAccessException,
    Shape3D,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3d,
)


def triangle(points):
    geom = TriangleArray(len(points), GeometryArray.COORDINATES)
    geom.set_coordinates(0, [c for p in points for c in p])
    return geom


def unit_shape():
    """A shape whose box is [-1,1]^3 (two triangles spanning the corners)."""
    return Shape3D(triangle([(-1, -1, -1), (1, -1, -1), (1, 1, 1), (-1, -1, -1), (1, 1, 1), (-1, 1, 1)]))


def translation(x, y, z):
    t = Transform3D()
    t.set_translation(Vector3d(x, y, z))
    return t


def test_shape_bounds_are_box_of_geometry():
    b = unit_shape().get_bounds()
    assert isinstance(b, BoundingBox)
    assert tuple(b.get_lower()) == (-1, -1, -1) and tuple(b.get_upper()) == (1, 1, 1)


def test_empty_shape_has_empty_box():
    b = Shape3D().get_bounds()
    assert isinstance(b, BoundingBox) and b.is_empty()


def test_group_bounds_are_a_sphere_combining_children():
    g = Group()
    g.add_child(unit_shape())
    b = g.getBounds()
    assert isinstance(b, BoundingSphere)
    assert tuple(b.get_center()) == pytest.approx((0, 0, 0))
    assert b.get_radius() == pytest.approx(math.sqrt(3))
    assert Group().get_bounds().is_empty()


def test_transform_group_bounds_local_and_contributed():
    tg = TransformGroup(translation(5, 0, 0))
    tg.add_child(unit_shape())
    # getBounds of the TG is in its own (children's) coordinates...
    assert tuple(tg.get_bounds().get_center()) == pytest.approx((0, 0, 0))
    # ...and its parent sees them moved by the transform
    root = BranchGroup()
    root.add_child(tg)
    assert tuple(root.get_bounds().get_center()) == pytest.approx((5, 0, 0))
    assert root.get_bounds().get_radius() == pytest.approx(math.sqrt(3))


def test_bounds_follow_changes():
    root = BranchGroup()
    tg = TransformGroup()
    root.add_child(tg)
    tg.add_child(unit_shape())
    assert tuple(root.get_bounds().get_center()) == pytest.approx((0, 0, 0))
    tg.set_transform(translation(0, 3, 0))
    assert tuple(root.get_bounds().get_center()) == pytest.approx((0, 3, 0))
    shape = tg.get_child(0)
    geom = shape.get_geometry()
    geom.set_coordinates(0, [10, 10, 10, 12, 10, 10, 12, 12, 12, 10, 10, 10, 12, 12, 12, 10, 12, 12])
    assert tuple(shape.get_bounds().get_lower()) == (10, 10, 10)
    assert tuple(root.get_bounds().get_center()) == pytest.approx((11, 14, 11))
    tg.remove_child(0)
    assert root.get_bounds().is_empty()


def test_switch_bounds_only_selected_children():
    sw = Switch()
    near, far = TransformGroup(), TransformGroup(translation(100, 0, 0))
    near.add_child(unit_shape())
    far.add_child(unit_shape())
    sw.add_child(near)
    sw.add_child(far)
    assert sw.get_bounds().is_empty()
    sw.set_which_child(1)
    assert tuple(sw.get_bounds().get_center()) == pytest.approx((100, 0, 0))
    sw.set_which_child(Switch.CHILD_ALL)
    assert sw.get_bounds().get_radius() > 50


def test_link_bounds_are_shared_group_bounds():
    sg = SharedGroup()
    sg.add_child(unit_shape())
    a, b = TransformGroup(translation(-10, 0, 0)), TransformGroup(translation(10, 0, 0))
    a.add_child(Link(sg))
    b.add_child(Link(sg))
    root = BranchGroup()
    root.add_child(a)
    root.add_child(b)
    bounds = root.get_bounds()
    assert bounds.get_radius() == pytest.approx(10 + math.sqrt(3))
    far_point = (-9.5, 50.5, 0)  # where the new shape lands under link a
    assert not bounds.intersect(far_point)
    sg.add_child(TransformGroup())  # changing the shared group re-bounds every user
    sg.get_child(1).add_child(Shape3D(triangle([(0, 50, 0), (1, 50, 0), (0, 51, 0)])))
    assert root.get_bounds().intersect(far_point)


def test_user_bounds_when_auto_compute_off():
    shape = unit_shape()
    shape.set_bounds_auto_compute(False)
    assert shape.get_bounds() is None
    shape.setBounds(BoundingSphere([0, 0, 0], 7))
    assert shape.get_bounds().get_radius() == 7
    g = Group()
    g.add_child(shape)
    assert g.get_bounds().get_radius() == pytest.approx(7)
    shape.set_bounds_auto_compute(True)
    assert g.get_bounds().get_radius() == pytest.approx(math.sqrt(3))


def test_stale_child_under_a_group_with_user_bounds_still_invalidates_it():
    """Bounds stay right through the quick exit of a bounds invalidation (a stale node under a stale
    parent): below a group with its own bounds (valid while its children are stale), after a move, and
    for a fresh group added and filled under a valid one."""
    top = Group()
    middle = Group()
    middle.set_bounds_auto_compute(False)
    middle.set_bounds(BoundingSphere([0, 0, 0], 2))
    top.add_child(middle)
    tg = TransformGroup()
    middle.add_child(tg)
    assert top.get_bounds().get_radius() == pytest.approx(2)  # top and middle valid, tg stale
    tg.add_child(unit_shape())
    middle.set_bounds_auto_compute(True)
    assert top.get_bounds().get_radius() == pytest.approx(math.sqrt(3))
    tg.set_transform(translation(10, 0, 0))  # tg valid again: the walk goes up through middle and top
    assert top.get_bounds().get_center() == pytest.approx([10, 0, 0])
    fresh = Group()
    tg.add_child(fresh)  # fresh is stale with no valid parent: nothing to walk
    fresh.add_child(unit_shape())
    assert top.get_bounds().get_center() == pytest.approx([10, 0, 0])


def test_bounds_are_copies():
    shape = unit_shape()
    b = shape.get_bounds()
    b.set_lower(-100, -100, -100)
    assert tuple(shape.get_bounds().get_lower()) == (-1, -1, -1)


def test_live_bounds_capabilities(make_live):
    shape = unit_shape()
    make_live(shape)
    assert shape.get_bounds() is not None
    with pytest.raises(CapabilityNotSetException, match="ALLOW_BOUNDS_WRITE"):
        shape.set_bounds(BoundingSphere())
    with pytest.raises(CapabilityNotSetException, match="ALLOW_AUTO_COMPUTE_BOUNDS_WRITE"):
        shape.set_bounds_auto_compute(False)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_PICKABLE_WRITE"):
        shape.setPickable(False)


def test_world_bounds_and_local_to_vworld():
    root = BranchGroup()
    outer = TransformGroup(translation(1, 0, 0))
    rot = Transform3D()
    rot.rot_z(math.pi / 2)
    inner = TransformGroup(rot)
    shape = Shape3D(triangle([(1, 0, 0), (2, 0, 0), (1, 1, 0)]))
    root.add_child(outer)
    outer.add_child(inner)
    inner.add_child(shape)
    l2v = shape.getLocalToVworld()
    expected = translation(1, 0, 0)
    expected.mul(rot)
    assert l2v.epsilon_equals(expected, 1e-12)
    # a TransformGroup's own transform is not part of its localToVworld
    assert inner.get_local_to_vworld().epsilon_equals(translation(1, 0, 0), 1e-12)
    filled = Transform3D()
    assert shape.get_local_to_vworld(filled) is filled and filled == l2v
    wb = shape.get_world_bounds()
    assert tuple(wb.get_lower()) == pytest.approx((0, 1, 0))
    assert tuple(wb.get_upper()) == pytest.approx((1, 2, 0))


def test_local_to_vworld_rules(make_live):
    bg = BranchGroup()
    shape = Shape3D()
    bg.add_child(shape)
    bg.compile()
    with pytest.raises(RestrictedAccessException, match="compiled but not live"):
        shape.get_local_to_vworld()
    sg = SharedGroup()
    inside = Shape3D()
    sg.add_child(inside)
    with pytest.raises(IllegalSharingException):
        inside.get_local_to_vworld()
    node = Shape3D()
    node.clear_capability(Node.ALLOW_LOCAL_TO_VWORLD_READ)
    make_live(node)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_LOCAL_TO_VWORLD_READ"):
        node.get_local_to_vworld()


def test_transform_group_rejects_non_affine():
    bad = Transform3D()
    bad.perspective(math.pi / 4, 1.0, 0.1, 10.0)
    with pytest.raises(BadTransformException, match="non-affine"):
        TransformGroup(bad)
    tg = TransformGroup()
    with pytest.raises(BadTransformException):
        tg.set_transform(bad)
    assert tg.get_transform() == Transform3D()
    nan = np.eye(4)
    nan[0, 3] = np.nan
    with pytest.raises(BadTransformException):
        tg.set_transform(Transform3D(nan))


def test_transform_group_copies_in_and_out():
    t = translation(1, 2, 3)
    tg = TransformGroup(t)
    t.set_identity()
    assert tg.get_transform() == translation(1, 2, 3)
    out = tg.get_transform()
    out.set_identity()
    assert tg.transform == translation(1, 2, 3)
    tg.transform = np.eye(4)  # any 4x4 matrix works
    assert tg.get_transform() == Transform3D()


def test_shape_geometry_list_rules(make_live):
    s = Shape3D()
    assert s.num_geometries() == 1 and s.get_geometry() is None
    tri = triangle([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    s.set_geometry(tri)
    s.add_geometry(triangle([(0, 0, 0), (1, 0, 0), (0, 1, 0)]))
    assert s.num_geometries() == 2 and s.index_of_geometry(tri) == 0
    points = PointArray(1, GeometryArray.COORDINATES)
    with pytest.raises(ValueError, match="one kind of geometry"):
        s.add_geometry(points)
    s.remove_geometry(0)
    assert s.num_geometries() == 1
    s.remove_all_geometries()
    assert s.num_geometries() == 0
    s.add_geometry(points)
    live = Shape3D(tri)
    make_live(live)
    assert tri.is_live()
    with pytest.raises(CapabilityNotSetException, match="ALLOW_GEOMETRY_WRITE"):
        live.set_geometry(None)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_APPEARANCE_WRITE"):
        live.set_appearance(None)
    with pytest.raises(TypeError, match="Geometry"):
        Shape3D("cube")
