"""Batched RotationInterpolators (the scheduler's numpy fast path) are indistinguishable from one by one.

The scheduler runs *steady* ``RotationInterpolator`` s (the exact class, armed
with their default criterion) together (``scenegraph.behaviors._batch``); a
subclass that adds nothing (:class:`OneByOne`) is never batched and runs
``Interpolator.processStimulus`` on its own: the reference.  Every test builds
the same scene twice from the same seed, once with each class, drives both
universes' ManualClocks through the same frames (one universe after the other,
so that no global epoch bump of one run disturbs the other) and compares,
frame by frame, everything a program can observe: the run lists, the target
matrices bit for bit (signed zeros and NaN payloads included), their
classification (``_type`` / ``_dirty`` / ``getType()``), ``revision`` and
transform-change counts, wakeup conditions, what user behaviors read during
the frame, bounds and local-to-vworld transforms of the nodes around.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    Alpha,
    AxisAngle4d,
    Behavior,
    BitSet,
    BoundingBox,
    BoundingLeaf,
    BoundingSphere,
    BranchGroup,
    Group,
    Node,
    Point3d,
    PositionInterpolator,
    RotationInterpolator,
    Switch,
    Transform3D,
    TransformGroup,
    Vector3d,
    WakeupOnCollisionMovement,
    WakeupOnElapsedFrames,
    WakeupOnTransformChange,
)
from scenegraph.behaviors.scheduler import BehaviorWarning
from batch_reference import Bits, OneByOne, OneByOnePosition
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.utils.geometry import ColorCube

TWO_PI = 2.0 * math.pi
EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)


#: When set, every third interpolator ``Scene.spin`` makes is a PositionInterpolator (same arguments:
#: lo/hi become the start and end positions), batched with the rotations.
_MIX_POSITIONS = [False]


@pytest.fixture(autouse=True, params=["rotations", "with positions"])
def _mix(request):
    if request.param == "with positions" and request.node.get_closest_marker("rotations_only"):
        pytest.skip("calls RotationInterpolator setters on the interpolators")
    _MIX_POSITIONS[0] = request.param == "with positions"
    yield
    _MIX_POSITIONS[0] = False


# -- recording -----------------------------------------------------------------------------------------
def bounds_key(bounds):
    """A Bounds as comparable values (type, then its numbers bit for bit)."""
    if bounds is None:
        return None
    if isinstance(bounds, BoundingSphere):
        return ("sphere", Bits([bounds._cx, bounds._cy, bounds._cz, bounds._r]), bounds._empty, bounds._infinite)
    if isinstance(bounds, BoundingBox):
        lower, upper = Point3d(), Point3d()
        bounds.getLower(lower)
        bounds.getUpper(upper)
        return ("box", Bits([lower.x, lower.y, lower.z, upper.x, upper.y, upper.z]))
    return (type(bounds).__name__, repr(bounds))


def wake_kind(behavior):
    condition = behavior._condition
    if condition is None:
        return None
    if condition is getattr(behavior, "default_wakeup_criterion", None):
        return "default"
    if condition is getattr(behavior, "_passive_wakeup_criterion", None):
        return "passive"
    return type(condition).__name__


def transform_state(t: Transform3D):
    return (Bits(t._m), t._type, t._dirty, t._auto_normalize)


class Scene:
    """What a build function makes (with ``cls`` as the interpolator class) and what is recorded per frame."""

    def __init__(self, cls, seed: int, universe) -> None:
        self.cls = cls
        self.rng = np.random.default_rng(seed)
        self.universe = universe
        self.tgs: list = []  # TransformGroups recorded each frame
        self.groups: list = []  # nodes whose getBounds() is recorded
        self.leaves: list = []  # nodes whose local-to-vworld is recorded
        self.behaviors: list = []  # behaviors whose wakeup condition / enable is recorded
        self.log: list = []  # what user behaviors saw, in order
        self.hooks: dict = {}  # frame index -> callables run after the clock is set, before the frame
        self.every_frame: list = []  # callables run before every frame (after the hooks)
        self.bounds_every = 1  # record getBounds() every n frames (bounds reads validate the caches)

    # building blocks
    def tg(self, name, transform=None, write=True, parent=None, probe=True) -> TransformGroup:
        tg = TransformGroup(transform) if transform is not None else TransformGroup()
        tg.setName(name)
        for cap in (TransformGroup.ALLOW_TRANSFORM_READ, Node.ALLOW_BOUNDS_READ, Node.ALLOW_LOCAL_TO_VWORLD_READ,
                    Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE):
            tg.setCapability(cap)
        if write:
            tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        if parent is not None:
            parent.addChild(tg)
        if probe:
            self.tgs.append(tg)
        return tg

    def spin(self, name, target, alpha, axis=None, lo=0.0, hi=float(np.float32(TWO_PI)), interval=5,
             bounds=EVERYWHERE, parent=None):
        cls = self.cls
        if _MIX_POSITIONS[0] and len(self.behaviors) % 3 == 1:
            cls = PositionInterpolator if cls is RotationInterpolator else OneByOnePosition
        interp = cls(alpha, target, axis, lo, hi)
        interp.setName(name)
        interp.setSchedulingInterval(interval)
        if bounds is not None:
            interp.setSchedulingBounds(bounds)
        if parent is not None:
            parent.addChild(interp)
        self.behaviors.append(interp)
        return interp

    def branch(self, name, parent=None) -> BranchGroup:
        bg = BranchGroup()
        bg.setName(name)
        for cap in (BranchGroup.ALLOW_DETACH, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE,
                    Node.ALLOW_BOUNDS_READ):
            bg.setCapability(cap)
        if parent is not None:
            parent.addChild(bg)
        return bg

    def at(self, frame: int, action) -> None:
        self.hooks.setdefault(frame, []).append(action)

    def record(self, ran, frame: int) -> dict:
        out = {"ran": [b.getName() for b in ran]}
        for tg in self.tgs:
            t = tg._transform
            out["tg " + tg.getName()] = (*transform_state(t), tg.revision, tg._transform_serial,
                                         Transform3D(t).getType())
        if frame % self.bounds_every == 0:
            for node in self.groups:
                out["bounds " + node.getName()] = bounds_key(node.getBounds())
        for node in self.leaves:
            out["l2v " + node.getName()] = Bits(node._local_to_vworld_matrix())
        for b in self.behaviors:
            out["wake " + b.getName()] = (wake_kind(b), b.getEnable())
        out["log"], self.log[:] = list(self.log), []
        return out


def make_universe(vp=(0.0, 0.0, 2.41), radius=None):
    universe = SimpleUniverse(offscreen_canvas((8, 8)))
    platform = universe.getViewingPlatform()
    place = Transform3D()
    place.setTranslation(Vector3d(*vp))
    platform.getViewPlatformTransform().setTransform(place)
    if radius is not None:
        platform.getViewPlatform().setActivationRadius(radius)
    return universe


def run(build, cls, times, seed=7, vp=(0.0, 0.0, 2.41), radius=None):
    """Build with ``cls``, make live, run a frame at each time; (per-frame records, batch sizes)."""
    universe = make_universe(vp, radius)
    scene = Scene(cls, seed, universe)
    root = build(scene)
    universe.addBranchGraph(root)
    clock = universe.get_clock()
    frames, batched = [], []
    try:
        for i, t in enumerate(times):
            clock.set_time(t)
            for action in scene.hooks.get(i, ()):
                action()
            for action in scene.every_frame:
                action()
            ran = universe.process_behaviors()
            batch = universe._scheduler._batch
            batched.append(0 if batch is None else len(batch.members))
            frames.append(scene.record(ran, i))
    finally:
        universe.cleanup()
    return frames, batched


def assert_same(build, times, *, min_batched=1, seed=7, vp=(0.0, 0.0, 2.41), radius=None):
    """The batched run and the one-by-one run give the same records at every frame."""
    got, batched = run(build, RotationInterpolator, times, seed, vp, radius)
    want, reference = run(build, OneByOne, times, seed, vp, radius)
    assert not any(reference), "OneByOne must never be batched"
    assert max(batched) >= min_batched, f"the fast path was not taken enough: batch sizes {batched}"
    differing = [(i, [k for k in w if g.get(k) != w[k]]) for i, (g, w) in enumerate(zip(got, want)) if g != w]
    if differing:
        i, keys = differing[0]
        first = keys[0]
        later = {}
        for frame, ks in differing:
            for k in ks:
                later.setdefault(k, frame)
        pytest.fail(
            f"frame {i} (t={times[i]} ms, batch size {batched[i]}): {first}:\n"
            f"  batched:    {got[i][first]!r}\n  one by one: {want[i][first]!r}\n"
            f"  ({len(keys)} keys differ in this frame: {keys[:8]}; {len(differing)} of {len(times)} frames "
            f"differ; first frame per key: {dict(list(later.items())[:12])})"
        )
    return batched


def frame_times(rng, n, start=0.0):
    """Irregular frame times: repeats (same time twice), small and big steps, fractions of a ms."""
    steps = rng.choice([0.0, 1.0, 7.0, 16.0, 16.6, 40.0, 40.0, 40.0, 123.0, 333.0, 0.25], size=n)
    return (start + np.cumsum(steps)).tolist()


# -- random parameters ----------------------------------------------------------------------------------
def random_axis(rng) -> Transform3D | None:
    kind = int(rng.integers(0, 8))
    t = Transform3D()
    if kind == 0:
        return None
    if kind == 1:
        return t  # an explicit identity
    if kind == 2:
        v = rng.normal(size=3)
        t.set(AxisAngle4d(*(v / np.linalg.norm(v)), float(rng.uniform(-7, 7))))
    elif kind == 3:
        t.setTranslation(Vector3d(*rng.uniform(-5, 5, size=3)))
    elif kind == 4:
        t.setScale(float(rng.choice([0.5, 2.0, 3.7, 1e-3])))
    elif kind == 5:
        t.rotX(float(rng.uniform(-4, 4)))
        other = Transform3D()
        other.rotZ(float(rng.uniform(-4, 4)))
        t.mul(other)
        t.setTranslation(Vector3d(*rng.uniform(-3, 3, size=3)))
    elif kind == 6:
        t.rotZ(float(rng.choice([math.pi / 2, math.pi, -math.pi / 2])))  # exact-looking quarter turns
    else:
        rot, scale, move = Transform3D(), Transform3D(), Transform3D()
        rot.rotY(float(rng.uniform(-4, 4)))
        scale.setScale(float(rng.uniform(0.2, 4.0)))
        move.setTranslation(Vector3d(*rng.uniform(-2, 2, size=3)))
        t.mul(move, rot)
        t.mul(scale)
    return t


ANGLES = [0.0, -0.0, math.pi, -math.pi, TWO_PI, -TWO_PI, 7.5, -12.25, 1e6, -1e6, 3e-8, 1e-300, 123456.789]


def random_angles(rng):
    pick = lambda: float(rng.choice(ANGLES)) if rng.random() < 0.5 else float(rng.uniform(-20, 20))  # noqa: E731
    return pick(), pick()


def random_alpha(rng) -> Alpha:
    kind = int(rng.integers(0, 6))
    if kind == 0:
        return Alpha(-1, int(rng.choice([500, 1000, 4000, 777])))
    if kind == 1:
        return Alpha(int(rng.choice([-1, 1, 2, 3])), int(rng.choice([0, 40, 250])), int(rng.choice([0, 100])),
                     int(rng.choice([300, 1000, 2500])), int(rng.choice([0, 100, 200])), int(rng.choice([0, 150])))
    mode = int(rng.choice([Alpha.INCREASING_ENABLE, Alpha.DECREASING_ENABLE,
                           Alpha.INCREASING_ENABLE | Alpha.DECREASING_ENABLE]))
    loops = int(rng.choice([-1, -1, 1, 2, 3]))
    alpha = Alpha(loops, mode, int(rng.choice([0, 0, 60, 400])), int(rng.choice([0, 0, 30, 500])),
                  int(rng.choice([200, 700, 1500])), int(rng.choice([0, 50, 300, 2000])),
                  int(rng.choice([0, 0, 100, 400])), int(rng.choice([200, 900, 1300])),
                  int(rng.choice([0, 80, 450])), int(rng.choice([0, 0, 120, 350])))
    if kind == 5:
        alpha.setStartTime(int(rng.choice([0, 150, 1200])))
    return alpha


def random_spinners(scene, n, parent, *, shared=0, intervals=(0, 3, 5, 5, 9), cubes=False):
    """``n`` targets under ``parent``, each spun by an interpolator of random axis / angles / Alpha."""
    rng = scene.rng
    alphas = [random_alpha(rng) for _ in range(max(shared, 1))]
    spinners = []
    for i in range(n):
        target = scene.tg(f"t{i}", parent=parent)
        if cubes:
            target.addChild(ColorCube(0.05))
        alpha = alphas[int(rng.integers(0, len(alphas)))] if shared else random_alpha(rng)
        lo, hi = random_angles(rng)
        interval = int(rng.choice(intervals))
        spinners.append(scene.spin(f"r{i}", target, alpha, random_axis(rng), lo, hi, interval, parent=parent))
    return spinners


# == 1. parameters =====================================================================================
@pytest.mark.parametrize("seed", [1, 2, 3, 4])
def test_random_axes_angles_and_alphas(seed):
    def build(scene):
        root = scene.branch("root")
        random_spinners(scene, 24, root)
        return root

    times = frame_times(np.random.default_rng(seed + 100), 150)
    assert_same(build, times, seed=seed, min_batched=10)


def test_shared_alphas_and_every_interval():
    def build(scene):
        root = scene.branch("root")
        random_spinners(scene, 30, root, shared=4, intervals=tuple(range(10)))
        return root

    assert_same(build, frame_times(np.random.default_rng(5), 120), seed=11, min_batched=10)


def test_default_constructor_interpolators_on_a_regular_clock():
    def build(scene):
        root = scene.branch("root")
        for i in range(12):
            target = scene.tg(f"t{i}", parent=root)
            interp = scene.cls(Alpha(-1, 1000 + 250 * i), target)
            interp.setName(f"r{i}")
            interp.setSchedulingBounds(EVERYWHERE)
            root.addChild(interp)
            scene.behaviors.append(interp)
        return root

    assert_same(build, [40.0 * i for i in range(100)], min_batched=12)


def test_every_alpha_mode_with_ramps_delays_and_finite_loops():
    def build(scene):
        root = scene.branch("root")
        inc, dec, both = Alpha.INCREASING_ENABLE, Alpha.DECREASING_ENABLE, Alpha.INCREASING_ENABLE | Alpha.DECREASING_ENABLE
        alphas = [
            Alpha(1, 400),  # finishes at 400 ms
            Alpha(2, inc, 100, 50, 300, 100, 80, 0, 0, 0),  # trigger + phase, ramp, at-one, 2 loops
            Alpha(1, dec, 0, 0, 0, 0, 0, 500, 200, 100),  # decreasing only, finishes
            Alpha(3, both, 30, 20, 200, 50, 40, 250, 60, 70),  # both, finishes mid-run
            Alpha(-1, both, 0, 0, 300, 150, 0, 300, 150, 0),  # ramps only
            Alpha(-1, both, 0, 0, 0, 0, 100, 400, 0, 0),  # zero increasing with at-one: NaN at boundaries
            Alpha(-1, dec, 200, 0, 0, 0, 0, 300, 0, 50),
            Alpha(2, inc, 0, 0, 250, 500, 0, 0, 0, 0),  # ramp longer than half: clamped
            Alpha(1, both, 900, 0, 100, 0, 100, 100, 0, 100),  # triggered late
            Alpha(-1, inc, 0, 0, 1, 0, 0, 0, 0, 0),  # 1 ms period
        ]
        for i, alpha in enumerate(alphas):
            target = scene.tg(f"t{i}", parent=root)
            lo, hi = random_angles(scene.rng)
            scene.spin(f"r{i}", target, alpha, random_axis(scene.rng), lo, hi, interval=i % 10, parent=root)
        return root

    times = frame_times(np.random.default_rng(9), 160)
    assert_same(build, times, min_batched=5)


def test_non_finite_angles_and_nan_alpha_values():
    def build(scene):
        root = scene.branch("root")
        nan_alpha = Alpha(-1, Alpha.INCREASING_ENABLE | Alpha.DECREASING_ENABLE, 0, 0, 0, 0, 100, 300, 0, 0)
        cases = [(0.0, float("inf"), Alpha(-1, 1000)), (float("-inf"), 1.0, Alpha(-1, 700)),
                 (float("nan"), 0.0, Alpha(-1, 900)), (0.0, 3.4e38, Alpha(-1, 500)),
                 (0.0, 1.0, nan_alpha), (1e6, -1e6, nan_alpha), (0.0, TWO_PI, Alpha(-1, 1000))]
        for i, (lo, hi, alpha) in enumerate(cases):
            scene.spin(f"r{i}", scene.tg(f"t{i}", parent=root), alpha, None, lo, hi, interval=5, parent=root)
        return root

    times = [0.0, 0.0, 100.0, 100.0, 300.0, 400.0, 400.0, 401.0, 700.0, 800.0, 1000.0, 1200.0, 1400.0, 1700.0]
    with pytest.warns(BehaviorWarning, match="non-affine transform"):  # NaN matrices: setTransform refuses them
        assert_same(build, times, min_batched=1)


def test_paused_then_resumed_alphas():
    def build(scene):
        root = scene.branch("root")
        spinners = random_spinners(scene, 10, root, shared=3)
        alphas = []
        for s in spinners:
            if all(a is not s.getAlpha() for a in alphas):
                alphas.append(s.getAlpha())
        scene.at(10, alphas[0].pause)
        scene.at(20, alphas[1].pause)
        scene.at(30, alphas[0].resume)
        scene.at(31, alphas[2].pause)
        scene.at(45, alphas[1].resume)
        scene.at(46, alphas[2].resume)
        scene.at(60, lambda: alphas[0].pause(7000))
        scene.at(70, lambda: alphas[0].resume(7500))
        return root

    assert_same(build, frame_times(np.random.default_rng(3), 90), min_batched=3)


def test_alpha_setters_between_frames():
    def build(scene):
        root = scene.branch("root")
        spinners = random_spinners(scene, 8, root, shared=2)
        a = spinners[0].getAlpha()
        scene.at(10, lambda: a.setIncreasingAlphaDuration(2000))
        scene.at(20, lambda: a.setLoopCount(1))
        scene.at(40, lambda: a.setLoopCount(-1))
        scene.at(50, lambda: a.setMode(Alpha.DECREASING_ENABLE))
        scene.at(60, lambda: a.setStartTime(3000))
        scene.at(70, lambda: spinners[3].setAlpha(Alpha(-1, 333)))
        scene.at(80, lambda: spinners[4].setAlpha(None))
        scene.at(90, lambda: spinners[4].setAlpha(a))
        return root

    assert_same(build, frame_times(np.random.default_rng(4), 110), min_batched=3)


# == 2. user behaviors during the frame ==================================================================
class Reader(Behavior):
    """Reads targets' transforms each frame (Java style) and logs what it saw."""

    def __init__(self, scene, name, targets, interval):
        super().__init__()
        self.scene, self.targets = scene, targets
        self.setName(name)
        self.setSchedulingInterval(interval)
        self.setSchedulingBounds(EVERYWHERE)

    def initialize(self):
        self.wakeupOn(WakeupOnElapsedFrames(0))

    def processStimulus(self, criteria):
        t = Transform3D()
        for tg in self.targets:
            tg.getTransform(t)
            self.scene.log.append((self.getName(), tg.getName(), *transform_state(t), t.getType(),
                                   tg.revision, Bits(t.getScale() if hasattr(t, "getScale") else 0.0)))
        self.wakeupOn(WakeupOnElapsedFrames(0))


