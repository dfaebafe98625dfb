"""GeometryArray vertex attributes (VERTEX_ATTRIBUTES, Java3D 1.4): the constructors of every array class,
Java3D's validation, by-copy and by-reference access, indexed access, capabilities, and what the
renderer reads (``render_arrays``)."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    CapabilityNotSetException,
    GeometryArray,
    IllegalArgumentException,
    IllegalStateException,
    IndexedGeometryArray,
    IndexedLineStripArray,
    IndexedQuadArray,
    IndexedTriangleArray,
    IndexedTriangleFanArray,
    IndexedTriangleStripArray,
    LineArray,
    LineStripArray,
    Point2f,
    Point3f,
    Point4f,
    PointArray,
    QuadArray,
    Shape3D,
    TriangleArray,
    TriangleFanArray,
    TriangleStripArray,
)
from scenegraph.components.j3d_buffer import J3DBuffer

C, VA = GeometryArray.COORDINATES, GeometryArray.VERTEX_ATTRIBUTES
REF, NIO, IL = GeometryArray.BY_REFERENCE, GeometryArray.USE_NIO_BUFFER, GeometryArray.INTERLEAVED
UCIO = GeometryArray.USE_COORD_INDEX_ONLY


def triangle(fmt=C | VA, sizes=(3, 1)):
    return TriangleArray(3, fmt, 0, None, len(sizes), list(sizes))


def test_format_bit_and_capability_values_are_java3ds():
    assert GeometryArray.VERTEX_ATTRIBUTES == 0x1000
    assert (GeometryArray.ALLOW_VERTEX_ATTR_READ, GeometryArray.ALLOW_VERTEX_ATTR_WRITE) == (22, 23)
    indexed = IndexedGeometryArray
    assert (indexed.ALLOW_VERTEX_ATTR_INDEX_READ, indexed.ALLOW_VERTEX_ATTR_INDEX_WRITE) == (24, 25)


@pytest.mark.parametrize("make", [
    lambda: PointArray(2, C | VA, 0, None, 1, [2]),
    lambda: LineArray(2, C | VA, 0, None, 1, [2]),
    lambda: TriangleArray(3, C | VA, 0, None, 1, [2]),
    lambda: QuadArray(4, C | VA, 0, None, 1, [2]),
    lambda: LineStripArray(4, C | VA, 0, None, 1, [2], [2, 2]),
    lambda: TriangleStripArray(4, C | VA, 0, None, 1, [2], [4]),
    lambda: TriangleFanArray(4, C | VA, 0, None, 1, [2], [4]),
    lambda: IndexedTriangleArray(4, C | VA, 0, None, 1, [2], 6),
    lambda: IndexedQuadArray(4, C | VA, 0, None, 1, [2], 4),
    lambda: IndexedLineStripArray(4, C | VA, 0, None, 1, [2], 4, [2, 2]),
    lambda: IndexedTriangleStripArray(4, C | VA, 0, None, 1, [2], 4, [4]),
    lambda: IndexedTriangleFanArray(4, C | VA, 0, None, 1, [2], 4, [4]),
    lambda: TriangleArray(3, C | VA, tex_coord_set_count=0, tex_coord_set_map=None, vertex_attr_count=1,
                          vertex_attr_sizes=[2]),
])
def test_every_class_takes_the_vertex_attribute_constructor(make):
    array = make()
    assert array.getVertexAttrCount() == 1 and array.getVertexAttrSizes() == [2]
    assert array.vertex_attr_count == 1 and array.vertex_attr_sizes == [2]


def test_the_other_constructors_have_no_vertex_attributes():
    assert TriangleArray(3, C).getVertexAttrCount() == 0
    assert TriangleArray(3, C | VA).getVertexAttrCount() == 0  # the flag alone: Java3D accepts a count of 0
    assert TriangleArray(3, C).getVertexAttrSizes() == []


def test_get_vertex_attr_sizes_fills_the_array_given():
    out = [0, 0, 0]
    assert triangle(sizes=(4, 2)).getVertexAttrSizes(out) is out and out == [4, 2, 0]


@pytest.mark.parametrize("fmt, count, sizes, message", [
    (C, 1, [3], "VERTEX_ATTRIBUTES flag is not set"),
    (C | VA, 2, [3], "vertexAttrSizes.length"),
    (C | VA, 1, [3, 1], "vertexAttrSizes.length"),
    (C | VA, 1, [0], "out of range"),
    (C | VA, 1, [5], "out of range"),
    (C | VA, -1, None, "vertexAttrCount < 0"),
    (C | VA, 0, [2], "vertexAttrSizes.length"),
    (C | VA | REF | IL, 1, [2], "INTERLEAVED"),
])
def test_constructor_validation_is_java3ds(fmt, count, sizes, message):
    with pytest.raises(IllegalArgumentException, match=message):
        TriangleArray(3, fmt, 0, None, count, sizes)


def test_sizes_without_the_flag_and_a_zero_count_are_ignored_as_in_java3d():
    assert TriangleArray(3, C, 0, None, 0, [3]).getVertexAttrCount() == 0


def test_a_missing_sizes_array_is_a_type_error():  # Java: NullPointerException
    with pytest.raises(TypeError):
        TriangleArray(3, C | VA, 0, None, 1, None)


def test_vertex_attr_count_below_zero_comes_before_the_format_rules():
    with pytest.raises(IllegalArgumentException, match="vertexAttrCount < 0"):
        TriangleArray(3, 0, 0, None, -1, None)  # Java3D checks vertexAttrCount before COORDINATES


def test_by_copy_set_and_get_in_every_form():
    array = triangle()
    array.setVertexAttr(0, 0, [1.0, 2.0, 3.0, 99.0])  # float[]: the first 3 values
    array.setVertexAttr(0, 1, Point3f(4, 5, 6))
    array.setVertexAttrs(0, 2, [7, 8, 9])
    array.setVertexAttrs(1, 0, [0.5, 0.25, 0.125])
    np.testing.assert_array_equal(array.getVertexAttrs(0, 0), [[1, 2, 3], [4, 5, 6], [7, 8, 9]])
    assert array.getVertexAttr(1, 2).tolist() == [0.125]
    point = Point3f()
    assert array.getVertexAttr(0, 1, point) is point and tuple(point) == (4.0, 5.0, 6.0)
    out = [0.0] * 6
    array.getVertexAttrs(0, 1, out)
    assert out == [4, 5, 6, 7, 8, 9]
    points = [Point3f(), Point3f()]
    array.getVertexAttrs(0, 0, points)
    assert tuple(points[1]) == (4.0, 5.0, 6.0)
    np.testing.assert_array_equal(array.vertex_attributes[1], [[0.5], [0.25], [0.125]])


def test_the_start_length_forms_copy_a_range_of_the_source():
    array = triangle(sizes=(2,))
    array.setVertexAttrs(0, 1, [Point2f(1, 1), Point2f(2, 2), Point2f(3, 3)], 1, 2)
    np.testing.assert_array_equal(array.getVertexAttrs(0, 0), [[0, 0], [2, 2], [3, 3]])
    array.setVertexAttrs(0, 0, [9, 9, 8, 8], 1, 1)
    assert array.getVertexAttr(0, 0).tolist() == [8, 8]


def test_point_forms_must_match_the_attribute_size():
    array = triangle(sizes=(4, 2))
    array.setVertexAttr(0, 0, Point4f(1, 2, 3, 4))
    array.setVertexAttr(1, 0, Point2f(1, 2))
    with pytest.raises(IllegalStateException, match="vertexAttrSize invalid"):
        array.setVertexAttr(1, 0, Point3f(1, 2, 3))
    with pytest.raises(IllegalStateException, match="vertexAttrSize invalid"):
        array.setVertexAttrs(0, 0, [Point2f(1, 2)])
    with pytest.raises(IllegalStateException, match="vertexAttrSize invalid"):
        array.getVertexAttr(0, 0, Point3f())


def test_out_of_range_attribute_numbers_indices_and_short_arrays_are_index_errors():
    array = triangle()
    with pytest.raises(IndexError, match="vertexAttrNum"):
        array.setVertexAttr(2, 0, [1, 2, 3])
    with pytest.raises(IndexError):
        array.setVertexAttr(0, 3, [1, 2, 3])
    with pytest.raises(IndexError):
        array.setVertexAttr(0, 0, [1, 2])  # fewer than the attribute's 3 values
    with pytest.raises(IndexError):
        array.setVertexAttrs(0, 2, [1, 2, 3, 4, 5, 6])  # two attributes from the last vertex
    with pytest.raises(IndexError, match="no vertex attributes"):
        TriangleArray(3, C).getVertexAttr(0, 0)


def test_non_finite_values_are_refused_as_for_the_other_components():
    with pytest.raises(IllegalArgumentException, match="vertex attribute"):
        triangle().setVertexAttr(1, 0, [float("nan")])


def test_by_copy_methods_refuse_by_reference_data():
    array = triangle(C | VA | REF)
    with pytest.raises(IllegalStateException, match="BY_REFERENCE"):
        array.setVertexAttr(0, 0, [1, 2, 3])
    with pytest.raises(IllegalStateException, match="BY_REFERENCE"):
        array.getVertexAttrs(0, 0)


def test_by_reference_float_arrays_are_kept_not_copied():
    array = triangle(C | VA | REF)
    colors = np.arange(9, dtype=np.float32)
    array.setVertexAttrRefFloat(0, colors)
    assert array.getVertexAttrRefFloat(0) is colors
    assert array.getVertexAttrRefFloat(1) is None
    with pytest.raises(IndexError):  # 3 * 3 values needed
        array.setVertexAttrRefFloat(0, np.zeros(8, np.float32))
    with pytest.raises(IndexError, match="vertexAttrNum"):
        array.setVertexAttrRefFloat(2, colors)
    with pytest.raises(IllegalStateException, match="USE_NIO_BUFFER"):
        array.setVertexAttrRefBuffer(0, J3DBuffer(colors))
    with pytest.raises(IllegalStateException, match="BY_REFERENCE"):
        triangle().setVertexAttrRefFloat(0, colors)


def test_a_null_reference_makes_the_geometry_null_as_in_java3d():
    array = triangle(C | VA | REF, sizes=(1,))
    array.setCoordRefFloat(np.zeros(9, np.float32))
    assert len(array.render_arrays()["primitives"]) == 0  # the attribute has no reference yet
    array.setVertexAttrRefFloat(0, [1.0, 2.0, 3.0])
    drawn = array.render_arrays()
    assert len(drawn["primitives"]) == 1
    np.testing.assert_array_equal(drawn["arrays"]["vertex_attrs"][0], [[1], [2], [3]])


def test_j3d_buffers_of_floats_only():
    array = triangle(C | VA | REF | NIO, sizes=(2,))
    buffer = J3DBuffer(np.arange(6, dtype=np.float32))
    array.setVertexAttrRefBuffer(0, buffer)
    assert array.getVertexAttrRefBuffer(0) is buffer
    with pytest.raises(IllegalArgumentException, match="floats"):
        array.setVertexAttrRefBuffer(0, J3DBuffer(np.zeros(6, np.uint8)))
    with pytest.raises(IllegalStateException, match="USE_NIO_BUFFER"):
        array.setVertexAttrRefFloat(0, np.zeros(6, np.float32))


def test_initial_vertex_attr_index_by_reference():
    array = TriangleArray(6, C | VA | REF, 0, None, 1, [1])
    array.setValidVertexCount(3)
    array.setCoordRefFloat(np.zeros(18, np.float32))
    array.setVertexAttrRefFloat(0, np.array([9, 9, 1, 2, 3], np.float32))
    array.setInitialVertexAttrIndex(0, 2)
    assert array.getInitialVertexAttrIndex(0) == 2
    np.testing.assert_array_equal(array.render_arrays()["arrays"]["vertex_attrs"][0].ravel(), [1, 2, 3])
    with pytest.raises(IndexError):  # the referenced array holds 5 attributes, 3 + 3 needed
        array.setInitialVertexAttrIndex(0, 3)
    with pytest.raises(IllegalArgumentException):
        array.setInitialVertexAttrIndex(0, 4)  # initial + validVertexCount > vertexCount
    with pytest.raises(IllegalArgumentException):
        array.setInitialVertexAttrIndex(0, -1)
    with pytest.raises(IndexError, match="vertexAttrNum"):
        array.setInitialVertexAttrIndex(1, 0)
    with pytest.raises(IllegalStateException, match="BY_REFERENCE"):
        triangle().setInitialVertexAttrIndex(0, 0)


def test_update_data_bumps_the_revision_for_by_reference_attributes():
    array = triangle(C | VA | REF, sizes=(1,))
    weights = np.zeros(3, np.float32)
    array.setCoordRefFloat(np.zeros(9, np.float32))
    array.setVertexAttrRefFloat(0, weights)
    before = array.revision

    def change(geometry):
        weights[:] = (1, 2, 3)

    array.updateData(change)
    assert array.revision > before
    np.testing.assert_array_equal(array.render_arrays()["arrays"]["vertex_attrs"][0].ravel(), [1, 2, 3])
    weights[0] = np.inf
    with pytest.raises(IllegalArgumentException, match="setVertexAttrRefFloat"):
        array.updateData(lambda geometry: None)


def test_capabilities_when_live(locale):
    array = triangle()
    shape_root = BranchGroup()
    shape_root.addChild(Shape3D(array))
    locale.addBranchGraph(shape_root)
    assert array.getVertexAttrCount() == 2  # no capability needed (Java3D)
    assert array.getCapability(GeometryArray.ALLOW_VERTEX_ATTR_READ)  # a read bit: set by default (Java3D)
    with pytest.raises(CapabilityNotSetException):
        array.setVertexAttr(0, 0, [1, 2, 3])
    with pytest.raises(CapabilityNotSetException):
        array.setVertexAttrs(0, 0, [1, 2, 3])


def test_capabilities_granted_and_cleared(locale):
    array = triangle()
    array.setCapability(GeometryArray.ALLOW_VERTEX_ATTR_WRITE)
    array.clearCapability(GeometryArray.ALLOW_VERTEX_ATTR_READ)
    root = BranchGroup()
    root.addChild(Shape3D(array))
    locale.addBranchGraph(root)
    array.setVertexAttr(0, 0, [1, 2, 3])
    with pytest.raises(CapabilityNotSetException):
        array.getVertexAttr(0, 0)


def test_indexed_vertex_attribute_indices():
    array = IndexedTriangleArray(4, C | VA, 0, None, 1, [1], 6)
    array.setVertexAttrs(0, 0, [10, 20, 30, 40])
    array.setCoordinateIndices(0, [0, 1, 2, 0, 2, 3])
    array.setVertexAttrIndices(0, 0, [3, 2, 1, 0, 1, 2])
    array.setVertexAttrIndex(0, 5, 0)
    assert array.getVertexAttrIndex(0, 5) == 0
    assert array.getVertexAttrIndices(0, 0).tolist() == [3, 2, 1, 0, 1, 0]
    expanded = array.render_arrays()
    values = expanded["arrays"]["vertex_attrs"][0].ravel()
    if expanded["vertex_map"] is not None:
        values = values[expanded["vertex_map"]]
    assert values.tolist() == [40, 30, 20, 10, 20, 10]
    with pytest.raises(IndexError):
        array.setVertexAttrIndex(0, 0, 4)  # past vertexCount
    with pytest.raises(IndexError, match="vertexAttrNum"):
        array.setVertexAttrIndex(1, 0, 0)
    with pytest.raises(NotImplementedError):
        array.setInitialVertexAttrIndex(0, 0)


def test_indexed_with_use_coord_index_only_shares_the_coordinate_indices():
    array = IndexedTriangleArray(4, C | VA | UCIO, 0, None, 1, [2], 3)
    array.setCoordinateIndices(0, [3, 1, 0])
    array.setVertexAttrs(0, 0, [0, 0, 1, 1, 2, 2, 3, 3])
    with pytest.raises(IllegalStateException, match="USE_COORD_INDEX_ONLY"):
        array.setVertexAttrIndex(0, 0, 1)
    drawn = array.render_arrays()
    rows = drawn["arrays"]["vertex_attrs"][0][drawn["vertex_map"]]
    assert rows[:, 0].tolist() == [3, 1, 0]


def test_indexed_capabilities(locale):
    array = IndexedTriangleArray(3, C | VA, 0, None, 1, [1], 3)
    array.clearCapability(IndexedGeometryArray.ALLOW_VERTEX_ATTR_INDEX_READ)
    root = BranchGroup()
    root.addChild(Shape3D(array))
    locale.addBranchGraph(root)
    with pytest.raises(CapabilityNotSetException):
        array.getVertexAttrIndex(0, 0)
    with pytest.raises(CapabilityNotSetException):
        array.setVertexAttrIndices(0, 0, [0, 1, 2])


def test_clone_copies_the_attributes():
    array = triangle()
    array.setVertexAttr(0, 1, [1, 2, 3])
    copy = array.cloneNodeComponent(True)
    assert copy.getVertexAttrSizes() == [3, 1]
    copy.setVertexAttr(0, 1, [7, 7, 7])
    assert array.getVertexAttr(0, 1).tolist() == [1, 2, 3]


def test_render_arrays_carries_the_sizes():
    drawn = triangle(sizes=(4, 2, 1)).render_arrays()
    assert drawn["vertex_attr_sizes"] == (4, 2, 1)
    assert [a.shape for a in drawn["arrays"]["vertex_attrs"]] == [(3, 4), (3, 2), (3, 1)]
    assert all(a.dtype == np.float32 for a in drawn["arrays"]["vertex_attrs"])
