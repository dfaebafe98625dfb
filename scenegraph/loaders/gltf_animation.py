"""glTF 2.0 animations as behaviors: one :class:`GltfAnimation` per entry of a file's ``animations``.

The glTF loader calls :func:`build_animations` with the file's JSON, its buffers and the TransformGroup
it made for each node; each animation becomes a Behavior that, every frame (``WakeupOnElapsedFrames(0)``),
reads its universe's clock (as an interpolator's Alpha does: the scheduler hands the clock over through
``_attach_clock``), samples every channel at that time and writes each animated node's transform.

Time
    Animation time in seconds is ``(clock ms - start time ms) / 1000``; the start time is 0 by default
    (the clock's start) and set with :meth:`GltfAnimation.set_start_time`.  Before the start time the
    animation shows its pose at 0.  The animation loops over its duration (the largest last keyframe
    time of its channels, with time 0 as its beginning, per the specification) unless
    :meth:`GltfAnimation.set_loop` ``(False)`` makes it play once and then hold its last pose.

Interpolation (glTF 2.0 "Animations" and Appendix "Interpolation")
    Before the first keyframe and after the last a sampler's value is clamped to that keyframe's.
    ``STEP``: the value of the keyframe at or before the time.  ``LINEAR``: ``(1-u)·v_k + u·v_k+1`` with
    ``u = (t - t_k) / (t_k+1 - t_k)``; rotations by spherical linear interpolation along the shortest
    path (``q_k+1`` negated when ``q_k · q_k+1 < 0``), normalized.  ``CUBICSPLINE``: each keyframe holds
    an in-tangent ``a_k``, a value ``v_k`` and an out-tangent ``b_k`` (in that order in the output
    accessor); with ``td = t_k+1 - t_k``,
    ``p(u) = (2u³-3u²+1)·v_k + td·(u³-2u²+u)·b_k + (-2u³+3u²)·v_k+1 + td·(u³-u²)·a_k+1``,
    rotations normalized after.

Transforms
    Each animated node's transform is ``T·R·S`` of the animated values, and of the node's rest
    ``translation`` / ``rotation`` / ``scale`` for the paths no channel animates.  The specification
    allows only TRS nodes to be animation targets; a node given by ``matrix`` that is animated anyway
    has its matrix decomposed into a rest TRS (a negative determinant goes into the x scale; shear is
    lost).  ``weights`` (morph target) channels and channels of other paths (extensions) are skipped
    with one :class:`~scenegraph.loaders._safety.LoaderWarning` per call.

Differences from Java3D
    Java3D has no keyframe animation of its own; this behavior is scenegraph's.
"""

from __future__ import annotations

import math
import warnings
from typing import NamedTuple

import numpy as np

from .._naming import python_only
from ..behaviors.behavior import Behavior
from ..behaviors.wakeup import WakeupOnElapsedFrames
from ..bounds.sphere import BoundingSphere
from ..math.transform3d import Transform3D
from ..nodes.transform_group import TransformGroup
from ._gltf_data import read_accessor
from ._safety import LoaderWarning
from .base import ParsingErrorException

__all__ = ["GltfAnimation", "GltfChannel", "NodePose", "build_animations"]

_PATHS = {"translation": 3, "rotation": 4, "scale": 3}
_INTERPOLATIONS = ("LINEAR", "STEP", "CUBICSPLINE")
_FLOAT = 5126
_ROTATION_TYPES = (_FLOAT, 5120, 5121, 5122, 5123)  # float, or normalized (u)byte / (u)short
_SCHEDULING_RADIUS = math.inf  # an infinite sphere: meets every activation sphere, so it always runs


class NodePose(NamedTuple):
    """A node's local TRS: translation ``(3,) float``, rotation ``(4,) float`` (unit, xyzw), scale (3,)."""

    translation: np.ndarray
    rotation: np.ndarray
    scale: np.ndarray

    def matrix(self) -> np.ndarray:
        """``T·R·S`` as a (4, 4) float64 array (column vectors)."""
        m = np.eye(4)
        m[:3, :3] = quaternion_matrix(self.rotation) * self.scale  # R · diag(S)
        m[:3, 3] = self.translation
        return m


