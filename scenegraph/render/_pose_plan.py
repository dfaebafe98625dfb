"""World matrices of everything below batched TransformGroups, computed with numpy each frame.

When the behavior scheduler writes many TransformGroups at once (a
:class:`~scenegraph.nodes._poses.PoseStore`), the extractor does not re-walk
each moved subtree in Python.  A :class:`PosePlan` walks those subtrees once,
the way ``SceneExtractor._walk`` does, and records them as *slots*: the world
matrix a TransformGroup gives its children, ``parent slot (or the static world
above) @ the group's matrix``.  Each frame :meth:`PosePlan.compute` evaluates
the slots level by level with stacked matrix products (numpy's ``matmul``, the
same operation ``_walk`` uses, so the worlds are bit-identical), and hands the
draw items whose world changed to the diff.  While a plan serves them, the
items' ``world`` arrays are rows of one array written in place (a moved item
keeps its ``world`` object; compare values, not identity).

The plan holds while the graph's structure and the Switches inside it stay as
they were; the extractor drops it (writing the current worlds back into its
places, :meth:`settle`) before any such change is handled.

A plan can also serve groups that no store holds (``store=None``, ``groups=``):
the extractor makes one for the TransformGroups that user code moves with
``setTransform``, one by one, frame after frame (a *loose* plan).  Its matrices
are read from the groups at each compute (one stack of their ``(4, 4)``
arrays), and a move only marks the plan stale instead of queuing the group for
a walk.
"""

from __future__ import annotations

import numpy as np

from ..nodes.group import Group
from ..nodes.leaf import Link, Shape3D
from ..nodes.switch import Switch
from ..nodes.transform_group import TransformGroup

__all__ = ["PosePlan"]


