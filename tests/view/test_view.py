"""The view model: View/PhysicalBody/PhysicalEnvironment/Screen3D defaults, the effective camera, Canvas3D rules.

Reference numbers come from the real Java3D (tests/data/java3d/SCENES.md): on a 1280x1024
Screen3D of 0.361244 m x 0.288996 m, a 256-px canvas at the nominal viewing distance has near
0.553642 and far 55.3642, and ``Canvas3D.getVworldProjection`` is the matrix below.  Nothing
here draws: the render wiring is checked with a stand-in backend.
"""

import math
import sys
import types

import numpy as np
import pytest
from PIL import Image

from scenegraph import (
    BranchGroup,
    Canvas3D,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    ImageComponent,
    ImageComponent2D,
    Locale,
    PhysicalBody,
    PhysicalEnvironment,
    Point3d,
    Screen3D,
    Transform3D,
    TransformGroup,
    Vector3d,
    View,
    ViewPlatform,
    VirtualUniverse,
)
from scenegraph.view.canvas import GraphicsConfigTemplate3D, GraphicsConfiguration, default_configuration
from scenegraph.view.camera import compute_camera

SCREEN_W, SCREEN_H = 1280 * 0.0254 / 90, 1024 * 0.0254 / 90  # 0.361244 m, 0.288996 m
NOMINAL_Z = 1.0 / math.tan(math.pi / 8)
SCENES_PROJECTION = np.array(
    [[0.0436061, 0, 0, 0], [0, 0.0436061, 0, 0], [0, 0, 0.0184271, -0.0242850], [0, 0, -0.0180622, 0.0436061]]
)


def offscreen_canvas(width=256, height=256, sized_screen=True, fmt=ImageComponent.FORMAT_RGB):
    canvas = Canvas3D(default_configuration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(fmt, width, height))
    if sized_screen:  # what SCENES.md's programs report for the screen
        screen = canvas.getScreen3D()
        screen.setSize(1280, 1024)
        screen.setPhysicalScreenWidth(SCREEN_W)
        screen.setPhysicalScreenHeight(SCREEN_H)
    return canvas


def hand_built_view(canvas, z=NOMINAL_Z, scale=1.0, transform=None):
    """The textbook view branch: VirtualUniverse, Locale, BranchGroup -> TransformGroup -> ViewPlatform."""
    universe = VirtualUniverse()
    locale = Locale(universe)
    root = BranchGroup()
    t = transform
    if t is None:
        t = Transform3D()
        t.set(Vector3d(0.0, 0.0, z))
        if scale != 1.0:
            t.setScale(scale)
    tg = TransformGroup(t)
    vp = ViewPlatform()
    tg.addChild(vp)
    root.addChild(tg)
    view = View()
    view.addCanvas3D(canvas)
    view.setPhysicalBody(PhysicalBody())
    view.setPhysicalEnvironment(PhysicalEnvironment())
    view.attachViewPlatform(vp)
    locale.addBranchGraph(root)
    return view, vp, universe


# -- defaults ------------------------------------------------------------------------------------


