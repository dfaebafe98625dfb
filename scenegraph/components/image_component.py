"""ImageComponent, ImageComponent2D and ImageComponent3D: images as node components (Java3D).

An ImageComponent2D holds one 2D image: a texture's image, a Background
image, or the off-screen buffer a Canvas3D renders into; an ImageComponent3D
holds ``depth`` 2D images of one size, the slices of a Texture3D level.  Images are PIL
images (Java's ``BufferedImage``); a numpy ``(H, W, 3|4) uint8`` array is
accepted wherever an image is and is turned into one.  PIL is imported only
when an image is touched, so ``import scenegraph`` stays light.

Differences from Java3D
-----------------------
* By copy (the default), the image is stored converted to the format's
  component layout (RGB, RGBA, LA or L); ``get_image()`` returns a new PIL
  image in that mode.  By reference, the PIL image given is kept and returned
  as it is (rendered frames are pasted into it in place).
* Images are always stored top row first, whatever ``yUp`` says (a rendered
  frame reads upright); ``yUp`` is kept for the texture code to interpret.
* There is no RenderedImage/NioImageBuffer distinction: the image class is
  always ``ImageClass.BUFFERED_IMAGE``.

Memory
------
A PIL image takes 4 bytes a pixel in memory for RGB and RGBA (Pillow pads RGB
to 32 bits), 4 for LA and 1 for L.  A by-copy component holds one such image;
``get_image()`` makes a new one each call.
"""

from __future__ import annotations

import enum
import numbers

import numpy as np

from .._naming import python_only
from ..exceptions import IllegalArgumentException
from ..core._accessors import check_not_live
from ..core.scene_graph_object import NodeComponent, describe

__all__ = ["ImageComponent", "ImageComponent2D", "ImageComponent3D"]

# FORMAT_* -> (components, PIL mode)
_LAYOUT = {
    1: (3, "RGB"),
    2: (4, "RGBA"),
    3: (3, "RGB"),
    4: (4, "RGBA"),
    5: (3, "RGB"),
    6: (4, "RGBA"),
    7: (2, "LA"),
    8: (2, "LA"),
    9: (3, "RGB"),
    10: (1, "L"),
}


def _pil():
    """Pillow's ``Image`` module, imported on first use (a third-party import, not a cycle dodge)."""
    from PIL import Image  # lazy: only image conversions need Pillow, and it is slow to import

    return Image


class ImageComponent(NodeComponent):
    """Java3D ``ImageComponent``: the base of image node components (format, size, access mode).

    Capabilities: ALLOW_SIZE_READ, ALLOW_FORMAT_READ and ALLOW_IMAGE_READ are
    set by default, ALLOW_IMAGE_WRITE is not.
    """

    FORMAT_RGB = 1
    FORMAT_RGBA = 2
    FORMAT_RGB8 = FORMAT_RGB
    FORMAT_RGBA8 = FORMAT_RGBA
    FORMAT_RGB5 = 3
    FORMAT_RGB5_A1 = 4
    FORMAT_RGB4 = 5
    FORMAT_RGBA4 = 6
    FORMAT_LUM4_ALPHA4 = 7
    FORMAT_LUM8_ALPHA8 = 8
    FORMAT_R3_G3_B2 = 9
    FORMAT_CHANNEL8 = 10

    ALLOW_SIZE_READ = 0
    ALLOW_FORMAT_READ = 1
    ALLOW_IMAGE_READ = 2
    ALLOW_IMAGE_WRITE = 3
    _READ_CAPS = (0, 1, 2)

    class ImageClass(enum.Enum):
        """Java3D ``ImageComponent.ImageClass``: the kind of image held."""

        BUFFERED_IMAGE = 0
        RENDERED_IMAGE = 1
        NIO_IMAGE_BUFFER = 2

    def __init__(self, format: int, width: int, height: int, by_reference: bool = False, y_up: bool = False):
        if type(self) is ImageComponent:
            raise TypeError("ImageComponent is abstract: use ImageComponent2D")
        super().__init__()
        if isinstance(format, bool) or not isinstance(format, numbers.Integral) or int(format) not in _LAYOUT:
            raise IllegalArgumentException(
                f"{type(self).__name__}: invalid image format {format!r} (FORMAT_RGB=1 .. 10)"
            )
        for what, value in (("width", width), ("height", height)):
            if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value <= 0:
                raise IllegalArgumentException(
                    f"{type(self).__name__}: {what} must be a positive int, got {value!r}"
                )
        self._format = int(format)
        self._width, self._height = int(width), int(height)
        self._by_reference = bool(by_reference)
        self._y_up = bool(y_up)

    def get_width(self) -> int:
        self._check_cap(ImageComponent.ALLOW_SIZE_READ, "getWidth")
        return self._width

    def get_height(self) -> int:
        self._check_cap(ImageComponent.ALLOW_SIZE_READ, "getHeight")
        return self._height

    def get_format(self) -> int:
        self._check_cap(ImageComponent.ALLOW_FORMAT_READ, "getFormat")
        return self._format

    def is_by_reference(self) -> bool:
        return self._by_reference

    def is_y_up(self) -> bool:
        return self._y_up

    def set_y_up(self, y_up: bool) -> None:
        """Set the y orientation flag; only before the component is live or compiled."""
        self._restrict_caps("change yUp")
        self._y_up = bool(y_up)
        self._changed()

    def get_image_class(self) -> ImageComponent.ImageClass:
        return ImageComponent.ImageClass.BUFFERED_IMAGE

    def _components(self) -> int:
        return _LAYOUT[self._format][0]

    def _mode(self) -> str:
        return _LAYOUT[self._format][1]

    width = property(lambda self: self.get_width(), doc="Read-only: get_width().")
    height = property(lambda self: self.get_height(), doc="Read-only: get_height().")
    format = property(lambda self: self.get_format(), doc="Read-only: get_format().")


