"""The Rotation- and PositionInterpolators of a frame run together, with numpy: the scheduler's fast path.

A universe animated by a thousand RotationInterpolators spends its frame in
Python call overhead if each runs ``processStimulus`` on its own (an Alpha
value, a Transform3D product, a ``setTransform`` with its checks and
notifications, then ``wakeupOn``).  :class:`InterpolatorBatch` keeps the
scheduler's *steady* interpolators -- the ones armed with their default
``WakeupOnElapsedFrames(0)`` that would do exactly what
``Interpolator.processStimulus`` does -- in arrays, and runs them as one:

* Alpha values from :class:`~scenegraph.behaviors._alpha_batch.AlphaBatch`
  (bit-identical to ``Alpha.value()``);
* the angle (position) ``(1 - a)·min + a·max`` in double, ``Math.sin``/``Math.cos``
  per lane, and ``axis · rotY · axis⁻¹`` (``axis · translate(x, 0, 0) · axis⁻¹``)
  with the float operations of ``Transform3D.mul`` in the same order (the
  terms that do not depend on the angle computed once), so every target
  matrix is the one the one-by-one path writes, bit for bit;
* the target matrices are rows of a :class:`~scenegraph.nodes._poses.PoseStore`,
  written with one scatter; each target still gets the classification,
  transform-change count and bounds invalidation ``setTransform`` gives it, and
  renderers are told once (``PoseStore.publish``);
* activation: a BoundingSphere scheduling region is moved by the
  behavior's local-to-vworld transform (its ancestors' rows multiplied
  bottom-up, as ``Node.getLocalToVworld`` does) and tested against the
  activation spheres with ``BoundingSphere.intersect``'s arithmetic; other
  regions take the scheduler's own test.

What stays one by one: interpolators of other classes (ScaleInterpolator's
classification depends on the scale's value) or subclasses,
finished or paused Alphas (they re-arm passively and leave the batch),
targets without ALLOW_TRANSFORM_WRITE (the error is the scheduler's to
report), targets shared by two interpolators, axes the Transform3D fast
product does not cover, and non-finite angles.  Any change to a member, its
Alpha (``alpha_epoch``) or the graph makes the scheduler rebuild the batch
at the next frame.  One difference from the one-by-one path: members read the
clock once, at the frame's time; Alpha.value() read by each interpolator
reads it at its call (the same time on a ManualClock).
"""

from __future__ import annotations

import math

import numpy as np

from ..bounds._bounds import BoundingSphere
from ..math.transform3d import _AFFINE_BIT, _CONGRUENT_BIT, AFFINE, CONGRUENT, Transform3D
from ..nodes._poses import PoseStore
from ..nodes.switch import Switch
from ..nodes.transform_group import TransformGroup
from ._alpha_batch import AlphaBatch
from ._sandwich import _RIGID_DIRTY, _RIGID_TYPE
from .interpolators import PositionInterpolator, RotationInterpolator

__all__ = ["InterpolatorBatch", "batchable"]

#: What ``Interpolator.processStimulus`` (not overridden) does for these classes is done here.
BATCHED_TYPES = (RotationInterpolator, PositionInterpolator)
_OWN_METHODS = ("process_stimulus", "processStimulus", "initialize", "_update", "compute_transform")
_WRITE = TransformGroup.ALLOW_TRANSFORM_WRITE




