"""Java3D's mouse manipulators driven by posted AWT mouse events: the transforms they set, step by step,
against the arithmetic of Java3D's MouseRotate / MouseTranslate / MouseZoom / MouseWheelZoom written out
here with numpy (rotX(dy * 0.03) and rotY(dx * 0.03) pre-multiplied about the origin, translation kept;
(dx * 0.02, -dy * 0.02, 0); dy * 0.04 along z; units * 0.1), and the event rules (buttons through
Meta/Alt, the first drag only remembered, MANUAL_WAKEUP, INVERT_INPUT, listener mode)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    BoundingSphere,
    BranchGroup,
    Canvas3D,
    ImageComponent,
    ImageComponent2D,
    Point3d,
    SimpleUniverse,
    Transform3D,
    TransformGroup,
    Vector3d,
)
from scenegraph.behaviors.awt import InputEvent, KeyEvent, MouseEvent, MouseWheelEvent
from scenegraph.exceptions import IllegalArgumentException, IllegalStateException
from scenegraph.utils.behaviors.mouse import (
    MouseBehavior,
    MouseBehaviorCallback,
    MouseRotate,
    MouseTranslate,
    MouseWheelZoom,
    MouseZoom,
)

EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)
LEFT, MIDDLE, RIGHT = InputEvent.BUTTON1_DOWN_MASK, InputEvent.BUTTON2_DOWN_MASK, InputEvent.BUTTON3_DOWN_MASK


def universe_with(behavior, start=None):
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 32, 32))
    universe = SimpleUniverse(canvas)
    tg = TransformGroup() if start is None else TransformGroup(Transform3D(start))
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_READ)
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    if behavior.getTransformGroup() is None:
        behavior.setTransformGroup(tg)
    behavior.setSchedulingBounds(EVERYWHERE)
    root = BranchGroup()
    root.addChild(tg)
    root.addChild(behavior)
    universe.addBranchGraph(root)
    universe.process_behaviors()  # initialize
    return universe, canvas, behavior.getTransformGroup()


def send(universe, *events):
    for event in events:
        universe.post_awt_event(event)
    universe.process_behaviors()


def press(x, y, button=MouseEvent.BUTTON1, source=None):
    return MouseEvent(source, MouseEvent.MOUSE_PRESSED, 0, 0, x, y, 1, False, button)


def drag(x, y, mask=LEFT, source=None):
    return MouseEvent(source, MouseEvent.MOUSE_DRAGGED, 0, mask, x, y, 0, False)


def release(x, y, button=MouseEvent.BUTTON1, source=None):
    return MouseEvent(source, MouseEvent.MOUSE_RELEASED, 0, 0, x, y, 1, False, button)


def matrix(tg) -> np.ndarray:
    t = Transform3D()
    tg.getTransform(t)
    return np.array(t._m)


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def rotated(m, dx, dy, factor=0.03, invert=False):
    """Java3D MouseRotate.doProcess on matrix ``m`` for a drag of (dx, dy)."""
    moved = m.copy()
    moved[:3, 3] = 0.0
    rx, ry = rot_x(dy * factor), rot_y(dx * factor)
    moved = (moved @ rx @ ry) if invert else (ry @ (rx @ moved))
    moved[:3, 3] = m[:3, 3]
    return moved


# -- the events --------------------------------------------------------------------------------------------
def test_mouse_event_modifiers_are_completed_as_awt_does():
    right = MouseEvent(None, MouseEvent.MOUSE_DRAGGED, 0, RIGHT, 3, 4)
    assert right.isMetaDown() and not right.isAltDown() and right.getModifiers() == InputEvent.BUTTON3_MASK
    middle = MouseEvent(None, MouseEvent.MOUSE_DRAGGED, 0, MIDDLE, 3, 4)
    assert middle.isAltDown() and not middle.isMetaDown()
    old_style = MouseEvent(None, MouseEvent.MOUSE_PRESSED, 0, InputEvent.BUTTON1_MASK | InputEvent.SHIFT_MASK, 1, 2)
    assert old_style.getButton() == MouseEvent.BUTTON1 and old_style.isShiftDown()
    assert old_style.getModifiersEx() & InputEvent.BUTTON1_DOWN_MASK and old_style.getModifiersEx() & InputEvent.SHIFT_DOWN_MASK
    pressed = press(5, 6, MouseEvent.BUTTON3)
    assert pressed.isMetaDown() and (pressed.getX(), pressed.getY(), pressed.getClickCount()) == (5, 6, 1)
    wheel = MouseWheelEvent(None, MouseEvent.MOUSE_WHEEL, 0, 0, 0, 0, 0, False, MouseWheelEvent.WHEEL_UNIT_SCROLL, 3, -2)
    assert wheel.getUnitsToScroll() == -6
    key = KeyEvent(None, KeyEvent.KEY_PRESSED, 0, InputEvent.ALT_MASK, KeyEvent.VK_LEFT, KeyEvent.CHAR_UNDEFINED)
    assert key.isAltDown() and key.getKeyCode() == 37 and key.getModifiersEx() == InputEvent.ALT_DOWN_MASK
    with pytest.raises(IllegalArgumentException, match="invalid button"):
        MouseEvent(None, MouseEvent.MOUSE_PRESSED, 0, 0, 0, 0, 1, False, 7)
    with pytest.raises(TypeError, match="x must be an int"):
        MouseEvent(None, MouseEvent.MOUSE_DRAGGED, 0, 0, 1.5, 0)
    with pytest.raises(TypeError, match="keyChar"):
        KeyEvent(None, KeyEvent.KEY_TYPED, 0, 0, 0, "ab")


# -- MouseRotate -------------------------------------------------------------------------------------------
def test_mouse_rotate_turns_about_the_origin_keeping_the_translation():
    start = translation(0.5, -0.25, 1.0) @ rot_y(0.3)
    universe, _canvas, tg = universe_with(MouseRotate(), start)
    expected = start.copy()
    send(universe, press(100, 100))
    send(universe, drag(104, 101))  # the first drag after setTransformGroup is only remembered (reset)
    assert np.allclose(matrix(tg), expected, atol=1e-12)
    last = (104, 101)
    for x, y in ((110, 97), (113, 97), (120, 105)):
        expected = rotated(expected, x - last[0], y - last[1])
        send(universe, drag(x, y))
        assert np.allclose(matrix(tg), expected, atol=1e-12)
        last = (x, y)
    # a right or middle drag is not a rotation; after the release, drags do nothing
    before = matrix(tg)
    send(universe, drag(140, 140, RIGHT))
    send(universe, drag(150, 150, MIDDLE))
    send(universe, release(150, 150))
    send(universe, drag(170, 160))
    assert np.array_equal(matrix(tg), before)
    # within one frame the criteria are handled in the WakeupOr's order: DRAGGED before PRESSED/RELEASED
    send(universe, press(170, 160))
    send(universe, drag(175, 160), release(175, 160))
    assert np.allclose(matrix(tg), rotated(before, 5, 0), atol=1e-12)


def test_mouse_rotate_invert_input_and_factors():
    behavior = MouseRotate(MouseBehavior.INVERT_INPUT)
    behavior.setFactor(0.01, 0.02)
    start = translation(0.0, 1.0, 0.0)
    universe, _canvas, tg = universe_with(behavior, start)
    assert (behavior.getXFactor(), behavior.getYFactor()) == (-0.01, -0.02)
    send(universe, press(10, 10))
    send(universe, drag(11, 11))  # reset
    send(universe, drag(21, 16))
    moved = start.copy()
    moved[:3, 3] = 0.0
    moved = moved @ rot_x(5 * -0.02) @ rot_y(10 * -0.01)
    moved[:3, 3] = start[:3, 3]
    assert np.allclose(matrix(tg), moved, atol=1e-12)


def test_only_the_last_event_of_each_kind_in_a_frame_counts():
    universe, _canvas, tg = universe_with(MouseRotate())
    send(universe, press(0, 0))
    send(universe, drag(1, 0))
    send(universe, drag(5, 0), drag(9, 0), drag(30, 0))  # one frame: the last drag, from (1, 0)
    assert np.allclose(matrix(tg), rotated(np.eye(4), 29, 0), atol=1e-12)


def test_manual_wakeup_needs_wakeup_and_a_release_ends_it():
    behavior = MouseRotate(MouseBehavior.MANUAL_WAKEUP)
    universe, _canvas, tg = universe_with(behavior)
    send(universe, press(0, 0), drag(10, 0))
    send(universe, drag(20, 0))
    assert np.array_equal(matrix(tg), np.eye(4))  # button down, but no wakeup()
    behavior.wakeup()
    send(universe, drag(21, 0))  # reset
    send(universe, drag(31, 0))
    assert np.allclose(matrix(tg), rotated(np.eye(4), 10, 0), atol=1e-12)
    send(universe, release(31, 0))
    send(universe, drag(60, 0))
    assert np.allclose(matrix(tg), rotated(np.eye(4), 10, 0), atol=1e-12)


# -- MouseTranslate, MouseZoom, MouseWheelZoom ---------------------------------------------------------------
def test_mouse_translate_moves_in_x_and_minus_y_with_the_right_button_and_skips_jumps():
    universe, _canvas, tg = universe_with(MouseTranslate())
    send(universe, press(50, 50, MouseEvent.BUTTON3))
    send(universe, drag(52, 51, RIGHT))  # reset
    send(universe, drag(57, 48, RIGHT))
    assert np.allclose(matrix(tg), translation(5 * 0.02, 3 * 0.02, 0.0), atol=1e-12)
    send(universe, drag(157, 48, RIGHT))  # a jump of 100 px: only remembered
    send(universe, drag(160, 50, RIGHT))
    assert np.allclose(matrix(tg), translation(8 * 0.02, 1 * 0.02, 0.0), atol=1e-12)
    before = matrix(tg)
    send(universe, drag(170, 50, LEFT))  # not Meta: not a translation
    assert np.array_equal(matrix(tg), before)


def test_mouse_zoom_moves_along_z_with_the_middle_button():
    start = rot_y(0.5)
    universe, _canvas, tg = universe_with(MouseZoom(), start)
    send(universe, press(0, 0, MouseEvent.BUTTON2))
    send(universe, drag(0, 1, MIDDLE))
    send(universe, drag(3, 11, MIDDLE))
    assert np.allclose(matrix(tg), translation(0.0, 0.0, 10 * 0.04) @ start, atol=1e-12)
    inverted = MouseZoom(MouseBehavior.INVERT_INPUT)
    universe, _canvas, tg = universe_with(inverted, start)
    send(universe, press(0, 0, MouseEvent.BUTTON2))
    send(universe, drag(0, 1, MIDDLE))
    send(universe, drag(0, 6, MIDDLE))
    assert inverted.getFactor() == -0.04
    assert np.allclose(matrix(tg), start @ translation(0.0, 0.0, 5 * -0.04), atol=1e-12)


def test_mouse_wheel_zoom_moves_along_z_by_units_to_scroll():
    behavior = MouseWheelZoom()
    universe, _canvas, tg = universe_with(behavior)

    def wheel(rotation, kind=MouseWheelEvent.WHEEL_UNIT_SCROLL):
        return MouseWheelEvent(None, MouseEvent.MOUSE_WHEEL, 0, 0, 0, 0, 0, False, kind, 3, rotation)

    send(universe, wheel(1))  # the first one only clears the reset
    assert np.array_equal(matrix(tg), np.eye(4))
    send(universe, wheel(2))
    assert np.allclose(matrix(tg), translation(0.0, 0.0, 6 * 0.1), atol=1e-12)
    send(universe, wheel(-1))
    assert np.allclose(matrix(tg), translation(0.0, 0.0, 3 * 0.1), atol=1e-12)
    send(universe, wheel(5, MouseWheelEvent.WHEEL_BLOCK_SCROLL))  # block scrolling: 0 units
    assert np.allclose(matrix(tg), translation(0.0, 0.0, 3 * 0.1), atol=1e-12)


def test_callbacks_and_transform_changed_see_each_new_transform():
    seen = []

    class Watch(MouseBehaviorCallback):
        def transformChanged(self, type, transform):  # noqa: A002,N802 - a Java-style override
            seen.append(("callback", type, np.array(transform._m)))

    class Rotator(MouseRotate):
        def transformChanged(self, transform):  # noqa: N802
            seen.append(("override", np.array(transform._m)))

    behavior = Rotator()
    behavior.setupCallback(Watch())
    universe, _canvas, tg = universe_with(behavior)
    send(universe, press(0, 0))
    send(universe, drag(1, 1))
    send(universe, drag(4, 3))
    assert [s[0] for s in seen] == ["override", "callback"] and seen[1][1] == MouseBehaviorCallback.ROTATE
    assert np.array_equal(seen[0][1], matrix(tg)) and np.array_equal(seen[1][2], matrix(tg))


def test_listener_mode_takes_its_components_events_in_order_with_drags_consolidated():
    behavior = MouseTranslate(None)
    universe, canvas, tg = universe_with(behavior)
    send(universe, press(0, 0, MouseEvent.BUTTON3, canvas), drag(1, 0, RIGHT, canvas))
    assert np.array_equal(matrix(tg), np.eye(4))  # no component yet: nothing heard
    behavior.addListener(canvas)
    other = object()
    # one frame: press, drags (consolidated into the last), a drag from another component (ignored)
    send(universe, press(0, 0, MouseEvent.BUTTON3, canvas), drag(2, 0, RIGHT, canvas), drag(7, 0, RIGHT, other))
    send(universe, drag(4, 0, RIGHT, canvas), drag(6, 2, RIGHT, canvas), drag(9, 4, RIGHT, canvas))
    assert np.allclose(matrix(tg), translation(7 * 0.02, -4 * 0.02, 0.0), atol=1e-12)
    with pytest.raises(IllegalStateException, match="addListener"):
        MouseRotate().addListener(canvas)


def test_bad_constructor_arguments_and_a_missing_group_are_named():
    with pytest.raises(TypeError, match="MouseRotate takes"):
        MouseRotate(1.5)
    with pytest.raises(TypeError, match="second argument"):
        MouseZoom(None, "x")
    with pytest.raises(TypeError, match="setTransformGroup takes a TransformGroup"):
        MouseRotate().setTransformGroup(Vector3d())
    behavior = MouseRotate()
    universe, _canvas, tg = universe_with(behavior)
    behavior.setTransformGroup(None)
    send(universe, press(0, 0))
    send(universe, drag(1, 0))  # (reset)
    with pytest.warns(Warning, match="IllegalStateException.*no TransformGroup to move"):  # the scheduler's report
        send(universe, drag(5, 0))
