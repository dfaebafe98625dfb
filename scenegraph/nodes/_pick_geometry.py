"""Exact geometry picking: a pick shape against every primitive of a GeometryArray at once (numpy, float64).

What Java3D's ``com.sun.j3d.utils.picking.PickResult.intersect*`` methods compute one primitive at a
time, here vectorised over all primitives: coordinates are taken to the virtual world by the shape's
local-to-vworld matrix and tested there, so distances are virtual-world distances.

:func:`primitives` gives the primitives of a geometry (triangles, quads, segments or points) with the
vertex and coordinate index of each corner; :func:`intersect` returns one :class:`Hit` per primitive
met, in primitive order: its row, its distance from the shape's start, the intersection point and the
interpolation weights of its corners (barycentric coordinates for triangles).

Tests, by primitive and shape (Java's):

* rays and segments vs triangles and quads: the plane hit inside the polygon (Moller-Trumbore per
  triangle, tolerance ``EPS = 1e-13`` as Java's ``PickResult.EPS``); distance ``t * |direction|``;
* rays and segments vs lines and points: the primitive lies on the ray (squared gap <= EPS);
* cylinders and cones: the axis hits the polygon, else an edge (a point) lies within the radius at
  the distance of its closest axis point; distance = that axis point's distance from the origin;
* PickBounds: a vertex inside, an edge meeting the bounds, or the bounds crossing the polygon; the
  point is (0, 0, 0) and the distance 0, as in Java.

Differences from Java3D
-----------------------
* Only the valid vertices are tested (``initialVertexIndex``/``validVertexCount``, ``initialIndexIndex``/
  ``validIndexCount``); Java's utility walks all ``vertexCount`` (``indexCount``) entries.
* A ray in the plane of a polygon does not hit it (Java tests its edges); the cylinders and cones test
  the closing edge of each polygon too (Java skips it).
* A Text3D is picked as the triangles it is drawn with, all its glyphs at their places in the Text3D's
  coordinates (Java's ``Text3DRetained.intersect`` takes the pick shape into each glyph's own frame in
  turn: the same hits); its vertex indices number those triangles' corners in drawing order, not the
  corners of Java's per-glyph TriangleArrays.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from ..bounds._kernels import _box_planes
from ..bounds.box import BoundingBox
from ..bounds.sphere import BoundingSphere
from ..components.geometry_array import GeometryArray
from ..components.text3d import Text3D
from ..exceptions import IllegalArgumentException
from .pick_shapes import PickBounds, PickCylinder, PickPoint, PickRay, PickSegment, _Axis

__all__ = ["Hit", "primitives", "intersect", "pickable", "EPS"]

EPS = 1.0e-13


@dataclass
class Hit:
    """One primitive met: ``row`` into :func:`primitives`' table, distance, VW point, corner weights."""

    row: int
    distance: float
    point: np.ndarray
    weights: np.ndarray


#: geometry -> (revision, primitives(geometry)): repeated picks of an unchanged geometry reuse its tables.
_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def primitives(geometry) -> dict:
    """:func:`_primitives`, cached per geometry until its ``revision`` changes."""
    cached = _CACHE.get(geometry)
    if cached is not None and cached[0] == geometry._revision:
        return cached[1]
    data = _primitives(geometry)
    _CACHE[geometry] = (geometry._revision, data)
    return data


def pickable(geometry) -> bool:
    """Whether geometry picking tests ``geometry``: GeometryArrays and Text3D (not Raster or others)."""
    return isinstance(geometry, (GeometryArray, Text3D))


def _text_primitives(text: Text3D) -> dict:
    """A Text3D's drawn triangles, in :func:`_primitives`' form."""
    coords = np.asarray(text._triangles_mesh()[0], np.float64)
    order = np.arange(len(coords), dtype=np.int64)
    return {"kind": "triangle", "coords": coords, "corners": order.reshape(-1, 3), "vertex_index": order,
            "coord_index": order, "indexed": False}


