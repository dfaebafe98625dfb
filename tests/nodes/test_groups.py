"""Group, BranchGroup, Switch, OrderedGroup, SharedGroup/Link rules (Java3D's Group, GroupRetained.checkValidChild, BranchGroup, Locale)."""

import pytest

from scenegraph import (
    BitSet,
    BranchGroup,
    CapabilityNotSetException,
    Group,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    Link,
    Locale,
    MultipleParentException,
    OrderedGroup,
    RestrictedAccessException,
    SceneGraphCycleException,
    Shape3D,
    SharedGroup,
    Switch,
    TransformGroup,
    ViewPlatform,
    VirtualUniverse,
)


def live_group(locale, *caps):
    root = BranchGroup()
    for cap in caps:
        root.set_capability(cap)
    locale.add_branch_graph(root)
    return root


# -- children ------------------------------------------------------------------
def test_child_list_operations():
    g = Group()
    a, b, c, d = TransformGroup(), Shape3D(), BranchGroup(), Switch()
    g.addChild(a)
    g.add_child(b)
    g.insertChild(c, 0)
    assert list(g.getAllChildren()) == [c, a, b]
    assert g.numChildren() == 3 and g.get_child(1) is a and g.indexOfChild(b) == 2
    assert g.index_of_child(d) == -1
    g.setChild(d, 1)
    assert g.children == (c, d, b) and a.get_parent() is None and d.getParent() is g
    g.removeChild(0)
    assert g.children == (d, b) and c.get_parent() is None
    g.remove_child(b)
    assert g.children == (d,)
    g.remove_child(a)  # not a child: ignored, as in Java3D
    g.removeAllChildren()
    assert g.num_children() == 0 and d.get_parent() is None


def test_enumeration_is_java_and_python():
    g = Group()
    kids = [Shape3D(), Shape3D()]
    for k in kids:
        g.add_child(k)
    e = g.getAllChildren()
    seen = []
    while e.hasMoreElements():
        seen.append(e.nextElement())
    assert seen == kids and list(g) == kids and len(g) == 2


def test_index_errors_name_the_group():
    g = Group()
    g.set_name("holder")
    with pytest.raises(IndexError, match="holder"):
        g.get_child(0)
    with pytest.raises(IndexError):
        g.insert_child(Shape3D(), 1)
    with pytest.raises(TypeError, match="Node"):
        g.add_child("not a node")


def test_none_children_are_allowed_as_in_java3d():
    g = Group()
    g.add_child(None)
    g.add_child(Shape3D())
    assert g.num_children() == 2 and g.get_child(0) is None
    assert g.get_bounds() is not None


def test_one_parent_only():
    a, b = Group(), Group()
    child = TransformGroup()
    child.set_name("kid")
    a.add_child(child)
    with pytest.raises(MultipleParentException, match="kid") as info:
        b.add_child(child)
    assert isinstance(info.value, ValueError) and isinstance(info.value, IllegalSharingException)
    assert b.num_children() == 0 and child.get_parent() is a  # nothing damaged
    with pytest.raises(MultipleParentException):
        b.insert_child(child, 0)
    b.add_child(Shape3D())
    with pytest.raises(MultipleParentException):
        b.set_child(child, 0)


def test_branch_attached_to_locale_cannot_be_a_child(locale):
    bg = BranchGroup()
    locale.add_branch_graph(bg)
    with pytest.raises(MultipleParentException):
        Group().add_child(bg)
    with pytest.raises(MultipleParentException):
        locale.add_branch_graph(bg)


def test_branch_with_parent_cannot_go_to_locale(locale):
    g, bg = Group(), BranchGroup()
    g.add_child(bg)
    with pytest.raises(MultipleParentException, match="already has a parent"):
        locale.add_branch_graph(bg)


def test_no_cycles_through_children():
    a, b = Group(), Group()
    a.add_child(b)
    with pytest.raises(SceneGraphCycleException):
        b.add_child(a)
    with pytest.raises(SceneGraphCycleException):
        a.add_child(a)
    assert b.num_children() == 0


def test_shared_group_is_never_a_child():
    with pytest.raises(IllegalArgumentException, match="Link") as info:
        Group().add_child(SharedGroup())
    assert isinstance(info.value, ValueError)


