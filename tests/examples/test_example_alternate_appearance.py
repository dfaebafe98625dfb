"""examples/alternate_appearance.py: which spheres the two AlternateAppearances repaint."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "alternate_appearance.py"
pytestmark = pytest.mark.gl


def example():
    name = "example_alternate_appearance"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


def test_the_bounded_one_paints_the_top_left_sphere_and_the_scoped_one_the_bottom_row():
    image = np.asarray(example().render()).astype(int)
    size = image.shape[0]
    step = example().SPACING / 2.0 * size  # 0.5 world units: a quarter of the window's 2 units

    def colour(col, row):  # the centre pixel of the sphere at grid (col, row), row 0 at the top
        x = int(size / 2 + (col - 1) * step)
        y = int(size / 2 + (row - 1) * step)
        return image[y, x]

    red, blue = colour(0, 0), [colour(c, 2) for c in range(3)]
    greys = [colour(c, r) for r in range(2) for c in range(3) if (c, r) != (0, 0)]
    assert red[0] > 2 * red[1] and red[0] > 2 * red[2]
    assert all(b[2] > 2 * b[0] for b in blue)
    assert all(abs(g[0] - g[1]) < 12 and abs(g[1] - g[2]) < 12 and g[0] > 60 for g in greys)


def test_main_writes_the_png(tmp_path, capsys):
    path = example().main(out_dir=tmp_path)
    assert path.exists() and capsys.readouterr().out.strip() == str(path)
