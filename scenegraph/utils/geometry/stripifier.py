"""Stripifier: Java3D's ``com.sun.j3d.utils.geometry.Stripifier``.

``stripify(gi)`` converts the GeometryInfo to indexed triangles (triangulating
polygons) and joins the triangles into triangle strips: the primitive becomes
TRIANGLE_STRIP_ARRAY.  Run the NormalGenerator first: as in Java, two
triangle corners are the same strip vertex only when *all* their indices
(coordinate, color, normal, every texture set) are equal, so strips never
cross creases or texture seams, and every strip vertex keeps its own colour,
normal and texture coordinates.

Algorithm (greedy; Java uses SGI's depth-first "hamiltonian" search with
strip concatenation): triangles are adjacent across an edge they share in
opposite directions (consistently wound).  Starting from an unused triangle
with the fewest unused neighbours, a strip is grown forward from each of the
three rotations of that triangle and the longest is kept; strip ``k`` takes
the neighbour across its last edge, alternately (s[k], s[k+1]) and
(s[k+1], s[k]) so every triangle keeps its winding.

As in Java, triangles with two equal vertices are dropped, and a single
triangle is left as a TRIANGLE_ARRAY.

Departures from Java3D: the strips (their number, starts and order) differ;
they cover exactly the same triangles with the same winding.  Strips are not
concatenated with zero-area "swap" triangles, so no degenerate triangles are
added.  ``StripifierStats`` keeps the counts Java reports, not its timing
histogram.
"""

from __future__ import annotations

import time

import numpy as np

from ..._naming import JavaNames
from ...exceptions import IllegalStateException
from ._geometry_info_input import TRIANGLE_STRIP_ARRAY
from ._geometry_info_store import GeometryInfoStore

__all__ = ["Stripifier", "StripifierStats"]

COLLECT_STATS = 0x01


class StripifierStats(JavaNames):
    """Counts collected by a ``Stripifier(Stripifier.COLLECT_STATS)``, summed over its ``stripify`` calls."""

    def __init__(self):
        self.reset()

    def reset(self) -> None:
        self._orig_tris = self._orig_verts = self._strips = self._verts = self._tris = 0
        self._min = self._max = 0
        self._time_ms = 0
        self._lengths: list = []

    def _update(self, orig_tris, orig_verts, counts, elapsed_ms) -> None:
        self._orig_tris += orig_tris
        self._orig_verts += orig_verts
        self._strips += len(counts)
        self._verts += int(sum(counts))
        tris = [c - 2 for c in counts]
        self._tris += int(sum(tris))
        self._lengths += tris
        self._min = min(self._lengths) if self._lengths else 0
        self._max = max(self._lengths) if self._lengths else 0
        self._time_ms += elapsed_ms

    def get_num_orig_tris(self) -> int:
        return self._orig_tris

    def get_num_orig_verts(self) -> int:
        return self._orig_verts

    def get_num_strips(self) -> int:
        return self._strips

    def get_num_verts(self) -> int:
        return self._verts

    def get_total_tris(self) -> int:
        return self._tris

    def get_min_strip_length(self) -> int:
        """Triangles in the shortest strip."""
        return self._min

    def get_max_strip_length(self) -> int:
        return self._max

    def get_avg_strip_length(self) -> float:
        return self._tris / self._strips if self._strips else 0.0

    def get_avg_num_verts_per_tri(self) -> float:
        return self._verts / self._tris if self._tris else 0.0

    def get_total_time(self) -> int:
        """Milliseconds spent in ``stripify``."""
        return self._time_ms

    def __str__(self) -> str:
        return (
            f"num orig tris: {self._orig_tris}\nnum orig vertices: {self._orig_verts}\n"
            f"number of strips: {self._strips}\nnumber of vertices: {self._verts}\n"
            f"total tris: {self._tris}\nmin strip length: {self._min}\nmax strip length: {self._max}\n"
            f"avg strip length: {self.get_avg_strip_length()}\n"
            f"avg num verts/tri: {self.get_avg_num_verts_per_tri()}\ntotal time: {self._time_ms}\n"
        )

    to_string = __str__


