"""DepthComponent, DepthComponentFloat, DepthComponentInt, DepthComponentNative: 2D arrays of depth values.

Java3D's ``javax.media.j3d.DepthComponent*``: a ``width`` x ``height`` array of depth (z-buffer) values,
row-major with the **top row first**, that a :class:`~scenegraph.components.raster.Raster` of type
RASTER_DEPTH or RASTER_COLOR_DEPTH refers to and that ``Canvas3D.read_raster`` fills from the frame buffer
(Java3D's ``GraphicsContext3D.readRaster``).

* :class:`DepthComponentFloat`: floats, window depth in [0, 1] (0 nearest, 1 farthest: what
  ``glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT)`` gives), held as float32.
* :class:`DepthComponentInt`: ints, what ``glReadPixels(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)`` gives (Java3D's
  ``JoglPipeline.readRaster``): the window depth scaled to the full 32 bits, 0 .. 2**32 - 1.
* :class:`DepthComponentNative`: the same ints as DepthComponentInt (Java3D's DEPTH_COMPONENT_TYPE_NATIVE is
  its INT type), not readable or writable by the program: it only carries depth values from a read back to
  a Raster.

``setDepthData`` copies its argument's values into the first entries (so a shorter array leaves the rest as it
was; a longer one raises IndexError, Java's ArrayIndexOutOfBoundsException) and is refused on a live or
compiled component (RestrictedAccessException, Java's ``checkForLiveOrCompiled``); ``getDepthData(array)``
fills the first ``width * height`` entries of ``array`` (needing ALLOW_DATA_READ when live or compiled) and
returns it; ``getDepthData()`` with no argument returns a new numpy array (a Python extra).

Differences from Java3D
-----------------------
* The javadoc of DepthComponentInt says values are in [0, 2**N - 1] for an N-bit z-buffer; Java3D's
  pipeline reads them with GL_UNSIGNED_INT, which OpenGL scales to the full 32 bits, and that is what is
  stored here too.  Java's ``int[]`` holds those bits as signed ints (a depth of 1.0 is -1 there); here they
  read as the unsigned values, and ``setDepthData`` takes either spelling (-1 and 4294967295 are the
  same bits).
* A negative width or height raises IllegalArgumentException (Java: NegativeArraySizeException); values
  that are not numbers raise TypeError.
"""

from __future__ import annotations

import numbers

import numpy as np

from .._naming import python_only
from ..core.scene_graph_object import NodeComponent, describe
from ..exceptions import IllegalArgumentException

__all__ = ["DepthComponent", "DepthComponentFloat", "DepthComponentInt", "DepthComponentNative"]

_U32_MAX = 2**32 - 1


