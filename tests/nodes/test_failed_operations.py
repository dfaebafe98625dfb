"""A failed graph operation raises at once and leaves graph and frame as they were.

Each row of ``CASES`` is one (method, misuse).  The test builds a fresh
:class:`Scene` (a live universe watched by a synced SceneExtractor, plus loose,
compiled and shared graphs beside it), snapshots the state of every node
(structure, parent links, live/compiled flags, names, revisions, cached
bounds, transforms, Switch selection, Link targets, SharedGroup links,
Geometry users, Locale branch lists), makes the failing call, and checks the
snapshot is equal and that the compiler's next ``sync()`` is an empty
FrameDiff.  Two rows are also rendered before and after (``@pytest.mark.gl``).
"""

from __future__ import annotations

import signal
from dataclasses import dataclass
from typing import Callable

import numpy as np
import pytest

from scenegraph import (
    BadTransformException,
    BoundingSphere,
    BranchGroup,
    CapabilityNotSetException,
    ColoringAttributes,
    Appearance,
    DanglingReferenceException,
    DirectionalLight,
    GeometryArray,
    Group,
    IllegalArgumentException,
    IllegalSharingException,
    IllegalStateException,
    Link,
    Locale,
    MultipleParentException,
    Node,
    OrderedGroup,
    RestrictedAccessException,
    SceneGraphCycleException,
    Shape3D,
    SharedGroup,
    Switch,
    Transform3D,
    TransformGroup,
    TriangleArray,
    ViewPlatform,
    VirtualUniverse,
)
from scenegraph.render.extract import SceneExtractor
from scenegraph.nodes.node import _local_bounds

EXTEND, WRITE = Group.ALLOW_CHILDREN_EXTEND, Group.ALLOW_CHILDREN_WRITE
DETACH = BranchGroup.ALLOW_DETACH
GROUP_CLASSES = (Group, BranchGroup, TransformGroup, Switch, OrderedGroup)
# short names for the table
CYCLE, TWO_PARENTS, SHARING = SceneGraphCycleException, MultipleParentException, IllegalSharingException
NO_CAP, RESTRICTED = CapabilityNotSetException, RestrictedAccessException


@pytest.fixture(autouse=True)
def _no_hang():
    """A regression to an endless loop fails the row instead of hanging the suite."""

    def hang(signum, frame):
        raise TimeoutError("the operation did not return within 10 s (an endless loop?)")

    old = signal.signal(signal.SIGALRM, hang)
    signal.setitimer(signal.ITIMER_REAL, 10.0)
    yield
    signal.setitimer(signal.ITIMER_REAL, 0.0)
    signal.signal(signal.SIGALRM, old)


# -- building blocks ----------------------------------------------------------------------------------
def triangle(x: float = 0.0, y: float = 0.0) -> TriangleArray:
    geom = TriangleArray(3, GeometryArray.COORDINATES)
    geom.set_coordinates(0, [x - 0.15, y - 0.15, 0, x + 0.15, y - 0.15, 0, x, y + 0.15, 0])
    return geom


def shape(name: str, x: float = 0.0, y: float = 0.0, color=(1.0, 1.0, 1.0)) -> Shape3D:
    """A flat-coloured triangle at (x, y): each shape of the scene has its own place in the frame."""
    appearance = Appearance()
    appearance.set_coloring_attributes(ColoringAttributes(*color, ColoringAttributes.SHADE_FLAT))
    return named(Shape3D(triangle(x, y), appearance), name)


def named(node, name: str, *caps: int, children=()):
    node.set_name(name)
    for cap in caps:
        node.set_capability(cap)
    for child in children:
        node.add_child(child)
    return node


def moved(x: float) -> Transform3D:
    t = Transform3D()
    t.set_translation([x, 0, 0])
    return t


def carrier(name: str, *nodes) -> BranchGroup:
    """A detachable BranchGroup holding ``nodes``."""
    return named(BranchGroup(), name, DETACH, children=nodes)


def self_linked(name: str) -> SharedGroup:
    """A SharedGroup with a Link to itself below it: a cycle (not live, so accepted)."""
    sg = named(SharedGroup(), name)
    sg.add_child(named(Link(sg), name + "-link"))
    return sg


