"""OrientedShape3D (Java3D ``OrientedShape3D``): a Shape3D drawn turned towards each view's eye."""

import math

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    CapabilityNotSetException,
    GeometryArray,
    IllegalArgumentException,
    Locale,
    Point3f,
    QuadArray,
    Shape3D,
    Transform3D,
    TransformGroup,
    Vector3f,
    VirtualUniverse,
)
from scenegraph.backend._oriented import METERS_PER_PIXEL, orientation
from scenegraph.nodes.oriented_shape3d import OrientedShape3D
from scenegraph.render.data import CameraData, OrientData
from scenegraph.render.extract import SceneExtractor
from scenegraph.testing.snapshot import offscreen_universe

NOMINAL_Z = 1.0 / math.tan(math.pi / 8.0)  # setNominalViewingTransform's eye distance
AXIS, POINT, NONE = OrientedShape3D.ROTATE_ABOUT_AXIS, OrientedShape3D.ROTATE_ABOUT_POINT, OrientedShape3D.ROTATE_NONE


def _quad(half=0.5):
    q = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
    q.setCoordinates(0, [-half, -half, 0.0, half, -half, 0.0, half, half, 0.0, -half, half, 0.0])
    q.setColors(0, [1.0] * 12)
    return q


def _rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _look_from(eye, up=(0.0, 1.0, 0.0)):
    """The rotation of a camera at ``eye`` looking at the origin (its -Z towards it), +Y towards ``up``."""
    z = np.asarray(eye, float) / np.linalg.norm(eye)
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _pose(position, rotation=None):
    m = np.eye(4)
    if rotation is not None:
        m[:3, :3] = rotation
    m[:3, 3] = position
    return m


# -- construction, accessors, capabilities, errors -----------------------------------------------------------
def test_defaults_constants_and_capability_bits():
    s = OrientedShape3D()
    assert isinstance(s, Shape3D)
    assert (AXIS, POINT, NONE) == (0, 1, 2)
    assert s.getAlignmentMode() == AXIS
    assert tuple(s.getAlignmentAxis()) == (0.0, 1.0, 0.0)
    assert tuple(s.getRotationPoint()) == (0.0, 0.0, 1.0)
    assert s.getConstantScaleEnable() is False and s.getScale() == 1.0
    bits = [OrientedShape3D.ALLOW_MODE_READ, OrientedShape3D.ALLOW_MODE_WRITE, OrientedShape3D.ALLOW_AXIS_READ,
            OrientedShape3D.ALLOW_AXIS_WRITE, OrientedShape3D.ALLOW_POINT_READ, OrientedShape3D.ALLOW_POINT_WRITE,
            OrientedShape3D.ALLOW_SCALE_READ, OrientedShape3D.ALLOW_SCALE_WRITE]
    assert bits == list(range(20, 28))
    for bit in bits:  # Java3D 1.4+: the read bits are set by default, the write bits clear
        assert s.getCapability(bit) == (bit % 2 == 0)
    assert s.getCapability(Shape3D.ALLOW_GEOMETRY_READ) and s.getGeometry() is None


def test_every_java_constructor():
    geom, app = _quad(), Appearance()
    s = OrientedShape3D(geom, app, POINT, Vector3f(1.0, 0.0, 0.0))
    assert (s.getGeometry(), s.getAppearance(), s.getAlignmentMode()) == (geom, app, POINT)
    assert tuple(s.getAlignmentAxis()) == (1.0, 0.0, 0.0) and tuple(s.getRotationPoint()) == (0.0, 0.0, 1.0)
    s = OrientedShape3D(geom, app, AXIS, Point3f(1.0, 2.0, 3.0))
    assert tuple(s.getRotationPoint()) == (1.0, 2.0, 3.0) and tuple(s.getAlignmentAxis()) == (0.0, 1.0, 0.0)
    s = OrientedShape3D(geom, app, NONE, Vector3f(0.0, 0.0, 2.0), True, 0.25)
    assert s.getAlignmentMode() == NONE and tuple(s.getAlignmentAxis()) == (0.0, 0.0, 2.0)
    assert s.getConstantScaleEnable() is True and s.getScale() == 0.25
    s = OrientedShape3D(geom, app, POINT, Point3f(0.0, 1.0, 0.0), False, 2.0)
    assert tuple(s.getRotationPoint()) == (0.0, 1.0, 0.0) and not s.getConstantScaleEnable() and s.getScale() == 2.0
    s = OrientedShape3D(geom, None, POINT, point=(0.1, 0.2, 0.3))  # a plain sequence by keyword
    assert tuple(s.getRotationPoint()) == pytest.approx((0.1, 0.2, 0.3))
    assert s.getRotationPoint().x == np.float32(0.1)  # Java floats


