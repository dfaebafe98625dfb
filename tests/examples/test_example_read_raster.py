"""examples/read_raster.py (Java3D's ReadRaster): each frame's upper-left 128x128 pixels, read from
``postSwap``, are drawn upright one frame later with their upper-left pixel at the projected origin; the
spinning cube shows the faces, and covers the pixels, worked out by hand for the interpolator's angle.

The nominal view on the 256x256 canvas: the eye at z = E = 1/tan(pi/8), a horizontal field of view of pi/4,
so a world point (x, y, z) lands at normalized ``(x, y) * E / (E - z)``: ``X = (ndc_x + 1) / 2 * 256`` pixels
from the left, ``Y = (1 - ndc_y) / 2 * 256`` from the top; a Raster's window location is Java3D's
``getPixelLocationFromImagePlate``, one row higher (``Y - 1``).
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "read_raster.py"
N = 256
EYE = 1.0 / math.tan(math.pi / 8)
# Java3D ColorCube: (outward normal, colour) of each face
FACES = (((0, 0, 1), (255, 0, 0)), ((0, 0, -1), (0, 255, 0)), ((1, 0, 0), (0, 0, 255)),
         ((-1, 0, 0), (255, 255, 0)), ((0, 1, 0), (255, 0, 255)), ((0, -1, 0), (0, 255, 255)))
RED, BLUE, YELLOW, CYAN = (255, 0, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255)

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
def frames():
    example = load_example("read_raster")
    return {times: np.asarray(example.render(times)) for times in ((0,), (1000,), (0, 1000))}


def cube_view(theta):
    """The ColorCube(0.3) at (-0.5, 0.5, 0) turned rotY(theta): its pixel box (first row, last row, first
    column, last column: the pixels whose centres the projected corners' box covers) and its faces'
    colours that face the eye."""
    rot = np.array([[math.cos(theta), 0, math.sin(theta)], [0, 1, 0], [-math.sin(theta), 0, math.cos(theta)]])
    move = np.array([-0.5, 0.5, 0.0])
    corners = np.array([(x, y, z) for x in (-0.3, 0.3) for y in (-0.3, 0.3) for z in (-0.3, 0.3)]) @ rot.T + move
    s = EYE / (EYE - corners[:, 2])
    X, Y = (corners[:, 0] * s + 1) / 2 * N, (1 - corners[:, 1] * s) / 2 * N
    box = (math.ceil(Y.min() - 0.5), math.floor(Y.max() - 0.5), math.ceil(X.min() - 0.5), math.floor(X.max() - 0.5))
    eye = np.array([0.0, 0.0, EYE])
    facing = {colour for normal, colour in FACES
              if (rot @ np.array(normal, float)) @ (eye - (rot @ (0.3 * np.array(normal, float)) + move)) > 0}
    return box, facing


def check_cube(part, theta):
    box, facing = cube_view(theta)
    rows, cols = np.nonzero(part.any(axis=2))
    got = (rows.min(), rows.max(), cols.min(), cols.max())
    assert all(abs(g - b) <= 1 for g, b in zip(got, box)), (got, box)
    colours = {tuple(int(v) for v in c) for c in np.unique(part[rows, cols], axis=0)}
    assert colours == facing  # flat faces, unlit: exactly their colours
    return facing


def test_the_raster_draws_the_previous_frames_upper_left_quarter(frames):
    first, second = frames[(0,)], frames[(0, 1000)]
    # the origin's window location: X = 128, Y = 128 - 1; the first pixel right of and below it
    row, col = math.ceil(N / 2 - 1 - 0.5), math.ceil(N / 2 - 0.5)
    assert (row, col) == (127, 128)
    assert first[:128, :128].any()
    np.testing.assert_array_equal(second[row:row + 128, col:col + 128], first[:128, :128])  # upright
    assert not second[row + 128:].any() and not second[:row, col:].any() and not second[128:, :col].any()
    # the first frame drew the black BufferedImage: nothing was read before it
    assert not first[row:, col:].any()


def test_the_cube_turns_with_the_alpha(frames):
    first, alone, second = frames[(0,)], frames[(1000,)], frames[(0, 1000)]
    # Alpha(-1, INCREASING_ENABLE, 0, 0, 4000, ...): a quarter of the way at 1000 ms, min 0, max 2 pi
    assert check_cube(first[:128, :128], 0.0) == {RED, BLUE, CYAN}  # front, right, bottom
    assert check_cube(alone[:128, :128], math.pi / 2) == {YELLOW, RED, CYAN}  # the left face turned to the front
    np.testing.assert_array_equal(second[:128, :128], alone[:128, :128])  # whatever the frame before


def test_main_writes_the_png(tmp_path, capsys, frames):
    path = load_example("read_raster").main(out_dir=tmp_path)
    assert path == tmp_path / "read_raster.png" and capsys.readouterr().out.strip() == str(path)
    from PIL import Image

    np.testing.assert_array_equal(np.asarray(Image.open(path)), frames[(0, 1000)])
