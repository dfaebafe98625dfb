"""The vectorised first pass of bounds picking drops no shape that Java3D's exact bounds test accepts."""

import numpy as np
import pytest

from scenegraph import (
    BoundingBox, BoundingSphere, PickConeRay, PickConeSegment, PickCylinderRay, PickCylinderSegment, PickRay,
    PickSegment, Point3d, Vector3d,
)
from scenegraph.nodes import _pick_prefilter
from scenegraph.nodes._picking import _world_bounds


class _Fake:
    """Stands for a Shape3D: the prefilter reads only its local bounds."""

    def __init__(self, bounds):
        self._bounds_valid, self._bounds_cache = True, bounds


def _targets(rng, n):
    out = []
    for _ in range(n):
        c = rng.uniform(-3, 3, 3)
        if rng.random() < 0.5:
            b = BoundingSphere(Point3d(*c), rng.uniform(0.05, 1.0))
        else:
            h = rng.uniform(0.05, 1.0, 3)
            b = BoundingBox(Point3d(*(c - h)), Point3d(*(c + h)))
        m = np.eye(4)
        m[:3, :3] = np.diag(rng.uniform(0.3, 2.0, 3)) @ np.linalg.qr(rng.normal(size=(3, 3)))[0]
        m[:3, 3] = rng.uniform(-2, 2, 3)
        out.append((None, _Fake(b), [], m))
    return out


def _shapes(rng):
    o = Point3d(*rng.uniform(-4, 4, 3))
    d = Vector3d(*rng.normal(size=3))
    e = Point3d(*(np.array(tuple(o)) + rng.uniform(-6, 6, 3)))
    return [PickRay(o, d), PickSegment(o, e), PickCylinderRay(o, d, rng.uniform(0, 1)),
            PickCylinderSegment(o, e, rng.uniform(0, 1)), PickConeRay(o, d, rng.uniform(0.01, 0.5)),
            PickConeSegment(o, e, rng.uniform(0.01, 0.5))]


@pytest.mark.parametrize("seed", range(6))
def test_prefilter_keeps_every_exact_hit(seed):
    rng = np.random.default_rng(seed)
    targets = _targets(rng, 300)
    kept_total = exact_total = 0
    for shape in _shapes(rng):
        keep = _pick_prefilter.maybe_hit(targets, shape)
        exact = np.array([shape._meets(_world_bounds(t[1], t[3])) for t in targets])
        assert not (exact & ~keep).any(), f"{type(shape).__name__} dropped a hit"
        kept_total += int(keep.sum())
        exact_total += int(exact.sum())
    assert exact_total > 0 and kept_total < 6 * len(targets)  # it both keeps hits and drops misses
