"""Capability bits and the live/compiled rules of SceneGraphObject (Java3D's SceneGraphObject)."""

import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    CapabilityNotSetException,
    Group,
    Link,
    Material,
    Node,
    OrderedGroup,
    RestrictedAccessException,
    Shape3D,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    ViewPlatform,
)

READ_BITS = {
    Node: [Node.ALLOW_BOUNDS_READ, Node.ALLOW_PICKABLE_READ, Node.ALLOW_COLLIDABLE_READ,
           Node.ALLOW_AUTO_COMPUTE_BOUNDS_READ, Node.ALLOW_LOCAL_TO_VWORLD_READ, Node.ALLOW_PARENT_READ,
           Node.ALLOW_LOCALE_READ],
    Group: [Group.ALLOW_CHILDREN_READ, Group.ALLOW_COLLISION_BOUNDS_READ],
    TransformGroup: [TransformGroup.ALLOW_TRANSFORM_READ],
    Switch: [Switch.ALLOW_SWITCH_READ],
    OrderedGroup: [OrderedGroup.ALLOW_CHILD_INDEX_ORDER_READ],
    SharedGroup: [SharedGroup.ALLOW_LINK_READ],
    Shape3D: [Shape3D.ALLOW_GEOMETRY_READ, Shape3D.ALLOW_APPEARANCE_READ, Shape3D.ALLOW_COLLISION_BOUNDS_READ,
              Shape3D.ALLOW_APPEARANCE_OVERRIDE_READ],
    Link: [Link.ALLOW_SHARED_GROUP_READ],
    ViewPlatform: [ViewPlatform.ALLOW_POLICY_READ],
}
WRITE_BITS = {
    Node: [Node.ALLOW_BOUNDS_WRITE, Node.ALLOW_PICKABLE_WRITE, Node.ALLOW_COLLIDABLE_WRITE,
           Node.ALLOW_AUTO_COMPUTE_BOUNDS_WRITE, Node.ENABLE_PICK_REPORTING, Node.ENABLE_COLLISION_REPORTING],
    Group: [Group.ALLOW_CHILDREN_WRITE, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_COLLISION_BOUNDS_WRITE],
    BranchGroup: [BranchGroup.ALLOW_DETACH],
    TransformGroup: [TransformGroup.ALLOW_TRANSFORM_WRITE],
    Switch: [Switch.ALLOW_SWITCH_WRITE],
    Shape3D: [Shape3D.ALLOW_GEOMETRY_WRITE, Shape3D.ALLOW_APPEARANCE_WRITE],
    Link: [Link.ALLOW_SHARED_GROUP_WRITE],
    ViewPlatform: [ViewPlatform.ALLOW_POLICY_WRITE],
}
CONCRETE = [BranchGroup, TransformGroup, Switch, OrderedGroup, SharedGroup, Shape3D, Link, ViewPlatform, Group]


def _bits_for(cls, table):
    return [bit for klass, bits in table.items() if issubclass(cls, klass) for bit in bits]


@pytest.mark.parametrize("cls", CONCRETE)
def test_read_bits_set_write_bits_clear_by_default(cls):
    obj = cls()
    for bit in _bits_for(cls, READ_BITS):
        assert obj.get_capability(bit), (cls.__name__, cls.capability_name(bit))
    for bit in _bits_for(cls, WRITE_BITS):
        assert not obj.getCapability(bit), (cls.__name__, cls.capability_name(bit))


def test_capability_values_match_java3d():
    assert (TransformGroup.ALLOW_TRANSFORM_READ, TransformGroup.ALLOW_TRANSFORM_WRITE) == (17, 18)
    assert (Group.ALLOW_CHILDREN_READ, Group.ALLOW_CHILDREN_WRITE, Group.ALLOW_CHILDREN_EXTEND) == (12, 13, 14)
    assert BranchGroup.ALLOW_DETACH == 17
    assert (Node.ALLOW_PARENT_READ, Node.ALLOW_LOCALE_READ, Node.ALLOW_LOCAL_TO_VWORLD_READ) == (46, 47, 11)
    assert (Switch.CHILD_NONE, Switch.CHILD_ALL, Switch.CHILD_MASK) == (-1, -2, -3)


def test_set_and_clear_before_live():
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    assert tg.getCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.clear_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    assert not tg.get_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.clear_capability(TransformGroup.ALLOW_TRANSFORM_READ)
    assert not tg.get_capability(TransformGroup.ALLOW_TRANSFORM_READ)


def test_capability_change_on_live_object_is_restricted(make_live):
    tg = TransformGroup()
    make_live(tg)
    with pytest.raises(RestrictedAccessException, match="live"):
        tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    with pytest.raises(RestrictedAccessException):
        tg.clearCapability(TransformGroup.ALLOW_TRANSFORM_READ)
    assert tg.getCapability(TransformGroup.ALLOW_TRANSFORM_READ)  # reading bits is always allowed


def test_capability_change_on_compiled_object_is_restricted():
    bg = BranchGroup()
    tg = TransformGroup()
    bg.add_child(tg)
    bg.compile()
    for obj in (bg, tg):
        with pytest.raises(RestrictedAccessException, match="compiled"):
            obj.set_capability(Group.ALLOW_CHILDREN_EXTEND)
    # CapabilityNotSetException is not what is raised here: the bits themselves are frozen
    with pytest.raises(RestrictedAccessException) as info:
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    assert not isinstance(info.value, CapabilityNotSetException)


