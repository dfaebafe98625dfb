"""Path interpolators: knot rules, the segment search, and the blended transforms (Java3D's arithmetic)."""

import math

import numpy as np
import pytest

from scenegraph import (
    IllegalArgumentException, IllegalStateException, Point3f, PositionPathInterpolator, Quat4f, RotationPathInterpolator,
    RotPosPathInterpolator, RotPosScalePathInterpolator, Transform3D, TransformGroup,
)
from scenegraph.behaviors.alpha import Alpha

F = np.float32
IDENTITY = Transform3D()


def matrix(t):
    return np.array(t.to_array(), float).reshape(4, 4)


def quat_y(angle):
    return (0.0, math.sin(angle / 2), 0.0, math.cos(angle / 2))


def quat_matrix(q):
    x, y, z, w = np.asarray(q, float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0],
        [0, 0, 0, 1]])


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def positions(n):
    return [(float(i), 2.0 * i, -float(i)) for i in range(n)]


KNOTS = [0.0, 0.25, 0.5, 1.0]


def path(knots=KNOTS, pts=None):
    return PositionPathInterpolator(Alpha(), TransformGroup(), IDENTITY, knots, pts or positions(len(knots)))


# -- knots ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("knots, message", [
    ([0.1, 1.0], "PathInterpolator: first knot is not 0.0"),
    ([0.0, 0.9], "PathInterpolator: last knot is not 1.0"),
    ([0.0, 0.6, 0.4, 1.0], "PathInterpolator: invalid knot value"),
    ([], "PathInterpolator: first knot is not 0.0"),
])
def test_knot_validation_uses_java3d_messages(knots, message):
    with pytest.raises(IllegalArgumentException, match=message):
        PositionPathInterpolator(Alpha(), TransformGroup(), IDENTITY, knots, positions(len(knots)))


def test_knots_within_a_ten_thousandth_and_repeated_knots_are_accepted():
    p = path([0.00005, 0.5, 0.5, 0.99995])
    assert p.getKnots() == [float(F(k)) for k in (0.00005, 0.5, 0.5, 0.99995)]


def test_rejected_knots_leave_the_old_ones():
    p = path()
    with pytest.raises(IllegalArgumentException):
        p.setPathArrays([0.0, 0.7, 0.3, 1.0], positions(4))
    assert p.getKnots() == KNOTS


@pytest.mark.parametrize("make, message", [
    (lambda: PositionPathInterpolator(Alpha(), TransformGroup(), IDENTITY, KNOTS, positions(3)),
     "PositionPathInterpolator: length of knots and positions must be equal"),
    (lambda: RotationPathInterpolator(Alpha(), TransformGroup(), IDENTITY, KNOTS, [quat_y(0)] * 2),
     "RotationPathInterpolator: length of knots and quats must be of the same length"),
    (lambda: RotPosPathInterpolator(Alpha(), TransformGroup(), IDENTITY, KNOTS, [quat_y(0)] * 4, positions(2)),
     "RotPosPathInterpolator: length of knots, positions, and quats must be equal"),
    (lambda: RotPosScalePathInterpolator(Alpha(), TransformGroup(), IDENTITY, KNOTS, [quat_y(0)] * 4,
                                         positions(4), [1.0] * 3),
     "PositionPathInterpolator: length of knots and scales must be equal"),
])
def test_unequal_arrays_raise(make, message):
    with pytest.raises(IllegalArgumentException, match=message):
        make()


def test_knot_getters_and_setters():
    p = path()
    assert p.getArrayLengths() == 4 and p.getKnot(1) == 0.25
    out = [9.0] * 4
    assert p.getKnots(out) is out and out == KNOTS
    p.setKnot(1, 0.3)
    assert p.getKnot(1) == float(F(0.3))
    with pytest.raises(IndexError, match="setKnot index 4"):
        p.setKnot(4, 0.5)


# -- the segment search -----------------------------------------------------------------------------
@pytest.mark.parametrize("alpha, index, fraction", [
    (0.0, 0, 0.0),                                   # first knot: index 0, fraction 0
    (0.1, 0, float(F(F(0.1) / F(0.25)))),            # inside the first segment
    (0.25, 0, 1.0),                                  # on an inner knot: the segment before it, fraction 1
    (0.3, 1, float(F(F(F(0.3) - F(0.25)) / F(0.25)))),
    (0.5, 1, 1.0),
    (0.75, 2, 0.5),
    (1.0, 2, 1.0),
])
def test_compute_path_interpolation(alpha, index, fraction):
    p = path()
    p.computePathInterpolation(alpha)
    assert (p.current_knot_index, p.current_interpolation_value) == (index, fraction)


def test_compute_path_interpolation_without_argument_reads_the_alpha():
    alpha = Alpha(-1, 4000)
    p = PositionPathInterpolator(alpha, TransformGroup(), IDENTITY, KNOTS, positions(4))
    p.computePathInterpolation()  # the default clock of a free-standing Alpha is at 0
    assert (p.current_knot_index, p.current_interpolation_value) == (0, 0.0)
    p.setAlpha(None)
    with pytest.raises(IllegalStateException, match="needs an Alpha"):
        p.computePathInterpolation()


