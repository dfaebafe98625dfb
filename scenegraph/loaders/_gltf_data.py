"""glTF 2.0 containers and accessors, read strictly: the JSON, its buffers, and typed arrays from accessors.

:func:`read_gltf` reads a ``.gltf`` (JSON) or ``.glb`` (binary container) file
and its buffers; :func:`read_accessor` turns one accessor into a numpy array
(every componentType, ``normalized``, ``byteStride``, matrix column padding and
``sparse`` substitution), checked against its buffer view and buffer first, so
that a hostile or broken file raises :class:`ParsingErrorException` naming the
file and the accessor, never an IndexError or a numpy error.  Buffers are read
only through :mod:`._safety` (inside the model's folder, no URL).

The JSON dict returned by :func:`read_gltf` carries the model's path under
:data:`FILE_KEY`, so that :func:`read_accessor` can name the file without
being told; the rest of the dict is the file's JSON as parsed.
"""

from __future__ import annotations

import orjson
import os
import struct

import numpy as np

from ._safety import read_bytes, resolve_reference
from .base import IncorrectFormatException, ParsingErrorException

__all__ = ["read_gltf", "read_accessor", "FILE_KEY", "MAX_ACCESSOR_ELEMENTS", "MAX_JSON_OBJECTS", "gltf_list", "gltf_index", "finite_or_raise"]

#: Key of the dict returned by :func:`read_gltf` holding the model's path (for messages).
FILE_KEY = "__scenegraph_file__"
#: The most components (count x components per element) one accessor may hold.
MAX_ACCESSOR_ELEMENTS = 1 << 28
#: The most ``{`` a glTF JSON may hold (about one per node, accessor, material, ...), checked before parsing.
MAX_JSON_OBJECTS = 400_000

_GLB_MAGIC = b"glTF"
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942

#: componentType -> (little-endian numpy dtype, the divisor of ``normalized``, the lower clamp of it)
_COMPONENTS = {
    5120: ("<i1", 127.0, -1.0),
    5121: ("<u1", 255.0, 0.0),
    5122: ("<i2", 32767.0, -1.0),
    5123: ("<u2", 65535.0, 0.0),
    5125: ("<u4", 4294967295.0, 0.0),
    5126: ("<f4", None, None),
}
#: accessor type -> (columns, rows): VECn and SCALAR are one column
_TYPES = {"SCALAR": (1, 1), "VEC2": (1, 2), "VEC3": (1, 3), "VEC4": (1, 4),
          "MAT2": (2, 2), "MAT3": (3, 3), "MAT4": (4, 4)}


def _model(gltf) -> str:
    return str(gltf.get(FILE_KEY, "<glTF>")) if isinstance(gltf, dict) else "<glTF>"


def gltf_list(gltf: dict, key: str) -> list:
    """The top-level array ``key`` of the glTF JSON ([] when absent); ParsingErrorException when not an array."""
    value = gltf.get(key, [])
    if not isinstance(value, list):
        raise ParsingErrorException(f"{_model(gltf)}: '{key}' is not an array")
    return value


def gltf_index(gltf: dict, key: str, index, what: str) -> dict:
    """The object ``gltf[key][index]``, checked: an int in range naming a JSON object."""
    items = gltf_list(gltf, key)
    if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < len(items):
        raise ParsingErrorException(
            f"{_model(gltf)}: {what} refers to {key}[{index!r}], out of range ({len(items)} {key})"
        )
    item = items[index]
    if not isinstance(item, dict):
        raise ParsingErrorException(f"{_model(gltf)}: {key}[{index}] is not a JSON object")
    return item


def _int(model, obj: dict, key: str, what: str, default=None, minimum: int = 0) -> int:
    value = obj.get(key, default)
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ParsingErrorException(f"{model}: {what}: '{key}' must be an integer >= {minimum}, got {value!r}")
    return value


