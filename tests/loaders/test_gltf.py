"""GltfLoader on real glTF files (tests/data/models/gltf, see SOURCES.md there) and on hostile ones."""

from __future__ import annotations

import json
import math
import shutil
import struct
import warnings
from pathlib import Path

import numpy as np
import pytest

from scenegraph import (
    BranchGroup, DirectionalLight, PointLight, PolygonAttributes, Shape3D, SpotLight, Texture, Texture2D,
    TransformGroup, TransparencyAttributes, ViewPlatform,
)
from scenegraph.loaders._gltf_data import read_accessor, read_gltf
from scenegraph.loaders._safety import LoaderWarning
from scenegraph.loaders.base import IncorrectFormatException, Loader, ParsingErrorException
from scenegraph.loaders.gltf import GltfLoader

DATA = Path(__file__).resolve().parents[1] / "data" / "models" / "gltf"


def load(name: str, flags: int = Loader.LOAD_ALL):
    return GltfLoader(flags).load(DATA / name)


def children(group):
    return [group.get_child(i) for i in range(group.num_children())]


def shapes(group):
    out, stack = [], [group]
    while stack:
        node = stack.pop()
        if isinstance(node, Shape3D):
            out.append(node)
        elif hasattr(node, "num_children"):
            stack.extend(children(node))
    return out


# -- the accessor reader ---------------------------------------------------------------------------------
def test_sparse_accessor_values_are_substituted():
    gltf, buffers = read_gltf(DATA / "SimpleSparseAccessor" / "SimpleSparseAccessor.gltf")
    positions = read_accessor(gltf, buffers, 1)
    assert positions.shape == (14, 3) and positions.dtype == np.float32
    assert positions[8].tolist() == [1.0, 2.0, 0.0]  # trimesh leaves these at y = 1
    assert positions[10].tolist() == [3.0, 3.0, 0.0]
    assert positions[12].tolist() == [5.0, 4.0, 0.0]
    assert positions[7].tolist() == [0.0, 1.0, 0.0]


def test_sparse_geometry_in_the_loaded_shape():
    shape = shapes(load("SimpleSparseAccessor/SimpleSparseAccessor.gltf").get_scene_group())[0]
    coords = shape.get_geometry().get_coordinates(0)
    assert coords[:, 1].max() == pytest.approx(4.0)


def test_accessor_out_of_its_buffer_view_is_a_parsing_error(tmp_path):
    path = _copy(tmp_path, "SimpleSparseAccessor")
    gltf = json.loads(path.read_text())
    gltf["accessors"][1]["count"] = 10**6
    path.write_text(json.dumps(gltf))
    with pytest.raises(ParsingErrorException, match=r"accessors\[1\]"):
        GltfLoader().load(path)


# -- hierarchy, names, shared geometry ------------------------------------------------------------------
def test_nested_hierarchy_names_and_transforms():
    scene = load("nested/nested.glb")
    group = scene.get_scene_group()
    assert isinstance(group, BranchGroup)
    (top,) = children(group)
    assert isinstance(top, TransformGroup) and top.get_name() == "block01"
    middle = [c for c in children(top) if isinstance(c, TransformGroup)]
    assert [m.get_name() for m in middle] == ["block02"]
    inner = [c for c in children(middle[0]) if isinstance(c, TransformGroup)]
    assert [i.get_name() for i in inner] == ["block03"]
    assert set(scene.get_named_objects()) == {"block01", "block02", "block03"}
    assert scene.get_named_objects()["block02"] is middle[0]
    m = np.empty(16)
    middle[0].get_transform().get(m)
    assert m.reshape(4, 4)[:3, 3] == pytest.approx([3.332195520401001, -2.401867389678955, 0.0])
    assert m.reshape(4, 4)[1, 1] == pytest.approx(3.5169029235839844)
    assert len(shapes(group)) == 3


def test_a_mesh_used_twice_shares_its_geometry():
    group = load("SimpleMeshes/SimpleMeshes.gltf").get_scene_group()
    first, second = children(group)
    (a,), (b,) = [c for c in children(first)], [c for c in children(second)]
    assert a is not b and a.get_geometry() is b.get_geometry()
    assert a.get_appearance() is b.get_appearance()
    assert a.get_geometry().get_index_count() == 3


