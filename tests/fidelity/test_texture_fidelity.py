"""Texture fidelity: texture_0 against the PNG rendered by the real Java3D 1.5.2.

The scene (``tests/data/java3d/SCENES.md``) is rebuilt through the
Java3D-style API exactly as the reference was made: ``Canvas3D(
SimpleUniverse.getPreferredConfiguration(), True)`` on a 1280x1024 px /
0.361244 m x 0.288996 m Screen3D, a 256x256 ``FORMAT_RGB`` off-screen buffer,
``SimpleUniverse`` + ``setNominalViewingTransform()``, and a compiled content
BranchGroup holding ``Sphere(0.4, Primitive.GENERATE_TEXTURE_COORDS, 50, ap)``,
where ``ap`` has ``new TextureLoader(".../checker.png", null).getTexture()``
(256x256, 8x8 red and white squares of 32 px, top-left red; an RGB texture,
BASE_LEVEL, min and mag filter BASE_LEVEL_LINEAR, WRAP) and ``new
TextureAttributes()`` (REPLACE), no Material: unlit, the texel colour
replaces the fragment colour.

Tolerance (the issue's): mean absolute error <= 1.5 of 255 over all channels
and at most 1.5 % of the pixels off by more than 32 in some channel.  Why it
holds: the sphere's vertices and texture coordinates are Java3D's own
(``tests/utils/test_primitives.py``; the lit sphere already matches to the pixel),
the camera is Java3D's, and the texture is sampled by the same rasteriser
with the state Java3D gives OpenGL (GL_REPLACE, GL_LINEAR, GL_REPEAT, the
image's first row at t = 1, perspective-correct projective lookup), so the
only differences left are texture sampling and filtering arithmetic: where
a pixel's bilinear weights round differently at a red/white edge, one channel
can move by a level or, at worst, by the full contrast of that edge - a
handful of pixels, far inside the bounds.

Measured on the project's standard machine (Mesa 22.3.6 llvmpipe, EGL; the
reference was drawn by Java3D's fixed-function pipeline on the same Mesa
llvmpipe under Xvfb), 256x256 = 65,536 pixels:

* ``texture_0``: MAE 0.00002 (4/196,608), 0 px > 32 (0.000 %), 2 px differ at all, each by
  1 level in green and blue (pixels (87, 110) and (87, 145), on the edge of a red square near
  the top of the sphere, where the bilinear blend of red and white rounds the other way).

``test_measured_figures`` prints the figures (``pytest -rP``).  On llvmpipe,
``test_near_exact_on_llvmpipe`` also holds the frame to at most 0.1 % of the
pixels differing at all, by at most 2 levels: a flipped image (t = 0 at the
top), nearest instead of linear filtering, clamping instead of wrapping or
a half-texel offset all fail it.  That near-exactness holds on Mesa llvmpipe
only (another GPU's filter weights round differently on every red/white
edge): the test carries ``@pytest.mark.gl(renderer="llvmpipe")``, and the
plugin skips it, with the reason, where the GL renderer string does not
contain "llvmpipe".  The issue's bounds hold on any conformant OpenGL
(plain ``@pytest.mark.gl``).
"""

from pathlib import Path

import numpy as np
import pytest

from scenegraph import Appearance, BranchGroup, TextureAttributes, TextureLoader
from scenegraph.view.canvas import Canvas3D
from scenegraph.components.image_component import ImageComponent, ImageComponent2D
from scenegraph.utils.geometry import Primitive, Sphere
from scenegraph.utils.universe import SimpleUniverse
from scenegraph.testing.assertions import assert_image_matches, image_difference, load_image

JAVA3D = Path(__file__).resolve().parents[1] / "data" / "java3d"
MAX_MEAN_ERROR = 1.5  # of 255
TOLERANCE = 32 / 255  # a pixel is "off" when a channel differs by more than 32
MAX_FRACTION = 0.015  # 1.5 % of the pixels
NAME = "texture_0"


def build() -> BranchGroup:
    root = BranchGroup()
    texture = TextureLoader(str(JAVA3D / "checker.png"), None).getTexture()
    ap = Appearance()
    ap.setTexture(texture)
    ap.setTextureAttributes(TextureAttributes())
    root.addChild(Sphere(0.4, Primitive.GENERATE_TEXTURE_COORDS, 50, ap))
    root.compile()
    return root


def render_like_java3d() -> np.ndarray:
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    screen = canvas.getScreen3D()
    screen.setSize(1280, 1024)
    screen.setPhysicalScreenWidth(1280 * 0.0254 / 90)
    screen.setPhysicalScreenHeight(1024 * 0.0254 / 90)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256))
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build())
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return np.asarray(canvas.getOffScreenBuffer().getImage())
    finally:
        universe.cleanup()


@pytest.fixture(scope="module")
def frame():
    return render_like_java3d()


@pytest.mark.gl
def test_matches_java3d(frame, tmp_path):
    assert frame.shape == (256, 256, 3)
    assert_image_matches(
        frame,
        JAVA3D / f"{NAME}.png",
        tolerance=TOLERANCE,
        max_fraction=MAX_FRACTION,
        max_mean_error=MAX_MEAN_ERROR,
        output_dir=tmp_path,
        update=False,  # never rewrite the reference
    )


@pytest.mark.gl
def test_measured_figures(frame, record_property):
    reference = load_image(JAVA3D / f"{NAME}.png")
    loose = image_difference(frame, reference, TOLERANCE)
    exact = image_difference(frame, reference, 0.0)
    record_property(f"{NAME}_mae", loose.mean_abs_error)
    record_property(f"{NAME}_pixels_over_32", loose.differing_pixels)
    from scenegraph.backend import gl_info

    info = gl_info()
    record_property("gl_renderer", f"{info['renderer']} {info['version']}")
    print(
        f"{NAME}: MAE {loose.mean_abs_error:.5f}, {loose.differing_pixels} px > 32 "
        f"({100 * loose.differing_fraction:.3f} %), {exact.differing_pixels} px differ at all "
        f"[{info['renderer']}, {info['version']}]"
    )
    assert loose.mean_abs_error <= MAX_MEAN_ERROR and loose.differing_fraction <= MAX_FRACTION


@pytest.mark.gl
def test_the_frame_shows_the_checker(frame):
    """Guards against a trivially matching frame: red and white squares, black around the sphere."""
    pixels = frame.reshape(-1, 3).astype(int)
    red = ((pixels[:, 0] > 200) & (pixels[:, 1] < 60) & (pixels[:, 2] < 60)).sum()
    white = (pixels.min(axis=1) > 200).sum()
    black = (pixels.max(axis=1) == 0).sum()
    assert red > 4000 and white > 4000 and black > 40000
    assert tuple(frame[2, 2]) == (0, 0, 0)


@pytest.mark.gl(renderer="llvmpipe")  # near-exact filtered texels: llvmpipe's bilinear weights and rounding
def test_near_exact_on_llvmpipe(frame):
    reference = load_image(JAVA3D / f"{NAME}.png")
    diff = np.abs(frame.astype(int) - reference.astype(int))
    assert (diff.max(axis=2) > 0).mean() <= 0.001 and diff.max() <= 2, image_difference(
        frame, reference, 0.0
    ).summary()
