"""Per-compiler pyrender state: the Scene, its nodes, the mesh cache, and FrameDiff application.

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

One :class:`SceneState` mirrors one compiler's ``items``.  Each DrawItem
becomes one pyrender Node per non-empty geometry, all children of the world
root (a flat scene: pyrender's ``get_pose`` then costs one product per node).
A Node is in the Scene only while its instance is shown
(``item.visible and item.appearance.visible``); hidden instances keep their
Nodes and Meshes aside, so showing them again builds nothing.

Meshes are shared through :class:`MeshCache`, keyed by
``(id(geometry), geometry.revision, appearance)`` (geometry held weakly,
unused meshes kept as spares up to a count and a byte bound); the GL textures of
textured appearances through :class:`._textures.TextureCache`, keyed by
their :class:`~scenegraph.render.data.TextureData` (one upload per texture
state, shared by every mesh drawn with it; ``stats["texture_uploads"]``).  pyrender's
``Mesh.is_visible`` is per Mesh, hence never used for per-instance visibility.

pyrender's objects get no attributes of ours: each drawn part is a :class:`._forward.Draw`
record (the pyrender Node, its :class:`._meshes.PrimitiveStyle`, its DrawItem), and an instance
is an :class:`_Instance` record of its parts.  The world matrix of an instance is its DrawItem's
``world`` and nothing else: no copy is kept, and the pyrender Nodes keep the identity pose (the
forward pass draws with ``item.world``).  The shown parts are kept in scene order for the Java3D
forward pass, which :meth:`SceneState.prepare` returns as a :class:`._forward.FrameInfo` together
with the environment, the active Background and the View's transparency settings.  When PBR
primitives (glTF materials) are shown, the environment's lights are mirrored into pyrender light
nodes for pyrender's own shader (:meth:`SceneState._mirror_lights`).
"""

from __future__ import annotations

import weakref
from collections import OrderedDict, deque

import numpy as np

from ..render.data import BackgroundData, CameraData, DrawItem, FrameDiff
from ._process import STAT_NAMES
from .platform import choose_platform

choose_platform()  # before pyrender imports OpenGL

import pyrender  # noqa: E402

from ._forward import Draw, FrameInfo  # noqa: E402
from ._meshes import build_mesh  # noqa: E402
from ._textures import TextureCache  # noqa: E402

__all__ = ["MeshCache", "SceneState"]


#: Default bound on the bytes of spare meshes (their vertex and index arrays) kept by one scene: 64 MiB.
DEFAULT_MAX_SPARE_BYTES = 64 * 2**20
#: Default bound on their number.
DEFAULT_SPARE_LIMIT = 256

_ARRAYS = ("positions", "normals", "tangents", "texcoord_0", "texcoord_1", "color_0", "joints_0", "weights_0",
           "indices", "poses")


def mesh_bytes(built) -> int:
    """The bytes of a built mesh's vertex, index and instance arrays (0 for None)."""
    if built is None:
        return 0
    total = 0
    for prim in built.mesh.primitives:
        for name in _ARRAYS:
            array = getattr(prim, name, None)
            if array is not None:
                total += np.asarray(array).nbytes
    return total


class _Entry:
    """One cached :class:`._meshes.BuiltMesh` (or None): ``users`` Nodes use it; ``nbytes``: its bytes."""

    __slots__ = ("built", "users", "nbytes")

    def __init__(self, built) -> None:
        self.built, self.users, self.nbytes = built, 0, mesh_bytes(built)


