"""Java3D's path interpolators: transforms piecewise-linear between knots.

Java3D ``PathInterpolator`` and its subclasses ``PositionPathInterpolator``
and ``RotationPathInterpolator`` (``RotPosPathInterpolator`` and
``RotPosScalePathInterpolator`` are in
:mod:`scenegraph.behaviors.rot_pos_path_interpolators`).  The knots are α values from 0 to 1,
non-decreasing; ``computePathInterpolation(α)`` finds the segment
(``currentKnotIndex``) and the fraction along it
(``currentInterpolationValue``); the subclass blends the values of the two
knots: positions and scales linearly, quaternions component-wise then
normalized (not slerp: the second quaternion is negated when the 4D dot
product is negative).  All of it in float32, step for step as Java3D.  The
local matrix ``M`` is ``R(q) · S(scale)`` with the position as translation,
and the TransformGroup gets ``axis · M · axis⁻¹``.

Differences from Java3D
    Knots, quaternions, positions and scales may be any sequences of numbers
    (quaternions are copied as given, not normalized, as Java3D's ``set``
    does).  A rejected knot array leaves the previous knots in place (Java3D
    leaves a partly copied array).  Getters that fill an array also return
    the values; an index out of range raises IndexError (Java's
    ArrayIndexOutOfBoundsException).
"""

from __future__ import annotations

import numpy as np

from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException, IllegalStateException
from ..math._java_scalars import f32, to_floats
from ..math.transform3d import Transform3D
from ..math.vecmath import Matrix4d, Point3f, Quat4f, Vector3f
from ..nodes.transform_group import TransformGroup
from .alpha import Alpha
from .interpolators import TransformInterpolator, _float, _int

__all__ = ["PathInterpolator", "PositionPathInterpolator", "RotationPathInterpolator"]


def _fdiv(a: float, b: float) -> float:
    """Java float division (x/0 is ±Infinity, 0/0 is NaN)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(np.float32(a) / np.float32(b))


def _lerp(a: float, b: float, t: float) -> float:
    """Java's float ``a + (b - a) * t``."""
    return f32(a + f32(f32(b - a) * t))


def _rows(values, n: int, owner, what: str) -> list[tuple]:
    """A list of float32 tuples of ``n`` values (a Point3f/Quat4f array)."""
    if values is None or isinstance(values, (str, bytes)):
        raise TypeError(f"{describe(owner)}: {what} must be a sequence, got {values!r}")
    return [tuple(f32(v) for v in to_floats(row, n, f"{describe(owner)}: {what}[{i}]"))
            for i, row in enumerate(values)]


def _scalars(values, owner, what: str) -> list[float]:
    if values is None or isinstance(values, (str, bytes)):
        raise TypeError(f"{describe(owner)}: {what} must be a sequence of numbers, got {values!r}")
    return [_float(v, owner, f"{what}[{i}]") for i, v in enumerate(values)]


def _index(index, length: int, owner, what: str) -> int:
    index = _int(index, owner, f"{what} index")
    if not 0 <= index < length:
        raise IndexError(f"{describe(owner)}: {what} index {index} out of range ({length} knots)")
    return index


def _fill_rows(out, rows, cls, owner, what: str) -> list:
    """Java's ``getPositions(Point3f[])``: fill ``out`` when given; return the values as ``cls``."""
    if out is None:
        return [cls(*row) for row in rows]
    if len(out) < len(rows):
        raise IndexError(f"{describe(owner)}: {what}: the array holds {len(out)}, there are {len(rows)} knots")
    for i, row in enumerate(rows):
        out[i].set(*row)
    return out


def _check_lengths(owner, knots, named: dict) -> None:
    """IllegalArgumentException (Java3D's message) when an array is not as long as ``knots``."""
    for message, values in named.items():
        if len(values) != len(knots):
            raise IllegalArgumentException(f"{message} ({describe(owner)}: {len(knots)} knots, {len(values)} given)")