def test_view_defaults():
    v = View()
    assert v.getViewPolicy() == View.SCREEN_VIEW
    assert v.getProjectionPolicy() == View.PERSPECTIVE_PROJECTION
    assert v.getScreenScalePolicy() == View.SCALE_SCREEN_SIZE and v.getScreenScale() == 1.0
    assert v.getWindowResizePolicy() == View.PHYSICAL_WORLD
    assert v.getWindowMovementPolicy() == View.PHYSICAL_WORLD
    assert v.getWindowEyepointPolicy() == View.RELATIVE_TO_FIELD_OF_VIEW
    assert v.getMonoscopicViewPolicy() == View.CYCLOPEAN_EYE_VIEW
    assert v.getFieldOfView() == 45.0 * math.pi / 180.0 == math.pi / 4
    assert v.getFrontClipDistance() == 0.1 and v.getBackClipDistance() == 10.0
    assert v.getFrontClipPolicy() == View.PHYSICAL_EYE and v.getBackClipPolicy() == View.PHYSICAL_EYE
    assert v.getVisibilityPolicy() == View.VISIBILITY_DRAW_VISIBLE
    assert v.getTransparencySortingPolicy() == View.TRANSPARENCY_SORT_NONE
    assert v.getCoexistenceCenteringEnable() is True
    assert v.getCompatibilityModeEnable() is False
    assert tuple(v.getLeftManualEyeInCoexistence()) == (-0.033, 0.0, 0.4572)
    assert tuple(v.getRightManualEyeInCoexistence()) == (0.033, 0.0, 0.4572)
    assert v.getTrackingEnable() is False and v.getUserHeadToVworldEnable() is False
    assert v.getDepthBufferFreezeTransparent() is True
    assert v.getSceneAntialiasingEnable() is False
    assert v.getLocalEyeLightingEnable() is False
    assert v.getMinimumFrameCycleTime() == 0
    assert v.getPhysicalBody() is None and v.getPhysicalEnvironment() is None
    assert v.getViewPlatform() is None and v.numCanvas3Ds() == 0
    assert v.isViewRunning()


def test_view_constants_have_java_values():
    assert (View.PARALLEL_PROJECTION, View.PERSPECTIVE_PROJECTION) == (0, 1)
    assert (View.VIRTUAL_SCREEN, View.PHYSICAL_SCREEN, View.VIRTUAL_EYE, View.PHYSICAL_EYE) == (0, 1, 2, 3)
    assert (View.VIRTUAL_WORLD, View.PHYSICAL_WORLD) == (0, 1)
    assert (View.RELATIVE_TO_SCREEN, View.RELATIVE_TO_WINDOW) == (0, 1)
    assert (View.RELATIVE_TO_FIELD_OF_VIEW, View.RELATIVE_TO_COEXISTENCE) == (2, 3)
    assert (View.LEFT_EYE_VIEW, View.RIGHT_EYE_VIEW, View.CYCLOPEAN_EYE_VIEW) == (0, 1, 2)
    assert (View.SCREEN_VIEW, View.HMD_VIEW, View.SCALE_SCREEN_SIZE, View.SCALE_EXPLICIT) == (0, 1, 0, 1)
    assert (View.NOMINAL_HEAD, View.NOMINAL_FEET, View.NOMINAL_SCREEN) == (0, 1, 2)
    assert (View.TRANSPARENCY_SORT_NONE, View.TRANSPARENCY_SORT_GEOMETRY) == (0, 1)
    assert (View.VISIBILITY_DRAW_VISIBLE, View.VISIBILITY_DRAW_INVISIBLE, View.VISIBILITY_DRAW_ALL) == (
        0,
        1,
        2,
    )


def test_view_setters_round_trip_and_validate():
    v = View()
    v.setProjectionPolicy(View.PARALLEL_PROJECTION)
    v.set_front_clip_policy(View.VIRTUAL_EYE)
    v.setSceneAntialiasingEnable(True)
    v.field_of_view = 1.0
    assert v.get_projection_policy() == 0 and v.getFrontClipPolicy() == 2
    assert v.getSceneAntialiasingEnable() is True and v.getFieldOfView() == 1.0
    for setter, bad in (
        (v.setProjectionPolicy, 2),
        (v.setFrontClipPolicy, 4),
        (v.setWindowEyepointPolicy, 7),
    ):
        with pytest.raises(IllegalArgumentException):
            setter(bad)
    with pytest.raises(IllegalArgumentException):
        v.setMinimumFrameCycleTime(-1)
    p = Point3d()
    assert v.getLeftManualEyeInCoexistence(p) is p and tuple(p) == (-0.033, 0.0, 0.4572)


