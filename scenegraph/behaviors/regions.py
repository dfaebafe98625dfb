"""Region criteria: ViewPlatform entry/exit and collision entry/exit/movement (bounds-based).

* :class:`WakeupOnViewPlatformEntry` / :class:`WakeupOnViewPlatformExit`:
  whether the centre of an active ViewPlatform (its origin in world
  coordinates) lies in the region, given in the behavior's local
  coordinates; the rules of Java3D's ``BehaviorStructure`` for arming while
  a platform is inside are kept (see the classes);
* :class:`WakeupOnCollisionEntry` / :class:`WakeupOnCollisionExit` /
  :class:`WakeupOnCollisionMovement` compare, at each frame, with the state
  they saw last (first taken when armed) and trigger on a change: whether the armed object's world
  bounds meet the world bounds of a live, collidable Shape3D of the universe
  that is not part of the armed object.  Armed with a Node (Group, Shape3D
  or BoundingLeaf: its world bounds, or a BoundingLeaf's world region), a
  SceneGraphPath (its terminal node) or a Bounds (in the behavior's local
  coordinates).  Movement triggers while colliding when the armed object's
  world bounds changed since the last frame.

Differences from Java3D: collisions are always tested on bounds (the
USE_GEOMETRY speed hint is accepted and treated as USE_BOUNDS); entry
triggers on the change from "not colliding" to "colliding" after arming, so
an object already colliding when armed triggers entry only after leaving
and coming back.
"""

from __future__ import annotations

from ..bounds._bounds import Bounds
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException, IllegalStateException
from ..math.vecmath import Point3d
from ..nodes.bounding_leaf import BoundingLeaf
from ..nodes.group import Group
from ..nodes.leaf import Shape3D
from ..nodes.node import Node
from .wakeup import WakeupCriterion

__all__ = [
    "WakeupOnViewPlatformEntry",
    "WakeupOnViewPlatformExit",
    "WakeupOnCollisionEntry",
    "WakeupOnCollisionExit",
    "WakeupOnCollisionMovement",
]


def _check_in_stimulus(criterion, what: str) -> None:
    behavior = getattr(criterion, "_behavior", None)
    if behavior is None or not behavior._in_callback:
        raise IllegalStateException(
            f"{type(criterion).__name__}: Can only call {what} from within a Behavior's processStimulus method"
        )


class _ViewPlatformRegion(WakeupCriterion):
    _kind = "entry"

    def __init__(self, region: Bounds) -> None:
        super().__init__()
        if not isinstance(region, Bounds):
            raise TypeError(f"{type(self).__name__} takes a Bounds region, got {describe(region)}")
        self._region = region.clone()
        self._triggering = None

    def get_bounds(self) -> Bounds:
        return self._region.clone()

    def get_triggering_view_platform(self):
        """The ViewPlatform whose entry (exit) triggered this criterion (only inside processStimulus)."""
        _check_in_stimulus(self, "getTriggeringViewPlatform")
        return self._triggering

    def _platform_inside(self, behavior, ctx):
        """The first active ViewPlatform whose centre is in the region (moved to world coordinates), or None."""
        if not behavior._live_count:
            return None
        region = self._region.clone()
        region.transform(behavior._local_to_vworld_matrix())
        for vp in ctx.active_platforms():
            m = vp._local_to_vworld_matrix()
            if region.intersect(Point3d(float(m[0, 3]), float(m[1, 3]), float(m[2, 3]))):
                return vp
        return None

    def _memory(self, behavior, kind: str) -> tuple[list, int]:
        """The behavior's regions last seen with a platform inside (Java3D's boundsEntryList / boundsExitList)."""
        memory = behavior._region_memory[kind]
        return memory, next((i for i, r in enumerate(memory) if r.equals(self._region)), -1)


class WakeupOnViewPlatformEntry(_ViewPlatformRegion):
    """Java3D ``WakeupOnViewPlatformEntry(region)``: an active ViewPlatform's centre enters ``region``.

    As in Java3D (``BehaviorStructure.addVPEntryCondition``), arming it while a
    platform is already inside triggers at once, unless the same behavior had
    armed an equal region that already saw the platform inside (re-arming
    after an entry does not trigger again until the platform leaves and
    comes back).
    """

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        memory, index = self._memory(behavior, "entry")
        need_trigger = index < 0
        if index >= 0:
            del memory[index]
        vp = self._platform_inside(behavior, ctx)
        if vp is not None:
            memory.append(self._region.clone())
            if need_trigger:
                self._triggered, self._triggering = True, vp

    def _poll(self, behavior, ctx) -> None:
        memory, index = self._memory(behavior, "entry")
        vp = self._platform_inside(behavior, ctx)
        if index < 0 and vp is not None:
            memory.append(self._region.clone())
            self._triggered, self._triggering = True, vp
        elif index >= 0 and vp is None:
            del memory[index]


