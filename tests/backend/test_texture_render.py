"""Textures drawn as Java3D draws them (headless EGL, unit 0 of Java3D's fixed-function pipeline).

Most scenes are one quad filling the canvas: under the nominal view a 64x64
canvas spans x, y in [-1, 1] at z = 0, so the quad ``[-1, 1]^2`` with texture
coordinates (0, 0) at its bottom-left and (1, 1) at its top-right puts pixel
(row r, column c) at s = (c + 0.5) / 64, t = 1 - (r + 0.5) / 64.  Texture
images are given top row first (like a PNG); with ImageComponent's default
``yUp = false`` that row is the top of the texture (t = 1), so a picture
appears upright.

Where a value is a product or a blend of 8-bit values, the expected colour is
computed in floating point and allowed one level of rounding (the
rasteriser's); filtering checks allow two (llvmpipe's 8-bit filter weights).
Where the filter weights are exact (a half or a quarter, at a clamped edge)
that holds on any conformant OpenGL; where they are arbitrary
(``test_linear_magnification_interpolates_bilinearly``) it holds on Mesa
llvmpipe, whose sub-texel precision it was fitted to, so that test carries
``@pytest.mark.gl(renderer="llvmpipe")``: the plugin checks the GL renderer
string and skips it, with the reason, elsewhere.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from scenegraph import (
    AmbientLight,
    Appearance,
    BoundingSphere,
    BranchGroup,
    Color3f,
    ColoringAttributes,
    DirectionalLight,
    GeometryArray,
    ImageComponent,
    ImageComponent2D,
    Material,
    Point3d,
    Primitive,
    QuadArray,
    Shape3D,
    SimpleUniverse,
    Sphere,
    TexCoordGeneration,
    Texture,
    Texture2D,
    TextureAttributes,
    TextureLoader,
    TextureUnitState,
    Transform3D,
    TransformGroup,
    TransparencyAttributes,
    Vector3d,
    Vector3f,
    Vector4f,
    snapshot,
)
from scenegraph.render.extract import SceneExtractor, resolve_appearance

backend = pytest.importorskip("scenegraph.backend")

from scenegraph.backend.offscreen import get_offscreen_renderer  # noqa: E402
from scenegraph.testing.snapshot import offscreen_canvas  # noqa: E402

SIZE = 64
DATA = Path(__file__).resolve().parents[1] / "data" / "java3d"
EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

R, G, B, W, K = (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255), (0, 0, 0)
QUADRANTS = [[R, G], [B, W]]  # top row first: red, green on top; blue, white below
CORNERS = ((-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0))
UNIT_ST = ((0, 0), (1, 0), (1, 1), (0, 1))
POINT, LINEAR = Texture.BASE_LEVEL_POINT, Texture.BASE_LEVEL_LINEAR


# -- helpers -------------------------------------------------------------------------------------------------
def make_texture(pixels, fmt=None, filt=POINT, wrap=Texture.WRAP, caps=()):
    """A BASE_LEVEL Texture2D of ``pixels`` ((H, W, 3|4) uint8, top row first)."""
    arr = np.asarray(pixels, np.uint8)
    h, w, c = arr.shape
    if fmt is None:
        fmt = Texture.RGBA if c == 4 else Texture.RGB
    ic_fmt = ImageComponent.FORMAT_RGBA if c == 4 else ImageComponent.FORMAT_RGB
    tex = Texture2D(Texture.BASE_LEVEL, fmt, w, h)
    tex.setImage(0, ImageComponent2D(ic_fmt, arr))
    tex.setMinFilter(filt)
    tex.setMagFilter(filt)
    tex.setBoundaryModeS(wrap)
    tex.setBoundaryModeT(wrap)
    for cap in caps:
        tex.setCapability(cap)
    return tex


def quad(st=UNIT_ST, corners=CORNERS, colors=None, normals=False, strq=None, sets=None, tmap=None):
    """The canvas-filling quad, with texture coordinates ``st`` (or 4-component ``strq``) unless None."""
    fmt = GeometryArray.COORDINATES
    if colors is not None:
        fmt |= GeometryArray.COLOR_3
    if normals:
        fmt |= GeometryArray.NORMALS
    if strq is not None:
        fmt |= GeometryArray.TEXTURE_COORDINATE_4
    elif st is not None or sets is not None:
        fmt |= GeometryArray.TEXTURE_COORDINATE_2
    if sets is not None:
        q = QuadArray(4, fmt, len(sets), tmap)
        for i, coords in enumerate(sets):
            q.setTextureCoordinates(i, 0, [v for p in coords for v in p])
    else:
        q = QuadArray(4, fmt)
        if strq is not None:
            q.setTextureCoordinates(0, 0, [v for p in strq for v in p])
        elif st is not None:
            q.setTextureCoordinates(0, 0, [v for p in st for v in p])
    q.setCoordinates(0, [v for p in corners for v in p])
    if colors is not None:
        q.setColors(0, [c for col in colors for c in col])
    if normals:
        q.setNormals(0, [0, 0, 1] * 4)
    return q


def appearance(texture, mode=None, coloring=None, texgen=None, material=None, transparency=None):
    ap = Appearance()
    ap.setTexture(texture)
    if mode is not None:
        ap.setTextureAttributes(mode if isinstance(mode, TextureAttributes) else attributes(mode))
    if coloring is not None:
        ap.setColoringAttributes(ColoringAttributes(*coloring, ColoringAttributes.SHADE_GOURAUD))
    if texgen is not None:
        ap.setTexCoordGeneration(texgen)
    if material is not None:
        ap.setMaterial(material)
    if transparency is not None:
        ap.setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, transparency))
    return ap


def attributes(mode, blend=(0, 0, 0, 0), transform=None):
    ta = TextureAttributes()
    ta.setTextureMode(mode)
    ta.setTextureBlendColor(*blend)
    if transform is not None:
        ta.setTextureTransform(transform)
    return ta


def render(*nodes, size=SIZE) -> np.ndarray:
    root = BranchGroup()
    for node in nodes:
        root.addChild(node)
    return np.asarray(snapshot(root, size=(size, size))).astype(int)


def lights(direction=(0.0, 0.0, -1.0), ambient=None) -> list:
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(*direction))
    light.setInfluencingBounds(bounds)
    out = [light]
    if ambient is not None:
        amb = AmbientLight(Color3f(*ambient))
        amb.setInfluencingBounds(bounds)
        out.append(amb)
    return out


def quadrant(image, row, col, half=SIZE // 2) -> np.ndarray:
    """The pixels of quadrant (row, col) in 0/1, less a 2-px margin."""
    return image[row * half + 2 : (row + 1) * half - 2, col * half + 2 : (col + 1) * half - 2].reshape(-1, 3)


def close(actual, expected, tol=1) -> bool:
    return bool(np.abs(np.asarray(actual, float) - np.asarray(expected, float)).max() <= tol)


def uploads() -> int:
    return get_offscreen_renderer().stats["texture_uploads"]


class Live:
    """A live universe with one off-screen canvas: ``frame()`` renders the scene as it now stands."""

    def __init__(self, *nodes, size=SIZE):
        self.canvas = offscreen_canvas((size, size))
        self.universe = SimpleUniverse(self.canvas)
        self.universe.getViewingPlatform().setNominalViewingTransform()
        root = BranchGroup()
        for node in nodes:
            root.addChild(node)
        self.universe.addBranchGraph(root)

    def frame(self) -> np.ndarray:
        self.canvas.renderOffScreenBuffer()
        self.canvas.waitForOffScreenRendering()
        return np.asarray(self.canvas.getOffScreenBuffer().getImage()).astype(int)

    def close(self):
        self.universe.cleanup()


@pytest.fixture
def live():
    made = []

    def make(*nodes):
        made.append(Live(*nodes))
        return made[-1]

    yield make
    for scene in made:
        scene.close()


# -- REPLACE and orientation ---------------------------------------------------------------------------------
@pytest.mark.gl
def test_replace_shows_the_texels_upright():
    image = render(Shape3D(quad(), appearance(make_texture(QUADRANTS), TextureAttributes.REPLACE)))
    for (row, col), colour in {(0, 0): R, (0, 1): G, (1, 0): B, (1, 1): W}.items():
        assert (quadrant(image, row, col) == colour).all(), (row, col)


@pytest.mark.gl
def test_png_top_left_lands_at_the_quad_top_left(tmp_path):
    """TextureLoader(png): the PNG's first row is the top of the texture (t = 1), as in Java3D."""
    from PIL import Image

    picture = np.zeros((4, 4, 3), np.uint8)
    picture[:2, :2] = R  # top-left 2x2 block red, the rest black
    path = tmp_path / "corner.png"
    Image.fromarray(picture).save(path)
    tex = TextureLoader(str(path), None).getTexture()
    tex.setMagFilter(POINT)
    image = render(Shape3D(quad(), appearance(tex, TextureAttributes.REPLACE)))
    assert (quadrant(image, 0, 0) == R).all()
    assert (quadrant(image, 1, 1) == K).all() and (quadrant(image, 0, 1) == K).all()