def test_setters_getters_both_spellings_and_fill_arguments():
    s = OrientedShape3D()
    s.setAlignmentMode(POINT)
    assert s.alignment_mode == POINT
    s.alignment_mode = NONE
    assert s.get_alignment_mode() == NONE
    s.setAlignmentAxis(1.0, 2.0, 2.0)
    assert tuple(s.alignment_axis) == (1.0, 2.0, 2.0)
    assert s.render_orientation()[1] == pytest.approx((1 / 3, 2 / 3, 2 / 3))
    s.set_alignment_axis(Vector3f(0.0, 3.0, 0.0))
    out = Vector3f()
    assert s.getAlignmentAxis(out) is out and tuple(out) == (0.0, 3.0, 0.0)
    s.setRotationPoint(Point3f(4.0, 5.0, 6.0))
    p = Point3f()
    assert s.getRotationPoint(p) is p and tuple(p) == (4.0, 5.0, 6.0)
    s.rotation_point = (1.0, 1.0, 1.0)
    assert tuple(s.getRotationPoint()) == (1.0, 1.0, 1.0)
    s.setConstantScaleEnable(True)
    s.setScale(0.5)
    assert s.constant_scale_enable is True and s.scale == 0.5
    s.scale = 3
    assert s.getScale() == 3.0 and isinstance(s.getScale(), float)


def test_bad_input_names_the_shape():
    s = OrientedShape3D()
    s.setName("label")
    with pytest.raises(IllegalArgumentException, match="label.*ROTATE_NONE"):
        s.setAlignmentMode(3)
    with pytest.raises(TypeError, match="label"):
        s.setAlignmentMode("axis")
    with pytest.raises(IllegalArgumentException, match="label.*no direction"):
        s.setAlignmentAxis(0.0, 0.0, 0.0)
    with pytest.raises(IllegalArgumentException, match="label"):
        s.setRotationPoint(math.nan, 0.0, 0.0)
    with pytest.raises(IllegalArgumentException, match="label"):
        s.setScale(math.inf)
    with pytest.raises(TypeError, match="label"):
        s.setConstantScaleEnable("yes")
    with pytest.raises(TypeError):
        OrientedShape3D(_quad(), None, AXIS, (0.0, 1.0, 0.0))  # a plain tuple: axis or point?
    with pytest.raises(TypeError):
        OrientedShape3D(_quad(), None, None, Vector3f(0.0, 1.0, 0.0))  # no mode
    with pytest.raises(TypeError):
        OrientedShape3D(_quad(), None, AXIS, Vector3f(0.0, 1.0, 0.0), True)  # flag without scale
    assert s.getAlignmentMode() == AXIS and tuple(s.getAlignmentAxis()) == (0.0, 1.0, 0.0)  # unchanged


