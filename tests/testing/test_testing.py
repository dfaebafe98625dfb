"""scenegraph.testing (golden-image comparison) and the pytest plugin's option and fixtures."""

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from scenegraph.testing import assertions as testing
from scenegraph.testing.assertions import assert_image_matches, image_difference

pytest_plugins = ["pytester"]


def gradient(h=16, w=20):
    y, x = np.mgrid[0:h, 0:w]
    return np.stack([x * 10, y * 12, (x + y) * 5], axis=2).astype(np.uint8)


@pytest.fixture
def golden(tmp_path):
    path = tmp_path / "golden" / "grad.png"
    path.parent.mkdir()
    Image.fromarray(gradient()).save(path)
    return path


def test_identical_images_pass_and_report_zero(golden, tmp_path):
    diff = assert_image_matches(gradient(), golden, output_dir=tmp_path / "out", update=False)
    assert diff.mean_abs_error == 0 and diff.differing_pixels == 0 and diff.total_pixels == 320
    assert not (tmp_path / "out").exists()


def test_accepts_pil_images_and_float_arrays(golden, tmp_path):
    assert_image_matches(Image.fromarray(gradient()), golden, output_dir=tmp_path, update=False)
    assert_image_matches(gradient() / 255.0, golden, output_dir=tmp_path, update=False)
    rgba = np.dstack([gradient(), np.full((16, 20), 255, np.uint8)])  # opaque RGBA vs RGB golden
    assert_image_matches(rgba, golden, output_dir=tmp_path, update=False)


def test_tolerance_knob(golden, tmp_path):
    image = gradient().astype(int)
    image[:, :, 1] += 3  # every pixel off by 3 in green
    image = np.clip(image, 0, 255).astype(np.uint8)
    assert_image_matches(image, golden, tolerance=3 / 255, max_fraction=0, output_dir=tmp_path, update=False)
    with pytest.raises(AssertionError, match="differing fraction"):
        assert_image_matches(image, golden, tolerance=2 / 255, max_fraction=0.5, output_dir=tmp_path,
                             update=False)


def test_max_fraction_knob(golden, tmp_path):
    image = gradient()
    image[0, :10] = 255 - image[0, :10]  # 10 of 320 pixels wildly off: 3.125 %
    assert_image_matches(image, golden, max_fraction=10 / 320, output_dir=tmp_path, update=False)
    with pytest.raises(AssertionError, match=r"10 of 320 pixels \(3\.1250 %\)"):
        assert_image_matches(image, golden, max_fraction=9 / 320, output_dir=tmp_path, update=False)


def test_max_mean_error_knob(golden, tmp_path):
    image = gradient()
    image[0, 0] = 255 - image[0, 0]
    mae = image_difference(image, golden_array()).mean_abs_error
    assert mae > 0
    assert_image_matches(image, golden, max_fraction=1, max_mean_error=mae, output_dir=tmp_path, update=False)
    with pytest.raises(AssertionError, match="mean abs error"):
        assert_image_matches(image, golden, max_fraction=1, max_mean_error=mae * 0.99, output_dir=tmp_path,
                             update=False)


def golden_array():
    return gradient()


def test_failure_writes_actual_expected_and_diff(golden, tmp_path):
    image = gradient()
    image[4:8, 4:8] = 0
    out = tmp_path / "failures"
    with pytest.raises(AssertionError) as info:
        assert_image_matches(image, golden, output_dir=out, update=False)
    message = str(info.value)
    assert "mean abs error" in message and str(out) in message and "16 of 320 pixels" in message
    actual = np.asarray(Image.open(out / "grad.actual.png"))
    expected = np.asarray(Image.open(out / "grad.expected.png"))
    diff = np.asarray(Image.open(out / "grad.diff.png"))
    np.testing.assert_array_equal(actual, image)
    np.testing.assert_array_equal(expected, gradient())
    delta = np.abs(image.astype(int) - gradient().astype(int))
    np.testing.assert_array_equal(diff, np.clip(delta * testing.DIFF_AMPLIFY, 0, 255))
    assert diff[0, 0].tolist() == [0, 0, 0]