def test_fifty_thousand_deep_chain_loads(tmp_path):
    depth = 50_000
    nodes = [{"name": f"n{i}", "children": [i + 1]} for i in range(depth - 1)] + [{"name": "leaf"}]
    path = tmp_path / "deep.gltf"
    path.write_text(json.dumps({"asset": {"version": "2.0"}, "nodes": nodes, "scenes": [{"nodes": [0]}]}))
    scene = GltfLoader().load(path)
    assert len(scene.get_named_objects()) == depth
    assert scene.get_named_objects()["leaf"].num_children() == 0


def test_node_cycle_is_a_parsing_error(tmp_path):
    path = tmp_path / "cycle.gltf"
    nodes = [{"children": [1]}, {"children": [0]}]
    path.write_text(json.dumps({"asset": {"version": "2.0"}, "nodes": nodes, "scenes": [{"nodes": [0]}]}))
    with pytest.raises(ParsingErrorException, match="cycle"):
        GltfLoader().load(path)


# -- vertex colours, materials, textures ----------------------------------------------------------------
def test_vertex_colours_kept():
    scene = load("VertexColorTest/VertexColorTest.gltf")
    shape = shapes(scene.get_named_objects()["VertexColorTest"])[0]
    geometry = shape.get_geometry()
    colors = geometry.get_colors(0)
    assert colors.shape == (48, 4)
    assert len(np.unique(np.round(colors, 3), axis=0)) > 1  # trimesh drops COLOR_0 here


def test_box_textured_material_and_texture():
    shape = shapes(load("BoxTextured/BoxTextured.gltf").get_scene_group())[0]
    geometry = shape.get_geometry()
    assert geometry.get_vertex_count() == 24 and geometry.get_index_count() == 36
    uv = geometry.get_texture_coordinates(0, 0)
    assert uv.shape == (24, 2) and 0.0 <= uv[:, 1].min() and uv[:, 1].max() <= 1.0 and uv[:, 0].max() == pytest.approx(6.0)
    material = shape.get_appearance().get_pbr_material()
    assert material.get_metallic() == 0.0
    texture = material.get_base_color_texture()
    assert isinstance(texture, Texture2D)
    assert (texture.get_width(), texture.get_height()) == (211, 211)  # NPOT kept
    assert texture.get_mag_filter() == Texture.BASE_LEVEL_LINEAR
    assert texture.get_boundary_mode_s() == Texture.WRAP


def test_texture_v_is_flipped_to_bottom_left_origin():
    path = DATA / "BoxTextured" / "BoxTextured.gltf"
    gltf, buffers = read_gltf(path)
    raw = read_accessor(gltf, buffers, gltf["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"])
    geometry = shapes(GltfLoader().load(path).get_scene_group())[0].get_geometry()
    assert geometry.get_texture_coordinates(0, 0)[:, 1] == pytest.approx(1.0 - raw[:, 1])


def test_unreadable_texture_is_skipped_with_a_warning(tmp_path):
    folder = tmp_path / "BoxTextured"
    shutil.copytree(DATA / "BoxTextured", folder)
    (folder / "CesiumLogoFlat.png").write_bytes(b"not a png")
    with pytest.warns(LoaderWarning, match="CesiumLogoFlat.png"):
        scene = GltfLoader().load(folder / "BoxTextured.gltf")
    shape = shapes(scene.get_scene_group())[0]
    assert shape.get_appearance().get_pbr_material().get_base_color_texture() is None
    assert shape.get_geometry().get_vertex_count() == 24


def test_texture_outside_the_folder_is_refused(tmp_path):
    folder = _copy(tmp_path, "BoxTextured").parent
    gltf = json.loads((folder / "BoxTextured.gltf").read_text())
    gltf["images"][0]["uri"] = "../../etc/passwd"
    (folder / "BoxTextured.gltf").write_text(json.dumps(gltf))
    with pytest.warns(LoaderWarning, match="outside"):
        GltfLoader().load(folder / "BoxTextured.gltf")


