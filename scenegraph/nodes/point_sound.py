"""Java3D ``PointSound`` and ``ConeSound``: positioned sounds that hold their state and play nothing.

See :mod:`scenegraph.nodes.sound` (sound is out of scope: one warning per process, no audio).
Attenuation arrays are kept as Java3D keeps them: a distance-gain list (``Point2f`` pairs, or a distance
array and a gain array, the gain array extended with its last value when shorter), and for ConeSound a
back distance-gain list and an angular attenuation list of (angle, gain, frequency cutoff) triples.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from ..core.scene_graph_object import describe
from ..math.vecmath import Point2f, Point3f, Vector3f
from .light import fill3, vector_args
from .sound import Sound

__all__ = ["PointSound", "ConeSound"]


def _is_number(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _is_triple(v) -> bool:
    """A Point3f / Vector3f (or a 3-sequence of numbers): one position or direction argument."""
    if hasattr(v, "x") and hasattr(v, "z"):
        return True
    try:
        return len(v) == 3 and all(_is_number(c) for c in v)
    except TypeError:
        return False


def _f32(v) -> float:
    return float(np.float32(v))


def _pairs(owner, what: str, attenuation, width: int = 2) -> list[tuple]:
    """Point2f[] (or Point3f[] for width 3) -> tuples; None or empty -> []."""
    if attenuation is None:
        return []
    rows = []
    for item in attenuation:
        values = _row(item)[:width] if hasattr(item, "x") else tuple(item)
        if len(values) != width or not all(_is_number(c) for c in values):
            raise TypeError(f"{describe(owner)}: {what} takes an array of {width}-tuples, got {item!r}")
        rows.append(tuple(_f32(c) for c in values))
    return rows


def _arrays(owner, what: str, distance, *others) -> list[tuple]:
    """Java3D's ``(float[] distance, float[] gain[, float[] cutoff])``: rows as long as ``distance``.

    A shorter gain (or cutoff) array is extended with its last value, as ``PointSoundRetained`` does;
    a None or empty distance array gives [].
    """
    if distance is None or len(distance) == 0:
        return []
    columns = [[_f32(d) for d in distance]]
    for other in others:
        if other is None or len(other) == 0:
            raise TypeError(f"{describe(owner)}: {what}: the arrays beside the distances may not be empty")
        values = [_f32(g) for g in other]
        columns.append([values[min(i, len(values) - 1)] for i in range(len(columns[0]))])
    return list(zip(*columns))


def _fill_rows(rows, targets, new) -> list:
    """Java's ``getX(Point2f[] a)`` / ``getX(float[] d, float[] g ...)``: fill what is given; return rows."""
    if len(targets) == 1:
        (array,) = targets
        for i, row in enumerate(rows[: len(array)]):
            if hasattr(array[i], "x"):
                array[i].x, array[i].y = row[0], row[1]
                if len(row) > 2 and hasattr(array[i], "z"):
                    array[i].z = row[2]
            else:
                array[i] = new(*row)
    elif targets:
        for column, array in enumerate(targets):
            for i, row in enumerate(rows[: len(array)]):
                array[i] = row[column]
    return [new(*row) for row in rows]


