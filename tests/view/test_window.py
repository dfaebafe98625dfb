"""On-screen Canvas3D windows (pyglet, under an X server: Xvfb started here when DISPLAY is not set): the
first frame equals the off-screen snapshot pixel for pixel, input reaches behaviors as AWT events (an
OrbitBehavior drag moves the view as Java3D's would), resizing resizes the canvas, cleanup and
``scenegraph.show`` close the window, and no display gives a clear error."""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import time

import numpy as np
import pytest

from scenegraph import (
    Behavior,
    BoundingSphere,
    BranchGroup,
    Canvas3D,
    ColorCube,
    ImageComponent,
    ImageComponent2D,
    KeyEvent,
    OrbitBehavior,
    Point3d,
    SimpleUniverse,
    Transform3D,
    TransformGroup,
    WakeupOnAWTEvent,
    show,
)
from scenegraph.exceptions import IllegalStateException

pytestmark = pytest.mark.gl
W, H = 96, 64


@pytest.fixture(scope="module")
def x_server():
    """A display: the one set, or an Xvfb started for this module."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        if os.environ.get("SCENEGRAPH_REQUIRE_GL"):
            pytest.fail("window tests need Xvfb (Debian package xvfb; .ci/run installs it)")
        pytest.skip("no DISPLAY and no Xvfb")
    for number in range(90, 120):
        if not os.path.exists(f"/tmp/.X{number}-lock"):
            break
    server = subprocess.Popen([xvfb, f":{number}", "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(100):
        if os.path.exists(f"/tmp/.X11-unix/X{number}"):
            break
        time.sleep(0.05)
    yield f":{number}"
    server.terminate()
    server.wait(10)


@pytest.fixture
def display(x_server, monkeypatch):
    monkeypatch.setenv("DISPLAY", x_server)
    monkeypatch.delenv("SCENEGRAPH_NO_WINDOWS", raising=False)
    return x_server


def scene() -> BranchGroup:
    root = BranchGroup()
    tilt = Transform3D()
    tilt.rotX(0.5)
    spin = Transform3D()
    spin.rotY(0.7)
    tilt.mul(spin)
    tg = TransformGroup(tilt)
    tg.addChild(ColorCube(0.4))
    root.addChild(tg)
    return root


def on_screen_universe(root=None):
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration())
    canvas.setSize(W, H)
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    universe.addBranchGraph(root if root is not None else scene())
    return universe, canvas


def snapshot_of(root) -> np.ndarray:
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, W, H))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    universe.addBranchGraph(root)
    try:
        return np.asarray(canvas.render())
    finally:
        universe.cleanup()


def until(condition, timeout=10.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.02)
    return False


def test_a_live_on_screen_canvas_opens_its_window_and_shows_the_snapshot(display):
    universe, canvas = on_screen_universe()
    try:
        window = canvas.getWindow()
        assert window is not None and window.is_open  # opened when the canvas went live
        assert until(lambda: window.frames >= 2)
        shown = window.read_pixels()
        assert shown.shape == (H, W, 3)
        expected = snapshot_of(scene())
        assert expected.any() and np.array_equal(shown, expected)
    finally:
        universe.cleanup()
    assert canvas.getWindow() is None and not window.is_open


def test_a_drag_in_the_window_orbits_the_view_as_java3d_does(display):
    from pyglet.window import mouse

    universe, canvas = on_screen_universe()
    platform = universe.getViewingPlatform()
    orbit = OrbitBehavior(canvas)
    orbit.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 100.0))
    platform.setViewPlatformBehavior(orbit)
    window = canvas.getWindow()
    try:
        assert until(lambda: window.frames >= 2)
        window.call(lambda w: w.dispatch_event("on_mouse_press", 40, 30, mouse.LEFT, 0))
        window.call(lambda w: w.dispatch_event("on_mouse_drag", 60, 30, 20, 0, mouse.LEFT, 0))

        def eye():
            t = Transform3D()
            platform.getViewPlatformTransform().getTransform(t)
            return np.array(t._m)[:3, 3]

        assert until(lambda: abs(eye()[0]) > 1e-9)
        radius = 1.0 / math.tan(math.pi / 8)
        assert np.allclose(eye(), [radius * math.sin(0.2), 0.0, radius * math.cos(0.2)], atol=1e-9)
    finally:
        universe.cleanup()


def test_keys_reach_behaviors_as_awt_key_events_and_resizing_resizes_the_canvas(display):
    from pyglet.window import key

    got = []

    class Keys(Behavior):
        def initialize(self):
            self.wakeupOn(WakeupOnAWTEvent(KeyEvent.KEY_PRESSED))

        def processStimulus(self, criteria):
            for c in criteria:
                got.extend((e.getKeyCode(), e.isShiftDown(), e.getSource()) for e in c.getAWTEvent())
            self.wakeupOn(WakeupOnAWTEvent(KeyEvent.KEY_PRESSED))

    root = scene()
    keys = Keys()
    keys.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 100.0))
    root.addChild(keys)
    universe, canvas = on_screen_universe(root)
    window = canvas.getWindow()
    try:
        assert until(lambda: window.frames >= 2)
        window.call(lambda w: w.dispatch_event("on_key_press", key.LEFT, key.MOD_SHIFT))
        window.call(lambda w: w.dispatch_event("on_key_press", key.A, 0))
        assert until(lambda: len(got) >= 2)
        assert got[:2] == [(KeyEvent.VK_LEFT, True, canvas), (KeyEvent.VK_A, False, canvas)]
        window.call(lambda w: w.set_size(120, 80))  # as a user's drag of the border would
        assert until(lambda: (canvas.getWidth(), canvas.getHeight()) == (120, 80))
        assert until(lambda: window.read_pixels().shape == (80, 120, 3))
    finally:
        universe.cleanup()


def test_show_returns_when_the_window_closes(display):
    frames = show(scene(), size=(W, H), seconds=0.5)
    assert frames > 0


def test_without_a_display_the_window_is_refused_with_the_reason(monkeypatch):
    import scenegraph.view.canvas as canvas_module

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.setattr(canvas_module, "_WARNED", set())  # (said once a process: maybe said already)
    with pytest.warns(RuntimeWarning, match="not shown: no display"):
        universe, canvas = on_screen_universe()
    try:
        with pytest.raises(IllegalStateException, match="no display: DISPLAY is not set"):
            canvas.open_window()
        with pytest.raises(IllegalStateException, match="draws only in its window"):
            canvas.render()
    finally:
        universe.cleanup()
    with pytest.raises(IllegalStateException, match="no display"):
        show(scene(), size=(W, H), seconds=0.1)


def test_the_view_command_opens_a_window_on_a_model_and_writes_its_frame(display, tmp_path, capsys):
    from pathlib import Path

    from PIL import Image

    from scenegraph.cli.main import main

    model = Path(__file__).resolve().parents[1] / "data" / "models" / "gltf" / "BoxTextured" / "BoxTextured.gltf"
    shot = tmp_path / "view.png"
    assert main(["view", str(model), "--size", f"{W}x{H}", "--seconds", "0.3", "--screenshot", str(shot)]) == 0
    assert "window closed after" in capsys.readouterr().out
    from scenegraph import load
    from scenegraph.loaders.viewing import model_universe
    from scenegraph.testing.snapshot import offscreen_canvas

    universe = model_universe(load(model), offscreen_canvas((W, H)))
    try:
        expected = np.asarray(universe.getCanvas().render())
    finally:
        universe.cleanup()
    assert np.array_equal(np.asarray(Image.open(shot).convert("RGB")), expected)


def test_the_view_command_without_a_display_says_why(monkeypatch, capsys):
    from pathlib import Path

    from scenegraph.cli.main import main

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    model = Path(__file__).resolve().parents[1] / "data" / "models" / "gltf" / "BoxTextured" / "BoxTextured.gltf"
    assert main(["view", str(model), "--seconds", "0.1"]) == 2
    assert "no display: DISPLAY is not set" in capsys.readouterr().err


def test_two_views_on_screen_each_in_its_own_window(display):
    from scenegraph import Viewer, ViewingPlatform

    universe, canvas = on_screen_universe()
    other_platform = ViewingPlatform()
    side = Transform3D()
    side.rotY(math.pi / 2)
    from scenegraph import Vector3d

    side.setTranslation(Vector3d(2.5, 0.0, 0.0))
    other_platform.getViewPlatformTransform().setTransform(side)
    second = Canvas3D(SimpleUniverse.getPreferredConfiguration())
    second.setSize(W, H)
    Viewer(second).setViewingPlatform(other_platform)
    universe.getLocale().addBranchGraph(other_platform)  # goes live: its window opens
    try:
        windows = [canvas.getWindow(), second.getWindow()]
        assert all(w is not None for w in windows) and windows[0] is not windows[1]
        assert until(lambda: all(w.frames >= 2 for w in windows))
        front, left_side = (w.read_pixels() for w in windows)
        assert np.array_equal(front, snapshot_of(scene()))
        assert front.any() and left_side.any() and not np.array_equal(front, left_side)
    finally:
        universe.cleanup()
        second.close_window()


def test_the_up_key_in_the_window_moves_a_key_navigator_forward(display):
    from pyglet.window import key

    from scenegraph import KeyNavigatorBehavior, ManualClock

    universe, canvas = on_screen_universe()
    clock = ManualClock()
    universe.set_clock(clock)
    target = universe.getViewingPlatform().getViewPlatformTransform()
    navigator = KeyNavigatorBehavior(target)
    navigator.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 1.0e6))
    holder = BranchGroup()
    holder.addChild(navigator)
    universe.addBranchGraph(holder)
    window = canvas.getWindow()

    def position():
        t = Transform3D()
        target.getTransform(t)
        return np.array(t._m)

    start = position()
    try:
        assert until(lambda: window.frames >= 2)
        window.call(lambda w: w.dispatch_event("on_key_press", key.UP, 0))
        for ms in range(10, 200, 10):  # the clock moves on while the window draws its frames
            clock.set_time(ms)
            window.call(lambda w: None)
        moved = position()
        assert moved[2, 3] < start[2, 3] - 1e-3  # forward: -z, as Java3D's Up key
        assert np.allclose(moved[:3, :3], np.eye(3)) and abs(moved[0, 3]) < 1e-12
    finally:
        universe.cleanup()
