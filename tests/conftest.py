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
