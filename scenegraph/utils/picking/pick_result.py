"""Java3D ``com.sun.j3d.utils.picking.PickResult``: one picked Shape3D, its path and (on demand) the
primitives of its geometry that the pick shape meets.

``PickResult(path, pick_shape)`` or ``PickResult(node, local_to_vworld, pick_shape)``.  The geometry is
read through the public getters, so a live shape needs Shape3D ALLOW_GEOMETRY_READ and its geometry
arrays ALLOW_COUNT_READ, ALLOW_FORMAT_READ, ALLOW_COORDINATE_READ (and ALLOW_COORDINATE_INDEX_READ when
indexed), as :meth:`PickTool.set_capabilities` with INTERSECT_COORD sets them (CapabilityNotSetException
otherwise).  Intersections are computed once, at the first ``numIntersections``/``getIntersection``.

Differences from Java3D: Morph and CompressedGeometry are not supported (only Shape3Ds are picked).
"""

from __future__ import annotations

from ..._naming import JavaNames
from ...components.geometry_array import GeometryArray, IndexedGeometryArray
from ...core.scene_graph_object import describe
from ...math.transform3d import Transform3D
from ...nodes import _pick_geometry
from ...nodes.group import BranchGroup, Group
from ...nodes.leaf import Link, Shape3D
from ...nodes.pick_shapes import PickShape
from ...nodes.scene_graph_path import SceneGraphPath
from ...nodes.switch import Switch
from ...nodes.transform_group import TransformGroup
from ..geometry.primitive import Primitive
from .pick_intersection import PickIntersection

__all__ = ["PickResult"]


