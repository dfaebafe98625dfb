"""Strict readers of PLY and STL files (numpy only), for :mod:`scenegraph.loaders.mesh_files`.

Every way a file can be broken raises :class:`ParsingErrorException` naming the
file and the reason (a truncated body, counts the file cannot hold, a value that
is not a number, a header without ``end_header``); nothing is allocated from a
declared count before the body has been checked to hold it.

* :func:`read_ply`: the header (``ply``, a ``format`` line, ``element`` /
  ``property`` declarations of known types, counts in range, ``end_header``),
  then an ASCII body (values counted against the declarations) or a binary one
  (its length checked against the declared elements).  The result maps each
  element's name to ``{property name: array}``: a scalar property is a 1-D array
  of its declared type; a list property is an ``(n, k)`` array when every list
  has ``k`` items, else a list of 1-D arrays.
* :func:`read_stl`: a binary STL (84-byte header, then exactly 50 bytes per
  declared triangle) or an ASCII one (``solid`` ... ``facet normal`` /
  ``outer loop`` / three ``vertex`` / ``endloop`` / ``endfacet`` ... ``endsolid``,
  bodies repeated); gives ``[(body name, (3 n, 3) float64 corners)]``.
"""

from __future__ import annotations

import bisect
import re
import struct
from typing import NamedTuple

import numpy as np

from .base import ParsingErrorException

__all__ = ["read_ply", "read_stl", "MAX_COUNT", "MAX_HEADER_LINES"]

#: The largest element count a PLY header may declare (and the largest triangle count of a binary STL).
MAX_COUNT = 2**31 - 1
#: A PLY header longer than this many lines is refused (no ``end_header`` in sight).
MAX_HEADER_LINES = 10_000

_PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}
_STRUCT = {"i1": "b", "u1": "B", "i2": "h", "u2": "H", "i4": "i", "u4": "I", "f4": "f", "f8": "d"}
_FORMATS = {"ascii": None, "binary_little_endian": "<", "binary_big_endian": ">"}
_INTEGER = re.compile(r"[+-]?\d+\Z")


def _fail(path, why: str) -> ParsingErrorException:
    return ParsingErrorException(f"{path}: {why}")


class PlyProperty(NamedTuple):
    name: str
    dtype: str  # numpy type code without byte order ("f4", "u1", ...): the scalar's, or a list's items'
    count_dtype: str | None = None  # a list's length type; None for a scalar


class PlyElement(NamedTuple):
    name: str
    count: int
    properties: list


# -- PLY header -------------------------------------------------------------------------------------------------
def read_ply_header(path, data: bytes) -> tuple[str, list, int]:
    """(format, elements, offset of the body) of a PLY file; ParsingErrorException when the header is broken."""
    pos, number, lines = 0, 0, []
    while True:
        number += 1
        if number > MAX_HEADER_LINES:
            raise _fail(path, f"no end_header in the first {MAX_HEADER_LINES} lines of the PLY header")
        end = data.find(b"\n", pos)
        raw = data[pos:] if end < 0 else data[pos:end]
        pos = len(data) if end < 0 else end + 1
        if raw.strip() == b"end_header":
            break
        if end < 0:
            raise _fail(path, f"truncated in the header: the PLY header ends after {number - 1} lines without "
                              "an end_header line")
        try:
            lines.append((number, raw.decode("ascii").split()))
        except UnicodeDecodeError:
            raise _fail(path, f"header line {number}: not ASCII text (a PLY header is)") from None
    if not lines or lines[0][1] != ["ply"]:
        raise _fail(path, "the first line of a PLY file is not 'ply'")
    fmt, elements = None, []
    for number, words in lines[1:]:
        if not words or words[0] in ("comment", "obj_info"):
            continue
        keyword = words[0]
        if keyword == "format":
            if fmt is not None:
                raise _fail(path, f"header line {number}: a second format line")
            if len(words) != 3 or words[1] not in _FORMATS:
                raise _fail(path, f"header line {number}: the format {' '.join(words[1:])!r} is not ascii, "
                                  "binary_little_endian or binary_big_endian (with a version)")
            if words[2] not in ("1.0", "1"):
                raise _fail(path, f"header line {number}: PLY format version {words[2]!r} is not 1.0")
            fmt = words[1]
        elif keyword == "element":
            if fmt is None:
                raise _fail(path, f"header line {number}: an element before the format line")
            if len(words) != 3 or not _INTEGER.match(words[2]):
                raise _fail(path, f"header line {number}: not 'element <name> <count>': {' '.join(words)!r}")
            count = int(words[2])
            if count < 0:
                raise _fail(path, f"header line {number}: the header declares a negative count ({count}) "
                                  f"of element {words[1]!r}")
            if count > MAX_COUNT:
                raise _fail(path, f"header line {number}: the header declares {count} {words[1]!r} elements, "
                                  f"beyond the limit of {MAX_COUNT}")
            elements.append(PlyElement(words[1], count, []))
        elif keyword == "property":
            if not elements:
                raise _fail(path, f"header line {number}: a property before any element")
            elements[-1].properties.append(_property(path, number, words))
        else:
            raise _fail(path, f"header line {number}: unknown PLY header keyword {keyword!r}")
    if fmt is None:
        raise _fail(path, "the PLY header has no format line")
    return fmt, elements, pos


