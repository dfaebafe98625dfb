"""GeometryInfo, Triangulator, NormalGenerator and Stripifier (Java3D's com.sun.j3d.utils.geometry)."""

import math
import re

import numpy as np
import pytest

from scenegraph import (
    Color3f,
    Color4f,
    GeometryArray,
    GeometryInfo,
    IllegalArgumentException,
    IllegalStateException,
    IndexedQuadArray,
    IndexedTriangleArray,
    IndexedTriangleFanArray,
    IndexedTriangleStripArray,
    NormalGenerator,
    Point3d,
    Point3f,
    PointArray,
    QuadArray,
    Stripifier,
    TexCoord2f,
    TriangleArray,
    TriangleFanArray,
    TriangleStripArray,
    Triangulator,
    Vector3f,
)

GI = GeometryInfo
C, N = GeometryArray.COORDINATES, GeometryArray.NORMALS
C3, T2 = GeometryArray.COLOR_3, GeometryArray.TEXTURE_COORDINATE_2


# -- helpers -------------------------------------------------------------------------------------
def corners(ga):
    """Per triangle corner: (coords, colors, normals, texcoords set 0), shape (m, 3, k)."""
    ex, tri = ga._expanded(), ga._triangles()
    parts = [ex["coords"][tri]]
    for extra in (ex["colors"], ex["normals"], *(ex["texcoords"][:1])):
        if extra is not None:
            parts.append(extra.astype(np.float64)[tri])
    return np.concatenate(parts, axis=2)


def canon(ga, decimals=5):
    """Sorted triangles, each rotated to start at its smallest corner (winding kept)."""
    out = []
    for t in np.round(corners(ga), decimals).tolist():
        k = min(range(3), key=lambda i: t[i])
        out.append(tuple(tuple(t[(k + i) % 3]) for i in range(3)))
    return sorted(out)


def reversed_canon(ga, decimals=5):
    out = []
    for t in np.round(corners(ga), decimals).tolist():
        t = t[::-1]
        k = min(range(3), key=lambda i: t[i])
        out.append(tuple(tuple(t[(k + i) % 3]) for i in range(3)))
    return sorted(out)


def tri_coords(ga):
    ex, tri = ga._expanded(), ga._triangles()
    return ex["coords"][tri]


def area_vectors(tris):
    return 0.5 * np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])


def inside(poly2d, p):
    """Even-odd point in polygon (2D)."""
    x, y, c = p[0], p[1], False
    n = len(poly2d)
    for i in range(n):
        (x1, y1), (x2, y2) = poly2d[i], poly2d[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < (x2 - x1) * (y - y1) / (y2 - y1) + x1:
            c = not c
    return c


def poly_area(poly2d):
    p = np.asarray(poly2d, float)
    return 0.5 * abs(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def polygon_gi(contours, counts=None, z=0.0):
    pts = [(x, y, z) for c in contours for x, y in c]
    gi = GI(GI.POLYGON_ARRAY)
    gi.setCoordinates(np.array(pts, float))
    gi.setStripCounts([len(c) for c in contours])
    if counts is not None:
        gi.setContourCounts(counts)
    return gi


def check_polygon(ga, outer, holes=(), normal=(0, 0, 1)):
    """Triangles cover the polygon exactly, CCW about ``normal``, none in a hole or outside."""
    tris = tri_coords(ga)
    av = area_vectors(tris)
    n = np.asarray(normal, float)
    assert (av @ n > 1e-12).all(), "every triangle counter-clockwise about the normal"
    expected = poly_area(outer) - sum(poly_area(h) for h in holes)
    assert np.isclose((av @ n).sum(), expected)
    for cen in tris.mean(axis=1):
        assert inside(outer, cen[:2])
        assert not any(inside(h, cen[:2]) for h in holes)


def star(n=5, r1=2.0, r2=0.8):
    return [
        ((r1 if k % 2 == 0 else r2) * math.cos(math.pi / 2 + k * math.pi / n),
         (r1 if k % 2 == 0 else r2) * math.sin(math.pi / 2 + k * math.pi / n))
        for k in range(2 * n)
    ]


SQUARE = [(0, 0), (4, 0), (4, 4), (0, 4)]
HOLE = [(1, 1), (1, 3), (3, 3), (3, 1)]  # clockwise
L_SHAPE = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]


def cube_quads():
    """24 vertices, 6 outward-facing counter-clockwise quads of the cube [-1, 1]^3."""
    faces = [
        [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)],
        [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)],
        [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)],
        [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)],
        [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)],
        [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)],
    ]
    return np.array([p for f in faces for p in f], float)


def grid_triangles(n=4):
    """A bumpy n x n grid as a non-indexed triangle list (CCW seen from +z)."""
    pts = []
    h = lambda x, y: 0.1 * math.sin(x) * math.cos(y)
    for i in range(n):
        for j in range(n):
            a, b, c, d = (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
            for tri in ((a, b, c), (a, c, d)):
                pts += [(x, y, h(x, y)) for x, y in tri]
    return np.array(pts, float)


# Sample geometry of every readable class: 2 quads worth of vertices with colors, normals and texcoords.
VERTS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0]], float)
COLS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1]], float)
TEX = VERTS[:, :2] / 2