class ImageComponent2D(ImageComponent):
    """Java3D ``ImageComponent2D``: one 2D image.

    ``ImageComponent2D(format, width, height)``, ``ImageComponent2D(format,
    image)``, ``ImageComponent2D(format, width, height, by_reference, y_up)``,
    ``ImageComponent2D(format, image, by_reference, y_up)``; ``image`` is a PIL
    image or a ``(H, W, 3|4) uint8`` array.  Keywords work too
    (``by_reference=True, y_up=True``).  Made with a size only (by copy) it
    holds no image: ``get_image()`` returns None until ``set`` or a render.

    Raises IllegalArgumentException for a bad format or a size that is not
    positive.
    """

    def __init__(
        self,
        format: int,
        *args,
        by_reference: bool | None = None,
        y_up: bool | None = None,
        width: int | None = None,
        height: int | None = None,
        image=None,
    ):
        sized = args and isinstance(args[0], numbers.Integral) and not isinstance(args[0], bool)
        if sized:
            if len(args) < 2:
                raise TypeError("ImageComponent2D(format, width, height[, byReference, yUp])")
            width, height, rest = args[0], args[1], args[2:]
        elif args:
            image, rest = args[0], args[1:]
        else:
            rest = ()
        if len(rest) not in (0, 2):
            raise TypeError(
                "ImageComponent2D takes (format, w, h), (format, image), or either plus (byReference, yUp)"
            )
        if rest:
            by_reference, y_up = rest
        if image is not None:
            image = self._as_image(image)
            width, height = image.size
        if width is None or height is None:
            raise TypeError("ImageComponent2D needs a width and height, or an image")
        super().__init__(format, width, height, bool(by_reference), bool(y_up))
        self._image = None
        self._used_by_off_screen = False
        if image is not None:
            self._store(image)

    @staticmethod
    def _as_image(image):
        Image = _pil()
        if isinstance(image, Image.Image):
            return image
        array = np.asarray(image) if isinstance(image, (np.ndarray, list, tuple)) else None
        if array is None or array.dtype != np.uint8 or array.ndim not in (2, 3):
            raise TypeError(
                f"ImageComponent2D expects a PIL image or a uint8 (H, W[, C]) array, got {type(image).__name__}"
            )
        return Image.fromarray(array)

    @classmethod
    def _adopting(cls, format: int, image, y_up: bool = False) -> "ImageComponent2D":
        """A by-copy ImageComponent2D that stores ``image`` itself when it already has the format's mode.

        Package-internal, for a PIL image nobody else can change (one that
        TextureLoader decoded or scaled itself): it saves the copy a by-copy
        component otherwise makes.  Safe to share between components, because
        a by-copy component never changes its image in place (``set`` and a
        rendered frame replace it, ``get_image`` returns a copy).
        """
        component = cls(format, image.size[0], image.size[1], False, y_up)
        component._store(image, adopt=True)
        return component

    def _has_data(self) -> bool:
        """Whether the component holds an image (a texture level without one is not drawn)."""
        return self._image is not None

    def _store(self, image, adopt: bool = False) -> None:
        if image.size != (self._width, self._height):
            raise IllegalArgumentException(
                f"{describe(self)}: the image is {image.size[0]}x{image.size[1]}, "
                f"the ImageComponent2D is {self._width}x{self._height}"
            )
        keep = self._by_reference or (adopt and image.mode == self._mode())
        self._image = image if keep else image.convert(self._mode())
        self._changed()

    def set(self, image) -> None:
        """Replace the image (same size); by copy the data is copied, by reference the image is kept.

        Needs ALLOW_IMAGE_WRITE when live or compiled.
        """
        self._check_cap(ImageComponent.ALLOW_IMAGE_WRITE, "set")
        self._store(self._as_image(image))

    def get_image(self):
        """The image: a new PIL image (by copy), the referenced one (by reference), or None if empty.

        Needs ALLOW_IMAGE_READ when live or compiled (set by default).
        """
        self._check_cap(ImageComponent.ALLOW_IMAGE_READ, "getImage")
        if self._image is None or self._by_reference:
            return self._image
        return self._image.copy()

    def get_rendered_image(self):
        """Same as :meth:`get_image` (there is one image class here)."""
        return self.get_image()

    def _set_pixels(self, pixels) -> None:
        """Store a rendered frame, ``(H, W, 3|4) uint8`` top row first (used by Canvas3D)."""
        pixels = np.ascontiguousarray(pixels, dtype=np.uint8)
        if (
            pixels.shape[:2] != (self._height, self._width)
            or pixels.ndim != 3
            or pixels.shape[2] not in (3, 4)
        ):
            raise ValueError(
                f"{describe(self)}: frame of shape {pixels.shape} does not fit a {self._width}x{self._height} buffer"
            )
        Image = _pil()
        frame = Image.fromarray(pixels, "RGB" if pixels.shape[2] == 3 else "RGBA")
        if self._by_reference and self._image is not None:
            self._image.paste(frame.convert(self._image.mode))  # in place: the caller's image changes
        else:
            self._image = frame.convert(self._mode())
        self._changed()

    image = property(lambda self: self.get_image(), lambda self, v: self.set(v), doc="get_image() / set().")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_rgba(self):
        """Java3D ``ImageComponent2DRetained`` state, for the renderer.

        The image as a new (H, W, 4) uint8 RGBA array, top row first, or None without one (what a Background
        draws; ``get_image`` without its capability check or the PIL copy).
        """
        image = self._image
        return None if image is None else np.ascontiguousarray(np.asarray(image.convert("RGBA"), np.uint8))


