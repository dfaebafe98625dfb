"""Transform3D: vectors computed by running Java3D's Transform3D, analytic identities and Java3D-verified regressions.

Those figures carry ~6 significant digits and are compared at 1e-5;
analytically derived values are compared at 1e-12.  The "JAVA" vectors were
produced by running javax.media.j3d.Transform3D / javax.vecmath (Java3D
1.5.2, whose Transform3D classification and SVD code is the 1.6.2 code) on
the inputs below; the port reproduces them bit for bit.
"""

import copy
import math
import pickle

import numpy as np
import pytest

from scenegraph.exceptions import SingularMatrixException
from scenegraph.math.transform3d import Transform3D
from scenegraph.math.vecmath import (
    AxisAngle4d, Matrix3d, Matrix4d, Point3d, Point3f, Quat4d, Quat4f, Vector3d, Vector3f, Vector4d,
)

T = Transform3D
ID, SC, TR, OR, RI, CO, AF, NEG, ZE = (T.IDENTITY, T.SCALE, T.TRANSLATION, T.ORTHOGONAL, T.RIGID,
                                       T.CONGRUENT, T.AFFINE, T.NEGATIVE_DETERMINANT, T.ZERO)


def close(a, b, tol=1e-12):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), rtol=0, atol=tol)


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    m = {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
         "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
    out = np.eye(4)
    out[:3, :3] = m
    return out


def made(*steps):
    t = T()
    for name, *args in steps:
        getattr(t, name)(*args)
    return t


# -- constants and classification ------------------------------------------------------------
def test_type_constants():
    assert (T.ZERO, T.IDENTITY, T.SCALE, T.TRANSLATION, T.ORTHOGONAL, T.RIGID, T.CONGRUENT, T.AFFINE,
            T.NEGATIVE_DETERMINANT) == (0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80, 0x100)


TYPE_TABLE = [
    ("identity", T(), ID | SC | TR | OR | RI | CO | AF, ID),
    ("translation", made(("set_translation", Vector3d(1, 2, 3))), TR | RI | CO | AF, TR),
    ("set(2.0)", made(("set", 2.0)), SC | CO | AF, SC),
    ("setScale(1,2,3)", made(("set_scale", Vector3d(1, 2, 3))), AF, AF),
    ("rotX", made(("rot_x", math.pi / 2)), OR | RI | CO | AF, OR),
    ("rotY", made(("rot_y", math.pi / 2)), OR | RI | CO | AF, OR),
    ("rotZ", made(("rot_z", math.pi / 2)), OR | RI | CO | AF, OR),
    ("setEuler", made(("set_euler", Vector3d(0.1, 0.2, 0.3))), OR | RI | CO | AF, OR),
    ("set(AxisAngle)", made(("set", AxisAngle4d(0, 1, 0, 1.0))), OR | RI | CO | AF, OR),
    ("set(Quat)", made(("set", Quat4d(0, 1, 0, 1.0))), OR | RI | CO | AF, OR),
    ("rot+trans+scale",
     made(("rot_z", math.pi / 2), ("set_translation", Vector3d(1, 0, 0)), ("set_scale", 2.0)), CO | AF, CO),
    ("set(-1.0)", made(("set", -1.0)), SC | CO | AF | NEG, SC),
    ("setZero", made(("set_zero",)), ZE, ZE),
    ("shear", T([1, 0.5, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), AF, AF),
    ("projective row", T([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 0]), 0, 0),
    ("perspective", made(("perspective", math.pi / 4, 4 / 3, 0.1, 10)), 0, 0),
    ("frustum", made(("frustum", -1, 1, -1, 1, 1, 10)), 0, 0),
    ("ortho", made(("ortho", -1, 1, -1, 1, 1, 10)), AF, AF),
    ("lookAt", made(("look_at", Point3d(0, 0, 5), Point3d(0, 0, 0), Vector3d(0, 1, 0))),
     TR | RI | CO | AF, TR),
    # quirks verified against Java3D's Transform3D
    ("diag(-1,1,1)", T(np.diag([-1.0, 1, 1, 1])), 0x1F0, OR),
    ("diag(-1,-1,1)", T(np.diag([-1.0, -1, 1, 1])), 0xF0, OR),
    ("diag(-1,-1,1)+t", T([-1, 0, 0, 5, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), 0xE8, TR),
    ("diag(2,2,2)", T(np.diag([2.0, 2, 2, 1])), 0xC4, SC),
    # same matrix as set(-1.0), loaded as an array: RIGID (history-dependent classification)
    ("diag(-1,-1,-1)", T(np.diag([-1.0, -1, -1, 1])), OR | RI | CO | AF | NEG, OR),
]


@pytest.mark.parametrize("name,t,type_,best", TYPE_TABLE, ids=[r[0] for r in TYPE_TABLE])
def test_type_table(name, t, type_, best):
    assert t.get_type() == type_
    assert t.getBestType() == best


def test_best_type_none_and_determinant_sign():
    t = T([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 0])
    assert t.get_best_type() == 0
    assert T(np.diag([-1.0, 1, 1, 1])).get_determinant_sign() is False
    assert T().get_determinant_sign() is True
    nan = T([float("nan")] * 16)
    assert nan.get_determinant_sign() is True and not nan.is_affine()


def test_is_affine_tolerance():
    assert T([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 + 5e-6]).is_affine()
    assert not T([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 2e-5, 1]).is_affine()
    assert not T([1, 0, 0, float("inf"), 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]).is_affine()
    assert not T([1, 0, 0, float("nan"), 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]).is_affine()
    # finite values whose sum overflows to inf are still finite (the quick sum is then checked value by value)
    assert T([1e308, 0, 0, 1e308, 0, 1e308, 0, 1e308, 0, 0, 1, 0, 0, 0, 0, 1]).is_affine()
    assert not T([1e308, 0, 0, 1e308, 0, 1e308, 0, float("-inf"), 0, 0, 1, 0, 0, 0, 0, 1]).is_affine()


def test_ndarray_constructor_copies_into_a_c_ordered_matrix():
    a = np.arange(16, dtype=np.float64).reshape(4, 4)
    a[3] = (0, 0, 0, 1)
    for source in (a, a.T.copy().T):  # C- and Fortran-ordered
        t = T(source)
        assert t._m.flags.c_contiguous and not np.shares_memory(t._m, source)
        assert np.array_equal(t.to_array(), source)
        source_before = source.copy()
        t.set_identity()
        assert np.array_equal(source, source_before)


# -- Java3D numeric vectors ----------------------------------------------------------------------
def test_perspective_vector():
    t = made(("perspective", math.pi / 4, 4 / 3, 0.1, 10))
    m = t.to_array()
    close([m[0, 0], m[1, 1], m[2, 2], m[2, 3], m[3, 2]], [2.41421, 3.21895, 1.02020, 0.202020, -1], 1e-5)
    cot = 1 / math.tan(math.pi / 8)
    exact = np.zeros((4, 4))
    exact[0, 0], exact[1, 1], exact[3, 2] = cot, cot * 4 / 3, -1
    exact[2, 2], exact[2, 3] = 10.1 / 9.9, 2 / 9.9
    close(m, exact)


def test_frustum_vector():
    m = made(("frustum", -1, 1, -1, 1, 1, 10)).to_array()
    close([m[0, 0], m[1, 1], m[2, 2], m[2, 3]], [1, 1, 1.22222, 2.22222], 1e-5)
    exact = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 11 / 9, 20 / 9], [0, 0, -1, 0]])
    close(m, exact)
    m = made(("frustum", -1, 3, -2, 1, 0.5, 7)).to_array()
    close(m, [[0.25, 0, 0.5, 0], [0, 1 / 3, -1 / 3, 0], [0, 0, 7.5 / 6.5, 7 / 6.5], [0, 0, -1, 0]])


