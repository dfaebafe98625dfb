"""The pyrender backend, rendering for real (headless EGL, small canvases).

Most tests drive the backend with a fake compiler (``sync()`` + ``items``) and
hand-made FrameDiffs, so they do not depend on :mod:`scenegraph.compile`; one
end-to-end test goes through the real SceneExtractor.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import GeometryArray, LineArray, PointArray, QuadArray, TriangleArray
from scenegraph.render.data import CameraData, DrawItem, FrameDiff, ResolvedAppearance

backend = pytest.importorskip("scenegraph.backend")

N = 64
RED = (255, 0, 0)
CULL_NONE, CULL_BACK, CULL_FRONT = 0, 1, 2


# -- helpers ----------------------------------------------------------------------------------------------
class FakeCompiler:
    """Stands in for SceneExtractor: ``queue()`` diffs by hand, ``sync()`` hands them over."""

    def __init__(self):
        self.items: dict = {}
        self._pending = FrameDiff()

    def add(self, item: DrawItem) -> DrawItem:
        self.items[item.key] = item
        self._pending.added.append(item)
        return item

    def remove(self, key) -> None:
        del self.items[key]
        self._pending.removed.append(key)

    def queue(self, kind: str, item: DrawItem) -> None:
        getattr(self._pending, kind).append(item)

    def sync(self) -> FrameDiff:
        diff, self._pending = self._pending, FrameDiff()
        return diff


def ortho(width=N, height=N, antialias=False, background=(0.0, 0.0, 0.0)) -> CameraData:
    """Parallel camera at z = 5 looking down -z: x, y in [-1, 1] fill a square canvas."""
    pose = np.eye(4)
    pose[2, 3] = 5.0
    return CameraData("parallel", 0.0, width / height, 1.0, height / width, 0.1, 10.0, pose, width, height,
                      antialias, background)


def perspective(distance=3.0, width=N, height=N) -> CameraData:
    pose = np.eye(4)
    pose[2, 3] = distance
    return CameraData("perspective", math.pi / 3, width / height, 1.0, 1.0, 0.1, 100.0, pose, width, height)


def translation(x=0.0, y=0.0, z=0.0) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def triangle(coords=((-0.5, -0.5, 0), (0.5, -0.5, 0), (-0.5, 0.5, 0)), colors=None) -> TriangleArray:
    fmt = GeometryArray.COORDINATES | (GeometryArray.COLOR_3 if colors is not None else 0)
    g = TriangleArray(3, fmt)
    g.set_coordinates(0, np.array(coords, float))
    if colors is not None:
        g.set_colors(0, np.array(colors, np.float32))
    return g


def square(half=0.5, colors=None, z=0.0) -> QuadArray:
    fmt = GeometryArray.COORDINATES | (GeometryArray.COLOR_3 if colors is not None else 0)
    g = QuadArray(4, fmt)
    g.set_coordinates(0, np.array([(-half, -half, z), (half, -half, z), (half, half, z), (-half, half, z)]))
    if colors is not None:
        g.set_colors(0, np.array(colors, np.float32))
    return g


def item(key, geometry, world=None, visible=True, **appearance) -> DrawItem:
    geometries = geometry if isinstance(geometry, list) else [geometry]
    return DrawItem((key,), None, np.eye(4) if world is None else world, visible, geometries,
                    ResolvedAppearance(**appearance))


def render(compiler, camera=None, depth=False):
    return backend.get_offscreen_renderer().render(compiler, camera or ortho(), depth=depth)


def stats(compiler) -> dict:
    return backend.get_offscreen_renderer().scene_stats(compiler)


def pixel_centres(n=N):
    """World (x, y) of each pixel centre for :func:`ortho` (row 0 at the top)."""
    c = (np.arange(n) + 0.5) / n * 2 - 1
    return np.meshgrid(c, -c)


def colours(rgb) -> set:
    return {tuple(int(v) for v in c) for c in np.unique(rgb.reshape(-1, 3), axis=0)}


def count(rgb, colour) -> int:
    return int(np.all(rgb == colour, axis=2).sum())


# -- pixels -----------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_red_unlit_triangle_fills_expected_pixels_exactly():
    fake = FakeCompiler()
    fake.add(item("t", triangle(), color=(1.0, 0.0, 0.0)))
    rgb, depth = render(fake)
    assert rgb.shape == (N, N, 3) and rgb.dtype == np.uint8 and depth is None
    x, y = pixel_centres()
    margin = 1.5 * 2 / N  # pixels clearly inside / outside the triangle x >= -.5, y >= -.5, x + y <= 0
    inside = (x > -0.5 + margin) & (y > -0.5 + margin) & (x + y < -margin)
    outside = (x < -0.5 - margin) | (y < -0.5 - margin) | (x + y > margin)
    assert np.all(rgb[inside] == RED)
    assert np.all(rgb[outside] == 0)
    assert colours(rgb) == {RED, (0, 0, 0)}
    assert abs(count(rgb, RED) - N * N / 8) <= N  # area 0.5 of 4 -> 1/8 of the canvas


@pytest.mark.gl
def test_background_colour_clears_canvas():
    rgb, _ = render(FakeCompiler(), ortho(background=(0.0, 0.2, 1.0)))
    assert colours(rgb) == {(0, 51, 255)}


@pytest.mark.gl
def test_per_vertex_colours_reach_the_image_exactly_on_flat_faces():
    fake = FakeCompiler()
    left = square(0.4, colors=[(0.2, 0.4, 0.6)] * 4)
    right = square(0.4, colors=[(1.0, 0.0, 1.0)] * 4)
    # the ColoringAttributes colour is replaced by the vertex colours (Java3D's RenderMolecule: vertex colours win unless ignoreVertexColors)
    fake.add(item("l", left, world=translation(-0.5), color=(0.0, 1.0, 0.0)))
    fake.add(item("r", right, world=translation(0.5)))
    rgb, _ = render(fake)
    assert rgb[N // 2, N // 4].tolist() == [51, 102, 153]
    assert rgb[N // 2, 3 * N // 4].tolist() == [255, 0, 255]
    assert colours(rgb) == {(51, 102, 153), (255, 0, 255), (0, 0, 0)}


@pytest.mark.gl
def test_ignore_vertex_colors_uses_the_appearance_colour():
    fake = FakeCompiler()
    fake.add(item("s", square(colors=[(0.0, 0.0, 1.0)] * 4), color=(1.0, 0.0, 0.0), use_vertex_colors=False))
    rgb, _ = render(fake)
    assert colours(rgb) == {RED, (0, 0, 0)}


@pytest.mark.gl
def test_no_colours_no_appearance_is_white():
    fake = FakeCompiler()
    fake.add(item("s", square()))
    rgb, _ = render(fake)
    assert colours(rgb) == {(255, 255, 255), (0, 0, 0)}


@pytest.mark.gl
@pytest.mark.parametrize("camera, expected", [(perspective(3.0), 3.0), (ortho(), 5.0)])
def test_depth_readback_gives_the_distance_at_the_centre(camera, expected):
    fake = FakeCompiler()
    fake.add(item("s", square(0.5)))
    rgb, depth = render(fake, camera, depth=True)
    assert depth.shape == (N, N) and depth.dtype == np.float32
    assert depth[N // 2, N // 2] == pytest.approx(expected, abs=1e-3)
    assert depth[0, 0] == 0.0  # nothing drawn there


@pytest.mark.gl
def test_antialias_off_gives_pure_edges_and_on_blends_them():
    fake = FakeCompiler()
    fake.add(item("t", triangle(((-0.9, -0.8, 0), (0.9, -0.3, 0), (-0.2, 0.9, 0))), color=(1.0, 0.0, 0.0)))
    off, _ = render(fake, ortho(antialias=False))
    assert colours(off) == {RED, (0, 0, 0)}
    on, _ = render(fake, ortho(antialias=True))
    assert len(colours(on)) > 2  # blended edge pixels
    again, _ = render(fake, ortho(antialias=False))  # switching back recreates the framebuffer
    assert np.array_equal(again, off)


@pytest.mark.gl
def test_cull_modes():
    ccw = triangle()  # counter-clockwise seen from +z: a front face
    cw = triangle(((-0.5, -0.5, 0), (-0.5, 0.5, 0), (0.5, -0.5, 0)))
    for geometry, cull, drawn in [(ccw, CULL_BACK, True), (ccw, CULL_FRONT, False), (ccw, CULL_NONE, True),
                                  (cw, CULL_BACK, False), (cw, CULL_FRONT, True), (cw, CULL_NONE, True)]:
        fake = FakeCompiler()
        fake.add(item("t", geometry, color=(1.0, 0.0, 0.0), cull=cull))
        rgb, _ = render(fake)
        assert (count(rgb, RED) > 0) == drawn, (cull, drawn)


@pytest.mark.gl
def test_polygon_line_draws_a_wireframe_and_polygon_point_its_vertices():
    fill = FakeCompiler()
    fill.add(item("s", square(), color=(1.0, 0.0, 0.0)))
    wire = FakeCompiler()
    wire.add(item("s", square(), color=(1.0, 0.0, 0.0), polygon_mode=1))
    points = FakeCompiler()
    points.add(item("s", square(), color=(1.0, 0.0, 0.0), polygon_mode=0, point_size=3.0))
    n_fill, n_wire, n_points = (count(render(c)[0], RED) for c in (fill, wire, points))
    assert 0 < n_wire < n_fill / 3
    assert 4 <= n_points <= 4 * 16


@pytest.mark.gl
def test_lines_and_points():
    lines = LineArray(2, GeometryArray.COORDINATES)
    lines.set_coordinates(0, np.array([(-0.8, 0.0, 0.0), (0.8, 0.0, 0.0)]))
    pts = PointArray(1, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
    pts.set_coordinates(0, np.array([(0.0, 0.5, 0.0)]))
    pts.set_colors(0, np.array([(0.0, 1.0, 0.0)], np.float32))
    fake = FakeCompiler()
    fake.add(item("l", lines, color=(1.0, 0.0, 0.0)))
    fake.add(item("p", pts, point_size=4.0))
    rgb, _ = render(fake)
    assert abs(count(rgb, RED) - 0.8 * N) <= 2  # one pixel wide, 80% of the width
    assert 4 <= count(rgb, (0, 255, 0)) <= 25


@pytest.mark.gl
def test_line_width_widens_lines():
    lines = LineArray(2, GeometryArray.COORDINATES)
    lines.set_coordinates(0, np.array([(-0.8, 0.0, 0.0), (0.8, 0.0, 0.0)]))
    thin, wide = FakeCompiler(), FakeCompiler()
    thin.add(item("l", lines, color=(1.0, 0.0, 0.0)))
    wide.add(item("l", lines, color=(1.0, 0.0, 0.0), line_width=3.0))
    n_thin, n_wide = count(render(thin)[0], RED), count(render(wide)[0], RED)
    assert n_wide >= 2.5 * n_thin
    assert count(render(thin)[0], RED) == n_thin  # the width is reset after the wide draw


@pytest.mark.gl
def test_transparency_blends_with_the_background():
    fake = FakeCompiler()
    fake.add(item("s", square(), color=(1.0, 0.0, 0.0), transparency=0.5))
    rgb, _ = render(fake, ortho(background=(0.0, 0.0, 1.0)))
    r, g, b = rgb[N // 2, N // 2].tolist()
    assert abs(r - 128) <= 1 and g == 0 and abs(b - 128) <= 1


@pytest.mark.gl
def test_invisible_items_are_not_in_the_scene(gl_renderer):
    fake = FakeCompiler()
    fake.add(item("a", square(), visible=False))
    fake.add(DrawItem(("b",), None, np.eye(4), True, [square()], ResolvedAppearance(visible=False)))
    rgb, _ = render(fake)
    assert colours(rgb) == {(0, 0, 0)}
    assert len(gl_renderer.state(fake).scene.mesh_nodes) == 0


# -- caches and diffs -------------------------------------------------------------------------------------
@pytest.mark.gl
def test_two_instances_of_one_geometry_build_one_mesh(gl_renderer):
    fake = FakeCompiler()
    g = square(0.2)
    fake.add(item("a", g, world=translation(-0.5), color=(1.0, 0.0, 0.0)))
    fake.add(item("b", g, world=translation(0.5), color=(1.0, 0.0, 0.0)))
    rgb, _ = render(fake)
    s = stats(fake)
    assert s["mesh_builds"] == 1 and s["nodes_added"] == 2
    assert rgb[N // 2, N // 4].tolist() == list(RED) and rgb[N // 2, 3 * N // 4].tolist() == list(RED)
    nodes = gl_renderer.state(fake).scene.mesh_nodes
    assert len({id(n.mesh) for n in nodes}) == 1


@pytest.mark.gl
def test_moved_diff_updates_the_pose_and_builds_nothing():
    fake = FakeCompiler()
    it = fake.add(item("a", square(0.2), world=translation(-0.5), color=(1.0, 0.0, 0.0)))
    render(fake)
    before = dict(stats(fake))
    it.world = translation(0.5)
    fake.queue("moved", it)
    rgb, _ = render(fake)
    s = stats(fake)
    assert s["pose_updates"] - before["pose_updates"] == 1
    assert s["mesh_builds"] == before["mesh_builds"] and s["nodes_added"] == before["nodes_added"]
    assert rgb[N // 2, N // 4].tolist() == [0, 0, 0] and rgb[N // 2, 3 * N // 4].tolist() == list(RED)


@pytest.mark.gl
def test_visibility_diff_removes_and_readds_the_node_without_building():
    fake = FakeCompiler()
    it = fake.add(item("a", square(), color=(1.0, 0.0, 0.0)))
    render(fake)
    builds = stats(fake)["mesh_builds"]
    it.visible = False
    fake.queue("visibility", it)
    rgb, _ = render(fake)
    assert colours(rgb) == {(0, 0, 0)}
    it.visible = True
    fake.queue("visibility", it)
    rgb, _ = render(fake)
    assert count(rgb, RED) > 0
    s = stats(fake)
    assert s["mesh_builds"] == builds and s["visibility_toggles"] == 2
    assert s["nodes_removed"] == 1 and s["nodes_added"] == 2


@pytest.mark.gl
def test_shared_mesh_stays_drawn_when_one_instance_is_hidden():
    fake = FakeCompiler()
    g = square(0.2)
    a = fake.add(item("a", g, world=translation(-0.5), color=(1.0, 0.0, 0.0)))
    fake.add(item("b", g, world=translation(0.5), color=(1.0, 0.0, 0.0)))
    render(fake)
    a.visible = False
    fake.queue("visibility", a)
    rgb, _ = render(fake)
    assert rgb[N // 2, N // 4].tolist() == [0, 0, 0] and rgb[N // 2, 3 * N // 4].tolist() == list(RED)


@pytest.mark.gl
def test_restyle_with_a_new_geometry_revision_builds_exactly_one_mesh_and_evicts_the_old(gl_renderer):
    fake = FakeCompiler()
    g = square(0.5, colors=[(1.0, 0.0, 0.0)] * 4)
    a = fake.add(item("a", g, world=translation(-0.5)))
    b = fake.add(item("b", g, world=translation(0.5)))
    render(fake)
    state = gl_renderer.state(fake)
    assert stats(fake)["mesh_builds"] == 1 and len(state.meshes) == 1
    g.set_colors(0, np.array([(0.0, 0.0, 1.0)] * 4, np.float32))  # bumps the revision
    fake.queue("restyled", a)
    fake.queue("restyled", b)
    rgb, _ = render(fake)
    s = stats(fake)
    assert s["mesh_builds"] == 2 and s["mesh_evictions"] == 1 and len(state.meshes) == 1
    assert colours(rgb) == {(0, 0, 255), (0, 0, 0)}


@pytest.mark.gl
def test_restyle_to_a_new_appearance_and_back_reuses_the_cached_mesh():
    fake = FakeCompiler()
    g = square()
    it = fake.add(item("a", g, color=(1.0, 0.0, 0.0)))
    render(fake)
    it.appearance = ResolvedAppearance(color=(0.0, 1.0, 0.0))
    fake.queue("restyled", it)
    rgb, _ = render(fake)
    assert count(rgb, (0, 255, 0)) > 0 and stats(fake)["mesh_builds"] == 2
    it.appearance = ResolvedAppearance(color=(1.0, 0.0, 0.0))
    fake.queue("restyled", it)
    rgb, _ = render(fake)
    assert count(rgb, RED) > 0 and stats(fake)["mesh_builds"] == 2  # the red mesh was kept as a spare


@pytest.mark.gl
def test_restyle_to_an_invisible_appearance_hides_the_instance():
    fake = FakeCompiler()
    it = fake.add(item("a", square()))
    render(fake)
    it.appearance = ResolvedAppearance(visible=False)
    fake.queue("restyled", it)
    rgb, _ = render(fake)
    assert colours(rgb) == {(0, 0, 0)}
    it.appearance = ResolvedAppearance()
    fake.queue("restyled", it)
    rgb, _ = render(fake)
    assert count(rgb, (255, 255, 255)) > 0


@pytest.mark.gl
def test_removing_items_removes_their_nodes(gl_renderer):
    fake = FakeCompiler()
    g = square(0.2)
    fake.add(item("a", g, world=translation(-0.5)))
    fake.add(item("b", g, world=translation(0.5)))
    fake.add(item("c", [square(0.1), triangle()], world=translation(0.0, 0.5)))
    render(fake)
    scene = gl_renderer.state(fake).scene
    assert len(scene.mesh_nodes) == 4
    fake.remove(("a",))
    fake.remove(("c",))
    rgb, _ = render(fake)
    assert len(scene.mesh_nodes) == 1 and stats(fake)["nodes_removed"] == 3
    assert rgb[N // 2, N // 4].tolist() == [0, 0, 0] and count(rgb, (255, 255, 255)) > 0


@pytest.mark.gl
def test_empty_geometry_draws_nothing():
    fake = FakeCompiler()
    g = TriangleArray(3, GeometryArray.COORDINATES)
    g.set_valid_vertex_count(0)
    fake.add(item("e", g))
    rgb, _ = render(fake)
    assert colours(rgb) == {(0, 0, 0)}


@pytest.mark.gl
def test_resizing_the_canvas_keeps_one_context(gl_renderer):
    renderer = gl_renderer
    assert backend.get_offscreen_renderer() is renderer  # one process-wide renderer
    fake = FakeCompiler()
    fake.add(item("s", square(), color=(1.0, 0.0, 0.0)))
    for w, h in [(64, 64), (48, 32), (64, 64), (20, 40)]:
        rgb, depth = renderer.render(fake, ortho(w, h), depth=True)
        assert rgb.shape == (h, w, 3) and depth.shape == (h, w)
        assert rgb[h // 2, w // 2].tolist() == list(RED)
    from scenegraph.backend import offscreen

    assert offscreen._PYRENDER is offscreen._pyrender_offscreen(1, 1)  # one pyrender renderer, one context


@pytest.mark.gl
def test_switching_between_parallel_and_perspective_cameras(gl_renderer):
    fake = FakeCompiler()
    fake.add(item("s", square()))
    for camera, expected in [(ortho(), 5.0), (perspective(3.0), 3.0), (ortho(), 5.0)]:
        _rgb, depth = render(fake, camera, depth=True)
        assert depth[N // 2, N // 2] == pytest.approx(expected, abs=1e-3)
    assert len(gl_renderer.state(fake).scene.camera_nodes) == 1


@pytest.mark.gl
def test_each_compiler_has_its_own_scene():
    a, b = FakeCompiler(), FakeCompiler()
    a.add(item("x", square(), color=(1.0, 0.0, 0.0)))
    b.add(item("x", square(), color=(0.0, 1.0, 0.0)))
    assert count(render(a)[0], RED) > 0
    assert count(render(b)[0], (0, 255, 0)) > 0
    assert count(render(a)[0], RED) > 0


# -- end to end -----------------------------------------------------------------------------------------
@pytest.mark.gl
def test_a_compiler_synced_before_the_first_render_is_drawn_in_full():
    fake = FakeCompiler()
    fake.add(item("s", square(), color=(1.0, 0.0, 0.0)))
    fake.sync()  # someone else consumed the first diff
    assert count(render(fake)[0], RED) > 0


@pytest.mark.gl
def test_end_to_end_through_the_scene_compiler():
    compile_mod = pytest.importorskip("scenegraph.compile")
    from scenegraph import (Appearance, BranchGroup, ColoringAttributes, Locale, Shape3D, Transform3D,
                            TransformGroup, Vector3d, VirtualUniverse)

    tg = TransformGroup()
    tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.add_child(Shape3D(square(0.2), Appearance(coloring_attributes=ColoringAttributes(1.0, 0.0, 0.0,
                                                  ColoringAttributes.SHADE_FLAT))))
    root = BranchGroup()
    root.add_child(tg)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    compiler = compile_mod.SceneExtractor(universe)
    rgb, _ = render(compiler)
    assert rgb[N // 2, N // 2].tolist() == list(RED) and colours(rgb) == {RED, (0, 0, 0)}
    builds = stats(compiler)["mesh_builds"]
    t = Transform3D()
    t.set_translation(Vector3d(0.5, 0.0, 0.0))
    tg.set_transform(t)
    rgb, _ = render(compiler)
    assert rgb[N // 2, N // 2].tolist() == [0, 0, 0] and rgb[N // 2, 3 * N // 4].tolist() == list(RED)
    assert stats(compiler)["mesh_builds"] == builds and stats(compiler)["pose_updates"] == 1
    compiler.close()


# -- the backend's records: nothing of ours on pyrender objects, one world matrix per instance ------------
def _own_attributes(obj) -> set:
    return {name for name in vars(obj) if name.startswith("sg_")}


@pytest.mark.gl
def test_pyrender_objects_carry_no_attributes_of_ours(gl_renderer):
    fake = FakeCompiler()
    fake.add(item("a", square(0.2), world=translation(-0.5), color=(1.0, 0.0, 0.0), transparency=0.5))
    fake.add(item("b", [triangle(), square(0.1)], world=translation(0.5)))
    rgb, _ = render(fake)
    assert count(rgb, (0, 0, 0)) < N * N  # something was drawn
    scene = gl_renderer.state(fake).scene
    assert len(scene.mesh_nodes) == 3
    for node in scene.mesh_nodes:
        assert not _own_attributes(node) and not _own_attributes(node.mesh)
        for prim in node.mesh.primitives:
            assert not _own_attributes(prim) and not _own_attributes(prim.material)
    assert not _own_attributes(scene)


@pytest.mark.gl
def test_the_draw_item_world_is_the_only_copy_of_an_instance_pose(gl_renderer):
    fake = FakeCompiler()
    it = fake.add(item("a", [square(0.2), triangle()], world=translation(-0.5), color=(1.0, 0.0, 0.0)))
    render(fake)
    state = gl_renderer.state(fake)
    parts = [draw for _key, draw in state.instances[("a",)].parts]
    assert len(parts) == 2 and all(draw.item is it for draw in parts)
    it.world = translation(0.5)
    fake.queue("moved", it)
    rgb, _ = render(fake)
    assert rgb[N // 2, N // 4].tolist() == [0, 0, 0] and rgb[N // 2, 3 * N // 4].tolist() == list(RED)
    for draw in parts:  # nothing copied: the pyrender Node keeps the identity, the pose is read from the item
        assert draw.item.world is it.world
        np.testing.assert_array_equal(state.scene.get_pose(draw.node), np.eye(4))
    assert stats(fake)["pose_updates"] == 2
