"""ObjectFile (Java3D's Wavefront OBJ loader) on real files and on small edge-case files."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from scenegraph.loaders._safety import LoaderWarning
from scenegraph.loaders.base import IncorrectFormatException, ParsingErrorException
from scenegraph.loaders.objectfile import ObjectFile

DATA = Path(__file__).parent.parent / "data" / "models" / "obj"


def _load(rel, flags=0, *args):
    """Load a test file, LoaderWarnings (textures Java3D cannot read either) ignored."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LoaderWarning)
        return ObjectFile(flags, *args).load(DATA / rel)


def _triangles(shape) -> np.ndarray:
    g = shape.get_geometry()
    coords = np.asarray(g.get_coordinates(0), dtype=np.float64).reshape(-1, 3)
    idx = np.asarray(g.get_coordinate_indices(0)).reshape(-1)
    return coords[idx].reshape(-1, 3, 3)


def _area(tris) -> float:
    return float(0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1).sum())


def test_flags_and_constructors():
    assert (ObjectFile.RESIZE, ObjectFile.TRIANGULATE, ObjectFile.REVERSE, ObjectFile.STRIPIFY) == (64, 128, 256, 512)
    assert ObjectFile.LOAD_ALL == 0xFFFFFFFF
    assert ObjectFile().getFlags() == 0 and ObjectFile().get_crease_angle() == -1.0
    loader = ObjectFile(ObjectFile.RESIZE, 0.5)
    assert loader.get_flags() == 64 and loader.get_crease_angle() == 0.5
    loader.setFlags(ObjectFile.TRIANGULATE)
    assert loader.getFlags() == 128


def test_groups_become_named_shapes():
    scene = _load("groups/groups.obj")
    names = list(scene.getNamedObjects())
    assert len(names) == 14 and names[0] == "mmgroup1"  # Java3D lower-cases names
    assert scene.getSceneGroup().numChildren() == 14


def test_group_rules_default_first_name_empty_and_o():
    scene = _load("edge/named.obj")
    named = scene.get_named_objects()
    assert set(named) == {"default", "alpha"}  # "g Alpha Beta" keeps "alpha"; "g empty" has no faces
    assert len(_triangles(named["default"])) == 2  # the face before any g and the one after a bare g
    assert len(_triangles(named["alpha"])) == 3  # reissued group, and "o" does not change the group


def test_materials_as_java3d_assigns_them():
    with pytest.warns(LoaderWarning, match="missing_texture.png"):
        scene = ObjectFile().load(DATA / "edge/named.obj")
    app = scene.get_named_objects()["alpha"].get_appearance()
    m = app.get_material()
    assert np.allclose(m.get_diffuse_color(), (0.9, 0.1, 0.1))
    assert np.allclose(m.get_ambient_color(), (0.1, 0.0, 0.0))
    assert np.allclose(m.get_specular_color(), (0, 0, 0))  # illum 1: no specular
    assert m.get_shininess() == 128.0  # Ns 500 clamped to [1, 128]
    assert m.get_lighting_enable()
    ta = app.get_transparency_attributes()
    assert ta is not None and math.isclose(ta.get_transparency(), 0.75, rel_tol=1e-6)  # d 0.25
    assert app.get_texture() is None  # the missing map: warned, geometry still there
    default = scene.get_named_objects()["default"].get_appearance().get_material()
    assert np.allclose(default.get_diffuse_color(), (0.7102, 0.702, 0.6531), atol=1e-4)


def test_texture_map_is_loaded():
    scene = _load("crate/crate.obj")
    (shape,) = scene.get_named_objects().values()
    app = shape.get_appearance()
    assert app.get_texture() is not None
    fmt = shape.get_geometry().get_vertex_format()
    assert fmt & shape.get_geometry().TEXTURE_COORDINATE_2


def test_missing_texture_warns_and_loads():
    with pytest.warns(LoaderWarning, match="box.png"):
        scene = ObjectFile().load(DATA / "box_missing_texture/box-T2F_N3F_V3F.obj")
    (shape,) = scene.get_named_objects().values()
    assert len(_triangles(shape)) == 12


def test_negative_indices_make_the_cube():
    # trimesh resolves these relative indices wrongly; here every face is a face of the [-1, 1] cube
    (shape,) = _load("negative_indices/negative_indices.obj").get_named_objects().values()
    tris = _triangles(shape)
    assert len(tris) == 12
    assert math.isclose(_area(tris), 24.0, rel_tol=1e-9)
    assert np.allclose(np.abs(tris), 1.0)
    per_face = np.abs(tris).sum(axis=1)
    assert np.all((np.abs(tris[:, 0] - tris[:, 1]) < 1e-12).any(axis=1))
    assert per_face.shape == (12, 3)


