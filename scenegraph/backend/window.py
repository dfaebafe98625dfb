"""The window of an on-screen Canvas3D: a pyglet window with its own thread running the frame loop.

Java3D draws an on-screen canvas continuously on a renderer thread of its own, so a program never calls
an event loop.  :class:`CanvasWindow` does the same: its thread opens the window, and until it is closed,
dispatches the window's input (turned into AWT-style events, :func:`awt_events`, and handed to
``post``), asks ``draw()`` for the next frame (the canvas draws it through the off-screen path, the
same renderer as a snapshot, so the window shows exactly what a snapshot shows) and puts it on the
screen.  The off-screen renderer's GL context (EGL) and the window's (GLX) are never current together:
the window's is detached before each frame is drawn.

This module alone imports pyglet, and only when a window opens.  Without a display (no ``DISPLAY``, or
an X server that cannot be reached) opening one raises IllegalStateException saying so.
"""

from __future__ import annotations

import os
import queue
import threading
import time

import numpy as np

from ..exceptions import IllegalStateException

__all__ = ["CanvasWindow", "display_problem", "awt_events", "pyglet_modifiers"]

# AWT values (java.awt.event.InputEvent / MouseEvent / KeyEvent / AWTEvent ids), repeated here because the
# backend sees the scene graph only as plain data: the canvas turns these tuples into its event objects.
_SHIFT_DOWN, _CTRL_DOWN, _META_DOWN, _ALT_DOWN = 64, 128, 256, 512
_BUTTON_DOWN = {1: 1024, 2: 2048, 3: 4096}
MOUSE_CLICKED, MOUSE_PRESSED, MOUSE_RELEASED, MOUSE_MOVED = 500, 501, 502, 503
MOUSE_DRAGGED, MOUSE_WHEEL = 506, 507
KEY_TYPED, KEY_PRESSED, KEY_RELEASED = 400, 401, 402


def display_problem() -> str | None:
    """Why no window can be opened here (None when a display is configured)."""
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return ("no display: DISPLAY is not set (run under an X server, e.g. `xvfb-run python ...`, or draw "
                "off-screen: Canvas3D(config, True) with setOffScreenBuffer, or scenegraph.snapshot)")
    return None


def pyglet_modifiers(modifiers: int, buttons: int = 0) -> int:
    """AWT extended modifiers (``*_DOWN_MASK``) of pyglet's key modifiers and mouse buttons."""
    from pyglet.window import key, mouse

    out = 0
    for bit, awt in ((key.MOD_SHIFT, _SHIFT_DOWN), (key.MOD_CTRL, _CTRL_DOWN), (key.MOD_ALT, _ALT_DOWN),
                     (getattr(key, "MOD_WINDOWS", 0) | getattr(key, "MOD_COMMAND", 0), _META_DOWN)):
        if bit and modifiers & bit:
            out |= awt
    for button, awt in ((mouse.LEFT, 1), (mouse.MIDDLE, 2), (mouse.RIGHT, 3)):
        if buttons & button:
            out |= _BUTTON_DOWN[awt]
    return out


def _awt_button(button: int) -> int:
    from pyglet.window import mouse

    return {mouse.LEFT: 1, mouse.MIDDLE: 2, mouse.RIGHT: 3}.get(button, 0)


# pyglet key symbols -> AWT virtual key codes (java.awt.event.KeyEvent.VK_*)
def _vk(symbol: int) -> int:
    from pyglet.window import key

    named = {
        key.UP: 38, key.DOWN: 40, key.LEFT: 37, key.RIGHT: 39, key.PAGEUP: 33, key.PAGEDOWN: 34, key.HOME: 36,
        key.END: 35, key.ENTER: 10, key.RETURN: 10, key.ESCAPE: 27, key.SPACE: 32, key.TAB: 9,
        key.BACKSPACE: 8, key.DELETE: 127, key.INSERT: 155, key.LSHIFT: 16, key.RSHIFT: 16, key.LCTRL: 17,
        key.RCTRL: 17, key.LALT: 18, key.RALT: 18, key.EQUAL: 61, key.MINUS: 45, key.PLUS: 521,
        key.NUM_ADD: 107, key.NUM_SUBTRACT: 109, key.COMMA: 44, key.PERIOD: 46, key.SLASH: 47,
    }
    if symbol in named:
        return named[symbol]
    if key.A <= symbol <= key.Z:
        return 65 + symbol - key.A
    if key._0 <= symbol <= key._9:
        return 48 + symbol - key._0
    if key.F1 <= symbol <= key.F12:
        return 112 + symbol - key.F1
    return 0


