"""The triangles of one extruded glyph, as Java3D's ``Font3D.triangulateGlyphs`` lays them out.

Input: the glyph's islands (:func:`._glyph_outline.islands`: outer contour and holes, (n, 2) float32, in
points, y up) and the FontExtrusion (None, or its ``length`` and ``points``).  Output: a non-indexed
triangle list, ``(coords, normals)``, each (3k, 3) float32, in Java's order:

1. **Faces**, island by island: each island is triangulated (ear clipping with holes,
   :mod:`._earcut`; Java runs its core Triangulator), every triangle counter-clockwise seen from +z.
   Without an extrusion that is all: one face at z = 0, normal (0, 0, 1).  With one, Java writes the
   face at **z = 0 facing -z** (normal (0, 0, -1), winding reversed) and the face at **z = length
   facing +z** (normal (0, 0, 1)), island by island.
2. **Sides**, contour by contour, each edge p1 -> p2 of the contour (starting with the edge from its last
   vertex to its first) as two triangles.  The side normal of an edge is perpendicular to it in the xy
   plane, pointing out of the glyph: Java picks the orientation once per glyph from the direction the
   outline runs at its topmost vertex (``flip_side_orient``), which for a font whose holes wind against
   their outer contour makes every side face outward; here the same rule is read from the winding of
   the contour holding the topmost vertex.
   *Straight extrusion* (no shape): one quad per edge from z = 0 to z = length; the vertex normals are
   smoothed with the neighbouring edge's normal when the two meet at less than 44 degrees (Java's
   crease threshold, with its weights), else the edge's own normal.
   *Shaped extrusion*: per edge, one quad per step of the shape's points (x = depth, y = offset along the
   vertex normal, the average of the two edges' normals), each triangle with its facet normal.
"""

from __future__ import annotations

import math

import numpy as np

from ._earcut import _earcut

__all__ = ["glyph_mesh"]

_CREASE = math.cos(math.radians(44.0))


def _normal(p1, p2, p3):
    """``Font3D.getNormal``: the unit normal -((p2 - p1) x (p2 - p3)); None for a degenerate triangle."""
    n = -np.cross(np.subtract(p2, p1), np.subtract(p2, p3))
    length = float(np.linalg.norm(n))
    return None if length == 0.0 else n / length


def _unit(v):
    length = float(np.linalg.norm(v))
    return v / length if length > 0 else v


def _faces(parts: list, depth: float | None, coords: list, normals: list) -> None:
    for outer, holes in parts:
        rings = [outer, *holes]
        points = np.concatenate(rings).astype(np.float64)
        starts = np.cumsum([0] + [len(r) for r in rings])
        hole_list = [(np.arange(starts[k], starts[k + 1]), points[starts[k]:starts[k + 1]])
                     for k in range(1, len(rings))]  # fmt: skip
        tris = _earcut(points[: starts[1]], np.arange(starts[1]), hole_list)
        if not tris:
            continue
        t = np.asarray(tris, np.int64)
        xyz = np.column_stack([points, np.zeros(len(points))])
        if depth is None:
            coords.append(xyz[t].reshape(-1, 3))
            normals.append(np.tile([0.0, 0.0, 1.0], (3 * len(t), 1)))
            continue
        back = xyz[t[:, [0, 2, 1]]].reshape(-1, 3)
        front = xyz[t].reshape(-1, 3) + [0.0, 0.0, depth]
        coords += [back, front]
        normals += [np.tile([0.0, 0.0, -1.0], (len(back), 1)), np.tile([0.0, 0.0, 1.0], (len(front), 1))]


def _flip_side(parts: list) -> bool:
    """Java's ``flip_side_orient``: True when the contour holding the topmost vertex runs clockwise."""
    best, clockwise = -math.inf, True
    for outer, holes in parts:
        for ring in (outer, *holes):
            top = float(ring[:, 1].max())
            if top > best:
                x, y = ring[:, 0].astype(np.float64), ring[:, 1].astype(np.float64)
                best, clockwise = top, float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)) < 0
    return clockwise


def _emit(flip: bool, a, b, c, na, nb, nc, out_c: list, out_n: list) -> None:
    """Triangle (a, b, c) as Java writes a side triangle: (a, b, c) when ``flip``, else (b, a, c)."""
    if flip:
        out_c += [a, b, c]
        out_n += [na, nb, nc]
    else:
        out_c += [b, a, c]
        out_n += [nb, na, nc]


