"""GeomBuffer: Java3D's package-private OpenGL-style geometry builder (``GeomBuffer.java``).

The primitives describe their surfaces the way Java3D's utilities do: a
sequence of ``begin(prim) ... normal3d/tex_coord2d/vertex3d ... end()`` calls,
and :meth:`GeomBuffer.get_geom` turns what was recorded into the GeometryArray
Java3D builds from it, vertex for vertex:

* ``QUAD_STRIP`` and ``TRIANGLE_STRIP`` -> one :class:`TriangleStripArray`, one strip
  per ``begin``/``end`` pair, vertices in the order given (``processQuadStrips``);
* ``TRIANGLE_FAN`` -> :class:`TriangleFanArray` (``processTriangleFan``);
* ``QUADS`` -> :class:`QuadArray`, ``TRIANGLES`` -> :class:`TriangleArray`.

The kind of the *first* primitive decides the class, as in Java.  Precision is
Java's: the arguments are doubles, each stored value is cast to ``float``
(float32 here, through ``array('f')``); ``normal3d`` normalises in double
precision, and only when the squared length is more than 0.001 away from 1.
"""

from __future__ import annotations

import math
from array import array

import numpy as np

from ...components.geometry import Geometry
from ...components.geometry_array import (
    GeometryArray,
    QuadArray,
    TriangleArray,
    TriangleFanArray,
    TriangleStripArray,
)

__all__ = ["GeomBuffer"]

# Primitive flag bits read here (Primitive.GENERATE_NORMALS, ...), repeated to avoid an import cycle.
_GENERATE_NORMALS = 0x01
_GENERATE_TEXTURE_COORDS = 0x02
_ENABLE_GEOMETRY_PICKING = 0x20


