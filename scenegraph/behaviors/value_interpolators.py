"""Interpolators of values other than transforms: colour, transparency, switch child.

Java3D ``ColorInterpolator`` (a Material colour), ``TransparencyInterpolator``
(a TransparencyAttributes' transparency) and ``SwitchValueInterpolator`` (a
Switch's child index).  They share :class:`~scenegraph.behaviors.interpolators.Interpolator`'s
frame loop; each writes its target only when the Alpha value changed.  The
target needs its WRITE capability when live (``Material.ALLOW_COMPONENT_WRITE``,
``TransparencyAttributes.ALLOW_VALUE_WRITE``, ``Switch.ALLOW_SWITCH_WRITE``);
without it the target's setter raises CapabilityNotSetException, which the
behavior scheduler reports.
"""

from __future__ import annotations

import math

from ..components.appearance.material import Material
from ..components.appearance.transparency_attributes import TransparencyAttributes
from ..core.scene_graph_object import describe
from ..math._java_scalars import f32, to_floats
from ..math.vecmath import Color3f
from ..nodes.switch import Switch
from .alpha import Alpha
from .interpolators import Interpolator, _blend, _float, _int, _of_type

__all__ = ["ColorInterpolator", "TransparencyInterpolator", "SwitchValueInterpolator"]

_NAN = float("nan")
#: Java's ``0.49999999999f``: the literal rounds to 0.5 in float32.
_HALF = f32(0.49999999999)


def _color(value, owner, what: str) -> tuple:
    try:
        return tuple(f32(v) for v in to_floats(value, 3, f"{describe(owner)}: {what}"))
    except ValueError as exc:
        raise TypeError(str(exc)) from exc


def _java_int(value: float) -> int:
    """Java's ``(int) f``: truncation toward zero, NaN → 0, saturating at the int range."""
    if value != value:
        return 0
    if math.isinf(value):
        return 2**31 - 1 if value > 0 else -(2**31)
    return max(-(2**31), min(2**31 - 1, math.trunc(value)))


