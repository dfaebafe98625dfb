"""Interpolators: Java3D's computeTransform arithmetic, and the per-frame loop under a live universe.

The expected matrices are derived by hand from the Java3D sources
(``RotationInterpolator.computeTransform`` etc.): ``axis · M(α) · axis⁻¹`` with
``M`` the class's local transform, the parameters rounded to float as Java
stores them.  The live tests run the universe's scheduler at chosen times of
its ManualClock.
"""

import math

import numpy as np
import pytest

from scenegraph import (
    BoundingSphere, BranchGroup, CapabilityNotSetException, ColorInterpolator, Group, Material,
    PositionInterpolator, RotationInterpolator, ScaleInterpolator, SingularMatrixException, Switch,
    SwitchValueInterpolator, Transform3D, TransformGroup, TransformInterpolator, TransparencyAttributes,
    TransparencyInterpolator, WakeupOnElapsedFrames,
)
from scenegraph.behaviors.alpha import Alpha
from scenegraph.behaviors.scheduler import BehaviorWarning
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

F = np.float32


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], float)


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], float)


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], float)


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(s):
    return np.diag([s, s, s, 1.0])


def t3d(m):
    return Transform3D(np.asarray(m, float))


def matrix(t):
    return np.array(t.to_array(), float).reshape(4, 4)


def blend(a, low, high):
    """Java's ``(1.0 - alphaValue) * low + alphaValue * high``: float operands, double arithmetic."""
    a, low, high = float(F(a)), float(F(low)), float(F(high))
    return (1.0 - a) * low + a * high


# -- computeTransform ----------------------------------------------------------------------------
def test_rotation_defaults_are_java3d_s():
    r = RotationInterpolator(Alpha(), TransformGroup())
    assert r.getMinimumAngle() == 0.0
    assert r.getMaximumAngle() == float(F(2 * math.pi)) == 6.2831854820251465
    assert np.array_equal(matrix(r.getTransformAxis()), np.eye(4))


@pytest.mark.parametrize("alpha", [0.0, 0.25, 0.3, 0.5, 1.0])
def test_rotation_is_rot_y_of_the_blended_angle(alpha):
    r = RotationInterpolator(Alpha(), TransformGroup())
    expected = rot_y(blend(alpha, 0.0, 2 * math.pi))
    assert np.allclose(matrix(r.compute_transform(alpha)), expected, atol=1e-6)


def test_rotation_about_a_turned_axis():
    """axis = rotZ(π/2), angle π/2: the Y axis turned onto -X, so the result is rotX(-π/2)."""
    axis = Transform3D()
    axis.rotZ(math.pi / 2)
    r = RotationInterpolator(Alpha(), TransformGroup(), axis, 0.0, math.pi / 2)
    assert np.allclose(matrix(r.computeTransform(1.0, Transform3D())), rot_x(-math.pi / 2), atol=1e-6)


def test_rotation_with_a_general_axis_is_axis_m_axis_inverse():
    axis_m = translation(1, 2, 3) @ rot_x(0.4) @ rot_z(-0.7)
    r = RotationInterpolator(Alpha(), TransformGroup(), t3d(axis_m), -1.0, 2.0)
    expected = axis_m @ rot_y(blend(0.3, -1.0, 2.0)) @ np.linalg.inv(axis_m)
    assert np.allclose(matrix(r.compute_transform(0.3)), expected, atol=1e-6)


def test_compute_transform_fills_the_given_transform():
    r = RotationInterpolator(Alpha(), TransformGroup())
    out = Transform3D()
    assert r.computeTransform(0.25, out) is out
    assert np.allclose(matrix(out), rot_y(blend(0.25, 0.0, 2 * math.pi)), atol=1e-6)


def test_position_translates_along_the_axis_x():
    p = PositionInterpolator(Alpha(), TransformGroup())
    assert (p.getStartPosition(), p.getEndPosition()) == (0.0, 1.0)
    assert np.allclose(matrix(p.compute_transform(0.3)), translation(blend(0.3, 0, 1), 0, 0), atol=1e-6)
    axis = Transform3D()
    axis.rotZ(math.pi / 2)
    p = PositionInterpolator(Alpha(), TransformGroup(), axis, -2.0, 6.0)
    assert np.allclose(matrix(p.compute_transform(0.75)), translation(0, 4, 0), atol=1e-6)


