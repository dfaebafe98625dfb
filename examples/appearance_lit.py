"""Appearance: a lit sphere and a red cone, a DirectionalLight that moves with the cone, a fixed PointLight.

The textbooks' appearance-and-lighting program (Material colours, lights
with influencing bounds, a light riding in the TransformGroup of the object
it belongs to), in brief::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        BoundingSphere bounds = new BoundingSphere(new Point3d(0.0, 0.0, 0.0), 100.0);

        // A white, shiny sphere on the left
        Appearance sphereApp = new Appearance();
        Material sphereMat = new Material();                   // ambient 0.2, diffuse white ...
        sphereMat.setDiffuseColor(new Color3f(0.7f, 0.7f, 0.8f));
        sphereMat.setShininess(80.0f);
        sphereApp.setMaterial(sphereMat);
        Transform3D left = new Transform3D();
        left.setTranslation(new Vector3d(-0.45, 0.0, 0.0));
        TransformGroup sphereTrans = new TransformGroup(left);
        sphereTrans.addChild(new Sphere(0.3f, Primitive.GENERATE_NORMALS, sphereApp));
        objRoot.addChild(sphereTrans);

        // A red cone on the right, tilted towards the viewer, with its own light
        Appearance coneApp = new Appearance();
        Color3f red = new Color3f(0.8f, 0.0f, 0.0f);
        coneApp.setMaterial(new Material(new Color3f(0.3f, 0.0f, 0.0f), new Color3f(0.0f, 0.0f, 0.0f),
                                         red, new Color3f(1.0f, 1.0f, 1.0f), 40.0f));
        Transform3D right = new Transform3D();
        right.rotX(Math.PI / 6);
        right.setTranslation(new Vector3d(0.45, 0.0, 0.0));
        TransformGroup coneTrans = new TransformGroup(right);
        coneTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
        coneTrans.addChild(new Cone(0.25f, 0.5f, Primitive.GENERATE_NORMALS, coneApp));
        DirectionalLight coneLight = new DirectionalLight(new Color3f(0.8f, 0.8f, 0.8f),
                                                          new Vector3f(-1.0f, -1.0f, -1.0f));
        coneLight.setInfluencingBounds(bounds);
        coneTrans.addChild(coneLight);                          // turns when the cone turns
        objRoot.addChild(coneTrans);

        // A fixed PointLight above and in front, and some ambient light
        PointLight lamp = new PointLight(new Color3f(0.6f, 0.6f, 0.6f), new Point3f(0.0f, 1.0f, 1.0f),
                                         new Point3f(1.0f, 0.0f, 0.0f));
        lamp.setInfluencingBounds(bounds);
        objRoot.addChild(lamp);
        AmbientLight ambient = new AmbientLight(new Color3f(0.2f, 0.2f, 0.2f));
        ambient.setInfluencingBounds(bounds);
        objRoot.addChild(ambient);

        objRoot.compile();
        return objRoot;
    }

with the SimpleUniverse of HelloUniverse around it.  The frame shows the
Gouraud-shaded sphere on the left, lit by both lights (two highlights), and
the red cone on the right.  The cone's TransformGroup is writable, so a
program (or a behaviour) can turn it: its DirectionalLight turns with it and
the sphere's shading changes.  Difference from the original: the canvas is
off-screen (a 256x256 buffer) instead of in a window, so ``main()`` writes a PNG.
"""

import math
from pathlib import Path

from scenegraph import (
    AmbientLight,
    Appearance,
    BoundingSphere,
    BranchGroup,
    Color3f,
    DirectionalLight,
    Material,
    Point3d,
    Point3f,
    PointLight,
    Transform3D,
    TransformGroup,
    Vector3d,
    Vector3f,
)
from scenegraph.primitives import Cone, Primitive, Sphere
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "appearance_lit"


def cone_transform(angle: float = math.pi / 6) -> Transform3D:
    """T(0.45, 0, 0) · rotX(angle): where the cone (and its light) sit."""
    t = Transform3D()
    t.rotX(angle)
    t.setTranslation(Vector3d(0.45, 0.0, 0.0))
    return t


def build_scene() -> BranchGroup:
    """The content branch (compiled): sphere, cone with its DirectionalLight, a PointLight, ambient light."""
    obj_root = BranchGroup()
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    sphere_app = Appearance()
    sphere_mat = Material()
    sphere_mat.setDiffuseColor(Color3f(0.7, 0.7, 0.8))
    sphere_mat.setShininess(80.0)
    sphere_app.setMaterial(sphere_mat)
    left = Transform3D()
    left.setTranslation(Vector3d(-0.45, 0.0, 0.0))
    sphere_trans = TransformGroup(left)
    sphere_trans.addChild(Sphere(0.3, Primitive.GENERATE_NORMALS, sphere_app))
    obj_root.addChild(sphere_trans)

    cone_app = Appearance()
    red = Color3f(0.8, 0.0, 0.0)
    cone_app.setMaterial(
        Material(Color3f(0.3, 0.0, 0.0), Color3f(0.0, 0.0, 0.0), red, Color3f(1.0, 1.0, 1.0), 40.0)
    )
    cone_trans = TransformGroup(cone_transform())
    cone_trans.setName("cone")
    cone_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    cone_trans.addChild(Cone(0.25, 0.5, Primitive.GENERATE_NORMALS, cone_app))
    cone_light = DirectionalLight(Color3f(0.8, 0.8, 0.8), Vector3f(-1.0, -1.0, -1.0))
    cone_light.setInfluencingBounds(bounds)
    cone_trans.addChild(cone_light)
    obj_root.addChild(cone_trans)

    lamp = PointLight(Color3f(0.6, 0.6, 0.6), Point3f(0.0, 1.0, 1.0), Point3f(1.0, 0.0, 0.0))
    lamp.setInfluencingBounds(bounds)
    obj_root.addChild(lamp)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.setInfluencingBounds(bounds)
    obj_root.addChild(ambient)

    obj_root.compile()
    return obj_root


def find_cone_transform(root: BranchGroup) -> TransformGroup:
    """The cone's (writable) TransformGroup in a branch made by :func:`build_scene`."""
    return next(c for c in root.getAllChildren() if isinstance(c, TransformGroup) and c.getName() == "cone")


def render(size=(256, 256), cone_angle: float | None = None):
    """Put the scene in a SimpleUniverse, render one frame off-screen, return it (PIL image).

    ``cone_angle`` turns the cone's TransformGroup (rotX) after the branch is live.
    """
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        scene = build_scene()
        universe.addBranchGraph(scene)
        if cone_angle is not None:
            find_cone_transform(scene).setTransform(cone_transform(cone_angle))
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
