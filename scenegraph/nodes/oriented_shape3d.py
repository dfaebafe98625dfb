"""Java3D ``OrientedShape3D``: a Shape3D drawn turned towards the viewer, for each view.

Its local +Z axis is turned towards the eye of each canvas that draws it, whatever the transforms
above it (Java3D ``OrientedShape3DRetained.updateOrientedTransform``, run by the renderer per view):

* ``ROTATE_ABOUT_AXIS`` (default, axis (0, 1, 0)): about the alignment axis, by the signed angle
  between the eye direction and +Z projected onto the plane normal to the axis (the identity when
  either projection is degenerate: the eye on the axis, an axis parallel to Z);
* ``ROTATE_ABOUT_POINT``: about the rotation point (default (0, 0, 1)), +Z onto the eye direction and
  then +Y onto the View's up;
* ``ROTATE_NONE``: not turned (drawn as a plain Shape3D).

With constant scale enabled, the shape is also scaled about its local origin so that it is drawn the
same size whatever the transforms above it, the view scale or the perspective: as Java3D's code
computes it, one local unit spans ``scale · physicalWidth / 2`` normalized device units across the
canvas (Java3D's documentation says "``scale`` metres"; its arithmetic, reproduced here, gives this).

The node holds the parameters only; the drawing seam hands them to the backend as plain data
(``DrawItem.orient``: see :meth:`OrientedShape3D.render_orientation`) and the backend computes the
orientation per frame from the camera (:mod:`scenegraph.backend._oriented`, Java3D's arithmetic step
for step, in double; the axis, point and their components are Java ``float`` values, rounded to
float32).  A compiled OrientedShape3D is never merged with other shapes (Java3D's ``DONT_MERGE``).

Differences from Java3D
    The mode must be ROTATE_ABOUT_AXIS, ROTATE_ABOUT_POINT or ROTATE_NONE, the axis finite and
    non-zero, the point and the scale finite (IllegalArgumentException naming the shape; Java3D keeps
    any value: a zero axis gives a NaN transform).  ``getAlignmentAxis`` / ``getRotationPoint`` fill
    their argument when given and always return the value.  ``cloneNode`` copies the constant-scale
    flag and the scale too (Java3D 1.5's ``duplicateAttributes`` copies only mode, axis and point).
    Bounds, picking, collision and the lights' influencing-bounds test use the shape's unturned
    geometry; the orientation is the drawing's only.
"""

from __future__ import annotations

import math

from .._naming import python_only
from .._validate import finite_floats
from ..components.geometry import Geometry
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException
from ..math._java_scalars import f32, to_floats
from ..math.vecmath import Point3d, Point3f, Vector3d, Vector3f
from .leaf import Shape3D

__all__ = ["OrientedShape3D"]


