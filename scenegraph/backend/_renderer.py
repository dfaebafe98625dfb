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
  renderer and never sets the line width), set by the forward pass from each
  primitive's :class:`._meshes.PrimitiveStyle`.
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

Recovery (:meth:`SampledRenderer.sg_recover`)
    pyrender leaves a half-built framebuffer behind when a renderbuffer
    allocation fails (and its ``_configure_main_framebuffer`` then fails on
    every later frame), and meshes half-uploaded when an upload fails.  After
    any error in a frame the renderer deletes its framebuffer, every uploaded
    mesh and texture (they are uploaded again by the next frame) and puts the
    GL state back to the frame-start defaults; ``_delete_main_framebuffer``
    deletes only the objects that exist.

The context on the calling thread (:class:`_PyrenderOffscreen`)
    ``acquire()`` makes the context current on the calling thread (nested
    calls count), ``release()`` releases it when the count reaches 0: EGL
    ``eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT)``,
    OSMesa ``OSMesaMakeCurrent(NULL, NULL, ...)`` (untested here).  Both are
    called with :data:`.offscreen.GL_LOCK` held; ``render`` does both around
    pyrender's frame and turns any error into an
    :class:`~scenegraph.exceptions.IllegalRenderingStateException` after
    recovering.
"""

from __future__ import annotations

import os
import threading

import numpy as np

from ..exceptions import IllegalRenderingStateException
from ._process import GL_LOCK
from .platform import check_context_current, choose_platform

choose_platform()  # before pyrender imports OpenGL

import OpenGL  # noqa: E402
import pyrender  # noqa: E402
from OpenGL import GL  # noqa: E402
from OpenGL import error as gl_error  # noqa: E402

from . import _forward  # noqa: E402
from ._background import BackgroundDrawer  # noqa: E402
from ._rasters import RasterDrawer  # noqa: E402
from ._forward import Programs  # noqa: E402
from ._instances import InstanceBuffers  # noqa: E402

__all__ = ["FLAT", "SampledRenderer", "linear_depth", "make_pyrender_offscreen", "read_gl_limits",
           "read_gl_strings"]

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
        self.sg_instances = InstanceBuffers()
        #: GL draw calls of the frame being drawn (``OffscreenRenderer.stats["draw_calls"]``).
        self.sg_draw_calls = 0
        self.sg_backgrounds = BackgroundDrawer()
        self.sg_rasters = RasterDrawer()  # Java3D Rasters (._rasters)
        #: ``(pyrender Scene, FrameInfo)`` of the Java3D frame being drawn (``OffscreenRenderer.draw``).
        self.sg_frame = None
        #: The seam's ShaderErrorReports of the frame being drawn (``OffscreenRenderer.draw``), or None.
        self.sg_errors = None
        #: The world matrix of the primitive pyrender's PBR program is drawing (light sorting).
        self.sg_pbr_pose = None

    # -- the Java3D forward pass ------------------------------------------------------------------------
    def _forward_pass(self, scene, flags, seg_node_map=None):
        frame = self.sg_frame
        info = frame[1] if frame is not None and frame[0] is scene else None
        if info is None or flags & (pyrender.RenderFlags.SEG | pyrender.RenderFlags.DEPTH_ONLY):
            return super()._forward_pass(scene, flags, seg_node_map=seg_node_map)
        _forward.draw_frame(self, scene, info, flags)
        if flags & pyrender.RenderFlags.OFFSCREEN:
            return self._read_main_framebuffer(scene, flags)
        return None

    def _sorted_nodes_by_distance(self, scene, nodes, compare_node):
        # pyrender measures from the drawn node's pose; ours stay at the identity (the pose is the DrawItem's)
        if self.sg_pbr_pose is None:
            return super()._sorted_nodes_by_distance(scene, nodes, compare_node)
        origin = np.asarray(self.sg_pbr_pose)[:3, 3]
        return sorted(nodes, key=lambda n: np.linalg.norm(scene.get_pose(n)[:3, 3] - origin))

    def delete(self):
        self.sg_programs.clear()
        self.sg_instances.clear()
        super().delete()

    # -- recovery after a failed frame ------------------------------------------------------------------
    def sg_recover(self, scene=None) -> None:
        """Bring the renderer and the current GL context back to a clean state (never raises).

        Deletes the main framebuffer, every uploaded mesh primitive and
        texture (those pyrender tracks and those of ``scene``, which a failed
        upload may have left untracked) so that the next frame uploads afresh,
        resets the GL state and the forward pass's state caches, and clears
        pending GL errors.
        """
        _attempt(_drain_gl_errors)
        _attempt(self._delete_main_framebuffer)
        self._main_fb = self._main_cb = self._main_db = None  # whatever the deletion did
        self._main_fb_ms = self._main_cb_ms = self._main_db_ms = None
        self._main_fb_dims, self._fb_config = (None, None), None
        _attempt(lambda: self._unload(scene))
        self._meshes, self._mesh_textures = set(), set()
        _attempt(self.sg_instances.clear)
        self.sg_instances.forget()
        _attempt(lambda: _forward.reset_gl_state(self))
        self.sg_state.forget()
        self.sg_programs.forget_units()
        _attempt(_drain_gl_errors)

    def _unload(self, scene) -> None:
        """Delete every mesh primitive and texture in the context that pyrender or ``scene`` knows of."""
        meshes = set(self._meshes)
        if scene is not None:
            meshes |= set(scene.meshes)
        textures = set(self._mesh_textures)
        for mesh in meshes:
            for prim in mesh.primitives:
                if prim.material is not None:
                    textures |= set(prim.material.textures)
                if prim._in_context():
                    _attempt(prim.delete)
                    prim._vaid, prim._buffers = None, []  # even if GL refused: uploaded again next frame
        for texture in textures:
            if texture._in_context():
                _attempt(texture.delete)
                texture._texid = None

    # -- MSAA -------------------------------------------------------------------------------------------
    def _configure_main_framebuffer(self):
        want = (self.viewport_width, self.viewport_height, self.samples)
        if self._main_fb is not None and self._fb_config != want:
            self._delete_main_framebuffer()
        super()._configure_main_framebuffer()
        if self._fb_config != want:
            w, h = self.viewport_width, self.viewport_height
            if self.samples != _STOCK_SAMPLES:
                GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, self._main_cb_ms)
                GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, self.samples, GL.GL_RGBA, w, h)
            # depth with a stencil (DecalGroup, Java3D's decal1stChildSetup): 24 depth bits as before
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, self._main_db_ms)
            GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, self.samples, GL.GL_DEPTH24_STENCIL8, w, h)
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, self._main_db)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, w, h)
            for fb, rb in ((self._main_fb_ms, self._main_db_ms), (self._main_fb, self._main_db)):
                GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, fb)
                GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT,
                                             GL.GL_RENDERBUFFER, rb)
            self._fb_config = want

    def _delete_main_framebuffer(self):
        # pyrender's deletes all six objects as pairs and fails on a half-built framebuffer
        fbs = [n for n in (self._main_fb, self._main_fb_ms) if n is not None]
        rbs = [n for n in (self._main_cb, self._main_cb_ms, self._main_db, self._main_db_ms) if n is not None]
        try:
            if fbs:
                GL.glDeleteFramebuffers(len(fbs), np.array(fbs, np.uint32))
            if rbs:
                GL.glDeleteRenderbuffers(len(rbs), np.array(rbs, np.uint32))
        finally:
            self._main_fb = self._main_cb = self._main_db = None
            self._main_fb_ms = self._main_cb_ms = self._main_db_ms = None
            self._main_fb_dims = (None, None)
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


def _attempt(step) -> None:
    """Run one recovery step; a failure (the context may be in a bad state) must not stop the others."""
    try:
        step()
    except Exception:  # noqa: BLE001 - recovery is best effort by design; the original error is raised
        pass


def _drain_gl_errors() -> None:
    for _ in range(64):  # GL keeps one flag per error kind: a handful at most
        if GL.glGetError() == GL.GL_NO_ERROR:
            return


def read_gl_limits() -> dict:
    """The current context's size limits (see :func:`.offscreen.gl_limits`)."""
    rb = int(GL.glGetIntegerv(GL.GL_MAX_RENDERBUFFER_SIZE))
    vw, vh = (int(v) for v in np.ravel(GL.glGetIntegerv(GL.GL_MAX_VIEWPORT_DIMS))[:2])
    samples = int(GL.glGetIntegerv(GL.GL_MAX_SAMPLES))
    if os.environ.get("PYOPENGL_PLATFORM") == "osmesa":  # pyrender draws into the context's buffer
        canvas = (vw, vh)
    else:
        canvas = (min(rb, vw), min(rb, vh))
    return {"max_renderbuffer_size": rb, "max_viewport_dims": (vw, vh), "max_samples": samples,
            "max_canvas": canvas}


