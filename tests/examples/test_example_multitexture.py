"""examples/multitexture.py: the two units multiply: the picture is the checker-only picture times the
light-map-only picture (MODULATE over a white base), pixel by pixel, within rounding."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "multitexture.py"
pytestmark = pytest.mark.gl


def example():
    name = "example_multitexture"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


def test_the_light_map_modulates_the_checker():
    module = example()
    both = np.asarray(module.render()).astype(float)
    white = np.full((64, 64, 3), 255, np.uint8)
    original_checker, original_light = module.checker, module.light_map
    try:
        module.light_map = lambda size=64: white  # unit 1 multiplies by 1
        checker_only = np.asarray(module.render()).astype(float)
        module.light_map, module.checker = original_light, (lambda size=64, squares=8: white)
        light_only = np.asarray(module.render()).astype(float)
    finally:
        module.checker, module.light_map = original_checker, original_light
    inside = checker_only.sum(axis=2) > 0
    expected = checker_only * light_only / 255.0
    assert inside.sum() > 20000
    assert np.abs(both - expected)[inside].max() <= 2.0
    assert both[128, 128].sum() > 2.5 * both[40, 40].sum()  # the spot: bright centre, dark corners


def test_main_writes_the_png(tmp_path, capsys):
    path = example().main(out_dir=tmp_path)
    assert path.exists() and capsys.readouterr().out.strip() == str(path)
