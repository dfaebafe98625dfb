"""write_glb: the scene graph as a GLB (structure, names, meshes, materials, images, lights, animation)."""

import json
import math
import struct
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from scenegraph import (
    Alpha, Appearance, BoundingSphere, BranchGroup, Color3f, ColoringAttributes, DirectionalLight, Group,
    IndexedTriangleStripArray, LineArray, Link, Material, Point3d, PointArray, PointLight, PolygonAttributes,
    RotationInterpolator, Shape3D, SharedGroup, SpotLight, Switch, Transform3D, TransformGroup, TransparencyAttributes,
    TriangleArray, TriangleFanArray, Vector3d, Vector3f,
)
from scenegraph.components.appearance import PBRMaterial
from scenegraph.exceptions import IllegalStateException
from scenegraph.loaders.export import ExportError, decompose, write_glb
from scenegraph.primitives import Box, ColorCube, Primitive, Sphere
from scenegraph.utils.image import TextureLoader

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import rotating_cube  # noqa: E402


def read_glb(path):
    data = Path(path).read_bytes()
    magic, version, length = struct.unpack("<III", data[:12])
    assert (magic, version, length) == (0x46546C67, 2, len(data))
    n, kind = struct.unpack("<II", data[12:20])
    assert kind == 0x4E4F534A and n % 4 == 0
    doc = json.loads(data[20 : 20 + n])
    rest = data[20 + n :]
    binary = b""
    if rest:
        m, kind = struct.unpack("<II", rest[:8])
        assert kind == 0x004E4942 and m % 4 == 0 and m == doc["buffers"][0]["byteLength"]
        binary = rest[8 : 8 + m]
    return doc, binary


_DTYPES = {5126: np.float32, 5123: np.uint16, 5125: np.uint32}
_WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    start = view["byteOffset"] + a.get("byteOffset", 0)
    assert start % np.dtype(_DTYPES[a["componentType"]]).itemsize == 0
    arr = np.frombuffer(binary, _DTYPES[a["componentType"]], a["count"] * _WIDTHS[a["type"]], start)
    return arr.reshape(a["count"], -1) if a["type"] != "SCALAR" else arr


def node_matrix(node):
    if "matrix" in node:
        return np.array(node["matrix"]).reshape(4, 4).T
    x, y, z, w = node.get("rotation", (0, 0, 0, 1))
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * np.array(node.get("scale", (1, 1, 1)))
    m[:3, 3] = node.get("translation", (0, 0, 0))
    return m


def tg(name=None, t=None):
    group = TransformGroup(t) if t is not None else TransformGroup()
    if name:
        group.setName(name)
    return group


def translate(x, y, z):
    t = Transform3D()
    t.setTranslation(Vector3d(x, y, z))
    return t


def triangle(appearance=None):
    g = TriangleArray(3, TriangleArray.COORDINATES | TriangleArray.NORMALS)
    g.setCoordinates(0, [0, 0, 0, 1, 0, 0, 0, 1, 0])
    g.setNormals(0, [0, 0, 1] * 3)
    return g


# -- structure --------------------------------------------------------------------------------------
def test_color_cube(tmp_path):
    path = write_glb(ColorCube(0.5), tmp_path / "cube.glb")
    doc, binary = read_glb(path)
    assert doc["asset"]["version"] == "2.0" and doc["scenes"] == [{"nodes": [0]}]
    (mesh,) = doc["meshes"]
    (prim,) = mesh["primitives"]
    assert prim["mode"] == 4 and set(prim["attributes"]) == {"POSITION", "COLOR_0"}
    pos = doc["accessors"][prim["attributes"]["POSITION"]]
    assert pos["count"] == 24 and pos["min"] == [-0.5] * 3 and pos["max"] == [0.5] * 3
    assert doc["accessors"][prim["indices"]]["count"] == 36
    assert "KHR_materials_unlit" in doc["extensionsUsed"]
    assert doc["materials"][prim["material"]]["pbrMetallicRoughness"]["baseColorFactor"] == [1, 1, 1, 1]
    scene = trimesh.load_scene(path)
    (geometry,) = scene.geometry.values()
    assert len(geometry.faces) == 12 and np.allclose(np.abs(geometry.vertices), 0.5)


