"""Java3D ``com.sun.j3d.utils.picking``: PickTool, PickCanvas, PickResult and PickIntersection."""

from .pick_intersection import PickIntersection
from .pick_result import PickResult
from .pick_tool import PickTool
from .pick_canvas import PickCanvas

__all__ = ["PickTool", "PickCanvas", "PickResult", "PickIntersection"]
