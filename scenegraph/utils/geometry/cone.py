"""Cone: Java3D's ``com.sun.j3d.utils.geometry.Cone``."""

from __future__ import annotations

import numpy as np

from . import _quadrics
from .primitive import (
    RoundPrimitive,
    BOTTOM_DISK, CONE, CONE_DIVISIONS, Primitive, bind_args, check_appearance, check_int, check_size,
    check_triangles,
)  # fmt: skip

__all__ = ["Cone"]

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


def cone_triangles(xdiv: int, ydiv: int) -> int:
    """Triangles of a Cone: the tip fan, the strip of the lower rings (ydiv > 1) and the cap."""
    rings = 2 * (ydiv - 1) * (xdiv + 1) - 2 if ydiv > 1 else 0
    return 2 * xdiv + rings


def _fdiv(a: float, n: int) -> float:
    """Java's ``float / int`` (in float), widened to double."""
    return float(np.float32(a) / np.float32(n))


class Cone(RoundPrimitive):
    """Java3D ``Cone``: a capped cone along +y, centred on its bounding box.

    Constructors (Java's overloads; keywords of the same names work too)::

        Cone()                         # radius 1, height 2, GENERATE_NORMALS, 15 x 1 divisions
        Cone(radius, height)
        Cone(radius, height, appearance)
        Cone(radius, height, primflags, appearance)
        Cone(radius, height, primflags, xdivision, ydivision, appearance)

    Parameters
    ----------
    radius : float
        Radius of the base (``>= 0``), rounded to float32.
    height : float
        Height (``> 0``): the base disk is at y = -height/2, the apex at +height/2.
    primflags : int
        OR of the :class:`Primitive` flags.  Default ``GENERATE_NORMALS``.
    xdivision : int
        Divisions around the axis (``>= 1``).  Default 15.
    ydivision : int
        Divisions along the height (``>= 1``).  Default 1.
    appearance : Appearance or None
        Shared by both parts; None gives the default lit grey appearance.

    Notes
    -----
    Parts: ``BODY`` (0) and ``CAP`` (1, the base).  The body is a
    :class:`TriangleFanArray` from the apex over the top ring (``xdivision + 2``
    vertices) and, when ``ydivision > 1``, a second geometry in the same
    Shape3D: one :class:`TriangleStripArray` for the lower rings.  The cap is a
    fan of ``xdivision + 2`` vertices facing -y.  The apex vertex's normal is
    (0, 1, 0) (Java normalises ``(0, r/h, 0)``).  The cap's geometry is cached
    under the same key as a Cylinder's BOTTOM and is shared with it.

    Differences from Java3D: a negative radius, a height <= 0 (Java divides by
    it and produces NaN normals), divisions < 1 (Java fails with an
    ArrayIndexOutOfBoundsException or builds infinite coordinates) and
    divisions giving more than :attr:`Primitive.MAX_TRIANGLES` triangles
    (``2 * xdivision + 2 * (ydivision - 1) * (xdivision + 1) - 2``) raise
    IllegalArgumentException, before anything is built.

    Examples
    --------
    >>> cone = Cone(0.3, 0.6, Primitive.GENERATE_NORMALS, None)
    >>> cone.getNumTriangles(), cone.getNumVertices()
    (30, 34)
    """

    BODY = 0
    CAP = 1
    _NUM_PARTS = 2
    _PART_NAMES = ("BODY", "CAP")

    def __init__(self, *args, **kwargs) -> None:
        p = bind_args("Cone", args, kwargs, _OVERLOADS, _DEFAULTS)
        radius = check_size("Cone", "radius", p["radius"])
        height = check_size("Cone", "height", p["height"], positive=True)
        flags = check_int("Cone", "primflags", p["primflags"])
        xdiv = check_int("Cone", "xdivision", p["xdivision"], minimum=1)
        ydiv = check_int("Cone", "ydivision", p["ydivision"], minimum=1)
        check_triangles("Cone", f"xdivision {xdiv} x ydivision {ydiv}", cone_triangles(xdiv, ydiv))
        appearance = check_appearance("Cone", p["appearance"])
        super().__init__()
        self._radius, self._height = radius, height
        self._xdivisions, self._ydivisions = xdiv, ydiv
        self._flags = flags
        outside = not flags & Primitive.GENERATE_NORMALS_INWARD
        y_up = bool(flags & Primitive.GENERATE_TEXTURE_COORDS_Y_UP)

        # The tip: a fan over the top ring (the whole body when ydivision == 1).
        def top():
            return _quadrics.cone_top(
                height / 2.0 - _fdiv(height, ydiv), _fdiv(radius, ydiv), _fdiv(height, ydiv), xdiv,
                1.0 - 1.0 / ydiv, outside, y_up,
            )

        body = self._new_part(self._part_geometry(CONE, radius, 0.0, height, xdiv, ydiv, top))
        if ydiv > 1:

            def rings():
                return _quadrics.cone_body(
                    -(height / 2.0), height / 2.0 - _fdiv(height, ydiv), radius, _fdiv(radius, ydiv),
                    xdiv, ydiv - 1, 1.0 / ydiv, outside, y_up,
                )

            body.add_geometry(self._part_geometry(CONE_DIVISIONS, radius, 0.0, height, xdiv, ydiv, rings))
        self.add_child(body)

        def cap():
            return _quadrics.disk(radius, xdiv, -height / 2.0, not outside, y_up)

        half = float(np.float32(-height) / np.float32(2.0))
        cap_geometry = self._part_geometry(BOTTOM_DISK, radius, radius, half, xdiv, xdiv, cap)
        self.add_child(self._new_part(cap_geometry))
        self._finish(appearance)

