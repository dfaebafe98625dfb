"""The render seam (not Java3D's compile()): a live universe turned into plain draw data, kept up to date by diffs.

:class:`SceneExtractor` walks the live branch graphs of one VirtualUniverse and
keeps one :class:`~scenegraph.render.data.DrawItem` per drawn Shape3D
instance (world matrix, visibility, geometries, resolved appearance).  It
watches the graph through the core's change observers and, at each
:meth:`SceneExtractor.sync`, returns a :class:`~scenegraph.render.data.FrameDiff`
describing only what changed:

- a TransformGroup's new transform re-walks only its subtree (``moved``);
- a Switch flip re-walks only its subtree (``visibility``);
- a BranchGroup attached or detached while live adds or removes only its
  instances (``added`` / ``removed``), processed when it happens;
- a geometry's data, a Shape3D's geometry list or appearance, or any component
  of an appearance - down to a texture's ImageComponents and the components of
  its texture unit states - restyles only the instances using it (``restyled``).

Lights, fogs, backgrounds and bounding leaves are collected too, with their
world matrices (:mod:`._environment`): :attr:`SceneExtractor.environment`
holds them as plain data and each DrawItem names the lights and the fog acting
on it (``lights``, ``fog``) and the ModelClip clipping it (``model_clip``);
:meth:`SceneExtractor.background_for` picks the Background a camera sees.  A
change to any of them (or a move, a Switch flip above one, an attach or
detach) sets ``diff.environment`` and re-checks every instance; otherwise
only the instances that were added, moved or restyled are re-checked.
Instances whose lights, fog or ModelClip changed are in ``relit``.

The render contract
    The seam (this module and :mod:`._environment`) and the backend read the
    scene graph only through these methods, Java3D's retained-side reads: no
    capability check, no copy on the hot path (what they return must not be
    modified).  Everything else they see is public (``revision``,
    ``VirtualUniverse.locales``, ``Locale.branch_graphs``,
    ``Locale.get_virtual_universe``).

    =======================  ========================  ====================================================
    class                    method                    returns
    =======================  ========================  ====================================================
    Node                     ``render_parent()``       the parent Group or None
    Node                     ``render_bounds()``       the local Bounds (user or computed) or None
    Group                    ``render_children()``     the child list (entries may be None)
    Switch                   ``render_selected()``     the children drawn now (whichChild / childMask)
    OrderedGroup             ``render_child_index_order()`` ``(index, child)`` in drawing order
    TransformGroup           ``render_matrix()``       the local transform, (4, 4) float64
    Link                     ``render_shared()``       the SharedGroup or None
    Shape3D                  ``render_parts()``        ``(geometries, appearance)``
    Light, Fog (subclasses)  ``render_data()``         dict: color, region, bounding_leaf, scopes, enable
                                                       (lights), direction / position / attenuation /
                                                       spread_angle / concentration, front_distance /
                                                       back_distance / density
    Background               ``render_data()``         dict: color, image, scale_mode, region, bounding_leaf
    AlternateAppearance      ``render_data()``         dict: region, bounding_leaf, scopes, appearance
    ModelClip                ``render_data()``         dict: region, bounding_leaf, scopes, planes (six, local),
                                                       enables (six)
    BoundingLeaf             ``render_region()``       the local region Bounds or None
    NodeComponent            ``render_components()``   the components it references (restyle index)
    Appearance               ``render_data()``         dict: each component slot (pbr_material
                                                       included), texture_unit_state
    PBRMaterial              ``render_data()``         dict: the glTF factors, alpha mode / cutoff,
                                                       double_sided, normal_scale, occlusion_strength
                                                       and the five textures (Texture2D or None)
    Material, Coloring-,     ``render_data()``         dict of the fields the fixed-function pipeline uses
    Rendering-, Polygon-,                              (see each method)
    Transparency-, Line-,
    PointAttributes
    Texture                  ``render_data()``         dict: target, complete, format, size, boundary, filters,
                                                       mipmap and LOD state, anisotropy, images (a
                                                       TextureCubeMap: faces; a Texture3D: depth,
                                                       boundary_mode_r)
    Texture                  ``render_level_size()``   ``(width, height)`` of a level's image (a layer: a
                                                       cube face, a 3D slice), or None
    Texture                  ``render_level_rgba()``   a level's (layer's) texels, (H, W, 4) uint8 bottom
                                                       row first
    Texture3D                ``render_level_depth()``  the number of slices of a level's image, or None
    TextureAttributes        ``render_data()``         dict: texture_mode, texture_blend_color,
                                                       texture_transform (4, 4), combine
    TexCoordGeneration       ``render_data()``         dict: enable, gen_mode, format, plane_s .. plane_q
    TextureUnitState         ``render_data()``         dict: texture, texture_attributes, tex_coord_generation
    ImageComponent2D         ``render_rgba()``         the image as (H, W, 4) uint8 RGBA, top row first
    ShaderProgram            ``render_data()``         dict: language, shaders, vertex_attr_names,
                                                       shader_attr_names, shader_objects
    ShaderAttributeSet       ``render_data()``         per attribute a dict: name, kind, count, values,
                                                       array, attribute
    GeometryArray            ``render_arrays()``       dict: kind, quads, arrays (coords, colors, normals,
                                                       texcoords, vertex_attrs), primitives, vertex_map,
                                                       texcoord_map, vertex_attr_sizes
    Raster                   ``render_data()``         dict: type, clip_mode, position, src_offset, size,
                                                       dst_offset, image, image_components, image_y_up,
                                                       depth_component (``DrawItem.rasters``)
    =======================  ========================  ====================================================

    The backend gets plain data (:mod:`scenegraph.render.data`) plus three
    references it reads through the contract only: ``DrawItem.geometries``
    (``render_arrays()``, ``revision``), ``TextureData.source``
    (``render_level_size()`` / ``render_level_rgba()``) and
    ``BackgroundData.image`` (``render_rgba()``); ``RasterData.image`` is read the same way
    (``render_rgba()``).

Pure Python + numpy: a backend (``scenegraph.backend``) turns the diffs into
pyrender calls.
"""

from __future__ import annotations

import numpy as np

from ..bounds._bounds import BoundingBox, BoundingSphere
from ..components.appearance import Appearance, ColoringAttributes, PolygonAttributes, TransparencyAttributes
from ..components.texture import TexCoordGeneration, Texture, TextureAttributes
from ..core.scene_graph_object import NodeComponent, add_observer, remove_observer
from ..nodes.group import Group
from ..nodes.leaf import Link, Shape3D
from ..nodes.oriented_shape3d import OrientedShape3D
from ..nodes.decal_group import DecalGroup
from ..nodes.switch import OrderedGroup, Switch
from ..nodes.transform_group import TransformGroup
from ..nodes.universe import Locale
from ._environment import (
    ENV_LEAVES, EnvState, active_background, active_clip, alternate_for, assign, model_clip_for, snapshot,
)
from ._pose_plan import PosePlan
from ._rasters import split_rasters
from .shader_errors import ShaderErrorReports
from .data import (
    ShaderProgramData,
    BackgroundData, DrawItem, FrameDiff, MaterialData, OrientData, PBRMaterialData, ResolvedAppearance,
    TexGenData, TextureData, TextureUnitData,
)

__all__ = ["SceneExtractor", "SceneCompiler", "resolve_appearance", "active_background"]

_IDENTITY = np.eye(4)


def _locale_world(locale) -> np.ndarray:
    """Where ``locale``'s branches sit in the drawing frame (:class:`~scenegraph.nodes.universe.Locale`)."""
    offset = locale._drawing_offset()
    return _IDENTITY if offset is None else offset
_BLENDED_MODES = (TransparencyAttributes.FASTEST, TransparencyAttributes.NICEST, TransparencyAttributes.BLENDED)


