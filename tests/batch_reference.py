"""What the tests of the batched interpolators compare with: the one-by-one classes, and exact values.

``OneByOne`` / ``OneByOnePosition`` add nothing to RotationInterpolator / PositionInterpolator, and
only the exact classes are batched (``scenegraph.behaviors._batch``): they run the reference path.
"""

from __future__ import annotations

import numpy as np

from scenegraph import PositionInterpolator, RotationInterpolator


class OneByOne(RotationInterpolator):
    """A RotationInterpolator that is not the exact class: never batched (the reference path)."""


class OneByOnePosition(PositionInterpolator):
    """A PositionInterpolator that is not the exact class: never batched (the reference path)."""


class Bits:
    """Float64 values compared bit for bit (-0.0 != 0.0, NaN payloads count), shown as floats."""

    __slots__ = ("raw",)

    def __init__(self, values) -> None:
        self.raw = np.array(values, dtype=np.float64).tobytes()

    def __eq__(self, other) -> bool:
        return isinstance(other, Bits) and self.raw == other.raw

    def __hash__(self) -> int:
        return hash(self.raw)

    def __repr__(self) -> str:
        return "Bits(" + ", ".join(repr(float(v)) for v in np.frombuffer(self.raw, dtype=np.float64)) + ")"
