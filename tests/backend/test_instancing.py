"""The draw loop's instancing: shapes sharing geometry, appearance, lights and fog are one GL draw.

Every case is rendered twice: as built (shared geometry: instanced draws) and with each shape given a
geometry of its own (one draw per shape), and the two pictures must be identical, pixel for pixel —
the instance rows carry exactly the matrices the per-shape draws used.  ``stats["draw_calls"]`` tells
how many draws the frame made.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    AmbientLight, Appearance, BoundingSphere, BranchGroup, Color3f, DirectionalLight, ExponentialFog, GeometryArray,
    Material, Point3d, Shape3D, Transform3D, TransformGroup, TransparencyAttributes, TriangleArray, Vector3d,
    Vector3f, snapshot,
)
from scenegraph.backend import get_offscreen_renderer

pytestmark = pytest.mark.gl(renderer="llvmpipe")

WIDE = BoundingSphere(Point3d(0, 0, 0), 100)


def cube(size=0.05) -> TriangleArray:
    """A closed cube with face normals (12 triangles)."""
    s = size
    corners = np.array([[x, y, z] for x in (-s, s) for y in (-s, s) for z in (-s, s)], float)
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    coords, normals = [], []
    for a, b, c, d in faces:
        n = np.cross(corners[b] - corners[a], corners[c] - corners[a])
        n /= np.linalg.norm(n)
        for i in (a, b, c, a, c, d):
            coords.extend(corners[i])
            normals.extend(n)
    geometry = TriangleArray(36, GeometryArray.COORDINATES | GeometryArray.NORMALS)
    geometry.set_coordinates(0, coords)
    geometry.set_normals(0, normals)
    return geometry


def appearance(rgb, transparency=0.0) -> Appearance:
    a = Appearance()
    m = Material()
    m.set_diffuse_color(Color3f(*rgb))
    m.set_specular_color(Color3f(1, 1, 1))
    a.set_material(m)
    if transparency:
        a.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.BLENDED, transparency))
    return a


def placed(x, y, k) -> Transform3D:
    """A rotated, sometimes non-uniformly scaled placement (the normalize path) at (x, y)."""
    t = Transform3D()
    t.rot_y(0.3 + 0.17 * k)
    r = Transform3D()
    r.rot_x(0.2 + 0.11 * k)
    t.mul(r)
    if k % 4 == 1:
        s = Transform3D()
        s.set_scale(Vector3d(1.0, 1.6, 0.7))
        t.mul(s)
    t.set_translation(Vector3d(x, y, 0))
    return t


def grid(count, appearances, geometry_for, extra=None) -> BranchGroup:
    root = BranchGroup()
    side = math.ceil(math.sqrt(count))
    for k in range(count):
        x, y = (k % side) / side * 1.4 - 0.65, (k // side) / side * 1.4 - 0.65
        tg = TransformGroup(placed(x, y, k))
        tg.add_child(Shape3D(geometry_for(k), appearances[k % len(appearances)]))
        root.add_child(tg)
    light = DirectionalLight(Color3f(1, 1, 1), Vector3f(-0.4, -0.5, -1))
    light.set_influencing_bounds(WIDE)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.set_influencing_bounds(WIDE)
    root.add_child(light)
    root.add_child(ambient)
    if extra is not None:
        extra(root)
    return root


def render(root) -> tuple[np.ndarray, int]:
    stats = get_offscreen_renderer().stats
    before = stats["draw_calls"]
    image = np.asarray(snapshot(root, size=(128, 128)))
    return image, stats["draw_calls"] - before


def shared_and_separate(count, appearances, extra=None):
    shared = cube()
    return (render(grid(count, appearances, lambda k: shared, extra)),
            render(grid(count, appearances, lambda k: cube(), extra)))


def test_shared_geometry_and_appearances_draw_once_per_appearance_with_the_same_pixels():
    appearances = [appearance(c) for c in ((1, 0, 0), (0, 1, 0), (0.3, 0.3, 1))]
    (image, draws), (alone, alone_draws) = shared_and_separate(49, appearances)
    assert draws == 3 and alone_draws == 49
    assert np.array_equal(image, alone)
    assert (image.sum(axis=2) > 0).sum() > 2000  # the cubes are there


def test_lights_and_fog_keep_shapes_apart():
    """Shapes under different light sets or fogs are drawn in different groups, correctly lit."""
    def scoped(root):
        spot = DirectionalLight(Color3f(0, 0, 1), Vector3f(0, 0, -1))
        spot.set_influencing_bounds(BoundingSphere(Point3d(-0.5, -0.5, 0), 0.4))
        fog = ExponentialFog(Color3f(0.5, 0.5, 0.5), 1.5)
        fog.set_influencing_bounds(BoundingSphere(Point3d(0.5, 0.5, 0), 0.4))
        root.add_child(spot)
        root.add_child(fog)

    (image, draws), (alone, _) = shared_and_separate(36, [appearance((1, 1, 0))], scoped)
    assert 1 < draws < 36
    assert np.array_equal(image, alone)


def test_transparent_shapes_stay_one_draw_each_in_their_order():
    appearances = [appearance((1, 0, 0)), appearance((0, 0, 1), transparency=0.5)]
    (image, draws), (alone, alone_draws) = shared_and_separate(16, appearances)
    assert draws == 1 + 8 and alone_draws == 16
    assert np.array_equal(image, alone)


def test_a_moved_instance_is_drawn_where_it_now_is():
    from scenegraph.testing.snapshot import offscreen_universe

    shared = cube()
    universe = offscreen_universe((96, 96))
    root = BranchGroup()
    groups = []
    for k in range(6):
        tg = TransformGroup(placed(-0.6 + 0.24 * k, 0, k))
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        tg.add_child(Shape3D(shared, appearance((0, 1, 0))))
        root.add_child(tg)
        groups.append(tg)
    light = DirectionalLight()
    light.set_influencing_bounds(WIDE)
    root.add_child(light)
    try:
        universe.add_branch_graph(root)
        before = np.asarray(snapshot(universe))
        groups[2].set_transform(placed(0.0, 0.5, 2))
        after = np.asarray(snapshot(universe))
    finally:
        universe.cleanup()
    assert not np.array_equal(before, after)
    expected_root = BranchGroup()
    for k, tg in enumerate(groups):
        t = Transform3D()
        tg.get_transform(t)
        copy = TransformGroup(t)
        copy.add_child(Shape3D(cube(), appearance((0, 1, 0))))
        expected_root.add_child(copy)
    light = DirectionalLight()
    light.set_influencing_bounds(WIDE)
    expected_root.add_child(light)
    assert np.array_equal(after, np.asarray(snapshot(expected_root, size=(96, 96))))


def test_the_frame_plan_is_reused_until_something_changes(monkeypatch):
    """A frame with nothing changed since the last (same scene generation, same view) reuses the
    instance rows; a move makes new rows but keeps the groups (only world matrices changed); another
    view makes new rows too; a new shape makes new groups."""
    from scenegraph.backend import _forward
    from scenegraph.testing.snapshot import offscreen_universe

    grouped, rows = [], []
    real_groups, real_prepare = _forward._instance_groups, _forward._Frame.prepare

    def prepare(frame, worlds):
        real_prepare(frame, worlds)
        rows.append(frame.rows)

    monkeypatch.setattr(_forward, "_instance_groups", lambda draws: grouped.append(len(draws)) or real_groups(draws))
    monkeypatch.setattr(_forward._Frame, "prepare", prepare)
    shared = cube()
    universe = offscreen_universe((64, 64))
    root = BranchGroup()
    root.set_capability(BranchGroup.ALLOW_CHILDREN_EXTEND)
    tg = TransformGroup(placed(0.0, 0.0, 0))
    tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.add_child(Shape3D(shared, appearance((1, 0, 0))))
    root.add_child(tg)
    root.add_child(Shape3D(shared, appearance((0, 1, 0))))
    light = DirectionalLight()
    light.set_influencing_bounds(WIDE)
    root.add_child(light)
    try:
        universe.add_branch_graph(root)
        first = np.asarray(snapshot(universe))
        assert first.any()
        again = np.asarray(snapshot(universe))
        assert (len(grouped), len(rows)) == (1, 1) and np.array_equal(first, again)
        tg.set_transform(placed(0.4, 0.3, 0))
        moved = np.asarray(snapshot(universe))
        assert (len(grouped), len(rows)) == (1, 2) and not np.array_equal(first, moved)
        assert not np.array_equal(rows[0], rows[1])
        view = universe.get_viewing_platform().get_view_platform_transform()
        t = Transform3D()
        view.get_transform(t)
        t.set_translation(Vector3d(0.1, 0.0, 2.6))
        view.set_transform(t)
        np.asarray(snapshot(universe))
        assert (len(grouped), len(rows)) == (1, 3)
        extra = BranchGroup()
        extra.add_child(Shape3D(shared, appearance((0, 0, 1))))
        root.add_child(extra)
        np.asarray(snapshot(universe))
        assert (len(grouped), len(rows)) == (2, 4)
    finally:
        universe.cleanup()


def test_shapes_outside_the_view_are_not_drawn_and_the_picture_is_the_same(monkeypatch):
    """View-frustum culling by bounding spheres: cubes left and right far outside the view, others
    straddling its edges; the culled frame equals the frame drawing everything."""
    from scenegraph.backend import _forward

    def scene():
        root = BranchGroup()
        for k in range(30):
            x = -3.0 + 0.2 * k  # from far left to far right: the view spans about -0.41 .. 0.41 at z = 0
            tg = TransformGroup(placed(x, 0.05 * (k % 5) - 0.1, k))
            tg.add_child(Shape3D(cube(0.08), appearance((1, 0.5, 0))))  # a geometry each: a draw each
            root.add_child(tg)
        lights_ = DirectionalLight(Color3f(1, 1, 1), Vector3f(-0.4, -0.5, -1))
        lights_.set_influencing_bounds(WIDE)
        root.add_child(lights_)
        return root

    culled, culled_draws = render(scene())
    with monkeypatch.context() as patch:
        patch.setattr(_forward, "_outside", lambda frame, spheres, worlds: None)
        everything, all_draws = render(scene())
    assert all_draws == 30 and 3 <= culled_draws <= 15  # generous spheres: more kept than show
    assert np.array_equal(culled, everything) and culled.any()
