"""cloneTree, cloneNode, duplicateNode, NodeReferenceTable (Java3D's Node.cloneTree, NodeComponent)."""

import numpy as np
import pytest

from scenegraph import (
    AmbientLight,
    Appearance,
    Background,
    BitSet,
    BoundingBox,
    BoundingLeaf,
    BoundingSphere,
    BranchGroup,
    CapabilityNotSetException,
    Color3f,
    ColorCube,
    ColoringAttributes,
    DanglingReferenceException,
    DirectionalLight,
    ExponentialFog,
    GeometryArray,
    Group,
    ImageComponent,
    ImageComponent2D,
    IndexedTriangleArray,
    Leaf,
    LinearFog,
    Link,
    Material,
    NodeReferenceTable,
    OrderedGroup,
    Point3d,
    PointLight,
    PolygonAttributes,
    RenderingAttributes,
    RestrictedAccessException,
    SceneGraphCycleException,
    Shape3D,
    SharedGroup,
    SpotLight,
    Switch,
    Texture,
    Texture2D,
    TextureAttributes,
    TextureUnitState,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3d,
    ViewPlatform,
    snapshot,
)
from scenegraph.utils.geometry import Box, Cone, Cylinder, Primitive, Sphere
from scenegraph.utils.geometry import primitive as primitive_module
from scenegraph.utils.universe import ViewingPlatform


def translation(x, y, z):
    t = Transform3D()
    t.set(Vector3d(x, y, z))
    return t