def test_physical_body_defaults():
    b = PhysicalBody()
    assert tuple(b.getLeftEyePosition()) == (-0.033, 0.0, 0.0)
    assert tuple(b.getRightEyePosition()) == (0.033, 0.0, 0.0)
    assert tuple(b.getLeftEarPosition()) == (-0.080, -0.030, 0.095)
    assert tuple(b.getRightEarPosition()) == (0.080, -0.030, 0.095)
    assert b.getNominalEyeHeightFromGround() == 1.68
    assert b.getNominalEyeOffsetFromNominalScreen() == 0.4572
    # The code's initHeadToHeadTracker (the javadoc says identity).
    np.testing.assert_array_equal(b.getHeadToHeadTracker().to_array()[:3, 3], [0.0, 0.020, 0.035])
    b2 = PhysicalBody(Point3d(-0.03, 0, 0), Point3d(0.03, 0, 0))
    assert tuple(b2.getRightEyePosition()) == (0.03, 0.0, 0.0)


def test_physical_environment_defaults():
    e = PhysicalEnvironment()
    assert e.getSensorCount() == 3 and all(e.getSensor(i) is None for i in range(3))
    assert (e.getHeadIndex(), e.getRightHandIndex(), e.getLeftHandIndex()) == (0, 1, 2)
    assert (e.getDominantHandIndex(), e.getNonDominantHandIndex()) == (1, 2)
    assert e.getTrackingAvailable() is False and e.getAudioDevice() is None
    assert len(e.getAllInputDevices()) == 0
    assert e.getCoexistenceCenterInPworldPolicy() == View.NOMINAL_SCREEN
    np.testing.assert_array_equal(e.getCoexistenceToTrackerBase().to_array(), np.eye(4))
    assert PhysicalEnvironment(5).getSensorCount() == 5
    with pytest.raises(IllegalArgumentException):
        e.setCoexistenceCenterInPworldPolicy(9)


def test_screen3d_sizes():
    with pytest.raises(TypeError):
        Screen3D()
    off = Canvas3D(default_configuration(), True).getScreen3D()
    assert tuple(off.getSize()) == (0, 0)
    assert off.getPhysicalScreenWidth() == 0.0 and off.getPhysicalScreenHeight() == 0.0
    on = Canvas3D(default_configuration()).getScreen3D()
    assert on.getSize() == (1280, 1024) and on.getSize().width == 1280
    assert on.getPhysicalScreenWidth() == pytest.approx(0.361244, abs=1e-6)
    assert on.getPhysicalScreenHeight() == pytest.approx(0.288996, abs=1e-6)
    assert Canvas3D(default_configuration()).getScreen3D() is on  # on-screen canvases share a screen
    with pytest.raises(IllegalStateException):
        on.setSize(10, 10)


# -- the effective camera --------------------------------------------------------------------------


def test_camera_matches_java3d_on_a_256_canvas():
    canvas = offscreen_canvas()
    view, vp, _ = hand_built_view(canvas)
    cam = compute_camera(view, canvas)
    assert cam.projection == "perspective"
    assert cam.yfov == pytest.approx(math.pi / 4, abs=1e-12)
    assert cam.aspect == pytest.approx(1.0, abs=1e-12)
    assert cam.znear == pytest.approx(0.553642, abs=1e-6)
    assert cam.zfar == pytest.approx(55.3642, rel=1e-6)  # SCENES.md gives 6 significant digits
    assert cam.znear == pytest.approx(2 * 0.1 / SCREEN_W, rel=1e-12)
    np.testing.assert_allclose(cam.pose, vp.getLocalToVworld().to_array(), atol=1e-12)
    assert (cam.width, cam.height, cam.antialias, cam.background) == (256, 256, False, (0.0, 0.0, 0.0))


def test_unsized_offscreen_screen_behaves_as_1280x1024():
    sized, unsized = offscreen_canvas(), offscreen_canvas(sized_screen=False)
    a = compute_camera(hand_built_view(sized)[0], sized)
    b = compute_camera(hand_built_view(unsized)[0], unsized)
    assert (a.yfov, a.aspect) == pytest.approx((b.yfov, b.aspect), abs=1e-15)
    assert (a.znear, a.zfar) == pytest.approx((b.znear, b.zfar), rel=1e-12)


