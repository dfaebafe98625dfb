"""Text2D (Java3D ``com.sun.j3d.utils.geometry.Text2D``): texture from the font metrics, quad size, set-up, drawing.

The metric table below was measured with a JDK (Temurin 25, ``Font.createFont`` on the bundled
``fonts/DejaVuSans*.ttf``, ``deriveFont(size)``, ``Graphics2D.getFontMetrics``): ``getMaxAscent``,
``getMaxDescent`` and ``stringWidth`` -- the numbers Java3D's ``setupImage`` sizes its image from.
"""

import numpy as np
import pytest
from PIL import ImageFont

from scenegraph import (
    Background, BoundingSphere, BranchGroup, CapabilityNotSetException, Color3f, IllegalArgumentException,
    IllegalStateException, Point3d, Shape3D, Transform3D, TransformGroup, snapshot,
)
from scenegraph.components.appearance import Appearance, PolygonAttributes, TransparencyAttributes
from scenegraph.components.geometry_array import GeometryArray, QuadArray
from scenegraph.components.texture import Texture
from scenegraph.utils.geometry import Font, Text2D
from scenegraph.utils.geometry.font import FONT_DIR, family_of, font_file
from scenegraph.utils.geometry.text2d import MAX_TEXTURE_DIM, text_metrics

TEXTS = ("Hello", "Rotating Yellow Text", "Text2D", "Wg|", "AV")
# (style, size) -> (maxAscent, maxDescent, stringWidth of each of TEXTS), from the JDK
JAVA_METRICS = {
    (Font.PLAIN, 12): (12, 3, (31, 125, 43, 23, 16)),
    (Font.PLAIN, 60): (56, 15, (153, 623, 218, 117, 82)),
    (Font.BOLD, 24): (23, 6, (68, 275, 95, 52, 38)),
    (Font.ITALIC, 24): (23, 6, (60, 245, 85, 47, 32)),
    (Font.BOLD | Font.ITALIC, 12): (12, 3, (34, 140, 48, 26, 18)),
    (Font.BOLD | Font.ITALIC, 36): (34, 9, (103, 422, 144, 79, 56)),
}


def texture_of(text2d):
    return text2d.getAppearance().getTexture()


def texels(text2d):
    """The texture image as an (H, W, 4) uint8 array, top row first."""
    return np.asarray(texture_of(text2d).getImage(0).getImage())


def next_pow2(n):
    return max(2, 1 << (max(n, 1) - 1).bit_length())


# -- fonts -------------------------------------------------------------------------------------------
def test_bundled_faces_and_licence_are_in_the_package():
    names = {p.name for p in FONT_DIR.iterdir()}
    assert {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf", "DejaVuSans-Oblique.ttf", "DejaVuSans-BoldOblique.ttf",
            "LICENSE"} <= names
    assert "Bitstream Vera" in (FONT_DIR / "LICENSE").read_text()
    styles = {ImageFont.truetype(str(font_file("Dialog", s)), 12).getname() for s in range(4)}
    assert styles == {("DejaVu Sans", "Book"), ("DejaVu Sans", "Bold"), ("DejaVu Sans", "Oblique"),
                      ("DejaVu Sans", "Bold Oblique")}


def test_pyproject_ships_the_fonts_as_package_data():
    from pathlib import Path

    pyproject = (Path(__file__).resolve().parents[2] / "pyproject.toml").read_text()
    package_data = pyproject.split("[tool.setuptools.package-data]")[1].split("\n[")[0]
    assert '"scenegraph.utils.geometry" = ["fonts/*"]' in package_data


@pytest.mark.parametrize("name", ["Serif", "SansSerif", "Monospaced", "Dialog", "DialogInput", "Helvetica",
                                  "helvetica", "Times New Roman", "NoSuchFont", None])
def test_every_name_resolves_to_dejavu_sans_by_style(name):
    assert family_of(name) == "DejaVu Sans"
    assert font_file(name, Font.PLAIN).name == "DejaVuSans.ttf"
    assert font_file(name, Font.BOLD).name == "DejaVuSans-Bold.ttf"
    assert font_file(name, Font.ITALIC).name == "DejaVuSans-Oblique.ttf"
    assert font_file(name, Font.BOLD | Font.ITALIC).name == "DejaVuSans-BoldOblique.ttf"
    assert font_file(name, 8).name == "DejaVuSans.ttf"  # java.awt.Font: other bits -> PLAIN


def test_font_is_java_awt_font():
    assert (Font.PLAIN, Font.BOLD, Font.ITALIC) == (0, 1, 2)
    f = Font(None, Font.BOLD, 14)
    assert (f.getName(), f.getStyle(), f.getSize()) == ("Default", 1, 14)
    assert f.isBold() and not f.isItalic() and not f.isPlain()
    assert Font("Serif", 12, 10).get_style() == Font.PLAIN  # style with other bits -> PLAIN, as in Java
    assert Font("Serif", 1, 10) == Font("Serif", 1, 10) and f.get_font_file().name == "DejaVuSans-Bold.ttf"
    with pytest.raises(TypeError, match="size must be an int"):
        Font("Serif", 0, 10.5)


