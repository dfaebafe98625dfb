"""glTF animations as behaviors (``scenegraph/loaders/gltf_animation.py``).

The expected values are computed here from the glTF 2.0 specification's formulas (section "Animations"
and Appendix "Interpolation"), written out independently of the module: ``lerp``, ``slerp`` with the
shortest-path sign ``s = dot / |dot|``, STEP, and the cubic Hermite spline with the tangents scaled by
the keyframe delta ``td``.  The hand-made files are glTF JSON dicts with a buffer built in the test; the
real files (tests/data/models/gltf_animation, see SOURCES.md there) are played through a live
SimpleUniverse on its ManualClock, with TransformGroups made by hand from the files' nodes.
"""

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from scenegraph import BranchGroup, Transform3D, TransformGroup
from scenegraph.loaders._gltf_data import read_accessor, read_gltf
from scenegraph.loaders._safety import LoaderWarning
from scenegraph.loaders.base import ParsingErrorException
from scenegraph.loaders.gltf_animation import GltfAnimation, build_animations
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

DATA = Path(__file__).resolve().parents[1] / "data" / "models" / "gltf_animation"
MODEL = "hand/made.gltf"
F = np.float32


# -- the specification's formulas, written out ----------------------------------------------------
def lerp(a, b, u):
    return (1 - u) * np.asarray(a, float) + u * np.asarray(b, float)


def slerp(a, b, u):
    """glTF Appendix: a = acos|dot|, s = dot/|dot|, (sin(a(1-u)) q0 + s sin(a u) q1) / sin(a)."""
    a_, b_ = np.asarray(a, float), np.asarray(b, float)
    dot = float(a_ @ b_)
    s = math.copysign(1.0, dot)
    angle = math.acos(min(abs(dot), 1.0))
    q = (math.sin(angle * (1 - u)) * a_ + s * math.sin(angle * u) * b_) / math.sin(angle)
    return q / np.linalg.norm(q)


def hermite(v0, b0, v1, a1, td, u):
    """glTF Appendix: (2u³-3u²+1) v_k + td (u³-2u²+u) b_k + (-2u³+3u²) v_k+1 + td (u³-u²) a_k+1."""
    v0, b0, v1, a1 = (np.asarray(x, float) for x in (v0, b0, v1, a1))
    return ((2 * u**3 - 3 * u**2 + 1) * v0 + td * (u**3 - 2 * u**2 + u) * b0
            + (-2 * u**3 + 3 * u**2) * v1 + td * (u**3 - u**2) * a1)


def quat_z(angle):
    return np.array([0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2)])


def quat_x(angle):
    return np.array([math.sin(angle / 2), 0.0, 0.0, math.cos(angle / 2)])


def rot_matrix(q):
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def trs(t=(0, 0, 0), q=(0, 0, 0, 1), s=(1, 1, 1)):
    m = np.eye(4)
    m[:3, :3] = rot_matrix(np.asarray(q, float)) @ np.diag(np.asarray(s, float))
    m[:3, 3] = t
    return m


def same_rotation(q, expected, atol=1e-6):
    """Unit quaternions q and -q are the same rotation."""
    q, expected = np.asarray(q, float), np.asarray(expected, float)
    return np.allclose(q, expected, atol=atol) or np.allclose(q, -expected, atol=atol)


