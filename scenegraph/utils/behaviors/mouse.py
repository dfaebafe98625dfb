"""Java3D's ``com.sun.j3d.utils.behaviors.mouse``: MouseRotate, MouseTranslate, MouseZoom, MouseWheelZoom.

Each moves a TransformGroup from mouse input the way Java3D's does (``MouseBehavior`` and its
subclasses, ported step for step): the defaults (rotation 0.03 rad per pixel, translation 0.02 and zoom
0.04 units per pixel, 0.1 units per wheel click), the buttons (MouseRotate: a left drag, neither Alt nor
Meta down; MouseTranslate: Meta down, i.e. a right drag; MouseZoom: Alt down and not Meta, i.e. a middle
drag), the first drag after the transform group is set being only remembered (``reset``), the
``INVERT_INPUT`` flag (negated factors, the change multiplied on the right: for a view platform's group),
``MANUAL_WAKEUP``, ``transformChanged`` and ``MouseBehaviorCallback``.

The events are :class:`~scenegraph.behaviors.awt.MouseEvent` objects posted to the universe
(``VirtualUniverse.post_awt_event``: what a window does with its input, or a test).  As in Java3D, a
behavior made without a component waits on ``WakeupOnAWTEvent`` for MOUSE_DRAGGED, MOUSE_PRESSED,
MOUSE_RELEASED and MOUSE_WHEEL and handles the last event of each criterion that triggered in a frame; one
made with a component (the ``(c, ...)`` constructors, ``addListener(c)``: Java3D's listener mode) takes
the events whose source is one of its components, every one in the order they came, consecutive drags
(or wheel turns, for MouseWheelZoom) consolidated into the last.
"""

from __future__ import annotations

from ...behaviors.awt import AWTEvent, MouseEvent, WakeupOnAWTEvent
from ...behaviors.behavior import Behavior
from ...behaviors.wakeup import WakeupOr
from ...core.scene_graph_object import describe
from ...exceptions import IllegalStateException
from ...math.transform3d import Transform3D
from ...math.vecmath import Matrix4d, Vector3d
from ...nodes.transform_group import TransformGroup

__all__ = ["MouseBehavior", "MouseBehaviorCallback", "MouseRotate", "MouseTranslate", "MouseZoom", "MouseWheelZoom"]

_IDS = (AWTEvent.MOUSE_DRAGGED, AWTEvent.MOUSE_PRESSED, AWTEvent.MOUSE_RELEASED, AWTEvent.MOUSE_WHEEL)
_LISTENED = AWTEvent.MOUSE_EVENT_MASK | AWTEvent.MOUSE_MOTION_EVENT_MASK | AWTEvent.MOUSE_WHEEL_EVENT_MASK


class MouseBehaviorCallback:
    """Java3D ``MouseBehaviorCallback``: ``transformChanged(type, transform)`` after each change."""

    ROTATE, TRANSLATE, ZOOM = 0, 1, 2

    def transform_changed(self, type: int, transform: Transform3D) -> None:  # noqa: A002 - Java's name
        """Called with ROTATE, TRANSLATE or ZOOM and the transform just set (override it)."""

    def transformChanged(self, type: int, transform: Transform3D) -> None:  # noqa: A002,N802
        self.transform_changed(type, transform)


