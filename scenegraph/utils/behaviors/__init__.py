"""Java3D's ``com.sun.j3d.utils.behaviors``: the spline path interpolators (:mod:`.interpolators`), the
mouse manipulators (:mod:`.mouse`) and the view platform behaviors (:mod:`.vp`: OrbitBehavior)."""

from .interpolators import (
    CubicSplineCurve, CubicSplineSegment, KBCubicSplineCurve, KBCubicSplineSegment, KBKeyFrame,
    KBRotPosScaleSplinePathInterpolator, KBSplinePathInterpolator, RotPosScaleTCBSplinePathInterpolator,
    TCBKeyFrame, TCBSplinePathInterpolator,
)

__all__ = [
    "CubicSplineCurve", "CubicSplineSegment", "KBCubicSplineCurve", "KBCubicSplineSegment", "KBKeyFrame",
    "KBRotPosScaleSplinePathInterpolator", "KBSplinePathInterpolator", "RotPosScaleTCBSplinePathInterpolator",
    "TCBKeyFrame", "TCBSplinePathInterpolator",
]
from .mouse import MouseBehavior, MouseBehaviorCallback, MouseRotate, MouseTranslate, MouseWheelZoom, MouseZoom  # noqa: E402
from .vp import OrbitBehavior, ViewPlatformAWTBehavior, ViewPlatformBehavior  # noqa: E402
from .keyboard import KeyNavigator, KeyNavigatorBehavior  # noqa: E402

__all__ += [
    "MouseBehavior", "MouseBehaviorCallback", "MouseRotate", "MouseTranslate", "MouseWheelZoom", "MouseZoom",
    "OrbitBehavior", "ViewPlatformAWTBehavior", "ViewPlatformBehavior", "KeyNavigator", "KeyNavigatorBehavior",
]
