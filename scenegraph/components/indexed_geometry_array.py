"""IndexedGeometryArray and its family (Java3D ``javax.media.j3d``): index arrays into the vertex data.

Import these from :mod:`scenegraph.nodes.geometry_array` (which re-exports them).

Index storage: one ``(indexCount,) int32`` array per component (coordinate,
color, normal, each texture coordinate set, each vertex attribute), zero-filled.  With
``USE_COORD_INDEX_ONLY`` only the coordinate indices exist and index every
component; with ``BY_REFERENCE_INDICES`` the coordinate indices are a
referenced array (:meth:`IndexedGeometryArray.set_coord_indices_ref`).

``_expanded()`` de-indexes: expanded vertex k is vertex ``index[initialIndexIndex + k]``
of each component, for k < validIndexCount.  ``_triangles()`` / ``_segments()`` /
``_points()`` index those expanded arrays with the same winding rules as the
non-indexed classes.

Differences from Java3D
    * An indexCount whose index arrays, with the vertex data, would take more
      than ``GeometryArray.MAX_DATA_BYTES`` raises IllegalArgumentException
      naming indexCount, before anything is allocated.
    * Index values are checked against vertexCount when set (``IndexError``) for
      every position; Java checks only positions inside the valid index range, and
      for by-reference data against the referenced array's length.
    * Accessing color/normal/texture indices under ``USE_COORD_INDEX_ONLY`` raises
      ``IllegalStateException`` (Java: NullPointerException); on a format without
      that component, ``IndexError`` (Java: NullPointerException or
      ArrayIndexOutOfBoundsException).
    * ``UnsupportedOperationException`` is ``NotImplementedError``.
"""

from __future__ import annotations

import numpy as np

from .._naming import java_property
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException, IllegalStateException
from ._geometry_array_base import GeometryArray
from ._topology import (
    LinePrimitives, LineStripPrimitives, PointPrimitives, QuadPrimitives, StripCounts, TriangleFanPrimitives,
    TrianglePrimitives, TriangleStripPrimitives,
)
from ._vertex_input import _NOUN, BY_REFERENCE_INDICES, USE_COORD_INDEX_ONLY, _int, _with_set

__all__ = [
    "IndexedGeometryArray",
    "IndexedGeometryStripArray",
    "IndexedLineArray",
    "IndexedLineStripArray",
    "IndexedPointArray",
    "IndexedQuadArray",
    "IndexedTriangleArray",
    "IndexedTriangleFanArray",
    "IndexedTriangleStripArray",
]

_INDEX_CAPS = {"coord": (9, 10), "color": (11, 12), "normal": (13, 14), "tex": (15, 16),
               "attr": (24, 25)}  # (read, write)


