"""Billboard (Java3D ``Billboard``): the target TransformGroup's +Z axis follows the primary View's eye."""

import math
import warnings

import numpy as np
import pytest

from scenegraph import (
    Billboard,
    BoundingSphere,
    BranchGroup,
    GeometryArray,
    IllegalArgumentException,
    Point3d,
    Point3f,
    QuadArray,
    Shape3D,
    Transform3D,
    TransformGroup,
    Vector3d,
    Vector3f,
    WakeupOnElapsedFrames,
)
from scenegraph.behaviors import BehaviorWarning
from scenegraph.math.vecmath import AxisAngle4d
from scenegraph.testing.snapshot import offscreen_universe

EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)
NOMINAL_Z = 1.0 / math.tan(math.pi / 8.0)  # setNominalViewingTransform's eye distance


def _universe():
    return offscreen_universe((16, 16))


def _place_viewer(universe, position, rotation=None):
    """Put the ViewPlatform at ``position`` (optionally rotated by a 3x3 ``rotation``)."""
    m = np.eye(4)
    if rotation is not None:
        m[:3, :3] = rotation
    m[:3, 3] = position
    universe.getViewingPlatform().getViewPlatformTransform().setTransform(Transform3D(m))


def _live_billboard(universe, billboard, parent=None, children=(), writable=True):
    """A target TG (with ``children``) under ``parent`` or the root, the billboard beside it; the target."""
    target = TransformGroup()
    if writable:
        target.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    for child in children:
        target.addChild(child)
    billboard.setTarget(target)
    billboard.setSchedulingBounds(EVERYWHERE)
    root = BranchGroup()
    holder = parent if parent is not None else root
    if parent is not None:
        root.addChild(parent)
    holder.addChild(target)
    holder.addChild(billboard)
    universe.addBranchGraph(root)
    return target


def _matrix(tg):
    return np.asarray(tg.getTransform().to_array())


def _rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# -- construction, accessors, errors -------------------------------------------------------------------------
def test_defaults_and_constants():
    b = Billboard()
    assert (Billboard.ROTATE_ABOUT_AXIS, Billboard.ROTATE_ABOUT_POINT) == (0, 1)
    assert b.getAlignmentMode() == Billboard.ROTATE_ABOUT_AXIS
    assert tuple(b.getAlignmentAxis()) == (0.0, 1.0, 0.0)
    assert tuple(b.getRotationPoint()) == (0.0, 0.0, 1.0)  # Java3D's default rotation point
    assert b.getTarget() is None and b.target is None
    assert b.getSchedulingBounds() is None  # like every behavior: no bounds, never scheduled


def test_every_java_constructor():
    tg = TransformGroup()
    assert Billboard(tg).getTarget() is tg
    by_axis = Billboard(tg, Billboard.ROTATE_ABOUT_AXIS, Vector3f(1.0, 0.0, 0.0))
    assert tuple(by_axis.getAlignmentAxis()) == (1.0, 0.0, 0.0)
    assert tuple(by_axis.getRotationPoint()) == (0.0, 0.0, 1.0)
    by_point = Billboard(tg, Billboard.ROTATE_ABOUT_POINT, Point3f(1.0, 2.0, 3.0))
    assert by_point.getAlignmentMode() == Billboard.ROTATE_ABOUT_POINT
    assert tuple(by_point.getRotationPoint()) == (1.0, 2.0, 3.0)
    assert tuple(by_point.getAlignmentAxis()) == (0.0, 1.0, 0.0)
    keywords = Billboard(tg, Billboard.ROTATE_ABOUT_POINT, point=(0.0, 0.0, 0.0))
    assert tuple(keywords.get_rotation_point()) == (0.0, 0.0, 0.0)


def test_setters_getters_both_spellings():
    b = Billboard()
    b.setAlignmentAxis(0.0, 0.0, 2.0)
    out = Vector3f()
    assert b.getAlignmentAxis(out) is out and tuple(out) == (0.0, 0.0, 2.0)  # kept as given
    b.set_alignment_axis(Vector3f(0.1, 1.0, 0.0))
    assert tuple(b.alignment_axis) == (np.float32(0.1), 1.0, 0.0)  # a Java float
    b.setRotationPoint(1.0, 2.0, 3.0)
    point = Point3f()
    assert b.getRotationPoint(point) is point and tuple(point) == (1.0, 2.0, 3.0)
    b.rotation_point = (4.0, 5.0, 6.0)
    assert tuple(b.getRotationPoint()) == (4.0, 5.0, 6.0)
    b.alignment_mode = Billboard.ROTATE_ABOUT_POINT
    assert b.getAlignmentMode() == 1
    tg = TransformGroup()
    b.target = tg
    assert b.getTarget() is tg
    b.setTarget(None)
    assert b.get_target() is None


