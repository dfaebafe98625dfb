"""Textures as node components (Java3D ``Texture``, ``Texture2D``, ``TextureAttributes``, ...).

This module is the data model only: it holds and validates what Java3D holds,
with Java3D's defaults, capability bits and exceptions.  Drawing textures is
the renderer's job; it reads the state through the public getters or the
package-internal helpers documented on :class:`Texture` (``_level_rgba``,
``_level0_rgba``, ``_is_rgba``, ``_is_complete``).

Capability rule (Java3D's ``SceneGraphObject`` capability bits): on a fresh
object every getter and setter works.  Once the object is live or compiled, a
getter needs its READ bit (all READ bits are set by default) and a
capability-guarded setter its WRITE bit, else
:class:`~scenegraph.exceptions.CapabilityNotSetException`.  Several Texture and
TexCoordGeneration setters have no WRITE bit at all in Java3D (boundary modes,
filters, mipmap mode, boundary colour, anisotropy, generation mode and
format): on a live or compiled object they always raise
:class:`~scenegraph.exceptions.RestrictedAccessException`, as in Java3D.

Non-power-of-two sizes
----------------------
Since Java3D 1.5 a texture's width and height need not be powers of two, and
this mirror accepts any size >= 1 (Java3D 1.3/1.4 threw IllegalArgumentException
for other sizes).  Each mipmap level is ``floor(size / 2)`` of the one above
(at least 1), so a 6x10 texture has 4 levels: 6x10, 3x5, 1x2, 1x1.  Old
graphics cards without NPOT support ignored such textures; a modern OpenGL
renderer draws them.  (``TextureLoader`` still rescales images to a power of
two unless told ``ALLOW_NON_POWER_OF_TWO``; see :mod:`scenegraph.texture_loader`.)

Differences from Java3D (all classes)
-------------------------------------
* Enumerated values are checked everywhere (IllegalArgumentException); Java3D
  does not check ``setMipMapMode``, TexCoordGeneration's constructor generation
  mode or ``setFormat``, and stores whatever it is given there.
* ``Texture()``/``Texture2D()`` (no size) report width = height = 0, as
  Java3D's documentation says (Java3D's code answers 1); they hold no image
  array, so ``set_image`` raises IllegalArgumentException as in Java3D.
* A mipmap level outside ``0 .. levels-1`` raises IndexError (Java3D's
  ArrayIndexOutOfBoundsException), as do combine operand indices outside 0..2
  (IndexOutOfBoundsException).
* ``set_images`` checks every image before storing any; Java3D stores the
  levels one by one and stops at the first bad one.
* Java3D throws IllegalArgumentException when a Texture whose levels are not
  all set goes live; here going live never raises, and :meth:`Texture._is_complete`
  tells the renderer whether the texture can be drawn.
* Colours (boundary, blend) and planes are stored rounded to float32 (Color4f,
  Vector4f); LOD values and the anisotropic degree are kept as Python floats.
* Getters that fill a Java out-parameter (``getBoundaryColor(Color4f)``) fill
  it and also return it; with no argument they return a new object (a copy).
"""

from __future__ import annotations

import numpy as np

from .._naming import camel_name, java_property
from ..exceptions import (
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    RestrictedAccessException,
)
from .image_component import ImageComponent, ImageComponent2D
from ..math.transform3d import Transform3D
from ..math.vecmath import Color4f, Point2f, Point3f, Vector4f, to_floats
from .appearance import _accessors, _bool, _choice, _init_from, _int, _jfloat, _named, _raises
from ..core.scene_graph_object import NodeComponent, describe

__all__ = ["Texture", "Texture2D", "TextureAttributes", "TexCoordGeneration", "TextureUnitState"]


# -- helpers ------------------------------------------------------------------------------------


def _not_live(obj, what: str) -> None:
    """Java3D's ``checkForLiveOrCompiled``: RestrictedAccessException once live or compiled."""
    if obj._live_count or obj._compiled:
        state = "live" if obj._live_count else "compiled"
        raise RestrictedAccessException(
            f"{describe(obj)}: {what} is not allowed on a {state} {type(obj).__name__}; Java3D allows it "
            "only before the object is made live or compiled (no capability bit permits it)"
        )


def _fixed_accessors(stem: str, cap: str, coerce, doc: str):
    """A getter guarded by ``ALLOW_<cap>_READ`` and a setter allowed only before live/compiled."""
    attr, read = "_" + stem, f"ALLOW_{cap}_READ"
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)
    kind, rule = coerce.kind, getattr(coerce, "doc", "")

    def getter(self):
        self._check_cap(getattr(self, read), jget)
        return getattr(self, attr)

    def setter(self, value):
        _not_live(self, jset)
        setattr(self, attr, coerce(self, jset, value))
        self._changed()

    getter = _named(
        getter, "get_" + stem, f"Java3D ``{jget}()``: {doc}.\n\nReturns\n-------\n{kind}" + _raises(read)
    )
    setter = _named(
        setter,
        "set_" + stem,
        f"Java3D ``{jset}()``: set {doc}.\n\nParameters\n----------\nvalue : {kind}\n    "
        + (rule[:1].upper() + rule[1:] + "." if rule else "The new value.")
        + "\n\nRaises\n------\nRestrictedAccessException\n    If the object is live or compiled (Java3D has "
        "no capability bit for this)."
        + ("\nIllegalArgumentException\n    If the value is not one of these." if rule.startswith("one of")
           else ""),
    )
    return getter, setter


def _choice_of(attr: str, doc: str):
    """Like ``_choice`` but reading the allowed constant names from ``type(obj).<attr>`` at call time."""

    def coerce(obj, what, value):
        return _choice(*getattr(obj, attr))(obj, what, value)

    coerce.kind = "int"
    coerce.doc = doc
    return coerce


def _f32(values) -> tuple:
    return tuple(float(np.float32(v)) for v in values)


def _four(obj, what: str, args, noun: str = "a Color4f") -> tuple:
    """Four floats from ``(tuple4)`` or ``(a, b, c, d)``, rounded to float32."""
    label = f"{describe(obj)}: {what}"
    if len(args) == 1:
        values = to_floats(args[0], 4, label)
    elif len(args) == 4:
        values = to_floats(args, 4, label)
    else:
        raise TypeError(
            f"{label} takes {noun} (or any 4 numbers as one sequence) or 4 floats, got {len(args)} arguments"
        )
    return _f32(values)


def _fill(target, values, new):
    """Copy ``values`` into ``target`` (a vecmath tuple, list or array) or into a new ``new``."""
    if target is None:
        return new(values)
    new(values).get(target)
    return target


def _combine_scale(obj, what, value) -> int:
    value = _int(obj, what, value)
    if value not in (1, 2, 4):
        raise IllegalArgumentException(f"{describe(obj)}: {what}({value}): the scale must be 1, 2 or 4")
    return value


_combine_scale.kind, _combine_scale.doc = "int", "1, 2 or 4"


def _levels_npot(n: int) -> int:
    """Java3D ``Texture.getLevelsNPOT``: how many times ``n`` halves (floor) before reaching 1."""
    levels = 0
    while n > 1:
        n //= 2
        levels += 1
    return levels


