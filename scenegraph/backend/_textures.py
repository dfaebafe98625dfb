"""Java3D textures as GL texture objects, uploaded once and shared (imported lazily, after choose_platform).

One :class:`GLTexture` per distinct :class:`~scenegraph.render_data.TextureData`
(the upload identity: texture, level images and their revisions, sampler
state) per :class:`._scene_state.SceneState`, handed out by
:class:`TextureCache` to every mesh drawn with it.  A GLTexture is a
``pyrender.Texture`` placed in the mesh's material, so pyrender's own
bookkeeping (``Renderer._update_context``) uploads it when the first mesh
using it enters the scene and deletes it when the last one leaves; two
meshes sharing a texture share one upload.  Each upload is counted in the
scene's ``texture_uploads`` statistic.

The upload reproduces the GL state Java3D sets (``TextureRetained``,
``JoglPipeline.updateTexture2DImage`` / ``updateTextureFilterModes`` /
``updateTextureBoundary`` / ``updateTextureLodRange``):

* the level images from ``Texture._level_rgba`` (row 0 = t = 0, so an
  ImageComponent with ``yUp`` false shows its first row at t = 1), levels
  ``base_level .. max_level`` of a MULTI_LEVEL_MIPMAP texture; a BASE_LEVEL
  texture with a multi-level min filter gets GL-generated mipmaps
  (Java3D's ``GL_GENERATE_MIPMAP``, here ``glGenerateMipmap``);
* min filter BASE_LEVEL_POINT -> NEAREST, BASE_LEVEL_LINEAR -> LINEAR,
  MULTI_LEVEL_POINT -> NEAREST_MIPMAP_NEAREST, MULTI_LEVEL_LINEAR ->
  LINEAR_MIPMAP_LINEAR; mag filter POINT -> NEAREST, LINEAR -> LINEAR;
* WRAP -> REPEAT, CLAMP_TO_EDGE -> CLAMP_TO_EDGE, CLAMP_TO_BOUNDARY ->
  CLAMP_TO_BORDER, CLAMP -> GL_CLAMP (emulated, see below); the border colour
  is the boundary colour only when a mode is CLAMP (Java3D's code), else
  (0, 0, 0, 0);
* TEXTURE_BASE_LEVEL / MAX_LEVEL / MIN_LOD / MAX_LOD.

Differences from Java3D (the core-profile GL context has no legacy texture state)
    * Every format is stored as RGBA8, expanded as OpenGL expands LUMINANCE,
      LUMINANCE_ALPHA, INTENSITY and ALPHA textures; the fragment shader
      applies each format's texture-environment rule (``shaders/j3d.frag``).
    * GL_CLAMP (Texture.CLAMP) does not exist in a core profile: the shader
      clamps the coordinate to [0, 1] and the texture uses CLAMP_TO_BORDER
      (the linear filter then blends the edge texels with the border colour,
      exactly as GL_CLAMP does), or CLAMP_TO_EDGE when both filters are
      point-sampled (Mesa's GL_CLAMP with NEAREST samples the edge texel).
    * Boundary texels (boundary width 1) are dropped: core GL textures have no
      border; the border colour is used instead.
    * ANISOTROPIC_SINGLE_VALUE is not applied (the texture is filtered as with
      ANISOTROPIC_NONE): Mesa 22.3's llvmpipe samples magnified anisotropic
      textures wrongly and can crash.
"""

from __future__ import annotations

import weakref

import numpy as np

from .platform import choose_platform

choose_platform()  # before pyrender imports OpenGL

import pyrender  # noqa: E402
from OpenGL import GL  # noqa: E402

__all__ = ["GLTexture", "TextureCache", "CLAMP"]

CLAMP, WRAP, CLAMP_TO_EDGE, CLAMP_TO_BOUNDARY = 2, 3, 4, 5
_POINT = (2, 4)  # BASE_LEVEL_POINT, MULTI_LEVEL_POINT
_MIN_FILTERS = {
    2: GL.GL_NEAREST,
    3: GL.GL_LINEAR,
    4: GL.GL_NEAREST_MIPMAP_NEAREST,
    5: GL.GL_LINEAR_MIPMAP_LINEAR,
}
_MAG_FILTERS = {2: GL.GL_NEAREST, 3: GL.GL_LINEAR}
_INTENSITY, _LUMINANCE, _ALPHA, _LUMINANCE_ALPHA, _RGB, _RGBA = 1, 2, 3, 4, 5, 6