class GltfChannel:
    """One animation channel: a node, a path and its sampler (keyframe times in seconds, values).

    ``times`` is ``(n,) float``; ``values`` is ``(n, k) float`` (``(3n, k)`` for CUBICSPLINE: in-tangent,
    value, out-tangent per keyframe), ``k`` = 3 for translation and scale, 4 for rotation (xyzw).
    """

    def __init__(self, node: int, path: str, interpolation: str, times, values, sampler: int = 0) -> None:
        self.node, self.path, self.interpolation, self.sampler = node, path, interpolation, sampler
        self.times = np.array(times, dtype=np.float64)
        self.values = np.array(values, dtype=np.float64)
        if path == "rotation" and interpolation != "CUBICSPLINE":
            self.values = self.values / np.linalg.norm(self.values, axis=1, keepdims=True)

    def __repr__(self) -> str:
        return (f"GltfChannel(node={self.node}, path={self.path!r}, {self.interpolation}, "
                f"{len(self.times)} keyframes, {self.times[0]:g}..{self.times[-1]:g} s)")

    @property
    def end_time(self) -> float:
        """The last keyframe's time (seconds)."""
        return float(self.times[-1])

    def sample(self, t: float) -> np.ndarray:
        """The channel's value at ``t`` seconds (clamped to the first / last keyframe outside them)."""
        times, cubic = self.times, self.interpolation == "CUBICSPLINE"
        values = self.values[1::3] if cubic else self.values
        if t <= times[0]:
            return self._finish(values[0])
        if t >= times[-1]:
            return self._finish(values[-1])
        k = int(np.searchsorted(times, t, side="right")) - 1
        if self.interpolation == "STEP":
            return values[k].copy()
        td = times[k + 1] - times[k]
        u = (t - times[k]) / td
        if cubic:
            u2, u3 = u * u, u * u * u
            p = ((2 * u3 - 3 * u2 + 1) * values[k] + td * (u3 - 2 * u2 + u) * self.values[3 * k + 2]
                 + (-2 * u3 + 3 * u2) * values[k + 1] + td * (u3 - u2) * self.values[3 * (k + 1)])
            return self._finish(p, fallback=values[k])
        if self.path == "rotation":
            return slerp(values[k], values[k + 1], u)
        return (1.0 - u) * values[k] + u * values[k + 1]

    def _finish(self, value: np.ndarray, fallback: np.ndarray | None = None) -> np.ndarray:
        if self.path != "rotation":
            return value.copy()
        norm = float(np.linalg.norm(value))
        if norm == 0.0 or not math.isfinite(norm):
            return self._finish(fallback) if fallback is not None else np.array([0.0, 0.0, 0.0, 1.0])
        return value / norm