# -- hand-made files ------------------------------------------------------------------------------
class Builder:
    """A glTF JSON dict and its one buffer: ``add(array, type)`` appends an accessor, returns its index."""

    def __init__(self, nodes=None):
        self.data = bytearray()
        self.gltf = {"asset": {"version": "2.0"}, "accessors": [], "bufferViews": [], "buffers": [],
                     "nodes": nodes if nodes is not None else [{}], "animations": []}

    def add(self, values, kind=None, component=5126, dtype="<f4", **extra):
        array = np.asarray(values, dtype=dtype)
        kind = kind or ("SCALAR" if array.ndim == 1 else f"VEC{array.shape[1]}")
        raw = array.tobytes()
        self.gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)})
        self.data += raw + b"\0" * (-len(raw) % 4)
        count = len(array) if array.ndim else 1
        view = len(self.gltf["bufferViews"]) - 1
        self.gltf["accessors"].append({"bufferView": view, "componentType": component, "count": count,
                                       "type": kind, **extra})
        return len(self.gltf["accessors"]) - 1

    def animation(self, *channels, name="anim"):
        """``channels``: (node, path, interpolation, times, values) each with its own sampler."""
        anim = {"name": name, "samplers": [], "channels": []}
        for node, path, interpolation, times, values in channels:
            sampler = {"input": self.add(times), "output": self.add(values), "interpolation": interpolation}
            anim["samplers"].append(sampler)
            target = {"node": node, "path": path}
            anim["channels"].append({"sampler": len(anim["samplers"]) - 1, "target": target})
        self.gltf["animations"].append(anim)
        return anim

    def build(self, groups=None):
        self.gltf["buffers"] = [{"byteLength": max(len(self.data), 1)}]
        return build_animations(self.gltf, [bytes(self.data) or b"\0"], groups or {}, MODEL)


def one(interpolation, path, times, values, node=None, nodes=None):
    b = Builder(nodes)
    b.animation((0 if node is None else node, path, interpolation, times, values))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LoaderWarning)  # no TransformGroups given
        (animation,) = b.build()
    return animation


def translation_at(animation, t, node=0):
    return animation.pose_at(t)[node].translation


def rotation_at(animation, t, node=0):
    return animation.pose_at(t)[node].rotation


