"""Appearance and its attribute components: defaults, constructors, validation, capabilities, sharing."""

import math

import numpy as np
import pytest

from scenegraph.exceptions import (
    CapabilityNotSetException,
    IllegalArgumentException,
    RestrictedAccessException,
)
from scenegraph.components.appearance import (
    Appearance,
    ColoringAttributes,
    LineAttributes,
    Material,
    PointAttributes,
    PolygonAttributes,
    RenderingAttributes,
    TransparencyAttributes,
)
from scenegraph.core.scene_graph_object import _change_live, _mark_compiled
from scenegraph.math.vecmath import Color3f, Color4f

ALL = [
    Appearance,
    Material,
    ColoringAttributes,
    TransparencyAttributes,
    PolygonAttributes,
    LineAttributes,
    PointAttributes,
    RenderingAttributes,
]


def rgb(color):
    return tuple(float(v) for v in (color.x, color.y, color.z))


def plain(value):
    """Comparable form of a getter's result (colours become float tuples)."""
    return rgb(value) if hasattr(value, "x") else value


# -- defaults (each Java3D class's constructor) -------------------------------------------------------------------


def test_appearance_defaults():
    app = Appearance()
    for stem in ("material", "coloring_attributes", "transparency_attributes", "rendering_attributes",
                 "polygon_attributes", "line_attributes", "point_attributes"):  # fmt: skip
        assert getattr(app, "get_" + stem)() is None
        assert getattr(app, stem) is None


def test_material_defaults():
    m = Material()
    assert m.get_lighting_enable() is True
    assert rgb(m.get_ambient_color()) == pytest.approx((0.2, 0.2, 0.2))
    assert rgb(m.get_emissive_color()) == (0.0, 0.0, 0.0)
    assert rgb(m.get_diffuse_color()) == (1.0, 1.0, 1.0)
    assert rgb(m.get_specular_color()) == (1.0, 1.0, 1.0)
    assert m.get_shininess() == 64.0
    assert m.get_color_target() == Material.DIFFUSE
    assert isinstance(m.get_diffuse_color(), Color3f)


def test_coloring_attributes_defaults():
    ca = ColoringAttributes()
    assert rgb(ca.get_color()) == (1.0, 1.0, 1.0)
    assert ca.get_shade_model() == ColoringAttributes.SHADE_GOURAUD


def test_transparency_attributes_defaults():
    ta = TransparencyAttributes()
    assert ta.get_transparency_mode() == TransparencyAttributes.NONE
    assert ta.get_transparency() == 0.0
    assert ta.get_src_blend_function() == TransparencyAttributes.BLEND_SRC_ALPHA
    assert ta.get_dst_blend_function() == TransparencyAttributes.BLEND_ONE_MINUS_SRC_ALPHA


def test_polygon_attributes_defaults():
    pa = PolygonAttributes()
    assert pa.get_cull_face() == PolygonAttributes.CULL_BACK
    assert pa.get_polygon_mode() == PolygonAttributes.POLYGON_FILL
    assert pa.get_back_face_normal_flip() is False
    assert pa.get_polygon_offset() == 0.0
    assert pa.get_polygon_offset_factor() == 0.0


def test_line_attributes_defaults():
    la = LineAttributes()
    assert la.get_line_width() == 1.0
    assert la.get_line_pattern() == LineAttributes.PATTERN_SOLID
    assert la.get_pattern_mask() == 0xFFFF
    assert la.get_pattern_scale_factor() == 1
    assert la.get_line_antialiasing_enable() is False


def test_point_attributes_defaults():
    pa = PointAttributes()
    assert pa.get_point_size() == 1.0
    assert pa.get_point_antialiasing_enable() is False


def test_rendering_attributes_defaults():
    ra = RenderingAttributes()
    assert ra.get_depth_buffer_enable() is True
    assert ra.get_depth_buffer_write_enable() is True
    assert ra.get_alpha_test_value() == 0.0
    assert ra.get_alpha_test_function() == RenderingAttributes.ALWAYS
    assert ra.get_depth_test_function() == RenderingAttributes.LESS_OR_EQUAL
    assert ra.get_visible() is True
    assert ra.get_ignore_vertex_colors() is False
    assert ra.get_raster_op_enable() is False
    assert ra.get_raster_op() == RenderingAttributes.ROP_COPY
    assert ra.get_stencil_enable() is False
    assert ra.get_stencil_op() == (RenderingAttributes.STENCIL_KEEP,) * 3
    assert ra.get_stencil_function() == (RenderingAttributes.ALWAYS, 0, ~0)
    assert ra.get_stencil_write_mask() == ~0


# -- constants and capability bits (Java3D's CapabilityBits) ----------------------------------------

