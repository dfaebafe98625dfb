"""Text3D, Font3D and FontExtrusion (Java3D ``Text3D.java``, ``Text3DRetained.java``, ``Font3D.java``,
``FontExtrusion.java``): glyph geometry from the bundled font, layout, extrusion, normals, API, drawing."""

from collections import Counter

import numpy as np
import pytest
from fontTools.pens.boundsPen import BoundsPen
from fontTools.ttLib import TTFont
from PIL import Image, ImageDraw, ImageFilter

from scenegraph import (
    Appearance, Background, BoundingBox, BoundingSphere, BranchGroup, CapabilityNotSetException, Color3f,
    DirectionalLight, IllegalArgumentException, Material, Point3d, Point3f, Shape3D, Vector3f, snapshot,
)
from scenegraph.components._glyph_outline import flatten
from scenegraph.components.font3d import Font3D
from scenegraph.components.font_extrusion import FontExtrusion
from scenegraph.components.geometry_array import GeometryArray, TriangleArray
from scenegraph.components.text3d import Text3D
from scenegraph.utils.geometry import Font

SIZE = 10
TTF = TTFont(str(Font("SansSerif", Font.PLAIN, SIZE).get_font_file()))
SCALE = SIZE / TTF["head"].unitsPerEm


def glyf_bounds(char):
    """fontTools' glyf bounds of ``char``, scaled to SIZE points (xmin, ymin, xmax, ymax)."""
    glyph = TTF["glyf"][TTF.getBestCmap()[ord(char)]]
    return np.array([glyph.xMin, glyph.yMin, glyph.xMax, glyph.yMax]) * SCALE


def advance(char):
    return TTF["hmtx"][TTF.getBestCmap()[ord(char)]][0] * SCALE


def tight_height(char):
    pen = BoundsPen(TTF.getGlyphSet())
    TTF.getGlyphSet()[TTF.getBestCmap()[ord(char)]].draw(pen)
    return (pen.bounds[3] - pen.bounds[1]) * SCALE


def font3d(extrusion="default", size=SIZE, style=Font.PLAIN, tolerance=None):
    ext = FontExtrusion() if extrusion == "default" else extrusion
    font = Font("SansSerif", style, size)
    return Font3D(font, ext) if tolerance is None else Font3D(font, tolerance, ext)


def mesh(text3d):
    arrays = text3d.render_arrays()["arrays"]
    return arrays["coords"], arrays["normals"]


# -- glyph geometry ----------------------------------------------------------------------------------
@pytest.mark.parametrize("char", ["I", "L", "O", "g", "%", "B"])
def test_glyph_outline_bounds_are_the_fonts_glyf_bounds_at_the_size(char):
    coords, _ = mesh(Text3D(font3d(), char))
    lo, hi = coords.min(axis=0), coords.max(axis=0)
    x0, y0, x1, y1 = glyf_bounds(char)
    # flattened curves lie inside the control-point box, within the tolerance of the tight box
    assert lo[0] >= x0 - 1e-4 and lo[1] >= y0 - 1e-4 and hi[0] <= x1 + 1e-4 and hi[1] <= y1 + 1e-4
    np.testing.assert_allclose([lo[0], lo[1], hi[0], hi[1]], [x0, y0, x1, y1], atol=0.02)
    assert (lo[2], hi[2]) == (0.0, pytest.approx(0.2))


def test_a_string_is_its_glyphs_side_by_side_at_their_advances():
    coords, _ = mesh(Text3D(font3d(), "IL"))
    x_i, x_l = glyf_bounds("I"), glyf_bounds("L")
    np.testing.assert_allclose(coords[:, 0].min(), x_i[0], atol=1e-4)
    np.testing.assert_allclose(coords[:, 0].max(), advance("I") + x_l[2], atol=1e-4)


def test_descenders_go_below_the_baseline_and_the_glyph_is_upright():
    coords, _ = mesh(Text3D(font3d(), "g"))
    bottom, top = coords[:, 1].min(), coords[:, 1].max()
    assert bottom == pytest.approx(glyf_bounds("g")[1], abs=0.02) and bottom < -1.0
    assert top == pytest.approx(glyf_bounds("g")[3], abs=0.02) and top > 5.0