def make(cls):
    fmt = C | C3 | N | T2
    if cls is TriangleArray:
        order = [0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2]
        ga = TriangleArray(len(order), fmt)
    elif cls is QuadArray:
        order = [0, 1, 2, 3, 1, 4, 5, 2]
        ga = QuadArray(len(order), fmt)
    elif cls is TriangleStripArray:
        order = [3, 0, 2, 1, 2, 1, 5]
        ga = TriangleStripArray(7, fmt, [4, 3])
    elif cls is TriangleFanArray:
        order = [0, 1, 2, 3, 1, 4, 5, 2]
        ga = TriangleFanArray(8, fmt, [4, 4])
    else:
        raise AssertionError(cls)
    ga.set_coordinates(0, VERTS[order])
    ga.set_colors(0, COLS[order])
    ga.set_normals(0, np.tile([0.0, 0.0, 1.0], (len(order), 1)))
    ga.set_texture_coordinates(0, 0, TEX[order])
    return ga


def make_indexed(cls):
    fmt = C | C3 | N | T2
    if cls is IndexedTriangleArray:
        order = [0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2]
        ga = cls(6, fmt, len(order))
    elif cls is IndexedQuadArray:
        order = [0, 1, 2, 3, 1, 4, 5, 2]
        ga = cls(6, fmt, len(order))
    elif cls is IndexedTriangleStripArray:
        order = [3, 0, 2, 1, 2, 1, 5]
        ga = cls(6, fmt, len(order), [4, 3])
    else:
        order = [0, 1, 2, 3, 1, 4, 5, 2]
        ga = cls(6, fmt, len(order), [4, 4])
    ga.set_coordinates(0, VERTS)
    ga.set_colors(0, COLS)
    ga.set_normals(0, np.tile([0.0, 0.0, 1.0], (6, 1)))
    ga.set_texture_coordinates(0, 0, TEX)
    for setter in (ga.set_coordinate_indices, ga.set_color_indices, ga.set_normal_indices):
        setter(0, order)
    ga.set_texture_coordinate_indices(0, 0, order)
    return ga


PLAIN = [TriangleArray, QuadArray, TriangleStripArray, TriangleFanArray]
INDEXED = [IndexedTriangleArray, IndexedQuadArray, IndexedTriangleStripArray, IndexedTriangleFanArray]
PRIM_OF = {
    TriangleArray: GI.TRIANGLE_ARRAY, QuadArray: GI.QUAD_ARRAY,
    TriangleStripArray: GI.TRIANGLE_STRIP_ARRAY, TriangleFanArray: GI.TRIANGLE_FAN_ARRAY,
    IndexedTriangleArray: GI.TRIANGLE_ARRAY, IndexedQuadArray: GI.QUAD_ARRAY,
    IndexedTriangleStripArray: GI.TRIANGLE_STRIP_ARRAY, IndexedTriangleFanArray: GI.TRIANGLE_FAN_ARRAY,
}
PLAIN_OF = dict(zip(INDEXED, PLAIN))


# -- constants, construction ------------------------------------------------------------------------
def test_constants_and_illegal_primitive():
    assert (GI.TRIANGLE_ARRAY, GI.QUAD_ARRAY, GI.TRIANGLE_FAN_ARRAY) == (1, 2, 3)
    assert (GI.TRIANGLE_STRIP_ARRAY, GI.POLYGON_ARRAY) == (4, 5)
    assert GI(GI.QUAD_ARRAY).getPrimitive() == GI.QUAD_ARRAY
    for bad in (0, 6, -1):
        with pytest.raises(IllegalArgumentException, match=re.escape("Illegal primitive.")):
            GI(bad)
    with pytest.raises(TypeError):
        GI("TRIANGLE_ARRAY")


def test_coordinate_input_forms_are_equivalent():
    pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    forms = [
        [Point3f(*p) for p in pts],
        [Point3d(*p) for p in pts],
        [v for p in pts for v in p],
        np.array(pts, np.float32),
        np.array(pts, float).reshape(-1),
    ]
    for f in forms:
        gi = GI(GI.TRIANGLE_ARRAY)
        gi.setCoordinates(f)
        assert np.array_equal(gi.getCoordinates(), np.array(pts, float))
    with pytest.raises(IllegalArgumentException, match="multiple of 3"):
        GI(1).set_coordinates([0.0, 1.0])
    with pytest.raises(IllegalArgumentException, match="not finite"):
        GI(1).set_coordinates([(0, 0, math.nan)])


