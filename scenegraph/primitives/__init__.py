"""Geometry primitives of Java3D's utilities (``com.sun.j3d.utils.geometry``)."""

from .color_cube import ColorCube

__all__ = ["ColorCube"]