def test_ortho_vector():
    m = made(("ortho", -1, 1, -1, 1, 1, 10)).to_array()
    close([m[2, 2], m[2, 3]], [0.222222, 1.22222], 1e-5)
    close(m, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 2 / 9, 11 / 9], [0, 0, 0, 1]])
    m = made(("ortho", 0, 4, -1, 3, 2, 6)).to_array()
    close(m, [[0.5, 0, 0, -1], [0, 0.5, 0, -0.5], [0, 0, 0.5, 2], [0, 0, 0, 1]])


def test_look_at_vector_and_inverse_places_eye():
    t = made(("look_at", Point3d(1, 2, 3), Point3d(0, 0, 0), Vector3d(0, 1, 0)))
    m = t.to_array()
    close(m[:3], [[0.948683, 0, -0.316228, 0], [-0.169031, 0.845154, -0.507093, 0],
                  [0.267261, 0.534522, 0.801784, -3.74166]], 1e-5)
    f = np.array([1, 2, 3]) / math.sqrt(14)
    side = np.cross([0, 1, 0], f)
    side /= np.linalg.norm(side)
    close(m[:3, :3], [side, np.cross(f, side), f])
    close(m[:3, 3], -m[:3, :3] @ [1, 2, 3])
    inv = T(t)
    inv.invert()
    close(inv.transform(Point3d(0, 0, 0)), [1, 2, 3])
    direction = Vector3d(0, 0, -1)
    inv.transform(direction)  # the eye looks down -Z: towards the center
    close(direction, -f)
    t5 = made(("look_at", Point3d(0, 0, 5), Point3d(0, 0, 0), Vector3d(0, 1, 0)))
    close(t5.translation, [0, 0, -5])


