"""GeometryArray family: constructors, data access, by-reference data, renderer arrays (Java3D's GeometryArray)."""

import numpy as np
import pytest

from scenegraph.exceptions import CapabilityNotSetException, IllegalArgumentException, IllegalStateException
from scenegraph.components.geometry_array import (
    GeometryArray,
    GeometryStripArray,
    GeometryUpdater,
    IndexedGeometryArray,
    IndexedGeometryStripArray,
    IndexedLineArray,
    IndexedLineStripArray,
    IndexedPointArray,
    IndexedQuadArray,
    IndexedTriangleArray,
    IndexedTriangleFanArray,
    IndexedTriangleStripArray,
    LineArray,
    LineStripArray,
    PointArray,
    QuadArray,
    TriangleArray,
    TriangleFanArray,
    TriangleStripArray,
)
from scenegraph.core.scene_graph_object import _change_live, _mark_compiled
from scenegraph.math.vecmath import (
    Color3f,
    Color4f,
    Point3d,
    Point3f,
    TexCoord2f,
    TexCoord3f,
    TexCoord4f,
    Vector3f,
)

GA = GeometryArray
C = GA.COORDINATES
BYREF = C | GA.BY_REFERENCE


def tri(fmt=C, n=3, *args):
    return TriangleArray(n, fmt, *args)


# -- constants ---------------------------------------------------------------------
def test_format_and_capability_constants():
    assert (GA.COORDINATES, GA.NORMALS, GA.COLOR_3, GA.COLOR_4) == (0x01, 0x02, 0x04, 0x0C)
    assert (GA.TEXTURE_COORDINATE_2, GA.TEXTURE_COORDINATE_3, GA.TEXTURE_COORDINATE_4) == (0x20, 0x40, 0x400)
    assert (GA.BY_REFERENCE, GA.INTERLEAVED, GA.USE_COORD_INDEX_ONLY, GA.USE_NIO_BUFFER) == (
        0x80,
        0x100,
        0x200,
        0x800,
    )
    assert (GA.VERTEX_ATTRIBUTES, GA.BY_REFERENCE_INDICES) == (0x1000, 0x2000)
    caps = [
        GA.ALLOW_COORDINATE_READ,
        GA.ALLOW_COORDINATE_WRITE,
        GA.ALLOW_COLOR_READ,
        GA.ALLOW_COLOR_WRITE,
        GA.ALLOW_NORMAL_READ,
        GA.ALLOW_NORMAL_WRITE,
        GA.ALLOW_TEXCOORD_READ,
        GA.ALLOW_TEXCOORD_WRITE,
        GA.ALLOW_COUNT_READ,
        GA.ALLOW_FORMAT_READ,
        GA.ALLOW_REF_DATA_WRITE,
        GA.ALLOW_COUNT_WRITE,
        GA.ALLOW_REF_DATA_READ,
        GA.ALLOW_VERTEX_ATTR_READ,
        GA.ALLOW_VERTEX_ATTR_WRITE,
    ]
    assert caps == [0, 1, 2, 3, 4, 5, 6, 7, 8, 17, 19, 20, 21, 22, 23]
    IGA = IndexedGeometryArray
    assert [
        IGA.ALLOW_COORDINATE_INDEX_READ,
        IGA.ALLOW_COORDINATE_INDEX_WRITE,
        IGA.ALLOW_COLOR_INDEX_READ,
        IGA.ALLOW_COLOR_INDEX_WRITE,
        IGA.ALLOW_NORMAL_INDEX_READ,
        IGA.ALLOW_NORMAL_INDEX_WRITE,
        IGA.ALLOW_TEXCOORD_INDEX_READ,
        IGA.ALLOW_TEXCOORD_INDEX_WRITE,
        IGA.ALLOW_VERTEX_ATTR_INDEX_READ,
        IGA.ALLOW_VERTEX_ATTR_INDEX_WRITE,
    ] == [9, 10, 11, 12, 13, 14, 15, 16, 24, 25]


def test_read_bits_set_write_bits_clear_by_default():
    g = IndexedTriangleArray(3, C, 3)
    for bit in (0, 2, 4, 6, 8, 17, 21, 22, 9, 11, 13, 15, 24):
        assert g.get_capability(bit)
    for bit in (1, 3, 5, 7, 19, 20, 23, 10, 12, 14, 16, 25):
        assert not g.get_capability(bit)


def test_equivalence_classes():
    assert PointArray._equivalence == IndexedPointArray._equivalence == "point"
    for cls in (LineArray, LineStripArray, IndexedLineArray, IndexedLineStripArray):
        assert cls._equivalence == "line"
    for cls in (
        TriangleArray,
        QuadArray,
        TriangleStripArray,
        TriangleFanArray,
        IndexedTriangleArray,
        IndexedQuadArray,
        IndexedTriangleStripArray,
        IndexedTriangleFanArray,
    ):
        assert cls._equivalence == "polygon"


# -- constructor rules (Java3D's GeometryArray, GeometryStripArrayRetained) ------------------------------------------------
@pytest.mark.parametrize(
    "args, text",
    [
        ((-3, C), "vertex count < 0"),
        ((3, C, -1, [0]), "texCoordSetCount < 0"),
        ((3, GA.NORMALS), "COORDINATES"),
        ((3, C | GA.INTERLEAVED), "INTERLEAVED"),
        ((3, BYREF | GA.INTERLEAVED | GA.VERTEX_ATTRIBUTES), "VERTEX_ATTRIBUTES"),
        ((3, C | GA.USE_COORD_INDEX_ONLY), "USE_COORD_INDEX_ONLY"),
        ((3, BYREF | GA.USE_COORD_INDEX_ONLY | GA.BY_REFERENCE_INDICES), "USE_COORD_INDEX_ONLY"),
        ((3, BYREF | GA.BY_REFERENCE_INDICES), "BY_REFERENCE_INDICES"),
        ((3, C | GA.USE_NIO_BUFFER), "USE_NIO_BUFFER"),
        ((3, C | GA.TEXTURE_COORDINATE_2, 1, None), "mapping is not specified"),
        ((3, C | GA.TEXTURE_COORDINATE_2, 0, [0]), "at least one set"),
        ((3, C | GA.TEXTURE_COORDINATE_2, 2, [0, 2]), "invalid texCoord set mapping"),
    ],
)
def test_geometry_array_constructor_rejects(args, text):
    with pytest.raises(IllegalArgumentException, match=text):
        TriangleArray(*args)


@pytest.mark.parametrize(
    "fmt, text",
    [
        (C | GA.BY_REFERENCE_INDICES | GA.USE_COORD_INDEX_ONLY, "needs the BY_REFERENCE bit"),
        (BYREF | GA.BY_REFERENCE_INDICES, "needs the USE_COORD_INDEX_ONLY bit"),
    ],
)
def test_indexed_constructor_by_reference_indices_rules(fmt, text):
    with pytest.raises(IllegalArgumentException, match=text):
        IndexedTriangleArray(3, fmt, 3)


