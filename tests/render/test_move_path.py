"""The move path: ``Transform3D.set(ndarray)``, ``TransformGroup.setTransform`` and the seam's batched
placement of moved groups (``SceneExtractor._place_moves``) and light assignment (``_assign_many``)
give what the general paths give: the same transform state, and worlds and light sets bit for bit
equal to a fresh extraction's."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    BadTransformException,
    BoundingBox,
    BoundingPolytope,
    BoundingSphere,
    BranchGroup,
    CapabilityNotSetException,
    Color3f,
    DirectionalLight,
    ExponentialFog,
    GeometryArray,
    Group,
    Link,
    Locale,
    Material,
    Point3d,
    PointLight,
    Shape3D,
    SharedGroup,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3f,
    VirtualUniverse,
)
from scenegraph.behaviors.wakeup import WakeupOnTransformChange
from scenegraph.render import extract
from scenegraph.render.extract import SceneExtractor


def _geometry():
    geom = TriangleArray(3, GeometryArray.COORDINATES | GeometryArray.NORMALS)
    geom.set_coordinates(0, [0, 0, 0, 0.1, 0, 0, 0, 0.1, 0])
    geom.set_normals(0, [0, 0, 1] * 3)
    return geom


def _appearance():
    ap = Appearance()
    ap.set_material(Material())
    return ap


def _writable(matrix=None) -> TransformGroup:
    tg = TransformGroup() if matrix is None else TransformGroup(Transform3D(matrix))
    tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    return tg


def _random_rigid(rng, scale=1.0) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, :3] *= scale
    m[:3, 3] = rng.uniform(-2.0, 2.0, 3)
    return m


def _bits(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.int64)


def _assert_like_fresh(universe, extractor) -> None:
    """Every item's world, visibility, lights and fog are those of a fresh extraction, bit for bit."""
    fresh = SceneExtractor(universe)
    try:
        fresh.sync()
        assert set(fresh.items) == set(extractor.items)
        for key, item in fresh.items.items():
            ours = extractor.items[key]
            assert (_bits(ours.world) == _bits(item.world)).all(), key
            assert ours.visible == item.visible
            assert ours.lights == item.lights and ours.fog == item.fog, key
    finally:
        fresh.close()


def _scene(n=40, lights=True, prepare=None):
    """root -> n x (TG -> Shape3D); plus a TG holding a TG holding shapes, and lights with bounded regions
    (``prepare(root, tgs)`` is called before the branch goes live)."""
    root = BranchGroup()
    root.set_capability(Group.ALLOW_CHILDREN_WRITE)
    root.set_capability(Group.ALLOW_CHILDREN_EXTEND)
    geom, ap = _geometry(), _appearance()
    tgs = []
    for _ in range(n):
        tg = _writable()
        tg.add_child(Shape3D(geom, ap))
        tg.add_child(Shape3D(geom, ap))
        root.add_child(tg)
        tgs.append(tg)
    if lights:
        regions = [BoundingSphere(Point3d(0.5, 0.0, 0.0), 1.0), BoundingBox(Point3d(-2, -2, -2), Point3d(0, 0, 0)),
                   BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0), BoundingBox()]
        for i, region in enumerate(regions):
            light = DirectionalLight(Color3f(1.0, 0.5, 0.2), Vector3f(0.0, -1.0, -float(i + 1)))
            light.set_influencing_bounds(region)
            root.add_child(light)
    if prepare is not None:
        prepare(root, tgs)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    return universe, root, tgs


# -- Transform3D.set(ndarray) ------------------------------------------------------------------------------


@pytest.mark.parametrize("auto_normalize", [False, True])
def test_set_ndarray_leaves_the_state_the_sixteen_numbers_give(auto_normalize):
    rng = np.random.default_rng(1)
    for m in (_random_rigid(rng), _random_rigid(rng, 2.0), np.eye(4), rng.normal(size=(4, 4)),
              np.full((4, 4), np.nan)):
        fast, slow = Transform3D(), Transform3D()
        for t in (fast, slow):
            t.set_auto_normalize(auto_normalize)
            t.rot_x(0.3)
            t.get_type()
        fast.set(m)
        slow.set(m.ravel().tolist())
        assert (_bits(fast._m) == _bits(slow._m)).all()
        assert (fast._type, fast._dirty) == (slow._type, slow._dirty)
        assert fast.get_type() == slow.get_type() and fast.is_affine() == slow.is_affine()