# -- live and compiled groups ---------------------------------------------------
def test_live_group_accepts_only_branch_groups(locale):
    root = live_group(locale, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE)
    with pytest.raises(RestrictedAccessException, match="only a BranchGroup") as info:
        root.add_child(TransformGroup())
    assert not isinstance(info.value, CapabilityNotSetException)
    bg = BranchGroup()
    bg.add_child(TransformGroup())
    root.add_child(bg)
    assert bg.is_live() and bg.get_child(0).is_live()


def test_live_add_needs_extend(locale):
    root = live_group(locale)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_CHILDREN_EXTEND"):
        root.add_child(BranchGroup())
    assert root._children == []


def test_live_insert_and_set_need_write(locale):
    root = live_group(locale, Group.ALLOW_CHILDREN_EXTEND)
    first = BranchGroup()
    root.add_child(first)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_CHILDREN_WRITE"):
        root.insert_child(BranchGroup(), 0)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_CHILDREN_WRITE"):
        root.set_child(BranchGroup(), 0)


def test_live_remove_needs_write_and_detach(locale):
    root = live_group(locale, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE)
    stuck, loose = BranchGroup(), BranchGroup()
    loose.set_capability(BranchGroup.ALLOW_DETACH)
    root.add_child(stuck)
    root.add_child(loose)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_DETACH"):
        root.remove_child(0)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_DETACH"):
        root.remove_all_children()
    assert root.num_children() == 2
    root.remove_child(loose)
    assert not loose.is_live() and loose.get_parent() is None


def test_live_set_child_needs_old_child_detach(locale):
    root = live_group(locale, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE)
    old = BranchGroup()
    root.add_child(old)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_DETACH"):
        root.set_child(BranchGroup(), 0)
    old_ok = BranchGroup()
    old_ok.set_capability(BranchGroup.ALLOW_DETACH)
    root.add_child(old_ok)
    new = BranchGroup()
    root.set_child(new, 1)
    assert new.is_live() and not old_ok.is_live()


def test_live_children_read_needs_bit(locale):
    root = BranchGroup()
    root.clear_capability(Group.ALLOW_CHILDREN_READ)
    locale.add_branch_graph(root)
    for call in (root.num_children, root.get_all_children, lambda: root.get_child(0), lambda: root.index_of_child(None)):
        with pytest.raises(CapabilityNotSetException, match="ALLOW_CHILDREN_READ"):
            call()


def test_compiled_group_rules():
    root = BranchGroup()
    root.compile()
    with pytest.raises(RestrictedAccessException):
        root.add_child(Shape3D())
    with pytest.raises(CapabilityNotSetException):
        root.add_child(BranchGroup())


def test_compile_rules(locale):
    bg = BranchGroup()
    bg.compile()
    bg.compile()  # twice: a no-op
    assert bg.is_compiled()
    live = BranchGroup()
    locale.add_branch_graph(live)
    with pytest.raises(RestrictedAccessException, match="cannot compile a live"):
        live.compile()


def test_detach(locale):
    g = Group()
    bg = BranchGroup()
    g.add_child(bg)
    bg.detach()  # not live: just unparents
    assert bg.get_parent() is None and g.num_children() == 0
    live = BranchGroup()
    locale.add_branch_graph(live)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_DETACH"):
        live.detach()
    root = live_group(locale, Group.ALLOW_CHILDREN_EXTEND)
    child = BranchGroup()
    child.set_capability(BranchGroup.ALLOW_DETACH)
    root.add_child(child)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_CHILDREN_WRITE"):
        child.detach()  # the live parent needs ALLOW_CHILDREN_WRITE


def test_detach_from_locale(locale):
    bg = BranchGroup()
    bg.set_capability(BranchGroup.ALLOW_DETACH)
    locale.add_branch_graph(bg)
    bg.detach()
    assert locale.num_branch_graphs() == 0 and not bg.is_live()
    locale.add_branch_graph(bg)  # may be attached again
    assert bg.is_live()


