"""Bounds picking for ``BranchGroup`` and ``Locale`` (Java3D ``pickAll``, ``pickAllSorted``, ``pickClosest``,
``pickAny`` with a PickShape; ``BranchGroupRetained``, ``GeometryStructure.pickAll``, ``PickInfo``).

The Shape3Ds below the root whose world bounds meet the pick shape, each as a SceneGraphPath: the
Locale, the nodes with ENABLE_PICK_REPORTING from the Locale down to the shape (every Link on the
way too, whatever its bits), the shape, and the shape's local-to-vworld transform.  A node with
pickable false hides itself and its subtree; a Switch hides its unselected children; a Shape3D
without geometry is not pickable (Java3D puts no GeometryAtom in its BHTree).

Differences from Java3D
-----------------------
* Java walks a BHTree, so ``pickAll``/``pickAny`` come in its order; here they come in depth-first child order.
* The root BranchGroup may not lie under a SharedGroup (IllegalSharingException naming it): Java3D picks
  every instance there.
"""

from __future__ import annotations

from ..core.scene_graph_object import describe
from ..exceptions import IllegalStateException
from ..math.transform3d import Transform3D
from . import group as _group
from .group import Group
from .leaf import Link, Shape3D
from .node import Node, _local_bounds
from ._pick_prefilter import maybe_hit
from .pick_shapes import PickShape
from .scene_graph_path import SceneGraphPath
from .universe import Locale

__all__ = [
    "pick", "pick_targets", "bounds_hits", "bounds_distances", "check_live", "sort_by_distance",
    "quicksort_by_distance",
]

_KINDS = ("pickAll", "pickAllSorted", "pickClosest", "pickAny")


def _reporting(node) -> bool:
    return bool(node._caps >> Node.ENABLE_PICK_REPORTING & 1)


def check_live(root, what: str) -> None:
    """IllegalStateException unless ``root`` is a live BranchGroup or a Locale still in its universe."""
    if isinstance(root, Locale):
        root._check_usable(f"Locale.{what}")
    elif not root._live_count:
        raise IllegalStateException(f"{describe(root)}.{what}: picking needs a live BranchGroup")


def _root_context(root, what: str):
    """(locale, nodes reported above and at the root, matrix above the root, roots to walk)."""
    check_live(root, what)
    if isinstance(root, Locale):
        return root, [], None, list(root._branches)
    above, node = [], root
    while node is not None:
        if not node._pickable:
            return None, [], None, []
        if _reporting(node):
            above.append(node)
        last, node = node, node._parent_node()
    above.reverse()
    matrix = root._local_to_vworld_matrix()  # raises IllegalSharingException under a SharedGroup
    return getattr(last, "_locale", None), above, matrix, [root]


def pick_targets(root, what: str = "pickAll"):
    """Every pickable Shape3D instance below ``root``: ``(locale, shape, path nodes, matrix)`` in walk order."""
    locale, above, matrix, starts = _root_context(root, what)
    out = []
    for start in starts:
        top = matrix if matrix is not None else Transform3D()._m
        stack = [(start, top, above if start is root else [], start is root)]
        while stack:
            node, m, path, is_root = stack.pop()
            if node is None or not node._pickable:
                continue
            if isinstance(node, Shape3D):
                if any(g is not None for g in node._geometries):
                    nodes = path + [node] if _reporting(node) else path
                    out.append((locale, node, nodes, m))
                continue
            own = path if is_root else (path + [node] if _reporting(node) or isinstance(node, Link) else path)
            if isinstance(node, Link):
                stack.append((node._shared, m, own, False))
                continue
            if not isinstance(node, Group):
                continue
            tg = getattr(node, "_transform", None)
            child_m = m @ tg._m if tg is not None else m
            stack.extend((c, child_m, own, False) for c in reversed(node._render_children()))
    return out


def _world_bounds(shape, matrix):
    bounds = _local_bounds(shape)
    if bounds is None:
        return None
    bounds = bounds.clone()
    bounds.transform(matrix)
    return bounds


