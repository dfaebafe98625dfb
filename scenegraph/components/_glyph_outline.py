"""Glyph outlines for Font3D: a TrueType glyph read with fontTools, flattened, and split into islands.

What Java3D's ``Font3D.triangulateGlyphs`` gets from Java2D, rebuilt on fontTools:

* :class:`GlyphFace` opens one font file and gives, per character, the glyph's **logical advance**
  (``GlyphVector.getLogicalBounds().getWidth()``: the ``hmtx`` advance), its **visual bounds**
  (``getVisualBounds()``: the tight bounds of the outline's curves) and its **outline**, in the font's
  point units at the Font's size (font units x size / unitsPerEm, Java2D's unhinted outline with
  fractional metrics), y up (Java3D flips Java2D's y-down outline).  One glyph per character, no
  kerning or shaping: Java3D makes one GlyphVector per character.  A character the font lacks gets
  glyph 0 (``.notdef``), as Java2D's missing glyph.
* :func:`flatten` is ``java.awt.geom.FlatteningPathIterator``: quadratic and cubic segments are cut in
  halves (de Casteljau) until every control point lies within ``flatness`` of the chord, at most 10 levels
  deep (Java's default limit).
* :func:`islands` is Font3D's ``IslandsNode`` tree: contours nested by a point-in-polygon test
  (``check2Contours``), and every contour at an odd depth taken as an island's outer contour with its
  children as holes (``collectOddLevelNode``), in Java's order.

Differences from Java: consecutive repeated points and the closing point that repeats the contour's first
are dropped (Java keeps the closing repeat, which makes one zero-length side edge).
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

__all__ = ["GlyphFace", "Glyph", "flatten", "islands", "FLATTEN_LIMIT"]

#: ``FlatteningPathIterator``'s default recursion limit.
FLATTEN_LIMIT = 10


def _seg_dist_sq(x1, y1, x2, y2, px, py) -> float:
    """``Line2D.ptSegDistSq``: squared distance from (px, py) to the segment (x1, y1)-(x2, y2)."""
    dx, dy = x2 - x1, y2 - y1
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0.0 else max(0.0, min(1.0, ((px - x1) * dx + (py - y1) * dy) / length_sq))
    ex, ey = x1 + t * dx - px, y1 + t * dy - py
    return ex * ex + ey * ey


def _quad(p0, p1, p2, flat_sq: float, level: int, out: list) -> None:
    if level < FLATTEN_LIMIT and _seg_dist_sq(*p0, *p2, *p1) >= flat_sq:
        a = ((p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2)
        b = ((p1[0] + p2[0]) / 2, (p1[1] + p2[1]) / 2)
        m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        _quad(p0, a, m, flat_sq, level + 1, out)
        _quad(m, b, p2, flat_sq, level + 1, out)
    else:
        out.append(p2)


def _cubic(p0, p1, p2, p3, flat_sq: float, level: int, out: list) -> None:
    flat = max(_seg_dist_sq(*p0, *p3, *p1), _seg_dist_sq(*p0, *p3, *p2))
    if level < FLATTEN_LIMIT and flat >= flat_sq:
        mid = lambda p, q: ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)  # noqa: E731
        a, b, c = mid(p0, p1), mid(p1, p2), mid(p2, p3)
        d, e = mid(a, b), mid(b, c)
        m = mid(d, e)
        _cubic(p0, a, d, m, flat_sq, level + 1, out)
        _cubic(m, e, c, p3, flat_sq, level + 1, out)
    else:
        out.append(p3)


def flatten(segments: list, flatness: float) -> list:
    """Contours ((n, 2) float32 arrays) of a path given as ``[("move"|"line"|"quad"|"cubic"|"close", pts)]``.

    Curves are flattened as ``FlatteningPathIterator(flatness, 10)`` does; points are rounded to float32
    (Java's PathIterator floats); consecutive repeats and a closing repeat of the first point are dropped.
    """
    flat_sq = float(flatness) ** 2
    contours, current = [], []
    for kind, pts in segments:
        if kind == "move":
            if current:
                contours.append(current)
            current = [pts[0]]
        elif kind == "line":
            current.append(pts[0])
        elif kind == "quad":
            _quad(current[-1], pts[0], pts[1], flat_sq, 0, current)
        elif kind == "cubic":
            _cubic(current[-1], pts[0], pts[1], pts[2], flat_sq, 0, current)
        elif kind == "close" and current:
            contours.append(current)
            current = []
    if current:
        contours.append(current)
    out = []
    for contour in contours:
        p = np.asarray(contour, np.float64).astype(np.float32)
        keep = np.ones(len(p), bool)
        keep[1:] = np.any(p[1:] != p[:-1], axis=1)
        p = p[keep]
        while len(p) > 1 and np.all(p[-1] == p[0]):
            p = p[:-1]
        if len(p) >= 3:
            out.append(p)
    return out


class _PathPen:
    """A fontTools segment pen recording a glyph's path scaled by ``scale`` (font units -> points)."""

    def __init__(self, glyph_set, scale: float) -> None:
        from fontTools.pens.basePen import BasePen

        outer = self

        class Pen(BasePen):
            def _moveTo(self, pt):
                outer.segments.append(("move", [outer._s(pt)]))

            def _lineTo(self, pt):
                outer.segments.append(("line", [outer._s(pt)]))

            def _qCurveToOne(self, pt1, pt2):
                outer.segments.append(("quad", [outer._s(pt1), outer._s(pt2)]))

            def _curveToOne(self, pt1, pt2, pt3):
                outer.segments.append(("cubic", [outer._s(pt1), outer._s(pt2), outer._s(pt3)]))

            def _closePath(self):
                outer.segments.append(("close", []))

            _endPath = _closePath

        self.scale = scale
        self.segments: list = []
        self.pen = Pen(glyph_set)

    def _s(self, pt) -> tuple:
        return (pt[0] * self.scale, pt[1] * self.scale)


class Glyph:
    """One character's glyph at a size: ``advance``, visual ``bounds`` (xmin, ymin, xmax, ymax) or None
    (an empty glyph such as a space) and the path ``segments`` (see :func:`flatten`), in points, y up."""

    __slots__ = ("advance", "bounds", "segments")

    def __init__(self, advance: float, bounds, segments: list) -> None:
        self.advance, self.bounds, self.segments = advance, bounds, segments

    @property
    def width(self) -> float:
        """``getVisualBounds().getWidth()`` (0 for an empty glyph)."""
        return 0.0 if self.bounds is None else self.bounds[2] - self.bounds[0]

    @property
    def height(self) -> float:
        """``getVisualBounds().getHeight()`` (0 for an empty glyph)."""
        return 0.0 if self.bounds is None else self.bounds[3] - self.bounds[1]


class GlyphFace:
    """One font file read with fontTools; :meth:`glyph` gives a character's :class:`Glyph` at a size."""

    def __init__(self, path: Path) -> None:
        from fontTools.ttLib import TTFont

        self.path = Path(path)
        self._font = TTFont(str(self.path), lazy=True)
        self._glyph_set = self._font.getGlyphSet()
        self._cmap = self._font.getBestCmap() or {}
        self._order = self._font.getGlyphOrder()
        self.units_per_em = int(self._font["head"].unitsPerEm)

    def glyph_name(self, char: str) -> str:
        """The glyph drawing ``char`` (``.notdef``, glyph 0, when the font lacks it)."""
        return self._cmap.get(ord(char), self._order[0])

    def glyph_name_of_code(self, code: int) -> str:
        """The glyph with glyph code ``code`` (IndexError past the font's glyph count)."""
        return self._order[code]

    def glyph(self, name: str, size: float) -> Glyph:
        """The glyph ``name`` at ``size`` points."""
        from fontTools.pens.boundsPen import BoundsPen

        scale = float(size) / self.units_per_em
        glyph = self._glyph_set[name]
        recorder = _PathPen(self._glyph_set, scale)
        glyph.draw(recorder.pen)
        bounds_pen = BoundsPen(self._glyph_set)
        glyph.draw(bounds_pen)
        bounds = None if bounds_pen.bounds is None else tuple(float(v) * scale for v in bounds_pen.bounds)
        return Glyph(float(glyph.width) * scale, bounds, recorder.segments)


@functools.lru_cache(maxsize=16)
def glyph_face(path: str) -> GlyphFace:
    """The :class:`GlyphFace` of a font file, shared by every Font3D using it."""
    return GlyphFace(Path(path))


# -- islands (Font3D.IslandsNode) ------------------------------------------------------------------
def _point_in_polygon(x: float, y: float, poly: np.ndarray) -> bool:
    """``Font3D.pointInPolygon2D``: crossings of the +x ray, odd = inside."""
    px, py = poly[:, 0].astype(np.float64), poly[:, 1].astype(np.float64)
    qx, qy = np.roll(px, -1), np.roll(py, -1)
    crossing = ~(((py >= y) & (qy >= y)) | ((py < y) & (qy < y)))
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = px + (px - qx) * (y - py) / (py - qy)
    return bool(np.count_nonzero(crossing & (x < xi)) % 2)


def _check_two(a: np.ndarray, b: np.ndarray) -> int:
    """``Font3D.check2Contours``: 1 intersecting, 2 ``a`` inside ``b``, 3 ``b`` inside ``a``, 0 disjoint."""
    inside2 = _point_in_polygon(float(a[0, 0]), float(a[0, 1]), b)
    if any(_point_in_polygon(float(x), float(y), b) != inside2 for x, y in a[1:]):
        return 1
    inside1 = _point_in_polygon(float(b[0, 0]), float(b[0, 1]), a)
    if any(_point_in_polygon(float(x), float(y), a) != inside1 for x, y in b[1:]):
        return 1
    if not inside2:
        return 3 if inside1 else 0
    return 2


class _Island:
    def __init__(self, index: int) -> None:
        self.index = index
        self.children: list[_Island] = []

    def insert(self, node: "_Island", contours: list) -> None:
        grouped = False
        for child in reversed(list(self.children)):
            status = _check_two(contours[node.index], contours[child.index])
            if status == 2:
                child.insert(node, contours)
                return
            if status == 3:
                node.children.append(child)
                grouped = True
        if grouped:
            for child in reversed(node.children):
                self.children.remove(child)
        self.children.append(node)

    def collect_odd(self, out: list, level: int) -> None:
        if level % 2 == 1:
            out.append(self)
        for child in reversed(self.children):
            child.collect_odd(out, level + 1)


def islands(contours: list) -> list:
    """``[(outer, [holes])]``: each island's outer contour and its holes (arrays of ``contours``)."""
    root = _Island(-1)
    for i in range(len(contours)):
        root.insert(_Island(i), contours)
    found: list = []
    root.collect_odd(found, 0)
    return [(contours[n.index], [contours[c.index] for c in n.children]) for n in found]
