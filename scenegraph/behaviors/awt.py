"""AWT-style input events for behaviors: AWTEvent, its ids and masks, WakeupOnAWTEvent.

There is no AWT in Python: a window viewer (or a test) makes an
:class:`AWTEvent` with a ``java.awt`` event id and posts it with
``VirtualUniverse.post_awt_event(event)``; every armed
:class:`WakeupOnAWTEvent` that waits for that id (or for a mask the id
belongs to) triggers, and the behavior runs at the next frame with the
events in ``getAWTEvent()``.  The ids and masks have the values of
``java.awt.AWTEvent``, ``MouseEvent``, ``KeyEvent`` ..., so ported code that
compares ``event.getID()`` with them works.
"""

from __future__ import annotations

from .._naming import JavaNames
from ..exceptions import IllegalArgumentException
from .wakeup import WakeupCriterion

__all__ = ["AWTEvent", "InputEvent", "KeyEvent", "MouseEvent", "MouseWheelEvent", "WakeupOnAWTEvent"]


class AWTEvent(JavaNames):
    """A ``java.awt.AWTEvent`` stand-in: an id, a source, and any extra fields (x, y, key_code ...).

    ``AWTEvent(id, source=None, **fields)``: the fields become attributes
    (``AWTEvent(AWTEvent.MOUSE_PRESSED, x=10, y=20)`` has ``.x`` and ``.y``).
    """

    COMPONENT_EVENT_MASK = 0x01
    CONTAINER_EVENT_MASK = 0x02
    FOCUS_EVENT_MASK = 0x04
    KEY_EVENT_MASK = 0x08
    MOUSE_EVENT_MASK = 0x10
    MOUSE_MOTION_EVENT_MASK = 0x20
    WINDOW_EVENT_MASK = 0x40
    MOUSE_WHEEL_EVENT_MASK = 0x20000

    # java.awt.event ids
    COMPONENT_MOVED, COMPONENT_RESIZED, COMPONENT_SHOWN, COMPONENT_HIDDEN = 100, 101, 102, 103
    WINDOW_OPENED, WINDOW_CLOSING, WINDOW_CLOSED = 200, 201, 202
    CONTAINER_COMPONENT_ADDED, CONTAINER_COMPONENT_REMOVED = 300, 301
    KEY_TYPED, KEY_PRESSED, KEY_RELEASED = 400, 401, 402
    MOUSE_CLICKED, MOUSE_PRESSED, MOUSE_RELEASED, MOUSE_MOVED = 500, 501, 502, 503
    MOUSE_ENTERED, MOUSE_EXITED, MOUSE_DRAGGED, MOUSE_WHEEL = 504, 505, 506, 507
    FOCUS_GAINED, FOCUS_LOST = 1004, 1005

    def __init__(self, id: int, source=None, **fields) -> None:  # noqa: A002 - Java's name
        if isinstance(id, bool) or not isinstance(id, int):
            raise TypeError(f"AWTEvent: id must be an int (an AWT event id), got {id!r}")
        self._id = id
        self._source = source
        for name, value in fields.items():
            setattr(self, name, value)

    def get_id(self) -> int:
        return self._id

    getID = get_id

    def get_source(self):
        return self._source

    def __repr__(self) -> str:
        return f"AWTEvent(id={self._id})"


