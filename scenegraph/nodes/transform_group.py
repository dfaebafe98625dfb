"""TransformGroup: a group whose children are placed by a Transform3D."""

from __future__ import annotations

import types

import numpy as np

from .._naming import python_only
from ..exceptions import BadTransformException
from ..math.transform3d import (
    _AFFINE_BIT, _ALL_DIRTY, _F64, _ROTATION_BIT, _SCALE_BIT, AFFINE, Transform3D, _finite, affine_last_row,
)
from .group import Group
from ..core.scene_graph_object import _observers, describe, notify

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
        """Copy ``t1`` into this group (BadTransformException if it is not affine).

        ``t1`` is a Transform3D, or anything ``Transform3D(t1)`` takes (a (4, 4) array, 16 numbers).
        """
        if (self._live_count or self._compiled) and not self._caps >> 18 & 1:  # ALLOW_TRANSFORM_WRITE
            self._require_cap(TransformGroup.ALLOW_TRANSFORM_WRITE, "setTransform")
        # The fast paths leave this group's transform in the state the general path below leaves it
        # (``_set_copy`` of a checked copy ``Transform3D(t1)``): the same matrix, type and dirty bits.
        if isinstance(t1, Transform3D):
            if t1._dirty & _AFFINE_BIT:  # t1.isAffine(), cached in t1 as that caches it (t1 reused: once)
                t1._classify_affine()
            m, kind, dirty = t1._m, t1._type, t1._dirty
            if not kind & AFFINE:
                raise BadTransformException(f"{describe(self)}: setTransform: non-affine transform\n{m}")
            target = self._transform
            target._m[...] = m  # in place: a pose store may hold _m
            target._type, target._dirty = kind, dirty | _ROTATION_BIT | _SCALE_BIT  # rot, scales not copied
            target._auto_normalize = t1._auto_normalize
        elif type(t1) is np.ndarray and t1.dtype is _F64 and t1.shape == (4, 4):
            values = t1.ravel().tolist()
            if not (affine_last_row(values[12], values[13], values[14], values[15]) and _finite(values)):
                raise BadTransformException(f"{describe(self)}: setTransform: non-affine transform\n{t1}")
            target = self._transform
            target._m[...] = t1
            target._type, target._dirty, target._auto_normalize = AFFINE, _ALL_DIRTY & ~_AFFINE_BIT, False
        else:
            self._transform._set_copy(self._validated(t1, "setTransform"))
        self._tserial += 1
        # _invalidate_bounds(), inlined: _changed(), then the walk up (nothing to do when this group's
        # bounds and its parent's are stale already, as after the previous move)
        self._revision += 1
        if self._live_count and _observers:
            notify("changed", self)
        if self._bounds_valid or self._contrib_cache is not None:  # (a TransformGroup has no _links)
            self._invalidate_bounds_quietly()
        else:
            parent = self._parent_node()
            if parent is not None and parent._bounds_valid:
                self._invalidate_bounds_quietly()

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


def _fixed_arity_twin(cls, snake: str, camel: str) -> None:
    """Replace ``cls.camel`` (the ``*args, **kwargs`` twin :class:`JavaNames` made) by a copy of the
    implementation under the twin's name and metadata: no call in between (``setTransform`` is on the
    move path)."""
    made, implementation = cls.__dict__[camel], cls.__dict__[snake]
    twin = types.FunctionType(implementation.__code__, implementation.__globals__, camel,
                              implementation.__defaults__, implementation.__closure__)
    twin.__kwdefaults__ = implementation.__kwdefaults__
    twin.__dict__.update(made.__dict__)  # __wrapped__, _alias_of
    for attr in ("__module__", "__name__", "__qualname__", "__doc__", "__annotations__"):
        setattr(twin, attr, getattr(made, attr))
    setattr(cls, camel, twin)


_fixed_arity_twin(TransformGroup, "set_transform", "setTransform")
