"""Wakeup conditions: what a Behavior waits for (Java3D ``WakeupCondition`` and its subclasses).

A behavior arms one condition with ``wakeupOn(condition)``; the universe's
behavior scheduler (:mod:`scenegraph.behaviors.scheduler`) checks the armed
conditions once per frame and calls ``processStimulus`` with the criteria
that triggered.  A condition is a tree: criteria (the leaves) combined by
:class:`WakeupOr`, :class:`WakeupAnd`, :class:`WakeupAndOfOrs` and
:class:`WakeupOrOfAnds`.

How each criterion is decided (the frame, clock and region rules are in
``docs/behaviors.md``):

* checked each frame: :class:`WakeupOnElapsedFrames`, :class:`WakeupOnElapsedTime`,
  :class:`WakeupOnActivation`, :class:`WakeupOnDeactivation`,
  :class:`WakeupOnTransformChange`, the ViewPlatform and collision criteria
  (:mod:`scenegraph.behaviors.regions`);
* triggered when the event happens: :class:`WakeupOnBehaviorPost` (``Behavior.postId``)
  and :class:`~scenegraph.behaviors.awt.WakeupOnAWTEvent` (``VirtualUniverse.post_awt_event``).

As in Java3D a criterion instance belongs to one behavior at a time; arming
it again resets it (``hasTriggered()`` is false until it triggers again).
"""

from __future__ import annotations

from .._naming import JavaNames
from ..core.scene_graph_object import Enumeration, describe
from ..exceptions import IllegalArgumentException

__all__ = [
    "WakeupCondition",
    "WakeupCriterion",
    "WakeupOnElapsedFrames",
    "WakeupOnElapsedTime",
    "WakeupOnBehaviorPost",
    "WakeupOnActivation",
    "WakeupOnDeactivation",
    "WakeupOnTransformChange",
    "WakeupOr",
    "WakeupAnd",
    "WakeupAndOfOrs",
    "WakeupOrOfAnds",
]


class WakeupCondition(JavaNames):
    """Java3D ``WakeupCondition``: the abstract base of criteria and their combinations."""

    def __init__(self) -> None:
        if type(self) in (WakeupCondition, WakeupCriterion):
            raise TypeError(f"{type(self).__name__} is abstract: use a WakeupOn... criterion or WakeupOr/WakeupAnd")

    def all_elements(self) -> Enumeration:
        """Every criterion of this condition (an Enumeration of WakeupCriterion, in order)."""
        return Enumeration(self._leaves())

    def triggered_elements(self) -> Enumeration:
        """The criteria of this condition that have triggered (an Enumeration)."""
        return Enumeration(c for c in self._leaves() if c._triggered)

    # -- what the scheduler uses --------------------------------------------------------------
    def _leaves(self) -> list:
        raise NotImplementedError

    def _satisfied(self) -> bool:
        """Whether the condition holds, given which of its criteria have triggered."""
        raise NotImplementedError


class WakeupCriterion(WakeupCondition):
    """Java3D ``WakeupCriterion``: one event a behavior can wait for (abstract)."""

    _triggered = False

    def has_triggered(self) -> bool:
        """True when this criterion caused the current wakeup (valid inside processStimulus)."""
        return self._triggered

    def _leaves(self) -> list:
        return [self]

    def _satisfied(self) -> bool:
        return self._triggered

    # -- hooks of the scheduler (each criterion overrides what it needs) ---------------------
    def _arm(self, behavior, ctx) -> None:
        """Called by ``wakeupOn``: reset, and note what the criterion compares against later."""
        self._triggered = False
        self._behavior = behavior

    def _poll(self, behavior, ctx) -> None:
        """Called once per frame while armed: set ``_triggered`` if the event happened."""

    def _post(self, behavior, post_id: int) -> None:
        """``Behavior.postId`` was called on ``behavior`` with ``post_id``."""

    def _awt(self, event) -> None:
        """An AWT event was posted to the universe."""

    def _runs_inactive(self) -> bool:
        """Whether a trigger runs the behavior even outside the activation sphere (deactivation)."""
        return False


