"""TextureLoader: a Texture2D from an image file, a PIL image or a numpy array (Java3D utils).

Mirrors ``com.sun.j3d.utils.image.TextureLoader`` (Java3D 1.5/1.6)::

    tex = TextureLoader("checker.png", None).getTexture()        # Java: new TextureLoader(path, null)
    tex = TextureLoader(pil_image, "RGB", TextureLoader.GENERATE_MIPMAP).get_texture()

Constructor forms (Java's overloads, by position or keyword): ``(source)``,
``(source, observer)``, ``(source, format[, observer])``, ``(source, flags[,
observer])``, ``(source, format, flags[, observer])``; keywords ``format=``,
``flags=``, ``observer=``.  ``source`` is a file path (str or os.PathLike), a
PIL image, or a ``(H, W)``, ``(H, W, 3)`` or ``(H, W, 4)`` uint8 numpy array
(row 0 = top, like a PIL image).  ``observer`` (Java's AWT Component) is
accepted and ignored.  The file is read at construction, as in Java; PIL is
imported only then.

Format strings (Java's): "RGBA", "RGBA4", "RGB5_A1", "RGB", "RGB4", "RGB5",
"R3_G3_B2", "LUM8_ALPHA8", "LUM4_ALPHA4", "LUMINANCE", "ALPHA" (and
"INTENSITY").  With no format (None) it is chosen from the image as Java does
from the BufferedImage type: a 3-channel colour image (PIL mode RGB, or CMYK,
YCbCr, ... converted to RGB) gives "RGB", anything else (RGBA, grey, palette)
"RGBA".

Flags (Java's values): ``GENERATE_MIPMAP`` (0x01), ``BY_REFERENCE`` (0x02),
``Y_UP`` (0x04), ``ALLOW_NON_POWER_OF_TWO`` (0x08).

What ``get_texture()`` builds, and why
--------------------------------------
Exactly what Java3D 1.5/1.6's ``TextureLoader.getTexture()`` builds:

* **Size.**  Without ``ALLOW_NON_POWER_OF_TWO`` each dimension is rescaled to
  the *closest* power of two (ties round up: 6 -> 8, 10 -> 8, 3 -> 4, 384 ->
  512, 300 -> 256), which is Java3D's default even after 1.5 made NPOT
  textures legal.  With the flag the image keeps its size.  ``get_image()``
  always returns the image at its original size.
* **Levels.**  Without ``GENERATE_MIPMAP``: a BASE_LEVEL Texture2D with the
  (scaled) image at level 0.  With it: MULTI_LEVEL_MIPMAP with
  ``max(floor(log2 w), floor(log2 h)) + 1`` levels, each made from the
  previous one at half its size (floor, at least 1): 8x8 -> 4 levels
  (8, 4, 2, 1); 6x10 NPOT -> 6x10, 3x5, 1x2, 1x1.
* **Scaling filter.**  Nearest neighbour (PIL ``NEAREST``), because Java's
  TextureLoader scales with ``Graphics2D.drawImage`` under a scale transform and
  no interpolation hint, which is nearest neighbour.
* **Filters.**  Min and mag filter ``BASE_LEVEL_LINEAR`` in both cases (so the
  generated mipmaps are not used for minification until you call
  ``setMinFilter(Texture.MULTI_LEVEL_LINEAR)`` yourself) -- Java3D does the
  same.  Everything else keeps the Texture defaults (WRAP, enabled, ...).
* **Images.**  Each level is an ImageComponent2D of the loader's image format,
  by reference with ``BY_REFERENCE`` (the PIL image itself is kept; when no
  rescale is needed level 0 holds the very image the loader read or was
  given) and marked ``y_up`` with ``Y_UP``.  ``Y_UP`` does not flip the
  pixels: it declares that the image's first row is the *bottom* of the
  texture, so an ordinary top-down picture then appears upside down -- as in
  Java3D.  ``get_image()`` and the texture's level 0 are distinct
  ImageComponent2D objects (as in Java).

Errors
------
Every failure to read an image raises a subclass of :class:`ImageException`
(Java's ``ImageException``) whose message names the file:
:class:`ImageFileNotFoundError` (also ``FileNotFoundError``) for a missing
path, :class:`ImageFileError` (also ``OSError``) for a path that is not a
regular file (a directory, a FIFO, a character or block device, a socket;
checked before the file is opened and again on what was opened, which is
opened non-blocking so that it cannot hang), a file that cannot be opened, or
data that is not a readable image (unknown format, corrupt, truncated),
:class:`ImageTooLargeError` (also ``ValueError``) for an image over the size
limit, and :class:`ImageURLError` (also ``ValueError``) for a string that
looks like a URL (``http://``, ``https://``, ``ftp://``, ``file://``, any
``scheme://``): nothing is ever fetched from the network.

Size limit: at most :data:`MAX_IMAGE_SIDE` (16384) pixels a side and
:data:`MAX_IMAGE_PIXELS` (2**26 = 67,108,864, e.g. 8192 x 8192; 256 MiB as
RGBA, see Memory) pixels in all.  A file's size is checked from its header,
before its pixels are decoded.  (Pillow's own decompression-bomb guard is kept
out of the way: its warning is silenced and its error reported as
ImageTooLargeError.)

Memory
------
An image costs 4 bytes a pixel in memory (PIL holds RGB, RGBA and LA images
at 32 bits a pixel) or 1 byte for the single-channel formats ("LUMINANCE",
"ALPHA", "INTENSITY"); a mipmap chain (``GENERATE_MIPMAP``) adds a third
(1/4 + 1/16 + ... of the base level).  A file is decoded once, and when the
decoded image already has the format's layout (an RGB or RGBA file with the
default format) that one image is shared by the loader, ``get_image()`` and
the texture's level 0: by-copy components never change their image in place,
so no copy is needed.  A power-of-two rescale adds the scaled image; a PIL
image or numpy array given by the caller is copied into each by-copy
component, as Java3D copies a BufferedImage (``BY_REFERENCE`` keeps it).
Once drawn, the GL driver holds its own RGBA8 copy, 4 bytes a texel (+1/3
with mipmaps, uploaded or GL-generated): in the process's memory with a
software renderer (Mesa's llvmpipe), in video memory on a GPU; the upload
converts the images band by band and adds only a few MiB.  So the largest
texture, 8192 x 8192 RGBA (256 MiB of texels), takes 256 MiB loaded (341 MiB
with mipmaps), and drawn with llvmpipe a peak of about 2.0x (2.7x) that above
the process's GL baseline (``benchmarks/bench_texture_memory.py``).

Differences from Java3D
-----------------------
* A path that is not a regular file (a directory, a FIFO, a device, a socket)
  raises ImageFileError at once: reading a FIFO or ``/dev/zero`` could block
  or never end.  Java3D's TextureLoader does not check the kind of file.
* An unknown format string raises IllegalArgumentException (Java silently
  keeps RGBA), and so do flag bits other than the four above (Java ignores them).
* Java's ``TextureLoader(URL, ...)`` constructors have no equivalent: URLs are
  rejected (see above).
* Errors are raised at construction; ``get_texture()`` never returns None.
* Only the first frame of an animated image is used (as Java's ImageIO).
* 16-bit grey images are reduced to 8 bits (the high byte); float images are
  clipped to 0..255.
"""

