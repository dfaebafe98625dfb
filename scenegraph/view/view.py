"""The Java3D view model: View, PhysicalBody, PhysicalEnvironment, Screen3D and the camera they make.

Java3D does not take a camera: it derives one, per Canvas3D, from the View's
policies, the physical screen (Screen3D), the user's body and environment and
the ViewPlatform's place in the scene (``CanvasViewCache.java``).
:func:`compute_camera` follows that derivation (``CanvasViewCache``) and hands the
result to a backend as plain :class:`~scenegraph.render_data.CameraData`;
:meth:`Canvas3D.get_vworld_projection` exposes Java3D's own projection matrix.

With the defaults (NOMINAL_HEAD attach, RELATIVE_TO_FIELD_OF_VIEW eyepoint,
SCALE_SCREEN_SIZE, PHYSICAL_WORLD resize) the eye sits at the ViewPlatform
origin looking down -Z, the horizontal field of view is ``fieldOfView``, the
window spans x in [-1, 1] (ViewPlatform units) at distance 1/tan(fov/2), and
the PHYSICAL_EYE clip distances (meters) become ``2·d / physicalScreenWidth``
ViewPlatform units.

Differences from Java3D
-----------------------
* HMD_VIEW, compatibility mode and head tracking are not modelled:
  :func:`compute_camera` raises NotImplementedError for the first two, and
  tracking is never active (there are no Sensors to read).
* A Screen3D whose size or physical size was never set (an off-screen one)
  behaves like a 1280x1024 screen at 90 dpi instead of making the render throw
  IllegalStateException.
* Policy setters raise IllegalArgumentException for values outside the
  documented constants (Java3D stores any int, except for the view and
  projection policies).
* ``setFieldOfView`` takes only angles in (0, π) and the clip distance
  setters only finite distances, > 0 when the plane's policy measures from
  the eye (PHYSICAL_EYE, VIRTUAL_EYE): IllegalArgumentException.  A front
  plane that ends up at or behind the back plane (or behind the eye) raises
  IllegalStateException, naming both distances, at the render that uses
  them.  Java3D stores any value and calls the result "undefined behavior"
  (``View.setFrontClipDistance``); in practice nothing is drawn.
* The Java3D names spelled with ``3D`` (``addCanvas3D``, ``getScreen3D``...)
  are listed in :mod:`scenegraph._naming`, so that the snake_case
  method ``add_canvas3d`` gets the exact Java twin ``addCanvas3D``.
"""

from __future__ import annotations

import math
import numbers
from collections import namedtuple

import numpy as np

from .._naming import JavaNames, camel_name, java_property
from ..exceptions import (
    BadTransformException,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    RestrictedAccessException,
)
from ..nodes.leaf import ViewPlatform
from ..core.scene_graph_object import Enumeration
from ..render.data import CameraData
from ..render._environment import activation_sphere
from ..math.transform3d import Transform3D
from ..math.vecmath import Point3d

__all__ = ["Dimension", "PhysicalBody", "PhysicalEnvironment", "Screen3D", "View", "compute_camera"]


METERS_PER_PIXEL = 0.0254 / 90.0
"""Java3D's assumed pixel pitch: 90 dpi (``Screen3D.METERS_PER_PIXEL``)."""
DEFAULT_SCREEN_SIZE = (1280, 1024)
"""The screen an unsized (off-screen) Screen3D stands for, in pixels."""

Dimension = namedtuple("Dimension", "width height")
Dimension.__doc__ = "``java.awt.Dimension``: a (width, height) pair in pixels."


# -- coercions ---------------------------------------------------------------------------------


def _float(owner, what, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(
            f"{type(owner).__name__}.{what} expects a float, got {type(value).__name__} {value!r}"
        )
    return float(value)


def _field_of_view(owner, what, value) -> float:
    """A field of view in (0, π) radians (NaN fails too)."""
    value = _float(owner, what, value)
    if not 0.0 < value < math.pi:
        raise IllegalArgumentException(
            f"{type(owner).__name__}.{what}({value!r}): the field of view must be in (0, π) radians"
        )
    return value


_field_of_view.doc = "radians, in (0, π)"


def _clip_distance(plane: str):
    """Coercion of the ``plane`` ('front' / 'back') clip distance: finite, > 0 under an eye policy."""

    def coerce(owner, what, value):
        value = _float(owner, what, value)
        if not math.isfinite(value):
            raise IllegalArgumentException(f"{type(owner).__name__}.{what}({value!r}): must be finite")
        policy = getattr(owner, f"_{plane}_clip_policy")
        if value <= 0.0 and policy in (View.PHYSICAL_EYE, View.VIRTUAL_EYE):
            raise IllegalArgumentException(
                f"{type(owner).__name__}.{what}({value!r}): must be > 0 under the {plane} clip policy "
                f"{_POLICY_NAMES[policy]}, which measures from the eye"
            )
        return value

    coerce.doc = "finite; > 0 when measured from the eye"
    return coerce


_POLICY_NAMES = {0: "VIRTUAL_SCREEN", 1: "PHYSICAL_SCREEN", 2: "VIRTUAL_EYE", 3: "PHYSICAL_EYE"}


def _bool(owner, what, value) -> bool:
    if not isinstance(value, (bool, numbers.Integral, np.bool_)):
        raise TypeError(f"{type(owner).__name__}.{what} expects a bool, got {type(value).__name__} {value!r}")
    return bool(value)


def _choice(*names: str):
    """Coercion to an int equal to one of the named class constants (else IllegalArgumentException)."""

    def coerce(owner, what, value):
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise TypeError(
                f"{type(owner).__name__}.{what} expects an int, got {type(value).__name__} {value!r}"
            )
        allowed = {getattr(owner, n): n for n in names}
        if int(value) not in allowed:
            listed = ", ".join(f"{n}={v}" for v, n in allowed.items())
            raise IllegalArgumentException(f"{type(owner).__name__}.{what}({value}): must be one of {listed}")
        return int(value)

    coerce.doc = "one of " + ", ".join(names)
    return coerce


def _pair(stem: str, coerce, doc: str):
    """A plain ``get_<stem>``/``set_<stem>`` pair over ``self._<stem>`` (no capability bits here)."""
    attr, jget, jset = "_" + stem, camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self):
        return getattr(self, attr)

    def setter(self, value):
        setattr(self, attr, coerce(self, jset, value))

    getter.__name__ = getter.__qualname__ = "get_" + stem
    setter.__name__ = setter.__qualname__ = "set_" + stem
    getter.__doc__ = f"Java3D ``{jget}()``: {doc}."
    setter.__doc__ = f"Java3D ``{jset}()``: set {doc}" + (
        f" ({coerce.doc})." if hasattr(coerce, "doc") else "."
    )
    return getter, setter