BITS = {
    Appearance: dict(
        ALLOW_MATERIAL_READ=0, ALLOW_MATERIAL_WRITE=1, ALLOW_TEXTURE_READ=2, ALLOW_TEXTURE_WRITE=3,
        ALLOW_TEXGEN_READ=4, ALLOW_TEXGEN_WRITE=5, ALLOW_TEXTURE_ATTRIBUTES_READ=6,
        ALLOW_TEXTURE_ATTRIBUTES_WRITE=7, ALLOW_COLORING_ATTRIBUTES_READ=8, ALLOW_COLORING_ATTRIBUTES_WRITE=9,
        ALLOW_TRANSPARENCY_ATTRIBUTES_READ=10, ALLOW_TRANSPARENCY_ATTRIBUTES_WRITE=11,
        ALLOW_RENDERING_ATTRIBUTES_READ=12, ALLOW_RENDERING_ATTRIBUTES_WRITE=13,
        ALLOW_POLYGON_ATTRIBUTES_READ=14, ALLOW_POLYGON_ATTRIBUTES_WRITE=15, ALLOW_LINE_ATTRIBUTES_READ=16,
        ALLOW_LINE_ATTRIBUTES_WRITE=17, ALLOW_POINT_ATTRIBUTES_READ=18, ALLOW_POINT_ATTRIBUTES_WRITE=19,
        ALLOW_TEXTURE_UNIT_STATE_READ=20, ALLOW_TEXTURE_UNIT_STATE_WRITE=21,
        ALLOW_PBR_MATERIAL_READ=22, ALLOW_PBR_MATERIAL_WRITE=23,  # scenegraph's own (PBRMaterial: not Java3D)
    ),
    Material: dict(ALLOW_COMPONENT_READ=0, ALLOW_COMPONENT_WRITE=1),
    ColoringAttributes: dict(
        ALLOW_COLOR_READ=0, ALLOW_COLOR_WRITE=1, ALLOW_SHADE_MODEL_READ=2, ALLOW_SHADE_MODEL_WRITE=3
    ),
    TransparencyAttributes: dict(
        ALLOW_MODE_READ=0, ALLOW_MODE_WRITE=1, ALLOW_VALUE_READ=2, ALLOW_VALUE_WRITE=3,
        ALLOW_BLEND_FUNCTION_READ=4, ALLOW_BLEND_FUNCTION_WRITE=5,
    ),
    PolygonAttributes: dict(
        ALLOW_CULL_FACE_READ=0, ALLOW_CULL_FACE_WRITE=1, ALLOW_MODE_READ=2, ALLOW_MODE_WRITE=3,
        ALLOW_OFFSET_READ=4, ALLOW_OFFSET_WRITE=5, ALLOW_NORMAL_FLIP_READ=6, ALLOW_NORMAL_FLIP_WRITE=7,
    ),
    LineAttributes: dict(
        ALLOW_WIDTH_READ=0, ALLOW_WIDTH_WRITE=1, ALLOW_PATTERN_READ=2, ALLOW_PATTERN_WRITE=3,
        ALLOW_ANTIALIASING_READ=4, ALLOW_ANTIALIASING_WRITE=5,
    ),
    PointAttributes: dict(
        ALLOW_SIZE_READ=0, ALLOW_SIZE_WRITE=1, ALLOW_ANTIALIASING_READ=2, ALLOW_ANTIALIASING_WRITE=3
    ),
    RenderingAttributes: dict(
        ALLOW_ALPHA_TEST_VALUE_READ=0, ALLOW_ALPHA_TEST_VALUE_WRITE=1, ALLOW_ALPHA_TEST_FUNCTION_READ=2,
        ALLOW_ALPHA_TEST_FUNCTION_WRITE=3, ALLOW_DEPTH_ENABLE_READ=4, ALLOW_VISIBLE_READ=5,
        ALLOW_VISIBLE_WRITE=6, ALLOW_RASTER_OP_READ=7, ALLOW_RASTER_OP_WRITE=8,
        ALLOW_IGNORE_VERTEX_COLORS_READ=9, ALLOW_IGNORE_VERTEX_COLORS_WRITE=10, ALLOW_DEPTH_ENABLE_WRITE=11,
        ALLOW_DEPTH_TEST_FUNCTION_READ=12, ALLOW_DEPTH_TEST_FUNCTION_WRITE=13,
        ALLOW_STENCIL_ATTRIBUTES_READ=14, ALLOW_STENCIL_ATTRIBUTES_WRITE=15,
    ),
}  # fmt: skip


@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_capability_bit_values(cls):
    declared = {n: v for n, v in vars(cls).items() if n.startswith("ALLOW_")}
    assert declared == BITS[cls]


@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_default_read_bits_set_write_bits_clear(cls):
    obj = cls()
    for name, bit in BITS[cls].items():
        assert obj.get_capability(bit) is name.endswith("_READ"), name
    assert not any(obj.get_capability(b) for b in range(max(BITS[cls].values()) + 1, 64))


