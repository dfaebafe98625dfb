"""Fog: Java3D ``Fog``, ``LinearFog`` and ``ExponentialFog``.

Fog blends a shape's colour towards the fog colour with the fragment's eye
distance ``z``, measured along the view axis (planar eye-space depth, as the
OpenGL fixed-function pipeline Java3D drives does):

* LinearFog: ``f = (back - z) / (back - front)``,
* ExponentialFog: ``f = exp(-density · z)``,

clamped to [0, 1]; the colour drawn is ``f · C + (1 - f) · fog colour``.
Distances (and the density's unit) are in the fog node's local coordinates,
so a scaled fog scales its distances (Java3D "issue 144").

A fog acts on a shape when its influencing region (bounds, or a BoundingLeaf's
region, which overrides them) intersects the shape's world bounds and - with
a non-empty scope list - the shape is below a scope Group; when several do,
the one whose region is closest (``Bounds.closestIntersection``) wins.  **A fog
with no influencing region has no effect** (Java3D's default).  Fog has no
enable flag (Java3D).

Differences from Java3D: a NaN or infinite colour component, distance or
density raises IllegalArgumentException (a colour or density is checked as
the Java float it is stored as, so ``1e39`` is infinite); Java3D stores them
and fogs with NaN.
"""

from __future__ import annotations

import numbers

import numpy as np

from .._numbers import is_number
from .._naming import python_only
from .._validate import finite_double, finite_float
from .light import ScopedLeaf, vector_args
from ..core.scene_graph_object import describe

__all__ = ["Fog", "LinearFog", "ExponentialFog"]


def _number(owner, what: str, value) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{describe(owner)}: {what} expects a float, got {type(value).__name__}")
    return float(value)


def _distance(owner, what: str, value) -> float:
    """A fog distance: a finite Java double."""
    return finite_double(_number(owner, what, value), f"{describe(owner)}: {what}")


def _density(owner, what: str, value) -> float:
    """The exponential density: a finite Java float."""
    return finite_float(_number(owner, what, value), f"{describe(owner)}: {what}")


class Fog(ScopedLeaf):
    """Java3D ``Fog`` (abstract): colour, influencing region and scope.

    Defaults: black, no influencing bounds (no effect), no bounding leaf,
    universe scope.  Constructors ``()``, ``(color)`` and ``(r, g, b)``.
    """

    ALLOW_INFLUENCING_BOUNDS_READ = 12
    ALLOW_INFLUENCING_BOUNDS_WRITE = 13
    ALLOW_COLOR_READ = 14
    ALLOW_COLOR_WRITE = 15
    ALLOW_SCOPE_READ = 18
    ALLOW_SCOPE_WRITE = 19
    _READ_CAPS = (12, 14, 18)

    def __init__(self, *color) -> None:
        if type(self) is Fog:
            raise TypeError("Fog is abstract: use LinearFog or ExponentialFog")
        super().__init__()
        self._color = (0.0, 0.0, 0.0)
        self._region = None
        self._bounding_leaf = None
        if color:
            self._color = vector_args(self, f"{type(self).__name__}(color)", color)



def _split_color(args) -> tuple[tuple, tuple]:
    """Java's ``(Color3f, ...)`` / ``(r, g, b, ...)`` overloads: (colour args, the rest)."""
    if not args:
        return (), ()
    first = args[0]
    if is_number(first):
        return args[:3], args[3:]
    return args[:1], args[1:]


