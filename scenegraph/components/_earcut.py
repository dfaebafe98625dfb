"""Ear clipping of a 2D polygon with holes, shared by Java3D's two triangulators.

Java3D has a triangulator in the core (``javax.media.j3d.Triangulator``, used by ``Font3D`` for the glyph
faces of Text3D) and the utility one (``com.sun.j3d.utils.geometry.Triangulator``); here both use this ear
clipper: :class:`scenegraph.utils.geometry.Triangulator` and :class:`scenegraph.components.font3d.Font3D`.

:func:`_earcut` takes the outer contour ((n, 2) float and one id per vertex) and the holes (a list of
(ids, xy)); it returns triangles as id triples, each counter-clockwise in the 2D frame given (the outer
contour is made counter-clockwise, the holes clockwise, whatever their winding).  Pure Python + numpy.
"""

from __future__ import annotations

import math

import numpy as np

# -- ear clipping with holes (2D) ---------------------------------------------------------------
# The linked-ring ear clipper below follows the structure of Mapbox's earcut
# (ISC licence, https://github.com/mapbox/earcut): same predicates and fall-back
# stages, written afresh for this module.  ``_area(p, q, r)`` is negative for
# a counter-clockwise turn p -> q -> r (earcut's sign convention).


class _Node:
    __slots__ = ("i", "x", "y", "prev", "next", "steiner")

    def __init__(self, i, x, y):
        self.i, self.x, self.y = i, x, y
        self.prev = self.next = None
        self.steiner = False


def _area(p, q, r) -> float:
    return (q.y - p.y) * (r.x - q.x) - (q.x - p.x) * (r.y - q.y)


def _equals(p, q) -> bool:
    return p.x == q.x and p.y == q.y


def _signed_area(xy: np.ndarray) -> float:
    """Twice the signed area, positive when counter-clockwise."""
    x, y = xy[:, 0], xy[:, 1]
    return float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _ring(xy: np.ndarray, ids, ccw: bool):
    """A circular list of nodes for one contour, oriented counter-clockwise when ``ccw``."""
    order = range(len(ids))
    if (_signed_area(xy) > 0) != ccw:
        order = reversed(order)
    last = None
    for k in order:
        node = _Node(int(ids[k]), float(xy[k, 0]), float(xy[k, 1]))
        if last is None:
            node.prev = node.next = node
        else:
            node.next, node.prev = last.next, last
            last.next.prev = node
            last.next = node
        last = node
    if last is not None and _equals(last, last.next):
        _remove(last)
        last = last.next
    return last


def _remove(p) -> None:
    p.next.prev = p.prev
    p.prev.next = p.next


def _earcut(outer_xy, outer_ids, holes) -> list:
    out: list = []
    outer = _ring(outer_xy, outer_ids, ccw=True)
    if outer is None or outer.next is outer.prev:
        return out
    if holes:
        outer = _eliminate_holes(holes, outer)
    _earcut_linked(outer, out, 0)
    return out


def _filter_points(start, end=None):
    """Remove repeated and exactly collinear points; returns a node still in the ring."""
    if start is None:
        return start
    if end is None:
        end = start
    p = start
    while True:
        again = False
        if not p.steiner and (_equals(p, p.next) or _area(p.prev, p, p.next) == 0):
            _remove(p)
            p = end = p.prev
            if p is p.next:
                break
            again = True
        else:
            p = p.next
        if not again and p is end:
            break
    return end


def _earcut_linked(ear, out: list, stage: int) -> None:
    if ear is None:
        return
    stop = ear
    while ear.prev is not ear.next:
        prev, nxt = ear.prev, ear.next
        if _is_ear(ear):
            out.append((prev.i, ear.i, nxt.i))
            _remove(ear)
            ear = stop = nxt.next
            continue
        ear = nxt
        if ear is stop:
            if stage == 0:
                _earcut_linked(_filter_points(ear), out, 1)
            elif stage == 1:
                ear = _cure_local_intersections(_filter_points(ear), out)
                _earcut_linked(ear, out, 2)
            else:
                _split_earcut(ear, out)
            break


def _point_in_triangle(ax, ay, bx, by, cx, cy, px, py) -> bool:
    """Inside or on the border of the counter-clockwise triangle a, b, c."""
    return (
        (cx - px) * (ay - py) >= (ax - px) * (cy - py)
        and (ax - px) * (by - py) >= (bx - px) * (ay - py)
        and (bx - px) * (cy - py) >= (cx - px) * (by - py)
    )


def _is_ear(ear) -> bool:
    a, b, c = ear.prev, ear, ear.next
    if _area(a, b, c) >= 0:
        return False  # reflex or flat corner
    ax, ay, bx, by, cx, cy = a.x, a.y, b.x, b.y, c.x, c.y
    x0, x1 = min(ax, bx, cx), max(ax, bx, cx)
    y0, y1 = min(ay, by, cy), max(ay, by, cy)
    p = c.next
    while p is not a:
        px, py = p.x, p.y
        if (
            x0 <= px <= x1
            and y0 <= py <= y1
            and not (px == ax and py == ay)
            and _point_in_triangle(ax, ay, bx, by, cx, cy, px, py)
            and _area(p.prev, p, p.next) >= 0
        ):
            return False
        p = p.next
    return True


def _cure_local_intersections(start, out: list):
    p = start
    while True:
        a, b = p.prev, p.next.next
        if (
            not _equals(a, b)
            and _intersects(a, p, p.next, b)
            and _locally_inside(a, b)
            and _locally_inside(b, a)
        ):
            out.append((a.i, p.i, b.i))
            _remove(p)
            _remove(p.next)
            p = start = b
        p = p.next
        if p is start:
            break
    return _filter_points(p)


