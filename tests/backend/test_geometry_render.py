"""Every GeometryArray class, indexed and not, drawn where its geometry says (unlit, headless).

The canvas is 64x64 with the nominal view, so x, y in [-1, 1] at z = 0 map to
the whole canvas: world (x, y) lands on pixel column (x + 1) * 32, row (1 - y) * 32.
"""

import numpy as np
import pytest

from scenegraph import (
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
    Shape3D,
    TriangleArray,
    TriangleFanArray,
    TriangleStripArray,
    snapshot,
)

SIZE = 64
FMT = GeometryArray.COORDINATES | GeometryArray.COLOR_3
RED = (1.0, 0.0, 0.0)

# a square [-0.5, 0.5]^2 at z = 0, as 4 corners (counter-clockwise)
SQUARE = [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)]


def pixel(x, y):
    return int(round((1 - y) * SIZE / 2)), int(round((x + 1) * SIZE / 2))  # (row, col)


def render(geometry):
    image = np.asarray(snapshot(Shape3D(geometry), size=(SIZE, SIZE)))
    return image


def filled(geometry, vertices, indices=None):
    colors = [RED] * len(vertices)
    geometry.set_coordinates(0, [c for v in vertices for c in v])
    geometry.set_colors(0, [c for col in colors for c in col])
    if indices is not None:
        geometry.set_coordinate_indices(0, indices)
        geometry.set_color_indices(0, indices)
    return geometry


def assert_square_drawn(image):
    inside = image[pixel(-0.4, 0.4)[0] : pixel(0.4, -0.4)[0], pixel(-0.4, 0)[1] : pixel(0.4, 0)[1]]
    assert (inside == (255, 0, 0)).all()
    assert (image[pixel(0.8, 0.8)] == 0).all() and (image[pixel(-0.8, -0.8)] == 0).all()


POLYGONS = {
    "TriangleArray": lambda: filled(
        TriangleArray(6, FMT), [SQUARE[0], SQUARE[1], SQUARE[2], SQUARE[0], SQUARE[2], SQUARE[3]]
    ),
    "QuadArray": lambda: filled(QuadArray(4, FMT), SQUARE),
    "TriangleStripArray": lambda: filled(
        TriangleStripArray(4, FMT, [4]), [SQUARE[0], SQUARE[1], SQUARE[3], SQUARE[2]]
    ),
    "TriangleFanArray": lambda: filled(TriangleFanArray(4, FMT, [4]), SQUARE),
    "IndexedTriangleArray": lambda: filled(IndexedTriangleArray(4, FMT, 6), SQUARE, [0, 1, 2, 0, 2, 3]),
    "IndexedQuadArray": lambda: filled(IndexedQuadArray(4, FMT, 4), SQUARE, [0, 1, 2, 3]),
    "IndexedTriangleStripArray": lambda: filled(
        IndexedTriangleStripArray(4, FMT, 4, [4]), SQUARE, [0, 1, 3, 2]
    ),
    "IndexedTriangleFanArray": lambda: filled(IndexedTriangleFanArray(4, FMT, 4, [4]), SQUARE, [0, 1, 2, 3]),
}


@pytest.mark.gl
@pytest.mark.parametrize("name", POLYGONS)
def test_polygon_classes_fill_the_square(name):
    assert_square_drawn(render(POLYGONS[name]()))


# a horizontal line y = 0 from x = -0.5 to 0.5, and a vertical one x = 0.25 from y = -0.5 to 0.5
H0, H1, V0, V1 = (-0.5, 0, 0), (0.5, 0, 0), (0.25, -0.5, 0), (0.25, 0.5, 0)
LINES = {
    "LineArray": lambda: filled(LineArray(4, FMT), [H0, H1, V0, V1]),
    "LineStripArray": lambda: filled(LineStripArray(4, FMT, [2, 2]), [H0, H1, V0, V1]),
    "IndexedLineArray": lambda: filled(IndexedLineArray(4, FMT, 4), [H0, H1, V0, V1], [0, 1, 2, 3]),
    "IndexedLineStripArray": lambda: filled(
        IndexedLineStripArray(4, FMT, 4, [2, 2]), [H0, H1, V0, V1], [0, 1, 2, 3]
    ),
}


def red(image, row, col, reach=1):
    patch = image[max(row - reach, 0) : row + reach + 1, max(col - reach, 0) : col + reach + 1]
    return bool((patch == (255, 0, 0)).all(axis=-1).any())


@pytest.mark.gl
@pytest.mark.parametrize("name", LINES)
def test_line_classes_draw_their_segments(name):
    image = render(LINES[name]())
    for x in (-0.4, -0.2, 0.0, 0.4):
        assert red(image, *pixel(x, 0))
    for y in (-0.4, -0.2, 0.2, 0.4):
        assert red(image, *pixel(0.25, y))
    assert not red(image, *pixel(-0.3, 0.3)) and not red(image, *pixel(0.75, 0))
    assert (image == (255, 0, 0)).all(axis=-1).sum() < 0.1 * SIZE * SIZE  # lines, not a filled area


POINTS = [(-0.5, -0.5, 0), (0.5, 0.5, 0), (0.25, -0.5, 0)]


@pytest.mark.parametrize(
    "make",
    [
        lambda: filled(PointArray(3, FMT), POINTS),
        lambda: filled(IndexedPointArray(3, FMT, 3), POINTS, [0, 1, 2]),
    ],
    ids=["PointArray", "IndexedPointArray"],
)
@pytest.mark.gl
def test_point_classes_draw_their_points(make):
    image = render(make())
    for x, y, _ in POINTS:
        assert red(image, *pixel(x, y))
    assert (image == (255, 0, 0)).all(axis=-1).sum() <= 3 * 9  # one to a few pixels per point
    assert not red(image, *pixel(0, 0))


@pytest.mark.gl
def test_use_coord_index_only_and_per_vertex_colours():
    fmt = FMT | GeometryArray.USE_COORD_INDEX_ONLY
    geom = IndexedTriangleArray(4, fmt, 6)
    geom.set_coordinates(0, [c for v in SQUARE for c in v])
    geom.set_colors(0, [1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1])  # bottom red, top blue
    geom.set_coordinate_indices(0, [0, 1, 2, 0, 2, 3])
    image = render(geom)
    bottom, top = image[pixel(0, -0.45)], image[pixel(0, 0.45)]
    assert bottom[0] > 200 and bottom[2] < 60 and top[2] > 200 and top[0] < 60


def test_compact_indexed_data_matches_expanded():
    """Indexed geometry whose components share one index array can be uploaded without de-indexing."""
    fmt = FMT | GeometryArray.USE_COORD_INDEX_ONLY
    geom = IndexedTriangleArray(4, fmt, 6)
    geom.set_coordinates(0, [c for v in SQUARE for c in v])
    geom.set_colors(0, [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0])
    geom.set_coordinate_indices(0, [0, 1, 2, 0, 2, 3])
    arrays, indices = geom._compact()
    expanded = geom._expanded()
    assert len(arrays["coords"]) == 4 and len(expanded["coords"]) == 6
    assert np.array_equal(arrays["coords"][indices], expanded["coords"])
    assert np.array_equal(arrays["colors"][indices], expanded["colors"])
    separate = IndexedTriangleArray(4, FMT, 6)
    separate.set_coordinate_indices(0, [0, 1, 2, 0, 2, 3])
    separate.set_color_indices(0, [3, 2, 1, 0, 1, 2])  # colours indexed differently: no shared index
    assert separate._compact() is None
    assert TriangleArray(3, FMT)._compact() is None
