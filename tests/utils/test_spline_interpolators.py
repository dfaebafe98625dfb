"""TCB and KB spline path interpolators (Java3D ``com.sun.j3d.utils.behaviors.interpolators``).

The expected values are derived by hand from the Java3D sources
(``CubicSplineSegment.computeHermiteCoefficients``,
``RotPosScaleTCBSplinePathInterpolator.computeTransform``): a Hermite cubic per
segment whose tangents are Java3D's Kochanek-Bartels sums, with the first and
last key frames repeated at the ends.
"""

import math

import numpy as np
import pytest

from scenegraph import (
    BoundingSphere, BranchGroup, IllegalArgumentException, Point3f, Transform3D, TransformGroup,
)
from scenegraph.behaviors.alpha import Alpha
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.utils.behaviors.interpolators import (
    CubicSplineCurve, CubicSplineSegment, KBCubicSplineCurve, KBKeyFrame, KBRotPosScaleSplinePathInterpolator,
    KBSplinePathInterpolator, RotPosScaleTCBSplinePathInterpolator, TCBKeyFrame, TCBSplinePathInterpolator,
)

IDENTITY_Q = (0.0, 0.0, 0.0, 1.0)
UNIFORM = [0.0, 0.25, 0.5, 0.75, 1.0]
POINTS = [(0.0, 0.0, 0.0), (1.0, 2.0, 0.5), (3.0, 1.0, -1.0), (4.0, -1.0, 2.0), (6.0, 0.0, 1.0)]


def key(knot, pos, linear=0, quat=IDENTITY_Q, scale=(1.0, 1.0, 1.0), t=0.0, c=0.0, b=0.0):
    return TCBKeyFrame(knot, linear, Point3f(pos), quat, Point3f(scale), t, c, b)


def spline(keys, axis=None):
    return RotPosScaleTCBSplinePathInterpolator(Alpha(), TransformGroup(), axis or Transform3D(), keys)


def matrix(t):
    return np.array(t.to_array(), float).reshape(4, 4)


def position(interp, alpha):
    return matrix(interp.compute_transform(alpha))[:3, 3]


def hermite(p1, p2, m1, m2, u):
    """The cubic Hermite form of Java3D's ``c0 + u(c1 + u(c2 + u c3))``."""
    h00, h10 = 2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u
    h01, h11 = -2 * u ** 3 + 3 * u ** 2, u ** 3 - u ** 2
    return h00 * np.asarray(p1) + h10 * np.asarray(m1) + h01 * np.asarray(p2) + h11 * np.asarray(m2)


def quat_y(angle):
    return (0.0, math.sin(angle / 2), 0.0, math.cos(angle / 2))


# -- linear key frames ------------------------------------------------------------------------------
@pytest.mark.parametrize("alpha", [0.0, 0.1, 0.3, 0.45, 0.6, 0.8, 0.99, 1.0])
def test_linear_key_frames_lerp_position_and_scale(alpha):
    knots = [0.0, 0.2, 0.5, 1.0]
    scales = [(1.0, 1.0, 1.0), (2.0, 1.0, 0.5), (0.5, 3.0, 1.0), (1.0, 2.0, 2.0)]
    keys = [key(k, p, linear=1, scale=s) for k, p, s in zip(knots, POINTS, scales)]
    m = matrix(spline(keys).compute_transform(alpha))
    i = max(j for j in range(3) if knots[j] <= alpha) if alpha < 1.0 else 2
    u = (alpha - knots[i]) / (knots[i + 1] - knots[i])
    expected_pos = (1 - u) * np.array(POINTS[i]) + u * np.array(POINTS[i + 1])
    expected_scale = (1 - u) * np.array(scales[i]) + u * np.array(scales[i + 1])
    assert np.allclose(m[:3, 3], expected_pos, atol=1e-6)
    assert np.allclose(m[:3, :3], np.diag(expected_scale), atol=1e-6)


