"""Clip (Java3D ``Clip``): the active Clip's back distance replaces the View's back clip (VIRTUAL_EYE)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import BoundingSphere, BranchGroup, Point3d
from scenegraph.exceptions import CapabilityNotSetException
from scenegraph.nodes import Clip

from test_background_geometry import GREEN, RED, N, colour_of, frame, quad  # noqa: E402  (this folder is on sys.path)


EYE = 1.0 / math.tan(math.pi / 8)  # the nominal eye z


def clip(distance, centre=(0.0, 0.0, 0.0), radius=1000.0) -> Clip:
    c = Clip(distance)
    c.setApplicationBounds(BoundingSphere(Point3d(*centre), radius))
    return c


def test_defaults_and_capabilities():
    c = Clip()
    assert c.getBackDistance() == 100.0 and c.getApplicationBounds() is None
    assert c.getApplicationBoundingLeaf() is None
    assert (Clip.ALLOW_APPLICATION_BOUNDS_READ, Clip.ALLOW_APPLICATION_BOUNDS_WRITE,
            Clip.ALLOW_BACK_DISTANCE_READ, Clip.ALLOW_BACK_DISTANCE_WRITE) == (12, 13, 14, 15)
    root = BranchGroup()
    root.addChild(c)
    root.compile()
    assert c.getBackDistance() == 100.0  # a default read capability
    with pytest.raises(CapabilityNotSetException):
        c.setBackDistance(3.0)
    with pytest.raises(CapabilityNotSetException):
        c.setApplicationBounds(None)


def test_clone_keeps_distance_and_bounds():
    c = clip(7.5)
    copy = c.cloneNode(False)
    assert copy.getBackDistance() == 7.5 and copy.getApplicationBounds() is not None




@pytest.mark.gl
def test_active_clip_cuts_a_shape_beyond_its_distance():
    near, far = quad(0.1, 0.0, RED, center=(-0.3, 0.0)), quad(0.3, -20.0, GREEN, center=(2.0, 0.0))
    img = frame(clip(10.0), near, far, back=1000.0)  # the View alone would draw both
    assert colour_of(img[N // 2, int((1.0 - 0.3) / 2.0 * N)]) == (255, 0, 0)  # 2.4 from the eye: drawn
    assert not (img[..., 1] == 255).any()  # 22.4 from the eye: beyond the Clip's 10


@pytest.mark.gl
def test_no_clip_in_range_leaves_the_views_back_clip():
    far = quad(0.3, -20.0, GREEN, center=(2.0, 0.0))
    img = frame(clip(10.0, centre=(500.0, 0.0, 0.0), radius=1.0), far, back=1000.0)
    assert (img[..., 1] == 255).any()


@pytest.mark.gl
def test_closest_of_two_clips_wins():
    far = quad(0.3, -20.0, GREEN, center=(2.0, 0.0))
    close_clip = clip(10.0, centre=(0.0, 0.0, EYE), radius=5.0)  # cuts the far square
    wide_clip = clip(100.0, centre=(0.0, 0.0, 200.0), radius=250.0)  # would keep it
    img = frame(wide_clip, close_clip, far, back=1000.0)
    assert not (img[..., 1] == 255).any()
    img = frame(clip(100.0, centre=(0.0, 0.0, EYE), radius=5.0), clip(10.0, centre=(0.0, 0.0, 200.0), radius=250.0),
                quad(0.3, -20.0, GREEN, center=(2.0, 0.0)), back=1000.0)
    assert (img[..., 1] == 255).any()
