"""The module paths of the flat layout (before ``docs/architecture.md``'s packages) keep working.

``import scenegraph.vecmath``, ``from scenegraph.compile import SceneCompiler``,
``from scenegraph.nodes.appearance import Material`` ... name the same module objects as their new
homes (``scenegraph.math.vecmath``, ``scenegraph.render.extract``, ``scenegraph.components.appearance``),
so ``isinstance`` and monkeypatching behave as before.  Aliases of modules that ``import scenegraph``
has already loaded go straight into ``sys.modules``; the others are resolved on first import by a
meta-path finder.  Nothing here imports a module that would not be imported anyway.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys

#: old module name -> new module name
ALIASES = {
    "scenegraph.vecmath": "scenegraph.math.vecmath",
    "scenegraph._matrices": "scenegraph.math._matrices",
    "scenegraph.transform3d": "scenegraph.math.transform3d",
    "scenegraph.nodes.scene_graph_object": "scenegraph.core.scene_graph_object",
    "scenegraph.nodes.clone": "scenegraph.core.clone",
    "scenegraph.nodes.appearance": "scenegraph.components.appearance",
    "scenegraph.nodes.texture": "scenegraph.components.texture",
    "scenegraph.nodes.geometry": "scenegraph.components.geometry",
    "scenegraph.nodes.geometry_array": "scenegraph.components.geometry_array",
    "scenegraph.nodes.indexed_geometry_array": "scenegraph.components.indexed_geometry_array",
    "scenegraph.image_component": "scenegraph.components.image_component",
    "scenegraph.universe": "scenegraph.nodes.universe",
    "scenegraph.scene_graph_path": "scenegraph.nodes.scene_graph_path",
    "scenegraph.compile": "scenegraph.render.extract",
    "scenegraph.render_data": "scenegraph.render.data",
    "scenegraph._environment": "scenegraph.render._environment",
    "scenegraph.canvas": "scenegraph.view.canvas",
    "scenegraph.simple_universe": "scenegraph.utils.universe",
    "scenegraph.texture_loader": "scenegraph.utils.image.texture_loader",
    "scenegraph.snapshot": "scenegraph.testing.snapshot",
    "scenegraph.pytest_plugin": "scenegraph.testing.pytest_plugin",
    "scenegraph.tree": "scenegraph.cli.tree",
    "scenegraph.primitives": "scenegraph.utils.geometry",
    "scenegraph.geometry_info": "scenegraph.utils.geometry",
}
#: old packages whose submodules moved along (scenegraph.primitives.box -> scenegraph.utils.geometry.box)
PACKAGES = {"scenegraph.primitives": "scenegraph.utils.geometry",
            "scenegraph.geometry_info": "scenegraph.utils.geometry"}


def new_name(old: str) -> str | None:
    """Where the module once called ``old`` lives now, or None if it did not move."""
    if old in ALIASES:
        return ALIASES[old]
    for package, target in PACKAGES.items():
        if old.startswith(package + "."):
            return target + old[len(package):]
    return None


class _AliasFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Imports an old module name as the module object of its new name."""

    def find_spec(self, fullname, path=None, target=None):
        return importlib.util.spec_from_loader(fullname, self) if new_name(fullname) else None

    def create_module(self, spec):
        return importlib.import_module(new_name(spec.name))

    def exec_module(self, module):  # the target module is already executed
        pass


def install() -> None:
    """Register the aliases of loaded modules and the finder for the rest (idempotent)."""
    for old, new in ALIASES.items():
        if new in sys.modules:
            module = sys.modules.setdefault(old, sys.modules[new])
            parent, _, leaf = old.rpartition(".")
            if not hasattr(sys.modules[parent], leaf):  # scenegraph.compile.X; scenegraph.snapshot stays the function
                setattr(sys.modules[parent], leaf, module)
    if not any(isinstance(finder, _AliasFinder) for finder in sys.meta_path):
        sys.meta_path.insert(0, _AliasFinder())  # before PathFinder, which would load a second copy
