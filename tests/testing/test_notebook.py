"""Jupyter display (``scenegraph._notebook``): ``_repr_png_`` is the snapshot, ``_repr_html_`` a GIF clip
for a detached node with behaviors, None where nothing can be drawn."""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest
from PIL import Image

from scenegraph import (
    Alpha,
    BoundingSphere,
    BranchGroup,
    ColorCube,
    Point3d,
    RotationInterpolator,
    Shape3D,
    TransformGroup,
    snapshot,
)
from scenegraph._notebook import SIZE

pytestmark = pytest.mark.gl


def cube() -> BranchGroup:
    root = BranchGroup()
    root.addChild(ColorCube(0.4))
    return root


def spinning() -> BranchGroup:
    root, spin = BranchGroup(), TransformGroup()
    spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    spin.addChild(ColorCube(0.4))
    rotator = RotationInterpolator(Alpha(-1, 1000), spin)
    rotator.setSchedulingBounds(BoundingSphere(Point3d(0, 0, 0), 10.0))
    spin.addChild(rotator)
    root.addChild(spin)
    return root


def test_a_branch_displays_as_its_snapshot_and_a_static_one_has_no_clip():
    root = cube()
    png = root._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    shown = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
    assert shown.shape == (SIZE[1], SIZE[0], 3)
    assert np.array_equal(shown, np.asarray(snapshot(root, size=SIZE)))
    assert root._repr_html_() is None
    assert not root.isLive()  # detached again


def test_an_animated_branch_displays_as_a_gif_clip():
    html = spinning()._repr_html_()
    assert html.startswith('<img src="data:image/gif;base64,')
    data = base64.b64decode(html.split(",", 1)[1].split('"', 1)[0])
    gif = Image.open(io.BytesIO(data))
    assert gif.n_frames > 1 and gif.size == SIZE


def test_what_cannot_be_drawn_falls_back_on_repr():
    root = cube()
    shape = Shape3D()
    root.addChild(shape)
    from scenegraph import SimpleUniverse

    universe = SimpleUniverse()
    universe.addBranchGraph(root)
    try:
        assert shape._repr_png_() is None  # live, not a branch graph's root: snapshot refuses
    finally:
        universe.cleanup()