class InputEvent(AWTEvent):
    """``java.awt.event.InputEvent``: an event with a time and keyboard/mouse modifiers.

    As AWT keeps them, ``modifiers`` hold both the old masks (``SHIFT_MASK`` ... ``BUTTON3_MASK``: what
    ``getModifiers()`` returns and ``isShiftDown()``/``isControlDown()``/``isMetaDown()``/``isAltDown()``
    test) and the extended ones (``SHIFT_DOWN_MASK`` ...: ``getModifiersEx()``); a constructor given one
    kind fills in the other, as AWT's do.  So a drag with the right button has ``isMetaDown()`` true and
    one with the middle button ``isAltDown()`` (``BUTTON3_MASK == META_MASK``, ``BUTTON2_MASK ==
    ALT_MASK``), which Java3D's mouse behaviors rely on.
    """

    SHIFT_MASK, CTRL_MASK, META_MASK, ALT_MASK, ALT_GRAPH_MASK = 1, 2, 4, 8, 32
    BUTTON1_MASK, BUTTON2_MASK, BUTTON3_MASK = 16, 8, 4
    SHIFT_DOWN_MASK, CTRL_DOWN_MASK, META_DOWN_MASK, ALT_DOWN_MASK = 64, 128, 256, 512
    BUTTON1_DOWN_MASK, BUTTON2_DOWN_MASK, BUTTON3_DOWN_MASK, ALT_GRAPH_DOWN_MASK = 1024, 2048, 4096, 8192
    _OLD = 63  # AWT's JDK_1_3_MODIFIERS: the old masks

    def __init__(self, id: int, source=None, when: int = 0, modifiers: int = 0, **fields) -> None:  # noqa: A002
        super().__init__(id, source, **fields)
        for name, value in (("when", when), ("modifiers", modifiers)):
            if isinstance(value, bool) or not isinstance(value, int):
                raise TypeError(f"{type(self).__name__}: {name} must be an int, got {value!r}")
        self._when = when
        self._modifiers = modifiers

    def get_when(self) -> int:
        return self._when

    def get_modifiers(self) -> int:
        return self._modifiers & self._OLD

    def get_modifiers_ex(self) -> int:
        return self._modifiers & ~self._OLD

    def is_shift_down(self) -> bool:
        return bool(self._modifiers & self.SHIFT_MASK)

    def is_control_down(self) -> bool:
        return bool(self._modifiers & self.CTRL_MASK)

    def is_meta_down(self) -> bool:
        return bool(self._modifiers & self.META_MASK)

    def is_alt_down(self) -> bool:
        return bool(self._modifiers & self.ALT_MASK)

    def is_alt_graph_down(self) -> bool:
        return bool(self._modifiers & self.ALT_GRAPH_MASK)

    def _keys_both_ways(self) -> None:
        m = self._modifiers
        for old, new in ((self.SHIFT_MASK, self.SHIFT_DOWN_MASK), (self.CTRL_MASK, self.CTRL_DOWN_MASK),
                         (self.META_MASK, self.META_DOWN_MASK), (self.ALT_MASK, self.ALT_DOWN_MASK),
                         (self.ALT_GRAPH_MASK, self.ALT_GRAPH_DOWN_MASK)):
            if m & new:
                m |= old
        self._modifiers = m

    def _keys_new_from_old(self) -> None:
        m = self._modifiers
        for old, new in ((self.SHIFT_MASK, self.SHIFT_DOWN_MASK), (self.CTRL_MASK, self.CTRL_DOWN_MASK),
                         (self.META_MASK, self.META_DOWN_MASK), (self.ALT_MASK, self.ALT_DOWN_MASK),
                         (self.ALT_GRAPH_MASK, self.ALT_GRAPH_DOWN_MASK)):
            if m & old:
                m |= new
        self._modifiers = m


