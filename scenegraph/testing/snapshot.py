"""One-call off-screen rendering: ``snapshot(node_or_universe) -> PIL.Image``.

The helpers here are the off-screen equivalent of a Java3D program's window
set-up, written with the Java3D API::

    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    screen = canvas.getScreen3D()
    screen.setSize(1280, 1024)                       # the reference set-up's screen
    screen.setPhysicalScreenWidth(1280 * 0.0254 / 90)  # 0.361244 m (Java3D assumes 90 dpi)
    screen.setPhysicalScreenHeight(1024 * 0.0254 / 90) # 0.288996 m
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, w, h))

The Screen3D matters: under Java3D's default PHYSICAL_EYE clip policies the
near and far planes depend on the screen's physical width (``CanvasViewCache``), so a
canvas on a differently sized screen clips differently.

Functions
    :func:`snapshot` renders a node, a branch graph or a universe once;
    :func:`offscreen_canvas` and :func:`offscreen_universe` build the canvas
    and the universe above; :func:`render_offscreen` renders a canvas the Java
    way (``renderOffScreenBuffer``, ``waitForOffScreenRendering``,
    ``getOffScreenBuffer().getImage()``).

``scenegraph.snapshot`` (the package attribute) is the function; import the
helpers from this module: ``from scenegraph.snapshot import offscreen_canvas``.
Nothing here imports pyrender until a frame is drawn.
"""

from __future__ import annotations

from ..components.image_component import ImageComponent, ImageComponent2D
from ..nodes.group import BranchGroup
from ..nodes.leaf import ViewPlatform
from ..nodes.node import Node
from ..nodes.universe import VirtualUniverse
from ..utils.universe import SimpleUniverse
from ..view.canvas import Canvas3D

__all__ = [
    "snapshot",
    "offscreen_canvas",
    "offscreen_universe",
    "render_offscreen",
    "REFERENCE_SCREEN_SIZE",
    "REFERENCE_SCREEN_PHYSICAL_SIZE",
]

#: Pixel size of the screen of the Java3D reference images (``tests/data/java3d/SCENES.md``).
REFERENCE_SCREEN_SIZE = (1280, 1024)
#: Its physical size in meters: pixels x 0.0254 / 90 (Java3D's 90 dpi assumption).
REFERENCE_SCREEN_PHYSICAL_SIZE = (1280 * 0.0254 / 90, 1024 * 0.0254 / 90)


def _size(size) -> tuple[int, int]:
    width, height = (int(v) for v in size)
    if width <= 0 or height <= 0:
        raise ValueError(f"size must be two positive ints (width, height), got {size!r}")
    return width, height


def offscreen_canvas(size=(256, 256)):
    """An off-screen ``Canvas3D`` with an RGB buffer of ``size`` on the reference 1280x1024 screen.

    Parameters
    ----------
    size : (int, int)
        ``(width, height)`` of the off-screen buffer, in pixels.

    Returns
    -------
    Canvas3D
        Not yet in a View: pass it to ``SimpleUniverse(canvas)`` or ``view.addCanvas3D(canvas)``.
    """
    width, height = _size(size)
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    screen = canvas.getScreen3D()
    screen.setSize(*REFERENCE_SCREEN_SIZE)
    screen.setPhysicalScreenWidth(REFERENCE_SCREEN_PHYSICAL_SIZE[0])
    screen.setPhysicalScreenHeight(REFERENCE_SCREEN_PHYSICAL_SIZE[1])
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, width, height))
    return canvas


def offscreen_universe(size=(256, 256)):
    """A ``SimpleUniverse`` on an :func:`offscreen_canvas` of ``size``, nominal viewing transform set.

    Call ``universe.cleanup()`` when done; ``universe.getCanvas()`` is the canvas.
    """
    universe = SimpleUniverse(offscreen_canvas(size))
    universe.getViewingPlatform().setNominalViewingTransform()
    return universe


def render_offscreen(canvas):
    """Render ``canvas`` once the Java3D way and return its off-screen buffer's image (a PIL image)."""
    canvas.renderOffScreenBuffer()
    canvas.waitForOffScreenRendering()
    return canvas.getOffScreenBuffer().getImage()


