"""``scenegraph.load(path)``: the loader for a file, told by its first bytes, then by its extension."""

from __future__ import annotations

import os

from ._safety import ReferenceRefused
from .base import IncorrectFormatException, Loader, LoaderBase, SceneBase
from .gltf import GltfLoader
from .mesh_files import MeshFileLoader
from .objectfile import ObjectFile

__all__ = ["load", "loader_for", "FORMATS"]

#: Extension -> the loader class that reads it.
FORMATS: dict[str, type] = {
    ".gltf": GltfLoader, ".glb": GltfLoader, ".obj": ObjectFile,
    ".ply": MeshFileLoader, ".stl": MeshFileLoader, ".off": MeshFileLoader,
}
_HEAD = 256


def _sniff(head: bytes) -> type | None:
    """The loader the first bytes of a file call for, or None when they say nothing certain."""
    text = head.lstrip(b"\xef\xbb\xbf \t\r\n")
    if head.startswith(b"glTF"):
        return GltfLoader
    if text.startswith(b"{"):
        return GltfLoader  # JSON: the only JSON format here is glTF
    if text[:4] in (b"ply\n", b"ply\r"):
        return MeshFileLoader
    first = text.split(None, 1)[0] if text.split(None, 1) else b""
    if first in (b"OFF", b"COFF", b"NOFF", b"CNOFF", b"STOFF", b"4OFF", b"nOFF"):
        return MeshFileLoader
    return None


def loader_for(path, flags: int = Loader.LOAD_ALL) -> LoaderBase:
    """A loader for the model file at ``path`` (its content first: a GLB named ``.obj`` is read as glTF).

    Raises FileNotFoundError when there is no such file and IncorrectFormatException when the file is
    empty or of no supported format (the message names the file and the formats).
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"load takes a file path, got {type(path).__name__}")
    path = os.fspath(path)
    if os.path.isdir(path):
        raise IncorrectFormatException(f"{path}: is a folder, not a model file")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such file")
    if not os.path.isfile(path):  # a FIFO or a device: opening it could block
        raise IncorrectFormatException(f"{path}: not a regular file")
    head = _head(path)
    if not head:
        raise IncorrectFormatException(f"{path}: empty file (0 bytes)")
    cls = _sniff(head) or FORMATS.get(os.path.splitext(path)[1].lower())
    if cls is None:
        known = ", ".join(sorted(FORMATS))
        raise IncorrectFormatException(f"{path}: not a model file this library reads ({known})")
    return cls(flags)


def _head(path: str) -> bytes:
    try:
        with open(path, "rb") as handle:
            return handle.read(_HEAD)
    except OSError as exc:
        raise ReferenceRefused(f"{path}: cannot be read ({exc.strerror or exc})") from None


def load(path, flags: int = Loader.LOAD_ALL) -> SceneBase:
    """Load a model file (glTF/GLB, OBJ, PLY, STL, OFF) into a :class:`~scenegraph.loaders.SceneBase`.

    ``scene.get_scene_group()`` is the BranchGroup to add to a universe; the other getters give
    what the file defined besides geometry (named objects, cameras as view groups, lights,
    animations as behaviors).  ``flags`` are the ``Loader.LOAD_*`` bits (default: everything).
    Errors: FileNotFoundError, IncorrectFormatException (not a supported format),
    ParsingErrorException (a file of the format that cannot be read); each names the file.
    """
    return loader_for(path, flags).load(path)