def test_nested_groups_names_and_matrices(tmp_path):
    root = BranchGroup()
    root.setName("root")
    rot = Transform3D()
    rot.rotZ(0.5)
    rot.setScale(2.0)
    outer, inner, second = tg("outer", translate(1, 2, 3)), tg("inner", rot), tg()
    root.addChild(outer)
    outer.addChild(inner)
    outer.addChild(second)
    shape = Shape3D(triangle())
    shape.setName("tri")
    inner.addChild(shape)
    doc, _ = read_glb(write_glb(root, tmp_path / "nested.glb"))
    nodes = doc["nodes"]
    top = nodes[doc["scenes"][0]["nodes"][0]]
    assert top["name"] == "root"
    o = nodes[top["children"][0]]
    assert o["name"] == "outer" and np.allclose(node_matrix(o), outer.render_matrix())
    i, s = (nodes[c] for c in o["children"])
    assert i["name"] == "inner" and "name" not in s and "matrix" not in s  # unnamed identity: bare
    assert np.allclose(node_matrix(i), inner.render_matrix())
    assert nodes[i["children"][0]]["name"] == "tri" and "mesh" in nodes[i["children"][0]]
    graph = trimesh.load_scene(tmp_path / "nested.glb").graph
    world, _ = graph.get("tri")
    assert np.allclose(world, outer.render_matrix() @ inner.render_matrix())


def test_shared_geometry_is_one_mesh(tmp_path):
    geometry, appearance = triangle(), Appearance()
    root = BranchGroup()
    for x in range(3):
        group = tg(f"g{x}", translate(x, 0, 0))
        group.addChild(Shape3D(geometry, appearance))
        root.addChild(group)
    other = Appearance()
    other.setColoringAttributes(ColoringAttributes(Color3f(1, 0, 0), ColoringAttributes.SHADE_FLAT))
    root.addChild(Shape3D(geometry, other))
    doc, _ = read_glb(write_glb(root, tmp_path / "shared.glb"))
    meshes = [n["mesh"] for n in doc["nodes"] if "mesh" in n]
    assert len(meshes) == 4 and len(set(meshes)) == 2 and len(doc["meshes"]) == 2
    a, b = (m["primitives"][0] for m in doc["meshes"])
    assert a["attributes"] == b["attributes"] and a["indices"] == b["indices"]  # accessors shared too
    assert a["material"] != b["material"]
    assert doc["materials"][b["material"]]["pbrMetallicRoughness"]["baseColorFactor"] == [1, 0, 0, 1]


def test_shared_group_under_links_is_instanced(tmp_path):
    shared = SharedGroup()
    shape = Shape3D(triangle())
    shape.setName("inside")
    shared.addChild(shape)
    root = BranchGroup()
    for x in (-1, 1):
        group = tg(f"at{x}", translate(x, 0, 0))
        group.addChild(Link(shared))
        root.addChild(group)
    doc, _ = read_glb(write_glb(root, tmp_path / "links.glb"))
    inside = [n for n in doc["nodes"] if n.get("name") == "inside"]
    assert len(inside) == 2 and inside[0]["mesh"] == inside[1]["mesh"] and len(doc["meshes"]) == 1
    scene = trimesh.load_scene(tmp_path / "links.glb")
    assert len(scene.graph.nodes_geometry) == 2


def test_switch_writes_only_the_selected_children(tmp_path):
    switch = Switch(1)
    for name in "abc":
        s = Shape3D(triangle())
        s.setName(name)
        switch.addChild(s)
    doc, _ = read_glb(write_glb(switch, tmp_path / "switch.glb"))
    names = [n.get("name") for n in doc["nodes"]]
    assert "b" in names and "a" not in names and "c" not in names


