"""TransformGroupArray.set_transforms: K setTransform calls in one, the same state after each.

Two copies of a scene are moved frame by frame, one with ``setTransform`` per group and one with
``set_transforms``; everything the user or a renderer can observe must agree: matrices, getType,
revision, WakeupOnTransformChange, bounds, the seam's world matrices, the pictures.
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    BadTransformException, Behavior, BoundingSphere, BranchGroup, CapabilityNotSetException, ColorCube, Point3d,
    Shape3D, Transform3D, TransformGroup, TransformGroupArray, WakeupOnTransformChange, snapshot,
)
from scenegraph.render.extract import SceneExtractor
from scenegraph.testing.snapshot import offscreen_universe


def moves(rng, count, frames):
    out = np.tile(np.eye(4), (frames, count, 1, 1))
    for f in range(frames):
        for k in range(count):
            t = Transform3D()
            t.rot_y(rng.uniform(-3, 3))
            r = Transform3D()
            r.rot_x(rng.uniform(-3, 3))
            t.mul(r)
            if k % 3 == 1:
                s = Transform3D()
                s.set_scale(rng.uniform(0.5, 2.0))
                t.mul(s)
            t.set_translation((rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-1, 0)))
            out[f, k] = np.asarray(t)
    return out


class Counter(Behavior):
    def __init__(self, group):
        super().__init__()
        self.group, self.fired = group, 0

    def initialize(self):
        self.wakeupOn(WakeupOnTransformChange(self.group))

    def processStimulus(self, criteria):
        self.fired += 1
        self.wakeupOn(WakeupOnTransformChange(self.group))


def scene(count, nested=True):
    root = BranchGroup()
    groups, counters = [], []
    parent = root
    for k in range(count):
        tg = TransformGroup()
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_READ)
        tg.add_child(Shape3D(ColorCube(0.05).get_geometry()))
        (parent if nested and k % 2 else root).add_child(tg)
        parent = tg
        groups.append(tg)
        counter = Counter(tg)
        counter.set_scheduling_bounds(BoundingSphere(Point3d(0, 0, 0), 100))
        root.add_child(counter)
        counters.append(counter)
    return root, groups, counters


def observed(groups, root, extractor):
    t = Transform3D()
    state = []
    for g in groups:
        g.get_transform(t)
        state.append((np.asarray(t).tobytes(), t.get_type(), g.revision, g._transform_serial))
    bounds = root.get_bounds()
    worlds = sorted(item.world.tobytes() for item in extractor.items.values())
    return state, repr(bounds), worlds


@pytest.mark.parametrize("nested", [False, True])
def test_set_transforms_leaves_what_set_transform_leaves(nested):
    rng = np.random.default_rng(3)
    frames = moves(rng, 8, 5)
    runs = []
    for bulk in (False, True):
        root, groups, counters = scene(8, nested)
        universe = offscreen_universe((32, 32))  # a view: behaviors are active where it is
        universe.add_branch_graph(root)
        extractor = SceneExtractor(universe)
        array = TransformGroupArray(groups) if bulk else None
        history = []
        for f, matrices in enumerate(frames):
            if bulk:
                array.set_transforms(matrices)
            else:
                for g, m in zip(groups, matrices):
                    g.set_transform(m)
            universe.process_behaviors()
            extractor.sync()
            history.append((observed(groups, root, extractor), [c.fired for c in counters]))
        if bulk:
            array.release()
            history.append(observed(groups, root, extractor)[0])  # the same after the release
        else:
            history.append(observed(groups, root, extractor)[0])
        universe.cleanup()
        runs.append(history)
    for frame_one, frame_bulk in zip(*runs):
        assert frame_one == frame_bulk
    assert runs[1][-2][1] == [len(frames)] * 8  # each counter woke on every move


@pytest.mark.gl
def test_pictures_are_those_of_set_transform():
    rng = np.random.default_rng(4)
    matrices = moves(rng, 6, 1)[0]
    images = []
    for bulk in (False, True):
        root, groups, _ = scene(6, nested=False)
        if bulk:
            TransformGroupArray(groups).set_transforms(matrices)
        else:
            for g, m in zip(groups, matrices):
                g.set_transform(m)
        images.append(np.asarray(snapshot(root, size=(64, 64))))
    assert np.array_equal(*images) and images[0].any()


def test_bad_input_writes_nothing_and_names_what_is_wrong():
    root, groups, _ = scene(3, nested=False)
    array = TransformGroupArray(groups)
    good = np.tile(np.eye(4), (3, 1, 1))
    good[:, 0, 3] = (0.1, 0.2, 0.3)
    array.set_transforms(good)
    before = array.get_transforms()
    revisions = [g.revision for g in groups]
    bad = good.copy()
    bad[2, 3, 0] = 0.5
    with pytest.raises(BadTransformException, match=r"matrices\[2\]"):
        array.set_transforms(bad)
    nan = good.copy()
    nan[1, 0, 0] = np.nan
    with pytest.raises(BadTransformException, match=r"matrices\[1\]"):
        array.set_transforms(nan)
    with pytest.raises(ValueError, match=r"\(3, 4, 4\)"):
        array.set_transforms(good[:2])
    assert np.array_equal(array.get_transforms(), before) and [g.revision for g in groups] == revisions
    spare = TransformGroup()
    with pytest.raises(TypeError, match="groups\\[1\\]"):
        TransformGroupArray([spare, "not a group"])
    with pytest.raises(ValueError, match="twice"):
        TransformGroupArray([spare, spare])
    assert spare._pose is None  # the failed constructions held nothing
    with pytest.raises(ValueError, match="already held"):
        TransformGroupArray([groups[1]])
    array.release()
    with pytest.raises(ValueError, match="released"):
        array.set_transforms(good)
    assert np.array_equal(np.asarray(groups[2].get_transform())[:3, 3], (0.3, 0, 0))


def test_live_groups_need_the_write_capability():
    root = BranchGroup()
    free, locked = TransformGroup(), TransformGroup()
    free.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    root.add_child(free)
    root.add_child(locked)
    root.compile()
    array = TransformGroupArray([free, locked])
    with pytest.raises(CapabilityNotSetException, match="ALLOW_TRANSFORM_WRITE"):
        array.set_transforms(np.tile(np.eye(4), (2, 1, 1)))
    assert free.revision == 0
