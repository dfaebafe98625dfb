"""Geometry + ResolvedAppearance -> one ``pyrender.Mesh`` for the Java3D shaders (``shaders/j3d.*``).

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

Rules (Java3D's RenderMolecule and JoglPipeline, as pyrender can draw them)
    * Polygon classes -> GLTF TRIANGLES, line classes -> LINES, point classes
      -> POINTS, from the geometry's ``render_arrays()`` (the render contract,
      :mod:`scenegraph.render.extract`).  Indexed geometry whose components share
      one index list uploads its vertex arrays once (its ``vertex_map``).
    * **Lit** (Java3D's rule) when the appearance has a Material with lighting
      enabled *and* the geometry has normals: the normals are uploaded and the
      primitive is drawn with the fixed-function lighting model.  Otherwise
      unlit: ``base colour × vertex colour`` with no lighting and no gamma,
      exactly what pyrender's ``RenderFlags.FLAT`` shader computes.
    * Per-vertex colours (when present and ``appearance.use_vertex_colors``)
      go to ``COLOR_0`` (COLOR_3 gets alpha 1); unlit, the base colour is then
      white, else the appearance colour; lit, they replace the Material colour
      of its colour target.  The alpha is ``1 - transparency``.
    * SHADE_FLAT takes each primitive's colour from its last vertex (GL's
      provoking vertex); a quad of a QuadArray is split along its b-d diagonal
      so that both its triangles end on its 4th vertex, as GL_QUADS does.
    * ``polygon_mode``: LINE -> ``wireframe``; POINT -> the triangles'
      vertices drawn as GLTF POINTS.  Culling and blending are GL state set at
      draw time from the primitive's :class:`PrimitiveStyle` (see :mod:`._forward`).
    * ``appearance.pbr_material`` (a :class:`~scenegraph.render.data.PBRMaterialData`, from a
      PBRMaterial: glTF models): the primitive gets a ``pyrender.MetallicRoughnessMaterial`` with
      its factors, alpha mode and cutoff, double-sidedness and five textures (GLTextures from the
      TextureCache, their samplers from the texture data; ``TEXCOORD_0`` is uploaded when one is
      set) and is drawn by pyrender's own PBR shader (``PrimitiveStyle.pbr``).  ``normal_scale``
      and ``occlusion_strength`` are not applied (pyrender's shader has no such uniforms).
    * **Textured** (``appearance.texture``, texture unit 0): the texture
      coordinates of the set that ``texCoordSetMap[0]`` names are uploaded -
      ``(s, t)`` as ``TEXCOORD_0`` and, for TEXTURE_COORDINATE_3/4, ``(r, 1)``
      / ``(r, q)`` as ``TEXCOORD_1`` (pyrender's two 2-component slots carry
      the 4 coordinates); without them the shader uses GL's current texture
      coordinate (0, 0, 0, 1).  Normals are uploaded for SPHERE_MAP,
      NORMAL_MAP and REFLECTION_MAP generation even when the shape is unlit.
      The texture itself (a :class:`._textures.GLTexture` from the scene's
      :class:`._textures.TextureCache`, shared by every mesh using it) is the
      material's ``baseColorTexture`` - pyrender uploads and frees it with the
      meshes - and ``PrimitiveStyle.texture``.
    * **Multitextured** (``appearance.texture_units``: a TextureUnitState array
      enabling a unit above 0): unit ``i`` reads the set ``texCoordSetMap[i]``
      (none, so GL's current (0, 0, 0, 1), where ``i`` is past the map or the
      entry is -1 or names no set; Java3D's ``JoglPipeline.executeTexture``).
      Each distinct set read is uploaded once as ``(s, t, r, q)`` (missing
      components 0, q 1) in the columns of ``PrimitiveStyle.unit_coords``
      (vertex attributes after the instance attributes, :mod:`._instances`),
      not as ``TEXCOORD_0`` / ``TEXCOORD_1``; ``PrimitiveStyle.units`` holds
      each unit's GLTexture (None: off) and ``unit_slots`` its column (-1: none).
      Every unit's texture is in the mesh's material, so pyrender uploads it.
    * **Vertex attributes** (GeometryArray ``VERTEX_ATTRIBUTES``), for a ShaderAppearance with a
      program only: the ``vertex_attrs`` of ``render_arrays()`` side by side in one ``(n, sum of
      sizes)`` float32 array, ``PrimitiveStyle.vertex_attrs`` (``vertex_attr_sizes`` their sizes),
      uploaded beside the primitive and bound to the program's vertexAttrNames
      (:mod:`._user_shaders`); a referenced attribute array shorter than the coordinates is padded
      with zeros.

Each mesh has one primitive, described by a :class:`PrimitiveStyle` kept beside it (pyrender's
Primitive gets no attributes of ours): :func:`build_mesh` returns both.

Differences from Java3D
    * POLYGON_POINT draws every vertex used by a triangle: culling does not
      remove the points of back faces.
    * Line widths other than 1 depend on the driver's wide-line support.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..render.data import ResolvedAppearance
from .platform import choose_platform

choose_platform()  # before pyrender imports OpenGL

import pyrender  # noqa: E402

from ._textures import GLTexture  # noqa: E402

_PBR_TEXTURES = (
    ("base_color_texture", "baseColorTexture"), ("metallic_roughness_texture", "metallicRoughnessTexture"),
    ("normal_texture", "normalTexture"), ("occlusion_texture", "occlusionTexture"),
    ("emissive_texture", "emissiveTexture"),
)  # fmt: skip

__all__ = ["PrimitiveStyle", "BuiltMesh", "build_mesh", "is_blended_pbr"]

_POINTS, _LINES, _TRIANGLES = 0, 1, 4
_CULL_NONE = 0
_POLYGON_POINT, _POLYGON_LINE, _POLYGON_FILL = 0, 1, 2


@dataclass(frozen=True, eq=False)
class PrimitiveStyle:
    """How the forward pass draws one primitive: the typed record beside a pyrender Primitive.

    ``appearance`` the ResolvedAppearance it was built for; ``lit`` (Material with lighting and
    normals, not PBR); ``pbr`` (drawn by pyrender's PBR program); ``texture`` the GLTexture bound to
    unit 0, or None; ``base_color`` the unlit RGBA (float32); ``point_size`` / ``line_width``;
    ``center`` the bounds centre of a transparent primitive (back-to-front sorting), else None;
    ``sphere`` ``(cx, cy, cz, radius)`` around its vertices, in its own coordinates, where the view's
    frustum may cull it (filled triangles), else None; a multitextured primitive's ``units`` (each
    unit's GLTexture, None where off), ``unit_slots`` (each unit's column of ``unit_coords``, -1:
    none) and ``unit_coords`` ((n, 4k) float32 texture coordinate sets, or None), else empty;
    ``vertex_attrs`` the geometry's vertex attributes side by side ((n, sum of sizes) float32) and
    ``vertex_attr_sizes`` their sizes, for a ShaderAppearance's program, else None and ``()``.
    """

    appearance: ResolvedAppearance
    lit: bool
    pbr: bool
    texture: object
    base_color: np.ndarray
    point_size: float
    line_width: float
    center: np.ndarray | None
    sphere: tuple | None = None
    units: tuple = ()
    unit_slots: tuple = ()
    unit_coords: np.ndarray | None = None
    vertex_attrs: np.ndarray | None = None
    vertex_attr_sizes: tuple = ()


@dataclass(frozen=True, eq=False)
class BuiltMesh:
    """A pyrender Mesh of one primitive and its :class:`PrimitiveStyle`."""

    mesh: object
    style: PrimitiveStyle


def bounding_sphere(positions) -> tuple | None:
    """``(cx, cy, cz, r)``: the sphere about the centre of ``positions``' box holding every one of them."""
    p = np.asarray(positions, np.float64)
    if not len(p) or not np.isfinite(p).all():
        return None
    center = (p.min(axis=0) + p.max(axis=0)) / 2.0
    return (*center.tolist(), float(np.sqrt(((p - center) ** 2).sum(axis=1).max())))