class Script(Behavior):
    """Runs ``actions[frame]`` (callables) in its processStimulus at that frame count of its own."""

    def __init__(self, scene, name, interval, actions):
        super().__init__()
        self.scene, self.actions, self.count = scene, actions, 0
        self.setName(name)
        self.setSchedulingInterval(interval)
        self.setSchedulingBounds(EVERYWHERE)

    def initialize(self):
        self.wakeupOn(WakeupOnElapsedFrames(0))

    def processStimulus(self, criteria):
        for action in self.actions.get(self.count, ()):
            result = action()
            self.scene.log.append((self.getName(), self.count, repr(result) if result is not None else None))
        self.count += 1
        self.wakeupOn(WakeupOnElapsedFrames(0))


@pytest.mark.parametrize("reader_interval", [0, 4, 5, 6, 9])
def test_user_behaviors_read_batched_targets_mid_frame(reader_interval):
    def build(scene):
        root = scene.branch("root")
        spinners = random_spinners(scene, 12, root, intervals=(3, 4, 5, 6, 7))
        targets = [s.getTarget() for s in spinners]
        root.addChild(Reader(scene, "reader a", targets, reader_interval))
        root.addChild(Reader(scene, "reader b", targets[::3], 5))
        return root

    assert_same(build, frame_times(np.random.default_rng(reader_interval), 60), min_batched=4)


