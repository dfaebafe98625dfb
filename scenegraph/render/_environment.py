"""Lights, fogs and backgrounds of a compiled universe: which act on what (pure Python + numpy).

Used by :class:`scenegraph.render.extract.SceneExtractor`; reads the leaves only through their
``render_data()`` / ``render_region()`` (the render contract, see :mod:`.extract`).
The compiler collects every
instance of a Light, Fog, Background or BoundingLeaf with its world matrix and
whether a Switch above turns it off; :func:`snapshot` turns those records into
an :class:`~scenegraph.render.data.Environment` (plain data for a backend) plus
the world regions the per-shape tests need; :func:`assign` then picks, for one
draw item, the lights and the fog that act on it; :func:`active_background`
picks the Background a camera sees.  The rules are Java3D's
(Java3D's ``RenderingEnvironmentStructure`` and ``EnvironmentSet``):

* a light acts on a shape when it is enabled, not switched off, its
  influencing region (its BoundingLeaf's region if it has one, else its
  bounds; in world coordinates) intersects the shape's world bounds, and -
  if its scope list is not empty - one of its scope Groups is above the shape;
  a null region acts on nothing;
* a fog: the same without an enable flag; of several, the one whose region
  is closest to the shape's bounds (``closestIntersection``);
* a background: its application region must intersect the ViewPlatform's
  activation sphere; of several, the closest; none -> no background (black);
* an AlternateAppearance: as a fog, for the shapes that allow it (``setAppearanceOverrideEnable``):
  :func:`alternate_for` picks the one whose appearance replaces theirs;
* a ModelClip: as a fog, among those with at least one plane enabled (Java3D ``processModelClips``:
  ``enableFlag``); :func:`model_clip_for` picks the one whose planes clip a shape.
"""

from __future__ import annotations

import math

import numpy as np

from ..bounds._bounds import BoundingSphere
from ..nodes.alternate_appearance import AlternateAppearance
from ..nodes.background import Background
from ..nodes.bounding_leaf import BoundingLeaf
from ..nodes.clip import Clip
from ..nodes.fog import ExponentialFog, Fog
from ..nodes.light import AmbientLight, DirectionalLight, Light, SpotLight
from ..nodes.model_clip import ModelClip
from ._background_geometry import background_geometry
from .data import BackgroundData, ClipData, Environment, FogData, LightData, ModelClipData

__all__ = ["ENV_LEAVES", "EnvState", "snapshot", "assign", "alternate_for", "model_clip_for",
           "active_background", "active_clip"]

#: The leaf classes the compiler collects as environment (not drawn themselves).
ENV_LEAVES = (Light, Fog, Background, BoundingLeaf, AlternateAppearance, Clip, ModelClip)

#: Java3D's default ViewPlatform activation radius (used when a camera carries none).
DEFAULT_ACTIVATION_RADIUS = 62.0


def distance_scale(m: np.ndarray) -> float:
    """Largest column length of the upper 3x3 (``Transform3D.getDistanceScale``)."""
    return float(np.sqrt((np.asarray(m)[:3, :3] ** 2).sum(axis=0)).max())


def _unit(v) -> tuple[float, float, float]:
    v = np.asarray(v, np.float64)
    n = float(np.linalg.norm(v))
    return tuple(float(c) for c in (v / n if n > 0.0 else v))


def _world_region(data: dict, world, records) -> object:
    """A leaf's region in world coordinates: its BoundingLeaf's (first instance), else its own bounds.

    ``data`` is the leaf's ``render_data()``.
    """
    leaf = data["bounding_leaf"]
    if leaf is not None:
        place = next((r for r in records.values() if r[0] is leaf), None)
        leaf_region = leaf.render_region()
        if place is None or leaf_region is None:
            return None
        region, matrix = leaf_region.clone(), place[1]
    elif data["region"] is not None:
        region, matrix = data["region"].clone(), world
    else:
        return None
    region.transform(matrix)
    return region


class EnvState:
    """What :func:`assign` needs besides the items: regions and scopes of the acting lights and fogs."""

    def __init__(self) -> None:
        self.environment = Environment()
        self.lights: list = []  # (key, world region, scope ids)
        self.fogs: list = []
        self.alternates: list = []  # (key, world region, scope ids, appearance)
        self.model_clips: list = []  # (key, world region, scope ids) of the ModelClips that can clip
        self.components: set = set()  # ids of node components whose change changes the environment
        self.background_nodes: set = set()  # ids of the nodes of background geometry branches (likewise)
        self.scoped = False

    @property
    def empty(self) -> bool:
        return not (self.lights or self.fogs)

    def same_reach(self, other: "EnvState") -> bool:
        """True when the same lights and fogs reach the same regions and scopes (the sets stay valid)."""
        return self.lights == other.lights and self.fogs == other.fogs and self.alternates == other.alternates


