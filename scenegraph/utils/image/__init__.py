"""Java3D's ``com.sun.j3d.utils.image``: TextureLoader."""

from .texture_loader import *  # noqa: F401,F403
from .texture_loader import __all__