class MeshCache:
    """Meshes by ``(id(geometry), revision, appearance)``, reference-counted by the Nodes using them.

    An entry nobody uses is kept as a spare so that switching back to a
    previous appearance or showing an instance again is free.  Spares are
    bounded by number (``spare_limit``, default 256) and by the bytes of their
    vertex and index arrays (``max_spare_bytes``, default
    :data:`DEFAULT_MAX_SPARE_BYTES` = 64 MiB; None: no byte bound); past
    either bound the oldest spares are evicted first.  A spare whose geometry
    revision is stale is evicted at once.

    The geometry is held weakly: the DrawItems using an entry keep its
    geometry alive, and once a geometry is gone (its branch detached and
    dropped) its spares are evicted, so the cache never keeps geometry
    alive.  An entry is only handed out for the very geometry object it was
    built from (checked through the weak reference), so a new geometry that
    reuses a dead one's ``id`` never gets its meshes.

    Evicted meshes are dropped from the cache at once; their GL buffers are
    deleted by the renderer at the next frame (a mesh that left the scene is
    deleted from the context by pyrender's ``Renderer._update_context``).

    """

    def __init__(self, count, spare_limit: int = DEFAULT_SPARE_LIMIT, textures=None,
                 max_spare_bytes: int | None = DEFAULT_MAX_SPARE_BYTES):
        self._count = count
        self.textures = textures if textures is not None else TextureCache(count)
        self._entries: dict = {}  # key -> _Entry
        self._spare: OrderedDict = OrderedDict()
        self._by_geometry: dict = {}  # id(geometry) -> [weakref to the geometry, set of keys]
        self._dead: deque = deque()  # ids of collected geometries (appended by weakref callbacks, any thread)
        self._spare_bytes = 0
        self._spare_limit, self._max_spare_bytes = DEFAULT_SPARE_LIMIT, None
        self.spare_limit = spare_limit
        self.max_spare_bytes = max_spare_bytes

    @property
    def spare_limit(self) -> int:
        """The most spares kept (int >= 0)."""
        return self._spare_limit

    @spare_limit.setter
    def spare_limit(self, value) -> None:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
            raise ValueError(f"MeshCache.spare_limit must be an int >= 0, got {value!r}")
        self._spare_limit = int(value)
        self._trim()

    @property
    def max_spare_bytes(self) -> int | None:
        """The most bytes of vertex and index arrays kept in spares (int >= 0), or None for no bound."""
        return self._max_spare_bytes

    @max_spare_bytes.setter
    def max_spare_bytes(self, value) -> None:
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, np.integer))
                                  or value < 0):
            raise ValueError(f"MeshCache.max_spare_bytes must be an int >= 0 or None, got {value!r}")
        self._max_spare_bytes = None if value is None else int(value)
        self._trim()

    def __len__(self) -> int:
        self._reap()
        return len(self._entries)

    @property
    def spares(self) -> int:
        """How many unused meshes are kept now."""
        self._reap()
        return len(self._spare)

    @property
    def spare_bytes(self) -> int:
        """Bytes of the vertex and index arrays of the spares now (never above ``max_spare_bytes``)."""
        self._reap()
        return self._spare_bytes

    @property
    def nbytes(self) -> int:
        """Bytes of the vertex and index arrays of every cached mesh, used or spare."""
        self._reap()
        return sum(entry.nbytes for entry in self._entries.values())

    def acquire(self, geometry, appearance):
        """``(key, BuiltMesh or None)`` for this geometry state and appearance, built if needed."""
        self._reap()
        gid = id(geometry)
        record = self._by_geometry.get(gid)
        if record is not None and record[0]() is not geometry:  # a dead geometry's id, reused
            self._purge(gid)
            record = None
        key = (gid, geometry.revision, appearance)
        entry = self._entries.get(key)
        if entry is None:
            entry = _Entry(build_mesh(geometry, appearance, self.textures))
            if record is None:
                ref = weakref.ref(geometry, _on_collected(self._dead, gid))
                record = self._by_geometry[gid] = [ref, set()]
            self._entries[key] = entry
            record[1].add(key)
            self._count("mesh_builds")
            self._evict_stale(geometry)
        elif entry.users == 0:
            self._spare.pop(key, None)
            self._spare_bytes -= entry.nbytes
        entry.users += 1
        return key, entry.built

    def release(self, key) -> None:
        """One user fewer for ``key``; unused, it becomes a spare, or is evicted when stale or orphaned."""
        entry = self._entries[key]
        entry.users -= 1
        if entry.users:
            return
        record = self._by_geometry.get(key[0])
        geometry = record[0]() if record is not None else None
        if geometry is None or geometry.revision != key[1]:
            self._evict(key)
            return
        self._spare[key] = None
        self._spare_bytes += entry.nbytes
        self._trim()
        self._reap()

    def _trim(self) -> None:
        limit = self._max_spare_bytes
        while self._spare and (len(self._spare) > self._spare_limit
                               or (limit is not None and self._spare_bytes > limit)):
            self._evict(next(iter(self._spare)))

    def collect(self) -> None:
        """Evict now the spares of geometries that were garbage collected (done by every other call too)."""
        self._reap()

    def _reap(self) -> None:
        """Evict the spares of geometries that were garbage collected (queued by their weakref callbacks)."""
        while self._dead:
            gid = self._dead.popleft()
            record = self._by_geometry.get(gid)
            if record is not None and record[0]() is None:
                self._purge(gid)

    def _purge(self, gid) -> None:
        """Drop every unused entry of the dead geometry ``gid``; entries still in use go at their release."""
        record = self._by_geometry.pop(gid)
        for key in list(record[1]):
            if self._entries[key].users == 0:
                self._evict(key, record)
        if record[1]:  # still in use: keep them findable until released (they are evicted then)
            self._by_geometry[gid] = record

    def _evict_stale(self, geometry) -> None:
        for key in [k for k in self._by_geometry[id(geometry)][1] if k[1] != geometry.revision]:
            if self._entries[key].users == 0:
                self._evict(key)

    def _evict(self, key, record=None) -> None:
        entry = self._entries.pop(key)
        if self._spare.pop(key, _NOT_SPARE) is not _NOT_SPARE:
            self._spare_bytes -= entry.nbytes
        record = record if record is not None else self._by_geometry[key[0]]
        record[1].discard(key)
        if not record[1] and self._by_geometry.get(key[0]) is record:
            del self._by_geometry[key[0]]
        self._count("mesh_evictions")


