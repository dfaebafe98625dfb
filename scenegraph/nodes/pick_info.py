"""Java3D 1.4 ``PickInfo`` and the ``pickAll / pickAllSorted / pickClosest / pickAny(mode, flags, PickShape)``
forms of ``BranchGroup`` and ``Locale`` (``PickInfo.pick``, ``BranchGroupRetained``, ``Shape3DRetained.intersect``,
``GeometryRetained.storeInterestData``).

The candidates are the bounds hits of :mod:`._picking` (same walk, same order); ``PICK_GEOMETRY`` then keeps
those whose geometry meets the shape, tested by :mod:`._pick_geometry`.  A PickInfo holds what ``flags``
asked for and None elsewhere.

Java3D's rules, kept: the argument checks of ``validateModeFlagAndPickShape``; ``PICK_GEOMETRY`` needs, on
each candidate, Shape3D ALLOW_GEOMETRY_READ and on each of its geometries ALLOW_INTERSECT, and on a
GeometryArray ALLOW_COORDINATE_READ, ALLOW_COUNT_READ, ALLOW_FORMAT_READ (plus ALLOW_COORDINATE_INDEX_READ
when indexed), whatever the flags (CapabilityNotSetException; candidates are checked last first, as Java
walks them); no flag out of the seven gives no PickInfo, so the pick returns None; the sorted forms of
``PICK_GEOMETRY`` add CLOSEST_DISTANCE (``getClosestDistance`` is then filled) and sort by it, those of
``PICK_BOUNDS`` sort by the bounds distance as ``pickAllSorted(PickShape)`` does; the closest intersection
point and each IntersectionInfo's point are in the shape's local coordinates, the closest distance is the
virtual-world distance from the pick shape's start to that point; IntersectionInfo vertex indices are
coordinate indices (``indexCoord[i]`` for indexed geometry), ALL_GEOM_INFO lists are sorted by distance.

Differences from Java3D
-----------------------
* ``getClosestDistance()`` is None when not filled (Java: 0.0; its javadoc says NaN) and
  ``getIntersectionInfos()`` None without a geometry-info flag (Java: an empty array; its javadoc says null).
* ``IntersectionInfo.getDistance()`` is the virtual-world distance along the shape (Java: the parameter along
  the shape taken to local coordinates, which for a PickSegment is a fraction of it).
* CLOSEST_GEOM_INFO holds the closest primitive of all geometries (Java: of the last geometry hit); each
  IntersectionInfo has its own point and index array (Java shares one of each among them).
* ``pickAny(PICK_GEOMETRY, ...)`` returns the first candidate whose geometry is hit (Java tests only the
  first bounds candidate and returns null when its geometry misses).
* Only GeometryArrays and Text3D are intersected (Java also CompressedGeometry; a Raster never, in Java
  either: ``RasterRetained.intersect`` returns false) and no Morph; a sorted
  ``PICK_GEOMETRY`` pick with a PickBounds gives every hit distance 0 (walk order).
"""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames
from ..components.geometry import Geometry
from ..components.geometry_array import GeometryArray, IndexedGeometryArray
from ..core.scene_graph_object import describe
from ..exceptions import CapabilityNotSetException, IllegalArgumentException
from ..math import Point3d
from ..math.transform3d import Transform3D
from . import _pick_geometry
from . import group as _group
from ._picking import _check_shape, bounds_distances, bounds_hits, check_live, path_of, sort_by_distance
from .leaf import Shape3D
from .pick_shapes import PickBounds, PickPoint
from .universe import Locale

__all__ = ["PickInfo"]