def _light_data(key, light, data: dict, world) -> LightData:
    """A light's LightData in world coordinates (``data``: its ``render_data()``)."""
    color = tuple(data["color"])
    if isinstance(light, AmbientLight):
        return LightData(key, "ambient", color)
    if isinstance(light, DirectionalLight):
        return LightData(key, "directional", color, direction=_unit(world[:3, :3] @ data["direction"]))
    position = tuple(float(c) for c in (world @ np.array([*data["position"], 1.0]))[:3])
    s = distance_scale(world)
    c, lin, quad = data["attenuation"]
    attenuation = (c, lin / s, quad / (s * s)) if s > 0.0 else (c, lin, quad)
    if isinstance(light, SpotLight):
        return LightData(
            key,
            "spot",
            color,
            position,
            _unit(world[:3, :3] @ data["direction"]),
            attenuation,
            data["spread_angle"],
            data["concentration"],
        )
    return LightData(key, "point", color, position, attenuation=attenuation)


def _fog_data(key, fog, data: dict, world) -> FogData:
    """A fog's FogData in world units (``data``: its ``render_data()``)."""
    s = distance_scale(world) or 1.0
    if isinstance(fog, ExponentialFog):
        return FogData(key, "exponential", tuple(data["color"]), density=data["density"] / s)
    return FogData(
        key, "linear", tuple(data["color"]), front=data["front_distance"] * s, back=data["back_distance"] * s
    )


def _model_clip_data(key, data: dict, world) -> ModelClipData:
    """A ModelClip's planes in world coordinates (``data``: its ``render_data()``): a plane ``p`` of the
    local coordinates becomes ``inverse(world).T @ p`` (so ``p . local point`` = ``that . world point``)."""
    world = np.asarray(world, np.float64)
    try:
        inverse = np.linalg.inv(world)
    except np.linalg.LinAlgError:  # a singular local-to-vworld (a zero scale): GL's inverse is undefined
        inverse = np.linalg.pinv(world)
    planes = np.asarray(data["planes"], np.float64) @ inverse  # row i: p_i^T world^-1
    return ModelClipData(key, tuple(tuple(float(c) for c in row) for row in planes), tuple(data["enables"]))


def snapshot(records: dict, revision: int, appearances=None) -> EnvState:
    """Build the environment from ``records``: {key: (node, world, shown)} of every environment leaf.

    ``appearances``: ``(resolve_appearance, components)`` of :mod:`.extract`, for Background geometry
    (None: Background geometry is left out)."""
    state = EnvState()
    env = state.environment
    env.revision = revision
    for key, (node, world, shown) in records.items():
        if isinstance(node, BoundingLeaf) or not shown:
            continue
        data = node.render_data()
        if isinstance(node, Light) and not data["enable"]:
            continue
        region = _world_region(data, world, records)
        if isinstance(node, Background):
            image = data["image"]
            if image is not None:
                state.components.add(id(image))
            if region is not None:
                revision = image.revision if image is not None else 0
                geometry = _background_geometry(state, key, data.get("geometry"), appearances)
                env.backgrounds.append(
                    BackgroundData(key, tuple(data["color"]), region, image, revision, data["scale_mode"],
                                   *geometry)
                )
            continue
        if isinstance(node, Clip):  # an active Clip replaces the View's back clip distance
            if region is not None:
                back = data["back_distance"] * distance_scale(world)
                env.clips.append(ClipData(key, back, region))
            continue
        if region is None:
            continue
        scopes = frozenset(id(g) for g in data["scopes"])
        if isinstance(node, ModelClip):  # no plane enabled: not a candidate (Java3D's enableFlag)
            if any(data["enables"]):
                env.model_clips[key] = _model_clip_data(key, data, world)
                state.model_clips.append((key, region, scopes))
            continue
        if isinstance(node, AlternateAppearance):
            appearance = data["appearance"]
            if appearance is not None:
                state.components.add(id(appearance))
            state.alternates.append((key, region, scopes, appearance))
            continue
        state.scoped = state.scoped or bool(scopes)
        if isinstance(node, Light):
            env.lights[key] = _light_data(key, node, data, world)
            state.lights.append((key, region, scopes))
        else:
            env.fogs[key] = _fog_data(key, node, data, world)
            state.fogs.append((key, region, scopes))
    return state


