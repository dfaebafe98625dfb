"""Behavior, the wakeup criteria and the universe's behavior scheduler (Java3D's Behavior model)."""

import warnings

import numpy as np
import pytest

from scenegraph import (
    AWTEvent,
    Behavior,
    BoundingLeaf,
    BoundingSphere,
    BranchGroup,
    Canvas3D,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    ImageComponent,
    ImageComponent2D,
    Link,
    ManualClock,
    Point3d,
    RealTimeClock,
    SharedGroup,
    SimpleUniverse,
    Switch,
    Transform3D,
    TransformGroup,
    Vector3d,
    WakeupAnd,
    WakeupAndOfOrs,
    WakeupOnActivation,
    WakeupOnAWTEvent,
    WakeupOnBehaviorPost,
    WakeupOnCollisionEntry,
    WakeupOnCollisionExit,
    WakeupOnCollisionMovement,
    WakeupOnDeactivation,
    WakeupOnElapsedFrames,
    WakeupOnElapsedTime,
    WakeupOnTransformChange,
    WakeupOnViewPlatformEntry,
    WakeupOnViewPlatformExit,
    WakeupOr,
    WakeupOrOfAnds,
)
from scenegraph.behaviors import BehaviorWarning
from scenegraph.utils.geometry import ColorCube

EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)


def make_universe():
    """A SimpleUniverse with an off-screen canvas (an active ViewPlatform at (0, 0, 2.41))."""
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 32, 32))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    return universe, canvas


class Recorder(Behavior):
    """Arms ``make()`` in initialize and after every stimulus; records (time, frame, triggered types)."""

    def __init__(self, make, log, name="b", bounds=EVERYWHERE):
        super().__init__()
        self.make, self.log, self.tag = make, log, name
        if bounds is not None:
            self.setSchedulingBounds(bounds)

    def initialize(self):
        self.wakeupOn(self.make())

    def processStimulus(self, criteria):
        universe = self.scheduler_universe
        kinds = [type(c).__name__ for c in criteria]
        self.log.append((self.tag, universe.get_clock().current_time_millis(), universe.get_frame_count(), kinds))
        self.wakeupOn(self.make())


def live(universe, *behaviors):
    group = BranchGroup()
    for b in behaviors:
        b.scheduler_universe = universe
        group.addChild(b)
    universe.addBranchGraph(group)
    return group


def test_constructor_errors_as_java3d():
    with pytest.raises(IllegalArgumentException, match=r"WakeupOnElapsedFrames\(int\) requires an argument >= 0"):
        WakeupOnElapsedFrames(-1)
    with pytest.raises(IllegalArgumentException, match="requires an argument > 0L"):
        WakeupOnElapsedTime(0)
    with pytest.raises(TypeError, match="abstract"):
        Behavior()

    class NoInit(Behavior):
        def processStimulus(self, criteria):
            pass

    with pytest.raises(TypeError, match=r"NoInit must define initialize\(\)"):
        NoInit()
    with pytest.raises(TypeError, match="element 0 must be a WakeupOr"):
        WakeupAndOfOrs([WakeupOnElapsedFrames(0)])
    with pytest.raises(IllegalArgumentException, match="speed hint"):
        WakeupOnCollisionEntry(BoundingSphere(), 3)


def test_defaults_and_setters():
    b = Recorder(lambda: WakeupOnElapsedFrames(0), [], bounds=None)
    assert b.getEnable() and b.getSchedulingBounds() is None and b.getSchedulingBoundingLeaf() is None
    assert b.getSchedulingInterval() == 5 and b.getNumSchedulingIntervals() == 10
    with pytest.raises(IllegalArgumentException, match="illegal schedulingInterval"):
        b.setSchedulingInterval(10)
    assert b.getView() is None and b.getWakeupCondition() is None


def test_wakeup_on_outside_callbacks_is_illegal_state():
    b = Recorder(lambda: WakeupOnElapsedFrames(0), [])
    with pytest.raises(IllegalStateException, match="wakeupOn must be called from initialize or processStimulus"):
        b.wakeupOn(WakeupOnElapsedFrames(0))


