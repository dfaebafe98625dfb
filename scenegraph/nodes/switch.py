"""Switch (with Java's BitSet for its child mask) and OrderedGroup."""

from __future__ import annotations

from typing import Iterable

from .._naming import python_only
from ..exceptions import IllegalArgumentException, IllegalStateException
from .group import Group
from ..core.scene_graph_object import describe

__all__ = ["BitSet", "Switch", "OrderedGroup"]


class BitSet:
    """``java.util.BitSet``, as far as Switch masks need it.

    ``set(i)``, ``clear(i)``, ``get(i)``, ``set(i, value)``, ``cardinality()``,
    ``length()``, iteration over the set indices, equality.  Switch also accepts
    a Python set/list of indices, a sequence of booleans, or an int bit mask.
    """

    __slots__ = ("_bits",)

    def __init__(self, bits: Iterable[int] | int | None = None) -> None:
        self._bits = 0
        if bits is not None and not isinstance(bits, int):
            for i in bits:
                self.set(i)

    @staticmethod
    def _idx(i) -> int:
        if isinstance(i, bool) or not isinstance(i, int) or i < 0:
            raise IndexError(f"BitSet index must be an int >= 0, got {i!r}")
        return i

    def set(self, i: int, value: bool = True) -> None:
        if value:
            self._bits |= 1 << self._idx(i)
        else:
            self.clear(i)

    def clear(self, i: int | None = None) -> None:
        if i is None:
            self._bits = 0
        else:
            self._bits &= ~(1 << self._idx(i))

    def get(self, i: int) -> bool:
        return bool(self._bits >> self._idx(i) & 1)

    def cardinality(self) -> int:
        return bin(self._bits).count("1")

    def length(self) -> int:
        return self._bits.bit_length()

    def __iter__(self):
        bits, i = self._bits, 0
        while bits:
            if bits & 1:
                yield i
            bits >>= 1
            i += 1

    def __eq__(self, other) -> bool:
        return isinstance(other, BitSet) and other._bits == self._bits

    def __hash__(self):
        return hash(self._bits)

    def __repr__(self) -> str:
        return "BitSet({" + ", ".join(map(str, self)) + "})"

    @classmethod
    def coerce(cls, value, what: str) -> "BitSet":
        """A BitSet from a BitSet, an int mask, indices, or a sequence of booleans."""
        out = cls()
        if isinstance(value, BitSet):
            out._bits = value._bits
        elif isinstance(value, int) and not isinstance(value, bool):
            if value < 0:
                raise ValueError(f"{what}: an int child mask must be >= 0, got {value}")
            out._bits = value
        else:
            try:
                items = list(value)
            except TypeError:
                raise TypeError(f"{what}: expected a BitSet, int mask or iterable, got {value!r}") from None
            if items and all(isinstance(v, bool) for v in items):
                for i, v in enumerate(items):
                    out.set(i, v)
            else:
                for i in items:
                    out.set(i)
        return out