def _expand_rgba(data: np.ndarray, fmt: int) -> np.ndarray:
    """(H, W, C) uint8 image data -> (H, W, 4) uint8 as OpenGL expands the texture ``fmt``.

    Channel counts: 1 (L), 2 (LA), 3 (RGB), 4 (RGBA).  The "first" channel is R or L
    (OpenGL takes R as luminance/intensity), alpha the last channel of LA/RGBA data.
    """
    h, w, c = data.shape
    out = np.empty((h, w, 4), dtype=np.uint8)
    first = data[..., 0]
    alpha = data[..., c - 1] if c in (2, 4) else None
    if fmt in (Texture.RGB, Texture.RGBA):
        out[..., :3] = data[..., :3] if c >= 3 else first[..., None]
        out[..., 3] = alpha if (fmt == Texture.RGBA and alpha is not None) else 255
    elif fmt in (Texture.LUMINANCE, Texture.LUMINANCE_ALPHA):
        out[..., :3] = first[..., None]
        out[..., 3] = alpha if (fmt == Texture.LUMINANCE_ALPHA and alpha is not None) else 255
    elif fmt == Texture.ALPHA:
        out[..., :3] = 255
        out[..., 3] = alpha if alpha is not None else (first if c == 1 else 255)
    else:  # INTENSITY
        out[...] = first[..., None]
    return out


# -- Texture ------------------------------------------------------------------------------------


