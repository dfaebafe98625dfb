"""ModelClip: two clip planes cut a lit Cylinder open, showing its inside (Java3D's ModelClipTest).

The Java3D program it ports: the ``model_clip/ModelClipTest`` demo, in brief::

    TransformGroup objScale = new TransformGroup();
    Transform3D t3d = new Transform3D();
    t3d.setScale(0.4);
    objScale.setTransform(t3d);
    ...
    ModelClip mc = new ModelClip();
    boolean enables[] = {false, false, false, false, false, false};
    Vector4d eqn1 = new Vector4d(0.0, 1.0, 0.0, 0.0);
    Vector4d eqn2 = new Vector4d(1.0, 1.0, 0.0, 0.0);
    mc.setEnables(enables);
    mc.setPlane(1, eqn1);
    mc.setPlane(2, eqn2);
    mc.setEnable(1, true);
    mc.setEnable(2, true);
    mc.setInfluencingBounds(bounds);
    objTrans.addChild(mc);

    PolygonAttributes attr = new PolygonAttributes();
    attr.setCullFace(PolygonAttributes.CULL_NONE);     // the inside faces are drawn too
    ...
    Cylinder CylinderObj = new Cylinder(1.0f, 2.0f, ap);
    objTrans.addChild(CylinderObj);
    ... MouseRotate and MouseZoom on objTrans ...
    DirectionalLight lgt1 = new DirectionalLight(new Color3f(0.5f, 0.0f, 0.5f), new Vector3f(-1.0f, -1.0f, 1.0f));
    DirectionalLight lgt2 = new DirectionalLight(new Color3f(0.7f, 0.7f, 0.0f), new Vector3f(0.0f, 0.0f, -1.0f));

A ModelClip plane (A, B, C, D) keeps ``A x + B y + C z + D <= 0``: plane 1 keeps the lower half of the
cylinder (y <= 0) and plane 2 the part with x + y <= 0, so what is left is the lower half without the
wedge x > -y: looking down -z one sees the front and, through the cut, the inside of the back wall.

The program does not animate: its only behaviors are the mouse manipulators, so this is the frame the
demo shows before the mouse is touched (the nominal viewing transform, the cylinder unturned).
Differences from the original: the canvas is off-screen (256x256 by default instead of a 500x500
window), so ``main()`` writes a PNG; the MouseRotate and MouseZoom behaviors are created and
scheduled as in Java but get no mouse events.
"""

from pathlib import Path

from scenegraph import (
    Appearance, BoundingSphere, BranchGroup, Color3f, Cylinder, DirectionalLight, Material, ModelClip,
    MouseRotate, MouseZoom, Point3d, PolygonAttributes, Transform3D, TransformGroup, Vector3f, Vector4d,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "model_clip"


def build_scene() -> BranchGroup:
    """``createSceneGraph()``: the scaled cylinder, its ModelClip, the mouse behaviors and two lights; compiled."""
    # Create the root of the branch graph
    objRoot = BranchGroup()

    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    # Create a Transformgroup to scale all objects so they appear in the scene.
    objScale = TransformGroup()
    t3d = Transform3D()
    t3d.setScale(0.4)
    objScale.setTransform(t3d)
    objRoot.addChild(objScale)

    # This Transformgroup is used by the mouse manipulators to move the Cylinder.
    objTrans = TransformGroup()
    objTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    objTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_READ)
    objScale.addChild(objTrans)

    # Create Model Clip
    mc = ModelClip()
    enables = [False, False, False, False, False, False]
    eqn1 = Vector4d(0.0, 1.0, 0.0, 0.0)
    eqn2 = Vector4d(1.0, 1.0, 0.0, 0.0)
    mc.setEnables(enables)
    mc.setPlane(1, eqn1)
    mc.setPlane(2, eqn2)
    mc.setEnable(1, True)
    mc.setEnable(2, True)
    mc.setInfluencingBounds(bounds)
    objTrans.addChild(mc)

    # Create a cylinder
    attr = PolygonAttributes()
    attr.setCullFace(PolygonAttributes.CULL_NONE)
    ap = Appearance()
    mat = Material()
    mat.setLightingEnable(True)
    ap.setMaterial(mat)
    ap.setPolygonAttributes(attr)

    CylinderObj = Cylinder(1.0, 2.0, ap)
    objTrans.addChild(CylinderObj)

    # Create the rotate behavior node
    behavior = MouseRotate(objTrans)
    objTrans.addChild(behavior)
    behavior.setSchedulingBounds(bounds)

    # Create the zoom behavior node
    behavior2 = MouseZoom(objTrans)
    objTrans.addChild(behavior2)
    behavior2.setSchedulingBounds(bounds)

    # Shine it with two colored lights.
    lColor1 = Color3f(0.5, 0.0, 0.5)
    lColor2 = Color3f(0.7, 0.7, 0.0)
    lDir1 = Vector3f(-1.0, -1.0, 1.0)
    lDir2 = Vector3f(0.0, 0.0, -1.0)
    lgt1 = DirectionalLight(lColor1, lDir1)
    lgt2 = DirectionalLight(lColor2, lDir2)
    lgt1.setInfluencingBounds(bounds)
    lgt2.setInfluencingBounds(bounds)
    objScale.addChild(lgt1)
    objScale.addChild(lgt2)

    # Let Java 3D perform optimizations on this scene graph.
    objRoot.compile()

    return objRoot


def render(size=(256, 256)):
    """``init()``: the scene in a SimpleUniverse with the nominal viewing transform; one frame off-screen (PIL image)."""
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        # This will move the ViewPlatform back a bit so the objects in the scene can be viewed.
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
