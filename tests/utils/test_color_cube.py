"""ColorCube against Java3D's own arrays (``com/sun/j3d/utils/geometry/ColorCube.java``)."""

import numpy as np
import pytest

import scenegraph
from scenegraph import GeometryArray, QuadArray, Shape3D
from scenegraph.utils.geometry import ColorCube

# Java3D's ``verts`` and ``colors`` arrays, transcribed face by face.
JAVA_VERTS = [
    1, -1, 1, 1, 1, 1, -1, 1, 1, -1, -1, 1,  # front
    -1, -1, -1, -1, 1, -1, 1, 1, -1, 1, -1, -1,  # back
    1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1,  # right
    -1, -1, 1, -1, 1, 1, -1, 1, -1, -1, -1, -1,  # left
    1, 1, 1, 1, 1, -1, -1, 1, -1, -1, 1, 1,  # top
    -1, -1, 1, -1, -1, -1, 1, -1, -1, 1, -1, 1,  # bottom
]
FACES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1)]
JAVA_COLORS = [c for face in FACES for c in face * 4]


def test_is_a_shape3d_with_one_quad_array():
    cube = ColorCube()
    assert isinstance(cube, Shape3D)
    assert cube.numGeometries() == 1
    geometry = cube.getGeometry()
    assert isinstance(geometry, QuadArray)
    assert geometry.getVertexCount() == 24
    assert geometry.getVertexFormat() == GeometryArray.COORDINATES | GeometryArray.COLOR_3
    assert cube.getAppearance() is None  # unlit, per-vertex colours


def test_unit_cube_vertices_and_colours_are_javas():
    geometry = ColorCube().getGeometry()
    np.testing.assert_array_equal(geometry.getCoordinates(0), np.reshape(JAVA_VERTS, (24, 3)))
    np.testing.assert_array_equal(geometry.getColors(0), np.reshape(JAVA_COLORS, (24, 3)))


@pytest.mark.parametrize("scale", [0.2, 0.4, 2.5, -1.0])
def test_scaled_vertices_are_float_products(scale):
    # Java: scaledVerts[i] = verts[i] * (float) scale, in single precision.
    expected = (np.float32(scale) * np.reshape(JAVA_VERTS, (24, 3)).astype(np.float32)).astype(np.float64)
    geometry = ColorCube(scale).getGeometry()
    np.testing.assert_array_equal(geometry.getCoordinates(0), expected)
    np.testing.assert_array_equal(geometry.getColors(0), np.reshape(JAVA_COLORS, (24, 3)))


def test_face_colours_by_axis():
    coords = ColorCube(0.5).getGeometry().getCoordinates(0)
    colors = ColorCube(0.5).getGeometry().getColors(0)
    faces = {(2, 1): (1, 0, 0), (2, -1): (0, 1, 0), (0, 1): (0, 0, 1), (0, -1): (1, 1, 0),
             (1, 1): (1, 0, 1), (1, -1): (0, 1, 1)}
    for face in range(6):
        quad = coords[4 * face: 4 * face + 4]
        axis = int(np.flatnonzero(np.ptp(quad, axis=0) == 0)[0])
        sign = int(np.sign(quad[0, axis]))
        assert tuple(colors[4 * face]) == faces[(axis, sign)]
        assert (colors[4 * face: 4 * face + 4] == colors[4 * face]).all()


def test_faces_are_counter_clockwise_from_outside():
    coords = ColorCube().getGeometry().getCoordinates(0)
    for face in range(6):
        a, b, c = coords[4 * face: 4 * face + 3]
        normal = np.cross(b - a, c - a)
        centre = coords[4 * face: 4 * face + 4].mean(axis=0)
        assert np.dot(normal, centre) > 0  # the winding's normal points out of the cube


def test_scale_and_deprecated_get_shape():
    assert ColorCube().getScale() == 1.0
    assert ColorCube(0.4).getScale() == 0.4
    assert ColorCube(scale=0.3).get_scale() == 0.3
    assert ColorCube(0.4).scale == 0.4
    cube = ColorCube(2)
    assert cube.getShape() is cube
    with pytest.raises(TypeError):
        ColorCube("big")
    with pytest.raises(TypeError):
        ColorCube(True)


@pytest.mark.parametrize("scale", [1.0, 0.2])
def test_bounds_are_the_cube(scale):
    bounds = ColorCube(scale).getBounds()
    s = float(np.float32(scale))
    assert tuple(bounds.getLower()) == pytest.approx((-s, -s, -s))
    assert tuple(bounds.getUpper()) == pytest.approx((s, s, s))


def test_exported_from_the_package():
    assert scenegraph.ColorCube is ColorCube
    assert "ColorCube" in scenegraph.__all__
