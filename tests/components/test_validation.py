"""Bad values are refused at the call that receives them, and the object keeps its state.

Java3D stores NaN and infinities (its results are "undefined": black or
missing shapes), lets impossible views reach the renderer, and builds
primitives of any size.  Each case here raised late, in a dependency's words
(pyrender, ZeroDivisionError, numpy's MemoryError), or never returned.
"""

from __future__ import annotations

import contextlib
import math
import signal

import numpy as np
import pytest

from scenegraph import (
    Background,
    BoundingBox,
    BoundingSphere,
    BranchGroup,
    Color3f,
    ColoringAttributes,
    DirectionalLight,
    ExponentialFog,
    GeometryArray,
    IndexedTriangleArray,
    LinearFog,
    LineAttributes,
    Material,
    Point3f,
    PointAttributes,
    PointLight,
    PolygonAttributes,
    RenderingAttributes,
    Shape3D,
    SpotLight,
    TransparencyAttributes,
    TriangleArray,
    Vector3f,
    View,
    snapshot,
)
from scenegraph.exceptions import IllegalArgumentException, IllegalStateException
from scenegraph.utils.geometry import Box, Cone, Cylinder, Primitive, Sphere
from scenegraph.utils.geometry.cone import cone_triangles
from scenegraph.utils.geometry.cylinder import cylinder_triangles
from scenegraph.utils.geometry.sphere import sphere_triangles
from scenegraph.testing.snapshot import offscreen_universe
from scenegraph.view.camera import compute_camera

NAN, INF = math.nan, math.inf
BAD = [NAN, INF, -INF, 1e39]  # 1e39 is finite as a double, infinite as a Java float
GA = GeometryArray
F = Primitive.GENERATE_NORMALS | Primitive.GEOMETRY_NOT_SHARED


