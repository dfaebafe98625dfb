"""MeshFileLoader: PLY, STL and OFF files as Shape3Ds, read through trimesh (a Java3D-style Loader).

``MeshFileLoader().load(path)`` returns a :class:`SceneBase` whose scene group
holds one Shape3D per body (an IndexedTriangleArray with normals and vertex or
face colours and a default, lit Material) or a PointArray for a point cloud
(a PLY without faces).  Each shape is a named object (the body's name, or the
file's base name).

Where trimesh loses data, the file is read here
    * PLY colours: trimesh drops the vertex colours of a PLY that also has
      texture coordinates (``fuze.ply``, ``multi.ply``) and splits its
      vertices; positions, faces and colours are taken from trimesh's raw
      PLY elements (``metadata['_ply_raw']``) instead.
    * OFF colours: trimesh drops the per-face (and per-vertex) colours of
      OFF files; they are read from the file here.

Errors: a file that is not of its format raises IncorrectFormatException, one
that is but cannot be read (or holds NaN/inf coordinates, or indices out of
range) ParsingErrorException, both naming the file; no trimesh or numpy
exception escapes.
"""

from __future__ import annotations

import io
import os
import warnings

import numpy as np

from ..components.appearance.appearance import Appearance
from ..components.appearance.material import Material
from ..components.geometry_array import COLOR_4, COORDINATES, NORMALS, IndexedTriangleArray, PointArray
from ..nodes import BranchGroup, Shape3D
from . import _safety
from .base import IncorrectFormatException, LoaderBase, ParsingErrorException, SceneBase

__all__ = ["MeshFileLoader"]

_TYPES = {".ply": "ply", ".stl": "stl", ".off": "off"}


class MeshFileLoader(LoaderBase):
    """Loads ``.ply``, ``.stl`` and ``.off`` files (module doc)."""

    def load(self, path) -> SceneBase:
        path = self._resolve(path)
        kind = _TYPES.get(os.path.splitext(path)[1].lower())
        if kind is None:
            raise IncorrectFormatException(f"{path}: not a PLY, STL or OFF file (by its extension)")
        data = _safety.read_bytes(path, path)
        _check_magic(path, kind, data)
        loaded = _trimesh_load(path, kind, data)
        scene, group = SceneBase(), BranchGroup()
        scene.set_scene_group(group)
        default = os.path.splitext(os.path.basename(path))[0]
        for name, body in _bodies(path, kind, loaded, data, default):
            group.add_child(body)
            body.set_name(name)
            scene.add_named_object(name, body)
        return scene


def _check_magic(path, kind: str, data: bytes) -> None:
    head = data[:512].lstrip()
    ok = {
        "ply": head[:3] == b"ply",
        "off": b"OFF" in head[:16].upper(),
        "stl": head[:5].lower() == b"solid" or (len(data) >= 84 and not _texty(data[:512])),
    }[kind]
    if not ok or not data:
        raise IncorrectFormatException(f"{path}: not a {kind.upper()} file")


def _texty(head: bytes) -> bool:
    return b"\0" not in head and all(b >= 9 for b in head)


def _trimesh_load(path, kind: str, data: bytes):
    import trimesh

    try:
        with warnings.catch_warnings(), _quiet():
            warnings.simplefilter("ignore")
            kwargs = {"skip_materials": True} if kind == "ply" else {}
            return trimesh.load(io.BytesIO(data), file_type=kind, process=False, **kwargs)
    except Exception as exc:  # noqa: BLE001 - trimesh raises anything; none may escape
        raise ParsingErrorException(f"{path}: cannot be read as {kind.upper()}: {type(exc).__name__}: {exc}") from None


class _quiet:
    """Silence trimesh's logger while it loads (it logs tracebacks for textures it cannot find)."""

    def __enter__(self):
        import logging

        self._log = logging.getLogger("trimesh")
        self._level = self._log.level
        self._log.setLevel(logging.CRITICAL + 1)

    def __exit__(self, *exc):
        self._log.setLevel(self._level)


def _bodies(path, kind, loaded, data: bytes, default: str):
    import trimesh

    if isinstance(loaded, trimesh.Scene):
        out = []
        for node in loaded.graph.nodes_geometry:
            transform, geometry_name = loaded.graph[node]
            geometry = loaded.geometry[geometry_name].copy()
            geometry.apply_transform(transform)
            out.append((str(geometry_name), _body(path, geometry)))
        return out
    if isinstance(loaded, trimesh.PointCloud):
        return [(default, _points(path, np.asarray(loaded.vertices), _cloud_colors(loaded)))]
    if not isinstance(loaded, trimesh.Trimesh):
        raise ParsingErrorException(f"{path}: holds no mesh (trimesh gave {type(loaded).__name__})")
    if kind == "ply":
        raw = _ply_raw(path, loaded)
        if raw is not None:
            vertices, faces, vcolors, fcolors = raw
            if len(faces) == 0:
                return [(default, _points(path, vertices, vcolors))]
            return [(default, _shape(path, vertices, faces, vcolors, fcolors))]
    if kind == "off":
        return [(default, _shape(path, *_read_off(path, data)))]
    return [(default, _body(path, loaded))]


