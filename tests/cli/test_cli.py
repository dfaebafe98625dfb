"""The command line: ``python -m scenegraph snapshot|tree``, and the demo program."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from scenegraph.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
SOLAR = str(ROOT / "examples" / "solar_system.py")


@pytest.mark.gl
def test_snapshot_writes_png_of_requested_size(tmp_path, capsys):
    out = tmp_path / "solar.png"
    assert main(["snapshot", SOLAR, "--size", "320x240", "--out", str(out)]) == 0
    image = np.asarray(Image.open(out))
    assert image.shape == (240, 320, 3)
    assert (image.reshape(-1, 3).max(axis=1) > 0).mean() > 0.02  # something was drawn
    assert str(out) in capsys.readouterr().out


def test_tree_prints_the_live_universe(tmp_path, capsys):
    out = tmp_path / "tree.txt"
    assert main(["tree", SOLAR, "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("VirtualUniverse\n  Locale #0\n    BranchGroup 'scene'")
    assert "Link  [-> moon model]" in text and "shared by 2 Link(s):" in text
    assert "Switch 'earth detail'  [whichChild=0]" in text
    assert out.read_text().startswith("VirtualUniverse")


def test_bad_inputs_give_clear_errors(tmp_path):
    with pytest.raises(SystemExit, match="no such example file"):
        main(["tree", str(tmp_path / "missing.py")])
    empty = tmp_path / "empty.py"
    empty.write_text("x = 1\n")
    with pytest.raises(SystemExit, match="does not define build_scene"):
        main(["snapshot", str(empty)])
    bad = subprocess.run(
        [sys.executable, "-m", "scenegraph", "snapshot", SOLAR, "--size", "big"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "size must look like 256x256" in bad.stderr


@pytest.mark.gl
def test_demo_program_prints_tree_and_writes_png(tmp_path):
    done = subprocess.run(
        [sys.executable, SOLAR], cwd=tmp_path, capture_output=True, text=True, check=True
    )
    assert "VirtualUniverse" in done.stdout
    assert (tmp_path / "out" / "solar_system.png").is_file()