def test_bad_input_names_the_billboard():
    b = Billboard()
    with pytest.raises(IllegalArgumentException, match="Billboard.*setAlignmentMode: 2 is neither"):
        b.setAlignmentMode(2)
    with pytest.raises(TypeError, match="Billboard.*setAlignmentMode takes an int"):
        b.setAlignmentMode(1.0)
    with pytest.raises(IllegalArgumentException, match=r"Billboard.*the axis \(0, 0, 0\) has no direction"):
        b.setAlignmentAxis(0.0, 0.0, 0.0)
    with pytest.raises(IllegalArgumentException, match="Billboard.*setRotationPoint.*not finite"):
        b.setRotationPoint(float("nan"), 0.0, 0.0)
    with pytest.raises(TypeError, match="Billboard.*setTarget takes a TransformGroup"):
        b.setTarget(BranchGroup())
    with pytest.raises(TypeError, match="takes a Vector3f .the axis. or a Point3f"):
        Billboard(TransformGroup(), Billboard.ROTATE_ABOUT_AXIS, (0.0, 1.0, 0.0))
    with pytest.raises(TypeError, match="needs the mode"):
        Billboard(TransformGroup(), axis=(1.0, 0.0, 0.0))


# -- ROTATE_ABOUT_AXIS ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("eye", [(3.0, 0.5, 4.0), (-2.0, -1.0, 1.0), (1.0, 2.0, -5.0), (-0.5, 0.0, -0.25)])
def test_rotate_about_y_turns_by_the_eye_angle_in_the_xz_plane(eye):
    universe = _universe()
    try:
        parent = TransformGroup(Transform3D(np.array([[1, 0, 0, 1.0], [0, 1, 0, 0], [0, 0, 1, -1.0],
                                                      [0, 0, 0, 1]], dtype=float)))
        target = _live_billboard(universe, Billboard(), parent)
        _place_viewer(universe, eye)
        universe.process_behaviors()
        local = np.subtract(eye, (1.0, 0.0, -1.0))  # the eye in the target's parent frame
        expected = np.eye(4)
        expected[:3, :3] = _rot_y(math.atan2(local[0], local[2]))
        np.testing.assert_allclose(_matrix(target), expected, atol=1e-12)
        z = expected[:3, :3] @ (0.0, 0.0, 1.0)  # +Z points at the eye's projection
        np.testing.assert_allclose(z[[0, 2]], local[[0, 2]] / np.hypot(local[0], local[2]), atol=1e-12)
    finally:
        universe.cleanup()


def test_rotate_about_a_tilted_axis_matches_the_projected_angle():
    axis = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    universe = _universe()
    try:
        billboard = Billboard(None, Billboard.ROTATE_ABOUT_AXIS, Vector3f(1.0, 1.0, 0.0))
        target = _live_billboard(universe, billboard)
        eye = np.array([2.0, -1.0, 3.0])
        _place_viewer(universe, eye)
        universe.process_behaviors()
        e = eye - axis * (eye @ axis)
        e /= np.linalg.norm(e)
        z = np.array([0.0, 0.0, 1.0]) - axis * axis[2]
        z /= np.linalg.norm(z)
        angle = math.atan2(np.cross(z, e) @ axis, z @ e)  # the rotation about the axis taking z onto e
        c, s = math.cos(angle), math.sin(angle)
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        rodrigues = np.eye(3) + s * k + (1 - c) * (k @ k)
        np.testing.assert_allclose(_matrix(target)[:3, :3], rodrigues, atol=1e-7)  # axis in float32
        np.testing.assert_allclose(rodrigues @ z, e, atol=1e-12)
    finally:
        universe.cleanup()


