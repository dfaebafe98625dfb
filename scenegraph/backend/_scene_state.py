"""Per-compiler pyrender state: the Scene, its nodes, the mesh cache, and FrameDiff application.

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

One :class:`SceneState` mirrors one compiler's ``items``.  Each DrawItem
becomes one pyrender Node per non-empty geometry, all children of the world
root (a flat scene: pyrender's ``get_pose`` then costs one product per node).
A Node is in the Scene only while its instance is shown
(``item.visible and item.appearance.visible``); hidden instances keep their
Nodes and Meshes aside, so showing them again builds nothing.

Meshes are shared through :class:`MeshCache`, keyed by
``(id(geometry), geometry.revision, appearance)``; the GL textures of
textured appearances through :class:`._textures.TextureCache`, keyed by
their :class:`~scenegraph.render_data.TextureData` (one upload per texture
state, shared by every mesh drawn with it; ``stats["texture_uploads"]``).  pyrender's
``Mesh.is_visible`` is per Mesh, hence never used for per-instance visibility.

Each Node carries ``sg_item`` (its DrawItem: the lights and fog acting on it)
and ``sg_pose`` (its world matrix); the shown Nodes are kept in scene order
for the Java3D forward pass, which :meth:`SceneState.prepare` hands to the
renderer as ``scene.sg_frame`` together with the environment, the active
Background and the View's transparency settings.  When PBR primitives (glTF
materials) are shown, the environment's lights are mirrored into pyrender
light nodes for pyrender's own shader (:meth:`SceneState._mirror_lights`).
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from .._environment import active_background
from ..render_data import CameraData, DrawItem, FrameDiff
from .platform import choose_platform

choose_platform()  # before pyrender imports OpenGL

import pyrender  # noqa: E402

from ._forward import FrameInfo  # noqa: E402
from ._meshes import build_mesh  # noqa: E402
from ._textures import TextureCache  # noqa: E402
from .offscreen import STAT_NAMES  # noqa: E402

__all__ = ["MeshCache", "SceneState"]


class MeshCache:
    """Meshes by ``(id(geometry), revision, appearance)``, reference-counted by the Nodes using them.

    An entry nobody uses is kept as a spare (up to ``spare_limit``, oldest
    dropped first) so that switching back to a previous appearance or showing
    an instance again is free; a spare whose geometry revision is stale is
    evicted at once.  Entries hold the geometry, so its ``id`` cannot be
    reused while cached.
    """

    def __init__(self, count, spare_limit: int = 256, textures=None):
        self._count = count
        self.textures = textures if textures is not None else TextureCache(count)
        self._entries: dict = {}  # key -> [mesh, users, geometry]
        self._spare: OrderedDict = OrderedDict()
        self._by_geometry: dict = {}  # id(geometry) -> set of keys
        self.spare_limit = spare_limit

    def __len__(self) -> int:
        return len(self._entries)

    def acquire(self, geometry, appearance):
        """Return ``(key, mesh)`` for this geometry state and appearance, building the mesh if needed."""
        key = (id(geometry), geometry.revision, appearance)
        entry = self._entries.get(key)
        if entry is None:
            entry = self._entries[key] = [build_mesh(geometry, appearance, self.textures), 0, geometry]
            self._by_geometry.setdefault(key[0], set()).add(key)
            self._count("mesh_builds")
            self._evict_stale(geometry)
        elif entry[1] == 0:
            self._spare.pop(key, None)
        entry[1] += 1
        return key, entry[0]

    def release(self, key) -> None:
        """One user fewer for ``key``; unused entries become spares or, when stale, are evicted."""
        entry = self._entries[key]
        entry[1] -= 1
        if entry[1]:
            return
        if entry[2].revision != key[1]:
            self._evict(key)
            return
        self._spare[key] = None
        while len(self._spare) > self.spare_limit:
            self._evict(next(iter(self._spare)))

    def _evict_stale(self, geometry) -> None:
        for key in [k for k in self._by_geometry[id(geometry)] if k[1] != geometry.revision]:
            if self._entries[key][1] == 0:
                self._evict(key)

    def _evict(self, key) -> None:
        del self._entries[key]
        self._spare.pop(key, None)
        keys = self._by_geometry[key[0]]
        keys.discard(key)
        if not keys:
            del self._by_geometry[key[0]]
        self._count("mesh_evictions")


class _Instance:
    """The pyrender side of one DrawItem: ``parts`` = [(cache key, Node or None)], shown or not."""

    __slots__ = ("world", "shown", "parts")

    def __init__(self, world, shown, parts):
        self.world, self.shown, self.parts = world, shown, parts


def _shown(item: DrawItem) -> bool:
    return bool(item.visible and item.appearance.visible)


class SceneState:
    """One compiler's pyrender Scene and caches; ``stats`` counts the work done (see :data:`STAT_NAMES`).

    Parameters
    ----------
    totals : dict, optional
        A second counter dict (the renderer's process-wide ``stats``) bumped
        alongside ``stats``.
    """

    def __init__(self, totals: dict | None = None):
        self.scene = pyrender.Scene(bg_color=(0.0, 0.0, 0.0, 1.0), ambient_light=(0.0, 0.0, 0.0))
        self.stats = dict.fromkeys(STAT_NAMES, 0)
        self._totals = totals
        self.textures = TextureCache(self._count)
        self.meshes = MeshCache(self._count, textures=self.textures)
        self.instances: dict = {}
        self._camera_node = None
        self._camera_key = None
        self._drawn: dict = {}  # shown mesh Nodes, in scene order
        self._pbr_nodes = 0
        self._light_nodes: list = []
        self._mirrored = None

    def _count(self, name: str, n: int = 1) -> None:
        self.stats[name] += n
        if self._totals is not None:
            self._totals[name] += n

    # -- diff application -------------------------------------------------------------------------------
    def apply(self, diff: FrameDiff, items: dict) -> None:
        """Apply ``diff``; its entries are DrawItems or keys of ``items`` (``removed``: keys or items)."""

        def item(entry) -> DrawItem:
            return entry if isinstance(entry, DrawItem) else items[entry]

        for entry in diff.removed:
            self._remove(entry.key if isinstance(entry, DrawItem) else entry)
        for entry in diff.added:
            self._add(item(entry))
        for entry in diff.restyled:
            self._restyle(item(entry))
        for entry in diff.visibility:
            self._set_shown(item(entry))
        for entry in diff.moved:
            self._move(item(entry))

    def _add(self, item: DrawItem) -> None:
        if item.key in self.instances:
            self._remove(item.key)
        inst = _Instance(np.array(item.world, np.float64), False, [])
        self.instances[item.key] = inst
        inst.parts = self._acquire_parts(item, {})
        self._show(inst, _shown(item))
        self._tag(inst, item)

    @staticmethod
    def _tag(inst: _Instance, item: DrawItem) -> None:
        for _ckey, node in inst.parts:
            if node is not None:
                node.sg_item = item
                node.sg_pose = inst.world

    def _remove(self, key) -> None:
        inst = self.instances.pop(key, None)
        if inst is None:
            return
        self._show(inst, False)
        for ckey, _node in inst.parts:
            self.meshes.release(ckey)

    def _acquire_parts(self, item: DrawItem, reusable: dict) -> list:
        parts = []
        for geometry in item.geometries:
            key = (id(geometry), geometry.revision, item.appearance)
            if reusable.get(key):
                parts.append(reusable[key].pop())
                continue
            key, mesh = self.meshes.acquire(geometry, item.appearance)
            parts.append((key, None if mesh is None else pyrender.Node(mesh=mesh)))
        return parts

    def _restyle(self, item: DrawItem) -> None:
        inst = self.instances.get(item.key)
        if inst is None:
            self._add(item)
            return
        self._count("restyles")
        target = _shown(item)
        if inst.shown and not target:
            self._show(inst, False)
        reusable: dict = {}
        for part in inst.parts:
            reusable.setdefault(part[0], []).append(part)
        parts = self._acquire_parts(item, reusable)  # unchanged parts move over with their Node
        for leftovers in reusable.values():
            for ckey, node in leftovers:
                if inst.shown and node is not None:
                    self._remove_node(node)
                self.meshes.release(ckey)
        inst.parts = parts
        self._tag(inst, item)
        if not inst.shown:
            self._show(inst, target)
            return
        for _ckey, node in parts:
            if node is not None and not self.scene.has_node(node):
                self._add_node(node, inst.world)

    def _set_shown(self, item: DrawItem) -> None:
        inst = self.instances.get(item.key)
        if inst is not None and inst.shown != _shown(item):
            self._count("visibility_toggles")
            self._show(inst, _shown(item))

    def _move(self, item: DrawItem) -> None:
        inst = self.instances.get(item.key)
        if inst is None:
            return
        inst.world = np.array(item.world, np.float64)
        for _ckey, node in inst.parts:
            if node is not None:
                node.sg_pose = inst.world
                if inst.shown:
                    self.scene.set_pose(node, inst.world)
                    self._count("pose_updates")

    def _show(self, inst: _Instance, shown: bool) -> None:
        if shown == inst.shown:
            return
        for _ckey, node in inst.parts:
            if node is None:
                continue
            if shown:
                self._add_node(node, inst.world)
            else:
                self._remove_node(node)
        inst.shown = shown

    def _add_node(self, node, world) -> None:
        self.scene.add_node(node)
        self.scene.set_pose(node, world)
        node.sg_pose = world
        self._drawn[node] = None
        self._pbr_nodes += _is_pbr(node)
        self._count("nodes_added")

    def _remove_node(self, node) -> None:
        self.scene.remove_node(node)
        self._drawn.pop(node, None)
        self._pbr_nodes -= _is_pbr(node)
        self._count("nodes_removed")

    # -- the frame ---------------------------------------------------------------------------------------
    def prepare(self, camera: CameraData, environment=None) -> None:
        """Hand the renderer this frame's data (``scene.sg_frame``): nodes, lights, fog, background, View."""
        background = active_background(environment, camera)
        clear = background.color if background is not None else tuple(camera.background)
        image = None
        if background is not None and background.image is not None:
            image = (background.image, background.image_revision, background.scale_mode)
        self.scene.bg_color = (*(float(c) for c in clear), 1.0)
        self.scene.sg_frame = FrameInfo(
            list(self._drawn), environment, tuple(float(c) for c in clear), image,
            sort_transparent=camera.transparency_sort == 1,
            freeze_transparent=bool(camera.depth_freeze_transparent),
        )
        self._mirror_lights(environment if self._pbr_nodes else None)

    def _mirror_lights(self, environment) -> None:
        """pyrender light nodes for pyrender's PBR shader (all enabled lights: no bounds, no scope)."""
        revision = None if environment is None else environment.revision
        if revision == self._mirrored:
            return
        self._mirrored = revision
        for node in self._light_nodes:
            self.scene.remove_node(node)
        self._light_nodes = []
        ambient = np.zeros(3)
        for light in (environment.lights.values() if environment is not None else ()):
            if light.kind == "ambient":
                ambient += light.color
                continue
            pose = _light_pose(light)
            if light.kind == "directional":
                pl = pyrender.DirectionalLight(color=light.color, intensity=1.0)
            elif light.kind == "point":
                pl = pyrender.PointLight(color=light.color, intensity=1.0)
            else:
                outer = min(light.spread, np.pi / 2)
                pl = pyrender.SpotLight(color=light.color, intensity=1.0, innerConeAngle=0.0,
                                        outerConeAngle=outer)
            self._light_nodes.append(self.scene.add(pl, pose=pose))
        self.scene.ambient_light = np.minimum(ambient, 1.0)

    # -- camera -----------------------------------------------------------------------------------------
    def set_camera(self, camera: CameraData) -> None:
        """Point the scene's one camera Node at ``camera`` and set the clear colour."""
        if camera.projection == "parallel":
            key = ("parallel", camera.xmag, camera.ymag, camera.znear, camera.zfar)
        else:
            key = ("perspective", camera.yfov, camera.aspect, camera.znear, camera.zfar)
        if key != self._camera_key:
            if key[0] == "parallel":
                cam = pyrender.OrthographicCamera(camera.xmag, camera.ymag, camera.znear, camera.zfar)
            else:
                cam = pyrender.PerspectiveCamera(camera.yfov, camera.znear, camera.zfar, camera.aspect)
            if self._camera_node is not None:
                self.scene.remove_node(self._camera_node)
            self._camera_node = pyrender.Node(camera=cam)
            self.scene.add_node(self._camera_node)
            self.scene.main_camera_node = self._camera_node
            self._camera_key = key
        self.scene.set_pose(self._camera_node, np.array(camera.pose, np.float64))
        self.scene.bg_color = (*(float(c) for c in camera.background), 1.0)  # ints would read as bytes


def _is_pbr(node) -> int:
    return int(any(getattr(p, "sg_pbr", False) for p in node.mesh.primitives))


def _light_pose(light) -> np.ndarray:
    """A pose whose -Z is the light's direction and whose origin is its position."""
    pose = np.eye(4)
    pose[:3, 3] = light.position
    z = -np.asarray(light.direction, np.float64)
    z = z / (np.linalg.norm(z) or 1.0)
    x = np.cross([0.0, 1.0, 0.0], z)
    if np.linalg.norm(x) < 1e-6:
        x = np.cross([1.0, 0.0, 0.0], z)
    x /= np.linalg.norm(x)
    pose[:3, 0], pose[:3, 1], pose[:3, 2] = x, np.cross(z, x), z
    return pose