def test_non_square_canvas():
    canvas = offscreen_canvas(320, 240)
    cam = compute_camera(hand_built_view(canvas)[0], canvas)
    assert cam.yfov == pytest.approx(2 * math.atan(math.tan(math.pi / 8) * 240 / 320), abs=1e-12)
    assert cam.aspect == pytest.approx(4 / 3, abs=1e-12)
    assert (cam.width, cam.height) == (320, 240)
    assert cam.znear == pytest.approx(0.553642, abs=1e-6)  # clip distances do not depend on the canvas


def test_parallel_projection_extents():
    canvas = offscreen_canvas(320, 240)
    view = hand_built_view(canvas)[0]
    view.setProjectionPolicy(View.PARALLEL_PROJECTION)
    cam = compute_camera(view, canvas)
    assert cam.projection == "parallel"
    assert cam.xmag == pytest.approx(1.0, abs=1e-12)
    assert cam.ymag == pytest.approx(240 / 320, abs=1e-12)
    assert cam.znear == pytest.approx(0.553642, abs=1e-6)


def test_virtual_eye_clip_distances_are_used_directly():
    canvas = offscreen_canvas()
    view = hand_built_view(canvas)[0]
    view.setFrontClipPolicy(View.VIRTUAL_EYE)
    view.setBackClipPolicy(View.VIRTUAL_EYE)
    view.setFrontClipDistance(0.25)
    view.setBackClipDistance(40.0)
    cam = compute_camera(view, canvas)
    assert (cam.znear, cam.zfar) == pytest.approx((0.25, 40.0), rel=1e-12)


def test_physical_screen_policy_measures_from_the_image_plate():
    canvas = offscreen_canvas()
    view = hand_built_view(canvas)[0]
    view.setFrontClipPolicy(View.PHYSICAL_SCREEN)
    cam = compute_camera(view, canvas)
    # 0.1 m behind the screen: the eye-to-plate distance (1/tan(fov/2) VP units) plus 0.1 m in VP units.
    assert cam.znear == pytest.approx(NOMINAL_Z + 2 * 0.1 / SCREEN_W, rel=1e-12)


def test_scaled_view_platform():
    canvas = offscreen_canvas()
    view, _vp, _universe = hand_built_view(canvas, scale=2.0)
    cam = compute_camera(view, canvas)
    assert cam.znear == pytest.approx(2 * 0.553642, abs=2e-6)  # physical distances scale with the platform
    assert cam.xmag == pytest.approx(2.0, abs=1e-12)
    assert cam.yfov == pytest.approx(math.pi / 4, abs=1e-12)
    np.testing.assert_allclose(cam.pose[:3, :3], np.eye(3), atol=1e-12)  # the pose stays rigid
    np.testing.assert_allclose(cam.pose[:3, 3], [0, 0, NOMINAL_Z], atol=1e-12)
    view.setFrontClipPolicy(View.VIRTUAL_EYE)
    assert compute_camera(view, canvas).znear == pytest.approx(0.1, rel=1e-12)  # virtual ones do not


def test_rotated_view_platform_pose():
    t = Transform3D()
    t.rotY(0.3)
    t.setTranslation(Vector3d(1.0, 2.0, 3.0))
    canvas = offscreen_canvas()
    view, _vp, _universe = hand_built_view(canvas, transform=t)
    cam = compute_camera(view, canvas)
    np.testing.assert_allclose(cam.pose, t.to_array(), atol=1e-12)
    assert cam.znear == pytest.approx(0.553642, abs=1e-6)


def test_vworld_projection_matches_java3d():
    canvas = offscreen_canvas()
    hand_built_view(canvas)
    left, right = Transform3D(), Transform3D()
    got = canvas.getVworldProjection(left, right)
    assert got == (left, right)
    np.testing.assert_allclose(left.to_array(), SCENES_PROJECTION, atol=1e-6)
    np.testing.assert_allclose(right.to_array(), SCENES_PROJECTION, atol=1e-6)
    inverse, _ = canvas.getInverseVworldProjection()
    np.testing.assert_allclose(inverse.to_array() @ left.to_array(), np.eye(4), atol=1e-9)


