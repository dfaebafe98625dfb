"""NormalGenerator: Java3D's ``com.sun.j3d.utils.geometry.NormalGenerator``.

``generate_normals(gi)`` replaces any normals of a GeometryInfo by computed
ones, following Java's algorithm step by step:

1. POLYGON_ARRAY data are triangulated; other primitives are converted to
   indexed triangles, remembering the original primitive and strip counts
   (``getGeometryArray`` converts back to it afterwards).  Converting to
   indexed data welds vertices *by coordinate value*: non-indexed input gets
   one coordinate index per distinct position (Java's ``indexify``), while
   already-indexed input keeps its coordinate indices, so two indices with
   the same position stay separate ("a crease"); call
   ``GeometryInfo.recomputeIndices()`` first to weld them.
2. Facet normals, in float32 like Java: ``(c - b) x (a - b)`` normalised for
   triangle (a, b, c); for data that were quads, the cross product of the
   quad's diagonals, shared by both halves.  A degenerate facet gets (1, 0, 0).
3. Around each vertex (coordinate index), the triangles are walked across
   shared edges (same two coordinate indices, opposite directions) in both
   directions; a neighbour joins the vertex's group while
   ``dot(facetA, facetB) > cos(creaseAngle)`` (float32), otherwise the edge
   is a crease.  Each group gets one normal index.
4. A group's normal is the normalised sum of its *distinct* facet normals (a
   polygon split into several triangles counts once), (1, 0, 0) if that sum
   is zero.  With a crease angle of exactly 0 the facet normals are used as
   they are.

``NormalGenerator()`` uses 44 degrees (0.767944871 rad); the
``NormalGenerator(radians)`` constructor does not clamp (as Java, so a
negative angle gives the threshold ``cos(radians)``); ``setCreaseAngle``
clamps to [0, pi].

Departures from Java3D
    * Generating normals twice on strip/fan/quad data keeps the original
      primitive (Java forgets it on the second call and returns triangles).
    * Converting strips back after creases split them: each run of triangles
      that can share vertices becomes a strip (a run starting on an odd
      triangle first gives that triangle as a strip of its own); Java's
      bookkeeping goes out of step after such a split and can join triangles
      across a crease.
"""

from __future__ import annotations

import math

import numpy as np

from ..._naming import JavaNames, java_property
from ._geometry_info_input import POLYGON_ARRAY, QUAD_ARRAY, TRIANGLE_ARRAY, TRIANGLE_FAN_ARRAY
from ._geometry_info_store import GeometryInfoStore
from .triangulator import Triangulator

__all__ = ["NormalGenerator"]

_F32 = np.float32
DEFAULT_CREASE_ANGLE = 44.0 * math.pi / 180.0


def _as_angle(value, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{what}: the crease angle must be a number (radians), got {value!r}")
    value = float(value)
    if math.isnan(value):
        raise ValueError(f"{what}: the crease angle is NaN")
    return value


def _normalize(v: np.ndarray) -> np.ndarray:
    """Java's ``Vector3f.normalize`` on rows of a float32 array; NaN rows become (1, 0, 0)."""
    v = v.astype(np.float32)
    s = (v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1]) + v[:, 2] * v[:, 2]  # float32, left to right
    with np.errstate(divide="ignore", invalid="ignore"):
        norm = (1.0 / np.sqrt(s.astype(np.float64))).astype(np.float32)
        out = v * norm[:, None]
    bad = np.isnan(out[:, 0])
    out[bad] = np.array([1.0, 0.0, 0.0], dtype=np.float32)
    return out


