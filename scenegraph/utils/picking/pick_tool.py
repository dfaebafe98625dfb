"""Java3D ``com.sun.j3d.utils.picking.PickTool``: picking from a BranchGroup or a Locale, by bounds or geometry.

``PickTool(BranchGroup | Locale)``; ``set_mode(BOUNDS | GEOMETRY | GEOMETRY_INTERSECT_INFO)``; a shape
(``set_shape_ray``, ``set_shape_segment``, ``set_shape_bounds``, ``set_shape_cylinder_ray`` ... or
``set_shape``); then ``pick_all``, ``pick_all_sorted``, ``pick_closest``, ``pick_any`` give PickResults
(or None when nothing is picked).

* BOUNDS: the core bounds pick (``BranchGroup.pickAll`` ...), sorted by the bounds distance.
* GEOMETRY: bounds first, then Java's ``Shape3D.intersect(path, shape[, dist])`` on each candidate:
  needs Geometry ALLOW_INTERSECT on each geometry of a live shape (CapabilityNotSetException); sorted by
  the closest primitive distance.
* GEOMETRY_INTERSECT_INFO: bounds first, then each PickResult's intersections; sorted by the closest one
  (which becomes intersection 0, as in Java).

Differences from Java3D: GEOMETRY ``pickAll`` returns only the shapes whose geometry is met (Java returns
an array as long as the bounds candidates, with stale entries at its end).
"""

from __future__ import annotations

from ..._naming import JavaNames
from ...core.scene_graph_object import describe
from ...exceptions import CapabilityNotSetException, IllegalArgumentException
from ...components.geometry import Geometry
from ...components.geometry_array import GeometryArray, IndexedGeometryArray
from ...nodes import _pick_geometry
from ...nodes._picking import quicksort_by_distance
from ...nodes.group import BranchGroup
from ...nodes.leaf import Shape3D
from ...nodes.pick_shapes import (PickBounds, PickConeRay, PickConeSegment, PickCylinderRay,
                                  PickCylinderSegment, PickPoint, PickRay, PickSegment, PickShape)
from ...nodes.universe import Locale
from ...math.vecmath import Point3d
from .pick_result import PickResult

__all__ = ["PickTool"]


