"""Text3D: the extruded, lit string "Java3D" on a dark blue Background (Java3D's Text3DLoad).

The Java3D program it ports: the ``text3d/Text3DLoad`` demo, in brief::

    float sl = textString.length();
    TransformGroup objScale = new TransformGroup();
    Transform3D t3d = new Transform3D();
    t3d.setScale(1.2/sl);                  // assuming uniform size chars, fit the string in view
    ...
    if (tessellation > 0.0) {
        f3d = new Font3D(new Font(fontName, Font.PLAIN, 2), tessellation, new FontExtrusion());
    } else {
        f3d = new Font3D(new Font(fontName, Font.PLAIN, 2), new FontExtrusion());
    }
    Text3D txt = new Text3D(f3d, textString, new Point3f(-sl/2.0f, -1.f, -1.f));
    Shape3D sh = new Shape3D();
    Appearance app = new Appearance();
    Material mm = new Material();
    mm.setLightingEnable(true);
    app.setMaterial(mm);
    sh.setGeometry(txt);
    sh.setAppearance(app);
    objTrans.addChild(sh);
    ...
    Background bgNode = new Background(new Color3f(0.05f, 0.05f, 0.5f));
    AmbientLight ambientLightNode = new AmbientLight(new Color3f(0.3f, 0.3f, 0.3f));
    DirectionalLight light1 = new DirectionalLight(new Color3f(1.0f, 1.0f, 0.9f), new Vector3f(1.0f, 1.0f, 1.0f));
    DirectionalLight light2 = new DirectionalLight(new Color3f(1.0f, 1.0f, 0.9f), new Vector3f(-1.0f, -1.0f, -1.0f));

The command line ``Text3DLoad [-f fontname] [-t tessellation] [<text>]`` is :func:`parse_args`
(``python examples/text3d.py -t 0.05 Hello``); with no arguments the text is "Java3D" and the font
"TestFont" (a name no platform has, so Java falls back to its Dialog font).  The glyphs are 2 points
high, extruded 0.2 deep by the default FontExtrusion, and scaled by 1.2 / (number of characters).

The program does not animate: its RotationInterpolator sits in an ``if (false)`` block, and its
OrbitBehavior only answers the mouse, so this is the frame the demo first shows.  Differences from the
original: the canvas is off-screen (256x256 by default instead of a 700x700 window), so ``main()``
writes a PNG; the OrbitBehavior (``REVERSE_ALL | STOP_ZOOM``) is set on the ViewingPlatform as in Java
but gets no mouse events, and the "remove behaviors" button is left out; every font name draws
with the bundled DejaVu Sans (``scenegraph.utils.geometry.font``).
"""

import sys
from pathlib import Path

