"""The command line into a pipe that closes early (``scenegraph tree FILE | head``): a quiet exit."""

import io
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from scenegraph.cli.main import EXIT_BROKEN_PIPE, main

ROOT = Path(__file__).resolve().parents[2]
SOLAR = ROOT / "examples" / "solar_system.py"

# 3,000 named TransformGroups print as ~200 KB: more than a pipe buffer (64 KB on Linux) and more than
# `head` reads before it exits, so the writer always meets a closed pipe.
BIG_SCENE = '''
from scenegraph import BranchGroup, TransformGroup

def build_scene():
    root = BranchGroup()
    for i in range(3000):
        tg = TransformGroup()
        tg.set_name(f"node {i}")
        root.add_child(tg)
    return root
'''


def _tree_into_head(example: Path, *extra: str, lines: int = 2):
    """Run ``python -m scenegraph tree EXAMPLE | head -n LINES``; (status, head's output, our stderr)."""
    if shutil.which("head") is None:
        pytest.skip("no `head` command on this machine")
    tree = subprocess.Popen(
        [sys.executable, "-m", "scenegraph", "tree", str(example), *extra],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    head = subprocess.Popen(["head", "-n", str(lines)], stdin=tree.stdout, stdout=subprocess.PIPE)
    tree.stdout.close()  # only `head` holds the read end now: when it exits, the pipe is closed
    shown, _ = head.communicate(timeout=60)
    errors = tree.stderr.read().decode()
    tree.stderr.close()
    return tree.wait(timeout=60), shown.decode(), errors


def test_big_tree_into_head_exits_quietly_with_sigpipe_status(tmp_path):
    example = tmp_path / "big.py"
    example.write_text(BIG_SCENE)
    status, shown, errors = _tree_into_head(example)
    assert shown == "VirtualUniverse\n  Locale #0\n"
    assert errors == ""  # no traceback, no "Exception ignored ... BrokenPipeError" at exit
    assert status == EXIT_BROKEN_PIPE == 141


def test_demo_tree_into_head_exits_quietly(tmp_path):
    # The demo tree (2 KB) fits in the pipe buffer: whether the write meets the closed pipe depends on
    # timing, so either status is right -- but never a traceback.
    status, shown, errors = _tree_into_head(SOLAR)
    assert shown == "VirtualUniverse\n  Locale #0\n"
    assert errors == ""
    assert status in (0, EXIT_BROKEN_PIPE)


def test_out_file_is_complete_even_when_the_pipe_closes(tmp_path):
    example = tmp_path / "big.py"
    example.write_text(BIG_SCENE)
    out = tmp_path / "tree.txt"
    status, _, errors = _tree_into_head(example, "--out", str(out), lines=1)
    assert status == EXIT_BROKEN_PIPE and errors == ""
    text = out.read_text()
    assert text.startswith("VirtualUniverse\n") and "TransformGroup 'node 2999'" in text


class _ClosedPipe(io.StringIO):
    def write(self, text):
        raise BrokenPipeError(32, "Broken pipe")


def test_main_in_process_returns_the_sigpipe_status(tmp_path, monkeypatch):
    # A stdout without a file descriptor (as here) is left in place; main() still returns, never raises.
    monkeypatch.setattr(sys, "stdout", _ClosedPipe())
    assert main(["tree", str(SOLAR), "--no-bounds"]) == EXIT_BROKEN_PIPE
