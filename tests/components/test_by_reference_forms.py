"""By-reference geometry data in every Java3D form: arrays of vecmath tuples (``setCoordRef3f`` ...),
NIO-style J3DBuffers (``*RefBuffer``, USE_NIO_BUFFER), and the INTERLEAVED array
(``setInterleavedVertices`` / ``setInterleavedVertexBuffer``): each draws what the same data by copy
draws, follows ``updateData``, and refuses what Java3D refuses."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    CapabilityNotSetException,
    Color3f,
    Color4f,
    GeometryArray,
    IllegalArgumentException,
    IllegalStateException,
    IndexedTriangleArray,
    Point3d,
    Point3f,
    Shape3D,
    TexCoord2f,
    TriangleArray,
    Vector3f,
    snapshot,
)
from scenegraph.components.j3d_buffer import J3DBuffer

C, N, REF, NIO, IL = (GeometryArray.COORDINATES, GeometryArray.NORMALS, GeometryArray.BY_REFERENCE,
                      GeometryArray.USE_NIO_BUFFER, GeometryArray.INTERLEAVED)
COLOR3, COLOR4, TEX2 = GeometryArray.COLOR_3, GeometryArray.COLOR_4, GeometryArray.TEXTURE_COORDINATE_2
COORDS = np.array([[-0.8, -0.7, 0.0], [0.8, -0.6, 0.0], [0.1, 0.8, 0.0], [-0.5, 0.5, -0.2], [-0.1, 0.1, -0.2],
                   [-0.9, 0.2, -0.2]], np.float32)
COLORS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1]], np.float32)


def by_copy() -> TriangleArray:
    array = TriangleArray(6, C | COLOR3)
    array.setCoordinates(0, COORDS.ravel().tolist())
    array.setColors(0, COLORS.ravel().tolist())
    return array


def picture(geometry) -> np.ndarray:
    root = BranchGroup()
    root.addChild(Shape3D(geometry))
    return np.asarray(snapshot(root, size=(64, 64)))


@pytest.mark.gl
@pytest.mark.parametrize("form", ["tuples", "buffer", "interleaved", "interleaved-buffer", "byte-buffer"])
def test_every_form_draws_what_the_copied_data_draws(form):
    expected = picture(by_copy())
    if form == "tuples":
        array = TriangleArray(6, C | COLOR3 | REF)
        array.setCoordRef3f([Point3f(*p) for p in COORDS.tolist()])
        array.setColorRef3f([Color3f(*c) for c in COLORS.tolist()])
    elif form == "buffer":
        array = TriangleArray(6, C | COLOR3 | REF | NIO)
        array.setCoordRefBuffer(J3DBuffer(COORDS.ravel().copy()))
        array.setColorRefBuffer(J3DBuffer(COLORS.ravel().copy()))
    elif form == "byte-buffer":
        array = TriangleArray(6, C | COLOR3 | REF | NIO)
        array.setCoordRefBuffer(J3DBuffer(COORDS.astype(np.float64).ravel()))
        array.setColorRefBuffer(J3DBuffer((COLORS * 255).astype(np.uint8).ravel()))
    else:
        records = np.hstack([COLORS, COORDS]).ravel()  # colour, then coordinate, per vertex
        array = TriangleArray(6, C | COLOR3 | REF | IL | (NIO if form == "interleaved-buffer" else 0))
        if form == "interleaved":
            array.setInterleavedVertices(records)
            assert array.getInterleavedVertices() is records
        else:
            array.setInterleavedVertexBuffer(J3DBuffer(records))
    assert np.array_equal(picture(array), expected)


@pytest.mark.gl
def test_interleaved_with_normals_and_texture_coordinates_in_java3d_order_and_update_data():
    array = TriangleArray(3, C | N | COLOR4 | TEX2 | REF | IL)
    tex = np.array([[0, 0], [1, 0], [0, 1]], np.float32)
    colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], np.float32)
    normals = np.tile([0, 0, 1], (3, 1)).astype(np.float32)
    records = np.hstack([tex, colors, normals, COORDS[:3]]).astype(np.float32)  # 2 + 4 + 3 + 3 = 12 a vertex
    array.setInterleavedVertices(records.ravel())
    assert np.array_equal(array._source_rows("coord", 0), COORDS[:3])
    assert np.array_equal(array._source_rows("tex", 0), tex)
    assert np.array_equal(array._source_rows("color", 0), colors)
    flat = records.ravel()
    before = picture(array)

    def move(geometry):
        flat.reshape(3, 12)[:, 9] += 0.1  # every x a little to the right, in the caller's array

    array.updateData(move)
    assert np.allclose(array._source_rows("coord", 0)[:, 0], COORDS[:3, 0] + 0.1)
    assert not np.array_equal(picture(array), before)


def test_tuple_forms_read_the_callers_tuples_and_their_widths_must_match_the_format():
    points = [Point3d(*p) for p in COORDS.tolist()]
    array = TriangleArray(6, C | COLOR3 | REF)
    array.setCoordRef3d(points)
    array.setColorRef3b([(255, 0, 0)] * 6)  # (no Color3b class here: byte triples)
    assert array.getCoordRef3d() is points
    points[0].x = 0.25  # by reference: the next read sees it
    assert array._source_rows("coord", 0)[0, 0] == 0.25
    assert np.allclose(array._source_rows("color", 0)[0], [1.0, 0.0, 0.0])
    with pytest.raises(IllegalArgumentException, match="4-component elements, but the vertex format has 3"):
        TriangleArray(6, C | COLOR3 | REF).setColorRef4f([Color4f(1, 0, 0, 1)] * 6)
    with pytest.raises(IllegalArgumentException, match="already non-null"):
        array.setCoordRefFloat(COORDS.ravel())
    with pytest.raises(IndexError, match="too small"):
        TriangleArray(6, C | REF).setCoordRef3f([Point3f(0, 0, 0)] * 3)
    textured = TriangleArray(3, C | TEX2 | REF)
    textured.setTexCoordRef2f(0, [TexCoord2f(0, 0), TexCoord2f(1, 0), TexCoord2f(0, 1)])
    assert np.array_equal(textured._source_rows("tex", 0), [[0, 0], [1, 0], [0, 1]])
    lit = TriangleArray(3, C | N | REF)
    lit.setNormalRef3f([Vector3f(0, 0, 1)] * 3)
    assert np.array_equal(lit._source_rows("normal", 0), [[0, 0, 1]] * 3)


def test_modes_capabilities_and_bad_values_are_refused_as_java3d_does():
    with pytest.raises(IllegalStateException, match="must be in USE_NIO_BUFFER mode"):
        TriangleArray(3, C | REF).setCoordRefBuffer(J3DBuffer(np.zeros(9, np.float32)))
    with pytest.raises(IllegalStateException, match="must not be in USE_NIO_BUFFER mode"):
        TriangleArray(3, C | REF | NIO).setCoordRef3f([Point3f()] * 3)
    with pytest.raises(IllegalStateException, match="must be in INTERLEAVED mode"):
        TriangleArray(3, C | REF).setInterleavedVertices(np.zeros(9, np.float32))
    with pytest.raises(IllegalStateException, match="INTERLEAVED mode"):
        TriangleArray(3, C | REF | IL).setCoordRef3f([Point3f()] * 3)
    with pytest.raises(IndexError, match="interleaved array length 6 is too small: 9 values needed"):
        TriangleArray(3, C | REF | IL).setInterleavedVertices(np.zeros(6, np.float32))
    bad = np.zeros(9, np.float32)
    bad[4] = np.nan
    with pytest.raises(ValueError, match="interleaved array element"):
        TriangleArray(3, C | REF | IL).setInterleavedVertices(bad)
    with pytest.raises(TypeError, match="J3DBuffer"):
        TriangleArray(3, C | REF | NIO).setCoordRefBuffer(np.zeros(9, np.float32))
    with pytest.raises(IllegalArgumentException, match="must hold floats"):
        TriangleArray(3, C | REF | NIO).setCoordRefBuffer(J3DBuffer(np.zeros(9, np.uint8)))
    with pytest.raises(TypeError, match="numbers"):
        J3DBuffer(np.array(["a", "b"]))
    live = TriangleArray(3, C | REF | IL)
    root = BranchGroup()
    root.addChild(Shape3D(live))
    from scenegraph import Locale, VirtualUniverse

    Locale(VirtualUniverse()).addBranchGraph(root)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_REF_DATA_WRITE"):
        live.setInterleavedVertices(np.zeros(9, np.float32))


@pytest.mark.gl
def test_indexed_geometry_reads_interleaved_vertices_through_its_indices():
    array = IndexedTriangleArray(4, C | COLOR3 | REF | IL, 6)
    square = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], np.float32)
    colours = np.tile([0.0, 1.0, 0.0], (4, 1)).astype(np.float32)
    array.setInterleavedVertices(np.hstack([colours, square]).ravel())
    array.setCoordinateIndices(0, [0, 1, 2, 0, 2, 3])
    array.setColorIndices(0, [0, 1, 2, 0, 2, 3])
    image = picture(array)
    assert image[32, 32].tolist() == [0, 255, 0] and image[2, 2].tolist() == [0, 0, 0]
