"""Java3D ``RotPosPathInterpolator`` and ``RotPosScalePathInterpolator``.

Path interpolators that blend a rotation (quaternion nlerp), a position and,
for the second, a uniform scale between knots; see
:mod:`scenegraph.behaviors.path_interpolators` for the knot rules and the
blending.  The local matrix is ``R(q) · S(scale)`` with the position as its
translation (the translation is not scaled).
"""

from __future__ import annotations

from ..math.transform3d import Transform3D
from ..math.vecmath import Point3f, Quat4f
from ..nodes.transform_group import TransformGroup
from .alpha import Alpha
from .interpolators import _float
from .path_interpolators import (
    PathInterpolator, _check_lengths, _fill_rows, _index, _lerp, _quats_out, _rot_pos_scale, _rows, _scalars,
)

__all__ = ["RotPosPathInterpolator", "RotPosScalePathInterpolator"]

_IDENTITY = ((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0))
_ORIGIN = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


class _RotPos(PathInterpolator):
    """The quaternions and positions shared by the two classes."""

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

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._quats, self._positions = list(original._quats), list(original._positions)


class RotPosPathInterpolator(_RotPos):
    """Java3D ``RotPosPathInterpolator``: rotation and position blended between knots.

    ``RotPosPathInterpolator(alpha, target, axis, knots, quats, positions)``;
    one Quat4f and one Point3f per knot.
    """

    _LENGTH_MESSAGE = "RotPosPathInterpolator: length of knots, positions, and quats must be equal"

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, knots=(0.0, 1.0), quats=_IDENTITY,
                 positions=_ORIGIN) -> None:
        super().__init__(alpha, target, axis_of_transform, knots)
        self._set_path_arrays(self._knots, quats, positions)

    def _set_path_arrays(self, knots, quats, positions) -> None:
        knots = _scalars(knots, self, "knots")
        quat_rows, position_rows = _rows(quats, 4, self, "quats"), _rows(positions, 3, self, "positions")
        _check_lengths(self, knots, {self._LENGTH_MESSAGE: quat_rows})
        _check_lengths(self, knots, {self._LENGTH_MESSAGE: position_rows})
        self.set_knots(knots)
        self._quats, self._positions = quat_rows, position_rows

    def set_path_arrays(self, knots, quats, positions) -> None:
        """Replace knots, quaternions and positions (equal lengths, else IllegalArgumentException)."""
        self._set_path_arrays(knots, quats, positions)

    def set_axis_of_rot_pos(self, axis_of_rot_pos: Transform3D) -> None:
        """Java3D ``setAxisOfRotPos``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_rot_pos)

    def get_axis_of_rot_pos(self) -> Transform3D:
        """Java3D ``getAxisOfRotPos``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        self.compute_path_interpolation(value)
        return _rot_pos_scale(self._blend_quat(self._quats), self._blend_rows(self._positions), None)

    def clone_node(self, force_duplicate: bool = False) -> "RotPosPathInterpolator":
        """Java3D ``cloneNode``: a new RotPosPathInterpolator with this one's attributes."""
        return self._clone_as(RotPosPathInterpolator, force_duplicate)


class RotPosScalePathInterpolator(_RotPos):
    """Java3D ``RotPosScalePathInterpolator``: rotation, position and uniform scale between knots.

    ``RotPosScalePathInterpolator(alpha, target, axis, knots, quats, positions, scales)``;
    one Quat4f, one Point3f and one float per knot.
    """

    _MESSAGES = ("PositionPathInterpolator: length of knots and quats must be equal",
                 "RotPosScalePathInterpolator: length of knots and positions must be of the same length",
                 "PositionPathInterpolator: length of knots and scales must be equal")

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, knots=(0.0, 1.0), quats=_IDENTITY,
                 positions=_ORIGIN, scales=(1.0, 1.0)) -> None:
        super().__init__(alpha, target, axis_of_transform, knots)
        self._set_path_arrays(self._knots, quats, positions, scales)

    def _set_path_arrays(self, knots, quats, positions, scales) -> None:
        knots = _scalars(knots, self, "knots")
        quat_rows, position_rows = _rows(quats, 4, self, "quats"), _rows(positions, 3, self, "positions")
        scale_values = _scalars(scales, self, "scales")
        _check_lengths(self, knots, dict(zip(self._MESSAGES, (quat_rows, position_rows, scale_values))))
        self.set_knots(knots)
        self._quats, self._positions, self._scales = quat_rows, position_rows, scale_values

    def set_path_arrays(self, knots, quats, positions, scales) -> None:
        """Replace knots, quaternions, positions and scales (equal lengths, else IllegalArgumentException)."""
        self._set_path_arrays(knots, quats, positions, scales)

    def set_scale(self, index: int, scale: float) -> None:
        """Replace the scale at one knot (float)."""
        self._scales[_index(index, len(self._scales), self, "setScale")] = _float(scale, self, "setScale(scale)")

    def get_scale(self, index: int) -> float:
        """The scale at one knot."""
        return self._scales[_index(index, len(self._scales), self, "getScale")]

    def get_scales(self, scales: list | None = None) -> list[float]:
        """The scales, copied into ``scales`` (a list) when given."""
        if scales is None:
            return list(self._scales)
        if len(scales) < len(self._scales):
            raise IndexError(f"getScales: the array holds {len(scales)}, there are {len(self._scales)} knots")
        scales[:len(self._scales)] = self._scales
        return scales

    def set_axis_of_rot_pos_scale(self, axis_of_rot_pos_scale: Transform3D) -> None:
        """Java3D ``setAxisOfRotPosScale``: :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_rot_pos_scale)

    def get_axis_of_rot_pos_scale(self) -> Transform3D:
        """Java3D ``getAxisOfRotPosScale``: :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        self.compute_path_interpolation(value)
        if self._at_first_knot():
            scale = self._scales[0]
        else:
            i, t = self.current_knot_index, self.current_interpolation_value
            scale = _lerp(self._scales[i], self._scales[i + 1], t)
        quat, position = self._blend_quat(self._quats), self._blend_rows(self._positions)
        return _rot_pos_scale(quat, position, scale)

    def clone_node(self, force_duplicate: bool = False) -> "RotPosScalePathInterpolator":
        """Java3D ``cloneNode``: a new RotPosScalePathInterpolator with this one's attributes."""
        return self._clone_as(RotPosScalePathInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._scales = list(original._scales)
