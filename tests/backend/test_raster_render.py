"""Rasters drawn as Java3D draws them, and Canvas3D.read_raster (Java3D ``GraphicsContext3D.readRaster``).

Every scene is seen through the nominal view on a 64x64 canvas: the eye at z = E = 1/tan(pi/8) looking down
-z with a horizontal field of view of pi/4, so a world point (x, y, z) projects to normalized
``(x, y) * E / (E - z)`` and, in window pixels, to ``X = (ndc_x + 1) / 2 * 64`` from the left and
``Y = (1 - ndc_y) / 2 * 64 - 1`` from the top (Java3D's ``getPixelLocationFromImagePlate``: AWT rows, the
point is the lower-left corner of the raster's upper-left pixel).  The image's upper-left pixel is the first
pixel whose centre is right of and below that corner: column ``ceil(X - 1/2)``, row ``ceil(Y - 1/2)``, and
the image follows one texel per pixel, however far the point is.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BranchGroup,
    Color3f,
    ColoringAttributes,
    DepthComponentFloat,
    DepthComponentInt,
    DepthComponentNative,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    ImageComponent,
    ImageComponent2D,
    Material,
    PickInfo,
    PickRay,
    Point3d,
    Point3f,
    QuadArray,
    Raster,
    RenderingAttributes,
    Shape3D,
    Texture2D,
    Transform3D,
    TransformGroup,
    TransparencyAttributes,
    Vector3d,
)
from scenegraph.testing.snapshot import offscreen_universe
from scenegraph.view.camera import compute_camera

pytestmark = pytest.mark.gl

N = 64
EYE = 1.0 / math.tan(math.pi / 8)
BLACK = (0, 0, 0)


def corner(x, y, z=0.0):
    """The (row, column) of the image's upper-left pixel for a raster at world (x, y, z) (module doc)."""
    s = EYE / (EYE - z)
    X = (x * s + 1.0) / 2.0 * N
    Y = (1.0 - y * s) / 2.0 * N - 1.0
    return math.ceil(Y - 0.5), math.ceil(X - 0.5)


def picture(w=5, h=3, alpha=None):
    """A ``h`` x ``w`` image whose every pixel differs (top row first)."""
    cols, rows = np.meshgrid(np.arange(w), np.arange(h))
    rgb = np.stack([40 * cols + 15, 60 * rows + 30, np.full_like(cols, 200)], -1).astype(np.uint8)
    if alpha is None:
        return rgb
    return np.concatenate([rgb, np.asarray(alpha, np.uint8).reshape(h, w, 1)], -1)


def component(pixels, y_up=False):
    fmt = ImageComponent.FORMAT_RGBA if pixels.shape[2] == 4 else ImageComponent.FORMAT_RGB
    return ImageComponent2D(fmt, pixels, False, y_up)


def raster(pixels, position=(0.0, 0.0, 0.0), **kw):
    kw.setdefault("size", (pixels.shape[1], pixels.shape[0]))
    return Raster(position=Point3f(*position), image=component(pixels, kw.pop("y_up", False)), **kw)


def quad(z, rgb, half=1.0, x0=None):
    q = QuadArray(4, QuadArray.COORDINATES)
    lo = -half if x0 is None else x0
    q.setCoordinates(0, [lo, -half, z, half, -half, z, half, half, z, lo, half, z])
    app = Appearance()
    app.setColoringAttributes(ColoringAttributes(Color3f(*rgb), ColoringAttributes.SHADE_FLAT))
    return Shape3D(q, app)


@pytest.fixture
def universe():
    u = offscreen_universe((N, N))
    try:
        yield u
    finally:
        u.cleanup()


def draw(universe, *nodes):
    root = BranchGroup()
    for node in nodes:
        root.addChild(node if not isinstance(node, Raster) else Shape3D(node))
    universe.addBranchGraph(root)
    return universe.getCanvas().render()


def drawn(frame):
    """(rows, columns) spanned by the non-black pixels, or None."""
    ys, xs = np.nonzero(frame.any(axis=2))
    return None if len(ys) == 0 else (ys.min(), ys.max() + 1, xs.min(), xs.max() + 1)


