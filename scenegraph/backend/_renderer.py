"""pyrender's Renderer with a chosen MSAA sample count and an optional depth readback.

Imported lazily (it imports pyrender, hence OpenGL): :func:`choose_platform`
runs first.

pyrender 0.2.2 (``pyrender2``) renders offscreen into a multisampled
framebuffer whose sample count is hard-coded to 4 in
``Renderer._configure_main_framebuffer``, then blits it into a single-sample
framebuffer and always reads depth back in ``_read_main_framebuffer``.  The
subclass below changes only that:

* ``samples`` (0 = no multisampling, Java3D's default; 4 = pyrender's stock)
  re-specifies the storage of the two multisample renderbuffers right after
  pyrender creates them, and recreates the framebuffer when it changes.
* ``read_depth`` False skips the depth blit and the depth ``glReadPixels``.
  When depth is read it is linearised for the camera actually used (pyrender's
  own formula is the perspective one, wrong for an orthographic camera).
* Per-primitive point size and line width (pyrender has one point size per
  renderer and never sets the line width).
* The forward pass: a Scene carrying ``sg_frame`` (a :class:`._forward.FrameInfo`,
  set by :class:`._scene_state.SceneState`) is drawn by :func:`._forward.draw_frame`
  - Java3D's fixed-function lighting, fog, Background and transparency
  passes through this package's shaders - instead of pyrender's PBR pass.
  Any other Scene (a plain pyrender one) still gets pyrender's own pass, so
  pyrender's PBR stays available, and glTF PBR primitives inside a Java3D
  frame are drawn with pyrender's PBR program.

The first two apply to framebuffer platforms (EGL).  On OSMesa pyrender draws
into the context's own buffer: no MSAA, depth always read, and linearised
with pyrender's perspective formula (untested here: libosmesa6 is not
installed on the project's machines).
"""

from __future__ import annotations

import os

import numpy as np

from .platform import check_context_current, choose_platform

choose_platform()  # before pyrender imports OpenGL

import pyrender  # noqa: E402
from OpenGL import GL  # noqa: E402

from . import _forward  # noqa: E402
from ._background import BackgroundDrawer  # noqa: E402
from ._forward import Programs  # noqa: E402

__all__ = ["FLAT", "SampledRenderer", "linear_depth", "make_pyrender_offscreen"]

FLAT = pyrender.RenderFlags.FLAT

_STOCK_SAMPLES = 4  # what pyrender.Renderer._configure_main_framebuffer allocates


class SampledRenderer(pyrender.Renderer):
    """``pyrender.Renderer`` whose offscreen framebuffer has ``samples`` samples (0 = no MSAA)."""

    def __init__(self, viewport_width, viewport_height, point_size=1.0):
        super().__init__(viewport_width, viewport_height, point_size)
        self.samples = 0
        self.read_depth = True
        self.orthographic = False
        self._fb_config = None
        self.sg_programs = Programs()
        self.sg_state = _forward._State()
        self.sg_backgrounds = BackgroundDrawer()

    # -- the Java3D forward pass ------------------------------------------------------------------------
    def _forward_pass(self, scene, flags, seg_node_map=None):
        info = getattr(scene, "sg_frame", None)
        if info is None or flags & (pyrender.RenderFlags.SEG | pyrender.RenderFlags.DEPTH_ONLY):
            return super()._forward_pass(scene, flags, seg_node_map=seg_node_map)
        _forward.draw_frame(self, scene, info, flags)
        if flags & pyrender.RenderFlags.OFFSCREEN:
            return self._read_main_framebuffer(scene, flags)
        return None

    def delete(self):
        self.sg_programs.clear()
        super().delete()

    # -- MSAA -------------------------------------------------------------------------------------------
    def _configure_main_framebuffer(self):
        want = (self.viewport_width, self.viewport_height, self.samples)
        if self._main_fb is not None and self._fb_config != want:
            self._delete_main_framebuffer()
        super()._configure_main_framebuffer()
        if self._fb_config != want:
            if self.samples != _STOCK_SAMPLES:
                w, h = self.viewport_width, self.viewport_height
                for rb, fmt in ((self._main_cb_ms, GL.GL_RGBA), (self._main_db_ms, GL.GL_DEPTH_COMPONENT24)):
                    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
                    GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, self.samples, fmt, w, h)
            self._fb_config = want

    def _delete_main_framebuffer(self):
        super()._delete_main_framebuffer()
        self._fb_config = None

    # -- readback ---------------------------------------------------------------------------------------
    def _read_main_framebuffer(self, scene, flags):
        w, h = self._main_fb_dims
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb_ms)
        GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, self._main_fb)
        GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
        depth = None
        if self.read_depth:
            GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL.GL_DEPTH_BUFFER_BIT, GL.GL_NEAREST)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb)
        if self.read_depth:
            raw = GL.glReadPixels(0, 0, w, h, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT)
            cam = scene.main_camera_node.camera
            depth = linear_depth(np.frombuffer(raw, np.float32).reshape(h, w)[::-1], cam.znear,
                                 cam.zfar, self.orthographic)
        rgba = bool(flags & pyrender.RenderFlags.RGBA)
        fmt, ch = (GL.GL_RGBA, 4) if rgba else (GL.GL_RGB, 3)
        raw = GL.glReadPixels(0, 0, w, h, fmt, GL.GL_UNSIGNED_BYTE)
        color = np.frombuffer(raw, np.uint8).reshape(h, w, ch)[::-1]
        return color, depth

    # -- per-primitive point size / line width ----------------------------------------------------------
    def _bind_and_draw_primitive(self, primitive, pose, program, flags):
        width = getattr(primitive, "sg_line_width", 1.0)
        if primitive.mode == 0:
            self.point_size = getattr(primitive, "sg_point_size", self.point_size)
        elif width != 1.0:
            GL.glLineWidth(width)
        super()._bind_and_draw_primitive(primitive, pose, program, flags)
        if width != 1.0 and primitive.mode != 0:
            GL.glLineWidth(1.0)


def linear_depth(d: np.ndarray, znear: float, zfar: float | None, orthographic: bool) -> np.ndarray:
    """Window depth in [0, 1] -> eye-space distance along the view axis; 0 where nothing was drawn.

    Parameters
    ----------
    d : (h, w) float32
        Depth-buffer values (1.0 = cleared).
    znear, zfar : float
        The camera's clip distances (``zfar`` None: pyrender's infinite perspective).
    orthographic : bool
        The depth buffer of an orthographic projection is linear in z.
    """
    hit = d < 1.0
    out = np.zeros(d.shape, np.float32)
    z = d[hit].astype(np.float64)
    if orthographic:
        out[hit] = znear + z * (zfar - znear)
    elif zfar is None:
        out[hit] = 2.0 * znear / (1.0 - (2.0 * z - 1.0))
    else:
        ndc = 2.0 * z - 1.0
        out[hit] = 2.0 * znear * zfar / (zfar + znear - ndc * (zfar - znear))
    return out


class _PyrenderOffscreen(pyrender.OffscreenRenderer):
    """``pyrender.OffscreenRenderer`` driving a :class:`SampledRenderer` instead of the stock one."""

    def _create(self):
        super()._create()
        check_context_current(os.environ.get("PYOPENGL_PLATFORM", "egl"))
        self._renderer = SampledRenderer(self.viewport_width, self.viewport_height)


def make_pyrender_offscreen(width: int, height: int) -> pyrender.OffscreenRenderer:
    """Create the one pyrender offscreen renderer of this process (one GL context)."""
    return _PyrenderOffscreen(width, height)
