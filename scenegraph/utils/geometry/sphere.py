"""Sphere: Java3D's ``com.sun.j3d.utils.geometry.Sphere``."""

from __future__ import annotations

import math

from ._geom_buffer import GeomBuffer
from .primitive import (
    SPHERE, Primitive, bind_args, check_appearance, check_int, check_size, check_triangles,
)  # fmt: skip

__all__ = ["Sphere"]

_MID_REZ_DIV = 16

_OVERLOADS = (
    (),
    ("radius",),
    ("radius", "appearance"),
    ("radius", "primflags", "appearance"),
    ("radius", "primflags", "divisions"),
    ("radius", "primflags", "divisions", "appearance"),
)
_DEFAULTS = {
    "radius": 1.0, "primflags": Primitive.GENERATE_NORMALS, "divisions": _MID_REZ_DIV, "appearance": None,
}  # fmt: skip


def rounded_divisions(divisions: int) -> int:
    """The divisions Java3D builds with: < 4 gives 4, otherwise rounded up to a multiple of 4."""
    if divisions < 4:
        return 4
    return divisions + (-divisions) % 4


def sphere_triangles(divisions: int) -> int:
    """Triangles of a Sphere with ``divisions``: ``8 * (n / 4) ** 2``, n the rounded divisions."""
    return 8 * (rounded_divisions(divisions) // 4) ** 2


class Sphere(Primitive):
    """Java3D ``Sphere``: a sphere centred at the origin, one Shape3D (``BODY``).

    Constructors (Java's overloads; keywords of the same names work too)::

        Sphere()                                   # radius 1, GENERATE_NORMALS, 16 divisions
        Sphere(radius)
        Sphere(radius, appearance)
        Sphere(radius, primflags, appearance)
        Sphere(radius, primflags, divisions)
        Sphere(radius, primflags, divisions, appearance)

    Parameters
    ----------
    radius : float
        Radius (``>= 0``), rounded to float32.
    primflags : int
        OR of the :class:`Primitive` flags.  Default ``GENERATE_NORMALS``.
    divisions : int
        Default 16 (Java's ``MID_REZ_DIV``; its javadoc says 15).  Java builds
        with ``n`` = 4 when divisions < 4, else divisions rounded up to a
        multiple of 4; the sphere then has ``8 * (n/4)**2`` triangles
        (16 -> 128; 50 -> 52 -> 1352).  Any int is accepted, as in Java, up
        to :attr:`Primitive.MAX_TRIANGLES` triangles (divisions 2000).
    appearance : Appearance or None
        None gives the default lit grey appearance.

    Notes
    -----
    The geometry is one :class:`TriangleStripArray` of ``8 * nstep`` strips
    (``nstep = n / 4``): for each of the four quadrants around +y, the upper
    then the lower octant, rows of ``3, 5, ..., 2 * nstep + 1`` vertices from
    the pole towards the equator.  Texture s is ``0.75 - longitude / 2 pi``
    (longitude from +x towards +z), so s = 0 at the back (-z) and s spans
    [-0.25, 0.75]; t is 1 at the north pole (0 with ``GENERATE_NORMALS_INWARD``,
    and the other way round with ``GENERATE_TEXTURE_COORDS_Y_UP``).  :meth:`get_divisions` returns the
    divisions as given (``Sphere(1, flags, 50).getDivisions()`` is 50), and the
    geometry cache is keyed on that value too.

    Differences from Java3D: a negative or non-finite radius raises
    IllegalArgumentException (Java builds an inside-out sphere), and so do
    divisions giving more than :attr:`Primitive.MAX_TRIANGLES` triangles
    (2,000,000: divisions above 2000), before anything is built; Java builds
    them (``Sphere(1, flags, 10**6)`` would never return).  A non-int
    divisions (``16.5``) raises TypeError naming divisions.

    Examples
    --------
    >>> Sphere(0.4, Primitive.GENERATE_NORMALS, None).getNumTriangles()
    128
    >>> Sphere(0.4, Primitive.GENERATE_TEXTURE_COORDS, 50).getNumTriangles()
    1352
    """

    BODY = 0
    _NUM_PARTS = 1
    _PART_NAMES = ("BODY",)

    def __init__(self, *args, **kwargs) -> None:
        p = bind_args("Sphere", args, kwargs, _OVERLOADS, _DEFAULTS)
        radius = check_size("Sphere", "radius", p["radius"])
        flags = check_int("Sphere", "primflags", p["primflags"])
        divisions = check_int("Sphere", "divisions", p["divisions"])
        check_triangles("Sphere", f"divisions {divisions}", sphere_triangles(divisions))
        appearance = check_appearance("Sphere", p["appearance"])
        super().__init__()
        self._radius = radius
        self._divisions = divisions
        self._flags = flags
        geometry = self._part_geometry(SPHERE, radius, 0.0, 0.0, divisions, 0, self._build, accumulate=False)
        self.add_child(self._new_part(geometry))
        self._finish(appearance)

    def _build(self) -> GeomBuffer:
        sign = -1 if self._flags & Primitive.GENERATE_NORMALS_INWARD else 1
        nstep = rounded_divisions(self._divisions) // 4
        gbuf = GeomBuffer()
        for i in range(4):
            start, end = i * math.pi / 2, (i + 1) * math.pi / 2
            self._build_quadrant(gbuf, start, end, sign, nstep, True)
            self._build_quadrant(gbuf, start, end, sign, nstep, False)
        if self._flags & Primitive.GENERATE_TEXTURE_COORDS_Y_UP:
            gbuf.flip_tex_coords_t()
        return gbuf

    def _build_quadrant(self, gbuf, start_delta, end_delta, sign, nstep, upper) -> None:
        """Java's ``buildQuadrant``: one octant, as ``nstep`` triangle strips from the pole down."""
        radius = self._radius
        if upper:
            dt = math.pi / (2 * nstep)
            theta = dt
            starth = 1
            left_to_right = sign > 0
        else:
            dt = -math.pi / (2 * nstep)
            theta = math.pi + dt
            starth = -1
            left_to_right = sign < 0

        def ring_vertex(delta, h, r, t):
            vx, vz = r * math.cos(delta), r * math.sin(delta)
            gbuf.normal3d(vx * sign, h * sign, vz * sign)
            gbuf.tex_coord2d(0.75 - delta / (2 * math.pi), t)
            gbuf.vertex3d(vx * radius, h * radius, vz * radius)

        def link_vertex(i, theta):
            if i > 1:  # the matching vertex of the previous row
                index = gbuf.curr_vert_cnt - (i << 1)
                gbuf.normal3d(*gbuf.normal(index))
                gbuf.tex_coord2d(*gbuf.tex_coord(index))
                gbuf.vertex3d(*gbuf.point(index))
            else:  # the pole
                gbuf.normal3d(0, sign * starth, 0)
                s = 0.75 - (start_delta + end_delta) / (4 * math.pi)
                if sign > 0:
                    gbuf.tex_coord2d(s, 1.0 - (theta - dt) / math.pi)
                else:
                    gbuf.tex_coord2d(s, (theta - dt) / math.pi)
                gbuf.vertex3d(0, starth * radius, 0)

        for i in range(1, nstep + 1):
            h = math.cos(theta)
            r = math.sin(theta)
            t = 1 - theta / math.pi if sign > 0 else theta / math.pi
            ds = (end_delta - start_delta) / i
            gbuf.begin(GeomBuffer.TRIANGLE_STRIP)
            if left_to_right:
                delta = start_delta
                for _ in range(i):
                    ring_vertex(delta, h, r, t)
                    link_vertex(i, theta)
                    delta += ds
                ring_vertex(end_delta, h, r, t)
            else:
                delta = end_delta
                for _ in range(i):
                    ring_vertex(delta, h, r, t)
                    link_vertex(i, theta)
                    delta -= ds
                ring_vertex(start_delta, h, r, t)
            gbuf.end()
            theta = theta + dt if i < nstep else math.pi / 2

    def get_shape(self, part_id: int = BODY):
        """The Shape3D (Java ``getShape()`` / ``getShape(partId)``); None unless ``part_id`` is BODY."""
        return super().get_shape(part_id)

    def get_radius(self) -> float:
        """The radius, as Java's float (Java ``getRadius``, Java3D 1.2.1)."""
        return self._radius

    def get_divisions(self) -> int:
        """The divisions as given to the constructor, before rounding (Java ``getDivisions``)."""
        return self._divisions

    radius = property(lambda self: self.get_radius(), doc="Read-only: get_radius().")
    divisions = property(lambda self: self.get_divisions(), doc="Read-only: get_divisions().")
