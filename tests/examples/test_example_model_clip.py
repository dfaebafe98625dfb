"""examples/model_clip.py (Java3D's ModelClipTest): the two enabled ModelClip planes, y <= 0 and x + y <= 0,
cut the lit Cylinder(1, 2) (scaled 0.4) to its lower half less the wedge x > -y.

Expected values are computed here from the scene's numbers: the nominal view (eye at z = 1 / tan(22.5 deg),
45 degree field of view over 256 px), Java3D's Cylinder ring (``Quadrics.cylinder``: 15 vertices at angles
2 pi j / 15 - pi / 2, x = cos, z = sin, per-vertex normals) and the fixed-function lighting equation
(infinite viewer, per-vertex colours, Material defaults: diffuse and specular white, shininess 64)."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from scenegraph import BranchGroup, Cylinder, ModelClip, MouseRotate, MouseZoom

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "model_clip.py"

EYE = 1.0 / math.tan(math.pi / 8)  # setNominalViewingTransform: the eye at z = 2.414
SCALE, RADIUS, HALF_HEIGHT = 0.4, 1.0, 1.0
LIGHT1 = np.array([0.5, 0.0, 0.5]), np.array([-1.0, -1.0, 1.0])
LIGHT2 = np.array([0.7, 0.7, 0.0]), np.array([0.0, 0.0, -1.0])


def load_example(name: str):
    module_name = f"example_{name}"
    if module_name not in sys.modules:
        spec = importlib.util.spec_from_file_location(module_name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        spec.loader.exec_module(module)
    return sys.modules[module_name]


def walk(node):
    yield node
    for child in getattr(node, "getAllChildren", lambda: [])():
        yield from walk(child)


def column(x, z):
    """The pixel column (fractional, pixel centres at .5) a world point projects to."""
    return 128 + 128 * x / ((EYE - z) * math.tan(math.pi / 8))


def row(y, z):
    return 128 - 128 * y / ((EYE - z) * math.tan(math.pi / 8))


def ring(j):
    """Java3D Cylinder's side vertex j: its (unit) normal, which is also its position on the unit ring."""
    phi = 2 * math.pi * j / 15 - math.pi / 2
    return np.array([math.cos(phi), 0.0, math.sin(phi)])


def lit(n):
    """Fixed-function colour (0..255) of a vertex with normal n under the two lights (no ambient light)."""
    colour = np.zeros(3)
    for rgb, direction in (LIGHT1, LIGHT2):
        to_light = -direction / np.linalg.norm(direction)
        ndotl = float(n @ to_light)
        if ndotl > 0:
            half = to_light + (0, 0, 1)
            half /= np.linalg.norm(half)
            colour += rgb * (ndotl + max(float(n @ half), 0.0) ** 64)
    return np.clip(colour, 0, 1) * 255


@pytest.fixture(scope="module")
def frame():
    return np.asarray(load_example("model_clip").render()).astype(int)


def test_scene_is_the_java_graph():
    scene = load_example("model_clip").build_scene()
    assert isinstance(scene, BranchGroup) and scene.isCompiled() and not scene.isLive()
    nodes = list(walk(scene))
    (clip,) = [n for n in nodes if isinstance(n, ModelClip)]
    assert [clip.getEnable(i) for i in range(6)] == [False, True, True, False, False, False]
    assert sum(isinstance(n, Cylinder) for n in nodes) == 1
    assert sum(isinstance(n, (MouseRotate, MouseZoom)) for n in nodes) == 2


@pytest.mark.gl
def test_the_planes_cut_away_the_top_half_and_the_wedge(frame):
    drawn = frame.any(axis=2)
    rows, cols = np.nonzero(drawn)
    assert drawn.sum() > 3000
    # both planes contain the eye (x = y = 0), so each projects to a line through the centre of the image:
    # y = 0 to the row 128 (the uncut cylinder would reach row(0.4, 0.4) = 67), x + y = 0 to col = row
    assert row(SCALE * HALF_HEIGHT, SCALE * RADIUS) < 70
    assert rows.min() >= 127
    assert (cols - rows).max() <= 1
    # ... and the cut edge is reached: pixels just left of the diagonal and just below row 128 are drawn
    assert drawn[150, 146:149].all() and drawn[129:131, 100:120].all()


@pytest.mark.gl
def test_the_uncut_silhouette_is_the_projected_cylinder(frame):
    drawn = frame.any(axis=2)
    # the bottom rim below the centre: the chord between ring vertices 7 and 8 (z = 0.4 sin 78 deg)
    z_front = SCALE * ring(7)[2]
    bottom = row(-SCALE * HALF_HEIGHT, z_front)
    lowest = np.nonzero(drawn[:, 128])[0].max()
    assert abs((lowest + 0.5) - bottom) <= 1.0
    # the left outline at row 160: the ring vertex that projects furthest left
    left = min(column(SCALE * ring(j)[0], SCALE * ring(j)[2]) for j in range(15))
    assert abs(np.nonzero(drawn[160])[0].min() + 0.5 - left) <= 1.0


@pytest.mark.gl
def test_the_front_is_lit_as_java3d_lights_it(frame):
    # the face between ring vertices 7 and 8 (normals 12 deg either side of +z) is flat-coloured:
    # light 2 (0.7, 0.7, 0) head-on, diffuse + specular; light 1 lights it from behind (N.L < 0)
    n7, n8 = ring(7), ring(8)
    expected = lit(n7)
    np.testing.assert_allclose(lit(n8), expected)
    assert abs(expected[0] - 0.7 * (n7[2] + n7[2] ** 64) * 255) < 1e-9 and expected[2] == 0
    x7 = column(SCALE * n7[0], SCALE * n7[2])
    inside = frame[150:185, int(256 - x7) + 2:int(x7) - 1]
    assert inside.size and np.abs(inside - expected).max() <= 1.0
    # light 1 (0.5, 0, 0.5), going (-1, -1, 1), reaches only normals with n_x > n_z: right of vertex 6
    n6 = ring(6)
    assert n6[0] < n6[2] and lit(n6)[2] == 0 and lit(ring(5))[2] > 0
    blue = frame[:, :, 2] > 0
    assert blue.any()
    assert np.nonzero(blue)[1].min() + 0.5 >= column(SCALE * n6[0], SCALE * n6[2]) - 1.0


@pytest.mark.gl
def test_main_writes_the_png(tmp_path, capsys, frame):
    path = load_example("model_clip").main(out_dir=tmp_path)
    assert path == tmp_path / "model_clip.png" and path.exists()
    assert capsys.readouterr().out.strip() == str(path)
