"""Many TransformGroups' matrices in one numpy array: the storage batched behaviors write.

A :class:`PoseStore` takes the Transform3D of each of its TransformGroups and
makes its ``(4, 4)`` matrix a row of one ``(K, 4, 4)`` float64 array (the
Transform3D keeps working on that row: every Transform3D method writes its
matrix in place, and ``TransformGroup.setTransform`` copies into it).  The
behavior scheduler can then read the transforms of a thousand groups with
one gather (``store.matrices[rows]``) and write them with one scatter, and
tell the renderers once which rows moved (:meth:`publish`) where a
``setTransform`` per group would notify a thousand times.

A group belongs to at most one store at a time (``TransformGroup._pose``);
:meth:`release` gives every group back a matrix of its own.
"""

from __future__ import annotations

import numpy as np

from ..core.scene_graph_object import notify

__all__ = ["PoseStore"]


class PoseStore:
    """The matrices of ``groups`` (TransformGroups, each at most once) as rows of ``matrices``.

    Groups already held by another store are skipped: :attr:`groups` lists the
    ones held, ``row_of`` maps ``id(group)`` to its row.
    """

    def __init__(self, groups) -> None:
        held, seen = [], set()
        for group in groups:
            if id(group) in seen or group._pose is not None:
                continue
            seen.add(id(group))
            held.append(group)
        self.groups = held
        self.matrices = np.empty((len(held), 4, 4))
        self.writes = np.zeros(len(held), dtype=np.int64)  # per row: transforms written (serial, revision)
        self.row_of: dict[int, int] = {}
        for row, group in enumerate(held):
            t = group._transform
            self.matrices[row] = t._m
            t._m = self.matrices[row]
            group._pose = (self, row)
            self.row_of[id(group)] = row
        self.released = False

    def holds(self, group) -> bool:
        """Whether ``group``'s matrix is a row of this store (and still in it)."""
        pose = group._pose
        return pose is not None and pose[0] is self and group._transform._m.base is self.matrices

    def publish(self, rows: np.ndarray) -> None:
        """Tell the change observers that the groups at ``rows`` got new transforms (kind ``"poses"``)."""
        if len(rows):
            notify("poses", self, rows)

    def release(self) -> None:
        """Give every group a matrix of its own again (same values); the store is then empty."""
        if self.released:
            return
        notify("poses_released", self)  # renderers first bring what they derived from the rows up to date
        self.released = True
        for group in self.groups:
            if group._pose is not None and group._pose[0] is self:
                t = group._transform
                if t._m.base is self.matrices:
                    t._m = t._m.copy()
                group._pose = None
                writes = int(self.writes[self.row_of[id(group)]])
                group._tserial += writes
                group._revision += writes
        self.groups = []
        self.row_of = {}
