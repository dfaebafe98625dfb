"""Box, Cone, Cylinder and Sphere against arrays read out of the real Java3D 1.5.2.

``tests/data/java3d_primitives/primitives.json`` was written by
``tools/java3d_dump/DumpPrimitives.java`` running on Debian's libjava3d-java
1.5.2 (see ``tools/java3d_dump/README.md``).  For every case in it, each part's
geometry must have Java's class, vertex format, counts and strips, and the
same coordinates, normals and texture coordinates vertex for vertex, to 1e-5.
(On Linux/glibc every float is bit-identical to Java's once the JSON decimals
are read back as float32; the tolerance leaves room for other platforms' libm.)
The triangle list after expansion is compared too, with the strip/fan rules
written out independently below.
"""

import json
import pathlib
import warnings

import numpy as np
import pytest

import scenegraph
from scenegraph import (
    Appearance,
    BoundingBox,
    BoundingSphere,
    BranchGroup,
    CapabilityNotSetException,
    Geometry,
    GeometryArray,
    Group,
    IllegalArgumentException,
    Material,
    Node,
    Point3d,
    Shape3D,
    TriangleFanArray,
    TriangleStripArray,
)
from scenegraph.utils.geometry import Box, Cone, Cylinder, Primitive, Sphere
from scenegraph.utils.geometry.primitive import cache_key, java_float_string
from scenegraph.utils.geometry.sphere import rounded_divisions

DATA_FILE = pathlib.Path(__file__).parents[1] / "data" / "java3d_primitives" / "primitives.json"
DATA = json.loads(DATA_FILE.read_text())
CASES = {case["name"]: case for case in DATA["cases"]}
CLASSES = {"Box": Box, "Cone": Cone, "Cylinder": Cylinder, "Sphere": Sphere}
TOL = 1e-5
N, T, IN, YUP = (Primitive.GENERATE_NORMALS, Primitive.GENERATE_TEXTURE_COORDS,
                 Primitive.GENERATE_NORMALS_INWARD, Primitive.GENERATE_TEXTURE_COORDS_Y_UP)  # fmt: skip
NOSHARE, PICK, MODIFY = (Primitive.GEOMETRY_NOT_SHARED, Primitive.ENABLE_GEOMETRY_PICKING,
                         Primitive.ENABLE_APPEARANCE_MODIFY)  # fmt: skip


@pytest.fixture(autouse=True)
def fresh_cache():
    Primitive.clear_geometry_cache()
    yield
    Primitive.clear_geometry_cache()


def build(case):
    return CLASSES[case["class"]](*case["args"])


def caps(obj):
    return [bit for bit in range(64) if obj.getCapability(bit)]


def java_triangles(geom):
    """Java3D's triangles of a strip/fan array, as vertex indices (independent of the library)."""
    tris, offset = [], 0
    for count in geom["stripVertexCounts"]:
        for j in range(count - 2):
            if geom["class"] == "TriangleFanArray":
                tris.append((offset, offset + j + 1, offset + j + 2))
            elif j % 2 == 0:
                tris.append((offset + j, offset + j + 1, offset + j + 2))
            else:  # odd strip triangles are flipped so all keep the winding of the first
                tris.append((offset + j + 1, offset + j, offset + j + 2))
        offset += count
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def jfloat(value):
    """A float printed by Java's Float.toString, read back as that float (float32)."""
    return float(np.float32(value))


def rows(values, width):
    return None if values is None else np.reshape(np.array(values, dtype=np.float64), (-1, width))