class Scene:
    """A live universe, watched by a synced SceneExtractor, and graphs beside it."""

    def __init__(self, universe: VirtualUniverse | None = None, locale: Locale | None = None) -> None:
        self.universe = universe or VirtualUniverse()
        self.locale = locale or Locale(self.universe)
        self.roots: list[Node] = []
        self._build_shared()
        self._build_live()
        self._build_beside()
        self.compiler = SceneExtractor(self.universe)
        self.compiler.sync()

    def _build_shared(self) -> None:
        self.sg_free = carrier("sg-free", shape("sg-free-shape", 0.0, 0.0, (1, 0.5, 0)))
        self.sg_group = named(Group(), "sg-group", EXTEND, WRITE, children=[self.sg_free])
        self.sg_link = named(Link(), "sg-link", Link.ALLOW_SHARED_GROUP_WRITE)
        self.sg = named(SharedGroup(), "sg", children=[self.sg_group, self.sg_link])
        self.sg_vp = named(SharedGroup(), "sg-vp", children=[named(ViewPlatform(), "shared-vp")])
        self.roots += [self.sg, self.sg_vp]

    def _build_live(self) -> None:
        self.free = carrier("free", shape("free-shape", -0.7, 0.5, (1, 0, 0)))
        self.tg = named(TransformGroup(moved(0.3)), "tg", children=[shape("tg-shape", -0.7, 0.0, (0, 1, 0))])
        self.tgw = named(TransformGroup(), "tgw", TransformGroup.ALLOW_TRANSFORM_WRITE,
                         children=[shape("tgw-shape", 0.0, 0.5, (0, 0, 1))])  # fmt: skip
        self.locked = named(BranchGroup(), "locked", children=[shape("locked-shape", 0.7, 0.5)])
        self.held = carrier("held", shape("held-shape", -0.7, -0.5, (1, 1, 0)))
        self.plain = named(Group(), "plain", children=[self.held])
        self.switch = named(Switch(0), "switch", children=[shape("on", 0.0, -0.5), shape("off", 0.7, -0.5)])
        self.link = named(Link(self.sg), "link")
        self.root = named(BranchGroup(), "root", EXTEND, WRITE, children=[
            self.free, self.tg, self.tgw, self.locked, self.plain, self.switch, self.link,
        ])  # fmt: skip
        self.other = carrier("other", shape("other-shape", 0.4, 0.0, (0, 1, 1)))
        self.locale.add_branch_graph(self.root)
        self.locale.add_branch_graph(self.other)

    def _build_beside(self) -> None:
        self.loose_leaf = named(Group(), "loose-leaf")
        self.loose_branch = carrier("loose-branch", self.loose_leaf)
        self.loose_child = named(Group(), "loose-child", children=[self.loose_branch])
        self.loose = named(Group(), "loose", children=[self.loose_child, shape("loose-shape")])
        self.empty = {cls: named(cls(), f"empty-{cls.__name__}") for cls in GROUP_CLASSES}
        self.frozen = named(BranchGroup(), "frozen", children=[named(Group(), "frozen-child")])
        self.frozen.compile()
        self.spare = carrier("spare", shape("spare-shape"))
        self.roots += [self.loose, *self.empty.values(), self.frozen, self.spare]

    def track(self, node: Node) -> Node:
        """Include a node made by a row's setup in the snapshots."""
        self.roots.append(node)
        return node

    def index(self, group: Group, child: Node) -> int:
        return group._index_of(child)


# -- the snapshot ---------------------------------------------------------------------------------------
def _record(node) -> dict:
    rec = {
        "type": type(node).__name__,
        "name": node._name,
        "parent": id(node._parent_node()) if node._parent_node() is not None else None,
        "locale": id(getattr(node, "_locale", None)),
        "live": node._live_count,
        "compiled": node._compiled,
        "revision": node._revision,
        "caps": node._caps,
        "bounds_valid": node._bounds_valid,
        "bounds": node._bounds_cache.clone() if node._bounds_cache is not None else None,
    }
    if isinstance(node, Group):
        rec["children"] = [id(c) if c is not None else None for c in node._children]
    if isinstance(node, TransformGroup):
        rec["transform"] = node._transform._m.tolist()
    if isinstance(node, Switch):
        rec["switch"] = (node._which, node._mask._bits)
    if isinstance(node, OrderedGroup):
        rec["order"] = node._order
    if isinstance(node, Link):
        rec["shared"] = id(node._shared) if node._shared is not None else None
    if isinstance(node, SharedGroup):
        rec["links"] = sorted(id(link) for link in node._links)
    if isinstance(node, Shape3D):
        rec["geometry users"] = [sorted(id(s) for s in g._shapes) for g in node._geometries if g is not None]
    return rec


