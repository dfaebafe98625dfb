"""A strict, streaming Wavefront OBJ / MTL reader for :class:`~scenegraph.loaders.objectfile.ObjectFile`.

The file is read line by line (never whole) into flat Python lists that grow
with the data, under hard limits (:data:`MAX_ITEMS` numbers of each kind,
:data:`MAX_FACE_VERTICES` corners per face, :data:`MAX_LINE_CHARS` per line).
Every problem raises :class:`ParsingErrorException` naming the file, the line
and the reason; a file that is not OBJ text at all (binary data, a picture)
raises :class:`IncorrectFormatException`.

What is read follows Java3D's ``ObjectFile.readFile``/``ObjectFileMaterials.readFile``
(names of groups and materials are lower-cased, as Java3D's tokenizer runs in
``lowerCaseMode(true)``; a ``g`` line keeps its first name, an empty one means
"default"; ``s off`` is smoothing group "0").  See objectfile.py for the
departures.
"""

from __future__ import annotations

import math
import os

from .base import IncorrectFormatException, ParsingErrorException

__all__ = ["ObjData", "MtlMaterial", "parse_obj", "parse_mtl", "MAX_ITEMS", "MAX_FACE_VERTICES"]

#: The most vertices / texture coordinates / normals / face corners a file may hold (each).
MAX_ITEMS = 1 << 26
#: The most corners one face may have.
MAX_FACE_VERTICES = 1 << 16
#: The longest line (after joining backslash continuations), in characters.
MAX_LINE_CHARS = 1 << 20
#: The largest magnitude accepted for a coordinate.
MAX_COORDINATE = 1e30

_SKIPPED = {"p", "l", "maplib", "usemap", "o", "mg", "lod", "bevel", "c_interp", "d_interp",
            "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh"}
_FREEFORM = {"vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim",
             "hole", "scrv", "sp", "end", "con"}
_KNOWN = {"v", "vt", "vn", "f", "fo", "g", "s", "usemtl", "mtllib"} | _SKIPPED | _FREEFORM
_MAP_OPTIONS = {"-blendu": 1, "-blendv": 1, "-bm": 1, "-boost": 1, "-cc": 1, "-clamp": 1, "-imfchan": 1,
                "-mm": 2, "-o": 3, "-s": 3, "-t": 3, "-texres": 1, "-type": 1}


class ObjData:
    """What an OBJ file holds, as flat lists (one entry per number / per face corner / per face)."""

    def __init__(self) -> None:
        self.coords: list[float] = []       # x, y, z, ...
        self.colors: list[float] = []       # r, g, b for vertices given as "v x y z r g b"
        self.colored = 0                    # how many vertices carried a colour
        self.texcoords: list[float] = []    # u, v, ...
        self.normals: list[float] = []      # x, y, z, ...
        self.coord_idx: list[int] = []      # one per face corner, 0-based
        self.tex_idx: list[int] = []        # -1 where the corner has none
        self.norm_idx: list[int] = []
        self.strip_counts: list[int] = []   # corners per face
        self.face_group: list[str] = []     # geometry group of each face
        self.face_sgroup: list[str | None] = []  # smoothing group of each face (None before the first "s")
        self.face_line: list[int] = []      # the line of each face
        self.group_materials: dict[str, str | None] = {"default": "default"}
        self.has_sgroups = False
        self.mtllibs: list[tuple[int, str]] = []  # (line, reference)
        self.freeform_line = 0              # the first free-form statement (skipped), 0: none

    @property
    def vertex_count(self) -> int:
        return len(self.coords) // 3