@pytest.mark.gl
def test_checker_png_top_left_square_is_red():
    tex = TextureLoader(str(DATA / "checker.png"), None).getTexture()  # 8x8 squares, top-left red
    image = render(Shape3D(quad(), appearance(tex)), size=256)
    assert tuple(image[4, 4]) == R and tuple(image[4, 36]) == W and tuple(image[36, 4]) == W
    assert tuple(image[251, 251]) == R  # 8 squares: the bottom-right one is red too


@pytest.mark.gl
def test_no_texture_attributes_means_replace():
    """Java3D's JoglPipeline.resetTextureAttributes: a texture without TextureAttributes replaces the object colour."""
    image = render(Shape3D(quad(), appearance(make_texture(QUADRANTS), coloring=(0.0, 0.0, 0.0))))
    assert (quadrant(image, 0, 0) == R).all() and (quadrant(image, 1, 1) == W).all()


@pytest.mark.gl
def test_disabled_texture_draws_untextured():
    tex = make_texture(QUADRANTS)
    tex.setEnable(False)
    image = render(Shape3D(quad(), appearance(tex, coloring=(0.0, 1.0, 1.0))))
    assert (image[2:-2, 2:-2].reshape(-1, 3) == (0, 255, 255)).all()


@pytest.mark.gl
def test_incomplete_texture_draws_untextured():
    tex = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2)  # no image: Java3D disables it
    image = render(Shape3D(quad(), appearance(tex, coloring=(1.0, 1.0, 0.0))))
    assert (image[2:-2, 2:-2].reshape(-1, 3) == (255, 255, 0)).all()


@pytest.mark.gl
def test_geometry_without_texture_coordinates_samples_s_t_zero():
    """GL's current texture coordinate (0, 0, 0, 1): every fragment shows texel (0, 0), the bottom-left."""
    image = render(Shape3D(quad(st=None), appearance(make_texture(QUADRANTS), TextureAttributes.REPLACE)))
    assert (image[2:-2, 2:-2].reshape(-1, 3) == B).all()


# -- MODULATE, DECAL, BLEND ----------------------------------------------------------------------------------
@pytest.mark.gl
def test_modulate_multiplies_the_coloring_attributes_colour():
    tex = make_texture([[(255, 128, 0), (100, 200, 50)]])
    image = render(Shape3D(quad(), appearance(tex, TextureAttributes.MODULATE, coloring=(0.5, 1.0, 0.2))))
    left, right = image[32, 10], image[32, 54]
    assert close(left, (127.5, 128, 0)) and close(right, (50, 200, 10.0))


@pytest.mark.gl
def test_modulate_multiplies_vertex_colours():
    tex = make_texture([[(200, 200, 200)]])
    colors = [(1, 0, 0), (1, 0, 0), (0, 0, 1), (0, 0, 1)]  # red bottom, blue top
    image = render(Shape3D(quad(colors=colors), appearance(tex, TextureAttributes.MODULATE)))
    assert close(image[62, 32], (200 * (1 - 1.5 / 64), 0, 200 * 1.5 / 64), tol=2)
    assert close(image[1, 32], (200 * 1.5 / 64, 0, 200 * (1 - 1.5 / 64)), tol=2)