def resolve_appearance(appearance: Appearance | None) -> ResolvedAppearance:
    """Java3D's drawing state of an Appearance, defaults filled in (Java3D's ``RenderMolecule`` and ``JoglPipeline``).

    A Material with lighting enabled gives ``material`` (the shape is lit
    when its geometry also has normals); without one the shape is drawn with
    the ColoringAttributes colour, its per-vertex colours, or white.  An
    enabled, complete texture gives ``texture`` (see :func:`resolve_texture`).
    Every component is read through its ``render_data()``.
    """
    if appearance is None:
        return ResolvedAppearance()
    slots = appearance.render_data()
    kw = {}
    _material(slots["material"], kw)
    coloring = slots["coloring_attributes"]
    if coloring is not None:
        data = coloring.render_data()
        kw["color"] = tuple(float(c) for c in data["color"])
        kw["flat"] = data["shade_model"] == ColoringAttributes.SHADE_FLAT
    _rendering(slots["rendering_attributes"], kw)
    _polygon(slots["polygon_attributes"], kw)
    _transparency(slots["transparency_attributes"], kw)
    if slots["pbr_material"] is not None:  # a glTF material (model loaders): drawn with a PBR shader
        kw["pbr_material"] = _pbr_material_data(slots["pbr_material"])
    if slots["line_attributes"] is not None:
        kw["line_width"] = float(slots["line_attributes"].render_data()["line_width"])
    if slots["point_attributes"] is not None:
        kw["point_size"] = float(slots["point_attributes"].render_data()["point_size"])
    texture = _texture_unit(slots)
    if texture is not None:
        kw["texture"] = texture
    units = _texture_units(slots)
    if units:
        kw["texture_units"] = units
    program = slots.get("shader_program")  # a ShaderAppearance
    if program is not None:
        kw["shader"] = _shader_data(program, slots["shader_attribute_set"], appearance)
    return ResolvedAppearance(**kw)


def _shader_data(program, attributes, appearance=None) -> ShaderProgramData:
    """A ShaderAppearance's program and attribute set as plain data (see :class:`ShaderProgramData`)."""
    p = program.render_data()
    entries = attributes.render_data() if attributes is not None else ()
    uniforms = tuple((u["name"], u["kind"], u["count"], u["values"]) for u in entries)
    label = program.get_name() or type(program).__name__
    named = {u["name"]: u["attribute"] for u in entries}
    source = (appearance, program, attributes, tuple(p["shader_objects"]), named)
    return ShaderProgramData(tuple(p["shaders"]), tuple(p["vertex_attr_names"]), uniforms, label,
                             tuple(p["shader_attr_names"]), tuple(bool(u["array"]) for u in entries), source)


def _material(material, kw: dict) -> None:
    if material is None:
        return
    m = material.render_data()
    if m["lighting_enable"]:
        kw["material"] = MaterialData(
            tuple(m["ambient"]), tuple(m["emissive"]), tuple(m["diffuse"]), tuple(m["specular"]),
            float(m["shininess"]), int(m["color_target"]),
        )


def _rendering(rendering, kw: dict) -> None:
    if rendering is None:
        return
    r = rendering.render_data()
    kw["visible"] = bool(r["visible"])
    kw["use_vertex_colors"] = not r["ignore_vertex_colors"]
    kw["depth_test"] = bool(r["depth_buffer_enable"])
    kw["depth_write"] = bool(r["depth_buffer_write_enable"])
    kw["depth_function"] = int(r["depth_test_function"])
    kw["alpha_function"] = int(r["alpha_test_function"])
    kw["alpha_value"] = float(r["alpha_test_value"])


def _polygon(polygon, kw: dict) -> None:
    if polygon is None:
        return
    p = polygon.render_data()
    kw["cull"] = int(p["cull_face"])
    kw["polygon_mode"] = int(p["polygon_mode"])
    kw["offset"] = float(p["polygon_offset"])
    kw["offset_factor"] = float(p["polygon_offset_factor"])
    kw["two_sided"] = bool(p["back_face_normal_flip"]) and p["cull_face"] != PolygonAttributes.CULL_BACK


def _transparency(transparency, kw: dict) -> None:
    if transparency is None:
        return
    t = transparency.render_data()
    if t["transparency_mode"] in _BLENDED_MODES:
        kw["transparency"] = float(t["transparency"])
        kw["blended"] = True
        kw["src_blend"] = int(t["src_blend_function"])
        kw["dst_blend"] = int(t["dst_blend_function"])
    elif t["transparency_mode"] == TransparencyAttributes.SCREEN_DOOR:
        kw["screen_door"] = float(t["transparency"])


_MULTI_LEVEL_MIN = (Texture.NICEST, Texture.MULTI_LEVEL_POINT, Texture.MULTI_LEVEL_LINEAR)
_NO_SUCH_FILTER = (  # SGIS sharpen/detail/filter4: not in Mesa; Java3D then falls back to BASE_LEVEL_LINEAR
    Texture.LINEAR_SHARPEN, Texture.LINEAR_SHARPEN_RGB, Texture.LINEAR_SHARPEN_ALPHA, Texture.FILTER4,
    6, 7, 8,  # Texture2D.LINEAR_DETAIL, LINEAR_DETAIL_RGB, LINEAR_DETAIL_ALPHA
)


def _filters(t: dict) -> tuple[int, int]:
    """(min, mag) filter after Java3D's fallbacks (FASTEST, NICEST, filters Mesa does not have)."""
    min_filter, mag_filter = t["min_filter"], t["mag_filter"]
    if min_filter in _NO_SUCH_FILTER:
        min_filter = Texture.BASE_LEVEL_LINEAR
    if mag_filter in _NO_SUCH_FILTER:
        mag_filter = Texture.BASE_LEVEL_LINEAR
    min_filter = {Texture.FASTEST: Texture.BASE_LEVEL_POINT, Texture.NICEST: Texture.MULTI_LEVEL_LINEAR}.get(
        min_filter, min_filter
    )
    mag_filter = {Texture.FASTEST: Texture.BASE_LEVEL_POINT, Texture.NICEST: Texture.BASE_LEVEL_LINEAR}.get(
        mag_filter, mag_filter
    )
    return min_filter, mag_filter


def _texture_data(texture, t: dict | None = None) -> TextureData:
    """The upload identity and GL sampler state of a complete Texture (``TextureRetained``'s rules):
    a Texture2D, a TextureCubeMap (a level's id and revision per face) or a Texture3D (with its depth
    and R boundary mode, which counts for the border colour as S and T do).

    ``t`` is the texture's ``render_data()`` (read here when not given).
    """
    t = texture.render_data() if t is None else t
    min_filter, mag_filter = _filters(t)
    generate = t["mip_map_mode"] == Texture.BASE_LEVEL and t["min_filter"] in _MULTI_LEVEL_MIN
    if t["mip_map_mode"] == Texture.BASE_LEVEL:
        base, top = 0, (t["max_mipmap_levels"] if generate else 0)
        uploaded = (0,)
    else:
        base, top = t["base_level"], t["maximum_level"]
        uploaded = tuple(range(base, top + 1))
    target = t.get("target", "2d")
    if target == "cube":
        faces = t["faces"]
        images = tuple(face[i] for face in faces for i in uploaded)
        levels = tuple((i, tuple(id(face[i]) for face in faces), tuple(face[i].revision for face in faces))
                       for i in uploaded)  # fmt: skip
    else:
        images = tuple(t["images"][i] for i in uploaded)
        levels = tuple((i, id(img), img.revision) for i, img in zip(uploaded, images))
    wrap_r = int(t.get("boundary_mode_r", Texture.WRAP))
    modes = (t["boundary_mode_s"], t["boundary_mode_t"]) + ((wrap_r,) if target == "3d" else ())
    clamp = Texture.CLAMP in modes  # Java3D sets the border colour when a mode is CLAMP
    anisotropy = 1.0
    if t["anisotropic_filter_mode"] != Texture.ANISOTROPIC_NONE:
        anisotropy = float(t["anisotropic_filter_degree"])
    return TextureData(
        texture_id=id(texture),
        levels=levels,
        format=int(t["format"]),
        width=int(t["width"]),
        height=int(t["height"]),
        boundary_width=int(t["boundary_width"]),
        wrap_s=int(t["boundary_mode_s"]),
        wrap_t=int(t["boundary_mode_t"]),
        min_filter=int(min_filter),
        mag_filter=int(mag_filter),
        border_color=tuple(t["boundary_color"]) if clamp else (0.0, 0.0, 0.0, 0.0),
        base_level=int(base),
        max_level=int(top),
        min_lod=float(t["minimum_lod"]),
        max_lod=float(t["maximum_lod"]),
        generate_mipmaps=generate,
        anisotropy=anisotropy,
        target=target,
        depth=int(t.get("depth", 1)),
        wrap_r=wrap_r,
        source=texture,
        images=images,
    )