def _index_coerce(owner, what, value) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{type(owner).__name__}.{what} expects an int index, got {value!r}")
    return int(value)


def _point(value, what) -> tuple[float, float, float]:
    try:
        x, y, z = (
            (float(value.x), float(value.y), float(value.z)) if hasattr(value, "x") else map(float, value)
        )
    except (TypeError, ValueError):
        raise TypeError(f"{what} expects a Point3d or 3 numbers, got {value!r}") from None
    return (x, y, z)


def _fill_point(target, values):
    """Copy ``values`` into ``target`` (a Point3d) and return it, or a new Point3d."""
    if target is None:
        return Point3d(*values)
    target.set(Point3d(*values))
    return target


def _point_pair(stem: str, doc: str):
    """``get_<stem>(position=None) -> Point3d`` (fills ``position``) and ``set_<stem>(position)``."""
    attr, jget, jset = "_" + stem, camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self, position=None):
        return _fill_point(position, getattr(self, attr))

    def setter(self, position):
        setattr(self, attr, _point(position, jset))

    getter.__name__ = getter.__qualname__ = "get_" + stem
    setter.__name__ = setter.__qualname__ = "set_" + stem
    getter.__doc__ = f"Java3D ``{jget}(Point3d)``: {doc}; fills ``position`` when given and returns it."
    setter.__doc__ = f"Java3D ``{jset}(Point3d)``: set {doc}."
    return getter, setter


def _rigid_copy(t, what) -> Transform3D:
    if not isinstance(t, Transform3D):
        raise TypeError(f"{what} expects a Transform3D, got {type(t).__name__}")
    if not t.get_type() & Transform3D.RIGID:
        raise BadTransformException(f"{what}: the transform is not rigid\n{t.to_array()}")
    return Transform3D(t)


def _transform_pair(stem: str, doc: str):
    """``get_<stem>(t=None) -> Transform3D`` (fills ``t``) and ``set_<stem>(t)`` (rigid only)."""
    attr, jget, jset = "_" + stem, camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self, t=None):
        if t is None:
            return Transform3D(getattr(self, attr))
        t.set(getattr(self, attr))
        return t

    def setter(self, t):
        setattr(self, attr, _rigid_copy(t, jset))

    getter.__name__ = getter.__qualname__ = "get_" + stem
    setter.__name__ = setter.__qualname__ = "set_" + stem
    getter.__doc__ = f"Java3D ``{jget}(Transform3D)``: {doc}; fills ``t`` when given and returns it."
    setter.__doc__ = f"Java3D ``{jset}(Transform3D)``: set {doc} (BadTransformException unless rigid)."
    return getter, setter


# -- Screen3D ----------------------------------------------------------------------------------


class Screen3D(JavaNames):
    """Java3D ``Screen3D``: the physical screen a Canvas3D is on (size in pixels and meters).

    There is no public constructor: get it from ``canvas.get_screen3d()``.
    On-screen canvases of one GraphicsConfiguration share a Screen3D of the
    configuration's size; each off-screen canvas has its own, of size (0, 0)
    and physical size 0 until set.  Defaults: physical size = pixels·0.0254/90
    m; tracker-base-to-image-plate and head-tracker-to-image-plate transforms
    identity.

    Differences from Java3D: an off-screen Screen3D left at size (0, 0) or
    physical size 0 is rendered as a 1280x1024 screen at 90 dpi
    (0.361244 m x 0.288996 m) instead of raising IllegalStateException.
    """

    def __init__(self, *args, **kwargs):
        raise TypeError(
            "Screen3D has no public constructor: use canvas.get_screen3d() (canvas.getScreen3D())"
        )

    @classmethod
    def _create(cls, off_screen: bool, width: int = 0, height: int = 0) -> Screen3D:
        screen = object.__new__(cls)
        screen._off_screen = bool(off_screen)
        screen._size = Dimension(int(width), int(height))
        screen._physical_screen_width = width * METERS_PER_PIXEL
        screen._physical_screen_height = height * METERS_PER_PIXEL
        screen._tracker_base_to_image_plate = Transform3D()
        screen._head_tracker_to_left_image_plate = Transform3D()
        screen._head_tracker_to_right_image_plate = Transform3D()
        return screen

    def get_size(self, rv=None) -> Dimension:
        """The size in pixels, as a Dimension ``(width, height)``; ``rv`` (a list) is filled when given."""
        if rv is not None:
            rv[:] = list(self._size)
            return rv
        return self._size

    def set_size(self, width, height=None) -> None:
        """Set the size in pixels of an off-screen Screen3D: ``set_size(w, h)`` or ``set_size(Dimension)``.

        Raises IllegalStateException for an on-screen Screen3D.
        """
        if not self._off_screen:
            raise IllegalStateException("Screen3D.setSize: this Screen3D is not in off-screen mode")
        if height is None:
            width, height = width
        self._size = Dimension(int(width), int(height))

    def set_physical_screen_width(self, width: float) -> None:
        """Set the screen's physical width in meters."""
        self._physical_screen_width = _float(self, "setPhysicalScreenWidth", width)

    def get_physical_screen_width(self) -> float:
        return self._physical_screen_width

    def set_physical_screen_height(self, height: float) -> None:
        """Set the screen's physical height in meters."""
        self._physical_screen_height = _float(self, "setPhysicalScreenHeight", height)

    def get_physical_screen_height(self) -> float:
        return self._physical_screen_height

    get_tracker_base_to_image_plate, set_tracker_base_to_image_plate = _transform_pair(
        "tracker_base_to_image_plate", "the tracker-base to image-plate calibration transform"
    )
    get_head_tracker_to_left_image_plate, set_head_tracker_to_left_image_plate = _transform_pair(
        "head_tracker_to_left_image_plate", "the head-tracker to left image-plate transform (HMD_VIEW)"
    )
    get_head_tracker_to_right_image_plate, set_head_tracker_to_right_image_plate = _transform_pair(
        "head_tracker_to_right_image_plate", "the head-tracker to right image-plate transform (HMD_VIEW)"
    )

    def _effective(self) -> tuple[int, int, float, float]:
        """(pixels wide, pixels high, meters wide, meters high) used for rendering (see class doc)."""
        width, height = self._size
        if width <= 0 or height <= 0:
            width, height = DEFAULT_SCREEN_SIZE
        pw = self._physical_screen_width if self._physical_screen_width > 0 else width * METERS_PER_PIXEL
        ph = self._physical_screen_height if self._physical_screen_height > 0 else height * METERS_PER_PIXEL
        return width, height, pw, ph

    size = property(lambda self: self.get_size(), doc="Read-only: get_size().")
    physical_screen_width = java_property("get_physical_screen_width", "set_physical_screen_width")
    physical_screen_height = java_property("get_physical_screen_height", "set_physical_screen_height")

    def __str__(self) -> str:
        return (
            f"Screen3D: size = ({self._size.width} x {self._size.height}), physical size = "
            f"({self._physical_screen_width}m x {self._physical_screen_height}m)"
        )

    __repr__ = __str__