def test_initialize_runs_once_when_live_and_attach_clock_is_called():
    universe, _ = make_universe()
    calls = []

    class Probe(Behavior):
        def _attach_clock(self, clock):
            calls.append(("clock", clock))

        def initialize(self):
            calls.append("init")
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def process_stimulus(self, criteria):
            self.wakeup_on(WakeupOnElapsedFrames(0))

    probe = Probe()
    live(universe, probe)
    assert calls == [("clock", universe.get_clock()), "init"]
    assert isinstance(probe.getWakeupCondition(), WakeupOnElapsedFrames)
    assert probe.getView() is universe.getViewer().getView()


def test_null_scheduling_bounds_never_run():
    universe, _ = make_universe()
    log = []
    live(universe, Recorder(lambda: WakeupOnElapsedFrames(0), log, bounds=None))
    for _ in range(3):
        universe.process_behaviors()
    assert log == []


def test_outside_the_activation_radius_never_runs_inside_does():
    universe, _ = make_universe()
    log = []
    far = Recorder(lambda: WakeupOnElapsedFrames(0), log, "far", BoundingSphere(Point3d(100.0, 0.0, 0.0), 1.0))
    near = Recorder(lambda: WakeupOnElapsedFrames(0), log, "near", BoundingSphere(Point3d(50.0, 0.0, 0.0), 1.0))
    live(universe, far, near)
    universe.process_behaviors()
    assert [entry[0] for entry in log] == ["near"]  # 50 is within 62 (+1) of the platform; 100 is not


def test_scheduling_bounding_leaf_overrides_bounds():
    universe, _ = make_universe()
    log = []
    leaf = BoundingLeaf(BoundingSphere(Point3d(0.0, 0.0, 0.0), 1.0))
    b = Recorder(lambda: WakeupOnElapsedFrames(0), log, bounds=BoundingSphere(Point3d(500.0, 0, 0), 1.0))
    b.setSchedulingBoundingLeaf(leaf)
    group = live(universe, b)
    assert group.isLive() and not leaf.isLive()
    universe.process_behaviors()
    assert log == []  # the leaf is not live: no region
    extra = BranchGroup()
    extra.addChild(leaf)
    universe.addBranchGraph(extra)
    universe.process_behaviors()
    assert len(log) == 1


def test_elapsed_time_fires_at_the_right_clock_times():
    universe, _ = make_universe()
    clock = universe.get_clock()
    log = []
    live(universe, Recorder(lambda: WakeupOnElapsedTime(100), log))
    for t in (50, 99, 100, 150, 199, 200, 350):
        clock.set_time(t)
        universe.process_behaviors()
    assert [entry[1] for entry in log] == [100.0, 200.0, 350.0]


def test_elapsed_frames_counts_frames():
    universe, _ = make_universe()
    log = []
    live(universe, Recorder(lambda: WakeupOnElapsedFrames(0), log, "every"), Recorder(
        lambda: WakeupOnElapsedFrames(2), log, "third"))
    for _ in range(7):
        universe.process_behaviors()
    assert [f for tag, _, f, _ in log if tag == "every"] == [1, 2, 3, 4, 5, 6, 7]
    assert [f for tag, _, f, _ in log if tag == "third"] == [3, 6]
    assert WakeupOnElapsedFrames(0, True).isPassive() and WakeupOnElapsedFrames(4).getElapsedFrameCount() == 4


def test_posts_reach_the_waiting_behavior():
    universe, _ = make_universe()
    log = []
    waiter = Recorder(lambda: WakeupOnBehaviorPost(None, 7), log, "waiter")
    other = Recorder(lambda: WakeupOnBehaviorPost(waiter, 0), log, "other")
    live(universe, waiter, other)
    poster = Recorder(lambda: WakeupOnElapsedFrames(0), [], "poster")
    live(universe, poster)
    universe.process_behaviors()
    assert log == []
    poster.postId(3)  # no one waits for 3 from the poster
    universe.process_behaviors()
    assert log == []
    poster.postId(7)
    universe.process_behaviors()
    assert [entry[0] for entry in log] == ["waiter"]
    waiter.postId(5)  # "other" waits for any id from waiter
    universe.process_behaviors()
    assert [entry[0] for entry in log] == ["waiter", "other"]

    post = WakeupOnBehaviorPost(None, 0)
    post._post(poster, 9)
    assert post.getTriggeringBehavior() is poster and post.getTriggeringPostId() == 9