def test_extrusion_depth_is_the_font_extrusion_length():
    for ext, depth in ((FontExtrusion(), 0.2), (FontExtrusion([(0, 0), (1.5, 0)]), 1.5),
                       (FontExtrusion([(2.0, 0.0), (1.0, 0.3), (0.0, 0.0)]), 2.0)):
        coords, _ = mesh(Text3D(font3d(ext), "L"))
        assert coords[:, 2].min() == 0.0 and coords[:, 2].max() == pytest.approx(depth)
        assert ext.length == pytest.approx(depth)
    coords, normals = mesh(Text3D(font3d(None), "L"))
    assert (coords[:, 2] == 0).all() and (normals == (0, 0, 1)).all()


def test_face_normals_are_java3ds_the_z0_face_faces_minus_z_the_far_face_plus_z():
    coords, normals = mesh(Text3D(font3d(), "O"))
    tri, nrm = coords.reshape(-1, 3, 3), normals.reshape(-1, 3, 3)
    z0 = (tri[:, :, 2] == 0).all(axis=1)
    z1 = np.isclose(tri[:, :, 2], 0.2).all(axis=1)
    assert z0.sum() == z1.sum() > 0
    assert (nrm[z0] == (0, 0, -1)).all() and (nrm[z1] == (0, 0, 1)).all()
    facet = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert (facet[z0, 2] < 0).all() and (facet[z1, 2] > 0).all()  # wound counter-clockwise about the normal
    sides = ~(z0 | z1)
    assert np.abs(nrm[sides][:, :, 2]).max() < 1e-6  # side normals lie in the xy plane
    np.testing.assert_allclose(np.linalg.norm(nrm[sides], axis=2), 1, atol=1e-5)


def inside_face(points, faces):
    """Which 2D ``points`` lie inside one of the (k, 3, 2) triangles ``faces``."""
    a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
    cross = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]  # noqa: E731
    p = points[:, None, :]
    d1, d2, d3 = cross(b - a, p - a), cross(c - b, p - b), cross(a - c, p - c)
    return (((d1 > 0) & (d2 > 0) & (d3 > 0)) | ((d1 < 0) & (d2 < 0) & (d3 < 0))).any(axis=1)


@pytest.mark.parametrize("char", ["O", "B", "e"])
def test_side_normals_point_out_of_the_glyph(char):
    coords, normals = mesh(Text3D(font3d(), char))
    tri, nrm = coords.reshape(-1, 3, 3), normals.reshape(-1, 3, 3)
    front = tri[(nrm[:, :, 2] > 0.99).all(axis=1)][:, :, :2]
    sides = (np.abs(nrm[:, :, 2]) < 1e-6).all(axis=1)
    centroid = tri[sides].mean(axis=1)[:, :2]
    normal = nrm[sides].mean(axis=1)[:, :2]
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    assert sides.sum() > 20
    assert not inside_face(centroid + 0.01 * normal, front).any()  # just outside the wall: no glyph
    assert inside_face(centroid - 0.01 * normal, front).all()  # just inside: the glyph
    facet = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert (np.einsum("ijk,ik->ij", nrm, facet) > 0).all()  # every vertex normal on its triangle's front side


def edge_counts(coords):
    counts = Counter()
    for t in np.round(coords, 5).reshape(-1, 3, 3):
        p = [tuple(v) for v in t]
        for a, b in ((0, 1), (1, 2), (2, 0)):
            counts[frozenset((p[a], p[b]))] += 1
    return counts


@pytest.mark.parametrize("char", ["I", "L", "O", "8", "i"])
@pytest.mark.parametrize("shape", [None, [(0, 0), (0.1, 0.05), (0.3, 0)]])
def test_extruded_glyph_is_closed_every_edge_shared_by_two_triangles(char, shape):
    coords, _ = mesh(Text3D(font3d(FontExtrusion(shape)), char))
    counts = edge_counts(coords)
    assert counts and set(counts.values()) == {2}
    tri = coords.reshape(-1, 3, 3)
    volume = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6
    assert volume > 0  # consistently wound outward


def test_i_is_a_box_12_triangles_and_its_volume_is_area_times_depth():
    coords, normals = mesh(Text3D(font3d(), "I"))
    assert len(coords) == 36
    x0, y0, x1, y1 = glyf_bounds("I")
    tri = coords.reshape(-1, 3, 3)
    volume = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6
    assert volume == pytest.approx((x1 - x0) * (y1 - y0) * 0.2, rel=1e-5)
    sides = np.abs(normals[:, 2]) < 0.5
    assert {tuple(np.round(n, 6)) for n in normals[sides]} == {(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)}


def test_smaller_tolerance_gives_more_points():
    coarse = Text3D(font3d(tolerance=0.5), "O").render_arrays()["arrays"]["coords"]
    fine = Text3D(font3d(tolerance=0.001), "O").render_arrays()["arrays"]["coords"]
    assert len(fine) > 2 * len(coarse)


