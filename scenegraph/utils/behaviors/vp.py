"""Java3D's ``com.sun.j3d.utils.behaviors.vp``: ViewPlatformBehavior, ViewPlatformAWTBehavior, OrbitBehavior.

A ViewPlatformBehavior moves a ViewingPlatform's view platform transform; it is installed with
``ViewingPlatform.setViewPlatformBehavior`` (which puts it in a BranchGroup of the platform and calls
``setViewingPlatform``), and like every behavior it needs scheduling bounds.

ViewPlatformAWTBehavior takes the AWT events of its canvases (the Canvas3D given to the constructor, or
those of the platform's first Viewer): the :class:`~scenegraph.behaviors.awt.AWTEvent` objects posted to
the universe (``VirtualUniverse.post_awt_event``) whose source is one of them, of the kinds its listener
flags name.  As in Java3D, events are queued as they come; the behavior then wakes every frame while
there are events or motion, hands the queued events to ``processAWTEvents`` in the order they came, and
calls ``integrateTransforms`` when they left it in motion (Java3D's post-then-frame wakeups: the first
events of a gesture take effect one frame after they arrive).

OrbitBehavior (ported step for step from Java3D's) rotates the view about a center with the left
button (0.01 rad per pixel), translates with the right (0.01 units per pixel) and zooms with the middle
button (0.01 units per pixel, up is closer) or the wheel (50 per click), with Java3D's flags, factors,
``setRotationCenter``, ``setMinRadius`` and reverse/disable/proportional settings.
"""

from __future__ import annotations

from ...behaviors.awt import AWTEvent, MouseEvent, MouseWheelEvent, WakeupOnAWTEvent
from ...behaviors.behavior import Behavior
from ...behaviors.wakeup import WakeupOnElapsedFrames, WakeupOr
from ...core.scene_graph_object import describe
from ...exceptions import IllegalArgumentException, IllegalStateException
from ...math.transform3d import Transform3D
from ...math.vecmath import Matrix3d, Point3d, Vector3d

__all__ = ["ViewPlatformBehavior", "ViewPlatformAWTBehavior", "OrbitBehavior"]


class ViewPlatformBehavior(Behavior):
    """Java3D ``ViewPlatformBehavior`` (abstract): a behavior moving a ViewingPlatform's transform.

    ``target_tg`` is the platform's ``getViewPlatformTransform()`` once ``setViewingPlatform`` is called;
    ``setHomeTransform`` / ``goHome`` keep and restore a transform of it.
    """

    def __init__(self) -> None:
        super().__init__()
        self.vp = None
        self.target_tg = None
        self.home_transform: Transform3D | None = None

    def set_viewing_platform(self, vp) -> None:
        """Called by ``ViewingPlatform.setViewPlatformBehavior`` (applications should not call it)."""
        self.vp = vp
        self.target_tg = vp.get_view_platform_transform() if vp is not None else None

    def get_viewing_platform(self):
        return self.vp

    def set_home_transform(self, home: Transform3D | None) -> None:
        """The transform :meth:`go_home` restores (a copy; None: none)."""
        self.home_transform = None if home is None else Transform3D(home)

    def get_home_transform(self, home: Transform3D) -> None:
        """Copy the home transform into ``home`` (which is left as it is when there is none)."""
        if self.home_transform is not None:
            home.set(self.home_transform)

    def go_home(self) -> None:
        """Set the view platform transform to the home transform, when both exist."""
        if self.target_tg is not None and self.home_transform is not None:
            self.target_tg.set_transform(self.home_transform)


