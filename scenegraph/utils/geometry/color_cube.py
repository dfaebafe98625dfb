"""ColorCube: Java3D's ``com.sun.j3d.utils.geometry.ColorCube``.

The cube every Java3D tutorial starts with: one QuadArray of 24 vertices
(``COORDINATES | COLOR_3``), one colour per face, no Appearance, so it is drawn
unlit with its per-vertex colours.  The vertex order and colours below are
Java3D's, face by face: front (+z) red, back (-z) green, right (+x) blue,
left (-x) yellow, top (+y) magenta, bottom (-y) cyan; each face is
counter-clockwise seen from outside the cube.
"""

from __future__ import annotations


import numpy as np

from ..._numbers import is_number
from ...components.geometry_array import GeometryArray, QuadArray
from ...nodes.leaf import Shape3D

__all__ = ["ColorCube"]

# Java3D's ``verts`` array (24 vertices, 4 per face, in face order front, back, right, left, top, bottom).
_VERTS = np.array(
    [
        # front face (+z)
        (1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1),
        # back face (-z)
        (-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1),
        # right face (+x)
        (1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1),
        # left face (-x)
        (-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1),
        # top face (+y)
        (1, 1, 1), (1, 1, -1), (-1, 1, -1), (-1, 1, 1),
        # bottom face (-y)
        (-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1),
    ],
    dtype=np.float32,
)
_VERTS.flags.writeable = False

# Java3D's ``colors`` array: one colour per face, repeated for its four vertices.
_FACE_COLORS = (
    (1, 0, 0),  # front, red
    (0, 1, 0),  # back, green
    (0, 0, 1),  # right, blue
    (1, 1, 0),  # left, yellow
    (1, 0, 1),  # top, magenta
    (0, 1, 1),  # bottom, cyan
)
_COLORS = np.repeat(np.array(_FACE_COLORS, dtype=np.float32), 4, axis=0)
_COLORS.flags.writeable = False


class ColorCube(Shape3D):
    """Java3D ``ColorCube``: a Shape3D cube with a different colour on each face.

    Parameters
    ----------
    scale : float, optional
        Half the edge length: the corners are ``(-scale, -scale, -scale)`` and
        ``(scale, scale, scale)``.  Default 1.0.

    Notes
    -----
    As in Java3D, the coordinates are scaled in single precision
    (``verts[i] * (float) scale``), so ``ColorCube(0.2)`` has corners at
    ``float32(0.2)`` = 0.20000000298..., exactly what Java3D's
    ``getCoordinates`` reports.  The shape has no Appearance and its
    geometry's capabilities are Java3D's defaults (none set).

    Examples
    --------
    >>> cube = ColorCube(0.4)
    >>> cube.getScale()
    0.4
    >>> cube.getGeometry().getVertexCount()
    24
    """

    def __init__(self, scale: float = 1.0) -> None:
        if not is_number(scale):
            raise TypeError(f"ColorCube(scale) takes a number, got {type(scale).__name__} {scale!r}")
        scale = float(scale)
        cube = QuadArray(24, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
        cube.set_coordinates(0, (_VERTS * np.float32(scale)).astype(np.float64))
        cube.set_colors(0, _COLORS)
        super().__init__(cube)
        self._scale = scale

    def get_scale(self) -> float:
        """The scale given to the constructor (Java ``getScale()``, since Java3D 1.2.1)."""
        return self._scale

    def get_shape(self) -> Shape3D:
        """This cube itself (Java's deprecated ``getShape()``, from before ColorCube extended Shape3D)."""
        return self

    scale = property(lambda self: self.get_scale(), doc="Read-only: the scale given to the constructor.")
