"""The pyrender rendering backend: the only package of scenegraph that imports pyrender, OpenGL or pyglet.

``import scenegraph`` never imports this package, and importing this package
imports no GL module either: pyrender is loaded on first use, after
:func:`choose_platform` has set ``PYOPENGL_PLATFORM`` (EGL by default,
OSMesa as fallback; ``SCENEGRAPH_GL=egl|osmesa`` forces one).

Public API
    :func:`get_offscreen_renderer` -> the process-wide :class:`OffscreenRenderer`;
    ``renderer.render(compiler, camera, depth=False) -> (rgb, depth | None)``;
    :func:`choose_platform`; :func:`gl_info` (GL renderer/version strings) and
    :func:`gl_unavailable_reason` (None, or why no context can be made).
"""

from .offscreen import (OffscreenRenderer, check_canvas_size, get_offscreen_renderer, gl_info,
                        gl_unavailable_reason)
from .platform import choose_platform

__all__ = ["OffscreenRenderer", "check_canvas_size", "choose_platform", "get_offscreen_renderer", "gl_info",
           "gl_unavailable_reason"]
