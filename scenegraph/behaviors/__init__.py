"""Behaviors, Alpha and interpolators (Java3D's animation model).

Behavior and the wakeup criteria (:mod:`.behavior`, :mod:`.wakeup`,
:mod:`.regions`, :mod:`.awt`), the per-universe scheduler (:mod:`.scheduler`)
and the clock (:mod:`.clock`); ``docs/behaviors.md`` describes the model.
"""

from .alpha import Alpha, default_alpha_clock
from .awt import AWTEvent, InputEvent, KeyEvent, MouseEvent, MouseWheelEvent, WakeupOnAWTEvent
from .behavior import Behavior
from .billboard import Billboard
from .clock import Clock, ManualClock, RealTimeClock
from .lod import LOD, DistanceLOD
from .regions import (
    WakeupOnCollisionEntry,
    WakeupOnCollisionExit,
    WakeupOnCollisionMovement,
    WakeupOnViewPlatformEntry,
    WakeupOnViewPlatformExit,
)
from .interpolators import Interpolator, PositionInterpolator, RotationInterpolator, ScaleInterpolator, TransformInterpolator
from .path_interpolators import PathInterpolator, PositionPathInterpolator, RotationPathInterpolator
from .rot_pos_path_interpolators import RotPosPathInterpolator, RotPosScalePathInterpolator
from .value_interpolators import ColorInterpolator, SwitchValueInterpolator, TransparencyInterpolator
from .scheduler import BehaviorScheduler, BehaviorWarning
from .wakeup import (
    WakeupAnd,
    WakeupAndOfOrs,
    WakeupCondition,
    WakeupCriterion,
    WakeupOnActivation,
    WakeupOnBehaviorPost,
    WakeupOnDeactivation,
    WakeupOnElapsedFrames,
    WakeupOnElapsedTime,
    WakeupOnTransformChange,
    WakeupOr,
    WakeupOrOfAnds,
)

__all__ = [
    "Alpha", "default_alpha_clock",
    "AWTEvent", "Behavior", "BehaviorScheduler", "BehaviorWarning", "Clock", "ManualClock", "RealTimeClock",
    "WakeupAnd", "WakeupAndOfOrs", "WakeupCondition", "WakeupCriterion", "WakeupOnAWTEvent",
    "WakeupOnActivation", "WakeupOnBehaviorPost", "WakeupOnCollisionEntry", "WakeupOnCollisionExit",
    "WakeupOnCollisionMovement", "WakeupOnDeactivation", "WakeupOnElapsedFrames", "WakeupOnElapsedTime",
    "WakeupOnTransformChange", "WakeupOnViewPlatformEntry", "WakeupOnViewPlatformExit", "WakeupOr",
    "WakeupOrOfAnds",
]
__all__ += [
    "ColorInterpolator", "Interpolator", "PathInterpolator", "PositionInterpolator", "PositionPathInterpolator",
    "RotPosPathInterpolator", "RotPosScalePathInterpolator", "RotationInterpolator", "RotationPathInterpolator",
    "ScaleInterpolator", "SwitchValueInterpolator", "TransformInterpolator", "TransparencyInterpolator",
]
__all__ += ["Billboard", "DistanceLOD", "LOD"]
__all__ += ["InputEvent", "KeyEvent", "MouseEvent", "MouseWheelEvent"]
