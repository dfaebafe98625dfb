"""GeometryArray vertex attributes drawn by a ShaderAppearance's GLSL program (headless EGL).

A program colours each vertex from a float3 attribute ``vertexColor`` times a float1 ``weight``; the
picture must be the one the fixed-function pipeline draws from per-vertex colours of those products
(the same interpolation of the same values), for the data by copy, by reference (float arrays and
J3DBuffers), indexed, in strips, and after ``updateData``.
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    GeometryArray,
    IndexedTriangleArray,
    Shape3D,
    TriangleArray,
    TriangleStripArray,
    snapshot,
)
from scenegraph.components.appearance import GLSLShaderProgram, ShaderAppearance, SourceCodeShader
from scenegraph.components.j3d_buffer import J3DBuffer
from scenegraph.testing.snapshot import offscreen_universe

pytest.importorskip("scenegraph.backend")

C, VA, COLOR3 = GeometryArray.COORDINATES, GeometryArray.VERTEX_ATTRIBUTES, GeometryArray.COLOR_3
REF, NIO = GeometryArray.BY_REFERENCE, GeometryArray.USE_NIO_BUFFER
SIZE = 64
CORNERS = np.array([[-0.9, -0.9, 0.0], [0.9, -0.9, 0.0], [0.0, 0.9, 0.0]], np.float32)
COLORS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
WEIGHTS = np.array([1.0, 0.5, 0.75], np.float32)

V120 = """#version 120
attribute vec3 vertexColor;
attribute float weight;
varying vec3 c;
void main() { c = vertexColor * weight; gl_Position = ftransform(); }
"""
F120 = """#version 120
varying vec3 c;
void main() { gl_FragColor = vec4(c, 1.0); }
"""
V330 = """#version 330 core
in vec4 glVertex;
in vec3 vertexColor;
in float weight;
uniform mat4 glModelViewProjectionMatrix;
out vec3 c;
void main() { c = vertexColor * weight; gl_Position = glModelViewProjectionMatrix * glVertex; }
"""
F330 = """#version 330 core
in vec3 c;
out vec4 colour;
void main() { colour = vec4(c, 1.0); }
"""


def appearance(vertex=V120, fragment=F120, names=("vertexColor", "weight")):
    program = GLSLShaderProgram()
    program.setShaders([SourceCodeShader(1, 1, vertex), SourceCodeShader(1, 2, fragment)])
    program.setVertexAttrNames(list(names))
    app = ShaderAppearance()
    app.setShaderProgram(program)
    return app


def picture(*shapes) -> np.ndarray:
    root = BranchGroup()
    for shape in shapes:
        root.addChild(shape)
    return np.asarray(snapshot(root, size=(SIZE, SIZE))).astype(int)


def expected_picture(colors=COLORS * WEIGHTS[:, None]) -> np.ndarray:
    """What the fixed-function pipeline draws from per-vertex colours (unlit: the colours themselves)."""
    reference = TriangleArray(3, C | COLOR3)
    reference.setCoordinates(0, CORNERS.ravel().tolist())
    reference.setColors(0, np.asarray(colors, np.float32).ravel().tolist())
    return picture(Shape3D(reference))


def by_copy() -> TriangleArray:
    array = TriangleArray(3, C | VA, 0, None, 2, [3, 1])
    array.setCoordinates(0, CORNERS.ravel().tolist())
    array.setVertexAttrs(0, 0, COLORS.ravel().tolist())
    array.setVertexAttrs(1, 0, WEIGHTS.tolist())
    return array


def pixel(x: float, y: float) -> tuple[int, int]:
    """(row, column) of the pixel whose centre is nearest the point (x, y) of the z = 0 plane."""
    return int(round((1.0 - y) / 2.0 * SIZE - 0.5)), int(round((x + 1.0) / 2.0 * SIZE - 0.5))


@pytest.mark.gl
def test_by_copy_attributes_colour_the_vertices():
    img = picture(Shape3D(by_copy(), appearance()))
    expected = COLORS * WEIGHTS[:, None] * 255
    # near each corner (inside the triangle) the colour is nearly that vertex's
    for corner, colour in zip(((-0.8, -0.85), (0.8, -0.85), (0.0, 0.75)), expected):
        assert np.abs(img[pixel(*corner)] - colour).max() < 30
    # at the centroid each vertex weighs a third
    centroid = img[pixel(0.0, -0.3)]
    assert np.abs(centroid - expected.mean(axis=0)).max() <= 6
    assert tuple(img[1, 1]) == (0, 0, 0)  # outside the triangle
    np.testing.assert_array_equal(img, expected_picture())


@pytest.mark.gl
def test_glsl_330_inputs_are_bound_by_name_too():
    np.testing.assert_array_equal(picture(Shape3D(by_copy(), appearance(V330, F330))), expected_picture())


@pytest.mark.gl
def test_the_names_bind_by_position_not_by_declaration_order():
    # the program declares weight first; attribute 0 of the geometry is still vertexColor (names[0])
    swapped = V120.replace("attribute vec3 vertexColor;\nattribute float weight;",
                           "attribute float weight;\nattribute vec3 vertexColor;")
    np.testing.assert_array_equal(picture(Shape3D(by_copy(), appearance(swapped))), expected_picture())


@pytest.mark.gl
def test_by_reference_float_arrays_draw_the_same():
    array = TriangleArray(3, C | VA | REF, 0, None, 2, [3, 1])
    array.setCoordRefFloat(CORNERS.ravel())
    array.setVertexAttrRefFloat(0, COLORS.ravel())
    array.setVertexAttrRefFloat(1, WEIGHTS)
    np.testing.assert_array_equal(picture(Shape3D(array, appearance())), expected_picture())


@pytest.mark.gl
def test_j3d_buffers_draw_the_same():
    array = TriangleArray(3, C | VA | REF | NIO, 0, None, 2, [3, 1])
    array.setCoordRefBuffer(J3DBuffer(CORNERS.ravel()))
    array.setVertexAttrRefBuffer(0, J3DBuffer(COLORS.ravel()))
    array.setVertexAttrRefBuffer(1, J3DBuffer(WEIGHTS))
    np.testing.assert_array_equal(picture(Shape3D(array, appearance())), expected_picture())


@pytest.mark.gl
def test_initial_vertex_attr_index_picks_the_referenced_elements():
    array = TriangleArray(6, C | VA | REF, 0, None, 2, [3, 1])  # initial index + validVertexCount <= 6
    array.setValidVertexCount(3)
    array.setCoordRefFloat(np.concatenate([CORNERS.ravel(), np.zeros(9, np.float32)]))
    array.setVertexAttrRefFloat(0, np.concatenate([np.ones(6, np.float32), COLORS.ravel()]))
    array.setVertexAttrRefFloat(1, np.concatenate([[0.0], WEIGHTS]).astype(np.float32))
    array.setInitialVertexAttrIndex(0, 2)
    array.setInitialVertexAttrIndex(1, 1)
    np.testing.assert_array_equal(picture(Shape3D(array, appearance())), expected_picture())


@pytest.mark.gl
def test_indexed_attributes_follow_their_own_indices():
    array = IndexedTriangleArray(4, C | VA, 0, None, 2, [3, 1], 3)
    array.setCoordinates(0, [9, 9, 0, *CORNERS.ravel().tolist()])  # vertex 0 unused
    array.setCoordinateIndices(0, [1, 2, 3])
    array.setVertexAttrs(0, 0, COLORS[::-1].ravel().tolist())  # stored backwards: blue, green, red
    array.setVertexAttrIndices(0, 0, [2, 1, 0])
    array.setVertexAttrs(1, 0, [0.0, *WEIGHTS.tolist()])
    array.setVertexAttrIndices(1, 0, [1, 2, 3])
    np.testing.assert_array_equal(picture(Shape3D(array, appearance())), expected_picture())


@pytest.mark.gl
def test_indexed_use_coord_index_only():
    ucio = GeometryArray.USE_COORD_INDEX_ONLY
    array = IndexedTriangleArray(3, C | VA | ucio, 0, None, 2, [3, 1], 3)
    array.setCoordinates(0, CORNERS[::-1].ravel().tolist())
    array.setCoordinateIndices(0, [2, 1, 0])
    array.setVertexAttrs(0, 0, COLORS[::-1].ravel().tolist())
    array.setVertexAttrs(1, 0, WEIGHTS[::-1].tolist())
    np.testing.assert_array_equal(picture(Shape3D(array, appearance())), expected_picture())


@pytest.mark.gl
def test_strip_arrays_carry_attributes():
    array = TriangleStripArray(3, C | VA, 0, None, 2, [3, 1], [3])
    array.setCoordinates(0, CORNERS.ravel().tolist())
    array.setVertexAttrs(0, 0, COLORS.ravel().tolist())
    array.setVertexAttrs(1, 0, WEIGHTS.tolist())
    np.testing.assert_array_equal(picture(Shape3D(array, appearance())), expected_picture())


@pytest.mark.gl
def test_update_data_reaches_the_next_frame():
    array = TriangleArray(3, C | VA | REF, 0, None, 2, [3, 1])
    array.setCapability(GeometryArray.ALLOW_REF_DATA_WRITE)
    weights = WEIGHTS.copy()
    array.setCoordRefFloat(CORNERS.ravel())
    array.setVertexAttrRefFloat(0, COLORS.ravel())
    array.setVertexAttrRefFloat(1, weights)
    universe = offscreen_universe((SIZE, SIZE))
    try:
        root = BranchGroup()
        root.addChild(Shape3D(array, appearance()))
        universe.addBranchGraph(root)
        first = np.asarray(snapshot(universe)).astype(int)
        np.testing.assert_array_equal(first, expected_picture())

        def halve(geometry):
            weights[:] = 0.5

        array.updateData(halve)
        second = np.asarray(snapshot(universe)).astype(int)
        np.testing.assert_array_equal(second, expected_picture(COLORS * 0.5))
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_by_copy_changes_to_a_live_geometry_reach_the_next_frame():
    array = by_copy()
    array.setCapability(GeometryArray.ALLOW_VERTEX_ATTR_WRITE)
    universe = offscreen_universe((SIZE, SIZE))
    try:
        root = BranchGroup()
        root.addChild(Shape3D(array, appearance()))
        universe.addBranchGraph(root)
        snapshot(universe)
        array.setVertexAttrs(1, 0, [1.0, 1.0, 1.0])
        np.testing.assert_array_equal(np.asarray(snapshot(universe)).astype(int), expected_picture(COLORS))
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_a_name_without_data_reads_gl_defaults():
    # three names, two attributes: "extra" has no data and reads (0, 0, 0, 1)
    vertex = ("#version 120\nattribute vec3 vertexColor;\nattribute float weight;\nattribute vec4 extra;\n"
              "varying vec3 c;\nvoid main() {\n"
              "  c = vertexColor * weight + extra.xyz + vec3(0.0, 0.0, extra.w - 1.0);\n"
              "  gl_Position = ftransform(); }\n")
    img = picture(Shape3D(by_copy(), appearance(vertex, names=("vertexColor", "weight", "extra"))))
    np.testing.assert_array_equal(img, expected_picture())


@pytest.mark.gl
def test_a_shape_without_attributes_beside_one_with_them():
    plain = TriangleArray(3, C)
    plain.setCoordinates(0, (CORNERS * 0.2 + [0.7, 0.7, 0.0]).ravel().tolist())
    img = picture(Shape3D(by_copy(), appearance()), Shape3D(plain, appearance()))
    # the small triangle has no attribute data: vertexColor (0, 0, 0) x weight 0 draws black over black
    np.testing.assert_array_equal(img, expected_picture())
