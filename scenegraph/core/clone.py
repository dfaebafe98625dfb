"""cloneTree: Java3D's machinery for copying a subgraph (``Node.cloneTree`` and friends).

``node.clone_tree()`` copies the subgraph below ``node`` (Java3D ``Node.cloneTree``):

1. It refuses a live or compiled subgraph (RestrictedAccessException) and one
   with a cycle through Links (SceneGraphCycleException).
2. It walks the subgraph (with an explicit stack: graphs may be deep) and asks
   every node for a copy of itself with ``clone_node(force_duplicate)``; a Group's
   copy gets the copies of its children, in order.  ``clone_node`` makes a new
   node and calls ``duplicate_node(original, force_duplicate)``, which copies
   the node's own state: capability bits (and their isFrequent hints), user
   data, name, then what each class adds (a TransformGroup's transform, a
   Switch's whichChild and mask, a Shape3D's geometry list and appearance ...).
3. A NodeComponent referenced by a copied node is *shared* (the copy refers to
   the same object) unless ``force_duplicate`` is true or the component - or,
   for an Appearance/Texture/TextureUnitState, one of its own components - has
   ``duplicateOnCloneTree`` set; then it is copied with
   ``clone_node_component(force_duplicate)``.  Every original is copied at most
   once per cloneTree, so components shared in the original are shared among
   the copies too.
4. Every copy (node or component) then gets ``update_node_references(table)``:
   a node that refers to other nodes (a Light's or Fog's scope Groups and
   bounding leaf, a Background's bounding leaf) looks each one up with
   ``table.get_new_object_reference(old)``.  A node inside the cloned
   subgraph maps to its copy; one outside it raises DanglingReferenceException,
   or - with ``allowDanglingReferences`` - is kept as it is.

A Link's SharedGroup is not copied: the copy references the same SharedGroup
(as in Java3D).  The copies are neither live nor compiled.  A cloneTree that
raises part way (a compiled node below, a dangling reference) leaves the
originals as they were: the copies made so far drop what they registered on
shared objects (a SharedGroup's Links, a Geometry's Shape3Ds).

This module holds the machinery every scene-graph object shares (the reference table, the
sharing rules, copying a component's state); the walk over the nodes of a subgraph (steps 1, 2 and
4) is ``Node.clone_tree`` in :mod:`scenegraph.nodes.node`, above the core.

For user subclasses the Java3D protocol carries over: override ``clone_node``
(or ``cloneNode``) to make an instance of your class and call
``duplicate_node`` on it; override ``duplicate_node`` to copy your own fields
(call ``super().duplicate_node(original, force_duplicate)`` first), and
``update_node_references`` if your node refers to other nodes.  Use
:func:`get_node_component` there to follow the sharing rules for a component.
"""

from __future__ import annotations

import numbers
import weakref

import numpy as np

from .._naming import JavaNames
from ..bounds._bounds import Bounds
from ..exceptions import DanglingReferenceException, RestrictedAccessException
from ..math.transform3d import Transform3D
from ._describe import describe

__all__ = ["NodeReferenceTable", "get_node_component"]


class NodeReferenceTable(JavaNames):
    """Java3D ``NodeReferenceTable``: maps the originals of a cloneTree to their copies.

    ``NodeReferenceTable()`` makes an empty table; pass it to
    ``clone_tree(table, ...)`` to keep it, and every copy's
    ``update_node_references(table)`` receives it.  Whatever the table held
    before is dropped when a cloneTree starts.
    """

    def __init__(self) -> None:
        self._mapping: dict[int, tuple] = {}
        self._allow_dangling = False

    def _set(self, allow_dangling: bool, mapping: dict) -> None:
        self._allow_dangling = bool(allow_dangling)
        self._mapping = mapping

    def get_new_object_reference(self, old_reference):
        """The copy of ``old_reference`` made by the cloneTree, found by identity.

        If the object was not copied (it is outside the cloned subgraph), this
        raises DanglingReferenceException, or returns ``old_reference`` itself
        when the cloneTree was called with ``allowDanglingReferences``.
        """
        hit = self._mapping.get(id(old_reference))
        if hit is not None and hit[0] is old_reference:
            return hit[1]
        if self._allow_dangling:
            return old_reference
        raise DanglingReferenceException(
            f"cloneTree: {describe(old_reference)} is referenced from the cloned subgraph but is not part "
            "of it; clone a subgraph that contains it, or pass allowDanglingReferences=True to keep the "
            "reference to the original"
        )


