"""Layer 9, testing: off-screen snapshots, image assertions and the pytest plugin.

May import: every layer below (it renders through :mod:`scenegraph.view`).
"""

from .assertions import *  # noqa: F401,F403
from .assertions import __all__ as _assertions_all

__all__ = [*_assertions_all]
