"""The vertex-format bits of Java3D's GeometryArray and the parsing of vertex data input.

Private module shared by :mod:`scenegraph.components.geometry_array` and
:mod:`scenegraph.components.indexed_geometry_array`; the accepted input is
listed in the docstring of the former.
"""

from __future__ import annotations

import re

import numpy as np

from .._numbers import is_number as _is_number
from ..exceptions import IllegalArgumentException

COORDINATES, NORMALS, COLOR_3, COLOR_4 = 0x01, 0x02, 0x04, 0x0C
_COLOR, _WITH_ALPHA = 0x04, 0x08
TEXTURE_COORDINATE_2, TEXTURE_COORDINATE_3, TEXTURE_COORDINATE_4 = 0x20, 0x40, 0x400
_TEXTURE = 0x460
BY_REFERENCE, INTERLEAVED, USE_COORD_INDEX_ONLY = 0x80, 0x100, 0x200
USE_NIO_BUFFER, VERTEX_ATTRIBUTES, BY_REFERENCE_INDICES = 0x800, 0x1000, 0x2000

_CAPS = {"coord": (0, 1), "color": (2, 3), "normal": (4, 5), "tex": (6, 7), "attr": (22, 23)}  # (read, write)
_NOUN = {"coord": "coordinate", "color": "color", "normal": "normal", "tex": "texture coordinate",
         "attr": "vertex attribute"}
_MISSING = {"color": "has no colors", "normal": "has no normals", "tex": "has no texture coordinates",
            "attr": "has no vertex attributes"}
_VARIANTS = {  # the by-reference forms of each kind: flat arrays, arrays of vecmath tuples, a J3DBuffer
    "coord": ("float", "double", "3f", "3d", "buffer"),
    "color": ("float", "byte", "3f", "4f", "3b", "4b", "buffer"),
    "normal": ("float", "3f", "buffer"),
    "tex": ("float", "2f", "3f", "4f", "buffer"),
    "attr": ("float", "buffer"),
}
#: Java's setter suffix of each variant (``setCoordRef3f``, ``setColorRefByte``, ``setNormalRefBuffer``).
_VARIANT_NAME = {"float": "Float", "double": "Double", "byte": "Byte", "buffer": "Buffer",
                 "3f": "3f", "3d": "3d", "4f": "4f", "2f": "2f", "3b": "3b", "4b": "4b"}
_BYTE_VARIANTS = frozenset({"byte", "3b", "4b"})
_REF_NAME = {"coord": "Coord", "color": "Color", "normal": "Normal", "tex": "TexCoord", "attr": "VertexAttr"}
_JAVA_INT_MAX = 2**31 - 1
_TUPLE_RE = re.compile(r"^(?:Point|Vector|Color|TexCoord|Tuple)([234])([fdb])$")
_MISSING_ARG = object()


