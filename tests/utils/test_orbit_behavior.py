"""OrbitBehavior on a SimpleUniverse's ViewingPlatform, driven by mouse events posted from its canvas: the
view platform transform after each gesture against Java3D's OrbitBehavior.integrateTransforms written out
with numpy (T(c) R T(0, 0, d - d0) T(c + offset) T(-c), R accumulating Rx(latitude) Ry(longitude)), the
one-frame delay of Java3D's post-then-frame wakeups, and the flags and settings."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    BoundingSphere,
    Canvas3D,
    ImageComponent,
    ImageComponent2D,
    Point3d,
    SimpleUniverse,
    Transform3D,
    Vector3d,
)
from scenegraph.behaviors.awt import InputEvent, MouseEvent, MouseWheelEvent
from scenegraph.exceptions import IllegalArgumentException
from scenegraph.utils.behaviors.vp import OrbitBehavior

EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)
LEFT, MIDDLE, RIGHT = InputEvent.BUTTON1_DOWN_MASK, InputEvent.BUTTON2_DOWN_MASK, InputEvent.BUTTON3_DOWN_MASK
NOMINAL = 1.0 / math.tan(math.pi / 8.0)


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def translation(v):
    m = np.eye(4)
    m[:3, 3] = v
    return m


class Orbit:
    """Java3D's OrbitBehavior state and integrateTransforms, in numpy (the expected values)."""

    def __init__(self, start: np.ndarray, center=(0.0, 0.0, 0.0)):
        self.center = np.array(center, dtype=float)
        self.reset(start)

    def reset(self, start):
        rotation = start[:3, :3]
        to_view = start[:3, 3] - self.center
        self.d = self.d0 = float(np.linalg.norm(to_view))
        self.rotate = np.eye(4)
        self.rotate[:3, :3] = rotation
        self.offset = np.linalg.inv(rotation) @ to_view

    def integrate(self, longitude=0.0, latitude=0.0):
        self.rotate = self.rotate @ rot_x(latitude) @ rot_y(longitude)
        t = self.rotate @ translation((0.0, 0.0, self.d - self.d0)) @ translation(self.center + self.offset)
        return translation(self.center) @ t @ translation(-self.center)


def setup(orbit=None, flags=0):
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 32, 32))
    universe = SimpleUniverse(canvas)
    platform = universe.getViewingPlatform()
    platform.setNominalViewingTransform()
    orbit = orbit if orbit is not None else OrbitBehavior(canvas, flags)
    orbit.setSchedulingBounds(EVERYWHERE)
    platform.setViewPlatformBehavior(orbit)
    universe.process_behaviors()  # it goes live: initialize
    return universe, canvas, platform, orbit


def view(platform) -> np.ndarray:
    t = Transform3D()
    platform.getViewPlatformTransform().getTransform(t)
    return np.array(t._m)


def gesture(universe, canvas, *events):
    """Post ``events`` from ``canvas``, then run two frames (Java3D: the post, then the frame that handles them)."""
    for event in events:
        universe.post_awt_event(event)
    universe.process_behaviors()
    universe.process_behaviors()


def press(canvas, x, y, button=MouseEvent.BUTTON1):
    return MouseEvent(canvas, MouseEvent.MOUSE_PRESSED, 0, 0, x, y, 1, False, button)


def drag(canvas, x, y, mask=LEFT):
    return MouseEvent(canvas, MouseEvent.MOUSE_DRAGGED, 0, mask, x, y, 0, False)


def test_setting_the_behavior_keeps_the_view_and_a_left_drag_orbits_the_center():
    universe, canvas, platform, orbit = setup()
    start = translation((0.0, 0.0, NOMINAL))
    assert np.allclose(view(platform), start, atol=1e-12)
    assert platform.getViewPlatformBehavior() is orbit
    expected = Orbit(start)
    gesture(universe, canvas, press(canvas, 100, 100))
    gesture(universe, canvas, drag(canvas, 110, 95))
    want = expected.integrate(longitude=10 * 0.01, latitude=-5 * 0.01)
    assert np.allclose(view(platform), want, atol=1e-12)
    # the eye stays at the same distance from the center
    assert math.isclose(float(np.linalg.norm(view(platform)[:3, 3])), NOMINAL, rel_tol=1e-12)
    gesture(universe, canvas, drag(canvas, 130, 95), drag(canvas, 131, 99))  # one frame: both drags
    want = expected.integrate(longitude=21 * 0.01, latitude=4 * 0.01)
    assert np.allclose(view(platform), want, atol=1e-12)


def test_events_take_effect_one_frame_after_they_arrive_and_other_sources_are_ignored():
    universe, canvas, platform, _orbit = setup()
    start = view(platform)
    gesture(universe, canvas, press(canvas, 0, 0))
    universe.post_awt_event(drag(canvas, 30, 0))
    universe.process_behaviors()  # in motion (woken every frame): handled in the next frame
    moved = view(platform)
    assert not np.allclose(moved, start)
    universe.process_behaviors()  # a frame without events: motion ends, it waits for events again
    universe.post_awt_event(drag(canvas, 60, 0))
    universe.process_behaviors()  # idle: the frame the event arrives in only queues it (Java3D's post)
    assert np.array_equal(view(platform), moved)
    universe.process_behaviors()  # the frame after: handled
    assert not np.allclose(view(platform), moved)
    moved = view(platform)
    other = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    gesture(universe, canvas, drag(other, 90, 40), MouseEvent(None, MouseEvent.MOUSE_DRAGGED, 0, LEFT, 90, 40))
    assert np.array_equal(view(platform), moved)


