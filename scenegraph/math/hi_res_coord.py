"""Java3D ``HiResCoord``: a point of the virtual universe in 256-bit fixed point.

Each of x, y and z is a two's-complement fixed-point number of 256 bits held in
eight 32-bit ints, the one at index 0 the most significant; the binary point sits
between the ints at index 3 and 4, and 1.0 is one metre.  A Locale sits at a
HiResCoord (``Locale(universe, hiRes)``, ``setHiRes``); the coordinates of every
node below it are relative to it.

The arithmetic is Java3D's, step for step (``HiResCoord.hiResAdd``, ``negateCoord``,
``hiResScale``, ``hiResDiff``): the words wrap as Java ints, ``scale`` goes through a
double as Java3D's does (so a large product loses bits as it does there), and
``difference`` converts word by word with the same powers of two.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from .._naming import JavaNames
from .vecmath import Vector3d

__all__ = ["HiResCoord"]

# HiResCoord.scales: the weight of the int at each index (2^96 ... 2^-128)
_SCALES = tuple(2.0 ** (32 * (3 - i)) for i in range(8))
_MASK32 = 0xFFFFFFFF


def _int32(value: int) -> int:
    """``value`` wrapped to a Java int."""
    value &= _MASK32
    return value - (1 << 32) if value & 0x80000000 else value


def _java_long(value: float) -> int:
    """Java's ``(long) d``: truncation towards zero, saturating, NaN to 0."""
    if math.isnan(value):
        return 0
    if value >= 2.0 ** 63:
        return (1 << 63) - 1
    if value <= -(2.0 ** 63):
        return -(1 << 63)
    return int(value)


def _java_int(value: float) -> int:
    """Java's ``(int) d``: truncation towards zero, saturating, NaN to 0."""
    if math.isnan(value):
        return 0
    if value >= 2.0 ** 31:
        return (1 << 31) - 1
    if value <= -(2.0 ** 31):
        return -(1 << 31)
    return int(value)


def _words(value, what: str) -> list[int]:
    """Eight Java ints from ``value`` (any sequence of 8 integers), checked."""
    try:
        words = list(value)
    except TypeError:
        raise TypeError(f"HiResCoord: {what} must be an int[8] array, got {value!r}") from None
    if len(words) < 8:
        raise IndexError(f"HiResCoord: {what} must have 8 ints, got {len(words)} (Java3D: "
                         "ArrayIndexOutOfBoundsException)")
    out = []
    for w in words[:8]:
        if isinstance(w, bool) or not isinstance(w, int) and not hasattr(w, "__index__"):
            raise TypeError(f"HiResCoord: {what} must hold ints, got {w!r}")
        w = int(w.__index__())
        if not -(1 << 31) <= w < (1 << 32):
            raise ValueError(f"HiResCoord: {what} holds {w}, which is not a 32-bit int")
        out.append(_int32(w))
    return out


def _fill(target, words: list[int], what: str) -> None:
    """Java's ``X[i] = this.x[i]`` into a caller's array (a list or a numpy array of 8 or more)."""
    try:
        if len(target) < 8:
            raise IndexError(f"HiResCoord: {what} must have room for 8 ints, got {len(target)} "
                             "(Java3D: ArrayIndexOutOfBoundsException)")
        for i, w in enumerate(words):
            target[i] = w
    except TypeError:
        raise TypeError(f"HiResCoord: {what} must be a mutable int[8] array (a list), got "
                        f"{type(target).__name__}") from None


def _negate(words: list[int]) -> list[int]:
    """``negateCoord``: complement every int, then add one from the least significant."""
    out = [_int32(~w) for w in words]
    for i in range(7, -1, -1):
        if out[i] == -1:
            out[i] = 0
        else:
            out[i] = _int32(out[i] + 1)
            break
    return out