class PathInterpolator(TransformInterpolator):
    """Java3D ``PathInterpolator``: the knots and the segment search of the path interpolators.

    ``current_knot_index`` and ``current_interpolation_value`` (Java3D's
    protected ``currentKnotIndex`` / ``currentInterpolationValue``) hold the
    result of the last :meth:`compute_path_interpolation`.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, knots=(0.0, 1.0)) -> None:
        super().__init__(alpha, target, axis_of_transform)
        self._knots: list[float] = []
        self.current_interpolation_value = 0.0
        self.current_knot_index = 0
        self.set_knots(knots)

    def get_array_lengths(self) -> int:
        """The number of knots (and of values per knot)."""
        return len(self._knots)

    def set_knot(self, index: int, knot: float) -> None:
        """Replace one knot (not validated, as in Java3D)."""
        self._knots[_index(index, len(self._knots), self, "setKnot")] = _float(knot, self, "setKnot(knot)")

    def get_knot(self, index: int) -> float:
        """One knot."""
        return self._knots[_index(index, len(self._knots), self, "getKnot")]

    def set_knots(self, knots) -> None:
        """Java3D ``setKnots``: copy the knots after checking them (IllegalArgumentException).

        The first must be 0 and the last 1 (within 0.0001), and each not less than the one before.
        """
        values = _scalars(knots, self, "knots")
        if not values:
            raise IllegalArgumentException(f"PathInterpolator: first knot is not 0.0 ({describe(self)}: no knots)")
        if values[0] < -0.0001 or values[0] > 0.0001:
            raise IllegalArgumentException(
                f"PathInterpolator: first knot is not 0.0 ({describe(self)}: knots[0] = {values[0]})")
        last = f32(values[-1] - 1.0)
        if last < -0.0001 or last > 0.0001:
            raise IllegalArgumentException(
                f"PathInterpolator: last knot is not 1.0 ({describe(self)}: knots[{len(values) - 1}] = {values[-1]})")
        for i in range(1, len(values)):
            if values[i] < values[i - 1]:
                raise IllegalArgumentException(
                    f"PathInterpolator: invalid knot value ({describe(self)}: knots[{i}] = {values[i]} is less "
                    f"than knots[{i - 1}] = {values[i - 1]}; knots must not decrease)")
        self._knots = values

    def get_knots(self, knots: list | None = None) -> list[float]:
        """The knots, copied into ``knots`` (a list) when given."""
        if knots is None:
            return list(self._knots)
        if len(knots) < len(self._knots):
            raise IndexError(f"{describe(self)}: getKnots: the array holds {len(knots)}, "
                             f"there are {len(self._knots)} knots")
        knots[:len(self._knots)] = self._knots
        return knots

    def compute_path_interpolation(self, alpha_value: float | None = None) -> None:
        """Java3D ``computePathInterpolation``: the segment and fraction for ``alpha_value``.

        Without an argument it reads ``alpha.value()``.  The first knot ``i`` with
        ``α ≤ knots[0]`` (i = 0: index 0, fraction 0) or ``knots[i−1] ≤ α ≤ knots[i]`` gives index
        ``i − 1`` and fraction ``(α − knots[i−1]) / (knots[i] − knots[i−1])``; so α exactly on an
        inner knot ``j`` gives segment ``j − 1`` with fraction 1.  An α beyond every knot leaves
        both values as they were.
        """
        if alpha_value is None:
            if self._alpha is None:
                raise IllegalStateException(f"{describe(self)}: computePathInterpolation() needs an Alpha (setAlpha)")
            value = f32(self._alpha.value())
        else:
            value = _float(alpha_value, self, "computePathInterpolation(alphaValue)")
        knots = self._knots
        for i, knot in enumerate(knots):
            if (i == 0 and value <= knot) or (i > 0 and knots[i - 1] <= value <= knot):
                if i == 0:
                    self.current_interpolation_value, self.current_knot_index = 0.0, 0
                else:
                    self.current_interpolation_value = _fdiv(f32(value - knots[i - 1]), f32(knot - knots[i - 1]))
                    self.current_knot_index = i - 1
                break

    def _at_first_knot(self) -> bool:
        return self.current_knot_index == 0 and self.current_interpolation_value == 0.0

    def _blend_rows(self, rows: list[tuple]) -> tuple:
        """The values of ``rows`` (one per knot) at the current segment and fraction."""
        if self._at_first_knot():
            return rows[0]
        i, t = self.current_knot_index, self.current_interpolation_value
        return tuple(_lerp(a, b, t) for a, b in zip(rows[i], rows[i + 1]))

    def _blend_quat(self, quats: list[tuple]) -> Quat4f:
        """Java3D's quaternion blend: lerp (negating the second when the dot is < 0), then normalize."""
        if self._at_first_knot():
            q = quats[0]
        else:
            i, t = self.current_knot_index, self.current_interpolation_value
            a, b = quats[i], quats[i + 1]
            dot = f32(f32(f32(f32(a[0] * b[0]) + f32(a[1] * b[1])) + f32(a[2] * b[2])) + f32(a[3] * b[3]))
            if dot < 0:
                b = tuple(-v for v in b)
            q = tuple(_lerp(x, y, t) for x, y in zip(a, b))
        out = Quat4f()
        out.set(*q)
        out.normalize()
        return out

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._knots = list(original._knots)


def _rot_pos_scale(quat: Quat4f, pos: tuple, scale: float | None) -> Transform3D:
    """Java3D's ``tMat.set(tQuat); tMat.mul(sMat); tMat.m03.. = pos; rotation.set(tMat)``."""
    mat = Matrix4d()
    mat.set(quat)
    if scale is not None:
        s = Matrix4d()
        s.set(float(scale))
        mat.mul(s)
    mat.m03, mat.m13, mat.m23 = pos
    out = Transform3D()
    out.set(mat)
    return out