def _views(universe):
    """The Views looking from a live ViewPlatform of ``universe`` (a SimpleUniverse's Viewer first)."""
    views = []
    viewer = getattr(universe, "get_viewer", None)
    if callable(viewer):
        views.append(viewer().get_view())
    stack = [bg for locale in universe.get_all_locales() for bg in locale.get_all_branch_graphs()]
    while stack:
        node = stack.pop()
        if isinstance(node, ViewPlatform):
            views.extend(v for v in node._views if v not in views)
        stack.extend(child for child in node._graph_children() if child is not None)
    return views


def _render_universe(universe, size, depth: bool):
    views = _views(universe)
    canvases = [c for view in views for c in view.get_all_canvas3ds() if c.is_off_screen()]
    ready = [c for c in canvases if c.getOffScreenBuffer() is not None]
    if ready:
        return _render(ready[0], depth)
    if canvases:  # an off-screen canvas without a buffer: lend it one for this frame
        canvas = canvases[0]
        canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, *_size(size)))
        try:
            return _render(canvas, depth)
        finally:
            canvas.setOffScreenBuffer(None)
    if not views:
        raise ValueError(
            "snapshot: the universe has no View looking from a ViewPlatform "
            "(view.attachViewPlatform(vp) with vp in a live branch graph)"
        )
    view = views[0]
    canvas = offscreen_canvas(size)
    view.addCanvas3D(canvas)
    try:
        return _render(canvas, depth)
    finally:
        view.removeCanvas3D(canvas)
        canvas.setOffScreenBuffer(None)


def _render(canvas, depth: bool):
    frame = canvas.render(depth=depth)  # raises IllegalStateException if the View is not active
    image = canvas.getOffScreenBuffer().getImage()
    return (image, frame[1]) if depth else image


def snapshot(node_or_universe, size=(256, 256), *, depth: bool = False):
    """Render a node, a branch graph or a universe once, off-screen, and return the image.

    Parameters
    ----------
    node_or_universe : Node, BranchGroup or VirtualUniverse
        A BranchGroup (or any other Node, wrapped in a new BranchGroup) that is
        not part of a scene graph is attached to a fresh SimpleUniverse with an
        off-screen Canvas3D of ``size`` (Screen3D sized like the Java3D
        reference set-up: 1280x1024 px, 0.361244 m x 0.288996 m) and the
        nominal viewing transform, rendered once and detached again, so it can
        be used afterwards (no ALLOW_DETACH needed).  It is not compiled.
        A SimpleUniverse or VirtualUniverse is rendered through the first
        off-screen Canvas3D of its Views that has a buffer; failing that, an
        off-screen canvas is lent a buffer of ``size``, or a new off-screen
        canvas of ``size`` is added to its first View for this one frame.
    size : (int, int)
        ``(width, height)`` in pixels (default 256x256), when a canvas or
        buffer is made here.
    depth : bool
        Also return the depth frame.

    Returns
    -------
    PIL.Image.Image, or (PIL.Image.Image, numpy.ndarray)
        The RGB image; with ``depth=True`` also the ``(H, W) float32`` depth
        frame (eye-space distance along the view axis, 0 where nothing was
        drawn; see :mod:`scenegraph.canvas`).

    Examples
    --------
    >>> image = snapshot(ColorCube(0.4))            # doctest: +SKIP
    >>> image, depth = snapshot(scene, (320, 240), depth=True)  # doctest: +SKIP
    """
    if isinstance(node_or_universe, VirtualUniverse):
        return _render_universe(node_or_universe, size, depth)
    if not isinstance(node_or_universe, Node):
        raise TypeError(
            "snapshot takes a Node, a BranchGroup or a VirtualUniverse, "
            f"got {type(node_or_universe).__name__}"
        )
    node = node_or_universe
    if node.is_live() or node._parent_node() is not None or getattr(node, "_locale", None) is not None:
        raise ValueError(
            "snapshot: the node is already part of a scene graph; "
            "pass its universe instead, or a detached node"
        )
    size = _size(size)
    root = node if isinstance(node, BranchGroup) else BranchGroup()
    if root is not node:
        root.addChild(node)
    universe = offscreen_universe(size)
    try:
        universe.addBranchGraph(root)
        try:
            return _render(universe.getCanvas(), depth)
        finally:
            universe.getLocale()._remove(root)  # internal detach: no ALLOW_DETACH needed
    finally:
        if root is not node:
            root.removeChild(node)
        universe.cleanup()