@pytest.mark.gl
def test_modulate_multiplies_the_lit_colour():
    """Lit + MODULATE: the lit primary colour times the texel (white texture = the untextured frame)."""
    material = Material(Color3f(0, 0, 0), Color3f(0, 0, 0), Color3f(0.5, 0.5, 0.5), Color3f(0, 0, 0), 1.0)
    lit_plain = Appearance()
    lit_plain.setMaterial(material)
    plain = render(Shape3D(quad(normals=True), lit_plain), *lights())
    assert close(plain[32, 32], (127.5, 127.5, 127.5))
    white = make_texture([[W]])
    textured = render(Shape3D(quad(normals=True), appearance(white, TextureAttributes.MODULATE,
                                                             material=material)), *lights())
    assert (textured == plain).all()
    tex = make_texture([[(255, 128, 0)]])
    image = render(Shape3D(quad(normals=True), appearance(tex, TextureAttributes.MODULATE,
                                                          material=material)), *lights())
    assert close(image[32, 32], (127.5, 64, 0))


@pytest.mark.gl
def test_replace_replaces_the_lit_colour_and_specular_is_added_after_texturing():
    """Java3D's separate specular colour: C = texenv(primary) + specular (Java3D's RenderingAttributes / JoglPipeline)."""
    material = Material(Color3f(0, 0, 0), Color3f(0, 0, 0), Color3f(1, 1, 1), Color3f(0.25, 0.25, 0.25), 64.0)
    tex = make_texture([[(100, 0, 0)]])
    replaced = render(Shape3D(quad(normals=True), appearance(tex, TextureAttributes.REPLACE,
                                                             material=material)), *lights())
    assert close(replaced[32, 32], (100 + 63.75, 63.75, 63.75))
    black = make_texture([[K]])
    modulated = render(Shape3D(quad(normals=True), appearance(black, TextureAttributes.MODULATE,
                                                              material=material)), *lights())
    assert close(modulated[32, 32], (63.75, 63.75, 63.75))  # only the highlight survives a black texture


@pytest.mark.gl
def test_decal_blends_an_rgba_texture_over_the_object_colour():
    tex = make_texture([[(200, 100, 0, 128)]])
    image = render(Shape3D(quad(), appearance(tex, TextureAttributes.DECAL, coloring=(0.0, 0.0, 1.0))))
    a = 128 / 255
    assert close(image[32, 32], (200 * a, 100 * a, 255 * (1 - a)))


@pytest.mark.gl
def test_decal_with_an_rgb_texture_is_the_texture():
    tex = make_texture([[(10, 20, 30)]])
    image = render(Shape3D(quad(), appearance(tex, TextureAttributes.DECAL, coloring=(1.0, 1.0, 1.0))))
    assert tuple(image[32, 32]) == (10, 20, 30)


@pytest.mark.gl
def test_blend_mixes_object_and_blend_colour_by_the_texel():
    """BLEND on an RGBA texture: C = Cf (1 - Ct) + Cc Ct per channel, A = Af At."""
    tex = make_texture([[(255, 0, 128, 128)]])
    blend = attributes(TextureAttributes.BLEND, blend=(1.0, 0.5, 0.0, 1.0))
    image = render(Shape3D(quad(), appearance(tex, blend, coloring=(0.2, 0.6, 1.0))))
    ct = np.array([255, 0, 128]) / 255
    expected = (np.array([0.2, 0.6, 1.0]) * (1 - ct) + np.array([1.0, 0.5, 0.0]) * ct) * 255
    assert close(image[32, 32], expected)
    # blended over the black background the frame shows C x A, A = Af x At = 1 x 128/255
    image = render(Shape3D(quad(), appearance(tex, blend, coloring=(0.2, 0.6, 1.0), transparency=0.0)))
    assert close(image[32, 32], expected * 128 / 255)


@pytest.mark.gl
def test_decal_keeps_the_object_alpha():
    tex = make_texture([[(200, 100, 0, 128)]])
    ap = appearance(tex, TextureAttributes.DECAL, coloring=(0.0, 0.0, 1.0), transparency=0.5)
    a = 128 / 255
    assert close(render(Shape3D(quad(), ap))[32, 32], np.array((200 * a, 100 * a, 255 * (1 - a))) * 0.5)


@pytest.mark.gl
def test_modulate_alpha_is_object_alpha_times_texel_alpha():
    """Seen through blending over the black background: the frame is colour x (Af x At)."""
    tex = make_texture([[(255, 255, 255, 128)]])
    image = render(Shape3D(quad(), appearance(tex, TextureAttributes.MODULATE, coloring=(1, 1, 1),
                                              transparency=0.5)))
    assert close(image[32, 32], (255 * 0.5 * 128 / 255,) * 3)
    rgb = make_texture([[(255, 255, 255)]])  # an RGB texture leaves the alpha alone under REPLACE
    image = render(Shape3D(quad(), appearance(rgb, TextureAttributes.REPLACE, transparency=0.5)))
    assert close(image[32, 32], (127.5,) * 3)


@pytest.mark.gl
def test_luminance_alpha_and_intensity_formats():
    pixels = [[(200, 10, 10, 128)]]
    lum_tex = make_texture(pixels, Texture.LUMINANCE)
    lum = render(Shape3D(quad(), appearance(lum_tex, TextureAttributes.REPLACE)))
    assert tuple(lum[32, 32]) == (200, 200, 200)
    # ALPHA under REPLACE keeps the object colour (and takes the texel's alpha: half over black)
    alpha = render(Shape3D(quad(), appearance(make_texture(pixels, Texture.ALPHA), TextureAttributes.REPLACE,
                                              coloring=(0.0, 1.0, 0.0), transparency=0.0)))
    assert close(alpha[32, 32], (0, 255 * 128 / 255, 0))
    intensity = render(Shape3D(quad(), appearance(make_texture(pixels, Texture.INTENSITY),
                                                  TextureAttributes.MODULATE, coloring=(1.0, 0.5, 0.0))))
    assert close(intensity[32, 32], (200, 100, 0))