def test_and_or_combinations():
    universe, _ = make_universe()
    clock = universe.get_clock()
    log = []
    live(
        universe,
        Recorder(lambda: WakeupOr([WakeupOnElapsedTime(100), WakeupOnBehaviorPost(None, 1)]), log, "or"),
        Recorder(lambda: WakeupAnd([WakeupOnElapsedTime(100), WakeupOnBehaviorPost(None, 1)]), log, "and"),
        Recorder(lambda: WakeupOrOfAnds([WakeupAnd([WakeupOnElapsedFrames(5)])]), log, "orofands"),
    )
    poster = Recorder(lambda: WakeupOnElapsedFrames(0), [], "poster")
    live(universe, poster)
    clock.set_time(10)
    poster.postId(1)
    universe.process_behaviors()  # frame 1: the post satisfies "or", and half of "and"
    assert [(tag, kinds) for tag, _, _, kinds in log] == [("or", ["WakeupOnBehaviorPost"])]
    clock.set_time(120)
    universe.process_behaviors()  # frame 2: 100 ms since arming: the rest of "and", and "or" again
    assert [(tag, kinds) for tag, _, _, kinds in log[1:]] == [
        ("or", ["WakeupOnElapsedTime"]),
        ("and", ["WakeupOnElapsedTime", "WakeupOnBehaviorPost"]),
    ]
    for _ in range(4):
        universe.process_behaviors()
    assert log[-1][0] == "orofands" and log[-1][2] == 6


class JavaStyle(Behavior):
    """Written as a Java3D program would be: camelCase overrides, an Enumeration loop."""

    def __init__(self, tg):
        super().__init__()
        self.tg = tg
        self.angle = 0.0
        self.seen = []

    def initialize(self):
        self.timer = WakeupOnElapsedTime(40)
        self.post = WakeupOnBehaviorPost(None, 2)
        self.wakeupOn(WakeupOr([self.timer, self.post]))

    def processStimulus(self, criteria):
        while criteria.hasMoreElements():
            criterion = criteria.nextElement()
            if isinstance(criterion, WakeupOnElapsedTime):
                self.angle += 0.5
                t = Transform3D()
                t.rotY(self.angle)
                self.tg.setTransform(t)
                self.seen.append("time")
            elif isinstance(criterion, WakeupOnBehaviorPost):
                self.seen.append("post")
        self.wakeupOn(WakeupOr([self.timer, self.post]))


def test_java_style_behavior_runs_and_changes_the_graph():
    universe, _ = make_universe()
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    b = JavaStyle(tg)
    b.setSchedulingBounds(EVERYWHERE)
    root = BranchGroup()
    root.addChild(tg)
    root.addChild(b)
    universe.addBranchGraph(root)
    universe.get_clock().set_time(40)
    universe.process_behaviors()
    b.postId(2)
    universe.process_behaviors()
    assert b.seen == ["time", "post"]
    expected = Transform3D()
    expected.rotY(0.5)
    assert np.allclose(tg.getTransform()._m, expected._m)


def test_a_raising_behavior_is_disarmed_and_the_frame_still_draws():
    universe, canvas = make_universe()

    class Broken(Behavior):
        runs = 0

        def initialize(self):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def processStimulus(self, criteria):
            Broken.runs += 1
            raise ZeroDivisionError("boom")

    broken = Broken()
    broken.setSchedulingBounds(EVERYWHERE)
    broken.setName("broken one")
    log = []
    fine = Recorder(lambda: WakeupOnElapsedFrames(0), log, "fine")
    live(universe, broken, fine)
    with pytest.warns(BehaviorWarning, match=r"broken one.*processStimulus raised ZeroDivisionError: boom"):
        universe.process_behaviors()
    assert broken.getWakeupCondition() is None
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        universe.process_behaviors()
    assert Broken.runs == 1 and len(log) == 2


@pytest.mark.gl
def test_a_raising_behavior_does_not_stop_a_rendered_frame():
    universe, canvas = make_universe()

    class Broken(Behavior):
        def initialize(self):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def processStimulus(self, criteria):
            raise RuntimeError("broken")

    broken = Broken()
    broken.setSchedulingBounds(EVERYWHERE)
    group = BranchGroup()
    group.addChild(broken)
    group.addChild(ColorCube(0.4))
    universe.addBranchGraph(group)
    with pytest.warns(BehaviorWarning):
        frame = canvas.render(time=16)
    assert frame.shape == (32, 32, 3) and frame.any()
    assert universe.get_frame_count() == 1