_GL_ERRORS = {0x0500: "GL_INVALID_ENUM", 0x0501: "GL_INVALID_VALUE", 0x0502: "GL_INVALID_OPERATION",
              0x0503: "GL_STACK_OVERFLOW", 0x0504: "GL_STACK_UNDERFLOW", 0x0505: "GL_OUT_OF_MEMORY",
              0x0506: "GL_INVALID_FRAMEBUFFER_OPERATION",
              **dict(enumerate(("EGL_NOT_INITIALIZED", "EGL_BAD_ACCESS", "EGL_BAD_ALLOC",
                                "EGL_BAD_ATTRIBUTE", "EGL_BAD_CONFIG", "EGL_BAD_CONTEXT",
                                "EGL_BAD_CURRENT_SURFACE", "EGL_BAD_DISPLAY", "EGL_BAD_MATCH",
                                "EGL_BAD_NATIVE_PIXMAP", "EGL_BAD_NATIVE_WINDOW", "EGL_BAD_PARAMETER",
                                "EGL_BAD_SURFACE", "EGL_CONTEXT_LOST"), start=0x3001))}


def read_gl_strings() -> dict:
    """The current context's ``renderer``, ``version``, ``vendor`` GL strings and the ``pyopengl`` version."""

    def text(name):
        value = GL.glGetString(name)
        return value.decode("ascii", "replace") if value else "?"

    return {"renderer": text(GL.GL_RENDERER), "version": text(GL.GL_VERSION), "vendor": text(GL.GL_VENDOR),
            "pyopengl": OpenGL.__version__}


