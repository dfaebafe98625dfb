"""Fidelity: our frames against PNGs rendered by the real Java3D 1.5.2.

The reference images (``tests/data/java3d/``, each scene's set-up in
``tests/data/java3d/SCENES.md``) were rendered by the real
Java3D off-screen at 256x256 RGB.  Each scene is rebuilt here exactly as
SCENES.md describes, through the Java3D-style API: ``Canvas3D(
SimpleUniverse.getPreferredConfiguration(), True)``, its Screen3D set to
1280x1024 px and 0.361244 m x 0.288996 m, ``setOffScreenBuffer(
ImageComponent2D(FORMAT_RGB, 256, 256))``, ``SimpleUniverse(canvas)``,
``setNominalViewingTransform()``, the content BranchGroup ``compile()``d and
added with ``addBranchGraph``, then ``renderOffScreenBuffer()``,
``waitForOffScreenRendering()``, ``getOffScreenBuffer().getImage()``.

Tolerance: mean absolute error <= 0.5 (of 255, over all channels) and at most
0.5 % of the pixels off by more than 32 in some channel.  Why that holds:
both renderers rasterise the same triangles (ColorCube's quads, split the
same way) with the same camera (horizontal field of view π/4, eye at
1/tan(π/8), near/far planes from the Screen3D's physical width), without
scene antialiasing (Java3D's default; our backend then renders single-sample).
These scenes are unlit flat colours (per-vertex colours constant per face,
no Appearance), so every covered pixel has exactly its face's colour; only
pixels on edges can differ, when two GL implementations disagree on which
pixel centres a triangle covers (rasterisation rules, sub-pixel precision) or
when a driver forces multisampling.

Measured (``test_measured_figures`` prints them with ``-rP``), 256x256 =
65,536 pixels:

* Mesa 22.3.6 llvmpipe (LLVM 15, EGL; the project's standard machine and the
  rasteriser that rendered the Java3D references, there under Xvfb/GLX):
  all three scenes match exactly: ``colorcube`` MAE 0.0, 0 px > 32;
  ``transform`` MAE 0.0, 0 px > 32; ``multiple`` MAE 0.0, 0 px > 32 (and
  0 pixels differ at all in each).
* The same renderer with 4x MSAA forced on (``View.setSceneAntialiasingEnable(True)``),
  as a stand-in for a driver that disagrees on every edge: ``colorcube``
  0 px (its edges fall between pixel centres), ``transform`` MAE 0.097 and
  159 px > 32 (0.24 %), ``multiple`` MAE 0.223 and 367 px > 32 (0.56 %).
  So the bounds leave room for edge-rule differences between GL drivers, and
  antialiasing on every edge of ``multiple`` (Java3D's default is off) would
  already fail.

What the bounds do not catch: small misplacements.  Shifting the
``colorcube`` square sideways by 1 px changes 112 px (0.17 %, MAE 0.15) and
passes; 2 px (224 px, 0.34 %) passes; 3 px (336 px, 0.51 %) fails.  A face
in the wrong colour (>= 850 px in these scenes) fails.  On the standard
machine the match is exact, so ``test_exact_on_llvmpipe`` also asserts
0 differing pixels there, which catches a 1 px error.  That exactness holds
on Mesa llvmpipe only (its rasteriser's edge rules): the test carries
``@pytest.mark.gl(renderer="llvmpipe")``, and the plugin skips it, with the
reason, where the GL renderer string does not contain "llvmpipe".  The
bounds above (``test_matches_java3d``, ``test_measured_figures``) are meant
for any conformant OpenGL and carry a plain ``@pytest.mark.gl``.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from scenegraph import BranchGroup, Transform3D, TransformGroup, Vector3d
from scenegraph.view.canvas import Canvas3D
from scenegraph.components.image_component import ImageComponent, ImageComponent2D
from scenegraph.utils.geometry import ColorCube
from scenegraph.utils.universe import SimpleUniverse
from scenegraph.testing.assertions import assert_image_matches, image_difference, load_image

JAVA3D = Path(__file__).resolve().parents[1] / "data" / "java3d"
MAX_MEAN_ERROR = 0.5  # of 255
TOLERANCE = 32 / 255  # a pixel is "off" when a channel differs by more than 32
MAX_FRACTION = 0.005  # 0.5 % of the pixels


def tg(x: float, rotation: str) -> TransformGroup:
    """TransformGroup(T(x,0,0) * rotX|rotY(π/8)) -> ColorCube(0.2), as SCENES.md writes it."""
    t = Transform3D()
    t.setTranslation(Vector3d(x, 0.0, 0.0))
    r = Transform3D()
    getattr(r, rotation)(math.pi / 8)
    t.mul(r)
    group = TransformGroup(t)
    group.addChild(ColorCube(0.2))
    return group


def scene_colorcube(root: BranchGroup) -> None:
    root.addChild(ColorCube(0.2))


def scene_transform(root: BranchGroup) -> None:
    root.addChild(tg(0.4, "rotY"))


def scene_multiple(root: BranchGroup) -> None:
    root.addChild(tg(-0.4, "rotX"))
    root.addChild(tg(0.4, "rotY"))


SCENES = {"colorcube": scene_colorcube, "transform": scene_transform, "multiple": scene_multiple}


def render_like_java3d(name: str):
    """Render scene ``name`` with the SCENES.md set-up, step by step through the Java3D API."""
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    screen = canvas.getScreen3D()
    screen.setSize(1280, 1024)
    screen.setPhysicalScreenWidth(1280 * 0.0254 / 90)  # 0.361244 m
    screen.setPhysicalScreenHeight(1024 * 0.0254 / 90)  # 0.288996 m
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256))
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        root = BranchGroup()
        SCENES[name](root)
        root.compile()
        universe.addBranchGraph(root)
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        universe.cleanup()


@pytest.mark.gl
@pytest.mark.parametrize("name", sorted(SCENES))
def test_matches_java3d(name, tmp_path):
    image = render_like_java3d(name)
    assert image.size == (256, 256) and image.mode == "RGB"
    assert_image_matches(
        image,
        JAVA3D / f"{name}.png",
        tolerance=TOLERANCE,
        max_fraction=MAX_FRACTION,
        max_mean_error=MAX_MEAN_ERROR,
        output_dir=tmp_path,
        update=False,  # never rewrite the Java3D references
    )


@pytest.mark.gl
@pytest.mark.parametrize("name", sorted(SCENES))
def test_measured_figures(name, record_property):
    """Record the figures (``-rP`` or the junit XML shows them); the bounds are the ones above."""
    reference = load_image(JAVA3D / f"{name}.png")
    image = np.asarray(render_like_java3d(name))
    loose = image_difference(image, reference, TOLERANCE)
    exact = image_difference(image, reference, 0.0)
    record_property(f"{name}_mae", loose.mean_abs_error)
    record_property(f"{name}_pixels_over_32", loose.differing_pixels)
    record_property(f"{name}_pixels_differing", exact.differing_pixels)
    from scenegraph.backend import gl_info

    info = gl_info()
    record_property("gl_renderer", f"{info['renderer']} {info['version']}")
    print(f"{name}: MAE {loose.mean_abs_error:.4f}, {loose.differing_pixels} px > 32 "
          f"({100 * loose.differing_fraction:.3f} %), {exact.differing_pixels} px differ at all "
          f"[{info['renderer']}, {info['version']}]")
    assert loose.mean_abs_error <= MAX_MEAN_ERROR
    assert loose.differing_fraction <= MAX_FRACTION


def test_reference_images_are_what_scenes_md_says():
    """Guard against a wrong copy: colorcube.png is a 56x56 red square in the centre, on black."""
    reference = load_image(JAVA3D / "colorcube.png")
    assert reference.shape == (256, 256, 3)
    red = (reference == (255, 0, 0)).all(axis=2)
    rows, cols = np.nonzero(red)
    assert red.sum() == 56 * 56 and (rows.min(), cols.min()) == (100, 100)
    assert (reference[~red] == 0).all()


@pytest.mark.gl(renderer="llvmpipe")  # 0 pixels different: llvmpipe's edge rules, as for the references
@pytest.mark.parametrize("name", sorted(SCENES))
def test_exact_on_llvmpipe(name):
    """On Mesa llvmpipe, the rasteriser Java3D used for the references, the frames are pixel-identical."""
    diff = image_difference(render_like_java3d(name), load_image(JAVA3D / f"{name}.png"), 0.0)
    assert diff.differing_pixels == 0, diff.summary()