class ColorInterpolator(Interpolator):
    """Java3D ``ColorInterpolator``: a Material colour from ``(1 − α)·start + α·end`` (float).

    ``ColorInterpolator(alpha, material)`` runs from black (0, 0, 0) to white
    (1, 1, 1); ``ColorInterpolator(alpha, material, start_color, end_color)``
    between the given colours.  The colour written is the one the Material's
    colour target names (AMBIENT, DIFFUSE, AMBIENT_AND_DIFFUSE (both),
    EMISSIVE, SPECULAR) -- read only when the Material has
    ``ALLOW_COMPONENT_READ`` set (it is by default), otherwise DIFFUSE, as in Java3D.  A change
    of colour target, like a change of Alpha value, triggers a write.
    """

    def __init__(self, alpha: Alpha | None = None, target: Material | None = None,
                 start_color=(0.0, 0.0, 0.0), end_color=(1.0, 1.0, 1.0)) -> None:
        super().__init__(alpha)
        self._target = _of_type(target, Material, self, "ColorInterpolator(target)")
        self._start_color = _color(start_color, self, "ColorInterpolator(startColor)")
        self._end_color = _color(end_color, self, "ColorInterpolator(endColor)")
        self._prev_color_target = -1

    def set_start_color(self, color) -> None:
        """The colour at α = 0 (the next frame writes again)."""
        self._start_color = _color(color, self, "setStartColor")
        self._prev_alpha_value = _NAN

    def get_start_color(self, color: Color3f | None = None) -> Color3f:
        """The colour at α = 0, copied into ``color`` when given."""
        return _fill(color, self._start_color)

    def set_end_color(self, color) -> None:
        """The colour at α = 1 (the next frame writes again)."""
        self._end_color = _color(color, self, "setEndColor")
        self._prev_alpha_value = _NAN

    def get_end_color(self, color: Color3f | None = None) -> Color3f:
        """The colour at α = 1, copied into ``color`` when given."""
        return _fill(color, self._end_color)

    def set_target(self, target: Material | None) -> None:
        """The Material this interpolator writes (the next frame writes again)."""
        self._target = _of_type(target, Material, self, "setTarget")
        self._prev_alpha_value = _NAN

    def get_target(self) -> Material | None:
        """The Material this interpolator writes."""
        return self._target

    target = property(lambda self: self.get_target(), lambda self, v: self.set_target(v),
                      doc="The Material this interpolator writes (Java3D ``getTarget()`` / ``setTarget()``).")

    def _color_target(self) -> int:
        target = self._need_target()
        if target.get_capability(Material.ALLOW_COMPONENT_READ):
            return target.get_color_target()
        return Material.DIFFUSE

    def _alpha_changed(self, value: float) -> bool:
        return value != self._prev_alpha_value or self._color_target() != self._prev_color_target

    def _update(self, value: float) -> None:
        target, color_target = self._need_target(), self._color_target()
        one_minus = f32(1.0 - value)
        color = Color3f(*(f32(f32(one_minus * s) + f32(value * e))
                          for s, e in zip(self._start_color, self._end_color)))
        if color_target in (Material.AMBIENT, Material.AMBIENT_AND_DIFFUSE):
            target.set_ambient_color(color)
        if color_target in (Material.DIFFUSE, Material.AMBIENT_AND_DIFFUSE):
            target.set_diffuse_color(color)
        elif color_target == Material.EMISSIVE:
            target.set_emissive_color(color)
        elif color_target == Material.SPECULAR:
            target.set_specular_color(color)
        self._prev_color_target = color_target

    def clone_node(self, force_duplicate: bool = False) -> "ColorInterpolator":
        """Java3D ``cloneNode``: a new ColorInterpolator with this one's attributes."""
        return self._clone_as(ColorInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._start_color, self._end_color = original._start_color, original._end_color
        self._target = original._target  # moved to its copy by update_node_references


def _fill(color, values) -> Color3f:
    if color is None:
        return Color3f(*values)
    color.set(*values)
    return color


class TransparencyInterpolator(Interpolator):
    """Java3D ``TransparencyInterpolator``: ``setTransparency((float)((1 − α)·min + α·max))``.

    Defaults: min 0.0 (opaque), max 1.0 (clear).
    """

    def __init__(self, alpha: Alpha | None = None, target: TransparencyAttributes | None = None,
                 minimum_transparency: float = 0.0, maximum_transparency: float = 1.0) -> None:
        super().__init__(alpha)
        self._target = _of_type(target, TransparencyAttributes, self, "TransparencyInterpolator(target)")
        self._minimum_transparency = _float(minimum_transparency, self, "minimumTransparency")
        self._maximum_transparency = _float(maximum_transparency, self, "maximumTransparency")

    def set_minimum_transparency(self, transparency: float) -> None:
        """The transparency at α = 0 (float)."""
        self._minimum_transparency = _float(transparency, self, "setMinimumTransparency")

    def get_minimum_transparency(self) -> float:
        """The transparency at α = 0 (float)."""
        return self._minimum_transparency

    def set_maximum_transparency(self, transparency: float) -> None:
        """The transparency at α = 1 (float)."""
        self._maximum_transparency = _float(transparency, self, "setMaximumTransparency")

    def get_maximum_transparency(self) -> float:
        """The transparency at α = 1 (float)."""
        return self._maximum_transparency

    def set_target(self, target: TransparencyAttributes | None) -> None:
        """The TransparencyAttributes this interpolator writes."""
        self._target = _of_type(target, TransparencyAttributes, self, "setTarget")

    def get_target(self) -> TransparencyAttributes | None:
        """The TransparencyAttributes this interpolator writes."""
        return self._target

    target = property(lambda self: self.get_target(), lambda self, v: self.set_target(v),
                      doc="The TransparencyAttributes written (Java3D ``getTarget()`` / ``setTarget()``).")

    def _update(self, value: float) -> None:
        target = self._need_target()
        target.set_transparency(f32(_blend(value, self._minimum_transparency, self._maximum_transparency)))

    def clone_node(self, force_duplicate: bool = False) -> "TransparencyInterpolator":
        """Java3D ``cloneNode``: a new TransparencyInterpolator with this one's attributes."""
        return self._clone_as(TransparencyInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._minimum_transparency = original._minimum_transparency
        self._maximum_transparency = original._maximum_transparency
        self._target = original._target  # moved to its copy by update_node_references


class SwitchValueInterpolator(Interpolator):
    """Java3D ``SwitchValueInterpolator``: picks a Switch child from α.

    ``SwitchValueInterpolator(alpha, switch)`` runs from child 0 to
    ``switch.numChildren() − 1`` as counted **at construction** (children added
    later are not reached); ``SwitchValueInterpolator(alpha, switch, first,
    last)`` between the given indices, downwards when ``last < first``.  With
    ``n = |last − first| + 1`` the child is ``first ± (int)(α·(n − 1) + 0.5f)``
    (float arithmetic).

    Differences from Java3D
        Without a target and indices the indices start at 0 (Java3D's
        constructor would throw a NullPointerException).
    """

    def __init__(self, alpha: Alpha | None = None, target: Switch | None = None,
                 first_child_index: int | None = None, last_child_index: int | None = None) -> None:
        super().__init__(alpha)
        self._target = _of_type(target, Switch, self, "SwitchValueInterpolator(target)")
        if (first_child_index is None) != (last_child_index is None):
            raise TypeError(f"{describe(self)}: give both firstChildIndex and lastChildIndex, or neither")
        if first_child_index is None:
            self._first = 0
            self._child_count = target.num_children() if target is not None else 0
            self._last = self._child_count - 1 if target is not None else 0
        else:
            self._first = _int(first_child_index, self, "firstChildIndex")
            self._last = _int(last_child_index, self, "lastChildIndex")
            self._compute_child_count()

    def _compute_child_count(self) -> None:
        self._child_count = abs(self._last - self._first) + 1

    def set_first_child_index(self, first_index: int) -> None:
        """The child at α = 0."""
        self._first = _int(first_index, self, "setFirstChildIndex")
        self._compute_child_count()

    def get_first_child_index(self) -> int:
        """The child at α = 0."""
        return self._first

    def set_last_child_index(self, last_index: int) -> None:
        """The child at α = 1."""
        self._last = _int(last_index, self, "setLastChildIndex")
        self._compute_child_count()

    def get_last_child_index(self) -> int:
        """The child at α = 1."""
        return self._last

    def set_target(self, target: Switch | None) -> None:
        """The Switch this interpolator writes (the indices are kept)."""
        self._target = _of_type(target, Switch, self, "setTarget")

    def get_target(self) -> Switch | None:
        """The Switch this interpolator writes."""
        return self._target

    target = property(lambda self: self.get_target(), lambda self, v: self.set_target(v),
                      doc="The Switch this interpolator writes (Java3D ``getTarget()`` / ``setTarget()``).")

    def _child_index(self, alpha_value: float) -> int:
        """The child index Java3D's ``processStimulus`` selects for ``alpha_value``."""
        value = _float(alpha_value, self, "child index (alphaValue)")
        step = _java_int(f32(f32(value * float(self._child_count - 1)) + _HALF))
        return self._first + step if self._last > self._first else self._first - step

    def _update(self, value: float) -> None:
        self._need_target().set_which_child(self._child_index(value))

    def clone_node(self, force_duplicate: bool = False) -> "SwitchValueInterpolator":
        """Java3D ``cloneNode``: a new SwitchValueInterpolator with this one's attributes."""
        return self._clone_as(SwitchValueInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._first, self._last = original._first, original._last
        self._compute_child_count()
        self._target = original._target  # moved to its copy by update_node_references