@pytest.mark.parametrize(
    "fmt",
    [
        C,
        C | GA.NORMALS | GA.COLOR_4 | GA.TEXTURE_COORDINATE_3,
        BYREF | GA.INTERLEAVED,
        BYREF | GA.USE_NIO_BUFFER,
        BYREF | GA.INTERLEAVED | GA.USE_NIO_BUFFER,
        C | GA.VERTEX_ATTRIBUTES,
    ],
)
def test_geometry_array_constructor_accepts(fmt):
    assert TriangleArray(6, fmt).get_vertex_format() == fmt


def test_indexed_constructor_accepts_coord_index_only_and_reference_indices():
    assert (
        IndexedTriangleArray(3, C | GA.USE_COORD_INDEX_ONLY, 3).get_vertex_format() & GA.USE_COORD_INDEX_ONLY
    )
    fmt = BYREF | GA.USE_COORD_INDEX_ONLY | GA.BY_REFERENCE_INDICES
    assert IndexedTriangleArray(3, fmt, 3).get_vertex_format() == fmt


def test_tex_coord_set_map_may_hold_negative_entries_and_reuse_sets():
    g = TriangleArray(3, C | GA.TEXTURE_COORDINATE_2, 2, [1, -1, 0, 1])
    assert g.get_tex_coord_set_count() == 2
    assert g.get_tex_coord_set_map() == [1, -1, 0, 1]
    assert g.getTexCoordSetMapLength() == 4
    out = [9] * 5
    assert g.get_tex_coord_set_map(out) is out and out == [1, -1, 0, 1, 9]


def test_tex_coord_set_defaults():
    g = TriangleArray(3, C | GA.TEXTURE_COORDINATE_2)
    assert (g.get_tex_coord_set_count(), g.get_tex_coord_set_map()) == (1, [0])
    g = TriangleArray(3, C)
    assert (g.get_tex_coord_set_count(), g.get_tex_coord_set_map(), g.get_tex_coord_set_map_length()) == (
        0,
        [],
        0,
    )
    # The 4-argument form without texture bits: the count is kept but unused (as in Java).
    g = TriangleArray(3, C, 2, [0, 1])
    assert g.get_tex_coord_set_count() == 2 and g.texture_coordinates == []


def test_abstract_classes_cannot_be_instantiated():
    for cls, args in [
        (GeometryArray, (3, C)),
        (GeometryStripArray, (3, C, [3])),
        (IndexedGeometryArray, (3, C, 3)),
        (IndexedGeometryStripArray, (3, C, 3, [3])),
    ]:
        with pytest.raises(TypeError, match="abstract"):
            cls(*args)


def test_constructor_argument_types_and_arity():
    with pytest.raises(TypeError):
        TriangleArray(3.0, C)
    with pytest.raises(TypeError):
        TriangleArray(3, C, 1)
    with pytest.raises(TypeError):
        TriangleStripArray(3, C)
    g = TriangleStripArray(3, C, strip_vertex_counts=[3])
    assert g.get_strip_vertex_counts() == [3]
    g = IndexedTriangleArray(
        3, C | GA.TEXTURE_COORDINATE_2, tex_coord_set_count=2, tex_coord_set_map=[0, 1], index_count=6
    )
    assert (g.get_tex_coord_set_count(), g.get_index_count()) == (2, 6)


BAD_COUNTS = [
    (PointArray, (0, C)),
    (LineArray, (1, C)),
    (LineArray, (3, C)),
    (TriangleArray, (2, C)),
    (TriangleArray, (4, C)),
    (QuadArray, (3, C)),
    (QuadArray, (6, C)),
    (LineStripArray, (1, C, [1])),
    (LineStripArray, (4, C, [1, 3])),
    (LineStripArray, (4, C, [2, 3])),
    (TriangleStripArray, (2, C, [2])),
    (TriangleStripArray, (5, C, [2, 3])),
    (TriangleStripArray, (4, C, [5])),
    (TriangleFanArray, (4, C, [4, 2])),
    (TriangleFanArray, (3, C, [])),
    (IndexedPointArray, (0, C, 1)),
    (IndexedPointArray, (1, C, 0)),
    (IndexedLineArray, (1, C, 3)),
    (IndexedLineArray, (0, C, 2)),
    (IndexedTriangleArray, (1, C, 4)),
    (IndexedTriangleArray, (1, C, -3)),
    (IndexedQuadArray, (1, C, 6)),
    (IndexedQuadArray, (1, C, 2)),
    (IndexedLineStripArray, (1, C, 1, [1])),
    (IndexedLineStripArray, (1, C, 4, [1, 3])),
    (IndexedLineStripArray, (1, C, 4, [3, 3])),
    (IndexedTriangleStripArray, (1, C, 2, [2])),
    (IndexedTriangleStripArray, (0, C, 3, [3])),
    (IndexedTriangleFanArray, (1, C, 5, [3, 2])),
]


@pytest.mark.parametrize("cls, args", BAD_COUNTS)
def test_per_class_count_rules_reject(cls, args):
    with pytest.raises(IllegalArgumentException):
        cls(*args)


GOOD_COUNTS = [
    (PointArray, (1, C)),
    (LineArray, (2, C)),
    (LineArray, (6, C)),
    (TriangleArray, (3, C)),
    (TriangleArray, (9, C)),
    (QuadArray, (4, C)),
    (QuadArray, (8, C)),
    (LineStripArray, (2, C, [2])),
    (LineStripArray, (9, C, [2, 3, 4])),
    (TriangleStripArray, (3, C, [3])),
    (TriangleStripArray, (10, C, [3, 4])),
    (TriangleFanArray, (6, C, [3, 3])),
    (IndexedPointArray, (1, C, 1)),
    (IndexedLineArray, (1, C, 2)),
    (IndexedTriangleArray, (1, C, 3)),
    (IndexedQuadArray, (1, C, 8)),
    (IndexedLineStripArray, (1, C, 5, [2, 3])),
    (IndexedTriangleStripArray, (1, C, 7, [3, 4])),
    (IndexedTriangleFanArray, (1, C, 3, [3])),
]


@pytest.mark.parametrize("cls, args", GOOD_COUNTS)
def test_per_class_count_rules_accept(cls, args):
    g = cls(*args)
    assert g.get_vertex_count() == args[0]


def test_strip_counts_define_valid_vertex_count():
    g = TriangleStripArray(10, C, [3, 4])
    assert (g.get_num_strips(), g.get_strip_vertex_counts(), g.get_valid_vertex_count()) == (2, [3, 4], 7)
    g.set_strip_vertex_counts([5, 5])
    assert g.get_valid_vertex_count() == 10 and g.num_strips == 2
    out = [0, 0, 0]
    assert g.getStripVertexCounts(out) is out and out == [5, 5, 0]
    with pytest.raises(IllegalArgumentException, match="vertex count"):
        g.set_strip_vertex_counts([5, 6])
    with pytest.raises(NotImplementedError):
        g.set_valid_vertex_count(3)
    g = IndexedTriangleFanArray(4, C, 9, [3, 5])
    assert (g.get_num_strips(), g.get_strip_index_counts(), g.get_valid_index_count()) == (2, [3, 5], 8)
    with pytest.raises(IllegalArgumentException, match="index count"):
        g.set_strip_index_counts([5, 5])
    with pytest.raises(NotImplementedError):
        g.set_valid_index_count(3)


