"""Java3D's ``com.sun.j3d.utils.geometry``: the primitives and the GeometryInfo tools.

Primitives: :class:`Box`, :class:`Cone`, :class:`Cylinder`, :class:`Sphere` (on :class:`Primitive`, a
Group) and :class:`ColorCube`.  GeometryInfo tools: :class:`GeometryInfo`, :class:`Triangulator`,
:class:`NormalGenerator`, :class:`Stripifier`.  Typical use, as in Java::

    gi = GeometryInfo(GeometryInfo.POLYGON_ARRAY)
    gi.setCoordinates(points)
    gi.setStripCounts([4, 4])        # one boundary and one hole ...
    gi.setContourCounts([2])         # ... in one polygon
    NormalGenerator().generateNormals(gi)
    Stripifier().stripify(gi)
    shape = Shape3D(gi.getGeometryArray())
"""

from .box import Box
from .color_cube import ColorCube
from .cone import Cone
from .cylinder import Cylinder
from .geometry_info import GeometryInfo
from .normal_generator import NormalGenerator
from .primitive import Primitive
from .sphere import Sphere
from .stripifier import Stripifier, StripifierStats
from .triangulator import Triangulator

__all__ = ["Box", "ColorCube", "Cone", "Cylinder", "Primitive", "Sphere",
           "GeometryInfo", "NormalGenerator", "Stripifier", "StripifierStats", "Triangulator"]
