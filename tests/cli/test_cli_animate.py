"""``scenegraph animate FILE -o OUT --seconds S --fps F``: an example file's animation to a GIF or PNGs."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from scenegraph.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
CUBE = str(ROOT / "examples" / "rotating_cube.py")


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "scenegraph", "animate", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


@pytest.mark.gl
def test_animate_writes_a_gif_end_to_end(tmp_path):
    done = run(CUBE, "-o", "tmp/out.gif", "--seconds", "0.2", "--fps", "10", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "tmp" / "out.gif"
    assert done.stdout == f"wrote {out.resolve()} (256x256, 0.2 s at 10 fps)\n"
    assert done.stderr == ""  # no progress line: stderr is a pipe, not a terminal
    with Image.open(out) as im:
        assert (im.n_frames, im.size, im.info["duration"], im.info["loop"]) == (2, (256, 256), 100, 0)


@pytest.mark.gl
def test_animate_writes_numbered_pngs_from_start_at_size(tmp_path, capsys):
    assert main(["animate", CUBE, "-o", str(tmp_path / "f" / "%02d.png"), "--seconds", "0.3", "--fps", "10",
                 "--size", "64x48", "--start", "1000"]) == 0
    assert capsys.readouterr().out == f"wrote 3 frames (64x48) to {(tmp_path / 'f').resolve()}\n"
    frames = [np.asarray(Image.open(tmp_path / "f" / f"{k:02d}.png")) for k in range(3)]
    assert frames[0].shape == (48, 64, 3)
    assert not np.array_equal(frames[0], frames[1])


@pytest.mark.parametrize("args, message", [
    (["-o", "out.gif", "--seconds", "0"], "seconds must be a number > 0"),
    (["-o", "out.gif", "--seconds", "1", "--fps", "-2"], "fps must be a number > 0"),
    (["-o", "out.webm", "--seconds", "1"], "cannot tell what to write from 'out.webm'"),
    (["-o", "out.mp4", "--seconds", "1"], "j3dgraph[mp4]"),
])
def test_bad_arguments_are_one_line_and_status_2(tmp_path, capsys, monkeypatch, args, message):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # mp4: as where imageio-ffmpeg is not installed
    monkeypatch.chdir(tmp_path)
    assert main(["animate", CUBE, *args]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("scenegraph animate: ") and message in captured.err
    assert captured.err.count("\n") == 1
    assert list(tmp_path.iterdir()) == []


def test_a_file_without_build_scene_is_one_line_and_status_2(tmp_path):
    (tmp_path / "empty.py").write_text("x = 1\n")
    done = run("empty.py", "-o", "out.gif", "--seconds", "1", cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr == "scenegraph animate: empty.py does not define build_scene()\n"
    missing = run("missing.py", "-o", "out.gif", "--seconds", "1", cwd=tmp_path)
    assert missing.returncode == 2
    assert missing.stderr == "scenegraph animate: no such example file: missing.py\n"
    assert "Traceback" not in done.stderr + missing.stderr
