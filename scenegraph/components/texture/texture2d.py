"""Java3D ``Texture2D``: a 2D texture of ImageComponent2D levels, with the deprecated detail texture."""

from __future__ import annotations

from ...exceptions import IllegalArgumentException
from ..image_component import ImageComponent2D
from ...core._accessors import check_not_live, choice, fixed_accessors, integer
from ...core.clone import get_node_component
from ...core.scene_graph_object import describe
from ._values import _get_pairs, _pairs
from .texture import Texture

__all__ = ["Texture2D"]


class Texture2D(Texture):
    """Java3D ``Texture2D``: a 2D texture of ImageComponent2D levels.

    ``Texture2D()`` (no size, not useful), ``Texture2D(mip_map_mode, format, width,
    height)`` and ``Texture2D(mip_map_mode, format, width, height,
    boundary_width)``, as in Java3D (or the same names as keywords).  Raises
    IllegalArgumentException for a mode other than BASE_LEVEL /
    MULTI_LEVEL_MIPMAP, a format other than INTENSITY..RGBA, a width or height
    < 1 or a boundary width other than 0 or 1.  See :class:`Texture` for the
    defaults, the level sizes and the renderer contract.

    The deprecated (since Java3D 1.5) detail-texture state is kept as data:
    detail image None, mode DETAIL_MODULATE, level 2, no function; its getters
    need ``ALLOW_DETAIL_TEXTURE_READ`` (15), its setters only work before the
    texture is live or compiled.  The magnification filter may also be
    LINEAR_DETAIL, LINEAR_DETAIL_RGB or LINEAR_DETAIL_ALPHA.
    """

    ALLOW_DETAIL_TEXTURE_READ = 15
    LINEAR_DETAIL = 6
    LINEAR_DETAIL_RGB = 7
    LINEAR_DETAIL_ALPHA = 8
    DETAIL_ADD = 0
    DETAIL_MODULATE = 1
    _READ_CAPS = (ALLOW_DETAIL_TEXTURE_READ,)
    _MAG_FILTERS = Texture._MAG_FILTERS + ("LINEAR_DETAIL", "LINEAR_DETAIL_RGB", "LINEAR_DETAIL_ALPHA")
    _IMAGE_TYPE = ImageComponent2D

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._detail_image = None
        self._detail_texture_mode = Texture2D.DETAIL_MODULATE
        self._detail_texture_level = 2
        self._detail_texture_func: tuple = ()

    def _live_refs(self):
        refs = super()._live_refs()
        return refs + (self._detail_image,) if self._detail_image is not None else refs

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._detail_image = get_node_component(original._detail_image, force_duplicate)

    def set_detail_image(self, detail_texture) -> None:
        """Java3D ``setDetailImage(ImageComponent2D)`` (deprecated in Java3D 1.5, kept as data).

        Raises RestrictedAccessException if live or compiled, TypeError for a non-ImageComponent2D.
        """
        check_not_live(self, "setDetailImage")
        if detail_texture is not None and not isinstance(detail_texture, ImageComponent2D):
            raise TypeError(
                f"{describe(self)}: setDetailImage expects an ImageComponent2D or None, "
                f"got {type(detail_texture).__name__}"
            )
        old, self._detail_image = self._detail_image, detail_texture
        self._swap_ref(old, detail_texture)
        self._changed()

    def get_detail_image(self):
        """Java3D ``getDetailImage()``: the detail ImageComponent2D or None.

        Needs ``ALLOW_DETAIL_TEXTURE_READ`` when live or compiled.
        """
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailImage")
        return self._detail_image

    get_detail_texture_mode, set_detail_texture_mode = fixed_accessors(
        "detail_texture_mode",
        "DETAIL_TEXTURE",
        choice("DETAIL_ADD", "DETAIL_MODULATE"),
        "the detail texture mode",
    )

    def set_detail_texture_level(self, level) -> None:
        """Java3D ``setDetailTextureLevel`` (>= 0).

        Raises RestrictedAccessException if live or compiled, IllegalArgumentException if ``level < 0``.
        """
        check_not_live(self, "setDetailTextureLevel")
        level = integer(self, "setDetailTextureLevel", level)
        if level < 0:
            raise IllegalArgumentException(f"{describe(self)}: setDetailTextureLevel({level}): must be >= 0")
        self._detail_texture_level = level
        self._changed()

    def get_detail_texture_level(self) -> int:
        """Java3D ``getDetailTextureLevel()`` (default 2).  Needs ``ALLOW_DETAIL_TEXTURE_READ``."""
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailTextureLevel")
        return self._detail_texture_level

    def set_detail_texture_func(self, *args) -> None:
        """Java3D ``setDetailTextureFunc(lod[], pts[])`` / ``(Point2f[])``; None removes it.

        Raises RestrictedAccessException if live or compiled, IllegalStateException
        if the two arrays differ in length.
        """
        check_not_live(self, "setDetailTextureFunc")
        self._detail_texture_func = _pairs(self, "setDetailTextureFunc", args)
        self._changed()

    def get_detail_texture_func_points_count(self) -> int:
        """Java3D ``getDetailTextureFuncPointsCount()``.  Needs ``ALLOW_DETAIL_TEXTURE_READ``."""
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailTextureFuncPointsCount")
        return len(self._detail_texture_func)

    def get_detail_texture_func(self, *args):
        """Java3D ``getDetailTextureFunc(lod, pts)`` / ``(Point2f[])``; no argument: a list of pairs."""
        self._check_cap(self.ALLOW_DETAIL_TEXTURE_READ, "getDetailTextureFunc")
        return _get_pairs(self._detail_texture_func, args)
