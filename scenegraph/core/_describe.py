"""``describe``: how error messages of the scene graph name an object (class, name, scene-graph path).

A module of its own so that everything of the core (SceneGraphObject, the cloneTree machinery) can
name objects in messages without importing one another.
"""

from __future__ import annotations

__all__ = ["describe"]


def _label(obj) -> str:
    name = getattr(obj, "_name", None)
    cls = type(obj).__name__
    return f"{cls} {name!r}" if name else cls


def describe(obj) -> str:
    """Name an object for an error message: class, name, and its scene-graph path.

    The path runs from the topmost ancestor down to ``obj`` (parents are read
    without capability checks: this is for messages only).
    """
    chain = [obj]
    parent = obj._parent_node() if hasattr(obj, "_parent_node") else None
    while parent is not None and len(chain) < 64:
        chain.append(parent)
        parent = parent._parent_node()
    if len(chain) == 1:
        return _label(obj)
    return f"{_label(obj)} (path: {' > '.join(_label(o) for o in reversed(chain))})"