def test_capabilities_when_live_or_compiled():
    s = OrientedShape3D(_quad(), None, AXIS, Vector3f(0.0, 1.0, 0.0))
    s.clearCapability(OrientedShape3D.ALLOW_SCALE_READ)
    root = BranchGroup()
    root.addChild(s)
    root.compile()
    assert s.getAlignmentMode() == AXIS and tuple(s.getAlignmentAxis()) == (0.0, 1.0, 0.0)  # read bits set
    writes = [(lambda: s.setAlignmentMode(POINT), "ALLOW_MODE_WRITE"),
              (lambda: s.setAlignmentAxis(1.0, 0.0, 0.0), "ALLOW_AXIS_WRITE"),
              (lambda: s.setRotationPoint(0.0, 0.0, 0.0), "ALLOW_POINT_WRITE"),
              (lambda: s.setConstantScaleEnable(True), "ALLOW_SCALE_WRITE"),
              (lambda: s.setScale(2.0), "ALLOW_SCALE_WRITE")]
    for call, _bit in writes:
        with pytest.raises(CapabilityNotSetException):
            call()
    for read in (s.getScale, s.getConstantScaleEnable):
        with pytest.raises(CapabilityNotSetException):
            read()
    live = OrientedShape3D()
    for bit in (OrientedShape3D.ALLOW_MODE_WRITE, OrientedShape3D.ALLOW_SCALE_WRITE):
        live.setCapability(bit)
    universe = VirtualUniverse()
    branch = BranchGroup()
    branch.addChild(live)
    Locale(universe).addBranchGraph(branch)
    live.setAlignmentMode(NONE)
    live.setScale(4.0)
    assert live.getAlignmentMode() == NONE and live.getScale() == 4.0
    with pytest.raises(CapabilityNotSetException):
        live.setRotationPoint(0.0, 0.0, 0.0)


def test_clone_node_copies_the_orientation_and_shares_components():
    geom, app = _quad(), Appearance()
    s = OrientedShape3D(geom, app, POINT, Point3f(1.0, 2.0, 3.0), True, 0.5)
    s.setAlignmentAxis(1.0, 0.0, 0.0)
    s.setCapability(OrientedShape3D.ALLOW_AXIS_WRITE)
    copy = s.cloneNode(False)
    assert type(copy) is OrientedShape3D and copy is not s
    assert copy.getGeometry() is geom and copy.getAppearance() is app
    assert copy.getAlignmentMode() == POINT and tuple(copy.getRotationPoint()) == (1.0, 2.0, 3.0)
    assert tuple(copy.getAlignmentAxis()) == (1.0, 0.0, 0.0)
    assert copy.getConstantScaleEnable() and copy.getScale() == 0.5
    assert copy.getCapability(OrientedShape3D.ALLOW_AXIS_WRITE)
    group = BranchGroup()
    group.addChild(s)
    tree_copy = group.cloneTree(True).getChild(0)
    assert type(tree_copy) is OrientedShape3D and tree_copy.getGeometry() is not geom
    assert tree_copy.render_orientation() == s.render_orientation()


# -- the seam: plain data for the backend ---------------------------------------------------------------------
def test_the_extractor_hands_the_orientation_over_and_never_merges_it():
    universe = VirtualUniverse()
    root = BranchGroup()
    oriented = OrientedShape3D(_quad(), None, AXIS, Vector3f(0.0, 2.0, 0.0))
    oriented.setCapability(OrientedShape3D.ALLOW_MODE_WRITE)
    unturned = OrientedShape3D(_quad(), None, NONE, Point3f(0.0, 0.0, 0.0))
    plain = Shape3D(_quad())
    for node in (oriented, unturned, plain):
        root.addChild(node)
    root.compile()
    Locale(universe).addBranchGraph(root)
    extractor = SceneExtractor(universe)
    extractor.sync()
    item = extractor.items[(id(oriented),)]
    assert item.orient == OrientData(AXIS, (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), False, 1.0)
    assert item.static is False  # Java3D: DONT_MERGE
    assert extractor.items[(id(unturned),)].orient is None  # ROTATE_NONE, no constant scale: a plain shape
    assert extractor.items[(id(plain),)].orient is None and extractor.items[(id(plain),)].static
    oriented.setAlignmentMode(POINT)  # live: the next sync re-reports it
    diff = extractor.sync()
    assert item in diff.restyled and item.orient.mode == POINT
    assert extractor.sync().is_empty()
    extractor.close()


# -- the arithmetic (no GL) -------------------------------------------------------------------------------------
def _camera(pose, width=64):
    return CameraData("perspective", math.pi / 4, 1.0, 1.0, 1.0, 0.1, 100.0, pose, width, width)


