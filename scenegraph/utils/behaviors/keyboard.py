"""Java3D's ``com.sun.j3d.utils.behaviors.keyboard``: KeyNavigator and KeyNavigatorBehavior.

Ported step for step from Java3D's.  The keys: Up/Down move forward/back (-z/+z), Left/Right turn about y,
PageUp/PageDown turn about x, with Alt held Left/Right and PageUp/PageDown move sideways and up/down
instead; '+'/'-' scale the target; '=' returns it to the transform it had when the navigator was made.
Motion has acceleration, drag and a speed limit of 128 units per second (``mmx``), turns 2π/3 rad per
second; Shift makes moves 3 times (turns 2 times) faster, Meta 10 times slower, both 0.3 (0.5).

Departure from Java3D: the time between frames comes from the universe's clock (the behavior
scheduler's frame time), not the computer's clock, so key navigation is reproducible under a
ManualClock; as in Java3D, a gap of more than 2 s counts as none.
"""

from __future__ import annotations

import math

from ..._naming import JavaNames
from ...behaviors.awt import AWTEvent, KeyEvent, WakeupOnAWTEvent
from ...behaviors.behavior import Behavior
from ...behaviors.wakeup import WakeupOnElapsedFrames, WakeupOr
from ...core.scene_graph_object import describe
from ...exceptions import IllegalStateException
from ...math.transform3d import Transform3D
from ...math.vecmath import Matrix4d, Point3d, Quat4d, Vector3d
from ...nodes.transform_group import TransformGroup

__all__ = ["KeyNavigator", "KeyNavigatorBehavior"]

_UP_ARROW, _DOWN_ARROW, _LEFT_ARROW, _RIGHT_ARROW = 1 << 0, 1 << 1, 1 << 2, 1 << 3
_PLUS_SIGN, _MINUS_SIGN, _PAGE_UP, _PAGE_DOWN = 1 << 4, 1 << 5, 1 << 6, 1 << 7
_HOME_NOMINAL = 1 << 9
_SHIFT, _ALT, _META = 1 << 10, 1 << 11, 1 << 12
_KEYS = {KeyEvent.VK_UP: _UP_ARROW, KeyEvent.VK_DOWN: _DOWN_ARROW, KeyEvent.VK_LEFT: _LEFT_ARROW,
         KeyEvent.VK_RIGHT: _RIGHT_ARROW, KeyEvent.VK_PAGE_UP: _PAGE_UP, KeyEvent.VK_PAGE_DOWN: _PAGE_DOWN,
         KeyEvent.VK_EQUALS: _HOME_NOMINAL}


def _f32(value: float) -> float:
    """A Java ``(float)`` cast."""
    import struct

    return struct.unpack("f", struct.pack("f", value))[0]