@pytest.mark.gl
def test_render_at_a_time_runs_behaviors_at_that_time():
    universe, canvas = make_universe()
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    b = JavaStyle(tg)
    b.setSchedulingBounds(EVERYWHERE)
    root = BranchGroup()
    root.addChild(tg)
    tg.addChild(ColorCube(0.4))
    root.addChild(b)
    universe.addBranchGraph(root)
    first = canvas.render(time=10)
    assert b.seen == []
    second = canvas.render(time=50)
    assert b.seen == ["time"] and not np.array_equal(first, second)
    universe.set_clock(ManualClock())
    canvas.renderOffScreenBuffer()
    assert universe.get_frame_count() == 3


def test_render_time_needs_a_manual_clock():
    universe, canvas = make_universe()
    universe.set_clock(RealTimeClock())
    with pytest.raises(IllegalStateException, match="only a ManualClock"):
        canvas.render(time=5)


def test_determinism_same_times_same_calls():
    def run():
        universe, _ = make_universe()
        log = []
        a = Recorder(lambda: WakeupOnElapsedTime(30), log, "a")
        b = Recorder(lambda: WakeupOnElapsedFrames(0), log, "b")
        c = Recorder(lambda: WakeupOnElapsedFrames(0), log, "c")
        b.setSchedulingInterval(0)
        c.setSchedulingInterval(9)
        live(universe, a, b, c)
        for t in (0, 16, 33, 50, 66, 83, 100):
            universe.get_clock().set_time(t)
            universe.process_behaviors()
        return log

    first = run()
    assert first == run()
    assert [tag for tag, _, frame, _ in first if frame == 2] == ["b", "c"]  # "a" waits until 30 ms
    assert [tag for tag, _, frame, _ in first if frame == 3] == ["b", "a", "c"]  # interval 0, then 5, then 9


def test_disabled_and_switched_off_behaviors_do_not_run():
    universe, _ = make_universe()
    log = []
    off = Recorder(lambda: WakeupOnElapsedFrames(0), log, "off")
    sw = Switch(Switch.CHILD_NONE)
    sw.setCapability(Switch.ALLOW_SWITCH_WRITE)
    sw.addChild(off)
    disabled = Recorder(lambda: WakeupOnElapsedFrames(0), log, "disabled")
    disabled.setEnable(False)
    off.scheduler_universe = disabled.scheduler_universe = universe
    root = BranchGroup()
    root.addChild(sw)
    root.addChild(disabled)
    universe.addBranchGraph(root)
    universe.process_behaviors()
    assert log == []
    sw.setWhichChild(0)
    disabled.setEnable(True)
    universe.process_behaviors()
    assert sorted(tag for tag, *_ in log) == ["disabled", "off"]


def test_detached_behavior_stops_and_reinitializes_when_live_again():
    universe, _ = make_universe()
    log = []
    b = Recorder(lambda: WakeupOnElapsedFrames(0), log)
    b.scheduler_universe = universe
    group = BranchGroup()
    group.setCapability(BranchGroup.ALLOW_DETACH)
    group.addChild(b)
    universe.addBranchGraph(group)
    universe.process_behaviors()
    group.detach()
    universe.process_behaviors()
    assert len(log) == 1 and b.getWakeupCondition() is None
    universe.addBranchGraph(group)
    universe.process_behaviors()
    assert len(log) == 2


def test_behavior_under_shared_group_is_illegal_sharing():
    universe, _ = make_universe()
    shared = SharedGroup()
    shared.addChild(Recorder(lambda: WakeupOnElapsedFrames(0), []))
    root = BranchGroup()
    root.addChild(Link(shared))
    with pytest.raises(IllegalSharingException, match="SharedGroup"):
        universe.addBranchGraph(root)


def test_activation_and_deactivation():
    universe, _ = make_universe()
    log = []
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    act = Recorder(lambda: WakeupOnActivation(), log, "act", BoundingSphere(Point3d(0, 0, 0), 1.0))
    deact = Recorder(lambda: WakeupOnDeactivation(), log, "deact", BoundingSphere(Point3d(0, 0, 0), 1.0))
    act.scheduler_universe = deact.scheduler_universe = universe
    tg.addChild(act)
    tg.addChild(deact)
    root = BranchGroup()
    root.addChild(tg)
    far = Transform3D()
    far.setTranslation(Vector3d(500.0, 0.0, 0.0))
    tg.setTransform(far)
    universe.addBranchGraph(root)
    universe.process_behaviors()
    tg.setTransform(Transform3D())  # moves into the activation sphere
    universe.process_behaviors()
    tg.setTransform(far)  # and out again
    universe.process_behaviors()
    assert [(tag, frame) for tag, _, frame, _ in log] == [("act", 2), ("deact", 3)]


