"""Scenes for the picking tests: triangles at known places, no window."""

import pytest

from scenegraph import (
    BranchGroup, GeometryArray, Locale, Shape3D, Transform3D, TransformGroup, TriangleArray, Vector3d,
    VirtualUniverse,
)

FORMAT = GeometryArray.COORDINATES | GeometryArray.NORMALS | GeometryArray.COLOR_3 | GeometryArray.TEXTURE_COORDINATE_2


def triangle():
    """A triangle (-1,-1,0), (1,-1,0), (0,1,0) with normals, colours and texture coordinates per vertex."""
    ta = TriangleArray(3, FORMAT)
    ta.setCoordinates(0, [-1, -1, 0, 1, -1, 0, 0, 1, 0])
    ta.setNormals(0, [1, 0, 0, 0, 1, 0, 0, 0, 1])
    ta.setColors(0, [1, 0, 0, 0, 1, 0, 0, 0, 1])
    ta.setTextureCoordinates(0, 0, [0, 0, 1, 0, 0.5, 1])
    return ta


def at_z(z, node):
    tg = TransformGroup()
    t = Transform3D()
    t.setTranslation(Vector3d(0, 0, z))
    tg.setTransform(t)
    tg.addChild(node)
    return tg


@pytest.fixture
def scene():
    """Locale <- root BG <- {TG z=-10 <- far, TG z=-5 <- near}; returns a namespace of the parts."""

    class Scene:
        pass

    s = Scene()
    s.universe = VirtualUniverse()
    s.locale = Locale(s.universe)
    s.root = BranchGroup()
    s.far, s.near = Shape3D(triangle()), Shape3D(triangle())
    s.far.setName("far")
    s.near.setName("near")
    s.tg_far, s.tg_near = at_z(-10, s.far), at_z(-5, s.near)
    s.root.addChild(s.tg_far)
    s.root.addChild(s.tg_near)
    return s
