"""Java's float arithmetic in the clamps and stored values ported from Java3D.

Java3D keeps spot angles, shininess, transparency, sizes, offsets and fog
density as ``float`` and its clamps compare floats
(``SpotLightRetained.initSpreadAngle``: ``spreadAngle > (float) Math.PI * 0.5f``;
``MaterialRetained.initShininess``: ``shininess < 1.0f`` / ``> 128.0f``).
Comparing the float32 value with a double bound instead turned
``setSpreadAngle(Math.PI / 2)`` (1.5707964f > 1.5707963267948966) into a point
light.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    AmbientLight,
    Appearance,
    BoundingSphere,
    BranchGroup,
    Color3f,
    ExponentialFog,
    LineAttributes,
    Material,
    Point3d,
    Point3f,
    PointAttributes,
    PointLight,
    PolygonAttributes,
    RenderingAttributes,
    SpotLight,
    Transform3D,
    TransformGroup,
    TransparencyAttributes,
    Vector3d,
    Vector3f,
    snapshot,
)
from scenegraph.utils.geometry import Primitive, Sphere

HALF_PI_F = np.float32(math.pi / 2)  # 1.5707964, what Java's (float) Math.PI / 2 is
PI_F = float(np.float32(math.pi))


# -- SpotLight spread angle ----------------------------------------------------------------------------
def test_half_pi_keeps_a_90_degree_cone():
    spot = SpotLight()
    spot.setSpreadAngle(math.pi / 2)
    assert spot.getSpreadAngle() == HALF_PI_F
    assert spot.getSpreadAngle() == 1.5707963705062866  # Java prints it as 1.5707964
    assert spot.getSpreadAngle() != PI_F


def test_half_pi_in_the_constructor_keeps_the_cone():
    spot = SpotLight(Color3f(1, 1, 1), Point3f(), Point3f(1, 0, 0), Vector3f(0, -1, 0), math.pi / 2, 0.0)
    assert spot.get_spread_angle() == HALF_PI_F


@pytest.mark.parametrize(
    ("angle", "expected"),
    [
        (float(HALF_PI_F), float(HALF_PI_F)),  # the float bound itself: not above it
        (float(np.nextafter(HALF_PI_F, np.float32(4.0))), PI_F),  # the next float: above, no cone
        (1.5707965, PI_F),  # rounds to the float above 1.5707964
        (0.5, float(np.float32(0.5))),
        (0.1, float(np.float32(0.1))),  # stored as Java's float
        (-0.0, -0.0),
        (-1e-30, 0.0),  # below 0 as a float (-1e-30f is not 0)
        (1e39, PI_F),  # (float) 1e39 is infinity: above the bound
    ],
)
def test_spread_angle_clamp_compares_in_float(angle, expected):
    spot = SpotLight()
    spot.set_spread_angle(angle)
    assert spot.get_spread_angle() == expected


# -- stored as Java floats -------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (50.3, float(np.float32(50.3))),
        (0.999999999, 1.0),  # rounds to 1.0f: not below 1
        (128.000001, 128.0),  # rounds to 128.0f: not above 128
        (128.01, 128.0),
        (0.5, 1.0),
        (1e39, None),  # infinite as a float: refused (see test_validation)
    ],
)
def test_shininess_clamps_the_float(value, expected):
    m = Material()
    if expected is None:
        with pytest.raises(ValueError, match="setShininess"):
            m.set_shininess(value)
        assert m.get_shininess() == 64.0
        return
    m.set_shininess(value)
    assert m.get_shininess() == expected


@pytest.mark.parametrize(
    ("component", "setter", "getter"),
    [
        (TransparencyAttributes, "setTransparency", "getTransparency"),
        (PointAttributes, "setPointSize", "getPointSize"),
        (LineAttributes, "setLineWidth", "getLineWidth"),
        (PolygonAttributes, "setPolygonOffset", "getPolygonOffset"),
        (PolygonAttributes, "setPolygonOffsetFactor", "getPolygonOffsetFactor"),
        (RenderingAttributes, "setAlphaTestValue", "getAlphaTestValue"),
    ],
)
def test_float_attributes_are_stored_as_java_floats(component, setter, getter):
    obj = component()
    getattr(obj, setter)(0.3)
    assert getattr(obj, getter)() == float(np.float32(0.3))


def test_fog_density_and_spot_concentration_are_java_floats():
    fog = ExponentialFog()
    fog.setDensity(0.1)
    assert fog.getDensity() == float(np.float32(0.1))
    spot = SpotLight()
    spot.setConcentration(0.1)
    assert spot.getConcentration() == float(np.float32(0.1))


def test_line_pattern_scale_factor_clamp_is_an_int_clamp():
    la = LineAttributes()
    for value, expected in [(0, 1), (1, 1), (15, 15), (16, 15), (10**12, 15)]:
        la.setPatternScaleFactor(value)
        assert la.getPatternScaleFactor() == expected


# -- what the π/2 cone lights ------------------------------------------------------------------------------
def _lit_sphere(y: float) -> TransformGroup:
    material = Material(Color3f(0.5, 0.5, 0.5), Color3f(0, 0, 0), Color3f(1, 1, 1), Color3f(0, 0, 0), 1.0)
    t = Transform3D()
    t.setTranslation(Vector3d(0.0, y, 0.0))
    tg = TransformGroup(t)
    tg.addChild(Sphere(0.3, Primitive.GENERATE_NORMALS, 32, Appearance(material=material)))
    return tg


def _frame(light) -> np.ndarray:
    bounds = BoundingSphere(Point3d(0, 0, 0), 100.0)
    light.setInfluencingBounds(bounds)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.setInfluencingBounds(bounds)
    root = BranchGroup()
    for node in (_lit_sphere(0.45), _lit_sphere(-0.45), light, ambient):
        root.addChild(node)
    return np.asarray(snapshot(root, size=(64, 64))).astype(int)


def _pixel(frame, x, y) -> np.ndarray:
    """The pixel showing world point (x, y, 0) (the z = 0 plane spans [-1, 1] in the reference view)."""
    n = frame.shape[0]
    return frame[min(n - 1, int((1.0 - y) / 2.0 * n)), min(n - 1, int((x + 1.0) / 2.0 * n))]


@pytest.mark.gl
def test_a_downward_half_pi_spot_leaves_a_sphere_above_it_dark():
    """SpotLight at (0, 0, 1) pointing down, spread π/2: it lights the half-space y < 0 only.

    The upper sphere (y >= 0.15) shows only the ambient term, 0.5 · 0.2 = 0.1
    (level 26); a PointLight in the same place lights it, and the spot lights
    the lower sphere.  Before the float comparison the spot had become a
    point light and lit both.
    """
    at = Point3f(0.0, 0.0, 1.0)
    spot = SpotLight(Color3f(1, 1, 1), at, Point3f(1, 0, 0), Vector3f(0, -1, 0), math.pi / 2, 0.0)
    spot_frame = _frame(spot)
    point_frame = _frame(PointLight(Color3f(1, 1, 1), at, Point3f(1, 0, 0)))
    ambient_only = round(0.5 * 0.2 * 255)
    upper, lower = (0.0, 0.5), (0.0, -0.5)
    assert np.all(np.abs(_pixel(spot_frame, *upper) - ambient_only) <= 1)
    assert np.all(_pixel(point_frame, *upper) > ambient_only + 100)
    assert np.all(_pixel(spot_frame, *lower) > ambient_only + 100)
    assert np.array_equal(_pixel(spot_frame, *lower), _pixel(point_frame, *lower))


def test_texture_float_parameters_are_java_floats():
    """Texture.setAnisotropicFilterDegree compares the float (0.99999999f == 1.0f is accepted, as in Java3D)."""
    from scenegraph import IllegalArgumentException, Texture2D

    texture = Texture2D(Texture2D.BASE_LEVEL, Texture2D.RGB, 4, 4)
    texture.setAnisotropicFilterDegree(0.99999999)
    assert texture.getAnisotropicFilterDegree() == 1.0
    with pytest.raises(IllegalArgumentException, match="setAnisotropicFilterDegree"):
        texture.setAnisotropicFilterDegree(0.9999)
    for setter in (texture.setMinimumLOD, texture.setMaximumLOD, texture.setAnisotropicFilterDegree):
        with pytest.raises(IllegalArgumentException, match="not finite"):
            setter(float("nan"))
    assert texture.getAnisotropicFilterDegree() == 1.0