def _property(path, number: int, words: list) -> PlyProperty:
    def kind(name: str) -> str:
        if name not in _PLY_TYPES:
            raise _fail(path, f"header line {number}: unknown property type {name!r}")
        return _PLY_TYPES[name]

    if len(words) == 5 and words[1] == "list":
        count_type, item_type = kind(words[2]), kind(words[3])
        if count_type[0] == "f":
            raise _fail(path, f"header line {number}: a list length of type {words[2]!r} (not an integer type)")
        return PlyProperty(words[4], item_type, count_type)
    if len(words) == 3 and words[1] != "list":
        return PlyProperty(words[2], kind(words[1]))
    raise _fail(path, f"header line {number}: not 'property <type> <name>' nor 'property list <count type> "
                      f"<item type> <name>': {' '.join(words)!r}")


def read_ply(path, data: bytes) -> dict:
    """The elements of a PLY file: ``{element name: {property name: values}}`` (module doc)."""
    fmt, elements, offset = read_ply_header(path, data)
    body = memoryview(data)[offset:]
    if fmt == "ascii":
        return _ascii_ply(path, elements, bytes(body))
    return _binary_ply(path, elements, data, offset, _FORMATS[fmt])


def _plural(element: PlyElement) -> str:
    if element.count == 1:
        return {"vertex": "vertex", "face": "face"}.get(element.name, f"{element.name!r} element")
    return {"vertex": "vertices", "face": "faces"}.get(element.name, f"{element.name!r} elements")


# -- PLY bodies -------------------------------------------------------------------------------------------------
def _binary_ply(path, elements: list, data: bytes, start: int, endian: str) -> dict:
    out, offset = {}, start
    for element in elements:
        props = element.properties
        remaining = len(data) - offset
        if not any(p.count_dtype for p in props):
            dtype = np.dtype([(f"p{i}", endian + p.dtype) for i, p in enumerate(props)])
            need = element.count * dtype.itemsize
            if need > remaining:
                raise _fail(path, f"truncated: the header declares {element.count} {_plural(element)} "
                                  f"({need} bytes), the body holds {remaining} bytes for them")
            array = np.frombuffer(data, dtype, element.count, offset) if need else np.zeros(element.count, dtype)
            out[element.name] = {p.name: array[f"p{i}"] for i, p in enumerate(props)}
            offset += need
            continue
        smallest = sum(np.dtype(p.count_dtype or p.dtype).itemsize for p in props)
        if element.count * smallest > remaining:
            raise _fail(path, f"truncated: the header declares {element.count} {_plural(element)} (at least "
                              f"{element.count * smallest} bytes), the body holds {remaining} bytes for them")
        out[element.name], offset = _binary_lists(path, element, data, offset, endian)
    return out