def _changes(scene, spinners, other_target, disable=True):
    s = spinners
    tilted = Transform3D()
    tilted.rotX(0.9)
    moved = Transform3D()
    moved.setTranslation(Vector3d(1.0, -2.0, 0.5))
    fresh = Alpha(-1, 1234)
    return {
        3: [lambda: s[5].setAlpha(fresh)],
        5: [lambda: s[6].setMinimumAngle(-2.5)],
        7: [lambda: s[7].setEnable(False)] if disable else [],
        9: [lambda: s[8].setTransformAxis(tilted)],
        11: [lambda: s[9].getAlpha().pause()],
        13: [lambda: s[7].setEnable(True), lambda: s[9].getAlpha().resume()] if disable else [
            lambda: s[9].getAlpha().resume()],
        15: [lambda: s[6].setMaximumAngle(1e6)],
        17: [lambda: s[10].setTarget(other_target)],
        19: [lambda: s[8].setTransformAxis(moved), lambda: s[5].setSchedulingInterval(0)],
        21: [lambda: s[11].setSchedulingBounds(BoundingSphere(Point3d(100.0, 0, 0), 1.0))],
        23: [lambda: s[11].setSchedulingBounds(EVERYWHERE)],
        25: [lambda: s[4].getTarget().setTransform(moved)],
        27: [lambda: s[3].getAlpha().setStartTime(250)],
        29: [lambda: s[2].setSchedulingInterval(9)],
        31: [lambda: s[1].setAlpha(Alpha(1, 200))],
    }


