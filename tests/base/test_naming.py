"""Every Java3D name has a snake_case twin, with one implementation behind both.

The table doubles as a porting guide: (class, Java3D name, Python name).
"""

import inspect

import pytest

import scenegraph
from scenegraph import (
    BoundingBox,
    BoundingSphere,
    BranchGroup,
    Group,
    Link,
    Locale,
    Node,
    OrderedGroup,
    SceneGraphObject,
    Shape3D,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    ViewPlatform,
)
from scenegraph._naming import JavaNames, camel_name, snake_name

PAIRS = [
    (SceneGraphObject, "setCapability", "set_capability"),
    (SceneGraphObject, "clearCapability", "clear_capability"),
    (SceneGraphObject, "getCapability", "get_capability"),
    (SceneGraphObject, "setCapabilityIsFrequent", "set_capability_is_frequent"),
    (SceneGraphObject, "isLive", "is_live"),
    (SceneGraphObject, "isCompiled", "is_compiled"),
    (SceneGraphObject, "setUserData", "set_user_data"),
    (SceneGraphObject, "getUserData", "get_user_data"),
    (SceneGraphObject, "setName", "set_name"),
    (SceneGraphObject, "getName", "get_name"),
    (Node, "getParent", "get_parent"),
    (Node, "setPickable", "set_pickable"),
    (Node, "getPickable", "get_pickable"),
    (Node, "setCollidable", "set_collidable"),
    (Node, "setBounds", "set_bounds"),
    (Node, "getBounds", "get_bounds"),
    (Node, "setBoundsAutoCompute", "set_bounds_auto_compute"),
    (Node, "getBoundsAutoCompute", "get_bounds_auto_compute"),
    (Node, "getLocalToVworld", "get_local_to_vworld"),
    (Node, "getLocale", "get_locale"),
    (Group, "addChild", "add_child"),
    (Group, "insertChild", "insert_child"),
    (Group, "removeChild", "remove_child"),
    (Group, "removeAllChildren", "remove_all_children"),
    (Group, "setChild", "set_child"),
    (Group, "getChild", "get_child"),
    (Group, "numChildren", "num_children"),
    (Group, "indexOfChild", "index_of_child"),
    (Group, "getAllChildren", "get_all_children"),
    (Group, "moveTo", "move_to"),
    (BranchGroup, "compile", "compile"),
    (BranchGroup, "detach", "detach"),
    (TransformGroup, "setTransform", "set_transform"),
    (TransformGroup, "getTransform", "get_transform"),
    (Switch, "setWhichChild", "set_which_child"),
    (Switch, "getWhichChild", "get_which_child"),
    (Switch, "setChildMask", "set_child_mask"),
    (Switch, "getChildMask", "get_child_mask"),
    (Switch, "currentChild", "current_child"),
    (OrderedGroup, "setChildIndexOrder", "set_child_index_order"),
    (OrderedGroup, "getChildIndexOrder", "get_child_index_order"),
    (SharedGroup, "getLinks", "get_links"),
    (Link, "setSharedGroup", "set_shared_group"),
    (Link, "getSharedGroup", "get_shared_group"),
    (Shape3D, "setGeometry", "set_geometry"),
    (Shape3D, "addGeometry", "add_geometry"),
    (Shape3D, "numGeometries", "num_geometries"),
    (Shape3D, "setAppearance", "set_appearance"),
    (Shape3D, "getAppearance", "get_appearance"),
    (ViewPlatform, "setActivationRadius", "set_activation_radius"),
    (ViewPlatform, "setViewAttachPolicy", "set_view_attach_policy"),
    (Locale, "addBranchGraph", "add_branch_graph"),
    (Locale, "removeBranchGraph", "remove_branch_graph"),
    (Transform3D, "rotX", "rot_x"),
    (Transform3D, "setTranslation", "set_translation"),
    (Transform3D, "setScale", "set_scale"),
    (Transform3D, "getScale", "get_scale"),
    (Transform3D, "setEuler", "set_euler"),
    (Transform3D, "mulInverse", "mul_inverse"),
    (Transform3D, "lookAt", "look_at"),
    (Transform3D, "getType", "get_type"),
    (Transform3D, "getBestType", "get_best_type"),
    (Transform3D, "normalizeCP", "normalize_cp"),
    (Transform3D, "setRotation", "set_rotation"),
    (Transform3D, "epsilonEquals", "epsilon_equals"),
    (BoundingSphere, "getRadius", "get_radius"),
    (BoundingSphere, "getCenter", "get_center"),
    (BoundingSphere, "closestIntersection", "closest_intersection"),
    (BoundingBox, "getLower", "get_lower"),
    (BoundingBox, "isEmpty", "is_empty"),
]