def test_colors_normals_texcoords_setters():
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setColors([Color3f(1, 0, 0)] * 3)
    assert gi.getNumColorComponents() == 3
    gi.setColors([Color4f(1, 0, 0, 0.5)] * 3)
    assert gi.getNumColorComponents() == 4 and gi.getColors()[0, 3] == np.float32(0.5)
    gi.setColors3(bytes([255, 0, 0] * 3))
    assert gi.getNumColorComponents() == 3 and gi.getColors()[0, 0] == 1.0
    gi.setColors4([0.5] * 8)
    assert gi.getColors().shape == (2, 4)
    with pytest.raises(TypeError, match="setColors3 or setColors4"):
        gi.setColors([1.0, 0.0, 0.0])
    gi.setColors(None)
    assert gi.getNumColorComponents() == 0
    gi.setNormals([Vector3f(0, 0, 1)] * 3)
    assert gi.getNormals().shape == (3, 3)
    # texture coordinates need setTextureCoordinateParams first
    with pytest.raises(IllegalArgumentException, match=re.escape("Invalid texture coordinate set index.")):
        gi.setTextureCoordinates(0, [TexCoord2f(0, 0)] * 3)
    gi.setTextureCoordinateParams(2, 2)
    assert gi.getTexCoordSetCount() == 2 and gi.getNumTexCoordComponents() == 2
    gi.setTextureCoordinates(0, [TexCoord2f(0, 0)] * 3)
    gi.setTextureCoordinates(1, [0.0, 1.0] * 3)
    assert gi.getTextureCoordinates(1).shape == (3, 2)
    with pytest.raises(IllegalArgumentException, match=re.escape("3D texture coordinates not specified.")):
        gi.setTextureCoordinates(0, np.zeros((3, 3)))
    with pytest.raises(IllegalArgumentException, match=re.escape("Length of float array not a multiple")):
        gi.setTextureCoordinates(0, [0.0] * 5)
    with pytest.raises(IllegalArgumentException, match=re.escape("Invalid texture coordinate set index.")):
        gi.setTextureCoordinates(2, [0.0] * 6)
    with pytest.raises(IllegalArgumentException, match="dim must be 2, 3 or 4"):
        gi.setTextureCoordinateParams(1, 5)
    fresh = GI(GI.TRIANGLE_ARRAY)
    fresh.set_texture_coordinate_params(0, 2)
    with pytest.raises(IllegalArgumentException, match=re.escape("Invalid texture coordinate set index.")):
        fresh.setTextureCoordinates(0, [0.0] * 6)
    old = GI(GI.TRIANGLE_ARRAY)
    old.setTextureCoordinates2([0.0, 1.0] * 3)  # deprecated: one 2D set
    assert old.getTexCoordSetCount() == 1 and old.getNumTexCoordComponents() == 2
    old.setTextureCoordinates([Point3f(0, 0, 0)] * 3)  # deprecated Point3f[] form: one 3D set
    assert old.getNumTexCoordComponents() == 3 and old.getTextureCoordinates().shape == (3, 3)


# -- round trips through GeometryArray -----------------------------------------------------------
@pytest.mark.parametrize("cls", PLAIN, ids=lambda c: c.__name__)
def test_geometry_array_round_trip(cls):
    ga = make(cls)
    gi = GI(ga)
    assert gi.getPrimitive() == PRIM_OF[cls]
    out = gi.getGeometryArray()
    assert type(out) is cls
    assert canon(out) == canon(ga)
    assert out.get_vertex_format() == ga.get_vertex_format()
    if cls in (TriangleStripArray, TriangleFanArray):
        assert out.get_strip_vertex_counts() == ga.get_strip_vertex_counts()


@pytest.mark.parametrize("cls", INDEXED, ids=lambda c: c.__name__)
def test_indexed_geometry_array_round_trip(cls):
    ga = make_indexed(cls)
    gi = GI(ga)
    assert gi.getPrimitive() == PRIM_OF[cls]
    assert np.array_equal(gi.getCoordinateIndices(), ga.get_coordinate_indices(0))
    idx = gi.getIndexedGeometryArray()
    assert type(idx) is cls and canon(idx) == canon(ga)
    flat = GI(ga).getGeometryArray()
    assert type(flat) is PLAIN_OF[cls] and canon(flat) == canon(ga)


def test_valid_vertex_range_is_read():
    ga = TriangleArray(9, C)
    ga.set_coordinates(0, np.arange(27, dtype=float).reshape(9, 3))
    ga.set_valid_vertex_count(6)
    gi = GI(ga)
    assert len(gi.getCoordinates()) == 6
    idx = IndexedTriangleArray(9, C, 9)
    idx.set_coordinates(0, np.arange(27, dtype=float).reshape(9, 3))
    idx.set_coordinate_indices(0, list(range(9)))
    idx.set_valid_index_count(6)
    idx.set_initial_index_index(3)
    assert GI(idx).getCoordinateIndices().tolist() == [3, 4, 5, 6, 7, 8]


def test_by_reference_input_is_read():
    ga = TriangleArray(3, C | C3 | GeometryArray.BY_REFERENCE)
    ga.set_coord_ref_float(np.array([0, 0, 0, 1, 0, 0, 0, 1, 0], np.float32))
    ga.set_color_ref_float(np.array([1, 0, 0] * 3, np.float32))
    gi = GI(ga)
    assert gi.getCoordinates().tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    assert canon(gi.getGeometryArray()) == canon(ga)
    empty = GI(TriangleArray(3, C | GeometryArray.BY_REFERENCE))  # no reference set: no data
    with pytest.raises(IllegalArgumentException, match=re.escape("Coordinate data required.")):
        empty.validate()


