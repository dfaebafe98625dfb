"""MeshFileLoader: PLY, STL and OFF files as Shape3Ds, read here (a Java3D-style Loader).

``MeshFileLoader().load(path)`` returns a :class:`SceneBase` whose scene group
holds one Shape3D per body (an IndexedTriangleArray with normals and vertex or
face colours and a default, lit Material) or a PointArray for a point cloud
(a PLY without faces).  Each shape is a named object (the body's name, or the
file's base name).

The format is told by the content where it has a magic (``ply``, ``OFF``), else
by the extension (STL has none): a PLY named ``.stl`` is read as PLY, as
``scenegraph.load`` does.  The readers are strict (``_mesh_parsers``):
    * PLY: the header is validated (format line, element / property
      declarations of known types, counts in range, ``end_header``); the body
      must hold what the header declares (binary: its length against the
      declared elements; ASCII: the count of values); vertex and face colours
      (red/green/blue[/alpha]) are kept, texture coordinates and TextureFile
      comments are ignored.
    * STL: binary (84-byte header + exactly 50 bytes per declared triangle) or
      ASCII (facet / outer loop / 3 vertex / endloop / endfacet, numbers
      checked, ``endsolid``); several ``solid name ... endsolid`` bodies give one
      Shape3D each, named after the body.
    * OFF: counts, vertex and face lines checked; vertex and face colours kept.

Errors: a file that is not of its format raises IncorrectFormatException, one
that is but cannot be read (truncated, absurd counts, values that are not
numbers, NaN/inf coordinates, indices out of range) ParsingErrorException, both
naming the file and the reason; no numpy exception escapes.
"""

from __future__ import annotations

import os

import numpy as np

from ..components.appearance.appearance import Appearance
from ..components.appearance.material import Material
from ..components.geometry_array import COLOR_4, COORDINATES, NORMALS, IndexedTriangleArray, PointArray
from ..nodes import BranchGroup, Shape3D
from . import _safety
from ._mesh_parsers import read_ply, read_stl
from .base import IncorrectFormatException, LoaderBase, ParsingErrorException, SceneBase

__all__ = ["MeshFileLoader"]

_TYPES = {".ply": "ply", ".stl": "stl", ".off": "off"}
_OFF_MAGIC = (b"OFF", b"COFF", b"NOFF", b"CNOFF", b"STOFF", b"4OFF", b"nOFF")


class MeshFileLoader(LoaderBase):
    """Loads ``.ply``, ``.stl`` and ``.off`` files (module doc)."""

    def load(self, path) -> SceneBase:
        path = self._resolve(path)
        data = _safety.read_bytes(path, path)
        kind = _sniff(data) or _TYPES.get(os.path.splitext(path)[1].lower())
        if kind is None:
            raise IncorrectFormatException(f"{path}: not a PLY, STL or OFF file (by its content or extension)")
        _check_magic(path, kind, data)
        scene, group = SceneBase(), BranchGroup()
        scene.set_scene_group(group)
        default = os.path.splitext(os.path.basename(path))[0]
        for name, body in _bodies(path, kind, data, default):
            group.add_child(body)
            body.set_name(name)
            scene.add_named_object(name, body)
        return scene


def _sniff(data: bytes) -> str | None:
    """"ply" or "off" when the first bytes say so (as ``_dispatch`` sniffs), else None."""
    text = data[:256].lstrip(b"\xef\xbb\xbf \t\r\n")
    if text[:4] in (b"ply\n", b"ply\r"):
        return "ply"
    words = text.split(None, 1)
    if words and words[0] in _OFF_MAGIC:
        return "off"
    return None


def _check_magic(path, kind: str, data: bytes) -> None:
    if not data:
        raise IncorrectFormatException(f"{path}: empty file (0 bytes), not a {kind.upper()} file")
    head = data[:512].lstrip()
    ok = {
        "ply": head[:3] == b"ply",
        "off": b"OFF" in head[:16].upper(),
        "stl": head[:5].lower() == b"solid" or (len(data) >= 84 and not _texty(data[:512])),
    }[kind]
    if not ok:
        raise IncorrectFormatException(f"{path}: not a {kind.upper()} file")


def _texty(head: bytes) -> bool:
    return b"\0" not in head and all(b >= 9 for b in head)


