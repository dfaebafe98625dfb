"""ShaderErrorListener / ShaderError (Java3D 1.4): the API, and the errors a frame reports (headless EGL).

With a listener on the universe, a program that does not compile or link is reported (COMPILE_ERROR /
LINK_ERROR with the GLSL log) and its shapes are drawn without it, as Java3D disables the program;
the other shapes are drawn as ever.  Lookup and type errors are reported and the shape keeps its
program.  Without a listener the frame raises ShaderProgramError (this package's departure: Java3D's
default listener prints and draws on).
"""

from __future__ import annotations

import io

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    Color3f,
    ColoringAttributes,
    GeometryArray,
    IllegalRenderingStateException,
    QuadArray,
    Shape3D,
    ShaderError,
    ShaderErrorListener,
    TriangleArray,
    VirtualUniverse,
    snapshot,
)
from scenegraph.components.appearance import (
    Appearance,
    GLSLShaderProgram,
    ShaderAppearance,
    ShaderAttributeArray,
    ShaderAttributeSet,
    ShaderAttributeValue,
    SourceCodeShader,
)
from scenegraph.testing.snapshot import offscreen_universe

SIZE = 32
V120 = "#version 120\nvoid main() { gl_Position = ftransform(); }\n"
F_TINT = "#version 120\nuniform vec3 tint;\nvoid main() { gl_FragColor = vec4(tint, 1.0); }\n"
BROKEN = "#version 120\nvoid main() { gl_FragColor = vec4(undeclared_thing, 1.0); }\n"


# -- the API (no drawing) ------------------------------------------------------------------------------
def test_shader_error_fields_and_to_string_are_java3ds():
    error = ShaderError()
    assert error.getErrorCode() == ShaderError.NO_ERROR and str(error) == "NO_ERROR"
    error = ShaderError(ShaderError.LINK_ERROR, "GLSL shader program link error")
    assert str(error) == "LINK_ERROR: GLSL shader program link error"
    codes = ("NO_ERROR", "COMPILE_ERROR", "LINK_ERROR", "VERTEX_ATTRIBUTE_LOOKUP_ERROR",
             "SHADER_ATTRIBUTE_LOOKUP_ERROR", "SHADER_ATTRIBUTE_NAME_NOT_SET_ERROR",
             "SHADER_ATTRIBUTE_TYPE_ERROR", "UNSUPPORTED_LANGUAGE_ERROR")
    assert [getattr(ShaderError, name) for name in codes] == list(range(8))
    error.setErrorCode(42)
    assert str(error) == "UNKNOWN ERROR CODE (42): GLSL shader program link error"
    program, shape = GLSLShaderProgram(), Shape3D()
    error.setShaderProgram(program)
    error.setShape3D(shape)
    error.setDetailMessage("0:1(2): error: something")
    assert error.getShaderProgram() is program and error.getShape3D() is shape
    assert error.get_shape3d() is shape and error.getDetailMessage().endswith("something")
    for name in ("Canvas3D", "Geometry", "ShaderAppearance", "Shader", "ShaderAttributeSet",
                 "ShaderAttribute"):
        assert getattr(error, f"get{name}")() is None


def test_print_verbose_prints_what_java3d_prints():
    error = ShaderError(ShaderError.COMPILE_ERROR, "GLSL shader compile error")
    program = GLSLShaderProgram()
    error.setShaderProgram(program)
    error.setDetailMessage("the log")
    out = io.StringIO()
    error.printVerbose(out)
    assert out.getvalue() == (f"COMPILE_ERROR: GLSL shader compile error\nshaderProgram = {program}\n\n"
                              "Detail Message\n--------------\nthe log\n")


def test_print_verbose_defaults_to_stderr(capsys):
    ShaderError(ShaderError.LINK_ERROR, "x").printVerbose()
    assert capsys.readouterr().err == "LINK_ERROR: x\n"


def test_listener_interface_in_both_spellings():
    heard = []

    class JavaStyle(ShaderErrorListener):
        def errorOccurred(self, error):
            heard.append(("java", error))

    class PythonStyle(ShaderErrorListener):
        def error_occurred(self, error):
            heard.append(("python", error))

    universe = VirtualUniverse()
    for listener in (JavaStyle(), PythonStyle(), heard.append):
        universe.addShaderErrorListener(listener)
    error = ShaderError(ShaderError.LINK_ERROR, "x")
    assert universe._notify_shader_error_listeners(error)
    assert heard == [("java", error), ("python", error), error]
    with pytest.raises(NotImplementedError):
        ShaderErrorListener().errorOccurred(error)