def _topology(drawable: dict, appearance: ResolvedAppearance) -> tuple[int, np.ndarray]:
    """(GLTF mode, indices) for a geometry's ``render_arrays()`` drawn with ``appearance``."""
    kind, primitives = drawable["kind"], drawable["primitives"]
    if kind == "point":
        return _POINTS, primitives
    if kind == "line":
        return _LINES, primitives
    tris = primitives
    if appearance.polygon_mode == _POLYGON_POINT:
        return _POINTS, np.unique(tris)
    if appearance.flat and drawable["quads"] and len(tris) % 2 == 0:
        pairs = tris.reshape(-1, 2, 3)  # (a, b, c), (a, c, d) -> (a, b, d), (b, c, d)
        a, b, c, d = pairs[:, 0, 0], pairs[:, 0, 1], pairs[:, 0, 2], pairs[:, 1, 2]
        tris = np.stack([a, b, d, b, c, d], axis=1).reshape(-1, 3)
    return _TRIANGLES, tris


_NORMAL_TEXGEN = (2, 3, 4)  # SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP use the eye-space normal


def _texcoords(drawable: dict) -> tuple:
    """``(TEXCOORD_0, TEXCOORD_1)`` for texture unit 0 (each (n, 2) float32 or None)."""
    tmap = drawable["texcoord_map"]
    sets = drawable["arrays"]["texcoords"]
    index = tmap[0] if tmap else 0
    if not sets or not 0 <= index < len(sets):
        return None, None
    tc = np.asarray(sets[index], np.float32)
    if tc.ndim != 2 or len(tc) == 0:
        return None, None
    st = np.ascontiguousarray(tc[:, :2])
    if tc.shape[1] == 2:
        return st, None
    rq = np.ones((len(tc), 2), np.float32)
    rq[:, 0] = tc[:, 2]
    if tc.shape[1] >= 4:
        rq[:, 1] = tc[:, 3]
    return st, rq


