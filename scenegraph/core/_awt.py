"""The two ``java.awt`` value types Java3D's API takes: ``Point`` and ``Dimension``.

Java3D passes pixel offsets as ``java.awt.Point`` and pixel sizes as ``java.awt.Dimension``
(``Raster``, ``Canvas3D``, ``Screen3D``).  Here they are immutable pairs; the methods taking one
accept any pair (a tuple, a list, or an object with ``x``/``y`` or ``width``/``height``).
"""

from __future__ import annotations

from collections import namedtuple

__all__ = ["Dimension", "Point"]

Dimension = namedtuple("Dimension", "width height")
Dimension.__doc__ = "``java.awt.Dimension``: a (width, height) pair in pixels."

Point = namedtuple("Point", "x y")
Point.__doc__ = "``java.awt.Point``: an (x, y) pair in pixels."