def test_size_mismatch_is_a_clear_failure(golden, tmp_path):
    with pytest.raises(AssertionError, match="image size 10x16 differs from the golden's 20x16"):
        assert_image_matches(gradient()[:, :10], golden, output_dir=tmp_path, update=False)
    assert (tmp_path / "grad.actual.png").exists() and (tmp_path / "grad.expected.png").exists()
    with pytest.raises(ValueError, match="sizes differ"):
        image_difference(gradient()[:, :10], gradient())


def test_missing_golden_fails_and_says_how_to_write_it(tmp_path):
    with pytest.raises(AssertionError, match="does not exist.*--update-goldens"):
        assert_image_matches(gradient(), tmp_path / "nope.png", output_dir=tmp_path / "out", update=False)
    assert (tmp_path / "out" / "nope.actual.png").exists()


def test_update_rewrites_the_golden_and_passes(golden, tmp_path):
    image = 255 - gradient()
    assert assert_image_matches(image, golden, update=True) is None
    np.testing.assert_array_equal(np.asarray(Image.open(golden)), image)
    new = tmp_path / "new" / "dir" / "fresh.png"
    assert_image_matches(image, new, update=True)
    assert new.exists()


def test_update_from_environment(golden, monkeypatch):
    monkeypatch.setenv("SCENEGRAPH_UPDATE_GOLDENS", "1")
    assert_image_matches(255 - gradient(), golden)
    np.testing.assert_array_equal(np.asarray(Image.open(golden)), 255 - gradient())


def test_image_difference_figures():
    a = np.zeros((2, 2, 3), np.uint8)
    b = a.copy()
    b[0, 0] = (40, 0, 0)
    b[1, 1] = (0, 10, 0)
    diff = image_difference(a, b, tolerance=32 / 255)
    assert diff.mean_abs_error == pytest.approx(50 / 12)
    assert diff.max_abs_error == 40
    assert diff.differing_pixels == 1 and diff.differing_fraction == 0.25
    assert image_difference(a, b, tolerance=0).differing_pixels == 2
    assert image_difference(a[:, :, 0], b[:, :, 0], tolerance=0).differing_pixels == 1  # greyscale


def test_knobs_are_validated(golden):
    with pytest.raises(ValueError):
        image_difference(gradient(), gradient(), tolerance=32)  # a fraction of 255, not a channel value
    with pytest.raises(ValueError):
        assert_image_matches(gradient(), golden, max_fraction=2, update=False)


# -- the plugin -------------------------------------------------------------------
PLUGIN_TESTS = """
import numpy as np

def image(value):
    return np.full((8, 8, 3), value, np.uint8)

def test_flag(update_goldens):
    print("UPDATE", update_goldens)

def test_match(assert_snapshot):
    assert_snapshot(image(VALUE), "flat")

def test_direct(tmp_path_factory):
    from scenegraph.testing import assert_image_matches
    golden = __import__("pathlib").Path(__file__).parent / "data" / "golden" / "direct.png"
    assert_image_matches(image(VALUE), golden)
"""


def write_plugin_tests(pytester, value):
    pytester.makepyfile(test_snap=PLUGIN_TESTS.replace("VALUE", str(value)))


