"""The one "is this a number argument" rule (scenegraph._numbers) and the two behaviours its callers need."""

from fractions import Fraction

import numpy as np
import pytest

from scenegraph import BoundingSphere, GeometryInfo, Point3d, Transform3D
from scenegraph._numbers import is_number


@pytest.mark.parametrize("value", [0, 2, -1.5, np.float32(1), np.float64(2), np.int8(3), np.uint64(4)])
def test_ints_floats_and_numpy_scalars_are_numbers_under_both_rules(value):
    assert is_number(value)
    assert is_number(value, any_real=False)


@pytest.mark.parametrize("value", [True, False, np.bool_(True), "1", None, 1j, [1.0], (1.0,)])
def test_bools_strings_complex_and_sequences_are_not_numbers(value):
    assert not is_number(value)
    assert not is_number(value, any_real=False)


def test_a_fraction_is_a_number_only_for_the_any_real_rule():
    assert is_number(Fraction(1, 2))
    assert not is_number(Fraction(1, 2), any_real=False)


def test_vecmath_transform3d_and_bounds_take_any_real_number():
    t = Transform3D()
    t.set(Fraction(1, 2))
    assert t.get_scale() == 0.5
    assert BoundingSphere(Point3d(0, 0, 0), Fraction(3, 2)).get_radius() == 1.5


def test_geometry_info_takes_numpy_scalars_but_not_a_fraction_in_a_flat_list():
    gi = GeometryInfo(GeometryInfo.TRIANGLE_ARRAY)
    gi.set_coordinates([np.float32(0), 0, 0, 1, 0, 0, 0, 1, 0])
    assert np.array_equal(gi.get_coordinates(), [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    with pytest.raises(TypeError):
        gi.set_coordinates([Fraction(0), 0, 0, 1, 0, 0, 0, 1, 0])