class GeomBuffer:
    """Java3D's ``GeomBuffer``: records vertices, emits a GeometryArray.

    Parameters
    ----------
    num_tex_unit : int, optional
        Length of the texCoordSetMap given to the GeometryArray (all entries 0,
        one texture coordinate set).  Default 1.

    Notes
    -----
    Java sizes its buffers up front (``GeomBuffer(numVerts)``); the Python
    buffers grow as needed, so there is no size argument.
    """

    QUAD_STRIP = 0x01
    TRIANGLES = 0x02
    QUADS = 0x04
    TRIANGLE_FAN = 0x10
    TRIANGLE_STRIP = 0x20

    def __init__(self, num_tex_unit: int = 1) -> None:
        self._pts = array("f")
        self._normals = array("f")
        self._tcoords = array("f")
        self._pending_normal = (0.0, 0.0, 0.0)
        self._pending_tcoord = (0.0, 0.0)
        self._prims: list[list[int]] = []  # [type, start, end]
        self._tex_coord_set_map = [0] * num_tex_unit
        self.geometry: GeometryArray | None = None
        self.num_verts = 0
        self.num_tris = 0

    # -- recording (Java: begin, end, vertex3d, normal3d, texCoord2d) ----------
    @property
    def curr_vert_cnt(self) -> int:
        """Number of vertices recorded so far (Java's ``currVertCnt``)."""
        return len(self._pts) // 3

    def begin(self, prim: int) -> None:
        self._prims.append([prim, self.curr_vert_cnt, self.curr_vert_cnt])

    def end(self) -> None:
        self._prims[-1][2] = self.curr_vert_cnt

    def vertex3d(self, x: float, y: float, z: float) -> None:
        self._pts.extend((x, y, z))
        self._normals.extend(self._pending_normal)
        self._tcoords.extend(self._pending_tcoord)

    def normal3d(self, x: float, y: float, z: float) -> None:
        total = x * x + y * y + z * z
        if abs(total - 1.0) > 0.001:
            root = math.sqrt(total)
            if root > 0.000001:
                x, y, z = x / root, y / root, z / root
            else:
                x, y, z = 1.0, 0.0, 0.0
        self._pending_normal = (x, y, z)

    def tex_coord2d(self, s: float, t: float) -> None:
        self._pending_tcoord = (s, t)

    # -- reading back what was recorded (Sphere reuses the previous row) ---------
    def point(self, index: int) -> tuple[float, float, float]:
        return tuple(self._pts[3 * index : 3 * index + 3])

    def normal(self, index: int) -> tuple[float, float, float]:
        return tuple(self._normals[3 * index : 3 * index + 3])

    def tex_coord(self, index: int) -> tuple[float, float]:
        return tuple(self._tcoords[2 * index : 2 * index + 2])

    def flip_tex_coords_t(self) -> None:
        """``t = 1.0f - t`` for every recorded texture coordinate, in float (Sphere's Y-up fix)."""
        tex = np.frombuffer(self._tcoords, dtype=np.float32).copy()
        tex[1::2] = np.float32(1.0) - tex[1::2]
        self._tcoords = array("f", tex.tobytes())

    # -- output (Java: getGeom, getComputedGeometry, getNumVerts, getNumTris) ----
    def get_geom(self, flags: int) -> GeometryArray | None:
        """The GeometryArray Java3D builds from the recorded primitives (see the module docstring)."""
        self.num_tris = 0
        if not self._prims:
            return None
        kind = self._prims[0][0]
        ranges = [(start, end) for _, start, end in self._prims]
        if kind in (self.QUAD_STRIP, self.TRIANGLE_STRIP):
            obj = self._strip_array(TriangleStripArray, ranges, flags)
            self.num_tris += self.num_verts - 2 * len(ranges)
        elif kind == self.TRIANGLE_FAN:
            obj = self._strip_array(TriangleFanArray, ranges, flags)
            self.num_tris = self.num_verts - 2 * len(ranges)
        elif kind == self.QUADS:
            obj = self._list_array(QuadArray, 4, ranges, flags)
            self.num_tris += 2 * (self.num_verts // 4)
        elif kind == self.TRIANGLES:
            obj = self._list_array(TriangleArray, 3, ranges, flags)
            self.num_tris += self.num_verts // 3
        else:
            return None
        if flags & _ENABLE_GEOMETRY_PICKING:
            for bit in (
                Geometry.ALLOW_INTERSECT,
                GeometryArray.ALLOW_FORMAT_READ,
                GeometryArray.ALLOW_COUNT_READ,
                GeometryArray.ALLOW_COORDINATE_READ,
            ):
                obj.set_capability(bit)
        return obj

    def get_computed_geometry(self) -> GeometryArray | None:
        """The array made by the last :meth:`get_geom` (what the geometry cache hands out)."""
        return self.geometry

    def get_num_verts(self) -> int:
        return self.num_verts

    def get_num_tris(self) -> int:
        return self.num_tris

    # -- internals -----------------------------------------------------------------
    @staticmethod
    def _format(flags: int) -> int:
        fmt = GeometryArray.COORDINATES
        if flags & _GENERATE_NORMALS:
            fmt |= GeometryArray.NORMALS
        if flags & _GENERATE_TEXTURE_COORDS:
            fmt |= GeometryArray.TEXTURE_COORDINATE_2
        return fmt

    def _gather(self, indices: np.ndarray):
        pts = np.frombuffer(self._pts, dtype=np.float32).reshape(-1, 3)[indices]
        nrm = np.frombuffer(self._normals, dtype=np.float32).reshape(-1, 3)[indices]
        tex = np.frombuffer(self._tcoords, dtype=np.float32).reshape(-1, 2)[indices]
        return pts, nrm, tex

    def _fill(self, obj: GeometryArray, indices: np.ndarray, flags: int) -> GeometryArray:
        pts, nrm, tex = self._gather(indices)
        obj.set_coordinates(0, pts.astype(np.float64))
        if flags & _GENERATE_NORMALS:
            obj.set_normals(0, nrm)
        if flags & _GENERATE_TEXTURE_COORDS:
            obj.set_texture_coordinates(0, 0, tex)
        self.geometry = obj
        return obj

    def _strip_array(self, cls, ranges, flags: int) -> GeometryArray:
        counts = [end - start for start, end in ranges]
        indices = np.concatenate([np.arange(start, end) for start, end in ranges]).astype(np.int64)
        self.num_verts = len(indices)
        obj = cls(self.num_verts, self._format(flags), 1, list(self._tex_coord_set_map), counts)
        return self._fill(obj, indices, flags)

    def _list_array(self, cls, k: int, ranges, flags: int) -> GeometryArray:
        picked = []
        for start, end in ranges:
            whole = (end - start) // k * k
            picked.append(np.arange(start, start + whole))
        indices = np.concatenate(picked).astype(np.int64)
        self.num_verts = len(indices)
        fmt = self._format(flags)
        if fmt & GeometryArray.TEXTURE_COORDINATE_2:
            obj = cls(self.num_verts, fmt, 1, list(self._tex_coord_set_map))
        else:
            obj = cls(self.num_verts, fmt)
        return self._fill(obj, indices, flags)
