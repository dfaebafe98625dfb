"""Transparency as Java3D draws it: opaque first, then transparent with frozen depth writes, maybe sorted.

Rendered the Java3D way (SimpleUniverse, nominal view, off-screen canvas,
black background).  Blending is OpenGL's ``src·a + dst·(1 - a)`` with
``a = 1 - transparency`` (TransparencyAttributes' default blend functions),
checked to within one level of 255.
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    ColoringAttributes,
    Color3f,
    GeometryArray,
    QuadArray,
    Shape3D,
    TransparencyAttributes,
    View,
)
from scenegraph.testing.snapshot import offscreen_universe, render_offscreen
from scenegraph.view.camera import compute_camera

N = 64


def square(half=0.5, z=0.0, center=(0.0, 0.0)) -> QuadArray:
    cx, cy = center
    g = QuadArray(4, GeometryArray.COORDINATES)
    g.setCoordinates(
        0,
        np.array(
            [
                (cx - half, cy - half, z),
                (cx + half, cy - half, z),
                (cx + half, cy + half, z),
                (cx - half, cy + half, z),
            ]
        ),
    )
    return g


def coloured(rgb, transparency=None, mode=TransparencyAttributes.BLENDED, src=None, dst=None) -> Appearance:
    ap = Appearance(coloring_attributes=ColoringAttributes(Color3f(*rgb), ColoringAttributes.SHADE_GOURAUD))
    if transparency is not None:
        ta = TransparencyAttributes(mode, transparency)
        if src is not None:
            ta.setSrcBlendFunction(src)
            ta.setDstBlendFunction(dst)
        ap.setTransparencyAttributes(ta)
    return ap


def render(*shapes, sort=None, freeze=None) -> np.ndarray:
    universe = offscreen_universe((N, N))
    try:
        view = universe.getViewer().getView()
        if sort is not None:
            view.setTransparencySortingPolicy(sort)
        if freeze is not None:
            view.setDepthBufferFreezeTransparent(freeze)
        root = BranchGroup()
        for shape in shapes:
            root.addChild(shape)
        universe.addBranchGraph(root)
        return np.asarray(render_offscreen(universe.getCanvas())).astype(int)
    finally:
        universe.cleanup()


def centre(frame) -> np.ndarray:
    return frame[N // 2, N // 2]


def close(actual, expected, tol=1) -> bool:
    return bool(np.all(np.abs(np.asarray(actual) - np.asarray(expected)) <= tol))


def blend(src, a, dst) -> np.ndarray:
    return np.round((np.asarray(src) * a + np.asarray(dst) * (1.0 - a)) * 255).astype(int)


@pytest.mark.gl
def test_half_transparent_over_opaque_blends_src_alpha_plus_dst_one_minus_alpha():
    opaque = Shape3D(square(0.6, z=-0.3), coloured((0.0, 0.2, 1.0)))
    glass = Shape3D(square(0.4, z=0.2), coloured((1.0, 0.5, 0.0), transparency=0.5))
    frame = render(opaque, glass)
    assert close(centre(frame), blend((1.0, 0.5, 0.0), 0.5, (0.0, 0.2, 1.0)))
    frame = render(opaque, Shape3D(square(0.4, z=0.2), coloured((1.0, 0.5, 0.0), transparency=0.75)))
    assert close(centre(frame), blend((1.0, 0.5, 0.0), 0.25, (0.0, 0.2, 1.0)))
    assert close(frame[N // 2, 16], np.round(np.array([0.0, 0.2, 1.0]) * 255))  # outside the glass: opaque


@pytest.mark.gl
def test_transparent_shapes_are_drawn_after_opaque_ones_whatever_the_scene_order():
    glass = Shape3D(square(0.4, z=0.2), coloured((1.0, 0.0, 0.0), transparency=0.5))
    opaque = Shape3D(square(0.6, z=-0.3), coloured((0.0, 0.0, 1.0)))
    frame = render(glass, opaque)  # the glass comes first in the scene
    assert close(centre(frame), blend((1, 0, 0), 0.5, (0, 0, 1)))


def _two_panes():
    near = Shape3D(square(0.4, z=0.2), coloured((1.0, 0.0, 0.0), transparency=0.5))
    far = Shape3D(square(0.4, z=-0.2), coloured((0.0, 1.0, 0.0), transparency=0.5))
    return near, far  # scene order: near first


@pytest.mark.gl
def test_depth_writes_are_frozen_for_transparent_shapes_by_default():
    near, far = _two_panes()
    frame = render(near, far)  # Java3D's defaults: freeze on, no sorting -> scene order
    over_black = blend((1, 0, 0), 0.5, (0, 0, 0)) / 255
    assert close(centre(frame), blend((0, 1, 0), 0.5, over_black))  # far still drawn over near
    near, far = _two_panes()
    frame = render(near, far, freeze=False)  # near wrote depth: far is hidden behind it
    assert close(centre(frame), blend((1, 0, 0), 0.5, (0, 0, 0)))


@pytest.mark.gl
def test_transparency_sort_geometry_draws_back_to_front():
    near, far = _two_panes()
    frame = render(near, far, sort=View.TRANSPARENCY_SORT_GEOMETRY)
    over_black = blend((0, 1, 0), 0.5, (0, 0, 0)) / 255
    assert close(centre(frame), blend((1, 0, 0), 0.5, over_black))  # far first, near on top
    near, far = _two_panes()
    frame = render(far, near, sort=View.TRANSPARENCY_SORT_NONE)  # the same, by scene order
    assert close(centre(frame), blend((1, 0, 0), 0.5, over_black))


@pytest.mark.gl
def test_blend_functions_are_the_transparency_attributes_ones():
    base = Shape3D(square(0.6, z=-0.3), coloured((0.2, 0.2, 0.2)))
    add = Shape3D(
        square(0.4),
        coloured(
            (0.5, 0.25, 0.0), 0.0, src=TransparencyAttributes.BLEND_ONE, dst=TransparencyAttributes.BLEND_ONE
        ),
    )
    assert close(centre(render(base, add)), np.round(np.array([0.7, 0.45, 0.2]) * 255))


@pytest.mark.gl
def test_blended_mode_with_zero_transparency_is_still_in_the_transparent_pass():
    glass = Shape3D(square(0.4, z=0.2), coloured((1.0, 0.0, 0.0), transparency=0.0))
    behind = Shape3D(square(0.6, z=-0.3), coloured((0.0, 0.0, 1.0), transparency=0.5))
    frame = render(glass, behind)  # both transparent; freeze: the one behind is not hidden by depth
    assert close(centre(frame), blend((0, 0, 1), 0.5, (1, 0, 0)))


@pytest.mark.gl
def test_transparency_mode_none_and_screen_door():
    frame = render(Shape3D(square(0.6), coloured((1.0, 0.0, 0.0), 0.5, mode=TransparencyAttributes.NONE)))
    assert centre(frame).tolist() == [255, 0, 0]  # NONE: opaque
    frame = render(
        Shape3D(square(1.0), coloured((1.0, 0.0, 0.0), 0.75, mode=TransparencyAttributes.SCREEN_DOOR))
    )
    drawn = (frame[..., 0] == 255).mean()
    assert drawn == pytest.approx(0.25, abs=0.01)  # a 4 x 4 stipple keeps int(alpha * 16) of 16 pixels
    assert set(np.unique(frame[..., 0])) == {0, 255}  # drawn or not, never blended


@pytest.mark.gl
def test_a_transparent_lit_shape_blends_its_lit_colour():
    from scenegraph import BoundingSphere, DirectionalLight, Material, Point3d, Vector3f

    light = DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1))
    light.setInfluencingBounds(BoundingSphere(Point3d(), 10.0))
    g = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.NORMALS)
    g.setCoordinates(0, np.array([(-0.4, -0.4, 0.2), (0.4, -0.4, 0.2), (0.4, 0.4, 0.2), (-0.4, 0.4, 0.2)]))
    g.setNormals(0, np.array([(0, 0, 1)] * 4, np.float32))
    ap = Appearance(
        material=Material(Color3f(0, 0, 0), Color3f(0, 0, 0), Color3f(1.0, 0.6, 0.0), Color3f(0, 0, 0), 8),
        transparency_attributes=TransparencyAttributes(TransparencyAttributes.NICEST, 0.5),
    )
    frame = render(Shape3D(square(0.6, z=-0.3), coloured((0.0, 0.0, 1.0))), Shape3D(g, ap), light)
    assert close(centre(frame), blend((1.0, 0.6, 0.0), 0.5, (0, 0, 1)))


def test_the_view_settings_reach_the_camera():
    universe = offscreen_universe((N, N))
    try:
        view = universe.getViewer().getView()
        camera = compute_camera(view, universe.getCanvas())
        assert camera.transparency_sort == View.TRANSPARENCY_SORT_NONE and camera.depth_freeze_transparent
        view.setTransparencySortingPolicy(View.TRANSPARENCY_SORT_GEOMETRY)
        view.setDepthBufferFreezeTransparent(False)
        camera = compute_camera(view, universe.getCanvas())
        assert (
            camera.transparency_sort == View.TRANSPARENCY_SORT_GEOMETRY
            and not camera.depth_freeze_transparent
        )
        x, y, z, r = camera.activation
        assert (x, y, r) == (0.0, 0.0, 62.0) and z == pytest.approx(2.414213562373095)
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_rendering_attributes_alpha_test_and_depth_test():
    from scenegraph import RenderingAttributes

    ra = RenderingAttributes()
    ra.setAlphaTestFunction(RenderingAttributes.GREATER)
    ra.setAlphaTestValue(0.5)
    kept = coloured((1.0, 0.0, 0.0), 0.4)  # alpha 0.6 > 0.5: drawn
    kept.setRenderingAttributes(ra)
    dropped = coloured((1.0, 0.0, 0.0), 0.6)  # alpha 0.4: discarded
    dropped.setRenderingAttributes(ra)
    assert centre(render(Shape3D(square(0.4), kept)))[0] > 0
    assert centre(render(Shape3D(square(0.4), dropped))).tolist() == [0, 0, 0]
    no_depth = RenderingAttributes()
    no_depth.setDepthBufferEnable(False)
    far = coloured((0.0, 1.0, 0.0))
    far.setRenderingAttributes(no_depth)
    frame = render(Shape3D(square(0.4, z=0.2), coloured((1.0, 0.0, 0.0))), Shape3D(square(0.4, z=-0.2), far))
    assert centre(frame).tolist() == [0, 255, 0]  # drawn later without the depth test: on top