def test_follows_the_viewer_frame_by_frame_and_writes_only_on_change():
    universe = _universe()
    try:
        target = _live_billboard(universe, Billboard())
        universe.process_behaviors()  # nominal viewer on +Z: identity, which the target already is
        np.testing.assert_allclose(_matrix(target), np.eye(4), atol=1e-15)
        revision = target.revision
        universe.process_behaviors()
        assert target.revision == revision  # epsilonEquals: nothing written
        _place_viewer(universe, (NOMINAL_Z, 0.0, 0.0))
        universe.process_behaviors()
        expected = np.eye(4)
        expected[:3, :3] = _rot_y(math.pi / 2.0)
        np.testing.assert_allclose(_matrix(target), expected, atol=1e-12)
        assert target.revision != revision
    finally:
        universe.cleanup()


def test_degenerate_cases_give_the_identity():
    universe = _universe()
    try:
        on_axis = _live_billboard(universe, Billboard())
        along_z = _live_billboard(universe, Billboard(None, Billboard.ROTATE_ABOUT_AXIS, Vector3f(0, 0, 1)))
        for tg in (on_axis, along_z):
            tg.setTransform(Transform3D(np.diag([2.0, 2.0, 2.0, 1.0])))
        _place_viewer(universe, (0.0, 5.0, 0.0))  # straight above: no direction in the XZ plane
        universe.process_behaviors()
        np.testing.assert_array_equal(_matrix(on_axis), np.eye(4))
        np.testing.assert_array_equal(_matrix(along_z), np.eye(4))
    finally:
        universe.cleanup()


# -- ROTATE_ABOUT_POINT --------------------------------------------------------------------------------------
@pytest.mark.parametrize("roll", [0.0, 0.4, -2.0])
@pytest.mark.parametrize("eye", [(2.0, 1.5, 3.0), (-1.0, 0.5, -2.0), (0.3, -2.0, 0.5)])
def test_rotate_about_point_aims_z_at_the_eye_and_y_up_the_view(eye, roll):
    point = np.array([0.5, -0.25, 1.0])
    universe = _universe()
    try:
        billboard = Billboard(None, Billboard.ROTATE_ABOUT_POINT, Point3f(*point))
        target = _live_billboard(universe, billboard)
        _place_viewer(universe, eye, _rot_z(roll))
        universe.process_behaviors()
        z = np.asarray(eye) / np.linalg.norm(eye)  # eyeVec: the eye from the local origin
        up = _rot_z(roll) @ (0.0, 1.0, 0.0)  # the View's +Y in the world
        y = up - z * (up @ z)
        y /= np.linalg.norm(y)
        rotation = np.column_stack([np.cross(y, z), y, z])
        expected = np.eye(4)
        expected[:3, :3] = rotation
        expected[:3, 3] = point - rotation @ point  # about the rotation point
        np.testing.assert_allclose(_matrix(target), expected, atol=1e-9)
    finally:
        universe.cleanup()


def test_rotate_about_point_with_the_eye_on_z_keeps_the_identity():
    universe = _universe()
    try:
        target = _live_billboard(universe, Billboard(None, Billboard.ROTATE_ABOUT_POINT, Point3f(0, 0, 0)))
        universe.process_behaviors()  # nominal viewer on +Z, upright
        np.testing.assert_allclose(_matrix(target), np.eye(4), atol=1e-12)
    finally:
        universe.cleanup()


def test_matches_java3d_step_for_step():
    """ROTATE_ABOUT_POINT built the way Java3D does it (zRotate, then yRotate, about the point)."""
    universe = _universe()
    try:
        target = _live_billboard(universe, Billboard(None, Billboard.ROTATE_ABOUT_POINT, Point3f(0, 0, 1)))
        _place_viewer(universe, (1.0, 0.0, 1.0))
        universe.process_behaviors()
        # eye direction (1, 0, 1)/sqrt2: Java3D's zRotate is -acos(1/sqrt2) about eyeVec x Z,
        # (0, -1/sqrt2, 0),
        # which is +45 degrees about +Y; the view is upright, so yRotate is the identity
        z_rotate = Transform3D()
        z_rotate.set(AxisAngle4d(0.0, -1.0 / math.sqrt(2.0), 0.0, -math.pi / 4.0))
        expected = np.eye(4)
        expected[:3, :3] = _rot_y(math.pi / 4.0)
        np.testing.assert_allclose(np.asarray(z_rotate.to_array()), expected, atol=1e-15)
        expected[:3, 3] = (0.0, 0.0, 1.0) - expected[:3, :3] @ (0.0, 0.0, 1.0)
        np.testing.assert_allclose(_matrix(target), expected, atol=1e-12)
    finally:
        universe.cleanup()


