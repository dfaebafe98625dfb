"""Texture3D drawn as Java3D draws it: a GL_TEXTURE_3D sampled at (s, t, r) / q (headless EGL).

The canvas-filling quad of ``test_texture_render`` (pixel (row, col) at x = (col + 0.5) / 32 - 1,
y = 1 - (row + 0.5) / 32 on the z = 0 plane, drawn straight on, so every texture coordinate given at the
corners is interpolated affinely in x and y).  Each slice k of the ImageComponent3D is the layer
r in [k / depth, (k + 1) / depth); with NEAREST filtering a pixel's colour is exactly the texel
(floor(s w), floor(t h), floor(r d)) GL selects, which the tests compute by hand (slices stored top row
first: with yUp false the top row is t = 1).
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    ColoringAttributes,
    GeometryArray,
    ImageComponent,
    ImageComponent3D,
    QuadArray,
    Shape3D,
    TexCoordGeneration,
    Texture,
    Texture3D,
    TextureAttributes,
    Vector4f,
)

pytest.importorskip("scenegraph.backend")

from test_texture_render import CORNERS, Live, render  # noqa: E402  (this folder is on sys.path: prepend mode)

pytestmark = pytest.mark.gl

SIZE = 64
SLICE_COLORS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255),
                (128, 128, 128), (255, 255, 255)]
X = (np.arange(SIZE) + 0.5) / 32 - 1  # pixel column -> x
Y = 1 - (np.arange(SIZE) + 0.5) / 32  # pixel row -> y


def volume_texture(slices, y_up=False, mode=Texture.BASE_LEVEL, wrap_r=Texture.WRAP, caps=()):
    """A Texture3D of ``slices`` ((d, h, w, 3) uint8, each slice top row first), NEAREST filtered."""
    slices = np.asarray(slices, np.uint8)
    d, h, w, _ = slices.shape
    t = Texture3D(mode, Texture.RGB, w, h, d)
    ic = ImageComponent3D(ImageComponent.FORMAT_RGB, list(slices), False, y_up)
    for cap in caps:
        ic.setCapability(cap)
    t.setImage(0, ic)
    t.setMinFilter(Texture.BASE_LEVEL_POINT)
    t.setMagFilter(Texture.BASE_LEVEL_POINT)
    t.setBoundaryModeR(wrap_r)
    return t


def solid_slices(colors, n=2):
    return np.array([np.full((n, n, 3), c, np.uint8) for c in colors])


def quad3(str_at):
    """The canvas-filling quad with (s, t, r) at each corner (``str_at(x, y)``) as TEXTURE_COORDINATE_3."""
    q = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_3)
    q.setCoordinates(0, [v for p in CORNERS for v in p])
    q.setTextureCoordinates(0, 0, [v for x, y, _ in CORNERS for v in str_at(x, y)])
    return q


def draw(geometry, texture, mode=None, coloring=None, texgen=None):
    ap = Appearance()
    ap.setTexture(texture)
    if mode is not None:
        ta = TextureAttributes()
        ta.setTextureMode(mode)
        ap.setTextureAttributes(ta)
    if coloring is not None:
        ap.setColoringAttributes(ColoringAttributes(*coloring, ColoringAttributes.SHADE_GOURAUD))
    if texgen is not None:
        ap.setTexCoordGeneration(texgen)
    return render(Shape3D(geometry, ap))


def near_edge(v, n, margin=0.02):
    """Whether the coordinate ``v`` (texels: v * n) is within ``margin`` texels of an edge between texels."""
    k = np.round(v * n)
    return (np.abs(v * n - k) < margin) & (k > 0) & (k < n)


def expected_image(slices, s, t, r, y_up=False, wrap=lambda v: v - np.floor(v)):
    """Per pixel the texel NEAREST selects at (s, t, r) (arrays over the canvas), and the mask of pixels
    not within a margin of a texel edge."""
    slices = np.asarray(slices)
    d, h, w, _ = slices.shape
    s, t, r = (wrap(v) for v in (s, t, r))
    i = np.minimum((s * w).astype(int), w - 1)
    j = np.minimum((t * h).astype(int), h - 1)
    k = np.minimum((r * d).astype(int), d - 1)
    rows = j if y_up else h - 1 - j
    ok = ~(near_edge(s, w) | near_edge(t, h) | near_edge(r, d))
    return slices[k, rows, i].astype(int), ok


def assert_image(image, expected, ok, minimum=3000):
    assert ok.sum() >= minimum, ok.sum()
    bad = np.argwhere(ok & (np.abs(image - expected).max(-1) > 1))
    assert not len(bad), [(tuple(p), image[tuple(p)], expected[tuple(p)]) for p in bad[:5]]


# -- each pixel's r selects its slice ----------------------------------------------------------------------
def test_each_pixel_shows_the_slice_its_r_selects():
    """r = (x + 1) / 2 across the quad: eight solid slices side by side, in order."""
    slices = solid_slices(SLICE_COLORS)
    image = draw(quad3(lambda x, y: (0.25, 0.25, (x + 1) / 2)), volume_texture(slices))
    xs, _ = np.meshgrid(X, Y)
    expected, ok = expected_image(slices, np.full_like(xs, 0.25), np.full_like(xs, 0.25), (xs + 1) / 2)
    assert_image(image, expected, ok, minimum=SIZE * SIZE - SIZE)
    assert [tuple(image[32, 8 * k + 4]) for k in range(8)] == SLICE_COLORS


@pytest.mark.parametrize("y_up", [False, True], ids=["y_down", "y_up"])
def test_s_t_and_r_select_the_texel(y_up):
    """A 4 x 2 x 3 volume of 24 distinct texels; s = (x + 1) / 2, t = (y + 1) / 2, r = (x + y + 2) / 4
    (affine over the quad), so the slices cross it diagonally."""
    slices = np.array([[[(60 * k + 40, 50 * row + 60, 60 * col + 30) for col in range(4)] for row in range(2)]
                       for k in range(3)], np.uint8)
    image = draw(quad3(lambda x, y: ((x + 1) / 2, (y + 1) / 2, (x + y + 2) / 4)), volume_texture(slices, y_up))
    xs, ys = np.meshgrid(X, Y)
    expected, ok = expected_image(slices, (xs + 1) / 2, (ys + 1) / 2, (xs + ys + 2) / 4, y_up)
    assert_image(image, expected, ok)
    assert {tuple(p) for p in image.reshape(-1, 3)} == {tuple(p) for p in expected.reshape(-1, 3)}


def test_r_from_texgen_with_three_coordinates():
    """TexCoordGeneration OBJECT_LINEAR, TEXTURE_COORDINATE_3: s, t and r from the planes (no geometry
    texture coordinates): r = 0.5 y + 0.5."""
    slices = solid_slices(SLICE_COLORS[:4])
    gen = TexCoordGeneration(TexCoordGeneration.OBJECT_LINEAR, TexCoordGeneration.TEXTURE_COORDINATE_3,
                             Vector4f(0.5, 0, 0, 0.5), Vector4f(0, 0.5, 0, 0.5), Vector4f(0, 0.5, 0, 0.5))
    q = QuadArray(4, GeometryArray.COORDINATES)
    q.setCoordinates(0, [v for p in CORNERS for v in p])
    image = draw(q, volume_texture(slices), texgen=gen)
    xs, ys = np.meshgrid(X, Y)
    expected, ok = expected_image(slices, (xs + 1) / 2, (ys + 1) / 2, (ys + 1) / 2)
    assert_image(image, expected, ok)


def test_two_texture_coordinates_leave_r_at_0():
    """TEXTURE_COORDINATE_2 geometry: r is GL's current 0, so slice 0 (WRAP: r = 0 is slice 0's start)."""
    from test_texture_render import quad

    slices = solid_slices(SLICE_COLORS[:4])
    image = draw(quad(), volume_texture(slices))
    assert {tuple(p) for p in image[2:-2, 2:-2].reshape(-1, 3)} == {SLICE_COLORS[0]}


# -- the R boundary mode ------------------------------------------------------------------------------------
@pytest.mark.parametrize("wrap_r", [Texture.WRAP, Texture.CLAMP_TO_EDGE, Texture.CLAMP, Texture.CLAMP_TO_BOUNDARY],
                         ids=["wrap", "clamp_to_edge", "clamp", "clamp_to_boundary"])
def test_boundary_mode_r(wrap_r):
    """r = x + 0.5 runs over [-0.5, 1.5]: WRAP repeats the slices, CLAMP_TO_EDGE (and CLAMP, point
    sampled) repeat the edge slices, CLAMP_TO_BOUNDARY shows the border colour (0, 0, 0, 0): black."""
    slices = solid_slices(SLICE_COLORS[:4])
    texture = volume_texture(slices, wrap_r=wrap_r)
    texture.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    texture.setBoundaryModeT(Texture.CLAMP_TO_EDGE)
    image = draw(quad3(lambda x, y: (0.25, 0.25, x + 0.5)), texture)
    xs, _ = np.meshgrid(X, Y)
    r = xs + 0.5
    if wrap_r == Texture.WRAP:
        expected, ok = expected_image(slices, 0 * r + 0.25, 0 * r + 0.25, r)
    else:
        expected, ok = expected_image(slices, 0 * r + 0.25, 0 * r + 0.25, r, wrap=lambda v: np.clip(v, 0, 1))
        ok &= np.abs(r) > 0.01
        ok &= np.abs(r - 1) > 0.01
        if wrap_r == Texture.CLAMP_TO_BOUNDARY:
            expected[(r < 0) | (r > 1)] = 0
    assert_image(image, expected, ok)


def test_clamp_r_with_linear_filtering_blends_the_boundary_colour():
    """CLAMP (GL_CLAMP, emulated): r clamped to [0, 1], then the linear filter meets the border colour
    (Java3D's boundary colour, set because a mode is CLAMP) half-way at r = 0 and r = 1."""
    slices = solid_slices([(200, 200, 200), (200, 200, 200)], n=1)
    texture = volume_texture(slices, wrap_r=Texture.CLAMP)
    texture.setMinFilter(Texture.BASE_LEVEL_LINEAR)
    texture.setMagFilter(Texture.BASE_LEVEL_LINEAR)
    texture.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    texture.setBoundaryModeT(Texture.CLAMP_TO_EDGE)
    texture.setBoundaryColor(0.0, 0.0, 1.0, 1.0)
    image = draw(quad3(lambda x, y: (0.25, 0.25, x + 0.5)), texture)
    left, middle, right = image[32, 2], image[32, 32], image[32, 61]
    assert np.abs(middle - (200, 200, 200)).max() <= 1
    # beyond r = 1 and below r = 0 the clamped coordinate sits on the edge: half texel, half border
    for edge in (left, right):
        assert np.abs(edge - (100, 100, 227)).max() <= 2, edge


# -- texture attributes, mipmaps, boundary width, updates ---------------------------------------------------
@pytest.mark.parametrize("mode, combine", [
    (TextureAttributes.MODULATE, lambda c, base: c * base),
    (TextureAttributes.REPLACE, lambda c, base: c),
    (TextureAttributes.BLEND, lambda c, base: base * (255 - c)),  # blend colour (0, 0, 0, 0)
], ids=["modulate", "replace", "blend"])
def test_texture_modes_apply_as_for_a_texture2d(mode, combine):
    colors = [(200, 100, 50), (20, 40, 60), (255, 128, 0), (90, 90, 90)]
    slices = solid_slices(colors)
    base = np.array([0.5, 1.0, 0.25])
    image = draw(quad3(lambda x, y: (0.25, 0.25, (x + 1) / 2)), volume_texture(slices), mode=mode, coloring=base)
    for k, color in enumerate(colors):
        want = combine(np.asarray(color, float), base)
        got = image[32, 16 * k + 8]
        assert np.abs(got - want).max() <= 1.01, (k, got, want)


def test_mipmap_levels_and_lod_range():
    """MULTI_LEVEL_MIPMAP, drawn from level 1 only (base = maximum level = 1): level 1's slices."""
    t = Texture3D(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 4, 4, 4)
    for level, n in enumerate((4, 2, 1)):
        colors = SLICE_COLORS[:n] if level == 1 else [(30, 30, 30)] * n
        t.setImage(level, ImageComponent3D(ImageComponent.FORMAT_RGB, list(solid_slices(colors, n))))
    t.setMinFilter(Texture.MULTI_LEVEL_POINT)
    t.setMagFilter(Texture.BASE_LEVEL_POINT)
    t.setMaximumLevel(1)
    t.setBaseLevel(1)
    image = draw(quad3(lambda x, y: (0.25, 0.25, (x + 1) / 2)), t)
    assert tuple(image[32, 10]) == SLICE_COLORS[0] and tuple(image[32, 54]) == SLICE_COLORS[1]


def test_full_mip_chain_magnified_shows_level_0():
    """Every level set (immutable storage where the GL has it); magnified, level 0 is drawn."""
    t = Texture3D(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 2, 2, 4)
    t.setImage(0, ImageComponent3D(ImageComponent.FORMAT_RGB, list(solid_slices(SLICE_COLORS[:4]))))
    t.setImage(1, ImageComponent3D(ImageComponent.FORMAT_RGB, list(solid_slices([(9, 9, 9)] * 2, 1))))
    t.setMinFilter(Texture.MULTI_LEVEL_POINT)
    t.setMagFilter(Texture.BASE_LEVEL_POINT)
    image = draw(quad3(lambda x, y: (0.25, 0.25, (x + 1) / 2)), t)
    assert [tuple(image[32, 16 * k + 8]) for k in range(4)] == SLICE_COLORS[:4]


def test_generated_mipmaps():
    """BASE_LEVEL with a multi-level min filter: GL generates the 3D mipmaps (solid slices stay solid)."""
    t = volume_texture(solid_slices([(80, 160, 240)] * 4, n=4))
    t.setMinFilter(Texture.MULTI_LEVEL_LINEAR)
    image = draw(quad3(lambda x, y: (0.25, 0.25, (x + 1) / 2)), t)
    assert np.abs(image[2:-2, 2:-2] - (80, 160, 240)).max() <= 1


def test_boundary_width_drops_the_boundary_slices_and_texels():
    """Boundary width 1: a 4x4x4 image around a 2x2x2 texture; white boundary texels never show."""
    pixels = np.full((4, 4, 4, 3), 255, np.uint8)
    pixels[1] = (255, 0, 0)
    pixels[2] = (0, 0, 255)
    pixels[:, 0], pixels[:, -1], pixels[:, :, 0], pixels[:, :, -1] = 255, 255, 255, 255
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 2, 1)
    t.setImage(0, ImageComponent3D(ImageComponent.FORMAT_RGB, list(pixels)))
    t.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    t.setBoundaryModeT(Texture.CLAMP_TO_EDGE)
    t.setBoundaryModeR(Texture.CLAMP_TO_EDGE)
    image = draw(quad3(lambda x, y: ((x + 1) / 2, (y + 1) / 2, (x + 1) / 2)), t)
    assert tuple(image[32, 10]) == (255, 0, 0) and tuple(image[32, 54]) == (0, 0, 255)
    assert (255, 255, 255) not in {tuple(p) for p in image.reshape(-1, 3)}


def test_an_incomplete_volume_is_not_drawn():
    ic = ImageComponent3D(ImageComponent.FORMAT_RGB, 2, 2, 2)
    ic.set(0, np.zeros((2, 2, 3), np.uint8))
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 2)
    t.setImage(0, ic)
    image = draw(quad3(lambda x, y: (0.25, 0.25, 0.25)), t)
    assert tuple(image[32, 32]) == (255, 255, 255)  # untextured: the default white


def test_a_live_texture_image_change_is_drawn():
    """A live Texture3D given a new ImageComponent3D (ALLOW_IMAGE_WRITE) is uploaded again."""
    texture = volume_texture(solid_slices(SLICE_COLORS[:2]))
    texture.setCapability(Texture.ALLOW_IMAGE_WRITE)
    ap = Appearance()
    ap.setTexture(texture)
    live = Live(Shape3D(quad3(lambda x, y: (0.25, 0.25, (x + 1) / 2)), ap))
    assert tuple(live.frame()[32, 10]) == SLICE_COLORS[0]
    texture.setImage(0, ImageComponent3D(ImageComponent.FORMAT_RGB, list(solid_slices([(7, 8, 9)] * 2))))
    assert tuple(live.frame()[32, 10]) == (7, 8, 9)
