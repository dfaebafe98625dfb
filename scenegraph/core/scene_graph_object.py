"""SceneGraphObject and NodeComponent: capability bits, live and compiled state.

Java3D's rule (``SceneGraphObject.isLiveOrCompiled``): capability checks apply
only while an object is live or compiled.  On a fresh object every getter and
setter works whatever its bits; once it is live (reachable from a Locale) or
compiled, a guarded access whose bit is not set raises
:class:`CapabilityNotSetException`, and the bits themselves can no longer
change (:class:`RestrictedAccessException`).  Since Java3D 1.4 every READ bit
is set by a constructor and every WRITE bit is clear.
"""

from __future__ import annotations

import weakref
from typing import Any, Iterable, Iterator

from .._naming import JavaNames, python_only
from ..exceptions import CapabilityNotSetException, RestrictedAccessException
from ._describe import describe
from .clone import as_flag, blank, check_duplicable, copy_component_state, scope

__all__ = ["SceneGraphObject", "NodeComponent", "Enumeration", "describe"]

_MAX_BIT = 63


class Enumeration:
    """A ``java.util.Enumeration`` over a snapshot, that is also a Python sequence.

    ``getAllChildren()`` and friends return one, so a ported loop
    ``while e.hasMoreElements(): e.nextElement()`` works, and so does
    ``for child in group.getAllChildren()`` or ``list(...)``.
    """

    __slots__ = ("_items", "_pos")

    def __init__(self, items: Iterable[Any]):
        self._items = tuple(items)
        self._pos = 0

    def has_more_elements(self) -> bool:
        return self._pos < len(self._items)

    def next_element(self):
        if self._pos >= len(self._items):
            raise StopIteration("Enumeration has no more elements")
        item = self._items[self._pos]
        self._pos += 1
        return item

    hasMoreElements = has_more_elements
    nextElement = next_element

    def __iter__(self) -> Iterator[Any]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __getitem__(self, i):
        return self._items[i]

    def __repr__(self) -> str:
        return f"Enumeration({list(self._items)!r})"


