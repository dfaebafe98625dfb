"""Java3D's loader interface (``com.sun.j3d.loaders``): Loader, LoaderBase, Scene, SceneBase, their exceptions.

A loader turns a model file into a :class:`Scene`: a BranchGroup holding the
model (``getSceneGroup``) plus what the file defined besides geometry --
named objects, view groups with their fields of view, lights, fogs,
backgrounds, behaviors, sounds and a description.  ``load`` raises
``FileNotFoundError`` (Java's ``FileNotFoundException``) for a file that is not
there, :class:`IncorrectFormatException` for a file that is not of the
loader's format, and :class:`ParsingErrorException` for one that is but cannot
be read; both are RuntimeExceptions in Java3D, and their messages here always
name the file.

Differences from Java3D
    ``load`` takes a path (``str`` or ``os.PathLike``); Java's ``load(URL)``
    and ``load(Reader)`` overloads are not provided: this library never opens
    a URL (a model's references to ``http://`` or ``file://`` are refused), and
    a text stream has no folder for the files it references.  ``setBaseUrl``
    raises for the same reason.  ``getNamedObjects`` returns a ``dict`` (Java's
    ``Hashtable``), the other getters lists or None (Java's arrays or null).
"""

from __future__ import annotations

import os

from .._naming import JavaNames
from ..exceptions import IllegalArgumentException

__all__ = [
    "IncorrectFormatException", "ParsingErrorException", "Loader", "LoaderBase", "Scene", "SceneBase",
]


class IncorrectFormatException(RuntimeError):
    """Java3D ``com.sun.j3d.loaders.IncorrectFormatException``: the file is not of the loader's format."""


class ParsingErrorException(RuntimeError):
    """Java3D ``com.sun.j3d.loaders.ParsingErrorException``: the file is of the format but cannot be read."""


class Loader(JavaNames):
    """Java3D ``com.sun.j3d.loaders.Loader``: the interface of every model loader (use :class:`LoaderBase`)."""

    LOAD_LIGHT_NODES = 1
    LOAD_FOG_NODES = 2
    LOAD_BACKGROUND_NODES = 4
    LOAD_BEHAVIOR_NODES = 8
    LOAD_VIEW_GROUPS = 16
    LOAD_SOUND_NODES = 32
    LOAD_ALL = 0xFFFFFFFF

    def load(self, path) -> "Scene":
        """Read the model file at ``path`` (relative paths are taken from the base path when one is set)."""
        raise NotImplementedError(f"{type(self).__name__} must implement load(path)")


class LoaderBase(Loader):
    """Java3D ``com.sun.j3d.loaders.LoaderBase``: the flags and the base path a loader keeps.

    ``LoaderBase()`` loads everything (``LOAD_ALL``); ``LoaderBase(flags)``
    what the flags say.  The base path is the folder a model's own
    references (textures, MTL libraries, buffers) are read from; by default
    the folder of the file being loaded.
    """

    def __init__(self, flags: int = Loader.LOAD_ALL) -> None:
        self._flags = _flags(flags, type(self).__name__)
        self._base_path: str | None = None

    def set_flags(self, flags: int) -> None:
        """Which optional parts of a file to load (``LOAD_*`` bits, or'ed)."""
        self._flags = _flags(flags, "setFlags")

    def get_flags(self) -> int:
        return self._flags

    def set_base_path(self, path_name) -> None:
        """The folder the model's references are read from (None: the loaded file's folder)."""
        if path_name is not None and not isinstance(path_name, (str, os.PathLike)):
            raise TypeError(f"setBasePath takes a path (str) or None, got {type(path_name).__name__}")
        self._base_path = None if path_name is None else os.fspath(path_name)

    def get_base_path(self) -> str | None:
        return self._base_path

    def set_base_url(self, url) -> None:
        """Not supported: this library reads local files only (module doc)."""
        raise IllegalArgumentException(
            f"setBaseUrl({url!r}): loading from URLs is not supported (local files only); use setBasePath"
        )

    def get_base_url(self):
        """Always None (URLs are not supported)."""
        return None

    flags = property(lambda self: self.get_flags(), lambda self, v: self.set_flags(v))
    base_path = property(lambda self: self.get_base_path(), lambda self, v: self.set_base_path(v))

    def _resolve(self, path) -> str:
        """The file to open for ``path``: relative to the base path when one is set."""
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"{type(self).__name__}.load takes a file path, got {type(path).__name__}")
        path = os.fspath(path)
        if self._base_path is not None and not os.path.isabs(path):
            path = os.path.join(self._base_path, path)
        if not os.path.isfile(path):
            if os.path.isdir(path):
                raise IncorrectFormatException(f"{path}: is a folder, not a model file")
            if os.path.exists(path):  # a FIFO or a device: opening it could block
                raise IncorrectFormatException(f"{path}: not a regular file")
            raise FileNotFoundError(f"{path}: no such file")
        return path


