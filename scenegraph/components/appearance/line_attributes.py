"""Java3D ``LineAttributes``: line width, pattern and antialiasing."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...exceptions import IllegalArgumentException
from ...core._accessors import accessors, boolean, choice, clamped, init_from, int32, integer, jfloat
from ...core.scene_graph_object import NodeComponent

__all__ = ["LineAttributes"]


class LineAttributes(NodeComponent):
    """Java3D ``LineAttributes``: line width, pattern and antialiasing.

    ``LineAttributes()`` is width 1.0, PATTERN_SOLID, mask 0xFFFF, scale factor 1,
    no antialiasing; ``LineAttributes(width, pattern, antialiasing)`` as in
    Java3D (or keywords ``line_width``, ``line_pattern``,
    ``line_antialiasing_enable``).  As in Java3D the constructor accepts
    PATTERN_SOLID..PATTERN_DASH_DOT only, while ``set_line_pattern`` also takes
    PATTERN_USER_DEFINED; other values raise IllegalArgumentException.  The
    pattern mask and scale factor share ``ALLOW_PATTERN_READ`` / ``_WRITE``; the
    scale factor is clamped to [1, 15].
    """

    ALLOW_WIDTH_READ = 0
    ALLOW_WIDTH_WRITE = 1
    ALLOW_PATTERN_READ = 2
    ALLOW_PATTERN_WRITE = 3
    ALLOW_ANTIALIASING_READ = 4
    ALLOW_ANTIALIASING_WRITE = 5
    PATTERN_SOLID = 0
    PATTERN_DASH = 1
    PATTERN_DOT = 2
    PATTERN_DASH_DOT = 3
    PATTERN_USER_DEFINED = 4
    _READ_CAPS = (ALLOW_WIDTH_READ, ALLOW_PATTERN_READ, ALLOW_ANTIALIASING_READ)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._line_width = 1.0
        self._line_pattern = LineAttributes.PATTERN_SOLID
        self._pattern_mask = 0xFFFF
        self._pattern_scale_factor = 1
        self._line_antialiasing_enable = False
        params = ("line_width", "line_pattern", "line_antialiasing_enable")
        pattern = dict(zip(params, args)).get("line_pattern", kwargs.get("line_pattern"))
        if pattern is not None and integer(self, "LineAttributes()", pattern) == self.PATTERN_USER_DEFINED:
            raise IllegalArgumentException(
                "LineAttributes(width, pattern, antialiasing): pattern must be PATTERN_SOLID, PATTERN_DASH, "
                "PATTERN_DOT or PATTERN_DASH_DOT; set PATTERN_USER_DEFINED with set_line_pattern"
            )
        init_from(self, params, (0, 3), args, kwargs)

    get_line_width, set_line_width = accessors("line_width", "WIDTH", jfloat, "the line width in pixels")
    get_line_pattern, set_line_pattern = accessors(
        "line_pattern",
        "PATTERN",
        choice("PATTERN_SOLID", "PATTERN_DASH", "PATTERN_DOT", "PATTERN_DASH_DOT", "PATTERN_USER_DEFINED"),
        "the line pattern",
    )
    get_pattern_mask, set_pattern_mask = accessors(
        "pattern_mask", "PATTERN", int32, "the 16-bit mask of PATTERN_USER_DEFINED (bit 0 = first pixel)"
    )
    get_pattern_scale_factor, set_pattern_scale_factor = accessors(
        "pattern_scale_factor", "PATTERN", clamped(1, 15, integer), "the pixels per bit of the pattern mask"
    )
    get_line_antialiasing_enable, set_line_antialiasing_enable = accessors(
        "line_antialiasing_enable", "ANTIALIASING", boolean, "whether lines are antialiased"
    )

    line_width = java_property("get_line_width", "set_line_width")
    line_pattern = java_property("get_line_pattern", "set_line_pattern")
    pattern_mask = java_property("get_pattern_mask", "set_pattern_mask")
    pattern_scale_factor = java_property("get_pattern_scale_factor", "set_pattern_scale_factor")
    line_antialiasing_enable = java_property("get_line_antialiasing_enable", "set_line_antialiasing_enable")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``LineAttributesRetained`` state, for the renderer.

        ``line_width``, read without capability checks (patterns and antialiasing are not drawn).
        """
        return {"line_width": self._line_width}
