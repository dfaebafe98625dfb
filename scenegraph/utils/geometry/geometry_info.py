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

import re

import numpy as np

from ..._naming import JavaNames, java_property
from ...exceptions import IllegalArgumentException

__all__ = ["GeometryInfo"]

TRIANGLE_ARRAY, QUAD_ARRAY, TRIANGLE_FAN_ARRAY, TRIANGLE_STRIP_ARRAY, POLYGON_ARRAY = 1, 2, 3, 4, 5
_PRIM_NAMES = {
    1: "TRIANGLE_ARRAY",
    2: "QUAD_ARRAY",
    3: "TRIANGLE_FAN_ARRAY",
    4: "TRIANGLE_STRIP_ARRAY",
    5: "POLYGON_ARRAY",
}
_STRIPPED = (TRIANGLE_FAN_ARRAY, TRIANGLE_STRIP_ARRAY, POLYGON_ARRAY)
_STRIP_OUT = (TRIANGLE_FAN_ARRAY, TRIANGLE_STRIP_ARRAY)

# Java's messages (J3dUtilsI18N, ExceptionStrings.properties)
MSG = {
    0: "Illegal primitive.",
    1: "Illegal use of deprecated setTextureCoordinateIndices(int[])",
    2: "Length of float array not a multiple of dimensionality of texcoords",
    3: "Coordinate data required.",
    4: "Color Index list set with no color list set.",
    5: "Index lists must all be the same length",
    6: "StripCounts inconsistent with primitive",
    7: "stripCounts sum inconsistent with number of vertices.",
    8: "Sum of contourCounts must equal length of stripCounts array.",
    9: "Data must be one of Point3f, Color3f, Color4f, Vector3f, TexCoord2f, TexCoord3f or TexCoord4f.",
    10: "Missing Texture Coordinate data list",
    11: "Normal Index list set with no normal list set.",
    12: "For triangles, number of vertices must be multiple of 3.",
    13: "For quads, number of vertices must be multiple of 4.",
    14: "contourCounts only useful when primitive is POLYGON_ARRAY.",
    15: "2D texture coordinates not specified.",
    16: "3D texture coordinates not specified.",
    17: "4D texture coordinates not specified.",
    18: "Invalid texture coordinate set index.",
    19: "Missing Index List.",
    20: "Non-coordinate index list set in USE_COORD_INDEX_ONLY mode",
    21: "setTextureCoordinateParams not called",
}

_TUPLE_RE = re.compile(r"^(?:Point|Vector|Color|TexCoord|Tuple)([234])([fdb])$")


def _fail(code: int, detail: str | None = None) -> IllegalArgumentException:
    return IllegalArgumentException(MSG[code] + (f" ({detail})" if detail else ""))


# -- input parsing ------------------------------------------------------------------------------
def _tuple_kind(obj):
    """``(arity, 'f'|'d'|'b')`` of a vecmath tuple, else None."""
    for klass in type(obj).__mro__:
        m = _TUPLE_RE.match(klass.__name__)
        if m:
            return int(m[1]), m[2]
    return None


def _is_number(v) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)


def _parse(data, what: str, width=None, *, flat_ok=True, bytes_ok=False):
    """``(rows float64 (m, k), k, from_flat)`` from any accepted input.

    ``width`` None means "take k from the tuples / the array's second axis";
    a flat input then needs ``width``.
    """
    if _tuple_kind(data) is not None or _is_number(data) or isinstance(data, str):
        raise TypeError(
            f"{what}: expected an array of values (a list of tuples, a flat list or an ndarray), got {data!r}"
        )
    if isinstance(data, (bytes, bytearray)):
        if not bytes_ok:
            raise TypeError(f"{what}: bytes are only accepted for colors")
        data = np.frombuffer(bytes(data), dtype=np.uint8)
    if isinstance(data, np.ndarray):
        arr = data
        if arr.dtype.kind not in "fiu":
            raise TypeError(f"{what}: expected a numeric array, got dtype {arr.dtype}")
        scale = bytes_ok and arr.dtype.kind in "iu" and arr.dtype.itemsize == 1
        vals = ((arr.astype(np.int64) & 0xFF) / 255.0) if scale else arr.astype(np.float64)
        if arr.ndim == 2:
            if width is not None and arr.shape[1] != width:
                return vals, arr.shape[1], False  # caller reports the arity mismatch
            return vals, arr.shape[1], False
        if arr.ndim != 1:
            raise IllegalArgumentException(f"{what}: expected a 1-D or 2-D array, got shape {arr.shape}")
        return _flat(vals, what, width, flat_ok), width, True
    items = list(data)
    if not items:
        k = width or 3
        return np.zeros((0, k)), k, width is None
    if all(_is_number(v) for v in items):
        return _flat(np.asarray(items, dtype=np.float64), what, width, flat_ok), width, True
    rows, k = [], None
    for n, item in enumerate(items):
        kind = _tuple_kind(item)
        if kind is not None:
            vals = [float(v) for v in item]
            if kind[1] == "b":
                vals = [(int(v) & 0xFF) / 255.0 for v in vals]
        elif _is_number(item) or isinstance(item, str) or item is None:
            raise TypeError(f"{what}: element {n} is {item!r}; expected a tuple/sequence of values")
        else:
            vals = [float(v) for v in item]
        if k is None:
            k = len(vals)
        elif len(vals) != k:
            raise IllegalArgumentException(f"{what}: element {n} has {len(vals)} values, element 0 has {k}")
        rows.append(vals)
    return np.asarray(rows, dtype=np.float64).reshape(len(rows), k), k, False


