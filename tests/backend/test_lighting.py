"""Lighting: Java3D's rules for what is lit, its lights, and the fixed-function lighting equation.

Frames are rendered the Java3D way (SimpleUniverse, nominal viewing transform,
off-screen Canvas3D on the reference Screen3D): the z = 0 plane spans
x, y in [-1, 1] and the eye sits at z = 1/tan(π/8) looking down -z, so eye
space is world space shifted by that distance.  Expected colours come from
:func:`fixed_function`, a numpy transcription of the OpenGL 1.x equation Java3D
relies on (Java3D's RenderMolecule and JoglPipeline), compared within 1 level of 255 (8-bit rounding).
Flat-shaded triangles take the colour of their last vertex (GL's provoking
vertex), which pins point and spot lights to one known vertex.
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from scenegraph import snapshot
from scenegraph import (
    AmbientLight,
    Appearance,
    BoundingLeaf,
    BoundingSphere,
    BranchGroup,
    ColoringAttributes,
    Color3f,
    DirectionalLight,
    GeometryArray,
    Group,
    Link,
    Locale,
    Material,
    Point3d,
    Point3f,
    PointLight,
    PolygonAttributes,
    QuadArray,
    Shape3D,
    SharedGroup,
    SpotLight,
    Switch,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3d,
    Vector3f,
    VirtualUniverse,
)
from scenegraph.backend._lighting import pack_lights
from scenegraph.render.extract import SceneExtractor
from scenegraph.render.data import CameraData, DrawItem, Environment, FrameDiff, LightData, MaterialData
from scenegraph.render.data import ResolvedAppearance

N = 64
EYE = 1.0 / math.tan(math.pi / 8)
WIDE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
F32_PI = float(np.float32(math.pi))


# -- the reference equation ---------------------------------------------------------------------------
def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def fixed_function(position, normal, material, lights, ambient=(0.0, 0.0, 0.0)) -> np.ndarray:
    """OpenGL's lighting at one vertex, as Java3D sets it up (world axes = eye axes here).

    ``material`` = (emissive, ambient, diffuse, specular, shininess); each light is
    ("directional", colour, direction) | ("point", colour, position, attenuation) |
    ("spot", colour, position, attenuation, direction, spread, concentration).
    """
    emissive, mat_ambient, diffuse, specular, shininess = (np.asarray(m, float) for m in material)
    eye = np.asarray(position, float) - (0.0, 0.0, EYE)
    n = _unit(normal)
    c = emissive + mat_ambient * np.minimum(np.asarray(ambient, float), 1.0)
    s = np.zeros(3)
    for light in lights:
        kind, colour = light[0], np.asarray(light[1], float)
        att = 1.0
        if kind == "directional":
            l = _unit(-np.asarray(light[2], float))
        else:
            d = np.asarray(light[2], float) - (0.0, 0.0, EYE) - eye
            dist = np.linalg.norm(d)
            l = d / dist
            k = light[3]
            att = 1.0 / (k[0] + k[1] * dist + k[2] * dist * dist)
            if kind == "spot" and light[5] < F32_PI:
                cosine = float(np.dot(-l, _unit(light[4])))
                att = 0.0 if cosine < math.cos(light[5]) else att * cosine ** light[6]
        nl = float(np.dot(n, l))
        if nl > 0.0:
            c = c + att * nl * diffuse * colour
            s = (
                s
                + att
                * max(float(np.dot(n, _unit(l + (0.0, 0.0, 1.0)))), 0.0) ** shininess
                * specular
                * colour
            )
    return np.clip(np.clip(c, 0.0, 1.0) + np.clip(s, 0.0, 1.0), 0.0, 1.0)


def level(colour) -> np.ndarray:
    return np.round(np.asarray(colour) * 255.0).astype(int)


# -- scene helpers ---------------------------------------------------------------------------------------
def material(
    emissive=(0, 0, 0),
    ambient=(0.2, 0.2, 0.2),
    diffuse=(0.6, 0.5, 0.4),
    specular=(0.3, 0.3, 0.3),
    shininess=16.0,
) -> Material:
    return Material(Color3f(*ambient), Color3f(*emissive), Color3f(*diffuse), Color3f(*specular), shininess)


def mat_tuple(m: Material) -> tuple:
    return (m._emissive_color, m._ambient_color, m._diffuse_color, m._specular_color, m._shininess)


def lit_appearance(mat=None, flat=False, **kw) -> Appearance:
    ap = Appearance(material=mat or material(), **kw)
    if flat:
        ap.setColoringAttributes(ColoringAttributes(Color3f(1, 1, 1), ColoringAttributes.SHADE_FLAT))
    return ap


def triangle(coords, normals=None, colors=None) -> TriangleArray:
    fmt = GeometryArray.COORDINATES | (GeometryArray.NORMALS if normals is not None else 0)
    fmt |= GeometryArray.COLOR_3 if colors is not None else 0
    g = TriangleArray(3, fmt)
    g.setCoordinates(0, np.asarray(coords, float))
    if normals is not None:
        g.setNormals(0, np.asarray(normals, np.float32))
    if colors is not None:
        g.setColors(0, np.asarray(colors, np.float32))
    return g


def quad(half=0.9, z=0.0, normal=(0.0, 0.0, 1.0), colors=None, center=(0.0, 0.0)) -> QuadArray:
    cx, cy = center
    fmt = GeometryArray.COORDINATES | (GeometryArray.NORMALS if normal is not None else 0)
    fmt |= GeometryArray.COLOR_3 if colors is not None else 0
    g = QuadArray(4, fmt)
    g.setCoordinates(
        0,
        np.array(
            [
                (cx - half, cy - half, z),
                (cx + half, cy - half, z),
                (cx + half, cy + half, z),
                (cx - half, cy + half, z),
            ]
        ),
    )
    if normal is not None:
        g.setNormals(0, np.array([normal] * 4, np.float32))
    if colors is not None:
        g.setColors(0, np.asarray(colors, np.float32))
    return g


def bounded(light, bounds=WIDE):
    light.setInfluencingBounds(bounds)
    return light


def render(*nodes, size=N) -> np.ndarray:
    """One frame of ``nodes`` under one root, through ``scenegraph.snapshot`` (the reference set-up)."""
    root = BranchGroup()
    for node in nodes:
        root.addChild(node)
    return np.asarray(snapshot(root, size=(size, size))).astype(int)


def at(frame, x, y) -> np.ndarray:
    """The pixel showing world point (x, y, 0)."""
    n = frame.shape[0]
    col = min(n - 1, int((x + 1.0) / 2.0 * n))
    row = min(n - 1, int((1.0 - y) / 2.0 * n))
    return frame[row, col]


def close(actual, expected, tol=1) -> bool:
    return bool(np.all(np.abs(np.asarray(actual) - np.asarray(expected)) <= tol))


# -- the equation ------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_directional_light_matches_the_fixed_function_equation():
    m = material()
    light = bounded(DirectionalLight(Color3f(1.0, 0.9, 0.8), Vector3f(-1.0, -1.0, -1.0)))
    ambient = bounded(AmbientLight(Color3f(0.3, 0.3, 0.3)))
    frame = render(Shape3D(quad(), lit_appearance(m)), light, ambient)
    expected = fixed_function(
        (0, 0, 0), (0, 0, 1), mat_tuple(m), [("directional", light._color, light._direction)], ambient._color
    )
    assert close(at(frame, 0.0, 0.0), level(expected))
    assert close(at(frame, 0.7, -0.6), level(expected))  # non-local viewer: constant on a flat face


@pytest.mark.gl
def test_point_light_attenuates_per_vertex():
    m = material(diffuse=(0.9, 0.9, 0.9), specular=(0.5, 0.5, 0.5))
    position, atten = (0.2, 0.3, 0.8), (1.0, 0.5, 0.25)
    light = bounded(PointLight(Color3f(1, 1, 1), Point3f(*position), Point3f(*atten)))
    coords = [(-0.8, -0.8, 0.0), (0.8, -0.8, 0.0), (0.1, 0.8, 0.0)]
    shape = Shape3D(triangle(coords, [(0, 0, 1)] * 3), lit_appearance(m, flat=True))
    frame = render(shape, light)
    expected = fixed_function(coords[2], (0, 0, 1), mat_tuple(m), [("point", (1, 1, 1), position, atten)])
    assert close(at(frame, 0.0, -0.2), level(expected))


@pytest.mark.gl
def test_point_light_attenuation_is_in_the_lights_local_units():
    """Java3D divides the linear (quadratic) attenuation by the light's local-to-world scale (squared)."""
    m = material(diffuse=(1, 1, 1), specular=(0, 0, 0))
    t = Transform3D()
    t.setScale(2.0)
    scaled = TransformGroup(t)
    scaled.addChild(
        bounded(
            PointLight(Color3f(1, 1, 1), Point3f(0.0, 0.0, 0.5), Point3f(0.0, 1.0, 0.0)),
            BoundingSphere(Point3d(0, 0, 0), 50),
        )
    )
    coords = [(-0.8, -0.8, 0.0), (0.8, -0.8, 0.0), (0.0, 0.8, 0.0)]
    frame = render(Shape3D(triangle(coords, [(0, 0, 1)] * 3), lit_appearance(m, flat=True)), scaled)
    # world position (0, 0, 1); distances measured in the light's units: d_world / 2
    expected = fixed_function(
        coords[2], (0, 0, 1), mat_tuple(m), [("point", (1, 1, 1), (0, 0, 1), (0, 0.5, 0))]
    )
    assert close(at(frame, 0.0, -0.2), level(expected))


