"""Java3D's Screen3D, PhysicalBody and PhysicalEnvironment: the physical side of the view model."""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames, java_property
from ..exceptions import IllegalStateException
from ..core._awt import Dimension
from ..core.scene_graph_object import Enumeration
from ..nodes.leaf import ViewPlatform
from ..math.transform3d import Transform3D
from ._params import _choice, _float, _index_coerce, _pair, _point, _point_pair, _transform_pair

__all__ = ["Dimension", "PhysicalBody", "PhysicalEnvironment", "Screen3D", "METERS_PER_PIXEL", "DEFAULT_SCREEN_SIZE"]


METERS_PER_PIXEL = 0.0254 / 90.0
"""Java3D's assumed pixel pitch: 90 dpi (``Screen3D.METERS_PER_PIXEL``)."""
DEFAULT_SCREEN_SIZE = (1280, 1024)
"""The screen an unsized (off-screen) Screen3D stands for, in pixels."""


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