class PickInfo(JavaNames):
    """Java3D ``PickInfo``: what a ``pickAll / pickAllSorted / pickClosest / pickAny(mode, flags, shape)``
    computed for one picked Shape3D.  Made by the picks only; each getter returns None unless ``flags``
    asked for it."""

    PICK_BOUNDS = 1
    PICK_GEOMETRY = 2
    SCENEGRAPHPATH = 0x01
    NODE = 0x02
    LOCAL_TO_VWORLD = 0x04
    CLOSEST_INTERSECTION_POINT = 0x08
    CLOSEST_DISTANCE = 0x10
    CLOSEST_GEOM_INFO = 0x20
    ALL_GEOM_INFO = 0x40

    class IntersectionInfo(JavaNames):
        """Java3D ``PickInfo.IntersectionInfo``: one primitive met, in one geometry of the picked node."""

        def __init__(self, geometry_index: int, geometry, point: Point3d, distance: float, vertex_indices) -> None:
            self._geometry_index = geometry_index
            self._geometry = geometry
            self._point = point
            self._distance = distance
            self._vertex_indices = list(vertex_indices)

        def get_geometry_index(self) -> int:
            """The index of the intersected geometry in the picked Shape3D."""
            return self._geometry_index

        def get_geometry(self):
            """The intersected Geometry (a reference, as Java)."""
            return self._geometry

        def get_intersection_point(self) -> Point3d:
            """The intersection point, in the picked node's local coordinates."""
            return self._point

        def get_distance(self) -> float:
            """The distance from the pick shape's start to the intersection (virtual world)."""
            return self._distance

        def get_vertex_indices(self) -> list:
            """The coordinate indices of the intersected primitive's vertices."""
            return self._vertex_indices

        def __repr__(self) -> str:
            return (f"PickInfo.IntersectionInfo(geometry {self._geometry_index}, vertices {self._vertex_indices}, "
                    f"distance {self._distance})")

    def __init__(self) -> None:
        self._path = None
        self._node = None
        self._l2vw = None
        self._point = None
        self._distance = None
        self._infos = None

    def get_scene_graph_path(self):
        """The SceneGraphPath of the picked node, or None without SCENEGRAPHPATH."""
        return self._path

    def get_node(self):
        """The picked Shape3D, or None without NODE."""
        return self._node

    def get_local_to_vworld(self) -> Transform3D | None:
        """A copy of the picked node's local-to-vworld transform, or None without LOCAL_TO_VWORLD."""
        return self._l2vw

    def get_local_to_v_world(self) -> Transform3D | None:
        """Java3D's spelling ``getLocalToVWorld``: :meth:`get_local_to_vworld`."""
        return self.get_local_to_vworld()

    def get_closest_intersection_point(self) -> Point3d | None:
        """The closest intersection point (local coordinates), or None without CLOSEST_INTERSECTION_POINT."""
        return self._point

    def get_closest_distance(self) -> float | None:
        """The distance from the pick shape's start to the closest intersection, or None when not computed
        (filled by CLOSEST_DISTANCE, and always by the sorted forms with PICK_GEOMETRY)."""
        return self._distance

    def get_intersection_infos(self) -> list | None:
        """One IntersectionInfo (CLOSEST_GEOM_INFO) or all of them, closest first (ALL_GEOM_INFO), else None."""
        return self._infos

    def __repr__(self) -> str:
        node = self._node if self._node is not None else (self._path.get_object() if self._path else None)
        return f"PickInfo({describe(node) if node is not None else '-'}, distance {self._distance})"


_ALL_FLAGS = 0x7F
_GEOM_FLAGS = (PickInfo.CLOSEST_INTERSECTION_POINT | PickInfo.CLOSEST_DISTANCE | PickInfo.CLOSEST_GEOM_INFO
               | PickInfo.ALL_GEOM_INFO)