def test_scale_about_the_axis_origin():
    s = ScaleInterpolator(Alpha(), TransformGroup())
    assert (s.getMinimumScale(), s.getMaximumScale()) == (float(F(0.1)), 1.0)
    assert np.allclose(matrix(s.compute_transform(0.5)), scaling(blend(0.5, 0.1, 1.0)), atol=1e-6)
    s = ScaleInterpolator(Alpha(), TransformGroup(), t3d(translation(1, 0, 0)), 1.0, 3.0)
    expected = translation(1, 0, 0) @ scaling(2.0) @ translation(-1, 0, 0)
    assert np.allclose(matrix(s.compute_transform(0.5)), expected, atol=1e-6)


def test_setters_round_to_float():
    r = RotationInterpolator(Alpha(), TransformGroup())
    r.setMaximumAngle(0.1)
    assert r.getMaximumAngle() == float(F(0.1))
    p = PositionInterpolator()
    p.setStartPosition(1 / 3)
    assert p.getStartPosition() == float(F(1 / 3))


def test_transform_axis_is_copied_and_its_inverse_checked():
    axis = Transform3D()
    axis.rotX(0.5)
    r = RotationInterpolator(Alpha(), TransformGroup())
    r.setTransformAxis(axis)
    axis.rotX(0.1)
    got = r.getTransformAxis()
    assert np.allclose(matrix(got), rot_x(0.5))
    got.setIdentity()
    assert np.allclose(matrix(r.getAxisOfRotation()), rot_x(0.5))
    with pytest.raises(SingularMatrixException):
        r.setTransformAxis(t3d(np.diag([1.0, 0.0, 1.0, 1.0])))


def test_bad_arguments_name_the_interpolator():
    with pytest.raises(TypeError, match="RotationInterpolator.*TransformGroup"):
        RotationInterpolator(Alpha(), Material())
    with pytest.raises(TypeError, match="Alpha"):
        RotationInterpolator(0.5, TransformGroup())
    with pytest.raises(TypeError, match="setMinimumAngle"):
        RotationInterpolator().setMinimumAngle("x")
    with pytest.raises(TypeError, match="abstract"):
        TransformInterpolator()


# -- live: the frame loop ---------------------------------------------------------------------
@pytest.fixture
def live():
    """``live(*nodes)``: put the nodes in a live SimpleUniverse; returns (universe, clock)."""
    universes = []

    def make(*nodes):
        universe = SimpleUniverse(offscreen_canvas((32, 32)))
        universe.getViewingPlatform().setNominalViewingTransform()
        root = BranchGroup()
        for node in nodes:
            if hasattr(node, "setSchedulingBounds"):
                node.setSchedulingBounds(BoundingSphere())
            root.addChild(node)
        universe.addBranchGraph(root)
        universes.append(universe)
        return universe, universe.get_clock()

    yield make
    for universe in universes:
        universe.cleanup()


def spin_group():
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    return tg


def test_live_rotation_at_1000_ms_is_a_quarter_turn(live):
    tg = spin_group()
    universe, clock = live(tg, RotationInterpolator(Alpha(-1, 4000), tg))
    clock.set_time(1000)
    universe.process_behaviors()
    assert np.allclose(matrix(tg.getTransform()), rot_y(math.pi / 2), atol=1e-6)
    clock.set_time(2000)
    universe.process_behaviors()
    assert np.allclose(matrix(tg.getTransform()), rot_y(math.pi), atol=1e-6)


def test_target_written_only_when_the_alpha_value_changes(live):
    tg = spin_group()
    rot = RotationInterpolator(Alpha(-1, 4000), tg)
    universe, clock = live(tg, rot)
    clock.set_time(1000)
    assert universe.process_behaviors() == [rot]
    tg.setTransform(Transform3D())  # same time, same value: the next frame leaves it alone
    assert universe.process_behaviors() == [rot]
    assert np.array_equal(matrix(tg.getTransform()), np.eye(4))
    clock.set_time(3000)
    universe.process_behaviors()
    assert np.allclose(matrix(tg.getTransform()), rot_y(3 * math.pi / 2), atol=1e-6)


def test_re_arms_every_frame_then_passive_when_finished(live):
    tg = spin_group()
    rot = RotationInterpolator(Alpha(1, 1000), tg)
    universe, clock = live(tg, rot)
    clock.set_time(500)
    universe.process_behaviors()
    armed = rot.getWakeupCondition()
    assert isinstance(armed, WakeupOnElapsedFrames) and armed.getElapsedFrameCount() == 0 and not armed.isPassive()
    clock.set_time(1500)
    universe.process_behaviors()
    armed = rot.getWakeupCondition()
    assert isinstance(armed, WakeupOnElapsedFrames) and armed.isPassive()
    assert np.allclose(matrix(tg.getTransform()), rot_y(float(F(2 * math.pi))), atol=1e-6)