def _bodies(path, kind: str, data: bytes, default: str) -> list:
    if kind == "off":
        return [(default, _shape(path, *_read_off(path, data)))]
    if kind == "ply":
        vertices, faces, vcolors, fcolors = _ply(path, read_ply(path, data))
        if len(faces) == 0:
            return [(default, _points(path, vertices, vcolors))]
        return [(default, _shape(path, vertices, faces, vcolors, fcolors))]
    bodies = [(name, corners) for name, corners in read_stl(path, data)]
    if len(bodies) > 1:
        bodies = [(name, corners) for name, corners in bodies if len(corners)] or bodies[:1]
    if len(bodies) == 1:
        bodies = [(default, bodies[0][1])]
    out, seen = [], set()
    for name, corners in bodies:
        name = name or default
        unique, k = name, 1
        while unique in seen:
            unique, k = f"{name}_{k}", k + 1
        seen.add(unique)
        out.append((unique, _shape(path, corners, np.arange(len(corners)).reshape(-1, 3))))
    return out


def _finite(path, vertices) -> np.ndarray:
    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
    if not np.isfinite(vertices).all():
        bad = int(np.flatnonzero(~np.isfinite(vertices).all(axis=1))[0])
        raise ParsingErrorException(f"{path}: vertex {bad} has a NaN or infinite coordinate")
    return vertices


def _shape(path, vertices, faces, vcolors=None, fcolors=None):
    """A Shape3D of an IndexedTriangleArray: positions, smooth normals, colours (COLOR_4), default Material."""
    vertices = _finite(path, vertices)
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(faces) and (faces.min() < 0 or faces.max() >= len(vertices)):
        raise ParsingErrorException(f"{path}: a face index is out of range ({len(vertices)} vertices)")
    normals = _vertex_normals(vertices, faces)
    fmt = COORDINATES | NORMALS | (COLOR_4 if vcolors is not None or fcolors is not None else 0)
    count = max(len(vertices), 0 if fcolors is None else len(fcolors))
    if count == 0 or len(faces) == 0:
        raise ParsingErrorException(f"{path}: a mesh without vertices or faces")
    ga = IndexedTriangleArray(count, fmt, faces.size)
    padded = np.zeros((count, 3)) if count > len(vertices) else vertices
    padded[: len(vertices)] = vertices
    ga.set_coordinates(0, padded)
    ga.set_coordinate_indices(0, faces.reshape(-1).astype(np.int32))
    ga.set_normals(0, normals)
    ga.set_normal_indices(0, faces.reshape(-1).astype(np.int32))
    if vcolors is not None:
        ga.set_colors(0, _rgba(vcolors))
        ga.set_color_indices(0, faces.reshape(-1).astype(np.int32))
    elif fcolors is not None:
        ga.set_colors(0, _rgba(fcolors))
        ga.set_color_indices(0, np.repeat(np.arange(len(faces), dtype=np.int32), 3))
    shape = Shape3D(ga)
    appearance = Appearance()
    appearance.set_material(Material())
    shape.set_appearance(appearance)
    return shape


def _vertex_normals(vertices, faces) -> np.ndarray:
    normals = np.zeros_like(vertices)
    if len(faces):
        tri = vertices[faces]
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        for k in range(3):
            np.add.at(normals, faces[:, k], cross)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return np.where(length > 0, normals / np.where(length > 0, length, 1), [0.0, 0.0, 1.0]).astype(np.float32)


def _rgba(colors) -> np.ndarray:
    colors = np.asarray(colors, dtype=np.float32)
    if colors.shape[1] == 3:
        colors = np.concatenate([colors, np.ones((len(colors), 1), np.float32)], axis=1)
    return np.clip(colors, 0.0, 1.0)


def _points(path, vertices, colors=None):
    vertices = _finite(path, vertices)
    fmt = COORDINATES | (COLOR_4 if colors is not None else 0)
    pa = PointArray(max(len(vertices), 1), fmt)
    if len(vertices):
        pa.set_coordinates(0, vertices)
        if colors is not None:
            pa.set_colors(0, _rgba(colors))
    return Shape3D(pa, Appearance())


def _ply(path, elements: dict):
    """(vertices, triangles, vertex colours, face colours) of the elements ``read_ply`` gave."""
    vertex = elements.get("vertex")
    if vertex is None or any(c not in vertex for c in "xyz"):
        raise ParsingErrorException(f"{path}: the PLY has no vertex element with x, y and z properties")
    xyz = np.column_stack([np.asarray(vertex[c], dtype=np.float64).reshape(-1) for c in "xyz"])
    vcolors = _colors(vertex)
    faces, fcolors = np.zeros((0, 3), np.int64), None
    face = elements.get("face")
    if face is not None:
        idx = face.get("vertex_indices", face.get("vertex_index"))
        if idx is None:
            if any(len(v) for v in face.values()):
                raise ParsingErrorException(f"{path}: the PLY face element has no vertex_indices list")
            idx = np.zeros((0, 3), np.int64)
        if not isinstance(idx, list) and idx.ndim != 2:
            raise ParsingErrorException(f"{path}: the PLY face property vertex_indices is not a list")
        faces, face_of = _triangulate(path, idx)
        fc = _colors(face)
        if fc is not None and vcolors is None and len(faces):
            fcolors = fc[face_of]
    return xyz, faces, vcolors, fcolors