def _validate(root, what: str, mode, flags, pick_shape) -> None:
    """Java ``validateModeFlagAndPickShape`` (of BranchGroup and Locale), in its order."""
    owner = "Locale" if isinstance(root, Locale) else describe(root)
    for name, value in (("mode", mode), ("flags", flags)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{owner}.{what}(mode, flags, pickShape): {name} must be an int, got {value!r}")
    _check_shape(root, pick_shape, what)
    check_live(root, what)
    call = f"{owner}.{what}(mode={mode}, flags={flags:#x}, {type(pick_shape).__name__})"
    if mode not in (PickInfo.PICK_BOUNDS, PickInfo.PICK_GEOMETRY):
        raise IllegalArgumentException(f"{call}: mode must be PickInfo.PICK_BOUNDS or PickInfo.PICK_GEOMETRY")
    if isinstance(pick_shape, PickPoint) and mode == PickInfo.PICK_GEOMETRY:
        raise IllegalArgumentException(f"{call}: a PickPoint cannot pick with PICK_GEOMETRY")
    if flags & PickInfo.CLOSEST_GEOM_INFO and flags & PickInfo.ALL_GEOM_INFO:
        raise IllegalArgumentException(f"{call}: CLOSEST_GEOM_INFO and ALL_GEOM_INFO exclude each other")
    if mode == PickInfo.PICK_BOUNDS and flags & _GEOM_FLAGS:
        raise IllegalArgumentException(
            f"{call}: PICK_BOUNDS gives no CLOSEST_INTERSECTION_POINT, CLOSEST_DISTANCE, CLOSEST_GEOM_INFO "
            "or ALL_GEOM_INFO")
    if isinstance(pick_shape, PickBounds) and flags & _GEOM_FLAGS:
        raise IllegalArgumentException(
            f"{call}: a PickBounds gives no CLOSEST_INTERSECTION_POINT, CLOSEST_DISTANCE, CLOSEST_GEOM_INFO "
            "or ALL_GEOM_INFO")


def _check_capabilities(shape, call: str) -> None:
    """The bits Java3D's ``PickInfo.pick`` wants on a PICK_GEOMETRY candidate (CapabilityNotSetException)."""
    if not shape._caps >> Shape3D.ALLOW_GEOMETRY_READ & 1:
        raise CapabilityNotSetException(f"{call}: {describe(shape)} needs Shape3D.ALLOW_GEOMETRY_READ")
    for g in shape._geometries:
        if g is None:
            continue
        need = [("Geometry.ALLOW_INTERSECT", Geometry.ALLOW_INTERSECT)]
        if isinstance(g, GeometryArray):
            need += [("GeometryArray.ALLOW_COORDINATE_READ", GeometryArray.ALLOW_COORDINATE_READ),
                     ("GeometryArray.ALLOW_COUNT_READ", GeometryArray.ALLOW_COUNT_READ),
                     ("GeometryArray.ALLOW_FORMAT_READ", GeometryArray.ALLOW_FORMAT_READ)]
        if isinstance(g, IndexedGeometryArray):
            need.append(("IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ",
                         IndexedGeometryArray.ALLOW_COORDINATE_INDEX_READ))
        for name, bit in need:
            if not g._caps >> bit & 1:
                raise CapabilityNotSetException(f"{call}: {describe(g)} of {describe(shape)} needs {name}")


def _geometry_hit(shape, matrix, pick_shape, flags):
    """Shape3DRetained.intersect: None on a miss, else (closest local point, closest distance, infos)."""
    detail = bool(flags & _GEOM_FLAGS)
    start = np.array(pick_shape._start())
    inverse = np.linalg.inv(matrix) if detail else None
    best, infos = None, []
    for index, g in enumerate(shape._geometries):
        if not _pick_geometry.pickable(g):
            continue
        data = _pick_geometry.primitives(g)
        hits = _pick_geometry.intersect(data, matrix, pick_shape, first_only=not detail)
        if hits and not detail:
            return None, None, []
        mine = []
        for hit in hits:
            local = Point3d(*(float(c) for c in inverse[:3, :3] @ hit.point + inverse[:3, 3]))
            vertices = [int(v) for v in data["coord_index"][data["corners"][hit.row]]]
            mine.append(PickInfo.IntersectionInfo(index, g, local, hit.distance, vertices))
        if hits:  # Java: each geometry's closest primitive, then the closest of those from the shape's start
            k = min(range(len(hits)), key=lambda j: hits[j].distance)
            dist = 0.0 if isinstance(pick_shape, PickBounds) else float(np.linalg.norm(hits[k].point - start))
            if best is None or dist < best[1]:
                best = (mine[k].get_intersection_point(), dist)
        infos += mine
    if best is None:
        return None
    return Point3d(best[0]), best[1], infos


def _info(hit, flags, geometry=None):
    """One PickInfo for a candidate, filled as ``flags`` ask (Java ``getPickInfos`` and ``intersect``)."""
    locale, shape, nodes, matrix, _ = hit
    info = PickInfo()
    if flags & PickInfo.SCENEGRAPHPATH:
        info._path = path_of(locale, shape, nodes, matrix)
    if flags & PickInfo.NODE:
        info._node = shape
    if flags & PickInfo.LOCAL_TO_VWORLD:
        info._l2vw = Transform3D(matrix)
    if geometry is not None:
        point, distance, infos = geometry
        if flags & PickInfo.CLOSEST_INTERSECTION_POINT:
            info._point = point
        if flags & PickInfo.CLOSEST_DISTANCE:
            info._distance = distance
        if flags & PickInfo.ALL_GEOM_INFO:
            info._infos = sort_by_distance(infos, [i.get_distance() for i in infos])
        elif flags & PickInfo.CLOSEST_GEOM_INFO:
            info._infos = sort_by_distance(infos, [i.get_distance() for i in infos])[:1]
    return info


def pick_info(root, what: str, mode, flags, pick_shape):
    """``root.<what>(mode, flags, pick_shape)`` for a BranchGroup or a Locale: PickInfo(s) or None."""
    _validate(root, what, mode, flags, pick_shape)
    flags = int(flags)
    sorted_pick = what in ("pickAllSorted", "pickClosest")
    if mode == PickInfo.PICK_GEOMETRY and sorted_pick:
        flags |= PickInfo.CLOSEST_DISTANCE  # Java: "Need to have closestDistance set"
    if not flags & _ALL_FLAGS:
        return None  # Java creates no PickInfo without a flag
    owner = "Locale" if isinstance(root, Locale) else describe(root)
    call = f"{owner}.{what}(PICK_GEOMETRY)"
    hits = bounds_hits(root, what, pick_shape)
    if mode == PickInfo.PICK_BOUNDS:
        if what == "pickAny":
            first = next(hits, None)
            return None if first is None else _info(first, flags)
        hits = list(hits)
        if sorted_pick:
            hits = sort_by_distance(hits, bounds_distances(hits, pick_shape))
        infos = [_info(hit, flags) for hit in hits]
    elif what == "pickAny":
        for hit in hits:
            _check_capabilities(hit[1], call)
            geometry = _geometry_hit(hit[1], hit[3], pick_shape, flags)
            if geometry is not None:
                return _info(hit, flags, geometry)
        return None
    else:
        infos = []
        for hit in reversed(list(hits)):  # Java: "Order is impt. Need to do in reverse order."
            _check_capabilities(hit[1], call)
            geometry = _geometry_hit(hit[1], hit[3], pick_shape, flags)
            if geometry is not None:
                infos.append(_info(hit, flags, geometry))
        infos.reverse()
        if sorted_pick:
            infos = sort_by_distance(infos, [i.get_closest_distance() for i in infos])
    if not infos:
        return None
    return infos[0] if what == "pickClosest" else infos


# The BranchGroup / Locale methods reach this through _picking.pick (group.py sits below this module).
_group._PICKING["pick_info"] = pick_info
