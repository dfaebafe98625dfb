"""A small solar system: the demo universe of ``make demo``.

Shows the core of the scene graph: TransformGroups placing shapes, a
SharedGroup drawn twice through Links, a Switch choosing a level of detail, an
OrderedGroup, capability bits set before the branch goes live, and the
ViewPlatform a View will look from.  ``build_scene()`` returns the content
branch; ``main()`` attaches it to a universe and prints it as a tree.

Java3D equivalent (abridged)::

    BranchGroup scene = new BranchGroup();
    TransformGroup orbit = new TransformGroup();
    orbit.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
    Transform3D t = new Transform3D();
    t.rotY(Math.PI / 6);
    t.setTranslation(new Vector3d(3, 0, 0));
    orbit.setTransform(t);
    scene.addChild(orbit);
"""

import math

from scenegraph import (
    BranchGroup,
    GeometryArray,
    Link,
    Locale,
    OrderedGroup,
    QuadArray,
    Shape3D,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    Vector3d,
    ViewPlatform,
    VirtualUniverse,
)
from scenegraph.tree import format_tree

# Each face of a cube as four corners (counter-clockwise seen from outside) and a colour.
_FACES = [
    ((1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1), (1, 0, 0)),  # front, +z
    ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1), (0, 1, 0)),  # back, -z
    ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1), (0, 0, 1)),  # right, +x
    ((-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1), (1, 1, 0)),  # left, -x
    ((1, 1, 1), (1, 1, -1), (-1, 1, -1), (-1, 1, 1), (1, 0, 1)),  # top, +y
    ((-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1), (0, 1, 1)),  # bottom, -y
]


def cube(scale: float, name: str) -> Shape3D:
    """A cube of half-size ``scale`` with one colour per face."""
    quads = QuadArray(24, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
    coords, colors = [], []
    for *corners, color in _FACES:
        for corner in corners:
            coords.extend(scale * c for c in corner)
            colors.extend(color)
    quads.set_coordinates(0, coords)
    quads.set_colors(0, colors)
    shape = Shape3D(quads)
    shape.set_name(name)
    return shape


def placed(name: str, x: float, angle: float = 0.0, writable: bool = False) -> TransformGroup:
    t = Transform3D()
    t.rot_y(angle)
    t.set_translation(Vector3d(x, 0.0, 0.0))
    tg = TransformGroup(t)
    tg.set_name(name)
    if writable:  # an animation will rotate it once the branch is live
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    return tg


def build_scene() -> BranchGroup:
    scene = BranchGroup()
    scene.set_name("scene")

    sun = placed("sun", 0.0)
    sun.add_child(cube(0.5, "sun body"))
    scene.add_child(sun)

    moon = SharedGroup()  # one moon model, drawn around two planets
    moon.set_name("moon model")
    moon.add_child(cube(0.05, "moon body"))

    for name, distance, angle in (("earth", 2.0, math.pi / 6), ("mars", 3.5, -math.pi / 3)):
        orbit = placed(f"{name} orbit", distance, angle, writable=True)
        detail = Switch(0)
        detail.set_name(f"{name} detail")
        detail.set_capability(Switch.ALLOW_SWITCH_WRITE)
        detail.add_child(cube(0.2, f"{name} near"))
        detail.add_child(cube(0.1, f"{name} far"))
        orbit.add_child(detail)
        moon_place = placed(f"{name} moon", 0.4)
        moon_place.add_child(Link(moon))
        orbit.add_child(moon_place)
        scene.add_child(orbit)

    rings = OrderedGroup()  # drawn in index order, back to front
    rings.set_name("rings")
    rings.add_child(cube(0.6, "ring back"))
    rings.add_child(cube(0.55, "ring front"))
    scene.add_child(rings)

    eye = placed("view platform transform", 0.0)
    eye.set_transform(_nominal_view())
    eye.add_child(ViewPlatform())
    scene.add_child(eye)
    return scene


def _nominal_view() -> Transform3D:
    """Java3D's nominal viewing transform: back 1/tan(fov/2) along +z for a 45° field of view."""
    t = Transform3D()
    t.set_translation(Vector3d(0.0, 0.0, 1.0 / math.tan(math.pi / 8)))
    return t


def main() -> None:
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(build_scene())
    print(format_tree(universe))


if __name__ == "__main__":
    main()