@contextlib.contextmanager
def time_guard(seconds: int = 30):
    """Fail (instead of hanging the suite) if the block runs longer than ``seconds``."""

    def expired(signum, frame):
        raise TimeoutError(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


# -- colours, vectors and floats of the appearance components, lights, fog, background -----------------------
def _tuple(value):
    return tuple(value) if not hasattr(value, "x") else (value.x, value.y, value.z)


# (factory, setter, getter, a good value's arguments); the setter is called with a bad value in one slot
COLOUR_SETTERS = [
    (Material, "setAmbientColor", "getAmbientColor"),
    (Material, "setEmissiveColor", "getEmissiveColor"),
    (Material, "setDiffuseColor", "getDiffuseColor"),
    (Material, "setSpecularColor", "getSpecularColor"),
    (ColoringAttributes, "setColor", "getColor"),
    (Background, "setColor", "getColor"),
    (DirectionalLight, "setColor", "getColor"),
    (DirectionalLight, "setDirection", "getDirection"),
    (PointLight, "setPosition", "getPosition"),
    (PointLight, "setAttenuation", "getAttenuation"),
    (SpotLight, "setDirection", "getDirection"),
    (LinearFog, "setColor", "getColor"),
    (ExponentialFog, "setColor", "getColor"),
]


@pytest.mark.parametrize(("factory", "setter", "getter"), COLOUR_SETTERS)
@pytest.mark.parametrize("bad", BAD)
def test_non_finite_colour_or_vector_is_refused_and_the_old_value_kept(factory, setter, getter, bad):
    obj = factory()
    getattr(obj, setter)(0.25, 0.5, 0.75)
    with pytest.raises(IllegalArgumentException, match=f"{setter}.*not finite"):
        getattr(obj, setter)(0.25, bad, 0.75)
    with pytest.raises(IllegalArgumentException, match=setter):
        getattr(obj, setter)((bad, 0.0, 0.0))
    assert _tuple(getattr(obj, getter)()) == (0.25, 0.5, 0.75)


# (factory, setter, getter, a good value)
FLOAT_SETTERS = [
    (Material, "setShininess", "getShininess", 10.0),
    (TransparencyAttributes, "setTransparency", "getTransparency", 0.5),
    (PointAttributes, "setPointSize", "getPointSize", 2.0),
    (LineAttributes, "setLineWidth", "getLineWidth", 2.0),
    (PolygonAttributes, "setPolygonOffset", "getPolygonOffset", 1.0),
    (PolygonAttributes, "setPolygonOffsetFactor", "getPolygonOffsetFactor", 1.0),
    (RenderingAttributes, "setAlphaTestValue", "getAlphaTestValue", 0.5),
    (SpotLight, "setConcentration", "getConcentration", 8.0),
    (ExponentialFog, "setDensity", "getDensity", 0.5),
    (LinearFog, "setFrontDistance", "getFrontDistance", 0.5),
    (LinearFog, "setBackDistance", "getBackDistance", 5.0),
]


@pytest.mark.parametrize(("factory", "setter", "getter", "good"), FLOAT_SETTERS)
@pytest.mark.parametrize("bad", [NAN, INF, -INF])
def test_non_finite_float_is_refused_and_the_old_value_kept(factory, setter, getter, good, bad):
    obj = factory()
    getattr(obj, setter)(good)
    with pytest.raises(IllegalArgumentException, match=f"{setter}.*not finite"):
        getattr(obj, setter)(bad)
    assert getattr(obj, getter)() == good


def test_float_overflowing_a_java_float_is_refused():
    m = Material()
    with pytest.raises(IllegalArgumentException, match="setShininess: 1e\\+39 is not finite as a Java float"):
        m.setShininess(1e39)
    fog = ExponentialFog()
    with pytest.raises(IllegalArgumentException, match="setDensity"):
        fog.setDensity(-1e39)
    assert fog.getDensity() == 1.0
    fog = LinearFog()
    fog.setBackDistance(1e39)  # a double distance: 1e39 is fine
    assert fog.getBackDistance() == 1e39


def test_nan_spread_angle_is_refused():
    spot = SpotLight()
    spot.setSpreadAngle(0.5)
    with pytest.raises(IllegalArgumentException, match="setSpreadAngle: the spread angle is NaN"):
        spot.setSpreadAngle(NAN)
    assert spot.getSpreadAngle() == float(np.float32(0.5))


@pytest.mark.parametrize(
    "make",
    [
        lambda: Material(Color3f(), Color3f(), Color3f(NAN, 0, 0), Color3f(), 10.0),
        lambda: Material(Color3f(), Color3f(), Color3f(), Color3f(), NAN),
        lambda: ColoringAttributes(0.1, INF, 0.1, ColoringAttributes.SHADE_FLAT),
        lambda: ColoringAttributes(Color3f(NAN, 0, 0), ColoringAttributes.SHADE_FLAT),
        lambda: TransparencyAttributes(TransparencyAttributes.BLENDED, NAN),
        lambda: PointAttributes(INF, False),
        lambda: LineAttributes(NAN, LineAttributes.PATTERN_SOLID, False),
        lambda: PolygonAttributes(PolygonAttributes.POLYGON_FILL, PolygonAttributes.CULL_NONE, NAN),
        lambda: Background(NAN, 0.0, 0.0),
        lambda: Background(Color3f(0, INF, 0)),
        lambda: DirectionalLight(Color3f(1, 1, 1), Vector3f(NAN, 0, 0)),
        lambda: PointLight(Color3f(1, 1, 1), Point3f(INF, 0, 0), Point3f(1, 0, 0)),
        lambda: SpotLight(Color3f(1, 1, 1), Point3f(), Point3f(1, 0, 0), Vector3f(0, 0, -1), NAN, 0.0),
        lambda: SpotLight(Color3f(1, 1, 1), Point3f(), Point3f(1, 0, 0), Vector3f(0, 0, -1), 0.5, INF),
        lambda: LinearFog(Color3f(1, 1, 1), NAN, 1.0),
        lambda: LinearFog(0.5, 0.5, 0.5, 0.1, INF),
        lambda: ExponentialFog(Color3f(1, 1, 1), NAN),
        lambda: ExponentialFog(NAN, 0.0, 0.0),
    ],
)
def test_constructors_refuse_non_finite_values(make):
    with pytest.raises(IllegalArgumentException, match="not finite|NaN"):
        make()


# -- vertex arrays, by copy ----------------------------------------------------------------------------------
def _triangle(fmt=GA.COORDINATES | GA.NORMALS | GA.COLOR_4 | GA.TEXTURE_COORDINATE_2) -> TriangleArray:
    g = TriangleArray(3, fmt)
    g.setCoordinates(0, [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)])
    return g


@pytest.mark.parametrize(
    ("setter", "width", "noun"),
    [
        ("setNormals", 3, "normal"),
        ("setColors", 4, "color"),
        ("setCoordinates", 3, "coordinate"),
    ],
)
@pytest.mark.parametrize("bad", BAD)
def test_bulk_set_names_the_first_bad_vertex_and_changes_nothing(setter, width, noun, bad):
    g = _triangle()
    rows = np.full((3, width), 0.5)
    getattr(g, setter)(0, rows)
    before = g.revision
    rows[2, 1] = bad
    rows[2, 2] = NAN  # the first bad element is still vertex 2
    with pytest.raises(IllegalArgumentException, match=f"{setter}: {noun} of vertex 2 .* is not finite"):
        getattr(g, setter)(0, rows)
    bad_first = np.full((2, width), 0.25)
    bad_first[1, 0] = bad
    with pytest.raises(IllegalArgumentException, match=f"{noun} of vertex 2 "):
        getattr(g, setter)(1, bad_first)  # vertex numbers count from the destination index
    got = getattr(g, "get" + setter[3:])(0)
    assert np.all(got == np.float32(0.5)) and g.revision == before


