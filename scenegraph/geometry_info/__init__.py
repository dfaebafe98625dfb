"""Java3D's GeometryInfo tools (``com.sun.j3d.utils.geometry``): GeometryInfo, Triangulator,
NormalGenerator and Stripifier.

Typical use, as in Java::

    gi = GeometryInfo(GeometryInfo.POLYGON_ARRAY)
    gi.setCoordinates(points)
    gi.setStripCounts([4, 4])        # one boundary and one hole ...
    gi.setContourCounts([2])         # ... in one polygon
    NormalGenerator().generateNormals(gi)
    Stripifier().stripify(gi)
    shape = Shape3D(gi.getGeometryArray())
"""

from .geometry_info import GeometryInfo
from .normal_generator import NormalGenerator
from .stripifier import Stripifier, StripifierStats
from .triangulator import Triangulator

__all__ = ["GeometryInfo", "NormalGenerator", "Stripifier", "StripifierStats", "Triangulator"]