# -- PhysicalBody / PhysicalEnvironment ----------------------------------------------------------


class PhysicalBody(JavaNames):
    """Java3D ``PhysicalBody``: the user's head, in head coordinates (meters).

    ``PhysicalBody()``, ``PhysicalBody(left_eye, right_eye)``,
    ``PhysicalBody(left_eye, right_eye, left_ear, right_ear)``.  Defaults: eyes
    (∓0.033, 0, 0), ears (∓0.080, -0.030, 0.095), nominal eye height from
    ground 1.68, nominal eye offset from nominal screen 0.4572, head to head
    tracker a translation (0, 0.020, 0.035) (the code's value, set by
    ``initHeadToHeadTracker``; the javadoc says identity).
    """

    def __init__(self, left_eye=None, right_eye=None, left_ear=None, right_ear=None) -> None:
        if (left_eye is None) != (right_eye is None) or (left_ear is None) != (right_ear is None):
            raise TypeError(
                "PhysicalBody takes (), (leftEye, rightEye) or (leftEye, rightEye, leftEar, rightEar)"
            )
        self._left_eye_position = (-0.033, 0.0, 0.0)
        self._right_eye_position = (0.033, 0.0, 0.0)
        self._left_ear_position = (-0.080, -0.030, 0.095)
        self._right_ear_position = (0.080, -0.030, 0.095)
        self._nominal_eye_height_from_ground = 1.68
        self._nominal_eye_offset_from_nominal_screen = 0.4572
        self._head_to_head_tracker = Transform3D()
        self._head_to_head_tracker.set_translation((0.0, 0.020, 0.035))
        if left_eye is not None:
            self.set_left_eye_position(left_eye)
            self.set_right_eye_position(right_eye)
        if left_ear is not None:
            self.set_left_ear_position(left_ear)
            self.set_right_ear_position(right_ear)

    get_left_eye_position, set_left_eye_position = _point_pair("left_eye_position", "the left eye's position")
    get_right_eye_position, set_right_eye_position = _point_pair(
        "right_eye_position", "the right eye's position"
    )
    get_left_ear_position, set_left_ear_position = _point_pair("left_ear_position", "the left ear's position")
    get_right_ear_position, set_right_ear_position = _point_pair(
        "right_ear_position", "the right ear's position"
    )
    get_nominal_eye_height_from_ground, set_nominal_eye_height_from_ground = _pair(
        "nominal_eye_height_from_ground", _float, "the eye height above the ground, used by NOMINAL_FEET"
    )
    get_nominal_eye_offset_from_nominal_screen, set_nominal_eye_offset_from_nominal_screen = _pair(
        "nominal_eye_offset_from_nominal_screen",
        _float,
        "the nominal eye to screen distance (replaced by the derived eye under RELATIVE_TO_FIELD_OF_VIEW)",
    )
    get_head_to_head_tracker, set_head_to_head_tracker = _transform_pair(
        "head_to_head_tracker", "the head to head-tracker calibration transform"
    )

    def __str__(self) -> str:
        return (
            f"eyePosition = ({self._left_eye_position}, {self._right_eye_position})\n"
            f"earPosition = ({self._left_ear_position}, {self._right_ear_position})"
        )


class PhysicalEnvironment(JavaNames):
    """Java3D ``PhysicalEnvironment``: the room, trackers and audio device.

    ``PhysicalEnvironment(sensor_count=3)``.  Defaults: sensors all None, head
    index 0, right hand 1, left hand 2, dominant hand 1, non-dominant hand 2,
    tracking not available, no audio device, no input devices, coexistence to
    tracker base identity, coexistence centre in pworld policy
    ``View.NOMINAL_SCREEN``.

    Differences from Java3D: sensors and input devices are stored but never
    read (there is no head tracking); input devices are not checked for a
    processing mode.
    """

    NOMINAL_HEAD = ViewPlatform.NOMINAL_HEAD
    NOMINAL_FEET = ViewPlatform.NOMINAL_FEET
    NOMINAL_SCREEN = ViewPlatform.NOMINAL_SCREEN

    def __init__(self, sensor_count: int = 3) -> None:
        self._sensors = [None] * int(sensor_count)
        self._head_index, self._right_hand_index, self._left_hand_index = 0, 1, 2
        self._dominant_hand_index, self._non_dominant_hand_index = 1, 2
        self._audio_device = None
        self._input_devices: list = []
        self._coexistence_to_tracker_base = Transform3D()
        self._coexistence_center_in_pworld_policy = ViewPlatform.NOMINAL_SCREEN

    get_head_index, set_head_index = _pair("head_index", _index_coerce, "the sensor index of the head")
    get_right_hand_index, set_right_hand_index = _pair(
        "right_hand_index", _index_coerce, "the right hand's index"
    )
    get_left_hand_index, set_left_hand_index = _pair(
        "left_hand_index", _index_coerce, "the left hand's index"
    )
    get_dominant_hand_index, set_dominant_hand_index = _pair(
        "dominant_hand_index", _index_coerce, "the dominant hand's sensor index"
    )
    get_non_dominant_hand_index, set_non_dominant_hand_index = _pair(
        "non_dominant_hand_index", _index_coerce, "the non-dominant hand's sensor index"
    )
    get_coexistence_to_tracker_base, set_coexistence_to_tracker_base = _transform_pair(
        "coexistence_to_tracker_base", "the coexistence to tracker-base transform"
    )
    get_coexistence_center_in_pworld_policy, set_coexistence_center_in_pworld_policy = _pair(
        "coexistence_center_in_pworld_policy",
        _choice("NOMINAL_SCREEN", "NOMINAL_HEAD", "NOMINAL_FEET"),
        "where the coexistence centre is placed",
    )

    def get_sensor_count(self) -> int:
        return len(self._sensors)

    def set_sensor_count(self, count: int) -> None:
        """Resize the sensor list, keeping the first sensors."""
        count = int(count)
        self._sensors = (self._sensors + [None] * count)[:count]

    def set_sensor(self, index: int, sensor) -> None:
        self._sensors[index] = sensor

    def get_sensor(self, index: int):
        return self._sensors[index]

    def get_tracking_available(self) -> bool:
        """Whether a sensor is set at the head index (as Java computes it; tracking is not modelled)."""
        return self._head_index < len(self._sensors) and self._sensors[self._head_index] is not None

    def set_audio_device(self, device) -> None:
        self._audio_device = device

    def get_audio_device(self):
        return self._audio_device

    def add_input_device(self, device) -> None:
        self._input_devices.append(device)

    def remove_input_device(self, device) -> None:
        if device in self._input_devices:
            self._input_devices.remove(device)

    def get_all_input_devices(self) -> Enumeration:
        return Enumeration(self._input_devices)


