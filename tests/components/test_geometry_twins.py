"""The plain and indexed geometry arrays share one implementation of their primitives and strip counts.

An indexed array whose indices are 0, 1, 2 ... must draw exactly what its plain twin draws
(Java3D's ``TriangleArray`` / ``IndexedTriangleArray`` ...), and both strip arrays give
Java3D's messages for bad strip counts in their own words (vertex / index).
"""

import numpy as np
import pytest

from scenegraph.components.geometry_array import (
    GeometryArray,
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
from scenegraph.exceptions import IllegalArgumentException

C = GeometryArray.COORDINATES
N = 12

TWINS = [
    (PointArray, (N, C), IndexedPointArray, (N, C, N), "_points"),
    (LineArray, (N, C), IndexedLineArray, (N, C, N), "_segments"),
    (TriangleArray, (N, C), IndexedTriangleArray, (N, C, N), "_triangles"),
    (QuadArray, (N, C), IndexedQuadArray, (N, C, N), "_triangles"),
    (LineStripArray, (N, C, [5, 7]), IndexedLineStripArray, (N, C, N, [5, 7]), "_segments"),
    (TriangleStripArray, (N, C, [5, 7]), IndexedTriangleStripArray, (N, C, N, [5, 7]), "_triangles"),
    (TriangleFanArray, (N, C, [5, 7]), IndexedTriangleFanArray, (N, C, N, [5, 7]), "_triangles"),
]


@pytest.mark.parametrize(
    "plain, pargs, indexed, iargs, method", TWINS, ids=lambda v: getattr(v, "__name__", "")
)
def test_identity_indexed_twin_numbers_the_same_primitives(plain, pargs, indexed, iargs, method):
    p, i = plain(*pargs), indexed(*iargs)
    i.set_coordinate_indices(0, list(range(N)))
    assert p._equivalence == i._equivalence
    expected = getattr(p, method)()
    assert expected.size > 0
    assert np.array_equal(getattr(i, method)(), expected)


@pytest.mark.parametrize(
    "make, noun, unit",
    [
        (lambda counts: TriangleStripArray(N, C, counts), "stripVertexCounts", "vertices"),
        (lambda counts: IndexedTriangleStripArray(N, C, N, counts), "stripIndexCounts", "indices"),
    ],
)
def test_strip_count_errors_name_what_the_strip_counts(make, noun, unit):
    with pytest.raises(IllegalArgumentException, match=f"{noun} needs at least one strip"):
        make([])
    too_short = f"Illegal {noun} \\[3, 2\\]: every strip needs at least 3 {unit}"
    with pytest.raises(IllegalArgumentException, match=too_short):
        make([3, 2])
    with pytest.raises(TypeError, match=f"{noun} entry must be an int"):
        make([3, 4.0])


def test_both_strip_arrays_copy_their_counts_into_out_and_count_strips():
    plain, indexed = TriangleFanArray(N, C, [3, 4, 5]), IndexedTriangleFanArray(N, C, N, [3, 4, 5])
    out_p, out_i = [0] * 4, [0] * 4
    assert plain.getStripVertexCounts(out_p) is out_p and out_p == [3, 4, 5, 0]
    assert indexed.getStripIndexCounts(out_i) is out_i and out_i == [3, 4, 5, 0]
    assert plain.getNumStrips() == indexed.num_strips == 3