def _binary_lists(path, element: PlyElement, data: bytes, offset: int, endian: str) -> tuple[dict, int]:
    """An element with list properties: all lists as long as the first item's in one read, else item by item."""
    props = element.properties
    if element.count == 0:
        return {p.name: (np.zeros((0, 0), p.dtype) if p.count_dtype else np.zeros(0, p.dtype)) for p in props}, offset
    # the first item's list lengths
    lengths, o = [], offset
    for p in props:
        if p.count_dtype:
            n = _unpack(path, element, 0, data, o, endian, p.count_dtype, 1)[0]
            o += np.dtype(p.count_dtype).itemsize
            if n < 0:
                raise _fail(path, f"{element.name} 0: a negative list length ({n})")
            lengths.append(n)
            o += n * np.dtype(p.dtype).itemsize
        else:
            o += np.dtype(p.dtype).itemsize
    fields, it = [], iter(lengths)
    for i, p in enumerate(props):
        if p.count_dtype:
            n = next(it)
            fields.append((f"n{i}", endian + p.count_dtype))
            if n:
                fields.append((f"p{i}", endian + p.dtype, (n,)))
        else:
            fields.append((f"p{i}", endian + p.dtype))
    dtype = np.dtype(fields)
    if offset + element.count * dtype.itemsize <= len(data):
        array = np.frombuffer(data, dtype, element.count, offset)
        it = iter(lengths)
        if all((array[f"n{i}"] == next(it)).all() for i, p in enumerate(props) if p.count_dtype):
            values = {}
            for i, p in enumerate(props):
                if p.count_dtype and f"p{i}" not in dtype.names:
                    values[p.name] = np.zeros((element.count, 0), p.dtype)
                else:
                    values[p.name] = array[f"p{i}"]
            return values, offset + element.count * dtype.itemsize
    # lists of differing lengths (or a body too short for the first item's): item by item
    values = {p.name: [] for p in props}
    o = offset
    for item in range(element.count):
        for p in props:
            if p.count_dtype:
                n = _unpack(path, element, item, data, o, endian, p.count_dtype, 1)[0]
                o += np.dtype(p.count_dtype).itemsize
                if n < 0:
                    raise _fail(path, f"{element.name} {item}: a negative list length ({n})")
                values[p.name].append(np.asarray(_unpack(path, element, item, data, o, endian, p.dtype, n), p.dtype))
                o += n * np.dtype(p.dtype).itemsize
            else:
                values[p.name].append(_unpack(path, element, item, data, o, endian, p.dtype, 1)[0])
                o += np.dtype(p.dtype).itemsize
    return {p.name: (values[p.name] if p.count_dtype else np.asarray(values[p.name], p.dtype)) for p in props}, o


def _unpack(path, element: PlyElement, item: int, data: bytes, offset: int, endian: str, dtype: str, n: int):
    size = n * np.dtype(dtype).itemsize
    if offset + size > len(data):
        raise _fail(path, f"truncated: the body ends inside {element.name} {item} of the {element.count} the "
                          f"header declares (at byte {len(data)}, {offset + size - len(data)} bytes short)")
    return struct.unpack_from(f"{endian}{n}{_STRUCT[dtype]}", data, offset)


def _numbers(path, element: PlyElement, tokens) -> np.ndarray:
    try:
        return np.asarray(tokens, dtype=np.bytes_).astype(np.float64)
    except (ValueError, TypeError):
        for token in tokens:
            try:
                float(token)
            except ValueError:
                raise _fail(path, f"element {element.name}: the value {token[:40].decode('ascii', 'replace')!r} "
                                  "is not a number") from None
        raise _fail(path, f"element {element.name}: a value that is not a number") from None


def _cast(path, element: PlyElement, prop: PlyProperty, values: np.ndarray) -> np.ndarray:
    if prop.dtype[0] == "f":
        return values.astype(prop.dtype)
    if not np.isfinite(values).all() or (values != np.round(values)).any():
        raise _fail(path, f"element {element.name}: property {prop.name!r} ({prop.dtype}) has a value that is "
                          "not an integer")
    info = np.iinfo(prop.dtype)
    if len(values) and (values.min() < info.min or values.max() > info.max):
        raise _fail(path, f"element {element.name}: property {prop.name!r} has a value out of range of its type")
    return values.astype(prop.dtype)


