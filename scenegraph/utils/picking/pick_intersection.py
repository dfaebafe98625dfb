"""Java3D ``com.sun.j3d.utils.picking.PickIntersection``: one primitive of a picked geometry the pick shape met.

Holds the distance, the intersection point, the primitive's corners and the interpolation weights of
the point (barycentric coordinates for a triangle, the two corners' shares for a line); the point's
normal, colour and texture coordinate are the weighted sums of the corners' values, as Java's
``getPointNormal`` etc. compute them (not renormalised).

Differences from Java3D
-----------------------
* The weights are the barycentric coordinates of the triangle hit (for a quad: of the half hit, the
  fourth corner weighing 0); Java derives its weights from the primitive's coordinates another way.
* ``getPrimitiveColorIndices`` / ``NormalIndices`` / ``TexCoordIndices`` are not provided (the values
  are: ``getPrimitiveColors`` etc.).
"""

from __future__ import annotations

import numpy as np

from ..._naming import JavaNames
from ...math.transform3d import Transform3D
from ...math.vecmath import Color4f, Point3d, TexCoord3f, Vector3f

__all__ = ["PickIntersection"]


class PickIntersection(JavaNames):
    """One intersection of a :class:`PickResult` (made by picking, not by users)."""

    def __init__(self, result, geometry_index: int, data: dict, hit) -> None:
        self._result = result
        self._geom_index = geometry_index
        self._data = data
        self._hit = hit
        self._corners = data["corners"][hit.row]
        self._arrays = data.get("arrays")

    def __repr__(self) -> str:
        return (f"PickIntersection(distance={self._hit.distance!r}, point={tuple(self._hit.point)!r}, "
                f"vertices={tuple(self.get_primitive_vertex_indices())!r})")

    def to_string(self) -> str:
        return repr(self)

    # -- the hit -----------------------------------------------------------------------------------------
    def get_distance(self) -> float:
        """Java ``getDistance()``: from the pick shape's start, in virtual-world units."""
        return self._hit.distance

    def get_point_coordinates_vw(self) -> Point3d:
        """Java ``getPointCoordinatesVW()``: the intersection point in virtual-world coordinates."""
        return Point3d(*self._hit.point)

    def get_point_coordinates(self) -> Point3d:
        """Java ``getPointCoordinates()``: the intersection point in the geometry's local coordinates."""
        inverse = Transform3D(self._result._l2vw)
        inverse.invert()
        return Point3d(*inverse.transform_point(Point3d(*self._hit.point)))

    def get_geometry_array_index(self) -> int:
        """Java ``getGeometryArrayIndex()``: which of the shape's geometries (its index in PickResult)."""
        return self._geom_index

    def get_geometry_array(self):
        """Java ``getGeometryArray()``."""
        return self._result._geometries[self._geom_index]

    def geometry_is_indexed(self) -> bool:
        """Java ``geometryIsIndexed()``."""
        return bool(self._data["indexed"])

    # -- the primitive -----------------------------------------------------------------------------------
    def get_primitive_vertex_indices(self) -> list[int]:
        """Java ``getPrimitiveVertexIndices()``: the corners' vertex indices (index-array positions when indexed)."""
        return [int(i) for i in self._data["vertex_index"][self._corners]]

    def get_primitive_coordinate_indices(self) -> list[int]:
        """Java ``getPrimitiveCoordinateIndices()``: the corners' coordinate indices."""
        return [int(i) for i in self._data["coord_index"][self._corners]]

    def get_primitive_coordinates(self) -> list[Point3d]:
        """Java ``getPrimitiveCoordinates()``: the corners in local coordinates."""
        return [Point3d(*p) for p in self._data["coords"][self._corners]]

    def get_primitive_coordinates_vw(self) -> list[Point3d]:
        """Java ``getPrimitiveCoordinatesVW()``: the corners in virtual-world coordinates."""
        m = self._result._l2vw._m
        local = self._data["coords"][self._corners]
        return [Point3d(*p) for p in local @ m[:3, :3].T + m[:3, 3]]

    def _closest(self) -> int:
        corners = np.array([tuple(p) for p in self.get_primitive_coordinates_vw()])
        gaps = np.linalg.norm(corners - self._hit.point, axis=1)
        return int(np.argmin(gaps))  # first of equals, as Java's strict '<'

    def get_closest_vertex_index(self) -> int:
        """Java ``getClosestVertexIndex()``: which corner (0..k-1) of the primitive is closest to the point."""
        return self._closest()

    def get_closest_vertex_coordinates(self) -> Point3d:
        """Java ``getClosestVertexCoordinates()`` (local coordinates)."""
        return self.get_primitive_coordinates()[self._closest()]

    def get_closest_vertex_coordinates_vw(self) -> Point3d:
        """Java ``getClosestVertexCoordinatesVW()``."""
        return self.get_primitive_coordinates_vw()[self._closest()]

    def get_interp_weights(self) -> list[float]:
        """The corners' interpolation weights at the point (Java's package-private ``getInterpWeights``)."""
        return [float(w) for w in self._hit.weights]

    # -- interpolated attributes --------------------------------------------------------------------------
    _READ_BITS = {"normals": (4, "getNormals"), "colors": (2, "getColors"), "texcoords": (6, "getTextureCoordinates")}

    def _values(self, key: str, tset: int | None = None):
        bit, what = self._READ_BITS[key]  # GeometryArray.ALLOW_NORMAL_READ / _COLOR_ / _TEXCOORD_
        self.get_geometry_array()._check_cap(bit, f"{what} (PickIntersection)")
        arrays = self._result._arrays(self._geom_index)
        values = arrays[key] if tset is None else arrays["texcoords"]
        if tset is not None:
            values = values[tset] if 0 <= tset < len(values) else None
        return None if values is None else np.asarray(values, np.float64)[self._corners]

    def _interpolate(self, values):
        return np.asarray(self._hit.weights, np.float64) @ values

    def get_primitive_normals(self):
        """Java ``getPrimitiveNormals()``: the corners' normals, or None without normals."""
        values = self._values("normals")
        return None if values is None else [Vector3f(*v) for v in values]

    def get_point_normal(self):
        """Java ``getPointNormal()``: the weighted sum of the corners' normals, or None without normals."""
        values = self._values("normals")
        return None if values is None else Vector3f(*self._interpolate(values))

    def _rgba(self, values):
        if values.shape[1] == 3:
            values = np.concatenate([values, np.ones((len(values), 1))], axis=1)
        return values

    def get_primitive_colors(self):
        """Java ``getPrimitiveColors()``: the corners' colours as Color4f (alpha 1 for 3-component colours)."""
        values = self._values("colors")
        return None if values is None else [Color4f(*v) for v in self._rgba(values)]

    def get_point_color(self):
        """Java ``getPointColor()``: the weighted sum of the corners' colours (Color4f), or None."""
        values = self._values("colors")
        return None if values is None else Color4f(*self._interpolate(self._rgba(values)))

    def _tex3(self, values):
        out = np.zeros((len(values), 3))
        out[:, : min(3, values.shape[1])] = values[:, :3]
        return out

    def get_primitive_tex_coords(self, index: int):
        """Java ``getPrimitiveTexCoords(int set)``: the corners' texture coordinates (TexCoord3f), or None."""
        values = self._values("texcoords", index)
        return None if values is None else [TexCoord3f(*v) for v in self._tex3(values)]

    def get_point_texture_coordinate(self, index: int):
        """Java ``getPointTextureCoordinate(int set)``: the weighted sum of the corners' texture coordinates."""
        values = self._values("texcoords", index)
        return None if values is None else TexCoord3f(*self._interpolate(self._tex3(values)))

    distance = property(lambda self: self.get_distance(), doc="Read-only: get_distance().")