class IndexedGeometryArray(GeometryArray):
    """Java3D ``IndexedGeometryArray`` (abstract): ``(vc, fmt[, tcs, tcsMap[, vertexAttrCount, vertexAttrSizes]],
    indexCount)``.

    ``validIndexCount`` (default indexCount) indices from ``initialIndexIndex``
    (default 0) are drawn.  ``setValidVertexCount`` and the ``setInitial*Index``
    methods of GeometryArray are not supported (``NotImplementedError``).
    """

    ALLOW_COORDINATE_INDEX_READ, ALLOW_COORDINATE_INDEX_WRITE = 9, 10
    ALLOW_COLOR_INDEX_READ, ALLOW_COLOR_INDEX_WRITE = 11, 12
    ALLOW_NORMAL_INDEX_READ, ALLOW_NORMAL_INDEX_WRITE = 13, 14
    ALLOW_TEXCOORD_INDEX_READ, ALLOW_TEXCOORD_INDEX_WRITE = 15, 16
    ALLOW_VERTEX_ATTR_INDEX_READ, ALLOW_VERTEX_ATTR_INDEX_WRITE = 24, 25
    _READ_CAPS = (9, 11, 13, 15, 24)

    _abstract = True
    _indexed = True
    _extra_args = ("index_count",)
    _min_vertices, _min_indices, _index_multiple = 1, 0, 1

    def _init_extra(self, index_count) -> None:
        ic = _int(index_count, "indexCount")
        if ic < 0:
            raise self._fail(IllegalArgumentException, type(self).__name__, f"indexCount {ic} < 0")
        ucio = self._fmt & USE_COORD_INDEX_ONLY
        by_ref_indices = self._fmt & BY_REFERENCE_INDICES
        stored = [
            key
            for key in self._components()
            if (key[0] == "coord" and not by_ref_indices) or (key[0] != "coord" and not ucio)
        ]
        self._check_storage("indexCount", ic, self._vertex_bytes() + 4 * ic * len(stored))
        self._ic, self._valid_ic, self._iii = ic, ic, 0
        self._idx = {key: np.zeros(ic, dtype=np.int32) for key in stored}
        self._coord_idx_ref = None

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Copy the index arrays; a by-reference coordinate index array stays shared (Java3D)."""
        super()._duplicate_attributes(original, force_duplicate)
        self._coord_idx_ref = original._coord_idx_ref

    def _validate_counts(self) -> None:
        super()._validate_counts()
        ic, lo, mult = self._ic, self._min_indices, self._index_multiple
        if ic < lo or ic % mult:
            rule = f">= {lo}" + (f" and a multiple of {mult}" if mult > 1 else "")
            raise IllegalArgumentException(f"{type(self).__name__}: illegal indexCount {ic} (needs {rule})")

    # -- counts ----------------------------------------------------------------
    def get_index_count(self) -> int:
        self._check_cap(self.ALLOW_COUNT_READ, "getIndexCount")
        return self._ic

    def get_valid_index_count(self) -> int:
        """Indices actually drawn (the strip-count sum for strip arrays)."""
        self._check_cap(self.ALLOW_COUNT_READ, "getValidIndexCount")
        return self._valid_ic

    def set_valid_index_count(self, valid_index_count: int) -> None:
        """Set validIndexCount (ALLOW_COUNT_WRITE): ``initialIndexIndex + validIndexCount <= indexCount``."""
        what = "setValidIndexCount"
        self._check_cap(self.ALLOW_COUNT_WRITE, what)
        n = _int(valid_index_count, "validIndexCount")
        if n < 0:
            raise self._fail(IllegalArgumentException, what, "valid index < 0")
        self._apply_range(self._iii, n, what)

    def get_initial_index_index(self) -> int:
        self._check_cap(self.ALLOW_COUNT_READ, "getInitialIndexIndex")
        return self._iii

    def set_initial_index_index(self, initial_index_index: int) -> None:
        """First index drawn (ALLOW_COUNT_WRITE)."""
        what = "setInitialIndexIndex"
        self._check_cap(self.ALLOW_COUNT_WRITE, what)
        i = _int(initial_index_index, "initialIndexIndex")
        if i < 0:
            raise self._fail(IllegalArgumentException, what, "initial index < 0")
        self._apply_range(i, self._valid_ic, what)

    def _apply_range(self, first: int, n: int, what: str) -> None:
        if first + n > self._ic:
            raise self._fail(
                IllegalArgumentException,
                what,
                f"initial index index {first} + valid index count {n} > index count {self._ic}",
            )
        old = self._iii, self._valid_ic
        self._iii, self._valid_ic = first, n
        try:
            self._check_refs(what)
        except IndexError:
            self._iii, self._valid_ic = old
            raise
        self._data_changed()

    def _check_refs(self, what: str) -> None:
        """Every referenced array (and referenced index array) must cover the valid index range."""
        if self._fmt & BY_REFERENCE_INDICES and self._coord_idx_ref is not None:
            size = np.asarray(self._coord_idx_ref).size
            if size < self._iii + self._valid_ic:
                raise self._fail(
                    IndexError,
                    what,
                    f"coordinate index array length {size} < initialIndexIndex + "
                    f"validIndexCount = {self._iii + self._valid_ic}",
                )
        for kind, tset in self._components():
            rows = self._ref_rows(kind, tset) if self._fmt & self.BY_REFERENCE else None
            if rows is not None and len(rows) < self._ref_need(kind, tset):
                raise self._fail(
                    IndexError,
                    what,
                    f"referenced {_NOUN[kind]} array holds {len(rows)} elements; "
                    f"index {self._ref_need(kind, tset) - 1} is used",
                )

    def _unsupported(self, what: str, instead: str):
        return NotImplementedError(
            f"{describe(self)}: {what} is not supported for indexed geometry arrays "
            f"(UnsupportedOperationException): use {instead}"
        )

    def set_valid_vertex_count(self, valid_vertex_count: int) -> None:
        raise self._unsupported("setValidVertexCount", "setValidIndexCount")

    def set_initial_vertex_index(self, initial_vertex_index: int) -> None:
        raise self._unsupported("setInitialVertexIndex", "setInitialIndexIndex")

    def set_initial_coord_index(self, initial_coord_index: int) -> None:
        raise self._unsupported("setInitialCoordIndex", "setInitialIndexIndex")

    def set_initial_color_index(self, initial_color_index: int) -> None:
        raise self._unsupported("setInitialColorIndex", "setInitialIndexIndex")

    def set_initial_normal_index(self, initial_normal_index: int) -> None:
        raise self._unsupported("setInitialNormalIndex", "setInitialIndexIndex")

    def set_initial_tex_coord_index(self, tex_coord_set: int, initial_tex_coord_index: int) -> None:
        raise self._unsupported("setInitialTexCoordIndex", "setInitialIndexIndex")

    def set_initial_vertex_attr_index(self, vertex_attr_num: int, initial_vertex_attr_index: int) -> None:
        raise self._unsupported("setInitialVertexAttrIndex", "setInitialIndexIndex")

    # -- index arrays ----------------------------------------------------------
    def _index_store(self, kind: str, tset: int, bit: int, what: str) -> np.ndarray:
        self._check_cap(bit, what)
        if kind == "coord":
            if self._fmt & BY_REFERENCE_INDICES:
                raise self._fail(
                    IllegalStateException,
                    what,
                    "cannot use this method in BY_REFERENCE_INDICES mode: "
                    "use setCoordIndicesRef / getCoordIndicesRef",
                )
        else:
            if self._fmt & USE_COORD_INDEX_ONLY:
                raise self._fail(
                    IllegalStateException,
                    what,
                    f"USE_COORD_INDEX_ONLY is set: there are no "
                    f"{_NOUN[kind]} indices (the coordinate indices index every component)",
                )
            self._check_present(kind, tset, what)
        return self._idx[(kind, tset)]

    def _set_indices(self, kind, tset, index, values, what, single=False) -> None:
        store = self._index_store(kind, tset, _INDEX_CAPS[kind][1], what)
        if single:
            vals = np.array([_int(values, f"{what}: {_NOUN[kind]} index")])
        else:
            vals = np.asarray(values if not isinstance(values, (bytes, bytearray)) else list(values)).reshape(
                -1
            )
            if vals.size and vals.dtype.kind not in "iu":
                raise self._fail(TypeError, what, f"indices must be ints, got dtype {vals.dtype}")
        index = self._check_range(index, len(vals), self._ic, what, noun="index position")
        bad = np.flatnonzero((vals < 0) | (vals >= self._vc))
        if bad.size:
            raise self._fail(
                IndexError,
                what,
                f"{_NOUN[kind]} index {int(vals[bad[0]])} at position "
                f"{index + int(bad[0])} is out of range 0..{self._vc - 1} (vertexCount {self._vc})",
            )
        store[index : index + len(vals)] = vals
        self._data_changed()

    def _get_indices(self, kind, tset, index, out, what, single=False, bit=None):
        store = self._index_store(kind, tset, _INDEX_CAPS[kind][0] if bit is None else bit, what)
        index = self._check_range(index, 1 if single else 0, self._ic, what, noun="index position")
        if single:
            return int(store[index])
        rest = store[index:]
        if out is None:
            return rest.copy()
        n = min(len(out), len(rest))
        out[:n] = rest[:n] if isinstance(out, np.ndarray) else rest[:n].tolist()
        return out

    def set_coordinate_index(self, index: int, coordinate_index: int) -> None:
        self._set_indices("coord", 0, index, coordinate_index, "setCoordinateIndex", single=True)

    def set_coordinate_indices(self, index: int, coordinate_indices) -> None:
        self._set_indices("coord", 0, index, coordinate_indices, "setCoordinateIndices")

    def get_coordinate_index(self, index: int) -> int:
        return self._get_indices("coord", 0, index, None, "getCoordinateIndex", single=True)

    def get_coordinate_indices(self, index: int, out=None):
        """Coordinate indices from ``index``: fills ``out`` (as many as fit) or returns an int32 copy."""
        return self._get_indices("coord", 0, index, out, "getCoordinateIndices")

    def set_color_index(self, index: int, color_index: int) -> None:
        self._set_indices("color", 0, index, color_index, "setColorIndex", single=True)

    def set_color_indices(self, index: int, color_indices) -> None:
        self._set_indices("color", 0, index, color_indices, "setColorIndices")

    def get_color_index(self, index: int) -> int:
        return self._get_indices("color", 0, index, None, "getColorIndex", single=True)

    def get_color_indices(self, index: int, out=None):
        return self._get_indices("color", 0, index, out, "getColorIndices")

    def set_normal_index(self, index: int, normal_index: int) -> None:
        self._set_indices("normal", 0, index, normal_index, "setNormalIndex", single=True)

    def set_normal_indices(self, index: int, normal_indices) -> None:
        self._set_indices("normal", 0, index, normal_indices, "setNormalIndices")

    def get_normal_index(self, index: int) -> int:
        return self._get_indices("normal", 0, index, None, "getNormalIndex", single=True)

    def get_normal_indices(self, index: int, out=None):
        return self._get_indices("normal", 0, index, out, "getNormalIndices")

    def set_texture_coordinate_index(self, *args) -> None:
        """``(texCoordSet, index, texCoordIndex)`` or deprecated ``(index, texCoordIndex)`` for set 0."""
        tset, index, value = _with_set(args, 3, "setTextureCoordinateIndex")
        self._set_indices("tex", tset, index, value, "setTextureCoordinateIndex", single=True)

    def set_texture_coordinate_indices(self, *args) -> None:
        """``(texCoordSet, index, texCoordIndices)`` or deprecated ``(index, texCoordIndices)``."""
        tset, index, values = _with_set(args, 3, "setTextureCoordinateIndices")
        self._set_indices("tex", tset, index, values, "setTextureCoordinateIndices")

    def get_texture_coordinate_index(self, *args) -> int:
        """``(texCoordSet, index)`` or deprecated ``(index)``; checks ALLOW_COORDINATE_INDEX_READ (Java)."""
        tset, index = _with_set(args, 2, "getTextureCoordinateIndex")
        return self._get_indices("tex", tset, index, None, "getTextureCoordinateIndex", single=True, bit=9)

    def get_texture_coordinate_indices(self, *args):
        """``(texCoordSet, index[, out])`` or deprecated ``(index[, out])``; ALLOW_COORDINATE_INDEX_READ."""
        tset, index, out = GeometryArray._tex_get_args(args)
        return self._get_indices("tex", tset, index, out, "getTextureCoordinateIndices", bit=9)

    def set_vertex_attr_index(self, vertex_attr_num: int, index: int, vertex_attr_index: int) -> None:
        """The index of vertex attribute ``vertex_attr_num`` at index position ``index``
        (ALLOW_VERTEX_ATTR_INDEX_WRITE; not under USE_COORD_INDEX_ONLY: IllegalStateException)."""
        self._set_indices("attr", vertex_attr_num, index, vertex_attr_index, "setVertexAttrIndex", single=True)

    def set_vertex_attr_indices(self, vertex_attr_num: int, index: int, vertex_attr_indices) -> None:
        self._set_indices("attr", vertex_attr_num, index, vertex_attr_indices, "setVertexAttrIndices")

    def get_vertex_attr_index(self, vertex_attr_num: int, index: int) -> int:
        """ALLOW_VERTEX_ATTR_INDEX_READ."""
        return self._get_indices("attr", vertex_attr_num, index, None, "getVertexAttrIndex", single=True)

    def get_vertex_attr_indices(self, vertex_attr_num: int, index: int, out=None):
        """Vertex attribute indices from ``index``: fills ``out`` or returns an int32 copy
        (ALLOW_VERTEX_ATTR_INDEX_READ)."""
        return self._get_indices("attr", vertex_attr_num, index, out, "getVertexAttrIndices")

    def set_coord_indices_ref(self, coord_indices) -> None:
        """Reference the coordinate indices (BY_REFERENCE_INDICES only); the object is kept, not copied."""
        what = "setCoordIndicesRef"
        self._check_cap(self.ALLOW_REF_DATA_WRITE, what)
        if not self._fmt & BY_REFERENCE_INDICES:
            raise self._fail(
                IllegalStateException, what, "must be in BY_REFERENCE_INDICES mode to use this method"
            )
        if coord_indices is not None:
            vals = np.asarray(coord_indices).reshape(-1)
            if vals.size and vals.dtype.kind not in "iu":
                raise self._fail(TypeError, what, f"indices must be ints, got dtype {vals.dtype}")
            if vals.size < self._iii + self._valid_ic:
                raise self._fail(
                    IndexError,
                    what,
                    f"coordIndices length {vals.size} < initialIndexIndex + "
                    f"validIndexCount = {self._iii + self._valid_ic}",
                )
            bad = np.flatnonzero((vals < 0) | (vals >= self._vc))
            if bad.size:
                raise self._fail(
                    IndexError,
                    what,
                    f"coordinate index {int(vals[bad[0]])} at position {int(bad[0])} "
                    f"is out of range 0..{self._vc - 1}",
                )
        self._coord_idx_ref = coord_indices
        self._data_changed()

    def get_coord_indices_ref(self):
        what = "getCoordIndicesRef"
        self._check_cap(self.ALLOW_REF_DATA_READ, what)
        if not self._fmt & BY_REFERENCE_INDICES:
            raise self._fail(
                IllegalStateException, what, "must be in BY_REFERENCE_INDICES mode to use this method"
            )
        return self._coord_idx_ref

    # -- renderer interface ----------------------------------------------------
    def _index_rows(self, kind: str, tset: int):
        """The valid slice of the index array that reads ``kind`` (None without a referenced index array)."""
        if kind == "coord" or self._fmt & USE_COORD_INDEX_ONLY:
            if self._fmt & BY_REFERENCE_INDICES:
                ref = self._coord_idx_ref
                idx = None if ref is None else np.asarray(ref).reshape(-1)
            else:
                idx = self._idx[("coord", 0)]
        else:
            idx = self._idx[(kind, tset)]
        return None if idx is None else idx[self._iii : self._iii + self._valid_ic]

    def _ref_need(self, kind: str, tset: int) -> int:
        idx = self._index_rows(kind, tset)
        return 0 if idx is None or len(idx) == 0 else int(idx.max()) + 1

    def _count(self) -> int:
        return self._valid_ic

    def _is_null(self) -> bool:
        return super()._is_null() or self._index_rows("coord", 0) is None

    def _pick(self, kind: str, tset: int, rows: np.ndarray) -> np.ndarray:
        idx = self._index_rows(kind, tset)
        if idx is None:
            return rows[:0]
        if len(idx) and int(idx.max()) >= len(rows):
            raise self._fail(
                IndexError,
                "expand",
                f"{_NOUN[kind]} index {int(idx.max())} is beyond the {len(rows)} {_NOUN[kind]}s defined",
            )
        return rows[idx]

    def _shared_indices(self):
        """The valid coordinate indices when every component reads through them, else None.

        True with USE_COORD_INDEX_ONLY, or when each colour/normal/texture
        index array equals the coordinate one.
        """
        coord = self._index_rows("coord", 0)
        if coord is None or self._fmt & USE_COORD_INDEX_ONLY:
            return coord
        for kind, tset in self._components():
            if kind != "coord":
                other = self._index_rows(kind, tset)
                if other is None or not np.array_equal(other, coord):
                    return None
        return coord

    def _compact(self):
        """``(arrays, indices)`` without de-indexing, or None when the components index differently.

        ``arrays`` has the same keys as :meth:`_expanded` but holds every
        vertex of the source arrays (by-reference float32 data is not copied);
        ``indices`` (int64) maps each expanded vertex to a row of them, so
        ``arrays["coords"][indices]`` equals ``_expanded()["coords"]``.  A
        renderer uploads the vertices once and ``indices[_triangles()]`` as
        its index buffer.
        """
        idx = self._shared_indices()
        if idx is None or self._is_null():
            return None
        out = {"coords": None, "colors": None, "normals": None, "texcoords": [], "vertex_attrs": []}
        key = {"coord": "coords", "color": "colors", "normal": "normals"}
        for kind, tset in self._components():
            rows = np.asarray(self._source_rows(kind, tset))
            rows = rows.reshape(-1, self._width(kind, tset)) if rows.ndim == 1 else rows
            if len(idx) and int(idx.max()) >= len(rows):
                raise self._fail(
                    IndexError,
                    "expand",
                    f"{_NOUN[kind]} index {int(idx.max())} is beyond the {len(rows)} {_NOUN[kind]}s defined",
                )
            if kind == "tex":
                out["texcoords"].append(rows)
            elif kind == "attr":
                out["vertex_attrs"].append(rows)
            else:
                out[key[kind]] = rows
        return out, np.asarray(idx, np.int64)

    index_count = java_property("get_index_count")
    valid_index_count = java_property("get_valid_index_count", "set_valid_index_count")
    initial_index_index = java_property("get_initial_index_index", "set_initial_index_index")
    coordinate_indices = property(
        lambda self: self.get_coordinate_indices(0),
        lambda self, v: self.set_coordinate_indices(0, v),
        doc="All coordinate indices, (indexCount,) int32 copy.",
    )


class IndexedPointArray(PointPrimitives, IndexedGeometryArray):
    """Java3D ``IndexedPointArray``: each index is a point (vertexCount >= 1, indexCount >= 1)."""

    _abstract, _min_indices = False, 1


class IndexedLineArray(LinePrimitives, IndexedGeometryArray):
    """Java3D ``IndexedLineArray``: indices 2i, 2i+1 form segment i (indexCount >= 2, even)."""

    _abstract, _min_indices, _index_multiple = False, 2, 2


class IndexedTriangleArray(TrianglePrimitives, IndexedGeometryArray):
    """Java3D ``IndexedTriangleArray``: indices 3i..3i+2 form triangle i (indexCount >= 3, multiple of 3)."""

    _abstract, _min_indices, _index_multiple = False, 3, 3


class IndexedQuadArray(QuadPrimitives, IndexedGeometryArray):
    """Java3D ``IndexedQuadArray``: quad i = indices 4i..4i+3, split (0,1,2), (0,2,3); indexCount 4k >= 4."""

    _abstract, _min_indices, _index_multiple = False, 4, 4


class IndexedGeometryStripArray(StripCounts, IndexedGeometryArray):
    """Java3D ``IndexedGeometryStripArray`` (abstract): ``(vc, fmt[, tcs, tcsMap[, vertexAttrCount,
    vertexAttrSizes]], indexCount, counts)``.

    The sum of ``stripIndexCounts`` is the valid index count.
    """

    _abstract = True
    _extra_args = ("index_count", "strip_index_counts")
    _STRIP_WORDS = ("Index", "indices")

    def _init_extra(self, index_count, strip_index_counts) -> None:
        super()._init_extra(index_count)
        self._strips: list[int] = []
        self._apply_strips(strip_index_counts, type(self).__name__)

    def _apply_strips(self, counts, what: str) -> None:
        counts = self._checked_strips(counts, what)
        old = self._strips
        self._strips = counts
        try:
            self._apply_range(self._iii, sum(counts), what)
        except (IndexError, ValueError):
            self._strips = old
            raise

    def get_strip_index_counts(self, out=None) -> list:
        """Copy of the strip index counts; fills ``out`` when given."""
        return self._copy_strips(out, "getStripIndexCounts")

    def set_strip_index_counts(self, strip_index_counts) -> None:
        self._replace_strips(strip_index_counts, "setStripIndexCounts")

    def set_valid_index_count(self, valid_index_count: int) -> None:
        raise self._unsupported("setValidIndexCount", "setStripIndexCounts")

    strip_index_counts = java_property("get_strip_index_counts", "set_strip_index_counts")


class IndexedLineStripArray(LineStripPrimitives, IndexedGeometryStripArray):
    """Java3D ``IndexedLineStripArray``: strip of c indices -> c-1 segments (indexCount >= 2, strips >= 2)."""

    _abstract, _min_indices, _min_strip = False, 2, 2


class IndexedTriangleStripArray(TriangleStripPrimitives, IndexedGeometryStripArray):
    """Java3D ``IndexedTriangleStripArray``: odd triangles flipped so all keep the strip's winding."""

    _abstract, _min_indices, _min_strip = False, 3, 3


class IndexedTriangleFanArray(TriangleFanPrimitives, IndexedGeometryStripArray):
    """Java3D ``IndexedTriangleFanArray``: fan of c indices -> triangles (0, j+1, j+2), j < c-2."""

    _abstract, _min_indices, _min_strip = False, 3, 3
