"""Drawing a Background image behind the scene (``shaders/j3d_background.*``).

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

The image of the active Background is drawn once per frame, after the clear
and before any geometry, without depth test or depth writes, placed in window
pixels as Java3D's ``Background.SCALE_*`` modes say (upper-left corner at the
window's upper-left, except NONE_CENTER): NONE (unscaled), FIT_MIN / FIT_MAX
(uniform scale by the smaller / larger of the window-to-image ratios),
FIT_ALL (stretched to the window), REPEAT (tiled, unscaled), NONE_CENTER
(unscaled, centred).  Where the image does not reach, the Background colour
shows.  Unscaled modes sample texel centres exactly (nearest filtering),
scaled ones filter linearly.  Textures are cached by (image, revision); the
image component is held weakly, and the texture of a collected one is
deleted at the next Background draw.
"""

from __future__ import annotations

import weakref

import numpy as np

from .platform import choose_platform

choose_platform()  # before anything imports OpenGL

import pyrender  # noqa: E402
from OpenGL import GL  # noqa: E402

from ._forward import SHADER_DIR  # noqa: E402

__all__ = ["BackgroundDrawer", "image_rect"]

_NONE, _FIT_MIN, _FIT_MAX, _FIT_ALL, _REPEAT, _NONE_CENTER = range(6)


def image_rect(
    mode: int, window: tuple[int, int], image: tuple[int, int]
) -> tuple[float, float, float, float]:
    """``(x, y, width, height)`` of the image in window pixels (from the top-left) for a scale mode."""
    ww, wh = window
    iw, ih = image
    if mode in (_FIT_MIN, _FIT_MAX):
        pick = min if mode == _FIT_MIN else max
        s = pick(ww / iw, wh / ih)
        return 0.0, 0.0, iw * s, ih * s
    if mode == _FIT_ALL:
        return 0.0, 0.0, float(ww), float(wh)
    if mode == _NONE_CENTER:
        return float((ww - iw) // 2), float((wh - ih) // 2), float(iw), float(ih)
    return 0.0, 0.0, float(iw), float(ih)


class BackgroundDrawer:
    """The program, the empty VAO and the image textures of one GL context."""

    def __init__(self) -> None:
        self._cache = pyrender.shader_program.ShaderProgramCache(shader_dir=SHADER_DIR)
        self._vao = None
        # id(image component) -> (revision, texture id, (w, h), weak reference to the component)
        self._textures: dict = {}

    def _drop_dead(self) -> None:
        """Delete the textures of image components that were garbage collected (in the GL context)."""
        dead = [key for key, entry in self._textures.items() if entry[3]() is None]
        for key in dead:
            GL.glDeleteTextures(np.array([self._textures.pop(key)[1]], np.uint32))

    def _texture(self, component, revision: int):
        self._drop_dead()
        entry = self._textures.get(id(component))
        if entry is not None and entry[3]() is component and entry[0] == revision:
            return entry[1], entry[2]
        if entry is not None:
            del self._textures[id(component)]
            GL.glDeleteTextures(np.array([entry[1]], np.uint32))
        rgba = component.render_rgba()
        if rgba is None:
            return None, None
        h, w = rgba.shape[:2]
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE)
        self._textures[id(component)] = (revision, tex, (w, h), weakref.ref(component))
        return tex, (w, h)

    def draw(self, spec, width: int, height: int) -> None:
        """Draw ``spec`` = ``(ImageComponent2D, revision, scale mode)`` over the cleared window."""
        component, revision, mode = spec
        tex, size = self._texture(component, revision)
        if tex is None:
            return
        program = self._cache.get_program("j3d_background.vert", "j3d_background.frag")
        if not program._in_context():
            program._add_to_context()
        if self._vao is None:
            self._vao = GL.glGenVertexArrays(1)
        program._bind()
        pid = program._program_id
        rect = image_rect(mode, (width, height), size)
        scaled = (rect[2], rect[3]) != (float(size[0]), float(size[1]))
        GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        filt = GL.GL_LINEAR if scaled else GL.GL_NEAREST
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, filt)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, filt)
        GL.glUniform1i(GL.glGetUniformLocation(pid, "image"), 0)
        GL.glUniform2f(GL.glGetUniformLocation(pid, "window"), float(width), float(height))
        GL.glUniform4f(GL.glGetUniformLocation(pid, "rect"), *rect)
        GL.glUniform1i(GL.glGetUniformLocation(pid, "repeat"), int(mode == _REPEAT))
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_CULL_FACE)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        GL.glBindVertexArray(self._vao)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glBindVertexArray(0)
        GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
        GL.glUseProgram(0)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_TRUE)