class WakeupOnViewPlatformExit(_ViewPlatformRegion):
    """Java3D ``WakeupOnViewPlatformExit(region)``: the ViewPlatform's centre leaves ``region``.

    As in Java3D (``BehaviorStructure.addVPExitCondition``), arming it when no
    platform is inside triggers at once if an equal entry region of the same
    behavior last saw a platform inside (it left meanwhile).
    """

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        memory, index = self._memory(behavior, "exit")
        need_trigger = index < 0
        if index >= 0:
            del memory[index]
        vp = self._platform_inside(behavior, ctx)
        if vp is not None:
            memory.append(self._region.clone())
            self._triggering = vp
        if need_trigger and vp is None and self._memory(behavior, "entry")[1] >= 0:
            self._triggered = True

    def _poll(self, behavior, ctx) -> None:
        memory, index = self._memory(behavior, "exit")
        vp = self._platform_inside(behavior, ctx)
        if index < 0 and vp is not None:
            memory.append(self._region.clone())
            self._triggering = vp
        elif index >= 0 and vp is None:
            del memory[index]
            self._triggered = True


class _Collision(WakeupCriterion):
    USE_GEOMETRY = 10
    USE_BOUNDS = 11

    def __init__(self, armed, speed_hint: int = USE_BOUNDS) -> None:
        super().__init__()
        name = type(self).__name__
        if hasattr(armed, "get_object") and hasattr(armed, "get_locale"):  # a SceneGraphPath
            armed = armed.get_object()
        if isinstance(armed, Node):
            if not isinstance(armed, (Group, Shape3D, BoundingLeaf)):
                raise IllegalArgumentException(
                    f"{name}({describe(armed)}): For collision, only Group, Shape3D, Morph, or BoundingLeaf "
                    "nodes are permitted."
                )
        elif isinstance(armed, Bounds):
            armed = armed.clone()
        else:
            raise TypeError(f"{name} takes a Node, a SceneGraphPath or a Bounds, got {describe(armed)}")
        if speed_hint not in (self.USE_GEOMETRY, self.USE_BOUNDS):
            raise IllegalArgumentException(f"{name}: Illegal value for speed hint ({speed_hint!r})")
        self._armed = armed
        self._speed_hint = speed_hint
        self._hit = None
        self._last_bounds = None
        self._triggering_node = None

    def get_armed_object(self):
        """The Node or Bounds this criterion was armed with (Java: getArmingNode / getArmingBounds)."""
        return self._armed

    def get_triggering_bounds(self):
        """The world bounds of the Shape3D that collided (only inside processStimulus)."""
        _check_in_stimulus(self, "getTriggeringBounds")
        node = self._triggering_node
        return _node_world_bounds(node) if node is not None else None

    def get_triggering_node(self):
        """Python extra: the Shape3D that collided (only inside processStimulus)."""
        _check_in_stimulus(self, "getTriggeringNode")
        return self._triggering_node

    def _world_bounds(self, behavior):
        armed = self._armed
        if isinstance(armed, Bounds):
            bounds = armed.clone()
            bounds.transform(behavior._local_to_vworld_matrix())
            return bounds
        if not armed._live_count:
            return None
        if isinstance(armed, BoundingLeaf):
            if armed._region is None:
                return None
            bounds = armed._region.clone()
            bounds.transform(armed._local_to_vworld_matrix())
            return bounds
        return _node_world_bounds(armed)

    def _collision(self, behavior, ctx):
        """(the Shape3D collided with or None, the armed object's world bounds)."""
        bounds = self._world_bounds(behavior)
        if bounds is None or bounds.is_empty():
            return None, bounds
        own = set()
        if isinstance(self._armed, Node):
            stack = [self._armed]
            while stack:
                node = stack.pop()
                own.add(id(node))
                stack.extend(c for c in node._graph_children() if c is not None)
        for node in ctx.live_nodes():
            if isinstance(node, Shape3D) and node._collidable and id(node) not in own:
                other = node.render_bounds()
                if other is None or other.is_empty():
                    continue
                if bounds.intersect(_node_world_bounds(node)):
                    return node, bounds
        return None, bounds

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._hit, self._last_bounds = self._collision(behavior, ctx) if behavior._live_count else (None, None)

    def _poll(self, behavior, ctx) -> None:
        hit, bounds = self._collision(behavior, ctx)
        if self._fires(self._hit, hit, self._last_bounds, bounds):
            self._triggered = True
            self._triggering_node = hit if hit is not None else self._hit
        self._hit, self._last_bounds = hit, bounds

    def _fires(self, was, now, old_bounds, new_bounds) -> bool:
        raise NotImplementedError


def _node_world_bounds(node):
    """A node's bounds in world coordinates (a TransformGroup's own transform included), or None."""
    bounds = node.render_bounds()
    if bounds is None:
        return None
    bounds = bounds.clone()
    matrix = node._local_to_vworld_matrix()
    own = getattr(node, "_transform", None)
    if own is not None:
        matrix = matrix @ own._m
    bounds.transform(matrix)
    return bounds


class WakeupOnCollisionEntry(_Collision):
    """Java3D ``WakeupOnCollisionEntry(armingNode | path | bounds[, speedHint])``: a collision begins."""

    def _fires(self, was, now, old_bounds, new_bounds) -> bool:
        return was is None and now is not None


class WakeupOnCollisionExit(_Collision):
    """Java3D ``WakeupOnCollisionExit``: the collision that was going on ends."""

    def _fires(self, was, now, old_bounds, new_bounds) -> bool:
        return was is not None and now is None


class WakeupOnCollisionMovement(_Collision):
    """Java3D ``WakeupOnCollisionMovement``: the armed object moves while colliding."""

    def _fires(self, was, now, old_bounds, new_bounds) -> bool:
        return (
            was is not None and now is not None and old_bounds is not None
            and not old_bounds.equals(new_bounds)
        )
