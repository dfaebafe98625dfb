"""Lit fidelity: cone_lit and sphere_lit against the PNGs rendered by the real Java3D 1.5.2.

The scenes (``tests/data/java3d/SCENES.md``) are rebuilt through the
Java3D-style API exactly as the references were made: ``Canvas3D(
SimpleUniverse.getPreferredConfiguration(), True)`` on a 1280x1024 px /
0.361244 m x 0.288996 m Screen3D, a 256x256 ``FORMAT_RGB`` off-screen buffer,
``SimpleUniverse`` + ``setNominalViewingTransform()``, and a compiled content
BranchGroup holding ``TransformGroup(rotX(π/6))`` -> ``Cone(0.3, 0.6,
GENERATE_NORMALS, ap)`` (or ``Sphere(0.4, GENERATE_NORMALS, ap)``) where ``ap``
has a ``Material()`` with diffuse (0.8, 0.3, 0.3), specular (1, 1, 1),
shininess 64, plus the "standard lights": ``DirectionalLight(white, (-1, -1,
-1))`` and ``AmbientLight((0.2, 0.2, 0.2))``, both bounded by
``BoundingSphere((0, 0, 0), 100)``.

Tolerance (the issue's): mean absolute error <= 2 of 255 over all channels
and at most 2 % of the pixels off by more than 32 in some channel.  Lighting
is evaluated per vertex (Gouraud) with OpenGL's fixed-function equation in
eye space, non-local viewer, separate specular, colours clamped, no gamma -
what Java3D asks of OpenGL - so on the same rasteriser the frames should
match to rounding.

Measured on the project's standard machine (Mesa 22.3.6 llvmpipe, EGL; the
references were drawn by Java3D's fixed-function pipeline on the same Mesa
llvmpipe under Xvfb), 256x256 = 65,536 pixels:

* ``cone_lit``: MAE 0.0000, 0 px > 32 (0.000 %), 0 px differ at all;
* ``sphere_lit``: MAE 0.000005 (1/196,608), 0 px > 32 (0.000 %), 1 px differs, by 1 level
  in one channel (float rounding of one interpolated colour).

``test_measured_figures`` prints the figures (``pytest -rP``).  On llvmpipe,
``test_near_exact_on_llvmpipe`` also holds the frames to at most 0.1 % of the
pixels differing at all, by at most 2 levels, which catches shading errors
far below the issue's bounds (a wrong specular exponent, a gamma, a missing
ambient term or per-pixel instead of per-vertex lighting all fail it).  That
near-exactness holds on Mesa llvmpipe only (another GPU's lighting arithmetic
and rounding can move many pixels by a level or more): the test carries
``@pytest.mark.gl(renderer="llvmpipe")``, and the plugin skips it, with the
reason, where the GL renderer string does not contain "llvmpipe".  The
issue's bounds hold on any conformant OpenGL (plain ``@pytest.mark.gl``).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from scenegraph import (
    AmbientLight,
    Appearance,
    BoundingSphere,
    BranchGroup,
    Color3f,
    DirectionalLight,
    Material,
    Point3d,
    Transform3D,
    TransformGroup,
    Vector3f,
)
from scenegraph.view.canvas import Canvas3D
from scenegraph.components.image_component import ImageComponent, ImageComponent2D
from scenegraph.utils.geometry import Cone, Primitive, Sphere
from scenegraph.utils.universe import SimpleUniverse
from scenegraph.testing.assertions import assert_image_matches, image_difference, load_image

JAVA3D = Path(__file__).resolve().parents[1] / "data" / "java3d"
MAX_MEAN_ERROR = 2.0  # of 255
TOLERANCE = 32 / 255  # a pixel is "off" when a channel differs by more than 32
MAX_FRACTION = 0.02  # 2 % of the pixels
SCENES = ("cone_lit", "sphere_lit")


def standard_lights(root: BranchGroup) -> None:
    """SCENES.md's standard lights, children of the root BranchGroup."""
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(-1.0, -1.0, -1.0))
    light.setInfluencingBounds(bounds)
    root.addChild(light)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.setInfluencingBounds(bounds)
    root.addChild(ambient)


