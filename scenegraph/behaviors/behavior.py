"""Behavior: the leaf node whose code the scheduler runs (Java3D ``javax.media.j3d.Behavior``).

A subclass defines ``initialize()`` (run once, when the behavior goes live)
and ``process_stimulus(criteria)`` (run when its armed wakeup condition
triggers), in either spelling (``processStimulus`` works too).  Both arm
the next wakeup with ``wakeup_on(condition)``.  The scheduler that runs them
belongs to the VirtualUniverse (:mod:`scenegraph.behaviors.scheduler`; the
rules and the order of execution are in ``docs/behaviors.md``).

Differences from Java3D
    A subclass that does not define ``initialize`` or ``process_stimulus``
    (abstract in Java) is refused when it is made (TypeError), not at
    compile time.  Exceptions from either method are caught, reported with
    ``warnings.warn`` naming the behavior, and the behavior is left without
    a wakeup condition (Java3D prints them and clears the condition).
"""

from __future__ import annotations

from ..bounds._bounds import Bounds
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException, IllegalStateException
from ..nodes.bounding_leaf import BoundingLeaf
from ..nodes.node import Leaf
from .wakeup import WakeupCondition

__all__ = ["Behavior"]

_NUM_SCHEDULING_INTERVALS = 10
_EPOCH = [0]


def behavior_epoch() -> int:
    """A count of changes to behaviors' scheduling state (enable, region, interval, interpolator settings).

    The scheduler's batched interpolators (:mod:`scenegraph.behaviors._batch`) are rebuilt when it moves.
    """
    return _EPOCH[0]


def _bump() -> None:
    _EPOCH[0] += 1