def test_enumerated_constants():
    assert (Material.AMBIENT, Material.EMISSIVE, Material.DIFFUSE, Material.SPECULAR,
            Material.AMBIENT_AND_DIFFUSE) == (0, 1, 2, 3, 4)  # fmt: skip
    CA = ColoringAttributes
    assert (CA.FASTEST, CA.NICEST, CA.SHADE_FLAT, CA.SHADE_GOURAUD) == (0, 1, 2, 3)
    TA = TransparencyAttributes
    assert (TA.FASTEST, TA.NICEST, TA.BLENDED, TA.SCREEN_DOOR, TA.NONE) == (0, 1, 2, 3, 4)
    blends = (TA.BLEND_ZERO, TA.BLEND_ONE, TA.BLEND_SRC_ALPHA, TA.BLEND_ONE_MINUS_SRC_ALPHA,
              TA.BLEND_DST_COLOR, TA.BLEND_ONE_MINUS_DST_COLOR, TA.BLEND_SRC_COLOR,
              TA.BLEND_ONE_MINUS_SRC_COLOR)  # fmt: skip
    assert blends == tuple(range(8))
    PA = PolygonAttributes
    assert (PA.POLYGON_POINT, PA.POLYGON_LINE, PA.POLYGON_FILL) == (0, 1, 2)
    assert (PA.CULL_NONE, PA.CULL_BACK, PA.CULL_FRONT) == (0, 1, 2)
    LA = LineAttributes
    assert (LA.PATTERN_SOLID, LA.PATTERN_DASH, LA.PATTERN_DOT, LA.PATTERN_DASH_DOT,
            LA.PATTERN_USER_DEFINED) == (0, 1, 2, 3, 4)  # fmt: skip
    RA = RenderingAttributes
    assert (RA.ALWAYS, RA.NEVER, RA.EQUAL, RA.NOT_EQUAL, RA.LESS, RA.LESS_OR_EQUAL, RA.GREATER,
            RA.GREATER_OR_EQUAL) == tuple(range(8))  # fmt: skip
    assert (RA.ROP_CLEAR, RA.ROP_COPY, RA.ROP_XOR, RA.ROP_SET) == (0x0, 0x3, 0x6, 0xF)
    assert (RA.STENCIL_KEEP, RA.STENCIL_ZERO, RA.STENCIL_REPLACE, RA.STENCIL_INCR, RA.STENCIL_DECR,
            RA.STENCIL_INVERT) == (1, 2, 3, 4, 5, 6)  # fmt: skip


# -- constructors (each Java3D class) ---------------------------------------------------------------


def test_material_five_argument_constructor_order_is_a_e_d_s():
    m = Material(Color3f(0.1, 0.1, 0.1), Color3f(0.2, 0.2, 0.2), Color3f(0.3, 0.3, 0.3),
                 Color3f(0.4, 0.4, 0.4), 12.0)  # fmt: skip
    assert rgb(m.get_ambient_color()) == pytest.approx((0.1,) * 3)
    assert rgb(m.get_emissive_color()) == pytest.approx((0.2,) * 3)
    assert rgb(m.get_diffuse_color()) == pytest.approx((0.3,) * 3)
    assert rgb(m.get_specular_color()) == pytest.approx((0.4,) * 3)
    assert m.get_shininess() == 12.0
    assert m.get_lighting_enable() is True
    assert m.get_color_target() == Material.DIFFUSE


def test_material_constructor_takes_any_sequences_and_keywords():
    m = Material((1, 0, 0), [0, 1, 0], np.array([0, 0, 1.0]), Color3f(1, 1, 0), 5)
    assert rgb(m.diffuse_color) == (0.0, 0.0, 1.0)
    k = Material(diffuse_color=(0.5, 0.25, 0.125), shininess=20)
    assert rgb(k.diffuse_color) == (0.5, 0.25, 0.125)
    assert k.shininess == 20.0
    assert rgb(k.ambient_color) == pytest.approx((0.2, 0.2, 0.2))
    with pytest.raises(TypeError):
        Material(Color3f(), Color3f())
    with pytest.raises(TypeError):
        Material(diffuse=(1, 0, 0))


def test_coloring_attributes_constructors():
    a = ColoringAttributes(Color3f(0.5, 0.25, 0.125), ColoringAttributes.SHADE_FLAT)
    b = ColoringAttributes(0.5, 0.25, 0.125, ColoringAttributes.SHADE_FLAT)
    for ca in (a, b):
        assert rgb(ca.get_color()) == (0.5, 0.25, 0.125)
        assert ca.get_shade_model() == ColoringAttributes.SHADE_FLAT
    with pytest.raises(TypeError):
        ColoringAttributes(Color3f())


