"""LOD and DistanceLOD (Java3D ``LOD``, ``DistanceLOD``): the viewer's distance picks every Switch's child."""

import warnings

import numpy as np
import pytest

from scenegraph import (
    LOD,
    BoundingSphere,
    BranchGroup,
    DistanceLOD,
    IllegalArgumentException,
    Point3d,
    Point3f,
    Switch,
    Transform3D,
    TransformGroup,
    WakeupOnElapsedFrames,
)
from scenegraph.behaviors import BehaviorWarning
from scenegraph.math._java_scalars import f32
from scenegraph.testing.snapshot import offscreen_universe

EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)


def _switch(children=4, writable=True):
    switch = Switch(0)
    if writable:
        switch.setCapability(Switch.ALLOW_SWITCH_WRITE)
    for _ in range(children):
        switch.addChild(BranchGroup())
    return switch


def _place_viewer(universe, position):
    m = np.eye(4)
    m[:3, 3] = position
    universe.getViewingPlatform().getViewPlatformTransform().setTransform(Transform3D(m))


def _live_lod(universe, lod, switches, parent=None):
    """``lod`` (scheduled everywhere) driving ``switches``, all under ``parent`` (or the root)."""
    lod.setSchedulingBounds(EVERYWHERE)
    for switch in switches:
        lod.addSwitch(switch)
    root = BranchGroup()
    holder = parent if parent is not None else root
    if parent is not None:
        root.addChild(parent)
    for node in (*switches, lod):
        holder.addChild(node)
    universe.addBranchGraph(root)


# -- LOD's switch list ---------------------------------------------------------------------------------------
def test_lod_is_abstract():
    with pytest.raises(TypeError, match="LOD is abstract"):
        LOD()


def test_the_switch_list():
    lod = DistanceLOD()
    a, b, c, d = (Switch() for _ in range(4))
    assert lod.numSwitches() == 0
    lod.addSwitch(a)
    lod.add_switch(c)
    lod.insertSwitch(b, 1)
    lod.insertSwitch(d, 3)  # at the end: index numSwitches() is legal
    assert list(lod.getAllSwitches()) == [a, b, c, d]
    assert [lod.getSwitch(i) for i in range(lod.numSwitches())] == [a, b, c, d]
    assert (lod.indexOfSwitch(c), lod.index_of_switch(Switch())) == (2, -1)
    lod.setSwitch(d, 0)
    assert list(lod.getAllSwitches()) == [d, b, c, d]
    lod.removeSwitch(0)
    assert list(lod.getAllSwitches()) == [b, c, d]
    lod.removeSwitch(c)
    lod.removeSwitch(Switch())  # not listed: no change
    assert list(lod.getAllSwitches()) == [b, d]
    lod.removeAllSwitches()
    assert lod.num_switches() == 0


def test_switch_list_errors_name_the_lod():
    lod = DistanceLOD()
    lod.addSwitch(Switch())
    with pytest.raises(IndexError, match=r"DistanceLOD.*getSwitch: index 1 out of range \(1 switches\)"):
        lod.getSwitch(1)
    with pytest.raises(IndexError, match="getSwitch: index -1"):
        lod.getSwitch(-1)
    with pytest.raises(IndexError, match="setSwitch: index 1"):
        lod.setSwitch(Switch(), 1)
    with pytest.raises(IndexError, match="insertSwitch: index 2"):
        lod.insertSwitch(Switch(), 2)
    with pytest.raises(IndexError, match="removeSwitch: index 3"):
        lod.removeSwitch(3)
    with pytest.raises(TypeError, match="DistanceLOD.*addSwitch takes a Switch, got BranchGroup"):
        lod.addSwitch(BranchGroup())
    with pytest.raises(TypeError, match="the index must be an int"):
        lod.getSwitch(0.0)


# -- DistanceLOD's parameters --------------------------------------------------------------------------------
def test_distance_lod_constructors_and_defaults():
    default = DistanceLOD()
    assert (default.numDistances(), default.getDistance(0)) == (1, 0.0)
    assert tuple(default.getPosition()) == (0.0, 0.0, 0.0)
    lod = DistanceLOD([1.0, 0.1, 5])
    assert [lod.getDistance(i) for i in range(lod.numDistances())] == [1.0, f32(0.1), 5.0]  # float[] values
    placed = DistanceLOD([2.0], Point3f(1.0, 2.0, 3.0))
    out = Point3f()
    assert placed.getPosition(out) is out and tuple(out) == (1.0, 2.0, 3.0)
    assert isinstance(default.getWakeupCondition(), type(None))  # armed only once live


def test_distance_lod_setters():
    lod = DistanceLOD([1.0, 2.0])
    lod.setDistance(1, 0.1)
    assert lod.getDistance(1) == 0.1  # setDistance takes a double
    lod.setPosition(1.0, 2.0, 3.0)
    assert tuple(lod.position) == (1.0, 2.0, 3.0)
    lod.position = (0.5, 0.0, 0.0)
    assert tuple(lod.get_position()) == (0.5, 0.0, 0.0)


