"""The render seam below batched TransformGroups (``PosePlan``) gives what re-walking gives, bit for bit.

Batched RotationInterpolators write their targets into a PoseStore, and the
seam (:class:`~scenegraph.render.extract.SceneExtractor`) computes the worlds
below them with stacked numpy products (:mod:`scenegraph.render._pose_plan`).
A subclass that adds nothing (:class:`OneByOne`) is never batched: its targets
are written by ``setTransform`` and the seam re-walks their subtrees.  Each
test builds the same scene twice from the same seed (once with each class),
runs the frames (one universe after the other), syncs an extractor after each
frame (or every few frames) and compares the seam's items (keys by node name,
worlds bit for bit, visibility, lights, fog), the environment's lights and
the diffs; the GL tests compare rendered pixels.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    Alpha,
    AxisAngle4d,
    Appearance,
    Behavior,
    BoundingSphere,
    BranchGroup,
    Color3f,
    DirectionalLight,
    Group,
    Link,
    Material,
    Node,
    Point3d,
    PointLight,
    RotationInterpolator,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    Vector3d,
    Vector3f,
    WakeupOnElapsedFrames,
)
from scenegraph.render.extract import SceneExtractor
from batch_reference import Bits, OneByOne
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.utils.geometry import ColorCube

TWO_PI = 2.0 * math.pi
EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)


# -- scenes ------------------------------------------------------------------------------------------------
class Scene:
    """Builds a scene with ``cls`` as the interpolator class; names every node the seam's keys refer to."""

    def __init__(self, cls, seed: int, universe) -> None:
        self.cls = cls
        self.rng = np.random.default_rng(seed)
        self.universe = universe
        self.names: dict = {}  # id(node) -> name (Links, shapes, lights)
        self.hooks: dict = {}  # frame index -> callables run before that frame (after the clock is set)
        self.keep: list = []  # nodes made by hooks, kept alive so their ids are not reused

    def name(self, node, name):
        node.setName(name)
        self.names[id(node)] = name
        self.keep.append(node)
        return node

    def tg(self, name, transform=None, parent=None, write=True) -> TransformGroup:
        tg = TransformGroup(transform) if transform is not None else TransformGroup()
        self.name(tg, name)
        for cap in (Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE, TransformGroup.ALLOW_TRANSFORM_READ):
            tg.setCapability(cap)
        if write:
            tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        if parent is not None:
            parent.addChild(tg)
        return tg

    def branch(self, name, parent=None) -> BranchGroup:
        bg = BranchGroup()
        self.name(bg, name)
        for cap in (BranchGroup.ALLOW_DETACH, Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE):
            bg.setCapability(cap)
        if parent is not None:
            parent.addChild(bg)
        return bg

    def shape(self, name, parent, size=0.1, lit=False):
        shape = ColorCube(size)
        if lit:
            appearance = Appearance()
            appearance.setMaterial(Material())
            shape.setAppearance(appearance)
        self.name(shape, name)
        parent.addChild(shape)
        return shape

    def spin(self, name, target, alpha, axis=None, lo=0.0, hi=float(np.float32(TWO_PI)), interval=5, parent=None,
             bounds=EVERYWHERE):
        interp = self.cls(alpha, target, axis, lo, hi)
        self.name(interp, name)
        interp.setSchedulingInterval(interval)
        interp.setSchedulingBounds(bounds)
        parent.addChild(interp)
        return interp

    def at(self, frame, action) -> None:
        self.hooks.setdefault(frame, []).append(action)


def make_universe():
    universe = SimpleUniverse(offscreen_canvas((8, 8)))
    universe.getViewingPlatform().setNominalViewingTransform()
    return universe


def item_name(scene, key) -> tuple:
    return tuple(scene.names.get(i, f"?{i}") for i in key)


def tuple_bits(value):
    if isinstance(value, tuple) and all(isinstance(v, float) for v in value):
        return Bits(value)
    if isinstance(value, float):
        return Bits([value])
    return value


