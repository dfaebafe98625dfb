"""Fixtures shared by every test folder (tests/<package>/ mirrors scenegraph/<package>/).

GL: every drawing test shares the process's one GL context, through the backend's shared renderer; a
test that asks for the ``gl_renderer`` fixture is marked ``gl`` automatically.
"""

import pytest

from scenegraph import BranchGroup, Locale, VirtualUniverse


@pytest.fixture
def locale():
    """A Locale of a fresh VirtualUniverse, to make branch graphs live."""
    return Locale(VirtualUniverse())


@pytest.fixture
def make_live(locale):
    """Attach a BranchGroup (or wrap a node in one) to a Locale; return the BranchGroup."""

    def attach(node):
        if not isinstance(node, BranchGroup):
            root = BranchGroup()
            root.add_child(node)
            node = root
        locale.add_branch_graph(node)
        return node

    return attach


@pytest.fixture(autouse=True)
def _gl_only_with_the_marker(request, monkeypatch):
    """A test that draws must carry ``@pytest.mark.gl`` (so it is skipped, not failed, where there is no GL).

    For a test without the marker, the backend's one entry to the GL context
    raises instead of creating or using the context.
    """
    if request.node.get_closest_marker("gl") is not None:
        return
    from scenegraph.backend import offscreen

    def refuse(width, height):
        raise AssertionError(f"{request.node.nodeid} draws with OpenGL but has no @pytest.mark.gl marker")

    monkeypatch.setattr(offscreen, "_pyrender_offscreen", refuse)


def pytest_collection_modifyitems(config, items):
    for item in items:
        if "gl_renderer" in getattr(item, "fixturenames", ()) and item.get_closest_marker("gl") is None:
            item.add_marker(pytest.mark.gl)


@pytest.fixture
def gl_renderer():
    """The process's shared :class:`~scenegraph.backend.OffscreenRenderer` (one GL context for the whole run)."""
    from scenegraph.backend import get_offscreen_renderer

    return get_offscreen_renderer()
