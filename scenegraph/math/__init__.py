"""Layer 0, math: javax.vecmath (tuples, points, vectors, colours, matrices, quaternions) and Transform3D.

May import: numpy, :mod:`scenegraph.exceptions`, :mod:`scenegraph._naming`.
"""

from .hi_res_coord import HiResCoord
from .transform3d import Transform3D
from .vecmath import *  # noqa: F401,F403
from .vecmath import __all__ as _vecmath_all

__all__ = ["HiResCoord", "Transform3D", *_vecmath_all]