def seam_record(scene, extractor, diff) -> dict:
    out = {}
    for key, item in extractor.items.items():
        out[("item",) + item_name(scene, key)] = (
            Bits(item.world), item.visible, tuple(sorted(item_name(scene, k) for k in item.lights)),
            None if item.fog is None else item_name(scene, item.fog),
        )
    for key, light in extractor.environment.lights.items():
        out[("light",) + item_name(scene, key)] = (light.kind, *(tuple_bits(getattr(light, f)) for f in (
            "color", "position", "direction", "attenuation", "spread", "concentration")))
    name = lambda items: sorted(item_name(scene, i.key) for i in items)  # noqa: E731
    out["diff"] = (name(diff.added), sorted(item_name(scene, k) for k in diff.removed), name(diff.moved),
                   name(diff.visibility), name(diff.restyled), name(diff.relit), diff.environment)
    return out


def run_seam(build, cls, times, seed=3, sync_every=1):
    universe = make_universe()
    scene = Scene(cls, seed, universe)
    root = build(scene)
    universe.addBranchGraph(root)
    extractor = SceneExtractor(universe)
    records, batched = [seam_record(scene, extractor, extractor.sync())], []
    clock = universe.get_clock()
    try:
        for i, t in enumerate(times):
            clock.set_time(t)
            for action in scene.hooks.get(i, ()):
                action()
            universe.process_behaviors()
            batch = universe._scheduler._batch
            batched.append(0 if batch is None else len(batch.members))
            if (i + 1) % sync_every == 0:
                records.append(seam_record(scene, extractor, extractor.sync()))
    finally:
        extractor.close()
        universe.cleanup()
    return records, batched


def assert_same_seam(build, times, *, seed=3, sync_every=1, min_batched=1, compare_diffs=True):
    got, batched = run_seam(build, RotationInterpolator, times, seed, sync_every)
    want, reference = run_seam(build, OneByOne, times, seed, sync_every)
    assert not any(reference)
    assert max(batched) >= min_batched, f"the fast path was not taken enough: {batched}"
    differing = []
    for i, (g, w) in enumerate(zip(got, want)):
        if not compare_diffs:
            g, w = dict(g), dict(w)
            g.pop("diff"), w.pop("diff")
        if g != w:
            keys = sorted({*g, *w} - {k for k in g if k in w and g[k] == w[k]}, key=str)
            differing.append((i, keys))
    if differing:
        i, keys = differing[0]
        first = keys[0]
        per_key = {}
        for frame, ks in differing:
            for k in ks:
                per_key.setdefault(k, frame)
        pytest.fail(
            f"sync {i} (after frame {i * sync_every - 1}; 0 = the first sync): {first}:\n"
            f"  batched:    {got[i].get(first, '<missing>')!r}\n  one by one: {want[i].get(first, '<missing>')!r}\n"
            f"  ({len(keys)} keys differ: {keys[:6]}; {len(differing)} of {len(got)} syncs differ; "
            f"first sync per key: {dict(list(per_key.items())[:10])})"
        )


def frame_times(seed, n, step=(0.0, 16.0, 40.0, 40.0, 125.0)):
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.choice(step, size=n)).tolist()


def random_axis(rng):
    kind = int(rng.integers(0, 5))
    t = Transform3D()
    if kind == 0:
        return None
    if kind == 1:
        v = rng.normal(size=3)
        t.set(AxisAngle4d(*(v / np.linalg.norm(v)), float(rng.uniform(-4, 4))))
    elif kind == 2:
        t.setTranslation(Vector3d(*rng.uniform(-2, 2, size=3)))
    elif kind == 3:
        t.set(float(rng.choice([0.5, 2.0])), Vector3d(*rng.uniform(-1, 1, size=3)))
    else:
        t.rotX(float(rng.uniform(-3, 3)))
        t.setTranslation(Vector3d(*rng.uniform(-2, 2, size=3)))
    return t


def random_alpha(rng):
    if rng.random() < 0.6:
        return Alpha(-1, int(rng.choice([600, 1000, 2500])))
    both = Alpha.INCREASING_ENABLE | Alpha.DECREASING_ENABLE
    return Alpha(int(rng.choice([-1, 2])), both, 0, int(rng.choice([0, 80])), 500, 100, 100, 400, 50, 60)


