"""glTF node transforms: the matrices read all at once, the ones read node by node, and TRS.

The loader reads every node's ``matrix`` in one numpy step when they are all well formed and node by
node otherwise (for the message); both must give the same TransformGroups, bit for bit, with the
classification ``TransformGroup(matrix)`` would give.  Translation/rotation/scale is held to the glTF
specification's formula, written here independently.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from scenegraph import Transform3D, TransformGroup
from scenegraph.loaders.base import ParsingErrorException
from scenegraph.loaders.gltf import GltfLoader


def write(tmp_path, nodes, name="nodes.gltf"):
    path = tmp_path / name
    roots = [i for i in range(len(nodes)) if not any(i in n.get("children", []) for n in nodes)]
    path.write_text(json.dumps({"asset": {"version": "2.0"}, "nodes": nodes, "scenes": [{"nodes": roots}]}))
    return path


def groups(scene):
    named = scene.get_named_objects()
    return {name: named[name] for name in sorted(named)}


def matrix_of(group: TransformGroup) -> np.ndarray:
    out = np.empty(16)
    group.get_transform().get(out)
    return out.reshape(4, 4)


def random_matrices(rng, count):
    """Column-major glTF matrices: random affine, with rotations, scales and translations."""
    out = []
    for _ in range(count):
        m = np.eye(4)
        m[:3, :3] = rng.normal(size=(3, 3))
        m[:3, 3] = rng.uniform(-50, 50, 3)
        out.append(m.T.ravel().tolist())
    return out


def test_matrices_read_at_once_equal_the_transform_group_of_each_matrix(tmp_path):
    rng = np.random.default_rng(7)
    columns = random_matrices(rng, 40)
    nodes = [{"name": f"n{i}", "matrix": c} for i, c in enumerate(columns)]
    nodes[0]["matrix"] = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 2, 3, 4, 1]  # ints are JSON numbers too
    for i in range(1, 40):
        if i % 3:  # a hierarchy: node i under node i - 1
            nodes[i - 1].setdefault("children", []).append(i)
    scene = GltfLoader().load(write(tmp_path, nodes))
    for i, node in enumerate(nodes):
        column = node["matrix"]
        group = scene.get_named_objects()[f"n{i}"]
        expected = TransformGroup(np.array(column, dtype=np.float64).reshape(4, 4).T.copy())
        assert np.array_equal(matrix_of(group), matrix_of(expected))
        assert group._transform.get_type() == expected._transform.get_type()
        assert group._transform._m.flags.c_contiguous and group._transform._m.dtype == np.float64


def test_one_odd_matrix_sends_every_node_to_the_one_by_one_reading(tmp_path):
    """An unreachable node with a bad matrix does not stop the load; the others read alike."""
    rng = np.random.default_rng(8)
    columns = random_matrices(rng, 12)
    good = [{"name": f"n{i}", "matrix": c} for i, c in enumerate(columns)]
    at_once = groups(GltfLoader().load(write(tmp_path, good, "good.gltf")))
    odd = [dict(n) for n in good]
    bad = {"name": "unreached", "matrix": [1, 0, 0, 5] + [0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}  # not affine
    path = tmp_path / "odd.gltf"
    path.write_text(json.dumps({"asset": {"version": "2.0"}, "nodes": odd + [bad],
                                "scenes": [{"nodes": list(range(12))}]}))
    one_by_one = groups(GltfLoader().load(path))
    assert list(one_by_one) == list(at_once)
    for name in at_once:
        assert np.array_equal(matrix_of(one_by_one[name]), matrix_of(at_once[name]))
        assert one_by_one[name]._transform.get_type() == at_once[name]._transform.get_type()


@pytest.mark.parametrize("matrix, reason", [
    ([1, 0, 0, 0.5] + [0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "not affine"),
    ([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2], "not affine"),
    ([1] * 15, "16 numbers"),
    ([True] + [0] * 14 + [1], "16 numbers"),
    (["1"] + [0] * 14 + [1], "16 numbers"),
    ([1e400] + [0] * 14 + [1], "infinity"),  # JSON's 1e400 overflows a double
])
def test_a_bad_matrix_among_good_ones_is_named(tmp_path, matrix, reason):
    rng = np.random.default_rng(9)
    nodes = [{"name": f"n{i}", "matrix": c} for i, c in enumerate(random_matrices(rng, 5))]
    nodes[3]["matrix"] = matrix
    path = write(tmp_path, nodes)
    path.write_text(path.read_text().replace("Infinity", "1e400"))
    with pytest.raises(ParsingErrorException, match=reason) as info:
        GltfLoader().load(path)
    assert str(path) in str(info.value)
    if reason != "infinity":
        assert "nodes[3]" in str(info.value)


def test_last_row_within_isaffine_tolerance_is_accepted_on_both_paths(tmp_path):
    """isAffine's tolerance (1e-5) is the loader's: a last row 1e-6 off loads, read at once and alone."""
    near = [1, 0, 0, 1e-6, 0, 1, 0, -1e-6, 0, 0, 1, 0, 0, 0, 0, 1 + 1e-6]
    assert TransformGroup(np.array(near, dtype=np.float64).reshape(4, 4).T.copy()) is not None
    at_once = write(tmp_path, [{"name": "a", "matrix": near}], "at_once.gltf")
    alone = tmp_path / "alone.gltf"  # an unreached node with a zero matrix: every matrix read by itself
    alone.write_text(json.dumps({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
                                 "nodes": [{"name": "a", "matrix": near}, {"name": "b", "matrix": [0] * 16}]}))
    for path in (at_once, alone):
        assert matrix_of(GltfLoader().load(path).get_named_objects()["a"])[3, 3] == 1 + 1e-6


def spec_trs(t, q, s):
    """The glTF specification's node transform T * R * S, the rotation from the unit quaternion."""
    x, y, z, w = (c / math.sqrt(sum(v * v for v in q)) for c in q)
    rotation = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
    m = np.eye(4)
    m[:3, :3] = rotation @ np.diag(s)
    m[:3, 3] = t
    return m


