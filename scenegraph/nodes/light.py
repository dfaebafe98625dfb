"""Lights: Java3D ``Light`` and its four kinds (ambient, directional, point, spot).

A light acts on a shape only when it is enabled, not switched off by a Switch
above it, its influencing region (``setInfluencingBounds``, or the region of
``setInfluencingBoundingLeaf``, which overrides it) intersects the shape's
world bounds, and - when its scope list is not empty - the shape is below one
of the scope Groups.  **A light with no influencing region lights nothing**
(Java3D's default: ``LightRetained`` starts with a null region).  Positions
and directions are in the light's local coordinates and follow its
scene-graph path.

Differences from Java3D
-----------------------
* Out-of-range arguments raise TypeError/IllegalArgumentException where Java
  would throw NullPointerException.
* Colours, positions, directions and attenuations are stored rounded to
  float32 (Java's ``Color3f``/``Point3f``/``Vector3f``); a NaN or infinite
  component (after that rounding: ``1e39`` overflows a float) raises
  IllegalArgumentException, as do a NaN spread angle and a NaN or infinite
  concentration.  Java3D stores them and lights the scene with NaN.
"""

from __future__ import annotations

import math

import numpy as np

from .._naming import python_only
from .._validate import finite_float, finite_floats, to_float32
from ..exceptions import IllegalArgumentException
from ..math.vecmath import Color3f, Point3f, Vector3f, to_floats
from .bounding_leaf import region_accessors
from .group import Group
from .node import Leaf
from ..core.scene_graph_object import Enumeration, describe

__all__ = ["Light", "AmbientLight", "DirectionalLight", "PointLight", "SpotLight"]


def vector_args(owner, what: str, args) -> tuple[float, float, float]:
    """``(tuple3)`` or ``(x, y, z)`` -> three float32-rounded floats, all finite.

    A NaN or infinite component raises IllegalArgumentException naming ``what``.
    """
    label = f"{describe(owner)}: {what}"
    if len(args) == 1:
        return finite_floats(to_floats(args[0], 3, label), label)
    if len(args) == 3:
        return finite_floats(to_floats(args, 3, label), label)
    raise TypeError(f"{describe(owner)}: {what} takes a 3-tuple or 3 floats, got {len(args)} arguments")


def fill3(target, values, new):
    """Java's ``getX(Tuple3f t)``: fill ``target`` when given, return it (or a new ``new(values)``)."""
    if target is None:
        return new(*values)
    if hasattr(target, "x"):
        target.x, target.y, target.z = values
    else:
        target[0], target[1], target[2] = values
    return target