def test_unsupported_geometry_type():
    with pytest.raises(IllegalArgumentException, match="Unsupported geometry type"):
        GI(PointArray(3, C))


@pytest.mark.parametrize("prim", [1, 2, 3, 4], ids=["triangles", "quads", "fans", "strips"])
def test_each_primitive_built_by_hand(prim):
    cls = {1: TriangleArray, 2: QuadArray, 3: TriangleFanArray, 4: TriangleStripArray}[prim]
    ref = make(cls)
    gi = GI(prim)
    ex = ref._expanded()
    gi.setCoordinates(ex["coords"])
    gi.setColors(ex["colors"])
    gi.setNormals(ex["normals"])
    gi.setTextureCoordinateParams(1, 2)
    gi.setTextureCoordinates(0, ex["texcoords"][0])
    if prim in (GI.TRIANGLE_FAN_ARRAY, GI.TRIANGLE_STRIP_ARRAY):
        gi.setStripCounts(ref.get_strip_vertex_counts())
    assert canon(gi.getGeometryArray()) == canon(ref)
    gi2 = GI(ref)
    gi2.convertToIndexedTriangles()
    assert gi2.getPrimitive() == GI.TRIANGLE_ARRAY and gi2.getStripCounts() is None
    assert canon(gi2.getGeometryArray()) == canon(ref)


def test_by_reference_output():
    gi = GI(make(QuadArray))
    ga = gi.getGeometryArray(True, False, False)
    assert ga.get_vertex_format() & GeometryArray.BY_REFERENCE
    assert canon(ga) == canon(make(QuadArray))
    with pytest.raises(NotImplementedError, match="INTERLEAVED"):
        GI(make(QuadArray)).getGeometryArray(False, True, False)


# -- indexing ----------------------------------------------------------------------------------------
def test_indexify_compact_unindexify():
    ga = make(QuadArray)
    gi = GI(ga)
    assert gi.getCoordinateIndices() is None
    gi.indexify()
    ci = gi.getCoordinateIndices()
    # equal positions share the index of their first occurrence; no data is removed yet
    assert len(gi.getCoordinates()) == 8
    assert ci.tolist() == [0, 1, 2, 3, 1, 5, 6, 2]
    assert len(gi.getColorIndices()) == len(gi.getNormalIndices()) == 8
    assert gi.getNormalIndices().tolist() == [0] * 8
    gi.compact()
    assert len(gi.getCoordinates()) == 6 and len(gi.getNormals()) == 1
    assert gi.getCoordinateIndices().tolist() == [0, 1, 2, 3, 1, 4, 5, 2]
    assert canon(gi.getIndexedGeometryArray()) == canon(ga)
    gi.unindexify()
    assert gi.getCoordinateIndices() is None and len(gi.getCoordinates()) == 8
    assert canon(gi.getGeometryArray()) == canon(ga)


def test_use_coord_index_only():
    ga = make(TriangleArray)
    gi = GI(ga)
    gi.indexify(True)
    assert gi.getUseCoordIndexOnly()
    assert gi.getColorIndices() is None and gi.getNormalIndices() is None
    assert len(gi.getCoordinates()) == len(gi.getColors()) == 6
    idx = gi.getIndexedGeometryArray(False, False, False, True, False)
    assert idx.get_vertex_format() & GeometryArray.USE_COORD_INDEX_ONLY
    assert canon(idx) == canon(ga)
    gi.indexify(False)
    assert not gi.getUseCoordIndexOnly() and np.array_equal(gi.getColorIndices(), gi.getCoordinateIndices())
    gi.recomputeIndices()
    assert canon(gi.getGeometryArray()) == canon(ga)


def test_compact_drops_unreferenced_data():
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates([(9, 9, 9), (0, 0, 0), (1, 0, 0), (0, 1, 0)])
    gi.setCoordinateIndices([1, 2, 3])
    ga = gi.getIndexedGeometryArray(True)
    assert ga.get_vertex_count() == 3 and gi.getCoordinateIndices().tolist() == [0, 1, 2]


# -- reverse ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("cls", PLAIN, ids=lambda c: c.__name__)
def test_reverse_flips_every_triangle(cls):
    ga = make(cls)
    gi = GI(ga)
    gi.reverse()
    assert canon(gi.getGeometryArray()) == reversed_canon(ga)


def test_reverse_even_strip_and_polygon_with_hole():
    ga = TriangleStripArray(6, C, [6])
    ga.set_coordinates(0, [(0, 0, 0), (0, 1, 0), (1, 0, 0), (1, 1, 0), (2, 0, 0), (2, 1, 0)])
    gi = GI(ga)
    gi.reverse()
    assert canon(gi.getGeometryArray()) == reversed_canon(ga)
    gi = polygon_gi([SQUARE, HOLE], [2])
    gi.reverse()
    tris = tri_coords(gi.getGeometryArray())
    av = area_vectors(tris)
    assert (av[:, 2] < 0).all() and np.isclose(-av[:, 2].sum(), 12.0)


