"""``scenegraph.show``: a universe, a branch graph or a loaded model in a window, until it is closed.

A Python extra (Java3D programs open their window with their SimpleUniverse; see ``Canvas3D.open_window``).
"""

from __future__ import annotations

from ..core.scene_graph_object import describe
from ..exceptions import IllegalStateException
from ..math.vecmath import Point3d
from ..bounds.sphere import BoundingSphere
from ..nodes.group import BranchGroup
from ..nodes.node import Node
from ..nodes.universe import VirtualUniverse
from ..view.canvas import Canvas3D
from .behaviors.vp import OrbitBehavior
from .universe import SimpleUniverse

__all__ = ["show"]


def show(scene, size=(640, 480), title: str = "scenegraph", seconds: float | None = None, orbit: bool = True):
    """Show ``scene`` in a window and return when the window is closed (or after ``seconds``).

    ``scene`` is a universe (its first on-screen canvas is shown: its window opened if need be), a
    node or branch graph (put in a new SimpleUniverse with an on-screen canvas of ``size``, the nominal
    viewing transform and, with ``orbit``, an OrbitBehavior: drag to turn, right-drag to move, wheel to
    zoom; the universe is cleaned up when the window closes and the node detached again), or a loaded
    model (anything with ``getSceneGroup()``, such as ``scenegraph.load(path)``).  Returns the window's
    frame count.  IllegalStateException where no window can be opened (no display), saying why.
    """
    scene = scene.get_scene_group() if callable(getattr(scene, "get_scene_group", None)) else scene
    if isinstance(scene, VirtualUniverse):
        canvas = _on_screen_canvas(scene)
        window = canvas.open_window(title)
        return _wait(window, seconds)
    if not isinstance(scene, Node):
        raise TypeError(f"show takes a universe, a node or a loaded model, got {describe(scene)}")
    if scene.is_live():
        raise IllegalStateException(f"show: {describe(scene)} is live already; show its universe instead")
    canvas = Canvas3D(SimpleUniverse.get_preferred_configuration())
    canvas.set_size(*size)
    universe = SimpleUniverse(canvas)
    platform = universe.get_viewing_platform()
    platform.set_nominal_viewing_transform()
    if orbit:
        behavior = OrbitBehavior(canvas)
        behavior.set_scheduling_bounds(BoundingSphere(Point3d(0.0, 0.0, 0.0), 1.0e6))
        platform.set_view_platform_behavior(behavior)
    holder = scene if isinstance(scene, BranchGroup) else _holder(scene)
    if holder is not scene:
        holder.add_child(scene)
    try:
        universe.add_branch_graph(holder)
        window = canvas.open_window(title)
        return _wait(window, seconds)
    finally:
        universe.cleanup()
        if holder is not scene:
            holder.remove_child(scene)


def _holder(node) -> BranchGroup:
    if node.get_parent() is not None:
        raise IllegalStateException(f"show: {describe(node)} has a parent; show its branch graph instead")
    return BranchGroup()


def _on_screen_canvas(universe) -> Canvas3D:
    viewer = getattr(universe, "get_viewer", None)
    if viewer is not None:
        for canvas in viewer().get_canvas3ds():
            if not canvas.is_off_screen():
                return canvas
    raise IllegalStateException(f"show: {describe(universe)} has no on-screen Canvas3D of its own (a "
                                "SimpleUniverse's Viewer): open the window of its canvas with canvas.open_window()")


def _wait(window, seconds):
    try:
        window.wait_closed(seconds)
    finally:
        if seconds is not None:
            window.close()
    return window.frames