# -- metrics and texture --------------------------------------------------------------------------------
@pytest.mark.parametrize(("style", "size"), sorted(JAVA_METRICS))
def test_metrics_are_the_jdks_for_the_bundled_font(style, size):
    ascent, descent, widths = JAVA_METRICS[(style, size)]
    for text, width in zip(TEXTS, widths):
        assert text_metrics(text, "SansSerif", size, style) == (width, ascent, descent), text


@pytest.mark.parametrize(("text", "size", "style"), [("Hello", 12, Font.PLAIN), ("Rotating Yellow Text", 60,
                         Font.BOLD), ("Wg|", 36, Font.ITALIC), ("", 20, Font.PLAIN), ("i", 8, Font.PLAIN)])
def test_texture_size_is_the_power_of_two_above_the_metrics(text, size, style):
    t = Text2D(text, Color3f(1, 1, 1), "Serif", size, style)
    width, ascent, descent = text_metrics(text, "Serif", size, style)
    tex = texture_of(t)
    assert (tex.getWidth(), tex.getHeight()) == (next_pow2(width), next_pow2(ascent + descent))
    assert tex.getFormat() == Texture.RGBA and tex.getMipMapMode() == Texture.BASE_LEVEL
    assert tex.getMinFilter() == tex.getMagFilter() == Texture.BASE_LEVEL_LINEAR and tex.getEnable()
    assert tex.getBoundaryModeS() == tex.getBoundaryModeT() == Texture.WRAP


def test_glyphs_sit_on_the_baseline_inside_the_fonts_bbox():
    t = Text2D("Wg|", Color3f(0, 1, 0), "SansSerif", 36, Font.PLAIN)
    image = texels(t)
    height = image.shape[0]
    _, ascent, descent = text_metrics("Wg|", "SansSerif", 36, Font.PLAIN)
    face = ImageFont.truetype(str(font_file("SansSerif", Font.PLAIN)), 36)
    left, top, right, bottom = face.getbbox("Wg|", mode="1", anchor="ls")  # relative to the baseline origin
    rows, cols = np.nonzero(image[..., 3])
    baseline = height - descent
    assert (rows.min(), rows.max() + 1) == (baseline + top, baseline + bottom)
    assert left <= cols.min() and cols.max() + 1 <= right  # Pillow's box spans the advance horizontally
    assert right == text_metrics("Wg|", "SansSerif", 36, Font.PLAIN)[0] < image.shape[1]
    assert rows.min() >= height - descent - ascent and rows.max() < height  # within maxAscent/maxDescent


def test_text_pixels_are_the_colour_opaque_and_the_rest_transparent_black():
    t = Text2D("Hello", Color3f(1, 0.5, 0.2), "SansSerif", 24, Font.BOLD)
    colours = set(map(tuple, np.unique(texels(t).reshape(-1, 4), axis=0)))
    assert colours == {(0, 0, 0, 0), (255, 128, 51, 255)}  # java.awt.Color: (int)(v * 255 + 0.5); no antialiasing


def test_images_over_2048_are_scaled_down_but_the_quad_keeps_the_virtual_size():
    t = Text2D("W" * 70, Color3f(1, 1, 1), "SansSerif", 60, Font.BOLD)
    width = text_metrics("W" * 70, "SansSerif", 60, Font.BOLD)[0]
    assert width > 4096 and next_pow2(width) == 8192
    tex = texture_of(t)
    assert (tex.getWidth(), tex.getHeight()) == (MAX_TEXTURE_DIM, 128)
    corner = t.getGeometry().getCoordinates(0)[1]
    assert corner[0] == pytest.approx(next_pow2(width) / 256) and corner[1] == pytest.approx(128 / 256)


# -- geometry -------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("size", "factor"), [(12, None), (24, 0.01), (60, 1 / 64)])
def test_quad_is_virtual_size_times_the_scale_factor_in_float32(size, factor):
    t = Text2D("Text2D", Color3f(1, 1, 1), "SansSerif", size, Font.PLAIN)
    if factor is not None:
        t.setRectangleScaleFactor(factor)
    f = np.float32(1 / 256 if factor is None else factor)
    assert t.getRectangleScaleFactor() == float(f)
    width, ascent, descent = text_metrics("Text2D", "SansSerif", size, Font.PLAIN)
    w = float(np.float32(next_pow2(width)) * f)
    h = float(np.float32(next_pow2(ascent + descent)) * f)
    quad = t.getGeometry()
    assert isinstance(quad, QuadArray) and quad.getVertexCount() == 4
    assert quad.getVertexFormat() == GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_2
    np.testing.assert_array_equal(quad.getCoordinates(0), [(w, 0, 0), (w, h, 0), (0, h, 0), (0, 0, 0)])
    np.testing.assert_array_equal(quad.getTextureCoordinates(0, 0), [(0, -1), (0, 0), (-1, 0), (-1, -1)])


