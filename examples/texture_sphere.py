"""Texture mapping: a lit, textured sphere (the textbooks' texture-mapping program).

The Java3D original, in brief (the textbooks load an earth or a marble picture;
here ``examples/data/checker.png``, 256x256, 8x8 red and white squares)::

    public BranchGroup createSceneGraph() {
        BranchGroup objRoot = new BranchGroup();
        BoundingSphere bounds = new BoundingSphere(new Point3d(0.0, 0.0, 0.0), 100.0);

        TextureLoader loader = new TextureLoader("checker.png", this);
        Texture texture = loader.getTexture();      // BASE_LEVEL_LINEAR filters, WRAP

        Appearance ap = new Appearance();
        ap.setTexture(texture);
        TextureAttributes texAttr = new TextureAttributes();
        texAttr.setTextureMode(TextureAttributes.MODULATE);   // keep the lighting
        ap.setTextureAttributes(texAttr);
        ap.setMaterial(new Material());              // white: the texture gives the colour

        Transform3D tilt = new Transform3D();
        tilt.rotX(Math.PI / 8);
        Transform3D turn = new Transform3D();
        turn.rotY(-Math.PI / 6);
        tilt.mul(turn);
        TransformGroup objTrans = new TransformGroup(tilt);
        objTrans.addChild(new Sphere(0.6f,
                Primitive.GENERATE_NORMALS | Primitive.GENERATE_TEXTURE_COORDS, 48, ap));
        objRoot.addChild(objTrans);

        DirectionalLight light = new DirectionalLight(new Color3f(1.0f, 1.0f, 1.0f),
                                                      new Vector3f(-1.0f, -1.0f, -1.0f));
        light.setInfluencingBounds(bounds);
        objRoot.addChild(light);
        AmbientLight ambient = new AmbientLight(new Color3f(0.3f, 0.3f, 0.3f));
        ambient.setInfluencingBounds(bounds);
        objRoot.addChild(ambient);

        objRoot.compile();
        return objRoot;
    }

With MODULATE the texel colour multiplies the lit Material colour, so the
squares are shaded by the light; the Material's white specular highlight is
added after texturing (Java3D's separate specular colour).  Without the
``TextureAttributes`` the mode would be REPLACE and the sphere would look
unlit (Java3D's ``JoglPipeline.resetTextureAttributes`` sets GL_REPLACE).  As in the other examples, the canvas is
off-screen (``Canvas3D(config, True)`` with a 256x256 buffer) and ``main()``
writes ``out/texture_sphere.png``.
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
    Primitive,
    Sphere,
    TextureAttributes,
    TextureLoader,
    Transform3D,
    TransformGroup,
    Vector3f,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "texture_sphere"
IMAGE = Path(__file__).resolve().parent / "data" / "checker.png"


def textured_appearance() -> Appearance:
    texture = TextureLoader(str(IMAGE), None).getTexture()
    ap = Appearance()
    ap.setTexture(texture)
    attributes = TextureAttributes()
    attributes.setTextureMode(TextureAttributes.MODULATE)
    ap.setTextureAttributes(attributes)
    ap.setMaterial(Material())
    return ap


def build_scene() -> BranchGroup:
    """objRoot -> objTrans (rotX(π/8)·rotY(-π/6)) -> textured Sphere, plus the lights; compiled."""
    obj_root = BranchGroup()
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    tilt = Transform3D()
    tilt.rotX(math.pi / 8)
    turn = Transform3D()
    turn.rotY(-math.pi / 6)
    tilt.mul(turn)
    obj_trans = TransformGroup(tilt)
    flags = Primitive.GENERATE_NORMALS | Primitive.GENERATE_TEXTURE_COORDS
    obj_trans.addChild(Sphere(0.6, flags, 48, textured_appearance()))
    obj_root.addChild(obj_trans)
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(-1.0, -1.0, -1.0))
    light.setInfluencingBounds(bounds)
    obj_root.addChild(light)
    ambient = AmbientLight(Color3f(0.3, 0.3, 0.3))
    ambient.setInfluencingBounds(bounds)
    obj_root.addChild(ambient)
    obj_root.compile()
    return obj_root


def render(size=(256, 256)):
    """SimpleUniverse with the nominal view, one frame off-screen (PIL image)."""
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
