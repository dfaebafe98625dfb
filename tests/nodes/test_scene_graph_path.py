"""SceneGraphPath and Node.getLocalToVworld(SceneGraphPath, Transform3D) (Java3D SceneGraphPath, Node)."""

from types import SimpleNamespace

import pytest

from scenegraph import (
    BranchGroup,
    CapabilityNotSetException,
    Group,
    IllegalArgumentException,
    IllegalSharingException,
    Link,
    Locale,
    Node,
    RestrictedAccessException,
    SceneGraphPath,
    Shape3D,
    SharedGroup,
    Transform3D,
    TransformGroup,
    Vector3d,
    VirtualUniverse,
)


def translation(x, y, z):
    t = Transform3D()
    t.set(Vector3d(x, y, z))
    return t


def moved(node, x, y, z):
    tg = TransformGroup(translation(x, y, z))
    tg.add_child(node)
    return tg


@pytest.fixture
def two_links(locale):
    """One SharedGroup drawn through two Links: at x = +1 and at y = +2; the leaf sits at z = +5 in it."""
    leaf = Shape3D()
    inner = moved(leaf, 0, 0, 5)
    sg = SharedGroup()
    sg.add_child(inner)
    link_a, link_b = Link(sg), Link(sg)
    tg_a, tg_b = moved(link_a, 1, 0, 0), moved(link_b, 0, 2, 0)
    tg_a.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    root = BranchGroup()
    root.add_child(tg_a)
    root.add_child(tg_b)
    locale.add_branch_graph(root)
    return SimpleNamespace(
        locale=locale,
        leaf=leaf,
        inner=inner,
        sg=sg,
        link_a=link_a,
        link_b=link_b,
        tg_a=tg_a,
        tg_b=tg_b,
        root=root,
    )


# -- the path object -----------------------------------------------------------------------------------
def test_constructors_and_defaults(locale):
    empty = SceneGraphPath()
    assert empty.get_locale() is None and empty.get_object() is None and empty.node_count() == 0
    assert empty.get_transform() == Transform3D()
    leaf = Shape3D()
    path = SceneGraphPath(locale, leaf)
    assert path.getLocale() is locale and path.getObject() is leaf and path.nodeCount() == 0
    g, link = Group(), Link()
    nodes = [g, link]
    path = SceneGraphPath(locale, nodes, leaf)
    nodes.append(Group())  # the array is copied
    assert path.node_count() == 2 and path.get_node(0) is g and path.get_node(1) is link
    with pytest.raises(TypeError):
        SceneGraphPath(locale)
    with pytest.raises(TypeError):
        SceneGraphPath(locale, [g], leaf, None)
    with pytest.raises(TypeError):
        SceneGraphPath("not a locale", leaf)
    with pytest.raises(TypeError):
        SceneGraphPath(locale, ["not a node"], leaf)


def test_setters_and_getters(locale):
    path = SceneGraphPath()
    leaf, a, b, c = Shape3D(), Group(), Link(), Group()
    path.set_locale(locale)
    path.set_object(leaf)
    path.set_nodes([a, b])
    assert (path.get_locale(), path.get_object(), path.node_count()) == (locale, leaf, 2)
    path.set_node(1, c)
    assert path.get_node(1) is c
    path.set_nodes([])
    assert path.node_count() == 0
    path.set_nodes(None)
    with pytest.raises(IndexError):
        path.get_node(0)  # no array (Java: ArrayIndexOutOfBoundsException)
    with pytest.raises(IndexError):
        path.set_node(0, a)  # no array (Java: NullPointerException)
    path.set_nodes([a])
    with pytest.raises(IndexError):
        path.get_node(1)
    with pytest.raises(IndexError):
        path.get_node(-1)
    copy = SceneGraphPath()
    copy.set(path)
    assert copy.equals(path) and copy.get_node(0) is a
    path.set_node(0, c)
    assert copy.get_node(0) is a  # set() copies the array


def test_transform_is_copied_in_and_out():
    path = SceneGraphPath()
    t = translation(1, 2, 3)
    path.set_transform(t)
    t.set_identity()
    got = path.get_transform()
    assert got == translation(1, 2, 3)
    got.set_identity()
    assert path.get_transform() == translation(1, 2, 3)