def _primitives(geometry) -> dict:
    """The primitives of a GeometryArray, as its expanded (valid) vertices number them.

    Returns ``kind`` ("point", "line", "triangle", "quad"), ``coords`` ``(n, 3)`` float64 local
    coordinates, ``corners`` ``(m, k)`` int64 (k = 1, 2, 3, 4) rows into ``coords``, ``vertex_index``
    ``(n,)`` (Java's vertex index: the vertex for plain arrays, the index-array position for indexed
    ones) and ``coord_index`` ``(n,)`` (the coordinate index), and ``indexed``.  A Text3D gives its
    triangles (:func:`_text_primitives`).
    """
    if isinstance(geometry, Text3D):
        return _text_primitives(geometry)
    expanded = geometry._expanded()
    coords = expanded["coords"]
    n = 0 if coords is None else len(coords)
    indexed = hasattr(geometry, "_iii")
    if indexed:
        vertex_index = geometry._iii + np.arange(n, dtype=np.int64)
        rows = geometry._index_rows("coord", 0)
        coord_index = np.zeros(0, np.int64) if rows is None or n == 0 else np.asarray(rows, np.int64)[:n]
    else:
        vertex_index = _first_vertex(geometry) + np.arange(n, dtype=np.int64)
        coord_index = vertex_index
    kind = geometry._equivalence
    if n == 0:
        corners = np.zeros((0, {"point": 1, "line": 2}.get(kind, 3)), np.int64)
    elif kind == "point":
        corners = np.asarray(geometry._points(), np.int64).reshape(-1, 1)
    elif kind == "line":
        corners = np.asarray(geometry._segments(), np.int64).reshape(-1, 2)
    else:
        corners = np.asarray(geometry._triangles(), np.int64).reshape(-1, 3)
    if kind == "polygon":
        quads = 4 in (getattr(geometry, "_multiple", 0), getattr(geometry, "_index_multiple", 0))
        if quads:
            pairs = corners.reshape(-1, 2, 3)
            corners = np.concatenate([pairs[:, 0, :], pairs[:, 1, 2:3]], axis=1)
        kind = "quad" if quads else "triangle"
    coords = np.zeros((0, 3)) if coords is None else np.asarray(coords, np.float64)
    return {"kind": kind, "coords": coords, "corners": corners, "vertex_index": vertex_index,
            "coord_index": coord_index, "indexed": indexed}


def _first_vertex(geometry) -> int:
    byref = geometry._fmt & geometry.BY_REFERENCE and not geometry._fmt & geometry.INTERLEAVED
    return int(geometry._initial("coord", 0) if byref else geometry._iv)


def to_world(coords: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """``(n, 3)`` points through a ``(4, 4)`` matrix (column vectors)."""
    return coords @ matrix[:3, :3].T + matrix[:3, 3]


# -- the triangle split of polygons (quads as two triangles) ------------------------------------------------
def _triangles(kind, corners):
    """``(tri (t, 3) corner columns, owner (t,) primitive row, weight map (t, 3) corner positions)``;
    owner and weight map are None for triangles (triangle i is primitive i, corners in order)."""
    if kind == "triangle":
        return corners, None, None
    a, b, c, d = corners.T
    tri = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    rows = np.concatenate([np.arange(len(corners))] * 2)
    pos = np.concatenate([np.tile([0, 1, 2], (len(corners), 1)), np.tile([0, 2, 3], (len(corners), 1))])
    return tri, rows, pos


def _moller(p0, p1, p2, origin, direction, t_max):
    """Vectorised ray/segment vs triangles: (mask, t, u, v)."""
    e1, e2 = p1 - p0, p2 - p0
    pvec = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, pvec)
    ok = np.abs(det) > 0.0
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    tvec = origin - p0
    u = np.einsum("ij,ij->i", tvec, pvec) * inv
    qvec = np.cross(tvec, e1)
    v = (qvec @ direction) * inv
    t = np.einsum("ij,ij->i", e2, qvec) * inv
    mask = ok & (u >= -EPS) & (v >= -EPS) & (u + v <= 1.0 + EPS) & (t >= -EPS) & (t <= t_max + EPS)
    return mask, t, u, v