class PositionPathInterpolator(PathInterpolator):
    """Java3D ``PositionPathInterpolator``: a translation blended linearly between knot positions.

    ``PositionPathInterpolator(alpha, target, axis, knots, positions)``; one Point3f per knot.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, knots=(0.0, 1.0),
                 positions=((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))) -> None:
        super().__init__(alpha, target, axis_of_transform, knots)
        self._set_path_arrays(self._knots, positions)

    _LENGTH_MESSAGE = "PositionPathInterpolator: length of knots and positions must be equal"

    def _set_path_arrays(self, knots, positions) -> None:
        knots = _scalars(knots, self, "knots")
        rows = _rows(positions, 3, self, "positions")
        _check_lengths(self, knots, {self._LENGTH_MESSAGE: rows})
        self.set_knots(knots)
        self._positions = rows

    def set_path_arrays(self, knots, positions) -> None:
        """Replace the knots and the positions (equal lengths, else IllegalArgumentException)."""
        self._set_path_arrays(knots, positions)

    def set_position(self, index: int, position) -> None:
        """Replace the position at one knot."""
        self._positions[_index(index, len(self._positions), self, "setPosition")] = \
            _rows([position], 3, self, "setPosition(position)")[0]

    def get_position(self, index: int, position: Point3f | None = None) -> Point3f:
        """The position at one knot, copied into ``position`` when given."""
        row = self._positions[_index(index, len(self._positions), self, "getPosition")]
        return _fill_rows(None if position is None else [position], [row], Point3f, self, "getPosition")[0]

    def get_positions(self, positions: list | None = None) -> list:
        """The positions, copied into ``positions`` (Point3f's) when given."""
        return _fill_rows(positions, self._positions, Point3f, self, "getPositions")

    def set_axis_of_translation(self, axis_of_translation: Transform3D) -> None:
        """Java3D ``setAxisOfTranslation``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_translation)

    def get_axis_of_translation(self) -> Transform3D:
        """Java3D ``getAxisOfTranslation``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        self.compute_path_interpolation(value)
        position = Transform3D()
        position.set_translation(Vector3f(*self._blend_rows(self._positions)))
        return position

    def clone_node(self, force_duplicate: bool = False) -> "PositionPathInterpolator":
        """Java3D ``cloneNode``: a new PositionPathInterpolator with this one's attributes."""
        return self._clone_as(PositionPathInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._positions = list(original._positions)


class RotationPathInterpolator(PathInterpolator):
    """Java3D ``RotationPathInterpolator``: a rotation blended between knot quaternions (nlerp).

    ``RotationPathInterpolator(alpha, target, axis, knots, quats)``; one Quat4f per knot.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, knots=(0.0, 1.0),
                 quats=((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0))) -> None:
        super().__init__(alpha, target, axis_of_transform, knots)
        self._set_path_arrays(self._knots, quats)

    _LENGTH_MESSAGE = "RotationPathInterpolator: length of knots and quats must be of the same length"

    def _set_path_arrays(self, knots, quats) -> None:
        knots = _scalars(knots, self, "knots")
        rows = _rows(quats, 4, self, "quats")
        _check_lengths(self, knots, {self._LENGTH_MESSAGE: rows})
        self.set_knots(knots)
        self._quats = rows

    def set_path_arrays(self, knots, quats) -> None:
        """Replace the knots and the quaternions (equal lengths, else IllegalArgumentException)."""
        self._set_path_arrays(knots, quats)

    def set_quat(self, index: int, quat) -> None:
        """Replace the quaternion at one knot (copied as given)."""
        self._quats[_index(index, len(self._quats), self, "setQuat")] = _rows([quat], 4, self, "setQuat(quat)")[0]

    def get_quat(self, index: int, quat: Quat4f | None = None) -> Quat4f:
        """The quaternion at one knot, copied into ``quat`` when given."""
        row = self._quats[_index(index, len(self._quats), self, "getQuat")]
        return _quats_out(None if quat is None else [quat], [row], self, "getQuat")[0]

    def get_quats(self, quats: list | None = None) -> list:
        """The quaternions, copied into ``quats`` (Quat4f's) when given."""
        return _quats_out(quats, self._quats, self, "getQuats")

    def set_axis_of_rotation(self, axis_of_rotation: Transform3D) -> None:
        """Java3D ``setAxisOfRotation``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_rotation)

    def get_axis_of_rotation(self) -> Transform3D:
        """Java3D ``getAxisOfRotation``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        self.compute_path_interpolation(value)
        rotation = Transform3D()
        rotation.set(self._blend_quat(self._quats))
        return rotation

    def clone_node(self, force_duplicate: bool = False) -> "RotationPathInterpolator":
        """Java3D ``cloneNode``: a new RotationPathInterpolator with this one's attributes."""
        return self._clone_as(RotationPathInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._quats = list(original._quats)


def _quats_out(out, rows, owner, what: str) -> list:
    """Quat4f's holding ``rows`` as stored (Quat4f's constructor would normalize them)."""
    if out is None:
        result = []
        for row in rows:
            q = Quat4f()
            q.set(*row)
            result.append(q)
        return result
    return _fill_rows(out, rows, Quat4f, owner, what)