def test_equals_hash_code_and_is_same_path(locale):
    leaf, g, link, other_link = Shape3D(), Group(), Link(), Link()
    a = SceneGraphPath(locale, [g, link], leaf)
    b = SceneGraphPath(locale, [g, link], leaf)
    assert a.equals(b) and a == b and a.hash_code() == b.hashCode()
    b.set_transform(translation(0, 0, 1))
    assert not a.equals(b) and a != b
    assert not a.equals(SceneGraphPath(locale, [link], leaf))
    assert not a.equals(SceneGraphPath(locale, [link, g], leaf))
    assert not a.equals("path")
    # isSamePath compares the Locale, the terminal node and the Links only
    assert a.is_same_path(SceneGraphPath(locale, [link], leaf))
    assert a.isSamePath(SceneGraphPath(locale, [Group(), link, Group()], leaf))
    assert not a.is_same_path(SceneGraphPath(locale, [other_link], leaf))
    assert not a.is_same_path(SceneGraphPath(locale, [link, other_link], leaf))
    assert not a.is_same_path(SceneGraphPath(locale, [g], leaf))
    assert not a.is_same_path(SceneGraphPath(locale, [link], Shape3D()))
    assert not a.is_same_path(SceneGraphPath(Locale(VirtualUniverse()), [link], leaf))
    assert SceneGraphPath(locale, leaf).is_same_path(SceneGraphPath(locale, [g], leaf))
    with pytest.raises(TypeError):
        hash(a)  # mutable, as Transform3D


def test_string_form(locale):
    leaf = Shape3D()
    leaf.set_user_data("the leaf")
    g = Group()
    text = str(SceneGraphPath(locale, [g, Link()], leaf))
    assert "Group : Link : Shape3D, the leaf" in text and "LocalToVworld Transform:" in text
    assert SceneGraphPath().toString().startswith("<")
    assert "SceneGraphPath(" in repr(SceneGraphPath(locale, leaf))


# -- getLocalToVworld(path, t) ----------------------------------------------------------------------------
def test_two_links_give_two_transforms(two_links):
    g = two_links
    locale, leaf = g.locale, g.leaf
    via_a = leaf.get_local_to_vworld(SceneGraphPath(locale, [g.link_a], leaf), Transform3D())
    via_b = leaf.getLocalToVworld(SceneGraphPath(locale, [g.link_b], leaf), Transform3D())
    assert via_a == translation(1, 0, 5)
    assert via_b == translation(0, 2, 5)
    # the node's own transform is not included: the TransformGroup sees only the Link's side
    assert g.inner.get_local_to_vworld(SceneGraphPath(locale, [g.link_b], g.inner)) == translation(0, 2, 0)
    # t is filled and returned; without t a new Transform3D comes back
    t = Transform3D()
    assert leaf.get_local_to_vworld(SceneGraphPath(locale, [g.link_a], leaf), t) is t
    assert t == translation(1, 0, 5)
    # the one-argument form still refuses: which Link?
    with pytest.raises(IllegalSharingException):
        leaf.get_local_to_vworld()
    with pytest.raises(IllegalSharingException):
        leaf.get_local_to_vworld(Transform3D())


def test_path_may_list_other_interior_nodes(two_links):
    g = two_links
    locale, leaf = g.locale, g.leaf
    path = SceneGraphPath(locale, [g.root, g.tg_b, g.link_b, g.sg, g.inner], leaf)
    assert leaf.get_local_to_vworld(path) == translation(0, 2, 5)
    with pytest.raises(IllegalArgumentException):  # out of order
        leaf.get_local_to_vworld(SceneGraphPath(locale, [g.link_b, g.tg_b], leaf))
    with pytest.raises(IllegalArgumentException):  # tg_a is not on the way through link_b
        leaf.get_local_to_vworld(SceneGraphPath(locale, [g.tg_a, g.link_b], leaf))


def test_transform_changes_are_seen(two_links):
    g = two_links
    locale, leaf = g.locale, g.leaf
    path = SceneGraphPath(locale, [g.link_a], leaf)
    assert leaf.get_local_to_vworld(path) == translation(1, 0, 5)
    g.tg_a.set_transform(translation(-1, 0, 0))
    assert leaf.get_local_to_vworld(path) == translation(-1, 0, 5)
    assert leaf.get_local_to_vworld(SceneGraphPath(locale, [g.link_b], leaf)) == translation(0, 2, 5)


