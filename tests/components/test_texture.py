"""Texture node components, the Appearance texture slots and TextureLoader (data model, no rendering).

Test images in tests/data/textures/ (written with PIL):

* ``rgb_8x8.png``: 8x8 RGB, pixel (row r, column c) = (30r + 10, 30c + 10, 200), row 0 at the top.
* ``rgba_6x10.png``: 6 wide, 10 high RGBA, pixel (r, c) = (20r + 5, 40c + 5, 7, 250 - 20r).

Broken files (corrupt, truncated, empty, header-only giants) are written to ``tmp_path``.
"""

import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import scenegraph.utils.image.texture_loader as tl_module
from scenegraph import (
    Appearance,
    CapabilityNotSetException,
    Color4f,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    ImageComponent,
    ImageComponent2D,
    ImageException,
    Material,
    Point2f,
    Point3f,
    RestrictedAccessException,
    TexCoordGeneration,
    Texture,
    Texture2D,
    TextureAttributes,
    TextureLoader,
    TextureUnitState,
    Transform3D,
    Vector3d,
    Vector4f,
)
from scenegraph.core.scene_graph_object import _change_live, _mark_compiled
from scenegraph.utils.image.texture_loader import (
    ImageFileError,
    ImageFileNotFoundError,
    ImageTooLargeError,
    ImageURLError,
    closest_power_of_2,
)

DATA = Path(__file__).parents[1] / "data" / "textures"
RGB_8 = DATA / "rgb_8x8.png"
RGBA_6x10 = DATA / "rgba_6x10.png"
T = Texture


def f32(x):
    return float(np.float32(x))


def ic(w, h, fmt=ImageComponent.FORMAT_RGBA, **kw):
    """An ImageComponent2D holding a w x h image."""
    return ImageComponent2D(fmt, np.zeros((h, w, 4), np.uint8), **kw)


def sized(mode=T.BASE_LEVEL, fmt=T.RGB, w=8, h=8, *rest):
    return Texture2D(mode, fmt, w, h, *rest)


def file_pixels(path):
    return np.asarray(Image.open(path))


# -- constants ----------------------------------------------------------------------------------


def test_texture_constants_match_java3d():
    assert (T.FASTEST, T.NICEST, T.BASE_LEVEL_POINT, T.BASE_LEVEL_LINEAR) == (0, 1, 2, 3)
    assert (T.MULTI_LEVEL_POINT, T.MULTI_LEVEL_LINEAR, T.LINEAR_SHARPEN) == (4, 5, 9)
    assert T.LINEAR_SHARPEN_RGB == 10
    assert (T.LINEAR_SHARPEN_ALPHA, T.FILTER4) == (11, 12)
    assert (Texture2D.LINEAR_DETAIL, Texture2D.LINEAR_DETAIL_RGB, Texture2D.LINEAR_DETAIL_ALPHA) == (6, 7, 8)
    assert (Texture2D.DETAIL_ADD, Texture2D.DETAIL_MODULATE) == (0, 1)
    assert (T.CLAMP, T.WRAP, T.CLAMP_TO_EDGE, T.CLAMP_TO_BOUNDARY) == (2, 3, 4, 5)
    assert (T.BASE_LEVEL, T.MULTI_LEVEL_MIPMAP) == (1, 2)
    assert (T.INTENSITY, T.LUMINANCE, T.ALPHA, T.LUMINANCE_ALPHA, T.RGB, T.RGBA) == (1, 2, 3, 4, 5, 6)
    assert (T.ANISOTROPIC_NONE, T.ANISOTROPIC_SINGLE_VALUE) == (0, 1)
    bits = dict(
        ALLOW_ENABLE_READ=0, ALLOW_ENABLE_WRITE=1, ALLOW_BOUNDARY_MODE_READ=2, ALLOW_FILTER_READ=3,
        ALLOW_IMAGE_READ=4, ALLOW_MIPMAP_MODE_READ=5, ALLOW_BOUNDARY_COLOR_READ=6, ALLOW_IMAGE_WRITE=7,
        ALLOW_SIZE_READ=8, ALLOW_FORMAT_READ=9, ALLOW_LOD_RANGE_READ=10, ALLOW_LOD_RANGE_WRITE=11,
        ALLOW_ANISOTROPIC_FILTER_READ=12, ALLOW_SHARPEN_TEXTURE_READ=13, ALLOW_FILTER4_READ=14,
    )  # fmt: skip
    assert {k: getattr(T, k) for k in bits} == bits
    assert Texture2D.ALLOW_DETAIL_TEXTURE_READ == 15


def test_attribute_and_texgen_constants_match_java3d():
    A = TextureAttributes
    assert (A.FASTEST, A.NICEST, A.MODULATE, A.DECAL, A.BLEND, A.REPLACE, A.COMBINE) == (0, 1, 2, 3, 4, 5, 6)
    assert (A.COMBINE_REPLACE, A.COMBINE_MODULATE, A.COMBINE_ADD, A.COMBINE_ADD_SIGNED) == (0, 1, 2, 3)
    assert (A.COMBINE_SUBTRACT, A.COMBINE_INTERPOLATE, A.COMBINE_DOT3) == (4, 5, 6)
    assert (A.COMBINE_OBJECT_COLOR, A.COMBINE_TEXTURE_COLOR, A.COMBINE_CONSTANT_COLOR) == (0, 1, 2)
    assert A.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE == 3
    assert (A.COMBINE_SRC_COLOR, A.COMBINE_ONE_MINUS_SRC_COLOR, A.COMBINE_SRC_ALPHA) == (0, 1, 2)
    assert A.COMBINE_ONE_MINUS_SRC_ALPHA == 3
    names = ["MODE", "BLEND_COLOR", "TRANSFORM", "COLOR_TABLE", "COMBINE"]
    bits = [getattr(A, f"ALLOW_{n}_{rw}") for n in names for rw in ("READ", "WRITE")]
    assert bits == list(range(10))
    G = TexCoordGeneration
    assert (G.OBJECT_LINEAR, G.EYE_LINEAR, G.SPHERE_MAP, G.NORMAL_MAP, G.REFLECTION_MAP) == (0, 1, 2, 3, 4)
    assert (G.TEXTURE_COORDINATE_2, G.TEXTURE_COORDINATE_3, G.TEXTURE_COORDINATE_4) == (0, 1, 2)
    assert (G.ALLOW_ENABLE_READ, G.ALLOW_ENABLE_WRITE, G.ALLOW_FORMAT_READ, G.ALLOW_MODE_READ) == (0, 1, 2, 3)
    assert (G.ALLOW_PLANE_READ, G.ALLOW_PLANE_WRITE) == (4, 5)
    assert (TextureUnitState.ALLOW_STATE_READ, TextureUnitState.ALLOW_STATE_WRITE) == (0, 1)
    L = TextureLoader
    assert (L.GENERATE_MIPMAP, L.BY_REFERENCE, L.Y_UP, L.ALLOW_NON_POWER_OF_TWO) == (1, 2, 4, 8)


def test_read_bits_set_and_write_bits_clear_by_default():
    t = Texture2D()
    assert all(t.get_capability(b) for b in (0, 2, 3, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15))
    assert not any(t.get_capability(b) for b in (1, 7, 11))
    a = TextureAttributes()
    assert [a.get_capability(b) for b in range(10)] == [True, False] * 5
    g = TexCoordGeneration()
    assert [g.get_capability(b) for b in range(6)] == [True, False, True, True, True, False]
    u = TextureUnitState()
    assert (u.get_capability(0), u.get_capability(1)) == (True, False)


# -- Texture / Texture2D defaults and constructors ------------------------------------------------


def test_texture_is_abstract():
    with pytest.raises(TypeError, match="abstract"):
        Texture()


def test_texture2d_defaults():
    t = Texture2D()
    assert t.get_enable() is True
    assert (t.get_width(), t.get_height(), t.get_boundary_width()) == (0, 0, 0)
    assert t.get_format() == T.RGB and t.get_mip_map_mode() == T.BASE_LEVEL
    assert (t.get_boundary_mode_s(), t.get_boundary_mode_t()) == (T.WRAP, T.WRAP)
    assert (t.get_min_filter(), t.get_mag_filter()) == (T.BASE_LEVEL_POINT, T.BASE_LEVEL_POINT)
    assert tuple(t.get_boundary_color()) == (0.0, 0.0, 0.0, 0.0)
    assert isinstance(t.get_boundary_color(), Color4f)
    assert (t.get_base_level(), t.get_maximum_level(), t.num_mip_map_levels()) == (0, 0, 1)
    assert (t.get_minimum_lod(), t.get_maximum_lod()) == (-1000.0, 1000.0)
    assert tuple(t.get_lod_offset()) == (0.0, 0.0, 0.0) and isinstance(t.get_lod_offset(), Point3f)
    assert t.get_anisotropic_filter_mode() == T.ANISOTROPIC_NONE and t.get_anisotropic_filter_degree() == 1.0
    assert t.get_sharpen_texture_func_points_count() == 0 and t.get_sharpen_texture_func() == []
    assert t.get_filter4_func_points_count() == 0 and t.get_filter4_func() == []
    assert t.get_images() is None and t.get_image(0) is None and t.get_image(3) is None
    assert t.get_detail_image() is None and t.get_detail_texture_mode() == Texture2D.DETAIL_MODULATE
    assert t.get_detail_texture_level() == 2 and t.get_detail_texture_func_points_count() == 0
    assert t._level0_rgba() is None and not t._is_complete() and not t._is_rgba