def _body(path, mesh, vcolors=None, fcolors=None):
    if vcolors is None and fcolors is None:
        visual = getattr(mesh, "visual", None)
        if getattr(visual, "kind", None) == "vertex":
            vcolors = np.asarray(visual.vertex_colors, dtype=np.float32) / 255.0
        elif getattr(visual, "kind", None) == "face":
            fcolors = np.asarray(visual.face_colors, dtype=np.float32) / 255.0
    return _shape(path, np.asarray(mesh.vertices), np.asarray(mesh.faces), vcolors, fcolors)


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


def _cloud_colors(cloud):
    colors = getattr(cloud, "colors", None)
    if colors is None or len(colors) != len(cloud.vertices) or not len(colors):
        return None
    colors = np.asarray(colors, dtype=np.float32)
    return colors / 255.0 if colors.max() > 1.0 else colors


def _field(element, name):
    data = element["data"]
    if isinstance(data, dict):
        return np.asarray(data[name]) if name in data else None
    if data.dtype.names and name in data.dtype.names:
        return data[name]
    return None


def _ply_raw(path, mesh):
    """(vertices, triangles, vertex colours, face colours) from trimesh's raw PLY elements, or None."""
    raw = getattr(mesh, "metadata", {}).get("_ply_raw")
    if not raw or "vertex" not in raw:
        return None
    vertex = raw["vertex"]
    try:
        xyz = np.column_stack([_field(vertex, c).reshape(-1) for c in "xyz"])
    except (AttributeError, TypeError, ValueError):
        return None
    vcolors = _colors(vertex)
    faces, fcolors = np.zeros((0, 3), np.int64), None
    if "face" in raw and len(np.atleast_1d(raw["face"]["data"] if not isinstance(raw["face"]["data"], dict) else next(iter(raw["face"]["data"].values()), []))):
        idx = _field(raw["face"], "vertex_indices")
        if idx is None:
            idx = _field(raw["face"], "vertex_index")
        if idx is None:
            return None
        if idx.dtype.names:
            idx = idx["f1"]
        if idx.dtype == object:
            return None
        idx = np.asarray(idx, dtype=np.int64).reshape(len(idx), -1)
        n = idx.shape[1]
        faces = np.stack([idx[:, [0, i, i + 1]] for i in range(1, n - 1)], axis=1).reshape(-1, 3)
        fc = _colors(raw["face"])
        if fc is not None and vcolors is None:
            fcolors = np.repeat(fc, n - 2, axis=0)
        if len(faces) and (faces.min() < 0 or faces.max() >= len(xyz)):
            raise ParsingErrorException(f"{path}: a face index is out of range ({len(xyz)} vertices)")
    return xyz, faces, vcolors, fcolors


def _colors(element):
    channels = [_field(element, c) for c in ("red", "green", "blue", "alpha")]
    if any(c is None for c in channels[:3]):
        return None
    present = [c.reshape(-1).astype(np.float32) for c in channels if c is not None]
    scale = 255.0 if channels[0].dtype.kind in "ui" else 1.0
    return np.column_stack(present) / scale


def _read_off(path, data: bytes):
    """(vertices, triangles, vertex colours, face colours) of an OFF file, read here (trimesh drops colours)."""
    lines = [ln.split("#", 1)[0].split() for ln in data.decode("utf-8", errors="replace").splitlines()]
    lines = [ln for ln in lines if ln]
    head = lines[0][0]
    rest = head[head.upper().find("OFF") + 3:]
    tokens = ([rest] if rest else []) + lines[0][1:]
    counts, body = (tokens, lines[1:]) if tokens else ((lines[1] if len(lines) > 1 else []), lines[2:])
    try:
        nv, nf = int(counts[0]), int(counts[1])
    except (IndexError, ValueError):
        raise ParsingErrorException(f"{path}: the OFF header has no vertex and face counts") from None
    if nv < 0 or nf < 0 or nv + nf > len(body):
        raise ParsingErrorException(f"{path}: declares {nv} vertices and {nf} faces, holds {len(body)} lines")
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
