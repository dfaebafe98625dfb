"""Rotating cube: a ColorCube spun by a RotationInterpolator (the Java3D tutorial's HelloJava3Dd).

The Java3D program it ports, from chapter 1 of the Java3D tutorial, in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        Transform3D rotate = new Transform3D();
        Transform3D tempRotate = new Transform3D();
        rotate.rotX(Math.PI / 4.0d);
        tempRotate.rotY(Math.PI / 5.0d);
        rotate.mul(tempRotate);
        TransformGroup objRotate = new TransformGroup(rotate);
        TransformGroup objSpin = new TransformGroup();
        objSpin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
        objRoot.addChild(objRotate);
        objRotate.addChild(objSpin);
        objSpin.addChild(new ColorCube(0.4));
        Alpha rotationAlpha = new Alpha(-1, 4000);
        RotationInterpolator rotator = new RotationInterpolator(rotationAlpha, objSpin);
        BoundingSphere bounds = new BoundingSphere();
        rotator.setSchedulingBounds(bounds);
        objSpin.addChild(rotator);
        objRoot.compile();
        return objRoot;
    }

with the SimpleUniverse of HelloUniverse around it.  The fixed TransformGroup
tilts the cube (rotX(π/4)·rotY(π/5)); inside it the spin TransformGroup turns
about its Y axis once every 4 seconds (``Alpha(-1, 4000)``: loop forever,
4000 ms from 0 to 1; the interpolator maps it to 0..2π).

Differences from the original: the canvas is off-screen (a 256x256 buffer)
instead of in a window, and the universe keeps its default ManualClock, so a
frame is rendered at a chosen time: ``render(time_ms)`` sets the clock and
draws one frame (the same time gives the same picture on every run);
``main()`` writes the frame at 1000 ms (a quarter turn) as a PNG.
"""

import math
from pathlib import Path

from scenegraph import Alpha, BoundingSphere, BranchGroup, RotationInterpolator, Transform3D, TransformGroup
from scenegraph.primitives import ColorCube
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "rotating_cube"


def build_scene() -> BranchGroup:
    """objRoot -> objRotate(rotX(π/4)·rotY(π/5)) -> objSpin -> ColorCube(0.4) + RotationInterpolator, compiled."""
    obj_root = BranchGroup()
    rotate = Transform3D()
    temp_rotate = Transform3D()
    rotate.rotX(math.pi / 4.0)
    temp_rotate.rotY(math.pi / 5.0)
    rotate.mul(temp_rotate)
    obj_rotate = TransformGroup(rotate)
    obj_spin = TransformGroup()
    obj_spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    obj_root.addChild(obj_rotate)
    obj_rotate.addChild(obj_spin)
    obj_spin.addChild(ColorCube(0.4))
    rotation_alpha = Alpha(-1, 4000)
    rotator = RotationInterpolator(rotation_alpha, obj_spin)
    bounds = BoundingSphere()
    rotator.setSchedulingBounds(bounds)
    obj_spin.addChild(rotator)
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
