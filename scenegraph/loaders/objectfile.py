"""ObjectFile: Java3D's ``com.sun.j3d.loaders.objectfile.ObjectFile``, the Wavefront OBJ/MTL loader.

``ObjectFile()``, ``ObjectFile(flags)``, ``ObjectFile(flags, radians)``;
``load(path)`` returns a :class:`SceneBase` whose scene group holds one
Shape3D (an IndexedTriangleArray, or IndexedTriangleStripArray with
STRIPIFY) per ``g`` group that has faces, each also in
``getNamedObjects()`` under its group name.

Java3D's rules, as ported (Java method names in brackets)
    * Faces before any ``g`` belong to "default"; ``g`` keeps only the first
      name of its line, a bare ``g`` goes back to "default"; re-issuing a name
      adds faces to that group; groups without faces give no Shape3D
      [``readPartName``, ``makeScene``].  Group and material names are
      lower-cased (Java3D's tokenizer runs in ``lowerCaseMode``).
    * A group's material is the last ``usemtl`` given while it was current; a
      new group starts with the material of the group before it
      [``readPartName``, ``readMaterialName``].  Every file starts with
      Java3D's "default" material (Ka 0.4, Kd 0.7102 0.702 0.6531, Ks 0.3,
      Ns 128, illum 2).
    * Negative indices count back from the last item read so far
      [``readFace``]; faces are fans unless TRIANGULATE, which runs the
      Triangulator on all faces and falls back to fans when it does not give
      n - 2 triangles per n-gon [``convertToTriangles``].
    * Normals from the file are used when every face corner has one; else
      they are generated: with ``s`` groups per smoothing group (crease angle
      pi, or ``radians`` when given; group "0"/"off", and faces before the
      first ``s``, crease 0) [``smoothingGroupNormals``], otherwise per
      geometry group with ``NormalGenerator(radians)``.  The default
      ``radians`` is -1.0, as in Java3D's ``ObjectFile()`` constructor (its
      javadoc says 44 degrees; NormalGenerator does not clamp -1.0, so the
      threshold is cos(-1), about 57.3 degrees).  REVERSE calls ``GeometryInfo.reverse()`` where Java3D does
      (before generating normals; after setting file normals).
    * Texture coordinates are used when every face corner has one.
    * RESIZE: centre of the bounding box of *all* vertices to the origin,
      divided by half the largest extent [``resize``, ``getLimits``].
    * Materials [``ObjectFileMaterials.assignMaterial``, ``readFile``]: Ka ->
      ambient, Kd -> diffuse, Ks -> specular unless ``illum 1`` (specular
      black), ``illum 0`` -> lighting off (a material without ``illum`` has
      illum 0, as Java3D's field default), Ns clamped to [1, 128] (a material
      without Ns gets shininess 0 -> Material's clamp, 1), ``map_Kd`` ->
      Texture2D (TextureLoader, format "RGB" with GENERATE_MIPMAP; SGI
      ``.rgba``/``.inta`` as "RGBA"/"LUM8_ALPHA8" and transparent,
      ``.int`` "LUMINANCE") with a TexCoordGeneration when the shape has no
      texture coordinates; an unknown material name gives a default Material.

Differences from Java3D
    * ``d`` is MTL's dissolve (1 opaque): transparency = 1 - d (Java3D uses d
      itself as the transparency).  ``Tr`` (ignored by Java3D) is taken as
      the transparency when there is no ``d``, except ``Tr 1`` alone, which
      exporters such as Meshlab write for "opaque".
    * ``o`` lines and the free-form statements are skipped (Java3D raises
      "Unrecognized token"); a free-form statement gives one LoaderWarning.
    * ``v x y z r g b`` vertex colours are read (Java3D drops them), as
      COLOR_3 vertex colours when every vertex has one.
    * ``mtllib`` and ``map_Kd`` keep their relative folders and spaces in
      file names (Java3D keeps the last token only, then the base name is
      tried); all references go through ``_safety.resolve_reference`` and a
      missing or unreadable one, or an ``mtllib`` that is not MTL text at all
      (a picture), is a LoaderWarning (Java3D: silently nothing).
    * Strict parsing: malformed numbers, NaN/inf, index 0 or an index beyond
      what has been read, faces under 3 corners, absurd sizes raise
      ParsingErrorException with file and line; binary data raises
      IncorrectFormatException.  Shapes are in the order the groups first
      appear (Java3D: HashMap order) and geometry is indexed (Java3D:
      non-indexed, by reference, interleaved).  The default-material library
      of Java3D (amber, aqua, ...) other than "default" is not included.
"""

from __future__ import annotations

import math
import os

import numpy as np