class PosePlan:
    """The slots below the groups of ``store`` (or, with ``store`` None, of ``groups``: a loose plan) that
    are placed in ``extractor`` (module doc)."""

    def __init__(self, extractor, store, env_leaves: tuple, groups=None) -> None:
        self.store = store
        self.loose = store is None
        self.idle = 0  # loose plans: syncs in a row in which none of its groups moved (the extractor's count)
        places, items = extractor._places, extractor.items
        if store is None:
            held = [g for g in groups if id(g) in places]
        else:
            held = [g for g in store.groups if id(g) in places and store.holds(g)]
        candidates = [(g, path) for g in held for path in places[id(g)]]
        candidates.sort(key=lambda c: (len(c[1]), _depth(c[0])))  # outer groups first
        wanted = {(id(g), path) for g, path in candidates}
        parents, sources, bases = [], [], []  # per slot: parent slot (-1: bases[slot]), group, base world
        self.node_refs: list = []  # (node, path, slot, visible): the places this plan serves
        self.item_refs: list = []  # (DrawItem, slot)
        self.env_refs: list = []  # (env leaf, record key, slot, shown)
        self.node_ids: set = set()
        covered: set = set()
        self.roots = []
        for group, path in candidates:
            if (id(group), path) in covered:
                continue
            _node, base, visible = places[id(group)][path]
            self.roots.append(group)
            self.node_ids.add(id(group))
            root = len(parents)
            parents.append(-1), sources.append(group), bases.append(base)
            stack = [(c, path, root, visible) for c in reversed(group.render_children()) if c is not None]
            while stack:
                node, path, slot, visible = stack.pop()
                self.node_refs.append((node, path, slot, visible))
                self.node_ids.add(id(node))
                if (id(node), path) in wanted:
                    covered.add((id(node), path))
                if isinstance(node, Shape3D):
                    item = items.get(path + (id(node),))
                    if item is not None:
                        self.item_refs.append((item, slot))
                elif isinstance(node, env_leaves):
                    self.env_refs.append((node, path + (id(node),), slot, visible))
                elif isinstance(node, Link):
                    shared = node.render_shared()
                    if shared is not None:
                        stack.append((shared, path + (id(node),), slot, visible))
                elif isinstance(node, Group):
                    child_slot = slot
                    if isinstance(node, TransformGroup):
                        child_slot = len(parents)
                        parents.append(slot), sources.append(node), bases.append(None)
                    selected = node.render_selected() if isinstance(node, Switch) else None
                    for child in reversed(node.render_children()):
                        if child is not None:
                            shown = visible and (selected is None or any(child is s for s in selected))
                            stack.append((child, path, child_slot, shown))
        self.ancestor_ids = set()  # groups above the roots: a change there moves the roots' static worlds
        for group in self.roots:
            parent = group.render_parent()
            while parent is not None:
                self.ancestor_ids.add(id(parent))
                parent = parent.render_parent()
        new = self._levels(parents, sources, bases)
        self.node_refs = [(node, path, new[slot], visible) for node, path, slot, visible in self.node_refs]
        self.env_refs = [(node, key, new[slot], shown) for node, key, slot, shown in self.env_refs]
        self.items = tuple(item for item, _slot in self.item_refs)
        self.item_slots = np.array([new[slot] for _item, slot in self.item_refs], dtype=np.intp)
        self.item_worlds = None  # True once each item.world is a row of ``worlds`` (moved in place)
        self.worlds: np.ndarray | None = None
        self.stale = True
        self._force = False
        self.env = None  # the extractor's light-set cache for this plan's items (extract._PlanEnvironment)

    def touch(self) -> None:
        """A group or shape the plan serves changed by itself (``setTransform``): evaluate everything."""
        self.stale = self._force = True

    def _levels(self, parents, sources, bases) -> list:
        """Number the slots level by level (each level a contiguous block: one gather, one stacked
        product); returns the new number of each slot."""
        depth = []
        for parent in parents:
            depth.append(0 if parent < 0 else depth[parent] + 1)
        self.count = len(parents)
        order = sorted(range(self.count), key=depth.__getitem__)  # stable: by depth, then slot
        new = [0] * self.count
        for index, slot in enumerate(order):
            new[slot] = index
        if self.store is None:
            row_of, holds = {}, lambda group: False
        else:
            row_of, holds = self.store.row_of, self.store.holds
        self.levels, start = [], 0
        for d in range(max(depth, default=-1) + 1):
            slots = [s for s in order if depth[s] == d]
            stop = start + len(slots)
            held = [holds(sources[s]) for s in slots]
            above = (np.stack([bases[s] for s in slots]) if d == 0
                     else np.array([new[parents[s]] for s in slots], dtype=np.intp))
            at_rows = np.array([i for i, h in enumerate(held) if h], dtype=np.intp)
            rows = np.array([row_of[id(sources[s])] for s, h in zip(slots, held) if h], dtype=np.intp)
            at_others = np.array([i for i, h in enumerate(held) if not h], dtype=np.intp)
            others = [sources[s] for s, h in zip(slots, held) if not h]
            self.levels.append((start, stop, above, at_rows, rows, at_others, others))
            start = stop
        return new

    def covers(self, node) -> bool:
        return id(node) in self.node_ids

    def compute(self, place_env) -> tuple | list:
        """Evaluate the slots from the groups' current matrices; returns the items whose world changed
        (the plan's own tuple when all did: read it, do not keep it).

        A level is evaluated again only if one of its store rows was written since the last compute, one
        of its groups is not in the store, or a slot of the level above changed; the items' worlds are
        rows of one array, updated in place.
        """
        store = self.store
        matrices, writes = (None, None) if store is None else (store.matrices, store.writes)
        first = self.worlds is None
        if first:
            self.worlds = np.empty((self.count, 4, 4))
            self._seen = None if store is None else writes.copy()
        worlds, seen = self.worlds, self._seen
        force, self._force = first or self._force, False
        changed = np.zeros(self.count, dtype=bool)
        above_changed = False
        for d, (start, stop, above, at_rows, rows, at_others, others) in enumerate(self.levels):
            written = len(rows) and (seen[rows] != writes[rows]).any()
            if not (force or written or others or above_changed):
                continue
            if not others:  # every group of the level is a store row: one gather
                local = matrices[rows]
            else:
                local = np.empty((stop - start, 4, 4))
                if len(rows):
                    local[at_rows] = matrices[rows]
                local[at_others] = np.concatenate([g._transform._m for g in others]).reshape(-1, 4, 4)
            block = (above if d == 0 else worlds[above]) @ local
            level_changed = (block != worlds[start:stop]).reshape(-1, 16).any(axis=1)  # NaN: changed
            worlds[start:stop] = block
            if first:
                level_changed[:] = True
            changed[start:stop] = level_changed
            above_changed = bool(level_changed.any())
        if seen is not None:
            seen[...] = writes
        self.stale = False
        for node, key, slot, shown in self.env_refs:
            if changed[slot]:
                place_env(node, key, worlds[slot].copy(), shown)
        if not len(self.item_slots):
            return ()
        if self.item_worlds is None:  # first compute: moved are the items whose world is not what it was
            before = np.stack([item.world for item in self.items])
            self.item_worlds = True
            for item, slot in zip(self.items, self.item_slots.tolist()):
                item.world = worlds[slot]  # a row of the slots' array: later computes move it in place
            differs = (worlds[self.item_slots] != before).reshape(len(self.items), 16).any(axis=1)
            return self.items if differs.all() else [self.items[i] for i in np.flatnonzero(differs).tolist()]
        hit = changed[self.item_slots]
        if hit.all():
            return self.items
        return [self.items[i] for i in np.flatnonzero(hit).tolist()]

    def settle(self, places: dict) -> None:
        """Write the current worlds into ``places`` (the extractor's), for the places this plan served."""
        worlds = self.worlds
        if worlds is None:
            return
        worlds = worlds.copy()  # the places keep these; the plan's arrays are written in place
        for node, path, slot, visible in self.node_refs:
            entry = places.get(id(node))
            if entry is not None and path in entry:
                entry[path] = (node, worlds[slot], visible)
        for item, world in zip(self.items, worlds[self.item_slots]):
            item.world = world


def _depth(node) -> int:
    n, parent = 0, node.render_parent()
    while parent is not None:
        n, parent = n + 1, parent.render_parent()
    return n