class PickTool(JavaNames):
    """Java3D ``PickTool(BranchGroup)`` / ``PickTool(Locale)``."""

    BOUNDS = 0x200
    GEOMETRY = 0x100
    GEOMETRY_INTERSECT_INFO = 0x400
    INTERSECT_TEST = 0x1001
    INTERSECT_COORD = 0x1002
    INTERSECT_FULL = 0x1004

    def __init__(self, root) -> None:
        if not isinstance(root, (BranchGroup, Locale)):
            raise TypeError(f"{type(self).__name__} takes a BranchGroup or a Locale, got {type(root).__name__}")
        self._root = root
        self._mode = PickTool.BOUNDS
        self._shape: PickShape | None = None
        self._start = None
        self._user_shape = False

    # -- root, mode, shape -------------------------------------------------------------------------------
    def get_branch_group(self):
        """Java ``getBranchGroup()``: the root BranchGroup, or None for a Locale tool."""
        return self._root if isinstance(self._root, BranchGroup) else None

    def get_locale(self):
        """Java ``getLocale()``: the root Locale, or None for a BranchGroup tool."""
        return self._root if isinstance(self._root, Locale) else None

    def set_mode(self, mode: int) -> None:
        """Java ``setMode``: BOUNDS, GEOMETRY or GEOMETRY_INTERSECT_INFO (IllegalArgumentException otherwise)."""
        if mode not in (PickTool.BOUNDS, PickTool.GEOMETRY, PickTool.GEOMETRY_INTERSECT_INFO):
            raise IllegalArgumentException(
                f"{type(self).__name__}.setMode({mode!r}): the mode must be BOUNDS, GEOMETRY or GEOMETRY_INTERSECT_INFO")
        self._mode = mode

    def get_mode(self) -> int:
        return self._mode

    def _set(self, shape, start) -> None:
        self._shape, self._start, self._user_shape = shape, Point3d(*start) if start is not None else None, True

    def set_shape(self, pick_shape: PickShape | None, start_pt=None) -> None:
        """Java ``setShape(PickShape, Point3d startPt)``."""
        if pick_shape is not None and not isinstance(pick_shape, PickShape):
            raise TypeError(f"{type(self).__name__}.setShape takes a PickShape, got {type(pick_shape).__name__}")
        self._set(pick_shape, start_pt)
        self._user_shape = pick_shape is not None

    def set_shape_bounds(self, bounds, start_pt) -> None:
        """Java ``setShapeBounds(Bounds, Point3d startPt)``: a PickBounds."""
        self._set(PickBounds(bounds), start_pt)

    def set_shape_ray(self, start, direction) -> None:
        """Java ``setShapeRay(Point3d start, Vector3d dir)``."""
        self._set(PickRay(start, direction), start)

    def set_shape_segment(self, start, end) -> None:
        """Java ``setShapeSegment(Point3d start, Point3d end)``."""
        self._set(PickSegment(start, end), start)

    def set_shape_cylinder_ray(self, start, direction, radius: float) -> None:
        """Java ``setShapeCylinderRay(start, dir, radius)``."""
        self._set(PickCylinderRay(start, direction, radius), start)

    def set_shape_cylinder_segment(self, start, end, radius: float) -> None:
        """Java ``setShapeCylinderSegment(start, end, radius)``."""
        self._set(PickCylinderSegment(start, end, radius), start)

    def set_shape_cone_ray(self, start, direction, angle: float) -> None:
        """Java ``setShapeConeRay(start, dir, angle)``."""
        self._set(PickConeRay(start, direction, angle), start)

    def set_shape_cone_segment(self, start, end, angle: float) -> None:
        """Java ``setShapeConeSegment(start, end, angle)``."""
        self._set(PickConeSegment(start, end, angle), start)

    def get_pick_shape(self):
        """Java ``getPickShape()``."""
        return self._shape

    def get_start_position(self):
        """Java ``getStartPosition()``."""
        return self._start

    # -- capabilities ------------------------------------------------------------------------------------
    @staticmethod
    def set_capabilities(node, level: int) -> None:
        """Java ``setCapabilities(Node, level)``: the bits a Shape3D and its geometry need for picking at
        INTERSECT_TEST, INTERSECT_COORD or INTERSECT_FULL (IllegalArgumentException: "Improper level" /
        "Improper node type")."""
        if not isinstance(node, Shape3D):
            raise IllegalArgumentException(
                f"PickTool.setCapabilities({describe(node)}): improper node type (a Shape3D is needed)")
        if level not in (PickTool.INTERSECT_TEST, PickTool.INTERSECT_COORD, PickTool.INTERSECT_FULL):
            raise IllegalArgumentException(f"PickTool.setCapabilities({describe(node)}, {level!r}): improper level")
        if level != PickTool.INTERSECT_TEST:
            node.set_capability(Shape3D.ALLOW_GEOMETRY_READ)
        for i in range(node.num_geometries()):
            geometry = node.get_geometry(i)
            if isinstance(geometry, GeometryArray):
                _geometry_capabilities(geometry, level)

    # -- picking -----------------------------------------------------------------------------------------
    def _need_shape(self, what: str) -> PickShape:
        if self._shape is None:
            raise IllegalArgumentException(f"{type(self).__name__}.{what}: no pick shape set (call setShape...)")
        return self._shape

    def _candidates(self, what: str) -> list:
        paths = self._root.pick_all(self._need_shape(what))
        return [] if paths is None else paths

    def pick_all(self):
        """Java ``pickAll()``: every PickResult, or None."""
        return self._pick("pickAll")

    def pick_all_sorted(self):
        """Java ``pickAllSorted()``: every PickResult, closest first, or None."""
        return self._pick("pickAllSorted")

    def pick_closest(self):
        """Java ``pickClosest()``: the closest PickResult, or None."""
        return self._pick("pickClosest")

    def pick_any(self):
        """Java ``pickAny()``: one PickResult, or None."""
        return self._pick("pickAny")

    def _pick(self, what: str):
        shape = self._need_shape(what)
        if self._mode == PickTool.BOUNDS:
            found = getattr(self._root, {"pickAll": "pick_all", "pickAllSorted": "pick_all_sorted",
                                         "pickClosest": "pick_closest", "pickAny": "pick_any"}[what])(shape)
            if found is None:
                return None
            if isinstance(found, list):
                return [PickResult(p, shape) for p in found]
            return PickResult(found, shape)
        results, distances = [], []
        for path in self._candidates(what):
            result = PickResult(path, shape)
            if self._mode == PickTool.GEOMETRY:
                met, dist = shape3d_intersect(path.get_object(), path, shape)
            else:
                result.set_first_intersect_only(what == "pickAny")
                met = result.num_intersections() > 0
                dist = _closest_first(result) if met else None
            if met:
                if what == "pickAny":
                    return result
                results.append(result)
                distances.append(dist)
        if not results:
            return None
        if what == "pickAll":
            return results
        ordered = quicksort_by_distance(results, distances)
        return ordered[0] if what == "pickClosest" else ordered


