"""``Canvas3D.read_raster``: Java3D's ``GraphicsContext3D.readRaster``, a canvas's last frame read into a
Raster.

The Raster says what is read and where it goes (Java3D ``GraphicsContext3D.doReadRaster``,
``JoglPipeline.readRaster``): the region of ``size`` pixels whose upper-left pixel is ``srcOffset`` (pixels
from the canvas's left and top edges); its colour (types RASTER_COLOR, RASTER_COLOR_DEPTH) into the
Raster's ImageComponent2D, its depth (RASTER_DEPTH, RASTER_COLOR_DEPTH) into its DepthComponent.

* Colour: the frame's RGB (3-component image formats) or RGBA (4-component ones) bytes.  Java3D reads them
  into the image's data, which it keeps bottom row first for a ``yUp`` false image: the region lands
  upright in the image's bottom rows (the whole image when it is the region's size, the usual case); for
  a ``yUp`` true image it lands in the top rows, bottom row first (upside down).  Columns from the left.
* Depth: window depth as OpenGL reads it, GL_FLOAT for a DepthComponentFloat (in [0, 1], 1.0 where
  nothing was drawn), GL_UNSIGNED_INT for a DepthComponentInt or DepthComponentNative (scaled to 32 bits),
  in the component's first rows and columns, top row first (Java3D ``retrieveDepth``).
* Pixels of the region outside the canvas are not read (OpenGL leaves them undefined): those of the image
  and the depth component stay as they were.

Differences from Java3D
    * It is a method of the canvas (there is no GraphicsContext3D: immediate mode is out of scope) and
      reads the frame the canvas drew last (``render``, ``renderOffScreenBuffer``, a window frame), at
      once: call it after the frame, or from ``post_swap`` as Java3D's ``ReadRaster`` example does.  The
      frame buffer is shared by every canvas of the process, so when another canvas drew since,
      IllegalStateException is raised.  Before the canvas's first frame nothing is read (as Java3D).
    * Java3D packs the read rows with the Raster's width: an image wider than the Raster gets scrambled
      rows there; here the region fills the image's left columns.
    * A Raster without the image (or depth component) its type reads, or an image with fewer than 3
      components, raises IllegalArgumentException whether the Raster is live or not (Java3D checks the
      components only for a live Raster, and throws a NullPointerException for a missing component).
"""

from __future__ import annotations

import numpy as np

from ..components.depth_component import DepthComponentFloat
from ..components.image_component import _pil
from ..components.raster import Raster
from ..exceptions import IllegalArgumentException, IllegalSharingException, IllegalStateException

__all__ = ["read_raster"]


def _check(raster) -> None:
    """Java3D ``GraphicsContext3D.readRaster`` / ``doReadRaster``'s checks (see the module doc)."""
    if not isinstance(raster, Raster):
        raise TypeError(f"Canvas3D.read_raster takes a Raster, got {type(raster).__name__}")
    image, depth, kind = raster._image, raster._depth, raster._type
    w, h = raster._size
    if kind & Raster.RASTER_COLOR:
        if image is None:
            raise IllegalArgumentException(
                "Canvas3D.read_raster: the Raster (RASTER_COLOR) has no ImageComponent2D"
            )
        if image._by_reference and image._image is None:
            raise IllegalArgumentException(
                "Canvas3D.read_raster: the Raster's ImageComponent2D is in by-reference mode and its image "
                "is null"
            )
        if image._components() < 3:
            raise IllegalArgumentException(
                "Canvas3D.read_raster: the Raster's ImageComponent2D format is not a 3-component format or a "
                "4-component format"
            )
        if raster.is_live() and image.is_live():
            raise IllegalSharingException(
                "Canvas3D.read_raster: the Raster and its ImageComponent2D are part of a live scene graph"
            )
        if image._used_by_off_screen:
            raise IllegalSharingException(
                "Canvas3D.read_raster: the Raster's ImageComponent2D is a Canvas3D's off-screen buffer"
            )
        if w > image._width or h > image._height:
            raise IllegalArgumentException(
                "Canvas3D.read_raster: ImageComponent2D size is smaller than read Raster size"
            )
    if kind & Raster.RASTER_DEPTH:
        if depth is None:
            raise IllegalArgumentException(
                "Canvas3D.read_raster: the Raster (RASTER_DEPTH) has no DepthComponent"
            )
        if w > depth._width or h > depth._height:
            raise IllegalArgumentException(
                "Canvas3D.read_raster: DepthComponent size is smaller than read Raster size"
            )


def read_raster(canvas, raster) -> None:
    """Fill ``raster``'s image and/or depth component from ``canvas``'s last frame (see the module doc)."""
    _check(raster)
    compiler = canvas._compiler
    w, h = raster._size
    if compiler is None or w == 0 or h == 0:  # no frame drawn yet (Java3D: before the first paint)
        return
    from ..backend.offscreen import read_frame  # lazy: the backend loads pyrender and OpenGL

    kind, image, depth = raster._type, raster._image, raster._depth
    color = image._components() if kind & Raster.RASTER_COLOR else 0
    depth_type = None
    if kind & Raster.RASTER_DEPTH:
        depth_type = "float" if isinstance(depth, DepthComponentFloat) else "int"
    x, y = raster._src_offset
    with canvas._draw_lock:  # not between two of this canvas's frames
        out = read_frame(compiler, x, y, w, h, color, depth_type)
    if out is None:
        raise IllegalStateException(
            "Canvas3D.read_raster: the frame buffer no longer holds this canvas's last frame (another canvas "
            "drew since); read right after the canvas's frame, e.g. from post_swap"
        )
    rgb, values, (dx, dy) = out
    if rgb is not None:
        _store_color(image, rgb, dx, dy, h)
    if values is not None:
        depth._fill(values, dx, dy)


def _store_color(image, rgb: np.ndarray, dx: int, dy: int, region_height: int) -> None:
    """Paste the read ``rgb`` (top row first, ``dx``, ``dy`` into the region) where Java3D's readback puts
    it."""
    Image = _pil()
    part = Image.fromarray(np.ascontiguousarray(rgb), "RGBA" if rgb.shape[2] == 4 else "RGB")
    if image._y_up:  # the image's rows are the read rows, bottom row first, from the top
        part = part.transpose(Image.FLIP_TOP_BOTTOM)
        top = region_height - dy - rgb.shape[0]
    else:  # upright, the region's bottom row on the image's bottom row
        top = image._height - region_height + dy
    target = image._image
    if target is None:
        target = Image.new(image._mode(), (image._width, image._height))
    elif not image._by_reference:
        target = target.copy()  # a by-copy component's image is replaced, never changed in place
    target.paste(part.convert(target.mode), (dx, top))
    image._image = target
    image._changed()