class PickResult(JavaNames):
    """Java3D ``PickResult``: ``(SceneGraphPath, PickShape)`` or ``(Node, Transform3D localToVworld, PickShape)``."""

    SHAPE3D = 0x1
    MORPH = 0x2
    PRIMITIVE = 0x4
    LINK = 0x8
    GROUP = 0x10
    TRANSFORM_GROUP = 0x20
    BRANCH_GROUP = 0x40
    SWITCH = 0x80

    def __init__(self, *args) -> None:
        if len(args) == 2 and isinstance(args[0], SceneGraphPath):
            path, shape = args
            node, l2vw = path.get_object(), path.get_transform()
        elif len(args) == 3:
            node, l2vw, shape = args
            path = None
            if not isinstance(l2vw, Transform3D):
                raise TypeError(f"PickResult(node, l2vw, shape): l2vw must be a Transform3D, got {type(l2vw).__name__}")
            l2vw = Transform3D(l2vw)
        else:
            raise TypeError("PickResult takes (SceneGraphPath, PickShape) or (Node, Transform3D, PickShape)")
        if not isinstance(shape, PickShape):
            raise TypeError(f"PickResult: the pick shape must be a PickShape, got {type(shape).__name__}")
        self._path, self._node, self._l2vw, self._shape = path, node, l2vw, shape
        self._first_only = False
        self._intersections: list | None = None
        self._data: dict = {}
        self._geometries = self._store_geometry(node)

    @staticmethod
    def _store_geometry(node) -> list:
        """Java ``storeGeometry``: the GeometryArrays of the picked Shape3D (ALLOW_GEOMETRY_READ when live)."""
        if not isinstance(node, Shape3D):
            return []
        geometries = [node.get_geometry(i) for i in range(node.num_geometries())]
        return [g for g in geometries if isinstance(g, GeometryArray)]

    # -- Java3D API ----------------------------------------------------------------------------------------
    def get_scene_graph_path(self):
        """Java ``getSceneGraphPath()`` (None for a result made from a node)."""
        return self._path

    def get_local_to_vworld(self) -> Transform3D:
        """Java ``getLocalToVworld()``."""
        return Transform3D(self._l2vw)

    def get_object(self):
        """Java ``getObject()``: the picked node (the path's terminal node)."""
        return self._node

    def get_pick_shape(self) -> PickShape:
        """Java ``getPickShape()``."""
        return self._shape

    def get_geometry_array(self):
        """Java ``getGeometryArray()``: the first GeometryArray, or None."""
        return self._geometries[0] if self._geometries else None

    def get_geometry_arrays(self) -> list:
        """Java ``getGeometryArrays()``."""
        return list(self._geometries)

    def num_geometry_arrays(self) -> int:
        """Java ``numGeometryArrays()``."""
        return len(self._geometries)

    def set_first_intersect_only(self, flag: bool) -> None:
        """Java ``setFirstIntersectOnly``: stop at the first primitive met (default false)."""
        self._first_only = bool(flag)

    def get_first_pick_enable(self) -> bool:
        """Java ``getFirstPickEnable()``."""
        return self._first_only

    def get_node(self, flags: int):
        """Java ``getNode(int flags)``: the picked Shape3D if SHAPE3D is asked, else the lowest node of the
        path of a kind in ``flags`` (PRIMITIVE, LINK, SWITCH, TRANSFORM_GROUP, BRANCH_GROUP, GROUP), or None."""
        if isinstance(self._node, Shape3D) and flags & PickResult.SHAPE3D:
            return self._node
        if self._path is None:
            return None
        for j in range(self._path.node_count() - 1, -1, -1):
            node = self._path.get_node(j)
            if isinstance(node, Primitive) and flags & PickResult.PRIMITIVE:
                return node
            if isinstance(node, Link) and flags & PickResult.LINK:
                return node
            if isinstance(node, Switch) and flags & PickResult.SWITCH:
                return node
            if isinstance(node, TransformGroup) and flags & PickResult.TRANSFORM_GROUP:
                return node
            if isinstance(node, BranchGroup) and flags & PickResult.BRANCH_GROUP:
                return node
            if isinstance(node, Group) and flags & PickResult.GROUP:
                return node
        return None

    def num_intersections(self) -> int:
        """Java ``numIntersections()``: how many primitives the pick shape meets (computed once)."""
        return len(self._generate())

    def get_intersection(self, index: int) -> PickIntersection:
        """Java ``getIntersection(int)``."""
        found = self._generate()
        if not 0 <= index < len(found):
            raise IndexError(f"PickResult.getIntersection({index}): {len(found)} intersections")
        return found[index]

    def get_closest_intersection(self, point):
        """Java ``getClosestIntersection(Point3d)``: the intersection whose VW point is closest to ``point``."""
        best, best_d = None, float("inf")
        x, y, z = (float(v) for v in point)
        for inter in self._generate():
            px, py, pz = inter._hit.point
            d = ((px - x) ** 2 + (py - y) ** 2 + (pz - z) ** 2) ** 0.5
            if d < best_d:
                best, best_d = inter, d
        return best

    # -- internals -----------------------------------------------------------------------------------------
    def _primitives(self, index: int) -> dict:
        data = self._data.get(index)
        if data is None:
            geometry = self._geometries[index]
            for bit, what in ((GeometryArray.ALLOW_COUNT_READ, "getVertexCount"),
                              (GeometryArray.ALLOW_FORMAT_READ, "getVertexFormat"),
                              (GeometryArray.ALLOW_COORDINATE_READ, "getCoordinates")):
                geometry._check_cap(bit, f"{what} (picking {describe(self._node)})")
            if isinstance(geometry, IndexedGeometryArray):
                geometry._check_cap(IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ,
                                    f"getCoordinateIndices (picking {describe(self._node)})")
            data = self._data[index] = _pick_geometry.primitives(geometry)
        return data

    def _arrays(self, index: int) -> dict:
        data = self._primitives(index)
        if "arrays" not in data:
            data["arrays"] = self._geometries[index]._expanded()
        return data["arrays"]

    def _generate(self) -> list:
        """Java ``generateIntersections``: every primitive met, geometry by geometry."""
        if self._intersections is None:
            found = []
            for i in range(len(self._geometries)):
                data = self._primitives(i)
                hits = _pick_geometry.intersect(data, self._l2vw._m, self._shape, self._first_only)
                found.extend(PickIntersection(self, i, data, hit) for hit in hits)
                if self._first_only and found:
                    break
            self._intersections = found
        return self._intersections

    def __repr__(self) -> str:
        return f"PickResult(object={describe(self._node)}, intersections={self._intersections and len(self._intersections)})"