class DepthComponent(NodeComponent):
    """Java3D ``DepthComponent`` (abstract): a ``width`` x ``height`` array of depth values.

    Capabilities ALLOW_SIZE_READ and ALLOW_DATA_READ are set by default.
    """

    ALLOW_SIZE_READ = 0
    ALLOW_DATA_READ = 1
    _READ_CAPS = (0, 1)
    _dtype = np.float32

    def __init__(self, width: int, height: int) -> None:
        if type(self) is DepthComponent:
            raise TypeError(
                "DepthComponent is abstract: use DepthComponentFloat, DepthComponentInt or "
                "DepthComponentNative"
            )
        super().__init__()
        for what, value in (("width", width), ("height", height)):
            if isinstance(value, bool) or not isinstance(value, numbers.Integral):
                raise TypeError(f"{type(self).__name__}: {what} must be an int, got {value!r}")
            if value < 0:
                raise IllegalArgumentException(f"{type(self).__name__}: {what} must be >= 0, got {value}")
        self._width, self._height = int(width), int(height)
        self._data = np.zeros(self._width * self._height, self._dtype)

    def get_width(self) -> int:
        """Java ``getWidth``: the number of columns."""
        self._check_cap(DepthComponent.ALLOW_SIZE_READ, "getWidth")
        return self._width

    def get_height(self) -> int:
        """Java ``getHeight``: the number of rows."""
        self._check_cap(DepthComponent.ALLOW_SIZE_READ, "getHeight")
        return self._height

    width = property(lambda self: self.get_width(), doc="Read-only: get_width().")
    height = property(lambda self: self.get_height(), doc="Read-only: get_height().")

    # -- the data ------------------------------------------------------------------------------
    def _values(self, depth_data, what: str) -> np.ndarray:
        """``depth_data`` as a flat array of this component's type (checked, not yet stored)."""
        try:
            values = np.asarray(depth_data)
        except (TypeError, ValueError):
            values = None
        if (
            values is None
            or values.ndim != 1
            or not (values.size == 0 or values.dtype.kind in "biuf")
            or values.dtype.kind == "b"
        ):
            raise TypeError(f"{describe(self)}: {what}: expected a flat array of numbers, got {depth_data!r}")
        if values.size > self._data.size:
            raise IndexError(
                f"{describe(self)}: {what}: {values.size} values do not fit a {self._width}x{self._height} "
                f"component ({self._data.size} values)"
            )
        return self._converted(values, what)

    def _converted(self, values: np.ndarray, what: str) -> np.ndarray:
        return values.astype(np.float32)

    def _put(self, depth_data, what: str) -> None:
        self._restrict_caps(what)
        values = self._values(depth_data, what)
        self._data[: values.size] = values
        self._changed()

    def _get(self, depth_data, what: str):
        self._check_cap(DepthComponent.ALLOW_DATA_READ, what)
        if depth_data is None:
            return self._data.copy()
        if len(depth_data) < self._data.size:
            raise IndexError(
                f"{describe(self)}: {what}: the array holds {len(depth_data)} values, "
                f"the component {self._data.size} ({self._width}x{self._height})"
            )
        if isinstance(depth_data, np.ndarray):
            depth_data[: self._data.size] = self._data
        else:
            depth_data[: self._data.size] = self._data.tolist()
        return depth_data

    @python_only
    def render_depth(self) -> np.ndarray:
        """The values as window depths for the renderer: a ``(height, width)`` float32 array, top row first,
        each what OpenGL's ``glDrawPixels(GL_DEPTH_COMPONENT, ...)`` makes of it (floats clamped to [0, 1];
        ints ``c / (2**32 - 1)``).  No capability is checked."""
        values = self._data.astype(np.float64)
        if self._dtype == np.uint32:
            values = values / _U32_MAX
        return np.clip(values, 0.0, 1.0).astype(np.float32).reshape(self._height, self._width)

    def _fill(self, region: np.ndarray, dx: int = 0, dy: int = 0) -> None:
        """Store a read ``(h, w)`` region (top row first) from row ``dy`` and column ``dx`` (readRaster, as
        Java3D's ``DepthComponent*Retained.retrieveDepth``: from the first row and column; no capability is
        checked)."""
        h, w = region.shape
        grid = self._data.reshape(self._height, self._width)
        grid[dy : dy + h, dx : dx + w] = region
        self._changed()


class DepthComponentFloat(DepthComponent):
    """Java3D ``DepthComponentFloat(width, height)``: depth values as floats in [0, 1] (0 nearest)."""

    def __init__(self, width: int, height: int) -> None:
        super().__init__(width, height)

    def set_depth_data(self, depth_data) -> None:
        """Java ``setDepthData(float[])``: copy the values into the first entries (see the module doc)."""
        self._put(depth_data, "setDepthData")

    def get_depth_data(self, depth_data=None):
        """Java ``getDepthData(float[])``: fill ``depth_data`` (a list or array) and return it; a new float32
        array without one."""
        return self._get(depth_data, "getDepthData")


class DepthComponentInt(DepthComponent):
    """Java3D ``DepthComponentInt(width, height)``: depth values as ints (0 .. 2**32 - 1, see the module
    doc)."""

    _dtype = np.uint32

    def __init__(self, width: int, height: int) -> None:
        super().__init__(width, height)

    def _converted(self, values: np.ndarray, what: str) -> np.ndarray:
        if not values.size:
            return values.astype(np.uint32)
        if values.dtype.kind == "f" and (
            not np.all(np.isfinite(values)) or np.any(values != np.floor(values))
        ):
            raise TypeError(f"{describe(self)}: {what}: expected ints, got {values!r}")
        if values.min() < -(2**31) or values.max() > _U32_MAX:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: depth values are 32-bit ints (-2**31 .. 2**32 - 1)"
            )
        return (values.astype(np.int64) & _U32_MAX).astype(np.uint32)

    def set_depth_data(self, depth_data) -> None:
        """Java ``setDepthData(int[])``: copy the values into the first entries (see the module doc)."""
        self._put(depth_data, "setDepthData")

    def get_depth_data(self, depth_data=None):
        """Java ``getDepthData(int[])``: fill ``depth_data`` (a list or array) and return it; a new uint32
        array without one."""
        return self._get(depth_data, "getDepthData")


class DepthComponentNative(DepthComponent):
    """Java3D ``DepthComponentNative(width, height)``: depth values in the device's format, not accessible to
    the program (they are read into it by ``Canvas3D.read_raster`` and carried by a Raster)."""

    _dtype = np.uint32

    def __init__(self, width: int, height: int) -> None:
        super().__init__(width, height)