def _ascii_ply(path, elements: list, body: bytes) -> dict:
    tokens = body.split()
    least = sum(e.count * len(e.properties) for e in elements)  # a list holds at least its length
    if least > len(tokens):
        declared = " and ".join(f"{e.count} {_plural(e)}" for e in elements)
        lines = sum(1 for line in body.splitlines() if line.strip())
        raise _fail(path, f"truncated: the header declares {declared} (at least {least} values on "
                          f"{sum(e.count for e in elements)} lines), the body holds {len(tokens)} values on "
                          f"{lines} lines")
    out, pos = {}, 0
    for element in elements:
        props = element.properties
        remaining = len(tokens) - pos
        smallest = len(props)  # a list holds at least its length
        if element.count * smallest > remaining:
            raise _fail(path, f"truncated: the header declares {element.count} {_plural(element)} (at least "
                              f"{element.count * smallest} values), the body holds {remaining} values for them")
        if element.count == 0:
            out[element.name] = {p.name: (np.zeros((0, 0), p.dtype) if p.count_dtype else np.zeros(0, p.dtype))
                                 for p in props}
            continue
        # the first item's list lengths give the width of every item; checked below, else item by item
        lengths, o = [], pos
        for p in props:
            if p.count_dtype:
                n = _ascii_length(path, element, 0, tokens, o)
                lengths.append(n)
                o += 1 + n
            else:
                o += 1
        width = o - pos
        if pos + element.count * width <= len(tokens):
            block = _numbers(path, element, tokens[pos:pos + element.count * width]).reshape(element.count, width)
            columns, c = {}, 0
            it = iter(lengths)
            ok = True
            for p in props:
                if p.count_dtype:
                    n = next(it)
                    if (block[:, c] != n).any():
                        ok = False
                        break
                    columns[p.name] = _cast(path, element, p, block[:, c + 1:c + 1 + n].reshape(-1)).reshape(-1, n)
                    c += 1 + n
                else:
                    columns[p.name] = _cast(path, element, p, block[:, c])
                    c += 1
            if ok:
                out[element.name] = columns
                pos += element.count * width
                continue
        out[element.name], pos = _ascii_items(path, element, tokens, pos)
    return out


def _ascii_length(path, element: PlyElement, item: int, tokens: list, o: int) -> int:
    if o >= len(tokens):
        raise _fail(path, f"truncated: the body ends inside {element.name} {item} of the {element.count} the "
                          "header declares")
    token = tokens[o]
    if not _INTEGER.match(token.decode("ascii", "replace")) or int(token) < 0:
        raise _fail(path, f"{element.name} {item}: the list length {token[:40].decode('ascii', 'replace')!r} is "
                          "not a whole number >= 0")
    return int(token)


def _ascii_items(path, element: PlyElement, tokens: list, pos: int) -> tuple[dict, int]:
    props = element.properties
    values = {p.name: [] for p in props}
    for item in range(element.count):
        for p in props:
            if p.count_dtype:
                n = _ascii_length(path, element, item, tokens, pos)
                pos += 1
                if pos + n > len(tokens):
                    raise _fail(path, f"truncated: the body ends inside {element.name} {item} of the "
                                      f"{element.count} the header declares")
                values[p.name].append(_cast(path, element, p, _numbers(path, element, tokens[pos:pos + n])))
                pos += n
            else:
                if pos >= len(tokens):
                    raise _fail(path, f"truncated: the body ends inside {element.name} {item} of the "
                                      f"{element.count} the header declares")
                values[p.name].append(tokens[pos])
                pos += 1
    return {p.name: (values[p.name] if p.count_dtype else _cast(path, element, p, _numbers(path, element,
                                                                                              values[p.name])))
            for p in props}, pos


# -- STL --------------------------------------------------------------------------------------------------------
_STL_BINARY = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])


