"""The public API in both spellings, as a user writes it: checked by ``mypy --strict`` against the stub.

tests/base/test_stubs.py type-checks this file with mypy (through scenegraph/__init__.pyi) and also runs it, so
every line is both well-typed and true at run time.
"""

from scenegraph import (
    BoundingSphere,
    BranchGroup,
    ColorCube,
    Group,
    Locale,
    Node,
    Point3d,
    Shape3D,
    Switch,
    Transform3D,
    TransformGroup,
    Vector3d,
    VirtualUniverse,
)


class JavaStyleGroup(Group):
    """A Java port: overrides the camelCase name, calls Java's ``super.addChild``."""

    def addChild(self, child: Node | None) -> None:  # noqa: N802
        super().addChild(child)


class PythonStyleGroup(JavaStyleGroup):
    """Its Python-style subclass, overriding the snake_case name."""

    def add_child(self, child: Node | None) -> None:
        super().add_child(child)


def build() -> BranchGroup:
    """A small scene: a rotated, translated cube under a switch, in both spellings."""
    t: Transform3D = Transform3D()
    t.rotX(0.5)
    t.set_translation(Vector3d(0.0, 0.0, -2.0))
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.set_transform(t)
    tg.setTransform(t)
    copy: Transform3D = tg.getTransform()
    assert copy.epsilonEquals(tg.get_transform(), 1e-12)
    tg.transform = copy  # the property: getTransform() / setTransform()
    read: Transform3D = tg.transform
    assert read.epsilonEquals(t, 1e-12)
    tg.addChild(ColorCube(0.4))
    switch = Switch(Switch.CHILD_ALL)
    which: int = switch.which_child + switch.getWhichChild()
    assert which == 2 * Switch.CHILD_ALL
    switch.add_child(tg)
    root = BranchGroup()
    root.addChild(switch)
    root.setBounds(BoundingSphere(Point3d(0.0, 0.0, 0.0), 10.0))
    return root


def main() -> None:
    root = build()
    count: int = root.numChildren() + root.num_children()
    assert count == 2
    group = PythonStyleGroup()
    group.addChild(Shape3D())
    group.add_child(Shape3D())
    assert group.num_children() == 2
    locale = Locale(VirtualUniverse())
    locale.addBranchGraph(root)
    assert root.isLive() and root.is_live()


if __name__ == "__main__":
    main()