@pytest.mark.gl
def test_combine_modulate_equals_modulate():
    tex = make_texture([[(255, 128, 0), (100, 200, 50)]])
    ta = TextureAttributes()
    ta.setTextureMode(TextureAttributes.COMBINE)  # defaults: MODULATE of TEXTURE_COLOR and PREVIOUS
    combined = render(Shape3D(quad(), appearance(tex, ta, coloring=(0.5, 1.0, 0.2))))
    modulated = render(Shape3D(quad(), appearance(tex, TextureAttributes.MODULATE, coloring=(0.5, 1.0, 0.2))))
    assert np.abs(combined - modulated).max() <= 1
    ta = TextureAttributes()
    ta.setTextureMode(TextureAttributes.COMBINE)
    ta.setCombineRgbMode(TextureAttributes.COMBINE_ADD)
    added = render(Shape3D(quad(), appearance(tex, ta, coloring=(0.5, 0.0, 0.2))))
    assert close(added[32, 10], (255, 128, 51)) and close(added[32, 54], (227.5, 200, 101))


# -- boundary modes ------------------------------------------------------------------------------------------
BEYOND = ((-0.5, -0.5), (1.5, -0.5), (1.5, 1.5), (-0.5, 1.5))  # s, t from -0.5 to 1.5: 16 px per texel


def _columns(image, row=8):
    return [tuple(image[row, c]) for c in (8, 24, 40, 56)]


@pytest.mark.gl
def test_wrap_repeats_beyond_the_unit_square():
    image = render(Shape3D(quad(BEYOND), appearance(make_texture(QUADRANTS, wrap=Texture.WRAP))))
    assert _columns(image, row=8) == [W, B, W, B]  # t in (1, 1.5): wraps to the bottom row
    assert _columns(image, row=24) == [G, R, G, R]


@pytest.mark.gl
def test_clamp_to_edge_stretches_the_edge_texels():
    image = render(Shape3D(quad(BEYOND), appearance(make_texture(QUADRANTS, wrap=Texture.CLAMP_TO_EDGE))))
    assert _columns(image, row=8) == [R, R, G, G]
    assert _columns(image, row=56) == [B, B, W, W]


@pytest.mark.gl
def test_clamp_point_sampled_uses_the_edge_texel():
    image = render(Shape3D(quad(BEYOND), appearance(make_texture(QUADRANTS, wrap=Texture.CLAMP))))
    assert _columns(image, row=8) == [R, R, G, G]


@pytest.mark.gl
def test_clamp_linear_blends_the_edge_with_the_boundary_colour():
    """GL_CLAMP: coordinates clamped to [0, 1], so the linear filter takes half its weight from the border."""
    tex = make_texture([[R, R], [R, R]], filt=LINEAR, wrap=Texture.CLAMP)
    tex.setBoundaryColor(0.0, 0.0, 1.0, 1.0)
    image = render(Shape3D(quad(BEYOND), appearance(tex)))
    assert tuple(image[32, 32]) == R
    assert close(image[32, 4], (127.5, 0, 127.5), tol=2)  # s < 0: half border, half edge texel
    assert close(image[4, 4], (63.75, 0, 191.25), tol=2)  # corner: a quarter texel


@pytest.mark.gl
def test_clamp_to_boundary_uses_the_boundary_colour_only_with_a_clamp_axis():
    """Java3D's updateTextureBoundary sets GL's border colour only when a mode is CLAMP.

    Otherwise the border keeps GL's default, (0, 0, 0, 0): black for an RGB texture.
    """
    tex = make_texture(QUADRANTS, wrap=Texture.CLAMP_TO_BOUNDARY)
    tex.setBoundaryColor(1.0, 1.0, 0.0, 1.0)
    image = render(Shape3D(quad(BEYOND), appearance(tex)))
    assert tuple(image[24, 8]) == K and tuple(image[24, 24]) == R
    tex = make_texture(QUADRANTS, wrap=Texture.CLAMP_TO_BOUNDARY)
    tex.setBoundaryModeT(Texture.CLAMP)
    tex.setBoundaryColor(1.0, 1.0, 0.0, 1.0)
    image = render(Shape3D(quad(BEYOND), appearance(tex)))
    assert tuple(image[24, 8]) == (255, 255, 0) and tuple(image[24, 24]) == R
    assert tuple(image[8, 24]) == R  # t beyond 1 under CLAMP, point-sampled: the edge texel


# -- filters and mipmaps -------------------------------------------------------------------------------------
@pytest.mark.gl
def test_point_magnification_keeps_texels_square():
    tex = make_texture(QUADRANTS, filt=POINT, wrap=Texture.CLAMP_TO_EDGE)
    image = render(Shape3D(quad(), appearance(tex)))
    for (row, col), colour in {(0, 0): R, (0, 1): G, (1, 0): B, (1, 1): W}.items():
        assert (quadrant(image, row, col) == colour).all()
    assert tuple(image[31, 31]) == R and tuple(image[32, 32]) == W


@pytest.mark.gl(renderer="llvmpipe")  # filtered texels within 2 levels: llvmpipe's 8-bit filter weights
def test_linear_magnification_interpolates_bilinearly():
    tex = make_texture(QUADRANTS, filt=LINEAR, wrap=Texture.CLAMP_TO_EDGE)
    image = render(Shape3D(quad(), appearance(tex)))
    texels = np.array(QUADRANTS, float)[::-1]  # bottom row first, as GL stores it
    for row, col in ((0, 0), (20, 20), (31, 32), (40, 10), (63, 63), (10, 50)):
        s, t = (col + 0.5) / SIZE, 1 - (row + 0.5) / SIZE
        u, v = min(max(s * 2 - 0.5, 0), 1), min(max(t * 2 - 0.5, 0), 1)
        expected = ((1 - u) * (1 - v) * texels[0, 0] + u * (1 - v) * texels[0, 1]
                    + (1 - u) * v * texels[1, 0] + u * v * texels[1, 1])
        assert close(image[row, col], expected, tol=2), (row, col, image[row, col], expected)
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 100


