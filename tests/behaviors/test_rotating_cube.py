"""The rotating cube example (the Java3D tutorial's HelloJava3Dd): its graph, and its frames in time.

A frame rendered at a time of the universe's ManualClock is the same, pixel
for pixel, as the static scene the interpolator's transform describes, and
the same on every run.
"""

import math

import numpy as np
import pytest

from scenegraph import BoundingSphere, BranchGroup, RotationInterpolator, Transform3D, TransformGroup
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas


def load_rotating_cube():
    """Import ``examples/rotating_cube.py`` (the examples folder is not a package)."""
    import importlib.util
    import sys
    from pathlib import Path

    name = "example_rotating_cube"
    if name not in sys.modules:
        path = Path(__file__).resolve().parents[2] / "examples" / "rotating_cube.py"
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[name]
            raise
    return sys.modules[name]


def static_quarter_turn() -> BranchGroup:
    """The example's scene with the spin TransformGroup fixed at rotY(π/2) and no interpolator."""
    from scenegraph import ColorCube

    root = BranchGroup()
    rotate, temp_rotate = Transform3D(), Transform3D()
    rotate.rotX(math.pi / 4.0)
    temp_rotate.rotY(math.pi / 5.0)
    rotate.mul(temp_rotate)
    obj_rotate = TransformGroup(rotate)
    spin = Transform3D()
    spin.rotY(math.pi / 2)
    obj_spin = TransformGroup(spin)
    root.addChild(obj_rotate)
    obj_rotate.addChild(obj_spin)
    obj_spin.addChild(ColorCube(0.4))
    root.compile()
    return root


def render_static(branch, size=(256, 256)):
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(branch)
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return np.asarray(canvas.getOffScreenBuffer().getImage())
    finally:
        universe.cleanup()


def test_rotating_cube_builds_a_compiled_branch_with_the_tutorial_graph():
    scene = load_rotating_cube().build_scene()
    assert scene.isCompiled() and not scene.isLive()
    obj_rotate = scene.getChild(0)
    obj_spin = obj_rotate.getChild(0)
    rotator = obj_spin.getChild(1)
    assert isinstance(rotator, RotationInterpolator) and rotator.getTarget() is obj_spin
    assert obj_spin.getCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    assert rotator.getAlpha().getLoopCount() == -1 and rotator.getAlpha().getIncreasingAlphaDuration() == 4000
    assert isinstance(rotator.getSchedulingBounds(), BoundingSphere)


@pytest.mark.gl
def test_spun_cube_at_1000_ms_equals_a_static_quarter_turn():
    spun = np.asarray(load_rotating_cube().render(1000))
    assert spun.shape == (256, 256, 3) and spun.max() > 0
    assert np.array_equal(spun, render_static(static_quarter_turn()))
    assert not np.array_equal(spun, np.asarray(load_rotating_cube().render(0)))


@pytest.mark.gl
def test_the_same_time_gives_the_same_frame():
    example = load_rotating_cube()
    first, second = np.asarray(example.render(1500)), np.asarray(example.render(1500))
    assert first.tobytes() == second.tobytes()


@pytest.mark.gl
def test_rotating_cube_main_writes_its_png(tmp_path, capsys):
    path = load_rotating_cube().main(tmp_path)
    assert path.exists() and path.name == "rotating_cube.png"
    assert str(path) in capsys.readouterr().out


@pytest.mark.gl(renderer="llvmpipe")  # the golden was rendered on llvmpipe (see tests/examples/test_examples.py)
def test_rotating_cube_at_1000_ms_matches_its_golden(assert_snapshot):
    assert_snapshot(np.asarray(load_rotating_cube().render()), "rotating_cube")
