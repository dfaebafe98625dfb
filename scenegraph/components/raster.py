"""Raster: Java3D's ``javax.media.j3d.Raster``, an image drawn at a projected 3D point, one pixel per pixel.

A Raster is a Geometry of a Shape3D (a Shape3D holding one holds only Rasters: Java3D's geometry kinds do
not mix).  Its ``position`` (object coordinates) is projected to the canvas; the part of its ImageComponent2D
given by ``srcOffset`` and ``size`` is drawn there, unscaled (one image pixel per screen pixel, however far
the point is), moved by ``dstOffset`` pixels, at the depth of the position (depth-tested against the scene).

Constructors (Java3D's): ``Raster()``; ``Raster(pos, type, xSrcOffset, ySrcOffset, width, height, image,
depthComponent)``; ``Raster(pos, type, srcOffset, size, image, depthComponent)``; ``Raster(pos, type,
clipMode, srcOffset, size, dstOffset, image, depthComponent)`` (Java3D 1.3).  Offsets are ``java.awt.Point``
(:class:`~scenegraph.core._awt.Point`, or any ``(x, y)`` pair), sizes ``java.awt.Dimension``
(:class:`~scenegraph.core._awt.Dimension`, or any ``(width, height)`` pair).  The same values may be given
as keywords instead (``Raster(position=..., type=..., clip_mode=..., src_offset=..., size=..., dst_offset=...,
image=..., depth_component=...)``).  Defaults: RASTER_COLOR, CLIP_POSITION, position (0, 0, 0), offsets
(0, 0), size (0, 0) (nothing is drawn until a size is set), no image, no depth component.

How it is drawn (Java3D's ``RasterRetained.execute``, ``Canvas3D.textureFill``,
``JoglPipeline.textureFillRaster``)
    * The position goes through the shape's local-to-vworld, the view and the projection.  Outside the near
      and far planes nothing is drawn; with CLIP_POSITION (the default) nothing is drawn either when the
      point is outside the view frustum's sides, even if part of the image would show; with CLIP_IMAGE the
      image is drawn wherever part of it is on the canvas (and the Raster's bounds are infinite, so the
      shape is never culled).
    * The point's window location is Java3D's ``Canvas3D.getPixelLocationFromImagePlate``: x in pixels
      from the left edge, y in pixels from the top edge *minus one* (Java3D's AWT pixel convention, the one
      ``PickCanvas`` uses the other way); the image's upper-left corner goes there plus ``dstOffset``
      (x right, y down).  So the point is the lower-left corner of the image's upper-left pixel.
    * The image's pixels ``srcOffset`` .. ``srcOffset + size`` are drawn, clipped to the image (a negative
      source offset crops without moving the image; an offset past the image, or a zero size, draws
      nothing), with nearest sampling.  With ``yUp`` false (the default) the image's top row is drawn on
      top and ``srcOffset.y`` counts from it; with ``yUp`` true the rows are taken bottom row first, so
      ``srcOffset.y`` counts from the bottom and an ordinary picture shows upside down, as in Java3D.
    * The Appearance applies as Java3D applies it to rasters: RenderingAttributes (visible, depth test and
      function, depth write, alpha test) and TransparencyAttributes (the image's colour times
      ``(1, 1, 1, 1 - transparency)``, blended with the blend functions, drawn in the transparent pass);
      never lit, never fogged, never textured by the Appearance's texture, always filled and never culled
      (Java3D's ``disableAttribForRaster``), and the image's own alpha blends only under a blending
      TransparencyAttributes.

Differences from Java3D
-----------------------
* RASTER_DEPTH (and the depth of RASTER_COLOR_DEPTH) writes the DepthComponent's values as fragment depths
  where Java3D's ``glDrawPixels(GL_DEPTH_COMPONENT)`` puts them (one row under the colour, see
  :mod:`scenegraph.backend._rasters`), through ``gl_FragDepth``; a DepthComponentFloat is drawn too (Java3D's
  ``RasterRetained.execute`` casts it to its int class and fails).
* ``type`` and ``clipMode`` outside Java3D's constants, and a negative size, raise IllegalArgumentException
  (Java accepts any int: an unknown type draws nothing); wrong argument types raise TypeError.
* ``setClipMode`` on a live Raster recomputes the bounds of its shapes as any change does (Java3D also turns
  their bounds auto-compute off and freezes their bounds at the Raster's, a side effect not ported).
* Picking and collision never hit a Raster, as in Java3D (``RasterRetained.intersect`` returns false); a
  PICK_BOUNDS pick uses the shape's bounds (the point, or infinite with CLIP_IMAGE).
"""