class Texture(NodeComponent):
    """Java3D ``Texture`` (abstract): images, filters, boundary and mipmap state of a texture.

    Use :class:`Texture2D`.  ``Texture2D()`` has no size (width = height = 0) and
    cannot hold images; ``Texture2D(mip_map_mode, format, width, height[,
    boundary_width])`` makes an empty texture whose level images are then set
    with :meth:`set_image` / :meth:`set_images` (or use
    :class:`~scenegraph.texture_loader.TextureLoader`).

    Defaults (Java3D's ``Texture`` constructor): enable true, mipmap mode BASE_LEVEL, format RGB,
    boundary modes WRAP/WRAP, min and mag filter BASE_LEVEL_POINT, boundary
    colour (0, 0, 0, 0), boundary width 0, base level 0, maximum level
    ``levels - 1`` with MULTI_LEVEL_MIPMAP (``floor(log2(max(w, h)))``) and 0 with
    BASE_LEVEL, LOD range [-1000, 1000], LOD offset (0, 0, 0), anisotropic
    mode ANISOTROPIC_NONE with degree 1.0, no sharpen or filter4 function.

    Sizes and levels: any width/height >= 1 (non-power-of-two included, as
    since Java3D 1.5).  With BASE_LEVEL there is one image (level 0); with
    MULTI_LEVEL_MIPMAP there are ``max(levels(w), levels(h)) + 1`` where each level
    is ``floor`` of half the previous (min 1).  A level's image must be exactly
    that size plus ``2 * boundary_width`` in each dimension.

    Memory: a texture costs what its level ImageComponent2Ds hold (4 bytes a
    texel for RGB, RGBA and LUMINANCE_ALPHA images, 1 for single-channel ones;
    a MULTI_LEVEL_MIPMAP chain adds a third), plus, once drawn, the GL driver's
    RGBA8 copy: 4 bytes a texel, +1/3 with mipmaps (uploaded or generated).
    With a software GL (Mesa's llvmpipe) that copy is in the process's memory.
    The renderer uploads each level in bands of rows (``_level_rgba(level,
    rows)``), so drawing adds no other full-size copy.

    Renderer contract (package-internal)
    ------------------------------------
    ``_level_rgba(level)`` / ``_level0_rgba()`` return the level's image as a new
    C-contiguous ``(H, W, 4) uint8`` array in **OpenGL order: row 0 is the bottom
    row of the texture (t = 0), column 0 is s = 0** -- ready for ``glTexImage2D``.
    An ImageComponent2D always stores its picture top row first; with
    ``y_up=False`` (Java3D's default) that top row is the top of the texture
    (t = 1), so the rows are flipped; with ``y_up=True`` the stored rows are
    taken as already bottom-first and are not flipped (a normal picture then
    appears upside down, exactly as in Java3D).  Channels are expanded from the
    texture format the way OpenGL does: RGB -> alpha 255; LUMINANCE -> (L, L, L,
    255); LUMINANCE_ALPHA -> (L, L, L, A); INTENSITY -> (I, I, I, I); ALPHA ->
    (255, 255, 255, A) (OpenGL leaves the fragment colour unchanged there, which
    MODULATE with white reproduces); L/I come from the image's first channel (R).
    ``_is_rgba`` (a property) is True when the alpha channel carries data.
    """

    ALLOW_ENABLE_READ = 0
    ALLOW_ENABLE_WRITE = 1
    ALLOW_BOUNDARY_MODE_READ = 2
    ALLOW_FILTER_READ = 3
    ALLOW_IMAGE_READ = 4
    ALLOW_MIPMAP_MODE_READ = 5
    ALLOW_BOUNDARY_COLOR_READ = 6
    ALLOW_IMAGE_WRITE = 7
    ALLOW_SIZE_READ = 8
    ALLOW_FORMAT_READ = 9
    ALLOW_LOD_RANGE_READ = 10
    ALLOW_LOD_RANGE_WRITE = 11
    ALLOW_ANISOTROPIC_FILTER_READ = 12
    ALLOW_SHARPEN_TEXTURE_READ = 13
    ALLOW_FILTER4_READ = 14

    FASTEST = 0
    NICEST = 1
    BASE_LEVEL_POINT = 2
    BASE_LEVEL_LINEAR = 3
    MULTI_LEVEL_POINT = 4
    MULTI_LEVEL_LINEAR = 5
    LINEAR_SHARPEN = 9
    LINEAR_SHARPEN_RGB = 10
    LINEAR_SHARPEN_ALPHA = 11
    FILTER4 = 12

    CLAMP = 2
    WRAP = 3
    CLAMP_TO_EDGE = 4
    CLAMP_TO_BOUNDARY = 5

    BASE_LEVEL = 1
    MULTI_LEVEL_MIPMAP = 2

    INTENSITY = 1
    LUMINANCE = 2
    ALPHA = 3
    LUMINANCE_ALPHA = 4
    RGB = 5
    RGBA = 6

    ANISOTROPIC_NONE = 0
    ANISOTROPIC_SINGLE_VALUE = 1

    _READ_CAPS = (0, 2, 3, 4, 5, 6, 8, 9, 10, 12, 13, 14)

    _MIN_FILTERS = (
        "FASTEST", "NICEST", "BASE_LEVEL_POINT", "BASE_LEVEL_LINEAR", "MULTI_LEVEL_POINT",
        "MULTI_LEVEL_LINEAR", "FILTER4",
    )  # fmt: skip
    _MAG_FILTERS = (
        "FASTEST", "NICEST", "BASE_LEVEL_POINT", "BASE_LEVEL_LINEAR", "LINEAR_SHARPEN",
        "LINEAR_SHARPEN_RGB", "LINEAR_SHARPEN_ALPHA", "FILTER4",
    )  # fmt: skip
    _FORMATS = ("INTENSITY", "LUMINANCE", "ALPHA", "LUMINANCE_ALPHA", "RGB", "RGBA")
    _MIPMAP_MODES = ("BASE_LEVEL", "MULTI_LEVEL_MIPMAP")
    _IMAGE_TYPE: type = ImageComponent  # the image class a level takes (Texture2D: ImageComponent2D)

    def __init__(self, *args, **kwargs) -> None:
        if type(self) is Texture:
            raise TypeError("Texture is abstract: use Texture2D")
        super().__init__()
        self._enable = True
        self._width = 0
        self._height = 0
        self._format = Texture.RGB
        self._mip_map_mode = Texture.BASE_LEVEL
        self._boundary_width = 0
        self._boundary_mode_s = Texture.WRAP
        self._boundary_mode_t = Texture.WRAP
        self._min_filter = Texture.BASE_LEVEL_POINT
        self._mag_filter = Texture.BASE_LEVEL_POINT
        self._boundary_color = (0.0, 0.0, 0.0, 0.0)
        self._images: list | None = None  # None: no size (the no-argument constructor)
        self._max_mipmap_levels = 0
        self._base_level = 0
        self._maximum_level = 0
        self._minimum_lod = -1000.0
        self._maximum_lod = 1000.0
        self._lod_offset = (0.0, 0.0, 0.0)
        self._anisotropic_filter_mode = Texture.ANISOTROPIC_NONE
        self._anisotropic_filter_degree = 1.0
        self._sharpen_texture_func: tuple = ()
        self._filter4_func: tuple | None = None
        params = ("mip_map_mode", "format", "width", "height", "boundary_width")
        cls = type(self).__name__
        if len(args) not in (0, 4, 5):
            raise TypeError(
                f"{cls}() takes 0, 4 (mipMapMode, format, width, height) or 5 (+ boundaryWidth) "
                f"positional arguments, got {len(args)}"
            )
        values = dict(zip(params, args))
        for key, value in kwargs.items():
            if key not in params:
                raise TypeError(
                    f"{cls}() got an unexpected keyword argument {key!r}; expected one of {params}"
                )
            if key in values:
                raise TypeError(f"{cls}() got multiple values for argument {key!r}")
            values[key] = value
        if values:
            missing = [p for p in params[:4] if p not in values]
            if missing:
                raise TypeError(f"{cls}() needs mip_map_mode, format, width and height; missing {missing}")
            self._initialize(values["mip_map_mode"], values["format"], values["width"], values["height"],
                             values.get("boundary_width", 0))  # fmt: skip

    def _initialize(self, mip_map_mode, fmt, width, height, boundary_width) -> None:
        what = f"{type(self).__name__}()"
        mip_map_mode = _choice(*self._MIPMAP_MODES)(self, what, mip_map_mode)
        fmt = _choice(*self._FORMATS)(self, what, fmt)
        width, height = _int(self, what, width), _int(self, what, height)
        if width < 1:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: width must be greater than 0, got {width}"
            )
        if height < 1:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: height must be greater than 0, got {height}"
            )
        boundary_width = _int(self, what, boundary_width)
        if boundary_width not in (0, 1):
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: boundary width must be 0 or 1, got {boundary_width}"
            )
        self._mip_map_mode, self._format = mip_map_mode, fmt
        self._width, self._height, self._boundary_width = width, height, boundary_width
        self._max_mipmap_levels = max(_levels_npot(width), _levels_npot(height)) + 1
        self._base_level = 0
        if mip_map_mode == Texture.MULTI_LEVEL_MIPMAP:
            self._maximum_level = self._max_mipmap_levels - 1
            self._images = [None] * self._max_mipmap_levels
        else:
            self._maximum_level = 0
            self._images = [None]

    def _live_refs(self):
        return tuple(img for img in (self._images or ()) if img is not None)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """The images are shared or copied by the cloneTree rules."""
        from ..core.clone import get_node_component

        super()._duplicate_attributes(original, force_duplicate)
        if original._images is not None:
            self._images = [get_node_component(img, force_duplicate) for img in original._images]

    def _duplicate_child(self) -> bool:
        return self._duplicate_on_clone_tree or any(
            img is not None and img._duplicate_child() for img in self._live_refs()
        )

    # -- enable, boundary modes, filters --------------------------------------------------------
    get_enable, set_enable = _accessors("enable", "ENABLE", _bool, "whether texture mapping is enabled")
    get_boundary_mode_s, set_boundary_mode_s = _fixed_accessors(
        "boundary_mode_s",
        "BOUNDARY_MODE",
        _choice("CLAMP", "WRAP", "CLAMP_TO_EDGE", "CLAMP_TO_BOUNDARY"),
        "the boundary mode of the S coordinate",
    )
    get_boundary_mode_t, set_boundary_mode_t = _fixed_accessors(
        "boundary_mode_t",
        "BOUNDARY_MODE",
        _choice("CLAMP", "WRAP", "CLAMP_TO_EDGE", "CLAMP_TO_BOUNDARY"),
        "the boundary mode of the T coordinate",
    )
    get_min_filter, set_min_filter = _fixed_accessors(
        "min_filter",
        "FILTER",
        _choice_of("_MIN_FILTERS", "one of " + ", ".join(_MIN_FILTERS)),
        "the minification filter",
    )
    get_mag_filter, set_mag_filter = _fixed_accessors(
        "mag_filter",
        "FILTER",
        _choice_of("_MAG_FILTERS", "one of the magnification filters (Texture2D adds LINEAR_DETAIL*)"),
        "the magnification filter",
    )
    get_anisotropic_filter_mode, set_anisotropic_filter_mode = _fixed_accessors(
        "anisotropic_filter_mode",
        "ANISOTROPIC_FILTER",
        _choice("ANISOTROPIC_NONE", "ANISOTROPIC_SINGLE_VALUE"),
        "the anisotropic filter mode",
    )

    def set_mip_map_mode(self, mip_map_mode) -> None:
        """Java3D ``setMipMapMode``: BASE_LEVEL or MULTI_LEVEL_MIPMAP.

        As in Java3D, switching to MULTI_LEVEL_MIPMAP grows the image array to all
        levels (new levels empty) but leaves the maximum level where it was (set
        it with :meth:`set_maximum_level`); switching to BASE_LEVEL keeps only
        level 0 and resets base and maximum level to 0.

        Raises
        ------
        RestrictedAccessException
            If the texture is live or compiled.
        IllegalArgumentException
            If the mode is not BASE_LEVEL or MULTI_LEVEL_MIPMAP (Java3D does not check).
        """
        _not_live(self, "setMipMapMode")
        mode = _choice(*self._MIPMAP_MODES)(self, "setMipMapMode", mip_map_mode)
        if mode == self._mip_map_mode:
            return
        self._mip_map_mode = mode
        if self._images is not None:
            keep = self._max_mipmap_levels if mode == Texture.MULTI_LEVEL_MIPMAP else 1
            old = self._images
            self._images = (old + [None] * keep)[:keep]
            for dropped in old[keep:]:
                self._swap_ref(dropped, None)
        if mode == Texture.BASE_LEVEL:
            self._base_level = self._maximum_level = 0
        self._changed()

    def get_mip_map_mode(self) -> int:
        """Java3D ``getMipMapMode()``: BASE_LEVEL or MULTI_LEVEL_MIPMAP.

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_MIPMAP_MODE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_MIPMAP_MODE_READ, "getMipMapMode")
        return self._mip_map_mode

    # -- size and format ------------------------------------------------------------------------
    def get_width(self) -> int:
        """Java3D ``getWidth()``: width of level 0 without the boundary (0 for ``Texture2D()``).

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_SIZE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_SIZE_READ, "getWidth")
        return self._width

    def get_height(self) -> int:
        """Java3D ``getHeight()``: height of level 0 without the boundary (0 for ``Texture2D()``).

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_SIZE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_SIZE_READ, "getHeight")
        return self._height

    def get_boundary_width(self) -> int:
        """Java3D ``getBoundaryWidth()``: 0 or 1.

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_SIZE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_SIZE_READ, "getBoundaryWidth")
        return self._boundary_width

    def get_format(self) -> int:
        """Java3D ``getFormat()``: INTENSITY, LUMINANCE, ALPHA, LUMINANCE_ALPHA, RGB or RGBA.

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_FORMAT_READ`` is not set.
        """
        self._check_cap(self.ALLOW_FORMAT_READ, "getFormat")
        return self._format

    def num_mip_map_levels(self) -> int:
        """Java3D ``numMipMapLevels()``: ``maximum level - base level + 1`` (1 with BASE_LEVEL).

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_SIZE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_SIZE_READ, "numMipMapLevels")
        return self._maximum_level - self._base_level + 1

    def _level_size(self, level: int) -> tuple[int, int]:
        """(width, height) of ``level`` without the boundary."""
        return max(self._width >> level, 1), max(self._height >> level, 1)

    # -- images ---------------------------------------------------------------------------------
    def _no_size(self, what: str) -> IllegalArgumentException:
        return IllegalArgumentException(
            f"{describe(self)}: {what}: this texture has no size and so no image levels; make it with "
            f"{type(self).__name__}(mipMapMode, format, width, height)"
        )

    def _checked_image(self, what: str, level, image):
        """Validate (level, image) for setImage/setImages; return the int level."""
        if self._images is None:
            raise self._no_size(what)
        level = _int(self, what, level)
        if not 0 <= level < len(self._images):
            raise IndexError(
                f"{describe(self)}: {what}: mipmap level {level} is out of range 0..{len(self._images) - 1}"
            )
        if image is None:
            return level
        if not isinstance(image, self._IMAGE_TYPE):
            raise TypeError(
                f"{describe(self)}: {what}: level images must be {self._IMAGE_TYPE.__name__} objects, "
                f"got {type(image).__name__}"
            )
        w, h = self._level_size(level)
        border = 2 * self._boundary_width
        if (image._width - border, image._height - border) != (w, h):
            extra = f" plus a {self._boundary_width}-texel boundary" if border else ""
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: the image for level {level} is {image._width}x{image._height}, "
                f"but level {level} of this {self._width}x{self._height} texture must be {w}x{h}{extra}"
            )
        if self._live_count and getattr(image, "_used_by_off_screen", False):
            raise IllegalSharingException(
                f"{describe(self)}: {what}: the image is a Canvas3D's off-screen buffer and cannot be used "
                "by a live texture"
            )
        return level

    def set_image(self, level, image) -> None:
        """Java3D ``setImage(level, image)``: the image of one mipmap level (None clears it).

        Parameters
        ----------
        level : int
            0 is the base level.
        image : ImageComponent2D or None
            Exactly the level's size (``max(w >> level, 1)`` by ``max(h >> level, 1)``,
            plus twice the boundary width).

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_IMAGE_WRITE`` is not set.
        IllegalArgumentException
            If the texture has no size (``Texture2D()``) or the image has the wrong size.
        IndexError
            If ``level`` is not a level of this texture (Java's ArrayIndexOutOfBoundsException).
        TypeError
            If ``image`` is not an ImageComponent2D.
        IllegalSharingException
            If the texture is live and the image is a Canvas3D's off-screen buffer.
        """
        self._check_cap(self.ALLOW_IMAGE_WRITE, "setImage")
        level = self._checked_image("setImage", level, image)
        old = self._images[level]
        self._images[level] = image
        self._swap_ref(old, image)
        self._changed()

    def get_image(self, level):
        """Java3D ``getImage(level)``: the ImageComponent of a level, or None.

        Returns None for every level of a texture without size (``Texture2D()``).

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_IMAGE_READ`` is not set.
        IndexError
            If ``level`` is not a level of this texture.
        """
        self._check_cap(self.ALLOW_IMAGE_READ, "getImage")
        if self._images is None:
            return None
        level = _int(self, "getImage", level)
        if not 0 <= level < len(self._images):
            raise IndexError(
                f"{describe(self)}: getImage: mipmap level {level} is out of range 0..{len(self._images) - 1}"
            )
        return self._images[level]

    def set_images(self, images) -> None:
        """Java3D ``setImages(ImageComponent[])``: the images of all levels at once.

        ``len(images)`` must be the number of levels (1 with BASE_LEVEL).  Every
        image is checked before any is stored.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_IMAGE_WRITE`` is not set.
        IllegalArgumentException
            If ``images`` is None, has the wrong length, or an image has the wrong size.
        TypeError, IllegalSharingException
            As :meth:`set_image`.
        """
        self._check_cap(self.ALLOW_IMAGE_WRITE, "setImages")
        if images is None:
            raise IllegalArgumentException(f"{describe(self)}: setImages: the image array is null")
        images = list(images)
        if self._images is None:
            raise self._no_size("setImages")
        if len(images) != len(self._images):
            raise IllegalArgumentException(
                f"{describe(self)}: setImages: got {len(images)} images, this texture has "
                f"{len(self._images)} levels"
            )
        for level, image in enumerate(images):
            self._checked_image("setImages", level, image)
        old = self._images
        self._images = images
        for new in images:
            self._swap_ref(None, new)
        for gone in old:
            self._swap_ref(gone, None)
        self._changed()

    def get_images(self):
        """Java3D ``getImages()``: a list with every level's image (None where unset), or None without size.

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_IMAGE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_IMAGE_READ, "getImages")
        return None if self._images is None else list(self._images)

    # -- boundary colour ------------------------------------------------------------------------
    def set_boundary_color(self, *args) -> None:
        """Java3D ``setBoundaryColor(Color4f)`` / ``(r, g, b, a)``: used by CLAMP / CLAMP_TO_BOUNDARY.

        Raises
        ------
        RestrictedAccessException
            If the texture is live or compiled.
        """
        _not_live(self, "setBoundaryColor")
        self._boundary_color = _four(self, "setBoundaryColor", args)
        self._changed()

    def get_boundary_color(self, color=None):
        """Java3D ``getBoundaryColor(Color4f)``: fill ``color`` (and return it), or return a new Color4f.

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_BOUNDARY_COLOR_READ`` is not set.
        """
        self._check_cap(self.ALLOW_BOUNDARY_COLOR_READ, "getBoundaryColor")
        return _fill(color, self._boundary_color, Color4f)

    # -- LOD range ------------------------------------------------------------------------------
    def set_base_level(self, level) -> None:
        """Java3D ``setBaseLevel``: the lowest mipmap level used.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_LOD_RANGE_WRITE`` is not set.
        IllegalArgumentException
            If ``level < 0`` or ``level > get_maximum_level()``.
        """
        self._check_cap(self.ALLOW_LOD_RANGE_WRITE, "setBaseLevel")
        level = _int(self, "setBaseLevel", level)
        if level < 0 or level > self._maximum_level:
            raise IllegalArgumentException(
                f"{describe(self)}: setBaseLevel({level}): must be in 0..maximumLevel ({self._maximum_level})"
            )
        self._base_level = level
        self._changed()

    def get_base_level(self) -> int:
        """Java3D ``getBaseLevel()``.  Needs ``ALLOW_LOD_RANGE_READ`` when live or compiled."""
        self._check_cap(self.ALLOW_LOD_RANGE_READ, "getBaseLevel")
        return self._base_level

    def set_maximum_level(self, level) -> None:
        """Java3D ``setMaximumLevel``: the highest mipmap level used.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_LOD_RANGE_WRITE`` is not set.
        IllegalArgumentException
            If ``level < get_base_level()``, ``level >= `` the number of levels the size
            allows, or the mode is BASE_LEVEL and ``level != 0``.
        """
        self._check_cap(self.ALLOW_LOD_RANGE_WRITE, "setMaximumLevel")
        level = _int(self, "setMaximumLevel", level)
        if level < self._base_level or level >= self._max_mipmap_levels:
            raise IllegalArgumentException(
                f"{describe(self)}: setMaximumLevel({level}): must be in baseLevel ({self._base_level}).."
                f"{self._max_mipmap_levels - 1} (log2 of the largest dimension)"
            )
        if self._mip_map_mode == Texture.BASE_LEVEL and level != 0:
            raise IllegalArgumentException(
                f"{describe(self)}: setMaximumLevel({level}): a BASE_LEVEL texture's maximum level must be 0"
            )
        self._maximum_level = level
        self._changed()

    def get_maximum_level(self) -> int:
        """Java3D ``getMaximumLevel()``.  Needs ``ALLOW_LOD_RANGE_READ`` when live or compiled."""
        self._check_cap(self.ALLOW_LOD_RANGE_READ, "getMaximumLevel")
        return self._maximum_level

    def set_minimum_lod(self, lod) -> None:
        """Java3D ``setMinimumLOD``: the lower end of the LOD range.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_LOD_RANGE_WRITE`` is not set.
        IllegalArgumentException
            If ``lod > get_maximum_lod()``.
        """
        self._check_cap(self.ALLOW_LOD_RANGE_WRITE, "setMinimumLOD")
        lod = _jfloat(self, "setMinimumLOD", lod)
        if lod > self._maximum_lod:
            raise IllegalArgumentException(
                f"{describe(self)}: setMinimumLOD({lod}): greater than the maximum LOD {self._maximum_lod}"
            )
        self._minimum_lod = lod
        self._changed()

    def get_minimum_lod(self) -> float:
        """Java3D ``getMinimumLOD()``.  Needs ``ALLOW_LOD_RANGE_READ`` when live or compiled."""
        self._check_cap(self.ALLOW_LOD_RANGE_READ, "getMinimumLOD")
        return self._minimum_lod

    def set_maximum_lod(self, lod) -> None:
        """Java3D ``setMaximumLOD``: the upper end of the LOD range.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_LOD_RANGE_WRITE`` is not set.
        IllegalArgumentException
            If ``lod < get_minimum_lod()``.
        """
        self._check_cap(self.ALLOW_LOD_RANGE_WRITE, "setMaximumLOD")
        lod = _jfloat(self, "setMaximumLOD", lod)
        if lod < self._minimum_lod:
            raise IllegalArgumentException(
                f"{describe(self)}: setMaximumLOD({lod}): less than the minimum LOD {self._minimum_lod}"
            )
        self._maximum_lod = lod
        self._changed()

    def get_maximum_lod(self) -> float:
        """Java3D ``getMaximumLOD()``.  Needs ``ALLOW_LOD_RANGE_READ`` when live or compiled."""
        self._check_cap(self.ALLOW_LOD_RANGE_READ, "getMaximumLOD")
        return self._maximum_lod

    # Java3D spells these with "LOD"; the mechanical twins (setMinimumLod, ...) exist as well.

    def set_lod_offset(self, *args) -> None:
        """Java3D ``setLodOffset(s, t, r)`` / ``setLodOffset(Tuple3f)``.

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_LOD_RANGE_WRITE`` is not set.
        """
        self._check_cap(self.ALLOW_LOD_RANGE_WRITE, "setLodOffset")
        label = f"{describe(self)}: setLodOffset"
        if len(args) == 1:
            values = to_floats(args[0], 3, label)
        elif len(args) == 3:
            values = to_floats(args, 3, label)
        else:
            raise TypeError(f"{label} takes a Tuple3f or 3 floats, got {len(args)} arguments")
        self._lod_offset = _f32(values)
        self._changed()

    def get_lod_offset(self, offset=None):
        """Java3D ``getLodOffset(Tuple3f)``: fill ``offset`` (and return it), or return a new Point3f.

        Needs ``ALLOW_LOD_RANGE_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_LOD_RANGE_READ, "getLodOffset")
        return _fill(offset, self._lod_offset, Point3f)

    # -- anisotropy, sharpen and filter4 functions ----------------------------------------------
    def set_anisotropic_filter_degree(self, degree) -> None:
        """Java3D ``setAnisotropicFilterDegree``: the degree of anisotropy (>= 1.0).

        Raises
        ------
        RestrictedAccessException
            If the texture is live or compiled.
        IllegalArgumentException
            If ``degree < 1.0``.
        """
        _not_live(self, "setAnisotropicFilterDegree")
        degree = _jfloat(self, "setAnisotropicFilterDegree", degree)
        if degree < 1.0:
            raise IllegalArgumentException(
                f"{describe(self)}: setAnisotropicFilterDegree({degree}): the degree must be >= 1.0"
            )
        self._anisotropic_filter_degree = degree
        self._changed()

    def get_anisotropic_filter_degree(self) -> float:
        """Java3D ``getAnisotropicFilterDegree()`` (default 1.0).

        Needs ``ALLOW_ANISOTROPIC_FILTER_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_ANISOTROPIC_FILTER_READ, "getAnisotropicFilterDegree")
        return self._anisotropic_filter_degree

    def set_sharpen_texture_func(self, *args) -> None:
        """Java3D ``setSharpenTextureFunc(float[] lod, float[] pts)`` / ``(Point2f[] pts)``.

        Pairs of (LOD, function value); ``(None, None)`` or ``(None)`` removes the function.

        Raises
        ------
        RestrictedAccessException
            If the texture is live or compiled.
        IllegalStateException
            If ``lod`` and ``pts`` differ in length, or only one of them is None (as in Java3D).
        """
        _not_live(self, "setSharpenTextureFunc")
        self._sharpen_texture_func = _pairs(self, "setSharpenTextureFunc", args)
        self._changed()

    def get_sharpen_texture_func_points_count(self) -> int:
        """Java3D ``getSharpenTextureFuncPointsCount()``.

        Needs ``ALLOW_SHARPEN_TEXTURE_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_SHARPEN_TEXTURE_READ, "getSharpenTextureFuncPointsCount")
        return len(self._sharpen_texture_func)

    def get_sharpen_texture_func(self, *args):
        """Java3D ``getSharpenTextureFunc(lod, pts)`` / ``(Point2f[] pts)``: fill the arrays given.

        With no argument, return a list of ``(lod, value)`` tuples.  Needs
        ``ALLOW_SHARPEN_TEXTURE_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_SHARPEN_TEXTURE_READ, "getSharpenTextureFunc")
        return _get_pairs(self._sharpen_texture_func, args)

    def set_filter4_func(self, weights) -> None:
        """Java3D ``setFilter4Func(float[] weights)``: samples of the filter4 weight function.

        Raises
        ------
        RestrictedAccessException
            If the texture is live or compiled.
        IllegalArgumentException
            If ``weights`` is None or has fewer than 4 values.
        """
        _not_live(self, "setFilter4Func")
        if weights is None or len(weights) < 4:
            raise IllegalArgumentException(
                f"{describe(self)}: setFilter4Func: needs at least 4 weights, got "
                f"{'null' if weights is None else len(weights)}"
            )
        self._filter4_func = tuple(_jfloat(self, "setFilter4Func", w) for w in weights)
        self._changed()

    def get_filter4_func_points_count(self) -> int:
        """Java3D ``getFilter4FuncPointsCount()`` (0 when none).  Needs ``ALLOW_FILTER4_READ``."""
        self._check_cap(self.ALLOW_FILTER4_READ, "getFilter4FuncPointsCount")
        return 0 if self._filter4_func is None else len(self._filter4_func)

    def get_filter4_func(self, weights=None):
        """Java3D ``getFilter4Func(float[])``: fill ``weights`` (and return it), or return a new list.

        Needs ``ALLOW_FILTER4_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_FILTER4_READ, "getFilter4Func")
        values = self._filter4_func or ()
        if weights is None:
            return list(values)
        for i, v in enumerate(values):
            weights[i] = v
        return weights

    # -- renderer helpers (package-internal) ----------------------------------------------------
    def _level_rgba(self, level: int = 0, rows=None):
        """The image of ``level`` as a new (H, W, 4) uint8 array, bottom row first; None if it has none.

        See the class docstring for the orientation and channel contract.  The
        array includes the boundary texels when the boundary width is 1.
        ``rows=(start, stop)`` returns only the rows ``start:stop`` of that
        array (bottom-first numbering, clipped to the image), converting no
        more than those rows: the renderer uploads a large level band by band,
        so that no full-size copy of it is ever made outside the GL driver.
        """
        if self._images is None or not 0 <= level < len(self._images):
            return None
        ic = self._images[level]
        if ic is None or ic._image is None:
            return None
        image = ic._image
        width, height = image.size
        start, stop = (0, height) if rows is None else (max(0, int(rows[0])), min(height, int(rows[1])))
        stop = max(start, stop)
        if not ic._y_up:  # bottom-first rows start:stop are the stored (top-first) rows h-stop:h-start
            start, stop = height - stop, height - start
        if (start, stop) != (0, height):
            image = image.crop((0, start, width, stop))
        mode = ic._mode()
        if image.mode != mode:  # a by-reference image keeps its own mode
            image = image.convert(mode)
        if self._format in (Texture.RGB, Texture.RGBA) and mode in ("RGB", "RGBA"):
            # the common case, through Pillow's packers (several times faster than numpy's strided copies)
            rgba = image if mode == "RGBA" else image.convert("RGBA")
            rows = rgba.tobytes("raw", "RGBA", 0, 1 if ic._y_up else -1)  # orientation -1: bottom row first
            del rgba
            out = np.empty((image.size[1], image.size[0], 4), dtype=np.uint8)
            out.reshape(-1)[:] = np.frombuffer(rows, dtype=np.uint8)
            del rows
            if self._format == Texture.RGB and mode == "RGBA":
                out[..., 3] = 255
            return out
        data = np.asarray(image, dtype=np.uint8)
        if data.ndim == 2:
            data = data[:, :, None]
        if not ic._y_up:
            data = data[::-1]  # a view: _expand_rgba writes the flipped rows into its new array
        return _expand_rgba(data, self._format)

    def _level0_rgba(self):
        """``_level_rgba(0)``: the base image, (H, W, 4) uint8, row 0 = bottom (t = 0); None if unset."""
        return self._level_rgba(0)

    @property
    def _is_rgba(self) -> bool:
        """True when the texture format has meaningful alpha (RGBA, LUMINANCE_ALPHA, ALPHA, INTENSITY)."""
        return self._format in (Texture.RGBA, Texture.LUMINANCE_ALPHA, Texture.ALPHA, Texture.INTENSITY)

    def _is_complete(self) -> bool:
        """True when enabled and every level from base to maximum has image data.

        Java3D disables (or refuses to make live) a texture otherwise; the
        renderer should then draw as if there were no texture.
        """
        if not self._enable or self._images is None:
            return False
        for level in range(self._base_level, self._maximum_level + 1):
            ic = self._images[level] if level < len(self._images) else None
            if ic is None or ic._image is None:
                return False
        return True

    def _cache_key(self) -> tuple:
        """(id, revision, level image revisions): changes whenever what would be uploaded changes."""
        revisions = tuple(None if i is None else i._revision for i in self._images or ())
        return (id(self), self._revision, revisions)

    # -- properties -----------------------------------------------------------------------------
    enable = java_property("get_enable", "set_enable")
    width = java_property("get_width", doc="Read-only: get_width().")
    height = java_property("get_height", doc="Read-only: get_height().")
    format = java_property("get_format", doc="Read-only: get_format().")
    boundary_width = java_property("get_boundary_width", doc="Read-only: get_boundary_width().")
    mip_map_mode = java_property("get_mip_map_mode", "set_mip_map_mode")
    boundary_mode_s = java_property("get_boundary_mode_s", "set_boundary_mode_s")
    boundary_mode_t = java_property("get_boundary_mode_t", "set_boundary_mode_t")
    min_filter = java_property("get_min_filter", "set_min_filter")
    mag_filter = java_property("get_mag_filter", "set_mag_filter")
    boundary_color = java_property("get_boundary_color", "set_boundary_color")
    base_level = java_property("get_base_level", "set_base_level")
    maximum_level = java_property("get_maximum_level", "set_maximum_level")
    minimum_lod = java_property("get_minimum_lod", "set_minimum_lod")
    maximum_lod = java_property("get_maximum_lod", "set_maximum_lod")
    images = java_property("get_images", "set_images")


def _pairs(obj, what: str, args) -> tuple:
    """(lod[], pts[]) or (Point2f[]) -> tuple of (lod, value) float pairs."""
    if len(args) == 2:
        lod, pts = args
        if lod is None and pts is None:
            return ()
        if lod is None or pts is None or len(lod) != len(pts):
            raise IllegalStateException(
                f"{describe(obj)}: {what}: the lod and pts arrays must both be null or have the same length"
            )
        return tuple((_jfloat(obj, what, a), _jfloat(obj, what, b)) for a, b in zip(lod, pts))
    if len(args) == 1:
        if args[0] is None:
            return ()
        return tuple(_f32(to_floats(p, 2, f"{describe(obj)}: {what}")) for p in args[0])
    raise TypeError(f"{describe(obj)}: {what} takes (lod[], pts[]) or (Point2f[]), got {len(args)} arguments")


def _get_pairs(pairs: tuple, args):
    if not args:
        return [tuple(p) for p in pairs]
    if len(args) == 2:
        lod, pts = args
        for i, (a, b) in enumerate(pairs):
            lod[i], pts[i] = a, b
        return lod, pts
    if len(args) == 1:
        out = args[0]
        for i, p in enumerate(pairs):
            if out[i] is None:
                out[i] = Point2f(p)
            else:
                Point2f(p).get(out[i])
        return out
    raise TypeError(f"takes (), (lod[], pts[]) or (Point2f[]), got {len(args)} arguments")


class Texture2D(Texture):
    """Java3D ``Texture2D``: a 2D texture of ImageComponent2D levels.

    ``Texture2D()`` (no size, not useful), ``Texture2D(mip_map_mode, format, width,
    height)`` and ``Texture2D(mip_map_mode, format, width, height,
    boundary_width)``, as in Java3D (or the same names as keywords).  Raises
    IllegalArgumentException for a mode other than BASE_LEVEL /
    MULTI_LEVEL_MIPMAP, a format other than INTENSITY..RGBA, a width or height
    < 1 or a boundary width other than 0 or 1.  See :class:`Texture` for the
    defaults, the level sizes and the renderer contract.

    The deprecated (since Java3D 1.5) detail-texture state is kept as data:
    detail image None, mode DETAIL_MODULATE, level 2, no function; its getters
    need ``ALLOW_DETAIL_TEXTURE_READ`` (15), its setters only work before the
    texture is live or compiled.  The magnification filter may also be
    LINEAR_DETAIL, LINEAR_DETAIL_RGB or LINEAR_DETAIL_ALPHA.
    """

    ALLOW_DETAIL_TEXTURE_READ = 15
    LINEAR_DETAIL = 6
    LINEAR_DETAIL_RGB = 7
    LINEAR_DETAIL_ALPHA = 8
    DETAIL_ADD = 0
    DETAIL_MODULATE = 1
    _READ_CAPS = (ALLOW_DETAIL_TEXTURE_READ,)
    _MAG_FILTERS = Texture._MAG_FILTERS + ("LINEAR_DETAIL", "LINEAR_DETAIL_RGB", "LINEAR_DETAIL_ALPHA")
    _IMAGE_TYPE = ImageComponent2D

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._detail_image = None
        self._detail_texture_mode = Texture2D.DETAIL_MODULATE
        self._detail_texture_level = 2
        self._detail_texture_func: tuple = ()

    def _live_refs(self):
        refs = super()._live_refs()
        return refs + (self._detail_image,) if self._detail_image is not None else refs

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        from ..core.clone import get_node_component

        super()._duplicate_attributes(original, force_duplicate)
        self._detail_image = get_node_component(original._detail_image, force_duplicate)

    def set_detail_image(self, detail_texture) -> None:
        """Java3D ``setDetailImage(ImageComponent2D)`` (deprecated in Java3D 1.5, kept as data).

        Raises RestrictedAccessException if live or compiled, TypeError for a non-ImageComponent2D.
        """
        _not_live(self, "setDetailImage")
        if detail_texture is not None and not isinstance(detail_texture, ImageComponent2D):
            raise TypeError(
                f"{describe(self)}: setDetailImage expects an ImageComponent2D or None, "
                f"got {type(detail_texture).__name__}"
            )
        old, self._detail_image = self._detail_image, detail_texture
        self._swap_ref(old, detail_texture)
        self._changed()

    def get_detail_image(self):
        """Java3D ``getDetailImage()``: the detail ImageComponent2D or None.

        Needs ``ALLOW_DETAIL_TEXTURE_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailImage")
        return self._detail_image

    get_detail_texture_mode, set_detail_texture_mode = _fixed_accessors(
        "detail_texture_mode",
        "DETAIL_TEXTURE",
        _choice("DETAIL_ADD", "DETAIL_MODULATE"),
        "the detail texture mode",
    )

    def set_detail_texture_level(self, level) -> None:
        """Java3D ``setDetailTextureLevel`` (>= 0).

        Raises RestrictedAccessException if live or compiled, IllegalArgumentException if ``level < 0``.
        """
        _not_live(self, "setDetailTextureLevel")
        level = _int(self, "setDetailTextureLevel", level)
        if level < 0:
            raise IllegalArgumentException(f"{describe(self)}: setDetailTextureLevel({level}): must be >= 0")
        self._detail_texture_level = level
        self._changed()

    def get_detail_texture_level(self) -> int:
        """Java3D ``getDetailTextureLevel()`` (default 2).  Needs ``ALLOW_DETAIL_TEXTURE_READ``."""
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailTextureLevel")
        return self._detail_texture_level

    def set_detail_texture_func(self, *args) -> None:
        """Java3D ``setDetailTextureFunc(lod[], pts[])`` / ``(Point2f[])``; None removes it.

        Raises RestrictedAccessException if live or compiled, IllegalStateException
        if the two arrays differ in length.
        """
        _not_live(self, "setDetailTextureFunc")
        self._detail_texture_func = _pairs(self, "setDetailTextureFunc", args)
        self._changed()

    def get_detail_texture_func_points_count(self) -> int:
        """Java3D ``getDetailTextureFuncPointsCount()``.  Needs ``ALLOW_DETAIL_TEXTURE_READ``."""
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailTextureFuncPointsCount")
        return len(self._detail_texture_func)

    def get_detail_texture_func(self, *args):
        """Java3D ``getDetailTextureFunc(lod, pts)`` / ``(Point2f[])``; no argument: a list of pairs."""
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailTextureFunc")
        return _get_pairs(self._detail_texture_func, args)


