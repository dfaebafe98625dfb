"""HelloUniverse: a ColorCube seen through a SimpleUniverse (the first Java3D program).

The Java3D original (Sun's ``HelloUniverse``, the textbooks' first example),
in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        TransformGroup objTrans = new TransformGroup();
        objTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
        objRoot.addChild(objTrans);
        objTrans.addChild(new ColorCube(0.4));
        // ... a RotationInterpolator spinning objTrans, with scheduling bounds
        objRoot.compile();
        return objRoot;
    }

    Canvas3D canvas = new Canvas3D(SimpleUniverse.getPreferredConfiguration());
    add("Center", canvas);
    SimpleUniverse universe = new SimpleUniverse(canvas);
    universe.getViewingPlatform().setNominalViewingTransform();
    universe.addBranchGraph(createSceneGraph());

Differences from the original: no rotation yet (the RotationInterpolator
comes with behaviours, a later issue), so the frame shows only the cube's red
front face, a 122x122 px square in the centre; and the canvas is
off-screen (``Canvas3D(config, True)`` with a 256x256 buffer) instead of in a
window, so ``main()`` writes a PNG.
"""

from pathlib import Path

from scenegraph import BranchGroup, TransformGroup
from scenegraph.primitives import ColorCube
from scenegraph.snapshot import offscreen_canvas
from scenegraph.simple_universe import SimpleUniverse

NAME = "hello_universe"


def build_scene() -> BranchGroup:
    """The content branch: objRoot -> objTrans (ALLOW_TRANSFORM_WRITE) -> ColorCube(0.4), compiled."""
    obj_root = BranchGroup()
    obj_trans = TransformGroup()
    obj_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)  # for the spin, once behaviours exist
    obj_root.addChild(obj_trans)
    obj_trans.addChild(ColorCube(0.4))
    obj_root.compile()
    return obj_root


def render(size=(256, 256)):
    """Build the universe as HelloUniverse does, render one frame off-screen, return it (PIL image)."""
    # Java: new Canvas3D(config) in a window.  Here: Canvas3D(config, True) on a 1280x1024 Screen3D,
    # with setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256)).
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