def test_flatten_follows_the_flatness():
    quad = [("move", [(0.0, 0.0)]), ("quad", [(5.0, 10.0), (10.0, 0.0)]), ("close", [])]
    for flatness in (1.0, 0.1, 0.01):
        (points,) = flatten(quad, flatness)
        t = np.linspace(0, 1, 2001)
        curve = np.column_stack([10 * t, 20 * t * (1 - t)])
        for a, b in zip(points[1:-1], points[2:]):  # each chord stays within the flatness of the curve
            seg = curve[(curve[:, 0] >= a[0]) & (curve[:, 0] <= b[0])]
            u, w = b - a, seg - a
            d = np.abs(u[0] * w[:, 1] - u[1] * w[:, 0]) / np.linalg.norm(u)
            assert d.max() <= flatness + 1e-6


def test_a_space_has_no_geometry_but_advances():
    coords, _ = mesh(Text3D(font3d(), " "))
    assert len(coords) == 0
    coords, _ = mesh(Text3D(font3d(), " I"))
    assert coords[:, 0].min() == pytest.approx(advance(" ") + glyf_bounds("I")[0], abs=1e-4)


# -- layout: position, path, alignment, spacing -------------------------------------------------------
def box(t):
    b = t.getBoundingBox(BoundingBox())
    return np.array(b.getLower()), np.array(b.getUpper())


def test_bounding_box_is_java3ds_from_the_position_advances_and_visual_heights():
    t = Text3D(font3d(), "IL", Point3f(1, 2, 3))
    lower, upper = box(t)
    np.testing.assert_allclose(lower, [1, 2, 0], atol=1e-6)
    height = max(tight_height("I"), tight_height("L"))
    np.testing.assert_allclose(upper, [1 + advance("I") + advance("L"), 2 + height, 0.2], atol=1e-5)
    coords, _ = mesh(t)
    assert coords[:, 2].min() == pytest.approx(3.0)  # the glyphs are at position.z, the box is not (Java)


@pytest.mark.parametrize("alignment, shift", [(Text3D.ALIGN_FIRST, 0.0), (Text3D.ALIGN_CENTER, 0.5),
                                              (Text3D.ALIGN_LAST, 1.0)])
def test_alignment_moves_the_string_back_along_the_path(alignment, shift):
    first = Text3D(font3d(), "LIL")
    t = Text3D(font3d(), "LIL", Point3f(0, 0, 0), alignment, Text3D.PATH_RIGHT)
    width = advance("L") * 2 + advance("I")
    np.testing.assert_allclose(mesh(t)[0], mesh(first)[0] - [shift * width, 0, 0], atol=1e-5)
    lower, upper = box(t)
    assert lower[0] == pytest.approx(-shift * width) and upper[0] == pytest.approx((1 - shift) * width)


def test_path_left_places_each_next_glyph_left_by_its_own_advance():
    t = Text3D(font3d(), "IL", Point3f(0, 0, 0), Text3D.ALIGN_FIRST, Text3D.PATH_LEFT)
    coords, _ = mesh(t)
    n_i = len(mesh(Text3D(font3d(), "I"))[0])
    np.testing.assert_allclose(coords[:n_i, 0].min(), glyf_bounds("I")[0], atol=1e-5)
    np.testing.assert_allclose(coords[n_i:, 0].min(), -advance("L") + glyf_bounds("L")[0], atol=1e-5)
    lower, upper = box(t)
    assert lower[0] == pytest.approx(-advance("L"))
    assert upper[0] == pytest.approx(glyf_bounds("I")[2] - glyf_bounds("I")[0])


def test_path_up_and_down_stack_by_visual_heights():
    up = Text3D(font3d(), "LI", Point3f(0, 0, 0), Text3D.ALIGN_FIRST, Text3D.PATH_UP)
    n_l = len(mesh(Text3D(font3d(), "L"))[0])
    coords, _ = mesh(up)
    assert coords[n_l:, 1].min() == pytest.approx(tight_height("L") + glyf_bounds("I")[1], abs=1e-5)
    down = Text3D(font3d(), "LI", Point3f(0, 0, 0), Text3D.ALIGN_FIRST, Text3D.PATH_DOWN)
    coords, _ = mesh(down)
    assert coords[n_l:, 1].min() == pytest.approx(-tight_height("I") + glyf_bounds("I")[1], abs=1e-5)
    centered = Text3D(font3d(), "LI", Point3f(0, 0, 0), Text3D.ALIGN_CENTER, Text3D.PATH_UP)
    lower, upper = box(centered)
    assert lower[1] == pytest.approx(-upper[1]) and upper[1] == pytest.approx(
        (tight_height("L") + tight_height("I")) / 2)