def test_plugin_option_writes_then_compares(pytester):
    write_plugin_tests(pytester, 100)
    result = pytester.runpytest("--update-goldens", "-s")
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["*--update-goldens is on*", "*UPDATE True*"])
    golden = pytester.path / "data" / "golden" / "flat.png"
    assert np.asarray(Image.open(golden)).tolist() == np.full((8, 8, 3), 100).tolist()
    assert (pytester.path / "data" / "golden" / "direct.png").exists()

    result = pytester.runpytest("-s")  # same images: compare and pass
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["*UPDATE False*"])

    write_plugin_tests(pytester, 150)  # now they differ
    result = pytester.runpytest()
    result.assert_outcomes(passed=1, failed=2)
    result.stdout.fnmatch_lines(
        ["*does not match golden*flat.png*", "*wrote flat.actual.png*test_match0/snapshots"]
    )
    basetemp = pytester.path.parent / "basetemp"  # pytester runs the inner pytest with this --basetemp
    failures = list(basetemp.rglob("flat.diff.png"))
    assert failures, "assert_snapshot wrote no diff image under tmp_path"
    assert list(basetemp.rglob("direct.diff.png")), "no failure images for a direct call"
    assert not list((pytester.path / "data").rglob("*.actual.png"))  # never next to the goldens


def test_plugin_golden_dir_ini(pytester):
    pytester.makeini("[pytest]\nscenegraph_golden_dir = goldens\n")
    pytester.makepyfile(
        test_ini="""
import numpy as np
def test_it(assert_snapshot):
    assert_snapshot(np.zeros((4, 4, 3), np.uint8), "black.png")
"""
    )
    pytester.runpytest("--update-goldens").assert_outcomes(passed=1)
    assert (pytester.path / "goldens" / "black.png").exists()