class ViewPlatformAWTBehavior(ViewPlatformBehavior):
    """Java3D ``ViewPlatformAWTBehavior`` (abstract): queued AWT events, ``processAWTEvents`` and
    ``integrateTransforms`` once per frame while in motion (module doc).

    Constructors: ``()``, ``(listenerFlags)``, ``(c, listenerFlags)`` with ``c`` a Canvas3D.
    """

    POST_ID = 9998
    MOUSE_LISTENER = 0x01
    MOUSE_MOTION_LISTENER = 0x02
    KEY_LISTENER = 0x04
    MOUSE_WHEEL_LISTENER = 0x08

    _KINDS = {
        MOUSE_LISTENER: (AWTEvent.MOUSE_CLICKED, AWTEvent.MOUSE_ENTERED, AWTEvent.MOUSE_EXITED,
                         AWTEvent.MOUSE_PRESSED, AWTEvent.MOUSE_RELEASED),
        MOUSE_MOTION_LISTENER: (AWTEvent.MOUSE_DRAGGED, AWTEvent.MOUSE_MOVED),
        KEY_LISTENER: (AWTEvent.KEY_PRESSED, AWTEvent.KEY_RELEASED, AWTEvent.KEY_TYPED),
        MOUSE_WHEEL_LISTENER: (AWTEvent.MOUSE_WHEEL,),
    }

    def __init__(self, *args) -> None:
        super().__init__()
        self.target_transform = Transform3D()
        self.motion = False
        self.canvases: list | None = None
        self._queue: list = []
        self._listener_flags = 0
        if len(args) == 1:
            self.set_listener_flags(args[0])
        elif len(args) == 2:
            canvas, flags = args
            if canvas is None:  # (Java3D: a NullPointerException)
                raise TypeError(f"{type(self).__name__}(c, flags): the Canvas3D c is None")
            self.canvases = [canvas]
            self.set_listener_flags(flags)
        elif args:
            raise TypeError(f"{type(self).__name__} takes (), (listenerFlags) or (c, listenerFlags); got {args!r}")
        self._events_wakeup = None
        self._frame_wakeup = None

    def set_listener_flags(self, listener_flags: int) -> None:
        if isinstance(listener_flags, bool) or not isinstance(listener_flags, int):
            raise TypeError(f"{type(self).__name__}: listener flags must be an int, got {listener_flags!r}")
        self._listener_flags = listener_flags

    def _listened(self) -> set:
        return {awt_id for flag, ids in self._KINDS.items() if self._listener_flags & flag for awt_id in ids}

    def initialize(self) -> None:
        self._events_wakeup = WakeupOnAWTEvent(event_mask=AWTEvent.MOUSE_EVENT_MASK | AWTEvent.MOUSE_MOTION_EVENT_MASK
                                               | AWTEvent.MOUSE_WHEEL_EVENT_MASK | AWTEvent.KEY_EVENT_MASK)
        self._frame_wakeup = WakeupOnElapsedFrames(0)
        self._queue = []
        self.wakeup_on(self._events_wakeup)

    def process_stimulus(self, criteria) -> None:
        had_events = False
        framed = False
        for wakeup in criteria:
            if wakeup is self._events_wakeup:
                had_events = self._queue_events(wakeup.get_awt_event()) or had_events
            elif isinstance(wakeup, WakeupOnElapsedFrames):
                framed = True
        if framed:
            events, self._queue = self._queue, []
            self.process_awt_events(events)
            if self.motion:
                self.integrate_transforms()
        if self.motion or had_events:
            self.wakeup_on(WakeupOr([self._events_wakeup, self._frame_wakeup]))
        else:
            self.wakeup_on(self._events_wakeup)

    def _queue_events(self, events) -> bool:
        """Queue the events of this behavior's canvases and listener kinds (Java3D's listeners)."""
        if not self.get_enable() or not self.canvases:
            return False
        listened, added = self._listened(), False
        for event in events:
            if event.get_id() in listened and any(event.get_source() is c for c in self.canvases):
                self._queue.append(event)
                added = True
        return added

    def set_viewing_platform(self, vp) -> None:
        super().set_viewing_platform(vp)
        if vp is None:
            return
        viewers = vp.get_viewers()
        if viewers and viewers[0] is not None:
            self.canvases = list(viewers[0].get_canvas3ds())
        if not self.canvases or self.canvases[0] is None:
            raise IllegalStateException(f"{describe(self)}: setViewingPlatform: No canvases available")

    def process_awt_events(self, events: list) -> None:
        """Handle the events queued since the last frame, in the order they came (subclasses define it)."""
        raise NotImplementedError(f"{type(self).__name__} must define processAWTEvents(events)")

    def integrate_transforms(self) -> None:
        """Compute and set the new view platform transform (subclasses define it)."""
        raise NotImplementedError(f"{type(self).__name__} must define integrateTransforms()")

    def queue_awt_event(self, e) -> None:
        """Queue ``e`` for the next frame (Java3D: what the listeners do with each event)."""
        if not isinstance(e, AWTEvent):
            raise TypeError(f"{describe(self)}: queueAWTEvent takes an AWTEvent, got {e!r}")
        self._queue.append(e)


_NOMINAL_ZOOM_FACTOR = 0.01
_NOMINAL_PZOOM_FACTOR = 1.0
_NOMINAL_ROT_FACTOR = 0.01
_NOMINAL_TRANS_FACTOR = 0.01
_ROTATE, _TRANSLATE, _ZOOM = 0, 1, 2