def _int(value, what: str, owner: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{owner}: {what} must be an int, got {value!r}")
    return value


class MouseEvent(InputEvent):
    """``java.awt.event.MouseEvent(source, id, when, modifiers, x, y, clickCount, popupTrigger[, button])``.

    ``x``, ``y``: the pointer in the component, pixels from its top-left corner.  ``button`` is NOBUTTON,
    BUTTON1 (left), BUTTON2 (middle) or BUTTON3 (right); the modifiers are completed as AWT's constructor
    completes them (:class:`InputEvent`).
    """

    NOBUTTON, BUTTON1, BUTTON2, BUTTON3 = 0, 1, 2, 3

    def __init__(self, source, id: int, when: int = 0, modifiers: int = 0, x: int = 0, y: int = 0,  # noqa: A002
                 click_count: int = 0, popup_trigger: bool = False, button: int = 0) -> None:
        super().__init__(id, source, when, modifiers)
        name = type(self).__name__
        self._x, self._y = _int(x, "x", name), _int(y, "y", name)
        self._click_count = _int(click_count, "clickCount", name)
        self._popup = bool(popup_trigger)
        if _int(button, "button", name) not in (0, 1, 2, 3):
            raise IllegalArgumentException(f"{name}: invalid button value {button} (NOBUTTON or BUTTON1..3)")
        self._button = button
        old, new = self.get_modifiers(), self.get_modifiers_ex()
        if old and not new:
            self._new_from_old()
        elif not old and (new or button != self.NOBUTTON):
            self._old_from_new()

    def _clicks(self) -> bool:
        return self._id in (AWTEvent.MOUSE_PRESSED, AWTEvent.MOUSE_RELEASED, AWTEvent.MOUSE_CLICKED)

    def _new_from_old(self) -> None:  # AWT's MouseEvent.setNewModifiers
        m = self._modifiers
        for old, new in ((self.BUTTON1_MASK, self.BUTTON1_DOWN_MASK), (self.BUTTON2_MASK, self.BUTTON2_DOWN_MASK),
                         (self.BUTTON3_MASK, self.BUTTON3_DOWN_MASK)):
            if m & old:
                m |= new
        if self._clicks():
            for old, button, down, others in (
                    (self.BUTTON1_MASK, self.BUTTON1, self.BUTTON1_DOWN_MASK, self.BUTTON2_MASK | self.BUTTON3_MASK),
                    (self.BUTTON2_MASK, self.BUTTON2, self.BUTTON2_DOWN_MASK, self.BUTTON1_MASK | self.BUTTON3_MASK),
                    (self.BUTTON3_MASK, self.BUTTON3, self.BUTTON3_DOWN_MASK, self.BUTTON1_MASK | self.BUTTON2_MASK)):
                if m & old:
                    self._button = button
                    m &= ~others
                    if self._id != AWTEvent.MOUSE_PRESSED:
                        m &= ~down
                    break
        self._modifiers = m
        self._keys_new_from_old()

    def _old_from_new(self) -> None:  # AWT's MouseEvent.setOldModifiers
        m = self._modifiers
        if self._clicks():
            m |= {self.BUTTON1: self.BUTTON1_MASK, self.BUTTON2: self.BUTTON2_MASK,
                  self.BUTTON3: self.BUTTON3_MASK}.get(self._button, 0)
        else:
            for down, old in ((self.BUTTON1_DOWN_MASK, self.BUTTON1_MASK),
                              (self.BUTTON2_DOWN_MASK, self.BUTTON2_MASK),
                              (self.BUTTON3_DOWN_MASK, self.BUTTON3_MASK)):
                if m & down:
                    m |= old
        self._modifiers = m
        self._keys_both_ways()

    def get_x(self) -> int:
        return self._x

    def get_y(self) -> int:
        return self._y

    def get_button(self) -> int:
        return self._button

    def get_click_count(self) -> int:
        return self._click_count

    def is_popup_trigger(self) -> bool:
        return self._popup

    def __repr__(self) -> str:
        return f"{type(self).__name__}(id={self._id}, x={self._x}, y={self._y}, modifiers={self._modifiers:#x})"


class MouseWheelEvent(MouseEvent):
    """``java.awt.event.MouseWheelEvent(source, id, when, modifiers, x, y, clickCount, popupTrigger,
    scrollType, scrollAmount, wheelRotation)``: ``getUnitsToScroll()`` is ``scrollAmount * wheelRotation``
    (negative: away from the user)."""

    WHEEL_UNIT_SCROLL, WHEEL_BLOCK_SCROLL = 0, 1

    def __init__(self, source, id: int, when: int = 0, modifiers: int = 0, x: int = 0, y: int = 0,  # noqa: A002
                 click_count: int = 0, popup_trigger: bool = False, scroll_type: int = 0, scroll_amount: int = 3,
                 wheel_rotation: int = 0) -> None:
        super().__init__(source, id, when, modifiers, x, y, click_count, popup_trigger)
        name = type(self).__name__
        self._scroll_type = _int(scroll_type, "scrollType", name)
        self._scroll_amount = _int(scroll_amount, "scrollAmount", name)
        self._wheel_rotation = _int(wheel_rotation, "wheelRotation", name)

    def get_scroll_type(self) -> int:
        return self._scroll_type

    def get_scroll_amount(self) -> int:
        return self._scroll_amount

    def get_wheel_rotation(self) -> int:
        return self._wheel_rotation

    def get_units_to_scroll(self) -> int:
        return self._scroll_amount * self._wheel_rotation


class KeyEvent(InputEvent):
    """``java.awt.event.KeyEvent(source, id, when, modifiers, keyCode, keyChar[, keyLocation])`` with
    AWT's virtual key codes (``VK_*``: the values of ``java.awt.event.KeyEvent``)."""

    CHAR_UNDEFINED = "\uffff"
    VK_UNDEFINED = 0
    KEY_LOCATION_UNKNOWN, KEY_LOCATION_STANDARD, KEY_LOCATION_LEFT, KEY_LOCATION_RIGHT = 0, 1, 2, 3
    KEY_LOCATION_NUMPAD = 4
    VK_ENTER, VK_BACK_SPACE, VK_TAB, VK_SHIFT, VK_CONTROL, VK_ALT, VK_ESCAPE, VK_SPACE = 10, 8, 9, 16, 17, 18, 27, 32
    VK_PAGE_UP, VK_PAGE_DOWN, VK_END, VK_HOME = 33, 34, 35, 36
    VK_LEFT, VK_UP, VK_RIGHT, VK_DOWN = 37, 38, 39, 40
    VK_COMMA, VK_MINUS, VK_PERIOD, VK_SLASH, VK_EQUALS, VK_DELETE, VK_INSERT = 44, 45, 46, 47, 61, 127, 155
    VK_MULTIPLY, VK_ADD, VK_SUBTRACT, VK_DIVIDE = 106, 107, 109, 111
    VK_META = 157
    VK_KP_UP, VK_KP_DOWN, VK_KP_LEFT, VK_KP_RIGHT = 224, 225, 226, 227

    def __init__(self, source, id: int, when: int = 0, modifiers: int = 0, key_code: int = 0,  # noqa: A002
                 key_char: str = CHAR_UNDEFINED, key_location: int = KEY_LOCATION_UNKNOWN) -> None:
        super().__init__(id, source, when, modifiers)
        name = type(self).__name__
        self._key_code = _int(key_code, "keyCode", name)
        if not isinstance(key_char, str) or len(key_char) != 1:
            raise TypeError(f"{name}: keyChar must be one character, got {key_char!r}")
        self._key_char = key_char
        self._key_location = _int(key_location, "keyLocation", name)
        if self.get_modifiers() and not self.get_modifiers_ex():
            self._keys_new_from_old()
        elif self.get_modifiers_ex() and not self.get_modifiers():
            self._keys_both_ways()

    def get_key_code(self) -> int:
        return self._key_code

    def get_key_char(self) -> str:
        return self._key_char

    def get_key_location(self) -> int:
        return self._key_location

    def __repr__(self) -> str:
        return f"KeyEvent(id={self._id}, keyCode={self._key_code}, modifiers={self._modifiers:#x})"


for _code, _letter in enumerate("ABCDEFGHIJKLMNOPQRSTUVWXYZ", 65):
    setattr(KeyEvent, f"VK_{_letter}", _code)
for _digit in range(10):
    setattr(KeyEvent, f"VK_{_digit}", 48 + _digit)
for _k in range(1, 13):
    setattr(KeyEvent, f"VK_F{_k}", 111 + _k)
del _code, _letter, _digit, _k


def event_mask(awt_id: int) -> int:
    """The ``AWTEvent.*_EVENT_MASK`` an event id belongs to (0 for an id outside these groups)."""
    if awt_id in (AWTEvent.MOUSE_MOVED, AWTEvent.MOUSE_DRAGGED):
        return AWTEvent.MOUSE_MOTION_EVENT_MASK
    if awt_id == AWTEvent.MOUSE_WHEEL:
        return AWTEvent.MOUSE_WHEEL_EVENT_MASK
    for low, high, mask in _ID_RANGES:
        if low <= awt_id <= high:
            return mask
    return 0


_ID_RANGES = (
    (100, 103, AWTEvent.COMPONENT_EVENT_MASK),
    (200, 209, AWTEvent.WINDOW_EVENT_MASK),
    (300, 301, AWTEvent.CONTAINER_EVENT_MASK),
    (400, 402, AWTEvent.KEY_EVENT_MASK),
    (500, 507, AWTEvent.MOUSE_EVENT_MASK),
    (1004, 1005, AWTEvent.FOCUS_EVENT_MASK),
)
_KNOWN_IDS = frozenset(i for low, high, _ in _ID_RANGES for i in range(low, high + 1))


class WakeupOnAWTEvent(WakeupCriterion):
    """Java3D ``WakeupOnAWTEvent(int AWTId)`` / ``(long eventMask)``.

    Java tells the two constructors apart by the argument's type; here an int
    that is a known AWT event id (100..103, 200..209, 300..301, 400..402,
    500..507, 1004..1005) is an id and any other positive int is a mask of
    ``AWTEvent.*_EVENT_MASK`` bits; the keywords ``awt_id=`` / ``event_mask=``
    say which explicitly.  ``getAWTEvent()`` returns the events (a list, in
    the order posted) received since the criterion was armed.
    """

    def __init__(self, value: int | None = None, *, awt_id: int | None = None, event_mask: int | None = None) -> None:
        super().__init__()
        given = [v for v in (value, awt_id, event_mask) if v is not None]
        if len(given) != 1:
            raise TypeError("WakeupOnAWTEvent takes one AWT event id or one event mask")
        number = given[0]
        if isinstance(number, bool) or not isinstance(number, int):
            raise TypeError(f"WakeupOnAWTEvent: expects an int id or mask, got {number!r}")
        is_id = awt_id is not None or (event_mask is None and number in _KNOWN_IDS)
        if number <= 0:
            raise IllegalArgumentException(f"WakeupOnAWTEvent: an AWT id or event mask must be > 0, got {number}")
        self._awt_id = number if is_id else 0
        self._mask = 0 if is_id else number
        self._events: list = []

    def get_awt_event(self) -> list:
        """The events that triggered this criterion since it was armed (Java: ``AWTEvent[]``)."""
        return list(self._events)

    getAWTEvent = get_awt_event

    def _arm(self, behavior, ctx) -> None:
        super()._arm(behavior, ctx)
        self._events = []

    def _awt(self, event) -> None:
        awt_id = event.get_id()
        if (self._awt_id and awt_id == self._awt_id) or (self._mask & event_mask(awt_id)):
            self._events.append(event)
            self._triggered = True
