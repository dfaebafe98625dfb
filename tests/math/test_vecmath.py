"""javax.vecmath value types: Java semantics, float32 storage, sequence/numpy interop.

Vectors marked JAVA were produced by running javax.vecmath (Debian's 1.5.2
jars) on the same inputs; they are reproduced bit for bit.
"""

import copy
import math
import pickle

import numpy as np
import pytest

from scenegraph.exceptions import SingularMatrixException
from scenegraph.math.vecmath import (
    AxisAngle4d, AxisAngle4f, Color3f, Color4f, Matrix3d, Matrix3f, Matrix4d, Matrix4f, Point2d, Point3d,
    Point3f, Point4d, Quat4d, Quat4f, TexCoord2f, TexCoord3f, Tuple3d, Vector2d, Vector3d, Vector3f, Vector4d,
    to_floats,
)


def f32(v):
    return float(np.float32(v))


def close(a, b, tol=1e-12):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=tol)


def rotation(axis, angle):
    m = Matrix3d()
    getattr(m, "rot_" + axis)(angle)
    return m


# -- to_floats ------------------------------------------------------------------------------------
def test_to_floats_accepts_everything_numeric():
    assert to_floats((1, 2, 3), 3, "p") == (1.0, 2.0, 3.0)
    assert to_floats([1.5, 2, 3], 3, "p") == (1.5, 2.0, 3.0)
    assert to_floats(np.array([1, 2, 3], dtype=np.int32), 3, "p") == (1.0, 2.0, 3.0)
    assert to_floats(Vector3f(0.5, 1, 2), 3, "p") == (0.5, 1.0, 2.0)
    assert to_floats(np.eye(3), 9, "m")[:4] == (1.0, 0.0, 0.0, 0.0)
    assert to_floats(Matrix4d(*range(16)), 16, "m")[15] == 15.0
    assert to_floats((np.float32(1), np.float64(2), 3), 3, "p") == (1.0, 2.0, 3.0)
    assert all(isinstance(v, float) for v in to_floats(np.arange(3), 3, "p"))


def test_to_floats_errors_name_the_argument():
    with pytest.raises(ValueError, match=r"^center must have 3 components, got 2 components$"):
        to_floats([1, 2], 3, "center")
    with pytest.raises(ValueError, match="center must have 3 components, got shape"):
        to_floats(np.zeros((3, 3)), 3, "center")
    with pytest.raises(TypeError, match="center must be a sequence of 3 numbers"):
        to_floats("abc", 3, "center")
    with pytest.raises(TypeError, match="center must be a sequence of 3 numbers"):
        to_floats(1.0, 3, "center")
    with pytest.raises(TypeError, match="center must be a sequence of 3 numbers"):
        to_floats(["a", "b", "c"], 3, "center")
    with pytest.raises(TypeError, match="center"):
        to_floats(None, 3, "center")
    assert math.isnan(to_floats([math.nan, 0, 0], 3, "center")[0])
    with pytest.raises(ValueError, match="center must be finite"):
        to_floats([math.nan, 0, 0], 3, "center", finite=True)


# -- tuples -----------------------------------------------------------------------------------
def test_constructors_and_fields():
    assert tuple(Vector3d()) == (0.0, 0.0, 0.0)
    v = Vector3d(1, 2, 3)
    assert (v.x, v.y, v.z) == (1.0, 2.0, 3.0)
    assert Vector3d([1, 2, 3]) == v == Vector3d(np.array([1.0, 2.0, 3.0])) == Vector3d(Point3d(1, 2, 3))
    v.x = 5
    assert v[0] == 5.0 and v.get_x() == 5.0 and v.getX() == 5.0
    v[2] = -1
    assert v.z == -1.0
    v.set_y(7)
    assert v.y == 7.0
    assert Point4d(Point3d(1, 2, 3)).w == 1.0 and Vector4d(Vector3d(1, 2, 3)).w == 0.0
    assert Point4d([1, 2, 3]).w == 1.0
    assert tuple(Point2d(1, 2)) == (1.0, 2.0)
    with pytest.raises(TypeError, match="1 or 3 arguments"):
        Vector3d(1, 2)
    with pytest.raises(ValueError, match="t1 must have 3 components, got 2"):
        Vector3d([1, 2])
    with pytest.raises(TypeError, match="Vector3d.x must be a number"):
        v.x = "1"


