"""Java3D ``PolygonAttributes``: polygon mode, face culling, back-face normal flip and depth offset."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import accessors, boolean, choice, init_from, jfloat
from ...core.scene_graph_object import NodeComponent

__all__ = ["PolygonAttributes"]


class PolygonAttributes(NodeComponent):
    """Java3D ``PolygonAttributes``: rasterization mode, face culling, offset, normal flip.

    ``PolygonAttributes()`` is POLYGON_FILL, CULL_BACK, offset 0.0, no normal
    flip, offset factor 0.0; ``(mode, cull_face, offset)``, ``(..., flip)`` and
    ``(..., flip, offset_factor)`` as in Java3D (or keywords ``polygon_mode``,
    ``cull_face``, ``polygon_offset``, ``back_face_normal_flip``,
    ``polygon_offset_factor``).  A mode outside POLYGON_POINT..POLYGON_FILL or a
    cull face outside CULL_NONE..CULL_FRONT raises IllegalArgumentException.
    The offset and offset factor share ``ALLOW_OFFSET_READ`` / ``_WRITE``.
    """

    ALLOW_CULL_FACE_READ = 0
    ALLOW_CULL_FACE_WRITE = 1
    ALLOW_MODE_READ = 2
    ALLOW_MODE_WRITE = 3
    ALLOW_OFFSET_READ = 4
    ALLOW_OFFSET_WRITE = 5
    ALLOW_NORMAL_FLIP_READ = 6
    ALLOW_NORMAL_FLIP_WRITE = 7
    POLYGON_POINT = 0
    POLYGON_LINE = 1
    POLYGON_FILL = 2
    CULL_NONE = 0
    CULL_BACK = 1
    CULL_FRONT = 2
    _READ_CAPS = (ALLOW_CULL_FACE_READ, ALLOW_MODE_READ, ALLOW_OFFSET_READ, ALLOW_NORMAL_FLIP_READ)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._polygon_mode = PolygonAttributes.POLYGON_FILL
        self._cull_face = PolygonAttributes.CULL_BACK
        self._polygon_offset = 0.0
        self._back_face_normal_flip = False
        self._polygon_offset_factor = 0.0
        params = (
            "polygon_mode",
            "cull_face",
            "polygon_offset",
            "back_face_normal_flip",
            "polygon_offset_factor",
        )
        init_from(self, params, (0, 3, 4, 5), args, kwargs)

    get_cull_face, set_cull_face = accessors(
        "cull_face", "CULL_FACE", choice("CULL_NONE", "CULL_BACK", "CULL_FRONT"), "the faces culled"
    )
    get_polygon_mode, set_polygon_mode = accessors(
        "polygon_mode",
        "MODE",
        choice("POLYGON_POINT", "POLYGON_LINE", "POLYGON_FILL"),
        "the polygon rasterization mode",
    )
    get_polygon_offset, set_polygon_offset = accessors(
        "polygon_offset", "OFFSET", jfloat, "the constant depth offset"
    )
    get_polygon_offset_factor, set_polygon_offset_factor = accessors(
        "polygon_offset_factor", "OFFSET", jfloat, "the slope-scaled depth offset factor"
    )
    get_back_face_normal_flip, set_back_face_normal_flip = accessors(
        "back_face_normal_flip", "NORMAL_FLIP", boolean, "whether back-face normals are flipped before lighting"
    )

    cull_face = java_property("get_cull_face", "set_cull_face")
    polygon_mode = java_property("get_polygon_mode", "set_polygon_mode")
    polygon_offset = java_property("get_polygon_offset", "set_polygon_offset")
    polygon_offset_factor = java_property("get_polygon_offset_factor", "set_polygon_offset_factor")
    back_face_normal_flip = java_property("get_back_face_normal_flip", "set_back_face_normal_flip")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``PolygonAttributesRetained`` state, for the renderer.

        ``cull_face``, ``polygon_mode``, ``polygon_offset``, ``polygon_offset_factor`` and
        ``back_face_normal_flip``, read without capability checks (the renderer's read).
        """
        return {"cull_face": self._cull_face, "polygon_mode": self._polygon_mode,
                "polygon_offset": self._polygon_offset, "polygon_offset_factor": self._polygon_offset_factor,
                "back_face_normal_flip": self._back_face_normal_flip}