_PBR_TEXTURES = (
    "base_color_texture", "metallic_roughness_texture", "normal_texture", "occlusion_texture", "emissive_texture",
)  # fmt: skip


def _pbr_material_data(material) -> PBRMaterialData:
    """A PBRMaterial as plain data: its factors, and each enabled, complete texture as its TextureData."""
    m = material.render_data()
    textures = {}
    for stem in _PBR_TEXTURES:
        texture = m[stem]
        t = texture.render_data() if texture is not None else None
        textures[stem] = _texture_data(texture, t) if t is not None and t["complete"] else None
    return PBRMaterialData(
        base_color=tuple(float(v) for v in m["base_color"]),
        metallic=float(m["metallic"]),
        roughness=float(m["roughness"]),
        emissive=tuple(float(v) for v in m["emissive"]),
        alpha_mode=str(m["alpha_mode"]),
        alpha_cutoff=float(m["alpha_cutoff"]),
        double_sided=bool(m["double_sided"]),
        normal_scale=float(m["normal_scale"]),
        occlusion_strength=float(m["occlusion_strength"]),
        **textures,
    )


_TEXGEN_COUNT = {
    TexCoordGeneration.TEXTURE_COORDINATE_2: 2,
    TexCoordGeneration.TEXTURE_COORDINATE_3: 3,
    TexCoordGeneration.TEXTURE_COORDINATE_4: 4,
}
_ZERO_PLANE = (0.0, 0.0, 0.0, 0.0)


def _texgen_data(texgen) -> TexGenData | None:
    """An enabled TexCoordGeneration as ``JoglPipeline.updateTexCoordGeneration`` programs GL."""
    if texgen is None:
        return None
    g = texgen.render_data()
    if not g["enable"]:
        return None
    count = _TEXGEN_COUNT[g["format"]]
    planes = (
        tuple(g["plane_s"]),
        tuple(g["plane_t"]),
        tuple(g["plane_r"]) if count >= 3 else _ZERO_PLANE,
        tuple(g["plane_q"]) if count == 4 else _ZERO_PLANE,
    )
    if g["gen_mode"] == TexCoordGeneration.SPHERE_MAP:
        planes = (_ZERO_PLANE,) * 4  # Java3D passes no planes for SPHERE_MAP
    return TexGenData(int(g["gen_mode"]), count, planes)


def resolve_texture(appearance: Appearance | None) -> TextureUnitData | None:
    """Texture unit 0 of an Appearance as Java3D's fixed-function pipeline applies it, or None.

    The unit is the Appearance's ``texture`` / ``texture_attributes`` /
    ``tex_coord_generation`` slots, or its texture unit state 0 when it has a
    texture unit state array (the other units: ``ResolvedAppearance.texture_units``).  None when there
    is no texture, or it is disabled or incomplete (``complete`` of its
    ``render_data()``: Java3D then disables texture mapping).  Without TextureAttributes the mode
    is REPLACE with an identity texture transform and a (0, 0, 0, 0) blend
    colour (``JoglPipeline.resetTextureAttributes``).
    """
    return None if appearance is None else _texture_unit(appearance.render_data())


def _texture_unit(slots: dict) -> TextureUnitData | None:
    """:func:`resolve_texture` from an Appearance's ``render_data()``."""
    units = slots["texture_unit_state"]
    if units is not None:
        return _unit_state_data(units[0] if units else None)
    return _unit_data(slots["texture"], slots["texture_attributes"], slots["tex_coord_generation"])


def _texture_units(slots: dict) -> tuple:
    """``ResolvedAppearance.texture_units``: each unit of a TextureUnitState array (None: off), up to
    the last enabled one, when one above unit 0 is enabled; else ``()``.

    Java3D's ``TextureBin`` keeps the units one to one (a disabled unit is not skipped: unit ``i``
    stays GL texture unit ``i``, and reads texture coordinate set ``texCoordSetMap[i]``).
    """
    units = slots["texture_unit_state"]
    if not units or len(units) < 2:
        return ()
    data = [_unit_state_data(unit) for unit in units]
    while data and data[-1] is None:
        data.pop()
    return tuple(data) if len(data) > 1 else ()


def _unit_state_data(unit) -> TextureUnitData | None:
    if unit is None:
        return None
    u = unit.render_data()
    return _unit_data(u["texture"], u["texture_attributes"], u["tex_coord_generation"])


def _unit_data(texture, attributes, texgen) -> TextureUnitData | None:
    t = texture.render_data() if texture is not None else None
    if t is None or not t["complete"]:
        return None
    kw = {}
    if attributes is not None:
        a = attributes.render_data()
        kw["mode"] = int(a["texture_mode"])
        kw["blend_color"] = tuple(a["texture_blend_color"])
        m = np.asarray(a["texture_transform"], np.float64)
        if not np.array_equal(m, _IDENTITY):
            kw["transform"] = tuple(float(v) for v in m.reshape(-1))
        if a["texture_mode"] == TextureAttributes.COMBINE:
            kw["combine"] = a["combine"]
    gen = _texgen_data(texgen)
    if gen is not None:
        kw["texgen"] = gen
    return TextureUnitData(_texture_data(texture, t), **kw)


def _components(appearance: Appearance | None) -> list[NodeComponent]:
    """The Appearance and every NodeComponent it reaches (texture -> its ImageComponents, unit states -> ...).

    All of them are indexed as used by the draw item, so a change to any (a
    texture's new image, an image's new pixels) restyles the item.
    """
    if appearance is None:
        return []
    out, seen, stack = [], set(), [appearance]
    while stack:
        component = stack.pop()
        if component is None or id(component) in seen:
            continue
        seen.add(id(component))
        out.append(component)
        stack.extend(component.render_components())
    return out


# Capability bits that keep a node's shapes apart (Java3D's compile keeps what they expose):
_REPORTING = (1 << 6) | (1 << 8)  # Node ALLOW_PICKABLE_WRITE, ALLOW_COLLIDABLE_WRITE
_SHAPE_WRITES = (1 << 13) | (1 << 15)  # Shape3D ALLOW_GEOMETRY_WRITE, ALLOW_APPEARANCE_WRITE
_TRANSFORM_WRITE = 1 << 18  # TransformGroup ALLOW_TRANSFORM_WRITE


def orient_data(shape) -> OrientData | None:
    """The OrientData of an OrientedShape3D the backend turns or scales per view; None for any other
    shape, and for ROTATE_NONE without constant scale (drawn as a plain Shape3D)."""
    if not isinstance(shape, OrientedShape3D):
        return None
    mode, axis, point, constant_scale, scale = shape.render_orientation()
    if mode == OrientedShape3D.ROTATE_NONE and not constant_scale:
        return None
    return OrientData(mode, axis, point, constant_scale, scale)


