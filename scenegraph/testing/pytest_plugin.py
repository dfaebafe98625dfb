"""pytest plugin for scenegraph: golden images and an off-screen universe.

Registered through the ``pytest11`` entry point ``scenegraph`` (see
``pyproject.toml``), so it is active wherever the package is installed; turn
it off with ``pytest -p no:scenegraph``.

Command-line option
    ``--update-goldens``: (re)write every golden image a test compares with,
    instead of comparing (through :func:`scenegraph.testing.assert_image_matches`,
    called directly or through the ``assert_snapshot`` fixture).

ini option
    ``scenegraph_golden_dir``: folder (relative to the rootdir) where
    ``assert_snapshot`` looks up golden *names*; default: ``data/golden`` next
    to the test file.

Marker ``gl``
    ``@pytest.mark.gl`` marks a test that needs an OpenGL context (it renders,
    or reads GL state).  Where no context can be made (no EGL/OSMesa library,
    a broken driver) the test is skipped, with the reason; with the
    environment variable ``SCENEGRAPH_REQUIRE_GL=1`` (set by the project's CI)
    that skip is a failure instead, so a CI machine that lost its GL cannot
    pass by skipping.  ``@pytest.mark.gl(renderer="llvmpipe")`` also skips
    unless the GL renderer string contains ``llvmpipe``: use it for
    pixel-exact expectations that hold only on Mesa's llvmpipe rasteriser
    (a renderer mismatch is always a skip, never a failure).

Fixtures
    ``update_goldens``
        bool, whether ``--update-goldens`` is on.
    ``assert_snapshot(image, golden, **knobs)``
        :func:`~scenegraph.testing.assert_image_matches` with the option
        applied and failure images written under the test's ``tmp_path``
        (``tmp_path / "snapshots"``).  ``golden`` is a name (``"cube"`` or
        ``"cube.png"``, looked up in the golden folder) or a path (relative
        ones are relative to the test file's folder).  Knobs: ``tolerance``,
        ``max_fraction``, ``max_mean_error``.
    ``assert_frame(scene, time_ms, golden, size=(256, 256), **knobs)``
        the same for the frame of an animated scene at clock time ``time_ms``
        (ms), through :func:`~scenegraph.testing.assert_frame_matches`.
    ``offscreen_universe``
        a :class:`~scenegraph.simple_universe.SimpleUniverse` whose canvas is an
        off-screen 256x256 Canvas3D (its Screen3D sized like the Java3D
        reference set-up: 1280x1024 px, 0.361244 m x 0.288996 m), with the
        nominal viewing transform set; cleaned up after the test.

This module imports neither pyrender nor OpenGL: the universe fixture imports
the view classes only when a test uses it, and rendering loads the backend.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from . import animate
from . import assertions as testing
from .snapshot import offscreen_universe as make_offscreen_universe

_STATE_KEY = pytest.StashKey[dict]()
_GL_PROBE: dict = {}  # "reason" (None: a context can be made) and "info", computed at the first gl test


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("scenegraph", "scenegraph golden images")
    group.addoption(
        "--update-goldens",
        action="store_true",
        default=False,
        dest="update_goldens",
        help="rewrite golden images with what the tests render, instead of comparing",
    )
    parser.addini(
        "scenegraph_golden_dir",
        "folder (relative to the rootdir) where assert_snapshot finds golden names; "
        "default: data/golden next to the test file",
        default="",
    )


def pytest_configure(config: pytest.Config) -> None:
    cache: dict = {}

    def output_root() -> Path:
        if "dir" not in cache:
            factory = getattr(config, "_tmp_path_factory", None)
            if factory is not None:
                cache["dir"] = factory.mktemp("snapshot-failures", numbered=True)
            else:  # tmpdir plugin disabled
                import tempfile

                cache["dir"] = Path(tempfile.mkdtemp(prefix="snapshot-failures-"))
        return cache["dir"]

    state = {"update": bool(config.getoption("update_goldens", False)), "output_root": output_root}
    config.stash[_STATE_KEY] = state
    testing._plugin_states.append(state)
    config.addinivalue_line(
        "markers",
        "gl(renderer=None): needs an OpenGL context; skipped where none can be made (SCENEGRAPH_REQUIRE_GL=1: "
        "fails instead); renderer='llvmpipe': also skipped unless the GL renderer string contains it",
    )


def _gl_probe() -> dict:
    if not _GL_PROBE:
        from ..backend import gl_info, gl_unavailable_reason  # lazy: the backend loads pyrender and OpenGL

        _GL_PROBE["reason"] = gl_unavailable_reason()
        _GL_PROBE["info"] = gl_info() if _GL_PROBE["reason"] is None else {}
    return _GL_PROBE


def pytest_runtest_setup(item: pytest.Item) -> None:
    marker = item.get_closest_marker("gl")
    if marker is None:
        return
    probe = _gl_probe()
    if probe["reason"] is not None:
        if os.environ.get("SCENEGRAPH_REQUIRE_GL", "").strip() not in ("", "0"):
            pytest.fail(f"SCENEGRAPH_REQUIRE_GL is set and {probe['reason']}", pytrace=False)
        pytest.skip(probe["reason"])
    wanted = marker.kwargs.get("renderer")
    renderer = probe["info"].get("renderer", "?")
    if wanted and wanted.lower() not in renderer.lower():
        pytest.skip(f"expected to hold only on a {wanted} GL renderer; this one is {renderer!r}")


def pytest_unconfigure(config: pytest.Config) -> None:
    state = config.stash.get(_STATE_KEY, None)
    if state is not None and state in testing._plugin_states:
        testing._plugin_states.remove(state)


def pytest_report_header(config: pytest.Config) -> list[str]:
    lines = []
    if os.environ.get("SCENEGRAPH_REQUIRE_GL", "").strip() not in ("", "0"):
        lines.append("scenegraph: SCENEGRAPH_REQUIRE_GL is set: gl tests fail where no GL context can be made")
    if config.getoption("update_goldens", False):
        lines.append("scenegraph: --update-goldens is on: golden images are rewritten, not compared")
    return lines


def _golden_path(request: pytest.FixtureRequest, golden) -> Path:
    path = Path(golden)
    if path.suffix == "":
        path = path.with_name(path.name + ".png")
    if path.is_absolute():
        return path
    if len(path.parts) > 1:
        return Path(request.path).parent / path
    base = request.config.getini("scenegraph_golden_dir")
    folder = request.config.rootpath / base if base else Path(request.path).parent / "data" / "golden"
    return folder / path


@pytest.fixture
def update_goldens(request: pytest.FixtureRequest) -> bool:
    """Whether pytest runs with ``--update-goldens``."""
    return bool(request.config.getoption("update_goldens", False))


@pytest.fixture
def assert_snapshot(request: pytest.FixtureRequest, tmp_path: Path, update_goldens: bool):
    """``assert_snapshot(image, golden, **knobs)``: compare with a golden (--update-goldens: write it)."""

    def check(image, golden, **knobs):
        knobs.setdefault("output_dir", tmp_path / "snapshots")
        knobs.setdefault("update", True if update_goldens else None)  # None: SCENEGRAPH_UPDATE_GOLDENS counts
        return testing.assert_image_matches(image, _golden_path(request, golden), **knobs)

    return check


@pytest.fixture
def assert_frame(request: pytest.FixtureRequest, tmp_path: Path, update_goldens: bool):
    """``assert_frame(scene, time_ms, golden, size=(256, 256), **knobs)``: that frame vs a golden."""

    def check(scene, time_ms, golden, size=(256, 256), **knobs):
        knobs.setdefault("output_dir", tmp_path / "snapshots")
        knobs.setdefault("update", True if update_goldens else None)  # None: SCENEGRAPH_UPDATE_GOLDENS counts
        return animate.assert_frame_matches(scene, time_ms, _golden_path(request, golden), size, **knobs)

    return check


@pytest.fixture
def offscreen_universe():
    """A SimpleUniverse rendering off-screen at 256x256 like the Java3D reference set-up."""
    universe = make_offscreen_universe((256, 256))
    try:
        yield universe
    finally:
        universe.cleanup()