class MouseBehavior(Behavior):
    """Java3D ``MouseBehavior``: the state and the event handling the mouse manipulators share (abstract).

    Constructors, as Java3D's: ``()``; ``(flags)``; ``(transformGroup)``; ``(c)``, ``(c, transformGroup)``,
    ``(c, flags)`` with ``c`` a component (a Canvas3D, or None: add components later with
    ``addListener``), for listener mode (module doc).
    """

    MANUAL_WAKEUP = 0x1
    INVERT_INPUT = 0x2

    def __init__(self, *args) -> None:
        super().__init__()
        self._listener = False
        self._components: list = []
        self.flags = 0
        self.transform_group = None
        if len(args) == 1 and isinstance(args[0], TransformGroup):
            self.transform_group = args[0]
        elif len(args) == 1 and isinstance(args[0], int) and not isinstance(args[0], bool):
            self.flags = args[0]
        elif len(args) in (1, 2) and not isinstance(args[0], (int, float, str, bytes, TransformGroup)):
            self._listener = True
            if args[0] is not None:
                self._components.append(args[0])
            if len(args) == 2:
                if isinstance(args[1], TransformGroup):
                    self.transform_group = args[1]
                elif isinstance(args[1], int) and not isinstance(args[1], bool):
                    self.flags = args[1]
                else:
                    raise TypeError(f"{type(self).__name__}(c, ...): the second argument must be a TransformGroup "
                                    f"or int flags, got {args[1]!r}")
        elif args:
            raise TypeError(f"{type(self).__name__} takes (), (flags), (transformGroup), (c), (c, transformGroup) "
                            f"or (c, flags); got {args!r}")
        self.curr_xform = Transform3D()
        self.transform_x = Transform3D()
        self.transform_y = Transform3D()
        self.x = self.y = self.x_last = self.y_last = 0
        self.button_press = False
        self.reset = True
        self.invert = False
        self.wake_up = False
        self.mouse_criterion = None
        self._callback: MouseBehaviorCallback | None = None

    # -- Java3D's API ---------------------------------------------------------------------------
    def set_transform_group(self, transform_group: TransformGroup | None) -> None:
        """Work on ``transform_group`` from now on (the next drag is only remembered, as Java3D does)."""
        if transform_group is not None and not isinstance(transform_group, TransformGroup):
            raise TypeError(f"{describe(self)}: setTransformGroup takes a TransformGroup, got {transform_group!r}")
        self.transform_group = transform_group
        self.curr_xform, self.transform_x, self.transform_y = Transform3D(), Transform3D(), Transform3D()
        self.reset = True

    def get_transform_group(self) -> TransformGroup | None:
        return self.transform_group

    def initialize(self) -> None:
        if self._listener:
            criteria = [WakeupOnAWTEvent(event_mask=_LISTENED)]
        else:
            criteria = [WakeupOnAWTEvent(awt_id=awt_id) for awt_id in _IDS]
        self.mouse_criterion = WakeupOr(criteria)
        self.wakeup_on(self.mouse_criterion)
        self.x = self.y = self.x_last = self.y_last = 0

    def wakeup(self) -> None:
        """With MANUAL_WAKEUP: let the next drags act (until the button is released)."""
        self.wake_up = True

    def process_mouse_event(self, evt: MouseEvent) -> None:
        """Track the button: pressed, released (which also ends a manual wakeup)."""
        if evt.get_id() == AWTEvent.MOUSE_PRESSED:
            self.button_press = True
            return
        if evt.get_id() == AWTEvent.MOUSE_RELEASED:
            self.button_press = False
            self.wake_up = False

    def add_listener(self, c) -> None:
        """Take the events of component ``c`` too (listener mode only: IllegalStateException otherwise)."""
        if not self._listener:
            raise IllegalStateException(f"{describe(self)}: addListener needs a behavior made with a component "
                                        "(the (c, ...) constructors)")
        if c is None:
            raise TypeError(f"{describe(self)}: addListener takes a component, got None")
        if not any(c is k for k in self._components):
            self._components.append(c)

    def setup_callback(self, callback: MouseBehaviorCallback | None) -> None:
        """Call ``callback.transformChanged(type, transform)`` after every change."""
        self._callback = callback

    def transform_changed(self, transform: Transform3D) -> None:
        """Called after every change with the transform just set (override it; does nothing)."""

    # -- the events ---------------------------------------------------------------------------
    _CONSOLIDATED = AWTEvent.MOUSE_DRAGGED

    def process_stimulus(self, criteria) -> None:
        for wakeup in criteria:
            if not isinstance(wakeup, WakeupOnAWTEvent):
                continue
            events = wakeup.get_awt_event()
            if not self._listener:
                if events:
                    self._process(events[-1])
                continue
            queue = [e for e in events if e.get_id() in _IDS and any(e.get_source() is c for c in self._components)]
            k = 0
            while k < len(queue):
                evt = queue[k]
                k += 1
                while evt.get_id() == self._CONSOLIDATED and k < len(queue) and queue[k].get_id() == self._CONSOLIDATED:
                    evt = queue[k]
                    k += 1
                self._process(evt)
        self.wakeup_on(self.mouse_criterion)

    def _process(self, evt) -> None:
        if not isinstance(evt, MouseEvent):
            raise TypeError(f"{describe(self)}: a mouse behavior got {evt!r}, not a MouseEvent")
        self.do_process(evt)

    def _acting(self) -> bool:
        manual = self.flags & self.MANUAL_WAKEUP
        return (self.button_press and not manual) or (self.wake_up and bool(manual))

    def _drag(self, evt, kind: int) -> None:
        """The drag handling the three manipulators share: the delta since the last event, then
        :meth:`_apply` unless this drag only resets the last position."""
        self.x, self.y = evt.get_x(), evt.get_y()
        dx, dy = self.x - self.x_last, self.y - self.y_last
        if not self.reset and self._accepts(dx, dy):
            self._need_group()
            self.curr_xform = self.transform_group.get_transform(self.curr_xform)
            self._apply(dx, dy)
            self.transform_group.set_transform(self.curr_xform)
            self.transform_changed(self.curr_xform)
            if self._callback is not None:
                self._callback.transformChanged(kind, self.curr_xform)
        else:
            self.reset = False
        self.x_last, self.y_last = self.x, self.y

    def _accepts(self, dx: int, dy: int) -> bool:
        return True

    def _need_group(self) -> None:
        if self.transform_group is None:  # (Java3D: a NullPointerException)
            raise IllegalStateException(f"{describe(self)}: no TransformGroup to move: give one to the "
                                        "constructor or to setTransformGroup")

    def _multiply(self, change: Transform3D) -> None:
        if self.invert:
            self.curr_xform.mul(self.curr_xform, change)
        else:
            self.curr_xform.mul(change, self.curr_xform)