def test_float32_storage():
    v = Vector3f(0.1, 0.2, 0.3)
    assert v.x == f32(0.1) and v.x != 0.1
    v.y = 1 / 3
    assert v.y == f32(1 / 3)
    v[2] = 0.7
    assert v.z == f32(0.7)
    v.scale(0.1)
    assert v.x == f32(f32(0.1) * f32(0.1))
    assert Vector3f(1e40, 0, 0).x == math.inf
    d = Vector3d(0.1, 0.2, 0.3)
    assert d.x == 0.1
    c = Color3f(0.5, 0.25, 0.1)
    assert (c.r, c.g, c.b) == (0.5, 0.25, f32(0.1))
    c.g = 0.3
    assert c.y == f32(0.3)
    c4 = Color4f(1, 0, 0, 0.5)
    assert c4.a == 0.5 and len(c4) == 4
    assert TexCoord2f(0.1, 0.9).x == f32(0.1) and len(TexCoord3f()) == 3


def test_tuple_arithmetic_forms():
    a, b = Vector3d(1, 2, 3), Vector3d(4, 5, 6)
    v = Vector3d(a)
    v.add(b)
    assert tuple(v) == (5, 7, 9)
    v.add(a, [1, 1, 1])
    assert tuple(v) == (2, 3, 4)
    v.sub(b)
    assert tuple(v) == (-2, -2, -2)
    v.sub(b, a)
    assert tuple(v) == (3, 3, 3)
    v.negate()
    assert tuple(v) == (-3, -3, -3)
    v.negate(a)
    assert tuple(v) == (-1, -2, -3)
    v.absolute()
    assert tuple(v) == (1, 2, 3)
    v.scale(2)
    assert tuple(v) == (2, 4, 6)
    v.scale(3, a)
    assert tuple(v) == (3, 6, 9)
    v.scale_add(2, a)  # this = 2*this + a
    assert tuple(v) == (7, 14, 21)
    v.scaleAdd(2, a, b)  # this = 2*a + b
    assert tuple(v) == (6, 9, 12)
    v.interpolate(a, b, 0.5)
    assert tuple(v) == (2.5, 3.5, 4.5)
    v.interpolate(b, 1.0)  # this = 0*this + 1*b
    assert tuple(v) == (4, 5, 6)
    v.set(-2, 0.5, 3)
    v.clamp(-1, 1)
    assert tuple(v) == (-1, 0.5, 1)
    v.clamp_min(0, (-2, 0.5, 3))
    assert tuple(v) == (0, 0.5, 3)
    v.clamp_max(1)
    assert tuple(v) == (0, 0.5, 1)
    v.absolute([-1, -2, 3])
    assert tuple(v) == (1, 2, 3)


def test_vector_operations():
    a, b = Vector3d(0.1, 0.2, 0.7), Vector3d(-0.3, 0.5, 0.11)
    c = Vector3d()
    c.cross(a, b)
    close(c, np.cross(a, b))
    assert c.dot(a) == pytest.approx(0, abs=1e-15)
    assert a.dot(b) == 0.1 * -0.3 + 0.2 * 0.5 + 0.7 * 0.11
    assert a.length_squared() == 0.1 * 0.1 + 0.2 * 0.2 + 0.7 * 0.7
    assert a.length() == math.sqrt(a.lengthSquared())
    n = Vector3d(a)
    n.normalize()
    close(n, np.array(a) / np.linalg.norm(a))
    n.normalize([0, 3, 4])
    close(n, [0, 0.6, 0.8])
    assert Vector3d(1, 0, 0).angle(Vector3d(0, 2, 0)) == pytest.approx(math.pi / 2, abs=1e-15)
    assert Vector3d(1, 0, 0).angle((-1, 0, 0)) == pytest.approx(math.pi, abs=1e-15)
    assert Vector2d(3, 4).length() == 5.0
    assert Vector4d(1, 1, 1, 1).length() == 2.0
    z = Vector3d()
    z.normalize()  # Java: 0 * (1/0) = NaN
    assert all(math.isnan(x) for x in z)


