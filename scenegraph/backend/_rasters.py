"""Drawing Java3D Rasters (``shaders/j3d_raster.*``) and reading a frame back (``Canvas3D.read_raster``).

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

Where a Raster goes (:func:`raster_place`, pure numpy; Java3D ``RasterRetained.execute`` /
``computeWinCoord``, ``Canvas3D.textureFill``)
    The position (``RasterData.position`` through ``DrawItem.world``, the view and the projection) is
    rejected when the clip-space ``w <= 0`` or ``|z| > w``; under CLIP_POSITION also when the normalized
    ``x`` or ``y`` is outside [-1, 1].  Its window location is Java3D's ``getPixelLocationFromImagePlate``:
    ``x = (ndc_x + 1) / 2 * W`` pixels from the left, ``y = (1 - ndc_y) / 2 * H - 1`` pixels from the top
    (Java3D's ``screenHeight - 1 - ...``), plus ``dstOffset``; that is the upper-left corner of the drawn
    part of the image, ``srcOffset .. srcOffset + size`` clipped to the image (nothing when that is empty).
    The quad is not snapped to pixels: GL's rasterisation picks the pixels whose centres it covers, and
    each takes the texel under its centre (nearest), as Java3D's textured quad with BASE_LEVEL_POINT does.

Where its depth goes (:func:`depth_place`; Java3D ``RasterRetained.execute``, ``clipImage``,
``computeObjCoord`` and ``JoglPipeline.executeRasterDepth``)
    RASTER_DEPTH and RASTER_COLOR_DEPTH write the DepthComponent's values into the depth buffer, as
    Java3D's ``glDrawPixels(GL_DEPTH_COMPONENT)`` with the draw buffer off does: the window location is
    the colour's (plus ``dstOffset``); under CLIP_IMAGE a location left of or above the window's first
    pixel is moved to 1 and the source offset grows by what was cut (``clipImage``); the point taken back
    to the raster's depth (``getPixelLocationInImagePlate``) becomes the raster position, which is lost
    (nothing drawn) outside the view volume.  Java3D's pixel zoom (1, -1) draws the rows downwards from
    that position, which OpenGL counts from the bottom without Java3D's ``- 1``: the depth's first row is
    the row under the colour's first row.  The size is the Raster's, cut at the DepthComponent's edges
    from the source offset; a negative source offset shortens it without moving it.  Each value is a
    fragment's depth, through the depth test, function and write of the RenderingAttributes; floats are
    clamped to [0, 1], ints are ``c / (2**32 - 1)`` (GL's conversion of GL_UNSIGNED_INT).  Differences
    from Java3D: a DepthComponentFloat is drawn too (Java3D's ``execute`` casts every DepthComponent to
    its int class and fails on a float one); the values reach the depth buffer through ``gl_FragDepth``,
    which rounds them to the depth buffer's bits as a depth in [0, 1] (within one step of a 24-bit buffer
    of what Mesa's ``glDrawPixels`` stores).

How (:class:`RasterDrawer`)
    One screen-aligned quad per Raster at the position's normalized device depth, drawn after the opaque
    shapes (rasters without blending transparency) and after the transparent ones (rasters with it),
    in scene order: depth test, function and write and the alpha test from RenderingAttributes, blending
    from TransparencyAttributes (depth writes off in the transparent pass when the View freezes them), the
    texel times ``(1, 1, 1, 1 - transparency)``; no culling, filled, no polygon offset, stencil, fog or
    clip planes.  Each ImageComponent2D is one GL texture (its texels expanded as Java3D's
    ``RasterRetained.initImage`` picks the texture format: INTENSITY, LUMINANCE_ALPHA, RGB, RGBA), kept
    while its revision stays the same and deleted once the component is garbage collected.

Reading back (:func:`read_framebuffer`)
    The colour and depth of a region of the frame last drawn, read from the renderer's single-sample
    framebuffer as Java3D's ``JoglPipeline.readRaster`` reads them: ``glReadPixels`` of GL_RGB / GL_RGBA
    unsigned bytes, and of GL_DEPTH_COMPONENT as GL_FLOAT (window depth in [0, 1]) or GL_UNSIGNED_INT
    (the depth scaled to 32 bits), rows returned top row first.
"""

from __future__ import annotations

import os
import weakref

import numpy as np

from .platform import choose_platform

choose_platform()  # before anything imports OpenGL

import pyrender  # noqa: E402
from OpenGL import GL  # noqa: E402

__all__ = ["RasterDrawer", "depth_place", "draw_rasters", "raster_place", "read_framebuffer"]