def test_middle_drag_and_wheel_zoom_right_drag_translates():
    universe, canvas, platform, _orbit = setup()
    expected = Orbit(view(platform))
    gesture(universe, canvas, press(canvas, 50, 50, MouseEvent.BUTTON2))
    gesture(universe, canvas, drag(canvas, 50, 60, MIDDLE))  # down: farther, 0.01 per pixel
    expected.d += 10 * 0.01
    assert np.allclose(view(platform), expected.integrate(), atol=1e-12)
    wheel = MouseWheelEvent(canvas, MouseEvent.MOUSE_WHEEL, 0, 0, 50, 60, 0, False, 0, 3, -1)
    gesture(universe, canvas, wheel)  # one click towards the screen: 50 * 0.01 closer
    expected.d += -50 * 0.01
    assert np.allclose(view(platform), expected.integrate(), atol=1e-12)
    gesture(universe, canvas, press(canvas, 50, 60, MouseEvent.BUTTON3))
    gesture(universe, canvas, drag(canvas, 60, 55, RIGHT))
    expected.offset = expected.offset + np.array([10 * 0.01, 5 * 0.01, 0.0])
    assert np.allclose(view(platform), expected.integrate(), atol=1e-12)


def test_rotation_center_reverse_and_factors():
    universe, canvas, platform, orbit = setup()
    orbit.setRotationCenter(Point3d(0.5, 0.0, 0.0))
    orbit.setReverseRotate(True)
    orbit.setRotFactors(2.0, 0.5)
    assert (orbit.getRotXFactor(), orbit.getRotYFactor()) == (2.0, 0.5)
    center = Point3d()
    orbit.getRotationCenter(center)
    assert (center.x, center.y, center.z) == (0.5, 0.0, 0.0)
    # the center was set after setViewPlatformBehavior read the view: Java3D keeps the distance and offset
    # it read then (about (0, 0, 0)), so the first integration puts the view at center + offset
    gesture(universe, canvas, press(canvas, 0, 0))
    assert np.allclose(view(platform), translation((0.5, 0.0, NOMINAL)), atol=1e-12)
    gesture(universe, canvas, drag(canvas, 7, 3))
    expected = Orbit(translation((0.0, 0.0, NOMINAL)), center=(0.5, 0.0, 0.0))
    expected.d = expected.d0 = NOMINAL
    expected.offset = np.array([0.0, 0.0, NOMINAL])
    want = expected.integrate(longitude=-7 * 0.02, latitude=-3 * 0.005)  # reversed, with the factors
    assert np.allclose(view(platform), want, atol=1e-12)


def test_stop_zoom_holds_the_minimum_radius_and_disabled_actions_do_nothing():
    universe, canvas, platform, orbit = setup(flags=OrbitBehavior.STOP_ZOOM | OrbitBehavior.DISABLE_ROTATE)
    orbit.setMinRadius(1.0)
    assert orbit.getMinRadius() == 1.0 and not orbit.getRotateEnable()
    start = view(platform)
    gesture(universe, canvas, press(canvas, 0, 0))
    gesture(universe, canvas, drag(canvas, 40, 0))  # left drag: rotation is disabled
    assert np.allclose(view(platform), start, atol=1e-12)
    gesture(universe, canvas, press(canvas, 0, 0, MouseEvent.BUTTON2))
    gesture(universe, canvas, drag(canvas, 0, -400, MIDDLE))  # 4 units closer: stops at radius 1
    assert math.isclose(float(view(platform)[2, 3]), 1.0, rel_tol=1e-12)
    with pytest.raises(IllegalArgumentException, match="setMinRadius"):
        orbit.setMinRadius(-0.5)


def test_a_view_moved_by_someone_else_is_taken_as_the_new_start():
    universe, canvas, platform, _orbit = setup()
    moved = Transform3D()
    moved.rotY(0.4)
    moved.setTranslation(Vector3d(1.0, 0.0, 3.0))
    platform.getViewPlatformTransform().setTransform(moved)
    start = view(platform)
    gesture(universe, canvas, press(canvas, 0, 0))
    assert np.allclose(view(platform), start, atol=1e-12)  # re-read, nothing changed
    gesture(universe, canvas, drag(canvas, 5, 0))
    expected = Orbit(start)
    assert np.allclose(view(platform), expected.integrate(longitude=0.05), atol=1e-12)


def test_replacing_and_removing_the_behavior():
    universe, canvas, platform, orbit = setup()
    second = OrbitBehavior(canvas, OrbitBehavior.REVERSE_ALL)
    second.setSchedulingBounds(EVERYWHERE)
    platform.setViewPlatformBehavior(second)
    assert platform.getViewPlatformBehavior() is second and orbit.getViewingPlatform() is None
    platform.setViewPlatformBehavior(None)
    assert platform.getViewPlatformBehavior() is None and second.getViewingPlatform() is None
    with pytest.raises(TypeError, match="ViewPlatformBehavior"):
        platform.setViewPlatformBehavior("orbit")
    with pytest.raises(TypeError, match="Canvas3D c is None"):
        OrbitBehavior(None, OrbitBehavior.STOP_ZOOM)
