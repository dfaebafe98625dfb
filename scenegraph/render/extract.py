"""The compile seam: a live universe turned into plain draw data, kept up to date by diffs.

:class:`SceneExtractor` walks the live branch graphs of one VirtualUniverse and
keeps one :class:`~scenegraph.render_data.DrawItem` per drawn Shape3D
instance (world matrix, visibility, geometries, resolved appearance).  It
watches the graph through the core's change observers and, at each
:meth:`SceneExtractor.sync`, returns a :class:`~scenegraph.render_data.FrameDiff`
describing only what changed:

- a TransformGroup's new transform re-walks only its subtree (``moved``);
- a Switch flip re-walks only its subtree (``visibility``);
- a BranchGroup attached or detached while live adds or removes only its
  instances (``added`` / ``removed``), processed when it happens;
- a geometry's data, a Shape3D's geometry list or appearance, or any component
  of an appearance - down to a texture's ImageComponents and the components of
  its texture unit states - restyles only the instances using it (``restyled``).

Lights, fogs, backgrounds and bounding leaves are collected too, with their
world matrices (:mod:`scenegraph._environment`): :attr:`SceneExtractor.environment`
holds them as plain data and each DrawItem names the lights and the fog acting
on it (``lights``, ``fog``).  A change to any of them (or a move, a Switch
flip above one, an attach or detach) sets ``diff.environment`` and re-checks
every instance; otherwise only the instances that were added, moved or
restyled are re-checked.  Instances whose lights or fog changed are in
``relit``.

Pure Python + numpy: a backend (``scenegraph.backend``) turns the diffs into
pyrender calls.
"""

from __future__ import annotations

import numpy as np

