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
    ``compiler.sync()`` -> :class:`~scenegraph.render_data.FrameDiff`, applied
    to that compiler's pyrender Scene (:class:`._scene_state.SceneState`, kept
    in a WeakKeyDictionary); camera from
    :class:`~scenegraph.render_data.CameraData`; lights, fogs and backgrounds
    from ``compiler.environment`` (absent: none); the clear colour from the
    active Background (else the camera's, black); then one render through the
    Java3D forward pass (:mod:`._forward`: fixed-function lighting per vertex,
    fog, Background image, opaque then transparent passes).  Unlit shapes are
    ``base colour × vertex colour`` with no lighting and no gamma, the same
    arithmetic as pyrender's ``RenderFlags.FLAT`` shader (Java3D's unlit path,
    FACTS §14).

Antialiasing
    ``camera.antialias`` False (Java3D's default, View.sceneAntialiasingEnable
    false) renders into a single-sample framebuffer; True uses
    ``antialias_samples`` samples (4, pyrender's stock count).  See
    :mod:`._renderer`.

Differences from Java3D
    * Depth is the eye-space distance along the view axis (world units), 0
      where nothing was drawn.
    * Rendering the scenes of two compilers alternately re-uploads their
      meshes each time (pyrender's Renderer tracks one scene's meshes).
"""

from __future__ import annotations

import weakref

import numpy as np

from ..render_data import CameraData, FrameDiff

__all__ = ["OffscreenRenderer", "get_offscreen_renderer", "gl_info", "gl_unavailable_reason", "STAT_NAMES"]

#: The work counters in ``OffscreenRenderer.stats`` and each scene's stats.
STAT_NAMES = (
    "mesh_builds", "mesh_evictions", "nodes_added", "nodes_removed",
    "pose_updates", "visibility_toggles", "restyles", "frames", "texture_uploads",
)

_PYRENDER = None  # the one pyrender.OffscreenRenderer of this process
_SHARED = None  # what get_offscreen_renderer() returns


def _pyrender_offscreen(width: int, height: int):
    global _PYRENDER
    if _PYRENDER is None:
        from ._renderer import make_pyrender_offscreen

        _PYRENDER = make_pyrender_offscreen(width, height)
    return _PYRENDER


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
        meshes using it).  :meth:`scene_stats` gives one compiler's.

    Notes
    -----
    All instances share the process's single GL context; prefer
    :func:`get_offscreen_renderer`.  A compiler is anything with ``sync() ->
    FrameDiff`` and ``items: dict[key, DrawItem]`` (:class:`scenegraph.compile.SceneCompiler`).
    """

    def __init__(self, antialias_samples: int = 4):
        self.antialias_samples = int(antialias_samples)
        self.stats = dict.fromkeys(STAT_NAMES, 0)
        self._states: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def state(self, compiler):
        """The :class:`._scene_state.SceneState` (pyrender Scene, caches, stats) kept for ``compiler``."""
        state = self._states.get(compiler)
        if state is None:
            from ._scene_state import SceneState

            state = self._states[compiler] = SceneState(self.stats)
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
        compiler : SceneCompiler-like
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
        """
        self.update(compiler)
        return self.draw(compiler, camera, depth)

    def draw(self, compiler, camera: CameraData, depth: bool = False):
        """Draw ``compiler``'s scene as it stands (no sync); same returns as :meth:`render`."""
        from ._renderer import FLAT

        state = self.state(compiler)
        state.set_camera(camera)
        state.prepare(camera, getattr(compiler, "environment", None))
        width, height = int(camera.width), int(camera.height)
        if width <= 0 or height <= 0:
            raise ValueError(f"canvas size must be positive, got {width}x{height}")
        gl = _pyrender_offscreen(width, height)
        gl.viewport_width, gl.viewport_height = width, height
        inner = gl._renderer
        inner.samples = self.antialias_samples if camera.antialias else 0
        inner.read_depth = bool(depth)
        inner.orthographic = camera.projection == "parallel"
        out = gl.render(state.scene, FLAT)
        state._count("frames")
        color, depth_im = out if isinstance(out, tuple) else (out, None)
        color = np.array(color[..., :3], np.uint8)
        return color, (np.array(depth_im, np.float32) if depth and depth_im is not None else None)


def gl_info() -> dict:
    """What draws here: ``platform`` ("egl"/"osmesa"), ``renderer``, ``version``, ``vendor`` (GL strings), ``pyopengl``.

    Creates the process's GL context if there is none yet.  Pixel-exact
    expectations hold on Mesa llvmpipe only; tests check ``renderer``
    (``@pytest.mark.gl(renderer="llvmpipe")``, see :mod:`scenegraph.pytest_plugin`).
    """
    import os

    _pyrender_offscreen(1, 1)
    import OpenGL
    from OpenGL import GL

    def text(name):
        value = GL.glGetString(name)
        return value.decode("ascii", "replace") if value else "?"

    return {"platform": os.environ.get("PYOPENGL_PLATFORM", "?"), "renderer": text(GL.GL_RENDERER),
            "version": text(GL.GL_VERSION), "vendor": text(GL.GL_VENDOR), "pyopengl": OpenGL.__version__}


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