def translation(x, y=0.0, z=0.0):
    t = Transform3D()
    t.setTranslation(Vector3d(x, y, z))
    return t


class Script(Behavior):
    """Runs ``actions[n]`` in its n-th processStimulus (a user behavior changing the graph mid-frame)."""

    def __init__(self, name, interval, actions):
        super().__init__()
        self.actions, self.count = actions, 0
        self.setName(name)
        self.setSchedulingInterval(interval)
        self.setSchedulingBounds(EVERYWHERE)

    def initialize(self):
        self.wakeupOn(WakeupOnElapsedFrames(0))

    def processStimulus(self, criteria):
        for action in self.actions.get(self.count, ()):
            action()
        self.count += 1
        self.wakeupOn(WakeupOnElapsedFrames(0))


# -- scene builders -----------------------------------------------------------------------------------------
def spinning_shapes(scene, n=12):
    root = scene.branch("root")
    rng = scene.rng
    for i in range(n):
        holder = scene.tg(f"place{i}", translation(*rng.uniform(-1, 1, size=3)), parent=root, write=False)
        target = scene.tg(f"t{i}", parent=holder)
        scene.shape(f"cube{i}", target, 0.05)
        static = scene.tg(f"below{i}", translation(0.2, 0.0, 0.0), parent=target, write=False)
        scene.shape(f"cube{i} below", static, 0.02)
        scene.spin(f"r{i}", target, random_alpha(rng), random_axis(rng), float(rng.uniform(-3, 3)),
                   float(rng.uniform(-3, 9)), int(rng.integers(0, 10)), parent=holder)
    return root


def solar_system(scene):
    root = scene.branch("root")
    rng = scene.rng
    sun = scene.tg("sun spin", parent=root)
    scene.shape("sun", sun, 0.3, lit=True)
    scene.spin("sun r", sun, Alpha(-1, 5000), None, 0.0, TWO_PI, 5, parent=root)
    for p in range(3):
        orbit = scene.tg(f"orbit{p}", parent=root)
        scene.spin(f"orbit{p} r", orbit, Alpha(-1, 2000 + 700 * p), random_axis(rng), 0.0, TWO_PI, p, parent=root)
        arm = scene.tg(f"arm{p}", translation(1.0 + p, 0.0, 0.0), parent=orbit, write=False)
        planet = scene.tg(f"planet{p} spin", parent=arm)
        scene.shape(f"planet{p}", planet, 0.1, lit=True)
        scene.spin(f"planet{p} r", planet, Alpha(-1, 800 + 100 * p), None, 0.0, -TWO_PI, 9 - p, parent=arm)
        for m in range(2):
            moon_orbit = scene.tg(f"moon orbit{p}.{m}", parent=planet)
            scene.spin(f"moon orbit{p}.{m} r", moon_orbit, Alpha(-1, 300 + 200 * m), random_axis(rng),
                       float(m), 1e6 if m else TWO_PI, 5, parent=planet)
            moon_arm = scene.tg(f"moon arm{p}.{m}", translation(0.3, 0.05 * m, 0.0), parent=moon_orbit, write=False)
            scene.shape(f"moon{p}.{m}", moon_arm, 0.03, lit=True)
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(0.0, 0.0, -1.0))
    light.setInfluencingBounds(EVERYWHERE)
    scene.name(light, "sun light")
    sun.addChild(light)
    return root


# == worlds ===================================================================================================
@pytest.mark.parametrize("sync_every", [1, 3])
def test_shapes_under_spinning_targets(sync_every):
    assert_same_seam(spinning_shapes, frame_times(1, 60), sync_every=sync_every, min_batched=6)


@pytest.mark.parametrize("sync_every", [1, 2])
def test_nested_spinning_targets_solar_system(sync_every):
    assert_same_seam(solar_system, frame_times(2, 60), sync_every=sync_every, min_batched=8)


