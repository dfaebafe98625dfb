"""The per-frame product of TransformInterpolator matches two Transform3D.mul calls bit for bit."""

import math

import numpy as np
import pytest

from scenegraph import (
    Alpha, PositionInterpolator, RotationInterpolator, ScaleInterpolator, Transform3D, TransformGroup, Vector3d,
)


def _axes():
    tilted = Transform3D()
    tilted.rot_x(0.7)
    moved = Transform3D()
    moved.rot_z(-1.1)
    moved.set_translation(Vector3d(0.5, -2.0, 3.25))
    scaled = Transform3D()
    scaled.set_scale(2.5)
    skew = Transform3D([1.0, 0.3, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0])
    return [None, tilted, moved, scaled, skew]


def _slow(interpolator, value):
    local = interpolator._local_transform(np.float32(value).item())
    out = Transform3D()
    out.mul(interpolator._axis, local)
    out.mul(out, interpolator._axis_inverse)
    return out


def _same(a: Transform3D, b: Transform3D) -> bool:
    return a._m.tobytes() == b._m.tobytes() and a._type == b._type and a._dirty == b._dirty


VALUES = [0.0, -0.0, 1e-8, 0.125, 0.25, 0.5, 0.75, 1.0, 0.999999, 1.5, -3.0]


@pytest.mark.parametrize("cls", [RotationInterpolator, PositionInterpolator, ScaleInterpolator])
@pytest.mark.parametrize("axis_index", range(5))
def test_compute_transform_is_bit_identical_to_two_muls(cls, axis_index):
    axis = _axes()[axis_index]
    interpolator = cls(Alpha(-1, 4000), TransformGroup(), axis)
    for value in VALUES:
        fast = interpolator.compute_transform(value, Transform3D())
        slow = _slow(interpolator, value)
        assert _same(fast, slow), (cls.__name__, axis_index, value, fast._m, slow._m)
        # and the classification answers that follow agree too
        assert fast.get_best_type() == slow.get_best_type()
        assert fast.get_type() == slow.get_type()


def test_angle_limits_and_signed_zeros_survive():
    interpolator = RotationInterpolator(Alpha(-1, 4000), TransformGroup(), None, -0.0, -math.pi)
    for value in VALUES:
        fast = interpolator.compute_transform(value, Transform3D())
        slow = _slow(interpolator, value)
        assert _same(fast, slow)
        assert np.array_equal(np.signbit(fast._m), np.signbit(slow._m))


def test_non_finite_angle_takes_the_general_path():
    interpolator = RotationInterpolator(Alpha(-1, 4000), TransformGroup(), None, 0.0, float("inf"))
    fast = interpolator.compute_transform(0.5, Transform3D())
    slow = _slow(interpolator, 0.5)
    assert fast._m.tobytes() == slow._m.tobytes() and fast._dirty == slow._dirty


def test_auto_normalized_target_transform_is_normalized():
    interpolator = RotationInterpolator(Alpha(-1, 4000), TransformGroup(), _axes()[2])
    out = Transform3D()
    out.set_auto_normalize(True)
    interpolator.compute_transform(0.3, out)
    slow = Transform3D()
    slow.set_auto_normalize(True)
    local = interpolator._local_transform(np.float32(0.3).item())
    slow.mul(interpolator._axis, local)
    slow.mul(slow, interpolator._axis_inverse)
    assert out._m.tobytes() == slow._m.tobytes()