def _polygon_axis(kind, world, corners, origin, direction, t_max):
    """Per primitive: the nearest axis hit (t, weights (m, k), point) or t = inf."""
    tri, owner, pos = _triangles(kind, corners)
    mask, t, u, v = _moller(world[tri[:, 0]], world[tri[:, 1]], world[tri[:, 2]], origin, direction, t_max)
    m, k = corners.shape
    best_t = np.full(m, np.inf)
    weights = np.zeros((m, k))
    if owner is None:  # triangles: one triangle per primitive
        best_t[mask] = np.maximum(t[mask], 0.0)
        weights[mask] = np.stack([1.0 - u[mask] - v[mask], u[mask], v[mask]], axis=1)
        points = origin + np.where(mask, best_t, 0.0)[:, None] * direction
        return best_t, weights, points
    for i in np.nonzero(mask)[0]:  # hits only: few
        r = owner[i]
        if t[i] < best_t[r]:
            best_t[r] = max(t[i], 0.0)
            weights[r] = 0.0
            weights[r, pos[i]] = (1.0 - u[i] - v[i], u[i], v[i])
    points = origin + np.where(np.isfinite(best_t), best_t, 0.0)[:, None] * direction
    return best_t, weights, points


def _seg_axis_sq(a, b, origin, direction, t_max):
    """Vectorised squared distance between the axis and segments a-b: (sq, s on axis, u on segment)."""
    d1 = b - a
    aa = float(direction @ direction)
    bb = d1 @ direction
    cc = np.einsum("ij,ij->i", d1, d1)
    r = origin - a
    dd = r @ direction
    ee = np.einsum("ij,ij->i", d1, r)
    s_hi = t_max if np.isfinite(t_max) else np.inf

    def dist(s, u):
        p = origin + s[:, None] * direction - a - u[:, None] * d1
        return np.einsum("ij,ij->i", p, p)

    det = aa * cc - bb * bb
    good = det > 1e-300
    s_free = np.where(good, (bb * ee - cc * dd) / np.where(good, det, 1.0), 0.0)
    u_free = np.where(good, (aa * ee - bb * dd) / np.where(good, det, 1.0), 0.0)
    inside = good & (s_free >= 0) & (s_free <= s_hi) & (u_free >= 0) & (u_free <= 1)
    cands = []
    for uc in (0.0, 1.0):
        u = np.full(len(a), uc)
        s = np.clip((bb * uc - dd) / aa, 0.0, s_hi) if aa > 0 else np.zeros(len(a))
        cands.append((dist(s, u), s, u))
    for sc in ((0.0, t_max) if np.isfinite(t_max) else (0.0,)):
        s = np.full(len(a), sc)
        u = np.clip(np.where(cc > 0, (bb * sc + ee) / np.where(cc > 0, cc, 1.0), 0.0), 0.0, 1.0)
        cands.append((dist(s, u), s, u))
    sq = np.stack([c[0] for c in cands])
    pick = np.argmin(sq, axis=0)
    idx = np.arange(len(a))
    best_sq, best_s, best_u = (np.stack([c[j] for c in cands])[pick, idx] for j in range(3))
    if inside.any():
        best_sq = np.where(inside, dist(s_free, u_free), best_sq)
        best_s = np.where(inside, s_free, best_s)
        best_u = np.where(inside, u_free, best_u)
    return best_sq, best_s, best_u


def _edges(kind, corners):
    """(start corner column, end corner column) pairs of each primitive's edges."""
    k = corners.shape[1]
    if kind == "line":
        return [(0, 1)]
    return [(j, (j + 1) % k) for j in range(k)]


def _axis_of(shape):
    """(origin, direction, t_max) of a ray, segment, cylinder or cone, as float64."""
    if isinstance(shape, PickRay):
        return np.array(shape._origin), np.array(shape._direction), np.inf
    if isinstance(shape, PickSegment):
        start = np.array(shape._start_pt)
        return start, np.array(shape._end) - start, 1.0
    return np.array(shape._origin), np.array(shape._direction), shape._axis_extent()