def test_linear_segment_length_is_the_distance():
    keys = [key(k, p, linear=1) for k, p in zip([0.0, 0.5, 1.0], POINTS)]
    curve = spline(keys).cubic_spline_curve
    d1, d2 = (np.linalg.norm(np.subtract(POINTS[j + 1], POINTS[j])) for j in range(2))
    assert curve.num_segments == 2          # n key frames and the two repeated ends: n + 2 - 3 segments
    assert curve.getSegment(0).length == pytest.approx(d1, abs=1e-6)
    assert curve.getTotalCurveLength() == pytest.approx(d1 + d2, abs=1e-5)
    assert curve.get_segment(1).get_interpolated_value(0.5) == pytest.approx(0.5, abs=1e-6)


# -- TCB (0, 0, 0): Catmull-Rom --------------------------------------------------------------------
def test_default_tcb_passes_through_every_key_at_its_knot():
    interp = spline([key(k, p) for k, p in zip(UNIFORM, POINTS)])
    for k, p in zip(UNIFORM, POINTS):
        assert np.allclose(position(interp, k), p, atol=1e-6), k


def test_default_tcb_is_c1_at_interior_knots_with_uniform_knots():
    interp = spline([key(k, p) for k, p in zip(UNIFORM, POINTS)])
    h = 1e-3

    def one_sided(k, step):  # second-order one-sided difference: (-3 f(k) + 4 f(k+s) - f(k+2s)) / 2s
        f0, f1, f2 = (position(interp, k + j * step) for j in range(3))
        return (-3 * f0 + 4 * f1 - f2) / (2 * step)

    for k in UNIFORM[1:-1]:
        left, right = one_sided(k, -h), one_sided(k, h)
        assert np.linalg.norm(left) > 1.0
        assert np.allclose(left, right, atol=1e-2), k
        assert np.allclose(position(interp, k - 1e-5), position(interp, k + 1e-5), atol=1e-3)  # C0


def test_non_uniform_knots_match_tangents_per_unit_u():
    """Java3D's single knot adjustment makes dP/du (not dP/dα) continuous across a knot."""
    knots = [0.0, 0.2, 0.6, 1.0]
    interp = spline([key(k, p) for k, p in zip(knots, POINTS)])
    s0, s1 = interp.cubic_spline_curve.get_segment(1), interp.cubic_spline_curve.get_segment(2)
    d_end = np.array(s0.position_coefficients()[1:]).T @ [1, 2, 3]  # c1 + 2 c2 + 3 c3: dP/du at u = 1
    d_start = np.array(s1.position_coefficients()[1])
    assert np.allclose(d_end, d_start, atol=1e-5)


@pytest.mark.parametrize("alpha", [0.05, 0.125, 0.3, 0.4, 0.6, 0.7, 0.9])
def test_uniform_default_tcb_is_catmull_rom_with_chord_end_tangents(alpha):
    interp = spline([key(k, p) for k, p in zip(UNIFORM, POINTS)])
    p = [POINTS[0], *POINTS, POINTS[-1]]                      # Java3D's repeated end key frames
    i = min(int(alpha / 0.25), 3) + 1                         # segment from p[i] to p[i + 1]
    u = (alpha - UNIFORM[i - 1]) / 0.25
    first, last = i == 1, i == 4
    m1 = np.subtract(p[i + 1], p[i]) if first else 0.5 * np.subtract(p[i + 1], p[i - 1])
    m2 = np.subtract(p[i + 1], p[i]) if last else 0.5 * np.subtract(p[i + 2], p[i])
    assert np.allclose(position(interp, alpha), hermite(p[i], p[i + 1], m1, m2, u), atol=1e-6)