def test_shared_group_links_under_spinning_targets():
    def build(scene):
        root = scene.branch("root")
        shared = SharedGroup()
        scene.name(shared, "shared")
        inner = scene.tg("shared inner", translation(0.1, 0.2, 0.0), parent=shared, write=False)
        scene.shape("shared cube", inner, 0.05)
        spun_inside = scene.tg("shared spun", parent=shared)  # a target inside the SharedGroup
        scene.shape("shared spun cube", spun_inside, 0.02)
        scene.spin("shared spun r", spun_inside, Alpha(-1, 900), None, 0.0, TWO_PI, 5, parent=root)
        for i in range(3):
            target = scene.tg(f"t{i}", parent=root)
            link = Link(shared)
            scene.name(link, f"link{i}")
            offset = scene.tg(f"offset{i}", translation(0.5 * i, 0.0, 0.0), parent=target, write=False)
            offset.addChild(link)
            scene.spin(f"r{i}", target, random_alpha(scene.rng), random_axis(scene.rng), 0.0, 3.0 + i, 5 - i,
                       parent=root)
        static_link = Link(shared)  # a Link outside any spinning target
        scene.name(static_link, "static link")
        root.addChild(static_link)
        return root

    assert_same_seam(build, frame_times(3, 50), min_batched=3)


def test_switch_inside_a_spinning_subtree_changes_mid_animation():
    def build(scene):
        root = scene.branch("root")
        target = scene.tg("t", parent=root)
        scene.spin("r", target, Alpha(-1, 1200), None, 0.0, TWO_PI, 5, parent=root)
        switch = Switch(0)
        scene.name(switch, "switch")
        switch.setCapability(Switch.ALLOW_SWITCH_WRITE)
        target.addChild(switch)
        for k in range(3):
            child = scene.tg(f"child{k}", translation(0.3 * k, 0.0, 0.0), parent=switch, write=False)
            scene.shape(f"cube{k}", child, 0.05)
            inner = scene.tg(f"inner{k}", parent=child)
            scene.shape(f"inner cube{k}", inner, 0.02)
            scene.spin(f"inner r{k}", inner, Alpha(-1, 500 + 100 * k), None, 0.0, TWO_PI, 5, parent=root)
        other = scene.tg("other", parent=root)
        scene.shape("other cube", other, 0.05)
        scene.spin("other r", other, Alpha(-1, 700), None, 0.0, -3.0, 5, parent=root)
        scene.at(5, lambda: switch.setWhichChild(1))
        scene.at(10, lambda: switch.setWhichChild(Switch.CHILD_ALL))
        scene.at(15, lambda: switch.setWhichChild(Switch.CHILD_NONE))
        root.addChild(Script("flipper", 7, {
            20: [lambda: switch.setWhichChild(2)],
            25: [lambda: switch.setWhichChild(0)],
            26: [lambda: switch.setWhichChild(Switch.CHILD_ALL)],
        }))
        return root

    assert_same_seam(build, frame_times(4, 35), min_batched=3)


def test_lights_under_spinning_targets():
    def build(scene):
        root = scene.branch("root")
        for i in range(3):
            target = scene.tg(f"t{i}", parent=root)
            arm = scene.tg(f"arm{i}", translation(1.0, 0.0, 0.0), parent=target, write=False)
            point = PointLight(Color3f(1.0, 0.5, 0.2), Point3f_(0.0, 0.0, 0.0), Point3f_(1.0, 0.1, 0.0))
            point.setInfluencingBounds(BoundingSphere(Point3d(0.0, 0.0, 0.0), 0.8))  # reaches some shapes only
            scene.name(point, f"point{i}")
            arm.addChild(point)
            light = DirectionalLight(Color3f(0.2, 0.4, 1.0), Vector3f(0.0, -1.0, 0.0))
            light.setInfluencingBounds(EVERYWHERE)
            scene.name(light, f"dir{i}")
            target.addChild(light)
            scene.spin(f"r{i}", target, Alpha(-1, 1000 + 300 * i), random_axis(scene.rng), 0.0, TWO_PI, 5,
                       parent=root)
        for k in range(6):
            place = scene.tg(f"place{k}", translation(math.cos(k), 0.0, math.sin(k)), parent=root, write=False)
            scene.shape(f"lit{k}", place, 0.1, lit=True)
        return root

    assert_same_seam(build, frame_times(5, 50), min_batched=3)


