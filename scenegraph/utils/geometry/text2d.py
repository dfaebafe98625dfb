"""Text2D: Java3D's ``com.sun.j3d.utils.geometry.Text2D``, a string drawn on a texture-mapped rectangle.

The port follows Java3D's ``Text2D.java`` step for step:

1. **Image** (``setupImage``): with the font's metrics, ``width =
   stringWidth(text)`` and ``height = maxAscent + maxDescent`` in pixels
   (points, Java2D's 72 dpi); each is raised to a power of two (at least 2),
   Java3D's loop ``pow = 2, 4, 8 ...; size = max(size, pow)``.  An ARGB image
   of that size is cleared to transparent (0, 0, 0, 0) and the string is drawn
   in ``Color(r, g, b, 1)`` with its baseline at ``y = height - descent``
   (image rows counted from the top), starting at x = 0, without
   antialiasing (Java2D's default for a BufferedImage).  Those pixel sizes are
   the *virtual* size; an image wider or taller than 2048 is then scaled down
   to at most 2048 (area averaging) for the texture, the virtual size stays.
2. **Texture** (``setupTexture``): ``Texture2D(BASE_LEVEL, RGBA, w, h)``, min
   and mag filter BASE_LEVEL_LINEAR, enabled, boundary modes left at WRAP, the
   image as ``ImageComponent2D(FORMAT_RGBA, image)`` (``yUp`` false); its
   capabilities ALLOW_IMAGE_WRITE, SIZE, ENABLE, BOUNDARY_MODE, FILTER,
   BOUNDARY_COLOR, ANISOTROPIC_FILTER and FILTER4 READ.
3. **Geometry** (``setupGeometry``): one QuadArray ``COORDINATES |
   TEXTURE_COORDINATE_2``: (w, 0, 0), (w, h, 0), (0, h, 0), (0, 0, 0) with
   ``w = vWidth * rectangleScaleFactor`` and ``h = vHeight *
   rectangleScaleFactor`` in float32 (the scale factor defaults to 1/256, so a
   12-point font is about 12/256 = 0.047 m tall); texture coordinates (0, -1),
   (0, 0), (-1, 0), (-1, -1), which the WRAP boundary mode turns into the whole
   image, upright.  The lower-left corner is the origin, +X the width, +Y the
   height; the quad faces +Z (counter-clockwise seen from +Z).
4. **Appearance** (``setupAppearance``, only when the shape has none):
   TransparencyAttributes(BLENDED, 0), the texture, a Material with lighting
   off, capabilities ALLOW_TEXTURE_READ (frequent) and ALLOW_TEXTURE_WRITE.
   There is no TextureAttributes (so the texture REPLACEs the colour: text in
   its colour, alpha 0 around it) and no PolygonAttributes (so back faces are
   culled: the text is invisible from behind, as in Java3D).

The shape itself gets ALLOW_GEOMETRY_WRITE, ALLOW_APPEARANCE_READ and
ALLOW_APPEARANCE_WRITE, so :meth:`Text2D.set_string` works on a live Text2D.

Differences from Java3D
-----------------------
* The glyphs are the bundled DejaVu Sans faces whatever the font name
  (:mod:`.font` gives the rule), drawn by FreeType through Pillow with its
  basic layout (no shaping: one glyph per character, the font's ``kern``
  pairs).  The metrics are FreeType's for that face at that size:
  ``stringWidth`` is the advance of the string, rounded as Java rounds it
  (``(int)(0.5 + w)``); ``maxAscent``/``maxDescent`` are the face's ascender
  and descender rounded up to whole pixels (``ImageFont.getmetrics()``).  For
  DejaVu Sans these are the values a Linux JDK reports.
* Bad arguments raise at once (TypeError, or IllegalArgumentException for a
  colour outside [0, 1] as ``java.awt.Color`` does, and for a font size below
  1, which Java accepts and draws nothing with); Java fails later with a
  NullPointerException for a null text.
* ``clone_node`` keeps the rectangle scale factor; Java's ``cloneNode``
  forgets it (and the virtual size), so a ``setString`` on a Java clone goes
  back to 1/256.
* ``get_color`` returns a copy (Java returns the Text2D's own Color3f).
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from ..._numbers import is_number
from ...exceptions import IllegalArgumentException, IllegalStateException
from ...components.appearance import Appearance, Material, TransparencyAttributes
from ...components.geometry_array import GeometryArray, QuadArray
from ...components.image_component import ImageComponent, ImageComponent2D
from ...components.texture import Texture, Texture2D
from ...core.scene_graph_object import describe
from ...math.vecmath import Color3f, Color4f
from ...nodes.leaf import Shape3D
from .font import font_file

__all__ = ["Text2D", "text_metrics", "MAX_TEXTURE_DIM"]

#: The largest texture side Text2D uploads (Java3D's conservative ``MAX_TEXTURE_DIM``).
MAX_TEXTURE_DIM = 2048

# Java's float 1f/256f; every rectangle computation is in float32, as Java's
_DEFAULT_SCALE = np.float32(1.0) / np.float32(256.0)
_TEX_COORDS = (0.0, -1.0, 0.0, 0.0, -1.0, 0.0, -1.0, -1.0)


def _pil():
    """Pillow's Image, ImageDraw and ImageFont modules, imported on first use (a third-party import)."""
    from PIL import Image, ImageDraw, ImageFont  # lazy: only drawing text needs Pillow, and it is slow to import

    return Image, ImageDraw, ImageFont