# -- LINEAR -----------------------------------------------------------------------------------------
TIMES = [0.0, 0.5, 2.0]
POINTS = [[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [-1.0, 5.0, 0.5]]


@pytest.mark.parametrize("t", [0.0, 0.1, 0.25, 0.5, 0.9, 1.25, 1.99, 2.0])
def test_linear_translation_is_the_lerp_of_the_neighbouring_keyframes(t):
    animation = one("LINEAR", "translation", TIMES, POINTS)
    k = 0 if t < 0.5 else 1
    u = min((t - TIMES[k]) / (TIMES[k + 1] - TIMES[k]), 1.0)
    assert np.allclose(translation_at(animation, t), lerp(POINTS[k], POINTS[k + 1], u), atol=1e-6)


def test_linear_scale():
    animation = one("LINEAR", "scale", [0.0, 1.0], [[1, 1, 1], [3, 0.5, 2]])
    assert np.allclose(animation.pose_at(0.25)[0].scale, [1.5, 0.875, 1.25])


@pytest.mark.parametrize("u", [0.0, 0.2, 0.5, 0.75, 1.0])
def test_linear_rotation_is_slerp(u):
    q0, q1 = quat_z(0.0), quat_z(2.0)  # 2 rad about z: slerp is the rotation by 2u rad, lerp is not
    animation = one("LINEAR", "rotation", [0.0, 1.0], [q0, q1])
    q = rotation_at(animation, u)
    assert np.allclose(q, slerp(q0, q1, u), atol=1e-6)
    assert same_rotation(q, quat_z(2.0 * u))
    assert abs(np.linalg.norm(q) - 1.0) < 1e-12


def test_slerp_takes_the_shortest_path_when_the_dot_product_is_negative():
    q0 = quat_z(0.0)
    q1 = -quat_z(math.radians(100))  # the same rotation as +100 deg, on the far hemisphere
    assert q0 @ q1 < 0
    animation = one("LINEAR", "rotation", [0.0, 1.0], [q0, q1])
    q = rotation_at(animation, 0.5)
    assert np.allclose(q, slerp(q0, q1, 0.5), atol=1e-6)
    assert same_rotation(q, quat_z(math.radians(50)))  # not the long way round (-130 deg)


def test_linear_rotation_keyframes_are_normalized():
    animation = one("LINEAR", "rotation", [0.0, 1.0], [quat_z(0) * 3, quat_z(1.0) * 0.5])
    assert np.allclose(rotation_at(animation, 0.5), quat_z(0.5), atol=1e-6)


def test_nearly_equal_rotations_interpolate_without_dividing_by_zero():
    q0, q1 = quat_z(0.3), quat_z(0.3 + 1e-9)
    animation = one("LINEAR", "rotation", [0.0, 1.0], [q0, q1])
    assert np.allclose(rotation_at(animation, 0.5), quat_z(0.3), atol=1e-7)


# -- STEP -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("t, k", [(0.0, 0), (0.49, 0), (0.5, 1), (1.99, 1), (2.0, 2), (7.0, 2)])
def test_step_holds_the_keyframe_at_or_before_the_time(t, k):
    animation = one("STEP", "translation", TIMES, POINTS)
    assert np.allclose(translation_at(animation, t), POINTS[k])


def test_step_rotation():
    animation = one("STEP", "rotation", [0.0, 1.0], [quat_z(0.0), quat_z(1.0)])
    assert np.allclose(rotation_at(animation, 0.99), quat_z(0.0))
    assert np.allclose(rotation_at(animation, 1.0), quat_z(1.0))


# -- CUBICSPLINE ------------------------------------------------------------------------------------
CUBIC_TIMES = [0.0, 2.0, 2.5]  # td = 2 then 0.5: the tangents must be scaled by it
CUBIC_KEYS = [  # per keyframe: in-tangent a_k, value v_k, out-tangent b_k
    [[9, 9, 9], [0, 0, 0], [1, 0, -2]],
    [[0.5, 3, 0], [2, 1, 0], [-4, 0, 1]],
    [[1, 1, 1], [3, -1, 2], [9, 9, 9]],
]


@pytest.mark.parametrize("t", [0.0, 0.3, 1.0, 1.7, 2.0, 2.1, 2.25, 2.5])
def test_cubicspline_is_the_hermite_spline_with_tangents_scaled_by_the_keyframe_delta(t):
    values = [v for key in CUBIC_KEYS for v in key]
    animation = one("CUBICSPLINE", "translation", CUBIC_TIMES, values)
    k = 0 if t < 2.0 else 1
    td = CUBIC_TIMES[k + 1] - CUBIC_TIMES[k]
    u = (t - CUBIC_TIMES[k]) / td
    expected = hermite(CUBIC_KEYS[k][1], CUBIC_KEYS[k][2], CUBIC_KEYS[k + 1][1], CUBIC_KEYS[k + 1][0], td, u)
    assert np.allclose(translation_at(animation, t), expected, atol=1e-6)


def test_cubicspline_passes_through_its_values_and_ignores_the_outer_tangents():
    values = [v for key in CUBIC_KEYS for v in key]
    animation = one("CUBICSPLINE", "translation", CUBIC_TIMES, values)
    for t, key in zip(CUBIC_TIMES, CUBIC_KEYS):
        assert np.allclose(translation_at(animation, t), key[1])
    assert np.allclose(translation_at(animation, -1.0), CUBIC_KEYS[0][1])  # clamped: the value, not a tangent
    assert np.allclose(translation_at(animation, 10.0), CUBIC_KEYS[-1][1])


def test_cubicspline_rotation_is_normalized_after():
    q0, q1 = quat_z(0.0), quat_z(1.5)
    tangents_0, tangents_1 = [0, 0, 0.4, -0.1], [0, 0, 0.3, -0.2]
    values = [tangents_0, q0, tangents_0, tangents_1, q1, tangents_1]
    animation = one("CUBICSPLINE", "rotation", [0.0, 1.0], values)
    raw = hermite(q0, tangents_0, q1, tangents_1, 1.0, 0.4)
    q = rotation_at(animation, 0.4)
    assert np.allclose(q, raw / np.linalg.norm(raw), atol=1e-6)
    assert abs(np.linalg.norm(raw) - 1.0) > 1e-3  # the normalization did something


# -- clamping, time, looping ------------------------------------------------------------------------
def test_before_the_first_and_after_the_last_keyframe_the_value_is_clamped():
    animation = one("LINEAR", "translation", [1.0, 3.0], [[1, 0, 0], [5, 0, 0]])
    assert np.allclose(translation_at(animation, 0.0), [1, 0, 0])
    assert np.allclose(translation_at(animation, 0.999), [1, 0, 0])
    assert np.allclose(translation_at(animation, 3.5), [5, 0, 0])


def test_duration_is_the_last_keyframe_time_of_any_channel_from_time_zero():
    b = Builder(nodes=[{}, {}])
    b.animation((0, "translation", "LINEAR", [1.0, 2.0], [[0, 0, 0], [1, 0, 0]]),
                (1, "scale", "STEP", [0.5, 3.25], [[1, 1, 1], [2, 2, 2]]))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LoaderWarning)
        (animation,) = b.build()
    assert animation.duration == animation.getDuration() == 3.25
    assert [(c.node, c.path, c.interpolation) for c in animation.channels] == [
        (0, "translation", "LINEAR"), (1, "scale", "STEP")]