# -- the container -------------------------------------------------------------------------------------------
def read_gltf(path) -> tuple[dict, list[bytes]]:
    """The glTF JSON (a dict) and the bytes of each of its buffers, in order, from a .gltf or .glb file.

    Raises IncorrectFormatException for a file that is neither a GLB container nor a JSON
    object, ParsingErrorException for a broken one (bad GLB version or chunk lengths, bad JSON, no
    ``asset.version`` 2.x, a buffer that cannot be read or is shorter than its ``byteLength``).
    """
    model = os.fspath(path)
    data = read_bytes(model, model)
    if data[:4] == _GLB_MAGIC:
        text, bin_chunk = _split_glb(model, data)
    else:
        body = data[3:] if data[:3] == b"\xef\xbb\xbf" else data
        if not body.lstrip()[:1] == b"{":
            raise IncorrectFormatException(f"{model}: not glTF (neither a GLB container nor a JSON object)")
        text, bin_chunk = body, None
    gltf = _parse_json(model, text)
    gltf[FILE_KEY] = model
    return gltf, _read_buffers(model, gltf, bin_chunk)


def _split_glb(model: str, data: bytes) -> tuple[bytes, bytes | None]:
    if len(data) < 20:
        raise ParsingErrorException(f"{model}: GLB file truncated ({len(data)} bytes, header needs 20)")
    _, version, length = struct.unpack_from("<4sII", data, 0)
    if version != 2:
        raise ParsingErrorException(f"{model}: GLB version {version} is not supported (only glTF 2)")
    if length != len(data):
        raise ParsingErrorException(f"{model}: GLB header says {length} bytes, the file has {len(data)} (truncated?)")
    chunks, offset = [], 12
    while offset < length:
        if offset + 8 > length:
            raise ParsingErrorException(f"{model}: GLB chunk header at byte {offset} truncated")
        chunk_length, chunk_type = struct.unpack_from("<II", data, offset)
        start = offset + 8
        if chunk_length > length - start:
            raise ParsingErrorException(
                f"{model}: GLB chunk at byte {offset} declares {chunk_length} bytes, only {length - start} remain"
            )
        chunks.append((chunk_type, data[start:start + chunk_length]))
        offset = start + chunk_length
    if not chunks or chunks[0][0] != _CHUNK_JSON:
        raise ParsingErrorException(f"{model}: the first GLB chunk is not the JSON chunk")
    bin_chunk = None
    if len(chunks) > 1 and chunks[1][0] == _CHUNK_BIN:
        bin_chunk = chunks[1][1]
    if any(kind == _CHUNK_JSON for kind, _ in chunks[1:]) or any(kind == _CHUNK_BIN for kind, _ in chunks[2:]):
        raise ParsingErrorException(f"{model}: GLB has more than one JSON chunk or a BIN chunk out of place")
    return chunks[0][1], bin_chunk