def test_float_vector_operations_match_java():
    # JAVA: javax.vecmath float arithmetic, bit for bit
    va, vb = Vector3f(0.1, 0.2, 0.7), Vector3f(-0.3, 0.5, 0.11)
    vc = Vector3f()
    vc.cross(va, vb)
    assert tuple(vc) == (-0.328000009059906, -0.22100001573562622, 0.10999999940395355)
    assert va.dot(vb) == 0.1469999998807907
    assert va.length() == 0.7348468899726868
    assert va.length_squared() == 0.5399999618530273
    assert va.angle(vb) == 1.2269377708435059
    vc.normalize(va)
    assert tuple(vc) == (0.13608276844024658, 0.27216553688049316, 0.9525793790817261)
    pa, pb = Point3f(0.1, 0.2, 0.7), Point3f(-0.3, 0.5, 0.11)
    assert (pa.distance(pb), pa.distance_squared(pb), pa.distance_l1(pb), pa.distance_linf(pb)) == (
        0.7733691930770874, 0.598099946975708, 1.2899999618530273, 0.5899999737739563)


def test_points():
    p, q = Point3d(1, 2, 3), Point3d(4, 6, 3)
    assert p.distance(q) == 5.0
    assert p.distance_squared(q) == 25.0
    assert p.distanceL1(q) == 7.0
    assert p.distance_linf(q) == 4.0
    r = Point3d()
    r.project(Point4d(2, 4, 6, 2))
    assert tuple(r) == (1, 2, 3)
    h = Point4d()
    h.project(Point4d(2, 4, 6, 2))
    assert tuple(h) == (1, 2, 3, 1)


def test_sequence_protocol_and_equality():
    v = Vector3d(1, 2, 3)
    assert len(v) == 3 and list(v) == [1.0, 2.0, 3.0] and v[-1] == 3.0 and v[0:2] == [1.0, 2.0]
    x, y, z = v
    assert (x, y, z) == (1, 2, 3)
    arr = np.asarray(v)
    assert arr.dtype == np.float64 and arr.tolist() == [1, 2, 3]
    assert np.asarray(Vector3f(1, 2, 3), dtype=np.float32).dtype == np.float32
    assert repr(v) == "Vector3d(1.0, 2.0, 3.0)" and str(v) == "(1.0, 2.0, 3.0)"
    assert v == Point3d(1, 2, 3)  # same Java family (Tuple3d)
    assert v != Vector3f(1, 2, 3) and v != (1, 2, 3)
    assert v.equals(Tuple3d(1, 2, 3)) and not v.equals(None)
    nan = Vector3d(math.nan, 0, 0)
    assert nan != Vector3d(nan)
    assert v.epsilon_equals((1.1, 2, 3), 0.2) and not v.epsilonEquals((1.5, 2, 3), 0.2)
    assert not v.epsilon_equals(None, 1.0)
    with pytest.raises(TypeError):
        hash(v)
    c = v.copy()
    c.x = 9
    assert v.x == 1 and copy.copy(v) == v and copy.deepcopy(v) == v and v.clone() == v
    assert pickle.loads(pickle.dumps(v)) == v
    assert v.get() == (1.0, 2.0, 3.0)
    out = [0.0, 0.0, 0.0]
    assert v.get(out) is out and out == [1, 2, 3]
    w = Vector3f()
    v.get(w)
    assert tuple(w) == (1, 2, 3)


# -- quaternions --------------------------------------------------------------------------------
def test_quat_constructors_normalize():
    q = Quat4d(1, 2, 3, 4)
    close(q, np.array([1, 2, 3, 4]) / math.sqrt(30))
    assert Quat4d([0, 0, 0, 2]) == Quat4d(0, 0, 0, 1)
    assert tuple(Quat4d()) == (0, 0, 0, 0)
    raw = Quat4d()
    raw.set(0, 0, 0, 2)  # set() never normalizes
    assert raw.w == 2.0
    assert Quat4d(raw).w == 2.0  # copy constructor does not normalize
    f = Quat4f(1, 2, 3, 4)
    assert f.w == f32(f32(4) * f32(1 / math.sqrt(30)))
    assert tuple(f) == (0.18257418274879456, 0.3651483654975891, 0.547722578048706, 0.7302967309951782)