def describe_error(exc: BaseException) -> str:
    """One line for a GL/EGL error or any other exception (the OpenGL call, the error name and code)."""
    if isinstance(exc, gl_error.GLError):
        operation = getattr(getattr(exc, "baseOperation", None), "__name__", None) or "a GL call"
        description = exc.description
        if isinstance(description, bytes):
            description = description.decode("ascii", "replace")
        try:
            code = int(exc.err)
        except (TypeError, ValueError):
            code = exc.err
        name = _GL_ERRORS.get(code, "error")
        detail = f": {description}" if description else ""
        return f"{type(exc).__name__} {name} ({code}{detail}) in {operation}"
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text[:300]}" if text else type(exc).__name__


def _release_context(platform) -> None:
    """Make no context current on the calling thread (pyrender's ``make_uncurrent`` does nothing)."""
    if hasattr(platform, "_egl_display"):
        # lazy: PyOpenGL's EGL and OSMesa bindings load only on the platform that has them
        from OpenGL.EGL import EGL_NO_CONTEXT, EGL_NO_SURFACE, eglMakeCurrent

        if not eglMakeCurrent(platform._egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT):
            raise RuntimeError("eglMakeCurrent(EGL_NO_CONTEXT) returned EGL_FALSE")
    elif hasattr(platform, "_buffer") and hasattr(platform, "_context"):  # OSMesaPlatform
        # lazy, as above
        from OpenGL.osmesa import OSMesaMakeCurrent

        if not OSMesaMakeCurrent(None, None, GL.GL_UNSIGNED_BYTE, 0, 0):
            raise RuntimeError("OSMesaMakeCurrent(NULL) returned GL_FALSE")
    else:
        platform.make_uncurrent()