# -- placement ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "position", [(0.25, 0.5, 0.0), (-0.4, -0.3, 0.0), (0.2, 0.1, -1.0), (-0.3, 0.25, 0.7)]
)
def test_the_upper_left_pixel_lands_at_the_projected_position_unscaled(universe, position):
    pixels = picture()
    frame = draw(universe, raster(pixels, position))
    r, c = corner(*position)
    assert drawn(frame) == (r, r + 3, c, c + 5)  # one image pixel per screen pixel, whatever the distance
    np.testing.assert_array_equal(frame[r : r + 3, c : c + 5], pixels)


def test_the_position_goes_through_the_shape_transform(universe):
    t = Transform3D()
    t.setTranslation(Vector3d(0.25, -0.25, 0.0))
    tg = TransformGroup(t)
    pixels = picture()
    tg.addChild(Shape3D(raster(pixels, (0.0, 0.5, 0.0))))
    frame = draw(universe, tg)
    r, c = corner(0.25, 0.25)
    np.testing.assert_array_equal(frame[r : r + 3, c : c + 5], pixels)
    assert drawn(frame) == (r, r + 3, c, c + 5)


def test_src_offset_and_size_crop_the_image(universe):
    pixels = picture(6, 4)
    frame = draw(universe, raster(pixels, src_offset=(2, 1), size=(3, 2)))
    r, c = corner(0, 0)
    assert drawn(frame) == (r, r + 2, c, c + 3)
    np.testing.assert_array_equal(frame[r : r + 2, c : c + 3], pixels[1:3, 2:5])


def test_negative_src_offset_and_oversize_clip_to_the_image_without_moving_it(universe):
    pixels = picture(6, 4)
    frame = draw(universe, raster(pixels, src_offset=(-2, -1), size=(4, 9)))  # Canvas3D.textureFill clamps
    r, c = corner(0, 0)
    assert drawn(frame) == (r, r + 4, c, c + 2)
    np.testing.assert_array_equal(frame[r : r + 4, c : c + 2], pixels[0:4, 0:2])


@pytest.mark.parametrize(
    "kw", [dict(size=(0, 0)), dict(src_offset=(6, 0)), dict(src_offset=(0, -3), size=(2, 3))]
)
def test_empty_parts_draw_nothing(universe, kw):
    assert drawn(draw(universe, raster(picture(6, 4), **kw))) is None


def test_dst_offset_moves_the_image_in_pixels(universe):
    pixels = picture()
    frame = draw(universe, raster(pixels, (0.25, 0.5, 0.0), dst_offset=(3, -2)))
    r, c = corner(0.25, 0.5)
    np.testing.assert_array_equal(frame[r - 2 : r + 1, c + 3 : c + 8], pixels)
    assert drawn(frame) == (r - 2, r + 1, c + 3, c + 8)


def test_y_up_images_are_taken_bottom_row_first(universe):
    pixels = picture(4, 4)
    frame = draw(universe, raster(pixels, y_up=True, src_offset=(0, 1), size=(4, 2)))
    r, c = corner(0, 0)
    np.testing.assert_array_equal(frame[r : r + 2, c : c + 4], pixels[1:3][::-1])


# -- clipping ------------------------------------------------------------------------------------------------
def test_clip_position_draws_nothing_once_the_point_leaves_the_frustum(universe):
    pixels = picture(10, 3)
    frame = draw(universe, raster(pixels, (-1.05, 0.0, 0.0)))  # 8 columns would show
    assert drawn(frame) is None


def test_clip_image_draws_the_visible_part(universe):
    pixels = picture(10, 3)
    frame = draw(universe, raster(pixels, (-1.05, 0.0, 0.0), clip_mode=Raster.CLIP_IMAGE))
    x = (-1.05 + 1.0) / 2.0 * N  # -1.6: columns 0..7 show texels 2..9
    r, _ = corner(-1.05, 0.0)
    assert math.floor(0.5 - x) == 2  # the texel under the centre of column 0
    assert drawn(frame) == (r, r + 3, 0, 8)
    np.testing.assert_array_equal(frame[r : r + 3, 0:8], pixels[:, 2:10])