def graph_state(scene: Scene) -> dict:
    """Everything a failed operation must leave alone, by node identity."""
    stack = [b for loc in scene.universe._locales for b in loc._branches] + list(scene.roots)
    state, seen = {}, set()
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        state[id(node)] = _record(node)
        stack.extend(c for c in node._graph_children() if c is not None)
    state["locales"] = [[id(b) for b in loc._branches] for loc in scene.universe._locales]
    return state


def warm_bounds(scene: Scene) -> None:
    """Compute (and cache) the bounds of every acyclic graph, so a stray invalidation shows."""
    for root in scene.locale._branches + scene.roots:
        if root._live_count:
            _local_bounds(root)
            continue
        try:
            root.get_bounds()
        except SceneGraphCycleException:
            pass  # a row's deliberately cyclic graph: its bounds cannot be computed


def differences(before: dict, after: dict) -> list[str]:
    keys = sorted(set(before) | set(after), key=str)
    out = []
    for key in keys:
        a, b = before.get(key), after.get(key)
        if a != b:
            label = (a or b).get("name") if isinstance(a or b, dict) else key
            out.append(f"{label}: {a} -> {b}")
    return out


# -- the table -------------------------------------------------------------------------------------------
@dataclass
class Case:
    method: str
    misuse: str
    call: Callable[[Scene], object]
    raises: type
    setup: Callable[[Scene], None] | None = None


# Builders of a row's argument: run by the row's setup (``new``), before the snapshot.
def _cycle_branch(s: Scene) -> BranchGroup:
    """A detachable branch with a shape of its own and a Link to the live SharedGroup ``sg``."""
    return carrier("to-sg", shape("to-sg-shape", 0.7, 0.0, (1, 0, 1)), named(Link(s.sg), "to-sg-link"))


def _vp_branch(s: Scene) -> BranchGroup:
    return carrier("with-vp", named(ViewPlatform(), "vp"))


def _inner_cycle_branch(s: Scene) -> BranchGroup:
    return carrier("inner-cycle", named(Link(self_linked("sg-cycle")), "to-cycle"))


def _shared_vp_branch(s: Scene) -> BranchGroup:
    return carrier("to-sg-vp", named(Link(s.sg_vp), "to-sg-vp-link"))


def _loose_switch(s: Scene) -> Switch:
    return named(Switch(), "loose-switch", children=[Group(), Group()])


def _ordered(s: Scene) -> OrderedGroup:
    og = named(OrderedGroup(), "ordered", children=[Group(), Group()])
    og.set_child_index_order([1, 0])
    return og


def _self_linked(s: Scene) -> SharedGroup:
    return self_linked("sg-cycle")


def _compiled_below(s: Scene) -> Group:
    """A Link, a Shape3D sharing a geometry, then a compiled branch: cloneTree fails on the third."""
    compiled = named(BranchGroup(), "compiled-below", children=[shape("compiled-shape")])
    compiled.compile()
    twin = named(Shape3D(s.loose._children[1]._geometries[0]), "twin")
    return named(Group(), "outer", children=[named(Link(s.sg), "outer-link"), twin, compiled])


def _dangling(s: Scene) -> Group:
    """A Link, then a light scoped to a group outside: cloneTree fails updating the references."""
    light = named(DirectionalLight(), "scoped-light")
    light.add_scope(s.loose_child)
    return named(Group(), "outer", children=[named(Link(s.sg), "outer-link"), light])


def new(make):
    """A setup making the row's argument ``s.new`` (tracked, so a failed call must leave it alone too)."""

    def setup(s: Scene) -> None:
        s.new = s.track(make(s))

    return setup


def carried(parent: str, make):
    """A setup making ``s.new`` with ``make`` and adding it to the group ``parent`` (live or not)."""

    def setup(s: Scene) -> None:
        s.new = make(s)
        getattr(s, parent).add_child(s.new)

    return setup