def test_add_and_remove_follow_java3ds_set_rules():
    universe = VirtualUniverse()
    heard = []
    universe.addShaderErrorListener(None)  # ignored
    universe.addShaderErrorListener(heard.append)
    listener = heard.append
    universe.addShaderErrorListener(listener)
    universe.removeShaderErrorListener(None)
    universe.removeShaderErrorListener(lambda error: None)  # not added: nothing happens
    assert universe._notify_shader_error_listeners(ShaderError())
    assert len(heard) == 2  # two bound methods: two listeners (Java: two objects)
    universe2 = VirtualUniverse()
    universe2.addShaderErrorListener(listener)
    universe2.addShaderErrorListener(listener)
    universe2._notify_shader_error_listeners(ShaderError())
    assert len(heard) == 3  # the same object once
    universe2.removeShaderErrorListener(listener)
    assert not universe2._notify_shader_error_listeners(ShaderError())
    with pytest.raises(TypeError):
        universe2.addShaderErrorListener(42)


def test_an_exception_in_a_listener_is_printed_and_the_others_still_run(capsys):
    universe = VirtualUniverse()
    heard = []

    def failing(error):
        raise RuntimeError("listener bug")

    universe.addShaderErrorListener(failing)
    universe.addShaderErrorListener(heard.append)
    universe._notify_shader_error_listeners(ShaderError())
    assert len(heard) == 1
    err = capsys.readouterr().err
    assert "Exception occurred in ShaderErrorListener" in err and "listener bug" in err


# -- errors met while drawing -------------------------------------------------------------------------------
def quad(x0, x1, y0=-0.5, y1=0.5):
    q = QuadArray(4, GeometryArray.COORDINATES)
    q.setCoordinates(0, [x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y1, 0])
    return q


def shader_app(vertex=V120, fragment=F_TINT, *attrs, names=None, attr_names=None, colour=(1.0, 0.0, 0.0)):
    program = GLSLShaderProgram()
    program.setShaders([s for s in (SourceCodeShader(1, 1, vertex) if vertex else None,
                                    SourceCodeShader(1, 2, fragment) if fragment else None) if s is not None])
    if names is not None:
        program.setVertexAttrNames(list(names))
    if attr_names is not None:
        program.setShaderAttrNames(list(attr_names))
    program.setName("test program")
    app = ShaderAppearance()
    app.setShaderProgram(program)
    app.setColoringAttributes(ColoringAttributes(Color3f(*colour), ColoringAttributes.FASTEST))
    if attrs:
        values = ShaderAttributeSet()
        for attr in attrs:
            values.put(attr)
        app.setShaderAttributeSet(values)
    return app


def plain_green():
    app = Appearance()
    app.setColoringAttributes(ColoringAttributes(Color3f(0, 1, 0), ColoringAttributes.FASTEST))
    return app


class Scene:
    """An off-screen universe with a listener collecting the ShaderErrors; ``left`` / ``right`` shapes."""

    def __init__(self, left_app, right_app=None, listen=True):
        self.universe = offscreen_universe((SIZE, SIZE))
        self.errors = []
        if listen:
            self.universe.addShaderErrorListener(self.errors.append)
        root = BranchGroup()
        self.left = Shape3D(quad(-0.9, -0.1), left_app)
        self.right = Shape3D(quad(0.1, 0.9), right_app or plain_green())
        root.addChild(self.left)
        root.addChild(self.right)
        self.universe.addBranchGraph(root)

    def frame(self) -> np.ndarray:
        return np.asarray(snapshot(self.universe)).astype(int)

    def close(self):
        self.universe.cleanup()


