"""HelloViewBranch: the view branch built by hand, without SimpleUniverse.

What ``SimpleUniverse`` does behind the scenes, spelled out as the Java3D
tutorials do before they introduce it.  The Java3D original, in brief::

    VirtualUniverse universe = new VirtualUniverse();
    Locale locale = new Locale(universe);

    // the view branch: BranchGroup -> TransformGroup(T(0,0,2.414)) -> ViewPlatform
    BranchGroup vpRoot = new BranchGroup();
    Transform3D t = new Transform3D();
    t.set(new Vector3d(0.0, 0.0, 1.0 / Math.tan(Math.PI / 8)));   // 2.414...
    TransformGroup vpTrans = new TransformGroup(t);
    ViewPlatform vp = new ViewPlatform();
    vpTrans.addChild(vp);
    vpRoot.addChild(vpTrans);

    View view = new View();
    view.setPhysicalBody(new PhysicalBody());
    view.setPhysicalEnvironment(new PhysicalEnvironment());
    view.attachViewPlatform(vp);
    view.addCanvas3D(canvas);

    locale.addBranchGraph(vpRoot);
    locale.addBranchGraph(createSceneGraph());   // objRoot -> ColorCube(0.2), compiled

A bare ``View`` has the same defaults SimpleUniverse's Viewer sets (field of
view π/4, front clip 0.1 m, back clip 10 m), and the translation is the one
``setNominalViewingTransform`` computes, so the frame equals the reference
``colorcube`` image: the red front face, a 56x56 px square in the centre.

Difference from the original: the canvas is off-screen (``Canvas3D(config,
True)`` on a 1280x1024 Screen3D, with a 256x256 buffer) instead of in a
window, so ``main()`` writes a PNG.
"""

import math
from pathlib import Path

from scenegraph import (
    BranchGroup, Locale, Transform3D, TransformGroup, Vector3d, ViewPlatform, VirtualUniverse,
)
from scenegraph.primitives import ColorCube
from scenegraph.snapshot import offscreen_canvas
from scenegraph.view import PhysicalBody, PhysicalEnvironment, View

NAME = "hello_view_branch"


def build_scene() -> BranchGroup:
    """The content branch: objRoot -> ColorCube(0.2), compiled."""
    obj_root = BranchGroup()
    obj_root.addChild(ColorCube(0.2))
    obj_root.compile()
    return obj_root


def build_view_branch(canvas) -> tuple[BranchGroup, View]:
    """The view branch vpRoot -> vpTrans(T(0,0,1/tan(π/8))) -> ViewPlatform, and a View on ``canvas``."""
    vp_root = BranchGroup()
    t = Transform3D()
    t.set(Vector3d(0.0, 0.0, 1.0 / math.tan(math.pi / 8)))
    vp_trans = TransformGroup(t)
    vp = ViewPlatform()
    vp_trans.addChild(vp)
    vp_root.addChild(vp_trans)

    view = View()
    view.setPhysicalBody(PhysicalBody())
    view.setPhysicalEnvironment(PhysicalEnvironment())
    view.attachViewPlatform(vp)
    view.addCanvas3D(canvas)
    return vp_root, view


def build_universe(size=(256, 256)) -> tuple[VirtualUniverse, object]:
    """The whole universe, as the Java program builds it; returns ``(universe, canvas)``."""
    canvas = offscreen_canvas(size)
    universe = VirtualUniverse()
    locale = Locale(universe)
    vp_root, _view = build_view_branch(canvas)
    locale.addBranchGraph(vp_root)
    locale.addBranchGraph(build_scene())
    return universe, canvas


def render(size=(256, 256)):
    """Build the universe, render one frame off-screen, return it (PIL image)."""
    universe, canvas = build_universe(size)
    try:
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        canvas.getView().removeAllCanvas3Ds()
        canvas.setOffScreenBuffer(None)
        universe.removeAllLocales()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