def _background_geometry(state: EnvState, key: tuple, branch, appearances) -> tuple:
    """``(items, lights, fogs)`` of a Background's geometry branch (none: empty); its nodes and
    components are recorded in ``state`` (their changes change the environment)."""
    if branch is None or appearances is None:
        return (), {}, {}
    items, lights, fogs, ids = background_geometry(branch, key, _light_data, _fog_data, *appearances)
    state.background_nodes.update(ids)
    state.components.update(ids)
    return items, lights, fogs


def assign(bounds, state: EnvState, ancestors) -> tuple[tuple, object]:
    """``(light keys, fog key or None)`` acting on a shape with world ``bounds``.

    ``ancestors()`` returns the ids of every Group above the shape (called only
    when some light or fog has a scope).
    """
    if state.empty or bounds is None or bounds.is_empty():
        return (), None
    above = ancestors() if state.scoped else None

    def acts(region, scopes) -> bool:
        return bounds.intersect(region) and (not scopes or not scopes.isdisjoint(above))

    lights = tuple(key for key, region, scopes in state.lights if acts(region, scopes))
    fogs = [(key, region) for key, region, scopes in state.fogs if acts(region, scopes)]
    if len(fogs) <= 1:
        return lights, fogs[0][0] if fogs else None
    closest = bounds.closest_intersection([region for _key, region in fogs])
    return lights, next((key for key, region in fogs if region is closest), fogs[0][0])


def _closest_reaching(candidates: list, bounds, ancestors):
    """Of ``candidates`` (``(key, world region, scope ids, ...)``), the one that reaches a shape with world
    ``bounds`` (its region intersects them; its scope, when not empty, is above the shape:
    ``ancestors()``, called only then), the closest region if several (``closestIntersection``), or None."""
    if not candidates or bounds is None or bounds.is_empty():
        return None
    above = None
    reaching = []
    for entry in candidates:
        _key, region, scopes = entry[:3]
        if not bounds.intersect(region):
            continue
        if scopes:
            above = ancestors() if above is None else above
            if scopes.isdisjoint(above):
                continue
        reaching.append(entry)
    if len(reaching) > 1:
        closest = bounds.closest_intersection([entry[1] for entry in reaching])
        reaching = [entry for entry in reaching if entry[1] is closest] or reaching
    return reaching[0] if reaching else None


def alternate_for(bounds, state: EnvState, ancestors):
    """``(key, appearance)`` of the AlternateAppearance replacing the appearance of a shape (that allows
    it) with world ``bounds``, or None: Java3D's rule (module doc), the closest region winning."""
    entry = _closest_reaching(state.alternates, bounds, ancestors)
    return None if entry is None else (entry[0], entry[3])


def model_clip_for(bounds, state: EnvState, ancestors):
    """The key of the ModelClip clipping a shape with world ``bounds`` (in ``state.environment.model_clips``),
    or None: Java3D's ``getInfluencingModelClip`` (module doc), the closest region winning."""
    entry = _closest_reaching(state.model_clips, bounds, ancestors)
    return None if entry is None else entry[0]


def active_background(environment: Environment | None, camera) -> BackgroundData | None:
    """The Background ``camera`` sees (Java3D ``getApplicationBackground``), or None (clear to black)."""
    if environment is None or not environment.backgrounds:
        return None
    return _closest_active(environment.backgrounds, camera)


def active_clip(environment: Environment | None, camera) -> ClipData | None:
    """The Clip ``camera`` sees (chosen as the Background is: its application region meets the
    activation sphere, the closest wins), or None (the View's back clip applies)."""
    if environment is None or not environment.clips:
        return None
    return _closest_active(environment.clips, camera)


def _closest_active(candidates: list, camera):
    """Of ``candidates`` (with a world ``region``), the one whose region meets the camera's activation
    sphere, the closest if several (``closestIntersection``), or None."""
    activation = getattr(camera, "activation", None)
    if activation is None:
        x, y, z = (float(c) for c in np.asarray(camera.pose)[:3, 3])
        activation = (x, y, z, DEFAULT_ACTIVATION_RADIUS)
    sphere = BoundingSphere((activation[0], activation[1], activation[2]), activation[3])
    hits = [b for b in candidates if b.region.intersect(sphere)]
    if len(hits) <= 1:
        return hits[0] if hits else None
    closest = sphere.closest_intersection([b.region for b in hits])
    return next((b for b in hits if b.region is closest), hits[0])


def activation_sphere(vp_world: np.ndarray, radius: float) -> tuple[float, float, float, float]:
    """A ViewPlatform's activation sphere in world coordinates (centre, radius scaled by its transform)."""
    x, y, z = (float(c) for c in np.asarray(vp_world)[:3, 3])
    r = float(radius) * distance_scale(vp_world)
    return (x, y, z, r if math.isfinite(r) else float(radius))
