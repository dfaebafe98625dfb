"""Node and Leaf: parent link, pickable/collidable, bounds, local-to-vworld.

Bounds follow Java3D (``GroupRetained``/``TransformGroupRetained``/``Shape3DRetained``):
a Shape3D's auto-computed bounds are the BoundingBox of its geometry; a Group's
are a BoundingSphere combining what its children contribute; a TransformGroup
contributes its children's bounds transformed by its transform, so
``getBounds()`` of any node is in that node's own local coordinates.  Computed
bounds are cached per node and invalidated up the parent chain on change.
"""

from __future__ import annotations

import weakref

import numpy as np

from .._naming import python_only
from ..bounds._bounds import Bounds, BoundingSphere
from ..exceptions import (
    DanglingReferenceException,
    IllegalSharingException,
    RestrictedAccessException,
    SceneGraphCycleException,
)
from ..core.clone import NodeReferenceTable, as_flag, check_duplicable, scope
from ..math.transform3d import Transform3D
from ..core.scene_graph_object import SceneGraphObject, describe

__all__ = ["Node", "Leaf"]

_IDENTITY = np.eye(4)


class Node(SceneGraphObject):
    """Java3D ``Node``: an element of the scene-graph tree with at most one parent.

    Defaults: pickable, collidable, bounds auto-computed.  ``getParent``,
    ``getBounds``, ``getPickable``, ``getCollidable``, ``getBoundsAutoCompute``,
    ``getLocalToVworld`` and ``getLocale`` are guarded by READ bits that are set
    by default; their setters by WRITE bits that are not.
    """

    ENABLE_COLLISION_REPORTING = 0
    ENABLE_PICK_REPORTING = 1
    ALLOW_BOUNDS_READ = 3
    ALLOW_BOUNDS_WRITE = 4
    ALLOW_PICKABLE_READ = 5
    ALLOW_PICKABLE_WRITE = 6
    ALLOW_COLLIDABLE_READ = 7
    ALLOW_COLLIDABLE_WRITE = 8
    ALLOW_AUTO_COMPUTE_BOUNDS_READ = 9
    ALLOW_AUTO_COMPUTE_BOUNDS_WRITE = 10
    ALLOW_LOCAL_TO_VWORLD_READ = 11
    ALLOW_PARENT_READ = 46
    ALLOW_LOCALE_READ = 47
    _READ_CAPS = (3, 5, 7, 9, 11, 46, 47)

    def __init__(self) -> None:
        if type(self) in (Node, Leaf):
            raise TypeError(f"{type(self).__name__} is abstract: use a concrete node class")
        super().__init__()
        self._parent_ref = None
        self._pickable = True
        self._collidable = True
        self._bounds_auto = True
        self._user_bounds: Bounds | None = None
        self._bounds_cache: Bounds | None = None
        self._contrib_cache: Bounds | None = None  # what the parent sees, when it differs (TransformGroup)
        self._bounds_valid = False

    # -- parent ------------------------------------------------------------
    def _parent_node(self):
        ref = self._parent_ref
        return ref() if ref is not None else None

    def _set_parent(self, parent) -> None:
        self._parent_ref = weakref.ref(parent) if parent is not None else None

    def get_parent(self):
        """The parent Group, or None."""
        self._check_cap(Node.ALLOW_PARENT_READ, "getParent")
        return self._parent_node()

    parent = property(lambda self: self.get_parent(), doc="Read-only: get_parent().")

    def _root(self):
        node = self
        parent = node._parent_node()
        while parent is not None:
            node = parent
            parent = node._parent_node()
        return node

    def get_locale(self):
        """The Locale this node's branch is attached to, or None when not live."""
        if not self._live_count:
            return None
        self._check_cap(Node.ALLOW_LOCALE_READ, "getLocale")
        root = self._root()
        if getattr(root, "_links", None) is not None:
            raise IllegalSharingException(
                f"{describe(self)} is under a SharedGroup: it has no single Locale"
            )
        return getattr(root, "_locale", None)

    # -- flags -------------------------------------------------------------
    def set_pickable(self, pickable: bool) -> None:
        self._check_cap(Node.ALLOW_PICKABLE_WRITE, "setPickable")
        self._pickable = bool(pickable)
        self._changed()

    def get_pickable(self) -> bool:
        self._check_cap(Node.ALLOW_PICKABLE_READ, "getPickable")
        return self._pickable

    def set_collidable(self, collidable: bool) -> None:
        self._check_cap(Node.ALLOW_COLLIDABLE_WRITE, "setCollidable")
        self._collidable = bool(collidable)
        self._changed()

    def get_collidable(self) -> bool:
        self._check_cap(Node.ALLOW_COLLIDABLE_READ, "getCollidable")
        return self._collidable

    pickable = property(lambda self: self.get_pickable(), lambda self, v: self.set_pickable(v))
    collidable = property(lambda self: self.get_collidable(), lambda self, v: self.set_collidable(v))

    # -- bounds ------------------------------------------------------------
    def set_bounds(self, bounds: Bounds | None) -> None:
        """Set the node's bounds (a copy is kept); used when bounds auto-compute is off."""
        self._check_cap(Node.ALLOW_BOUNDS_WRITE, "setBounds")
        if bounds is not None and not isinstance(bounds, Bounds):
            raise TypeError(f"{describe(self)}: setBounds takes a Bounds or None, got {type(bounds).__name__}")
        self._user_bounds = bounds.clone() if bounds is not None else None
        self._invalidate_bounds()

    def get_bounds(self) -> Bounds | None:
        """The node's bounds in its own local coordinates (a new object).

        Auto-computed when ``getBoundsAutoCompute()`` is true; otherwise the
        bounds given to ``setBounds`` (None if none was given).

        Raises SceneGraphCycleException if the (non-live) graph below has a cycle.
        """
        self._check_cap(Node.ALLOW_BOUNDS_READ, "getBounds")
        if not self._live_count:
            check_cycles(self)
        bounds = _local_bounds(self)
        return bounds.clone() if bounds is not None else None

    def set_bounds_auto_compute(self, auto: bool) -> None:
        self._check_cap(Node.ALLOW_AUTO_COMPUTE_BOUNDS_WRITE, "setBoundsAutoCompute")
        auto = bool(auto)
        if auto != self._bounds_auto:
            self._bounds_auto = auto
            self._invalidate_bounds()

    def get_bounds_auto_compute(self) -> bool:
        self._check_cap(Node.ALLOW_AUTO_COMPUTE_BOUNDS_READ, "getBoundsAutoCompute")
        return self._bounds_auto

    bounds = property(lambda self: self.get_bounds(), lambda self, v: self.set_bounds(v))
    bounds_auto_compute = property(
        lambda self: self.get_bounds_auto_compute(), lambda self, v: self.set_bounds_auto_compute(v)
    )

    def get_world_bounds(self) -> Bounds | None:
        """Pythonic extra: ``getBounds()`` transformed by ``getLocalToVworld()``."""
        bounds = self.get_bounds()
        if bounds is not None:
            bounds.transform(self._local_to_vworld_matrix())
        return bounds

    world_bounds = property(lambda self: self.get_world_bounds(), doc="Read-only: get_world_bounds().")

    def _bounds_children(self):
        """Nodes whose bounds this node's auto-computed bounds combine."""
        return ()

    def _graph_children(self):
        """Nodes below this one in the graph: children, or a Link's SharedGroup."""
        return ()

    def _compute_local_bounds(self, children_contributions) -> Bounds | None:
        """Auto-computed local bounds from the children's contributions (override)."""
        return None

    def _contribution(self) -> Bounds | None:
        """What this node adds to its parent's bounds, in the parent's coordinates."""
        return self._bounds_cache

    def _invalidate_bounds(self) -> None:
        """Mark this node's bounds stale, and every ancestor's (through Links too).

        An ancestor whose bounds are already stale is not walked past (its own
        ancestors are stale too), so the walk ends even on a graph with a
        cycle through a Link (Java3D accepts one until compile, getBounds or
        going live).
        """
        self._changed()
        self._invalidate_bounds_quietly()

    def _invalidate_bounds_quietly(self) -> None:
        """:meth:`_invalidate_bounds` without the change notification (a batched pose write tells the
        renderers itself, once for all its groups)."""
        if not self._bounds_valid and self._contrib_cache is None and getattr(self, "_links", None) is None:
            parent = self._parent_node()
            if parent is None or not parent._bounds_valid:
                return  # stale already, and nothing above to walk: the walk below would change nothing
        stack = [self]
        while stack:
            node = stack.pop()
            node._bounds_valid = False
            node._bounds_cache = None
            node._contrib_cache = None
            parent = node._parent_node()
            if parent is not None and parent._bounds_valid:
                stack.append(parent)
            links = getattr(node, "_links", None)
            if links is not None:
                stack.extend(link for link in links if link._bounds_valid)

    # -- transforms ----------------------------------------------------------
    def _local_to_vworld_matrix(self) -> np.ndarray:
        """Product of the transforms of the TransformGroups above this node."""
        matrix = _IDENTITY
        parent = self._parent_node()
        last = self
        while parent is not None:
            tg = getattr(parent, "_transform", None)
            if tg is not None:
                matrix = tg._m @ matrix
            last = parent
            parent = parent._parent_node()
        if getattr(last, "_links", None) is not None:
            raise IllegalSharingException(
                f"{describe(self)} is a descendant of a SharedGroup: its local-to-vworld transform "
                "depends on which Link is followed"
            )
        return matrix

    def get_local_to_vworld(self, path_or_t=None, t: Transform3D | None = None) -> Transform3D:
        """The composite transform from this node's coordinates to the virtual world.

        ``get_local_to_vworld([t])``: fills ``t`` when given and returns it (or
        a new Transform3D).  For a node that is not live it is computed as if
        the graph were attached at a Locale's origin (Java3D 1.4+).  Raises
        RestrictedAccessException for a compiled node that is not live,
        IllegalSharingException under a SharedGroup.  A TransformGroup's own
        transform is not included (it applies to its children).

        ``get_local_to_vworld(path[, t])`` (Java's ``getLocalToVworld(SceneGraphPath,
        Transform3D)``): the transform along one particular path, for a node
        under a SharedGroup.  ``path`` is a :class:`~scenegraph.SceneGraphPath`
        whose Locale is the one the graph is attached to, whose terminal node
        is this node, and whose nodes list the Links followed from the Locale
        (other nodes of the path may be listed too, in order).  Raises
        RestrictedAccessException if this node is not live,
        CapabilityNotSetException without ALLOW_LOCAL_TO_VWORLD_READ,
        IllegalSharingException if this node is not under a SharedGroup, and
        IllegalArgumentException if the path does not lead from its Locale to
        this node.
        """
        if hasattr(path_or_t, "_matrix_of"):  # a SceneGraphPath (nodes.scene_graph_path is above this module)
            return self._path_local_to_vworld(path_or_t, t)
        if path_or_t is not None:
            if t is not None:
                raise TypeError(
                    "getLocalToVworld takes (t) or (SceneGraphPath, t), "
                    f"got a {type(path_or_t).__name__} first"
                )
            t = path_or_t
        if t is not None and not isinstance(t, Transform3D):
            raise TypeError(
                f"getLocalToVworld: t must be a Transform3D or a SceneGraphPath, got {type(t).__name__}"
            )
        self._check_cap(Node.ALLOW_LOCAL_TO_VWORLD_READ, "getLocalToVworld")
        if self._compiled and not self._live_count:
            raise RestrictedAccessException(
                f"{describe(self)}: local to vworld transform is undefined for a node that is "
                "compiled but not live"
            )
        matrix = self._local_to_vworld_matrix()
        if t is None:
            return Transform3D(matrix)
        t.set(Transform3D(matrix))
        return t

    local_to_vworld = property(lambda self: self.get_local_to_vworld(), doc="Read-only.")

    def _path_local_to_vworld(self, path, t: Transform3D | None) -> Transform3D:
        if not self._live_count:
            raise RestrictedAccessException(
                f"{describe(self)}: getLocalToVworld(SceneGraphPath, t) needs a live node"
            )
        self._require_cap(Node.ALLOW_LOCAL_TO_VWORLD_READ, "getLocalToVworld")
        if t is not None and not isinstance(t, Transform3D):
            raise TypeError(f"getLocalToVworld(path, t): t must be a Transform3D, got {type(t).__name__}")
        if getattr(self._root(), "_links", None) is None:
            raise IllegalSharingException(
                f"{describe(self)} is not under a SharedGroup: use getLocalToVworld(t) without a path"
            )
        matrix = Transform3D(path._matrix_of(self))
        if t is None:
            return matrix
        t.set(matrix)
        return t

    # -- cloneTree (see clone.py) -----------------------------------------------------------
    def clone_tree(self, *args, **kwargs) -> "Node":
        """Java3D ``cloneTree``: a copy of the subgraph below (and including) this node.

        The overloads of Java3D: ``clone_tree()`` (= ``clone_tree(False, False)``),
        ``clone_tree(force_duplicate)``, ``clone_tree(force_duplicate,
        allow_dangling_references)``, and each of these with a
        :class:`NodeReferenceTable` first.  Node components are shared by the
        copies unless ``force_duplicate`` or their ``duplicateOnCloneTree`` flag
        asks for a copy; capability bits, user data and names are copied; a
        Link's SharedGroup is kept (not copied); references to nodes (light and
        fog scopes, bounding leaves) are moved to the copies of those nodes.
        The copy is neither live nor compiled.

        Raises
        ------
        RestrictedAccessException
            If this node is live or compiled (or a node below it is compiled).
        SceneGraphCycleException
            If the subgraph has a cycle (through Links).
        DanglingReferenceException
            If a copied node refers to a node outside the subgraph and
            ``allow_dangling_references`` is false (with it, the copy keeps
            referring to the original node).
        """
        return _clone_tree(self, args, kwargs)

    def clone_node(self, force_duplicate: bool = False) -> "Node":
        """Java3D ``cloneNode``: a new node of this kind with this node's state (not its children).

        cloneTree calls it for every node; every concrete node class defines
        it (a user subclass overrides it to make an instance of its own class
        and call :meth:`duplicate_node` on it).  Applications call
        :meth:`clone_tree` instead.
        """
        raise NotImplementedError(
            f"{type(self).__name__}: cloneNode must be defined in every Node subclass "
            "(make the new node, call its duplicateNode(this, forceDuplicate), return it)"
        )

    def duplicate_node(self, original_node: "Node", force_duplicate: bool = False) -> None:
        """Java3D ``duplicateNode``: copy ``original_node``'s state into this (new) node.

        Capability bits (with their isFrequent hints), user data, name,
        pickable and collidable flags, bounds and bounds auto-compute, and what
        the class adds; node components are shared or copied by the cloneTree
        rules.  Children are not copied (cloneTree adds the copies of the
        children).  A user subclass that overrides it calls
        ``super().duplicate_node(original_node, force_duplicate)`` first.

        Raises RestrictedAccessException if ``original_node`` (or this node) is
        live or compiled, TypeError if it is not of this node's kind.
        """
        check_duplicable(self, original_node, "duplicateNode")
        force = as_flag(force_duplicate, "duplicateNode: forceDuplicate")
        with scope():
            self._duplicate_attributes(original_node, force)

    def _duplicate_attributes(self, original: "Node", force_duplicate: bool) -> None:
        """Copy ``original``'s state into this node; each class extends it with its own."""
        if original._live_count or original._compiled:
            state = "live" if original._live_count else "compiled"
            raise RestrictedAccessException(f"{describe(original)}: cannot clone a {state} node")
        self._duplicate_scene_graph_object(original)
        self._pickable = original._pickable
        self._collidable = original._collidable
        self._bounds_auto = original._bounds_auto
        self._user_bounds = original._user_bounds.clone() if original._user_bounds is not None else None
        self._invalidate_bounds()

    def _clone_as(self, cls, force_duplicate) -> "Node":
        """``cloneNode`` of the library classes: ``cls()``, then :meth:`duplicate_node`."""
        node = cls()
        node.duplicate_node(self, force_duplicate)
        return node

    def _clone_children(self):
        """The children cloneTree copies below this node's copy (a Link's SharedGroup is not one)."""
        return ()

    def _append_cloned_child(self, child) -> None:
        raise TypeError(f"{describe(self)}: a {type(self).__name__} cannot take the copies of children")

    def _release_clone(self) -> None:
        """Undo what this copy of a failed cloneTree registered on objects it shares with the original.

        Nothing here; a Link drops itself from its SharedGroup, a Shape3D from its geometries.
        """

    #: Why this node may not be below a SharedGroup (IllegalSharingException), or None if it may.
    _UNSHAREABLE: str | None = None

    #: How many Links reference a SharedGroup: only they can close a cycle, so while there are
    #: none :func:`check_cycles` has nothing to walk (Link keeps the count).
    _targeted_links = 0

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_parent(self):
        """Java3D ``NodeRetained`` state, for the renderer.

        The parent Group, or None (Java3D ``getParent`` without its capability check).
        """
        return self._parent_node()

    @python_only
    def render_bounds(self):
        """Java3D ``NodeRetained`` state, for the renderer.

        The local bounds the renderer tests lights and fogs against: the user bounds, or the computed ones
        (``getBounds`` without the capability check or the copy; do not modify).
        """
        return _local_bounds(self)


