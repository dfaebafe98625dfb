"""Which ModelClip clips which shape (the seam, no GL): Java3D ``getInfluencingModelClip``.

One per shape: of the ModelClips not switched off, with a plane enabled, whose influencing region meets
the shape's world bounds and whose scope (if any) is above it, the closest region wins.  The planes reach
the Environment in world coordinates (inverse transpose of the ModelClip's local-to-vworld).
"""

from __future__ import annotations

import math

import numpy as np

from scenegraph import (
    BoundingLeaf, BoundingSphere, BranchGroup, Group, Locale, ModelClip, Point3d, QuadArray, Shape3D, Switch,
    Transform3D, TransformGroup, Vector3d, Vector4d, VirtualUniverse,
)
from scenegraph.render.extract import SceneExtractor

EVERYWHERE = BoundingSphere(Point3d(0, 0, 0), 100.0)


def quad(cx: float) -> Shape3D:
    geometry = QuadArray(4, QuadArray.COORDINATES)
    geometry.setCoordinates(0, [cx - 0.2, -0.2, 0, cx + 0.2, -0.2, 0, cx + 0.2, 0.2, 0, cx - 0.2, 0.2, 0])
    return Shape3D(geometry)


def clip(region=EVERYWHERE, plane=(1.0, 0.0, 0.0, 0.0), writable=False) -> ModelClip:
    node = ModelClip()
    node.setEnables([True] + [False] * 5)
    node.setPlane(0, Vector4d(*plane))
    node.setInfluencingBounds(region)
    if writable:
        for bit in (ModelClip.ALLOW_PLANE_WRITE, ModelClip.ALLOW_ENABLE_WRITE,
                    ModelClip.ALLOW_INFLUENCING_BOUNDS_WRITE, ModelClip.ALLOW_SCOPE_WRITE):
            node.setCapability(bit)
    return node


def extract(root):
    Locale(universe := VirtualUniverse()).addBranchGraph(root)
    extractor = SceneExtractor(universe)
    extractor.sync()
    return extractor


def chosen(extractor, shape):
    return extractor.items[(id(shape),)].model_clip


def test_no_region_or_no_plane_enabled_clips_nothing():
    root = BranchGroup()
    shape = quad(0.0)
    root.addChild(shape)
    root.addChild(ModelClip())  # no influencing region: Java3D's default
    off = clip()
    off.setEnables([False] * 6)  # no plane enabled: not a candidate (enableFlag)
    root.addChild(off)
    extractor = extract(root)
    assert chosen(extractor, shape) is None and extractor.environment.model_clips == {}


def test_the_closest_region_wins_and_a_disabled_one_does_not_compete():
    root = BranchGroup()
    left, right = quad(-0.6), quad(0.6)
    near = clip(BoundingSphere(Point3d(0.6, 0, 0), 0.5))
    far = clip(BoundingSphere(Point3d(3.0, 0, 0), 4.0))  # reaches both
    for node in (left, right, near, far):
        root.addChild(node)
    extractor = extract(root)
    assert chosen(extractor, right) == (id(near),) and chosen(extractor, left) == (id(far),)
    root2 = BranchGroup()
    shape = quad(0.6)
    near2 = clip(BoundingSphere(Point3d(0.6, 0, 0), 0.5))
    near2.setEnables([False] * 6)
    far2 = clip(BoundingSphere(Point3d(3.0, 0, 0), 4.0))
    for node in (shape, near2, far2):
        root2.addChild(node)
    assert chosen(extract(root2), shape) == (id(far2),)


def test_scopes_bounding_leaf_and_switch():
    root = BranchGroup()
    inside, outside = Group(), Group()
    a, b = quad(-0.6), quad(0.6)
    inside.addChild(a)
    outside.addChild(b)
    scoped = clip(BoundingSphere(Point3d(0, 0, 0), 1.0))  # reaches both, closer than the leaf's region
    scoped.addScope(inside)
    leafed = clip(BoundingSphere(Point3d(50, 50, 50), 0.1))  # its own bounds miss; the leaf's region reaches
    leafed.setInfluencingBoundingLeaf(BoundingLeaf(EVERYWHERE))
    root.addChild(leafed.getInfluencingBoundingLeaf())
    switch = Switch(Switch.CHILD_NONE)
    switch.addChild(clip())  # switched off: never chosen
    for node in (inside, outside, scoped, leafed, switch):
        root.addChild(node)
    extractor = extract(root)
    assert chosen(extractor, a) == (id(scoped),)
    assert chosen(extractor, b) == (id(leafed),)  # the scoped one is closer but its scope is not above b