@functools.lru_cache(maxsize=64)
def _freetype(path: Path, size: int):
    """The FreeType face of ``path`` at ``size`` px, cached (Java3D caches FontMetrics per Font)."""
    _, _, image_font = _pil()
    return image_font.truetype(str(path), size, layout_engine=image_font.Layout.BASIC)


def _face(font_name: str | None, font_size: int, font_style: int):
    return _freetype(font_file(font_name, font_style), font_size)


def text_metrics(text: str, font_name: str | None, font_size: int, font_style: int) -> tuple[int, int, int]:
    """``(stringWidth, maxAscent, maxDescent)`` in pixels of ``text`` in that Java font, as Text2D uses them.

    >>> text_metrics("Hello", "SansSerif", 12, 0)
    (31, 12, 3)
    """
    face = _face(font_name, font_size, font_style)
    ascent, descent = face.getmetrics()
    return int(0.5 + face.getlength(text, mode="1")), ascent, descent


def _power_of_two(size: int) -> int:
    """Java3D's loop: the first of 2, 4, 8, ... (up to 2**31) that is >= size, or size if larger."""
    pow_ = 1
    for _ in range(1, 32):
        pow_ *= 2
        if size <= pow_:
            break
    return max(size, pow_)


def _awt_component(value: float) -> int:
    """``java.awt.Color(float r, g, b, a)``: a component in [0, 1] as 0..255, ``(int)(v * 255 + 0.5)``."""
    return int(float(np.float32(value)) * 255 + 0.5)


def _rescaled(image, image_module):
    """Java3D's ``rescaleImage``: scale a side over MAX_TEXTURE_DIM down to it (area averaging)."""
    width, height = image.size
    sx = np.float32(MAX_TEXTURE_DIM) / np.float32(width) if width > MAX_TEXTURE_DIM else np.float32(1.0)
    sy = np.float32(MAX_TEXTURE_DIM) / np.float32(height) if height > MAX_TEXTURE_DIM else np.float32(1.0)
    size = (int(np.floor(np.float32(width) * sx + 0.5)), int(np.floor(np.float32(height) * sy + 0.5)))
    return image.resize(size, image_module.Resampling.BOX)


def _check_text(owner: str, text) -> str:
    if not isinstance(text, str):
        raise TypeError(f"{owner}: text must be a str, got {type(text).__name__} {text!r}")
    return text


def _check_color(owner: str, color) -> Color3f:
    try:
        values = tuple(color)
    except TypeError:
        values = ()
    if len(values) != 3 or not all(is_number(v) for v in values):
        raise TypeError(f"{owner}: color must be a Color3f (or 3 numbers), got {type(color).__name__} {color!r}")
    bad = [name for name, v in zip(("Red", "Green", "Blue"), values) if not 0.0 <= float(v) <= 1.0]
    if bad:
        raise IllegalArgumentException(
            f"{owner}: Color parameter outside of expected range [0, 1]: {' '.join(bad)} (color {values})"
        )
    return Color3f(*(float(v) for v in values))


