"""MeshFileLoader: PLY, STL and OFF read by the strict readers of ``_mesh_parsers`` (and OFF's own)."""

from __future__ import annotations

import struct
import warnings
from pathlib import Path

import numpy as np
import pytest

from scenegraph import IndexedTriangleArray, PointArray
from scenegraph.loaders.base import IncorrectFormatException, ParsingErrorException
from scenegraph.loaders._safety import LoaderWarning
from scenegraph.loaders.mesh_files import MeshFileLoader
from scenegraph.loaders.objectfile import ObjectFile

DATA = Path(__file__).parent.parent / "data" / "models"


def _shapes(rel):
    return MeshFileLoader().load(DATA / rel).get_named_objects()


def _colors(g):
    return np.asarray(g.get_colors(0)).reshape(-1, 4)


def test_stl_cube_is_lit_indexed_triangles():
    (shape,) = _shapes("stl/unit_cube.STL").values()
    g = shape.get_geometry()
    assert isinstance(g, IndexedTriangleArray) and g.get_index_count() == 36
    assert g.get_vertex_format() & g.NORMALS
    assert shape.get_appearance().get_material() is not None


def test_multibody_stl_gives_one_shape_per_body():
    assert set(_shapes("stl/multibody.stl")) == {"bodyA", "bodyB"}


def test_ply_face_colors():
    (shape,) = _shapes("ply/fixed_top.ply").values()
    g = shape.get_geometry()
    assert g.get_vertex_format() & g.COLOR_4
    assert len(_colors(g)) == 4772  # one colour per face (all the same in this file)
    assert np.allclose(_colors(g)[0], [51 / 255, 102 / 255, 177 / 255, 1.0])


def test_ply_vertex_colors_trimesh_drops():
    # trimesh keeps the texture coordinates of multi.ply and drops its vertex colours
    (shape,) = _shapes("ply/multi.ply").values()
    g = shape.get_geometry()
    assert g.get_vertex_count() == 4 and g.get_index_count() == 6
    assert np.allclose(_colors(g)[:, :3], [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]])


def test_fuze_ply_keeps_its_502_vertices_and_colors():
    (shape,) = _shapes("ply/fuze.ply").values()
    g = shape.get_geometry()
    assert g.get_vertex_count() == 502 and g.get_index_count() == 3000
    assert g.get_vertex_format() & g.COLOR_4


def test_point_cloud():
    (shape,) = _shapes("ply/points_ascii.ply").values()
    assert isinstance(shape.get_geometry(), PointArray) and shape.get_geometry().get_vertex_count() == 5


def test_off_face_colors_trimesh_drops():
    (shape,) = _shapes("off/comments.off").values()
    g = shape.get_geometry()
    colors = _colors(g)
    assert g.get_index_count() == 36
    assert np.allclose(colors[0], [1.0, 0.0, 0.0, 0.75])
    assert len(np.unique(np.round(colors, 3), axis=0)) == 6
    assert _shapes("off/whitespace.off")  # a header glued to its counts


def test_errors_name_the_file():
    with pytest.raises(ParsingErrorException, match="nan.ply"):
        MeshFileLoader().load(DATA / "ply/nan.ply")
    with pytest.raises(ParsingErrorException, match="bad_index.off"):
        MeshFileLoader().load(DATA / "off/bad_index.off")
    with pytest.raises(IncorrectFormatException, match="not_ply.ply"):
        MeshFileLoader().load(DATA / "ply/not_ply.ply")
    with pytest.raises(IncorrectFormatException, match="crate.obj"):
        MeshFileLoader().load(DATA / "obj/crate/crate.obj")


_HEAD = ("ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
         "element face {nf}\nproperty list uchar int vertex_indices\nend_header\n")
_SQUARE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (2, 0, 0)]
_MIXED = [(0, 1, 2, 3), (1, 4, 2)]  # a quad and a triangle: lists of differing lengths


def _ply_bytes(fmt="ascii", vertices=_SQUARE, faces=_MIXED, nv=None, nf=None) -> bytes:
    head = _HEAD.format(fmt=fmt, nv=len(vertices) if nv is None else nv, nf=len(faces) if nf is None else nf).encode()
    if fmt == "ascii":
        body = "".join(" ".join(map(str, v)) + "\n" for v in vertices)
        return head + (body + "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)).encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    body = b"".join(struct.pack(f"{e}3f", *v) for v in vertices)
    return head + body + b"".join(struct.pack(f"{e}B{len(f)}i", len(f), *f) for f in faces)


def _load(tmp_path, name, data):
    (tmp_path / name).write_bytes(data)
    return MeshFileLoader().load(tmp_path / name)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian", "binary_big_endian"])
def test_ply_mixed_faces_every_format(tmp_path, fmt):
    (shape,) = _load(tmp_path, "mixed.ply", _ply_bytes(fmt)).get_named_objects().values()
    g = shape.get_geometry()
    assert g.get_vertex_count() == 5 and g.get_index_count() == 9  # quad -> 2 triangles, + 1
    coords = np.asarray(g.get_coordinates(0)).reshape(-1, 3)
    assert np.allclose(coords, _SQUARE)


@pytest.mark.parametrize("fmt", ["ascii", "binary_little_endian"])
@pytest.mark.parametrize("data, reason", [
    (lambda f: _ply_bytes(f)[:-6], r"truncated"),
    (lambda f: _ply_bytes(f, nv=8), r"truncated: the header declares 8 vertices.*holds"),
    (lambda f: _ply_bytes(f, nf=4_000_000_000), r"declares 4000000000 'face' elements, beyond the limit"),
    (lambda f: _ply_bytes(f, nv=-3), r"negative count \(-3\)"),
    (lambda f: _ply_bytes(f).replace(b"end_header\n", b""), r"without an end_header"),
    (lambda f: _ply_bytes(f).replace(b"property float z", b"property float128 z"), r"unknown property type"),
    (lambda f: _ply_bytes(f).replace(f.encode(), b"hostile_endian"), r"format 'hostile_endian 1.0'"),
])
def test_ply_broken_files_give_the_reason(tmp_path, fmt, data, reason):
    with pytest.raises(ParsingErrorException, match=reason) as info:
        _load(tmp_path, "broken.ply", data(fmt))
    assert "broken.ply" in str(info.value)


def test_ply_ascii_value_not_a_number(tmp_path):
    with pytest.raises(ParsingErrorException, match=r"'zero' is not a number"):
        _load(tmp_path, "words.ply", _ply_bytes().replace(b"1 1 0", b"1 zero 0"))


def test_ply_named_stl_is_read_as_ply(tmp_path):
    (shape,) = _load(tmp_path, "really_ply.stl", _ply_bytes()).get_named_objects().values()
    assert shape.get_geometry().get_index_count() == 9


_TRI = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]