def _parse_json(model: str, text: bytes) -> dict:
    objects = text.count(b"{")  # an upper bound on the JSON objects, counted before any is built
    if objects > MAX_JSON_OBJECTS:
        raise ParsingErrorException(
            f"{model}: the glTF JSON holds about {objects} objects (nodes, accessors, ...): more than this "
            f"loader reads ({MAX_JSON_OBJECTS}: the limit keeps a load within seconds and a gigabyte)"
        )
    try:
        # strict JSON: NaN, Infinity and numbers that overflow a double (1e400) are refused, as is
        # nesting deeper than 1024 levels
        gltf = orjson.loads(text.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise ParsingErrorException(f"{model}: the glTF JSON is not UTF-8 ({exc.reason} at byte {exc.start})") from None
    except orjson.JSONDecodeError as exc:
        raise ParsingErrorException(f"{model}: the glTF JSON cannot be parsed: {exc}") from None
    if not isinstance(gltf, dict):
        raise ParsingErrorException(f"{model}: the glTF JSON is not an object")
    asset = gltf.get("asset")
    version = asset.get("version") if isinstance(asset, dict) else None
    if not isinstance(version, str):
        raise ParsingErrorException(f"{model}: no asset.version (required by glTF 2)")
    if version.split(".")[0] != "2":
        raise ParsingErrorException(f"{model}: glTF version {version!r} is not supported (only 2.x)")
    return gltf


def _read_buffers(model: str, gltf: dict, bin_chunk: bytes | None) -> list[bytes]:
    buffers = []
    for index, buffer in enumerate(gltf_list(gltf, "buffers")):
        if not isinstance(buffer, dict):
            raise ParsingErrorException(f"{model}: buffers[{index}] is not a JSON object")
        byte_length = _int(model, buffer, "byteLength", f"buffers[{index}]", minimum=1)
        uri = buffer.get("uri")
        if uri is None:
            if index != 0 or bin_chunk is None:
                raise ParsingErrorException(f"{model}: buffers[{index}] has no uri and there is no GLB BIN chunk for it")
            data = bin_chunk
        else:
            kind, where = resolve_reference(model, uri)
            data = where if kind == "data" else read_bytes(model, where)
        if len(data) < byte_length:
            raise ParsingErrorException(
                f"{model}: buffers[{index}] declares {byte_length} bytes, only {len(data)} could be read"
            )
        buffers.append(bytes(data[:byte_length]))
    return buffers


# -- accessors -----------------------------------------------------------------------------------------------
def read_accessor(gltf: dict, buffers: list[bytes], index: int) -> np.ndarray:
    """The data of ``accessors[index]`` as a new numpy array.

    Shapes: SCALAR ``(count,)``, VECn ``(count, n)``, MATn ``(count, n, n)`` indexed ``[k, row, column]``
    (glTF stores matrices column by column).  dtype: float32 for FLOAT and for ``normalized`` integers
    (mapped to [0, 1] or [-1, 1]), else the stored integer type.  ``sparse`` values are substituted; an
    accessor without a bufferView starts as zeros.  Every offset, length, stride and index is checked first.
    """
    model = _model(gltf)
    accessor = gltf_index(gltf, "accessors", index, "an accessor reference")
    what = f"accessors[{index}]"
    component = accessor.get("componentType")
    kind = accessor.get("type")
    if component not in _COMPONENTS or isinstance(component, bool):
        raise ParsingErrorException(f"{model}: {what}: componentType {component!r} is not a glTF component type")
    if kind not in _TYPES:
        raise ParsingErrorException(f"{model}: {what}: type {kind!r} is not a glTF accessor type")
    count = _int(model, accessor, "count", what, minimum=1)
    columns, rows = _TYPES[kind]
    if count * columns * rows > MAX_ACCESSOR_ELEMENTS:
        raise ParsingErrorException(f"{model}: {what}: count {count} is absurd (limit {MAX_ACCESSOR_ELEMENTS} values)")
    dtype = np.dtype(_COMPONENTS[component][0])
    if accessor.get("bufferView") is None:
        values = np.zeros((count, columns, rows), dtype=dtype)
    else:
        values = _strided(gltf, buffers, accessor, what, dtype, count, columns, rows)
    sparse = accessor.get("sparse")
    if sparse is not None:
        _apply_sparse(gltf, buffers, sparse, what, values, dtype, columns, rows)
    values = values.transpose(0, 2, 1) if columns > 1 else values[:, 0, :]
    if rows == 1:
        values = values[:, 0]
    normalized = accessor.get("normalized", False)
    if not isinstance(normalized, bool):
        raise ParsingErrorException(f"{model}: {what}: 'normalized' must be true or false, got {normalized!r}")
    divisor, lowest = _COMPONENTS[component][1:]
    if normalized and divisor is not None:
        values = np.maximum(values.astype(np.float32) / np.float32(divisor), np.float32(lowest))
    return np.ascontiguousarray(values)


def _column_bytes(dtype: np.dtype, columns: int, rows: int) -> int:
    """Bytes of one column: matrix columns start on 4-byte boundaries (glTF's data alignment rule)."""
    size = rows * dtype.itemsize
    return size + (-size) % 4 if columns > 1 else size


def _view(gltf: dict, buffers: list[bytes], view_index, what: str) -> tuple[bytes, int, int, int | None]:
    """(buffer bytes, byteOffset, byteLength, byteStride or None) of a checked buffer view."""
    model = _model(gltf)
    view = gltf_index(gltf, "bufferViews", view_index, what)
    vwhat = f"{what}: bufferViews[{view_index}]"
    buffer_index = view.get("buffer")
    if isinstance(buffer_index, bool) or not isinstance(buffer_index, int) or not 0 <= buffer_index < len(buffers):
        raise ParsingErrorException(f"{model}: {vwhat}: buffer {buffer_index!r} out of range ({len(buffers)} buffers)")
    buffer = buffers[buffer_index]
    offset = _int(model, view, "byteOffset", vwhat, default=0)
    length = _int(model, view, "byteLength", vwhat, minimum=1)
    if offset + length > len(buffer):
        raise ParsingErrorException(
            f"{model}: {vwhat}: bytes {offset}..{offset + length} run past buffers[{buffer_index}] ({len(buffer)} bytes)"
        )
    stride = view.get("byteStride")
    if stride is not None:
        stride = _int(model, view, "byteStride", vwhat, minimum=1)
    return buffer, offset, length, stride


def _strided(gltf, buffers, accessor, what, dtype, count, columns, rows) -> np.ndarray:
    model = _model(gltf)
    buffer, view_offset, view_length, stride = _view(gltf, buffers, accessor.get("bufferView"), what)
    offset = _int(model, accessor, "byteOffset", what, default=0)
    column_bytes = _column_bytes(dtype, columns, rows)
    element = column_bytes * columns
    stride = element if stride is None else stride
    if stride < element:
        raise ParsingErrorException(f"{model}: {what}: byteStride {stride} is smaller than one element ({element} bytes)")
    if offset % dtype.itemsize or stride % dtype.itemsize:
        raise ParsingErrorException(f"{model}: {what}: byteOffset/byteStride not aligned to {dtype.itemsize} bytes")
    needed = offset + (count - 1) * stride + element
    if needed > view_length:
        raise ParsingErrorException(
            f"{model}: {what}: {count} elements need {needed} bytes, its buffer view has {view_length}"
        )
    raw = np.frombuffer(buffer, dtype=np.uint8, count=view_length, offset=view_offset)
    values = np.ndarray(
        (count, columns, rows), dtype=dtype, buffer=raw, offset=offset,
        strides=(stride, column_bytes, dtype.itemsize),
    )
    return values.copy()


def _apply_sparse(gltf, buffers, sparse, what, values, dtype, columns, rows) -> None:
    model = _model(gltf)
    swhat = f"{what}.sparse"
    if not isinstance(sparse, dict) or not isinstance(sparse.get("indices"), dict) or not isinstance(sparse.get("values"), dict):
        raise ParsingErrorException(f"{model}: {swhat} must be an object with 'indices' and 'values'")
    count = _int(model, sparse, "count", swhat, minimum=1)
    if count > len(values):
        raise ParsingErrorException(f"{model}: {swhat}: count {count} exceeds the accessor's {len(values)} elements")
    indices_info, values_info = sparse["indices"], sparse["values"]
    index_type = indices_info.get("componentType")
    if index_type not in (5121, 5123, 5125) or isinstance(index_type, bool):
        raise ParsingErrorException(f"{model}: {swhat}.indices: componentType {index_type!r} is not an unsigned integer type")
    index_dtype = np.dtype(_COMPONENTS[index_type][0])
    indices = _packed(gltf, buffers, indices_info, f"{swhat}.indices", index_dtype, count, 1, 1).reshape(count)
    if int(indices.max()) >= len(values):
        raise ParsingErrorException(
            f"{model}: {swhat}: index {int(indices.max())} out of range ({len(values)} elements)"
        )
    substitutes = _packed(gltf, buffers, values_info, f"{swhat}.values", dtype, count, columns, rows)
    values[indices.astype(np.int64)] = substitutes


def _packed(gltf, buffers, info, what, dtype, count, columns, rows) -> np.ndarray:
    """Tightly packed elements of a sparse indices/values block (its view has no byteStride)."""
    model = _model(gltf)
    buffer, view_offset, view_length, _ = _view(gltf, buffers, info.get("bufferView"), what)
    offset = _int(model, info, "byteOffset", what, default=0)
    column_bytes = _column_bytes(dtype, columns, rows)
    element = column_bytes * columns
    if offset + count * element > view_length:
        raise ParsingErrorException(
            f"{model}: {what}: {count} elements need {offset + count * element} bytes, its buffer view has {view_length}"
        )
    if offset % dtype.itemsize:
        raise ParsingErrorException(f"{model}: {what}: byteOffset {offset} not aligned to {dtype.itemsize} bytes")
    raw = np.frombuffer(buffer, dtype=np.uint8, count=view_length, offset=view_offset)
    return np.ndarray(
        (count, columns, rows), dtype=dtype, buffer=raw, offset=offset,
        strides=(element, column_bytes, dtype.itemsize),
    ).copy()


def finite_or_raise(gltf: dict, values: np.ndarray, what: str) -> np.ndarray:
    """``values`` when every entry is finite; else ParsingErrorException naming the file and ``what``."""
    if values.dtype.kind == "f" and not np.isfinite(values).all():
        raise ParsingErrorException(f"{_model(gltf)}: {what} holds NaN or infinite values")
    return values