class OrbitBehavior(ViewPlatformAWTBehavior):
    """Java3D ``OrbitBehavior``: ``()``, ``(c)``, ``(c, flags)`` with ``c`` a Canvas3D (module doc).

    Install it with ``ViewingPlatform.setViewPlatformBehavior(orbit)`` and give it scheduling bounds.
    """

    REVERSE_ROTATE = 0x010
    REVERSE_TRANSLATE = 0x020
    REVERSE_ZOOM = 0x040
    REVERSE_ALL = REVERSE_ROTATE | REVERSE_TRANSLATE | REVERSE_ZOOM
    STOP_ZOOM = 0x100
    DISABLE_ROTATE = 0x200
    DISABLE_TRANSLATE = 0x400
    DISABLE_ZOOM = 0x800
    PROPORTIONAL_ZOOM = 0x1000

    def __init__(self, c=None, flags: int = 0) -> None:
        listeners = self.MOUSE_LISTENER | self.MOUSE_MOTION_LISTENER | self.MOUSE_WHEEL_LISTENER
        if isinstance(flags, bool) or not isinstance(flags, int):
            raise TypeError(f"OrbitBehavior: flags must be an int, got {flags!r}")
        if c is None:
            if flags:
                raise TypeError("OrbitBehavior(c, flags): the Canvas3D c is None")
            super().__init__(listeners)
        else:
            super().__init__(c, listeners | flags)
        self._velocity_transform = Transform3D()
        self._longditude_transform = Transform3D()
        self._latitude_transform = Transform3D()
        self._rotate_transform = Transform3D()
        self._temp1, self._temp2 = Transform3D(), Transform3D()
        self._translation = Transform3D()
        self._trans_vector = Vector3d()
        self._distance_vector = Vector3d()
        self._center_vector = Vector3d()
        self._invert_center_vector = Vector3d()
        self._longditude = self._latitude = 0.0
        self._start_distance_from_center = self._distance_from_center = 20.0
        self._rotation_center = Point3d()
        self._rot_matrix = Matrix3d()
        self._current_xfm = Transform3D()
        self._mouse_x = self._mouse_y = 0
        self._rot_x_factor = self._rot_y_factor = 1.0
        self._trans_x_factor = self._trans_y_factor = 1.0
        self._zoom_factor = 1.0
        self._xtrans = self._ytrans = self._ztrans = 0.0
        self._zoom_enabled = not flags & self.DISABLE_ZOOM
        self._rotate_enabled = not flags & self.DISABLE_ROTATE
        self._translate_enabled = not flags & self.DISABLE_TRANSLATE
        self._reverse_rotate = bool(flags & self.REVERSE_ROTATE)
        self._reverse_trans = bool(flags & self.REVERSE_TRANSLATE)
        self._reverse_zoom = bool(flags & self.REVERSE_ZOOM)
        self._stop_zoom = bool(flags & self.STOP_ZOOM)
        self._proportional_zoom = bool(flags & self.PROPORTIONAL_ZOOM)
        self._min_radius = 0.0
        self._left_button, self._right_button, self._middle_button = _ROTATE, _TRANSLATE, _ZOOM
        self._wheel_zoom_factor = 50.0  # (a Java float: 50.0f is exact)
        self._rot_x_mul = _NOMINAL_ROT_FACTOR * self._rot_x_factor
        self._rot_y_mul = _NOMINAL_ROT_FACTOR * self._rot_y_factor
        self._trans_x_mul = _NOMINAL_TRANS_FACTOR * self._trans_x_factor
        self._trans_y_mul = _NOMINAL_TRANS_FACTOR * self._trans_y_factor
        nominal = _NOMINAL_PZOOM_FACTOR if self._proportional_zoom else _NOMINAL_ZOOM_FACTOR
        self._zoom_mul = nominal * self._zoom_factor

    # -- events ---------------------------------------------------------------------------------
    def process_awt_events(self, events: list) -> None:
        self.motion = False
        for event in events:
            if isinstance(event, MouseEvent):
                self.process_mouse_event(event)

    def process_mouse_event(self, evt: MouseEvent) -> None:
        awt_id = evt.get_id()
        if awt_id == AWTEvent.MOUSE_PRESSED:
            self._mouse_x, self._mouse_y = evt.get_x(), evt.get_y()
            self.motion = True
        elif awt_id == AWTEvent.MOUSE_DRAGGED:
            xchange = evt.get_x() - self._mouse_x
            ychange = evt.get_y() - self._mouse_y
            if self._rotate(evt):
                if self._reverse_rotate:
                    self._longditude -= xchange * self._rot_x_mul
                    self._latitude -= ychange * self._rot_y_mul
                else:
                    self._longditude += xchange * self._rot_x_mul
                    self._latitude += ychange * self._rot_y_mul
            elif self._translate(evt):
                if self._reverse_trans:
                    self._xtrans -= xchange * self._trans_x_mul
                    self._ytrans += ychange * self._trans_y_mul
                else:
                    self._xtrans += xchange * self._trans_x_mul
                    self._ytrans -= ychange * self._trans_y_mul
            elif self._zoom(evt):
                self._do_zoom_operations(ychange)
            self._mouse_x, self._mouse_y = evt.get_x(), evt.get_y()
            self.motion = True
        elif awt_id == AWTEvent.MOUSE_WHEEL and self._zoom(evt) and isinstance(evt, MouseWheelEvent):
            self._do_zoom_operations(int(evt.get_wheel_rotation() * self._wheel_zoom_factor))
            self.motion = True

    def _do_zoom_operations(self, ychange: int) -> None:
        d, mul, r = self._distance_from_center, self._zoom_mul, self._min_radius
        if self._proportional_zoom:
            step = mul * ychange * d / 100.0
            if self._reverse_zoom:
                self._distance_from_center = d - step if (d - step) > r else r
            else:
                self._distance_from_center = d + step if (d + step) > r else r
        elif self._stop_zoom:
            if self._reverse_zoom:
                self._distance_from_center = d - ychange * mul if (d - ychange * mul) > r else r
            else:
                self._distance_from_center = d + ychange * mul if (d + ychange * mul) > r else r
        elif self._reverse_zoom:
            self._distance_from_center = d - ychange * mul
        else:
            self._distance_from_center = d + ychange * mul

    def _button(self, evt, action: int) -> bool:
        alt, meta = evt.is_alt_down(), evt.is_meta_down()
        return ((self._left_button == action and not alt and not meta)
                or (self._middle_button == action and alt and not meta)
                or (self._right_button == action and not alt and meta))

    def _rotate(self, evt) -> bool:
        return self._rotate_enabled and self._button(evt, _ROTATE)

    def _zoom(self, evt) -> bool:
        return self._zoom_enabled and (isinstance(evt, MouseWheelEvent) or self._button(evt, _ZOOM))

    def _translate(self, evt) -> bool:
        return self._translate_enabled and self._button(evt, _TRANSLATE)

    # -- the transform --------------------------------------------------------------------------
    def set_viewing_platform(self, vp) -> None:
        super().set_viewing_platform(vp)
        if vp is not None:
            self._reset_view()
            self.integrate_transforms()

    def _reset_view(self) -> None:
        """The orientation and distance of this behavior from the view platform transform as it is."""
        center_to_view = Vector3d()
        self.target_tg.get_transform(self.target_transform)
        self.target_transform.get(self._rot_matrix, self._trans_vector)
        center_to_view.sub(self._trans_vector, self._rotation_center)
        self._distance_from_center = center_to_view.length()
        self._start_distance_from_center = self._distance_from_center
        self.target_transform.get(self._rot_matrix)
        self._rotate_transform.set(self._rot_matrix)
        self._temp1.set(center_to_view)  # the initial x/y/z offset
        self._rotate_transform.invert()
        self._rotate_transform.mul(self._temp1)
        self._rotate_transform.get(center_to_view)
        self._xtrans, self._ytrans, self._ztrans = center_to_view.x, center_to_view.y, center_to_view.z
        self._rotate_transform.set(self._rot_matrix)

    def integrate_transforms(self) -> None:
        self.target_tg.get_transform(self._current_xfm)
        if not self.target_transform.equals(self._current_xfm):  # changed by someone else: start from it
            self._reset_view()
        self._longditude_transform.rot_y(self._longditude)
        self._latitude_transform.rot_x(self._latitude)
        self._rotate_transform.mul(self._rotate_transform, self._latitude_transform)
        self._rotate_transform.mul(self._rotate_transform, self._longditude_transform)
        self._distance_vector.z = self._distance_from_center - self._start_distance_from_center
        self._temp1.set(self._distance_vector)
        self._temp1.mul(self._rotate_transform, self._temp1)
        center = self._rotation_center
        self._trans_vector.x = center.x + self._xtrans
        self._trans_vector.y = center.y + self._ytrans
        self._trans_vector.z = center.z + self._ztrans
        self._translation.set(self._trans_vector)
        self.target_transform.mul(self._temp1, self._translation)
        self._temp1.set(self._center_vector)  # about the rotation center
        self._temp1.mul(self.target_transform)
        inv = self._invert_center_vector
        inv.x, inv.y, inv.z = -self._center_vector.x, -self._center_vector.y, -self._center_vector.z
        self._temp2.set(inv)
        self.target_transform.mul(self._temp1, self._temp2)
        self.target_tg.set_transform(self.target_transform)
        self._longditude = self._latitude = 0.0

    # -- settings (Java3D's) ----------------------------------------------------------------------
    def set_rotation_center(self, center: Point3d) -> None:
        self._rotation_center.x, self._rotation_center.y, self._rotation_center.z = center.x, center.y, center.z
        self._center_vector.set(self._rotation_center)

    def get_rotation_center(self, center: Point3d) -> None:
        center.x, center.y, center.z = self._rotation_center.x, self._rotation_center.y, self._rotation_center.z

    def set_rot_factors(self, xfactor: float, yfactor: float) -> None:
        self._rot_x_factor, self._rot_y_factor = float(xfactor), float(yfactor)
        self._rot_x_mul = _NOMINAL_ROT_FACTOR * self._rot_x_factor
        self._rot_y_mul = _NOMINAL_ROT_FACTOR * self._rot_y_factor

    def set_rot_x_factor(self, xfactor: float) -> None:
        self._rot_x_factor = float(xfactor)
        self._rot_x_mul = _NOMINAL_ROT_FACTOR * self._rot_x_factor

    def set_rot_y_factor(self, yfactor: float) -> None:
        self._rot_y_factor = float(yfactor)
        self._rot_y_mul = _NOMINAL_ROT_FACTOR * self._rot_y_factor

    def set_trans_factors(self, xfactor: float, yfactor: float) -> None:
        self._trans_x_factor, self._trans_y_factor = float(xfactor), float(yfactor)
        self._trans_x_mul = _NOMINAL_TRANS_FACTOR * self._trans_x_factor
        self._trans_y_mul = _NOMINAL_TRANS_FACTOR * self._trans_y_factor

    def set_trans_x_factor(self, xfactor: float) -> None:
        self._trans_x_factor = float(xfactor)
        self._trans_x_mul = _NOMINAL_TRANS_FACTOR * self._trans_x_factor

    def set_trans_y_factor(self, yfactor: float) -> None:
        self._trans_y_factor = float(yfactor)
        self._trans_y_mul = _NOMINAL_TRANS_FACTOR * self._trans_y_factor

    def set_zoom_factor(self, zfactor: float) -> None:
        self._zoom_factor = float(zfactor)
        nominal = _NOMINAL_PZOOM_FACTOR if self._proportional_zoom else _NOMINAL_ZOOM_FACTOR
        self._zoom_mul = nominal * self._zoom_factor

    def get_rot_x_factor(self) -> float:
        return self._rot_x_factor

    def get_rot_y_factor(self) -> float:
        return self._rot_y_factor

    def get_trans_x_factor(self) -> float:
        return self._trans_x_factor

    def get_trans_y_factor(self) -> float:
        return self._trans_y_factor

    def get_zoom_factor(self) -> float:
        return self._zoom_factor

    def set_rotate_enable(self, enabled: bool) -> None:
        self._rotate_enabled = bool(enabled)

    def set_zoom_enable(self, enabled: bool) -> None:
        self._zoom_enabled = bool(enabled)

    def set_translate_enable(self, enabled: bool) -> None:
        self._translate_enabled = bool(enabled)

    def get_rotate_enable(self) -> bool:
        return self._rotate_enabled

    def get_zoom_enable(self) -> bool:
        return self._zoom_enabled

    def get_translate_enable(self) -> bool:
        return self._translate_enabled

    def set_min_radius(self, r: float) -> None:
        """The radius STOP_ZOOM and proportional zoom stop at (IllegalArgumentException below 0)."""
        if r < 0.0:
            raise IllegalArgumentException(f"{describe(self)}: setMinRadius: the radius must be >= 0.0, got {r}")
        self._min_radius = float(r)

    def get_min_radius(self) -> float:
        return self._min_radius

    def set_reverse_translate(self, state: bool) -> None:
        self._reverse_trans = bool(state)

    def set_reverse_rotate(self, state: bool) -> None:
        self._reverse_rotate = bool(state)

    def set_reverse_zoom(self, state: bool) -> None:
        self._reverse_zoom = bool(state)

    def set_proportional_zoom(self, state: bool) -> None:
        self._proportional_zoom = bool(state)
        nominal = _NOMINAL_PZOOM_FACTOR if state else _NOMINAL_ZOOM_FACTOR
        self._zoom_mul = nominal * self._zoom_factor
