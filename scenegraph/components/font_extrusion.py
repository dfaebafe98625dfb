"""FontExtrusion: Java3D's ``javax.media.j3d.FontExtrusion``, how the edge of a Font3D glyph runs in depth.

Java3D takes the extrusion shape as a ``java.awt.Shape``; here a shape is a **polyline**: a sequence of
``(x, y)`` points (a list of pairs or an (n, 2) array), with x the depth along the extrusion (the glyph's
edge is at x = 0) and y the offset of the edge, in the glyph's units (points of the Font's size).  A
curved Java shape is given by its flattened points.

The rules are Java's ``setExtrusionShape``: the points must be monotonic in x (increasing or decreasing,
``IllegalArgumentException("...non-monotonic")``); a decreasing polyline is reversed; the last point's y
is forced to 0; the first point must then be at x = 0 (``"...shape must start or end at x = 0.0f"``);
the extrusion ``length`` (the depth of the Font3D's glyphs) is the straight distance from the first point
to the last.  ``None`` (the default) is Java's straight bevel: no shape, length 0.2.

Differences from Java3D: a polyline instead of a Shape (so Java's "multiple contours" error cannot
arise); fewer than 2 points, non-finite values or a non-(n, 2) input raise IllegalArgumentException /
TypeError at once.  The tessellation tolerance is stored and returned; a polyline needs no flattening.
"""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames
from .._numbers import is_number
from ..exceptions import IllegalArgumentException

__all__ = ["FontExtrusion"]

#: Java's default extrusion: a straight line of this length (FontExtrusion.length = 0.2f).
DEFAULT_LENGTH = float(np.float32(0.2))


class FontExtrusion(JavaNames):
    """Java3D ``FontExtrusion([extrusionShape[, tessellationTolerance]])``.

    Parameters
    ----------
    extrusion_shape : sequence of (x, y), (n, 2) array, or None
        The edge contour (see the module docstring); None: the straight bevel of depth 0.2.
    tessellation_tolerance : float
        Java's flatness for the shape (default 0.01), kept for ``getTessellationTolerance``.

    >>> FontExtrusion().length, FontExtrusion([(0, 0), (0.5, 0)]).length
    (0.2000000029802322, 0.5)
    """

    def __init__(self, extrusion_shape=None, tessellation_tolerance: float = 0.01) -> None:
        if isinstance(tessellation_tolerance, bool) or not is_number(tessellation_tolerance):
            raise TypeError(
                "FontExtrusion(extrusionShape, tessellationTolerance): tessellationTolerance must be a "
                f"number, got {type(tessellation_tolerance).__name__}"
            )
        self._tolerance = float(tessellation_tolerance)
        self._shape = None
        self._points: np.ndarray | None = None
        self._length = DEFAULT_LENGTH
        self.set_extrusion_shape(extrusion_shape)

    def set_extrusion_shape(self, extrusion_shape) -> None:
        """Java ``setExtrusionShape``: the edge contour (None: the straight bevel of length 0.2).

        Raises IllegalArgumentException for a shape not monotonic in x, or one that does not start or end
        at x = 0, as Java; also for fewer than 2 points or non-finite values.
        """
        if extrusion_shape is None:
            self._shape, self._points, self._length = None, None, DEFAULT_LENGTH
            return
        try:
            pts = np.array(extrusion_shape, dtype=np.float64)
        except (TypeError, ValueError):
            raise TypeError(
                f"FontExtrusion.setExtrusionShape: the shape must be a sequence of (x, y) points, got "
                f"{type(extrusion_shape).__name__}"
            ) from None
        if pts.ndim != 2 or pts.shape[1] != 2:
            raise TypeError(
                f"FontExtrusion.setExtrusionShape: the shape must be (n, 2) points, got shape {pts.shape}"
            )
        if len(pts) < 2 or not np.isfinite(pts).all():
            raise IllegalArgumentException(
                "FontExtrusion.setExtrusionShape: the shape needs at least 2 finite points, got "
                f"{len(pts)} point(s)"
            )
        pts = pts.astype(np.float32).astype(np.float64)  # Java's Point2f
        steps = np.diff(pts[:, 0])
        if (steps > 0).any() and (steps < 0).any():
            raise IllegalArgumentException("FontExtrusion:invalid shape- non-monotonic")
        if (steps < 0).any():
            pts = pts[::-1].copy()
        pts[-1, 1] = 0.0
        if pts[0, 0] != 0.0:
            raise IllegalArgumentException(
                "FontExtrusion: invalid shape- shape must start or end at x = 0.0f"
            )
        self._shape = [tuple(map(float, p)) for p in np.array(extrusion_shape, dtype=np.float64)]
        self._points = pts
        self._length = float(np.float32(np.hypot(*(pts[0] - pts[-1]))))

    def get_extrusion_shape(self):
        """Java ``getExtrusionShape``: the polyline given (a list of (x, y) tuples), or None."""
        return None if self._shape is None else list(self._shape)

    def get_tessellation_tolerance(self) -> float:
        """Java ``getTessellationTolerance``."""
        return self._tolerance

    def __repr__(self) -> str:
        return f"FontExtrusion({self._shape!r}, {self._tolerance!r})"

    extrusion_shape = property(
        lambda self: self.get_extrusion_shape(), lambda self, v: self.set_extrusion_shape(v)
    )
    tessellation_tolerance = property(lambda self: self.get_tessellation_tolerance())
    length = property(lambda self: self._length, doc="Read-only: the extrusion's depth (Java's ``length``).")
    points = property(
        lambda self: None if self._points is None else self._points.copy(),
        doc="Read-only: the shape as used, (n, 2) float64 starting at x = 0, or None for the straight bevel.",
    )