# -- vertex for vertex, against the real Java3D ----------------------------------------------------
@pytest.mark.parametrize("name", sorted(CASES))
def test_geometry_equals_java3d(name):
    case = CASES[name]
    prim = build(case)
    assert type(prim).__name__ == case["class"]
    assert prim.numChildren() == case["numChildren"] == len(case["parts"])
    for part in case["parts"]:
        shape = prim.getShape(part["part"])
        assert isinstance(shape, Shape3D)
        assert shape.numGeometries() == len(part["geometries"])
        for k, jgeom in enumerate(part["geometries"]):
            geom = shape.getGeometry(k)
            where = f"{name} part {part['part']} geometry {k}"
            assert type(geom).__name__ == jgeom["class"], where
            assert geom.getVertexFormat() == jgeom["vertexFormat"], where
            assert geom.getVertexCount() == jgeom["vertexCount"], where
            assert geom.getValidVertexCount() == jgeom["validVertexCount"], where
            assert geom.getStripVertexCounts() == jgeom["stripVertexCounts"], where
            assert geom.getTexCoordSetCount() == jgeom["texCoordSetCount"], where
            assert geom.getTexCoordSetMap() == jgeom["texCoordSetMap"], where
            assert caps(geom) == jgeom["caps"], where
            coords = rows(jgeom["coordinates"], 3)
            np.testing.assert_allclose(geom.getCoordinates(0), coords, atol=TOL, rtol=0)
            if jgeom["normals"] is None:
                assert not geom.getVertexFormat() & GeometryArray.NORMALS
            else:
                np.testing.assert_allclose(geom.getNormals(0), rows(jgeom["normals"], 3), atol=TOL, rtol=0)
            if jgeom["textureCoordinates"] is None:
                assert not geom.getVertexFormat() & GeometryArray.TEXTURE_COORDINATE_2
            else:
                np.testing.assert_allclose(
                    geom.getTextureCoordinates(0, 0), rows(jgeom["textureCoordinates"], 2), atol=TOL, rtol=0
                )


@pytest.mark.parametrize("name", sorted(CASES))
def test_triangle_list_equals_java3d(name):
    """Expanded triangles (corner positions, normals, texture coordinates) in Java's order."""
    case = CASES[name]
    prim = build(case)
    for part in case["parts"]:
        shape = prim.getShape(part["part"])
        for k, jgeom in enumerate(part["geometries"]):
            geom = shape.getGeometry(k)
            ours, ours_tris = geom._expanded(), geom._triangles()
            java_tris = java_triangles(jgeom)
            assert ours_tris.shape == java_tris.shape
            np.testing.assert_allclose(
                ours["coords"][ours_tris], rows(jgeom["coordinates"], 3)[java_tris], atol=TOL, rtol=0
            )
            if jgeom["normals"] is not None:
                np.testing.assert_allclose(
                    ours["normals"][ours_tris], rows(jgeom["normals"], 3)[java_tris], atol=TOL, rtol=0
                )
            if jgeom["textureCoordinates"] is not None:
                np.testing.assert_allclose(
                    ours["texcoords"][0][ours_tris], rows(jgeom["textureCoordinates"], 2)[java_tris],
                    atol=TOL, rtol=0,
                )


