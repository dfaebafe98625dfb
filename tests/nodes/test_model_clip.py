"""ModelClip (Java3D ``ModelClip``): planes, enables, influencing region, scopes, capabilities, errors.

Defaults and messages are ``ModelClipRetained``'s and ``ModelClip``'s (hharrison/java3d-core): the planes
start as the cube ``|x|, |y|, |z| <= 1`` written ``(1, 0, 0, -1)`` ... (kept: ``A x + B y + C z + D <= 0``),
all enabled; a plane number outside 0..5 raises IllegalArgumentException after the capability check.
"""

from __future__ import annotations

import math

import pytest

from scenegraph import (
    BoundingBox, BoundingLeaf, BoundingSphere, BranchGroup, Group, Link, Locale, ModelClip, Point3d, SharedGroup,
    Vector4d, VirtualUniverse,
)
from scenegraph.exceptions import CapabilityNotSetException, IllegalArgumentException, IllegalSharingException

DEFAULTS = [(1.0, 0.0, 0.0, -1.0), (-1.0, 0.0, 0.0, -1.0), (0.0, 1.0, 0.0, -1.0), (0.0, -1.0, 0.0, -1.0),
            (0.0, 0.0, 1.0, -1.0), (0.0, 0.0, -1.0, -1.0)]
PLANES = [Vector4d(1, 0, 0, -0.5 - k) for k in range(6)]


def live(node) -> BranchGroup:
    root = BranchGroup()
    root.addChild(node)
    Locale(VirtualUniverse()).addBranchGraph(root)
    return root


def test_capability_bits_are_java3ds():
    assert (ModelClip.ALLOW_INFLUENCING_BOUNDS_READ, ModelClip.ALLOW_INFLUENCING_BOUNDS_WRITE,
            ModelClip.ALLOW_PLANE_READ, ModelClip.ALLOW_PLANE_WRITE, ModelClip.ALLOW_ENABLE_READ,
            ModelClip.ALLOW_ENABLE_WRITE, ModelClip.ALLOW_SCOPE_READ, ModelClip.ALLOW_SCOPE_WRITE) == tuple(range(12, 20))
    clip = ModelClip()
    for bit in (12, 14, 16, 18):  # Java3D's default read capabilities
        assert clip.getCapability(bit)
    for bit in (13, 15, 17, 19):
        assert not clip.getCapability(bit)


def test_defaults():
    clip = ModelClip()
    assert [tuple(p) for p in clip.getPlanes()] == DEFAULTS
    assert clip.getEnables() == [True] * 6
    assert clip.getInfluencingBounds() is None and clip.getInfluencingBoundingLeaf() is None
    assert clip.numScopes() == 0 and list(clip.getAllScopes()) == []
    plane = Vector4d()
    assert clip.getPlane(3, plane) is plane and tuple(plane) == DEFAULTS[3]
    assert all(clip.getEnable(i) for i in range(6))


def test_constructors_copy_planes_and_enables():
    planes = [Vector4d(p) for p in PLANES]
    clip = ModelClip(planes)
    planes[0].set(9, 9, 9, 9)  # copied, not referenced
    assert tuple(clip.getPlane(0)) == (1.0, 0.0, 0.0, -0.5) and clip.getEnables() == [True] * 6
    enables = [True, False, True, False, True, False]
    clip = ModelClip(PLANES, enables)
    enables[0] = False
    assert clip.getEnables() == [True, False, True, False, True, False]
    assert [tuple(p) for p in clip.getPlanes()] == [tuple(p) for p in PLANES]
    out = [Vector4d() for _ in range(6)]
    assert clip.getPlanes(out) is out and tuple(out[5]) == (1.0, 0.0, 0.0, -5.5)
    flags = [None] * 6
    assert clip.getEnables(flags) is flags and flags[1] is False
    assert ModelClip([(0, 0, 1, 0.25)] * 6).getPlane(2).z == 1.0  # any four numbers