@pytest.mark.gl
def test_spot_light_cut_off_and_concentration():
    m = material(ambient=(0.2, 0.2, 0.2), diffuse=(1, 1, 1), specular=(0, 0, 0))
    spot = bounded(
        SpotLight(Color3f(1, 1, 1), Point3f(0, 0, 1), Point3f(1, 0, 0), Vector3f(0, 0, -1), 0.5, 8.0)
    )
    ambient = bounded(AmbientLight(Color3f(0.5, 0.5, 0.5)))
    inside = [(-0.9, -0.9, 0.0), (-0.1, -0.9, 0.0), (-0.2, -0.2, 0.0)]  # last vertex inside the cone
    outside = [(0.1, 0.1, 0.0), (0.9, 0.1, 0.0), (0.9, 0.9, 0.0)]  # last vertex 0.9√2 off axis: outside
    ap = lit_appearance(m, flat=True)
    frame = render(
        Shape3D(triangle(inside, [(0, 0, 1)] * 3), ap),
        Shape3D(triangle(outside, [(0, 0, 1)] * 3), ap),
        spot,
        ambient,
    )
    lights = [("spot", (1, 1, 1), (0, 0, 1), (1, 0, 0), (0, 0, -1), spot._spread_angle, 8.0)]
    lit = fixed_function(inside[2], (0, 0, 1), mat_tuple(m), lights, (0.5, 0.5, 0.5))
    dark = fixed_function(outside[2], (0, 0, 1), mat_tuple(m), lights, (0.5, 0.5, 0.5))
    assert close(at(frame, -0.6, -0.75), level(lit)) and level(lit)[0] > level(dark)[0] + 50
    assert close(at(frame, 0.75, 0.3), level(dark)) and close(level(dark), [26, 26, 26])  # ambient only


