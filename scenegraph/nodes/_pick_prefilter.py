"""A vectorised, conservative first pass for bounds picking: the shapes whose world bounds surely miss.

Each shape's world bounds (as Java3D transforms them: a sphere's radius times the largest axis scale, a
box as the axis-aligned box of its transformed corners) is enclosed in a sphere, and all the spheres are tested
against the pick shape at once with numpy.  A shape is dropped only when its enclosing sphere misses:

* rays, segments, cylinders: the distance from the centre to the axis exceeds radius + cylinder radius;
* cones (rays and segments alike): the centre lies outside the infinite cone widened by the sphere's
  angular radius (``asin(r / |v|)``);
* other shapes (PickBounds, PickPoint) and polytope or infinite bounds: nothing is dropped.

Java3D's exact tests (run on the survivors) accept only regions that really meet the shape's volume, so
dropping what its enclosing sphere misses changes no answer.
"""

from __future__ import annotations

import numpy as np

from .node import _local_bounds
from .pick_shapes import PickCone, PickCylinder, PickRay, PickSegment, _Axis

__all__ = ["maybe_hit"]

_SLACK = 1e-9


def _spheres(targets):
    """Local (centres (n, 3), sphere radii (n,), box half extents (n, 3), exact (n,) bool: test exactly)."""
    rows, exact = [], []
    for target in targets:
        b = _local_bounds(target[1])
        if b is None or b._empty or b._infinite:
            rows.append((0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
            exact.append(True)
        elif hasattr(b, "_r"):
            rows.append((b._cx, b._cy, b._cz, b._r, 0.0, 0.0, 0.0))
            exact.append(False)
        elif hasattr(b, "_lx"):
            hx, hy, hz = (b._ux - b._lx) * 0.5, (b._uy - b._ly) * 0.5, (b._uz - b._lz) * 0.5
            rows.append((b._lx + hx, b._ly + hy, b._lz + hz, 0.0, hx, hy, hz))
            exact.append(False)
        else:
            rows.append((0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
            exact.append(True)
    table = np.array(rows, np.float64)
    return table[:, :3], table[:, 3], table[:, 4:], np.array(exact, bool)


def maybe_hit(targets: list, pick_shape) -> np.ndarray:
    """Per target ``(locale, shape, nodes, matrix)``: False where the shape's world bounds surely miss."""
    if not targets or not isinstance(pick_shape, (PickRay, PickSegment, _Axis)):
        return np.ones(len(targets), bool)
    centres, radii, halves, exact = _spheres(targets)
    mats = np.stack([t[3] for t in targets])
    world = np.einsum("nij,nj->ni", mats[:, :3, :3], centres) + mats[:, :3, 3]
    # a sphere: radius times Transform3D.getDistanceScale; a box: Java's world box is the axis-aligned box of
    # its transformed corners, centre +- |M| h, enclosed by the sphere of radius |(|M| h)|
    scale = np.sqrt(np.einsum("nij,nij->nj", mats[:, :3, :3], mats[:, :3, :3]).max(axis=1))
    box_half = np.einsum("nij,nj->ni", np.abs(mats[:, :3, :3]), halves)
    r = radii * scale + np.linalg.norm(box_half, axis=1)
    if isinstance(pick_shape, PickRay):
        origin, d, t_max = np.array(pick_shape._origin), np.array(pick_shape._direction), np.inf
    elif isinstance(pick_shape, PickSegment):
        origin = np.array(pick_shape._start_pt)
        d, t_max = np.array(pick_shape._end) - origin, 1.0
    else:
        origin, d, t_max = np.array(pick_shape._origin), np.array(pick_shape._direction), pick_shape._axis_extent()
    dd = float(d @ d)
    v = world - origin
    if dd == 0.0:
        return np.ones(len(targets), bool)
    if isinstance(pick_shape, PickCone):
        vn = np.linalg.norm(v, axis=1)
        inside = vn <= r
        cos_a = np.clip((v @ d) / np.where(inside, 1.0, vn * np.sqrt(dd)), -1.0, 1.0)
        widen = np.arcsin(np.clip(r / np.where(inside, 1.0, vn), 0.0, 1.0))
        ok = inside | (np.arccos(cos_a) - widen <= abs(pick_shape._spread) + _SLACK)
        return ok | exact
    t = np.clip((v @ d) / dd, 0.0, t_max)
    gap = np.linalg.norm(v - t[:, None] * d, axis=1)
    extra = pick_shape._radius if isinstance(pick_shape, PickCylinder) else 0.0
    return (gap <= r + extra + _SLACK * (1.0 + r)) | exact
