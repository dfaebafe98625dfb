"""The process-wide offscreen renderer: compiler state in, RGB (and depth) arrays out.

One GL context per process
    pyrender's EGL path breaks when contexts are destroyed and recreated, so
    every :class:`OffscreenRenderer` drives the same single
    ``pyrender.OffscreenRenderer`` (created on first use, after
    :func:`~scenegraph.backend.platform.choose_platform`).  A different canvas
    size only changes its ``viewport_width``/``viewport_height``; the
    framebuffer follows, the context stays.  :func:`get_offscreen_renderer`
    returns the shared :class:`OffscreenRenderer`.

Per frame (:meth:`OffscreenRenderer.render`)
    ``compiler.sync()`` -> :class:`~scenegraph.render.data.FrameDiff`, applied
    to that compiler's pyrender Scene (:class:`._scene_state.SceneState`, kept
    in a WeakKeyDictionary); camera from
    :class:`~scenegraph.render.data.CameraData`; lights, fogs and backgrounds
    from ``compiler.environment`` (absent: none); the clear colour from the
    active Background (else the camera's, black); then one render through the
    Java3D forward pass (:mod:`._forward`: fixed-function lighting per vertex,
    fog, Background image, opaque then transparent passes).  Unlit shapes are
    ``base colour × vertex colour`` with no lighting and no gamma, the same
    arithmetic as pyrender's ``RenderFlags.FLAT`` shader (Java3D's unlit path:
    ``JoglPipeline.updateMaterialColor`` disables GL_LIGHTING when there is no Material).

Antialiasing
    ``camera.antialias`` False (Java3D's default, View.sceneAntialiasingEnable
    false) renders into a single-sample framebuffer; True uses
    ``antialias_samples`` samples (4, pyrender's stock count).  See
    :mod:`._renderer`.

Threads
    Any thread may render, one frame at a time: :data:`GL_LOCK` (a
    process-wide re-entrant lock) is held for a whole :meth:`OffscreenRenderer.render`
    (scene update and draw) and for every other use of the GL context
    (:func:`gl_context`), and the context is made current on the calling
    thread when a frame starts and released (no context current) when it
    ends, so a thread that rendered, or exited, never keeps it.  Scene-graph
    edits may come from any thread: the compiler picks up what was queued
    since the last frame when the next one starts (the core takes no locks,
    so an edit made while another thread's frame is compiled lands in that
    frame or the next).

Limits and errors
    A canvas larger than the context allows (:func:`gl_limits`:
    ``GL_MAX_RENDERBUFFER_SIZE`` and ``GL_MAX_VIEWPORT_DIMS``, read once), or
    more MSAA samples than ``GL_MAX_SAMPLES``, raises
    :class:`~scenegraph.exceptions.IllegalArgumentException` before any GL
    work.  Any error while a frame is drawn (a GL error, a failed upload)
    abandons the frame, resets the shared renderer (framebuffer, uploaded
    meshes and textures, GL state: :meth:`._renderer.SampledRenderer.sg_recover`)
    and raises :class:`~scenegraph.exceptions.IllegalRenderingStateException`
    (Java3D's exception for a graphics error during rendering) chained to the
    cause; the next frame, of any universe, draws normally.  The shader errors a
    frame reported (``compiler.shader_errors``, :mod:`scenegraph.render.shader_errors`)
    are delivered to the universe's ShaderErrorListeners when it ends, once the
    context is released.

Differences from Java3D
    * Depth is the eye-space distance along the view axis (world units), 0
      where nothing was drawn.
    * Rendering the scenes of two compilers alternately re-uploads their
      meshes each time (pyrender's Renderer tracks one scene's meshes).
    * Java3D does not check an off-screen buffer's size against the GL
      limits (the native buffer creation fails later); here the frame is
      refused up front with IllegalArgumentException.
    * Java3D renders on its own renderer thread; here the frame is drawn on
      the thread that asks for it (serialised by :data:`GL_LOCK`).
"""

from __future__ import annotations

import os
import weakref
from contextlib import contextmanager

import numpy as np

from ..exceptions import IllegalArgumentException
from ..render.data import CameraData, FrameDiff
from ._process import GL_LOCK, STAT_NAMES