def _vertex_attrs(drawable: dict, count: int) -> tuple:
    """``(vertex_attrs, sizes)``: the geometry's vertex attributes as one ``(count, sum of sizes)`` float32
    array (each attribute's columns in turn), or ``(None, ())`` without any."""
    sizes = tuple(drawable.get("vertex_attr_sizes", ()))
    attrs = drawable["arrays"].get("vertex_attrs") or []
    if not sizes or len(attrs) != len(sizes):
        return None, ()
    out = np.zeros((count, sum(sizes)), np.float32)
    column = 0
    for rows, size in zip(attrs, sizes):
        rows = np.asarray(rows, np.float32).reshape(-1, size)[:count]
        out[: len(rows), column : column + size] = rows
        column += size
    return out, sizes


def _unit_coords(drawable: dict, units: tuple, count: int) -> tuple:
    """``(unit_slots, coords)`` of a multitextured primitive: each unit's column of ``coords`` ((n, 4k)
    float32, the distinct texture coordinate sets its units read, or None) or -1 (none)."""
    tmap = drawable["texcoord_map"]
    sets = drawable["arrays"]["texcoords"] or []
    columns: dict = {}
    slots = []
    for i, unit in enumerate(units):
        index = tmap[i] if i < len(tmap) else -1
        tc = np.asarray(sets[index], np.float32) if unit is not None and 0 <= index < len(sets) else None
        if tc is None or tc.ndim != 2 or len(tc) != count:
            slots.append(-1)
            continue
        if index not in columns:
            full = np.zeros((count, 4), np.float32)
            full[:, 3] = 1.0
            full[:, : min(4, tc.shape[1])] = tc[:, :4]
            columns[index] = (len(columns), full)
        slots.append(columns[index][0])
    if not columns:
        return tuple(slots), None
    coords = np.ascontiguousarray(np.hstack([full for _, full in sorted(columns.values(), key=lambda c: c[0])]))
    return tuple(slots), coords


class _UnitsMaterial(pyrender.MetallicRoughnessMaterial):
    """The material of a multitextured primitive: its textures include every unit's (pyrender uploads
    a material's textures with its mesh)."""

    def __init__(self, unit_textures, **kw) -> None:
        self.unit_textures = tuple(t for t in unit_textures if t is not None)
        super().__init__(**kw)

    def _compute_textures(self):
        return super()._compute_textures() | set(self.unit_textures)


def is_blended_pbr(appearance: ResolvedAppearance) -> bool:
    """Whether ``appearance`` is a PBR material with glTF alphaMode BLEND (drawn in the transparent pass)."""
    return appearance.pbr_material is not None and appearance.pbr_material.alpha_mode == "BLEND"


def _pbr_material(pbr, textures, mode: int, appearance: ResolvedAppearance):
    """The ``pyrender.MetallicRoughnessMaterial`` of a PBRMaterialData; its textures from ``textures``."""
    maps = {}
    for stem, name in _PBR_TEXTURES:
        data = getattr(pbr, stem)
        if data is not None:
            maps[name] = textures.get(data) if textures is not None else GLTexture(data)
    return pyrender.MetallicRoughnessMaterial(
        baseColorFactor=pbr.base_color,
        metallicFactor=pbr.metallic,
        roughnessFactor=pbr.roughness,
        emissiveFactor=pbr.emissive,
        alphaMode=pbr.alpha_mode,
        alphaCutoff=pbr.alpha_cutoff,
        doubleSided=pbr.double_sided,
        wireframe=mode == _TRIANGLES and appearance.polygon_mode == _POLYGON_LINE,
        **maps,
    )


