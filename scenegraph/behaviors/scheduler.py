"""The behavior scheduler of a VirtualUniverse (Java3D ``BehaviorScheduler`` / ``BehaviorStructure``).

One frame (:meth:`BehaviorScheduler.process`, run by
``VirtualUniverse.process_behaviors`` and so before every Canvas3D frame):

1. read the universe clock once: the frame time;
2. count the frame (frame numbers start at 1);
3. check every armed condition of every live, enabled behavior (frames, time,
   activation, transform changes, regions, collisions; posts and AWT events
   were delivered when they happened);
4. collect the behaviors whose condition holds and that are active (their
   scheduling region meets an active ViewPlatform's activation sphere, and no
   switched-off Switch child is above them), then run them by scheduling
   interval 0..9 and, within an interval, in the order they went live;
   each gets its condition cleared and ``process_stimulus(criteria)`` called;
   a behavior that does not re-arm is not run again.

The set of behaviors to run is decided before the first one runs: what a
behavior does (a post, a transform change) wakes others at the next frame.

Steady Rotation- and PositionInterpolators (armed with their default criterion, doing
exactly what ``Interpolator.processStimulus`` does) run together with numpy
(:mod:`scenegraph.behaviors._batch`), at their place in the same order: the
batch is split around the other behaviors due in the frame, and anything that
changes a member, its Alpha or the graph hands the members back to the
one-by-one path until the batch is rebuilt at the next frame.
Exceptions are caught, reported with ``warnings.warn`` naming the behavior,
and leave it without a condition (Java3D prints them and clears it).

An *active* ViewPlatform is a live ViewPlatform of this universe attached to
a View that has at least one Canvas3D; its activation sphere is
BoundingSphere(0, activationRadius) moved by its local-to-vworld transform.
"""

from __future__ import annotations

import warnings
import weakref

from ..bounds._bounds import BoundingSphere
import numpy as np

from ..core.scene_graph_object import Enumeration, add_observer, describe
from ..nodes.leaf import ViewPlatform
from ..nodes.switch import Switch
from . import _alpha_math
from ._batch import BATCHED_TYPES, InterpolatorBatch, batchable
from .alpha import alpha_epoch
from .behavior import Behavior, behavior_epoch
from .clock import Clock
from .wakeup import WakeupCriterion

_LAST_KEY = np.iinfo(np.int64).max

__all__ = ["BehaviorScheduler", "BehaviorWarning"]


class BehaviorWarning(RuntimeWarning):
    """An exception raised by a behavior's initialize or processStimulus (caught by the scheduler)."""


