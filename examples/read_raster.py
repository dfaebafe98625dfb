"""Read raster: each frame's top-left quarter is read back and drawn, one frame later, as a Raster.

The Java3D program it ports: Java3D's ``ReadRaster`` demo (``org.jdesktop.j3d.examples.raster``): a
spinning ColorCube in the upper left of a 256x256 canvas, a Canvas3D subclass that reads the canvas's
upper-left 128x128 pixels into a Raster after every frame, and a RotationInterpolator subclass that, on
each wakeup, draws what was read with a second Raster at the origin, in brief::

    ImageComponent2D readImageComponent = new ImageComponent2D(ImageComponent.FORMAT_RGB, width, height,
                                                               false, true);
    Raster readRaster = new Raster(new Point3f(0.0f, 0.0f, 0.0f), Raster.RASTER_COLOR, 0, 0, width, height,
                                   readImageComponent, null);
    ...
    class myCanvas3D extends Canvas3D {
        public void postSwap() {
            super.postSwap();
            synchronized (readRaster) { gc.readRaster(readRaster); }   // gc = getGraphicsContext3D()
        }
    }
    class myRotationInterpolator extends RotationInterpolator {
        public void processStimulus(Iterator<WakeupCriterion> criteria) {
            synchronized (readRaster) { bImage = readRaster.getImage().getImage(); }
            newImageComponent = new ImageComponent2D(ImageComponent.FORMAT_RGB, bImage, true, true);
            drawRaster.setImage(newImageComponent);
            super.processStimulus(criteria);
        }
    }

The read region (rows 0-127, columns 0-127, from the top left) and the drawn raster (its upper-left pixel
at the origin's window location, the canvas's centre, so rows 127-254 and columns 128-255) do not overlap:
the lower right shows the upper left as it was one frame earlier.  Both images are ``yUp``: the rows read
land in the image bottom row first and are drawn bottom row first, so the copy is upright.

How ``readRaster`` was replaced: this library has no ``GraphicsContext3D`` (no immediate mode), so
``gc.readRaster(readRaster)`` becomes ``self.read_raster(self.raster)``, the library's
``Canvas3D.read_raster(raster)``, which reads this canvas's last frame into the Raster's image as Java3D's
``readRaster`` does; it is called from the same place, the ``postSwap`` override, after each frame.

Other differences from the original: the canvas is off-screen (``Canvas3D(config, True)`` on the reference
screen, with an off-screen buffer) instead of in an applet's ``MainFrame``, and the universe keeps its
ManualClock, so ``render(times_ms)`` draws one frame at each of the given times (the picture depends on
the frame before) and ``main()`` writes the frame at 1000 ms, drawn after one at 0 ms, as a PNG; there are
no ``synchronized`` blocks (the behaviors and the frame run on one thread here); ``getGraphicsContext3D``
and the unused ``wPos`` field are left out; and the interpolator keeps the Raster's image until a frame
has been read: behaviors here run before each frame, so the first wakeup comes before the first read,
when ``getImage()`` is still None (Java3D's first wakeup comes after its first frame).
"""

import math
from pathlib import Path

from PIL import Image

from scenegraph import (
    Alpha, BoundingSphere, BranchGroup, Canvas3D, ImageComponent, ImageComponent2D, Point3d, Point3f, Raster,
    RotationInterpolator, Shape3D, Transform3D, TransformGroup, Vector3d,
)
from scenegraph.primitives import ColorCube
from scenegraph.simple_universe import SimpleUniverse

NAME = "read_raster"

WIDTH = HEIGHT = 128  # the region read and drawn (init's width and height)


class MyCanvas3D(Canvas3D):
    """myCanvas3D: reads each frame into ``raster`` from ``postSwap``."""

    def __init__(self, graphics_configuration, raster: Raster) -> None:
        super().__init__(graphics_configuration, True)  # off-screen (Java: on-screen, in the applet)
        self.raster = raster

    def postSwap(self) -> None:
        super().postSwap()
        self.read_raster(self.raster)  # Java3D: gc.readRaster(readRaster)


class MyRotationInterpolator(RotationInterpolator):
    """myRotationInterpolator: a RotationInterpolator that first draws the last frame read."""

    def __init__(self, draw_raster: Raster, read_raster: Raster, alpha: Alpha, target: TransformGroup,
                 axis_of_rotation: Transform3D, minimum_angle: float, maximum_angle: float) -> None:
        super().__init__(alpha, target, axis_of_rotation, minimum_angle, maximum_angle)
        self.draw_raster = draw_raster
        self.read_raster = read_raster
        self.b_image = None
        self.new_image_component = None

    def processStimulus(self, criteria) -> None:
        self.b_image = self.read_raster.getImage().getImage()
        if self.b_image is not None:  # nothing read yet before the first frame (see the module doc)
            self.new_image_component = ImageComponent2D(ImageComponent.FORMAT_RGB, self.b_image, True, True)
            self.draw_raster.setImage(self.new_image_component)
        super().processStimulus(criteria)