def test_texture2d_sized_constructors():
    t = Texture2D(T.BASE_LEVEL, T.RGBA, 64, 32)
    assert (t.get_width(), t.get_height(), t.get_format()) == (64, 32, T.RGBA)
    assert t.get_images() == [None] and t.get_maximum_level() == 0 and t.num_mip_map_levels() == 1
    m = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 64, 32)
    assert m.get_images() == [None] * 7 and m.get_maximum_level() == 6 and m.num_mip_map_levels() == 7
    b = Texture2D(T.BASE_LEVEL, T.LUMINANCE, 4, 4, 1)
    assert b.get_boundary_width() == 1 and b.get_format() == T.LUMINANCE
    k = Texture2D(mip_map_mode=T.MULTI_LEVEL_MIPMAP, format=T.ALPHA, width=2, height=8, boundary_width=0)
    assert (k.get_width(), k.get_height(), k.num_mip_map_levels()) == (2, 8, 4)


def test_non_power_of_two_sizes_and_levels():
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGBA, 6, 10)
    assert t.num_mip_map_levels() == 4 and len(t.get_images()) == 4
    assert [t._level_size(i) for i in range(4)] == [(6, 10), (3, 5), (1, 2), (1, 1)]
    for level, (w, h) in enumerate([(6, 10), (3, 5), (1, 2), (1, 1)]):
        t.set_image(level, ic(w, h))
    assert t._is_complete()
    assert Texture2D(T.BASE_LEVEL, T.RGB, 3, 7).get_width() == 3


@pytest.mark.parametrize(
    "args, match",
    [
        ((0, T.RGB, 8, 8), "mipMapMode|BASE_LEVEL"),
        ((3, T.RGB, 8, 8), "BASE_LEVEL"),
        ((T.BASE_LEVEL, 0, 8, 8), "RGBA"),
        ((T.BASE_LEVEL, 7, 8, 8), "RGBA"),
        ((T.BASE_LEVEL, T.RGB, 0, 8), "width"),
        ((T.BASE_LEVEL, T.RGB, 8, -1), "height"),
        ((T.BASE_LEVEL, T.RGB, 8, 8, 2), "boundary width"),
        ((T.BASE_LEVEL, T.RGB, 8, 8, -1), "boundary width"),
    ],
)
def test_texture2d_constructor_rejects_bad_values(args, match):
    with pytest.raises(IllegalArgumentException, match=match):
        Texture2D(*args)


def test_texture2d_constructor_type_errors():
    with pytest.raises(TypeError):
        Texture2D(T.BASE_LEVEL, T.RGB, 8)
    with pytest.raises(TypeError):
        Texture2D(T.BASE_LEVEL, T.RGB, 8.5, 8)
    with pytest.raises(TypeError):
        Texture2D(T.BASE_LEVEL, T.RGB, True, 8)
    with pytest.raises(TypeError):
        Texture2D(mip_map_mode=T.BASE_LEVEL, format=T.RGB, width=8)
    with pytest.raises(TypeError):
        Texture2D(T.BASE_LEVEL, T.RGB, 8, 8, depth=2)


# -- Texture setters: validation ------------------------------------------------------------------


def test_boundary_modes_filters_and_mipmap_mode():
    t = sized()
    t.set_boundary_mode_s(T.CLAMP_TO_EDGE)
    t.set_boundary_mode_t(T.CLAMP)
    assert (t.get_boundary_mode_s(), t.get_boundary_mode_t()) == (T.CLAMP_TO_EDGE, T.CLAMP)
    for bad in (0, 1, 6):
        with pytest.raises(IllegalArgumentException):
            t.set_boundary_mode_s(bad)
        with pytest.raises(IllegalArgumentException):
            t.set_boundary_mode_t(bad)
    for good in (T.FASTEST, T.NICEST, T.MULTI_LEVEL_LINEAR, T.FILTER4):
        t.set_min_filter(good)
        assert t.get_min_filter() == good
    for bad in (T.LINEAR_SHARPEN, Texture2D.LINEAR_DETAIL, 13, -1):
        with pytest.raises(IllegalArgumentException):
            t.set_min_filter(bad)
    for good in (T.BASE_LEVEL_LINEAR, T.LINEAR_SHARPEN_ALPHA, Texture2D.LINEAR_DETAIL_RGB, T.FILTER4):
        t.set_mag_filter(good)
        assert t.get_mag_filter() == good
    for bad in (T.MULTI_LEVEL_POINT, T.MULTI_LEVEL_LINEAR, 13):
        with pytest.raises(IllegalArgumentException):
            t.set_mag_filter(bad)
    with pytest.raises(IllegalArgumentException):
        t.set_mip_map_mode(3)
    with pytest.raises(TypeError):
        t.set_min_filter("linear")
    t.set_enable(False)
    assert t.get_enable() is False and not t._is_complete()


def test_mipmap_mode_switch_resizes_the_level_array_like_java():
    t = Texture2D(T.BASE_LEVEL, T.RGB, 8, 8)
    level0 = ic(8, 8)
    t.set_image(0, level0)
    t.set_mip_map_mode(T.MULTI_LEVEL_MIPMAP)
    assert t.get_images() == [level0, None, None, None]
    assert t.get_maximum_level() == 0  # Java3D leaves the maximum level alone
    t.set_maximum_level(3)
    assert t.num_mip_map_levels() == 4
    t.set_base_level(1)
    t.set_mip_map_mode(T.BASE_LEVEL)
    assert t.get_images() == [level0] and (t.get_base_level(), t.get_maximum_level()) == (0, 0)


def test_lod_range_validation():
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 16, 4)  # 5 levels
    assert t.get_maximum_level() == 4
    t.set_base_level(2)
    t.set_maximum_level(3)
    assert t.num_mip_map_levels() == 2
    with pytest.raises(IllegalArgumentException):
        t.set_base_level(-1)
    with pytest.raises(IllegalArgumentException):
        t.set_base_level(4)  # above the maximum level
    with pytest.raises(IllegalArgumentException):
        t.set_maximum_level(1)  # below the base level
    with pytest.raises(IllegalArgumentException):
        t.set_maximum_level(5)  # beyond log2(16)
    b = sized()
    with pytest.raises(IllegalArgumentException, match="BASE_LEVEL"):
        b.set_maximum_level(1)
    b.set_maximum_level(0)
    with pytest.raises(IllegalArgumentException):
        Texture2D().set_maximum_level(0)  # no size: no level at all
    t.set_minimum_lod(-2.5)
    t.set_maximum_lod(7)
    assert (t.get_minimum_lod(), t.get_maximum_lod()) == (-2.5, 7.0)
    with pytest.raises(IllegalArgumentException):
        t.set_minimum_lod(8)
    with pytest.raises(IllegalArgumentException):
        t.set_maximum_lod(-3)
    assert t.getMinimumLOD() == -2.5 and t.getMaximumLOD() == 7.0  # Java's spelling
    t.setMaximumLOD(9)
    assert t.get_maximum_lod() == 9.0
    t.set_lod_offset(1, 2, 0.1)
    assert tuple(t.get_lod_offset()) == (1.0, 2.0, f32(0.1))
    t.set_lod_offset(Point3f(3, 4, 5))
    out = Point3f()
    assert t.get_lod_offset(out) is out and tuple(out) == (3.0, 4.0, 5.0)
    with pytest.raises(TypeError):
        t.set_lod_offset(1, 2)


def test_boundary_color_forms_and_copies():
    t = sized()
    t.set_boundary_color(Color4f(0.1, 0.2, 0.3, 0.4))
    assert tuple(t.get_boundary_color()) == tuple(map(f32, (0.1, 0.2, 0.3, 0.4)))
    t.set_boundary_color(1, 0, 0.5, 1)
    c = Color4f()
    assert t.get_boundary_color(c) is c and tuple(c) == (1.0, 0.0, 0.5, 1.0)
    t.set_boundary_color([0, 1, 0, 0])
    got = t.get_boundary_color()
    got.x = 0.7
    assert tuple(t.get_boundary_color()) == (0.0, 1.0, 0.0, 0.0)
    with pytest.raises(TypeError):
        t.set_boundary_color(1, 0, 0)
    with pytest.raises(ValueError):
        t.set_boundary_color((1, 0, 0))


