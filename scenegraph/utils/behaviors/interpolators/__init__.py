"""Java3D's ``com.sun.j3d.utils.behaviors.interpolators``: Kochanek-Bartels (TCB) spline paths.

:class:`TCBKeyFrame` holds a knot, a position, a rotation (quaternion), a
scale and the tension / continuity / bias of one key frame.
:class:`CubicSplineSegment` is the Hermite cubic between two key frames (built
from four), :class:`CubicSplineCurve` the chain of segments, and
:class:`RotPosScaleTCBSplinePathInterpolator` (on the abstract
:class:`TCBSplinePathInterpolator`) the behavior that drives a TransformGroup
along the curve.  The KB family is the same with the rotation as heading,
pitch and bank: :class:`KBKeyFrame`, :class:`KBCubicSplineSegment`,
:class:`KBCubicSplineCurve`, :class:`KBRotPosScaleSplinePathInterpolator`
(on the abstract :class:`KBSplinePathInterpolator`).  Typical use, as in Java::

    keys = [TCBKeyFrame(0.0, 0, Point3f(0, 0, 0), Quat4f(0, 0, 0, 1), Point3f(1, 1, 1), 0, 0, 0),
            TCBKeyFrame(0.5, 0, Point3f(1, 2, 0), Quat4f(0, 0, 0, 1), Point3f(1, 1, 1), 0, 0, 0),
            TCBKeyFrame(1.0, 0, Point3f(3, 0, 0), Quat4f(0, 0, 0, 1), Point3f(1, 1, 1), 0, 0, 0)]
    spline = RotPosScaleTCBSplinePathInterpolator(alpha, target, Transform3D(), keys)
"""

from .cubic_spline_curve import CubicSplineCurve
from .cubic_spline_segment import CubicSplineSegment
from .kb_cubic_spline_curve import KBCubicSplineCurve
from .kb_cubic_spline_segment import KBCubicSplineSegment
from .kb_key_frame import KBKeyFrame
from .kb_rot_pos_scale_spline_path_interpolator import KBRotPosScaleSplinePathInterpolator
from .kb_spline_path_interpolator import KBSplinePathInterpolator
from .rot_pos_scale_tcb_spline_path_interpolator import RotPosScaleTCBSplinePathInterpolator
from .tcb_key_frame import TCBKeyFrame
from .tcb_spline_path_interpolator import TCBSplinePathInterpolator

__all__ = [
    "CubicSplineCurve", "CubicSplineSegment", "KBCubicSplineCurve", "KBCubicSplineSegment", "KBKeyFrame",
    "KBRotPosScaleSplinePathInterpolator", "KBSplinePathInterpolator", "RotPosScaleTCBSplinePathInterpolator",
    "TCBKeyFrame", "TCBSplinePathInterpolator",
]
