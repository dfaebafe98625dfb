"""What the whole backend shares and that needs no GL: the process's GL lock and the work counters' names.

:mod:`.offscreen` (imported without GL) and the GL side (:mod:`._renderer`, :mod:`._scene_state`) both
use these, so they live below both: the GL side never imports :mod:`.offscreen` back.
"""

from __future__ import annotations

import threading

__all__ = ["GL_LOCK", "STAT_NAMES"]

#: The work counters in ``OffscreenRenderer.stats`` and each scene's stats.
STAT_NAMES = (
    "mesh_builds", "mesh_evictions", "nodes_added", "nodes_removed",
    "pose_updates", "visibility_toggles", "restyles", "frames", "texture_uploads", "draw_calls",
)

#: Serialises every use of the process's GL context and of the renderer's scenes (re-entrant).
GL_LOCK = threading.RLock()
