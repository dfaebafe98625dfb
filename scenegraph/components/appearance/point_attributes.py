"""Java3D ``PointAttributes``: point size and antialiasing."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import accessors, boolean, init_from, jfloat
from ...core.scene_graph_object import NodeComponent

__all__ = ["PointAttributes"]


class PointAttributes(NodeComponent):
    """Java3D ``PointAttributes``: point size and antialiasing.

    ``PointAttributes()`` is size 1.0 without antialiasing;
    ``PointAttributes(size, antialiasing)`` as in Java3D (or keywords
    ``point_size``, ``point_antialiasing_enable``).
    """

    ALLOW_SIZE_READ = 0
    ALLOW_SIZE_WRITE = 1
    ALLOW_ANTIALIASING_READ = 2
    ALLOW_ANTIALIASING_WRITE = 3
    _READ_CAPS = (ALLOW_SIZE_READ, ALLOW_ANTIALIASING_READ)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._point_size = 1.0
        self._point_antialiasing_enable = False
        init_from(self, ("point_size", "point_antialiasing_enable"), (0, 2), args, kwargs)

    get_point_size, set_point_size = accessors("point_size", "SIZE", jfloat, "the point size in pixels")
    get_point_antialiasing_enable, set_point_antialiasing_enable = accessors(
        "point_antialiasing_enable", "ANTIALIASING", boolean, "whether points are antialiased"
    )

    point_size = java_property("get_point_size", "set_point_size")
    point_antialiasing_enable = java_property(
        "get_point_antialiasing_enable", "set_point_antialiasing_enable"
    )

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``PointAttributesRetained`` state, for the renderer.

        ``point_size``, read without capability checks (antialiasing is not drawn).
        """
        return {"point_size": self._point_size}
