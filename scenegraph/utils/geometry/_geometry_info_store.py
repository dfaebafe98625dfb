"""The data of a GeometryInfo and the index work on it (what Triangulator, NormalGenerator, Stripifier edit).

Private module of :mod:`scenegraph.utils.geometry.geometry_info`.  Java3D's
``GeometryInfo`` is one class; here its storage, setters/getters, ``validate``,
``indexify``/``unindexify``/``compact`` live in :class:`GeometryInfoStore`, which the
three tools import, and :class:`~scenegraph.utils.geometry.geometry_info.GeometryInfo`
adds what needs the tools or the GeometryArray classes (conversion to triangles,
``reverse``, ``getGeometryArray``), so no module imports one that imports it back.
"""

from __future__ import annotations

import numpy as np

from ..._naming import JavaNames, java_property
from ...exceptions import IllegalArgumentException
from ._geometry_info_input import (
    _PRIM_NAMES, _STRIPPED, POLYGON_ARRAY, QUAD_ARRAY, TRIANGLE_ARRAY, TRIANGLE_FAN_ARRAY,
    TRIANGLE_STRIP_ARRAY, _compact, _fail, _ints, _is_flat, _list_indices, _parse, _tex_dim_code,
)


class GeometryInfoStore(JavaNames):
    """The data and index operations of Java3D ``GeometryInfo``; use :class:`GeometryInfo` itself.

    ``GeometryInfoStore(primitive)`` only (no GeometryArray input); Triangulator,
    NormalGenerator and Stripifier accept any instance.
    """

    TRIANGLE_ARRAY, QUAD_ARRAY, TRIANGLE_FAN_ARRAY = TRIANGLE_ARRAY, QUAD_ARRAY, TRIANGLE_FAN_ARRAY
    TRIANGLE_STRIP_ARRAY, POLYGON_ARRAY = TRIANGLE_STRIP_ARRAY, POLYGON_ARRAY

    def __init__(self, primitive_or_geometry):
        self.reset(primitive_or_geometry)

    def __repr__(self) -> str:
        n = 0 if self._coords is None else len(self._coords)
        idx = "" if self._coord_idx is None else f", {len(self._coord_idx)} indices"
        return f"GeometryInfo({_PRIM_NAMES.get(self._prim, self._prim)}, {n} coordinates{idx})"

    def reset(self, primitive_or_geometry) -> None:
        """Remove all data and set the primitive (GeometryInfo also takes a GeometryArray)."""
        prim = primitive_or_geometry
        if isinstance(prim, bool) or not isinstance(prim, (int, np.integer)):
            raise TypeError(
                "GeometryInfo needs a primitive (TRIANGLE_ARRAY..POLYGON_ARRAY) or a GeometryArray, "
                f"got {prim!r}"
            )
        if not TRIANGLE_ARRAY <= prim <= POLYGON_ARRAY:
            raise _fail(0, f"primitive {prim} is not one of 1 (TRIANGLE_ARRAY) .. 5 (POLYGON_ARRAY)")
        self._clear(int(prim))

    def _clear(self, prim: int) -> None:
        self._prim = prim
        self._coords = self._colors = self._normals = None
        self._coord_idx = self._color_idx = self._normal_idx = None
        self._tex: list = []
        self._tex_idx: list = []
        self._tex_count = self._tex_dim = 0
        self._tex_map = None
        self._strips = self._contours = None
        self._old_prim, self._old_strips = 0, None
        self._coord_only = False

    # -- primitive -----------------------------------------------------------------------------
    def get_primitive(self) -> int:
        """The current primitive (the tools change it: the Stripifier makes TRIANGLE_STRIP_ARRAY)."""
        return self._prim

    def _set_primitive(self, prim: int) -> None:
        self._prim = prim

    # -- coordinates, colors, normals ----------------------------------------------------------
    def set_coordinates(self, coordinates) -> None:
        """Point3f[] / Point3d[] / float[] / double[] / (n, 3) array; None clears."""
        if coordinates is None:
            self._coords = None
            return
        rows, k, _ = _parse(coordinates, "setCoordinates", 3)
        if k != 3:
            raise IllegalArgumentException(f"setCoordinates: coordinates need 3 values each, got {k}")
        if not np.isfinite(rows).all():
            bad = int(np.argwhere(~np.isfinite(rows))[0, 0])
            raise IllegalArgumentException(
                f"setCoordinates: coordinate {bad} {rows[bad].tolist()} is not finite"
            )
        self._coords = rows

    def get_coordinates(self):
        """The coordinates, ``(n, 3) float64`` (the stored array), or None."""
        return self._coords

    def set_colors(self, colors) -> None:
        """Color3f[] / Color4f[] (or Color3b/4b) / (n, 3|4) array; None clears.

        A flat float array is ambiguous: use ``setColors3`` / ``setColors4``.
        """
        if colors is None:
            self._colors = None
            return
        if _is_flat(colors) or isinstance(colors, (bytes, bytearray)):
            raise TypeError(
                "setColors: a flat array is ambiguous (RGB or RGBA?): use setColors3 or setColors4"
            )
        rows, k, _ = _parse(colors, "setColors", None, flat_ok=False, bytes_ok=True)
        if k not in (3, 4):
            raise IllegalArgumentException(f"setColors: colors need 3 (RGB) or 4 (RGBA) values each, got {k}")
        self._colors = rows.astype(np.float32)

    def set_colors3(self, colors) -> None:
        """Flat RGB floats, or RGB bytes (``bytes``/``bytearray``/uint8 array, scaled by 1/255)."""
        self._set_flat_colors(colors, 3, "setColors3")

    def set_colors4(self, colors) -> None:
        """Flat RGBA floats, or RGBA bytes (scaled by 1/255)."""
        self._set_flat_colors(colors, 4, "setColors4")

    def _set_flat_colors(self, colors, k: int, what: str) -> None:
        if colors is None:
            self._colors = None
            return
        rows, got, _ = _parse(colors, what, k, bytes_ok=True)
        if got != k:
            raise IllegalArgumentException(f"{what}: colors need {k} values each, got {got}")
        self._colors = rows.astype(np.float32)

    def get_colors(self):
        """The colors, ``(n, 3|4) float32``, or None (see ``getNumColorComponents``)."""
        return self._colors

    def get_num_color_components(self) -> int:
        """3 (RGB), 4 (RGBA), or 0 without colors."""
        return 0 if self._colors is None else self._colors.shape[1]

    def set_normals(self, normals) -> None:
        """Vector3f[] / float[] / (n, 3) array; None clears."""
        if normals is None:
            self._normals = None
            return
        rows, k, _ = _parse(normals, "setNormals", 3)
        if k != 3:
            raise IllegalArgumentException(f"setNormals: normals need 3 values each, got {k}")
        self._normals = rows.astype(np.float32)

    def get_normals(self):
        """The normals, ``(n, 3) float32``, or None."""
        return self._normals

    # -- texture coordinates -------------------------------------------------------------------
    def set_texture_coordinate_params(self, num_sets: int, dim: int) -> None:
        """Number of sets and their dimension (2, 3 or 4); clears all texture data and indices."""
        for name, v in (("numSets", num_sets), ("dim", dim)):
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
                raise TypeError(f"setTextureCoordinateParams: {name} must be an int, got {v!r}")
        if dim not in (2, 3, 4):
            raise IllegalArgumentException(f"setTextureCoordinateParams: dim must be 2, 3 or 4, got {dim}")
        if num_sets < 0:
            raise IllegalArgumentException(f"setTextureCoordinateParams: numSets {num_sets} < 0")
        self._tex = [None] * int(num_sets)
        self._tex_idx = [None] * int(num_sets)
        self._tex_dim, self._tex_count = int(dim), int(num_sets)

    def get_tex_coord_set_count(self) -> int:
        return self._tex_count

    def get_num_tex_coord_components(self) -> int:
        """The texture coordinate dimension (2, 3, 4), or 0 before any is set."""
        return self._tex_dim

    def set_tex_coord_set_map(self, tex_coord_set_map) -> None:
        """Texture unit -> set mapping, as the GeometryArray constructor's; None: only set 0 is used."""
        if tex_coord_set_map is None:
            self._tex_map = None
        else:
            self._tex_map = [int(v) for v in _ints(tex_coord_set_map, "setTexCoordSetMap")]

    def get_tex_coord_set_map(self):
        return None if self._tex_map is None else list(self._tex_map)

    def _check_set(self, tex_set) -> int:
        if isinstance(tex_set, bool) or not isinstance(tex_set, (int, np.integer)):
            raise TypeError(f"texture coordinate set must be an int, got {tex_set!r}")
        if not 0 <= tex_set < self._tex_count:
            raise _fail(18, f"set {tex_set}, texCoordSetCount {self._tex_count}")
        return int(tex_set)

    def set_texture_coordinates(self, *args) -> None:
        """``(texCoordSet, texCoords)``, or Java's deprecated ``(texCoords)`` (Point2f[]/Point3f[]: one set).

        ``texCoords``: TexCoord2f/3f/4f[] matching ``setTextureCoordinateParams``'s
        dim, a flat float array (length a multiple of dim), or an (n, dim) array.
        """
        if len(args) == 1:
            self._set_tex_deprecated(args[0], None, "setTextureCoordinates")
            return
        if len(args) != 2:
            raise TypeError(
                "setTextureCoordinates takes (texCoordSet, texCoords) or (texCoords), "
                f"got {len(args)} arguments"
            )
        tset = self._check_set(args[0])
        data = args[1]
        if data is None:
            self._tex[tset] = None
            return
        dim = self._tex_dim
        if _is_flat(data):
            if dim == 0:
                raise _fail(21)
            vals = np.asarray(data if isinstance(data, np.ndarray) else list(data), dtype=np.float64)
            vals = vals.reshape(-1)
            if vals.size % dim:
                raise _fail(2, f"{vals.size} values, dimension {dim}")
            rows = vals.reshape(-1, dim)
        else:
            rows, k, _ = _parse(data, "setTextureCoordinates", None, flat_ok=False)
            if k != dim:
                hint = f"call setTextureCoordinateParams(n, {k}) first" if dim == 0 else f"dim is {dim}"
                raise _fail(_tex_dim_code(k), f"got {k}-component texture coordinates, {hint}")
        self._tex[tset] = rows.astype(np.float32)

    def set_texture_coordinates2(self, tex_coords) -> None:
        """Deprecated: one set of 2D coordinates from a flat float array."""
        self._set_tex_deprecated(tex_coords, 2, "setTextureCoordinates2")

    def set_texture_coordinates3(self, tex_coords) -> None:
        """Deprecated: one set of 3D coordinates from a flat float array."""
        self._set_tex_deprecated(tex_coords, 3, "setTextureCoordinates3")

    def _set_tex_deprecated(self, data, dim, what: str) -> None:
        rows = None
        if data is not None:
            rows, k, _ = _parse(data, what, dim)
            if dim is not None and k != dim:
                raise _fail(_tex_dim_code(k), f"{what} needs {dim}-component texture coordinates, got {k}")
            dim = k
            if dim not in (2, 3, 4):
                raise _fail(9, f"{what}: texture coordinates of {dim} components")
        self._tex_count = 1
        self._tex_dim = dim or self._tex_dim or 2
        self._tex = [None if rows is None else rows.astype(np.float32)]
        self._tex_idx = (self._tex_idx + [None])[:1]

    def get_texture_coordinates(self, tex_set=None):
        """Set ``tex_set`` (default 0, Java's deprecated form): ``(n, dim) float32`` or None."""
        if tex_set is None:
            return self._tex[0] if self._tex else None
        return self._tex[self._check_set(tex_set)]

    # -- index lists -----------------------------------------------------------------------------
    def set_coordinate_indices(self, coordinate_indices) -> None:
        """Indices into the coordinates (int[] / int array); None makes the data non-indexed."""
        self._coord_idx = _ints(coordinate_indices, "setCoordinateIndices")

    def get_coordinate_indices(self):
        return self._coord_idx

    def set_color_indices(self, color_indices) -> None:
        self._color_idx = _ints(color_indices, "setColorIndices")

    def get_color_indices(self):
        return self._color_idx

    def set_normal_indices(self, normal_indices) -> None:
        self._normal_idx = _ints(normal_indices, "setNormalIndices")

    def get_normal_indices(self):
        return self._normal_idx

    def set_texture_coordinate_indices(self, *args) -> None:
        """``(texCoordSet, indices)``, or Java's deprecated ``(indices)`` for set 0 (only with <= 1 set)."""
        if len(args) == 1:
            if self._tex_count > 1:
                raise _fail(1, f"texCoordSetCount is {self._tex_count}: pass the set")
            self._tex_idx = [_ints(args[0], "setTextureCoordinateIndices")]
            return
        if len(args) != 2:
            raise TypeError(
                "setTextureCoordinateIndices takes (texCoordSet, indices) or (indices), "
                f"got {len(args)} arguments"
            )
        tset = self._check_set(args[0])
        self._tex_idx[tset] = _ints(args[1], "setTextureCoordinateIndices")

    def get_texture_coordinate_indices(self, tex_set=None):
        """Indices of set ``tex_set`` (default 0), or None."""
        if tex_set is None:
            return self._tex_idx[0] if self._tex_idx else None
        if not 0 <= tex_set < len(self._tex_idx):
            raise _fail(18, f"set {tex_set}, texCoordSetCount {self._tex_count}")
        return self._tex_idx[tex_set]

    def set_strip_counts(self, strip_counts) -> None:
        """Vertices (indexed: indices) per strip / fan / polygon contour."""
        self._strips = _ints(strip_counts, "setStripCounts")

    def get_strip_counts(self):
        return self._strips

    def set_contour_counts(self, contour_counts) -> None:
        """POLYGON_ARRAY only: contours (strip counts entries) per polygon; None = one each."""
        self._contours = _ints(contour_counts, "setContourCounts")

    def get_contour_counts(self):
        return self._contours

    def get_use_coord_index_only(self) -> bool:
        """True when one index list (the coordinate indices) indexes every data list."""
        return self._coord_only

    def set_use_coord_index_only(self, use_coord_index_only: bool) -> None:
        """Declare (without converting) that the coordinate indices index every data list."""
        self._coord_only = bool(use_coord_index_only)

    # -- internal helpers for the tools ------------------------------------------------------------
    def _remember_old_prim(self) -> None:
        self._old_prim, self._old_strips = self._prim, self._strips

    def _forget_old_prim(self) -> None:
        self._old_prim, self._old_strips = 0, None

    def _get_old_prim(self) -> int:
        return self._old_prim

    def _index_lists(self) -> list:
        """Every index list present: coordinate, color, normal, texture sets (in that order)."""
        lists = [self._coord_idx, self._color_idx, self._normal_idx, *self._tex_idx[: self._tex_count]]
        return [a for a in lists if a is not None]

    def _map_indices(self, fn) -> None:
        """Replace every index list ``a`` by ``fn(a)``."""
        f = lambda a: None if a is None else np.ascontiguousarray(fn(a), dtype=np.int32)
        self._coord_idx = f(self._coord_idx)
        self._color_idx = f(self._color_idx)
        self._normal_idx = f(self._normal_idx)
        self._tex_idx = [f(a) for a in self._tex_idx]

    def _apply_triangles(self, positions: np.ndarray) -> None:
        """Become an indexed TRIANGLE_ARRAY whose corners are these index-list positions."""
        positions = np.asarray(positions, dtype=np.int64).reshape(-1)
        self._map_indices(lambda a: a[positions])
        self._prim = TRIANGLE_ARRAY
        self._contours = None
        self._strips = None
        self._forget_old_prim()

    # -- validation ------------------------------------------------------------------------------
    def validate(self) -> None:
        """Check that the data are consistent (Java's ``checkForBadData``, plus range checks).

        Raises ``IllegalArgumentException`` (Java's messages) for missing
        coordinates, index lists without data, missing or different-length
        index lists, strip/contour counts inconsistent with the primitive or
        the vertex count; ``IndexError`` for index values out of range.
        """
        tc = self._tex_count
        if self._coords is None:
            raise _fail(3)
        if self._colors is None and self._color_idx is not None:
            raise _fail(4)
        if self._normals is None and self._normal_idx is not None:
            raise _fail(11)
        for i in range(tc):
            if self._tex[i] is None:
                raise _fail(10, f"set {i} of {tc} has no texture coordinates")
        tex_idx = self._tex_idx[:tc]
        tex_inds = any(t is not None for t in tex_idx)
        lists = (self._coord_idx, self._color_idx, self._normal_idx)
        if any(a is not None for a in lists) or tex_inds:
            missing = None
            if self._coord_idx is None:
                missing = "coordinate indices"
            elif self._coord_only:
                if self._color_idx is not None or self._normal_idx is not None or tex_inds:
                    raise _fail(20)
            elif self._colors is not None and self._color_idx is None:
                missing = "color indices"
            elif self._normals is not None and self._normal_idx is None:
                missing = "normal indices"
            elif tc > 0 and not all(t is not None for t in tex_idx):
                missing = f"texture coordinate indices of set {[t is None for t in tex_idx].index(True)}"
            if missing:
                raise _fail(19, f"{missing} missing: set every index list or none")
        if self._coord_idx is not None and not self._coord_only:
            n = len(self._coord_idx)
            for name, a in (("color", self._color_idx), ("normal", self._normal_idx)):
                if a is not None and len(a) != n:
                    raise _fail(5, f"{len(a)} {name} indices, {n} coordinate indices")
            for i, a in enumerate(tex_idx):
                if len(a) != n:
                    raise _fail(5, f"{len(a)} texture coordinate indices in set {i}, {n} coordinate indices")
        prim = self._prim
        if prim in _STRIPPED and self._strips is None:
            raise _fail(6, f"{_PRIM_NAMES[prim]} needs strip counts")
        if prim not in _STRIPPED and self._strips is not None:
            raise _fail(6, f"{_PRIM_NAMES[prim]} takes no strip counts")
        count = len(self._coords) if self._coord_idx is None else len(self._coord_idx)
        what = "vertices" if self._coord_idx is None else "indices"
        if prim in _STRIPPED:
            strips = self._strips
            if (strips < 0).any():
                raise _fail(6, f"negative strip count {int(strips.min())}")
            if prim != POLYGON_ARRAY and len(strips) and strips.min() < 3:
                k = int(np.argmax(strips < 3))
                raise _fail(6, f"strip {k} has {int(strips[k])} vertices; strips and fans need at least 3")
            if int(strips.sum()) != count:
                raise _fail(7, f"strip counts add up to {int(strips.sum())}, there are {count} {what}")
        elif prim == TRIANGLE_ARRAY and count % 3:
            raise _fail(12, f"{count} {what}")
        elif prim == QUAD_ARRAY and count % 4:
            raise _fail(13, f"{count} {what}")
        if prim == POLYGON_ARRAY:
            if self._contours is not None:
                if (self._contours < 1).any():
                    low = int(self._contours.min())
                    raise _fail(8, f"contour count {low}: every polygon needs a contour")
                if int(self._contours.sum()) != len(self._strips):
                    total = int(self._contours.sum())
                    raise _fail(8, f"contour counts add up to {total}, there are {len(self._strips)} strips")
        elif self._contours is not None:
            raise _fail(14)
        self._check_ranges()

    def _data_lists(self):
        yield "color", self._colors
        yield "normal", self._normals
        for i in range(self._tex_count):
            yield f"texture coordinate (set {i})", self._tex[i]

    def _check_ranges(self) -> None:
        n = len(self._coords)
        if self._coord_idx is None:
            for name, data in self._data_lists():
                if data is not None and len(data) != n:
                    raise _fail(
                        5,
                        f"non-indexed data: {len(data)} {name}s for {n} coordinates; "
                        "data lists must all be the same length",
                    )
            return
        checks = [("coordinate", self._coord_idx, n)]
        if self._coord_only:
            for name, data in self._data_lists():
                if data is not None:
                    what = f"coordinate (USE_COORD_INDEX_ONLY, into the {name}s)"
                    checks.append((what, self._coord_idx, len(data)))
        else:
            checks.append(("color", self._color_idx, 0 if self._colors is None else len(self._colors)))
            checks.append(("normal", self._normal_idx, 0 if self._normals is None else len(self._normals)))
            for i in range(self._tex_count):
                checks.append((f"texture coordinate (set {i})", self._tex_idx[i], len(self._tex[i])))
        for name, idx, limit in checks:
            if idx is None or len(idx) == 0:
                continue
            bad = np.flatnonzero((idx < 0) | (idx >= limit))
            if bad.size:
                k = int(bad[0])
                raise IndexError(
                    f"GeometryInfo: {name} index {int(idx[k])} at position {k} is out of range 0..{limit - 1}"
                )

    # -- indexing ----------------------------------------------------------------------------------
    def indexify(self, use_coord_index_only: bool = False) -> None:
        """Make index lists for all data (equal values share an index); unused data are kept.

        ``use_coord_index_only`` reformats to one index list for every data list
        (GeometryArray's USE_COORD_INDEX_ONLY); False converts back from it.
        """
        self.validate()
        if use_coord_index_only:
            if self._coord_only:
                return
            self.indexify(False)
            lists = self._index_lists()
            rows = np.stack(lists, axis=1)
            coord_only = _list_indices(rows)
            rows, coord_only = _compact(coord_only, rows)
            j = 0
            self._coords = self._coords[rows[:, j]]
            j += 1
            if self._colors is not None:
                self._colors = self._colors[rows[:, j]]
                j += 1
            if self._normals is not None:
                self._normals = self._normals[rows[:, j]]
                j += 1
            for k in range(self._tex_count):
                self._tex[k] = self._tex[k][rows[:, j]]
                j += 1
            self._coord_idx = coord_only
            self._color_idx = self._normal_idx = None
            self._tex_idx = [None] * self._tex_count
            self._coord_only = True
        elif self._coord_only:
            ci = self._coord_idx
            self._color_idx = None if self._colors is None else ci.copy()
            self._normal_idx = None if self._normals is None else ci.copy()
            self._tex_idx = [ci.copy() for _ in range(self._tex_count)]
            self._coord_only = False
        else:
            if self._coord_idx is not None:
                return
            self._coord_idx = _list_indices(self._coords)
            self._color_idx = None if self._colors is None else _list_indices(self._colors)
            self._normal_idx = None if self._normals is None else _list_indices(self._normals)
            self._tex_idx = [_list_indices(self._tex[k]) for k in range(self._tex_count)]
            self._coord_only = False

    def compact(self) -> None:
        """Remove data entries no index refers to and renumber (indexed data only)."""
        self.validate()
        if self._coord_idx is None or self._coord_only:
            return
        self._coords, self._coord_idx = _compact(self._coord_idx, self._coords)
        if self._color_idx is not None:
            self._colors, self._color_idx = _compact(self._color_idx, self._colors)
        if self._normal_idx is not None:
            self._normals, self._normal_idx = _compact(self._normal_idx, self._normals)
        for k in range(self._tex_count):
            self._tex[k], self._tex_idx[k] = _compact(self._tex_idx[k], self._tex[k])

    def unindexify(self) -> None:
        """Expand indexed data into one data entry per index; does nothing when not indexed."""
        self.validate()
        if self._coord_idx is None:
            return
        if self._coord_only:
            self.indexify(False)
        self._coords = self._coords[self._coord_idx]
        self._coord_idx = None
        if self._colors is not None:
            self._colors = self._colors[self._color_idx]
        self._color_idx = None
        if self._normals is not None:
            self._normals = self._normals[self._normal_idx]
        self._normal_idx = None
        for k in range(self._tex_count):
            self._tex[k] = self._tex[k][self._tex_idx[k]]
        self._tex_idx = [None] * self._tex_count

    def recompute_indices(self) -> None:
        """Redo the indices so equal values always share an index (keeps USE_COORD_INDEX_ONLY)."""
        remember = self._coord_only
        self.unindexify()
        self.indexify(remember)

    # -- Pythonic properties ----------------------------------------------------------------------
    primitive = java_property("get_primitive")
    coordinates = java_property("get_coordinates", "set_coordinates")
    colors = java_property("get_colors", "set_colors")
    normals = java_property("get_normals", "set_normals")
    coordinate_indices = java_property("get_coordinate_indices", "set_coordinate_indices")
    color_indices = java_property("get_color_indices", "set_color_indices")
    normal_indices = java_property("get_normal_indices", "set_normal_indices")
    strip_counts = java_property("get_strip_counts", "set_strip_counts")
    contour_counts = java_property("get_contour_counts", "set_contour_counts")
    tex_coord_set_count = java_property("get_tex_coord_set_count")
    use_coord_index_only = java_property("get_use_coord_index_only", "set_use_coord_index_only")