def _split_earcut(start, out: list) -> None:
    a = start
    while True:
        b = a.next.next
        while b is not a.prev:
            if a.i != b.i and _is_valid_diagonal(a, b):
                c = _split_polygon(a, b)
                a = _filter_points(a, a.next)
                c = _filter_points(c, c.next)
                _earcut_linked(a, out, 0)
                _earcut_linked(c, out, 0)
                return
            b = b.next
        a = a.next
        if a is start:
            return  # nothing valid left: give up on what remains (degenerate input)


def _eliminate_holes(holes, outer):
    queue = []
    for ids, xy in holes:
        ring = _ring(xy, ids, ccw=False)
        if ring is None:
            continue
        if ring is ring.next:
            ring.steiner = True
        queue.append(_leftmost(ring))
    queue.sort(key=lambda node: node.x)
    for hole in queue:
        outer = _eliminate_hole(hole, outer)
    return outer


def _eliminate_hole(hole, outer):
    bridge = _find_hole_bridge(hole, outer)
    if bridge is None:
        return outer
    bridge_reverse = _split_polygon(bridge, hole)
    _filter_points(bridge_reverse, bridge_reverse.next)
    return _filter_points(bridge, bridge.next)


def _find_hole_bridge(hole, outer):
    """A boundary vertex visible from the hole's leftmost vertex (David Eberly's method)."""
    p = outer
    hx, hy = hole.x, hole.y
    qx = -math.inf
    m = None
    while True:
        if hy <= p.y and hy >= p.next.y and p.next.y != p.y:
            x = p.x + (hy - p.y) * (p.next.x - p.x) / (p.next.y - p.y)
            if x <= hx and x > qx:
                qx = x
                m = p if p.x < p.next.x else p.next
                if x == hx:
                    return m  # the hole touches the boundary edge here
        p = p.next
        if p is outer:
            break
    if m is None:
        return None
    stop, mx, my = m, m.x, m.y
    tan_min = math.inf
    p = m
    while True:
        if hx >= p.x >= mx and hx != p.x and _point_in_triangle(
            hx if hy < my else qx, hy, mx, my, qx if hy < my else hx, hy, p.x, p.y
        ):
            tan = abs(hy - p.y) / (hx - p.x)
            if _locally_inside(p, hole) and (
                tan < tan_min
                or (tan == tan_min and (p.x > m.x or (p.x == m.x and _sector_contains_sector(m, p))))
            ):
                m, tan_min = p, tan
        p = p.next
        if p is stop:
            break
    return m


def _sector_contains_sector(m, p) -> bool:
    return _area(m.prev, m, p.prev) < 0 and _area(p.next, m, m.next) < 0


def _leftmost(start):
    p = leftmost = start
    while True:
        if p.x < leftmost.x or (p.x == leftmost.x and p.y < leftmost.y):
            leftmost = p
        p = p.next
        if p is start:
            return leftmost


def _is_valid_diagonal(a, b) -> bool:
    return (
        a.next.i != b.i
        and a.prev.i != b.i
        and not _intersects_polygon(a, b)
        and (
            (
                _locally_inside(a, b)
                and _locally_inside(b, a)
                and _middle_inside(a, b)
                and (_area(a.prev, a, b.prev) != 0 or _area(a, b.prev, b) != 0)
            )
            or (_equals(a, b) and _area(a.prev, a, a.next) > 0 and _area(b.prev, b, b.next) > 0)
        )
    )


def _sign(v: float) -> int:
    return 1 if v > 0 else -1 if v < 0 else 0


def _on_segment(p, q, r) -> bool:
    return min(p.x, r.x) <= q.x <= max(p.x, r.x) and min(p.y, r.y) <= q.y <= max(p.y, r.y)


def _intersects(p1, q1, p2, q2) -> bool:
    o1, o2 = _sign(_area(p1, q1, p2)), _sign(_area(p1, q1, q2))
    o3, o4 = _sign(_area(p2, q2, p1)), _sign(_area(p2, q2, q1))
    if o1 != o2 and o3 != o4:
        return True
    return (
        (o1 == 0 and _on_segment(p1, p2, q1))
        or (o2 == 0 and _on_segment(p1, q2, q1))
        or (o3 == 0 and _on_segment(p2, p1, q2))
        or (o4 == 0 and _on_segment(p2, q1, q2))
    )


def _intersects_polygon(a, b) -> bool:
    p = a
    while True:
        if p.i != a.i and p.next.i != a.i and p.i != b.i and p.next.i != b.i and _intersects(p, p.next, a, b):
            return True
        p = p.next
        if p is a:
            return False


def _locally_inside(a, b) -> bool:
    if _area(a.prev, a, a.next) < 0:
        return _area(a, b, a.next) >= 0 and _area(a, a.prev, b) >= 0
    return _area(a, b, a.prev) < 0 or _area(a, a.next, b) < 0


def _middle_inside(a, b) -> bool:
    p, inside = a, False
    px, py = (a.x + b.x) / 2, (a.y + b.y) / 2
    while True:
        if (p.y > py) != (p.next.y > py) and p.next.y != p.y and px < (p.next.x - p.x) * (py - p.y) / (
            p.next.y - p.y
        ) + p.x:
            inside = not inside
        p = p.next
        if p is a:
            return inside


def _split_polygon(a, b):
    """Split the ring along a-b; returns the new copy of b (in the other ring)."""
    a2, b2 = _Node(a.i, a.x, a.y), _Node(b.i, b.x, b.y)
    an, bp = a.next, b.prev
    a.next, b.prev = b, a
    a2.next, an.prev = an, a2
    b2.next, a2.prev = a2, b2
    bp.next, b2.prev = b2, bp
    return b2