def test_animation_time_loops_by_default_and_plays_once_when_asked():
    animation = one("LINEAR", "translation", [0.0, 2.0], [[0, 0, 0], [2, 0, 0]])
    assert animation.get_loop() is True
    assert animation.animation_time(500) == 0.5
    assert animation.animation_time(2500) == pytest.approx(0.5)
    assert animation.animation_time(4000) == 0.0
    animation.set_loop(False)
    assert animation.animation_time(2500) == 2.0
    animation.set_start_time(1000)
    assert animation.animation_time(500) == 0.0  # before the start: time 0
    assert animation.animation_time(1500) == 0.5


def test_rest_trs_fills_the_paths_not_animated_and_the_matrix_is_t_r_s():
    rest_q = quat_x(0.7)
    node = {"translation": [9, 9, 9], "rotation": list(rest_q), "scale": [2, 3, 4]}
    animation = one("LINEAR", "translation", [0.0, 1.0], [[0, 0, 0], [4, 0, 0]], nodes=[node])
    pose = animation.pose_at(0.5)[0]
    assert np.allclose(pose.translation, [2, 0, 0])
    assert np.allclose(pose.rotation, rest_q) and np.allclose(pose.scale, [2, 3, 4])
    assert np.allclose(pose.matrix(), trs((2, 0, 0), rest_q, (2, 3, 4)))


def test_an_animated_matrix_node_is_decomposed_into_trs():
    rest = trs((1, 2, 3), quat_z(0.8), (2, 2, 0.5))
    node = {"matrix": rest.T.reshape(-1).tolist()}  # glTF matrices are column-major
    animation = one("LINEAR", "translation", [0.0, 1.0], [[0, 0, 0], [0, 0, 10]], nodes=[node])
    pose = animation.pose_at(1.0)[0]
    assert np.allclose(pose.translation, [0, 0, 10])
    assert same_rotation(pose.rotation, quat_z(0.8)) and np.allclose(pose.scale, [2, 2, 0.5])
    assert np.allclose(pose.matrix(), trs((0, 0, 10), quat_z(0.8), (2, 2, 0.5)))


def test_normalized_integer_rotation_output_is_read_as_unit_quaternions():
    b = Builder()
    q = np.round(quat_z(math.pi / 2) * 32767).astype("<i2")
    output = b.add([[0, 0, 0, 32767], q], kind="VEC4", component=5122, dtype="<i2", normalized=True)
    sampler = {"input": b.add([0.0, 1.0]), "interpolation": "STEP", "output": output}
    anim = {"name": "shorts", "samplers": [sampler],
            "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}]}
    b.gltf["animations"].append(anim)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LoaderWarning)
        (animation,) = b.build()
    assert np.allclose(rotation_at(animation, 1.0), quat_z(math.pi / 2), atol=1e-4)


# -- the behavior in a live universe ----------------------------------------------------------------
@pytest.fixture
def live():
    """``live(*nodes)``: the nodes under a BranchGroup of a live SimpleUniverse; returns (universe, clock)."""
    universes = []

    def make(*nodes):
        universe = SimpleUniverse(offscreen_canvas((32, 32)))
        root = BranchGroup()
        for node in nodes:
            root.addChild(node)
        universe.addBranchGraph(root)
        universes.append(universe)
        return universe, universe.get_clock()

    yield make
    for universe in universes:
        universe.cleanup()


