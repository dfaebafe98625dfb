"""Layer 9, testing: off-screen snapshots and animations, image assertions and the pytest plugin.

May import: every layer below (it renders through :mod:`scenegraph.view`).
"""

from .animate import assert_frame_matches, process_pool, render_animation, render_frame
from .assertions import *  # noqa: F401,F403
from .assertions import __all__ as _assertions_all

__all__ = [*_assertions_all, "render_animation", "render_frame", "assert_frame_matches", "process_pool"]