def test_anisotropy_sharpen_filter4_and_detail():
    t = sized()
    t.set_anisotropic_filter_mode(T.ANISOTROPIC_SINGLE_VALUE)
    t.set_anisotropic_filter_degree(4)
    assert (t.get_anisotropic_filter_mode(), t.get_anisotropic_filter_degree()) == (1, 4.0)
    with pytest.raises(IllegalArgumentException):
        t.set_anisotropic_filter_mode(2)
    with pytest.raises(IllegalArgumentException):
        t.set_anisotropic_filter_degree(0.5)
    t.set_sharpen_texture_func([0.0, 1.0], [0.5, 0.25])
    assert t.get_sharpen_texture_func_points_count() == 2
    assert t.get_sharpen_texture_func() == [(0.0, 0.5), (1.0, 0.25)]
    lod, pts = [0.0, 0.0], [0.0, 0.0]
    t.get_sharpen_texture_func(lod, pts)
    assert (lod, pts) == ([0.0, 1.0], [0.5, 0.25])
    t.set_sharpen_texture_func([Point2f(2, 3)])
    out = [Point2f()]
    t.get_sharpen_texture_func(out)
    assert tuple(out[0]) == (2.0, 3.0)
    with pytest.raises(IllegalStateException):
        t.set_sharpen_texture_func([0.0], [0.5, 1.0])
    with pytest.raises(IllegalStateException):
        t.set_sharpen_texture_func([0.0], None)
    t.set_sharpen_texture_func(None, None)
    assert t.get_sharpen_texture_func_points_count() == 0
    t.set_filter4_func([0.1, 0.2, 0.3, 0.4, 0.5])
    assert t.get_filter4_func_points_count() == 5 and t.get_filter4_func() == [float(np.float32(w)) for w in (0.1, 0.2, 0.3, 0.4, 0.5)]  # Java floats
    w = [0.0] * 5
    assert t.get_filter4_func(w) is w and w[4] == 0.5
    for bad in (None, [1, 2, 3]):
        with pytest.raises(IllegalArgumentException):
            t.set_filter4_func(bad)
    detail = ic(4, 4)
    t.set_detail_image(detail)
    t.set_detail_texture_mode(Texture2D.DETAIL_ADD)
    t.set_detail_texture_level(0)
    t.set_detail_texture_func([0.0], [1.0])
    assert t.get_detail_image() is detail and t.get_detail_texture_mode() == Texture2D.DETAIL_ADD
    assert t.get_detail_texture_level() == 0 and t.get_detail_texture_func() == [(0.0, 1.0)]
    with pytest.raises(IllegalArgumentException):
        t.set_detail_texture_mode(2)
    with pytest.raises(IllegalArgumentException):
        t.set_detail_texture_level(-1)
    with pytest.raises(TypeError):
        t.set_detail_image("image")


# -- Texture images -------------------------------------------------------------------------------


def test_set_image_checks_size_level_and_type():
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGBA, 8, 4)  # levels 8x4, 4x2, 2x1, 1x1
    for level, (w, h) in enumerate([(8, 4), (4, 2), (2, 1), (1, 1)]):
        image = ic(w, h)
        t.set_image(level, image)
        assert t.get_image(level) is image
    with pytest.raises(IllegalArgumentException, match="must be 4x2"):
        t.set_image(1, ic(4, 4))
    with pytest.raises(IndexError):
        t.set_image(4, ic(1, 1))
    with pytest.raises(IndexError):
        t.set_image(-1, ic(1, 1))
    with pytest.raises(IndexError):
        t.get_image(4)
    with pytest.raises(TypeError):
        t.set_image(0, np.zeros((4, 8, 4), np.uint8))
    t.set_image(0, None)
    assert t.get_image(0) is None and not t._is_complete()
    with pytest.raises(IllegalArgumentException, match="no size"):
        Texture2D().set_image(0, ic(1, 1))
    with pytest.raises(IllegalArgumentException, match="no size"):
        Texture2D().set_images([ic(1, 1)])


def test_boundary_width_one_needs_bordered_images():
    t = Texture2D(T.BASE_LEVEL, T.RGB, 4, 4, 1)
    with pytest.raises(IllegalArgumentException, match="boundary"):
        t.set_image(0, ic(4, 4))
    t.set_image(0, ic(6, 6))
    assert t._level0_rgba().shape == (6, 6, 4)


def test_set_images_checks_everything_first():
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 4, 4)
    good = [ic(4, 4), ic(2, 2), ic(1, 1)]
    t.set_images(good)
    assert t.get_images() == good and t.get_images() is not t.get_images()
    with pytest.raises(IllegalArgumentException, match="3 levels"):
        t.set_images(good[:2])
    with pytest.raises(IllegalArgumentException):
        t.set_images([ic(4, 4), ic(2, 2), ic(2, 2)])
    assert t.get_images() == good  # nothing stored from the rejected array
    with pytest.raises(IllegalArgumentException):
        t.set_images(None)


def test_level_rgba_orientation_and_channel_expansion():
    pixels = np.zeros((2, 3, 4), np.uint8)
    pixels[0] = (255, 0, 0, 100)  # top row red
    pixels[1] = (0, 0, 255, 200)  # bottom row blue
    t = Texture2D(T.BASE_LEVEL, T.RGBA, 3, 2)
    t.set_image(0, ImageComponent2D(ImageComponent.FORMAT_RGBA, pixels))
    out = t._level0_rgba()
    assert out.shape == (2, 3, 4) and out.dtype == np.uint8 and out.flags.c_contiguous
    assert tuple(out[0, 0]) == (0, 0, 255, 200)  # row 0 = bottom of the texture (t = 0)
    assert tuple(out[1, 2]) == (255, 0, 0, 100)
    assert t._is_rgba
    up = Texture2D(T.BASE_LEVEL, T.RGBA, 3, 2)
    up.set_image(0, ImageComponent2D(ImageComponent.FORMAT_RGBA, pixels, y_up=True))
    assert tuple(up._level0_rgba()[0, 0]) == (255, 0, 0, 100)  # y-up data is taken as bottom-first
    rgb = Texture2D(T.BASE_LEVEL, T.RGB, 3, 2)
    rgb.set_image(0, ImageComponent2D(ImageComponent.FORMAT_RGBA, pixels))
    assert tuple(rgb._level0_rgba()[0, 0]) == (0, 0, 255, 255) and not rgb._is_rgba
    grey = np.array([[10, 20, 30], [40, 50, 60]], np.uint8)
    for fmt, expect in [
        (T.LUMINANCE, (40, 40, 40, 255)),
        (T.INTENSITY, (40, 40, 40, 40)),
        (T.ALPHA, (255, 255, 255, 40)),
        (T.LUMINANCE_ALPHA, (40, 40, 40, 255)),
        (T.RGBA, (40, 40, 40, 255)),
    ]:
        tex = Texture2D(T.BASE_LEVEL, fmt, 3, 2)
        tex.set_image(0, ImageComponent2D(ImageComponent.FORMAT_CHANNEL8, grey))
        assert tuple(tex._level0_rgba()[0, 0]) == expect, fmt
    la = Texture2D(T.BASE_LEVEL, T.LUMINANCE_ALPHA, 3, 2)
    la.set_image(0, ImageComponent2D(ImageComponent.FORMAT_RGBA, pixels))
    assert tuple(la._level0_rgba()[1, 0]) == (255, 255, 255, 100)  # L from R, A from A


def test_level_rgba_of_a_by_reference_image_follows_in_place_edits():
    image = Image.new("P", (2, 2))
    image.putpalette([0, 0, 0, 255, 0, 0] + [0] * 762)
    comp = ImageComponent2D(ImageComponent.FORMAT_RGB, image, by_reference=True)
    t = Texture2D(T.BASE_LEVEL, T.RGB, 2, 2)
    t.set_image(0, comp)
    assert tuple(t._level0_rgba()[1, 0]) == (0, 0, 0, 255)
    image.putpixel((0, 0), 1)  # top-left becomes palette red
    assert tuple(t._level0_rgba()[1, 0]) == (255, 0, 0, 255)
    empty = Texture2D(T.BASE_LEVEL, T.RGB, 2, 2)
    empty.set_image(0, ImageComponent2D(ImageComponent.FORMAT_RGB, 2, 2))  # sized, no pixels
    assert empty._level0_rgba() is None and not empty._is_complete()


def test_cache_key_changes_with_the_texture_and_its_images():
    t = Texture2D(T.BASE_LEVEL, T.RGB, 2, 2)
    image = ic(2, 2)
    t.set_image(0, image)
    k1 = t._cache_key()
    image.set(np.ones((2, 2, 4), np.uint8))
    k2 = t._cache_key()
    t.set_enable(False)
    assert len({k1, k2, t._cache_key()}) == 3


# -- Texture capabilities (live / compiled) -------------------------------------------------------

TEXTURE_GETTERS = [
    ("get_enable", (), T.ALLOW_ENABLE_READ),
    ("get_boundary_mode_s", (), T.ALLOW_BOUNDARY_MODE_READ),
    ("get_boundary_mode_t", (), T.ALLOW_BOUNDARY_MODE_READ),
    ("get_min_filter", (), T.ALLOW_FILTER_READ),
    ("get_mag_filter", (), T.ALLOW_FILTER_READ),
    ("get_image", (0,), T.ALLOW_IMAGE_READ),
    ("get_images", (), T.ALLOW_IMAGE_READ),
    ("get_mip_map_mode", (), T.ALLOW_MIPMAP_MODE_READ),
    ("get_boundary_color", (), T.ALLOW_BOUNDARY_COLOR_READ),
    ("get_width", (), T.ALLOW_SIZE_READ),
    ("get_height", (), T.ALLOW_SIZE_READ),
    ("get_boundary_width", (), T.ALLOW_SIZE_READ),
    ("num_mip_map_levels", (), T.ALLOW_SIZE_READ),
    ("get_format", (), T.ALLOW_FORMAT_READ),
    ("get_base_level", (), T.ALLOW_LOD_RANGE_READ),
    ("get_maximum_level", (), T.ALLOW_LOD_RANGE_READ),
    ("get_minimum_lod", (), T.ALLOW_LOD_RANGE_READ),
    ("get_maximum_lod", (), T.ALLOW_LOD_RANGE_READ),
    ("get_lod_offset", (), T.ALLOW_LOD_RANGE_READ),
    ("get_anisotropic_filter_mode", (), T.ALLOW_ANISOTROPIC_FILTER_READ),
    ("get_anisotropic_filter_degree", (), T.ALLOW_ANISOTROPIC_FILTER_READ),
    ("get_sharpen_texture_func_points_count", (), T.ALLOW_SHARPEN_TEXTURE_READ),
    ("get_sharpen_texture_func", (), T.ALLOW_SHARPEN_TEXTURE_READ),
    ("get_filter4_func_points_count", (), T.ALLOW_FILTER4_READ),
    ("get_filter4_func", (), T.ALLOW_FILTER4_READ),
    ("get_detail_image", (), Texture2D.ALLOW_DETAIL_TEXTURE_READ),
    ("get_detail_texture_mode", (), Texture2D.ALLOW_DETAIL_TEXTURE_READ),
    ("get_detail_texture_level", (), Texture2D.ALLOW_DETAIL_TEXTURE_READ),
]