def matrix_of(group):
    return group.getTransform(Transform3D()).to_array()


def frame(universe, clock, ms):
    clock.set_time(ms)
    universe.process_behaviors()


def test_the_behavior_writes_its_target_from_the_universe_clock_and_loops(live):
    b = Builder()
    b.animation((0, "translation", "LINEAR", [0.0, 2.0], [[0, 0, 0], [4, 0, 0]]), name="slide")
    group = TransformGroup()
    (animation,) = b.build({0: group})
    assert isinstance(animation, GltfAnimation) and animation.getName() == "slide"
    assert group.getCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    universe, clock = live(group, animation)
    for ms, x in [(0, 0.0), (500, 1.0), (1999, 3.998), (2500, 1.0), (5000, 2.0)]:
        frame(universe, clock, ms)
        assert np.allclose(matrix_of(group), trs((x, 0, 0))), ms


def test_play_once_holds_the_last_pose(live):
    b = Builder()
    b.animation((0, "translation", "LINEAR", [0.0, 2.0], [[0, 0, 0], [4, 0, 0]]))
    group = TransformGroup()
    (animation,) = b.build({0: group})
    animation.setLoop(False)
    universe, clock = live(group, animation)
    frame(universe, clock, 1000)
    assert np.allclose(matrix_of(group), trs((2, 0, 0)))
    frame(universe, clock, 2500)
    assert np.allclose(matrix_of(group), trs((4, 0, 0)))
    frame(universe, clock, 9000)
    assert np.allclose(matrix_of(group), trs((4, 0, 0)))


def test_weights_channels_are_skipped_with_one_warning():
    b = Builder(nodes=[{}, {}])
    b.animation((0, "weights", "LINEAR", [0.0, 1.0], [[0, 0, 0], [1, 1, 1]]),
                (1, "weights", "LINEAR", [0.0, 1.0], [[0, 0, 0], [1, 1, 1]]),
                (0, "translation", "LINEAR", [0.0, 1.0], [[0, 0, 0], [1, 1, 1]]))
    with pytest.warns(LoaderWarning) as record:
        (animation,) = b.build({0: TransformGroup(), 1: TransformGroup()})
    assert len(record) == 1 and "weights" in str(record[0].message) and MODEL in str(record[0].message)
    assert [c.path for c in animation.channels] == ["translation"]


# -- validation --------------------------------------------------------------------------------------
def built(b):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LoaderWarning)
        return b.build()


def failing(match, change):
    b = Builder()
    b.animation((0, "translation", "LINEAR", [0.0, 1.0], [[0, 0, 0], [1, 0, 0]]), name="walk")
    change(b)
    with pytest.raises(ParsingErrorException, match=match) as info:
        built(b)
    assert MODEL in str(info.value) and "'walk'" in str(info.value)
    return str(info.value)


def _set_input(b, values, **extra):
    b.gltf["animations"][0]["samplers"][0]["input"] = b.add(values, **extra)


def test_input_not_strictly_increasing():
    message = failing("strictly increasing", lambda b: _set_input(b, [0.0, 0.0]))
    assert "sampler 0" in message


def test_input_not_finite():
    failing("not all finite", lambda b: _set_input(b, [0.0, float("nan")]))


def test_input_negative():
    failing(">= 0", lambda b: _set_input(b, [-1.0, 1.0]))


def test_input_not_a_float_scalar():
    failing("SCALAR float", lambda b: _set_input(b, [[0.0, 0, 0], [1.0, 0, 0]]))
    failing("SCALAR float", lambda b: _set_input(b, [0, 1], component=5123, dtype="<u2"))


def test_output_count_does_not_match():
    def change(b):
        b.gltf["animations"][0]["samplers"][0]["output"] = b.add([[0, 0, 0], [1, 0, 0], [2, 0, 0]])
    assert "needs 2" in failing("output has 3 elements", change)


