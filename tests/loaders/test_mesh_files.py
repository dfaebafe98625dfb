"""MeshFileLoader: PLY, STL and OFF through trimesh, with the colours trimesh drops read back."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from scenegraph import IndexedTriangleArray, PointArray
from scenegraph.loaders.base import IncorrectFormatException, ParsingErrorException
from scenegraph.loaders.mesh_files import MeshFileLoader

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