@pytest.mark.parametrize("z", [5.0, -1000.0])
def test_a_point_outside_the_near_or_far_plane_draws_nothing_in_either_mode(universe, z):
    assert drawn(draw(universe, raster(picture(), (0.0, 0.0, z), clip_mode=Raster.CLIP_IMAGE))) is None


# -- depth and appearance ------------------------------------------------------------------------------------
def test_depth_tested_against_the_scene(universe):
    pixels = picture(8, 4)
    r, c = corner(0.0, 0.0)
    x_split = (c + 4) / N * 2.0 - 1.0  # a nearer quad covering the raster's right half
    near = quad(0.5, (0, 255, 0), half=0.9, x0=x_split * (EYE - 0.5) / EYE)
    behind = quad(-0.5, (255, 0, 0), half=0.9)
    frame = draw(universe, behind, raster(pixels), near)
    np.testing.assert_array_equal(frame[r : r + 4, c : c + 4], pixels[:, :4])  # over the farther quad
    assert (frame[r : r + 4, c + 4 : c + 8] == (0, 255, 0)).all()  # hidden by the nearer one
    assert (frame[r + 6, c] == (255, 0, 0)).all()


def test_depth_test_off_draws_over_nearer_shapes(universe):
    pixels = picture(8, 4)
    ras = raster(pixels)
    ra = RenderingAttributes()
    ra.setDepthBufferEnable(False)
    shape = Shape3D(ras, Appearance())
    shape.getAppearance().setRenderingAttributes(ra)
    frame = draw(universe, quad(0.5, (0, 255, 0), half=0.9), shape)
    r, c = corner(0, 0)
    np.testing.assert_array_equal(frame[r : r + 4, c : c + 8], pixels)


def test_depth_is_the_positions_depth(universe):
    canvas = universe.getCanvas()
    pixels = picture(4, 4)
    root = BranchGroup()
    root.addChild(Shape3D(raster(pixels, (0.0, 0.0, -1.0))))
    universe.addBranchGraph(root)
    _, depth = canvas.render(depth=True)
    r, c = corner(0.0, 0.0, -1.0)
    np.testing.assert_allclose(depth[r : r + 4, c : c + 4], EYE + 1.0, rtol=1e-4)  # eye distance of the point


def test_material_texture_and_colour_do_not_apply(universe):
    pixels = picture()
    app = Appearance()
    app.setMaterial(Material())
    app.setColoringAttributes(ColoringAttributes(Color3f(1, 0, 0), ColoringAttributes.SHADE_FLAT))
    app.setTexture(Texture2D(Texture2D.BASE_LEVEL, Texture2D.RGB, 4, 4))
    frame = draw(universe, Shape3D(raster(pixels), app))
    r, c = corner(0, 0)
    np.testing.assert_array_equal(frame[r : r + 3, c : c + 5], pixels)


def test_transparency_blends_the_image(universe):
    pixels = picture()
    app = Appearance()
    app.setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.5))
    frame = draw(universe, quad(-0.5, (0, 0, 255)), Shape3D(raster(pixels), app))
    r, c = corner(0, 0)
    expected = pixels * 0.5 + np.array([0, 0, 255]) * 0.5
    assert np.abs(frame[r : r + 3, c : c + 5].astype(float) - expected).max() <= 1.0


def test_image_alpha_blends_only_with_transparency_attributes_and_the_alpha_test_applies(universe):
    alpha = np.array([[0, 255, 255, 255, 0]] * 3)
    pixels = picture(alpha=alpha)
    opaque = draw(universe, raster(pixels))
    r, c = corner(0, 0)
    np.testing.assert_array_equal(opaque[r : r + 3, c : c + 5], pixels[..., :3])  # no blending: alpha ignored
    u = offscreen_universe((N, N))
    try:
        app = Appearance()
        app.setRenderingAttributes(RenderingAttributes(True, True, 0.5, RenderingAttributes.GREATER))
        tested = draw(u, Shape3D(raster(pixels), app))
    finally:
        u.cleanup()
    assert (tested[r : r + 3, c] == BLACK).all() and (tested[r : r + 3, c + 4] == BLACK).all()
    np.testing.assert_array_equal(tested[r : r + 3, c + 1 : c + 4], pixels[:, 1:4, :3])