def test_character_spacing_adds_along_x():
    t = Text3D(font3d(), "II")
    plain = mesh(t)[0][:, 0].max()
    t.setCharacterSpacing(2.5)
    assert t.getCharacterSpacing() == 2.5
    assert mesh(t)[0][:, 0].max() == pytest.approx(plain + 2.5)
    assert box(t)[1][0] == pytest.approx(2 * advance("I") + 5.0)


def test_set_string_and_position_update_geometry_bounds_and_revision():
    t = Text3D(font3d(), "I")
    shape = Shape3D(t)
    before, rev = len(mesh(t)[0]), t.revision
    t.setString("LL")
    assert t.getString() == "LL" and t.revision > rev
    assert len(mesh(t)[0]) == 2 * len(mesh(Text3D(font3d(), "L"))[0])
    t.setPosition(Point3f(5, 0, 0))
    assert mesh(t)[0][:, 0].min() == pytest.approx(5 + glyf_bounds("L")[0], abs=1e-5)
    p = Point3f()
    assert t.getPosition(p) is p and tuple(p) == (5.0, 0.0, 0.0)
    shape_box = BoundingBox(shape.getBounds())
    assert shape_box.getLower()[0] == pytest.approx(5.0)
    t.setString(None)
    assert len(mesh(t)[0]) == 0 and before > 0


def test_defaults_and_constants_are_java3ds():
    t = Text3D()
    assert (t.getFont3D(), t.getString(), tuple(t.getPosition())) == (None, None, (0.0, 0.0, 0.0))
    assert (t.getAlignment(), t.getPath()) == (Text3D.ALIGN_FIRST, Text3D.PATH_RIGHT)
    assert t.getCharacterSpacing() == 0.0
    assert (Text3D.ALIGN_CENTER, Text3D.ALIGN_FIRST, Text3D.ALIGN_LAST) == (0, 1, 2)
    assert (Text3D.PATH_LEFT, Text3D.PATH_RIGHT, Text3D.PATH_UP, Text3D.PATH_DOWN) == (0, 1, 2, 3)
    bits = [Text3D.ALLOW_FONT3D_READ, Text3D.ALLOW_CHARACTER_SPACING_WRITE, Text3D.ALLOW_BOUNDING_BOX_READ]
    assert bits == [0, 11, 12]
    assert len(mesh(t)[0]) == 0
    f3 = font3d()
    assert f3.getTessellationTolerance() == 0.01 and f3.getFontExtrusion().getExtrusionShape() is None
    assert FontExtrusion().getTessellationTolerance() == 0.01 and FontExtrusion().length == pytest.approx(0.2)


# -- capabilities and errors ------------------------------------------------------------------------
def test_live_text3d_checks_its_capabilities():
    t = Text3D(font3d(), "I")
    root = BranchGroup()
    root.addChild(Shape3D(t))
    root.compile()
    assert t.getString() == "I" and t.getPath() == Text3D.PATH_RIGHT  # read bits are set by default
    with pytest.raises(CapabilityNotSetException, match="ALLOW_STRING_WRITE"):
        t.setString("L")
    for setter, arg in ((t.setPosition, Point3f()), (t.setAlignment, 0), (t.setPath, 0),
                        (t.setCharacterSpacing, 1.0), (t.setFont3D, None)):
        with pytest.raises(CapabilityNotSetException, match="Text3D"):
            setter(arg)
    t2 = Text3D(font3d(), "I")
    t2.setCapability(Text3D.ALLOW_STRING_WRITE)
    t2.clearCapability(Text3D.ALLOW_BOUNDING_BOX_READ)
    other = BranchGroup()
    other.addChild(Shape3D(t2))
    other.compile()
    t2.setString("L")
    with pytest.raises(CapabilityNotSetException, match="ALLOW_BOUNDING_BOX_READ"):
        t2.getBoundingBox(BoundingBox())


def test_bad_arguments_raise_naming_the_object():
    with pytest.raises(IllegalArgumentException, match="Text3D.*alignment must be"):
        Text3D(font3d(), "I", Point3f(), 7, Text3D.PATH_RIGHT)
    with pytest.raises(IllegalArgumentException, match="Text3D.*path must be"):
        Text3D().setPath(4)
    with pytest.raises(TypeError, match="Text3D.*Font3D"):
        Text3D("not a font")
    with pytest.raises(TypeError, match="setString"):
        Text3D().setString(12)
    with pytest.raises(TypeError, match="Font3D: font must be a Font"):
        Font3D("SansSerif", FontExtrusion())
    with pytest.raises(TypeError, match="extrudePath"):
        Font3D(Font("SansSerif", 0, 1), "deep")


