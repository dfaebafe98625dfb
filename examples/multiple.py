"""Multiple: two ColorCubes, each placed by its own TransformGroup.

The Java3D program it ports: the ``multiple`` scene of the Java3D reference
images (rendered by the real Java3D; ``tests/data/java3d/``), written the way the textbook
programs are, in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();

        Transform3D ta = new Transform3D();
        ta.setTranslation(new Vector3d(-0.4, 0.0, 0.0));
        Transform3D ra = new Transform3D();
        ra.rotX(Math.PI / 8);
        ta.mul(ra);                              // T(-0.4,0,0) * rotX(pi/8)
        TransformGroup tgA = new TransformGroup(ta);
        tgA.addChild(new ColorCube(0.2));
        objRoot.addChild(tgA);

        Transform3D tb = new Transform3D();
        tb.setTranslation(new Vector3d(0.4, 0.0, 0.0));
        Transform3D rb = new Transform3D();
        rb.rotY(Math.PI / 8);
        tb.mul(rb);                              // T(0.4,0,0) * rotY(pi/8)
        TransformGroup tgB = new TransformGroup(tb);
        tgB.addChild(new ColorCube(0.2));
        objRoot.addChild(tgB);

        objRoot.compile();
        return objRoot;
    }

with the SimpleUniverse of HelloUniverse around it.  In the frame the left
cube shows its red front, its magenta top (rotX(π/8) turns +y towards the
eye) and, by perspective, a sliver of its blue +x side; the right cube shows
red and its yellow -x side, as in ``transform``.

Two branch graphs
    A Locale holds any number of branch graphs, and the same picture can be
    built as two, one per cube, each compiled and added on its own
    (:func:`build_branches`); :func:`build_scene` returns the single root of
    the reference scene, holding both TransformGroups.  ``main()`` renders
    the two-branch form; ``tests/test_examples.py`` checks that both forms
    give the same frame.

Difference from the original: the canvas is off-screen (a 256x256 buffer)
instead of in a window, so ``main()`` writes a PNG.
"""

import math
from pathlib import Path

from scenegraph import BranchGroup, Transform3D, TransformGroup, Vector3d
from scenegraph.primitives import ColorCube
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "multiple"


def placed_cube(x: float, axis: str) -> TransformGroup:
    """TransformGroup(T(x,0,0)·rot<axis>(π/8)) -> ColorCube(0.2)."""
    t = Transform3D()
    t.setTranslation(Vector3d(x, 0.0, 0.0))
    rotate = Transform3D()
    if axis == "x":
        rotate.rotX(math.pi / 8)
    else:
        rotate.rotY(math.pi / 8)
    t.mul(rotate)
    tg = TransformGroup(t)
    tg.addChild(ColorCube(0.2))
    return tg


def build_scene() -> BranchGroup:
    """The content branch of the reference scene: one root -> tgA (left cube), tgB (right cube), compiled."""
    obj_root = BranchGroup()
    obj_root.addChild(placed_cube(-0.4, "x"))
    obj_root.addChild(placed_cube(0.4, "y"))
    obj_root.compile()
    return obj_root


def build_branches() -> list[BranchGroup]:
    """The same scene as two compiled branch graphs, one per cube, to add to the Locale one by one."""
    branches = []
    for x, axis in ((-0.4, "x"), (0.4, "y")):
        branch = BranchGroup()
        branch.addChild(placed_cube(x, axis))
        branch.compile()
        branches.append(branch)
    return branches


def render(size=(256, 256), *, two_branches: bool = True):
    """Add the scene (two branch graphs, or one) to a SimpleUniverse; render off-screen; return the image."""
    canvas = offscreen_canvas(size)  # Canvas3D(config, True) on the reference 1280x1024 Screen3D
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        for branch in build_branches() if two_branches else [build_scene()]:
            universe.addBranchGraph(branch)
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