def dead_locale(s: Scene) -> None:
    s.dead = Locale(s.universe)
    s.universe.remove_locale(s.dead)


def _self_rows() -> list[Case]:
    rows = []
    for cls in GROUP_CLASSES:
        def add(s, cls=cls):
            return s.empty[cls].add_child(s.empty[cls])

        def insert(s, cls=cls):
            return s.empty[cls].insert_child(s.empty[cls], 0)

        def set_(s, cls=cls):
            return s.empty[cls].set_child(s.empty[cls], 0)

        def one_none(s, cls=cls):
            s.empty[cls].add_child(None)

        rows += [
            Case("addChild", f"itself, an empty {cls.__name__}", add, CYCLE),
            Case("insertChild", f"itself, an empty {cls.__name__}", insert, CYCLE),
            Case("setChild", f"itself, a {cls.__name__} with one None child", set_, CYCLE, one_none),
        ]  # fmt: skip
    return rows


CASES = _self_rows() + [
    # addChild
    Case("addChild", "itself, with children", lambda s: s.loose.add_child(s.loose), CYCLE),
    Case("addChild", "an ancestor", lambda s: s.loose_leaf.add_child(s.loose), CYCLE),
    Case("addChild", "a node with a parent", lambda s: s.loose.add_child(s.loose_branch), TWO_PARENTS),
    Case("addChild", "a Locale's branch", lambda s: s.loose.add_child(s.other), TWO_PARENTS),
    Case("addChild", "the live root to itself", lambda s: s.root.add_child(s.root), TWO_PARENTS),
    Case("addChild", "a SharedGroup", lambda s: s.loose.add_child(SharedGroup()), IllegalArgumentException),
    Case("addChild", "not a Node", lambda s: s.loose.add_child("shape"), TypeError),
    Case("addChild", "live, not a BranchGroup", lambda s: s.root.add_child(Shape3D()), RESTRICTED),
    Case("addChild", "live, None", lambda s: s.root.add_child(None), RESTRICTED),
    Case("addChild", "live, no EXTEND", lambda s: s.plain.add_child(BranchGroup()), NO_CAP),
    Case("addChild", "compiled, not a BranchGroup", lambda s: s.frozen.add_child(Group()),
         RESTRICTED),
    Case("addChild", "live, cycle through a Link", lambda s: s.sg_group.add_child(s.new),
         CYCLE, new(_cycle_branch)),
    Case("addChild", "live, ViewPlatform under a SharedGroup", lambda s: s.sg_group.add_child(s.new),
         SHARING, new(_vp_branch)),
    Case("addChild", "live, branch holding a Link cycle", lambda s: s.root.add_child(s.new),
         CYCLE, new(_inner_cycle_branch)),
    # insertChild
    Case("insertChild", "index past the end", lambda s: s.loose.insert_child(Group(), 5), IndexError),
    Case("insertChild", "index not an int", lambda s: s.loose.insert_child(Group(), "0"), TypeError),
    Case("insertChild", "a node with a parent", lambda s: s.loose.insert_child(s.loose_branch, 0),
         TWO_PARENTS),
    Case("insertChild", "live, no WRITE", lambda s: s.plain.insert_child(BranchGroup(), 0),
         NO_CAP),
    Case("insertChild", "live, not a BranchGroup", lambda s: s.root.insert_child(Group(), 0),
         RESTRICTED),
    Case("insertChild", "OrderedGroup with an order", lambda s: s.new.insert_child(Group(), 0),
         IllegalStateException, new(_ordered)),
    Case("insertChild", "live, cycle through a Link", lambda s: s.sg_group.insert_child(s.new, 0),
         CYCLE, new(_cycle_branch)),
    # setChild
    Case("setChild", "index out of range", lambda s: s.loose.set_child(Group(), 3), IndexError),
    Case("setChild", "a node with a parent", lambda s: s.root.set_child(s.other, 0), TWO_PARENTS),
    Case("setChild", "live, not a BranchGroup", lambda s: s.root.set_child(Group(), 0), RESTRICTED),
    Case("setChild", "live, None", lambda s: s.root.set_child(None, 0), RESTRICTED),
    Case("setChild", "live, old child without ALLOW_DETACH",
         lambda s: s.root.set_child(BranchGroup(), s.index(s.root, s.locked)), NO_CAP),
    Case("setChild", "live, old child not a BranchGroup",
         lambda s: s.root.set_child(BranchGroup(), s.index(s.root, s.tg)), RESTRICTED),
    Case("setChild", "live, no WRITE", lambda s: s.plain.set_child(BranchGroup(), 0), NO_CAP),
    Case("setChild", "live, new branch closes a Link cycle", lambda s: s.sg_group.set_child(s.new, 0),
         CYCLE, new(_cycle_branch)),
    Case("setChild", "live, ViewPlatform under a SharedGroup", lambda s: s.sg_group.set_child(s.new, 0),
         SHARING, new(_vp_branch)),
    Case("setChild", "live, branch holding a Link cycle", lambda s: s.root.set_child(s.new, 0),
         CYCLE, new(_inner_cycle_branch)),
    # removeChild(index) / removeChild(node)
    Case("removeChild(index)", "out of range", lambda s: s.loose.remove_child(7), IndexError),
    Case("removeChild(index)", "neither an int nor a Node", lambda s: s.loose.remove_child("x"), TypeError),
    Case("removeChild(index)", "live, not a BranchGroup",
         lambda s: s.root.remove_child(s.index(s.root, s.tg)), RESTRICTED),
    Case("removeChild(index)", "live, without ALLOW_DETACH",
         lambda s: s.root.remove_child(s.index(s.root, s.locked)), NO_CAP),
    Case("removeChild(index)", "live, no WRITE", lambda s: s.plain.remove_child(0), NO_CAP),
    Case("removeChild(node)", "live, not a BranchGroup", lambda s: s.root.remove_child(s.tg),
         RESTRICTED),
    Case("removeChild(node)", "live, without ALLOW_DETACH", lambda s: s.root.remove_child(s.locked),
         NO_CAP),
    Case("removeChild(node)", "live, no WRITE", lambda s: s.plain.remove_child(s.held), NO_CAP),
    # removeAllChildren
    Case("removeAllChildren", "live, a child not a BranchGroup", lambda s: s.root.remove_all_children(),
         RESTRICTED),
    Case("removeAllChildren", "live, no WRITE", lambda s: s.plain.remove_all_children(), NO_CAP),
    Case("removeAllChildren", "compiled, a child not a BranchGroup", lambda s: s.frozen.remove_all_children(),
         RESTRICTED),
    # moveTo
    Case("moveTo", "not a BranchGroup", lambda s: s.root.move_to(Group()), TypeError),
    Case("moveTo", "into itself", lambda s: s.loose_branch.move_to(s.loose_branch), CYCLE),
    Case("moveTo", "below itself", lambda s: s.loose_leaf.move_to(s.loose_branch), CYCLE),
    Case("moveTo", "live target, no EXTEND", lambda s: s.plain.move_to(s.free), NO_CAP),
    Case("moveTo", "live branch without ALLOW_DETACH", lambda s: s.root.move_to(s.locked),
         NO_CAP),
    Case("moveTo", "live, old parent without WRITE", lambda s: s.root.move_to(s.held), NO_CAP),
    Case("moveTo", "live branch without ALLOW_DETACH to a loose group", lambda s: s.loose.move_to(s.locked),
         NO_CAP),
    Case("moveTo", "to an OrderedGroup with an order, live branch without ALLOW_DETACH",
         lambda s: s.new.move_to(s.locked), NO_CAP, new(_ordered)),
    Case("moveTo", "live, cycle through a Link", lambda s: s.sg_group.move_to(s.new), CYCLE,
         carried("loose", _cycle_branch)),
    Case("moveTo", "live, ViewPlatform under a SharedGroup", lambda s: s.sg_group.move_to(s.new),
         SHARING, carried("loose", _vp_branch)),
    Case("moveTo", "live branch to a live place that closes a cycle", lambda s: s.sg_group.move_to(s.new),
         CYCLE, carried("root", _cycle_branch)),
    # BranchGroup.detach
    Case("detach", "live, without ALLOW_DETACH", lambda s: s.locked.detach(), NO_CAP),
    Case("detach", "live parent without WRITE", lambda s: s.held.detach(), NO_CAP),
    # Locale
    Case("addBranchGraph", "not a BranchGroup", lambda s: s.locale.add_branch_graph(Group()), TypeError),
    Case("addBranchGraph", "already attached", lambda s: s.locale.add_branch_graph(s.root), TWO_PARENTS),
    Case("addBranchGraph", "has a parent", lambda s: s.locale.add_branch_graph(s.loose_branch),
         TWO_PARENTS),
    Case("addBranchGraph", "a Link cycle", lambda s: s.locale.add_branch_graph(s.new),
         CYCLE, new(_inner_cycle_branch)),
    Case("addBranchGraph", "ViewPlatform under a SharedGroup", lambda s: s.locale.add_branch_graph(s.new),
         SHARING, new(_shared_vp_branch)),
    Case("addBranchGraph", "removed Locale",
         lambda s: s.dead.add_branch_graph(s.spare), IllegalStateException, dead_locale),
    Case("removeBranchGraph", "without ALLOW_DETACH", lambda s: s.locale.remove_branch_graph(s.root),
         NO_CAP),
    Case("removeBranchGraph", "not attached here",
         lambda s: s.locale.remove_branch_graph(s.spare), ValueError),
    Case("removeBranchGraph", "not a BranchGroup",
         lambda s: s.locale.remove_branch_graph(Group()), TypeError),
    Case("replaceBranchGraph", "old without ALLOW_DETACH",
         lambda s: s.locale.replace_branch_graph(s.root, s.spare), NO_CAP),
    Case("replaceBranchGraph", "old not attached",
         lambda s: s.locale.replace_branch_graph(s.spare, BranchGroup()), ValueError),
    Case("replaceBranchGraph", "new has a parent",
         lambda s: s.locale.replace_branch_graph(s.other, s.loose_branch), TWO_PARENTS),
    Case("replaceBranchGraph", "new already attached",
         lambda s: s.locale.replace_branch_graph(s.other, s.root), TWO_PARENTS),
    Case("replaceBranchGraph", "new holds a Link cycle",
         lambda s: s.locale.replace_branch_graph(s.other, s.new), CYCLE, new(_inner_cycle_branch)),
    Case("replaceBranchGraph", "new puts a ViewPlatform under a SharedGroup",
         lambda s: s.locale.replace_branch_graph(s.other, s.new), SHARING, new(_shared_vp_branch)),
    Case("replaceBranchGraph", "new not a BranchGroup",
         lambda s: s.locale.replace_branch_graph(s.other, Group()), TypeError),
    # Switch
    Case("setWhichChild", "live, no ALLOW_SWITCH_WRITE", lambda s: s.switch.set_which_child(1),
         NO_CAP),
    Case("setWhichChild", "below CHILD_MASK", lambda s: s.new.set_which_child(-7),
         IllegalArgumentException, new(_loose_switch)),
    Case("setWhichChild", "not an int", lambda s: s.new.set_which_child("1"), TypeError,
         new(_loose_switch)),
    Case("setChildMask", "live, no ALLOW_SWITCH_WRITE", lambda s: s.switch.set_child_mask({1}),
         NO_CAP),
    Case("setChildMask", "negative index", lambda s: s.new.set_child_mask([0, -1]), IndexError,
         new(_loose_switch)),
    Case("setChildMask", "negative int mask", lambda s: s.new.set_child_mask(-1), ValueError,
         new(_loose_switch)),
    Case("setChildMask", "not a mask", lambda s: s.new.set_child_mask(object()), TypeError,
         new(_loose_switch)),
    # TransformGroup
    Case("setTransform", "non-affine", lambda s: s.tgw.set_transform(Transform3D([1.0] * 16)),
         BadTransformException),
    Case("setTransform", "live, no ALLOW_TRANSFORM_WRITE", lambda s: s.tg.set_transform(Transform3D()),
         NO_CAP),
    Case("setTransform", "not a transform", lambda s: s.tgw.set_transform("x"), TypeError),
    # Link
    Case("setSharedGroup", "live, no ALLOW_SHARED_GROUP_WRITE",
         lambda s: s.link.set_shared_group(SharedGroup()), NO_CAP),
    Case("setSharedGroup", "not a SharedGroup", lambda s: s.sg_link.set_shared_group(Group()), TypeError),
    Case("setSharedGroup", "live, its own SharedGroup", lambda s: s.sg_link.set_shared_group(s.sg),
         CYCLE),
    Case("setSharedGroup", "live, a SharedGroup holding a ViewPlatform",
         lambda s: s.sg_link.set_shared_group(s.sg_vp), SHARING),
    Case("setSharedGroup", "live, a SharedGroup holding a cycle",
         lambda s: s.sg_link.set_shared_group(s.new), CYCLE, new(_self_linked)),
    # capability-gated and checked edits
    Case("setCapability", "live", lambda s: s.tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE),
         RESTRICTED),
    Case("clearCapability", "compiled", lambda s: s.frozen.clear_capability(Node.ALLOW_BOUNDS_READ),
         RESTRICTED),
    Case("setPickable", "live, no bit", lambda s: s.tg.set_pickable(False), NO_CAP),
    Case("setCollidable", "live, no bit", lambda s: s.tg.set_collidable(False), NO_CAP),
    Case("setBounds", "live, no bit", lambda s: s.tg.set_bounds(BoundingSphere()), NO_CAP),
    Case("setBounds", "not a Bounds", lambda s: s.loose.set_bounds("sphere"), TypeError),
    Case("setBoundsAutoCompute", "live, no bit", lambda s: s.tg.set_bounds_auto_compute(False),
         NO_CAP),
    Case("Group.setCollisionBounds", "not a Bounds", lambda s: s.loose.set_collision_bounds(3), TypeError),
    Case("Shape3D.setCollisionBounds", "not a Bounds", lambda s: s.loose._children[1].set_collision_bounds(3),
         TypeError),
    Case("setGeometry", "live, no bit", lambda s: s.free._children[0].set_geometry(triangle()),
         NO_CAP),
    Case("setAppearance", "live, no bit", lambda s: s.free._children[0].set_appearance(Appearance()),
         NO_CAP),
    Case("setChildIndexOrder", "not a permutation", lambda s: s.new.set_child_index_order([0, 0]),
         IllegalArgumentException, new(_ordered)),
    Case("setName", "not a str", lambda s: s.loose.set_name(3), TypeError),
    Case("compile", "live", lambda s: s.root.compile(), RESTRICTED),
    Case("compile", "a Link cycle", lambda s: s.new.compile(), CYCLE, new(_inner_cycle_branch)),
    # cloneTree
    Case("cloneTree", "live", lambda s: s.root.clone_tree(), RESTRICTED),
    Case("cloneTree", "compiled", lambda s: s.frozen.clone_tree(), RESTRICTED),
    Case("cloneTree", "a compiled node below a Link and a shared geometry", lambda s: s.new.clone_tree(),
         RESTRICTED, new(_compiled_below)),
    Case("cloneTree", "a dangling scope, after a Link",
         lambda s: s.new.clone_tree(), DanglingReferenceException, new(_dangling)),
    Case("cloneTree", "a Link cycle", lambda s: s.new.clone_tree(), CYCLE,
         new(_inner_cycle_branch)),
    Case("cloneTree", "a flag that is not a bool", lambda s: s.loose.clone_tree("yes"), TypeError),
]  # fmt: skip


