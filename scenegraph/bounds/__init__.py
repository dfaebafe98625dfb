"""Layer 1, bounds: Java3D's Bounds, BoundingSphere, BoundingBox and BoundingPolytope.

May import: :mod:`scenegraph.math` and layer 0.
"""

from ._bounds import BoundingBox, BoundingPolytope, BoundingSphere, Bounds

__all__ = ["Bounds", "BoundingSphere", "BoundingBox", "BoundingPolytope"]