def build_mesh(geometry, appearance: ResolvedAppearance, textures=None) -> BuiltMesh | None:
    """Build the pyrender Mesh drawing ``geometry`` with ``appearance``.

    Parameters
    ----------
    geometry : GeometryArray
        Anything with ``render_arrays()`` (see :meth:`GeometryArray.render_arrays`).
    appearance : ResolvedAppearance
        The drawing state.
    textures : TextureCache, optional
        Where a textured appearance gets its shared GL texture
        (``textures.get(TextureData)``); without one a private
        :class:`._textures.GLTexture` is made.

    Returns
    -------
    BuiltMesh or None
        The Mesh (one primitive) and its :class:`PrimitiveStyle`; None when there is nothing to
        draw (no vertices or no primitives).
    """
    drawable = geometry.render_arrays()
    data = drawable["arrays"]
    coords = data["coords"]
    if coords is None or len(coords) == 0:
        return None
    mode, indices = _topology(drawable, appearance)
    if indices.size == 0:
        return None
    if drawable["vertex_map"] is not None:
        indices = drawable["vertex_map"][indices]
    alpha = 1.0 - float(appearance.transparency)
    normals = data["normals"]
    pbr = appearance.pbr_material is not None
    lit = (appearance.material is not None or pbr) and normals is not None
    colors = data["colors"] if appearance.use_vertex_colors else None
    base = (1.0, 1.0, 1.0) if colors is not None else tuple(float(c) for c in appearance.color)
    unit = None if pbr else appearance.texture
    texture = texcoord_0 = texcoord_1 = None
    if unit is not None:
        texture = textures.get(unit.texture) if textures is not None else GLTexture(unit.texture)
        texcoord_0, texcoord_1 = _texcoords(drawable)
        if texcoord_0 is not None and len(texcoord_0) != len(coords):
            texcoord_0 = texcoord_1 = None
    units = () if pbr else appearance.texture_units
    unit_textures = unit_slots = ()
    unit_coords = None
    if units:
        texture = texcoord_0 = texcoord_1 = None
        unit_textures = tuple(None if u is None else textures.get(u.texture) if textures is not None
                              else GLTexture(u.texture) for u in units)  # fmt: skip
        unit_slots, unit_coords = _unit_coords(drawable, units, len(coords))
    generating = [u for u in (units or (unit,)) if u is not None and u.texgen is not None]
    upload_normals = normals is not None and (lit or any(u.texgen.mode in _NORMAL_TEXGEN for u in generating))
    if pbr:
        material = _pbr_material(appearance.pbr_material, textures, mode, appearance)
        if any(getattr(appearance.pbr_material, stem) is not None for stem, _ in _PBR_TEXTURES):
            texcoord_0, _ = _texcoords(drawable)
            if texcoord_0 is not None and len(texcoord_0) != len(coords):
                texcoord_0 = None
    else:
        material = (_UnitsMaterial if units else pyrender.MetallicRoughnessMaterial)(
            *((unit_textures,) if units else ()),
            baseColorFactor=(*base, alpha),
            metallicFactor=0.0,
            doubleSided=appearance.cull == _CULL_NONE,
            wireframe=mode == _TRIANGLES and appearance.polygon_mode == _POLYGON_LINE,
            alphaMode="BLEND" if alpha < 1.0 or appearance.blended else "OPAQUE",
            baseColorTexture=texture,
        )
    if colors is not None:
        colors = np.asarray(colors, np.float32)
        if colors.shape[1] == 3:
            colors = np.column_stack((colors, np.ones(len(colors), np.float32)))
    prim = pyrender.Primitive(
        positions=np.asarray(coords, np.float32),
        normals=np.asarray(normals, np.float32) if upload_normals else None,
        texcoord_0=texcoord_0, texcoord_1=texcoord_1,
        color_0=colors, indices=indices, mode=mode, material=material,
    )
    vertex_attrs, vertex_attr_sizes = None, ()
    if appearance.shader is not None:  # a program's vertex attributes
        vertex_attrs, vertex_attr_sizes = _vertex_attrs(drawable, len(coords))
    center = None
    if alpha < 1.0 or appearance.blended or is_blended_pbr(appearance):  # sorts transparent meshes back to front
        positions = prim.positions
        center = (positions.min(axis=0) + positions.max(axis=0)) / 2.0
    style = PrimitiveStyle(
        appearance, lit and not pbr, pbr, texture, np.array([*base, alpha], np.float32),
        float(appearance.point_size), float(appearance.line_width), center,
        bounding_sphere(prim.positions) if mode == _TRIANGLES and appearance.polygon_mode == _POLYGON_FILL else None,
        unit_textures, unit_slots, unit_coords, vertex_attrs, vertex_attr_sizes,
    )
    return BuiltMesh(pyrender.Mesh([prim]), style)