# -- defaults ---------------------------------------------------------------------
def test_defaults_zero_filled():
    fmt = C | GA.NORMALS | GA.COLOR_4 | GA.TEXTURE_COORDINATE_3
    g = TriangleArray(3, fmt, 2, [0, 1])
    assert g.get_valid_vertex_count() == 3 and g.get_initial_vertex_index() == 0
    assert g.get_coordinates(0).dtype == np.float64 and not g.get_coordinates(0).any()
    assert g.get_colors(0).shape == (3, 4) and g.get_colors(0).dtype == np.float32 and not g.colors.any()
    assert g.get_normals(0).shape == (3, 3) and not g.normals.any()
    assert [t.shape for t in g.texture_coordinates] == [(3, 3), (3, 3)]
    assert (g.get_initial_coord_index(), g.get_initial_color_index(), g.get_initial_normal_index()) == (
        0,
        0,
        0,
    )
    assert g.get_initial_tex_coord_index(1) == 0 and g.get_vertex_attr_count() == 0
    assert g.vertex_count == 3 and g.vertex_format == fmt and g.tex_coord_set_count == 2
    i = IndexedTriangleArray(4, C | GA.COLOR_3, 6)
    assert (i.get_index_count(), i.get_valid_index_count(), i.get_initial_index_index()) == (6, 6, 0)
    assert list(i.get_coordinate_indices(0)) == [0] * 6 and list(i.get_color_indices(0)) == [0] * 6


# -- coordinates --------------------------------------------------------------------
@pytest.mark.parametrize(
    "value", [Point3f(1, 2, 3), Point3d(1, 2, 3), (1, 2, 3), [1.0, 2.0, 3.0, 99.0], np.array([1, 2, 3.0])]
)
def test_set_coordinate_forms(value):
    g = tri()
    g.set_coordinate(1, value)
    assert g.get_coordinate(1).tolist() == [1, 2, 3]


def test_set_coordinate_separate_floats_and_java_name():
    g = tri()
    g.setCoordinate(2, 4, 5, 6)
    assert g.getCoordinate(2).tolist() == [4, 5, 6]


def test_point3d_precision_survives():
    g = tri()
    g.set_coordinate(0, Point3d(0.1, 1e-12, 1 / 3))
    assert g.get_coordinate(0).tolist() == [0.1, 1e-12, 1 / 3]


@pytest.mark.parametrize(
    "data",
    [
        [1, 2, 3, 4, 5, 6, 7],  # flat float[]: len // 3 coordinates
        [Point3f(1, 2, 3), Point3f(4, 5, 6)],
        [Point3d(1, 2, 3), (4, 5, 6)],
        np.array([[1, 2, 3], [4, 5, 6]], dtype=np.float32),
        np.array([1, 2, 3, 4, 5, 6]),
    ],
)
def test_set_coordinates_forms(data):
    g = TriangleArray(6, C)
    g.set_coordinates(1, data)
    assert g.get_coordinates(0)[:4].tolist() == [[0, 0, 0], [1, 2, 3], [4, 5, 6], [0, 0, 0]]


def test_set_coordinates_source_range():
    g = TriangleArray(3, C)
    g.set_coordinates(0, [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3], 2, 1)
    assert g.get_coordinate(0).tolist() == [2, 2, 2]
    g.set_coordinates(1, [Point3f(7, 7, 7), Point3f(8, 8, 8)], 1, 1)
    assert g.get_coordinate(1).tolist() == [8, 8, 8]
    with pytest.raises(IndexError):
        g.set_coordinates(0, [1, 2, 3], 0, 2)


def test_get_coordinate_fills_out_and_returns_it():
    g = tri()
    g.set_coordinate(0, (1, 2, 3))
    p = Point3f()
    assert g.get_coordinate(0, p) is p and (p.x, p.y, p.z) == (1, 2, 3)
    lst = [0.0] * 4
    assert g.get_coordinate(0, lst) is lst and lst == [1, 2, 3, 0]
    arr = np.zeros(3)
    assert g.get_coordinate(0, arr) is arr and arr.tolist() == [1, 2, 3]


def test_get_coordinates_out_forms_copy_as_many_as_fit():
    g = tri()
    g.set_coordinates(0, [1, 1, 1, 2, 2, 2, 3, 3, 3])
    flat = [0.0] * 4
    assert g.get_coordinates(1, flat) is flat and flat == [2, 2, 2, 0]
    pts = [Point3d(), Point3d(), Point3d(), Point3d()]
    g.get_coordinates(1, pts)
    assert [(p.x, p.y, p.z) for p in pts] == [(2, 2, 2), (3, 3, 3), (0, 0, 0), (0, 0, 0)]
    arr = np.zeros((2, 3))
    g.get_coordinates(0, arr)
    assert arr.tolist() == [[1, 1, 1], [2, 2, 2]]
    copy = g.get_coordinates(2)
    copy[0, 0] = 99
    assert copy.shape == (1, 3) and g.get_coordinate(2)[0] == 3


def test_coordinate_index_out_of_range_names_geometry():
    g = tri()
    g.set_name("tri")
    with pytest.raises(IndexError, match=r"TriangleArray 'tri'.*vertex index 3 out of range 0\.\.2"):
        g.set_coordinate(3, (0, 0, 0))
    with pytest.raises(IndexError):
        g.set_coordinate(-1, (0, 0, 0))
    with pytest.raises(IndexError, match="indices 2..3"):
        g.set_coordinates(2, [0] * 6)
    with pytest.raises(IndexError):
        g.get_coordinate(3)
    with pytest.raises(IndexError):
        g.set_coordinate(0, (1, 2))


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_coordinates_rejected(bad):
    g = tri()
    with pytest.raises(ValueError, match="not finite"):
        g.set_coordinate(0, (0, bad, 0))
    with pytest.raises(IllegalArgumentException):
        g.set_coordinates(0, np.array([[0, 0, 0], [bad, 0, 0]]))
    assert not g.get_coordinates(0).any()


def test_wrong_tuple_kind_for_coordinates():
    with pytest.raises(TypeError):
        tri().set_coordinate(0, TexCoord2f(1, 2))


# -- colors -----------------------------------------------------------------------
def test_colors_3_round_trips():
    g = tri(C | GA.COLOR_3)
    g.set_color(0, Color3f(1, 0.5, 0))
    g.set_color(1, 0, 1, 0)
    g.set_colors(2, [0.25, 0.5, 0.75])
    assert g.get_colors(0).tolist() == [[1, 0.5, 0], [0, 1, 0], [0.25, 0.5, 0.75]]
    c = Color3f()
    assert g.get_color(0, c) is c and (c.x, c.y, c.z) == (1, 0.5, 0)
    g.set_colors(0, [Color3f(0, 0, 1), Color3f(1, 1, 1)])
    assert g.get_color(1).tolist() == [1, 1, 1] and g.get_color(1).dtype == np.float32


def test_colors_4_round_trips():
    g = tri(C | GA.COLOR_4)
    g.set_color(0, Color4f(1, 0, 0, 0.5))
    g.set_colors(1, np.array([[0, 1, 0, 1], [0, 0, 1, 0.25]]))
    assert g.get_colors(0).tolist() == [[1, 0, 0, 0.5], [0, 1, 0, 1], [0, 0, 1, 0.25]]
    outs = [Color4f(), Color4f()]
    g.get_colors(1, outs)
    assert (outs[1].z, outs[1].w) == (1, 0.25)