def test_get_quat_translation_returns_scale():
    t = made(("rot_y", 0.7), ("set_scale", 2.5), ("set_translation", Vector3d(4, 5, 6)))
    q, v = Quat4d(), Vector3d()
    s = t.get(q, v)
    close(q, [0, 0.3428978, 0, 0.9393727], 1e-7)
    close(q, [0, math.sin(0.35), 0, math.cos(0.35)])
    close(v, [4, 5, 6])
    assert abs(s - 2.5) < 1e-12
    m3 = Matrix3d()
    assert abs(t.get(m3, [0.0, 0.0, 0.0]) - 2.5) < 1e-12
    close(m3, rot("y", 0.7)[:3, :3])


def test_get_scale_of_nonuniform_scale():
    t = made(("set_scale", Vector3d(1, 2, 3)))
    assert t.get_scale() == 3.0
    v = Vector3d()
    assert t.getScale(v) is v
    assert tuple(v) == (1.0, 2.0, 3.0)


def test_distance_scale_uses_cached_scales_like_java():
    assert T(np.diag([1.0, 2.0, 3.0, 1.0]))._distance_scale() == 3.0
    t = made(("set_scale", Vector3d(-1, 2, 3)))
    assert t._distance_scale() == 3.0
    s = Vector3d()
    t.get_scale(s)
    assert tuple(s) == (-1.0, 2.0, 3.0)  # Java returns the cached (signed) scales


def test_singular_invert_raises():
    t = T()
    t.set_zero()
    with pytest.raises(SingularMatrixException):
        t.invert()
    with pytest.raises(ArithmeticError):
        T().invert(T(np.diag([1.0, 0.0, 1.0, 1.0])))
    with pytest.raises(SingularMatrixException):
        T().invert(np.zeros((4, 4)))


# -- Java-verified regressions (bit-exact) ------------------------------------------------------
DR = [0.39806804630419473, -0.9156683791022788, 0.055616994019516135, 1.0, 1.5642160764365407,
      0.6141414518994451, -1.0844622369065307, 2.0, 1.438276615812609, 0.7780301401566924, 2.5151599307826107,
      3.0, 0.0, 0.0, 0.0, 1.0]
RAND0 = [-1.4238250364546312, 1.2637284581291104, -0.8706617379590857, -1.95286306301219, -0.2591732349343976,
         -0.07534330701052097, -0.740884652085609, 2.347409654378852, -1.3677927017829434, 0.6488928021930399,
         0.361058113054895, 0.9684969057519236, 0.0, 0.0, 0.0, 1.0]


def test_java_svd_scale_factoring_quirks():
    # diag(1,2,3)·R: Java's svdReorder pairs the scales with columns by magnitude rank.
    t = T(DR)
    s = Vector3d()
    t.get_scale(s)
    assert tuple(s) == (2.0, 3.000000000000001, 1.0)
    m3 = Matrix3d()
    T(DR).get(m3)
    assert m3.to_array().ravel().tolist() == [
        -0.915668379102279, 0.3980680463041947, 0.055616994019516204, 0.30707072594972273, 0.7821080382182708,
        -0.5422311184532652, 0.25934338005223084, 0.47942553860420306, 0.838386643594204]