class RegionScopedLeaf(Leaf):
    """What Light, Fog and AlternateAppearance share: an influencing region and a scope list.

    ``set/getInfluencingBounds``, ``set/getInfluencingBoundingLeaf`` and the scope list (``setScope``,
    ``addScope`` ... ``removeAllScopes``).  Subclasses define the ``ALLOW_INFLUENCING_BOUNDS_*`` and
    ``ALLOW_SCOPE_*`` bits (their values differ from class to class) and set ``_region`` and
    ``_bounding_leaf``.  An empty scope list means universe scope (only the influencing region limits
    the leaf).
    """

    (
        set_influencing_bounds,
        get_influencing_bounds,
        set_influencing_bounding_leaf,
        get_influencing_bounding_leaf,
    ) = region_accessors(
        "influencing", "ALLOW_INFLUENCING_BOUNDS_READ", "ALLOW_INFLUENCING_BOUNDS_WRITE", "influencing region"
    )

    influencing_bounds = property(
        lambda self: self.get_influencing_bounds(), lambda self, v: self.set_influencing_bounds(v)
    )
    influencing_bounding_leaf = property(
        lambda self: self.get_influencing_bounding_leaf(),
        lambda self, v: self.set_influencing_bounding_leaf(v),
    )

    def __init__(self) -> None:
        super().__init__()
        self._scopes: list = []

    def _valid_scope(self, scope, what: str):
        if not isinstance(scope, Group):
            raise TypeError(f"{describe(self)}: {what} takes a Group, got {type(scope).__name__}")
        return scope

    def _scope_index(self, index, what: str, extra: int = 0) -> int:
        if isinstance(index, bool) or not isinstance(index, int):
            raise TypeError(f"{describe(self)}: {what} index must be an int, got {index!r}")
        if not 0 <= index < len(self._scopes) + extra:
            raise IndexError(
                f"{describe(self)}: {what} index {index} out of range ({len(self._scopes)} scopes)"
            )
        return index

    def set_scope(self, scope: Group, index: int) -> None:
        """Java3D ``setScope``: replace the scope Group at ``index``."""
        self._check_cap(self.ALLOW_SCOPE_WRITE, "setScope")
        self._scopes[self._scope_index(index, "setScope")] = self._valid_scope(scope, "setScope")
        self._changed()

    def get_scope(self, index: int) -> Group:
        """Java3D ``getScope``: the scope Group at ``index``."""
        self._check_cap(self.ALLOW_SCOPE_READ, "getScope")
        return self._scopes[self._scope_index(index, "getScope")]

    def insert_scope(self, scope: Group, index: int) -> None:
        """Java3D ``insertScope``: insert a scope Group at ``index``."""
        self._check_cap(self.ALLOW_SCOPE_WRITE, "insertScope")
        self._scopes.insert(
            self._scope_index(index, "insertScope", 1), self._valid_scope(scope, "insertScope")
        )
        self._changed()

    def add_scope(self, scope: Group) -> None:
        """Java3D ``addScope``: append a scope Group."""
        self._check_cap(self.ALLOW_SCOPE_WRITE, "addScope")
        self._scopes.append(self._valid_scope(scope, "addScope"))
        self._changed()

    def remove_scope(self, index_or_scope) -> None:
        """Java3D ``removeScope(int)`` / ``removeScope(Group)`` (a Group not in the list is ignored)."""
        self._check_cap(self.ALLOW_SCOPE_WRITE, "removeScope")
        if isinstance(index_or_scope, Group):
            index = self.index_of_scope(index_or_scope)
            if index < 0:
                return
        else:
            index = self._scope_index(index_or_scope, "removeScope")
        del self._scopes[index]
        self._changed()

    def remove_all_scopes(self) -> None:
        """Java3D ``removeAllScopes``: back to universe scope."""
        self._check_cap(self.ALLOW_SCOPE_WRITE, "removeAllScopes")
        self._scopes.clear()
        self._changed()

    def get_all_scopes(self) -> Enumeration:
        """Java3D ``getAllScopes``: an Enumeration of the scope Groups."""
        self._check_cap(self.ALLOW_SCOPE_READ, "getAllScopes")
        return Enumeration(self._scopes)

    def num_scopes(self) -> int:
        """Java3D ``numScopes``: 0 means universe scope."""
        self._check_cap(self.ALLOW_SCOPE_READ, "numScopes")
        return len(self._scopes)

    def index_of_scope(self, scope: Group) -> int:
        """Java3D ``indexOfScope``: the index of ``scope``, or -1."""
        self._check_cap(self.ALLOW_SCOPE_READ, "indexOfScope")
        return next((i for i, s in enumerate(self._scopes) if s is scope), -1)

    # -- cloneTree ------------------------------------------------------------
    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._region = original._region.clone() if original._region is not None else None
        # references to other nodes: moved to their copies by update_node_references
        self._bounding_leaf = original._bounding_leaf
        self._scopes = list(original._scopes)

    def update_node_references(self, reference_table) -> None:
        """Java3D ``updateNodeReferences``: the bounding leaf and scope Groups become their copies.

        Called by cloneTree.  A bounding leaf or scope outside the cloned
        subgraph raises DanglingReferenceException, unless the cloneTree allows
        dangling references (then the original is kept).
        """
        super().update_node_references(reference_table)
        if self._bounding_leaf is not None:
            self._bounding_leaf = reference_table.get_new_object_reference(self._bounding_leaf)
        self._scopes = [
            reference_table.get_new_object_reference(s) if s is not None else None for s in self._scopes
        ]

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``LightRetained`` / ``FogRetained`` / ``AlternateAppearanceRetained`` state, for the
        renderer, read without capability checks.

        ``region`` (the influencing Bounds, local, or None) and ``bounding_leaf`` (the BoundingLeaf
        overriding it, or None); ``scopes`` (the scope Groups; empty: universal).  Subclasses add their
        own fields.
        """
        return {"region": self._region, "bounding_leaf": self._bounding_leaf, "scopes": self._scopes}


class ScopedLeaf(RegionScopedLeaf):
    """What Light and Fog share: a colour, besides the region and scopes of :class:`RegionScopedLeaf`.

    ``setColor``/``getColor``; subclasses define the ``ALLOW_COLOR_*`` bits and set ``_color``.
    """

    def set_color(self, *color) -> None:
        """Java3D ``setColor``: ``(Color3f)`` or ``(r, g, b)``."""
        self._check_cap(self.ALLOW_COLOR_WRITE, "setColor")
        self._color = vector_args(self, "setColor", color)
        self._changed()

    def get_color(self, color=None) -> Color3f:
        """Java3D ``getColor(Color3f)``: fills ``color`` when given; returns the colour."""
        self._check_cap(self.ALLOW_COLOR_READ, "getColor")
        return fill3(color, self._color, Color3f)

    color = property(lambda self: self.get_color(), lambda self, v: self.set_color(v))

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._color = original._color

    @python_only
    def render_data(self) -> dict:
        """:meth:`RegionScopedLeaf.render_data` plus ``color`` (r, g, b)."""
        return {**super().render_data(), "color": self._color}


class Light(ScopedLeaf):
    """Java3D ``Light`` (abstract): enable flag, colour, influencing region and scope.

    Defaults: enabled, white, no influencing bounds (so it lights nothing),
    no bounding leaf, universe scope.  ``Light()``, ``Light(color)``,
    ``Light(light_on, color)`` as in Java3D.
    """

    ALLOW_STATE_READ = 12
    ALLOW_STATE_WRITE = 13
    ALLOW_COLOR_READ = 14
    ALLOW_COLOR_WRITE = 15
    ALLOW_INFLUENCING_BOUNDS_READ = 16
    ALLOW_INFLUENCING_BOUNDS_WRITE = 17
    ALLOW_SCOPE_READ = 28
    ALLOW_SCOPE_WRITE = 29
    _READ_CAPS = (12, 14, 16, 28)

    def __init__(self, *args) -> None:
        if type(self) is Light:
            raise TypeError("Light is abstract: use AmbientLight, DirectionalLight, PointLight or SpotLight")
        super().__init__()
        self._enable = True
        self._color = (1.0, 1.0, 1.0)
        self._region = None
        self._bounding_leaf = None
        self._defaults()
        self._rest_args(self._light_args(args), len(args))

    def _defaults(self) -> None:
        """Set the subclass's own defaults (before the constructor arguments are read)."""

    def _rest_args(self, rest: tuple, given: int) -> None:
        """Read the constructor arguments after ``([light_on,] color)``."""
        if rest:
            raise TypeError(f"{type(self).__name__}() got {given} arguments it cannot take")

    def _light_args(self, args) -> tuple:
        """Consume the leading ``([light_on,] color)`` of a constructor; return the rest."""
        if args and isinstance(args[0], (bool, np.bool_)):
            self._enable = bool(args[0])
            if len(args) < 2:
                raise TypeError(f"{type(self).__name__}(light_on, color, ...) needs a colour after light_on")
            args = args[1:]
        if args:
            self._color = vector_args(self, f"{type(self).__name__}(color)", args[:1])
            args = args[1:]
        return args

    def set_enable(self, state: bool) -> None:
        """Java3D ``setEnable``: turn the light on or off."""
        self._check_cap(Light.ALLOW_STATE_WRITE, "setEnable")
        self._enable = bool(state)
        self._changed()

    def get_enable(self) -> bool:
        """Java3D ``getEnable``: whether the light is on."""
        self._check_cap(Light.ALLOW_STATE_READ, "getEnable")
        return self._enable

    enable = property(lambda self: self.get_enable(), lambda self, v: self.set_enable(v))

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._enable = original._enable

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``LightRetained`` state, for the renderer.

        :meth:`ScopedLeaf.render_data` plus ``enable`` (``getEnable``).
        """
        return {**super().render_data(), "enable": self._enable}


class AmbientLight(Light):
    """Java3D ``AmbientLight``: light from no direction, ``AmbientLight([light_on,] [color])``.

    The ambient lights acting on a shape are summed and each channel clamped
    to 1 (the OpenGL scene ambient Java3D sets); they light every surface
    equally, scaled by the Material's ambient colour.
    """

    def clone_node(self, force_duplicate: bool = False) -> "AmbientLight":
        """Java3D ``cloneNode``: a new AmbientLight with this one's state."""
        return self._clone_as(AmbientLight, force_duplicate)