# -- the blends ------------------------------------------------------------------------------------
def test_position_path_is_the_linear_blend():
    p = path()
    assert np.allclose(matrix(p.compute_transform(0.0)), translation(0, 0, 0))
    assert np.allclose(matrix(p.compute_transform(0.25)), translation(1, 2, -1))
    assert np.allclose(matrix(p.compute_transform(0.75)), translation(2.5, 5, -2.5), atol=1e-6)


def test_position_path_with_an_axis():
    axis = Transform3D()
    axis.rotZ(math.pi / 2)
    p = PositionPathInterpolator(Alpha(), TransformGroup(), axis, [0.0, 1.0], [(0, 0, 0), (2, 0, 0)])
    assert np.allclose(matrix(p.compute_transform(0.5)), translation(0, 1, 0), atol=1e-6)


def test_rotation_path_is_nlerp_not_slerp():
    q1 = quat_y(2.0)
    r = RotationPathInterpolator(Alpha(), TransformGroup(), IDENTITY, [0.0, 1.0], [quat_y(0.0), q1])
    lerped = np.array([0, 0, 0, 1.0]) + (np.array(q1) - [0, 0, 0, 1.0]) * 0.25
    expected = quat_matrix(lerped)
    got = matrix(r.compute_transform(0.25))
    assert np.allclose(got, expected, atol=1e-6)
    slerp_angle = 0.25 * 2.0
    assert not np.allclose(got, quat_matrix(quat_y(slerp_angle)), atol=1e-4)
    assert np.allclose(matrix(r.compute_transform(0.5)), quat_matrix(quat_y(1.0)), atol=1e-6)  # midpoint: exact


def test_rotation_path_negates_the_far_quaternion():
    q1 = tuple(-v for v in quat_y(math.pi / 2))  # the same rotation, on the far side
    r = RotationPathInterpolator(Alpha(), TransformGroup(), IDENTITY, [0.0, 1.0], [quat_y(0.0), q1])
    assert np.allclose(matrix(r.compute_transform(0.5)), quat_matrix(quat_y(math.pi / 4)), atol=1e-6)


def test_quaternions_are_stored_as_given():
    r = RotationPathInterpolator(Alpha(), TransformGroup(), IDENTITY, [0.0, 1.0], [(0, 0, 0, 2), Quat4f(0, 0, 0, 1)])
    assert tuple(r.getQuat(0)) == (0.0, 0.0, 0.0, 2.0)
    out = [Quat4f(), Quat4f()]
    assert r.getQuats(out) is out and tuple(out[0]) == (0.0, 0.0, 0.0, 2.0)
    assert np.allclose(matrix(r.compute_transform(0.0)), np.eye(4))  # normalized when used
    r.setQuat(1, quat_y(1.0))
    assert np.allclose(tuple(r.getQuat(1)), [float(F(v)) for v in quat_y(1.0)])


def test_rot_pos_path_rotates_then_places():
    quats = [quat_y(0.0), quat_y(1.0)]
    rp = RotPosPathInterpolator(Alpha(), TransformGroup(), IDENTITY, [0.0, 1.0], quats, [(0, 0, 0), (2, 4, 6)])
    expected = translation(1, 2, 3) @ quat_matrix(quat_y(0.5))
    assert np.allclose(matrix(rp.compute_transform(0.5)), expected, atol=1e-6)
    assert tuple(rp.getPosition(1)) == (2.0, 4.0, 6.0)
    out = Point3f()
    assert rp.getPosition(0, out) is out


def test_rot_pos_scale_path_does_not_scale_the_translation():
    quats = [quat_y(0.0), quat_y(1.0)]
    axis = translation(0.5, 0, 0)
    rps = RotPosScalePathInterpolator(Alpha(), TransformGroup(), Transform3D(axis), [0.0, 1.0], quats,
                                      [(0, 0, 0), (2, 4, 6)], [1.0, 3.0])
    local = translation(1, 2, 3) @ quat_matrix(quat_y(0.5)) @ np.diag([2.0, 2.0, 2.0, 1.0])
    expected = axis @ local @ np.linalg.inv(axis)
    assert np.allclose(matrix(rps.compute_transform(0.5)), expected, atol=1e-6)
    assert rps.getScale(1) == 3.0 and rps.getScales() == [1.0, 3.0]
    rps.setScale(0, 0.1)
    assert rps.getScale(0) == float(F(0.1))


def test_path_interpolators_clone_their_arrays():
    p = RotPosScalePathInterpolator(Alpha(), TransformGroup(), IDENTITY, KNOTS, [quat_y(i) for i in range(4)],
                                    positions(4), [1.0, 2.0, 3.0, 4.0])
    copy = p.cloneNode(False)
    assert copy.getKnots() == KNOTS and copy.getScales() == [1.0, 2.0, 3.0, 4.0]
    assert [tuple(q) for q in copy.getQuats()] == [tuple(q) for q in p.getQuats()]
    copy.setScale(0, 9.0)
    assert p.getScale(0) == 1.0
    assert np.allclose(matrix(copy.compute_transform(0.6)), matrix(p.compute_transform(0.6)))