from __future__ import annotations

import numbers

import numpy as np

from .._naming import java_property, python_only
from .._numbers import is_number
from ..bounds._bounds import BoundingBox
from ..core._awt import Dimension, Point
from ..core.clone import get_node_component
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException, IllegalSharingException
from ..math.vecmath import Point3f
from .depth_component import DepthComponent
from .geometry import Geometry
from .image_component import ImageComponent2D

__all__ = ["Raster"]

_TYPES = {1: "RASTER_COLOR", 2: "RASTER_DEPTH", 3: "RASTER_COLOR_DEPTH"}
_CLIP_MODES = {0: "CLIP_POSITION", 1: "CLIP_IMAGE"}


def _int(value, noun: str, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{what}: {noun} must be an int, got {value!r}")
    return int(value)


def _pair(value, y, names: tuple[str, str], kind: str, what: str) -> tuple[int, int]:
    """``(a, b)`` from ``(a, b)`` ints, or from one ``java.awt.Point`` / ``Dimension``-like ``value``."""
    if y is not None:
        return _int(value, names[0], what), _int(y, names[1], what)
    if all(hasattr(value, n) for n in names):
        a, b = (getattr(value, n) for n in names)
    else:
        try:
            a, b = value
        except (TypeError, ValueError):
            raise TypeError(f"{what}: expected a {kind} or two ints, got {value!r}") from None
    return _int(a, names[0], what), _int(b, names[1], what)


def _fill(rv, names: tuple[str, str], values: tuple[int, int], kind):
    """Java's ``get...(Point)`` / ``get...(Dimension)``: fill ``rv`` when given (a list, or an object with the
    two attributes), always return the value (``rv``, or a new ``kind``)."""
    if rv is None:
        return kind(*values)
    if isinstance(rv, list):
        rv[:] = list(values)
    else:
        for name, value in zip(names, values):
            setattr(rv, name, value)
    return rv


class Raster(Geometry):
    """Java3D ``Raster``: an image drawn at a projected point, unscaled (see the module docstring)."""

    RASTER_COLOR = 0x1
    RASTER_DEPTH = 0x2
    RASTER_COLOR_DEPTH = 0x3
    CLIP_POSITION = 0
    CLIP_IMAGE = 1

    ALLOW_POSITION_READ, ALLOW_POSITION_WRITE = 0, 1
    ALLOW_OFFSET_READ, ALLOW_OFFSET_WRITE = 2, 3
    ALLOW_IMAGE_READ, ALLOW_IMAGE_WRITE = 4, 5
    ALLOW_DEPTH_COMPONENT_READ, ALLOW_DEPTH_COMPONENT_WRITE = 6, 7
    ALLOW_SIZE_READ, ALLOW_SIZE_WRITE = 8, 9
    ALLOW_TYPE_READ = 10
    ALLOW_CLIP_MODE_READ, ALLOW_CLIP_MODE_WRITE = 11, 12
    _READ_CAPS = (0, 2, 4, 6, 8, 10, 11)

    _equivalence = "raster"

    def __init__(self, *args, position=None, type=None, clip_mode=None, src_offset=None, size=None,
                 dst_offset=None, image=None, depth_component=None) -> None:  # fmt: skip
        super().__init__()
        self._position = (0.0, 0.0, 0.0)
        self._type = Raster.RASTER_COLOR
        self._clip_mode = Raster.CLIP_POSITION
        self._src_offset = (0, 0)
        self._size = (0, 0)
        self._dst_offset = (0, 0)
        self._image: ImageComponent2D | None = None
        self._depth: DepthComponent | None = None
        keywords = (position, type, clip_mode, src_offset, size, dst_offset, image, depth_component)
        n = len(args)
        if n and any(k is not None for k in keywords):
            raise TypeError("Raster: give the Java3D arguments either positionally or as keywords, not both")
        what = "Raster(...)"
        if n == 8 and isinstance(args[3], numbers.Integral) and not isinstance(args[3], bool):
            position, type, sx, sy, w, h, image, depth_component = args
            src_offset, size = (sx, sy), (w, h)
        elif n == 6:
            position, type, src_offset, size, image, depth_component = args
        elif n == 8:
            position, type, clip_mode, src_offset, size, dst_offset, image, depth_component = args
        elif n:
            raise TypeError(
                "Raster takes (), (pos, type, xSrcOffset, ySrcOffset, width, height, image, depthComponent), "
                "(pos, type, srcOffset, size, image, depthComponent) or "
                f"(pos, type, clipMode, srcOffset, size, dstOffset, image, depthComponent); got {n} arguments"
            )
        if position is not None:
            self._position = self._position_arg(position, what)
        if type is not None:
            self._type = self._choice(type, _TYPES, "type", what)
        if clip_mode is not None:
            self._clip_mode = self._choice(clip_mode, _CLIP_MODES, "clipMode", what)
        if src_offset is not None:
            self._src_offset = _pair(src_offset, None, ("x", "y"), "Point", f"{describe(self)}: {what}")
        if size is not None:
            self._size = self._size_arg(size, None, what)
        if dst_offset is not None:
            self._dst_offset = _pair(dst_offset, None, ("x", "y"), "Point", f"{describe(self)}: {what}")
        self._put_image(self._image_arg(image, what))
        self._put_depth(self._depth_arg(depth_component, what))
        self._geometry_changed()

    # -- arguments ---------------------------------------------------------------------------------
    def _position_arg(self, position, what: str) -> tuple:
        bad = f"{describe(self)}: {what}: expected a Point3f or 3 numbers, got {position!r}"
        try:
            values = tuple(position.get()) if hasattr(position, "get") else tuple(position)
        except TypeError:
            raise TypeError(bad) from None
        if len(values) != 3 or not all(is_number(v) for v in values):
            raise TypeError(bad)
        return tuple(float(np.float32(v)) for v in values)

    def _choice(self, value, allowed: dict, noun: str, what: str) -> int:
        value = _int(value, noun, f"{describe(self)}: {what}")
        if value not in allowed:
            names = " or ".join(f"{name} ({v})" for v, name in allowed.items())
            raise IllegalArgumentException(f"{describe(self)}: {what}: {noun} must be {names}, got {value}")
        return value

    def _size_arg(self, width, height, what: str) -> tuple[int, int]:
        size = _pair(width, height, ("width", "height"), "Dimension", f"{describe(self)}: {what}")
        if min(size) < 0:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: the size must not be negative, got {size}"
            )
        return size

    def _image_arg(self, image, what: str):
        if image is not None and not isinstance(image, ImageComponent2D):
            raise TypeError(f"{describe(self)}: {what}: expected an ImageComponent2D or None, got {image!r}")
        return image

    def _depth_arg(self, depth, what: str):
        if depth is not None and not isinstance(depth, DepthComponent):
            raise TypeError(f"{describe(self)}: {what}: expected a DepthComponent or None, got {depth!r}")
        return depth

    def _put_image(self, image) -> None:
        old, self._image = self._image, image
        self._swap_ref(old, image)

    def _put_depth(self, depth) -> None:
        old, self._depth = self._depth, depth
        self._swap_ref(old, depth)

    # -- position, type, clip mode -------------------------------------------------------------------
    def set_position(self, position) -> None:
        """Java ``setPosition(Point3f)``: the point (object coordinates) the image's upper-left corner is
        drawn at."""
        self._check_cap(Raster.ALLOW_POSITION_WRITE, "setPosition")
        self._position = self._position_arg(position, "setPosition")
        self._geometry_changed()

    def get_position(self, position: Point3f | None = None) -> Point3f:
        """Java ``getPosition(Point3f)``: fills ``position`` when given; always returns the position."""
        self._check_cap(Raster.ALLOW_POSITION_READ, "getPosition")
        if position is None:
            return Point3f(*self._position)
        position.set(*self._position)
        return position

    def set_type(self, type: int) -> None:  # noqa: A002
        """Java ``setType``: RASTER_COLOR, RASTER_DEPTH or RASTER_COLOR_DEPTH; only before live or compiled
        (RestrictedAccessException)."""
        self._restrict_caps("setType")
        self._type = self._choice(type, _TYPES, "type", "setType")
        self._geometry_changed()

    def get_type(self) -> int:
        """Java ``getType``."""
        self._check_cap(Raster.ALLOW_TYPE_READ, "getType")
        return self._type

    def set_clip_mode(self, clip_mode: int) -> None:
        """Java ``setClipMode``: CLIP_POSITION (the default) or CLIP_IMAGE (see the module docstring)."""
        self._check_cap(Raster.ALLOW_CLIP_MODE_WRITE, "setClipMode")
        self._clip_mode = self._choice(clip_mode, _CLIP_MODES, "clipMode", "setClipMode")
        self._geometry_changed()

    def get_clip_mode(self) -> int:
        """Java ``getClipMode``."""
        self._check_cap(Raster.ALLOW_CLIP_MODE_READ, "getClipMode")
        return self._clip_mode

    # -- offsets and size ------------------------------------------------------------------------------
    def set_src_offset(self, x_src_offset, y_src_offset=None) -> None:
        """Java ``setSrcOffset(int, int)`` / ``setSrcOffset(Point)``: the first image pixel drawn."""
        self._check_cap(Raster.ALLOW_OFFSET_WRITE, "setSrcOffset")
        self._src_offset = _pair(
            x_src_offset, y_src_offset, ("x", "y"), "Point", f"{describe(self)}: setSrcOffset"
        )
        self._geometry_changed()

    def get_src_offset(self, src_offset=None) -> Point:
        """Java ``getSrcOffset(Point)``: fills ``src_offset`` (a list, or an object with ``x``/``y``) when
        given; always returns the offset."""
        self._check_cap(Raster.ALLOW_OFFSET_READ, "getSrcOffset")
        return _fill(src_offset, ("x", "y"), self._src_offset, Point)

    def set_offset(self, x_src_offset, y_src_offset=None) -> None:
        """Java ``setOffset`` (deprecated since Java3D 1.3): :meth:`set_src_offset`."""
        self.set_src_offset(x_src_offset, y_src_offset)

    def get_offset(self, src_offset=None) -> Point:
        """Java ``getOffset`` (deprecated since Java3D 1.3): :meth:`get_src_offset`."""
        return self.get_src_offset(src_offset)

    def set_size(self, width, height=None) -> None:
        """Java ``setSize(int, int)`` / ``setSize(Dimension)``: how many columns and rows of the image are
        drawn."""
        self._check_cap(Raster.ALLOW_SIZE_WRITE, "setSize")
        self._size = self._size_arg(width, height, "setSize")
        self._geometry_changed()

    def get_size(self, size=None) -> Dimension:
        """Java ``getSize(Dimension)``: fills ``size`` (a list, or an object with ``width``/``height``) when
        given; always returns the size."""
        self._check_cap(Raster.ALLOW_SIZE_READ, "getSize")
        return _fill(size, ("width", "height"), self._size, Dimension)

    def set_dst_offset(self, x_dst_offset, y_dst_offset=None) -> None:
        """Java ``setDstOffset(int, int)`` / ``setDstOffset(Point)`` (Java3D 1.3): pixels added to the
        projected position (x right, y down)."""
        self._check_cap(Raster.ALLOW_OFFSET_WRITE, "setDstOffset")
        self._dst_offset = _pair(
            x_dst_offset, y_dst_offset, ("x", "y"), "Point", f"{describe(self)}: setDstOffset"
        )
        self._geometry_changed()

    def get_dst_offset(self, dst_offset=None) -> Point:
        """Java ``getDstOffset(Point)``: fills ``dst_offset`` when given; always returns the offset."""
        self._check_cap(Raster.ALLOW_OFFSET_READ, "getDstOffset")
        return _fill(dst_offset, ("x", "y"), self._dst_offset, Point)

    # -- image and depth component ---------------------------------------------------------------------
    def set_image(self, image: ImageComponent2D | None) -> None:
        """Java ``setImage``: the colour image (RASTER_COLOR, RASTER_COLOR_DEPTH).

        Raises IllegalSharingException when the Raster is live and ``image`` is a Canvas3D's off-screen
        buffer.
        """
        self._check_cap(Raster.ALLOW_IMAGE_WRITE, "setImage")
        image = self._image_arg(image, "setImage")
        if image is not None and self._live_count and image._used_by_off_screen:
            raise IllegalSharingException(
                f"{describe(self)}: setImage: a live Raster cannot use an ImageComponent2D that is a "
                "Canvas3D's "
                "off-screen buffer"
            )
        self._put_image(image)
        self._geometry_changed()

    def get_image(self) -> ImageComponent2D | None:
        """Java ``getImage``."""
        self._check_cap(Raster.ALLOW_IMAGE_READ, "getImage")
        return self._image

    def set_depth_component(self, depth_component: DepthComponent | None) -> None:
        """Java ``setDepthComponent``: the depth values (RASTER_DEPTH, RASTER_COLOR_DEPTH; see the module
        doc)."""
        self._check_cap(Raster.ALLOW_DEPTH_COMPONENT_WRITE, "setDepthComponent")
        self._put_depth(self._depth_arg(depth_component, "setDepthComponent"))
        self._geometry_changed()

    def get_depth_component(self) -> DepthComponent | None:
        """Java ``getDepthComponent``."""
        self._check_cap(Raster.ALLOW_DEPTH_COMPONENT_READ, "getDepthComponent")
        return self._depth

    position = java_property("get_position", "set_position")
    type = java_property("get_type", "set_type")
    clip_mode = java_property("get_clip_mode", "set_clip_mode")
    src_offset = java_property("get_src_offset", "set_src_offset")
    size = java_property("get_size", "set_size")
    dst_offset = java_property("get_dst_offset", "set_dst_offset")
    image = java_property("get_image", "set_image")
    depth_component = java_property("get_depth_component", "set_depth_component")

    # -- NodeComponent plumbing ------------------------------------------------------------------------
    def _live_refs(self):
        return tuple(c for c in (self._image, self._depth) if c is not None)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """The image and the depth component are shared or copied by the cloneTree rules."""
        super()._duplicate_attributes(original, force_duplicate)
        self._image = get_node_component(original._image, force_duplicate)
        self._depth = get_node_component(original._depth, force_duplicate)

    def _duplicate_child(self) -> bool:
        return self._duplicate_on_clone_tree or any(c._duplicate_child() for c in self._live_refs())

    def _compute_bounds(self) -> BoundingBox:
        """Java3D ``RasterRetained.computeBoundingBox``: the position, or infinite with CLIP_IMAGE."""
        box = BoundingBox()
        if self._clip_mode == Raster.CLIP_IMAGE:
            box._make_infinite()
        else:
            box.set_lower(*self._position)
            box.set_upper(*self._position)
        return box

    # -- the render contract (scenegraph.render.extract) ----------------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``RasterRetained`` state, for the renderer (no capability is checked).

        ``type``, ``clip_mode``, ``position`` (3 floats, object coordinates), ``src_offset``, ``size``,
        ``dst_offset`` (int pairs), ``image`` (the ImageComponent2D or None) with ``image_components``
        (1 to 4: how the texels expand, as Java3D's ``RasterRetained.initImage`` picks INTENSITY,
        LUMINANCE_ALPHA, RGB or RGBA) and ``image_y_up``, and ``depth_component`` (or None).
        """
        image = self._image
        return {
            "type": self._type, "clip_mode": self._clip_mode, "position": self._position,
            "src_offset": self._src_offset, "size": self._size, "dst_offset": self._dst_offset,
            "image": image, "image_components": image._components() if image is not None else 0,
            "image_y_up": bool(image._y_up) if image is not None else False, "depth_component": self._depth,
        }  # fmt: skip
