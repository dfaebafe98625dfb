"""Quadrics: the surfaces Java3D's Cone and Cylinder are made of (``Quadrics.java``).

Four builders, each returning a filled :class:`GeomBuffer`, written after
Java3D 1.5.2's package-private ``Quadrics`` class (the one with the
``texCoordYUp`` arguments): the same vertex order, the same angles (every
circle starts at -90 degrees so the seam sits at the back, -z), the same
double-precision arithmetic.  The axis of every surface is +y.
"""

from __future__ import annotations

import math

from ._geom_buffer import GeomBuffer

__all__ = ["disk", "cylinder", "cone_body", "cone_top"]

_HALF_PI = math.pi / 2.0


def disk(r: float, xdiv: int, y: float, outside: bool, tex_y_up: bool) -> GeomBuffer:
    """A disk of radius ``r`` in the plane at height ``y``: one triangle fan of ``xdiv + 2`` vertices.

    ``outside`` puts the normal at +y (counter-clockwise seen from above),
    otherwise at -y.  Texture coordinates map the unit circle centred on (0.5, 0.5).
    """
    sign = 1.0 if outside else -1.0
    dtheta = 2.0 * math.pi / xdiv
    gbuf = GeomBuffer()
    gbuf.begin(GeomBuffer.TRIANGLE_FAN)
    gbuf.normal3d(0.0, 1.0 * sign, 0.0)
    gbuf.tex_coord2d(0.5, 0.5)
    gbuf.vertex3d(0.0, y, 0.0)
    if not outside:
        for i in range(xdiv + 1):
            theta = i * dtheta
            sin_t = math.sin(theta - _HALF_PI)
            cos_t = math.cos(theta - _HALF_PI)
            gbuf.normal3d(0.0, 1.0 * sign, 0.0)
            if tex_y_up:
                gbuf.tex_coord2d(0.5 + cos_t * 0.5, 1.0 - (0.5 + sin_t * 0.5))
            else:
                gbuf.tex_coord2d(0.5 + cos_t * 0.5, 0.5 + sin_t * 0.5)
            gbuf.vertex3d(r * cos_t, y, r * sin_t)
    else:
        for i in range(xdiv, -1, -1):
            theta = i * dtheta
            sin_t = math.sin(theta - _HALF_PI)
            cos_t = math.cos(theta - _HALF_PI)
            gbuf.normal3d(0.0, 1.0 * sign, 0.0)
            if tex_y_up:
                gbuf.tex_coord2d(0.5 + cos_t * 0.5, 1.0 - (0.5 - sin_t * 0.5))
            else:
                gbuf.tex_coord2d(0.5 + cos_t * 0.5, 0.5 - sin_t * 0.5)
            gbuf.vertex3d(cos_t * r, y, sin_t * r)
    gbuf.end()
    return gbuf


def _tex(gbuf: GeomBuffer, s: float, t: float, tex_y_up: bool) -> None:
    gbuf.tex_coord2d(s, 1.0 - t if tex_y_up else t)


def _band(gbuf, xdiv, dtheta, sign, ny, r_low, r_high, py, qy, t, dv, du, outside, tex_y_up) -> None:
    """One ring of quads between heights ``py`` (radius ``r_low``) and ``qy`` (radius ``r_high``).

    Java's ``cylinder`` and ``coneBody`` share this loop body: pairs (upper,
    lower) around the circle, clockwise from the back when ``outside``
    (which makes the strip's triangles face outwards), counter-clockwise otherwise.
    ``ny`` is the y component given to every normal (Java's ``ynormal * sign``, or 0.0).
    """
    s = 0.0
    if outside:
        first, second = xdiv, xdiv - 1
        rest = range(xdiv - 2, -1, -1)
    else:
        first, second = 0, 1
        rest = range(2, xdiv + 1)
    for k, j in enumerate((first, second)):
        px = math.cos(j * dtheta - _HALF_PI)
        pz = math.sin(j * dtheta - _HALF_PI)
        sk = s + du * k
        gbuf.normal3d(px * sign, ny, pz * sign)
        _tex(gbuf, sk, t + dv, tex_y_up)
        gbuf.vertex3d(px * r_high, qy, pz * r_high)
        gbuf.normal3d(px * sign, ny, pz * sign)
        _tex(gbuf, sk, t, tex_y_up)
        gbuf.vertex3d(px * r_low, py, pz * r_low)
    s += du * 2.0
    for j in rest:
        px = math.cos(j * dtheta - _HALF_PI)
        pz = math.sin(j * dtheta - _HALF_PI)
        gbuf.normal3d(px * sign, ny, pz * sign)
        _tex(gbuf, s, t + dv, tex_y_up)
        gbuf.vertex3d(px * r_high, qy, pz * r_high)
        gbuf.normal3d(px * sign, ny, pz * sign)
        _tex(gbuf, s, t, tex_y_up)
        gbuf.vertex3d(px * r_low, py, pz * r_low)
        s += du