# -- View --------------------------------------------------------------------------------------


class View(JavaNames):
    """Java3D ``View``: how a ViewPlatform's view of the universe reaches its Canvas3Ds.

    Defaults (Java3D's ``View()``): SCREEN_VIEW, PERSPECTIVE_PROJECTION, SCALE_SCREEN_SIZE
    with screen scale 1.0, window resize and movement PHYSICAL_WORLD, window
    eyepoint RELATIVE_TO_FIELD_OF_VIEW, monoscopic CYCLOPEAN_EYE_VIEW, field of
    view π/4 (horizontal), front clip 0.1 and back clip 10.0 both PHYSICAL_EYE,
    VISIBILITY_DRAW_VISIBLE, TRANSPARENCY_SORT_NONE, coexistence centering on,
    compatibility mode off, manual eyes in coexistence (∓0.033, 0, 0.4572),
    tracking off, depth buffer frozen for transparent objects, no scene
    antialiasing, no local eye lighting, minimum frame cycle time 0, no
    PhysicalBody/PhysicalEnvironment, no ViewPlatform, no canvases.

    A View renders once its ViewPlatform is live and it has a PhysicalBody
    and a PhysicalEnvironment (attaching a live ViewPlatform without them
    raises IllegalStateException, as in Java3D).

    Differences from Java3D: as parents are held weakly here, a View holds
    the branch its ViewPlatform is in (when attached, and at each frame)
    strongly, so a universe only the View still reaches is not collected.
    """

    NOMINAL_HEAD, NOMINAL_FEET, NOMINAL_SCREEN = 0, 1, 2
    SCALE_SCREEN_SIZE, SCALE_EXPLICIT = 0, 1
    VIRTUAL_SCREEN, PHYSICAL_SCREEN, VIRTUAL_EYE, PHYSICAL_EYE = 0, 1, 2, 3
    VIRTUAL_WORLD, PHYSICAL_WORLD = 0, 1
    RELATIVE_TO_SCREEN, RELATIVE_TO_WINDOW, RELATIVE_TO_FIELD_OF_VIEW, RELATIVE_TO_COEXISTENCE = 0, 1, 2, 3
    LEFT_EYE_VIEW, RIGHT_EYE_VIEW, CYCLOPEAN_EYE_VIEW = 0, 1, 2
    SCREEN_VIEW, HMD_VIEW = 0, 1
    PARALLEL_PROJECTION, PERSPECTIVE_PROJECTION = 0, 1
    VISIBILITY_DRAW_VISIBLE, VISIBILITY_DRAW_INVISIBLE, VISIBILITY_DRAW_ALL = 0, 1, 2
    TRANSPARENCY_SORT_NONE, TRANSPARENCY_SORT_GEOMETRY = 0, 1

    def __init__(self) -> None:
        self._view_policy = View.SCREEN_VIEW
        self._projection_policy = View.PERSPECTIVE_PROJECTION
        self._screen_scale_policy = View.SCALE_SCREEN_SIZE
        self._screen_scale = 1.0
        self._window_resize_policy = View.PHYSICAL_WORLD
        self._window_movement_policy = View.PHYSICAL_WORLD
        self._window_eyepoint_policy = View.RELATIVE_TO_FIELD_OF_VIEW
        self._monoscopic_view_policy = View.CYCLOPEAN_EYE_VIEW
        self._field_of_view = 45.0 * math.pi / 180.0
        self._front_clip_distance = 0.1
        self._back_clip_distance = 10.0
        self._front_clip_policy = View.PHYSICAL_EYE
        self._back_clip_policy = View.PHYSICAL_EYE
        self._visibility_policy = View.VISIBILITY_DRAW_VISIBLE
        self._transparency_sorting_policy = View.TRANSPARENCY_SORT_NONE
        self._coexistence_centering_enable = True
        self._compatibility_mode_enable = False
        self._left_manual_eye_in_coexistence = (-0.033, 0.0, 0.4572)
        self._right_manual_eye_in_coexistence = (0.033, 0.0, 0.4572)
        self._tracking_enable = False
        self._user_head_to_vworld_enable = False
        self._depth_buffer_freeze_transparent = True
        self._scene_antialiasing_enable = False
        self._local_eye_lighting_enable = False
        self._minimum_frame_cycle_time = 0
        self._compat_left_projection = Transform3D()
        self._compat_right_projection = Transform3D()
        self._compat_vpc_to_ec = Transform3D()
        self._physical_body: PhysicalBody | None = None
        self._physical_environment: PhysicalEnvironment | None = None
        self._view_platform: ViewPlatform | None = None
        self._canvases: list = []
        self._view_running = True
        self._behavior_scheduler_running = True
        self._anchor = None

    # -- policies and values (each a get_/set_ pair) --------------------------------------------
    get_view_policy, set_view_policy = _pair(
        "view_policy", _choice("SCREEN_VIEW", "HMD_VIEW"), "the view policy"
    )
    get_projection_policy, set_projection_policy = _pair(
        "projection_policy", _choice("PARALLEL_PROJECTION", "PERSPECTIVE_PROJECTION"), "the projection policy"
    )
    get_screen_scale_policy, set_screen_scale_policy = _pair(
        "screen_scale_policy", _choice("SCALE_SCREEN_SIZE", "SCALE_EXPLICIT"), "the screen scale policy"
    )
    get_screen_scale, set_screen_scale = _pair(
        "screen_scale", _float, "the screen scale used by SCALE_EXPLICIT"
    )
    get_window_resize_policy, set_window_resize_policy = _pair(
        "window_resize_policy", _choice("VIRTUAL_WORLD", "PHYSICAL_WORLD"), "the window resize policy"
    )
    get_window_movement_policy, set_window_movement_policy = _pair(
        "window_movement_policy", _choice("VIRTUAL_WORLD", "PHYSICAL_WORLD"), "the window movement policy"
    )
    get_window_eyepoint_policy, set_window_eyepoint_policy = _pair(
        "window_eyepoint_policy",
        _choice(
            "RELATIVE_TO_SCREEN", "RELATIVE_TO_WINDOW", "RELATIVE_TO_FIELD_OF_VIEW", "RELATIVE_TO_COEXISTENCE"
        ),
        "the window eyepoint policy",
    )
    get_monoscopic_view_policy, set_monoscopic_view_policy = _pair(
        "monoscopic_view_policy",
        _choice("LEFT_EYE_VIEW", "RIGHT_EYE_VIEW", "CYCLOPEAN_EYE_VIEW"),
        "the (deprecated, use Canvas3D's) monoscopic view policy",
    )
    get_field_of_view, set_field_of_view = _pair(
        "field_of_view", _field_of_view, "the horizontal field of view in radians"
    )
    get_front_clip_distance, set_front_clip_distance = _pair(
        "front_clip_distance",
        _clip_distance("front"),
        "the front clip distance (units per the front clip policy)",
    )
    get_back_clip_distance, set_back_clip_distance = _pair(
        "back_clip_distance",
        _clip_distance("back"),
        "the back clip distance (units per the back clip policy)",
    )
    _clip_policies = _choice("VIRTUAL_SCREEN", "PHYSICAL_SCREEN", "VIRTUAL_EYE", "PHYSICAL_EYE")
    get_front_clip_policy, set_front_clip_policy = _pair(
        "front_clip_policy", _clip_policies, "the front clip policy"
    )
    get_back_clip_policy, set_back_clip_policy = _pair(
        "back_clip_policy", _clip_policies, "the back clip policy"
    )
    del _clip_policies
    get_visibility_policy, set_visibility_policy = _pair(
        "visibility_policy",
        _choice("VISIBILITY_DRAW_VISIBLE", "VISIBILITY_DRAW_INVISIBLE", "VISIBILITY_DRAW_ALL"),
        "the visibility policy",
    )
    get_transparency_sorting_policy, set_transparency_sorting_policy = _pair(
        "transparency_sorting_policy",
        _choice("TRANSPARENCY_SORT_NONE", "TRANSPARENCY_SORT_GEOMETRY"),
        "the transparency sorting policy",
    )
    get_coexistence_centering_enable, set_coexistence_centering_enable = _pair(
        "coexistence_centering_enable", _bool, "whether coexistence is centred on the window or screen"
    )
    get_compatibility_mode_enable, set_compatibility_mode_enable = _pair(
        "compatibility_mode_enable", _bool, "the camera-based compatibility mode flag"
    )
    get_left_manual_eye_in_coexistence, set_left_manual_eye_in_coexistence = _point_pair(
        "left_manual_eye_in_coexistence", "the manual left eye in coexistence coordinates"
    )
    get_right_manual_eye_in_coexistence, set_right_manual_eye_in_coexistence = _point_pair(
        "right_manual_eye_in_coexistence", "the manual right eye in coexistence coordinates"
    )
    get_tracking_enable, set_tracking_enable = _pair("tracking_enable", _bool, "the head tracking flag")
    get_user_head_to_vworld_enable, set_user_head_to_vworld_enable = _pair(
        "user_head_to_vworld_enable", _bool, "the userHeadToVworld update flag"
    )
    get_depth_buffer_freeze_transparent, set_depth_buffer_freeze_transparent = _pair(
        "depth_buffer_freeze_transparent", _bool, "whether transparent objects skip depth writes"
    )
    get_scene_antialiasing_enable, set_scene_antialiasing_enable = _pair(
        "scene_antialiasing_enable", _bool, "the scene antialiasing flag"
    )
    get_local_eye_lighting_enable, set_local_eye_lighting_enable = _pair(
        "local_eye_lighting_enable", _bool, "the local eye lighting flag"
    )

    def set_minimum_frame_cycle_time(self, minimum_time: int) -> None:
        """Minimum milliseconds between frames (IllegalArgumentException if negative)."""
        if minimum_time < 0:
            raise IllegalArgumentException(f"View.setMinimumFrameCycleTime({minimum_time}): must be >= 0")
        self._minimum_frame_cycle_time = int(minimum_time)

    def get_minimum_frame_cycle_time(self) -> int:
        return self._minimum_frame_cycle_time

    # -- compatibility mode matrices ------------------------------------------------------------
    def _need_compat(self, what: str) -> None:
        if not self._compatibility_mode_enable:
            raise RestrictedAccessException(f"View.{what}: compatibility mode is disabled")

    def set_left_projection(self, projection: Transform3D) -> None:
        self._need_compat("setLeftProjection")
        self._compat_left_projection = Transform3D(projection)

    def get_left_projection(self, projection: Transform3D | None = None) -> Transform3D:
        self._need_compat("getLeftProjection")
        return _copy_into(projection, self._compat_left_projection)

    def set_right_projection(self, projection: Transform3D) -> None:
        self._need_compat("setRightProjection")
        self._compat_right_projection = Transform3D(projection)

    def get_right_projection(self, projection: Transform3D | None = None) -> Transform3D:
        self._need_compat("getRightProjection")
        return _copy_into(projection, self._compat_right_projection)

    def set_vpc_to_ec(self, vpc_to_ec: Transform3D) -> None:
        self._need_compat("setVpcToEc")
        if not vpc_to_ec.is_affine():
            raise BadTransformException("View.setVpcToEc: the transform is not affine")
        self._compat_vpc_to_ec = Transform3D(vpc_to_ec)

    def get_vpc_to_ec(self, vpc_to_ec: Transform3D | None = None) -> Transform3D:
        self._need_compat("getVpcToEc")
        return _copy_into(vpc_to_ec, self._compat_vpc_to_ec)

    # -- body, environment, platform -------------------------------------------------------------
    def set_physical_body(self, physical_body: PhysicalBody | None) -> None:
        if physical_body is not None and not isinstance(physical_body, PhysicalBody):
            raise TypeError(
                f"View.setPhysicalBody expects a PhysicalBody, got {type(physical_body).__name__}"
            )
        self._physical_body = physical_body

    def get_physical_body(self) -> PhysicalBody | None:
        return self._physical_body

    def set_physical_environment(self, physical_environment: PhysicalEnvironment | None) -> None:
        if physical_environment is not None and not isinstance(physical_environment, PhysicalEnvironment):
            raise TypeError(
                f"View.setPhysicalEnvironment expects a PhysicalEnvironment, got {type(physical_environment).__name__}"
            )
        self._physical_environment = physical_environment

    def get_physical_environment(self) -> PhysicalEnvironment | None:
        return self._physical_environment

    def _check_view(self) -> None:
        """Java3D ``View.checkView``: a View needs a PhysicalBody and a PhysicalEnvironment to run."""
        if self._physical_body is None:
            raise IllegalStateException(
                "View: the PhysicalBody is null (call setPhysicalBody(PhysicalBody()))"
            )
        if self._physical_environment is None:
            raise IllegalStateException(
                "View: the PhysicalEnvironment is null (call setPhysicalEnvironment(PhysicalEnvironment()))"
            )

    def attach_view_platform(self, vp: ViewPlatform | None) -> None:
        """Look from ``vp`` (None detaches).  A live ``vp`` needs the body and environment set first."""
        if vp is not None and not isinstance(vp, ViewPlatform):
            raise TypeError(f"View.attachViewPlatform expects a ViewPlatform, got {type(vp).__name__}")
        if vp is not None and vp is self._view_platform:
            return
        if vp is not None and vp.is_live():
            self._check_view()
        old = self._view_platform
        if old is not None and self in old._views:
            old._views.remove(self)
        self._view_platform = vp
        if vp is not None and self not in vp._views:
            vp._views.append(self)
        self._anchor_platform()

    def _anchor_platform(self) -> None:
        """Hold the top of the ViewPlatform's branch (and so its Locale and universe) strongly.

        Parents are held weakly in this package; without this, a universe
        nobody else references could be collected under a View that is still
        rendering it (Java3D's MasterControl keeps live universes alive).
        """
        vp = self._view_platform
        self._anchor = vp._root() if vp is not None else None

    def get_view_platform(self) -> ViewPlatform | None:
        return self._view_platform

    # -- canvases ----------------------------------------------------------------------------------
    def _claim(self, canvas, what: str) -> None:
        if not hasattr(canvas, "_off_screen") or not hasattr(canvas, "get_screen3d"):
            raise TypeError(f"View.{what} expects a Canvas3D, got {type(canvas).__name__}")
        if canvas._view is not None:
            raise IllegalSharingException(f"View.{what}: the Canvas3D is already attached to a View")

    def add_canvas3d(self, canvas3d) -> None:
        """Add a Canvas3D at the end (IllegalSharingException if it belongs to another View)."""
        self._claim(canvas3d, "addCanvas3D")
        self._canvases.append(canvas3d)
        canvas3d._view = self

    def insert_canvas3d(self, canvas3d, index: int) -> None:
        self._claim(canvas3d, "insertCanvas3D")
        if not 0 <= index <= len(self._canvases):
            raise IndexError(f"View.insertCanvas3D: index {index} out of range 0..{len(self._canvases)}")
        self._canvases.insert(index, canvas3d)
        canvas3d._view = self

    def set_canvas3d(self, canvas3d, index: int) -> None:
        self._claim(canvas3d, "setCanvas3D")
        old = self._canvases[index]
        self._canvases[index] = canvas3d
        canvas3d._view = self
        old._view = None

    def get_canvas3d(self, index: int):
        """The Canvas3D at ``index`` (IndexError when out of range, like Java's Vector)."""
        if not 0 <= index < len(self._canvases):
            raise IndexError(
                f"View.getCanvas3D: index {index} out of range (the View has {len(self._canvases)})"
            )
        return self._canvases[index]

    def get_all_canvas3ds(self) -> Enumeration:
        return Enumeration(self._canvases)

    def num_canvas3ds(self) -> int:
        return len(self._canvases)

    def index_of_canvas3d(self, canvas3d) -> int:
        return next((i for i, c in enumerate(self._canvases) if c is canvas3d), -1)

    def remove_canvas3d(self, index_or_canvas) -> None:
        """Remove by index or by Canvas3D (a Canvas3D not in the list is ignored, as in Java3D)."""
        if isinstance(index_or_canvas, numbers.Integral):
            index = int(index_or_canvas)
        else:
            index = self.index_of_canvas3d(index_or_canvas)
        if index == -1:  # Java3D ignores -1 (a canvas not in the list)
            return
        canvas = self._canvases.pop(index)
        canvas._view = None

    def remove_all_canvas3ds(self) -> None:
        for canvas in self._canvases:
            canvas._view = None
        self._canvases.clear()

    # -- running state (no scheduler threads here: these only record the state) -----------------
    def stop_view(self) -> None:
        self._view_running = False

    def start_view(self) -> None:
        self._view_running = True

    def is_view_running(self) -> bool:
        return self._view_running

    def stop_behavior_scheduler(self) -> list:
        self._behavior_scheduler_running = False
        return [0, 0]

    def start_behavior_scheduler(self) -> None:
        self._behavior_scheduler_running = True

    def is_behavior_scheduler_running(self) -> bool:
        return self._behavior_scheduler_running and self._view_platform is not None

    def repaint(self) -> None:
        """Request a frame; a no-op here (frames are drawn on request by the canvases)."""

    field_of_view = java_property("get_field_of_view", "set_field_of_view")
    front_clip_distance = java_property("get_front_clip_distance", "set_front_clip_distance")
    back_clip_distance = java_property("get_back_clip_distance", "set_back_clip_distance")
    projection_policy = java_property("get_projection_policy", "set_projection_policy")
    view_platform = property(
        lambda self: self.get_view_platform(), lambda self, vp: self.attach_view_platform(vp)
    )
    canvases = property(lambda self: tuple(self._canvases), doc="Read-only tuple of the Canvas3Ds.")


