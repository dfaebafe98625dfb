"""Layer 5, render: the pure seam between the scene graph and a renderer.

:class:`SceneExtractor` watches a live universe and hands out what is drawn as plain data
(:mod:`.data`: DrawItems, lights, fog, background, camera) and, each frame, the incremental
:class:`~.data.FrameDiff`.  Not to be confused with :meth:`BranchGroup.compile`, which marks a
branch compiled; this package imports no GL.

May import: :mod:`scenegraph.nodes` and the layers below it.
"""

from .data import *  # noqa: F401,F403
from .data import __all__ as _data_all
from .extract import SceneCompiler, SceneExtractor

__all__ = ["SceneExtractor", "SceneCompiler", *_data_all]
