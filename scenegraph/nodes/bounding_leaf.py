"""BoundingLeaf: a region placed in the scene graph, and the influencing-region helpers its users share.

A :class:`BoundingLeaf` holds a Bounds in its own local coordinates; a Light,
Fog or Background that references one uses that region, transformed by the
BoundingLeaf's local-to-vworld, *instead of* its own bounds (Java3D: "a
BoundingLeaf object overrides a Bounds object, should both objects be set").

The helpers at the bottom (:func:`region_accessors`) give Light, Fog and
Background their ``set/get_influencing_bounds`` (or ``application_bounds``)
and ``..._bounding_leaf`` pairs with Java3D's copy semantics: the Bounds
given is cloned, the getter returns a clone, and None is allowed.
"""

from __future__ import annotations

from .._naming import camel_name, python_only
from ..bounds._bounds import Bounds
from ..core._accessors import named
from .node import Leaf
from ..core.scene_graph_object import describe

__all__ = ["BoundingLeaf"]


class BoundingLeaf(Leaf):
    """Java3D ``BoundingLeaf``: a bounding region in the local coordinates of where the leaf sits.

    ``BoundingLeaf()`` has the region ``None``; ``BoundingLeaf(bounds)`` keeps
    a copy of ``bounds``.  ``set_region`` / ``get_region`` are guarded by
    ``ALLOW_REGION_WRITE`` / ``ALLOW_REGION_READ``.

    Differences from Java3D
    -----------------------
    The region reaches renderers through the light, fog or background that
    references it, at the leaf's place in the graph; a BoundingLeaf reached
    through several Links uses its first instance.
    """

    ALLOW_REGION_READ = 12
    ALLOW_REGION_WRITE = 13
    _READ_CAPS = (12,)

    def __init__(self, region: Bounds | None = None) -> None:
        super().__init__()
        self._region = _copy_bounds(self, region, "BoundingLeaf(region)")

    def set_region(self, region: Bounds | None) -> None:
        """Java3D ``setRegion``: set the bounding region (a copy is kept; None allowed)."""
        self._check_cap(BoundingLeaf.ALLOW_REGION_WRITE, "setRegion")
        self._region = _copy_bounds(self, region, "setRegion")
        self._changed()

    def get_region(self) -> Bounds | None:
        """Java3D ``getRegion``: a copy of the bounding region, or None."""
        self._check_cap(BoundingLeaf.ALLOW_REGION_READ, "getRegion")
        return self._region.clone() if self._region is not None else None

    region = property(lambda self: self.get_region(), lambda self, v: self.set_region(v))

    def clone_node(self, force_duplicate: bool = False) -> "BoundingLeaf":
        """Java3D ``cloneNode``: a new BoundingLeaf with a copy of this one's region.

        cloneTree moves the references of copied lights, fogs and backgrounds
        to the copy of a BoundingLeaf that is copied with them.
        """
        return self._clone_as(BoundingLeaf, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._region = original._region.clone() if original._region is not None else None

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_region(self):
        """Java3D ``BoundingLeafRetained`` state, for the renderer.

        The region (local Bounds, or None), without the capability check or the copy (do not modify).
        """
        return self._region


def _copy_bounds(owner, bounds, what: str):
    if bounds is None:
        return None
    if not isinstance(bounds, Bounds):
        raise TypeError(f"{describe(owner)}: {what} takes a Bounds or None, got {type(bounds).__name__}")
    return bounds.clone()


def region_accessors(stem: str, read_cap: str, write_cap: str, doc: str):
    """Guarded ``set/get_<stem>_bounds`` and ``set/get_<stem>_bounding_leaf`` pairs.

    They read and write ``self._region`` / ``self._bounding_leaf``.

    Returns the four functions (set bounds, get bounds, set leaf, get leaf),
    named so that :class:`~scenegraph._naming.JavaNames` adds their camelCase twins.
    """

    def set_bounds(self, region):
        self._check_cap(getattr(self, write_cap), camel_name(f"set_{stem}_bounds"))
        self._region = _copy_bounds(self, region, camel_name(f"set_{stem}_bounds"))
        self._changed()

    def get_bounds(self):
        self._check_cap(getattr(self, read_cap), camel_name(f"get_{stem}_bounds"))
        return self._region.clone() if self._region is not None else None

    def set_leaf(self, leaf):
        self._check_cap(getattr(self, write_cap), camel_name(f"set_{stem}_bounding_leaf"))
        if leaf is not None and not isinstance(leaf, BoundingLeaf):
            raise TypeError(f"{describe(self)}: {stem} bounding leaf must be a BoundingLeaf or None")
        self._bounding_leaf = leaf
        self._changed()

    def get_leaf(self):
        self._check_cap(getattr(self, read_cap), camel_name(f"get_{stem}_bounding_leaf"))
        return self._bounding_leaf

    names = (
        f"set_{stem}_bounds",
        f"get_{stem}_bounds",
        f"set_{stem}_bounding_leaf",
        f"get_{stem}_bounding_leaf",
    )
    docs = (
        f"Java3D ``{camel_name(names[0])}``: set the {doc} (a copy is kept; None = no region, no effect).",
        f"Java3D ``{camel_name(names[1])}``: a copy of the {doc}, or None.",
        f"Java3D ``{camel_name(names[2])}``: a BoundingLeaf whose region overrides the {doc} "
        "(None to clear).",
        f"Java3D ``{camel_name(names[3])}``: the BoundingLeaf used as the {doc}, or None.",
    )
    functions = (set_bounds, get_bounds, set_leaf, get_leaf)
    return tuple(named(fn, name, text) for fn, name, text in zip(functions, names, docs))
