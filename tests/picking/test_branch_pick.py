"""BranchGroup and Locale pickAll / pickAllSorted / pickClosest / pickAny (bounds picking, Java3D rules)."""

import pytest

from scenegraph import (
    BoundingSphere, BranchGroup, IllegalStateException, Link, Node, PickBounds, PickConeRay, PickRay,
    PickSegment, Point3d, SceneGraphPath, Shape3D, SharedGroup, Switch, Vector3d,
)

from conftest import at_z, triangle

DOWN = Vector3d(0, 0, -1)


def ray():
    return PickRay(Point3d(0, 0, 0), DOWN)


def test_not_live_branch_group_raises_illegal_state(scene):
    with pytest.raises(IllegalStateException, match="BranchGroup.*live"):
        scene.root.pickAll(ray())
    for name in ("pickAllSorted", "pickClosest", "pickAny"):
        with pytest.raises(IllegalStateException):
            getattr(scene.root, name)(ray())


def test_pick_all_returns_paths_with_locale_node_and_transform(scene):
    scene.locale.addBranchGraph(scene.root)
    paths = scene.root.pickAll(ray())
    assert [p.getObject() for p in paths] == [scene.far, scene.near]  # walk order
    for path in paths:
        assert isinstance(path, SceneGraphPath)
        assert path.getLocale() is scene.locale
        assert path.nodeCount() == 0  # no node has ENABLE_PICK_REPORTING
    assert [p.getTransform()._m[2, 3] for p in paths] == [-10.0, -5.0]


def test_pick_reporting_nodes_are_on_the_path(scene):
    scene.root.setCapability(Node.ENABLE_PICK_REPORTING)
    scene.tg_near.setCapability(Node.ENABLE_PICK_REPORTING)
    scene.locale.addBranchGraph(scene.root)
    path = scene.root.pickClosest(ray())
    assert path.getObject() is scene.near
    assert [path.getNode(i) for i in range(path.nodeCount())] == [scene.root, scene.tg_near]
    assert path.getTransform().equals(scene.near.getLocalToVworld())


def test_sorted_and_closest_follow_the_bounds_distance(scene):
    scene.locale.addBranchGraph(scene.root)
    sorted_paths = scene.root.pickAllSorted(ray())
    assert [p.getObject() for p in sorted_paths] == [scene.near, scene.far]
    assert scene.root.pickClosest(ray()).getObject() is scene.near
    up = PickRay(Point3d(0, 0, -20), Vector3d(0, 0, 1))
    assert [p.getObject() for p in scene.root.pickAllSorted(up)] == [scene.far, scene.near]
    assert scene.root.pickAny(ray()).getObject() in (scene.near, scene.far)


def test_shapes_without_a_distance_keep_walk_order(scene):
    # PickBounds / PickCone set no distance in Java: pickAllSorted leaves them in order (insertion sort)
    scene.locale.addBranchGraph(scene.root)
    cone = PickConeRay(Point3d(0, 0, 0), DOWN, 0.05)
    assert [p.getObject() for p in scene.root.pickAllSorted(cone)] == [scene.far, scene.near]
    big = PickBounds(BoundingSphere(Point3d(0, 0, -7), 10))
    assert [p.getObject() for p in scene.root.pickAllSorted(big)] == [scene.far, scene.near]


def test_misses_return_none(scene):
    scene.locale.addBranchGraph(scene.root)
    aside = PickRay(Point3d(5, 5, 0), DOWN)
    assert scene.root.pickAll(aside) is None
    assert scene.root.pickAllSorted(aside) is None
    assert scene.root.pickClosest(aside) is None
    assert scene.root.pickAny(aside) is None
    assert scene.root.pickAll(PickSegment(Point3d(0, 0, 0), Point3d(0, 0, -3))) is None