def test_vworld_projection_is_identity_without_a_view():
    left, _ = offscreen_canvas().getVworldProjection()
    np.testing.assert_array_equal(left.to_array(), np.eye(4))


def test_canvas_spans_x_minus_one_to_one_at_z_zero():
    canvas = offscreen_canvas()
    hand_built_view(canvas)
    m = canvas.getVworldProjection()[0].to_array()
    for x in (-1.0, 1.0):
        clip = m @ [x, x, 0.0, 1.0]
        assert clip[0] / clip[3] == pytest.approx(x, abs=1e-12)
        assert clip[1] / clip[3] == pytest.approx(x, abs=1e-12)


def test_unsupported_view_models_say_so():
    canvas = offscreen_canvas()
    view = hand_built_view(canvas)[0]
    view.setViewPolicy(View.HMD_VIEW)
    with pytest.raises(NotImplementedError):
        compute_camera(view, canvas)
    view.setViewPolicy(View.SCREEN_VIEW)
    view.setWindowEyepointPolicy(View.RELATIVE_TO_SCREEN)  # manual eyes, not over the window centre
    cam = compute_camera(view, canvas)  # an off-axis frustum: Java3D's projection as a matrix
    assert cam.matrix is not None
    projection, _ = canvas.getVworldProjection(Transform3D(), Transform3D())
    java = np.array(projection._m)
    for point in ([0.1, 0.2, -0.5, 1.0], [-0.3, 0.05, 0.4, 1.0], [0.0, 0.0, -3.0, 1.0]):
        ours = cam.matrix @ np.linalg.inv(cam.pose) @ point
        theirs = java @ point
        np.testing.assert_allclose(ours[:2] / ours[3], theirs[:2] / theirs[3], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(ours[2] / ours[3], -theirs[2] / theirs[3], rtol=1e-9, atol=1e-12)  # GL's z
    view.setCompatibilityModeEnable(True)
    with pytest.raises(NotImplementedError):
        compute_camera(view, canvas)


def test_virtual_world_movement_moves_the_eye():
    """The 256-px window at the screen's top-left corner sees the world from off the screen centre."""
    canvas = offscreen_canvas()
    view = hand_built_view(canvas)[0]
    view.setWindowMovementPolicy(View.VIRTUAL_WORLD)
    cam = compute_camera(view, canvas)
    # window centre (128, 1024 - 128) px, screen centre (640, 512) px, 128 px per ViewPlatform unit
    np.testing.assert_allclose(cam.pose[:3, 3], [-4.0, 3.0, NOMINAL_Z], atol=1e-12)
    assert cam.yfov == pytest.approx(math.pi / 4, abs=1e-12)


def test_camera_needs_a_view_platform():
    canvas = offscreen_canvas()
    view = View()
    view.addCanvas3D(canvas)
    with pytest.raises(IllegalStateException):
        compute_camera(view, canvas)


# -- View and canvases --------------------------------------------------------------------------------


def test_view_canvas_list():
    view, a, b = View(), Canvas3D(None, True), Canvas3D(None, True)
    view.addCanvas3D(a)
    view.insertCanvas3D(b, 0)
    assert view.numCanvas3Ds() == 2 and view.getCanvas3D(0) is b and list(view.getAllCanvas3Ds()) == [b, a]
    assert view.indexOfCanvas3D(a) == 1 and a.getView() is view
    with pytest.raises(IllegalSharingException):
        View().addCanvas3D(a)
    with pytest.raises(IndexError):
        view.getCanvas3D(5)
    view.removeCanvas3D(a)
    view.removeCanvas3D(0)
    assert view.numCanvas3Ds() == 0 and a.getView() is None and b.getView() is None
    View().add_canvas3d(a)  # free again


def test_attaching_a_live_platform_needs_body_and_environment(make_live):
    vp = ViewPlatform()
    make_live(vp)
    view = View()
    with pytest.raises(IllegalStateException, match="PhysicalBody"):
        view.attachViewPlatform(vp)
    view.setPhysicalBody(PhysicalBody())
    view.setPhysicalEnvironment(PhysicalEnvironment())
    view.attachViewPlatform(vp)
    assert view.getViewPlatform() is vp and view in vp._views
    view.attachViewPlatform(None)
    assert view.getViewPlatform() is None and view not in vp._views


def test_hand_built_branch_yields_a_camera():
    canvas = offscreen_canvas(sized_screen=False)
    view, vp, universe = hand_built_view(canvas)
    assert vp.isLive() and canvas._active_universe() is universe
    cam = compute_camera(view, canvas)
    assert cam.pose[2, 3] == pytest.approx(NOMINAL_Z, abs=1e-15)


def test_java_spellings_with_3d():
    for cls, names in (
        (
            View,
            [
                "addCanvas3D",
                "removeCanvas3D",
                "getCanvas3D",
                "numCanvas3Ds",
                "getAllCanvas3Ds",
                "insertCanvas3D",
                "indexOfCanvas3D",
                "removeAllCanvas3Ds",
                "setCanvas3D",
            ],
        ),
        (
            Canvas3D,
            [
                "getScreen3D",
                "setOffScreenBuffer",
                "renderOffScreenBuffer",
                "waitForOffScreenRendering",
                "getVworldProjection",
                "setOffScreenLocation",
            ],
        ),
    ):
        for name in names:
            assert callable(getattr(cls, name)), f"{cls.__name__}.{name}"


# -- Canvas3D off-screen rules ------------------------------------------------------------------------


def test_offscreen_buffer_rules():
    on = Canvas3D(default_configuration())
    assert on.isOffScreen() is False
    with pytest.raises(IllegalStateException):
        on.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 4, 4))
    with pytest.raises(IllegalStateException):
        on.setOffScreenLocation(1, 2)
    off = Canvas3D(default_configuration(), True)
    assert off.getOffScreenBuffer() is None and (off.getWidth(), off.getHeight()) == (0, 0)
    with pytest.raises(IllegalArgumentException):
        off.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_LUM8_ALPHA8, 4, 4))
    with pytest.raises(IllegalArgumentException):  # by reference, with no image yet
        off.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGBA, 4, 4, True, True))
    buf = ImageComponent2D(ImageComponent.FORMAT_RGBA, 64, 32)
    off.setOffScreenBuffer(buf)
    assert off.getOffScreenBuffer() is buf and (off.getWidth(), off.getHeight()) == (64, 32)
    with pytest.raises(IllegalSharingException):
        Canvas3D(None, True).setOffScreenBuffer(buf)
    off.setOffScreenBuffer(None)
    assert off.getOffScreenBuffer() is None
    Canvas3D(None, True).setOffScreenBuffer(buf)  # released: usable elsewhere
    assert tuple(off.getOffScreenLocation()) == (0, 0)
    off.setOffScreenLocation(3, 4)
    assert tuple(off.getOffScreenLocation()) == (3, 4)
    with pytest.raises(IllegalStateException):
        off.stopRenderer()