def test_spot_spread_angle_is_clamped_like_java3d():
    light = SpotLight()
    assert light.getSpreadAngle() == F32_PI and light.getConcentration() == 0.0
    light.setSpreadAngle(-1.0)
    assert light.getSpreadAngle() == 0.0
    light.setSpreadAngle(2.0)
    assert light.getSpreadAngle() == F32_PI  # above π/2: a full sphere
    light.setSpreadAngle(1.0)
    assert light.getSpreadAngle() == pytest.approx(1.0)


@pytest.mark.gl
def test_eight_lights_of_each_kind_act_together():
    m = material(
        emissive=(0.02, 0.02, 0.02),
        ambient=(0.5, 0.5, 0.5),
        diffuse=(0.5, 0.5, 0.5),
        specular=(0.2, 0.2, 0.2),
        shininess=4.0,
    )
    nodes, lights = [], []
    for i in range(8):
        c = (0.02 + 0.002 * i, 0.015, 0.01 + 0.003 * i)
        nodes.append(bounded(AmbientLight(Color3f(0.05, 0.04, 0.03))))
        d = (math.sin(i), math.cos(i), -1.5)
        nodes.append(bounded(DirectionalLight(Color3f(*c), Vector3f(*d))))
        p = (0.3 * math.cos(i), 0.3 * math.sin(i), 0.6 + 0.05 * i)
        nodes.append(bounded(PointLight(Color3f(*c), Point3f(*p), Point3f(1.0, 0.2, 0.1))))
        nodes.append(
            bounded(SpotLight(Color3f(*c), Point3f(*p), Point3f(1.0, 0.1, 0.0), Vector3f(0, 0, -1), 1.2, 2.0))
        )
        lights += [
            ("directional", nodes[-3]._color, nodes[-3]._direction),
            ("point", nodes[-2]._color, nodes[-2]._position, nodes[-2]._attenuation),
            (
                "spot",
                nodes[-1]._color,
                nodes[-1]._position,
                nodes[-1]._attenuation,
                (0, 0, -1),
                nodes[-1]._spread_angle,
                2.0,
            ),
        ]
    coords = [(-0.8, -0.8, 0.0), (0.8, -0.8, 0.0), (0.1, 0.7, 0.0)]
    frame = render(Shape3D(triangle(coords, [(0, 0, 1)] * 3), lit_appearance(m, flat=True)), *nodes)
    ambient = np.sum([n._color for n in nodes if isinstance(n, AmbientLight)], axis=0)
    expected = fixed_function(coords[2], (0, 0, 1), mat_tuple(m), lights, ambient)
    assert len(lights) == 24 and close(at(frame, 0.0, -0.3), level(expected))


