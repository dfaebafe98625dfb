"""Java3D textures as GL texture objects, uploaded once and shared (imported lazily, after choose_platform).

One :class:`GLTexture` per distinct :class:`~scenegraph.render.data.TextureData`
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

* the level images from ``Texture.render_level_rgba`` (row 0 = t = 0, so an
  ImageComponent with ``yUp`` false shows its first row at t = 1), stored
  with ``glTexStorage2D`` where the context has it (else ``glTexImage2D`` per
  level) and uploaded in bands of rows with ``glTexSubImage2D``, levels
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

A TextureCubeMap (``TextureData.target`` ``"cube"``) is a ``GL_TEXTURE_CUBE_MAP``: face ``i`` of
each level goes to ``GL_TEXTURE_CUBE_MAP_POSITIVE_X + i`` (Java3D's face order is GL's,
``JoglPipeline._gl_textureCubeMapFace``), each face converted as a Texture2D level is; the S and T
wrap modes as above (GL_CLAMP needs no emulation there: a face coordinate is always in [0, 1], where
GL_CLAMP and CLAMP_TO_BORDER sample alike), GL_TEXTURE_CUBE_MAP_SEAMLESS off as in Java3D's GL.  A
Texture3D (``"3d"``) is a ``GL_TEXTURE_3D``, uploaded slice by slice (``glTexSubImage3D``), with its R
wrap mode (``updateTexture3DBoundary``) mapped as S and T are.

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

__all__ = ["GLTexture", "TextureCache", "CLAMP", "UPLOAD_BAND_BYTES", "sampler_for", "TARGETS"]

#: GL texture target of each ``TextureData.target``.
TARGETS = {"2d": GL.GL_TEXTURE_2D, "cube": GL.GL_TEXTURE_CUBE_MAP, "3d": GL.GL_TEXTURE_3D}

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


def sampler_for(data) -> pyrender.Sampler:
    """The pyrender Sampler of a TextureData: its GL filters and wrap modes (what the upload sets)."""
    return pyrender.Sampler(
        magFilter=int(_MAG_FILTERS.get(data.mag_filter, GL.GL_LINEAR)),
        minFilter=int(_MIN_FILTERS.get(data.min_filter, GL.GL_LINEAR)),
        wrapS=int(gl_wrap(data.wrap_s, data)),
        wrapT=int(gl_wrap(data.wrap_t, data)),
    )


#: The most bytes of RGBA texels converted at once when a level is uploaded (see GLTexture).
UPLOAD_BAND_BYTES = 2 * 2**20


def level_sizes(data) -> list:
    """``[(level, width, height)]`` of the levels to upload for ``data`` (boundary texels dropped)."""
    texture = data.source
    border = 2 * data.boundary_width
    out = []
    for level, _img_id, _revision in data.levels:
        size = texture.render_level_size(level)
        if size is None:
            continue
        width, height = size
        out.append((level, width - border, height - border))
    return out


def level_layers(data, level: int) -> range:
    """The layers of ``level`` to upload, each a 2D image (:func:`level_bands`' ``layer``): a Texture2D's
    one (0), a cube map's six faces, a Texture3D level's slices without the boundary ones."""
    if data.target == "cube":
        return range(6)
    if data.target == "3d":
        bw = data.boundary_width
        return range(bw, data.source.render_level_depth(level) - bw)
    return range(1)


def level_bands(data, level: int, width: int, height: int, band_bytes: int = UPLOAD_BAND_BYTES,
                layer: int = 0):
    """Yield ``(row, rgba)``: the level's texels in bands of rows, bottom first, ready for glTexSubImage2D.

    ``rgba`` is a C-contiguous ``(rows, width, 4) uint8`` array holding GL rows
    ``row .. row + rows - 1``, at most ``band_bytes`` of them (at least one
    row), converted from the level's ImageComponent2D only when asked for.
    ``layer``: a cube map's face, a Texture3D's slice (:func:`level_layers`).
    """
    texture, bw = data.source, data.boundary_width
    step = max(1, band_bytes // max(1, 4 * width))
    for row in range(0, height, step):
        rgba = texture.render_level_rgba(level, (row + bw, min(row + step, height) + bw), layer)
        if bw:
            rgba = np.ascontiguousarray(rgba[:, bw:-bw])
        yield row, rgba


def level_images(data) -> list:
    """``[(level, (H, W, 4) uint8, bottom row first)]`` for ``data``, whole (boundary texels dropped);
    a cube map's and a Texture3D's arrays have a first axis more, the faces / the slices
    (``(layers, H, W, 4)``).

    For inspection and tests; the upload itself goes band by band
    (:func:`level_bands`), so that it never holds a whole level's copy.
    """
    out = []
    for level, width, height in level_sizes(data):
        layers = level_layers(data, level)
        rgba = np.empty((len(layers), height, width, 4), np.uint8)
        for k, layer in enumerate(layers):
            for row, band in level_bands(data, level, width, height, layer=layer):
                rgba[k, row:row + len(band)] = band
        out.append((level, rgba if data.target != "2d" else rgba[0]))
    return out


_TEXTURE_STORAGE: list = []  # [bool] once known: the process draws through one GL implementation


def _has_texture_storage() -> bool:
    """Whether the current context has glTexStorage2D: GL 4.2, or the ARB_texture_storage extension."""
    if not _TEXTURE_STORAGE:
        try:
            version = (int(GL.glGetIntegerv(GL.GL_MAJOR_VERSION)), int(GL.glGetIntegerv(GL.GL_MINOR_VERSION)))
            found = version >= (4, 2) or any(
                GL.glGetStringi(GL.GL_EXTENSIONS, i) == b"GL_ARB_texture_storage"
                for i in range(int(GL.glGetIntegerv(GL.GL_NUM_EXTENSIONS)))
            )
        except GL.GLError:
            found = False
        _TEXTURE_STORAGE.append(found and bool(GL.glTexStorage2D))
    return _TEXTURE_STORAGE[0]


def _storage_levels(data, sizes) -> int:
    """How many levels to allocate with glTexStorage2D (immutable storage), or 0 to define them one by one.

    Immutable storage is used when the context has it (GL 4.2 or
    ARB_texture_storage) and the uploaded levels start at level 0 and follow
    the mip chain (a Texture's levels always do); it covers the levels up to
    ``max_level`` (those GL generates included), at most the whole chain.
    Defined one by one instead, Mesa gathers the levels into one mip-chain
    allocation at the first draw, holding the texture twice for a moment.
    """
    if not sizes or sizes[0][0] != 0 or data.base_level != 0 or not _has_texture_storage():
        return 0
    depth = len(level_layers(data, 0)) if data.target == "3d" else 1
    chain = max(sizes[0][1], sizes[0][2], depth).bit_length()  # floor(log2(max(w, h[, d]))) + 1
    for level, width, height in sizes:
        if (width, height) != (max(sizes[0][1] >> level, 1), max(sizes[0][2] >> level, 1)):
            return 0
        if depth > 1 and len(level_layers(data, level)) != max(depth >> level, 1):
            return 0
    top = max(data.max_level, sizes[-1][0]) if data.generate_mipmaps else sizes[-1][0]
    return min(top + 1, chain)


class GLTexture(pyrender.Texture):
    """One Java3D texture's GL texture object (see the module docstring); ``sg_data`` is its TextureData.

    Its ``sampler`` (:func:`sampler_for`) states the same filters and wrap modes as the upload sets;
    the same GLTexture serves a fixed-function texture unit and a PBR material's texture slots.

    Memory: the level images are read from the Texture's ImageComponent2Ds
    when the texture is uploaded (in the frame whose scene update made this
    GLTexture, so they match ``sg_data``), in bands of at most
    :data:`UPLOAD_BAND_BYTES` converted to RGBA and passed to
    ``glTexSubImage2D`` one at a time; nothing is kept after the upload.  The
    texture's cost is therefore the ImageComponent2Ds' own images plus the GL
    driver's copy (4 bytes a texel, +1/3 with mipmaps; in the process's memory
    with a software renderer such as llvmpipe).  An upload after the texture
    left and re-entered the scene reads the images again.
    """

    def __init__(self, data, count=None) -> None:
        super().__init__(
            name=f"j3d-texture-{data.texture_id:#x}", sampler=sampler_for(data), width=data.width,
            height=data.height, tex_type=TARGETS[data.target],
        )
        self.sg_data = data
        self._count = count

    def is_transparent(self, cutoff=1.0):  # pyrender's PBR pass only; Java3D decides transparency itself
        return False

    def _add_to_context(self):
        if self._texid is not None:
            raise ValueError("Texture already loaded into OpenGL context")
        data = self.sg_data
        target = self.tex_type
        self._texid = int(GL.glGenTextures(1))
        GL.glBindTexture(target, self._texid)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        sizes = level_sizes(data)
        storage = _storage_levels(data, sizes)
        if data.target == "3d":
            self._upload_3d(sizes, storage)
        else:
            self._upload_2d(sizes, storage)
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
        if data.target == "3d":
            GL.glTexParameteri(target, GL.GL_TEXTURE_WRAP_R, gl_wrap(data.wrap_r, data))
        border = np.array(border_for_format(data.border_color, data.format), np.float32)
        GL.glTexParameterfv(target, GL.GL_TEXTURE_BORDER_COLOR, border)
        GL.glBindTexture(target, 0)
        if self._count is not None:
            self._count("texture_uploads")

    def _upload_2d(self, sizes, storage) -> None:
        """A Texture2D's levels, or each cube map face's (face ``i``: GL_TEXTURE_CUBE_MAP_POSITIVE_X + i)."""
        data, target = self.sg_data, self.tex_type
        if storage:  # every level allocated at once: the driver never copies them into a new mip chain
            GL.glTexStorage2D(target, storage, GL.GL_RGBA8, sizes[0][1], sizes[0][2])
        cube = data.target == "cube"
        for level, width, height in sizes:
            for layer in level_layers(data, level):
                image_target = GL.GL_TEXTURE_CUBE_MAP_POSITIVE_X + layer if cube else target
                if not storage:
                    GL.glTexImage2D(image_target, level, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA,
                                    GL.GL_UNSIGNED_BYTE, None)
                for row, rgba in level_bands(data, level, width, height, layer=layer):
                    GL.glTexSubImage2D(
                        image_target, level, 0, row, width, len(rgba), GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba
                    )

    def _upload_3d(self, sizes, storage) -> None:
        """A Texture3D's levels, slice by slice (slice ``k`` at depth ``k``)."""
        data, target = self.sg_data, self.tex_type
        if storage:
            depth = len(level_layers(data, 0))
            GL.glTexStorage3D(target, storage, GL.GL_RGBA8, sizes[0][1], sizes[0][2], depth)
        for level, width, height in sizes:
            layers = level_layers(data, level)
            if not storage:
                GL.glTexImage3D(target, level, GL.GL_RGBA8, width, height, len(layers), 0, GL.GL_RGBA,
                                GL.GL_UNSIGNED_BYTE, None)
            for z, layer in enumerate(layers):
                for row, rgba in level_bands(data, level, width, height, layer=layer):
                    GL.glTexSubImage3D(
                        target, level, 0, row, z, width, len(rgba), 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, rgba
                    )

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