from __future__ import annotations

import numbers
import os
import re
import stat
import warnings

import numpy as np

from ..._numbers import is_number
from ..._naming import JavaNames
from ...exceptions import IllegalArgumentException
from ...components.image_component import ImageComponent, ImageComponent2D
from ...components.texture import Texture, Texture2D

__all__ = [
    "TextureLoader",
    "ImageException",
    "ImageFileNotFoundError",
    "ImageFileError",
    "ImageTooLargeError",
    "ImageURLError",
    "MAX_IMAGE_SIDE",
    "MAX_IMAGE_PIXELS",
]

#: The largest width or height accepted (the common OpenGL GL_MAX_TEXTURE_SIZE).
MAX_IMAGE_SIDE = 16384
#: The largest pixel count accepted (2**26: 8192 x 8192, 256 MiB as RGBA).
MAX_IMAGE_PIXELS = 1 << 26

_URL_RE = re.compile(r"^[A-Za-z][A-Za-z0-9+.\-]+://")


class ImageException(RuntimeError):
    """Java3D ``com.sun.j3d.utils.image.ImageException``: an image could not be loaded.

    The base of every TextureLoader read error; ``filename`` names the file (or
    the in-memory source) concerned.
    """

    def __init__(self, message: str, filename: str | None = None):
        super().__init__(message)
        self.filename = filename

    def __str__(self) -> str:
        return self.args[0] if self.args else ""


