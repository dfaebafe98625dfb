"""Geometry + ResolvedAppearance -> one ``pyrender.Mesh`` (unlit, for ``RenderFlags.FLAT``).

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

Rules (FACTS §2.3, §14)
    * Polygon classes -> GLTF TRIANGLES, line classes -> LINES, point classes
      -> POINTS, indexed by the geometry's ``_triangles()`` / ``_segments()`` /
      ``_points()``.
    * With ``RenderFlags.FLAT`` the output is ``baseColorFactor × vertex
      colour``.  Per-vertex colours (when present and
      ``appearance.use_vertex_colors``) go to ``COLOR_0`` (COLOR_3 gets alpha 1)
      and the base colour stays white; otherwise the base colour is the
      appearance colour.  The base alpha is ``1 - transparency`` in both cases,
      and a transparency > 0 selects ``alphaMode="BLEND"``.
    * ``cull``: CULL_NONE -> ``doubleSided=True``; CULL_BACK -> one-sided;
      CULL_FRONT -> the triangle winding is reversed and back faces culled,
      which culls the original front faces (exact for unlit drawing, where
      winding matters only for culling).
    * ``polygon_mode``: LINE -> ``wireframe=True``; POINT -> the triangles'
      vertices drawn as GLTF POINTS.

Differences from Java3D
    * POLYGON_POINT draws every vertex used by a triangle: culling does not
      remove the points of back faces.
    * Line widths other than 1 depend on the driver's wide-line support.
"""

from __future__ import annotations

import numpy as np

from ..render_data import ResolvedAppearance
from .platform import choose_platform

choose_platform()  # before pyrender imports OpenGL

import pyrender  # noqa: E402

__all__ = ["build_mesh"]

_POINTS, _LINES, _TRIANGLES = 0, 1, 4
_CULL_NONE, _CULL_FRONT = 0, 2
_POLYGON_POINT, _POLYGON_LINE = 0, 1


def _topology(geometry, appearance: ResolvedAppearance) -> tuple[int, np.ndarray]:
    """(GLTF mode, indices) for ``geometry`` drawn with ``appearance``."""
    kind = geometry._equivalence
    if kind == "point":
        return _POINTS, np.asarray(geometry._points(), np.int64)
    if kind == "line":
        return _LINES, np.asarray(geometry._segments(), np.int64).reshape(-1, 2)
    tris = np.asarray(geometry._triangles(), np.int64).reshape(-1, 3)
    if appearance.polygon_mode == _POLYGON_POINT:
        return _POINTS, np.unique(tris)
    if appearance.cull == _CULL_FRONT:
        tris = tris[:, ::-1]
    return _TRIANGLES, tris


def build_mesh(geometry, appearance: ResolvedAppearance):
    """Build the pyrender Mesh drawing ``geometry`` with ``appearance``.

    Parameters
    ----------
    geometry : GeometryArray
        Any geometry class with ``_expanded()`` and ``_triangles()`` /
        ``_segments()`` / ``_points()``.
    appearance : ResolvedAppearance
        The unlit drawing state.

    Returns
    -------
    pyrender.Mesh or None
        None when there is nothing to draw (no vertices or no primitives).
    """
    data = geometry._expanded()
    coords = data["coords"]
    if coords is None or len(coords) == 0:
        return None
    mode, indices = _topology(geometry, appearance)
    if indices.size == 0:
        return None
    alpha = 1.0 - float(appearance.transparency)
    colors = data["colors"] if appearance.use_vertex_colors else None
    base = (1.0, 1.0, 1.0) if colors is not None else tuple(float(c) for c in appearance.color)
    material = pyrender.MetallicRoughnessMaterial(
        baseColorFactor=(*base, alpha),
        metallicFactor=0.0,
        doubleSided=appearance.cull == _CULL_NONE,
        wireframe=mode == _TRIANGLES and appearance.polygon_mode == _POLYGON_LINE,
        alphaMode="BLEND" if alpha < 1.0 else "OPAQUE",
    )
    if colors is not None:
        colors = np.asarray(colors, np.float32)
        if colors.shape[1] == 3:
            colors = np.column_stack((colors, np.ones(len(colors), np.float32)))
    prim = pyrender.Primitive(
        positions=np.asarray(coords, np.float32), color_0=colors, indices=indices, mode=mode,
        material=material,
    )
    prim.sg_point_size = float(appearance.point_size)
    prim.sg_line_width = float(appearance.line_width)
    return pyrender.Mesh([prim])