def test_move_to(locale):
    a = live_group(locale, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE)
    b = live_group(locale, Group.ALLOW_CHILDREN_EXTEND)
    bg = BranchGroup()
    bg.set_capability(BranchGroup.ALLOW_DETACH)
    a.add_child(bg)
    b.moveTo(bg)
    assert bg.get_parent() is b and a.num_children() == 0 and bg.is_live()


def test_failed_live_add_leaves_graph_unchanged(locale):
    root = live_group(locale, Group.ALLOW_CHILDREN_EXTEND)
    bg = BranchGroup()
    g = Group()
    g.add_child(ViewPlatform())
    sg = SharedGroup()
    sg.add_child(g)
    bg.add_child(Link(sg))
    with pytest.raises(IllegalSharingException, match="ViewPlatform"):
        root.add_child(bg)
    assert root.num_children() == 0 and bg.get_parent() is None and not bg.is_live()


# -- Switch ---------------------------------------------------------------------
def test_switch_defaults_and_current_child():
    sw = Switch()
    assert sw.get_which_child() == Switch.CHILD_NONE
    a, b = Shape3D(), Shape3D()
    sw.add_child(a)
    sw.add_child(b)
    assert sw.currentChild() is None and sw._render_children() == []
    sw.setWhichChild(1)
    assert sw.current_child() is b and sw._render_children() == [b]
    sw.which_child = 5
    assert sw.current_child() is None and sw._render_children() == []
    sw.set_which_child(Switch.CHILD_ALL)
    assert sw._render_children() == [a, b]


def test_switch_mask():
    kids = [Shape3D() for _ in range(4)]
    mask = BitSet()
    mask.set(0)
    mask.set(2)
    sw = Switch(Switch.CHILD_MASK, mask)
    for k in kids:
        sw.add_child(k)
    assert sw._render_children() == [kids[0], kids[2]]
    sw.set_child_mask({1, 3})
    assert sw._render_children() == [kids[1], kids[3]]
    sw.child_mask = [True, False, False, True]
    assert sw.get_child_mask() == BitSet([0, 3])
    mask.set(1)  # the Switch keeps a copy
    assert sw.get_child_mask() == BitSet([0, 3])


def test_switch_live_write_needs_bit(locale):
    sw = Switch()
    bg = BranchGroup()
    bg.add_child(sw)
    locale.add_branch_graph(bg)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_SWITCH_WRITE"):
        sw.set_which_child(0)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_SWITCH_WRITE"):
        sw.set_child_mask(BitSet())
    assert sw.get_which_child() == Switch.CHILD_NONE


def test_switch_rejects_bad_which():
    with pytest.raises(IllegalArgumentException):
        Switch(-4)
    with pytest.raises(TypeError):
        Switch().set_which_child("0")


# -- OrderedGroup --------------------------------------------------------------
def test_ordered_group_order():
    og = OrderedGroup()
    kids = [Shape3D() for _ in range(3)]
    for k in kids:
        og.add_child(k)
    assert og.get_child_index_order() is None and og._render_children() == kids
    og.setChildIndexOrder([2, 0, 1])
    assert og._render_children() == [kids[2], kids[0], kids[1]]
    extra = Shape3D()
    og.add_child(extra)  # appended to the order too
    assert og.get_child_index_order() == [2, 0, 1, 3]
    og.remove_child(0)
    assert og.get_child_index_order() == [1, 0, 2]
    assert og._render_children() == [kids[2], kids[1], extra]
    with pytest.raises(IllegalStateException):
        og.insert_child(Shape3D(), 0)
    og.set_child_index_order(None)
    og.insert_child(Shape3D(), 0)


def test_ordered_group_rejects_bad_order():
    og = OrderedGroup()
    og.add_child(Shape3D())
    og.add_child(Shape3D())
    for bad in ([0, 0], [0], [1, 2], [0, 1, 2]):
        with pytest.raises(IllegalArgumentException, match="permutation"):
            og.set_child_index_order(bad)


def test_ordered_group_add_with_order_and_detach_renumbers():
    og = OrderedGroup()
    a = Shape3D()
    og.add_child(a)
    bg = BranchGroup()
    og.addChild(bg, [1, 0])
    assert og._render_children() == [bg, a]
    bg.detach()
    assert og.get_child_index_order() == [0]