# -- triangulation ---------------------------------------------------------------------------------------
def test_triangulate_convex_and_concave():
    pentagon = [(math.cos(a), math.sin(a)) for a in np.linspace(0, 2 * math.pi, 6)[:-1]]
    for outer in (pentagon, L_SHAPE, star(), star(7, 3.0, 1.0)):
        ga = polygon_gi([outer]).getGeometryArray()
        assert type(ga) is TriangleArray
        assert len(tri_coords(ga)) == len(outer) - 2
        check_polygon(ga, outer)


def test_triangulate_square_with_hole_either_winding():
    for hole in (HOLE, HOLE[::-1]):
        gi = polygon_gi([SQUARE, hole], [2])
        ga = gi.getGeometryArray()
        check_polygon(ga, SQUARE, [hole])
        assert gi.getPrimitive() == GI.TRIANGLE_ARRAY and gi.getContourCounts() is None


def test_triangulate_several_holes_and_polygons():
    holes = [
        [(0.5, 0.5), (0.5, 1.5), (1.5, 1.5), (1.5, 0.5)],
        [(2.5, 2.5), (3.5, 2.5), (3.5, 3.5), (2.5, 3.5)],
        [(2.5, 0.5), (3.0, 1.5), (3.5, 0.5)],
    ]
    second = [(10, 0), (12, 0), (12, 1), (11, 1), (11, 2), (10, 2)]
    gi = polygon_gi([SQUARE, *holes, second], [4, 1])
    tris = tri_coords(gi.getGeometryArray())
    first = tris[tris[:, :, 0].max(axis=1) <= 4]
    rest = tris[tris[:, :, 0].min(axis=1) >= 10]
    assert len(first) + len(rest) == len(tris)
    expected = poly_area(SQUARE) - sum(poly_area(h) for h in holes)
    assert np.isclose(area_vectors(first)[:, 2].sum(), expected)
    assert np.isclose(area_vectors(rest)[:, 2].sum(), poly_area(second))
    assert (area_vectors(tris)[:, 2] > 0).all()
    for cen in first.mean(axis=1):
        assert inside(SQUARE, cen) and not any(inside(h, cen) for h in holes)


def test_triangulate_keeps_clockwise_input_clockwise():
    ga = polygon_gi([L_SHAPE[::-1]]).getGeometryArray()
    check_polygon(ga, L_SHAPE, normal=(0, 0, -1))
    ga = polygon_gi([SQUARE[::-1], HOLE], [2]).getGeometryArray()
    check_polygon(ga, SQUARE, [HOLE], normal=(0, 0, -1))


def test_triangulate_tilted_plane_keeps_attributes():
    # star with a hole, rotated into a tilted plane; each vertex colored by its position
    rot = np.array([[1, 0, 0], [0, math.cos(0.7), -math.sin(0.7)], [0, math.sin(0.7), math.cos(0.7)]])
    rot = rot @ np.array([[math.cos(0.3), 0, math.sin(0.3)], [0, 1, 0], [-math.sin(0.3), 0, math.cos(0.3)]])
    hole = [(-0.3, -0.3), (-0.3, 0.3), (0.3, 0.3), (0.3, -0.3)]
    outer = star()
    flat = np.array([(x, y, 0.0) for x, y in outer + hole])
    pts = flat @ rot.T + [5, -2, 1]
    gi = GI(GI.POLYGON_ARRAY)
    gi.setCoordinates(pts)
    gi.setColors((flat + 3) / 6)
    gi.setStripCounts([len(outer), len(hole)])
    gi.setContourCounts([1 + 1])
    ga = gi.getGeometryArray()
    ex, tri = ga._expanded(), ga._triangles()
    back = (ex["coords"] - [5, -2, 1]) @ rot  # undo the rotation
    assert np.allclose(back[:, 2], 0, atol=1e-9)
    assert np.allclose(ex["colors"], (back + 3) / 6, atol=1e-6)  # colors stayed with their vertices
    local = back[tri]
    av = area_vectors(local)
    assert (av[:, 2] > 0).all()
    assert np.isclose(av[:, 2].sum(), poly_area(outer) - poly_area(hole))
    for cen in local.mean(axis=1):
        assert inside(outer, cen[:2]) and not inside(hole, cen[:2])


def test_triangulate_repeated_and_collinear_vertices():
    outer = [(0, 0), (2, 0), (2, 0), (4, 0), (4, 4), (2, 4), (0, 4), (0, 2)]
    ga = polygon_gi([outer]).getGeometryArray()
    check_polygon(ga, [p for i, p in enumerate(outer) if i != 2])