_NOT_SPARE = object()


def _on_collected(dead: deque, gid: int):
    """The weakref callback for geometry ``gid``: queue it for :meth:`MeshCache._reap` (no other work)."""
    return lambda _ref: dead.append(gid)


class _Instance:
    """The pyrender side of one DrawItem: ``parts`` = [(cache key, :class:`._forward.Draw` or None)].

    ``shown``: whether its Nodes are in the Scene.  Its world matrix is ``draw.item.world`` (the
    DrawItem's, the one source of truth).
    """

    __slots__ = ("shown", "_parts", "drawn", "item")

    def __init__(self, shown, parts):
        self.shown, self.parts, self.item = shown, parts, None

    @property
    def parts(self) -> list:
        return self._parts

    @parts.setter
    def parts(self, parts: list) -> None:
        self._parts = parts
        self.drawn = sum(draw is not None for _ckey, draw in parts)  # what a pose update counts


def _shown(item: DrawItem) -> bool:
    return bool(item.visible and item.appearance.visible)


class _Scene(pyrender.Scene):
    """pyrender's Scene whose ``meshes`` set is kept between node additions and removals.

    pyrender's renderer asks for ``scene.meshes`` every frame (``Renderer._update_context``), and the
    property builds the set from every mesh node: 6,000 nodes cost milliseconds a frame.  The nodes
    this backend adds keep their mesh, so the set only changes when a node comes or goes.
    """

    def __init__(self, *args, **kwargs) -> None:
        self._meshes = None  # set before pyrender's __init__ adds any node
        super().__init__(*args, **kwargs)

    @property
    def meshes(self):
        """set of :class:`pyrender.Mesh`: the meshes in the scene (the same set until a node is added
        or removed; do not modify it)."""
        if self._meshes is None:
            self._meshes = {node.mesh for node in self.mesh_nodes}
        return self._meshes

    def add_node(self, node, parent_node=None):
        self._meshes = None
        return super().add_node(node, parent_node)

    def remove_node(self, node):
        self._meshes = None
        return super().remove_node(node)

    def clear(self):
        self._meshes = None
        return super().clear()