def test_transparency_attributes_constructors():
    TA = TransparencyAttributes
    ta = TA(TA.BLENDED, 0.5)
    assert (ta.get_transparency_mode(), ta.get_transparency()) == (TA.BLENDED, 0.5)
    assert ta.get_src_blend_function() == TA.BLEND_SRC_ALPHA
    assert ta.get_dst_blend_function() == TA.BLEND_ONE_MINUS_SRC_ALPHA
    tb = TA(TA.SCREEN_DOOR, 0.25, TA.BLEND_ONE, TA.BLEND_ZERO)
    assert (tb.transparency_mode, tb.transparency, tb.src_blend_function, tb.dst_blend_function) == (
        TA.SCREEN_DOOR, 0.25, TA.BLEND_ONE, TA.BLEND_ZERO)  # fmt: skip
    assert TA(transparency=0.75).transparency == 0.75
    with pytest.raises(TypeError):
        TA(TA.BLENDED)


def test_polygon_attributes_constructors():
    PA = PolygonAttributes
    a = PA(PA.POLYGON_LINE, PA.CULL_NONE, 1.5)
    got = (a.polygon_mode, a.cull_face, a.polygon_offset, a.back_face_normal_flip, a.polygon_offset_factor)
    assert got == (PA.POLYGON_LINE, PA.CULL_NONE, 1.5, False, 0.0)
    b = PA(PA.POLYGON_POINT, PA.CULL_FRONT, 2.0, True)
    assert (b.polygon_mode, b.cull_face, b.back_face_normal_flip, b.polygon_offset_factor) == (
        PA.POLYGON_POINT, PA.CULL_FRONT, True, 0.0)  # fmt: skip
    c = PA(PA.POLYGON_FILL, PA.CULL_BACK, 0.0, False, 3.0)
    assert c.get_polygon_offset_factor() == 3.0
    with pytest.raises(TypeError):
        PA(PA.POLYGON_FILL, PA.CULL_BACK)


def test_line_attributes_constructor():
    LA = LineAttributes
    la = LA(3.0, LA.PATTERN_DASH, True)
    assert (la.line_width, la.line_pattern, la.line_antialiasing_enable) == (3.0, LA.PATTERN_DASH, True)
    assert (la.pattern_mask, la.pattern_scale_factor) == (0xFFFF, 1)


def test_point_attributes_constructor():
    pa = PointAttributes(4.0, True)
    assert (pa.get_point_size(), pa.get_point_antialiasing_enable()) == (4.0, True)


def test_rendering_attributes_constructors():
    RA = RenderingAttributes
    a = RA(False, False, 0.5, RA.GREATER)
    got = (a.depth_buffer_enable, a.depth_buffer_write_enable, a.alpha_test_value, a.alpha_test_function)
    assert got == (False, False, 0.5, RA.GREATER)
    assert (a.visible, a.ignore_vertex_colors, a.raster_op_enable, a.raster_op) == (
        True,
        False,
        False,
        RA.ROP_COPY,
    )
    b = RA(True, False, 0.25, RA.LESS, False, True, True, RA.ROP_XOR)
    assert (b.visible, b.ignore_vertex_colors, b.raster_op_enable, b.raster_op) == (
        False,
        True,
        True,
        RA.ROP_XOR,
    )
    assert b.depth_test_function == RA.LESS_OR_EQUAL
    with pytest.raises(TypeError):
        RA(True, True)


def test_appearance_keyword_constructor():
    m, pa = Material(), PolygonAttributes()
    app = Appearance(material=m, polygon_attributes=pa)
    assert app.material is m and app.polygon_attributes is pa
    with pytest.raises(TypeError):
        Appearance(materal=Material())


# -- validation and clamping -----------------------------------------------------------------


@pytest.mark.parametrize(
    "make",
    [
        lambda: TransparencyAttributes(5, 0.0),
        lambda: TransparencyAttributes(-1, 0.0),
        lambda: TransparencyAttributes(2, 0.0, 6, 3),  # BLEND_SRC_COLOR is destination-only
        lambda: TransparencyAttributes(2, 0.0, 8, 3),
        lambda: TransparencyAttributes(2, 0.0, 2, 4),  # BLEND_DST_COLOR is source-only
        lambda: TransparencyAttributes(2, 0.0, 2, 5),
        lambda: PolygonAttributes(3, 1, 0.0),
        lambda: PolygonAttributes(2, 3, 0.0),
        lambda: PolygonAttributes(-1, 1, 0.0),
        lambda: LineAttributes(1.0, LineAttributes.PATTERN_USER_DEFINED, False),  # as Java3D's constructor
        lambda: LineAttributes(1.0, 5, False),
        lambda: RenderingAttributes(True, True, 0.0, 8),
        lambda: RenderingAttributes(True, True, 0.0, 0, True, False, True, 16),
        lambda: ColoringAttributes(1, 1, 1, 4),
    ],
)
def test_constructor_validation(make):
    with pytest.raises(IllegalArgumentException):
        make()


