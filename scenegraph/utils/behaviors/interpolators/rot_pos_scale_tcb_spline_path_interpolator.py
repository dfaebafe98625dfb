"""Java3D ``RotPosScaleTCBSplinePathInterpolator``: rotation, position and scale along a TCB spline."""

from __future__ import annotations

from ....behaviors import Alpha
from ....core.scene_graph_object import describe
from ....exceptions import IllegalStateException
from ....math._java_scalars import as_float, f32
from ....math.transform3d import Transform3D
from ....math.vecmath import Matrix4d, Point3f, Quat4f, Vector3f
from ....nodes.transform_group import TransformGroup
from .cubic_spline_curve import CubicSplineCurve
from .tcb_spline_path_interpolator import TCBSplinePathInterpolator

__all__ = ["RotPosScaleTCBSplinePathInterpolator"]


class RotPosScaleTCBSplinePathInterpolator(TCBSplinePathInterpolator):
    """Java3D ``RotPosScaleTCBSplinePathInterpolator(alpha, target, axisOfTransform, keys)``.

    The key frames (see :class:`TCBSplinePathInterpolator`) make a
    :class:`CubicSplineCurve`; :meth:`compute_transform` takes the segment
    between the bounding knots and, as Java3D does, builds
    ``transform = axis · R(q̂)·T(p)`` then ``transform.setScale(s)`` (the
    scale of ``axis · rotation`` is replaced, SVD) and finally
    ``transform · axis⁻¹``; ``q̂`` is the interpolated quaternion normalized.
    At α = 0 and at the end of the last segment the key frame's own values
    are used.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, keys=None) -> None:
        super().__init__(alpha, target, axis_of_transform, keys)
        frames = self.key_frames
        self.cubic_spline_curve = CubicSplineCurve(frames) if frames else CubicSplineCurve()
        self.num_segments = self.cubic_spline_curve.num_segments

    def set_axis_of_rot_pos_scale(self, axis_of_rot_pos_scale: Transform3D) -> None:
        """Java3D ``setAxisOfRotPosScale`` (deprecated): :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_rot_pos_scale)

    def get_axis_of_rot_pos_scale(self) -> Transform3D:
        """Java3D ``getAxisOfRotPosScale`` (deprecated): :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def compute_transform(self, alpha_value: float, transform: Transform3D | None = None) -> Transform3D:
        """Java3D ``computeTransform(float, Transform3D)``: fill ``transform`` (or a new one) for α."""
        if self.num_segments == 0:
            raise IllegalStateException(f"{describe(self)}: computeTransform: no key frames")
        out = Transform3D() if transform is None else transform
        if not isinstance(out, Transform3D):
            raise TypeError(f"{describe(self)}: computeTransform takes a Transform3D, "
                            f"got {type(out).__name__}")
        value = f32(as_float(alpha_value, f"{describe(self)}: computeTransform(alphaValue)"))
        self.compute_path_interpolation(value)
        index = self.lower_knot - 1
        quat, pos, scale = Quat4f(), Vector3f(), Point3f()
        if index == 0 and self.current_u == 0.0:
            kf = self.key_frames[1]
            quat.set(*kf.quat)
            pos.set(kf.position)
            scale.set(kf.scale)
        elif index == self.num_segments - 1 and self.current_u == 1.0:
            kf = self.key_frames[self.upper_knot]
            quat.set(*kf.quat)
            pos.set(kf.position)
            scale.set(kf.scale)
        else:
            segment = self.cubic_spline_curve.get_segment(index)
            segment.get_interpolated_quaternion(self.current_u, quat)
            segment.get_interpolated_position_vector(self.current_u, pos)
            segment.get_interpolated_scale(self.current_u, scale)
        quat.normalize()
        mat = Matrix4d()
        mat.set(quat)
        mat.m03, mat.m13, mat.m23 = pos.x, pos.y, pos.z
        rotation = Transform3D()
        rotation.set(mat)
        out.mul(self._axis, rotation)
        out.set_scale((scale.x, scale.y, scale.z))
        out.mul(out, self._axis_inverse)
        return out

    def clone_node(self, force_duplicate: bool = False) -> "RotPosScaleTCBSplinePathInterpolator":
        """Java3D ``cloneNode``: a new RotPosScaleTCBSplinePathInterpolator with this one's key frames."""
        return self._clone_as(RotPosScaleTCBSplinePathInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self.cubic_spline_curve = CubicSplineCurve(self.key_frames)
        self.num_segments = self.cubic_spline_curve.num_segments