def test_plugin_imports_no_renderer():
    code = (
        "import sys, scenegraph.pytest_plugin, scenegraph.testing, scenegraph.snapshot\n"
        "heavy = ('pyrender', 'OpenGL', 'pyglet', 'trimesh')\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


# -- snapshot() and the offscreen_universe fixture ---------------------------------------------------
JAVA3D = __import__("pathlib").Path(__file__).resolve().parents[1] / "data" / "java3d"


def red_square(image) -> tuple:
    """(top, left, height, width) of the red pixels."""
    rows, cols = np.nonzero((np.asarray(image) == (255, 0, 0)).all(axis=2))
    return rows.min(), cols.min(), rows.max() - rows.min() + 1, cols.max() - cols.min() + 1


@pytest.mark.gl
def test_snapshot_of_a_node_renders_it_and_detaches_it():
    from scenegraph import BranchGroup, ColorCube, snapshot

    cube = ColorCube(0.2)
    image = snapshot(cube)
    assert isinstance(image, Image.Image) and image.size == (256, 256) and image.mode == "RGB"
    assert red_square(image) == (100, 100, 56, 56)  # the front face (see test_snapshot_size_and_depth)
    assert cube.getParent() is None and not cube.isLive()
    BranchGroup().addChild(cube)  # free to be used again


@pytest.mark.gl(renderer="llvmpipe")  # 0 pixels different: llvmpipe's rasteriser, which drew the reference
def test_snapshot_of_a_node_is_java3ds_colorcube_to_the_pixel():
    from scenegraph import ColorCube, snapshot

    image = snapshot(ColorCube(0.2))
    assert image_difference(image, testing.load_image(JAVA3D / "colorcube.png"), 0).differing_pixels == 0


@pytest.mark.gl
def test_snapshot_of_a_branch_group_needs_no_allow_detach(locale):
    from scenegraph import BranchGroup, ColorCube, snapshot

    root = BranchGroup()
    root.addChild(ColorCube(0.2))
    root.compile()
    assert not root.getCapability(BranchGroup.ALLOW_DETACH)
    snapshot(root)
    assert not root.isLive() and root.getLocale() is None
    locale.addBranchGraph(root)  # can go live again


@pytest.mark.gl
def test_snapshot_size_and_depth():
    from scenegraph import ColorCube, snapshot

    image = snapshot(ColorCube(0.2), size=(128, 64))
    assert image.size == (128, 64)
    image, depth = snapshot(ColorCube(0.2), (256, 256), depth=True)
    assert depth.shape == (256, 256) and depth.dtype == np.float32
    assert depth[128, 128] == pytest.approx(1 / np.tan(np.pi / 8) - 0.2, abs=1e-4)  # eye to the front face
    assert depth[0, 0] == 0  # nothing drawn there
    # the front face's edges lie at 100.08 and 155.92 px, about midway between pixel centres, so any
    # conformant rasteriser covers the same 56 x 56 pixels (no llvmpipe-only exactness here)
    assert red_square(image) == (100, 100, 56, 56)


@pytest.mark.gl
def test_snapshot_of_universes(offscreen_universe):
    from scenegraph import BranchGroup, ColorCube, Locale, Transform3D, TransformGroup, Vector3d, ViewPlatform
    from scenegraph import VirtualUniverse, snapshot
    from scenegraph.view import PhysicalBody, PhysicalEnvironment, View

    root = BranchGroup()
    root.addChild(ColorCube(0.2))
    offscreen_universe.addBranchGraph(root)
    assert red_square(snapshot(offscreen_universe)) == (100, 100, 56, 56)

    # A VirtualUniverse whose View has no canvas: one is lent for the frame, then removed.
    universe = VirtualUniverse()
    locale = Locale(universe)
    vp_root, t = BranchGroup(), Transform3D()
    t.set(Vector3d(0, 0, 1 / np.tan(np.pi / 8)))
    vp_trans, vp = TransformGroup(t), ViewPlatform()
    vp_trans.addChild(vp)
    vp_root.addChild(vp_trans)
    view = View()
    view.setPhysicalBody(PhysicalBody())
    view.setPhysicalEnvironment(PhysicalEnvironment())
    view.attachViewPlatform(vp)
    locale.addBranchGraph(vp_root)
    content = BranchGroup()
    content.addChild(ColorCube(0.2))
    locale.addBranchGraph(content)
    assert red_square(snapshot(universe)) == (100, 100, 56, 56)
    assert view.numCanvas3Ds() == 0
    with pytest.raises(ValueError, match="no View"):
        snapshot(VirtualUniverse())


def test_snapshot_refuses_live_nodes_and_non_nodes(make_live):
    from scenegraph import ColorCube, TransformGroup, snapshot

    group = TransformGroup()
    cube = ColorCube()
    group.addChild(cube)
    with pytest.raises(ValueError, match="already part of a scene graph"):
        snapshot(cube)
    make_live(group)
    with pytest.raises(ValueError, match="already part of a scene graph"):
        snapshot(group)
    with pytest.raises(TypeError):
        snapshot("cube")


def test_offscreen_universe_fixture_is_the_reference_set_up(offscreen_universe):
    from scenegraph.testing.snapshot import REFERENCE_SCREEN_PHYSICAL_SIZE

    canvas = offscreen_universe.getCanvas()
    assert canvas.isOffScreen()
    assert (canvas.getWidth(), canvas.getHeight()) == (256, 256)
    screen = canvas.getScreen3D()
    assert tuple(screen.getSize()) == (1280, 1024)
    assert screen.getPhysicalScreenWidth() == pytest.approx(0.361244, abs=1e-6)
    assert screen.getPhysicalScreenHeight() == pytest.approx(0.288996, abs=1e-6)
    physical = (screen.getPhysicalScreenWidth(), screen.getPhysicalScreenHeight())
    assert REFERENCE_SCREEN_PHYSICAL_SIZE == physical
    from scenegraph import Transform3D, Vector3d

    t = Transform3D()
    offscreen_universe.getViewingPlatform().getViewPlatformTransform().getTransform(t)
    v = Vector3d()
    t.get(v)
    assert (v.x, v.y, v.z) == pytest.approx((0, 0, 2.414213562373095))


def test_offscreen_universe_fixture_cleans_up(pytester):
    pytester.makepyfile(
        test_cleanup="""
seen = []
def test_use(offscreen_universe):
    seen.append(offscreen_universe)
    assert offscreen_universe.numLocales() == 1
def test_after():
    (universe,) = seen
    assert universe.numLocales() == 0
    assert universe.getViewer().getView().numCanvas3Ds() == 0
"""
    )
    pytester.runpytest("-p", "no:randomly").assert_outcomes(passed=2)