class WakeupOnElapsedFrames(WakeupCriterion):
    """Java3D ``WakeupOnElapsedFrames(frameCount[, passive])``.

    ``frameCount`` N (>= 0) triggers at the end of the N-th frame after the
    current one (0: at the end of the current frame): armed during frame F,
    the behavior runs again in frame F + N + 1; armed in ``initialize`` (between
    frames) it runs in the (N+1)-th frame from then.

    Differences from Java3D: frames happen only when something renders (or
    calls ``VirtualUniverse.process_behaviors``), so a non-passive criterion
    does not by itself make frames happen offscreen; passive and non-passive
    criteria trigger the same way.
    """

    def __init__(self, frame_count: int, passive: bool = False) -> None:
        super().__init__()
        if isinstance(frame_count, bool) or not isinstance(frame_count, int):
            raise TypeError(f"WakeupOnElapsedFrames: frameCount must be an int, got {frame_count!r}")
        if frame_count < 0:
            raise IllegalArgumentException("WakeupOnElapsedFrames(int) requires an argument >= 0")
        self._count = frame_count
        self._passive = bool(passive)
        self._due = None

    def get_elapsed_frame_count(self) -> int:
        return self._count

    def is_passive(self) -> bool:
        return self._passive

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._due = ctx.frame + self._count + 1

    def _poll(self, behavior, ctx) -> None:
        if self._due is not None and ctx.frame >= self._due:
            self._triggered = True


class WakeupOnElapsedTime(WakeupCriterion):
    """Java3D ``WakeupOnElapsedTime(milliseconds)``: triggers once ``ms`` have passed on the universe's clock.

    Armed at clock time T (the frame's time inside processStimulus, the clock's
    current time in ``initialize``), it triggers at the first frame whose time
    is >= T + ms.  Differences from Java3D: the time is read from the
    universe's clock (a ManualClock by default), not the wall clock.
    """

    def __init__(self, milliseconds) -> None:
        super().__init__()
        if isinstance(milliseconds, bool) or not isinstance(milliseconds, (int, float)):
            raise TypeError(f"WakeupOnElapsedTime: milliseconds must be a number, got {milliseconds!r}")
        if not milliseconds > 0:
            raise IllegalArgumentException("WakeupOnElapsedTime(int) requires an argument > 0L")
        self._ms = milliseconds
        self._due = None

    def get_elapsed_frame_time(self):
        """The wait, in milliseconds."""
        return self._ms

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._due = ctx.time + self._ms

    def _poll(self, behavior, ctx) -> None:
        if self._due is not None and ctx.time >= self._due:
            self._triggered = True


class WakeupOnBehaviorPost(WakeupCriterion):
    """Java3D ``WakeupOnBehaviorPost(behavior, postId)``: triggered by ``behavior.postId(postId)``.

    ``behavior`` None: a post from any behavior; ``postId`` 0: any id.  The
    post reaches the criteria armed at the moment of the post; the waiting
    behavior runs in the next frame.
    """

    def __init__(self, behavior, post_id: int) -> None:
        super().__init__()
        if behavior is not None and not hasattr(behavior, "post_id"):
            raise TypeError(f"WakeupOnBehaviorPost: behavior must be a Behavior or None, got {describe(behavior)}")
        if isinstance(post_id, bool) or not isinstance(post_id, int):
            raise TypeError(f"WakeupOnBehaviorPost: postId must be an int, got {post_id!r}")
        self._source = behavior
        self._id = post_id
        self._triggering_behavior = None
        self._triggering_id = 0

    def get_behavior(self):
        """The behavior whose posts are waited for (None: any)."""
        return self._source

    def get_post_id(self) -> int:
        return self._id

    def get_triggering_behavior(self):
        """The behavior whose post triggered this criterion."""
        return self._triggering_behavior

    def get_triggering_post_id(self) -> int:
        return self._triggering_id

    def _post(self, behavior, post_id: int) -> None:
        if (self._source is None or self._source is behavior) and (self._id == 0 or self._id == post_id):
            self._triggered = True
            self._triggering_behavior = behavior
            self._triggering_id = post_id


