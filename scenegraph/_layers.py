"""The package layers of scenegraph and the one rule per layer: what it may import (``docs/architecture.md``).

A module may import modules of its own layer and of the layers below it, never above; the backend
sees the scene graph only as plain data (:mod:`scenegraph.render.data`).  ``tests/architecture/test_architecture.py``
walks every import of the package and holds it to these rules.  This module imports nothing.
"""

from __future__ import annotations

#: (layer, package prefixes), lowest first.  The package ``__init__`` files of ``scenegraph`` itself sit on top.
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("base", ("scenegraph.exceptions", "scenegraph._naming", "scenegraph._validate", "scenegraph._layers", "scenegraph._numbers")),
    ("math", ("scenegraph.math",)),
    ("bounds", ("scenegraph.bounds",)),
    ("core", ("scenegraph.core",)),
    ("components", ("scenegraph.components",)),
    ("nodes", ("scenegraph.nodes", "scenegraph.behaviors")),
    ("render", ("scenegraph.render",)),
    ("backend", ("scenegraph.backend",)),
    ("view", ("scenegraph.view",)),
    ("utils", ("scenegraph.utils", "scenegraph.loaders")),
    ("testing", ("scenegraph.testing",)),
    ("cli", ("scenegraph.cli", "scenegraph.__main__", "scenegraph._compat", "scenegraph")),
)

#: What the backend may import of the package: plain data and the exceptions, nothing of the graph.
BACKEND_MAY_IMPORT = ("scenegraph.backend", "scenegraph.render.data", "scenegraph.exceptions")


def layer_of(module: str) -> int:
    """Index in :data:`LAYERS` of the layer holding ``module`` (the longest matching prefix wins)."""
    best, best_len = None, -1
    for index, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > best_len:
                best, best_len = index, len(prefix)
    if best is None:
        raise ValueError(f"{module} is in no layer of scenegraph._layers.LAYERS")
    return best