def test_java_general_matrix_vectors():
    t = T(RAND0)
    assert t.get_scale() == 2.4810100028637216
    q, v = Quat4d(), Vector3d()
    assert T(RAND0).get(q, v) == 2.4810100028637216
    assert tuple(q) == (0.4447629205680524, 0.24100840161190654, -0.7747843081601665, 0.3792231146291345)
    t = T(RAND0)
    t.normalize()
    assert t.get([0.0] * 16) == [
        -0.7858637581112231, 0.8526706970271641, -0.18992224390070114, -1.95286306301219,
        -0.9260345914977706, -0.6338661282069757, -0.26657731055780104, 2.347409654378852,
        -2.1633974954563264, -0.03841228321341647, 0.18309756762574828, 0.9684969057519236,
        0.0, 0.0, 0.0, 1.0]
    t = T(RAND0)
    t.set_scale(2.5)
    assert t.get_type() == AF and t.get_scale() == 2.5
    t = T(RAND0)
    t.mul(t)
    assert t.to_array().ravel()[:4].tolist() == [2.890637912765143, -2.459507834069723, -0.010966522459024353,
                                                 2.950927442827652]


def test_java_inverse_paths():
    nearly = T([1, 2, 3, 0, 2, 4, 6.0000001, 0, 1, 0, 1, 0, 0, 0, 0, 1])  # affine, falls back to LU
    nearly.invert()
    close(nearly.to_array()[0, :3], [1.9999999943913735e7, -9999999.971956868, 1.0], 1e-5)
    proj = T([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0.2, -1, 0.5])
    proj.invert()
    close(proj.to_array(), [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-0.2, -0.4, 2, 2]])
    assert proj.get_type() == 0


# -- rotations and composition --------------------------------------------------------------
@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_rot_matrices(axis):
    t = T()
    t.set_translation([9, 9, 9])
    getattr(t, "rot" + axis.upper())(0.4)  # replaces the whole matrix
    close(t.to_array(), rot(axis, 0.4))


def test_set_euler_order_is_z_y_x():
    t = made(("set_euler", Vector3d(0.3, -0.7, 1.2)))
    close(t.to_array(), rot("z", 1.2) @ rot("y", -0.7) @ rot("x", 0.3))
    composed = made(("rot_z", 1.2))
    composed.mul(made(("rot_y", -0.7)))
    composed.mul(made(("rot_x", 0.3)))
    close(t.to_array(), composed.to_array())


def test_mul_order_and_forms():
    a = made(("rot_z", math.pi / 2))
    b = made(("set", Vector3d(1, 0, 0)))
    ab = T(a)
    ab.mul(b)  # this = this · b: translate first, then rotate
    close(ab.transform(Point3d(0, 0, 0)), [0, 1, 0])
    c = T()
    c.mul(b, a)  # c = b · a: rotate first, then translate
    close(c.transform(Point3d(0, 0, 0)), [1, 0, 0])
    close(ab.to_array(), a.to_array() @ b.to_array())
    s = T(b)
    s.mul(2.0)
    close(s.to_array(), 2 * b.to_array())
    s.mul(0.5, a)
    close(s.to_array(), 0.5 * a.to_array())
    n = T(a)
    n.mul(np.diag([2.0, 2, 2, 1]))  # a plain matrix is accepted as t1
    close(n.to_array(), a.to_array() @ np.diag([2.0, 2, 2, 1]))


def test_mul_inverse_and_transpose_products():
    a = made(("rot_x", 0.3), ("set_translation", [1, 2, 3]), ("set_scale", 1.5))
    b = made(("set_euler", [0.2, 0.4, -0.1]), ("set_translation", [-1, 0, 2]))
    t = T(a)
    t.mul_inverse(b)
    close(t.to_array(), a.to_array() @ np.linalg.inv(b.to_array()))
    t.mulInverse(a, b)
    close(t.to_array(), a.to_array() @ np.linalg.inv(b.to_array()))
    A, B = a.to_array(), b.to_array()
    t.mul_transpose_left(a, b)
    close(t.to_array(), A.T @ B)
    t.mul_transpose_right(a, b)
    close(t.to_array(), A @ B.T)
    t.mul_transpose_both(a, b)
    close(t.to_array(), A.T @ B.T)