def test_byte_colors_scale_by_255():
    g = tri(C | GA.COLOR_3)
    g.set_colors(0, bytes([255, 0, 51, 0, 255, 0]))
    g.set_colors(2, np.array([-1, 0, 0], dtype=np.int8))  # Java signed bytes: -1 is 255
    assert np.allclose(g.get_colors(0), [[1, 0, 0.2], [0, 1, 0], [1, 0, 0]])


def test_color3f_on_color4_and_color4f_on_color3_are_illegal_state():
    g4, g3 = tri(C | GA.COLOR_4), tri(C | GA.COLOR_3)
    with pytest.raises(IllegalStateException, match="COLOR_3"):
        g4.set_color(0, Color3f(1, 0, 0))
    with pytest.raises(IllegalStateException, match="COLOR_3"):
        g4.set_colors(0, [Color3f(1, 0, 0)])
    with pytest.raises(IllegalStateException, match="COLOR_3"):
        g4.get_color(0, Color3f())
    with pytest.raises(IllegalStateException, match="COLOR_4"):
        g3.set_color(0, Color4f(1, 0, 0, 1))
    with pytest.raises(IllegalStateException, match="COLOR_4"):
        g3.get_colors(0, [Color4f()])
    with pytest.raises(IndexError):  # a 3-float array on COLOR_4: Java's ArrayIndexOutOfBounds
        g4.set_color(0, (1, 0, 0))
    with pytest.raises(IllegalArgumentException):
        g4.set_colors(0, np.zeros((2, 3)))


@pytest.mark.parametrize(
    "call",
    [
        lambda g: g.set_color(0, Color3f()),
        lambda g: g.set_colors(0, [0, 0, 0]),
        lambda g: g.get_color(0),
        lambda g: g.get_colors(0),
        lambda g: g.set_normal(0, Vector3f()),
        lambda g: g.set_normals(0, [0, 0, 1]),
        lambda g: g.get_normal(0),
        lambda g: g.get_normals(0),
        lambda g: g.set_texture_coordinate(0, 0, (0, 0)),
        lambda g: g.get_texture_coordinates(0, 0),
    ],
)
def test_missing_component_is_index_error(call):
    with pytest.raises(IndexError, match="has no"):
        call(tri())


# -- normals and texture coordinates ----------------------------------------------------
def test_normals_round_trip():
    g = tri(C | GA.NORMALS)
    g.set_normal(0, Vector3f(0, 0, 1))
    g.set_normal(1, 0, 1, 0)
    g.set_normals(2, [[1, 0, 0]])
    assert g.get_normals(0).tolist() == [[0, 0, 1], [0, 1, 0], [1, 0, 0]]
    v = Vector3f()
    assert g.get_normal(1, v) is v and v.y == 1


def test_texture_coordinates_sets_and_deprecated_forms():
    g = TriangleArray(3, C | GA.TEXTURE_COORDINATE_2, 2, [0, 1])
    g.set_texture_coordinate(1, 0, TexCoord2f(0.5, 0.25))
    g.set_texture_coordinate(2, (1, 1))  # deprecated (index, texCoord): set 0
    g.set_texture_coordinates(1, 1, [0.1, 0.2, 0.3, 0.4])
    g.set_texture_coordinates(0, [TexCoord2f(7, 8)])  # deprecated (index, texCoords)
    g.setTextureCoordinates(0, 1, [9, 9, 5, 6], 1, 1)  # (set, index, data, start, length)
    assert g.get_texture_coordinates(0, 0).tolist() == [[7, 8], [5, 6], [1, 1]]
    assert np.allclose(g.get_texture_coordinates(1, 0), [[0.5, 0.25], [0.1, 0.2], [0.3, 0.4]])
    t = TexCoord2f()
    assert g.get_texture_coordinate(1, 0, t) is t and (t.x, t.y) == (0.5, 0.25)
    assert g.get_texture_coordinate(2).tolist() == [1, 1]  # deprecated (index)
    assert g.get_texture_coordinate(0, [0.0, 0.0]) == [7, 8]  # deprecated (index, out)
    with pytest.raises(IndexError, match="texCoordSet 2"):
        g.set_texture_coordinate(2, 0, (0, 0))


@pytest.mark.parametrize(
    "fmt, good, bad, word",
    [
        (GA.TEXTURE_COORDINATE_2, TexCoord2f(1, 2), TexCoord3f(1, 2, 3), "TEXTURE_COORDINATE_3"),
        (GA.TEXTURE_COORDINATE_3, TexCoord3f(1, 2, 3), TexCoord2f(1, 2), "TEXTURE_COORDINATE_2"),
        (GA.TEXTURE_COORDINATE_4, TexCoord4f(1, 2, 3, 4), TexCoord3f(1, 2, 3), "TEXTURE_COORDINATE_3"),
    ],
)
def test_texcoord_tuple_must_match_format(fmt, good, bad, word):
    g = tri(C | fmt)
    g.set_texture_coordinate(0, 1, good)
    assert g.get_texture_coordinate(0, 1).tolist() == list(good)
    with pytest.raises(IllegalStateException, match=word):
        g.set_texture_coordinate(0, 1, bad)
    with pytest.raises(IllegalStateException, match=word):
        g.get_texture_coordinates(0, 0, [type(bad)()])


BY_COPY_CALLS = [
    lambda g: g.set_coordinate(0, (0, 0, 0)),
    lambda g: g.set_coordinates(0, [0, 0, 0]),
    lambda g: g.get_coordinate(0),
    lambda g: g.get_coordinates(0),
    lambda g: g.set_color(0, Color3f()),
    lambda g: g.get_colors(0),
    lambda g: g.set_normal(0, (0, 0, 1)),
    lambda g: g.get_normal(0),
    lambda g: g.set_texture_coordinate(0, 0, (0, 0)),
    lambda g: g.get_texture_coordinates(0, 0),
]


@pytest.mark.parametrize("call", BY_COPY_CALLS)
def test_by_copy_access_in_by_reference_mode_is_illegal_state(call):
    g = tri(BYREF | GA.COLOR_3 | GA.NORMALS | GA.TEXTURE_COORDINATE_2)
    with pytest.raises(IllegalStateException, match="cannot directly access data in BY_REFERENCE mode"):
        call(g)


# -- counts and initial indices ----------------------------------------------------------
def test_valid_vertex_count_and_initial_vertex_index_rules():
    g = TriangleArray(6, C)
    g.set_valid_vertex_count(3)
    g.set_initial_vertex_index(3)
    assert (g.valid_vertex_count, g.initial_vertex_index) == (3, 3)
    with pytest.raises(IllegalArgumentException, match="> vertex count"):
        g.set_valid_vertex_count(4)
    with pytest.raises(IllegalArgumentException, match="> vertex count"):
        g.set_initial_vertex_index(4)
    with pytest.raises(IllegalArgumentException, match=">= 0"):
        g.set_valid_vertex_count(-1)
    with pytest.raises(IllegalArgumentException, match="< 0"):
        g.set_initial_vertex_index(-1)
    g.valid_vertex_count = 0
    assert g.get_valid_vertex_count() == 0