@pytest.mark.parametrize(
    "obj, setter, bad, good",
    [
        (TransparencyAttributes(), "set_transparency_mode", [5, -1], [0, 4]),
        (TransparencyAttributes(), "set_src_blend_function", [6, 7, 8, -1], [0, 1, 2, 3, 4, 5]),
        (TransparencyAttributes(), "set_dst_blend_function", [4, 5, 8, -1], [0, 1, 2, 3, 6, 7]),
        (PolygonAttributes(), "set_polygon_mode", [3, -1], [0, 1, 2]),
        (PolygonAttributes(), "set_cull_face", [3, -1], [0, 1, 2]),
        (LineAttributes(), "set_line_pattern", [5, -1], [0, 4]),
        (RenderingAttributes(), "set_alpha_test_function", [8, -1], [0, 7]),
        (RenderingAttributes(), "set_depth_test_function", [8, -1], [0, 7]),
        (RenderingAttributes(), "set_raster_op", [16, -1], [0, 15]),
        (ColoringAttributes(), "set_shade_model", [4, -1], [0, 3]),
        (Material(), "set_color_target", [5, -1], [0, 4]),
    ],
)
def test_setter_validation(obj, setter, bad, good):
    for value in bad:
        with pytest.raises(IllegalArgumentException, match=type(obj).__name__):
            getattr(obj, setter)(value)
    for value in good:
        getattr(obj, setter)(value)
        assert getattr(obj, "get_" + setter[4:])() == value


def test_illegal_argument_is_a_value_error():
    with pytest.raises(ValueError):
        PolygonAttributes().setCullFace(9)


def test_stencil_validation_and_forms():
    ra = RenderingAttributes()
    ra.set_stencil_op(2, 3, 6)
    assert ra.get_stencil_op() == (2, 3, 6)
    ra.setStencilOp([4, 5, 1])
    out = [0, 0, 0]
    assert ra.getStencilOp(out) is out and out == [4, 5, 1]
    with pytest.raises(IllegalArgumentException):
        ra.set_stencil_op(0, 1, 1)
    with pytest.raises(IllegalArgumentException):
        ra.set_stencil_op(1, 1, 7)
    with pytest.raises(TypeError):
        ra.set_stencil_op(1, 1)
    ra.set_stencil_function(RenderingAttributes.EQUAL, 1, 0xFFFFFFFF)
    assert ra.get_stencil_function() == (RenderingAttributes.EQUAL, 1, -1)  # Java int: 0xFFFFFFFF == ~0
    with pytest.raises(IllegalArgumentException):
        ra.set_stencil_function(8, 0, 0)
    ra.stencil_write_mask = 0xFF
    assert ra.get_stencil_write_mask() == 0xFF


def test_material_shininess_clamped():
    m = Material()
    for value, expected in [(0.0, 1.0), (-5, 1.0), (1.0, 1.0), (50.5, 50.5), (128.0, 128.0), (500.0, 128.0)]:
        m.set_shininess(value)
        assert m.get_shininess() == expected
    assert Material(Color3f(), Color3f(), Color3f(), Color3f(), 300.0).get_shininess() == 128.0
    assert Material(Color3f(), Color3f(), Color3f(), Color3f(), 0.5).get_shininess() == 1.0
    with pytest.raises(IllegalArgumentException, match="setShininess"):
        m.set_shininess(math.nan)  # Java's comparisons let NaN through; refused here
    assert m.get_shininess() == 128.0


def test_line_pattern_scale_factor_clamped():
    la = LineAttributes()
    for value, expected in [(0, 1), (-3, 1), (7, 7), (15, 15), (16, 15)]:
        la.set_pattern_scale_factor(value)
        assert la.get_pattern_scale_factor() == expected


def test_values_are_coerced():
    ta = TransparencyAttributes(np.int64(2), np.float32(0.5))
    assert type(ta.get_transparency()) is float and type(ta.get_transparency_mode()) is int
    pa = PolygonAttributes()
    pa.set_back_face_normal_flip(np.bool_(True))
    assert pa.get_back_face_normal_flip() is True
    pa.set_polygon_offset(2)
    assert type(pa.get_polygon_offset()) is float
    with pytest.raises(TypeError):
        pa.set_cull_face(1.0)
    with pytest.raises(TypeError):
        pa.set_cull_face(True)
    with pytest.raises(TypeError):
        pa.set_polygon_offset("1")
    with pytest.raises(TypeError):
        pa.set_back_face_normal_flip("yes")


# -- colours ---------------------------------------------------------------------------------