# -- the table of the copy in progress ------------------------------------------------------------
# Java3D hangs it on the original (``nodeHashtable``); here it is a stack, so a cloneTree run from
# inside another one (Background geometry) gets its own table.
_tables: list[dict] = []


class _Scope:
    """``with _Scope(mapping)`` makes ``mapping`` current; ``_Scope()`` reuses the current one or makes one."""

    __slots__ = ("_mapping", "_pushed")

    def __init__(self, mapping: dict | None = None) -> None:
        self._mapping = mapping
        self._pushed = False

    def __enter__(self) -> dict:
        if self._mapping is None and _tables:
            return _tables[-1]
        mapping = {} if self._mapping is None else self._mapping
        _tables.append(mapping)
        self._pushed = True
        return mapping

    def __exit__(self, *exc) -> None:
        if self._pushed:
            _tables.pop()


def scope(mapping: dict | None = None) -> _Scope:
    return _Scope(mapping)


def get_node_component(component, force_duplicate: bool):
    """The component a copy should reference in place of ``component`` (Java3D ``getNodeComponent``).

    ``component`` itself (shared) unless ``force_duplicate`` is true or the
    component asks to be duplicated (its ``duplicateOnCloneTree``, or one of
    its own components'); then its copy, made once per cloneTree.
    """
    if component is None:
        return None
    if not (force_duplicate or component._duplicate_child()):
        return component
    with scope() as mapping:
        hit = mapping.get(id(component))
        if hit is not None and hit[0] is component:
            return hit[1]
        copy = component.clone_node_component(force_duplicate)
        mapping[id(component)] = (component, copy)
        return copy


def as_flag(value, what: str) -> bool:
    if isinstance(value, (bool, np.bool_, numbers.Integral)):
        return bool(value)
    raise TypeError(f"{what} must be a bool, got {type(value).__name__} {value!r}")


def check_duplicable(copy, original, what: str) -> None:
    """``copy`` may take ``original``'s state: same library class, and neither live nor compiled."""
    library = next((k for k in type(copy).__mro__ if k.__module__.startswith("scenegraph.")), type(copy))
    if not isinstance(original, library):
        raise TypeError(
            f"{describe(copy)}: {what} needs a {library.__name__} to copy, got {type(original).__name__}"
        )
    if copy._live_count or copy._compiled:
        raise RestrictedAccessException(
            f"{describe(copy)}: {what}: cannot copy into a live or compiled object"
        )


# -- copying a component's state -------------------------------------------------------------------
# SceneGraphObject state that a copy does not take over (or takes over explicitly).
_BASE_KEYS = frozenset(
    {"_caps", "_caps_infrequent", "_live_count", "_compiled", "_user_data", "_name", "_revision",
     "_duplicate_on_clone_tree"}
)  # fmt: skip
# State that is about the original's place in a running program, not its value.
_RESET = {"_in_updater": False, "_bbox": None, "_bbox_valid": False, "_used_by_off_screen": False}


def clone_value(value):
    """A copy of one piece of component state: containers and arrays copied, values and objects kept.

    numpy arrays, lists, dicts, sets and tuples are copied (their items
    too); Bounds are cloned and Transform3Ds copied; a WeakSet (a registry of
    users, such as a Geometry's Shape3Ds) starts empty.  Anything else -
    numbers, strings, images, node components, user objects - is shared.
    """
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, list):
        return [clone_value(v) for v in value]
    if type(value) is tuple:
        return tuple(clone_value(v) for v in value)
    if isinstance(value, dict):
        return {k: clone_value(v) for k, v in value.items()}
    if isinstance(value, (set, frozenset)):
        return type(value)(value)
    if isinstance(value, weakref.WeakSet):
        return weakref.WeakSet()
    if isinstance(value, Bounds):
        return value.clone()
    if isinstance(value, Transform3D):
        return Transform3D(value)
    return value


def copy_component_state(copy, original) -> None:
    """Give ``copy`` every attribute of ``original`` but the SceneGraphObject ones, by :func:`clone_value`."""
    for key, value in original.__dict__.items():
        if key in _BASE_KEYS:
            continue
        copy.__dict__[key] = _RESET[key] if key in _RESET else clone_value(value)


def blank(cls):
    """An instance of ``cls`` made without running its constructor (its state is copied in next)."""
    obj = cls.__new__(cls)
    obj._caps = cls._DEFAULT_CAPS
    obj._caps_infrequent = 0
    obj._live_count = 0
    obj._compiled = False
    obj._user_data = None
    obj._name = None
    obj._revision = 0
    return obj