@pytest.mark.parametrize("disable", [False, True], ids=["no setEnable", "with setEnable"])
@pytest.mark.parametrize("script_interval", [0, 5, 9])
def test_user_behavior_changes_interpolators_mid_frame(script_interval, disable):
    def build(scene):
        root = scene.branch("root")
        spinners = random_spinners(scene, 12, root, intervals=(2, 5, 5, 8))
        spare = scene.tg("spare", parent=root)
        root.addChild(Script(scene, "script", script_interval, _changes(scene, spinners, spare, disable)))
        root.addChild(Reader(scene, "reader", [s.getTarget() for s in spinners] + [spare], 5))
        return root

    assert_same(build, frame_times(np.random.default_rng(20 + script_interval), 45), min_batched=6)


def test_changes_between_frames():
    def build(scene):
        root = scene.branch("root")
        spinners = random_spinners(scene, 12, root, intervals=(2, 5, 5, 8))
        spare = scene.tg("spare", parent=root)
        for frame, actions in _changes(scene, spinners, spare).items():
            for action in actions:
                scene.at(frame, action)
        return root

    assert_same(build, frame_times(np.random.default_rng(30), 45), min_batched=6)


@pytest.mark.parametrize("script_interval", [0, 5, 9])
def test_user_behavior_detaches_and_attaches_branches_mid_frame(script_interval):
    def build(scene):
        root = scene.branch("root")
        left = scene.branch("left", root)
        right = scene.branch("right", root)
        random_spinners(scene, 6, left, intervals=(1, 5, 8))
        extra = scene.branch("extra")
        moving = scene.tg("moving", parent=extra)
        scene.spin("extra spin", moving, Alpha(-1, 800), None, 0.0, 3.0, 5, parent=extra)
        late = scene.branch("late")
        late_tg = scene.tg("late tg", parent=late)
        scene.spin("late spin", late_tg, Alpha(-1, 1500), random_axis(scene.rng), -1.0, 4.0, 7, parent=late)
        under = scene.tg("under", parent=right)
        nested = scene.branch("nested")
        inner = scene.tg("inner", parent=nested)
        scene.spin("inner spin", inner, Alpha(-1, 600), None, 0.0, 6.0, 2, parent=nested)
        actions = {
            2: [lambda: root.addChild(extra)],
            5: [lambda: left.detach()],
            8: [lambda: root.addChild(left), lambda: root.addChild(late)],
            11: [lambda: extra.detach(), lambda: under.addChild(nested)],
            14: [lambda: late.detach(), lambda: root.addChild(extra)],
            17: [lambda: nested.detach(), lambda: left.detach()],
            20: [lambda: right.addChild(nested), lambda: root.addChild(late)],
        }
        root.addChild(Script(scene, "script", script_interval, actions))
        root.addChild(Reader(scene, "reader", [moving, late_tg, inner], 6))
        return root

    assert_same(build, frame_times(np.random.default_rng(40 + script_interval), 30), min_batched=4)