def batchable(behavior, scheduler) -> bool:
    """Whether ``behavior`` runs exactly as a batch member would (the module doc's list)."""
    if type(behavior) not in BATCHED_TYPES or any(name in behavior.__dict__ for name in _OWN_METHODS):
        return False
    if behavior._condition is not behavior.default_wakeup_criterion or not behavior._enable:
        return False
    if not behavior._live_count or behavior._scheduler is not scheduler:
        return False
    alpha, target = behavior._alpha, behavior._target
    if alpha is None or alpha._paused or alpha._clock is not scheduler._clock:
        return False
    if not isinstance(target, TransformGroup):
        return False
    if (target._live_count or target._compiled) and not target._caps >> _WRITE & 1:
        return False
    axis, inverse = behavior._axis, behavior._axis_inverse
    local_type, local_dirty = _local_state(behavior)
    dirty = axis._dirty | local_dirty | inverse._dirty
    if dirty & (_CONGRUENT_BIT | _AFFINE_BIT) or not axis._type & local_type & inverse._type & CONGRUENT:
        return False  # sandwich_values' condition: otherwise computeTransform takes Transform3D.mul
    if not axis._type & inverse._type & local_type & AFFINE:
        return False  # a projective axis: Transform3D.mul's general product, one by one
    return not behavior._current_transform._auto_normalize


_TRANSLATION_STATE: list = []


def _local_state(behavior) -> tuple[int, int]:
    """The classification of ``M(α)`` for a finite value: rotY's, or a translation's (set_translation)."""
    if type(behavior) is RotationInterpolator:
        return _RIGID_TYPE, _RIGID_DIRTY
    if not _TRANSLATION_STATE:
        local = Transform3D()
        local.set_translation((0.5, 0.0, 0.0))
        _TRANSLATION_STATE.append((local._type, local._dirty))
    return _TRANSLATION_STATE[0]


def _stored_state(behavior, memo: dict) -> tuple[int, int]:
    """(type, dirty) a target's Transform3D has after the one-by-one ``setTransform`` of this member.

    It depends only on the classifications of the axis and its inverse (``memo`` is keyed by them).
    """
    axis, inverse = behavior._axis, behavior._axis_inverse
    key = (type(behavior), axis._type, axis._dirty, inverse._type, inverse._dirty)
    if key not in memo:
        memo[key] = _simulate(behavior)
    return memo[key]


def _simulate(behavior) -> tuple[int, int]:
    out = Transform3D()
    behavior.compute_transform(0.25, out)
    stored = Transform3D(out)  # setTransform copies, then checks is_affine on the copy
    stored.is_affine()
    return stored._type, stored._dirty | 0  # an int copy


def _chain(node) -> tuple[list, bool]:
    """(TransformGroups above ``node``, bottom-up; whether a Switch is above it)."""
    groups, switched = [], False
    parent = node._parent_node()
    while parent is not None:
        if isinstance(parent, TransformGroup):
            groups.append(parent)
        elif isinstance(parent, Switch):
            switched = True
        parent = parent._parent_node()
    return groups, switched


_TRIG: list = []  # [True] when numpy's float64 sin/cos are the C library's, which math.sin/math.cos call


def _numpy_trig_is_libm() -> bool:
    """Whether ``np.sin``/``np.cos`` give ``math.sin``/``math.cos`` bit for bit (checked once per process).

    numpy calls the C library's sin and cos unless it was built with its own SIMD versions for the
    machine (AVX-512 builds), which differ from the library's in the last bit for a good share of
    arguments: 65,536 arguments over the ranges angles take (small, ±2π·k, huge, tiny, signed zeros)
    tell the two apart; any difference and the batch calls math.sin per lane.
    """
    if not _TRIG:
        rng = np.random.default_rng(20261217)
        sample = np.concatenate([
            rng.uniform(-20.0, 20.0, 40000), rng.uniform(-1e7, 1e7, 12000), rng.normal(0.0, 1e-4, 8000),
            np.arange(-2000, 2000) * (math.pi / 4.0), rng.uniform(-1e300, 1e300, 1532), [0.0, -0.0, 1e-310, -1e-310],
        ])
        values = sample.tolist()
        exact = (np.array_equal(np.sin(sample).view(np.uint64), np.array(list(map(math.sin, values))).view(np.uint64))
                 and np.array_equal(np.cos(sample).view(np.uint64),
                                    np.array(list(map(math.cos, values))).view(np.uint64)))
        _TRIG.append(exact)
    return _TRIG[0]