def test_triangulate_random_polygons_with_holes():
    rng = np.random.default_rng(7)
    for _ in range(40):
        n = int(rng.integers(12, 40))
        ang = np.linspace(0, 2 * math.pi, n, endpoint=False) + rng.uniform(0, 0.5 * math.pi / n, n)
        rad = rng.uniform(3, 5, n)
        outer = [(float(r * math.cos(a)), float(r * math.sin(a))) for r, a in zip(rad, ang)]
        holes = []
        for cx, cy in [(-1, -1), (1, -1), (-1, 1), (1, 1)][: int(rng.integers(0, 5))]:
            m = int(rng.integers(3, 8))
            a = np.sort(rng.uniform(0, 2 * math.pi, m))
            r = rng.uniform(0.2, 0.45, m)
            hole = [(float(cx + ri * math.cos(ai)), float(cy + ri * math.sin(ai))) for ri, ai in zip(r, a)]
            holes.append(hole if rng.random() < 0.5 else hole[::-1])
        ga = polygon_gi([outer, *holes], [1 + len(holes)]).getGeometryArray()
        check_polygon(ga, outer, holes)


def test_polygons_to_indexed_triangles():
    gi = polygon_gi([SQUARE, HOLE], [2])
    gi.setColors(np.tile([0.5, 0.5, 0.5], (8, 1)))
    idx = gi.getIndexedGeometryArray(True)
    assert type(idx) is IndexedTriangleArray and idx.get_index_count() == 24
    check_polygon(idx, SQUARE, [HOLE])


def test_triangulator_api():
    tr = Triangulator()
    gi = polygon_gi([SQUARE, HOLE], [2])
    tr.triangulate(gi)
    assert gi.getPrimitive() == GI.TRIANGLE_ARRAY and gi.getStripCounts() is None
    assert len(gi.getCoordinateIndices()) == 3 * 8
    assert Triangulator(2).get_ear_order() == 2
    with pytest.raises(IllegalArgumentException, match="must have primitive type POLYGON_ARRAY"):
        Triangulator().triangulate(GI(make(TriangleArray)))


def test_triangle_polygon_passes_through():
    gi = polygon_gi([[(0, 0), (1, 0), (0, 1)], [(5, 5), (5, 6), (6, 5)]])
    ga = gi.getGeometryArray()
    assert tri_coords(ga)[:, :, :2].tolist() == [[[0, 0], [1, 0], [0, 1]], [[5, 5], [5, 6], [6, 5]]]


# -- normals -----------------------------------------------------------------------------------------------
def test_normal_generator_crease_angle_api():
    ng = NormalGenerator()
    assert ng.getCreaseAngle() == pytest.approx(0.767944871)
    assert NormalGenerator(-1.0).getCreaseAngle() == -1.0  # the constructor does not clamp
    ng.setCreaseAngle(4.0)
    assert ng.getCreaseAngle() == math.pi
    ng.setCreaseAngle(-1.0)
    assert ng.getCreaseAngle() == 0.0


def test_cube_flat_at_default_crease_angle():
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube_quads())
    NormalGenerator().generateNormals(gi)
    ga = gi.getGeometryArray()
    assert type(ga) is QuadArray and ga.get_vertex_count() == 24
    ex = ga._expanded()
    n, p = ex["normals"].reshape(6, 4, 3), ex["coords"].reshape(6, 4, 3)
    centers = p.mean(axis=1)
    for face in range(6):
        assert np.allclose(n[face], centers[face])  # unit outward face normal at all 4 corners


def test_cube_smooth_at_pi_and_inward_after_reverse():
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube_quads())
    NormalGenerator(math.pi).generateNormals(gi)
    ex = gi.getGeometryArray()._expanded()
    # (+-1, +-1, +-1) / sqrt(3): outward corner normals
    assert np.allclose(ex["normals"], ex["coords"] / math.sqrt(3), atol=1e-6)
    inward = GI(GI.QUAD_ARRAY)
    inward.setCoordinates(cube_quads())
    inward.reverse()
    NormalGenerator().generateNormals(inward)
    ex = inward.getGeometryArray()._expanded()
    p = ex["coords"].reshape(6, 4, 3)
    assert np.allclose(ex["normals"].reshape(6, 4, 3), -p.mean(axis=1, keepdims=True))


def test_zero_crease_angle_gives_facet_normals():
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates(grid_triangles(3))
    NormalGenerator(0.0).generateNormals(gi)
    ga = gi.getGeometryArray()
    t = tri_coords(ga)
    facet = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    facet /= np.linalg.norm(facet, axis=1, keepdims=True)
    n = ga._expanded()["normals"][ga._triangles()]
    assert np.allclose(n, facet[:, None, :], atol=1e-6)


def uv_sphere(n=24):
    pts = []
    ring = lambda i, j: (math.sin(math.pi * i / n) * math.cos(2 * math.pi * j / n),
                         math.sin(math.pi * i / n) * math.sin(2 * math.pi * j / n), math.cos(math.pi * i / n))
    for i in range(n):
        for j in range(n):
            a, b, c, d = ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)
            if i > 0:
                pts += [a, b, d]
            if i < n - 1:
                pts += [b, c, d]
    return np.array(pts)


def test_sphere_is_smooth_and_outward():
    gi = GI(GI.TRIANGLE_ARRAY)
    pts = uv_sphere()
    gi.setCoordinates(pts)
    NormalGenerator().generateNormals(gi)
    assert len(gi.getNormals()) < len(pts) / 4  # shared across the welded vertices
    ex = gi.getGeometryArray()._expanded()
    cos = np.sum(ex["normals"] * ex["coords"], axis=1)
    assert cos.min() > 0.99