def test_run_lists_with_many_user_behaviors_between_batched_ones():
    def build(scene):
        root = scene.branch("root")
        spinners = random_spinners(scene, 20, root, intervals=tuple(range(10)))
        for k in range(10):
            root.addChild(Reader(scene, f"reader {k}", [spinners[k].getTarget()], k))
        return root

    assert_same(build, frame_times(np.random.default_rng(50), 40), min_batched=10)


def test_a_raising_user_behavior_between_batched_ones():
    class Raiser(Behavior):
        def __init__(self, scene, n):
            super().__init__()
            self.scene, self.n = scene, n
            self.setName("raiser")
            self.setSchedulingInterval(5)
            self.setSchedulingBounds(EVERYWHERE)

        def initialize(self):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def processStimulus(self, criteria):
            self.n += 1
            self.wakeupOn(WakeupOnElapsedFrames(0))
            if self.n % 4 == 0:
                raise RuntimeError("every fourth frame")

    def build(scene):
        root = scene.branch("root")
        random_spinners(scene, 6, root, intervals=(5,))
        root.addChild(Raiser(scene, 0))
        return root

    with pytest.warns(Warning):
        assert_same(build, frame_times(np.random.default_rng(51), 20), min_batched=4)


def test_set_enable_false_mid_frame_on_an_interpolator_due_later_in_the_frame():
    """Minimal: a user behavior (interval 0) disables an interpolator (interval 5) already chosen for the frame."""

    def build(scene):
        root = scene.branch("root")
        target = scene.tg("t", parent=root)
        spin = scene.spin("r", target, Alpha(-1, 1000), None, 0.0, TWO_PI, 5, parent=root)
        root.addChild(Script(scene, "script", 0, {2: [lambda: spin.setEnable(False)]}))
        return root

    assert_same(build, [0.0, 100.0, 200.0, 300.0, 400.0])


def test_targets_out_of_the_graph_shared_targets_and_refused_targets():
    def build(scene):
        root = scene.branch("root")
        loose = scene.tg("never live")  # never in a graph: written all the same
        scene.spin("loose spin", loose, Alpha(-1, 900), random_axis(scene.rng), -1.0, 3.0, 5, parent=root)
        holder = scene.branch("holder", root)
        leaving = scene.tg("leaving", parent=holder)  # detached later, its interpolator stays live
        scene.spin("leaving spin", leaving, Alpha(-1, 1100), None, 0.0, 4.0, 5, parent=root)
        shared = scene.tg("shared", parent=root)  # two interpolators on one target: both one by one
        scene.spin("shared a", shared, Alpha(-1, 700), None, 0.0, 1.0, 3, parent=root)
        scene.spin("shared b", shared, Alpha(-1, 1300), None, 0.0, -2.0, 6, parent=root)
        locked = scene.tg("locked", write=False, parent=root)  # no ALLOW_TRANSFORM_WRITE: the error each frame
        scene.spin("locked spin", locked, Alpha(-1, 500), None, 0.0, 1.0, 5, parent=root)
        random_spinners(scene, 6, root)
        scene.at(10, holder.detach)
        scene.at(20, lambda: root.addChild(holder))
        return root

    with pytest.warns(Warning):
        assert_same(build, frame_times(np.random.default_rng(55), 30), min_batched=3)


def test_compiled_branch():
    def build(scene):
        root = scene.branch("root")
        random_spinners(scene, 10, root, cubes=True)
        root.compile()
        return root

    assert_same(build, frame_times(np.random.default_rng(56), 40), min_batched=3)


def test_user_set_transform_on_batched_targets_and_plateaus():
    """A user's setTransform on a batched target stays while the Alpha value does not change (at-one)."""

    def build(scene):
        root = scene.branch("root")
        inc = Alpha.INCREASING_ENABLE
        targets = []
        for i in range(4):
            target = scene.tg(f"t{i}", parent=root)
            targets.append(target)
            scene.spin(f"r{i}", target, Alpha(-1, inc, 0, 0, 200, 0, 300, 0, 0, 0), random_axis(scene.rng),
                       0.0, 2.0, 5, parent=root)
        odd = Transform3D()
        odd.set(2.0, Vector3d(1.0, 2.0, 3.0))
        other = Transform3D()
        other.rotZ(0.5)
        root.addChild(Script(scene, "before", 0, {k: [lambda k=k: targets[k % 4].setTransform(odd)]
                                                  for k in range(0, 40, 3)}))
        root.addChild(Script(scene, "after", 9, {k: [lambda k=k: targets[(k + 1) % 4].setTransform(other)]
                                                 for k in range(1, 40, 4)}))
        root.addChild(Reader(scene, "reader", targets, 6))
        return root

    assert_same(build, [25.0 * i for i in range(40)], min_batched=2)