def test_color_setter_forms():
    m = Material()
    m.set_diffuse_color(Color3f(0.5, 0.25, 0.125))
    assert rgb(m.get_diffuse_color()) == (0.5, 0.25, 0.125)
    m.set_diffuse_color(0.25, 0.5, 1)
    assert rgb(m.get_diffuse_color()) == (0.25, 0.5, 1.0)
    m.set_diffuse_color(0.125, 0.25, 0.5, 0.3)  # Java3D drops the alpha
    assert rgb(m.get_diffuse_color()) == (0.125, 0.25, 0.5)
    m.set_diffuse_color(Color4f(1, 0, 0, 0.5))
    assert rgb(m.get_diffuse_color()) == (1.0, 0.0, 0.0)
    m.set_specular_color(np.array([0.0, 0.5, 0.0]))
    assert rgb(m.get_specular_color()) == (0.0, 0.5, 0.0)
    m.setAmbientColor([0.5, 0.5, 0.5])
    assert rgb(m.getAmbientColor()) == (0.5, 0.5, 0.5)
    m.emissive_color = (0.0, 0.0, 0.25)
    assert rgb(m.emissive_color) == (0.0, 0.0, 0.25)
    with pytest.raises((TypeError, ValueError)):
        m.set_specular_color(1, 0, 0, 1)  # only diffuse has the alpha form
    with pytest.raises((TypeError, ValueError)):
        m.set_ambient_color((1, 0))
    with pytest.raises(TypeError):
        m.set_ambient_color(1, 0)
    ca = ColoringAttributes()
    ca.set_color(0.0, 1.0, 0.0)
    assert rgb(ca.color) == (0.0, 1.0, 0.0)


def test_color_getter_fills_argument_and_returns_a_copy():
    m = Material()
    target = Color3f()
    assert m.get_diffuse_color(target) is target
    assert rgb(target) == (1.0, 1.0, 1.0)
    m.getEmissiveColor(target)
    assert rgb(target) == (0.0, 0.0, 0.0)
    copy = m.diffuse_color
    copy.x = 0.0
    assert rgb(m.diffuse_color) == (1.0, 1.0, 1.0)
    ca = ColoringAttributes(0.5, 0.5, 0.5, ColoringAttributes.SHADE_FLAT)
    arr = np.zeros(3)
    ca.get_color(arr)
    assert list(arr) == [0.5, 0.5, 0.5]


# -- capabilities when live or compiled (Java3D's SceneGraphObject) -----------------------------------------

# (class, stem, a valid new value, capability stem) for every guarded getter/setter pair.
GUARDED = [
    (Material, "ambient_color", (0.1, 0.2, 0.3), "COMPONENT"),
    (Material, "emissive_color", (0.1, 0.2, 0.3), "COMPONENT"),
    (Material, "diffuse_color", (0.1, 0.2, 0.3), "COMPONENT"),
    (Material, "specular_color", (0.1, 0.2, 0.3), "COMPONENT"),
    (Material, "shininess", 10.0, "COMPONENT"),
    (Material, "lighting_enable", False, "COMPONENT"),
    (Material, "color_target", Material.AMBIENT, "COMPONENT"),
    (ColoringAttributes, "color", (0.1, 0.2, 0.3), "COLOR"),
    (ColoringAttributes, "shade_model", ColoringAttributes.SHADE_FLAT, "SHADE_MODEL"),
    (TransparencyAttributes, "transparency_mode", TransparencyAttributes.BLENDED, "MODE"),
    (TransparencyAttributes, "transparency", 0.5, "VALUE"),
    (TransparencyAttributes, "src_blend_function", TransparencyAttributes.BLEND_ONE, "BLEND_FUNCTION"),
    (TransparencyAttributes, "dst_blend_function", TransparencyAttributes.BLEND_ZERO, "BLEND_FUNCTION"),
    (PolygonAttributes, "cull_face", PolygonAttributes.CULL_NONE, "CULL_FACE"),
    (PolygonAttributes, "polygon_mode", PolygonAttributes.POLYGON_LINE, "MODE"),
    (PolygonAttributes, "polygon_offset", 1.0, "OFFSET"),
    (PolygonAttributes, "polygon_offset_factor", 2.0, "OFFSET"),
    (PolygonAttributes, "back_face_normal_flip", True, "NORMAL_FLIP"),
    (LineAttributes, "line_width", 2.0, "WIDTH"),
    (LineAttributes, "line_pattern", LineAttributes.PATTERN_DOT, "PATTERN"),
    (LineAttributes, "pattern_mask", 0x00FF, "PATTERN"),
    (LineAttributes, "pattern_scale_factor", 3, "PATTERN"),
    (LineAttributes, "line_antialiasing_enable", True, "ANTIALIASING"),
    (PointAttributes, "point_size", 3.0, "SIZE"),
    (PointAttributes, "point_antialiasing_enable", True, "ANTIALIASING"),
    (RenderingAttributes, "depth_buffer_enable", False, "DEPTH_ENABLE"),
    (RenderingAttributes, "depth_buffer_write_enable", False, "DEPTH_ENABLE"),
    (RenderingAttributes, "alpha_test_value", 0.5, "ALPHA_TEST_VALUE"),
    (RenderingAttributes, "alpha_test_function", RenderingAttributes.GREATER, "ALPHA_TEST_FUNCTION"),
    (RenderingAttributes, "depth_test_function", RenderingAttributes.LESS, "DEPTH_TEST_FUNCTION"),
    (RenderingAttributes, "visible", False, "VISIBLE"),
    (RenderingAttributes, "ignore_vertex_colors", True, "IGNORE_VERTEX_COLORS"),
    (RenderingAttributes, "raster_op_enable", True, "RASTER_OP"),
    (RenderingAttributes, "raster_op", RenderingAttributes.ROP_XOR, "RASTER_OP"),
    (RenderingAttributes, "stencil_enable", True, "STENCIL_ATTRIBUTES"),
    (RenderingAttributes, "stencil_write_mask", 0xF, "STENCIL_ATTRIBUTES"),
    (RenderingAttributes, "stencil_op", (2, 3, 4), "STENCIL_ATTRIBUTES"),
    (RenderingAttributes, "stencil_function", (RenderingAttributes.EQUAL, 1, 0xF), "STENCIL_ATTRIBUTES"),
    (Appearance, "material", Material(), "MATERIAL"),
    (Appearance, "coloring_attributes", ColoringAttributes(), "COLORING_ATTRIBUTES"),
    (Appearance, "transparency_attributes", TransparencyAttributes(), "TRANSPARENCY_ATTRIBUTES"),
    (Appearance, "rendering_attributes", RenderingAttributes(), "RENDERING_ATTRIBUTES"),
    (Appearance, "polygon_attributes", PolygonAttributes(), "POLYGON_ATTRIBUTES"),
    (Appearance, "line_attributes", LineAttributes(), "LINE_ATTRIBUTES"),
    (Appearance, "point_attributes", PointAttributes(), "POINT_ATTRIBUTES"),
]