def test_unpickable_nodes_hide_their_subtree(scene):
    scene.tg_near.setPickable(False)
    scene.locale.addBranchGraph(scene.root)
    assert [p.getObject() for p in scene.root.pickAll(ray())] == [scene.far]
    scene2 = BranchGroup()
    scene2.addChild(at_z(-3, Shape3D(triangle())))
    scene2.setPickable(False)
    scene.locale.addBranchGraph(scene2)
    assert scene2.pickAll(ray()) is None


def test_unpickable_ancestor_of_the_root_hides_it(scene):
    inner = BranchGroup()
    inner.addChild(at_z(-2, Shape3D(triangle())))
    scene.tg_near.addChild(inner)
    scene.tg_near.setPickable(False)
    scene.locale.addBranchGraph(scene.root)
    assert inner.pickAll(ray()) is None


def test_a_sub_branch_group_picks_only_below_itself(scene):
    inner = BranchGroup()
    inner.setCapability(Node.ENABLE_PICK_REPORTING)
    shape = Shape3D(triangle())
    inner.addChild(at_z(-2, shape))
    scene.tg_near.setCapability(Node.ENABLE_PICK_REPORTING)
    scene.tg_near.addChild(inner)
    scene.locale.addBranchGraph(scene.root)
    paths = inner.pickAll(ray())
    assert [p.getObject() for p in paths] == [shape]
    assert [paths[0].getNode(i) for i in range(paths[0].nodeCount())] == [scene.tg_near, inner]
    assert paths[0].getTransform()._m[2, 3] == -7.0


def test_switch_hides_unselected_children(scene):
    sw = Switch(0)
    a, b = Shape3D(triangle()), Shape3D(triangle())
    sw.addChild(at_z(-1, a))
    sw.addChild(at_z(-2, b))
    scene.root.addChild(sw)
    scene.locale.addBranchGraph(scene.root)
    objects = [p.getObject() for p in scene.root.pickAll(ray())]
    assert a in objects and b not in objects


def test_shared_group_instances_each_give_a_path_with_their_link(scene):
    shared = SharedGroup()
    shape = Shape3D(triangle())
    shared.addChild(shape)
    l1, l2 = Link(shared), Link(shared)
    scene.root.addChild(at_z(-1, l1))
    scene.root.addChild(at_z(-2, l2))
    scene.locale.addBranchGraph(scene.root)
    paths = [p for p in scene.root.pickAllSorted(ray()) if p.getObject() is shape]
    assert [p.getNode(0) for p in paths] == [l1, l2]
    assert [p.getTransform()._m[2, 3] for p in paths] == [-1.0, -2.0]


def test_shape_without_geometry_is_not_picked(scene):
    empty = Shape3D()
    empty.setBoundsAutoCompute(False)
    empty.setBounds(BoundingSphere(Point3d(0, 0, -1), 1))
    scene.root.addChild(empty)
    scene.locale.addBranchGraph(scene.root)
    assert empty not in [p.getObject() for p in scene.root.pickAll(ray())]


def test_locale_picks_every_branch(scene):
    other = BranchGroup()
    shape = Shape3D(triangle())
    other.addChild(at_z(-2, shape))
    scene.locale.addBranchGraph(scene.root)
    scene.locale.addBranchGraph(other)
    assert [p.getObject() for p in scene.locale.pickAllSorted(ray())] == [shape, scene.near, scene.far]
    assert scene.locale.pickClosest(ray()).getObject() is shape
    assert scene.locale.pickAny(ray()) is not None
    assert len(scene.locale.pickAll(ray())) == 3


def test_bad_pick_shape_is_a_type_error_naming_the_call(scene):
    scene.locale.addBranchGraph(scene.root)
    with pytest.raises(TypeError, match="pickAll takes a PickShape"):
        scene.root.pickAll((0, 0, 0))
    with pytest.raises(TypeError, match="Locale.pickAny takes a PickShape"):
        scene.locale.pickAny(None)


def test_removed_locale_raises_illegal_state(scene):
    scene.universe.removeLocale(scene.locale)
    with pytest.raises(IllegalStateException, match="Locale.pickAll"):
        scene.locale.pickAll(ray())