class LinearFog(Fog):
    """Java3D ``LinearFog``: fog growing linearly from ``front`` to ``back`` distance.

    ``LinearFog()``, ``(color)``, ``(color, front, back)``, ``(r, g, b)``,
    ``(r, g, b, front, back)``.  Defaults: front 0.1, back 1.0.  Distances are
    in the fog's local coordinates; ``setFrontDistance`` / ``setBackDistance``
    need ``ALLOW_DISTANCE_WRITE``.
    """

    ALLOW_DISTANCE_READ = 16
    ALLOW_DISTANCE_WRITE = 17
    _READ_CAPS = (16,)

    def __init__(self, *args) -> None:
        color, rest = _split_color(args)
        super().__init__(*color)
        self._front_distance = 0.1
        self._back_distance = 1.0
        if len(rest) == 2:
            self._front_distance = _distance(self, "LinearFog(frontDistance)", rest[0])
            self._back_distance = _distance(self, "LinearFog(backDistance)", rest[1])
        elif rest:
            raise TypeError("LinearFog() takes (), (color[, front, back]) or (r, g, b[, front, back])")

    def set_front_distance(self, distance: float) -> None:
        """Java3D ``setFrontDistance``: where the fog starts (f = 1), local units."""
        self._check_cap(LinearFog.ALLOW_DISTANCE_WRITE, "setFrontDistance")
        self._front_distance = _distance(self, "setFrontDistance", distance)
        self._changed()

    def get_front_distance(self) -> float:
        """Java3D ``getFrontDistance``."""
        self._check_cap(LinearFog.ALLOW_DISTANCE_READ, "getFrontDistance")
        return self._front_distance

    def set_back_distance(self, distance: float) -> None:
        """Java3D ``setBackDistance``: where the fog is complete (f = 0), local units."""
        self._check_cap(LinearFog.ALLOW_DISTANCE_WRITE, "setBackDistance")
        self._back_distance = _distance(self, "setBackDistance", distance)
        self._changed()

    def get_back_distance(self) -> float:
        """Java3D ``getBackDistance``."""
        self._check_cap(LinearFog.ALLOW_DISTANCE_READ, "getBackDistance")
        return self._back_distance

    def clone_node(self, force_duplicate: bool = False) -> "LinearFog":
        """Java3D ``cloneNode``: a new LinearFog with this one's state."""
        return self._clone_as(LinearFog, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._front_distance = original._front_distance
        self._back_distance = original._back_distance

    front_distance = property(
        lambda self: self.get_front_distance(), lambda self, v: self.set_front_distance(v)
    )
    back_distance = property(lambda self: self.get_back_distance(), lambda self, v: self.set_back_distance(v))

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``LinearFogRetained`` state, for the renderer.

        :meth:`ScopedLeaf.render_data` plus ``front_distance`` and ``back_distance`` (local units).
        """
        return {**super().render_data(), "front_distance": self._front_distance,
                "back_distance": self._back_distance}


class ExponentialFog(Fog):
    """Java3D ``ExponentialFog``: ``f = exp(-density · z)``.

    ``ExponentialFog()``, ``(color)``, ``(color, density)``, ``(r, g, b)``,
    ``(r, g, b, density)``.  Default density 1.0 (per local unit of the fog
    node).  ``setDensity`` needs ``ALLOW_DENSITY_WRITE``.
    """

    ALLOW_DENSITY_READ = 16
    ALLOW_DENSITY_WRITE = 17
    _READ_CAPS = (16,)

    def __init__(self, *args) -> None:
        color, rest = _split_color(args)
        super().__init__(*color)
        self._density = 1.0
        if len(rest) == 1:
            self._density = _density(self, "ExponentialFog(density)", rest[0])
        elif rest:
            raise TypeError("ExponentialFog() takes (), (color[, density]) or (r, g, b[, density])")

    def set_density(self, density: float) -> None:
        """Java3D ``setDensity``."""
        self._check_cap(ExponentialFog.ALLOW_DENSITY_WRITE, "setDensity")
        self._density = _density(self, "setDensity", density)
        self._changed()

    def get_density(self) -> float:
        """Java3D ``getDensity``."""
        self._check_cap(ExponentialFog.ALLOW_DENSITY_READ, "getDensity")
        return self._density

    def clone_node(self, force_duplicate: bool = False) -> "ExponentialFog":
        """Java3D ``cloneNode``: a new ExponentialFog with this one's state."""
        return self._clone_as(ExponentialFog, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._density = original._density

    density = property(lambda self: self.get_density(), lambda self, v: self.set_density(v))

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``ExponentialFogRetained`` state, for the renderer.

        :meth:`ScopedLeaf.render_data` plus ``density`` (per local unit).
        """
        return {**super().render_data(), "density": self._density}
