"""Hostile model files: writers of broken, malicious and absurd files for every loader, with what must happen.

Each :class:`Case` has a ``write(folder)`` function that writes the case into
``folder`` (an empty folder of its own) and returns an :class:`Expect`:
``(path, expected, reason, ...)`` where ``expected`` is

* an exception class (``IncorrectFormatException``: the file is not of the
  format at all; ``ParsingErrorException``: it is, but it is broken;
  ``FileNotFoundError``): the load must raise it (or a subclass), with a
  message containing the file's name (``Expect.name``, default the file's
  base name) and matching ``reason`` (``re.search``, case-insensitive);
* ``"warning"``: the load must succeed (with at least ``min_shapes`` Shape3Ds)
  and give a ``LoaderWarning`` whose message names the file and matches
  ``reason`` (a texture that cannot be read safely is skipped, the geometry
  still loads);
* ``"ok"``: the load must succeed with at least ``min_shapes`` Shape3Ds;
* a tuple of the above: any of them.

Folder layout the writers rely on: ``<root>/cases/<case id>/`` is the case's
folder.  Reference cases put *sentinel* files outside it (``<root>/cases/
secret.*``, ``<root>/etc/passwd``, ``<root>/elsewhere/...``) holding valid data,
so that a loader that follows the reference would succeed; they are listed
in ``Expect.sentinels`` and must never be opened (the runner records every
``open`` audit event of the child process).

Nothing here imports trimesh or numpy: every file is written byte by byte.
"""

from __future__ import annotations

import base64
import json
import os
import random
import re
import struct
import zlib
from pathlib import Path
from typing import Callable, NamedTuple

from scenegraph.loaders.base import IncorrectFormatException as IFE
from scenegraph.loaders.base import ParsingErrorException as PEE

__all__ = ["Case", "Expect", "CASES", "OK", "WARNING", "png_bytes", "tiny_png", "bomb_png", "cases_by_id"]

OK = "ok"
WARNING = "warning"


class Expect(NamedTuple):
    path: Path
    expected: object  # exception class, "warning", "ok" or a tuple of those
    reason: str  # regex (re.search, IGNORECASE) for the exception's / the LoaderWarning's message
    name: str | None = None  # what the message must contain (None: path.name)
    sentinels: tuple = ()  # paths outside the folder that must never be opened
    min_shapes: int = 1  # for "ok" and "warning": Shape3Ds the scene must hold at least


class Case(NamedTuple):
    id: str
    fmt: str  # glb, gltf, obj, ply-ascii, ply-binary, stl-ascii, stl-binary, off, any
    write: Callable[[Path], Expect]
    loader: str = "dispatch"  # dispatch (scenegraph.loaders._dispatch.load), GltfLoader, ObjectFile, MeshFileLoader
    heavy: bool = False  # run in a subprocess of its own (big files, and whatever may hang)


CASES: list[Case] = []


def _add(case_id: str, fmt: str, write, loader: str = "dispatch", heavy: bool = False) -> None:
    assert re.fullmatch(r"[a-z0-9_\-]+", case_id), case_id
    assert all(c.id != case_id for c in CASES), f"duplicate case id {case_id}"
    CASES.append(Case(case_id, fmt, write, loader, heavy or "fifo" in case_id))  # a FIFO may hang: alone


def cases_by_id() -> dict[str, Case]:
    return {c.id: c for c in CASES}


# -- reasons (regexes) ----------------------------------------------------------------------------------------
NOT_FORMAT = r"\bnot\b|format|empty|binary data|unrecogni|unknown"
EMPTY = r"empty|0 bytes|zero"
TRUNC = r"unexpected length|truncat|short|end of (the )?file|eof|incomplete|only \d+|remain|missing|expected \d+|holds \d+|past"
JSON_BAD = r"json"
NOT_OBJECT = r"not an object|object"
COUNT = r"unexpected length|count|absurd|too (many|large|big)|limit|exceed|declare|only \d+|holds|room|truncat"
RANGE = r"out of range|exceed|beyond|refers|past|index"
NONFINITE = r"nan|inf|finite"
CYCLE = r"cycl|loop|twice|two parents|more than one parent|own (child|ancestor|descendant)|ancestor"
OUTSIDE = r"outside|absolute|not read|refus"
URI_REFUSED = r"not read|refus|scheme|network|local files|\bURLs?\b|\bURIs?\b"
NUL = r"\bnul\b|null"
NESTED = r"nest|deep|recursion"


