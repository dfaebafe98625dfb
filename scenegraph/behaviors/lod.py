"""Java3D ``LOD`` (abstract) and ``DistanceLOD``: behaviors that pick a child of Switch nodes.

An LOD keeps a list of Switch nodes (``addSwitch`` ... ``removeAllSwitches``);
its subclass decides each frame which child index they all select.
``DistanceLOD`` (``DistanceLOD.processStimulus``) wakes on a passive
``WakeupOnElapsedFrames(0, true)``; each frame it transforms its position
(local coordinates, a Java ``Point3f``) by its local-to-vworld, measures the
float distance to the centre of the primary View's ViewPlatform (its
activation sphere's centre, in float), divides by the local-to-vworld's
distance scale and, with ``n`` distances, selects

* 0 if ``d <= distances[0]``,
* ``i`` if ``distances[i-1] < d <= distances[i]``,
* ``n`` if no such ``i`` (``d`` beyond the last distance),

then calls ``setWhichChild(index)`` on every Switch whose child differs
(last to first).  A live Switch needs ``Switch.ALLOW_SWITCH_WRITE``; otherwise
its CapabilityNotSetException is reported by the scheduler.

Differences from Java3D
    Distances must be numbers, at least one, none NaN (IllegalArgumentException
    naming the node; Java3D keeps an empty array and fails every frame).  As in
    Java3D, they are not checked for increasing order.  Switch indices outside
    the list raise IndexError (Java's ArrayIndexOutOfBoundsException), and only
    Switch nodes can be added (TypeError).  ``updateNodeReferences`` also moves
    the scheduling BoundingLeaf to its copy (Java3D's LOD skips
    ``Behavior.updateNodeReferences``).
"""

from __future__ import annotations

import math

from ..core.scene_graph_object import Enumeration, describe
from ..exceptions import IllegalArgumentException
from ..math._java_scalars import as_float, f32, to_floats
from ..math.transform3d import Transform3D
from ..math.vecmath import Point3f
from ..nodes.switch import Switch
from .._validate import finite_floats
from .behavior import Behavior
from .wakeup import WakeupOnElapsedFrames

__all__ = ["LOD", "DistanceLOD"]