def test_quat_algebra():
    a, b = Quat4d(1, 2, 3, 4), Quat4d(-0.5, 0.2, 0.1, 0.8)
    c = Quat4d()
    c.mul(a, b)
    ma, mb, mc = Matrix3d(), Matrix3d(), Matrix3d()
    ma.set(a)
    mb.set(b)
    mc.set(c)
    close(mc.to_array(), ma.to_array() @ mb.to_array())  # R(a*b) = R(a) R(b)
    d = Quat4d(a)
    d.mul(b)
    assert d == c
    inv = Quat4d()
    inv.inverse(a)
    one = Quat4d()
    one.mul(a, inv)
    close(one, [0, 0, 0, 1])
    d.mul_inverse(b)
    close(d, a)
    e = Quat4d()
    e.mulInverse(c, b)
    close(e, a)
    conj = Quat4d(a)
    conj.conjugate()
    close(conj, inv)  # unit quaternion: conjugate == inverse
    n = Quat4d()
    n.set(0, 0, 3, 4)
    n.normalize()
    close(n, (0, 0, 0.6, 0.8))
    n.set(0, 0, 0, 0)
    n.normalize()
    assert tuple(n) == (0, 0, 0, 0)
    # JAVA
    assert tuple(c) == (-0.30129743086188365, 0.15064871543094194, 0.7532435771547094, 0.564932682866032)


def test_quat_slerp():
    ident, quarter = Quat4d(0, 0, 0, 1), Quat4d(0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4))
    q = Quat4d()
    q.interpolate(ident, quarter, 0.5)
    close(q, [0, 0, math.sin(math.pi / 8), math.cos(math.pi / 8)])
    q.interpolate(ident, quarter, 0.0)
    close(q, ident)
    q.interpolate(ident, quarter, 1.0)
    close(q, quarter)
    neg = Quat4d(quarter)
    neg.negate()  # same rotation, other hemisphere: the shorter arc is taken
    q.interpolate(ident, neg, 0.5)
    close(q, [0, 0, -math.sin(math.pi / 8), -math.cos(math.pi / 8)])
    assert tuple(neg) == tuple(-x for x in quarter)  # the argument is not modified
    r = Quat4d(ident)
    r.interpolate(quarter, 0.5)
    close(r, [0, 0, math.sin(math.pi / 8), math.cos(math.pi / 8)])
    # JAVA
    a, b = Quat4d(1, 2, 3, 4), Quat4d(-0.5, 0.2, 0.1, 0.8)
    q.interpolate(a, b, 0.3)
    assert tuple(q) == (-0.037626663655069725, 0.343311107959611, 0.44520592272779147, 0.8261436943424723)


@pytest.mark.parametrize("axis,expected", [("x", (1, 0, 0, 0)), ("y", (0, 1, 0, 0)), ("z", (0, 0, 1, 0))])
def test_quat_from_180_degree_matrices(axis, expected):
    for m in (rotation(axis, math.pi), Matrix4d()):
        if isinstance(m, Matrix4d):
            m.set(rotation(axis, math.pi))
        q = Quat4d()
        q.set(m)
        close(q, expected)
        back = Matrix3d()
        back.set(q)
        close(back, rotation(axis, math.pi))


def test_quat_matrix_round_trip_and_axis_angle():
    m = Matrix3d()
    m.set(AxisAngle4d(1, 2, 2, 1.2))
    q = Quat4d()
    q.set(m)
    close(q, [math.sin(0.6) / 3, 2 * math.sin(0.6) / 3, 2 * math.sin(0.6) / 3, math.cos(0.6)])
    q2 = Quat4d()
    q2.set(AxisAngle4d(1, 2, 2, 1.2))
    close(q2, q)
    zero = Quat4d()
    zero.set(AxisAngle4d(0, 0, 0, 1.0))  # Java: a zero axis gives the zero quaternion
    assert tuple(zero) == (0, 0, 0, 0)


