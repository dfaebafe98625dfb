"""scenegraph.testing.animate: animations rendered at fixed ManualClock times, and frame assertions."""

import io
import sys
import types
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from scenegraph.cli.main import load_example
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.testing import assert_frame_matches, render_animation, render_frame
from scenegraph.testing.animate import MP4_EXTRA_HINT, animation_times

ROOT = Path(__file__).resolve().parents[2]
CUBE = load_example(str(ROOT / "examples" / "rotating_cube.py"))


def canvas_frames(times, size=(64, 64)):
    """The frames ``Canvas3D.render(time=t)`` draws of the rotating cube in a SimpleUniverse of its own."""
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(CUBE.build_scene())
        return [canvas.render(time=t).copy() for t in times]
    finally:
        universe.cleanup()


def gif_frames(path):
    with Image.open(path) as im:
        frames, durations = [], []
        for k in range(im.n_frames):
            im.seek(k)
            frames.append(np.asarray(im.convert("RGB")))
            durations.append(im.info["duration"])
        return frames, durations, im.info.get("loop")


def test_frame_times_follow_seconds_fps_and_start():
    assert animation_times(0.2, 10) == [0.0, 100.0]
    assert animation_times(1, 4, start_ms=500) == [500.0, 750.0, 1000.0, 1250.0]
    assert len(animation_times(5, 25)) == 125


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"seconds": 0, "fps": 25}, "seconds must be a number > 0"),
        ({"seconds": 1, "fps": -5}, "fps must be a number > 0"),
        ({"seconds": 1, "fps": float("nan")}, "fps must be a number > 0"),
        ({"seconds": 0.01, "fps": 10}, "less than one frame"),
        ({"seconds": 1, "fps": 10, "start_ms": -1}, "start_ms must be a finite time >= 0"),
    ],
)
def test_bad_numbers_are_refused_before_anything_is_drawn(tmp_path, kwargs, message):
    with pytest.raises(ValueError, match=message):
        render_animation(CUBE.build_scene(), tmp_path / "a.gif", **kwargs)
    assert not (tmp_path / "a.gif").exists()


@pytest.mark.parametrize("name", ["a.avi", "frames/%d.jpg", "frames/{frame}.gif"])
def test_an_output_it_cannot_tell_is_refused_naming_the_path(tmp_path, name):
    with pytest.raises(ValueError, match="render_animation: .*" + Path(name).suffix):
        render_animation(CUBE.build_scene(), tmp_path / name, seconds=0.2, fps=10)
    assert list(tmp_path.iterdir()) == []


def test_mp4_without_imageio_ffmpeg_names_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import fails, installed or not
    with pytest.raises(ImportError, match="imageio-ffmpeg") as info:
        render_animation(CUBE.build_scene(), tmp_path / "cube.mp4", seconds=0.2, fps=10)
    assert MP4_EXTRA_HINT in str(info.value) and "j3dgraph[mp4]" in str(info.value)
    assert not (tmp_path / "cube.mp4").exists()


@pytest.mark.gl
def test_gif_has_one_frame_per_tick_with_the_frame_duration_and_loops(tmp_path):
    written = render_animation(CUBE.build_scene(), tmp_path / "cube.gif", seconds=0.5, fps=10, size=(64, 48))
    assert written == [tmp_path / "cube.gif"]
    frames, durations, loop = gif_frames(written[0])
    assert len(frames) == 5
    assert durations == [100] * 5
    assert loop == 0  # forever
    assert frames[0].shape == (48, 64, 3)
    for a, b in zip(frames, frames[1:]):
        assert np.abs(a.astype(int) - b.astype(int)).mean() > 1.0  # the cube turned between frames


@pytest.mark.gl
@pytest.mark.parametrize("pattern, names", [
    ("frames", ["frame_0000.png", "frame_0001.png", "frame_0002.png"]),
    ("frames/%03d.png", ["000.png", "001.png", "002.png"]),
    ("frames/cube-{frame:02d}.png", ["cube-00.png", "cube-01.png", "cube-02.png"]),
])
def test_numbered_pngs_are_the_frames_canvas_render_draws_at_those_times(tmp_path, pattern, names):
    written = render_animation(CUBE.build_scene(), tmp_path / pattern, seconds=0.3, fps=10, size=(64, 64),
                               start_ms=1000)
    assert [p.name for p in written] == names
    assert all(p.parent == tmp_path / "frames" for p in written)
    expected = canvas_frames([1000.0, 1100.0, 1200.0])
    pngs = [np.asarray(Image.open(p)) for p in written]
    for png, frame in zip(pngs, expected):
        assert np.array_equal(png, frame)
    assert not np.array_equal(pngs[0], pngs[2])


@pytest.mark.gl
def test_the_same_call_writes_the_same_frames(tmp_path):
    a = render_animation(CUBE.build_scene(), tmp_path / "a", seconds=0.2, fps=5, size=(48, 48))
    b = render_animation(CUBE.build_scene(), tmp_path / "b", seconds=0.2, fps=5, size=(48, 48))
    assert [Image.open(p).tobytes() for p in a] == [Image.open(p).tobytes() for p in b]


