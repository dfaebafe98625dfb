"""GeometryArray and its non-indexed family: Java3D's vertex data, without rendering.

Storage (numpy, zero-filled at construction)
    coordinates ``(vertexCount, 3) float64``; colors ``(n, 3|4) float32``;
    normals ``(n, 3) float32``; one ``(n, 2|3|4) float32`` array per texture
    coordinate set.  Java keeps by-copy data as ``float``; coordinates are kept
    as float64 here so Point3d input survives a round trip.

Accepted input (every ``set_*`` of the by-copy API)
    a vecmath tuple (Point3f/3d, Color3f/4f, Color3b/4b, Vector3f, TexCoord2f/3f/4f,
    Point2f ...), separate floats (``set_coordinate(i, x, y, z)``), a flat float
    sequence (Java ``float[]``/``double[]``; ``len // width`` elements are used),
    a list of tuples/sequences, an ``(n, width)`` ndarray, or bytes / a uint8
    array for colors (Java ``byte[]``, scaled by 1/255).  Getters take an
    optional ``out`` (vecmath tuple, list, or ndarray) which is filled and
    returned; without it they return a new ndarray.

By reference (``BY_REFERENCE``)
    ``set_coord_ref_float`` & co. keep the caller's object itself (``get_*_ref_*``
    returns that same object) and read it only when the geometry is expanded,
    so a float32 ndarray (float64 for ``*_ref_double``) is shared without any
    copy, and other sequences are converted on each read.  Changes to the
    referenced data reach renderers through :meth:`GeometryArray.update_data`,
    which bumps ``revision`` and invalidates the cached bounds.

Renderer interface (package-internal)
    ``_expanded()`` -> ``{"coords": (n,3) float64, "colors": (n,3|4) float32 or None,
    "normals": (n,3) float32 or None, "texcoords": [(n,2|3|4) float32, ...],
    "vertex_attrs": [(n, vertexAttrSizes[i]) float32, ...]}``, the
    valid vertices only (``initialVertexIndex``/``initial*Index`` .. ``+ validVertexCount``;
    indexed classes are de-indexed over ``initialIndexIndex .. + validIndexCount``).
    ``_triangles()`` (polygon classes) ``(m, 3) int64``, ``_segments()`` (line
    classes) ``(m, 2) int64``, ``_points()`` (point classes) ``(m,) int64``: indices
    into those expanded arrays.  Front faces are counter-clockwise as given.

Limits
    A by-copy array keeps its vertex data (and an indexed one its index
    arrays) in memory from the constructor on; a constructor whose arrays would
    need more than :attr:`GeometryArray.MAX_DATA_BYTES` (2 GiB) raises
    ``IllegalArgumentException`` naming vertexCount (indexCount) before
    allocating anything.  Counts beyond Java's ``int`` are refused the same way.

Differences from Java3D
    * A NaN or infinite coordinate, colour, normal or texture coordinate raises
      ``IllegalArgumentException`` naming the call, the vertex and its values:
      by copy when set, by reference when the array is given to
      ``set*Ref*`` and again after each ``updateData`` (see
      :meth:`GeometryArray.update_data`).  Values are checked as the float32
      that Java3D stores and GL draws, so ``1e39`` counts as infinite (also for
      coordinates, kept here as float64).  Java3D stores them and leaves the
      geometry "undefined": the shape renders black or vanishes.
    * The :attr:`GeometryArray.MAX_DATA_BYTES` limit above (Java3D tries to
      allocate and fails with an OutOfMemoryError).
    * ``ArrayIndexOutOfBoundsException`` is ``IndexError``; ``UnsupportedOperationException``
      is ``NotImplementedError``.
    * A by-reference geometry whose enabled component has no reference (a
      vertex attribute included) draws nothing, as Java treats it as null geometry.
    * Vertex attributes (``VERTEX_ATTRIBUTES``, Java3D 1.4's
      ``(vc, fmt, texCoordSetCount, texCoordSetMap, vertexAttrCount, vertexAttrSizes)``
      constructors) are stored ``(n, size) float32`` per attribute; only a
      ShaderAppearance's program draws them (``scenegraph.backend._user_shaders``).
    * ``updateData`` is also allowed in by-copy mode (as in Java: it batches changes).
"""

from __future__ import annotations