def triangle():
    geometry = TriangleArray(3, GeometryArray.COORDINATES | GeometryArray.NORMALS)
    geometry.set_coordinates(0, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    return geometry


def walk(node):
    """Every node below ``node`` (pre-order), without recursion."""
    out, stack = [], [node]
    while stack:
        n = stack.pop()
        out.append(n)
        if isinstance(n, Group):
            stack.extend(reversed([c for c in n._children if c is not None]))
    return out


# -- the overloads ---------------------------------------------------------------------------------
def test_every_overload_gives_a_copy():
    table = NodeReferenceTable()
    tg = TransformGroup(translation(1, 2, 3))
    tg.add_child(Shape3D(triangle()))
    forms = [
        tg.cloneTree(),
        tg.cloneTree(True),
        tg.cloneTree(False, True),
        tg.cloneTree(table),
        tg.cloneTree(table, True),
        tg.cloneTree(table, True, True),
        tg.clone_tree(force_duplicate=True, allow_dangling_references=False),
    ]
    for copy in forms:
        assert type(copy) is TransformGroup and copy is not tg
        assert copy.get_transform() == tg.get_transform()
        assert copy.num_children() == 1 and copy.get_child(0) is not tg.get_child(0)
    with pytest.raises(TypeError):
        tg.clone_tree(True, False, True)
    with pytest.raises(TypeError):
        tg.clone_tree("yes")


def test_clone_tree_defaults_to_false_false():
    geometry = triangle()
    shape = Shape3D(geometry)
    assert shape.cloneTree().get_geometry() is geometry  # not forced
    light = DirectionalLight()
    light.add_scope(Group())
    with pytest.raises(DanglingReferenceException):  # dangling references not allowed
        light.cloneTree()


# -- what a copy takes over ----------------------------------------------------------------------------
def test_capability_bits_name_and_user_data_are_copied():
    data = {"id": 7}
    tg = TransformGroup()
    tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.clear_capability(TransformGroup.ALLOW_TRANSFORM_READ)
    tg.clear_capability_is_frequent(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.set_capability(Group.ENABLE_PICK_REPORTING)
    tg.set_name("arm")
    tg.set_user_data(data)
    copy = tg.cloneTree()
    for bit in range(64):
        assert copy.get_capability(bit) == tg.get_capability(bit), bit
        assert copy.get_capability_is_frequent(bit) == tg.get_capability_is_frequent(bit), bit
    assert copy.get_name() == "arm" and copy.get_user_data() is data
    assert str(copy).startswith("[arm] ")


def test_node_flags_and_bounds_are_copied():
    shape = Shape3D(triangle())
    shape.set_pickable(False)
    shape.set_collidable(False)
    shape.set_bounds_auto_compute(False)
    shape.set_bounds(BoundingSphere(Point3d(1, 2, 3), 4.0))
    shape.set_collision_bounds(BoundingBox())
    shape.set_appearance_override_enable(True)
    copy = shape.cloneTree()
    assert copy.get_pickable() is False and copy.get_collidable() is False
    assert copy.get_bounds_auto_compute() is False
    assert copy.get_bounds() == shape.get_bounds() and copy._user_bounds is not shape._user_bounds
    assert copy.get_collision_bounds() == shape.get_collision_bounds()
    assert copy.get_appearance_override_enable() is True


def test_group_copy_state():
    g = Group()
    g.set_collision_bounds(BoundingSphere(Point3d(0, 0, 0), 2.0))
    g.set_alternate_collision_target(True)
    g.add_child(Shape3D())
    g.add_child(None)
    g.add_child(BranchGroup())
    copy = g.cloneTree()
    assert type(copy) is Group
    assert copy.get_collision_bounds() == g.get_collision_bounds()
    assert copy.get_alternate_collision_target() is True
    kids = list(copy.get_all_children())
    assert [type(k) for k in kids] == [Shape3D, type(None), BranchGroup]
    assert all(k.get_parent() is copy for k in kids if k is not None)


def test_the_copy_is_a_new_detached_tree():
    parent = BranchGroup()
    tg = TransformGroup()
    parent.add_child(tg)
    shapes = [Shape3D(), Shape3D()]
    for s in shapes:
        tg.add_child(s)
    copy = tg.cloneTree()
    assert copy.get_parent() is None and not copy.is_live() and not copy.is_compiled()
    assert tg.get_parent() is parent and list(tg.get_all_children()) == shapes  # original untouched
    assert all(s.get_parent() is tg for s in shapes)
    assert {id(n) for n in walk(copy)}.isdisjoint({id(n) for n in walk(tg)})


def test_changing_the_copy_leaves_the_original_alone():
    tg = TransformGroup(translation(1, 0, 0))
    tg.add_child(Shape3D(triangle()))
    copy = tg.cloneTree()
    copy.set_transform(translation(0, 5, 0))
    copy.add_child(Shape3D())
    copy.get_child(0).set_pickable(False)
    copy.set_name("copy")
    assert tg.get_transform() == translation(1, 0, 0)
    assert tg.num_children() == 1 and tg.get_child(0).get_pickable() is True
    assert tg.get_name() is None


def test_switch_ordered_group_and_transform_group_keep_their_state():
    switch = Switch(Switch.CHILD_MASK, BitSet({0, 2}))
    for _ in range(3):
        switch.add_child(Shape3D())
    og = OrderedGroup()
    for _ in range(3):
        og.add_child(Shape3D())
    og.set_child_index_order([2, 0, 1])
    tg = TransformGroup(translation(3, 2, 1))
    tg.add_child(switch)
    tg.add_child(og)
    copy = tg.cloneTree()
    c_switch, c_og = copy.get_child(0), copy.get_child(1)
    assert copy.get_transform() == translation(3, 2, 1)
    assert type(c_switch) is Switch and c_switch.get_which_child() == Switch.CHILD_MASK
    assert c_switch.get_child_mask() == BitSet({0, 2}) and c_switch._mask is not switch._mask
    assert [c_switch._children.index(c) for c in c_switch._render_children()] == [0, 2]
    assert type(c_og) is OrderedGroup and c_og.get_child_index_order() == [2, 0, 1]
    assert [c_og._children.index(c) for c in c_og._render_children()] == [2, 0, 1]
    c_og.set_child_index_order([0, 1, 2])
    assert og.get_child_index_order() == [2, 0, 1]
    single = Switch(1)
    single.add_child(Shape3D())
    single.add_child(Shape3D())
    assert single.cloneTree().current_child() is not None


def test_branch_and_shared_groups_clone_as_their_own_kind():
    assert type(BranchGroup().cloneTree()) is BranchGroup
    sg = SharedGroup()
    sg.add_child(Shape3D())
    Link(sg)
    copy = sg.cloneTree()
    assert type(copy) is SharedGroup and copy.num_children() == 1 and copy.get_links() == ()


def test_view_platform_and_bounding_leaf():
    vp = ViewPlatform()
    vp.set_view_attach_policy(ViewPlatform.NOMINAL_SCREEN)
    vp.set_activation_radius(12.5)
    copy = vp.cloneTree()
    assert copy.get_view_attach_policy() == ViewPlatform.NOMINAL_SCREEN
    assert copy.get_activation_radius() == 12.5 and copy._views == []
    region = BoundingSphere(Point3d(1, 1, 1), 3.0)
    leaf = BoundingLeaf(region)
    leaf_copy = leaf.cloneTree()
    assert leaf_copy.get_region() == region and leaf_copy._region is not leaf._region


def test_lights_keep_their_state():
    bounds = BoundingSphere(Point3d(0, 0, 0), 10.0)
    lights = [
        AmbientLight(False, Color3f(0.1, 0.2, 0.3)),
        DirectionalLight(True, Color3f(1, 0, 0), Vector3d(0, -1, 0)),
        PointLight(Color3f(0, 1, 0), Point3d(1, 2, 3), Point3d(1, 0.5, 0.25)),
        SpotLight(Color3f(0, 0, 1), Point3d(0, 1, 0), Point3d(1, 0, 0), Vector3d(0, -1, 0), 0.5, 2.0),
    ]
    for light in lights:
        light.set_influencing_bounds(bounds)
        copy = light.cloneTree()
        assert type(copy) is type(light)
        assert copy.get_enable() == light.get_enable()
        assert tuple(copy.get_color()) == tuple(light.get_color())
        assert copy.get_influencing_bounds() == bounds
        getters = ("get_direction", "get_position", "get_attenuation", "get_spread_angle")
        getters += ("get_concentration",)
        for getter in getters:
            if hasattr(light, getter):
                a, b = getattr(copy, getter)(), getattr(light, getter)()
                assert (a == b) if isinstance(a, float) else tuple(a) == tuple(b), getter


def test_fogs_keep_their_state():
    linear = LinearFog(Color3f(0.5, 0.5, 0.5), 1.0, 9.0)
    exponential = ExponentialFog(0.2, 0.3, 0.4, 0.75)
    for fog in (linear, exponential):
        fog.set_influencing_bounds(BoundingSphere())
        copy = fog.cloneTree()
        assert type(copy) is type(fog)
        assert tuple(copy.get_color()) == tuple(fog.get_color())
        assert copy.get_influencing_bounds() == fog.get_influencing_bounds()
    copy = linear.cloneTree()
    assert (copy.get_front_distance(), copy.get_back_distance()) == (1.0, 9.0)
    assert exponential.cloneTree().get_density() == exponential.get_density()


def test_background_state_image_and_geometry():
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, 4, 4)
    background = Background(image)
    background.set_color(0.1, 0.2, 0.3)
    background.set_image_scale_mode(Background.SCALE_FIT_ALL)
    background.set_application_bounds(BoundingSphere())
    geometry = BranchGroup()
    geometry.add_child(Shape3D(triangle()))
    background.set_geometry(geometry)
    copy = background.cloneTree()
    assert tuple(copy.get_color()) == tuple(background.get_color())
    assert copy.get_image() is image  # shared by default
    assert copy.get_image_scale_mode() == Background.SCALE_FIT_ALL
    assert copy.get_application_bounds() == background.get_application_bounds()
    # Java3D (issue 563) clones the geometry branch with cloneTree(true)
    g = copy.get_geometry()
    assert isinstance(g, BranchGroup) and g is not geometry and g.get_parent() is None
    assert g.get_child(0).get_geometry() is not geometry.get_child(0).get_geometry()
    image.set_duplicate_on_clone_tree(True)
    assert background.cloneTree().get_image() is not image


# -- node components: shared or copied --------------------------------------------------------------------
def test_shape_geometry_and_appearance_are_shared_by_default():
    geometry, appearance = triangle(), Appearance(material=Material())
    shape = Shape3D(geometry, appearance)
    shape.add_geometry(triangle())
    copy = shape.cloneTree()
    assert copy.get_geometry(0) is geometry and copy.get_geometry(1) is shape.get_geometry(1)
    assert copy.get_appearance() is appearance
    assert copy in geometry._shapes  # a change of the shared geometry re-bounds the copy too


def test_duplicate_on_clone_tree_copies_that_component_only():
    geometry, material, polygon = triangle(), Material(), PolygonAttributes()
    appearance = Appearance(material=material, polygon_attributes=polygon)
    shape = Shape3D(geometry, appearance)
    geometry.set_duplicate_on_clone_tree(True)
    copy = shape.cloneTree()
    assert copy.get_geometry() is not geometry and copy.get_appearance() is appearance
    assert copy.get_geometry().get_duplicate_on_clone_tree() is True
    # a flagged sub-component makes its Appearance copied too (Java3D duplicateChild)
    geometry.set_duplicate_on_clone_tree(False)
    material.set_duplicate_on_clone_tree(True)
    copy = shape.cloneTree()
    assert copy.get_geometry() is geometry
    assert copy.get_appearance() is not appearance and not appearance.get_duplicate_on_clone_tree()
    assert copy.get_appearance().get_material() is not material
    assert copy.get_appearance().get_polygon_attributes() is polygon  # not flagged: shared


def test_rendering_attributes_and_unit_states_count_for_duplicate_child():
    rendering = RenderingAttributes()
    appearance = Appearance(rendering_attributes=rendering)
    rendering.set_duplicate_on_clone_tree(True)
    assert Shape3D(None, appearance).cloneTree().get_appearance() is not appearance
    attributes = TextureAttributes()
    unit = TextureUnitState(None, attributes, None)
    appearance = Appearance(texture_unit_state=[unit, None])
    attributes.set_duplicate_on_clone_tree(True)
    copy = Shape3D(None, appearance).cloneTree().get_appearance()
    assert copy is not appearance
    units = copy.get_texture_unit_state()
    assert len(units) == 2 and units[1] is None
    assert units[0] is not unit and units[0].get_texture_attributes() is not attributes


def test_force_duplicate_copies_every_component():
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, 4, 4)
    texture = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 4, 4)
    texture.set_image(0, image)
    appearance = Appearance(material=Material(), texture=texture, coloring_attributes=ColoringAttributes())
    geometry = triangle()
    shape = Shape3D(geometry, appearance)
    copy = shape.cloneTree(True)
    a = copy.get_appearance()
    assert copy.get_geometry() is not geometry and a is not appearance
    assert a.get_material() is not appearance.get_material()
    assert a.get_coloring_attributes() is not appearance.get_coloring_attributes()
    assert a.get_texture() is not texture and a.get_texture().get_image(0) is not image
    assert a.get_texture().get_width() == 4 and a.get_texture().get_image(0).get_width() == 4