def test_transform_change_view_platform_entry_and_awt_events():
    universe, _ = make_universe()
    log = []
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    watcher = Recorder(lambda: WakeupOnTransformChange(tg), log, "tg")
    entry = Recorder(lambda: WakeupOnViewPlatformEntry(BoundingSphere(Point3d(0, 0, 20.0), 1.0)), log, "vp")
    keys = Recorder(lambda: WakeupOnAWTEvent(AWTEvent.KEY_EVENT_MASK), log, "keys")
    press = Recorder(lambda: WakeupOnAWTEvent(AWTEvent.MOUSE_PRESSED), log, "press")
    root = live(universe, watcher, entry, keys, press)
    root.getChild(0)  # (the graph is live)
    extra = BranchGroup()
    extra.addChild(tg)
    universe.addBranchGraph(extra)
    universe.process_behaviors()
    assert log == []
    tg.setTransform(Transform3D())
    universe.post_awt_event(AWTEvent(AWTEvent.KEY_PRESSED, key_code=65))
    universe.post_awt_event(AWTEvent(AWTEvent.MOUSE_MOVED))
    universe.process_behaviors()
    assert sorted(tag for tag, *_ in log) == ["keys", "tg"]
    platform_tg = universe.getViewingPlatform().getViewPlatformTransform()
    t = Transform3D()
    t.setTranslation(Vector3d(0.0, 0.0, 20.0))
    platform_tg.setTransform(t)
    universe.post_awt_event(AWTEvent(AWTEvent.MOUSE_PRESSED))
    universe.process_behaviors()
    assert sorted(tag for tag, *_ in log[2:]) == ["press", "vp"]
    with pytest.raises(TypeError, match="AWTEvent"):
        universe.post_awt_event("click")


def test_collision_entry_and_exit_on_bounds():
    universe, _ = make_universe()
    log = []
    mover = TransformGroup()
    mover.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    cube = ColorCube(0.5)
    mover.addChild(cube)
    away = Transform3D()
    away.setTranslation(Vector3d(10.0, 0.0, 0.0))
    mover.setTransform(away)
    target = ColorCube(0.5)
    enter = Recorder(lambda: WakeupOnCollisionEntry(mover), log, "enter")
    leave = Recorder(lambda: WakeupOnCollisionExit(mover), log, "exit")
    root = live(universe, enter, leave)
    extra = BranchGroup()
    extra.addChild(mover)
    extra.addChild(target)
    universe.addBranchGraph(extra)
    assert root.isLive()
    universe.process_behaviors()
    mover.setTransform(Transform3D())
    universe.process_behaviors()
    mover.setTransform(away)
    universe.process_behaviors()
    assert [(tag, frame) for tag, _, frame, _ in log] == [("enter", 2), ("exit", 3)]


def test_a_raising_initialize_is_reported_and_leaves_the_behavior_unarmed():
    universe, _ = make_universe()

    class BadStart(Behavior):
        def initialize(self):
            raise KeyError("missing")

        def processStimulus(self, criteria):
            raise AssertionError("never armed, never run")

    bad = BadStart()
    bad.setSchedulingBounds(EVERYWHERE)
    group = BranchGroup()
    group.addChild(bad)
    with pytest.warns(BehaviorWarning, match=r"BadStart.*initialize raised KeyError"):
        universe.addBranchGraph(group)
    assert bad.isLive() and bad.getWakeupCondition() is None
    universe.process_behaviors()