@pytest.mark.gl
def test_ambient_lights_are_summed_and_clamped():
    m = material(ambient=(0.5, 0.5, 0.5), diffuse=(0, 0, 0), specular=(0, 0, 0))
    frame = render(
        Shape3D(quad(), lit_appearance(m)),
        bounded(AmbientLight(Color3f(0.7, 0.7, 0.7))),
        bounded(AmbientLight(Color3f(0.7, 0.1, 0.0))),
    )
    assert close(at(frame, 0, 0), level([0.5, 0.4, 0.35]))  # min(1.4, 1) * 0.5, 0.8 * 0.5, 0.7 * 0.5


@pytest.mark.gl
def test_a_light_moves_with_its_transform_group():
    m = material()
    t = Transform3D()
    t.rotY(math.pi / 3)
    turned = TransformGroup(t)
    turned.addChild(bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0.0, 0.0, -1.0))))
    frame = render(Shape3D(quad(), lit_appearance(m)), turned)
    direction = t._m[:3, :3] @ (0.0, 0.0, -1.0)
    expected = fixed_function((0, 0, 0), (0, 0, 1), mat_tuple(m), [("directional", (1, 1, 1), direction)])
    assert close(at(frame, 0.2, 0.1), level(expected))


@pytest.mark.gl
def test_vertex_colours_replace_the_material_colour_target():
    m = material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0))
    colours = [(0.2, 0.6, 0.4)] * 4
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    frame = render(Shape3D(quad(colors=colours), lit_appearance(m)), light)
    assert close(at(frame, 0, 0), level([0.2, 0.6, 0.4]))  # diffuse = the vertex colour, N·L = 1
    m2 = material(ambient=(0, 0, 0), diffuse=(0, 0, 0), specular=(0, 0, 0))
    m2.setColorTarget(Material.AMBIENT)
    frame = render(
        Shape3D(quad(colors=colours), lit_appearance(m2)),
        light,
        bounded(AmbientLight(Color3f(0.5, 0.5, 0.5))),
    )
    assert close(at(frame, 0, 0), level([0.1, 0.3, 0.2]))  # the ambient term takes the vertex colour


@pytest.mark.gl
def test_gouraud_interpolates_and_flat_takes_the_last_vertex():
    m = material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0))
    coords = [(-0.9, -0.9, 0.0), (0.9, -0.9, 0.0), (0.0, 0.9, 0.0)]
    normals = [(-0.8, 0.0, 0.6), (0.8, 0.0, 0.6), (0.0, 0.0, 1.0)]
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    smooth = render(Shape3D(triangle(coords, normals), lit_appearance(m)), light)
    flat = render(Shape3D(triangle(coords, normals), lit_appearance(m, flat=True)), light)
    inside = flat[flat.sum(axis=2) > 0]
    assert (inside == inside[0]).all() and close(inside[0], [255, 255, 255])  # the apex: N·L = 1
    values = smooth[smooth.sum(axis=2) > 0][:, 0]
    assert values.min() < 180 and values.max() > 240  # interpolated from 0.6 (corners) to 1 (apex)


@pytest.mark.gl
def test_back_face_normal_flip_gives_two_sided_lighting():
    m = material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0))
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    # clockwise as seen from the eye (a back face), normals pointing away from the light
    coords = [(-0.8, -0.8, 0.0), (0.0, 0.8, 0.0), (0.8, -0.8, 0.0)]
    normals = [(0, 0, -1)] * 3
    one_sided = lit_appearance(
        m,
        polygon_attributes=PolygonAttributes(
            PolygonAttributes.POLYGON_FILL, PolygonAttributes.CULL_NONE, 0.0
        ),
    )
    two_sided = lit_appearance(
        m,
        polygon_attributes=PolygonAttributes(
            PolygonAttributes.POLYGON_FILL, PolygonAttributes.CULL_NONE, 0.0, True
        ),
    )
    assert close(at(render(Shape3D(triangle(coords, normals), one_sided), light), 0, -0.3), [0, 0, 0])
    assert close(at(render(Shape3D(triangle(coords, normals), two_sided), light), 0, -0.3), [255, 255, 255])