def test_invisible_rendering_attributes_hide_it(universe):
    app = Appearance()
    ra = RenderingAttributes()
    ra.setVisible(False)
    app.setRenderingAttributes(ra)
    assert drawn(draw(universe, Shape3D(raster(picture()), app))) is None


def test_intensity_and_luminance_alpha_images_expand_as_java3d_textures(universe):
    grey = np.array([[10, 200], [90, 255]], np.uint8)
    img = ImageComponent2D(ImageComponent.FORMAT_CHANNEL8, grey)
    app = Appearance()
    app.setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.0))
    frame = draw(
        universe,
        quad(-0.5, (255, 255, 255)),
        Shape3D(Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 2, 2, img, None), app),
    )
    r, c = corner(0, 0)
    i = grey.astype(float) / 255.0  # INTENSITY: (I, I, I, I) blended SRC_ALPHA over white
    expected = (i * i + (1.0 - i)) * 255.0
    assert np.abs(frame[r : r + 2, c : c + 2, 0] - expected).max() <= 1.0


def depth_corner(x, y, z=0.0):
    """The (row, column) of a depth raster's first value for a raster at world (x, y, z): OpenGL's
    ``glRasterPos`` counts rows from the bottom without Java3D's ``- 1``, so the values start one row under
    the colour (``JoglPipeline.executeRasterDepth``'s pixel zoom (1, -1) draws them downwards)."""
    r, c = corner(x, y, z)
    return r + 1, c


def depth_values(w, h, base=0.1, step=0.01):
    return (base + step * np.arange(w * h)).astype(np.float32)


def read_depth(canvas):
    dc = DepthComponentFloat(N, N)
    canvas.read_raster(Raster(Point3f(), Raster.RASTER_DEPTH, 0, 0, N, N, None, dc))
    return dc.getDepthData().reshape(N, N)


def depth_raster(dc, position=(0.0, 0.0, 0.0), kind=Raster.RASTER_DEPTH, image=None, **kw):
    w, h = kw.pop("size", (dc.getWidth(), dc.getHeight()))
    src = kw.pop("src", (0, 0))
    ras = Raster(Point3f(*position), kind, src[0], src[1], w, h, image, dc)
    if "clip_mode" in kw:
        ras.setClipMode(kw.pop("clip_mode"))
    if "dst" in kw:
        ras.setDstOffset(*kw.pop("dst"))
    assert not kw
    return ras


@pytest.mark.parametrize("position", [(0.0, 0.0, 0.0), (0.3, -0.2, 0.0), (-0.25, 0.4, -1.0)])
def test_raster_depth_writes_its_values_into_the_depth_buffer_and_no_colour(universe, position):
    dc = DepthComponentFloat(5, 3)
    values = depth_values(5, 3)
    dc.setDepthData(values)
    frame = draw(universe, depth_raster(dc, position))
    assert drawn(frame) is None  # no colour
    d = read_depth(universe.getCanvas())
    r, c = depth_corner(*position)
    np.testing.assert_allclose(d[r : r + 3, c : c + 5], values.reshape(3, 5), atol=2.0**-23)
    rest = np.ones((N, N), bool)
    rest[r : r + 3, c : c + 5] = False
    assert (d[rest] == 1.0).all()  # everything else keeps the cleared depth


def test_int_and_native_depths_are_scaled_from_32_bits(universe):
    ints = (np.array([0.0, 0.25, 0.5, 0.75, 1.0, 0.125]) * (2**32 - 1)).astype(np.uint32)
    dc = DepthComponentInt(3, 2)
    dc.setDepthData(ints)
    draw(universe, depth_raster(dc))
    d = read_depth(universe.getCanvas())
    r, c = depth_corner(0, 0)
    np.testing.assert_allclose(d[r : r + 2, c : c + 3], (ints / (2**32 - 1)).reshape(2, 3), atol=2.0**-23)