def make_read_raster(width: int = WIDTH, height: int = HEIGHT) -> Raster:
    """init's readRaster: a Raster of a ``width`` x ``height`` yUp image with no data yet."""
    read_image_component = ImageComponent2D(ImageComponent.FORMAT_RGB, width, height, False, True)
    return Raster(Point3f(0.0, 0.0, 0.0), Raster.RASTER_COLOR, 0, 0, width, height, read_image_component, None)


def build_scene(b_image=None, read_raster: Raster | None = None) -> BranchGroup:
    """createSceneGraph(bImage, readRaster): the drawn Raster and the spinning cube; compiled.

    ``b_image``: the drawn Raster's first image (init's black ``WIDTH`` x ``HEIGHT`` BufferedImage when
    None); ``read_raster``: the Raster the canvas reads into (:func:`make_read_raster` when None).
    """
    if b_image is None:
        b_image = Image.new("RGB", (WIDTH, HEIGHT))  # new BufferedImage(width, height, TYPE_INT_RGB)
    if read_raster is None:
        read_raster = make_read_raster()
    # Create the root of the branch graph
    obj_root = BranchGroup()

    # Create a Raster shape. Add it to the root of the subgraph
    draw_image_component = ImageComponent2D(ImageComponent.FORMAT_RGB, b_image, True, True)

    draw_raster = Raster(Point3f(0.0, 0.0, 0.0), Raster.RASTER_COLOR, 0, 0, b_image.width, b_image.height,
                         draw_image_component, None)
    shape = Shape3D(draw_raster)
    draw_raster.setCapability(Raster.ALLOW_IMAGE_WRITE)
    obj_root.addChild(shape)

    # Create the transform group node and initialize it to the identity.  Enable the TRANSFORM_WRITE
    # capability so that our behavior code can modify it at runtime.  Add it to the root of the subgraph.
    obj_trans = TransformGroup()
    obj_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)

    cube_scale = TransformGroup()
    t3d = Transform3D()
    t3d.setTranslation(Vector3d(-0.5, 0.5, 0.0))
    cube_scale.setTransform(t3d)

    cube_scale.addChild(obj_trans)
    obj_root.addChild(cube_scale)

    # Create a simple shape leaf node, add it to the scene graph.
    obj_trans.addChild(ColorCube(0.3))

    # Create a new Behavior object that will perform the desired operation on the specified transform
    # object and add it into the scene graph.
    y_axis = Transform3D()
    rotation_alpha = Alpha(-1, Alpha.INCREASING_ENABLE, 0, 0, 4000, 0, 0, 0, 0, 0)
    rotator = MyRotationInterpolator(draw_raster, read_raster, rotation_alpha, obj_trans, y_axis, 0.0,
                                     math.pi * 2.0)  # (float) Math.PI * 2.0f: angles are floats
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    rotator.setSchedulingBounds(bounds)
    obj_trans.addChild(rotator)

    # Have Java 3D perform optimizations on this scene graph.
    obj_root.compile()

    return obj_root


def render(times_ms=(0, 1000), size=(256, 256)):
    """init() on an off-screen canvas of ``size`` (MainFrame's 256x256): draw one frame at each of
    ``times_ms`` (increasing, ms on the universe's ManualClock) and return the last (PIL image)."""
    read_raster = make_read_raster()

    config = SimpleUniverse.getPreferredConfiguration()

    c = MyCanvas3D(config, read_raster)
    screen = c.getScreen3D()  # the reference screen of the other examples' off-screen canvases
    screen.setSize(1280, 1024)
    screen.setPhysicalScreenWidth(1280 * 0.0254 / 90)
    screen.setPhysicalScreenHeight(1024 * 0.0254 / 90)
    c.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, *size))

    # Create a simple scene and attach it to the virtual universe
    b_image = Image.new("RGB", (WIDTH, HEIGHT))  # new BufferedImage(width, height, TYPE_INT_RGB): black

    scene = build_scene(b_image, read_raster)
    u = SimpleUniverse(c)
    try:
        # This will move the ViewPlatform back a bit so the objects in the scene can be viewed.
        u.getViewingPlatform().setNominalViewingTransform()

        u.addBranchGraph(scene)
        for time_ms in times_ms:
            u.get_clock().set_time(time_ms)
            c.renderOffScreenBuffer()
            c.waitForOffScreenRendering()
        return c.getOffScreenBuffer().getImage()
    finally:
        u.cleanup()  # destroy()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