def _is_flat(data) -> bool:
    """A flat run of numbers (Java's ``float[]``): a 1-D array or a sequence of numbers."""
    if isinstance(data, np.ndarray):
        return data.ndim == 1
    if _tuple_kind(data) is not None or isinstance(data, (str, bytes, bytearray)):
        return False
    try:
        items = list(data)
    except TypeError:
        return False
    return bool(items) and all(_is_number(v) for v in items)


def _flat(vals: np.ndarray, what: str, width, flat_ok: bool) -> np.ndarray:
    if not flat_ok or width is None:
        raise TypeError(f"{what}: a flat array is ambiguous here; give tuples or an (n, k) array")
    if vals.size % width:
        raise IllegalArgumentException(f"{what}: flat array length {vals.size} is not a multiple of {width}")
    return vals.reshape(-1, width)


def _ints(data, what: str):
    """An int32 index/count array, or None."""
    if data is None:
        return None
    arr = np.asarray(data)
    if arr.size == 0:
        return np.zeros(0, dtype=np.int32)
    if arr.dtype.kind not in "iu" or arr.dtype == np.bool_:
        raise TypeError(f"{what}: expected integers, got dtype {arr.dtype} ({data!r:.60})")
    if arr.ndim != 1:
        arr = arr.reshape(-1)
    return arr.astype(np.int32)


def _list_indices(rows: np.ndarray) -> np.ndarray:
    """Java's ``getListIndices``: each row's index is that of the first equal row."""
    if len(rows) == 0:
        return np.zeros(0, dtype=np.int32)
    key = rows + 0 if rows.dtype.kind == "f" else rows  # +0 turns -0.0 into 0.0
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    return first[inverse.reshape(-1)].astype(np.int32)


def _compact(indices: np.ndarray, data: np.ndarray):
    """Java's ``compactData``: keep referenced entries (in order), renumber the indices."""
    used = np.zeros(len(data), dtype=bool)
    used[indices] = True
    remap = np.cumsum(used) - 1
    return data[used], remap[indices].astype(np.int32)


def _tex_dim_code(k: int) -> int:
    return {2: 15, 3: 16, 4: 17}.get(k, 9)


class GeometryInfo(JavaNames):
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

    def __init__(self, primitive_or_geometry):
        self.reset(primitive_or_geometry)

    def __repr__(self) -> str:
        n = 0 if self._coords is None else len(self._coords)
        idx = "" if self._coord_idx is None else f", {len(self._coord_idx)} indices"
        return f"GeometryInfo({_PRIM_NAMES.get(self._prim, self._prim)}, {n} coordinates{idx})"

    # -- reset / construction ------------------------------------------------------------------
    def reset(self, primitive_or_geometry) -> None:
        """Remove all data and set the primitive, or refill from a GeometryArray."""
        from ...components.geometry_array import GeometryArray

        if isinstance(primitive_or_geometry, GeometryArray):
            self._clear(TRIANGLE_ARRAY)
            _read_geometry_array(self, primitive_or_geometry)
            return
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

    def convert_to_indexed_triangles(self) -> None:
        """Become an indexed TRIANGLE_ARRAY (quads split (0,1,2),(0,2,3); polygons triangulated)."""
        self.indexify()
        prim = self._prim
        if prim == TRIANGLE_ARRAY:
            return
        if prim == POLYGON_ARRAY:
            from .triangulator import Triangulator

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
            from .normal_generator import _convert_back_to_old_prim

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
        from ...components.geometry_array import COLOR_3, COLOR_4, COORDINATES, NORMALS

        fmt = COORDINATES
        if self._colors is not None:
            fmt |= COLOR_3 if self._colors.shape[1] == 3 else COLOR_4
        if self._normals is not None:
            fmt |= NORMALS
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
        from ...components import geometry_array as ga_mod

        self._check_output_flags(interleaved, nio)
        self.validate()
        if self._prim == POLYGON_ARRAY:
            from .triangulator import Triangulator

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
        from ...components import geometry_array as ga_mod

        self._check_output_flags(interleaved, nio)
        self.indexify(use_coord_index_only)
        if compact:
            self.compact()
        if self._prim == POLYGON_ARRAY:
            from .triangulator import Triangulator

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