class MtlMaterial:
    """One ``newmtl`` of an MTL file, with Java3D's ObjectFileMaterial defaults (illum 0, Ns 0)."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.ka = self.kd = self.ks = None
        self.illum = 0
        self.ns = 0.0
        self.dissolve: float | None = None   # d
        self.tr: float | None = None         # Tr
        self.map_kd: str | None = None
        self.map_kd_line = 0


def _fail(path, line: int, reason: str):
    return ParsingErrorException(f"{path}, line {line}: {reason}")


def _lines(path):
    """(line number, text) of each logical line (backslash continuations joined), comments removed."""
    try:
        handle = open(path, "rb")
    except OSError as exc:
        raise ParsingErrorException(f"{path}: cannot be read ({exc.strerror or exc})") from None
    with handle:
        head = handle.read(4096)
        _check_text(path, head)
        handle.seek(0)
        pending, start = "", 0
        for number, raw in enumerate(handle, 1):
            if len(raw) > MAX_LINE_CHARS or len(pending) > MAX_LINE_CHARS:
                raise _fail(path, number, f"a line longer than {MAX_LINE_CHARS} characters")
            if b"\0" in raw:
                raise _fail(path, number, "binary data (a NUL byte) in a text file")
            text = raw.decode("utf-8", errors="replace")
            text = text.split("#", 1)[0].rstrip("\r\n")
            if not pending:
                start = number
            if text.rstrip().endswith("\\"):
                pending += text.rstrip()[:-1] + " "
                continue
            text, pending = pending + text, ""
            if text.strip():
                yield start, text
        if pending.strip():
            yield start, pending


def _check_text(path, head: bytes) -> None:
    if not head:
        return
    if b"\0" in head or head.startswith((b"\x89PNG", b"\xff\xd8\xff", b"GIF8", b"PK\x03\x04", b"glTF")):
        raise IncorrectFormatException(f"{path}: not a Wavefront OBJ/MTL file (binary data)")
    controls = sum(1 for b in head if b < 32 and b not in (9, 10, 12, 13))
    if controls > len(head) // 100:
        raise IncorrectFormatException(f"{path}: not a Wavefront OBJ/MTL file (binary data)")


def _number(path, line: int, token: str, what: str) -> float:
    try:
        value = float(token)
    except ValueError:
        raise _fail(path, line, f"{what}: {token!r} is not a number") from None
    if not math.isfinite(value) or abs(value) > MAX_COORDINATE:
        raise _fail(path, line, f"{what}: {token!r} is not a finite number (NaN, inf or beyond 1e30)")
    return value


def _numbers(path, line: int, args: list, low: int, high: int, what: str) -> list:
    if not low <= len(args) <= high:
        want = str(low) if low == high else f"{low} to {high}"
        raise _fail(path, line, f"'{what}' needs {want} numbers, got {len(args)}")
    return [_number(path, line, a, what) for a in args]


def _grow(path, line: int, target: list, values, what: str) -> None:
    if len(target) + len(values) > MAX_ITEMS:
        raise _fail(path, line, f"more than {MAX_ITEMS} {what} values (file too large)")
    target.extend(values)


def parse_obj(path) -> ObjData:
    """Read the OBJ file at ``path`` (see the module doc)."""
    data = ObjData()
    group, sgroup, seen_statement = "default", None, False
    for line, text in _lines(path):
        keyword, *args = text.split()
        if keyword not in _KNOWN:
            if not seen_statement:
                raise IncorrectFormatException(
                    f"{path}, line {line}: not a Wavefront OBJ file (starts with {keyword[:40]!r})"
                )
            raise _fail(path, line, f"unrecognized statement {keyword[:40]!r}")
        seen_statement = True
        if keyword == "v":
            values = _numbers(path, line, args, 3, 7, "v")
            _vertex(path, line, data, values)
        elif keyword == "vt":
            values = _numbers(path, line, args, 1, 3, "vt")
            _grow(path, line, data.texcoords, (values + [0.0])[:2], "vt")
        elif keyword == "vn":
            _grow(path, line, data.normals, _numbers(path, line, args, 3, 3, "vn"), "vn")
        elif keyword in ("f", "fo"):
            _face(path, line, data, args)
            data.face_group.append(group)
            data.face_sgroup.append(sgroup)
            data.face_line.append(line)
        elif keyword == "g":
            current = data.group_materials.get(group)
            group = args[0].lower() if args else "default"
            if data.group_materials.get(group) is None:
                data.group_materials[group] = current
        elif keyword == "s":
            if args:
                sgroup = "0" if args[0].lower() == "off" else args[0].lower()
                data.has_sgroups = True
        elif keyword == "usemtl":
            if args:
                data.group_materials[group] = " ".join(args).lower()
        elif keyword == "mtllib":
            if args:
                data.mtllibs.append((line, text.split(None, 1)[1].strip()))
        elif keyword in _FREEFORM and not data.freeform_line:
            data.freeform_line = line
    return data


def _vertex(path, line: int, data: ObjData, values: list) -> None:
    if len(values) == 5:
        raise _fail(path, line, "'v' needs 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b), got 5")
    _grow(path, line, data.coords, values[:3], "v")
    if len(values) >= 6:
        rgb = values[-3:]
        if data.colored < data.vertex_count - 1:  # earlier vertices had none: pad them white
            data.colors.extend([1.0] * (3 * (data.vertex_count - 1 - data.colored)))
            data.colored = data.vertex_count - 1
        data.colors.extend(rgb)
        data.colored += 1


def _face(path, line: int, data: ObjData, args: list) -> None:
    if len(args) < 3:
        raise _fail(path, line, f"a face needs at least 3 vertices, got {len(args)}")
    if len(args) > MAX_FACE_VERTICES:
        raise _fail(path, line, f"a face of {len(args)} vertices (limit {MAX_FACE_VERTICES})")
    if len(data.coord_idx) + len(args) > MAX_ITEMS:
        raise _fail(path, line, f"more than {MAX_ITEMS} face corners (file too large)")
    counts = (data.vertex_count, len(data.texcoords) // 2, len(data.normals) // 3)
    for corner in args:
        parts = corner.split("/")
        if len(parts) > 3 or not parts[0]:
            raise _fail(path, line, f"face vertex {corner!r} is not v, v/vt, v//vn or v/vt/vn")
        v = _index(path, line, parts[0], counts[0], "vertex")
        t = _index(path, line, parts[1], counts[1], "texture coordinate") if len(parts) > 1 and parts[1] else -1
        n = _index(path, line, parts[2], counts[2], "normal") if len(parts) > 2 and parts[2] else -1
        data.coord_idx.append(v)
        data.tex_idx.append(t)
        data.norm_idx.append(n)
    data.strip_counts.append(len(args))


def _index(path, line: int, token: str, count: int, what: str) -> int:
    """0-based index of an OBJ index: 1..count, or -1..-count counting back from the last one read."""
    try:
        value = int(token)
    except ValueError:
        raise _fail(path, line, f"{what} index {token!r} is not an integer") from None
    if value == 0:
        raise _fail(path, line, f"{what} index 0 (OBJ indices start at 1)")
    index = value - 1 if value > 0 else count + value
    if not 0 <= index < count:
        raise _fail(path, line, f"{what} index {value} is out of range ({count} defined so far)")
    return index


def parse_mtl(path, materials: dict) -> None:
    """Add the materials of the MTL file at ``path`` to ``materials`` (lower-cased name -> MtlMaterial)."""
    current = None
    for line, text in _lines(path):
        keyword, *args = text.split()
        keyword = keyword.lower()
        if keyword == "newmtl":
            if args:
                current = MtlMaterial(" ".join(args).lower())
                materials[current.name] = current
            continue
        if current is None or keyword not in ("ka", "kd", "ks", "illum", "ns", "d", "tr", "map_kd"):
            continue  # Java3D ignores what it does not know (Ke, Ni, map_Ks, bump, ...)
        if keyword in ("ka", "kd", "ks"):
            if args and args[0].lower() in ("spectral", "xyz"):
                continue
            values = _numbers(path, line, args, 1, 3, keyword)
            if len(values) == 2:
                raise _fail(path, line, f"'{keyword}' needs 1 or 3 numbers, got 2")
            setattr(current, keyword, tuple(values * 3 if len(values) == 1 else values))
        elif keyword == "illum":
            current.illum = int(_numbers(path, line, args, 1, 1, "illum")[0])
        elif keyword == "ns":
            current.ns = _numbers(path, line, args, 1, 1, "Ns")[0]
        elif keyword == "d":
            current.dissolve = _numbers(path, line, [a for a in args if a != "-halo"], 1, 1, "d")[0]
        elif keyword == "tr":
            current.tr = _numbers(path, line, args, 1, 1, "Tr")[0]
        elif keyword == "map_kd":
            current.map_kd, current.map_kd_line = map_file_name(path, line, args), line


def map_file_name(path, line: int, args: list) -> str:
    """The file name of a ``map_*`` statement: what follows its options (spaces kept)."""
    i = 0
    while i < len(args) and args[i].lower() in _MAP_OPTIONS:
        i += 1 + _MAP_OPTIONS[args[i].lower()]
    if i >= len(args):
        raise _fail(path, line, "a texture map statement without a file name")
    return " ".join(args[i:])


def base_name(reference: str) -> str:
    """Java3D's rule for a reference: the last path element (directories dropped)."""
    return os.path.basename(reference.replace("\\", "/"))