def test_font_extrusion_shape_rules_are_java3ds():
    with pytest.raises(IllegalArgumentException, match="non-monotonic"):
        FontExtrusion([(0, 0), (1, 0.1), (0.5, 0)])
    with pytest.raises(IllegalArgumentException, match="x = 0.0f"):
        FontExtrusion([(0.5, 0), (1, 0.1)])
    reversed_shape = FontExtrusion([(1.0, 0.5), (0.0, 0.2)])  # decreasing: reversed, last y forced to 0
    np.testing.assert_allclose(reversed_shape.points, [[0.0, 0.2], [1.0, 0.0]], atol=1e-6)
    assert reversed_shape.length == pytest.approx(np.hypot(1.0, 0.2))
    assert reversed_shape.getExtrusionShape() == [(1.0, 0.5), (0.0, 0.2)]
    with pytest.raises(IllegalArgumentException, match="at least 2"):
        FontExtrusion([(0, 0)])


def test_font3d_glyph_geometry_and_bounding_box():
    f3 = font3d()
    ga = f3.getGlyphGeometry("L")
    assert isinstance(ga, TriangleArray)
    assert ga.getVertexFormat() == GeometryArray.COORDINATES | GeometryArray.NORMALS
    np.testing.assert_allclose(ga.coordinates, mesh(Text3D(f3, "L"))[0], atol=1e-6)
    code = TTF.getGlyphID(TTF.getBestCmap()[ord("L")])
    b = f3.getBoundingBox(code, BoundingBox())
    x0, y0, x1, y1 = glyf_bounds("L")
    np.testing.assert_allclose(b.getLower(), [x0, -y1, 0], atol=1e-5)  # Java2D's y-down metrics, as Java3D
    np.testing.assert_allclose(b.getUpper(), [x1, -y0, 0.2], atol=1e-5)


# -- drawing ----------------------------------------------------------------------------------------------
def lit_text_scene(text3d):
    root = BranchGroup()
    background = Background(Color3f(0, 0, 1))
    background.setApplicationBounds(BoundingSphere(Point3d(0, 0, 0), 100))
    root.addChild(background)
    light = DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1))
    light.setInfluencingBounds(BoundingSphere(Point3d(0, 0, 0), 100))
    root.addChild(light)
    appearance = Appearance()
    black = Color3f(0, 0, 0)
    appearance.setMaterial(Material(black, black, Color3f(1, 1, 0), black, 1))
    root.addChild(Shape3D(text3d, appearance))
    return root


@pytest.mark.gl
def test_a_lit_text3d_is_drawn_where_its_front_outline_projects():
    # nominal view of a 256x256 canvas: z = 0 maps 1/128 m to 1 px, origin at pixel (128, 128); the eye is
    # at z = 1/tan(pi/8), so the front face (z = depth) is magnified by d / (d - depth)
    depth, eye = 0.05, 1 / np.tan(np.pi / 8)
    f3 = Font3D(Font("SansSerif", Font.BOLD, 1), FontExtrusion([(0, 0), (depth, 0)]))
    t = Text3D(f3, "L", Point3f(-0.3, -0.35, 0))
    image = np.asarray(snapshot(lit_text_scene(t))).astype(int)
    coords, normals = mesh(t)
    front = coords[normals[:, 2] > 0.99].reshape(-1, 3, 3)
    mask = Image.new("L", (256, 256), 0)
    draw = ImageDraw.Draw(mask)
    for tri in front:
        k = eye / (eye - tri[:, 2])
        draw.polygon([(128 + 128 * x * s, 128 - 128 * y * s) for (x, y, _), s in zip(tri, k)], fill=255)
    inside = np.asarray(mask.filter(ImageFilter.MinFilter(3))) == 255  # 1 px in from the outline's edge
    outside = np.asarray(mask.filter(ImageFilter.MaxFilter(3))) == 0  # 1 px out
    lit = (image[..., 0] > 200) & (image[..., 1] > 200) & (image[..., 2] < 60)  # lit head-on: yellow
    blue = (image == (0, 0, 255)).all(axis=2)
    assert inside.sum() > 2000
    assert lit[inside].mean() > 0.97
    assert blue[outside].mean() > 0.99  # nothing else is drawn: the side walls hide behind the front face