class SceneGraphObject(JavaNames):
    """Java3D ``SceneGraphObject``: the base of every node and node component.

    Holds the 64 capability bits (and their "is frequent" hints), the live and
    compiled state, a user-data object and a name.

    Subclasses list the bits that are set by default in ``_READ_CAPS``; the
    bits of a class and all its bases are set when an instance is created.
    """

    _READ_CAPS: tuple[int, ...] = ()
    _DEFAULT_CAPS = 0

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        mask = 0
        for klass in cls.__mro__:
            for bit in klass.__dict__.get("_READ_CAPS", ()):
                mask |= 1 << bit
        cls._DEFAULT_CAPS = mask

    def __init__(self) -> None:
        self._caps = self._DEFAULT_CAPS
        self._caps_infrequent = 0  # bit set = "not frequent"; Java's default is frequent
        self._live_count = 0
        self._compiled = False
        self._user_data: Any = None
        self._name: str | None = None
        self._revision = 0

    # -- capability bits -------------------------------------------------
    @staticmethod
    def _valid_bit(bit) -> int:
        if isinstance(bit, bool) or not isinstance(bit, int):
            raise TypeError(f"capability bit must be an int index 0..{_MAX_BIT}, got {bit!r}")
        if not 0 <= bit <= _MAX_BIT:
            raise ValueError(f"capability bit {bit} is out of range 0..{_MAX_BIT} (bits are indices, not masks)")
        return bit

    def _restrict_caps(self, what: str) -> None:
        if self._live_count or self._compiled:
            state = "live" if self._live_count else "compiled"
            raise RestrictedAccessException(
                f"{describe(self)}: cannot {what} on a {state} object; capability bits must be "
                "set before the object is made live or compiled"
            )

    def set_capability(self, bit: int) -> None:
        """Set one capability bit (an index such as ``TransformGroup.ALLOW_TRANSFORM_WRITE``)."""
        bit = self._valid_bit(bit)
        self._restrict_caps("set capability bits")
        self._caps |= 1 << bit

    def clear_capability(self, bit: int) -> None:
        """Clear one capability bit."""
        bit = self._valid_bit(bit)
        self._restrict_caps("clear capability bits")
        self._caps &= ~(1 << bit)

    def get_capability(self, bit: int) -> bool:
        """Whether a capability bit is set (always allowed)."""
        return bool(self._caps >> self._valid_bit(bit) & 1)

    def set_capability_is_frequent(self, bit: int) -> None:
        """Hint that the capability is used often (the default). Blocked only once compiled."""
        bit = self._valid_bit(bit)
        if self._compiled:
            self._restrict_caps("change capability frequency hints")
        self._caps_infrequent &= ~(1 << bit)

    def clear_capability_is_frequent(self, bit: int) -> None:
        """Hint that the capability is used rarely. Blocked only once compiled."""
        bit = self._valid_bit(bit)
        if self._compiled:
            self._restrict_caps("change capability frequency hints")
        self._caps_infrequent |= 1 << bit

    def get_capability_is_frequent(self, bit: int) -> bool:
        return not (self._caps_infrequent >> self._valid_bit(bit) & 1)

    @classmethod
    def capability_name(cls, bit: int) -> str:
        """The constant naming ``bit`` for this class (``'ALLOW_TRANSFORM_WRITE'``), or ``'bit N'``.

        Bit values overlap between unrelated classes, so the most derived
        class that defines a constant with that value wins.
        """
        for klass in cls.__mro__:
            for name, value in klass.__dict__.items():
                if (
                    (name.startswith("ALLOW_") or name.startswith("ENABLE_"))
                    and isinstance(value, int)
                    and value == bit
                ):
                    return name
        return f"bit {bit}"

    def _check_cap(self, bit: int, what: str) -> None:
        """Raise CapabilityNotSetException if live/compiled and ``bit`` is clear."""
        if (self._live_count or self._compiled) and not self._caps >> bit & 1:
            self._require_cap(bit, what)

    def _require_cap(self, bit: int, what: str) -> None:
        """Raise CapabilityNotSetException if ``bit`` is clear, whatever the state."""
        if self._caps >> bit & 1:
            return
        cls = type(self)
        cap_name = cls.capability_name(bit)
        owner = next((k.__name__ for k in cls.__mro__ if k.__dict__.get(cap_name) == bit), cls.__name__)
        cap = f"{owner}.{cap_name}"
        state = "live" if self._live_count else "compiled" if self._compiled else "not live"
        raise CapabilityNotSetException(
            f"{describe(self)} ({state}): {what} needs capability {cap} (bit {bit}), which is not set. "
            f"Call setCapability({cap}) before the object is made live or compiled."
        )

    # -- state -----------------------------------------------------------
    def is_live(self) -> bool:
        """True while the object is reachable from a Locale (or used by a live node)."""
        return self._live_count > 0

    def is_compiled(self) -> bool:
        """True once an ancestor BranchGroup or SharedGroup was compiled (stays true after detach)."""
        return self._compiled

    def is_live_or_compiled(self) -> bool:
        return bool(self._live_count or self._compiled)

    def set_user_data(self, data: Any) -> None:
        """Attach any object; no capability needed, works when live."""
        self._user_data = data

    def get_user_data(self) -> Any:
        return self._user_data

    def set_name(self, name: str | None) -> None:
        """Name the object (used in ``str()`` and in error messages); no capability needed."""
        if name is not None and not isinstance(name, str):
            raise TypeError(f"{describe(self)}: name must be a str or None, got {type(name).__name__}")
        self._name = name

    def get_name(self) -> str | None:
        return self._name

    user_data = property(lambda self: self.get_user_data(), lambda self, v: self.set_user_data(v))
    name = property(lambda self: self.get_name(), lambda self, v: self.set_name(v))
    live = property(lambda self: self.is_live(), doc="Read-only: is_live().")
    compiled = property(lambda self: self.is_compiled(), doc="Read-only: is_compiled().")

    @property
    def revision(self) -> int:
        """A counter bumped by every change of state: renderers cache by (identity, revision)."""
        return self._revision

    def _changed(self) -> None:
        self._revision += 1
        if self._live_count and _observers:
            notify("changed", self)

    # -- live/compiled propagation (iterative: graphs may be deep) ----------
    def _live_refs(self) -> Iterable["SceneGraphObject | None"]:
        """Objects this one makes live (children, components, a linked SharedGroup)."""
        return ()

    def _compile_refs(self) -> Iterable["SceneGraphObject | None"]:
        """Objects compiled along with this one (children and components, not linked groups)."""
        return self._live_refs()

    def _swap_ref(self, old, new) -> None:
        """Keep the live counts right when a live object replaces a reference."""
        if old is new:
            return
        if self._live_count:
            if new is not None:
                _change_live(new, +1)
            if old is not None:
                _change_live(old, -1)
        if self._compiled and new is not None:
            _mark_compiled(new)

    # -- cloneTree support (see clone.py) -----------------------------------
    def _duplicate_scene_graph_object(self, original: "SceneGraphObject") -> None:
        """Java3D ``duplicateSceneGraphObject``: take over the capability bits, user data and name.

        The isFrequent hints are copied too (Java3D copies the bits only).
        """
        self._caps = original._caps
        self._caps_infrequent = original._caps_infrequent
        self._user_data = original._user_data
        self._name = original._name

    def update_node_references(self, reference_table) -> None:
        """Java3D ``updateNodeReferences``: called on every copy a cloneTree made, once all exist.

        A copy that refers to other nodes replaces each reference ``old`` with
        ``reference_table.get_new_object_reference(old)``.  Does nothing here;
        Light, Fog and Background override it.  Applications do not call it.
        """

    def __str__(self) -> str:
        base = f"<{type(self).__name__} at {id(self):#x}>"
        return f"[{self._name}] {base}" if self._name else base

    __repr__ = __str__