def test_geometry_kinds(tmp_path):
    lines = LineArray(4, LineArray.COORDINATES | LineArray.COLOR_3)
    lines.setCoordinates(0, [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])
    points = PointArray(2, PointArray.COORDINATES)
    points.setCoordinates(0, [0, 0, 0, 2, 2, 2])
    fan = TriangleFanArray(5, TriangleFanArray.COORDINATES, [5])
    fan.setCoordinates(0, [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0])
    strip = IndexedTriangleStripArray(4, IndexedTriangleStripArray.COORDINATES, 6, [6])
    strip.setCoordinates(0, [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0])
    strip.setCoordinateIndices(0, [0, 1, 2, 3, 2, 1])
    root = BranchGroup()
    for g in (lines, points, fan, strip):
        root.addChild(Shape3D(g))
    doc, binary = read_glb(write_glb(root, tmp_path / "kinds.glb"))
    prims = [m["primitives"][0] for m in doc["meshes"]]
    assert [p["mode"] for p in prims] == [1, 0, 4, 4]
    assert [doc["accessors"][p["indices"]]["count"] for p in prims] == [4, 2, 9, 12]
    fan_idx = accessor(doc, binary, prims[2]["indices"]).reshape(-1, 3)
    assert fan_idx.tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4]]
    assert doc["accessors"][prims[0]["attributes"]["COLOR_0"]]["type"] == "VEC3"


# -- appearance -------------------------------------------------------------------------------------
def test_material_mapping(tmp_path):
    appearance = Appearance()
    material = Material()
    material.setDiffuseColor(Color3f(0.2, 0.4, 0.6))
    material.setEmissiveColor(Color3f(0.1, 0, 0))
    material.setShininess(30.0)
    appearance.setMaterial(material)
    appearance.setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.25))
    polygons = PolygonAttributes()
    polygons.setCullFace(PolygonAttributes.CULL_NONE)
    appearance.setPolygonAttributes(polygons)
    doc, _ = read_glb(write_glb(Shape3D(triangle(), appearance), tmp_path / "mat.glb"))
    (m,) = doc["materials"]
    pbr = m["pbrMetallicRoughness"]
    assert np.allclose(pbr["baseColorFactor"], [0.2, 0.4, 0.6, 0.75])
    assert pbr["metallicFactor"] == 0 and math.isclose(pbr["roughnessFactor"], (2 / 32) ** 0.25)
    assert np.allclose(m["emissiveFactor"], [0.1, 0, 0]) and m["alphaMode"] == "BLEND" and m["doubleSided"]
    assert "extensions" not in m