# -- axis-angle ------------------------------------------------------------------------------------
def test_axis_angle():
    assert tuple(AxisAngle4d()) == (0, 0, 1, 0)
    a = AxisAngle4d(Vector3d(0, 1, 0), 0.5)
    assert (a.x, a.y, a.z, a.angle) == (0, 1, 0, 0.5) and a.get_angle() == 0.5
    a.set_angle(0.7)
    assert a.angle == 0.7
    b = AxisAngle4d()
    b.set(Quat4d(0, 0, math.sin(0.4), math.cos(0.4)))
    close(b, [0, 0, 1, 0.8])
    b.set(Quat4d(0, 0, 0, 1))
    assert tuple(b) == (0, 1, 0, 0)
    c = AxisAngle4d()
    c.set(rotation("x", 0.9))  # Java rounds the axis and angle through float
    assert c.angle == f32(c.angle) and abs(c.angle - 0.9) < 1e-7 and (c.x, c.y, c.z) == (1, 0, 0)
    assert AxisAngle4f(1, 0, 0, 0.1).angle == f32(0.1)
    assert AxisAngle4d(1, 2, 3, 4) != Quat4d(1, 2, 3, 4)
    m4 = Matrix4d()
    m4.set(AxisAngle4d(0, 0, 2, 0.3))
    m4.mul(3.0)
    m4.set_element(3, 3, 1.0)
    d = AxisAngle4d()
    d.set(m4)  # Matrix4d: the SVD-normalized rotation
    assert abs(d.angle - 0.3) < 1e-7
    close(d[:3], [0, 0, 1])


# -- matrices ---------------------------------------------------------------------------------------
def test_matrix3_basics():
    m = Matrix3d(1, 2, 3, 4, 5, 6, 7, 8, 10)
    assert m.m12 == 6.0 and m.get_element(2, 2) == 10.0 and m[1, 0] == 4.0
    m.m00 = 2
    m.set_element(0, 0, 1)
    assert tuple(m.get_row(1)) == (4, 5, 6) and tuple(m.getColumn(2)) == (3, 6, 10)
    row = [0.0, 0.0, 0.0]
    assert m.get_row(0, row) is row and row == [1, 2, 3]
    assert m.determinant() == pytest.approx(-3.0, abs=1e-12)
    inv = Matrix3d(m)
    inv.invert()
    close(inv.to_array(), np.linalg.inv(m.to_array()))
    p = Matrix3d()
    p.mul(m, inv)
    close(p, np.eye(3))
    t = Matrix3d(m)
    t.transpose()
    close(t, m.to_array().T)
    t.set_row(0, 9, 9, 9)
    t.set_column(1, [7, 7, 7])
    assert t.to_array()[0].tolist() == [9, 7, 9]
    with pytest.raises(IndexError):
        m.get_element(3, 0)
    with pytest.raises(SingularMatrixException):
        Matrix3d(1, 2, 3, 2, 4, 6, 0, 0, 1).invert()
    assert Matrix3d() == Matrix3d(np.zeros((3, 3))) and Matrix3d() != Matrix3f()
    assert np.asarray(m).shape == (3, 3) and m.copy() == m


def test_matrix3_rotation_scale_transform():
    r = rotation("z", math.pi / 2)
    v = Vector3d(1, 0, 0)
    r.transform(v)
    close(v, [0, 1, 0])
    close(r.transform([0, 1, 0]), [-1, 0, 0])
    s = Matrix3d()
    s.set(2.0)
    s.mul(r)
    assert s.get_scale() == pytest.approx(2.0, abs=1e-12)
    s.set_scale(3.0)
    close(s.to_array(), 3 * r.to_array())
    s.normalize()
    close(s, r)
    c = Matrix3d(r)
    c.m01 += 1e-3
    c.normalize_cp()
    close(c.to_array()[:, 2], np.cross(c.to_array()[:, 0], c.to_array()[:, 1]))
    a = Matrix3d(r)
    a.add(1.0)
    close(a, r.to_array() + 1)
    a.sub(r)
    close(a, np.ones((3, 3)))
    a.mul(2.0)
    close(a, 2 * np.ones((3, 3)))
    a.negate()
    close(a, -2 * np.ones((3, 3)))
    f = Matrix3f(0.1, 0, 0, 0, 1, 0, 0, 0, 1)
    assert f.m00 == f32(0.1)


