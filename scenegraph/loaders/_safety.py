"""What every loader does with what a model file points at: stay in its folder, never the network, bounded.

A model's own references (glTF buffers and images, OBJ ``mtllib`` and texture
maps) are resolved by :func:`resolve_reference`: relative paths inside the
model's folder only (after following ``..`` and symbolic links), ``data:``
URIs decoded within :data:`MAX_DATA_URI_BYTES`; absolute paths, ``file://``,
``http://`` and every other scheme are refused.  Files are read whole through
:func:`read_bytes` (at most :data:`MAX_FILE_BYTES`), images decoded through
:func:`open_image` (at most :data:`MAX_IMAGE_PIXELS`, checked from the header
before any pixel is decoded).  Problems raise :class:`ReferenceRefused` (a
``ParsingErrorException``) naming the model file and the reference; loaders
that can go on without the part (a texture) turn it into a
:class:`LoaderWarning` and skip it.
"""

from __future__ import annotations

import base64
import binascii
import io
import os
import re
import stat
import urllib.parse
import warnings

from .base import ParsingErrorException

__all__ = [
    "LoaderWarning", "ReferenceRefused", "MAX_FILE_BYTES", "MAX_IMAGE_PIXELS", "MAX_DATA_URI_BYTES",
    "resolve_reference", "read_bytes", "open_image", "warn_skipped",
]

#: The largest file a loader reads (a model, a buffer, a texture), in bytes.
MAX_FILE_BYTES = 1 << 30
#: The largest image a loader decodes, in pixels (16384 x 16384).
MAX_IMAGE_PIXELS = 1 << 28
#: The largest ``data:`` URI payload a loader decodes, in bytes.
MAX_DATA_URI_BYTES = 1 << 28

_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


class LoaderWarning(UserWarning):
    """A part of a model file was skipped (a texture that cannot be read safely, an unsupported feature)."""


class ReferenceRefused(ParsingErrorException):
    """A model file points at something a loader does not read (outside its folder, a URL, too big)."""


def warn_skipped(model, what: str, why: str) -> None:
    """Warn (LoaderWarning) that ``what`` of ``model`` was skipped, and why."""
    warnings.warn(f"{model}: {what} skipped: {why}", LoaderWarning, stacklevel=3)


def resolve_reference(model, uri: str, folder=None) -> tuple[str, bytes | str]:
    """Where a reference of ``model`` leads: ``("data", payload bytes)`` or ``("file", absolute path)``.

    ``folder`` is the folder references are relative to (default: the model's own).  Raises
    ReferenceRefused for anything else (see the module doc).
    """
    if not isinstance(uri, str) or not uri:
        raise ReferenceRefused(f"{model}: an empty or non-text reference ({uri!r})")
    if "\x00" in uri or "%00" in uri:
        raise ReferenceRefused(f"{model}: reference {uri[:80]!r} contains a NUL byte")
    if uri.startswith("data:"):
        return "data", _data_uri(model, uri)
    if _SCHEME.match(uri) and not re.match(r"^[A-Za-z]:[\\/]", uri):
        scheme = uri.split(":", 1)[0]
        raise ReferenceRefused(f"{model}: reference {uri!r}: {scheme}: URIs are not read (local files only)")
    relative = urllib.parse.unquote(uri)
    if os.path.isabs(relative) or re.match(r"^[A-Za-z]:[\\/]", relative) or relative.startswith(("\\", "/")):
        raise ReferenceRefused(f"{model}: reference {uri!r}: absolute paths are not read")
    base = os.path.realpath(folder if folder is not None else os.path.dirname(os.path.abspath(os.fspath(model))))
    target = os.path.realpath(os.path.join(base, relative))
    if os.path.commonpath([base, target]) != base:
        raise ReferenceRefused(f"{model}: reference {uri!r} leads outside the model's folder {base}")
    return "file", target


def _data_uri(model, uri: str) -> bytes:
    header, sep, payload = uri.partition(",")
    if not sep:
        raise ReferenceRefused(f"{model}: a data: URI without a ',' ({uri[:40]!r}...)")
    if len(payload) > MAX_DATA_URI_BYTES * 4 // 3 + 4:
        raise ReferenceRefused(f"{model}: a data: URI of {len(payload)} characters (limit {MAX_DATA_URI_BYTES} bytes)")
    if header.endswith(";base64"):
        try:
            return base64.b64decode(payload, validate=True)  # a character outside base64 is an error
        except (binascii.Error, ValueError) as exc:
            raise ReferenceRefused(f"{model}: a data: URI that is not valid base64: {exc}") from None
    return urllib.parse.unquote_to_bytes(payload)


def read_bytes(model, path, limit: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of ``path`` (a file ``model`` refers to, or the model itself), at most ``limit``."""
    try:
        info = os.stat(path)
        if stat.S_ISDIR(info.st_mode):
            raise ReferenceRefused(f"{model}: {path} is a folder, not a file")
        if not stat.S_ISREG(info.st_mode):  # a FIFO, a device: opening or reading it could block
            raise ReferenceRefused(f"{model}: {path} is not a regular file")
        size = info.st_size
        if size > limit:
            raise ReferenceRefused(f"{model}: {path} is {size} bytes (limit {limit})")
        with open(path, "rb") as handle:
            data = handle.read(size + 1)  # one byte more shows a file that grew; never a limit-sized buffer
    except ReferenceRefused:
        raise
    except FileNotFoundError:
        raise ReferenceRefused(f"{model}: {path}: no such file") from None
    except OSError as exc:
        raise ReferenceRefused(f"{model}: {path}: cannot be read ({exc.strerror or exc})") from None
    if len(data) > size:
        raise ReferenceRefused(f"{model}: {path} grew while it was read")
    return data


def open_image(model, data: bytes, name: str):
    """A decoded PIL image (RGB or RGBA) from ``data``; ReferenceRefused when it is not a readable image.

    The size is read from the header first: more than :data:`MAX_IMAGE_PIXELS` pixels is refused
    before anything is decoded (a decompression bomb), and so is an empty file.
    """
    from PIL import Image, UnidentifiedImageError

    if not data:
        raise ReferenceRefused(f"{model}: image {name} is empty (0 bytes)")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            image = Image.open(io.BytesIO(data))
            width, height = image.size
            if width <= 0 or height <= 0 or width * height > MAX_IMAGE_PIXELS:
                raise ReferenceRefused(
                    f"{model}: image {name} declares {width} x {height} pixels (limit {MAX_IMAGE_PIXELS})"
                )
            image.load()
    except ReferenceRefused:
        raise
    except (UnidentifiedImageError, Image.DecompressionBombError, Image.DecompressionBombWarning) as exc:
        raise ReferenceRefused(f"{model}: image {name} cannot be read: {exc}") from None
    except (OSError, ValueError, SyntaxError, EOFError) as exc:  # truncated or corrupt image data
        raise ReferenceRefused(f"{model}: image {name} cannot be read: {exc}") from None
    if image.mode not in ("RGB", "RGBA"):
        image = image.convert("RGBA" if "A" in image.getbands() or "transparency" in image.info else "RGB")
    return image