# -- change observers: how renderers learn what changed in a live graph -------
_observers: list = []  # (weak reference to the observer object or None, function, kinds or None for all)
_by_kind: dict = {}  # kind -> the (reference, function) of the observers taking it (rebuilt after a change)


def add_observer(callback, kinds=None) -> None:
    """Register ``callback(kind, obj, other)``, called for every change of a live object.

    ``kind`` is "changed" (``obj``'s state changed: its ``revision`` was bumped),
    "attached" (``obj`` became live under ``other``, a Group or a Locale),
    "detached" (``obj`` was removed from ``other``), "relinked" (the Link
    ``obj`` now references another SharedGroup; ``other`` is the old one),
    "poses" (the PoseStore ``obj`` wrote the transforms of the groups at the
    rows ``other``) or "poses_released".  ``kinds`` (a collection of those)
    limits the calls to those kinds: a "changed" is sent on every move of a
    TransformGroup, so an observer not interested spares it a call.
    A bound method is held weakly (its object by a weak reference, its
    function as it is), so a dropped observer unregisters itself.
    """
    owner = getattr(callback, "__self__", None)
    if owner is not None:
        entry = (weakref.ref(owner), callback.__func__)
    else:
        entry = (None, callback)
    _observers.append((*entry, None if kinds is None else frozenset(kinds)))
    _by_kind.clear()


def _is(entry, callback) -> bool:
    ref, func, _kinds = entry
    if ref is None:
        return func is callback or func == callback
    return func is getattr(callback, "__func__", None) and ref() is getattr(callback, "__self__", None)


def remove_observer(callback) -> None:
    _observers[:] = [e for e in _observers if (e[0] is None or e[0]() is not None) and not _is(e, callback)]
    _by_kind.clear()


def notify(kind: str, obj, other=None) -> None:
    refs = _by_kind.get(kind)
    if refs is None:
        refs = _by_kind[kind] = tuple((r, f) for r, f, kinds in _observers if kinds is None or kind in kinds)
    dead = False
    for ref, func in refs:
        if ref is None:
            func(kind, obj, other)
            continue
        owner = ref()
        if owner is None:
            dead = True
        else:
            func(owner, kind, obj, other)
    if dead:
        _observers[:] = [e for e in _observers if e[0] is None or e[0]() is not None]
        _by_kind.clear()


