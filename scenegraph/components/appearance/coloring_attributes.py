"""Java3D ``ColoringAttributes``: the intrinsic colour and shade model of unlit geometry."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import accessors, choice, init_from
from ...core.scene_graph_object import NodeComponent
from ._colors import _color_accessors

__all__ = ["ColoringAttributes"]


class ColoringAttributes(NodeComponent):
    """Java3D ``ColoringAttributes``: the colour of unlit geometry and the shade model.

    ``ColoringAttributes()`` is white with SHADE_GOURAUD;
    ``ColoringAttributes(color, shade_model)`` and
    ``ColoringAttributes(r, g, b, shade_model)`` as in Java3D (keywords
    ``color=``, ``shade_model=`` also work).

    Differences from Java3D
    -----------------------
    The shade model must be FASTEST, NICEST, SHADE_FLAT or SHADE_GOURAUD
    (IllegalArgumentException); Java3D stores any int.
    """

    ALLOW_COLOR_READ = 0
    ALLOW_COLOR_WRITE = 1
    ALLOW_SHADE_MODEL_READ = 2
    ALLOW_SHADE_MODEL_WRITE = 3
    FASTEST = 0
    NICEST = 1
    SHADE_FLAT = 2
    SHADE_GOURAUD = 3
    _READ_CAPS = (ALLOW_COLOR_READ, ALLOW_SHADE_MODEL_READ)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._color = (1.0, 1.0, 1.0)
        self._shade_model = ColoringAttributes.SHADE_GOURAUD
        if len(args) == 4:
            args = (args[:3], args[3])
        init_from(self, ("color", "shade_model"), (0, 2), args, kwargs)

    get_color, set_color = _color_accessors("color", "COLOR", "the intrinsic colour, used for unlit geometry")
    get_shade_model, set_shade_model = accessors(
        "shade_model",
        "SHADE_MODEL",
        choice("FASTEST", "NICEST", "SHADE_FLAT", "SHADE_GOURAUD"),
        "the shade model",
    )

    color = java_property("get_color", "set_color")
    shade_model = java_property("get_shade_model", "set_shade_model")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``ColoringAttributesRetained`` state, for the renderer.

        ``color`` and ``shade_model``, read without capability checks (the renderer's read).
        """
        return {"color": self._color, "shade_model": self._shade_model}
