"""HelloUniverse: a ColorCube seen through a SimpleUniverse (the first Java3D program).

The Java3D original (Sun's ``HelloUniverse``, the textbooks' first example),
in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        TransformGroup objTrans = new TransformGroup();
        objTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
        objRoot.addChild(objTrans);
        objTrans.addChild(new ColorCube(0.4));
        Transform3D yAxis = new Transform3D();
        Alpha rotationAlpha = new Alpha(-1, 4000);
        RotationInterpolator rotator =
            new RotationInterpolator(rotationAlpha, objTrans, yAxis, 0.0f, (float) Math.PI*2.0f);
        BoundingSphere bounds = new BoundingSphere(new Point3d(0.0, 0.0, 0.0), 100.0);
        rotator.setSchedulingBounds(bounds);
        objRoot.addChild(rotator);
        objRoot.compile();
        return objRoot;
    }

    Canvas3D canvas = new Canvas3D(SimpleUniverse.getPreferredConfiguration());
    add("Center", canvas);
    SimpleUniverse universe = new SimpleUniverse(canvas);
    universe.getViewingPlatform().setNominalViewingTransform();
    universe.addBranchGraph(createSceneGraph());

The RotationInterpolator turns objTrans about its Y axis once every 4
seconds (``Alpha(-1, 4000)``: loop forever, 4000 ms from 0 to 1, mapped to
0..2π).  Differences from the original: the canvas is off-screen
(``Canvas3D(config, True)`` with a 256x256 buffer) instead of in a window,
and the universe keeps its default ManualClock, so a frame is drawn at a
chosen time: ``render(time_ms)`` sets the clock and draws one frame.  At the
default time 0 the alpha is 0, the angle 0, and the frame shows only the
cube's red front face, a 122x122 px square in the centre; ``main()`` writes
that frame as a PNG.
"""

from pathlib import Path

import math

from scenegraph import Alpha, BoundingSphere, BranchGroup, Point3d, RotationInterpolator, Transform3D, TransformGroup
from scenegraph.primitives import ColorCube
from scenegraph.snapshot import offscreen_canvas
from scenegraph.simple_universe import SimpleUniverse

NAME = "hello_universe"


def build_scene() -> BranchGroup:
    """objRoot -> objTrans (ALLOW_TRANSFORM_WRITE) -> ColorCube(0.4), plus the RotationInterpolator; compiled."""
    obj_root = BranchGroup()
    obj_trans = TransformGroup()
    obj_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)  # the interpolator writes it
    obj_root.addChild(obj_trans)
    obj_trans.addChild(ColorCube(0.4))
    y_axis = Transform3D()
    rotation_alpha = Alpha(-1, 4000)
    rotator = RotationInterpolator(rotation_alpha, obj_trans, y_axis, 0.0, math.pi * 2.0)
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    rotator.setSchedulingBounds(bounds)
    obj_root.addChild(rotator)
    obj_root.compile()
    return obj_root


def render(time_ms=0, size=(256, 256)):
    """Build the universe as HelloUniverse does, render the frame at ``time_ms`` off-screen (PIL image)."""
    # Java: new Canvas3D(config) in a window.  Here: Canvas3D(config, True) on a 1280x1024 Screen3D,
    # with setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256)).
    canvas = offscreen_canvas(size)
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
