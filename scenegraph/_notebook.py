"""Jupyter display: a node, branch graph or universe shows as its snapshot; an animated one as a short clip.

IPython asks an object for ``_repr_html_`` and ``_repr_png_``.  The top-level package gives those to
:class:`~scenegraph.nodes.node.Node` and :class:`~scenegraph.nodes.universe.VirtualUniverse` (a Python
extra; Java3D has no notebook):

* ``_repr_png_``: ``scenegraph.snapshot`` of the object at :data:`SIZE`, as PNG bytes;
* ``_repr_html_``: for a detached node with behaviors below it (something may move), a GIF of
  :data:`CLIP_SECONDS` at :data:`CLIP_FPS` (``render_animation``) in an ``<img>``; None otherwise, so
  the PNG is shown.

What cannot be drawn (a live node that is not a branch graph's root, no GL) displays as its ``repr``:
the methods return None rather than raise, as IPython expects.
"""

from __future__ import annotations

import base64
import io
import os
import tempfile

from .behaviors.behavior import Behavior
from .nodes.group import Group
from .testing.animate import render_animation
from .testing.snapshot import snapshot

__all__ = ["SIZE", "CLIP_SECONDS", "CLIP_FPS", "repr_png", "repr_html"]

#: The size of a notebook snapshot or clip, (width, height) in pixels.
SIZE = (320, 240)
CLIP_SECONDS = 2.0
CLIP_FPS = 12


def repr_png(obj) -> bytes | None:
    """PNG bytes of ``snapshot(obj, SIZE)``, or None when it cannot be drawn."""
    try:
        image = snapshot(obj, size=SIZE)
    except Exception:  # noqa: BLE001 - IPython falls back on repr
        return None
    out = io.BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def repr_html(obj) -> str | None:
    """An ``<img>`` of a GIF clip for a detached node with behaviors below it, else None."""
    if obj.is_live() or not _has_behaviors(obj):
        return None
    try:
        with tempfile.TemporaryDirectory(prefix="scenegraph_clip_") as folder:
            path = os.path.join(folder, "clip.gif")
            render_animation(obj, path, seconds=CLIP_SECONDS, fps=CLIP_FPS, size=SIZE, progress=False)
            with open(path, "rb") as gif:
                data = base64.b64encode(gif.read()).decode("ascii")
    except Exception:  # noqa: BLE001 - IPython falls back on the PNG, then repr
        return None
    return f'<img src="data:image/gif;base64,{data}" width="{SIZE[0]}" height="{SIZE[1]}"/>'


def _has_behaviors(node) -> bool:
    stack = [node]
    while stack:
        current = stack.pop()
        if isinstance(current, Behavior):
            return True
        if isinstance(current, Group):
            stack.extend(c for c in current._graph_children() if c is not None)
    return False