def lit_appearance() -> Appearance:
    ap = Appearance()
    material = Material()
    material.setDiffuseColor(Color3f(0.8, 0.3, 0.3))
    material.setSpecularColor(Color3f(1.0, 1.0, 1.0))
    material.setShininess(64.0)
    ap.setMaterial(material)
    return ap


def build(name: str) -> BranchGroup:
    root = BranchGroup()
    t = Transform3D()
    t.rotX(math.pi / 6)
    tg = TransformGroup(t)
    ap = lit_appearance()
    if name == "cone_lit":
        tg.addChild(Cone(0.3, 0.6, Primitive.GENERATE_NORMALS, ap))
    else:
        tg.addChild(Sphere(0.4, Primitive.GENERATE_NORMALS, ap))
    root.addChild(tg)
    standard_lights(root)
    root.compile()
    return root


def render_like_java3d(name: str) -> np.ndarray:
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    screen = canvas.getScreen3D()
    screen.setSize(1280, 1024)
    screen.setPhysicalScreenWidth(1280 * 0.0254 / 90)
    screen.setPhysicalScreenHeight(1024 * 0.0254 / 90)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256))
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build(name))
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return np.asarray(canvas.getOffScreenBuffer().getImage())
    finally:
        universe.cleanup()


@pytest.fixture(scope="module")
def frames():
    return {name: render_like_java3d(name) for name in SCENES}


@pytest.mark.gl
@pytest.mark.parametrize("name", SCENES)
def test_matches_java3d(name, frames, tmp_path):
    assert frames[name].shape == (256, 256, 3)
    assert_image_matches(
        frames[name],
        JAVA3D / f"{name}.png",
        tolerance=TOLERANCE,
        max_fraction=MAX_FRACTION,
        max_mean_error=MAX_MEAN_ERROR,
        output_dir=tmp_path,
        update=False,  # never rewrite the references
    )


@pytest.mark.gl
@pytest.mark.parametrize("name", SCENES)
def test_measured_figures(name, frames, record_property):
    reference = load_image(JAVA3D / f"{name}.png")
    loose = image_difference(frames[name], reference, TOLERANCE)
    exact = image_difference(frames[name], reference, 0.0)
    record_property(f"{name}_mae", loose.mean_abs_error)
    record_property(f"{name}_pixels_over_32", loose.differing_pixels)
    from scenegraph.backend import gl_info

    info = gl_info()
    record_property("gl_renderer", f"{info['renderer']} {info['version']}")
    print(
        f"{name}: MAE {loose.mean_abs_error:.5f}, {loose.differing_pixels} px > 32 "
        f"({100 * loose.differing_fraction:.3f} %), {exact.differing_pixels} px differ at all "
        f"[{info['renderer']}, {info['version']}]"
    )
    assert loose.mean_abs_error <= MAX_MEAN_ERROR and loose.differing_fraction <= MAX_FRACTION


@pytest.mark.gl
def test_the_scenes_are_lit_not_blank(frames):
    """Guards against a trivially matching frame: both show a shaded red object with a highlight."""
    for name in SCENES:
        frame = frames[name].astype(int)
        covered = frame.sum(axis=2) > 0
        assert covered.sum() > 3000, name
        red = frame[covered]
        assert (red[:, 0] >= red[:, 1]).all() and len(np.unique(red[:, 0])) > 40, name  # Gouraud gradient
    assert frames["sphere_lit"].max() == 255  # the specular highlight saturates red


@pytest.mark.gl(renderer="llvmpipe")  # near-exact lit colours: llvmpipe's per-vertex lighting and rounding
@pytest.mark.parametrize("name", SCENES)
def test_near_exact_on_llvmpipe(name, frames):
    reference = load_image(JAVA3D / f"{name}.png")
    diff = np.abs(frames[name].astype(int) - reference.astype(int))
    assert (diff.max(axis=2) > 0).mean() <= 0.001 and diff.max() <= 2, image_difference(
        frames[name], reference, 0.0
    ).summary()