def Point3f_(x, y, z):
    from scenegraph import Point3f

    return Point3f(x, y, z)


@pytest.mark.parametrize("mid_frame", [False, True], ids=["between frames", "mid-frame"])
def test_branches_attached_and_detached_while_animating(mid_frame):
    def build(scene):
        root = scene.branch("root")
        rng = scene.rng
        base = scene.tg("base", parent=root)
        scene.shape("base cube", base, 0.1)
        scene.spin("base r", base, Alpha(-1, 1500), None, 0.0, TWO_PI, 5, parent=root)
        branches = []
        for b in range(3):
            branch = scene.branch(f"branch{b}")
            target = scene.tg(f"bt{b}", parent=branch)
            scene.shape(f"bcube{b}", target, 0.05)
            below = scene.tg(f"bbelow{b}", translation(0.2, 0.0, 0.0), parent=target, write=False)
            scene.shape(f"bcube below{b}", below, 0.02)
            scene.spin(f"br{b}", target, random_alpha(rng), random_axis(rng), 0.0, 4.0, int(rng.integers(0, 10)),
                       parent=branch)
            branches.append(branch)
        plain = scene.branch("plain")  # a branch whose target spins from elsewhere
        plain_target = scene.tg("plain t", parent=plain)
        scene.shape("plain cube", plain_target, 0.03)
        scene.spin("plain r", plain_target, Alpha(-1, 650), None, 0.0, TWO_PI, 5, parent=root)
        root.addChild(plain)
        actions = {
            3: [lambda: base.addChild(branches[0])],
            6: [lambda: root.addChild(branches[1])],
            9: [lambda: branches[0].detach(), lambda: plain.detach()],
            12: [lambda: branches[1].detach(), lambda: base.addChild(branches[2])],
            15: [lambda: root.addChild(branches[0]), lambda: base.addChild(plain)],
            18: [lambda: branches[2].detach()],
            21: [lambda: plain.detach(), lambda: root.addChild(branches[1])],
        }
        if mid_frame:
            root.addChild(Script("script", 6, actions))
        else:
            for frame, acts in actions.items():
                for act in acts:
                    scene.at(frame, act)
        return root

    assert_same_seam(build, frame_times(6, 30), min_batched=2)


@pytest.mark.parametrize("mid_frame", [False, True], ids=["between frames", "mid-frame"])
def test_user_set_transform_on_static_groups_above_and_below_spinning_targets(mid_frame):
    def build(scene):
        root = scene.branch("root")
        above = scene.tg("above", parent=root)  # static (no interpolator), written by the user
        target = scene.tg("t", parent=above)
        scene.shape("cube", target, 0.05)
        below = scene.tg("below", translation(0.3, 0.0, 0.0), parent=target)
        scene.shape("cube below", below, 0.03)
        inner = scene.tg("inner", parent=below)
        scene.shape("inner cube", inner, 0.02)
        scene.spin("r", target, Alpha(-1, 1000), None, 0.0, TWO_PI, 5, parent=root)
        scene.spin("inner r", inner, Alpha(-1, 400), random_axis(scene.rng), 1.0, -2.0, 5, parent=root)
        side = scene.tg("side", parent=root)
        side_target = scene.tg("side t", parent=side)
        scene.shape("side cube", side_target, 0.04)
        scene.spin("side r", side_target, Alpha(-1, 1700), None, 0.0, TWO_PI, 5, parent=root)
        moves = [translation(0.5, 0.0, 0.0), translation(0.0, -0.25, 1.0), Transform3D()]
        turn = Transform3D()
        turn.rotZ(0.7)
        actions = {}
        for k in range(2, 30, 3):
            actions.setdefault(k, []).append(lambda k=k: above.setTransform(moves[k % 3]))
        for k in range(3, 30, 4):
            actions.setdefault(k, []).append(lambda k=k: below.setTransform(turn if k % 8 == 3 else moves[k % 3]))
        for k in range(5, 30, 7):
            actions.setdefault(k, []).append(lambda k=k: side.setTransform(moves[k % 3]))
            actions.setdefault(k, []).append(lambda: target.setTransform(turn))  # the user on a batched target
        if mid_frame:
            root.addChild(Script("script", 5, actions))
        else:
            for frame, acts in actions.items():
                for act in acts:
                    scene.at(frame, act)
        return root

    assert_same_seam(build, frame_times(7, 30), min_batched=2)