def _slice_image(owner: str, image):
    """A PIL image from a PIL image or a uint8 (H, W[, C]) array (one slice of an ImageComponent3D)."""
    Image = _pil()
    if isinstance(image, Image.Image):
        return image
    array = np.asarray(image) if isinstance(image, (np.ndarray, list, tuple)) else None
    if array is None or array.dtype != np.uint8 or array.ndim not in (2, 3):
        raise TypeError(f"{owner} expects PIL images or uint8 (H, W[, C]) arrays, got {type(image).__name__}")
    return Image.fromarray(array)


class ImageComponent3D(ImageComponent):
    """Java3D ``ImageComponent3D``: ``depth`` 2D images (slices) of one size, a Texture3D level.

    ``ImageComponent3D(format, width, height, depth)``, ``ImageComponent3D(format,
    images)``, ``ImageComponent3D(format, width, height, depth, by_reference, y_up)``,
    ``ImageComponent3D(format, images, by_reference, y_up)``; ``images`` is a sequence of
    PIL images or ``(H, W, 3|4) uint8`` arrays, the first giving the width and height and
    their number the depth (keywords work too).  Slice ``k`` is the texture's ``r`` layer
    ``k`` (r = (k + 0.5) / depth at its centre); each slice is stored top row first and
    taken by a texture under the same ``yUp`` rule as an ImageComponent2D's image.
    Made with a size only, the slices are empty (None) until :meth:`set`.

    Capabilities as ImageComponent's (``getDepth`` needs ALLOW_SIZE_READ, ``getImage``
    ALLOW_IMAGE_READ).  As in Java3D's code, :meth:`set` is allowed only before the
    component is live or compiled (RestrictedAccessException after, whatever
    ALLOW_IMAGE_WRITE says; Java3D's documentation promises the capability check).

    Raises IllegalArgumentException for a bad format, a size or depth that is not positive
    (an empty image list included) or images of different sizes.

    Differences from Java3D
        * ``NioImageBuffer`` forms, ``setSubImage`` and ``updateData`` are not provided.
        * A Texture3D draws the level only when every slice is set (Java3D uploads the
          slices it has, the others undefined).
    """

    def __init__(
        self,
        format: int,
        *args,
        by_reference: bool | None = None,
        y_up: bool | None = None,
        width: int | None = None,
        height: int | None = None,
        depth: int | None = None,
        images=None,
    ):
        sized = args and isinstance(args[0], numbers.Integral) and not isinstance(args[0], bool)
        if sized:
            if len(args) < 3:
                raise TypeError("ImageComponent3D(format, width, height, depth[, byReference, yUp])")
            width, height, depth, rest = args[0], args[1], args[2], args[3:]
        elif args:
            images, rest = args[0], args[1:]
        else:
            rest = ()
        if len(rest) not in (0, 2):
            raise TypeError(
                "ImageComponent3D takes (format, w, h, d), (format, images), "
                "or either plus (byReference, yUp)"
            )
        if rest:
            by_reference, y_up = rest
        if images is not None:
            if isinstance(images, (str, bytes)) or not hasattr(images, "__len__"):
                raise TypeError(f"ImageComponent3D expects a sequence of images, got {type(images).__name__}")
            images = [_slice_image("ImageComponent3D", image) for image in images]
            if not images:
                raise IllegalArgumentException("ImageComponent3D: no images (the depth must be > 0)")
            (width, height), depth = images[0].size, len(images)
        if width is None or height is None or depth is None:
            raise TypeError("ImageComponent3D needs a width, height and depth, or images")
        if isinstance(depth, bool) or not isinstance(depth, numbers.Integral) or depth <= 0:
            raise IllegalArgumentException(f"ImageComponent3D: depth must be a positive int, got {depth!r}")
        super().__init__(format, width, height, bool(by_reference), bool(y_up))
        self._depth = int(depth)
        self._images: list = [None] * self._depth
        for index, image in enumerate(images or ()):
            self._store(index, image)

    def _has_data(self) -> bool:
        """Whether every slice holds an image (a texture level without them all is not drawn)."""
        return all(image is not None for image in self._images)

    def _index(self, what: str, index) -> int:
        if isinstance(index, bool) or not isinstance(index, numbers.Integral):
            raise TypeError(f"{describe(self)}: {what}: the index must be an int, got {type(index).__name__}")
        if not 0 <= index < self._depth:
            raise IndexError(f"{describe(self)}: {what}: index {index} is out of range 0..{self._depth - 1}")
        return int(index)

    def _store(self, index: int, image) -> None:
        width, height = image.size
        if width != self._width:  # Java3D's ImageComponent3D2 / ImageComponent3D4
            raise IllegalArgumentException(
                f"{describe(self)}: incompatible width: image {index} is {width} wide, "
                f"the component {self._width}"
            )
        if height != self._height:
            raise IllegalArgumentException(
                f"{describe(self)}: incompatible height: image {index} is {height} high, "
                f"the component {self._height}"
            )
        self._images[index] = image if self._by_reference else image.convert(self._mode())
        self._changed()

    def get_depth(self) -> int:
        """Java3D ``getDepth()``: the number of slices.  Needs ALLOW_SIZE_READ when live or compiled."""
        self._check_cap(ImageComponent.ALLOW_SIZE_READ, "getDepth")
        return self._depth

    def set(self, *args) -> None:
        """Java3D ``set(images[])`` (every slice; as many images as the depth) or ``set(index, image)``.

        By copy the data is copied (converted to the format's layout), by reference the image is kept.

        Raises
        ------
        RestrictedAccessException
            If the component is live or compiled (Java3D's ``checkForLiveOrCompiled``).
        IllegalArgumentException
            If the number of images is not the depth, or an image's width or height differs.
        IndexError
            If ``index`` is not ``0 .. depth - 1``.
        TypeError
            For anything but PIL images or uint8 arrays.
        """
        check_not_live(self, "set")
        if len(args) == 1:
            images = args[0]
            if images is None or isinstance(images, (str, bytes)) or not hasattr(images, "__len__"):
                raise TypeError(f"{describe(self)}: set(images) takes a sequence of images")
            if len(images) != self._depth:
                raise IllegalArgumentException(
                    f"{describe(self)}: incompatible depth: {len(images)} images for a depth of {self._depth}"
                )
            converted = [_slice_image(describe(self), image) for image in images]
            for index, image in enumerate(converted):
                if image.size != (self._width, self._height):
                    self._store(index, image)  # raises
            for index, image in enumerate(converted):
                self._store(index, image)
            return
        if len(args) != 2:
            raise TypeError(f"{describe(self)}: set takes (images[]) or (index, image), got {len(args)} args")
        index = self._index("set", args[0])
        self._store(index, _slice_image(describe(self), args[1]))

    def get_image(self, index=None):
        """Java3D ``getImage()`` (a list: every slice) or ``getImage(index)`` (one slice).

        A slice is a new PIL image (by copy), the referenced one (by reference) or None where unset.
        Needs ALLOW_IMAGE_READ when live or compiled; IndexError for an index out of range.
        """
        self._check_cap(ImageComponent.ALLOW_IMAGE_READ, "getImage")
        if index is None:
            return [self._copy_out(image) for image in self._images]
        return self._copy_out(self._images[self._index("getImage", index)])

    def get_rendered_image(self, index=None):
        """Same as :meth:`get_image` (there is one image class here)."""
        return self.get_image(index)

    def _copy_out(self, image):
        return image if image is None or self._by_reference else image.copy()

    depth = property(lambda self: self.get_depth(), doc="Read-only: get_depth().")
