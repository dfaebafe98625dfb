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

__all__ = ["AWTEvent", "WakeupOnAWTEvent"]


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
