"""Java3D's GeometryArray (abstract) and GeometryUpdater: the vertex data every geometry array holds.

Private module: import the names from :mod:`scenegraph.components.geometry_array`,
whose docstring describes the storage, the accepted input and the departures from
Java3D.  It stays one module of ~1150 lines because it mirrors one Java class file,
``GeometryArray.java`` (by-copy and by-reference access to the same vertex
attributes); the input parsing lives in :mod:`._vertex_input`, the primitive
numbering in :mod:`._topology`, the concrete arrays in ``geometry_array`` and
``indexed_geometry_array``.
"""

from __future__ import annotations

import numpy as np

from .._numbers import is_number as _is_number
from .._naming import JavaNames, java_property, python_only
from .._validate import check_finite_rows
from ..bounds._bounds import BoundingBox
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException, IllegalStateException
from .j3d_buffer import J3DBuffer
from ._vertex_input import (
    BY_REFERENCE,
    BY_REFERENCE_INDICES,
    COLOR_3,
    COLOR_4,
    COORDINATES,
    INTERLEAVED,
    NORMALS,
    TEXTURE_COORDINATE_2,
    TEXTURE_COORDINATE_3,
    TEXTURE_COORDINATE_4,
    USE_COORD_INDEX_ONLY,
    USE_NIO_BUFFER,
    VERTEX_ATTRIBUTES,
    _CAPS,
    _COLOR,
    _JAVA_INT_MAX,
    _MISSING,
    _NOUN,
    _BYTE_VARIANTS,
    _REF_NAME,
    _TEXTURE,
    _VARIANT_NAME,
    _VARIANTS,
    _WITH_ALPHA,
    _chunk,
    _fill,
    _int,
    _overload,
    _parse,
    _ref_flat,
    _with_set,
)
from .geometry import Geometry


class GeometryUpdater(JavaNames):
    """Java3D ``GeometryUpdater`` (interface): override ``update_data(geometry)`` or ``updateData``."""

    def update_data(self, geometry) -> None:
        raise NotImplementedError(f"{type(self).__name__} must implement update_data(geometry)")


