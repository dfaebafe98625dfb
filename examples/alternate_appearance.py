"""AlternateAppearance: a grid of spheres, some drawn with an alternate appearance by bounds, some by scope.

The Java3D programs it ports: Java3D's ``AlternateAppearanceBoundsTest`` and ``AlternateAppearanceScopeTest``
demos, in brief::

    Shape3D[] shapes = ...;                                   // a grid of lit spheres, one material
    for (Shape3D s : shapes) {
        s.setCapability(Shape3D.ALLOW_APPEARANCE_OVERRIDE_WRITE);
        s.setAppearanceOverrideEnable(true);                  // a shape must allow it
    }
    AlternateAppearance boundsAlt = new AlternateAppearance(redApp);
    boundsAlt.setInfluencingBounds(new BoundingSphere(new Point3d(-0.5, 0.5, 0), 0.3));
    AlternateAppearance scopeAlt = new AlternateAppearance(blueApp);
    scopeAlt.setInfluencingBounds(worldBounds);
    scopeAlt.addScope(bottomRow);                             // only the shapes below this group

The top-left sphere is inside the red one's bounds; the bottom row is in the blue one's scope (whose bounds
reach every sphere: the scope limits it); the centre sphere does not allow an override at all.
Difference from the originals: no Swing controls to switch the alternates (both are on), and the canvas is
off-screen, so ``main()`` writes a PNG.
"""

from pathlib import Path

from scenegraph import (
    AlternateAppearance, AmbientLight, Appearance, BoundingSphere, BranchGroup, Color3f, DirectionalLight, Group,
    Material, Point3d, Shape3D, Sphere, Transform3D, TransformGroup, Vector3d, Vector3f,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "alternate_appearance"
SPACING = 0.5


def lit(diffuse) -> Appearance:
    appearance = Appearance()
    appearance.setMaterial(Material(Color3f(0.2, 0.2, 0.2), Color3f(0, 0, 0), Color3f(*diffuse),
                                    Color3f(0.3, 0.3, 0.3), 20.0))
    return appearance


def _sphere(x: float, y: float, override: bool) -> TransformGroup:
    t = Transform3D()
    t.setTranslation(Vector3d(x, y, 0.0))
    tg = TransformGroup(t)
    sphere = Sphere(0.18, Sphere.GENERATE_NORMALS, 24, lit((0.7, 0.7, 0.7)))
    shape = sphere.getShape()
    shape.setCapability(Shape3D.ALLOW_APPEARANCE_OVERRIDE_WRITE)
    shape.setAppearanceOverrideEnable(override)
    tg.addChild(sphere)
    return tg


def build_scene() -> BranchGroup:
    """A 3x3 grid of spheres (rows in Groups), two AlternateAppearances and the lights; compiled."""
    root = BranchGroup()
    rows = []
    for r, y in enumerate((SPACING, 0.0, -SPACING)):
        row = Group()
        for c, x in enumerate((-SPACING, 0.0, SPACING)):
            row.addChild(_sphere(x, y, override=not (r == 1 and c == 1)))
        root.addChild(row)
        rows.append(row)
    everywhere = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    by_bounds = AlternateAppearance(lit((1.0, 0.1, 0.1)))
    by_bounds.setInfluencingBounds(BoundingSphere(Point3d(-SPACING, SPACING, 0.0), 0.3))
    by_scope = AlternateAppearance(lit((0.1, 0.2, 1.0)))
    by_scope.setInfluencingBounds(everywhere)
    by_scope.addScope(rows[2])
    root.addChild(by_bounds)
    root.addChild(by_scope)
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(-0.4, -0.6, -1.0))
    light.setInfluencingBounds(everywhere)
    ambient = AmbientLight(Color3f(0.3, 0.3, 0.3))
    ambient.setInfluencingBounds(everywhere)
    root.addChild(light)
    root.addChild(ambient)
    root.compile()
    return root


def render(size=(256, 256)):
    """Put the scene in a SimpleUniverse, render one frame off-screen, return it (PIL image)."""
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build_scene())
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        universe.cleanup()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
