"""GeometryInfo: Java3D's ``com.sun.j3d.utils.geometry.GeometryInfo``.

A GeometryInfo holds vertex data for the geometry tools (Triangulator,
NormalGenerator, Stripifier) and turns it into a GeometryArray.  The vertex
count and format follow from the data that is set (``setCoordinates``,
``setColors``, ``setNormals``, ``setTextureCoordinateParams`` +
``setTextureCoordinates``); index lists make it indexed.  Strip primitives
(TRIANGLE_FAN_ARRAY, TRIANGLE_STRIP_ARRAY) need ``setStripCounts``;
POLYGON_ARRAY takes one strip count per contour and ``setContourCounts``
(contours per polygon; the first contour of a polygon is its boundary, the
others are holes; default one contour per polygon).

Storage
    coordinates ``(n, 3) float64``; colors ``(n, 3|4) float32``; normals
    ``(n, 3) float32``; one ``(n, dim) float32`` array per texture coordinate
    set; index lists, strip and contour counts ``int32`` arrays.  Getters return
    the stored array itself (Java returns a reference), or None when unset.
    Setters copy their input, which may be vecmath tuples (Point3f/3d,
    Color3f/4f, Vector3f, TexCoord2f/3f/4f...), sequences of sequences, flat
    float sequences (Java's ``float[]``/``double[]``) or numpy arrays.

Validation (:meth:`GeometryInfo.validate`, run by every conversion as Java's
``checkForBadData``) raises ``IllegalArgumentException`` with Java's messages
("Coordinate data required.", "Missing Index List.", "Index lists must all
be the same length", "StripCounts inconsistent with primitive",
"stripCounts sum inconsistent with number of vertices.", "Sum of
contourCounts must equal length of stripCounts array.", ...), followed by
details in parentheses.

Departures from Java3D
    * Coordinates keep double precision (Java rounds them to float); the other
      data are float32 as in Java.
    * Setters copy; Java keeps a reference for the vecmath-array overloads.
    * Stricter checks with clear messages where Java fails later or silently:
      flat arrays whose length is not a multiple of the tuple size, non-finite
      coordinates, strip/fan strips under 3 vertices, negative counts,
      contour counts under 1, non-indexed data lists of different lengths,
      and index values out of range (``IndexError``).
    * ``reverse()`` flips every triangle exactly: triangle lists are reversed
      as in Java; quads (a, b, c, d) become (a, d, c, b) (Java's (d, c, b, a)
      moves the split diagonal); each polygon contour is reversed without
      moving the outer contour; fans keep their centre; an odd-length strip is
      reversed, an even-length one becomes a lone triangle plus a strip.
      Java reverses the whole index lists, which leaves even strips, fans and
      polygons with holes wrong.
    * ``getGeometryArray`` without a texCoordSetMap uses one set and map
      ``[0]`` (as Java) but does not change this object's set count.
    * ``INTERLEAVED`` and ``USE_NIO_BUFFER`` output raise NotImplementedError:
      scenegraph's GeometryArray does not provide them (by copy and
      ``BY_REFERENCE`` are supported).
    * ``validate()`` is public (Java's ``checkForBadData`` is private).
"""

from __future__ import annotations

import numpy as np

from ...components import geometry_array as ga_mod
from ...exceptions import IllegalArgumentException
from ._geometry_info_input import (
    _STRIP_OUT, POLYGON_ARRAY, QUAD_ARRAY, TRIANGLE_ARRAY, TRIANGLE_FAN_ARRAY, TRIANGLE_STRIP_ARRAY,
)
from ._geometry_info_store import GeometryInfoStore
from .normal_generator import _convert_back_to_old_prim
from .triangulator import Triangulator

__all__ = ["GeometryInfo"]