def test_paused_alpha_arms_the_passive_criterion(live):
    tg = spin_group()
    alpha = Alpha(-1, 4000)
    rot = RotationInterpolator(alpha, tg)
    universe, clock = live(tg, rot)
    clock.set_time(1000)
    alpha.pause()
    universe.process_behaviors()
    assert rot.getWakeupCondition().isPassive()
    assert np.allclose(matrix(tg.getTransform()), rot_y(math.pi / 2), atol=1e-6)


def test_without_alpha_nothing_is_written(live):
    tg = spin_group()
    tg.setTransform(t3d(translation(1, 2, 3)))
    rot = RotationInterpolator(None, tg)
    universe, clock = live(tg, rot)
    clock.set_time(1000)
    assert universe.process_behaviors() == [rot]
    assert np.array_equal(matrix(tg.getTransform()), translation(1, 2, 3))
    assert rot.getWakeupCondition().isPassive()


def test_live_target_without_write_capability_is_reported(live):
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_READ)
    rot = RotationInterpolator(Alpha(-1, 4000), tg)
    universe, clock = live(tg, rot)
    clock.set_time(1000)
    with pytest.warns(BehaviorWarning, match="CapabilityNotSetException.*ALLOW_TRANSFORM_WRITE"):
        universe.process_behaviors()
    assert rot.getWakeupCondition() is None
    assert np.array_equal(matrix(tg.getTransform()), np.eye(4))
    with pytest.raises(CapabilityNotSetException):
        tg.setTransform(Transform3D())


def test_set_alpha_on_a_live_interpolator_reads_the_universe_clock(live):
    tg = spin_group()
    rot = RotationInterpolator(None, tg)
    universe, clock = live(tg, rot)
    rot.setAlpha(Alpha(-1, 4000))
    clock.set_time(2000)
    universe.process_behaviors()
    assert rot.getAlpha().value() == F(0.5)


def test_clone_tree_moves_the_target_and_copies_the_alpha():
    root = BranchGroup()
    tg = TransformGroup()
    alpha = Alpha(-1, 4000)
    root.addChild(tg)
    tg.addChild(RotationInterpolator(alpha, tg, t3d(rot_x(0.3)), 0.5, 1.5))
    copy = root.cloneTree()
    copy_tg = copy.getChild(0)
    rot = copy_tg.getChild(0)
    assert rot.getTarget() is copy_tg
    assert rot.getAlpha() is not alpha and rot.getAlpha().getIncreasingAlphaDuration() == 4000
    assert (rot.getMinimumAngle(), rot.getMaximumAngle()) == (0.5, 1.5)
    assert np.allclose(matrix(rot.getTransformAxis()), rot_x(0.3))


# -- value interpolators -------------------------------------------------------------------------
def java_color(a, start, end):
    a = F(a)
    return tuple(float(F(F(F(1) - a) * F(s)) + F(a * F(e))) for s, e in zip(start, end))


def test_color_goes_to_diffuse_unless_the_target_can_be_read(live):
    material = Material()
    material.setColorTarget(Material.SPECULAR)
    material.clearCapability(Material.ALLOW_COMPONENT_READ)  # set by default; cleared, Java3D writes DIFFUSE
    color = ColorInterpolator(Alpha(-1, 4000), material, (0, 0, 0), (1.0, 0.5, 0.2))
    universe, clock = live(color)
    clock.set_time(1000)
    universe.process_behaviors()
    assert tuple(material.getDiffuseColor()) == java_color(0.25, (0, 0, 0), (1.0, 0.5, 0.2))
    assert tuple(material.getSpecularColor()) == (1.0, 1.0, 1.0)