def test_tension_continuity_bias_follow_java3d_tangents():
    """``dd = adj0 (ddb ΔP + dda (P1 − P0))``, ``ds = adj1 (dsb (P3 − P2) + dsa ΔP)``, all from kf1's TCB."""
    t, c, b = 0.5, 0.2, -0.3
    knots = [0.0, 0.3, 0.6, 1.0]
    keys = [key(k, p, t=t if j == 1 else 0.0, c=c if j == 1 else 0.0, b=b if j == 1 else 0.0)
            for j, (k, p) in enumerate(zip(knots, POINTS))]
    f = np.float32
    t, c, b = f(t), f(c), f(b)
    ddb, dda = (1 - t) * (1 - c) * (1 - b), (1 - t) * (1 + c) * (1 + b)
    dsb, dsa = (1 - t) * (1 + c) * (1 - b), (1 - t) * (1 - c) * (1 + b)
    p0, p1, p2, p3 = (np.array(q) for q in POINTS[:4])
    k0, k1, k2, k3 = (float(f(k)) for k in knots)
    m1 = (k1 - k0) / (k2 - k0) * (ddb * (p2 - p1) + dda * (p1 - p0))
    m2 = (k2 - k1) / (k3 - k1) * (dsb * (p3 - p2) + dsa * (p2 - p1))
    interp = spline(keys)
    for alpha in (0.35, 0.45, 0.55):
        u = (alpha - k1) / (k2 - k1)
        assert np.allclose(position(interp, alpha), hermite(p1, p2, m1, m2, u), atol=1e-6), alpha


# -- rotation and scale -------------------------------------------------------------------------------
def test_spline_quaternion_is_slerp_and_linear_is_normalized_lerp():
    quats = [quat_y(0.0), quat_y(math.pi / 2)]
    spl = spline([key(0.0, (0, 0, 0), quat=quats[0]), key(1.0, (0, 0, 0), quat=quats[1])])
    lin = spline([key(0.0, (0, 0, 0), quat=quats[0]), key(1.0, (0, 0, 0), linear=1, quat=quats[1])])
    angle = math.atan2(*matrix(spl.compute_transform(0.25))[[0, 0], [2, 0]])
    assert angle == pytest.approx(math.pi / 8, abs=1e-6)
    q = (1 - 0.25) * np.array(quats[0]) + 0.25 * np.array(quats[1])
    expected = 2 * math.atan2(q[1], q[3])
    linear_angle = math.atan2(*matrix(lin.compute_transform(0.25))[[0, 0], [2, 0]])
    assert linear_angle == pytest.approx(expected, abs=1e-6)


def test_rotation_then_non_uniform_scale_with_translation():
    keys = [key(0.0, (1, 2, 3), quat=quat_y(0.6), scale=(2, 3, 4)), key(1.0, (1, 2, 3), quat=quat_y(0.6),
                                                                       scale=(2, 3, 4))]
    m = matrix(spline(keys).compute_transform(0.5))
    c, s = math.cos(0.6), math.sin(0.6)
    rot = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    assert np.allclose(m[:3, :3], rot @ np.diag([2, 3, 4]), atol=1e-6)
    assert np.allclose(m[:3, 3], (1, 2, 3), atol=1e-6)


def test_axis_of_transform_conjugates_the_path():
    axis = Transform3D()
    axis.rot_z(math.pi / 2)
    keys = [key(0.0, (0, 0, 0)), key(1.0, (2, 0, 0))]
    m = matrix(spline(keys, axis).compute_transform(1.0))
    assert np.allclose(m[:3, 3], (0, 2, 0), atol=1e-6)       # the path's X runs along the axis's Y
    assert np.allclose(m[:3, :3], np.eye(3), atol=1e-6)


# -- validation -------------------------------------------------------------------------------------
@pytest.mark.parametrize("knots, message", [
    ([0.0], "need at least 2 Key Frames for the interpolator"),
    ([0.01, 1.0], "first key frame should have knot value of 0.0"),
    ([0.0, 0.99], "last key frame should have knot value of 1.0"),
    ([0.0, 0.6, 0.4, 1.0], "Key Frame knot values not in sequence"),
])
def test_key_frame_knots_are_checked_with_java3d_messages(knots, message):
    with pytest.raises(IllegalArgumentException, match=f"TCBSplinePathInterpolator: {message}"):
        spline([key(k, (0, 0, 0)) for k in knots])