def test_set_ndarray_copies_and_takes_any_layout():
    m = _random_rigid(np.random.default_rng(2))
    t = Transform3D()
    t.set(m)
    m[0, 3] = 99.0
    assert t._m[0, 3] != 99.0
    t.set(m.T.copy().T)  # a Fortran-ordered array: the same values
    assert np.array_equal(t._m, m)
    t.set(np.asfortranarray(m.astype(np.float32)))  # not float64: the general path
    assert np.array_equal(t._m, m.astype(np.float32).astype(np.float64))


# -- TransformGroup.setTransform ----------------------------------------------------------------------------


def _general(tg_matrix_state, value):
    """The state the general path (a checked copy, then _set_copy) leaves."""
    target = TransformGroup()
    target._transform._set_copy(target._validated(value, "setTransform"))
    t = target._transform
    return _bits(t._m).tolist(), t._type, t._dirty, t._auto_normalize


@pytest.mark.parametrize("kind", ["transform3d", "classified", "ndarray", "list"])
def test_set_transform_leaves_the_general_paths_state(kind):
    rng = np.random.default_rng(3)
    for m in (_random_rigid(rng), _random_rigid(rng, 0.5), np.eye(4)):
        if kind == "transform3d":
            value = Transform3D(m)
        elif kind == "classified":
            value = Transform3D(m)
            value.set_auto_normalize(True)
            value.get_type()
        elif kind == "ndarray":
            value = m.copy()
        else:
            value = m.ravel().tolist()
        before = None if not isinstance(value, Transform3D) else (_bits(value._m).tolist(), value._auto_normalize)
        tg = _writable()
        tg.set_transform(value)
        t = tg._transform
        assert (_bits(t._m).tolist(), t._type, t._dirty, t._auto_normalize) == _general(None, value)
        assert tg.get_transform().get_type() == Transform3D(m).get_type()
        if before is not None:  # the argument's values are left alone; its affine test is cached in it, as
            # Java3D's isAffine() caches it (TransformGroup.setTransform asks t1.isAffine())
            assert (_bits(value._m).tolist(), value._auto_normalize) == before
            assert value.get_type() == Transform3D(m).get_type() and not value._dirty & 0x01


