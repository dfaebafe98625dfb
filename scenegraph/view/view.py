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


from .._naming import JavaNames, java_property
from ..exceptions import (
    BadTransformException,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    RestrictedAccessException,
)
from ..core.scene_graph_object import Enumeration
from ..math.transform3d import Transform3D
from ..nodes.leaf import ViewPlatform
from ._params import (
    _bool,
    _choice,
    _clip_distance,
    _copy_into,
    _field_of_view,
    _float,
    _pair,
    _point,
    _point_pair,
)
from .physical import Dimension, PhysicalBody, PhysicalEnvironment, Screen3D

__all__ = ["Dimension", "PhysicalBody", "PhysicalEnvironment", "Screen3D", "View"]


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
        self._last_frame_ms = None  # RealTimeClock time of the last frame (minimumFrameCycleTime)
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
        """Minimum milliseconds between frames (IllegalArgumentException if negative).

        Obeyed when the universe runs on a RealTimeClock: a Canvas3D of this
        View waits before drawing a frame until that many ms of clock time
        have passed since its previous frame.  With a ManualClock (tests,
        offscreen) time moves only when told, so there is nothing to wait for.
        """
        if minimum_time < 0:
            raise IllegalArgumentException(
                f"View.setMinimumFrameCycleTime({minimum_time}): Minimum time cannot be less than 0"
            )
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