@pytest.mark.parametrize("name", sorted(CASES))
def test_counts_flags_getters_and_appearance_equal_java3d(name):
    case = CASES[name]
    prim = build(case)
    again = build(case)  # same parameters: geometry from the cache
    assert prim.getPrimitiveFlags() == case["primitiveFlags"]
    assert (prim.getNumTriangles(), prim.getNumVertices()) == (case["numTriangles"], case["numVertices"])
    assert (again.getNumTriangles(), again.getNumVertices()) == (
        case["cachedNumTriangles"], case["cachedNumVertices"],
    )  # fmt: skip
    assert caps(prim) == case["caps"]
    if case["class"] == "Box":
        dims = [prim.getXdimension(), prim.getYdimension(), prim.getZdimension()]
        assert dims == list(map(jfloat, case["dims"]))
    else:
        assert prim.getRadius() == jfloat(case["radius"])
    if case["class"] in ("Cone", "Cylinder"):
        assert (prim.getHeight(), prim.getXdivisions(), prim.getYdivisions()) == (
            jfloat(case["height"]), case["xdivisions"], case["ydivisions"],
        )  # fmt: skip
    if case["class"] == "Sphere":
        assert prim.getDivisions() == case["divisions"]
    nparts = len(case["parts"])
    first = prim.getAppearance(0)
    assert all(prim.getAppearance(i) is first for i in range(nparts)) == case["appearanceSharedByParts"]
    jm, m = case["material"], first.getMaterial()
    for key, getter in (("ambient", m.getAmbientColor), ("emissive", m.getEmissiveColor),
                        ("diffuse", m.getDiffuseColor), ("specular", m.getSpecularColor)):  # fmt: skip
        c = getter()
        assert [c.x, c.y, c.z] == list(map(jfloat, jm[key]))
    assert m.getShininess() == jm["shininess"]
    assert m.getLightingEnable() == jm["lightingEnable"]
    assert (prim.getShape(nparts) is None) == case["shapeOutOfRange"]
    for part in case["parts"]:
        shape, shape2 = prim.getShape(part["part"]), again.getShape(part["part"])
        assert caps(shape) == part["shapeCaps"]
        shared = all(a is b for a, b in zip(shape.getAllGeometries(), shape2.getAllGeometries()))
        assert shared == part["geometrySharedWithSecond"]


@pytest.mark.parametrize("name", sorted(CASES))
def test_part_bounds_equal_java3d(name):
    case = CASES[name]
    prim = build(case)
    for part in case["parts"]:
        bounds = prim.getShape(part["part"]).getBounds()
        assert isinstance(bounds, BoundingBox)
        lo, hi = Point3d(), Point3d()
        bounds.getLower(lo)
        bounds.getUpper(hi)
        np.testing.assert_allclose([lo.x, lo.y, lo.z], part["bounds"]["lower"], atol=TOL)
        np.testing.assert_allclose([hi.x, hi.y, hi.z], part["bounds"]["upper"], atol=TOL)


def _sphere_of(bounds):
    center = Point3d()
    bounds.getCenter(center)
    return [center.x, center.y, center.z], bounds.getRadius()


@pytest.mark.parametrize("name", sorted(n for n in CASES if CASES[n]["class"] == "Sphere"))
def test_single_part_group_bounds_equal_java3d(name):
    bounds = build(CASES[name]).getBounds()
    assert isinstance(bounds, BoundingSphere)
    center, radius = _sphere_of(bounds)
    np.testing.assert_allclose(center, CASES[name]["bounds"]["center"], atol=TOL)
    assert radius == pytest.approx(CASES[name]["bounds"]["radius"], abs=TOL)


@pytest.mark.parametrize("name", ["box_default", "cone_div_8x3", "cyl_default"])
def test_multi_part_group_bounds_equal_java3d(name):
    center, radius = _sphere_of(build(CASES[name]).getBounds())
    np.testing.assert_allclose(center, CASES[name]["bounds"]["center"], atol=TOL)
    assert radius == pytest.approx(CASES[name]["bounds"]["radius"], abs=TOL)


@pytest.mark.parametrize("name", sorted(CASES))
def test_group_bounds_enclose_every_vertex(name):
    prim = build(CASES[name])
    center, radius = _sphere_of(prim.getBounds())
    for part in range(prim.numChildren()):
        for geom in prim.getShape(part).getAllGeometries():
            dist = np.linalg.norm(geom.getCoordinates(0) - center, axis=1)
            assert dist.max() <= radius + 1e-9


# -- the shared-geometry cache, against the facts read from Java3D -------------------------------
def same(a, b, part=0, k=0):
    return a.getShape(part).getGeometry(k) is b.getShape(part).getGeometry(k)