# -- small helpers -----------------------------------------------------------
def _int(value, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{what} must be an int, got {type(value).__name__} {value!r}")
    return int(value)


def _tuple_kind(obj):
    """``(arity, 'f'|'d'|'b')`` for a vecmath tuple (Point3f, Color4b, TexCoord2f...), else None."""
    for klass in type(obj).__mro__:
        m = _TUPLE_RE.match(klass.__name__)
        if m:
            return int(m[1]), m[2]
    return None


def _tuple_values(obj, arity: int, typ: str) -> list:
    try:
        vals = [float(getattr(obj, a)) for a in "xyzw"[:arity]]
    except AttributeError:
        vals = [float(v) for v in list(obj)[:arity]]
    return [(int(v) & 0xFF) / 255.0 for v in vals] if typ == "b" else vals


def _tuple_store(obj, vals, typ: str) -> None:
    for a, v in zip("xyzw", vals):
        setattr(obj, a, int(float(v) * 255.0) if typ == "b" else float(v))


def _chunk(flat: np.ndarray, width: int) -> np.ndarray:
    m = flat.size // width
    return flat[: m * width].reshape(m, width)


def _parse(data, width: int, check) -> np.ndarray:
    """Rows ``(m, width) float64`` from any accepted input; ``check(arity)`` vets vecmath tuples."""
    kind = _tuple_kind(data)
    if kind:
        check(kind[0])
        return np.array([_tuple_values(data, *kind)], dtype=np.float64)
    if isinstance(data, (bytes, bytearray)):
        return _chunk(np.frombuffer(bytes(data), np.uint8) / 255.0, width)
    if isinstance(data, np.ndarray):
        if data.dtype.kind in "iu" and data.dtype.itemsize == 1:
            data = (data.astype(np.int64) & 0xFF) / 255.0
        elif data.dtype.kind not in "fiu":
            raise TypeError(f"expected a numeric array, got dtype {data.dtype}")
        if data.ndim == 2:
            if data.shape[1] != width:
                raise IllegalArgumentException(f"expected an (n, {width}) array, got shape {data.shape}")
            return data.astype(np.float64)
        return _chunk(data.reshape(-1).astype(np.float64), width)
    if _is_number(data) or isinstance(data, str):
        raise TypeError(f"expected a sequence of {width} values or a vecmath tuple, got {data!r}")
    items = list(data)
    if all(_is_number(v) for v in items):
        return _chunk(np.asarray(items, dtype=np.float64), width)
    rows = []
    for item in items:
        kind = _tuple_kind(item)
        if kind:
            check(kind[0])
            rows.append(_tuple_values(item, *kind))
            continue
        vals = [float(v) for v in item]
        if len(vals) < width:
            raise IndexError(f"element {item!r} has {len(vals)} values, {width} needed")
        rows.append(vals[:width])
    return np.asarray(rows, dtype=np.float64).reshape(len(rows), width)


def _fill(out, rows: np.ndarray, width: int, single: bool, check):
    """Fill ``out`` (vecmath tuple / list / ndarray) from ``rows`` and return it (a copy if None)."""
    if out is None:
        return rows[0].copy() if single else rows.copy()
    kind = _tuple_kind(out)
    if kind:
        check(kind[0])
        _tuple_store(out, rows[0], kind[1])
        return out
    if isinstance(out, np.ndarray):
        if out.ndim == 2:
            n = min(out.shape[0], len(rows))
            out[:n] = rows[:n]
        else:
            n = min(out.size // width, len(rows))
            out.reshape(-1)[: n * width] = rows[:n].reshape(-1)
        return out
    if len(out) and _tuple_kind(out[0]):
        n = min(len(out), len(rows))
        for i in range(n):
            k = _tuple_kind(out[i])
            check(k[0])
            _tuple_store(out[i], rows[i], k[1])
        return out
    n = min(len(out) // width, len(rows))
    out[: n * width] = rows[:n].reshape(-1).tolist()
    return out


def _with_set(args, n: int, what: str) -> tuple:
    """Java's ``(texCoordSet, index, ...)`` overload, or the deprecated one without the set (set 0)."""
    if len(args) == n - 1:
        return (0, *args)
    if len(args) != n:
        raise TypeError(f"{what} takes {n} arguments (texCoordSet first) or {n - 1} (set 0), got {len(args)}")
    return args


def _ref_flat(data, variant: str) -> np.ndarray:
    """A referenced array as flat floats: no copy for float32 (float) / float64 (double) ndarrays.

    Arrays of vecmath tuples (``3f``: Point3f/Color3f/Vector3f ..., ``3d``, ``2f``, ``4f``, ``3b``/``4b``:
    Color3b/Color4b) are read value by value each time (the tuples are the caller's, as in Java3D);
    a J3DBuffer (``buffer``) is read as bytes when it holds uint8/int8, else as floats."""
    if variant == "buffer":
        return _ref_flat(data._flat(), "byte" if data._is_bytes() else "float")
    if variant in ("3f", "3d", "2f", "4f", "3b", "4b"):
        width = int(variant[0])
        values = [list(getattr(t, "_v", t))[:width] for t in data]
        if variant[1] == "b":
            a = np.array(values, dtype=np.int64).reshape(-1) & 0xFF
            return a.astype(np.float32) / np.float32(255.0)
        return np.array(values, dtype=np.float64 if variant == "3d" else np.float32).reshape(-1)
    if variant == "byte":
        a = np.frombuffer(bytes(data), np.uint8) if isinstance(data, (bytes, bytearray)) else np.asarray(data)
        return (a.reshape(-1).astype(np.int64) & 0xFF).astype(np.float32) / np.float32(255.0)
    with np.errstate(over="ignore"):  # doubles beyond float32 become infinity, as Java's cast makes them
        return np.asarray(data, dtype=np.float32 if variant == "float" else np.float64).reshape(-1)


def _overload(args, kwargs, names, cls: str):
    """Java's ``(vc, fmt, *tail)``, ``(vc, fmt, texCoordSetCount, texCoordSetMap, *tail)`` and
    ``(vc, fmt, texCoordSetCount, texCoordSetMap, vertexAttrCount, vertexAttrSizes, *tail)`` overloads.

    Returns ``(tcs, tmap, vac, vas, tail)``; the ones not given are None."""
    kw = dict(kwargs)
    tcs, tmap = kw.pop("tex_coord_set_count", None), kw.pop("tex_coord_set_map", None)
    vac, vas = kw.pop("vertex_attr_count", None), kw.pop("vertex_attr_sizes", None)
    pos = list(args)
    if len(pos) == len(names) + 4:
        tcs, tmap, vac, vas, pos = pos[0], pos[1], pos[2], pos[3], pos[4:]
    elif len(pos) == len(names) + 2:
        tcs, tmap, pos = pos[0], pos[1], pos[2:]
    tail = pos + [kw.pop(n, _MISSING_ARG) for n in names[len(pos) :]]
    if len(pos) > len(names) or kw or any(t is _MISSING_ARG for t in tail):
        sig = ", ".join(names)
        raise TypeError(
            f"{cls}() takes (vertexCount, vertexFormat[, texCoordSetCount, texCoordSetMap"
            f"[, vertexAttrCount, vertexAttrSizes]]{', ' + sig if sig else ''}); got {len(args)} positional, "
            f"keywords {sorted(kwargs)}"
        )
    return tcs, tmap, vac, vas, tail