class Leaf(Node):
    """Java3D ``Leaf``: a node with no children (abstract)."""


#: Counts the calls of :func:`_local_bounds` that computed something: while it stands still, no node's
#: bounds became valid and no TransformGroup cached a contribution (what a batched pose write invalidates).
BOUNDS_EPOCH = [0]


def _local_bounds(node: Node) -> Bounds | None:
    """The node's local bounds, computing stale ones bottom-up without recursion."""
    if node._bounds_valid:
        return node._bounds_cache
    BOUNDS_EPOCH[0] += 1
    stack = [(node, False)]
    while stack:
        current, expanded = stack.pop()
        if current._bounds_valid:
            continue
        if not current._bounds_auto:
            current._bounds_cache = current._user_bounds
            current._bounds_valid = True
            continue
        kids = [k for k in current._bounds_children() if k is not None]
        if not expanded:
            stale = [k for k in kids if not k._bounds_valid]
            if stale:
                stack.append((current, True))
                stack.extend((k, False) for k in stale)
                continue
        current._bounds_cache = current._compute_local_bounds([k._contribution() for k in kids])
        current._bounds_valid = True
    return node._bounds_cache


def combine_into_sphere(contributions) -> BoundingSphere:
    """Java3D group bounds: an empty BoundingSphere combined with each child's contribution.

    As ``GroupRetained.getBounds`` does, children are combined last to first
    (a sphere combine depends on the order); a contribution may be a tuple of
    bounds (a Shape3D contributes each geometry's box in turn, as
    ``Shape3DRetained.computeCombineBounds`` does).
    """
    sphere = BoundingSphere()
    sphere.set_radius(-1.0)
    for bounds in reversed(contributions):
        if isinstance(bounds, tuple):
            for part in bounds:
                sphere.combine(part)
        elif bounds is not None:
            sphere.combine(bounds)
    return sphere