class ImageFileNotFoundError(ImageException, FileNotFoundError):
    """The image path does not exist."""


class ImageFileError(ImageException, OSError):
    """The path is not a regular file, cannot be opened, or does not hold a readable image."""


class ImageTooLargeError(ImageException, ValueError):
    """The image exceeds MAX_IMAGE_SIDE or MAX_IMAGE_PIXELS."""


class ImageURLError(ImageException, ValueError):
    """The source looks like a URL; TextureLoader reads local files only."""


def _make(cls, message: str, filename):
    err = cls(message)
    err.filename = filename  # OSError's own filename attribute for the OSError subclasses
    return err


# format string -> (ImageComponent format, Texture format)
_FORMATS = {
    "RGBA": (ImageComponent.FORMAT_RGBA, Texture.RGBA),
    "RGBA4": (ImageComponent.FORMAT_RGBA4, Texture.RGBA),
    "RGB5_A1": (ImageComponent.FORMAT_RGB5_A1, Texture.RGBA),
    "RGB": (ImageComponent.FORMAT_RGB, Texture.RGB),
    "RGB4": (ImageComponent.FORMAT_RGB4, Texture.RGB),
    "RGB5": (ImageComponent.FORMAT_RGB5, Texture.RGB),
    "R3_G3_B2": (ImageComponent.FORMAT_R3_G3_B2, Texture.RGB),
    "LUM8_ALPHA8": (ImageComponent.FORMAT_LUM8_ALPHA8, Texture.LUMINANCE_ALPHA),
    "LUM4_ALPHA4": (ImageComponent.FORMAT_LUM4_ALPHA4, Texture.LUMINANCE_ALPHA),
    "LUMINANCE": (ImageComponent.FORMAT_CHANNEL8, Texture.LUMINANCE),
    "ALPHA": (ImageComponent.FORMAT_CHANNEL8, Texture.ALPHA),
    "INTENSITY": (ImageComponent.FORMAT_CHANNEL8, Texture.INTENSITY),
}

_KEEP_MODES = {"1", "L", "LA", "P", "RGB", "RGBA"}


def _pil():
    from PIL import Image

    return Image


def closest_power_of_2(value: int) -> int:
    """Java's ``TextureLoader.getClosestPowerOf2``: the nearest power of two, ties rounding up."""
    if value < 1:
        return value
    power = 1
    while True:
        power *= 2
        if value < power:
            low = power // 2
            return low if (power - value) > (value - low) else power


def _floor_log2(value: int) -> int:
    return value.bit_length() - 1


def _check_size(width: int, height: int, label: str, filename: str | None = None) -> None:
    """ImageTooLargeError naming ``label`` if the size is over MAX_IMAGE_SIDE / MAX_IMAGE_PIXELS."""
    if width > MAX_IMAGE_SIDE or height > MAX_IMAGE_SIDE or width * height > MAX_IMAGE_PIXELS:
        raise _make(
            ImageTooLargeError,
            f"TextureLoader: image {label} is {width}x{height} pixels, over the limit of {MAX_IMAGE_SIDE} "
            f"pixels a side and {MAX_IMAGE_PIXELS} pixels in all (scenegraph.texture_loader.MAX_IMAGE_SIDE / "
            f"MAX_IMAGE_PIXELS); as a texture it would take {width * height * 4 / 2**20:,.0f} MiB of RGBA "
            "texels in memory, and as much again in the GL driver",
            label if filename is None else filename,
        )


def _normalised(image, label: str, filename: str | None = None):
    """The image in a mode ImageComponent2D can convert (RGB, RGBA, L, LA, P or 1)."""
    mode = image.mode
    if mode in _KEEP_MODES:
        return image
    try:
        if mode.startswith("I;16"):
            return _pil().fromarray((np.asarray(image) >> 8).astype(np.uint8), "L")
        if mode == "I":
            return _pil().fromarray(np.clip(np.asarray(image) >> 8, 0, 255).astype(np.uint8), "L")
        if mode == "F":
            return _pil().fromarray(np.clip(np.asarray(image), 0, 255).astype(np.uint8), "L")
        if mode in ("PA", "RGBa", "La"):
            return image.convert("RGBA")
        return image.convert("RGB")
    except (ValueError, OSError) as exc:
        raise _make(
            ImageFileError,
            f"TextureLoader: image {label} has pixel mode {mode!r}, which cannot be converted: {exc}",
            label if filename is None else filename,
        ) from exc


