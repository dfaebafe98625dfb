"""Model-file loaders: Java3D's ``com.sun.j3d.loaders`` interface and the formats it reads.

``scenegraph.load(path)`` (:func:`load`) reads glTF/GLB, Wavefront OBJ, PLY,
STL and OFF into a :class:`SceneBase` whose ``get_scene_group()`` is the
BranchGroup to add to a universe.  The Java3D classes: :class:`Loader`,
:class:`LoaderBase`, :class:`Scene`, :class:`SceneBase`,
:class:`IncorrectFormatException`, :class:`ParsingErrorException`,
:class:`ObjectFile` (Java3D's OBJ loader); and this library's
:class:`GltfLoader` and :class:`MeshFileLoader` (PLY/STL/OFF), each on its
own strict parser.  :func:`write_glb` writes a scene graph back out as GLB.
``docs/loaders.md`` says what each format becomes.
"""

from ._dispatch import FORMATS, load, loader_for
from ._safety import LoaderWarning
from .export import ExportError, write_glb
from .base import IncorrectFormatException, Loader, LoaderBase, ParsingErrorException, Scene, SceneBase
from .gltf import GltfLoader
from .mesh_files import MeshFileLoader
from .objectfile import ObjectFile

__all__ = [
    "load", "loader_for", "FORMATS", "LoaderWarning", "IncorrectFormatException", "ParsingErrorException",
    "Loader", "LoaderBase", "Scene", "SceneBase", "GltfLoader", "MeshFileLoader", "ObjectFile", "write_glb",
    "ExportError",
]