def check_cycles(root: Node) -> None:
    """Raise SceneGraphCycleException if the graph below ``root`` (following Links) has a cycle.

    Only Links can close a cycle (addChild refuses an ancestor), so the walk is
    skipped entirely while no Link in the process references a SharedGroup.
    """
    if not Node._targeted_links:
        return
    on_path: set[int] = set()
    done: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, leaving = stack.pop()
        key = id(node)
        if leaving:
            on_path.discard(key)
            done.add(key)
            continue
        if key in on_path:
            raise SceneGraphCycleException(
                f"{describe(node)}: the scene graph contains a cycle (through a Link); "
                "cannot compile, make live or compute bounds of it"
            )
        if key in done:
            continue
        on_path.add(key)
        stack.append((node, True))
        for child in node._graph_children():
            if child is not None:
                if id(child) in on_path:
                    raise SceneGraphCycleException(
                        f"{describe(child)}: the scene graph contains a cycle (through a Link); "
                        "cannot compile, make live or compute bounds of it"
                    )
                stack.append((child, False))


# -- cloneTree (Java3D Node.cloneTree; the shared machinery is scenegraph.core.clone) ---------------
def _clone_tree(root, args: tuple, kwargs: dict):
    """``Node.clone_tree`` with Java's six overloads; see :mod:`scenegraph.core.clone` for the rules."""
    table = None
    if args and isinstance(args[0], NodeReferenceTable):
        table, args = args[0], args[1:]
    elif args and args[0] is None:
        args = args[1:]
    names = ("force_duplicate", "allow_dangling_references")
    if len(args) > 2:
        raise TypeError(
            "cloneTree takes ([referenceTable,] [forceDuplicate[, allowDanglingReferences]]), "
            f"got {len(args)} flag arguments"
        )
    values = dict(zip(names, args))
    for key, value in kwargs.items():
        if key == "reference_table" and table is None:
            table = value
            continue
        if key not in names:
            raise TypeError(f"cloneTree() got an unexpected keyword argument {key!r}")
        if key in values:
            raise TypeError(f"cloneTree() got multiple values for argument {key!r}")
        values[key] = value
    force = as_flag(values.get("force_duplicate", False), "cloneTree: forceDuplicate")
    allow = as_flag(values.get("allow_dangling_references", False), "cloneTree: allowDanglingReferences")
    if table is None:
        table = NodeReferenceTable()
    elif not isinstance(table, NodeReferenceTable):
        raise TypeError(f"cloneTree: referenceTable must be a NodeReferenceTable, got {type(table).__name__}")

    if root._live_count or root._compiled:
        state = "live" if root._live_count else "compiled"
        raise RestrictedAccessException(
            f"{describe(root)}: cannot cloneTree a {state} subgraph; clone it before it is made live "
            "or compiled"
        )
    check_cycles(root)

    mapping: dict[int, tuple] = {}
    table._set(allow, mapping)
    try:
        return _copy_subgraph(root, force, table, mapping)
    except BaseException:
        _release([pair[1] for pair in mapping.values()])
        raise


def _release(copies) -> None:
    """Undo what the copies of a failed cloneTree registered on the objects they share with the originals."""
    for copy in copies:
        copy._release_clone()


def _copy_subgraph(root, force: bool, table: NodeReferenceTable, mapping: dict):
    """Steps 2 to 4 of :mod:`scenegraph.core.clone`: copy every node, then update their references."""
    result = None
    with scope(mapping):
        stack = [(root, None)]
        while stack:
            original, parent_copy = stack.pop()
            if original is None:
                parent_copy._append_cloned_child(None)
                continue
            copy = original.clone_node(force)
            if not isinstance(copy, Node):
                raise TypeError(f"{describe(original)}: cloneNode returned {copy!r}, which is not a Node")
            mapping[id(original)] = (original, copy)
            if parent_copy is None:
                result = copy
            else:
                parent_copy._append_cloned_child(copy)
            children = original._clone_children()
            if children:
                stack.extend((child, copy) for child in reversed(children))
        for original, copy in list(mapping.values()):
            try:
                copy.update_node_references(table)
            except DanglingReferenceException as exc:
                where = describe(original)
                raise DanglingReferenceException(f"{exc} (it is referenced by {where})") from None
    return result