def test_initial_component_indices_need_by_reference():
    g = TriangleArray(3, C | GA.COLOR_3)
    for call in (
        lambda: g.set_initial_coord_index(0),
        lambda: g.set_initial_color_index(0),
        lambda: g.set_initial_normal_index(0),
    ):
        with pytest.raises(IllegalStateException, match="must be in BY_REFERENCE mode"):
            call()
    r = TriangleArray(6, BYREF | GA.COLOR_3 | GA.TEXTURE_COORDINATE_2)
    with pytest.raises(IllegalStateException, match="must not be in BY_REFERENCE mode"):
        r.set_initial_vertex_index(0)
    r.set_valid_vertex_count(3)
    r.set_initial_coord_index(3)
    r.set_initial_color_index(2)
    r.set_initial_tex_coord_index(0, 1)
    assert (r.get_initial_coord_index(), r.get_initial_color_index(), r.get_initial_tex_coord_index(0)) == (
        3,
        2,
        1,
    )
    with pytest.raises(IllegalArgumentException, match="initial coordinate index 4"):
        r.set_initial_coord_index(4)
    with pytest.raises(IllegalArgumentException, match="initial coordinate index 3"):
        r.set_valid_vertex_count(4)
    with pytest.raises(IndexError, match="has no normals"):
        r.set_initial_normal_index(0)
    i = TriangleArray(3, BYREF | GA.INTERLEAVED)
    i.set_initial_vertex_index(0)
    with pytest.raises(IllegalStateException, match="INTERLEAVED"):
        i.set_initial_coord_index(0)


# -- by reference ---------------------------------------------------------------------
def test_coord_ref_is_held_by_reference_without_copy():
    g = TriangleArray(3, BYREF)
    data = np.zeros(9, dtype=np.float32)
    g.set_coord_ref_float(data)
    assert g.get_coord_ref_float() is data
    assert g._ref_rows("coord", 0).base is data  # a view: no copy
    data[:3] = (1, 2, 3)
    assert g._expanded()["coords"][0].tolist() == [1, 2, 3]
    assert g.getCoordRefFloat() is data and g.coordinates.tolist()[0] == [1, 2, 3]


def test_ref_lists_are_kept_and_read_when_expanded():
    g = TriangleArray(3, BYREF)
    data = [0.0] * 9
    g.setCoordRefDouble(data)
    assert g.get_coord_ref_double() is data and g.get_coord_ref_float() is None
    data[8] = 5.0
    assert g._expanded()["coords"][2].tolist() == [0, 0, 5]


def test_ref_rules():
    g = TriangleArray(3, BYREF | GA.COLOR_4)
    with pytest.raises(IndexError, match="too small"):
        g.set_coord_ref_float(np.zeros(8, np.float32))
    g.set_coord_ref_float(np.zeros(9, np.float32))
    with pytest.raises(IllegalArgumentException, match="already non-null"):
        g.set_coord_ref_double(np.zeros(9))
    g.set_coord_ref_float(None)
    g.set_coord_ref_double(np.zeros(9))
    with pytest.raises(IndexError, match="too small"):
        g.set_color_ref_float(np.zeros(9, np.float32))  # COLOR_4 needs 12
    with pytest.raises(IllegalStateException, match="NORMALS"):
        g.set_normal_ref_float(np.zeros(9, np.float32))
    with pytest.raises(IndexError, match="has no texture"):
        g.set_tex_coord_ref_float(0, np.zeros(6, np.float32))
    with pytest.raises(ValueError, match="finite"):
        g.set_coord_ref_double([0.0] * 8 + [float("nan")])
    with pytest.raises(IllegalStateException, match="must be in BY_REFERENCE mode"):
        tri().set_coord_ref_float(np.zeros(9, np.float32))
    with pytest.raises(IllegalStateException, match="must be in BY_REFERENCE mode"):
        tri().get_coord_ref_float()
    with pytest.raises(IllegalStateException, match="USE_NIO_BUFFER"):
        TriangleArray(3, BYREF | GA.USE_NIO_BUFFER).set_coord_ref_float(None)
    with pytest.raises(IllegalStateException, match="INTERLEAVED"):
        TriangleArray(3, BYREF | GA.INTERLEAVED).get_coord_ref_float()
    with pytest.raises(IllegalStateException, match="COLOR"):
        TriangleArray(3, BYREF).set_color_ref_float([0.0] * 9)


def test_ref_all_components_expand_with_initial_indices():
    g = PointArray(4, BYREF | GA.COLOR_3 | GA.NORMALS | GA.TEXTURE_COORDINATE_2, 2, [0, 1])
    g.set_valid_vertex_count(3)
    g.set_initial_coord_index(1)
    g.set_coord_ref_float(np.arange(12, dtype=np.float32))
    g.set_color_ref_byte(bytes([255] * 9))
    g.set_normal_ref_float(np.tile(np.float32([0, 0, 1]), 3))
    g.set_tex_coord_ref_float(0, np.arange(6, dtype=np.float32))
    g.set_tex_coord_ref_float(1, [1.0] * 6)
    ex = g._expanded()
    assert ex["coords"].tolist() == [[3, 4, 5], [6, 7, 8], [9, 10, 11]] and ex["coords"].dtype == np.float64
    assert ex["colors"].tolist() == [[1, 1, 1]] * 3 and ex["colors"].dtype == np.float32
    assert ex["normals"].tolist() == [[0, 0, 1]] * 3
    assert (
        ex["texcoords"][0].tolist() == [[0, 1], [2, 3], [4, 5]]
        and ex["texcoords"][1].tolist() == [[1, 1]] * 3
    )
    assert g.get_color_ref_byte() == bytes([255] * 9) and g.get_tex_coord_ref_float(1) == [1.0] * 6
    assert g._points().tolist() == [0, 1, 2]


def test_null_reference_geometry_draws_nothing():
    g = TriangleArray(3, BYREF | GA.COLOR_3)
    assert g._draw_count() == 0 and g._triangles().shape == (0, 3) and g._compute_bounds() is None
    g.set_coord_ref_float(np.zeros(9, np.float32))
    ex = g._expanded()  # colors enabled but not referenced: Java treats the whole array as null
    assert ex["coords"].shape == (0, 3) and ex["colors"].shape == (0, 3)
    assert g._compute_bounds() is not None  # the coordinates still bound it
    g.set_color_ref_float(np.zeros(9, np.float32))
    assert g._triangles().tolist() == [[0, 1, 2]]


class _Updater(GeometryUpdater):
    def updateData(self, geometry):  # Java spelling: reached through update_data
        geometry.get_coord_ref_float()[:] = 2.0


def test_update_data_bumps_revision_and_invalidates_bounds():
    g = TriangleArray(3, BYREF)
    data = np.zeros(9, np.float32)
    g.set_coord_ref_float(data)
    assert g._bounding_box().get_upper().x == 0
    rev = g.revision
    g.update_data(_Updater())
    assert g.revision == rev + 1 and g._bounding_box().get_upper().x == 2
    g.updateData(lambda geom: geom.get_coord_ref_float().fill(3.0))
    assert g.revision == rev + 2 and g._bounding_box().get_lower().x == 3

    class Snake:
        def update_data(self, geometry):
            geometry.set_coord_ref_float(np.ones(9, np.float32))

    g.update_data(Snake())
    assert g.revision == rev + 3 and g._bounding_box().get_upper().x == 1
    with pytest.raises(TypeError):
        g.update_data(42)