def test_spinning_view_platform():
    """The ViewPlatform's own TransformGroup is a batched target: the activation sphere moves each frame."""

    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        vp_tg = scene.universe.getViewingPlatform().getViewPlatformTransform()
        vp_tg.setName("vp tg")
        scene.tgs.append(vp_tg)
        turn = Transform3D()
        turn.setTranslation(Vector3d(0.0, 0.0, 3.0))  # the platform turns on a circle of radius 3 about y
        scene.spin("vp spin", vp_tg, Alpha(-1, 1600), turn, 0.0, TWO_PI, 0, parent=root)
        for i in range(16):
            place = Transform3D()
            angle = TWO_PI * i / 16
            place.setTranslation(Vector3d(3.0 * math.sin(angle), 0.0, 3.0 * math.cos(angle)))
            holder = scene.tg(f"place{i}", place, write=False, parent=root)
            target = scene.tg(f"t{i}", parent=holder)
            scene.spin(f"r{i}", target, random_alpha(rng), random_axis(rng), *random_angles(rng),
                       int(rng.integers(0, 10)), bounds=BoundingSphere(Point3d(0, 0, 0), 0.3), parent=holder)
        return root

    assert_same(build, [20.0 * i for i in range(120)], radius=0.8, min_batched=5)


# == 3. activation ========================================================================================
def test_activation_radius_some_in_some_out():
    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        for i in range(30):
            place = Transform3D()
            place.setTranslation(Vector3d(*rng.uniform(-12, 12, size=3)))
            holder = scene.tg(f"place{i}", place, write=False, parent=root)
            target = scene.tg(f"t{i}", parent=holder)
            radius = float(rng.choice([0.1, 1.0, 3.0]))
            center = Point3d(*rng.uniform(-2, 2, size=3))
            lo, hi = random_angles(rng)
            scene.spin(f"r{i}", target, random_alpha(rng), random_axis(rng), lo, hi, int(rng.integers(0, 10)),
                       bounds=BoundingSphere(center, radius), parent=holder)
        return root

    assert_same(build, frame_times(np.random.default_rng(60), 60), vp=(1.0, -0.5, 2.0), radius=7.0, min_batched=20)


@pytest.mark.parametrize("seed", [61, 62])
def test_behaviors_under_their_own_spinning_targets_flip_activation(seed):
    """Off-centre scheduling spheres below the targets they spin: activation flips as they turn."""

    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        orbit = scene.tg("orbit", parent=root)
        # the orbit keeps turning (its interpolator sits at the origin, always active)
        scene.spin("orbit spin", orbit, Alpha(-1, 3000), None, 0.0, TWO_PI, 1, parent=root)
        for i in range(12):
            arm = Transform3D()
            arm.setTranslation(Vector3d(float(rng.uniform(2, 5)), 0.0, 0.0))
            holder = scene.tg(f"arm{i}", arm, write=False, parent=orbit)
            target = scene.tg(f"t{i}", parent=holder)
            lo, hi = random_angles(rng)
            center = Point3d(float(rng.uniform(1, 4)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)))
            scene.spin(f"r{i}", target, Alpha(-1, int(rng.choice([700, 1100, 1900]))), random_axis(rng), lo, hi,
                       int(rng.integers(0, 10)), bounds=BoundingSphere(center, float(rng.uniform(0.2, 1.0))),
                       parent=target)
            probe = Group()
            probe.setName(f"probe{i}")
            target.addChild(probe)
            scene.leaves.append(probe)
        # one under its own target, alone: once it turns out of reach it stays out
        alone = scene.tg("alone", parent=root)
        scene.spin("alone spin", alone, Alpha(-1, 2000), None, 0.0, TWO_PI, 5,
                   bounds=BoundingSphere(Point3d(4.0, 0.0, 0.0), 0.5), parent=alone)
        return root

    times = [16.0 * i for i in range(200)]
    assert_same(build, times, seed=seed, vp=(4.0, 0.0, 0.0), radius=2.0, min_batched=5)


def test_behaviors_under_switches():
    def build(scene):
        root = scene.branch("root")
        switches = []
        for k in range(3):
            sw = Switch(Switch.CHILD_ALL if k == 0 else 0)
            sw.setName(f"switch{k}")
            sw.setCapability(Switch.ALLOW_SWITCH_WRITE)
            root.addChild(sw)
            switches.append(sw)
            for j in range(3):
                group = Group()
                sw.addChild(group)
                target = scene.tg(f"t{k}.{j}", parent=group)
                lo, hi = random_angles(scene.rng)
                scene.spin(f"r{k}.{j}", target, random_alpha(scene.rng), random_axis(scene.rng), lo, hi,
                           int(scene.rng.integers(0, 10)), parent=group)
        # targets under a switch, interpolators outside it (activation does not depend on the target's switch)
        outside = Switch(Switch.CHILD_NONE)
        outside.setName("outside")
        outside.setCapability(Switch.ALLOW_SWITCH_WRITE)
        root.addChild(outside)
        hidden = scene.tg("hidden", parent=outside)
        scene.spin("hidden spin", hidden, Alpha(-1, 500), None, 0.0, 2.0, 5, parent=root)
        scene.at(10, lambda: switches[1].setWhichChild(2))
        scene.at(20, lambda: switches[0].setWhichChild(Switch.CHILD_NONE))
        scene.at(30, lambda: switches[2].setWhichChild(Switch.CHILD_ALL))
        scene.at(35, lambda: switches[0].setChildMask(_mask(0b101)))
        scene.at(40, lambda: switches[0].setWhichChild(Switch.CHILD_MASK))
        root.addChild(Script(scene, "flipper", 3, {
            15: [lambda: switches[2].setWhichChild(1)],
            25: [lambda: switches[1].setWhichChild(Switch.CHILD_NONE)],
            45: [lambda: switches[0].setWhichChild(Switch.CHILD_ALL)],
        }))
        return root

    assert_same(build, frame_times(np.random.default_rng(70), 55), min_batched=3)


