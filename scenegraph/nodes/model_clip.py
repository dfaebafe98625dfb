"""Java3D ``ModelClip``: six clipping planes, in the node's local coordinates, for the shapes it reaches.

Each plane ``(A, B, C, D)`` (a Vector4d: x, y, z, w) keeps the half-space ``A x + B y + C z + D <= 0``
of the ModelClip's local coordinates (Java3D's ``ModelClip`` documentation; its OpenGL pipeline passes
the negated plane to ``glClipPlane``, whose kept side is ``>= 0``, under the ModelClip's
local-to-vworld as modelview: ``JoglPipeline.updateModelClip``, ``ModelClipRetained.update``).  Points on
a plane are kept.  The planes follow the node's scene-graph path: moving a TransformGroup above it moves
them.  Defaults (``ModelClipRetained``): ``x <= 1`` (1, 0, 0, -1), ``-x <= 1`` (-1, 0, 0, -1),
``y <= 1`` (0, 1, 0, -1), ``-y <= 1`` (0, -1, 0, -1), ``z <= 1`` (0, 0, 1, -1), ``-z <= 1``
(0, 0, -1, -1), all six enabled; no influencing region (so it clips nothing), universe scope.

Which shapes it clips (Java3D ``RenderingEnvironmentStructure.getInfluencingModelClip``): **one**
ModelClip acts on a shape, chosen among those that are live, not switched off, have at least one plane
enabled, whose influencing region (the BoundingLeaf's region if one is set, else the influencing bounds;
in world coordinates) intersects the shape's world bounds and - when their scope list is not empty - have
a scope Group above the shape; of several, the one whose region is closest to the shape's bounds
(``closestIntersection``), as for fogs.  Background geometry is never clipped.

Drawing (:mod:`scenegraph.backend`): the enabled planes of the chosen ModelClip, carried to world
coordinates (a plane transforms by the inverse transpose of the local-to-vworld), become
``gl_ClipDistance`` values of the Java3D vertex shader with ``GL_CLIP_DISTANCE0..5`` enabled: the same
geometric clipping as ``glClipPlane``.

Differences from Java3D
-----------------------
* A NaN or infinite plane component raises IllegalArgumentException (Java3D stores it).
* ``setPlanes`` / ``setEnables`` take any sequence of at least six entries and use the first six (as
  Java); a shorter one raises IndexError (Java: ArrayIndexOutOfBoundsException), None TypeError
  (Java: NullPointerException).
* Shapes drawn with a ShaderAppearance's own program, or with a glTF PBRMaterial (pyrender's program),
  are not clipped (Java3D's GLSL programs are clipped only when they write ``gl_ClipVertex``).
"""

from __future__ import annotations

import numpy as np

from .._naming import python_only
from .._validate import finite_double
from ..exceptions import IllegalArgumentException
from ..math.vecmath import Vector4d, to_floats
from ..core.scene_graph_object import describe
from .light import RegionScopedLeaf

__all__ = ["ModelClip"]

#: ``ModelClipRetained()``'s planes: the cube |x|, |y|, |z| <= 1.
DEFAULT_PLANES = (
    (1.0, 0.0, 0.0, -1.0),
    (-1.0, 0.0, 0.0, -1.0),
    (0.0, 1.0, 0.0, -1.0),
    (0.0, -1.0, 0.0, -1.0),
    (0.0, 0.0, 1.0, -1.0),
    (0.0, 0.0, -1.0, -1.0),
)


