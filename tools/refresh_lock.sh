#!/usr/bin/env bash
# Refresh constraints/lock.txt (and constraints/pyopengl-3.1.txt) from the newest releases pyproject.toml allows.
# The lock is written only when the whole suite passes on those versions.  Run: make lock
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$PYTHON" -m venv "$work/venv"
py="$work/venv/bin/python"
"$py" -m pip install --quiet --disable-pip-version-check --upgrade pip
"$py" -m pip install --quiet '.[test]'
"$py" -m pip install --quiet --no-deps --target "$work/venv/pyopengl-3.1" 'PyOpenGL>=3.1.9,<4'
alt=$("$py" -c "import sys; sys.path.insert(0, '$work/venv/pyopengl-3.1'); import OpenGL; print(OpenGL.__version__)")
# The installed wheel is tested (pytest from the venv's bin: the checkout is not on sys.path).
SCENEGRAPH_REQUIRE_GL=1 "$work/venv/bin/pytest" -q -p no:cacheprovider
{
  echo "# The lock: exact versions that pass the suite (make demo / make test install these)."
  echo "# Written by 'make lock' (tools/refresh_lock.sh) on $(date -u +%Y-%m-%d) with $("$py" -V); do not edit by hand."
  "$py" -m pip freeze --all --exclude-editable | grep -v -i '^j3dgraph' | grep -v '^setuptools=='
} > constraints/lock.txt
{
  echo "# The other PyOpenGL line, installed beside the venv for tests/backend/test_platform.py (written by 'make lock')."
  echo "PyOpenGL==$alt"
} > constraints/pyopengl-3.1.txt
echo "lock written: constraints/lock.txt ($(grep -vc '^#' constraints/lock.txt) packages), PyOpenGL 3.1 line: $alt"