def expected(value):
    if isinstance(value, tuple) and len(value) == 3 and isinstance(value[0], float):
        return pytest.approx(value)
    return value


@pytest.mark.parametrize("cls, stem, value, cap", GUARDED, ids=lambda p: getattr(p, "__name__", p))
def test_guarded_accessors(cls, stem, value, cap):
    get, set_ = "get_" + stem, "set_" + stem
    read, write = getattr(cls, f"ALLOW_{cap}_READ"), getattr(cls, f"ALLOW_{cap}_WRITE")

    fresh = cls()  # not live: every accessor works whatever the bits
    fresh.clear_capability(read)
    getattr(fresh, set_)(value)
    assert plain(getattr(fresh, get)()) == expected(value)
    setattr(fresh, stem, value)  # the Pythonic property goes through the same setter
    assert plain(getattr(fresh, stem)) == expected(value)

    for make_live_or_compiled in (lambda o: _change_live(o, +1), _mark_compiled):
        obj = cls()
        make_live_or_compiled(obj)
        getattr(obj, get)()  # READ bits are set by default
        with pytest.raises(CapabilityNotSetException, match=f"ALLOW_{cap}_WRITE"):
            getattr(obj, set_)(value)
        with pytest.raises(CapabilityNotSetException):
            setattr(obj, stem, value)
        with pytest.raises(RestrictedAccessException):
            obj.set_capability(write)

    allowed = cls()
    allowed.set_capability(write)
    _change_live(allowed, +1)
    before = allowed.revision
    getattr(allowed, set_)(value)
    assert allowed.revision > before
    assert plain(getattr(allowed, get)()) == expected(value)

    unreadable = cls()
    unreadable.clear_capability(read)
    _mark_compiled(unreadable)
    with pytest.raises(CapabilityNotSetException, match=f"ALLOW_{cap}_READ"):
        getattr(unreadable, get)()


def test_java_names_hit_the_same_guard():
    m = Material()
    _change_live(m, +1)
    assert rgb(m.getDiffuseColor()) == (1.0, 1.0, 1.0)
    with pytest.raises(CapabilityNotSetException, match="setDiffuseColor"):
        m.setDiffuseColor(1.0, 0.0, 0.0)
    app = Appearance()
    _change_live(app, +1)
    with pytest.raises(CapabilityNotSetException, match="Appearance.ALLOW_MATERIAL_WRITE"):
        app.setMaterial(Material())


def test_property_goes_through_an_overridden_getter():
    class Faded(TransparencyAttributes):
        def get_transparency(self):
            return 0.5

    assert Faded().transparency == 0.5
    assert Faded().getTransparency() == 0.5


# -- Appearance slots, sharing and live propagation ------------------------------------------


@pytest.mark.parametrize(
    "stem", ["material", "coloring_attributes", "transparency_attributes", "rendering_attributes",
             "polygon_attributes", "line_attributes", "point_attributes"],
)  # fmt: skip
def test_appearance_slot_type_check(stem):
    app = Appearance()
    app.set_name("skin")
    wrong = LineAttributes() if stem != "line_attributes" else PointAttributes()
    with pytest.raises(TypeError, match=rf"Appearance 'skin'.*{stem}"):
        getattr(app, "set_" + stem)(wrong)
    getattr(app, "set_" + stem)(None)
    assert getattr(app, "get_" + stem)() is None