@pytest.mark.parametrize("freeze", [lambda o: _change_live(o, +1), _mark_compiled], ids=["live", "compiled"])
@pytest.mark.parametrize("name, args, bit", TEXTURE_GETTERS, ids=[g[0] for g in TEXTURE_GETTERS])
def test_texture_getters_need_their_read_bit(freeze, name, args, bit):
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 4, 4)
    t.set_images([ic(4, 4), ic(2, 2), ic(1, 1)])
    freeze(t)
    getattr(t, name)(*args)  # READ bits are set by default
    other = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 4, 4)
    other.clear_capability(bit)
    freeze(other)
    with pytest.raises(CapabilityNotSetException, match=type(other).__name__):
        getattr(other, name)(*args)


GUARDED_SETTERS = [
    ("set_enable", (False,), T.ALLOW_ENABLE_WRITE),
    ("set_image", (0, None), T.ALLOW_IMAGE_WRITE),
    ("set_images", ([None, None, None],), T.ALLOW_IMAGE_WRITE),
    ("set_base_level", (0,), T.ALLOW_LOD_RANGE_WRITE),
    ("set_maximum_level", (1,), T.ALLOW_LOD_RANGE_WRITE),
    ("set_minimum_lod", (-1,), T.ALLOW_LOD_RANGE_WRITE),
    ("set_maximum_lod", (1,), T.ALLOW_LOD_RANGE_WRITE),
    ("set_lod_offset", (1, 1, 1), T.ALLOW_LOD_RANGE_WRITE),
]
FIXED_SETTERS = [
    ("set_boundary_mode_s", (T.CLAMP,)),
    ("set_boundary_mode_t", (T.CLAMP,)),
    ("set_min_filter", (T.BASE_LEVEL_LINEAR,)),
    ("set_mag_filter", (T.BASE_LEVEL_LINEAR,)),
    ("set_mip_map_mode", (T.BASE_LEVEL,)),
    ("set_boundary_color", (1, 1, 1, 1)),
    ("set_anisotropic_filter_mode", (T.ANISOTROPIC_SINGLE_VALUE,)),
    ("set_anisotropic_filter_degree", (2,)),
    ("set_sharpen_texture_func", (None, None)),
    ("set_filter4_func", ([1, 1, 1, 1],)),
    ("set_detail_image", (None,)),
    ("set_detail_texture_mode", (Texture2D.DETAIL_ADD,)),
    ("set_detail_texture_level", (1,)),
    ("set_detail_texture_func", (None, None)),
]


@pytest.mark.parametrize("freeze", [lambda o: _change_live(o, +1), _mark_compiled], ids=["live", "compiled"])
@pytest.mark.parametrize("name, args, bit", GUARDED_SETTERS, ids=[s[0] for s in GUARDED_SETTERS])
def test_texture_guarded_setters_need_their_write_bit(freeze, name, args, bit):
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 4, 4)
    freeze(t)
    with pytest.raises(CapabilityNotSetException, match=T.capability_name(bit)):
        getattr(t, name)(*args)
    allowed = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 4, 4)
    allowed.set_capability(bit)
    freeze(allowed)
    getattr(allowed, name)(*args)


@pytest.mark.parametrize("freeze", [lambda o: _change_live(o, +1), _mark_compiled], ids=["live", "compiled"])
@pytest.mark.parametrize("name, args", FIXED_SETTERS, ids=[s[0] for s in FIXED_SETTERS])
def test_texture_fixed_setters_refuse_live_or_compiled(freeze, name, args):
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 4, 4)
    getattr(t, name)(*args)  # fine before
    for bit in range(16):
        t.set_capability(bit)
    freeze(t)
    with pytest.raises(RestrictedAccessException, match="live or compiled"):
        getattr(t, name)(*args)


def test_texture_images_go_live_with_the_texture():
    t = Texture2D(T.MULTI_LEVEL_MIPMAP, T.RGB, 2, 2)
    a, b, c = ic(2, 2), ic(1, 1), ic(1, 1)
    t.set_images([a, b])
    t.set_capability(T.ALLOW_IMAGE_WRITE)
    _change_live(t, +1)
    assert a.is_live() and b.is_live()
    t.set_image(1, c)
    assert c.is_live() and not b.is_live()
    with pytest.raises(CapabilityNotSetException):
        a.set(np.zeros((2, 2, 4), np.uint8))  # a live image obeys its own bits
    _change_live(t, -1)
    assert not (a.is_live() or c.is_live())
    d = Texture2D(T.BASE_LEVEL, T.RGB, 2, 2)
    d.set_image(0, a)
    _mark_compiled(d)
    assert a.is_compiled()


def test_live_texture_refuses_an_off_screen_buffer():
    t = Texture2D(T.BASE_LEVEL, T.RGB, 2, 2)
    t.set_capability(T.ALLOW_IMAGE_WRITE)
    _change_live(t, +1)
    buffer = ic(2, 2)
    buffer._used_by_off_screen = True
    with pytest.raises(IllegalSharingException, match="off-screen"):
        t.set_image(0, buffer)


# -- TextureAttributes ----------------------------------------------------------------------------


def test_texture_attributes_defaults():
    a = TextureAttributes()
    assert a.get_texture_mode() == TextureAttributes.REPLACE
    assert tuple(a.get_texture_blend_color()) == (0.0, 0.0, 0.0, 0.0)
    assert a.get_texture_transform() == Transform3D()
    assert a.get_perspective_correction_mode() == TextureAttributes.NICEST
    assert a.get_texture_color_table() is None
    assert (a.get_num_texture_color_table_components(), a.get_texture_color_table_size()) == (0, 0)
    assert (a.get_combine_rgb_mode(), a.get_combine_alpha_mode()) == (1, 1)  # COMBINE_MODULATE
    src = [TextureAttributes.COMBINE_TEXTURE_COLOR, TextureAttributes.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE,
           TextureAttributes.COMBINE_CONSTANT_COLOR]  # fmt: skip
    assert [a.get_combine_rgb_source(i) for i in range(3)] == src
    assert [a.get_combine_alpha_source(i) for i in range(3)] == src
    assert [a.get_combine_rgb_function(i) for i in range(3)] == [TextureAttributes.COMBINE_SRC_COLOR] * 3
    assert [a.get_combine_alpha_function(i) for i in range(3)] == [TextureAttributes.COMBINE_SRC_ALPHA] * 3
    assert (a.get_combine_rgb_scale(), a.get_combine_alpha_scale()) == (1, 1)


def test_texture_attributes_constructor_and_copies():
    t = Transform3D()
    t.set_scale(2.0)
    a = TextureAttributes(TextureAttributes.BLEND, t, Color4f(0.5, 0.25, 0.125, 1), TextureAttributes.FASTEST)
    assert a.get_texture_mode() == TextureAttributes.BLEND
    assert tuple(a.get_texture_blend_color()) == (0.5, 0.25, 0.125, 1.0)
    assert a.get_perspective_correction_mode() == TextureAttributes.FASTEST
    t.set_translation(Vector3d(1, 2, 3))  # the stored transform is a copy
    assert a.get_texture_transform().get_scale() == 2.0
    out = Transform3D()
    assert a.get_texture_transform(out) is out and out.get_scale() == 2.0
    out.set_identity()
    assert a.get_texture_transform().get_scale() == 2.0
    k = TextureAttributes(
        texture_mode=TextureAttributes.DECAL,
        texture_transform=Transform3D(),
        texture_blend_color=(1, 1, 1, 1),
        perspective_correction_mode=TextureAttributes.NICEST,
    )
    assert k.get_texture_mode() == TextureAttributes.DECAL
    with pytest.raises(IllegalArgumentException):
        TextureAttributes(1, Transform3D(), Color4f(), TextureAttributes.NICEST)
    with pytest.raises(IllegalArgumentException):
        TextureAttributes(TextureAttributes.MODULATE, Transform3D(), Color4f(), 2)
    with pytest.raises(TypeError):
        TextureAttributes(TextureAttributes.MODULATE, None, Color4f(), TextureAttributes.NICEST)
    with pytest.raises(TypeError):
        TextureAttributes(TextureAttributes.MODULATE)


