"""World matrices of everything below batched TransformGroups, computed with numpy each frame.

When the behavior scheduler writes many TransformGroups at once (a
:class:`~scenegraph.nodes._poses.PoseStore`), the extractor does not re-walk
each moved subtree in Python.  A :class:`PosePlan` walks those subtrees once,
the way ``SceneExtractor._walk`` does, and records them as *slots*: the world
matrix a TransformGroup gives its children, ``parent slot (or the static world
above) @ the group's matrix``.  Each frame :meth:`PosePlan.compute` evaluates
the slots level by level with stacked matrix products (numpy's ``matmul``, the
same operation ``_walk`` uses, so the worlds are bit-identical), and hands the
draw items whose world changed to the diff.

The plan holds while the graph's structure and the Switches inside it stay as
they were; the extractor drops it (writing the current worlds back into its
places, :meth:`settle`) before any such change is handled.
"""

from __future__ import annotations

import numpy as np

from ..nodes.group import Group
from ..nodes.leaf import Link, Shape3D
from ..nodes.switch import Switch
from ..nodes.transform_group import TransformGroup

__all__ = ["PosePlan"]


class PosePlan:
    """The slots below the groups of ``store`` that are placed in ``extractor`` (module doc)."""

    def __init__(self, extractor, store, env_leaves: tuple) -> None:
        self.store = store
        places, items = extractor._places, extractor.items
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
        self._levels(parents, sources, bases)
        self.item_slots = np.array([s for _i, s in self.item_refs], dtype=np.intp)
        self.items = [i for i, _s in self.item_refs]
        self.worlds: np.ndarray | None = None
        self.stale = True

    def _levels(self, parents, sources, bases) -> None:
        """Group the slots by depth: each level is one gather and one stacked product."""
        depth = []
        for parent in parents:
            depth.append(0 if parent < 0 else depth[parent] + 1)
        self.count = len(parents)
        row_of, self.levels = self.store.row_of, []
        for d in range(max(depth, default=-1) + 1):
            slots = [s for s in range(self.count) if depth[s] == d]
            rows = [(i, row_of[id(sources[s])]) for i, s in enumerate(slots) if self.store.holds(sources[s])]
            others = [(i, sources[s]) for i, s in enumerate(slots) if not self.store.holds(sources[s])]
            above = (np.stack([bases[s] for s in slots]) if d == 0
                     else np.array([parents[s] for s in slots], dtype=np.intp))
            self.levels.append((
                np.array(slots, dtype=np.intp), above,
                np.array([i for i, _ in rows], dtype=np.intp), np.array([r for _, r in rows], dtype=np.intp),
                np.array([i for i, _ in others], dtype=np.intp), [g for _, g in others],
            ))

    def covers(self, node) -> bool:
        return id(node) in self.node_ids

    def compute(self, moved: list, place_env) -> None:
        """Evaluate every slot from the groups' current matrices; items whose world changed go to ``moved``."""
        worlds = np.empty((self.count, 4, 4))
        matrices = self.store.matrices
        for d, (slots, above, at_rows, rows, at_others, others) in enumerate(self.levels):
            local = np.empty((len(slots), 4, 4))
            if len(rows):
                local[at_rows] = matrices[rows]
            if others:
                local[at_others] = np.stack([g._transform._m for g in others])
            worlds[slots] = (above if d == 0 else worlds[above]) @ local
        previous, self.worlds, self.stale = self.worlds, worlds, False
        if previous is None:
            changed = np.ones(self.count, dtype=bool)
        else:
            changed = (worlds != previous).reshape(self.count, 16).any(axis=1)  # NaN: always changed
        if len(self.item_slots):
            hit = changed[self.item_slots]
            if hit.all():
                items, at = self.items, self.item_slots
            else:
                chosen = np.flatnonzero(hit)
                items, at = [self.items[i] for i in chosen.tolist()], self.item_slots[chosen]
            for item, world in zip(items, worlds[at]):  # each world a view of one fresh array
                item.world = world
            moved.extend(items)
        for node, key, slot, shown in self.env_refs:
            if changed[slot]:
                place_env(node, key, worlds[slot], shown)

    def settle(self, places: dict) -> None:
        """Write the current worlds into ``places`` (the extractor's), for the places this plan served."""
        worlds = self.worlds
        if worlds is None:
            return
        for node, path, slot, visible in self.node_refs:
            entry = places.get(id(node))
            if entry is not None and path in entry:
                entry[path] = (node, worlds[slot], visible)


def _depth(node) -> int:
    n, parent = 0, node.render_parent()
    while parent is not None:
        n, parent = n + 1, parent.render_parent()
    return n
