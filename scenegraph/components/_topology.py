"""Which vertices form which points, lines and triangles: the primitive kinds of Java3D's geometry arrays.

One implementation per kind, shared by the plain and the indexed twin
(``TriangleArray`` / ``IndexedTriangleArray`` ...): the functions number the
primitives over ``n`` drawn vertices (or indices) and the mixins give each
array class its ``_points`` / ``_segments`` / ``_triangles`` and, for strip
arrays, the strip counts (``GeometryStripArray.getStripVertexCounts`` and
``IndexedGeometryStripArray.getStripIndexCounts``).
"""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames, java_property
from ..exceptions import IllegalArgumentException
from ._vertex_input import _int


def _empty(width: int) -> np.ndarray:
    return np.zeros((0, width) if width else (0,), dtype=np.int64)


def _seq(n: int, k: int) -> np.ndarray:
    """Consecutive groups of ``k`` (lines, triangles): ``(n // k, k)``."""
    m = n // k
    return np.arange(m * k, dtype=np.int64).reshape(m, k)


def _quad_triangles(n: int) -> np.ndarray:
    """Quad ``(a, b, c, d)`` -> triangles ``(a, b, c), (a, c, d)``: same winding as the quad."""
    b = 4 * np.arange(n // 4, dtype=np.int64)
    return np.stack([b, b + 1, b + 2, b, b + 2, b + 3], axis=1).reshape(-1, 3)


def _offsets(counts):
    return np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)


def _strip_triangles(counts) -> np.ndarray:
    """Triangle strips, winding kept: triangle j is (j, j+1, j+2) for even j, (j+1, j, j+2) for odd j."""
    parts = [_empty(3)]
    for o, c in zip(_offsets(counts), counts):
        j = np.arange(c - 2, dtype=np.int64)
        tri = np.stack([o + j, o + j + 1, o + j + 2], axis=1)
        tri[j % 2 == 1] = tri[j % 2 == 1][:, [1, 0, 2]]
        parts.append(tri)
    return np.concatenate(parts)


def _fan_triangles(counts) -> np.ndarray:
    """Triangle fans: triangle j is (0, j+1, j+2) of its fan (counter-clockwise as given)."""
    parts = [_empty(3)]
    for o, c in zip(_offsets(counts), counts):
        j = np.arange(c - 2, dtype=np.int64)
        parts.append(np.stack([np.full_like(j, o), o + j + 1, o + j + 2], axis=1))
    return np.concatenate(parts)


def _strip_segments(counts) -> np.ndarray:
    """Line strips: segment j is (j, j+1) of its strip."""
    parts = [_empty(2)]
    for o, c in zip(_offsets(counts), counts):
        j = np.arange(c - 1, dtype=np.int64)
        parts.append(np.stack([o + j, o + j + 1], axis=1))
    return np.concatenate(parts)


# -- the primitive kinds, as mixins placed before GeometryArray / IndexedGeometryArray ---------------
class PointPrimitives:
    """Each drawn vertex (or index) is a point (PointArray, IndexedPointArray)."""

    _equivalence = "point"

    def _points(self) -> np.ndarray:
        return np.arange(self._draw_count(), dtype=np.int64)


class LinePrimitives:
    """Drawn vertices 2i, 2i+1 form segment i (LineArray, IndexedLineArray)."""

    _equivalence = "line"

    def _segments(self) -> np.ndarray:
        return _seq(self._draw_count(), 2)


class TrianglePrimitives:
    """Drawn vertices 3i..3i+2 form triangle i (TriangleArray, IndexedTriangleArray)."""

    _equivalence = "polygon"

    def _triangles(self) -> np.ndarray:
        return _seq(self._draw_count(), 3)


class QuadPrimitives:
    """Quad i = drawn vertices 4i..4i+3, split (0,1,2), (0,2,3) (QuadArray, IndexedQuadArray)."""

    _equivalence = "polygon"

    def _triangles(self) -> np.ndarray:
        return _quad_triangles(self._draw_count())


class LineStripPrimitives:
    """A strip of c vertices gives c-1 segments (LineStripArray, IndexedLineStripArray)."""

    _equivalence = "line"

    def _segments(self) -> np.ndarray:
        return _strip_segments(self._strips) if self._draw_count() else _empty(2)


class TriangleStripPrimitives:
    """Triangle strips, odd triangles flipped to keep the winding (TriangleStripArray and its twin)."""

    _equivalence = "polygon"

    def _triangles(self) -> np.ndarray:
        return _strip_triangles(self._strips) if self._draw_count() else _empty(3)


class TriangleFanPrimitives:
    """A fan of c vertices gives triangles (0, j+1, j+2), j < c-2 (TriangleFanArray and its twin)."""

    _equivalence = "polygon"

    def _triangles(self) -> np.ndarray:
        return _fan_triangles(self._strips) if self._draw_count() else _empty(3)


class StripCounts(JavaNames):
    """The strip counts of GeometryStripArray (``stripVertexCounts``) and of
    IndexedGeometryStripArray (``stripIndexCounts``).

    ``_STRIP_WORDS`` names what a strip counts: ("Vertex", "vertices") or ("Index", "indices").
    """

    _STRIP_WORDS = ("Vertex", "vertices")
    _min_strip = 2

    def _checked_strips(self, counts, what: str) -> list[int]:
        """``counts`` as ints, or Java's IllegalArgumentException (no strip, or one too short)."""
        noun, unit = self._STRIP_WORDS
        counts = [_int(c, f"strip{noun}Counts entry") for c in counts]
        if not counts:
            raise self._fail(IllegalArgumentException, what, f"strip{noun}Counts needs at least one strip")
        if min(counts) < self._min_strip:
            raise self._fail(
                IllegalArgumentException,
                what,
                f"Illegal strip{noun}Counts {counts}: every strip needs at least {self._min_strip} {unit}",
            )
        return counts

    def get_num_strips(self) -> int:
        """Number of strips (ALLOW_COUNT_READ)."""
        self._check_cap(self.ALLOW_COUNT_READ, "getNumStrips")
        return len(self._strips)

    def _copy_strips(self, out, what: str) -> list:
        """Copy of the strip counts; fills ``out`` when given."""
        self._check_cap(self.ALLOW_COUNT_READ, what)
        if out is None:
            return list(self._strips)
        out[: len(self._strips)] = self._strips
        return out

    def _replace_strips(self, counts, what: str) -> None:
        self._check_cap(self.ALLOW_COUNT_WRITE, what)
        self._apply_strips(counts, what)

    num_strips = java_property("get_num_strips")
