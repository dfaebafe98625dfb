"""Triangulator: POLYGON_ARRAY (polygons with holes) -> TRIANGLE_ARRAY.

Java3D's ``com.sun.j3d.utils.geometry.Triangulator`` runs FIST (Held's
"Fast Industrial Strength Triangulation").  This module gives the same
*result* with a different algorithm, ear clipping with hole bridging:

1. Each polygon (``contourCounts[i]`` consecutive strips; the first contour
   the boundary, the others holes) drops consecutive repeated vertices.
2. The contour with the largest area (Newell's area vector) is the outer one,
   as in Java (``Orientation.adjustOrientation``); its area vector gives the
   plane normal ``n``.  All contours are projected onto the plane
   perpendicular to ``n`` with a 2D frame whose orientation is ``n``, so the
   outer contour is counter-clockwise there; holes are made clockwise.
3. Holes are joined to the boundary by bridges (the leftmost hole vertex to a
   visible boundary vertex, holes taken from left to right), giving one
   weakly simple ring.
4. Ears are clipped from that ring (the ear clipper is :mod:`scenegraph.components._earcut`, shared
   with Font3D as Java3D's core and utility triangulators share FIST).  When no ear is left (self-touching or
   slightly non-simple input), the same fall-backs as Mapbox's ``earcut``
   (ISC licence) are tried: remove collinear / repeated points, cure local
   self-intersections, then split the ring along a valid diagonal.

Output, as in Java
    * triangles of one polygon follow the polygons' order; each triangle's
      vertices are positions in the index lists, so colours, normals and
      texture coordinates stay attached (Java's ``getCommonIndex``);
    * every triangle is counter-clockwise about ``n``, i.e. it keeps the
      winding of the outer contour as given (clockwise input stays clockwise,
      as Java's ``ccwLoop`` does); holes stay open whatever their winding;
    * a one-contour triangle is passed through unchanged;
    * non-planar polygons are triangulated in their projection and the
      triangles use the original 3D vertices.

Departures from Java3D
    * The diagonals chosen (hence the triangle list and its order) differ from
      FIST's: the covered region and the orientation are the same.
    * Exactly collinear vertices may be skipped (they add no area; FIST
      keeps some of them as triangle corners).
    * Polygons with no area (all vertices collinear or repeated), and holes of
      fewer than 3 vertices, give no triangles.
    * ``earOrder`` (``Triangulator(int)``) is accepted and stored; it does
      not change the ear order here.
"""

from __future__ import annotations

import math

import numpy as np

from ..._naming import JavaNames, java_property
from ...components._earcut import _earcut
from ...exceptions import IllegalArgumentException
from ._geometry_info_input import POLYGON_ARRAY
from ._geometry_info_store import GeometryInfoStore

__all__ = ["Triangulator"]

EARS_SEQUENCE, EARS_RANDOM, EARS_SORTED = 0, 1, 2