class GeometryInfo(GeometryInfoStore):
    """Java3D ``GeometryInfo(primitive)`` or ``GeometryInfo(GeometryArray)``.

    ``primitive`` is TRIANGLE_ARRAY (1), QUAD_ARRAY (2), TRIANGLE_FAN_ARRAY (3),
    TRIANGLE_STRIP_ARRAY (4) or POLYGON_ARRAY (5); anything else raises
    ``IllegalArgumentException("Illegal primitive.")``.  Given a TriangleArray,
    QuadArray, TriangleStripArray, TriangleFanArray or one of their Indexed
    forms, the GeometryInfo is filled from it (its valid vertices / indices
    only); other geometry raises ``IllegalArgumentException("Unsupported geometry type")``.

    See the module docstring for storage, accepted input and departures from Java.
    """

    TRIANGLE_ARRAY, QUAD_ARRAY, TRIANGLE_FAN_ARRAY = TRIANGLE_ARRAY, QUAD_ARRAY, TRIANGLE_FAN_ARRAY
    TRIANGLE_STRIP_ARRAY, POLYGON_ARRAY = TRIANGLE_STRIP_ARRAY, POLYGON_ARRAY

    def reset(self, primitive_or_geometry) -> None:
        """Remove all data and set the primitive, or refill from a GeometryArray."""
        if isinstance(primitive_or_geometry, ga_mod.GeometryArray):
            self._clear(TRIANGLE_ARRAY)
            _read_geometry_array(self, primitive_or_geometry)
            return
        super().reset(primitive_or_geometry)

    def convert_to_indexed_triangles(self) -> None:
        """Become an indexed TRIANGLE_ARRAY (quads split (0,1,2),(0,2,3); polygons triangulated)."""
        self.indexify()
        prim = self._prim
        if prim == TRIANGLE_ARRAY:
            return
        if prim == POLYGON_ARRAY:
            Triangulator().triangulate(self)
            return
        if prim == QUAD_ARRAY:
            base = 4 * np.arange(len(self._coord_idx) // 4, dtype=np.int64)
            pos = (base[:, None] + np.array([0, 1, 2, 0, 2, 3])).reshape(-1)
        else:
            parts, start = [], 0
            for c in (int(v) for v in self._strips):
                t = np.arange(c - 2, dtype=np.int64)
                if prim == TRIANGLE_FAN_ARRAY:
                    tri = np.stack([np.zeros_like(t), t + 1, t + 2], axis=1)
                else:  # ping-pong to keep the winding (Java's order)
                    tri = np.stack([t, t + 1, t + 2], axis=1)
                    tri[1::2] = tri[1::2][:, [0, 2, 1]]
                parts.append(start + tri.reshape(-1))
                start += c
            pos = np.concatenate(parts) if parts else np.zeros(0, dtype=np.int64)
        self._map_indices(lambda a: a[pos])
        self._prim = TRIANGLE_ARRAY
        self._strips = None

    def _change_back_to_old_prim(self) -> None:
        if self._old_prim != 0:
            self.convert_to_indexed_triangles()
            _convert_back_to_old_prim(self, self._old_prim, self._old_strips)
            self._forget_old_prim()

    def reverse(self) -> None:
        """Reverse the winding of every primitive (for data given clockwise)."""
        self._change_back_to_old_prim()
        self.indexify()
        prim = self._prim
        n = len(self._coord_idx)
        if prim == TRIANGLE_ARRAY:
            pos = np.arange(n - 1, -1, -1, dtype=np.int64)  # as Java: the whole lists reversed
        elif prim == QUAD_ARRAY:  # (a, b, c, d) -> (a, d, c, b): same diagonal a-c, so the same triangles
            pos = (4 * np.arange(n // 4, dtype=np.int64)[:, None] + np.array([0, 3, 2, 1])).reshape(-1)
        elif prim == POLYGON_ARRAY:
            parts, start = [], 0
            for c in (int(v) for v in self._strips):
                parts.append(np.arange(start + c - 1, start - 1, -1, dtype=np.int64))
                start += c
            pos = np.concatenate(parts) if parts else np.zeros(0, dtype=np.int64)
        elif prim == TRIANGLE_FAN_ARRAY:
            parts, start = [], 0
            for c in (int(v) for v in self._strips):
                parts.append(np.concatenate([[start], np.arange(start + c - 1, start, -1)]))
                start += c
            pos = np.concatenate(parts).astype(np.int64) if parts else np.zeros(0, dtype=np.int64)
        else:  # TRIANGLE_STRIP_ARRAY
            parts, counts, start = [], [], 0
            for c in (int(v) for v in self._strips):
                if c % 2:
                    parts.append(np.arange(start + c - 1, start - 1, -1))
                    counts.append(c)
                else:  # (v2, v1, v0) alone, then v1..v(c-1): its first triangle is odd in the original
                    parts.append(np.array([start + 2, start + 1, start]))
                    parts.append(np.arange(start + 1, start + c))
                    counts += [3, c - 1]
                start += c
            pos = np.concatenate(parts).astype(np.int64) if parts else np.zeros(0, dtype=np.int64)
            self._strips = np.asarray(counts, dtype=np.int32)
        self._map_indices(lambda a: a[pos])

    # -- output ----------------------------------------------------------------------------------
    def _vertex_format(self) -> int:
        fmt = ga_mod.COORDINATES
        if self._colors is not None:
            fmt |= ga_mod.COLOR_3 if self._colors.shape[1] == 3 else ga_mod.COLOR_4
        if self._normals is not None:
            fmt |= ga_mod.NORMALS
        if self._tex_count > 0:
            fmt |= {2: 0x20, 3: 0x40, 4: 0x400}[self._tex_dim]
        return fmt

    def _tex_params(self):
        if self._tex_count == 0:
            return 0, None
        if self._tex_map is None:
            return 1, [0]
        return self._tex_count, list(self._tex_map)

    @staticmethod
    def _check_output_flags(interleaved, nio) -> None:
        if interleaved or nio:
            raise NotImplementedError(
                "GeometryInfo: INTERLEAVED and USE_NIO_BUFFER geometry are not provided by scenegraph's "
                "GeometryArray; use getGeometryArray() (by copy) or getGeometryArray(True, False, False) "
                "(BY_REFERENCE)"
            )

    def get_geometry_array(self, by_ref: bool = False, interleaved: bool = False, nio: bool = False):
        """A non-indexed GeometryArray of the current primitive (polygons are triangulated first).

        Java's ``getGeometryArray()`` / ``(byRef, interleaved, nio)``: by copy by
        default, ``by_ref`` gives BY_REFERENCE float arrays.  The GeometryInfo
        is left non-indexed.
        """
        self._check_output_flags(interleaved, nio)
        self.validate()
        if self._prim == POLYGON_ARRAY:
            Triangulator().triangulate(self)
        else:
            self._change_back_to_old_prim()
        self.unindexify()
        fmt = self._vertex_format() | (ga_mod.BY_REFERENCE if by_ref else 0)
        vc = len(self._coords)
        tcs, tmap = self._tex_params()
        cls = {
            TRIANGLE_ARRAY: ga_mod.TriangleArray,
            QUAD_ARRAY: ga_mod.QuadArray,
            TRIANGLE_STRIP_ARRAY: ga_mod.TriangleStripArray,
            TRIANGLE_FAN_ARRAY: ga_mod.TriangleFanArray,
        }[self._prim]
        if vc == 0:
            raise IllegalArgumentException(f"GeometryInfo: no vertices to make a {cls.__name__} of")
        extra = [[int(s) for s in self._strips]] if self._prim in _STRIP_OUT else []
        if tcs:
            ga = cls(vc, fmt, tcs, tmap, *extra)
        else:
            ga = cls(vc, fmt, *extra)
        self._fill_in(ga, by_ref, tcs)
        return ga

    def get_indexed_geometry_array(
        self,
        compact: bool = False,
        by_ref: bool = False,
        interleaved: bool = False,
        use_coord_index_only: bool = False,
        nio: bool = False,
    ):
        """An IndexedGeometryArray of the current primitive.

        Java's ``getIndexedGeometryArray()`` / ``(compact)`` /
        ``(compact, byRef, interleaved, useCoordIndexOnly, nio)``: ``compact``
        drops unreferenced data first; ``use_coord_index_only`` gives a
        USE_COORD_INDEX_ONLY array (one index list).
        """
        self._check_output_flags(interleaved, nio)
        self.indexify(use_coord_index_only)
        if compact:
            self.compact()
        if self._prim == POLYGON_ARRAY:
            Triangulator().triangulate(self)
        else:
            self._change_back_to_old_prim()
        if use_coord_index_only and not self._coord_only:
            ci = self._coord_idx
            lists = (self._color_idx, self._normal_idx, *self._tex_idx[: self._tex_count])
            others = [a for a in lists if a is not None]
            can = all(len(a) == len(ci) and np.array_equal(a, ci) for a in others)
            self._coord_only = can
            if can:
                self._color_idx = self._normal_idx = None
                self._tex_idx = [None] * self._tex_count
        fmt = self._vertex_format()
        if by_ref:
            fmt |= ga_mod.BY_REFERENCE
        if self._coord_only:
            fmt |= ga_mod.USE_COORD_INDEX_ONLY
        lengths = [len(self._coords)] + [len(d) for _, d in self._data_lists() if d is not None]
        vc = max(lengths)
        tcs, tmap = self._tex_params()
        ic = len(self._coord_idx)
        cls = {
            TRIANGLE_ARRAY: ga_mod.IndexedTriangleArray,
            QUAD_ARRAY: ga_mod.IndexedQuadArray,
            TRIANGLE_STRIP_ARRAY: ga_mod.IndexedTriangleStripArray,
            TRIANGLE_FAN_ARRAY: ga_mod.IndexedTriangleFanArray,
        }[self._prim]
        if ic == 0 or vc == 0:
            raise IllegalArgumentException(f"GeometryInfo: no vertices to make an {cls.__name__} of")
        extra = [ic] + ([[int(s) for s in self._strips]] if self._prim in _STRIP_OUT else [])
        if tcs:
            ga = cls(vc, fmt, tcs, tmap, *extra)
        else:
            ga = cls(vc, fmt, *extra)
        self._fill_in(ga, by_ref, tcs)
        return ga

    def _fill_in(self, ga, by_ref: bool, tcs: int) -> None:
        if by_ref:
            ga.set_coord_ref_float(self._coords.astype(np.float32).reshape(-1))
            if self._colors is not None:
                ga.set_color_ref_float(self._colors.astype(np.float32).reshape(-1))
            if self._normals is not None:
                ga.set_normal_ref_float(self._normals.astype(np.float32).reshape(-1))
            for i in range(tcs):
                ga.set_tex_coord_ref_float(i, self._tex[i].astype(np.float32).reshape(-1))
        else:
            ga.set_coordinates(0, self._coords)
            if self._colors is not None and len(self._colors):
                ga.set_colors(0, self._colors)
            if self._normals is not None and len(self._normals):
                ga.set_normals(0, self._normals)
            for i in range(tcs):
                if len(self._tex[i]):
                    ga.set_texture_coordinates(i, 0, self._tex[i])
        if self._coord_idx is not None:
            ga.set_coordinate_indices(0, self._coord_idx)
            if not self._coord_only:
                if self._color_idx is not None:
                    ga.set_color_indices(0, self._color_idx)
                if self._normal_idx is not None:
                    ga.set_normal_indices(0, self._normal_idx)
                for i in range(tcs):
                    ga.set_texture_coordinate_indices(i, 0, self._tex_idx[i])


# -- GeometryArray -> GeometryInfo (Java's GeometryInfoGenerator) --------------------------------------
def _read_geometry_array(gi: GeometryInfo, ga) -> None:
    indexed = isinstance(ga, ga_mod.IndexedGeometryArray)
    table = (
        (ga_mod.IndexedTriangleStripArray, TRIANGLE_STRIP_ARRAY),
        (ga_mod.IndexedTriangleFanArray, TRIANGLE_FAN_ARRAY),
        (ga_mod.IndexedQuadArray, QUAD_ARRAY),
        (ga_mod.IndexedTriangleArray, TRIANGLE_ARRAY),
        (ga_mod.TriangleStripArray, TRIANGLE_STRIP_ARRAY),
        (ga_mod.TriangleFanArray, TRIANGLE_FAN_ARRAY),
        (ga_mod.QuadArray, QUAD_ARRAY),
        (ga_mod.TriangleArray, TRIANGLE_ARRAY),
    )
    prim = next((p for cls, p in table if isinstance(ga, cls)), None)
    if prim is None:
        raise IllegalArgumentException(
            f"Unsupported geometry type ({type(ga).__name__}: GeometryInfo reads triangle, quad, "
            "triangle strip and triangle fan arrays, indexed or not)"
        )
    gi._clear(prim)
    fmt = ga.get_vertex_format()
    tex_bits = (
        (ga_mod.TEXTURE_COORDINATE_2, 2), (ga_mod.TEXTURE_COORDINATE_3, 3), (ga_mod.TEXTURE_COORDINATE_4, 4),
    )
    tex_dim = next((d for bit, d in tex_bits if fmt & bit), 0)
    tex_sets = ga.get_tex_coord_set_count() if tex_dim else 0
    null = bool(getattr(ga, "_is_null", lambda: False)())
    if indexed:
        vc = ga.get_vertex_count()
        trim = lambda a: None if a is None else np.asarray(a)[:vc]
        coords = trim(ga.coordinates)
        colors = trim(ga.colors) if fmt & ga_mod.COLOR_3 else None
        normals = trim(ga.normals) if fmt & ga_mod.NORMALS else None
        texs = [trim(t) for t in ga.texture_coordinates[:tex_sets]] if tex_dim else []
    else:
        ex = ga._expanded()
        coords, colors, normals, texs = ex["coords"], ex["colors"], ex["normals"], ex["texcoords"][:tex_sets]
    if not null and coords is not None:
        gi.set_coordinates(coords)
    if colors is not None and not null:
        gi._colors = np.asarray(colors, dtype=np.float32)
    if normals is not None and not null:
        gi._normals = np.asarray(normals, dtype=np.float32)
    if tex_dim:
        gi.set_texture_coordinate_params(tex_sets, tex_dim)
        for i, t in enumerate(texs):
            if t is not None and not null:
                gi._tex[i] = np.asarray(t, dtype=np.float32)
        gi.set_tex_coord_set_map(ga.get_tex_coord_set_map())
    if isinstance(ga, (ga_mod.GeometryStripArray,)):
        gi.set_strip_counts(ga.get_strip_vertex_counts())
    elif isinstance(ga, ga_mod.IndexedGeometryStripArray):
        gi.set_strip_counts(ga.get_strip_index_counts())
    if indexed:
        first, valid = ga.get_initial_index_index(), ga.get_valid_index_count()
        if fmt & ga_mod.BY_REFERENCE_INDICES:
            ref = ga.get_coord_indices_ref()
            ci = None if ref is None else np.asarray(ref).reshape(-1)[first : first + valid]
        else:
            ci = ga.get_coordinate_indices(first)[:valid]
        gi.set_coordinate_indices(ci)
        if ci is None:
            return
        if fmt & ga_mod.USE_COORD_INDEX_ONLY:
            if fmt & ga_mod.NORMALS:
                gi.set_normal_indices(ci)
            if fmt & ga_mod.COLOR_3:
                gi.set_color_indices(ci)
            for i in range(tex_sets):
                gi.set_texture_coordinate_indices(i, ci)
        else:
            if fmt & ga_mod.NORMALS:
                gi.set_normal_indices(ga.get_normal_indices(first)[:valid])
            if fmt & ga_mod.COLOR_3:
                gi.set_color_indices(ga.get_color_indices(first)[:valid])
            for i in range(tex_sets):
                gi.set_texture_coordinate_indices(i, ga.get_texture_coordinate_indices(i, first)[:valid])