from scenegraph import (
    AmbientLight, Appearance, Background, BoundingSphere, BranchGroup, Color3f, DirectionalLight, Font,
    Font3D, FontExtrusion, Material, OrbitBehavior, Point3d, Point3f, Shape3D, Text3D, Transform3D,
    TransformGroup, Vector3f,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "text3d"
USAGE = "Usage: java Text3DLoad [-f fontname] [-t tessellation] [<text>]"


def parse_args(args) -> dict:
    """``Text3DLoad(String args[])``: the font name, the tessellation and the text of a command line.

    ``-f NAME`` and ``-t TOLERANCE`` take a value, any other word is the text; an unknown option is
    reported on stderr and ignored, as in Java; a missing value prints the usage and exits (SystemExit).
    """
    fontName, textString, tessellation = "TestFont", None, 0.0
    args = list(args)
    if len(args) == 0:
        textString = "Java3D"
    else:
        i = 0
        while i < len(args):
            if args[i].startswith("-"):
                if args[i] in ("-f", "-t"):
                    if i >= len(args) - 1:
                        _usage()
                    i += 1
                    if args[i - 1] == "-f":
                        fontName = args[i]
                    else:
                        try:
                            tessellation = float(args[i])
                        except ValueError:
                            raise SystemExit(f"-t takes a number, got {args[i]!r}\n{USAGE}") from None
                else:
                    print(f"Argument '{args[i]}' ignored.", file=sys.stderr)
            else:
                textString = args[i]
            i += 1
    if textString is None:
        _usage()
    return {"textString": textString, "fontName": fontName, "tessellation": tessellation}


def _usage():
    print(USAGE)
    raise SystemExit(0)


def build_scene(textString="Java3D", fontName="TestFont", tessellation=0.0) -> BranchGroup:
    """``createSceneGraph()``: the scaled Text3D, the Background and the three lights; compiled."""
    sl = float(len(textString))
    # Create the root of the branch graph
    objRoot = BranchGroup()

    # Create a Transformgroup to scale all objects so they appear in the scene.
    objScale = TransformGroup()
    t3d = Transform3D()
    # Assuming uniform size chars, set scale to fit string in view
    t3d.setScale(1.2 / sl)
    objScale.setTransform(t3d)
    objRoot.addChild(objScale)

    # Create the transform group node and initialize it to the identity.  Enable the TRANSFORM_WRITE
    # capability so that our behavior code can modify it at runtime.
    objTrans = TransformGroup()
    objTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    objTrans.setCapability(TransformGroup.ALLOW_TRANSFORM_READ)
    objScale.addChild(objTrans)

    if tessellation > 0.0:
        f3d = Font3D(Font(fontName, Font.PLAIN, 2), tessellation, FontExtrusion())
    else:
        f3d = Font3D(Font(fontName, Font.PLAIN, 2), FontExtrusion())
    txt = Text3D(f3d, textString, Point3f(-sl / 2.0, -1.0, -1.0))
    sh = Shape3D()
    app = Appearance()
    mm = Material()
    mm.setLightingEnable(True)
    app.setMaterial(mm)
    sh.setGeometry(txt)
    sh.setAppearance(app)
    objTrans.addChild(sh)

    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    # (Java's "if (false)" RotationInterpolator on objTrans is left out: it never runs.)

    # Set up the background
    bgColor = Color3f(0.05, 0.05, 0.5)
    bgNode = Background(bgColor)
    bgNode.setApplicationBounds(bounds)
    objRoot.addChild(bgNode)

    # Set up the ambient light
    ambientColor = Color3f(0.3, 0.3, 0.3)
    ambientLightNode = AmbientLight(ambientColor)
    ambientLightNode.setInfluencingBounds(bounds)
    objRoot.addChild(ambientLightNode)

    # Set up the directional lights
    light1Color = Color3f(1.0, 1.0, 0.9)
    light1Direction = Vector3f(1.0, 1.0, 1.0)
    light2Color = Color3f(1.0, 1.0, 0.9)
    light2Direction = Vector3f(-1.0, -1.0, -1.0)

    light1 = DirectionalLight(light1Color, light1Direction)
    light1.setInfluencingBounds(bounds)
    objRoot.addChild(light1)

    light2 = DirectionalLight(light2Color, light2Direction)
    light2.setInfluencingBounds(bounds)
    objRoot.addChild(light2)

    objRoot.compile()
    return objRoot


def render(size=(256, 256), textString="Java3D", fontName="TestFont", tessellation=0.0):
    """``init()``: the scene in a SimpleUniverse (nominal viewing transform, OrbitBehavior on the
    ViewingPlatform); one frame off-screen, returned as a PIL image."""
    canvas = offscreen_canvas(size)
    scene = build_scene(textString, fontName, tessellation)
    universe = SimpleUniverse(canvas)
    try:
        viewingPlatform = universe.getViewingPlatform()
        viewingPlatform.setNominalViewingTransform()

        # add orbit behavior to ViewingPlatform
        orbit = OrbitBehavior(canvas, OrbitBehavior.REVERSE_ALL | OrbitBehavior.STOP_ZOOM)
        bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
        orbit.setSchedulingBounds(bounds)
        viewingPlatform.setViewPlatformBehavior(orbit)

        universe.addBranchGraph(scene)
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        universe.cleanup()


def main(out_dir="out", args=()) -> Path:
    """Render the text of ``args`` (the Java command line, see :func:`parse_args`) to ``<out_dir>/text3d.png``."""
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render(**parse_args(args)).save(path)
    print(path)
    return path


if __name__ == "__main__":
    main(args=sys.argv[1:])
