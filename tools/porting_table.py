"""Write (or --check) the class table of docs/porting.md from what scenegraph exports.

The Java3D class names are data here (the class tree of javax.media.j3d, javax.vecmath and the covered
com.sun.j3d.utils packages); a class is
"done" when scenegraph exports it (``scenegraph.__all__``, or the namespace of a ``scenegraph`` subpackage)
and has no note; NOTES says what is partial or not planned.  The table sits between two markers in
docs/porting.md; ``python tools/porting_table.py`` rewrites it, ``--check`` fails when it is out of date.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "porting.md"
START, END = "<!-- porting-table:start (tools/porting_table.py) -->", "<!-- porting-table:end -->"

CLASSES = {
    "javax.media.j3d": """
        SceneGraphObject Node NodeComponent Group BranchGroup TransformGroup Switch OrderedGroup DecalGroup
        SharedGroup ViewSpecificGroup Leaf Shape3D OrientedShape3D Morph Link ViewPlatform BoundingLeaf
        Background Clip ModelClip AlternateAppearance Soundscape Sound BackgroundSound PointSound ConeSound
        Light AmbientLight DirectionalLight PointLight SpotLight Fog LinearFog ExponentialFog Behavior
        Billboard LOD DistanceLOD Interpolator ColorInterpolator TransparencyInterpolator
        SwitchValueInterpolator TransformInterpolator RotationInterpolator PositionInterpolator
        ScaleInterpolator PathInterpolator PositionPathInterpolator RotationPathInterpolator
        RotPosPathInterpolator RotPosScalePathInterpolator Appearance ShaderAppearance Material
        ColoringAttributes TransparencyAttributes PolygonAttributes LineAttributes PointAttributes
        RenderingAttributes TextureAttributes TexCoordGeneration TextureUnitState Texture Texture2D Texture3D
        TextureCubeMap ImageComponent ImageComponent2D ImageComponent3D Alpha Geometry GeometryArray
        CompressedGeometry Raster Text3D PointArray LineArray TriangleArray QuadArray GeometryStripArray
        LineStripArray TriangleStripArray TriangleFanArray IndexedGeometryArray IndexedPointArray
        IndexedLineArray IndexedTriangleArray IndexedQuadArray IndexedGeometryStripArray IndexedLineStripArray
        IndexedTriangleStripArray IndexedTriangleFanArray Font3D MediaContainer DepthComponent
        AuralAttributes Transform3D Bounds BoundingSphere BoundingBox BoundingPolytope VirtualUniverse Locale
        HiResCoord View Canvas3D Screen3D PhysicalBody PhysicalEnvironment GraphicsContext3D AudioDevice
        SceneGraphPath PickInfo PickShape PickRay PickSegment PickPoint PickBounds PickConeRay
        PickConeSegment PickCylinderRay PickCylinderSegment WakeupCondition WakeupCriterion WakeupOr WakeupAnd
        WakeupAndOfOrs WakeupOrOfAnds WakeupOnElapsedFrames WakeupOnElapsedTime WakeupOnAWTEvent
        WakeupOnActivation WakeupOnDeactivation WakeupOnBehaviorPost WakeupOnCollisionEntry
        WakeupOnCollisionExit WakeupOnCollisionMovement WakeupOnViewPlatformEntry WakeupOnViewPlatformExit
        WakeupOnSensorEntry WakeupOnSensorExit WakeupOnTransformChange
        Shader SourceCodeShader ShaderProgram GLSLShaderProgram CgShaderProgram ShaderAttribute
        ShaderAttributeObject ShaderAttributeValue ShaderAttributeArray ShaderAttributeBinding ShaderAttributeSet
        ShaderError ShaderErrorListener
        CapabilityNotSetException RestrictedAccessException IllegalSceneGraphException
        IllegalSharingException MultipleParentException SceneGraphCycleException BadTransformException
        DanglingReferenceException IllegalRenderingStateException SoundException
    """,
    "javax.vecmath": """
        Tuple2f Tuple2d Tuple3f Tuple3d Tuple4f Tuple4d Point2f Point2d Point3f Point3d Point4f Point4d
        Vector2f Vector2d Vector3f Vector3d Vector4f Vector4d Color3f Color4f TexCoord2f TexCoord3f TexCoord4f
        Quat4f Quat4d AxisAngle4f AxisAngle4d Matrix3f Matrix3d Matrix4f Matrix4d SingularMatrixException
    """,
    "com.sun.j3d.utils.universe": """
        SimpleUniverse ViewingPlatform Viewer MultiTransformGroup PlatformGeometry ViewerAvatar
        ConfiguredUniverse
    """,
    "com.sun.j3d.utils.geometry": """
        Primitive Box Cone Cylinder Sphere ColorCube Text2D GeometryInfo NormalGenerator Stripifier
    """,
}

#: class -> (state, note): "partial" says what is missing, "not planned" says why.
NOTES = {
    "Sound": ("partial", "API, defaults and capabilities only: plays nothing (one warning per process)"),
    "BackgroundSound": ("partial", "plays nothing (see Sound)"),
    "PointSound": ("partial", "plays nothing (see Sound)"),
    "ConeSound": ("partial", "plays nothing (see Sound)"),
    "MediaContainer": ("partial", "holds the reference only; remote URLs are never opened"),
    "AudioDevice": ("partial", "SilentAudioDevice only (Viewer.createAudioDevice): no audio"),
    "Locale": ("partial", "drawn at its HiResCoord relative to the universe's first Locale (Java3D: the "
                          "view's); behavior scheduling regions ignore HiResCoord differences"),
    "ConfiguredUniverse": ("not planned", "configuration files of multi-screen set-ups are out of scope"),
    "Soundscape": ("not planned", "sound is out of scope"),
    "AuralAttributes": ("not planned", "sound is out of scope"),
    "GraphicsContext3D": ("not planned", "immediate mode is out of scope; its readRaster is "
                          "Canvas3D.read_raster"),
    "CompressedGeometry": ("not planned", "deprecated in Java3D 1.4"),
    "TextureCubeMap": ("done", "drawn as OpenGL's cube map, faces handed over as Java3D does (yUp false: a face's "
                       "top row is t = 1); looked up with NORMAL_MAP / REFLECTION_MAP texgen or (s, t, r)"),
    "Texture3D": ("done", "drawn as a GL_TEXTURE_3D with its R boundary mode; a level image's depth is checked too "
                  "(Java3D checks only its width and height)"),
    "ImageComponent3D": ("done", "PIL images or numpy arrays for BufferedImage / RenderedImage; no NioImageBuffer, "
                         "setSubImage or updateData; set() only before live or compiled, as Java3D's code"),
    "CgShaderProgram": ("not planned", "Java3D's JOGL pipeline dropped Cg: GLSLShaderProgram only"),
    "ShaderAttributeBinding": ("done", "unsupported in Java3D too: the constructor raises NotImplementedError "
                               "(UnsupportedOperationException)"),
    "ShaderError": ("done", "compile, link, lookup and type errors reported; with no ShaderErrorListener a compile "
                    "or link error raises ShaderProgramError from the frame (Java3D's default listener prints to "
                    "stderr and draws on)"),
    "ShaderErrorListener": ("done", "called once the frame is drawn, on the thread that drew it (Java3D: its "
                            "notification thread); a failed program's shapes are drawn without it"),
    "GeometryArray": ("done", "VERTEX_ATTRIBUTES by copy, by reference and in J3DBuffers, drawn by GLSL programs "
                      "(at most 6 attributes bound)"),
    "DepthComponent": ("done", "DepthComponentFloat, DepthComponentInt and DepthComponentNative; filled by "
                       "Canvas3D.read_raster (window depth as GL_FLOAT / GL_UNSIGNED_INT reads it)"),
    "ModelClip": ("done", "one per shape, the closest (getInfluencingModelClip); drawn as gl_ClipDistance; "
                  "ShaderAppearance programs and glTF PBR shapes are not clipped"),
}

_SUBPACKAGES = ("nodes", "components", "behaviors", "view", "utils.universe", "utils.audio", "utils.geometry",
                "math.vecmath", "bounds", "exceptions", "nodes.sound", "nodes.point_sound")


def exported() -> set[str]:
    sys.path.insert(0, str(ROOT))
    import scenegraph

    names = set(scenegraph.__all__)
    for sub in _SUBPACKAGES:
        try:
            module = importlib.import_module(f"scenegraph.{sub}")
        except ImportError:
            continue
        names.update(getattr(module, "__all__", ()))
    return names


def table() -> str:
    names = exported()
    lines = [START, "", "## Class by class", "",
             "Generated by `tools/porting_table.py` from what `scenegraph` exports; do not edit by hand.", ""]
    for package, text in CLASSES.items():
        lines += [f"### `{package}`", "", "| Java3D class | state | notes |", "|---|---|---|"]
        for name in text.split():
            present = name in names
            state, note = NOTES.get(name, ("done" if present else "not yet", ""))
            if not present and state == "partial":
                state = "not yet"
            lines.append(f"| `{name}` | {state} | {note} |")
        lines.append("")
    lines.append(END)
    return "\n".join(lines) + "\n"


def render(doc: str) -> str:
    if START in doc:
        head, rest = doc.split(START, 1)
        tail = rest.split(END, 1)[1].lstrip("\n") if END in rest else ""
        return head + table() + tail
    return doc.rstrip("\n") + "\n\n" + table()


def main(argv: list[str]) -> int:
    doc = DOC.read_text(encoding="utf-8")
    new = render(doc)
    if "--check" in argv:
        if new != doc:
            print("docs/porting.md is out of date: run python tools/porting_table.py", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
