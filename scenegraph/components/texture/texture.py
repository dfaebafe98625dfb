"""Java3D ``Texture``: the abstract texture (images, mipmap levels, filters, boundary, LOD).

This module stays whole although it is over 800 lines: it is the one Java3D class ``Texture``,
whose sixty-odd accessors share the image and level state they validate against; the values
it takes are in :mod:`._values`, and each other texture class has a module of its own.
"""

from __future__ import annotations

import numpy as np

from ..._naming import java_property, python_only
from ...exceptions import IllegalArgumentException, IllegalSharingException
from ..image_component import ImageComponent
from ...math.vecmath import Color4f, Point3f, to_floats
from ...core._accessors import (
    accessors,
    boolean,
    check_not_live,
    choice,
    choice_of,
    fixed_accessors,
    integer,
    jfloat,
)
from ...core.clone import get_node_component
from ...core.scene_graph_object import NodeComponent, describe
from ._values import _f32, _fill, _four, _get_pairs, _pairs

__all__ = ["Texture"]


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
    #: The sized constructor's parameters (the last, boundary_width, optional): Texture2D's; TextureCubeMap
    #: and Texture3D name their own.
    _PARAMS: tuple[str, ...] = ("mip_map_mode", "format", "width", "height", "boundary_width")
    _TARGET = "2d"  # render_data()'s "target": the GL texture target ("2d", "cube" or "3d")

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
        params = self._PARAMS
        cls = type(self).__name__
        needed = len(params) - 1
        if len(args) not in (0, needed, needed + 1):
            raise TypeError(
                f"{cls}() takes 0, {needed} ({', '.join(params[:needed])}) or {needed + 1} "
                f"(+ boundary_width) positional arguments, got {len(args)}"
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
            missing = [p for p in params[:needed] if p not in values]
            if missing:
                raise TypeError(f"{cls}() needs {', '.join(params[:needed])}; missing {missing}")
            self._construct(values)

    def _construct(self, values: dict) -> None:
        """The sized constructor, from its arguments by name (``_PARAMS``)."""
        self._initialize(values["mip_map_mode"], values["format"], values["width"], values["height"],
                         values.get("boundary_width", 0))  # fmt: skip

    def _initialize(self, mip_map_mode, fmt, width, height, boundary_width) -> None:
        what = f"{type(self).__name__}()"
        mip_map_mode = choice(*self._MIPMAP_MODES)(self, what, mip_map_mode)
        fmt = choice(*self._FORMATS)(self, what, fmt)
        width, height = integer(self, what, width), integer(self, what, height)
        if width < 1:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: width must be greater than 0, got {width}"
            )
        if height < 1:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: height must be greater than 0, got {height}"
            )
        boundary_width = integer(self, what, boundary_width)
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

    def _level_lists(self):
        """The level image lists: ``[images]`` (a TextureCubeMap: one per face), or None without a size."""
        return None if self._images is None else [self._images]

    def _live_refs(self):
        return tuple(img for levels in self._level_lists() or () for img in levels if img is not None)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """The images are shared or copied by the cloneTree rules."""
        super()._duplicate_attributes(original, force_duplicate)
        if original._images is not None:
            self._images = [get_node_component(img, force_duplicate) for img in original._images]

    def _duplicate_child(self) -> bool:
        return self._duplicate_on_clone_tree or any(
            img is not None and img._duplicate_child() for img in self._live_refs()
        )

    # -- enable, boundary modes, filters --------------------------------------------------------
    get_enable, set_enable = accessors("enable", "ENABLE", boolean, "whether texture mapping is enabled")
    get_boundary_mode_s, set_boundary_mode_s = fixed_accessors(
        "boundary_mode_s",
        "BOUNDARY_MODE",
        choice("CLAMP", "WRAP", "CLAMP_TO_EDGE", "CLAMP_TO_BOUNDARY"),
        "the boundary mode of the S coordinate",
    )
    get_boundary_mode_t, set_boundary_mode_t = fixed_accessors(
        "boundary_mode_t",
        "BOUNDARY_MODE",
        choice("CLAMP", "WRAP", "CLAMP_TO_EDGE", "CLAMP_TO_BOUNDARY"),
        "the boundary mode of the T coordinate",
    )
    get_min_filter, set_min_filter = fixed_accessors(
        "min_filter",
        "FILTER",
        choice_of("_MIN_FILTERS", "one of " + ", ".join(_MIN_FILTERS)),
        "the minification filter",
    )
    get_mag_filter, set_mag_filter = fixed_accessors(
        "mag_filter",
        "FILTER",
        choice_of("_MAG_FILTERS", "one of the magnification filters (Texture2D adds LINEAR_DETAIL*)"),
        "the magnification filter",
    )
    get_anisotropic_filter_mode, set_anisotropic_filter_mode = fixed_accessors(
        "anisotropic_filter_mode",
        "ANISOTROPIC_FILTER",
        choice("ANISOTROPIC_NONE", "ANISOTROPIC_SINGLE_VALUE"),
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
        check_not_live(self, "setMipMapMode")
        mode = choice(*self._MIPMAP_MODES)(self, "setMipMapMode", mip_map_mode)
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
        lists = self._level_lists()
        if lists is None:
            raise self._no_size(what)
        level = integer(self, what, level)
        count = len(lists[0])
        if not 0 <= level < count:
            raise IndexError(
                f"{describe(self)}: {what}: mipmap level {level} is out of range 0..{count - 1}"
            )
        if image is None:
            return level
        if isinstance(image, ImageComponent) and not isinstance(image, self._IMAGE_TYPE):
            raise IllegalArgumentException(  # Java3D's Texture8 / Texture14 / TextureCubeMap3
                f"{describe(self)}: {what}: cannot use {type(image).__name__} in {type(self).__name__} "
                f"(its level images are {self._IMAGE_TYPE.__name__} objects)"
            )
        if not isinstance(image, self._IMAGE_TYPE):
            raise TypeError(
                f"{describe(self)}: {what}: level images must be {self._IMAGE_TYPE.__name__} objects, "
                f"got {type(image).__name__}"
            )
        self._check_level_image(what, level, image)
        if self._live_count and getattr(image, "_used_by_off_screen", False):
            raise IllegalSharingException(
                f"{describe(self)}: {what}: the image is a Canvas3D's off-screen buffer and cannot be used "
                "by a live texture"
            )
        return level

    def _check_level_image(self, what: str, level: int, image) -> None:
        """IllegalArgumentException unless ``image`` has the size of ``level`` (Java3D ``checkImageSize``)."""
        w, h = self._level_size(level)
        border = 2 * self._boundary_width
        if (image._width - border, image._height - border) != (w, h):
            extra = f" plus a {self._boundary_width}-texel boundary" if border else ""
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: the image for level {level} is {image._width}x{image._height}, "
                f"but level {level} of this {self._width}x{self._height} texture must be {w}x{h}{extra}"
            )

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
        level = integer(self, "getImage", level)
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
        check_not_live(self, "setBoundaryColor")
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
        level = integer(self, "setBaseLevel", level)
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
        level = integer(self, "setMaximumLevel", level)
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
        lod = jfloat(self, "setMinimumLOD", lod)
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
        lod = jfloat(self, "setMaximumLOD", lod)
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
        check_not_live(self, "setAnisotropicFilterDegree")
        degree = jfloat(self, "setAnisotropicFilterDegree", degree)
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
        check_not_live(self, "setSharpenTextureFunc")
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
        check_not_live(self, "setFilter4Func")
        if weights is None or len(weights) < 4:
            raise IllegalArgumentException(
                f"{describe(self)}: setFilter4Func: needs at least 4 weights, got "
                f"{'null' if weights is None else len(weights)}"
            )
        self._filter4_func = tuple(jfloat(self, "setFilter4Func", w) for w in weights)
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
    def _level_image(self, level: int, layer: int = 0):
        """``(ImageComponent, PIL image)`` of ``level`` (``layer``: a cube face or a Texture3D slice)."""
        if layer != 0 or self._images is None or not 0 <= level < len(self._images):
            return None
        ic = self._images[level]
        if ic is None or ic._image is None:
            return None
        return ic, ic._image

    def _level_rgba(self, level: int = 0, rows=None, layer: int = 0):
        """The image of ``level`` as a new (H, W, 4) uint8 array, bottom row first; None if it has none.

        See the class docstring for the orientation and channel contract.  The
        array includes the boundary texels when the boundary width is 1.
        ``rows=(start, stop)`` returns only the rows ``start:stop`` of that
        array (bottom-first numbering, clipped to the image), converting no
        more than those rows: the renderer uploads a large level band by band,
        so that no full-size copy of it is ever made outside the GL driver.
        ``layer`` picks a TextureCubeMap's face or one slice of a Texture3D's level
        (each converted as a 2D image is: the same rows, the same ``yUp`` rule).
        """
        found = self._level_image(level, layer)
        if found is None:
            return None
        ic, image = found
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
        lists = self._level_lists()
        if not self._enable or lists is None:
            return False
        for images in lists:
            for level in range(self._base_level, self._maximum_level + 1):
                ic = images[level] if level < len(images) else None
                if ic is None or not ic._has_data():
                    return False
        return True

    def _cache_key(self) -> tuple:
        """(id, revision, level image revisions): changes whenever what would be uploaded changes."""
        lists = self._level_lists() or ()
        revisions = tuple(None if i is None else i._revision for levels in lists for i in levels)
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

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``TextureRetained`` state, for the renderer.

        The texture state as the renderer reads it, without capability checks (Java3D ``TextureRetained``):
        ``complete`` (enabled with an image on every level from base to maximum), ``format``, ``width``,
        ``height``, ``boundary_width``, ``boundary_mode_s`` / ``_t``, ``boundary_color``, ``min_filter``,
        ``mag_filter``, ``mip_map_mode``, ``max_mipmap_levels``, ``base_level``, ``maximum_level``,
        ``minimum_lod``, ``maximum_lod``, ``anisotropic_filter_mode`` / ``_degree``, ``images`` (the level
        ImageComponents, a tuple) and ``target`` (``"2d"``; TextureCubeMap ``"cube"``, Texture3D ``"3d"``,
        which add their own entries).
        """
        return {"target": self._TARGET, "complete": self._is_complete(), "format": self._format,
                "width": self._width,
                "height": self._height, "boundary_width": self._boundary_width,
                "boundary_mode_s": self._boundary_mode_s, "boundary_mode_t": self._boundary_mode_t,
                "boundary_color": self._boundary_color, "min_filter": self._min_filter,
                "mag_filter": self._mag_filter, "mip_map_mode": self._mip_map_mode,
                "max_mipmap_levels": self._max_mipmap_levels, "base_level": self._base_level,
                "maximum_level": self._maximum_level, "minimum_lod": self._minimum_lod,
                "maximum_lod": self._maximum_lod, "anisotropic_filter_mode": self._anisotropic_filter_mode,
                "anisotropic_filter_degree": self._anisotropic_filter_degree,
                "images": tuple(self._images or ())}

    @python_only
    def render_level_size(self, level: int, layer: int = 0):
        """Java3D ``TextureRetained`` state, for the renderer.

        ``(width, height)`` of the image of ``level``, boundary texels included, or None without one
        (``layer``: a TextureCubeMap's face, a Texture3D's slice).
        """
        found = self._level_image(level, layer)
        return None if found is None else found[1].size

    @python_only
    def render_level_rgba(self, level: int, rows=None, layer: int = 0):
        """Java3D ``TextureRetained`` state, for the renderer.

        The texels of ``level`` as uploaded: (H, W, 4) uint8, bottom row first, boundary included;
        ``rows=(start, stop)`` converts only those rows (see the class docstring); None without an image.
        ``layer`` is a TextureCubeMap's face (POSITIVE_X = 0 .. NEGATIVE_Z = 5) or a Texture3D's slice
        (boundary slices included), 0 for a Texture2D.
        """
        return self._level_rgba(level, rows, layer)