# -- TextureAttributes ------------------------------------------------------------------------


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
        _init_from(self, params, (0, 4), args, kwargs)

    get_texture_mode, set_texture_mode = _accessors(
        "texture_mode",
        "MODE",
        _choice("MODULATE", "DECAL", "BLEND", "REPLACE", "COMBINE"),
        "the texture mode (how the texture colour combines with the object colour)",
    )
    get_perspective_correction_mode, set_perspective_correction_mode = _accessors(
        "perspective_correction_mode",
        "MODE",
        _choice("FASTEST", "NICEST"),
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
            self._color_table = tuple(tuple(_int(self, what, v) for v in row) for row in rows)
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

    get_combine_rgb_mode, set_combine_rgb_mode = _accessors(
        "combine_rgb_mode", "COMBINE", _choice(*_COMBINE_MODES), "the combine operation of the RGB components"
    )
    get_combine_alpha_mode, set_combine_alpha_mode = _accessors(
        "combine_alpha_mode",
        "COMBINE",
        _choice(*_COMBINE_MODES),
        "the combine operation of the alpha component",
    )

    def _operand(self, what: str, index) -> int:
        index = _int(self, what, index)
        if not 0 <= index <= 2:
            raise IndexError(f"{describe(self)}: {what}: the operand index must be 0, 1 or 2, got {index}")
        return index

    def _set_operand(self, attr: str, what: str, index, value, names) -> None:
        self._check_cap(self.ALLOW_COMBINE_WRITE, what)
        index = self._operand(what, index)
        getattr(self, attr)[index] = _choice(*names)(self, what, value)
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

    get_combine_rgb_scale, set_combine_rgb_scale = _accessors(
        "combine_rgb_scale", "COMBINE", _combine_scale, "the scale factor of the combined RGB"
    )
    get_combine_alpha_scale, set_combine_alpha_scale = _accessors(
        "combine_alpha_scale", "COMBINE", _combine_scale, "the scale factor of the combined alpha"
    )

    texture_mode = java_property("get_texture_mode", "set_texture_mode")
    texture_blend_color = java_property("get_texture_blend_color", "set_texture_blend_color")
    texture_transform = java_property("get_texture_transform", "set_texture_transform")
    perspective_correction_mode = java_property(
        "get_perspective_correction_mode", "set_perspective_correction_mode"
    )


# -- TexCoordGeneration -------------------------------------------------------------------------


class TexCoordGeneration(NodeComponent):
    """Java3D ``TexCoordGeneration``: texture coordinates computed from positions or normals.

    ``TexCoordGeneration()`` is enabled, OBJECT_LINEAR, TEXTURE_COORDINATE_2,
    plane S (1, 0, 0, 0), plane T (0, 1, 0, 0), planes R and Q (0, 0, 0, 0).
    ``(gen_mode, format)`` and ``(gen_mode, format, plane_s[, plane_t[, plane_r[,
    plane_q]]])`` as in Java3D (planes are Vector4f or any 4 numbers; the same
    names work as keywords).

    Generation modes: OBJECT_LINEAR=0, EYE_LINEAR=1 (s = plane . position, in
    object or eye coordinates), SPHERE_MAP=2, NORMAL_MAP=3, REFLECTION_MAP=4.
    Formats TEXTURE_COORDINATE_2=0, _3=1, _4=2 (not GeometryArray's numbering).

    Capabilities: ENABLE 0/1, FORMAT_READ 2, MODE_READ 3, PLANE 4/5.  The
    generation mode and format have no WRITE bit: setting them on a live or
    compiled object raises RestrictedAccessException, as in Java3D.

    Differences from Java3D: the constructor and ``set_format`` check their
    values (IllegalArgumentException); Java3D stores any int there.
    """

    ALLOW_ENABLE_READ = 0
    ALLOW_ENABLE_WRITE = 1
    ALLOW_FORMAT_READ = 2
    ALLOW_MODE_READ = 3
    ALLOW_PLANE_READ = 4
    ALLOW_PLANE_WRITE = 5

    OBJECT_LINEAR = 0
    EYE_LINEAR = 1
    SPHERE_MAP = 2
    NORMAL_MAP = 3
    REFLECTION_MAP = 4

    TEXTURE_COORDINATE_2 = 0
    TEXTURE_COORDINATE_3 = 1
    TEXTURE_COORDINATE_4 = 2

    _READ_CAPS = (0, 2, 3, 4)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._enable = True
        self._gen_mode = TexCoordGeneration.OBJECT_LINEAR
        self._format = TexCoordGeneration.TEXTURE_COORDINATE_2
        self._plane_s = (1.0, 0.0, 0.0, 0.0)
        self._plane_t = (0.0, 1.0, 0.0, 0.0)
        self._plane_r = (0.0, 0.0, 0.0, 0.0)
        self._plane_q = (0.0, 0.0, 0.0, 0.0)
        params = ("gen_mode", "format", "plane_s", "plane_t", "plane_r", "plane_q")
        if kwargs and not args and not {"gen_mode", "format"} <= set(kwargs):
            raise TypeError("TexCoordGeneration() with keywords needs gen_mode and format")
        _init_from(self, params, (0, 2, 3, 4, 5, 6), args, kwargs)

    get_enable, set_enable = _accessors(
        "enable", "ENABLE", _bool, "whether texture coordinate generation is on"
    )
    get_gen_mode, set_gen_mode = _fixed_accessors(
        "gen_mode",
        "MODE",
        _choice("OBJECT_LINEAR", "EYE_LINEAR", "SPHERE_MAP", "NORMAL_MAP", "REFLECTION_MAP"),
        "the texture coordinate generation mode",
    )
    get_format, set_format = _fixed_accessors(
        "format",
        "FORMAT",
        _choice("TEXTURE_COORDINATE_2", "TEXTURE_COORDINATE_3", "TEXTURE_COORDINATE_4"),
        "the number of generated coordinates",
    )

    def _set_plane(self, stem: str, plane) -> None:
        what = camel_name("set_plane_" + stem)
        self._check_cap(self.ALLOW_PLANE_WRITE, what)
        setattr(self, "_plane_" + stem, _f32(to_floats(plane, 4, f"{describe(self)}: {what}")))
        self._changed()

    def _get_plane(self, stem: str, plane):
        self._check_cap(self.ALLOW_PLANE_READ, camel_name("get_plane_" + stem))
        return _fill(plane, getattr(self, "_plane_" + stem), Vector4f)

    def set_plane_s(self, plane_s) -> None:
        """Java3D ``setPlaneS(Vector4f)``: the S plane equation (OBJECT_LINEAR, EYE_LINEAR).

        Needs ``ALLOW_PLANE_WRITE`` when live or compiled.
        """
        self._set_plane("s", plane_s)

    def set_plane_t(self, plane_t) -> None:
        """Java3D ``setPlaneT(Vector4f)``.  Needs ``ALLOW_PLANE_WRITE`` when live or compiled."""
        self._set_plane("t", plane_t)

    def set_plane_r(self, plane_r) -> None:
        """Java3D ``setPlaneR(Vector4f)``.  Needs ``ALLOW_PLANE_WRITE`` when live or compiled."""
        self._set_plane("r", plane_r)

    def set_plane_q(self, plane_q) -> None:
        """Java3D ``setPlaneQ(Vector4f)``.  Needs ``ALLOW_PLANE_WRITE`` when live or compiled."""
        self._set_plane("q", plane_q)

    def get_plane_s(self, plane_s=None):
        """Java3D ``getPlaneS(Vector4f)``: fill ``plane_s`` (and return it), or return a new Vector4f.

        Needs ``ALLOW_PLANE_READ`` when live or compiled.
        """
        return self._get_plane("s", plane_s)

    def get_plane_t(self, plane_t=None):
        """Java3D ``getPlaneT(Vector4f)``.  Needs ``ALLOW_PLANE_READ`` when live or compiled."""
        return self._get_plane("t", plane_t)

    def get_plane_r(self, plane_r=None):
        """Java3D ``getPlaneR(Vector4f)``.  Needs ``ALLOW_PLANE_READ`` when live or compiled."""
        return self._get_plane("r", plane_r)

    def get_plane_q(self, plane_q=None):
        """Java3D ``getPlaneQ(Vector4f)``.  Needs ``ALLOW_PLANE_READ`` when live or compiled."""
        return self._get_plane("q", plane_q)

    enable = java_property("get_enable", "set_enable")
    gen_mode = java_property("get_gen_mode", "set_gen_mode")
    format = java_property("get_format", "set_format")
    plane_s = java_property("get_plane_s", "set_plane_s")
    plane_t = java_property("get_plane_t", "set_plane_t")
    plane_r = java_property("get_plane_r", "set_plane_r")
    plane_q = java_property("get_plane_q", "set_plane_q")


# -- TextureUnitState ---------------------------------------------------------------------------


def _unit_slot(stem: str, kind: type):
    """A get/set pair for one component of a TextureUnitState (guarded by ALLOW_STATE_READ/WRITE)."""
    attr = "_" + stem
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)
    label = kind.__name__

    def getter(self):
        self._check_cap(self.ALLOW_STATE_READ, jget)
        return getattr(self, attr)

    def setter(self, component):
        self._check_cap(self.ALLOW_STATE_WRITE, jset)
        self._put(stem, component, jset)
        self._changed()

    getter = _named(
        getter, "get_" + stem, f"Java3D ``{jget}()``: the {label}, or None." + _raises("ALLOW_STATE_READ")
    )
    setter = _named(
        setter,
        "set_" + stem,
        f"Java3D ``{jset}({label})``: set the {label} (None disables it / means defaults).\n\nA live "
        "TextureUnitState takes the new component live." + _raises("ALLOW_STATE_WRITE")
        + f"\nTypeError\n    If ``component`` is not a {label}.",
    )
    return getter, setter