def mergeable(shape, path: tuple) -> bool:
    """Whether a renderer may draw this instance of ``shape`` merged with others: what Java3D's
    ``compile()`` is allowed to do.

    True when the shape was compiled (its branch graph was), is not reached through a Link
    (``path`` empty), cannot have its geometry or appearance replaced, and no node from it up to
    its Locale lets pickable or collidable be written, lets its transform be written (a
    TransformGroup with ALLOW_TRANSFORM_WRITE: which every behavior moving it needs), or chooses
    what is shown (a Switch, and so LOD).  Merging is the renderer's alone: the scene graph is never
    changed, so bounds, ``getLocalToVworld``, pick and collision reports (ENABLE_PICK_REPORTING, which
    every Primitive sets) still see every shape, and those flags do not keep shapes apart.
    """
    if path or not shape._compiled or shape._caps & (_REPORTING | _SHAPE_WRITES):
        return False
    if isinstance(shape, OrientedShape3D):  # Java3D's DONT_MERGE: its world differs per view and frame
        return False
    node = shape._parent_node()
    while node is not None:
        caps = node._caps
        if caps & _REPORTING or isinstance(node, (Switch, OrderedGroup)):  # ordered: drawn in its order
            return False
        if isinstance(node, TransformGroup) and caps & _TRANSFORM_WRITE:
            return False
        node = node._parent_node()
    return True