def test_matrix3_from_axis_angle_reproduces_java():
    m = Matrix3d()
    m.set(AxisAngle4d(0, 0, 1, 0.5))
    close(m, rotation("z", 0.5))
    m.set(AxisAngle4d(0, 0, 0, 0.5))
    close(m, np.eye(3))
    # vecmath 1.6's Matrix3d.set(AxisAngle4d) forms the off-diagonal products from the raw axis
    # (x*y, not x*y/|a|^2): a non-unit axis does not give a rotation.  Reproduced on purpose
    # (Debian's older 1.5.2 jars normalize here).
    x, y, z, a = 0.2, 0.3, 0.6, 0.9
    m.set(AxisAngle4d(x, y, z, a))
    ax, ay, az = x / 0.7, y / 0.7, z / 0.7
    s, c = math.sin(a), math.cos(a)
    t = 1 - c
    close(m, [[t * ax * ax + c, t * x * y - s * az, t * x * z + s * ay],
              [t * x * y + s * az, t * ay * ay + c, t * y * z - s * ax],
              [t * x * z - s * ay, t * y * z + s * ax, t * az * az + c]])
    unit = Matrix3d()
    unit.set(AxisAngle4d(2 / 7, 3 / 7, 6 / 7, 0.9))
    n = Matrix4d()
    n.set(AxisAngle4d(0.2, 0.3, 0.6, 0.9))  # Matrix4d normalizes the axis
    close(n.to_array()[:3, :3], unit)
    r = unit.to_array()
    close(r @ r.T, np.eye(3))


def test_matrix4_basics():
    m = Matrix4d()
    m.set(Quat4d(0, 0, math.sin(0.25), math.cos(0.25)), Vector3d(1, 2, 3), 2.0)
    expected = np.eye(4)
    expected[:3, :3] = 2 * rotation("z", 0.5).to_array()
    expected[:3, 3] = [1, 2, 3]
    close(m, expected)
    assert m.m03 == 1.0 and m.get_element(2, 3) == 3.0
    q, r3, t = Quat4d(), Matrix3d(), Vector3d()
    m.get(q)
    close(q, [0, 0, math.sin(0.25), math.cos(0.25)])
    assert m.get(r3, t) == pytest.approx(2.0, abs=1e-12)
    close(r3, rotation("z", 0.5))
    assert tuple(t) == (1, 2, 3) and tuple(m.get(Vector3d())) == (1, 2, 3)
    assert m.get_scale() == pytest.approx(2.0, abs=1e-12)
    p = Point3d(1, 0, 0)
    m.transform(p)
    close(p, np.array(expected[:3, :3] @ [1, 0, 0]) + [1, 2, 3])
    v = Vector3d(1, 0, 0)
    m.transform(v)
    close(v, expected[:3, :3] @ [1, 0, 0])
    h = Vector4d(1, 0, 0, 0)
    m.transform(h)
    close(h, expected @ [1, 0, 0, 0])
    close(m.transform([0, 0, 0]), [1, 2, 3])
    inv = Matrix4d(m)
    inv.invert()
    close(inv, np.linalg.inv(expected))
    assert m.determinant() == pytest.approx(8.0, abs=1e-12)
    m.set_translation([0, 0, 0])
    m.set_scale(1.0)
    close(m.to_array()[:3, :3], rotation("z", 0.5))
    m.set_rotation(rotation("x", 0.2))
    close(m.to_array()[:3, :3], rotation("x", 0.2))
    m.rot_y(0.3)
    close(m.to_array()[:3, :3], rotation("y", 0.3))
    close(m.get_rotation_scale(), rotation("y", 0.3))
    n = Matrix4d(*range(16))
    n.transpose()
    assert n.m10 == 1.0
    assert Matrix4f(*range(16)).m33 == 15.0
    with pytest.raises(SingularMatrixException):
        Matrix4d().invert()
    with pytest.raises(ValueError, match="16 components"):
        Matrix4d([1, 2, 3, 4])


def test_camel_case_twins_exist():
    v, q, m = Vector3d(), Quat4d(), Matrix4d()
    for obj, names in ((v, ("lengthSquared", "scaleAdd", "epsilonEquals", "clampMin", "clampMax", "getX",
                            "setZ")),
                       (Point3d(), ("distanceSquared", "distanceL1", "distanceLinf")),
                       (q, ("mulInverse",)),
                       (m, ("setIdentity", "setZero", "getElement", "setElement", "getRow", "setColumn",
                            "rotX", "mulTransposeLeft", "setTranslation", "getRotationScale", "setRotation")),
                       (Matrix3d(), ("normalizeCP",)),
                       (AxisAngle4d(), ("getAngle", "setAngle"))):
        for name in names:
            assert callable(getattr(obj, name)), name