def test_about_axis_turns_by_the_projected_eye_angle_whatever_the_transform_above():
    parent = _pose((1.0, -2.0, 0.5), _rot_y(0.3))
    eye_local = np.array([2.0, 1.5, -1.0])
    eye = parent @ [*eye_local, 1.0]
    m = np.array(orientation(OrientData(AXIS), parent, _camera(_pose(eye[:3])), np.eye(4)))
    theta = math.atan2(eye_local[0], eye_local[2])  # the rotation about +Y taking +Z onto the eye's xz part
    assert np.allclose(m[:3, :3], _rot_y(theta), atol=1e-12) and np.allclose(m[:3, 3], 0.0)
    # eye on the axis, or an axis along Z: the identity
    on_axis = orientation(OrientData(AXIS), np.eye(4), _camera(_pose((0.0, 5.0, 0.0))), np.eye(4))
    along_z = orientation(OrientData(AXIS, (0.0, 0.0, 1.0)), np.eye(4), _camera(_pose((1.0, 0.0, 3.0))), np.eye(4))
    assert np.array_equal(on_axis, np.eye(4)) and np.array_equal(along_z, np.eye(4))


def test_about_point_aims_z_at_the_eye_and_y_up_the_view():
    eye = np.array([1.5, 2.0, 2.5])
    camera_rotation = _look_from(eye, up=(0.3, 1.0, 0.0))
    rp = np.array([0.0, 0.0, 1.0])
    m = np.array(orientation(OrientData(POINT, point=tuple(rp)), np.eye(4), _camera(_pose(eye, camera_rotation)),
                             np.eye(4)))
    z = eye / np.linalg.norm(eye)
    up = camera_rotation[:, 1]
    y = up - (up @ z) * z
    y /= np.linalg.norm(y)
    r = np.column_stack([np.cross(y, z), y, z])
    assert np.allclose(m[:3, :3], r, atol=1e-12)
    assert np.allclose(m[:3, 3], rp - r @ rp, atol=1e-12)  # turned about the rotation point


def test_constant_scale_makes_a_local_unit_as_wide_as_java3d_computes():
    """Java3D's code (not its documentation's "scale metres"): a local unit spans
    ``scale · physicalWidth / 2`` in normalized device coordinates, at any distance."""
    for distance in (2.0, 9.0):
        pose = _pose((0.0, 0.0, distance))
        projection = np.array([[NOMINAL_Z, 0, 0, 0], [0, NOMINAL_Z, 0, 0], [0, 0, -1.0, -0.2], [0, 0, -1.0, 0]])
        world = _pose((0.0, 0.0, 0.0)) @ np.diag([3.0, 3.0, 3.0, 1.0])  # a scale above it changes nothing
        m = np.array(orientation(OrientData(NONE, constant_scale=True, scale=0.01), world, _camera(pose, 64),
                                 projection @ np.linalg.inv(pose)))
        s = m[0, 0]
        ndc_per_unit = 3.0 * s * NOMINAL_Z / distance
        assert ndc_per_unit == pytest.approx(0.01 * 64 * METERS_PER_PIXEL / 2, rel=1e-12)


# -- drawn ---------------------------------------------------------------------------------------------------
SIZE = 64


def _render(node, viewer_pose, universe=None):
    """The lit pixels of ``node`` drawn alone, seen from ``viewer_pose`` (a new universe unless given)."""
    own = universe is None
    if own:
        universe = offscreen_universe((SIZE, SIZE))
        root = BranchGroup()
        root.addChild(node)
        universe.addBranchGraph(root)
    try:
        universe.getViewingPlatform().getViewPlatformTransform().setTransform(Transform3D(viewer_pose))
        return np.asarray(universe.getCanvas().render()).astype(int).sum(axis=2) > 384
    finally:
        if own:
            universe.cleanup()


def _turned(matrix, shape):
    tg = TransformGroup(Transform3D(np.asarray(matrix, float)))
    tg.addChild(shape)
    return tg