class Behavior(Leaf):
    """Java3D ``Behavior``: a leaf whose ``processStimulus`` runs when its wakeup condition triggers.

    Defaults: enabled, no scheduling bounds (so it never runs until bounds
    or a scheduling BoundingLeaf are set, as in Java3D), scheduling
    interval 5 of 0..9.  A Behavior cannot be under a SharedGroup
    (IllegalSharingException when the graph goes live).
    """

    _UNSHAREABLE = "Behavior: illegal node under SharedGroup Branch"

    def __init__(self) -> None:
        cls = type(self)
        if cls is Behavior:
            raise TypeError("Behavior is abstract: subclass it and define initialize() and processStimulus()")
        for name, java in (("initialize", "initialize"), ("process_stimulus", "processStimulus")):
            if getattr(cls, name) is getattr(Behavior, name):
                raise TypeError(
                    f"{cls.__name__} must define {java}() (abstract in Java3D's Behavior)"
                )
        super().__init__()
        self._enable = True
        self._scheduling_bounds: Bounds | None = None
        self._scheduling_leaf: BoundingLeaf | None = None
        self._interval = 5
        self._condition: WakeupCondition | None = None
        self._in_callback = False
        self._scheduler = None
        self._region_memory = {"entry": [], "exit": []}  # ViewPlatform entry/exit regions seen inside

    # -- what a subclass defines ---------------------------------------------------------------
    def initialize(self) -> None:
        """Run once when the behavior goes live; arms the first wakeup (``wakeup_on``)."""
        raise NotImplementedError(f"{type(self).__name__} must define initialize()")

    def process_stimulus(self, criteria) -> None:
        """Run when the armed condition triggers; ``criteria`` enumerates the triggered criteria.

        ``criteria`` is a Java ``Enumeration`` (``hasMoreElements`` /
        ``nextElement``, also iterable).  Re-arm with ``wakeup_on``, or the
        behavior is not run again.
        """
        raise NotImplementedError(f"{type(self).__name__} must define processStimulus(criteria)")

    # -- wakeup condition ----------------------------------------------------------------------
    def wakeup_on(self, condition: WakeupCondition) -> None:
        """Arm ``condition`` (only from ``initialize`` or ``process_stimulus``, as Java3D).

        Raises IllegalStateException outside those methods, and
        IllegalArgumentException for a null condition.
        """
        if not self._in_callback:
            raise IllegalStateException(
                f"{describe(self)}: wakeupOn must be called from initialize or processStimulus"
            )
        if condition is None:
            raise IllegalArgumentException(f"{describe(self)}: wakeupCondition criteria cannot be null")
        if not isinstance(condition, WakeupCondition):
            raise TypeError(f"{describe(self)}: wakeupOn takes a WakeupCondition, got {describe(condition)}")
        if self._scheduler is not None:
            self._scheduler._arm(self, condition)
        self._condition = condition

    def get_wakeup_condition(self) -> WakeupCondition | None:
        """The armed condition (None inside processStimulus until it re-arms, or when none is armed)."""
        return self._condition

    def post_id(self, post_id: int) -> None:
        """Trigger every armed WakeupOnBehaviorPost for this behavior (or any) and ``post_id`` (or 0).

        The waiting behaviors run at the next frame.  A behavior that is not live posts nothing.
        """
        if isinstance(post_id, bool) or not isinstance(post_id, int):
            raise TypeError(f"{describe(self)}: postId takes an int, got {post_id!r}")
        if self._scheduler is not None:
            self._scheduler._post(self, post_id)

    # -- enable, scheduling region, interval -------------------------------------------------
    def set_enable(self, state: bool) -> None:
        """Enable or disable scheduling (a disabled behavior keeps its condition but is never run)."""
        self._enable = bool(state)
        _bump()

    def get_enable(self) -> bool:
        return self._enable

    def set_scheduling_bounds(self, region: Bounds | None) -> None:
        """The region (in this node's coordinates) that must meet a ViewPlatform's activation sphere.

        A copy is kept; None means the behavior is never active (unless a scheduling BoundingLeaf is set).
        """
        if region is not None and not isinstance(region, Bounds):
            raise TypeError(f"{describe(self)}: setSchedulingBounds takes a Bounds or None, got {describe(region)}")
        self._scheduling_bounds = region.clone() if region is not None else None
        _bump()

    def get_scheduling_bounds(self) -> Bounds | None:
        """A copy of the scheduling bounds, or None."""
        return self._scheduling_bounds.clone() if self._scheduling_bounds is not None else None

    def set_scheduling_bounding_leaf(self, region: BoundingLeaf | None) -> None:
        """A BoundingLeaf whose region (in its own coordinates) overrides the scheduling bounds."""
        if region is not None and not isinstance(region, BoundingLeaf):
            raise TypeError(
                f"{describe(self)}: setSchedulingBoundingLeaf takes a BoundingLeaf or None, got {describe(region)}"
            )
        self._scheduling_leaf = region
        _bump()

    def get_scheduling_bounding_leaf(self) -> BoundingLeaf | None:
        return self._scheduling_leaf

    def set_scheduling_interval(self, scheduling_interval: int) -> None:
        """Which of the 10 intervals (0 first .. 9 last) this behavior runs in within a frame."""
        if isinstance(scheduling_interval, bool) or not isinstance(scheduling_interval, int):
            raise TypeError(f"{describe(self)}: setSchedulingInterval takes an int, got {scheduling_interval!r}")
        if not 0 <= scheduling_interval < _NUM_SCHEDULING_INTERVALS:
            raise IllegalArgumentException(
                f"{describe(self)}: illegal schedulingInterval value {scheduling_interval} (0..9)"
            )
        self._interval = scheduling_interval
        _bump()

    def get_scheduling_interval(self) -> int:
        return self._interval

    def get_num_scheduling_intervals(self) -> int:
        """Java3D ``getNumSchedulingIntervals``: 10."""
        return _NUM_SCHEDULING_INTERVALS

    def get_view(self):
        """The primary View: the first View of the first active ViewPlatform (None when not live or none)."""
        return self._scheduler._primary_view() if self._scheduler is not None else None

    enable = property(lambda self: self.get_enable(), lambda self, v: self.set_enable(v))
    scheduling_bounds = property(
        lambda self: self.get_scheduling_bounds(), lambda self, v: self.set_scheduling_bounds(v)
    )
    scheduling_interval = property(
        lambda self: self.get_scheduling_interval(), lambda self, v: self.set_scheduling_interval(v)
    )

    # -- cloneTree ----------------------------------------------------------------------------
    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Java3D ``Behavior.duplicateNode``: enable, scheduling bounds, bounding leaf, interval."""
        super()._duplicate_attributes(original, force_duplicate)
        self._enable = original._enable
        bounds = original._scheduling_bounds
        self._scheduling_bounds = bounds.clone() if bounds is not None else None
        self._scheduling_leaf = original._scheduling_leaf
        self._interval = original._interval

    def update_node_references(self, reference_table) -> None:
        """Java3D ``Behavior.updateNodeReferences``: move the scheduling BoundingLeaf to its copy."""
        if self._scheduling_leaf is not None:
            self._scheduling_leaf = reference_table.get_new_object_reference(self._scheduling_leaf)
