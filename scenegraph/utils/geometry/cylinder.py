"""Cylinder: Java3D's ``com.sun.j3d.utils.geometry.Cylinder``."""

from __future__ import annotations

import numpy as np

from . import _quadrics
from .primitive import (
    RoundPrimitive,
    BOTTOM_DISK, CYLINDER, TOP_DISK, Primitive, bind_args, check_appearance, check_int, check_size,
    check_triangles,
)  # fmt: skip

__all__ = ["Cylinder"]


def cylinder_triangles(xdiv: int, ydiv: int) -> int:
    """Triangles of a Cylinder: the body strip of ``2 * ydiv * (xdiv + 1)`` vertices and two caps."""
    return 2 * ydiv * (xdiv + 1) - 2 + 2 * xdiv

_OVERLOADS = (
    (),
    ("radius", "height"),
    ("radius", "height", "appearance"),
    ("radius", "height", "primflags", "appearance"),
    ("radius", "height", "primflags", "xdivision", "ydivision", "appearance"),
)
_DEFAULTS = {
    "radius": 1.0, "height": 2.0, "primflags": Primitive.GENERATE_NORMALS,
    "xdivision": 15, "ydivision": 1, "appearance": None,
}  # fmt: skip


class Cylinder(RoundPrimitive):
    """Java3D ``Cylinder``: a capped cylinder along +y, centred at the origin.

    Constructors (Java's overloads; keywords of the same names work too)::

        Cylinder()                     # radius 1, height 2, GENERATE_NORMALS, 15 x 1 divisions
        Cylinder(radius, height)
        Cylinder(radius, height, appearance)
        Cylinder(radius, height, primflags, appearance)
        Cylinder(radius, height, primflags, xdivision, ydivision, appearance)

    Parameters
    ----------
    radius : float
        Radius (``>= 0``), rounded to float32.
    height : float
        Height (``>= 0``): y spans [-height/2, height/2].
    primflags : int
        OR of the :class:`Primitive` flags.  Default ``GENERATE_NORMALS``.
    xdivision : int
        Divisions around the axis (``>= 1``).  Default 15.
    ydivision : int
        Divisions along the height (``>= 1``).  Default 1.
    appearance : Appearance or None
        Shared by the three parts; None gives the default lit grey appearance.

    Notes
    -----
    Parts: ``BODY`` (0), ``TOP`` (1), ``BOTTOM`` (2).  The body is ONE
    :class:`TriangleStripArray` of ``2 * ydivision * (xdivision + 1)`` vertices:
    Java puts every ring in the same strip, so consecutive rings are joined by
    two (degenerate-looking) triangles, and :meth:`get_num_triangles` counts
    them.  TOP and BOTTOM are :class:`TriangleFanArray` disks of
    ``xdivision + 2`` vertices facing +y and -y.  The BOTTOM geometry is cached
    under the same key as a Cone's CAP and is shared with it.

    Differences from Java3D: negative sizes and divisions < 1 (Java fails with
    an ArrayIndexOutOfBoundsException) raise IllegalArgumentException, and so
    do divisions giving more than :attr:`Primitive.MAX_TRIANGLES` triangles
    (``2 * ydivision * (xdivision + 1) - 2 + 2 * xdivision``), before
    anything is built; Java builds them, however long that takes.

    Examples
    --------
    >>> cyl = Cylinder()
    >>> cyl.getShape(Cylinder.BODY).getGeometry().getStripVertexCounts()
    [32]
    """

    BODY = 0
    TOP = 1
    BOTTOM = 2
    _NUM_PARTS = 3
    _PART_NAMES = ("BODY", "TOP", "BOTTOM")

    def __init__(self, *args, **kwargs) -> None:
        p = bind_args("Cylinder", args, kwargs, _OVERLOADS, _DEFAULTS)
        radius = check_size("Cylinder", "radius", p["radius"])
        height = check_size("Cylinder", "height", p["height"])
        flags = check_int("Cylinder", "primflags", p["primflags"])
        xdiv = check_int("Cylinder", "xdivision", p["xdivision"], minimum=1)
        ydiv = check_int("Cylinder", "ydivision", p["ydivision"], minimum=1)
        divisions = f"xdivision {xdiv} x ydivision {ydiv}"
        check_triangles("Cylinder", divisions, cylinder_triangles(xdiv, ydiv))
        appearance = check_appearance("Cylinder", p["appearance"])
        super().__init__()
        self._radius, self._height = radius, height
        self._xdivisions, self._ydivisions = xdiv, ydiv
        self._flags = flags
        outside = not flags & Primitive.GENERATE_NORMALS_INWARD
        y_up = bool(flags & Primitive.GENERATE_TEXTURE_COORDS_Y_UP)
        half = float(np.float32(height) / np.float32(2.0))  # Java's height/2.0f (cache key only)

        def body():
            return _quadrics.cylinder(height, radius, xdiv, ydiv, outside, y_up)

        def top():
            return _quadrics.disk(radius, xdiv, height / 2.0, outside, y_up)

        def bottom():
            return _quadrics.disk(radius, xdiv, -height / 2.0, not outside, y_up)

        parts = (
            (CYLINDER, float(self.BODY), radius, height, xdiv, ydiv, body),
            (TOP_DISK, radius, radius, half, xdiv, xdiv, top),
            (BOTTOM_DISK, radius, radius, -half, xdiv, xdiv, bottom),
        )
        for key_and_builder in parts:
            self.add_child(self._new_part(self._part_geometry(*key_and_builder)))
        self._finish(appearance)