def test_set_plane_and_enable_and_the_python_spelling():
    clip = ModelClip()
    clip.setPlane(4, Vector4d(0, 0, -1, 0.125))
    clip.set_enable(4, False)
    assert tuple(clip.get_plane(4)) == (0.0, 0.0, -1.0, 0.125) and clip.get_enable(4) is False
    clip.setPlanes(PLANES)
    clip.setEnables([False] * 6)
    assert tuple(clip.planes[5]) == (1.0, 0.0, 0.0, -5.5) and clip.enables == [False] * 6
    clip.planes = DEFAULTS
    clip.enables = [True] * 6
    assert [tuple(p) for p in clip.planes] == DEFAULTS
    data = clip.render_data()
    assert data["planes"] == tuple(DEFAULTS) and data["enables"] == (True,) * 6
    assert data["region"] is None and data["bounding_leaf"] is None and data["scopes"] == []


@pytest.mark.parametrize("plane_num", [-1, 6, 100])
def test_plane_numbers_outside_0_to_5_raise_illegal_argument(plane_num):
    clip = ModelClip()
    for call in (lambda: clip.setPlane(plane_num, Vector4d()), lambda: clip.getPlane(plane_num),
                 lambda: clip.setEnable(plane_num, True), lambda: clip.getEnable(plane_num)):
        with pytest.raises(IllegalArgumentException, match="illegal plane num value"):
            call()


def test_bad_values():
    clip = ModelClip()
    with pytest.raises(TypeError):
        clip.setPlane(1.5, Vector4d())
    with pytest.raises(TypeError):
        clip.setPlane(True, Vector4d())
    with pytest.raises(TypeError):
        clip.setPlane(0, None)
    with pytest.raises(IllegalArgumentException, match="not finite"):
        clip.setPlane(0, Vector4d(math.nan, 0, 0, 1))
    with pytest.raises(IllegalArgumentException, match="not finite"):
        ModelClip([(0, 0, 0, math.inf)] * 6)
    with pytest.raises(IndexError, match="array of 6"):
        clip.setPlanes(PLANES[:5])
    with pytest.raises(IndexError, match="array of 6"):
        clip.setEnables([True] * 3)
    with pytest.raises(TypeError):
        clip.setEnables(None)
    with pytest.raises(TypeError, match="booleans"):
        clip.setEnable(0, 1)
    with pytest.raises(TypeError):
        ModelClip(None, [True] * 6)
    assert [tuple(p) for p in clip.getPlanes()] == DEFAULTS  # nothing was changed by the failed calls


def test_live_writes_need_their_capabilities_reads_do_not():
    clip = ModelClip()
    live(clip)
    assert tuple(clip.getPlane(0)) == DEFAULTS[0] and clip.getEnable(0) and clip.numScopes() == 0
    for call, bit in ((lambda: clip.setPlane(0, Vector4d()), "ALLOW_PLANE_WRITE"),
                      (lambda: clip.setPlane(9, Vector4d()), "ALLOW_PLANE_WRITE"),  # the capability first
                      (lambda: clip.setPlanes(PLANES), "ALLOW_PLANE_WRITE"),
                      (lambda: clip.setEnable(0, False), "ALLOW_ENABLE_WRITE"),
                      (lambda: clip.setEnables([True] * 6), "ALLOW_ENABLE_WRITE"),
                      (lambda: clip.setInfluencingBounds(None), "ALLOW_INFLUENCING_BOUNDS_WRITE"),
                      (lambda: clip.setInfluencingBoundingLeaf(None), "ALLOW_INFLUENCING_BOUNDS_WRITE"),
                      (lambda: clip.addScope(Group()), "ALLOW_SCOPE_WRITE"),
                      (lambda: clip.removeAllScopes(), "ALLOW_SCOPE_WRITE")):
        with pytest.raises(CapabilityNotSetException, match=bit):
            call()
    other = ModelClip()
    other.clearCapability(ModelClip.ALLOW_PLANE_READ)
    other.clearCapability(ModelClip.ALLOW_ENABLE_READ)
    other.clearCapability(ModelClip.ALLOW_SCOPE_READ)
    live(other)
    for call, bit in ((lambda: other.getPlane(0), "ALLOW_PLANE_READ"), (lambda: other.getPlanes(), "ALLOW_PLANE_READ"),
                      (lambda: other.getEnable(0), "ALLOW_ENABLE_READ"), (lambda: other.numScopes(), "ALLOW_SCOPE_READ")):
        with pytest.raises(CapabilityNotSetException, match=bit):
            call()
    writable = ModelClip()
    for bit in (ModelClip.ALLOW_PLANE_WRITE, ModelClip.ALLOW_ENABLE_WRITE):
        writable.setCapability(bit)
    live(writable)
    writable.setPlane(2, Vector4d(0, 1, 0, 0))
    writable.setEnable(2, False)
    assert tuple(writable.getPlane(2)) == (0.0, 1.0, 0.0, 0.0) and not writable.getEnable(2)