def test_default_material_double_sided_and_blend(tmp_path):
    path = _copy(tmp_path, "SimpleMeshes")
    gltf = json.loads(path.read_text())
    shape = shapes(GltfLoader().load(path).get_scene_group())[0]
    default = shape.get_appearance().get_pbr_material()
    assert default.get_base_color() == (1.0, 1.0, 1.0, 1.0) and default.get_metallic() == 1.0
    gltf["materials"] = [{"alphaMode": "BLEND", "doubleSided": True,
                          "pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]}}]
    gltf["meshes"][0]["primitives"][0]["material"] = 0
    path.write_text(json.dumps(gltf))
    app = shapes(GltfLoader().load(path).get_scene_group())[0].get_appearance()
    assert app.get_pbr_material().get_alpha_mode() == "BLEND"
    assert app.get_transparency_attributes().get_transparency_mode() == TransparencyAttributes.BLENDED
    assert app.get_polygon_attributes().get_cull_face() == PolygonAttributes.CULL_NONE


# -- cameras, lights, flags -----------------------------------------------------------------------------
def test_cameras_become_view_groups():
    scene = load("Cameras/Cameras.gltf")
    views, fovs = scene.get_view_groups(), scene.get_horizontal_fovs()
    assert len(views) == 2 and len(fovs) == 2
    assert all(any(isinstance(c, ViewPlatform) for c in children(v)) for v in views)
    gltf = json.loads((DATA / "Cameras" / "Cameras.gltf").read_text())
    persp = next(c for c in gltf["cameras"] if c["type"] == "perspective")["perspective"]
    expected = 2 * math.atan(persp["aspectRatio"] * math.tan(persp["yfov"] / 2))
    assert expected in [pytest.approx(f) for f in fovs]
    kinds = sorted(next(c for c in children(v) if isinstance(c, ViewPlatform)).get_user_data()["type"] for v in views)
    assert kinds == ["orthographic", "perspective"]


def test_lights_punctual():
    scene = load("sphere_lights/sphere_lights.gltf")
    lights = scene.get_light_nodes()
    gltf = json.loads((DATA / "sphere_lights" / "sphere_lights.gltf").read_text())
    specs = gltf["extensions"]["KHR_lights_punctual"]["lights"]
    kinds = {"directional": DirectionalLight, "point": PointLight, "spot": SpotLight}
    assert len(lights) == len(specs)
    assert sorted(type(l).__name__ for l in lights) == sorted(kinds[s["type"]].__name__ for s in specs)
    for light in lights:
        assert all(0.0 <= c <= 1.0 for c in light.get_color())
        assert isinstance(light.get_parent(), TransformGroup)
        assert light.get_influencing_bounds() is not None


def test_flags_leave_out_lights_and_cameras():
    assert load("sphere_lights/sphere_lights.gltf", 0).get_light_nodes() is None
    assert load("Cameras/Cameras.gltf", Loader.LOAD_LIGHT_NODES).get_view_groups() is None


# -- errors ---------------------------------------------------------------------------------------------
def test_draco_raises_naming_the_extension():
    with pytest.raises(ParsingErrorException, match="KHR_draco_mesh_compression") as info:
        load("Box_Draco/Box_Draco.glb")
    assert "Box_Draco.glb" in str(info.value)


def test_box_with_infinites_raises():
    with pytest.raises(ParsingErrorException, match=r"BoxWithInfinites.glb.*(NaN|infinite)"):
        load("BoxWithInfinites/BoxWithInfinites.glb")


def test_unsupported_required_and_optional_extensions(tmp_path):
    path = _copy(tmp_path, "SimpleMeshes")
    gltf = json.loads(path.read_text())
    gltf["extensionsUsed"] = ["EXT_fancy", "EXT_other"]
    path.write_text(json.dumps(gltf))
    with pytest.warns(LoaderWarning, match="EXT_fancy, EXT_other"):
        GltfLoader().load(path)
    gltf["extensionsRequired"] = ["EXT_fancy"]
    path.write_text(json.dumps(gltf))
    with pytest.raises(ParsingErrorException, match="EXT_fancy"):
        GltfLoader().load(path)


def _glb(json_bytes: bytes, bin_bytes: bytes = b"", version: int = 2) -> bytes:
    json_bytes += b" " * (-len(json_bytes) % 4)
    chunks = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    if bin_bytes:
        chunks += struct.pack("<II", len(bin_bytes), 0x004E4942) + bin_bytes
    return struct.pack("<4sII", b"glTF", version, 12 + len(chunks)) + chunks


@pytest.mark.parametrize(
    "content, error, reason",
    [
        (b"hello world", IncorrectFormatException, "not glTF"),
        (b"glTF\x02\x00", ParsingErrorException, "truncated"),
        (_glb(b'{"asset":{"version":"2.0"}}', version=1), ParsingErrorException, "version 1"),
        (_glb(b'{"asset":{"version":"2.0"}}')[:-4], ParsingErrorException, "truncated|declares"),
        (b'{"asset": {"version": "2.0"}, "nodes": [', ParsingErrorException, "cannot be parsed"),
        (b'{"asset": {"version": "1.0"}}', ParsingErrorException, "version"),
        (b'{"asset": {"version": "2.0"}, "scenes": [{"nodes": [7]}]}', ParsingErrorException, r"nodes\[7\]"),
        (b'{"asset": {"version": "2.0"}, "nodes": [{"translation": [NaN, 0, 0]}], "scenes": [{"nodes": [0]}]}',
         ParsingErrorException, "NaN|JSON"),
        (b'{"asset": {"version": "2.0"}, "buffers": [{"byteLength": 99999999999, "uri": "x.bin"}]}',
         ParsingErrorException, "x.bin"),
    ],
)
def test_broken_files_raise_named_errors(tmp_path, content, error, reason):
    path = tmp_path / "broken.glb"
    path.write_bytes(content)
    with pytest.raises(error, match=reason) as info:
        GltfLoader().load(path)
    assert "broken.glb" in str(info.value)


def test_hostile_indices_and_counts(tmp_path):
    path = _copy(tmp_path, "SimpleMeshes")
    gltf = json.loads(path.read_text())
    gltf["meshes"][0]["primitives"][0]["indices"] = 1  # the POSITION accessor (float) as indices
    path.write_text(json.dumps(gltf))
    with pytest.raises(ParsingErrorException, match="indices"):
        GltfLoader().load(path)
    gltf["meshes"][0]["primitives"][0]["indices"] = 99
    path.write_text(json.dumps(gltf))
    with pytest.raises(ParsingErrorException, match=r"accessors\[99\]"):
        GltfLoader().load(path)


def _copy(tmp_path, model: str) -> Path:
    folder = tmp_path / model
    shutil.copytree(DATA / model, folder)
    for path in folder.iterdir():
        path.chmod(0o644)
    return next(p for p in folder.iterdir() if p.suffix in (".gltf", ".glb"))


# -- rendering ------------------------------------------------------------------------------------------
def _render(scene, size=64):
    pytest.importorskip("scenegraph.backend")
    from scenegraph import AmbientLight, BoundingSphere, Point3d
    from scenegraph.testing.snapshot import snapshot

    root = BranchGroup()
    root.add_child(scene.get_scene_group())
    bounds = BoundingSphere(Point3d(0, 0, 0), 1000.0)
    for light in (AmbientLight((0.6, 0.6, 0.6)), DirectionalLight((1.0, 1.0, 1.0), (0.0, 0.0, -1.0))):
        light.set_influencing_bounds(bounds)
        root.add_child(light)
    return np.asarray(snapshot(root, size=(size, size))).astype(int)


@pytest.mark.gl
def test_render_box_textured_draws_in_the_middle():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LoaderWarning)
        image = _render(load("BoxTextured/BoxTextured.gltf"))
    background = image[0, 0]
    centre = image[24:40, 24:40]
    assert np.abs(centre - background).sum(axis=-1).min() > 30  # the box covers the centre
    assert np.abs(image[:3, :3] - background).max() == 0  # and not the corners


@pytest.mark.gl
def test_render_vertex_colours_show_several_colours():
    image = _render(load("SimpleMeshes/SimpleMeshes.gltf"))
    background = image[0, 0]
    drawn = np.abs(image - background).sum(axis=-1) > 30
    assert drawn.sum() > 50
    ys, xs = np.nonzero(drawn)
    assert xs.mean() > 32  # the two triangles sit at x in [0, 2]: right of the centre