def test_invert_then_mul_is_identity():
    rng = np.random.default_rng(7)
    for _ in range(20):
        m = np.eye(4)
        m[:3] = rng.normal(size=(3, 4))
        t, inv = T(m), T(m)
        inv.invert()
        prod = T()
        prod.mul(t, inv)
        close(prod.to_array(), np.eye(4), 1e-9)
        close(inv.to_array(), np.linalg.inv(m), 1e-9)
    general = rng.normal(size=(4, 4))
    t = T(general)
    t.invert()
    close(t.to_array(), np.linalg.inv(general), 1e-9)


def test_invert_into_and_from():
    a = made(("rot_y", 0.5), ("set_translation", [1, 2, 3]))
    inv = T()
    inv.invert(a)
    close(inv.to_array(), np.linalg.inv(a.to_array()))
    assert inv.get_type() == RI | CO | AF


def test_transpose_determinant_add_sub():
    m = np.arange(1.0, 17.0).reshape(4, 4)
    t = T(m)
    t.transpose()
    close(t.to_array(), m.T)
    u = T()
    u.transpose(m)
    close(u.to_array(), m.T)
    r = made(("rot_x", 0.2), ("set_scale", 2.0))
    assert abs(r.determinant() - 8.0) < 1e-12
    g = np.array([[2.0, 1, 0, 0], [1, 3, 0, 1], [0, 0, 1, 0], [1, 0, 0, 2]])
    assert abs(T(g).determinant() - np.linalg.det(g)) < 1e-12
    s = T(m)
    s.add(m)
    close(s.to_array(), 2 * m)
    s.sub(m, np.eye(4))
    close(s.to_array(), m - np.eye(4))
    s.scale_add(2.0, m)
    close(s.to_array(), 2 * (m - np.eye(4)) + m)


# -- points, vectors, normals ----------------------------------------------------------------
def test_transform_points_vectors_and_4d():
    t = made(("rot_z", math.pi / 2), ("set_translation", Vector3d(1, 2, 3)))
    p = Point3d(1, 0, 0)
    assert t.transform(p) is p
    close(p, [1, 3, 3])
    v = Vector3d(1, 0, 0)
    t.transform(v)
    close(v, [0, 1, 0])  # vectors ignore the translation
    out = Point3d()
    src = Point3d(0, 1, 0)
    assert t.transform(src, out) is out
    close(out, [0, 2, 3])
    close(src, [0, 1, 0])
    h = Vector4d(1, 0, 0, 0.5)
    t.transform(h)
    close(h, [0.5, 2, 1.5, 0.5])
    pf = Point3f(0.1, 0.2, 0.3)
    t.transform(pf)
    assert pf.x == float(np.float32(1 - 0.2)) and pf.z == float(np.float32(3.3))


def test_transform_plain_sequences_are_points():
    t = made(("set_scale", 2.0), ("set_translation", [1, 1, 1]))
    r = t.transform([1, 2, 3])
    assert isinstance(r, np.ndarray)
    close(r, [3, 5, 7])
    close(t.transform((1, 2, 3, 0)), [2, 4, 6, 0])
    close(t.transform(np.array([[1, 2, 3], [0, 0, 0]])), [[3, 5, 7], [1, 1, 1]])
    close(t.transform_vector([1, 2, 3]), [2, 4, 6])
    close(t.transform_point(Vector3d(1, 2, 3)), [3, 5, 7])
    out = [0.0, 0.0, 0.0]
    assert t.transform([0, 0, 0], out) is out and out == [1.0, 1.0, 1.0]
    with pytest.raises(ValueError, match="point"):
        t.transform([1, 2])


def test_transform_normal_is_inverse_transpose():
    t = made(("set_scale", Vector3d(1, 4, 1)), ("set_translation", [5, 5, 5]))
    tangent = Vector3d(1, -1, 0)
    normal = Vector3d(1, 1, 0)
    t.transform(tangent)
    n = t.transform_normal(normal, Vector3d())
    assert abs(n.dot(tangent)) < 1e-12
    close(n, [1, 0.25, 0])
    close(t.transform_normal([0, 0, 2]), [0, 0, 2])
    with pytest.raises(SingularMatrixException):
        made(("set_scale", Vector3d(1, 0, 1))).transform_normal([0, 1, 0])


