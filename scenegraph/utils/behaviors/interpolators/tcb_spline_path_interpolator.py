"""Java3D ``TCBSplinePathInterpolator``: the abstract base of the TCB spline path interpolators."""

from __future__ import annotations

from ....behaviors import Alpha, TransformInterpolator
from ....core.scene_graph_object import describe
from ....exceptions import IllegalArgumentException
from ....math._java_scalars import as_float, f32, jdiv
from ....math.transform3d import Transform3D
from ....nodes.transform_group import TransformGroup
from .tcb_key_frame import TCBKeyFrame

__all__ = ["TCBSplinePathInterpolator"]


def _keys_argument(axis_of_transform, keys):
    """Java's two constructors in one: ``(alpha, target, keys)`` or ``(alpha, target, axis, keys)``."""
    if keys is None and axis_of_transform is not None and not isinstance(axis_of_transform, Transform3D):
        return None, axis_of_transform
    return axis_of_transform, keys


class _SplinePath(TransformInterpolator):
    """The key frame array shared by TCBSplinePathInterpolator and KBSplinePathInterpolator.

    ``_KEY`` is the key frame class, ``_NAME`` the Java class named in the messages.
    """

    _ABSTRACT = True
    _KEY = TCBKeyFrame
    _NAME = "TCBSplinePathInterpolator"

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, keys=None) -> None:
        if type(self).__dict__.get("_ABSTRACT", False):
            raise TypeError(f"{type(self).__name__} is abstract (as in Java3D): use its RotPosScale subclass "
                            "or write a subclass")
        axis_of_transform, keys = _keys_argument(axis_of_transform, keys)
        super().__init__(alpha, target, axis_of_transform)
        self.key_frames: list = []
        self._keys_length = 0
        self.current_u = 0.0
        self.lower_knot = 0
        self.upper_knot = 0
        if keys is not None:
            self._process_key_frames(keys)

    def _process_key_frames(self, keys) -> None:
        try:
            keys = list(keys)
        except TypeError:
            raise TypeError(f"{describe(self)}: keys takes a sequence of {self._KEY.__name__}, "
                            f"got {keys!r}") from None
        for i, kf in enumerate(keys):
            if not isinstance(kf, self._KEY):
                raise TypeError(f"{describe(self)}: keys[{i}] must be a {self._KEY.__name__}, "
                                f"got {type(kf).__name__}")
        n, name = len(keys), self._NAME
        if n < 2:
            raise IllegalArgumentException(f"{name}: need at least 2 Key Frames for the interpolator")
        if keys[0].knot < -0.0001 or keys[0].knot > 0.0001:
            raise IllegalArgumentException(f"{name}: first key frame should have knot value of 0.0")
        if keys[-1].knot - 1.0 < -0.0001 or keys[-1].knot - 1.0 > 0.0001:
            raise IllegalArgumentException(f"{name}: last key frame should have knot value of 1.0")
        for i in range(1, n):
            if keys[i].knot < keys[i - 1].knot:
                raise IllegalArgumentException(f"{name}: Key Frame knot values not in sequence")
        self.key_frames = [keys[0], *keys, keys[-1]]
        self._keys_length = n + 2

    def get_array_length(self) -> int:
        """Java3D ``getArrayLength``: the number of key frames given (without the two repeated ends)."""
        return self._keys_length - 2

    def get_key_frame(self, index: int):
        """Java3D ``getKeyFrame``: the key frame given at ``index`` (IndexError naming the interpolator)."""
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index < self.get_array_length():
            raise IndexError(f"{describe(self)}: getKeyFrame index {index!r} out of range "
                             f"0..{self.get_array_length() - 1}")
        return self.key_frames[index + 1]

    def compute_path_interpolation(self, alpha_value: float) -> None:
        """Java3D ``computePathInterpolation(float)``: find the bounding knots and ``current_u`` (float)."""
        alpha_value = f32(as_float(alpha_value, f"{describe(self)}: computePathInterpolation(alphaValue)"))
        frames = self.key_frames
        i, last = 1, self._keys_length - 2
        while alpha_value > frames[i].knot and i < last:
            i += 1
        if i == 1:
            self.current_u, self.lower_knot, self.upper_knot = 0.0, 1, 2
        else:
            low, high = frames[i - 1].knot, frames[i].knot
            self.current_u = f32(jdiv(f32(alpha_value - low), f32(high - low)))
            self.lower_knot, self.upper_knot = i - 1, i

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._keys_length = original._keys_length
        self.key_frames = list(original.key_frames)  # Java3D's System.arraycopy: the same key frames


class TCBSplinePathInterpolator(_SplinePath):
    """Java3D ``TCBSplinePathInterpolator(alpha, target[, axisOfTransform], keys)`` (abstract).

    ``keys`` is a sequence of at least two TCBKeyFrames, the first knot 0.0
    and the last 1.0 (each within 0.0001), the knots never decreasing; the
    checks and messages are Java3D's (IllegalArgumentException).  The key
    frames are kept (not copied) with the first and the last one repeated at
    the ends, as Java3D's protected ``keyFrames`` array (``key_frames`` here).
    :meth:`compute_path_interpolation` sets Java3D's protected ``currentU``,
    ``lowerKnot`` and ``upperKnot`` (``current_u``, ``lower_knot``,
    ``upper_knot``), indices into ``key_frames``.  With no keys (the default)
    the interpolator is Java's package default constructor, used by cloneNode.
    """

    _ABSTRACT = True