def test_a_depth_raster_hides_what_is_drawn_after_it_behind_its_values(universe):
    dc = DepthComponentFloat(6, 4)
    dc.setDepthData(np.zeros(24, np.float32))  # nearest
    app = Appearance()
    app.setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.0))
    later = quad(0.0, (0, 255, 0), half=0.9)  # transparent: drawn after the opaque pass and its rasters
    later.getAppearance().setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.0))
    frame = draw(universe, later, depth_raster(dc, (0.2, 0.1, 0.0)))
    r, c = depth_corner(0.2, 0.1)
    assert (frame[r : r + 4, c : c + 6] == BLACK).all()
    mask = np.ones((N, N), bool)
    mask[r : r + 4, c : c + 6] = False
    near_centre = np.abs(np.arange(N) - N / 2 + 0.5) < 20
    inside = mask & near_centre[None, :] & near_centre[:, None]
    assert (frame[inside] == (0, 255, 0)).all()


def test_depth_values_go_through_the_depth_test(universe):
    dc = DepthComponentFloat(8, 4)
    dc.setDepthData(np.full(32, 0.999, np.float32))  # farther than the quad
    r, c = depth_corner(0.0, 0.0)
    x_split = (c + 4) / N * 2.0 - 1.0  # a nearer quad covering the values' right half
    near = quad(0.5, (0, 255, 0), half=0.9, x0=x_split * (EYE - 0.5) / EYE)
    draw(universe, near, depth_raster(dc))
    d = read_depth(universe.getCanvas())
    canvas = universe.getCanvas()
    np.testing.assert_allclose(d[r : r + 4, c : c + 4], 0.999, atol=2.0**-23)
    np.testing.assert_allclose(d[r : r + 4, c + 4 : c + 8], window_depth(EYE - 0.5, canvas), atol=1e-6)
    u = offscreen_universe((N, N))  # with the depth test off OpenGL writes no depth: nothing changes
    try:
        ra = RenderingAttributes()
        ra.setDepthBufferEnable(False)
        shape = Shape3D(depth_raster(dc), Appearance())
        shape.getAppearance().setRenderingAttributes(ra)
        draw(u, quad(0.5, (0, 255, 0), half=0.9, x0=x_split * (EYE - 0.5) / EYE), shape)
        off = read_depth(u.getCanvas())
        assert (off[r : r + 4, c : c + 4] == 1.0).all()
        np.testing.assert_allclose(off[r : r + 4, c + 4 : c + 8], window_depth(EYE - 0.5, canvas), atol=1e-6)
    finally:
        u.cleanup()


def test_color_depth_draws_the_colour_then_the_depth_one_row_lower(universe):
    pixels = picture()
    dc = DepthComponentInt(5, 3)
    dc.setDepthData(np.full(15, 2**31, np.uint32))
    frame = draw(universe, depth_raster(dc, kind=Raster.RASTER_COLOR_DEPTH, image=component(pixels)))
    r, c = corner(0, 0)
    np.testing.assert_array_equal(frame[r : r + 3, c : c + 5], pixels)
    d = read_depth(universe.getCanvas())
    np.testing.assert_allclose(d[r + 1 : r + 4, c : c + 5], 2**31 / (2**32 - 1), atol=2.0**-23)
    assert (d[r, c : c + 5] < 1.0).all()  # the colour's first row has the raster position's depth


def test_depth_source_offset_size_and_dst_offset(universe):
    dc = DepthComponentFloat(6, 5)
    values = depth_values(6, 5)
    dc.setDepthData(values)
    draw(universe, depth_raster(dc, size=(3, 2), src=(2, 1), dst=(4, -3)))
    d = read_depth(universe.getCanvas())
    r, c = depth_corner(0, 0)
    r, c = r - 3, c + 4
    np.testing.assert_allclose(d[r : r + 2, c : c + 3], values.reshape(5, 6)[1:3, 2:5], atol=2.0**-23)
    assert (d < 1.0).sum() == 6