class SceneExtractor:
    """Plain draw data for one VirtualUniverse, updated incrementally.

    Parameters
    ----------
    universe : VirtualUniverse
        The universe whose Locales' live branch graphs are drawn.
    canvas : Canvas3D, optional
        The canvas drawing them (named in the ShaderErrors reported).

    Attributes
    ----------
    items : dict
        Current DrawItems by key (Link ids on the path, then the shape's id).
    environment : Environment
        The lights, fogs and backgrounds (plain data) the items' ``lights`` /
        ``fog`` keys refer to; replaced by a new object when they change.
    shader_errors : ShaderErrorReports
        Where a backend reports the shader errors of its frames (:mod:`scenegraph.render.shader_errors`).
    """

    def __init__(self, universe, canvas=None) -> None:
        self._universe = universe
        self.shader_errors = ShaderErrorReports(universe, canvas)
        self.items: dict[tuple, DrawItem] = {}
        # id(node) -> {link path: (node, parent world, visible from above)}
        self._places: dict[int, dict[tuple, tuple]] = {}
        # id(component or geometry) -> set of item keys using it
        self._users: dict[int, set] = {}
        self._item_uses: dict[tuple, list[int]] = {}
        self._dirty_nodes: dict[int, object] = {}
        self._dirty_components: dict[int, object] = {}
        self._diff = FrameDiff()
        self._published: dict[tuple, DrawItem] = {}
        self._built = False
        # environment leaves: key (link path + id) -> (node, world, shown)
        self._env_records: dict[tuple, tuple] = {}
        self._env_state = EnvState()
        self._env_dirty = False
        self._env_revision = 0
        self._touched: dict[int, DrawItem] = {}  # items whose shape changed: re-check their lights
        self._revisions: dict[tuple, list] = {}  # item key -> [(id(geometry), revision)] last resolved
        self._bounds: dict[tuple, tuple] = {}  # item key -> (world, stamp, world bounds): cached bounds
        self._plans: dict[int, PosePlan] = {}  # id(PoseStore) -> the plan for the groups it holds
        self._alternates: dict[tuple, tuple] = {}  # item key -> (AlternateAppearance key, its appearance)
        self._pending_stores: dict[int, object] = {}  # stores that published moves since the last sync
        self._loose_of: dict[int, PosePlan] = {}  # id(TransformGroup) -> the loose plan serving it
        self._last_moves: set | None = None  # ids of the groups the last sync placed (_LOOSE_MIN or more)
        add_observer(self._on_change)

    @property
    def environment(self):
        """The current :class:`~scenegraph.render.data.Environment` (lights, fogs, backgrounds)."""
        return self._env_state.environment

    def background_for(self, camera) -> BackgroundData | None:
        """The Background ``camera`` (a CameraData) sees now, or None (``getApplicationBackground``)."""
        return active_background(self._env_state.environment, camera)

    def clip_for(self, camera) -> float | None:
        """The back distance (world units) of the Clip ``camera`` sees now, or None (the View's applies)."""
        clip = active_clip(self._env_state.environment, camera)
        return None if clip is None else clip.back_distance

    def close(self) -> None:
        """Stop watching the graph."""
        remove_observer(self._on_change)

    # -- observing ----------------------------------------------------------
    def _ours(self, obj) -> bool:
        if isinstance(obj, Locale):
            return obj.get_virtual_universe() is self._universe
        return id(obj) in self._places

    def _on_change(self, kind: str, obj, other) -> None:
        if not self._built:
            return
        background_nodes = self._env_state.background_nodes
        if background_nodes and (id(obj) in background_nodes or id(other) in background_nodes):
            self._env_dirty = True  # a Background's geometry branch changed: rebuild its draw data
            if kind == "changed" and not isinstance(obj, NodeComponent):
                return
        if kind == "changed" and type(obj) is TransformGroup:  # a move: the hot case
            loose = self._loose_of.get(id(obj))
            if loose is not None:  # the plan reads every group's matrix when it computes
                loose.stale = True
                return
            if not self._plans:
                if id(obj) in self._places:
                    self._dirty_nodes[id(obj)] = obj
                return
        if kind == "poses":  # a PoseStore wrote the transforms of many groups: see sync
            self._pending_stores[id(obj)] = obj
            plan = self._plans.get(id(obj))
            if plan is not None:
                plan.stale = True
            return
        if kind == "poses_released":
            if id(obj) in self._plans:
                self._drop_plan(id(obj))
            elif self._pending_stores.pop(id(obj), None) is not None:
                for group in obj.groups:  # moves published, never planned: walk those groups again
                    if id(group) in self._places:
                        self._dirty_nodes[id(group)] = group
            return
        if self._plans and ((kind in ("attached", "detached") and self._ours(other))
                            or (kind == "relinked" and id(obj) in self._places)):
            self._drop_plans()  # the plans' subtrees are walked again from settled places
        if kind == "relocated":  # a Locale moved (``other``; None: all of them) or the first one went
            if obj is self._universe:
                self._drop_plans()
                for locale in obj.locales if other is None else (other,):
                    for branch in locale.branch_graphs:
                        self._forget(branch, ())
                        self._walk(branch, (), _locale_world(locale), True, self._diff)
            return
        if kind == "changed":
            if isinstance(obj, (TransformGroup, Switch, Shape3D, OrderedGroup)) and id(obj) in self._places:
                for key, plan in list(self._plans.items()):
                    if plan.covers(obj):
                        if isinstance(obj, (Switch, OrderedGroup)):
                            self._drop_plan(key)  # what is shown below changes: walk it again
                        else:
                            plan.touch()
                self._dirty_nodes[id(obj)] = obj
            elif isinstance(obj, ENV_LEAVES):
                if id(obj) in self._places:
                    self._env_dirty = True
            elif isinstance(obj, NodeComponent):
                if id(obj) in self._users:
                    self._dirty_components[id(obj)] = obj
                if id(obj) in self._env_state.components:
                    self._env_dirty = True
        elif kind == "attached" and self._ours(other):
            for path, world, visible in self._child_places(other, obj):
                self._walk(obj, path, world, visible, self._diff)
        elif kind == "detached" and self._ours(other):
            for path, _world, _visible in self._child_places(other, obj):
                self._forget(obj, path)
        elif kind == "relinked" and id(obj) in self._places:
            for path, (_node, world, visible) in list(self._places[id(obj)].items()):
                if other is not None:
                    self._forget(other, path + (id(obj),))
                shared = obj.render_shared()
                if shared is not None:
                    self._walk(shared, path + (id(obj),), world, visible, self._diff)

    def _child_places(self, parent, child):
        """Where a child of ``parent`` sits: (link path, world, visible) per instance of parent."""
        if isinstance(parent, Locale):  # attached to a Locale: at its place in the drawing frame
            return [((), _locale_world(parent), True)]
        places = []
        for path, (_node, world, visible) in self._places.get(id(parent), {}).items():
            if isinstance(parent, TransformGroup):
                world = world @ parent.render_matrix()
            if isinstance(parent, Switch):
                visible = visible and child in parent.render_selected()
            places.append((path, world, visible))
        return places

    # -- walking --------------------------------------------------------------
    def _walk(self, root, path: tuple, world: np.ndarray, visible: bool, diff: FrameDiff) -> None:
        """(Re)visit ``root`` and everything below it at ``path``; record changes in ``diff``."""
        stack = [(root, path, world, visible, self._order_above(root, path))]
        while stack:
            node, path, world, visible, order = stack.pop()
            self._places.setdefault(id(node), {})[path] = (node, world, visible)
            if isinstance(node, Shape3D):
                self._place_shape(node, path, world, visible, diff, order)
            elif isinstance(node, ENV_LEAVES):
                self._place_env(node, path + (id(node),), world, visible)
            elif isinstance(node, Link):
                shared = node.render_shared()
                if shared is not None:
                    stack.append((shared, path + (id(node),), world, visible, order))
            elif isinstance(node, OrderedGroup):
                group, decal = path + (id(node),), isinstance(node, DecalGroup)
                entries = list(enumerate(node.render_child_index_order()))
                for position, (index, child) in reversed(entries):  # popped in drawing order
                    stack.append((child, path, world, visible, (*order, (group, position, index, decal))))
            elif isinstance(node, Group):
                child_world = world @ node.render_matrix() if isinstance(node, TransformGroup) else world
                selected = node.render_selected() if isinstance(node, Switch) else None
                for child in reversed(node.render_children()):  # popped in scene order
                    if child is not None:
                        shown = visible and (selected is None or any(child is s for s in selected))
                        stack.append((child, path, child_world, shown, order))

    def _place_shape(self, shape: Shape3D, path: tuple, world, visible: bool, diff: FrameDiff,
                     order: tuple | None = None) -> None:
        key = path + (id(shape),)
        item = self.items.get(key)
        if item is None:
            item = DrawItem(key, shape, world, visible, [], resolve_appearance(shape.render_parts()[1]),
                            static=mergeable(shape, path), orient=orient_data(shape),
                            order=self._order_above(shape, path) if order is None else order)
            self._restyle(item)
            self.items[key] = item
            diff.added.append(item)
            return
        if order is not None and item.order != order:  # a childIndexOrder changed: drawn elsewhere
            item.order = order
            diff.restyled.append(item)
        if not np.array_equal(item.world, world):
            item.world = world
            diff.moved.append(item)
        if item.visible != visible:
            item.visible = visible
            diff.visibility.append(item)

    def _place_env(self, node, key: tuple, world, shown: bool) -> None:
        old = self._env_records.get(key)
        if old is None or old[2] != shown or not np.array_equal(old[1], world):
            self._env_dirty = True
        self._env_records[key] = (node, world, shown)

    def _restyle(self, item: DrawItem) -> bool:
        """Refresh an item's geometries and appearance; re-index what it uses. True if changed."""
        all_geometries, source = item.shape.render_parts()
        geometries, rasters, raster_uses = split_rasters([g for g in all_geometries if g is not None])
        alternate = self._alternates.get(item.key)
        if alternate is not None:  # an AlternateAppearance reaches it (_refresh_alternates)
            source = alternate[1]
        appearance = resolve_appearance(source)
        revisions = [(id(g), g.revision) for g in geometries]
        orient = orient_data(item.shape)  # an OrientedShape3D's new mode, axis, point or scale
        changed = (revisions != self._revisions.get(item.key) or appearance != item.appearance
                   or orient != item.orient or rasters != item.rasters)
        item.geometries, item.appearance, item.orient, item.rasters = geometries, appearance, orient, rasters
        self._revisions[item.key] = revisions
        for uid in self._item_uses.pop(item.key, ()):
            users = self._users.get(uid)
            if users is not None:
                users.discard(item.key)
                if not users:
                    del self._users[uid]
        uses = [id(c) for c in (*geometries, *raster_uses, *_components(source))]
        for uid in uses:
            self._users.setdefault(uid, set()).add(item.key)
        self._item_uses[item.key] = uses
        return changed

    def _order_above(self, node, path: tuple) -> tuple:
        """The :attr:`DrawItem.order` entries of the OrderedGroups above ``node`` at ``path`` (outermost
        first), following the Links on the path as :meth:`_ancestors` does."""
        entries, links, child = [], list(path), node
        while True:
            parent = child.render_parent()
            while parent is not None:
                if isinstance(parent, OrderedGroup):
                    group = (*links, id(parent))
                    for position, (index, kid) in enumerate(parent.render_child_index_order()):
                        if kid is child:
                            entries.append((group, position, index, isinstance(parent, DecalGroup)))
                            break
                child, parent = parent, parent.render_parent()
            if not links:
                return tuple(reversed(entries))
            places = self._places.get(links.pop())
            if not places:
                return tuple(reversed(entries))
            child = next(iter(places.values()))[0]

    def _forget(self, root, path: tuple) -> None:
        """Drop ``root`` and everything below it at ``path`` (a subtree that left the graph)."""
        stack = [(root, path)]
        while stack:
            node, path = stack.pop()
            places = self._places.get(id(node))
            if places is None or places.pop(path, None) is None:
                continue
            if not places:
                del self._places[id(node)]
            if isinstance(node, Shape3D):
                key = path + (id(node),)
                item = self.items.pop(key, None)
                self._revisions.pop(key, None)
                self._bounds.pop(key, None)
                if item is not None:
                    self._diff.removed.append(key)
                    for uid in self._item_uses.pop(key, ()):
                        users = self._users.get(uid)
                        if users is not None:
                            users.discard(key)
                            if not users:
                                del self._users[uid]
            elif isinstance(node, ENV_LEAVES):
                if self._env_records.pop(path + (id(node),), None) is not None:
                    self._env_dirty = True
            elif isinstance(node, Link):
                shared = node.render_shared()
                if shared is not None:
                    stack.append((shared, path + (id(node),)))
            elif isinstance(node, Group):
                stack.extend((c, path) for c in node.render_children() if c is not None)

    # -- syncing ----------------------------------------------------------------
    def sync(self) -> FrameDiff:
        """Bring the draw data up to date; return what changed since the last sync.

        The first call walks every live branch graph and returns every instance
        as ``added``.
        """
        if not self._built:
            self._built = True
            for locale in self._universe.locales:
                for branch in locale.branch_graphs:
                    self._walk(branch, (), _locale_world(locale), True, self._diff)
        diff = self._diff
        dirty_nodes, self._dirty_nodes = self._dirty_nodes, {}
        moves = []  # moved TransformGroups whose children are all Shape3Ds: placed together, after the walks
        for node in dirty_nodes.values():
            covered = self._plans and self._plan_for_dirty(node)
            if not covered and isinstance(node, TransformGroup):
                moves.append(node)
                continue
            for path, (_n, world, visible) in list(self._places.get(id(node), {}).items()):
                if covered:  # below batched groups: its world comes from the plan; a shape is restyled
                    item = self.items.get(path + (id(node),)) if isinstance(node, Shape3D) else None
                    if item is not None:
                        self._touched[id(item)] = item
                        if self._restyle(item):
                            diff.restyled.append(item)
                    continue
                if isinstance(node, Shape3D):
                    item = self.items.get(path + (id(node),))
                    if item is not None:
                        self._touched[id(item)] = item
                        if self._restyle(item):
                            diff.restyled.append(item)
                self._walk(node, path, world, visible, diff)
        if moves:
            self._place_moves(moves, diff)
        self._plan_loose(moves)
        plan_moved = self._compute_plans()
        dirty_components, self._dirty_components = self._dirty_components, {}
        restyled = {id(i) for i in diff.restyled}
        for component in dirty_components.values():
            for key in list(self._users.get(id(component), ())):
                item = self.items.get(key)
                if item is not None and id(item) not in restyled and self._restyle(item):
                    restyled.add(id(item))
                    diff.restyled.append(item)
        if plan_moved:
            if diff.moved:  # moved by a walk too: one list, made unique by _publish
                diff.moved.extend(plan_moved)
                plan_moved = ()
            else:
                diff.moved = plan_moved  # unique and current already (maybe the plan's tuple: read only)
        self._refresh_environment(diff)
        self._diff = FrameDiff()
        return self._publish(diff, unique_moved=bool(plan_moved))

    def _place_moves(self, groups: list, diff: FrameDiff) -> None:
        """What :meth:`_walk` does from each of ``groups`` (moved TransformGroups, no plan serving them):
        those with a child that is not a Shape3D are walked; for the others, the worlds of their
        children are computed in one stacked product and the shapes placed with them.

        ``world_above @ group matrix`` is the product ``_walk`` evaluates (numpy's matmul, one (4, 4)
        product per group either way), so the worlds are bit-identical.  Runs after the other walks of
        the sync (the order of the walks does not change what they leave: each walk from a node places
        its whole subtree from the current state), and places the shape-only groups after walking the
        others, so a group's place reflects a group above it moved in the same frame.
        """
        places, items = self._places, self.items
        simple = []
        for group in groups:
            group_places = places.get(id(group))
            if not group_places:
                continue
            children = [c for c in group.render_children() if c is not None]
            for child in children:
                if not isinstance(child, Shape3D):
                    for path, (_n, world, visible) in list(group_places.items()):
                        self._walk(group, path, world, visible, diff)
                    break
            else:
                simple.append((group, group_places, children))
        entries, aboves, locals_ = [], [], []
        for group, group_places, children in simple:
            matrix = group.render_matrix()
            for path, (_node, world, visible) in group_places.items():
                entries.append((path, visible, children))
                aboves.append(world)
                locals_.append(matrix)
        if not entries:
            return
        first = aboves[0]
        above = first if all(world is first for world in aboves) else _stack(aboves)  # broadcast: same products
        worlds = above @ _stack(locals_)
        rows = list(worlds)  # one (4, 4) view per entry: the world its children get
        placed, at = [], []  # the items placed again, and the entry of each
        visibility = diff.visibility
        for k, (path, visible, children) in enumerate(entries):
            world = rows[k]
            for child in children:
                places.setdefault(id(child), {})[path] = (child, world, visible)
                item = items.get(path + (id(child),))
                if item is None:
                    self._place_shape(child, path, world, visible, diff)
                    continue
                placed.append(item)
                at.append(k)
                if item.visible != visible:
                    item.visible = visible
                    visibility.append(item)
        if not placed:
            return
        before = _stack([item.world for item in placed])
        changed = (before != worlds[at]).reshape(len(placed), 16).any(axis=1)  # NaN: changed, as in _walk
        moved = diff.moved
        for i in np.flatnonzero(changed).tolist():
            item = placed[i]
            item.world = rows[at[i]]
            moved.append(item)

    # -- batched poses (scenegraph.render._pose_plan) ------------------------------
    def _plan_for_dirty(self, node) -> bool:
        """Whether a plan serves ``node``'s world; drops the plans a change of ``node`` would move."""
        if any(plan.covers(node) for plan in self._plans.values()):
            return True
        if isinstance(node, (TransformGroup, Switch)):
            for key, plan in list(self._plans.items()):
                if id(node) in plan.ancestor_ids:
                    self._drop_plan(key)
        return False

    def _plan_loose(self, moves: list) -> None:
        """Serve with a loose plan those of the groups ``moves`` (just placed) that moved in the sync
        before too (at least ``_LOOSE_MIN``): user code moving them with ``setTransform`` frame after frame.  Their next moves
        only mark the plan stale, and it computes their worlds together (``_pose_plan``)."""
        last, self._last_moves = self._last_moves, None
        if len(moves) < _LOOSE_MIN:
            return
        again = moves if last is None else [group for group in moves if id(group) in last]
        if last is None or len(again) < _LOOSE_MIN:
            self._last_moves = set(map(id, moves))
            return
        plan = PosePlan(self, None, ENV_LEAVES, groups=again)
        if not plan.roots:
            return
        self._plans[id(plan)] = plan
        for node_id in plan.node_ids:
            self._loose_of[node_id] = plan

    def _compute_plans(self) -> list:
        """Bring the plans up to date; returns the items they moved (unique, current)."""
        pending, self._pending_stores = self._pending_stores, {}
        for key, store in pending.items():
            if key not in self._plans and not store.released:
                for other in [k for k, plan in self._plans.items() if plan.loose]:
                    self._drop_plan(other)  # a store's groups may be a loose plan's: one plan per group
                self._plans[key] = PosePlan(self, store, ENV_LEAVES)
        for key, plan in list(self._plans.items()):
            if plan.loose:
                plan.idle = 0 if plan.stale else plan.idle + 1
                if plan.idle > _LOOSE_IDLE:  # its groups stopped moving: walk them again when they do
                    self._drop_plan(key)
        moved = [m for plan in self._plans.values() if plan.stale for m in (plan.compute(self._place_env),) if m]
        if len(moved) == 1:
            return moved[0]  # one plan: its own sequence (a tuple when all its items moved)
        return [item for part in moved for item in part]

    def _drop_plan(self, key: int) -> None:
        """Stop serving worlds from a plan: bring it up to date, then write its worlds into the places."""
        plan = self._plans.pop(key, None)
        if plan is None:
            return
        if plan.loose:
            for node_id in plan.node_ids:
                if self._loose_of.get(node_id) is plan:
                    del self._loose_of[node_id]
        if plan.stale:
            self._diff.moved.extend(plan.compute(self._place_env))
        plan.settle(self._places)

    def _drop_plans(self) -> None:
        for key in list(self._plans):
            self._drop_plan(key)

    # -- lights, fogs, backgrounds ------------------------------------------------
    def _refresh_alternates(self, diff: FrameDiff) -> None:
        """Which AlternateAppearance (``_environment.alternate_for``) replaces the appearance of each item
        whose shape allows it; the items whose choice changed are restyled.  Looks at the items only while
        some AlternateAppearance is live or some item uses one (otherwise it costs nothing)."""
        state = self._env_state
        if not state.alternates and not self._alternates:
            return
        restyled = {id(i) for i in diff.restyled}
        added = {id(i) for i in diff.added}
        for key in [k for k in self._alternates if k not in self.items]:  # items gone
            del self._alternates[key]
        for key, item in list(self.items.items()):
            allowed = item.shape._appearance_override
            choice = None
            if allowed and state.alternates:
                choice = alternate_for(self._world_bounds(item), state, lambda item=item: self._ancestors(item))
            old = self._alternates.get(key)
            if (old is None) == (choice is None) and (old is None or (old[0] == choice[0] and old[1] is choice[1])):
                continue
            if choice is None:
                del self._alternates[key]
            else:
                self._alternates[key] = choice
            if self._restyle(item) and id(item) not in restyled and id(item) not in added:
                restyled.add(id(item))
                diff.restyled.append(item)

    def _refresh_environment(self, diff: FrameDiff) -> None:
        """Rebuild the environment if it changed; re-check the lights, fog, alternate appearance and model
        clip of the instances concerned."""
        old = self._env_state
        touched = dict(self._touched) if old.model_clips else {}  # (without ModelClips before: all or none)
        try:
            self._refresh_lights_and_fog(diff)
        finally:
            self._refresh_alternates(diff)
            self._refresh_model_clips(diff, old, touched)

    def _refresh_model_clips(self, diff: FrameDiff, old: EnvState, touched: dict) -> None:
        """Which ModelClip (``_environment.model_clip_for``) clips each instance concerned: every instance
        when the ModelClips' regions or scopes changed (``old``: the state before this sync), else those
        added, moved, restyled or ``touched``; the instances whose choice changed are ``relit``.  Costs
        nothing while no ModelClip is live nor was.  A change of planes or enables alone changes the
        environment's :class:`~scenegraph.render.data.ModelClipData`, which the backend reads per frame."""
        state = self._env_state
        if not state.model_clips and not old.model_clips:
            return
        if state is not old and state.model_clips != old.model_clips:
            candidates = list(self.items.values())
        else:
            found = {id(i): i for i in (*diff.added, *diff.moved, *diff.restyled)}
            found.update(touched)
            candidates = found.values()
        items, added = self.items, {id(i) for i in diff.added}
        relit = {id(i) for i in diff.relit}
        for item in candidates:
            if items.get(item.key) is not item:
                continue
            clip = None
            if state.model_clips:
                above = lambda item=item: self._ancestors(item)  # noqa: E731
                clip = model_clip_for(self._world_bounds(item), state, above)
            if clip != item.model_clip:
                item.model_clip = clip
                if id(item) not in added and id(item) not in relit:
                    relit.add(id(item))
                    diff.relit.append(item)

    def _refresh_lights_and_fog(self, diff: FrameDiff) -> None:
        """Rebuild the environment if it changed; re-check the lights and fog of the instances concerned."""
        touched, self._touched = self._touched, {}
        if self._env_dirty:
            self._env_dirty = False
            self._env_revision += 1
            old, self._env_state = self._env_state, snapshot(self._env_records, self._env_revision,
                                                      (resolve_appearance, _components))  # Background geometry
            diff.environment = True
            if self._env_state.same_reach(old):  # only colours/directions/... changed: same light sets
                candidates = {id(i): i for i in (*diff.added, *diff.moved, *diff.restyled)}
                candidates.update(touched)
                candidates = candidates.values()
            else:
                candidates = list(self.items.values())
        elif self._env_state.empty:
            return
        elif self._plan_environment(diff, touched):
            return
        else:
            candidates = {id(i): i for i in (*diff.added, *diff.moved, *diff.restyled)}
            candidates.update(touched)
            candidates = candidates.values()
        for plan in self._plans.values():
            plan.env = None  # the light sets below may change other than through _plan_environment
        state, items = self._env_state, self.items
        added = {id(i) for i in diff.added}
        many = _MANY <= len(candidates) and _plain_regions(state)
        if many:
            candidates = [item for item in candidates if items.get(item.key) is item]
            results = _assign_many(candidates, state)
        for index, item in enumerate(candidates):
            if many:
                lights, fog = results[index]
                if lights is None:  # not computed together (no plain box, or fogs to choose between)
                    lights, fog = assign(self._world_bounds(item), state, None)
            elif items.get(item.key) is not item:
                continue
            else:
                lights, fog = assign(self._world_bounds(item), state, lambda item=item: self._ancestors(item))
            if lights != item.lights or fog != item.fog:
                item.lights, item.fog = lights, fog
                if id(item) not in added:
                    diff.relit.append(item)

    def _plan_environment(self, diff: FrameDiff, touched: dict) -> bool:
        """The light sets of a frame in which only one plan's items moved, all of them, with the
        environment unchanged; False (nothing done) for any other frame.

        The plan keeps its items' local boxes and last region codes (:class:`_PlanEnvironment`), so only
        the items whose codes changed are looked at one by one: the results of :func:`_assign_many`, from
        the same products and comparisons (:func:`_region_codes`)."""
        moved = diff.moved
        if type(moved) is not tuple or diff.added or diff.restyled or touched or len(moved) < _MANY:
            return False
        plan = next((p for p in self._plans.values() if p.items is moved), None)
        state = self._env_state
        if plan is None or plan.item_worlds is None or not _plain_regions(state):
            return False
        if len(state.lights) > 62 or len(state.fogs) > 62:
            return False
        env = plan.env
        if env is None or env.state is not state:
            env = plan.env = _PlanEnvironment(plan, state)
        m = plan.worlds[env.slots]
        with np.errstate(all="ignore"):
            lcodes, fcodes = _region_codes(m, env.local, state)
        if env.lcodes is None:
            changed = range(len(env.where))
        else:
            changed = np.flatnonzero((lcodes != env.lcodes) | (fcodes != env.fcodes)).tolist()
        env.lcodes, env.fcodes = lcodes, fcodes
        relit, items, where = diff.relit, plan.items, env.where
        for k in changed:
            item = items[where[k]]
            lights, fog = env.sets.result(int(lcodes[k]), int(fcodes[k]))
            if lights is None:  # fogs to choose between: the scalar path
                lights, fog = assign(self._world_bounds(item), state, None)
            if lights != item.lights or fog != item.fog:
                item.lights, item.fog = lights, fog
                relit.append(item)
        for index in env.others:  # local bounds that are not a finite box: the scalar path
            item = items[index]
            lights, fog = assign(self._world_bounds(item), state, None)
            if lights != item.lights or fog != item.fog:
                item.lights, item.fog = lights, fog
                relit.append(item)
        return True

    def _world_bounds(self, item: DrawItem):
        """The instance's world bounds (the shape's local bounds transformed), cached while nothing moves."""
        shape = item.shape
        stamp = (shape.revision, tuple(self._revisions.get(item.key, ())))
        cached = self._bounds.get(item.key)
        if cached is not None and cached[1] == stamp and np.array_equal(cached[0], item.world):
            return cached[2]  # by value: a pose plan moves an item's world in place
        local = shape.render_bounds()
        bounds = None
        if local is not None:
            bounds = local.clone()
            bounds.transform(item.world)
        self._bounds[item.key] = (item.world.copy(), stamp, bounds)
        return bounds

    def _ancestors(self, item: DrawItem) -> set:
        """Ids of every Group above an instance, following the Links on its path (scope tests)."""
        ids: set = set()
        node, links = item.shape, list(item.key[:-1])
        while True:
            parent = node.render_parent()
            while parent is not None:
                ids.add(id(parent))
                node, parent = parent, parent.render_parent()
            if not links:
                return ids
            places = self._places.get(links.pop())
            if not places:
                return ids
            node = next(iter(places.values()))[0]

    def _publish(self, diff: FrameDiff, unique_moved: bool = False) -> FrameDiff:
        """Net effect for a backend: it sees each instance object added once and removed once.

        Only the keys touched by additions or removals are compared, so the
        cost follows the size of the change, not of the scene.
        """
        published, items = self._published, self.items
        touched = dict.fromkeys([*(i.key for i in diff.added), *diff.removed])
        added, removed = [], []
        for key in touched:
            old, new = published.get(key), items.get(key)
            if old is new:
                continue  # came and went (or was replaced and put back) before anyone drew it
            if old is not None:
                removed.append(key)
                del published[key]
            if new is not None:
                added.append(new)
                published[key] = new
        skip = {i.key for i in added}
        return FrameDiff(
            added,
            removed,
            diff.moved if unique_moved and not skip else _unique(diff.moved, skip, items),
            _unique(diff.visibility, skip, items),
            _unique(diff.restyled, skip, items),
            _unique(diff.relit, skip, items),
            diff.environment,
        )