class GeometryArray(Geometry):
    """Java3D ``GeometryArray`` (abstract): per-vertex coordinates, colors, normals, texture coordinates,
    vertex attributes.

    Parameters
    ----------
    vertex_count : int
        Number of vertices (``>= 0``).
    vertex_format : int
        OR of ``COORDINATES`` (required), ``NORMALS``, ``COLOR_3``/``COLOR_4``,
        ``TEXTURE_COORDINATE_2/3/4``, ``BY_REFERENCE``, ...
    tex_coord_set_count, tex_coord_set_map : int, list of int, optional
        Java's 4-argument form; by default 1 and ``[0]`` when the format has
        texture coordinates, else 0 and None.
    vertex_attr_count, vertex_attr_sizes : int, list of int, optional
        Java3D 1.4's 6-argument form (after the two above): the number of
        vertex attributes (``VERTEX_ATTRIBUTES``) and the floats of each (1..4);
        by default 0 and None.

    Raises
    ------
    IllegalArgumentException
        As Java: vertexCount < 0; texCoordSetCount < 0; no COORDINATES; INTERLEAVED
        or USE_NIO_BUFFER without BY_REFERENCE; INTERLEAVED with VERTEX_ATTRIBUTES;
        USE_COORD_INDEX_ONLY / BY_REFERENCE_INDICES on a non-indexed class;
        BY_REFERENCE_INDICES without BY_REFERENCE and USE_COORD_INDEX_ONLY; with
        texture coordinates, a None map, a zero set count or a map entry >= the
        count; vertexAttrCount < 0, > 0 without VERTEX_ATTRIBUTES, or not the
        length of vertexAttrSizes; a size outside 1..4; and each concrete
        class's vertex/index/strip count rule.
    TypeError
        For a non-int count or format, an argument list no Java overload takes,
        or a vertexAttrCount > 0 with vertexAttrSizes None (Java's NullPointerException).
    """

    ALLOW_COORDINATE_READ, ALLOW_COORDINATE_WRITE = 0, 1
    ALLOW_COLOR_READ, ALLOW_COLOR_WRITE = 2, 3
    ALLOW_NORMAL_READ, ALLOW_NORMAL_WRITE = 4, 5
    ALLOW_TEXCOORD_READ, ALLOW_TEXCOORD_WRITE = 6, 7
    ALLOW_COUNT_READ, ALLOW_FORMAT_READ, ALLOW_REF_DATA_WRITE = 8, 17, 19
    ALLOW_COUNT_WRITE, ALLOW_REF_DATA_READ = 20, 21
    ALLOW_VERTEX_ATTR_READ, ALLOW_VERTEX_ATTR_WRITE = 22, 23
    _J3D_1_2_ALLOW_REF_DATA_READ = 18  # Java also accepts this (== Geometry.ALLOW_INTERSECT) for ref reads
    _READ_CAPS = (0, 2, 4, 6, 8, 17, 21, 22)
    COORDINATES, NORMALS, COLOR_3, COLOR_4 = COORDINATES, NORMALS, COLOR_3, COLOR_4
    TEXTURE_COORDINATE_2, TEXTURE_COORDINATE_3 = TEXTURE_COORDINATE_2, TEXTURE_COORDINATE_3
    TEXTURE_COORDINATE_4, BY_REFERENCE, INTERLEAVED = TEXTURE_COORDINATE_4, BY_REFERENCE, INTERLEAVED
    USE_COORD_INDEX_ONLY, USE_NIO_BUFFER = USE_COORD_INDEX_ONLY, USE_NIO_BUFFER
    VERTEX_ATTRIBUTES, BY_REFERENCE_INDICES = VERTEX_ATTRIBUTES, BY_REFERENCE_INDICES

    MAX_DATA_BYTES = 2**31
    """Most bytes the by-copy vertex and index arrays of one GeometryArray may take (2 GiB).

    Coordinates take 24 bytes a vertex (float64), normals 12, colours 12 or 16,
    each texture coordinate set 8, 12 or 16, each index array 4 an index; a
    constructor past the limit raises IllegalArgumentException before allocating.
    """

    _abstract = True
    _indexed = False
    _extra_args: tuple = ()
    _min_vertices, _multiple = 0, 1

    def __init__(self, vertex_count, vertex_format, *args, **kwargs):
        if type(self).__dict__.get("_abstract"):
            raise TypeError(f"{type(self).__name__} is abstract: use a concrete class (TriangleArray, ...)")
        tcs, tmap, vac, vas, tail = _overload(args, kwargs, self._extra_args, type(self).__name__)
        super().__init__()
        vc, fmt = _int(vertex_count, "vertexCount"), _int(vertex_format, "vertexFormat")
        if tcs is None and tmap is None:
            tcs, tmap = (1, [0]) if fmt & _TEXTURE else (0, None)
        tcs = _int(tcs, "texCoordSetCount")
        tmap = None if tmap is None else [_int(v, "texCoordSetMap entry") for v in tmap]
        vac = 0 if vac is None else _int(vac, "vertexAttrCount")
        vas = None if vas is None else [_int(v, "vertexAttrSizes entry") for v in vas]
        self._validate_format(vc, fmt, tcs, tmap, vac)
        self._validate_attrs(vc, fmt, vac, vas)
        self._vc, self._fmt, self._tcs, self._tmap = vc, fmt, tcs, tmap
        # the vertex attributes: their sizes (1..4 floats each), none without VERTEX_ATTRIBUTES
        self._vas = list(vas[:vac]) if fmt & VERTEX_ATTRIBUTES and vac else []
        self._cw = 4 if fmt & _WITH_ALPHA else 3
        self._tw = 2 if fmt & TEXTURE_COORDINATE_2 else 3 if fmt & TEXTURE_COORDINATE_3 else 4
        self._check_storage("vertexCount", vc, self._vertex_bytes())
        self._valid, self._iv = vc, 0
        self._init = {"coord": 0, "color": 0, "normal": 0}
        self._init_tex = [0] * (tcs if fmt & _TEXTURE else 0)
        self._init_attr = [0] * len(self._vas)
        self._data, self._refs, self._in_updater = {}, {}, False
        if not fmt & BY_REFERENCE:
            for kind, tset in self._components():
                dtype = np.float64 if kind == "coord" else np.float32
                self._data[(kind, tset)] = np.zeros((vc, self._width(kind, tset)), dtype=dtype)
        self._init_extra(*tail)
        self._validate_counts()

    def _validate_format(self, vc, fmt, tcs, tmap, vac: int = 0) -> None:
        rules = [
            (vc < 0, "vertex count < 0"),
            (tcs < 0, "texCoordSetCount < 0"),
            (vac < 0, "vertexAttrCount < 0"),
            (not fmt & COORDINATES, "vertexFormat must include COORDINATES"),
            (
                fmt & INTERLEAVED and not fmt & BY_REFERENCE,
                "INTERLEAVED flag set without setting BY_REFERENCE flag",
            ),
            (
                fmt & INTERLEAVED and fmt & VERTEX_ATTRIBUTES,
                "VERTEX_ATTRIBUTES flag must not be set in INTERLEAVED mode",
            ),
            (
                fmt & USE_COORD_INDEX_ONLY and not self._indexed,
                "USE_COORD_INDEX_ONLY bit cannot be set for non-indexed geometry",
            ),
            (
                fmt & BY_REFERENCE_INDICES and not self._indexed,
                "BY_REFERENCE_INDICES bit cannot be set for non-indexed geometry",
            ),
            (
                fmt & BY_REFERENCE_INDICES and not fmt & BY_REFERENCE,
                "BY_REFERENCE_INDICES needs the BY_REFERENCE bit",
            ),
            (
                fmt & BY_REFERENCE_INDICES and not fmt & USE_COORD_INDEX_ONLY,
                "BY_REFERENCE_INDICES needs the USE_COORD_INDEX_ONLY bit",
            ),
            (
                fmt & USE_NIO_BUFFER and not fmt & BY_REFERENCE,
                "USE_NIO_BUFFER flag set without setting BY_REFERENCE flag",
            ),
        ]
        if fmt & _TEXTURE:
            rules += [
                (tmap is None, "texCoord set mapping is not specified"),
                (tcs == 0, "must specify at least one set of texture coordinates"),
                (
                    tmap is not None and any(v >= tcs for v in tmap),
                    f"invalid texCoord set mapping {tmap}: entries must be < texCoordSetCount {tcs}",
                ),
            ]
        for bad, msg in rules:
            if bad:
                raise IllegalArgumentException(
                    f"{type(self).__name__}(vertexCount={vc}, vertexFormat={fmt:#x}): {msg}"
                )

    def _validate_attrs(self, vc, fmt, vac, vas) -> None:
        """Java3D's vertex attribute rules (``GeometryArray(vc, fmt, tcs, tcsMap, vertexAttrCount,
        vertexAttrSizes)``), after the format's."""
        if fmt & VERTEX_ATTRIBUTES:
            if vac > 0 and vas is None:
                raise TypeError(
                    f"{type(self).__name__}: vertexAttrCount {vac} needs a vertexAttrSizes array, got None "
                    "(Java: NullPointerException)"
                )
            if vac > 0 and vac != len(vas):
                msg = f"vertexAttrCount {vac} != vertexAttrSizes.length {len(vas)}"
            elif vac > 0 and any(not 1 <= size <= 4 for size in vas):
                msg = f"vertexAttrSize value out of range: {vas} (each size is 1, 2, 3 or 4)"
            elif vac == 0 and vas:
                msg = f"vertexAttrCount 0 != vertexAttrSizes.length {len(vas)}"
            else:
                return
        elif vac > 0:
            msg = f"vertexAttrCount {vac} > 0, but the VERTEX_ATTRIBUTES flag is not set"
        else:
            return
        raise IllegalArgumentException(f"{type(self).__name__}(vertexCount={vc}, vertexFormat={fmt:#x}): {msg}")

    def _init_extra(self) -> None:
        """Hook for the trailing constructor arguments (strip counts, index count)."""

    def _vertex_bytes(self) -> int:
        """Bytes the by-copy vertex arrays take (0 by reference: the caller's arrays hold the data)."""
        if self._fmt & BY_REFERENCE:
            return 0
        sizes = {"coord": 8, "color": 4, "normal": 4, "tex": 4, "attr": 4}
        return self._vc * sum(sizes[kind] * self._width(kind, tset) for kind, tset in self._components())

    def _check_storage(self, name: str, count: int, nbytes: int) -> None:
        """Refuse, before allocating, a count past Java's int or arrays past MAX_DATA_BYTES."""
        if count > _JAVA_INT_MAX:
            raise IllegalArgumentException(
                f"{type(self).__name__}: {name} {count} does not fit Java's int (max {_JAVA_INT_MAX})"
            )
        if nbytes > self.MAX_DATA_BYTES:
            raise IllegalArgumentException(
                f"{type(self).__name__}: {name} {count} needs {nbytes:,} bytes of by-copy arrays, "
                f"more than GeometryArray.MAX_DATA_BYTES = {self.MAX_DATA_BYTES:,}"
            )

    def _validate_counts(self) -> None:
        if self._vc < self._min_vertices or self._vc % self._multiple:
            rule = f">= {self._min_vertices}" + (
                f" and a multiple of {self._multiple}" if self._multiple > 1 else ""
            )
            raise IllegalArgumentException(
                f"{type(self).__name__}: illegal vertexCount {self._vc} (needs {rule})"
            )

    # -- format helpers ------------------------------------------------------
    def _has(self, kind: str) -> bool:
        if kind == "attr":
            return bool(self._vas)
        return bool(
            self._fmt & {"coord": COORDINATES, "color": _COLOR, "normal": NORMALS, "tex": _TEXTURE}[kind]
        )

    def _width(self, kind: str, tset: int = 0) -> int:
        """Values per element: 3 for coordinates and normals, the format's for colours and texture
        coordinates, vertexAttrSizes[tset] for vertex attribute ``tset``."""
        if kind == "attr":
            return self._vas[tset]
        return {"coord": 3, "normal": 3, "color": self._cw, "tex": self._tw}[kind]

    def _components(self):
        """``(kind, set)`` of every per-vertex array: the coordinates, colours, normals, each texture
        coordinate set, each vertex attribute (``("attr", vertexAttrNum)``)."""
        comps = [("coord", 0)] + [(k, 0) for k in ("color", "normal") if self._has(k)]
        comps += [("tex", s) for s in range(self._tcs)] if self._has("tex") else []
        return comps + [("attr", a) for a in range(len(self._vas))]

    def _initial(self, kind: str, tset: int) -> int:
        if kind == "attr":
            return self._init_attr[tset]
        return self._init_tex[tset] if kind == "tex" else self._init[kind]

    def _fail(self, exc, what: str, msg: str):
        return exc(f"{describe(self)}: {what}: {msg}")

    def _check_present(self, kind: str, tset: int, what: str) -> None:
        if kind != "coord" and not self._has(kind):
            raise self._fail(
                IndexError, what, f"GeometryArray {_MISSING[kind]} (vertexFormat {self._fmt:#x})"
            )
        if kind == "tex" and not (isinstance(tset, (int, np.integer)) and 0 <= tset < self._tcs):
            raise self._fail(IndexError, what, f"texCoordSet {tset!r} is out of range 0..{self._tcs - 1}")
        if kind == "attr" and not (
            isinstance(tset, (int, np.integer)) and not isinstance(tset, bool) and 0 <= tset < len(self._vas)
        ):
            raise self._fail(
                IndexError, what, f"vertexAttrNum {tset!r} is out of range 0..{len(self._vas) - 1}"
            )

    def _check_range(self, start, m: int, limit: int, what: str, noun: str = "vertex") -> int:
        start = _int(start, f"{what}: index")
        if start < 0 or start + m > limit or (m == 0 and start > limit):
            span = f"index {start}" if m <= 1 else f"indices {start}..{start + m - 1}"
            raise self._fail(IndexError, what, f"{noun} {span} out of range 0..{limit - 1}")
        return start

    def _arity_check(self, kind: str, arity: int, what: str, tset: int = 0) -> None:
        w = self._width(kind, tset)
        if arity == w:
            return
        if kind == "attr":
            raise self._fail(
                IllegalStateException, what,
                f"vertexAttrSize invalid for this method: vertex attribute {tset} has size {w}, "
                f"got a {arity}-component tuple",
            )
        if kind == "color":
            raise self._fail(IllegalStateException, what, f"must be in COLOR_{arity} mode to use this method")
        if kind == "tex":
            raise self._fail(
                IllegalStateException, what, f"must be in TEXTURE_COORDINATE_{arity} mode to use this method"
            )
        raise self._fail(TypeError, what, f"expected a 3-component tuple, got {arity} components")

    def _data_changed(self) -> None:
        if not self._in_updater:
            self._geometry_changed()

    # -- counts, format ------------------------------------------------------
    def get_vertex_count(self) -> int:
        """Number of vertices (ALLOW_COUNT_READ)."""
        self._check_cap(self.ALLOW_COUNT_READ, "getVertexCount")
        return self._vc

    def get_vertex_format(self) -> int:
        """The vertex format mask (ALLOW_FORMAT_READ)."""
        self._check_cap(self.ALLOW_FORMAT_READ, "getVertexFormat")
        return self._fmt

    def get_tex_coord_set_count(self) -> int:
        return self._tcs

    def get_tex_coord_set_map_length(self) -> int:
        return len(self._tmap or ())

    def get_tex_coord_set_map(self, out=None) -> list:
        """Copy of texCoordSetMap; fills ``out`` when given."""
        tmap = list(self._tmap or ())
        if out is None:
            return tmap
        out[: len(tmap)] = tmap
        return out

    def get_vertex_attr_count(self) -> int:
        """Number of vertex attributes (0 without VERTEX_ATTRIBUTES); no capability needed (Java3D)."""
        return len(self._vas)

    def get_vertex_attr_sizes(self, out=None) -> list:
        """Copy of vertexAttrSizes (each 1..4); fills ``out`` (Java's ``int[]``) when given."""
        sizes = list(self._vas)
        if out is None:
            return sizes
        out[: len(sizes)] = sizes
        return out

    def get_valid_vertex_count(self) -> int:
        """Vertices actually used (ALLOW_COUNT_READ); the strip-count sum for strip arrays."""
        self._check_cap(self.ALLOW_COUNT_READ, "getValidVertexCount")
        return self._valid

    def set_valid_vertex_count(self, valid_vertex_count: int) -> None:
        """Set the valid vertex count (ALLOW_COUNT_WRITE); each initial index + count must fit."""
        self._check_cap(self.ALLOW_COUNT_WRITE, "setValidVertexCount")
        n = _int(valid_vertex_count, "validVertexCount")
        if n < 0:
            raise self._fail(
                IllegalArgumentException, "setValidVertexCount", "validVertexCount should be >= 0"
            )
        self._check_fits(n, "setValidVertexCount")
        self._valid = n
        self._data_changed()

    def _check_fits(self, n: int, what: str) -> None:
        """Java's initial*Index + validVertexCount <= vertexCount rules, and by-ref array lengths."""
        if self._iv + n > self._vc:
            raise self._fail(
                IllegalArgumentException,
                what,
                f"initial vertex index {self._iv} + valid vertex count {n} > vertex count {self._vc}",
            )
        if self._fmt & BY_REFERENCE and not self._fmt & INTERLEAVED:
            for kind, tset in self._components():
                self._check_initial(kind, tset, self._initial(kind, tset), n, what)

    def _check_initial(self, kind, tset, initial, n, what) -> None:
        if initial + n > self._vc:
            raise self._fail(
                IllegalArgumentException,
                what,
                f"initial {_NOUN[kind]} index {initial} + valid vertex count {n} > vertex count {self._vc}",
            )
        rows = self._ref_rows(kind, tset)
        if rows is not None and len(rows) < initial + n:
            raise self._fail(
                IndexError,
                what,
                f"referenced {_NOUN[kind]} array holds {len(rows)} elements, {initial + n} needed",
            )

    def get_initial_vertex_index(self) -> int:
        self._check_cap(self.ALLOW_COUNT_READ, "getInitialVertexIndex")
        return self._iv

    def set_initial_vertex_index(self, initial_vertex_index: int) -> None:
        """First vertex used (ALLOW_COUNT_WRITE); not in BY_REFERENCE (non-interleaved) mode."""
        what = "setInitialVertexIndex"
        self._check_cap(self.ALLOW_COUNT_WRITE, what)
        i = _int(initial_vertex_index, "initialVertexIndex")
        if i < 0:
            raise self._fail(IllegalArgumentException, what, "initial index < 0")
        if self._fmt & BY_REFERENCE and not self._fmt & INTERLEAVED:
            raise self._fail(
                IllegalStateException, what, "must not be in BY_REFERENCE mode to use this method"
            )
        if i + self._valid > self._vc:
            raise self._fail(
                IllegalArgumentException,
                what,
                f"initial vertex index {i} + valid vertex count {self._valid} > vertex count {self._vc}",
            )
        self._iv = i
        self._data_changed()

    def _set_initial(self, kind: str, tset: int, value, what: str) -> None:
        self._check_cap(self.ALLOW_COUNT_WRITE, what)
        i = _int(value, what)
        if i < 0:
            raise self._fail(IllegalArgumentException, what, "initial index < 0")
        if not self._fmt & BY_REFERENCE:
            raise self._fail(IllegalStateException, what, "must be in BY_REFERENCE mode to use this method")
        if self._fmt & INTERLEAVED:
            raise self._fail(
                IllegalStateException, what, "cannot access individual array references in INTERLEAVED mode"
            )
        if kind != "coord":
            self._check_present(kind, tset, what)
        self._check_initial(kind, tset, i, self._valid, what)
        if kind == "tex":
            self._init_tex[tset] = i
        elif kind == "attr":
            self._init_attr[tset] = i
        else:
            self._init[kind] = i
        self._data_changed()

    def _get_initial(self, kind: str, tset: int, what: str) -> int:
        self._check_cap(self.ALLOW_COUNT_READ, what)
        if kind in ("tex", "attr"):
            self._check_present(kind, tset, what)
        return self._initial(kind, tset)

    def set_initial_coord_index(self, initial_coord_index: int) -> None:
        """First referenced coordinate used (BY_REFERENCE only)."""
        self._set_initial("coord", 0, initial_coord_index, "setInitialCoordIndex")

    def get_initial_coord_index(self) -> int:
        return self._get_initial("coord", 0, "getInitialCoordIndex")

    def set_initial_color_index(self, initial_color_index: int) -> None:
        self._set_initial("color", 0, initial_color_index, "setInitialColorIndex")

    def get_initial_color_index(self) -> int:
        return self._get_initial("color", 0, "getInitialColorIndex")

    def set_initial_normal_index(self, initial_normal_index: int) -> None:
        self._set_initial("normal", 0, initial_normal_index, "setInitialNormalIndex")

    def get_initial_normal_index(self) -> int:
        return self._get_initial("normal", 0, "getInitialNormalIndex")

    def set_initial_tex_coord_index(self, tex_coord_set: int, initial_tex_coord_index: int) -> None:
        self._set_initial("tex", tex_coord_set, initial_tex_coord_index, "setInitialTexCoordIndex")

    def get_initial_tex_coord_index(self, tex_coord_set: int) -> int:
        return self._get_initial("tex", tex_coord_set, "getInitialTexCoordIndex")

    def set_initial_vertex_attr_index(self, vertex_attr_num: int, initial_vertex_attr_index: int) -> None:
        """First referenced element of vertex attribute ``vertex_attr_num`` used (BY_REFERENCE, not
        INTERLEAVED; ALLOW_COUNT_WRITE).  IndexError for a vertexAttrNum out of range (Java's
        ArrayIndexOutOfBoundsException)."""
        self._set_initial("attr", vertex_attr_num, initial_vertex_attr_index, "setInitialVertexAttrIndex")

    def get_initial_vertex_attr_index(self, vertex_attr_num: int) -> int:
        return self._get_initial("attr", vertex_attr_num, "getInitialVertexAttrIndex")

    # -- by-copy data ----------------------------------------------------------
    def _copy_store(self, kind: str, tset: int, write: bool, what: str) -> np.ndarray:
        self._check_cap(_CAPS[kind][1 if write else 0], what)
        if self._fmt & BY_REFERENCE:
            raise self._fail(IllegalStateException, what, "cannot directly access data in BY_REFERENCE mode")
        self._check_present(kind, tset, what)
        return self._data[(kind, tset)]

    def _set(self, kind, tset, index, data, start, length, what, single=False) -> None:
        store = self._copy_store(kind, tset, True, what)
        rows = _parse(data, self._width(kind, tset), lambda a: self._arity_check(kind, a, what, tset))
        if single:
            if len(rows) == 0:
                raise self._fail(
                    IndexError, what, f"a {_NOUN[kind]} needs {self._width(kind, tset)} values, got {data!r}"
                )
            rows = rows[:1]
        elif start or length is not None:
            start = _int(start, f"{what}: start")
            length = len(rows) - start if length is None else _int(length, f"{what}: length")
            if start < 0 or length < 0 or start + length > len(rows):
                raise self._fail(
                    IndexError,
                    what,
                    f"source range {start}..{start + length - 1} is outside the {len(rows)} elements given",
                )
            rows = rows[start : start + length]
        index = self._check_range(index, len(rows), self._vc, what)
        noun = self._element_noun(kind, tset)
        check_finite_rows(rows, f"{describe(self)}: {what}", noun, index, float32=True)
        store[index : index + len(rows)] = rows
        self._data_changed()

    def _element_noun(self, kind: str, tset: int) -> str:
        """How messages name one element: ``normal of vertex``, ``texture coordinate (set 1) of vertex``."""
        noun = _NOUN[kind] + (f" (set {tset})" if kind == "tex" and self._tcs > 1 else "")
        noun += f" {tset}" if kind == "attr" else ""
        return f"{noun} of vertex"

    def _set1(self, kind: str, index, value: tuple, what: str) -> None:
        """One element from ``(obj,)`` or separate floats ``(x, y, z)``."""
        self._set(kind, 0, index, value[0] if len(value) == 1 else value, 0, None, what, single=True)

    def _get(self, kind, tset, index, out, what, single=False):
        store = self._copy_store(kind, tset, False, what)
        index = self._check_range(index, 1 if single else 0, self._vc, what)
        check = lambda a: self._arity_check(kind, a, what, tset)
        return _fill(
            out, store[index : index + 1] if single else store[index:], self._width(kind, tset), single, check
        )

    def set_coordinate(self, index: int, *coordinate) -> None:
        """Set one coordinate: Point3f/Point3d, 3 floats, or a sequence (first 3 used)."""
        self._set1("coord", index, coordinate, "setCoordinate")

    def set_coordinates(self, index: int, coordinates, start: int = 0, length: int | None = None) -> None:
        """Set coordinates from ``index`` (flat floats, points, (n, 3) array); optional source range."""
        self._set("coord", 0, index, coordinates, start, length, "setCoordinates")

    def get_coordinate(self, index: int, out=None):
        """One coordinate: fills and returns ``out`` (tuple, list, ndarray), else a (3,) float64 array."""
        return self._get("coord", 0, index, out, "getCoordinate", single=True)

    def get_coordinates(self, index: int, out=None):
        """Coordinates from ``index``: fills ``out`` (as many as fit) or returns an (n, 3) float64 copy."""
        return self._get("coord", 0, index, out, "getCoordinates")

    def set_color(self, index: int, *color) -> None:
        """Set one color: Color3f (COLOR_3) / Color4f (COLOR_4), 3|4 floats or a sequence."""
        self._set1("color", index, color, "setColor")

    def set_colors(self, index: int, colors, start: int = 0, length: int | None = None) -> None:
        self._set("color", 0, index, colors, start, length, "setColors")

    def get_color(self, index: int, out=None):
        return self._get("color", 0, index, out, "getColor", single=True)

    def get_colors(self, index: int, out=None):
        return self._get("color", 0, index, out, "getColors")

    def set_normal(self, index: int, *normal) -> None:
        """Set one normal: Vector3f, 3 floats, or a sequence."""
        self._set1("normal", index, normal, "setNormal")

    def set_normals(self, index: int, normals, start: int = 0, length: int | None = None) -> None:
        self._set("normal", 0, index, normals, start, length, "setNormals")

    def get_normal(self, index: int, out=None):
        return self._get("normal", 0, index, out, "getNormal", single=True)

    def get_normals(self, index: int, out=None):
        return self._get("normal", 0, index, out, "getNormals")

    def set_texture_coordinate(self, *args) -> None:
        """``(texCoordSet, index, texCoord)``, or Java's deprecated ``(index, texCoord)`` for set 0."""
        tset, index, value = _with_set(args, 3, "setTextureCoordinate")
        self._set("tex", tset, index, value, 0, None, "setTextureCoordinate", single=True)

    def set_texture_coordinates(self, *args) -> None:
        """``(texCoordSet, index, texCoords[, start, length])``, or deprecated ``(index, texCoords, ...)``."""
        if len(args) > 1 and not _is_number(args[1]):
            args = (0, *args)
        if len(args) not in (3, 5):
            raise TypeError(
                f"{describe(self)}: setTextureCoordinates takes (texCoordSet, index, texCoords"
                f"[, start, length]) or (index, texCoords[, start, length]); got {len(args)} arguments"
            )
        start, length = args[3:] if len(args) == 5 else (0, None)
        self._set("tex", args[0], args[1], args[2], start, length, "setTextureCoordinates")

    @staticmethod
    def _tex_get_args(args):
        if not 1 <= len(args) <= 3:
            raise TypeError(f"takes (texCoordSet, index[, out]) or (index[, out]), got {len(args)} arguments")
        if len(args) >= 2 and _is_number(args[1]):
            return (*args, None)[:3]
        return (0, *args, None)[:3]

    def get_texture_coordinate(self, *args):
        """``(texCoordSet, index[, out])`` or deprecated ``(index[, out])`` for set 0."""
        tset, index, out = self._tex_get_args(args)
        return self._get("tex", tset, index, out, "getTextureCoordinate", single=True)

    def get_texture_coordinates(self, *args):
        """``(texCoordSet, index[, out])`` or deprecated ``(index[, out])`` for set 0."""
        tset, index, out = self._tex_get_args(args)
        return self._get("tex", tset, index, out, "getTextureCoordinates")

    # vertex attributes (VERTEX_ATTRIBUTES): attribute vertexAttrNum has vertexAttrSizes[vertexAttrNum] floats
    def set_vertex_attr(self, vertex_attr_num: int, index: int, vertex_attr) -> None:
        """Set one vertex attribute (ALLOW_VERTEX_ATTR_WRITE): Java's ``float[]`` (its first ``size``
        values are used) or a Point2f / Point3f / Point4f of the attribute's size (else
        IllegalStateException, as Java3D).  IndexError for an index or vertexAttrNum out of range, or
        fewer than ``size`` values."""
        self._set("attr", vertex_attr_num, index, vertex_attr, 0, None, "setVertexAttr", single=True)

    def set_vertex_attrs(self, vertex_attr_num: int, index: int, vertex_attrs, start: int = 0,
                         length: int | None = None) -> None:
        """Set vertex attributes from ``index``: flat floats (``len // size`` attributes), an array of
        Point2f/3f/4f, or an ``(n, size)`` array; ``start`` / ``length`` pick a range of the source
        (in attributes), as Java's 5-argument forms."""
        self._set("attr", vertex_attr_num, index, vertex_attrs, start, length, "setVertexAttrs")

    def get_vertex_attr(self, vertex_attr_num: int, index: int, out=None):
        """One vertex attribute (ALLOW_VERTEX_ATTR_READ): fills and returns ``out`` (a float list, a
        Point2f/3f/4f of the attribute's size, an ndarray), else a ``(size,)`` float32 array."""
        return self._get("attr", vertex_attr_num, index, out, "getVertexAttr", single=True)

    def get_vertex_attrs(self, vertex_attr_num: int, index: int, out=None):
        """Vertex attributes from ``index``: fills ``out`` (as many as fit) or returns an ``(n, size)``
        float32 copy."""
        return self._get("attr", vertex_attr_num, index, out, "getVertexAttrs")

    # -- by-reference data -----------------------------------------------------
    def _ref_mode(self, what: str, buffer: bool = False, interleaved: bool = False) -> None:
        """IllegalStateException unless the format allows this reference: BY_REFERENCE, with USE_NIO_BUFFER
        for the ``*RefBuffer`` forms (``buffer``) and without it for the arrays, and INTERLEAVED for the
        interleaved array (``interleaved``) and not for the others."""
        if not self._fmt & BY_REFERENCE:
            raise self._fail(IllegalStateException, what, "must be in BY_REFERENCE mode to use this method")
        if buffer and not self._fmt & USE_NIO_BUFFER:
            raise self._fail(IllegalStateException, what, "must be in USE_NIO_BUFFER mode to use this method")
        if not buffer and self._fmt & USE_NIO_BUFFER:
            raise self._fail(
                IllegalStateException, what, "must not be in USE_NIO_BUFFER mode to use this method"
            )
        if interleaved and not self._fmt & INTERLEAVED:
            raise self._fail(IllegalStateException, what, "must be in INTERLEAVED mode to use this method")
        if not interleaved and self._fmt & INTERLEAVED:
            raise self._fail(
                IllegalStateException, what, "cannot access individual array references in INTERLEAVED mode"
            )

    def _ref_need(self, kind: str, tset: int) -> int:
        """Elements a reference must hold: initial index + validVertexCount (indexed: max index + 1)."""
        return self._initial(kind, tset) + self._valid

    def _set_ref(self, kind: str, tset: int, variant: str, data, what: str) -> None:
        self._check_cap(self.ALLOW_REF_DATA_WRITE, what)
        self._ref_mode(what, buffer=variant == "buffer")
        if kind in ("tex", "attr"):
            self._check_present(kind, tset, what)
        elif kind != "coord" and not self._has(kind):
            bits = "None of the COLOR bits are set" if kind == "color" else "NORMALS bit is not set"
            raise self._fail(IllegalStateException, what, f"{bits} in vertexFormat")
        if data is not None:
            if any(self._refs.get((kind, tset, v)) is not None for v in _VARIANTS[kind] if v != variant):
                raise self._fail(IllegalArgumentException, what, "array reference is already non-null")
            self._check_ref_form(kind, variant, data, what)
            flat = _ref_flat(data, variant)
            need = self._width(kind, tset) * self._ref_need(kind, tset)
            if flat.size < need:
                raise self._fail(
                    IndexError,
                    what,
                    f"{_NOUN[kind]} array length {flat.size} is too small: {need} values needed",
                )
            if variant not in _BYTE_VARIANTS and not (variant == "buffer" and data._is_bytes()):
                rows = _chunk(flat, self._width(kind, tset))
                label = f"{describe(self)}: {what}"
                check_finite_rows(rows, label, f"{_NOUN[kind]} array element", float32=True)
        self._refs[(kind, tset, variant)] = data
        self._data_changed()

    def _check_ref_form(self, kind: str, variant: str, data, what: str) -> None:
        """The tuple arrays must match the format's width (Color3f with COLOR_3, TexCoord2f with
        TEXTURE_COORDINATE_2, ...: IllegalArgumentException otherwise); a buffer must be a J3DBuffer."""
        if variant == "buffer":
            if not isinstance(data, J3DBuffer) or data.get_buffer() is None:
                raise self._fail(TypeError, what, f"takes a J3DBuffer wrapping an array, got {data!r}")
            if data._is_bytes() and kind != "color":
                raise self._fail(IllegalArgumentException, what, f"a {_NOUN[kind]} buffer must hold floats")
            return
        if variant[0].isdigit() and int(variant[0]) != self._width(kind):
            raise self._fail(
                IllegalArgumentException, what,
                f"{variant[0]}-component elements, but the vertex format has {self._width(kind)} per "
                f"{_NOUN[kind]}",
            )
        if variant[0].isdigit():
            try:
                _ref_flat(data, variant)
            except (TypeError, ValueError) as exc:
                raise self._fail(TypeError, what, f"takes an array of vecmath tuples: {exc}") from exc

    def _get_ref(self, kind: str, tset: int, variant: str, what: str):
        if self.is_live_or_compiled() and not self.get_capability(self._J3D_1_2_ALLOW_REF_DATA_READ):
            self._check_cap(self.ALLOW_REF_DATA_READ, what)
        self._ref_mode(what, buffer=variant == "buffer")
        if kind in ("tex", "attr"):
            self._check_present(kind, tset, what)
        return self._refs.get((kind, tset, variant))

    def _ref_rows(self, kind: str, tset: int):
        """The referenced data as ``(m, width)`` rows (a view where possible), or None."""
        for variant in _VARIANTS[kind]:
            data = self._refs.get((kind, tset, variant))
            if data is not None:
                return _chunk(_ref_flat(data, variant), self._width(kind, tset))
        return None

    def set_coord_ref_float(self, coords) -> None:
        """Reference 3n floats (no copy for a float32 ndarray); None clears the reference."""
        self._set_ref("coord", 0, "float", coords, "setCoordRefFloat")

    def get_coord_ref_float(self):
        return self._get_ref("coord", 0, "float", "getCoordRefFloat")

    def set_coord_ref_double(self, coords) -> None:
        """Reference 3n doubles (no copy for a float64 ndarray)."""
        self._set_ref("coord", 0, "double", coords, "setCoordRefDouble")

    def get_coord_ref_double(self):
        return self._get_ref("coord", 0, "double", "getCoordRefDouble")

    def set_color_ref_float(self, colors) -> None:
        """Reference 3n or 4n floats (no copy for a float32 ndarray)."""
        self._set_ref("color", 0, "float", colors, "setColorRefFloat")

    def get_color_ref_float(self):
        return self._get_ref("color", 0, "float", "getColorRefFloat")

    def set_color_ref_byte(self, colors) -> None:
        """Reference 3n or 4n unsigned bytes (bytes, bytearray, or an int8/uint8 array)."""
        self._set_ref("color", 0, "byte", colors, "setColorRefByte")

    def get_color_ref_byte(self):
        return self._get_ref("color", 0, "byte", "getColorRefByte")

    def set_normal_ref_float(self, normals) -> None:
        self._set_ref("normal", 0, "float", normals, "setNormalRefFloat")

    def get_normal_ref_float(self):
        return self._get_ref("normal", 0, "float", "getNormalRefFloat")

    def set_tex_coord_ref_float(self, tex_coord_set: int, tex_coords) -> None:
        self._set_ref("tex", tex_coord_set, "float", tex_coords, "setTexCoordRefFloat")

    def get_tex_coord_ref_float(self, tex_coord_set: int):
        return self._get_ref("tex", tex_coord_set, "float", "getTexCoordRefFloat")

    # the arrays of vecmath tuples (Point3f[] ...), read each time the geometry is drawn
    def set_coord_ref3f(self, coords) -> None:
        """Reference an array of Point3f (None clears it)."""
        self._set_ref("coord", 0, "3f", coords, "setCoordRef3f")

    def get_coord_ref3f(self):
        return self._get_ref("coord", 0, "3f", "getCoordRef3f")

    def set_coord_ref3d(self, coords) -> None:
        """Reference an array of Point3d (None clears it)."""
        self._set_ref("coord", 0, "3d", coords, "setCoordRef3d")

    def get_coord_ref3d(self):
        return self._get_ref("coord", 0, "3d", "getCoordRef3d")

    def set_color_ref3f(self, colors) -> None:
        """Reference an array of Color3f (a COLOR_3 format)."""
        self._set_ref("color", 0, "3f", colors, "setColorRef3f")

    def get_color_ref3f(self):
        return self._get_ref("color", 0, "3f", "getColorRef3f")

    def set_color_ref4f(self, colors) -> None:
        """Reference an array of Color4f (a COLOR_4 format)."""
        self._set_ref("color", 0, "4f", colors, "setColorRef4f")

    def get_color_ref4f(self):
        return self._get_ref("color", 0, "4f", "getColorRef4f")

    def set_color_ref3b(self, colors) -> None:
        """Reference an array of byte colours (a COLOR_3 format): Java's Color3b[]; here any sequence of
        (r, g, b) values 0..255 (the package has no Color3b class)."""
        self._set_ref("color", 0, "3b", colors, "setColorRef3b")

    def get_color_ref3b(self):
        return self._get_ref("color", 0, "3b", "getColorRef3b")

    def set_color_ref4b(self, colors) -> None:
        """Reference an array of (r, g, b, a) byte colours 0..255 (a COLOR_4 format; Java's Color4b[])."""
        self._set_ref("color", 0, "4b", colors, "setColorRef4b")

    def get_color_ref4b(self):
        return self._get_ref("color", 0, "4b", "getColorRef4b")

    def set_normal_ref3f(self, normals) -> None:
        """Reference an array of Vector3f."""
        self._set_ref("normal", 0, "3f", normals, "setNormalRef3f")

    def get_normal_ref3f(self):
        return self._get_ref("normal", 0, "3f", "getNormalRef3f")

    def set_tex_coord_ref2f(self, tex_coord_set: int, tex_coords) -> None:
        """Reference an array of TexCoord2f for set ``tex_coord_set`` (a TEXTURE_COORDINATE_2 format)."""
        self._set_ref("tex", tex_coord_set, "2f", tex_coords, "setTexCoordRef2f")

    def get_tex_coord_ref2f(self, tex_coord_set: int):
        return self._get_ref("tex", tex_coord_set, "2f", "getTexCoordRef2f")

    def set_tex_coord_ref3f(self, tex_coord_set: int, tex_coords) -> None:
        """Reference an array of TexCoord3f for set ``tex_coord_set`` (a TEXTURE_COORDINATE_3 format)."""
        self._set_ref("tex", tex_coord_set, "3f", tex_coords, "setTexCoordRef3f")

    def get_tex_coord_ref3f(self, tex_coord_set: int):
        return self._get_ref("tex", tex_coord_set, "3f", "getTexCoordRef3f")

    # NIO buffers (USE_NIO_BUFFER): a J3DBuffer wrapping a numpy array or a buffer
    def set_coord_ref_buffer(self, coords: J3DBuffer | None) -> None:
        """Reference a J3DBuffer of 3n floats or doubles (USE_NIO_BUFFER)."""
        self._set_ref("coord", 0, "buffer", coords, "setCoordRefBuffer")

    def get_coord_ref_buffer(self):
        return self._get_ref("coord", 0, "buffer", "getCoordRefBuffer")

    def set_color_ref_buffer(self, colors: J3DBuffer | None) -> None:
        """Reference a J3DBuffer of 3n or 4n floats, or of bytes (uint8/int8: 0..255)."""
        self._set_ref("color", 0, "buffer", colors, "setColorRefBuffer")

    def get_color_ref_buffer(self):
        return self._get_ref("color", 0, "buffer", "getColorRefBuffer")

    def set_normal_ref_buffer(self, normals: J3DBuffer | None) -> None:
        self._set_ref("normal", 0, "buffer", normals, "setNormalRefBuffer")

    def get_normal_ref_buffer(self):
        return self._get_ref("normal", 0, "buffer", "getNormalRefBuffer")

    def set_tex_coord_ref_buffer(self, tex_coord_set: int, tex_coords: J3DBuffer | None) -> None:
        self._set_ref("tex", tex_coord_set, "buffer", tex_coords, "setTexCoordRefBuffer")

    def get_tex_coord_ref_buffer(self, tex_coord_set: int):
        return self._get_ref("tex", tex_coord_set, "buffer", "getTexCoordRefBuffer")

    # vertex attributes by reference: ``size * n`` floats per attribute, as an array or a J3DBuffer
    def set_vertex_attr_ref_float(self, vertex_attr_num: int, vertex_attrs) -> None:
        """Reference ``size * n`` floats for vertex attribute ``vertex_attr_num`` (no copy for a float32
        ndarray; None clears it, and a geometry with a cleared attribute draws nothing, as Java3D)."""
        self._set_ref("attr", vertex_attr_num, "float", vertex_attrs, "setVertexAttrRefFloat")

    def get_vertex_attr_ref_float(self, vertex_attr_num: int):
        return self._get_ref("attr", vertex_attr_num, "float", "getVertexAttrRefFloat")

    def set_vertex_attr_ref_buffer(self, vertex_attr_num: int, vertex_attrs: J3DBuffer | None) -> None:
        """Reference a J3DBuffer of ``size * n`` floats (USE_NIO_BUFFER; a buffer of bytes is
        IllegalArgumentException, as Java3D's FloatBuffer rule)."""
        self._set_ref("attr", vertex_attr_num, "buffer", vertex_attrs, "setVertexAttrRefBuffer")

    def get_vertex_attr_ref_buffer(self, vertex_attr_num: int):
        return self._get_ref("attr", vertex_attr_num, "buffer", "getVertexAttrRefBuffer")

    # INTERLEAVED: one array of per-vertex records
    def _stride(self) -> int:
        """Floats per vertex in the interleaved array: every texture coordinate set, the colour, the normal,
        the coordinate, in that order (Java3D's interleaved layout)."""
        return (self._tcs * self._tw if self._has("tex") else 0) + (self._cw if self._has("color") else 0) + (
            3 if self._has("normal") else 0) + 3

    def _offset(self, kind: str, tset: int) -> int:
        tex = self._tcs * self._tw if self._has("tex") else 0
        color = self._cw if self._has("color") else 0
        normal = 3 if self._has("normal") else 0
        return {"tex": tset * self._tw, "color": tex, "normal": tex + color, "coord": tex + color + normal}[kind]

    def _set_interleaved(self, data, variant: str, what: str) -> None:
        self._check_cap(self.ALLOW_REF_DATA_WRITE, what)
        self._ref_mode(what, buffer=variant == "buffer", interleaved=True)
        if data is not None:
            if variant == "buffer" and (not isinstance(data, J3DBuffer) or data.get_buffer() is None):
                raise self._fail(TypeError, what, f"takes a J3DBuffer wrapping an array, got {data!r}")
            if variant == "buffer" and data._is_bytes():
                raise self._fail(IllegalArgumentException, what, "the interleaved buffer must hold floats")
            flat = _ref_flat(data, "float" if variant == "float" else "buffer")
            need = self._stride() * (self._iv + self._valid)
            if flat.size < need:
                raise self._fail(
                    IndexError, what,
                    f"interleaved array length {flat.size} is too small: {need} values needed "
                    f"({self._stride()} per vertex, initialVertexIndex {self._iv} + validVertexCount {self._valid})",
                )
            check_finite_rows(_chunk(flat, self._stride()), f"{describe(self)}: {what}", "interleaved array element",
                              float32=True)
        self._refs[("interleaved", 0, variant)] = data
        self._data_changed()

    def set_interleaved_vertices(self, vertex_data) -> None:
        """Reference the interleaved array (BY_REFERENCE | INTERLEAVED): per vertex, the texture
        coordinates of every set, the colour, the normal, then the coordinate, as floats."""
        self._set_interleaved(vertex_data, "float", "setInterleavedVertices")

    def get_interleaved_vertices(self):
        if self.is_live_or_compiled() and not self.get_capability(self._J3D_1_2_ALLOW_REF_DATA_READ):
            self._check_cap(self.ALLOW_REF_DATA_READ, "getInterleavedVertices")
        self._ref_mode("getInterleavedVertices", interleaved=True)
        return self._refs.get(("interleaved", 0, "float"))

    def set_interleaved_vertex_buffer(self, vertex_data: J3DBuffer | None) -> None:
        """The interleaved records in a J3DBuffer of floats (BY_REFERENCE | INTERLEAVED | USE_NIO_BUFFER)."""
        self._set_interleaved(vertex_data, "buffer", "setInterleavedVertexBuffer")

    def get_interleaved_vertex_buffer(self):
        if self.is_live_or_compiled() and not self.get_capability(self._J3D_1_2_ALLOW_REF_DATA_READ):
            self._check_cap(self.ALLOW_REF_DATA_READ, "getInterleavedVertexBuffer")
        self._ref_mode("getInterleavedVertexBuffer", buffer=True, interleaved=True)
        return self._refs.get(("interleaved", 0, "buffer"))

    def _interleaved_rows(self, kind: str, tset: int):
        """The ``kind`` columns of the interleaved records, ``(m, width)`` (a view), or None."""
        data = self._refs.get(("interleaved", 0, "buffer" if self._fmt & USE_NIO_BUFFER else "float"))
        if data is None:
            return None
        records = _chunk(_ref_flat(data, "buffer" if self._fmt & USE_NIO_BUFFER else "float"), self._stride())
        start = self._offset(kind, tset)
        return records[:, start : start + self._width(kind, tset)]

    def update_data(self, updater) -> None:
        """Run ``updater.update_data(self)`` / ``updater.updateData(self)`` / ``updater(self)``, then notify.

        Needs ALLOW_REF_DATA_WRITE when BY_REFERENCE and live/compiled.  Bumps
        ``revision`` once and invalidates the cached bounds afterwards.

        Raises
        ------
        IllegalArgumentException
            BY_REFERENCE only: when, after the updater ran, a referenced array
            holds a NaN or an infinity; the message names the array
            (``setNormalRefFloat`` ...) and its first bad element.  The array
            is the caller's and stays as the updater left it, but the geometry
            is not marked changed (``revision`` and the bounds stay), so
            renderers keep drawing the last data that passed; fix the array
            and call ``update_data`` again.  Java3D does not check.
        """
        fn = getattr(updater, "update_data", None) or getattr(updater, "updateData", None)
        if fn is None and callable(updater):
            fn = updater
        if fn is None:
            raise TypeError(
                f"{describe(self)}: updateData needs a GeometryUpdater or a callable, got {updater!r}"
            )
        if self._fmt & BY_REFERENCE:
            self._check_cap(self.ALLOW_REF_DATA_WRITE, "updateData")
        self._in_updater = True
        try:
            fn(self)
        except BaseException:
            self._in_updater = False
            self._geometry_changed()
            raise
        self._in_updater = False
        if self._fmt & BY_REFERENCE:
            self._check_refs_finite("updateData")
        self._geometry_changed()

    def _check_refs_finite(self, what: str) -> None:
        """IllegalArgumentException naming the first referenced array holding a NaN or an infinity."""
        for kind, tset in self._components():
            for variant in _VARIANTS[kind]:
                data = self._refs.get((kind, tset, variant))
                if data is None or variant in _BYTE_VARIANTS or (variant == "buffer" and data._is_bytes()):
                    continue
                setter = f"set{_REF_NAME[kind]}Ref{_VARIANT_NAME[variant]}" + (
                    f"({tset})" if kind in ("tex", "attr") else "")
                rows = _chunk(_ref_flat(data, variant), self._width(kind, tset))
                label = f"{describe(self)}: {what}: the array of {setter}"
                check_finite_rows(rows, label, f"{_NOUN[kind]} array element", float32=True)
        for variant, setter in (("float", "setInterleavedVertices"), ("buffer", "setInterleavedVertexBuffer")):
            data = self._refs.get(("interleaved", 0, variant))
            if data is not None:
                rows = _chunk(_ref_flat(data, variant), self._stride())
                label = f"{describe(self)}: {what}: the array of {setter}"
                check_finite_rows(rows, label, "interleaved array element", float32=True)

    # -- renderer interface ----------------------------------------------------
    def _source_rows(self, kind: str, tset: int):
        if self._fmt & INTERLEAVED:
            return self._interleaved_rows(kind, tset)
        if self._fmt & BY_REFERENCE:
            return self._ref_rows(kind, tset)
        return self._data[(kind, tset)]

    def _count(self) -> int:
        return self._valid

    def _is_null(self) -> bool:
        return any(self._source_rows(k, t) is None for k, t in self._components())

    def _draw_count(self) -> int:
        """Number of expanded vertices (0 for null by-reference geometry)."""
        return 0 if self._is_null() else self._count()

    def _pick(self, kind: str, tset: int, rows: np.ndarray) -> np.ndarray:
        byref = self._fmt & BY_REFERENCE and not self._fmt & INTERLEAVED
        start, n = (self._initial(kind, tset) if byref else self._iv), self._valid
        picked = rows[start : start + n]
        if len(picked) < n:
            raise self._fail(
                IndexError,
                "expand",
                f"referenced {_NOUN[kind]} array holds {len(rows)} elements, {start + n} needed",
            )
        return picked

    def _compact(self):
        """Indexed classes may return ``(vertex arrays, indices)`` to skip de-indexing; here None."""
        return None

    def _expanded(self) -> dict:
        """Per-vertex arrays of the valid vertices (see the module docstring)."""
        null = self._is_null()
        out = {"coords": None, "colors": None, "normals": None, "texcoords": [], "vertex_attrs": []}
        key = {"coord": "coords", "color": "colors", "normal": "normals"}
        for kind, tset in self._components():
            dtype = np.float64 if kind == "coord" else np.float32
            if null:
                arr = np.zeros((0, self._width(kind, tset)), dtype=dtype)
            else:
                arr = np.array(self._pick(kind, tset, self._source_rows(kind, tset)), dtype=dtype)
            if kind == "tex":
                out["texcoords"].append(arr)
            elif kind == "attr":
                out["vertex_attrs"].append(arr)
            else:
                out[key[kind]] = arr
        return out

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Copy the vertex data; by-reference arrays stay shared with the original (as in Java3D)."""
        super()._duplicate_attributes(original, force_duplicate)
        self._refs = dict(original._refs)

    def _compute_bounds(self) -> BoundingBox | None:
        rows = self._source_rows("coord", 0)
        if rows is None:
            return None
        pts = self._pick("coord", 0, rows)
        if len(pts) == 0:
            return None
        return BoundingBox(pts.min(axis=0).tolist(), pts.max(axis=0).tolist())

    # -- Pythonic properties -----------------------------------------------------
    def _all_rows(self, kind: str, tset: int = 0):
        if not self._has(kind) or (kind == "tex" and tset >= self._tcs):
            return None
        if self._fmt & BY_REFERENCE:
            rows = self._ref_rows(kind, tset)
            return None if rows is None else np.array(rows)
        name = "getVertexAttrs" if kind == "attr" else "get" + _NOUN[kind].title().replace(" ", "") + "s"
        return self._get(kind, tset, 0, None, name)

    vertex_count = java_property("get_vertex_count")
    vertex_format = java_property("get_vertex_format")
    valid_vertex_count = java_property("get_valid_vertex_count", "set_valid_vertex_count")
    initial_vertex_index = java_property("get_initial_vertex_index", "set_initial_vertex_index")
    tex_coord_set_count = java_property("get_tex_coord_set_count")
    coordinates = property(
        lambda self: self._all_rows("coord"),
        lambda self, v: self.set_coordinates(0, v),
        doc="All coordinates, (vertexCount, 3) float64 copy (by-ref: of the reference).",
    )
    colors = property(
        lambda self: self._all_rows("color"),
        lambda self, v: self.set_colors(0, v),
        doc="All colors, (n, 3|4) float32 copy, or None without colors.",
    )
    normals = property(
        lambda self: self._all_rows("normal"),
        lambda self, v: self.set_normals(0, v),
        doc="All normals, (n, 3) float32 copy, or None without normals.",
    )
    texture_coordinates = property(
        lambda self: [self._all_rows("tex", s) for s in range(len(self._init_tex))],
        doc="One (n, 2|3|4) float32 copy per texture coordinate set.",
    )
    vertex_attributes = property(
        lambda self: [self._all_rows("attr", a) for a in range(len(self._vas))],
        doc="One (n, size) float32 copy per vertex attribute (vertexAttrSizes[i] columns).",
    )
    vertex_attr_count = java_property("get_vertex_attr_count")
    vertex_attr_sizes = java_property("get_vertex_attr_sizes")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_arrays(self) -> dict:
        """Java3D ``GeometryArrayRetained`` state, for the renderer.

        What a renderer draws of this geometry, as plain arrays (Java3D's ``GeometryArrayRetained.execute``).
        Returns a dict: ``kind`` ("point", "line" or "polygon", the geometry's class of primitive); ``quads``
        (True for QuadArray / IndexedQuadArray: the triangles come in (a, b, c), (a, c, d) pairs, one pair per
        quad); ``arrays`` (``coords`` float64, ``colors``, ``normals`` float32 or None, ``texcoords`` a list
        with one array per texture coordinate set, ``vertex_attrs`` a list with one ``(n, size)`` float32
        array per vertex attribute); ``primitives`` (int64: the point vertices (n,), segments
        (n, 2) or triangles (n, 3), numbered as the expanded vertices are); ``vertex_map`` (None, or int64
        mapping each expanded vertex to a row of ``arrays`` when indexed geometry keeps its vertex arrays
        whole, so they are uploaded once); ``texcoord_map`` (the ``texCoordSetMap``, a tuple);
        ``vertex_attr_sizes`` (the ``vertexAttrSizes``, a tuple; empty without vertex attributes).  No
        capability is checked: this is the renderer's read.
        """
        compact = self._compact()
        arrays, vertex_map = compact if compact is not None else (self._expanded(), None)
        coords, kind = arrays["coords"], self._equivalence
        if coords is None or len(coords) == 0:
            primitives = np.zeros(0, np.int64)
        elif kind == "point":
            primitives = np.asarray(self._points(), np.int64)
        elif kind == "line":
            primitives = np.asarray(self._segments(), np.int64).reshape(-1, 2)
        else:
            primitives = np.asarray(self._triangles(), np.int64).reshape(-1, 3)
        multiples = (getattr(self, "_multiple", 0), getattr(self, "_index_multiple", 0))
        quads = kind == "polygon" and 4 in multiples
        return {"kind": kind, "quads": quads, "arrays": arrays, "primitives": primitives,
                "vertex_map": vertex_map, "texcoord_map": tuple(self._tmap or ()),
                "vertex_attr_sizes": tuple(self._vas)}
