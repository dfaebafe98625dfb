"""Java3D ``KBRotPosScaleSplinePathInterpolator``: heading, pitch, bank, position, scale on a KB spline."""

from __future__ import annotations

from ....behaviors import Alpha
from ....core.scene_graph_object import describe
from ....exceptions import IllegalStateException
from ....math.transform3d import Transform3D
from ....math.vecmath import Matrix4d, Point3f, Vector3f
from ....nodes.transform_group import TransformGroup
from .kb_cubic_spline_curve import KBCubicSplineCurve
from .kb_spline_path_interpolator import KBSplinePathInterpolator

__all__ = ["KBRotPosScaleSplinePathInterpolator"]


class KBRotPosScaleSplinePathInterpolator(KBSplinePathInterpolator):
    """Java3D ``KBRotPosScaleSplinePathInterpolator(alpha, target, axisOfTransform, keys)``.

    The key frames make a :class:`KBCubicSplineCurve`; the local transform at
    α is Java3D's ``rotY(−heading) · rotX(−pitch) · rotZ(bank) · scale(s.x)``
    with the interpolated position as translation, written as
    ``axis · M · axis⁻¹``.  As in Java3D only the scale's x component is used
    (a uniform scale).  At α = 0 and at the end of the last segment the key
    frame's own values are used.
    """

    def __init__(self, alpha: Alpha | None = None, target: TransformGroup | None = None,
                 axis_of_transform: Transform3D | None = None, keys=None) -> None:
        super().__init__(alpha, target, axis_of_transform, keys)
        self._build_curve()

    def _build_curve(self) -> None:
        frames = self.key_frames
        self.cubic_spline_curve = KBCubicSplineCurve(frames) if frames else KBCubicSplineCurve()
        self.num_segments = self.cubic_spline_curve.num_segments

    def set_key_frame(self, index: int, key_frame) -> None:
        """Java3D ``setKeyFrame``: replace one key frame and rebuild the curve."""
        super().set_key_frame(index, key_frame)
        self._build_curve()

    def set_key_frames(self, key_frames) -> None:
        """Java3D ``setKeyFrames``: replace all the key frames and rebuild the curve."""
        super().set_key_frames(key_frames)
        self._build_curve()

    def set_axis_of_rot_pos_scale(self, axis_of_rot_pos_scale: Transform3D) -> None:
        """Java3D ``setAxisOfRotPosScale`` (deprecated): :meth:`set_transform_axis`."""
        self.set_transform_axis(axis_of_rot_pos_scale)

    def get_axis_of_rot_pos_scale(self) -> Transform3D:
        """Java3D ``getAxisOfRotPosScale`` (deprecated): :meth:`get_transform_axis`."""
        return self.get_transform_axis()

    def _local_transform(self, value: float) -> Transform3D:
        if self.num_segments == 0:
            raise IllegalStateException(f"{describe(self)}: computeTransform: no key frames")
        self.compute_path_interpolation(value)
        index = self.lower_knot - 1
        pos, scale = Vector3f(), Point3f()
        if index == 0 and self.current_u == 0.0:
            kf = self.key_frames[1]
        elif index == self.num_segments - 1 and self.current_u == 1.0:
            kf = self.key_frames[self.upper_knot]
        else:
            kf = None
        if kf is not None:
            heading, pitch, bank = kf.heading, kf.pitch, kf.bank
            pos.set(kf.position)
            scale.set(kf.scale)
        else:
            segment = self.cubic_spline_curve.get_segment(index)
            u = self.current_u
            heading, pitch, bank = (segment.get_interpolated_heading(u), segment.get_interpolated_pitch(u),
                                    segment.get_interpolated_bank(u))
            segment.get_interpolated_position_vector(u, pos)
            segment.get_interpolated_scale(u, scale)
        pitch_mat, bank_mat, mat, scale_mat = Matrix4d(), Matrix4d(), Matrix4d(), Matrix4d()
        pitch_mat.rot_x(-pitch)
        bank_mat.rot_z(bank)
        mat.rot_y(-heading)
        mat.mul(pitch_mat)
        mat.mul(bank_mat)
        scale_mat.set(float(scale.x))  # Java3D: "we cheat by just taking the x scale component"
        mat.mul(scale_mat)
        mat.m03, mat.m13, mat.m23 = pos.x, pos.y, pos.z
        rotation = Transform3D()
        rotation.set(mat)
        return rotation

    def clone_node(self, force_duplicate: bool = False) -> "KBRotPosScaleSplinePathInterpolator":
        """Java3D ``cloneNode``: a new KBRotPosScaleSplinePathInterpolator with this one's key frames."""
        return self._clone_as(KBRotPosScaleSplinePathInterpolator, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._build_curve()