def _mipmapped(min_filter):
    colours = [R, G, B, (255, 255, 0), W]  # 16x16, 8x8, 4x4, 2x2, 1x1
    tex = Texture2D(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 16, 16)
    for level, colour in enumerate(colours):
        n = 16 >> level
        tex.setImage(level, ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((n, n, 3), colour, np.uint8)))
    tex.setMinFilter(min_filter)
    tex.setMagFilter(LINEAR)
    return tex


SMALL = ((0, 0, 0), (0.125, 0, 0), (0.125, 0.125, 0), (0, 0.125, 0))  # a 4x4-pixel quad: 16 texels on 4 px


@pytest.mark.gl
def test_multi_level_point_picks_the_mipmap_level_given():
    image = render(Shape3D(quad(corners=SMALL), appearance(_mipmapped(Texture.MULTI_LEVEL_POINT))))
    assert (image[28:32, 32:36].reshape(-1, 3) == B).all()  # lambda = log2(16 / 4) = 2: level 2


@pytest.mark.gl
def test_multi_level_linear_uses_the_levels():
    image = render(Shape3D(quad(corners=SMALL), appearance(_mipmapped(Texture.MULTI_LEVEL_LINEAR))))
    patch = image[28:32, 32:36].reshape(-1, 3)
    assert (patch[:, 2] >= 200).all() and (patch[:, 0] <= 60).all()


@pytest.mark.gl
def test_base_level_filter_ignores_the_mipmaps():
    image = render(Shape3D(quad(corners=SMALL), appearance(_mipmapped(POINT))))
    assert (image[28:32, 32:36].reshape(-1, 3) == R).all()


@pytest.mark.gl
def test_base_level_texture_with_a_mipmap_filter_gets_generated_mipmaps():
    """Java3D asks GL to generate the mipmaps (GL_GENERATE_MIPMAP) for BASE_LEVEL + a multi-level filter."""
    checker = np.zeros((16, 16, 3), np.uint8)
    checker[(np.arange(16)[:, None] + np.arange(16)) % 2 == 0] = R
    checker[(np.arange(16)[:, None] + np.arange(16)) % 2 == 1] = B
    tex = make_texture(checker, filt=POINT)
    tex.setMinFilter(Texture.MULTI_LEVEL_LINEAR)
    patch = render(Shape3D(quad(corners=SMALL), appearance(tex)))[28:32, 32:36].reshape(-1, 3)
    assert close(patch, np.tile((127.5, 0, 127.5), (16, 1)), tol=3)
    point = render(Shape3D(quad(corners=SMALL), appearance(make_texture(checker, filt=POINT))))
    assert set(map(tuple, point[28:32, 32:36].reshape(-1, 3))) <= {R, B}


@pytest.mark.gl
def test_anisotropic_texture_draws_like_an_isotropic_one():
    tex = make_texture(QUADRANTS)
    tex.setAnisotropicFilterMode(Texture.ANISOTROPIC_SINGLE_VALUE)
    tex.setAnisotropicFilterDegree(4.0)
    tex.setMinFilter(Texture.MULTI_LEVEL_LINEAR)
    image = render(Shape3D(quad(), appearance(tex)))
    assert (quadrant(image, 0, 0) == R).all() and (quadrant(image, 1, 1) == W).all()


@pytest.mark.gl
def test_boundary_texels_are_dropped():
    tex = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 1)  # boundary width 1: 4x4 images
    pixels = np.full((4, 4, 3), 90, np.uint8)
    pixels[1:3, 1:3] = QUADRANTS
    tex.setImage(0, ImageComponent2D(ImageComponent.FORMAT_RGB, pixels))
    image = render(Shape3D(quad(), appearance(tex)))
    for (row, col), colour in {(0, 0): R, (0, 1): G, (1, 0): B, (1, 1): W}.items():
        assert (quadrant(image, row, col) == colour).all()


# -- texture transform, coordinates --------------------------------------------------------------------------
@pytest.mark.gl
def test_texture_transform_scale_repeats_the_texture():
    scale = Transform3D()
    scale.setScale(2.0)
    ap = appearance(make_texture(QUADRANTS), attributes(TextureAttributes.REPLACE, transform=scale))
    image = render(Shape3D(quad(), ap))
    assert _columns(image, row=8) == [R, G, R, G]  # (s, t) doubled: each texel is 16 px, twice over
    assert _columns(image, row=24) == [B, W, B, W]
    assert _columns(image, row=40) == [R, G, R, G]


@pytest.mark.gl
def test_texture_transform_translation_shifts_the_texture():
    shift = Transform3D()
    shift.setTranslation(Vector3d(0.5, 0.0, 0.0))
    image = render(Shape3D(quad(), appearance(make_texture(QUADRANTS), attributes(TextureAttributes.REPLACE,
                                                                                  transform=shift))))
    assert (quadrant(image, 0, 0) == G).all() and (quadrant(image, 0, 1) == R).all()


@pytest.mark.gl
def test_four_component_coordinates_are_divided_by_q():
    strq = [(2 * s, 2 * t, 0.0, 2.0) for s, t in UNIT_ST]  # (2s, 2t) / 2: the plain mapping
    image = render(Shape3D(quad(strq=strq), appearance(make_texture(QUADRANTS))))
    for (row, col), colour in {(0, 0): R, (0, 1): G, (1, 0): B, (1, 1): W}.items():
        assert (quadrant(image, row, col) == colour).all()


@pytest.mark.gl
def test_tex_coord_set_map_picks_the_set_for_unit_0():
    flipped = [(1 - s, t) for s, t in UNIT_ST]
    geometry = quad(st=None, sets=[UNIT_ST, flipped], tmap=[1])
    image = render(Shape3D(geometry, appearance(make_texture(QUADRANTS))))
    assert (quadrant(image, 0, 0) == G).all() and (quadrant(image, 0, 1) == R).all()


