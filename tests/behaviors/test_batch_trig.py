"""The batch's sin and cos are math.sin and math.cos bit for bit, whichever way they are computed."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph.behaviors import _batch


@pytest.mark.parametrize("numpy_ok", [True, False], ids=["numpy", "math per lane"])
def test_sin_cos_are_math_sin_cos(monkeypatch, numpy_ok):
    if numpy_ok and not _batch._numpy_trig_is_libm():
        pytest.skip("numpy's sin/cos are not the C library's here: the batch uses math per lane")
    monkeypatch.setattr(_batch, "_TRIG", [numpy_ok])
    rng = np.random.default_rng(7)
    angles = np.concatenate([rng.uniform(-50, 50, 5000), rng.uniform(-1e9, 1e9, 500), [0.0, -0.0, math.pi, 1e-300]])
    sin, cos = _batch._sin_cos(angles)
    want_sin = np.array([math.sin(a) for a in angles.tolist()])
    want_cos = np.array([math.cos(a) for a in angles.tolist()])
    assert np.array_equal(sin.view(np.uint64), want_sin.view(np.uint64))
    assert np.array_equal(cos.view(np.uint64), want_cos.view(np.uint64))


def test_the_check_runs_once_and_is_cached():
    first = _batch._numpy_trig_is_libm()
    assert _batch._TRIG == [first] and _batch._numpy_trig_is_libm() is first


def test_identity_axes_fold_to_the_same_bits_as_one_by_one():
    """All axes the identity: the batch writes rotY's folded matrix; it is what the one-by-one path writes,
    signed zeros included (angles of -0.0, 0.0, negative, huge)."""
    from batch_reference import OneByOne

    from scenegraph import Alpha, BoundingSphere, BranchGroup, Point3d, RotationInterpolator, TransformGroup
    from scenegraph.simple_universe import SimpleUniverse
    from scenegraph.snapshot import offscreen_canvas

    rng = np.random.default_rng(3)
    params = [(float(rng.choice([0.0, -0.0, -1.0, 3.0, 1e6, -7.5])), float(rng.choice([0.0, -0.0, -2.0, 6.28, -1e5])))
              for _ in range(40)]
    runs = []
    for cls in (RotationInterpolator, OneByOne):
        universe = SimpleUniverse(offscreen_canvas((16, 16)))
        root, groups = BranchGroup(), []
        for i, (lo, hi) in enumerate(params):
            group = TransformGroup()
            group.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
            rotator = cls(Alpha(-1, 300 + 17 * i), group, None, lo, hi)
            rotator.setSchedulingBounds(BoundingSphere(Point3d(), 100.0))
            root.addChild(group)
            root.addChild(rotator)
            groups.append(group)
        universe.addBranchGraph(root)
        virtual = universe.getLocale().getVirtualUniverse()
        frames = []
        for t in range(0, 3000, 37):
            virtual.get_clock().set_time(t)
            virtual.process_behaviors()
            frames.append((np.array([g._transform._m for g in groups]).tobytes(),
                           [(g._transform._type, g._transform._dirty) for g in groups]))
        batch = virtual._scheduler._batch
        runs.append((frames, batch is not None and batch.plain_rotations))
        universe.cleanup()
    (batched, folded), (reference, _) = runs
    assert folded and batched == reference
