"""Stereo pairs off-screen: each eye is the PhysicalBody's, placed as Java3D places it, and sees its own
off-axis frustum through the same window; a point on the image plate lands on the same pixel in both
images, one behind it further right in the right eye's image, where that eye's projection puts it."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    Canvas3D,
    ColoringAttributes,
    ImageComponent,
    ImageComponent2D,
    Point3d,
    QuadArray,
    Shape3D,
    SimpleUniverse,
    View,
)
from scenegraph.exceptions import IllegalStateException
from scenegraph.view.camera import compute_camera

pytestmark = pytest.mark.gl
W, H = 128, 96


def quad(cx, cy, z, half, colour):
    geometry = QuadArray(4, QuadArray.COORDINATES)
    geometry.setCoordinates(0, [cx - half, cy - half, z, cx + half, cy - half, z,
                                cx + half, cy + half, z, cx - half, cy + half, z])
    appearance = Appearance()
    appearance.setColoringAttributes(ColoringAttributes(*colour, ColoringAttributes.SHADE_FLAT))
    return Shape3D(geometry, appearance)


def stereo_universe():
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, W, H))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    root = BranchGroup()
    root.addChild(quad(-0.4, 0.0, 0.0, 0.1, (1.0, 0.0, 0.0)))   # on the image plate
    root.addChild(quad(0.4, 0.0, -0.05, 0.15, (0.0, 1.0, 0.0)))  # a little behind it (the window is 36 mm wide)
    universe.addBranchGraph(root)
    return universe, canvas


def centre(image, channel):
    mask = (image[:, :, channel] > 200) & (image.sum(axis=2) < 300)
    ys, xs = np.nonzero(mask)
    return xs.mean(), ys.mean(), mask.sum()


def pixel_of(camera, point):
    clip = camera.matrix @ np.linalg.inv(camera.pose) @ np.array([*point, 1.0])
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1.0) / 2.0 * W - 0.5, (1.0 - ndc[1]) / 2.0 * H - 0.5


def test_a_stereo_pair_has_the_bodys_eye_offset_and_each_eyes_projection():
    universe, canvas = stereo_universe()
    try:
        canvas.setStereoEnable(True)
        assert canvas.getStereoAvailable() and canvas.getStereoEnable()
        body = universe.getViewer().getView().getPhysicalBody()
        left_eye, right_eye, centre_eye = Point3d(), Point3d(), Point3d()
        canvas.getLeftEyeInImagePlate(left_eye)
        canvas.getRightEyeInImagePlate(right_eye)
        canvas.getCenterEyeInImagePlate(centre_eye)
        l_body, r_body = Point3d(), Point3d()
        body.getLeftEyePosition(l_body)
        body.getRightEyePosition(r_body)
        assert right_eye.x - left_eye.x == pytest.approx(r_body.x - l_body.x, abs=1e-12)  # 66 mm apart
        assert left_eye.x == pytest.approx(centre_eye.x + l_body.x, abs=1e-12)
        assert left_eye.z == right_eye.z == centre_eye.z
        left, right = canvas.renderStereo()
        assert np.array_equal(np.asarray(canvas.getOffScreenBuffer().getImage()), left)
        view = universe.getViewer().getView()
        for image, eye in ((left, View.LEFT_EYE_VIEW), (right, View.RIGHT_EYE_VIEW)):
            camera = compute_camera(view, canvas, eye=eye)
            x, y, count = centre(image, 1)
            ex, ey = pixel_of(camera, (0.4, 0.0, -0.05))
            assert count > 50 and abs(x - ex) < 0.75 and abs(y - ey) < 0.75
        red_left, red_right = centre(left, 0), centre(right, 0)
        assert red_left[2] > 20 and red_left[:2] == pytest.approx(red_right[:2], abs=0.26)  # no disparity
        assert centre(right, 1)[0] - centre(left, 1)[0] > 2.0  # behind the plate: further right, right eye
    finally:
        universe.cleanup()


def test_stereo_needs_an_off_screen_canvas_with_stereo_enabled():
    universe, canvas = stereo_universe()
    try:
        with pytest.raises(IllegalStateException, match="setStereoEnable"):
            canvas.renderStereo()
        mono = np.asarray(canvas.render())
        canvas.setStereoEnable(True)
        left, right = canvas.renderStereo()
        assert not np.array_equal(left, right) and not np.array_equal(mono, right)
    finally:
        universe.cleanup()
    assert not Canvas3D(SimpleUniverse.getPreferredConfiguration()).getStereoAvailable()
