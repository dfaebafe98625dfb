"""Multitexture: a checker base texture modulated by a light map, two texture units on one quad.

The Java3D program it ports: Java3D's ``MultiTextureTest`` demo, which puts a brick base texture on
unit 0 and a light map on unit 1, each with its own texture coordinate set, in brief::

    QuadArray quad = new QuadArray(4, GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_2,
                                   2, new int[] {0, 1});          // two sets, unit i reads set i
    quad.setTextureCoordinates(0, 0, baseCoords);                 // the checker repeats 4 times
    quad.setTextureCoordinates(1, 0, lightCoords);                // the light map once
    TextureUnitState[] units = {
        new TextureUnitState(baseTexture, modulate, null),
        new TextureUnitState(lightMap, modulate, null) };
    Appearance app = new Appearance();
    app.setTextureUnitState(units);

The textures are made here from numpy arrays (a red and white checker, a white spot fading to dark
at the corners) instead of loaded from image files, and the canvas is off-screen, so ``main()``
writes a PNG.
"""

from pathlib import Path

import numpy as np

from scenegraph import (
    Appearance, BranchGroup, GeometryArray, QuadArray, Shape3D, TextureAttributes, TextureUnitState,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.utils.image.texture_loader import TextureLoader

NAME = "multitexture"


def checker(size: int = 64, squares: int = 8) -> np.ndarray:
    cell = size // squares
    y, x = np.mgrid[0:size, 0:size]
    red = ((x // cell + y // cell) % 2).astype(bool)
    image = np.full((size, size, 3), 255, np.uint8)
    image[red] = (220, 40, 40)
    return image


def light_map(size: int = 64) -> np.ndarray:
    y, x = np.mgrid[0:size, 0:size]
    r = np.hypot(x - (size - 1) / 2, y - (size - 1) / 2) / (size / 2)
    level = np.clip(1.0 - 0.8 * r, 0.15, 1.0)
    return (np.repeat(level[:, :, None], 3, axis=2) * 255).astype(np.uint8)


def _unit(image: np.ndarray) -> TextureUnitState:
    attributes = TextureAttributes()
    attributes.setTextureMode(TextureAttributes.MODULATE)
    return TextureUnitState(TextureLoader(image).getTexture(), attributes, None)


def build_scene() -> BranchGroup:
    """One quad with two texture coordinate sets and two texture units; compiled."""
    quad = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.TEXTURE_COORDINATE_2, 2, [0, 1])
    quad.setCoordinates(0, [-0.8, -0.8, 0.0, 0.8, -0.8, 0.0, 0.8, 0.8, 0.0, -0.8, 0.8, 0.0])
    quad.setTextureCoordinates(0, 0, [0, 0, 4, 0, 4, 4, 0, 4])  # the checker repeats 4 times
    quad.setTextureCoordinates(1, 0, [0, 0, 1, 0, 1, 1, 0, 1])  # the light map once
    appearance = Appearance()
    appearance.setTextureUnitState([_unit(checker()), _unit(light_map())])
    root = BranchGroup()
    root.addChild(Shape3D(quad, appearance))
    root.compile()
    return root


def render(size=(256, 256)):
    """Put the scene in a SimpleUniverse, render one frame off-screen, return it (PIL image)."""
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build_scene())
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