def test_flagged_image_makes_texture_and_appearance_copied():
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, 2, 2)
    texture = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2)
    texture.set_image(0, image)
    material = Material()
    appearance = Appearance(texture=texture, material=material)
    image.set_duplicate_on_clone_tree(True)
    a = Shape3D(None, appearance).cloneTree().get_appearance()
    assert a is not appearance and a.get_material() is material
    assert a.get_texture() is not texture and a.get_texture().get_image(0) is not image


def test_components_shared_in_the_original_are_shared_among_the_copies():
    appearance = Appearance(material=Material())
    geometry = triangle()
    g = Group()
    g.add_child(Shape3D(geometry, appearance))
    g.add_child(Shape3D(geometry, appearance))
    copy = g.cloneTree(True)
    a, b = copy.get_child(0), copy.get_child(1)
    assert a.get_appearance() is b.get_appearance() is not appearance
    assert a.get_geometry() is b.get_geometry() is not geometry


def test_copied_component_takes_state_bits_and_is_independent():
    material = Material(Color3f(0.1, 0.1, 0.1), Color3f(0, 0, 0), Color3f(1, 0, 0), Color3f(1, 1, 1), 20.0)
    material.set_capability(Material.ALLOW_COMPONENT_WRITE)
    material.set_name("red")
    material.set_user_data("ud")
    material.set_duplicate_on_clone_tree(True)
    shape = Shape3D(None, Appearance(material=material))
    copy = shape.cloneTree().get_appearance().get_material()
    assert copy is not material and type(copy) is Material
    assert copy.get_capability(Material.ALLOW_COMPONENT_WRITE) and copy.get_name() == "red"
    assert copy.get_user_data() == "ud" and copy.get_duplicate_on_clone_tree() is True
    assert tuple(copy.get_diffuse_color()) == (1.0, 0.0, 0.0) and copy.get_shininess() == 20.0
    copy.set_diffuse_color(0, 1, 0)
    assert tuple(material.get_diffuse_color()) == (1.0, 0.0, 0.0)


