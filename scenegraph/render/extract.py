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
on it (``lights``, ``fog``); :meth:`SceneExtractor.background_for` picks the
Background a camera sees.  A change to any of them (or a move, a Switch
flip above one, an attach or detach) sets ``diff.environment`` and re-checks
every instance; otherwise only the instances that were added, moved or
restyled are re-checked.  Instances whose lights or fog changed are in
``relit``.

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
    TransformGroup           ``render_matrix()``       the local transform, (4, 4) float64
    Link                     ``render_shared()``       the SharedGroup or None
    Shape3D                  ``render_parts()``        ``(geometries, appearance)``
    Light, Fog (subclasses)  ``render_data()``         dict: color, region, bounding_leaf, scopes, enable
                                                       (lights), direction / position / attenuation /
                                                       spread_angle / concentration, front_distance /
                                                       back_distance / density
    Background               ``render_data()``         dict: color, image, scale_mode, region, bounding_leaf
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
    Texture                  ``render_data()``         dict: complete, format, size, boundary, filters,
                                                       mipmap and LOD state, anisotropy, images
    Texture                  ``render_level_size()``   ``(width, height)`` of a level's image, or None
    Texture                  ``render_level_rgba()``   a level's texels, (H, W, 4) uint8 bottom row first
    TextureAttributes        ``render_data()``         dict: texture_mode, texture_blend_color,
                                                       texture_transform (4, 4), combine
    TexCoordGeneration       ``render_data()``         dict: enable, gen_mode, format, plane_s .. plane_q
    TextureUnitState         ``render_data()``         dict: texture, texture_attributes, tex_coord_generation
    ImageComponent2D         ``render_rgba()``         the image as (H, W, 4) uint8 RGBA, top row first
    GeometryArray            ``render_arrays()``       dict: kind, quads, arrays (coords, colors, normals,
                                                       texcoords), primitives, vertex_map, texcoord_map
    =======================  ========================  ====================================================

    The backend gets plain data (:mod:`scenegraph.render.data`) plus three
    references it reads through the contract only: ``DrawItem.geometries``
    (``render_arrays()``, ``revision``), ``TextureData.source``
    (``render_level_size()`` / ``render_level_rgba()``) and
    ``BackgroundData.image`` (``render_rgba()``).