class _Sides:
    """The side normal of an edge, with Java's fall-back to the last good normal."""

    def __init__(self, flip: bool) -> None:
        self.flip, self.good = flip, np.array([0.0, 0.0, 1.0])

    def normal(self, p1, p2, p3):
        n = _normal(p1, p2, p3)
        if n is None:
            return self.good
        self.good = n if self.flip else -n
        return self.good


def _straight_sides(parts: list, depth: float, flip: bool, out_c: list, out_n: list) -> None:
    sides = _Sides(flip)
    dz = np.array([0.0, 0.0, depth])
    for outer, holes in parts:
        for ring in (outer, *holes):
            v = np.column_stack([ring.astype(np.float64), np.zeros(len(ring))])
            m = len(v)
            p1 = v[-1]
            q1 = p1 + dz
            prev = None
            for k in range(m):
                p2 = v[k]
                q2 = p2 + dz
                n1 = sides.normal(p1, q1, p2)
                n2 = sides.normal(p2, q1, q2)
                if prev is not None and float(n1 @ prev[1]) > _CREASE:
                    p1n, q1n = _unit(prev[0] + prev[1] + n1), _unit(prev[1] + n1 + n2)
                else:
                    p1n, q1n = n1, _unit(n1 + n2)
                if k + 1 < m:
                    p3 = v[k + 1]
                    q3 = p3 + dz
                    n3 = sides.normal(p2, q2, p3)
                    n4 = sides.normal(p3, q2, q3)
                    if float(n2 @ n3) > _CREASE:
                        p2n, q2n = _unit(n1 + n2 + n3), _unit(n2 + n3 + n4)
                    else:
                        p2n, q2n = _unit(n1 + n2), n2
                else:
                    p2n, q2n = _unit(n1 + n2), n2
                _emit(flip, p1, q1, p2, p1n, q1n, p2n, out_c, out_n)
                _emit(flip, p2, q1, q2, p2n, q1n, q2n, out_c, out_n)
                prev = (n1, n2)
                p1, q1 = p2, q2


def _shaped_sides(parts: list, depth: float, shape: np.ndarray, flip: bool, out_c: list, out_n: list) -> None:
    sides = _Sides(flip)
    dz = np.array([0.0, 0.0, depth])
    for outer, holes in parts:
        for ring in (outer, *holes):
            v = np.column_stack([ring.astype(np.float64), np.zeros(len(ring))])
            m = len(v)
            p1 = v[-1]
            nn1 = sides.normal(v[-2], p1 + dz, p1)
            for k in range(m):
                p2 = v[k]
                nn2 = sides.normal(p1, p1 + dz, p2)
                p3 = v[(k + 1) % m]
                nn3 = sides.normal(p3, p2, p2 + dz)
                nna, nnb = _unit(nn1 + nn2), _unit(nn3 + nn2)
                a, b = p1, p2
                for z, offset in shape[1:]:
                    qa = np.array([p1[0] + nna[0] * offset, p1[1] + nna[1] * offset, z])
                    qb = np.array([p2[0] + nnb[0] * offset, p2[1] + nnb[1] * offset, z])
                    n = sides.normal(a, qa, b)
                    _emit(flip, a, qa, b, n, n, n, out_c, out_n)
                    n = sides.normal(b, qa, qb)
                    _emit(flip, b, qa, qb, n, n, n, out_c, out_n)
                    a, b = qa, qb
                p1, nn1 = p2, nn2


def glyph_mesh(parts: list, extrusion) -> tuple[np.ndarray, np.ndarray]:
    """``(coords, normals)``, each (3k, 3) float32, of a glyph's islands with ``extrusion``.

    ``extrusion`` is None (a flat glyph) or an object with ``length`` (float) and ``points`` (None for
    the straight extrusion, else the (m, 2) shape: depth, offset).
    """
    coords: list = []
    normals: list = []
    depth = None if extrusion is None else float(extrusion.length)
    _faces(parts, depth, coords, normals)
    if depth is not None and parts:
        flip = _flip_side(parts)
        side_c: list = []
        side_n: list = []
        if extrusion.points is None:
            _straight_sides(parts, depth, flip, side_c, side_n)
        else:
            _shaped_sides(parts, depth, np.asarray(extrusion.points, np.float64), flip, side_c, side_n)
        if side_c:
            coords.append(np.asarray(side_c, np.float64))
            normals.append(np.asarray(side_n, np.float64))
    if not coords:
        return np.zeros((0, 3), np.float32), np.zeros((0, 3), np.float32)
    return np.concatenate(coords).astype(np.float32), np.concatenate(normals).astype(np.float32)