def test_copied_geometry_has_its_own_data():
    geometry = triangle()
    geometry.set_duplicate_on_clone_tree(True)
    shape = Shape3D(geometry)
    copy = shape.cloneTree().get_geometry()
    assert type(copy) is TriangleArray and copy.get_vertex_count() == 3
    np.testing.assert_array_equal(
        copy.get_coordinates(0, np.zeros((3, 3))), geometry.get_coordinates(0, np.zeros((3, 3)))
    )
    copy.set_coordinate(0, (5, 5, 5))
    assert tuple(geometry.get_coordinate(0)) == (0.0, 0.0, 0.0)
    assert shape.cloneTree().get_bounds() == shape.get_bounds()


def test_indexed_and_by_reference_geometry():
    indexed = IndexedTriangleArray(3, GeometryArray.COORDINATES, 3)
    indexed.set_coordinates(0, [(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    indexed.set_coordinate_indices(0, [0, 1, 2])
    copy = indexed.clone_node_component(True)
    copy.set_coordinate_index(0, 2)
    assert indexed.get_coordinate_index(0) == 0 and copy.get_coordinate_index(1) == 1
    coords = np.array([0, 0, 0, 1, 0, 0, 0, 1, 0], dtype=np.float32)
    by_ref = TriangleArray(3, GeometryArray.COORDINATES | GeometryArray.BY_REFERENCE)
    by_ref.set_coord_ref_float(coords)
    copy = Shape3D(by_ref).cloneTree(True).get_geometry()
    assert copy is not by_ref and copy.get_coord_ref_float() is coords  # the user's array is kept (Java3D)


def test_clone_node_component_and_duplicate_node_component_directly():
    attributes = PolygonAttributes(PolygonAttributes.POLYGON_LINE, PolygonAttributes.CULL_NONE, 0.5)
    copy = attributes.cloneNodeComponent(False)
    assert copy.get_polygon_mode() == PolygonAttributes.POLYGON_LINE and copy.get_polygon_offset() == 0.5
    target = PolygonAttributes()
    target.duplicateNodeComponent(attributes, False)
    assert target.get_cull_face() == PolygonAttributes.CULL_NONE
    with pytest.raises(TypeError):
        Material().duplicate_node_component(attributes)


def test_component_of_a_live_graph_is_copied_not_live(make_live):
    material = Material()
    make_live(Shape3D(None, Appearance(material=material)))
    assert material.is_live()
    material.set_duplicate_on_clone_tree(True)
    copy = Shape3D(None, Appearance(material=material)).cloneTree().get_appearance().get_material()
    assert copy is not material and not copy.is_live() and not copy.is_compiled()


def test_forcing_a_compiled_component_is_refused():
    material = Material()
    compiled = BranchGroup()
    compiled.add_child(Shape3D(None, Appearance(material=material)))
    compiled.compile()
    assert material.is_compiled()
    shape = Shape3D(None, Appearance(material=material))
    assert shape.cloneTree().get_appearance().get_material() is material  # sharing is fine
    with pytest.raises(RestrictedAccessException):
        shape.cloneTree(True)


# -- Links, references ------------------------------------------------------------------------------
def test_link_keeps_its_shared_group():
    sg = SharedGroup()
    sg.add_child(Shape3D())
    root = BranchGroup()
    link = Link(sg)
    link.set_capability(Link.ALLOW_SHARED_GROUP_WRITE)
    root.add_child(link)
    copy = root.cloneTree(True)
    c_link = copy.get_child(0)
    assert type(c_link) is Link and c_link is not link
    assert c_link.get_shared_group() is sg and c_link.get_capability(Link.ALLOW_SHARED_GROUP_WRITE)
    assert set(sg.get_links()) == {link, c_link}
    assert copy.get_bounds() == root.get_bounds()


def test_link_to_a_live_shared_group_can_be_cloned(make_live):
    sg = SharedGroup()
    sg.add_child(Shape3D(triangle()))
    make_live(Link(sg))
    assert sg.is_live()
    copy = Link(sg).cloneTree()
    assert copy.get_shared_group() is sg and not copy.is_live()


def test_scopes_and_bounding_leaves_inside_are_remapped():
    root = BranchGroup()
    scoped = Group()
    leaf = BoundingLeaf(BoundingSphere())
    light, fog, background = DirectionalLight(), LinearFog(), Background()
    light.add_scope(scoped)
    light.set_influencing_bounding_leaf(leaf)
    fog.add_scope(scoped)
    fog.set_influencing_bounding_leaf(leaf)
    background.set_application_bounding_leaf(leaf)
    for node in (scoped, leaf, light, fog, background):
        root.add_child(node)
    copy = root.cloneTree()
    c_scoped, c_leaf, c_light, c_fog, c_background = copy.get_all_children()
    assert c_light.get_scope(0) is c_scoped and c_light.get_influencing_bounding_leaf() is c_leaf
    assert c_fog.get_scope(0) is c_scoped and c_fog.get_influencing_bounding_leaf() is c_leaf
    assert c_background.get_application_bounding_leaf() is c_leaf
    # the originals still point at the originals
    assert light.get_scope(0) is scoped and light.get_influencing_bounding_leaf() is leaf


@pytest.mark.parametrize("what", ["scope", "leaf", "fog", "background"])
def test_references_outside_are_dangling_unless_allowed(what):
    outside_group, outside_leaf = Group(), BoundingLeaf()
    if what == "scope":
        node = PointLight()
        node.add_scope(outside_group)
    elif what == "leaf":
        node = SpotLight()
        node.set_influencing_bounding_leaf(outside_leaf)
    elif what == "fog":
        node = ExponentialFog()
        node.add_scope(outside_group)
    else:
        node = Background()
        node.set_application_bounding_leaf(outside_leaf)
    root = BranchGroup()
    root.add_child(node)
    with pytest.raises(DanglingReferenceException, match="referenced"):
        root.cloneTree()
    with pytest.raises(DanglingReferenceException):
        root.cloneTree(True, False)
    copy = root.cloneTree(False, True).get_child(0)
    if what in ("scope", "fog"):
        assert copy.get_scope(0) is outside_group
    elif what == "leaf":
        assert copy.get_influencing_bounding_leaf() is outside_leaf
    else:
        assert copy.get_application_bounding_leaf() is outside_leaf


def test_reference_table_maps_originals_to_copies():
    table = NodeReferenceTable()
    root = BranchGroup()
    shape = Shape3D(triangle())
    root.add_child(shape)
    copy = root.cloneTree(table, True)
    assert table.getNewObjectReference(root) is copy
    assert table.get_new_object_reference(shape) is copy.get_child(0)
    assert table.get_new_object_reference(shape.get_geometry()) is copy.get_child(0).get_geometry()
    with pytest.raises(DanglingReferenceException):
        table.get_new_object_reference(Group())
    other = Group()
    root.cloneTree(table, False, True)  # the table is reset for every cloneTree
    assert table.get_new_object_reference(other) is other
    assert table.get_new_object_reference(shape) is not copy.get_child(0)


# -- refusals ------------------------------------------------------------------------------------------
def test_live_subgraph_is_refused(make_live):
    tg = TransformGroup()
    tg.add_child(Shape3D())
    make_live(tg)
    with pytest.raises(RestrictedAccessException):
        tg.cloneTree()
    with pytest.raises(RestrictedAccessException):
        tg.get_child(0).cloneTree()


def test_compiled_subgraph_is_refused():
    root = BranchGroup()
    root.add_child(Shape3D())
    root.compile()
    with pytest.raises(RestrictedAccessException):
        root.cloneTree()
    outer = Group()
    outer.add_child(root)  # a compiled branch under a fresh group
    with pytest.raises(RestrictedAccessException):
        outer.cloneTree()


def test_cycle_is_refused():
    sg = SharedGroup()
    sg.add_child(Link(sg))
    root = BranchGroup()
    root.add_child(Link(sg))
    with pytest.raises(SceneGraphCycleException):
        root.cloneTree()


def test_duplicate_node_refuses_live_original_and_wrong_kind(make_live):
    live = Shape3D()
    make_live(live)
    with pytest.raises(RestrictedAccessException):
        Shape3D().duplicate_node(live)
    with pytest.raises(TypeError):
        Shape3D().duplicate_node(TransformGroup())
    with pytest.raises(RestrictedAccessException):
        live.duplicate_node(Shape3D())  # the copy must not be live either


def test_clone_node_directly_copies_state_but_not_children():
    tg = TransformGroup(translation(0, 1, 0))
    tg.add_child(Shape3D())
    copy = tg.cloneNode(False)
    assert copy.get_transform() == tg.get_transform() and copy.num_children() == 0


# -- primitives --------------------------------------------------------------------------------------------
@pytest.fixture
def fresh_cache():
    Primitive.clear_geometry_cache()
    yield
    Primitive.clear_geometry_cache()


@pytest.mark.parametrize(
    "make",
    [
        lambda: Box(0.4, 0.3, 0.2, None),
        lambda: Cone(0.5, 1.0, Primitive.GENERATE_NORMALS | Primitive.ENABLE_APPEARANCE_MODIFY, None),
        lambda: Cylinder(0.5, 1.2),
        lambda: Sphere(0.6, Primitive.GENERATE_NORMALS, 20),
    ],
)
def test_cloned_primitive_is_the_same_primitive(make, fresh_cache):
    prim = make()
    cache = dict(primitive_module._GEOMETRY_CACHE)
    copy = prim.cloneTree()
    assert primitive_module._GEOMETRY_CACHE == cache  # building the copy built no geometry
    assert type(copy) is type(prim) and copy is not prim
    assert copy.get_primitive_flags() == prim.get_primitive_flags()
    assert copy.get_num_triangles() == prim.get_num_triangles()
    assert copy.get_num_vertices() == prim.get_num_vertices()
    assert copy.num_children() == prim.num_children() == prim._NUM_PARTS
    for part in range(prim._NUM_PARTS):
        shape, original = copy.get_shape(part), prim.get_shape(part)
        assert type(shape) is Shape3D and shape is not original and shape.get_parent() is copy
        assert shape.get_geometry() is original.get_geometry()
        assert shape.get_appearance() is original.get_appearance()
        for bit in range(64):
            assert shape.get_capability(bit) == original.get_capability(bit)
    assert copy.get_bounds() == prim.get_bounds()
    for name in ("_xdim", "_ydim", "_zdim", "_radius", "_height", "_divisions", "_xdivisions"):
        assert getattr(copy, name, None) == getattr(prim, name, None)
    forced = prim.cloneTree(True)
    assert forced.get_shape(0).get_geometry() is not prim.get_shape(0).get_geometry()
    assert forced.get_appearance() is not prim.get_appearance()


def _lit_scene(node):
    root = BranchGroup()
    tg = TransformGroup()
    t = Transform3D()
    t.rot_x(0.5)
    tg.set_transform(t)
    tg.add_child(node)
    root.add_child(tg)
    light = DirectionalLight(Color3f(1, 1, 1), Vector3d(-1, -1, -1))
    light.set_influencing_bounds(BoundingSphere(Point3d(0, 0, 0), 100.0))
    root.add_child(light)
    return root


@pytest.mark.gl
@pytest.mark.parametrize("make", [lambda: Sphere(0.6), lambda: Box(0.4, 0.4, 0.4, None)])
def test_cloned_primitive_draws_the_same(make, fresh_cache):
    prim = make()
    before = np.asarray(snapshot(_lit_scene(prim), size=(64, 64)))
    copy = prim.cloneTree(True)
    after = np.asarray(snapshot(_lit_scene(copy), size=(64, 64)))
    assert before.any() and np.array_equal(before, after)


def test_color_cube_clones_as_a_shape3d_as_in_java3d():
    cube = ColorCube(0.5)
    copy = cube.cloneTree()
    assert type(copy) is Shape3D and copy.get_geometry() is cube.get_geometry()


def test_viewing_platform_clones_as_a_branch_group():
    vp = ViewingPlatform()
    copy = vp.cloneTree()
    assert type(copy) is BranchGroup
    assert sum(isinstance(n, ViewPlatform) for n in walk(copy)) == 1


# -- deep graphs, user subclasses ------------------------------------------------------------------------
def test_deep_chain_clones_without_recursion():
    root = BranchGroup()
    node = root
    for i in range(5000):
        tg = TransformGroup(translation(0.001, 0, 0))
        node.add_child(tg)
        node = tg
    node.add_child(Shape3D(triangle()))
    copy = root.cloneTree()
    depth, n = 0, copy
    while isinstance(n, Group):
        n = n.get_child(0)
        depth += 1
    assert depth == 5001 and type(n) is Shape3D
    assert n.get_local_to_vworld().epsilon_equals(node.get_child(0).get_local_to_vworld(), 1e-9)


def test_java_style_subclass_overrides():
    class Tagged(Shape3D):
        def __init__(self, tag=None):
            super().__init__()
            self.tag = tag

        def cloneNode(self, forceDuplicate):
            t = Tagged()
            t.duplicateNode(self, forceDuplicate)
            return t

        def duplicateNode(self, originalNode, forceDuplicate):
            super().duplicateNode(originalNode, forceDuplicate)
            self.tag = originalNode.tag

    class Pointer(Leaf):
        def __init__(self, target=None):
            super().__init__()
            self.target = target

        def cloneNode(self, forceDuplicate):
            p = Pointer()
            p.duplicateNode(self, forceDuplicate)
            return p

        def duplicateNode(self, originalNode, forceDuplicate):
            super().duplicateNode(originalNode, forceDuplicate)
            self.target = originalNode.target

        def updateNodeReferences(self, referenceTable):
            super().updateNodeReferences(referenceTable)
            self.target = referenceTable.getNewObjectReference(self.target)

    root = BranchGroup()
    tagged = Tagged("hello")
    tagged.set_name("t")
    root.add_child(tagged)
    root.add_child(Pointer(tagged))
    copy = root.cloneTree()
    c_tagged, c_pointer = copy.get_all_children()
    assert type(c_tagged) is Tagged and c_tagged.tag == "hello" and c_tagged.get_name() == "t"
    assert type(c_pointer) is Pointer and c_pointer.target is c_tagged
    with pytest.raises(DanglingReferenceException):
        Pointer(Shape3D()).cloneTree()


def test_subclass_without_clone_node():
    class Plain(Shape3D):
        pass

    class Bare(Leaf):
        pass

    assert type(Plain().cloneTree()) is Shape3D  # as Java3D: the base class's cloneNode
    with pytest.raises(NotImplementedError, match="cloneNode"):
        Bare().cloneTree()


def test_copy_can_go_live_beside_the_original(make_live):
    tg = TransformGroup()
    tg.add_child(Shape3D(triangle(), Appearance()))
    copy = tg.cloneTree()
    make_live(tg)
    make_live(copy)
    assert tg.is_live() and copy.is_live()
    with pytest.raises(CapabilityNotSetException):
        copy.set_transform(Transform3D())