#: From how many instances on the lights and fog of the instances to re-check are computed together.
_MANY = 8

#: From how many TransformGroups moved one by one in two syncs in a row a loose plan serves them, and
#: after how many syncs without a move of theirs it is dropped.
_LOOSE_MIN = 32
_LOOSE_IDLE = 8


def _plain_regions(state) -> bool:
    """Whether :func:`_assign_many` can test every region of ``state``: no scopes, and each region a
    BoundingBox or BoundingSphere (any empty or infinite region too)."""
    if state.scoped:
        return False
    for _key, region, _scopes in (*state.lights, *state.fogs):
        if type(region) not in (BoundingBox, BoundingSphere) and not (region._empty or region._infinite):
            return False
    return True


def _assign_many(items: list, state) -> list:
    """:func:`._environment.assign` of each item's world bounds, computed with numpy for all of them.

    Each item's world bounds are what ``SceneExtractor._world_bounds`` makes of them (the shape's local
    BoundingBox transformed by ``item.world``: ``BoundingBox._transform_m``'s products and sums, in its
    order), and each test is the scalar one (``BoundingBox._meets_finite``: the box/box comparisons,
    ``_sphere_box_meet``'s distance), so the light sets are the same.  Returns ``(lights, fog)`` per
    item, or ``(None, None)`` for the items left to the scalar path: local bounds that are not a finite,
    non-empty BoundingBox, or more than one fog reaching the item (``closest_intersection`` picks one).
    """
    out: list = [(None, None)] * len(items)
    if state.empty:
        return [((), None)] * len(items)
    boxes, where = [], []
    for index, item in enumerate(items):
        local = item.shape.render_bounds()
        if local is None:
            out[index] = ((), None)
        elif type(local) is BoundingBox and not (local._empty or local._infinite):
            boxes.append((local._lx, local._ly, local._lz, local._ux, local._uy, local._uz))
            where.append(index)
        elif local._empty:
            out[index] = ((), None)
    if not boxes:
        return out
    with np.errstate(all="ignore"):  # overflows and NaNs as Python floats have them, silently
        return _assign_boxes(items, state, out, np.array(boxes), where)


