"""OrderedGroup and DecalGroup drawing order (Java3D ``RenderBin.renderOrdered`` / ``renderOrderedBin``).

Ordered groups are drawn after the other opaque shapes and before the other transparent ones, child by
child in their (childIndexOrder) order, with the depth test on; a DecalGroup's later children are drawn
on its first with the depth test off, where the first was drawn (the stencil buffer).
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance, BranchGroup, CapabilityNotSetException, ColoringAttributes, Group, IllegalArgumentException,
    Locale, OrderedGroup, QuadArray, Shape3D, TransparencyAttributes, VirtualUniverse, snapshot,
)
from scenegraph.nodes import DecalGroup
from scenegraph.render.extract import SceneExtractor

pytestmark = pytest.mark.gl(renderer="llvmpipe")

RED, GREEN, BLUE = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
N = 48


def quad(half=0.5, z=0.0, x=0.0) -> QuadArray:
    q = QuadArray(4, QuadArray.COORDINATES)
    q.set_coordinates(0, [x - half, -half, z, x + half, -half, z, x + half, half, z, x - half, half, z])
    return q


def flat(rgb, transparency=0.0) -> Appearance:
    a = Appearance()
    a.set_coloring_attributes(ColoringAttributes(*rgb, ColoringAttributes.SHADE_FLAT))
    if transparency:
        a.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.BLENDED, transparency))
    return a


def shape(rgb, half=0.5, z=0.0, transparency=0.0, x=0.0, app=None) -> Shape3D:
    return Shape3D(quad(half, z, x), app if app is not None else flat(rgb, transparency))


def render(group, compile_=False) -> np.ndarray:
    root = BranchGroup()
    root.add_child(group)
    if compile_:
        root.compile()
    return np.asarray(snapshot(root, size=(N, N))).astype(int)


def centre(image) -> tuple:
    return tuple(image[N // 2, N // 2])


def group_of(cls, *children):
    g = cls()
    for c in children:
        g.add_child(c)
    return g


def test_coplanar_children_later_one_wins_in_index_order():
    """Same-depth children: the last drawn passes LESS_OR_EQUAL, so the last child wins."""
    image = render(group_of(OrderedGroup, shape(RED), shape(GREEN), shape(BLUE)))
    assert centre(image) == (0, 0, 255)


def test_child_index_order_permutes_the_drawing():
    og = group_of(OrderedGroup, shape(RED), shape(GREEN), shape(BLUE))
    og.set_child_index_order([2, 0, 1])  # green (index 1) is drawn last
    assert centre(render(og)) == (0, 255, 0)
    og.set_child_index_order([1, 2, 0])
    assert centre(render(og)) == (255, 0, 0)


def test_depth_test_still_applies_in_an_ordered_group():
    """A later child behind an earlier one is hidden: Java3D orders the draws, not the depths."""
    image = render(group_of(OrderedGroup, shape(RED, z=0.0), shape(GREEN, z=-0.5)))
    assert centre(image) == (255, 0, 0)


def test_same_appearance_is_not_instanced_or_merged_out_of_order():
    """red, green, red with one red Appearance: a plain Group draws both reds together first (one
    instanced draw or merged mesh), green wins; the OrderedGroup draws the second red last."""
    red = flat(RED)
    for compile_ in (False, True):
        plain = group_of(Group, shape(RED, app=red), shape(GREEN), shape(RED, app=red))
        ordered = group_of(OrderedGroup, shape(RED, app=red), shape(GREEN), shape(RED, app=red))
        assert centre(render(plain, compile_)) == (0, 255, 0)
        assert centre(render(ordered, compile_)) == (255, 0, 0)


def test_transparent_children_are_drawn_in_order_with_the_opaque_ones():
    """Java3D keeps transparent shapes of an ordered group in its order (not in the transparent pass,
    depth writes not frozen): the half-transparent blue child 0 in front hides the red child 1 behind."""
    front = shape(BLUE, transparency=0.5, z=0.0)
    back = shape(RED, z=-0.5)
    ordered = centre(render(group_of(OrderedGroup, front, back)))
    plain = centre(render(group_of(Group, shape(BLUE, transparency=0.5), shape(RED, z=-0.5))))
    assert ordered[0] == 0 and abs(ordered[2] - 128) <= 1  # blue over the black background only
    assert abs(plain[0] - 128) <= 1 and abs(plain[2] - 128) <= 1  # blended over the red drawn first


def test_ordered_groups_come_after_unordered_opaque_shapes():
    """An opaque shape outside any ordered group is drawn before it, whatever the scene order."""
    root = Group()
    root.add_child(group_of(OrderedGroup, shape(GREEN)))
    root.add_child(shape(RED))  # coplanar, later in the scene, but drawn first
    assert centre(render(root)) == (0, 255, 0)


def test_nested_ordered_groups_follow_their_own_orders():
    inner = group_of(OrderedGroup, shape(GREEN), shape(BLUE))
    inner.set_child_index_order([1, 0])  # blue, then green
    outer = group_of(OrderedGroup, shape(RED), inner)
    assert centre(render(outer)) == (0, 255, 0)
    outer.set_child_index_order([1, 0])  # the nested group first, red last
    assert centre(render(outer)) == (255, 0, 0)


def test_direct_children_of_a_child_come_before_its_nested_groups():
    """In one child, the shapes directly in it are drawn before the ordered groups below it."""
    child = Group()
    child.add_child(group_of(OrderedGroup, shape(GREEN)))
    child.add_child(shape(RED))
    assert centre(render(group_of(OrderedGroup, child))) == (0, 255, 0)


def test_decal_is_drawn_on_the_base_even_slightly_behind_it():
    """With the depth test off for the decal, it wins over the base; a plain OrderedGroup hides it."""
    decal = render(group_of(DecalGroup, shape(RED), shape(GREEN, half=0.2, z=-0.01)))
    plain = render(group_of(OrderedGroup, shape(RED), shape(GREEN, half=0.2, z=-0.01)))
    assert centre(decal) == (0, 255, 0) and centre(plain) == (255, 0, 0)
    assert tuple(decal[N // 2, 14]) == (255, 0, 0)  # the base around the decal


def test_decal_is_drawn_only_where_the_base_was():
    """Stencil: a decal larger than the base does not spill beyond it."""
    image = render(group_of(DecalGroup, shape(RED, half=0.2), shape(GREEN, half=0.5)))
    assert centre(image) == (0, 255, 0)
    assert tuple(image[N // 2, 14]) == (0, 0, 0)  # inside the decal, outside the base


def test_decal_is_hidden_where_something_in_front_hides_the_base():
    root = Group()
    root.add_child(shape(BLUE, half=0.2, z=0.3, x=-0.25))  # in front of the left of the base
    root.add_child(group_of(DecalGroup, shape(RED), shape(GREEN, half=0.45)))
    image = render(root)
    assert centre(image) == (0, 255, 0)
    left = tuple(image[N // 2, N // 2 - 6])
    assert left == (0, 0, 255)


def test_several_decals_later_wins_and_groups_reset_after():
    root = Group()
    root.add_child(group_of(DecalGroup, shape(RED), shape(GREEN, half=0.3), shape(BLUE, half=0.1)))
    root.add_child(group_of(OrderedGroup, shape(RED, half=0.1, z=-0.2)))  # after the decal: depth test on
    image = render(root)
    assert centre(image) == (0, 0, 255)
    assert tuple(image[N // 2, N // 2 - 5]) == (0, 255, 0)


def test_decal_child_index_order_follows_indices():
    """Java3D starts the stages at child *index* 0 and 1: order [0, 2, 1] draws blue (2) normally on
    the base (the base stage is still on: depth test, coplanar wins), then green as the decal."""
    dg = group_of(DecalGroup, shape(RED), shape(GREEN, half=0.3, z=-0.01), shape(BLUE, half=0.1))
    dg.set_child_index_order([0, 2, 1])
    assert centre(render(dg)) == (0, 255, 0)


def test_live_child_index_order_change_is_seen_by_the_extractor():
    universe = VirtualUniverse()
    locale = Locale(universe)
    og = group_of(OrderedGroup, shape(RED), shape(GREEN))
    og.set_capability(OrderedGroup.ALLOW_CHILD_INDEX_ORDER_WRITE)
    a, b = og.get_child(0), og.get_child(1)
    root = BranchGroup()
    root.add_child(og)
    locale.add_branch_graph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    orders = {k[-1]: item.order for k, item in compiler.items.items()}
    assert orders[id(a)] == (((id(og),), 0, 0, False),) and orders[id(b)] == (((id(og),), 1, 1, False),)
    og.set_child_index_order([1, 0])
    diff = compiler.sync()
    assert {i.key[-1] for i in diff.restyled} == {id(a), id(b)}
    assert compiler.items[(id(a),)].order == (((id(og),), 1, 0, False),)
    assert not compiler.items[(id(a),)].static


def test_child_index_order_exceptions_and_capabilities():
    og = group_of(OrderedGroup, Group(), Group())
    for bad in ([0, 0], [0], [0, 2], [1, 0, 2]):
        with pytest.raises(IllegalArgumentException):
            og.set_child_index_order(bad)
    dg = group_of(DecalGroup, Group(), Group())
    with pytest.raises(IllegalArgumentException):
        dg.set_child_index_order([1, 1])
    root = BranchGroup()
    root.add_child(dg)
    root.compile()
    with pytest.raises(CapabilityNotSetException):
        dg.set_child_index_order([1, 0])
    assert dg.get_child_index_order() is None  # READ is a default read capability
    assert DecalGroup.ALLOW_CHILD_INDEX_ORDER_READ == 17 and DecalGroup.ALLOW_CHILD_INDEX_ORDER_WRITE == 18


def test_decal_group_clones_as_a_decal_group():
    dg = group_of(DecalGroup, Group(), Group())
    dg.set_child_index_order([1, 0])
    copy = dg.clone_tree()
    assert type(copy) is DecalGroup and copy.get_child_index_order() == [1, 0]
    assert isinstance(copy, OrderedGroup) and copy.numChildren() == 2
