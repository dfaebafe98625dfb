"""Canvas3D and GraphicsConfiguration: where a View's frames are drawn.

A Canvas3D is on-screen (it needs a window) or off-screen (it renders into an
ImageComponent2D, on request).  Drawing goes through the backend, imported
only when a frame is drawn: ``scenegraph.compile.SceneExtractor`` turns the
universe into draw items, ``scenegraph.backend.get_offscreen_renderer()``
draws them with the camera of :func:`scenegraph.view.compute_camera`.

Off-screen recipe (as in Java3D's ``OffScreenTest``)::

    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256))
    universe = SimpleUniverse(canvas)
    ...
    canvas.renderOffScreenBuffer(); canvas.waitForOffScreenRendering()
    image = canvas.getOffScreenBuffer().getImage()      # a PIL image
    frame = canvas.render()                             # or: a (256, 256, 3) uint8 array

Differences from Java3D
-----------------------
* ``renderOffScreenBuffer`` draws the frame before it returns (Java3D only
  schedules it), so ``waitForOffScreenRendering`` returns at once.
* An off-screen canvas whose Screen3D was never sized renders as if on a
  1280x1024, 90 dpi screen instead of raising IllegalStateException; a
  missing buffer raises IllegalStateException (Java3D: NullPointerException).
* An on-screen Canvas3D draws in a pyglet window of its own (``open_window``; it opens when the
  canvas goes live where there is a display), on the window's thread, through the off-screen path:
  the frame is drawn off-screen and copied to the window.
* No AWT: ``GraphicsConfiguration`` is a small value object (a screen size and
  a pixel format), and the on-screen size is set with ``set_size``.
* The ``preRender``/``postRender``/``postSwap`` callbacks are called around
  each frame, but immediate-mode drawing from them is not supported.
* Python extras: ``render(depth=False)`` returns the frame as a numpy array
  (and the depth frame with ``depth=True``); ``get_depth()`` returns the last
  depth frame as the backend gives it (float32 (H, W), eye-space distance
  along the view axis in world units, 0 where nothing was drawn), or None
  when the last frame was drawn without depth.
* Behaviors: every frame drawn (``render``, ``renderOffScreenBuffer``) first
  runs one frame of the universe's behaviors at its clock's current time
  (``VirtualUniverse.process_behaviors``); ``render(time=ms)`` sets a
  ManualClock to ``ms`` first.  With a RealTimeClock, a View's
  ``minimumFrameCycleTime`` is kept between frames by waiting; with a
  ManualClock there is nothing to wait for and frames are drawn at once.
"""

from __future__ import annotations

import os
import threading
import time as _time
import warnings
from collections import namedtuple

import numpy as np

from .._naming import JavaNames, python_only
from ..exceptions import (
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    RestrictedAccessException,
)
from ..behaviors.awt import AWTEvent, KeyEvent, MouseEvent, MouseWheelEvent
from ..behaviors.clock import ManualClock, RealTimeClock
from ..core.scene_graph_object import add_observer
from ..components.image_component import ImageComponent2D
from ..math.transform3d import Transform3D
from ..math.vecmath import Point3d
from ..render.extract import SceneExtractor
from .camera import _inverse, _view_geometry, compute_camera
from ._read_raster import read_raster as _read_raster
from .physical import DEFAULT_SCREEN_SIZE, Dimension, Screen3D
from .view import View

__all__ = [
    "Canvas3D",
    "GraphicsConfigTemplate3D",
    "GraphicsConfiguration",
    "Rectangle",
    "default_configuration",
]

Rectangle = namedtuple("Rectangle", "x y width height")
Rectangle.__doc__ = "``java.awt.Rectangle``: a screen area in pixels."