def test_world_planes_follow_the_transform_group():
    t = Transform3D()
    t.rotZ(math.pi / 2)
    t.setTranslation(Vector3d(0.2, 0.15, 0.0))
    tg = TransformGroup(t)
    node = clip(plane=(1.0, 0.0, 0.0, -0.1))  # local x <= 0.1
    tg.addChild(node)
    root = BranchGroup()
    shape = quad(0.0)
    root.addChild(shape)
    root.addChild(tg)
    extractor = extract(root)
    data = extractor.environment.model_clips[chosen(extractor, shape)]
    # local x = world y - 0.15 after the quarter turn: kept where y - 0.25 <= 0
    assert np.allclose(data.planes[0], (0.0, 1.0, 0.0, -0.25))
    assert data.enables == (True, False, False, False, False, False)
    world_point = np.array([0.3, 0.7, 0.4, 1.0])
    local_point = np.linalg.inv(np.asarray(tg.render_matrix())) @ world_point
    assert math.isclose(float(np.dot(data.planes[0], world_point)), float(np.dot((1, 0, 0, -0.1), local_point)),
                        abs_tol=1e-12)


def test_live_changes_reach_the_next_sync():
    root = BranchGroup()
    shape = quad(0.0)
    node = clip(writable=True)
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.addChild(node)
    root.addChild(shape)
    root.addChild(tg)
    extractor = extract(root)
    key = chosen(extractor, shape)
    node.setPlane(0, Vector4d(0, 1, 0, -0.5))
    diff = extractor.sync()
    assert diff.environment and extractor.environment.model_clips[key].planes[0] == (0.0, 1.0, 0.0, -0.5)
    t = Transform3D()
    t.setTranslation(Vector3d(0.0, 0.25, 0.0))
    tg.setTransform(t)
    extractor.sync()
    assert np.allclose(extractor.environment.model_clips[key].planes[0], (0.0, 1.0, 0.0, -0.75))
    node.setInfluencingBounds(BoundingSphere(Point3d(9, 9, 9), 0.1))  # no longer reaches the shape
    diff = extractor.sync()
    assert chosen(extractor, shape) is None and extractor.items[(id(shape),)] in diff.relit
    node.setInfluencingBounds(EVERYWHERE)
    extractor.sync()
    assert chosen(extractor, shape) == key
    node.setEnables([False] * 6)
    extractor.sync()
    assert chosen(extractor, shape) is None
    node.setEnable(3, True)
    node.addScope(Group())  # a scope that is not above the shape
    extractor.sync()
    assert chosen(extractor, shape) is None
    node.removeAllScopes()
    extractor.sync()
    assert chosen(extractor, shape) == key


def test_a_shape_moving_or_changing_out_of_the_region_is_checked_again():
    root = BranchGroup()
    shape = quad(0.0)
    shape.setCapability(Shape3D.ALLOW_GEOMETRY_WRITE)
    mover = TransformGroup()
    mover.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    moved = quad(0.0)
    mover.addChild(moved)
    node = clip(BoundingSphere(Point3d(0, 0, 0), 1.0))
    for child in (shape, mover, node):
        root.addChild(child)
    extractor = extract(root)
    assert chosen(extractor, shape) == chosen(extractor, moved) == (id(node),)
    t = Transform3D()
    t.setTranslation(Vector3d(5.0, 0.0, 0.0))
    mover.setTransform(t)
    diff = extractor.sync()
    assert chosen(extractor, moved) is None and extractor.items[(id(moved),)] in diff.relit
    assert chosen(extractor, shape) == (id(node),)
    far = QuadArray(4, QuadArray.COORDINATES)
    far.setCoordinates(0, [4, 4, 0, 5, 4, 0, 5, 5, 0, 4, 5, 0])
    shape.setGeometry(far)  # its bounds leave the region: no ModelClip any more
    extractor.sync()
    assert chosen(extractor, shape) is None
