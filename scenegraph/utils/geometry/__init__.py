"""Java3D's ``com.sun.j3d.utils.geometry``: the primitives and the GeometryInfo tools.

Primitives: :class:`Box`, :class:`Cone`, :class:`Cylinder`, :class:`Sphere` (on :class:`Primitive`, a
Group), :class:`ColorCube` and :class:`Text2D` (with :class:`Font`'s style constants; its glyphs are the
bundled DejaVu Sans of ``fonts/``, see :mod:`.font`).  GeometryInfo tools: :class:`GeometryInfo`, :class:`Triangulator`,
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
from .font import Font
from .geometry_info import GeometryInfo
from .normal_generator import NormalGenerator
from .primitive import Primitive
from .sphere import Sphere
from .stripifier import Stripifier, StripifierStats
from .text2d import Text2D
from .triangulator import Triangulator

__all__ = ["Box", "ColorCube", "Cone", "Cylinder", "Primitive", "Sphere", "Text2D", "Font",
           "GeometryInfo", "NormalGenerator", "Stripifier", "StripifierStats", "Triangulator"]
