"""Layer 3, components: Java3D's NodeComponents (Appearance and its attributes, textures, images, geometry).

May import: :mod:`scenegraph.core` and the layers below it.
"""

from .appearance import *  # noqa: F401,F403
from .appearance import __all__ as _appearance_all
from .geometry import Geometry
from .geometry_array import *  # noqa: F401,F403
from .geometry_array import __all__ as _geometry_all
from .depth_component import DepthComponent, DepthComponentFloat, DepthComponentInt, DepthComponentNative
from .image_component import ImageComponent, ImageComponent2D, ImageComponent3D
from .raster import Raster
from .texture import *  # noqa: F401,F403
from .texture import __all__ as _texture_all

__all__ = [*_appearance_all, "Geometry", *_geometry_all, "ImageComponent", "ImageComponent2D", "ImageComponent3D",
           *_texture_all, "Raster", "DepthComponent", "DepthComponentFloat", "DepthComponentInt",
           "DepthComponentNative"]