SHADER_DIR = os.path.join(os.path.dirname(__file__), "shaders")

_COLOR, _DEPTH, _CLIP_IMAGE = 1, 2, 1
_DEPTH_FUNCS = (GL.GL_ALWAYS, GL.GL_NEVER, GL.GL_EQUAL, GL.GL_NOTEQUAL, GL.GL_LESS, GL.GL_LEQUAL,
                GL.GL_GREATER,
                GL.GL_GEQUAL)  # fmt: skip
_BLEND_FUNCS = (GL.GL_ZERO, GL.GL_ONE, GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA, GL.GL_DST_COLOR,
                GL.GL_ONE_MINUS_DST_COLOR, GL.GL_SRC_COLOR, GL.GL_ONE_MINUS_SRC_COLOR)  # fmt: skip
_CLIP_DISTANCES = 8  # GL_CLIP_DISTANCE0.. the forward pass may have left on (ModelClip)


def raster_place(raster, world, view, projection, width: int, height: int, image_size) -> dict | None:
    """Where ``raster`` (a RasterData) is drawn on a ``width`` x ``height`` window, or None (nothing drawn).

    ``world``, ``view``, ``projection``: (4, 4) matrices (the item's local-to-vworld, vworld-to-eye,
    eye-to-clip); ``image_size``: the image's ``(w, h)``.  Returns ``x``, ``y`` (the upper-left corner in
    pixels from the window's left and top edges, not rounded), ``width``, ``height`` (pixels drawn),
    ``src`` (first column, first row, end column, end row of the image drawn, rows as ``srcOffset`` counts
    them) and ``depth`` (normalized device z).
    """
    p = np.asarray(projection, np.float64) @ (
        np.asarray(view, np.float64) @ (np.asarray(world, np.float64) @ np.array([*raster.position, 1.0]))
    )
    w = p[3]
    if not w > 0.0 or p[2] > w or -p[2] > w:
        return None
    ndc = p[:3] / w
    if raster.clip_mode != _CLIP_IMAGE and not (-1.0 <= ndc[0] <= 1.0 and -1.0 <= ndc[1] <= 1.0):
        return None
    iw, ih = image_size
    sx, sy = raster.src_offset
    min_x, min_y, max_x, max_y = sx, sy, sx + raster.size[0], sy + raster.size[1]
    if min_x >= iw or min_y >= ih or max_x <= 0 or max_y <= 0:
        return None
    min_x, min_y, max_x, max_y = max(min_x, 0), max(min_y, 0), min(max_x, iw), min(max_y, ih)
    if max_x <= min_x or max_y <= min_y:
        return None
    x = (ndc[0] + 1.0) * 0.5 * width + raster.dst_offset[0]
    y = (1.0 - ndc[1]) * 0.5 * height - 1.0 + raster.dst_offset[1]
    return {"x": float(x), "y": float(y), "width": max_x - min_x, "height": max_y - min_y,
            "src": (min_x, min_y, max_x, max_y), "depth": float(ndc[2])}  # fmt: skip


def depth_place(raster, world, view, projection, width: int, height: int, depth_size) -> dict | None:
    """Where ``raster``'s DepthComponent (of ``depth_size`` ``(w, h)``) is drawn, or None (nothing drawn).

    Returns ``x``, ``top`` (the first value's upper-left corner, in pixels from the window's left edge and,
    GL's way, from its bottom edge), ``width``, ``height`` (values drawn) and ``src`` (first column, first
    row, end column, end row of the values drawn).  See the module doc.
    """
    p = np.asarray(projection, np.float64) @ (
        np.asarray(view, np.float64) @ (np.asarray(world, np.float64) @ np.array([*raster.position, 1.0]))
    )
    w = p[3]
    if not w > 0.0 or p[2] > w or -p[2] > w:
        return None
    ndc = p[:3] / w
    if raster.clip_mode != _CLIP_IMAGE and not (-1.0 <= ndc[0] <= 1.0 and -1.0 <= ndc[1] <= 1.0):
        return None
    x = (ndc[0] + 1.0) * 0.5 * width + raster.dst_offset[0]  # Java3D's winCoord (AWT rows, from the top)
    y = (1.0 - ndc[1]) * 0.5 * height - 1.0 + raster.dst_offset[1]
    sx, sy = raster.src_offset
    if raster.clip_mode == _CLIP_IMAGE and not (x > 0.0 and y > 0.0):  # RasterRetained.clipImage
        cx, cy = sx, sy
        if x < 1.0:
            cx, x = int(-x) + 1, 1.0
        if y < 1.0:
            cy, y = int(-y) + 1, 1.0
        sx, sy = max(cx, sx), max(cy, sy)
    # the raster position: back at the raster's depth under that pixel, so at the same window point, and
    # OpenGL's window rows count from the bottom edge without Java3D's "- 1"
    gl_x, gl_y = x, height - 1.0 - y
    if not (0.0 <= gl_x <= width and 0.0 <= gl_y <= height):  # outside the view volume: no raster position
        return None
    dw, dh = depth_size
    spans = []
    for offset, size, total in ((sx, raster.size[0], dw), (sy, raster.size[1], dh)):
        if offset >= 0:  # JoglPipeline.executeRasterDepth
            size = min(size, total - offset)
            first = offset
        else:
            size = min(size + offset, total)
            first = 0
        if size <= 0:
            return None
        spans.append((first, size))
    (c0, cw), (r0, rh) = spans
    return {"x": float(gl_x), "top": float(gl_y), "width": cw, "height": rh, "src": (c0, r0, c0 + cw, r0 + rh)}


