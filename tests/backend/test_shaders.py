"""ShaderAppearance programs drawn by the backend (headless EGL): GLSL 1.20 sources translated to 3.30,
3.30 sources passed through, uniforms from a ShaderAttributeSet, samplers and compile errors."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import BranchGroup, Color3f, GeometryArray, QuadArray, Shape3D, snapshot
from scenegraph.components.appearance import (
    ColoringAttributes,
    GLSLShaderProgram,
    ShaderAppearance,
    ShaderAttributeArray,
    ShaderAttributeSet,
    ShaderAttributeValue,
    SourceCodeShader,
)
from scenegraph.components.texture import Texture, Texture2D
from scenegraph.exceptions import IllegalRenderingStateException

backend = pytest.importorskip("scenegraph.backend")

from scenegraph.backend._user_shaders import FRAGMENT, VERTEX, translate  # noqa: E402
from scenegraph import ImageComponent, ImageComponent2D  # noqa: E402

SIZE = 32
V120 = "#version 120\nvoid main() { gl_Position = ftransform(); }\n"
F_TINT = "#version 120\nuniform vec3 tint;\nvoid main() { gl_FragColor = vec4(tint, 1.0); }\n"


def quad(half=0.5, st=False):
    fmt = GeometryArray.COORDINATES | (GeometryArray.TEXTURE_COORDINATE_2 if st else 0)
    q = QuadArray(4, fmt)
    q.setCoordinates(0, [-half, -half, 0, half, -half, 0, half, half, 0, -half, half, 0])
    if st:
        q.setTextureCoordinates(0, 0, [0, 0, 1, 0, 1, 1, 0, 1])
    return q


def shader_shape(vertex, fragment, *attrs, geometry=None, texture=None):
    program = GLSLShaderProgram()
    program.setShaders([SourceCodeShader(1, 1, vertex), SourceCodeShader(1, 2, fragment)])
    program.setName("test program")
    app = ShaderAppearance()
    app.setShaderProgram(program)
    if attrs:
        values = ShaderAttributeSet()
        for attr in attrs:
            values.put(attr)
        app.setShaderAttributeSet(values)
    if texture is not None:
        app.setTexture(texture)
    return Shape3D(geometry or quad(), app)


def render(*nodes) -> np.ndarray:
    root = BranchGroup()
    for node in nodes:
        root.addChild(node)
    return np.asarray(snapshot(root, size=(SIZE, SIZE))).astype(int)


def test_translate_rewrites_the_old_built_ins():
    out = translate("#version 120\nvarying vec4 c;\nvoid main() { c = gl_Color; gl_Position = ftransform(); }", VERTEX)
    assert out.startswith("#version 330 core\n")
    assert "in vec4 glVertex;" in out and "in vec4 glColor;" in out
    assert "uniform mat4 glModelViewProjectionMatrix;" in out
    assert "out vec4 c;" in out and "gl_Color" not in out and "ftransform" not in out
    frag = translate("varying vec4 c;\nuniform sampler2D t;\nvoid main() { gl_FragColor = texture2D(t, c.xy); }", FRAGMENT)
    assert "in vec4 c;" in frag and "out vec4 glFragColor;" in frag and "texture(t, c.xy)" in frag
    source = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n"
    assert translate(source, FRAGMENT) == source


@pytest.mark.gl
def test_glsl120_program_draws_the_uniform_colour_where_the_shape_is():
    img = render(shader_shape(V120, F_TINT, ShaderAttributeValue("tint", Color3f(0.0, 1.0, 0.0))))
    assert tuple(img[SIZE // 2, SIZE // 2]) == (0, 255, 0)
    assert tuple(img[1, 1]) == (0, 0, 0)  # outside the quad ([-0.5, 0.5]^2 of the [-1, 1]^2 canvas)


@pytest.mark.gl
def test_vertex_shader_moves_vertices():
    moving = ("#version 120\nuniform float shift;\nvoid main() {\n"
              "  gl_Position = gl_ModelViewProjectionMatrix * (gl_Vertex + vec4(shift, 0.0, 0.0, 0.0)); }\n")
    img = render(shader_shape(moving, F_TINT, ShaderAttributeValue("tint", Color3f(1, 1, 1)),
                              ShaderAttributeValue("shift", 0.5), geometry=quad(0.25)))
    row = img[SIZE // 2]
    lit = np.flatnonzero(row[:, 0] > 0)
    # the quad [-0.25, 0.25] moved by 0.5: x in [0.25, 0.75], columns 20..27 of 32
    assert lit.min() == 20 and lit.max() == 27


@pytest.mark.gl
def test_330_program_is_passed_through():
    vertex = ("#version 330 core\nin vec4 glVertex;\nuniform mat4 glModelViewProjectionMatrix;\n"
              "void main() { gl_Position = glModelViewProjectionMatrix * glVertex; }\n")
    fragment = "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(0.0, 0.0, 1.0, 1.0); }\n"
    img = render(shader_shape(vertex, fragment))
    assert tuple(img[SIZE // 2, SIZE // 2]) == (0, 0, 255)


@pytest.mark.gl
def test_uniform_array():
    fragment = ("#version 120\nuniform float parts[3];\n"
                "void main() { gl_FragColor = vec4(parts[0], parts[1], parts[2], 1.0); }\n")
    img = render(shader_shape(V120, fragment, ShaderAttributeArray("parts", [1.0, 0.0, 1.0])))
    assert tuple(img[SIZE // 2, SIZE // 2]) == (255, 0, 255)


@pytest.mark.gl
def test_sampler_reads_texture_unit_0():
    pixels = np.zeros((2, 2, 3), np.uint8)
    pixels[:] = (255, 128, 0)
    tex = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2)
    tex.setImage(0, ImageComponent2D(ImageComponent.FORMAT_RGB, pixels))
    vertex = ("#version 120\nvarying vec2 st;\n"
              "void main() { st = gl_MultiTexCoord0.xy; gl_Position = ftransform(); }\n")
    fragment = ("#version 120\nuniform sampler2D image;\nvarying vec2 st;\n"
                "void main() { gl_FragColor = texture2D(image, st); }\n")
    img = render(shader_shape(vertex, fragment, ShaderAttributeValue("image", 0), geometry=quad(st=True),
                              texture=tex))
    assert tuple(img[SIZE // 2, SIZE // 2]) == (255, 128, 0)


@pytest.mark.gl
def test_vertex_colour_without_colours_is_the_coloring_attributes_colour():
    vertex = "#version 120\nvarying vec4 c;\nvoid main() { c = gl_Color; gl_Position = ftransform(); }\n"
    fragment = "#version 120\nvarying vec4 c;\nvoid main() { gl_FragColor = c; }\n"
    shape = shader_shape(vertex, fragment)
    shape.getAppearance().setColoringAttributes(ColoringAttributes(Color3f(1, 0, 0), ColoringAttributes.FASTEST))
    assert tuple(render(shape)[SIZE // 2, SIZE // 2]) == (255, 0, 0)


@pytest.mark.gl
def test_compile_error_names_the_shader_and_quotes_the_log_and_the_next_frame_draws():
    broken = "#version 120\nvoid main() { gl_FragColor = vec4(undeclared_thing, 1.0); }\n"
    with pytest.raises(IllegalRenderingStateException) as info:
        render(shader_shape(V120, broken))
    message = str(info.value)
    assert "fragment shader" in message and "SourceCodeShader" in message and "test program" in message
    assert "undeclared_thing" in message  # the GLSL compiler's log names it
    img = render(shader_shape(V120, F_TINT, ShaderAttributeValue("tint", Color3f(1.0, 1.0, 0.0))))
    assert tuple(img[SIZE // 2, SIZE // 2]) == (255, 255, 0)
