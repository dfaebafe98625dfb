"""examples/raster.py (Java3D's RasterTest): the 200x200 raster's upper-left pixel is at the projected origin,
its rows upside down (Y_UP), and beside it the ColorCube shows the faces, and covers the pixels, worked out
by hand from its transform.

The nominal view: the eye at z = E = 1/tan(pi/8) looking down -z, a horizontal field of view of pi/4 on a
square 500x500 canvas, so a world point (x, y, z) lands at normalized ``(x, y) * E / (E - z)``, that is at
``X = (ndc_x + 1) / 2 * 500`` pixels from the left and ``Y = (1 - ndc_y) / 2 * 500`` from the top.  A
Raster's window location is Java3D's ``getPixelLocationFromImagePlate``, one row higher: ``Y - 1``.
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "raster.py"
N = 500
EYE = 1.0 / math.tan(math.pi / 8)
# Java3D ColorCube: (outward normal, colour) of each face
FACES = (((0, 0, 1), (255, 0, 0)), ((0, 0, -1), (0, 255, 0)), ((1, 0, 0), (0, 0, 255)),
         ((-1, 0, 0), (255, 255, 0)), ((0, 1, 0), (255, 0, 255)), ((0, -1, 0), (0, 255, 255)))

pytestmark = pytest.mark.gl


def load_example(name: str):
    module_name = f"example_{name}"
    if module_name not in sys.modules:
        spec = importlib.util.spec_from_file_location(module_name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        spec.loader.exec_module(module)
    return sys.modules[module_name]


@pytest.fixture(scope="module")
def frame():
    return np.asarray(load_example("raster").render())


def cube_matrix():
    """RasterTest's trans: T(-0.4, 0.3, 0) . rotX(pi/4) rotY(pi/5) . 0.7 (setScale keeps the rotation)."""
    a, b = math.pi / 4, math.pi / 5
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    return rx @ ry, 0.7, np.array([-0.4, 0.3, 0.0])


def project(points):
    """(X, Y): window pixels from the left and top edges of world points (N, 3)."""
    s = EYE / (EYE - points[:, 2])
    return (points[:, 0] * s + 1) / 2 * N, (1 - points[:, 1] * s) / 2 * N


def test_the_raster_is_the_image_upside_down_at_the_projected_origin(frame):
    example = load_example("raster")
    # the origin: X = 250, Y = 250 - 1; the first pixel whose centre is right of and below that corner
    row, col = math.ceil(N / 2 - 1 - 0.5), math.ceil(N / 2 - 0.5)
    assert (row, col) == (249, 250)
    sky = example.sky()
    assert sky.shape == (512, 512, 3)  # a power of two: the TextureLoader keeps it as it is
    # Raster(.., 0, 0, 200, 200, ..) of a Y_UP image: its first 200 rows, drawn bottom row first
    np.testing.assert_array_equal(frame[row:row + 200, col:col + 200], sky[:200, :200][::-1])
    assert not frame[row + 200:].any() and not frame[row:, col + 200:].any()  # nothing beyond it


def test_the_cube_shows_its_front_faces_where_its_corners_project(frame):
    rot, scale, move = cube_matrix()
    corners = np.array([(x, y, z) for x in (-0.4, 0.4) for y in (-0.4, 0.4) for z in (-0.4, 0.4)])
    X, Y = project(corners @ (scale * rot).T + move)
    # the pixels whose centres the projected cube covers: from ceil(min - 1/2) to floor(max - 1/2)
    box = (math.ceil(Y.min() - 0.5), math.floor(Y.max() - 0.5), math.ceil(X.min() - 0.5), math.floor(X.max() - 0.5))
    assert box[1] < 249 or box[3] < 250  # clear of the raster (rows 249.., columns 250..)
    cube = frame.copy()
    cube[249:449, 250:450] = 0
    rows, cols = np.nonzero(cube.any(axis=2))
    got = (rows.min(), rows.max(), cols.min(), cols.max())
    assert all(abs(g - b) <= 1 for g, b in zip(got, box)), (got, box)
    eye = np.array([0.0, 0.0, EYE])
    facing = set()
    for normal, colour in FACES:
        n = rot @ np.array(normal, float)
        centre = scale * rot @ (0.4 * np.array(normal, float)) + move
        if n @ (eye - centre) > 0:
            facing.add(colour)
    assert facing == {(255, 0, 0), (255, 0, 255), (255, 255, 0)}  # front, top, left
    colours, counts = np.unique(cube[rows, cols], axis=0, return_counts=True)
    assert {tuple(int(v) for v in c) for c in colours} == facing  # flat faces, unlit: exactly their colours
    assert counts.min() > 1000


def test_main_writes_the_png(tmp_path, capsys, frame):
    path = load_example("raster").main(out_dir=tmp_path)
    assert path == tmp_path / "raster.png" and capsys.readouterr().out.strip() == str(path)
    from PIL import Image

    np.testing.assert_array_equal(np.asarray(Image.open(path)), frame)