def test_depth_clip_image_cuts_what_is_left_of_the_window(universe):
    """Java3D's clipImage: a location left of the first pixel moves to x = 1 and the source offset grows by
    ``int(-x) + 1``; under CLIP_POSITION the same raster draws no depth at all."""
    dc = DepthComponentFloat(10, 2)
    values = depth_values(10, 2)
    dc.setDepthData(values)
    X = -2.3  # the window x of the position, in pixels
    x = (2.0 * X / N - 1.0)  # its normalized x at z = 0
    r, _ = depth_corner(x, 0.0)
    draw(universe, depth_raster(dc, (x, 0.0, 0.0), clip_mode=Raster.CLIP_IMAGE))
    d = read_depth(universe.getCanvas())
    skip = int(-X) + 1  # 3 values cut; the fourth drawn at x = 1, so from column 1
    np.testing.assert_allclose(d[r : r + 2, 1 : 1 + 10 - skip], values.reshape(2, 10)[:, skip:], atol=2.0**-23)
    assert (d[:, 0] == 1.0).all() and (d < 1.0).sum() == 2 * (10 - skip)
    u = offscreen_universe((N, N))
    try:
        draw(u, depth_raster(dc, (x, 0.0, 0.0)))
        assert (read_depth(u.getCanvas()) == 1.0).all()
    finally:
        u.cleanup()


def test_a_raster_position_moved_off_the_window_draws_no_depth(universe):
    dc = DepthComponentFloat(4, 4)
    dc.setDepthData(np.zeros(16, np.float32))
    draw(universe, depth_raster(dc, dst=(-40, 0)))  # the position is inside; the raster position is not
    assert (read_depth(universe.getCanvas()) == 1.0).all()


# -- live changes --------------------------------------------------------------------------------------------
def test_live_changes_reach_the_next_frame(universe):
    pixels = picture(6, 4)
    ras = raster(pixels)
    for bit in (
        Raster.ALLOW_POSITION_WRITE,
        Raster.ALLOW_OFFSET_WRITE,
        Raster.ALLOW_SIZE_WRITE,
        Raster.ALLOW_IMAGE_WRITE,
        Raster.ALLOW_CLIP_MODE_WRITE,
    ):
        ras.setCapability(bit)
    ras.getImage().setCapability(ImageComponent.ALLOW_IMAGE_WRITE)
    canvas = universe.getCanvas()
    draw(universe, ras)
    ras.setPosition(Point3f(0.25, 0.5, 0.0))
    r, c = corner(0.25, 0.5)
    frame = canvas.render()
    np.testing.assert_array_equal(frame[r : r + 4, c : c + 6], pixels)
    ras.setSrcOffset(1, 1)
    ras.setSize(2, 2)
    frame = canvas.render()
    assert drawn(frame) == (r, r + 2, c, c + 2)
    np.testing.assert_array_equal(frame[r : r + 2, c : c + 2], pixels[1:3, 1:3])
    new = picture(6, 4)[::-1].copy()
    ras.getImage().set(new)  # new pixels in the same ImageComponent2D
    np.testing.assert_array_equal(canvas.render()[r : r + 2, c : c + 2], new[1:3, 1:3])
    other = np.full((4, 6, 3), 77, np.uint8)
    ras.setImage(component(other))  # another ImageComponent2D
    assert (canvas.render()[r : r + 2, c : c + 2] == 77).all()
    ras.setPosition(Point3f(-1.2, 0.5, 0.0))
    assert drawn(canvas.render()) is None
    ras.setClipMode(Raster.CLIP_IMAGE)
    ras.setDstOffset(20, 0)  # needs ALLOW_OFFSET_WRITE: set
    assert drawn(canvas.render()) is not None


def test_moving_the_transform_moves_the_raster(universe):
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    pixels = picture()
    tg.addChild(Shape3D(raster(pixels)))
    draw(universe, tg)
    t = Transform3D()
    t.setTranslation(Vector3d(-0.5, -0.25, 0.0))
    tg.setTransform(t)
    frame = universe.getCanvas().render()
    r, c = corner(-0.5, -0.25)
    np.testing.assert_array_equal(frame[r : r + 3, c : c + 5], pixels)


