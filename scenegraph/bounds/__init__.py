"""Layer 1, bounds: Java3D's Bounds, BoundingSphere, BoundingBox and BoundingPolytope.

May import: :mod:`scenegraph.math` and layer 0.
"""

from .bounds import Bounds
from .box import BoundingBox
from .polytope import BoundingPolytope
from .sphere import BoundingSphere

__all__ = ["Bounds", "BoundingSphere", "BoundingBox", "BoundingPolytope"]