# -- GeometryArray -> GeometryInfo (Java's GeometryInfoGenerator) --------------------------------------
def _read_geometry_array(gi: GeometryInfo, ga) -> None:
    from ...components import geometry_array as m

    indexed = isinstance(ga, m.IndexedGeometryArray)
    table = (
        (m.IndexedTriangleStripArray, TRIANGLE_STRIP_ARRAY),
        (m.IndexedTriangleFanArray, TRIANGLE_FAN_ARRAY),
        (m.IndexedQuadArray, QUAD_ARRAY),
        (m.IndexedTriangleArray, TRIANGLE_ARRAY),
        (m.TriangleStripArray, TRIANGLE_STRIP_ARRAY),
        (m.TriangleFanArray, TRIANGLE_FAN_ARRAY),
        (m.QuadArray, QUAD_ARRAY),
        (m.TriangleArray, TRIANGLE_ARRAY),
    )
    prim = next((p for cls, p in table if isinstance(ga, cls)), None)
    if prim is None:
        raise IllegalArgumentException(
            f"Unsupported geometry type ({type(ga).__name__}: GeometryInfo reads triangle, quad, "
            "triangle strip and triangle fan arrays, indexed or not)"
        )
    gi._clear(prim)
    fmt = ga.get_vertex_format()
    tex_bits = ((m.TEXTURE_COORDINATE_2, 2), (m.TEXTURE_COORDINATE_3, 3), (m.TEXTURE_COORDINATE_4, 4))
    tex_dim = next((d for bit, d in tex_bits if fmt & bit), 0)
    tex_sets = ga.get_tex_coord_set_count() if tex_dim else 0
    null = bool(getattr(ga, "_is_null", lambda: False)())
    if indexed:
        vc = ga.get_vertex_count()
        trim = lambda a: None if a is None else np.asarray(a)[:vc]
        coords = trim(ga.coordinates)
        colors = trim(ga.colors) if fmt & m.COLOR_3 else None
        normals = trim(ga.normals) if fmt & m.NORMALS else None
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
    if isinstance(ga, (m.GeometryStripArray,)):
        gi.set_strip_counts(ga.get_strip_vertex_counts())
    elif isinstance(ga, m.IndexedGeometryStripArray):
        gi.set_strip_counts(ga.get_strip_index_counts())
    if indexed:
        first, valid = ga.get_initial_index_index(), ga.get_valid_index_count()
        if fmt & m.BY_REFERENCE_INDICES:
            ref = ga.get_coord_indices_ref()
            ci = None if ref is None else np.asarray(ref).reshape(-1)[first : first + valid]
        else:
            ci = ga.get_coordinate_indices(first)[:valid]
        gi.set_coordinate_indices(ci)
        if ci is None:
            return
        if fmt & m.USE_COORD_INDEX_ONLY:
            if fmt & m.NORMALS:
                gi.set_normal_indices(ci)
            if fmt & m.COLOR_3:
                gi.set_color_indices(ci)
            for i in range(tex_sets):
                gi.set_texture_coordinate_indices(i, ci)
        else:
            if fmt & m.NORMALS:
                gi.set_normal_indices(ga.get_normal_indices(first)[:valid])
            if fmt & m.COLOR_3:
                gi.set_color_indices(ga.get_color_indices(first)[:valid])
            for i in range(tex_sets):
                gi.set_texture_coordinate_indices(i, ga.get_texture_coordinate_indices(i, first)[:valid])