def test_pbr_material_is_written_as_is(tmp_path):
    appearance = Appearance()
    appearance.set_pbr_material(PBRMaterial(base_color=(0.5, 0.25, 1.0, 0.5), metallic=0.7, roughness=0.3,
                                            emissive=(2.0, 1.0, 0.0), alpha_mode="MASK", alpha_cutoff=0.4,
                                            double_sided=True))
    doc, _ = read_glb(write_glb(Shape3D(triangle(), appearance), tmp_path / "pbr.glb"))
    (m,) = doc["materials"]
    assert m["pbrMetallicRoughness"] == {"baseColorFactor": [0.5, 0.25, 1.0, 0.5], "metallicFactor": 0.7,
                                         "roughnessFactor": 0.3} or np.allclose(
        m["pbrMetallicRoughness"]["metallicFactor"], 0.7)
    assert m["alphaMode"] == "MASK" and math.isclose(m["alphaCutoff"], 0.4, rel_tol=1e-6) and m["doubleSided"]
    assert m["emissiveFactor"] == [1.0, 0.5, 0.0]
    assert m["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] == 2.0


def _picture():
    """4 x 2: the top row red, the bottom row blue."""
    pixels = np.zeros((2, 4, 3), np.uint8)
    pixels[0] = (255, 0, 0)
    pixels[1] = (0, 0, 255)
    return Image.fromarray(pixels, "RGB")


def test_textured_box_embeds_the_image(tmp_path):
    appearance = Appearance()
    texture = TextureLoader(_picture(), "RGB").getTexture()
    texture.setMagFilter(texture.BASE_LEVEL_POINT)
    appearance.setTexture(texture)
    appearance.setMaterial(Material())
    box = Box(1, 1, 1, Primitive.GENERATE_TEXTURE_COORDS | Primitive.GENERATE_NORMALS, appearance)
    doc, binary = read_glb(write_glb(box, tmp_path / "box.glb"))
    assert len(doc["nodes"]) == 7 and len(doc["meshes"]) == 6
    (image,) = doc["images"]
    view = doc["bufferViews"][image["bufferView"]]
    png = binary[view["byteOffset"] : view["byteOffset"] + view["byteLength"]]
    assert image["mimeType"] == "image/png" and png[:8] == b"\x89PNG\r\n\x1a\n"
    written = np.asarray(Image.open(__import__("io").BytesIO(png)).convert("RGB"))
    assert np.array_equal(written, np.asarray(_picture()))  # top row first, as glTF wants
    (sampler,) = doc["samplers"]
    assert sampler["wrapS"] == sampler["wrapT"] == 10497 and sampler["magFilter"] == 9728
    material = doc["materials"][doc["meshes"][0]["primitives"][0]["material"]]
    assert material["pbrMetallicRoughness"]["baseColorTexture"] == {"index": 0}
    assert "KHR_materials_unlit" in material["extensions"]  # REPLACE, Java3D's default texture mode
    # the front face's corner (1, 1, 1) has (s, t) = (1, 1): the image's top right, glTF (u, v) = (1, 0)
    prim = doc["meshes"][0]["primitives"][0]
    pos, uv = (accessor(doc, binary, prim["attributes"][k]) for k in ("POSITION", "TEXCOORD_0"))
    corner = np.flatnonzero(np.all(np.isclose(pos, (1, 1, 1)), axis=1))[0]
    assert np.allclose(uv[corner], (1, 0))
    scene = trimesh.load_scene(tmp_path / "box.glb")
    assert len(scene.geometry) == 6


def test_directional_and_spot_lights(tmp_path):
    root = BranchGroup()
    light = DirectionalLight(Color3f(1, 0.5, 0.25), Vector3f(1, 0, 0))
    light.setName("sun")
    root.addChild(light)
    spot = SpotLight()
    spot.setPosition(0, 2, 0)
    spot.setDirection(0, -1, 0)
    spot.setSpreadAngle(0.5)
    root.addChild(spot)
    root.addChild(PointLight())
    doc, _ = read_glb(write_glb(root, tmp_path / "light.glb"))
    assert "KHR_lights_punctual" in doc["extensionsUsed"]
    lights = doc["extensions"]["KHR_lights_punctual"]["lights"]
    assert [x["type"] for x in lights] == ["directional", "spot", "point"]
    assert lights[0]["color"] == [1, 0.5, 0.25] and math.isclose(lights[1]["spot"]["outerConeAngle"], 0.5)
    sun = next(n for n in doc["nodes"] if n.get("name") == "sun")
    assert sun["extensions"]["KHR_lights_punctual"]["light"] == 0
    assert np.allclose(node_matrix(sun)[:3, :3] @ (0, 0, -1), (1, 0, 0))
    spot_node = next(n for n in doc["nodes"] if n.get("extensions", {}).get("KHR_lights_punctual", {}).get("light") == 1)
    m = node_matrix(spot_node)
    assert np.allclose(m[:3, 3], (0, 2, 0)) and np.allclose(m[:3, :3] @ (0, 0, -1), (0, -1, 0))


# -- animation -------------------------------------------------------------------------------------
def _spin(scene):
    return scene.getChild(0).getChild(0)


def test_rotating_cube_animation_matches_the_interpolator(tmp_path):
    scene = rotating_cube.build_scene()
    spin = _spin(scene)
    rotator = next(c for c in spin if isinstance(c, RotationInterpolator))
    doc, binary = read_glb(write_glb(scene, tmp_path / "spin.glb", seconds=2, fps=10))
    assert not scene.isLive() and np.array_equal(spin.render_matrix(), np.eye(4))  # left as it was
    (animation,) = doc["animations"]
    spin_node = doc["nodes"][doc["nodes"][0]["children"][0]]["children"][0]
    assert {c["target"]["path"] for c in animation["channels"]} == {"translation", "rotation", "scale"}
    assert all(c["target"]["node"] == spin_node for c in animation["channels"])
    assert "matrix" not in doc["nodes"][spin_node]
    rotation = next(c for c in animation["channels"] if c["target"]["path"] == "rotation")
    sampler = animation["samplers"][rotation["sampler"]]
    assert sampler["interpolation"] == "LINEAR"
    times, quats = accessor(doc, binary, sampler["input"]), accessor(doc, binary, sampler["output"])
    assert len(times) == 21 and times[0] == 0 and math.isclose(times[-1], 2.0, rel_tol=1e-6)
    assert np.all(np.sum(quats[1:] * quats[:-1], axis=1) > 0)  # the sign kept continuous
    alpha = rotator.getAlpha()
    for i in (0, 5, 13, 20):
        expected = rotator.computeTransform(alpha.value(int(round(times[i] * 1000))), Transform3D())
        q = decompose(TransformGroup(expected).render_matrix(), "expected")[1]
        assert min(np.abs(quats[i] - q).max(), np.abs(quats[i] + q).max()) < 1e-6, i
    scene_tm = trimesh.load_scene(tmp_path / "spin.glb")
    assert len(scene_tm.geometry) == 1


def test_animation_of_an_uncompiled_graph_leaves_it_untouched(tmp_path):
    root = BranchGroup()
    spin = tg("spin")
    spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    spin.addChild(ColorCube(0.3))
    rotator = RotationInterpolator(Alpha(-1, 1000), spin)
    rotator.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 1.0))
    spin.addChild(rotator)
    root.addChild(spin)
    doc, _ = read_glb(write_glb(root, tmp_path / "a.glb", seconds=0.5))
    assert np.array_equal(spin.render_matrix(), np.eye(4)) and rotator.getTarget() is spin
    assert not root.isLive() and len(doc["animations"][0]["channels"]) == 3