PROPERTIES = [
    (TransformGroup, "transform", "get_transform"),
    (Switch, "which_child", "get_which_child"),
    (Shape3D, "appearance", "get_appearance"),
    (Node, "bounds", "get_bounds"),
    (SceneGraphObject, "name", "get_name"),
]


@pytest.mark.parametrize("cls, java, python", PAIRS, ids=[f"{c.__name__}.{j}" for c, j, _ in PAIRS])
def test_pair_is_one_implementation(cls, java, python):
    assert callable(getattr(cls, python)), python
    java_attr = getattr(cls, java)
    if java == python:
        return
    assert getattr(java_attr, "_alias_of", None) == python, f"{cls.__name__}.{java} should dispatch to {python}"


@pytest.mark.parametrize("cls, prop, getter", PROPERTIES)
def test_properties_exist(cls, prop, getter):
    assert isinstance(inspect.getattr_static(cls, prop), property)


def test_alias_reaches_subclass_override():
    calls = []

    class LoggingGroup(Group):
        def add_child(self, child):
            calls.append(child)
            super().add_child(child)

    g = LoggingGroup()
    child = Shape3D()
    g.addChild(child)  # Java spelling reaches the Python override
    assert calls == [child] and g.num_children() == 1


def test_java_style_override_reaches_engine_calls():
    class JavaGroup(Group):
        def addChild(self, child):  # noqa: N802 (a Java port overrides the Java name)
            self.seen = child
            Group.add_child(self, child)

    g = JavaGroup()
    child = Shape3D()
    g.add_child(child)  # snake_case spelling reaches the camelCase override
    assert g.seen is child and g.num_children() == 1


def test_name_conversion():
    assert camel_name("get_local_to_vworld") == "getLocalToVworld"
    assert camel_name("normalize_cp") == "normalizeCP"
    assert snake_name("getLocalToVworld") == "get_local_to_vworld"
    assert snake_name("normalizeCP") == "normalize_cp"


def _public_classes():
    for name in scenegraph.__all__:
        obj = getattr(scenegraph, name)
        if inspect.isclass(obj) and issubclass(obj, JavaNames):
            yield obj


def test_every_snake_case_method_has_its_java_twin():
    missing = []
    for cls in _public_classes():
        for name, value in inspect.getmembers(cls):
            if name.startswith("_") or "_" not in name or name != name.lower():
                continue
            if callable(value) and not isinstance(inspect.getattr_static(cls, name), property):
                if not hasattr(cls, camel_name(name)) and not getattr(value, "_python_only", False):
                    missing.append(f"{cls.__name__}.{name}")
    assert not missing, missing


class _JavaStyle(Group):
    """A Java port: overrides the camelCase name and calls Java's ``super.addChild``."""

    def addChild(self, child):  # noqa: N802
        self.calls = getattr(self, "calls", []) + ["java"]
        super().addChild(child)


class _PythonOverJava(_JavaStyle):
    """Python-style subclass of the Java port (the RecursionError of issue 9)."""

    def add_child(self, child):
        self.calls = getattr(self, "calls", []) + ["python"]
        super().add_child(child)