def is_blended(appearance) -> bool:
    """Whether a Raster with ``appearance`` is drawn in the transparent pass (Java3D
    ``RenderMolecule.isOpaque``
    for rasters: a TransparencyAttributes mode that blends)."""
    return bool(appearance.blended or appearance.transparency > 0.0)


def draw_rasters(renderer, frame, state, info, blended: bool) -> None:
    """The forward pass's hook (:func:`._forward.draw_frame`): draw the frame's rasters (``info.rasters``)
    of one pass, ``blended`` or not, with ``renderer.sg_rasters``; ``state`` (the pass's GL state cache) is
    forgotten after, as the draws change GL state behind it."""
    if not info.rasters:
        return
    frozen = blended and info.freeze_transparent
    renderer.sg_draw_calls += renderer.sg_rasters.draw(
        info.rasters, frame.V, frame.P, renderer.viewport_width, renderer.viewport_height, blended, frozen
    )
    state.forget()


class RasterDrawer:
    """The program, the empty VAO and the image textures of one GL context."""

    def __init__(self) -> None:
        self._cache = pyrender.shader_program.ShaderProgramCache(shader_dir=SHADER_DIR)
        self._vao = None
        self._locs: dict = {}
        # id(image component) -> (revision, texture id, (w, h), components, weak reference to the component)
        self._textures: dict = {}
        # id(depth component) -> (revision, texture id, (w, h), None, weak reference to the component)
        self._depths: dict = {}

    def _drop_dead(self) -> None:
        for cache in (self._textures, self._depths):
            dead = [key for key, entry in cache.items() if entry[4]() is None]
            for key in dead:
                GL.glDeleteTextures(np.array([cache.pop(key)[1]], np.uint32))

    def _depth_texture(self, raster):
        """``(texture id, (w, h))`` of the raster's DepthComponent as a GL_R32F texture of window depths
        (row 0 its top row), uploaded when new or changed; (None, None) when it holds no values."""
        component = raster.depth_component
        entry = self._depths.get(id(component))
        if entry is not None and entry[4]() is component and entry[0] == raster.depth_revision:
            return entry[1], entry[2]
        if entry is not None:
            del self._depths[id(component)]
            GL.glDeleteTextures(np.array([entry[1]], np.uint32))
        values = np.ascontiguousarray(component.render_depth(), np.float32)
        h, w = values.shape
        if not w or not h:
            return None, None
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_R32F, w, h, 0, GL.GL_RED, GL.GL_FLOAT, values)
        for name in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, name, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LEVEL, 0)
        self._depths[id(component)] = (raster.depth_revision, tex, (w, h), None, weakref.ref(component))
        return tex, (w, h)

    def _texture(self, raster):
        """``(texture id, (w, h))`` of the raster's image, uploaded when new or changed; (None, None): no
        image."""
        component = raster.image
        entry = self._textures.get(id(component))
        if (
            entry is not None
            and entry[4]() is component
            and entry[0] == raster.image_revision
            and entry[3] == raster.image_components
        ):
            return entry[1], entry[2]
        if entry is not None:
            del self._textures[id(component)]
            GL.glDeleteTextures(np.array([entry[1]], np.uint32))
        rgba = component.render_rgba()
        if rgba is None:
            return None, None
        if raster.image_components == 1:  # INTENSITY: (I, I, I, I)
            rgba = rgba.copy()
            rgba[..., 3] = rgba[..., 0]
        h, w = rgba.shape[:2]
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(
            GL.GL_TEXTURE_2D,
            0,
            GL.GL_RGBA8,
            w,
            h,
            0,
            GL.GL_RGBA,
            GL.GL_UNSIGNED_BYTE,
            np.ascontiguousarray(rgba),
        )
        for name in (GL.GL_TEXTURE_MIN_FILTER, GL.GL_TEXTURE_MAG_FILTER):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, name, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LEVEL, 0)
        self._textures[id(component)] = (
            raster.image_revision,
            tex,
            (w, h),
            raster.image_components,
            weakref.ref(component),
        )
        return tex, (w, h)

    def _program(self):
        program = self._cache.get_program("j3d_raster.vert", "j3d_raster.frag")
        if not program._in_context():
            program._add_to_context()
            self._locs = {}
        if self._vao is None:
            self._vao = GL.glGenVertexArrays(1)
        return program

    def _loc(self, pid: int, name: str) -> int:
        loc = self._locs.get(name)
        if loc is None:
            loc = self._locs[name] = GL.glGetUniformLocation(pid, name)
        return loc

    def draw(self, items, view, projection, width: int, height: int, blended: bool, frozen: bool) -> int:
        """Draw the rasters of ``items`` (shown DrawItems with ``rasters``) whose appearance is ``blended``
        or not; ``frozen``: depth writes off (the transparent pass under depthBufferFreezeTransparent).
        Returns how many were drawn.  Leaves the GL state as it found it only where the forward pass does
        not set it again (the caller forgets its state cache after)."""
        self._drop_dead()
        todo = []
        for item in items:
            app = item.appearance
            if is_blended(app) != blended:
                continue
            for raster in item.rasters:
                if (raster.type & _COLOR and raster.image is not None) or (
                    raster.type & _DEPTH and raster.depth_component is not None
                ):
                    todo.append((item, raster))
        if not todo:
            return 0
        program = self._program()
        pid = program._program_id
        program._bind()
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glUniform1i(self._loc(pid, "image"), 0)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glDisable(GL.GL_STENCIL_TEST)
        for cap in (GL.GL_POLYGON_OFFSET_FILL, GL.GL_POLYGON_OFFSET_LINE, GL.GL_POLYGON_OFFSET_POINT):
            GL.glDisable(cap)
        for i in range(_CLIP_DISTANCES):
            GL.glDisable(GL.GL_CLIP_DISTANCE0 + i)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        GL.glBindVertexArray(self._vao)
        drawn = 0
        for item, raster in todo:
            if raster.type & _COLOR and raster.image is not None:  # Java3D: the colour, then the depth
                tex, size = self._texture(raster)
                place = None if tex is None else raster_place(
                    raster, item.world, view, projection, width, height, size
                )
                if place is not None:
                    self._draw_one(pid, tex, raster, place, item.appearance, width, height, blended, frozen)
                    drawn += 1
            if raster.type & _DEPTH and raster.depth_component is not None:
                tex, size = self._depth_texture(raster)
                place = None if tex is None else depth_place(
                    raster, item.world, view, projection, width, height, size
                )
                if place is not None:
                    self._draw_depth(pid, tex, place, item.appearance, width, height, frozen)
                    drawn += 1
        GL.glBindVertexArray(0)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
        GL.glUseProgram(0)
        GL.glDisable(GL.GL_BLEND)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_TRUE)
        return drawn

    def _draw_depth(self, pid, tex, place, app, width, height, frozen) -> None:
        """The depth values of ``place`` (:func:`depth_place`) as fragments' depths, colour writes off."""
        left, top = place["x"], place["top"]
        right, bottom = left + place["width"], top - place["height"]
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glUniform4f(self._loc(pid, "rect"), 2.0 * left / width - 1.0, 2.0 * bottom / height - 1.0,
                       2.0 * right / width - 1.0, 2.0 * top / height - 1.0)  # fmt: skip
        GL.glUniform1f(self._loc(pid, "depth"), 0.0)
        GL.glUniform2f(self._loc(pid, "origin"), left, top)
        GL.glUniform4i(self._loc(pid, "src"), *place["src"])
        GL.glUniform1i(self._loc(pid, "y_up"), 0)
        GL.glUniform1i(self._loc(pid, "mode"), 1)
        GL.glUniform1i(self._loc(pid, "alpha_function"), 0)
        (GL.glEnable if app.depth_test else GL.glDisable)(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(_DEPTH_FUNCS[app.depth_function])
        GL.glDepthMask(bool(app.depth_write and not frozen))
        GL.glDisable(GL.GL_BLEND)
        GL.glColorMask(False, False, False, False)
        GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, 4)
        GL.glColorMask(True, True, True, True)
        GL.glUniform1i(self._loc(pid, "mode"), 0)

    def _draw_one(self, pid, tex, raster, place, app, width, height, blended, frozen) -> None:
        left, top = place["x"], height - place["y"]  # GL window coordinates (y up) of the upper-left corner
        right, bottom = left + place["width"], top - place["height"]
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glUniform4f(
            self._loc(pid, "rect"),
            2.0 * left / width - 1.0,
            2.0 * bottom / height - 1.0,
            2.0 * right / width - 1.0,
            2.0 * top / height - 1.0,
        )
        GL.glUniform1f(self._loc(pid, "depth"), place["depth"])
        GL.glUniform2f(self._loc(pid, "origin"), left, top)
        GL.glUniform4i(self._loc(pid, "src"), *place["src"])
        GL.glUniform1i(self._loc(pid, "y_up"), int(raster.image_y_up))
        GL.glUniform1f(self._loc(pid, "alpha"), 1.0 - float(app.transparency))
        GL.glUniform1i(self._loc(pid, "alpha_function"), int(app.alpha_function))
        GL.glUniform1f(self._loc(pid, "alpha_value"), float(app.alpha_value))
        (GL.glEnable if app.depth_test else GL.glDisable)(GL.GL_DEPTH_TEST)
        GL.glDepthFunc(_DEPTH_FUNCS[app.depth_function])
        GL.glDepthMask(bool(app.depth_write and not frozen))
        if blended:
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFunc(_BLEND_FUNCS[app.src_blend], _BLEND_FUNCS[app.dst_blend])
        else:
            GL.glDisable(GL.GL_BLEND)
        GL.glDrawArrays(GL.GL_TRIANGLE_STRIP, 0, 4)


