"""GeometryInfo's primitive codes, Java's messages and the parsing of its input arrays.

Private module of :mod:`scenegraph.utils.geometry.geometry_info` (Java3D's
``com.sun.j3d.utils.geometry.GeometryInfo``), whose docstring lists what is accepted.
"""

from __future__ import annotations

import numpy as np

from ..._numbers import is_number
from ...components._vertex_input import _tuple_kind
from ...exceptions import IllegalArgumentException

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



def _fail(code: int, detail: str | None = None) -> IllegalArgumentException:
    return IllegalArgumentException(MSG[code] + (f" ({detail})" if detail else ""))


# -- input parsing ------------------------------------------------------------------------------
def _is_number(v) -> bool:
    """A scalar numpy stacks into float64 rows (no Fraction: it would give an object array)."""
    return is_number(v, any_real=False)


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