from ..components.appearance.appearance import Appearance
from ..components.appearance.material import Material
from ..components.appearance.transparency_attributes import TransparencyAttributes
from ..components.texture.tex_coord_generation import TexCoordGeneration
from ..nodes import BranchGroup, Shape3D
from ..utils.geometry.geometry_info import GeometryInfo
from ..utils.geometry.normal_generator import NormalGenerator
from ..utils.geometry.stripifier import Stripifier
from ..utils.image.texture_loader import TextureLoader
from . import _safety
from ._obj_parser import MtlMaterial, base_name, parse_mtl, parse_obj
from .base import IncorrectFormatException, LoaderBase, ParsingErrorException, SceneBase

__all__ = ["ObjectFile"]


def _default_material() -> MtlMaterial:
    m = MtlMaterial("default")
    m.ka, m.kd, m.ks, m.illum, m.ns = (0.4, 0.4, 0.4), (0.7102, 0.7020, 0.6531), (0.3, 0.3, 0.3), 2, 128.0
    return m


class ObjectFile(LoaderBase):
    """Java3D ``ObjectFile([flags[, radians]])``: loads Wavefront ``.obj`` files (module doc)."""

    RESIZE = LoaderBase.LOAD_SOUND_NODES << 1
    TRIANGULATE = RESIZE << 1
    REVERSE = TRIANGULATE << 1
    STRIPIFY = REVERSE << 1

    def __init__(self, flags: int = 0, radians: float = -1.0) -> None:
        super().__init__(flags)
        if isinstance(radians, bool) or not isinstance(radians, (int, float)) or math.isnan(radians):
            raise TypeError(f"ObjectFile: the crease angle must be a number (radians), got {radians!r}")
        self._radians = float(radians)

    def get_crease_angle(self) -> float:
        """The crease angle given to the constructor (radians; -1.0 by default, as Java3D)."""
        return self._radians

    # -- load -----------------------------------------------------------------------------------
    def load(self, path) -> SceneBase:
        """Read the OBJ file at ``path``; FileNotFoundError, IncorrectFormatException, ParsingErrorException."""
        path = self._resolve(path)
        folder = self._base_path if self._base_path is not None else os.path.dirname(os.path.abspath(path))
        data = parse_obj(path)
        if data.freeform_line:
            _safety.warn_skipped(path, f"free-form geometry (line {data.freeform_line})", "not supported")
        materials = {"default": _default_material()}
        for line, ref in data.mtllibs:
            self._read_mtllib(path, folder, line, ref, materials)
        coords = np.asarray(data.coords, dtype=np.float64).reshape(-1, 3)
        if self._flags & self.RESIZE and len(coords):
            coords = _resize(coords)
        scene = SceneBase()
        group = BranchGroup()
        scene.set_scene_group(group)
        if not data.strip_counts:
            return scene
        tris = _Triangles(self, data, coords)
        textures: dict = {}
        for name, faces in _groups(data).items():
            tri_sel = np.flatnonzero(np.isin(tris.face, faces))
            if len(tri_sel) == 0:
                continue
            shape = Shape3D()
            shape.set_geometry(tris.geometry(tri_sel))
            shape.set_name(name)
            self._assign_material(path, folder, data.group_materials.get(name), materials, textures, shape)
            group.add_child(shape)
            scene.add_named_object(name, shape)
        return scene

    def _read_mtllib(self, path, folder, line: int, ref: str, materials: dict) -> None:
        candidates = [ref] + ([] if base_name(ref) == ref else [base_name(ref)])
        if not os.path.exists(_target(path, folder, ref)) and " " in ref:
            candidates += ref.split()
        for name in candidates:
            try:
                kind, target = _safety.resolve_reference(path, name, folder)
            except _safety.ReferenceRefused as exc:
                _safety.warn_skipped(path, f"mtllib {name!r} (line {line})", str(exc))
                return
            if kind == "file" and os.path.isfile(target):
                try:
                    parse_mtl(target, materials)
                except IncorrectFormatException:  # not MTL text at all (a picture, binary data): skip it
                    _safety.warn_skipped(path, f"mtllib {name!r} (line {line})", "not a Wavefront MTL file")
                    return
                if name in ref.split() and name != ref:
                    continue
                return
        _safety.warn_skipped(path, f"mtllib {ref!r} (line {line})", "no such file")

    def _assign_material(self, path, folder, name, materials: dict, textures: dict, shape) -> None:
        """Java3D's ``ObjectFileMaterials.assignMaterial``."""
        m, a, p = Material(), Appearance(), materials.get(name)
        if p is not None:
            if p.ka is not None:
                m.set_ambient_color(*p.ka)
            if p.kd is not None:
                m.set_diffuse_color(*p.kd)
            if p.ks is not None and p.illum != 1:
                m.set_specular_color(*p.ks)
            elif p.illum == 1:
                m.set_specular_color(0.0, 0.0, 0.0)
            m.set_lighting_enable(p.illum != 0)
            m.set_shininess(min(max(p.ns, 1.0), 128.0) if p.ns else 0.0)
            transparency = _transparency(p)
            if p.map_kd:
                if p.name not in textures:
                    textures[p.name] = self._texture(path, folder, p)
                texture, alpha = textures[p.name]
                if texture is not None:
                    a.set_texture(texture)
                    geometry = shape.get_geometry()
                    if not geometry.get_vertex_format() & geometry.TEXTURE_COORDINATE_2:
                        a.set_tex_coord_generation(TexCoordGeneration())
                    if alpha and transparency is None:
                        transparency = 0.0
            if transparency is not None:
                a.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.NICEST, transparency))
        a.set_material(m)
        shape.set_appearance(a)

    def _texture(self, path, folder, p: MtlMaterial):
        """(Texture2D or None, has alpha) for ``map_Kd`` of ``p``; a LoaderWarning when it cannot be read."""
        what = f"texture {p.map_kd!r} of material {p.name!r} (line {p.map_kd_line} of its MTL file)"
        suffix = p.map_kd.rsplit(".", 1)[-1].lower() if "." in p.map_kd else ""
        try:
            payload = None
            for name in dict.fromkeys([p.map_kd, base_name(p.map_kd)]):
                kind, target = _safety.resolve_reference(path, name, folder)
                if kind == "data":
                    payload = target
                    break
                if os.path.isfile(target):
                    payload = _safety.read_bytes(path, target)
                    break
            if payload is None:
                raise _safety.ReferenceRefused(f"{path}: {p.map_kd}: no such file")
            image = _safety.open_image(path, payload, p.map_kd)
            fmt = {"int": "LUMINANCE", "inta": "LUM8_ALPHA8", "rgba": "RGBA"}.get(suffix, "RGB")
            texture = TextureLoader(image, fmt, TextureLoader.GENERATE_MIPMAP).get_texture()
        except (ParsingErrorException, OSError, ValueError, RuntimeError) as exc:
            _safety.warn_skipped(path, what, str(exc))
            return None, False
        return texture, suffix in ("inta", "rgba")