class Stripifier(JavaNames):
    """Java3D ``Stripifier()`` / ``Stripifier(flags)`` (``COLLECT_STATS``); ``stripify(gi)``."""

    COLLECT_STATS = COLLECT_STATS

    def __init__(self, flags: int = 0):
        if isinstance(flags, bool) or not isinstance(flags, (int, np.integer)):
            raise TypeError(f"Stripifier(flags): flags must be an int, got {flags!r}")
        self._stats = StripifierStats() if flags & COLLECT_STATS else None

    def get_stripifier_stats(self) -> StripifierStats:
        if self._stats is None:
            raise IllegalStateException(
                "Cannot getStripifierStats on a Stripifier object that was not created with the "
                "COLLECT_STATS flag."
            )
        return self._stats

    def stripify(self, gi) -> None:
        """Join the triangles of ``gi`` into triangle strips (primitive TRIANGLE_STRIP_ARRAY)."""
        if not isinstance(gi, GeometryInfoStore):
            raise TypeError(f"stripify needs a GeometryInfo, got {type(gi).__name__}")
        t0 = time.perf_counter()
        gi.convert_to_indexed_triangles()
        gi._forget_old_prim()
        lists = gi._index_lists()
        rows = np.stack(lists, axis=1)
        _, vid = np.unique(rows, axis=0, return_inverse=True)
        vid = vid.reshape(-1).astype(np.int64)
        tris = vid.reshape(-1, 3)
        keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 2] != tris[:, 0])
        faces = np.flatnonzero(keep)
        strips = _strips(tris, faces)
        counts = [len(s) for s in strips]
        if sum(counts) > 3:
            pos = np.asarray([p for s in strips for p in s], dtype=np.int64)
            gi._map_indices(lambda a: a[pos])
            gi._strips = np.asarray(counts, dtype=np.int32)
            gi._set_primitive(TRIANGLE_STRIP_ARRAY)
        if self._stats is not None:
            elapsed = int((time.perf_counter() - t0) * 1000)
            self._stats._update(len(tris), int(len(np.unique(vid))), counts, elapsed)


def _strips(tris: np.ndarray, faces: np.ndarray) -> list:
    """Strips as lists of index-list positions (corner ``c`` of triangle ``t`` is ``3t + c``)."""
    tl = tris.tolist()
    half: dict = {}  # directed edge (a, b) -> triangles having it
    for t in faces.tolist():
        a, b, c = tl[t]
        for e in ((a, b), (b, c), (c, a)):
            half.setdefault(e, []).append(t)
    used = dict.fromkeys(faces.tolist(), False)

    def neighbours(t: int) -> int:
        a, b, c = tl[t]
        return sum(
            any(not used[u] and u != t for u in half.get(e, ())) for e in ((b, a), (c, b), (a, c))
        )

    def grow(t: int, rot: int, taken: set) -> list:
        """Strip vertices as (vertex id, position), starting with triangle t rotated by rot."""
        corners = [(rot + i) % 3 for i in range(3)]
        strip = [(tl[t][k], 3 * t + k) for k in corners]
        taken.add(t)
        while True:
            j = len(strip) - 2  # index of the next triangle in the strip
            x, y = strip[-2][0], strip[-1][0]
            edge = (x, y) if j % 2 == 0 else (y, x)
            nxt = next((u for u in half.get(edge, ()) if not used[u] and u not in taken), None)
            if nxt is None:
                return strip
            taken.add(nxt)
            tri = tl[nxt]
            k = next(i for i in range(3) if tri[i] not in edge)
            strip.append((tri[k], 3 * nxt + k))

    order = sorted(faces.tolist(), key=neighbours)
    out = []
    for t in order:
        if used[t]:
            continue
        best, best_taken = None, None
        for rot in range(3):
            taken: set = set()
            s = grow(t, rot, taken)
            if best is None or len(s) > len(best):
                best, best_taken = s, taken
        for u in best_taken:
            used[u] = True
        out.append([p for _, p in best])
    return out
