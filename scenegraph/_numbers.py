"""Is this argument a number?  The one test every overload dispatcher of the package uses.

Java3D resolves ``set(double)`` against ``set(Tuple3d)`` at compile time; the Python
mirrors decide at run time, so they need one rule for "a scalar argument".  A
``bool`` is never a number here (Java has no boolean-to-double conversion).
This module imports nothing of the package.
"""

from __future__ import annotations

import numbers

import numpy as np

#: The scalar types a numpy float64 array takes in without an object dtype.
_NUMPY_SCALARS = (int, float, np.integer, np.floating)


def is_number(value, *, any_real: bool = True) -> bool:
    """True when ``value`` is a real scalar and not a ``bool``.

    ``any_real`` true (vecmath, Transform3D, the bounds, GeometryArray): any
    :class:`numbers.Real`, including ``fractions.Fraction`` and numpy scalars.
    ``any_real`` false (GeometryInfo, which stacks nested sequences into numpy
    rows): only ``int``, ``float`` and numpy integer/floating scalars.
    """
    if isinstance(value, bool):
        return False
    if any_real:
        return isinstance(value, numbers.Real)
    return isinstance(value, _NUMPY_SCALARS)