def test_texture_attributes_validation():
    a = TextureAttributes()
    for mode in (2, 3, 4, 5, 6):
        a.set_texture_mode(mode)
        assert a.get_texture_mode() == mode
    for bad in (0, 1, 7):
        with pytest.raises(IllegalArgumentException):
            a.set_texture_mode(bad)
    with pytest.raises(IllegalArgumentException):
        a.set_perspective_correction_mode(2)
    a.set_texture_blend_color(0.1, 0.2, 0.3, 0.4)
    c = Color4f()
    assert a.get_texture_blend_color(c) is c and tuple(c) == tuple(map(f32, (0.1, 0.2, 0.3, 0.4)))
    with pytest.raises(TypeError):
        a.set_texture_transform([1] * 16)
    a.set_combine_rgb_mode(TextureAttributes.COMBINE_DOT3)
    a.set_combine_alpha_mode(TextureAttributes.COMBINE_ADD)
    with pytest.raises(IllegalArgumentException):
        a.set_combine_rgb_mode(7)
    a.set_combine_rgb_source(2, TextureAttributes.COMBINE_OBJECT_COLOR)
    assert a.get_combine_rgb_source(2) == 0
    with pytest.raises(IndexError):
        a.set_combine_rgb_source(3, 0)
    with pytest.raises(IndexError):
        a.get_combine_alpha_source(-1)
    with pytest.raises(IllegalArgumentException):
        a.set_combine_alpha_source(0, 4)
    a.set_combine_rgb_function(1, TextureAttributes.COMBINE_ONE_MINUS_SRC_ALPHA)
    assert a.get_combine_rgb_function(1) == 3
    with pytest.raises(IllegalArgumentException):
        a.set_combine_rgb_function(0, 4)
    with pytest.raises(IllegalArgumentException):
        a.set_combine_alpha_function(0, TextureAttributes.COMBINE_SRC_COLOR)  # alpha takes only *_ALPHA
    a.set_combine_alpha_function(0, TextureAttributes.COMBINE_ONE_MINUS_SRC_ALPHA)
    for scale in (1, 2, 4):
        a.set_combine_rgb_scale(scale)
        a.set_combine_alpha_scale(scale)
    with pytest.raises(IllegalArgumentException):
        a.set_combine_rgb_scale(3)


def test_texture_color_table():
    a = TextureAttributes()
    a.set_texture_color_table([[0, 1], [2, 3], [4, 5], [6, 7]])
    assert (a.get_num_texture_color_table_components(), a.get_texture_color_table_size()) == (4, 2)
    assert a.get_texture_color_table() == [[0, 1], [2, 3], [4, 5], [6, 7]]
    out = [[0, 0] for _ in range(4)]
    assert a.get_texture_color_table(out) is out and out[3] == [6, 7]
    for bad in ([[0, 1], [2, 3]], [[0, 1, 2], [0, 1, 2], [0, 1, 2]], [[0, 1], [2, 3], [4]], [[], [], []]):
        with pytest.raises(IllegalArgumentException):
            a.set_texture_color_table(bad)
    a.set_texture_color_table(None)
    assert a.get_texture_color_table() is None and a.get_texture_color_table_size() == 0


ATTR_ACCESS = [
    ("get_texture_mode", (), 0), ("set_texture_mode", (2,), 1),
    ("get_perspective_correction_mode", (), 0), ("set_perspective_correction_mode", (0,), 1),
    ("get_texture_blend_color", (), 2), ("set_texture_blend_color", (1, 1, 1, 1), 3),
    ("get_texture_transform", (), 4), ("set_texture_transform", (Transform3D(),), 5),
    ("get_texture_color_table", (), 6), ("set_texture_color_table", (None,), 7),
    ("get_combine_rgb_mode", (), 8), ("set_combine_rgb_mode", (0,), 9),
    ("get_combine_alpha_mode", (), 8), ("set_combine_alpha_mode", (0,), 9),
    ("get_combine_rgb_source", (0,), 8), ("set_combine_rgb_source", (0, 0), 9),
    ("get_combine_alpha_source", (0,), 8), ("set_combine_alpha_source", (0, 0), 9),
    ("get_combine_rgb_function", (0,), 8), ("set_combine_rgb_function", (0, 0), 9),
    ("get_combine_alpha_function", (0,), 8), ("set_combine_alpha_function", (0, 2), 9),
    ("get_combine_rgb_scale", (), 8), ("set_combine_rgb_scale", (2,), 9),
    ("get_combine_alpha_scale", (), 8), ("set_combine_alpha_scale", (2,), 9),
]  # fmt: skip


@pytest.mark.parametrize("name, args, bit", ATTR_ACCESS, ids=[a[0] for a in ATTR_ACCESS])
def test_texture_attributes_capabilities(name, args, bit):
    a = TextureAttributes()
    a.set_capability(bit)
    _change_live(a, +1)
    getattr(a, name)(*args)
    b = TextureAttributes()
    b.clear_capability(bit)
    _mark_compiled(b)
    with pytest.raises(CapabilityNotSetException):
        getattr(b, name)(*args)
    assert b.get_num_texture_color_table_components() == 0  # no capability needed, as in Java3D


# -- TexCoordGeneration ---------------------------------------------------------------------------


def test_texcoord_generation_defaults_and_constructors():
    G = TexCoordGeneration
    g = G()
    assert g.get_enable() is True and g.get_gen_mode() == G.OBJECT_LINEAR
    assert g.get_format() == G.TEXTURE_COORDINATE_2
    assert tuple(g.get_plane_s()) == (1, 0, 0, 0) and tuple(g.get_plane_t()) == (0, 1, 0, 0)
    assert tuple(g.get_plane_r()) == (0, 0, 0, 0) and tuple(g.get_plane_q()) == (0, 0, 0, 0)
    assert isinstance(g.get_plane_s(), Vector4f)
    g2 = G(G.SPHERE_MAP, G.TEXTURE_COORDINATE_3)
    assert (g2.get_gen_mode(), g2.get_format()) == (G.SPHERE_MAP, G.TEXTURE_COORDINATE_3)
    assert tuple(g2.get_plane_s()) == (1, 0, 0, 0)
    planes = [Vector4f(1, 2, 3, 4), (5, 6, 7, 8), [9, 10, 11, 12], np.array([0.1, 0, 0, 1])]
    for n in range(1, 5):
        g3 = G(G.EYE_LINEAR, G.TEXTURE_COORDINATE_4, *planes[:n])
        got = [tuple(p) for p in (g3.get_plane_s(), g3.get_plane_t(), g3.get_plane_r(), g3.get_plane_q())]
        defaults = [(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 0, 0), (0, 0, 0, 0)]
        expected = [tuple(map(f32, p)) for p in planes[:n]] + defaults[n:]
        assert got == expected
    k = G(gen_mode=G.NORMAL_MAP, format=G.TEXTURE_COORDINATE_3, plane_q=(0, 0, 1, 0))
    assert k.get_gen_mode() == G.NORMAL_MAP and tuple(k.get_plane_q()) == (0, 0, 1, 0)
    out = Vector4f()
    assert k.get_plane_q(out) is out and tuple(out) == (0, 0, 1, 0)
    out.x = 5
    assert tuple(k.get_plane_q()) == (0, 0, 1, 0)
    with pytest.raises(TypeError):
        G(G.OBJECT_LINEAR)
    with pytest.raises(TypeError):
        G(format=G.TEXTURE_COORDINATE_2)


def test_texcoord_generation_validation():
    G = TexCoordGeneration
    for bad in (-1, 5):
        with pytest.raises(IllegalArgumentException):
            G(bad, G.TEXTURE_COORDINATE_2)
        with pytest.raises(IllegalArgumentException):
            G().set_gen_mode(bad)
    with pytest.raises(IllegalArgumentException):
        G(G.OBJECT_LINEAR, 3)
    with pytest.raises(IllegalArgumentException):
        G().set_format(3)
    g = G()
    for mode in range(5):
        g.set_gen_mode(mode)
        assert g.get_gen_mode() == mode
    g.set_plane_r((0.1, 0.2, 0.3, 0.4))
    assert tuple(g.get_plane_r()) == tuple(map(f32, (0.1, 0.2, 0.3, 0.4)))
    with pytest.raises(ValueError):
        g.set_plane_s((1, 2, 3))
    g.set_enable(False)
    assert g.get_enable() is False


def test_texcoord_generation_capabilities():
    G = TexCoordGeneration
    g = G()
    _change_live(g, +1)
    g.get_enable(), g.get_format(), g.get_gen_mode(), g.get_plane_t()
    with pytest.raises(CapabilityNotSetException):
        g.set_enable(False)
    with pytest.raises(CapabilityNotSetException):
        g.set_plane_s((1, 0, 0, 0))
    with pytest.raises(RestrictedAccessException):
        g.set_gen_mode(G.EYE_LINEAR)
    with pytest.raises(RestrictedAccessException):
        g.set_format(G.TEXTURE_COORDINATE_3)
    h = G()
    h.set_capability(G.ALLOW_ENABLE_WRITE)
    h.set_capability(G.ALLOW_PLANE_WRITE)
    for bit in (G.ALLOW_ENABLE_READ, G.ALLOW_FORMAT_READ, G.ALLOW_MODE_READ, G.ALLOW_PLANE_READ):
        h.clear_capability(bit)
    _mark_compiled(h)
    h.set_enable(False)
    h.set_plane_q((0, 0, 0, 1))
    for getter in (h.get_enable, h.get_format, h.get_gen_mode, h.get_plane_s, h.get_plane_q):
        with pytest.raises(CapabilityNotSetException):
            getter()