# -- what is lit ---------------------------------------------------------------------------------------------
@pytest.mark.gl
def test_a_missing_material_gives_the_unlit_colour():
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    red = Appearance(
        coloring_attributes=ColoringAttributes(Color3f(1, 0, 0), ColoringAttributes.SHADE_GOURAUD)
    )
    assert at(render(Shape3D(quad(), red), light), 0, 0).tolist() == [255, 0, 0]
    assert at(render(Shape3D(quad(), None), light), 0, 0).tolist() == [255, 255, 255]


@pytest.mark.gl
def test_lighting_disabled_or_no_normals_gives_the_unlit_colour():
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    coloring = ColoringAttributes(Color3f(0, 1, 0), ColoringAttributes.SHADE_GOURAUD)
    off = material()
    off.setLightingEnable(False)
    disabled = Appearance(material=off, coloring_attributes=coloring)
    assert at(render(Shape3D(quad(), disabled), light), 0, 0).tolist() == [0, 255, 0]
    enabled = Appearance(material=material(), coloring_attributes=coloring)
    assert at(render(Shape3D(quad(normal=None), enabled), light), 0, 0).tolist() == [0, 255, 0]
    assert at(render(Shape3D(quad(), enabled), light), 0, 0).tolist() != [0, 255, 0]  # lit, with normals


@pytest.mark.gl
def test_a_lit_shape_without_lights_shows_only_its_emissive_colour():
    m = material(emissive=(0.2, 0.1, 0.0))
    assert close(at(render(Shape3D(quad(), lit_appearance(m))), 0, 0), level([0.2, 0.1, 0.0]))


@pytest.mark.gl
def test_a_light_outside_a_shapes_bounds_does_not_light_it():
    m = material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0))
    ap = lit_appearance(m)
    far = bounded(
        DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)), BoundingSphere(Point3d(5, 5, 5), 1.0)
    )
    assert at(render(Shape3D(quad(), ap), far), 0, 0).tolist() == [0, 0, 0]
    # bounds reaching only the right-hand square
    left, right = Shape3D(quad(0.3, center=(-0.5, 0)), ap), Shape3D(quad(0.3, center=(0.5, 0)), ap)
    near = bounded(
        DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)), BoundingSphere(Point3d(0.6, 0, 0), 0.3)
    )
    frame = render(left, right, near)
    assert at(frame, -0.5, 0).tolist() == [0, 0, 0] and at(frame, 0.5, 0).tolist() == [255, 255, 255]


@pytest.mark.gl
def test_a_light_with_no_bounds_lights_nothing():
    ap = lit_appearance(material(ambient=(1, 1, 1), diffuse=(1, 1, 1)))
    frame = render(
        Shape3D(quad(), ap),
        DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)),
        AmbientLight(Color3f(1, 1, 1)),
    )
    assert at(frame, 0, 0).tolist() == [0, 0, 0]


@pytest.mark.gl
def test_disabled_and_switched_off_lights_do_not_light():
    ap = lit_appearance(material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0)))
    off = bounded(DirectionalLight(False, Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    assert at(render(Shape3D(quad(), ap), off), 0, 0).tolist() == [0, 0, 0]
    switch = Switch(Switch.CHILD_NONE)
    switch.addChild(bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1))))
    assert at(render(Shape3D(quad(), ap), switch), 0, 0).tolist() == [0, 0, 0]
    switch.setWhichChild(Switch.CHILD_ALL)
    assert at(render(Shape3D(quad(), ap), switch), 0, 0).tolist() == [255, 255, 255]


@pytest.mark.gl
def test_scoped_lights_act_only_on_their_scope():
    ap = lit_appearance(material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0)))
    group_a, group_b = Group(), Group()
    group_a.addChild(Shape3D(quad(0.3, center=(-0.5, 0)), ap))
    group_b.addChild(Shape3D(quad(0.3, center=(0.5, 0)), ap))
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    light.addScope(group_a)
    frame = render(group_a, group_b, light)
    assert at(frame, -0.5, 0).tolist() == [255, 255, 255] and at(frame, 0.5, 0).tolist() == [0, 0, 0]
    assert light.numScopes() == 1 and light.indexOfScope(group_a) == 0 and light.indexOfScope(group_b) == -1