class Triangulator(JavaNames):
    """Java3D ``Triangulator``: ``Triangulator()`` / ``Triangulator(earOrder)``, then ``triangulate(gi)``.

    ``triangulate`` converts a GeometryInfo of primitive POLYGON_ARRAY into an
    indexed TRIANGLE_ARRAY in place (``IllegalArgumentException`` for any other
    primitive, with Java's message).  See the module docstring for the algorithm.
    """

    EARS_SEQUENCE, EARS_RANDOM, EARS_SORTED = EARS_SEQUENCE, EARS_RANDOM, EARS_SORTED

    def __init__(self, ear_order: int = EARS_SEQUENCE):
        if isinstance(ear_order, bool) or not isinstance(ear_order, (int, np.integer)):
            raise TypeError(f"Triangulator(earOrder): earOrder must be an int, got {ear_order!r}")
        # Java maps unknown values to EARS_SEQUENCE.
        self._ear_order = int(ear_order) if ear_order in (EARS_SEQUENCE, EARS_RANDOM, EARS_SORTED) else 0

    def get_ear_order(self) -> int:
        """The ear order given to the constructor (informational only here)."""
        return self._ear_order

    ear_order = java_property("get_ear_order")

    def triangulate(self, gi) -> None:
        """Turn the POLYGON_ARRAY GeometryInfo ``gi`` into an indexed TRIANGLE_ARRAY."""
        if not isinstance(gi, GeometryInfoStore):
            raise TypeError(f"Triangulator.triangulate needs a GeometryInfo, got {type(gi).__name__}")
        if gi.get_primitive() != POLYGON_ARRAY:
            raise IllegalArgumentException("GeometryInfo must have primitive type POLYGON_ARRAY.")
        gi.indexify()
        coords = np.asarray(gi._coords, dtype=np.float64)
        cidx = gi._coord_idx
        strips = [int(s) for s in gi._strips]
        contours = gi._contours
        faces = [1] * len(strips) if contours is None else [int(c) for c in contours]

        positions: list[int] = []
        s = 0
        offsets = np.concatenate([[0], np.cumsum(strips)]).astype(np.int64)
        for nloops in faces:
            loops = [np.arange(offsets[k], offsets[k + 1], dtype=np.int64) for k in range(s, s + nloops)]
            s += nloops
            for tri in _triangulate_polygon(coords, cidx, loops):
                positions.extend(tri)
        gi._apply_triangles(np.asarray(positions, dtype=np.int64))


# -- the polygon --------------------------------------------------------------------------------
def _triangulate_polygon(coords: np.ndarray, cidx: np.ndarray, loops: list) -> list:
    """Triangles (as index-list positions) covering one polygon given as position loops."""
    cleaned = [_drop_repeats(coords, cidx, loop) for loop in loops]
    if len(cleaned) == 1 and len(cleaned[0]) == 3:
        return [tuple(int(p) for p in cleaned[0])]  # Java's Simple.simpleFace: as given
    cleaned = [lp for lp in cleaned if len(lp) >= 3]
    if not cleaned:
        return []
    pts = [coords[cidx[lp]] for lp in cleaned]
    center = np.concatenate(pts).mean(axis=0)
    areas = [_newell(p - center) for p in pts]
    sizes = [float(np.linalg.norm(a)) for a in areas]
    outer = int(np.argmax(sizes))
    span = float(np.ptp(np.concatenate(pts), axis=0).max()) if len(pts) else 0.0
    if sizes[outer] <= 1e-12 * span * span or not math.isfinite(sizes[outer]):
        return []  # no area: all vertices collinear
    normal = areas[outer] / sizes[outer]
    u, v = _frame(normal)

    rings = []
    for k, (loop, p) in enumerate(zip(cleaned, pts)):
        q = p - center
        xy = np.stack([q @ u, q @ v], axis=1)
        rings.append((loop, xy, k == outer))
    outer_loop, outer_xy, _ = rings[outer]
    holes = [(lp, xy) for lp, xy, is_outer in rings if not is_outer]
    return _earcut(outer_xy, outer_loop, holes)


def _drop_repeats(coords, cidx, loop):
    """Remove consecutive vertices with the same coordinate index or position (cyclically)."""
    if len(loop) < 2:
        return loop
    p = coords[cidx[loop]]
    same = (cidx[loop] == np.roll(cidx[loop], -1)) | np.all(p == np.roll(p, -1, axis=0), axis=1)
    if same.all():
        return loop[:1]
    return loop[~same]


def _newell(p: np.ndarray) -> np.ndarray:
    """Area vector (twice the area times the unit normal, right-hand rule) of a closed loop."""
    return np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)


def _frame(n: np.ndarray):
    """Unit vectors u, v in the plane perpendicular to unit ``n`` with u x v = n."""
    if abs(n[0]) > 0.1 or abs(n[1]) > 0.1:
        u = np.array([-n[1], n[0], 0.0])
    else:
        u = np.array([n[2], 0.0, -n[0]])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    v /= np.linalg.norm(v)
    return u, v
