"""Java3D's interpolators: behaviors that map an Alpha value onto a target.

Java3D ``Interpolator`` and its subclasses ``TransformInterpolator``
(``RotationInterpolator``, ``PositionInterpolator``, ``ScaleInterpolator``);
``ColorInterpolator``, ``TransparencyInterpolator`` and
``SwitchValueInterpolator`` are in :mod:`scenegraph.behaviors.value_interpolators`,
the path interpolators in :mod:`scenegraph.behaviors.path_interpolators`.

Each frame (``WakeupOnElapsedFrames(0)``) an interpolator reads
``alpha.value()`` from the universe clock and, only when the value changed,
writes a complete new value to its target (a TransformGroup's transform is
overwritten, not composed).  Once the Alpha is finished or paused it re-arms
with a passive ``WakeupOnElapsedFrames(0, true)``.  The arithmetic is Java3D's,
step for step, in float32 where Java uses ``float``.

Differences from Java3D
    A missing target (``None``) raises IllegalStateException naming the
    interpolator where Java3D throws a NullPointerException; both are caught
    and reported by the behavior scheduler.  Getters that fill an argument
    (``getStartColor(color)``) also return the value.
"""

from __future__ import annotations

import math

from ..core.scene_graph_object import describe
from ..exceptions import IllegalStateException
from ..math._java_scalars import as_float, f32
from ..math.transform3d import Transform3D
from ..nodes.transform_group import TransformGroup
from ._sandwich import rot_y_values, sandwich, sandwich_values
from .alpha import Alpha
from .behavior import Behavior, _bump
from .wakeup import WakeupOnElapsedFrames

__all__ = [
    "Interpolator", "TransformInterpolator", "RotationInterpolator", "PositionInterpolator", "ScaleInterpolator",
]

_NAN = float("nan")
#: Java3D's abstract interpolator classes: only their subclasses are made.
_ABSTRACT = frozenset({"Interpolator", "TransformInterpolator", "PathInterpolator"})


def _float(value, owner, what: str) -> float:
    """A Java ``float`` argument: a number rounded to float32 (TypeError naming the owner otherwise)."""
    if type(value) is float:  # the per-frame path: no error text to build
        return f32(value)
    return f32(as_float(value, f"{describe(owner)}: {what}"))