@pytest.mark.gl
def test_a_universe_renders_through_its_canvas_and_its_clock_cannot_go_back(tmp_path):
    canvas = offscreen_canvas((40, 30))
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(CUBE.build_scene())
        written = render_animation(universe, tmp_path / "u.gif", seconds=0.2, fps=10, start_ms=500)
        frames, _, _ = gif_frames(written[0])
        assert len(frames) == 2 and frames[0].shape == (30, 40, 3)  # the universe's own canvas size
        assert universe.get_clock().current_time_millis() == 600.0
        with pytest.raises(ValueError, match="already shows 600 ms and cannot go back to 0 ms"):
            render_animation(universe, tmp_path / "again.gif", seconds=0.2, fps=10)
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_a_detached_node_is_detached_again_and_can_be_reused(tmp_path):
    scene = CUBE.build_scene()
    render_animation(scene, tmp_path / "one", seconds=0.1, fps=10, size=(32, 32))
    assert not scene.is_live()
    render_animation(scene, tmp_path / "two", seconds=0.1, fps=10, size=(32, 32))
    assert (tmp_path / "two" / "frame_0000.png").is_file()


class FakeTerminal(io.StringIO):
    def isatty(self):
        return True


@pytest.mark.gl
def test_progress_goes_to_a_terminal_stderr_only(tmp_path, monkeypatch, capsys):
    render_animation(CUBE.build_scene(), tmp_path / "quiet.gif", seconds=0.2, fps=10, size=(32, 32))
    assert capsys.readouterr() == ("", "")  # captured stderr is no terminal: silent
    terminal = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    render_animation(CUBE.build_scene(), tmp_path / "tty.gif", seconds=0.2, fps=10, size=(32, 32))
    assert terminal.getvalue() == "\ranimate: frame 1/2\ranimate: frame 2/2\n"
    silenced = FakeTerminal()
    monkeypatch.setattr(sys, "stderr", silenced)
    render_animation(CUBE.build_scene(), tmp_path / "off.gif", seconds=0.2, fps=10, progress=False)
    assert silenced.getvalue() == ""
    monkeypatch.undo()
    render_animation(CUBE.build_scene(), tmp_path / "on.gif", seconds=0.2, fps=10, progress=True)
    assert capsys.readouterr().err.endswith("animate: frame 2/2\n")


@pytest.mark.gl
def test_mp4_streams_every_frame_to_imageio_ffmpeg(tmp_path, monkeypatch):
    calls = {}

    def write_frames(path, size, fps, macro_block_size):  # the imageio_ffmpeg.write_frames generator protocol
        calls.update(path=path, size=size, fps=fps, macro_block_size=macro_block_size, frames=[])
        try:  # seeded with send(None), which runs it to the first yield; then each send() is a frame
            while True:
                calls["frames"].append((yield))
        except GeneratorExit:
            calls["closed"] = True

    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", types.SimpleNamespace(write_frames=write_frames))
    out = tmp_path / "cube.mp4"
    assert render_animation(CUBE.build_scene(), out, seconds=0.3, fps=10, size=(40, 30)) == [out]
    assert calls["path"] == str(out) and calls["size"] == (40, 30) and calls["fps"] == 10.0
    assert len(calls["frames"]) == 3 and all(len(f) == 40 * 30 * 3 for f in calls["frames"])
    assert calls["closed"]


@pytest.mark.gl
def test_render_frame_is_canvas_render_at_that_time():
    frame = render_frame(CUBE.build_scene(), 1500, (64, 64))
    assert np.array_equal(np.asarray(frame), canvas_frames([1500])[0])


@pytest.mark.gl
def test_assert_frame_matches_its_own_time_and_fails_on_another(tmp_path):
    golden = tmp_path / "cube_1000.png"
    Image.fromarray(canvas_frames([1000.0])[0]).save(golden)
    diff = assert_frame_matches(CUBE.build_scene(), 1000, golden, (64, 64), update=False)
    assert diff.differing_pixels == 0
    with pytest.raises(AssertionError, match="does not match golden"):
        assert_frame_matches(CUBE.build_scene(), 1500, golden, (64, 64), update=False,
                             output_dir=tmp_path / "out")
    assert (tmp_path / "out" / "cube_1000.diff.png").is_file()


@pytest.mark.gl
def test_assert_frame_fixture_writes_then_compares_goldens(tmp_path, assert_frame):
    golden = tmp_path / "golden" / "cube_250.png"
    assert assert_frame(CUBE.build_scene(), 250, golden, (48, 48), update=True) is None  # as --update-goldens
    assert golden.is_file()
    assert assert_frame(CUBE.build_scene(), 250, golden, (48, 48)).differing_pixels == 0
    with pytest.raises(AssertionError, match="does not match golden"):
        assert_frame(CUBE.build_scene(), 2250, golden, (48, 48))


@pytest.mark.gl
def test_mp4_through_the_real_ffmpeg_decodes_to_the_frames(tmp_path):
    """The real imageio-ffmpeg (in the test extra): the file decodes to as many frames, of the size given,
    each close to the frame drawn (H.264 is lossy: compared by mean error, not pixel for pixel)."""
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    out = tmp_path / "cube.mp4"
    assert render_animation(CUBE.build_scene(), out, seconds=0.5, fps=10, size=(64, 48), progress=False) == [out]
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = reader.__next__()
    assert tuple(meta["size"]) == (64, 48) and meta["fps"] == pytest.approx(10.0)
    decoded = [np.frombuffer(f, np.uint8).reshape(48, 64, 3) for f in reader]
    drawn = [np.asarray(render_frame(CUBE.build_scene(), t, (64, 48))) for t in (0.0, 100.0, 200.0, 300.0, 400.0)]
    assert len(decoded) == len(drawn) == 5
    for got, want in zip(decoded, drawn):
        assert np.abs(got.astype(int) - want.astype(int)).mean() < 6.0
    assert np.abs(decoded[0].astype(int) - drawn[4].astype(int)).mean() > np.abs(
        decoded[4].astype(int) - drawn[4].astype(int)).mean()  # the frames are in order, not all alike
