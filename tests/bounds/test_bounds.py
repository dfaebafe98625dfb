"""Tests for scenegraph.bounds (Java3D Bounds, BoundingSphere, BoundingBox, BoundingPolytope).

Expected numbers are derived by hand from Java3D 1.6's algorithms (quoted in
the comments), not from the implementation under test.
"""

import copy
import math

import numpy as np
import pytest

from scenegraph.bounds._bounds import Bounds, BoundingBox, BoundingPolytope, BoundingSphere, _mat16
from scenegraph.exceptions import IllegalArgumentException
from scenegraph.math.vecmath import Point3d, Vector3d

INF = math.inf
SQ3 = math.sqrt(3.0)


# -- helpers -------------------------------------------------------------------


def xyz(p):
    return (p.x, p.y, p.z)


def sphere_data(s):
    return xyz(s.get_center()) + (s.get_radius(),)


def box_data(b):
    return xyz(b.get_lower()) + xyz(b.get_upper())


def approx(values, expected, tol=1e-12):
    assert len(values) == len(expected)
    for v, e in zip(values, expected):
        assert v == pytest.approx(e, abs=tol), (values, expected)


def translation(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scale(sx, sy, sz):
    return np.diag([sx, sy, sz, 1.0])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    m = np.eye(4)
    m[0, 0], m[0, 1], m[1, 0], m[1, 1] = c, -s, s, c
    return m


def planes_of(p):
    return [(q.x, q.y, q.z, q.w) if hasattr(q, "w") else tuple(q) for q in p.get_planes()]


CUBE_PLANES = [
    (1.0, 0.0, 0.0, -1.0),
    (-1.0, 0.0, 0.0, -1.0),
    (0.0, 1.0, 0.0, -1.0),
    (0.0, -1.0, 0.0, -1.0),
    (0.0, 0.0, 1.0, -1.0),
    (0.0, 0.0, -1.0, -1.0),
]

# x >= 0, y >= 0, z >= 0, x + y + z <= 1
TETRA_PLANES = [(-1.0, 0.0, 0.0, 0.0), (0.0, -1.0, 0.0, 0.0), (0.0, 0.0, -1.0, 0.0), (1.0, 1.0, 1.0, -1.0)]


# -- defaults and constructors -----------------------------------------------------


def test_bounds_is_abstract():
    with pytest.raises(TypeError):
        Bounds()


def test_sphere_default():
    s = BoundingSphere()
    assert sphere_data(s) == (0.0, 0.0, 0.0, 1.0)
    assert not s.is_empty()
    assert not s.isEmpty()
    assert isinstance(s.get_center(), Point3d)


def test_box_default():
    b = BoundingBox()
    assert box_data(b) == (-1.0, -1.0, -1.0, 1.0, 1.0, 1.0)
    assert not b.is_empty()


def test_polytope_default_is_unit_cube():
    p = BoundingPolytope()
    assert p.get_num_planes() == 6
    assert p.getNumPlanes() == 6
    assert planes_of(p) == CUBE_PLANES
    assert not p.is_empty()
    assert xyz(p.get_center()) == (0.0, 0.0, 0.0)
    # the polytope's vertices are the cube corners: its bounding box is the default box
    assert BoundingBox(p) == BoundingBox()


def test_sphere_constructors():
    s = BoundingSphere(Point3d(1.0, 2.0, 3.0), 4.0)
    assert sphere_data(s) == (1.0, 2.0, 3.0, 4.0)
    assert sphere_data(BoundingSphere((1, 2, 3), 4)) == (1.0, 2.0, 3.0, 4.0)
    assert sphere_data(BoundingSphere(np.array([1.0, 2.0, 3.0]), 4)) == (1.0, 2.0, 3.0, 4.0)
    assert sphere_data(BoundingSphere(center=(1, 2, 3), radius=4)) == (1.0, 2.0, 3.0, 4.0)
    # the center is copied, not shared
    c = Point3d(1.0, 1.0, 1.0)
    s = BoundingSphere(c, 1.0)
    c.x = 9.0
    assert s.get_center().x == 1.0


def test_sphere_from_bounds():
    # box (0,0,0)-(2,2,2): center = midpoint, radius = half the diagonal = sqrt(12)/2
    s = BoundingSphere(BoundingBox((0, 0, 0), (2, 2, 2)))
    assert sphere_data(s) == (1.0, 1.0, 1.0, 0.5 * math.sqrt(12.0))
    assert BoundingSphere(BoundingSphere((1, 2, 3), 5)) == BoundingSphere((1, 2, 3), 5)
    # polytope: start at the centroid with radius to the first vertex; all cube corners are sqrt(3) away
    assert sphere_data(BoundingSphere(BoundingPolytope())) == (0.0, 0.0, 0.0, SQ3)
    e = BoundingSphere(None)
    assert e.is_empty() and sphere_data(e) == (0.0, 0.0, 0.0, -1.0)
    inf = BoundingSphere(BoundingBox((-INF,) * 3, (INF,) * 3))
    assert sphere_data(inf) == (0.0, 0.0, 0.0, INF) and not inf.is_empty()


def test_sphere_from_list():
    # Java: set(first) then grow; spheres r=1 at 0 and at (4,0,0):
    # dis=4, d1=.5*(1-1+4)=2, t=.5, r=2+1=3, center=0+(4-0)*.5=2
    s = BoundingSphere([None, BoundingSphere((0, 0, 0), 1), BoundingSphere((4, 0, 0), 1)])
    assert sphere_data(s) == (2.0, 0.0, 0.0, 3.0)
    assert BoundingSphere([]).is_empty()
    assert BoundingSphere([None, None]).is_empty()
    assert BoundingSphere((BoundingBox(),)) == BoundingSphere(BoundingBox())
    s = BoundingSphere([BoundingSphere(), BoundingBox((-INF,) * 3, (INF,) * 3)])
    assert s.get_radius() == INF


def test_sphere_from_list_takes_box_corners_as_points():
    # Java's BoundingSphere(Bounds[]) combines a box as its 8 corners in the order
    # (lx,ly,lz) (lx,uy,lz) (ux,ly,lz) (ux,uy,lz) (lx,ly,uz) (lx,uy,uz) (ux,ly,uz) (ux,uy,uz)
    sphere = BoundingSphere((0, 0, 0), 1)
    box = BoundingBox((1, 1, 0), (2, 2, 0))
    got = BoundingSphere([sphere, box])
    cx, cy, cz, r = 0.0, 0.0, 0.0, 1.0
    for px, py, pz in [(1, 1, 0), (1, 2, 0), (2, 1, 0), (2, 2, 0)] * 2:
        d2 = (px - cx) ** 2 + (py - cy) ** 2 + (pz - cz) ** 2
        if d2 > r * r:
            d = math.sqrt(d2)
            r = (r + d) * 0.5
            oc = d - r
            cx, cy, cz = (r * cx + oc * px) / d, (r * cy + oc * py) / d, (r * cz + oc * pz) / d
    assert sphere_data(got) == (cx, cy, cz, r)


def test_sphere_constructor_errors():
    with pytest.raises(TypeError, match="radius"):
        BoundingSphere((0, 0, 0))
    with pytest.raises(TypeError):
        BoundingSphere((0, 0, 0), "big")
    with pytest.raises((TypeError, ValueError)):
        BoundingSphere((0, 0), 1.0)
    with pytest.raises(TypeError):
        BoundingSphere(1, 2, 3)
    with pytest.raises(TypeError):
        BoundingSphere("sphere")


def test_box_constructors():
    b = BoundingBox(Point3d(0, 1, 2), Point3d(3, 4, 5))
    assert box_data(b) == (0.0, 1.0, 2.0, 3.0, 4.0, 5.0)
    assert box_data(BoundingBox([0, 1, 2], np.array([3, 4, 5]))) == (0.0, 1.0, 2.0, 3.0, 4.0, 5.0)
    assert box_data(BoundingBox(lower=(0, 1, 2), upper=(3, 4, 5))) == (0.0, 1.0, 2.0, 3.0, 4.0, 5.0)
    # sphere -> center -/+ radius
    assert box_data(BoundingBox(BoundingSphere((1, 2, 3), 2))) == (-1.0, 0.0, 1.0, 3.0, 4.0, 5.0)
    assert BoundingBox(b) == b
    e = BoundingBox(None)
    assert e.is_empty() and box_data(e) == (1.0, 1.0, 1.0, -1.0, -1.0, -1.0)
    inf = BoundingBox(BoundingSphere((0, 0, 0), INF))
    assert box_data(inf) == (-INF, -INF, -INF, INF, INF, INF)
    tetra = BoundingPolytope(TETRA_PLANES)  # vertices from the normalized planes: 1 within an ulp
    approx(box_data(BoundingBox(tetra)), (0.0, 0.0, 0.0, 1.0, 1.0, 1.0), 1e-15)


def test_box_from_list():
    b = BoundingBox(
        [BoundingBox((0, 0, 0), (1, 1, 1)), None, BoundingSphere((3, 0, 0), 1), BoundingBox(None)]
    )
    assert box_data(b) == (0.0, -1.0, -1.0, 4.0, 1.0, 1.0)
    assert BoundingBox([]).is_empty()
    assert BoundingBox([None, BoundingBox(None)]).is_empty()
    # a polytope item does not stop the loop
    b = BoundingBox([BoundingPolytope(), BoundingBox((5, 5, 5), (6, 6, 6))])
    assert box_data(b) == (-1.0, -1.0, -1.0, 6.0, 6.0, 6.0)


def test_box_constructor_errors():
    with pytest.raises(TypeError, match="upper"):
        BoundingBox((0, 0, 0))
    with pytest.raises((TypeError, ValueError)):
        BoundingBox((0, 0, 0), (1, 1))
    with pytest.raises(TypeError):
        BoundingBox(42)


def test_polytope_constructors():
    p = BoundingPolytope([(2.0, 0, 0, -2.0)] + CUBE_PLANES[1:])
    # the normals are normalized internally, get_planes returns them as given
    assert planes_of(p)[0] == (2.0, 0.0, 0.0, -2.0)
    assert p == BoundingPolytope()  # equality compares the normalized planes
    assert BoundingPolytope(np.array(CUBE_PLANES)) == BoundingPolytope()
    # from a sphere: the axis-aligned box of planes around it
    s = BoundingPolytope(BoundingSphere((1, 2, 3), 1))
    assert planes_of(s) == [
        (1, 0, 0, -2), (-1, 0, 0, 0), (0, 1, 0, -3), (0, -1, 0, 1), (0, 0, 1, -4), (0, 0, -1, 2)
    ]
    # from a box
    b = BoundingPolytope(BoundingBox((0, 0, 0), (1, 2, 3)))
    assert planes_of(b) == [
        (1, 0, 0, -1), (-1, 0, 0, 0), (0, 1, 0, -2), (0, -1, 0, 0), (0, 0, 1, -3), (0, 0, -1, 0)
    ]
    assert BoundingPolytope(b) == b
    assert BoundingPolytope(None).is_empty()
    assert BoundingPolytope([]).is_empty()
    # from a list: first item, then combine
    lst = BoundingPolytope([None, BoundingBox((0, 0, 0), (1, 1, 1)), BoundingBox((2, 0, 0), (3, 1, 1))])
    assert BoundingBox(lst) == BoundingBox((0, 0, 0), (3, 1, 1))


def test_polytope_constructor_errors():
    with pytest.raises(IllegalArgumentException):
        BoundingPolytope(CUBE_PLANES[:3])
    with pytest.raises(ValueError):  # IllegalArgumentException is a ValueError
        BoundingPolytope([(0, 0, 0, 1)] + CUBE_PLANES)
    with pytest.raises((TypeError, ValueError)):
        BoundingPolytope([(1, 0, 0)] * 4)
    with pytest.raises(TypeError):
        BoundingPolytope("cube")


def test_polytope_tetrahedron():
    t = BoundingPolytope(TETRA_PLANES)
    assert not t.is_empty()
    assert t.get_num_planes() == 4
    approx(xyz(t.get_center()), (0.25, 0.25, 0.25))
    assert t.intersect((0.2, 0.2, 0.2))
    assert not t.intersect((0.5, 0.5, 0.5))
    # infeasible planes enclose nothing: empty
    bad = BoundingPolytope([(1, 0, 0, 1), (-1, 0, 0, 1)] + CUBE_PLANES[2:])  # x <= -1 and x >= 1
    assert bad.is_empty()
    assert not bad.intersect(BoundingSphere())


def test_polytope_planes_get_set():
    p = BoundingPolytope()
    out = [[0.0] * 4 for _ in range(6)]  # any mutable 4-item containers
    p.get_planes(out)
    assert [tuple(o) for o in out] == CUBE_PLANES
    p.set_planes(TETRA_PLANES)
    assert p.get_num_planes() == 4
    assert p.getPlanes() is not None
    with pytest.raises(IllegalArgumentException):
        p.set_planes(TETRA_PLANES[:2])


# -- set / clone / equality / repr -------------------------------------------------------


def test_set_between_types():
    s = BoundingSphere()
    s.set(BoundingBox((0, 0, 0), (2, 2, 2)))
    assert sphere_data(s) == (1.0, 1.0, 1.0, SQ3)
    s.set(None)
    assert s.is_empty() and sphere_data(s) == (0.0, 0.0, 0.0, -1.0)
    b = BoundingBox()
    b.set(BoundingSphere((0, 0, 0), 2))
    assert box_data(b) == (-2.0, -2.0, -2.0, 2.0, 2.0, 2.0)
    b.set(BoundingBox(None))
    assert b.is_empty()
    # a polytope keeps its normals and moves each plane to touch the sphere: D = -(N.C + r)
    t = BoundingPolytope(TETRA_PLANES)
    t.set(BoundingSphere((0, 0, 0), 1))
    approx([v for q in planes_of(t) for v in q], [-1, 0, 0, -1, 0, -1, 0, -1, 0, 0, -1, -1, 1, 1, 1, -SQ3])
    assert t.get_num_planes() == 4
    # ... or the box: D = -max over the corners of N.corner
    t = BoundingPolytope(TETRA_PLANES)
    t.set(BoundingBox((0, 0, 0), (1, 1, 1)))
    approx(planes_of(t)[3], (1, 1, 1, -3))
    approx(planes_of(t)[0], (-1, 0, 0, 0))
    with pytest.raises(TypeError):
        s.set((0, 0, 0))


def test_clone_and_copy():
    samples = [BoundingSphere((1, 2, 3), 4), BoundingBox((0, 0, 0), (1, 2, 3))]
    samples.append(BoundingPolytope(TETRA_PLANES))
    for b in samples:
        c = b.clone()
        assert c == b and c is not b and type(c) is type(b)
        assert copy.copy(b) == b and copy.deepcopy(b) == b
    s = BoundingSphere()
    c = s.clone()
    c.set_radius(5)
    assert s.get_radius() == 1.0


def test_equality_and_hash():
    assert BoundingSphere((1, 2, 3), 4) == BoundingSphere((1, 2, 3), 4)
    assert BoundingSphere((1, 2, 3), 4).equals(BoundingSphere((1, 2, 3), 4))
    assert BoundingSphere((1, 2, 3), 4) != BoundingSphere((1, 2, 3), 5)
    assert BoundingBox() != BoundingSphere()
    assert not BoundingBox().equals("box")
    assert BoundingBox() != "box"
    assert hash(BoundingBox()) == hash(BoundingBox())
    assert len({BoundingSphere(), BoundingSphere()}) == 1


def test_repr_and_str():
    assert repr(BoundingSphere((1, 2, 3), 4)) == "BoundingSphere(center=(1.0, 2.0, 3.0), radius=4.0)"
    assert repr(BoundingBox()) == "BoundingBox(lower=(-1.0, -1.0, -1.0), upper=(1.0, 1.0, 1.0))"
    assert repr(BoundingPolytope(TETRA_PLANES)).startswith("BoundingPolytope([(-1.0, 0.0, 0.0, 0.0), ")
    assert str(BoundingSphere()) == "Center=(0.0, 0.0, 0.0)  Radius=1.0"
    assert str(BoundingBox()) == "Bounding box: Lower=-1.0 -1.0 -1.0 Upper=1.0 1.0 1.0"


def test_getters_fill_and_return():
    b = BoundingBox((0, 1, 2), (3, 4, 5))
    p = Point3d()
    r = b.get_lower(p)
    assert xyz(p) == (0.0, 1.0, 2.0) and xyz(r) == (0.0, 1.0, 2.0) and r is not p
    lst = [0.0, 0.0, 0.0]
    b.getUpper(lst)
    assert lst == [3.0, 4.0, 5.0]
    s = BoundingSphere((1, 2, 3), 1)
    q = Point3d()
    s.getCenter(q)
    assert xyz(q) == (1.0, 2.0, 3.0)
    # box / polytope centers
    assert xyz(b.get_center()) == (1.5, 2.5, 3.5)


def test_setters():
    b = BoundingBox()
    b.set_lower(0, 0, 0)
    b.setUpper(Point3d(2, 2, 2))
    assert box_data(b) == (0.0, 0.0, 0.0, 2.0, 2.0, 2.0)
    b.set_upper((-1, 5, 5))
    assert b.is_empty()  # lower.x > upper.x
    with pytest.raises(TypeError):
        b.set_lower(1, 2)
    s = BoundingSphere()
    s.set_center((5, 6, 7))
    s.setRadius(2)
    assert sphere_data(s) == (5.0, 6.0, 7.0, 2.0)
    with pytest.raises(TypeError):
        s.set_radius("2")


# -- emptiness -------------------------------------------------------------------------------


def test_sphere_emptiness():
    assert BoundingSphere((0, 0, 0), -0.5).is_empty()  # a negative radius is allowed: empty
    assert BoundingSphere((0, 0, 0), -0.5).get_radius() == -0.5
    assert not BoundingSphere((0, 0, 0), 0.0).is_empty()  # zero volume is not empty
    with pytest.raises(IllegalArgumentException, match="radius is NaN"):
        BoundingSphere((0, 0, 0), math.nan)  # Java3D: empty; refused here
    s = BoundingSphere()
    s.set_radius(-1)
    assert s.is_empty()
    s.set_radius(3)
    assert not s.is_empty()
    with pytest.raises(IllegalArgumentException, match="set_center"):
        s.set_center((math.nan, 0, 0))
    assert sphere_data(s) == (0.0, 0.0, 0.0, 3.0) and not s.is_empty()
    assert not BoundingSphere((0, 0, 0), INF).is_empty()


def test_box_emptiness():
    assert BoundingBox((1, 0, 0), (0, 1, 1)).is_empty()
    assert not BoundingBox((1, 1, 1), (1, 1, 1)).is_empty()  # a point box is not empty
    with pytest.raises(IllegalArgumentException, match="lower"):
        BoundingBox((math.nan, 0, 0), (1, 1, 1))  # Java3D: empty; refused here
    assert not BoundingBox((-INF,) * 3, (INF,) * 3).is_empty()


# -- combine --------------------------------------------------------------------------------


def test_combine_sphere_sphere():
    s = BoundingSphere((0, 0, 0), 1)
    s.combine(BoundingSphere((4, 0, 0), 1))
    assert sphere_data(s) == (2.0, 0.0, 0.0, 3.0)
    # the bigger one has the other inside: unchanged
    s = BoundingSphere((0, 0, 0), 5)
    s.combine(BoundingSphere((1, 0, 0), 1))
    assert sphere_data(s) == (0.0, 0.0, 0.0, 5.0)
    # this one inside the other: becomes the other
    s = BoundingSphere((1, 0, 0), 1)
    s.combine(BoundingSphere((0, 0, 0), 5))
    assert sphere_data(s) == (0.0, 0.0, 0.0, 5.0)
    # this bigger, other sticks out: d1=.5*(R-r+dis)=.5*(3-1+3)=2.5, t=2.5/3, r=3.5,
    # center = other + (this-other)*t = 3 - 3*2.5/3 = 0.5
    s = BoundingSphere((0, 0, 0), 3)
    s.combine(BoundingSphere((3, 0, 0), 1))
    approx(sphere_data(s), (0.5, 0.0, 0.0, 3.5))


def test_combine_sphere_box():
    # Java: start with the box corner farthest from the center (5,0,0): dis=5 > r=1,
    # r=(5+1)/2=3, center=(3*0+(5-3)*5)/5=2; the other corners are then inside.
    s = BoundingSphere((0, 0, 0), 1)
    s.combine(BoundingBox((3, 0, 0), (5, 0, 0)))
    assert sphere_data(s) == (2.0, 0.0, 0.0, 3.0)
    # a box inside the sphere changes nothing
    s = BoundingSphere((0, 0, 0), 10)
    s.combine(BoundingBox())
    assert sphere_data(s) == (0.0, 0.0, 0.0, 10.0)
    # an empty sphere takes the box's circumscribed sphere
    e = BoundingSphere(None)
    e.combine(BoundingBox((0, 0, 0), (2, 2, 2)))
    assert sphere_data(e) == (1.0, 1.0, 1.0, SQ3)
    # general case encloses all corners
    s = BoundingSphere((0, 0, 0), 1)
    box = BoundingBox((1, 2, 3), (4, 6, 5))
    s.combine(box)
    for c in [(x, y, z) for x in (1, 4) for y in (2, 6) for z in (3, 5)]:
        assert s.intersect(c) or math.dist(c, xyz(s.get_center())) <= s.get_radius() * (1 + 1e-12)


def test_combine_box_sphere_and_box_box():
    b = BoundingBox((0, 0, 0), (1, 1, 1))
    b.combine(BoundingSphere((3, 0, 0), 1))
    assert box_data(b) == (0.0, -1.0, -1.0, 4.0, 1.0, 1.0)
    b = BoundingBox((0, 0, 0), (1, 1, 1))
    b.combine(BoundingBox((-1, 0.5, 0.5), (0.5, 2, 0.5)))
    assert box_data(b) == (-1.0, 0.0, 0.0, 1.0, 2.0, 1.0)
    b = BoundingBox((0, 0, 0), (1, 1, 1))
    b.combine(BoundingPolytope(TETRA_PLANES).clone())
    approx(box_data(b), (0.0, 0.0, 0.0, 1.0, 1.0, 1.0), 1e-15)
    b.combine(BoundingPolytope())
    approx(box_data(b), (-1.0, -1.0, -1.0, 1.0, 1.0, 1.0), 1e-15)


def test_combine_points():
    # Java: dis=3 > r=1: r=(3+1)/2=2, center=(2*0+(3-2)*3)/3=1
    s = BoundingSphere((0, 0, 0), 1)
    s.combine(Point3d(3, 0, 0))
    assert sphere_data(s) == (1.0, 0.0, 0.0, 2.0)
    s = BoundingSphere((0, 0, 0), 1)
    s.combine((3, 0, 0))
    assert sphere_data(s) == (1.0, 0.0, 0.0, 2.0)
    s = BoundingSphere((0, 0, 0), 1)
    s.combine(np.array([3.0, 0.0, 0.0]))
    assert sphere_data(s) == (1.0, 0.0, 0.0, 2.0)
    # empty sphere + point: radius 0 at the point (not empty)
    e = BoundingSphere(None)
    e.combine((5, 6, 7))
    assert sphere_data(e) == (5.0, 6.0, 7.0, 0.0) and not e.is_empty()
    # arrays of points
    b = BoundingBox(None)
    b.combine([(1, 2, 3), Point3d(-1, 5, 0), np.array([0, 0, 9])])
    assert box_data(b) == (-1.0, 0.0, 0.0, 1.0, 5.0, 9.0)
    b = BoundingBox(None)
    b.combine(np.array([[1, 2, 3], [4, 5, 6]]))
    assert box_data(b) == (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
    b = BoundingBox((0, 0, 0), (1, 1, 1))
    b.combine((2, -1, 0.5))
    assert box_data(b) == (0.0, -1.0, 0.0, 2.0, 1.0, 1.0)
    # polytope + point: each plane pushed out to the point
    p = BoundingPolytope()
    p.combine((3, 0, 0))
    assert planes_of(p)[0] == (1.0, 0.0, 0.0, -3.0)
    assert planes_of(p)[1:] == CUBE_PLANES[1:]
    e = BoundingPolytope(None)
    e.combine((1, 2, 3))
    assert not e.is_empty() and xyz(e.get_center()) == (1.0, 2.0, 3.0)


def test_combine_with_empty_and_null():
    samples = [BoundingSphere((1, 2, 3), 4), BoundingBox((0, 0, 0), (1, 1, 1))]
    samples.append(BoundingPolytope(TETRA_PLANES))
    for b in samples:
        before = b.clone()
        b.combine(None)
        b.combine(BoundingSphere(None))
        b.combine(BoundingBox(None))
        b.combine([None, BoundingBox(None)])
        b.combine([])
        assert b == before
    # combining into an empty bounds copies (converts) the other
    e = BoundingBox(None)
    e.combine(BoundingSphere((0, 0, 0), 1))
    assert box_data(e) == (-1.0, -1.0, -1.0, 1.0, 1.0, 1.0)
    e = BoundingPolytope(None)
    e.combine(BoundingBox((0, 0, 0), (1, 1, 1)))
    assert BoundingBox(e) == BoundingBox((0, 0, 0), (1, 1, 1))


def test_combine_with_infinite():
    inf_box = BoundingBox((-INF,) * 3, (INF,) * 3)
    s = BoundingSphere((5, 5, 5), 1)
    s.combine(inf_box)
    assert sphere_data(s) == (0.0, 0.0, 0.0, INF)
    s.combine(BoundingSphere((100, 0, 0), 1))  # infinite stays infinite
    assert sphere_data(s) == (0.0, 0.0, 0.0, INF)
    b = BoundingBox()
    b.combine(BoundingSphere((0, 0, 0), INF))
    assert box_data(b) == (-INF, -INF, -INF, INF, INF, INF)
    b.combine((1e300, 0, 0))
    assert box_data(b) == (-INF, -INF, -INF, INF, INF, INF)
    s = BoundingSphere()
    s.combine([BoundingSphere((3, 0, 0), 1), inf_box, BoundingSphere((9, 9, 9), 1)])
    assert s.get_radius() == INF


def test_combine_list_is_sequential():
    items = [BoundingSphere((4, 0, 0), 1), BoundingBox((0, 5, 0), (1, 6, 1)), (0, 0, -7), BoundingPolytope()]
    a = BoundingSphere()
    a.combine(items)
    b = BoundingSphere()
    for item in items:
        b.combine(item)
    assert a == b


def test_combine_bad_input():
    s = BoundingSphere()
    with pytest.raises(TypeError, match="combine"):
        s.combine("abc")
    with pytest.raises(TypeError, match="item 1"):
        s.combine([BoundingBox(), object()])
    with pytest.raises((TypeError, ValueError)):
        s.combine([1.0, 2.0])
    with pytest.raises(ValueError):
        s.combine(np.zeros((2, 2)))
    with pytest.raises(TypeError):
        s.combine(7)


# -- intersect ----------------------------------------------------------------------------------


def test_intersect_point():
    s = BoundingSphere((0, 0, 0), 1)
    assert s.intersect((1, 0, 0))  # boundary included
    assert s.intersect(Point3d(0.5, 0.5, 0.5))
    assert not s.intersect((1.0001, 0, 0))
    assert s.intersect(np.array([0.0, -1.0, 0.0]))
    b = BoundingBox()
    assert b.intersect((1, 1, 1)) and b.intersect((-1, 0, 0))
    assert not b.intersect((1.0000001, 0, 0))
    p = BoundingPolytope()
    assert p.intersect((1, 1, 1))  # plane test is "> 0.0", no tolerance
    assert not p.intersect((1.0000001, 0, 0))
    assert not BoundingSphere(None).intersect((0, 0, 0))
    assert BoundingSphere((0, 0, 0), INF).intersect((1e308, 0, 0))


def test_intersect_null_empty_infinite():
    for b in (BoundingSphere(), BoundingBox(), BoundingPolytope()):
        assert b.intersect(None) is False
        assert not b.intersect(BoundingSphere(None))
        assert not b.intersect(BoundingBox(None))
        assert not b.intersect(BoundingPolytope(None))
        assert b.intersect(BoundingBox((-INF,) * 3, (INF,) * 3))
        assert b.intersect(BoundingSphere((1e9, 0, 0), INF))
    inf = BoundingSphere((0, 0, 0), INF)
    assert inf.intersect(BoundingBox((50, 50, 50), (51, 51, 51)))
    assert not inf.intersect(BoundingSphere(None))
    assert not BoundingSphere(None).intersect(inf)


def test_intersect_sphere_sphere():
    s = BoundingSphere((0, 0, 0), 1)
    assert s.intersect(BoundingSphere((2, 0, 0), 1))  # touching: (r1+r2)^2 >= d^2
    assert not s.intersect(BoundingSphere((2.01, 0, 0), 1))
    assert s.intersect(BoundingSphere((0.1, 0, 0), 0.1))


def test_intersect_sphere_box():
    s = BoundingSphere((0, 0, 0), 1)
    assert s.intersect(BoundingBox((1, 0, 0), (2, 1, 1)))  # touching face
    assert not s.intersect(BoundingBox((1.01, 0, 0), (2, 1, 1)))
    # AABBs overlap but the corner (0.8, 0.8) is sqrt(1.28) > 1 away
    assert not s.intersect(BoundingBox((0.8, 0.8, 0), (2, 2, 1)))
    assert not BoundingBox((0.8, 0.8, 0), (2, 2, 1)).intersect(s)
    assert BoundingBox((0.7, 0.7, 0), (2, 2, 1)).intersect(s)  # 0.98 <= 1
    assert s.intersect(BoundingBox((-5, -5, -5), (5, 5, 5)))  # sphere inside box


def test_intersect_box_box_is_strict():
    a = BoundingBox((0, 0, 0), (1, 1, 1))
    assert a.intersect(BoundingBox((0.5, 0.5, 0.5), (2, 2, 2)))
    assert not a.intersect(BoundingBox((1, 0, 0), (2, 1, 1)))  # Java: upper.x > box.lower.x, strictly
    assert not a.intersect(BoundingBox((2, 0, 0), (3, 1, 1)))
    assert a.intersect(BoundingBox((0.25, 0.25, 0.25), (0.5, 0.5, 0.5)))


def test_intersect_polytope():
    cube = BoundingPolytope()
    assert cube.intersect(BoundingSphere((1.9, 0, 0), 1))
    assert not cube.intersect(BoundingSphere((2.5, 0, 0), 1))
    # the corner (1,1,0) is 0.6*sqrt(2) = 0.8485 from (1.6,1.6,0): a radius 0.8 sphere misses
    assert not cube.intersect(BoundingSphere((1.6, 1.6, 0), 0.8))
    assert cube.intersect(BoundingSphere((1.6, 1.6, 0), 0.9))
    assert BoundingSphere((1.6, 1.6, 0), 0.9).intersect(cube)
    assert cube.intersect(BoundingSphere((0, 0, 0), 0.1))  # inside
    assert cube.intersect(BoundingBox((0.5, 0.5, 0.5), (3, 3, 3)))
    assert not cube.intersect(BoundingBox((2, 2, 2), (3, 3, 3)))
    assert BoundingBox((0.5, 0.5, 0.5), (3, 3, 3)).intersect(cube)
    assert not BoundingBox((2, 2, 2), (3, 3, 3)).intersect(cube)
    moved = BoundingPolytope()
    moved.transform(translation(1.5, 0, 0))
    assert cube.intersect(moved) and moved.intersect(cube)
    far = BoundingPolytope()
    far.transform(translation(3, 0, 0))
    assert not cube.intersect(far) and not far.intersect(cube)
    tetra = BoundingPolytope(TETRA_PLANES)
    assert tetra.intersect(BoundingSphere((0, 0, 0), 0.01))
    assert not tetra.intersect(BoundingSphere((1, 1, 1), 0.5))  # plane x+y+z=1 is 2/sqrt3 = 1.155 away


def test_intersect_arrays():
    s = BoundingSphere((0, 0, 0), 1)
    far = BoundingSphere((10, 0, 0), 1)
    near = BoundingBox((0.5, 0.5, 0.5), (3, 3, 3))
    assert s.intersect([None, far, near])
    assert not s.intersect([None, far])
    assert not s.intersect([])
    assert not s.intersect([None])
    assert BoundingBox().intersect((far, BoundingPolytope()))
    # polytope array form tests spheres for real (Java3D's array form compares a center with itself)
    assert not BoundingPolytope().intersect([far])
    assert not BoundingSphere(None).intersect([near])
    with pytest.raises(TypeError):
        s.intersect([near, "x"])


def test_intersect_bad_input():
    s = BoundingSphere()
    with pytest.raises(TypeError):
        s.intersect("abc")
    with pytest.raises((TypeError, ValueError)):
        s.intersect((1, 2))
    with pytest.raises(TypeError):
        s.intersect(BoundingBox(), BoundingBox())  # new_bounds must be a BoundingSphere
    with pytest.raises(TypeError):
        s.intersect((0, 0, 0), None)


def test_intersect_ray():
    s = BoundingSphere((0, 0, 0), 1)
    assert s.intersect(Point3d(-5, 0, 0), Vector3d(1, 0, 0))
    assert s.intersect((-5, 0, 0), (7, 0, 0))  # direction need not be unit
    assert not s.intersect((-5, 0, 0), (-1, 0, 0))  # pointing away
    assert not s.intersect((-5, 2, 0), (1, 0, 0))
    assert not s.intersect((-5, 1, 0), (1, 0, 0))  # tangent: Java tests t2hc > 0, strictly
    assert s.intersect((0.5, 0, 0), (0, 1, 0))  # origin inside
    assert not s.intersect((-5, 0, 0), (0, 0, 0))
    b = BoundingBox()
    assert b.intersect((-5, 0.5, 0.5), (1, 0, 0))
    assert not b.intersect((-5, 0.5, 0.5), (-1, 0, 0))
    assert not b.intersect((-5, 2, 0), (1, 0, 0))
    assert b.intersect((-5, -5, -5), (1, 1, 1))
    assert b.intersect((0, 0, 0), (0, 0, 0))  # inside, zero direction
    p = BoundingPolytope()
    assert p.intersect((-5, 0.5, 0.5), (1, 0, 0))
    assert not p.intersect((-5, 0.5, 0.5), (-1, 0, 0))
    assert p.intersect((0, 0, 0), (0, 0, 1))
    assert not p.intersect((-5, 2, 0), (1, 0, 0))
    assert not BoundingSphere(None).intersect((0, 0, 0), (1, 0, 0))
    assert BoundingBox((-INF,) * 3, (INF,) * 3).intersect((0, 0, 0), (1, 0, 0))


def test_intersect_into_new_bounds():
    # two r=2 spheres 2 apart: d2=(4+4-4)/(2*2)=1, r=sqrt(4-1), center at t=d2/dis=0.5
    a = BoundingSphere((0, 0, 0), 2)
    out = BoundingSphere()
    assert a.intersect(BoundingSphere((2, 0, 0), 2), out)
    assert sphere_data(out) == (1.0, 0.0, 0.0, SQ3)
    assert not a.intersect(BoundingSphere((5, 0, 0), 1), out) and out.is_empty()
    assert a.intersect(BoundingSphere((0.5, 0, 0), 1), out)  # contained: the small one
    assert sphere_data(out) == (0.5, 0.0, 0.0, 1.0)
    assert not a.intersect(None, out) and out.is_empty()
    # box with box: the overlap box
    box = BoundingBox((0, 0, 0), (2, 2, 2))
    ob = BoundingBox()
    assert box.intersect(BoundingBox((1, 1, 1), (3, 3, 3)), ob)
    assert box_data(ob) == (1.0, 1.0, 1.0, 2.0, 2.0, 2.0)
    assert not box.intersect(BoundingBox((5, 5, 5), (6, 6, 6)), ob) and ob.is_empty()
    # box with sphere: box overlap with the sphere's box
    assert box.intersect(BoundingSphere((0, 0, 0), 1), ob)
    assert box_data(ob) == (0.0, 0.0, 0.0, 1.0, 1.0, 1.0)
    # sphere with box: the sphere around the overlap of the two boxes
    assert BoundingSphere((0, 0, 0), 1).intersect(box, out)
    assert sphere_data(out) == (0.5, 0.5, 0.5, SQ3 / 2)
    # array forms: union of the pairwise results
    pieces = [None, BoundingBox((1, 1, 1), (3, 3, 3)), BoundingBox((-1, -1, -1), (0.5, 0.5, 0.5))]
    assert box.intersect(pieces, ob)
    assert box_data(ob) == (0.0, 0.0, 0.0, 2.0, 2.0, 2.0)
    assert not box.intersect([None], ob) and ob.is_empty()
    # polytope with polytope: all the planes together
    op = BoundingPolytope()
    cube = BoundingPolytope()
    moved = BoundingPolytope()
    moved.transform(translation(1, 0, 0))
    assert cube.intersect(moved, op)
    assert op.get_num_planes() == 12
    approx(box_data(BoundingBox(op)), (0, -1, -1, 1, 1, 1), 1e-9)
    # infinite with finite: the finite one
    assert BoundingBox((-INF,) * 3, (INF,) * 3).intersect(BoundingBox(), ob) and ob == BoundingBox()


# -- transform --------------------------------------------------------------------------------


def test_transform_sphere_translation_rotation():
    s = BoundingSphere((1, 0, 0), 2)
    s.transform(translation(1, 2, 3))
    assert sphere_data(s) == (2.0, 2.0, 3.0, 2.0)
    s = BoundingSphere((1, 0, 0), 2)
    s.transform(rot_z(math.pi / 2))
    approx(sphere_data(s), (0.0, 1.0, 0.0, 2.0))


def test_transform_sphere_non_uniform_scale():
    # the radius is multiplied by the largest column length of the upper 3x3 (getDistanceScale)
    s = BoundingSphere((1, 1, 1), 1)
    s.transform(scale(1, 2, 3))
    assert sphere_data(s) == (1.0, 2.0, 3.0, 3.0)
    s = BoundingSphere((0, 0, 0), 2)
    s.transform(rot_z(0.3) @ scale(1, 4, 2))
    approx(sphere_data(s), (0, 0, 0, 8.0))
    s = BoundingSphere((0, 0, 0), 1)
    s.transform(scale(-5, 1, 1))
    assert s.get_radius() == 5.0


def test_transform_box():
    b = BoundingBox((0, 0, 0), (1, 2, 3))
    b.transform(translation(1, 1, 1))
    assert box_data(b) == (1.0, 1.0, 1.0, 2.0, 3.0, 4.0)
    b = BoundingBox()
    b.transform(rot_z(math.pi / 4))  # the AABB of the rotated corners: x, y in +-sqrt(2)
    approx(box_data(b), (-math.sqrt(2), -math.sqrt(2), -1, math.sqrt(2), math.sqrt(2), 1))
    b = BoundingBox((0, 0, 0), (1, 1, 1))
    b.transform(scale(2, -3, 1))
    assert box_data(b) == (0.0, -3.0, 0.0, 2.0, 0.0, 1.0)


def test_transform_box_matches_eight_corners():
    rng = np.random.default_rng(7)
    for _ in range(50):
        m = np.eye(4)
        m[:3, :] = rng.normal(size=(3, 4))
        lo = rng.normal(size=3)
        hi = lo + rng.random(3)
        b = BoundingBox(lo, hi)
        b.transform(m)
        f = m.ravel().tolist()
        corners = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
        pts = [
            tuple(f[4 * i] * x + f[4 * i + 1] * y + f[4 * i + 2] * z + f[4 * i + 3] for i in range(3))
            for x, y, z in map(lambda c: tuple(float(v) for v in c), corners)
        ]
        expect = tuple(min(p[i] for p in pts) for i in range(3))
        expect += tuple(max(p[i] for p in pts) for i in range(3))
        assert box_data(b) == expect  # bit for bit


def test_transform_empty_and_infinite():
    e = BoundingSphere(None)
    e.transform(scale(2, 2, 2))
    assert e.is_empty()
    eb = BoundingBox(None)
    eb.transform(translation(5, 5, 5))
    assert eb.is_empty()
    inf = BoundingSphere((0, 0, 0), INF)
    inf.transform(translation(1, 0, 0))
    assert sphere_data(inf) == (0.0, 0.0, 0.0, INF)
    ib = BoundingBox((-INF,) * 3, (INF,) * 3)
    ib.transform(rot_z(1.0))
    assert box_data(ib) == (-INF, -INF, -INF, INF, INF, INF)


def test_transform_from_other_bounds():
    # sphere transformed into a box: the box around the transformed sphere
    b = BoundingBox()
    b.transform(BoundingSphere((1, 0, 0), 1), scale(2, 2, 2))
    assert box_data(b) == (0.0, -2.0, -2.0, 4.0, 2.0, 2.0)
    # box into a sphere: the sphere around the transformed box
    s = BoundingSphere()
    src = BoundingBox((0, 0, 0), (2, 2, 2))
    s.transform(src, translation(1, 1, 1))
    assert sphere_data(s) == (2.0, 2.0, 2.0, SQ3)
    assert box_data(src) == (0.0, 0.0, 0.0, 2.0, 2.0, 2.0)  # the argument is unchanged
    s.transform(BoundingSphere((0, 0, 1), 1), scale(1, 1, 3))
    assert sphere_data(s) == (0.0, 0.0, 3.0, 3.0)
    s.transform(None, translation(1, 1, 1))
    assert s.is_empty()
    e = BoundingSphere(None)
    e.transform(BoundingSphere((1, 0, 0), 1), translation(1, 0, 0))
    assert sphere_data(e) == (2.0, 0.0, 0.0, 1.0) and not e.is_empty()
    s.transform(BoundingBox((-INF,) * 3, (INF,) * 3), translation(1, 1, 1))
    assert s.get_radius() == INF
    with pytest.raises(TypeError):
        s.transform(BoundingSphere())
    with pytest.raises(TypeError):
        s.transform("matrix")
    with pytest.raises(ValueError):
        s.transform(np.eye(3))


def test_transform_polytope():
    p = BoundingPolytope()
    p.transform(translation(2, 0, 0))
    assert planes_of(p)[0] == (1.0, 0.0, 0.0, -3.0)
    assert planes_of(p)[1] == (-1.0, 0.0, 0.0, 1.0)
    approx(xyz(p.get_center()), (2, 0, 0))
    assert p.intersect((2.9, 0, 0)) and not p.intersect((0.9, 0, 0))
    q = BoundingPolytope()
    q.transform(scale(2, 1, 1))
    approx(box_data(BoundingBox(q)), (-2, -1, -1, 2, 1, 1))
    from scenegraph.exceptions import SingularMatrixException

    with pytest.raises(SingularMatrixException):
        BoundingPolytope().transform(np.zeros((4, 4)))


def test_transform_accepts_transform3d():
    t3d_mod = pytest.importorskip("scenegraph.transform3d")
    t = t3d_mod.Transform3D()
    t._m[:] = translation(1, 2, 3)
    s = BoundingSphere()
    s.transform(t)
    assert sphere_data(s) == (1.0, 2.0, 3.0, 1.0)
    assert _mat16(t) == translation(1, 2, 3).ravel().tolist()


# -- closest intersection ------------------------------------------------------------------------


def test_closest_intersection_sphere():
    me = BoundingSphere((0, 0, 0), 10)
    far = BoundingSphere((50, 0, 0), 1)  # no intersection
    contained_far = BoundingBox((5, 0, 0), (6, 1, 1))  # inside me, center 5.6 away
    contained_near = BoundingSphere((3, 0, 0), 1)  # inside me, center 3 away
    sticking_out_near = BoundingSphere((1, 0, 0), 20)  # intersects, not contained, center 1 away
    assert me.closest_intersection([None, far, contained_far, sticking_out_near]) is contained_far
    assert me.closestIntersection([contained_far, contained_near, sticking_out_near]) is contained_near
    assert me.closest_intersection([far, sticking_out_near]) is sticking_out_near
    assert me.closest_intersection([far]) is None
    assert me.closest_intersection([]) is None
    assert me.closest_intersection(None) is None
    assert BoundingSphere(None).closest_intersection([contained_near]) is None
    # polytope candidates: contained when every vertex is inside
    assert me.closest_intersection([sticking_out_near, BoundingPolytope()]).get_num_planes() == 6
    with pytest.raises(TypeError):
        me.closest_intersection([far, 3])


def test_closest_intersection_box_and_polytope():
    me = BoundingBox((-10, -10, -10), (10, 10, 10))
    a = BoundingSphere((5, 0, 0), 1)  # contained
    b = BoundingSphere((0, 0, 0), 11)  # not contained, nearer
    c = BoundingBox((1, 1, 1), (2, 2, 2))  # contained, nearer than a
    assert me.closest_intersection([b, a]) is a
    assert me.closest_intersection([b, a, c]) is c
    assert me.closest_intersection([b]) is b
    cube = BoundingPolytope()
    inner = BoundingSphere((0.5, 0, 0), 0.1)
    outer = BoundingSphere((0.2, 0, 0), 5)
    assert cube.closest_intersection([outer, inner]) in (inner, outer)
    assert cube.closest_intersection([BoundingSphere((9, 9, 9), 1)]) is None
    small = BoundingBox((0, 0, 0), (0.5, 0.5, 0.5))
    assert cube.closest_intersection([BoundingBox((2, 2, 2), (3, 3, 3)), small]) is small


# -- Java spellings and fast helpers -----------------------------------------------------------------


def test_java_spellings_exist():
    for name in ("isEmpty", "closestIntersection", "getCenter"):
        for cls in (BoundingSphere, BoundingBox, BoundingPolytope):
            assert hasattr(cls, name)
    for name in ("getRadius", "setRadius", "setCenter"):
        assert hasattr(BoundingSphere, name)
    for name in ("getLower", "getUpper", "setLower", "setUpper"):
        assert hasattr(BoundingBox, name)
    for name in ("getPlanes", "setPlanes", "getNumPlanes"):
        assert hasattr(BoundingPolytope, name)
    assert BoundingSphere((0, 0, 0), 2).getRadius() == 2.0


def test_fast_helpers_agree_with_public_api():
    m = _mat16(rot_z(0.4) @ translation(1, 2, 3) @ scale(1, 2, 1))
    a = BoundingSphere((1, 0, 0), 1)
    a.transform(np.array(m).reshape(4, 4))
    b = BoundingSphere((1, 0, 0), 1)
    b._transform_m(m)
    assert a == b
    a.combine(BoundingSphere((9, 9, 9), 2))
    b._combine_sphere(9.0, 9.0, 9.0, 2.0)
    assert a == b
    b._combine_sphere(0.0, 0.0, 0.0, -1.0)  # empty: no-op
    assert a == b
    b._combine_sphere(0.0, 0.0, 0.0, INF)
    assert b.get_radius() == INF
    e = BoundingSphere(None)
    e._combine_xyz(1.0, 2.0, 3.0)
    assert sphere_data(e) == (1.0, 2.0, 3.0, 0.0)
    e._set_sphere(0.0, 0.0, 0.0, -1.0)
    assert e.is_empty()
    box = BoundingBox(None)
    box._combine_box(0.0, 0.0, 0.0, 1.0, 1.0, 1.0)
    box._combine_xyz(2.0, -1.0, 0.5)
    assert box_data(box) == (0.0, -1.0, 0.0, 2.0, 1.0, 1.0)


def test_world_bounds_fast_path_equals_the_public_api():
    """The allocation-free kernels used for world bounds give what transform + combine give.

    (Their speed is measured by benchmarks/bench_core.py, not by a timed test.)
    """
    m = _mat16(rot_z(0.3) @ translation(1, 2, 3))
    children = [BoundingSphere((i * 0.1, 0, 0), 1) for i in range(2_000)]
    world = BoundingSphere(None)
    tmp = BoundingSphere()
    for c in children:
        tmp._set_sphere(c._cx, c._cy, c._cz, c._r)
        tmp._transform_m(m)
        world._combine_sphere(tmp._cx, tmp._cy, tmp._cz, tmp._r)
    world2 = BoundingSphere(None)
    t = rot_z(0.3) @ translation(1, 2, 3)
    for c in children:
        tmp.transform(c, t)
        world2.combine(tmp)
    assert world == world2 and not world.isEmpty()


def test_pick_helpers():
    s = BoundingSphere((0, 0, 0), 1)
    x, y, z, t = s._pick_ray(-5.0, 0.0, 0.0, 2.0, 0.0, 0.0)
    assert (x, y, z, t) == (-1.0, 0.0, 0.0, 4.0)
    assert s._pick_segment(-5.0, 0.0, 0.0, -3.0, 0.0, 0.0) is None
    assert s._pick_segment(-5.0, 0.0, 0.0, 5.0, 0.0, 0.0)[3] == 4.0
    b = BoundingBox()
    assert b._pick_ray(-5.0, 0.0, 0.0, 1.0, 0.0, 0.0) == (-1.0, 0.0, 0.0, 4.0)
    assert b._pick_ray(0.0, 0.0, 0.0, 1.0, 0.0, 0.0) == (1.0, 0.0, 0.0, 1.0)  # from inside: the exit
    assert b._pick_segment(-5.0, 0.0, 0.0, -2.0, 0.0, 0.0) is None
    p = BoundingPolytope()
    assert p._pick_ray(-5.0, 0.0, 0.0, 1.0, 0.0, 0.0) == (-1.0, 0.0, 0.0, 4.0)  # the nearest face
    assert p._pick_ray(0.0, 0.0, 0.0, 0.0, 3.0, 0.0) == (0.0, 1.0, 0.0, 1.0)
    assert p._pick_ray(-5.0, 0.0, 0.0, -1.0, 0.0, 0.0) is None
    assert p._pick_segment(-5.0, 0.0, 0.0, -2.0, 0.0, 0.0) is None
    assert p._pick_segment(-5.0, 0.0, 0.0, 5.0, 0.0, 0.0)[3] == 4.0
    assert s._pick_point(0.0, 0.0, 0.5) == (0.0, 0.0, 0.5, 0.5)
