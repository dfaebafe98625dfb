"""Leaf nodes of the core: Shape3D, Link and ViewPlatform."""

from __future__ import annotations

from .._naming import python_only
from ..bounds._bounds import BoundingBox
from ..exceptions import IllegalArgumentException, SceneGraphCycleException
from ..components.appearance import Appearance
from ..components.geometry import Geometry
from ..core.clone import get_node_component
from .group import SharedGroup, _reaches, _valid_bounds, check_can_go_live, make_not_live
from .node import Leaf, Node
from ..core.scene_graph_object import Enumeration, _change_live, describe, notify

__all__ = ["Shape3D", "Link", "ViewPlatform"]


class Shape3D(Leaf):
    """Java3D ``Shape3D``: a list of geometries drawn with one Appearance.

    The geometry list starts as ``[None]`` (one empty slot), as in Java3D; all
    geometries of one shape must be of one kind (points, lines, polygons, Rasters or Text3D).
    Auto-computed bounds are the BoundingBox of the geometries.
    """

    ALLOW_GEOMETRY_READ = 12
    ALLOW_GEOMETRY_WRITE = 13
    ALLOW_APPEARANCE_READ = 14
    ALLOW_APPEARANCE_WRITE = 15
    ALLOW_COLLISION_BOUNDS_READ = 16
    ALLOW_COLLISION_BOUNDS_WRITE = 17
    ALLOW_APPEARANCE_OVERRIDE_READ = 18
    ALLOW_APPEARANCE_OVERRIDE_WRITE = 19
    _READ_CAPS = (12, 14, 16, 18)

    def __init__(self, geometry: Geometry | None = None, appearance=None) -> None:
        super().__init__()
        self._geometries: list[Geometry | None] = [None]
        self._appearance = None
        self._collision_bounds = None
        self._appearance_override = False
        if geometry is not None:
            self._put_geometry(self._valid_geometry(geometry, "Shape3D(geometry)"), 0, replace=True)
        if appearance is not None:
            self._appearance = self._valid_appearance(appearance)

    # -- validation --------------------------------------------------------
    def _valid_geometry(self, geometry, what: str, ignore_index: int | None = None):
        if geometry is None:
            return None
        if not isinstance(geometry, Geometry):
            raise TypeError(f"{describe(self)}: {what} takes a Geometry, got {type(geometry).__name__}")
        for i, other in enumerate(self._geometries):
            if other is not None and i != ignore_index and other._equivalence != geometry._equivalence:
                raise IllegalArgumentException(
                    f"{describe(self)}: {what}: {type(geometry).__name__} ({geometry._equivalence}) cannot join "
                    f"{type(other).__name__} ({other._equivalence}); one Shape3D holds one kind of geometry"
                )
        return geometry

    def _valid_appearance(self, appearance):
        if appearance is not None and not isinstance(appearance, Appearance):
            raise TypeError(f"{describe(self)}: setAppearance takes an Appearance, got {type(appearance).__name__}")
        return appearance

    def _index(self, index, what: str, extra: int = 0) -> int:
        if isinstance(index, bool) or not isinstance(index, int):
            raise TypeError(f"{describe(self)}: {what} index must be an int, got {index!r}")
        if not 0 <= index < len(self._geometries) + extra:
            raise IndexError(
                f"{describe(self)}: {what} index {index} out of range ({len(self._geometries)} geometries)"
            )
        return index

    def _put_geometry(self, geometry, index: int, replace: bool) -> None:
        old = self._geometries[index] if replace else None
        if replace:
            self._geometries[index] = geometry
        else:
            self._geometries.insert(index, geometry)
        if old is not None and old not in self._geometries:
            old._shapes.discard(self)
        if geometry is not None:
            geometry._shapes.add(self)
        self._swap_ref(old, geometry)
        self._invalidate_bounds()

    # -- geometry list ----------------------------------------------------
    def set_geometry(self, geometry: Geometry | None, index: int = 0) -> None:
        """Replace the geometry at ``index`` (default 0)."""
        self._check_cap(Shape3D.ALLOW_GEOMETRY_WRITE, "setGeometry")
        index = self._index(index, "setGeometry")
        self._put_geometry(self._valid_geometry(geometry, "setGeometry", ignore_index=index), index, replace=True)

    def get_geometry(self, index: int = 0) -> Geometry | None:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_READ, "getGeometry")
        return self._geometries[self._index(index, "getGeometry")]

    def add_geometry(self, geometry: Geometry | None) -> None:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_WRITE, "addGeometry")
        self._put_geometry(self._valid_geometry(geometry, "addGeometry"), len(self._geometries), replace=False)

    def insert_geometry(self, geometry: Geometry | None, index: int) -> None:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_WRITE, "insertGeometry")
        index = self._index(index, "insertGeometry", extra=1)
        self._put_geometry(self._valid_geometry(geometry, "insertGeometry"), index, replace=False)

    def remove_geometry(self, index_or_geometry) -> None:
        """Remove by index, or the first occurrence of a Geometry (ignored if absent)."""
        self._check_cap(Shape3D.ALLOW_GEOMETRY_WRITE, "removeGeometry")
        if isinstance(index_or_geometry, Geometry):
            index = self._index_of(index_or_geometry)
            if index < 0:
                return
        else:
            index = self._index(index_or_geometry, "removeGeometry")
        old = self._geometries.pop(index)
        if old is not None and old not in self._geometries:
            old._shapes.discard(self)
        self._swap_ref(old, None)
        self._invalidate_bounds()

    def remove_all_geometries(self) -> None:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_WRITE, "removeAllGeometries")
        while self._geometries:
            old = self._geometries.pop()
            if old is not None:
                old._shapes.discard(self)
            self._swap_ref(old, None)
        self._invalidate_bounds()

    def num_geometries(self) -> int:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_READ, "numGeometries")
        return len(self._geometries)

    def _index_of(self, geometry) -> int:
        return next((i for i, g in enumerate(self._geometries) if g is geometry), -1)

    def index_of_geometry(self, geometry: Geometry) -> int:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_READ, "indexOfGeometry")
        return self._index_of(geometry)

    def get_all_geometries(self) -> Enumeration:
        self._check_cap(Shape3D.ALLOW_GEOMETRY_READ, "getAllGeometries")
        return Enumeration(self._geometries)

    geometry = property(lambda self: self.get_geometry(), lambda self, v: self.set_geometry(v))

    # -- appearance ---------------------------------------------------------
    def set_appearance(self, appearance) -> None:
        self._check_cap(Shape3D.ALLOW_APPEARANCE_WRITE, "setAppearance")
        appearance = self._valid_appearance(appearance)
        old, self._appearance = self._appearance, appearance
        self._swap_ref(old, appearance)
        self._changed()

    def get_appearance(self):
        self._check_cap(Shape3D.ALLOW_APPEARANCE_READ, "getAppearance")
        return self._appearance

    appearance = property(lambda self: self.get_appearance(), lambda self, v: self.set_appearance(v))

    def set_appearance_override_enable(self, flag: bool) -> None:
        self._check_cap(Shape3D.ALLOW_APPEARANCE_OVERRIDE_WRITE, "setAppearanceOverrideEnable")
        self._appearance_override = bool(flag)
        self._changed()

    def get_appearance_override_enable(self) -> bool:
        self._check_cap(Shape3D.ALLOW_APPEARANCE_OVERRIDE_READ, "getAppearanceOverrideEnable")
        return self._appearance_override

    def set_collision_bounds(self, bounds) -> None:
        self._check_cap(Shape3D.ALLOW_COLLISION_BOUNDS_WRITE, "setCollisionBounds")
        self._collision_bounds = _valid_bounds(self, bounds, "setCollisionBounds")
        self._changed()

    def get_collision_bounds(self):
        self._check_cap(Shape3D.ALLOW_COLLISION_BOUNDS_READ, "getCollisionBounds")
        return self._collision_bounds.clone() if self._collision_bounds is not None else None

    # -- cloneTree ----------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Shape3D":
        """Java3D ``cloneNode``: a new Shape3D with this one's geometry list and appearance.

        The geometries and the appearance are shared unless ``force_duplicate``
        or their ``duplicateOnCloneTree`` asks for copies (Java3D ``Node.cloneTree``).
        """
        return self._clone_as(Shape3D, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        for geometry in self._geometries:
            if geometry is not None:
                geometry._shapes.discard(self)
        self._geometries = [get_node_component(g, force_duplicate) for g in original._geometries]
        for geometry in self._geometries:
            if geometry is not None:
                geometry._shapes.add(self)
        self._appearance = get_node_component(original._appearance, force_duplicate)
        bounds = original._collision_bounds
        self._collision_bounds = bounds.clone() if bounds is not None else None
        self._appearance_override = original._appearance_override
        self._invalidate_bounds()

    def _release_clone(self) -> None:
        """A copy of a failed cloneTree leaves the user lists of the geometries it shares."""
        for geometry in self._geometries:
            if geometry is not None:
                geometry._shapes.discard(self)

    # -- internals ----------------------------------------------------------
    def _live_refs(self):
        return [*self._geometries, self._appearance]

    def _contribution(self):
        """Each geometry's box, in order: what a parent group combines (``Shape3DRetained``)."""
        if not self._bounds_auto:
            return self._bounds_cache
        boxes = (g._bounding_box() for g in self._geometries if g is not None)
        return tuple(b for b in boxes if b is not None)

    def _compute_local_bounds(self, contributions):
        box = BoundingBox()
        box.set_lower(float("inf"), float("inf"), float("inf"))
        box.set_upper(float("-inf"), float("-inf"), float("-inf"))
        for geometry in self._geometries:
            if geometry is not None:
                gbox = geometry._bounding_box()
                if gbox is not None:
                    box.combine(gbox)
        return box

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_parts(self) -> tuple:
        """Java3D ``Shape3DRetained`` state, for the renderer.

        ``(geometries, appearance)`` as drawn: the live geometry list (entries may be None; do not modify it)
        and the Appearance or None (Java3D ``Shape3DRetained.geometryList`` / ``appearance``); no capability
        is checked (the renderer's read).
        """
        return self._geometries, self._appearance


class Link(Leaf):
    """Java3D ``Link``: draws a SharedGroup at this place in the tree.

    A Link may close a cycle (a Link below the SharedGroup it references)
    while the graph is not live, as in Java3D; compile, getBounds, cloneTree
    and going live then raise SceneGraphCycleException.
    On a live Link, ``setSharedGroup`` refuses such a SharedGroup at once.
    """

    ALLOW_SHARED_GROUP_READ = 12
    ALLOW_SHARED_GROUP_WRITE = 13
    _READ_CAPS = (12,)

    def __init__(self, shared_group: SharedGroup | None = None) -> None:
        super().__init__()
        self._shared = None
        if shared_group is not None:
            self._link_to(self._valid(shared_group))

    def _valid(self, shared_group):
        if shared_group is not None and not isinstance(shared_group, SharedGroup):
            raise TypeError(f"{describe(self)}: setSharedGroup takes a SharedGroup, got {type(shared_group).__name__}")
        return shared_group

    def _link_to(self, shared_group) -> None:
        old = self._shared
        if old is not None:
            old._links.discard(self)
            Node._targeted_links -= 1
        self._shared = shared_group
        if shared_group is not None:
            shared_group._links.add(self)
            Node._targeted_links += 1

    def set_shared_group(self, shared_group: SharedGroup | None) -> None:
        """Reference another SharedGroup (or none); ALLOW_SHARED_GROUP_WRITE when live or compiled.

        On a live Link the new SharedGroup is checked before anything changes:
        SceneGraphCycleException if this Link is below it (or it holds a cycle),
        IllegalSharingException if it holds a node that may not be shared.
        """
        self._check_cap(Link.ALLOW_SHARED_GROUP_WRITE, "setSharedGroup")
        shared_group = self._valid(shared_group)
        old = self._shared
        if old is shared_group:
            return
        if self._live_count and shared_group is not None:
            self._check_goes_live(shared_group)
        self._link_to(shared_group)
        if self._live_count:
            if shared_group is not None:
                _change_live(shared_group, +1)
            if old is not None:
                make_not_live(old)
            notify("relinked", self, old)
        self._invalidate_bounds()

    def _check_goes_live(self, shared_group: SharedGroup) -> None:
        check_can_go_live(shared_group)
        if _reaches(shared_group, self):
            raise SceneGraphCycleException(
                f"{describe(self)}: setSharedGroup({describe(shared_group)}) would close a cycle: "
                "this Link is below that SharedGroup"
            )

    def get_shared_group(self) -> SharedGroup | None:
        self._check_cap(Link.ALLOW_SHARED_GROUP_READ, "getSharedGroup")
        return self._shared

    shared_group = property(lambda self: self.get_shared_group(), lambda self, v: self.set_shared_group(v))

    def clone_node(self, force_duplicate: bool = False) -> "Link":
        """Java3D ``cloneNode``: a new Link to the *same* SharedGroup (cloneTree never copies it)."""
        return self._clone_as(Link, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._link_to(original._shared)
        self._invalidate_bounds()

    def _release_clone(self) -> None:
        """A copy of a failed cloneTree no longer references the SharedGroup (nor counts as a Link to it)."""
        self._link_to(None)

    def __del__(self):
        if getattr(self, "_shared", None) is not None:
            Node._targeted_links -= 1

    def _graph_children(self):
        return (self._shared,) if self._shared is not None else ()

    _bounds_children = _graph_children
    _live_refs = _graph_children

    def _compile_refs(self):
        return ()

    def _compute_local_bounds(self, contributions):
        return contributions[0].clone() if contributions and contributions[0] is not None else None

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_shared(self):
        """Java3D ``LinkRetained`` state, for the renderer.

        The SharedGroup drawn at this Link, or None (``getSharedGroup`` without its capability check).
        """
        return self._shared


class ViewPlatform(Leaf):
    """Java3D ``ViewPlatform``: where a View looks from (the camera's node in the tree).

    Defaults: view attach policy ``NOMINAL_HEAD``, activation radius 62 (in
    ViewPlatform coordinates).  A ViewPlatform cannot be placed under a
    SharedGroup (IllegalSharingException when the graph goes live).
    """

    ALLOW_POLICY_READ = 12
    ALLOW_POLICY_WRITE = 13
    _READ_CAPS = (12,)
    _UNSHAREABLE = "a ViewPlatform cannot be under a SharedGroup"
    NOMINAL_HEAD = 0
    NOMINAL_FEET = 1
    NOMINAL_SCREEN = 2

    def __init__(self) -> None:
        super().__init__()
        self._attach_policy = ViewPlatform.NOMINAL_HEAD
        self._activation_radius = 62.0
        self._views = []

    def set_view_attach_policy(self, policy: int) -> None:
        self._check_cap(ViewPlatform.ALLOW_POLICY_WRITE, "setViewAttachPolicy")
        if policy not in (ViewPlatform.NOMINAL_HEAD, ViewPlatform.NOMINAL_FEET, ViewPlatform.NOMINAL_SCREEN):
            raise IllegalArgumentException(
                f"{describe(self)}: view attach policy must be NOMINAL_HEAD, NOMINAL_FEET or NOMINAL_SCREEN, got {policy!r}"
            )
        self._attach_policy = policy
        self._changed()

    def get_view_attach_policy(self) -> int:
        self._check_cap(ViewPlatform.ALLOW_POLICY_READ, "getViewAttachPolicy")
        return self._attach_policy

    def set_activation_radius(self, radius: float) -> None:
        radius = float(radius)
        if not radius >= 0.0:
            raise IllegalArgumentException(f"{describe(self)}: activation radius must be >= 0, got {radius}")
        self._activation_radius = radius
        self._changed()

    def get_activation_radius(self) -> float:
        return self._activation_radius

    def clone_node(self, force_duplicate: bool = False) -> "ViewPlatform":
        """Java3D ``cloneNode``: a new ViewPlatform with this one's policy and activation radius (no View)."""
        return self._clone_as(ViewPlatform, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._attach_policy = original._attach_policy
        self._activation_radius = original._activation_radius

    view_attach_policy = property(
        lambda self: self.get_view_attach_policy(), lambda self, v: self.set_view_attach_policy(v)
    )
    activation_radius = property(
        lambda self: self.get_activation_radius(), lambda self, v: self.set_activation_radius(v)
    )