LEFT, RIGHT = (SIZE // 2, SIZE // 4), (SIZE // 2, 3 * SIZE // 4)


@pytest.fixture
def scenes():
    made = []

    def make(*args, **kw):
        scene = Scene(*args, **kw)
        made.append(scene)
        return scene

    yield make
    for scene in made:
        scene.close()


@pytest.mark.gl
def test_compile_error_reaches_the_listener_and_the_frame_is_drawn(scenes):
    app = shader_app(V120, BROKEN)
    scene = scenes(app)
    img = scene.frame()
    # the failing shape is drawn without its program (its ColoringAttributes red); the other as ever
    assert tuple(img[LEFT]) == (255, 0, 0) and tuple(img[RIGHT]) == (0, 255, 0)
    (error,) = scene.errors
    assert error.getErrorCode() == ShaderError.COMPILE_ERROR
    assert error.getErrorMessage() == "GLSL shader compile error"
    assert "undeclared_thing" in error.getDetailMessage()  # the GLSL compiler's log
    program = app.getShaderProgram()
    assert error.getShaderProgram() is program and error.getShader() is program.getShaders()[1]
    assert error.getShape3D() is scene.left and error.getShaderAppearance() is app
    assert error.getCanvas3D() is scene.universe.getCanvas()
    assert error.getGeometry() is None and error.getShaderAttribute() is None
    # reported once: the next frame draws the same without a new report
    np.testing.assert_array_equal(scene.frame(), img)
    assert len(scene.errors) == 1


@pytest.mark.gl
def test_without_a_listener_the_frame_raises_as_before(scenes):
    scene = scenes(shader_app(V120, BROKEN), listen=False)
    with pytest.raises(IllegalRenderingStateException, match="undeclared_thing"):
        scene.frame()
    listener = scene.errors.append
    scene.universe.addShaderErrorListener(listener)  # a listener added later hears of the known failure
    assert tuple(scene.frame()[LEFT]) == (255, 0, 0)
    assert [e.getErrorCode() for e in scene.errors] == [ShaderError.COMPILE_ERROR]
    scene.universe.removeShaderErrorListener(listener)
    with pytest.raises(IllegalRenderingStateException):
        scene.frame()


@pytest.mark.gl
def test_link_error(scenes):
    no_main = "#version 120\nvoid helper() { gl_FragColor = vec4(1.0); }\n"
    scene = scenes(shader_app(V120, no_main))
    img = scene.frame()
    assert tuple(img[LEFT]) == (255, 0, 0) and tuple(img[RIGHT]) == (0, 255, 0)
    (error,) = scene.errors
    assert error.getErrorCode() == ShaderError.LINK_ERROR
    assert error.getErrorMessage() == "GLSL shader program link error"
    assert error.getDetailMessage() and error.getShader() is None


@pytest.mark.gl
def test_a_program_without_a_vertex_shader_is_a_link_error(scenes):
    scene = scenes(shader_app(None, F_TINT, ShaderAttributeValue("tint", Color3f(0, 0, 1))))
    assert tuple(scene.frame()[LEFT]) == (255, 0, 0)  # drawn without it: its ColoringAttributes red
    (error,) = scene.errors
    assert error.getErrorCode() == ShaderError.LINK_ERROR and "vertex shader" in error.getDetailMessage()


@pytest.mark.gl
def test_a_program_without_a_fragment_shader_colours_with_gl_front_color(scenes):
    # GL 2's fixed-function fragment stage (Java3D's VertexAttrTestGLSL has only a vertex shader)
    front = "#version 120\nvoid main() { gl_FrontColor = vec4(0.0, 0.0, 1.0, 1.0); gl_Position = ftransform(); }\n"
    scene = scenes(shader_app(front, None))
    assert tuple(scene.frame()[LEFT]) == (0, 0, 255) and scene.errors == []
    scene = scenes(shader_app(V120, None))  # no gl_FrontColor written: undefined in GL, white here
    assert tuple(scene.frame()[LEFT]) == (255, 255, 255) and scene.errors == []


@pytest.mark.gl
def test_two_failing_programs_each_report(scenes):
    scene = scenes(shader_app(V120, BROKEN), shader_app(BROKEN.replace("gl_FragColor", "gl_Position"), F_TINT,
                                                          colour=(0.0, 0.0, 1.0)))
    img = scene.frame()
    assert tuple(img[LEFT]) == (255, 0, 0) and tuple(img[RIGHT]) == (0, 0, 255)
    assert sorted(e.getShader().getShaderType() for e in scene.errors) == [1, 2]


@pytest.mark.gl
def test_shader_attribute_naming_a_missing_uniform(scenes):
    tint = ShaderAttributeValue("tint", Color3f(0, 0, 1))
    missing = ShaderAttributeValue("not_in_the_program", 1.0)
    app = shader_app(V120, F_TINT, tint, missing)
    scene = scenes(app)
    img = scene.frame()
    assert tuple(img[LEFT]) == (0, 0, 255)  # drawn with its program, the other uniform set
    (error,) = scene.errors
    assert error.getErrorCode() == ShaderError.SHADER_ATTRIBUTE_LOOKUP_ERROR
    assert "not_in_the_program" in error.getErrorMessage()
    assert error.getShaderAttribute() is missing
    assert error.getShaderAttributeSet() is app.getShaderAttributeSet()
    scene.frame()
    assert len(scene.errors) == 1  # once per program and attribute


@pytest.mark.gl
def test_shader_attr_names_the_program_lacks(scenes):
    scene = scenes(shader_app(V120, F_TINT, ShaderAttributeValue("tint", Color3f(0, 0, 1)),
                              attr_names=["tint", "ghost"]))
    assert tuple(scene.frame()[LEFT]) == (0, 0, 255)
    (error,) = scene.errors
    assert error.getErrorCode() == ShaderError.SHADER_ATTRIBUTE_LOOKUP_ERROR
    assert error.getErrorMessage() == "Attribute name lookup failed: ghost"
    assert error.getShaderAttribute() is None


@pytest.mark.gl
def test_shader_attribute_of_the_wrong_type(scenes):
    wrong = ShaderAttributeValue("tint", 1)  # an int for a vec3
    as_array = ShaderAttributeArray("scale", [1.0])
    fragment = ("#version 120\nuniform vec3 tint;\nuniform float scale;\n"
                "void main() { gl_FragColor = vec4(tint * scale + vec3(0.0, 1.0, 0.0), 1.0); }\n")
    scene = scenes(shader_app(V120, fragment, wrong, as_array, ShaderAttributeValue("unused", 0)))
    img = scene.frame()
    assert tuple(img[LEFT]) == (0, 255, 0)  # neither uniform set (tint stays 0), the program still draws
    codes = sorted((e.getErrorCode(), e.getShaderAttribute().getAttributeName()) for e in scene.errors)
    assert codes == [(ShaderError.SHADER_ATTRIBUTE_LOOKUP_ERROR, "unused"),
                     (ShaderError.SHADER_ATTRIBUTE_TYPE_ERROR, "scale"),
                     (ShaderError.SHADER_ATTRIBUTE_TYPE_ERROR, "tint")]


@pytest.mark.gl
def test_vertex_attribute_name_not_in_the_program(scenes):
    vertex = ("#version 120\nattribute float weight;\nvarying float w;\n"
              "void main() { w = weight; gl_Position = ftransform(); }\n")
    fragment = ("#version 120\nvarying float w;\n"
                "void main() { gl_FragColor = vec4(0.0, 0.0, 1.0 - w, 1.0); }\n")
    scene = scenes(shader_app(vertex, fragment, names=["weight", "misspelt"]))
    assert tuple(scene.frame()[LEFT]) == (0, 0, 255)  # weight has no data: 0
    assert scene.errors == []  # Java3D's GLSL lookup (JoglPipeline.lookupVertexAttrNames) reports nothing
    reserved = scenes(shader_app(vertex, fragment, names=["weight", "gl_Vertex"]))
    assert tuple(reserved.frame()[LEFT]) == (0, 0, 255)
    (error,) = reserved.errors  # a name GL refuses to bind is reported
    assert error.getErrorCode() == ShaderError.VERTEX_ATTRIBUTE_LOOKUP_ERROR
    assert error.getErrorMessage().startswith("Vertex Attribute name lookup failed: gl_Vertex")


@pytest.mark.gl
def test_errors_are_delivered_after_the_frame_so_a_listener_may_draw(scenes):
    scene = scenes(shader_app(V120, BROKEN))
    drawn = []

    def redraw(error):
        drawn.append(scene.frame())  # the frame that reported is over: drawing again is allowed

    scene.universe.addShaderErrorListener(redraw)
    scene.frame()
    assert len(drawn) == 1 and tuple(drawn[0][RIGHT]) == (0, 255, 0)


@pytest.mark.gl
def test_a_failing_program_with_vertex_attributes_is_drawn_without_them(scenes):
    array = TriangleArray(3, GeometryArray.COORDINATES | GeometryArray.VERTEX_ATTRIBUTES, 0, None, 1, [3])
    array.setCoordinates(0, [-0.9, -0.9, 0, -0.1, -0.9, 0, -0.5, 0.5, 0])
    app = shader_app(V120, BROKEN, names=["vertexColor"])
    scene = scenes(app)
    root = BranchGroup()
    root.addChild(Shape3D(array, app))
    scene.universe.addBranchGraph(root)
    img = scene.frame()
    assert tuple(img[SIZE - 4, SIZE // 4]) == (255, 0, 0)
    assert len(scene.errors) == 1
