"""KeyNavigatorBehavior on the view platform under a ManualClock: the moves and turns Java3D's
KeyNavigator makes for the keys held (128 units/s^2 of acceleration against as much drag, 128 units/s at
most, 2π/3 rad/s turns, Alt for sideways and vertical moves, '=' home), computed here independently for
the axis concerned."""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest

from scenegraph import (
    BoundingSphere,
    BranchGroup,
    Canvas3D,
    ImageComponent,
    ImageComponent2D,
    InputEvent,
    KeyEvent,
    ManualClock,
    Point3d,
    SimpleUniverse,
    Transform3D,
)
from scenegraph.exceptions import IllegalStateException
from scenegraph.utils.behaviors.keyboard import KeyNavigatorBehavior

NOMINAL = 1.0 / math.tan(math.pi / 8.0)


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def setup():
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 32, 32))
    universe = SimpleUniverse(canvas)
    clock = ManualClock()
    universe.set_clock(clock)
    platform = universe.getViewingPlatform()
    platform.setNominalViewingTransform()
    target = platform.getViewPlatformTransform()
    behavior = KeyNavigatorBehavior(target)
    behavior.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 1.0e6))
    root = BranchGroup()
    root.addChild(behavior)
    universe.addBranchGraph(root)
    universe.process_behaviors()
    return universe, clock, target


def key(kind, code, char=KeyEvent.CHAR_UNDEFINED, modifiers=0):
    return KeyEvent(None, kind, 0, modifiers, code, char)


def frame(universe, clock, ms, *events):
    clock.set_time(ms)
    for event in events:
        universe.post_awt_event(event)
    universe.process_behaviors()


def matrix(tg):
    t = Transform3D()
    tg.getTransform(t)
    return np.array(t._m)


def forward_motion(steps):
    """Java3D's z integration for Up held, one (dt, held) per frame: the z moved."""
    v, z = 0.0, 0.0
    for dt, held in steps:
        a = (-128.0 - 128.0) if held else 0.0
        pre = v + a * dt
        if pre < 0.0:
            a = a + 128.0 if pre + 128.0 * dt < 0.0 else a - pre / dt
        elif pre > 0.0:
            a = a - 128.0 if pre - 128.0 * dt > 0.0 else a - pre / dt
        v = max(-128.0, min(128.0, v + a * dt))
        z += v * dt
    return z


def test_up_moves_forward_with_acceleration_and_drag_then_coasts_to_a_stop():
    universe, clock, target = setup()
    frame(universe, clock, 0, key(KeyEvent.KEY_PRESSED, KeyEvent.VK_UP))  # first frame: no time yet
    for ms in (20, 40, 60):
        frame(universe, clock, ms)
    assert math.isclose(matrix(target)[2, 3], NOMINAL + forward_motion([(0.02, True)] * 3), rel_tol=1e-12)
    frame(universe, clock, 80, key(KeyEvent.KEY_RELEASED, KeyEvent.VK_UP))
    for ms in (100, 120, 140, 160):
        frame(universe, clock, ms)
    steps = [(0.02, True)] * 3 + [(0.02, False)] * 5
    assert math.isclose(matrix(target)[2, 3], NOMINAL + forward_motion(steps), rel_tol=1e-12)
    assert np.allclose(matrix(target)[:3, :3], np.eye(3), atol=1e-12)
    still = matrix(target)
    frame(universe, clock, 180)
    frame(universe, clock, 200)
    assert np.allclose(matrix(target), still, atol=1e-12)  # stopped


def test_right_turns_about_y_and_alt_right_moves_sideways():
    universe, clock, target = setup()
    frame(universe, clock, 0, key(KeyEvent.KEY_PRESSED, KeyEvent.VK_RIGHT))
    frame(universe, clock, 250)
    angle = -f32(math.pi * 2.0 / 3.0) * 0.25  # the view turns right: minus about y
    c, s = math.cos(angle), math.sin(angle)
    assert np.allclose(matrix(target)[:3, :3], [[c, 0, s], [0, 1, 0], [-s, 0, c]], atol=1e-12)
    assert np.allclose(matrix(target)[:3, 3], [0.0, 0.0, NOMINAL], atol=1e-12)
    universe, clock, target = setup()
    frame(universe, clock, 0, key(KeyEvent.KEY_PRESSED, KeyEvent.VK_RIGHT, modifiers=InputEvent.ALT_MASK))
    frame(universe, clock, 50)
    # x: the acceleration 128 + 128 less the drag 128, for 0.05 s: v = 6.4, x = 0.32
    assert np.allclose(matrix(target)[:3, 3], [6.4 * 0.05, 0.0, NOMINAL], atol=1e-12)
    assert np.allclose(matrix(target)[:3, :3], np.eye(3), atol=1e-12)


def test_equals_returns_home_and_shift_speeds_up():
    universe, clock, target = setup()
    home = matrix(target)
    frame(universe, clock, 0, key(KeyEvent.KEY_PRESSED, KeyEvent.VK_UP, modifiers=InputEvent.SHIFT_MASK))
    frame(universe, clock, 10)
    # Shift: 3 x (-128) - 128 = -512, with drag -384: v = -3.84, z moved -0.0384
    assert math.isclose(matrix(target)[2, 3], NOMINAL - 3.84 * 0.01, rel_tol=1e-12)
    frame(universe, clock, 20, key(KeyEvent.KEY_RELEASED, KeyEvent.VK_UP),
          key(KeyEvent.KEY_PRESSED, KeyEvent.VK_EQUALS, "="))
    assert np.allclose(matrix(target), home, atol=1e-12)


def test_listener_form_and_errors():
    with pytest.raises(TypeError, match="KeyNavigatorBehavior takes"):
        KeyNavigatorBehavior()
    with pytest.raises(TypeError, match="TransformGroup"):
        KeyNavigatorBehavior("tg")
    from scenegraph import TransformGroup

    with pytest.raises(IllegalStateException, match="addListener"):
        KeyNavigatorBehavior(TransformGroup()).addListener(object())