class ModelClip(RegionScopedLeaf):
    """Java3D ``ModelClip()``, ``ModelClip(planes)``, ``ModelClip(planes, enables)`` (module doc).

    ``planes``: six Vector4d (or any 4 numbers each), copied; ``enables``: six booleans (default all
    True).  Plane numbers are 0..5: another raises IllegalArgumentException, as Java3D does.
    """

    ALLOW_INFLUENCING_BOUNDS_READ = 12
    ALLOW_INFLUENCING_BOUNDS_WRITE = 13
    ALLOW_PLANE_READ = 14
    ALLOW_PLANE_WRITE = 15
    ALLOW_ENABLE_READ = 16
    ALLOW_ENABLE_WRITE = 17
    ALLOW_SCOPE_READ = 18
    ALLOW_SCOPE_WRITE = 19
    _READ_CAPS = (12, 14, 16, 18)
    _UNSHAREABLE = "ModelClip: illegal node under SharedGroup Branch"

    def __init__(self, planes=None, enables=None) -> None:
        super().__init__()
        self._region = None
        self._bounding_leaf = None
        self._planes: tuple = DEFAULT_PLANES
        self._enables: tuple = (True,) * 6
        if planes is not None:
            self._planes = self._six_planes(planes, "ModelClip(planes)")
        elif enables is not None:
            raise TypeError("ModelClip(planes, enables) needs the planes before the enables")
        if enables is not None:
            self._enables = self._six_enables(enables, "ModelClip(planes, enables)")

    # -- validation ---------------------------------------------------------------------------------
    def _plane_num(self, plane_num, what: str) -> int:
        if isinstance(plane_num, (bool, np.bool_)) or not isinstance(plane_num, (int, np.integer)):
            raise TypeError(f"{describe(self)}: {what} plane number must be an int, got {plane_num!r}")
        if not 0 <= plane_num <= 5:
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: illegal plane num value {int(plane_num)} (planes are 0..5)"
            )
        return int(plane_num)

    def _plane(self, plane, what: str) -> tuple:
        label = f"{describe(self)}: {what}"
        if plane is None:
            raise TypeError(f"{label} takes a Vector4d, got None")
        return tuple(finite_double(v, label) for v in to_floats(plane, 4, label))

    def _six(self, values, what: str) -> list:
        if values is None or isinstance(values, (str, bytes)):
            raise TypeError(f"{describe(self)}: {what} takes an array of 6, got {values!r}")
        values = list(values)
        if len(values) < 6:
            raise IndexError(f"{describe(self)}: {what}: an array of 6 is needed, got {len(values)} entries")
        return values[:6]

    def _six_planes(self, planes, what: str) -> tuple:
        return tuple(self._plane(p, what) for p in self._six(planes, what))

    def _six_enables(self, enables, what: str) -> tuple:
        return tuple(self._flag(e, what) for e in self._six(enables, what))

    def _flag(self, value, what: str) -> bool:
        if not isinstance(value, (bool, np.bool_)):
            raise TypeError(f"{describe(self)}: {what} takes booleans, got {value!r}")
        return bool(value)

    # -- planes ---------------------------------------------------------------------------------------
    def set_planes(self, planes) -> None:
        """Java3D ``setPlanes(Vector4d[])``: all six planes, copied (local coordinates)."""
        self._check_cap(ModelClip.ALLOW_PLANE_WRITE, "setPlanes")
        self._planes = self._six_planes(planes, "setPlanes")
        self._changed()

    def get_planes(self, planes=None) -> list:
        """Java3D ``getPlanes(Vector4d[])``: fills the six Vector4d of ``planes`` (and returns it), or
        returns a new list of six Vector4d."""
        self._check_cap(ModelClip.ALLOW_PLANE_READ, "getPlanes")
        if planes is None:
            return [Vector4d(*p) for p in self._planes]
        for i, plane in enumerate(self._planes):
            planes[i] = _fill4(planes[i], plane)
        return planes

    def set_plane(self, plane_num: int, plane) -> None:
        """Java3D ``setPlane(planeNum, Vector4d)``: plane ``plane_num`` (0..5), copied."""
        self._check_cap(ModelClip.ALLOW_PLANE_WRITE, "setPlane")
        index = self._plane_num(plane_num, "setPlane")
        value = self._plane(plane, "setPlane")
        self._planes = (*self._planes[:index], value, *self._planes[index + 1:])
        self._changed()

    def get_plane(self, plane_num: int, plane=None) -> Vector4d:
        """Java3D ``getPlane(planeNum, Vector4d)``: fills ``plane`` when given; returns the plane."""
        self._check_cap(ModelClip.ALLOW_PLANE_READ, "getPlane")
        return _fill4(plane, self._planes[self._plane_num(plane_num, "getPlane")])

    # -- enables -------------------------------------------------------------------------------------
    def set_enables(self, enables) -> None:
        """Java3D ``setEnables(boolean[])``: the six enable flags."""
        self._check_cap(ModelClip.ALLOW_ENABLE_WRITE, "setEnables")
        self._enables = self._six_enables(enables, "setEnables")
        self._changed()

    def get_enables(self, enables=None) -> list:
        """Java3D ``getEnables(boolean[])``: fills ``enables`` (and returns it), or returns a new list."""
        self._check_cap(ModelClip.ALLOW_ENABLE_READ, "getEnables")
        if enables is None:
            return list(self._enables)
        for i, flag in enumerate(self._enables):
            enables[i] = flag
        return enables

    def set_enable(self, plane_num: int, enable: bool) -> None:
        """Java3D ``setEnable(planeNum, enable)``: turn plane ``plane_num`` (0..5) on or off."""
        self._check_cap(ModelClip.ALLOW_ENABLE_WRITE, "setEnable")
        index = self._plane_num(plane_num, "setEnable")
        flag = self._flag(enable, "setEnable")
        self._enables = (*self._enables[:index], flag, *self._enables[index + 1:])
        self._changed()

    def get_enable(self, plane_num: int) -> bool:
        """Java3D ``getEnable(planeNum)``: whether plane ``plane_num`` (0..5) is on."""
        self._check_cap(ModelClip.ALLOW_ENABLE_READ, "getEnable")
        return self._enables[self._plane_num(plane_num, "getEnable")]

    planes = property(lambda self: self.get_planes(), lambda self, v: self.set_planes(v))
    enables = property(lambda self: self.get_enables(), lambda self, v: self.set_enables(v))

    # -- cloneTree ------------------------------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "ModelClip":
        """Java3D ``cloneNode``: a new ModelClip with this one's planes, enables, region and scopes."""
        return self._clone_as(ModelClip, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._planes = original._planes
        self._enables = original._enables

    # -- the render contract (scenegraph.render.extract) ----------------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``ModelClipRetained`` state, for the renderer: :meth:`RegionScopedLeaf.render_data`
        plus ``planes`` (six ``(A, B, C, D)``, local, kept where ``A x + B y + C z + D <= 0``) and
        ``enables`` (six bools)."""
        return {**super().render_data(), "planes": self._planes, "enables": self._enables}


def _fill4(target, values) -> Vector4d:
    """Java's ``getPlane(i, Vector4d)``: fill ``target`` (a vecmath tuple, list or array), or a new one."""
    plane = Vector4d(*values)
    return plane if target is None else plane.get(target)