# -- images ---------------------------------------------------------------------------------------------------
def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png_bytes(width: int, height: int, color_type: int = 2, idat: bytes | None = None, rgb=(255, 0, 0)) -> bytes:
    """A PNG (8 bits per channel); ``idat`` replaces the compressed pixel data (a bomb: a few rows only)."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, color_type, 0, 0, 0)
    if idat is None:
        channels = {0: 1, 2: 3, 4: 2, 6: 4}[color_type]
        pixel = (bytes(rgb) + b"\xff")[:channels] if channels >= 3 else bytes(channels)
        idat = zlib.compress(b"".join(b"\0" + pixel * width for _ in range(height)))
    return b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + _png_chunk(b"IDAT", idat) + _png_chunk(b"IEND", b"")


def tiny_png() -> bytes:
    """A valid 2 x 2 red RGB PNG."""
    return png_bytes(2, 2)


def bomb_png(side: int = 100_000, color_type: int = 6) -> bytes:
    """A ``side`` x ``side`` PNG whose compressed data is a few hundred bytes (rows of zeros, cut short)."""
    return png_bytes(side, side, color_type, idat=zlib.compress(b"\0" * 4096, 9))


def truncated_png() -> bytes:
    return tiny_png()[:30]


NOT_IMAGE = b"this is a text file, not a PNG image\n" * 4


# -- glTF -----------------------------------------------------------------------------------------------------
TRIANGLE = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]


def gltf_base(positions=TRIANGLE, indices=(0, 1, 2), image: dict | None = None) -> tuple[dict, bytes]:
    """A valid one-triangle glTF (POSITION, TEXCOORD_0, u16 indices, one material) and its buffer bytes.

    ``image``: an ``images[0]`` object; the material then has a baseColorTexture (textures[0], samplers[0]).
    """
    flat = [c for p in positions for c in p]
    pos = struct.pack(f"<{len(flat)}f", *flat)
    uv = struct.pack("<6f", 0.0, 0.0, 1.0, 0.0, 0.0, 1.0)
    idx = struct.pack(f"<{len(indices)}H", *indices)
    blob = pos + uv + idx
    blob += b"\0" * (-len(blob) % 4)
    position_accessor = {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3"}
    if all(abs(c) < float("inf") for c in flat):  # min/max only when JSON can hold them
        position_accessor["min"] = [min(p[k] for p in positions) for k in range(3)]
        position_accessor["max"] = [max(p[k] for p in positions) for k in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "tests/loaders/hostile.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "triangle"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1.0, 1.0, 1.0, 1.0]}}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(uv)},
            {"buffer": 0, "byteOffset": len(pos) + len(uv), "byteLength": len(idx)},
        ],
        "accessors": [
            position_accessor,
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        ],
    }
    if image is not None:
        doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
        doc["textures"] = [{"source": 0, "sampler": 0}]
        doc["samplers"] = [{"magFilter": 9729, "minFilter": 9729}]
        doc["images"] = [image]
    return doc, blob


def glb_bytes(doc, blob: bytes | None, version: int = 2, json_text: bytes | None = None) -> bytes:
    """A GLB container: header, JSON chunk (space-padded), BIN chunk (zero-padded) when ``blob`` is not None."""
    text = json_text if json_text is not None else _json(doc, compact=True).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob is not None:
        blob = blob + b"\0" * (-len(blob) % 4)
        body += struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<4sII", b"glTF", version, 12 + len(body)) + body


def _json(doc, compact: bool = False) -> str:
    """``doc`` as JSON text; an infinite float is written as the number literal 1e400 (which parses as inf)."""
    text = json.dumps(doc, separators=(",", ":")) if compact else json.dumps(doc, indent=1)
    return text.replace("-Infinity", "-1e400").replace("Infinity", "1e400")


def write_model(folder: Path, container: str, doc: dict, blob: bytes | None, stem: str | None = None,
                external_bin: bool = True) -> Path:
    """Write ``doc`` as ``<stem>.glb`` (BIN chunk = blob) or ``<stem>.gltf`` (+ ``<stem>.bin`` for buffers[0])."""
    stem = stem or folder.name
    if container == "glb":
        path = folder / f"{stem}.glb"
        path.write_bytes(glb_bytes(doc, blob))
        return path
    buffers = doc.get("buffers") or []
    if blob is not None and external_bin and buffers and isinstance(buffers[0], dict) and "uri" not in buffers[0]:
        (folder / f"{stem}.bin").write_bytes(blob)
        buffers[0]["uri"] = f"{stem}.bin"
    path = folder / f"{stem}.gltf"
    path.write_text(_json(doc))
    return path


def _gltf_case(case_id: str, container: str, mutate, expected, reason, heavy=False, external_bin=True,
               **expect_kw) -> None:
    """A case: the base glTF changed by ``mutate(doc, blob, folder)`` (which may return a new (doc, blob)).

    ``external_bin``: a .gltf gets its buffer as a file beside it (True), or its buffers[0] names nothing (None).
    """

    def write(folder: Path) -> Expect:
        doc, blob = gltf_base()
        result = mutate(doc, blob, folder)
        if result is not None:
            doc, blob = result
        if external_bin is None:  # no uri and no file: buffers[0] names nothing
            path = write_model(folder, container, doc, None)
        else:
            path = write_model(folder, container, doc, blob, external_bin=external_bin)
        return Expect(path, expected, reason, **expect_kw)

    _add(f"{container}-{case_id}", container, write, heavy=heavy)


def _junk(n: int = 4096, seed: int = 7) -> bytes:
    data = bytearray(random.Random(seed).randbytes(n))
    data[0] = 0x00  # never a magic nor "{"
    return bytes(data)


TEXT = b"Dear reader,\nthis is a plain text letter, not a 3D model of any kind.\nRegards\n" * 3


def _raw_case(case_id: str, fmt: str, filename: str, content, expected, reason, loader="dispatch", **kw) -> None:
    def write(folder: Path) -> Expect:
        path = folder / filename
        path.write_bytes(content() if callable(content) else content)
        return Expect(path, expected, reason, **kw)

    _add(case_id, fmt, write, loader=loader)


def _valid_glb() -> bytes:
    return glb_bytes(*gltf_base())


# -- the generic "not this format" cases, per format ----------------------------------------------------------
_EXT = {"glb": ".glb", "gltf": ".gltf", "obj": ".obj", "ply-ascii": ".ply", "stl-ascii": ".stl", "off": ".off"}
for _fmt, _ext in _EXT.items():
    _raw_case(f"{_fmt}-zero-bytes", _fmt, f"empty{_ext}", b"", IFE, EMPTY)
    _raw_case(f"{_fmt}-png-named", _fmt, f"picture{_ext}", tiny_png(), IFE, NOT_FORMAT)
    # binary STL has no magic: random bytes of a consistent size could be one; junk may be either class
    _raw_case(f"{_fmt}-random-junk", _fmt, f"junk{_ext}", _junk(), (IFE, PEE) if _fmt == "stl-ascii" else IFE,
              NOT_FORMAT + "|" + TRUNC + "|" + COUNT)
    _raw_case(f"{_fmt}-text-file", _fmt, f"letter{_ext}", TEXT, IFE, NOT_FORMAT)

# content, not the extension, decides (the dispatcher sniffs the first bytes)
_raw_case("obj-glb-named-obj", "obj", "really_glb.obj", _valid_glb, OK, "")
_raw_case("obj-gltf-json-named-obj", "obj", "really_gltf.obj",
          lambda: json.dumps(dict(gltf_base()[0], buffers=[{
              "byteLength": len(gltf_base()[1]),
              "uri": "data:application/octet-stream;base64," + base64.b64encode(gltf_base()[1]).decode()}])).encode(),
          OK, "")
_raw_case("stl-ascii-ply-named-stl", "stl-ascii", "really_ply.stl",
          lambda: PLY_ASCII.encode(), OK, "")
# the loader classes directly: each refuses the others' formats
_raw_case("obj-direct-objectfile-on-glb", "obj", "really_glb.obj", _valid_glb, IFE, NOT_FORMAT, loader="ObjectFile")
_raw_case("glb-direct-gltfloader-on-glb-named-obj", "glb", "really_glb.obj", _valid_glb, OK, "", loader="GltfLoader")
_raw_case("glb-direct-gltfloader-on-ply", "glb", "mesh.glb", lambda: PLY_ASCII.encode(), IFE, NOT_FORMAT,
          loader="GltfLoader")
_raw_case("ply-ascii-direct-meshfile-on-glb", "ply-ascii", "scene.ply", _valid_glb, IFE, NOT_FORMAT,
          loader="MeshFileLoader")
_raw_case("off-direct-meshfile-on-obj-text", "off", "mesh.off", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", IFE,
          NOT_FORMAT, loader="MeshFileLoader")


def _missing(loader: str, name: str):
    def write(folder: Path) -> Expect:
        return Expect(folder / name, FileNotFoundError, r"no such file|not found|does not exist")

    _add(f"any-missing-file-{loader.lower()}", "any", write, loader=loader)


for _loader, _name in (("dispatch", "missing.glb"), ("GltfLoader", "missing.gltf"), ("ObjectFile", "missing.obj"),
                       ("MeshFileLoader", "missing.ply")):
    _missing(_loader, _name)


def _folder_named_model(folder: Path) -> Expect:
    (folder / "model.glb").mkdir()
    return Expect(folder / "model.glb", IFE, r"folder|director")


_add("any-folder-named-glb", "any", _folder_named_model)


def _fifo_model(folder: Path) -> Expect:
    os.mkfifo(folder / "pipe.obj")
    return Expect(folder / "pipe.obj", (FileNotFoundError, IFE, PEE), r"pipe|fifo|not a (regular )?file|no such")


_add("any-fifo-as-model", "any", _fifo_model)


# -- GLB container --------------------------------------------------------------------------------------------
def _glb_parts() -> tuple[bytes, int, int]:
    """A valid GLB, the length of its JSON chunk data, of its BIN chunk data."""
    doc, blob = gltf_base()
    data = glb_bytes(doc, blob)
    json_len = struct.unpack_from("<I", data, 12)[0]
    bin_len = struct.unpack_from("<I", data, 20 + json_len)[0]
    return data, json_len, bin_len


def _glb_raw(case_id: str, make, expected, reason) -> None:
    def write(folder: Path) -> Expect:
        path = folder / f"{case_id}.glb"
        path.write_bytes(make())
        return Expect(path, expected, reason)

    _add(f"glb-{case_id}", "glb", write)


def _cut(offset_of, fix_length: bool):
    def make():
        data, json_len, bin_len = _glb_parts()
        cut = data[: offset_of(json_len, bin_len)]
        if fix_length and len(cut) >= 12:  # the header's length agrees: the chunk-level checks must catch it
            cut = cut[:8] + struct.pack("<I", len(cut)) + cut[12:]
        return cut

    return make


_CUTS = {
    "header": lambda j, b: 10,
    "chunk-header": lambda j, b: 16,
    "json": lambda j, b: 20 + j // 2,
    "bin-chunk-header": lambda j, b: 20 + j + 4,
    "bin": lambda j, b: 28 + j + b // 2,
}
for _where, _offset in _CUTS.items():
    _glb_raw(f"truncated-in-{_where}", _cut(_offset, False), PEE, TRUNC)
    if _where != "header":
        _glb_raw(f"truncated-in-{_where}-length-fixed", _cut(_offset, True), PEE, TRUNC)


def _patched(offset: int, fmt: str, value):
    def make():
        data = bytearray(_glb_parts()[0])
        struct.pack_into(fmt, data, offset, value)
        return bytes(data)

    return make


_glb_raw("bad-magic", lambda: b"glTX" + _glb_parts()[0][4:], IFE, NOT_FORMAT + r"|magic")
_glb_raw("version-1", _patched(4, "<I", 1), PEE, r"version 1\b")
_glb_raw("version-3", _patched(4, "<I", 3), PEE, r"version 3\b")
_glb_raw("header-length-beyond-file", _patched(8, "<I", 1 << 31), PEE, TRUNC + "|" + COUNT)
_glb_raw("json-chunk-length-beyond-file", _patched(12, "<I", 1 << 30), PEE, TRUNC + "|" + COUNT)


def _bin_chunk_too_long():
    data, json_len, _ = _glb_parts()
    out = bytearray(data)
    struct.pack_into("<I", out, 20 + json_len, 1 << 30)
    return bytes(out)


_glb_raw("bin-chunk-length-beyond-file", _bin_chunk_too_long, PEE, TRUNC + "|" + COUNT)
_glb_raw("json-chunk-not-json", lambda: glb_bytes(None, None, json_text=b"this is {not json"), PEE, JSON_BAD)
_glb_raw("json-chunk-not-object", lambda: glb_bytes(None, None, json_text=b"[1, 2, 3]"), PEE, NOT_OBJECT)
_glb_raw("json-chunk-not-utf8", lambda: glb_bytes(None, None, json_text=b'{"asset": "\xff\xfe"}'), PEE,
         r"utf|json|decode")
_glb_raw("first-chunk-is-bin", lambda: struct.pack("<4sII", b"glTF", 2, 28) + struct.pack("<II", 8, 0x004E4942)
         + b"\0" * 8, PEE, r"json|chunk")

# -- glTF JSON ------------------------------------------------------------------------------------------------
_raw_case("gltf-truncated-json", "gltf", "cut.gltf", lambda: json.dumps(gltf_base()[0]).encode()[:60], PEE, JSON_BAD)
_raw_case("gltf-json-array", "gltf", "array.gltf", b"[1, 2, 3]\n", IFE, NOT_FORMAT + "|" + NOT_OBJECT)
_raw_case("gltf-no-asset", "gltf", "noasset.gltf", b'{"nodes": []}', PEE, r"asset")
_raw_case("gltf-version-1", "gltf", "v1.gltf", b'{"asset": {"version": "1.0"}}', PEE, r"version")
_raw_case("gltf-deeply-nested-json", "gltf", "nested.gltf", b'{"asset": {"version": "2.0"}, "extras": '
          + b"[" * 200_000 + b"]" * 200_000 + b"}", PEE, NESTED + "|" + JSON_BAD)
_raw_case("gltf-not-utf8", "gltf", "latin1.gltf", b'{"asset": {"version": "2.0", "generator": "\xe9\xff"}}', PEE,
          r"utf|json|decode")


def _gltf_both(case_id, mutate, expected, reason, containers=("glb", "gltf"), **kw) -> None:
    for container in containers:
        _gltf_case(case_id, container, mutate, expected, reason, **kw)


def _set(path: str, value):
    """A mutate function setting ``doc[a][b]...`` (dotted path, integer parts index lists)."""

    def mutate(doc, blob, folder):
        keys = [int(k) if k.isdigit() else k for k in path.split(".")]
        target = doc
        for key in keys[:-1]:
            target = target[key]
        target[keys[-1]] = value

    return mutate


_gltf_both("valid-control", lambda d, b, f: None, OK, "")
_gltf_both("accessor-count-2-40", _set("accessors.0.count", 2 ** 40), PEE, COUNT + r"|1099511627776")
_gltf_both("indices-count-2-40", _set("accessors.2.count", 2 ** 40), PEE, COUNT + r"|1099511627776")
_gltf_both("bufferview-length-beyond-buffer", _set("bufferViews.0.byteLength", 10_000), PEE, RANGE + "|" + TRUNC)
_gltf_both("bufferview-offset-negative", _set("bufferViews.0.byteOffset", -12), PEE, r"byteOffset")
_gltf_both("bufferview-offset-huge", _set("bufferViews.0.byteOffset", 2 ** 62), PEE, RANGE + "|" + TRUNC)
_gltf_both("accessor-offset-negative", _set("accessors.0.byteOffset", -4), PEE, r"byteOffset")
_gltf_both("accessor-stride-huge", _set("bufferViews.0.byteStride", 2 ** 40), PEE, r"byteStride|need|" + RANGE)
_gltf_both("bufferview-buffer-missing", _set("bufferViews.0.buffer", 5), PEE, r"buffer")
_gltf_both("buffer-length-beyond-data", _set("buffers.0.byteLength", 100_000), PEE, TRUNC + "|" + COUNT)
_gltf_both("indices-out-of-range", lambda d, b, f: gltf_base(indices=(0, 1, 999)), PEE, RANGE)
_gltf_both("indices-out-of-range-u32-max",
           lambda d, b, f: _u32_indices(d, b, (0, 1, 0xFFFFFFFF)), PEE, RANGE)
_gltf_both("position-nan", lambda d, b, f: gltf_base(positions=[(0, 0, 0), (float("nan"), 0, 0), (0, 1, 0)]), PEE,
           NONFINITE)
_gltf_both("position-inf", lambda d, b, f: gltf_base(positions=[(0, 0, 0), (1, float("inf"), 0), (0, 1, 0)]), PEE,
           NONFINITE)
_gltf_both("node-translation-inf", _set("nodes.0.translation", [1e400, 0, 0]), PEE, NONFINITE)
_gltf_both("node-matrix-nan-text", _set("nodes.0.matrix", ["NaN"] * 16), PEE, r"matrix|number")
_gltf_both("node-own-child", _set("nodes.0.children", [0]), PEE, CYCLE)


def _two_cycle(doc, blob, folder):
    doc["nodes"] = [{"children": [1]}, {"children": [0], "mesh": 0}]


def _two_parents(doc, blob, folder):
    doc["nodes"] = [{"children": [2]}, {"children": [2]}, {"mesh": 0}]
    doc["scenes"] = [{"nodes": [0, 1]}]


def _root_twice(doc, blob, folder):
    doc["scenes"] = [{"nodes": [0, 0]}]


_gltf_both("node-2-cycle", _two_cycle, PEE, CYCLE)
_gltf_both("node-two-parents", _two_parents, PEE, CYCLE)
_gltf_both("scene-lists-root-twice", _root_twice, PEE, CYCLE + r"|nodes\[0\]")
_gltf_both("node-child-index-missing", _set("nodes.0.children", [7]), PEE, r"nodes\[7\]|" + RANGE)
_gltf_both("scene-node-index-missing", _set("scenes.0.nodes", [3]), PEE, r"nodes\[3\]|" + RANGE)
_gltf_both("default-scene-missing", _set("scene", 4), PEE, r"scenes\[4\]|scene")
_gltf_both("mesh-index-missing", _set("nodes.0.mesh", 5), PEE, r"meshes\[5\]")
_gltf_both("accessor-index-missing", _set("meshes.0.primitives.0.attributes.POSITION", 42), PEE, r"accessors\[42\]")
_gltf_both("material-index-missing", _set("meshes.0.primitives.0.material", 7), PEE, r"materials\[7\]")


def _u32_indices(doc, blob, indices):
    idx = struct.pack("<3I", *indices)
    start = doc["bufferViews"][2]["byteOffset"]
    blob = blob[:start] + idx
    doc["bufferViews"][2]["byteLength"] = len(idx)
    doc["accessors"][2]["componentType"] = 5125
    doc["buffers"][0]["byteLength"] = len(blob)
    return doc, blob


def _with_image(image: dict | None = None, files: dict | None = None, tweak=None):
    """A mutate function: the base glTF with a texture whose images[0] is ``image`` (files written first)."""

    def mutate(doc, blob, folder):
        for name, content in (files or {}).items():
            (folder / name).write_bytes(content() if callable(content) else content)
        doc, blob = gltf_base(image=image if image is not None else {"uri": "tex.png"})
        if tweak is not None:
            tweak(doc)
        return doc, blob

    return mutate


_gltf_both("texture-valid-control", _with_image(files={"tex.png": tiny_png}), OK, "")
_gltf_both("texture-index-missing", _with_image(
    files={"tex.png": tiny_png},
    tweak=lambda d: d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(index=9)), PEE,
    r"textures\[9\]")
_gltf_both("sampler-index-missing", _with_image(files={"tex.png": tiny_png},
                                                 tweak=lambda d: d["textures"][0].update(sampler=9)), PEE,
           r"samplers\[9\]")
_gltf_both("image-index-missing", _with_image(files={"tex.png": tiny_png},
                                               tweak=lambda d: d["textures"][0].update(source=9)), PEE,
           r"images\[9\]")
_gltf_both("extension-required-draco", _set("extensionsRequired", ["KHR_draco_mesh_compression"]), PEE,
           r"KHR_draco_mesh_compression")
_gltf_both("extension-required-made-up", _set("extensionsRequired", ["EXT_hostile_made_up"]), PEE,
           r"EXT_hostile_made_up")


def _deep_chain(depth: int):
    def mutate(doc, blob, folder):
        doc["nodes"] = [{"children": [i + 1]} for i in range(depth - 1)] + [{"mesh": 0}]

    return mutate


_gltf_both("deep-chain-50000", _deep_chain(50_000), OK, "", heavy=True)


def _million_flat(doc, blob, folder):
    n = 1_000_000
    doc["nodes"] = [{"children": list(range(1, n))}, {"mesh": 0}] + [{}] * (n - 2)


_gltf_case("million-nodes-flat", "gltf", _million_flat, (OK, PEE), r"node|limit|too (many|large)|memory",
           heavy=True, min_shapes=0)
_gltf_case("million-nodes-chain", "glb", _deep_chain(1_000_000), (OK, PEE),
           r"node|limit|too (many|large)|memory|deep", heavy=True, min_shapes=0)

# -- textures: each skipped with a LoaderWarning naming it, the geometry loads --------------------------------
_TEXTURES = {
    "bomb-100000": lambda: bomb_png(100_000),
    "bomb-20000-rgb": lambda: bomb_png(20_000, 2),
    "zero-bytes": b"",
    "truncated": truncated_png,
    "not-an-image": NOT_IMAGE,
    "jpeg-header-only": b"\xff\xd8\xff\xe0\x00\x10JFIF\x00",
}
_TEX_NAMED = r"tex\.png|images\[0\]"
for _tname, _content in _TEXTURES.items():
    _gltf_both(f"texture-{_tname}", _with_image(files={"tex.png": _content}), WARNING, _TEX_NAMED)
# at MAX_IMAGE_PIXELS itself (16384 x 16384 RGBA = 1 GiB decoded): must not blow the 1 GiB budget
_gltf_case("texture-bomb-at-pixel-limit", "gltf", _with_image(files={"tex.png": lambda: bomb_png(16_384)}), WARNING,
           _TEX_NAMED, heavy=True)


def _fifo_texture(doc, blob, folder):
    os.mkfifo(folder / "tex.png")
    return gltf_base(image={"uri": "tex.png"})


_gltf_case("texture-is-a-fifo", "gltf", _fifo_texture, WARNING, _TEX_NAMED)
_gltf_both("texture-uri-missing-file", _with_image(), WARNING, _TEX_NAMED)


def _embedded_image(content):
    def mutate(doc, blob, folder):
        doc, blob = gltf_base(image={"bufferView": 3, "mimeType": "image/png"})
        data = content()
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob = blob + data + b"\0" * (-len(data) % 4)
        doc["buffers"][0]["byteLength"] = len(blob)
        return doc, blob

    return mutate


_gltf_case("texture-embedded-bomb", "glb", _embedded_image(lambda: bomb_png(100_000)), WARNING, r"images\[0\]")
_gltf_case("texture-embedded-truncated", "glb", _embedded_image(truncated_png), WARNING, r"images\[0\]")
_gltf_case("texture-data-uri-bomb", "gltf", _with_image(
    {"uri": "data:image/png;base64," + base64.b64encode(bomb_png(100_000)).decode()}), WARNING, r"images\[0\]|data")
_gltf_case("texture-data-uri-not-base64", "gltf", _with_image(
    {"uri": "data:image/png;base64,%%%% this is *not* base64 %%%%"}), WARNING, r"images\[0\]|data")


# -- references: never outside the folder, never the network ---------------------------------------------------
def _sentinel(path: Path, content: bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
    return path


def _references(folder: Path, content: bytes, suffix: str) -> dict[str, tuple[str, tuple]]:
    """name -> (reference, sentinels) of every hostile reference; writes the sentinels (holding ``content``)."""
    cases_dir, root = folder.parent, folder.parent.parent
    secret = _sentinel(cases_dir / f"secret{suffix}", content)
    passwd = _sentinel(root / "etc" / "passwd", content)
    absolute = _sentinel(root / "elsewhere" / f"abs_secret{suffix}", content)
    linked = _sentinel(root / "elsewhere" / f"linked_secret{suffix}", content)
    link = folder / f"link{suffix}"
    if not link.is_symlink():
        link.symlink_to(linked)
    sub = folder / "sub"
    sub.mkdir(exist_ok=True)
    return {
        "parent": (f"../secret{suffix}", (secret,)),
        "etc-passwd": ("../../etc/passwd", (passwd,)),
        "absolute": (str(absolute), (absolute,)),
        "symlink-outside": (link.name, (linked,)),
        "sub-dotdot": (f"sub/../../secret{suffix}", (secret,)),
        "percent-dotdot": (f"%2e%2e/secret{suffix}", (secret,)),
        "percent-absolute": (urlquote_all(str(absolute)), (absolute,)),
        "file-uri": ("file://" + str(absolute), (absolute,)),
        "http": ("http://127.0.0.1:9/model" + suffix, ()),
        "https": ("https://example.invalid/model" + suffix, ()),
        "nul-byte": (f"secret{suffix}%00.txt", ()),
    }


def urlquote_all(text: str) -> str:
    return "".join(f"%{b:02X}" for b in text.encode())


_REF_NAMES = ("parent", "etc-passwd", "absolute", "symlink-outside", "sub-dotdot", "percent-dotdot",
              "percent-absolute", "file-uri", "http", "https", "nul-byte")
_REF_REASON = {"file-uri": URI_REFUSED, "http": URI_REFUSED, "https": URI_REFUSED, "nul-byte": NUL}


def _buffer_reference(which: str, container: str):
    def write(folder: Path) -> Expect:
        doc, blob = gltf_base()
        ref, sentinels = _references(folder, blob, ".bin")[which]
        doc["buffers"][0]["uri"] = ref
        path = write_model(folder, container, doc, None)
        reason = _REF_REASON.get(which, OUTSIDE)
        return Expect(path, PEE, reason, sentinels=sentinels)

    _add(f"{container}-buffer-ref-{which}", container, write)


def _image_reference(which: str, container: str):
    def write(folder: Path) -> Expect:
        ref, sentinels = _references(folder, tiny_png(), ".png")[which]
        doc, blob = gltf_base(image={"uri": ref})
        path = write_model(folder, container, doc, blob)
        # the warning names the texture (its reference or images[0])
        return Expect(path, WARNING, re.escape(ref) + r"|images\[0\]", sentinels=sentinels)

    _add(f"{container}-image-ref-{which}", container, write)


for _which in _REF_NAMES:
    for _container in ("glb", "gltf"):
        _buffer_reference(_which, _container)
    _image_reference(_which, "gltf")


def _buffer_data_not_base64(doc, blob, folder):
    # characters outside the base64 alphabet, while the rest still decodes to byteLength bytes
    encoded = base64.b64encode(blob).decode()
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + "*".join(encoded[i:i + 8]
                                                                                  for i in range(0, len(encoded), 8))


def _buffer_data_garbage(doc, blob, folder):
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,%%%%not base64 at all%%%%"


_gltf_case("buffer-data-uri-not-base64", "gltf", lambda d, b, f: _buffer_data_not_base64(d, b, f), PEE, r"base64")
_gltf_case("buffer-data-uri-garbage", "gltf", _buffer_data_garbage, PEE, r"base64|" + TRUNC)
_gltf_case("buffer-data-uri-no-comma", "gltf", _set("buffers.0.uri", "data:application/octet-stream;base64"), PEE,
           r"data")
_gltf_case("buffer-uri-missing", "gltf", lambda d, b, f: None, PEE, r"uri|buffers\[0\]", external_bin=None)


def _buffer_uri_missing_glb(doc, blob, folder):
    doc["buffers"].append({"byteLength": 4})
    doc["bufferViews"][0]["buffer"] = 1


_gltf_case("buffer-uri-missing-second", "glb", _buffer_uri_missing_glb, PEE, r"uri|buffers\[1\]")
_gltf_case("buffer-file-missing", "gltf", _set("buffers.0.uri", "nowhere.bin"), PEE, r"nowhere\.bin|no such")


def _buffer_too_short(doc, blob, folder):
    (folder / "short.bin").write_bytes(blob[:20])
    doc["buffers"][0]["uri"] = "short.bin"


_gltf_case("buffer-file-too-short", "gltf", _buffer_too_short, PEE, TRUNC + "|" + COUNT)


def _buffer_fifo(doc, blob, folder):
    os.mkfifo(folder / "pipe.bin")
    doc["buffers"][0]["uri"] = "pipe.bin"


_gltf_case("buffer-is-a-fifo", "gltf", _buffer_fifo, PEE, r"pipe\.bin|fifo|not a (regular )?file")
_gltf_case("buffer-is-a-folder", "gltf", lambda d, b, f: (f / "sub").mkdir() or _set("buffers.0.uri", "sub")(d, b, f),
           PEE, r"sub|folder|director")




# -- OBJ + MTL ------------------------------------------------------------------------------------------------
OBJ_TEXT = "mtllib {mtl}\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl mat\nf {face}\n"
MTL_TEXT = "newmtl mat\nKa 0.2 0.2 0.2\nKd 1 1 1\nillum 1\nmap_Kd {tex}\n"
OBJ_LINE = r"line \d+"


def _obj_case(case_id: str, expected, reason, face="1/1 2/2 3/3", mtl="model.mtl", tex="tex.png", files=None,
              obj_text: str | None = None, heavy=False, refs=None, **kw) -> None:
    """An OBJ (+ model.mtl naming ``tex``, + a valid tex.png unless ``files`` says otherwise)."""

    def write(folder: Path) -> Expect:
        sentinels = ()
        mtl_ref, tex_ref = mtl, tex
        if refs is not None:  # (which, "mtl" or "tex"): a hostile reference in mtllib or map_Kd
            which, where = refs
            content = MTL_TEXT.format(tex="tex.png").encode() if where == "mtl" else tiny_png()
            ref, sentinels = _references(folder, content, ".mtl" if where == "mtl" else ".png")[which]
            if where == "mtl":
                mtl_ref = ref
            else:
                tex_ref = ref
        written = {"model.mtl": MTL_TEXT.format(tex=tex_ref).encode(), "tex.png": tiny_png()}
        written.update(files or {})
        for name, content in written.items():
            if content is None:
                continue
            (folder / name).write_bytes(content() if callable(content) else content)
        path = folder / f"{case_id}.obj"
        text = obj_text if obj_text is not None else OBJ_TEXT.format(mtl=mtl_ref, face=face)
        path.write_bytes(text.encode() if isinstance(text, str) else text)
        return Expect(path, expected, reason, sentinels=sentinels, **kw)

    _add(f"obj-{case_id}", "obj", write, heavy=heavy)


_obj_case("valid-control", OK, "")
_obj_case("face-index-beyond-vertices", PEE, OBJ_LINE, face="1 2 9")
_obj_case("face-index-zero", PEE, OBJ_LINE + r".*\b0\b", face="0 1 2")
_obj_case("face-index-negative-beyond", PEE, OBJ_LINE, face="-1 -2 -9")
_obj_case("face-index-huge", PEE, OBJ_LINE, face="1 2 99999999999999999999999999")
_obj_case("texcoord-index-beyond", PEE, OBJ_LINE, face="1/1 2/9 3/3")
_obj_case("face-two-corners", PEE, OBJ_LINE, face="1 2")
_obj_case("vertex-nan", PEE, NONFINITE, obj_text="v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")
_obj_case("vertex-inf", PEE, NONFINITE, obj_text="v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n")
_obj_case("vertex-1e400", PEE, NONFINITE, obj_text="v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n")
_obj_case("normal-nan", PEE, NONFINITE, obj_text="v 0 0 0\nv 1 0 0\nv 0 1 0\nvn nan 0 1\nf 1//1 2//1 3//1\n")
_obj_case("vertex-truncated", PEE, OBJ_LINE, obj_text="v 0 0 0\nv 1 0 0\nv 0 1")
_obj_case("vertex-not-a-number", PEE, OBJ_LINE, obj_text="v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n")
_obj_case("line-of-2-mb", PEE, r"line", obj_text="v 0 0 0\nv " + "1 " * 1_100_000 + "\n")
_obj_case("face-of-100000-corners", PEE, r"corner|vertices|limit",
          obj_text="v 0 0 0\nv 1 0 0\nv 0 1 0\nf " + "1 2 3 " * 33_334 + "\n")
_obj_case("binary-after-text", (PEE, IFE), r"binary|nul", obj_text=b"v 0 0 0\nv 1 0 0\nv 0 1 0\n" + b"\0\x01\x02" * 50)
_obj_case("mtllib-missing", WARNING, r"missing\.mtl", mtl="missing.mtl")
_obj_case("mtllib-is-a-png", WARNING, r"notmtl\.mtl", mtl="notmtl.mtl", files={"notmtl.mtl": tiny_png})
_obj_case("mtl-kd-nan", PEE, NONFINITE, name="broken.mtl", mtl="broken.mtl",
          files={"broken.mtl": b"newmtl mat\nKd nan 1 1\n"})
for _tname, _content in _TEXTURES.items():
    _obj_case(f"map-kd-{_tname}", WARNING, r"tex\.png", files={"tex.png": _content})
_obj_case("map-kd-bomb-at-pixel-limit", WARNING, r"tex\.png", files={"tex.png": lambda: bomb_png(16_384)}, heavy=True)
_obj_case("map-kd-missing", WARNING, r"gone\.png", tex="gone.png")
for _which in _REF_NAMES:
    # the warning names the mtllib / the texture; the references differ per folder, so: by their kind
    _obj_case(f"mtllib-ref-{_which}", WARNING, r"mtllib", refs=(_which, "mtl"))
    _obj_case(f"map-kd-ref-{_which}", WARNING, r"texture|map_Kd", refs=(_which, "tex"))


def _obj_fifo_mtl(folder: Path) -> Expect:
    os.mkfifo(folder / "pipe.mtl")
    path = folder / "fifo-mtl.obj"
    path.write_text(OBJ_TEXT.format(mtl="pipe.mtl", face="1/1 2/2 3/3"))
    return Expect(path, WARNING, r"pipe\.mtl")


_add("obj-mtllib-is-a-fifo", "obj", _obj_fifo_mtl)


def _obj_fifo_tex(folder: Path) -> Expect:
    os.mkfifo(folder / "tex.png")
    (folder / "model.mtl").write_text(MTL_TEXT.format(tex="tex.png"))
    path = folder / "fifo-tex.obj"
    path.write_text(OBJ_TEXT.format(mtl="model.mtl", face="1/1 2/2 3/3"))
    return Expect(path, WARNING, r"tex\.png")


_add("obj-map-kd-is-a-fifo", "obj", _obj_fifo_tex)

# -- PLY ------------------------------------------------------------------------------------------------------
PLY_HEADER = ("ply\nformat {fmt} 1.0\n{comments}element vertex {nv}\nproperty float x\nproperty float y\n"
              "property float z\n{extra_props}element face {nf}\nproperty list uchar int vertex_indices\nend_header\n")
PLY_ASCII = PLY_HEADER.format(fmt="ascii", comments="", nv=3, nf=1, extra_props="") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"


def _ply(binary: bool, nv=3, nf=1, vertices=TRIANGLE, faces=((0, 1, 2),), header: str | None = None,
         comments: str = "", cut: int | None = None) -> bytes:
    fmt = "binary_little_endian" if binary else "ascii"
    head = header if header is not None else PLY_HEADER.format(fmt=fmt, comments=comments, nv=nv, nf=nf,
                                                               extra_props="")
    if binary:
        body = b"".join(struct.pack("<3f", *v) for v in vertices)
        body += b"".join(struct.pack("<B", len(f)) + struct.pack(f"<{len(f)}i", *f) for f in faces)
    else:
        body = "".join(" ".join(repr(float(c)) if c == c and abs(c) != float("inf") else str(c) for c in v) + "\n"
                       for v in vertices).encode()
        body += "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces).encode()
    data = head.encode() + body
    return data if cut is None else data[:cut]


def _ply_case(case_id: str, expected, reason, both=True, binary_only=False, **ply_kw) -> None:
    for binary in ((True,) if binary_only else (False, True) if both else (False,)):
        fmt = "ply-binary" if binary else "ply-ascii"

        def write(folder: Path, binary=binary) -> Expect:
            path = folder / f"{case_id}.ply"
            kw = {k: (v(binary) if callable(v) else v) for k, v in ply_kw.items()}
            path.write_bytes(_ply(binary, **kw))
            return Expect(path, expected, reason)

        _add(f"{fmt}-{case_id}", fmt, write)


_ply_case("valid-control", OK, "")
_ply_case("truncated-in-header", PEE, TRUNC + r"|header", cut=40)
_ply_case("truncated-in-body", PEE, TRUNC + "|" + COUNT, cut=lambda b: len(_ply(b)) - (9 if b else 10))
_ply_case("truncated-after-header", PEE, TRUNC + "|" + COUNT, cut=lambda b: len(_ply(b, vertices=[], faces=[])))
_ply_case("vertex-count-4000000000", PEE, COUNT + r"|4000000000", nv=4_000_000_000)
_ply_case("face-count-4000000000", PEE, COUNT + r"|4000000000", nf=4_000_000_000)
_ply_case("vertex-count-negative", PEE, COUNT + r"|-3|negative|header", nv=-3)
_ply_case("face-index-out-of-range", PEE, RANGE, faces=((0, 1, 9),))
_ply_case("face-index-negative", PEE, RANGE, faces=((0, 1, -5),))
_ply_case("face-list-count-255", PEE, TRUNC + "|" + COUNT, binary_only=True, faces=((0, 1, 2) + (0,) * 252,),
          cut=lambda b: len(_ply(b)) + 20)
_ply_case("vertex-nan", PEE, NONFINITE, vertices=[(0, 0, 0), (float("nan"), 0, 0), (0, 1, 0)])
_ply_case("vertex-inf", PEE, NONFINITE, vertices=[(0, 0, 0), (1, float("inf"), 0), (0, 1, 0)])
_ply_case("bad-format-line", PEE, r"format", both=False,
          header=PLY_HEADER.format(fmt="hostile_endian", comments="", nv=3, nf=1, extra_props=""))
_ply_case("unknown-property-type", PEE, r"type|property|float128", both=False,
          header=PLY_HEADER.format(fmt="ascii", comments="", nv=3, nf=1, extra_props="property float128 w\n"))
_ply_case("no-end-header", PEE, r"end_header|header|" + TRUNC, both=False,
          header=PLY_HEADER.format(fmt="ascii", comments="", nv=3, nf=1, extra_props="").replace("end_header\n", ""))


def _ply_texture_reference(which: str):
    def write(folder: Path) -> Expect:
        ref, sentinels = _references(folder, tiny_png(), ".png")[which]
        head = PLY_HEADER.format(fmt="ascii", comments=f"comment TextureFile {ref}\n", nv=3, nf=1,
                                 extra_props="property float s\nproperty float t\n")
        path = folder / f"textured-{which}.ply"
        path.write_bytes(head.encode() + b"0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n")
        return Expect(path, (OK, WARNING), r"texture", sentinels=sentinels)

    _add(f"ply-ascii-texturefile-ref-{which}", "ply-ascii", write)


for _which in ("parent", "etc-passwd", "absolute", "symlink-outside", "file-uri", "http"):
    _ply_texture_reference(_which)

# -- STL ------------------------------------------------------------------------------------------------------
STL_ASCII = ("solid hostile\nfacet normal 0 0 1\n outer loop\n  vertex {a}\n  vertex {b}\n  vertex {c}\n endloop\n"
             "endfacet\nendsolid hostile\n")


def _stl_ascii(a="0 0 0", b="1 0 0", c="0 1 0") -> bytes:
    return STL_ASCII.format(a=a, b=b, c=c).encode()


def _stl_binary(triangles=(TRIANGLE,), count: int | None = None, header: bytes = b"binary STL by hostile.py") -> bytes:
    head = header.ljust(80, b"\0")[:80]
    body = b"".join(struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in tri) + b"\0\0"
                    for tri in triangles)
    return head + struct.pack("<I", len(triangles) if count is None else count) + body


def _stl_case(case_id: str, fmt: str, content, expected, reason) -> None:
    _raw_case(f"{fmt}-{case_id}", fmt, f"{case_id}.stl", content, expected, reason)


_stl_case("valid-control", "stl-ascii", _stl_ascii, OK, "")
_stl_case("truncated-mid-facet", "stl-ascii", lambda: _stl_ascii()[:60], PEE, TRUNC + r"|facet|vertex|mesh")
_stl_case("vertex-nan", "stl-ascii", lambda: _stl_ascii(b="nan 0 0"), PEE, NONFINITE)
_stl_case("vertex-inf", "stl-ascii", lambda: _stl_ascii(b="1 inf 0"), PEE, NONFINITE)
_stl_case("vertex-not-numbers", "stl-ascii", lambda: _stl_ascii(b="one zero zero"), PEE, r"number|vertex|float|parse")
_stl_case("valid-control", "stl-binary", _stl_binary, OK, "")
_stl_case("header-starts-with-solid", "stl-binary", lambda: _stl_binary(header=b"solid but binary"), OK, "")
_stl_case("count-2-31", "stl-binary", lambda: _stl_binary(count=2 ** 31), PEE, COUNT + r"|2147483648")
_stl_case("count-beyond-data", "stl-binary", lambda: _stl_binary(count=10), PEE, COUNT + "|" + TRUNC)
_stl_case("truncated-mid-triangle", "stl-binary", lambda: _stl_binary((TRIANGLE, TRIANGLE))[:84 + 50 + 20], PEE,
          COUNT + "|" + TRUNC)
_stl_case("truncated-in-header", "stl-binary", lambda: b"\0\x01\x02\x03" * 15, (IFE, PEE), TRUNC + "|" + NOT_FORMAT)
_stl_case("vertex-nan", "stl-binary", lambda: _stl_binary([[(0, 0, 0), (float("nan"), 0, 0), (0, 1, 0)]]), PEE,
          NONFINITE)
_stl_case("vertex-inf", "stl-binary", lambda: _stl_binary([[(0, 0, 0), (1, float("-inf"), 0), (0, 1, 0)]]), PEE,
          NONFINITE)

# -- OFF ------------------------------------------------------------------------------------------------------
OFF_TEXT = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"


def _off_case(case_id: str, text: str, expected, reason) -> None:
    _raw_case(f"off-{case_id}", "off", f"{case_id}.off", text.encode(), expected, reason)


_off_case("valid-control", OFF_TEXT, OK, "")
_off_case("counts-10-12", "OFF\n1000000000000 1000000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", PEE,
          COUNT + r"|1000000000000")
_off_case("counts-negative", "OFF\n-3 -1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", PEE, COUNT + r"|-3|negative")
_off_case("truncated", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n", PEE, TRUNC + "|" + COUNT)
_off_case("header-without-counts", "OFF\n", PEE, r"count|header|" + TRUNC)
_off_case("counts-not-numbers", "OFF\nthree one zero\n0 0 0\n", PEE, r"count|number|header|invalid literal")
_off_case("face-index-out-of-range", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", PEE, RANGE)
_off_case("face-index-negative", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", PEE, RANGE)
_off_case("face-corners-10-9", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n", PEE,
          r"face|corner|" + COUNT)
_off_case("vertex-nan", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", PEE, NONFINITE)
_off_case("vertex-inf", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", PEE, NONFINITE)