def cylinder(height: float, radius: float, xdiv: int, ydiv: int, outside: bool, tex_y_up: bool) -> GeomBuffer:
    """The side of a cylinder, y in [-height/2, height/2]: ONE strip of ``2 * ydiv * (xdiv + 1)`` vertices.

    As in Java all ``ydiv`` rings go into a single quad strip (begin before the
    ring loop, end after it), so consecutive rings are joined by two triangles.
    """
    sign = 1.0 if outside else -1.0
    dtheta = 2.0 * math.pi / xdiv
    dy = height / ydiv
    du = 1.0 / xdiv
    dv = 1.0 / ydiv
    gbuf = GeomBuffer()
    t = 0.0
    py = -height / 2.0
    gbuf.begin(GeomBuffer.QUAD_STRIP)
    for _ in range(ydiv):
        qy = py + dy
        _band(gbuf, xdiv, dtheta, sign, 0.0, radius, radius, py, qy, t, dv, du, outside, tex_y_up)
        t += dv
        py += dy
    gbuf.end()
    return gbuf


def cone_body(
    bottom: float, top: float, bottom_r: float, top_r: float, xdiv: int, ydiv: int, dv: float,
    outside: bool, tex_y_up: bool,
) -> GeomBuffer:
    """The lower rings of a cone (below its tip fan): one quad strip, as :func:`cylinder`."""
    sign = 1.0 if outside else -1.0
    dtheta = 2.0 * math.pi / xdiv
    dr = (top_r - bottom_r) / ydiv
    height = top - bottom
    dy = height / ydiv
    ynormal = (bottom_r - top_r) / height
    du = 1.0 / xdiv
    gbuf = GeomBuffer()
    t = 0.0
    py = bottom
    r = bottom_r
    gbuf.begin(GeomBuffer.QUAD_STRIP)
    for _ in range(ydiv):
        qy = py + dy
        _band(gbuf, xdiv, dtheta, sign, ynormal * sign, r, r + dr, py, qy, t, dv, du, outside, tex_y_up)
        t += dv
        py += dy
        r += dr
    gbuf.end()
    return gbuf


def cone_top(
    bottom: float, radius: float, height: float, xdiv: int, t: float, outside: bool, tex_y_up: bool
) -> GeomBuffer:
    """The tip of a cone: a triangle fan from the apex at ``bottom + height`` to a ring of ``radius``."""
    sign = 1.0 if outside else -1.0
    dtheta = 2.0 * math.pi / xdiv
    ynormal = radius / height
    du = 1.0 / xdiv
    top = bottom + height
    gbuf = GeomBuffer()
    gbuf.begin(GeomBuffer.TRIANGLE_FAN)
    gbuf.normal3d(0.0, ynormal * sign, 0.0)
    gbuf.tex_coord2d(0.5, 0.0 if tex_y_up else 1.0)
    gbuf.vertex3d(0.0, top, 0.0)
    s = 0.0
    order = range(xdiv, -1, -1) if outside else range(xdiv + 1)
    for i in order:
        px = math.cos(i * dtheta - _HALF_PI)
        pz = math.sin(i * dtheta - _HALF_PI)
        gbuf.normal3d(px * sign, ynormal * sign, pz * sign)
        _tex(gbuf, s, t, tex_y_up)
        gbuf.vertex3d(px * radius, bottom, pz * radius)
        s += du
    gbuf.end()
    return gbuf