# -- scheduling ----------------------------------------------------------------------------------------------
def test_no_target_is_a_no_op_that_stays_armed():
    universe = _universe()
    try:
        billboard = Billboard()
        billboard.setSchedulingBounds(EVERYWHERE)
        root = BranchGroup()
        root.addChild(billboard)
        universe.addBranchGraph(root)
        for _ in range(2):
            assert billboard in universe.process_behaviors()
        condition = billboard.getWakeupCondition()
        assert isinstance(condition, WakeupOnElapsedFrames) and condition.getElapsedFrameCount() == 0
        assert condition.isPassive()  # Java3D: WakeupOnElapsedFrames(0, true)
    finally:
        universe.cleanup()


def test_without_scheduling_bounds_it_never_runs():
    universe = _universe()
    try:
        billboard = Billboard()
        target = _live_billboard(universe, billboard)
        billboard.setSchedulingBounds(None)
        _place_viewer(universe, (3.0, 0.0, 0.0))
        assert billboard not in universe.process_behaviors()
        np.testing.assert_array_equal(_matrix(target), np.eye(4))
    finally:
        universe.cleanup()


def test_a_target_without_write_capability_is_reported():
    universe = _universe()
    try:
        billboard = Billboard()
        _live_billboard(universe, billboard, writable=False)
        _place_viewer(universe, (3.0, 0.0, 0.0))
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            universe.process_behaviors()
        assert any(issubclass(w.category, BehaviorWarning) and "Billboard" in str(w.message) for w in caught)
    finally:
        universe.cleanup()


def test_clone_tree_moves_the_target_to_its_copy():
    root = BranchGroup()
    target = TransformGroup()
    billboard = Billboard(target, Billboard.ROTATE_ABOUT_POINT, Point3f(1.0, 2.0, 3.0))
    billboard.setAlignmentAxis(1.0, 0.0, 0.0)
    billboard.setSchedulingBounds(EVERYWHERE)
    root.addChild(target)
    root.addChild(billboard)
    copy = root.cloneTree()
    new_target, new_billboard = copy.getChild(0), copy.getChild(1)
    assert isinstance(new_billboard, Billboard) and new_billboard is not billboard
    assert new_billboard.getTarget() is new_target
    assert new_billboard.getAlignmentMode() == Billboard.ROTATE_ABOUT_POINT
    assert tuple(new_billboard.getAlignmentAxis()) == (1.0, 0.0, 0.0)
    assert tuple(new_billboard.getRotationPoint()) == (1.0, 2.0, 3.0)


# -- drawn ---------------------------------------------------------------------------------------------------
def _white_quad(half):
    q = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
    q.setCoordinates(0, [-half, -half, 0.0, half, -half, 0.0, half, half, 0.0, -half, half, 0.0])
    q.setColors(0, [1.0] * 12)
    return Shape3D(q)


@pytest.mark.gl
def test_a_billboarded_quad_faces_a_viewer_looking_from_the_side():
    size = 64
    universe = offscreen_universe((size, size))
    try:
        billboard = Billboard()
        target = _live_billboard(universe, billboard, children=[_white_quad(0.5)])
        # the viewer on +X looking back at the origin (the platform turned 90 degrees about Y)
        _place_viewer(universe, (NOMINAL_Z, 0.0, 0.0), _rot_y(math.pi / 2.0))
        lit = np.asarray(universe.getCanvas().render()).astype(int).sum(axis=2) > 384
        # the quad spans half the window's width (x in [-1, 1] at the nominal distance) and height
        rows, cols = np.nonzero(lit)
        assert abs(int(lit.sum()) - (size // 2) ** 2) <= 2 * size
        assert abs((cols.max() - cols.min() + 1) - size // 2) <= 2
        assert abs((rows.max() - rows.min() + 1) - size // 2) <= 2
        assert abs((cols.min() + cols.max()) / 2 - (size - 1) / 2) <= 1.0  # centred
        billboard.setEnable(False)
        target.setTransform(Transform3D())  # edge-on again: nothing (or a sliver) drawn
        edge_on = np.asarray(universe.getCanvas().render()).astype(int).sum(axis=2) > 384
        assert edge_on.sum() <= 2 * size
    finally:
        universe.cleanup()