class _RegionSets:
    """``(lights, fog)`` from region codes (bit k of the light code: ``state.lights[k]`` meets; the same
    for fogs), made once per code pair; ``(None, None)`` when several fogs reach (``closest_intersection``
    picks one: the scalar path)."""

    def __init__(self, state) -> None:
        self._light_keys = [key for key, _region, _scopes in state.lights]
        self._fog_keys = [key for key, _region, _scopes in state.fogs]
        self._sets: dict = {}

    def result(self, lcode: int, fcode: int):
        result = self._sets.get((lcode, fcode))
        if result is None:
            acting = [self._fog_keys[k] for k in range(len(self._fog_keys)) if fcode >> k & 1]
            if len(acting) > 1:
                result = (None, None)
            else:
                keys = tuple(self._light_keys[k] for k in range(len(self._light_keys)) if lcode >> k & 1)
                result = (keys, acting[0] if acting else None)
            self._sets[(lcode, fcode)] = result
        return result


class _PlanEnvironment:
    """What :meth:`SceneExtractor._plan_environment` keeps for one plan and one environment state: its
    items' local boxes (``where``: the items that have a finite box; ``others``: those whose bounds are
    another kind, left to the scalar path) and the region codes their lights and fog were last set from."""

    def __init__(self, plan, state) -> None:
        self.state = state
        boxes, self.where, self.others = [], [], []
        for index, item in enumerate(plan.items):
            local = item.shape.render_bounds()
            if local is None or local._empty:
                continue  # no light, no fog: what the general path gave it already
            if type(local) is BoundingBox and not local._infinite:
                boxes.append((local._lx, local._ly, local._lz, local._ux, local._uy, local._uz))
                self.where.append(index)
            else:
                self.others.append(index)
        self.local = np.array(boxes, dtype=np.float64).reshape(len(boxes), 6)
        self.slots = plan.item_slots[np.array(self.where, dtype=np.intp)]
        self.lcodes = self.fcodes = None
        self.sets = _RegionSets(state)


