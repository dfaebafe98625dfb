"""Java3D ``Billboard``: a behavior that turns a TransformGroup so its local +Z axis faces the viewer.

Each frame (a passive ``WakeupOnElapsedFrames(0, true)``, armed in
``initialize`` and after every stimulus) ``Billboard.processStimulus`` reads
the primary View's first Canvas3D: the centre eye in image-plate
coordinates, moved to the virtual world by ``getImagePlateToVworld`` and
into the target's parent frame by the inverse of the target's
local-to-vworld (which does not include the target's own transform).  Then:

* ``ROTATE_ABOUT_AXIS`` (default, axis (0, 1, 0)): the eye direction and +Z
  are projected onto the plane normal to the axis; the target becomes the
  rotation about the axis by the signed angle between them.  When either
  projection is degenerate (the eye on the axis, or an axis parallel to Z)
  the target becomes the identity.
* ``ROTATE_ABOUT_POINT``: a rotation ``zRotate`` takes +Z onto the eye
  direction, then a rotation about the eye direction turns the rotated +Y
  onto the View's up (the direction to a point 1 cm above the eye in image
  plate); both are applied about the rotation point (default (0, 0, 1)).

The target is written only when the new transform differs from the current
one by more than ``EPSILON`` (1e-6) in some element (Java3D's
``epsilonEquals`` test).  All the arithmetic is Java3D's, step for step, in
double (the axis and point are Java ``float`` values, rounded to float32).

Differences from Java3D
    The alignment mode must be ROTATE_ABOUT_AXIS or ROTATE_ABOUT_POINT and
    the axis must be finite and non-zero (IllegalArgumentException naming the
    billboard; Java3D keeps any value, and a zero axis makes a NaN
    transform).  When the primary View has no Canvas3D the billboard does
    nothing that frame and re-arms (Java3D's ``getCanvas3D(0)`` would throw).
    ``get_alignment_axis`` / ``get_rotation_point`` fill their argument when
    given and always return the value.
"""

from __future__ import annotations

import math

from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException
from ..math._java_scalars import f32, to_floats
from ..math.transform3d import Transform3D
from ..math.vecmath import AxisAngle4d, Point3d, Point3f, Vector3d, Vector3f
from ..nodes.transform_group import TransformGroup
from .._validate import finite_floats
from .behavior import Behavior
from .wakeup import WakeupOnElapsedFrames

__all__ = ["Billboard"]

#: Java3D ``Billboard.EPSILON``: the projection and ``epsilonEquals`` tolerance.
EPSILON = 1.0e-6


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(v1, v2) -> list:
    """``Vector3d.cross(v1, v2)``."""
    return [v1[1] * v2[2] - v1[2] * v2[1], v2[0] * v1[2] - v2[2] * v1[0], v1[0] * v2[1] - v1[1] * v2[0]]


def _normalize(v) -> list:
    """``Vector3d.normalize()``: times the reciprocal of the length."""
    norm = 1.0 / math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) if any(v) else math.inf
    return [v[0] * norm, v[1] * norm, v[2] * norm]


def _project_to_plane(proj, plane):
    """``Billboard.projectToPlane``: ``proj`` minus its ``plane`` component, normalized; None if ~0 long."""
    dis = _dot(plane, proj)
    x, y, z = proj[0] - plane[0] * dis, proj[1] - plane[1] * dis, proj[2] - plane[2] * dis
    length = math.sqrt(x * x + y * y + z * z)
    if length < EPSILON:
        return None
    s = 1 / length
    return [x * s, y * s, z * s]


def _clamped_acos(dot: float) -> float:
    return math.acos(1.0 if dot > 1.0 else -1.0 if dot < -1.0 else dot)


def _rotation(axis, angle: float) -> Transform3D:
    """``Transform3D.set(AxisAngle4d(axis, angle))``."""
    t = Transform3D()
    t.set(AxisAngle4d(axis[0], axis[1], axis[2], angle))
    return t


