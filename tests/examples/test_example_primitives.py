"""examples/primitives.py: each part drawn where and how the program says (unlit, 256x256)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from scenegraph import snapshot

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "primitives.py"


@pytest.fixture(scope="module")
def image():
    spec = importlib.util.spec_from_file_location("example_primitives", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return np.asarray(snapshot(module.build_scene(), size=(256, 256))).astype(int)


def px(x, y):
    """Pixel (row, col) of world (x, y) at z = 0 under the nominal view of a 256x256 canvas."""
    return int((1 - y) * 128), int((x + 1) * 128)


@pytest.mark.gl
def test_sphere_in_its_coloring_attributes_colour(image):
    # ColoringAttributes(0.3, 0.5, 0.9) -> 76.5, 127.5, 229.5 of 255: the rasteriser's rounding decides
    assert np.abs(image[px(-0.45, 0.45)] - (76.5, 127.5, 229.5)).max() <= 0.5
    assert tuple(image[px(-0.45, 0.45 + 0.3)]) == (0, 0, 0)  # outside its radius of 0.25


@pytest.mark.gl
def test_axes_are_red_and_green_lines(image):
    assert tuple(image[px(-0.9, 0.0)]) == (255, 0, 0) and tuple(image[px(0.2, 0.0)]) == (255, 0, 0)
    row, col = px(0.0, -0.5)
    assert (np.abs(image[row, col - 1 : col + 2] - (0, 255, 0)).sum(axis=1) == 0).any()


@pytest.mark.gl
def test_points_are_drawn_with_their_size(image):
    for (x, y), colour in (((0.45, 0.6), (255, 255, 0)), ((0.7, 0.35), (0, 255, 255))):
        row, col = px(x, y)
        patch = image[row - 4 : row + 5, col - 4 : col + 5].reshape(-1, 3)
        hits = (patch == colour).all(axis=1).sum()
        assert 16 <= hits <= 49  # a square point of about 6 px a side


@pytest.mark.gl
def test_triangle_interpolates_its_corner_colours(image):
    near_red, near_green, near_blue = image[px(0.15, -0.78)], image[px(0.8, -0.78)], image[px(0.45, -0.2)]
    assert near_red.argmax() == 0 and near_green.argmax() == 1 and near_blue.argmax() == 2
    centre = image[px(0.45, -0.58)]
    assert all(40 < c < 140 for c in centre)  # a mix of the three