class LOD(Behavior):
    """Java3D ``LOD``: an abstract behavior that selects one child of each Switch in its list.

    Subclasses (``DistanceLOD``) define ``initialize`` and
    ``processStimulus``; ``LOD()`` itself is refused (TypeError).
    """

    def __init__(self) -> None:
        if type(self) is LOD:
            raise TypeError("LOD is abstract (as in Java3D): use DistanceLOD or write a subclass")
        super().__init__()
        self._wakeup_frame = WakeupOnElapsedFrames(0, True)  # Java3D LOD.wakeupFrame
        self._switches: list[Switch] = []

    def _checked_switch(self, switch_node, what: str) -> Switch:
        if not isinstance(switch_node, Switch):
            raise TypeError(f"{describe(self)}: {what} takes a Switch, got {describe(switch_node)}")
        return switch_node

    def _checked_index(self, index, what: str, size: int, items: list | None = None) -> int:
        """``index`` if it is an int in ``0 .. size-1``; TypeError / IndexError naming this node otherwise."""
        if isinstance(index, bool) or not isinstance(index, int):
            raise TypeError(f"{describe(self)}: {what}: the index must be an int, got {index!r}")
        if not 0 <= index < size:
            held = self._switches if items is None else items
            noun = "switches" if items is None else "distances"
            raise IndexError(f"{describe(self)}: {what}: index {index} out of range ({len(held)} {noun})")
        return index

    def add_switch(self, switch_node: Switch) -> None:
        """Append ``switch_node`` to the list of switches."""
        self._switches.append(self._checked_switch(switch_node, "addSwitch"))

    def set_switch(self, switch_node: Switch, index: int) -> None:
        """Replace the switch at ``index`` with ``switch_node``."""
        node = self._checked_switch(switch_node, "setSwitch")
        self._switches[self._checked_index(index, "setSwitch", len(self._switches))] = node

    def insert_switch(self, switch_node: Switch, index: int) -> None:
        """Insert ``switch_node`` at ``index`` (0 .. numSwitches())."""
        node = self._checked_switch(switch_node, "insertSwitch")
        self._switches.insert(self._checked_index(index, "insertSwitch", len(self._switches) + 1), node)

    def remove_switch(self, index_or_switch) -> None:
        """``removeSwitch(int index)``, or ``removeSwitch(Switch)`` (no change when it is not listed)."""
        if isinstance(index_or_switch, Switch):
            index = self.index_of_switch(index_or_switch)
            if index >= 0:
                self.remove_switch(index)
            return
        del self._switches[self._checked_index(index_or_switch, "removeSwitch", len(self._switches))]

    def remove_all_switches(self) -> None:
        """Remove every switch (last first, as Java3D)."""
        for index in range(len(self._switches) - 1, -1, -1):
            self.remove_switch(index)

    def get_switch(self, index: int) -> Switch:
        """The switch at ``index``."""
        return self._switches[self._checked_index(index, "getSwitch", len(self._switches))]

    def get_all_switches(self) -> Enumeration:
        """An Enumeration of the switches, in order."""
        return Enumeration(self._switches)

    def num_switches(self) -> int:
        """How many switches this LOD drives."""
        return len(self._switches)

    def index_of_switch(self, switch_node: Switch) -> int:
        """The index of ``switch_node`` in the list (by identity), or -1."""
        return next((i for i, s in enumerate(self._switches) if s is switch_node), -1)

    # -- cloneTree -----------------------------------------------------------------------------
    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Java3D ``LOD.duplicateAttributes``: the same switches (moved to copies by updateNodeReferences)."""
        super()._duplicate_attributes(original, force_duplicate)
        self._switches = list(original._switches)

    def update_node_references(self, reference_table) -> None:
        """Java3D ``LOD.updateNodeReferences``: each switch becomes its copy made by the cloneTree."""
        super().update_node_references(reference_table)
        self._switches = [reference_table.get_new_object_reference(s) for s in self._switches]


class DistanceLOD(LOD):
    """Java3D ``DistanceLOD``: selects the Switch child by the viewer's distance (module doc).

    ``DistanceLOD()`` (one distance, 0.0: not useful), ``DistanceLOD(distances)``
    and ``DistanceLOD(distances, position)``: Java ``float`` distances
    (rounded to float32, kept as double) and a ``Point3f`` position (default
    (0, 0, 0)), both in this node's local coordinates.  Like every behavior it
    runs only with scheduling bounds (or a scheduling BoundingLeaf) that meet
    an active ViewPlatform.
    """

    def __init__(self, distances=None, position=None) -> None:
        super().__init__()
        self._distances = [0.0] if distances is None else self._checked_distances(distances)
        self._position = (0.0, 0.0, 0.0)
        if position is not None:
            self.set_position(position)

    def _checked_distances(self, distances) -> list:
        label = f"{describe(self)}: DistanceLOD(distances)"
        try:
            count = len(distances)
        except TypeError:
            kind = type(distances).__name__
            raise TypeError(f"{label} must be a sequence of numbers, got {kind}") from None
        if count == 0:
            raise IllegalArgumentException(f"{label}: at least one distance is needed")
        values = [f32(v) for v in to_floats(distances, count, label)]  # float[] -> double[]
        return [self._not_nan(v, i, label) for i, v in enumerate(values)]

    @staticmethod
    def _not_nan(value: float, index: int, label: str) -> float:
        if math.isnan(value):
            raise IllegalArgumentException(f"{label}: distance {index} is NaN")
        return value

    def set_position(self, *position) -> None:
        """Where the viewer's distance is measured from (local): ``(Point3f)`` or ``(x, y, z)``."""
        label = f"{describe(self)}: setPosition"
        if len(position) not in (1, 3):
            raise TypeError(f"{label} takes a 3-tuple or 3 floats, got {len(position)} arguments")
        values = position[0] if len(position) == 1 else position
        self._position = finite_floats(to_floats(values, 3, label), label)

    def get_position(self, position=None) -> Point3f:
        """The position; fills ``position`` when given and returns it."""
        if position is None:
            return Point3f(*self._position)
        if hasattr(position, "x"):
            position.x, position.y, position.z = self._position
        else:
            position[0], position[1], position[2] = self._position
        return position

    def num_distances(self) -> int:
        """How many cut-off distances (one less than the levels of detail)."""
        return len(self._distances)

    def get_distance(self, which_distance: int) -> float:
        """The cut-off distance at ``which_distance``."""
        distances = self._distances
        return distances[self._checked_index(which_distance, "getDistance", len(distances), distances)]

    def set_distance(self, which_distance: int, distance: float) -> None:
        """Set the cut-off distance at ``which_distance`` (a Java double: kept as given)."""
        index = self._checked_index(which_distance, "setDistance", len(self._distances), self._distances)
        label = f"{describe(self)}: setDistance"
        self._distances[index] = self._not_nan(as_float(distance, label), index, label)

    position = property(lambda self: self.get_position(), lambda self, v: self.set_position(v))

    # -- the behavior --------------------------------------------------------------------------
    def initialize(self) -> None:
        """Java3D ``DistanceLOD.initialize``: arm the passive ``WakeupOnElapsedFrames(0, true)``."""
        self.wakeup_on(self._wakeup_frame)

    def process_stimulus(self, criteria) -> None:
        """Java3D ``DistanceLOD.processStimulus``: select the level for the viewer's distance, re-arm."""
        view = self.get_view()
        if view is None:
            self.wakeup_on(self._wakeup_frame)
            return
        vp = view.get_view_platform()
        if vp is None:
            return  # as Java3D: not re-armed
        index = self._level_for(self._view_distance(vp))
        for switch in reversed(self._switches):
            if switch._which != index:  # read without the capability check, as Java3D
                switch.set_which_child(index)
        self.wakeup_on(self._wakeup_frame)

    def _view_distance(self, vp) -> float:
        """The ViewPlatform centre's distance from the position, in this node's local units."""
        local_to_world = Transform3D(self._local_to_vworld_matrix())
        center = [f32(v) for v in local_to_world.transform_point(Point3f(*self._position))]
        m = vp._local_to_vworld_matrix()  # the activation sphere's centre: the VP origin in the world
        view_position = [f32(float(m[0, 3])), f32(float(m[1, 3])), f32(float(m[2, 3]))]
        dx, dy, dz = (f32(a - b) for a, b in zip(center, view_position))
        distance = f32(math.sqrt(f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz))))  # Point3f.distance
        return distance / local_to_world._distance_scale()

    def _level_for(self, view_distance: float) -> int:
        """The level of detail Java3D selects for ``view_distance`` (local units): see the module doc."""
        distances = self._distances
        index = len(distances)  # beyond the last distance
        if view_distance <= distances[0]:
            return 0
        for i in range(1, len(distances)):
            if distances[i - 1] < view_distance <= distances[i]:
                return i
        return index

    # -- cloneTree -----------------------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "DistanceLOD":
        """Java3D ``cloneNode``: a new DistanceLOD with this one's distances, position and switches."""
        return self._clone_as(DistanceLOD, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Java3D ``DistanceLOD.duplicateAttributes``: the distances and the position."""
        super()._duplicate_attributes(original, force_duplicate)
        self._distances = list(original._distances)
        self._position = original._position