def test_region_and_scopes():
    clip = ModelClip()
    sphere = BoundingSphere(Point3d(1, 2, 3), 4.0)
    clip.setInfluencingBounds(sphere)
    got = clip.getInfluencingBounds()
    assert got == sphere and got is not sphere  # copies, as in Java3D
    leaf = BoundingLeaf(BoundingBox(Point3d(-1, -1, -1), Point3d(1, 1, 1)))
    clip.setInfluencingBoundingLeaf(leaf)
    assert clip.getInfluencingBoundingLeaf() is leaf
    a, b, c = Group(), Group(), Group()
    clip.addScope(a)
    clip.addScope(c)
    clip.insertScope(b, 1)
    assert clip.numScopes() == 3 and list(clip.getAllScopes()) == [a, b, c]
    assert clip.indexOfScope(b) == 1 and clip.indexOfScope(Group()) == -1 and clip.getScope(2) is c
    clip.removeScope(b)
    clip.removeScope(0)
    assert list(clip.getAllScopes()) == [c]
    clip.setScope(a, 0)
    assert clip.getScope(0) is a
    clip.removeAllScopes()
    assert clip.numScopes() == 0
    with pytest.raises(IndexError):
        clip.getScope(0)
    with pytest.raises(TypeError):
        clip.addScope("group")


def test_clone_tree_copies_planes_enables_region_and_moves_references():
    root = BranchGroup()
    scope, leaf = Group(), BoundingLeaf(BoundingSphere(Point3d(0, 0, 0), 2.0))
    clip = ModelClip(PLANES, [False, True] * 3)
    clip.setInfluencingBoundingLeaf(leaf)
    clip.setInfluencingBounds(BoundingSphere(Point3d(0, 0, 0), 5.0))
    clip.addScope(scope)
    for node in (scope, leaf, clip):
        root.addChild(node)
    copy_root = root.cloneTree()
    copy = copy_root.getChild(2)
    assert isinstance(copy, ModelClip) and copy is not clip
    assert [tuple(p) for p in copy.getPlanes()] == [tuple(p) for p in PLANES]
    assert copy.getEnables() == [False, True] * 3
    assert copy.getInfluencingBounds() == BoundingSphere(Point3d(0, 0, 0), 5.0)
    assert copy.getInfluencingBoundingLeaf() is copy_root.getChild(1)
    assert copy.getScope(0) is copy_root.getChild(0)
    lone = clip.cloneNode(True)
    assert lone.getInfluencingBoundingLeaf() is leaf and lone.getEnables() == [False, True] * 3


def test_a_model_clip_may_not_be_under_a_shared_group():
    shared = SharedGroup()
    shared.addChild(ModelClip())
    root = BranchGroup()
    root.addChild(Link(shared))
    with pytest.raises(IllegalSharingException, match="ModelClip: illegal node under SharedGroup"):
        Locale(VirtualUniverse()).addBranchGraph(root)
