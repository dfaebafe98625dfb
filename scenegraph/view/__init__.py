"""Layer 7, view: Java3D's view model (View, PhysicalBody, PhysicalEnvironment, Screen3D, Canvas3D).

May import: :mod:`scenegraph.render`, :mod:`scenegraph.nodes` and the layers below; the backend only
lazily, when a frame is drawn (it loads pyrender and OpenGL).
"""

from .canvas import Canvas3D, GraphicsConfigTemplate3D, GraphicsConfiguration
from .camera import compute_camera
from .physical import Dimension, PhysicalBody, PhysicalEnvironment, Screen3D
from .view import View

__all__ = ["View", "PhysicalBody", "PhysicalEnvironment", "Screen3D", "Dimension", "compute_camera",
           "Canvas3D", "GraphicsConfiguration", "GraphicsConfigTemplate3D"]