def test_vertex_colors_are_kept():
    (shape,) = _load("box_vertex_colors/box-C3F_V3F.obj").get_named_objects().values()
    g = shape.get_geometry()
    assert g.get_vertex_format() & g.COLOR_3
    colors = np.asarray(g.get_colors(0)).reshape(-1, 3)
    assert {tuple(c) for c in np.round(colors, 3)} >= {(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)}


def test_normals_generated_when_absent():
    (shape,) = _load("edge/concave.obj", ObjectFile.TRIANGULATE).get_named_objects().values()
    g = shape.get_geometry()
    assert g.get_vertex_format() & g.NORMALS
    normals = np.asarray(g.get_normals(0)).reshape(-1, 3)
    assert np.allclose(np.abs(normals[:, 2]), 1.0)


def test_triangulate_concave_polygon_preserves_area():
    (shape,) = _load("edge/concave.obj", ObjectFile.TRIANGULATE).get_named_objects().values()
    tris = _triangles(shape)
    assert len(tris) == 4
    assert math.isclose(_area(tris), 3.0, rel_tol=1e-9)
    centroids = tris.mean(axis=1)
    assert not np.any((centroids[:, 0] > 1) & (centroids[:, 1] > 1))  # nothing in the notch


def test_resize_bounds():
    scene = _load("crate/crate.obj", ObjectFile.RESIZE)
    pts = np.concatenate([_triangles(s).reshape(-1, 3) for s in scene.get_named_objects().values()])
    low, high = pts.min(axis=0), pts.max(axis=0)
    assert np.allclose(low + high, 0.0, atol=1e-9)
    assert math.isclose(float((high - low).max()), 2.0, rel_tol=1e-9)


def test_stripify_and_reverse_load():
    scene = _load("groups/groups.obj", ObjectFile.STRIPIFY | ObjectFile.REVERSE)
    assert len(scene.get_named_objects()) == 14


@pytest.mark.parametrize(
    "name, reason",
    [
        ("bad_index.obj", "line 4: vertex index 4 is out of range"),
        ("zero_index.obj", "line 4: vertex index 0"),
        ("nan.obj", "line 2: v: 'nan' is not a finite number"),
        ("short_face.obj", "line 4: a face needs at least 3 vertices"),
        ("unknown_statement.obj", "line 4: unrecognized statement 'bogus'"),
    ],
)
def test_parsing_errors_name_file_and_line(name, reason):
    with pytest.raises(ParsingErrorException) as info:
        ObjectFile().load(DATA / "edge" / name)
    assert name in str(info.value) and reason in str(info.value)


@pytest.mark.parametrize("name", ["not_an_obj.obj", "junk.obj"])
def test_not_an_obj_file(name):
    with pytest.raises(IncorrectFormatException, match=name):
        ObjectFile().load(DATA / "edge" / name)


def test_missing_file():
    with pytest.raises(FileNotFoundError):
        ObjectFile().load(DATA / "nope.obj")


def test_base_path():
    loader = ObjectFile()
    loader.setBasePath(str(DATA / "crate"))
    scene = loader.load("crate.obj")
    assert len(scene.get_named_objects()) == 1


def _render(scene):
    from scenegraph import AmbientLight, BoundingSphere, BranchGroup, DirectionalLight, Point3d, Transform3D, TransformGroup, Vector3f
    from scenegraph.testing.snapshot import snapshot

    root = BranchGroup()
    t = Transform3D()
    t.rotX(0.5)
    r = Transform3D()
    r.rotY(0.6)
    t.mul(r)
    t.setScale(0.5)
    tg = TransformGroup(t)
    tg.addChild(scene.getSceneGroup())
    root.addChild(tg)
    bounds = BoundingSphere(Point3d(0, 0, 0), 100)
    for light in (AmbientLight(), DirectionalLight()):
        light.setInfluencingBounds(bounds)
        root.addChild(light)
    return np.asarray(snapshot(root, (64, 64)))


@pytest.mark.gl
def test_render_crate_textured():
    img = _render(_load("crate/crate.obj", ObjectFile.RESIZE))
    assert (img.sum(axis=2) > 30).mean() > 0.1  # the crate covers part of the frame
    assert img[32, 32].std() >= 0 and img[0, 0].sum() == 0


@pytest.mark.gl
def test_render_vertex_colored_box():
    img = _render(_load("box_vertex_colors/box-C3F_V3F.obj", ObjectFile.RESIZE))
    covered = img.sum(axis=2) > 30
    assert covered.mean() > 0.1
    assert len({tuple(p // 32) for p in img[covered]}) > 3  # several colours
