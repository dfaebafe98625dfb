"""A small solar system: the demo universe of ``make demo``.

Shows the core of the scene graph: TransformGroups placing shapes (one with a
non-uniform scale), a SharedGroup drawn twice through Links, Switches choosing
a level of detail, an OrderedGroup, and capability bits set before the branch
goes live.  ``build_scene()`` returns the content branch; ``main()`` attaches
it to a universe, prints it as a tree and renders it to a PNG.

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
from pathlib import Path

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
    VirtualUniverse,
)
from scenegraph import snapshot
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
    system = TransformGroup(_tilted(0.22, math.pi / 7))  # fit x in [-1, 1], seen from a little above
    system.set_name("system")
    scene.add_child(system)

    sun = placed("sun", 0.0, math.pi / 5)
    sun.add_child(cube(0.5, "sun body"))
    system.add_child(sun)

    moon = SharedGroup()  # one moon model, drawn around two planets
    moon.set_name("moon model")
    moon.add_child(cube(0.07, "moon body"))

    for name, distance, angle in (("earth", 2.0, math.pi / 6), ("mars", 3.5, -math.pi / 3)):
        orbit = placed(f"{name} orbit", distance, angle, writable=True)
        detail = Switch(0)
        detail.set_name(f"{name} detail")
        detail.set_capability(Switch.ALLOW_SWITCH_WRITE)
        detail.add_child(cube(0.25, f"{name} near"))
        detail.add_child(cube(0.1, f"{name} far"))
        orbit.add_child(detail)
        moon_place = placed(f"{name} moon", 0.5)
        moon_place.add_child(Link(moon))
        orbit.add_child(moon_place)
        system.add_child(orbit)

    rings = OrderedGroup()  # two flat slabs through the sun, drawn in index order
    rings.set_name("rings")
    for size in (0.95, 0.75):
        flat = Transform3D()
        flat.set_scale(Vector3d(1.0, 0.02, 1.0))
        slab = TransformGroup(flat)
        slab.set_name(f"ring {size}")
        slab.add_child(cube(size, f"ring {size} slab"))
        rings.add_child(slab)
    system.add_child(rings)
    return scene


def _tilted(scale: float, angle: float) -> Transform3D:
    t = Transform3D()
    t.rot_x(angle)
    t.set_scale(scale)
    t.set_translation(Vector3d(-0.4, 0.0, 0.0))
    return t


def main(out_dir: str = "out") -> Path:
    """Print the universe as a tree, render it off-screen, write ``out/solar_system.png``."""
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(build_scene())
    print(format_tree(universe))
    path = Path(out_dir) / "solar_system.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    snapshot(build_scene(), size=(512, 384)).save(path)
    print(f"wrote {path.resolve()}")
    return path


if __name__ == "__main__":
    main()