class NormalGenerator(JavaNames):
    """Java3D ``NormalGenerator([creaseAngle radians])``; ``generate_normals(gi)`` fills in normals."""

    def __init__(self, radians=None):
        self._crease = DEFAULT_CREASE_ANGLE if radians is None else _as_angle(radians, "NormalGenerator")

    def set_crease_angle(self, radians) -> None:
        """Crease angle in radians, clamped to [0, pi]."""
        r = _as_angle(radians, "setCreaseAngle")
        self._crease = min(max(r, 0.0), math.pi)

    def get_crease_angle(self) -> float:
        return self._crease

    crease_angle = java_property("get_crease_angle", "set_crease_angle")

    def generate_normals(self, geom) -> None:
        """Compute normals (and normal indices) for the GeometryInfo ``geom`` (see the module docstring)."""
        if not isinstance(geom, GeometryInfoStore):
            raise TypeError(f"generateNormals needs a GeometryInfo, got {type(geom).__name__}")
        geom.set_normals(None)
        geom.set_normal_indices(None)
        if geom.get_primitive() == POLYGON_ARRAY:
            Triangulator().triangulate(geom)
        else:
            if geom._get_old_prim() == 0:
                geom._remember_old_prim()
            geom.convert_to_indexed_triangles()
        ci = geom._coord_idx.astype(np.int64)
        facets = self._facet_normals(geom, ci)
        if self._crease != 0.0:
            groups, normal_map = self._hard_edges(ci, facets)
            normals, normal_idx = self._vertex_normals(groups, facets, len(ci))
        else:
            normals = facets
            normal_idx = np.repeat(np.arange(len(facets), dtype=np.int32), 3)
        geom._normals = normals
        geom._normal_idx = normal_idx.astype(np.int32)

    @staticmethod
    def _facet_normals(geom, ci: np.ndarray) -> np.ndarray:
        c = geom._coords.astype(np.float32)
        if geom._get_old_prim() != QUAD_ARRAY:
            a = c[ci[2::3]] - c[ci[1::3]]
            b = c[ci[0::3]] - c[ci[1::3]]
            return _normalize(np.cross(a, b))
        a = c[ci[2::6]] - c[ci[0::6]]
        b = c[ci[5::6]] - c[ci[1::6]]
        quad = _normalize(np.cross(a, b))
        return np.repeat(quad, 2, axis=0)

    def _hard_edges(self, ci: np.ndarray, facets: np.ndarray):
        """Java's ``createHardEdges``: groups of triangle corners that share one normal."""
        threshold = _F32(math.cos(self._crease))
        cl = ci.tolist()
        n = len(cl)
        table: dict = {}
        for t in range(0, n, 3):
            for v in range(3):
                key = (cl[t + v], cl[t + (v + 1) % 3])
                if key not in table:
                    table[key] = t + (v + 2) % 3
        fl = facets.astype(np.float64).tolist()  # float32 values, exactly

        def smooth_pair(i: int, j: int) -> bool:
            a, b = fl[i], fl[j]
            d = _F32(_F32(_F32(a[0] * b[0]) + _F32(a[1] * b[1])) + _F32(a[2] * b[2]))
            return bool(d > threshold)

        unset = -1
        normal_map = [unset] * n
        groups: list = []
        for c in range(n):
            if normal_map[c] != unset:
                continue
            sharers = [c]
            groups.append(sharers)
            g = len(groups) - 1
            normal_map[c] = g
            nxt = c - 2 if (c + 1) % 3 == 0 else c + 1
            prv = c + 2 if c % 3 == 0 else c - 1
            going_right = True
            e1, e2 = cl[c], cl[nxt]
            end_vertex = cl[prv]
            cur = c
            while True:
                hit = table.get((e2, e1))
                if hit is None:
                    smooth = False
                else:
                    m = hit
                    smooth = smooth_pair(cur // 3, m // 3)
                    if smooth:
                        centerv = m - 2 if (m + 1) % 3 == 0 else m + 1
                        if cl[c] != cl[centerv]:
                            centerv = m + 2 if m % 3 == 0 else m - 1
                        if normal_map[centerv] != unset:
                            smooth = False  # already has a normal (bad data)
                        else:
                            normal_map[centerv] = g
                            sharers.append(centerv)
                            cur = m
                            if going_right:
                                e2 = cl[cur]
                            else:
                                e1 = cl[cur]
                if not smooth and going_right:
                    going_right, smooth, cur = False, True, c
                    e1, e2 = cl[prv], cl[c]
                if not (smooth and ((going_right and e2 != end_vertex) or not going_right)):
                    break
        return groups, normal_map

    @staticmethod
    def _vertex_normals(groups: list, facets: np.ndarray, n: int):
        """Java's ``calculateVertexNormals``: normalised sum of each group's distinct facet normals."""
        fl = facets.tolist()
        out = np.zeros((len(groups), 3), dtype=np.float32)
        normal_idx = np.zeros(n, dtype=np.int32)
        for g, sharers in enumerate(groups):
            seen = []
            acc = np.zeros(3, dtype=np.float32)
            for v in sharers:
                f = fl[v // 3]
                normal_idx[v] = g
                if f not in seen:
                    seen.append(f)
                    acc = acc + facets[v // 3]
            out[g] = acc
        return _normalize(out), normal_idx


# -- back to the original primitive (Java's convertBackToOldPrim) -----------------------------------
def _convert_back_to_old_prim(gi, old_prim: int, old_strips) -> None:
    """Turn the indexed triangles of ``gi`` back into ``old_prim`` (quads, fans or strips).

    Used by ``getGeometryArray`` after normal generation.  Fans and strips are
    split where neighbouring triangles no longer share all the indices of
    their common edge (a crease).
    """
    if old_prim == TRIANGLE_ARRAY or old_prim == 0:
        return
    if old_prim == QUAD_ARRAY:
        nq = len(gi._coord_idx) // 6
        pos = (6 * np.arange(nq, dtype=np.int64)[:, None] + np.array([0, 1, 2, 5])).reshape(-1)
        gi._map_indices(lambda a: a[pos])
        gi._set_primitive(QUAD_ARRAY)
        return
    lists = gi._index_lists()
    rows = np.stack(lists, axis=1)
    same = lambda p, q: bool((rows[p] == rows[q]).all())
    positions: list = []
    counts: list = []
    tri = 0
    for sc in (int(s) for s in old_strips):
        ntri = sc - 2
        if old_prim == TRIANGLE_FAN_ARRAY:
            cur = [3 * tri, 3 * tri + 1, 3 * tri + 2]
            for t in range(ntri - 1):
                k = tri + t
                if same(3 * k, 3 * k + 3) and same(3 * k + 2, 3 * k + 4):
                    cur.append(3 * k + 5)
                else:
                    counts.append(len(cur))
                    positions += cur
                    cur = [3 * k + 3, 3 * k + 4, 3 * k + 5]
            counts.append(len(cur))
            positions += cur
        else:
            runs, start = [], 0
            for t in range(ntri - 1):
                k = tri + t
                if t % 2 == 0:
                    ok = same(3 * k + 1, 3 * k + 3) and same(3 * k + 2, 3 * k + 5)
                else:
                    ok = same(3 * k + 1, 3 * k + 4) and same(3 * k + 2, 3 * k + 3)
                if not ok:
                    runs.append((start, t))
                    start = t + 1
            runs.append((start, ntri - 1))
            for t0, t1 in runs:
                if t0 % 2:  # a strip cannot start on an odd (flipped) triangle: give it alone
                    k = tri + t0
                    positions += [3 * k, 3 * k + 1, 3 * k + 2]
                    counts.append(3)
                    t0 += 1
                if t0 > t1:
                    continue
                k = tri + t0
                cur = [3 * k, 3 * k + 1, 3 * k + 2]
                for t in range(t0 + 1, t1 + 1):
                    k = tri + t
                    cur.append(3 * k + (2 if t % 2 == 0 else 1))
                counts.append(len(cur))
                positions += cur
        tri += ntri
    pos = np.asarray(positions, dtype=np.int64)
    gi._map_indices(lambda a: a[pos])
    gi._strips = np.asarray(counts, dtype=np.int32)
    gi._set_primitive(old_prim)