def test_collision_movement_and_view_platform_getters():
    universe, _ = make_universe()
    moves, platforms = [], []
    mover = TransformGroup()
    mover.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    mover.addChild(ColorCube(0.5))

    class Watch(Behavior):
        def initialize(self):
            self.move = WakeupOnCollisionMovement(mover)
            self.entry = WakeupOnViewPlatformEntry(BoundingSphere(Point3d(0, 0, 0), 5.0))
            self.wakeupOn(WakeupOr([self.move, self.entry]))

        def processStimulus(self, criteria):
            for criterion in criteria:
                if criterion is self.move:
                    moves.append(criterion.getTriggeringNode())
                else:
                    platforms.append(criterion.getTriggeringViewPlatform())
            self.wakeupOn(WakeupOr([self.move, self.entry]))

    watch = Watch()
    watch.setSchedulingBounds(EVERYWHERE)
    target = ColorCube(0.5)
    root = BranchGroup()
    root.addChild(mover)
    root.addChild(target)
    root.addChild(watch)
    universe.addBranchGraph(root)  # the platform (z = 2.41) is inside the 5 m sphere from the start
    platform = universe.getViewingPlatform().getViewPlatform()
    universe.process_behaviors()  # entry armed while inside triggers at once (Java3D)
    assert moves == [] and platforms == [platform]
    universe.process_behaviors()  # re-armed while still inside: no new entry
    assert platforms == [platform]
    nudge = Transform3D()
    nudge.setTranslation(Vector3d(0.2, 0.0, 0.0))
    mover.setTransform(nudge)
    universe.process_behaviors()
    assert moves == [target]
    with pytest.raises(IllegalStateException, match="processStimulus"):
        watch.move.getTriggeringBounds()


@pytest.mark.gl
def test_minimum_frame_cycle_time_is_kept_on_a_real_time_clock(monkeypatch):
    """Frames start at least minimumFrameCycleTime apart: the canvas sleeps for the rest (no wall-clock timing here)."""
    from scenegraph.view import canvas as canvas_module

    class SteppedClock(RealTimeClock):  # a real-time clock whose wall time the test moves
        now = 0.0

        def current_time_millis(self):
            return self.now

    universe, canvas = make_universe()
    clock = SteppedClock()
    universe.set_clock(clock)
    sleeps = []

    def fake_sleep(seconds):
        sleeps.append(seconds * 1000.0)
        clock.now += seconds * 1000.0

    monkeypatch.setattr(canvas_module._time, "sleep", fake_sleep)
    canvas.getView().setMinimumFrameCycleTime(60)
    canvas.render()  # first frame starts at 0 ms: nothing to wait for
    assert sleeps == []
    clock.now = 25.0  # the next frame is asked for 25 ms after the first started
    canvas.render()
    assert sleeps == [pytest.approx(35.0)] and clock.now == pytest.approx(60.0)
    clock.now = 200.0  # later than the minimum: no wait
    canvas.render()
    assert len(sleeps) == 1


def test_view_platform_entry_exit_alternating_as_java3d():
    universe, _ = make_universe()
    log = []
    region = BoundingSphere(Point3d(0, 0, 0), 5.0)
    door = Recorder(lambda: WakeupOr([WakeupOnViewPlatformEntry(region), WakeupOnViewPlatformExit(region)]),
                    log, "door")
    live(universe, door)
    platform_tg = universe.getViewingPlatform().getViewPlatformTransform()
    away, home = Transform3D(), Transform3D()
    away.setTranslation(Vector3d(0.0, 0.0, 20.0))
    home.setTranslation(Vector3d(0.0, 0.0, 2.0))
    steps = [None, None, away, None, home, None]
    for step in steps:
        if step is not None:
            platform_tg.setTransform(step)
        universe.process_behaviors()
    assert [(frame, kinds) for _, _, frame, kinds in log] == [
        (1, ["WakeupOnViewPlatformEntry"]),  # inside when first armed
        (3, ["WakeupOnViewPlatformExit"]),
        (5, ["WakeupOnViewPlatformEntry"]),
    ]


def test_clone_tree_copies_scheduling_state_and_moves_the_bounding_leaf():
    class Cloneable(Behavior):
        def initialize(self):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def processStimulus(self, criteria):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def cloneNode(self, forceDuplicate):
            copy = Cloneable()
            copy.duplicateNode(self, forceDuplicate)
            return copy

    leaf = BoundingLeaf(BoundingSphere(Point3d(1, 2, 3), 4.0))
    b = Cloneable()
    b.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 7.0))
    b.setSchedulingBoundingLeaf(leaf)
    b.setSchedulingInterval(2)
    b.setEnable(False)
    group = BranchGroup()
    group.addChild(leaf)
    group.addChild(b)
    copy_group = group.cloneTree()
    leaf_copy, b_copy = copy_group.getChild(0), copy_group.getChild(1)
    assert isinstance(b_copy, Cloneable) and b_copy is not b
    assert b_copy.getSchedulingBoundingLeaf() is leaf_copy
    assert b_copy.getSchedulingBounds().getRadius() == 7.0 and b_copy.getSchedulingInterval() == 2
    assert not b_copy.getEnable()
