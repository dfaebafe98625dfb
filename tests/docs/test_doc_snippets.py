"""Every Python snippet of README.md and docs/*.md runs, and every shown output is what the command prints.

The rules (also in docs/testing.md, "Snippets in the docs are tests"):

* Every fenced block opened with ```` ```python ```` (or ``py``, ``python3``)
  is run; blocks fenced with anything else (a bare ```` ``` ````, ``text``,
  ``console``, ``sh``, ``java``) never are.
* Each block runs **on its own**, in a fresh namespace and in a fresh
  temporary working directory (files it writes go there), so a snippet works
  when copied alone: it imports what it uses and builds what it needs.
* Markers are HTML comments (invisible on GitHub) on the line(s) right before
  the opening fence:

  ``<!-- snippet: continue -->``
      the block carries on from the previous Python block of the same file:
      that block (and whatever it continues) runs first, in the same namespace.
  ``<!-- snippet: skip REASON -->``
      the block is not run (a REASON is required: say why, e.g. it opens a
      window).  Use sparingly.
  ``<!-- snippet: output COMMAND -->``
      on a non-Python block: the block is what COMMAND prints (run in a
      temporary directory; ``python`` is this interpreter, paths are the
      repository's).  Its lines up to a line ``...`` must be the first lines of
      the output, its lines after it the last ones.  (A ``gl`` test: the
      command may draw.)

* A block that defines ``test_*`` functions has them called, their arguments
  filled with the pytest fixtures of those names (``offscreen_universe``,
  ``assert_snapshot``, ``tmp_path``, ...), as pytest would run them; golden
  names are looked up in ``tests/data/golden/``.
* A block that draws (it, or a block it continues, mentions ``snapshot(``,
  ``renderOffScreenBuffer``, ``render_off_screen_buffer``, ``offscreen_universe``
  or ``assert_snapshot``) is a ``gl`` test.

A marker that is not followed by a fence, or that is not one of the three, is
itself a failure, so a typo cannot silently drop a snippet.
"""

from __future__ import annotations

import inspect
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
PYTHON_INFO = {"python", "py", "python3"}
GL_WORDS = (
    "snapshot(", "renderOffScreenBuffer", "render_off_screen_buffer", "offscreen_universe", "assert_snapshot",
)

_FENCE = re.compile(r"^(?P<indent> {0,3})(?P<fence>`{3,}|~{3,})(?P<info>[^`]*)$")
_MARKER = re.compile(r"^\s*<!--\s*snippet:\s*(?P<body>.*?)\s*-->\s*$")


@dataclass
class Block:
    path: Path
    line: int  # 1-based line of the opening fence
    info: str
    source: str
    markers: list = field(default_factory=list)  # (kind, argument)
    previous: "Block | None" = None  # the file's previous Python block

    @property
    def rel(self) -> str:
        return self.path.relative_to(ROOT).as_posix()

    @property
    def id(self) -> str:
        return f"{self.rel}:{self.line}"

    @property
    def is_python(self) -> bool:
        return self.info in PYTHON_INFO

    def marker(self, kind: str):
        return next((arg for k, arg in self.markers if k == kind), None)

    @property
    def chain(self) -> list:
        """The blocks to run for this one, in order: what it continues, then itself."""
        chain = [self]
        while chain[0].marker("continue") is not None:
            previous = chain[0].previous
            if previous is None:
                raise AssertionError(f"{chain[0].id}: 'snippet: continue' but no Python block before it")
            chain.insert(0, previous)
        return chain


def _closes(line: str, mark: str) -> bool:
    """Whether ``line`` closes a block opened with ``mark`` (the same character, at least as many)."""
    text = line.strip()
    return len(text) >= len(mark) and set(text) == {mark[0]}