def test_render_offscreen_buffer_errors_and_no_op():
    off = Canvas3D(default_configuration(), True)
    with pytest.raises(IllegalStateException, match="setOffScreenBuffer"):
        off.renderOffScreenBuffer()
    off.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 8, 8))
    off.renderOffScreenBuffer()  # not in an active View: nothing happens, nothing is imported
    off.waitForOffScreenRendering()
    assert off.getOffScreenBuffer().getImage() is None
    with pytest.raises(IllegalStateException, match="ViewPlatform is live"):
        off.render()
    with pytest.raises(IllegalStateException, match="draws only in its window"):
        Canvas3D(default_configuration()).render()
    with pytest.raises(IllegalStateException):
        Canvas3D(default_configuration()).renderOffScreenBuffer()


def test_graphics_configuration_objects():
    config = default_configuration()
    assert config is default_configuration() and tuple(config.getBounds()) == (0, 0, 1280, 1024)
    assert GraphicsConfiguration(800, 600).getBounds().width == 800
    t = GraphicsConfigTemplate3D()
    assert (t.getDepthSize(), t.getDoubleBuffer(), t.getStereo(), t.getSceneAntialiasing()) == (16, 1, 3, 3)
    assert (t.getRedSize(), t.getGreenSize(), t.getBlueSize(), t.getStencilSize()) == (2, 2, 2, 0)
    t.setStereo(9)  # ignored
    assert t.getStereo() == 3
    with pytest.raises(TypeError):
        Canvas3D("not a configuration")