class GraphicsConfiguration(JavaNames):
    """Stands for AWT's ``GraphicsConfiguration``: a screen of ``width`` x ``height`` pixels and a pixel format.

    On-screen Canvas3Ds made from one configuration share one Screen3D, as
    Java3D's canvases on one GraphicsDevice do.  The default is the 1280x1024
    screen the project's reference images were rendered on.
    """

    def __init__(
        self,
        width: int = DEFAULT_SCREEN_SIZE[0],
        height: int = DEFAULT_SCREEN_SIZE[1],
        *,
        double_buffer: bool = True,
        stereo: bool = False,
        scene_antialiasing: bool = False,
        depth_size: int = 24,
        stencil_size: int = 0,
    ) -> None:
        self._bounds = Rectangle(0, 0, int(width), int(height))
        self._double_buffer, self._stereo = bool(double_buffer), bool(stereo)
        self._scene_antialiasing = bool(scene_antialiasing)
        self._depth_size, self._stencil_size = int(depth_size), int(stencil_size)
        self._screen: Screen3D | None = None

    def get_bounds(self) -> Rectangle:
        return self._bounds

    def get_double_buffer(self) -> bool:
        return self._double_buffer

    def get_stereo(self) -> bool:
        return self._stereo

    def get_scene_antialiasing(self) -> bool:
        return self._scene_antialiasing

    def get_depth_size(self) -> int:
        return self._depth_size

    def get_stencil_size(self) -> int:
        return self._stencil_size

    def _shared_screen(self) -> Screen3D:
        if self._screen is None:
            self._screen = Screen3D._create(False, self._bounds.width, self._bounds.height)
        return self._screen

    def __repr__(self) -> str:
        return f"GraphicsConfiguration({self._bounds.width}x{self._bounds.height})"


_DEFAULT_CONFIGURATION: GraphicsConfiguration | None = None


def default_configuration() -> GraphicsConfiguration:
    """The process-wide default configuration (what ``SimpleUniverse.getPreferredConfiguration()`` returns)."""
    global _DEFAULT_CONFIGURATION
    if _DEFAULT_CONFIGURATION is None:
        _DEFAULT_CONFIGURATION = GraphicsConfiguration()
    return _DEFAULT_CONFIGURATION


class GraphicsConfigTemplate3D(JavaNames):
    """Java3D ``GraphicsConfigTemplate3D``: requested pixel-format attributes.

    Defaults: depth size 16, double buffer REQUIRED, scene antialiasing and
    stereo UNNECESSARY, red/green/blue sizes 2, stencil size 0.  Setters ignore
    values outside REQUIRED..UNNECESSARY, as Java3D means to.
    ``get_best_configuration()`` returns the default configuration.
    """

    REQUIRED, PREFERRED, UNNECESSARY = 1, 2, 3

    def __init__(self) -> None:
        self._depth_size, self._stencil_size = 16, 0
        self._double_buffer, self._stereo, self._scene_antialiasing = 1, 3, 3
        self._red_size = self._green_size = self._blue_size = 2

    def _level(self, attr: str, value: int) -> None:
        if GraphicsConfigTemplate3D.REQUIRED <= value <= GraphicsConfigTemplate3D.UNNECESSARY:
            setattr(self, attr, int(value))

    def set_double_buffer(self, value: int) -> None:
        self._level("_double_buffer", value)

    def get_double_buffer(self) -> int:
        return self._double_buffer

    def set_stereo(self, value: int) -> None:
        self._level("_stereo", value)

    def get_stereo(self) -> int:
        return self._stereo

    def set_scene_antialiasing(self, value: int) -> None:
        self._level("_scene_antialiasing", value)

    def get_scene_antialiasing(self) -> int:
        return self._scene_antialiasing

    def set_depth_size(self, value: int) -> None:
        if value >= 0:
            self._depth_size = int(value)

    def get_depth_size(self) -> int:
        return self._depth_size

    def set_stencil_size(self, value: int) -> None:
        if value >= 0:
            self._stencil_size = int(value)

    def get_stencil_size(self) -> int:
        return self._stencil_size

    def set_red_size(self, value: int) -> None:
        self._red_size = int(value)

    def get_red_size(self) -> int:
        return self._red_size

    def set_green_size(self, value: int) -> None:
        self._green_size = int(value)

    def get_green_size(self) -> int:
        return self._green_size

    def set_blue_size(self, value: int) -> None:
        self._blue_size = int(value)

    def get_blue_size(self) -> int:
        return self._blue_size

    def get_best_configuration(self, configurations=None) -> GraphicsConfiguration:
        """The first of ``configurations`` when given, else the default configuration."""
        return configurations[0] if configurations else default_configuration()


def _copy_into(target, matrix: np.ndarray) -> Transform3D:
    value = Transform3D(np.array(matrix, dtype=np.float64))
    if target is None:
        return value
    target.set(value)
    return target


