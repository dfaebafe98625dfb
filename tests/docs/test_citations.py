"""Docs and docstrings cite what a reader of this repository can open.

Facts taken from Java3D are cited by Java3D class and method (``SpotLightRetained.initSpreadAngle``), or
written where they are used; documents that live outside the repository (the team's reference notes, their
section numbers, paths under a sibling ``shared/`` folder) are not cited.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
OUTSIDE = re.compile(r"FACTS(\.md)?\s*§|FACTS\.md|\bshared/(java3d|design|models|hooks)\b|RENDERING-NOTES|STYLE\.md")
FOLDERS = ("scenegraph", "docs", "examples", "benchmarks", "tools", "tests")


def _files():
    yield ROOT / "README.md"
    for folder in FOLDERS:
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix in (".py", ".md", ".java", ".sh", ".txt") and path.name != Path(__file__).name:
                yield path


@pytest.mark.parametrize("path", list(_files()), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_citation_of_documents_outside_the_repository(path):
    bad = [f"{path.relative_to(ROOT)}:{n}: {line.strip()}"
           for n, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1)
           if OUTSIDE.search(line)]
    assert not bad, "cite Java3D classes/methods or the repository's own files instead:\n" + "\n".join(bad)