def test_default_scale_makes_a_12_point_font_about_12_over_256_tall():
    t = Text2D("Hello", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    assert t.getRectangleScaleFactor() == 1 / 256
    assert t.getGeometry().getCoordinates(0)[1][1] == 16 / 256  # 12 + 3 px -> 16 px texture, 0.0625 m


# -- appearance and capabilities --------------------------------------------------------------------------
def test_appearance_is_java3ds_blended_unlit_texture():
    t = Text2D("Hi", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    app = t.getAppearance()
    ta = app.getTransparencyAttributes()
    assert ta.getTransparencyMode() == TransparencyAttributes.BLENDED and ta.getTransparency() == 0.0
    assert app.getMaterial() is not None and not app.getMaterial().getLightingEnable()
    assert app.getTextureAttributes() is None and app.getPolygonAttributes() is None  # REPLACE, CULL_BACK
    assert app.getCapability(Appearance.ALLOW_TEXTURE_READ) and app.getCapability(Appearance.ALLOW_TEXTURE_WRITE)
    for bit in (Shape3D.ALLOW_GEOMETRY_WRITE, Shape3D.ALLOW_APPEARANCE_READ, Shape3D.ALLOW_APPEARANCE_WRITE):
        assert t.getCapability(bit)
    tex = app.getTexture()
    for bit in (Texture.ALLOW_IMAGE_WRITE, Texture.ALLOW_SIZE_READ, Texture.ALLOW_FILTER4_READ):
        assert tex.getCapability(bit)
    assert (t.getString(), tuple(t.getColor()), t.getFontName(), t.getFontSize(), t.getFontStyle()) == (
        "Hi", (1.0, 1.0, 1.0), "SansSerif", 12, Font.PLAIN)


# -- setString / setRectangleScaleFactor ----------------------------------------------------------------------
def test_set_string_of_the_same_size_replaces_the_image_in_place():
    t = Text2D("abc", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    tex, quad, before = texture_of(t), t.getGeometry(), texels(t).copy()
    t.setString("xyz")
    assert texture_of(t) is tex and t.getGeometry() is quad and t.string == "xyz"
    assert not np.array_equal(texels(t), before)


def test_set_string_of_another_size_makes_a_new_texture_and_quad_copying_the_texture_state():
    t = Text2D("ab", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    old = texture_of(t)
    old.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    old.setUserData("mine")
    t.setString("a much longer label")
    new = texture_of(t)
    assert new is not old and new.getWidth() == next_pow2(text_metrics("a much longer label", "x", 12, 0)[0])
    assert new.getBoundaryModeS() == Texture.CLAMP_TO_EDGE and new.getUserData() == "mine"
    assert t.getGeometry().getCoordinates(0)[0][0] == new.getWidth() / 256


def test_set_rectangle_scale_factor_rebuilds_the_quad_and_keeps_the_appearance():
    t = Text2D("Hello", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    app = t.getAppearance()
    t.rectangle_scale_factor = 0.1
    assert t.getAppearance() is app
    assert t.getGeometry().getCoordinates(0)[1] == pytest.approx((32 * 0.1, 16 * 0.1, 0.0))  # 31 x 15 px


def test_set_string_works_on_a_live_text2d():
    t = Text2D("one", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    root = BranchGroup()
    root.addChild(t)
    root.compile()
    t.setString("a longer one")
    assert t.getString() == "a longer one" and texture_of(t).getWidth() == 128  # 80 px wide
    assert t.getGeometry().getCoordinates(0)[0][0] == 128 / 256


def test_set_string_without_a_texture_names_the_shape():
    t = Text2D("one", Color3f(1, 1, 1), "SansSerif", 12, Font.PLAIN)
    t.setName("label")
    t.setAppearance(Appearance())
    with pytest.raises(IllegalStateException, match="label.*setString"):
        t.setString("two")


def test_clone_keeps_text_font_and_scale_factor():
    t = Text2D("Hello", Color3f(0, 1, 0), "Serif", 24, Font.ITALIC)
    t.setRectangleScaleFactor(0.01)
    c = t.cloneTree()
    assert isinstance(c, Text2D) and c is not t
    assert (c.getString(), tuple(c.getColor()), c.getFontName(), c.getFontSize(), c.getFontStyle()) == (
        "Hello", (0.0, 1.0, 0.0), "Serif", 24, Font.ITALIC)
    assert c.getRectangleScaleFactor() == t.getRectangleScaleFactor() and c.getGeometry() is t.getGeometry()
    c.setString("Hello, world")
    width = next_pow2(text_metrics("Hello, world", "Serif", 24, Font.ITALIC)[0])
    assert width == 256 and c.getGeometry().getCoordinates(0)[0][0] == pytest.approx(width * 0.01)


# -- bad arguments ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("args", "error", "message"), [
    ((None, Color3f(1, 1, 1), "Serif", 12, 0), TypeError, r"Text2D\(.*text must be a str"),
    (("a", "red", "Serif", 12, 0), TypeError, r"Text2D\(.*color must be a Color3f"),
    (("a", Color3f(1.5, 0, 0), "Serif", 12, 0), IllegalArgumentException, r"Text2D\(.*outside.*Red"),
    (("a", Color3f(1, 1, 1), 3, 12, 0), TypeError, r"Text2D\(.*fontName must be a str"),
    (("a", Color3f(1, 1, 1), "Serif", 12.5, 0), TypeError, r"Text2D\(.*fontSize must be an int"),
    (("a", Color3f(1, 1, 1), "Serif", 0, 0), IllegalArgumentException, r"Text2D\(.*fontSize must be at least 1"),
    (("a", Color3f(1, 1, 1), "Serif", 12, "bold"), TypeError, r"Text2D\(.*fontStyle must be an int"),
])
def test_bad_constructor_arguments_say_which(args, error, message):
    with pytest.raises(error, match=message):
        Text2D(*args)


def test_bad_setter_arguments_name_the_object():
    t = Text2D("a", Color3f(1, 1, 1), "Serif", 12, 0)
    t.setName("caption")
    with pytest.raises(TypeError, match="caption.*setString.*text must be a str"):
        t.setString(42)
    with pytest.raises(TypeError, match="caption.*setRectangleScaleFactor takes a number"):
        t.setRectangleScaleFactor("big")


def test_live_geometry_read_needs_the_capability_java3d_does_not_set():
    t = Text2D("a", Color3f(1, 1, 1), "Serif", 12, 0)
    t.clearCapability(Shape3D.ALLOW_GEOMETRY_READ)
    root = BranchGroup()
    root.addChild(t)
    root.compile()
    with pytest.raises(CapabilityNotSetException):
        t.getGeometry()


# -- drawing ------------------------------------------------------------------------------------------------------
def blue_background_scene(*children):
    root = BranchGroup()
    background = Background(Color3f(0, 0, 1))
    background.setApplicationBounds(BoundingSphere(Point3d(0, 0, 0), 100))
    root.addChild(background)
    for child in children:
        root.addChild(child)
    return root


@pytest.mark.gl
def test_rendered_text_lands_on_its_quad_in_its_colour_over_the_background():
    # 1/128 m a texel = 1 px a texel at z = 0 under the nominal view of a 256x256 canvas; origin at pixel (128, 128)
    t = Text2D("T2D", Color3f(1, 0.5, 0), "SansSerif", 24, Font.BOLD)
    t.setRectangleScaleFactor(1 / 128)
    tex = texels(t).astype(float)
    h, w = tex.shape[:2]
    image = np.asarray(snapshot(blue_background_scene(t))).astype(int)
    alpha = tex[..., 3:] / 255
    expected = tex[..., :3] * alpha + np.array([0, 0, 255]) * (1 - alpha)
    region = image[128 - h:128, 128:128 + w]
    assert np.abs(region - expected).max() <= 2
    assert (region == (255, 128, 0)).all(axis=2).sum() == (tex[..., 3] == 255).sum() > 100
    outside = image.copy()
    outside[128 - h:128, 128:128 + w] = (0, 0, 255)
    assert (outside == (0, 0, 255)).all()


@pytest.mark.gl
def test_text_seen_from_behind_is_culled_and_cull_none_shows_it_mirrored():
    t = Text2D("T2D", Color3f(1, 1, 0), "SansSerif", 24, Font.BOLD)
    t.setRectangleScaleFactor(1 / 128)
    flip = Transform3D()
    flip.rotY(np.pi)
    tg = TransformGroup(flip)
    tg.addChild(t)
    scene = blue_background_scene(tg)
    assert (np.asarray(snapshot(scene)) == (0, 0, 255)).all(axis=2).all()
    t.getAppearance().setPolygonAttributes(PolygonAttributes(PolygonAttributes.POLYGON_FILL,
                                                             PolygonAttributes.CULL_NONE, 0.0))
    image = np.asarray(snapshot(scene)).astype(int)
    tex = texels(t)
    h, w = tex.shape[:2]
    yellow = (image[128 - h:128, 128 - w:128] == (255, 255, 0)).all(axis=2)
    np.testing.assert_array_equal(yellow, tex[..., 3][:, ::-1] == 255)  # mirrored left to right