class Canvas3D(JavaNames):
    """Java3D ``Canvas3D``: a drawing surface for one View, on-screen or off-screen.

    ``Canvas3D(graphics_configuration, off_screen=False)``.  An off-screen
    canvas takes its size from its off-screen buffer (an ImageComponent2D with
    a 3- or 4-component format) and has a Screen3D of its own, of size (0, 0)
    until set; an on-screen canvas shares the configuration's Screen3D and is
    sized with ``set_size``.  See the module doc for the differences from
    Java3D.
    """

    FIELD_LEFT, FIELD_RIGHT, FIELD_ALL = 0, 1, 2

    def __init__(self, graphics_configuration: GraphicsConfiguration | None = None, off_screen: bool = False):
        if graphics_configuration is None:
            graphics_configuration = default_configuration()
        if not isinstance(graphics_configuration, GraphicsConfiguration):
            raise TypeError(
                f"Canvas3D expects a GraphicsConfiguration (SimpleUniverse.getPreferredConfiguration()), "
                f"got {type(graphics_configuration).__name__}"
            )
        self._config = graphics_configuration
        self._off_screen = bool(off_screen)
        self._screen = Screen3D._create(True) if self._off_screen else graphics_configuration._shared_screen()
        self._view: View | None = None
        self._buffer: ImageComponent2D | None = None
        self._off_screen_location = (0, 0)
        self._awt_size = Dimension(0, 0)
        self._running = True
        self._monoscopic_view_policy = View.CYCLOPEAN_EYE_VIEW
        self._stereo_enable = False
        self._left_manual_eye_in_image_plate = (0.142, 0.135, 0.4572)
        self._right_manual_eye_in_image_plate = (0.208, 0.135, 0.4572)
        self._window = None  # the CanvasWindow of an on-screen canvas (scenegraph.backend.window), once opened
        self._window_tried = False
        if not self._off_screen:
            add_observer(self._graph_attached, kinds=("attached",))
        self._compiler = None
        self._compiler_universe = None
        self._draw_lock = threading.RLock()  # one frame of this canvas at a time, whichever thread asks
        self._last_depth = None

    # -- identity --------------------------------------------------------------------------------
    def get_graphics_configuration(self) -> GraphicsConfiguration:
        return self._config

    def get_screen3d(self) -> Screen3D:
        """The Screen3D this canvas is on."""
        return self._screen

    def is_off_screen(self) -> bool:
        return self._off_screen

    def get_view(self) -> View | None:
        """The View this canvas was added to (``View.addCanvas3D``), or None."""
        return self._view

    # -- size --------------------------------------------------------------------------------------
    def _pixel_size(self) -> tuple[int, int]:
        if self._off_screen:
            return (self._buffer._width, self._buffer._height) if self._buffer is not None else (0, 0)
        return tuple(self._awt_size)

    def _screen_location(self) -> tuple[int, int]:
        return self._off_screen_location if self._off_screen else (0, 0)

    def set_size(self, width: int, height: int | None = None) -> None:
        """AWT ``setSize``: the on-screen size in pixels (ignored for off-screen canvases, as in Java3D)."""
        if height is None:
            width, height = width
        self._awt_size = Dimension(int(width), int(height))

    def get_size(self) -> Dimension:
        return Dimension(*self._pixel_size())

    def get_width(self) -> int:
        """Width in pixels: the off-screen buffer's for an off-screen canvas (0 without a buffer)."""
        return self._pixel_size()[0]

    def get_height(self) -> int:
        return self._pixel_size()[1]

    def get_physical_width(self) -> float:
        """The canvas width in meters on its Screen3D."""
        width_px, _, pw, _ = self._screen._effective()
        return max(self._pixel_size()[0], 1) * pw / width_px

    def get_physical_height(self) -> float:
        _, height_px, _, ph = self._screen._effective()
        return max(self._pixel_size()[1], 1) * ph / height_px

    # -- off-screen buffer -----------------------------------------------------------------------
    def _need_off_screen(self, what: str) -> None:
        if not self._off_screen:
            raise IllegalStateException(f"Canvas3D.{what}: this Canvas3D is not in off-screen mode")

    def set_off_screen_buffer(self, buffer: ImageComponent2D | None) -> None:
        """Render into ``buffer`` from now on; its size is the canvas size.  None releases the buffer.

        Raises
        ------
        IllegalStateException
            If the canvas is not off-screen.
        IllegalArgumentException
            If the format has fewer than 3 components, or the buffer is by
            reference and holds no image.
        IllegalSharingException
            If the buffer is live, or is another canvas's off-screen buffer.
        """
        self._need_off_screen("setOffScreenBuffer")
        if buffer is not None:
            if not isinstance(buffer, ImageComponent2D):
                raise TypeError(
                    f"Canvas3D.setOffScreenBuffer expects an ImageComponent2D, got {type(buffer).__name__}"
                )
            if buffer._by_reference and buffer._image is None:
                raise IllegalArgumentException("Canvas3D.setOffScreenBuffer: the by-reference image is null")
            if buffer._components() < 3:
                raise IllegalArgumentException(
                    "Canvas3D.setOffScreenBuffer: the format must have 3 or 4 components (FORMAT_RGB, FORMAT_RGBA, ...)"
                )
            if buffer.is_live():
                raise IllegalSharingException("Canvas3D.setOffScreenBuffer: the ImageComponent2D is live")
            if buffer is not self._buffer and buffer._used_by_off_screen:
                raise IllegalSharingException(
                    "Canvas3D.setOffScreenBuffer: the ImageComponent2D is another Canvas3D's off-screen buffer"
                )
        if self._buffer is not None and self._buffer is not buffer:
            self._buffer._used_by_off_screen = False
        if buffer is not None:
            buffer._used_by_off_screen = True
        self._buffer = buffer

    def get_off_screen_buffer(self) -> ImageComponent2D | None:
        self._need_off_screen("getOffScreenBuffer")
        return self._buffer

    def set_off_screen_location(self, x, y: int | None = None) -> None:
        """The canvas's upper-left corner on its off-screen Screen3D, in pixels (default (0, 0))."""
        self._need_off_screen("setOffScreenLocation")
        if y is None:
            x, y = x
        self._off_screen_location = (int(x), int(y))

    def get_off_screen_location(self, rv=None):
        self._need_off_screen("getOffScreenLocation")
        if rv is not None:
            rv[:] = list(self._off_screen_location)
            return rv
        return self._off_screen_location

    def render_off_screen_buffer(self) -> None:
        """Draw one frame into the off-screen buffer (synchronously; see the module doc).

        Nothing is drawn if the canvas is not in a View whose ViewPlatform is live.

        Raises
        ------
        IllegalStateException
            If the canvas is not off-screen, or has no off-screen buffer
            (Java3D: NullPointerException), or its View lacks a PhysicalBody
            or PhysicalEnvironment.
        """
        self._need_off_screen("renderOffScreenBuffer")
        if self._buffer is None:
            raise IllegalStateException(
                "Canvas3D.renderOffScreenBuffer: no off-screen buffer; call "
                "setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, w, h)) first"
            )
        if not self._running:
            raise RestrictedAccessException("Canvas3D.renderOffScreenBuffer: the renderer is stopped")
        universe = self._active_universe()
        if universe is not None:
            self._draw(universe, depth=False)

    def wait_for_off_screen_rendering(self) -> None:
        """Return when the off-screen frame is done: at once here, since rendering is synchronous."""
        self._need_off_screen("waitForOffScreenRendering")

    # -- renderer state and callbacks ----------------------------------------------------------------
    def start_renderer(self) -> None:
        self._running = True

    def stop_renderer(self) -> None:
        """Stop drawing this (on-screen) canvas; IllegalStateException for an off-screen one (as Java3D)."""
        if self._off_screen:
            raise IllegalStateException(
                "Canvas3D.stopRenderer: an off-screen Canvas3D's renderer cannot be stopped"
            )
        self._running = False

    def is_renderer_running(self) -> bool:
        return self._running

    def pre_render(self) -> None:
        """Called before each frame is drawn (override it)."""

    def post_render(self) -> None:
        """Called after each frame is drawn, before it is stored (override it)."""

    def post_swap(self) -> None:
        """Called after each frame is stored in the off-screen buffer (override it)."""

    def render_field(self, field_desc: int) -> None:
        """Called once per frame with FIELD_ALL, between the opaque and transparent passes in Java3D."""

    # -- eyes and projections -----------------------------------------------------------------------
    def set_monoscopic_view_policy(self, policy: int) -> None:
        if policy not in (View.LEFT_EYE_VIEW, View.RIGHT_EYE_VIEW, View.CYCLOPEAN_EYE_VIEW):
            raise IllegalArgumentException(
                f"Canvas3D.setMonoscopicViewPolicy({policy}): not an eye view policy"
            )
        self._monoscopic_view_policy = int(policy)

    def get_monoscopic_view_policy(self) -> int:
        return self._monoscopic_view_policy

    def set_left_manual_eye_in_image_plate(self, position) -> None:
        self._left_manual_eye_in_image_plate = tuple(float(v) for v in _xyz(position))

    def get_left_manual_eye_in_image_plate(self, position=None) -> Point3d:
        return _fill(position, self._left_manual_eye_in_image_plate)

    def set_right_manual_eye_in_image_plate(self, position) -> None:
        self._right_manual_eye_in_image_plate = tuple(float(v) for v in _xyz(position))

    def get_right_manual_eye_in_image_plate(self, position=None) -> Point3d:
        return _fill(position, self._right_manual_eye_in_image_plate)

    def _geometry(self):
        view = self._view
        if view is None or view._view_platform is None:
            return None
        return _view_geometry(view, self)

    def get_center_eye_in_image_plate(self, position=None) -> Point3d:
        """The derived (centre) eye in image-plate coordinates, meters; the manual eyes' mean without a View."""
        g = self._geometry()
        if g is None or not hasattr(g, "eye"):
            mean = np.add(self._left_manual_eye_in_image_plate, self._right_manual_eye_in_image_plate) / 2.0
            return _fill(position, mean)
        return _fill(position, g.eye)

    def get_left_eye_in_image_plate(self, position=None) -> Point3d:
        """The left eye in image-plate coordinates: with stereo enabled, the PhysicalBody's left eye as the
        View's eyepoint policy places it; otherwise the centre eye (the canvas is monoscopic)."""
        return self._stereo_eye(View.LEFT_EYE_VIEW, position)

    def get_right_eye_in_image_plate(self, position=None) -> Point3d:
        """The right eye in image-plate coordinates (see :meth:`get_left_eye_in_image_plate`)."""
        return self._stereo_eye(View.RIGHT_EYE_VIEW, position)

    def _stereo_eye(self, eye: int, position):
        view = self._view
        if not self._stereo_enable or view is None or view._view_platform is None:
            return self.get_center_eye_in_image_plate(position)
        return _fill(position, _view_geometry(view, self, eye=eye).eye)

    # -- stereo (off-screen: a Python extra) ---------------------------------------------------------
    def get_stereo_available(self) -> bool:
        """Whether this canvas can draw stereo: an off-screen canvas can (:meth:`render_stereo`); an
        on-screen one cannot (its window is monoscopic)."""
        return self._off_screen

    def set_stereo_enable(self, flag: bool) -> None:
        """Java3D ``setStereoEnable``: draw a left and a right eye image (see :meth:`render_stereo`)."""
        self._stereo_enable = bool(flag)

    def get_stereo_enable(self) -> bool:
        return self._stereo_enable

    def render_stereo(self, time: float | None = None):
        """Draw the left and the right eye images of one frame: ``(left, right)``, each ``(H, W, 3) uint8``.

        The eyes are the PhysicalBody's (``setLeftEyePosition`` / ``setRightEyePosition``, 33 mm either
        side of the centre by default), placed by the View's window eyepoint policy as Java3D places them;
        each image is that eye's off-axis frustum through the same window, so a point on the image plate
        is at the same pixel in both.  The behaviors run once, before the left image (``time`` as for
        :meth:`render`); the off-screen buffer holds the left image.  IllegalStateException unless the
        canvas is off-screen with stereo enabled (``setStereoEnable(true)``) and live.
        """
        if not self._off_screen or not self._stereo_enable:
            raise IllegalStateException(
                "Canvas3D.renderStereo: needs an off-screen canvas with setStereoEnable(true) "
                f"(off-screen: {self._off_screen}, stereo enabled: {self._stereo_enable})"
            )
        left = self.render(time=time)
        universe = self._active_universe()
        with self._draw_lock:
            right = self._draw_frame(universe, False, eye=View.RIGHT_EYE_VIEW, behaviors=False)[0]
        return left, right

    def get_image_plate_to_vworld(self, t: Transform3D | None = None) -> Transform3D:
        """Image-plate to virtual-world transform (identity when the canvas has no View)."""
        g = self._geometry()
        if g is None or not hasattr(g, "vpc_to_plate"):
            return _copy_into(t, np.eye(4))
        return _copy_into(t, g.vpc_to_vworld @ _inverse(g.vpc_to_plate))

    def get_vworld_projection(self, left: Transform3D | None = None, right: Transform3D | None = None):
        """Java3D ``getVworldProjection``: virtual world to clip coordinates, ``ecToCc · vpcToEc · vworldToVpc``.

        Fills ``left`` and ``right`` (the same matrix: canvases are
        monoscopic) when given and returns ``(left, right)``.  Identity when
        the canvas is not in a View with a ViewPlatform.  The z row follows
        Java3D's convention (the OpenGL pipeline negates clip z).
        """
        g = self._geometry()
        matrix = np.eye(4) if g is None else g.ec_to_cc @ g.vpc_to_ec @ g.vworld_to_vpc
        return _copy_into(left, matrix), _copy_into(right, matrix)

    def get_inverse_vworld_projection(
        self, left: Transform3D | None = None, right: Transform3D | None = None
    ):
        """The inverse of :meth:`get_vworld_projection` (clip to virtual world)."""
        g = self._geometry()
        matrix = np.eye(4) if g is None else _inverse(g.ec_to_cc @ g.vpc_to_ec @ g.vworld_to_vpc)
        return _copy_into(left, matrix), _copy_into(right, matrix)

    # -- the window of an on-screen canvas -------------------------------------------------------------
    def open_window(self, title: str = "scenegraph"):
        """Open this on-screen canvas's window now (a Python extra; Java3D shows a canvas with its AWT
        frame).  The window draws continuously on its own thread until closed: every frame runs the
        universe's behaviors and draws through the off-screen path, so it shows what a snapshot shows;
        its mouse and keyboard input is posted to the universe as AWT events whose source is this
        canvas; resizing it resizes the canvas (the View's window policies apply).  IllegalStateException
        for an off-screen canvas or where no window can be opened (no display)."""
        if self._off_screen:
            raise IllegalStateException("Canvas3D.openWindow: an off-screen canvas has no window")
        window = self._window
        if window is not None and window.is_open:
            return window
        from ..backend.window import CanvasWindow  # lazy: pyglet is imported only for a window

        width, height = self._pixel_size()
        if not width or not height:  # never sized: the 256 x 256 of the frame Java3D's Viewer makes
            width, height = 256, 256
            self.set_size(width, height)
        window = CanvasWindow((width, height), title, self._window_frame, self._window_event,
                              resized=self.set_size, closed=self._window_closed)
        self._window = window
        try:
            window.start()
        except BaseException:
            self._window = None
            raise
        return window

    def close_window(self) -> None:
        """Close this canvas's window, if one is open (``SimpleUniverse.cleanup`` does it)."""
        window = self._window
        if window is not None:
            window.close()
        self._window = None

    def get_window(self):
        """The open window (``scenegraph.backend.window.CanvasWindow``), or None."""
        window = self._window
        return window if window is not None and window.is_open else None

    def _graph_attached(self, kind, obj, other) -> None:
        """Open the window the first time this canvas's View becomes live (Java3D's canvas is on the screen
        as soon as its frame is); where there is no display, say so once and draw nothing."""
        if self._window is not None or self._window_tried or os.environ.get("SCENEGRAPH_NO_WINDOWS"):
            return
        if self._view is None or self._active_universe() is None:
            return
        self._window_tried = True
        from ..backend.window import display_problem  # lazy: the backend loads pyrender and OpenGL

        problem = display_problem()
        if problem is not None:
            _warn_once(f"an on-screen Canvas3D is live but is not shown: {problem}")
            return
        try:
            self.open_window()
        except IllegalStateException as exc:
            _warn_once(f"an on-screen Canvas3D is live but is not shown: {exc}")

    def _window_frame(self):
        universe = self._active_universe()
        if universe is None:
            return None
        return self._draw(universe, False)[0]

    def _window_event(self, kind: int, fields: dict) -> None:
        universe = self._active_universe()
        if universe is None:
            return
        when = int(_time.time() * 1000)
        if kind in (AWTEvent.KEY_PRESSED, AWTEvent.KEY_RELEASED, AWTEvent.KEY_TYPED):
            event = KeyEvent(self, kind, when, **fields)
        elif kind == AWTEvent.MOUSE_WHEEL:
            event = MouseWheelEvent(self, kind, when, **fields)
        else:
            event = MouseEvent(self, kind, when, **fields)
        universe.post_awt_event(event)

    def _window_closed(self) -> None:
        pass  # (the window object stays, closed: get_window() is None, open_window() opens a new one)

    # -- drawing -------------------------------------------------------------------------------------
    def _active_universe(self):
        """The universe the View's ViewPlatform is live in, or None (Java3D: the View is not active)."""
        view = self._view
        vp = view._view_platform if view is not None else None
        if vp is None or not vp.is_live():
            return None
        view._anchor_platform()
        root = view._anchor
        locale = getattr(root, "_locale", None)
        return getattr(locale, "_universe", None)

    def _check_buffer_size(self) -> None:
        """IllegalArgumentException when the off-screen buffer is larger than the GL context can draw.

        Departure from Java3D, which does not check (its native off-screen
        buffer creation fails later): the size is checked against the GL
        limits (GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS) before
        anything is drawn.
        """
        if self._off_screen and self._buffer is not None:
            from ..backend import check_canvas_size  # lazy: the backend loads pyrender and OpenGL

            check_canvas_size(*self._pixel_size(), "Canvas3D: the off-screen buffer (ImageComponent2D)")

    def _draw(self, universe, depth: bool):
        with self._draw_lock:
            return self._draw_frame(universe, depth)

    def _draw_frame(self, universe, depth: bool, eye=None, behaviors: bool = True):
        """One frame: the behaviors (unless ``behaviors`` is false: the second image of a stereo pair),
        then the draw, with the camera of ``eye`` (None: the canvas's monoscopic policy; the left eye
        with stereo enabled)."""
        from ..backend import get_offscreen_renderer  # lazy: the backend loads pyrender and OpenGL

        self._view._check_view()
        self._check_buffer_size()
        if behaviors:
            _pace(self._view, universe)
            hook = getattr(universe, "_before_frame", None)
            if hook is not None:
                hook()
        if self._compiler is None or self._compiler_universe is not universe:
            self._compiler, self._compiler_universe = SceneExtractor(universe), universe
            reports = getattr(self._compiler, "shader_errors", None)
            if reports is not None:
                reports.canvas = self  # the Canvas3D its ShaderErrors name
        if eye is None and self._stereo_enable and self._off_screen:
            eye = View.LEFT_EYE_VIEW
        camera = compute_camera(self._view, self, eye=eye)  # the renderer syncs the compiler (its one consumer)
        self.pre_render()
        renderer = get_offscreen_renderer()
        clip_for, update = getattr(self._compiler, "clip_for", None), getattr(renderer, "update", None)
        if clip_for is not None and update is not None:
            update(self._compiler)  # sync now (the renderer applies the diff): the active Clip as of this frame
            back = clip_for(camera)
            if back is not None:  # an active Clip node replaces the View's back clip distance (VIRTUAL_EYE)
                camera = compute_camera(self._view, self, eye=eye, clip_back_distance=back)
            rgb, depth_frame = renderer.draw(self._compiler, camera, depth=depth)  # synced just above
        else:
            rgb, depth_frame = renderer.render(self._compiler, camera, depth=depth)
        self.render_field(Canvas3D.FIELD_ALL if eye is None else
                          (Canvas3D.FIELD_LEFT if eye == View.LEFT_EYE_VIEW else Canvas3D.FIELD_RIGHT))
        self.post_render()
        self._last_depth = depth_frame
        if self._buffer is not None and eye != View.RIGHT_EYE_VIEW:
            self._buffer._set_pixels(rgb)
        self.post_swap()
        return rgb, depth_frame

    def render(self, depth: bool = False, time: float | None = None):
        """Draw one frame now and return it: ``(H, W, 3) uint8``, or ``(rgb, depth)`` with ``depth=True``.

        An off-screen canvas also stores the frame in its off-screen buffer.
        The universe's behaviors run first, at its clock's time; ``time``
        (ms) sets the universe's ManualClock to that time before (it cannot
        go back: IllegalArgumentException).

        Raises
        ------
        IllegalStateException
            If the canvas is on-screen with no window, has no off-screen
            buffer, or is not in a View whose ViewPlatform is live; or if
            ``time`` is given and the universe's clock is not a ManualClock.
        """
        if not self._off_screen and self.get_window() is None:
            raise IllegalStateException(
                "an on-screen Canvas3D draws only in its window (open_window(); it opens when the canvas "
                "goes live where there is a display); render headless with Canvas3D(config, True) and "
                "setOffScreenBuffer(...)"
            )
        if self._off_screen and self._buffer is None:
            raise IllegalStateException(
                "Canvas3D.render: no off-screen buffer; call "
                "setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, w, h)) first"
            )
        universe = self._active_universe()
        if universe is None:
            raise IllegalStateException(
                "Canvas3D.render: the canvas is not in a View whose ViewPlatform is live "
                "(view.addCanvas3D(canvas), view.attachViewPlatform(vp), locale.addBranchGraph(...))"
            )
        if time is not None:
            clock = universe.get_clock()
            if not isinstance(clock, ManualClock):
                raise IllegalStateException(
                    f"Canvas3D.render(time={time!r}): the universe's clock is a {type(clock).__name__}; "
                    "only a ManualClock can be set to a time (universe.set_clock(ManualClock()))"
                )
            clock.set_time(time)
        rgb, depth_frame = self._draw(universe, depth)
        return (rgb, depth_frame) if depth else rgb

    def get_depth(self):
        """The depth frame of the last render (see the module doc), or None."""
        return self._last_depth

    @python_only
    def read_raster(self, raster) -> None:
        """Java3D ``GraphicsContext3D.readRaster(raster)``: read this canvas's last frame into ``raster``.

        The region of ``raster.size`` pixels at ``raster.srcOffset`` (from the canvas's top-left corner)
        goes into the Raster's ImageComponent2D (RASTER_COLOR) and/or DepthComponent (RASTER_DEPTH: window
        depth, float in [0, 1] or ints scaled to 32 bits); see :mod:`scenegraph.view._read_raster` for
        where it lands and the differences from Java3D.

        Raises
        ------
        IllegalArgumentException
            The Raster lacks the image or depth component its type reads, the image has fewer than 3
            components, or either is smaller than the Raster's size.
        IllegalSharingException
            The Raster and its image are live, or the image is an off-screen buffer.
        IllegalStateException
            Another canvas drew since this canvas's last frame.
        """
        _read_raster(self, raster)

    off_screen_buffer = property(
        lambda self: self.get_off_screen_buffer(), lambda self, b: self.set_off_screen_buffer(b)
    )
    screen3d = property(lambda self: self.get_screen3d(), doc="Read-only: get_screen3d().")
    view = property(lambda self: self.get_view(), doc="Read-only: get_view().")


def _pace(view, universe) -> None:
    """Keep the View's minimumFrameCycleTime between frames on a RealTimeClock (wait for the rest)."""
    clock = getattr(universe, "_clock", None)
    if not isinstance(clock, RealTimeClock):
        return
    minimum = view._minimum_frame_cycle_time
    last = view._last_frame_ms
    if minimum > 0 and last is not None:
        wait = last + minimum - clock.current_time_millis()
        if wait > 0:
            _time.sleep(wait / 1000.0)
    view._last_frame_ms = clock.current_time_millis()


def _xyz(position):
    if hasattr(position, "x"):
        return (position.x, position.y, position.z)
    x, y, z = position
    return (x, y, z)


def _fill(target, values) -> Point3d:
    values = [float(v) for v in values]
    if target is None:
        return Point3d(*values)
    target.set(Point3d(*values))
    return target


_WARNED: set = set()


def _warn_once(message: str) -> None:
    """One warning per message per process (an on-screen canvas that cannot be shown)."""
    if message not in _WARNED:
        _WARNED.add(message)
        warnings.warn(message, RuntimeWarning, stacklevel=3)