def test_update_data_in_by_copy_mode_batches_changes():
    g = tri()
    rev = g.revision
    g.update_data(lambda geom: (geom.set_coordinate(0, (1, 1, 1)), geom.set_coordinate(1, (2, 2, 2))))
    assert g.revision == rev + 1 and g.get_coordinate(1).tolist() == [2, 2, 2]
    g.set_coordinate(2, (5, 5, 5))
    assert g.revision == rev + 2


def test_update_data_capability_when_live():
    g = TriangleArray(3, BYREF)
    g.set_coord_ref_float(np.zeros(9, np.float32))
    _change_live(g, +1)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_REF_DATA_WRITE"):
        g.update_data(lambda geom: None)
    c = tri()
    _change_live(c, +1)
    c.update_data(lambda geom: None)  # by-copy: no capability needed


# -- bounds ---------------------------------------------------------------------------
def test_bounds_cover_valid_vertices_only():
    g = TriangleArray(6, C)
    g.set_coordinates(0, [[-1, 0, 0], [0, 2, 0], [0, 0, 3], [10, 10, 10], [0, 0, 0], [0, 0, 0]])
    assert g._bounding_box().get_upper().x == 10
    g.set_valid_vertex_count(3)
    b = g._bounding_box()
    assert (b.get_lower().x, b.get_upper().x, b.get_upper().y, b.get_upper().z) == (-1, 0, 2, 3)
    g.set_initial_vertex_index(3)
    b = g._bounding_box()
    assert (b.get_upper().x, b.get_lower().x) == (10, 0)
    g.set_valid_vertex_count(0)
    assert g._bounding_box() is None


def test_bounds_recomputed_after_set_and_indexed_bounds_use_indices():
    g = tri()
    assert g._bounding_box().get_upper().x == 0
    g.set_coordinate(0, (4, 0, 0))
    assert g._bounding_box().get_upper().x == 4
    i = IndexedTriangleArray(4, C, 3)
    i.set_coordinates(0, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [50, 50, 50]])
    i.set_coordinate_indices(0, [0, 1, 2])
    assert i._bounding_box().get_upper().x == 1
    i.set_coordinate_index(0, 3)
    assert i._bounding_box().get_upper().x == 50


# -- renderer arrays ---------------------------------------------------------------------
def test_point_line_triangle_quad_primitives():
    assert PointArray(3, C)._points().tolist() == [0, 1, 2]
    assert LineArray(4, C)._segments().tolist() == [[0, 1], [2, 3]]
    assert TriangleArray(6, C)._triangles().tolist() == [[0, 1, 2], [3, 4, 5]]
    assert QuadArray(8, C)._triangles().tolist() == [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]
    t = TriangleArray(9, C)
    t.set_valid_vertex_count(4)  # a partial triangle is dropped
    assert t._triangles().tolist() == [[0, 1, 2]] and t._triangles().dtype == np.int64


def test_strip_and_fan_primitives_keep_winding():
    s = TriangleStripArray(9, C, [5, 4])
    assert s._triangles().tolist() == [[0, 1, 2], [2, 1, 3], [2, 3, 4], [5, 6, 7], [7, 6, 8]]
    f = TriangleFanArray(9, C, [5, 4])
    assert f._triangles().tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4], [5, 6, 7], [5, 7, 8]]
    ls = LineStripArray(5, C, [3, 2])
    assert ls._segments().tolist() == [[0, 1], [1, 2], [3, 4]]