@pytest.mark.parametrize("bad", [
    np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0.5, 0, 0, 1.0]]),
    np.diag([1.0, 1.0, 1.0, 2.0]),
    np.where(np.eye(4) > 0, np.nan, 0.0),
    np.array([[1, 0, 0, np.inf], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),
    np.array([[1e308, 1e308, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),  # finite: its sum is not
])
@pytest.mark.parametrize("as_transform", [False, True])
def test_set_transform_refuses_a_non_affine_matrix_and_keeps_the_old_one(bad, as_transform):
    good = _random_rigid(np.random.default_rng(4))
    tg = _writable(good)
    universe, _root, _ = _scene(1, lights=False)
    serial, revision = tg._transform_serial, tg.revision
    value = Transform3D(bad) if as_transform else bad.copy()
    affine = Transform3D(bad).is_affine()
    if affine:  # the huge finite entries: affine
        tg.set_transform(value)
        assert np.array_equal(tg._transform._m, bad)
        return
    with pytest.raises(BadTransformException):
        tg.set_transform(value)
    assert np.array_equal(tg._transform._m, good)
    assert (tg._transform_serial, tg.revision) == (serial, revision)


def test_set_transform_of_a_transform_already_known_non_affine_is_refused():
    t = Transform3D(np.diag([1.0, 1.0, 1.0, 2.0]))
    assert not t.is_affine()  # classified: the cached bit is read
    tg = _writable()
    with pytest.raises(BadTransformException):
        tg.setTransform(t)
    assert np.array_equal(tg._transform._m, np.eye(4))


def test_set_transform_needs_the_capability_when_live_or_compiled():
    m = _random_rigid(np.random.default_rng(5))
    tg = TransformGroup()
    tg.set_transform(m)  # not live: no capability needed
    root = BranchGroup()
    root.add_child(tg)
    Locale(VirtualUniverse()).add_branch_graph(root)
    for value in (m, Transform3D(m), m.ravel().tolist()):
        with pytest.raises(CapabilityNotSetException):
            tg.setTransform(value)
    compiled = BranchGroup()
    inner = TransformGroup()
    compiled.add_child(inner)
    compiled.compile()
    with pytest.raises(CapabilityNotSetException):
        inner.set_transform(m)


def test_set_transform_counts_wakes_and_notifies():
    universe, root, tgs = _scene(2, lights=False)
    tg = tgs[0]
    criterion = WakeupOnTransformChange(tg)
    criterion._arm(None, None)
    extractor = SceneExtractor(universe)
    extractor.sync()
    serial, revision = tg._transform_serial, tg.revision
    tg.setTransform(tg._transform._m.copy())  # the same value counts, as in Java3D
    assert (tg._transform_serial, tg.revision) == (serial + 1, revision + 1)
    criterion._poll(None, None)
    assert criterion._triggered
    assert id(tg) in extractor._dirty_nodes
    extractor.close()


def test_setTransform_twin_is_the_java_spelling():
    import inspect

    assert TransformGroup.setTransform._alias_of == "set_transform"
    assert inspect.signature(TransformGroup.setTransform) == inspect.signature(TransformGroup.set_transform)
    tg = _writable()
    m = _random_rigid(np.random.default_rng(6))
    tg.setTransform(m)
    assert np.array_equal(tg.getTransform()._m, m)
    with pytest.raises(TypeError):
        tg.setTransform("not a matrix")


def test_bounds_of_the_ancestors_follow_a_move():
    universe, root, tgs = _scene(3, lights=False)
    before = root.get_bounds()
    for _ in range(2):  # the second move finds the bounds stale already
        m = np.eye(4)
        m[:3, 3] = (5.0, 0.0, 0.0)
        tgs[0].set_transform(m)
        m[:3, 3] = (6.0, 1.0, 0.0)
        tgs[0].set_transform(m)
        after = root.get_bounds()
        assert after != before
        root._invalidate_bounds()
        assert root.get_bounds() == after
        m[:3, 3] = (0.0, 0.0, 0.0)
        tgs[0].set_transform(m)
        assert root.get_bounds() == before


# -- the seam -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [3, 40])  # below and above the count the light sets are computed together from
def test_moved_worlds_and_lights_are_a_fresh_extractions(n):
    rng = np.random.default_rng(7)
    universe, root, tgs = _scene(n)
    extractor = SceneExtractor(universe)
    extractor.sync()
    for _frame in range(4):
        t = Transform3D()
        for tg in tgs:
            t.set(_random_rigid(rng, rng.uniform(0.5, 2.0)))
            tg.setTransform(t)
        diff = extractor.sync()
        assert len(diff.moved) == 2 * n
        _assert_like_fresh(universe, extractor)
    # an unchanged value moves nothing
    for tg in tgs:
        tg.setTransform(tg._transform._m.copy())
    assert not extractor.sync().moved
    extractor.close()


def test_special_matrices_move_like_a_walk():
    universe, root, tgs = _scene(12)
    extractor = SceneExtractor(universe)
    extractor.sync()
    specials = [np.diag([-1.0, 1.0, 1.0, 1.0]), np.diag([0.0, 0.0, 0.0, 1.0]), np.eye(4) * -0.0 + np.eye(4),
                np.array([[1, 0, 0, -0.0], [0, 1, 0, 1e300], [0, 0, 1, 0], [0, 0, 0, 1.0]])]
    for i, tg in enumerate(tgs):
        tg.set_transform(specials[i % len(specials)])
    extractor.sync()
    _assert_like_fresh(universe, extractor)
    extractor.close()


def test_fallbacks_scoped_lights_polytopes_fogs_and_user_bounds():
    universe, root, tgs = _scene(20)
    geom = _geometry()
    extra = BranchGroup()
    scoped = PointLight()
    scoped.set_influencing_bounds(BoundingSphere(Point3d(0, 0, 0), 3.0))
    scoped.add_scope(tgs[0])
    poly = DirectionalLight()
    poly.set_influencing_bounds(BoundingPolytope(BoundingBox(Point3d(-1, -1, -1), Point3d(1, 1, 1))))
    fog1, fog2 = ExponentialFog(), ExponentialFog()
    fog1.set_influencing_bounds(BoundingSphere(Point3d(0, 0, 0), 2.0))
    fog2.set_influencing_bounds(BoundingSphere(Point3d(1, 0, 0), 2.0))
    user = Shape3D(geom, _appearance())
    user.set_bounds_auto_compute(False)
    user.set_bounds(BoundingSphere(Point3d(0, 0, 0), 0.5))
    holder = _writable()
    holder.add_child(user)
    for node in (fog1, fog2, holder):
        extra.add_child(node)
    root.add_child(extra)
    extractor = SceneExtractor(universe)
    extractor.sync()
    rng = np.random.default_rng(8)
    for stage in ("fogs", "poly", "scoped"):
        if stage == "poly":
            root.add_child(_branch(poly))
        if stage == "scoped":
            root.add_child(_branch(scoped))
        for tg in (*tgs, holder):
            tg.set_transform(_random_rigid(rng))
        extractor.sync()
        _assert_like_fresh(universe, extractor)
    extractor.close()


def _branch(node):
    bg = BranchGroup()
    bg.add_child(node)
    return bg


def test_a_group_moved_below_another_moved_group():
    rng = np.random.default_rng(9)
    root = BranchGroup()
    geom, ap = _geometry(), _appearance()
    outers, inners = [], []
    for _ in range(10):
        outer, inner = _writable(), _writable()
        inner.add_child(Shape3D(geom, ap))
        outer.add_child(inner)
        outer.add_child(Shape3D(geom, ap))
        root.add_child(outer)
        outers.append(outer)
        inners.append(inner)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    extractor = SceneExtractor(universe)
    extractor.sync()
    for order in ("inner first", "outer first"):
        for outer, inner in zip(outers, inners):
            pair = (inner, outer) if order == "inner first" else (outer, inner)
            for tg in pair:
                tg.set_transform(_random_rigid(rng))
        extractor.sync()
        _assert_like_fresh(universe, extractor)
    extractor.close()


def test_groups_moved_under_links_to_a_shared_group():
    rng = np.random.default_rng(10)
    shared = SharedGroup()
    geom, ap = _geometry(), _appearance()
    inside = []
    for _ in range(9):
        tg = _writable()
        tg.add_child(Shape3D(geom, ap))
        shared.add_child(tg)
        inside.append(tg)
    root = BranchGroup()
    places = []
    for x in (-1.0, 1.0):
        place = _writable()
        place.add_child(Link(shared))
        root.add_child(place)
        places.append(place)
        m = np.eye(4)
        m[0, 3] = x
        place.set_transform(m)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    extractor = SceneExtractor(universe)
    extractor.sync()
    assert len(extractor.items) == 18
    for frame in range(3):
        for tg in inside:
            tg.set_transform(_random_rigid(rng))
        if frame == 2:
            places[0].set_transform(_random_rigid(rng))
        diff = extractor.sync()
        assert len(diff.moved) == 18
        _assert_like_fresh(universe, extractor)
    extractor.close()


def test_a_group_moved_then_removed_in_the_same_frame():
    universe, root, tgs = _scene(10)
    branch = BranchGroup()
    branch.set_capability(BranchGroup.ALLOW_DETACH)
    tg = _writable()
    shape = Shape3D(_geometry(), _appearance())
    tg.add_child(shape)
    branch.add_child(tg)
    root.add_child(branch)
    extractor = SceneExtractor(universe)
    extractor.sync()
    rng = np.random.default_rng(11)
    for other in tgs:
        other.set_transform(_random_rigid(rng))
    tg.set_transform(_random_rigid(rng))
    branch.detach()
    diff = extractor.sync()
    assert (id(shape),) in diff.removed and (id(shape),) not in extractor.items
    assert all(item.shape is not shape for item in diff.moved)
    _assert_like_fresh(universe, extractor)
    extractor.close()


def test_assign_many_is_the_scalar_assignment():
    universe, root, tgs = _scene(30)
    extractor = SceneExtractor(universe)
    extractor.sync()
    rng = np.random.default_rng(12)
    for tg in tgs:
        tg.set_transform(_random_rigid(rng, rng.uniform(0.1, 3.0)))
    extractor.sync()
    state = extractor._env_state
    items = list(extractor.items.values())
    assert extract._plain_regions(state)
    many = extract._assign_many(items, state)
    for item, result in zip(items, many):
        assert result == extract.assign(extractor._world_bounds(item), state, None)
    extractor.close()


def test_moves_through_the_backend_pose_count():
    backend = pytest.importorskip("scenegraph.backend")
    try:
        renderer = backend.get_offscreen_renderer()
    except Exception as exc:  # noqa: BLE001 - no GL here
        pytest.skip(f"no offscreen renderer: {exc}")
    universe, root, tgs = _scene(20)
    extractor = SceneExtractor(universe)
    try:
        renderer.update(extractor)
    except Exception as exc:  # noqa: BLE001
        pytest.skip(f"no GL: {exc}")
    stats = renderer.scene_stats(extractor)
    before = stats["pose_updates"]
    rng = np.random.default_rng(13)
    for tg in tgs:
        tg.set_transform(_random_rigid(rng))
    renderer.update(extractor)
    assert stats["pose_updates"] - before == 40
    extractor.close()


# -- loose plans: the same groups moved one by one, frame after frame ------------------------------------
def _loose_plans(extractor) -> list:
    return [plan for plan in extractor._plans.values() if plan.loose]


def test_groups_moved_every_frame_are_served_by_a_loose_plan_with_a_walks_results():
    rng = np.random.default_rng(21)
    inner = _writable()  # a moved group below a moved group
    inner.add_child(Shape3D(_geometry(), _appearance()))
    def prepare(root, tgs):
        tgs[0].add_child(inner)
        tgs[3].get_child(0).set_capability(Shape3D.ALLOW_BOUNDS_WRITE)

    universe, root, tgs = _scene(40, prepare=prepare)
    extractor = SceneExtractor(universe)
    extractor.sync()
    for frame in range(6):
        t = Transform3D()
        for tg in tgs:
            t.set(_random_rigid(rng, rng.uniform(0.5, 2.0)))
            tg.setTransform(t)
        if frame % 2:
            inner.setTransform(_random_rigid(rng))
        diff = extractor.sync()
        assert len(diff.moved) >= 2 * len(tgs)
        _assert_like_fresh(universe, extractor)
        assert len(_loose_plans(extractor)) == (1 if frame >= 1 else 0)  # the same groups twice: a plan
    plan = _loose_plans(extractor)[0]
    assert plan.env is not None  # the light sets of its frames came from the plan's boxes and codes
    # a shape's bounds change under the plan (its light sets follow), then the moves go on
    shape = tgs[3].get_child(0)
    shape.set_bounds(BoundingBox(Point3d(3.0, 3.0, 3.0), Point3d(4.0, 4.0, 4.0)))
    for tg in tgs:
        tg.setTransform(_random_rigid(rng))
    extractor.sync()
    _assert_like_fresh(universe, extractor)
    for _frame in range(2):
        for tg in tgs:
            tg.setTransform(_random_rigid(rng))
        extractor.sync()
        _assert_like_fresh(universe, extractor)
    assert plan.env is not None and plan in _loose_plans(extractor)
    # only some of them move: the others stay; an unchanged value moves nothing
    for tg in tgs[::3]:
        tg.setTransform(_random_rigid(rng))
    assert len(extractor.sync().moved) == 2 * len(tgs[::3]) + 1  # (tgs[0] carries the inner shape)
    _assert_like_fresh(universe, extractor)
    for tg in tgs:
        tg.setTransform(tg._transform._m.copy())
    assert not extractor.sync().moved
    extractor.close()


def test_a_loose_plan_is_dropped_when_its_groups_stop_moving_and_on_structure_changes():
    rng = np.random.default_rng(22)
    universe, root, tgs = _scene(40)
    extractor = SceneExtractor(universe)
    extractor.sync()

    def move_all():
        for tg in tgs:
            tg.setTransform(_random_rigid(rng))
        extractor.sync()
        _assert_like_fresh(universe, extractor)

    move_all(), move_all()
    assert _loose_plans(extractor)
    for _ in range(extract._LOOSE_IDLE + 1):
        extractor.sync()
    assert not _loose_plans(extractor)
    move_all()  # walked again, then planned again
    move_all()
    assert _loose_plans(extractor)
    # a branch (with a group that then moves too) attached, then detached, while the plan serves the others
    branch = BranchGroup()
    branch.set_capability(BranchGroup.ALLOW_DETACH)
    extra = _writable()
    extra.add_child(Shape3D(_geometry(), _appearance()))
    branch.add_child(extra)
    root.add_child(branch)
    assert not _loose_plans(extractor)  # dropped: the places are walked again from settled worlds
    tgs.append(extra)
    move_all(), move_all()
    assert _loose_plans(extractor)
    branch.detach()
    tgs.remove(extra)
    move_all(), move_all()
    assert _loose_plans(extractor) and id(extra) not in extractor._loose_of
    extractor.close()


def test_a_transform_group_array_over_loosely_planned_groups():
    from scenegraph import TransformGroupArray

    rng = np.random.default_rng(23)
    universe, root, tgs = _scene(40)
    extractor = SceneExtractor(universe)
    extractor.sync()
    for _ in range(3):
        for tg in tgs:
            tg.setTransform(_random_rigid(rng))
        extractor.sync()
    assert _loose_plans(extractor)
    with TransformGroupArray(tgs) as array:
        for _ in range(3):
            array.set_transforms(np.stack([_random_rigid(rng) for _ in tgs]))
            extractor.sync()
            _assert_like_fresh(universe, extractor)
            assert not _loose_plans(extractor)
    for tg in tgs:
        tg.setTransform(_random_rigid(rng))
    extractor.sync()
    _assert_like_fresh(universe, extractor)
    extractor.close()