def test_single_element_setters_and_texture_coordinates():
    g = _triangle()
    with pytest.raises(IllegalArgumentException, match=r"setNormal: normal of vertex 1 \[0.0, nan, 1.0\]"):
        g.setNormal(1, 0.0, NAN, 1.0)
    with pytest.raises(IllegalArgumentException, match="setColor: color of vertex 0"):
        g.setColor(0, (1e39, 0.0, 0.0, 1.0))  # float32 overflow
    with pytest.raises(IllegalArgumentException, match="Coordinates: texture coordinate of vertex 1"):
        g.setTextureCoordinates(0, 0, [(0.0, 0.0), (INF, 0.0)])
    with pytest.raises(IllegalArgumentException, match="Coordinate: texture coordinate of vertex 2"):
        g.setTextureCoordinate(0, 2, (0.0, NAN))
    assert not g.getNormals(0).any() and not g.getColors(0).any() and not g.getTextureCoordinates(0, 0).any()


def test_two_texture_sets_are_named_in_the_message():
    g = TriangleArray(3, GA.COORDINATES | GA.TEXTURE_COORDINATE_2, 2, [0, 1])
    with pytest.raises(IllegalArgumentException, match=r"texture coordinate \(set 1\) of vertex 0"):
        g.setTextureCoordinates(1, 0, [(NAN, 0.0)])


# -- vertex arrays, by reference -----------------------------------------------------------------------------
BYREF = GA.COORDINATES | GA.NORMALS | GA.BY_REFERENCE


def _by_ref():
    g = TriangleArray(3, BYREF)
    coords = np.array([0, 0, 0, 1, 0, 0, 0, 1, 0], np.float64)
    normals = np.tile(np.float32([0, 0, 1]), 3)
    g.setCoordRefDouble(coords)
    g.setNormalRefFloat(normals)
    return g, coords, normals


def test_set_ref_refuses_an_array_with_nan():
    g, coords, normals = _by_ref()
    bad = normals.copy()
    bad[4] = NAN
    with pytest.raises(IllegalArgumentException, match=r"setNormalRefFloat: normal array element 1 \[0.0,"):
        g.setNormalRefFloat(bad)
    assert g.getNormalRefFloat() is normals
    with pytest.raises(IllegalArgumentException, match="setColorRefFloat: color array element 2"):
        c = TriangleArray(3, GA.COORDINATES | GA.COLOR_3 | GA.BY_REFERENCE)
        c.setColorRefFloat([0.0] * 6 + [1e39, 0.0, 0.0])  # infinite as the float32 stored


def test_update_data_that_writes_nan_raises_and_keeps_the_last_good_state():
    g, coords, normals = _by_ref()
    shape = Shape3D(g)
    bounds_before = g._bounding_box()
    revision = g.revision

    def poison(geometry):
        normals[7] = NAN

    with pytest.raises(IllegalArgumentException, match=r"updateData: the array of setNormalRefFloat: .* 2 "):
        g.updateData(poison)
    assert g.revision == revision  # not marked changed: renderers keep the last data that passed
    assert shape is not None and g._bounding_box() is bounds_before
    normals[7] = 1.0

    def move(geometry):
        coords[0] = -1.0

    g.updateData(move)  # fixed: accepted, and now the change reaches everyone
    assert g.revision > revision and g._bounding_box().getLower().x == -1.0

    def poison_coords(geometry):
        coords[5] = INF

    with pytest.raises(IllegalArgumentException, match="setCoordRefDouble: coordinate array element 1"):
        g.updateData(poison_coords)


def test_update_data_in_by_copy_mode_checks_each_set():
    g = _triangle(GA.COORDINATES | GA.NORMALS)
    with pytest.raises(IllegalArgumentException, match="setNormal: normal of vertex 0"):
        g.updateData(lambda geometry: geometry.setNormal(0, (NAN, 0, 0)))
    assert not g.getNormals(0).any()