class BehaviorScheduler:
    """The behaviors of one universe, and the frames that run them (see the module doc)."""

    def __init__(self, universe, clock: Clock) -> None:
        self._universe = weakref.ref(universe)
        self._clock = clock
        self._behaviors: list[Behavior] = []  # in the order they went live
        self._platforms: list[ViewPlatform] = []
        self.frame = 0
        self._frame_time: float | None = None
        self._frame_spheres: list | None = None  # the activation spheres, computed once per frame
        self._seq = 0  # the order behaviors went live in (Behavior._live_seq)
        self._batch: InterpolatorBatch | None = None
        self._loose: list[Behavior] = []  # the behaviors not in the batch, in the order they went live
        self._batch_dirty = True
        self._batch_stamp = None  # (alpha_epoch, behavior_epoch) the batch was built at
        self._refused: set = set()  # ids of BATCHED_TYPES behaviors the last build left out
        add_observer(self._graph_changed, kinds=("attached", "detached"))

    # -- clock and the context the criteria read --------------------------------------------
    def set_clock(self, clock: Clock) -> None:
        self._clock = clock
        self._batch_dirty = True
        for behavior in self._behaviors:
            hook = getattr(behavior, "_attach_clock", None)
            if hook is not None:
                hook(clock)

    @property
    def time(self) -> float:
        """The frame time during a frame, else the clock's current time (ms)."""
        return self._frame_time if self._frame_time is not None else self._clock.current_time_millis()

    def is_active(self, behavior: Behavior) -> bool:
        """Whether ``behavior``'s scheduling region meets an active ViewPlatform's activation sphere."""
        if not behavior._live_count or _switched_off(behavior):
            return False
        region = _world_region(behavior)
        if region is None:
            return False
        spheres = self._frame_spheres if self._frame_spheres is not None else self._activation_spheres()
        return any(region.intersect(sphere) for sphere in spheres)

    def active_platforms(self) -> list[ViewPlatform]:
        """The live ViewPlatforms of this universe with a View that has a Canvas3D, in the order they went live."""
        return [vp for vp in self._platforms if vp._live_count and any(v._canvases for v in vp._views)]

    def _activation_spheres(self) -> list:
        spheres = []
        for vp in self.active_platforms():
            sphere = BoundingSphere()
            sphere.set_radius(vp._activation_radius)
            sphere.transform(vp._local_to_vworld_matrix())
            spheres.append(sphere)
        return spheres

    def _primary_view(self):
        for vp in self._platforms:
            if vp._live_count and vp._views:
                return vp._views[0]
        return None

    def live_nodes(self):
        """Every node live in this universe (pre-order, children in order): what collision criteria test."""
        universe = self._universe()
        if universe is None:
            return
        for locale in universe._locales:
            stack = list(reversed(locale._branches))
            while stack:
                node = stack.pop()
                yield node
                stack.extend(c for c in reversed(list(node._graph_children())) if c is not None)

    # -- going live and leaving ----------------------------------------------------------------
    def _graph_changed(self, kind: str, obj, other) -> None:
        """Change observer: find behaviors and ViewPlatforms that went live in (or left) this universe."""
        if kind == "attached":
            if _universe_of(obj) is not self._universe():
                return
            self._batch_dirty = True
            for node in _subtree(obj):
                if isinstance(node, Behavior) and node._scheduler is None:
                    self._went_live(node)
                elif isinstance(node, ViewPlatform) and node not in self._platforms:
                    self._platforms.append(node)
        elif kind == "detached":
            self._batch_dirty = True
            gone = [b for b in self._behaviors if not b._live_count]
            for behavior in gone:
                self._behaviors.remove(behavior)
                behavior._scheduler = None
                behavior._condition = None
            self._platforms = [vp for vp in self._platforms if vp._live_count]

    def _went_live(self, behavior: Behavior) -> None:
        behavior._scheduler = self
        behavior._condition = None
        behavior._live_seq = self._seq
        self._seq += 1
        behavior._region_memory = {"entry": [], "exit": []}
        self._behaviors.append(behavior)
        hook = getattr(behavior, "_attach_clock", None)
        if hook is not None:
            hook(self._clock)
        self._call(behavior, "initialize", ())

    # -- arming and events ------------------------------------------------------------------
    def _arm(self, behavior: Behavior, condition) -> None:
        for leaf in condition._leaves():
            leaf._arm(behavior, self)
        if type(behavior) in BATCHED_TYPES and id(behavior) not in self._refused:
            self._batch_dirty = True  # a member re-armed differently, or an interpolator may join

    def _post(self, behavior: Behavior, post_id: int) -> None:
        for target in list(self._behaviors):
            condition = target._condition
            if condition is not None:
                for leaf in condition._leaves():
                    leaf._post(behavior, post_id)

    def post_awt_event(self, event) -> None:
        """Deliver an AWT-style event to every armed WakeupOnAWTEvent (see ``VirtualUniverse.post_awt_event``)."""
        if not callable(getattr(event, "get_id", None)):
            raise TypeError(f"post_awt_event takes an AWTEvent (with get_id()), got {event!r}")
        for target in list(self._behaviors):
            condition = target._condition
            if condition is not None:
                for leaf in condition._leaves():
                    leaf._awt(event)

    # -- the batch -----------------------------------------------------------------------------
    def _current_batch(self) -> InterpolatorBatch | None:
        """The batch for the coming frame: rebuilt when something it depends on changed."""
        stamp = (alpha_epoch(), behavior_epoch())
        if not self._batch_dirty and stamp == self._batch_stamp:
            return self._batch
        if self._batch is not None:
            self._batch.release(self)
            self._batch = None
        self._batch_dirty = False
        members = [b for b in self._behaviors if batchable(b, self)]
        batch = InterpolatorBatch(self, members) if members else None
        inside = {id(b) for b in batch.members} if batch is not None else set()
        self._loose = [b for b in self._behaviors if id(b) not in inside]
        self._refused = {id(b) for b in self._loose if type(b) in BATCHED_TYPES}
        self._batch = batch if inside else None
        if batch is not None and not inside:
            batch.release(self)
        self._batch_stamp = (alpha_epoch(), behavior_epoch())
        return self._batch

    def _batch_intact(self) -> bool:
        """Whether nothing the batch was built from changed since (a behavior run this frame may change it)."""
        return not self._batch_dirty and (alpha_epoch(), behavior_epoch()) == self._batch_stamp

    def _run_members(self, batch, start: int, limit: int, frame_state, ran: list) -> int:
        """Run the batch members from index ``start`` whose key is below ``limit``; return where it stopped."""
        end = int(np.searchsorted(batch.keys, limit, side="left"))
        if end <= start:
            return start
        values, finished, active = frame_state
        lanes = np.arange(start, end)[active[start:end]]
        if not self._batch_intact():  # changed by a behavior run this frame: one by one from here
            for i in lanes.tolist():
                self._run_member_alone(batch, i, ran)
            return end
        done = batch.run(lanes, values, finished, ran)
        if done is None:  # a non-finite angle: Transform3D's general path, one by one, in order
            for i in lanes.tolist():
                self._run_member_alone(batch, i, ran)
            return end
        for member in done:
            criterion = member._passive_wakeup_criterion
            criterion._arm(member, self)
            member._condition = criterion
            self._batch_dirty = True
        return end

    def _run_member_alone(self, batch, i: int, ran: list) -> None:
        """One member through ``processStimulus``, as if it were not batched."""
        member = batch.members[i]
        condition = member._condition
        if member._scheduler is not self or condition is None:
            return  # removed, or its condition changed, by a behavior that ran before it (as in process)
        member._prev_alpha_value = float(batch.prev[i])
        condition._triggered = True
        member._condition = None
        self._call(member, "process_stimulus", (Enumeration(condition.triggered_elements()),))
        batch.prev[i] = member._prev_alpha_value
        ran.append(member)
        self._batch_dirty = True

    # -- one frame -----------------------------------------------------------------------------
    def process(self) -> list[Behavior]:
        """Run one frame of behaviors (module doc); returns the behaviors run, in order."""
        self._frame_time = self._clock.current_time_millis()
        self._frame_spheres = self._activation_spheres()
        batch = self._current_batch()
        self.frame += 1
        try:
            due = []
            is_active = self.is_active
            for behavior in self._loose:
                condition = behavior._condition
                if condition is None or not behavior._enable or not behavior._live_count:
                    continue
                if isinstance(condition, WakeupCriterion):  # one criterion (most behaviors): no tree walk
                    condition._poll(behavior, self)
                    if condition._satisfied() and (condition._runs_inactive() or is_active(behavior)):
                        due.append((behavior._interval, behavior._live_seq, behavior))
                    continue
                leaves = condition._leaves()
                for leaf in leaves:
                    leaf._poll(behavior, self)
                if condition._satisfied() and (
                    any(leaf._runs_inactive() for leaf in leaves) or is_active(behavior)
                ):
                    due.append((behavior._interval, behavior._live_seq, behavior))
            due.sort(key=_interval_then_order)
            ran = []
            start, frame_state = 0, None
            if batch is not None:
                now = self._frame_time
                if type(now) is not int:
                    now = _alpha_math.java_time(now, "the universe clock's time")
                frame_state = (batch.alphas.values(now), batch.alphas.finished(now),
                               batch.active(self, self._frame_spheres))
            for interval, seq, behavior in due:
                if batch is not None:
                    start = self._run_members(batch, start, (interval << 40) | seq, frame_state, ran)
                if behavior._scheduler is not self or behavior._condition is None:
                    continue  # removed, or its condition changed, by a behavior that ran before it
                condition = behavior._condition
                criteria = condition.triggered_elements()
                if not isinstance(criteria, Enumeration):
                    criteria = Enumeration(criteria)
                behavior._condition = None
                self._call(behavior, "process_stimulus", (criteria,))
                ran.append(behavior)
            if batch is not None:
                self._run_members(batch, start, _LAST_KEY, frame_state, ran)
            return ran
        finally:
            self._frame_time = None
            self._frame_spheres = None

    def _call(self, behavior: Behavior, method: str, args: tuple) -> None:
        behavior._in_callback = True
        try:
            getattr(behavior, method)(*args)
        except Exception as exc:  # noqa: BLE001 - a behavior must never break the frame (Java3D catches all)
            behavior._condition = None
            java = "processStimulus" if method == "process_stimulus" else method
            warnings.warn(
                f"{describe(behavior)}.{java} raised {type(exc).__name__}: {exc}; "
                "the behavior is disarmed (it runs again only if re-armed)",
                BehaviorWarning,
                stacklevel=2,
            )
        finally:
            behavior._in_callback = False


def _interval_then_order(item) -> tuple:
    return item[0], item[1]


def _subtree(root):
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(c for c in reversed(list(node._graph_children())) if c is not None)


def _universe_of(node):
    top = node
    parent = getattr(top, "_parent_node", lambda: None)()
    while parent is not None:
        top = parent
        parent = top._parent_node()
    locale = getattr(top, "_locale", None)
    return getattr(locale, "_universe", None)


def _switched_off(node) -> bool:
    """Whether a Switch above ``node`` does not select the child on the way to it."""
    child, parent = node, node._parent_node()
    while parent is not None:
        if isinstance(parent, Switch) and not any(c is child for c in parent._selected()):
            return True
        child, parent = parent, parent._parent_node()
    return False


def _world_region(behavior: Behavior):
    """The scheduling region in world coordinates: the BoundingLeaf's if set, else the bounds; or None."""
    leaf = behavior._scheduling_leaf
    if leaf is not None:
        if leaf._region is None or not leaf._live_count:
            return None
        region = leaf._region.clone()
        region.transform(leaf._local_to_vworld_matrix())
        return region
    if behavior._scheduling_bounds is None:
        return None
    region = behavior._scheduling_bounds.clone()
    region.transform(behavior._local_to_vworld_matrix())
    return region