@pytest.mark.gl
def test_a_bounding_leaf_overrides_the_bounds_and_follows_its_transform():
    ap = lit_appearance(material(ambient=(0, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0)))
    leaf = BoundingLeaf(BoundingSphere(Point3d(0, 0, 0), 0.5))
    t = Transform3D()
    t.setTranslation(Vector3d(10, 0, 0))
    moved = TransformGroup(t)
    moved.addChild(leaf)
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))  # its own bounds would light
    light.setInfluencingBoundingLeaf(leaf)
    assert at(render(Shape3D(quad(), ap), light, moved), 0, 0).tolist() == [0, 0, 0]
    here = BoundingLeaf(BoundingSphere(Point3d(0, 0, 0), 0.5))
    light2 = DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1))  # no bounds of its own
    light2.setInfluencingBoundingLeaf(here)
    assert at(render(Shape3D(quad(), ap), light2, here), 0, 0).tolist() == [255, 255, 255]


@pytest.mark.gl
def test_a_light_under_a_shared_group_is_one_light_per_link():
    shared = SharedGroup()
    shared.addChild(bounded(AmbientLight(Color3f(0.25, 0.25, 0.25))))
    ap = lit_appearance(material(ambient=(1, 1, 1), diffuse=(0, 0, 0), specular=(0, 0, 0)))
    frame = render(Shape3D(quad(), ap), Link(shared), Link(shared))
    assert close(at(frame, 0, 0), level([0.5, 0.5, 0.5]))


# -- the compile seam (no GL) -----------------------------------------------------------------------------
@pytest.fixture
def live():
    universe = VirtualUniverse()
    locale = Locale(universe)
    root = BranchGroup()
    return universe, locale, root


def test_compiler_collects_lights_in_world_coordinates(live):
    universe, locale, root = live
    t = Transform3D()
    t.setScale(2.0)
    t.setTranslation(Vector3d(1.0, 0.0, 0.0))
    tg = TransformGroup(t)
    point = bounded(PointLight(Color3f(1, 0, 0), Point3f(0, 1, 0), Point3f(1.0, 0.5, 0.25)))
    tg.addChild(point)
    root.addChild(tg)
    root.addChild(Shape3D(quad(), lit_appearance()))
    locale.addBranchGraph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    (light,) = compiler.environment.lights.values()
    assert light.kind == "point" and light.position == pytest.approx((1.0, 2.0, 0.0))
    assert light.attenuation == pytest.approx((1.0, 0.25, 0.0625))
    (item,) = compiler.items.values()
    assert item.lights == (light.key,) and item.fog is None
    m = item.appearance.material
    assert (
        m.diffuse == pytest.approx((0.6, 0.5, 0.4))
        and m.shininess == 16.0
        and m.color_target == Material.DIFFUSE
    )
    compiler.close()


def test_light_changes_reach_the_backend_as_environment_and_relit(live):
    universe, locale, root = live
    light = bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)))
    light.setCapability(DirectionalLight.ALLOW_INFLUENCING_BOUNDS_WRITE)
    light.setCapability(DirectionalLight.ALLOW_COLOR_WRITE)
    tgs = []
    for i in range(4):
        tg = TransformGroup()
        tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        tg.addChild(Shape3D(quad(0.1, center=(0.5 * i - 0.75, 0)), lit_appearance()))
        root.addChild(tg)
        tgs.append(tg)
    root.addChild(light)
    locale.addBranchGraph(root)
    compiler = SceneExtractor(universe)
    first = compiler.sync()
    assert first.environment and len(first.added) == 4 and all(len(i.lights) == 1 for i in first.added)
    assert compiler.sync().is_empty()
    light.setColor(Color3f(0.5, 0.5, 0.5))  # data only: environment changes, light sets do not
    diff = compiler.sync()
    assert diff.environment and not diff.relit and not diff.moved and not diff.restyled
    light.setInfluencingBounds(BoundingSphere(Point3d(-0.75, 0, 0), 0.2))  # now reaches the first square only
    diff = compiler.sync()
    assert diff.environment and len(diff.relit) == 3 and all(i.lights == () for i in diff.relit)
    t = Transform3D()
    t.setTranslation(Vector3d(0.0, 0.0, 0.1))
    tgs[3].setTransform(t)  # moving one shape re-checks only that shape
    diff = compiler.sync()
    assert [i.shape for i in diff.moved] == [tgs[3].getChild(0)] and not diff.environment and not diff.relit
    compiler.close()