def _change_live(start: SceneGraphObject, delta: int) -> list[SceneGraphObject]:
    """Add ``delta`` (+1/-1) to the live count of ``start``; recurse where it crosses zero.

    Returns the objects whose live state changed, in visit order.
    """
    changed = []
    stack = [start]
    while stack:
        obj = stack.pop()
        before = obj._live_count
        obj._live_count = before + delta
        if (delta > 0 and before == 0) or (delta < 0 and obj._live_count == 0):
            changed.append(obj)
            stack.extend(r for r in obj._live_refs() if r is not None)
    return changed


def _mark_compiled(start: SceneGraphObject) -> None:
    stack = [start]
    while stack:
        obj = stack.pop()
        if obj._compiled:
            continue
        obj._compiled = True
        stack.extend(r for r in obj._compile_refs() if r is not None)


class NodeComponent(SceneGraphObject):
    """Java3D ``NodeComponent``: data shared by reference between nodes.

    A component becomes live when a live node references it (and stays live
    while any live node does), and compiled when a compiled node references it;
    it then obeys its capability bits like a node.
    """

    def __init__(self) -> None:
        super().__init__()
        self._duplicate_on_clone_tree = False

    def set_duplicate_on_clone_tree(self, duplicate: bool) -> None:
        self._duplicate_on_clone_tree = bool(duplicate)

    def get_duplicate_on_clone_tree(self) -> bool:
        """Whether cloneTree copies this component (True) or lets the copies share it (False, the default)."""
        return self._duplicate_on_clone_tree

    def clone_node_component(self, force_duplicate: bool = False) -> "NodeComponent":
        """Java3D ``cloneNodeComponent(forceDuplicate)``: a new component of this class with this state.

        Called by cloneTree for a component it copies.  The copy has this
        component's capability bits, user data, name, duplicateOnCloneTree
        flag and data (arrays are copied; by-reference data stays shared, as in
        Java3D); its own sub-components (an Appearance's Material, a
        Texture's images ...) are shared or copied by the same rules as a
        node's.  It is neither live nor compiled.

        Raises RestrictedAccessException if ``force_duplicate`` is set and this
        component is compiled (Java3D).
        """
        copy = blank(type(self))
        copy.duplicate_node_component(self, as_flag(force_duplicate, "cloneNodeComponent: forceDuplicate"))
        return copy

    def duplicate_node_component(
        self, original_node_component: "NodeComponent", force_duplicate: bool = False
    ) -> None:
        """Java3D ``duplicateNodeComponent(original, forceDuplicate)``: copy the original's state in here.

        Called from :meth:`clone_node_component`; a user subclass that overrides
        it calls ``super().duplicate_node_component(original, force_duplicate)``
        first.  Raises RestrictedAccessException if ``force_duplicate`` is set
        and ``original`` is compiled, TypeError for a component of another class.
        """
        check_duplicable(self, original_node_component, "duplicateNodeComponent")
        force = as_flag(force_duplicate, "duplicateNodeComponent: forceDuplicate")
        with scope():
            self._duplicate_attributes(original_node_component, force)
        self._changed()

    def _duplicate_attributes(self, original: "NodeComponent", force_duplicate: bool) -> None:
        """Copy the state (see :meth:`clone_node_component`); subclasses with sub-components extend it."""
        if force_duplicate and original._compiled:
            raise RestrictedAccessException(
                f"{describe(original)}: cannot force the duplication of a compiled node component"
            )
        self._duplicate_scene_graph_object(original)
        self._live_count = 0
        self._compiled = False
        self._duplicate_on_clone_tree = original._duplicate_on_clone_tree
        copy_component_state(self, original)

    def _duplicate_child(self) -> bool:
        """Java3D ``duplicateChild``: must cloneTree copy this component (its flag, or a sub-component's)?"""
        return self._duplicate_on_clone_tree

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_components(self) -> tuple:
        """Java3D ``NodeComponentRetained`` state, for the renderer.

        The NodeComponents this one references (None entries kept): a change to any of them changes how the
        shapes using this one are drawn (an Appearance's slots, a Texture's images, ...).
        """
        return tuple(self._live_refs())