Pure Python + numpy: a backend (``scenegraph.backend``) turns the diffs into
pyrender calls.
"""

from __future__ import annotations

import numpy as np

from ..components.appearance import Appearance, ColoringAttributes, PolygonAttributes, TransparencyAttributes
from ..components.texture import TexCoordGeneration, Texture, TextureAttributes
from ..core.scene_graph_object import NodeComponent, add_observer, remove_observer
from ..nodes.group import Group
from ..nodes.leaf import Link, Shape3D
from ..nodes.switch import Switch
from ..nodes.transform_group import TransformGroup
from ..nodes.universe import Locale
from ._environment import ENV_LEAVES, EnvState, active_background, assign, snapshot
from ._pose_plan import PosePlan
from .data import (
    BackgroundData, DrawItem, FrameDiff, MaterialData, PBRMaterialData, ResolvedAppearance, TexGenData,
    TextureData, TextureUnitData,
)

__all__ = ["SceneExtractor", "SceneCompiler", "resolve_appearance", "active_background"]

_IDENTITY = np.eye(4)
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
    return ResolvedAppearance(**kw)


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
    """The upload identity and GL sampler state of a complete Texture2D (``TextureRetained``'s rules).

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
    images = tuple(t["images"][i] for i in uploaded)
    clamp = Texture.CLAMP in (t["boundary_mode_s"], t["boundary_mode_t"])
    anisotropy = 1.0
    if t["anisotropic_filter_mode"] != Texture.ANISOTROPIC_NONE:
        anisotropy = float(t["anisotropic_filter_degree"])
    return TextureData(
        texture_id=id(texture),
        levels=tuple((i, id(img), img.revision) for i, img in zip(uploaded, images)),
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
    texture unit state array (units beyond 0 are not drawn).  None when there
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
        unit = units[0] if units else None
        if unit is None:
            return None
        u = unit.render_data()
        texture, attributes, texgen = u["texture"], u["texture_attributes"], u["tex_coord_generation"]
    else:
        texture = slots["texture"]
        attributes, texgen = slots["texture_attributes"], slots["tex_coord_generation"]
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


class SceneExtractor:
    """Plain draw data for one VirtualUniverse, updated incrementally.

    Parameters
    ----------
    universe : VirtualUniverse
        The universe whose Locales' live branch graphs are drawn.

    Attributes
    ----------
    items : dict
        Current DrawItems by key (Link ids on the path, then the shape's id).
    environment : Environment
        The lights, fogs and backgrounds (plain data) the items' ``lights`` /
        ``fog`` keys refer to; replaced by a new object when they change.
    """

    def __init__(self, universe) -> None:
        self._universe = universe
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
        self._pending_stores: dict[int, object] = {}  # stores that published moves since the last sync
        add_observer(self._on_change)

    @property
    def environment(self):
        """The current :class:`~scenegraph.render.data.Environment` (lights, fogs, backgrounds)."""
        return self._env_state.environment

    def background_for(self, camera) -> BackgroundData | None:
        """The Background ``camera`` (a CameraData) sees now, or None (``getApplicationBackground``)."""
        return active_background(self._env_state.environment, camera)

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
        if kind == "changed":
            if isinstance(obj, (TransformGroup, Switch, Shape3D)) and id(obj) in self._places:
                for key, plan in list(self._plans.items()):
                    if plan.covers(obj):
                        if isinstance(obj, Switch):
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
        if isinstance(parent, Locale):  # attached to a Locale
            return [((), _IDENTITY, True)]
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
        stack = [(root, path, world, visible)]
        while stack:
            node, path, world, visible = stack.pop()
            self._places.setdefault(id(node), {})[path] = (node, world, visible)
            if isinstance(node, Shape3D):
                self._place_shape(node, path, world, visible, diff)
            elif isinstance(node, ENV_LEAVES):
                self._place_env(node, path + (id(node),), world, visible)
            elif isinstance(node, Link):
                shared = node.render_shared()
                if shared is not None:
                    stack.append((shared, path + (id(node),), world, visible))
            elif isinstance(node, Group):
                child_world = world @ node.render_matrix() if isinstance(node, TransformGroup) else world
                selected = node.render_selected() if isinstance(node, Switch) else None
                for child in reversed(node.render_children()):  # popped in scene order
                    if child is not None:
                        shown = visible and (selected is None or any(child is s for s in selected))
                        stack.append((child, path, child_world, shown))

    def _place_shape(self, shape: Shape3D, path: tuple, world, visible: bool, diff: FrameDiff) -> None:
        key = path + (id(shape),)
        item = self.items.get(key)
        if item is None:
            item = DrawItem(key, shape, world, visible, [], resolve_appearance(shape.render_parts()[1]))
            self._restyle(item)
            self.items[key] = item
            diff.added.append(item)
            return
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
        geometries = [g for g in all_geometries if g is not None]
        appearance = resolve_appearance(source)
        revisions = [(id(g), g.revision) for g in geometries]
        changed = revisions != self._revisions.get(item.key) or appearance != item.appearance
        item.geometries, item.appearance = geometries, appearance
        self._revisions[item.key] = revisions
        for uid in self._item_uses.pop(item.key, ()):
            users = self._users.get(uid)
            if users is not None:
                users.discard(item.key)
                if not users:
                    del self._users[uid]
        uses = [id(c) for c in (*geometries, *_components(source))]
        for uid in uses:
            self._users.setdefault(uid, set()).add(item.key)
        self._item_uses[item.key] = uses
        return changed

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
                    self._walk(branch, (), _IDENTITY, True, self._diff)
        diff = self._diff
        dirty_nodes, self._dirty_nodes = self._dirty_nodes, {}
        for node in dirty_nodes.values():
            covered = self._plans and self._plan_for_dirty(node)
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

    def _compute_plans(self) -> list:
        """Bring the plans up to date; returns the items they moved (unique, current)."""
        pending, self._pending_stores = self._pending_stores, {}
        for key, store in pending.items():
            if key not in self._plans and not store.released:
                self._plans[key] = PosePlan(self, store, ENV_LEAVES)
        moved = [m for plan in self._plans.values() if plan.stale for m in (plan.compute(self._place_env),) if m]
        if len(moved) == 1:
            return moved[0]  # one plan: its own sequence (a tuple when all its items moved)
        return [item for part in moved for item in part]

    def _drop_plan(self, key: int) -> None:
        """Stop serving worlds from a plan: bring it up to date, then write its worlds into the places."""
        plan = self._plans.pop(key, None)
        if plan is None:
            return
        if plan.stale:
            self._diff.moved.extend(plan.compute(self._place_env))
        plan.settle(self._places)

    def _drop_plans(self) -> None:
        for key in list(self._plans):
            self._drop_plan(key)

    # -- lights, fogs, backgrounds ------------------------------------------------
    def _refresh_environment(self, diff: FrameDiff) -> None:
        """Rebuild the environment if it changed; re-check the lights and fog of the instances concerned."""
        touched, self._touched = self._touched, {}
        if self._env_dirty:
            self._env_dirty = False
            self._env_revision += 1
            old, self._env_state = self._env_state, snapshot(self._env_records, self._env_revision)
            diff.environment = True
            if self._env_state.same_reach(old):  # only colours/directions/... changed: same light sets
                candidates = {id(i): i for i in (*diff.added, *diff.moved, *diff.restyled)}
                candidates.update(touched)
                candidates = candidates.values()
            else:
                candidates = list(self.items.values())
        elif self._env_state.empty:
            return
        else:
            candidates = {id(i): i for i in (*diff.added, *diff.moved, *diff.restyled)}
            candidates.update(touched)
            candidates = candidates.values()
        state, items = self._env_state, self.items
        added = {id(i) for i in diff.added}
        for item in candidates:
            if items.get(item.key) is not item:
                continue
            lights, fog = assign(self._world_bounds(item), state, lambda item=item: self._ancestors(item))
            if lights != item.lights or fog != item.fog:
                item.lights, item.fog = lights, fog
                if id(item) not in added:
                    diff.relit.append(item)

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
