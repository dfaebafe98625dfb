"""Group, BranchGroup and SharedGroup: children, and Java3D's rules for changing them.

The rules (Java3D ``Group``, ``GroupRetained.checkValidChild``): a node has at
most one parent (:class:`MultipleParentException`); a SharedGroup is never a
child (reference it through a :class:`~scenegraph.nodes.leaf.Link`); once a group is live or
compiled only BranchGroups may be added, inserted, replaced or removed, and
only with the group's ALLOW_CHILDREN_EXTEND / ALLOW_CHILDREN_WRITE bit and the
BranchGroup's ALLOW_DETACH bit.

Every operation checks everything first and changes nothing when it raises:
the children, parents, live and compiled states, cached bounds and the change
notifications a renderer sees are as they were (``moveTo`` included: the
branch stays where it was when the move is refused).

Differences from Java3D: adding a group to itself or to one of its
descendants (``addChild``, ``insertChild``, ``setChild``, ``moveTo``) raises
:class:`SceneGraphCycleException` at once; Java3D's
``GroupRetained.checkValidChild`` only refuses a child that already has a
parent (:class:`MultipleParentException`, which is still raised first here, as
for a group that is added to itself while it has a parent) and lets the
cycle be found later, at compile, getBounds or when the graph goes live.  A
cycle through a Link is accepted while the graph is not live, as in Java3D,
and found at compile, getBounds, cloneTree or when it goes live.  ``None``
children are kept, as in Java3D, and skipped by every traversal; as in Java3D
a live or compiled group takes only BranchGroups, so there None can be neither
added nor removed (RestrictedAccessException).
"""

from __future__ import annotations

import weakref

from .._naming import python_only
from ..bounds._bounds import Bounds
from ..exceptions import (
    IllegalArgumentException,
    IllegalSharingException,
    MultipleParentException,
    RestrictedAccessException,
    SceneGraphCycleException,
)
from .node import Node, check_cycles, combine_into_sphere
from ..core.scene_graph_object import Enumeration, _change_live, _mark_compiled, describe, notify

__all__ = ["Group", "BranchGroup", "SharedGroup", "make_live", "make_not_live", "check_can_go_live"]


def make_live(node: Node) -> None:
    """Make ``node``'s subgraph live: check it first (cycles, shared-group rules)."""
    check_can_go_live(node)
    _change_live(node, +1)


def check_can_go_live(node: Node) -> None:
    """What :func:`make_live` refuses (SceneGraphCycleException, IllegalSharingException); changes nothing."""
    check_cycles(node)
    _check_sharing(node)


def make_not_live(node: Node) -> None:
    _change_live(node, -1)


def _reaches(start: Node, target: Node) -> bool:
    """Whether ``target`` is ``start`` or below it (through children and Links)."""
    stack, seen = [start], set()
    while stack:
        node = stack.pop()
        if node is target:
            return True
        if id(node) not in seen:
            seen.add(id(node))
            stack.extend(c for c in node._graph_children() if c is not None)
    return False


def _check_sharing(root: Node, shared: bool = False) -> None:
    """Java3D forbids some leaves under a SharedGroup (IllegalSharingException).

    ``shared``: ``root`` is to be placed below a SharedGroup.
    """
    stack = [(root, shared or isinstance(root, SharedGroup))]
    seen = set()
    while stack:
        node, shared = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if shared and node._UNSHAREABLE:
            raise IllegalSharingException(f"{describe(node)}: {node._UNSHAREABLE}")
        for child in node._graph_children():
            if child is not None:
                stack.append((child, shared or isinstance(child, SharedGroup)))