def _flags(flags, what: str) -> int:
    if isinstance(flags, bool) or not isinstance(flags, int):
        raise TypeError(f"{what}: flags must be an int (LOAD_* bits), got {flags!r}")
    return flags & 0xFFFFFFFF


class Scene(JavaNames):
    """Java3D ``com.sun.j3d.loaders.Scene``: what a loader returns (see :class:`SceneBase`)."""


class SceneBase(Scene):
    """Java3D ``com.sun.j3d.loaders.SceneBase``: the scene group and the lists a loader fills with ``add*``."""

    def __init__(self) -> None:
        self._scene_group = None
        self._named: dict = {}
        self._description: str | None = None
        self._views: list = []
        self._fovs: list = []
        self._behaviors: list = []
        self._lights: list = []
        self._fogs: list = []
        self._backgrounds: list = []
        self._sounds: list = []

    # -- what loaders call ------------------------------------------------------------------------
    def set_scene_group(self, scene) -> None:
        self._scene_group = scene

    def add_view_group(self, tg) -> None:
        self._views.append(tg)

    def add_horizontal_fov(self, hfov: float) -> None:
        self._fovs.append(float(hfov))

    def add_behavior_node(self, behavior) -> None:
        self._behaviors.append(behavior)

    def add_light_node(self, light) -> None:
        self._lights.append(light)

    def add_background_node(self, background) -> None:
        self._backgrounds.append(background)

    def add_sound_node(self, sound) -> None:
        self._sounds.append(sound)

    def add_fog_node(self, fog) -> None:
        self._fogs.append(fog)

    def add_description(self, description: str) -> None:
        """Java3D's ``addDescription``: sets (replaces) the description."""
        self._description = description

    def add_named_object(self, name: str, obj) -> None:
        """Java3D's ``addNamedObject``: a taken name gets ``[1]``, ``[2]``, ... appended."""
        if name not in self._named:
            self._named[name] = obj
            return
        index = 1
        while f"{name}[{index}]" in self._named:
            index += 1
        self._named[f"{name}[{index}]"] = obj

    # -- what users call --------------------------------------------------------------------------
    def get_scene_group(self):
        """The BranchGroup holding the loaded model."""
        return self._scene_group

    def get_view_groups(self) -> list | None:
        """TransformGroups each holding a ViewPlatform (a camera of the file); None when there are none."""
        return list(self._views) or None

    def get_horizontal_fovs(self) -> list | None:
        """The horizontal fields of view (radians) of the view groups, in their order; None when none."""
        return list(self._fovs) or None

    def get_light_nodes(self) -> list | None:
        return list(self._lights) or None

    def get_named_objects(self) -> dict:
        """Name -> scene graph object (the live table: Java3D returns its Hashtable)."""
        return self._named

    def get_background_nodes(self) -> list | None:
        return list(self._backgrounds) or None

    def get_fog_nodes(self) -> list | None:
        return list(self._fogs) or None

    def get_behavior_nodes(self) -> list | None:
        return list(self._behaviors) or None

    def get_sound_nodes(self) -> list | None:
        return list(self._sounds) or None

    def get_description(self) -> str | None:
        return self._description

    scene_group = property(lambda self: self.get_scene_group())
    named_objects = property(lambda self: self.get_named_objects())
    description = property(lambda self: self.get_description())