def _check_font(owner: str, font_name, font_size, font_style) -> None:
    if font_name is not None and not isinstance(font_name, str):
        raise TypeError(f"{owner}: fontName must be a str (a Java font name), got {type(font_name).__name__}")
    for what, value in (("fontSize", font_size), ("fontStyle", font_style)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{owner}: {what} must be an int, got {type(value).__name__} {value!r}")
    if font_size < 1:
        raise IllegalArgumentException(f"{owner}: fontSize must be at least 1 (points), got {font_size}")


class Text2D(Shape3D):
    """Java3D ``Text2D``: a Shape3D showing ``text`` on a textured rectangle in the plane z = 0.

    Parameters
    ----------
    text : str
        The string written into the texture.
    color : Color3f or (3,) float
        The colour of the text, each component in [0, 1].
    font_name : str or None
        A Java font name (``"SansSerif"``, ``"Serif"``, ``"Helvetica"`` ...);
        drawn with the bundled DejaVu Sans (see :mod:`scenegraph.utils.geometry.font`).
    font_size : int
        The font size in points; the text is about ``font_size *
        getRectangleScaleFactor()`` tall in virtual-world units.
    font_style : int
        ``Font.PLAIN``, ``Font.BOLD``, ``Font.ITALIC`` or ``Font.BOLD | Font.ITALIC``.

    The lower-left corner of the rectangle is at (0, 0, 0), the width along +X
    and the height along +Y; the module docstring lists what Java3D builds and
    where this port differs.

    Examples
    --------
    >>> from scenegraph.utils.geometry import Font
    >>> label = Text2D("Hello", Color3f(1, 1, 0), "SansSerif", 12, Font.BOLD)
    >>> label.getAppearance().getTexture().getWidth(), label.getAppearance().getTexture().getHeight()
    (64, 16)
    >>> [round(float(v), 4) for v in label.getGeometry().getCoordinates(0)[1]]  # the top-right corner
    [0.25, 0.0625, 0.0]
    """

    def __init__(self, text: str, color, font_name: str | None, font_size: int, font_style: int) -> None:
        super().__init__()
        owner = "Text2D(text, color, fontName, fontSize, fontStyle)"
        self._text = _check_text(owner, text)
        self._color = _check_color(owner, color)
        _check_font(owner, font_name, font_size, font_style)
        self._font_name, self._font_size, self._font_style = font_name, int(font_size), int(font_style)
        self._rectangle_scale_factor = _DEFAULT_SCALE
        self._v_width = self._v_height = 0
        self._set_text2d_capabilities()
        self._update_text2d()

    def _set_text2d_capabilities(self) -> None:
        self.set_capability(Shape3D.ALLOW_GEOMETRY_WRITE)
        self.set_capability(Shape3D.ALLOW_APPEARANCE_READ)
        self.set_capability(Shape3D.ALLOW_APPEARANCE_WRITE)

    # -- Java3D's setString / scale factor ------------------------------------------------------
    def set_string(self, text: str) -> None:
        """Java3D ``setString``: draw ``text`` instead, with the same colour and font.

        As in Java3D, the texture's image is replaced in place when the new
        image has the texture's size, else a new Texture2D (with the old one's
        boundary modes, filters, enable, anisotropic filter, filter4 function,
        boundary colour and user data) replaces the texture of the Appearance
        (or of its texture unit 0); the geometry is replaced only when the
        virtual size changed.  Works on a live Text2D (the capabilities it
        needs are set by the constructor).

        Raises IllegalStateException if the shape's Appearance has no texture
        (its Appearance was replaced by one without).
        """
        self._text = _check_text(f"{describe(self)}: setString", text)
        appearance = self.get_appearance()
        tex = appearance.get_texture() if appearance is not None else None
        if tex is None and appearance is not None:
            unit = appearance.get_texture_unit_state(0) if appearance.get_texture_unit_count() else None
            tex = unit.get_texture() if unit is not None else None
        if tex is None:
            raise IllegalStateException(
                f"{describe(self)}: setString needs the texture Text2D made, and its Appearance has none"
            )
        old_size = (self._v_width, self._v_height)
        image_component = self._setup_image()
        if (image_component.get_width(), image_component.get_height()) == (tex.get_width(), tex.get_height()):
            tex.set_image(0, image_component)
        else:
            new_tex = self._setup_texture(image_component)
            _copy_texture_state(tex, new_tex)
            if appearance.get_texture() is not None:
                appearance.set_texture(new_tex)
            else:
                appearance.get_texture_unit_state(0).set_texture(new_tex)
        if old_size != (self._v_width, self._v_height):
            self.set_geometry(self._setup_geometry())

    def get_string(self) -> str:
        """The text string (Java ``getString()``, since Java3D 1.2.1)."""
        return self._text

    def set_rectangle_scale_factor(self, new_scale_factor: float) -> None:
        """Java3D ``setRectangleScaleFactor``: virtual-world units per texture pixel; rebuilds the shape.

        Stored as a Java ``float`` (float32).  As in Java3D a new texture and
        a new geometry are made, and the texture is put into the existing
        Appearance.
        """
        if not is_number(new_scale_factor):
            raise TypeError(
                f"{describe(self)}: setRectangleScaleFactor takes a number, got {type(new_scale_factor).__name__}"
            )
        self._rectangle_scale_factor = np.float32(new_scale_factor)
        self._update_text2d()

    def get_rectangle_scale_factor(self) -> float:
        """The scale factor from texture pixels to virtual-world units (default 1/256 = 0.00390625)."""
        return float(self._rectangle_scale_factor)

    def get_color(self) -> Color3f:
        """A copy of the text colour (Java ``getColor()``, since Java3D 1.2.1)."""
        return Color3f(self._color)

    def get_font_name(self) -> str | None:
        """The font name given (Java ``getFontName()``)."""
        return self._font_name

    def get_font_size(self) -> int:
        """The font size in points (Java ``getFontSize()``)."""
        return self._font_size

    def get_font_style(self) -> int:
        """The font style (Java ``getFontStyle()``)."""
        return self._font_style

    string = property(lambda self: self.get_string(), lambda self, v: self.set_string(v))
    rectangle_scale_factor = property(
        lambda self: self.get_rectangle_scale_factor(), lambda self, v: self.set_rectangle_scale_factor(v)
    )
    color = property(lambda self: self.get_color(), doc="Read-only: a copy of the text colour.")
    font_name = property(lambda self: self.get_font_name(), doc="Read-only: the font name.")
    font_size = property(lambda self: self.get_font_size(), doc="Read-only: the font size in points.")
    font_style = property(lambda self: self.get_font_style(), doc="Read-only: the font style.")

    # -- cloneTree --------------------------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Text2D":
        """Java3D ``cloneNode`` (issue 655): a Text2D with this one's text, colour, font and scale factor.

        Its geometry and appearance are this one's, shared or copied by the
        cloneTree rules (``duplicateNode``).
        """
        clone = type(self).__new__(type(self))
        Shape3D.__init__(clone)
        clone._set_text2d_capabilities()
        clone.duplicate_node(self, force_duplicate)
        return clone

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._text, self._color = original._text, Color3f(original._color)
        self._font_name, self._font_size, self._font_style = (
            original._font_name, original._font_size, original._font_style
        )
        self._rectangle_scale_factor = original._rectangle_scale_factor
        self._v_width, self._v_height = original._v_width, original._v_height

    # -- Java3D's private set-up steps ---------------------------------------------------------------
    def _update_text2d(self) -> None:
        """``updateText2D``: image, texture, geometry, then the appearance."""
        texture = self._setup_texture(self._setup_image())
        self.set_geometry(self._setup_geometry())
        self.set_appearance(self._setup_appearance(texture))

    def _setup_image(self) -> ImageComponent2D:
        """``setupImage``: the text drawn into a power-of-two RGBA image; sets the virtual size."""
        image_module, image_draw, _ = _pil()
        width, ascent, descent = text_metrics(self._text, self._font_name, self._font_size, self._font_style)
        width, height = _power_of_two(width), _power_of_two(ascent + descent)
        image = image_module.new("RGBA", (width, height), (0, 0, 0, 0))
        draw = image_draw.Draw(image)
        draw.fontmode = "1"  # no antialiasing: Java2D's default on a BufferedImage
        fill = (*(_awt_component(c) for c in self._color), 255)
        face = _face(self._font_name, self._font_size, self._font_style)
        draw.text((0, height - descent), self._text, fill=fill, font=face, anchor="ls")
        self._v_width, self._v_height = width, height
        if width > MAX_TEXTURE_DIM or height > MAX_TEXTURE_DIM:
            image = _rescaled(image, image_module)
        image_component = ImageComponent2D(ImageComponent.FORMAT_RGBA, image)
        image_component.set_capability(ImageComponent.ALLOW_SIZE_READ)
        return image_component

    @staticmethod
    def _setup_texture(image_component: ImageComponent2D) -> Texture2D:
        """``setupTexture``: a BASE_LEVEL RGBA Texture2D of the image, linear filters, enabled."""
        t2d = Texture2D(Texture.BASE_LEVEL, Texture.RGBA, image_component.get_width(), image_component.get_height())
        t2d.set_min_filter(Texture.BASE_LEVEL_LINEAR)
        t2d.set_mag_filter(Texture.BASE_LEVEL_LINEAR)
        t2d.set_image(0, image_component)
        t2d.set_enable(True)
        for bit in (
            Texture.ALLOW_IMAGE_WRITE, Texture.ALLOW_SIZE_READ, Texture.ALLOW_ENABLE_READ,
            Texture.ALLOW_BOUNDARY_MODE_READ, Texture.ALLOW_FILTER_READ, Texture.ALLOW_BOUNDARY_COLOR_READ,
            Texture.ALLOW_ANISOTROPIC_FILTER_READ, Texture.ALLOW_FILTER4_READ,
        ):  # fmt: skip
            t2d.set_capability(bit)
        return t2d

    def _setup_geometry(self) -> QuadArray:
        """``setupGeometry``: the rectangle of the virtual size times the scale factor (float32)."""
        rect_width = np.float32(self._v_width) * self._rectangle_scale_factor
        rect_height = np.float32(self._v_height) * self._rectangle_scale_factor
        verts = np.array(
            [(rect_width, 0, 0), (rect_width, rect_height, 0), (0, rect_height, 0), (0, 0, 0)], dtype=np.float32
        )
        rect = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_2)
        rect.set_coordinates(0, verts.astype(np.float64))
        rect.set_texture_coordinates(0, 0, _TEX_COORDS)
        return rect

    def _setup_appearance(self, t2d: Texture2D) -> Appearance:
        """``setupAppearance``: a new blended, unlit Appearance the first time, else just the new texture."""
        appearance = self.get_appearance()
        if appearance is None:
            transparency = TransparencyAttributes()
            transparency.set_transparency_mode(TransparencyAttributes.BLENDED)
            transparency.set_transparency(0.0)
            appearance = Appearance()
            appearance.set_transparency_attributes(transparency)
            appearance.set_texture(t2d)
            material = Material()
            material.set_lighting_enable(False)
            appearance.set_material(material)
            appearance.set_capability(Appearance.ALLOW_TEXTURE_WRITE)
            appearance.set_capability(Appearance.ALLOW_TEXTURE_READ)
            appearance.set_capability_is_frequent(Appearance.ALLOW_TEXTURE_READ)
        else:
            appearance.set_texture(t2d)
        return appearance


def _copy_texture_state(old: Texture, new: Texture) -> None:
    """What Java3D's ``setString`` copies from the old texture to a new one (not the mipmap state)."""
    new.set_boundary_mode_s(old.get_boundary_mode_s())
    new.set_boundary_mode_t(old.get_boundary_mode_t())
    new.set_min_filter(old.get_min_filter())
    new.set_mag_filter(old.get_mag_filter())
    new.set_enable(old.get_enable())
    new.set_anisotropic_filter_mode(old.get_anisotropic_filter_mode())
    new.set_anisotropic_filter_degree(old.get_anisotropic_filter_degree())
    if old.get_filter4_func_points_count() > 0:
        new.set_filter4_func(old.get_filter4_func())
    new.set_boundary_color(old.get_boundary_color(Color4f()))
    new.set_user_data(old.get_user_data())