def test_distance_lod_bad_input_names_the_node():
    with pytest.raises(IllegalArgumentException, match="DistanceLOD.*at least one distance"):
        DistanceLOD([])
    with pytest.raises(IllegalArgumentException, match="DistanceLOD.*distance 1 is NaN"):
        DistanceLOD([1.0, float("nan")])
    with pytest.raises(TypeError, match="DistanceLOD.*must be a sequence of numbers"):
        DistanceLOD(3.0)
    lod = DistanceLOD([1.0, 2.0])
    with pytest.raises(IndexError, match=r"DistanceLOD.*getDistance: index 2 out of range \(2 distances\)"):
        lod.getDistance(2)
    with pytest.raises(IndexError, match="setDistance: index -1"):
        lod.setDistance(-1, 3.0)
    with pytest.raises(TypeError, match="setDistance.*must be a number"):
        lod.setDistance(0, "far")
    with pytest.raises(IllegalArgumentException, match="DistanceLOD.*setPosition.*not finite"):
        lod.setPosition(float("inf"), 0.0, 0.0)


# -- selecting the level -------------------------------------------------------------------------------------
LEVELS = [  # (viewer z, level) for distances 2, 4, 6: d <= 2 -> 0; 2 < d <= 4 -> 1; 4 < d <= 6 -> 2; else 3
    (0.5, 0), (2.0, 0), (2.0000005, 1), (3.0, 1), (4.0, 1), (4.5, 2), (6.0, 2), (6.0000005, 3), (50.0, 3),
    (-2.0, 0), (-4.0, 1), (-5.0, 2), (-7.0, 3),
]


def test_the_level_follows_the_viewing_platform_at_exact_thresholds():
    universe = offscreen_universe((8, 8))
    try:
        switches = [_switch(), _switch()]
        lod = DistanceLOD([2.0, 4.0, 6.0])
        _live_lod(universe, lod, switches)
        assert isinstance(lod.getWakeupCondition(), WakeupOnElapsedFrames)
        assert lod.getWakeupCondition().isPassive()
        for z, level in LEVELS:
            _place_viewer(universe, (0.0, 0.0, z))
            assert lod in universe.process_behaviors()
            assert [s.getWhichChild() for s in switches] == [level, level], f"viewer at z={z}"
    finally:
        universe.cleanup()


def test_the_distance_is_in_the_lods_local_coordinates():
    """Position (0, 0, 1) under a TG that scales by 2 and moves to (10, 0, 0): world centre (10, 0, 2)."""
    universe = offscreen_universe((8, 8))
    try:
        m = np.diag([2.0, 2.0, 2.0, 1.0])
        m[:3, 3] = (10.0, 0.0, 0.0)
        parent = TransformGroup(Transform3D(m))
        switch = _switch()
        _live_lod(universe, DistanceLOD([1.0, 2.0], Point3f(0.0, 0.0, 1.0)), [switch], parent)
        # world distance / distance scale 2: 2 -> 1 (level 0), 3 -> 1.5 (level 1), 4 -> 2 (1), 5 -> 2.5 (2)
        for world_distance, level in [(2.0, 0), (3.0, 1), (4.0, 1), (5.0, 2)]:
            _place_viewer(universe, (10.0 + world_distance, 0.0, 2.0))
            universe.process_behaviors()
            assert switch.getWhichChild() == level, f"world distance {world_distance}"
    finally:
        universe.cleanup()


def test_unsorted_distances_use_java3ds_rule():
    """Java3D does not sort the distances: with (5, 1, 3), d = 2 <= 5 gives 0; d = 5.5 matches no pair: 3."""
    universe = offscreen_universe((8, 8))
    try:
        switch = _switch()
        _live_lod(universe, DistanceLOD([5.0, 1.0, 3.0]), [switch])
        for z, level in [(2.0, 0), (5.5, 3)]:
            _place_viewer(universe, (0.0, 0.0, z))
            universe.process_behaviors()
            assert switch.getWhichChild() == level
    finally:
        universe.cleanup()


def test_a_switch_without_write_capability_is_written_only_when_it_changes():
    universe = offscreen_universe((8, 8))
    try:
        switch = _switch(writable=False)
        switch.setCapability(Switch.ALLOW_SWITCH_READ)
        lod = DistanceLOD([10.0])
        _live_lod(universe, lod, [switch])
        _place_viewer(universe, (0.0, 0.0, 5.0))  # level 0: already selected, nothing written
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            universe.process_behaviors()
        _place_viewer(universe, (0.0, 0.0, 20.0))  # level 1: setWhichChild refused and reported
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            universe.process_behaviors()
        reported = [w for w in caught if issubclass(w.category, BehaviorWarning)]
        assert any("DistanceLOD" in str(w.message) for w in reported)
        assert switch.getWhichChild() == 0
    finally:
        universe.cleanup()


def test_without_scheduling_bounds_it_never_runs():
    universe = offscreen_universe((8, 8))
    try:
        switch = _switch()
        lod = DistanceLOD([1.0])
        _live_lod(universe, lod, [switch])
        lod.setSchedulingBounds(None)
        _place_viewer(universe, (0.0, 0.0, 5.0))
        assert lod not in universe.process_behaviors()
        assert switch.getWhichChild() == 0
    finally:
        universe.cleanup()


def test_clone_tree_moves_the_switches_to_their_copies():
    root = BranchGroup()
    switch = _switch(2)
    lod = DistanceLOD([1.5, 3.0], Point3f(1.0, 0.0, 0.0))
    lod.addSwitch(switch)
    root.addChild(switch)
    root.addChild(lod)
    copy = root.cloneTree()
    new_switch, new_lod = copy.getChild(0), copy.getChild(1)
    assert isinstance(new_lod, DistanceLOD) and new_lod is not lod
    assert list(new_lod.getAllSwitches()) == [new_switch]
    assert [new_lod.getDistance(i) for i in range(2)] == [1.5, 3.0]
    assert tuple(new_lod.getPosition()) == (1.0, 0.0, 0.0)
