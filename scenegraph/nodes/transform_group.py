"""TransformGroup: a group whose children are placed by a Transform3D."""

from __future__ import annotations

import numpy as np

from .._naming import python_only
from ..exceptions import BadTransformException
from ..math.transform3d import Transform3D
from .group import Group
from ..core.scene_graph_object import describe

__all__ = ["TransformGroup"]


def _as_transform(value, owner, what: str) -> Transform3D:
    """A new Transform3D holding a copy of ``value``."""
    if isinstance(value, Transform3D) or (type(value) is np.ndarray and value.shape == (4, 4)
                                          and value.dtype == np.float64):
        return Transform3D(value)  # no conversion can fail
    try:
        return Transform3D(value)
    except (TypeError, ValueError) as exc:
        raise TypeError(
            f"{describe(owner)}: {what} takes a Transform3D (or a 4x4 matrix / 16 numbers), got {value!r}"
        ) from exc


class TransformGroup(Group):
    """Java3D ``TransformGroup``: ``child coordinates -> parent coordinates`` by a Transform3D.

    The transform is copied in and out (as in Java3D).  A transform that is not
    affine raises :class:`BadTransformException`, live or not; changing it on a
    live or compiled group needs ALLOW_TRANSFORM_WRITE.
    """

    ALLOW_TRANSFORM_READ = 17
    ALLOW_TRANSFORM_WRITE = 18
    _READ_CAPS = (17,)

    def __init__(self, t1: Transform3D | None = None) -> None:
        super().__init__()
        self._hold(Transform3D() if t1 is None else self._validated(t1, "TransformGroup(t1)"))

    def _hold(self, transform: Transform3D) -> None:
        self._tserial = 0  # setTransform calls (with a pose store's writes: _transform_serial)
        self._pose = None  # (PoseStore, row) while a pose store holds this group's matrix
        self._transform = transform

    @classmethod
    def _adopting(cls, t1: Transform3D) -> "TransformGroup":
        """A new group holding ``t1`` itself (affine, held by nothing else) as its transform, not a
        checked copy: what the model loaders build with, having checked the matrix as they read it."""
        group = cls.__new__(cls)
        super(TransformGroup, group).__init__()
        group._hold(t1)
        return group

    def _validated(self, t, what: str) -> Transform3D:
        t = _as_transform(t, self, what)
        if not t.is_affine():
            raise BadTransformException(f"{describe(self)}: {what}: non-affine transform\n{t._m}")
        return t

    def set_transform(self, t1: Transform3D) -> None:
        """Copy ``t1`` into this group (BadTransformException if it is not affine)."""
        self._check_cap(TransformGroup.ALLOW_TRANSFORM_WRITE, "setTransform")
        self._transform._set_copy(self._validated(t1, "setTransform"))  # in place: a pose store may hold _m
        self._tserial += 1
        self._invalidate_bounds()

    @property
    def _transform_serial(self) -> int:
        """How many times the transform was set (``setTransform`` and a pose store's writes): what
        WakeupOnTransformChange compares."""
        pose = self._pose
        return self._tserial if pose is None else self._tserial + int(pose[0].writes[pose[1]])

    @property
    def revision(self) -> int:
        """A counter bumped by every change of state, a pose store's writes included."""
        pose = self._pose
        return self._revision if pose is None else self._revision + int(pose[0].writes[pose[1]])

    def get_transform(self, t1: Transform3D | None = None) -> Transform3D:
        """Copy this group's transform into ``t1`` when given; return it (or a new copy)."""
        self._check_cap(TransformGroup.ALLOW_TRANSFORM_READ, "getTransform")
        if t1 is None:
            return Transform3D(self._transform)
        t1.set(self._transform)
        return t1

    transform = property(lambda self: self.get_transform(), lambda self, v: self.set_transform(v))

    def clone_node(self, force_duplicate: bool = False) -> "TransformGroup":
        """Java3D ``cloneNode``: a new TransformGroup with a copy of this one's transform."""
        return self._clone_as(TransformGroup, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._transform = Transform3D(original._transform)
        self._pose = None

    def _contribution(self):
        """The children's bounds moved by this group's transform (cached with the bounds)."""
        if self._contrib_cache is None and self._bounds_cache is not None:
            moved = self._bounds_cache.clone()
            moved.transform(self._transform)
            self._contrib_cache = moved
        return self._contrib_cache

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_matrix(self) -> np.ndarray:
        """Java3D ``TransformGroupRetained`` state, for the renderer.

        The local transform as a (4, 4) float64 matrix: the stored one, not a copy (do not modify).  What
        ``getTransform`` returns, without the ALLOW_TRANSFORM_READ check or the copy: the renderer's read, on
        its hot path (Java3D ``TransformGroupRetained.getCurrentLocalToVworld``).
        """
        return self._transform._m
