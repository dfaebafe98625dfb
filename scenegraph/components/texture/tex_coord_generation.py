"""Java3D ``TexCoordGeneration``: texture coordinates generated from vertex positions (planes, mode)."""

from __future__ import annotations

from ..._naming import camel_name, java_property, python_only
from ...math.vecmath import Vector4f, to_floats
from ...core._accessors import accessors, boolean, choice, fixed_accessors, init_from
from ...core.scene_graph_object import NodeComponent, describe
from ._values import _f32, _fill

__all__ = ["TexCoordGeneration"]


class TexCoordGeneration(NodeComponent):
    """Java3D ``TexCoordGeneration``: texture coordinates computed from positions or normals.

    ``TexCoordGeneration()`` is enabled, OBJECT_LINEAR, TEXTURE_COORDINATE_2,
    plane S (1, 0, 0, 0), plane T (0, 1, 0, 0), planes R and Q (0, 0, 0, 0).
    ``(gen_mode, format)`` and ``(gen_mode, format, plane_s[, plane_t[, plane_r[,
    plane_q]]])`` as in Java3D (planes are Vector4f or any 4 numbers; the same
    names work as keywords).

    Generation modes: OBJECT_LINEAR=0, EYE_LINEAR=1 (s = plane . position, in
    object or eye coordinates), SPHERE_MAP=2, NORMAL_MAP=3, REFLECTION_MAP=4.
    Formats TEXTURE_COORDINATE_2=0, _3=1, _4=2 (not GeometryArray's numbering).

    Capabilities: ENABLE 0/1, FORMAT_READ 2, MODE_READ 3, PLANE 4/5.  The
    generation mode and format have no WRITE bit: setting them on a live or
    compiled object raises RestrictedAccessException, as in Java3D.

    Differences from Java3D: the constructor and ``set_format`` check their
    values (IllegalArgumentException); Java3D stores any int there.
    """

    ALLOW_ENABLE_READ = 0
    ALLOW_ENABLE_WRITE = 1
    ALLOW_FORMAT_READ = 2
    ALLOW_MODE_READ = 3
    ALLOW_PLANE_READ = 4
    ALLOW_PLANE_WRITE = 5

    OBJECT_LINEAR = 0
    EYE_LINEAR = 1
    SPHERE_MAP = 2
    NORMAL_MAP = 3
    REFLECTION_MAP = 4

    TEXTURE_COORDINATE_2 = 0
    TEXTURE_COORDINATE_3 = 1
    TEXTURE_COORDINATE_4 = 2

    _READ_CAPS = (0, 2, 3, 4)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._enable = True
        self._gen_mode = TexCoordGeneration.OBJECT_LINEAR
        self._format = TexCoordGeneration.TEXTURE_COORDINATE_2
        self._plane_s = (1.0, 0.0, 0.0, 0.0)
        self._plane_t = (0.0, 1.0, 0.0, 0.0)
        self._plane_r = (0.0, 0.0, 0.0, 0.0)
        self._plane_q = (0.0, 0.0, 0.0, 0.0)
        params = ("gen_mode", "format", "plane_s", "plane_t", "plane_r", "plane_q")
        if kwargs and not args and not {"gen_mode", "format"} <= set(kwargs):
            raise TypeError("TexCoordGeneration() with keywords needs gen_mode and format")
        init_from(self, params, (0, 2, 3, 4, 5, 6), args, kwargs)

    get_enable, set_enable = accessors(
        "enable", "ENABLE", boolean, "whether texture coordinate generation is on"
    )
    get_gen_mode, set_gen_mode = fixed_accessors(
        "gen_mode",
        "MODE",
        choice("OBJECT_LINEAR", "EYE_LINEAR", "SPHERE_MAP", "NORMAL_MAP", "REFLECTION_MAP"),
        "the texture coordinate generation mode",
    )
    get_format, set_format = fixed_accessors(
        "format",
        "FORMAT",
        choice("TEXTURE_COORDINATE_2", "TEXTURE_COORDINATE_3", "TEXTURE_COORDINATE_4"),
        "the number of generated coordinates",
    )

    def _set_plane(self, stem: str, plane) -> None:
        what = camel_name("set_plane_" + stem)
        self._check_cap(self.ALLOW_PLANE_WRITE, what)
        setattr(self, "_plane_" + stem, _f32(to_floats(plane, 4, f"{describe(self)}: {what}")))
        self._changed()

    def _get_plane(self, stem: str, plane):
        self._check_cap(self.ALLOW_PLANE_READ, camel_name("get_plane_" + stem))
        return _fill(plane, getattr(self, "_plane_" + stem), Vector4f)

    def set_plane_s(self, plane_s) -> None:
        """Java3D ``setPlaneS(Vector4f)``: the S plane equation (OBJECT_LINEAR, EYE_LINEAR).

        Needs ``ALLOW_PLANE_WRITE`` when live or compiled.
        """
        self._set_plane("s", plane_s)

    def set_plane_t(self, plane_t) -> None:
        """Java3D ``setPlaneT(Vector4f)``.  Needs ``ALLOW_PLANE_WRITE`` when live or compiled."""
        self._set_plane("t", plane_t)

    def set_plane_r(self, plane_r) -> None:
        """Java3D ``setPlaneR(Vector4f)``.  Needs ``ALLOW_PLANE_WRITE`` when live or compiled."""
        self._set_plane("r", plane_r)

    def set_plane_q(self, plane_q) -> None:
        """Java3D ``setPlaneQ(Vector4f)``.  Needs ``ALLOW_PLANE_WRITE`` when live or compiled."""
        self._set_plane("q", plane_q)

    def get_plane_s(self, plane_s=None):
        """Java3D ``getPlaneS(Vector4f)``: fill ``plane_s`` (and return it), or return a new Vector4f.

        Needs ``ALLOW_PLANE_READ`` when live or compiled.
        """
        return self._get_plane("s", plane_s)

    def get_plane_t(self, plane_t=None):
        """Java3D ``getPlaneT(Vector4f)``.  Needs ``ALLOW_PLANE_READ`` when live or compiled."""
        return self._get_plane("t", plane_t)

    def get_plane_r(self, plane_r=None):
        """Java3D ``getPlaneR(Vector4f)``.  Needs ``ALLOW_PLANE_READ`` when live or compiled."""
        return self._get_plane("r", plane_r)

    def get_plane_q(self, plane_q=None):
        """Java3D ``getPlaneQ(Vector4f)``.  Needs ``ALLOW_PLANE_READ`` when live or compiled."""
        return self._get_plane("q", plane_q)

    enable = java_property("get_enable", "set_enable")
    gen_mode = java_property("get_gen_mode", "set_gen_mode")
    format = java_property("get_format", "set_format")
    plane_s = java_property("get_plane_s", "set_plane_s")
    plane_t = java_property("get_plane_t", "set_plane_t")
    plane_r = java_property("get_plane_r", "set_plane_r")
    plane_q = java_property("get_plane_q", "set_plane_q")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``TexCoordGenerationRetained`` state, for the renderer.

        ``enable``, ``gen_mode``, ``format`` and the planes ``plane_s`` ... ``plane_q``, read without
        capability checks (Java3D ``TexCoordGenerationRetained``).
        """
        return {"enable": self._enable, "gen_mode": self._gen_mode, "format": self._format,
                "plane_s": self._plane_s, "plane_t": self._plane_t, "plane_r": self._plane_r,
                "plane_q": self._plane_q}