@pytest.mark.gl
def test_texture_unit_state_zero_is_drawn():
    ap = Appearance()
    unit = TextureUnitState(make_texture(QUADRANTS), attributes(TextureAttributes.REPLACE), None)
    ap.setTextureUnitState([unit])
    image = render(Shape3D(quad(), ap))
    assert (quadrant(image, 0, 0) == R).all() and (quadrant(image, 1, 1) == W).all()
    ap = Appearance()
    ap.setColoringAttributes(ColoringAttributes(0.0, 1.0, 0.0, ColoringAttributes.SHADE_GOURAUD))
    ap.setTextureUnitState([None, TextureUnitState(make_texture(QUADRANTS), None, None)])
    image = render(Shape3D(quad(), ap))
    # unit 0 empty, unit 1 REPLACE with no coordinate set (texCoordSetMap {0} has no entry 1): GL's
    # current (0, 0) samples the bottom-left texel everywhere (test_multitexture.py has the rest)
    assert (image[2:-2, 2:-2].reshape(-1, 3) == B).all()


# -- texture coordinate generation ---------------------------------------------------------------------------
def _planes(mode, s=(0.5, 0.0, 0.0, 0.5), t=(0.0, 0.5, 0.0, 0.5)):
    return TexCoordGeneration(mode, TexCoordGeneration.TEXTURE_COORDINATE_2, Vector4f(*s), Vector4f(*t))


@pytest.mark.gl
def test_object_linear_planes_map_the_quad_onto_the_texture():
    """s = 0.5 x + 0.5, t = 0.5 y + 0.5: the same picture as explicit (0..1) coordinates."""
    image = render(Shape3D(quad(st=None), appearance(make_texture(QUADRANTS),
                                                     texgen=_planes(TexCoordGeneration.OBJECT_LINEAR))))
    for (row, col), colour in {(0, 0): R, (0, 1): G, (1, 0): B, (1, 1): W}.items():
        assert (quadrant(image, row, col) == colour).all()


@pytest.mark.gl
def test_object_linear_default_planes_are_s_x_t_y():
    image = render(Shape3D(quad(st=None), appearance(make_texture(QUADRANTS), texgen=TexCoordGeneration())))
    assert _columns(image, row=8) == [R, G, R, G]  # s = x in [-1, 1]: the texture twice across


def _moved(node, x):
    t = Transform3D()
    t.setTranslation(Vector3d(x, 0.0, 0.0))
    tg = TransformGroup(t)
    tg.addChild(node)
    return tg


@pytest.mark.gl
def test_object_linear_moves_with_the_object_eye_linear_stays_in_the_world():
    """Java3D loads EYE_LINEAR planes under the vworld-to-eye matrix: s = plane . virtual-world position."""
    def moved_quad(mode):
        ap = appearance(make_texture(QUADRANTS), texgen=_planes(mode))
        return render(_moved(Shape3D(quad(st=None), ap), 0.5))

    obj, eye = moved_quad(TexCoordGeneration.OBJECT_LINEAR), moved_quad(TexCoordGeneration.EYE_LINEAR)
    assert tuple(obj[8, 40]) == R and tuple(eye[8, 40]) == G  # world x = 0.27: object x = -0.23
    assert tuple(obj[8, 8]) == K and tuple(eye[8, 8]) == K  # the moved quad starts at x = -0.5


def _sphere(ap):
    return Sphere(0.5, Primitive.GENERATE_NORMALS, 32, ap)


@pytest.mark.gl
def test_sphere_map_centre_looks_at_the_middle_texel():
    """At the sphere's centre n = (0, 0, 1), u = (0, 0, -1): r = (0, 0, 1), m = 4, (s, t) = (0.5, 0.5)."""
    pixels = [[R, R, R], [R, G, R], [R, R, R]]
    gen = TexCoordGeneration(TexCoordGeneration.SPHERE_MAP, TexCoordGeneration.TEXTURE_COORDINATE_2)
    image = render(_sphere(appearance(make_texture(pixels), TextureAttributes.REPLACE, texgen=gen)))
    assert tuple(image[32, 32]) == G and tuple(image[31, 31]) == G
    assert tuple(image[32, 46]) == R  # towards the rim the reflection leaves the middle texel
    assert tuple(image[2, 2]) == K


@pytest.mark.parametrize(
    "fmt", [TexCoordGeneration.TEXTURE_COORDINATE_3, TexCoordGeneration.TEXTURE_COORDINATE_4]
)
@pytest.mark.parametrize("mode", [TexCoordGeneration.SPHERE_MAP, TexCoordGeneration.NORMAL_MAP,
                                  TexCoordGeneration.REFLECTION_MAP, TexCoordGeneration.EYE_LINEAR])
@pytest.mark.gl
def test_generation_modes_and_formats_draw(mode, fmt):
    gen = TexCoordGeneration(mode, fmt)
    image = render(_sphere(appearance(make_texture(QUADRANTS), texgen=gen)))
    assert image[32, 32].sum() > 0 and tuple(image[2, 2]) == K


@pytest.mark.gl
@pytest.mark.parametrize("mode", [TexCoordGeneration.NORMAL_MAP, TexCoordGeneration.REFLECTION_MAP])
def test_normal_and_reflection_maps_follow_the_normal(mode):
    """s = n.x (NORMAL_MAP) or r.x (REFLECTION_MAP): red where it is below 0.5, green above."""
    gen = TexCoordGeneration(mode, TexCoordGeneration.TEXTURE_COORDINATE_2)
    image = render(_sphere(appearance(make_texture([[R, G]], wrap=Texture.CLAMP_TO_EDGE), texgen=gen)))
    assert tuple(image[32, 17]) == R and tuple(image[32, 47]) == G


