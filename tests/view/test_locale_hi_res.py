"""Locales at different HiResCoords: each Locale's branches are drawn at the difference of the
HiResCoords (Java3D's RenderBin localeTranslation), while getLocalToVworld stays in the Locale's frame."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    Canvas3D,
    ColorCube,
    HiResCoord,
    ImageComponent,
    ImageComponent2D,
    Locale,
    SimpleUniverse,
    Transform3D,
    TransformGroup,
    Vector3d,
)

pytestmark = pytest.mark.gl

W, H = 64, 48


def metres(x: float) -> HiResCoord:
    """A HiResCoord at (x, 0, 0), its words computed with Python's integers."""
    value = int(Fraction(x) * (1 << 128)) % (1 << 256)
    words = [(value >> (32 * (7 - i))) & 0xFFFFFFFF for i in range(8)]
    return HiResCoord([w - (1 << 32) if w >= 1 << 31 else w for w in words], [0] * 8, [0] * 8)


def canvas() -> Canvas3D:
    c = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    c.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, W, H))
    return c


def cube_branch(x: float = 0.0) -> BranchGroup:
    root = BranchGroup()
    t = Transform3D()
    t.setTranslation(Vector3d(x, 0.0, 0.0))
    tg = TransformGroup(t)
    tg.addChild(ColorCube(0.2))
    root.addChild(tg)
    return root


def reference(x: float) -> np.ndarray:
    """The cube moved by a TransformGroup to x in the view's own Locale."""
    c = canvas()
    u = SimpleUniverse(c)
    u.getViewingPlatform().setNominalViewingTransform()
    u.addBranchGraph(cube_branch(x))
    try:
        return np.asarray(c.render())
    finally:
        u.cleanup()


def columns(image: np.ndarray) -> tuple[int, int]:
    lit = np.nonzero(image.reshape(H, W, -1).max(axis=(0, 2)) > 0)[0]
    return int(lit[0]), int(lit[-1])


def expected_columns(x: float) -> tuple[float, float]:
    """The cube's leftmost and rightmost columns by hand: nominal eye at z = 1/tan(22.5°), 45° across W."""
    eye, t = 1.0 / math.tan(math.pi / 8), math.tan(math.pi / 8)

    def column(px, pz):
        return (1.0 + px / ((eye - pz) * t)) / 2.0 * W

    left = min(column(x - 0.2, 0.2), column(x - 0.2, -0.2))
    right = max(column(x + 0.2, 0.2), column(x + 0.2, -0.2))
    return left, right


def test_a_second_locale_is_drawn_at_its_hi_res_offset():
    c = canvas()
    u = SimpleUniverse(c)  # its Locale (the view's) at the origin
    u.getViewingPlatform().setNominalViewingTransform()
    other = Locale(u.getLocale().getVirtualUniverse(), metres(0.5))
    branch = cube_branch()
    other.addBranchGraph(branch)
    try:
        image = np.asarray(c.render())
        assert np.array_equal(image, reference(0.5))
        left, right = columns(image)
        want = expected_columns(0.5)
        assert abs(left - want[0]) <= 1.0 and abs(right + 1 - want[1]) <= 1.0
        # the nodes' own frame is their Locale's: no offset in getLocalToVworld
        tg = branch.getChild(0)
        lv = Transform3D()
        tg.getChild(0).getLocalToVworld(lv)
        assert lv.equals(Transform3D())
        # moving the Locale moves what is drawn, from the next frame
        other.setHiRes(metres(-0.5))
        assert np.array_equal(np.asarray(c.render()), reference(-0.5))
        got = HiResCoord()
        other.getHiRes(got)
        assert got.equals(metres(-0.5))
        # moving the first Locale (the drawing frame, and the view's here) moves the others in it
        u.getLocale().setHiRes(metres(-0.25))
        assert np.array_equal(np.asarray(c.render()), reference(-0.25))
    finally:
        u.cleanup()


def test_the_view_in_a_later_locale_sees_the_first_locale_moved():
    class Factory:  # the first Locale holds the cube; the view's Locale is the second, at x = -0.5 m
        def createLocale(self, universe, origin=None):
            self.first = Locale(universe)
            self.first.addBranchGraph(cube_branch())
            return Locale(universe, metres(-0.5))

    c = canvas()
    factory = Factory()
    u = SimpleUniverse(c, 1, factory)
    u.getViewingPlatform().setNominalViewingTransform()
    try:
        assert u.getLocale() is not factory.first
        assert np.array_equal(np.asarray(c.render()), reference(0.5))
        u.getLocale().setHiRes(metres(0.25))
        assert np.array_equal(np.asarray(c.render()), reference(-0.25))
        # without the first Locale the view's is the drawing frame; nothing else is left to draw
        u.getLocale().getVirtualUniverse().removeLocale(factory.first)
        assert not np.asarray(c.render()).any()
    finally:
        u.cleanup()


def test_locale_hi_res_arguments():
    u = SimpleUniverse(canvas())
    try:
        universe = u.getLocale().getVirtualUniverse()
        words = Locale(universe, [0] * 3 + [2] + [0] * 4, [0] * 8, [0] * 8)
        assert words.getHiRes().equals(metres(2.0))
        with pytest.raises(TypeError, match="HiResCoord"):
            Locale(universe, "far away")
        with pytest.raises(TypeError, match="HiResCoord"):
            words.getHiRes([0] * 8)
        before = words.getHiRes()
        with pytest.raises(IndexError):
            words.setHiRes([0] * 3, [0] * 8, [0] * 8)
        assert words.getHiRes().equals(before)  # a refused setHiRes changes nothing
    finally:
        u.cleanup()
