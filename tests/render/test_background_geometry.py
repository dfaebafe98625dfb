"""Background geometry (Java3D ``Background.setGeometry``): drawn at infinity, behind the scene.

The geometry branch is drawn in background space: the view's rotation only, near/far 0.05/1.5, depth
writes off, after the colour and image and before the scene (``RenderBin.renderBackground``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    Background,
    BoundingSphere,
    BranchGroup,
    ColoringAttributes,
    Color3f,
    GeometryArray,
    Point3d,
    QuadArray,
    Shape3D,
    Transform3D,
    TransformGroup,
    Vector3d,
)
from scenegraph.behaviors.behavior import Behavior
from scenegraph.exceptions import CapabilityNotSetException, IllegalSceneGraphException, IllegalSharingException
from scenegraph.testing.snapshot import offscreen_universe, render_offscreen

N = 64
WIDE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)
RED, GREEN, BLUE = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


def quad(half: float, z: float, rgb, center=(0.0, 0.0)) -> Shape3D:
    cx, cy = center
    g = QuadArray(4, GeometryArray.COORDINATES)
    g.setCoordinates(0, np.array([(cx - half, cy - half, z), (cx + half, cy - half, z),
                                  (cx + half, cy + half, z), (cx - half, cy + half, z)]))
    return Shape3D(g, Appearance(coloring_attributes=ColoringAttributes(Color3f(*rgb), ColoringAttributes.SHADE_FLAT)))


def background(*shapes, colour=(0.0, 0.0, 0.0)) -> Background:
    branch = BranchGroup()
    for shape in shapes:
        branch.addChild(shape)
    bg = Background(branch)
    bg.setColor(Color3f(*colour))
    bg.setApplicationBounds(WIDE)
    return bg


def frame(*nodes, vp: Transform3D | None = None, back: float | None = None) -> np.ndarray:
    universe = offscreen_universe((N, N))
    try:
        root = BranchGroup()
        for node in nodes:
            root.addChild(node)
        universe.addBranchGraph(root)
        if vp is not None:
            universe.getViewingPlatform().getViewPlatformTransform().setTransform(vp)
        if back is not None:
            universe.getViewer().getView().setBackClipDistance(back)
        return np.asarray(render_offscreen(universe.getCanvas())).astype(int)[..., :3]
    finally:
        universe.cleanup()


def colour_of(px) -> tuple:
    return tuple(int(c) for c in px)


pytestmark = pytest.mark.gl


def test_geometry_fills_behind_the_scene():
    # a green quad at distance 1 covering the view; a red scene square in front of it
    bg = background(quad(2.0, -1.0, GREEN), colour=BLUE)
    img = frame(bg, quad(0.3, 0.0, RED))
    assert colour_of(img[N // 2, N // 2]) == (255, 0, 0)
    assert colour_of(img[2, 2]) == (0, 255, 0)  # the geometry hides the background colour


def test_geometry_is_drawn_over_the_colour_only_where_it_is():
    bg = background(quad(0.1, -1.0, GREEN, center=(0.25, 0.0)), colour=BLUE)
    img = frame(bg)
    assert colour_of(img[N // 2, N // 2]) == (0, 0, 255)
    right = int((0.25 / math.tan(math.pi / 8) + 1.0) / 2.0 * N)
    assert colour_of(img[N // 2, right]) == (0, 255, 0)


def test_translation_of_the_view_does_not_move_it():
    bg = background(quad(0.2, -1.0, GREEN))
    t = Transform3D()
    t.setTranslation(Vector3d(5.0, 3.0, 40.0))  # far away: geometry stays put, scene gone
    still = frame(bg, vp=Transform3D(_nominal()))
    moved_bg = background(quad(0.2, -1.0, GREEN))
    moved = frame(moved_bg, vp=t)
    assert np.array_equal(still, moved)
    assert colour_of(moved[N // 2, N // 2]) == (0, 255, 0)


def test_rotation_of_the_view_turns_it():
    bg = background(quad(0.2, -1.0, GREEN))
    t = Transform3D()
    t.rotY(math.radians(20.0))  # turned left: the quad straight ahead moves right
    img = frame(bg, vp=t)
    row = img[N // 2]
    green = [x for x in range(N) if colour_of(row[x]) == (0, 255, 0)]
    assert green and min(green) > N // 2


def test_not_clipped_by_the_back_clip_distance():
    # back clip 0.01 m physical: anything in the scene at distance 1 would be cut; background geometry is not
    bg = background(quad(2.0, -1.0, GREEN), colour=BLUE)
    img = frame(bg, back=0.2)
    assert colour_of(img[N // 2, N // 2]) == (0, 255, 0)


def test_geometry_of_an_inactive_background_is_not_drawn():
    bg = background(quad(2.0, -1.0, GREEN), colour=BLUE)
    bg.setApplicationBounds(BoundingSphere(Point3d(100.0, 0.0, 0.0), 1.0))
    img = frame(bg)
    assert colour_of(img[N // 2, N // 2]) == (0, 0, 0)


def test_set_geometry_while_live_redraws():
    bg = background(quad(2.0, -1.0, GREEN))
    bg.setCapability(Background.ALLOW_GEOMETRY_WRITE)
    universe = offscreen_universe((N, N))
    try:
        root = BranchGroup()
        root.addChild(bg)
        universe.addBranchGraph(root)
        canvas = universe.getCanvas()
        first = np.asarray(render_offscreen(canvas)).astype(int)
        branch = BranchGroup()
        branch.addChild(quad(2.0, -1.0, RED))
        bg.setGeometry(branch)
        second = np.asarray(render_offscreen(canvas)).astype(int)
        assert colour_of(first[N // 2, N // 2][:3]) == (0, 255, 0)
        assert colour_of(second[N // 2, N // 2][:3]) == (255, 0, 0)
    finally:
        universe.cleanup()


def _nominal() -> Transform3D:
    t = Transform3D()
    t.setTranslation(Vector3d(0.0, 0.0, 1.0 / math.tan(math.pi / 8)))
    return t


# -- API -----------------------------------------------------------------------------------------------
def test_illegal_leaf_in_the_branch_is_refused():
    branch = BranchGroup()

    class Idle(Behavior):
        def initialize(self):
            pass

        def process_stimulus(self, criteria):
            pass

    branch.addChild(Idle())
    with pytest.raises(IllegalSceneGraphException, match="illegal node under Background geometry"):
        Background(branch)


def test_branch_with_a_parent_or_another_background_is_refused():
    branch = BranchGroup()
    parent = BranchGroup()
    parent.addChild(branch)
    with pytest.raises(IllegalSharingException):
        Background(branch)


def test_geometry_capabilities_when_live():
    bg = background(quad(1.0, -1.0, GREEN))
    root = BranchGroup()
    root.addChild(bg)
    root.compile()
    with pytest.raises(CapabilityNotSetException):
        bg.setGeometry(None)
    assert bg.getGeometry() is not None  # ALLOW_GEOMETRY_READ is a default read capability