class GltfAnimation(Behavior):
    """A glTF animation: a Behavior that poses its nodes' TransformGroups from the universe clock.

    Parameters
    ----------
    name : str
        The animation's name (the behavior's ``getName()``).
    channels : list of GltfChannel
        What it animates.
    rest : dict of int to NodePose
        The rest pose of each animated node (what a channel does not animate keeps it).
    targets : dict of int to TransformGroup
        The group written for each node (a node without one is sampled by :meth:`pose_at` only).

    Scheduling bounds are an infinite sphere, so the animation is active wherever the view is;
    it is woken every frame with ``WakeupOnElapsedFrames(0)`` and writes a target only when the
    animation time changed.
    """

    def __init__(self, name: str, channels, rest: dict, targets: dict | None = None) -> None:
        super().__init__()
        self.set_name(name)
        self._channels = tuple(channels)
        self._rest = dict(rest)
        self._targets = dict(targets or {})
        self._duration = max((c.end_time for c in self._channels), default=0.0)
        self._loop = True
        self._start_ms = 0.0
        self._clock = None
        self._last_t: float | None = None
        self._wakeup = WakeupOnElapsedFrames(0)
        self.set_scheduling_bounds(BoundingSphere((0.0, 0.0, 0.0), _SCHEDULING_RADIUS))
        for group in self._targets.values():
            if not group.get_capability(TransformGroup.ALLOW_TRANSFORM_WRITE):
                group.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)

    # -- what it holds ----------------------------------------------------------------------------
    def get_duration(self) -> float:
        """Seconds from time 0 to the last keyframe of any channel (0 when every channel has one key at 0)."""
        return self._duration

    def get_channels(self) -> tuple:
        """The channels (:class:`GltfChannel`), in the file's order (skipped ones left out)."""
        return self._channels

    def get_targets(self) -> dict:
        """glTF node index -> the TransformGroup written for it (a copy)."""
        return dict(self._targets)

    def set_loop(self, loop: bool) -> None:
        """Loop over the duration (True, the default) or play once and hold the last pose (False)."""
        self._loop = bool(loop)
        self._last_t = None

    def get_loop(self) -> bool:
        return self._loop

    def set_start_time(self, ms: float) -> None:
        """The clock time (ms) at which animation time 0 is (default 0, the clock's start)."""
        ms = float(ms)
        if not math.isfinite(ms):
            raise ValueError(f"{self.get_name()}: setStartTime: a finite time in ms, got {ms!r}")
        self._start_ms = ms
        self._last_t = None

    def get_start_time(self) -> float:
        return self._start_ms

    duration = property(lambda self: self.get_duration())
    channels = property(lambda self: self.get_channels())
    loop = property(lambda self: self.get_loop(), lambda self, v: self.set_loop(v))

    # -- sampling -------------------------------------------------------------------------------
    @python_only
    def animation_time(self, clock_ms: float) -> float:
        """The animation time (seconds) shown at clock time ``clock_ms``: offset, looped or clamped."""
        t = max(0.0, (float(clock_ms) - self._start_ms) / 1000.0)
        if self._duration <= 0.0:
            return 0.0
        if self._loop:
            return math.fmod(t, self._duration)
        return min(t, self._duration)

    @python_only
    def pose_at(self, t_seconds: float) -> dict:
        """The local TRS (:class:`NodePose`) of every animated node at animation time ``t_seconds``.

        ``t_seconds`` is taken as is (not looped); outside the keyframes each channel is clamped.
        """
        t = float(t_seconds)
        parts = {node: list(rest) for node, rest in self._rest.items()}
        for channel in self._channels:
            slot = ("translation", "rotation", "scale").index(channel.path)
            parts[channel.node][slot] = channel.sample(t)
        return {node: NodePose(*p) for node, p in parts.items()}

    @python_only
    def apply(self, t_seconds: float) -> None:
        """Write the pose at ``t_seconds`` into the target TransformGroups."""
        for node, pose in self.pose_at(t_seconds).items():
            group = self._targets.get(node)
            if group is not None:
                group.set_transform(Transform3D(pose.matrix()))

    # -- the behavior ------------------------------------------------------------------------------
    def _attach_clock(self, clock) -> None:
        """Called by the behavior scheduler when this node goes live (and when the clock is replaced)."""
        self._clock = clock
        self._last_t = None

    def initialize(self) -> None:
        self.wakeup_on(self._wakeup)

    def process_stimulus(self, criteria) -> None:
        if self._clock is not None:
            t = self.animation_time(self._clock.current_time_millis())
            if t != self._last_t:
                self.apply(t)
                self._last_t = t
        self.wakeup_on(self._wakeup)


# -- quaternions -------------------------------------------------------------------------------------
def slerp(q0: np.ndarray, q1: np.ndarray, u: float) -> np.ndarray:
    """Spherical linear interpolation of unit quaternions (xyzw) along the shortest path, normalized."""
    dot = float(np.dot(q0, q1))
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9999995:  # nearly equal: sin(a) ~ 0, linear interpolation is exact to float precision
        q = (1.0 - u) * q0 + u * q1
    else:
        a = math.acos(dot)
        q = (math.sin((1.0 - u) * a) * q0 + math.sin(u * a) * q1) / math.sin(a)
    return q / np.linalg.norm(q)