__all__ = [
    "OffscreenRenderer", "get_offscreen_renderer", "gl_info", "gl_unavailable_reason", "gl_limits",
    "gl_context", "check_canvas_size", "read_frame", "GL_LOCK", "STAT_NAMES",
]

_PYRENDER = None  # the one pyrender.OffscreenRenderer of this process
_SHARED = None  # what get_offscreen_renderer() returns
_LIMITS = None  # gl_limits(), read once
_LAST_FRAME: list = [None]  # [weak reference to the compiler whose frame the framebuffer holds, or None]


def _gl_side():
    """The backend's GL side, :mod:`._renderer` and :mod:`._scene_state`, imported on first use."""
    # neither imports this module back, so this is no cycle (tests/architecture/test_import.py: no GL at import)
    from . import _renderer, _scene_state  # lazy: they load pyrender and OpenGL

    return _renderer, _scene_state


def _pyrender_offscreen(width: int, height: int):
    """The process's pyrender renderer (the one entry to the GL context), created on first call.

    The context is created released (current on no thread): use it inside
    :func:`gl_context`, or through its ``render`` (which does the same).
    """
    global _PYRENDER
    if _PYRENDER is None:
        with GL_LOCK:
            if _PYRENDER is None:
                _PYRENDER = _gl_side()[0].make_pyrender_offscreen(width, height)
    return _PYRENDER


@contextmanager
def gl_context():
    """Hold :data:`GL_LOCK` with the GL context current on this thread; yields the pyrender renderer.

    Re-entrant.  The context is released again (current on no thread) when
    the outermost block ends, so any thread can use it next.

    Raises
    ------
    IllegalRenderingStateException
        The context cannot be made current on this thread.
    """
    with GL_LOCK:
        gl = _pyrender_offscreen(1, 1)
        gl.acquire()
        try:
            yield gl
        finally:
            gl.release()


def gl_limits() -> dict:
    """The size limits of the GL context, read from it once (creates the context if there is none yet).

    Returns
    -------
    dict
        ``max_renderbuffer_size`` (GL_MAX_RENDERBUFFER_SIZE), ``max_viewport_dims``
        ((w, h), GL_MAX_VIEWPORT_DIMS), ``max_samples`` (GL_MAX_SAMPLES) and
        ``max_canvas`` ((w, h), the largest canvas that can be drawn: the
        smaller of the two size limits on each axis).
    """
    global _LIMITS
    if _LIMITS is None:
        with gl_context():
            if _LIMITS is None:
                _LIMITS = _gl_side()[0].read_gl_limits()
    return dict(_LIMITS)


def check_canvas_size(width, height, what: str = "OffscreenRenderer.render") -> tuple[int, int]:
    """``(width, height)`` as ints if a canvas of that size can be drawn here, else IllegalArgumentException.

    ``what`` names the caller in the message.  Sizes are checked against
    :func:`gl_limits` (which creates the GL context on first use); nothing
    else is done with GL.
    """
    w, h = int(width), int(height)
    if w <= 0 or h <= 0:
        raise IllegalArgumentException(f"{what}: the canvas size must be positive, got {w}x{h}")
    limits = gl_limits()
    max_w, max_h = limits["max_canvas"]
    if w > max_w or h > max_h:
        vw, vh = limits["max_viewport_dims"]
        raise IllegalArgumentException(
            f"{what}: a {w}x{h} canvas is larger than this GL context can draw, at most {max_w}x{max_h} "
            f"(GL_MAX_RENDERBUFFER_SIZE {limits['max_renderbuffer_size']}, GL_MAX_VIEWPORT_DIMS {vw}x{vh})"
        )
    return w, h