def intersect(data: dict, matrix: np.ndarray, shape, first_only: bool = False) -> list:
    """The primitives of ``data`` (from :func:`primitives`) that ``shape`` meets, as :class:`Hit` s in row order.

    IllegalArgumentException for a PickPoint (Java3D ``Shape3D.intersect``: "PickPoint doesn't have
    geometry intersection").
    """
    if isinstance(shape, PickPoint):
        raise IllegalArgumentException("geometry picking with a PickPoint: a PickPoint has no geometry intersection")
    kind, corners = data["kind"], data["corners"]
    if len(corners) == 0:
        return []
    m, k = corners.shape
    if isinstance(shape, (PickRay, PickSegment)) and kind in ("triangle", "quad"):
        return _local_ray(data, matrix, shape, first_only)
    world = to_world(data["coords"], matrix)
    if isinstance(shape, PickBounds):
        hit = _bounds_mask(kind, world, corners, shape._bounds)
        rows = np.nonzero(hit)[0]
        return [Hit(int(r), 0.0, np.zeros(3), np.zeros(k)) for r in rows[:1 if first_only else None]]
    origin, direction, t_max = _axis_of(shape)
    length = float(np.sqrt(direction @ direction))
    t = np.full(m, np.inf)
    weights = np.zeros((m, k))
    points = np.zeros((m, 3))
    if kind in ("triangle", "quad"):
        t, weights, points = _polygon_axis(kind, world, corners, origin, direction, t_max)
    distance = t * length
    met = np.isfinite(t)
    if isinstance(shape, _Axis) or kind in ("line", "point"):
        tol = None if isinstance(shape, _Axis) else EPS
        _near_edges(shape, kind, world, corners, origin, direction, t_max, tol, met, distance, weights, points)
    rows = np.nonzero(met)[0]
    if first_only:
        rows = rows[:1]
    return [Hit(int(r), float(distance[r]), points[r].copy(), weights[r].copy()) for r in rows]


def _local_ray(data, matrix, shape, first_only):
    """Rays and segments vs polygons, tested in local coordinates: an affine map keeps the ray parameter and
    the barycentric coordinates, so only the ray (not every vertex) is transformed; distance ``t * |d_vw|``."""
    origin, direction, t_max = _axis_of(shape)
    inverse = np.linalg.inv(matrix)
    local_o = inverse[:3, :3] @ origin + inverse[:3, 3]
    local_d = inverse[:3, :3] @ direction
    t, weights, _ = _polygon_axis(data["kind"], data["coords"], data["corners"], local_o, local_d, t_max)
    rows = np.nonzero(np.isfinite(t))[0]
    if first_only:
        rows = rows[:1]
    length = float(np.sqrt(direction @ direction))
    return [Hit(int(r), float(t[r] * length), origin + t[r] * direction, weights[r].copy()) for r in rows]


def _near_edges(shape, kind, world, corners, origin, direction, t_max, tol, met, distance, weights, points):
    """Edges (points) within the cylinder's or cone's radius, or on the ray (``tol``); fills the arrays."""
    length = float(np.sqrt(direction @ direction))
    todo = ~met
    for j0, j1 in _edges(kind, corners) if kind != "point" else [(0, 0)]:
        if not todo.any():
            break
        rows = np.nonzero(todo)[0]
        a, b = world[corners[rows, j0]], world[corners[rows, j1]]
        sq, s, u = _seg_axis_sq(a, b, origin, direction, t_max)
        dist = s * length
        if tol is not None:
            ok = sq <= tol
        elif isinstance(shape, PickCylinder):
            ok = sq <= shape._radius * shape._radius
        else:
            radius = np.tan(shape._spread) * dist
            ok = sq <= radius * radius
        for i in np.nonzero(ok)[0]:
            r = rows[i]
            met[r], todo[r] = True, False
            distance[r] = dist[i]
            points[r] = a[i] + u[i] * (b[i] - a[i])
            weights[r] = 0.0
            weights[r, j0] += 1.0 - u[i]
            weights[r, j1] += u[i]


def _bounds_mask(kind, world, corners, bounds):
    """Per primitive: does it meet the (finite, non-empty) bounds?"""
    m = len(corners)
    if bounds is None or bounds._empty:
        return np.zeros(m, bool)
    if bounds._infinite:
        return np.ones(m, bool)
    if isinstance(bounds, BoundingSphere):
        return _sphere_mask(kind, world, corners, bounds)
    planes = np.array(_box_planes(bounds) if isinstance(bounds, BoundingBox) else bounds._planes, np.float64)
    inside = np.all(world @ planes[:, :3].T + planes[:, 3] <= 1e-6, axis=1)
    hit = inside[corners].any(axis=1)
    if kind == "point":
        return hit
    for j0, j1 in _edges(kind, corners):
        hit |= _segments_in_planes(world[corners[:, j0]], world[corners[:, j1]], planes)
    if kind in ("triangle", "quad"):
        verts = _polytope_edges(bounds)
        tri, owner, _ = _triangles(kind, corners)
        p0, p1, p2 = world[tri[:, 0]], world[tri[:, 1]], world[tri[:, 2]]
        for a, b in verts:
            mask, _, _, _ = _moller(p0, p1, p2, a, b - a, 1.0)
            hit[mask if owner is None else owner[mask]] = True
    return hit


