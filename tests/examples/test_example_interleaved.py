"""examples/interleaved.py: the interleaved, by-reference cube draws exactly what the same vertices given
by copy draw, with three lit faces in their vertex colours."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from scenegraph import GeometryArray, TriangleStripArray

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "interleaved.py"


def load_example(name: str):
    module_name = f"example_{name}"
    if module_name not in sys.modules:
        spec = importlib.util.spec_from_file_location(module_name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        spec.loader.exec_module(module)
    return sys.modules[module_name]

pytestmark = pytest.mark.gl


def test_the_interleaved_cube_is_the_copied_cube():
    example = load_example("interleaved")
    image = np.asarray(example.render())
    records = example.interleaved_records().reshape(24, 9)
    copied = TriangleStripArray(24, GeometryArray.COORDINATES | GeometryArray.NORMALS | GeometryArray.COLOR_3,
                                [4] * 6)
    copied.setColors(0, records[:, 0:3].ravel().tolist())
    copied.setNormals(0, records[:, 3:6].ravel().tolist())
    copied.setCoordinates(0, records[:, 6:9].ravel().tolist())
    original = example.cube_geometry
    try:
        example.cube_geometry = lambda: copied
        expected = np.asarray(example.render())
    finally:
        example.cube_geometry = original
    assert np.array_equal(image, expected)
    colours = {tuple(c) for c in image.reshape(-1, 3).tolist()} - {(0, 0, 0)}
    assert len(colours) >= 3  # three faces turned towards the eye, each its own lit colour
    assert np.count_nonzero(image.any(axis=2)) > 5000


def test_main_writes_the_png(tmp_path, capsys):
    path = load_example("interleaved").main(out_dir=tmp_path)
    assert path.exists() and capsys.readouterr().out.strip() == str(path)