class OffscreenRenderer:
    """Render a compiler's draw items headless (Java3D: off-screen ``Canvas3D.renderOffScreenBuffer``).

    Parameters
    ----------
    antialias_samples : int, optional
        MSAA samples used when ``camera.antialias`` is True (default 4).

    Attributes
    ----------
    stats : dict
        Counters summed over every compiler rendered by this object:
        ``mesh_builds``, ``mesh_evictions``, ``nodes_added``,
        ``nodes_removed``, ``pose_updates``, ``visibility_toggles``,
        ``restyles``, ``frames``, ``texture_uploads`` (GL texture objects
        created: one per texture state entering a scene, shared by the
        meshes using it), ``draw_calls`` (GL draw calls of the frames: shapes
        sharing geometry, appearance, lights and fog are one instanced draw).  :meth:`scene_stats` gives one compiler's.

    Notes
    -----
    All instances share the process's single GL context; prefer
    :func:`get_offscreen_renderer`.  A compiler is anything with ``sync() ->
    FrameDiff`` and ``items: dict[key, DrawItem]``, optionally ``environment`` (an
    :class:`~scenegraph.render.data.Environment`) and ``background_for(camera) -> BackgroundData | None``
    (:class:`scenegraph.render.extract.SceneExtractor` has all four).
    """

    def __init__(self, antialias_samples: int = 4):
        if isinstance(antialias_samples, bool) or not isinstance(antialias_samples, (int, np.integer)) \
                or antialias_samples < 0:
            raise IllegalArgumentException(
                f"OffscreenRenderer: antialias_samples must be an int >= 0, got {antialias_samples!r}"
            )
        self.antialias_samples = int(antialias_samples)
        self.stats = dict.fromkeys(STAT_NAMES, 0)
        self._states: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def state(self, compiler):
        """The :class:`._scene_state.SceneState` (pyrender Scene, caches, stats) kept for ``compiler``."""
        state = self._states.get(compiler)
        if state is None:
            state = self._states[compiler] = _gl_side()[1].SceneState(self.stats)
        return state

    def scene_stats(self, compiler) -> dict:
        """The work counters of ``compiler``'s scene (see ``stats``)."""
        return self.state(compiler).stats

    def update(self, compiler) -> FrameDiff:
        """``compiler.sync()`` and apply the diff to its pyrender scene, without drawing.

        The first update of a compiler builds its scene from all of
        ``compiler.items`` (so it does not matter who called ``sync()``
        before); later ones apply the diffs.  Diffs consumed by another
        caller of ``sync()`` are lost to this renderer: give each compiler
        one consumer.

        Returns
        -------
        FrameDiff
            The diff that was applied.
        """
        with GL_LOCK:
            fresh = compiler not in self._states
            state = self.state(compiler)
            diff = compiler.sync()
            if fresh:  # build from the full item set, even if someone else consumed the first diff
                state.apply(FrameDiff(added=list(compiler.items.values())), compiler.items)
            else:
                state.apply(diff, compiler.items)
            return diff

    def render(self, compiler, camera: CameraData, depth: bool = False):
        """Sync ``compiler``, then draw its scene seen by ``camera``.

        Parameters
        ----------
        compiler : SceneExtractor-like
            Has ``sync() -> FrameDiff`` and ``items``.
        camera : CameraData
            Projection, pose, canvas size, antialiasing and background.
        depth : bool, optional
            Also read the depth buffer back (skipped otherwise).

        Returns
        -------
        rgb : (H, W, 3) uint8
            The image, top row first.
        depth : (H, W) float32 or None
            Eye-space distance along the view axis in world units (0 where
            nothing was drawn), or None unless ``depth``.

        Raises
        ------
        IllegalArgumentException
            The canvas is empty or larger than the GL limits, or
            ``antialias_samples`` exceeds GL_MAX_SAMPLES (nothing is done).
        IllegalRenderingStateException
            Drawing failed in OpenGL; the renderer was reset (see the module doc).
        """
        self._check_frame(camera, "OffscreenRenderer.render")
        with GL_LOCK:
            self.update(compiler)
            return self.draw(compiler, camera, depth)

    def _check_frame(self, camera: CameraData, what: str) -> tuple[int, int]:
        size = check_canvas_size(camera.width, camera.height, what)
        if camera.antialias and self.antialias_samples:
            most = gl_limits()["max_samples"]
            if self.antialias_samples > most:
                raise IllegalArgumentException(
                    f"{what}: antialias_samples={self.antialias_samples} is more than this GL context "
                    f"supports (GL_MAX_SAMPLES {most})"
                )
        return size

    def draw(self, compiler, camera: CameraData, depth: bool = False):
        """Draw ``compiler``'s scene as it stands (no sync); same returns and errors as :meth:`render`."""
        renderer_module = _gl_side()[0]
        width, height = self._check_frame(camera, "OffscreenRenderer.draw")
        reports = getattr(compiler, "shader_errors", None)  # the seam's ShaderErrorReports, if any
        try:
            with gl_context() as gl:
                state = self.state(compiler)
                state.set_camera(camera)
                environment = getattr(compiler, "environment", None)
                frame = state.prepare(camera, environment, _background(compiler, camera))
                gl.viewport_width, gl.viewport_height = width, height
                inner = gl._renderer
                inner.samples = self.antialias_samples if camera.antialias else 0
                inner.read_depth = bool(depth)
                inner.orthographic = camera.projection == "parallel"
                inner.sg_frame = (state.scene, frame)
                inner.sg_draw_calls = 0
                _LAST_FRAME[:] = [None]  # the framebuffer is about to change (read_frame)
                inner.sg_errors = reports
                try:
                    out = gl.render(state.scene, renderer_module.FLAT)
                finally:
                    inner.sg_frame = inner.sg_errors = None
                _LAST_FRAME[:] = [weakref.ref(compiler)]  # what the framebuffer holds now
                state._count("frames")
                state._count("draw_calls", inner.sg_draw_calls)
        finally:
            if reports is not None:  # the frame's shader errors, to the universe's listeners (context released)
                reports.deliver()
        color, depth_im = out if isinstance(out, tuple) else (out, None)
        color = np.array(color[..., :3], np.uint8)
        return color, (np.array(depth_im, np.float32) if depth and depth_im is not None else None)