def test_knots_within_a_ten_thousandth_and_equal_knots_are_accepted():
    interp = spline([key(0.00005, (0, 0, 0)), key(0.5, (1, 0, 0)), key(0.5, (2, 0, 0)),
                     key(0.99995, (3, 0, 0))])
    assert interp.getArrayLength() == 4
    assert interp.get_key_frame(3).position.x == 3.0


@pytest.mark.parametrize("field, message", [("t", "tension"), ("b", "bias"), ("c", "continuity")])
def test_tcb_values_outside_minus_one_one_are_refused(field, message):
    with pytest.raises(IllegalArgumentException, match=f"TCBKeyFrame: {message} value should be between"):
        key(0.0, (0, 0, 0), **{field: 1.5})


def test_curve_needs_four_key_frames_and_base_is_abstract():
    with pytest.raises(IllegalArgumentException, match="CubicSplineCurve needs at least 4 key frames"):
        CubicSplineCurve([key(0.0, (0, 0, 0))] * 3)
    with pytest.raises(TypeError, match="TCBSplinePathInterpolator is abstract"):
        TCBSplinePathInterpolator(Alpha(), TransformGroup(), [key(0.0, (0, 0, 0)), key(1.0, (0, 0, 0))])
    with pytest.raises(TypeError, match=r"keys\[1\] must be a TCBKeyFrame"):
        spline([key(0.0, (0, 0, 0)), (1.0, 0, 0)])
    with pytest.raises(TypeError, match="key frame 2 must be a TCBKeyFrame"):
        CubicSplineSegment(key(0.0, (0, 0, 0)), key(0.0, (0, 0, 0)), None, key(1.0, (0, 0, 0)))


def test_key_frame_copy_keeps_the_quaternion_as_given():
    kf = key(0.5, (1, 2, 3), quat=(0.0, 0.0, 2.0, 2.0), t=0.25)
    copy = TCBKeyFrame(kf)
    assert tuple(copy.quat) == (0.0, 0.0, 2.0, 2.0) and copy.quat is not kf.quat
    assert (copy.knot, copy.tension, tuple(copy.position)) == (0.5, 0.25, (1.0, 2.0, 3.0))


# -- cloning and the live frame loop ----------------------------------------------------------------
def test_clone_node_computes_the_same_transforms():
    interp = spline([key(k, p) for k, p in zip(UNIFORM, POINTS)])
    copy = interp.cloneNode(False)
    assert copy.getArrayLength() == 5
    for alpha in (0.0, 0.33, 0.8):
        assert np.array_equal(matrix(copy.compute_transform(alpha)), matrix(interp.compute_transform(alpha)))


@pytest.mark.parametrize("cls, make_key", [
    (RotPosScaleTCBSplinePathInterpolator, lambda k, p: key(k, p, quat=quat_y(k))),
    (KBRotPosScaleSplinePathInterpolator, lambda k, p: kb_key(k, p, heading=k)),
])
def test_live_spline_moves_its_target_at_a_manual_clock_time(cls, make_key):
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    interp = cls(Alpha(-1, 4000), tg, Transform3D(), [make_key(k, p) for k, p in zip(UNIFORM, POINTS)])
    interp.setSchedulingBounds(BoundingSphere())
    universe = SimpleUniverse(offscreen_canvas((32, 32)))
    try:
        root = BranchGroup()
        root.addChild(tg)
        root.addChild(interp)
        universe.addBranchGraph(root)
        clock = universe.get_clock()
        for ms, alpha in ((1000, 0.25), (1500, 0.375)):
            clock.set_time(ms)
            universe.process_behaviors()
            expected = matrix(interp.computeTransform(alpha, Transform3D()))
            assert np.allclose(matrix(tg.getTransform()), expected, atol=1e-6)
        assert np.allclose(matrix(tg.getTransform())[:3, 3], hermite(POINTS[1], POINTS[2], np.subtract(
            POINTS[2], POINTS[0]) / 2, np.subtract(POINTS[3], POINTS[1]) / 2, 0.5), atol=1e-6)
    finally:
        universe.cleanup()