class KeyNavigator(JavaNames):
    """Java3D ``KeyNavigator(targetTG)``: key state in, a new transform for ``targetTG`` each frame.

    ``clock`` (a Python extra) is a callable giving the time in ms; by default the navigator is fed the
    frame times by its KeyNavigatorBehavior (module doc).
    """

    def __init__(self, target_tg: TransformGroup, clock=None) -> None:
        if not isinstance(target_tg, TransformGroup):
            raise TypeError(f"KeyNavigator takes a TransformGroup, got {target_tg!r}")
        self._target_tg = target_tg
        self._nominal = Transform3D()
        target_tg.get_transform(self._nominal)
        self._clock = clock
        mmx = self._mmx = 128.0
        self._nav_vec = Vector3d(0.0, 0.0, 0.0)
        self._fwd_acc, self._bwd_acc = Vector3d(0.0, 0.0, -mmx), Vector3d(0.0, 0.0, mmx)
        self._left_acc, self._right_acc = Vector3d(-mmx, 0.0, 0.0), Vector3d(mmx, 0.0, 0.0)
        self._up_acc, self._down_acc = Vector3d(0.0, mmx, 0.0), Vector3d(0.0, -mmx, 0.0)
        self._fwd_drag, self._bwd_drag = Vector3d(0.0, 0.0, mmx), Vector3d(0.0, 0.0, -mmx)
        self._left_drag, self._right_drag = Vector3d(mmx, 0.0, 0.0), Vector3d(-mmx, 0.0, 0.0)
        self._up_drag, self._down_drag = Vector3d(0.0, -mmx, 0.0), Vector3d(0.0, mmx, 0.0)
        self._fwd_vmax, self._bwd_vmax = -mmx, mmx
        self._left_vmax, self._right_vmax = -mmx, mmx
        self._up_vmax, self._down_vmax = mmx, -mmx
        self._left_rot_angle = _f32(-math.pi * 2.0 / 3.0)
        self._right_rot_angle = _f32(math.pi * 2.0 / 3.0)
        self._up_rot_angle = _f32(math.pi * 2.0 / 3.0)
        self._down_rot_angle = _f32(-math.pi * 2.0 / 3.0)
        self._key_state = 0
        self._modifier_key_state = 0
        self._time = None  # the last time read (ms); None: not yet

    def _delta_time(self, now: float) -> float:
        """Milliseconds since the last call (0 the first time, and after a gap of more than 2 s)."""
        last, self._time = self._time, now
        if last is None:
            return 0.0
        delta = now - last
        return 0.0 if delta > 2000 else delta

    @staticmethod
    def _gen_rot_quat(av: float, axis: int, q: Quat4d) -> None:
        """The rotation of ``av`` radians about x (0), y (1) or z (2), as a quaternion."""
        q.x = q.y = q.z = 0.0
        q.w = math.cos(av / 2.0)
        b = 1.0 - q.w * q.w
        if b > 0.0:
            b = math.sqrt(b)
        else:
            return
        if av < 0.0:
            b = -b
        if axis == 0:
            q.x = b
        elif axis == 1:
            q.y = b
        else:
            q.z = b

    @staticmethod
    def _acc_key_add(a: Vector3d, da: Vector3d, drag: Vector3d, scale_vel: float) -> None:
        nda = Vector3d()
        nda.scale(scale_vel, da)  # the acceleration, scaled by the modifier keys
        nda.sub(drag)  # and enough more to counter the drag
        a.add(nda)

    def integrate_transform_changes(self, now: float | None = None) -> None:
        """Write the target's transform for this frame from the keys down and the time since the last
        frame (``now``, ms; the clock given to the constructor when None)."""
        if now is None:
            if self._clock is None:
                raise IllegalStateException("KeyNavigator.integrateTransformChanges: no time given and no clock")
            now = self._clock()
        vp_trans = Transform3D()
        self._target_tg.get_transform(vp_trans)
        vp_quat, vp_pos = Quat4d(), Vector3d()
        vp_scale = vp_trans.get(vp_quat, vp_pos)
        delta_time = self._delta_time(now) * 0.001
        mods = self._modifier_key_state
        if mods & _SHIFT and not mods & _META:
            scale_vel, scale_rot, scale_scale = 3.0, 2.0, 4.0
        elif not mods & _SHIFT and mods & _META:
            scale_vel, scale_rot, scale_scale = 0.1, 0.1, 0.1
        elif mods & _SHIFT and mods & _META:
            scale_vel, scale_rot, scale_scale = 0.3, 0.5, 0.1
        else:
            scale_vel = scale_rot = 1.0
            scale_scale = 4.0
        keys, alt = self._key_state, mods & _ALT
        a = Vector3d(0.0, 0.0, 0.0)
        if keys & _UP_ARROW and not keys & _DOWN_ARROW:
            self._acc_key_add(a, self._fwd_acc, self._fwd_drag, scale_vel)
        elif not keys & _UP_ARROW and keys & _DOWN_ARROW:
            self._acc_key_add(a, self._bwd_acc, self._bwd_drag, scale_vel)
        if alt and keys & _LEFT_ARROW and not keys & _RIGHT_ARROW:
            self._acc_key_add(a, self._left_acc, self._left_drag, scale_vel)
        elif alt and not keys & _LEFT_ARROW and keys & _RIGHT_ARROW:
            self._acc_key_add(a, self._right_acc, self._right_drag, scale_vel)
        if alt and keys & _PAGE_UP and not keys & _PAGE_DOWN:
            self._acc_key_add(a, self._up_acc, self._up_drag, scale_vel)
        elif alt and not keys & _PAGE_UP and keys & _PAGE_DOWN:
            self._acc_key_add(a, self._down_acc, self._down_drag, scale_vel)
        nav = self._nav_vec
        # drag against new or existing motion, axis by axis (Java3D's order: z, x, y)
        for axis, low_drag, high_drag in (("z", self._fwd_drag, self._bwd_drag), ("x", self._left_drag, self._right_drag),
                                          ("y", self._down_drag, self._up_drag)):
            pre = getattr(nav, axis) + getattr(a, axis) * delta_time
            if pre < 0.0:
                if pre + getattr(low_drag, axis) * delta_time < 0.0:
                    a.add(low_drag)
                else:
                    setattr(a, axis, getattr(a, axis) - pre / delta_time)
            elif pre > 0.0:
                if pre + getattr(high_drag, axis) * delta_time > 0.0:
                    a.add(high_drag)
                else:
                    setattr(a, axis, getattr(a, axis) - pre / delta_time)
        dv = Vector3d()
        dv.scale(delta_time, a)
        nav.add(dv)
        if nav.z < scale_vel * self._fwd_vmax:
            nav.z = scale_vel * self._fwd_vmax
        if nav.z > scale_vel * self._bwd_vmax:
            nav.z = scale_vel * self._bwd_vmax
        if nav.x < scale_vel * self._left_vmax:
            nav.x = scale_vel * self._left_vmax
        if nav.x > scale_vel * self._right_vmax:
            nav.x = scale_vel * self._right_vmax
        if nav.y > scale_vel * self._up_vmax:
            nav.y = scale_vel * self._up_vmax
        if nav.y < scale_vel * self._down_vmax:
            nav.y = scale_vel * self._down_vmax
        dp = Point3d()
        dp.scale(delta_time, nav)
        dp.scale(vp_scale / 1.0, dp)  # to the current avatar scale
        ud_ang = lr_ang = 0.0
        if not alt and keys & _LEFT_ARROW and not keys & _RIGHT_ARROW:
            lr_ang = self._left_rot_angle
        elif not alt and not keys & _LEFT_ARROW and keys & _RIGHT_ARROW:
            lr_ang = self._right_rot_angle
        if not alt and keys & _PAGE_UP and not keys & _PAGE_DOWN:
            ud_ang = self._up_rot_angle
        elif not alt and not keys & _PAGE_UP and keys & _PAGE_DOWN:
            ud_ang = self._down_rot_angle
        lr_ang *= scale_rot
        ud_ang *= scale_rot
        lr_ang *= delta_time
        ud_ang *= delta_time
        vp_quat.inverse()
        if lr_ang != 0.0:
            lr_quat = Quat4d()
            self._gen_rot_quat(lr_ang, 1, lr_quat)
            vp_quat.mul(lr_quat, vp_quat)
        if ud_ang != 0.0:
            ud_quat = Quat4d()
            self._gen_rot_quat(ud_ang, 0, ud_quat)
            vp_quat.mul(ud_quat, vp_quat)
        vp_quat.inverse()
        vp_quat.normalize()
        mat = Matrix4d()
        mat.set(vp_quat)
        mat.transform(dp)
        if keys & _PLUS_SIGN:
            vp_scale *= 1.0 + scale_scale * delta_time
            if vp_scale > 10e14:
                vp_scale = 1.0
        elif keys & _MINUS_SIGN:
            vp_scale /= 1.0 + scale_scale * delta_time
            if vp_scale < 10e-14:
                vp_scale = 1.0
        vp_pos.add(dp)
        if keys & _HOME_NOMINAL:
            nav.x = nav.y = nav.z = 0.0
            vp_scale = self._nominal.get(vp_quat, vp_pos)
        vp_trans.set(vp_quat, vp_pos, vp_scale)
        self._target_tg.set_transform(vp_trans)

    def process_key_event(self, key_event: KeyEvent) -> None:
        """Take a KEY_PRESSED or KEY_RELEASED event into the key state."""
        code, char = key_event.get_key_code(), key_event.get_key_char()
        if key_event.get_id() == AWTEvent.KEY_RELEASED:
            if char == "+":
                self._key_state &= ~_PLUS_SIGN
            elif code in _KEYS:
                self._key_state &= ~_KEYS[code]
            elif char == "-":
                self._key_state &= ~_MINUS_SIGN
        elif key_event.get_id() == AWTEvent.KEY_PRESSED:
            if char == "+":
                self._key_state |= _PLUS_SIGN
            if code in _KEYS:
                self._key_state |= _KEYS[code]
            elif char == "-":
                self._key_state |= _MINUS_SIGN
        for down, bit in ((key_event.is_shift_down(), _SHIFT), (key_event.is_meta_down(), _META),
                          (key_event.is_alt_down(), _ALT)):
            if down:
                self._modifier_key_state |= bit
            else:
                self._modifier_key_state &= ~bit