class _XYFactors(MouseBehavior):
    """The x and y movement multipliers MouseRotate and MouseTranslate share (``_FACTOR`` each to start),
    negated by INVERT_INPUT when the behavior initializes, as Java3D's do."""

    _FACTOR = 0.0

    def __init__(self, *args) -> None:
        super().__init__(*args)
        self.x_factor = self.y_factor = self._FACTOR

    def initialize(self) -> None:
        super().initialize()
        if self.flags & self.INVERT_INPUT:
            self.invert = True
            self.x_factor *= -1
            self.y_factor *= -1

    def get_x_factor(self) -> float:
        return self.x_factor

    def get_y_factor(self) -> float:
        return self.y_factor

    def set_factor(self, factor: float, y_factor: float | None = None) -> None:
        """``setFactor(factor)`` (both) or ``setFactor(xFactor, yFactor)``."""
        self.x_factor = float(factor)
        self.y_factor = float(factor if y_factor is None else y_factor)


class MouseRotate(_XYFactors):
    """Java3D ``MouseRotate``: a left drag turns the group about its own origin (dy about x, dx about y,
    ``x_factor = y_factor = 0.03`` rad per pixel), its translation kept."""

    _FACTOR = 0.03

    def __init__(self, *args) -> None:
        super().__init__(*args)
        self.x_angle = self.y_angle = 0.0

    def initialize(self) -> None:
        super().initialize()
        self.x_angle = self.y_angle = 0.0

    def do_process(self, evt: MouseEvent) -> None:
        self.process_mouse_event(evt)
        if not self._acting():
            return
        if evt.get_id() == AWTEvent.MOUSE_DRAGGED and not evt.is_meta_down() and not evt.is_alt_down():
            self._drag(evt, MouseBehaviorCallback.ROTATE)
        elif evt.get_id() == AWTEvent.MOUSE_PRESSED:
            self.x_last, self.y_last = evt.get_x(), evt.get_y()

    def _apply(self, dx: int, dy: int) -> None:
        self.x_angle = dy * self.y_factor
        self.y_angle = dx * self.x_factor
        self.transform_x.rot_x(self.x_angle)
        self.transform_y.rot_y(self.y_angle)
        mat = Matrix4d()
        self.curr_xform.get(mat)  # the old matrix: its translation goes back after the turn
        self.curr_xform.set_translation(Vector3d(0.0, 0.0, 0.0))
        if self.invert:
            self.curr_xform.mul(self.curr_xform, self.transform_x)
            self.curr_xform.mul(self.curr_xform, self.transform_y)
        else:
            self.curr_xform.mul(self.transform_x, self.curr_xform)
            self.curr_xform.mul(self.transform_y, self.curr_xform)
        self.curr_xform.set_translation(Vector3d(mat.m03, mat.m13, mat.m23))