# -- KB: heading, pitch and bank ----------------------------------------------------------------------
def kb_key(knot, pos, linear=0, heading=0.0, pitch=0.0, bank=0.0, scale=(1.0, 1.0, 1.0), t=0.0, c=0.0, b=0.0):
    return KBKeyFrame(knot, linear, Point3f(pos), heading, pitch, bank, Point3f(scale), t, c, b)


def kb_spline(keys, axis=None):
    return KBRotPosScaleSplinePathInterpolator(Alpha(), TransformGroup(), axis or Transform3D(), keys)


def hpb_matrix(h, p, b, s):
    ch, sh, cp, sp, cb, sb = math.cos(-h), math.sin(-h), math.cos(-p), math.sin(-p), math.cos(b), math.sin(b)
    rot_y = np.array([[ch, 0, sh], [0, 1, 0], [-sh, 0, ch]])
    rot_x = np.array([[1, 0, 0], [0, cp, -sp], [0, sp, cp]])
    rot_z = np.array([[cb, -sb, 0], [sb, cb, 0], [0, 0, 1]])
    return rot_y @ rot_x @ rot_z * s


HEADINGS = [0.0, 0.4, 1.0, 0.7, 1.5]


@pytest.mark.parametrize("alpha", [0.0, 0.1, 0.3, 0.6, 1.0])
def test_kb_linear_key_frames_lerp_angles_position_and_x_scale(alpha):
    knots = [0.0, 0.25, 0.5, 1.0]
    keys = [kb_key(k, p, linear=1, heading=h, pitch=h / 2, bank=-h, scale=(1 + h, 9.0, 9.0))
            for k, p, h in zip(knots, POINTS, HEADINGS)]
    m = matrix(kb_spline(keys).compute_transform(alpha))
    i = max(j for j in range(3) if knots[j] <= alpha) if alpha < 1.0 else 2
    u = (alpha - knots[i]) / (knots[i + 1] - knots[i])
    h = (1 - u) * HEADINGS[i] + u * HEADINGS[i + 1]
    assert np.allclose(m[:3, :3], hpb_matrix(h, h / 2, -h, 1 + h), atol=1e-6)  # only scale.x, as in Java3D
    assert np.allclose(m[:3, 3], (1 - u) * np.array(POINTS[i]) + u * np.array(POINTS[i + 1]), atol=1e-6)


def test_kb_default_tcb_passes_through_keys_and_is_catmull_rom():
    keys = [kb_key(k, p, heading=h) for k, p, h in zip(UNIFORM, POINTS, HEADINGS)]
    interp = kb_spline(keys)
    for k, p, h in zip(UNIFORM, POINTS, HEADINGS):
        m = matrix(interp.compute_transform(k))
        assert np.allclose(m[:3, 3], p, atol=1e-6)
        assert np.allclose(m[:3, :3], hpb_matrix(h, 0, 0, 1), atol=1e-6)
    segment = interp.cubic_spline_curve.get_segment(1)       # segment j runs from key j to key j + 1
    m1, m2 = 0.5 * (HEADINGS[2] - HEADINGS[0]), 0.5 * (HEADINGS[3] - HEADINGS[1])
    assert segment.getInterpolatedHeading(0.3) == pytest.approx(
        hermite(HEADINGS[1], HEADINGS[2], m1, m2, 0.3), abs=1e-6)
    alpha = 0.25 + 0.3 * 0.25
    m1, m2 = np.subtract(POINTS[2], POINTS[0]) / 2, np.subtract(POINTS[3], POINTS[1]) / 2
    expected = hermite(POINTS[1], POINTS[2], m1, m2, 0.3)
    assert np.allclose(matrix(interp.compute_transform(alpha))[:3, 3], expected, atol=1e-6)