def border_for_format(color, fmt: int) -> tuple:
    """The GL border colour as a texture of format ``fmt`` sees it (L = R, I = R, ALPHA keeps A)."""
    r, g, b, a = (float(c) for c in color)
    if fmt in (_LUMINANCE, _LUMINANCE_ALPHA):
        return (r, r, r, a)
    if fmt == _INTENSITY:
        return (r, r, r, r)
    if fmt == _ALPHA:
        return (1.0, 1.0, 1.0, a)
    return (r, g, b, a)


def gl_wrap(mode: int, data) -> int:
    """GL wrap mode for a Java3D boundary mode (CLAMP emulated: see the module docstring)."""
    if mode == WRAP:
        return GL.GL_REPEAT
    if mode == CLAMP_TO_EDGE:
        return GL.GL_CLAMP_TO_EDGE
    if mode == CLAMP_TO_BOUNDARY:
        return GL.GL_CLAMP_TO_BORDER
    if data.min_filter in _POINT and data.mag_filter in _POINT:
        return GL.GL_CLAMP_TO_EDGE
    return GL.GL_CLAMP_TO_BORDER


def level_images(data) -> list:
    """``[(level, (H, W, 4) uint8 bottom row first)]`` to upload for ``data`` (boundary texels dropped)."""
    texture = data.source
    out = []
    for level, _img_id, _revision in data.levels:
        rgba = texture._level_rgba(level)
        if rgba is None:
            continue
        if data.boundary_width:
            rgba = rgba[1:-1, 1:-1]
        out.append((level, np.ascontiguousarray(rgba, np.uint8)))
    return out


class GLTexture(pyrender.Texture):
    """One Java3D texture's GL texture object (see the module docstring); ``sg_data`` is its TextureData.

    The level images are read from the Texture when the GLTexture is made
    (during the scene update, so they match ``sg_data``) and kept, so pyrender
    can upload the texture again after it left and re-entered the scene.
    """

    def __init__(self, data, count=None) -> None:
        super().__init__(name=f"j3d-texture-{data.texture_id:#x}", width=data.width, height=data.height)
        self.sg_data = data
        self.sg_levels = level_images(data)
        self._count = count

    def is_transparent(self, cutoff=1.0):  # pyrender's PBR pass only; Java3D decides transparency itself
        return False

    def _add_to_context(self):
        if self._texid is not None:
            raise ValueError("Texture already loaded into OpenGL context")
        data = self.sg_data
        target = GL.GL_TEXTURE_2D
        self._texid = int(GL.glGenTextures(1))
        GL.glBindTexture(target, self._texid)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        for level, rgba in self.sg_levels:
            h, w = rgba.shape[:2]
            GL.glTexImage2D(target, level, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4)
        GL.glTexParameteri(target, GL.GL_TEXTURE_BASE_LEVEL, data.base_level)
        GL.glTexParameteri(target, GL.GL_TEXTURE_MAX_LEVEL, data.max_level)
        GL.glTexParameterf(target, GL.GL_TEXTURE_MIN_LOD, data.min_lod)
        GL.glTexParameterf(target, GL.GL_TEXTURE_MAX_LOD, data.max_lod)
        if data.generate_mipmaps:
            GL.glGenerateMipmap(target)
        GL.glTexParameteri(target, GL.GL_TEXTURE_MIN_FILTER, _MIN_FILTERS.get(data.min_filter, GL.GL_LINEAR))
        GL.glTexParameteri(target, GL.GL_TEXTURE_MAG_FILTER, _MAG_FILTERS.get(data.mag_filter, GL.GL_LINEAR))
        GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_S, gl_wrap(data.wrap_s, data))
        GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_T, gl_wrap(data.wrap_t, data))
        border = np.array(border_for_format(data.border_color, data.format), np.float32)
        GL.glTexParameterfv(target, GL.GL_TEXTURE_BORDER_COLOR, border)
        GL.glBindTexture(target, 0)
        if self._count is not None:
            self._count("texture_uploads")


    def _remove_from_context(self):
        # a numpy array, not pyrender's list: PyOpenGL's list handler cannot be imported any more when
        # pyrender deletes the renderer at interpreter exit
        if self._texid is not None:
            GL.glDeleteTextures(np.array([self._texid], np.uint32))
            self._texid = None


class TextureCache:
    """The GLTextures of one scene, by TextureData (held weakly: the meshes using one keep it alive)."""

    def __init__(self, count=None) -> None:
        self._count = count
        self._textures: weakref.WeakValueDictionary = weakref.WeakValueDictionary()

    def __len__(self) -> int:
        return len(self._textures)

    def get(self, data) -> GLTexture:
        """The GLTexture for ``data``, made (not yet uploaded) on first request."""
        texture = self._textures.get(data)
        if texture is None:
            texture = self._textures[data] = GLTexture(data, self._count)
        return texture