def awt_events(name: str, args: tuple, height: int) -> list:
    """The AWT-style events of one pyglet window event ``name(*args)``, as ``(id, fields)`` tuples.

    ``fields`` are MouseEvent / MouseWheelEvent / KeyEvent constructor arguments: y is flipped to AWT's
    top-left origin (``height - 1 - y``), modifiers are AWT extended masks, the wheel's rotation is
    AWT's sign (negative: away from the user) with 3 units a click.
    """
    if name == "on_mouse_press":
        x, y, button, modifiers = args
        b = _awt_button(button)
        mods = pyglet_modifiers(modifiers) | _BUTTON_DOWN.get(b, 0)
        return [(MOUSE_PRESSED, dict(x=x, y=height - 1 - y, modifiers=mods, click_count=1, button=b))]
    if name == "on_mouse_release":
        x, y, button, modifiers = args
        b = _awt_button(button)
        fields = dict(x=x, y=height - 1 - y, modifiers=pyglet_modifiers(modifiers), click_count=1, button=b)
        return [(MOUSE_RELEASED, fields)]
    if name == "on_mouse_drag":
        x, y, _dx, _dy, buttons, modifiers = args
        return [(MOUSE_DRAGGED, dict(x=x, y=height - 1 - y, modifiers=pyglet_modifiers(modifiers, buttons)))]
    if name == "on_mouse_motion":
        x, y, _dx, _dy = args
        return [(MOUSE_MOVED, dict(x=x, y=height - 1 - y, modifiers=0))]
    if name == "on_mouse_scroll":
        x, y, _scroll_x, scroll_y = args
        clicks = int(round(-scroll_y))
        if not clicks:
            return []
        return [(MOUSE_WHEEL, dict(x=x, y=height - 1 - y, modifiers=0, scroll_type=0, scroll_amount=3,
                                   wheel_rotation=clicks))]
    if name in ("on_key_press", "on_key_release"):
        symbol, modifiers = args
        kind = KEY_PRESSED if name == "on_key_press" else KEY_RELEASED
        return [(kind, dict(modifiers=pyglet_modifiers(modifiers), key_code=_vk(symbol)))]
    if name == "on_text":
        (text,) = args
        return [(KEY_TYPED, dict(modifiers=0, key_code=0, key_char=ch)) for ch in text]
    return []


