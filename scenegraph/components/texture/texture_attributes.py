"""Java3D ``TextureAttributes``: how a texture's colour combines with the fragment's (mode, blend
colour, texture transform, colour table, COMBINE state).
"""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...exceptions import IllegalArgumentException
from ...math.transform3d import Transform3D
from ...math.vecmath import Color4f
from ...core._accessors import accessors, choice, init_from, integer
from ...core.scene_graph_object import NodeComponent, describe
from ._values import _fill, _four

__all__ = ["TextureAttributes"]


def _combine_scale(obj, what, value) -> int:
    value = integer(obj, what, value)
    if value not in (1, 2, 4):
        raise IllegalArgumentException(f"{describe(obj)}: {what}({value}): the scale must be 1, 2 or 4")
    return value


_combine_scale.kind, _combine_scale.doc = "int", "1, 2 or 4"


class TextureAttributes(NodeComponent):
    """Java3D ``TextureAttributes``: how the texture colour combines with the object colour.

    ``TextureAttributes()`` has mode **REPLACE** (Java3D's default), blend colour
    (0, 0, 0, 0), identity texture transform, perspective correction NICEST,
    no colour table, combine RGB/alpha modes COMBINE_MODULATE, combine sources
    (C0, C1, C2) = (TEXTURE_COLOR, PREVIOUS_TEXTURE_UNIT_STATE, CONSTANT_COLOR)
    for RGB and alpha, RGB functions SRC_COLOR x3, alpha functions SRC_ALPHA x3,
    scales 1.  ``TextureAttributes(texture_mode, transform, blend_color,
    perspective_correction_mode)`` as in Java3D (keywords ``texture_mode``,
    ``texture_transform``, ``texture_blend_color``, ``perspective_correction_mode``).

    Modes: MODULATE=2 (C' = C*Ct), DECAL=3, BLEND=4 (with the blend colour),
    REPLACE=5 (C' = Ct), COMBINE=6.  The texture transform is copied in and out
    (a Transform3D; any 4x4 matrix is allowed).  A live shape whose
    Appearance has a texture but no TextureAttributes is drawn as REPLACE
    (Java3D's ``JoglPipeline.resetTextureAttributes`` sets GL_REPLACE).

    Capabilities: MODE 0/1 (texture mode and perspective correction), BLEND_COLOR
    2/3, TRANSFORM 4/5, COLOR_TABLE 6/7, COMBINE 8/9.

    Differences from Java3D: ``getNumTextureColorTableComponents`` and
    ``getTextureColorTableSize`` need no capability (as in Java3D); combine
    indices outside 0..2 raise IndexError (Java's IndexOutOfBoundsException).
    """

    ALLOW_MODE_READ = 0
    ALLOW_MODE_WRITE = 1
    ALLOW_BLEND_COLOR_READ = 2
    ALLOW_BLEND_COLOR_WRITE = 3
    ALLOW_TRANSFORM_READ = 4
    ALLOW_TRANSFORM_WRITE = 5
    ALLOW_COLOR_TABLE_READ = 6
    ALLOW_COLOR_TABLE_WRITE = 7
    ALLOW_COMBINE_READ = 8
    ALLOW_COMBINE_WRITE = 9

    FASTEST = 0
    NICEST = 1
    MODULATE = 2
    DECAL = 3
    BLEND = 4
    REPLACE = 5
    COMBINE = 6

    COMBINE_REPLACE = 0
    COMBINE_MODULATE = 1
    COMBINE_ADD = 2
    COMBINE_ADD_SIGNED = 3
    COMBINE_SUBTRACT = 4
    COMBINE_INTERPOLATE = 5
    COMBINE_DOT3 = 6

    COMBINE_OBJECT_COLOR = 0
    COMBINE_TEXTURE_COLOR = 1
    COMBINE_CONSTANT_COLOR = 2
    COMBINE_PREVIOUS_TEXTURE_UNIT_STATE = 3

    COMBINE_SRC_COLOR = 0
    COMBINE_ONE_MINUS_SRC_COLOR = 1
    COMBINE_SRC_ALPHA = 2
    COMBINE_ONE_MINUS_SRC_ALPHA = 3

    _READ_CAPS = (0, 2, 4, 6, 8)
    _COMBINE_MODES = (
        "COMBINE_REPLACE", "COMBINE_MODULATE", "COMBINE_ADD", "COMBINE_ADD_SIGNED", "COMBINE_SUBTRACT",
        "COMBINE_INTERPOLATE", "COMBINE_DOT3",
    )  # fmt: skip
    _SOURCES = (
        "COMBINE_OBJECT_COLOR", "COMBINE_TEXTURE_COLOR", "COMBINE_CONSTANT_COLOR",
        "COMBINE_PREVIOUS_TEXTURE_UNIT_STATE",
    )  # fmt: skip

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._texture_mode = TextureAttributes.REPLACE
        self._texture_blend_color = (0.0, 0.0, 0.0, 0.0)
        self._texture_transform = Transform3D()
        self._perspective_correction_mode = TextureAttributes.NICEST
        self._color_table: tuple | None = None  # tuple of component rows
        self._combine_rgb_mode = TextureAttributes.COMBINE_MODULATE
        self._combine_alpha_mode = TextureAttributes.COMBINE_MODULATE
        src = (
            self.COMBINE_TEXTURE_COLOR, self.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE, self.COMBINE_CONSTANT_COLOR
        )
        self._combine_rgb_source = list(src)
        self._combine_alpha_source = list(src)
        self._combine_rgb_function = [self.COMBINE_SRC_COLOR] * 3
        self._combine_alpha_function = [self.COMBINE_SRC_ALPHA] * 3
        self._combine_rgb_scale = 1
        self._combine_alpha_scale = 1
        params = ("texture_mode", "texture_transform", "texture_blend_color", "perspective_correction_mode")
        init_from(self, params, (0, 4), args, kwargs)

    get_texture_mode, set_texture_mode = accessors(
        "texture_mode",
        "MODE",
        choice("MODULATE", "DECAL", "BLEND", "REPLACE", "COMBINE"),
        "the texture mode (how the texture colour combines with the object colour)",
    )
    get_perspective_correction_mode, set_perspective_correction_mode = accessors(
        "perspective_correction_mode",
        "MODE",
        choice("FASTEST", "NICEST"),
        "the perspective correction mode of colour and texture coordinate interpolation",
    )

    def set_texture_blend_color(self, *args) -> None:
        """Java3D ``setTextureBlendColor(Color4f)`` / ``(r, g, b, a)``: the constant colour of BLEND.

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_BLEND_COLOR_WRITE`` is not set.
        """
        self._check_cap(self.ALLOW_BLEND_COLOR_WRITE, "setTextureBlendColor")
        self._texture_blend_color = _four(self, "setTextureBlendColor", args)
        self._changed()

    def get_texture_blend_color(self, color=None):
        """Java3D ``getTextureBlendColor(Color4f)``: fill ``color`` (and return it), or a new Color4f.

        Needs ``ALLOW_BLEND_COLOR_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_BLEND_COLOR_READ, "getTextureBlendColor")
        return _fill(color, self._texture_blend_color, Color4f)

    def set_texture_transform(self, transform) -> None:
        """Java3D ``setTextureTransform(Transform3D)``: a copy is stored.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_TRANSFORM_WRITE`` is not set.
        TypeError
            If ``transform`` is not a Transform3D.
        """
        self._check_cap(self.ALLOW_TRANSFORM_WRITE, "setTextureTransform")
        if not isinstance(transform, Transform3D):
            raise TypeError(
                f"{describe(self)}: setTextureTransform expects a Transform3D, got {type(transform).__name__}"
            )
        self._texture_transform = Transform3D(transform)
        self._changed()

    def get_texture_transform(self, transform=None):
        """Java3D ``getTextureTransform(Transform3D)``: copy into ``transform`` (and return it), or a copy.

        Needs ``ALLOW_TRANSFORM_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_TRANSFORM_READ, "getTextureTransform")
        if transform is None:
            return Transform3D(self._texture_transform)
        transform.set(self._texture_transform)
        return transform

    def set_texture_color_table(self, table) -> None:
        """Java3D ``setTextureColorTable(int[][])``: ``table[component][value]``; None disables it.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_COLOR_TABLE_WRITE`` is not set.
        IllegalArgumentException
            If there are not 3 or 4 components, their lengths differ, or the length
            is not a power of two.
        """
        what = "setTextureColorTable"
        self._check_cap(self.ALLOW_COLOR_TABLE_WRITE, what)
        if table is None:
            self._color_table = None
        else:
            rows = [list(row) for row in table]
            if len(rows) not in (3, 4):
                raise IllegalArgumentException(
                    f"{describe(self)}: {what}: the table must have 3 or 4 components, got {len(rows)}"
                )
            size = len(rows[0])
            if size < 1 or size & (size - 1):
                raise IllegalArgumentException(
                    f"{describe(self)}: {what}: the table size must be a power of 2, got {size}"
                )
            if any(len(row) != size for row in rows):
                raise IllegalArgumentException(
                    f"{describe(self)}: {what}: every component must have the same length ({size})"
                )
            self._color_table = tuple(tuple(integer(self, what, v) for v in row) for row in rows)
        self._changed()

    def get_texture_color_table(self, table=None):
        """Java3D ``getTextureColorTable(int[][])``: fill ``table`` (nothing when there is no table).

        With no argument return a new list of lists, or None.  Needs
        ``ALLOW_COLOR_TABLE_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_COLOR_TABLE_READ, "getTextureColorTable")
        if table is None:
            return None if self._color_table is None else [list(row) for row in self._color_table]
        for j, row in enumerate(self._color_table or ()):
            for i, v in enumerate(row):
                table[j][i] = v
        return table

    def get_num_texture_color_table_components(self) -> int:
        """Java3D ``getNumTextureColorTableComponents()``: 3, 4 or 0 without a table (no capability)."""
        return 0 if self._color_table is None else len(self._color_table)

    def get_texture_color_table_size(self) -> int:
        """Java3D ``getTextureColorTableSize()``: entries per component, 0 without a table (no capability)."""
        return 0 if self._color_table is None else len(self._color_table[0])

    get_combine_rgb_mode, set_combine_rgb_mode = accessors(
        "combine_rgb_mode", "COMBINE", choice(*_COMBINE_MODES), "the combine operation of the RGB components"
    )
    get_combine_alpha_mode, set_combine_alpha_mode = accessors(
        "combine_alpha_mode",
        "COMBINE",
        choice(*_COMBINE_MODES),
        "the combine operation of the alpha component",
    )

    def _operand(self, what: str, index) -> int:
        index = integer(self, what, index)
        if not 0 <= index <= 2:
            raise IndexError(f"{describe(self)}: {what}: the operand index must be 0, 1 or 2, got {index}")
        return index

    def _set_operand(self, attr: str, what: str, index, value, names) -> None:
        self._check_cap(self.ALLOW_COMBINE_WRITE, what)
        index = self._operand(what, index)
        getattr(self, attr)[index] = choice(*names)(self, what, value)
        self._changed()

    def _get_operand(self, attr: str, what: str, index) -> int:
        self._check_cap(self.ALLOW_COMBINE_READ, what)
        return getattr(self, attr)[self._operand(what, index)]

    def set_combine_rgb_source(self, index, src) -> None:
        """Java3D ``setCombineRgbSource(index, src)``: the source of RGB operand 0, 1 or 2.

        ``src`` is COMBINE_OBJECT_COLOR, COMBINE_TEXTURE_COLOR, COMBINE_CONSTANT_COLOR or
        COMBINE_PREVIOUS_TEXTURE_UNIT_STATE.  Needs ``ALLOW_COMBINE_WRITE`` when live
        or compiled; IndexError for an index outside 0..2, IllegalArgumentException
        for another source.
        """
        self._set_operand("_combine_rgb_source", "setCombineRgbSource", index, src, self._SOURCES)

    def set_combine_alpha_source(self, index, src) -> None:
        """Java3D ``setCombineAlphaSource(index, src)``: as :meth:`set_combine_rgb_source`, for alpha."""
        self._set_operand("_combine_alpha_source", "setCombineAlphaSource", index, src, self._SOURCES)

    def get_combine_rgb_source(self, index) -> int:
        """Java3D ``getCombineRgbSource(index)``.  Needs ``ALLOW_COMBINE_READ`` when live or compiled."""
        return self._get_operand("_combine_rgb_source", "getCombineRgbSource", index)

    def get_combine_alpha_source(self, index) -> int:
        """Java3D ``getCombineAlphaSource(index)``.  Needs ``ALLOW_COMBINE_READ`` when live or compiled."""
        return self._get_operand("_combine_alpha_source", "getCombineAlphaSource", index)

    def set_combine_rgb_function(self, index, function) -> None:
        """Java3D ``setCombineRgbFunction(index, function)``: COMBINE_SRC_COLOR .. _ONE_MINUS_SRC_ALPHA."""
        names = (
            "COMBINE_SRC_COLOR", "COMBINE_ONE_MINUS_SRC_COLOR", "COMBINE_SRC_ALPHA",
            "COMBINE_ONE_MINUS_SRC_ALPHA",
        )
        self._set_operand("_combine_rgb_function", "setCombineRgbFunction", index, function, names)

    def set_combine_alpha_function(self, index, function) -> None:
        """Java3D ``setCombineAlphaFunction(index, function)``: COMBINE_SRC_ALPHA or _ONE_MINUS_SRC_ALPHA."""
        names = ("COMBINE_SRC_ALPHA", "COMBINE_ONE_MINUS_SRC_ALPHA")
        self._set_operand("_combine_alpha_function", "setCombineAlphaFunction", index, function, names)

    def get_combine_rgb_function(self, index) -> int:
        """Java3D ``getCombineRgbFunction(index)``.  Needs ``ALLOW_COMBINE_READ`` when live or compiled."""
        return self._get_operand("_combine_rgb_function", "getCombineRgbFunction", index)

    def get_combine_alpha_function(self, index) -> int:
        """Java3D ``getCombineAlphaFunction(index)``.  Needs ``ALLOW_COMBINE_READ`` when live or compiled."""
        return self._get_operand("_combine_alpha_function", "getCombineAlphaFunction", index)

    get_combine_rgb_scale, set_combine_rgb_scale = accessors(
        "combine_rgb_scale", "COMBINE", _combine_scale, "the scale factor of the combined RGB"
    )
    get_combine_alpha_scale, set_combine_alpha_scale = accessors(
        "combine_alpha_scale", "COMBINE", _combine_scale, "the scale factor of the combined alpha"
    )

    texture_mode = java_property("get_texture_mode", "set_texture_mode")
    texture_blend_color = java_property("get_texture_blend_color", "set_texture_blend_color")
    texture_transform = java_property("get_texture_transform", "set_texture_transform")
    perspective_correction_mode = java_property(
        "get_perspective_correction_mode", "set_perspective_correction_mode"
    )

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``TextureAttributesRetained`` state, for the renderer.

        The texture-environment state, read without capability checks: ``texture_mode``,
        ``texture_blend_color``, ``texture_transform`` (a (4, 4) float64 array: the stored one, not a copy),
        and the COMBINE state ``combine`` = (rgb mode, alpha mode, rgb sources, alpha sources, rgb functions,
        alpha functions, rgb scale, alpha scale).
        """
        combine = (self._combine_rgb_mode, self._combine_alpha_mode, tuple(self._combine_rgb_source),
                   tuple(self._combine_alpha_source), tuple(self._combine_rgb_function),
                   tuple(self._combine_alpha_function), self._combine_rgb_scale, self._combine_alpha_scale)
        return {"texture_mode": self._texture_mode, "texture_blend_color": self._texture_blend_color,
                "texture_transform": self._texture_transform._m, "combine": combine}