class Switch(Group):
    """Java3D ``Switch``: draws none, one, all, or a masked set of its children.

    The default is ``CHILD_NONE``: a new Switch draws nothing.  Its bounds, too,
    combine only the selected children (as Java3D's ``SwitchRetained``).

    Differences from Java3D: a ``whichChild`` below ``CHILD_MASK`` (-3) is
    rejected with IllegalArgumentException instead of being kept.
    """

    ALLOW_SWITCH_READ = 17
    ALLOW_SWITCH_WRITE = 18
    _READ_CAPS = (17,)
    CHILD_NONE = -1
    CHILD_ALL = -2
    CHILD_MASK = -3

    def __init__(self, which_child: int = CHILD_NONE, child_mask=None) -> None:
        super().__init__()
        self._which = self._valid_which(which_child)
        self._mask = BitSet.coerce(child_mask, "Switch(childMask)") if child_mask is not None else BitSet()

    def _valid_which(self, which) -> int:
        if isinstance(which, bool) or not isinstance(which, int):
            raise TypeError(f"{describe(self)}: whichChild must be an int, got {which!r}")
        if which < Switch.CHILD_MASK:
            raise IllegalArgumentException(
                f"{describe(self)}: whichChild {which} is neither a child index nor CHILD_NONE/ALL/MASK"
            )
        return which

    def set_which_child(self, child: int) -> None:
        self._check_cap(Switch.ALLOW_SWITCH_WRITE, "setWhichChild")
        self._which = self._valid_which(child)
        self._invalidate_bounds()

    def get_which_child(self) -> int:
        self._check_cap(Switch.ALLOW_SWITCH_READ, "getWhichChild")
        return self._which

    def set_child_mask(self, child_mask) -> None:
        self._check_cap(Switch.ALLOW_SWITCH_WRITE, "setChildMask")
        self._mask = BitSet.coerce(child_mask, f"{describe(self)}.setChildMask")
        self._invalidate_bounds()

    def get_child_mask(self) -> BitSet:
        self._check_cap(Switch.ALLOW_SWITCH_READ, "getChildMask")
        return BitSet.coerce(self._mask, "getChildMask")

    which_child = property(lambda self: self.get_which_child(), lambda self, v: self.set_which_child(v))
    child_mask = property(lambda self: self.get_child_mask(), lambda self, v: self.set_child_mask(v))

    def clone_node(self, force_duplicate: bool = False) -> "Switch":
        """Java3D ``cloneNode``: a new Switch with this one's whichChild and child mask."""
        return self._clone_as(Switch, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._which = original._which
        self._mask = BitSet.coerce(original._mask, "cloneNode")

    def current_child(self):
        """The child at whichChild, or None when whichChild < 0 or past the last child."""
        self._check_cap(Group.ALLOW_CHILDREN_READ, "currentChild")
        if 0 <= self._which < len(self._children):
            return self._children[self._which]
        return None

    def _selected(self):
        which, kids = self._which, self._children
        if which == Switch.CHILD_ALL:
            return list(kids)
        if which == Switch.CHILD_MASK:
            return [c for i, c in enumerate(kids) if self._mask.get(i)]
        if 0 <= which < len(kids):
            return [kids[which]]
        return []

    def _bounds_children(self):
        return self._selected()

    def _render_children(self):
        return [c for c in self._selected() if c is not None]

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_selected(self) -> list:
        """Java3D ``SwitchRetained`` state, for the renderer.

        The children drawn now, as ``whichChild`` / ``childMask`` select them (Java3D
        ``SwitchRetained.updateSwitchChild``); no capability is checked (the renderer's read).
        """
        return self._selected()


class OrderedGroup(Group):
    """Java3D ``OrderedGroup``: children drawn in index order, or in ``childIndexOrder``.

    ``setChildIndexOrder`` takes None or a permutation of ``0..numChildren-1``.
    With an order set, ``addChild`` and ``moveTo`` append the new index to it and
    ``removeChild`` drops the index (renumbering the rest); ``insertChild``
    raises IllegalStateException (as in Java3D).
    """

    ALLOW_CHILD_INDEX_ORDER_READ = 17
    ALLOW_CHILD_INDEX_ORDER_WRITE = 18
    _READ_CAPS = (17,)

    def __init__(self) -> None:
        super().__init__()
        self._order: list[int] | None = None

    def _valid_order(self, order, count: int) -> list[int] | None:
        if order is None:
            return None
        order = [int(i) for i in order]
        if sorted(order) != list(range(count)):
            raise IllegalArgumentException(
                f"{describe(self)}: childIndexOrder {order} is not a permutation of 0..{count - 1}"
            )
        return order

    def set_child_index_order(self, child_index_order) -> None:
        self._check_cap(OrderedGroup.ALLOW_CHILD_INDEX_ORDER_WRITE, "setChildIndexOrder")
        self._order = self._valid_order(child_index_order, len(self._children))
        self._changed()

    def get_child_index_order(self) -> list[int] | None:
        self._check_cap(OrderedGroup.ALLOW_CHILD_INDEX_ORDER_READ, "getChildIndexOrder")
        return list(self._order) if self._order is not None else None

    child_index_order = property(
        lambda self: self.get_child_index_order(), lambda self, v: self.set_child_index_order(v)
    )

    def clone_node(self, force_duplicate: bool = False) -> "OrderedGroup":
        """Java3D ``cloneNode``: a new OrderedGroup with this one's childIndexOrder."""
        return self._clone_as(OrderedGroup, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._order = list(original._order) if original._order is not None else None

    def add_child(self, child, child_index_order=None) -> None:
        """Append a child; with ``childIndexOrder`` (Java3D 1.3) also set the new order."""
        if child_index_order is not None:
            order = self._valid_order(child_index_order, len(self._children) + 1)
            if self._live_count or self._compiled:
                self._check_cap(OrderedGroup.ALLOW_CHILD_INDEX_ORDER_WRITE, "addChild(child, order)")
            super().add_child(child)
            self._order = order
        else:
            super().add_child(child)
            if self._order is not None:
                self._order.append(len(self._children) - 1)
        self._changed()

    def move_to(self, branch_group) -> None:
        """Java3D ``moveTo``: as Group's; with an order set, the new last index is appended to it."""
        super().move_to(branch_group)
        if self._order is not None:
            self._order.append(len(self._children) - 1)

    def insert_child(self, child, index: int) -> None:
        if self._order is not None:
            raise IllegalStateException(
                f"{describe(self)}: insertChild is not allowed while a childIndexOrder is set"
            )
        super().insert_child(child, index)

    def _remove_at(self, index: int) -> None:
        super()._remove_at(index)
        if self._order is not None:
            self._order = [i - (i > index) for i in self._order if i != index]

    def remove_all_children(self) -> None:
        super().remove_all_children()
        if self._order is not None:
            self._order = []

    def _render_children(self):
        kids = self._children
        order = self._order if self._order is not None else range(len(kids))
        return [kids[i] for i in order if kids[i] is not None]

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_child_index_order(self) -> list:
        """Java3D ``OrderedGroupRetained.childIndexOrder``, for the renderer: ``(index, child)`` of the
        non-null children in drawing order (no capability is checked: the renderer's read)."""
        kids = self._children
        order = self._order if self._order is not None else range(len(kids))
        return [(i, kids[i]) for i in order if kids[i] is not None]