class CanvasWindow:
    """A window showing the frames ``draw()`` returns, on a thread of its own (see the module doc).

    ``draw()`` returns an ``(H, W, 3) uint8`` frame (or None: nothing to show yet); ``post(kind, fields)``
    receives each input event (:func:`awt_events`); ``resized(w, h)`` the new client size; ``closed()``
    is called once when the window closes (by the user or :meth:`close`).
    """

    def __init__(self, size, title: str, draw, post, resized=None, closed=None, fps: float = 60.0) -> None:
        self._size = (int(size[0]), int(size[1]))
        self._title = title
        self._draw, self._post, self._resized, self._closed_cb = draw, post, resized, closed
        self._period = 1.0 / fps if fps > 0 else 0.0
        self._calls: queue.Queue = queue.Queue()
        self._stop = threading.Event()
        self._ready = threading.Event()
        self._done = threading.Event()
        self._error: BaseException | None = None
        self.frames = 0  # frames put on the screen
        self.draw_error: BaseException | None = None  # the last error of draw() (the loop goes on)
        self._thread = threading.Thread(target=self._run, name=f"scenegraph window {title!r}", daemon=True)

    # -- the caller's side ---------------------------------------------------------------------
    def start(self, timeout: float = 30.0) -> "CanvasWindow":
        """Open the window (IllegalStateException when it cannot be opened: no display, ...)."""
        problem = display_problem()
        if problem is not None:
            raise IllegalStateException(f"Canvas3D window {self._title!r}: {problem}")
        self._thread.start()
        if not self._ready.wait(timeout) or self._error is not None:
            self._stop.set()
            why = self._error if self._error is not None else f"not open after {timeout:g} s"
            raise IllegalStateException(f"Canvas3D window {self._title!r} could not be opened: {why}") from (
                self._error if isinstance(self._error, BaseException) else None)
        return self

    @property
    def is_open(self) -> bool:
        return self._ready.is_set() and not self._done.is_set()

    def close(self, timeout: float = 10.0) -> None:
        """Close the window and wait for its thread (a call from the window's own thread only asks)."""
        self._stop.set()
        if threading.current_thread() is not self._thread and self._thread.is_alive():
            self._thread.join(timeout)

    def wait_closed(self, timeout: float | None = None) -> bool:
        """Block until the window closes; False when ``timeout`` (s) passed first."""
        return self._done.wait(timeout)

    def call(self, function, timeout: float = 30.0):
        """Run ``function(window)`` on the window's thread between two frames (the pyglet window object:
        e.g. ``lambda w: w.dispatch_event("on_mouse_press", 10, 10, 1, 0)``); return its result."""
        if not self.is_open:
            raise IllegalStateException(f"Canvas3D window {self._title!r} is not open")
        box: dict = {}
        done = threading.Event()
        self._calls.put((function, box, done))
        if not done.wait(timeout):
            raise IllegalStateException(f"Canvas3D window {self._title!r}: no frame within {timeout:g} s")
        if "error" in box:
            raise box["error"]
        return box.get("value")

    def read_pixels(self, timeout: float = 30.0) -> np.ndarray:
        """The window's pixels of the next frame it shows, ``(H, W, 3) uint8``, top row first."""
        return self.call(_read_back, timeout)

    # -- the window's thread ---------------------------------------------------------------------
    def _run(self) -> None:
        window = None
        try:
            import pyglet

            pyglet.options["shadow_window"] = False
            pyglet.options["debug_gl"] = False
            import pyglet.window

            window = pyglet.window.Window(*self._size, caption=self._title, resizable=True, vsync=False)
            self._install(window)
        except BaseException as exc:  # noqa: BLE001 - reported by start()
            self._error = exc
            self._ready.set()
            self._done.set()
            return
        self._ready.set()
        image = None
        try:
            while not self._stop.is_set():
                started = time.perf_counter()
                window.dispatch_events()
                if self._stop.is_set() or window.has_exit:
                    break
                _release(window)  # the frame is drawn with the off-screen renderer's context
                try:
                    frame = self._draw()
                    self.draw_error = None
                except Exception as exc:  # noqa: BLE001 - shown again next frame; the window stays usable
                    frame, self.draw_error = None, exc
                window.switch_to()
                if frame is not None:
                    image = _show(window, frame, image)
                    self.frames += 1
                self._run_calls(window)  # (before the flip: a read-back sees this frame in the back buffer)
                window.flip()
                rest = self._period - (time.perf_counter() - started)
                if rest > 0:
                    self._stop.wait(rest)
        finally:
            try:
                window.close()
            finally:
                self._done.set()
                while not self._calls.empty():
                    _f, box, done = self._calls.get()
                    box["error"] = IllegalStateException(f"Canvas3D window {self._title!r} closed")
                    done.set()
                if self._closed_cb is not None:
                    self._closed_cb()

    def _run_calls(self, window) -> None:
        while not self._calls.empty():
            function, box, done = self._calls.get()
            try:
                box["value"] = function(window)
            except BaseException as exc:  # noqa: BLE001 - raised again in the caller
                box["error"] = exc
            done.set()

    def _install(self, window) -> None:
        owner = self

        def forward(name):
            def handler(*args):
                for kind, fields in awt_events(name, args, window.height):
                    owner._post(kind, fields)
            return handler

        for name in ("on_mouse_press", "on_mouse_release", "on_mouse_drag", "on_mouse_motion", "on_mouse_scroll",
                     "on_key_press", "on_key_release", "on_text"):
            window.push_handlers(**{name: forward(name)})

        def on_resize(width, height):
            if owner._resized is not None and width > 0 and height > 0:
                owner._resized(width, height)

        def on_close():
            owner._stop.set()

        window.push_handlers(on_resize=on_resize, on_close=on_close)


def _release(window) -> None:
    """Make no context current on this thread, the window's kept as it is (pyglet's ``detach`` would
    destroy its drawable): the off-screen renderer then makes its own current for the frame."""
    context = window.context
    if hasattr(context, "x_display"):  # GLX (pyglet's xlib windows)
        from pyglet.gl import glx

        glx.glXMakeContextCurrent(context.x_display, 0, 0, None)


def _show(window, frame: np.ndarray, image):
    """Draw ``frame`` (top row first) at the window's bottom-left corner, pixel for pixel."""
    import pyglet

    h, w = frame.shape[:2]
    data = np.ascontiguousarray(frame[::-1, :, :3]).tobytes()
    if image is None or (image.width, image.height) != (w, h):
        image = pyglet.image.ImageData(w, h, "RGB", data)
    else:
        image.set_data("RGB", w * 3, data)
    window.clear()
    image.blit(0, 0)
    return image


def _read_back(window) -> np.ndarray:
    """The frame just drawn (the back buffer, before the flip), ``(H, W, 3)``, top row first."""
    from pyglet import gl

    w, h = window.get_framebuffer_size()
    buffer = (gl.GLubyte * (w * h * 3))()
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    gl.glReadPixels(0, 0, w, h, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, buffer)
    return np.frombuffer(bytes(buffer), np.uint8).reshape(h, w, 3)[::-1].copy()