@pytest.mark.parametrize("case", CASES, ids=[f"{c.method}: {c.misuse}" for c in CASES])
def test_failed_operation_changes_nothing(case):
    scene = Scene()
    if case.setup is not None:
        case.setup(scene)
    scene.compiler.sync()  # take in the setup's changes
    warm_bounds(scene)
    before, items = graph_state(scene), drawn(scene)
    with pytest.raises(case.raises) as raised:
        case.call(scene)
    # ``raised`` keeps the traceback (and whatever the failed call made) alive, as a caller's handler would
    assert differences(before, graph_state(scene)) == [], raised.value
    diff = scene.compiler.sync()
    assert diff.is_empty(), diff
    assert drawn(scene) == items
    scene.compiler.close()


def drawn(scene: Scene) -> dict:
    """The compiler's draw items, by key: the same item objects, placed and shown the same."""
    return {k: (id(i), i.world.tolist(), i.visible) for k, i in scene.compiler.items.items()}


def test_the_table_covers_every_mutating_method():
    methods = {c.method for c in CASES}
    for name in ("addChild", "insertChild", "setChild", "removeChild(index)", "removeChild(node)",
                 "removeAllChildren", "moveTo", "detach", "addBranchGraph", "removeBranchGraph",
                 "replaceBranchGraph", "setWhichChild", "setChildMask", "setTransform", "setSharedGroup",
                 "cloneTree"):  # fmt: skip
        assert name in methods


