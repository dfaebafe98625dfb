"""The per-view orientation of an OrientedShape3D: Java3D ``OrientedShape3DRetained.updateOrientedTransform``.

Pure Python floats + numpy (no GL): :func:`oriented_world` gives the matrix a draw uses,
``world @ orientation``, for one camera (:class:`scenegraph.render.data.CameraData`) and the frame's
vworld-to-clip projection.  The arithmetic is Java3D's, step for step, in double (Python floats):

* the eye (Java3D: ``getCenterEyeInImagePlate`` moved by ``getImagePlateToVworld``) is the camera
  pose's origin, and the "one cm above the eye" point of ROTATE_ABOUT_POINT is the pose applied to
  (0, 0.01, 0); both are moved into the shape's local coordinates by the inverse of its
  local-to-vworld (``DrawItem.world``);
* ROTATE_ABOUT_AXIS, ROTATE_ABOUT_POINT and ROTATE_NONE (identity) as Java3D 1.6's branches;
* constant scale: a unit clip-space x vector is taken back to local coordinates (its direction only),
  forward to clip coordinates again, and the shape is scaled by ``scale · physicalWidth / 2`` over
  its length (Java3D's four-component vectors, perspective division of x, y, z only).

Differences from Java3D
    The camera pose has the ViewPlatform's uniform scale removed (``compute_camera``), so the
    "1 cm up" point is 1 cm in camera units: the same direction, up to rounding.  A stereo image
    uses its own eye, where Java3D uses the centre eye for both images.  The projection is the
    frame's OpenGL one (same clip x and y as Java3D's ``getVworldProjection``, so the same scale up
    to rounding).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["oriented_world", "orientation"]

ROTATE_ABOUT_AXIS, ROTATE_ABOUT_POINT, ROTATE_NONE = 0, 1, 2
EPSILON = 1.0e-6  # OrientedShape3DRetained.EPSILON
METERS_PER_PIXEL = 0.0254 / 90.0  # Java3D's default screen (used when the camera gives no physical width)


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(v1, v2) -> list:
    """``Vector3d.cross(v1, v2)``."""
    return [v1[1] * v2[2] - v1[2] * v2[1], v2[0] * v1[2] - v2[2] * v1[0], v1[0] * v2[1] - v1[1] * v2[0]]


def _normalize(v) -> list:
    """``Vector3d.normalize()`` / ``Vector4d.normalize()``: times the reciprocal of the length."""
    s = sum(c * c for c in v)
    norm = 1.0 / math.sqrt(s) if s else math.inf
    return [c * norm for c in v]


def _project_to_plane(proj, plane):
    """``projectToPlane``: ``proj`` minus its ``plane`` component, normalized; None if about 0 long."""
    dis = _dot(plane, proj)
    x, y, z = proj[0] - plane[0] * dis, proj[1] - plane[1] * dis, proj[2] - plane[2] * dis
    length = math.sqrt(x * x + y * y + z * z)
    if length < EPSILON:
        return None
    s = 1 / length
    return [x * s, y * s, z * s]


def _clamped_acos(dot: float) -> float:
    return math.acos(1.0 if dot > 1.0 else -1.0 if dot < -1.0 else dot)


def _rotation(axis, angle: float) -> list:
    """``Transform3D.set(AxisAngle4d)``: a 4x4 row-major list (identity for an almost zero axis)."""
    mag = math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
    if mag < 1.0e-12:  # Transform3D.almostZero (EPSILON_ABSOLUTE)
        return _identity()
    mag = 1.0 / mag
    ax, ay, az = axis[0] * mag, axis[1] * mag, axis[2] * mag
    sin_t, cos_t = math.sin(angle), math.cos(angle)
    t = 1.0 - cos_t
    xz, xy, yz = ax * az, ax * ay, ay * az
    return [
        [t * ax * ax + cos_t, t * xy - sin_t * az, t * xz + sin_t * ay, 0.0],
        [t * xy + sin_t * az, t * ay * ay + cos_t, t * yz - sin_t * ax, 0.0],
        [t * xz - sin_t * ay, t * yz + sin_t * ax, t * az * az + cos_t, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]


def _identity() -> list:
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def _translation(v) -> list:
    """``Transform3D.set(Vector3d)``."""
    m = _identity()
    m[0][3], m[1][3], m[2][3] = v[0], v[1], v[2]
    return m


def _mul(a, b) -> list:
    """``Transform3D.mul``: ``a · b``, each element summed left to right."""
    return [[a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j] for j in range(4)]
            for i in range(4)]


def _point(m, p) -> list:
    """``Transform3D.transform(Point3d)`` (affine: no division by w)."""
    return [m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3)]


def _vector(m, v) -> list:
    """``Transform3D.transform(Vector3d)``."""
    return [m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3)]


def _vector4(m, v) -> list:
    """``Transform3D.transform(Vector4d)``."""
    return [m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] + m[i][3] * v[3] for i in range(4)]


def _about_axis(n_axis, view_position) -> list:
    """The ROTATE_ABOUT_AXIS branch (``view_position``: the eye in local coordinates)."""
    eye_vec = _project_to_plane(_normalize(view_position), n_axis)
    z_axis = _project_to_plane([0.0, 0.0, 1.0], n_axis) if eye_vec is not None else None
    if z_axis is None:
        return _identity()
    sign = 1.0 if _dot(_cross(eye_vec, z_axis), n_axis) > 0.0 else -1.0
    angle = sign * _clamped_acos(_dot(eye_vec, z_axis))
    return _rotation(n_axis, -angle)  # -angle: the transform undoes the rotation by angle


def _about_point(point, view_position, y_up_point) -> list:
    """The ROTATE_ABOUT_POINT branch (the eye and the point 1 cm above it, in local coordinates)."""
    eye_vec = _normalize(view_position)
    y_up = _normalize([a - b for a, b in zip(y_up_point, view_position)])
    z_axis = [0.0, 0.0, 1.0]
    vector = _cross(eye_vec, z_axis)  # the axis turning +Z onto the eye direction
    if math.sqrt(_dot(vector, vector)) > 0.0001:
        z_rotate = _rotation(vector, -_clamped_acos(_dot(eye_vec, z_axis)))
    else:
        z_rotate = _identity()  # zRotate.set(1.0)
    y_axis = _project_to_plane(_vector(z_rotate, [0.0, 1.0, 0.0]), eye_vec)
    y_up = _project_to_plane(y_up, eye_vec) if y_axis is not None else None
    if y_up is None:
        return _identity()
    angle = _clamped_acos(_dot(y_up, y_axis))
    if _dot(eye_vec, _cross(y_up, y_axis)) < 0:
        angle *= -1
    y_rotate = _rotation(eye_vec, -angle)
    m = _mul(_translation(point), y_rotate)  # translate to the rotation point, yRotate
    m = _mul(m, z_rotate)
    return _mul(m, _translation([-point[0], -point[1], -point[2]]))  # and back


def _constant_scale(world, vworld_to_local, vworld_to_clip, scale_factor: float, physical_width: float):
    """The constant-scale factor: ``scaleFactor · physicalWidth / 2`` over the NDC length of a local unit."""
    clip_to_vworld = np.linalg.inv(vworld_to_clip).tolist()
    im0 = _vector4(vworld_to_local, _vector4(clip_to_vworld, [0.0, 0.0, 0.0, 1.0]))
    im1 = _vector4(vworld_to_local, _vector4(clip_to_vworld, [1.0, 0.0, 0.0, 1.0]))
    lvec = _normalize([a - b for a, b in zip(im1, im0)])  # the direction only (four components)
    to_clip = vworld_to_clip.tolist()
    im0 = _vector4(to_clip, _vector4(world, [0.0, 0.0, 0.0, 1.0]))
    im1 = _vector4(to_clip, _vector4(world, [lvec[0], lvec[1], lvec[2], 1.0]))
    for v in (im0, im1):  # perspective division (w kept)
        v[0] /= v[3]
        v[1] /= v[3]
        v[2] /= v[3]
    d = [a - b for a, b in zip(im1, im0)]
    scale = 1 / math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + d[3] * d[3])
    return scale * (scale_factor * physical_width / 2)


def orientation(orient, world: np.ndarray, camera, vworld_to_clip: np.ndarray) -> list:
    """The orientation transform (4x4 row-major list) of a shape drawn with local-to-vworld ``world``.

    ``orient`` is the item's :class:`scenegraph.render.data.OrientData`; ``camera`` the CameraData
    (its ``pose``: eye to vworld; ``physical_width``: the canvas width in metres);
    ``vworld_to_clip`` the frame's projection times view matrix.
    """
    w = world.tolist()
    vworld_to_local = np.linalg.inv(world).tolist()
    pose = np.asarray(camera.pose, np.float64).tolist()
    if orient.mode == ROTATE_ABOUT_AXIS:
        eye = _point(vworld_to_local, _point(pose, [0.0, 0.0, 0.0]))
        m = _about_axis(orient.axis, eye)
    elif orient.mode == ROTATE_ABOUT_POINT:
        eye = _point(vworld_to_local, _point(pose, [0.0, 0.0, 0.0]))
        up = _point(vworld_to_local, _point(pose, [0.0, 0.01, 0.0]))  # one cm above the eye
        m = _about_point(orient.point, eye, up)
    else:
        m = _identity()  # ROTATE_NONE
    if orient.constant_scale:
        width = camera.physical_width
        if width is None:
            width = max(camera.width, 1) * METERS_PER_PIXEL
        s = _constant_scale(w, vworld_to_local, vworld_to_clip, orient.scale, width)
        m = _mul(m, [[s, 0.0, 0.0, 0.0], [0.0, s, 0.0, 0.0], [0.0, 0.0, s, 0.0], [0.0, 0.0, 0.0, 1.0]])
    return m


def oriented_world(orient, world: np.ndarray, camera, vworld_to_clip: np.ndarray) -> np.ndarray:
    """``world · orientation`` as a (4, 4) float64 array: the matrix the shape is drawn with."""
    return np.array(_mul(world.tolist(), orientation(orient, world, camera, vworld_to_clip)), np.float64)