def test_welding_is_by_coordinate_index():
    cube = cube_quads()
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube)
    gi.setCoordinateIndices(list(range(24)))  # indexed, every corner its own index: no sharing
    NormalGenerator(math.pi).generateNormals(gi)
    ex = gi.getGeometryArray()._expanded()
    p = ex["coords"].reshape(6, 4, 3)
    assert np.allclose(ex["normals"].reshape(6, 4, 3), p.mean(axis=1, keepdims=True))  # flat
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube)
    gi.setCoordinateIndices(list(range(24)))
    gi.recomputeIndices()
    NormalGenerator(math.pi).generateNormals(gi)
    ex = gi.getGeometryArray()._expanded()
    assert np.allclose(ex["normals"], ex["coords"] / math.sqrt(3), atol=1e-6)  # smooth once welded


def test_normals_for_polygons_and_strips_with_creases():
    gi = polygon_gi([SQUARE, HOLE], [2], z=2.0)
    NormalGenerator().generateNormals(gi)
    ga = gi.getGeometryArray()
    assert type(ga) is TriangleArray and np.allclose(ga._expanded()["normals"], [0, 0, 1])
    # a strip folded 90 degrees along x = 1: the crease splits it, triangles are unchanged
    strip = TriangleStripArray(6, C, [6])
    strip.set_coordinates(0, [(0, 0, 0), (0, 1, 0), (1, 0, 0), (1, 1, 0), (1, 0, -1), (1, 1, -1)])
    gi = GI(strip)
    NormalGenerator().generateNormals(gi)
    out = gi.getGeometryArray()
    assert type(out) is TriangleStripArray
    assert _same_tris(out, strip)
    n = out._expanded()["normals"][out._triangles()]
    t = tri_coords(out)
    assert np.allclose(n[t[:, :, 2].min(axis=1) > -0.5], [0, 0, -1])  # this strip faces -z ...
    assert np.allclose(n[t[:, :, 2].min(axis=1) < -0.5], [-1, 0, 0], atol=1e-6)  # ... and -x past the fold
    # fans keep their centre and split at the crease too
    fan = TriangleFanArray(5, C, [5])
    fan.set_coordinates(0, [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (-1, 0, 1)])
    gi = GI(fan)
    NormalGenerator().generateNormals(gi)
    out = gi.getGeometryArray()
    assert type(out) is TriangleFanArray and out.get_strip_vertex_counts() == [4, 3]
    assert _same_tris(out, fan)


def _same_tris(a, b):
    def rotated(ga):
        out = []
        for t in np.round(tri_coords(ga), 6).tolist():
            k = min(range(3), key=lambda i: t[i])
            out.append(tuple(tuple(t[(k + i) % 3]) for i in range(3)))
        return sorted(out)

    return rotated(a) == rotated(b)


def test_normals_are_attached_in_indexed_output():
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube_quads())
    NormalGenerator().generateNormals(gi)
    idx = gi.getIndexedGeometryArray(True)  # compact: 8 positions shared by the 24 corners
    assert type(idx) is IndexedQuadArray
    ex = idx._expanded()
    p = ex["coords"].reshape(6, 4, 3)
    assert np.allclose(ex["normals"].reshape(6, 4, 3), p.mean(axis=1, keepdims=True))
    assert len(idx.get_coordinate_indices(0)) == 24 and len(gi.getCoordinates()) == 8
    # as Java, compact() drops unreferenced entries but keeps duplicates: one normal per face corner
    assert idx.get_vertex_count() == len(gi.getNormals()) == 24


# -- stripification -------------------------------------------------------------------------------------
def test_stripify_covers_the_same_triangles():
    pts = grid_triangles(5)
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates(pts)
    gi.setColors((pts + 1) / 8)
    ref = GI(GI.TRIANGLE_ARRAY)
    ref.setCoordinates(pts)
    ref.setColors((pts + 1) / 8)
    NormalGenerator().generateNormals(gi)
    NormalGenerator().generateNormals(ref)
    expected = canon(ref.getGeometryArray())
    Stripifier().stripify(gi)
    assert gi.getPrimitive() == GI.TRIANGLE_STRIP_ARRAY
    ga = gi.getGeometryArray()
    assert type(ga) is TriangleStripArray
    counts = ga.get_strip_vertex_counts()
    assert sum(c - 2 for c in counts) == 50 and len(counts) < 25
    assert canon(ga) == expected
    assert canon(gi.getIndexedGeometryArray()) == expected


def test_stripify_cube_and_polygons():
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube_quads())
    NormalGenerator().generateNormals(gi)
    expected = canon(GI(gi.getGeometryArray()).getGeometryArray())
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates(cube_quads())
    NormalGenerator().generateNormals(gi)
    Stripifier().stripify(gi)
    ga = gi.getGeometryArray()
    assert type(ga) is TriangleStripArray and canon(ga) == expected
    gi = polygon_gi([SQUARE, HOLE], [2])
    ref = canon(polygon_gi([SQUARE, HOLE], [2]).getGeometryArray())
    Stripifier().stripify(gi)
    assert canon(gi.getGeometryArray()) == ref