# -- a few facts the rows rely on, checked directly ---------------------------------------------------
def test_refused_move_keeps_the_branch_in_place():
    s = Scene()
    with pytest.raises(SceneGraphCycleException, match="ancestor"):
        s.loose_leaf.move_to(s.loose_branch)
    assert s.loose_branch.get_parent() is s.loose_child
    assert s.loose_child.get_all_children()[0] is s.loose_branch
    s.compiler.close()


def test_refused_replacement_keeps_the_old_branch_live_and_drawn():
    s = Scene()
    drawn = set(s.compiler.items)
    with pytest.raises(SceneGraphCycleException):
        s.locale.replace_branch_graph(s.other, _inner_cycle_branch(s))  # the old code detached "other" first
    assert s.other.is_live() and s.locale.get_all_branch_graphs()[1] is s.other
    assert s.compiler.sync().is_empty() and set(s.compiler.items) == drawn
    s.compiler.close()


def test_self_add_with_a_parent_is_a_multiple_parent_error_as_in_java3d():
    g = named(Group(), "g")
    top = named(Group(), "top", children=[g])
    with pytest.raises(MultipleParentException, match="already has a parent"):
        g.add_child(g)
    assert top.get_all_children()[0] is g and g.num_children() == 0


def test_link_cycles_are_still_accepted_off_line_and_found_later():
    sg = SharedGroup()
    sg.get_bounds()
    inner = Link()
    sg.add_child(inner)
    inner.get_bounds()
    inner.set_shared_group(sg)  # Java3D accepts this; it must return (it used to be able to loop)
    sg.add_child(Link(sg))
    with pytest.raises(SceneGraphCycleException):
        sg.get_bounds()
    with pytest.raises(SceneGraphCycleException):
        sg.compile()