from .._naming import java_property
from ..core.scene_graph_object import describe
from ._geometry_array_base import GeometryArray, GeometryUpdater
from ._topology import (
    LinePrimitives, LineStripPrimitives, PointPrimitives, QuadPrimitives, StripCounts, TriangleFanPrimitives,
    TrianglePrimitives, TriangleStripPrimitives,
)
from ._vertex_input import (  # noqa: F401  (GeometryArray's format bits, also module constants here)
    BY_REFERENCE, BY_REFERENCE_INDICES, COLOR_3, COLOR_4, COORDINATES, INTERLEAVED, NORMALS,
    TEXTURE_COORDINATE_2, TEXTURE_COORDINATE_3, TEXTURE_COORDINATE_4, USE_COORD_INDEX_ONLY, USE_NIO_BUFFER,
    VERTEX_ATTRIBUTES,
)
from .indexed_geometry_array import (
    IndexedGeometryArray,
    IndexedGeometryStripArray,
    IndexedLineArray,
    IndexedLineStripArray,
    IndexedPointArray,
    IndexedQuadArray,
    IndexedTriangleArray,
    IndexedTriangleFanArray,
    IndexedTriangleStripArray,
)


__all__ = [
    "GeometryArray",
    "GeometryStripArray",
    "GeometryUpdater",
    "IndexedGeometryArray",
    "IndexedGeometryStripArray",
    "IndexedLineArray",
    "IndexedLineStripArray",
    "IndexedPointArray",
    "IndexedQuadArray",
    "IndexedTriangleArray",
    "IndexedTriangleFanArray",
    "IndexedTriangleStripArray",
    "LineArray",
    "LineStripArray",
    "PointArray",
    "QuadArray",
    "TriangleArray",
    "TriangleFanArray",
    "TriangleStripArray",
]


class PointArray(PointPrimitives, GeometryArray):
    """Java3D ``PointArray``: each vertex is a point (vertexCount >= 1)."""

    _abstract, _min_vertices = False, 1


class LineArray(LinePrimitives, GeometryArray):
    """Java3D ``LineArray``: vertices 2i, 2i+1 form segment i (vertexCount >= 2, even)."""

    _abstract, _min_vertices, _multiple = False, 2, 2


class TriangleArray(TrianglePrimitives, GeometryArray):
    """Java3D ``TriangleArray``: vertices 3i..3i+2 form triangle i (vertexCount >= 3, multiple of 3)."""

    _abstract, _min_vertices, _multiple = False, 3, 3


class QuadArray(QuadPrimitives, GeometryArray):
    """Java3D ``QuadArray``: quad i = vertices 4i..4i+3, split (0,1,2), (0,2,3); vertexCount 4k >= 4."""

    _abstract, _min_vertices, _multiple = False, 4, 4


class GeometryStripArray(StripCounts, GeometryArray):
    """Java3D ``GeometryStripArray`` (abstract): ``(vc, fmt[, tcs, tcsMap[, vertexAttrCount, vertexAttrSizes]],
    stripVertexCounts)``.

    The sum of ``stripVertexCounts`` is the valid vertex count; strips follow one
    another from the initial vertex (or initial coordinate/color... index by reference).
    """

    _abstract = True
    _extra_args = ("strip_vertex_counts",)

    def _init_extra(self, strip_vertex_counts) -> None:
        self._strips: list[int] = []
        self._apply_strips(strip_vertex_counts, type(self).__name__)

    def _apply_strips(self, counts, what: str) -> None:
        counts = self._checked_strips(counts, what)
        self._check_fits(sum(counts), what)
        self._strips, self._valid = counts, sum(counts)
        self._data_changed()

    def get_strip_vertex_counts(self, out=None) -> list:
        """Copy of the strip vertex counts; fills ``out`` when given."""
        return self._copy_strips(out, "getStripVertexCounts")

    def set_strip_vertex_counts(self, strip_vertex_counts) -> None:
        self._replace_strips(strip_vertex_counts, "setStripVertexCounts")

    def set_valid_vertex_count(self, valid_vertex_count: int) -> None:
        """Not supported: the strip counts define the valid vertex count."""
        raise NotImplementedError(
            f"{describe(self)}: setValidVertexCount is not supported for strip arrays "
            "(UnsupportedOperationException): use setStripVertexCounts"
        )

    strip_vertex_counts = java_property("get_strip_vertex_counts", "set_strip_vertex_counts")


class LineStripArray(LineStripPrimitives, GeometryStripArray):
    """Java3D ``LineStripArray``: strip of c vertices -> c-1 segments (vertexCount >= 2, strips >= 2)."""

    _abstract, _min_vertices, _min_strip = False, 2, 2


class TriangleStripArray(TriangleStripPrimitives, GeometryStripArray):
    """Java3D ``TriangleStripArray``: odd triangles are flipped so all keep the first one's winding."""

    _abstract, _min_vertices, _min_strip = False, 3, 3


class TriangleFanArray(TriangleFanPrimitives, GeometryStripArray):
    """Java3D ``TriangleFanArray``: fan of c vertices -> triangles (0, j+1, j+2), j < c-2."""

    _abstract, _min_vertices, _min_strip = False, 3, 3