def _region_codes(m: np.ndarray, local: np.ndarray, state) -> tuple[np.ndarray, np.ndarray]:
    """Per box (local boxes ``local`` (N, 6) moved by the worlds ``m`` (N, 4, 4)), the bits of the light and
    of the fog regions of ``state`` it meets (62 of each at most), as ``(N,) int64`` arrays."""
    lo, hi = _world_boxes(m, local)
    count = len(local)
    light_codes = np.zeros(count, dtype=np.int64)
    for k, (_key, region, _scopes) in enumerate(state.lights):
        light_codes |= _meets(region, lo, hi, count).astype(np.int64) << k
    fog_codes = np.zeros(count, dtype=np.int64)
    for k, (_key, region, _scopes) in enumerate(state.fogs):
        fog_codes |= _meets(region, lo, hi, count).astype(np.int64) << k
    return light_codes, fog_codes


def _world_boxes(m: np.ndarray, local: np.ndarray) -> tuple[list, list]:
    """The world boxes (per axis: lows, highs) of the local boxes ``local`` under the worlds ``m``:
    ``BoundingBox._transform_m``'s products and sums, in its order."""
    lo, hi = [], []
    for i in range(3):  # BoundingBox._transform_m, axis by axis
        a, b = m[:, i, 0] * local[:, 0], m[:, i, 0] * local[:, 3]
        first = a <= b
        mn, mx = np.where(first, a, b), np.where(first, b, a)
        for j in (1, 2):
            a, b = m[:, i, j] * local[:, j], m[:, i, j] * local[:, 3 + j]
            first = a <= b
            mn, mx = mn + np.where(first, a, b), mx + np.where(first, b, a)
        lo.append(mn + m[:, i, 3])
        hi.append(mx + m[:, i, 3])
    return lo, hi


def _meets(region, lo: list, hi: list, count: int) -> np.ndarray:
    """Whether each world box meets ``region`` (``BoundingBox._meets_finite``'s comparisons, or
    ``_sphere_box_meet``'s distance)."""
    if region._empty:
        return np.zeros(count, dtype=bool)
    if region._infinite:
        return np.ones(count, dtype=bool)
    if type(region) is BoundingBox:
        return ((hi[0] > region._lx) & (region._ux > lo[0]) & (hi[1] > region._ly) & (region._uy > lo[1])
                & (hi[2] > region._lz) & (region._uz > lo[2]))
    dis = None  # _sphere_box_meet
    for c, l, h in ((region._cx, lo[0], hi[0]), (region._cy, lo[1], hi[1]), (region._cz, lo[2], hi[2])):
        term = np.where(c < l, (c - l) * (c - l), np.where(c > h, (c - h) * (c - h), 0.0))
        dis = term if dis is None else dis + term
    return dis <= region._r * region._r


def _assign_boxes(items: list, state, out: list, local: np.ndarray, where: list) -> list:
    """:func:`_assign_many` for the items at ``where``, whose local boxes are the rows of ``local``."""
    m = _stack([items[i].world for i in where])
    lo, hi = _world_boxes(m, local)
    count = len(where)
    lights = [(key, _meets(region, lo, hi, count)) for key, region, _scopes in state.lights]
    fogs = [(key, _meets(region, lo, hi, count)) for key, region, _scopes in state.fogs]
    light_codes = _codes([hit for _key, hit in lights], count)
    fog_codes = _codes([hit for _key, hit in fogs], count)
    result = _RegionSets(state).result
    for index, lcode, fcode in zip(where, light_codes, fog_codes):
        out[index] = result(lcode, fcode)
    return out


def _codes(hits: list, count: int) -> list:
    """Per item, the bits of the regions it meets (bit k: ``hits[k]``), as Python ints."""
    if len(hits) <= 62:
        codes = np.zeros(count, dtype=np.int64)
        for k, hit in enumerate(hits):
            codes |= hit.astype(np.int64) << k
        return codes.tolist()
    code = [0] * count
    for k, hit in enumerate(hits):
        if hit.any():
            code = [c | (1 << k) if h else c for c, h in zip(code, hit.tolist())]
    return code


def _stack(matrices: list) -> np.ndarray:
    """``np.stack`` of (4, 4) arrays (a third of its time: one concatenate)."""
    return np.concatenate(matrices).reshape(len(matrices), 4, 4)


def _unique(seq, skip: set, items: dict) -> list:
    seen, out = set(), []
    for item in seq:
        key = item.key
        if key not in seen and key not in skip and items.get(key) is item:
            seen.add(key)
            out.append(item)
    return out


#: The seam's name before the layout change (``scenegraph.compile.SceneCompiler``), kept so that code
#: written against it still runs; the new name says what it does and is not Java3D's compile().
SceneCompiler = SceneExtractor