def test_interpolator_changes_mid_animation_rebuild_the_batch():
    def build(scene):
        root = scene.branch("root")
        spinners = []
        for i in range(6):
            target = scene.tg(f"t{i}", parent=root)
            scene.shape(f"cube{i}", target, 0.05)
            spinners.append(scene.spin(f"r{i}", target, Alpha(-1, 600 + 100 * i), None, 0.0, TWO_PI, 5,
                                       parent=root))
        tilted = Transform3D()
        tilted.rotX(0.5)
        scene.at(4, lambda: spinners[0].setTransformAxis(tilted))
        scene.at(8, lambda: spinners[1].setEnable(False))
        scene.at(12, lambda: spinners[1].setEnable(True))
        scene.at(14, lambda: spinners[2].getAlpha().pause())
        scene.at(18, lambda: spinners[2].getAlpha().resume())
        scene.at(20, lambda: spinners[3].setTarget(spinners[4].getTarget()))  # two on one target
        scene.at(24, lambda: spinners[3].setTarget(None))
        return root

    with pytest.warns(Warning):  # a missing target is reported by the scheduler
        assert_same_seam(build, frame_times(8, 30), min_batched=3)


def test_everything_with_sparse_syncs():
    def build(scene):
        root = solar_system(scene)
        extra = spinning_shapes(scene, 6)
        extra_branch = scene.branch("extra holder", root)
        extra_branch.addChild(extra)
        scene.at(10, extra_branch.detach)
        scene.at(17, lambda: root.addChild(extra_branch))
        return root

    assert_same_seam(build, frame_times(9, 40), sync_every=4, min_batched=8)


def test_a_final_batched_pose_published_just_before_the_batch_is_rebuilt_reaches_the_seam():
    """Minimal: the Alpha finishes (last batched write), the next frame rebuilds the batch, then one sync."""

    def build(scene):
        root = scene.branch("root")
        target = scene.tg("t", parent=root)
        scene.shape("cube", target, 0.1)
        scene.spin("r", target, Alpha(1, 400), None, 0.0, 2.0, 5, parent=root)
        other = scene.tg("other", parent=root)  # keeps a batch alive after r leaves it
        scene.spin("other r", other, Alpha(-1, 1000), None, 0.0, 2.0, 5, parent=root)
        return root

    # one sync before the first frame, then frames at 300 (a new batch's store writes), 500 (the Alpha is
    # finished: last write), 600 (the batch is rebuilt without r: that store is released), then one sync
    times = [300.0, 500.0, 600.0]
    got, _ = run_seam(build, RotationInterpolator, times, sync_every=1)
    want, _ = run_seam(build, OneByOne, times, sync_every=1)
    assert got == want  # syncing every frame: fine
    got, _ = run_seam(build, RotationInterpolator, times, sync_every=3)
    want, _ = run_seam(build, OneByOne, times, sync_every=3)
    key = ("item", "cube")
    assert got[-1][key] == want[-1][key], f"batched {got[-1][key]!r}\n one by one {want[-1][key]!r}"