# -- TextureUnitState -----------------------------------------------------------------------------


def test_texture_unit_state():
    u = TextureUnitState()
    assert (u.get_texture(), u.get_texture_attributes(), u.get_tex_coord_generation()) == (None, None, None)
    tex, attrs, gen = sized(), TextureAttributes(), TexCoordGeneration()
    v = TextureUnitState(tex, attrs, gen)
    assert (v.get_texture(), v.get_texture_attributes(), v.get_tex_coord_generation()) == (tex, attrs, gen)
    u.set(tex, None, gen)
    assert u.get_texture() is tex and u.get_texture_attributes() is None
    u.set_texture_attributes(attrs)
    u.set_texture(None)
    assert u.get_texture() is None and u.get_texture_attributes() is attrs
    with pytest.raises(TypeError):
        u.set_texture(attrs)
    with pytest.raises(TypeError):
        u.set(tex, gen, attrs)
    with pytest.raises(TypeError):
        TextureUnitState(tex, attrs)


def test_texture_unit_state_live_and_capabilities():
    image = ic(8, 8)
    tex = sized()
    tex.set_image(0, image)
    attrs, gen = TextureAttributes(), TexCoordGeneration()
    u = TextureUnitState(tex, attrs, gen)
    _change_live(u, +1)
    assert tex.is_live() and image.is_live() and attrs.is_live() and gen.is_live()
    assert u.get_texture() is tex
    for call in (
        lambda: u.set_texture(None),
        lambda: u.set(None, None, None),
        lambda: u.set_texture_attributes(None),
        lambda: u.set_tex_coord_generation(None),
    ):
        with pytest.raises(CapabilityNotSetException, match="ALLOW_STATE_WRITE"):
            call()
    w = TextureUnitState(tex, None, None)
    w.set_capability(TextureUnitState.ALLOW_STATE_WRITE)
    w.clear_capability(TextureUnitState.ALLOW_STATE_READ)
    _change_live(w, +1)
    new_tex = sized()
    w.set_texture(new_tex)
    assert new_tex.is_live()
    _change_live(u, -1)
    assert not tex.is_live()  # only u had it live
    with pytest.raises(CapabilityNotSetException, match="ALLOW_STATE_READ"):
        w.get_texture()


# -- Appearance texture slots ---------------------------------------------------------------------


def test_appearance_texture_slot_defaults_and_setters():
    ap = Appearance()
    assert ap.get_texture() is None and ap.get_texture_attributes() is None
    assert ap.get_tex_coord_generation() is None
    assert ap.get_texture_unit_state() is None and ap.get_texture_unit_count() == 0
    tex, attrs, gen = sized(), TextureAttributes(), TexCoordGeneration()
    ap.set_texture(tex)
    ap.set_texture_attributes(attrs)
    ap.set_tex_coord_generation(gen)
    assert (ap.texture, ap.texture_attributes, ap.tex_coord_generation) == (tex, attrs, gen)
    assert ap.getTexture() is tex and ap.getTexCoordGeneration() is gen and ap.getTextureAttributes() is attrs
    wrong_types = (
        (ap.set_texture, attrs),
        (ap.set_texture_attributes, tex),
        (ap.set_tex_coord_generation, Material()),
    )
    for setter, wrong in wrong_types:
        with pytest.raises(TypeError):
            setter(wrong)
    k = Appearance(texture=tex, texture_attributes=attrs, material=Material())
    assert k.get_texture() is tex and k.get_texture_attributes() is attrs


def test_appearance_texture_components_go_live_and_obey_bits(make_live):
    from scenegraph import Shape3D

    image = ic(8, 8)
    tex = sized()
    tex.set_image(0, image)
    attrs, gen = TextureAttributes(), TexCoordGeneration()
    ap = Appearance(texture=tex, texture_attributes=attrs, tex_coord_generation=gen)
    ap.set_capability(Appearance.ALLOW_TEXTURE_WRITE)
    make_live(Shape3D(None, ap))
    assert all(c.is_live() for c in (ap, tex, image, attrs, gen))
    assert ap.get_texture() is tex  # READ bits set by default
    with pytest.raises(CapabilityNotSetException):
        tex.set_enable(False)  # the live texture obeys its own bits
    with pytest.raises(RestrictedAccessException):
        tex.set_min_filter(T.BASE_LEVEL_LINEAR)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_TEXTURE_ATTRIBUTES_WRITE"):
        ap.set_texture_attributes(None)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_TEXGEN_WRITE"):
        ap.set_tex_coord_generation(None)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_TEXTURE_UNIT_STATE_WRITE"):
        ap.set_texture_unit_state([TextureUnitState()])
    other = sized()
    ap.set_texture(other)
    assert other.is_live() and not tex.is_live() and not image.is_live()
    tex2 = sized()
    ap2 = Appearance(texture=tex2)
    for bit in (
        Appearance.ALLOW_TEXTURE_READ,
        Appearance.ALLOW_TEXGEN_READ,
        Appearance.ALLOW_TEXTURE_ATTRIBUTES_READ,
        Appearance.ALLOW_TEXTURE_UNIT_STATE_READ,
    ):
        ap2.clear_capability(bit)
    _mark_compiled(ap2)
    assert tex2.is_compiled()
    for getter in (ap2.get_texture, ap2.get_tex_coord_generation, ap2.get_texture_attributes,
                   ap2.get_texture_unit_state, ap2.get_texture_unit_count):  # fmt: skip
        with pytest.raises(CapabilityNotSetException):
            getter()


def test_appearance_texture_unit_state_array():
    ap = Appearance()
    u0, u1 = TextureUnitState(sized(), None, None), TextureUnitState()
    units = [u0, None, u1]
    ap.set_texture_unit_state(units)
    units.append(u0)  # a shallow copy was stored
    assert ap.get_texture_unit_count() == 3 and ap.get_texture_unit_state() == [u0, None, u1]
    got = ap.get_texture_unit_state()
    got[0] = None
    assert ap.get_texture_unit_state(0) is u0 and ap.get_texture_unit_state(1) is None
    ap.set_texture_unit_state(1, u1)
    assert ap.get_texture_unit_state() == [u0, u1, u1] and ap.texture_unit_state == [u0, u1, u1]
    with pytest.raises(IndexError):
        ap.set_texture_unit_state(3, u0)
    with pytest.raises(IndexError):
        ap.get_texture_unit_state(-1)
    with pytest.raises(TypeError):
        ap.set_texture_unit_state([sized()])
    with pytest.raises(IllegalStateException):
        ap.set_texture(sized())  # single-unit slots and the array do not mix
    ap.set_texture(None)  # null is fine
    ap.set_texture_unit_state([])
    assert ap.get_texture_unit_count() == 0 and ap.get_texture_unit_state() == []
    ap.set_texture_unit_state(None)
    assert ap.get_texture_unit_state() is None
    with pytest.raises(IndexError):
        ap.set_texture_unit_state(0, u0)
    with pytest.raises(IndexError):
        ap.get_texture_unit_state(0)
    ap.set_tex_coord_generation(TexCoordGeneration())
    with pytest.raises(IllegalStateException, match="tex_coord_generation"):
        ap.set_texture_unit_state([u0])
    assert Appearance(texture_unit_state=[u0]).get_texture_unit_count() == 1


def test_appearance_texture_unit_states_go_live():
    tex = sized()
    u = TextureUnitState(tex, TextureAttributes(), None)
    v = TextureUnitState()
    ap = Appearance()
    ap.set_texture_unit_state([u, u, None])  # the same unit state twice
    ap.set_capability(Appearance.ALLOW_TEXTURE_UNIT_STATE_WRITE)
    _change_live(ap, +1)
    assert u.is_live() and tex.is_live() and u.get_texture_attributes().is_live()
    ap.set_texture_unit_state(0, v)
    assert v.is_live() and u.is_live()  # still referenced by unit 1
    ap.set_texture_unit_state([v])
    assert not u.is_live() and not tex.is_live() and v.is_live()
    _change_live(ap, -1)
    assert not v.is_live()
    ap.set_texture_unit_state([u])
    _mark_compiled(ap)
    assert u.is_compiled() and tex.is_compiled()


def test_java_names_of_the_texture_api():
    pairs = [
        (Texture2D, "setMipMapMode", "set_mip_map_mode"),
        (Texture2D, "numMipMapLevels", "num_mip_map_levels"),
        (Texture2D, "setBoundaryModeS", "set_boundary_mode_s"),
        (Texture2D, "getBoundaryColor", "get_boundary_color"),
        (Texture2D, "setMinimumLOD", "set_minimum_lod"),
        (Texture2D, "getMaximumLOD", "get_maximum_lod"),
        (Texture2D, "getFilter4FuncPointsCount", "get_filter4_func_points_count"),
        (TextureAttributes, "setTextureBlendColor", "set_texture_blend_color"),
        (TextureAttributes, "getNumTextureColorTableComponents", "get_num_texture_color_table_components"),
        (TexCoordGeneration, "setPlaneS", "set_plane_s"),
        (TexCoordGeneration, "getGenMode", "get_gen_mode"),
        (TextureUnitState, "getTexCoordGeneration", "get_tex_coord_generation"),
        (Appearance, "setTextureUnitState", "set_texture_unit_state"),
        (Appearance, "getTextureUnitCount", "get_texture_unit_count"),
        (Appearance, "setTexCoordGeneration", "set_tex_coord_generation"),
        (TextureLoader, "getTexture", "get_texture"),
        (TextureLoader, "getScaledImage", "get_scaled_image"),
    ]
    for cls, java, python in pairs:
        assert getattr(getattr(cls, java), "_alias_of", None) == python, f"{cls.__name__}.{java}"