class SceneState:
    """One compiler's pyrender Scene and caches; ``stats`` counts the work done (see :data:`STAT_NAMES`).

    Parameters
    ----------
    totals : dict, optional
        A second counter dict (the renderer's process-wide ``stats``) bumped
        alongside ``stats``.
    """

    def __init__(self, totals: dict | None = None):
        self.scene = _Scene(bg_color=(0.0, 0.0, 0.0, 1.0), ambient_light=(0.0, 0.0, 0.0))
        self.stats = dict.fromkeys(STAT_NAMES, 0)
        self._totals = totals
        self.textures = TextureCache(self._count)
        self.meshes = MeshCache(self._count, textures=self.textures)
        self.instances: dict = {}
        self._camera_node = None
        self._camera_key = None
        self._drawn: dict = {}  # shown Draw records, in scene order
        self._rasters: dict = {}  # key -> _Instance of the DrawItems holding Rasters (DrawItem.rasters)
        self._background = (None, [])  # (BackgroundData whose geometry is built, [(mesh key, Draw)])
        self._pbr_nodes = 0
        self._light_nodes: list = []
        self._mirrored = None
        self._layout = 0  # bumped by every apply that adds, removes, restyles or shows/hides instances
        self._generation = 0  # bumped by every apply of a diff that changes anything
        self._partition = 0  # bumped by every apply that changes more than world matrices
        self._frame_cache: dict = {}  # the draw loop's per-generation work (FrameInfo.cache)
        self._move_memo = None  # (moved sequence, _layout, pose updates) of the last tuple moved

    def _count(self, name: str, n: int = 1) -> None:
        self.stats[name] += n
        if self._totals is not None:
            self._totals[name] += n

    # -- diff application -------------------------------------------------------------------------------
    def apply(self, diff: FrameDiff, items: dict) -> None:
        """Apply ``diff``; its entries are DrawItems or keys of ``items`` (``removed``: keys or items)."""

        def item(entry) -> DrawItem:
            return entry if isinstance(entry, DrawItem) else items[entry]

        self.meshes.collect()  # spares of collected geometry go at the next frame even if nothing changed
        if not diff.is_empty():
            self._generation += 1  # what the draw loop's frame cache depends on
        if diff.removed or diff.added or diff.restyled or diff.visibility or diff.relit or diff.environment:
            self._partition += 1  # what the draw loop's merged static meshes depend on
        if diff.removed or diff.added or diff.restyled or diff.visibility:
            self._layout += 1  # what a remembered pose-update count depends on
        for entry in diff.removed:
            self._remove(entry.key if isinstance(entry, DrawItem) else entry)
        for entry in diff.added:
            self._add(item(entry))
        for entry in diff.restyled:
            self._restyle(item(entry))
        for entry in diff.visibility:
            self._set_shown(item(entry))
        if diff.moved:
            self._move_all([item(entry) for entry in diff.moved]
                           if not isinstance(diff.moved[0], DrawItem) else diff.moved)

    def _add(self, item: DrawItem) -> None:
        if item.key in self.instances:
            self._remove(item.key)
        inst = _Instance(False, [])
        self.instances[item.key] = inst
        inst.parts = self._acquire_parts(item, {})
        inst.item = item
        self._track_rasters(inst)
        self._show(inst, _shown(item))

    @staticmethod
    def _tag(inst: _Instance, item: DrawItem) -> None:
        """Point every part at ``item`` (the restyled DrawItem may be a new object for the same key)."""
        for _ckey, draw in inst.parts:
            if draw is not None:
                draw.item = item
        inst.item = item

    def _track_rasters(self, inst: _Instance) -> None:
        """Keep ``inst`` among the instances whose Rasters the forward pass draws (or drop it)."""
        if inst.item.rasters:
            self._rasters[inst.item.key] = inst
        else:
            self._rasters.pop(inst.item.key, None)

    def _remove(self, key) -> None:
        inst = self.instances.pop(key, None)
        self._rasters.pop(key, None)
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
            key, built = self.meshes.acquire(geometry, item.appearance)
            draw = None if built is None else Draw(pyrender.Node(mesh=built.mesh), built.style, item)
            parts.append((key, draw))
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
            for ckey, draw in leftovers:
                if inst.shown and draw is not None:
                    self._remove_node(draw)
                self.meshes.release(ckey)
        inst.parts = parts
        self._tag(inst, item)
        self._track_rasters(inst)
        if not inst.shown:
            self._show(inst, target)
            return
        for _ckey, draw in parts:
            if draw is not None and not self.scene.has_node(draw.node):
                self._add_node(draw)

    def _set_shown(self, item: DrawItem) -> None:
        inst = self.instances.get(item.key)
        if inst is not None and inst.shown != _shown(item):
            self._count("visibility_toggles")
            self._show(inst, _shown(item))

    def _move_all(self, items) -> None:
        """Moved items: the pose is ``item.world``, read at the draw; only the count and the tags change.

        The same sequence object moved again (a pose plan's items, frame after frame) with no instance
        added, removed, restyled or shown/hidden since costs nothing per item: its count is remembered.
        """
        memo = self._move_memo
        if memo is not None and memo[0] is items and memo[1] == self._layout:
            if memo[2]:
                self._count("pose_updates", memo[2])
            return
        instances, updates = self.instances, 0
        for item in items:
            inst = instances.get(item.key)
            if inst is None:
                continue
            if inst.item is not item:
                self._tag(inst, item)
            if inst.shown:
                updates += inst.drawn
        if updates:
            self._count("pose_updates", updates)
        self._move_memo = (items, self._layout, updates) if isinstance(items, tuple) else None

    def _show(self, inst: _Instance, shown: bool) -> None:
        if shown == inst.shown:
            return
        for _ckey, draw in inst.parts:
            if draw is None:
                continue
            if shown:
                self._add_node(draw)
            else:
                self._remove_node(draw)
        inst.shown = shown

    def _add_node(self, draw: Draw) -> None:
        self.scene.add_node(draw.node)
        self._drawn[draw] = None
        self._pbr_nodes += draw.style.pbr
        self._count("nodes_added")

    def _remove_node(self, draw: Draw) -> None:
        self.scene.remove_node(draw.node)
        self._drawn.pop(draw, None)
        self._pbr_nodes -= draw.style.pbr
        self._count("nodes_removed")

    # -- the frame ---------------------------------------------------------------------------------------
    def prepare(self, camera: CameraData, environment=None,
                background: BackgroundData | None = None) -> FrameInfo:
        """This frame's data for the renderer: the shown parts, lights, fog, ``background`` (the active
        Background, or None: the camera's clear colour) and the View's transparency settings."""
        clear = background.color if background is not None else tuple(camera.background)
        image = None
        if background is not None and background.image is not None:
            image = (background.image, background.image_revision, background.scale_mode)
        self.scene.bg_color = (*(float(c) for c in clear), 1.0)
        self._mirror_lights(environment if self._pbr_nodes else None)
        info = FrameInfo(
            list(self._drawn), environment, tuple(float(c) for c in clear), image,
            sort_transparent=camera.transparency_sort == 1,
            freeze_transparent=bool(camera.depth_freeze_transparent),
            generation=self._generation, cache=self._frame_cache, partition=self._partition,
            camera=camera,  # OrientedShape3D draws are turned towards its eye
        )
        info.background_draws = self._background_draws(background)  # drawn at infinity first
        info.rasters = [inst.item for inst in self._rasters.values() if inst.shown]  # drawn by ._rasters
        info.background_env = background
        return info

    def _background_draws(self, background: BackgroundData | None) -> list:
        """The Draw records of ``background``'s geometry (none: none), built once per BackgroundData: its
        nodes are in the pyrender Scene (uploaded with it) but not among the scene's drawn parts."""
        source, parts = self._background
        if source is background:
            return [draw for _key, draw in parts if draw is not None and _shown(draw.item)]
        for key, draw in parts:
            if draw is not None:
                self.scene.remove_node(draw.node)
            self.meshes.release(key)
        parts = []
        for item in (background.geometry if background is not None else ()):
            for geometry in item.geometries:
                key, built = self.meshes.acquire(geometry, item.appearance)
                draw = None if built is None else Draw(pyrender.Node(mesh=built.mesh), built.style, item)
                if draw is not None:
                    self.scene.add_node(draw.node)
                parts.append((key, draw))
        self._background = (background, parts)
        return [draw for _key, draw in parts if draw is not None and _shown(draw.item)]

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
        matrix = getattr(camera, "matrix", None)
        if matrix is not None:
            key = ("matrix", np.asarray(matrix, np.float64).tobytes(), camera.znear, camera.zfar)
        elif camera.projection == "parallel":
            key = ("parallel", camera.xmag, camera.ymag, camera.znear, camera.zfar)
        else:
            key = ("perspective", camera.yfov, camera.aspect, camera.znear, camera.zfar)
        if key != self._camera_key:
            if key[0] == "matrix":
                cam = _MatrixCamera(matrix, camera.znear, camera.zfar)
            elif key[0] == "parallel":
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


class _MatrixCamera(pyrender.camera.Camera):
    """A pyrender camera with a given projection matrix (an off-axis frustum: CameraData.matrix)."""

    def __init__(self, matrix, znear: float, zfar: float) -> None:
        super().__init__(znear=znear, zfar=zfar)
        self._matrix = np.array(matrix, dtype=np.float64)

    def get_projection_matrix(self, width=None, height=None) -> np.ndarray:
        return self._matrix.copy()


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