def test_cone_cap_and_cylinder_bottom_share_one_geometry():
    cone, cyl = Cone(1.0, 2.0), Cylinder(1.0, 2.0)
    shared = cone.getShape(Cone.CAP).getGeometry() is cyl.getShape(Cylinder.BOTTOM).getGeometry()
    assert shared == DATA["cache"]["coneCapIsCylinderBottom"] is True
    assert cyl.getNumVertices() == DATA["cache"]["cylinderAfterConeNumVertices"]
    assert cyl.getNumTriangles() == DATA["cache"]["cylinderAfterConeNumTriangles"]
    assert cone.getShape(Cone.BODY).getGeometry() is not cyl.getShape(Cylinder.TOP).getGeometry()


def test_sphere_cache_key_holds_divisions_as_given():
    s15, s16 = Sphere(1.0, N, 15), Sphere(1.0, N, 16)
    assert same(s15, s16) == DATA["cache"]["sphere15Is16"] is False
    assert s15.getNumTriangles() == DATA["cache"]["sphere15NumTriangles"] == s16.getNumTriangles()


def test_clear_geometry_cache():
    before = Sphere(1.0)
    assert same(before, Sphere(1.0))
    Primitive.clearGeometryCache()
    after = Sphere(1.0)
    assert same(before, after) == DATA["cache"]["clearedSphereShares"] is False
    assert same(after, Sphere(1.0))
    Box.clear_geometry_cache()  # static, reachable from every subclass
    assert not same(after, Sphere(1.0))


def test_geometry_not_shared():
    a, b = Box(1.0, 1.0, 1.0, N | NOSHARE, None), Box(1.0, 1.0, 1.0, N | NOSHARE, None)
    assert not any(same(a, b, part) for part in range(6))
    assert same(a, b) == DATA["cache"]["notSharedBoxesShare"]
    plain = Box(1.0, 1.0, 1.0, N, None)  # nothing was cached by the NOT_SHARED boxes
    assert plain.getNumVertices() == DATA["cache"]["plainBoxAfterNotSharedNumVertices"] == 4
    assert not same(a, plain)


def test_sharing_needs_identical_parameters():
    box = Box(1.0, 1.0, 1.0, N, None)
    assert same(box, Box()) and same(box, Box(1.0, 1.0, 1.0, None))
    assert same(box, Box(1.0, 1.0, 1.0 + 1e-9, N, None))  # the same float32
    assert same(box, Box(1.0, 1.0, 1.0, N | MODIFY, None)) == DATA["cache"]["differentFlagsShare"]
    assert same(box, Box(1.0, 1.0, 2.0, N, None)) == DATA["cache"]["differentDimsShare"]
    distinct = box.getShape(0).getGeometry() is not box.getShape(1).getGeometry()
    assert distinct == DATA["cache"]["boxFacesDistinct"]
    cone = Cone(0.5, 1.0, N, 8, 3, None)
    again = Cone(0.5, 1.0, N, 8, 3, None)
    assert same(cone, again, Cone.BODY, 0) and same(cone, again, Cone.BODY, 1) and same(cone, again, Cone.CAP)
    assert not same(cone, Cone(0.5, 1.0, N, 8, 2, None))


def test_cached_geometry_counts_like_java():
    # Java assigns (not adds) the counts of a freshly built Box face / Sphere, and adds cached ones.
    assert (Box().getNumTriangles(), Box().getNumTriangles()) == (2, 12)
    Primitive.clear_geometry_cache()
    assert (Box().getNumVertices(), Box().getNumVertices()) == (4, 24)
    assert Cone().getNumTriangles() == Cone().getNumTriangles() == 30


def test_cache_key_is_javas_string():
    assert cache_key(8, 1.0, 1.0, 1.0, 0, 0, 1) == "81.01.01.0001"
    assert cache_key(1, 0.4, 0.0, 0.0, 16, 0, 1) == "10.40.00.01601"
    pairs = [(1.0, "1.0"), (0.4, "0.4"), (100.0, "100.0"), (0.001, "0.001"), (1e-4, "1.0E-4"),
             (1.5e7, "1.5E7"), (-2.5, "-2.5"), (-0.0, "-0.0"), (0.1, "0.1"),
             (1 / 3, "0.33333334")]  # fmt: skip
    for value, text in pairs:
        assert java_float_string(value) == text


