"""Java3D ``com.sun.j3d.utils.picking.PickCanvas``: a PickTool whose shape comes from a pixel of a Canvas3D.

``PickCanvas(canvas, BranchGroup | Locale)``; ``set_shape_location(x, y)`` or ``(MouseEvent)`` (pixels from
the canvas's top-left corner).  With tolerance 0 the shape is a PickRay from the eye through the pixel;
otherwise (default 2.0 pixels) a PickConeRay whose spread is ``atan(tolerance * pixelSize /
eyeToPixelDistance)``, or, for a PARALLEL_PROJECTION view, a PickCylinderRay of radius ``tolerance *
pixelSize`` scaled to the virtual world.  Everything in the canvas's image plate, taken to the virtual
world by ``getImagePlateToVworld``, as Java's ``setShapeLocation`` does.

The pixel's image-plate position is Java3D's ``Canvas3D.getPixelLocationInImagePlate``: ``x`` meters per
pixel from the window's left, ``(height - 1 - y)`` meters per pixel from its bottom, z = 0, using the
window the canvas's view mapping (the one the renderer draws with) places in the image plate.
"""

from __future__ import annotations

import math

import numpy as np

from ...behaviors.awt import MouseEvent
from ...exceptions import IllegalArgumentException, IllegalStateException
from ...math.vecmath import Point3d, Vector3d
from ...nodes.pick_shapes import PickConeRay, PickCylinderRay, PickRay
from ...view.canvas import Canvas3D
from ...view.view import View
from .pick_tool import PickTool

__all__ = ["PickCanvas"]


class PickCanvas(PickTool):
    """Java3D ``PickCanvas(Canvas3D, BranchGroup)`` / ``PickCanvas(Canvas3D, Locale)``."""

    def __init__(self, canvas: Canvas3D, root) -> None:
        if not isinstance(canvas, Canvas3D):
            raise TypeError(f"PickCanvas takes a Canvas3D first, got {type(canvas).__name__}")
        super().__init__(root)
        self._canvas = canvas
        self._tolerance = 2.0
        self._saved = (0, 0)

    def get_canvas(self) -> Canvas3D:
        """Java ``getCanvas()``."""
        return self._canvas

    def set_tolerance(self, tolerance: float) -> None:
        """Java ``setTolerance(float)``: pixels (IllegalArgumentException when negative); redoes the last location."""
        tolerance = float(tolerance)
        if not tolerance >= 0.0:
            raise IllegalArgumentException(f"PickCanvas.setTolerance({tolerance!r}): the tolerance must be >= 0")
        self._tolerance = tolerance
        if self._shape is not None and not self._user_shape:
            self._shape = None
            self.set_shape_location(*self._saved)

    def get_tolerance(self) -> float:
        """Java ``getTolerance()`` (2.0 by default)."""
        return self._tolerance

    def get_pixel_location_in_image_plate(self, x: float, y: float) -> Point3d:
        """Java3D ``Canvas3D.getPixelLocationInImagePlate(x, y, pos)`` for this canvas (z = 0)."""
        g = self._canvas._geometry()
        if g is None or not hasattr(g, "window"):
            raise IllegalStateException(
                "PickCanvas: the canvas is not attached to a View with a ViewPlatform; no pixel can be picked")
        lx, hx, ly, hy = g.window
        cw, ch = g.canvas_size
        mppx, mppy = (hx - lx) / cw, (hy - ly) / ch
        return Point3d(lx + mppx * x, ly + mppy * (ch - 1 - y), 0.0)

    def set_shape_location(self, x_or_event, y: int | None = None) -> None:
        """Java ``setShapeLocation(MouseEvent)`` / ``setShapeLocation(int x, int y)``."""
        if isinstance(x_or_event, MouseEvent):
            if y is not None:
                raise TypeError("PickCanvas.setShapeLocation takes (MouseEvent) or (x, y)")
            x, y = x_or_event.get_x(), x_or_event.get_y()
        else:
            if y is None:
                raise TypeError("PickCanvas.setShapeLocation takes (MouseEvent) or (x, y)")
            x = x_or_event
        x, y = int(x), int(y)
        self._saved = (x, y)
        canvas = self._canvas
        eye = np.array(tuple(canvas.get_center_eye_in_image_plate()), np.float64)
        mouse = np.array(tuple(self.get_pixel_location_in_image_plate(x, y)), np.float64)
        view = canvas.get_view()
        parallel = view is not None and view.get_projection_policy() == View.PARALLEL_PROJECTION
        if parallel:
            eye[:2] = mouse[:2]
        eye_to_canvas = float(np.linalg.norm(mouse - eye))
        delta = np.array(tuple(self.get_pixel_location_in_image_plate(x + 1, y)), np.float64)
        pt_to_delta = float(np.linalg.norm(mouse - delta)) * self._tolerance
        motion = canvas.get_image_plate_to_vworld()
        m = motion._m
        eye_vw = m[:3, :3] @ eye + m[:3, 3]
        mouse_vw = m[:3, :3] @ mouse + m[:3, 3]
        direction = mouse_vw - eye_vw
        direction = direction / np.linalg.norm(direction)
        origin, direction = Point3d(*eye_vw), Vector3d(*direction)
        if self._tolerance == 0.0:
            shape = PickRay(origin, direction)
        elif parallel:
            shape = PickCylinderRay(origin, direction, pt_to_delta * motion.get_scale())
        else:
            shape = PickConeRay(origin, direction, math.atan(pt_to_delta / eye_to_canvas))
        self._shape, self._start, self._user_shape = shape, Point3d(*eye_vw), False
