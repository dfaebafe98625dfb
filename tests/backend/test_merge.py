"""compile(): static shapes of a compiled graph drawn merged, one mesh per appearance.

Compiled and uncompiled pictures agree (mean absolute difference <= 0.1 of 255) for every example and
every fidelity scene (each rendered once as it is written — compiled — and once with ``compile()``
made a no-op); what can move, hide or be re-read is never merged; merged meshes follow the graph.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from scenegraph import (
    AmbientLight, Appearance, BoundingSphere, BranchGroup, Color3f, DirectionalLight, Material, Node, Point3d,
    Shape3D, Switch, Transform3D, TransformGroup, TransparencyAttributes, Vector3d, Vector3f, snapshot,
)
from scenegraph.backend import get_offscreen_renderer
from scenegraph.nodes.group import BranchGroup as _BranchGroup
from scenegraph.render.extract import SceneExtractor, mergeable
from scenegraph.utils.geometry import Box, ColorCube
from scenegraph.nodes.universe import Locale, VirtualUniverse

pytestmark = pytest.mark.gl(renderer="llvmpipe")

TESTS = Path(__file__).resolve().parents[1]
WIDE = BoundingSphere(Point3d(0, 0, 0), 100)
MAE = 0.1


def load(path: Path, name: str):
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def uncompiled(monkeypatch, render):
    """``render()`` with BranchGroup.compile() doing nothing (the graph stays uncompiled)."""
    with monkeypatch.context() as patch:
        patch.setattr(_BranchGroup, "compile", lambda self: None)
        return np.asarray(render()).astype(np.int16)


def mae(a, b) -> float:
    return float(np.abs(np.asarray(a).astype(np.int16) - np.asarray(b).astype(np.int16)).mean())


EXAMPLES = ["hello_view_branch", "hello_universe", "transform", "multiple", "rotating_cube"]


@pytest.mark.parametrize("name", EXAMPLES)
def test_every_example_compiled_equals_uncompiled(name, monkeypatch):
    example = load(TESTS.parent / "examples" / f"{name}.py", f"example_{name}")
    compiled = np.asarray(example.render())
    assert mae(compiled, uncompiled(monkeypatch, example.render)) <= MAE


def fidelity_renders():
    plain = load(TESTS / "fidelity" / "test_fidelity.py", "merge_fidelity_plain")
    lit = load(TESTS / "fidelity" / "test_lit_fidelity.py", "merge_fidelity_lit")
    texture = load(TESTS / "fidelity" / "test_texture_fidelity.py", "merge_fidelity_texture")
    renders = {name: (lambda n=name: plain.render_like_java3d(n)) for name in plain.SCENES}
    renders.update({name: (lambda n=name: lit.render_like_java3d(n)) for name in lit.SCENES})
    renders["checker_texture"] = texture.render_like_java3d
    return renders


def counted(render):
    stats = get_offscreen_renderer().stats
    before = stats["draw_calls"]
    image = render()
    return image, stats["draw_calls"] - before


MERGED_SCENES = {"multiple": (2, 1), "cone_lit": (2, 1)}  # draws uncompiled, compiled (Cone: body, cap)


@pytest.mark.parametrize("name", sorted(fidelity_renders()))
def test_every_fidelity_scene_compiled_equals_uncompiled(name, monkeypatch):
    render = fidelity_renders()[name]
    compiled, draws = counted(render)
    plain, plain_draws = counted(lambda: uncompiled(monkeypatch, render))
    assert mae(compiled, plain) <= MAE
    if name in MERGED_SCENES:  # the scenes with several static shapes of one appearance
        assert (plain_draws, draws) == MERGED_SCENES[name]


# -- what merges and what does not --------------------------------------------------------------------
def lit(rgb) -> Appearance:
    a = Appearance()
    m = Material()
    m.set_diffuse_color(Color3f(*rgb))
    a.set_material(m)
    return a


def lights(root):
    light = DirectionalLight(Color3f(1, 1, 1), Vector3f(-0.4, -0.5, -1))
    light.set_influencing_bounds(WIDE)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.set_influencing_bounds(WIDE)
    root.add_child(light)
    root.add_child(ambient)


def boxes(count=36, primitive=True, caps=(), compiled=True, appearances=None):
    appearances = appearances or [lit((1, 0, 0)), lit((0, 1, 0))]
    root = BranchGroup()
    groups = []
    for k in range(count):
        t = Transform3D()
        t.rot_y(0.4 + 0.1 * k)
        r = Transform3D()
        r.rot_x(0.3)
        t.mul(r)
        t.set_translation(Vector3d(k % 6 * 0.25 - 0.62, k // 6 * 0.25 - 0.62, 0))
        tg = TransformGroup(t)
        for cap in caps:
            tg.set_capability(cap)
        app = appearances[k % len(appearances)]
        tg.add_child(Box(0.06, 0.06, 0.06, app) if primitive else Shape3D(ColorCube(0.06).get_geometry(), app))
        root.add_child(tg)
        groups.append(tg)
    lights(root)
    if compiled:
        root.compile()
    return root, groups


def drawn(root) -> tuple[np.ndarray, int]:
    stats = get_offscreen_renderer().stats
    before = stats["draw_calls"]
    image = np.asarray(snapshot(root, size=(128, 128)))
    return image, stats["draw_calls"] - before


def test_box_primitives_of_one_appearance_are_one_draw_when_compiled():
    (live, live_draws), (merged, merged_draws) = drawn(boxes(compiled=False)[0]), drawn(boxes()[0])
    assert live_draws == 2 * 6 and merged_draws == 2  # six faces x two appearances, then one mesh each
    assert mae(live, merged) <= MAE and (merged.sum(axis=2) > 0).sum() > 2000


def test_writable_transforms_are_never_merged():
    root, _ = boxes(caps=[TransformGroup.ALLOW_TRANSFORM_WRITE])
    _, draws = drawn(root)
    assert draws == 2 * 6  # instanced, not merged


@pytest.mark.parametrize("bit", [Node.ALLOW_PICKABLE_WRITE, Node.ALLOW_COLLIDABLE_WRITE])
def test_shapes_whose_pickable_or_collidable_can_change_are_never_merged(bit):
    appearance = lit((1, 1, 0))
    root = BranchGroup()
    shapes = []
    for k in range(4):
        shape = Shape3D(ColorCube(0.05).get_geometry(), appearance)
        if k == 2:
            shape.set_capability(bit)
        tg = TransformGroup()
        tg.add_child(shape)
        root.add_child(tg)
        shapes.append(shape)
    root.compile()
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    extractor = SceneExtractor(universe)
    extractor.sync()
    static = {item.shape: item.static for item in extractor.items.values()}
    assert [static[s] for s in shapes] == [True, True, False, True]


def test_what_a_behavior_can_move_or_a_switch_can_hide_is_never_merged():
    root = BranchGroup()
    target = TransformGroup()
    target.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)  # what any interpolator's target needs
    moving = Shape3D(ColorCube(0.05).get_geometry())
    target.add_child(moving)
    switch = Switch(Switch.CHILD_ALL)
    hidden = Shape3D(ColorCube(0.05).get_geometry())
    switch.add_child(hidden)
    still = Shape3D(ColorCube(0.05).get_geometry())
    for node in (target, switch, still):
        root.add_child(node)
    assert not mergeable(still, ())  # not compiled yet
    root.compile()
    assert [mergeable(s, ()) for s in (moving, hidden, still)] == [False, False, True]
    assert not mergeable(still, (12345,))  # reached through a Link


def test_transparent_shapes_stay_one_draw_each():
    glass = lit((0, 0, 1))
    glass.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.5))
    root, _ = boxes(count=6, primitive=False, appearances=[glass])
    _, draws = drawn(root)
    assert draws == 6


def test_merged_meshes_follow_a_detached_branch():
    from scenegraph.testing.snapshot import offscreen_universe

    universe = offscreen_universe((96, 96))
    try:
        branches = []
        for colour in ((1, 0, 0), (0, 0, 1)):
            root, _ = boxes(count=12, compiled=False, appearances=[lit(colour)])
            root.set_capability(BranchGroup.ALLOW_DETACH)
            root.compile()
            universe.add_branch_graph(root)
            branches.append(root)
        both = np.asarray(snapshot(universe))
        branches[1].detach()
        one = np.asarray(snapshot(universe))
        assert (both[..., 2] > 100).any() and not (one[..., 2] > 100).any()  # the blue boxes are gone
        assert (one[..., 0] > 100).any()
        universe.add_branch_graph(branches[1])
        assert np.array_equal(np.asarray(snapshot(universe)), both)
    finally:
        universe.cleanup()