class TextureUnitState(NodeComponent):
    """Java3D ``TextureUnitState``: the texture, its attributes and its coordinate generation of one unit.

    ``TextureUnitState()`` holds three None references;
    ``TextureUnitState(texture, texture_attributes, tex_coord_generation)`` as in
    Java3D.  Every accessor (and ``set``) is guarded by ``ALLOW_STATE_READ`` (0) /
    ``ALLOW_STATE_WRITE`` (1).  The components go live with the unit state.
    """

    ALLOW_STATE_READ = 0
    ALLOW_STATE_WRITE = 1
    _READ_CAPS = (ALLOW_STATE_READ,)
    _KINDS = {
        "texture": Texture,
        "texture_attributes": TextureAttributes,
        "tex_coord_generation": TexCoordGeneration,
    }

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._texture = None
        self._texture_attributes = None
        self._tex_coord_generation = None
        _init_from(self, tuple(self._KINDS), (0, 3), args, kwargs)

    def _live_refs(self):
        return (self._texture, self._texture_attributes, self._tex_coord_generation)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """The texture, attributes and coordinate generation are shared or copied by the cloneTree rules."""
        from ..core.clone import get_node_component

        super()._duplicate_attributes(original, force_duplicate)
        for stem in self._KINDS:
            setattr(self, "_" + stem, get_node_component(getattr(original, "_" + stem), force_duplicate))

    def _duplicate_child(self) -> bool:
        return self._duplicate_on_clone_tree or any(
            part is not None and part._duplicate_child() for part in self._live_refs()
        )

    def _put(self, stem: str, component, what: str) -> None:
        kind = self._KINDS[stem]
        if component is not None and not isinstance(component, kind):
            raise TypeError(
                f"{describe(self)}: {what}: expects a {kind.__name__} or None, got {type(component).__name__}"
            )
        old = getattr(self, "_" + stem)
        setattr(self, "_" + stem, component)
        self._swap_ref(old, component)

    def set(self, texture, texture_attributes, tex_coord_generation) -> None:
        """Java3D ``set(texture, textureAttributes, texCoordGeneration)``: all three at once.

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_STATE_WRITE`` is not set; TypeError for a wrong component type.
        """
        self._check_cap(self.ALLOW_STATE_WRITE, "set")
        for stem, value in zip(self._KINDS, (texture, texture_attributes, tex_coord_generation)):
            kind = self._KINDS[stem]
            if value is not None and not isinstance(value, kind):
                raise TypeError(
                    f"{describe(self)}: set: expects a {kind.__name__} or None, got {type(value).__name__}"
                )
        for stem, value in zip(self._KINDS, (texture, texture_attributes, tex_coord_generation)):
            self._put(stem, value, "set")
        self._changed()

    get_texture, set_texture = _unit_slot("texture", Texture)
    get_texture_attributes, set_texture_attributes = _unit_slot("texture_attributes", TextureAttributes)
    get_tex_coord_generation, set_tex_coord_generation = _unit_slot(
        "tex_coord_generation", TexCoordGeneration
    )

    texture = java_property("get_texture", "set_texture")
    texture_attributes = java_property("get_texture_attributes", "set_texture_attributes")
    tex_coord_generation = java_property("get_tex_coord_generation", "set_tex_coord_generation")