def _add(a: list[int], b: list[int]) -> list[int]:
    """``hiResAdd`` for one coordinate: unsigned adds with carry, the top int as Java int arithmetic."""
    out = [0] * 8
    carry = 0
    for i in range(7, 0, -1):
        total = (a[i] & _MASK32) + (b[i] & _MASK32) + carry
        carry = total >> 32
        out[i] = _int32(total)
    out[0] = _int32(a[0] + b[0] + carry)
    return out


def _scale(words: list[int], scale: float) -> list[int]:
    """``hiResScale``: each int (unsigned) times ``scale`` as a double, plus the carry, to a long."""
    out = [0] * 8
    carry = 0
    for i in range(7, 0, -1):
        product = _java_long(float(words[i] & _MASK32) * scale + float(carry))
        carry = product >> 32  # an arithmetic shift, as Java's on a long
        out[i] = _int32(product)
    out[0] = _int32(_java_int(float(words[0]) * scale + float(carry)))
    return out


def _to_double(words: list[int]) -> float:
    """``hiResDiff``'s conversion of one coordinate to a double."""
    negative = words[0] < 0
    magnitude = _negate(words) if negative else words
    value = 0.0
    for i in range(7, 0, -1):
        value += _SCALES[i] * (magnitude[i] & _MASK32)
    value += _SCALES[0] * magnitude[0]
    return -value if negative else value


