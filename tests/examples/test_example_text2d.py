"""examples/text2d.py: three Text2D labels, the yellow one turning (unlit, 256x256, ManualClock)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from scenegraph import BranchGroup, RotationInterpolator
from scenegraph.utils.geometry import Text2D

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "text2d.py"
YELLOW, RED, GREEN = (255, 255, 0), (255, 0, 0), (0, 255, 0)


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("example_text2d", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def count(frame, colour):
    return int((frame == colour).all(axis=2).sum())


def walk(node):
    yield node
    for child in getattr(node, "getAllChildren", lambda: [])():
        yield from walk(child)


def test_scene_is_a_compiled_branch_of_three_labels_and_a_rotator(example):
    scene = example.build_scene()
    assert isinstance(scene, BranchGroup) and scene.isCompiled() and not scene.isLive()
    nodes = list(walk(scene))
    labels = sorted(n.getString() for n in nodes if isinstance(n, Text2D))
    assert labels == ["Monospaced, italic", "Rotating Yellow Text", "Serif, plain"]
    assert sum(isinstance(n, RotationInterpolator) for n in nodes) == 1


@pytest.mark.gl
def test_labels_are_drawn_in_their_colours_and_the_yellow_one_turns(example):
    start, eighth, quarter, half = (np.asarray(example.render(t)) for t in (0, 1000, 2000, 4000))
    for frame in (start, eighth, quarter, half):
        assert count(frame, RED) > 40 and count(frame, GREEN) > 40
        assert count(frame[:128], RED) == count(frame[:128], GREEN) == 0  # still labels in the lower half
    assert count(start[:128], YELLOW) > 100
    assert 0 < count(eighth, YELLOW) < count(start, YELLOW)  # turned 45 degrees: foreshortened
    assert count(quarter, YELLOW) == 0  # edge-on at 90 degrees
    assert count(half, YELLOW) == count(start, YELLOW)  # its back (CULL_NONE), mirrored
    np.testing.assert_array_equal(np.asarray(example.render(1000)), eighth)  # same time, same frame


@pytest.mark.gl
def test_main_writes_the_png(example, tmp_path, capsys):
    path = example.main(out_dir=tmp_path)
    assert path == tmp_path / "text2d.png" and path.exists()
    assert capsys.readouterr().out.strip() == str(path)
