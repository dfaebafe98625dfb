"""Text2D labels: a yellow one spinning on a RotationInterpolator and two still ones (Java3D's Text2DTest idea).

The Java3D program it follows (the text2d example of the Java3D demos), in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        BoundingSphere bounds = new BoundingSphere(new Point3d(0.0, 0.0, 0.0), 100.0);

        TransformGroup spin = new TransformGroup();              // the spinning label
        spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
        Text2D text2D = new Text2D("Rotating Yellow Text", new Color3f(1f, 1f, 0f), "Serif", 36, Font.BOLD);
        text2D.setRectangleScaleFactor(1f / 512f);
        Appearance app = text2D.getAppearance();                 // show its back too while it turns
        app.setPolygonAttributes(new PolygonAttributes(PolygonAttributes.POLYGON_FILL,
                                                       PolygonAttributes.CULL_NONE, 0f));
        ... a TransformGroup centring the label (-width/2) under spin ...
        RotationInterpolator rotator = new RotationInterpolator(new Alpha(-1, 8000), spin);
        rotator.setSchedulingBounds(bounds);
        objRoot.addChild(rotator);

        ... Text2D("Serif, plain", red, "Serif", 24, Font.PLAIN) and
            Text2D("Monospaced, italic", green, "Monospaced", 24, Font.ITALIC), each under a
            TransformGroup placing it ...
        objRoot.compile();
        return objRoot;
    }

with a SimpleUniverse and its nominal viewing transform around it.  Each
label's lower-left corner is its origin; a texel is 1/512 m (the yellow
label) or 1/256 m (the others), so a 36-point label is about 36/512 = 0.07 m
tall.  The yellow label turns about Y once every 8 seconds.

Differences from a Java3D run: the glyphs are the bundled DejaVu Sans
whatever the font name (``scenegraph.utils.geometry.font``); the canvas is
off-screen (256x256) and the universe keeps its ManualClock, so
``render(time_ms)`` draws the frame at a chosen time; ``main()`` writes the
frame at 1000 ms (an eighth of a turn) as a PNG.
"""

from pathlib import Path

from scenegraph import (
    Alpha, BoundingSphere, BranchGroup, Color3f, Point3d, RotationInterpolator, Transform3D, TransformGroup,
    Vector3d,
)
from scenegraph.components.appearance import PolygonAttributes
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.utils.geometry import Font, Text2D

NAME = "text2d"


def placed(node, x, y, z=0.0) -> TransformGroup:
    """``node`` under a TransformGroup translating it to (x, y, z)."""
    t = Transform3D()
    t.setTranslation(Vector3d(x, y, z))
    tg = TransformGroup(t)
    tg.addChild(node)
    return tg


def build_scene() -> BranchGroup:
    """objRoot -> spinning yellow Text2D + RotationInterpolator, red and green still labels; compiled."""
    obj_root = BranchGroup()
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    spin = TransformGroup()
    spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    text2d = Text2D("Rotating Yellow Text", Color3f(1.0, 1.0, 0.0), "Serif", 36, Font.BOLD)
    text2d.setRectangleScaleFactor(1.0 / 512.0)
    app = text2d.getAppearance()
    app.setPolygonAttributes(PolygonAttributes(PolygonAttributes.POLYGON_FILL, PolygonAttributes.CULL_NONE, 0.0))
    width = text2d.getGeometry().getCoordinates(0)[0][0]  # the quad's right edge: its width
    spin.addChild(placed(text2d, -width / 2.0, 0.0))
    obj_root.addChild(placed(spin, 0.0, 0.3))
    rotator = RotationInterpolator(Alpha(-1, 8000), spin)
    rotator.setSchedulingBounds(bounds)
    obj_root.addChild(rotator)

    serif = Text2D("Serif, plain", Color3f(1.0, 0.0, 0.0), "Serif", 24, Font.PLAIN)
    obj_root.addChild(placed(serif, -0.8, -0.3))
    mono = Text2D("Monospaced, italic", Color3f(0.0, 1.0, 0.0), "Monospaced", 24, Font.ITALIC)
    obj_root.addChild(placed(mono, -0.8, -0.6))

    obj_root.compile()
    return obj_root


def render(time_ms=1000, size=(256, 256)):
    """Put the scene in a SimpleUniverse, render the frame at ``time_ms`` off-screen, return it (PIL image)."""
    canvas = offscreen_canvas(size)  # Canvas3D(config, True) on the reference 1280x1024 Screen3D
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build_scene())
        universe.get_clock().set_time(time_ms)  # the universe's ManualClock: ms since its start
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
