"""TransformGroupArray: many TransformGroups moved by one call (a Python extra; Java3D has none).

``TransformGroup.setTransform`` per group costs a few microseconds of Python each (checks, a copy, the
change notifications), so a thousand groups moved every frame cost milliseconds before the renderer
even starts.  A :class:`TransformGroupArray` holds the matrices of its groups as rows of one numpy
array (a :class:`~scenegraph.nodes._poses.PoseStore`, the storage the batched interpolators write) and
:meth:`TransformGroupArray.set_transforms` writes them all from a ``(K, 4, 4)`` array: one check of the
whole array, one copy, one notification; the render seam then places the shapes below them with stacked
matrix products (:mod:`scenegraph.render._pose_plan`).

Each group ends in the state ``group.setTransform(matrices[k])`` leaves: the same matrix, Java3D's
classification (affine, the rest computed when asked), its transform-change count and revision bumped
(``WakeupOnTransformChange`` fires), its ancestors' bounds invalidated.  The rules are Java3D's too: a
live or compiled group needs ALLOW_TRANSFORM_WRITE (``CapabilityNotSetException``), a matrix that is not
affine or not finite is a ``BadTransformException`` naming the group, and a failed call writes nothing.
"""

from __future__ import annotations

import numpy as np

from ..core.scene_graph_object import describe
from ..exceptions import BadTransformException, CapabilityNotSetException
from ..math.transform3d import _AFFINE_BIT, _ALL_DIRTY, AFFINE
from ._poses import PoseStore
from .transform_group import TransformGroup

__all__ = ["TransformGroupArray"]

_WRITE = TransformGroup.ALLOW_TRANSFORM_WRITE
_LOW, _HIGH = 1.0 - 1.0e-5, 1.0 + 1.0e-5  # affine_last_row's test, on every matrix at once


class TransformGroupArray:
    """The TransformGroups ``groups`` (distinct), whose transforms :meth:`set_transforms` writes at once.

    A group can be in one array (or be a batched interpolator's target) at a time: a group already held
    is a ValueError.  :meth:`release` (or leaving a ``with`` block) gives every group its own matrix
    again; until then ``setTransform`` and every other TransformGroup method keep working on each group.
    """

    def __init__(self, groups) -> None:
        groups = list(groups)
        seen = set()
        for k, group in enumerate(groups):
            if not isinstance(group, TransformGroup):
                raise TypeError(f"TransformGroupArray: groups[{k}] is not a TransformGroup: {group!r}")
            if id(group) in seen:
                raise ValueError(f"TransformGroupArray: {describe(group)} is given twice")
            if group._pose is not None:
                raise ValueError(f"TransformGroupArray: {describe(group)}'s transform is already held in bulk "
                                 "(by another TransformGroupArray, or as a batched interpolator's target)")
            seen.add(id(group))
        self._store = PoseStore(groups)
        self._groups = groups

    def __len__(self) -> int:
        return len(self._groups)

    def __enter__(self) -> "TransformGroupArray":
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    @property
    def groups(self) -> list:
        """The groups, in row order (a new list)."""
        return list(self._groups)

    def get_transforms(self) -> np.ndarray:
        """A ``(K, 4, 4)`` copy of the groups' matrices (no capability check: see ``getTransform``)."""
        self._check_held()
        return self._store.matrices.copy()

    def set_transforms(self, matrices) -> None:
        """Copy ``matrices[k]`` into group ``k``'s transform, for every group: ``setTransform`` K times."""
        self._check_held()
        m = np.asarray(matrices, dtype=np.float64)
        if m.shape != (len(self._groups), 4, 4):
            raise ValueError(f"TransformGroupArray.set_transforms: expected a ({len(self._groups)}, 4, 4) array, "
                             f"got shape {m.shape}")
        for group in self._groups:
            if (group._live_count or group._compiled) and not group._caps >> _WRITE & 1:
                raise CapabilityNotSetException(
                    f"{describe(group)}: setTransform needs ALLOW_TRANSFORM_WRITE (set_transforms)")
        last = m[:, 3, :]
        bad = ~(np.isfinite(m).all(axis=(1, 2)) & (np.abs(last[:, :3]) < 1.0e-5).all(axis=1)
                & (last[:, 3] > _LOW) & (last[:, 3] < _HIGH))
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise BadTransformException(
                f"{describe(self._groups[k])}: set_transforms: matrices[{k}] is a non-affine transform\n{m[k]}")
        everything = np.arange(len(self._groups))
        # what setTransform(ndarray) leaves: affine, the rest of the classification computed when asked
        self._store.write(everything, m, AFFINE, _ALL_DIRTY & ~_AFFINE_BIT,
                          lambda: [(group, group._parent_node()) for group in self._groups], True)

    def release(self) -> None:
        """Give every group a matrix of its own again (the same values); the array is then empty."""
        self._store.release()
        self._groups = []

    def _check_held(self) -> None:
        if self._store.released:
            raise ValueError("TransformGroupArray: released (its groups hold their own matrices again)")