def test_moving_a_light_re_lights_and_does_not_move_shapes(live):
    universe, locale, root = live
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.addChild(
        bounded(DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1)), BoundingSphere(Point3d(), 0.5))
    )
    root.addChild(tg)
    root.addChild(Shape3D(quad(0.2), lit_appearance()))
    locale.addBranchGraph(root)
    compiler = SceneExtractor(universe)
    compiler.sync()
    t = Transform3D()
    t.setTranslation(Vector3d(5.0, 0.0, 0.0))
    tg.setTransform(t)
    diff = compiler.sync()
    assert diff.environment and not diff.moved and [i.lights for i in diff.relit] == [()]
    compiler.close()


# -- pyrender's PBR stays available ------------------------------------------------------------------------
class _FakeCompiler:
    def __init__(self, items, environment):
        self.items = {i.key: i for i in items}
        self.environment = environment
        self._first = True

    def sync(self):
        diff = FrameDiff(added=list(self.items.values()) if self._first else [])
        self._first = False
        return diff


def _sphere_geometry():
    from scenegraph.utils.geometry import Primitive, Sphere

    return Sphere(0.8, Primitive.GENERATE_NORMALS, 32, None).getShape(0).getGeometry(0)


def _ortho():
    pose = np.eye(4)
    pose[2, 3] = 5.0
    return CameraData("parallel", 0.0, 1.0, 1.0, 1.0, 0.1, 10.0, pose, N, N)


