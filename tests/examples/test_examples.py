"""Every example is a program and a test subject: it imports, builds, renders, and matches its golden.

Each example in ``examples/`` is imported from its file, its ``build_scene()``
is checked (a compiled BranchGroup, not live), a frame is rendered through
the example's own Java-style path (``render()``: Canvas3D(config, True),
SimpleUniverse or a hand-built view branch, renderOffScreenBuffer,
waitForOffScreenRendering, getOffScreenBuffer().getImage()), checked not to
be blank, and compared with ``tests/data/golden/<example>.png``.

These goldens were produced by this project's own renderer, so they are a
*regression* check (the picture did not change), not a *fidelity* check (the
picture is what Java3D draws): that is ``tests/fidelity/test_fidelity.py``, against
images rendered by the real Java3D.  Rewrite them with
``pytest --update-goldens`` after an intended change, and look at them first.

The goldens were rendered on Mesa llvmpipe and are compared with a small
tolerance (2 levels, 0.3 % of the pixels), which another rasteriser's edge
rules may exceed, and the exact pixel counts of
``test_hello_universe_front_face_is_exactly_122_px_square`` are llvmpipe's
edge coverage too.  Those tests carry
``@pytest.mark.gl(renderer="llvmpipe")``: the plugin checks the GL renderer
string and skips them, with the reason, elsewhere.  The rest (not blank,
frames equal to each other, the colours drawn) hold on any conformant
OpenGL.
"""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from scenegraph import BranchGroup, snapshot
from scenegraph.testing.assertions import image_difference, load_image

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
JAVA3D = Path(__file__).resolve().parents[1] / "data" / "java3d"
RENDERED = ["hello_view_branch", "hello_universe", "transform", "multiple", "rotating_cube"]


def load_example(name: str):
    """Import ``examples/<name>.py`` as a module (the folder is not a package)."""
    module_name = f"example_{name}"
    if module_name in sys.modules:
        return sys.modules[module_name]
    spec = importlib.util.spec_from_file_location(module_name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def frames():
    """One frame per example, rendered through its own ``render()``."""
    return {name: np.asarray(load_example(name).render()) for name in RENDERED}


def test_every_example_file_is_covered():
    files = {p.stem for p in EXAMPLES.glob("*.py") if not p.stem.startswith("_")}
    assert set(RENDERED) <= files
    for name in sorted(files):
        module = load_example(name)
        assert callable(module.build_scene) and callable(module.main), name
        assert module.__doc__, name


@pytest.mark.parametrize("name", RENDERED)
def test_build_scene_is_a_compiled_branch(name):
    scene = load_example(name).build_scene()
    assert isinstance(scene, BranchGroup)
    assert scene.isCompiled() and not scene.isLive()


@pytest.mark.gl
@pytest.mark.parametrize("name", RENDERED)
def test_frame_is_not_blank(name, frames):
    frame = frames[name]
    assert frame.shape == (256, 256, 3) and frame.dtype == np.uint8
    colours = np.unique(frame.reshape(-1, 3), axis=0)
    assert len(colours) >= 2, f"{name}: the frame has one colour"
    assert np.count_nonzero(frame.any(axis=2)) > 1000, f"{name}: almost nothing was drawn"


@pytest.mark.gl(renderer="llvmpipe")  # goldens rendered on llvmpipe, small tolerance: its edge rules
@pytest.mark.parametrize("name", RENDERED)
def test_frame_matches_its_golden(name, frames, assert_snapshot):
    assert_snapshot(frames[name], name)


@pytest.mark.gl
@pytest.mark.parametrize("name", RENDERED)
def test_main_writes_the_png_and_prints_its_path(name, tmp_path, capsys, frames):
    path = load_example(name).main(out_dir=tmp_path / "out")
    assert path == tmp_path / "out" / f"{name}.png"
    assert capsys.readouterr().out.strip() == str(path)
    np.testing.assert_array_equal(load_image(path), frames[name])


@pytest.mark.gl
@pytest.mark.parametrize("name", ["hello_universe", "transform", "multiple"])
def test_snapshot_of_the_scene_gives_the_same_frame(name, frames):
    """scenegraph.snapshot builds the examples' SimpleUniverse (reference Screen3D, nominal view)."""
    np.testing.assert_array_equal(np.asarray(snapshot(load_example(name).build_scene())), frames[name])


@pytest.mark.gl
def test_hello_universe_shows_only_the_red_front_face(frames):
    frame = frames["hello_universe"]
    assert set(map(tuple, np.unique(frame.reshape(-1, 3), axis=0))) == {(0, 0, 0), (255, 0, 0)}
    red = (frame == (255, 0, 0)).all(axis=2)
    assert abs(int(red.sum()) - 122 * 122) <= 4 * 123  # about 122.7 px a side, give or take an edge pixel


# exact edge coverage: llvmpipe's rasteriser (the face's edges pass 0.13 px from pixel centres)
@pytest.mark.gl(renderer="llvmpipe")
def test_hello_universe_front_face_is_exactly_122_px_square(frames):
    red = (frames["hello_universe"] == (255, 0, 0)).all(axis=2)
    rows, cols = np.nonzero(red)
    # ColorCube(0.4): front face at z = 0.4, eye at 2.414: 0.8 * 2.414/2.014 * 128 px = 122.7 px wide
    assert rows.max() - rows.min() + 1 == 122 and cols.max() - cols.min() + 1 == 122
    assert red.sum() == 122 * 122


@pytest.mark.gl
def test_hand_built_view_branch_equals_simple_universe(frames):
    """HelloViewBranch (its View built by hand) draws what SimpleUniverse + ColorCube(0.2) does."""
    hello = load_example("hello_view_branch")
    from scenegraph.utils.geometry import ColorCube

    np.testing.assert_array_equal(frames["hello_view_branch"], np.asarray(snapshot(ColorCube(0.2))))
    # ... which is Java3D's own colorcube.png (within the fidelity test's tolerance)
    diff = image_difference(frames["hello_view_branch"], load_image(JAVA3D / "colorcube.png"), 32 / 255)
    assert diff.mean_abs_error <= 0.5 and diff.differing_fraction <= 0.005, diff.summary()
    universe, canvas = hello.build_universe()
    try:
        assert canvas.getView().getViewPlatform().isLive()
        np.testing.assert_array_equal(np.asarray(snapshot(universe)), frames["hello_view_branch"])
    finally:
        universe.removeAllLocales()


@pytest.mark.gl
def test_multiple_as_two_branch_graphs_equals_one_root(frames):
    multiple = load_example("multiple")
    branches = multiple.build_branches()
    assert len(branches) == 2 and all(b.isCompiled() for b in branches)
    np.testing.assert_array_equal(np.asarray(multiple.render(two_branches=False)), frames["multiple"])