class HiResCoord(JavaNames):
    """Java3D ``HiResCoord``: x, y and z as 256-bit fixed-point numbers (see the module doc).

    Constructors: ``HiResCoord()`` (the origin), ``HiResCoord(X, Y, Z)`` (three int[8]
    arrays, copied) and ``HiResCoord(hc)`` (a copy).  The getters fill the arrays they are
    given, as Java's do; ``x``, ``y`` and ``z`` are read-only copies of the words (a Python
    extra).  Words may be given as Java ints or as their unsigned 32-bit values.
    """

    __slots__ = ("_x", "_y", "_z")

    def __init__(self, *args) -> None:
        if not args:
            self._x, self._y, self._z = [0] * 8, [0] * 8, [0] * 8
        elif len(args) == 1:
            self._x, self._y, self._z = self._other(args[0], "HiResCoord(hc)")
        elif len(args) == 3:
            self._x, self._y, self._z = (_words(a, n) for a, n in zip(args, "XYZ"))
        else:
            raise TypeError(f"HiResCoord takes (), (X, Y, Z) or (HiResCoord), got {len(args)} arguments")

    @staticmethod
    def _other(hc, what: str) -> tuple:
        if not isinstance(hc, HiResCoord):
            raise TypeError(f"{what}: expected a HiResCoord, got {type(hc).__name__}")
        return list(hc._x), list(hc._y), list(hc._z)

    # -- setting and getting --------------------------------------------------------------------
    def set_hi_res_coord(self, *args) -> None:
        """``setHiResCoord(X, Y, Z)`` or ``setHiResCoord(hires)``."""
        if len(args) == 1:
            self._x, self._y, self._z = self._other(args[0], "setHiResCoord")
        elif len(args) == 3:
            self._x, self._y, self._z = (_words(a, n) for a, n in zip(args, "XYZ"))
        else:
            raise TypeError(f"setHiResCoord takes (X, Y, Z) or (HiResCoord), got {len(args)} arguments")

    def set_hi_res_coord_x(self, x) -> None:
        self._x = _words(x, "X")

    def set_hi_res_coord_y(self, y) -> None:
        self._y = _words(y, "Y")

    def set_hi_res_coord_z(self, z) -> None:
        self._z = _words(z, "Z")

    def get_hi_res_coord(self, *args) -> None:
        """``getHiResCoord(X, Y, Z)`` fills three int[8] arrays; ``getHiResCoord(hc)`` sets ``hc``."""
        if len(args) == 1:
            if not isinstance(args[0], HiResCoord):
                raise TypeError(f"getHiResCoord: expected a HiResCoord, got {type(args[0]).__name__}")
            args[0]._x, args[0]._y, args[0]._z = list(self._x), list(self._y), list(self._z)
        elif len(args) == 3:
            for target, words, name in zip(args, (self._x, self._y, self._z), "XYZ"):
                _fill(target, words, name)
        else:
            raise TypeError(f"getHiResCoord takes (X, Y, Z) or (HiResCoord), got {len(args)} arguments")

    def get_hi_res_coord_x(self, x) -> None:
        _fill(x, self._x, "X")

    def get_hi_res_coord_y(self, y) -> None:
        _fill(y, self._y, "Y")

    def get_hi_res_coord_z(self, z) -> None:
        _fill(z, self._z, "Z")

    x = property(lambda self: tuple(self._x), doc="The x words (a tuple of 8 Java ints; Python extra).")
    y = property(lambda self: tuple(self._y), doc="The y words (a tuple of 8 Java ints; Python extra).")
    z = property(lambda self: tuple(self._z), doc="The z words (a tuple of 8 Java ints; Python extra).")

    # -- arithmetic ------------------------------------------------------------------------------
    def add(self, h1: HiResCoord, h2: HiResCoord) -> None:
        """this = h1 + h2."""
        a, b = self._other(h1, "add"), self._other(h2, "add")
        self._x, self._y, self._z = (_add(p, q) for p, q in zip(a, b))

    def sub(self, h1: HiResCoord, h2: HiResCoord) -> None:
        """this = h1 - h2 (h2 negated, then added, as Java3D does)."""
        a, b = self._other(h1, "sub"), self._other(h2, "sub")
        self._x, self._y, self._z = (_add(p, _negate(q)) for p, q in zip(a, b))

    def negate(self, h1: HiResCoord | None = None) -> None:
        """``negate()`` negates this; ``negate(h1)`` sets this to -h1."""
        source = (self._x, self._y, self._z) if h1 is None else self._other(h1, "negate")
        self._x, self._y, self._z = (_negate(c) for c in source)

    def scale(self, scale: int, h1: HiResCoord | None = None) -> None:
        """``scale(s)`` scales this; ``scale(s, h1)`` sets this to s·h1 (Java3D's double arithmetic)."""
        if isinstance(scale, bool) or not isinstance(scale, int) and not hasattr(scale, "__index__"):
            raise TypeError(f"HiResCoord.scale: the scale is a Java int, got {scale!r}")
        factor = float(_int32(int(scale.__index__())))
        source = (self._x, self._y, self._z) if h1 is None else self._other(h1, "scale")
        self._x, self._y, self._z = (_scale(c, factor) for c in source)

    def difference(self, h1: HiResCoord, v: Vector3d) -> None:
        """Sets ``v`` to this - h1 in metres, as doubles."""
        a, b = (self._x, self._y, self._z), self._other(h1, "difference")
        if not isinstance(v, Vector3d):
            raise TypeError(f"HiResCoord.difference: the result goes into a Vector3d, got {type(v).__name__}")
        v.set(*(_to_double(_add(p, _negate(q))) for p, q in zip(a, b)))

    def distance(self, h1: HiResCoord) -> float:
        """The distance between h1 and this, in metres."""
        v = Vector3d()
        self.difference(h1, v)
        return math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z)

    def equals(self, other) -> bool:
        """True for a HiResCoord with the same 24 ints (Java3D ``equals(Object)``)."""
        return isinstance(other, HiResCoord) and (self._x, self._y, self._z) == (other._x, other._y, other._z)

    def __eq__(self, other) -> bool:
        return self.equals(other)

    __hash__ = None  # mutable, as Java3D's (whose hashCode is Object's identity)

    def __repr__(self) -> str:
        def words(c: Sequence[int]) -> str:
            return "[" + ", ".join(str(w) for w in c) + "]"
        return f"HiResCoord(x={words(self._x)}, y={words(self._y)}, z={words(self._z)})"