def test_successful_operations_still_work_after_the_checks():
    s = Scene()
    s.root.move_to(s.free)
    assert s.root._children[-1] is s.free and s.free.is_live()
    s.sg_group.set_child(carrier("fresh", shape("fresh-shape")), 0)
    assert not s.sg_free.is_live() and s.sg_group.get_child(0).is_live()
    s.locale.replace_branch_graph(s.other, s.spare)
    assert s.locale.get_all_branch_graphs()[1] is s.spare and not s.other.is_live()
    diff = s.compiler.sync()
    assert diff.added and diff.removed
    s.compiler.close()


def test_move_into_an_ordered_group_extends_its_order():
    first, second = carrier("first"), named(Group(), "second")
    og = named(OrderedGroup(), "ordered", children=[first, second])
    og.set_child_index_order([1, 0])
    branch = carrier("moved")
    holder = named(Group(), "holder", children=[branch])
    og.move_to(branch)
    assert holder.num_children() == 0 and og.get_child_index_order() == [1, 0, 2]
    og.move_to(first)  # already a child: taken out (the order renumbered), then appended
    assert list(og.get_all_children()) == [second, branch, first]
    assert og.get_child_index_order() == [0, 1, 2]
    assert og._render_children() == [second, branch, first]


# -- rendered frames -------------------------------------------------------------------------------------
GL_CASES = [c for c in CASES if (c.method, c.misuse) in {
    ("replaceBranchGraph", "new holds a Link cycle"),
    ("moveTo", "live branch to a live place that closes a cycle"),
}]  # fmt: skip


@pytest.mark.gl
@pytest.mark.parametrize("case", GL_CASES, ids=[f"{c.method}: {c.misuse}" for c in GL_CASES])
def test_failed_operation_leaves_the_rendered_frame_unchanged(case):
    from scenegraph import snapshot
    from scenegraph.testing.snapshot import offscreen_universe

    universe = offscreen_universe((96, 96))
    try:
        scene = Scene(universe, universe.get_locale())
        if case.setup is not None:
            case.setup(scene)
        before = np.asarray(snapshot(universe))
        assert len(np.unique(before.reshape(-1, before.shape[-1]), axis=0)) > 2  # the shapes are drawn
        with pytest.raises(case.raises):
            case.call(scene)
        assert np.array_equal(np.asarray(snapshot(universe)), before)
        scene.compiler.close()
    finally:
        universe.cleanup()
