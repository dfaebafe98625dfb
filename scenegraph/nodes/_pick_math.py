"""Distances between points, rays and segments (Java3D ``Utils.ptToRaySquare``, ``ptToSegSquare``,
``rayToSegment``, ``segmentToSegment``), in float64.

An axis is ``origin + t * direction`` with ``0 <= t <= t_max`` (``t_max`` = inf for a ray, 1 for a
segment given as start and end - start).  Each function returns the squared distance and the axis
parameter ``t`` of the closest point (Java's ``rayint`` / ``closest`` outputs).
"""

from __future__ import annotations

import math


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _clamp(v: float, hi: float) -> float:
    return 0.0 if v < 0.0 else hi if v > hi else v


def point_segment_sq(point, origin, direction, t_max: float):
    """Squared distance from ``point`` to the axis, and the parameter of the closest axis point."""
    dd = _dot(direction, direction)
    diff = _sub(point, origin)
    t = 0.0 if dd == 0.0 else _clamp(_dot(diff, direction) / dd, t_max)
    closest = (origin[0] + t * direction[0], origin[1] + t * direction[1], origin[2] + t * direction[2])
    d = _sub(point, closest)
    return _dot(d, d), t


def _pair_sq(o0, d0, s, o1, d1, u) -> float:
    p = (o0[0] + s * d0[0] - o1[0] - u * d1[0], o0[1] + s * d0[1] - o1[1] - u * d1[1],
         o0[2] + s * d0[2] - o1[2] - u * d1[2])
    return _dot(p, p)


def segment_segment_sq(origin, direction, t_max: float, a, b):
    """Squared distance between the axis and segment ``a``-``b``, and the axis parameter of the closest point.

    The exact minimum of the (convex) squared distance over the parameter rectangle: the free minimum
    when inside, else the best of the edges (one parameter clamped, the other solved and clamped).
    """
    d1 = _sub(b, a)
    aa, bb, cc = _dot(direction, direction), _dot(direction, d1), _dot(d1, d1)
    r = _sub(origin, a)
    dd, ee = _dot(direction, r), _dot(d1, r)
    det = aa * cc - bb * bb
    candidates = []
    if det > 1e-300 * max(aa * cc, 1e-300):
        s = (bb * ee - cc * dd) / det
        u = (aa * ee - bb * dd) / det
        if 0.0 <= s <= t_max and 0.0 <= u <= 1.0:
            return _pair_sq(origin, direction, s, a, d1, u), s
    # edges of the rectangle: u = 0, u = 1 (solve s), s = 0, s = t_max (solve u)
    for u in (0.0, 1.0):
        s = 0.0 if aa == 0.0 else _clamp((bb * u - dd) / aa, t_max)
        candidates.append((_pair_sq(origin, direction, s, a, d1, u), s))
    for s in (0.0, t_max) if math.isfinite(t_max) else (0.0,):
        u = 0.0 if cc == 0.0 else _clamp((bb * s + ee) / cc, 1.0)
        candidates.append((_pair_sq(origin, direction, s, a, d1, u), s))
    return min(candidates)