def quaternion_matrix(q) -> np.ndarray:
    """The (3, 3) rotation of a unit quaternion ``(x, y, z, w)``."""
    x, y, z, w = (float(c) for c in q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def _matrix_quaternion(r: np.ndarray) -> np.ndarray:
    """A unit quaternion (xyzw) of a (3, 3) rotation matrix (Shepperd's method)."""
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax([r[0, 0], r[1, 1], r[2, 2]]))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(max(1.0 + r[i, i] - r[j, j] - r[k, k], 0.0))
        q = [0.0, 0.0, 0.0, (r[k, j] - r[j, k]) / s]
        q[i], q[j], q[k] = 0.25 * s, (r[j, i] + r[i, j]) / s, (r[k, i] + r[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


def decompose(matrix) -> NodePose:
    """The TRS of a glTF node ``matrix`` (16 numbers, column-major): negative determinant in the x scale."""
    m = np.array(matrix, dtype=np.float64).reshape(4, 4).T  # glTF stores column-major
    upper = m[:3, :3]
    scale = np.linalg.norm(upper, axis=0)
    if np.linalg.det(upper) < 0:
        scale[0] = -scale[0]
    with np.errstate(divide="ignore", invalid="ignore"):
        rot = upper / np.where(scale == 0.0, 1.0, scale)
    rotation = _matrix_quaternion(rot) if np.all(scale != 0.0) else np.array([0.0, 0.0, 0.0, 1.0])
    return NodePose(m[:3, 3].copy(), rotation, scale)


# -- building ---------------------------------------------------------------------------------------
def build_animations(gltf: dict, buffers: list, node_groups: dict, model_path: str) -> list:
    """One :class:`GltfAnimation` per animation of ``gltf``, targeting the groups of ``node_groups``.

    ``node_groups`` maps glTF node indices to the TransformGroups the loader made; the ones animated get
    ALLOW_TRANSFORM_WRITE (call this before they go live).  A malformed animation raises
    ParsingErrorException naming ``model_path``, the animation and the channel or sampler.
    """
    animations = gltf.get("animations", [])
    if not isinstance(animations, list):
        raise ParsingErrorException(f"{model_path}: 'animations' is not a list")
    nodes = gltf.get("nodes", [])
    skipped: list[str] = []
    result = []
    for index, anim in enumerate(animations):
        label = _label(anim, index)
        where = f"{model_path}: animation {label}"
        if not isinstance(anim, dict):
            raise ParsingErrorException(f"{where}: not a JSON object")
        channels = _channels(gltf, buffers, anim, nodes, where, skipped, label)
        animated = sorted({c.node for c in channels})
        rest = {n: _rest_pose(nodes[n], f"{where}: node {n}") for n in animated}
        targets = {n: node_groups[n] for n in animated if n in node_groups}
        missing = [n for n in animated if n not in node_groups]
        if missing:
            warnings.warn(f"{where}: nodes {missing} have no TransformGroup: sampled, not shown",
                          LoaderWarning, stacklevel=2)
        name = anim.get("name") if isinstance(anim.get("name"), str) else f"animation {index}"
        result.append(GltfAnimation(name, channels, rest, targets))
    if skipped:
        warnings.warn(f"{model_path}: animation channels skipped (only translation, rotation and scale are "
                      f"animated): {', '.join(skipped)}", LoaderWarning, stacklevel=2)
    return result


def _label(anim, index: int) -> str:
    name = anim.get("name") if isinstance(anim, dict) else None
    return f"{index} ({name!r})" if isinstance(name, str) else str(index)


def _channels(gltf, buffers, anim, nodes, where: str, skipped: list, label: str) -> list:
    samplers, channels = anim.get("samplers"), anim.get("channels")
    if not isinstance(samplers, list) or not isinstance(channels, list):
        raise ParsingErrorException(f"{where}: 'samplers' and 'channels' must be lists")
    read: dict[int, tuple] = {}
    result = []
    for ci, channel in enumerate(channels):
        at = f"{where}: channel {ci}"
        target = channel.get("target") if isinstance(channel, dict) else None
        if not isinstance(target, dict):
            raise ParsingErrorException(f"{at}: no 'target' object")
        path, node = target.get("path"), target.get("node")
        if path not in _PATHS:
            skipped.append(f"animation {label} channel {ci} (path {path!r})")
            continue
        if node is None:  # the target is given by an extension
            skipped.append(f"animation {label} channel {ci} (no target node)")
            continue
        count = len(nodes) if isinstance(nodes, list) else 0
        if not _is_index(node, count):
            raise ParsingErrorException(f"{at}: target node {node!r} does not exist ({count} nodes)")
        si = channel.get("sampler")
        if not _is_index(si, len(samplers)):
            raise ParsingErrorException(f"{at}: sampler {si!r} does not exist ({len(samplers)} samplers)")
        if si not in read:
            read[si] = _sampler_input(gltf, buffers, samplers[si], f"{where}: sampler {si}")
        interpolation, times = read[si]
        values = _sampler_output(gltf, buffers, samplers[si], path, interpolation, len(times),
                                 f"{where}: sampler {si} (channel {ci}, {path} of node {node})")
        result.append(GltfChannel(node, path, interpolation, times, values, si))
    return result


def _is_index(value, size: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and 0 <= value < size


def _sampler_input(gltf, buffers, sampler, at: str) -> tuple:
    if not isinstance(sampler, dict):
        raise ParsingErrorException(f"{at}: not a JSON object")
    interpolation = sampler.get("interpolation", "LINEAR")
    if interpolation not in _INTERPOLATIONS:
        raise ParsingErrorException(f"{at}: unknown interpolation {interpolation!r} "
                                    "(LINEAR, STEP or CUBICSPLINE)")
    accessor = _accessor(gltf, sampler.get("input"), f"{at}: input")
    if accessor.get("type") != "SCALAR" or accessor.get("componentType") != _FLOAT:
        kind, component = accessor.get("type"), accessor.get("componentType")
        raise ParsingErrorException(f"{at}: input accessor must be SCALAR float (5126), is {kind} "
                                    f"of componentType {component}")
    times = _read(gltf, buffers, sampler["input"], f"{at}: input").reshape(-1)
    if times.size == 0:
        raise ParsingErrorException(f"{at}: input accessor has no keyframes")
    if not np.all(np.isfinite(times)):
        raise ParsingErrorException(f"{at}: input times are not all finite")
    if times[0] < 0:
        raise ParsingErrorException(f"{at}: input times start at {times[0]:g} s (must be >= 0)")
    steps = np.flatnonzero(np.diff(times) <= 0)
    if steps.size:
        k = int(steps[0])
        raise ParsingErrorException(f"{at}: input times are not strictly increasing "
                                    f"(keyframe {k + 1}: {times[k + 1]:g} s after {times[k]:g} s)")
    if interpolation == "CUBICSPLINE" and times.size < 2:
        raise ParsingErrorException(f"{at}: CUBICSPLINE needs at least two keyframes, has {times.size}")
    return interpolation, times


def _sampler_output(gltf, buffers, sampler, path: str, interpolation: str, keys: int, at: str) -> np.ndarray:
    width = _PATHS[path]
    accessor = _accessor(gltf, sampler.get("output"), f"{at}: output")
    kinds = _ROTATION_TYPES if path == "rotation" else (_FLOAT,)
    if accessor.get("type") != f"VEC{width}" or accessor.get("componentType") not in kinds:
        raise ParsingErrorException(f"{at}: output accessor for {path} must be VEC{width} of componentType "
                                    f"{' or '.join(map(str, kinds))}, is {accessor.get('type')} of "
                                    f"componentType {accessor.get('componentType')}")
    if accessor.get("componentType") != _FLOAT and not accessor.get("normalized", False):
        raise ParsingErrorException(f"{at}: integer rotation output must be normalized")
    values = _read(gltf, buffers, sampler["output"], f"{at}: output")
    expected = keys * 3 if interpolation == "CUBICSPLINE" else keys
    values = values.reshape(-1, width) if values.size % width == 0 else values
    if values.ndim != 2 or values.shape[0] != expected:
        found = values.shape[0] if values.ndim == 2 else values.size
        raise ParsingErrorException(f"{at}: output has {found} elements, "
                                    f"{interpolation} with {keys} keyframes needs {expected}")
    if not np.all(np.isfinite(values)):
        raise ParsingErrorException(f"{at}: output values are not all finite")
    if path == "rotation" and interpolation != "CUBICSPLINE" and np.any(np.linalg.norm(values, axis=1) == 0):
        raise ParsingErrorException(f"{at}: a rotation keyframe is the zero quaternion")
    return values


def _accessor(gltf, index, at: str) -> dict:
    accessors = gltf.get("accessors", [])
    if not isinstance(accessors, list) or not _is_index(index, len(accessors)) \
            or not isinstance(accessors[index], dict):
        count = len(accessors) if isinstance(accessors, list) else 0
        raise ParsingErrorException(f"{at}: accessor {index!r} does not exist ({count} accessors)")
    return accessors[index]


def _read(gltf, buffers, index: int, at: str) -> np.ndarray:
    try:
        data = read_accessor(gltf, buffers, index)
    except (ParsingErrorException, ValueError, IndexError, KeyError, TypeError, OverflowError) as exc:
        raise ParsingErrorException(f"{at}: accessor {index} cannot be read: {exc}") from exc
    return np.asarray(data, dtype=np.float64)


def _rest_pose(node, at: str) -> NodePose:
    if not isinstance(node, dict):
        raise ParsingErrorException(f"{at}: not a JSON object")
    if "matrix" in node:
        return decompose(_numbers(node["matrix"], 16, f"{at}: matrix"))
    t = _numbers(node.get("translation", (0.0, 0.0, 0.0)), 3, f"{at}: translation")
    r = _numbers(node.get("rotation", (0.0, 0.0, 0.0, 1.0)), 4, f"{at}: rotation")
    s = _numbers(node.get("scale", (1.0, 1.0, 1.0)), 3, f"{at}: scale")
    norm = float(np.linalg.norm(r))
    if norm == 0.0:
        raise ParsingErrorException(f"{at}: rotation is the zero quaternion")
    return NodePose(t, r / norm, s)


def _numbers(value, size: int, at: str) -> np.ndarray:
    if not isinstance(value, (list, tuple)) or len(value) != size or \
            not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise ParsingErrorException(f"{at}: expected {size} numbers, got {value!r}")
    array = np.array(value, dtype=np.float64)
    if not np.all(np.isfinite(array)):
        raise ParsingErrorException(f"{at}: not all finite: {value!r}")
    return array
