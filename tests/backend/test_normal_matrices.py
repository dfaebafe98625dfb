"""The batched eye-space normal matrices of the draw loop (``_lighting.normal_matrices``).

Held to the rule written out here for one matrix at a time (GL's inverse transpose of the modelview's
3x3, Java3D's GL_RESCALE_NORMAL factor under a uniform scale, GL_NORMALIZE under a non-uniform one,
zeros for a singular matrix), bit for bit, and to C order (the draw loop uploads rows by address).
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph.backend._lighting import normal_matrices, normal_matrix


def one(modelview):
    m = np.asarray(modelview, np.float64)[:3, :3]
    try:
        inverse = np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.zeros((3, 3), np.float32), False
    lengths = np.sqrt((m * m).sum(axis=0))
    uniform = float(lengths.max() - lengths.min()) <= 1e-6 * float(lengths.max())
    third = inverse[2]
    row = float(np.sqrt((third * third).sum()))
    scale = 1.0 / row if uniform and row > 0.0 else 1.0
    return (inverse.T * scale).astype(np.float32), not uniform


def rotation(rng):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return q


def worlds_and_view(seed, count=64):
    rng = np.random.default_rng(seed)
    view = np.eye(4)
    view[:3, :3], view[:3, 3] = rotation(rng), rng.uniform(-3, 3, 3)
    worlds = np.tile(np.eye(4), (count, 1, 1))
    for k in range(count):
        scale = rng.uniform(0.2, 3.0) if k % 3 else rng.uniform(0.2, 3.0, 3)  # uniform and not
        worlds[k, :3, :3] = rotation(rng) * scale
        worlds[k, :3, 3] = rng.uniform(-5, 5, 3)
    return view, worlds


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_batched_equals_one_at_a_time_bit_for_bit(seed):
    view, worlds = worlds_and_view(seed)
    normals, renormalize = normal_matrices(view, worlds)
    assert normals.dtype == np.float32 and normals.flags.c_contiguous and normals.shape == (len(worlds), 3, 3)
    for k, world in enumerate(worlds):
        expected, flag = one(view @ world)
        assert np.array_equal(normals[k], expected), k
        assert bool(renormalize[k]) == flag
        single, single_flag = normal_matrix(view @ world)
        assert np.array_equal(single, expected) and single_flag == flag


def test_singular_matrices_give_zero_normals_and_leave_the_others():
    view, worlds = worlds_and_view(4, 8)
    worlds[2, :3, :3] = 0.0
    worlds[5, :3, 0] = 0.0  # a flattening scale
    normals, renormalize = normal_matrices(view, worlds)
    for k in (2, 5):
        assert not normals[k].any() and not renormalize[k]
    for k in (0, 1, 3, 4, 6, 7):
        expected, flag = one(view @ worlds[k])
        assert np.array_equal(normals[k], expected) and bool(renormalize[k]) == flag


def test_rigid_modelview_keeps_unit_normals_unit():
    view, worlds = worlds_and_view(5, 4)
    worlds[:, :3, :3] = [rotation(np.random.default_rng(k)) * 2.5 for k in range(4)]
    normals, renormalize = normal_matrices(view, worlds)
    assert not renormalize.any()
    for n in normals:
        assert np.linalg.norm(n @ np.array([0.0, 0.0, 1.0], np.float32)) == pytest.approx(1.0, abs=1e-6)