@pytest.mark.parametrize("target, written", [
    (Material.AMBIENT, ("ambient",)), (Material.DIFFUSE, ("diffuse",)),
    (Material.AMBIENT_AND_DIFFUSE, ("ambient", "diffuse")), (Material.EMISSIVE, ("emissive",)),
    (Material.SPECULAR, ("specular",)),
])
def test_color_target_chooses_the_material_color(live, target, written):
    material = Material()  # ALLOW_COMPONENT_READ is set by default: the colour target is read
    material.setColorTarget(target)
    before = {k: tuple(getattr(material, f"get_{k}_color")()) for k in ("ambient", "diffuse", "emissive", "specular")}
    color = ColorInterpolator(Alpha(-1, 4000), material, (0.2, 0.4, 0.6), (1.0, 0.0, 0.5))
    universe, clock = live(color)
    clock.set_time(3000)
    universe.process_behaviors()
    for k, old in before.items():
        now = tuple(getattr(material, f"get_{k}_color")())
        assert now == (java_color(0.75, (0.2, 0.4, 0.6), (1.0, 0.0, 0.5)) if k in written else old), k


def test_color_defaults_and_getters_fill():
    from scenegraph import Color3f

    color = ColorInterpolator(Alpha(), Material())
    out = Color3f()
    assert color.getStartColor(out) is out and tuple(out) == (0.0, 0.0, 0.0)
    assert tuple(color.getEndColor()) == (1.0, 1.0, 1.0)


def test_transparency_is_the_float_of_the_blend(live):
    attrs = TransparencyAttributes()
    trans = TransparencyInterpolator(Alpha(-1, 4000), attrs, 0.2, 0.6)
    universe, clock = live(trans)
    clock.set_time(1000)
    universe.process_behaviors()
    assert attrs.getTransparency() == float(F(blend(0.25, 0.2, 0.6)))
    default = TransparencyInterpolator()
    assert (default.getMinimumTransparency(), default.getMaximumTransparency()) == (0.0, 1.0)


def test_switch_value_child_index_rounds_at_half():
    sw = Switch()
    for _ in range(4):
        sw.addChild(Group())
    up = SwitchValueInterpolator(Alpha(), sw)
    assert (up.getFirstChildIndex(), up.getLastChildIndex()) == (0, 3)
    sw.addChild(Group())  # counted at construction: not reached
    assert [up._child_index(a) for a in (0.0, 0.16, 0.17, 0.5, 0.83, 0.84, 1.0)] == [0, 0, 1, 2, 2, 3, 3]
    down = SwitchValueInterpolator(Alpha(), sw, 4, 1)
    assert [down._child_index(a) for a in (0.0, 0.5, 1.0)] == [4, 2, 1]
    with pytest.raises(TypeError, match="both"):
        SwitchValueInterpolator(Alpha(), sw, 1)


def test_switch_value_live_sets_which_child(live):
    sw = Switch()
    sw.setCapability(Switch.ALLOW_SWITCH_WRITE)
    for _ in range(4):
        sw.addChild(Group())
    interp = SwitchValueInterpolator(Alpha(-1, 4000), sw)
    universe, clock = live(sw, interp)
    clock.set_time(2000)
    universe.process_behaviors()
    assert sw.getWhichChild() == 2


# -- subclasses and re-writes -------------------------------------------------------------------
class _Tilt(TransformInterpolator):
    """A Java-style subclass: only ``computeTransform`` is written, as in Java3D."""

    def computeTransform(self, alphaValue, transform):
        transform.rotZ(alphaValue)
        return transform


def test_java_style_compute_transform_override_is_used_by_the_frame_loop(live):
    tg = spin_group()
    tilt = _Tilt(Alpha(-1, 4000), tg)
    universe, clock = live(tg, tilt)
    clock.set_time(2000)
    universe.process_behaviors()
    assert np.allclose(matrix(tg.getTransform()), rot_z(0.5), atol=1e-6)


def test_color_target_change_rewrites_at_the_same_alpha(live):
    material = Material()
    color = ColorInterpolator(Alpha(-1, 4000), material, (0, 0, 0), (1, 1, 1))
    universe, clock = live(color)
    clock.set_time(1000)
    universe.process_behaviors()
    material.setColorTarget(Material.EMISSIVE)
    universe.process_behaviors()  # same time, same alpha value: written again for the new target
    assert tuple(material.getEmissiveColor()) == (0.25, 0.25, 0.25)


def test_clone_tree_with_a_target_outside_the_copy_is_a_dangling_reference():
    from scenegraph import DanglingReferenceException

    material = Material()
    root = BranchGroup()
    root.addChild(ColorInterpolator(Alpha(), material))
    with pytest.raises(DanglingReferenceException):
        root.cloneTree()
    copy = root.cloneTree(False, True)  # allowDanglingReferences: the copy shares the Material
    assert copy.getChild(0).getTarget() is material