from ._environment import ENV_LEAVES, EnvState, active_background, assign, snapshot
from ..components.appearance import Appearance, ColoringAttributes, PolygonAttributes, TransparencyAttributes
from ..nodes.group import Group
from ..nodes.leaf import Link, Shape3D
from ..core.scene_graph_object import NodeComponent, add_observer, remove_observer
from ..components.geometry import Geometry
from ..nodes.switch import Switch
from ..nodes.transform_group import TransformGroup
from ..nodes.node import _local_bounds
from ..components.texture import TexCoordGeneration, Texture, TextureAttributes
from .data import (
    DrawItem, FrameDiff, MaterialData, ResolvedAppearance, TexGenData, TextureData, TextureUnitData,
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
    """
    if appearance is None:
        return ResolvedAppearance()
    kw = {}
    material = appearance._material
    if material is not None and material._lighting_enable:
        kw["material"] = MaterialData(
            tuple(material._ambient_color), tuple(material._emissive_color), tuple(material._diffuse_color),
            tuple(material._specular_color), float(material._shininess), int(material._color_target),
        )
    coloring = appearance._coloring_attributes
    if coloring is not None:
        kw["color"] = tuple(float(c) for c in coloring._color)
        kw["flat"] = coloring._shade_model == ColoringAttributes.SHADE_FLAT
    rendering = appearance._rendering_attributes
    if rendering is not None:
        kw["visible"] = bool(rendering._visible)
        kw["use_vertex_colors"] = not rendering._ignore_vertex_colors
        kw["depth_test"] = bool(rendering._depth_buffer_enable)
        kw["depth_write"] = bool(rendering._depth_buffer_write_enable)
        kw["depth_function"] = int(rendering._depth_test_function)
        kw["alpha_function"] = int(rendering._alpha_test_function)
        kw["alpha_value"] = float(rendering._alpha_test_value)
    polygon = appearance._polygon_attributes
    if polygon is not None:
        kw["cull"] = int(polygon._cull_face)
        kw["polygon_mode"] = int(polygon._polygon_mode)
        kw["offset"] = float(polygon._polygon_offset)
        kw["offset_factor"] = float(polygon._polygon_offset_factor)
        flip = bool(polygon._back_face_normal_flip)
        kw["two_sided"] = flip and polygon._cull_face != PolygonAttributes.CULL_BACK
    transparency = appearance._transparency_attributes
    if transparency is not None and transparency._transparency_mode in _BLENDED_MODES:
        kw["transparency"] = float(transparency._transparency)
        kw["blended"] = True
        kw["src_blend"] = int(transparency._src_blend_function)
        kw["dst_blend"] = int(transparency._dst_blend_function)
    elif transparency is not None and transparency._transparency_mode == TransparencyAttributes.SCREEN_DOOR:
        kw["screen_door"] = float(transparency._transparency)
    pbr = getattr(appearance, "_pbr_material", None)  # set by model loaders (glTF): pyrender's own PBR
    if pbr is not None:
        kw["pbr_material"] = pbr
    if appearance._line_attributes is not None:
        kw["line_width"] = float(appearance._line_attributes._line_width)
    if appearance._point_attributes is not None:
        kw["point_size"] = float(appearance._point_attributes._point_size)
    texture = resolve_texture(appearance)
    if texture is not None:
        kw["texture"] = texture
    return ResolvedAppearance(**kw)


_MULTI_LEVEL_MIN = (Texture.NICEST, Texture.MULTI_LEVEL_POINT, Texture.MULTI_LEVEL_LINEAR)
_NO_SUCH_FILTER = (  # SGIS sharpen/detail/filter4: not in Mesa; Java3D then falls back to BASE_LEVEL_LINEAR
    Texture.LINEAR_SHARPEN, Texture.LINEAR_SHARPEN_RGB, Texture.LINEAR_SHARPEN_ALPHA, Texture.FILTER4,
    6, 7, 8,  # Texture2D.LINEAR_DETAIL, LINEAR_DETAIL_RGB, LINEAR_DETAIL_ALPHA
)


def _texture_data(texture) -> TextureData:
    """The upload identity and GL sampler state of a complete Texture2D (``TextureRetained``'s rules)."""
    min_filter, mag_filter = texture._min_filter, texture._mag_filter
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
    generate = texture._mip_map_mode == Texture.BASE_LEVEL and texture._min_filter in _MULTI_LEVEL_MIN
    if texture._mip_map_mode == Texture.BASE_LEVEL:
        base, top = 0, (texture._max_mipmap_levels if generate else 0)
        uploaded = (0,)
    else:
        base, top = texture._base_level, texture._maximum_level
        uploaded = tuple(range(base, top + 1))
    images = tuple(texture._images[i] for i in uploaded)
    clamp = Texture.CLAMP in (texture._boundary_mode_s, texture._boundary_mode_t)
    anisotropy = 1.0
    if texture._anisotropic_filter_mode != Texture.ANISOTROPIC_NONE:
        anisotropy = float(texture._anisotropic_filter_degree)
    return TextureData(
        texture_id=id(texture),
        levels=tuple((i, id(img), img._revision) for i, img in zip(uploaded, images)),
        format=int(texture._format),
        width=int(texture._width),
        height=int(texture._height),
        boundary_width=int(texture._boundary_width),
        wrap_s=int(texture._boundary_mode_s),
        wrap_t=int(texture._boundary_mode_t),
        min_filter=int(min_filter),
        mag_filter=int(mag_filter),
        border_color=tuple(texture._boundary_color) if clamp else (0.0, 0.0, 0.0, 0.0),
        base_level=int(base),
        max_level=int(top),
        min_lod=float(texture._minimum_lod),
        max_lod=float(texture._maximum_lod),
        generate_mipmaps=generate,
        anisotropy=anisotropy,
        source=texture,
        images=images,
    )


_TEXGEN_COUNT = {
    TexCoordGeneration.TEXTURE_COORDINATE_2: 2,
    TexCoordGeneration.TEXTURE_COORDINATE_3: 3,
    TexCoordGeneration.TEXTURE_COORDINATE_4: 4,
}
_ZERO_PLANE = (0.0, 0.0, 0.0, 0.0)


def _texgen_data(texgen) -> TexGenData | None:
    """An enabled TexCoordGeneration as ``JoglPipeline.updateTexCoordGeneration`` programs GL."""
    if texgen is None or not texgen._enable:
        return None
    count = _TEXGEN_COUNT[texgen._format]
    planes = (
        tuple(texgen._plane_s),
        tuple(texgen._plane_t),
        tuple(texgen._plane_r) if count >= 3 else _ZERO_PLANE,
        tuple(texgen._plane_q) if count == 4 else _ZERO_PLANE,
    )
    if texgen._gen_mode == TexCoordGeneration.SPHERE_MAP:
        planes = (_ZERO_PLANE,) * 4  # Java3D passes no planes for SPHERE_MAP
    return TexGenData(int(texgen._gen_mode), count, planes)


def resolve_texture(appearance: Appearance | None) -> TextureUnitData | None:
    """Texture unit 0 of an Appearance as Java3D's fixed-function pipeline applies it, or None.

    The unit is the Appearance's ``texture`` / ``texture_attributes`` /
    ``tex_coord_generation`` slots, or its texture unit state 0 when it has a
    texture unit state array (units beyond 0 are not drawn).  None when there
    is no texture, or it is disabled or incomplete (``Texture._is_complete``:
    Java3D then disables texture mapping).  Without TextureAttributes the mode
    is REPLACE with an identity texture transform and a (0, 0, 0, 0) blend
    colour (``JoglPipeline.resetTextureAttributes``).
    """
    if appearance is None:
        return None
    units = appearance._texture_unit_state
    if units is not None:
        unit = units[0] if units else None
        if unit is None:
            return None
        texture, attributes, texgen = unit._texture, unit._texture_attributes, unit._tex_coord_generation
    else:
        texture = appearance._texture
        attributes, texgen = appearance._texture_attributes, appearance._tex_coord_generation
    if texture is None or not texture._is_complete():
        return None
    kw = {}
    if attributes is not None:
        kw["mode"] = int(attributes._texture_mode)
        kw["blend_color"] = tuple(attributes._texture_blend_color)
        m = np.asarray(attributes._texture_transform._m, np.float64)
        if not np.array_equal(m, _IDENTITY):
            kw["transform"] = tuple(float(v) for v in m.reshape(-1))
        if attributes._texture_mode == TextureAttributes.COMBINE:
            kw["combine"] = (
                int(attributes._combine_rgb_mode), int(attributes._combine_alpha_mode),
                tuple(attributes._combine_rgb_source), tuple(attributes._combine_alpha_source),
                tuple(attributes._combine_rgb_function), tuple(attributes._combine_alpha_function),
                int(attributes._combine_rgb_scale), int(attributes._combine_alpha_scale),
            )
    gen = _texgen_data(texgen)
    if gen is not None:
        kw["texgen"] = gen
    return TextureUnitData(_texture_data(texture), **kw)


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
        stack.extend(component._live_refs())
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
        add_observer(self._on_change)

    @property
    def environment(self):
        """The current :class:`~scenegraph.render_data.Environment` (lights, fogs, backgrounds)."""
        return self._env_state.environment

    def close(self) -> None:
        """Stop watching the graph."""
        remove_observer(self._on_change)

    # -- observing ----------------------------------------------------------
    def _ours(self, obj) -> bool:
        if hasattr(obj, "_universe"):  # a Locale
            return obj._universe is self._universe
        return id(obj) in self._places

    def _on_change(self, kind: str, obj, other) -> None:
        if not self._built:
            return
        if kind == "changed":
            if isinstance(obj, (TransformGroup, Switch, Shape3D)) and id(obj) in self._places:
                self._dirty_nodes[id(obj)] = obj
            elif isinstance(obj, ENV_LEAVES):
                if id(obj) in self._places:
                    self._env_dirty = True
            elif isinstance(obj, (NodeComponent, Geometry)):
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
                if obj._shared is not None:
                    self._walk(obj._shared, path + (id(obj),), world, visible, self._diff)

    def _child_places(self, parent, child):
        """Where a child of ``parent`` sits: (link path, world, visible) per instance of parent."""
        if hasattr(parent, "_universe"):  # attached to a Locale
            return [((), _IDENTITY, True)]
        places = []
        for path, (_node, world, visible) in self._places.get(id(parent), {}).items():
            if isinstance(parent, TransformGroup):
                world = world @ parent._transform._m
            if isinstance(parent, Switch):
                visible = visible and child in parent._selected()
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
                if node._shared is not None:
                    stack.append((node._shared, path + (id(node),), world, visible))
            elif isinstance(node, Group):
                child_world = world @ node._transform._m if isinstance(node, TransformGroup) else world
                selected = node._selected() if isinstance(node, Switch) else None
                for child in reversed(node._children):  # popped in scene order
                    if child is not None:
                        shown = visible and (selected is None or any(child is s for s in selected))
                        stack.append((child, path, child_world, shown))

    def _place_shape(self, shape: Shape3D, path: tuple, world, visible: bool, diff: FrameDiff) -> None:
        key = path + (id(shape),)
        item = self.items.get(key)
        if item is None:
            item = DrawItem(key, shape, world, visible, [], resolve_appearance(shape._appearance))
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
        shape = item.shape
        geometries = [g for g in shape._geometries if g is not None]
        appearance = resolve_appearance(shape._appearance)
        revisions = [(id(g), g._revision) for g in geometries]
        changed = (
            revisions != getattr(item, "_revisions", None)
            or appearance != item.appearance
        )
        item.geometries, item.appearance, item._revisions = geometries, appearance, revisions
        for uid in self._item_uses.pop(item.key, ()):
            users = self._users.get(uid)
            if users is not None:
                users.discard(item.key)
                if not users:
                    del self._users[uid]
        uses = [id(c) for c in (*geometries, *_components(shape._appearance))]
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
                if node._shared is not None:
                    stack.append((node._shared, path + (id(node),)))
            elif isinstance(node, Group):
                stack.extend((c, path) for c in node._children if c is not None)

    # -- syncing ----------------------------------------------------------------
    def sync(self) -> FrameDiff:
        """Bring the draw data up to date; return what changed since the last sync.

        The first call walks every live branch graph and returns every instance
        as ``added``.
        """
        if not self._built:
            self._built = True
            for locale in self._universe._locales:
                for branch in locale._branches:
                    self._walk(branch, (), _IDENTITY, True, self._diff)
        diff = self._diff
        dirty_nodes, self._dirty_nodes = self._dirty_nodes, {}
        for node in dirty_nodes.values():
            for path, (_n, world, visible) in list(self._places.get(id(node), {}).items()):
                if isinstance(node, Shape3D):
                    item = self.items.get(path + (id(node),))
                    if item is not None:
                        self._touched[id(item)] = item
                        if self._restyle(item):
                            diff.restyled.append(item)
                self._walk(node, path, world, visible, diff)
        dirty_components, self._dirty_components = self._dirty_components, {}
        restyled = {id(i) for i in diff.restyled}
        for component in dirty_components.values():
            for key in list(self._users.get(id(component), ())):
                item = self.items.get(key)
                if item is not None and id(item) not in restyled and self._restyle(item):
                    restyled.add(id(item))
                    diff.restyled.append(item)
        self._refresh_environment(diff)
        self._diff = FrameDiff()
        return self._publish(diff)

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
        stamp = (shape._revision, tuple(getattr(item, "_revisions", ())))
        cached = getattr(item, "_world_bounds", None)
        if cached is not None and cached[0] is item.world and cached[1] == stamp:
            return cached[2]
        local = _local_bounds(shape)
        bounds = None
        if local is not None:
            bounds = local.clone()
            bounds.transform(item.world)
        item._world_bounds = (item.world, stamp, bounds)
        return bounds

    def _ancestors(self, item: DrawItem) -> set:
        """Ids of every Group above an instance, following the Links on its path (scope tests)."""
        ids: set = set()
        node, links = item.shape, list(item.key[:-1])
        while True:
            parent = node._parent_node()
            while parent is not None:
                ids.add(id(parent))
                node, parent = parent, parent._parent_node()
            if not links:
                return ids
            places = self._places.get(links.pop())
            if not places:
                return ids
            node = next(iter(places.values()))[0]

    def _publish(self, diff: FrameDiff) -> FrameDiff:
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
            _unique(diff.moved, skip, items),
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