# -- the scenes of the reference images ----------------------------------------------------------------
def test_reference_scene_counts():
    lit = Sphere(0.4, N, None)
    assert (lit.getDivisions(), lit.getNumTriangles()) == (16, 128)
    tex = Sphere(0.4, T, 50)
    assert tex.getDivisions() == 50 and rounded_divisions(50) == 52 and tex.getNumTriangles() == 1352
    geom = tex.getShape().getGeometry()
    assert isinstance(geom, TriangleStripArray) and geom.getNumStrips() == 8 * 13
    cone = Cone(0.3, 0.6, N, None)
    assert (cone.getXdivisions(), cone.getYdivisions(), cone.getNumTriangles()) == (15, 1, 30)


@pytest.mark.parametrize(
    "divisions, n", [(-5, 4), (0, 4), (3, 4), (4, 4), (5, 8), (15, 16), (16, 16), (50, 52)]
)
def test_sphere_divisions_round_up_to_multiple_of_4(divisions, n):
    sphere = Sphere(1.0, N, divisions)
    assert sphere.getDivisions() == divisions  # as given, like Java
    assert sphere.getNumTriangles() == 8 * (n // 4) ** 2
    assert sphere.getNumVertices() == 8 * (n // 4) * (n // 4 + 2)


# -- flags -> capability bits --------------------------------------------------------------------
def test_primitive_group_capabilities():
    box = Box()
    assert box.getCapability(Node.ENABLE_PICK_REPORTING)
    assert box.getCapability(Group.ALLOW_CHILDREN_READ)
    assert isinstance(box, Group)


@pytest.mark.parametrize("cls, args", [(Box, (1.0, 1.0, 1.0)), (Cone, (1.0, 2.0)), (Cylinder, (1.0, 2.0))])
def test_appearance_modify_and_picking_flags(cls, args):
    plain = cls(*args, N, None)
    modify = cls(*args, N | MODIFY, None)
    pick = cls(*args, N | PICK | NOSHARE, None)
    for part in range(plain.numChildren()):
        assert not plain.getShape(part).getCapability(Shape3D.ALLOW_APPEARANCE_WRITE)
        assert modify.getShape(part).getCapability(Shape3D.ALLOW_APPEARANCE_READ)
        assert modify.getShape(part).getCapability(Shape3D.ALLOW_APPEARANCE_WRITE)
        assert pick.getShape(part).getCapability(Shape3D.ALLOW_GEOMETRY_READ)
        geom = pick.getShape(part).getGeometry()
        for bit in (Geometry.ALLOW_INTERSECT, GeometryArray.ALLOW_FORMAT_READ, GeometryArray.ALLOW_COUNT_READ,
                    GeometryArray.ALLOW_COORDINATE_READ):  # fmt: skip
            assert geom.getCapability(bit)


def test_appearance_modify_lets_a_live_primitive_change_appearance(make_live):
    modifiable = Sphere(1.0, N | MODIFY, None)
    fixed = Sphere(1.0, N, None)
    make_live(modifiable)
    make_live(fixed)
    new = Appearance()
    modifiable.setAppearance(new)
    assert modifiable.getAppearance() is new
    with pytest.raises(CapabilityNotSetException):
        fixed.setAppearance(new)


# -- appearance -------------------------------------------------------------------------------------
def test_default_appearance_is_lit_grey():
    cyl = Cylinder()
    appearance = cyl.getAppearance()
    parts = (Cylinder.BODY, Cylinder.TOP, Cylinder.BOTTOM)
    assert all(cyl.getAppearance(part) is appearance for part in parts)
    m = appearance.getMaterial()
    f32 = lambda v: float(np.float32(v))  # noqa: E731  (Color3f stores floats)
    assert tuple(m.getAmbientColor()) == (f32(0.1),) * 3
    assert tuple(m.getEmissiveColor()) == (0.0, 0.0, 0.0)
    assert tuple(m.getDiffuseColor()) == (f32(0.6),) * 3
    assert tuple(m.getSpecularColor()) == (1.0, 1.0, 1.0)
    assert m.getShininess() == 100.0 and m.getLightingEnable()
    assert Cylinder().getAppearance() is not appearance  # a new one per primitive


def test_given_appearance_goes_on_every_part():
    app = Appearance()
    cone = Cone(1.0, 2.0, N | MODIFY, app)
    assert cone.getAppearance(Cone.BODY) is app and cone.getAppearance(Cone.CAP) is app
    assert cone.getAppearance() is app
    assert cone.getAppearance(5) is None and cone.getAppearance(-1) is None
    assert DATA["cache"]["customAppearanceKept"] and DATA["cache"]["getAppearanceBadPartIsNull"]


def test_set_appearance_per_part_all_parts_and_default():
    box = Box()
    red, blue = Appearance(), Appearance(material=Material())
    box.setAppearance(Box.TOP, red)
    assert box.getAppearance(Box.TOP) is red
    assert all(box.getAppearance(p) is not red for p in range(6) if p != Box.TOP)
    box.setAppearance(blue)
    assert all(box.getAppearance(p) is blue for p in range(6))
    box.setAppearance()
    default = box.getAppearance(Box.FRONT)
    assert default is not blue and default.getMaterial().getShininess() == 100.0
    assert all(box.getAppearance(p) is default for p in range(6))
    box.setAppearance(None)  # like Java: null really clears it
    assert all(box.getAppearance(p) is None for p in range(6))
    box.set_appearance(Box.BOTTOM, red)
    assert box.get_shape(Box.BOTTOM).get_appearance() is red


def test_set_appearance_errors_name_the_primitive():
    sphere = Sphere()
    with pytest.raises(TypeError, match="Sphere.setAppearance"):
        sphere.setAppearance("red")
    with pytest.raises(IllegalArgumentException, match="no part 3"):
        sphere.setAppearance(3, Appearance())
    with pytest.raises(TypeError, match="Sphere"):
        sphere.setAppearance(0, Appearance(), 1)


# -- parts ------------------------------------------------------------------------------------------
def test_part_constants_are_javas():
    parts = DATA["parts"]
    assert [Box.FRONT, Box.BACK, Box.RIGHT, Box.LEFT, Box.TOP, Box.BOTTOM] == parts["Box"]
    assert [Cone.BODY, Cone.CAP] == parts["Cone"]
    assert [Cylinder.BODY, Cylinder.TOP, Cylinder.BOTTOM] == parts["Cylinder"]
    assert [Sphere.BODY] == parts["Sphere"]
    flags = DATA["flags"]
    for name, value in flags.items():
        assert getattr(Primitive, name) == value
        assert getattr(scenegraph.Sphere, name) == value


def test_get_shape():
    cyl = Cylinder()
    assert [cyl.getShape(p) for p in range(3)] == list(cyl.getAllChildren())
    assert cyl.getShape(3) is None and cyl.getShape(-1) is None
    sphere = Sphere()
    assert sphere.getShape() is sphere.getShape(Sphere.BODY) is sphere.getChild(0)
    assert sphere.getShape(1) is None
    with pytest.raises(TypeError):
        sphere.getShape("body")
    cone = Cone(1.0, 2.0, N, 6, 3, None)
    body = cone.getShape(Cone.BODY)
    assert [type(g) for g in body.getAllGeometries()] == [TriangleFanArray, TriangleStripArray]


def test_normals_and_winding_outward_and_inward():
    """Java3D's orientation: normals follow GENERATE_NORMALS_INWARD; so does the winding, except on a Box.

    (A Box only negates its normals: its faces stay counter-clockwise seen
    from outside, so with back-face culling an inward Box is still seen from
    outside, lit from behind.)
    """
    for flags in (N, N | IN):
        inward = bool(flags & IN)
        for prim in (Box(0.5, 1.0, 2.0, flags, None), Cone(1.0, 2.0, flags, 9, 3, None),
                     Cylinder(1.0, 2.0, flags, 9, 1, None), Sphere(1.0, flags, 12)):  # fmt: skip
            for part in range(prim.numChildren()):
                for geom in prim.getShape(part).getAllGeometries():
                    data, tris = geom._expanded(), geom._triangles()
                    p = data["coords"][tris]
                    face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
                    keep = np.linalg.norm(face, axis=1) > 1e-9
                    out = p.mean(axis=1)[keep]  # from the centre (origin) to the triangle
                    normals = data["normals"][tris].mean(axis=1)[keep]
                    where = (type(prim).__name__, part, inward)
                    normal_sign = -1.0 if inward else 1.0
                    winding_sign = -1.0 if inward and not isinstance(prim, Box) else 1.0
                    assert (np.einsum("ij,ij->i", normals, out) * normal_sign > 0).all(), where
                    assert (np.einsum("ij,ij->i", face[keep], out) * winding_sign > 0).all(), where


# -- constructors and bad arguments -------------------------------------------------------------------
def test_keyword_arguments():
    box = Box(xdim=0.5, ydim=0.25, zdim=0.125, primflags=N | T)
    assert (box.getXdimension(), box.get_y_dimension(), box.z_dimension) == (0.5, 0.25, 0.125)
    assert box.getPrimitiveFlags() == N | T
    sphere = Sphere(0.5, divisions=8)
    assert sphere.getNumTriangles() == 32 and sphere.getPrimitiveFlags() == N
    cone = Cone(radius=2.0, height=1.0, ydivision=2)
    assert (cone.radius, cone.height, cone.xdivisions, cone.ydivisions) == (2.0, 1.0, 15, 2)
    cyl = Cylinder(1.0, 2.0, appearance=None, xdivision=7)
    assert cyl.getXdivisions() == 7


def test_java_float_parameters():
    sphere = Sphere(0.4)
    assert sphere.getRadius() == float(np.float32(0.4))  # a Java float, like getRadius() in Java
    assert Box(0.1, 0.2, 0.3, None).get_xdimension() == float(np.float32(0.1))


def test_sphere_three_argument_overloads():
    app = Appearance()
    with_app = Sphere(1.0, N | T, app)
    assert with_app.getAppearance() is app and with_app.getDivisions() == 16
    with_div = Sphere(1.0, N | T, 8)
    assert with_div.getDivisions() == 8 and with_div.getAppearance().getMaterial() is not None
    assert Sphere(1.0, N, None).getDivisions() == 16


@pytest.mark.parametrize(
    "make, exc, match",
    [
        (lambda: Sphere(-1.0), IllegalArgumentException, "Sphere: radius"),
        (lambda: Sphere(float("nan")), IllegalArgumentException, "Sphere: radius"),
        (lambda: Sphere("1"), TypeError, "Sphere: radius"),
        (lambda: Sphere(1.0, N, 2.5), TypeError, "Sphere"),
        (lambda: Sphere(1.0, N, 16, "app"), TypeError, "Sphere: appearance"),
        (lambda: Sphere(1.0, True, None), TypeError, "Sphere: primflags"),
        (lambda: Box(-1.0, 1.0, 1.0, None), IllegalArgumentException, "Box: xdim"),
        (lambda: Box(1.0, 1.0, float("inf"), None), IllegalArgumentException, "Box: zdim"),
        (lambda: Box(1.0, 1.0, 1.0, N), TypeError, "Box: appearance"),
        (lambda: Box(1.0, 1.0), TypeError, "Box"),
        (lambda: Box(1.0, 1.0, 1.0, N, None, 0), IllegalArgumentException, "Box: num_tex_unit"),
        (lambda: Cone(1.0, 0.0), IllegalArgumentException, "Cone: height"),
        (lambda: Cone(-0.5, 1.0), IllegalArgumentException, "Cone: radius"),
        (lambda: Cone(1.0, 2.0, N, 0, 1, None), IllegalArgumentException, "Cone: xdivision"),
        (lambda: Cone(1.0, 2.0, N, 5, 0, None), IllegalArgumentException, "Cone: ydivision"),
        (lambda: Cone(1.0, 2.0, N, 5, None), TypeError, "Cone"),
        (lambda: Cylinder(1.0, -2.0), IllegalArgumentException, "Cylinder: height"),
        (lambda: Cylinder(1.0, 2.0, N, 15, 0, None), IllegalArgumentException, "Cylinder: ydivision"),
        (lambda: Cylinder(1.0, 2.0, N, 15, 1, Material()), TypeError, "Cylinder: appearance"),
        (lambda: Cylinder(1.0, 2.0, colour=None), TypeError, "unexpected keyword"),
        (lambda: Cylinder(1.0, 2.0, radius=3.0), TypeError, "multiple values"),
        (lambda: Primitive(), TypeError, "abstract"),
    ],
)
def test_bad_arguments(make, exc, match):
    with pytest.raises(exc, match=match):
        make()


def test_degenerate_but_legal_java_arguments():
    # Java builds these; so do we.
    assert Cylinder(0.0, 0.0).getNumTriangles() == 60
    assert Cone(0.0, 1.0).getNumTriangles() == 30
    assert Cone(1.0, 2.0, N, 1, 1, None).getNumVertices() == 6
    assert Box(0.0, 1.0, 1.0, None).getShape(Box.LEFT).getGeometry().getVertexCount() == 4


def test_deprecated_setters_have_no_effect():
    cone = Cone()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        cone.setNumTriangles(5)
        cone.setNumVertices(5)
        cone.setPrimitiveFlags(0)
    assert len(caught) == 3 and all("has no effect" in str(w.message) for w in caught)
    assert (cone.getNumTriangles(), cone.getNumVertices(), cone.getPrimitiveFlags()) == (30, 34, N)


# -- integration ------------------------------------------------------------------------------------------
def test_exported_everywhere_with_both_spellings():
    for name in ("Primitive", "Box", "Cone", "Cylinder", "Sphere"):
        assert name in scenegraph.__all__
        assert getattr(scenegraph, name) is getattr(scenegraph.primitives, name)
        assert name in scenegraph.primitives.__all__
    pairs = [("get_num_triangles", "getNumTriangles"), ("get_primitive_flags", "getPrimitiveFlags"),
             ("get_shape", "getShape"), ("set_appearance", "setAppearance"),
             ("clear_geometry_cache", "clearGeometryCache")]  # fmt: skip
    for snake, camel in pairs:
        assert hasattr(Primitive, snake) and hasattr(Primitive, camel)
    assert hasattr(Box, "getXdimension") and hasattr(Box, "getXDimension")
    assert hasattr(Cone, "getYdivisions") and hasattr(Sphere, "getDivisions")


def test_primitives_go_live_and_compile(locale):
    root = BranchGroup()
    for prim in (Box(), Cone(), Cylinder(), Sphere()):
        root.addChild(prim)
    root.compile()
    locale.addBranchGraph(root)
    assert all(child.isLive() for child in root.getAllChildren())
    from scenegraph.render.extract import SceneExtractor

    compiler = SceneExtractor(locale.getVirtualUniverse())
    compiler.sync()
    assert len(compiler.items) == 6 + 2 + 3 + 1  # one draw item per part