def test_nested_shared_groups(locale):
    leaf = Shape3D()
    inner_sg = SharedGroup()
    inner_sg.add_child(moved(leaf, 0, 0, 1))
    outer_sg = SharedGroup()
    inner_link_1, inner_link_2 = Link(inner_sg), Link(inner_sg)
    outer_sg.add_child(moved(inner_link_1, 10, 0, 0))
    outer_sg.add_child(moved(inner_link_2, 20, 0, 0))
    outer_link = Link(outer_sg)
    root = BranchGroup()
    root.add_child(moved(outer_link, 0, 100, 0))
    locale.add_branch_graph(root)
    first = SceneGraphPath(locale, [outer_link, inner_link_1], leaf)
    second = SceneGraphPath(locale, [outer_link, inner_link_2], leaf)
    assert leaf.get_local_to_vworld(first) == translation(10, 100, 1)
    assert leaf.get_local_to_vworld(second) == translation(20, 100, 1)
    with pytest.raises(IllegalArgumentException):  # the outer Link is missing
        leaf.get_local_to_vworld(SceneGraphPath(locale, [inner_link_1], leaf))
    with pytest.raises(IllegalArgumentException):  # Links in the wrong order
        leaf.get_local_to_vworld(SceneGraphPath(locale, [inner_link_1, outer_link], leaf))


def test_wrong_last_node_is_an_illegal_argument(two_links):
    g = two_links
    locale, leaf = g.locale, g.leaf
    with pytest.raises(IllegalArgumentException, match="ends at"):
        leaf.get_local_to_vworld(SceneGraphPath(locale, [g.link_a], g.inner), Transform3D())
    with pytest.raises(IllegalArgumentException):
        leaf.get_local_to_vworld(SceneGraphPath(locale, [g.link_a], None))


def test_bad_paths_are_illegal_arguments(two_links):
    g = two_links
    locale, leaf = g.locale, g.leaf
    with pytest.raises(IllegalArgumentException, match="no Locale"):
        leaf.get_local_to_vworld(SceneGraphPath(None, [g.link_a], leaf))
    with pytest.raises(IllegalArgumentException, match="Link"):
        leaf.get_local_to_vworld(SceneGraphPath(locale, leaf))  # no Link at all
    with pytest.raises(IllegalArgumentException):  # a Link to another SharedGroup
        other = SharedGroup()
        leaf.get_local_to_vworld(SceneGraphPath(locale, [Link(other)], leaf))
    with pytest.raises(IllegalArgumentException, match="Locale"):
        leaf.get_local_to_vworld(SceneGraphPath(Locale(VirtualUniverse()), [g.link_a], leaf))


def test_node_must_be_live(locale):
    leaf = Shape3D()
    sg = SharedGroup()
    sg.add_child(leaf)
    link = Link(sg)
    with pytest.raises(RestrictedAccessException):
        leaf.get_local_to_vworld(SceneGraphPath(locale, [link], leaf), Transform3D())
    root = BranchGroup()
    root.add_child(link)
    root.compile()
    with pytest.raises(RestrictedAccessException):  # compiled is not live
        leaf.get_local_to_vworld(SceneGraphPath(locale, [link], leaf))


def test_node_not_under_a_shared_group_is_illegal_sharing(locale):
    leaf = Shape3D()
    root = BranchGroup()
    root.add_child(moved(leaf, 1, 1, 1))
    locale.add_branch_graph(root)
    with pytest.raises(IllegalSharingException):
        leaf.get_local_to_vworld(SceneGraphPath(locale, leaf), Transform3D())
    assert leaf.get_local_to_vworld() == translation(1, 1, 1)  # the one-argument form


def test_capability_is_needed(locale):
    leaf = Shape3D()
    leaf.clear_capability(Node.ALLOW_LOCAL_TO_VWORLD_READ)
    sg = SharedGroup()
    sg.add_child(leaf)
    link = Link(sg)
    root = BranchGroup()
    root.add_child(link)
    locale.add_branch_graph(root)
    with pytest.raises(CapabilityNotSetException):
        leaf.get_local_to_vworld(SceneGraphPath(locale, [link], leaf), Transform3D())


def test_one_argument_form_keeps_working():
    leaf = Shape3D()
    tg = moved(leaf, 3, 0, 0)
    t = Transform3D()
    assert leaf.get_local_to_vworld() == translation(3, 0, 0)
    assert leaf.get_local_to_vworld(t) is t and t == translation(3, 0, 0)
    assert leaf.get_local_to_vworld(t=Transform3D()) == translation(3, 0, 0)
    assert leaf.getLocalToVworld() == leaf.local_to_vworld == translation(3, 0, 0)
    assert tg.get_local_to_vworld() == Transform3D()
    with pytest.raises(TypeError):
        leaf.get_local_to_vworld("t")
    with pytest.raises(TypeError):
        leaf.get_local_to_vworld(Transform3D(), Transform3D())