def test_cubicspline_output_must_be_three_per_keyframe():
    def change(b):
        b.gltf["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE"
    failing("CUBICSPLINE with 2 keyframes needs 6", change)


def test_output_of_the_wrong_type_for_the_path():
    def change(b):
        b.gltf["animations"][0]["channels"][0]["target"]["path"] = "rotation"
    failing("must be VEC4", change)


def test_channel_to_a_node_that_does_not_exist():
    def change(b):
        b.gltf["animations"][0]["channels"][0]["target"]["node"] = 5
    assert "channel 0" in failing("target node 5 does not exist", change)


def test_channel_to_a_sampler_that_does_not_exist():
    def change(b):
        b.gltf["animations"][0]["channels"][0]["sampler"] = 3
    failing("sampler 3 does not exist", change)


def test_unknown_interpolation():
    def change(b):
        b.gltf["animations"][0]["samplers"][0]["interpolation"] = "BEZIER"
    failing("unknown interpolation 'BEZIER'", change)


def test_an_accessor_that_does_not_exist():
    def change(b):
        b.gltf["animations"][0]["samplers"][0]["output"] = 99
    failing("accessor 99 does not exist", change)


def test_an_accessor_running_past_its_buffer():
    def change(b):
        b.gltf["accessors"][1]["count"] = 1000
    assert "sampler 0" in failing("accessor 1 cannot be read", change)


def test_a_zero_rotation_keyframe():
    def change(b):
        anim = b.gltf["animations"][0]
        anim["channels"][0]["target"]["path"] = "rotation"
        anim["samplers"][0]["output"] = b.add([[0, 0, 0, 0], [0, 0, 0, 1]])
    failing("zero quaternion", change)


# -- real files, played through a live universe -------------------------------------------------------
def groups_from_nodes(gltf):
    """A TransformGroup per node, with the node's rest matrix, parented as the file's node tree says."""
    groups = {}
    for index, node in enumerate(gltf["nodes"]):
        if "matrix" in node:
            m = np.array(node["matrix"], float).reshape(4, 4).T
        else:
            m = trs(node.get("translation", (0, 0, 0)), node.get("rotation", (0, 0, 0, 1)),
                    node.get("scale", (1, 1, 1)))
        groups[index] = TransformGroup(Transform3D(m))
    children = {c for node in gltf["nodes"] for c in node.get("children", [])}
    for index, node in enumerate(gltf["nodes"]):
        for child in node.get("children", []):
            groups[index].addChild(groups[child])
    return groups, [groups[i] for i in groups if i not in children]


def play(live, name):
    gltf, buffers = read_gltf(DATA / name)
    groups, roots = groups_from_nodes(gltf)
    animations = build_animations(gltf, buffers, groups, str(DATA / name))
    universe, clock = live(*roots, *animations)
    return gltf, buffers, groups, animations, universe, clock


def keyframes(gltf, buffers, animation_index, channel_index=0):
    anim = gltf["animations"][animation_index]
    sampler = anim["samplers"][anim["channels"][channel_index]["sampler"]]
    return (read_accessor(gltf, buffers, sampler["input"]).astype(float),
            read_accessor(gltf, buffers, sampler["output"]).astype(float))


def test_animated_triangle_turns_about_z_and_loops(live):
    gltf, _, groups, (animation,), universe, clock = play(live, "AnimatedTriangle.gltf")
    assert animation.duration == 1.0
    for ms, degrees in [(125, 45), (250, 90), (600, 216), (1125, 45), (2375, 135)]:
        frame(universe, clock, ms)
        assert np.allclose(matrix_of(groups[0]), trs(q=quat_z(math.radians(degrees))), atol=1e-3), ms


def test_box_animated_lid_turns_the_short_way_and_the_box_moves(live):
    gltf, buffers, groups, (animation,), universe, clock = play(live, "BoxAnimated.glb")
    assert animation.duration == pytest.approx(3.70833, abs=1e-5)
    times, points = keyframes(gltf, buffers, 0, 1)  # channel 1: node 0 translation
    q_times, quats = keyframes(gltf, buffers, 0, 0)  # channel 0: node 2 rotation, 1.25 .. 2.5 s
    # q0 = (0, 0, 0, -1), q1 = (1, 0, 0, 4.5e-11): dot < 0, so slerp flips q1: the lid turns +90 deg about x
    assert quats[0] @ quats[1] < 0
    frame(universe, clock, 1000 * (q_times[0] + q_times[1]) / 2)
    rot = matrix_of(groups[2])
    assert np.allclose(rot, trs(q=quat_x(math.pi / 2)), atol=1e-6)
    t = (q_times[0] + q_times[1]) / 2
    k = int(np.searchsorted(times, t, side="right")) - 1
    expected = lerp(points[k], points[k + 1], (t - times[k]) / (times[k + 1] - times[k]))
    assert np.allclose(matrix_of(groups[0]), trs(expected, gltf["nodes"][0]["rotation"]), atol=1e-6)
    frame(universe, clock, 1000 * (animation.duration + 1.0))  # next loop, before the lid's first key
    assert np.allclose(matrix_of(groups[2]), trs(q=quats[0]), atol=1e-6)
    assert np.allclose(matrix_of(groups[1]), np.eye(4))  # not animated: untouched


def _expected_sample(interpolation, path, times, values, t):
    cubic = interpolation == "CUBICSPLINE"
    keys = values[1::3] if cubic else values
    if t <= times[0] or t >= times[-1]:
        v = keys[0] if t <= times[0] else keys[-1]
    else:
        k = int(np.searchsorted(times, t, side="right")) - 1
        td = times[k + 1] - times[k]
        u = (t - times[k]) / td
        if interpolation == "STEP":
            v = keys[k]
        elif cubic:
            v = hermite(keys[k], values[3 * k + 2], keys[k + 1], values[3 * k + 3], td, u)
        elif path == "rotation":
            v = slerp(keys[k] / np.linalg.norm(keys[k]), keys[k + 1] / np.linalg.norm(keys[k + 1]), u)
        else:
            v = lerp(keys[k], keys[k + 1], u)
    return v / np.linalg.norm(v) if path == "rotation" else v


@pytest.mark.parametrize("ms", [0, 100, 300, 777, 1000, 1234, 1600, 1690, 2500])
def test_interpolation_test_model_matches_the_specification_formulas(live, ms):
    gltf, buffers, groups, animations, universe, clock = play(live, "InterpolationTest.gltf")
    assert [a.getName() for a in animations] == [a["name"] for a in gltf["animations"]]
    frame(universe, clock, ms)
    for index, (anim, animation) in enumerate(zip(gltf["animations"], animations)):
        times, values = keyframes(gltf, buffers, index)
        t = math.fmod(ms / 1000.0, animation.duration)
        channel = anim["channels"][0]
        node, path = channel["target"]["node"], channel["target"]["path"]
        v = _expected_sample(anim["samplers"][0]["interpolation"], path, times, values, t)
        rest = gltf["nodes"][node]
        parts = {"translation": rest.get("translation", (0, 0, 0)),
                 "rotation": rest.get("rotation", (0, 0, 0, 1)), "scale": rest.get("scale", (1, 1, 1))}
        parts[path] = v
        expected = trs(parts["translation"], parts["rotation"], parts["scale"])
        assert np.allclose(matrix_of(groups[node]), expected, atol=1e-5), (anim["name"], ms)


def test_interpolation_test_step_scale_jumps_at_its_keyframes():
    gltf, buffers = read_gltf(DATA / "InterpolationTest.gltf")
    groups, _ = groups_from_nodes(gltf)
    (step, *_rest) = build_animations(gltf, buffers, groups, str(DATA / "InterpolationTest.gltf"))
    times, values = keyframes(gltf, buffers, 0)
    for k in range(len(times) - 1):
        mid = (times[k] + times[k + 1]) / 2
        assert np.allclose(step.pose_at(mid)[0].scale, values[k])
        assert np.allclose(step.pose_at(float(times[k + 1]))[0].scale, values[k + 1])
