"""PoseStore: TransformGroups' matrices and classifications held as rows of shared arrays."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np

from scenegraph import Transform3D, TransformGroup, Vector3d
from scenegraph.core.scene_graph_object import add_observer, remove_observer
from scenegraph.nodes._poses import PoseStore


def _group(angle: float) -> TransformGroup:
    t = Transform3D()
    t.rot_z(angle)
    t.set_translation(Vector3d(angle, 2.0, 3.0))
    return TransformGroup(t)


def test_holding_keeps_every_value_and_release_gives_them_back():
    groups = [_group(0.1 * i) for i in range(4)]
    before = [(g._transform._m.copy(), g._transform._type, g._transform._dirty) for g in groups]
    store = PoseStore(groups + groups[:1])  # a group listed twice is held once
    assert store.groups == groups and all(store.holds(g) for g in groups)
    for g, (m, kind, dirty) in zip(groups, before):
        assert np.array_equal(g._transform._m, m) and g._transform._m.base is store.matrices
        assert (g._transform._type, g._transform._dirty) == (kind, dirty)
    assert PoseStore(groups).groups == []  # held by a store already: another one skips them
    store.release()
    for g, (m, kind, dirty) in zip(groups, before):
        assert type(g._transform) is Transform3D and g._pose is None and not store.holds(g)
        assert np.array_equal(g._transform._m, m) and g._transform._m.base is None
        assert (g._transform._type, g._transform._dirty) == (kind, dirty)


def test_a_held_group_works_as_before():
    group = _group(0.3)
    group.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    store = PoseStore([group])
    t = Transform3D()
    t.rot_x(math.pi / 3)
    revision, serial = group.revision, group._transform_serial
    group.set_transform(t)  # copies into the row: the store sees it
    assert np.array_equal(store.matrices[0], t._m) and store.holds(group)
    assert group.get_transform().get_type() == t.get_type()
    assert group.revision > revision and group._transform_serial == serial + 1
    store.writes[0] += 2  # what a batch does for each write: counted in the serial and the revision
    assert group._transform_serial == serial + 3
    store.release()
    assert group._transform_serial == serial + 3 and np.array_equal(group.get_transform()._m, t._m)


def test_a_held_transform_copies_and_pickles_as_a_plain_one():
    group = _group(0.7)
    PoseStore([group])
    held = group._transform
    for clone in (copy.copy(held), copy.deepcopy(held), pickle.loads(pickle.dumps(held)), Transform3D(held)):
        assert type(clone) is Transform3D and clone == held and clone._m.base is not held._m.base
        assert clone.get_type() == held.get_type()


def test_publish_tells_the_observers_once():
    seen = []

    def watch(kind, obj, other):
        if kind.startswith("poses"):
            seen.append((kind, obj, None if other is None else list(other)))

    groups = [_group(0.2), _group(0.4)]
    store = PoseStore(groups)
    add_observer(watch)
    try:
        store.publish(np.array([1]))
        store.publish(np.array([], dtype=np.intp))  # nothing written: nothing said
        store.release()
        store.release()
    finally:
        remove_observer(watch)
    assert seen == [("poses", store, [1]), ("poses_released", store, None)]