class MouseTranslate(_XYFactors):
    """Java3D ``MouseTranslate``: a right drag (Meta down, Alt not) moves the group by
    ``(dx * x_factor, -dy * y_factor, 0)``, 0.02 units per pixel; a jump of 50 pixels or more is only
    remembered."""

    _FACTOR = 0.02

    def __init__(self, *args) -> None:
        super().__init__(*args)
        self.translation = Vector3d()

    def do_process(self, evt: MouseEvent) -> None:
        self.process_mouse_event(evt)
        if not self._acting():
            return
        if evt.get_id() == AWTEvent.MOUSE_DRAGGED and not evt.is_alt_down() and evt.is_meta_down():
            self._drag(evt, MouseBehaviorCallback.TRANSLATE)
        elif evt.get_id() == AWTEvent.MOUSE_PRESSED:
            self.x_last, self.y_last = evt.get_x(), evt.get_y()

    def _accepts(self, dx: int, dy: int) -> bool:
        return abs(dy) < 50 and abs(dx) < 50

    def _apply(self, dx: int, dy: int) -> None:
        self.translation.x = dx * self.x_factor
        self.translation.y = -dy * self.y_factor
        self.transform_x.set(self.translation)
        self._multiply(self.transform_x)


class MouseZoom(MouseBehavior):
    """Java3D ``MouseZoom``: a middle drag (Alt down, Meta not) moves the group along z by
    ``dy * z_factor``, 0.04 units per pixel."""

    def __init__(self, *args) -> None:
        super().__init__(*args)
        self.z_factor = 0.04
        self.translation = Vector3d()

    def initialize(self) -> None:
        super().initialize()
        if self.flags & self.INVERT_INPUT:
            self.z_factor *= -1
            self.invert = True

    def get_factor(self) -> float:
        return self.z_factor

    def set_factor(self, factor: float) -> None:
        self.z_factor = float(factor)

    def do_process(self, evt: MouseEvent) -> None:
        self.process_mouse_event(evt)
        if not self._acting():
            return
        if evt.get_id() == AWTEvent.MOUSE_DRAGGED and evt.is_alt_down() and not evt.is_meta_down():
            self._drag(evt, MouseBehaviorCallback.ZOOM)
        elif evt.get_id() == AWTEvent.MOUSE_PRESSED:
            self.x_last, self.y_last = evt.get_x(), evt.get_y()

    def _apply(self, dx: int, dy: int) -> None:
        self.translation.z = dy * self.z_factor
        self.transform_x.set(self.translation)
        self._multiply(self.transform_x)


class MouseWheelZoom(MouseBehavior):
    """Java3D ``MouseWheelZoom`` (1.3.2): each wheel event moves the group along z by
    ``unitsToScroll * z_factor`` (0.1), unit scrolling only; the first event after the group is set is
    only remembered."""

    _CONSOLIDATED = AWTEvent.MOUSE_WHEEL

    def __init__(self, *args) -> None:
        super().__init__(*args)
        self.z_factor = 0.1
        self.translation = Vector3d()

    def initialize(self) -> None:
        super().initialize()
        if self.flags & self.INVERT_INPUT:
            self.z_factor *= -1
            self.invert = True

    def get_factor(self) -> float:
        return self.z_factor

    def set_factor(self, factor: float) -> None:
        self.z_factor = float(factor)

    def do_process(self, evt: MouseEvent) -> None:
        self.process_mouse_event(evt)
        if evt.get_id() != AWTEvent.MOUSE_WHEEL:
            return
        units = 0
        if getattr(evt, "get_scroll_type", None) is not None and evt.get_scroll_type() == 0:  # WHEEL_UNIT_SCROLL
            units = evt.get_units_to_scroll()
        if self.reset:
            self.reset = False
            return
        self._need_group()
        self.curr_xform = self.transform_group.get_transform(self.curr_xform)
        self.translation.z = units * self.z_factor
        self.transform_x.set(self.translation)
        self._multiply(self.transform_x)
        self.transform_group.set_transform(self.curr_xform)
        self.transform_changed(self.curr_xform)
        if self._callback is not None:
            self._callback.transformChanged(MouseBehaviorCallback.ZOOM, self.curr_xform)
