"""Several canvases on one View and several Views on one universe (the textbook's multiple viewports),
off-screen: each canvas draws what a universe with only that canvas would draw."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    Canvas3D,
    ColorCube,
    ImageComponent,
    ImageComponent2D,
    SimpleUniverse,
    Transform3D,
    Vector3d,
    Viewer,
    ViewingPlatform,
)

pytestmark = pytest.mark.gl


def canvas(w=64, h=48):
    c = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    c.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, w, h))
    return c


def side() -> Transform3D:
    t = Transform3D()
    t.rotY(math.pi / 2)
    t.setTranslation(Vector3d(2.5, 0.0, 0.0))
    return t


def alone(transform: Transform3D, size) -> np.ndarray:
    """What a universe with one canvas at ``transform`` draws."""
    c = canvas(*size)
    universe = SimpleUniverse(c)
    universe.getViewingPlatform().getViewPlatformTransform().setTransform(transform)
    root = BranchGroup()
    root.addChild(ColorCube(0.4))
    universe.addBranchGraph(root)
    try:
        return np.asarray(c.render())
    finally:
        universe.cleanup()


def test_two_canvases_on_one_view_and_a_second_view_from_the_side():
    first, second = canvas(), canvas(96, 48)
    universe = SimpleUniverse(first)
    platform = universe.getViewingPlatform()
    platform.setNominalViewingTransform()
    universe.getViewer().getView().addCanvas3D(second)
    root = BranchGroup()
    root.addChild(ColorCube(0.4))
    universe.addBranchGraph(root)
    other_platform = ViewingPlatform()
    other_platform.getViewPlatformTransform().setTransform(side())
    third = canvas()
    other = Viewer(third)
    other.setViewingPlatform(other_platform)
    universe.getLocale().addBranchGraph(other_platform)
    try:
        nominal = Transform3D()
        platform.getViewPlatformTransform().getTransform(nominal)
        images = [np.asarray(c.render()) for c in (first, second, third)]
        assert np.array_equal(images[0], alone(nominal, (64, 48)))
        assert np.array_equal(images[1], alone(nominal, (96, 48)))  # same View, its own size
        assert np.array_equal(images[2], alone(side(), (64, 48)))  # its own View and platform
        assert not np.array_equal(images[0], images[2])
    finally:
        universe.cleanup()