class PointSound(Sound):
    """Java3D ``PointSound``: a sound at a point, with distance attenuation; plays nothing.

    Constructors as Java3D: ``()``, ``(data, gain, position)``, ``(data, gain, x, y, z)``, and the long
    forms ``(data, gain, loop, release, continuous, enable, region, priority, position|x, y, z,
    distanceGain)`` with ``distanceGain`` a Point2f array or two float arrays (distances, gains).
    Defaults: position (0, 0, 0), no distance gain (length 0).  ``ALLOW_POSITION_*`` and
    ``ALLOW_DISTANCE_GAIN_*`` guard the accessors; the read bits are set by default.
    """

    ALLOW_POSITION_READ = 32
    ALLOW_POSITION_WRITE = 33
    ALLOW_DISTANCE_GAIN_READ = 34
    ALLOW_DISTANCE_GAIN_WRITE = 35
    _READ_CAPS = (32, 34)

    def __init__(self, *args) -> None:
        sound_args, rest = _split_sound_args(args)
        super().__init__(*sound_args)
        self._position = (0.0, 0.0, 0.0)
        self._distance_gain: list[tuple] = []
        self._init_point(rest, len(sound_args) == 8)

    def _init_point(self, rest, long_form: bool) -> None:
        name = type(self).__name__
        if not rest:
            if long_form:
                raise TypeError(f"{name}(): the long form needs a position after the priority")
            return
        floats = _is_number(rest[0])
        position, rest = _take_triple(self, rest, f"{name}(position)")
        self._position = position
        self._init_tail(rest, long_form, floats)

    def _init_tail(self, rest, long_form: bool, floats: bool) -> None:
        if not rest:
            return
        if not long_form or len(rest) > 2:
            raise TypeError(f"PointSound(): unexpected arguments after the position: {rest!r}")
        self._distance_gain = self._gains("PointSound(distanceGain)", rest)

    def _gains(self, what: str, args) -> list[tuple]:
        if len(args) == 1:
            return _pairs(self, what, args[0])
        if len(args) == 2:
            return _arrays(self, what, args[0], args[1])
        raise TypeError(f"{describe(self)}: {what} takes a Point2f array or (distances, gains)")

    def set_position(self, *position) -> None:
        """Java3D ``setPosition(Point3f)`` / ``setPosition(x, y, z)``: in the sound's local coordinates."""
        self._check_cap(PointSound.ALLOW_POSITION_WRITE, "setPosition")
        self._position = vector_args(self, "setPosition", position)
        self._changed()

    def get_position(self, position=None) -> Point3f:
        """Java3D ``getPosition(Point3f)``: fills ``position`` when given; returns the position."""
        self._check_cap(PointSound.ALLOW_POSITION_READ, "getPosition")
        return fill3(position, self._position, Point3f)

    def set_distance_gain(self, *attenuation) -> None:
        """Java3D ``setDistanceGain(Point2f[])`` / ``setDistanceGain(float[] distance, float[] gain)``.

        None (or an empty array) removes the distance attenuation.
        """
        self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_WRITE, "setDistanceGain")
        self._distance_gain = self._gains("setDistanceGain", attenuation)
        self._changed()

    def get_distance_gain_length(self) -> int:
        """Java3D ``getDistanceGainLength``: the number of (distance, gain) pairs."""
        self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_READ, "getDistanceGainLength")
        return len(self._distance_gain)

    def get_distance_gain(self, *targets) -> list:
        """Java3D ``getDistanceGain(Point2f[])`` / ``(float[] distance, float[] gain)``: fills the arrays
        given (as far as they reach); returns the pairs as a list of Point2f."""
        self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_READ, "getDistanceGain")
        return _fill_rows(self._distance_gain, targets, Point2f)

    position = property(lambda self: self.get_position(), lambda self, v: self.set_position(v))

    def clone_node(self, force_duplicate: bool = False) -> "PointSound":
        """Java3D ``cloneNode``: a new PointSound with this one's state."""
        return self._clone_as(PointSound, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._position = original._position
        self._distance_gain = list(original._distance_gain)


class ConeSound(PointSound):
    """Java3D ``ConeSound``: a PointSound with a direction, back distance gains and angular attenuation.

    Constructors as Java3D: ``()``, ``(data, gain, position, direction)``, ``(data, gain, x, y, z, dx, dy,
    dz)`` and the long forms: after ``(data, gain, loop, release, continuous, enable, region, priority)``
    a position (Point3f or x, y, z), the front distance gains (Point2f[] or distances, gains), optionally
    the back distance gains (same), the direction (Vector3f or dx, dy, dz) and optionally the angular
    attenuation (Point3f[] or angles, gains, frequency cutoffs).  Defaults: direction (0, 0, 1), no back
    distance gains, angular attenuation [(0, 1, NO_FILTER), (π/2, 0, NO_FILTER)].
    """

    ALLOW_DIRECTION_READ = 36
    ALLOW_DIRECTION_WRITE = 37
    ALLOW_ANGULAR_ATTENUATION_READ = 38
    ALLOW_ANGULAR_ATTENUATION_WRITE = 39
    _READ_CAPS = (36, 38)

    def __init__(self, *args) -> None:
        self._direction = (0.0, 0.0, 1.0)
        self._back_distance_gain: list[tuple] = []
        self._angular_attenuation = [(0.0, 1.0, Sound.NO_FILTER), (_f32(math.pi * 0.5), 0.0, Sound.NO_FILTER)]
        super().__init__(*args)

    def _init_tail(self, rest, long_form: bool, floats: bool) -> None:
        if not long_form:
            self._direction, rest = _take_triple(self, rest, "ConeSound(direction)")
            if rest:
                raise TypeError(f"ConeSound(): unexpected arguments after the direction: {rest!r}")
            return
        # the direction: the first number (float style), or the first Vector3f / 3 numbers (object style)
        is_direction = _is_number if floats else (lambda arg: _is_number(arg) or _is_triple(arg))
        at = next((i for i, arg in enumerate(rest) if is_direction(arg)), None)
        if at is None or at not in (1, 2, 4) or (at == 1 and not _looks_like_pairs(rest[0])):
            raise TypeError("ConeSound(): the long form needs the distance gains, then the direction")
        gains = rest[:at]
        if at == 4 or (at == 2 and _looks_like_pairs(rest[0])):
            half = at // 2
            self._distance_gain = self._gains("ConeSound(frontDistanceGain)", gains[:half])
            self._back_distance_gain = self._gains("ConeSound(backDistanceGain)", gains[half:])
        else:
            self._distance_gain = self._gains("ConeSound(distanceGain)", gains)
        self._direction, rest = _take_triple(self, rest[at:], "ConeSound(direction)")
        if rest:
            self._angular_attenuation = self._angular("ConeSound(angularAttenuation)", rest)

    def _angular(self, what: str, args) -> list[tuple]:
        if len(args) == 1:
            items = list(args[0]) if args[0] is not None else []
            width = 2 if items and len(_row(items[0])) == 2 else 3
            rows = _pairs(self, what, items, width)
            return [(a, g, Sound.NO_FILTER) for a, g in rows] if width == 2 else rows
        if len(args) == 3:
            return _arrays(self, what, *args)
        raise TypeError(f"{describe(self)}: {what} takes a Point2f/Point3f array or (angles, gains, cutoffs)")

    def set_distance_gain(self, *attenuation) -> None:
        """Java3D ``setDistanceGain``: ``(Point2f[])``, ``(distance, gain)``, and ConeSound's
        ``(Point2f[] front, Point2f[] back)`` / ``(frontDistance, frontGain, backDistance, backGain)``."""
        if len(attenuation) == 4 or (len(attenuation) == 2 and _looks_like_pairs(attenuation[0])):
            self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_WRITE, "setDistanceGain")
            half = len(attenuation) // 2
            self._distance_gain = self._gains("setDistanceGain", attenuation[:half])
            self._back_distance_gain = self._gains("setDistanceGain", attenuation[half:])
            self._changed()
        else:
            super().set_distance_gain(*attenuation)

    def set_back_distance_gain(self, *attenuation) -> None:
        """Java3D ``setBackDistanceGain(Point2f[])`` / ``(float[] distance, float[] gain)`` (None clears)."""
        self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_WRITE, "setBackDistanceGain")
        self._back_distance_gain = self._gains("setBackDistanceGain", attenuation)
        self._changed()

    def get_back_distance_gain_length(self) -> int:
        """Java3D ``getBackDistanceGainLength``."""
        self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_READ, "getBackDistanceGainLength")
        return len(self._back_distance_gain)

    def get_back_distance_gain(self, *targets) -> list:
        """Java3D ``getBackDistanceGain(Point2f[])`` / ``(float[], float[])``; returns a list of Point2f."""
        self._check_cap(PointSound.ALLOW_DISTANCE_GAIN_READ, "getBackDistanceGain")
        return _fill_rows(self._back_distance_gain, targets, Point2f)

    def set_direction(self, *direction) -> None:
        """Java3D ``setDirection(Vector3f)`` / ``setDirection(x, y, z)``: local coordinates."""
        self._check_cap(ConeSound.ALLOW_DIRECTION_WRITE, "setDirection")
        self._direction = vector_args(self, "setDirection", direction)
        self._changed()

    def get_direction(self, direction=None) -> Vector3f:
        """Java3D ``getDirection(Vector3f)``: fills ``direction`` when given; returns the direction."""
        self._check_cap(ConeSound.ALLOW_DIRECTION_READ, "getDirection")
        return fill3(direction, self._direction, Vector3f)

    def set_angular_attenuation(self, *attenuation) -> None:
        """Java3D ``setAngularAttenuation``: ``(Point2f[])`` (cutoff NO_FILTER), ``(Point3f[])`` or
        ``(float[] angle, float[] gain, float[] cutoff)``; None or empty removes the attenuation."""
        self._check_cap(ConeSound.ALLOW_ANGULAR_ATTENUATION_WRITE, "setAngularAttenuation")
        self._angular_attenuation = self._angular("setAngularAttenuation", attenuation)
        self._changed()

    def get_angular_attenuation_length(self) -> int:
        """Java3D ``getAngularAttenuationLength`` (2 by default)."""
        self._check_cap(ConeSound.ALLOW_ANGULAR_ATTENUATION_READ, "getAngularAttenuationLength")
        return len(self._angular_attenuation)

    def get_angular_attenuation(self, *targets) -> list:
        """Java3D ``getAngularAttenuation(Point3f[])`` / ``(float[] angle, float[] gain, float[] cutoff)``;
        returns the (angle, gain, cutoff) triples as a list of Point3f."""
        self._check_cap(ConeSound.ALLOW_ANGULAR_ATTENUATION_READ, "getAngularAttenuation")
        return _fill_rows(self._angular_attenuation, targets, Point3f)

    direction = property(lambda self: self.get_direction(), lambda self, v: self.set_direction(v))

    def clone_node(self, force_duplicate: bool = False) -> "ConeSound":
        """Java3D ``cloneNode``: a new ConeSound with this one's state."""
        return self._clone_as(ConeSound, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._direction = original._direction
        self._back_distance_gain = list(original._back_distance_gain)
        self._angular_attenuation = list(original._angular_attenuation)


def _row(item) -> tuple:
    return (item.x, item.y, item.z) if hasattr(item, "z") else (item.x, item.y) if hasattr(item, "x") else tuple(item)


def _looks_like_pairs(value) -> bool:
    """A Point2f[] (or None): an array whose items are pairs, not numbers."""
    if value is None:
        return True
    try:
        items = list(value)
    except TypeError:
        return False
    return not items or not _is_number(items[0])


def _split_sound_args(args) -> tuple[tuple, tuple]:
    """The Sound part of a PointSound/ConeSound constructor's arguments, and the rest.

    The long form is recognised by its ``release`` flag (a bool) in fourth place.
    """
    if not args:
        return (), ()
    if len(args) < 2:
        raise TypeError("a PointSound/ConeSound constructor takes (), or starts with (soundData, initialGain)")
    if len(args) >= 8 and isinstance(args[3], (bool, np.bool_)):
        return args[:8], args[8:]
    return args[:2], args[2:]


def _take_triple(owner, args, what: str):
    """A Point3f/Vector3f argument or three floats from the front of ``args``: (values, the rest)."""
    if args and _is_triple(args[0]) and not _is_number(args[0]):
        return vector_args(owner, what, args[:1]), args[1:]
    if len(args) >= 3 and all(_is_number(a) for a in args[:3]):
        return vector_args(owner, what, args[:3]), args[3:]
    raise TypeError(f"{describe(owner)}: {what} takes a 3-tuple or 3 floats, got {args[:3]!r}")