@pytest.mark.gl
def test_a_pbr_material_is_drawn_by_pyrenders_pbr_shader(monkeypatch, gl_renderer):
    pytest.importorskip("scenegraph.backend")
    from scenegraph import Appearance, PBRMaterial
    from scenegraph.backend import _forward
    from scenegraph.render.data import PBRMaterialData
    from scenegraph.render.extract import resolve_appearance

    calls = []
    original = _forward._draw_pbr
    monkeypatch.setattr(_forward, "_draw_pbr", lambda *a: (calls.append(a[3]), original(*a)))
    light = LightData(("sun",), "directional", (1.0, 1.0, 1.0), direction=(0.0, 0.0, -1.0))
    env = Environment(lights={light.key: light})
    geometry = _sphere_geometry()
    pbr_appearance = resolve_appearance(
        Appearance(pbr_material=PBRMaterial(base_color=(0.5, 0.5, 0.5, 1.0), metallic=0.0, roughness=0.8))
    )
    assert isinstance(pbr_appearance.pbr_material, PBRMaterialData)
    ours = DrawItem(
        ("a",),
        None,
        np.eye(4),
        True,
        [geometry],
        ResolvedAppearance(
            material=MaterialData(ambient=(0, 0, 0), diffuse=(0.5, 0.5, 0.5), specular=(0, 0, 0))
        ),
        lights=(light.key,),
    )
    theirs = DrawItem(
        ("a",), None, np.eye(4), True, [geometry], pbr_appearance, lights=(light.key,)
    )
    renderer = gl_renderer
    fixed, _ = renderer.render(_FakeCompiler([ours], env), _ortho())
    assert not calls and close(fixed[N // 2, N // 2], [128, 128, 128])  # 0.5 · N·L, linear, no gamma
    shaded, _ = renderer.render(_FakeCompiler([theirs], env), _ortho())
    assert len(calls) == 1 and calls[0].pbr
    centre = shaded[N // 2, N // 2]
    assert centre.min() > 0 and not close(centre, [128, 128, 128], 4)  # lit, the PBR way (sRGB gamma)


# -- the example ------------------------------------------------------------------------------------------
def _example():
    path = Path(__file__).resolve().parents[2] / "examples" / "appearance_lit.py"
    name = "example_appearance_lit"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


@pytest.mark.gl
def test_the_appearance_example_renders_a_lit_sphere_and_a_red_cone(tmp_path, capsys):
    example = _example()
    scene = example.build_scene()
    assert scene.isCompiled() and not scene.isLive()
    frame = np.asarray(example.render()).astype(int)
    assert frame.shape == (256, 256, 3)
    left, right = frame[:, :128], frame[:, 128:]
    red = (right[..., 0] > 60) & (right[..., 1] < 10) & (right[..., 2] < 10)
    assert red.sum() > 1500  # the red cone
    sphere = left[left.sum(axis=2) > 0]
    assert len(sphere) > 4000 and sphere.max() >= 250 and sphere.min() < 60  # Gouraud, with highlights
    assert (np.abs(sphere[:, 0] - sphere[:, 2]) < 40).all()  # white-ish, not red
    turned = np.asarray(example.render(cone_angle=-math.pi / 3)).astype(int)
    assert np.abs(turned[:, :128] - left).sum() > 10000  # the cone's light turned: the sphere's shading moved
    assert (turned[:, :128].sum(axis=2) > 0).sum() == (left.sum(axis=2) > 0).sum()  # the sphere did not
    path = example.main(out_dir=tmp_path)
    assert path.exists() and capsys.readouterr().out.strip() == str(path)


# -- the program made for each light set (j3d.vert's J3D_LIGHTS) -----------------------------------------
def test_packed_lights_name_their_kinds_in_order():
    view = np.eye(4)
    lights = [
        LightData(("a",), "ambient", (0.1, 0.1, 0.1)),
        LightData(("s",), "spot", (1.0, 1.0, 1.0), position=(0.0, 0.0, 1.0), spread=0.5, concentration=2.0),
        LightData(("d",), "directional", (1.0, 1.0, 1.0)),
        LightData(("p",), "point", (1.0, 1.0, 1.0), position=(0.0, 1.0, 0.0)),
        LightData(("wide",), "spot", (1.0, 1.0, 1.0), position=(1.0, 0.0, 0.0)),  # spread pi: no cone
    ]
    packed = pack_lights(lights, view)
    assert packed.kinds == "SDPP" and packed.count == 4
    assert packed.spot[0, 3] == np.float32(math.cos(0.5)) and packed.spot[3, 3] == -2.0


@pytest.mark.gl
def test_each_light_set_is_drawn_by_a_program_made_for_it():
    """Two shapes in one frame under different light sets (a point light reaching one only) and a third
    lit by a spot light: each gets the colour of the fixed-function equation for its own lights, and the
    renderer made a program per light set (the kinds in scene order)."""
    m = material(ambient=(0.2, 0.2, 0.2), diffuse=(0.8, 0.6, 0.4), specular=(0.3, 0.3, 0.3), shininess=8.0)

    def flat_triangle(cx):  # flat shaded: the colour of its last vertex, (cx, 0.2, 0)
        coords = [(cx - 0.2, -0.2, 0.0), (cx + 0.2, -0.2, 0.0), (cx, 0.2, 0.0)]
        return Shape3D(triangle(coords, [(0, 0, 1)] * 3), lit_appearance(m, flat=True))

    sun = bounded(DirectionalLight(Color3f(0.5, 0.5, 0.5), Vector3f(0, 0, -1)))
    lamp = bounded(PointLight(Color3f(0.4, 0.3, 0.2), Point3f(-0.6, 0.0, 0.5), Point3f(1.0, 0.5, 0.0)),
                   BoundingSphere(Point3d(-0.6, 0, 0), 0.3))
    spot = bounded(SpotLight(Color3f(0.3, 0.3, 0.3), Point3f(0.6, 0.0, 0.8), Point3f(1.0, 0.0, 0.0),
                             Vector3f(0, 0, -1), 0.6, 1.0), BoundingSphere(Point3d(0.6, 0, 0), 0.3))
    ambient = bounded(AmbientLight(Color3f(0.25, 0.25, 0.25)))
    frame = render(flat_triangle(-0.6), flat_triangle(0.0), flat_triangle(0.6), sun, lamp, spot, ambient)
    mt = mat_tuple(m)
    directional = ("directional", sun._color, sun._direction)
    point = ("point", lamp._color, lamp._position, lamp._attenuation)
    cone = ("spot", spot._color, spot._position, spot._attenuation, (0, 0, -1), spot._spread_angle, 1.0)
    a = (0.25, 0.25, 0.25)
    for cx, lights in ((-0.6, [directional, point]), (0.0, [directional]), (0.6, [directional, cone])):
        expected = level(fixed_function((cx, 0.2, 0.0), (0, 0, 1), mt, lights, a))
        assert close(at(frame, cx, -0.1), expected), (cx, at(frame, cx, -0.1), expected)
    from scenegraph.backend.offscreen import _pyrender_offscreen

    programs = _pyrender_offscreen(N, N)._renderer.sg_programs._programs
    made = {key[5] for key in programs if key[1]}
    assert {"DP", "D", "DS"} <= made
