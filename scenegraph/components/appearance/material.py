"""Java3D ``Material``: the surface colours and shininess used when lighting is on."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import accessors, boolean, choice, clamped, init_from
from ...core.scene_graph_object import NodeComponent
from ._colors import _color_accessors, _rgb

__all__ = ["Material"]


class Material(NodeComponent):
    """Java3D ``Material``: the surface colours and shininess used when lighting is on.

    ``Material()`` uses the defaults: lighting enabled, ambient (0.2, 0.2, 0.2),
    emissive (0, 0, 0), diffuse (1, 1, 1), specular (1, 1, 1), shininess 64,
    colour target DIFFUSE.  ``Material(ambient, emissive, diffuse, specular,
    shininess)`` takes Java3D's argument order (A, E, D, S); the same five names
    may be given as keywords.  Every accessor is guarded by
    ``ALLOW_COMPONENT_READ`` / ``ALLOW_COMPONENT_WRITE``.

    Differences from Java3D
    -----------------------
    * The 5-argument constructor clamps shininess to [1, 128] as documented;
      Java3D's code stores the constructor's value unclamped (setShininess clamps).
    * ``set_color_target`` rejects values outside AMBIENT..AMBIENT_AND_DIFFUSE.
    * ``set_diffuse_color`` also takes a Color4f or 4-sequence; its alpha is
      dropped, as Java3D's ``setDiffuseColor(r, g, b, a)`` does.
    """

    ALLOW_COMPONENT_READ = 0
    ALLOW_COMPONENT_WRITE = 1
    AMBIENT = 0
    EMISSIVE = 1
    DIFFUSE = 2
    SPECULAR = 3
    AMBIENT_AND_DIFFUSE = 4
    _READ_CAPS = (ALLOW_COMPONENT_READ,)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._ambient_color = _rgb(0.2, 0.2, 0.2)
        self._emissive_color = (0.0, 0.0, 0.0)
        self._diffuse_color = (1.0, 1.0, 1.0)
        self._specular_color = (1.0, 1.0, 1.0)
        self._shininess = 64.0
        self._lighting_enable = True
        self._color_target = Material.DIFFUSE
        params = ("ambient_color", "emissive_color", "diffuse_color", "specular_color", "shininess")
        init_from(self, params, (0, 5), args, kwargs)

    get_ambient_color, set_ambient_color = _color_accessors(
        "ambient_color", "COMPONENT", "the ambient colour"
    )
    get_emissive_color, set_emissive_color = _color_accessors(
        "emissive_color", "COMPONENT", "the emissive colour"
    )
    get_diffuse_color, set_diffuse_color = _color_accessors(
        "diffuse_color", "COMPONENT", "the diffuse colour", alpha=True
    )
    get_specular_color, set_specular_color = _color_accessors(
        "specular_color", "COMPONENT", "the specular colour"
    )
    get_shininess, set_shininess = accessors(
        "shininess", "COMPONENT", clamped(1.0, 128.0), "the specular exponent (1 = dull, 128 = very shiny)"
    )
    get_lighting_enable, set_lighting_enable = accessors(
        "lighting_enable", "COMPONENT", boolean, "whether lighting is enabled"
    )
    get_color_target, set_color_target = accessors(
        "color_target",
        "COMPONENT",
        choice("AMBIENT", "EMISSIVE", "DIFFUSE", "SPECULAR", "AMBIENT_AND_DIFFUSE"),
        "the material colour that per-vertex colours replace",
    )

    ambient_color = java_property("get_ambient_color", "set_ambient_color")
    emissive_color = java_property("get_emissive_color", "set_emissive_color")
    diffuse_color = java_property("get_diffuse_color", "set_diffuse_color")
    specular_color = java_property("get_specular_color", "set_specular_color")
    shininess = java_property("get_shininess", "set_shininess")
    lighting_enable = java_property("get_lighting_enable", "set_lighting_enable")
    color_target = java_property("get_color_target", "set_color_target")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``MaterialRetained`` state, for the renderer.

        What lighting uses, read without capability checks: ``lighting_enable``, the ``ambient``,
        ``emissive``, ``diffuse``, ``specular`` colours, ``shininess`` and ``color_target``.
        """
        return {"lighting_enable": self._lighting_enable, "ambient": self._ambient_color,
                "emissive": self._emissive_color, "diffuse": self._diffuse_color,
                "specular": self._specular_color, "shininess": self._shininess,
                "color_target": self._color_target}