class OrientedShape3D(Shape3D):
    """Java3D ``OrientedShape3D``: a Shape3D whose +Z axis is turned towards each view's eye.

    Constructors: ``OrientedShape3D()``, ``OrientedShape3D(geometry, appearance, mode, axis: Vector3f)``,
    ``OrientedShape3D(geometry, appearance, mode, point: Point3f)``, and both with
    ``constant_scale_enable, scale`` after them; a plain sequence may be given as ``axis=`` or
    ``point=``.  Defaults: ROTATE_ABOUT_AXIS, axis (0, 1, 0), rotation point (0, 0, 1), constant
    scale off, scale 1.0.  Every accessor needs its ALLOW_*_READ / _WRITE capability when the node is
    live or compiled (the read bits are set by default).
    """

    ROTATE_ABOUT_AXIS = 0
    ROTATE_ABOUT_POINT = 1
    ROTATE_NONE = 2

    ALLOW_MODE_READ = 20
    ALLOW_MODE_WRITE = 21
    ALLOW_AXIS_READ = 22
    ALLOW_AXIS_WRITE = 23
    ALLOW_POINT_READ = 24
    ALLOW_POINT_WRITE = 25
    ALLOW_SCALE_READ = 26
    ALLOW_SCALE_WRITE = 27
    _READ_CAPS = (20, 22, 24, 26)

    def __init__(self, geometry: Geometry | None = None, appearance=None, mode: int | None = None,
                 axis_or_point=None, constant_scale_enable: bool | None = None, scale: float | None = None,
                 *, axis=None, point=None) -> None:
        super().__init__(geometry, appearance)
        self._mode = OrientedShape3D.ROTATE_ABOUT_AXIS
        self._axis = (0.0, 1.0, 0.0)
        self._n_axis = (0.0, 1.0, 0.0)
        self._rotation_point = (0.0, 0.0, 1.0)
        self._constant_scale = False
        self._scale = 1.0
        if axis_or_point is not None:
            if axis is not None or point is not None:
                raise TypeError(f"{describe(self)}: give the axis or point once (positionally or by keyword)")
            axis, point = self._axis_or_point(axis_or_point)
        if axis is not None and point is not None:
            raise TypeError(f"{describe(self)}: OrientedShape3D takes an axis or a rotation point, not both")
        if (constant_scale_enable is None) != (scale is None):
            raise TypeError(
                f"{describe(self)}: OrientedShape3D(geometry, appearance, mode, axis|point, "
                "constantScaleEnable, scale) needs both the flag and the scale"
            )
        if mode is not None:
            self._mode = self._valid_mode(mode, "OrientedShape3D(mode)")
        elif axis is not None or point is not None or scale is not None:
            raise TypeError(
                f"{describe(self)}: OrientedShape3D(geometry, appearance, mode, axis|point) needs the mode"
            )
        if axis is not None:
            self._init_axis(self._three((axis,), "OrientedShape3D(axis)"), "OrientedShape3D(axis)")
        if point is not None:
            self._rotation_point = self._three((point,), "OrientedShape3D(point)")
        if scale is not None:
            what = "OrientedShape3D(constantScaleEnable)"
            self._constant_scale = self._valid_flag(constant_scale_enable, what)
            self._scale = self._valid_scale(scale, "OrientedShape3D(scale)")

    # -- validation ----------------------------------------------------------------------------
    def _axis_or_point(self, value):
        """The Java overload: a Vector3f/3d is the axis, a Point3f/3d the rotation point."""
        if isinstance(value, (Vector3f, Vector3d)):
            return value, None
        if isinstance(value, (Point3f, Point3d)):
            return None, value
        raise TypeError(
            f"{describe(self)}: OrientedShape3D(geometry, appearance, mode, x) takes a Vector3f (the axis) "
            f"or a Point3f (the rotation point), got {type(value).__name__}; "
            "pass a plain sequence as axis=... or point=..."
        )

    def _valid_mode(self, mode, what: str) -> int:
        if isinstance(mode, bool) or not isinstance(mode, int):
            raise TypeError(f"{describe(self)}: {what} takes an int, got {type(mode).__name__} {mode!r}")
        if mode not in (OrientedShape3D.ROTATE_ABOUT_AXIS, OrientedShape3D.ROTATE_ABOUT_POINT,
                        OrientedShape3D.ROTATE_NONE):
            raise IllegalArgumentException(
                f"{describe(self)}: {what}: {mode} is not ROTATE_ABOUT_AXIS (0), ROTATE_ABOUT_POINT (1) "
                "or ROTATE_NONE (2)"
            )
        return mode

    def _valid_flag(self, flag, what: str) -> bool:
        if not isinstance(flag, (bool, int)) or (isinstance(flag, int) and flag not in (0, 1)):
            raise TypeError(f"{describe(self)}: {what} takes a boolean, got {type(flag).__name__} {flag!r}")
        return bool(flag)

    def _valid_scale(self, scale, what: str) -> float:
        if isinstance(scale, bool) or not isinstance(scale, (int, float)):
            raise TypeError(f"{describe(self)}: {what} takes a float, got {type(scale).__name__} {scale!r}")
        scale = float(scale)
        if not math.isfinite(scale):
            raise IllegalArgumentException(f"{describe(self)}: {what}: the scale must be finite, got {scale}")
        return scale

    def _three(self, args, what: str) -> tuple:
        label = f"{describe(self)}: {what}"
        if len(args) == 1:
            return finite_floats(to_floats(args[0], 3, label), label)
        if len(args) == 3:
            return finite_floats(to_floats(args, 3, label), label)
        raise TypeError(f"{label} takes a 3-tuple or 3 floats, got {len(args)} arguments")

    def _init_axis(self, values: tuple, what: str) -> None:
        """``OrientedShape3DRetained.initAlignmentAxis``: keep the axis, and it normalized in double."""
        x, y, z = values
        if x == 0.0 and y == 0.0 and z == 0.0:
            raise IllegalArgumentException(f"{describe(self)}: {what}: the axis (0, 0, 0) has no direction")
        # Java: axis.x*axis.x + ... is float arithmetic; the normalized axis is double
        inv_mag = 1.0 / math.sqrt(f32(f32(f32(x * x) + f32(y * y)) + f32(z * z)))
        self._axis = values
        self._n_axis = (x * inv_mag, y * inv_mag, z * inv_mag)

    # -- alignment mode, axis, point -----------------------------------------------------------
    def set_alignment_mode(self, mode: int) -> None:
        """ROTATE_ABOUT_AXIS, ROTATE_ABOUT_POINT or ROTATE_NONE (ALLOW_MODE_WRITE when live or compiled)."""
        self._check_cap(OrientedShape3D.ALLOW_MODE_WRITE, "setAlignmentMode")
        self._mode = self._valid_mode(mode, "setAlignmentMode")
        self._changed()

    def get_alignment_mode(self) -> int:
        """ROTATE_ABOUT_AXIS, ROTATE_ABOUT_POINT or ROTATE_NONE (ALLOW_MODE_READ)."""
        self._check_cap(OrientedShape3D.ALLOW_MODE_READ, "getAlignmentMode")
        return self._mode

    def set_alignment_axis(self, *axis) -> None:
        """The axis of ROTATE_ABOUT_AXIS: ``(Vector3f)`` or ``(x, y, z)``, stored as Java floats.

        An axis parallel to Z makes the orientation the identity (+Z cannot turn towards the eye about
        itself).  A zero or non-finite axis raises IllegalArgumentException.  ALLOW_AXIS_WRITE.
        """
        self._check_cap(OrientedShape3D.ALLOW_AXIS_WRITE, "setAlignmentAxis")
        self._init_axis(self._three(axis, "setAlignmentAxis"), "setAlignmentAxis")
        self._changed()

    def get_alignment_axis(self, axis=None) -> Vector3f:
        """The alignment axis as given (not normalized); fills ``axis`` when given and returns it."""
        self._check_cap(OrientedShape3D.ALLOW_AXIS_READ, "getAlignmentAxis")
        return _fill(axis, self._axis, Vector3f)

    def set_rotation_point(self, *point) -> None:
        """The point ROTATE_ABOUT_POINT turns about: ``(Point3f)`` or ``(x, y, z)``, as Java floats."""
        self._check_cap(OrientedShape3D.ALLOW_POINT_WRITE, "setRotationPoint")
        self._rotation_point = self._three(point, "setRotationPoint")
        self._changed()

    def get_rotation_point(self, point=None) -> Point3f:
        """The rotation point; fills ``point`` when given and returns it (ALLOW_POINT_READ)."""
        self._check_cap(OrientedShape3D.ALLOW_POINT_READ, "getRotationPoint")
        return _fill(point, self._rotation_point, Point3f)

    # -- constant scale ------------------------------------------------------------------------
    def set_constant_scale_enable(self, constant_scale_enable: bool) -> None:
        """Draw the shape at a constant size on the screen (module doc; ALLOW_SCALE_WRITE)."""
        self._check_cap(OrientedShape3D.ALLOW_SCALE_WRITE, "setConstantScaleEnable")
        self._constant_scale = self._valid_flag(constant_scale_enable, "setConstantScaleEnable")
        self._changed()

    def get_constant_scale_enable(self) -> bool:
        """The constant scale enable flag (ALLOW_SCALE_READ)."""
        self._check_cap(OrientedShape3D.ALLOW_SCALE_READ, "getConstantScaleEnable")
        return self._constant_scale

    def set_scale(self, scale: float) -> None:
        """The size factor used when constant scale is enabled (module doc; ALLOW_SCALE_WRITE)."""
        self._check_cap(OrientedShape3D.ALLOW_SCALE_WRITE, "setScale")
        self._scale = self._valid_scale(scale, "setScale")
        self._changed()

    def get_scale(self) -> float:
        """The scale used when constant scale is enabled (ALLOW_SCALE_READ)."""
        self._check_cap(OrientedShape3D.ALLOW_SCALE_READ, "getScale")
        return self._scale

    alignment_mode = property(lambda self: self.get_alignment_mode(),
                              lambda self, v: self.set_alignment_mode(v))
    alignment_axis = property(lambda self: self.get_alignment_axis(),
                              lambda self, v: self.set_alignment_axis(v))
    rotation_point = property(lambda self: self.get_rotation_point(),
                              lambda self, v: self.set_rotation_point(v))
    constant_scale_enable = property(lambda self: self.get_constant_scale_enable(),
                                     lambda self, v: self.set_constant_scale_enable(v))
    scale = property(lambda self: self.get_scale(), lambda self, v: self.set_scale(v))

    # -- cloneTree -----------------------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "OrientedShape3D":
        """Java3D ``cloneNode``: a new OrientedShape3D with this one's geometry, appearance, orientation."""
        return self._clone_as(OrientedShape3D, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Java3D ``OrientedShape3D.duplicateAttributes``: Shape3D's, then mode, axis, point (and scale)."""
        super()._duplicate_attributes(original, force_duplicate)
        if isinstance(original, OrientedShape3D):
            self._mode = original._mode
            self._axis, self._n_axis = original._axis, original._n_axis
            self._rotation_point = original._rotation_point
            self._constant_scale, self._scale = original._constant_scale, original._scale

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_orientation(self) -> tuple:
        """Java3D ``OrientedShape3DRetained`` state, for the renderer (no capability check).

        ``(mode, normalized axis, rotation point, constant scale enable, scale)``: the mode constant,
        the axis normalized in double (``nAxis``), the rotation point as three floats, a bool and a float.
        """
        return (self._mode, self._n_axis, tuple(float(v) for v in self._rotation_point),
                self._constant_scale, self._scale)


def _fill(target, values, new):
    """Java's ``getX(Tuple3f t)``: fill ``target`` when given, return it (or a new ``new(values)``)."""
    if target is None:
        return new(*values)
    if hasattr(target, "x"):
        target.x, target.y, target.z = values
    else:
        target[0], target[1], target[2] = values
    return target