class WakeupOnActivation(WakeupCriterion):
    """Java3D ``WakeupOnActivation()``: the behavior's scheduling region starts to meet an activation sphere."""

    def __init__(self) -> None:
        super().__init__()

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._was = ctx.is_active(behavior)

    def _poll(self, behavior, ctx) -> None:
        now = ctx.is_active(behavior)
        if now and not self._was:
            self._triggered = True
        self._was = now


class WakeupOnDeactivation(WakeupCriterion):
    """Java3D ``WakeupOnDeactivation()``: the scheduling region stops meeting every activation sphere.

    The behavior is run although it is no longer active (it would never run otherwise).
    """

    def __init__(self) -> None:
        super().__init__()

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._was = ctx.is_active(behavior)

    def _poll(self, behavior, ctx) -> None:
        now = ctx.is_active(behavior)
        if self._was and not now:
            self._triggered = True
        self._was = now

    def _runs_inactive(self) -> bool:
        return self._triggered


class WakeupOnTransformChange(WakeupCriterion):
    """Java3D ``WakeupOnTransformChange(transformGroup)``: triggers when that group's transform is set.

    Every ``setTransform`` counts, even one with the same value, as in
    Java3D; it is seen at the next frame.
    """

    def __init__(self, node) -> None:
        super().__init__()
        if not hasattr(node, "set_transform") or not hasattr(node, "_transform_serial"):
            raise TypeError(f"WakeupOnTransformChange needs a TransformGroup, got {describe(node)}")
        self._tg = node
        self._seen = None

    def get_transform_group(self):
        return self._tg

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._seen = self._tg._transform_serial  # counts every setTransform, batched writes included

    def _poll(self, behavior, ctx) -> None:
        if self._tg._transform_serial != self._seen:
            self._triggered = True


class _Combination(WakeupCondition):
    """What WakeupOr / WakeupAnd / WakeupAndOfOrs / WakeupOrOfAnds share: a list of operands."""

    _operand_type: type = WakeupCriterion
    _operand_name = "WakeupCriterion"

    def __init__(self, conditions) -> None:
        super().__init__()
        name = type(self).__name__
        if conditions is None:
            raise IllegalArgumentException(f"{name}: the array of conditions is null")
        items = list(conditions)
        if not items:
            raise IllegalArgumentException(f"{name}: needs at least one {self._operand_name}")
        for i, item in enumerate(items):
            if not isinstance(item, self._operand_type):
                raise TypeError(f"{name}: element {i} must be a {self._operand_name}, got {describe(item)}")
        self._operands = tuple(items)

    def _leaves(self) -> list:
        return [leaf for op in self._operands for leaf in op._leaves()]


class WakeupOr(_Combination):
    """Java3D ``WakeupOr(WakeupCriterion[])``: wakes when any criterion triggers."""

    def _satisfied(self) -> bool:
        return any(op._satisfied() for op in self._operands)


class WakeupAnd(_Combination):
    """Java3D ``WakeupAnd(WakeupCriterion[])``: wakes when every criterion has triggered (since arming)."""

    def _satisfied(self) -> bool:
        return all(op._satisfied() for op in self._operands)


class WakeupAndOfOrs(_Combination):
    """Java3D ``WakeupAndOfOrs(WakeupOr[])``: wakes when each WakeupOr holds."""

    _operand_type = WakeupOr
    _operand_name = "WakeupOr"

    def _satisfied(self) -> bool:
        return all(op._satisfied() for op in self._operands)


class WakeupOrOfAnds(_Combination):
    """Java3D ``WakeupOrOfAnds(WakeupAnd[])``: wakes when any WakeupAnd holds."""

    _operand_type = WakeupAnd
    _operand_name = "WakeupAnd"

    def _satisfied(self) -> bool:
        return any(op._satisfied() for op in self._operands)