def _segments_in_planes(a, b, planes):
    """Vectorised Cyrus-Beck: does segment a-b meet the convex region n.x + w <= 0 of every plane?"""
    d = b - a
    lo, hi = np.zeros(len(a)), np.ones(len(a))
    alive = np.ones(len(a), bool)
    for n0, n1, n2, w in planes:
        n = np.array([n0, n1, n2])
        num = -(a @ n + w)
        den = d @ n
        par = den == 0.0
        alive &= ~(par & (num < 0.0))
        with np.errstate(divide="ignore", invalid="ignore"):
            tt = np.where(par, 0.0, num / np.where(par, 1.0, den))
        hi = np.where(~par & (den > 0), np.minimum(hi, tt), hi)
        lo = np.where(~par & (den < 0), np.maximum(lo, tt), lo)
    return alive & (lo <= hi)


def _polytope_edges(bounds):
    if isinstance(bounds, BoundingBox):
        lo = np.array([bounds._lx, bounds._ly, bounds._lz])
        up = np.array([bounds._ux, bounds._uy, bounds._uz])
        corners = np.array([[(up if (i >> j) & 1 else lo)[j] for j in range(3)] for i in range(8)])
        return [(corners[i], corners[i ^ (1 << j)]) for i in range(8) for j in range(3) if not i >> j & 1]
    verts = np.array([tuple(v) for v in bounds._verts], np.float64)
    planes = np.array(bounds._planes, np.float64)
    out = []
    for i in range(len(verts)):
        for j in range(i + 1, len(verts)):
            mid = (verts[i] + verts[j]) * 0.5
            if np.all(planes[:, :3] @ mid + planes[:, 3] <= 1e-6):
                out.append((verts[i], verts[j]))
    return out


def _sphere_mask(kind, world, corners, sphere):
    c = np.array([sphere._cx, sphere._cy, sphere._cz])
    r2 = sphere._r * sphere._r
    d2 = np.einsum("ij,ij->i", world - c, world - c)
    hit = (d2 <= r2)[corners].any(axis=1)
    if kind == "point":
        return hit
    for j0, j1 in _edges(kind, corners):
        a, b = world[corners[:, j0]], world[corners[:, j1]]
        sq, _, _ = _seg_axis_sq(a, b, c, np.zeros(3), 0.0)
        hit |= sq <= r2
    if kind in ("triangle", "quad"):
        tri, owner, _ = _triangles(kind, corners)
        p0, p1, p2 = world[tri[:, 0]], world[tri[:, 1]], world[tri[:, 2]]
        normal = np.cross(p1 - p0, p2 - p0)
        nn = np.einsum("ij,ij->i", normal, normal)
        ok = nn > 0
        unit = normal / np.sqrt(np.where(ok, nn, 1.0))[:, None]
        dist = np.einsum("ij,ij->i", c - p0, unit)
        foot = c - dist[:, None] * unit
        inside = _point_in_triangles(foot, p0, p1, p2) & ok & (dist * dist <= r2)
        hit[inside if owner is None else owner[inside]] = True
    return hit


def _point_in_triangles(q, p0, p1, p2):
    v0, v1, v2 = p1 - p0, p2 - p0, q - p0
    d00, d01, d11 = (np.einsum("ij,ij->i", x, y) for x, y in ((v0, v0), (v0, v1), (v1, v1)))
    d20, d21 = np.einsum("ij,ij->i", v2, v0), np.einsum("ij,ij->i", v2, v1)
    den = d00 * d11 - d01 * d01
    ok = den != 0
    den = np.where(ok, den, 1.0)
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    return ok & (v >= -EPS) & (w >= -EPS) & (v + w <= 1 + EPS)