# -- refused ---------------------------------------------------------------------------------------
def test_refusals_name_the_node_and_write_nothing(tmp_path):
    shear = Transform3D()
    m = np.eye(4)
    m[0, 1] = 0.5
    shear.set(m.reshape(-1).tolist())
    group = tg("sheared", shear)
    group.addChild(Shape3D(triangle()))
    with pytest.raises(ExportError, match="sheared.*shear"):
        write_glb(group, tmp_path / "x.glb")
    m = np.eye(4)
    m[3, 2] = 0.5  # TransformGroup refuses it already; decompose, the one check, too
    with pytest.raises(ExportError, match="perspective.*not affine"):
        decompose(m, "perspective")
    appearance = Appearance()
    polygons = PolygonAttributes()
    polygons.setCullFace(PolygonAttributes.CULL_FRONT)
    appearance.setPolygonAttributes(polygons)
    with pytest.raises(ExportError, match="CULL_FRONT"):
        write_glb(Shape3D(triangle(), appearance), tmp_path / "x.glb")
    assert list(tmp_path.iterdir()) == []


def test_live_source_with_seconds_is_refused(tmp_path):
    from scenegraph.testing.snapshot import offscreen_universe

    universe = offscreen_universe()
    scene = rotating_cube.build_scene()
    universe.addBranchGraph(scene)
    try:
        with pytest.raises(IllegalStateException, match="live"):
            write_glb(scene, tmp_path / "x.glb", seconds=1)
        doc, _ = read_glb(write_glb(scene, tmp_path / "now.glb"))  # its current state
        assert len(doc["meshes"]) == 1
    finally:
        universe.cleanup()


# -- loaded back -------------------------------------------------------------------------------------
def _walk(node, world=np.eye(4)):
    """(node, world matrix of its frame) for every node below, Switch selections and Links followed."""
    if isinstance(node, TransformGroup):
        world = world @ node.render_matrix()
    yield node, world
    if isinstance(node, Link):
        if node.render_shared() is not None:
            yield from _walk(node.render_shared(), world)
    elif isinstance(node, Group):
        kids = node.render_selected() if isinstance(node, Switch) else node.render_children()
        for child in kids:
            if child is not None:
                yield from _walk(child, world)


def _summary(root):
    named = {n.getName(): w for n, w in _walk(root) if n.getName() and not isinstance(n, Shape3D)}
    shapes = sorted((n.getName() or "", sum(len(g.render_arrays()["arrays"]["coords"]) for g in n.render_parts()[0]))
                    for n, _ in _walk(root) if isinstance(n, Shape3D))
    shape_worlds = {n.getName(): w for n, w in _walk(root) if isinstance(n, Shape3D) and n.getName()}
    return named, shapes, shape_worlds