# -- the render wiring, with a stand-in backend ----------------------------------------------------------


@pytest.fixture
def fake_backend(monkeypatch):
    calls = {"compilers": [], "renders": []}

    class FakeCompiler:
        def __init__(self, universe):
            self.universe, self.items, self.syncs = universe, [], 0
            calls["compilers"].append(self)

        def sync(self):
            self.syncs += 1

    class FakeRenderer:
        def render(self, compiler, camera, depth=False):
            compiler.sync()  # the real renderer syncs: the canvas must not consume the diff first
            calls["renders"].append((compiler, camera, depth))
            rgb = np.zeros((camera.height, camera.width, 3), np.uint8)
            rgb[..., 0] = 200
            return rgb, (np.full((camera.height, camera.width), 2.5, np.float32) if depth else None)

    backend = types.ModuleType("scenegraph.backend")
    backend.get_offscreen_renderer = lambda: FakeRenderer()
    backend.check_canvas_size = lambda width, height, what="": (int(width), int(height))
    monkeypatch.setitem(sys.modules, "scenegraph.backend", backend)
    monkeypatch.setattr("scenegraph.view.canvas.SceneExtractor", FakeCompiler)
    return calls


def test_render_stores_the_frame_and_reuses_the_compiler(fake_backend):
    canvas = offscreen_canvas(16, 8, fmt=ImageComponent.FORMAT_RGBA)
    universe = hand_built_view(canvas)[2]
    frames = []
    universe._before_frame = lambda: frames.append("tick")
    canvas.renderOffScreenBuffer()
    canvas.waitForOffScreenRendering()
    image = canvas.getOffScreenBuffer().getImage()
    assert image.mode == "RGBA" and image.size == (16, 8) and image.getpixel((0, 0)) == (200, 0, 0, 255)
    assert canvas.getDepth() is None
    rgb, depth = canvas.render(depth=True)
    assert rgb.shape == (8, 16, 3) and depth.shape == (8, 16) and canvas.getDepth() is depth
    assert len(fake_backend["compilers"]) == 1 and fake_backend["compilers"][0].syncs == 2
    assert fake_backend["compilers"][0].universe is universe and frames == ["tick", "tick"]
    camera = fake_backend["renders"][-1][1]
    assert (camera.width, camera.height, fake_backend["renders"][-1][2]) == (16, 8, True)


def test_render_needs_body_and_environment(fake_backend):
    canvas = offscreen_canvas()
    view = hand_built_view(canvas)[0]
    view.setPhysicalBody(None)
    with pytest.raises(IllegalStateException, match="PhysicalBody"):
        canvas.render()


def test_callbacks_are_called_around_a_frame(fake_backend):
    seen = []

    class Recording(Canvas3D):
        def preRender(self):
            seen.append("pre")

        def post_swap(self):
            seen.append("swap")

    canvas = Recording(default_configuration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 4, 4))
    hand_built_view(canvas)
    canvas.renderOffScreenBuffer()
    assert seen == ["pre", "swap"]


# -- ImageComponent2D ---------------------------------------------------------------------------------------


