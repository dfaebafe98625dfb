"""Text labels that face the viewer: a Text2D's quad and texture, or a Text3D, in an OrientedShape3D
(Java3D's way to label a scene), seen from the front and from the side."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    BranchGroup, Canvas3D, Color3f, ImageComponent, ImageComponent2D, OrientedShape3D, Point3f, Shape3D,
    SimpleUniverse, Transform3D, Vector3d, Vector3f, snapshot,
)
from scenegraph.components.font3d import Font3D
from scenegraph.components.text3d import Text3D
from scenegraph.utils.geometry import Font, Text2D

pytestmark = pytest.mark.gl

YELLOW = (255, 255, 0)
EYE = 1.0 / math.tan(math.pi / 8)  # the nominal viewing distance (45 degrees across)


def label() -> Text2D:
    text = Text2D("Label", Color3f(1, 1, 0), "SansSerif", 24, Font.BOLD)
    text.setRectangleScaleFactor(1 / 128)
    return text


def frame(shape, angle: float, size=(256, 256)) -> np.ndarray:
    """``shape`` at the origin seen from EYE away, the viewer turned ``angle`` about +y around the origin."""
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, *size))
    universe = SimpleUniverse(canvas)
    t = Transform3D()
    t.rotY(angle)
    t.setTranslation(Vector3d(EYE * math.sin(angle), 0.0, EYE * math.cos(angle)))
    universe.getViewingPlatform().getViewPlatformTransform().setTransform(t)
    root = BranchGroup()
    root.addChild(shape)
    universe.addBranchGraph(root)
    try:
        return np.asarray(snapshot(universe))
    finally:
        universe.cleanup()


def yellow(image: np.ndarray) -> np.ndarray:
    return (image == YELLOW).all(axis=2)


def extent(mask: np.ndarray) -> tuple:
    rows, cols = np.nonzero(mask)
    return int(rows.min()), int(rows.max()), int(cols.min()), int(cols.max())


def test_a_text2d_label_about_the_y_axis_faces_a_viewer_at_the_side():
    front = yellow(frame(Shape3D(label().getGeometry(), label().getAppearance()), 0.0))
    text = label()
    oriented = OrientedShape3D(text.getGeometry(), text.getAppearance(), OrientedShape3D.ROTATE_ABOUT_AXIS,
                               Vector3f(0, 1, 0))
    side = yellow(frame(oriented, math.radians(60)))
    # turned to face the eye, the label covers the pixels it covers seen from the front
    assert front.sum() > 500
    assert all(abs(a - b) <= 1 for a, b in zip(extent(side), extent(front)))
    assert (side != front).sum() <= 0.03 * front.sum()
    # a plain Shape3D seen from there is foreshortened (cos 60 = 0.5, less the perspective: 0.61 here)
    flat = yellow(frame(Shape3D(label().getGeometry(), label().getAppearance()), math.radians(60)))
    _, _, c0, c1 = extent(front)
    _, _, fc0, fc1 = extent(flat)
    assert (fc1 - fc0) < 0.7 * (c1 - c0)


def test_a_text3d_label_about_its_point_faces_a_viewer_above():
    font3d = Font3D(Font("SansSerif", Font.PLAIN, 1), None)  # flat glyphs at z = 0, facing +z
    text = Text3D(font3d, "Hi", Point3f(0, 0, 0), Text3D.ALIGN_CENTER, Text3D.PATH_RIGHT)

    def shape(oriented: bool):
        if oriented:
            return OrientedShape3D(text, None, OrientedShape3D.ROTATE_ABOUT_POINT, Point3f(0, 0, 0))
        return Shape3D(text)

    def from_above(s):  # the viewer 60 degrees up, looking down at the origin
        canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
        canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 128, 128))
        universe = SimpleUniverse(canvas)
        t = Transform3D()
        t.rotX(-math.radians(60))
        t.setTranslation(Vector3d(0.0, 4 * math.sin(math.radians(60)), 4 * math.cos(math.radians(60))))
        universe.getViewingPlatform().getViewPlatformTransform().setTransform(t)
        root = BranchGroup()
        root.addChild(s)
        universe.addBranchGraph(root)
        try:
            return np.asarray(snapshot(universe)).any(axis=2)
        finally:
            universe.cleanup()

    def height(mask):
        rows = np.nonzero(mask.any(axis=1))[0]
        return rows.max() - rows.min() + 1

    # seen from the front, the glyphs are as tall on screen as the turned label seen from above
    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 128, 128))
    universe = SimpleUniverse(canvas)
    t = Transform3D()
    t.setTranslation(Vector3d(0.0, 0.0, 4.0))
    universe.getViewingPlatform().getViewPlatformTransform().setTransform(t)
    root = BranchGroup()
    root.addChild(Shape3D(Text3D(font3d, "Hi", Point3f(0, 0, 0), Text3D.ALIGN_CENTER, Text3D.PATH_RIGHT)))
    universe.addBranchGraph(root)
    try:
        front = np.asarray(snapshot(universe)).any(axis=2)
    finally:
        universe.cleanup()
    turned, flat = from_above(shape(True)), from_above(shape(False))
    assert abs(height(turned) - height(front)) <= 2
    assert height(flat) < 0.75 * height(front)  # not turned: the glyphs lean back, foreshortened