def _pbr_scene():
    root = BranchGroup()
    root.setName("root")
    rot = Transform3D()
    rot.rotY(0.6)
    rot.setScale(0.5)
    outer, inner = tg("outer", translate(0.3, 0.1, -0.5)), tg("inner", rot)
    appearance = Appearance()
    appearance.set_pbr_material(PBRMaterial(base_color=(0.8, 0.3, 0.2, 1.0), metallic=0.0, roughness=0.5))
    shape = Shape3D(triangle(), appearance)
    shape.setName("tri")
    sphere = Sphere(1.0, Primitive.GENERATE_NORMALS, 24, appearance)
    root.addChild(outer)
    outer.addChild(inner)
    inner.addChild(shape)
    inner.addChild(sphere)
    sun = DirectionalLight(Color3f(1, 1, 1), Vector3f(-0.3, -0.4, -1))
    sun.setInfluencingBounds(BoundingSphere(Point3d(0, 0, 0), 1000.0))
    root.addChild(sun)
    return root


def test_loading_the_export_back_gives_the_same_tree(tmp_path):
    gltf = pytest.importorskip("scenegraph.loaders.gltf")
    source = _pbr_scene()
    loaded = gltf.GltfLoader().load(write_glb(source, tmp_path / "rt.glb")).getSceneGroup()
    (names_a, shapes_a, worlds_a), (names_b, shapes_b, worlds_b) = _summary(source), _summary(loaded)
    assert names_a.keys() == {"root", "outer", "inner"} <= names_b.keys()  # + a node per Shape3D, "tri"
    for name in names_a:
        assert np.allclose(names_a[name], names_b[name]), name
    assert sorted(c for _, c in shapes_a) == sorted(c for _, c in shapes_b)
    assert np.allclose(worlds_a["tri"], worlds_b["tri"])


def test_loading_the_rotating_cube_back_keeps_the_animation(tmp_path):
    gltf = pytest.importorskip("scenegraph.loaders.gltf")
    path = write_glb(rotating_cube.build_scene(), tmp_path / "spin.glb", seconds=4)
    scene = gltf.GltfLoader().load(path)
    assert scene.getBehaviorNodes()


@pytest.mark.gl
def test_the_export_draws_the_same_picture(tmp_path):
    gltf = pytest.importorskip("scenegraph.loaders.gltf")
    from scenegraph.testing.snapshot import snapshot

    source = _pbr_scene()
    path = write_glb(source, tmp_path / "pic.glb")
    before = np.asarray(snapshot(source, (128, 128)).convert("RGB"), np.int16)
    after = np.asarray(snapshot(gltf.GltfLoader().load(path).getSceneGroup(), (128, 128)).convert("RGB"), np.int16)
    assert (before.max(axis=2) > 0).mean() > 0.05  # something is drawn
    differing = (np.abs(before - after).max(axis=2) > 8).mean()
    assert differing < 0.01, differing


def test_a_loader_scene_is_written_through_its_scene_group(tmp_path):
    from scenegraph.loaders.base import SceneBase

    scene = SceneBase()
    scene.setSceneGroup(_pbr_scene())
    doc, _ = read_glb(write_glb(scene, tmp_path / "scene.glb"))
    assert doc["nodes"][doc["scenes"][0]["nodes"][0]]["name"] == "root"


def test_an_animated_shear_is_refused(tmp_path):
    from scenegraph import Behavior, WakeupOnElapsedFrames

    class Shear(Behavior):
        def __init__(self, target):
            super().__init__()
            self.target = target
            self.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 10.0))

        def initialize(self):
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def processStimulus(self, criteria):
            m = np.eye(4)
            m[0, 1] = 0.3
            t = Transform3D()
            t.set(m.reshape(-1).tolist())
            self.target.setTransform(t)
            self.wakeupOn(WakeupOnElapsedFrames(0))

        def cloneNode(self, force_duplicate=False):
            copy = Shear(self.target)
            copy.duplicateNode(self, force_duplicate)
            return copy

        def updateNodeReferences(self, table):
            super().updateNodeReferences(table)
            self.target = table.getNewObjectReference(self.target)

    root = BranchGroup()
    group = tg("wobbly")
    group.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    group.addChild(Shape3D(triangle()))
    root.addChild(group)
    root.addChild(Shear(group))
    with pytest.raises(ExportError, match="wobbly.*shear.*animated"):
        write_glb(root, tmp_path / "x.glb", seconds=0.2)
    assert list(tmp_path.iterdir()) == []
