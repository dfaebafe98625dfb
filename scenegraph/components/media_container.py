"""Java3D ``MediaContainer``: where a Sound node's data comes from (a URL string, a URL object or a stream).

Sound is out of scope for this project: a MediaContainer only holds the reference, and nothing ever reads
the data.  The Sound nodes that use one (:mod:`scenegraph.nodes.sound`) play nothing.
"""

from __future__ import annotations

import os
import urllib.parse
import urllib.request

from ..core.clone import as_flag
from ..core.scene_graph_object import NodeComponent, describe
from ..exceptions import IllegalArgumentException, SoundException

__all__ = ["MediaContainer"]

#: URL schemes whose target is a local file this class can check (the others are kept unchecked).
_FILE_SCHEMES = ("file",)


class MediaContainer(NodeComponent):
    """Java3D ``MediaContainer``: a reference to sound data, and whether the application caches it.

    ``MediaContainer()``, ``MediaContainer(path)`` (a URL string), ``MediaContainer(url)`` (a URL object:
    ``urllib.parse.ParseResult`` / ``SplitResult``, or a ``pathlib.Path``) and ``MediaContainer(stream)``
    (a binary file-like object with ``read``).  At most one of the three is non-None at a time
    (IllegalArgumentException, as Java3D: "only one type of sound data may be simultaneously set
    non-null").  ``cacheEnable`` defaults to True.  ``ALLOW_CACHE_READ/WRITE`` guard the cache flag,
    ``ALLOW_URL_READ/WRITE`` the three data references (the stream too, as in Java3D).

    Differences from Java3D
    -----------------------
    * Java3D opens a URL when it is set and throws SoundException ("bad URL") when it cannot.  Here a
      ``file:`` URL or a plain path is checked the same way (the file must exist and be readable, else
      SoundException); other schemes (``http:`` ...) are kept without being opened: this project makes no
      network access.  Java3D's ``new URL(path)`` refuses a plain path without a scheme; it is accepted here.
    * The data is never read: sound plays nothing in this project.
    """

    ALLOW_CACHE_READ = 0
    ALLOW_CACHE_WRITE = 1
    ALLOW_URL_READ = 2
    ALLOW_URL_WRITE = 3
    _READ_CAPS = (0, 2)

    def __init__(self, source=None) -> None:
        super().__init__()
        self._cache_enable = True
        self._url_string: str | None = None
        self._url_object = None
        self._input_stream = None
        if source is None:
            return
        if isinstance(source, str):
            self._put_url_string(source, "MediaContainer(path)")
        elif _is_stream(source):
            self._put_input_stream(source, "MediaContainer(stream)")
        else:
            self._put_url_object(source, "MediaContainer(url)")

    # -- cache ----------------------------------------------------------------
    def set_cache_enable(self, flag: bool) -> None:
        """Java3D ``setCacheEnable``: whether the application keeps the data cached (True by default)."""
        self._check_cap(MediaContainer.ALLOW_CACHE_WRITE, "setCacheEnable")
        self._cache_enable = as_flag(flag, f"{describe(self)}: setCacheEnable")
        self._changed()

    def get_cache_enable(self) -> bool:
        """Java3D ``getCacheEnable``."""
        self._check_cap(MediaContainer.ALLOW_CACHE_READ, "getCacheEnable")
        return self._cache_enable

    # -- the data reference -----------------------------------------------------
    def set_url(self, url) -> None:
        """Java3D ``setURL(String)`` / ``setURL(URL)`` (deprecated there): a string or a URL object."""
        self._check_cap(MediaContainer.ALLOW_URL_WRITE, "setURL")
        if url is None or isinstance(url, str):
            self._put_url_string(url, "setURL")
        else:
            self._put_url_object(url, "setURL")

    def set_url_string(self, path: str | None) -> None:
        """Java3D ``setURLString``: the sound data's URL as a string (None clears it)."""
        self._check_cap(MediaContainer.ALLOW_URL_WRITE, "setURLString")
        self._put_url_string(path, "setURLString")

    def set_url_object(self, url) -> None:
        """Java3D ``setURLObject``: the sound data's URL as an object (None clears it)."""
        self._check_cap(MediaContainer.ALLOW_URL_WRITE, "setURLObject")
        self._put_url_object(url, "setURLObject")

    def set_input_stream(self, stream) -> None:
        """Java3D ``setInputStream``: a stream holding the sound data (None clears it)."""
        self._check_cap(MediaContainer.ALLOW_URL_WRITE, "setInputStream")
        self._put_input_stream(stream, "setInputStream")

    def get_url(self) -> str | None:
        """Java3D ``getURL`` (deprecated there): the URL string, as ``getURLString``."""
        self._check_cap(MediaContainer.ALLOW_URL_READ, "getURL")
        return self._url_string

    def get_url_string(self) -> str | None:
        """Java3D ``getURLString``."""
        self._check_cap(MediaContainer.ALLOW_URL_READ, "getURLString")
        return self._url_string

    def get_url_object(self):
        """Java3D ``getURLObject``."""
        self._check_cap(MediaContainer.ALLOW_URL_READ, "getURLObject")
        return self._url_object

    def get_input_stream(self):
        """Java3D ``getInputStream``."""
        self._check_cap(MediaContainer.ALLOW_URL_READ, "getInputStream")
        return self._input_stream

    cache_enable = property(lambda self: self.get_cache_enable(), lambda self, v: self.set_cache_enable(v))
    url_string = property(lambda self: self.get_url_string(), lambda self, v: self.set_url_string(v))
    url_object = property(lambda self: self.get_url_object(), lambda self, v: self.set_url_object(v))
    input_stream = property(lambda self: self.get_input_stream(), lambda self, v: self.set_input_stream(v))

    # -- storage ----------------------------------------------------------------
    def _only_one(self, keep: str, what: str) -> None:
        others = {"url_string": self._url_string, "url_object": self._url_object,
                  "input_stream": self._input_stream}
        others.pop(keep)
        if any(v is not None for v in others.values()):
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: only one type of sound data (URL string, URL object or input "
                "stream) may be non-null at a time; set the others to None first"
            )

    def _put_url_string(self, path, what: str) -> None:
        if path is not None:
            if not isinstance(path, str):
                raise TypeError(f"{describe(self)}: {what} takes a str or None, got {type(path).__name__}")
            self._only_one("url_string", what)
            _check_readable(self, path, what)
        self._url_string = path
        self._changed()

    def _put_url_object(self, url, what: str) -> None:
        if url is not None:
            if isinstance(url, (urllib.parse.ParseResult, urllib.parse.SplitResult)):
                text = url.geturl()
            elif isinstance(url, os.PathLike):
                text = os.fspath(url)
            else:
                raise TypeError(
                    f"{describe(self)}: {what} takes a URL object (urllib.parse.ParseResult or SplitResult, "
                    f"or a pathlib.Path) or None, got {type(url).__name__}"
                )
            self._only_one("url_object", what)
            _check_readable(self, text, what)
        self._url_object = url
        self._changed()

    def _put_input_stream(self, stream, what: str) -> None:
        if stream is not None:
            if not _is_stream(stream):
                raise TypeError(f"{describe(self)}: {what} takes a readable stream or None, got "
                                f"{type(stream).__name__}")
            self._only_one("input_stream", what)
        self._input_stream = stream
        self._changed()

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._cache_enable = original._cache_enable
        self._url_string = original._url_string
        self._url_object = original._url_object
        self._input_stream = original._input_stream


def _is_stream(value) -> bool:
    return callable(getattr(value, "read", None))


def _check_readable(owner, text: str, what: str) -> None:
    """Java3D opens the URL to test it: a local file must exist and be readable, else SoundException."""
    parsed = urllib.parse.urlparse(text)
    if len(parsed.scheme) > 1 and parsed.scheme not in _FILE_SCHEMES:
        return  # a remote URL: kept, never opened (no network access)
    path = urllib.request.url2pathname(parsed.path) if parsed.scheme in _FILE_SCHEMES else text
    if not (os.path.isfile(path) and os.access(path, os.R_OK)):
        raise SoundException(f"{describe(owner)}: {what}: bad URL {text!r}: no readable file at {path!r}")