# -- vertex counts whose arrays would not fit ----------------------------------------------------------------
def test_huge_vertex_count_is_refused_before_allocating():
    with time_guard():
        with pytest.raises(IllegalArgumentException, match="TriangleArray: vertexCount 300000000 needs"):
            TriangleArray(300_000_000, GA.COORDINATES | GA.NORMALS)
        with pytest.raises(IllegalArgumentException, match="vertexCount 3000000000 does not fit Java's int"):
            TriangleArray(3_000_000_000, GA.COORDINATES)
        with pytest.raises(IllegalArgumentException, match="TriangleArray: indexCount 600000000 needs"):
            IndexedTriangleArray(3, GA.COORDINATES | GA.NORMALS, 600_000_000)


def test_vertex_count_limit_is_exact(monkeypatch):
    monkeypatch.setattr(GeometryArray, "MAX_DATA_BYTES", 3 * (24 + 12))  # 3 vertices with normals
    assert TriangleArray(3, GA.COORDINATES | GA.NORMALS).getVertexCount() == 3
    with pytest.raises(IllegalArgumentException, match="vertexCount 6 needs 216 bytes"):
        TriangleArray(6, GA.COORDINATES | GA.NORMALS)
    assert TriangleArray(6, GA.COORDINATES | GA.BY_REFERENCE).getVertexCount() == 6  # allocates nothing
    monkeypatch.setattr(GeometryArray, "MAX_DATA_BYTES", 24 + 4 * 3)
    assert IndexedTriangleArray(1, GA.COORDINATES, 3).getIndexCount() == 3
    with pytest.raises(IllegalArgumentException, match="indexCount 6 needs 48 bytes"):
        IndexedTriangleArray(1, GA.COORDINATES, 6)


# -- the View ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("fov", [0.0, -0.1, math.pi, 4.0, NAN, INF])
def test_field_of_view_outside_0_pi_is_refused(fov):
    view = View()
    view.setFieldOfView(1.0)
    with pytest.raises(IllegalArgumentException, match=r"setFieldOfView.*\(0, π\)"):
        view.setFieldOfView(fov)
    assert view.getFieldOfView() == 1.0


@pytest.mark.parametrize("plane", ["Front", "Back"])
@pytest.mark.parametrize("distance", [0.0, -1.0, NAN, INF, -INF])
def test_clip_distance_refused_under_an_eye_policy(plane, distance):
    view = View()
    getattr(view, f"set{plane}ClipDistance")(0.5)
    with pytest.raises(IllegalArgumentException, match=f"set{plane}ClipDistance"):
        getattr(view, f"set{plane}ClipDistance")(distance)
    assert getattr(view, f"get{plane}ClipDistance")() == 0.5


def test_clip_distance_policies_that_measure_from_the_screen_take_negative_distances():
    view = View()
    view.setFrontClipPolicy(View.PHYSICAL_SCREEN)
    view.setFrontClipDistance(-0.1)  # 0.1 m in front of the screen: between it and the eye
    assert view.getFrontClipDistance() == -0.1
    with pytest.raises(IllegalArgumentException, match="must be finite"):
        view.setFrontClipDistance(NAN)


def test_inverted_clip_planes_raise_at_the_render_naming_both_distances():
    universe = offscreen_universe((32, 32))
    try:
        view = universe.getViewer().getView()
        view.setFrontClipDistance(2.0)  # each value valid alone, as Java3D allows them to be set
        view.setBackClipDistance(1.0)
        with pytest.raises(IllegalStateException, match=r"front clip distance 2\.0 \(PHYSICAL_EYE\).*"
                           r"back clip distance 1\.0 \(PHYSICAL_EYE\)"):
            compute_camera(view, universe.getCanvas())
        view.setBackClipDistance(20.0)
        camera = compute_camera(view, universe.getCanvas())
        assert 0.0 < camera.znear < camera.zfar
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_inverted_clip_planes_fail_the_render_in_our_words():
    universe = offscreen_universe((32, 32))
    try:
        view = universe.getViewer().getView()
        view.setFrontClipDistance(2.0)
        view.setBackClipDistance(1.0)
        root = BranchGroup()
        root.addChild(Box())
        universe.addBranchGraph(root)
        with pytest.raises(IllegalStateException, match="front clip distance 2.0"):
            snapshot(universe)
    finally:
        universe.cleanup()