def _closest_first(result) -> float:
    """Java ``pickGeomAllSortedIntersect``: swap the closest intersection to index 0; its distance."""
    found = result._generate()
    best = min(range(len(found)), key=lambda j: (found[j].get_distance(), j))
    found[0], found[best] = found[best], found[0]
    return found[0].get_distance()


def shape3d_intersect(shape: Shape3D, path, pick_shape: PickShape):
    """Java3D ``Shape3D.intersect(SceneGraphPath, PickShape, double[] dist)``: (met, closest distance).

    CapabilityNotSetException when the shape is live or compiled and a geometry lacks ALLOW_INTERSECT;
    IllegalArgumentException for a PickPoint.
    """
    if shape._live_count or shape._compiled:
        for g in shape._geometries:
            if g is not None and not g._caps >> Geometry.ALLOW_INTERSECT & 1:
                raise CapabilityNotSetException(
                    f"{describe(shape)}.intersect: its geometry {describe(g)} needs Geometry.ALLOW_INTERSECT")
    if isinstance(pick_shape, PickPoint):
        raise IllegalArgumentException(f"{describe(shape)}.intersect: a PickPoint has no geometry intersection")
    matrix = path.get_transform()._m
    best = None
    for g in shape._geometries:
        if _pick_geometry.pickable(g):
            for hit in _pick_geometry.intersect(_pick_geometry.primitives(g), matrix, pick_shape):
                best = hit.distance if best is None else min(best, hit.distance)
    return best is not None, best


def _geometry_capabilities(geometry, level: int) -> None:
    if level == PickTool.INTERSECT_FULL:
        for bit in (GeometryArray.ALLOW_COLOR_READ, GeometryArray.ALLOW_NORMAL_READ, GeometryArray.ALLOW_TEXCOORD_READ):
            geometry.set_capability(bit)
    if level in (PickTool.INTERSECT_FULL, PickTool.INTERSECT_COORD):
        for bit in (GeometryArray.ALLOW_COUNT_READ, GeometryArray.ALLOW_FORMAT_READ, GeometryArray.ALLOW_COORDINATE_READ):
            geometry.set_capability(bit)
    geometry.set_capability(Geometry.ALLOW_INTERSECT)
    if isinstance(geometry, IndexedGeometryArray):
        if level == PickTool.INTERSECT_FULL:
            for bit in (IndexedGeometryArray.ALLOW_COLOR_INDEX_READ, IndexedGeometryArray.ALLOW_NORMAL_INDEX_READ,
                        IndexedGeometryArray.ALLOW_TEXCOORD_INDEX_READ):
                geometry.set_capability(bit)
        if level in (PickTool.INTERSECT_FULL, PickTool.INTERSECT_COORD):
            geometry.set_capability(IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ)
