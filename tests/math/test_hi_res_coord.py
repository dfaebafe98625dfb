"""HiResCoord: Java3D's 256-bit fixed-point coordinates, checked against Python's exact integers."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest

from scenegraph import HiResCoord, Vector3d

_MOD = 1 << 256


def words_of(value: int) -> list[int]:
    """The eight Java ints of a 256-bit two's-complement number (index 0 most significant)."""
    value %= _MOD
    out = []
    for i in range(8):
        w = (value >> (32 * (7 - i))) & 0xFFFFFFFF
        out.append(w - (1 << 32) if w & 0x80000000 else w)
    return out


def value_of(words) -> int:
    """The signed 256-bit number eight Java ints hold."""
    value = 0
    for w in words:
        value = (value << 32) | (w & 0xFFFFFFFF)
    return value - _MOD if value >> 255 else value


def metres(x: float, y: float = 0.0, z: float = 0.0) -> HiResCoord:
    return HiResCoord(*(words_of(int(Fraction(c) * (1 << 128))) for c in (x, y, z)))


def exact(h: HiResCoord) -> tuple:
    return tuple(value_of(c) for c in (h.x, h.y, h.z))


def random_value(rng: random.Random) -> int:
    return rng.randrange(-(1 << 200), 1 << 200) if rng.random() < 0.7 else rng.randrange(-(1 << 140), 1 << 140)


def test_constructors_and_getters_copy():
    x, y, z = [0, 0, 0, 1, 0, 0, 0, 0], [0] * 8, [-1] * 8
    h = HiResCoord(x, y, z)
    x[3] = 5  # the constructor copied
    gx, gy, gz = [9] * 8, [9] * 8, [9] * 8
    h.getHiResCoord(gx, gy, gz)
    assert gx == [0, 0, 0, 1, 0, 0, 0, 0] and gy == [0] * 8 and gz == [-1] * 8
    copy = HiResCoord(h)
    assert copy.equals(h) and copy == h and copy is not h
    other = HiResCoord()
    h.getHiResCoord(other)
    assert other.equals(h)
    assert HiResCoord().equals(HiResCoord((0,) * 8, (0,) * 8, (0,) * 8))
    assert not h.equals("a string") and not h.equals(None)
    h.setHiResCoordY([0, 0, 0, 2, 0, 0, 0, 0])
    out = [0] * 8
    h.getHiResCoordY(out)
    assert out == [0, 0, 0, 2, 0, 0, 0, 0]
    h.set_hi_res_coord(HiResCoord())
    assert h.equals(HiResCoord())
    assert HiResCoord([0xFFFFFFFF] * 8, [0] * 8, [0] * 8).x == (-1,) * 8  # unsigned words become Java ints


def test_bad_arrays_are_named():
    with pytest.raises(IndexError, match="X must have 8 ints"):
        HiResCoord([0] * 7, [0] * 8, [0] * 8)
    with pytest.raises(TypeError, match="Y must hold ints"):
        HiResCoord([0] * 8, [0.5] * 8, [0] * 8)
    with pytest.raises(ValueError, match="not a 32-bit int"):
        HiResCoord([0] * 8, [0] * 8, [1 << 33] + [0] * 7)
    with pytest.raises(TypeError, match="takes"):
        HiResCoord([0] * 8, [0] * 8)
    h = HiResCoord()
    with pytest.raises(IndexError, match="room for 8"):
        h.getHiResCoordX([0] * 3)
    with pytest.raises(TypeError, match="mutable"):
        h.getHiResCoordZ((0,) * 8)
    with pytest.raises(TypeError, match="Vector3d"):
        h.difference(HiResCoord(), [0.0, 0.0, 0.0])
    with pytest.raises(TypeError, match="Java int"):
        h.scale(1.5)


def test_add_sub_negate_are_exact_two_complement():
    rng = random.Random(7)
    for _ in range(300):
        a = [random_value(rng) for _ in range(3)]
        b = [random_value(rng) for _ in range(3)]
        ha = HiResCoord(*(words_of(v) for v in a))
        hb = HiResCoord(*(words_of(v) for v in b))
        r = HiResCoord()
        r.add(ha, hb)
        assert exact(r) == tuple(value_of(words_of(p + q)) for p, q in zip(a, b))
        r.sub(ha, hb)
        assert exact(r) == tuple(value_of(words_of(p - q)) for p, q in zip(a, b))
        r.negate(ha)
        assert exact(r) == tuple(value_of(words_of(-p)) for p in a)
        r.negate()
        assert r.equals(ha)


def test_scale_is_exact_where_the_doubles_are():
    """Java3D scales word by word through doubles; with products below 2^53 that is exact arithmetic."""
    rng = random.Random(11)
    for _ in range(200):
        a = [rng.randrange(-(1 << 150), 1 << 150) for _ in range(3)]
        s = rng.randrange(-(1 << 19), 1 << 19)
        h = HiResCoord(*(words_of(v) for v in a))
        r = HiResCoord()
        r.scale(s, h)
        assert exact(r) == tuple(value_of(words_of(v * s)) for v in a)
        h.scale(s)
        assert h.equals(r)


def test_difference_and_distance_in_metres():
    a, b = metres(1.5, -2.25, 1e6), metres(0.25, 0.75, -3.0)
    v = Vector3d()
    a.difference(b, v)  # this - h1
    assert (v.x, v.y, v.z) == (1.25, -3.0, 1e6 + 3.0)
    assert a.distance(b) == pytest.approx((1.25 ** 2 + 9.0 + (1e6 + 3.0) ** 2) ** 0.5, rel=1e-15)
    rng = random.Random(3)
    for _ in range(200):
        p = [random_value(rng) for _ in range(3)]
        q = [random_value(rng) for _ in range(3)]
        hp, hq = (HiResCoord(*(words_of(c) for c in vals)) for vals in (p, q))
        hp.difference(hq, v)
        for got, want in zip((v.x, v.y, v.z), (Fraction(value_of(words_of(i - j)), 1 << 128) for i, j in zip(p, q))):
            assert got == pytest.approx(float(want), rel=1e-15, abs=1e-300)


def test_tiny_and_huge_units():
    one_ulp = HiResCoord([0, 0, 0, 0, 0, 0, 0, 1], [0] * 8, [0] * 8)  # 2^-128 m
    v = Vector3d()
    one_ulp.difference(HiResCoord(), v)
    assert v.x == 2.0 ** -128
    top = HiResCoord([0x40000000] + [0] * 7, [0] * 8, [0] * 8)  # 2^126 m
    top.difference(HiResCoord(), v)
    assert v.x == 2.0 ** 126
