"""SimpleUniverse, ViewingPlatform, Viewer and MultiTransformGroup (Java3D's com.sun.j3d.utils.universe), without drawing."""

import gc
import math

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    Canvas3D,
    Group,
    IllegalStateException,
    ImageComponent,
    ImageComponent2D,
    MultiTransformGroup,
    PhysicalBody,
    PhysicalEnvironment,
    SimpleUniverse,
    TransformGroup,
    View,
    Viewer,
    ViewingPlatform,
    ViewPlatform,
    VirtualUniverse,
)
from scenegraph.view.camera import compute_camera


def offscreen(width=256, height=256):
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, width, height))
    return canvas


def test_structure_and_capabilities():
    canvas = offscreen()
    u = SimpleUniverse(canvas)
    assert isinstance(u, VirtualUniverse) and u.numLocales() == 1
    vwp = u.getViewingPlatform()
    assert isinstance(vwp, ViewingPlatform) and isinstance(vwp, BranchGroup)
    assert vwp.isLive() and u.getLocale().numBranchGraphs() == 1 and vwp.getLocale() is u.getLocale()
    for bit in (Group.ALLOW_CHILDREN_WRITE, Group.ALLOW_CHILDREN_EXTEND, BranchGroup.ALLOW_DETACH):
        assert vwp.getCapability(bit)
    mtg = vwp.getMultiTransformGroup()
    assert mtg.getNumTransforms() == 1 and vwp.getChild(0) is mtg.getTransformGroup(0)
    tg = vwp.getViewPlatformTransform()
    for bit in (
        TransformGroup.ALLOW_TRANSFORM_READ,
        TransformGroup.ALLOW_TRANSFORM_WRITE,
        Group.ALLOW_CHILDREN_WRITE,
        Group.ALLOW_CHILDREN_EXTEND,
    ):
        assert tg.getCapability(bit)
    vp = vwp.getViewPlatform()
    assert isinstance(vp, ViewPlatform) and vp.getParent() is tg and tg.numChildren() == 3
    assert vp.getCapability(ViewPlatform.ALLOW_POLICY_READ) and vp.getCapability(
        ViewPlatform.ALLOW_POLICY_WRITE
    )
    viewer = u.getViewer()
    view = viewer.getView()
    assert view.getViewPlatform() is vp and viewer.getViewingPlatform() is vwp
    assert view.getCanvas3D(0) is canvas and u.getCanvas() is canvas and viewer.getCanvas3D() is canvas
    assert (
        isinstance(view.getPhysicalBody(), PhysicalBody)
        and view.getPhysicalBody() is viewer.getPhysicalBody()
    )
    assert isinstance(view.getPhysicalEnvironment(), PhysicalEnvironment)
    assert (view.getFrontClipDistance(), view.getBackClipDistance()) == (0.1, 10.0)
    assert vwp.getUniverse() is u and viewer.getUniverse() is u and vwp.getViewers() == [viewer]


def test_set_nominal_viewing_transform():
    u = SimpleUniverse(offscreen())
    u.getViewingPlatform().setNominalViewingTransform()
    m = u.getViewingPlatform().getViewPlatformTransform().getTransform().to_array()
    assert abs(m[2, 3] - 2.414213562373095) <= 1e-15
    np.testing.assert_array_equal(m[:3, :3], np.eye(3))
    assert m[0, 3] == m[1, 3] == 0.0
    u.getViewer().getView().setFieldOfView(math.pi / 2)
    u.getViewingPlatform().setNominalViewingTransform()
    z = u.getViewingPlatform().getViewPlatformTransform().getTransform().to_array()[2, 3]
    assert z == pytest.approx(1.0, abs=1e-15)


def test_nominal_viewing_transform_needs_nominal_head():
    u = SimpleUniverse(offscreen())
    u.getViewingPlatform().getViewPlatform().setViewAttachPolicy(View.NOMINAL_FEET)
    u.getViewingPlatform().setNominalViewingTransform()
    np.testing.assert_array_equal(
        u.getViewingPlatform().getViewPlatformTransform().getTransform().to_array(), np.eye(4)
    )


def test_nominal_viewing_transform_without_and_with_two_viewers():
    vwp = ViewingPlatform()
    vwp.setNominalViewingTransform()  # no Viewer: π/4
    assert vwp.getViewPlatformTransform().getTransform().to_array()[2, 3] == pytest.approx(
        2.414213562373095, abs=1e-15
    )
    assert vwp.getViewers() is None
    Viewer(offscreen()).setViewingPlatform(vwp)
    Viewer(offscreen()).setViewingPlatform(vwp)
    with pytest.raises(RuntimeError):
        vwp.setNominalViewingTransform()