def read_stl(path, data: bytes) -> list:
    """``[(body name or None, (3 n, 3) float64 triangle corners)]`` of a binary or ASCII STL file."""
    if len(data) >= 84:
        count = struct.unpack_from("<I", data, 80)[0]
        if 84 + 50 * count == len(data):
            corners = np.frombuffer(data, _STL_BINARY, count, 84)["corners"]
            return [(None, corners.reshape(-1, 3).astype(np.float64))]
    head = data[:1024]
    if head.lstrip()[:5].lower() == b"solid" and b"\0" not in head:
        return _ascii_stl(path, data)
    if len(data) < 84:
        raise _fail(path, f"truncated: a binary STL of {len(data)} bytes, shorter than its 84-byte header")
    count = struct.unpack_from("<I", data, 80)[0]
    need = 84 + 50 * count
    what = "truncated" if need > len(data) else "unexpected length"
    raise _fail(path, f"{what}: the binary STL header declares {count} triangles ({need} bytes), the file holds "
                      f"{len(data)} bytes")


def _ascii_stl(path, data: bytes) -> list:
    bodies, current = [], None
    tokens, starts, numbers = [], [], []  # starts/numbers: index of each line's first token, its line number
    for number, line in enumerate(data.decode("latin-1").splitlines(), 1):
        words = line.split()
        if not words:
            continue
        keyword = words[0].lower()
        if keyword == "solid":
            if current is not None:
                raise _fail(path, f"line {number}: 'solid' inside the solid begun on line {current[1]} "
                                  "(no endsolid before it)")
            current = (" ".join(words[1:]), number)
            tokens, starts, numbers = [], [], []
        elif keyword == "endsolid":
            if current is None:
                raise _fail(path, f"line {number}: 'endsolid' without a 'solid' before it")
            bodies.append((current[0], _facets(path, tokens, starts, numbers, None)))
            current = None
        elif current is None:
            raise _fail(path, f"line {number}: {words[0][:40]!r} outside a solid ... endsolid")
        else:
            starts.append(len(tokens))
            numbers.append(number)
            tokens.extend(words)
    if current is not None:
        _facets(path, tokens, starts, numbers, current)  # raises where the file ends inside a facet
        raise _fail(path, f"truncated: the solid {current[0]!r} begun on line {current[1]} has no endsolid")
    if not bodies:
        raise _fail(path, "an ASCII STL without any solid")
    return bodies


_FACET = ("facet", "normal", None, None, None, "outer", "loop", "vertex", None, None, None, "vertex", None, None,
          None, "vertex", None, None, None, "endloop", "endfacet")


def _facets(path, tokens: list, starts: list, numbers: list, open_solid) -> np.ndarray:
    """The (3 n, 3) corners of the facets of one solid's tokens; ParsingErrorException with the line at fault."""
    width = len(_FACET)
    if tokens and len(tokens) % width == 0:
        table = np.asarray(tokens, dtype=str).reshape(-1, width)
        if all((table[:, c] == word).all() or (np.char.lower(table[:, c]) == word).all()
               for c, word in enumerate(_FACET) if word):
            try:
                values = table[:, [c for c, word in enumerate(_FACET) if word is None]].astype(np.float64)
            except ValueError:
                values = None
            if values is not None:
                return values[:, 3:].reshape(-1, 3)
    if not tokens:
        return np.zeros((0, 3))

    def line_of(k: int) -> int:
        return numbers[bisect.bisect_right(starts, k) - 1]

    corners = []
    for k in range(0, len(tokens), width):
        for c, word in enumerate(_FACET):
            i = k + c
            if i >= len(tokens):
                raise _fail(path, f"truncated: the file ends inside a facet (line {line_of(len(tokens) - 1)}), "
                                  f"expecting {word or 'a number'!r}")
            token = tokens[i]
            if word is not None:
                if token.lower() != word:
                    raise _fail(path, f"line {line_of(i)}: expected {word!r} in a facet, found {token[:40]!r}")
                continue
            try:
                value = float(token)
            except ValueError:
                what = "facet normal" if c < 5 else "vertex coordinate"
                raise _fail(path, f"line {line_of(i)}: the {what} {token[:40]!r} is not a number") from None
            if c > 5:
                corners.append(value)
    return np.asarray(corners, dtype=np.float64).reshape(-1, 3)
