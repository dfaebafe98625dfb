"""Background (colour, image, application bounds, which one is active) and LinearFog / ExponentialFog.

Rendered the Java3D way (SimpleUniverse, nominal view: the eye at
z = 1/tan(π/8) looking down -z, ViewPlatform activation radius 62).  Fog is
measured in planar eye-space depth: a point at world z lies ``EYE - z`` in
front of the eye wherever it is on the screen.  Expected colours are the
formulas ``f·C + (1 - f)·fog colour`` with ``f = (back - z)/(back - front)``
or ``exp(-density·z)``, clamped, within one level of 255.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import snapshot
from scenegraph import (
    Appearance,
    Background,
    BoundingLeaf,
    BoundingSphere,
    BranchGroup,
    ColoringAttributes,
    Color3f,
    DirectionalLight,
    ExponentialFog,
    GeometryArray,
    Group,
    LinearFog,
    Material,
    Point3d,
    QuadArray,
    Shape3D,
    Switch,
    Transform3D,
    TransformGroup,
    Vector3f,
)
from scenegraph.render._environment import active_background
from scenegraph.components.image_component import ImageComponent, ImageComponent2D
from scenegraph.render.data import BackgroundData, CameraData, Environment
from scenegraph.testing.snapshot import offscreen_universe, render_offscreen

N = 64
EYE = 1.0 / math.tan(math.pi / 8)
WIDE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)


def square(half=0.5, z=0.0, center=(0.0, 0.0), normals=False) -> QuadArray:
    cx, cy = center
    g = QuadArray(4, GeometryArray.COORDINATES | (GeometryArray.NORMALS if normals else 0))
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
    if normals:
        g.setNormals(0, np.array([(0, 0, 1)] * 4, np.float32))
    return g


def coloured(rgb) -> Appearance:
    return Appearance(coloring_attributes=ColoringAttributes(Color3f(*rgb), ColoringAttributes.SHADE_GOURAUD))


def bounded(node, bounds=WIDE):
    if isinstance(node, Background):
        node.setApplicationBounds(bounds)
    else:
        node.setInfluencingBounds(bounds)
    return node


def render(*nodes, size=N) -> np.ndarray:
    """One frame of ``nodes`` under one root, through ``scenegraph.snapshot`` (the reference set-up)."""
    root = BranchGroup()
    for node in nodes:
        root.addChild(node)
    return np.asarray(snapshot(root, size=(size, size))).astype(int)


def close(actual, expected, tol=1) -> bool:
    return bool(np.all(np.abs(np.asarray(actual) - np.asarray(expected)) <= tol))


def fogged(colour, f, fog_colour) -> np.ndarray:
    f = min(max(f, 0.0), 1.0)
    return np.round((f * np.asarray(colour, float) + (1 - f) * np.asarray(fog_colour, float)) * 255).astype(
        int
    )


def pixel(frame, x, y, z=0.0):
    """The pixel showing world point (x, y, z) (perspective divide of the nominal view)."""
    n = frame.shape[0]
    s = EYE / (EYE - z)
    col = min(n - 1, int((x * s + 1.0) / 2.0 * n))
    row = min(n - 1, int((1.0 - y * s) / 2.0 * n))
    return frame[row, col]


# -- fog ------------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_linear_fog_at_known_depths_gives_the_formulas_colour():
    fog = bounded(LinearFog(Color3f(0.0, 0.0, 1.0), 2.0, 4.0))
    near = Shape3D(square(0.3, z=0.0, center=(-0.5, 0)), coloured((1.0, 0.0, 0.0)))
    far = Shape3D(square(0.3, z=-1.0, center=(0.5, 0)), coloured((1.0, 0.0, 0.0)))
    frame = render(near, far, fog)
    assert close(pixel(frame, -0.5, 0.0), fogged((1, 0, 0), (4.0 - EYE) / 2.0, (0, 0, 1)))  # z_eye = 2.414
    assert close(pixel(frame, 0.5, 0.0, -1.0), fogged((1, 0, 0), (4.0 - EYE - 1.0) / 2.0, (0, 0, 1)))


@pytest.mark.gl
def test_fog_uses_planar_eye_depth_not_the_distance():
    fog = bounded(LinearFog(Color3f(0.0, 1.0, 0.0), 2.0, 3.0))
    frame = render(Shape3D(square(0.95), coloured((1.0, 0.0, 0.0))), fog)
    expected = fogged((1, 0, 0), 3.0 - EYE, (0, 1, 0))
    assert close(pixel(frame, 0.0, 0.0), expected) and close(pixel(frame, 0.9, 0.9), expected)


@pytest.mark.gl
def test_exponential_fog_gives_the_formulas_colour():
    fog = bounded(ExponentialFog(Color3f(0.5, 0.5, 0.5), 0.3))
    frame = render(Shape3D(square(0.5), coloured((1.0, 0.0, 0.0))), fog)
    assert close(pixel(frame, 0, 0), fogged((1, 0, 0), math.exp(-fog.getDensity() * EYE), (0.5, 0.5, 0.5)))


@pytest.mark.gl
def test_fog_distances_are_in_the_fog_nodes_local_units():
    t = Transform3D()
    t.setScale(2.0)
    scaled = TransformGroup(t)
    scaled.addChild(bounded(LinearFog(Color3f(0.0, 0.0, 1.0), 1.0, 2.0)))  # world: 2 .. 4
    frame = render(Shape3D(square(0.5), coloured((1.0, 0.0, 0.0))), scaled)
    assert close(pixel(frame, 0, 0), fogged((1, 0, 0), (4.0 - EYE) / 2.0, (0, 0, 1)))
    scaled = TransformGroup(t)
    scaled.addChild(bounded(ExponentialFog(Color3f(0.0, 0.0, 1.0), 0.6)))  # per world unit: 0.3
    frame = render(Shape3D(square(0.5), coloured((1.0, 0.0, 0.0))), scaled)
    assert close(pixel(frame, 0, 0), fogged((1, 0, 0), math.exp(-0.3 * EYE), (0, 0, 1)))


@pytest.mark.gl
def test_fog_applies_to_lit_shapes_after_lighting():
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    ap = Appearance(
        material=Material(Color3f(0, 0, 0), Color3f(0, 0, 0), Color3f(0.8, 0.4, 0.0), Color3f(0, 0, 0), 10)
    )
    fog = bounded(LinearFog(Color3f(0.0, 0.0, 1.0), 2.0, 4.0))
    frame = render(Shape3D(square(0.5, normals=True), ap), light, fog)
    assert close(pixel(frame, 0, 0), fogged((0.8, 0.4, 0.0), (4.0 - EYE) / 2.0, (0, 0, 1)))


@pytest.mark.gl
def test_fog_without_bounds_or_out_of_bounds_has_no_effect():
    shape = Shape3D(square(0.5), coloured((1.0, 0.0, 0.0)))
    assert pixel(render(shape, LinearFog(Color3f(0, 0, 1), 0.0, 1.0)), 0, 0).tolist() == [255, 0, 0]
    far = bounded(LinearFog(Color3f(0, 0, 1), 0.0, 1.0), BoundingSphere(Point3d(10, 0, 0), 1.0))
    assert pixel(render(Shape3D(square(0.5), coloured((1.0, 0.0, 0.0))), far), 0, 0).tolist() == [255, 0, 0]


@pytest.mark.gl
def test_scoped_fog_acts_only_on_its_scope():
    a, b = Group(), Group()
    a.addChild(Shape3D(square(0.3, center=(-0.5, 0)), coloured((1.0, 0.0, 0.0))))
    b.addChild(Shape3D(square(0.3, center=(0.5, 0)), coloured((1.0, 0.0, 0.0))))
    fog = bounded(LinearFog(Color3f(0, 0, 1), 0.0, 1.0))  # everything beyond 1 is fog colour
    fog.addScope(b)
    frame = render(a, b, fog)
    assert pixel(frame, -0.5, 0).tolist() == [255, 0, 0] and pixel(frame, 0.5, 0).tolist() == [0, 0, 255]


@pytest.mark.gl
def test_of_several_fogs_the_closest_region_wins():
    shape = Shape3D(square(0.2, center=(0.5, 0)), coloured((1.0, 0.0, 0.0)))
    big = bounded(LinearFog(Color3f(0, 1, 0), 0.0, 1.0), BoundingSphere(Point3d(0, 0, 0), 50.0))
    close_by = bounded(LinearFog(Color3f(0, 0, 1), 0.0, 1.0), BoundingSphere(Point3d(0.5, 0, 0), 1.0))
    assert pixel(render(shape, big, close_by), 0.5, 0).tolist() == [0, 0, 255]


# -- background -------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_an_active_background_clears_the_canvas():
    frame = render(bounded(Background(Color3f(0.2, 0.4, 0.6))), Shape3D(square(0.2), coloured((1, 0, 0))))
    assert close(frame[2, 2], np.round(np.array([0.2, 0.4, 0.6]) * 255)) and pixel(frame, 0, 0).tolist() == [
        255,
        0,
        0,
    ]


@pytest.mark.gl
def test_a_background_without_application_bounds_or_out_of_reach_is_not_used():
    assert (render(Background(Color3f(1, 1, 1))) == 0).all()
    out_of_reach = bounded(Background(Color3f(1, 1, 1)), BoundingSphere(Point3d(200, 0, 0), 10.0))
    assert (render(out_of_reach) == 0).all()  # the activation sphere (radius 62) does not reach it
    switch = Switch(Switch.CHILD_NONE)
    switch.addChild(bounded(Background(Color3f(1, 1, 1))))
    assert (render(switch) == 0).all()


@pytest.mark.gl
def test_of_several_backgrounds_the_closest_region_wins():
    everywhere = bounded(Background(Color3f(0, 1, 0)), BoundingSphere(Point3d(0, 0, 0), 1000.0))
    here = bounded(Background(Color3f(0, 0, 1)), BoundingSphere(Point3d(0, 0, 2.4), 1.0))
    assert render(everywhere, here)[0, 0].tolist() == [0, 0, 255]  # inside the activation sphere: closest
    assert render(everywhere)[0, 0].tolist() == [0, 255, 0]


@pytest.mark.gl
def test_a_background_bounding_leaf_overrides_its_bounds():
    leaf = BoundingLeaf(BoundingSphere(Point3d(500, 0, 0), 1.0))
    bg = bounded(Background(Color3f(1, 1, 1)))
    bg.setApplicationBoundingLeaf(leaf)
    assert (render(bg, leaf) == 0).all()


def test_active_background_selection_is_pure_data():
    def data(key, center, radius, colour):
        return BackgroundData((key,), colour, BoundingSphere(Point3d(*center), radius))

    env = Environment(backgrounds=[data("a", (0, 0, 0), 100, (1, 0, 0)), data("b", (5, 0, 0), 1, (0, 1, 0))])
    camera = CameraData(
        "perspective", 1.0, 1.0, 1.0, 1.0, 0.1, 10.0, np.eye(4), 8, 8, activation=(5, 0, 0, 2)
    )
    assert active_background(env, camera).key == ("b",)
    camera = CameraData(
        "perspective", 1.0, 1.0, 1.0, 1.0, 0.1, 10.0, np.eye(4), 8, 8, activation=(-50, 0, 0, 2)
    )
    assert active_background(env, camera).key == ("a",)
    assert active_background(Environment(), camera) is None and active_background(None, camera) is None


def _image(w=16, h=8) -> ImageComponent2D:
    pixels = np.zeros((h, w, 3), np.uint8)
    pixels[..., 0] = (np.arange(w) * 15)[None, :]
    pixels[..., 1] = (np.arange(h) * 30)[:, None]
    pixels[..., 2] = 200
    return ImageComponent2D(ImageComponent.FORMAT_RGB, pixels), pixels


@pytest.mark.gl
def test_a_background_image_is_drawn_at_the_top_left_over_the_colour():
    component, pixels = _image()
    bg = bounded(Background(component))
    bg.setColor(Color3f(0.0, 1.0, 0.0))
    frame = render(bg)
    assert (frame[:8, :16] == pixels).all()
    assert (frame[8:, :] == (0, 255, 0)).all() and (frame[:, 16:] == (0, 255, 0)).all()


@pytest.mark.parametrize(
    "mode",
    [
        Background.SCALE_FIT_ALL,
        Background.SCALE_REPEAT,
        Background.SCALE_NONE_CENTER,
        Background.SCALE_FIT_MIN,
        Background.SCALE_FIT_MAX,
    ],
)
@pytest.mark.gl
def test_background_image_scale_modes(mode):
    component, pixels = _image()
    bg = bounded(Background(component))
    bg.setImageScaleMode(mode)
    frame = render(bg)
    if mode == Background.SCALE_FIT_ALL:  # stretched to 64 x 64: 4 x 8 px per texel
        assert (frame[0, 0] == pixels[0, 0]).all() and (frame[-1, -1] == pixels[-1, -1]).all()
    elif mode == Background.SCALE_REPEAT:
        assert (frame[:8, :16] == pixels).all() and (frame[8:16, 16:32] == pixels).all()
    elif mode == Background.SCALE_NONE_CENTER:
        assert (frame[28:36, 24:40] == pixels).all() and (frame[0, 0] == 0).all()
    elif mode == Background.SCALE_FIT_MIN:  # scale min(4, 8) = 4: a 64 x 32 image at the top
        assert (frame[0, 0] == pixels[0, 0]).all() and (frame[40:] == 0).all() and frame[30, 60].any()
    else:  # FIT_MAX: scale 8, 128 x 64, clipped on the right
        assert (frame[0, 0] == pixels[0, 0]).all() and frame[63, 63].any()


@pytest.mark.gl
def test_geometry_is_drawn_over_the_background_image():
    component, _ = _image()
    bg = bounded(Background(component))
    bg.setImageScaleMode(Background.SCALE_FIT_ALL)
    frame = render(bg, Shape3D(square(0.3), coloured((1.0, 1.0, 1.0))))
    assert pixel(frame, 0, 0).tolist() == [255, 255, 255]


@pytest.mark.gl
def test_background_changes_reach_the_next_frame():
    universe = offscreen_universe((N, N))
    try:
        bg = bounded(Background(Color3f(1, 0, 0)))
        bg.setCapability(Background.ALLOW_COLOR_WRITE)
        root = BranchGroup()
        root.addChild(bg)
        universe.addBranchGraph(root)
        canvas = universe.getCanvas()
        assert np.asarray(render_offscreen(canvas))[0, 0].tolist() == [255, 0, 0]
        bg.setColor(Color3f(0, 0, 1))
        assert np.asarray(render_offscreen(canvas))[0, 0].tolist() == [0, 0, 255]
    finally:
        universe.cleanup()


def test_node_api_defaults_and_capabilities():
    bg = Background()
    assert tuple(bg.getColor()) == (0, 0, 0) and bg.getImage() is None and bg.getApplicationBounds() is None
    assert bg.getImageScaleMode() == Background.SCALE_NONE
    fog = LinearFog()
    assert (fog.getFrontDistance(), fog.getBackDistance()) == (
        0.1,
        1.0,
    ) and fog.getInfluencingBounds() is None
    assert ExponentialFog().getDensity() == 1.0 and fog.numScopes() == 0
    root = BranchGroup()
    root.addChild(fog)
    root.compile()
    from scenegraph.exceptions import CapabilityNotSetException

    with pytest.raises(CapabilityNotSetException):
        fog.setFrontDistance(2.0)
    assert fog.getFrontDistance() == 0.1  # READ bits are set by default


def test_the_compiler_names_the_fog_of_each_shape_and_lists_the_backgrounds():
    from scenegraph import Locale, VirtualUniverse
    from scenegraph.render.extract import SceneExtractor

    universe = VirtualUniverse()
    root = BranchGroup()
    t = Transform3D()
    t.setScale(3.0)
    scaled = TransformGroup(t)
    fog = bounded(LinearFog(Color3f(0, 0, 1), 1.0, 2.0), BoundingSphere(Point3d(0, 0, 0), 0.5))
    scaled.addChild(fog)
    root.addChild(scaled)
    near = Shape3D(square(0.2), coloured((1, 0, 0)))
    far = Shape3D(square(0.2, center=(5, 0)), coloured((1, 0, 0)))
    root.addChild(near)
    root.addChild(far)
    root.addChild(bounded(Background(Color3f(0.1, 0.2, 0.3))))
    Locale(universe).addBranchGraph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    (data,) = compiler.environment.fogs.values()
    assert data.kind == "linear" and (data.front, data.back) == pytest.approx((3.0, 6.0))
    by_shape = {item.shape: item.fog for item in compiler.items.values()}
    assert by_shape[near] == data.key and by_shape[far] is None  # the fog region (radius 1.5) misses it
    (bg,) = compiler.environment.backgrounds
    assert bg.color == pytest.approx((0.1, 0.2, 0.3)) and bg.region.getRadius() == 100.0
    compiler.close()
