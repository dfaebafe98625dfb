"""Geometry primitives of Java3D's utilities (``com.sun.j3d.utils.geometry``)."""

from .box import Box
from .color_cube import ColorCube
from .cone import Cone
from .cylinder import Cylinder
from .primitive import Primitive
from .sphere import Sphere

__all__ = ["Box", "ColorCube", "Cone", "Cylinder", "Primitive", "Sphere"]