def _target(path, folder, ref: str) -> str:
    return os.path.join(folder if folder is not None else os.path.dirname(os.path.abspath(path)), ref)


def _transparency(p: MtlMaterial):
    if p.dissolve is not None:
        return 1.0 - min(max(p.dissolve, 0.0), 1.0) if p.dissolve < 1.0 else None
    if p.tr is not None and 0.0 < p.tr < 1.0:
        return p.tr
    return None


def _resize(coords: np.ndarray) -> np.ndarray:
    """Java3D's ``resize``: bounding-box centre to the origin, divided by half the largest extent."""
    low, high = coords.min(axis=0), coords.max(axis=0)
    biggest = float((high - low).max()) / 2.0
    centred = coords - 0.5 * (low + high)
    return centred / biggest if biggest > 0.0 else centred


def _groups(data) -> dict:
    """Group name -> the indices of its faces, in the order the groups first appear."""
    out: dict = {}
    for face, name in enumerate(data.face_group):
        out.setdefault(name, []).append(face)
    return out


class _Triangles:
    """All faces as triangles (Java3D's ``convertToTriangles``) with their normals."""

    def __init__(self, loader: ObjectFile, data, coords: np.ndarray) -> None:
        self.loader, self.data, self.coords = loader, data, coords
        counts = np.asarray(data.strip_counts, dtype=np.int64)
        ci = np.asarray(data.coord_idx, dtype=np.int64)
        ti = np.asarray(data.tex_idx, dtype=np.int64)
        ni = np.asarray(data.norm_idx, dtype=np.int64)
        self.has_tex = len(data.texcoords) > 0 and bool((ti >= 0).all())
        self.has_norm = len(data.normals) > 0 and bool((ni >= 0).all())
        self.colors = None
        if data.colored == data.vertex_count and data.colored:
            self.colors = np.asarray(data.colors, dtype=np.float32).reshape(-1, 3)
            if self.colors.max() > 1.0:
                self.colors = self.colors / 255.0
        corners = None
        if loader.get_flags() & ObjectFile.TRIANGULATE:
            corners = self._triangulate(counts, ci)
        if corners is None:
            corners = _fans(counts)
        self.face = np.repeat(np.arange(len(counts)), counts - 2)
        corners = corners.reshape(-1, 3)
        self.ci, self.ti, self.ni = ci[corners], ti[corners], ni[corners]  # (T, 3) each
        self.normals = np.asarray(data.normals, dtype=np.float32).reshape(-1, 3)
        self.generate = not self.has_norm
        if self.generate and data.has_sgroups:
            self._smoothing_group_normals()

    def _triangulate(self, counts, ci):
        """Corner positions (into the face-corner lists) of each triangle, from the Triangulator; None: failed."""
        gi = GeometryInfo(GeometryInfo.POLYGON_ARRAY)
        gi.set_coordinates(self.coords[ci])  # one point per face corner: the indices out are corner positions
        gi.set_coordinate_indices(np.arange(len(ci), dtype=np.int32))
        gi.set_strip_counts(counts.astype(np.int32))
        try:
            gi.convert_to_indexed_triangles()
        except Exception:  # noqa: BLE001 - a bad polygon: Java3D falls back to fans as well
            return None
        out = np.asarray(gi.get_coordinate_indices(), dtype=np.int64)
        if len(out) != 3 * int((counts - 2).sum()):
            return None
        face_of = np.repeat(np.arange(len(counts)), counts)
        tri_faces = face_of[out.reshape(-1, 3)[:, 0]]
        if not (np.diff(tri_faces) >= 0).all() or (tri_faces != np.repeat(np.arange(len(counts)), counts - 2)).any():
            order = np.argsort(tri_faces, kind="stable")
            out = out.reshape(-1, 3)[order].reshape(-1)
        return out

    def _smoothing_group_normals(self) -> None:
        """Java3D's ``smoothingGroupNormals``: normals per smoothing group, then used as file normals."""
        radians = self.loader._radians
        smooth = NormalGenerator(math.pi if radians == -1.0 else radians)
        hard = NormalGenerator(0.0)
        sgroup = [s if s is not None else "0" for s in self.data.face_sgroup]
        tri_s = np.asarray(sgroup, dtype=object)[self.face]
        normals, ni = [], np.zeros_like(self.ci)
        base = 0
        for name in dict.fromkeys(tri_s.tolist()):
            sel = np.flatnonzero(tri_s == name)
            gi = GeometryInfo(GeometryInfo.TRIANGLE_ARRAY)
            gi.set_coordinates(self.coords)
            gi.set_coordinate_indices(self.ci[sel].reshape(-1).astype(np.int32))
            (hard if name == "0" else smooth).generate_normals(gi)
            gen = np.asarray(gi.get_normals(), dtype=np.float32)
            normals.append(gen)
            ni[sel] = np.asarray(gi.get_normal_indices(), dtype=np.int64).reshape(-1, 3) + base
            base += len(gen)
        self.normals = np.concatenate(normals) if normals else np.zeros((0, 3), np.float32)
        self.ni = ni
        self.generate = False

    def geometry(self, tri_sel: np.ndarray):
        """The IndexedTriangleArray (or strips) of the triangles ``tri_sel`` (Java3D's ``makeScene`` loop)."""
        flags = self.loader.get_flags()
        gi = GeometryInfo(GeometryInfo.TRIANGLE_ARRAY)
        gi.set_coordinates(self.coords)
        ci = self.ci[tri_sel].reshape(-1).astype(np.int32)
        gi.set_coordinate_indices(ci)
        if self.colors is not None:
            gi.set_colors(self.colors)
            gi.set_color_indices(ci)
        if self.has_tex:
            gi.set_texture_coordinate_params(1, 2)
            gi.set_texture_coordinates(0, np.asarray(self.data.texcoords, dtype=np.float32).reshape(-1, 2))
            gi.set_texture_coordinate_indices(0, self.ti[tri_sel].reshape(-1).astype(np.int32))
        if self.generate:
            if flags & ObjectFile.REVERSE:
                gi.reverse()
            NormalGenerator(self.loader._radians).generate_normals(gi)
        else:
            gi.set_normal_indices(self.ni[tri_sel].reshape(-1).astype(np.int32))
            gi.set_normals(self.normals)
            if flags & ObjectFile.REVERSE:
                gi.reverse()
        if flags & ObjectFile.STRIPIFY:
            Stripifier().stripify(gi)
        return gi.get_indexed_geometry_array(True)


def _fans(counts: np.ndarray) -> np.ndarray:
    """Corner positions of the fan triangles (0, i+1, i+2) of every face, in face order."""
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    face = np.repeat(np.arange(len(counts)), counts - 2)
    offset = np.arange(len(face)) - np.repeat(np.cumsum(counts - 2) - (counts - 2), counts - 2)
    first = starts[face]
    return np.stack([first, first + offset + 1, first + offset + 2], axis=1).reshape(-1)