class _JavaOverPython(_PythonOverJava):
    def addChild(self, child):  # noqa: N802
        self.calls = getattr(self, "calls", []) + ["java2"]
        super().add_child(child)  # the other spelling in super()


class _PythonOverAll(_JavaOverPython):
    def add_child(self, child):
        self.calls = getattr(self, "calls", []) + ["python2"]
        super().addChild(child)


@pytest.mark.parametrize("spelling", ["add_child", "addChild"])
@pytest.mark.parametrize(
    "cls, expected",
    [
        (_JavaStyle, ["java"]),
        (_PythonOverJava, ["python", "java"]),
        (_JavaOverPython, ["java2", "python", "java"]),
        (_PythonOverAll, ["python2", "java2", "python", "java"]),
    ],
    ids=["java", "python-over-java", "java-over-python", "python-over-all"],
)
def test_mixed_spelling_overrides_chain_without_recursion(cls, expected, spelling):
    group = cls()
    child = Shape3D()
    getattr(group, spelling)(child)  # both spellings reach the most-derived override of either
    assert group.calls == expected
    assert group.num_children() == 1 and group.getChild(0) is child


def test_diamond_of_both_spellings_takes_the_mro_first():
    class Python(Group):
        def add_child(self, child):
            self.calls = getattr(self, "calls", []) + ["python"]
            super().add_child(child)

    class Java(Group):
        def addChild(self, child):  # noqa: N802
            self.calls = getattr(self, "calls", []) + ["java"]
            super().addChild(child)

    class Both(Python, Java):
        pass

    group = Both()
    group.addChild(Shape3D())
    assert group.calls == ["python", "java"] and group.num_children() == 1


def test_java_twin_carries_signature_and_doc():
    java, python = TransformGroup.setTransform, TransformGroup.set_transform
    assert inspect.signature(java) == inspect.signature(python)
    assert java.__wrapped__ is python
    doc = inspect.getdoc(java)
    assert doc.splitlines()[0] == "Java3D spelling of :meth:`set_transform`."
    assert inspect.getdoc(python) in doc
    assert java.__name__ == "setTransform" and java.__qualname__ == "TransformGroup.setTransform"


def test_snake_twin_of_a_java_override_carries_its_signature():
    class Port(Group):
        def addChild(self, node, *, note="n"):  # noqa: N802
            """Add ``node``, Java style."""
            super().addChild(node)

    assert list(inspect.signature(Port.add_child).parameters) == ["self", "node", "note"]
    assert inspect.getdoc(Port.add_child).startswith("snake_case spelling of :meth:`addChild`.")


def _public_properties():
    for cls in _public_classes():
        for klass in cls.__mro__:
            for name, value in vars(klass).items():
                if isinstance(value, property):
                    yield f"{klass.__name__}.{name}", value


def test_every_public_property_has_a_docstring():
    missing = sorted({name for name, prop in _public_properties() if not (prop.__doc__ or "").strip()})
    assert not missing, missing


def test_property_doc_names_the_java_accessors():
    doc = inspect.getdoc(TransformGroup.transform)
    assert "``getTransform()`` / ``setTransform()``" in doc
    assert doc.splitlines()[0] == inspect.getdoc(TransformGroup.get_transform).split("\n\n")[0]


def test_the_render_contract_has_no_java_spelling():
    """``render_*`` methods are scenegraph's own (the seam's contract), not Java3D API: no camelCase twin."""
    import scenegraph as sg
    from scenegraph._naming import python_only

    for cls, name in [(sg.TransformGroup, "render_matrix"), (sg.Appearance, "render_data"),
                      (sg.TriangleArray, "render_arrays"), (sg.Group, "render_children")]:
        assert callable(getattr(cls, name)) and not hasattr(cls, camel_name(name)), (cls, name)

    class Own(sg.BranchGroup):
        @python_only
        def helper_method(self):
            return 1

        def other_method(self):
            return 2

    assert not hasattr(Own, "helperMethod") and Own().otherMethod() == 2
