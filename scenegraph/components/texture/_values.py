"""Float32 tuples and (lod, value) pairs: the values the texture components take and hand back.

Java3D stores colours, planes and function points as ``float``; these helpers round to float32,
accept a vecmath tuple or any sequence, and fill Java's out-parameters.
"""

from __future__ import annotations

import numpy as np

from ...exceptions import IllegalStateException
from ...math.vecmath import Point2f, to_floats
from ...core._accessors import jfloat
from ...core.scene_graph_object import describe


def _f32(values) -> tuple:
    return tuple(float(np.float32(v)) for v in values)


def _four(obj, what: str, args, noun: str = "a Color4f") -> tuple:
    """Four floats from ``(tuple4)`` or ``(a, b, c, d)``, rounded to float32."""
    label = f"{describe(obj)}: {what}"
    if len(args) == 1:
        values = to_floats(args[0], 4, label)
    elif len(args) == 4:
        values = to_floats(args, 4, label)
    else:
        raise TypeError(
            f"{label} takes {noun} (or any 4 numbers as one sequence) or 4 floats, got {len(args)} arguments"
        )
    return _f32(values)


def _fill(target, values, new):
    """Copy ``values`` into ``target`` (a vecmath tuple, list or array) or into a new ``new``."""
    if target is None:
        return new(values)
    new(values).get(target)
    return target


def _pairs(obj, what: str, args) -> tuple:
    """(lod[], pts[]) or (Point2f[]) -> tuple of (lod, value) float pairs."""
    if len(args) == 2:
        lod, pts = args
        if lod is None and pts is None:
            return ()
        if lod is None or pts is None or len(lod) != len(pts):
            raise IllegalStateException(
                f"{describe(obj)}: {what}: the lod and pts arrays must both be null or have the same length"
            )
        return tuple((jfloat(obj, what, a), jfloat(obj, what, b)) for a, b in zip(lod, pts))
    if len(args) == 1:
        if args[0] is None:
            return ()
        return tuple(_f32(to_floats(p, 2, f"{describe(obj)}: {what}")) for p in args[0])
    raise TypeError(f"{describe(obj)}: {what} takes (lod[], pts[]) or (Point2f[]), got {len(args)} arguments")


def _get_pairs(pairs: tuple, args):
    if not args:
        return [tuple(p) for p in pairs]
    if len(args) == 2:
        lod, pts = args
        for i, (a, b) in enumerate(pairs):
            lod[i], pts[i] = a, b
        return lod, pts
    if len(args) == 1:
        out = args[0]
        for i, p in enumerate(pairs):
            if out[i] is None:
                out[i] = Point2f(p)
            else:
                Point2f(p).get(out[i])
        return out
    raise TypeError(f"takes (), (lod[], pts[]) or (Point2f[]), got {len(args)} arguments")