def _copy_into(target: Transform3D | None, source: Transform3D) -> Transform3D:
    if target is None:
        return Transform3D(source)
    target.set(source)
    return target


# -- the effective camera (CanvasViewCache) -------------------------------------------------------


def _translation(x, y, z) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def _distance_scale(m: np.ndarray) -> float:
    """``Transform3D.getDistanceScale()``: the largest column length of the upper 3x3."""
    return float(np.sqrt((m[:3, :3] ** 2).sum(axis=0)).max())


def _inverse(m: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:  # Java3D falls back to identity on SingularMatrixException
        return np.eye(4)


class _Geometry:
    """One canvas's view geometry in image-plate coordinates (meters), as CanvasViewCache holds it."""

    __slots__ = (
        "back",
        "canvas_size",
        "ec_to_cc",
        "eye",
        "front",
        "perspective",
        "vpc_to_ec",
        "vpc_to_plate",
        "vpc_to_vworld",
        "vworld_to_vpc",
        "window",
    )


def _effective_mono_policy(view: View, canvas) -> int:
    policy = getattr(canvas, "_monoscopic_view_policy", View.CYCLOPEAN_EYE_VIEW)
    return view._monoscopic_view_policy if policy == View.CYCLOPEAN_EYE_VIEW else policy


def _eye_in_plate(view, canvas, body, env, screen, center, window_width, coe_center) -> np.ndarray:
    """``CanvasViewCache.cacheEyePosition`` for a monoscopic, non-tracked canvas."""
    mono = _effective_mono_policy(view, canvas)
    eye_dx = {View.CYCLOPEAN_EYE_VIEW: 0.0, View.LEFT_EYE_VIEW: body._left_eye_position[0]}
    eye_dx[View.RIGHT_EYE_VIEW] = body._right_eye_position[0]
    policy = view._window_eyepoint_policy
    if policy == View.RELATIVE_TO_FIELD_OF_VIEW:  # cacheEyePosFixedField
        z = window_width / (2.0 * math.tan(view._field_of_view / 2.0))
        return np.array([center[0] + eye_dx[mono], center[1], z])
    if policy == View.RELATIVE_TO_WINDOW:  # cacheEyePosWindowRelative
        return np.array([center[0] + eye_dx[mono], center[1], canvas._left_manual_eye_in_image_plate[2]])
    if policy == View.RELATIVE_TO_SCREEN:
        left = np.array(canvas._left_manual_eye_in_image_plate)
        right = np.array(canvas._right_manual_eye_in_image_plate)
    else:  # RELATIVE_TO_COEXISTENCE: cacheEyePosCoexistenceRelative
        to_plate = screen._tracker_base_to_image_plate._m @ env._coexistence_to_tracker_base._m
        left = (to_plate @ np.array([*view._left_manual_eye_in_coexistence, 1.0]))[:3] + coe_center
        right = (to_plate @ np.array([*view._right_manual_eye_in_coexistence, 1.0]))[:3] + coe_center
    # cacheEyePosScreenRelative
    return {
        View.CYCLOPEAN_EYE_VIEW: (left + right) / 2.0,
        View.LEFT_EYE_VIEW: left,
        View.RIGHT_EYE_VIEW: right,
    }[mono]


def _vpc_to_coexistence(coe_policy, attach_policy, eye_offset, eye_height, vp_scale) -> np.ndarray:
    """``CanvasViewCache.computeVpcToCoexistence`` (non-HMD): offset by policy pair, times the scale."""
    n_screen, n_head, n_feet = View.NOMINAL_SCREEN, View.NOMINAL_HEAD, View.NOMINAL_FEET
    offsets = {
        (n_screen, n_screen): (0.0, 0.0, 0.0),
        (n_screen, n_head): (0.0, 0.0, eye_offset),
        (n_screen, n_feet): (0.0, -eye_height, eye_offset),
        (n_head, n_screen): (0.0, 0.0, -eye_offset),
        (n_head, n_head): (0.0, 0.0, 0.0),
        (n_head, n_feet): (0.0, -eye_height, 0.0),
        (n_feet, n_screen): (0.0, eye_height, -eye_offset),
        (n_feet, n_head): (0.0, eye_height, 0.0),
        (n_feet, n_feet): (0.0, 0.0, 0.0),
    }
    return _translation(*offsets[(coe_policy, attach_policy)]) @ np.diag([vp_scale, vp_scale, vp_scale, 1.0])


def _projection(perspective: bool, window, eye, front: float, back: float) -> np.ndarray:
    """``CanvasViewCache.buildProjView``: the image-plate projection, then times T(eye) (EC to CC)."""
    lx, hx, ly, hy = window
    p = np.eye(4)
    inv_dx, inv_dy = 1.0 / (hx - lx), 1.0 / (hy - ly)
    if not perspective:
        inv_dz = 1.0 / (front - back)
        p[0, 0], p[0, 3] = 2.0 * inv_dx, -(hx + lx) * inv_dx
        p[1, 1], p[1, 3] = 2.0 * inv_dy, -(hy + ly) * inv_dy
        p[2, 2], p[2, 3] = 2.0 * inv_dz, -(front + back) * inv_dz
    else:
        ex, ey, ez = eye
        rzb = 1.0 / (ez - back)
        sxy = ez * rzb
        p[0, 0], p[1, 1] = sxy * 2.0 * inv_dx, sxy * 2.0 * inv_dy
        p[0, 2] = rzb * (hx + lx - 2.0 * ex) * inv_dx
        p[1, 2] = rzb * (hy + ly - 2.0 * ey) * inv_dy
        p[2, 2] = rzb * (back + front - 2.0 * ez) / (back - front)
        p[3, 2] = -rzb
        p[0, 3] = sxy * (-hx - lx) * inv_dx
        p[1, 3] = sxy * (-hy - ly) * inv_dy
        p[2, 3] = rzb * (back - ez - back * (back + front - 2.0 * ez) / (back - front))
        p[3, 3] = sxy
    return p @ _translation(*eye)


def _clip_plane(
    policy: int, distance: float, eye_z: float, window_scale: float, virtual_scale: float
) -> float:
    """``CanvasViewCache.computeView``: a clip plane's z in image-plate coordinates."""
    scale = virtual_scale if policy in (View.VIRTUAL_EYE, View.VIRTUAL_SCREEN) else window_scale
    if policy in (View.PHYSICAL_EYE, View.VIRTUAL_EYE):
        return eye_z + scale * -distance
    return scale * -distance


def _view_geometry(view: View, canvas, clip_back_distance: float | None = None) -> _Geometry:
    """Everything ``CanvasViewCache.doComputeDerivedData`` computes for a mono, non-HMD, non-tracked view."""
    vp = view._view_platform
    if vp is None:
        raise IllegalStateException("the View has no ViewPlatform: call view.attachViewPlatform(vp)")
    view._anchor_platform()
    g = _Geometry()
    g.perspective = view._projection_policy == View.PERSPECTIVE_PROJECTION
    g.vpc_to_vworld = vp._local_to_vworld_matrix()
    g.vworld_to_vpc = _inverse(g.vpc_to_vworld)
    if view._compatibility_mode_enable:
        g.ec_to_cc, g.vpc_to_ec = view._compat_left_projection._m.copy(), view._compat_vpc_to_ec._m.copy()
        return g
    if view._view_policy == View.HMD_VIEW:
        raise NotImplementedError("View.HMD_VIEW is not supported: use SCREEN_VIEW")
    body = view._physical_body or PhysicalBody()
    env = view._physical_environment or PhysicalEnvironment()
    screen = canvas.get_screen3d()
    # computeCanvasInfo
    screen_w, screen_h, psw, psh = screen._effective()
    mppx, mppy = psw / screen_w, psh / screen_h
    cw, ch = canvas._pixel_size()
    if cw <= 0 or ch <= 0:  # getCanvasPositionAndSize: AWT's 0-size window becomes 1x1
        cw = ch = 1
    cx, cy = canvas._screen_location()
    ww, wh = cw * mppx, ch * mppy
    lx, ly = mppx * cx, mppy * (screen_h - ch - cy)
    g.canvas_size, g.window = (cw, ch), (lx, lx + ww, ly, ly + wh)
    center = np.array([lx + ww / 2.0, ly + wh / 2.0, 0.0])
    # computeViewPlatformScale
    screen_scale = psw / 2.0 if view._screen_scale_policy == View.SCALE_SCREEN_SIZE else view._screen_scale
    window_scale = ww / psw if view._window_resize_policy == View.PHYSICAL_WORLD else 1.0
    # computeCoexistenceCenter
    coe_policy = env._coexistence_center_in_pworld_policy
    coe_center = np.zeros(3)
    if view._coexistence_centering_enable and coe_policy == View.NOMINAL_SCREEN:
        moves = view._window_movement_policy == View.VIRTUAL_WORLD
        coe_center = np.array([psw / 2.0, psh / 2.0, 0.0]) if moves else center
    g.eye = _eye_in_plate(view, canvas, body, env, screen, center, ww, coe_center)
    eye_offset = (
        g.eye[2]
        if view._window_eyepoint_policy == View.RELATIVE_TO_FIELD_OF_VIEW
        else body._nominal_eye_offset_from_nominal_screen
    )
    vpc_to_coe = _vpc_to_coexistence(
        coe_policy,
        vp._attach_policy,
        eye_offset,
        body._nominal_eye_height_from_ground,
        window_scale * screen_scale,
    )
    coe_to_plate = _translation(*coe_center) @ screen._tracker_base_to_image_plate._m
    coe_to_plate = coe_to_plate @ env._coexistence_to_tracker_base._m
    g.vpc_to_plate = coe_to_plate @ vpc_to_coe
    # computeView: clip planes, then buildProjView
    virtual_scale = _distance_scale(g.vworld_to_vpc) * _distance_scale(vpc_to_coe)
    g.front = _clip_plane(
        view._front_clip_policy, view._front_clip_distance, g.eye[2], window_scale, virtual_scale
    )
    back_policy, back_distance = view._back_clip_policy, view._back_clip_distance
    if clip_back_distance is not None:  # an active Clip node: VIRTUAL_EYE with its distance
        back_policy, back_distance = View.VIRTUAL_EYE, float(clip_back_distance)
    g.back = _clip_plane(back_policy, back_distance, g.eye[2], window_scale, virtual_scale)
    g.ec_to_cc = _projection(g.perspective, g.window, g.eye, g.front, g.back)
    g.vpc_to_ec = _translation(*(-g.eye)) @ g.vpc_to_plate
    return g


def compute_camera(view: View, canvas, *, clip_back_distance: float | None = None) -> CameraData:
    """Java3D's effective camera for ``canvas`` seen through ``view`` (``CanvasViewCache``).

    ``clip_back_distance`` is an active Clip node's back distance in
    virtual-world units (it replaces the View's back clip, as VIRTUAL_EYE).

    The camera frame is Java3D's eye coordinates: ``pose`` is the rigid part
    of ``vpcToVworld · vpcToEc⁻¹`` (for the default policies: the
    ViewPlatform's local-to-vworld, without any uniform scale it has), and
    every length (``znear``, ``zfar``, ``xmag``, ``ymag``) is in virtual-world
    units, so a uniformly scaled ViewPlatform scales them.  ``yfov`` =
    2·atan(windowHeight/2 / eyeZ) and ``aspect`` = physical window width /
    height; ``xmag``/``ymag`` = half the window's width/height in world units.
    Both sets are filled; a backend uses the pair its ``projection`` needs.

    Raises
    ------
    IllegalStateException
        If the View has no ViewPlatform.
    NotImplementedError
        For HMD_VIEW, compatibility mode, or an off-axis frustum (the eye
        not over the window centre: RELATIVE_TO_SCREEN or
        RELATIVE_TO_COEXISTENCE eyepoints, LEFT/RIGHT_EYE_VIEW), which
        CameraData cannot express; Canvas3D.get_vworld_projection() still
        gives Java3D's matrix for them.
    """
    g = _view_geometry(view, canvas, clip_back_distance)
    if view._compatibility_mode_enable:
        raise NotImplementedError("View compatibility mode: the camera is given by matrices, not CameraData")
    lx, hx, ly, hy = g.window
    ex, ey, ez = (float(v) for v in g.eye)
    width, height = hx - lx, hy - ly
    if abs((lx + hx) / 2.0 - ex) > 1e-9 * width or abs((ly + hy) / 2.0 - ey) > 1e-9 * height:
        raise NotImplementedError(
            "the eye is not over the window centre (off-axis frustum); use Canvas3D.get_vworld_projection()"
        )
    if g.perspective and not ez > 0.0:
        raise IllegalStateException(f"the eye is not in front of the image plate (eye z = {ez})")
    _check_clip_planes(view, g.perspective, ez - g.front, ez - g.back, clip_back_distance)
    ec_to_vworld = g.vpc_to_vworld @ _inverse(g.vpc_to_ec)
    scale = abs(np.linalg.det(ec_to_vworld[:3, :3])) ** (1.0 / 3.0)
    pose = ec_to_vworld.copy()
    pose[:3, :3] /= scale
    return CameraData(
        projection="perspective" if g.perspective else "parallel",
        yfov=2.0 * math.atan(height / 2.0 / ez) if ez > 0.0 else 0.0,
        aspect=float(width / height),
        xmag=float(width / 2.0 * scale),
        ymag=float(height / 2.0 * scale),
        znear=float((ez - g.front) * scale),
        zfar=float((ez - g.back) * scale),
        pose=pose,
        width=g.canvas_size[0],
        height=g.canvas_size[1],
        antialias=view._scene_antialiasing_enable,
        background=(0.0, 0.0, 0.0),  # no active Background node: black (the backend picks the active one)
        transparency_sort=view._transparency_sorting_policy,
        depth_freeze_transparent=bool(view._depth_buffer_freeze_transparent),
        activation=_activation_sphere(g.vpc_to_vworld, view._view_platform._activation_radius),
    )


def _check_clip_planes(view: View, perspective: bool, near: float, far: float, clip_back) -> None:
    """IllegalStateException unless 0 < near < far (0 <= near for a parallel projection), eye distances.

    The message names both clip distances with their policies (the back one
    may be an active Clip node's ``clip_back`` distance, VIRTUAL_EYE).
    """
    if (0.0 < near or (near == 0.0 and not perspective)) and near < far and math.isfinite(far):
        return
    back = (
        f"back clip distance {view._back_clip_distance!r} ({_POLICY_NAMES[view._back_clip_policy]})"
        if clip_back is None
        else f"Clip node back distance {clip_back!r} (VIRTUAL_EYE)"
    )
    raise IllegalStateException(
        f"View: the front clip distance {view._front_clip_distance!r} "
        f"({_POLICY_NAMES[view._front_clip_policy]}) and the {back} put the near plane at "
        f"{near:.6g} and the far plane at {far:.6g} from the eye; need 0 < near < far"
    )


def _activation_sphere(vpc_to_vworld: np.ndarray, radius: float) -> tuple:
    """The ViewPlatform's activation sphere in world coordinates (Background selection)."""
    return activation_sphere(vpc_to_vworld, radius)