class KeyNavigatorBehavior(Behavior):
    """Java3D ``KeyNavigatorBehavior(targetTG)`` / ``(c, targetTG)``: the KeyNavigator driven by key
    events each frame (give it scheduling bounds).  With a component ``c`` (Java3D's listener form:
    a Canvas3D, or None and ``addListener`` later) it takes only the key events whose source it is."""

    def __init__(self, *args) -> None:
        super().__init__()
        if len(args) == 1:
            (target,), self._listener, self._components = args, False, []
        elif len(args) == 2:
            component, target = args
            self._listener, self._components = True, [] if component is None else [component]
        else:
            raise TypeError(f"KeyNavigatorBehavior takes (targetTG) or (c, targetTG), got {args!r}")
        self._navigator = KeyNavigator(target, clock=self._frame_time)
        self._event_key = None
        self._condition_made = None

    def _frame_time(self) -> float:
        scheduler = self._scheduler
        if scheduler is None:
            raise IllegalStateException(f"{describe(self)}: not live (no clock)")
        return scheduler.time

    def add_listener(self, c) -> None:
        """Take the key events of component ``c`` too (only when made with a component)."""
        if not self._listener:
            raise IllegalStateException(f"{describe(self)}: addListener needs a behavior made with a component "
                                        "(KeyNavigatorBehavior(c, targetTG))")
        if c is None:
            raise TypeError(f"{describe(self)}: addListener takes a component, got None")
        if not any(c is k for k in self._components):
            self._components.append(c)

    def initialize(self) -> None:
        self._condition_made = WakeupOr([WakeupOnAWTEvent(AWTEvent.KEY_PRESSED),
                                         WakeupOnAWTEvent(AWTEvent.KEY_RELEASED), WakeupOnElapsedFrames(0)])
        self.wakeup_on(self._condition_made)

    def process_stimulus(self, criteria) -> None:
        saw_frame = False
        for criterion in criteria:
            if isinstance(criterion, WakeupOnAWTEvent):
                for event in criterion.get_awt_event():
                    if not isinstance(event, KeyEvent):
                        continue
                    if self._listener and not any(event.get_source() is c for c in self._components):
                        continue
                    self._event_key = event
                    if event.get_id() in (AWTEvent.KEY_PRESSED, AWTEvent.KEY_RELEASED):
                        self._navigator.process_key_event(event)
            elif isinstance(criterion, WakeupOnElapsedFrames) and self._event_key is not None:
                saw_frame = True
        if saw_frame:
            self._navigator.integrate_transform_changes(self._frame_time())
        self.wakeup_on(self._condition_made)