def parse(path: Path) -> tuple[list, list]:
    """The fenced blocks of a Markdown file, and the problems with its markers."""
    lines = path.read_text(encoding="utf-8").splitlines()
    blocks, problems, pending = [], [], []
    previous_python = None
    i = 0
    while i < len(lines):
        marker = _MARKER.match(lines[i])
        if marker:
            body = marker.group("body")
            kind, _, argument = body.partition(" ")
            if kind not in ("continue", "skip", "output"):
                problems.append(f"{path.name}:{i + 1}: unknown marker {body!r} (continue, skip, output)")
            elif kind in ("skip", "output") and not argument.strip():
                what = "reason" if kind == "skip" else "command"
                problems.append(f"{path.name}:{i + 1}: 'snippet: {kind}' needs a {what}")
            pending.append((kind, argument.strip(), i + 1))
            i += 1
            continue
        fence = _FENCE.match(lines[i])
        if not fence:
            if pending and lines[i].strip():
                problems.append(f"{path.name}:{pending[0][2]}: snippet marker not followed by a fenced block")
            if lines[i].strip():
                pending = []
            i += 1
            continue
        mark, info = fence.group("fence"), fence.group("info").strip().split(" ")[0].lower()
        start = i
        body = []
        i += 1
        while i < len(lines) and not _closes(lines[i], mark):
            body.append(lines[i])
            i += 1
        i += 1  # the closing fence
        block = Block(path, start + 1, info, "\n".join(body) + "\n", [(k, a) for k, a, _ in pending])
        pending = []
        if block.is_python:
            block.previous = previous_python
            previous_python = block
        elif block.marker("continue") is not None or block.marker("skip") is not None:
            problems.append(f"{block.id}: continue/skip markers belong on ```python blocks, not {info!r}")
        if block.is_python and block.marker("output") is not None:
            problems.append(f"{block.id}: 'snippet: output' belongs on the block showing the output")
        blocks.append(block)
    if pending:
        problems.append(f"{path.name}:{pending[0][2]}: snippet marker at the end of the file")
    return blocks, problems


ALL = {path: parse(path) for path in DOCS}
PYTHON_BLOCKS = [b for blocks, _ in ALL.values() for b in blocks if b.is_python]
OUTPUT_BLOCKS = [b for blocks, _ in ALL.values() for b in blocks if b.marker("output") is not None]


def _draws(block: Block) -> bool:
    return any(word in b.source for b in block.chain for word in GL_WORDS)


def _params(blocks, draws):
    out = []
    for block in blocks:
        marks = [pytest.mark.gl] if draws(block) else []
        reason = block.marker("skip")
        if reason is not None:
            marks.append(pytest.mark.skip(reason=f"{block.id}: snippet marked skip: {reason}"))
        out.append(pytest.param(block, id=block.id, marks=marks))
    return out


def _run_block(block: Block, namespace: dict, request) -> None:
    """exec the block with its Markdown line numbers (tracebacks point into the .md file), then its tests."""
    before = set(namespace)
    code = compile("\n" * block.line + block.source, str(block.path), "exec")
    exec(code, namespace)
    for name, value in list(namespace.items()):
        if name in before or not name.startswith("test_") or not inspect.isfunction(value):
            continue
        if value.__code__.co_filename != str(block.path):
            continue  # imported, not defined here
        kwargs = {arg: request.getfixturevalue(arg) for arg in inspect.signature(value).parameters}
        value(**kwargs)


@pytest.mark.parametrize("block", _params(PYTHON_BLOCKS, _draws))
def test_python_snippet_runs(block, request, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__snippet__", "__file__": str(block.path)}
    for part in block.chain:
        try:
            _run_block(part, namespace, request)
        except Exception as exc:
            where = part.id if part is block else f"{part.id} (continued by {block.id})"
            raise AssertionError(f"the snippet at {where} fails: {type(exc).__name__}: {exc}") from exc


def _command(text: str) -> list:
    argv = shlex.split(text)
    if argv and argv[0] in ("python", "python3"):
        argv[0] = sys.executable
    return [str(ROOT / a) if not a.startswith("-") and (ROOT / a).exists() else a for a in argv]


@pytest.mark.parametrize("block", _params(OUTPUT_BLOCKS, lambda block: True))  # the command may draw
def test_shown_output_is_what_the_command_prints(block, tmp_path):
    command = _command(block.marker("output"))
    done = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{block.id}: `{block.marker('output')}` failed:\n{done.stderr}"
    printed = done.stdout.splitlines()
    shown = block.source.rstrip("\n").splitlines()
    if "..." in (line.strip() for line in shown):
        cut = [line.strip() for line in shown].index("...")
        head, tail = shown[:cut], shown[cut + 1:]
    else:
        head, tail = shown, []
        assert len(printed) == len(shown), (
            f"{block.id} shows {len(shown)} lines, the command prints {len(printed)}"
        )
    assert printed[: len(head)] == head, f"{block.id}: the lines shown differ from what the command prints"
    if tail:
        assert printed[-len(tail):] == tail, f"{block.id}: the last lines shown differ from what it prints"


def test_markers_are_well_formed():
    problems = [p for _, found in ALL.values() for p in found]
    assert not problems, "\n".join(problems)


def test_the_docs_have_snippets_to_run():
    # A parser that found nothing would make every test above vacuous.
    assert len(PYTHON_BLOCKS) >= 5 and any(b.rel == "README.md" for b in PYTHON_BLOCKS)
    assert any(b.rel == "README.md" for b in OUTPUT_BLOCKS)