def _same_footprint(a, b, slack=2 * SIZE // 16):
    return int(np.logical_xor(a, b).sum()) <= slack


@pytest.mark.gl
@pytest.mark.parametrize("theta", [math.pi / 2.0, math.pi / 3.0, -2.5])
def test_about_axis_faces_a_viewer_at_the_side(theta):
    viewer = _pose((NOMINAL_Z * math.sin(theta), 0.0, NOMINAL_Z * math.cos(theta)), _rot_y(theta))
    oriented = _render(OrientedShape3D(_quad(), None, AXIS, Vector3f(0.0, 1.0, 0.0)), viewer)
    by_hand = _render(_turned(_pose((0, 0, 0), _rot_y(theta)), Shape3D(_quad())), viewer)
    assert abs(int(oriented.sum()) - (SIZE // 2) ** 2) <= 2 * SIZE  # the quad, facing the viewer
    assert _same_footprint(oriented, by_hand)
    if theta == math.pi / 2.0:  # the plain quad is edge-on there
        assert _render(Shape3D(_quad()), viewer).sum() <= 2 * SIZE


@pytest.mark.gl
def test_about_point_matches_the_quad_turned_by_hand():
    eye = np.array([1.0, 1.2, 1.8])
    camera_rotation = _look_from(eye, up=(0.4, 1.0, 0.0))
    viewer = _pose(eye, camera_rotation)
    rp = np.array([0.0, 0.0, 0.3])
    z = eye / np.linalg.norm(eye)
    y = camera_rotation[:, 1] - (camera_rotation[:, 1] @ z) * z
    y /= np.linalg.norm(y)
    r = np.column_stack([np.cross(y, z), y, z])
    oriented = _render(OrientedShape3D(_quad(0.3), None, POINT, Point3f(*rp)), viewer)
    by_hand = _render(_turned(_pose(rp - r @ rp, r), Shape3D(_quad(0.3))), viewer)
    assert oriented.sum() > SIZE * 4
    assert _same_footprint(oriented, by_hand)


@pytest.mark.gl
def test_rotate_none_draws_as_a_plain_shape3d():
    viewer = _pose((1.2, 0.4, 2.0), _look_from((1.2, 0.4, 2.0)))
    oriented = _render(OrientedShape3D(_quad(), None, NONE, Vector3f(0.0, 1.0, 0.0)), viewer)
    plain = _render(Shape3D(_quad()), viewer)
    assert oriented.sum() > SIZE * 4 and np.array_equal(oriented, plain)


def _width(mask):
    cols = np.nonzero(mask.any(axis=0))[0]
    return int(cols.max() - cols.min() + 1)


@pytest.mark.gl
def test_constant_scale_keeps_the_pixel_size_at_two_distances():
    pixels = 24  # the quad is one local unit wide: scale · physicalWidth / 2 NDC units, SIZE / 2 pixels each
    scale = pixels * 4 / (SIZE * SIZE * METERS_PER_PIXEL)
    widths = []
    for distance in (3.0, 12.0):
        shape = OrientedShape3D(_quad(), None, AXIS, Vector3f(0.0, 1.0, 0.0), True, scale)
        above = TransformGroup(Transform3D(np.diag([2.5, 2.5, 2.5, 1.0])))  # ignored: constant size
        above.addChild(shape)
        widths.append(_width(_render(above, _pose((0.0, 0.0, distance)))))
    assert abs(widths[0] - pixels) <= 1 and abs(widths[1] - pixels) <= 1
    plain = [_width(_render(Shape3D(_quad()), _pose((0.0, 0.0, d)))) for d in (3.0, 12.0)]
    assert plain[0] > 2 * plain[1]  # without it, perspective shrinks the far one


@pytest.mark.gl
def test_the_frame_after_the_viewer_moves_is_turned_again():
    universe = offscreen_universe((SIZE, SIZE))
    try:
        root = BranchGroup()
        root.addChild(OrientedShape3D(_quad(), None, AXIS, Vector3f(0.0, 1.0, 0.0)))
        universe.addBranchGraph(root)
        for theta in (math.pi / 3.0, -math.pi / 2.0, -math.pi / 2.0, 2.0):
            viewer = _pose((NOMINAL_Z * math.sin(theta), 0.0, NOMINAL_Z * math.cos(theta)), _rot_y(theta))
            lit = _render(None, viewer, universe)
            assert abs(int(lit.sum()) - (SIZE // 2) ** 2) <= 2 * SIZE, theta  # faces the viewer every frame
    finally:
        universe.cleanup()
