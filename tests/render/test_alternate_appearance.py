"""AlternateAppearance: the shapes that allow it (setAppearanceOverrideEnable) and that its region and
scope reach are drawn with its appearance; the closest of several wins; the others keep their own."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BoundingBox,
    BoundingSphere,
    BranchGroup,
    CapabilityNotSetException,
    ColoringAttributes,
    Group,
    Point3d,
    QuadArray,
    Shape3D,
    SimpleUniverse,
    snapshot,
)
from scenegraph.nodes.alternate_appearance import AlternateAppearance
from scenegraph.testing.snapshot import offscreen_canvas

RED, GREEN, BLUE, WHITE = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 1.0, 1.0)
N = 64


def coloured(rgb) -> Appearance:
    appearance = Appearance()
    appearance.setColoringAttributes(ColoringAttributes(*rgb, ColoringAttributes.SHADE_FLAT))
    return appearance


def quad(cx, override=True, rgb=WHITE) -> Shape3D:
    geometry = QuadArray(4, QuadArray.COORDINATES)
    geometry.setCoordinates(0, [cx - 0.2, -0.2, 0, cx + 0.2, -0.2, 0, cx + 0.2, 0.2, 0, cx - 0.2, 0.2, 0])
    shape = Shape3D(geometry, coloured(rgb))
    shape.setCapability(Shape3D.ALLOW_APPEARANCE_OVERRIDE_WRITE)
    shape.setAppearanceOverrideEnable(override)
    return shape


def alternate(rgb, region) -> AlternateAppearance:
    alt = AlternateAppearance(coloured(rgb))
    alt.setInfluencingBounds(region)
    return alt


def at(image, x):
    return image[N // 2, int((x + 1.0) / 2.0 * N)].tolist()


EVERYWHERE = BoundingSphere(Point3d(0, 0, 0), 100.0)


@pytest.mark.gl
def test_only_shapes_that_allow_it_and_are_reached_take_the_alternate_appearance():
    root = BranchGroup()
    root.addChild(quad(-0.6))                    # allows it, reached
    root.addChild(quad(0.0, override=False))     # reached, does not allow it
    root.addChild(quad(0.6))                     # allows it, outside the region
    root.addChild(alternate(RED, BoundingBox(Point3d(-1, -1, -1), Point3d(0.3, 1, 1))))
    image = np.asarray(snapshot(root, size=(N, N)))
    assert at(image, -0.6) == [255, 0, 0]
    assert at(image, 0.0) == [255, 255, 255] and at(image, 0.6) == [255, 255, 255]
    without = AlternateAppearance(coloured(RED))  # no region: reaches nothing
    other = BranchGroup()
    other.addChild(quad(0.0))
    other.addChild(without)
    assert at(np.asarray(snapshot(other, size=(N, N))), 0.0) == [255, 255, 255]


@pytest.mark.gl
def test_scopes_and_the_closest_of_several():
    root = BranchGroup()
    scoped = Group()
    scoped.addChild(quad(-0.6))
    root.addChild(scoped)
    root.addChild(quad(0.6))
    near = alternate(GREEN, BoundingSphere(Point3d(0.6, 0, 0), 0.5))
    far = alternate(BLUE, BoundingSphere(Point3d(2.0, 0, 0), 2.0))  # reaches both quads, farther off
    only_scoped = alternate(RED, EVERYWHERE)
    only_scoped.addScope(scoped)
    for node in (near, far, only_scoped):
        root.addChild(node)
    image = np.asarray(snapshot(root, size=(N, N)))
    assert at(image, 0.6) == [0, 255, 0]  # near and far reach it: the closer region wins
    assert at(image, -0.6) in ([255, 0, 0], [0, 0, 255])  # the scoped one, or far (both reach it)
    lone = BranchGroup()
    inner = Group()
    inner.addChild(quad(-0.6))
    lone.addChild(inner)
    lone.addChild(quad(0.6))
    scope_only = alternate(RED, EVERYWHERE)
    scope_only.addScope(inner)
    lone.addChild(scope_only)
    image = np.asarray(snapshot(lone, size=(N, N)))
    assert at(image, -0.6) == [255, 0, 0] and at(image, 0.6) == [255, 255, 255]


@pytest.mark.gl
def test_live_changes_follow_and_capabilities_are_checked():
    canvas = offscreen_canvas((N, N))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    root = BranchGroup()
    shape = quad(0.0)
    alt = alternate(RED, EVERYWHERE)
    alt.setCapability(AlternateAppearance.ALLOW_INFLUENCING_BOUNDS_WRITE)
    alt.setCapability(AlternateAppearance.ALLOW_APPEARANCE_WRITE)
    root.addChild(shape)
    root.addChild(alt)
    universe.addBranchGraph(root)
    try:
        assert at(np.asarray(canvas.render()), 0.0) == [255, 0, 0]
        alt.setAppearance(coloured(BLUE))
        assert at(np.asarray(canvas.render()), 0.0) == [0, 0, 255]
        alt.setInfluencingBounds(BoundingSphere(Point3d(5, 5, 5), 0.5))  # moved away
        assert at(np.asarray(canvas.render()), 0.0) == [255, 255, 255]
        alt.setInfluencingBounds(EVERYWHERE)
        shape.setAppearanceOverrideEnable(False)
        assert at(np.asarray(canvas.render()), 0.0) == [255, 255, 255]
        shape.setAppearanceOverrideEnable(True)
        assert at(np.asarray(canvas.render()), 0.0) == [0, 0, 255]
        with pytest.raises(CapabilityNotSetException, match="ALLOW_SCOPE_WRITE"):
            alt.addScope(Group())
        assert alt.getAppearance() is not None  # the read bits are set by default, as in Java3D
    finally:
        universe.cleanup()


def test_api_defaults_and_errors():
    alt = AlternateAppearance()
    assert alt.getAppearance() is None and alt.getInfluencingBounds() is None and alt.numScopes() == 0
    with pytest.raises(TypeError, match="Appearance or None"):
        AlternateAppearance("red")
    copy = alternate(RED, EVERYWHERE).cloneNode(True)
    assert isinstance(copy, AlternateAppearance) and copy.getInfluencingBounds() is not None