# -- rotation, scale and translation components ----------------------------------------------
def test_set_rotation_keeps_scale_and_translation():
    t = made(("rot_x", 0.3), ("set_scale", 2.0), ("set_translation", Vector3d(1, 2, 3)))
    rotations = (Quat4d(0, 0, math.sin(0.4), math.cos(0.4)), AxisAngle4d(0, 0, 1, 0.8), rot("z", 0.8)[:3, :3])
    for rotation in rotations:
        u = T(t)
        u.set_rotation(rotation)
        expected = rot("z", 0.8)
        expected[:3, :3] *= 2.0
        expected[:3, 3] = [1, 2, 3]
        close(u.to_array(), expected)
        assert abs(u.get_scale() - 2.0) < 1e-12
    with pytest.raises(TypeError, match="ambiguous"):
        t.set_rotation([0, 0, 0, 1])


def test_set_scale_keeps_rotation_and_translation():
    t = made(("set_euler", Vector3d(0.1, 0.2, 0.3)), ("set_translation", [4, 5, 6]))
    r = t.to_array()[:3, :3].copy()
    t.set_scale(3.0)
    close(t.to_array()[:3, :3], 3 * r)
    close(t.translation, [4, 5, 6])
    t.set_scale(Vector3d(1, 2, 3))
    close(t.to_array()[:3, :3], r @ np.diag([1, 2, 3]))
    s = Vector3d()
    t.get_scale(s)
    close(s, [1, 2, 3])
    m3 = Matrix3d()
    t.get(m3)
    close(m3, r)


def test_set_translation_keeps_rest():
    t = made(("rot_y", 1.0), ("set_scale", 2.0))
    before = t.to_array()
    t.setTranslation(np.array([1.0, -2.0, 0.5]))
    after = t.to_array()
    close(after[:3, :3], before[:3, :3])
    close(after[:3, 3], [1, -2, 0.5])


@pytest.mark.parametrize("axis,expected", [("x", (1, 0, 0, 0)), ("y", (0, 1, 0, 0)), ("z", (0, 0, 1, 0))])
def test_quaternion_of_180_degree_rotations(axis, expected):
    t = T()
    getattr(t, "rot_" + axis)(math.pi)
    q = Quat4d()
    t.get(q)
    close(q, expected)
    back = T()
    back.set(q)
    close(back.to_array(), t.to_array(), 1e-15)


def test_quaternion_round_trips():
    c = math.sqrt(0.5)
    for axis, angle in (((1, 1, 0), math.pi), ((0, 1, 1), math.pi), ((1, 2, 3), 0.7), ((-1, 0.5, 2), 2.9),
                        ((0, 0, 1), 0.0)):
        t = made(("set", AxisAngle4d(*axis, angle)))
        q = Quat4d()
        t.get(q)
        back = made(("set", q))
        close(back.to_array(), t.to_array())
        n = np.array(axis, dtype=float) / np.linalg.norm(axis)
        expected = np.append(n * math.sin(angle / 2), math.cos(angle / 2))
        if expected[3] < 0 or (abs(expected[3]) < 1e-12 and np.dot(expected[:3], list(q)[:3]) < 0):
            expected = -expected
        close(q, expected)
    t = made(("set", AxisAngle4d(1, 1, 0, math.pi)))
    q = Quat4d()
    t.get(q)
    close(q, [c, c, 0, 0])


def test_axis_angle_zero_axis_is_identity():
    t = made(("set_translation", [1, 2, 3]))
    t.set(AxisAngle4d(0, 0, 0, 1.0))
    assert t == T() and t.get_type() & ID
    r = made(("set_scale", 2.0))
    r.set_rotation(AxisAngle4d(0, 0, 0, 1.0))
    close(r.to_array(), np.diag([2.0, 2, 2, 1]))