def test_translation_rotation_scale_follow_the_specification(tmp_path):
    rng = np.random.default_rng(10)
    cases = []
    for i in range(30):
        t = rng.uniform(-10, 10, 3).tolist()
        q = rng.normal(size=4).tolist()  # not unit: the loader normalizes it
        s = rng.uniform(0.1, 3, 3).tolist()
        node = {"name": f"n{i}", "translation": t, "rotation": q, "scale": s}
        for key in ("translation", "rotation", "scale"):
            if rng.random() < 0.25:
                del node[key]
        cases.append(node)
    scene = GltfLoader().load(write(tmp_path, cases))
    for node in cases:
        group = scene.get_named_objects()[node["name"]]
        expected = spec_trs(node.get("translation", [0, 0, 0]), node.get("rotation", [0, 0, 0, 1]),
                            node.get("scale", [1, 1, 1]))
        assert matrix_of(group) == pytest.approx(expected, abs=1e-12)
        assert group._transform.get_type() == Transform3D(expected).get_type()


def test_a_node_without_a_transform_is_the_identity(tmp_path):
    scene = GltfLoader().load(write(tmp_path, [{"name": "plain"}]))
    group = scene.get_named_objects()["plain"]
    assert group._transform.get_type() == Transform3D().get_type()
    assert np.array_equal(matrix_of(group), np.eye(4))


def test_loaded_groups_hold_their_own_matrices(tmp_path):
    """Matrices read at once are rows of one array: setting one group's transform leaves the others."""
    rng = np.random.default_rng(11)
    columns = random_matrices(rng, 4)
    scene = GltfLoader().load(write(tmp_path, [{"name": f"n{i}", "matrix": c} for i, c in enumerate(columns)]))
    named = scene.get_named_objects()
    before = [matrix_of(named[f"n{i}"]) for i in range(4)]
    named["n1"].set_transform(Transform3D())
    assert np.array_equal(matrix_of(named["n1"]), np.eye(4))
    for i in (0, 2, 3):
        assert np.array_equal(matrix_of(named[f"n{i}"]), before[i])