def test_appearance_going_live_takes_its_components_live():
    m, ta = Material(), TransparencyAttributes()
    app = Appearance()
    app.material = m
    app.set_transparency_attributes(ta)
    _change_live(app, +1)
    assert app.is_live() and m.is_live() and ta.is_live()
    with pytest.raises(CapabilityNotSetException):
        m.set_shininess(1.0)
    _change_live(app, -1)
    assert not m.is_live() and not ta.is_live()
    m.set_shininess(1.0)


def test_compiling_an_appearance_compiles_its_components():
    m = Material()
    app = Appearance(material=m)
    _mark_compiled(app)
    assert m.is_compiled()
    with pytest.raises(CapabilityNotSetException):
        m.set_diffuse_color(1.0, 0.0, 0.0)


def test_component_shared_by_two_appearances_is_reference_counted():
    m = Material()
    a, b = Appearance(material=m), Appearance(material=m)
    assert a.get_material() is b.get_material() is m
    m.set_diffuse_color(1, 0, 0)
    assert rgb(b.material.diffuse_color) == (1.0, 0.0, 0.0)  # one object, not a copy
    _change_live(a, +1)
    _change_live(b, +1)
    assert m.is_live()
    _change_live(a, -1)
    assert m.is_live()  # b still uses it
    _change_live(b, -1)
    assert not m.is_live()


def test_replacing_a_component_of_a_live_appearance():
    old, new = Material(), Material()
    app = Appearance()
    app.set_capability(Appearance.ALLOW_MATERIAL_WRITE)
    app.set_material(old)
    _change_live(app, +1)
    assert old.is_live() and not new.is_live()
    app.set_material(new)
    assert app.get_material() is new
    assert new.is_live() and not old.is_live()
    app.material = None
    assert not new.is_live()
    app.material = new
    assert new.is_live()
    _change_live(app, -1)
    assert not new.is_live()


def test_replacing_a_component_of_a_compiled_appearance_compiles_the_new_one():
    app = Appearance()
    app.set_capability(Appearance.ALLOW_POLYGON_ATTRIBUTES_WRITE)
    _mark_compiled(app)
    pa = PolygonAttributes()
    app.polygon_attributes = pa
    assert pa.is_compiled()


def test_replacing_without_the_write_bit_raises_and_keeps_the_old_component():
    old = Material()
    app = Appearance(material=old)
    _change_live(app, +1)
    with pytest.raises(CapabilityNotSetException):
        app.set_material(Material())
    assert app.get_material() is old and old.is_live()


def test_setting_a_slot_bumps_the_revision():
    app = Appearance()
    before = app.revision
    app.point_attributes = PointAttributes()
    assert app.revision > before


def test_java_camel_case_twins_exist():
    names = {
        Appearance: ["getMaterial", "setMaterial", "getColoringAttributes", "setTransparencyAttributes",
                     "getRenderingAttributes", "setPolygonAttributes", "getLineAttributes",
                     "setPointAttributes"],
        Material: ["getAmbientColor", "setEmissiveColor", "getDiffuseColor", "setSpecularColor",
                   "getShininess", "setLightingEnable", "getColorTarget"],
        ColoringAttributes: ["getColor", "setShadeModel"],
        TransparencyAttributes: ["getTransparencyMode", "setTransparency", "getSrcBlendFunction",
                                 "setDstBlendFunction"],
        PolygonAttributes: ["getCullFace", "setPolygonMode", "getPolygonOffset", "setPolygonOffsetFactor",
                            "getBackFaceNormalFlip"],
        LineAttributes: ["getLineWidth", "setLinePattern", "getPatternMask", "setPatternScaleFactor",
                         "getLineAntialiasingEnable"],
        PointAttributes: ["getPointSize", "setPointAntialiasingEnable"],
        RenderingAttributes: ["getDepthBufferEnable", "setDepthBufferWriteEnable", "getAlphaTestValue",
                              "setAlphaTestFunction", "getDepthTestFunction", "setVisible",
                              "getIgnoreVertexColors", "setRasterOpEnable", "getRasterOp", "setStencilEnable",
                              "getStencilOp", "setStencilFunction", "getStencilWriteMask"],
    }  # fmt: skip
    for cls, java in names.items():
        for name in java:
            assert callable(getattr(cls, name, None)), f"{cls.__name__}.{name}"


def test_generated_methods_have_names_and_docstrings():
    for cls in ALL:
        for name, fn in vars(cls).items():
            if callable(fn) and not name.startswith("_") and "_" in name and not name.isupper():
                assert fn.__name__ == name
                assert fn.__doc__ and fn.__doc__.startswith("Java3D"), f"{cls.__name__}.{name}"
