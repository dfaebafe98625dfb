"""Print a scene graph as an indented tree (used by ``python -m scenegraph tree``).

Reads the graph through package internals, so printing never trips a
capability check and never changes the graph.
"""

from __future__ import annotations

from ..nodes.group import Group, SharedGroup
from ..nodes.leaf import Link, Shape3D, ViewPlatform
from ..nodes.node import _local_bounds
from ..nodes.switch import OrderedGroup, Switch
from ..nodes.transform_group import TransformGroup
from ..nodes.universe import Locale, VirtualUniverse

__all__ = ["format_tree"]

_SWITCH_NAMES = {Switch.CHILD_NONE: "CHILD_NONE", Switch.CHILD_ALL: "CHILD_ALL", Switch.CHILD_MASK: "CHILD_MASK"}


def _fmt(values) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in values) + ")"


def _bounds_text(bounds) -> str:
    if bounds is None:
        return "none"
    if bounds.is_empty():
        return "empty"
    kind = type(bounds).__name__
    if kind == "BoundingSphere":
        return f"sphere c={_fmt(bounds.get_center())} r={bounds.get_radius():.4g}"
    if kind == "BoundingBox":
        return f"box {_fmt(bounds.get_lower())}..{_fmt(bounds.get_upper())}"
    return kind


def _details(node) -> str:
    parts = []
    if isinstance(node, TransformGroup):
        m = node._transform._m
        parts.append(f"translation={_fmt(m[:3, 3])}")
        if not (m[:3, :3] == [[1, 0, 0], [0, 1, 0], [0, 0, 1]]).all():
            parts.append("rotation/scale set")
    if isinstance(node, Switch):
        parts.append(f"whichChild={_SWITCH_NAMES.get(node._which, node._which)}")
        if node._which == Switch.CHILD_MASK:
            parts.append(f"mask={sorted(node._mask)}")
    if isinstance(node, OrderedGroup) and node._order is not None:
        parts.append(f"order={node._order}")
    if isinstance(node, Shape3D):
        geoms = [type(g).__name__ for g in node._geometries if g is not None]
        parts.append("geometry=" + (",".join(geoms) if geoms else "none"))
        if node._appearance is not None:
            parts.append("appearance")
    if isinstance(node, Link):
        target = node._shared
        parts.append(f"-> {target._name or 'SharedGroup'}" if target is not None else "-> none")
    if isinstance(node, ViewPlatform):
        parts.append(f"activationRadius={node._activation_radius:g}")
    return " ".join(parts)


def _label(obj) -> str:
    name = f" {obj._name!r}" if getattr(obj, "_name", None) else ""
    return f"{type(obj).__name__}{name}"


def _node_lines(root, with_bounds: bool, shared: list) -> list[str]:
    lines = []
    stack = [(root, "", "", True)]
    while stack:
        node, prefix, branch, _last = stack.pop()
        if node is None:
            lines.append(f"{prefix}{branch}(null)")
            continue
        text = f"{prefix}{branch}{_label(node)}"
        details = _details(node)
        if details:
            text += f"  [{details}]"
        if with_bounds:
            text += f"  bounds: {_bounds_text(_local_bounds(node))}"
        lines.append(text)
        if isinstance(node, Link) and node._shared is not None and node._shared not in shared:
            shared.append(node._shared)
        kids = node._children if isinstance(node, Group) else []
        child_prefix = prefix + ("" if not branch else ("    " if branch.startswith("└") else "│   "))
        for i in reversed(range(len(kids))):
            last = i == len(kids) - 1
            stack.append((kids[i], child_prefix, "└── " if last else "├── ", last))
    return lines


def format_tree(obj, with_bounds: bool = True) -> str:
    """The graph below ``obj`` (a node, a Locale or a VirtualUniverse) as indented text.

    SharedGroups reached through Links are printed once, after the tree.
    ``with_bounds`` adds each node's local bounds.
    """
    shared: list[SharedGroup] = []
    lines: list[str] = []
    if isinstance(obj, VirtualUniverse):
        lines.append("VirtualUniverse")
        for i, locale in enumerate(obj._locales):
            lines.append(f"  Locale #{i}")
            for bg in locale._branches:
                lines.extend("    " + line for line in _node_lines(bg, with_bounds, shared))
    elif isinstance(obj, Locale):
        lines.append("Locale")
        for bg in obj._branches:
            lines.extend("  " + line for line in _node_lines(bg, with_bounds, shared))
    else:
        lines.extend(_node_lines(obj, with_bounds, shared))
    done = 0
    while done < len(shared):
        group = shared[done]
        done += 1
        lines.append("")
        lines.append(f"shared by {len(group._links)} Link(s):")
        lines.extend(_node_lines(group, with_bounds, shared))
    return "\n".join(lines)