def test_fresh_object_ignores_bits():
    tg = TransformGroup()
    tg.clear_capability(TransformGroup.ALLOW_TRANSFORM_READ)
    tg.set_transform(Transform3D())  # no WRITE bit, not live: allowed
    assert tg.get_transform() == Transform3D()  # no READ bit, not live: allowed


def test_guarded_write_on_live_node_raises_and_names_the_node(make_live):
    tg = TransformGroup()
    tg.set_name("arm")
    make_live(tg)
    with pytest.raises(CapabilityNotSetException) as info:
        tg.setTransform(Transform3D())
    message = str(info.value)
    assert "TransformGroup 'arm'" in message
    assert "ALLOW_TRANSFORM_WRITE" in message and "bit 18" in message
    assert "BranchGroup > TransformGroup 'arm'" in message  # the scene-graph path
    assert isinstance(info.value, RuntimeError)
    tg.getTransform()  # READ is set by default


def test_guarded_access_works_with_bit_set_before_live(make_live):
    tg = TransformGroup()
    tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    make_live(tg)
    t = Transform3D()
    t.set_translation([1, 2, 3])
    tg.set_transform(t)
    assert tg.get_transform() == t


def test_cleared_read_bit_blocks_reads_when_compiled():
    bg = BranchGroup()
    tg = TransformGroup()
    tg.clear_capability(TransformGroup.ALLOW_TRANSFORM_READ)
    tg.clear_capability(Node.ALLOW_PARENT_READ)
    bg.add_child(tg)
    bg.compile()
    with pytest.raises(CapabilityNotSetException, match="ALLOW_TRANSFORM_READ"):
        tg.get_transform()
    with pytest.raises(CapabilityNotSetException, match="ALLOW_PARENT_READ"):
        tg.get_parent()


def test_bits_are_indices_not_masks():
    tg = TransformGroup()
    with pytest.raises(ValueError, match="out of range"):
        tg.set_capability(1 << 17)
    with pytest.raises(TypeError):
        tg.set_capability("ALLOW_TRANSFORM_WRITE")


def test_capability_is_frequent():
    tg = TransformGroup()
    assert tg.getCapabilityIsFrequent(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.clearCapabilityIsFrequent(TransformGroup.ALLOW_TRANSFORM_WRITE)
    assert not tg.get_capability_is_frequent(TransformGroup.ALLOW_TRANSFORM_WRITE)
    bg = BranchGroup()
    bg.add_child(tg)
    bg.compile()
    with pytest.raises(RestrictedAccessException):
        tg.set_capability_is_frequent(TransformGroup.ALLOW_TRANSFORM_WRITE)


def test_live_only_frequency_change_is_allowed(make_live):
    tg = TransformGroup()
    make_live(tg)
    tg.clear_capability_is_frequent(TransformGroup.ALLOW_TRANSFORM_READ)  # live, not compiled: allowed
    assert not tg.get_capability_is_frequent(TransformGroup.ALLOW_TRANSFORM_READ)


def test_user_data_and_name_need_no_capability(make_live):
    tg = TransformGroup()
    make_live(tg)
    tg.setUserData({"k": 1})
    tg.set_name("moved")
    assert tg.getUserData() == {"k": 1} and tg.user_data == {"k": 1}
    assert tg.getName() == "moved" and tg.name == "moved"
    assert str(tg).startswith("[moved] ")


def test_is_live_and_is_compiled(locale):
    bg = BranchGroup()
    tg = TransformGroup()
    bg.add_child(tg)
    assert not bg.isLive() and not tg.is_compiled()
    bg.compile()
    assert bg.is_compiled() and tg.isCompiled() and not tg.is_live()
    locale.addBranchGraph(bg)
    assert bg.is_live() and tg.is_live() and tg.live
    bg.set_capability  # bits frozen already; detach needs ALLOW_DETACH which is not set
    with pytest.raises(CapabilityNotSetException, match="ALLOW_DETACH"):
        locale.removeBranchGraph(bg)


def test_compiled_stays_compiled_after_detach(locale):
    bg = BranchGroup()
    bg.set_capability(BranchGroup.ALLOW_DETACH)
    bg.compile()
    locale.add_branch_graph(bg)
    bg.detach()
    assert not bg.is_live() and bg.is_compiled()


def test_node_component_goes_live_with_its_node(make_live):
    material = Material()
    appearance = Appearance()
    appearance.set_material(material)
    shape = Shape3D(None, appearance)
    assert not appearance.is_live()
    make_live(shape)
    assert appearance.is_live() and material.is_live()
    with pytest.raises(CapabilityNotSetException, match="ALLOW_COMPONENT_WRITE"):
        material.set_shininess(10)
    with pytest.raises(RestrictedAccessException):
        material.set_capability(Material.ALLOW_COMPONENT_WRITE)


def test_shared_component_stays_live_while_any_user_is_live(locale):
    appearance = Appearance()
    a, b = BranchGroup(), BranchGroup()
    for bg in (a, b):
        bg.set_capability(BranchGroup.ALLOW_DETACH)
        bg.add_child(Shape3D(None, appearance))
    locale.add_branch_graph(a)
    locale.add_branch_graph(b)
    assert appearance.is_live()
    a.detach()
    assert appearance.is_live()  # still used by b's shape
    b.detach()
    assert not appearance.is_live()


def test_node_component_compiled_with_branch():
    appearance = Appearance()
    bg = BranchGroup()
    bg.add_child(Shape3D(None, appearance))
    bg.compile()
    assert appearance.is_compiled()
    with pytest.raises(CapabilityNotSetException):
        appearance.set_material(Material())