def read_framebuffer(
    renderer, x: int, y: int, width: int, height: int, color: int = 0, depth: str | None = None
):
    """Read a region of the frame ``renderer`` (a :class:`._renderer.SampledRenderer`) drew last.

    ``x``, ``y``: the region's upper-left pixel from the window's left and top edges; ``color``: 0 (none), 3
    (GL_RGB) or 4 (GL_RGBA) components; ``depth``: None, ``"float"`` or ``"int"``.  Returns ``(rgb, depth,
    (dx, dy))``: ``rgb`` (h, w, c) uint8 or None, ``depth`` (h, w) float32 / uint32 or None, top row first,
    covering the part of the region inside the window (pixels outside it are not read; both None when
    none is inside), which starts ``(dx, dy)`` pixels into the region.
    """
    win_w, win_h = (
        renderer._main_fb_dims
        if renderer._main_fb is not None
        else (renderer.viewport_width, renderer.viewport_height)
    )
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + width, win_w), min(y + height, win_h)
    if x1 <= x0 or y1 <= y0:
        return None, None, (0, 0)
    w, h = x1 - x0, y1 - y0
    gl_y = win_h - y1  # the region's bottom row, GL's rows counted from the bottom
    if renderer._main_fb is not None:
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, renderer._main_fb_ms)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, renderer._main_fb)
        if depth is not None:  # the frame's depth reaches the single-sample buffer only when it was read
            GL.glBlitFramebuffer(
                0, 0, win_w, win_h, 0, 0, win_w, win_h, GL.GL_DEPTH_BUFFER_BIT, GL.GL_NEAREST
            )
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, renderer._main_fb)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    rgb = values = None
    if color:
        fmt = GL.GL_RGBA if color == 4 else GL.GL_RGB
        raw = GL.glReadPixels(x0, gl_y, w, h, fmt, GL.GL_UNSIGNED_BYTE)
        rgb = _array(raw, np.uint8).reshape(h, w, color)[::-1].copy()
    if depth is not None:
        kind, dtype = (GL.GL_FLOAT, np.float32) if depth == "float" else (GL.GL_UNSIGNED_INT, np.uint32)
        raw = GL.glReadPixels(x0, gl_y, w, h, GL.GL_DEPTH_COMPONENT, kind)
        values = _array(raw, dtype).reshape(h, w)[::-1].copy()
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    return rgb, values, (x0 - x, y0 - y)


def _array(raw, dtype) -> np.ndarray:
    """What ``glReadPixels`` returned (bytes or an array, by PyOpenGL version and type) as a flat ``dtype``
    array."""
    if isinstance(raw, np.ndarray):
        return np.ascontiguousarray(raw).view(dtype).reshape(-1) if raw.dtype != dtype else raw.reshape(-1)
    return np.frombuffer(raw, dtype)