# -- picking -------------------------------------------------------------------------------------------------
def test_picking_uses_the_bounds_never_the_raster():
    from scenegraph import Locale, VirtualUniverse

    shape = Shape3D(raster(picture(), (0.0, 0.0, -2.0)))
    shape.setCapability(Shape3D.ALLOW_GEOMETRY_READ)
    root = BranchGroup()
    root.addChild(shape)
    Locale(VirtualUniverse()).addBranchGraph(root)
    ray = PickRay(Point3d(0, 0, 0), Vector3d(0, 0, -1))
    flags = PickInfo.NODE
    assert [i.getNode() for i in root.pickAll(PickInfo.PICK_BOUNDS, flags, ray)] == [shape]
    assert not root.pickAll(PickInfo.PICK_GEOMETRY, flags, ray)


# -- read_raster ---------------------------------------------------------------------------------------------
def scene_frame(universe, depth=False):
    pixels = picture(8, 6)
    root = BranchGroup()
    root.addChild(quad(-0.5, (0, 0, 255), half=0.5))
    root.addChild(Shape3D(raster(pixels, (0.25, 0.5, 0.0))))
    universe.addBranchGraph(root)
    return universe.getCanvas().render(depth=depth)


def window_depth(distance, canvas):
    """OpenGL's window depth of a point ``distance`` in front of the eye, for the canvas's camera."""
    cam = compute_camera(canvas.getView(), canvas)
    n, f = cam.znear, cam.zfar
    return (1.0 / n - 1.0 / distance) / (1.0 / n - 1.0 / f)


def test_read_raster_reads_colour_and_float_depth(universe):
    rgb, depth = scene_frame(universe, depth=True)
    canvas = universe.getCanvas()
    image, dc = ImageComponent2D(ImageComponent.FORMAT_RGB, N, N), DepthComponentFloat(N, N)
    canvas.read_raster(Raster(Point3f(), Raster.RASTER_COLOR_DEPTH, 0, 0, N, N, image, dc))
    np.testing.assert_array_equal(np.asarray(image.getImage()), rgb)
    d = dc.getDepthData().reshape(N, N)
    assert d[0, 0] == 1.0  # nothing drawn: the cleared depth
    np.testing.assert_allclose(d[N // 2 + 8, N // 2 - 8], window_depth(EYE + 0.5, canvas), atol=1e-6)
    r, c = corner(0.25, 0.5)
    np.testing.assert_allclose(d[r, c], window_depth(EYE, canvas), atol=1e-6)  # the raster's own depth
    hit = depth > 0
    assert ((d < 1.0) == hit).all()


def test_read_raster_int_and_native_depth_are_the_32_bit_scaled_depth(universe):
    scene_frame(universe)
    canvas = universe.getCanvas()
    f, i, nat = DepthComponentFloat(N, N), DepthComponentInt(N, N), DepthComponentNative(N, N)
    for dc in (f, i, nat):
        canvas.read_raster(Raster(Point3f(), Raster.RASTER_DEPTH, 0, 0, N, N, None, dc))
    floats, ints = f.getDepthData().astype(np.float64), i.getDepthData().astype(np.float64)
    assert ints.max() == 2**32 - 1
    assert np.abs(ints / (2**32 - 1) - floats).max() < 2.0**-23
    np.testing.assert_array_equal(nat._data, i.getDepthData())


def test_read_raster_reads_the_region_at_the_source_offset(universe):
    rgb = scene_frame(universe)
    canvas = universe.getCanvas()
    image, dc = ImageComponent2D(ImageComponent.FORMAT_RGBA, 10, 7), DepthComponentFloat(12, 9)
    dc.setDepthData(np.full(12 * 9, 0.25, np.float32))
    ras = Raster(Point3f(), Raster.RASTER_COLOR_DEPTH, 36, 14, 10, 7, image, dc)
    canvas.read_raster(ras)
    got = np.asarray(image.getImage())
    region = rgb[14:21, 36:46]
    np.testing.assert_array_equal(got[..., :3], region)
    assert (got[..., 3] == 255).all()
    d = dc.getDepthData().reshape(9, 12)
    assert (d[7:, :] == 0.25).all() and (d[:, 10:] == 0.25).all()  # the first rows and columns only
    assert ((d[:7, :10] < 1.0) == region.any(axis=2)).all() and region.any(axis=2).sum() > 10


def test_read_raster_places_the_region_as_java3d_image_data_does(universe):
    rgb = scene_frame(universe)
    canvas = universe.getCanvas()
    tall = ImageComponent2D(ImageComponent.FORMAT_RGB, 8, 12)
    canvas.read_raster(Raster(Point3f(), Raster.RASTER_COLOR, 30, 12, 8, 5, tall, None))
    got = np.asarray(tall.getImage())
    np.testing.assert_array_equal(got[7:], rgb[12:17, 30:38])  # yUp false: the image's bottom rows
    assert (got[:7] == 0).all()
    flipped = ImageComponent2D(ImageComponent.FORMAT_RGB, 8, 12, False, True)
    canvas.read_raster(Raster(Point3f(), Raster.RASTER_COLOR, 30, 12, 8, 5, flipped, None))
    np.testing.assert_array_equal(np.asarray(flipped.getImage())[:5], rgb[12:17, 30:38][::-1])


def test_read_raster_then_draw_it_round_trips(universe):
    rgb = scene_frame(universe)
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, 16, 16)
    universe.getCanvas().read_raster(Raster(Point3f(), Raster.RASTER_COLOR, 24, 8, 16, 16, image, None))
    u = offscreen_universe((N, N))
    try:
        frame = draw(u, Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 16, 16, image, None))
    finally:
        u.cleanup()
    r, c = corner(0, 0)
    np.testing.assert_array_equal(frame[r : r + 16, c : c + 16], rgb[8:24, 24:40])


