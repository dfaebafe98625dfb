"""The type stub (scenegraph/__init__.pyi) is current, complete in both spellings, and usable by mypy."""

import ast
import importlib.util
import inspect
import os
import runpy
import subprocess
import sys
from pathlib import Path

import pytest

import scenegraph
from scenegraph._naming import JavaNames

ROOT = Path(__file__).resolve().parents[2]
STUB = ROOT / "scenegraph" / "__init__.pyi"
USAGE = ROOT / "tests" / "data" / "stub_usage.py"


def test_committed_stub_is_current():
    """The CI check: the stub is what tools/generate_stubs.py writes from today's classes."""
    result = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "generate_stubs.py"), "--check"],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert result.returncode == 0, result.stderr


def test_stub_and_marker_are_shipped():
    assert (ROOT / "scenegraph" / "py.typed").exists()
    pyproject = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    package_data = pyproject.split("[tool.setuptools.package-data]")[1].split("\n[")[0]
    assert '"*.pyi"' in package_data and '"py.typed"' in package_data


def _stub_classes():
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    return {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}


def _stub_members(classes, name):
    """Names a stub class has, its bases' included."""
    node = classes[name]
    names = {item.name for item in node.body if isinstance(item, (ast.FunctionDef, ast.ClassDef))}
    names |= {item.target.id for item in node.body if isinstance(item, ast.AnnAssign)}
    for base in node.bases:
        if isinstance(base, ast.Name) and base.id in classes:
            names |= _stub_members(classes, base.id)
    return names


def test_every_public_method_is_in_the_stub_in_both_spellings():
    classes = _stub_classes()
    missing = []
    for name in scenegraph.__all__:
        cls = getattr(scenegraph, name)
        if not (inspect.isclass(cls) and issubclass(cls, JavaNames)):
            continue
        members = _stub_members(classes, name)
        for attr in dir(cls):
            if not attr.startswith("_") and callable(getattr(cls, attr)) and attr not in members:
                missing.append(f"{name}.{attr}")
    assert not missing, missing[:20]


def test_stub_carries_real_signatures_and_docs():
    body = _stub_classes()["TransformGroup"].body
    methods = {item.name: item for item in body if isinstance(item, ast.FunctionDef)}
    for spelling in ("setTransform", "set_transform"):
        node = methods[spelling]
        assert [arg.arg for arg in node.args.args] == ["self", "t1"]
        assert ast.unparse(node.args.args[1].annotation) == "Transform3D"
        assert ast.unparse(node.returns) == "None"
    assert ast.get_docstring(methods["setTransform"]).startswith("Java3D spelling of :meth:`set_transform`.")


def test_usage_file_runs():
    """tests/data/stub_usage.py is true at run time, not only well-typed."""
    runpy.run_path(str(USAGE), run_name="__main__")


BAD_USAGE = """\
from scenegraph import TransformGroup

tg = TransformGroup()
tg.setTransform("not a transform")
tg.set_transform("not a transform")
tg.noSuchMethod()
tg.transform = 3
"""


NO_MYPY = importlib.util.find_spec("mypy") is None


@pytest.mark.skipif(NO_MYPY, reason="mypy is not installed (it comes with pip install -e .[test])")
def test_mypy_strict_accepts_both_spellings_and_rejects_misuse(tmp_path):
    bad = tmp_path / "bad_usage.py"
    bad.write_text(BAD_USAGE, encoding="utf-8")
    cache = ["--cache-dir", str(tmp_path / "cache")]
    command = [sys.executable, "-m", "mypy", "--strict", *cache, str(USAGE), str(bad)]
    env = {**os.environ, "MYPYPATH": str(ROOT)}  # scenegraph resolves to the stub, as when installed
    result = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, env=env)
    errors = [line for line in result.stdout.splitlines() if ": error:" in line]
    assert not [line for line in errors if "stub_usage.py" in line], result.stdout
    assert [line.split(":")[1] for line in errors if "bad_usage.py" in line] == ["4", "5", "6", "7"], result.stdout