@pytest.mark.gl
def test_lit_sphere_map_modulates():
    gen = TexCoordGeneration(TexCoordGeneration.SPHERE_MAP, TexCoordGeneration.TEXTURE_COORDINATE_2)
    material = Material(Color3f(0, 0, 0), Color3f(0, 0, 0), Color3f(1, 1, 1), Color3f(0, 0, 0), 1.0)
    image = render(_sphere(appearance(make_texture([[G]]), TextureAttributes.MODULATE, texgen=gen,
                                      material=material)), *lights())
    assert image[32, 32, 1] >= 250 and image[32, 32, 0] == 0 and 60 < image[32, 45, 1] < 230


# -- textured primitives -------------------------------------------------------------------------------------
@pytest.mark.gl
def test_sphere_with_texture_coordinates_shows_the_texture_front_half():
    """Sphere's texture coordinates: s = 0.5 faces the viewer (+z), t = 1 at the top."""
    pixels = np.zeros((2, 4, 3), np.uint8)
    pixels[:, 2] = G  # s in [0.5, 0.75): just right of the front meridian
    pixels[:, 1] = B  # s in [0.25, 0.5)
    pixels[0, :, 0] = 255  # top row (t >= 0.5) gets red added
    ap = appearance(make_texture(pixels), TextureAttributes.REPLACE)
    image = render(Sphere(0.5, Primitive.GENERATE_TEXTURE_COORDS, 32, ap))
    assert tuple(image[24, 36]) == (255, 255, 0) and tuple(image[40, 36]) == G
    assert tuple(image[24, 28]) == (255, 0, 255) and tuple(image[40, 28]) == B


# -- live changes and uploads --------------------------------------------------------------------------------
@pytest.mark.gl
def test_a_new_image_reaches_the_next_frame_with_one_upload(live):
    tex = make_texture([[R]], caps=(Texture.ALLOW_IMAGE_WRITE,))
    scene = live(Shape3D(quad(), appearance(tex)))
    assert tuple(scene.frame()[32, 32]) == R
    before = uploads()
    tex.setImage(0, ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((1, 1, 3), G, np.uint8)))
    assert tuple(scene.frame()[32, 32]) == G
    assert uploads() - before == 1
    before = uploads()
    assert tuple(scene.frame()[32, 32]) == G and uploads() == before  # nothing new: no upload


@pytest.mark.gl
def test_image_component_set_reaches_the_next_frame(live):
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((2, 2, 3), R, np.uint8))
    image.setCapability(ImageComponent.ALLOW_IMAGE_WRITE)
    tex = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2)
    tex.setImage(0, image)
    scene = live(Shape3D(quad(), appearance(tex)))
    assert tuple(scene.frame()[32, 32]) == R
    before = uploads()
    image.set(np.full((2, 2, 3), B, np.uint8))
    assert tuple(scene.frame()[32, 32]) == B and uploads() - before == 1


@pytest.mark.gl
def test_a_new_texture_and_an_enable_flip_reach_the_frame(live):
    first = make_texture([[R]], caps=(Texture.ALLOW_ENABLE_WRITE,))
    ap = appearance(first, coloring=(0.0, 0.0, 1.0))
    ap.setCapability(Appearance.ALLOW_TEXTURE_WRITE)
    scene = live(Shape3D(quad(), ap))
    assert tuple(scene.frame()[32, 32]) == R
    before = uploads()
    first.setEnable(False)
    assert tuple(scene.frame()[32, 32]) == B and uploads() == before  # untextured: nothing to upload
    first.setEnable(True)
    assert tuple(scene.frame()[32, 32]) == R and uploads() - before == 1
    before = uploads()
    ap.setTexture(make_texture([[W]]))
    assert tuple(scene.frame()[32, 32]) == W and uploads() - before == 1


@pytest.mark.gl
def test_texture_attributes_change_reuses_the_uploaded_texture(live):
    ta = attributes(TextureAttributes.REPLACE)
    ta.setCapability(TextureAttributes.ALLOW_MODE_WRITE)
    scene = live(Shape3D(quad(), appearance(make_texture([[(200, 200, 200)]]), ta, coloring=(0.5, 0.5, 0.5))))
    assert tuple(scene.frame()[32, 32]) == (200, 200, 200)
    before = uploads()
    ta.setTextureMode(TextureAttributes.MODULATE)
    assert close(scene.frame()[32, 32], (100, 100, 100)) and uploads() == before


@pytest.mark.gl
def test_a_geometry_change_keeps_the_uploaded_texture(live):
    geometry = quad()
    geometry.setCapability(GeometryArray.ALLOW_COORDINATE_WRITE)
    scene = live(Shape3D(geometry, appearance(make_texture(QUADRANTS))))
    assert tuple(scene.frame()[8, 8]) == R
    before = uploads()
    geometry.setCoordinates(0, [v for p in ((-1, -1, 0), (0, -1, 0), (0, 0, 0), (-1, 0, 0)) for v in p])
    image = scene.frame()
    assert tuple(image[40, 8]) == R and tuple(image[8, 8]) == K and uploads() == before


@pytest.mark.gl
def test_meshes_sharing_a_texture_upload_it_once(live, gl_renderer):
    tex = make_texture(QUADRANTS)
    left = ((-1, -1, 0), (0, -1, 0), (0, 1, 0), (-1, 1, 0))
    right = ((0, -1, 0), (1, -1, 0), (1, 1, 0), (0, 1, 0))
    shared = appearance(tex)
    before = uploads()
    scene = live(Shape3D(quad(corners=left), shared), Shape3D(quad(corners=right), shared),
                 Shape3D(quad(corners=SMALL), appearance(tex, TextureAttributes.MODULATE)))
    image = scene.frame()
    assert uploads() - before == 1
    assert tuple(image[8, 8]) == R and tuple(image[8, 56]) == G
    state = gl_renderer.state(scene.canvas._compiler)
    assert len(state.textures) == 1 and state.stats["texture_uploads"] == 1