def _sin_cos(angle: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``math.sin``/``math.cos`` of every (finite) angle: numpy's when they are the same functions."""
    if _numpy_trig_is_libm():
        return np.sin(angle), np.cos(angle)
    values = angle.tolist()
    return (np.fromiter(map(math.sin, values), np.float64, len(values)),
            np.fromiter(map(math.cos, values), np.float64, len(values)))


def _constants(axis: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """What ``axis · rotY(θ) · axis⁻¹`` computes without θ, per lane: (27, n) float64.

    ``Transform3D.mul`` of two affine matrices evaluates ``a0·b0 + a1·b4 + a2·b8 (+ a3)``
    left to right; with ``b = rotY`` half of those terms do not depend on the angle
    (``a1·0.0``, the whole middle and last columns), and in the second product the
    terms of those columns neither.  They are computed here once, with the same
    operations, so that :meth:`InterpolatorBatch._write` does only the rest.
    Rows: 0-2 ``a1·0.0`` of each axis row; 3-5 the first product's column 1;
    6-8 its column 3; 9-17 ``p1·inv[4+c]`` (c = 0..2) for each row; 18-20 ``p1·inv[7]``.
    """
    A = axis.reshape(-1, 16).T
    V = inverse.reshape(-1, 16).T
    out = np.empty((21, A.shape[1]))
    with np.errstate(all="ignore"):
        for r in range(3):
            a0, a1, a2, a3 = A[4 * r], A[4 * r + 1], A[4 * r + 2], A[4 * r + 3]
            out[r] = a1 * 0.0
            p1 = a0 * 0.0 + a1 * 1.0 + a2 * 0.0
            out[3 + r] = p1
            out[6 + r] = a0 * 0.0 + a1 * 0.0 + a2 * 0.0 + a3
            for c in range(3):
                out[9 + 3 * r + c] = p1 * V[4 + c]
            out[18 + r] = p1 * V[7]
    return out


def _translation_constants(axis: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """What ``axis · translate(x, 0, 0) · axis⁻¹`` computes without x, per lane: (25, n) float64.

    Rows 0-15: the product's elements but the last column (left 0 there); 16-18 ``a1·0.0`` and
    19-21 ``a2·0.0`` of each axis row (the first product's last column is ``a0·x + a1·0 + a2·0 + a3``);
    22-24 ``p0·inv[3] + p1·inv[7] + p2·inv[11]`` of each row (the second's, before ``+ p3``).
    """
    A = axis.reshape(-1, 16).T
    V = inverse.reshape(-1, 16).T
    out = np.zeros((25, A.shape[1]))
    with np.errstate(all="ignore"):
        for r in range(3):
            a0, a1, a2 = A[4 * r], A[4 * r + 1], A[4 * r + 2]
            p = [a0 * 1.0 + a1 * 0.0 + a2 * 0.0, a0 * 0.0 + a1 * 1.0 + a2 * 0.0, a0 * 0.0 + a1 * 0.0 + a2 * 1.0]
            for c in range(3):
                out[4 * r + c] = p[0] * V[c] + p[1] * V[4 + c] + p[2] * V[8 + c]
            out[16 + r] = a1 * 0.0
            out[19 + r] = a2 * 0.0
            out[22 + r] = p[0] * V[3] + p[1] * V[7] + p[2] * V[11]
        out[15] = 1.0  # the last row (0, 0, 0, 1)
    return out


class InterpolatorBatch:
    """The batched members of one scheduler, in scheduling order (interval, then the order they went live)."""

    def __init__(self, scheduler, members: list) -> None:
        members = sorted(members, key=lambda b: (b._interval, b._live_seq))
        targets, kept = set(), []
        for b in members:  # a target written by two members: both stay one by one (order matters)
            tid = id(b._target)
            if tid in targets:
                kept = [k for k in kept if k._target is not b._target]
                continue
            targets.add(tid)
            kept.append(b)
        chains = [_chain(b) for b in kept]
        groups = [b._target for b in kept] + [g for chain, _ in chains for g in chain]
        self.store = PoseStore(groups)
        held = self.store.row_of
        members = [b for b in kept if id(b._target) in held]
        chains = [c for b, c in zip(kept, chains) if id(b._target) in held]
        self.members = members
        n = len(members)
        self.keys = np.array([(b._interval << 40) | b._live_seq for b in members], dtype=np.int64)
        self.rows = np.array([held[id(b._target)] for b in members], dtype=np.intp)
        self.targets = [b._target for b in members]
        self.alphas = AlphaBatch([b._alpha for b in members])
        rotations = [type(b) is RotationInterpolator for b in members]
        self.rotating = np.flatnonzero(rotations)  # the other lanes are PositionInterpolators
        self.moving = np.flatnonzero(np.logical_not(rotations))
        self.low = np.array([b._minimum_angle if r else b._start_position for b, r in zip(members, rotations)],
                            dtype=np.float64)
        self.high = np.array([b._maximum_angle if r else b._end_position for b, r in zip(members, rotations)],
                             dtype=np.float64)
        self.prev = np.array([b._prev_alpha_value for b in members], dtype=np.float32)
        axis = np.array([b._axis._m for b in members]).reshape(n, 4, 4)
        inverse = np.array([b._axis_inverse._m for b in members]).reshape(n, 4, 4)
        self.axis = np.ascontiguousarray(axis.reshape(n, 16).T)  # (16, n): one row per element
        self.inverse = np.ascontiguousarray(inverse.reshape(n, 16).T)
        self.constants = _constants(axis, inverse)
        eye = np.eye(4).view(np.uint64)
        self.plain_rotations = bool(
            rotations and all(rotations) and (axis.view(np.uint64) == eye).all() and (inverse.view(np.uint64) == eye).all()
        )  # all RotationInterpolators about the identity axis: _rotations folds the products
        self.translation_constants = _translation_constants(axis, inverse)
        memo: dict = {}
        stored = [_stored_state(b, memo) for b in members]
        self.kinds = np.array([kind for kind, _ in stored], dtype=np.int64)
        self.dirties = np.array([dirty for _, dirty in stored], dtype=np.int64)
        self.per_target = [(t, t._parent_node()) for t in self.targets]
        self._activation_lanes(chains)

    # -- activation --------------------------------------------------------------------------------
    def _activation_lanes(self, chains) -> None:
        """Split members into vector lanes (a finite BoundingSphere, rows for every group above) and the rest."""
        held, fast, slow, spheres, ladders = self.store.row_of, [], [], [], []
        for i, (b, (chain, switched)) in enumerate(zip(self.members, chains)):
            bounds = b._scheduling_bounds
            ok = (b._scheduling_leaf is None and type(bounds) is BoundingSphere and not bounds._empty
                  and not bounds._infinite and not switched and all(id(g) in held for g in chain))
            if ok:
                fast.append(i)
                spheres.append((bounds._cx, bounds._cy, bounds._cz, bounds._r))
                ladders.append([held[id(g)] for g in chain])
            else:
                slow.append(i)
        self.fast = np.array(fast, dtype=np.intp)
        self.slow = slow
        self.local_spheres = np.ascontiguousarray(np.array(spheres, dtype=np.float64).reshape(len(fast), 4).T)
        self._identity = np.broadcast_to(np.eye(4), (len(fast), 4, 4)).copy()
        depth = max((len(lad) for lad in ladders), default=0)
        # step d multiplies, for the lanes whose chain has a d-th group from the bottom, that group's row
        self.steps = []
        for d in range(depth):
            lanes = [j for j, lad in enumerate(ladders) if len(lad) > d]
            rows = np.array([lad[d] for lad in ladders if len(lad) > d], dtype=np.intp)
            self.steps.append((None if len(lanes) == len(ladders) else np.array(lanes, dtype=np.intp), rows))

    def active(self, scheduler, spheres) -> np.ndarray:
        """Which members are active now (the scheduler's ``is_active``, vectorized where it can be)."""
        result = np.zeros(len(self.members), dtype=bool)
        usable = [sphere for sphere in spheres if not sphere._empty]
        fast = self.fast
        if any(sphere._infinite for sphere in usable):
            result[fast] = True
        elif usable and len(fast):
            matrices = self.store.matrices
            steps = self.steps
            if steps and steps[0][0] is None and np.isfinite(matrices).all():
                # Node._local_to_vworld_matrix starts with tg @ identity: for finite matrices that is tg
                # up to the sign of zeros, which no step of the test below can tell apart
                m, steps = matrices[steps[0][1]], steps[1:]
            else:
                m = self._identity.copy()
            for lanes, rows in steps:  # Node._local_to_vworld_matrix: matrix = tg @ matrix, upwards
                if lanes is None:
                    m = matrices[rows] @ m
                else:
                    m[lanes] = matrices[rows] @ m[lanes]
            m = np.ascontiguousarray(m.reshape(-1, 16).T)  # 16 rows of lanes
            x, y, z, r = self.local_spheres
            with np.errstate(all="ignore"):  # BoundingSphere.transform, then intersect(BoundingSphere)
                cx = m[0] * x + m[1] * y + m[2] * z + m[3]
                cy = m[4] * x + m[5] * y + m[6] * z + m[7]
                cz = m[8] * x + m[9] * y + m[10] * z + m[11]
                a = m[0] * m[0] + m[4] * m[4] + m[8] * m[8]
                b = m[1] * m[1] + m[5] * m[5] + m[9] * m[9]
                c = m[2] * m[2] + m[6] * m[6] + m[10] * m[10]
                np.copyto(a, b, where=b > a)
                np.copyto(a, c, where=c > a)
                radius = r * np.sqrt(a)
                hit = None
                for sphere in usable:
                    rs = radius + sphere._r
                    dx, dy, dz = cx - sphere._cx, cy - sphere._cy, cz - sphere._cz
                    meets = dx * dx + dy * dy + dz * dz <= rs * rs  # a NaN radius (empty sphere): False
                    hit = meets if hit is None else hit | meets
            result[fast] = hit
        for i in self.slow:
            result[i] = scheduler.is_active(self.members[i])
        return result

    # -- running -----------------------------------------------------------------------------------
    def run(self, lanes: np.ndarray, values: np.ndarray, finished: np.ndarray, ran: list) -> list | None:
        """Run the members at ``lanes`` (active and due) as ``Interpolator.processStimulus`` would.

        ``values``/``finished`` are this frame's Alpha values and finished flags for every member.
        Returns the members run whose Alpha is finished (they re-arm passively and leave the batch);
        ``ran`` gets every member run, in order.  Returns None, having done nothing, when an angle is
        not finite (Transform3D.rotY's general path): the caller runs these lanes one by one.
        """
        if not len(lanes):
            return []
        members = self.members
        changed = lanes[values[lanes] != self.prev[lanes]]  # NaN != NaN: a NaN value always writes, as in Java
        if len(changed):
            a = values[changed].astype(np.float64)
            with np.errstate(all="ignore"):  # inf · 0 is NaN, as in Java: such lanes go one by one
                blend = (1.0 - a) * self.low[changed] + a * self.high[changed]  # Java's float operands, in double
            if not np.isfinite(blend).all():
                return None
            self._write(changed, blend)
            self.prev[changed] = values[changed]
        ran.extend(members if len(lanes) == len(members) else [members[i] for i in lanes.tolist()])
        done = lanes[finished[lanes]]
        return [members[i] for i in done.tolist()]

    def _write(self, lanes: np.ndarray, blend: np.ndarray) -> None:
        """Target rows for ``lanes`` := axis · M(blend) · axis⁻¹; each target as setTransform leaves it."""
        n = len(lanes)
        if not n:
            return
        whole = n == len(self.members)
        out = np.empty((n, 4, 4))
        if not len(self.moving):
            self._rotations(out, lanes, blend, whole)
        elif not len(self.rotating):
            self._translations(out, lanes, blend, whole)
        else:
            turning = np.isin(lanes, self.rotating, assume_unique=True)
            for mask, fill in ((turning, self._rotations), (~turning, self._translations)):
                if mask.any():
                    part = np.empty((int(mask.sum()), 4, 4))
                    fill(part, lanes[mask], blend[mask], False)
                    out[mask] = part
        pairs = (lambda: self.per_target) if whole else (lambda: [self.per_target[i] for i in lanes.tolist()])
        # the classification setTransform leaves
        self.store.write(self.rows[lanes], out, self.kinds[lanes], self.dirties[lanes], pairs, whole)

    def _rotations(self, out: np.ndarray, lanes: np.ndarray, angle: np.ndarray, whole: bool) -> None:
        """``out`` := axis · rotY(angle) · axis⁻¹ for rotating ``lanes`` (``_constants`` holds the rest)."""
        sin, cos = _sin_cos(angle)  # Math.sin / Math.cos, as Transform3D.rotY (math.sin, bit for bit)
        if self.plain_rotations:  # (every member turns about the identity, so any lanes do)
            # Every axis is exactly the identity: the two products fold to rotY's matrix with each zero
            # +0.0 (x·1 = x, x·0 = ±0, y + (+0) = y but for y = -0; cos of a double is never 0)
            out[:] = 0.0
            out[:, 0, 0] = cos
            out[:, 0, 2] = sin + 0.0
            out[:, 1, 1] = 1.0
            out[:, 2, 0] = -sin + 0.0
            out[:, 2, 2] = cos
            out[:, 3, 3] = 1.0
            return
        A = self.axis if whole else self.axis[:, lanes]
        V = self.inverse if whole else self.inverse[:, lanes]
        K = self.constants if whole else self.constants[:, lanes]
        neg = -sin
        with np.errstate(all="ignore"):
            for r in range(3):  # first = axis · rotY (affine · affine), then first · inverse
                a0, a2 = A[4 * r], A[4 * r + 2]
                p0 = a0 * cos + K[r] + a2 * neg  # column 1 of first (K[3 + r]) is in the K[9..20] terms
                p2 = a0 * sin + K[r] + a2 * cos
                for c in range(3):
                    out[:, r, c] = p0 * V[c] + K[9 + 3 * r + c] + p2 * V[8 + c]
                out[:, r, 3] = p0 * V[3] + K[18 + r] + p2 * V[11] + K[6 + r]
        out[:, 3] = (0.0, 0.0, 0.0, 1.0)

    def _translations(self, out: np.ndarray, lanes: np.ndarray, x: np.ndarray, whole: bool) -> None:
        """``out`` := axis · translate(x, 0, 0) · axis⁻¹: only the last column depends on x."""
        A = self.axis if whole else self.axis[:, lanes]
        K = self.translation_constants if whole else self.translation_constants[:, lanes]
        out[:] = K[:16].T.reshape(-1, 4, 4)  # everything but the last column is constant
        with np.errstate(all="ignore"):
            for r in range(3):
                p3 = A[4 * r] * x + K[16 + r] + K[19 + r] + A[4 * r + 3]  # a0·x + a1·0 + a2·0 + a3
                out[:, r, 3] = K[22 + r] + p3

    def release(self, scheduler) -> None:
        """Hand every member back to the one-by-one path, armed for the next frame."""
        for i, b in enumerate(self.members):
            b._prev_alpha_value = float(self.prev[i])
            if b._condition is b.default_wakeup_criterion:
                b.default_wakeup_criterion._arm(b, scheduler)
        self.store.release()
