"""Geometry picking of Text3D shapes (Java3D ``Text3DRetained.intersect``): hits on the glyphs' faces,
misses between glyphs even inside the Text3D's bounds."""

import pytest
from fontTools.ttLib import TTFont

from scenegraph import (
    BranchGroup, CapabilityNotSetException, Geometry, Locale, PickInfo, PickRay, PickTool, Point3d, Shape3D,
    Transform3D, TransformGroup, Vector3d, VirtualUniverse,
)
from scenegraph.components.font3d import Font3D
from scenegraph.components.font_extrusion import FontExtrusion
from scenegraph.components.text3d import Text3D
from scenegraph.utils.geometry import Font

SIZE = 10
TTF = TTFont(str(Font("SansSerif", Font.PLAIN, SIZE).get_font_file()))
SCALE = SIZE / TTF["head"].unitsPerEm
GLYPH = TTF["glyf"][TTF.getBestCmap()[ord("I")]]
X0, Y0, X1, Y1 = (v * SCALE for v in (GLYPH.xMin, GLYPH.yMin, GLYPH.xMax, GLYPH.yMax))
ADVANCE = TTF["hmtx"][TTF.getBestCmap()[ord("I")]][0] * SCALE
DEPTH = 0.2  # FontExtrusion's default length
DOWN = Vector3d(0, 0, -1)
FLAGS = PickInfo.NODE | PickInfo.CLOSEST_INTERSECTION_POINT | PickInfo.CLOSEST_DISTANCE


def scene(z=-1.0, intersect=True):
    """Text3D "II" under a TransformGroup moving it to z, live in a Locale."""
    text = Text3D(Font3D(Font("SansSerif", Font.PLAIN, SIZE), FontExtrusion()), "II")
    if intersect:
        text.setCapability(Geometry.ALLOW_INTERSECT)
    else:
        text.clearCapability(Geometry.ALLOW_INTERSECT)
    text.setCapability(Text3D.ALLOW_STRING_WRITE)
    shape = Shape3D(text)
    shape.setCapability(Shape3D.ALLOW_GEOMETRY_READ)
    t = Transform3D()
    t.setTranslation(Vector3d(0, 0, z))
    root, tg = BranchGroup(), TransformGroup(t)
    tg.addChild(shape)
    root.addChild(tg)
    Locale(VirtualUniverse()).addBranchGraph(root)
    return root, shape, text


def ray_at(x):
    return PickRay(Point3d(x, (Y0 + Y1) / 2, 5.0), DOWN)


def test_a_ray_through_a_glyph_hits_its_front_face():
    root, shape, _ = scene()
    for x in ((X0 + X1) / 2, ADVANCE + (X0 + X1) / 2):  # each I's middle
        info = root.pickClosest(PickInfo.PICK_GEOMETRY, FLAGS, ray_at(x))
        assert info is not None and info.getNode() is shape
        assert info.getClosestDistance() == pytest.approx(5.0 - (-1.0 + DEPTH), abs=1e-6)
        p = info.getClosestIntersectionPoint()  # in the shape's local coordinates
        assert (p.x, p.y, p.z) == pytest.approx((x, (Y0 + Y1) / 2, DEPTH), abs=1e-6)


def test_between_the_glyphs_only_the_bounds_are_hit():
    root, shape, _ = scene()
    gap = ray_at((X1 + ADVANCE + X0) / 2)  # between the two I's: inside the Text3D's bounds
    assert root.pickAll(PickInfo.PICK_BOUNDS, PickInfo.NODE, gap)[0].getNode() is shape
    assert root.pickAll(PickInfo.PICK_GEOMETRY, PickInfo.NODE, gap) is None
    assert root.pickAny(PickInfo.PICK_GEOMETRY, PickInfo.NODE, gap) is None
    tool = PickTool(root)
    tool.setMode(PickTool.GEOMETRY)
    tool.setShape(gap, Point3d(0, 0, 5))
    assert tool.pickAll() is None
    tool.setShape(ray_at((X0 + X1) / 2), Point3d(0, 0, 5))
    assert tool.pickClosest().getObject() is shape


def test_a_changed_string_is_picked_as_drawn():
    root, _, text = scene()
    second = ray_at(ADVANCE + (X0 + X1) / 2)
    assert root.pickAll(PickInfo.PICK_GEOMETRY, PickInfo.NODE, second) is not None
    text.setString("I")
    assert root.pickAll(PickInfo.PICK_GEOMETRY, PickInfo.NODE, second) is None
    assert root.pickAll(PickInfo.PICK_GEOMETRY, PickInfo.NODE, ray_at(_h_middle())) is None  # right of the I
    text.setString("H")  # the H's crossbar fills the middle of its glyph box
    assert root.pickAll(PickInfo.PICK_GEOMETRY, PickInfo.NODE, ray_at(_h_middle())) is not None


def _h_middle():
    glyph = TTF["glyf"][TTF.getBestCmap()[ord("H")]]
    return (glyph.xMin + glyph.xMax) / 2 * SCALE


def test_text3d_needs_allow_intersect():
    root, _, _ = scene(intersect=False)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_INTERSECT"):
        root.pickAll(PickInfo.PICK_GEOMETRY, PickInfo.NODE, ray_at((X0 + X1) / 2))
