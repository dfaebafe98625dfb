"""PlatformGeometry is drawn with the view platform: it stays at the same place in the image as the platform
moves, while the world's shapes move across it."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    ColoringAttributes,
    PlatformGeometry,
    QuadArray,
    Shape3D,
    SimpleUniverse,
    Transform3D,
    Vector3d,
)
from scenegraph.testing.snapshot import offscreen_canvas

pytestmark = pytest.mark.gl
N = 64


def square(cx, cy, z, half, rgb):
    geometry = QuadArray(4, QuadArray.COORDINATES)
    geometry.setCoordinates(0, [cx - half, cy - half, z, cx + half, cy - half, z,
                                cx + half, cy + half, z, cx - half, cy + half, z])
    appearance = Appearance()
    appearance.setColoringAttributes(ColoringAttributes(*rgb, ColoringAttributes.SHADE_FLAT))
    return Shape3D(geometry, appearance)


def centroid(image, channel):
    ys, xs = np.nonzero((image[:, :, channel] > 200) & (image.sum(axis=2) < 300))
    return xs.mean(), ys.mean()


def test_platform_geometry_moves_with_the_view_platform():
    canvas = offscreen_canvas((N, N))
    universe = SimpleUniverse(canvas)
    platform = universe.getViewingPlatform()
    platform.setNominalViewingTransform()
    gauge = PlatformGeometry()
    gauge.addChild(square(0.0, -0.4, -2.0, 0.1, (0.0, 1.0, 0.0)))  # in front of the eye, a little low
    platform.setPlatformGeometry(gauge)
    world = BranchGroup()
    world.addChild(square(0.3, 0.4, 0.0, 0.15, (1.0, 0.0, 0.0)))
    universe.addBranchGraph(world)
    try:
        first = np.asarray(canvas.render())
        moved = Transform3D()
        platform.getViewPlatformTransform().getTransform(moved)
        moved.setTranslation(Vector3d(0.3, 0.0, moved._m[2, 3]))  # the platform moves right by 0.3
        platform.getViewPlatformTransform().setTransform(moved)
        second = np.asarray(canvas.render())
        assert centroid(first, 1) == pytest.approx(centroid(second, 1), abs=0.01)  # the gauge stays
        assert centroid(first, 0)[0] - centroid(second, 0)[0] > 5  # the world moves left in the image
        assert abs(centroid(second, 0)[0] - (N - 1) / 2) < 1.0  # (the red square is now straight ahead)
    finally:
        universe.cleanup()