def _int(value, owner, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{describe(owner)}: {what} must be an int, got {type(value).__name__} {value!r}")
    return value


def _of_type(value, cls, owner, what: str):
    """``value`` if it is a ``cls`` or None; TypeError naming the owner otherwise."""
    if value is not None and not isinstance(value, cls):
        raise TypeError(f"{describe(owner)}: {what} takes a {cls.__name__} (or None), got {type(value).__name__}")
    return value


def _transform(value, owner, what: str) -> Transform3D:
    if isinstance(value, Transform3D):
        return value
    try:
        return Transform3D(value)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{describe(owner)}: {what} takes a Transform3D (or a 4x4 matrix), got {value!r}") from exc


class Interpolator(Behavior):
    """Java3D ``Interpolator``: a Behavior driven by an :class:`~scenegraph.behaviors.alpha.Alpha`.

    ``initialize()`` arms ``default_wakeup_criterion`` (Java3D's protected
    ``defaultWakeupCriterion``, a ``WakeupOnElapsedFrames(0)``); it does not
    reset the Alpha's start time (Java3D's reset line is commented out).  With
    no Alpha (``None``) the interpolator does nothing.  When it goes live the
    scheduler hands it the universe clock, which it passes on to its Alpha so
    that ``alpha.value()`` reads that clock.
    """

    def __init__(self, alpha: Alpha | None = None) -> None:
        if type(self).__name__ in _ABSTRACT and type(self).__module__.startswith("scenegraph."):
            raise TypeError(f"{type(self).__name__} is abstract (as in Java3D): use or write a subclass")
        super().__init__()
        self._alpha = _of_type(alpha, Alpha, self, "Interpolator(alpha)")
        self._clock = None
        self.default_wakeup_criterion = WakeupOnElapsedFrames(0)
        self._passive_wakeup_criterion = WakeupOnElapsedFrames(0, True)
        self._prev_alpha_value = _NAN

    def get_alpha(self) -> Alpha | None:
        """This interpolator's Alpha (None: it does nothing)."""
        return self._alpha

    def set_alpha(self, alpha: Alpha | None) -> None:
        """Use ``alpha`` from the next frame on (it reads the universe clock once this node is live)."""
        self._alpha = _of_type(alpha, Alpha, self, "setAlpha")
        if alpha is not None and self._clock is not None:
            alpha._set_clock(self._clock)
        _bump()

    alpha = property(lambda self: self.get_alpha(), lambda self, v: self.set_alpha(v),
                     doc="This interpolator's Alpha (Java3D ``getAlpha()`` / ``setAlpha()``).")

    def _attach_clock(self, clock) -> None:
        """Called by the behavior scheduler when this node goes live: the Alpha reads ``clock``."""
        self._clock = clock
        if self._alpha is not None:
            self._alpha._set_clock(clock)

    def initialize(self) -> None:
        """Java3D ``Interpolator.initialize``: ``wakeupOn(defaultWakeupCriterion)``."""
        self.wakeup_on(self.default_wakeup_criterion)

    def process_stimulus(self, criteria) -> None:
        """Java3D ``processStimulus``: update the target if the Alpha value changed, then re-arm."""
        criterion = self._passive_wakeup_criterion
        alpha = self._alpha
        if alpha is not None:
            value = f32(alpha.value())
            if self._alpha_changed(value):
                self._update(value)
                self._prev_alpha_value = value
            if not alpha.finished() and not alpha.is_paused():
                criterion = self.default_wakeup_criterion
        self.wakeup_on(criterion)

    def _alpha_changed(self, value: float) -> bool:
        return value != self._prev_alpha_value

    def _update(self, value: float) -> None:
        """Write the target for Alpha ``value`` (each subclass)."""
        raise NotImplementedError(f"{type(self).__name__} must implement _update")

    def _need_target(self):
        if self._target is None:
            raise IllegalStateException(f"{describe(self)}: processStimulus: no target (call setTarget first)")
        return self._target

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        a = original._alpha
        self._alpha = a.clone_node_component(True) if a is not None else None  # Java3D a.cloneAlpha()

    def update_node_references(self, reference_table) -> None:
        """Java3D ``updateNodeReferences``: the target becomes its copy made by the cloneTree.

        As in Java3D, a target the cloneTree did not copy (a TransformGroup outside the cloned subgraph,
        a Material that was shared rather than duplicated) raises DanglingReferenceException unless
        the cloneTree allows dangling references.
        """
        super().update_node_references(reference_table)
        target = getattr(self, "_target", None)
        if target is not None:
            self._target = reference_table.get_new_object_reference(target)


class TransformInterpolator(Interpolator):
    """Java3D ``TransformInterpolator``: writes ``axis · M(α) · axis⁻¹`` into a TransformGroup.

    ``M(α)`` is the subclass's local transform (:meth:`compute_transform`);
    the transform axis (identity by default) orients and places it, so a
    rotation turns about ``axis·(0, 1, 0)`` and a translation runs along
    ``axis·(1, 0, 0)``.  A live target needs ``ALLOW_TRANSFORM_WRITE``: without
    it the target's ``setTransform`` raises CapabilityNotSetException, which
    the scheduler reports.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None) -> None:
        super().__init__(alpha)
        self._target = _of_type(target, TransformGroup, self, f"{type(self).__name__}(target)")
        self._axis = Transform3D()
        self._axis_inverse = Transform3D()
        self._current_transform = Transform3D()
        if axis_of_transform is not None:
            self.set_transform_axis(axis_of_transform)

    def set_target(self, target: TransformGroup | None) -> None:
        """The TransformGroup this interpolator writes."""
        self._target = _of_type(target, TransformGroup, self, "setTarget")
        _bump()

    def get_target(self) -> TransformGroup | None:
        """The TransformGroup this interpolator writes."""
        return self._target

    target = property(lambda self: self.get_target(), lambda self, v: self.set_target(v),
                      doc="The TransformGroup this interpolator writes (Java3D ``getTarget()`` / ``setTarget()``).")

    def set_transform_axis(self, axis_of_transform: Transform3D) -> None:
        """Copy ``axis_of_transform`` and its inverse (SingularMatrixException if it has none)."""
        axis = _transform(axis_of_transform, self, "setTransformAxis")
        inverse = Transform3D()
        inverse.invert(axis)
        self._axis.set(axis)
        self._axis_inverse.set(inverse)
        _bump()

    def get_transform_axis(self) -> Transform3D:
        """A copy of the transform axis."""
        return Transform3D(self._axis)

    transform_axis = property(lambda self: self.get_transform_axis(), lambda self, v: self.set_transform_axis(v),
                              doc="The transform axis (Java3D ``getTransformAxis()`` / ``setTransformAxis()``).")

    def compute_transform(self, alpha_value: float, transform: Transform3D | None = None) -> Transform3D:
        """Java3D ``computeTransform(float, Transform3D)``: fill ``transform`` (or a new one) for ``alpha_value``."""
        if transform is None:
            out = Transform3D()
        elif type(transform) is Transform3D:
            out = transform
        else:
            out = _transform(transform, self, "computeTransform")
        value = _float(alpha_value, self, "computeTransform(alphaValue)")
        values = self._local_values(value)
        if values is not None and sandwich_values(out, self._axis, *values, self._axis_inverse):
            return out
        local = self._local_transform(value)
        if not sandwich(out, self._axis, local, self._axis_inverse):
            out.mul(self._axis, local)
            out.mul(out, self._axis_inverse)
        return out

    def _local_values(self, value: float):
        """``M(value)`` as (16 floats, type, dirty bits) without a Transform3D, or None (the default)."""
        return None

    def _local_transform(self, value: float) -> Transform3D:
        """``M(value)`` (each subclass)."""
        raise NotImplementedError(f"{type(self).__name__} must implement _local_transform")

    def _update(self, value: float) -> None:
        target = self._need_target()
        self.compute_transform(value, self._current_transform)
        target.set_transform(self._current_transform)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self.set_transform_axis(original._axis)
        self._target = original._target  # moved to its copy by update_node_references


def _blend(alpha: float, low: float, high: float) -> float:
    """Java's ``(1.0 - alphaValue) * low + alphaValue * high`` with float operands, in double."""
    return (1.0 - alpha) * low + alpha * high


class RotationInterpolator(TransformInterpolator):
    """Java3D ``RotationInterpolator``: ``M(α) = rotY((1 − α)·min + α·max)``.

    ``RotationInterpolator(alpha, target)`` turns from 0 to 2π (float
    6.2831855); ``RotationInterpolator(alpha, target, axis, min, max)`` turns
    about ``axis·(0, 1, 0)`` between the given angles (radians, float).
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, minimum_angle: float = 0.0,
                 maximum_angle: float = f32(2.0 * math.pi)) -> None:
        super().__init__(alpha, target, axis_of_transform)
        self._rotation = Transform3D()  # M(α), rewritten whole by rot_y each frame
        self._minimum_angle = _float(minimum_angle, self, "minimumAngle")
        self._maximum_angle = _float(maximum_angle, self, "maximumAngle")

    def set_minimum_angle(self, angle: float) -> None:
        """The angle at α = 0 (radians, float)."""
        self._minimum_angle = _float(angle, self, "setMinimumAngle")
        _bump()

    def get_minimum_angle(self) -> float:
        """The angle at α = 0 (radians, float)."""
        return self._minimum_angle

    def set_maximum_angle(self, angle: float) -> None:
        """The angle at α = 1 (radians, float)."""
        self._maximum_angle = _float(angle, self, "setMaximumAngle")
        _bump()

    def get_maximum_angle(self) -> float:
        """The angle at α = 1 (radians, float)."""
        return self._maximum_angle

    def set_axis_of_rotation(self, axis_of_rotation: Transform3D) -> None:
        """Java3D ``setAxisOfRotation``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_rotation)

    def get_axis_of_rotation(self) -> Transform3D:
        """Java3D ``getAxisOfRotation``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_values(self, value: float):
        if type(self)._local_transform is not RotationInterpolator._local_transform:
            return None  # a subclass with its own M(α)
        return rot_y_values(_blend(value, self._minimum_angle, self._maximum_angle))

    def _local_transform(self, value: float) -> Transform3D:
        rotation = self._rotation
        rotation.rot_y(_blend(value, self._minimum_angle, self._maximum_angle))
        return rotation

    def clone_node(self, force_duplicate: bool = False) -> "RotationInterpolator":
        """Java3D ``cloneNode``: a new RotationInterpolator with this one's attributes."""
        return self._clone_as(RotationInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._minimum_angle, self._maximum_angle = original._minimum_angle, original._maximum_angle


class PositionInterpolator(TransformInterpolator):
    """Java3D ``PositionInterpolator``: ``M(α)`` translates by ``(1 − α)·start + α·end`` along X.

    Defaults: start 0, end 1; the axis turns the X direction.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, start_position: float = 0.0,
                 end_position: float = 1.0) -> None:
        super().__init__(alpha, target, axis_of_transform)
        self._start_position = _float(start_position, self, "startPosition")
        self._end_position = _float(end_position, self, "endPosition")

    def set_start_position(self, position: float) -> None:
        """The position at α = 0 (float)."""
        self._start_position = _float(position, self, "setStartPosition")

    def get_start_position(self) -> float:
        """The position at α = 0 (float)."""
        return self._start_position

    def set_end_position(self, position: float) -> None:
        """The position at α = 1 (float)."""
        self._end_position = _float(position, self, "setEndPosition")

    def get_end_position(self) -> float:
        """The position at α = 1 (float)."""
        return self._end_position

    def set_axis_of_translation(self, axis_of_translation: Transform3D) -> None:
        """Java3D ``setAxisOfTranslation``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_translation)

    def get_axis_of_translation(self) -> Transform3D:
        """Java3D ``getAxisOfTranslation``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        translation = Transform3D()
        translation.set_translation((_blend(value, self._start_position, self._end_position), 0.0, 0.0))
        return translation

    def clone_node(self, force_duplicate: bool = False) -> "PositionInterpolator":
        """Java3D ``cloneNode``: a new PositionInterpolator with this one's attributes."""
        return self._clone_as(PositionInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._start_position, self._end_position = original._start_position, original._end_position


class ScaleInterpolator(TransformInterpolator):
    """Java3D ``ScaleInterpolator``: ``M(α)`` scales uniformly by ``(1 − α)·min + α·max``.

    Defaults: min 0.1, max 1.0 (floats); a translation in the axis moves the
    point the scaling is about.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, minimum_scale: float = 0.1,
                 maximum_scale: float = 1.0) -> None:
        super().__init__(alpha, target, axis_of_transform)
        self._minimum_scale = _float(minimum_scale, self, "minimumScale")
        self._maximum_scale = _float(maximum_scale, self, "maximumScale")

    def set_minimum_scale(self, scale: float) -> None:
        """The scale at α = 0 (float)."""
        self._minimum_scale = _float(scale, self, "setMinimumScale")

    def get_minimum_scale(self) -> float:
        """The scale at α = 0 (float)."""
        return self._minimum_scale

    def set_maximum_scale(self, scale: float) -> None:
        """The scale at α = 1 (float)."""
        self._maximum_scale = _float(scale, self, "setMaximumScale")

    def get_maximum_scale(self) -> float:
        """The scale at α = 1 (float)."""
        return self._maximum_scale

    def set_axis_of_scale(self, axis_of_scale: Transform3D) -> None:
        """Java3D ``setAxisOfScale``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_scale)

    def get_axis_of_scale(self) -> Transform3D:
        """Java3D ``getAxisOfScale``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        scale = Transform3D()
        scale.set(_blend(value, self._minimum_scale, self._maximum_scale))
        return scale

    def clone_node(self, force_duplicate: bool = False) -> "ScaleInterpolator":
        """Java3D ``cloneNode``: a new ScaleInterpolator with this one's attributes."""
        return self._clone_as(ScaleInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._minimum_scale, self._maximum_scale = original._minimum_scale, original._maximum_scale
