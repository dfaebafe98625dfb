"""Java3D ``Texture3D``: a 3D texture of ImageComponent3D levels, with the R boundary mode."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...exceptions import IllegalArgumentException
from ..image_component import ImageComponent3D
from ...core._accessors import choice, fixed_accessors, integer
from ...core.scene_graph_object import describe
from .texture import Texture

__all__ = ["Texture3D"]


class Texture3D(Texture):
    """Java3D ``Texture3D``: a volume of ``depth`` slices, each ``width`` x ``height``, sampled at (s, t, r).

    ``Texture3D()`` (no size, not useful), ``Texture3D(mip_map_mode, format, width, height, depth)`` and
    ``Texture3D(mip_map_mode, format, width, height, depth, boundary_width)``, as in Java3D (or the same
    names as keywords); any size >= 1 (Java3D 1.5 dropped the power-of-two rule).  Each level's image is
    an :class:`~scenegraph.components.image_component.ImageComponent3D` (``set_image(level, image)``):
    its slice ``k`` is the layer at ``r = (k + 0.5) / depth``, each slice taken as a Texture2D image is
    (with ``yUp`` false its top row is ``t = 1``).  The texture coordinates come from the geometry's
    TEXTURE_COORDINATE_3 (or _4) sets or from a TexCoordGeneration with TEXTURE_COORDINATE_3; with only
    (s, t), r is OpenGL's current 0.

    The R coordinate has its own boundary mode (``set_boundary_mode_r``: CLAMP, WRAP, CLAMP_TO_EDGE,
    CLAMP_TO_BOUNDARY; WRAP by default), fixed once live or compiled as S and T's are; ``get_depth``
    and ``get_boundary_mode_r`` need ALLOW_SIZE_READ and ALLOW_BOUNDARY_MODE_READ.

    Mipmap levels are counted from the width and height alone, as in Java3D
    (``max(levels(w), levels(h)) + 1``); level ``n`` is ``max(w >> n, 1)`` x ``max(h >> n, 1)`` x
    ``max(d >> n, 1)`` (plus twice the boundary width each way).

    Differences from Java3D
        * A level image's depth is checked too (IllegalArgumentException): Java3D checks only its width
          and height, and uploads every level with the texture's full depth.
        * ``Texture3D(..)`` raises IllegalArgumentException for a depth < 1, as Java3D documents (its
          code stores it unchecked).
    """

    _IMAGE_TYPE = ImageComponent3D
    _PARAMS = ("mip_map_mode", "format", "width", "height", "depth", "boundary_width")
    _TARGET = "3d"

    def __init__(self, *args, **kwargs) -> None:
        self._depth = 0
        self._boundary_mode_r = Texture.WRAP
        super().__init__(*args, **kwargs)

    def _construct(self, values: dict) -> None:
        super()._construct(values)
        depth = integer(self, "Texture3D()", values["depth"])
        if depth < 1:
            raise IllegalArgumentException(
                f"{describe(self)}: Texture3D(): depth must be greater than 0, got {depth}"
            )
        self._depth = depth

    get_boundary_mode_r, set_boundary_mode_r = fixed_accessors(
        "boundary_mode_r",
        "BOUNDARY_MODE",
        choice("CLAMP", "WRAP", "CLAMP_TO_EDGE", "CLAMP_TO_BOUNDARY"),
        "the boundary mode of the R coordinate",
    )

    def get_depth(self) -> int:
        """Java3D ``getDepth()``: the depth of level 0 without the boundary (0 for ``Texture3D()``).

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_SIZE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_SIZE_READ, "getDepth")
        return self._depth

    def _check_level_image(self, what: str, level: int, image) -> None:
        super()._check_level_image(what, level, image)
        depth = max(self._depth >> level, 1)
        border = 2 * self._boundary_width
        if image._depth - border != depth:
            extra = f" plus a {self._boundary_width}-slice boundary" if border else ""
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: the image for level {level} has {image._depth} slices, "
                f"but level {level} of this texture of depth {self._depth} must have {depth}{extra}"
            )

    def _level_image(self, level: int, layer: int = 0):
        images = self._images
        ic = images[level] if images is not None and 0 <= level < len(images) else None
        if ic is None or not 0 <= layer < ic._depth or ic._images[layer] is None:
            return None
        return ic, ic._images[layer]

    depth = java_property("get_depth", doc="Read-only: get_depth().")
    boundary_mode_r = java_property("get_boundary_mode_r", "set_boundary_mode_r")

    @python_only
    def render_data(self) -> dict:
        """Java3D ``Texture3DRetained`` state, for the renderer: Texture's, with ``target`` ``"3d"``,
        ``depth`` (level 0, without the boundary) and ``boundary_mode_r``."""
        data = super().render_data()
        data["depth"] = self._depth
        data["boundary_mode_r"] = self._boundary_mode_r
        return data

    @python_only
    def render_level_depth(self, level: int):
        """Java3D ``Texture3DRetained`` state, for the renderer.

        The number of slices of ``level``'s image (boundary slices included), or None without one.
        """
        images = self._images
        ic = images[level] if images is not None and 0 <= level < len(images) else None
        return None if ic is None else ic._depth