def _mask(bits: int) -> BitSet:
    mask = BitSet()
    for i in range(bits.bit_length()):
        if bits >> i & 1:
            mask.set(i)
    return mask


def test_bounding_box_and_bounding_leaf_scheduling_regions():
    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        mover = scene.tg("mover", parent=root)
        scene.spin("mover spin", mover, Alpha(-1, 2500), None, 0.0, TWO_PI, 0, parent=root)
        leaf_near = BoundingLeaf(BoundingSphere(Point3d(0.0, 0.0, 0.0), 1.0))
        leaf_far = BoundingLeaf(BoundingBox(Point3d(3.0, -0.5, -0.5), Point3d(4.0, 0.5, 0.5)))
        root.addChild(leaf_near)
        mover.addChild(leaf_far)  # moves with the mover: in and out of reach
        for i in range(16):
            place = Transform3D()
            place.setTranslation(Vector3d(*rng.uniform(-4, 4, size=3)))
            holder = scene.tg(f"place{i}", place, write=False, parent=mover if i % 2 else root)
            target = scene.tg(f"t{i}", parent=holder)
            lo, hi = random_angles(rng)
            kind = i % 4
            bounds = None
            if kind == 0:
                low = rng.uniform(-1.5, 0, size=3)
                bounds = BoundingBox(Point3d(*low), Point3d(*(low + rng.uniform(0.1, 1.5, size=3))))
            elif kind == 3:
                bounds = BoundingSphere(Point3d(*rng.uniform(-1, 1, size=3)), float(rng.uniform(0.1, 2.0)))
            interp = scene.spin(f"r{i}", target, random_alpha(rng), random_axis(rng), lo, hi,
                                int(rng.integers(0, 10)), bounds=bounds if bounds is not None else EVERYWHERE,
                                parent=target if i % 3 == 0 else holder)
            if kind == 1:
                interp.setSchedulingBoundingLeaf(leaf_near)
            elif kind == 2:
                interp.setSchedulingBoundingLeaf(leaf_far)
        return root

    assert_same(build, [20.0 * i for i in range(150)], vp=(3.5, 0.0, 0.0), radius=1.5, min_batched=3)


def test_view_platform_moves_and_activation_radius_changes():
    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        for i in range(20):
            place = Transform3D()
            place.setTranslation(Vector3d(float(i) - 10.0, 0.0, 0.0))
            holder = scene.tg(f"place{i}", place, write=False, parent=root)
            target = scene.tg(f"t{i}", parent=holder)
            lo, hi = random_angles(rng)
            scene.spin(f"r{i}", target, random_alpha(rng), None, lo, hi, 5,
                       bounds=BoundingSphere(Point3d(0.0, 0.0, 0.0), 0.4), parent=holder)
        platform = scene.universe.getViewingPlatform()

        def move(x):
            t = Transform3D()
            t.setTranslation(Vector3d(x, 0.0, 0.0))
            platform.getViewPlatformTransform().setTransform(t)

        for k in range(0, 60, 3):
            scene.at(k, lambda x=k / 3.0 - 10.0: move(x))
        scene.at(30, lambda: platform.getViewPlatform().setActivationRadius(4.0))
        scene.at(45, lambda: platform.getViewPlatform().setActivationRadius(0.0))
        return root

    assert_same(build, frame_times(np.random.default_rng(80), 60), radius=1.0, min_batched=5)


# == 4. transform-change wakeups, revisions, bounds ======================================================
class TransformWatcher(Behavior):
    def __init__(self, scene, name, tg, interval):
        super().__init__()
        self.scene, self.tg = scene, tg
        self.setName(name)
        self.setSchedulingInterval(interval)
        self.setSchedulingBounds(EVERYWHERE)

    def initialize(self):
        self.wakeupOn(WakeupOnTransformChange(self.tg))

    def processStimulus(self, criteria):
        t = Transform3D()
        self.tg.getTransform(t)
        self.scene.log.append((self.getName(), Bits(t._m), self.tg.revision))
        self.wakeupOn(WakeupOnTransformChange(self.tg))


def test_transform_change_wakeups_and_revisions():
    def build(scene):
        root = scene.branch("root")
        inc = Alpha.INCREASING_ENABLE
        alphas = [Alpha(-1, 1000), Alpha(1, 500),  # finishes: the changes stop
                  Alpha(-1, inc, 0, 0, 400, 0, 400, 0, 0, 0),  # at-one plateaus: no change while at one
                  Alpha(-1, 2000)]
        for i, alpha in enumerate(alphas):
            target = scene.tg(f"t{i}", parent=root)
            scene.spin(f"r{i}", target, alpha, random_axis(scene.rng), 0.0, 5.0, 5, parent=root)
            root.addChild(TransformWatcher(scene, f"watch{i} early", target, 0))
            root.addChild(TransformWatcher(scene, f"watch{i} late", target, 9))
        pause_alpha = alphas[3]
        scene.at(30, pause_alpha.pause)
        scene.at(40, pause_alpha.resume)
        return root

    times = [0.0, 0.0, 10.0] + frame_times(np.random.default_rng(90), 60, start=10.0)
    assert_same(build, times, min_batched=2)