def test_strip_winding_is_counter_clockwise_for_a_ccw_strip():
    s = TriangleStripArray(4, C, [4])
    s.set_coordinates(0, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    pts = s._expanded()["coords"]
    for a, b, c in s._triangles():
        assert np.cross(pts[b] - pts[a], pts[c] - pts[a])[2] > 0


def test_strips_follow_initial_vertex_index():
    s = TriangleStripArray(6, C, [3])
    s.set_initial_vertex_index(3)
    s.set_coordinates(3, [[1, 0, 0], [2, 0, 0], [3, 0, 0]])
    assert s._expanded()["coords"][:, 0].tolist() == [1, 2, 3] and s._triangles().tolist() == [[0, 1, 2]]


def test_expanded_by_copy_with_valid_range():
    g = PointArray(4, C | GA.COLOR_4 | GA.NORMALS | GA.TEXTURE_COORDINATE_2)
    g.set_coordinates(0, np.arange(12.0))
    g.set_colors(0, np.arange(16.0) / 16)
    g.set_valid_vertex_count(2)
    g.set_initial_vertex_index(1)
    ex = g._expanded()
    assert ex["coords"].tolist() == [[3, 4, 5], [6, 7, 8]]
    assert ex["colors"].shape == (2, 4) and ex["colors"][0, 0] == 0.25
    assert ex["normals"].shape == (2, 3) and len(ex["texcoords"]) == 1 and ex["texcoords"][0].shape == (2, 2)
    assert g._points().tolist() == [0, 1]
    ex["coords"][0, 0] = 99  # a copy
    assert g.get_coordinate(1)[0] == 3


def test_degenerate_counts_give_empty_arrays():
    g = TriangleArray(3, C)
    g.set_valid_vertex_count(0)
    assert g._triangles().shape == (0, 3) and g._expanded()["coords"].shape == (0, 3)
    assert PointArray(1, C) and LineArray(2, C)._segments().shape == (1, 2)
    i = IndexedLineStripArray(2, C, 4, [2, 2])
    i.set_strip_index_counts([2])
    assert i._segments().tolist() == [[0, 1]]
    p = IndexedPointArray(2, C, 2)
    p.set_valid_index_count(0)
    assert p._points().shape == (0,)


def test_indexed_expansion_and_primitives():
    g = IndexedQuadArray(4, C | GA.COLOR_3, 4)
    g.set_coordinates(0, [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    g.set_colors(0, [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])
    g.set_coordinate_indices(0, [3, 2, 1, 0])
    g.set_color_indices(0, [0, 0, 1, 1])
    ex = g._expanded()
    assert ex["coords"].tolist() == [[0, 1, 0], [1, 1, 0], [1, 0, 0], [0, 0, 0]]
    assert ex["colors"].tolist() == [[1, 0, 0], [1, 0, 0], [0, 1, 0], [0, 1, 0]]
    assert g._triangles().tolist() == [[0, 1, 2], [0, 2, 3]]


def test_indexed_use_coord_index_only_indexes_every_component():
    g = IndexedTriangleArray(3, C | GA.NORMALS | GA.TEXTURE_COORDINATE_2 | GA.USE_COORD_INDEX_ONLY, 3)
    g.set_coordinates(0, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    g.set_normals(0, [[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    g.set_texture_coordinates(0, 0, [0, 0, 1, 0, 0, 1])
    g.set_coordinate_indices(0, [2, 0, 1])
    ex = g._expanded()
    assert ex["normals"].tolist() == [[0, 0, 1], [1, 0, 0], [0, 1, 0]]
    assert ex["texcoords"][0].tolist() == [[0, 1], [0, 0], [1, 0]]
    for call in (
        lambda: g.set_normal_index(0, 0),
        lambda: g.get_normal_indices(0),
        lambda: g.set_texture_coordinate_index(0, 0, 0),
        lambda: g.get_texture_coordinate_index(0),
    ):
        with pytest.raises(IllegalStateException, match="USE_COORD_INDEX_ONLY"):
            call()


def test_indexed_valid_index_range_and_strips():
    g = IndexedTriangleStripArray(5, C, 8, [4, 3])
    g.set_coordinate_indices(0, [0, 1, 2, 3, 4, 3, 2, 1])
    ex = g._expanded()
    assert len(ex["coords"]) == 7
    assert g._triangles().tolist() == [[0, 1, 2], [2, 1, 3], [4, 5, 6]]
    g.set_initial_index_index(1)
    g.set_strip_index_counts([3])
    assert g._expanded()["coords"].shape == (3, 3) and g._triangles().tolist() == [[0, 1, 2]]
    f = IndexedTriangleFanArray(4, C, 4, [4])
    assert f._triangles().tolist() == [[0, 1, 2], [0, 2, 3]]
    ls = IndexedLineArray(3, C, 4)
    ls.set_coordinate_indices(0, [0, 1, 1, 2])
    ls.set_valid_index_count(2)
    assert ls._segments().tolist() == [[0, 1]] and ls._expanded()["coords"].shape == (2, 3)


def test_indexed_by_reference():
    g = IndexedTriangleArray(3, BYREF | GA.COLOR_3, 3)
    g.set_coordinate_indices(0, [2, 1, 0])
    g.set_color_indices(0, [0, 0, 2])
    with pytest.raises(IndexError):
        g.set_coord_ref_float(np.zeros(6, np.float32))  # index 2 needs 9 values
    coords = np.arange(9, dtype=np.float32)
    g.set_coord_ref_float(coords)
    g.set_color_ref_float(np.eye(3, dtype=np.float32).ravel())
    ex = g._expanded()
    assert ex["coords"].tolist() == [[6, 7, 8], [3, 4, 5], [0, 1, 2]]
    assert ex["colors"].tolist() == [[1, 0, 0], [1, 0, 0], [0, 0, 1]]


def test_indexed_by_reference_indices():
    fmt = BYREF | GA.USE_COORD_INDEX_ONLY | GA.BY_REFERENCE_INDICES
    g = IndexedTriangleArray(4, fmt, 3)
    g.set_coord_ref_float(np.arange(12, dtype=np.float32))
    assert g._draw_count() == 0  # no index array yet: null geometry
    idx = np.array([3, 2, 1], dtype=np.int32)
    g.set_coord_indices_ref(idx)
    assert g.get_coord_indices_ref() is idx
    assert g._expanded()["coords"][:, 0].tolist() == [9, 6, 3]
    idx[0] = 0
    assert g._expanded()["coords"][0, 0] == 0
    with pytest.raises(IllegalStateException, match="BY_REFERENCE_INDICES"):
        g.set_coordinate_index(0, 1)
    with pytest.raises(IllegalStateException, match="BY_REFERENCE_INDICES"):
        g.get_coordinate_indices(0)
    with pytest.raises(IndexError):
        g.set_coord_indices_ref([0, 1])
    with pytest.raises(IndexError):
        g.set_coord_indices_ref([0, 1, 4])
    with pytest.raises(IllegalStateException, match="BY_REFERENCE_INDICES"):
        IndexedTriangleArray(3, C, 3).set_coord_indices_ref([0, 1, 2])


# -- indexed access ------------------------------------------------------------------
def test_index_round_trips_and_forms():
    g = IndexedTriangleArray(4, C | GA.COLOR_3 | GA.NORMALS | GA.TEXTURE_COORDINATE_2, 1, [0], 6)
    g.set_coordinate_index(5, 3)
    g.setCoordinateIndices(0, np.array([1, 2, 3]))
    assert g.get_coordinate_index(5) == 3 and g.get_coordinate_indices(0).tolist() == [1, 2, 3, 0, 0, 3]
    out = [9] * 8
    assert g.get_coordinate_indices(4, out) is out and out == [0, 3, 9, 9, 9, 9, 9, 9]
    g.set_color_index(1, 2)
    g.set_color_indices(2, [3, 3])
    assert g.get_color_index(1) == 2 and g.get_color_indices(0).tolist() == [0, 2, 3, 3, 0, 0]
    g.set_normal_index(0, 1)
    g.set_normal_indices(1, (2,))
    assert g.get_normal_index(0) == 1 and g.get_normal_indices(0)[:2].tolist() == [1, 2]
    g.set_texture_coordinate_index(0, 0, 3)
    g.set_texture_coordinate_index(1, 2)  # deprecated (index, value)
    g.set_texture_coordinate_indices(0, 2, [1, 1])
    g.set_texture_coordinate_indices(4, [2])  # deprecated
    assert g.get_texture_coordinate_index(0, 0) == 3 and g.get_texture_coordinate_index(1) == 2
    assert g.get_texture_coordinate_indices(0, 0).tolist() == [3, 2, 1, 1, 2, 0]
    arr = np.zeros(2, dtype=np.int32)
    assert g.get_texture_coordinate_indices(0, arr) is arr and arr.tolist() == [3, 2]
    assert g.index_count == 6 and g.coordinate_indices.tolist() == [1, 2, 3, 0, 0, 3]


def test_index_errors():
    g = IndexedTriangleArray(4, C, 3)
    g.set_name("it")
    with pytest.raises(
        IndexError, match=r"IndexedTriangleArray 'it'.*index 4 at position 0 is out of range 0\.\.3"
    ):
        g.set_coordinate_index(0, 4)
    with pytest.raises(IndexError, match="out of range"):
        g.set_coordinate_indices(1, [0, -1])
    with pytest.raises(IndexError, match="index position"):
        g.set_coordinate_index(3, 0)
    with pytest.raises(IndexError, match="index position"):
        g.set_coordinate_indices(2, [0, 0])
    with pytest.raises(IndexError):
        g.get_coordinate_index(3)
    with pytest.raises(IndexError, match="has no colors"):
        g.set_color_index(0, 0)
    with pytest.raises(IndexError, match="has no normals"):
        g.get_normal_indices(0)
    with pytest.raises(IndexError, match="has no texture"):
        g.get_texture_coordinate_index(0, 0)
    with pytest.raises(TypeError):
        g.set_coordinate_indices(0, [0.5, 1.0])
    assert g.get_coordinate_indices(0).tolist() == [0, 0, 0]


def test_indexed_count_rules_and_unsupported_methods():
    g = IndexedTriangleArray(3, C, 6)
    g.set_valid_index_count(3)
    g.set_initial_index_index(3)
    assert (g.valid_index_count, g.initial_index_index) == (3, 3)
    with pytest.raises(IllegalArgumentException, match="index count"):
        g.set_valid_index_count(4)
    with pytest.raises(IllegalArgumentException, match="index count"):
        g.set_initial_index_index(4)
    with pytest.raises(IllegalArgumentException):
        g.set_valid_index_count(-1)
    with pytest.raises(IllegalArgumentException):
        g.set_initial_index_index(-1)
    for call in (
        lambda: g.set_valid_vertex_count(1),
        lambda: g.set_initial_vertex_index(0),
        lambda: g.set_initial_coord_index(0),
        lambda: g.set_initial_color_index(0),
        lambda: g.set_initial_normal_index(0),
        lambda: g.set_initial_tex_coord_index(0, 0),
    ):
        with pytest.raises(NotImplementedError, match="UnsupportedOperationException"):
            call()


# -- capabilities when live or compiled (Java3D's SceneGraphObject) ---------------------------------------
WRITES = [
    (lambda g: g.set_coordinate(0, (0, 0, 0)), "ALLOW_COORDINATE_WRITE"),
    (lambda g: g.set_coordinates(0, [0, 0, 0]), "ALLOW_COORDINATE_WRITE"),
    (lambda g: g.set_color(0, Color3f()), "ALLOW_COLOR_WRITE"),
    (lambda g: g.set_normals(0, [0, 0, 1]), "ALLOW_NORMAL_WRITE"),
    (lambda g: g.set_texture_coordinate(0, 0, (0, 0)), "ALLOW_TEXCOORD_WRITE"),
    (lambda g: g.set_valid_index_count(3), "ALLOW_COUNT_WRITE"),
    (lambda g: g.set_initial_index_index(0), "ALLOW_COUNT_WRITE"),
    (lambda g: g.set_coordinate_index(0, 0), "ALLOW_COORDINATE_INDEX_WRITE"),
    (lambda g: g.set_color_indices(0, [0]), "ALLOW_COLOR_INDEX_WRITE"),
    (lambda g: g.set_normal_index(0, 0), "ALLOW_NORMAL_INDEX_WRITE"),
    (lambda g: g.set_texture_coordinate_index(0, 0, 0), "ALLOW_TEXCOORD_INDEX_WRITE"),
]
FULL = C | GA.COLOR_3 | GA.NORMALS | GA.TEXTURE_COORDINATE_2


@pytest.mark.parametrize("make", [lambda g: _change_live(g, +1), _mark_compiled])
@pytest.mark.parametrize("call, cap", WRITES)
def test_writes_need_capabilities_when_live_or_compiled(make, call, cap):
    g = IndexedTriangleArray(3, FULL, 3)
    call(g)  # fine while neither live nor compiled
    make(g)
    with pytest.raises(CapabilityNotSetException, match=cap):
        call(g)
    assert g.get_coordinates(0).shape == (3, 3)  # read bits are set by default


def test_capability_set_before_live_allows_write():
    g = TriangleArray(3, FULL)
    g.set_capability(GA.ALLOW_COORDINATE_WRITE)
    _change_live(g, +1)
    g.set_coordinate(0, (1, 2, 3))
    assert g.get_coordinate(0).tolist() == [1, 2, 3]


@pytest.mark.parametrize(
    "call, bit",
    [
        (lambda g: g.get_vertex_count(), GA.ALLOW_COUNT_READ),
        (lambda g: g.get_vertex_format(), GA.ALLOW_FORMAT_READ),
        (lambda g: g.get_valid_vertex_count(), GA.ALLOW_COUNT_READ),
        (lambda g: g.get_coordinate(0), 0),
        (lambda g: g.get_colors(0), 2),
        (lambda g: g.get_normal(0), 4),
        (lambda g: g.get_texture_coordinates(0, 0), 6),
        (lambda g: g.get_initial_vertex_index(), GA.ALLOW_COUNT_READ),
    ],
)
def test_reads_need_their_bit_when_live(call, bit):
    g = TriangleArray(3, FULL)
    g.clear_capability(bit)
    call(g)
    _change_live(g, +1)
    with pytest.raises(CapabilityNotSetException):
        call(g)


def test_ref_capabilities_when_live():
    g = TriangleArray(3, BYREF)
    data = np.zeros(9, np.float32)
    g.set_coord_ref_float(data)
    g.clear_capability(GA.ALLOW_REF_DATA_READ)
    _change_live(g, +1)
    assert g.get_coord_ref_float() is data  # Java also accepts the 1.2 bit (18, set by default)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_REF_DATA_WRITE"):
        g.set_coord_ref_float(data)
    h = TriangleArray(3, BYREF)
    h.clear_capability(GA.ALLOW_REF_DATA_READ)
    h.clear_capability(18)
    _mark_compiled(h)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_REF_DATA_READ"):
        h.get_coord_ref_float()


def test_strip_count_capabilities():
    g = LineStripArray(4, C, [4])
    _mark_compiled(g)
    assert g.get_num_strips() == 1
    with pytest.raises(CapabilityNotSetException, match="ALLOW_COUNT_WRITE"):
        g.set_strip_vertex_counts([2, 2])


# -- names and properties ---------------------------------------------------------------
def test_java_spellings_exist():
    for name in [
        "setCoordinate",
        "getCoordinates",
        "setColors",
        "getNormal",
        "setTextureCoordinates",
        "setCoordRefFloat",
        "getCoordRefDouble",
        "setColorRefByte",
        "setNormalRefFloat",
        "setTexCoordRefFloat",
        "getTexCoordSetMap",
        "getTexCoordSetCount",
        "updateData",
        "setValidVertexCount",
        "setInitialTexCoordIndex",
        "getInitialColorIndex",
    ]:
        assert callable(getattr(TriangleArray, name)), name
    for name in [
        "setCoordinateIndices",
        "getColorIndex",
        "getTextureCoordinateIndices",
        "setValidIndexCount",
        "getInitialIndexIndex",
        "setCoordIndicesRef",
        "getStripIndexCounts",
        "getNumStrips",
    ]:
        assert callable(getattr(IndexedTriangleStripArray, name)), name


def test_properties():
    g = TriangleArray(3, C | GA.COLOR_3)
    g.coordinates = [[1, 2, 3], [4, 5, 6], [7, 8, 9]]
    g.colors = [Color3f(1, 0, 0)] * 3
    assert g.coordinates[2].tolist() == [7, 8, 9] and g.colors[1].tolist() == [1, 0, 0]
    assert g.normals is None and g.texture_coordinates == []
    s = LineStripArray(4, C, [4])
    s.strip_vertex_counts = [2, 2]
    assert s.num_strips == 2 and s.valid_vertex_count == 4


def test_texcoord_overloads_reject_wrong_argument_counts():
    g = TriangleArray(3, C | GA.TEXTURE_COORDINATE_2)
    i = IndexedTriangleArray(3, C | GA.TEXTURE_COORDINATE_2, 3)
    for call in (
        lambda: g.set_texture_coordinate(0),
        lambda: g.set_texture_coordinates(0, 0, [0, 0], 1),
        lambda: g.get_texture_coordinate(),
        lambda: i.set_texture_coordinate_index(0),
        lambda: i.get_texture_coordinate_index(0, 0, 0),
    ):
        with pytest.raises(TypeError):
            call()


def test_geometry_in_a_live_shape(make_live):
    from scenegraph import Shape3D

    g = TriangleArray(3, BYREF)
    data = np.zeros(9, np.float32)
    g.set_coord_ref_float(data)
    g.set_capability(GA.ALLOW_REF_DATA_WRITE)
    shape = Shape3D(g)
    make_live(shape)
    assert g.is_live()
    with pytest.raises(CapabilityNotSetException):
        g.set_valid_vertex_count(3)

    def move(geometry):
        data[:] = np.arange(9)

    g.update_data(move)
    assert shape.get_bounds().get_upper().x == 6