def _triangulate(path, idx):
    """Fans of the faces' corner lists (an (n, k) array or a list of arrays); triangles and the face of each."""
    if not isinstance(idx, list):
        count, n = idx.shape
        if count == 0:
            return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
        if n < 3:
            raise ParsingErrorException(f"{path}: the PLY faces have {n} corners (fewer than 3)")
        idx = np.asarray(idx, dtype=np.int64)
        faces = np.stack([idx[:, [0, i, i + 1]] for i in range(1, n - 1)], axis=1).reshape(-1, 3)
        return faces, np.repeat(np.arange(count), n - 2)
    faces, face_of = [], []
    for f, corners in enumerate(idx):
        corners = np.asarray(corners, dtype=np.int64)
        if len(corners) < 3:
            raise ParsingErrorException(f"{path}: PLY face {f} has {len(corners)} corners (fewer than 3)")
        faces.append(np.stack([corners[np.zeros(len(corners) - 2, np.int64)], corners[1:-1], corners[2:]], axis=1))
        face_of.append(np.full(len(corners) - 2, f))
    if not faces:
        return np.zeros((0, 3), np.int64), np.zeros(0, np.int64)
    return np.concatenate(faces), np.concatenate(face_of)


def _colors(element: dict):
    channels = [element.get(c) for c in ("red", "green", "blue", "alpha")]
    if any(c is None or isinstance(c, list) or c.ndim != 1 for c in channels[:3]):
        return None
    present = [c.reshape(-1).astype(np.float32) for c in channels if c is not None and not isinstance(c, list)
               and c.ndim == 1]
    scale = 255.0 if channels[0].dtype.kind in "ui" else 1.0
    return np.column_stack(present) / scale


def _read_off(path, data: bytes):
    """(vertices, triangles, vertex colours, face colours) of an OFF file (its colours included)."""
    lines = [ln.split("#", 1)[0].split() for ln in data.decode("utf-8", errors="replace").splitlines()]
    lines = [ln for ln in lines if ln]
    if not lines:
        raise ParsingErrorException(f"{path}: an OFF file without a header line")
    head = lines[0][0]
    rest = head[head.upper().find("OFF") + 3:]
    tokens = ([rest] if rest else []) + lines[0][1:]
    counts, body = (tokens, lines[1:]) if tokens else ((lines[1] if len(lines) > 1 else []), lines[2:])
    try:
        nv, nf = int(counts[0]), int(counts[1])
    except (IndexError, ValueError):
        raise ParsingErrorException(f"{path}: the OFF header has no vertex and face counts") from None
    if nv < 0 or nf < 0:
        raise ParsingErrorException(f"{path}: the OFF header declares a negative count ({nv} vertices, {nf} faces)")
    if nv + nf > len(body):
        raise ParsingErrorException(f"{path}: truncated: the header declares {nv} vertices and {nf} faces "
                                    f"({nv + nf} lines), the body holds {len(body)} lines")
    try:
        vertices = np.asarray([[float(v) for v in ln[:3]] for ln in body[:nv]], dtype=np.float64).reshape(-1, 3)
        faces, face_of, fextra = [], [], []
        for f, ln in enumerate(body[nv:nv + nf]):
            n = int(ln[0])
            corners = [int(v) for v in ln[1:1 + n]]
            if n < 3 or len(corners) != n:
                raise ParsingErrorException(f"{path}: face {f} is not 'n i1 ... in' with n >= 3")
            faces += [[corners[0], corners[i], corners[i + 1]] for i in range(1, n - 1)]
            face_of += [f] * (n - 2)
            fextra.append(ln[1 + n:])
    except (ValueError, IndexError):
        raise ParsingErrorException(f"{path}: a vertex or face line that is not numbers") from None
    vcolors = _off_palette([ln[3:] for ln in body[:nv]], nv)
    fcolors = _off_palette(fextra, nf)
    if fcolors is not None:
        fcolors = fcolors[np.asarray(face_of, dtype=np.int64)]
    return vertices, np.asarray(faces, dtype=np.int64).reshape(-1, 3), vcolors, fcolors


def _off_palette(extra, count):
    if count == 0 or len(extra) != count or any(len(e) not in (3, 4) for e in extra) or len({len(e) for e in extra}) != 1:
        return None
    try:
        colors = np.asarray([[float(v) for v in e] for e in extra], dtype=np.float32)
    except ValueError:
        return None
    return colors / 255.0 if colors.max() > 1.0 else colors
