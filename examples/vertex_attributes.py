"""Vertex attributes: a triangle coloured by a GLSL vertex shader from two per-vertex attributes.

The Java3D program it ports: Java3D's ``glsl_shader/VertexAttrTestGLSL`` demo, which gives a
``TriangleArray`` two vertex attributes, a float ``weight`` and a vec3 ``temperature``, and draws it
with a vertex-only ``GLSLShaderProgram`` (``examples/data/vertexshader.vert``, copied unchanged) whose
colour is ``vec4(temperature * weight, 1)``, in brief::

    TriangleArray tri = new TriangleArray(6, vertexFormat, 0, null, vertexAttrCount, vertexAttrSizes);
    tri.setValidVertexCount(3);
    tri.setCoordinates(0, coords);
    tri.setVertexAttrs(0, 0, weights);     // sizes = { 1, 3 }
    tri.setVertexAttrs(1, 0, temps);
    shaders[0] = new SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_VERTEX,
                                      vertexProgram);
    ShaderProgram shaderProgram = new GLSLShaderProgram();
    shaderProgram.setShaders(shaders);
    shaderProgram.setVertexAttrNames(vertexAttrNames);   // { "weight", "temperature" }
    ShaderAppearance app = new ShaderAppearance();
    app.setShaderProgram(shaderProgram);
    univ.addShaderErrorListener(new ShaderErrorListener() {
        public void errorOccurred(ShaderError error) { error.printVerbose(); ... }
    });

The program has no fragment shader: GL's fixed-function fragment stage colours the fragments with the
interpolated ``gl_FrontColor`` (the library does the same for a program with no fragment shader).
With the "VertexAttrs" box cleared the triangle is built without ``VERTEX_ATTRIBUTES`` and drawn with a
plain ``Appearance``: white (``render(has_vertex_attrs=False)``).

Differences from the original: the Swing frame (the "VertexAttrs" check box, the "Create Geometry" /
"Destroy Geometry" buttons that add and remove the branch, the File menu) is replaced by an
off-screen canvas showing the branch as "Create Geometry" adds it, for the check box's default
(selected) unless ``has_vertex_attrs=False``; ``main()`` writes a PNG.  The branch is compiled.  The
ShaderErrorListener prints the error (``printVerbose``) and collects it in a list where the original
also shows it in a JOptionPane dialog.  The shader is read with ``Path.read_text`` (Java:
``StringIO.readFully(Resources.getResource(...))``); the demo's unused ``createDirectFloatBuffer``
helper is left out.
"""

from pathlib import Path

from scenegraph import (
    Appearance, Background, BoundingSphere, BranchGroup, Color3f, GeometryArray, GLSLShaderProgram, Point3d,
    Shader, ShaderAppearance, ShaderErrorListener, Shape3D, SourceCodeShader, TransformGroup, TriangleArray,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "vertex_attributes"

VERTEX_PROGRAM = Path(__file__).resolve().parent / "data" / "vertexshader.vert"


class MyShape(Shape3D):
    """The demo's ``MyShape``: the triangle, with its vertex attributes and shader program or without."""

    # Coordinate data
    coords = [
        0.0, 0.0, 0.0,
        0.5, 0.0, 0.0,
        0.0, 0.5, 0.0,
    ]
    sizes = [1, 3]
    weights = [
        0.45,
        0.15,
        0.95,
    ]
    temps = [
        1.0, 0.5, 0.5,
        0.5, 1.0, 0.5,
        0.5, 0.5, 1.0,
    ]
    vaNames = ["weight", "temperature"]

    def __init__(self, has_vertex_attrs: bool) -> None:
        super().__init__()
        vertex_format = GeometryArray.COORDINATES
        vertex_attr_count = 0
        vertex_attr_sizes = None
        vertex_attr_names = None
        shader_attr_names = None

        if has_vertex_attrs:
            vertex_format |= GeometryArray.VERTEX_ATTRIBUTES
            vertex_attr_count = len(self.vaNames)
            vertex_attr_sizes = self.sizes
            vertex_attr_names = self.vaNames

        tri = TriangleArray(6, vertex_format, 0, None, vertex_attr_count, vertex_attr_sizes)
        tri.setValidVertexCount(3)
        tri.setCoordinates(0, self.coords)

        if has_vertex_attrs:
            tri.setVertexAttrs(0, 0, self.weights)
            tri.setVertexAttrs(1, 0, self.temps)

            vertex_program = VERTEX_PROGRAM.read_text()

            shaders = [SourceCodeShader(Shader.SHADING_LANGUAGE_GLSL, Shader.SHADER_TYPE_VERTEX, vertex_program)]

            shader_program = GLSLShaderProgram()
            shader_program.setShaders(shaders)
            shader_program.setVertexAttrNames(vertex_attr_names)
            shader_program.setShaderAttrNames(shader_attr_names)

            app = ShaderAppearance()
            app.setShaderProgram(shader_program)

            self.setGeometry(tri)

            self.setAppearance(app)
        else:
            self.setGeometry(tri)
            self.setAppearance(Appearance())


class PrintingErrorListener(ShaderErrorListener):
    """The demo's ShaderErrorListener: prints each error; collects it in ``errors`` (for the dialog)."""

    def __init__(self, errors: list | None = None) -> None:
        self.errors = [] if errors is None else errors

    def errorOccurred(self, error) -> None:
        error.printVerbose()
        self.errors.append(error)


def build_scene(has_vertex_attrs: bool = True) -> BranchGroup:
    """The demo's ``createSceneGraph(hasVertexAttrs)``: the dark grey background and the triangle under a
    TransformGroup; compiled."""
    # Bounds for BG and behavior
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    # Create the root of the branch graph
    obj_root = BranchGroup()
    obj_root.setCapability(BranchGroup.ALLOW_DETACH)

    # Set up the background
    bg_color = Color3f(0.1, 0.1, 0.1)
    bg = Background(bg_color)
    bg.setApplicationBounds(bounds)
    obj_root.addChild(bg)

    obj_trans = TransformGroup()
    obj_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    obj_root.addChild(obj_trans)

    # Create a simple Shape3D node; add it to the scene graph.
    obj_trans.addChild(MyShape(has_vertex_attrs))

    obj_root.compile()
    return obj_root


def render(size=(256, 256), has_vertex_attrs: bool = True, errors: list | None = None):
    """The demo's ``initScene`` and "Create Geometry": one frame off-screen (PIL image).  The shader errors
    the frame meets are appended to ``errors`` when it is a list."""
    canvas = offscreen_canvas(size)
    univ = SimpleUniverse(canvas)
    try:
        # Add a ShaderErrorListener
        univ.addShaderErrorListener(PrintingErrorListener(errors))
        viewing_platform = univ.getViewingPlatform()
        # This will move the ViewPlatform back a bit so the objects in the scene can be viewed.
        viewing_platform.setNominalViewingTransform()
        univ.addBranchGraph(build_scene(has_vertex_attrs))
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        univ.cleanup()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