def test_camera_from_simple_universe_matches_java3d():
    canvas = offscreen()
    u = SimpleUniverse(canvas)
    u.getViewingPlatform().setNominalViewingTransform()
    cam = compute_camera(u.getViewer().getView(), canvas)
    assert cam.yfov == pytest.approx(math.pi / 4, abs=1e-12) and cam.aspect == pytest.approx(1.0)
    assert cam.znear == pytest.approx(0.553642, abs=1e-6) and cam.zfar == pytest.approx(55.3642, rel=1e-6)
    np.testing.assert_allclose(
        cam.pose, u.getViewingPlatform().getViewPlatform().getLocalToVworld().to_array(), atol=1e-12
    )


def test_several_transforms():
    u = SimpleUniverse(offscreen(), 3)
    mtg = u.getViewingPlatform().getMultiTransformGroup()
    tgs = [mtg.getTransformGroup(i) for i in range(3)]
    assert (
        mtg.getNumTransforms() == 3 and mtg.getTransformGroup(3) is None and mtg.getTransformGroup(-1) is None
    )
    assert tgs[1].getParent() is tgs[0] and tgs[2].getParent() is tgs[1]
    assert u.getViewingPlatform().getViewPlatformTransform() is tgs[2]
    assert u.getViewingPlatform().getViewPlatform().getParent() is tgs[2]
    assert MultiTransformGroup(0).getNumTransforms() == 1
    assert SimpleUniverse(2).getViewingPlatform().getMultiTransformGroup().getNumTransforms() == 2


def test_default_universe_has_an_on_screen_canvas():
    u = SimpleUniverse()
    canvas = u.getCanvas()
    assert isinstance(canvas, Canvas3D) and not canvas.isOffScreen()
    assert canvas.getGraphicsConfiguration() is SimpleUniverse.getPreferredConfiguration()
    cam = compute_camera(u.getViewer().getView(), canvas)  # a 0x0 AWT canvas counts as 1x1, as in Java3D
    assert (cam.width, cam.height) == (1, 1) and cam.yfov == pytest.approx(math.pi / 4)
    with pytest.raises(IllegalStateException, match="draws only in its window"):
        canvas.render()
    canvas.setSize(320, 240)
    cam = compute_camera(u.getViewer().getView(), canvas)
    assert cam.aspect == pytest.approx(4 / 3)


def test_viewing_platform_and_viewer_form():
    vwp, viewer = ViewingPlatform(), Viewer(offscreen())
    u = SimpleUniverse(vwp, viewer)
    assert u.getViewingPlatform() is vwp and u.getViewer() is viewer and vwp.isLive()
    assert viewer.getView().getViewPlatform() is vwp.getViewPlatform()


def test_add_branch_graph_and_cleanup():
    canvas = offscreen()
    u = SimpleUniverse(canvas)
    scene = BranchGroup()
    u.addBranchGraph(scene)
    assert scene.isLive() and u.getLocale().numBranchGraphs() == 2
    buffer = canvas.getOffScreenBuffer()
    u.cleanup()
    assert canvas.getOffScreenBuffer() is None and not buffer._used_by_off_screen
    view = u.getViewer().getView()
    assert view.numCanvas3Ds() == 0 and view.getViewPlatform() is None and canvas.getView() is None
    assert u.numLocales() == 0 and not scene.isLive()


def test_universe_not_kept_by_the_caller_stays_alive():
    def build():
        canvas = offscreen()
        SimpleUniverse(canvas).getViewingPlatform().setNominalViewingTransform()
        return canvas

    canvas = build()
    gc.collect()
    assert canvas._active_universe() is not None
    assert compute_camera(canvas.getView(), canvas).pose[2, 3] == pytest.approx(2.414213562373095, abs=1e-15)


def test_platform_geometry():
    u = SimpleUniverse(offscreen())
    vwp = u.getViewingPlatform()
    pg = BranchGroup()
    pg.setCapability(BranchGroup.ALLOW_DETACH)  # as Java3D's PlatformGeometry sets it; removal needs it
    vwp.setPlatformGeometry(pg)
    assert vwp.getPlatformGeometry() is pg and pg.isLive()
    vwp.setPlatformGeometry(None)
    assert vwp.getPlatformGeometry() is None and not pg.isLive()


def test_snake_case_spellings():
    u = SimpleUniverse(offscreen())
    assert u.get_viewing_platform() is u.viewing_platform is u.getViewingPlatform()
    assert u.get_viewer().get_view() is u.getViewer().getView()
    assert u.get_viewer().get_canvas3d() is u.get_canvas()
    assert SimpleUniverse.get_preferred_configuration() is SimpleUniverse.getPreferredConfiguration()
