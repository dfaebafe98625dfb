"""Java3D ``TransparencyAttributes``: transparency mode, value and blend functions."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import accessors, choice, init_from, jfloat
from ...core.scene_graph_object import NodeComponent

__all__ = ["TransparencyAttributes"]


_BLEND_EITHER = ("BLEND_ZERO", "BLEND_ONE", "BLEND_SRC_ALPHA", "BLEND_ONE_MINUS_SRC_ALPHA")


class TransparencyAttributes(NodeComponent):
    """Java3D ``TransparencyAttributes``: transparency mode, value and blend functions.

    ``TransparencyAttributes()`` is mode NONE, value 0.0, BLEND_SRC_ALPHA /
    BLEND_ONE_MINUS_SRC_ALPHA; ``(mode, value)`` and ``(mode, value, src_blend,
    dst_blend)`` as in Java3D (or keywords ``transparency_mode``, ``transparency``,
    ``src_blend_function``, ``dst_blend_function``).  A mode outside
    FASTEST..NONE, a source function outside BLEND_ZERO..BLEND_ONE_MINUS_DST_COLOR
    or a destination function that is BLEND_DST_COLOR/BLEND_ONE_MINUS_DST_COLOR
    or outside 0..7 raises IllegalArgumentException.  The value is not clamped.
    """

    ALLOW_MODE_READ = 0
    ALLOW_MODE_WRITE = 1
    ALLOW_VALUE_READ = 2
    ALLOW_VALUE_WRITE = 3
    ALLOW_BLEND_FUNCTION_READ = 4
    ALLOW_BLEND_FUNCTION_WRITE = 5
    FASTEST = 0
    NICEST = 1
    BLENDED = 2
    SCREEN_DOOR = 3
    NONE = 4
    BLEND_ZERO = 0
    BLEND_ONE = 1
    BLEND_SRC_ALPHA = 2
    BLEND_ONE_MINUS_SRC_ALPHA = 3
    BLEND_DST_COLOR = 4
    BLEND_ONE_MINUS_DST_COLOR = 5
    BLEND_SRC_COLOR = 6
    BLEND_ONE_MINUS_SRC_COLOR = 7
    _READ_CAPS = (ALLOW_MODE_READ, ALLOW_VALUE_READ, ALLOW_BLEND_FUNCTION_READ)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._transparency_mode = TransparencyAttributes.NONE
        self._transparency = 0.0
        self._src_blend_function = TransparencyAttributes.BLEND_SRC_ALPHA
        self._dst_blend_function = TransparencyAttributes.BLEND_ONE_MINUS_SRC_ALPHA
        params = ("transparency_mode", "transparency", "src_blend_function", "dst_blend_function")
        init_from(self, params, (0, 2, 4), args, kwargs)

    get_transparency_mode, set_transparency_mode = accessors(
        "transparency_mode",
        "MODE",
        choice("FASTEST", "NICEST", "BLENDED", "SCREEN_DOOR", "NONE"),
        "the transparency mode",
    )
    get_transparency, set_transparency = accessors(
        "transparency", "VALUE", jfloat, "the transparency, 0.0 (opaque) to 1.0 (fully transparent)"
    )
    get_src_blend_function, set_src_blend_function = accessors(
        "src_blend_function",
        "BLEND_FUNCTION",
        choice(*_BLEND_EITHER, "BLEND_DST_COLOR", "BLEND_ONE_MINUS_DST_COLOR"),
        "the source blend function",
    )
    get_dst_blend_function, set_dst_blend_function = accessors(
        "dst_blend_function",
        "BLEND_FUNCTION",
        choice(*_BLEND_EITHER, "BLEND_SRC_COLOR", "BLEND_ONE_MINUS_SRC_COLOR"),
        "the destination blend function",
    )

    transparency_mode = java_property("get_transparency_mode", "set_transparency_mode")
    transparency = java_property("get_transparency", "set_transparency")
    src_blend_function = java_property("get_src_blend_function", "set_src_blend_function")
    dst_blend_function = java_property("get_dst_blend_function", "set_dst_blend_function")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``TransparencyAttributesRetained`` state, for the renderer.

        ``transparency_mode``, ``transparency``, ``src_blend_function`` and ``dst_blend_function``, read
        without capability checks (the renderer's read).
        """
        return {"transparency_mode": self._transparency_mode, "transparency": self._transparency,
                "src_blend_function": self._src_blend_function,
                "dst_blend_function": self._dst_blend_function}