class Billboard(Behavior):
    """Java3D ``Billboard``: keeps a TransformGroup's +Z axis pointing at the primary View's eye.

    ``Billboard()``, ``Billboard(tg)``, ``Billboard(tg, mode, axis: Vector3f)``
    and ``Billboard(tg, mode, point: Point3f)`` (or the keywords ``axis=`` /
    ``point=``).  Defaults: ROTATE_ABOUT_AXIS about (0, 1, 0), rotation point
    (0, 0, 1), no target (the billboard then does nothing).  Like every
    behavior it runs only with scheduling bounds (or a scheduling
    BoundingLeaf) that meet an active ViewPlatform.  A live target needs
    ``TransformGroup.ALLOW_TRANSFORM_WRITE`` (otherwise its ``setTransform``
    raises CapabilityNotSetException, which the scheduler reports).
    """

    ROTATE_ABOUT_AXIS = 0
    ROTATE_ABOUT_POINT = 1

    def __init__(self, tg: TransformGroup | None = None, mode: int | None = None, axis_or_point=None, *,
                 axis=None, point=None) -> None:
        super().__init__()
        self._wakeup_frame = WakeupOnElapsedFrames(0, True)
        self._mode = Billboard.ROTATE_ABOUT_AXIS
        self._axis = (0.0, 1.0, 0.0)
        self._n_axis = (0.0, 1.0, 0.0)
        self._rotation_point = (0.0, 0.0, 1.0)
        self._tg = self._checked_target(tg, "Billboard(tg)")
        if axis_or_point is not None:
            if axis is not None or point is not None:
                raise TypeError(f"{describe(self)}: give the axis or point once (positionally or by keyword)")
            axis, point = self._axis_or_point(axis_or_point)
        if axis is not None and point is not None:
            raise TypeError(f"{describe(self)}: Billboard takes an axis or a rotation point, not both")
        if mode is not None:
            self.set_alignment_mode(mode)
        elif axis is not None or point is not None:
            raise TypeError(f"{describe(self)}: Billboard(tg, mode, axis|point) needs the mode")
        if axis is not None:
            self.set_alignment_axis(axis)
        if point is not None:
            self.set_rotation_point(point)

    def _axis_or_point(self, value):
        """The Java overload: a Vector3f/3d is the axis, a Point3f/3d the rotation point."""
        if isinstance(value, (Vector3f, Vector3d)):
            return value, None
        if isinstance(value, (Point3f, Point3d)):
            return None, value
        raise TypeError(
            f"{describe(self)}: Billboard(tg, mode, x) takes a Vector3f (the axis) or a Point3f "
            f"(the rotation point), got {type(value).__name__}; "
            "pass a plain sequence as axis=... or point=..."
        )

    def _checked_target(self, tg, what: str):
        if tg is not None and not isinstance(tg, TransformGroup):
            raise TypeError(f"{describe(self)}: {what} takes a TransformGroup (or None), got {describe(tg)}")
        return tg

    # -- alignment mode, axis, point, target ---------------------------------------------------
    def set_alignment_mode(self, mode: int) -> None:
        """ROTATE_ABOUT_AXIS or ROTATE_ABOUT_POINT (IllegalArgumentException otherwise)."""
        if isinstance(mode, bool) or not isinstance(mode, int):
            raise TypeError(
                f"{describe(self)}: setAlignmentMode takes an int, got {type(mode).__name__} {mode!r}"
            )
        if mode not in (Billboard.ROTATE_ABOUT_AXIS, Billboard.ROTATE_ABOUT_POINT):
            raise IllegalArgumentException(
                f"{describe(self)}: setAlignmentMode: {mode} is neither ROTATE_ABOUT_AXIS (0) nor "
                "ROTATE_ABOUT_POINT (1)"
            )
        self._mode = mode

    def get_alignment_mode(self) -> int:
        """ROTATE_ABOUT_AXIS or ROTATE_ABOUT_POINT."""
        return self._mode

    def set_alignment_axis(self, *axis) -> None:
        """The axis of ROTATE_ABOUT_AXIS: ``(Vector3f)`` or ``(x, y, z)``, stored as Java floats.

        An axis parallel to Z makes the target the identity (+Z cannot turn
        towards the eye about itself).  A zero or non-finite axis raises
        IllegalArgumentException.
        """
        values = self._three(axis, "setAlignmentAxis")
        x, y, z = values
        if x == 0.0 and y == 0.0 and z == 0.0:
            raise IllegalArgumentException(
                f"{describe(self)}: setAlignmentAxis: the axis (0, 0, 0) has no direction"
            )
        # Java: axis.x*axis.x + ... is float arithmetic; the normalized axis is double
        inv_mag = 1.0 / math.sqrt(f32(f32(f32(x * x) + f32(y * y)) + f32(z * z)))
        self._axis = values
        self._n_axis = (x * inv_mag, y * inv_mag, z * inv_mag)

    def get_alignment_axis(self, axis=None) -> Vector3f:
        """The alignment axis as given (not normalized); fills ``axis`` when given and returns it."""
        return _fill(axis, self._axis, Vector3f)

    def set_rotation_point(self, *point) -> None:
        """The point ROTATE_ABOUT_POINT turns about: ``(Point3f)`` or ``(x, y, z)``, as Java floats."""
        self._rotation_point = self._three(point, "setRotationPoint")

    def get_rotation_point(self, point=None) -> Point3f:
        """The rotation point; fills ``point`` when given and returns it."""
        return _fill(point, self._rotation_point, Point3f)

    def set_target(self, tg: TransformGroup | None) -> None:
        """The TransformGroup this billboard writes (None: the billboard does nothing)."""
        self._tg = self._checked_target(tg, "setTarget")

    def get_target(self) -> TransformGroup | None:
        """The TransformGroup this billboard writes."""
        return self._tg

    def _three(self, args, what: str) -> tuple:
        label = f"{describe(self)}: {what}"
        if len(args) == 1:
            return finite_floats(to_floats(args[0], 3, label), label)
        if len(args) == 3:
            return finite_floats(to_floats(args, 3, label), label)
        raise TypeError(f"{label} takes a 3-tuple or 3 floats, got {len(args)} arguments")

    alignment_mode = property(lambda self: self.get_alignment_mode(),
                              lambda self, v: self.set_alignment_mode(v))
    alignment_axis = property(lambda self: self.get_alignment_axis(),
                              lambda self, v: self.set_alignment_axis(v))
    rotation_point = property(lambda self: self.get_rotation_point(),
                              lambda self, v: self.set_rotation_point(v))
    target = property(lambda self: self.get_target(), lambda self, v: self.set_target(v))

    # -- the behavior --------------------------------------------------------------------------
    def initialize(self) -> None:
        """Java3D ``Billboard.initialize``: arm the passive ``WakeupOnElapsedFrames(0, true)``."""
        self.wakeup_on(self._wakeup_frame)

    def process_stimulus(self, criteria) -> None:
        """Java3D ``Billboard.processStimulus``: write the target's rotation, then re-arm (module doc)."""
        tg = self._tg
        view = self.get_view()
        if tg is not None and view is not None and view._canvases:
            canvas = view.get_canvas3d(0)
            prev = Transform3D(tg._transform)
            if self._mode == Billboard.ROTATE_ABOUT_AXIS:
                bb = self._about_axis(canvas, tg)
            else:
                bb = self._about_point(canvas, tg)
            if not prev.epsilon_equals(bb, EPSILON):
                tg.set_transform(bb)
        self.wakeup_on(self._wakeup_frame)

    @staticmethod
    def _to_local(canvas, tg, points) -> list:
        """Image-plate points -> virtual world -> the target's parent frame (vWorldToLocal)."""
        plate_to_vworld = canvas.get_image_plate_to_vworld()
        world = [plate_to_vworld.transform(p) for p in points]
        vworld_to_local = Transform3D(tg._local_to_vworld_matrix())
        vworld_to_local.invert()
        return [vworld_to_local.transform(p) for p in world]

    def _about_axis(self, canvas, tg) -> Transform3D:
        """The ROTATE_ABOUT_AXIS branch of ``processStimulus``."""
        (view_position,) = self._to_local(canvas, tg, [canvas.get_center_eye_in_image_plate(Point3d())])
        n_axis = self._n_axis
        eye_vec = _project_to_plane(_normalize(list(view_position)), n_axis)
        z_axis = _project_to_plane([0.0, 0.0, 1.0], n_axis) if eye_vec is not None else None
        bb = Transform3D()
        if z_axis is None:
            return bb  # identity
        sign = 1.0 if _dot(_cross(eye_vec, z_axis), n_axis) > 0.0 else -1.0
        angle = sign * _clamped_acos(_dot(eye_vec, z_axis))
        return _rotation(n_axis, -angle)  # -angle: the transform undoes the rotation by angle

    def _about_point(self, canvas, tg) -> Transform3D:
        """The ROTATE_ABOUT_POINT branch of ``processStimulus``."""
        eye = canvas.get_center_eye_in_image_plate(Point3d())
        up = Point3d(eye.x, eye.y + 0.01, eye.z)  # one cm above the eye, in physical space
        view_position, y_up_point = self._to_local(canvas, tg, [eye, up])
        eye_vec = _normalize(list(view_position))
        y_up = _normalize([a - b for a, b in zip(y_up_point, view_position)])
        vector = _cross(eye_vec, [0.0, 0.0, 1.0])  # the axis turning +Z onto the eye direction
        if math.sqrt(_dot(vector, vector)) > 0.0001:
            z_rotate = _rotation(vector, -_clamped_acos(_dot(eye_vec, [0.0, 0.0, 1.0])))
        else:
            z_rotate = Transform3D()
            z_rotate.set(1.0)
        y_axis = _project_to_plane(list(z_rotate.transform(Vector3d(0.0, 1.0, 0.0))), eye_vec)
        y_up = _project_to_plane(y_up, eye_vec) if y_axis is not None else None
        if y_up is None:
            return Transform3D()  # identity
        angle = _clamped_acos(_dot(y_up, y_axis))
        if _dot(eye_vec, _cross(y_up, y_axis)) < 0:
            angle *= -1
        y_rotate = _rotation(eye_vec, -angle)
        rp = [float(v) for v in self._rotation_point]
        bb = Transform3D()
        bb.set(Vector3d(*rp))  # translate to the rotation point
        bb.mul(y_rotate)
        bb.mul(z_rotate)
        back = Transform3D()
        back.set(Vector3d(-rp[0], -rp[1], -rp[2]))  # and back
        bb.mul(back)
        return bb

    # -- cloneTree -----------------------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Billboard":
        """Java3D ``cloneNode``: a new Billboard with this one's attributes."""
        return self._clone_as(Billboard, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Java3D ``Billboard.duplicateAttributes``: mode, axis, rotation point and target."""
        super()._duplicate_attributes(original, force_duplicate)
        self._mode = original._mode
        self._axis, self._n_axis = original._axis, original._n_axis
        self._rotation_point = original._rotation_point
        self._tg = original._tg  # moved to its copy by update_node_references

    def update_node_references(self, reference_table) -> None:
        """Java3D ``Billboard.updateNodeReferences``: the target becomes its copy made by the cloneTree."""
        super().update_node_references(reference_table)
        if self._tg is not None:
            self._tg = reference_table.get_new_object_reference(self._tg)


def _fill(target, values, new):
    """Java's ``getX(Tuple3f t)``: fill ``target`` when given, return it (or a new ``new(values)``)."""
    if target is None:
        return new(*values)
    if hasattr(target, "x"):
        target.x, target.y, target.z = values
    else:
        target[0], target[1], target[2] = values
    return target