def path_of(locale, shape, nodes, matrix) -> SceneGraphPath:
    path = SceneGraphPath(locale, nodes, shape) if nodes else SceneGraphPath(locale, shape)
    path.set_transform(Transform3D(matrix))
    return path


def sort_by_distance(items: list, distances: list) -> list:
    """Java3D ``PickInfo.sortGeomAtoms`` order: insertion sort below 7 items, else its quicksort."""
    items, d = list(items), list(distances)
    if len(items) < 7:
        for i in range(len(items)):
            j = i
            while j > 0 and d[j - 1] > d[j]:
                d[j - 1], d[j] = d[j], d[j - 1]
                items[j - 1], items[j] = items[j], items[j - 1]
                j -= 1
        return items
    _quicksort(items, d, 0, len(items) - 1)
    return items


def quicksort_by_distance(items: list, distances: list) -> list:
    """Java3D ``PickTool.sortPickResults`` order: its quicksort, whatever the length."""
    items = list(items)
    if len(items) > 1:
        _quicksort(items, list(distances), 0, len(items) - 1)
    return items


def _quicksort(items, d, lo, hi):
    stack = [(lo, hi)]
    while stack:
        left, right = stack.pop()
        i, j = left, right
        k = d[(left + right) // 2]
        while i <= j:
            while d[i] < k:
                i += 1
            while k < d[j]:
                j -= 1
            if i <= j:
                d[i], d[j] = d[j], d[i]
                items[i], items[j] = items[j], items[i]
                i += 1
                j -= 1
        if left < j:
            stack.append((left, j))
        if left < right and i < right:
            stack.append((i, right))


def _check_shape(root, pick_shape, what):
    if not isinstance(pick_shape, PickShape):
        owner = "Locale" if isinstance(root, Locale) else describe(root)
        raise TypeError(f"{owner}.{what} takes a PickShape, got {type(pick_shape).__name__}")


def bounds_hits(root, what: str, pick_shape):
    """Yield ``(locale, shape, path nodes, matrix, world bounds)`` for each target whose bounds meet the shape."""
    targets = pick_targets(root, what)
    keep = maybe_hit(targets, pick_shape)
    for (locale, shape, nodes, matrix), maybe in zip(targets, keep):
        if not maybe:
            continue
        bounds = _world_bounds(shape, matrix)
        if bounds is None or bounds._empty:
            continue
        if pick_shape._meets(bounds):
            yield locale, shape, nodes, matrix, bounds


def bounds_distances(hits: list, pick_shape) -> list:
    """Java ``PickInfo.sortGeomAtoms``' keys: each hit's ``intersect(Bounds, Point4d)`` distance; Java reuses
    one Point4d, so a shape that sets no distance keeps the last one (0 before any)."""
    distances, w = [], 0.0
    for hit in hits:
        _, dist = pick_shape._intersect(hit[4])
        w = w if dist is None else dist
        distances.append(w)
    return distances


def pick(root, what: str, *args):
    """``root.<what>(pick_shape)`` for a BranchGroup or a Locale; ``what`` is one of Java's four names.

    ``root.<what>(mode, flags, pick_shape)`` (Java3D 1.4's PickInfo forms) goes to :mod:`.pick_info`.
    """
    assert what in _KINDS
    if len(args) == 3:
        return _group._PICKING["pick_info"](root, what, *args)
    if len(args) != 1:
        owner = "Locale" if isinstance(root, Locale) else describe(root)
        raise TypeError(f"{owner}.{what} takes (pickShape) or (mode, flags, pickShape), got {len(args)} arguments")
    pick_shape = args[0]
    _check_shape(root, pick_shape, what)
    hits = []
    for hit in bounds_hits(root, what, pick_shape):
        if what == "pickAny":
            return path_of(*hit[:4])
        hits.append(hit)
    if not hits:
        return None
    if what in ("pickAllSorted", "pickClosest"):
        hits = sort_by_distance(hits, bounds_distances(hits, pick_shape))
        if what == "pickClosest":
            return path_of(*hits[0][:4])
    return [path_of(*hit[:4]) for hit in hits]


# The BranchGroup / Locale methods (group.py and universe.py sit below this module) call this.
_group._PICKING["pick"] = pick