class DirectionalLight(Light):
    """Java3D ``DirectionalLight``: parallel light travelling along ``direction`` (default (0, 0, -1)).

    ``DirectionalLight()``, ``(color, direction)``, ``(light_on, color, direction)``.
    """

    ALLOW_DIRECTION_READ = 18
    ALLOW_DIRECTION_WRITE = 19
    _READ_CAPS = (18,)

    def _defaults(self) -> None:
        self._direction = (0.0, 0.0, -1.0)

    def _rest_args(self, rest: tuple, given: int) -> None:
        if len(rest) == 1:
            self._direction = vector_args(self, "DirectionalLight(direction)", rest)
        elif rest:
            raise TypeError(f"DirectionalLight() takes ([light_on,] color, direction), got {given} arguments")

    def set_direction(self, *direction) -> None:
        """Java3D ``setDirection``: ``(Vector3f)`` or ``(x, y, z)``, in the light's local coordinates."""
        self._check_cap(DirectionalLight.ALLOW_DIRECTION_WRITE, "setDirection")
        self._direction = vector_args(self, "setDirection", direction)
        self._changed()

    def get_direction(self, direction=None) -> Vector3f:
        """Java3D ``getDirection(Vector3f)``: fills ``direction`` when given; returns it."""
        self._check_cap(DirectionalLight.ALLOW_DIRECTION_READ, "getDirection")
        return fill3(direction, self._direction, Vector3f)

    direction = property(lambda self: self.get_direction(), lambda self, v: self.set_direction(v))

    def clone_node(self, force_duplicate: bool = False) -> "DirectionalLight":
        """Java3D ``cloneNode``: a new DirectionalLight with this one's state."""
        return self._clone_as(DirectionalLight, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._direction = original._direction

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``DirectionalLightRetained`` state, for the renderer.

        :meth:`Light.render_data` plus ``direction`` (local, as set).
        """
        return {**super().render_data(), "direction": self._direction}


class PointLight(Light):
    """Java3D ``PointLight``: light radiating from ``position``, attenuated with distance.

    ``PointLight()``, ``(color, position, attenuation)``, ``(light_on, color,
    position, attenuation)``.  Defaults: position (0, 0, 0), attenuation
    (constant, linear, quadratic) = (1, 0, 0), i.e. no fall-off.  The
    attenuation ``1 / (c + l·d + q·d²)`` measures ``d`` in the light's local
    units (Java3D divides l and q by the light's local-to-eye scale).
    """

    ALLOW_POSITION_READ = 18
    ALLOW_POSITION_WRITE = 19
    ALLOW_ATTENUATION_READ = 20
    ALLOW_ATTENUATION_WRITE = 21
    _READ_CAPS = (18, 20)

    def _defaults(self) -> None:
        self._position = (0.0, 0.0, 0.0)
        self._attenuation = (1.0, 0.0, 0.0)

    def _rest_args(self, rest: tuple, given: int) -> None:
        super()._rest_args(self._point_args(rest), given)

    def _point_args(self, rest) -> tuple:
        if rest:
            if len(rest) < 2:
                raise TypeError(f"{type(self).__name__}(color, position, attenuation, ...) needs both")
            self._position = vector_args(self, f"{type(self).__name__}(position)", rest[:1])
            self._attenuation = vector_args(self, f"{type(self).__name__}(attenuation)", rest[1:2])
            rest = rest[2:]
        return rest

    def set_position(self, *position) -> None:
        """Java3D ``setPosition``: ``(Point3f)`` or ``(x, y, z)``, in the light's local coordinates."""
        self._check_cap(PointLight.ALLOW_POSITION_WRITE, "setPosition")
        self._position = vector_args(self, "setPosition", position)
        self._changed()

    def get_position(self, position=None) -> Point3f:
        """Java3D ``getPosition(Point3f)``: fills ``position`` when given; returns it."""
        self._check_cap(PointLight.ALLOW_POSITION_READ, "getPosition")
        return fill3(position, self._position, Point3f)

    def set_attenuation(self, *attenuation) -> None:
        """Java3D ``setAttenuation``: ``(Point3f)`` or ``(constant, linear, quadratic)``."""
        self._check_cap(PointLight.ALLOW_ATTENUATION_WRITE, "setAttenuation")
        self._attenuation = vector_args(self, "setAttenuation", attenuation)
        self._changed()

    def get_attenuation(self, attenuation=None) -> Point3f:
        """Java3D ``getAttenuation(Point3f)``: ``(constant, linear, quadratic)``."""
        self._check_cap(PointLight.ALLOW_ATTENUATION_READ, "getAttenuation")
        return fill3(attenuation, self._attenuation, Point3f)

    position = property(lambda self: self.get_position(), lambda self, v: self.set_position(v))
    attenuation = property(lambda self: self.get_attenuation(), lambda self, v: self.set_attenuation(v))

    def clone_node(self, force_duplicate: bool = False) -> "PointLight":
        """Java3D ``cloneNode``: a new PointLight with this one's state."""
        return self._clone_as(PointLight, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._position = original._position
        self._attenuation = original._attenuation

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``PointLightRetained`` state, for the renderer.

        :meth:`Light.render_data` plus ``position`` (local) and ``attenuation`` (constant, linear, quadratic).
        """
        return {**super().render_data(), "position": self._position, "attenuation": self._attenuation}


_PI_F = np.float32(math.pi)
_HALF_PI_F = _PI_F * np.float32(0.5)  # Java's (float) Math.PI * 0.5f = 1.5707964f


def _spread(value: float, what: str) -> float:
    """``SpotLightRetained.initSpreadAngle``: < 0 -> 0, > π/2 -> π, else unchanged, all in float.

    Java compares the float angle with ``(float) Math.PI * 0.5f``, so
    ``Math.PI / 2`` (rounded up to 1.5707964f) is not above it and keeps its
    90° cone.  A NaN angle raises IllegalArgumentException (Java stores it).
    """
    angle = to_float32(value)
    if math.isnan(angle):
        raise IllegalArgumentException(f"{what}: the spread angle is NaN")
    if angle < np.float32(0.0):
        return 0.0
    if angle > _HALF_PI_F:
        return float(_PI_F)
    return float(angle)


class SpotLight(PointLight):
    """Java3D ``SpotLight``: a PointLight limited to a cone around ``direction``.

    ``SpotLight()``, ``(color, position, attenuation, direction, spread_angle,
    concentration)`` and the same with a leading ``light_on``.  Defaults:
    direction (0, 0, -1), spread angle π (no cone), concentration 0.  The
    spread angle is clamped as Java3D's ``SpotLightRetained.initSpreadAngle``
    does, comparing in float: below 0 -> 0, above ``(float) π/2`` -> π (a
    full sphere); ``math.pi / 2`` itself keeps a 90° cone.  Inside the cone
    the light is scaled by ``cos(angle to axis) ** concentration``; outside
    it is 0.
    """

    ALLOW_SPREAD_ANGLE_WRITE = 22
    ALLOW_SPREAD_ANGLE_READ = 23
    ALLOW_CONCENTRATION_WRITE = 24
    ALLOW_CONCENTRATION_READ = 25
    ALLOW_DIRECTION_WRITE = 26
    ALLOW_DIRECTION_READ = 27
    _READ_CAPS = (23, 25, 27)

    def _defaults(self) -> None:
        super()._defaults()
        self._direction = (0.0, 0.0, -1.0)
        self._spread_angle = float(_PI_F)
        self._concentration = 0.0

    def _rest_args(self, rest: tuple, given: int) -> None:
        rest = self._point_args(rest)
        if len(rest) == 3:
            self._direction = vector_args(self, "SpotLight(direction)", rest[:1])
            what = f"{describe(self)}: SpotLight(spreadAngle)"
            self._spread_angle = _spread(self._number(rest[1], "SpotLight(spreadAngle)"), what)
            self._concentration = self._exponent(rest[2], "SpotLight(concentration)")
        elif rest:
            raise TypeError(
                "SpotLight() takes ([light_on,] color, position, attenuation, direction, spread_angle, "
                "concentration)"
            )

    def _number(self, value, what: str) -> float:
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number)):
            raise TypeError(f"{describe(self)}: {what} expects a float, got {type(value).__name__}")
        return float(value)

    def _exponent(self, value, what: str) -> float:
        """The concentration: a finite Java float (not clamped, as in Java3D)."""
        return finite_float(self._number(value, what), f"{describe(self)}: {what}")

    def set_spread_angle(self, angle: float) -> None:
        """Java3D ``setSpreadAngle`` (radians): clamped, < 0 -> 0 and > π/2 -> π, compared in float.

        ``math.pi / 2`` keeps a 90° cone (``get_spread_angle()`` is
        ``np.float32(math.pi / 2)``, Java's 1.5707964); NaN raises
        IllegalArgumentException.
        """
        self._check_cap(SpotLight.ALLOW_SPREAD_ANGLE_WRITE, "setSpreadAngle")
        what = f"{describe(self)}: setSpreadAngle"
        self._spread_angle = _spread(self._number(angle, "setSpreadAngle"), what)
        self._changed()

    def get_spread_angle(self) -> float:
        """Java3D ``getSpreadAngle``: the (clamped) half-angle of the cone, radians."""
        self._check_cap(SpotLight.ALLOW_SPREAD_ANGLE_READ, "getSpreadAngle")
        return self._spread_angle

    def set_concentration(self, concentration: float) -> None:
        """Java3D ``setConcentration``: the spot exponent (0 = even light in the cone; not clamped).

        NaN or infinity (as a Java float) raises IllegalArgumentException.
        """
        self._check_cap(SpotLight.ALLOW_CONCENTRATION_WRITE, "setConcentration")
        self._concentration = self._exponent(concentration, "setConcentration")
        self._changed()

    def get_concentration(self) -> float:
        """Java3D ``getConcentration``."""
        self._check_cap(SpotLight.ALLOW_CONCENTRATION_READ, "getConcentration")
        return self._concentration

    def set_direction(self, *direction) -> None:
        """Java3D ``setDirection``: the cone axis, ``(Vector3f)`` or ``(x, y, z)``."""
        self._check_cap(SpotLight.ALLOW_DIRECTION_WRITE, "setDirection")
        self._direction = vector_args(self, "setDirection", direction)
        self._changed()

    def get_direction(self, direction=None) -> Vector3f:
        """Java3D ``getDirection(Vector3f)``."""
        self._check_cap(SpotLight.ALLOW_DIRECTION_READ, "getDirection")
        return fill3(direction, self._direction, Vector3f)

    def clone_node(self, force_duplicate: bool = False) -> "SpotLight":
        """Java3D ``cloneNode``: a new SpotLight with this one's state."""
        return self._clone_as(SpotLight, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._direction = original._direction
        self._spread_angle = original._spread_angle
        self._concentration = original._concentration

    spread_angle = property(lambda self: self.get_spread_angle(), lambda self, v: self.set_spread_angle(v))
    concentration = property(lambda self: self.get_concentration(), lambda self, v: self.set_concentration(v))
    direction = property(lambda self: self.get_direction(), lambda self, v: self.set_direction(v))

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``SpotLightRetained`` state, for the renderer.

        :meth:`PointLight.render_data` plus ``direction`` (local), ``spread_angle`` and ``concentration``.
        """
        return {**super().render_data(), "direction": self._direction, "spread_angle": self._spread_angle,
                "concentration": self._concentration}