# -- TextureLoader --------------------------------------------------------------------------------


def test_closest_power_of_two_rounds_ties_up():
    table = {1: 1, 2: 2, 3: 4, 5: 4, 6: 8, 10: 8, 12: 16, 256: 256, 300: 256, 384: 512, 383: 256}
    assert {v: closest_power_of_2(v) for v in table} == table


def test_load_rgb_file_defaults():
    loader = TextureLoader(str(RGB_8), None)
    assert loader.get_format() == "RGB"  # chosen from the image, as Java does for TYPE_3BYTE_BGR
    tex = loader.get_texture()
    assert isinstance(tex, Texture2D) and loader.getTexture() is tex
    assert (tex.get_width(), tex.get_height(), tex.get_format()) == (8, 8, T.RGB)
    assert tex.get_mip_map_mode() == T.BASE_LEVEL and tex.num_mip_map_levels() == 1
    assert (tex.get_min_filter(), tex.get_mag_filter()) == (T.BASE_LEVEL_LINEAR, T.BASE_LEVEL_LINEAR)
    assert (tex.get_boundary_mode_s(), tex.get_boundary_mode_t(), tex.get_enable()) == (T.WRAP, T.WRAP, True)
    image = loader.get_image()
    assert loader.get_image() is image and image is not tex.get_image(0)
    assert (image.get_width(), image.get_height(), image.get_format()) == (8, 8, ImageComponent.FORMAT_RGB)
    assert not image.is_by_reference() and not image.is_y_up()
    rgba = tex._level0_rgba()
    assert rgba.shape == (8, 8, 4) and not tex._is_rgba and tex._is_complete()
    expected = file_pixels(RGB_8)[::-1]  # bottom row first
    assert np.array_equal(rgba[..., :3], expected) and (rgba[..., 3] == 255).all()
    assert tuple(rgba[0, 0, :3]) == (220, 10, 200) and tuple(rgba[7, 7, :3]) == (10, 220, 200)


def test_load_accepts_pathlib_and_java_argument_forms():
    L = TextureLoader
    for loader in (
        L(RGB_8),
        L(RGB_8, None, None),
        L(RGB_8, "RGB", None),
        L(RGB_8, L.Y_UP, None),
        L(RGB_8, "RGBA", L.Y_UP),
        L(RGB_8, "rgba", L.Y_UP, object()),
        L(RGB_8, format="LUMINANCE", flags=L.GENERATE_MIPMAP),
    ):
        assert loader.get_texture().get_width() == 8
    assert L(RGB_8, "RGBA", L.Y_UP).get_image().is_y_up()
    with pytest.raises(IllegalArgumentException, match="unknown format"):
        L(RGB_8, "RGB8")
    with pytest.raises(IllegalArgumentException, match="flag"):
        L(RGB_8, 0x10)
    with pytest.raises(TypeError):
        L(RGB_8, True)
    with pytest.raises(TypeError):
        L(RGB_8, "RGB", 0, None, None)
    with pytest.raises(TypeError):
        L(RGB_8, "RGB", format="RGBA")
    with pytest.raises(TypeError):
        L(None)
    with pytest.raises(TypeError):
        L(12)


def test_npot_file_is_rescaled_to_the_closest_power_of_two():
    loader = TextureLoader(RGBA_6x10, None)
    assert loader.get_format() == "RGBA"
    tex = loader.get_texture()
    assert (tex.get_width(), tex.get_height(), tex.get_format()) == (8, 8, T.RGBA)  # 6 -> 8, 10 -> 8
    image = loader.get_image()
    assert (image.get_width(), image.get_height()) == (6, 10)  # getImage() is not rescaled
    expected = np.asarray(Image.open(RGBA_6x10).resize((8, 8), Image.NEAREST))[::-1]
    assert np.array_equal(tex._level0_rgba(), expected) and tex._is_rgba


def test_allow_non_power_of_two_keeps_the_size():
    tex = TextureLoader(RGBA_6x10, TextureLoader.ALLOW_NON_POWER_OF_TWO, None).get_texture()
    assert (tex.get_width(), tex.get_height()) == (6, 10)
    assert np.array_equal(tex._level0_rgba(), file_pixels(RGBA_6x10)[::-1])
    assert tuple(tex._level0_rgba()[0, 5]) == (185, 205, 7, 70)  # bottom-right texel: row 9, column 5


def test_generate_mipmap_levels_and_sizes():
    loader = TextureLoader(RGB_8, TextureLoader.GENERATE_MIPMAP, None)
    tex = loader.get_texture()
    assert tex.get_mip_map_mode() == T.MULTI_LEVEL_MIPMAP and tex.num_mip_map_levels() == 4
    assert (tex.get_base_level(), tex.get_maximum_level()) == (0, 3)
    sizes = [(im.get_width(), im.get_height()) for im in tex.get_images()]
    assert sizes == [(8, 8), (4, 4), (2, 2), (1, 1)]
    assert (tex.get_min_filter(), tex.get_mag_filter()) == (T.BASE_LEVEL_LINEAR, T.BASE_LEVEL_LINEAR)
    pixels = file_pixels(RGB_8)
    level1 = tex._level_rgba(1)[::-1, :, :3]  # back to top-first
    assert np.array_equal(level1, pixels[1::2, 1::2])  # nearest neighbour halving picks odd rows/columns
    level3 = tex._level_rgba(3)
    assert level3.shape == (1, 1, 4) and tex._is_complete()
    flags = TextureLoader.GENERATE_MIPMAP | TextureLoader.ALLOW_NON_POWER_OF_TWO
    npot = TextureLoader(RGBA_6x10, flags).get_texture()
    assert [(i.get_width(), i.get_height()) for i in npot.get_images()] == [(6, 10), (3, 5), (1, 2), (1, 1)]
    pot = TextureLoader(RGBA_6x10, TextureLoader.GENERATE_MIPMAP).get_texture()
    assert [(i.get_width(), i.get_height()) for i in pot.get_images()] == [(8, 8), (4, 4), (2, 2), (1, 1)]
    wide = TextureLoader(np.zeros((2, 16, 3), np.uint8), TextureLoader.GENERATE_MIPMAP).get_texture()
    sizes = [(i.get_width(), i.get_height()) for i in wide.get_images()]
    assert sizes == [(16, 2), (8, 1), (4, 1), (2, 1), (1, 1)]


def test_y_up_marks_the_images_and_does_not_flip_pixels():
    loader = TextureLoader(RGB_8, TextureLoader.Y_UP | TextureLoader.GENERATE_MIPMAP, None)
    tex = loader.get_texture()
    assert loader.get_image().is_y_up() and all(im.is_y_up() for im in tex.get_images())
    rgba = tex._level0_rgba()
    assert np.array_equal(rgba[..., :3], file_pixels(RGB_8))  # the file's top row is t = 0
    plain = TextureLoader(RGB_8).get_texture()._level0_rgba()
    assert np.array_equal(rgba, plain[::-1])


def test_by_reference_keeps_the_pil_image():
    pil = Image.open(RGB_8).convert("RGB")
    loader = TextureLoader(pil, TextureLoader.BY_REFERENCE | TextureLoader.GENERATE_MIPMAP)
    tex = loader.get_texture()
    assert loader.get_image().is_by_reference() and loader.get_image().get_image() is pil
    assert tex.get_image(0).get_image() is pil  # no rescale: level 0 shares the very image (as in Java)
    assert tex.get_image(1).get_image() is not pil and tex.get_image(1).is_by_reference()
    pil.putpixel((0, 7), (1, 2, 3))  # bottom-left pixel, edited in place
    assert tuple(tex._level0_rgba()[0, 0]) == (1, 2, 3, 255)
    copy = TextureLoader(pil)
    assert copy.get_image().get_image() is not pil and not copy.get_image().is_by_reference()
    assert copy.get_texture().get_image(0).get_image() is not pil
    from_file = TextureLoader(RGB_8, TextureLoader.BY_REFERENCE)
    assert from_file.get_texture().get_image(0).get_image() is from_file.get_image().get_image()