# -- the compile seam (pure) ---------------------------------------------------------------------------------
def test_resolved_texture_unit_has_java3d_defaults():
    tex = TextureLoader(str(DATA / "checker.png"), None).getTexture()
    ap = Appearance()
    ap.setTexture(tex)
    unit = resolve_appearance(ap).texture
    assert unit.mode == TextureAttributes.REPLACE and unit.transform is None and unit.texgen is None
    data = unit.texture
    assert (data.min_filter, data.mag_filter) == (LINEAR, LINEAR)
    assert (data.wrap_s, data.wrap_t) == (Texture.WRAP, Texture.WRAP) and not data.generate_mipmaps
    assert (data.width, data.height, data.format) == (256, 256, Texture.RGB)
    tex2 = make_texture(QUADRANTS)
    tex2.setMinFilter(Texture.NICEST)
    tex2.setMagFilter(Texture.FASTEST)
    tex2.setBoundaryColor(1, 0, 0, 1)
    ap.setTexture(tex2)
    data = resolve_appearance(ap).texture.texture
    assert (data.min_filter, data.mag_filter) == (Texture.MULTI_LEVEL_LINEAR, POINT) and data.generate_mipmaps
    assert data.border_color == (0.0, 0.0, 0.0, 0.0)  # no CLAMP axis: GL's default border colour
    assert resolve_appearance(Appearance()).texture is None


def test_enable_flip_back_gives_an_equal_texture_state():
    tex = make_texture(QUADRANTS)
    ap = appearance(tex)
    first = resolve_appearance(ap)
    tex.setEnable(False)
    assert resolve_appearance(ap).texture is None
    tex.setEnable(True)
    assert resolve_appearance(ap) == first and hash(resolve_appearance(ap)) == hash(first)


def test_image_changes_restyle_the_shapes_using_the_texture():
    from scenegraph import Locale, VirtualUniverse

    universe = VirtualUniverse()
    locale = Locale(universe)
    image = ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((2, 2, 3), R, np.uint8))
    image.setCapability(ImageComponent.ALLOW_IMAGE_WRITE)
    tex = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2)
    tex.setCapability(Texture.ALLOW_IMAGE_WRITE)
    tex.setImage(0, image)
    users = [Shape3D(quad(), appearance(tex)), Shape3D(quad(), appearance(tex))]
    other = Shape3D(quad(), appearance(make_texture(QUADRANTS)))
    root = BranchGroup()
    for shape in (*users, other):
        root.addChild(shape)
    locale.addBranchGraph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    image.set(np.full((2, 2, 3), G, np.uint8))
    diff = compiler.sync()
    assert {i.shape for i in diff.restyled} == set(users)
    replacement = ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((2, 2, 3), B, np.uint8))
    tex.setImage(0, replacement)
    assert {i.shape for i in compiler.sync().restyled} == set(users)
    image.set(np.full((2, 2, 3), W, np.uint8))  # no longer used
    assert compiler.sync().is_empty()
    compiler.close()


# -- the example ---------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_texture_sphere_example(tmp_path, capsys):
    import importlib.util

    spec = importlib.util.spec_from_file_location("example_texture_sphere", EXAMPLES / "texture_sphere.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    scene = module.build_scene()
    assert isinstance(scene, BranchGroup) and scene.isCompiled() and not scene.isLive()
    path = module.main(out_dir=tmp_path / "out")
    assert path == tmp_path / "out" / "texture_sphere.png" and capsys.readouterr().out.strip() == str(path)
    from PIL import Image

    image = np.asarray(Image.open(path).convert("RGB")).astype(int)
    assert image.shape == (256, 256, 3) and tuple(image[2, 2]) == K
    sphere = image[image.sum(axis=2) > 0]
    assert len(sphere) > 15000  # the sphere fills the middle of the frame
    reds = (sphere[:, 0] > sphere[:, 1] + 60).sum()
    whites = (sphere.min(axis=1) > 120).sum()
    assert reds > 3000 and whites > 3000  # the checker squares, shaded by the light
    assert len(np.unique(sphere[:, 0])) > 40  # lit: MODULATE keeps the shading


# -- other geometry ------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_indexed_geometry_with_shared_indices_is_textured():
    from scenegraph import IndexedTriangleArray

    fmt = GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_3 | GeometryArray.USE_COORD_INDEX_ONLY
    g = IndexedTriangleArray(4, fmt, 6)
    g.setCoordinates(0, [v for p in CORNERS for v in p])
    g.setTextureCoordinates(0, 0, [v for s, t in UNIT_ST for v in (s, t, 0.5)])
    g.setCoordinateIndices(0, [0, 1, 2, 0, 2, 3])
    image = render(Shape3D(g, appearance(make_texture(QUADRANTS))))
    for (row, col), colour in {(0, 0): R, (0, 1): G, (1, 0): B, (1, 1): W}.items():
        assert (quadrant(image, row, col) == colour).all()


@pytest.mark.gl
def test_flat_shaded_two_sided_lit_textured_box_draws():
    from scenegraph import Box, PolygonAttributes

    material = Material()
    material.setSpecularColor(Color3f(0.0, 0.0, 0.0))  # (a white highlight would wash the face out)
    ap = appearance(make_texture(QUADRANTS), TextureAttributes.MODULATE, material=material)
    ap.setColoringAttributes(ColoringAttributes(1, 1, 1, ColoringAttributes.SHADE_FLAT))
    ap.setPolygonAttributes(
        PolygonAttributes(PolygonAttributes.POLYGON_FILL, PolygonAttributes.CULL_NONE, 0.0, True)
    )
    flags = Primitive.GENERATE_NORMALS | Primitive.GENERATE_TEXTURE_COORDS
    light = lights(direction=(-1.0, -1.0, -1.0), ambient=(0.2, 0.2, 0.2))
    image = render(Box(0.5, 0.5, 0.5, flags, ap), *light)
    lit = 255 * (0.2 * 0.2 + 1 / math.sqrt(3))  # ambient 0.2 x 0.2 + N.L, times each texel
    assert close(image[24, 24], (lit, 0, 0)) and close(image[24, 40], (0, lit, 0))
    assert close(image[40, 24], (0, 0, lit)) and close(image[40, 40], (lit, lit, lit))
    assert tuple(image[2, 2]) == K