def read_frame(compiler, x: int, y: int, width: int, height: int, color: int = 0, depth: str | None = None):
    """Read a region of the frame last drawn, if it is ``compiler``'s (Java3D ``GraphicsContext3D.readRaster``).

    The region's upper-left pixel is ``x``, ``y`` pixels from the window's left and top edges; ``color``:
    0 (no colour), 3 or 4 components (GL_RGB / GL_RGBA bytes); ``depth``: None, ``"float"`` (window depth
    in [0, 1], GL_FLOAT) or ``"int"`` (GL_UNSIGNED_INT: the depth scaled to 32 bits).  Returns None when
    the shared framebuffer does not hold ``compiler``'s last frame (another compiler drew since, or a
    frame failed), else :func:`._rasters.read_framebuffer`'s ``(rgb, depth, (dx, dy))``.
    """
    with gl_context() as gl:
        last = _LAST_FRAME[0]
        if last is None or last() is not compiler:
            return None
        from . import _rasters  # lazy: it loads pyrender and OpenGL

        return _rasters.read_framebuffer(gl._renderer, int(x), int(y), int(width), int(height), color, depth)


def gl_info() -> dict:
    """What draws here: ``platform`` ("egl"/"osmesa"), ``renderer``, ``version``, ``vendor`` (GL strings), ``pyopengl``.

    Creates the process's GL context if there is none yet.  Pixel-exact
    expectations hold on Mesa llvmpipe only; tests check ``renderer``
    (``@pytest.mark.gl(renderer="llvmpipe")``, see :mod:`scenegraph.pytest_plugin`).
    """
    with gl_context():
        return {"platform": os.environ.get("PYOPENGL_PLATFORM", "?"), **_gl_side()[0].read_gl_strings()}


def _background(compiler, camera: CameraData):
    """The Background ``camera`` sees, as the compiler picks it (``background_for``), or None (none drawn)."""
    pick = getattr(compiler, "background_for", None)
    return pick(camera) if pick is not None else None


def gl_unavailable_reason() -> str | None:
    """None when an OpenGL context can be made in this process, else why not (one line)."""
    try:
        gl_info()
    except Exception as exc:  # noqa: BLE001 - any failure to make a context is the answer
        return f"no OpenGL context can be made here: {type(exc).__name__}: {exc}"
    return None


def get_offscreen_renderer() -> OffscreenRenderer:
    """The process-wide :class:`OffscreenRenderer` (created on first call; always the same object)."""
    global _SHARED
    if _SHARED is None:
        _SHARED = OffscreenRenderer()
    return _SHARED