def test_read_raster_partly_outside_the_canvas_reads_what_is_inside(universe):
    rgb = scene_frame(universe)
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, 8, 8)
    image.set(np.full((8, 8, 3), 9, np.uint8))
    universe.getCanvas().read_raster(Raster(Point3f(), Raster.RASTER_COLOR, 60, -3, 8, 8, image, None))
    got = np.asarray(image.getImage())
    np.testing.assert_array_equal(got[3:, :4], rgb[0:5, 60:64])
    assert (got[:3] == 9).all() and (got[:, 4:] == 9).all()


def test_read_raster_checks_and_limits(universe):
    canvas = universe.getCanvas()
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, 4, 4)
    before = Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 4, 4, image, None)
    canvas.read_raster(before)  # before the first frame: nothing read (Java3D)
    assert image.getImage() is None
    with pytest.raises(IllegalArgumentException, match="smaller than read Raster size"):
        canvas.read_raster(Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 5, 4, image, None))
    with pytest.raises(IllegalArgumentException, match="smaller than read Raster size"):
        canvas.read_raster(
            Raster(Point3f(), Raster.RASTER_DEPTH, 0, 0, 5, 4, None, DepthComponentFloat(4, 4))
        )
    with pytest.raises(IllegalArgumentException, match="no DepthComponent"):
        canvas.read_raster(Raster(Point3f(), Raster.RASTER_DEPTH, 0, 0, 1, 1, None, None))
    grey = ImageComponent2D(ImageComponent.FORMAT_CHANNEL8, 4, 4)
    with pytest.raises(IllegalArgumentException, match="3-component"):
        canvas.read_raster(Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 4, 4, grey, None))
    with pytest.raises(IllegalSharingException):
        canvas.read_raster(
            Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 4, 4, canvas.getOffScreenBuffer(), None)
        )
    live = Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, 4, 4, image, None)
    scene_frame(universe)
    root = BranchGroup()
    root.addChild(Shape3D(live))
    universe.addBranchGraph(root)
    with pytest.raises(IllegalSharingException):
        canvas.read_raster(live)
    other = offscreen_universe((8, 8))
    try:
        other.getCanvas().render()
        with pytest.raises(IllegalStateException, match="another canvas"):
            canvas.read_raster(before)
    finally:
        other.cleanup()
    canvas.render()
    canvas.read_raster(before)
    assert image.getImage() is not None


def test_read_raster_from_post_swap_reads_each_frame(universe):
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, N, N)
    reader = Raster(Point3f(), Raster.RASTER_COLOR, 0, 0, N, N, image, None)
    canvas = universe.getCanvas()
    canvas.post_swap = lambda: canvas.read_raster(reader)  # Java3D's ReadRaster example
    rgb = scene_frame(universe)
    np.testing.assert_array_equal(np.asarray(image.getImage()), rgb)