def _binary_stl(triangles, count=None, header=b"binary"):
    body = b"".join(struct.pack("<12fH", 0, 0, 1, *[c for v in t for c in v], 0) for t in triangles)
    return header.ljust(80, b"\0") + struct.pack("<I", len(triangles) if count is None else count) + body


def _ascii_stl(name, triangles):
    facets = "".join("facet normal 0 0 1\n outer loop\n" + "".join(f"  vertex {x} {y} {z}\n" for x, y, z in t)
                     + " endloop\nendfacet\n" for t in triangles)
    return f"solid {name}\n{facets}endsolid {name}\n"


def test_binary_stl_read_here(tmp_path):
    (shape,) = _load(tmp_path, "two.stl", _binary_stl([_TRI, _TRI], header=b"solid but binary")) \
        .get_named_objects().values()
    assert shape.get_geometry().get_index_count() == 6
    with pytest.raises(ParsingErrorException, match=r"declares 10 triangles \(584 bytes\), the file holds 134"):
        _load(tmp_path, "count.stl", _binary_stl([_TRI], count=10))
    with pytest.raises(ParsingErrorException, match=r"truncated.*declares 2 triangles"):
        _load(tmp_path, "cut.stl", _binary_stl([_TRI, _TRI])[:154])


def test_ascii_stl_bodies_and_errors(tmp_path):
    text = _ascii_stl("left", [_TRI]) + _ascii_stl("right", [_TRI, _TRI])
    shapes = _load(tmp_path, "bodies.stl", text.encode()).get_named_objects()
    assert {k: v.get_geometry().get_index_count() for k, v in shapes.items()} == {"left": 3, "right": 6}
    (name,) = _load(tmp_path, "single.stl", _ascii_stl("only", [_TRI]).encode()).get_named_objects()
    assert name == "single"  # one body: named after the file, as before
    with pytest.raises(ParsingErrorException, match=r"line 5: the vertex coordinate 'one' is not a number"):
        _load(tmp_path, "words.stl", _ascii_stl("w", [_TRI]).replace("vertex 1.0", "vertex one").encode())
    with pytest.raises(ParsingErrorException, match=r"truncated: the file ends inside a facet"):
        _load(tmp_path, "cut.stl", _ascii_stl("c", [_TRI]).encode()[:60])
    with pytest.raises(ParsingErrorException, match=r"no endsolid"):
        _load(tmp_path, "open.stl", _ascii_stl("o", [_TRI]).rsplit("endsolid", 1)[0].encode())
    with pytest.raises(ParsingErrorException, match=r"line 3: expected 'loop' in a facet, found 'hoop'"):
        _load(tmp_path, "loop.stl", _ascii_stl("l", [_TRI]).replace("outer loop", "outer hoop").encode())


def test_off_truncated_gives_the_reason(tmp_path):
    with pytest.raises(ParsingErrorException, match=r"truncated: the header declares 4 vertices and 2 faces"):
        _load(tmp_path, "cut.off", b"OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n")


def test_obj_mtllib_that_is_a_picture_is_skipped(tmp_path):
    (tmp_path / "pic.mtl").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 40)
    (tmp_path / "m.obj").write_text("mtllib pic.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scene = ObjectFile().load(tmp_path / "m.obj")
    assert scene.get_named_objects()
    assert any(issubclass(w.category, LoaderWarning) and "pic.mtl" in str(w.message) for w in caught)


@pytest.mark.gl
def test_render_off_cube():
    from scenegraph import AmbientLight, BoundingSphere, BranchGroup, DirectionalLight, Point3d, Transform3D, TransformGroup
    from scenegraph.testing.snapshot import snapshot

    root, t = BranchGroup(), Transform3D()
    t.rotX(0.4)
    t.setScale(0.3)
    tg = TransformGroup(t)
    tg.addChild(MeshFileLoader().load(DATA / "off/comments.off").getSceneGroup())
    root.addChild(tg)
    for light in (AmbientLight(), DirectionalLight()):
        light.setInfluencingBounds(BoundingSphere(Point3d(0, 0, 0), 100))
        root.addChild(light)
    img = np.asarray(snapshot(root, (64, 64)))
    assert (img.sum(axis=2) > 30).mean() > 0.1