_NOT_REGULAR = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def _check_regular(mode: int, name: str) -> None:
    """ImageFileError naming ``name`` unless ``mode`` (an ``st_mode``) is a regular file's."""
    if stat.S_ISREG(mode):
        return
    kind = next((what for test, what in _NOT_REGULAR if test(mode)), "not a regular file")
    raise _make(
        ImageFileError,
        f"TextureLoader: {name!r} is {kind}, not an image file; TextureLoader reads regular files only "
        "(reading anything else could block forever or never end)",
        name,
    )


class TextureLoader(JavaNames):
    """Java3D ``TextureLoader``: load an image and make a Texture2D and ImageComponent2D of it.

    See the module docstring for the constructor forms, formats, flags, the
    size/level/filter rules of :meth:`get_texture` and the errors.
    """

    GENERATE_MIPMAP = 0x01
    BY_REFERENCE = 0x02
    Y_UP = 0x04
    ALLOW_NON_POWER_OF_TWO = 0x08
    _ALL_FLAGS = 0x0F

    def __init__(self, source, *args, format=None, flags=None, observer=None):  # noqa: A002 - Java's name
        fmt, flg, _observer = self._parse_args(args, format, flags, observer)
        self._flags = flg
        self._by_reference = bool(flg & self.BY_REFERENCE)
        self._y_up = bool(flg & self.Y_UP)
        self._force_power_of_two = not flg & self.ALLOW_NON_POWER_OF_TWO
        self._image, self._label, self._owned = self._read(source)
        if fmt is None:
            fmt = "RGB" if self._image.mode == "RGB" else "RGBA"
        self._format_name = fmt
        self._image_format, self._texture_format = _FORMATS[fmt]
        self._image_component = None
        self._texture = None

    # -- arguments ------------------------------------------------------------------------------
    @classmethod
    def _parse_args(cls, args, fmt, flags, observer):
        rest = list(args)
        if any(isinstance(a, bool) for a in rest):
            raise TypeError(
                "TextureLoader: flags must be an int such as TextureLoader.GENERATE_MIPMAP, not a bool"
            )
        if rest and (isinstance(rest[0], str) or (rest[0] is None and len(rest) >= 2)):
            if fmt is not None:
                raise TypeError("TextureLoader() got the format both by position and as format=")
            fmt = rest.pop(0)
        if rest and isinstance(rest[0], numbers.Integral) and not isinstance(rest[0], bool):
            if flags is not None:
                raise TypeError("TextureLoader() got the flags both by position and as flags=")
            flags = rest.pop(0)
        if len(rest) > 1 or (rest and observer is not None):
            raise TypeError(
                "TextureLoader(source[, format][, flags][, observer]): could not match the arguments "
                f"{args!r} (format is a str, flags an int, observer anything, ignored)"
            )
        if rest:
            observer = rest.pop(0)
        if fmt is not None:
            if not isinstance(fmt, str):
                raise TypeError(
                    f"TextureLoader: format must be a str such as 'RGBA', got {type(fmt).__name__}"
                )
            key = fmt.upper()
            if key not in _FORMATS:
                raise IllegalArgumentException(
                    f"TextureLoader: unknown format {fmt!r}; use one of {', '.join(_FORMATS)}"
                )
            fmt = key
        if flags is None:
            flags = 0
        if isinstance(flags, bool) or not isinstance(flags, numbers.Integral):
            raise TypeError(f"TextureLoader: flags must be an int, got {type(flags).__name__}")
        flags = int(flags)
        if flags & ~cls._ALL_FLAGS:
            raise IllegalArgumentException(
                f"TextureLoader: unknown flag bits {flags & ~cls._ALL_FLAGS:#x} in flags {flags:#x}; use "
                "GENERATE_MIPMAP (0x01), BY_REFERENCE (0x02), Y_UP (0x04), ALLOW_NON_POWER_OF_TWO (0x08)"
            )
        return fmt, flags, observer

    # -- reading --------------------------------------------------------------------------------
    def _read(self, source):
        if isinstance(source, (str, bytes, os.PathLike)):
            return self._read_file(source)
        if isinstance(source, np.ndarray):
            return self._from_array(source)
        Image = _pil()
        if isinstance(source, Image.Image):
            label = f"<PIL image {source.size[0]}x{source.size[1]} {source.mode}>"
            _check_size(source.size[0], source.size[1], label)
            try:
                source.load()
            except (OSError, ValueError, SyntaxError, EOFError) as exc:
                raise _make(ImageFileError, f"TextureLoader: cannot decode {label}: {exc}", label) from exc
            image = _normalised(source, label)
            return image, label, image is not source
        if source is None:
            raise TypeError("TextureLoader: the image source is None (Java: NullPointerException)")
        raise TypeError(
            "TextureLoader expects a file path, a PIL image or a uint8 numpy array, got "
            f"{type(source).__name__}"
        )

    @staticmethod
    def _from_array(array):
        label = f"<numpy array {array.shape} {array.dtype}>"
        bad_shape = array.ndim not in (2, 3) or (array.ndim == 3 and array.shape[2] not in (3, 4))
        if array.dtype != np.uint8 or bad_shape:
            raise TypeError(
                "TextureLoader: an array source must be uint8 of shape (H, W), (H, W, 3) or (H, W, 4); "
                f"got {label}"
            )
        h, w = array.shape[:2]
        if h < 1 or w < 1:
            raise IllegalArgumentException(f"TextureLoader: {label} is empty")
        _check_size(w, h, label)
        mode = "L" if array.ndim == 2 else ("RGB" if array.shape[2] == 3 else "RGBA")
        return _pil().fromarray(np.ascontiguousarray(array), mode), label, False  # may share the array

    @staticmethod
    def _read_file(path):
        name = os.fsdecode(os.fspath(path))
        if _URL_RE.match(name.strip()):
            raise _make(
                ImageURLError,
                f"TextureLoader: {name!r} looks like a URL; TextureLoader reads local files only and never "
                "fetches anything from the network. Download the image and pass its local path.",
                name,
            )
        if not name:
            raise _make(ImageFileNotFoundError, "TextureLoader: the image file name is empty", name)
        try:
            info = os.stat(name)
        except FileNotFoundError:
            raise _make(
                ImageFileNotFoundError,
                f"TextureLoader: image file not found: {name!r} (looked for {os.path.abspath(name)!r})",
                name,
            ) from None
        except (OSError, ValueError) as exc:  # ValueError: a NUL byte in the name
            raise _make(
                ImageFileError, f"TextureLoader: cannot read image file {name!r}: {exc}", name
            ) from exc
        _check_regular(info.st_mode, name)
        Image = _pil()
        try:  # O_NONBLOCK: a FIFO swapped in after the stat must not block the open (no effect on files)
            fd = os.open(name, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0))
        except PermissionError as exc:
            raise _make(
                ImageFileError, f"TextureLoader: cannot read image file {name!r}: permission denied", name
            ) from exc
        except OSError as exc:
            raise _make(
                ImageFileError, f"TextureLoader: cannot open image file {name!r}: {exc}", name
            ) from exc
        fp = os.fdopen(fd, "rb")  # closed by the `with` below, whatever Pillow raises
        try:
            _check_regular(os.fstat(fd).st_mode, name)  # what was opened, not what the path named before
        except ImageFileError:
            fp.close()
            raise
        with fp, warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            try:
                image = Image.open(fp)
            except Image.DecompressionBombError as exc:
                raise _make(
                    ImageTooLargeError,
                    f"TextureLoader: image file {name!r} is too large to load ({exc}); the limit is "
                    f"{MAX_IMAGE_SIDE} pixels a side and {MAX_IMAGE_PIXELS} pixels in all",
                    name,
                ) from exc
            except Image.UnidentifiedImageError as exc:
                raise _make(
                    ImageFileError,
                    f"TextureLoader: {name!r} is not an image file that can be read (unknown format or "
                    "corrupt data)",
                    name,
                ) from exc
            except (OSError, ValueError, SyntaxError, EOFError) as exc:
                raise _make(
                    ImageFileError, f"TextureLoader: cannot read image file {name!r}: {exc}", name
                ) from exc
            width, height = image.size
            _check_size(width, height, repr(name), name)
            try:
                image.load()
            except Exception as exc:  # decoders raise OSError, ValueError, SyntaxError, struct.error, ...
                raise _make(
                    ImageFileError,
                    f"TextureLoader: image file {name!r} is corrupt or truncated and cannot be decoded: "
                    f"{exc}",
                    name,
                ) from exc
            return _normalised(image, repr(name), name), name, True

    # -- results --------------------------------------------------------------------------------
    def _component(self, image) -> ImageComponent2D:
        """The ImageComponent2D of ``image``: by reference, by copy, or adopting an image only we hold."""
        if self._by_reference:
            return ImageComponent2D(self._image_format, image, by_reference=True, y_up=self._y_up)
        if image is not self._image or self._owned:  # decoded or scaled here: nobody else can change it
            return ImageComponent2D._adopting(self._image_format, image, y_up=self._y_up)
        return ImageComponent2D(self._image_format, image, by_reference=False, y_up=self._y_up)

    @staticmethod
    def _scaled(image, width: int, height: int):
        if image.size == (width, height):
            return image  # Java returns the same BufferedImage when the scale is 1
        return image.resize((width, height), _pil().NEAREST)

    def get_image(self) -> ImageComponent2D:
        """Java3D ``getImage()``: the loaded image, unscaled, as an ImageComponent2D (made once).

        Its format is the loader's (FORMAT_RGBA by default), by reference with
        BY_REFERENCE and y-up with Y_UP.
        """
        if self._image_component is None:
            self._image_component = self._component(self._image)
        return self._image_component

    def get_scaled_image(self, a, b) -> ImageComponent2D:
        """Java3D ``getScaledImage(int width, int height)`` / ``getScaledImage(float xScale, float yScale)``.

        Two ints are a size, two floats scale factors (the new size is
        ``int(size * scale + 0.5)``).  The unchanged size returns
        :meth:`get_image`; otherwise a new ImageComponent2D (nearest-neighbour
        scaling, as in Java).

        Raises
        ------
        IllegalArgumentException
            If the new size is below 1 pixel.
        ImageTooLargeError
            If it exceeds the size limit.
        """
        ints = all(isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in (a, b))
        w0, h0 = self._image.size
        if ints:
            width, height = int(a), int(b)
            if (width, height) == (w0, h0):
                return self.get_image()
        elif all(is_number(v) for v in (a, b)):
            xs, ys = float(np.float32(a)), float(np.float32(b))
            if xs == 1.0 and ys == 1.0:
                return self.get_image()
            width, height = int(w0 * xs + 0.5), int(h0 * ys + 0.5)
        else:
            raise TypeError("getScaledImage takes (int width, int height) or (float xScale, float yScale)")
        if width < 1 or height < 1:
            raise IllegalArgumentException(
                f"TextureLoader.getScaledImage: the scaled image of {self._label} would be {width}x{height}"
            )
        _check_size(width, height, f"{self._label} scaled")
        return self._component(self._scaled(self._image, width, height))

    def get_texture(self) -> Texture2D:
        """Java3D ``getTexture()``: the Texture2D (made once; see the module docstring for the rules).

        Returns
        -------
        Texture2D
            BASE_LEVEL, or MULTI_LEVEL_MIPMAP with GENERATE_MIPMAP; min and mag
            filter BASE_LEVEL_LINEAR; size rescaled to the closest powers of two
            unless ALLOW_NON_POWER_OF_TWO.
        """
        if self._texture is not None:
            return self._texture
        width, height = self._image.size
        if self._force_power_of_two:
            width, height = closest_power_of_2(width), closest_power_of_2(height)
        if self._flags & self.GENERATE_MIPMAP:
            levels = max(_floor_log2(width), _floor_log2(height)) + 1
            tex = Texture2D(Texture.MULTI_LEVEL_MIPMAP, self._texture_format, width, height)
            source, w, h = self._image, width, height
            for level in range(levels):
                scaled = self._scaled(source, w, h)
                tex.set_image(level, self._component(scaled))
                w, h = max(w // 2, 1), max(h // 2, 1)
                source = scaled
        else:
            tex = Texture2D(Texture.BASE_LEVEL, self._texture_format, width, height)
            tex.set_image(0, self._component(self._scaled(self._image, width, height)))
        tex.set_min_filter(Texture.BASE_LEVEL_LINEAR)
        tex.set_mag_filter(Texture.BASE_LEVEL_LINEAR)
        self._texture = tex
        return tex

    # -- introspection --------------------------------------------------------------------------
    def get_flags(self) -> int:
        """The flags given (not a Java3D method)."""
        return self._flags

    def get_format(self) -> str:
        """The format string used, chosen from the image when none was given (not a Java3D method)."""
        return self._format_name

    def __repr__(self) -> str:
        w, h = self._image.size
        fmt, flags = self._format_name, self._flags
        return f"TextureLoader({self._label!r}, {w}x{h}, format={fmt!r}, flags={flags:#x})"