@pytest.mark.parametrize("bounds_every", [1, 3, 1000])
def test_bounds_of_ancestors_follow_the_targets(bounds_every):
    def build(scene):
        scene.bounds_every = bounds_every
        root = scene.branch("root")
        scene.groups.append(root)
        rng = scene.rng
        top = scene.tg("top", write=False, parent=root)
        scene.groups.append(top)
        for i in range(8):
            place = Transform3D()
            place.setTranslation(Vector3d(*rng.uniform(-3, 3, size=3)))
            holder = scene.tg(f"place{i}", place, write=False, parent=top)
            target = scene.tg(f"t{i}", parent=holder)
            cube = ColorCube(float(rng.uniform(0.05, 0.5)))
            cube.setName(f"cube{i}")
            cube.setCapability(Node.ALLOW_BOUNDS_READ)
            offset = Transform3D()
            offset.setTranslation(Vector3d(*rng.uniform(-1, 1, size=3)))
            off = scene.tg(f"off{i}", offset, write=False, parent=target)
            off.addChild(cube)
            scene.groups.extend([holder, target])
            lo, hi = random_angles(rng)
            scene.spin(f"r{i}", target, random_alpha(rng), random_axis(rng), lo, hi, int(rng.integers(0, 10)),
                       parent=holder)
        # a nested pair: spinning target inside a spinning target
        outer = scene.tg("outer", parent=top)
        inner = scene.tg("inner", parent=outer)
        inner.addChild(ColorCube(0.3))
        moved = Transform3D()
        moved.setTranslation(Vector3d(2.0, 0.0, 0.0))
        inner_place = scene.tg("inner place", moved, write=False, parent=inner)
        inner_place.addChild(ColorCube(0.1))
        scene.groups.extend([outer, inner])
        scene.spin("outer spin", outer, Alpha(-1, 3000), None, 0.0, TWO_PI, 5, parent=root)
        scene.spin("inner spin", inner, Alpha(-1, 700), random_axis(rng), 1.0, -4.0, 5, parent=outer)
        return root

    assert_same(build, frame_times(np.random.default_rng(100), 50), min_batched=5)


def test_bounds_reader_behavior_mid_frame():
    class BoundsReader(Behavior):
        def __init__(self, scene, nodes, interval):
            super().__init__()
            self.scene, self.nodes = scene, nodes
            self.setName(f"bounds reader {interval}")
            self.setSchedulingInterval(interval)
            self.setSchedulingBounds(EVERYWHERE)

        def initialize(self):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def processStimulus(self, criteria):
            for node in self.nodes:
                self.scene.log.append((self.getName(), node.getName(), bounds_key(node.getBounds())))
                t = Transform3D()
                node.getLocalToVworld(t)
                self.scene.log.append((self.getName(), node.getName(), Bits(t._m)))
            self.wakeupOn(WakeupOnElapsedFrames(0))

    def build(scene):
        root = scene.branch("root")
        watched = [root]
        for i in range(6):
            holder = scene.tg(f"holder{i}", write=False, parent=root)
            target = scene.tg(f"t{i}", parent=holder)
            cube = ColorCube(0.2)
            move = Transform3D()
            move.setTranslation(Vector3d(0.5 * i, 0.0, 0.3))
            off = scene.tg(f"off{i}", move, write=False, parent=target)
            off.addChild(cube)
            watched += [holder, target, off]
            scene.spin(f"r{i}", target, random_alpha(scene.rng), random_axis(scene.rng), -1.0, 2.0, (2 * i) % 10,
                       parent=holder)
        for interval in (0, 5, 9):
            root.addChild(BoundsReader(scene, watched, interval))
        return root

    assert_same(build, frame_times(np.random.default_rng(110), 30), min_batched=2)


def test_collision_movement_of_a_shape_under_a_batched_target():
    class Collider(Behavior):
        def __init__(self, scene, armed):
            super().__init__()
            self.scene, self.armed = scene, armed
            self.setName("collider")
            self.setSchedulingBounds(EVERYWHERE)

        def initialize(self):
            self.wakeupOn(WakeupOnCollisionMovement(self.armed))

        def processStimulus(self, criteria):
            self.scene.log.append(("collision", [type(c).__name__ for c in criteria]))
            self.wakeupOn(WakeupOnCollisionMovement(self.armed))

    def build(scene):
        root = scene.branch("root")
        spinning = scene.tg("spinning", parent=root)
        move = Transform3D()
        move.setTranslation(Vector3d(1.0, 0.0, 0.0))
        arm = scene.tg("arm", move, write=False, parent=spinning)
        armed = ColorCube(0.3)
        armed.setName("armed")
        arm.addChild(armed)
        root.addChild(ColorCube(0.5))
        scene.spin("spin", spinning, Alpha(-1, 2000), None, 0.0, TWO_PI, 5, parent=root)
        root.addChild(Collider(scene, armed))
        return root

    assert_same(build, [25.0 * i for i in range(80)], min_batched=1)


# == mixed: everything at once ==========================================================================
@pytest.mark.parametrize("disable", [False, True], ids=["no setEnable", "with setEnable"])
@pytest.mark.parametrize("seed", [200, 201])
def test_everything_at_once(seed, disable):
    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        scene.groups.append(root)
        scene.bounds_every = 2
        spinners = random_spinners(scene, 20, root, shared=5, intervals=tuple(range(10)), cubes=True)
        orbit = scene.tg("orbit", parent=root)
        scene.spin("orbit spin", orbit, Alpha(-1, 2200), None, 0.0, TWO_PI, 4, parent=root)
        for i in range(6):
            arm = Transform3D()
            arm.setTranslation(Vector3d(float(rng.uniform(1, 3)), 0.0, 0.0))
            holder = scene.tg(f"arm{i}", arm, write=False, parent=orbit)
            target = scene.tg(f"moon{i}", parent=holder)
            target.addChild(ColorCube(0.1))
            scene.spin(f"moon spin{i}", target, random_alpha(rng), random_axis(rng), *random_angles(rng),
                       int(rng.integers(0, 10)), bounds=BoundingSphere(Point3d(1.5, 0, 0), 0.7), parent=target)
        spare = scene.tg("spare", parent=root)
        root.addChild(Script(scene, "script", int(rng.integers(0, 10)), _changes(scene, spinners, spare, disable)))
        root.addChild(Reader(scene, "reader", [s.getTarget() for s in spinners[::2]], int(rng.integers(0, 10))))
        root.addChild(TransformWatcher(scene, "watch", spinners[0].getTarget(), 7))
        return root

    assert_same(build, frame_times(np.random.default_rng(seed), 80), seed=seed, vp=(2.0, 0.0, 0.0), radius=2.5,
                min_batched=10)