# -- SharedGroup and Link -------------------------------------------------------
def test_shared_group_through_links(locale):
    sg = SharedGroup()
    shape = Shape3D()
    sg.add_child(shape)
    l1, l2 = Link(sg), Link()
    l2.setSharedGroup(sg)
    assert set(sg.get_links()) == {l1, l2} and l2.get_shared_group() is sg
    a, b = BranchGroup(), BranchGroup()
    for bg in (a, b):
        bg.set_capability(BranchGroup.ALLOW_DETACH)
    a.add_child(l1)
    b.add_child(l2)
    locale.add_branch_graph(a)
    assert sg.is_live() and shape.is_live()
    locale.add_branch_graph(b)
    a.detach()
    assert sg.is_live()  # still reached through l2
    b.detach()
    assert not sg.is_live() and not shape.is_live()


def test_link_cycle_detected(locale):
    sg = SharedGroup()
    sg.add_child(Link(sg))
    bg = BranchGroup()
    bg.add_child(Link(sg))
    with pytest.raises(SceneGraphCycleException):
        bg.compile()
    with pytest.raises(SceneGraphCycleException):
        bg.get_bounds()
    with pytest.raises(SceneGraphCycleException):
        locale.add_branch_graph(bg)
    assert not bg.is_live() and locale.num_branch_graphs() == 0


def test_live_link_write_needs_bit(locale):
    link = Link()
    bg = BranchGroup()
    bg.add_child(link)
    locale.add_branch_graph(bg)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_SHARED_GROUP_WRITE"):
        link.set_shared_group(SharedGroup())


def test_live_link_retarget_moves_liveness(locale):
    link = Link()
    link.set_capability(Link.ALLOW_SHARED_GROUP_WRITE)
    bg = BranchGroup()
    bg.add_child(link)
    locale.add_branch_graph(bg)
    first, second = SharedGroup(), SharedGroup()
    link.set_shared_group(first)
    assert first.is_live()
    link.shared_group = second
    assert second.is_live() and not first.is_live() and link not in first.get_links()


def test_shared_group_compile():
    sg = SharedGroup()
    sg.add_child(Shape3D())
    sg.compile()
    assert sg.is_compiled() and sg.get_child(0).is_compiled()


def test_view_platform_under_shared_group_rejected(locale):
    sg = SharedGroup()
    sg.add_child(ViewPlatform())
    bg = BranchGroup()
    bg.add_child(Link(sg))
    with pytest.raises(IllegalSharingException):
        locale.add_branch_graph(bg)


# -- Locale / VirtualUniverse ---------------------------------------------------
def test_locale_branch_graphs():
    universe = VirtualUniverse()
    locale = Locale(universe)
    assert universe.numLocales() == 1 and list(universe.getAllLocales()) == [locale]
    a, b, c = BranchGroup(), BranchGroup(), BranchGroup()
    for bg in (a, b, c):
        bg.set_capability(BranchGroup.ALLOW_DETACH)
    locale.addBranchGraph(a)
    locale.addBranchGraph(b)
    locale.replaceBranchGraph(a, c)
    assert list(locale.getAllBranchGraphs()) == [c, b] and not a.is_live() and c.is_live()
    locale.removeBranchGraph(b)
    assert locale.numBranchGraphs() == 1 and b.get_locale() is None
    assert c.getLocale() is locale
    universe.removeAllLocales()
    assert not c.is_live() and universe.num_locales() == 0
    with pytest.raises(IllegalStateException):
        locale.add_branch_graph(BranchGroup())


def test_remove_branch_graph_always_needs_detach(locale):
    bg = BranchGroup()
    locale.add_branch_graph(bg)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_DETACH"):
        locale.remove_branch_graph(bg)
    loose = BranchGroup()
    with pytest.raises(CapabilityNotSetException):
        locale.remove_branch_graph(loose)  # checked even when not live, as in Java3D


def test_deep_graph_goes_live_without_recursion_limit(locale):
    root = BranchGroup()
    node = root
    for _ in range(5000):
        child = TransformGroup()
        node.add_child(child)
        node = child
    locale.add_branch_graph(root)
    assert node.is_live()
    assert root.get_bounds() is not None
