"""Java3D's ``com.sun.j3d.utils.behaviors``: the spline path interpolators (:mod:`.interpolators`)."""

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