def test_a_new_pose_plan_reports_only_the_items_that_moved():
    """Minimal: a branch with a spinner goes live at an unchanged time; only its items are new, nothing moved."""

    def build(scene):
        root = scene.branch("root")
        target = scene.tg("t", parent=root)
        scene.shape("cube", target, 0.1)
        scene.spin("r", target, Alpha(-1, 1000), None, 0.0, 2.0, 5, parent=root)
        late = scene.branch("late")
        late_target = scene.tg("late t", parent=late)
        scene.shape("late cube", late_target, 0.1)
        scene.spin("late r", late_target, Alpha(-1, 700), None, 0.0, 2.0, 5, parent=late)
        scene.at(2, lambda: root.addChild(late))
        return root

    assert_same_seam(build, [100.0, 200.0, 200.0, 300.0])


# == pixels =================================================================================================
def render_frames(build, cls, times, seed=3, size=(64, 64)):
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        scene = Scene(cls, seed, universe)
        universe.addBranchGraph(build(scene))
        frames = []
        for i, t in enumerate(times):
            universe.get_clock().set_time(t)
            for action in scene.hooks.get(i, ()):
                action()
            frames.append(np.asarray(canvas.render()).copy())
        return frames
    finally:
        universe.cleanup()


def _scaled_solar_system(scene):
    root = scene.branch("scaled root")
    shrink = Transform3D()
    shrink.setScale(0.25)
    scale = scene.tg("scale", shrink, parent=root, write=False)
    scale.addChild(solar_system(scene))
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(-0.3, -0.5, -1.0))
    light.setInfluencingBounds(EVERYWHERE)
    root.addChild(light)
    return root


@pytest.mark.gl
@pytest.mark.parametrize("build", [spinning_shapes, _scaled_solar_system], ids=["shapes", "solar system"])
def test_rendered_pixels_equal(build):
    times = [0.0, 40.0, 40.0, 333.0, 1000.0, 1016.0, 2500.0]
    batched = render_frames(build, RotationInterpolator, times)
    reference = render_frames(build, OneByOne, times)
    for i, (a, b) in enumerate(zip(batched, reference)):
        assert a.any(), f"frame {i} is empty"
        assert np.array_equal(a, b), f"frame {i} (t={times[i]}): {int((a != b).any(axis=-1).sum())} pixels differ"
    assert not np.array_equal(batched[0], batched[4])  # it does move


@pytest.mark.gl
def test_rendered_pixels_equal_with_a_switch_and_attached_branches():
    def build(scene):
        root = scene.branch("root")
        target = scene.tg("t", parent=root)
        scene.spin("r", target, Alpha(-1, 1200), None, 0.0, TWO_PI, 5, parent=root)
        switch = Switch(0)
        scene.name(switch, "switch")
        switch.setCapability(Switch.ALLOW_SWITCH_WRITE)
        target.addChild(switch)
        for k in range(2):
            child = scene.tg(f"child{k}", translation(0.3 * (k - 0.5), 0.0, 0.0), parent=switch, write=False)
            inner = scene.tg(f"inner{k}", parent=child)
            scene.shape(f"inner cube{k}", inner, 0.15)
            scene.spin(f"inner r{k}", inner, Alpha(-1, 500 + 300 * k), None, 0.0, TWO_PI, 5, parent=root)
        late = scene.branch("late")
        late_target = scene.tg("late t", translation(0.0, -0.5, 0.0), parent=late)
        spun = scene.tg("late spun", parent=late_target)
        scene.shape("late cube", spun, 0.1)
        scene.spin("late r", spun, Alpha(-1, 900), None, 0.0, TWO_PI, 5, parent=late)
        scene.at(2, lambda: switch.setWhichChild(1))
        scene.at(3, lambda: root.addChild(late))
        scene.at(5, lambda: switch.setWhichChild(Switch.CHILD_ALL))
        scene.at(6, late.detach)
        return root

    times = [0.0, 100.0, 200.0, 300.0, 400.0, 500.0, 600.0, 700.0]
    batched = render_frames(build, RotationInterpolator, times)
    reference = render_frames(build, OneByOne, times)
    for i, (a, b) in enumerate(zip(batched, reference)):
        assert np.array_equal(a, b), f"frame {i} (t={times[i]}): {int((a != b).any(axis=-1).sum())} pixels differ"