def test_stripify_single_triangle_and_stats():
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    Stripifier().stripify(gi)
    assert gi.getPrimitive() == GI.TRIANGLE_ARRAY  # as Java: one triangle is left alone
    st = Stripifier(Stripifier.COLLECT_STATS)
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates(grid_triangles(2))
    st.stripify(gi)
    stats = st.getStripifierStats()
    assert stats.getNumOrigTris() == 8 and stats.getTotalTris() == 8
    with pytest.raises(IllegalStateException):
        Stripifier().getStripifierStats()


# -- validation ---------------------------------------------------------------------------------------
def tri_gi():
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates([(0, 0, 0), (1, 0, 0), (0, 1, 0)])
    return gi


def raises(msg, gi, exc=IllegalArgumentException):
    with pytest.raises(exc, match=re.escape(msg)):
        gi.validate()
    with pytest.raises(exc, match=re.escape(msg)):
        gi.getGeometryArray()


def test_validation_messages():
    raises("Coordinate data required.", GI(GI.TRIANGLE_ARRAY))
    gi = tri_gi()
    gi.setColorIndices([0, 0, 0])
    raises("Color Index list set with no color list set.", gi)
    gi = tri_gi()
    gi.setNormalIndices([0, 0, 0])
    raises("Normal Index list set with no normal list set.", gi)
    gi = tri_gi()
    gi.setColors([Color3f(1, 0, 0)])
    gi.setCoordinateIndices([0, 1, 2])
    raises("Missing Index List.", gi)
    gi.setColorIndices([0, 0])
    raises("Index lists must all be the same length", gi)
    gi = tri_gi()
    gi.setStripCounts([3])
    raises("StripCounts inconsistent with primitive", gi)
    gi = GI(GI.TRIANGLE_STRIP_ARRAY)
    gi.setCoordinates([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)])
    raises("StripCounts inconsistent with primitive", gi)
    gi.setStripCounts([3])
    raises("stripCounts sum inconsistent with number of vertices.", gi)
    gi.setStripCounts([2, 2])
    raises("StripCounts inconsistent with primitive", gi)  # strips need 3 vertices
    gi = polygon_gi([SQUARE, HOLE], [1])
    raises("Sum of contourCounts must equal length of stripCounts array.", gi)
    gi = tri_gi()
    gi.setContourCounts([1])
    raises("contourCounts only useful when primitive is POLYGON_ARRAY.", gi)
    gi = GI(GI.TRIANGLE_ARRAY)
    gi.setCoordinates([(0, 0, 0)] * 4)
    raises("For triangles, number of vertices must be multiple of 3.", gi)
    gi = GI(GI.QUAD_ARRAY)
    gi.setCoordinates([(0, 0, 0)] * 6)
    raises("For quads, number of vertices must be multiple of 4.", gi)
    gi = tri_gi()
    gi.setTextureCoordinateParams(1, 2)
    raises("Missing Texture Coordinate data list", gi)
    gi = tri_gi()
    gi.setCoordinateIndices([0, 1, 2])
    gi.setUseCoordIndexOnly(True)
    gi.setColors([Color3f(1, 0, 0)] * 3)
    gi.setColorIndices([0, 1, 2])
    raises("Non-coordinate index list set in USE_COORD_INDEX_ONLY mode", gi)


def test_validation_extras():
    gi = tri_gi()
    gi.setCoordinateIndices([0, 1, 3])
    raises("coordinate index 3 at position 2 is out of range 0..2", gi, IndexError)
    gi = tri_gi()
    gi.setColors([Color3f(1, 0, 0)] * 2)
    raises("data lists must all be the same length", gi)
    gi = polygon_gi([SQUARE], [0, 1])
    raises("Sum of contourCounts must equal length of stripCounts array.", gi)
    with pytest.raises(TypeError, match="integers"):
        tri_gi().setCoordinateIndices([0.0, 1.0, 2.0])
    with pytest.raises(IllegalArgumentException, match=re.escape("Illegal use of deprecated")):
        g = tri_gi()
        g.setTextureCoordinateParams(2, 2)
        g.setTextureCoordinateIndices([0, 1, 2])


def test_java_spellings_exist():
    for cls, names in (
        (GI, ["setCoordinates", "setColors3", "setTextureCoordinateParams", "setTextureCoordinateIndices",
              "setStripCounts", "setContourCounts", "convertToIndexedTriangles", "getGeometryArray",
              "getIndexedGeometryArray", "recomputeIndices", "getUseCoordIndexOnly",
              "getNumColorComponents"]),
        (NormalGenerator, ["generateNormals", "setCreaseAngle", "getCreaseAngle"]),
        (Stripifier, ["stripify", "getStripifierStats"]),
        (Triangulator, ["triangulate"]),
    ):
        for name in names:
            assert callable(getattr(cls, name)), f"{cls.__name__}.{name}"
