"""examples/vertex_attributes.py (Java3D's VertexAttrTestGLSL): each pixel of the triangle has the colour
its vertex shader computes, ``temperature * weight``, interpolated across the triangle; without the vertex
attributes the triangle is a plain white one.  The expected colours are computed here with numpy from the
demo's numbers and the nominal view, not read from a picture."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "vertex_attributes.py"


def load_example(name: str):
    module_name = f"example_{name}"
    if module_name not in sys.modules:
        spec = importlib.util.spec_from_file_location(module_name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        spec.loader.exec_module(module)
    return sys.modules[module_name]


pytestmark = pytest.mark.gl

SIZE = 256
# the demo's data: the triangle's corners, weight (1 float) and temperature (3 floats) per vertex
CORNERS = np.array([[0.0, 0.0], [0.5, 0.0], [0.0, 0.5]])
WEIGHTS = np.array([0.45, 0.15, 0.95])
TEMPS = np.array([[1.0, 0.5, 0.5], [0.5, 1.0, 0.5], [0.5, 0.5, 1.0]])
BACKGROUND = 0.1 * 255


def pixel_centres_in_world():
    """(x, y) of every pixel centre on the z = 0 plane: the nominal view puts the eye at
    z = 1 / tan(fov / 2) (fov = pi / 4), so the plane's x, y in [-1, 1] fill the square canvas."""
    eye = 1.0 / math.tan(math.pi / 8)
    half_width = eye * math.tan(math.pi / 8)  # the plane's half-extent seen at z = 0
    px, py = np.meshgrid(np.arange(SIZE) + 0.5, np.arange(SIZE) + 0.5)
    x = (px / (SIZE / 2) - 1.0) * half_width
    y = (1.0 - py / (SIZE / 2)) * half_width
    return x, y


def barycentric(x, y):
    """The weights of the three corners at (x, y) (the triangle is in the z = 0 plane, parallel to the
    image: its screen interpolation is linear)."""
    b1 = x / 0.5
    b2 = y / 0.5
    return np.stack([1.0 - b1 - b2, b1, b2], axis=-1)


def test_the_triangle_is_coloured_by_temperature_times_weight():
    errors = []
    image = np.asarray(load_example("vertex_attributes").render(errors=errors)).astype(float)
    assert image.shape == (SIZE, SIZE, 3) and errors == []  # the listener heard of no shader error
    bary = barycentric(*pixel_centres_in_world())
    inside = (bary > 0.02).all(axis=-1)  # clear of the edges
    outside = (bary < -0.02).any(axis=-1)
    vertex_colours = TEMPS * WEIGHTS[:, None]  # vec4(temperature * weight, 1) at each vertex
    expected = bary @ vertex_colours * 255
    assert 1700 < inside.sum() < 2048  # the triangle covers 1/8 of the 2 x 2 view: 2048 pixels
    assert np.abs(image[inside] - expected[inside]).max() <= 2.0
    assert np.abs(image[outside] - BACKGROUND).max() <= 1.0
    # by hand: near the right-angle corner (0, 0) -> pixel (128, 127): 0.45 * (1, .5, .5) = (.45, .225, .225)
    assert np.allclose(image[127, 128], np.array([0.45, 0.225, 0.225]) * 255, atol=3)
    # the centroid (1/6, 1/6) -> pixel (149, 106): the mean of the three vertex colours
    centroid = (np.array([0.45, 0.225, 0.225]) + np.array([0.075, 0.15, 0.075]) + np.array([0.475, 0.475, 0.95])) / 3
    assert np.allclose(image[106, 149], centroid * 255, atol=3)


def test_without_vertex_attributes_the_triangle_is_white():
    image = np.asarray(load_example("vertex_attributes").render(has_vertex_attrs=False)).astype(float)
    bary = barycentric(*pixel_centres_in_world())
    inside = (bary > 0.02).all(axis=-1)
    outside = (bary < -0.02).any(axis=-1)
    assert (image[inside] == 255).all()  # a plain Appearance: unlit white
    assert np.abs(image[outside] - BACKGROUND).max() <= 1.0


def test_main_writes_the_png(tmp_path, capsys):
    path = load_example("vertex_attributes").main(out_dir=tmp_path)
    assert path.exists() and capsys.readouterr().out.strip() == str(path)