def test_rgb_versus_rgba_formats():
    as_rgb = TextureLoader(RGBA_6x10, "RGB", TextureLoader.ALLOW_NON_POWER_OF_TWO).get_texture()
    assert as_rgb.get_format() == T.RGB and as_rgb.get_image(0).get_format() == ImageComponent.FORMAT_RGB
    assert (as_rgb._level0_rgba()[..., 3] == 255).all() and not as_rgb._is_rgba
    as_rgba = TextureLoader(RGB_8, "RGBA").get_texture()
    assert as_rgba.get_format() == T.RGBA and as_rgba.get_image(0).get_format() == ImageComponent.FORMAT_RGBA
    assert (as_rgba._level0_rgba()[..., 3] == 255).all() and as_rgba._is_rgba
    keeps_alpha = TextureLoader(RGBA_6x10, "RGBA", TextureLoader.ALLOW_NON_POWER_OF_TWO).get_texture()
    assert tuple(keeps_alpha._level0_rgba()[9, 0]) == (5, 5, 7, 250)  # top-left texel, alpha kept
    formats = {
        "RGBA4": (ImageComponent.FORMAT_RGBA4, T.RGBA), "RGB5_A1": (ImageComponent.FORMAT_RGB5_A1, T.RGBA),
        "RGB4": (ImageComponent.FORMAT_RGB4, T.RGB), "RGB5": (ImageComponent.FORMAT_RGB5, T.RGB),
        "R3_G3_B2": (ImageComponent.FORMAT_R3_G3_B2, T.RGB),
        "LUM8_ALPHA8": (ImageComponent.FORMAT_LUM8_ALPHA8, T.LUMINANCE_ALPHA),
        "LUM4_ALPHA4": (ImageComponent.FORMAT_LUM4_ALPHA4, T.LUMINANCE_ALPHA),
        "LUMINANCE": (ImageComponent.FORMAT_CHANNEL8, T.LUMINANCE),
        "ALPHA": (ImageComponent.FORMAT_CHANNEL8, T.ALPHA),
        "INTENSITY": (ImageComponent.FORMAT_CHANNEL8, T.INTENSITY),
    }  # fmt: skip
    for name, (image_format, texture_format) in formats.items():
        tex = TextureLoader(RGB_8, name).get_texture()
        assert (tex.get_image(0).get_format(), tex.get_format()) == (image_format, texture_format), name
        assert tex._level0_rgba().shape == (8, 8, 4)


def test_format_is_chosen_from_the_image_like_java():
    grey = Image.new("L", (4, 4), 90)
    assert TextureLoader(grey).get_format() == "RGBA"  # TYPE_BYTE_GRAY -> RGBA in Java
    assert TextureLoader(Image.new("P", (4, 4))).get_format() == "RGBA"
    assert TextureLoader(Image.new("RGB", (4, 4))).get_format() == "RGB"
    assert TextureLoader(Image.new("CMYK", (4, 4))).get_format() == "RGB"
    wide = Image.fromarray(np.full((2, 2), 40000, np.uint16))
    assert tuple(TextureLoader(wide).get_texture()._level0_rgba()[0, 0]) == (156, 156, 156, 255)
    assert TextureLoader(np.zeros((4, 4, 3), np.uint8)).get_format() == "RGB"
    assert TextureLoader(np.zeros((4, 4, 4), np.uint8)).get_format() == "RGBA"
    assert TextureLoader(np.zeros((4, 4), np.uint8)).get_format() == "RGBA"
    with pytest.raises(TypeError):
        TextureLoader(np.zeros((4, 4, 3), np.float32))
    with pytest.raises(TypeError):
        TextureLoader(np.zeros((4, 4, 2), np.uint8))


def test_get_scaled_image():
    loader = TextureLoader(RGB_8)
    assert loader.get_scaled_image(8, 8) is loader.get_image()
    assert loader.get_scaled_image(1.0, 1.0) is loader.get_image()
    scaled = loader.get_scaled_image(16, 4)
    assert (scaled.get_width(), scaled.get_height()) == (16, 4)
    assert scaled.get_format() == ImageComponent.FORMAT_RGB
    by_factor = loader.get_scaled_image(2.0, 0.5)
    assert (by_factor.get_width(), by_factor.get_height()) == (16, 4)
    with pytest.raises(IllegalArgumentException):
        loader.get_scaled_image(0.01, 0.01)
    with pytest.raises(IllegalArgumentException):
        loader.get_scaled_image(0, 4)
    with pytest.raises(TypeError):
        loader.get_scaled_image("2", 2)


def test_texture_0_scene_checker(tmp_path):
    """SCENES.md texture_0: new TextureLoader(path, null).getTexture() of the 256x256 red/white checker."""
    rows, cols = np.indices((256, 256)) // 32
    red = (rows + cols) % 2 == 0  # the top-left square is red
    pixels = np.where(red[..., None], np.array([255, 0, 0], np.uint8), np.array([255, 255, 255], np.uint8))
    path = tmp_path / "checker.png"
    Image.fromarray(pixels.astype(np.uint8), "RGB").save(path)
    tex = TextureLoader(str(path), None).getTexture()
    assert (tex.getWidth(), tex.getHeight(), tex.getFormat()) == (256, 256, T.RGB)
    assert (tex.getMinFilter(), tex.getMagFilter()) == (T.BASE_LEVEL_LINEAR, T.BASE_LEVEL_LINEAR)
    assert (tex.getBoundaryModeS(), tex.getBoundaryModeT()) == (T.WRAP, T.WRAP)
    rgba = tex._level0_rgba()
    assert tuple(rgba[255, 0]) == (255, 0, 0, 255)  # t = 1, s = 0: the image's top-left (red)
    assert tuple(rgba[0, 0]) == (255, 255, 255, 255)  # t = 0: bottom-left square, white
    ap = Appearance()
    ap.setTexture(tex)
    ap.setTextureAttributes(TextureAttributes())
    assert ap.getTextureAttributes().getTextureMode() == TextureAttributes.REPLACE


# -- TextureLoader errors -------------------------------------------------------------------------


def _png_header(width, height):
    """A PNG with only IHDR and IEND: Pillow reads its size without any pixel data."""

    def chunk(kind, data):
        crc = struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
        return struct.pack(">I", len(data)) + kind + data + crc

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IEND", b"")


def test_missing_file(tmp_path):
    path = tmp_path / "nope" / "missing.png"
    with pytest.raises(ImageFileNotFoundError, match="missing.png") as info:
        TextureLoader(str(path), None)
    assert isinstance(info.value, FileNotFoundError) and isinstance(info.value, ImageException)
    assert info.value.filename == str(path)
    with pytest.raises(FileNotFoundError):
        TextureLoader("")


def test_directory(tmp_path):
    with pytest.raises(ImageFileError, match="directory") as info:
        TextureLoader(tmp_path, None)
    assert isinstance(info.value, OSError) and str(tmp_path) in str(info.value)


@pytest.mark.parametrize(
    "name, content",
    [
        ("text.png", b"this is not an image at all\n"),
        ("empty.png", b""),
        ("garbage.jpg", bytes(range(256)) * 4),
    ],
)
def test_unreadable_files(tmp_path, name, content):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(ImageFileError, match=name) as info:
        TextureLoader(str(path))
    assert isinstance(info.value, ImageException) and info.value.filename == str(path)


def test_truncated_file(tmp_path):
    noise = np.random.default_rng(1).integers(0, 256, (64, 64, 3), dtype=np.uint8)
    full = tmp_path / "full.png"
    Image.fromarray(noise).save(full)
    cut = tmp_path / "truncated.png"
    cut.write_bytes(full.read_bytes()[: full.stat().st_size // 2])
    with pytest.raises(ImageFileError, match="truncated.png"):
        TextureLoader(cut)


@pytest.mark.parametrize("width, height", [(20000, 1), (1, 16385), (9000, 9000), (100000, 100000)])
def test_absurdly_large_file_is_refused_before_decoding(tmp_path, width, height):
    path = tmp_path / f"huge_{width}x{height}.png"
    path.write_bytes(_png_header(width, height))
    with pytest.raises(ImageTooLargeError, match=path.name) as info:
        TextureLoader(path)
    assert isinstance(info.value, ValueError) and info.value.filename == str(path)
    assert "16384" in str(info.value)


def test_too_large_in_memory_images(monkeypatch):
    monkeypatch.setattr(tl_module, "MAX_IMAGE_SIDE", 4)
    with pytest.raises(ImageTooLargeError, match="PIL image 8x8"):
        TextureLoader(Image.new("RGB", (8, 8)))
    with pytest.raises(ImageTooLargeError, match="numpy array"):
        TextureLoader(np.zeros((8, 2, 3), np.uint8))
    monkeypatch.setattr(tl_module, "MAX_IMAGE_SIDE", 16384)
    with pytest.raises(ImageTooLargeError):
        TextureLoader(Image.new("RGB", (4, 4))).get_scaled_image(5000.0, 5000.0)


@pytest.mark.parametrize(
    "url",
    ["http://example.com/t.png", "https://x.org/t.png", "ftp://h/t.png", "file:///t.png", " HTTP://x/y"],
)
def test_urls_are_rejected_and_nothing_is_fetched(monkeypatch, url):
    import socket

    def no_network(*args, **kwargs):
        raise AssertionError("TextureLoader tried to use the network")

    monkeypatch.setattr(socket, "socket", no_network)
    monkeypatch.setattr(socket, "create_connection", no_network)
    with pytest.raises(ImageURLError, match="URL") as info:
        TextureLoader(url, None)
    assert isinstance(info.value, ValueError) and "never fetches" in str(info.value)


def test_import_scenegraph_does_not_import_pil():
    code = "import sys, scenegraph; scenegraph.TextureLoader; print('PIL' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False", out.stderr
