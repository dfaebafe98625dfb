"""Geometry: the abstract base of everything a Shape3D draws."""

from __future__ import annotations

import weakref

from ..bounds._bounds import BoundingBox
from ..core.scene_graph_object import NodeComponent

__all__ = ["Geometry"]


class Geometry(NodeComponent):
    """Java3D ``Geometry`` (abstract): GeometryArray and friends derive from it.

    A Geometry may be shared by many Shape3Ds.  Subclasses implement
    ``_compute_bounds()`` (a BoundingBox in the geometry's coordinates, or
    None when there is nothing to bound) and call ``_geometry_changed()`` after
    any change of vertex data, so the bounds of every Shape3D using it are
    recomputed and renderers see a new ``revision``.

    ``_equivalence`` names the class of geometry ("point", "line", "polygon",
    "raster", "text3d", "compressed"); one Shape3D holds geometries of one class only.
    """

    ALLOW_INTERSECT = 18
    _READ_CAPS = (18,)
    _equivalence: str | None = None

    def __init__(self) -> None:
        if type(self) is Geometry:
            raise TypeError("Geometry is abstract: use a concrete geometry class (TriangleArray, ...)")
        super().__init__()
        self._shapes = weakref.WeakSet()
        self._bbox: BoundingBox | None = None
        self._bbox_valid = False

    def _compute_bounds(self) -> BoundingBox | None:
        raise NotImplementedError(f"{type(self).__name__} must implement _compute_bounds()")

    def _bounding_box(self) -> BoundingBox | None:
        """Cached ``_compute_bounds()``."""
        if not self._bbox_valid:
            self._bbox = self._compute_bounds()
            self._bbox_valid = True
        return self._bbox

    def _geometry_changed(self) -> None:
        """Call after changing vertex data: bumps the revision, re-bounds every user."""
        self._changed()
        self._bbox_valid = False
        for shape in list(self._shapes):
            shape._invalidate_bounds()