def test_kb_rotation_order_is_heading_pitch_bank():
    keys = [kb_key(0.0, (1, 2, 3), heading=0.3, pitch=0.5, bank=0.7, scale=(2, 1, 1)),
            kb_key(1.0, (1, 2, 3), heading=0.3, pitch=0.5, bank=0.7, scale=(2, 1, 1))]
    m = matrix(kb_spline(keys).compute_transform(0.4))
    assert np.allclose(m[:3, :3], hpb_matrix(0.3, 0.5, 0.7, 2.0), atol=1e-6)
    assert np.allclose(m[:3, 3], (1, 2, 3), atol=1e-6)


@pytest.mark.parametrize("knots, message", [
    ([0.0], "need at least 2 Key Frames for the interpolator"),
    ([0.01, 1.0], "first key frame should have knot value of 0.0"),
    ([0.0, 0.99], "last key frame should have knot value of 1.0"),
    ([0.0, 0.6, 0.4, 1.0], "Key Frame knot values not in sequence"),
])
def test_kb_knots_are_checked_with_java3d_messages(knots, message):
    with pytest.raises(IllegalArgumentException, match=f"KBSplinePathInterpolator: {message}"):
        kb_spline([kb_key(k, (0, 0, 0)) for k in knots])


def test_kb_key_frame_curve_and_base_checks():
    with pytest.raises(IllegalArgumentException, match="KBKeyFrame: bias value should be between -1 and 1"):
        kb_key(0.0, (0, 0, 0), b=-1.01)
    with pytest.raises(IllegalArgumentException, match="KBCubicSplineCurve needs at least 4 key frames"):
        KBCubicSplineCurve([kb_key(0.0, (0, 0, 0))] * 2)
    with pytest.raises(TypeError, match="KBSplinePathInterpolator is abstract"):
        KBSplinePathInterpolator(Alpha(), TransformGroup(), [kb_key(0.0, (0, 0, 0)), kb_key(1.0, (0, 0, 0))])
    with pytest.raises(TypeError, match=r"keys\[0\] must be a KBKeyFrame"):
        kb_spline([key(0.0, (0, 0, 0)), kb_key(1.0, (0, 0, 0))])
    copy = KBKeyFrame(kb_key(0.5, (1, 2, 3), heading=0.25, t=0.5))
    assert (copy.knot, copy.heading, copy.tension, tuple(copy.position)) == (0.5, 0.25, 0.5, (1.0, 2.0, 3.0))


def test_kb_set_key_frame_rebuilds_the_curve():
    interp = kb_spline([kb_key(0.0, (0, 0, 0)), kb_key(0.5, (1, 0, 0)), kb_key(1.0, (2, 0, 0))])
    interp.setKeyFrame(1, kb_key(0.5, (1, 5, 0)))
    assert np.allclose(matrix(interp.compute_transform(0.5))[:3, 3], (1, 5, 0), atol=1e-6)
    with pytest.raises(IndexError, match="setKeyFrame index 3 out of range 0..2"):
        interp.set_key_frame(3, kb_key(1.0, (0, 0, 0)))
    interp.setKeyFrames([kb_key(0.0, (0, 0, 0)), kb_key(1.0, (0, 0, 4))])
    assert interp.getArrayLength() == 2
    assert np.allclose(matrix(interp.compute_transform(1.0))[:3, 3], (0, 0, 4), atol=1e-6)
    with pytest.raises(IllegalArgumentException, match="KBSplinePathInterpolator: first key frame"):
        interp.set_key_frames([kb_key(0.5, (0, 0, 0)), kb_key(1.0, (0, 0, 0))])


def test_kb_clone_node_computes_the_same_transforms():
    interp = kb_spline([kb_key(k, p, heading=h) for k, p, h in zip(UNIFORM, POINTS, HEADINGS)])
    copy = interp.cloneNode(False)
    for alpha in (0.0, 0.33, 0.8):
        assert np.array_equal(matrix(copy.compute_transform(alpha)), matrix(interp.compute_transform(alpha)))