def test_image_component_constants():
    assert (ImageComponent.FORMAT_RGB, ImageComponent.FORMAT_RGBA, ImageComponent.FORMAT_RGB5) == (1, 2, 3)
    assert (ImageComponent.FORMAT_RGB5_A1, ImageComponent.FORMAT_RGB4, ImageComponent.FORMAT_RGBA4) == (
        4,
        5,
        6,
    )
    assert (ImageComponent.FORMAT_LUM4_ALPHA4, ImageComponent.FORMAT_LUM8_ALPHA8) == (7, 8)
    assert (ImageComponent.FORMAT_R3_G3_B2, ImageComponent.FORMAT_CHANNEL8) == (9, 10)
    assert (ImageComponent.FORMAT_RGB8, ImageComponent.FORMAT_RGBA8) == (1, 2)
    assert (ImageComponent.ALLOW_SIZE_READ, ImageComponent.ALLOW_FORMAT_READ) == (0, 1)
    assert (ImageComponent.ALLOW_IMAGE_READ, ImageComponent.ALLOW_IMAGE_WRITE) == (2, 3)
    ic = ImageComponent2D(ImageComponent.FORMAT_RGB, 2, 2)
    assert [ic.getCapability(b) for b in range(4)] == [True, True, True, False]


def test_image_component_round_trips():
    pil = Image.new("RGB", (5, 3), (10, 20, 30))
    ic = ImageComponent2D(ImageComponent.FORMAT_RGB, pil)
    assert (ic.getWidth(), ic.getHeight(), ic.getFormat()) == (5, 3, 1)
    assert not ic.isByReference() and not ic.isYUp()
    out = ic.getImage()
    assert out is not pil and out.getpixel((4, 2)) == (10, 20, 30)
    out.putpixel((0, 0), (0, 0, 0))
    assert ic.getImage().getpixel((0, 0)) == (10, 20, 30)  # a copy
    rgba = ImageComponent2D(ImageComponent.FORMAT_RGBA, pil)
    assert rgba.getImage().mode == "RGBA" and rgba.getImage().getpixel((0, 0)) == (10, 20, 30, 255)
    by_ref = ImageComponent2D(ImageComponent.FORMAT_RGBA, pil, True, True)
    assert by_ref.getImage() is pil and by_ref.isByReference() and by_ref.isYUp()
    arr = np.zeros((3, 5, 3), np.uint8)
    arr[1, 2] = (1, 2, 3)
    assert ImageComponent2D(ImageComponent.FORMAT_RGB, arr).getImage().getpixel((2, 1)) == (1, 2, 3)
    sized = ImageComponent2D(ImageComponent.FORMAT_RGB, 5, 3)
    assert sized.getImage() is None
    sized.set(pil)
    assert np.array_equal(np.asarray(sized.getImage()), np.asarray(pil))
    with pytest.raises(IllegalArgumentException):
        sized.set(Image.new("RGB", (4, 3)))


def test_image_component_errors():
    with pytest.raises(IllegalArgumentException):
        ImageComponent2D(0, 4, 4)
    with pytest.raises(IllegalArgumentException):
        ImageComponent2D(ImageComponent.FORMAT_RGB, 0, 4)
    with pytest.raises(TypeError):
        ImageComponent2D(ImageComponent.FORMAT_RGB, "not an image")
    with pytest.raises(TypeError):
        ImageComponent(ImageComponent.FORMAT_RGB, 4, 4)


def test_set_pixels_into_a_by_reference_image_in_place():
    pil = Image.new("RGBA", (4, 2))
    ic = ImageComponent2D(ImageComponent.FORMAT_RGBA, pil, True, True)
    frame = np.full((2, 4, 3), 7, np.uint8)
    ic._set_pixels(frame)
    assert ic.getImage() is pil and pil.getpixel((3, 1)) == (7, 7, 7, 255)
    with pytest.raises(ValueError):
        ic._set_pixels(np.zeros((3, 4, 3), np.uint8))


def test_a_universe_only_the_view_reaches_stays_alive():
    import gc

    def build():
        canvas = offscreen_canvas()
        hand_built_view(canvas)  # the universe, Locale and branch are not kept by the caller
        return canvas

    canvas = build()
    gc.collect()
    assert canvas._active_universe() is not None
    cam = compute_camera(canvas.getView(), canvas)
    assert cam.pose[2, 3] == pytest.approx(NOMINAL_Z, abs=1e-15)