class _PyrenderOffscreen(pyrender.OffscreenRenderer):
    """``pyrender.OffscreenRenderer`` driving a :class:`SampledRenderer`, current only while in use.

    See the module docstring: ``acquire``/``release`` bracket every use of the
    context (with :data:`.offscreen.GL_LOCK` held); ``render`` brackets
    pyrender's frame and recovers from any error in it.
    """

    def __init__(self, viewport_width, viewport_height, point_size=1.0):
        self._held = 0  # nested acquire() calls of the thread holding GL_LOCK
        self._release_error = None  # why the last release failed, if it did
        super().__init__(viewport_width, viewport_height, point_size)

    def _create(self):
        super()._create()
        check_context_current(os.environ.get("PYOPENGL_PLATFORM", "egl"))
        self._renderer = SampledRenderer(self.viewport_width, self.viewport_height)
        self._platform = _HeldPlatform(self._platform, self)

    def acquire(self) -> None:
        """Make the context current on this thread (outermost call only); hold GL_LOCK while using it."""
        if self._held == 0:
            try:
                self._platform.make_current_now()
            except Exception as exc:  # noqa: BLE001 - pyrender asserts, PyOpenGL raises EGLError
                why = f"; the last release failed: {self._release_error}" if self._release_error else ""
                raise IllegalRenderingStateException(
                    f"OffscreenRenderer: the GL context cannot be made current on thread "
                    f"{threading.current_thread().name!r} ({describe_error(exc)}); it is current on a "
                    f"thread that did not release it{why}"
                ) from exc
        self._held += 1

    def release(self) -> None:
        """Undo one :meth:`acquire`; the outermost one leaves no context current on this thread."""
        self._held -= 1
        if self._held == 0:
            try:
                _release_context(self._platform)
            except Exception as exc:  # noqa: BLE001 - reported by the next acquire that fails because of it
                self._release_error = describe_error(exc)
            else:
                self._release_error = None

    def release_if_idle(self) -> None:
        """Release the context when no :meth:`acquire` is open (right after creating it)."""
        if self._held == 0:
            self._held = 1
            self.release()

    def render(self, scene, flags=pyrender.RenderFlags.NONE, seg_node_map=None):
        """pyrender's frame, with the context current on this thread only for its duration.

        Raises
        ------
        IllegalRenderingStateException
            The frame failed (a GL error, a failed upload, ...); the renderer
            was reset (:meth:`SampledRenderer.sg_recover`), so the next frame
            draws normally.  The cause is chained.
        """
        with GL_LOCK:
            self.acquire()
            try:
                try:
                    return super().render(scene, flags, seg_node_map)
                except BaseException as exc:
                    if self._renderer is not None:
                        self._renderer.sg_recover(scene)
                    if not isinstance(exc, Exception):
                        raise
                    raise IllegalRenderingStateException(
                        f"OffscreenRenderer: drawing a {self.viewport_width}x{self.viewport_height} frame "
                        f"failed: {describe_error(exc)}; the frame was abandoned and the shared GL renderer "
                        "reset, so the next frame starts afresh"
                    ) from exc
            finally:
                self.release()


class _HeldPlatform:
    """pyrender's platform object seen through :class:`_PyrenderOffscreen`: ``make_current`` is a no-op
    while the context is held.

    pyrender's ``render()`` makes the context current twice per frame; inside ``acquire()`` it already is.
    Everything else is the wrapped platform's (``_egl_display``, ``delete_context``, ...).
    """

    def __init__(self, platform, owner: "_PyrenderOffscreen") -> None:
        self._wrapped = platform
        self._owner = owner

    def __getattr__(self, name):
        return getattr(self._wrapped, name)

    def make_current(self) -> None:
        """pyrender's call: make the context current unless :meth:`_PyrenderOffscreen.acquire` already did."""
        if not self._owner._held:
            self._wrapped.make_current()

    def make_current_now(self) -> None:
        """Make the context current on the calling thread, whatever is held."""
        self._wrapped.make_current()


def make_pyrender_offscreen(width: int, height: int) -> pyrender.OffscreenRenderer:
    """Create the one pyrender offscreen renderer of this process (one GL context), released."""
    gl = _PyrenderOffscreen(width, height)
    gl.release_if_idle()
    return gl
