"""Transform: a ColorCube moved and turned by a TransformGroup.

The Java3D program it ports: the ``transform`` scene of the Java3D reference
images (rendered by the real Java3D; ``tests/data/java3d/``), written the way the textbook
programs are, in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        Transform3D t = new Transform3D();
        t.setTranslation(new Vector3d(0.4, 0.0, 0.0));
        Transform3D rotate = new Transform3D();
        rotate.rotY(Math.PI / 8);
        t.mul(rotate);                      // T(0.4,0,0) * rotY(pi/8): rotate first, then move
        TransformGroup objTrans = new TransformGroup(t);
        objRoot.addChild(objTrans);
        objTrans.addChild(new ColorCube(0.2));
        objRoot.compile();
        return objRoot;
    }

with the SimpleUniverse of HelloUniverse around it.  The frame shows, right
of the centre, the red front face and the yellow -x face that rotY(π/8)
turns towards the eye.  Difference from the original: the canvas is off-screen (a 256x256
buffer) instead of in a window, so ``main()`` writes a PNG.
"""

import math
from pathlib import Path

from scenegraph import BranchGroup, Transform3D, TransformGroup, Vector3d
from scenegraph.primitives import ColorCube
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "transform"


def build_scene() -> BranchGroup:
    """The content branch: objRoot -> TransformGroup(T(0.4,0,0)·rotY(π/8)) -> ColorCube(0.2), compiled."""
    obj_root = BranchGroup()
    t = Transform3D()
    t.setTranslation(Vector3d(0.4, 0.0, 0.0))
    rotate = Transform3D()
    rotate.rotY(math.pi / 8)
    t.mul(rotate)
    obj_trans = TransformGroup(t)
    obj_root.addChild(obj_trans)
    obj_trans.addChild(ColorCube(0.2))
    obj_root.compile()
    return obj_root


def render(size=(256, 256)):
    """Put the scene in a SimpleUniverse, render one frame off-screen, return it (PIL image)."""
    canvas = offscreen_canvas(size)  # Canvas3D(config, True) on the reference 1280x1024 Screen3D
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