def test_set_overloads():
    t = T()
    t.set(2.0, Vector3d(1, 2, 3))  # translation not scaled
    close(t.to_array(), [[2, 0, 0, 1], [0, 2, 0, 2], [0, 0, 2, 3], [0, 0, 0, 1]])
    t.set(Vector3d(1, 2, 3), 2.0)  # translation scaled
    close(t.to_array(), [[2, 0, 0, 2], [0, 2, 0, 4], [0, 0, 2, 6], [0, 0, 0, 1]])
    t.set([1, 2, 3])
    close(t.to_array(), [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    t.set(rot("x", 0.5)[:3, :3])
    close(t.to_array(), rot("x", 0.5))
    m3 = Matrix3d()
    m3.rot_y(0.25)
    t.set(m3, Vector3d(1, 2, 3), 2.0)
    expected = rot("y", 0.25)
    expected[:3, :3] *= 2
    expected[:3, 3] = [1, 2, 3]
    close(t.to_array(), expected)
    q = Quat4d(0, math.sin(0.125), 0, math.cos(0.125))
    close(T(q, Vector3d(1, 2, 3), 2.0).to_array(), expected)
    close(T(m3, [1, 2, 3], 2.0).to_array(), expected)
    t.set(Matrix4d(expected.ravel().tolist()))
    close(t.to_array(), expected)
    t.set(*range(16))
    close(t.to_array(), np.arange(16.0).reshape(4, 4))
    t.set_non_uniform_scale(1, 2, 3)
    close(t.to_array(), np.diag([1.0, 2, 3, 1]))
    with pytest.raises(TypeError, match="ambiguous"):
        t.set([0, 0, 0, 1])


def test_set_quat_is_not_normalized_by_transform3d():
    q = Quat4d()
    q.x, q.w = 0.0, 2.0
    t = made(("set", q))
    close(t.to_array(), np.eye(4))  # w only: 1 - 0 terms, q not normalized but w doesn't enter the diagonal
    q.set(1.0, 0.0, 0.0, 1.0)  # set() does not normalize either
    t.set(q)
    close(t.to_array()[:3, :3], [[1, 0, 0], [0, -1, -2], [0, 2, -1]])


def test_get_overloads():
    t = made(("rot_x", 0.5), ("set_scale", 3.0), ("set_translation", [1, 2, 3]))
    m4 = t.get()
    assert isinstance(m4, Matrix4d)
    close(m4, t.to_array())
    flat = t.get([0.0] * 16)
    close(flat, t.to_array().ravel())
    arr = np.zeros((4, 4))
    assert t.get(arr) is arr
    close(arr, t.to_array())
    m3 = t.get(Matrix3d())
    close(m3, rot("x", 0.5)[:3, :3])  # normalized rotation
    close(t.get(Vector3d()), [1, 2, 3])
    close(t.get_rotation_scale(), 3 * rot("x", 0.5)[:3, :3])
    with pytest.raises(ValueError, match="matrix"):
        t.get([0.0] * 3)
    with pytest.raises(TypeError):
        t.get("x")


def test_normalize_and_normalize_cp():
    noisy = rot("z", 0.6) @ np.diag([2.0, 2.0, 2.0, 1])
    noisy[0, 1] += 1e-4
    noisy[:3, 3] = [1, 2, 3]
    t = T(noisy)
    t.normalize()  # SVD: columns orthogonal, the (SVD) scale kept
    r = t.to_array()[:3, :3]
    gram = r.T @ r
    close(gram - np.diag(np.diag(gram)), np.zeros((3, 3)), 1e-12)
    close(np.sqrt(np.diag(gram)), [2, 2, 2], 1e-4)
    close(t.translation, [1, 2, 3])
    t = T(noisy)
    t.normalizeCP()  # cross product: column 2 = column 0 x column 1
    r = t.to_array()[:3, :3]
    close([r[:, 2] @ r[:, 0], r[:, 2] @ r[:, 1]], [0, 0], 1e-12)
    close(np.linalg.norm(r, axis=0), [2, 2, 2], 1e-4)
    src = T(noisy)
    dst = T()
    dst.normalize(src)
    assert dst.get_type() & CO and src.to_array()[0, 1] == noisy[0, 1]


def test_auto_normalize():
    t = T()
    assert t.get_auto_normalize() is False
    t.set_auto_normalize(True)
    skew = np.eye(4)
    skew[0, 1] = 0.01
    t.mul(skew)  # normalized after the product: orthogonal columns (scale kept)
    r = t.to_array()[:3, :3]
    gram = r.T @ r
    close(gram - np.diag(np.diag(gram)), np.zeros((3, 3)), 1e-12)
    assert T(t).get_auto_normalize() is True


# -- Python conveniences and errors -------------------------------------------------------------
def test_constructors_and_value_semantics():
    m = rot("x", 0.3)
    a = T(m)
    assert a == T(m.tolist()) == T(m.ravel()) == T(*m.ravel()) == T(Matrix4d(m.ravel().tolist()))
    b = T(a)
    b.set_translation([1, 0, 0])
    assert a != b and a.equals(T(m)) and not a.equals(b)
    c = a.copy()
    assert c == a and c is not a and c._m is not a._m
    assert copy.copy(a) == a and copy.deepcopy(a) == a
    assert a.epsilon_equals(b, 1.0) and not a.epsilon_equals(b, 0.5)
    arr = a.to_array()
    arr[0, 0] = 99
    assert a.to_array()[0, 0] == 1.0
    assert np.asarray(a).shape == (4, 4)
    assert repr(T()).startswith("Transform3D([[1.0, 0.0, 0.0, 0.0]")
    assert str(T()).splitlines()[0] == "1.0, 0.0, 0.0, 0.0"
    with pytest.raises(TypeError):
        hash(a)
    fast = T._from_array(np.eye(4))
    assert fast.get_type() == T().get_type()
    scaled = made(("set", -1.0))
    clone = pickle.loads(pickle.dumps(scaled))
    assert clone == scaled and clone.get_type() == scaled.get_type() == SC | CO | AF | NEG


def test_properties():
    t = T()
    t.translation = (1, 2, 3)
    assert isinstance(t.translation, Vector3d) and tuple(t.translation) == (1, 2, 3)
    t.rotation = Quat4d(0, 0, math.sin(0.25), math.cos(0.25))
    close(t.rotation, [0, 0, math.sin(0.25), math.cos(0.25)])
    close(t.translation, [1, 2, 3])
    t.matrix = np.diag([2.0, 2, 2, 1])
    close(t.matrix, np.diag([2.0, 2, 2, 1]))
    t.matrix[0, 0] = 7  # a copy
    assert t.get_scale() == 2.0


def test_external_write_and_invalidate():
    t = T()
    assert t.get_type() & ID
    t._m[0, 3] = 5.0
    t._invalidate()
    assert t.get_best_type() == TR


def test_wrong_input_errors_name_the_argument():
    t = T()
    with pytest.raises(ValueError, match="trans must have 3 components, got 2"):
        t.set_translation([1, 2])
    with pytest.raises(ValueError, match="matrix must have 16 components"):
        T([1, 2, 3, 4, 5])
    with pytest.raises(TypeError, match="matrix"):
        T("identity")
    with pytest.raises(TypeError, match="euler"):
        t.set_euler(["a", "b", "c"])
    with pytest.raises(TypeError, match="angle"):
        t.rot_x("1.0")
    with pytest.raises(ValueError, match="eye"):
        t.look_at([0, 0], [0, 0, 0], [0, 1, 0])
    with pytest.raises(TypeError):
        T(1, 2)


def test_java_camel_case_twins():
    t = T()
    names = ("rotX", "rotY", "rotZ", "setTranslation", "setScale", "getScale", "setRotation", "setEuler",
             "mulInverse", "mulTransposeLeft", "normalizeCP", "getBestType", "getType", "getDeterminantSign",
             "setAutoNormalize", "getAutoNormalize", "lookAt", "setIdentity", "setZero", "setNonUniformScale",
             "setRotationScale", "getRotationScale", "epsilonEquals", "isAffine", "transformNormal")
    for name in names:
        assert callable(getattr(t, name)), name
    t.setTranslation(Vector3d(1, 2, 3))
    v = Vector3d()
    t.get(v)
    assert tuple(v) == (1, 2, 3)


def test_float_overloads_follow_java_float_arithmetic():
    t = T()
    t.set(Quat4f(0.1, 0.2, 0.3, 0.4))  # Java evaluates 1.0f - 2.0f*y*y ... in float
    assert all(float(np.float32(v)) == v for v in t.to_array()[:3, :3].ravel())
    q, v = Quat4f(), Vector3f()
    s = made(("rot_y", 0.7), ("set_scale", 2.5)).get(q, v)
    assert s == float(np.float32(s))
    close(q, [0, math.sin(0.35), 0, math.cos(0.35)], 1e-7)