class Group(Node):
    """Java3D ``Group``: a node with an ordered list of children."""

    ALLOW_CHILDREN_READ = 12
    ALLOW_CHILDREN_WRITE = 13
    ALLOW_CHILDREN_EXTEND = 14
    ALLOW_COLLISION_BOUNDS_READ = 15
    ALLOW_COLLISION_BOUNDS_WRITE = 16
    _READ_CAPS = (12, 15)

    def __init__(self) -> None:
        super().__init__()
        self._children: list[Node | None] = []
        self._collision_bounds = None
        self._alternate_collision_target = False

    # -- validation (Java3D's order: Group's checks, then GroupRetained.checkValidChild) --------
    def _check_new_child(self, child, what: str, cap: int, moving: bool = False) -> None:
        """The checks that need no graph walk; ``moving``: a moveTo, the child may have a parent."""
        if child is not None and not isinstance(child, Node):
            raise TypeError(f"{describe(self)}: {what} takes a Node, got {type(child).__name__}")
        if isinstance(child, SharedGroup):
            raise IllegalArgumentException(
                f"{describe(self)}: {what}({describe(child)}): a SharedGroup must be referenced through a Link node"
            )
        if self._live_count or self._compiled:
            if not isinstance(child, BranchGroup):
                got = describe(child) if child is not None else "None"
                raise RestrictedAccessException(
                    f"{describe(self)} is {'live' if self._live_count else 'compiled'}: {what} "
                    f"accepts only a BranchGroup, got {got}"
                )
            self._check_cap(cap, what)
        if child is None:
            return
        if not moving and (child._parent_node() is not None or getattr(child, "_locale", None) is not None):
            where = describe(child._parent_node()) if child._parent_node() is not None else "a Locale"
            raise MultipleParentException(
                f"{describe(self)}: {what}({describe(child)}): the child already has a parent ({where}); "
                "detach it first, or share it with SharedGroup + Link"
            )
        self._check_not_ancestor(child, what)

    def _check_not_ancestor(self, child, what: str) -> None:
        """SceneGraphCycleException if ``child`` is this group or one of its ancestors."""
        # a node without children has no descendants: only this group itself can be it
        ancestor = self if child is self or getattr(child, "_children", None) else None
        while ancestor is not None:
            if ancestor is child:
                why = "a group cannot be its own child" if child is self else "it is an ancestor of the group"
                raise SceneGraphCycleException(
                    f"{describe(self)}: {what}({describe(child)}) would make a cycle: {why}"
                )
            ancestor = ancestor._parent_node()

    def _check_goes_live(self, child, what: str) -> None:
        """What making ``child`` live below this live group would refuse, checked before anything changes."""
        check_cycles(child)
        if Node._targeted_links and _reaches(child, self):
            raise SceneGraphCycleException(
                f"{describe(self)}: {what}({describe(child)}) would close a cycle: this group is reached "
                "again from the new child through a Link"
            )
        _check_sharing(child, shared=getattr(self._root(), "_links", None) is not None)

    def _check_removable(self, child, what: str) -> None:
        """Live or compiled: a BranchGroup child with ALLOW_DETACH, and this group's ALLOW_CHILDREN_WRITE."""
        if not (self._live_count or self._compiled):
            return
        if not isinstance(child, BranchGroup):
            got = describe(child) if child is not None else "a None child"
            raise RestrictedAccessException(
                f"{describe(self)} is {'live' if self._live_count else 'compiled'}: {what} can only "
                f"remove a BranchGroup, not {got}"
            )
        self._check_cap(Group.ALLOW_CHILDREN_WRITE, what)
        child._check_cap(BranchGroup.ALLOW_DETACH, f"{what} (removing this BranchGroup from its parent)")

    def _index(self, index, what: str, extra: int = 0) -> int:
        if isinstance(index, bool) or not isinstance(index, int):
            raise TypeError(f"{describe(self)}: {what} index must be an int, got {index!r}")
        if not 0 <= index < len(self._children) + extra:
            raise IndexError(
                f"{describe(self)}: {what} index {index} out of range (the group has {len(self._children)} children)"
            )
        return index

    # -- attach / detach (the one place that links and unlinks) -------------
    def _attach(self, child, index: int, replace: bool, what: str) -> None:
        """Check that ``child`` may go live here (when this group is live), then link it."""
        if child is not None and self._live_count:
            self._check_goes_live(child, what)
        self._link(child, index, replace)

    def _link(self, child, index: int, replace: bool) -> None:
        """Put ``child`` at ``index`` (every check done: nothing here can fail)."""
        old = self._children[index] if replace else None
        if replace:
            self._children[index] = child
        else:
            self._children.insert(index, child)
        if old is not None:
            self._detach_child(old)
        if child is not None:
            child._set_parent(self)
            if self._live_count:
                _change_live(child, +1)
                notify("attached", child, self)
        self._invalidate_bounds()

    def _detach_child(self, child) -> None:
        child._set_parent(None)
        if self._live_count:
            make_not_live(child)
            notify("detached", child, self)

    # -- Java3D API --------------------------------------------------------
    def add_child(self, child: Node | None) -> None:
        """Append a child (ALLOW_CHILDREN_EXTEND and a BranchGroup child when live/compiled)."""
        self._check_new_child(child, "addChild", Group.ALLOW_CHILDREN_EXTEND)
        self._attach(child, len(self._children), replace=False, what="addChild")

    def insert_child(self, child: Node | None, index: int) -> None:
        """Insert a child before ``index`` (0..numChildren)."""
        index = self._index(index, "insertChild", extra=1)
        self._check_new_child(child, "insertChild", Group.ALLOW_CHILDREN_WRITE)
        self._attach(child, index, replace=False, what="insertChild")

    def set_child(self, child: Node | None, index: int) -> None:
        """Replace the child at ``index`` (live or compiled: the old child is checked as by removeChild)."""
        index = self._index(index, "setChild")
        old = self._children[index]
        if old is child:
            return
        self._check_new_child(child, "setChild", Group.ALLOW_CHILDREN_WRITE)
        if old is not None:
            self._check_removable(old, "setChild")
        self._attach(child, index, replace=True, what="setChild")

    def remove_child(self, index_or_child) -> None:
        """Remove a child by index, or by node (Java3D 1.3; a node that is not a child is ignored)."""
        if isinstance(index_or_child, Node):
            index = self._index_of(index_or_child)
            if index < 0:
                return
        else:
            index = self._index(index_or_child, "removeChild")
        self._check_removable(self._children[index], "removeChild")
        self._remove_at(index)

    def _remove_at(self, index: int) -> None:
        """Unlink the child at ``index`` (checks are the caller's)."""
        child = self._children.pop(index)
        if child is not None:
            self._detach_child(child)
        self._invalidate_bounds()

    def remove_all_children(self) -> None:
        """Remove every child (each must be a detachable BranchGroup when live/compiled).

        Every child is checked before the first is removed.
        """
        for child in self._children:
            self._check_removable(child, "removeAllChildren")
        children, self._children = self._children, []
        for child in children:
            if child is not None:
                self._detach_child(child)
        self._invalidate_bounds()

    def move_to(self, branch_group: "BranchGroup") -> None:
        """Detach ``branch_group`` from wherever it is and append it to this group.

        Everything is checked before the branch is detached: this group's
        ALLOW_CHILDREN_EXTEND and the branch's ALLOW_DETACH when this group is
        live or compiled (Java3D ``Group.moveTo``), what ``detach`` needs, and
        that the branch is not this group or an ancestor of it
        (SceneGraphCycleException, see the module docstring).  A refused move
        leaves the branch where it was.
        """
        if not isinstance(branch_group, BranchGroup):
            raise TypeError(f"{describe(self)}: moveTo takes a BranchGroup, got {type(branch_group).__name__}")
        if self._live_count or self._compiled:
            self._check_cap(Group.ALLOW_CHILDREN_EXTEND, "moveTo")
            branch_group._require_cap(BranchGroup.ALLOW_DETACH, "moveTo (detaching this BranchGroup)")
        branch_group._check_detach("moveTo")
        self._check_new_child(branch_group, "moveTo", Group.ALLOW_CHILDREN_EXTEND, moving=True)
        if self._live_count:
            self._check_goes_live(branch_group, "moveTo")
        branch_group._unlink()
        self._link(branch_group, len(self._children), replace=False)

    def get_child(self, index: int) -> Node | None:
        self._check_cap(Group.ALLOW_CHILDREN_READ, "getChild")
        return self._children[self._index(index, "getChild")]

    def num_children(self) -> int:
        self._check_cap(Group.ALLOW_CHILDREN_READ, "numChildren")
        return len(self._children)

    def _index_of(self, child) -> int:
        for i, c in enumerate(self._children):
            if c is child:
                return i
        return -1

    def index_of_child(self, child: Node | None) -> int:
        """Index of ``child`` (compared by identity), or -1."""
        self._check_cap(Group.ALLOW_CHILDREN_READ, "indexOfChild")
        return self._index_of(child)

    def get_all_children(self) -> Enumeration:
        """A snapshot of the children (a Java Enumeration that is also a Python sequence)."""
        self._check_cap(Group.ALLOW_CHILDREN_READ, "getAllChildren")
        return Enumeration(self._children)

    children = property(lambda self: tuple(self.get_all_children()), doc="Read-only tuple of the children.")

    def __len__(self) -> int:
        return self.num_children()

    def __iter__(self):
        return iter(self.get_all_children())

    def set_collision_bounds(self, bounds) -> None:
        self._check_cap(Group.ALLOW_COLLISION_BOUNDS_WRITE, "setCollisionBounds")
        self._collision_bounds = _valid_bounds(self, bounds, "setCollisionBounds")
        self._changed()

    def get_collision_bounds(self):
        self._check_cap(Group.ALLOW_COLLISION_BOUNDS_READ, "getCollisionBounds")
        return self._collision_bounds.clone() if self._collision_bounds is not None else None

    def set_alternate_collision_target(self, target: bool) -> None:
        self._alternate_collision_target = bool(target)

    def get_alternate_collision_target(self) -> bool:
        return self._alternate_collision_target

    # -- cloneTree -----------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Group":
        """Java3D ``cloneNode``: a new Group with this one's state, without children (cloneTree adds them)."""
        return self._clone_as(Group, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        bounds = original._collision_bounds
        self._collision_bounds = bounds.clone() if bounds is not None else None
        self._alternate_collision_target = original._alternate_collision_target
        # as Java3D: drop any child the constructor made (a Primitive builds its parts)
        for child in self._children:
            if child is not None:
                child._set_parent(None)
        self._children = []
        self._invalidate_bounds()

    def _clone_children(self):
        return self._children

    def _append_cloned_child(self, child) -> None:
        """Append a child known to be fresh (no parent, not live; this group neither live nor compiled),
        without addChild's checks: what cloneTree and the model loaders build with."""
        self._children.append(child)
        if child is not None:
            child._set_parent(self)
            self._invalidate_bounds()

    _append_fresh_child = _append_cloned_child

    # -- internals used by bounds, liveness, traversal ------------------------
    def _graph_children(self):
        return self._children

    def _live_refs(self):
        return self._children

    def _bounds_children(self):
        return self._children

    def _compute_local_bounds(self, contributions):
        return combine_into_sphere(contributions)

    def _render_children(self):
        """Children in the order (and selection) a renderer draws them."""
        return [c for c in self._children if c is not None]

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_children(self) -> list:
        """Java3D ``GroupRetained`` state, for the renderer.

        The children as the renderer walks them: the live list, not a copy (entries may be None).  Java3D
        ``GroupRetained.children``; no capability is checked (the renderer's read).  Do not modify the list.
        """
        return self._children


#: Filled by scenegraph.nodes._picking (above this module): {"pick": pick(root, java_name, pick_shape)}.
_PICKING: dict = {}


class BranchGroup(Group):
    """Java3D ``BranchGroup``: the root of a subgraph that can be compiled, attached and detached."""

    ALLOW_DETACH = 17

    def __init__(self) -> None:
        super().__init__()
        self._locale = None

    def compile(self) -> None:
        """Freeze the branch: from now on every node of it obeys its capability bits.

        Raises RestrictedAccessException on a live branch and
        SceneGraphCycleException on a cycle; compiling twice is a no-op.

        Differences from Java3D: no structural optimisation happens here
        (Java3D may merge shapes and flatten static TransformGroups); the
        renderer batches what it can instead.
        """
        _compile_root(self, "BranchGroup")

    def clone_node(self, force_duplicate: bool = False) -> "BranchGroup":
        """Java3D ``cloneNode``: a new BranchGroup with this one's state (not attached anywhere)."""
        return self._clone_as(BranchGroup, force_duplicate)

    def detach(self) -> None:
        """Remove this branch from its parent Group or Locale.

        When live (or compiled) this needs ALLOW_DETACH, and a live parent Group
        needs ALLOW_CHILDREN_WRITE.  A branch with no parent is left as it is.
        """
        self._check_detach("detach")
        self._unlink()

    # -- picking (implemented in scenegraph.nodes._picking) ---------------------------------------
    def pick_all(self, *args):
        """Java3D ``pickAll(PickShape)``: SceneGraphPaths of every pickable Shape3D whose world bounds meet
        ``pick_shape``, or None.  IllegalStateException if this BranchGroup is not live.

        ``pickAll(mode, flags, pickShape)`` (Java3D 1.4): a list of :class:`PickInfo`, or None."""
        return _PICKING["pick"](self, "pickAll", *args)

    def pick_all_sorted(self, *args):
        """Java3D ``pickAllSorted(PickShape)``: as :meth:`pick_all`, closest first, or None; also
        ``(mode, flags, pickShape)``: PickInfos, closest first."""
        return _PICKING["pick"](self, "pickAllSorted", *args)

    def pick_closest(self, *args):
        """Java3D ``pickClosest(PickShape)``: the SceneGraphPath of the closest hit, or None; also
        ``(mode, flags, pickShape)``: its PickInfo."""
        return _PICKING["pick"](self, "pickClosest", *args)

    def pick_any(self, *args):
        """Java3D ``pickAny(PickShape)``: the SceneGraphPath of one hit, or None; also
        ``(mode, flags, pickShape)``: its PickInfo."""
        return _PICKING["pick"](self, "pickAny", *args)

    def _check_detach(self, what: str) -> None:
        if self._live_count or self._compiled:
            self._check_cap(BranchGroup.ALLOW_DETACH, what)
        parent = self._parent_node()
        if parent is not None and (parent._live_count or parent._compiled):
            parent._check_cap(Group.ALLOW_CHILDREN_WRITE, f"{what} (of a child BranchGroup)")

    def _unlink(self) -> None:
        """Take this branch from its parent Group or Locale (checks are the caller's)."""
        parent = self._parent_node()
        if parent is not None:
            parent._remove_at(parent._index_of(self))
        elif self._locale is not None:
            self._locale._remove(self)


class SharedGroup(Group):
    """Java3D ``SharedGroup``: a subgraph used in several places through Link nodes.

    It is never a child itself; each :class:`~scenegraph.nodes.leaf.Link`
    that references it draws it there.  It is live while any live Link
    references it.
    """

    ALLOW_LINK_READ = 17
    _READ_CAPS = (17,)

    def __init__(self) -> None:
        super().__init__()
        self._links = weakref.WeakSet()

    def compile(self) -> None:
        """Same rules as :meth:`BranchGroup.compile`."""
        _compile_root(self, "SharedGroup")

    def clone_node(self, force_duplicate: bool = False) -> "SharedGroup":
        """Java3D ``cloneNode``: a new SharedGroup with this one's state (no Link references it yet)."""
        return self._clone_as(SharedGroup, force_duplicate)

    def get_links(self) -> tuple:
        """The Links that reference this SharedGroup (ALLOW_LINK_READ when live)."""
        self._check_cap(SharedGroup.ALLOW_LINK_READ, "getLinks")
        return tuple(self._links)

    links = property(lambda self: self.get_links(), doc="Read-only: get_links().")


def _valid_bounds(node: Node, bounds, what: str):
    """A copy of ``bounds`` (None allowed); TypeError naming ``node`` for anything but a Bounds."""
    if bounds is None:
        return None
    if not isinstance(bounds, Bounds):
        raise TypeError(f"{describe(node)}: {what} takes a Bounds or None, got {type(bounds).__name__}")
    return bounds.clone()


def _compile_root(root: Group, kind: str) -> None:
    if root._live_count:
        raise RestrictedAccessException(f"{describe(root)}: cannot compile a live {kind}")
    if root._compiled:
        return
    check_cycles(root)
    _mark_compiled(root)