# -- primitives ----------------------------------------------------------------------------------------------
def test_float_divisions_name_divisions():
    with pytest.raises(TypeError, match="Sphere: divisions must be an int, got float 16.5"):
        Sphere(1.0, Primitive.GENERATE_NORMALS, 16.5)
    with pytest.raises(TypeError, match="Cylinder: xdivision must be an int"):
        Cylinder(1.0, 2.0, Primitive.GENERATE_NORMALS, 10.5, 1, None)
    with pytest.raises(TypeError, match="Cone: ydivision must be an int"):
        Cone(1.0, 2.0, Primitive.GENERATE_NORMALS, 10, 2.0, None)
    with pytest.raises(TypeError, match="appearance must be an Appearance"):
        Sphere(1.0, Primitive.GENERATE_NORMALS, "shiny")  # not a number: the appearance overload


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Sphere(1.0, F, 10**6), "Sphere: divisions 1000000 would make 500,000,000,000 triangles"),
        (lambda: Cylinder(1.0, 2.0, F, 10**6, 10**6, None), "Cylinder: xdivision 1000000 x ydivision"),
        (lambda: Cylinder(1.0, 2.0, F, 3000, 3000, None), "would make 18,011,998 triangles"),
        (lambda: Cone(1.0, 2.0, F, 10**6, 10**6, None), "Cone: xdivision 1000000 x ydivision 1000000"),
        (lambda: Sphere(1.0, F, 2004), "2,008,008 triangles, more than Primitive.MAX_TRIANGLES = 2,000,000"),
    ],
)
def test_formerly_endless_primitives_raise_at_once(make, message):
    with time_guard():
        with pytest.raises(IllegalArgumentException, match=message):
            make()


@pytest.mark.parametrize(
    ("make", "count"),
    [
        (lambda d: Sphere(1.0, F, d), sphere_triangles),
        (lambda d: Cylinder(1.0, 2.0, F, d, d + 1, None), lambda d: cylinder_triangles(d, d + 1)),
        (lambda d: Cone(1.0, 2.0, F, d, d + 1, None), lambda d: cone_triangles(d, d + 1)),
        (lambda d: Cone(1.0, 2.0, F, d, 1, None), lambda d: cone_triangles(d, 1)),
    ],
)
def test_triangle_limit_counts_what_would_be_built(monkeypatch, make, count):
    for d in (1, 3, 7, 15, 16, 50):
        built = make(d)
        parts = [built.getShape(i) for i in range(built._NUM_PARTS)]
        triangles = sum(len(g._triangles()) for p in parts for g in p.getAllGeometries())
        assert count(d) == triangles
    monkeypatch.setattr(Primitive, "MAX_TRIANGLES", count(8))
    assert make(8) is not None  # at the limit: built
    with pytest.raises(IllegalArgumentException, match=f"would make {count(9):,} triangles"):
        make(9)


def test_existing_sizes_are_far_below_the_limit():
    assert Primitive.MAX_TRIANGLES == 2_000_000
    assert Sphere(0.4, Primitive.GENERATE_TEXTURE_COORDS, 50).getNumTriangles() == 1352
    assert sphere_triangles(2000) == Primitive.MAX_TRIANGLES


# -- bounds --------------------------------------------------------------------------------------------------
def test_bounding_sphere_refuses_nan_radius_and_non_finite_center():
    with pytest.raises(IllegalArgumentException, match="radius is NaN"):
        BoundingSphere((0, 0, 0), NAN)
    for bad in (NAN, INF):
        with pytest.raises(IllegalArgumentException, match="BoundingSphere center.*not finite"):
            BoundingSphere((0, bad, 0), 1.0)
    s = BoundingSphere((1, 2, 3), 4.0)
    with pytest.raises(IllegalArgumentException, match="set_radius"):
        s.set_radius(NAN)
    with pytest.raises(IllegalArgumentException, match="set_center"):
        s.set_center((0, 0, -INF))
    assert (s.get_center().x, s.get_center().y, s.get_center().z, s.get_radius()) == (1, 2, 3, 4)
    assert BoundingSphere((0, 0, 0), INF).getRadius() == INF  # infinite spheres are still fine
    assert BoundingSphere((0, 0, 0), -1.0).isEmpty()  # and negative radii make empty ones


def test_bounding_box_refuses_nan_corners():
    with pytest.raises(IllegalArgumentException, match="BoundingBox upper"):
        BoundingBox((0, 0, 0), (1, NAN, 1))
    b = BoundingBox((0, 0, 0), (1, 1, 1))
    with pytest.raises(IllegalArgumentException, match="set_lower"):
        b.set_lower(NAN, 0, 0)
    with pytest.raises(IllegalArgumentException, match="set_upper"):
        b.set_upper((1, 1, NAN))
    assert tuple(b.get_lower()) == (0, 0, 0) and tuple(b.get_upper()) == (1, 1, 1)
    assert not BoundingBox((-INF,) * 3, (INF,) * 3).isEmpty()  # infinite corners are still fine
