"""Many TransformGroups' matrices in one numpy array: the storage batched behaviors write.

A :class:`PoseStore` takes the Transform3D of each of its TransformGroups and
makes its ``(4, 4)`` matrix a row of one ``(K, 4, 4)`` float64 array (the
Transform3D keeps working on that row: every Transform3D method writes its
matrix in place, and ``TransformGroup.setTransform`` copies into it).  The
behavior scheduler can then read the transforms of a thousand groups with
one gather (``store.matrices[rows]``) and write them with one scatter, and
tell the renderers once which rows moved (:meth:`publish`) where a
``setTransform`` per group would notify a thousand times.

While held, the group's Transform3D also keeps its classification (Java3D's
type and dirty bits, the auto-normalize flag) in the store's ``types``,
``dirty`` and ``normalize`` arrays (its class is :class:`_HeldTransform3D`,
whose ``_type``/``_dirty``/``_auto_normalize`` read and write them), so a batch
can set a thousand classifications with one assignment too.

A group belongs to at most one store at a time (``TransformGroup._pose``);
:meth:`release` gives every group back a matrix and a classification of its own.
"""

from __future__ import annotations

import numpy as np

from ..core.scene_graph_object import notify
from ..math.transform3d import Transform3D, _restore
from .node import BOUNDS_EPOCH

__all__ = ["PoseStore"]

_STATE = ("_type", "_dirty", "_auto_normalize")


def _held(array_name: str, cast):
    def get(self):
        return cast(getattr(self._held_store, array_name)[self._held_row])

    def put(self, value):
        getattr(self._held_store, array_name)[self._held_row] = value

    return property(get, put)


class _HeldTransform3D(Transform3D):
    """A Transform3D whose matrix is a row of a PoseStore and whose classification is in its arrays."""

    _type = _held("types", int)
    _dirty = _held("dirty", int)
    _auto_normalize = _held("normalize", bool)

    def __reduce__(self):  # a pickled copy is a plain Transform3D with the same state
        state = (self._type, self._dirty, self._rot, self._scales, self._auto_normalize)
        return (_restore, (Transform3D, self._mat(), state))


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
        self.types = np.zeros(len(held), dtype=np.int64)
        self.dirty = np.zeros(len(held), dtype=np.int64)
        self.normalize = np.zeros(len(held), dtype=bool)
        self.row_of: dict[int, int] = {}
        self.bounds_epoch = None  # BOUNDS_EPOCH when every row's bounds were last invalidated (write)
        for row, group in enumerate(held):
            t = group._transform
            self.matrices[row] = t._m
            self.types[row], self.dirty[row], self.normalize[row] = t._type, t._dirty, t._auto_normalize
            t._m = self.matrices[row]
            t._held_store, t._held_row = self, row
            t.__class__ = _HeldTransform3D
            group._pose = (self, row)
            self.row_of[id(group)] = row
        self.released = False

    def holds(self, group) -> bool:
        """Whether ``group``'s matrix is a row of this store (and still in it)."""
        pose = group._pose
        return pose is not None and pose[0] is self and group._transform._m.base is self.matrices

    def write(self, rows: np.ndarray, matrices, types, dirty, pairs, whole: bool) -> None:
        """Rows ``rows`` := ``matrices``, each group left as ``setTransform`` leaves it, the renderers told
        once: its classification (``types``, ``dirty``; auto-normalize off), its transform-change serial
        and revision bumped, its contribution to its parent's bounds and the parent's bounds invalidated.

        ``pairs()`` gives the ``(group, parent)`` of the rows written (parent None at a root); it is called
        only when some bounds were computed since this store's last write of every row (``whole``)."""
        self.matrices[rows] = matrices
        self.writes[rows] += 1  # the groups' transform-change serial and revision
        self.types[rows] = types
        self.dirty[rows] = dirty
        self.normalize[rows] = False
        if BOUNDS_EPOCH[0] != self.bounds_epoch:  # some bounds were computed since the last write
            for group, parent in pairs():
                group._contrib_cache = None
                if parent is not None and parent._bounds_valid:
                    parent._invalidate_bounds_quietly()
            if whole:
                self.bounds_epoch = BOUNDS_EPOCH[0]
        self.publish(rows)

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
                if type(t) is _HeldTransform3D:
                    state = [getattr(t, name) for name in _STATE]
                    t.__class__ = Transform3D
                    for name, value in zip(_STATE, state):
                        setattr(t, name, value)
                    del t._held_store, t._held_row
                group._pose = None
                writes = int(self.writes[self.row_of[id(group)]])
                group._tserial += writes
                group._revision += writes
        self.groups = []
        self.row_of = {}
