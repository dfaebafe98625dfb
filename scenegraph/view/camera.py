"""The effective camera Java3D derives per Canvas3D (``CanvasViewCache``): :func:`compute_camera`.

With the defaults (NOMINAL_HEAD attach, RELATIVE_TO_FIELD_OF_VIEW eyepoint, SCALE_SCREEN_SIZE,
PHYSICAL_WORLD resize) the eye sits at the ViewPlatform origin looking down -Z, the horizontal field of
view is ``fieldOfView``, the window spans x in [-1, 1] (ViewPlatform units) at distance 1/tan(fov/2), and
the PHYSICAL_EYE clip distances (meters) become ``2·d / physicalScreenWidth`` ViewPlatform units.
"""

from __future__ import annotations

import math

import numpy as np

from ..exceptions import IllegalStateException
from ..nodes.leaf import ViewPlatform
from ..nodes.universe import drawing_offset
from ..render.data import CameraData
from ..render._environment import activation_sphere
from ._params import _POLICY_NAMES
from .physical import PhysicalBody, PhysicalEnvironment
from .view import View

__all__ = ["compute_camera"]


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


def _eye_in_plate(view, canvas, body, env, screen, center, window_width, coe_center, eye=None) -> np.ndarray:
    """``CanvasViewCache.cacheEyePosition`` for a non-tracked canvas: the eye of its monoscopic policy, or
    ``eye`` (View.LEFT_EYE_VIEW / RIGHT_EYE_VIEW: one image of a stereo pair)."""
    mono = _effective_mono_policy(view, canvas) if eye is None else eye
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


def _view_geometry(view: View, canvas, clip_back_distance: float | None = None, eye=None) -> _Geometry:
    """Everything ``CanvasViewCache.doComputeDerivedData`` computes for a non-HMD, non-tracked view, for
    the canvas's monoscopic eye or for ``eye`` (LEFT_EYE_VIEW / RIGHT_EYE_VIEW)."""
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
    g.eye = _eye_in_plate(view, canvas, body, env, screen, center, ww, coe_center, eye)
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


def compute_camera(view: View, canvas, *, clip_back_distance: float | None = None, eye=None) -> CameraData:
    """Java3D's effective camera for ``canvas`` seen through ``view`` (``CanvasViewCache``).

    ``clip_back_distance`` is an active Clip node's back distance in
    virtual-world units (it replaces the View's back clip, as VIRTUAL_EYE).
    ``eye`` (View.LEFT_EYE_VIEW or RIGHT_EYE_VIEW) gives that eye's camera, an image of a stereo pair;
    None, the canvas's monoscopic view policy.

    An eye that is not over the window centre (a stereo eye, the LEFT/RIGHT_EYE_VIEW monoscopic policies,
    RELATIVE_TO_SCREEN or RELATIVE_TO_COEXISTENCE eyepoints) sees an off-axis frustum: the camera then
    carries Java3D's projection as ``matrix`` (OpenGL's clip-z convention, in the camera's units), which
    the backend uses instead of ``yfov``/``aspect``.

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
        For HMD_VIEW or compatibility mode.
    """
    g = _view_geometry(view, canvas, clip_back_distance, eye)
    if view._compatibility_mode_enable:
        raise NotImplementedError("View compatibility mode: the camera is given by matrices, not CameraData")
    lx, hx, ly, hy = g.window
    ex, ey, ez = (float(v) for v in g.eye)
    width, height = hx - lx, hy - ly
    off_axis = abs((lx + hx) / 2.0 - ex) > 1e-9 * width or abs((ly + hy) / 2.0 - ey) > 1e-9 * height
    if g.perspective and not ez > 0.0:
        raise IllegalStateException(f"the eye is not in front of the image plate (eye z = {ez})")
    _check_clip_planes(view, g.perspective, ez - g.front, ez - g.back, clip_back_distance)
    ec_to_vworld = g.vpc_to_vworld @ _inverse(g.vpc_to_ec)
    scale = abs(np.linalg.det(ec_to_vworld[:3, :3])) ** (1.0 / 3.0)
    pose = ec_to_vworld.copy()
    pose[:3, :3] /= scale
    offset = drawing_offset(view._view_platform)  # the ViewPlatform's Locale in the drawing frame
    vpc_to_drawing = g.vpc_to_vworld
    if offset is not None:
        pose[:3, 3] += offset[:3, 3]
        vpc_to_drawing = offset @ g.vpc_to_vworld
    matrix = None
    if off_axis:  # Java3D's ecToCc, from the camera's (world-unit) coordinates, clip z as OpenGL has it
        matrix = np.diag([1.0, 1.0, -1.0, 1.0]) @ g.ec_to_cc @ np.diag([1.0 / scale, 1.0 / scale, 1.0 / scale, 1.0])
        matrix = matrix / -matrix[3, 2] if g.perspective else matrix  # w = -z, as OpenGL's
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
        activation=_activation_sphere(vpc_to_drawing, view._view_platform._activation_radius),
        matrix=matrix,
        physical_width=float(width),  # the window width in metres (Canvas3D.getPhysicalWidth)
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
