"""Raster: a 200x200 image drawn at a 3D point, one image pixel per screen pixel, beside a ColorCube.

The Java3D program it ports: Java3D's ``RasterTest`` demo (``org.jdesktop.j3d.examples.raster``), whose
scene is a tilted, scaled ColorCube and a Raster at the origin, in brief::

    trans.rotX(Math.PI / 4.0d);
    rot.rotY(Math.PI / 5.0d);
    trans.mul(rot);
    trans.setScale(0.7);
    trans.setTranslation(new Vector3d(-0.4, 0.3, 0.0));
    TransformGroup objTrans = new TransformGroup(trans);
    objTrans.addChild(new ColorCube(0.4));
    TextureLoader tex = new TextureLoader(bgImage, new String("RGB"),
                                          TextureLoader.BY_REFERENCE | TextureLoader.Y_UP, this);
    ImageComponent2D buffer2 = (ImageComponent2D) tex.getTexture().getImage(0);
    buffer2.setCapability(ImageComponent2D.ALLOW_IMAGE_READ);
    drawRaster = new Raster(new Point3f(0.0f, 0.0f, 0.0f), Raster.RASTER_COLOR, 0, 0, 200, 200, buffer2, null);
    drawRaster.setCapability(Raster.ALLOW_IMAGE_WRITE);
    Shape3D shape = new Shape3D(drawRaster);
    objRoot.addChild(shape);

in a 500x500 SimpleUniverse with the nominal viewing transform, ``setMinimumFrameCycleTime(5)`` and
MouseRotate / MouseZoom / MouseTranslate behaviors on the view platform's TransformGroup.  The origin
projects to the canvas's centre, which becomes the lower-left corner of the raster's upper-left pixel, so
the image fills the 200x200 pixels right of and below the centre, unscaled however far the point is; the
texture image is marked ``Y_UP``, so its rows are drawn bottom row first and the picture shows upside
down, as in Java3D.

Differences from the original: the image is made here with numpy (:func:`sky`: a 512x512 blue gradient
with white clouds) instead of read from ``images/bg.jpg`` (a 700x700 photograph of clouds, which the
TextureLoader rescales to 512x512; this one already has that size); the canvas is off-screen, so the
mouse behaviors never get an event and ``main()`` writes a PNG; and ``build_scene`` compiles the branch
(the original does not), adding the mouse behaviors first when given the view platform's TransformGroup,
as ``createCanvas3DAndUniverse`` adds them to the scene.
"""

import math
from pathlib import Path

import numpy as np

from scenegraph import (
    BoundingSphere, BranchGroup, ImageComponent2D, MouseRotate, MouseTranslate, MouseZoom, Point3d, Point3f, Raster,
    Shape3D, Transform3D, TransformGroup, Vector3d,
)
from scenegraph.primitives import ColorCube
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.utils.image.texture_loader import TextureLoader

NAME = "raster"

#: (centre column, centre row, x radius, y radius) of the clouds of :func:`sky`, in pixels
_CLOUDS = ((90, 60, 70, 30), (160, 165, 45, 22), (30, 140, 28, 14), (300, 110, 90, 40), (160, 250, 60, 45),
           (420, 330, 80, 35), (60, 420, 50, 25), (250, 470, 110, 30))


def sky(size: int = 512) -> np.ndarray:
    """The raster's picture, top row first: a sky darker at the top, and white elliptical clouds."""
    rows, cols = np.mgrid[0:size, 0:size]
    t = rows / (size - 1)
    image = np.stack([40 + 110 * t, 90 + 110 * t, np.full_like(t, 230.0)], -1).round().astype(np.uint8)
    for cx, cy, rx, ry in _CLOUDS:
        image[((cols - cx) / rx) ** 2 + ((rows - cy) / ry) ** 2 <= 1.0] = (250, 250, 250)
    return image


def build_scene(view_trans: TransformGroup | None = None) -> BranchGroup:
    """createSceneGraph: the ColorCube and the Raster; with ``view_trans`` (the view platform's TransformGroup)
    also the three mouse behaviors of createCanvas3DAndUniverse; compiled."""
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    # Create the root of the branch graph
    obj_root = BranchGroup()

    # trans object has composited transformation matrix
    trans = Transform3D()
    rot = Transform3D()

    trans.rotX(math.pi / 4.0)
    rot.rotY(math.pi / 5.0)
    trans.mul(rot)
    trans.setScale(0.7)
    trans.setTranslation(Vector3d(-0.4, 0.3, 0.0))

    obj_trans = TransformGroup(trans)
    obj_root.addChild(obj_trans)

    # Create a simple shape leaf node, add it to the scene graph.
    obj_trans.addChild(ColorCube(0.4))

    # Create a raster
    tex = TextureLoader(sky(), "RGB", TextureLoader.BY_REFERENCE | TextureLoader.Y_UP, None)

    buffer2 = tex.getTexture().getImage(0)
    buffer2.setCapability(ImageComponent2D.ALLOW_IMAGE_READ)
    draw_raster = Raster(Point3f(0.0, 0.0, 0.0), Raster.RASTER_COLOR, 0, 0, 200, 200, buffer2, None)

    draw_raster.setCapability(Raster.ALLOW_IMAGE_WRITE)
    shape = Shape3D(draw_raster)
    obj_root.addChild(shape)

    if view_trans is not None:
        # Create the rotate behavior node
        behavior1 = MouseRotate(view_trans)
        obj_root.addChild(behavior1)
        behavior1.setSchedulingBounds(bounds)

        # Create the zoom behavior node
        behavior2 = MouseZoom(view_trans)
        obj_root.addChild(behavior2)
        behavior2.setSchedulingBounds(bounds)

        # Create the translate behavior node
        behavior3 = MouseTranslate(view_trans)
        obj_root.addChild(behavior3)
        behavior3.setSchedulingBounds(bounds)

    obj_root.compile()
    return obj_root


def render(size=(500, 500)):
    """The SimpleUniverse of createCanvas3DAndUniverse on an off-screen canvas of ``size`` (the original's
    500x500 panel); render one frame and return it (PIL image)."""
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        # This will move the ViewPlatform back a bit so the objects in the scene can be viewed.
        universe.getViewingPlatform().setNominalViewingTransform()
        # Ensure at least 5 msec per frame (i.e., < 200Hz)
        universe.getViewer().getView().setMinimumFrameCycleTime(5)
        view_trans = universe.getViewingPlatform().getViewPlatformTransform()
        universe.addBranchGraph(build_scene(view_trans))
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        universe.cleanup()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
