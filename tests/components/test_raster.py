"""Raster and DepthComponent* (Java3D ``Raster.java``, ``RasterRetained.java``, ``DepthComponent*.java``): the
API, defaults, capabilities, exceptions, bounds, cloning and Shape3D's geometry-kind rule.  Drawing and
reading back are ``tests/backend/test_raster_render.py``."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    BoundingBox,
    BranchGroup,
    CapabilityNotSetException,
    DepthComponent,
    DepthComponentFloat,
    DepthComponentInt,
    DepthComponentNative,
    IllegalArgumentException,
    IllegalSharingException,
    ImageComponent,
    ImageComponent2D,
    Point3f,
    PointArray,
    Raster,
    RestrictedAccessException,
    Shape3D,
    Text3D,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3d,
)
from scenegraph.core._awt import Dimension, Point
from scenegraph.render._rasters import split_rasters
from scenegraph.render.data import RasterData


def image(w=4, h=3, fmt=ImageComponent.FORMAT_RGB):
    return ImageComponent2D(fmt, np.zeros((h, w, 3 if fmt == ImageComponent.FORMAT_RGB else 4), np.uint8))


def compiled(raster):
    root = BranchGroup()
    root.addChild(Shape3D(raster))
    root.compile()
    return raster


# -- constants, defaults ------------------------------------------------------------------------------------
def test_constants_are_java3ds():
    assert (Raster.RASTER_COLOR, Raster.RASTER_DEPTH, Raster.RASTER_COLOR_DEPTH) == (1, 2, 3)
    assert (Raster.CLIP_POSITION, Raster.CLIP_IMAGE) == (0, 1)
    bits = [
        Raster.ALLOW_POSITION_READ,
        Raster.ALLOW_POSITION_WRITE,
        Raster.ALLOW_OFFSET_READ,
        Raster.ALLOW_OFFSET_WRITE,
        Raster.ALLOW_IMAGE_READ,
        Raster.ALLOW_IMAGE_WRITE,
        Raster.ALLOW_DEPTH_COMPONENT_READ,
        Raster.ALLOW_DEPTH_COMPONENT_WRITE,
        Raster.ALLOW_SIZE_READ,
        Raster.ALLOW_SIZE_WRITE,
        Raster.ALLOW_TYPE_READ,
        Raster.ALLOW_CLIP_MODE_READ,
        Raster.ALLOW_CLIP_MODE_WRITE,
    ]
    assert bits == list(range(13))
    assert (DepthComponent.ALLOW_SIZE_READ, DepthComponent.ALLOW_DATA_READ) == (0, 1)


def test_defaults():
    r = Raster()
    assert r.getType() == Raster.RASTER_COLOR
    assert r.getClipMode() == Raster.CLIP_POSITION
    assert tuple(r.getPosition()) == (0.0, 0.0, 0.0)
    assert r.getSrcOffset() == Point(0, 0) and r.getDstOffset() == (0, 0)
    assert r.getSize() == Dimension(0, 0)
    assert r.getImage() is None and r.getDepthComponent() is None


def test_default_read_capabilities():
    r = Raster()
    for bit in (0, 2, 4, 6, 8, 10, 11, Raster.ALLOW_INTERSECT):
        assert r.getCapability(bit)
    for bit in (1, 3, 5, 7, 9, 12):
        assert not r.getCapability(bit)
    d = DepthComponentFloat(2, 2)
    assert d.getCapability(DepthComponent.ALLOW_SIZE_READ) and d.getCapability(DepthComponent.ALLOW_DATA_READ)


# -- constructors --------------------------------------------------------------------------------------------
def test_eight_int_constructor():
    img, depth = image(), DepthComponentInt(4, 3)
    r = Raster(Point3f(1, 2, 3), Raster.RASTER_COLOR_DEPTH, 1, 2, 3, 4, img, depth)
    assert tuple(r.getPosition()) == (1.0, 2.0, 3.0)
    assert r.getType() == 3 and r.getSrcOffset() == (1, 2) and r.getSize() == (3, 4)
    assert r.getImage() is img and r.getDepthComponent() is depth
    assert r.getClipMode() == Raster.CLIP_POSITION and r.getDstOffset() == (0, 0)


def test_point_dimension_constructor():
    r = Raster(
        Point3f(0, 0, 0), Raster.RASTER_DEPTH, Point(5, 6), Dimension(7, 8), None, DepthComponentFloat(1, 1)
    )
    assert r.getType() == Raster.RASTER_DEPTH and r.getSrcOffset() == (5, 6) and r.getSize() == (7, 8)


def test_java3d_13_constructor_with_clip_mode_and_dst_offset():
    img = image()
    r = Raster(
        Point3f(0, 0, 0), Raster.RASTER_COLOR, Raster.CLIP_IMAGE, (1, 1), (2, 2), Point(-3, 4), img, None
    )
    assert r.getClipMode() == Raster.CLIP_IMAGE and r.getDstOffset() == (-3, 4)
    assert r.getSrcOffset() == (1, 1) and r.getSize() == (2, 2) and r.getImage() is img


def test_keyword_constructor_and_snake_case_properties():
    img = image()
    r = Raster(position=(0.5, 0, 0), size=(4, 3), image=img, clip_mode=Raster.CLIP_IMAGE)
    assert r.size == (4, 3) and r.image is img and r.clip_mode == 1 and r.type == Raster.RASTER_COLOR
    r.src_offset = (1, 0)
    r.dst_offset = Point(2, 3)
    assert r.get_src_offset() == (1, 0) and r.dst_offset == (2, 3)
    with pytest.raises(TypeError, match="not both"):
        Raster(Point3f(), 1, 0, 0, 1, 1, None, None, image=img)


@pytest.mark.parametrize("args", [(1,), (Point3f(), 1, 0), tuple(range(7))])
def test_other_argument_counts_raise_type_error(args):
    with pytest.raises(TypeError):
        Raster(*args)


def test_bad_values_raise():
    with pytest.raises(IllegalArgumentException, match="RASTER_COLOR"):
        Raster(Point3f(), 4, 0, 0, 1, 1, None, None)
    with pytest.raises(IllegalArgumentException, match="CLIP_POSITION"):
        Raster().setClipMode(2)
    with pytest.raises(IllegalArgumentException, match="negative"):
        Raster().setSize(-1, 2)
    with pytest.raises(TypeError):
        Raster().setImage(DepthComponentFloat(1, 1))
    with pytest.raises(TypeError):
        Raster().setDepthComponent(image())
    with pytest.raises(TypeError):
        Raster().setSrcOffset(1.5, 2)
    with pytest.raises(TypeError):
        Raster().setPosition((1, 2))


# -- getters filling their argument ------------------------------------------------------------------------
def test_getters_fill_what_they_are_given():
    r = Raster(Point3f(1, 2, 3), Raster.RASTER_COLOR, 4, 5, 6, 7, None, None)
    p = Point3f()
    assert r.getPosition(p) is p and tuple(p) == (1.0, 2.0, 3.0)
    offset, size = [0, 0], [0, 0]
    assert r.getSrcOffset(offset) is offset and offset == [4, 5]
    assert r.getSize(size) is size and size == [6, 7]

    class AwtPoint:
        x = y = 0

    q = AwtPoint()
    r.setDstOffset(8, 9)
    assert r.getDstOffset(q) is q and (q.x, q.y) == (8, 9)


def test_deprecated_offset_methods_are_the_source_offset():
    r = Raster()
    r.setOffset(3, 4)
    assert r.getSrcOffset() == (3, 4) and r.getOffset() == (3, 4)
    r.setOffset(Point(1, 2))
    assert r.getSrcOffset() == (1, 2)


# -- capabilities and live state ---------------------------------------------------------------------------
WRITES = [
    ("setPosition", (Point3f(),)),
    ("setSrcOffset", (0, 0)),
    ("setDstOffset", (0, 0)),
    ("setSize", (1, 1)),
    ("setImage", (None,)),
    ("setDepthComponent", (None,)),
    ("setClipMode", (0,)),
]


@pytest.mark.parametrize("method, args", WRITES)
def test_writes_need_their_capability_when_compiled(method, args):
    r = compiled(Raster())
    with pytest.raises(CapabilityNotSetException):
        getattr(r, method)(*args)


def test_write_capabilities_allow_the_writes():
    r = Raster()
    for bit in (1, 3, 5, 7, 9, 12):
        r.setCapability(bit)
    compiled(r)
    for method, args in WRITES:
        getattr(r, method)(*args)


@pytest.mark.parametrize(
    "method",
    [
        "getPosition",
        "getSrcOffset",
        "getDstOffset",
        "getSize",
        "getImage",
        "getDepthComponent",
        "getType",
        "getClipMode",
    ],
)
def test_reads_need_their_capability_when_compiled(method):
    r = Raster()
    bit = {
        "getPosition": 0,
        "getSrcOffset": 2,
        "getDstOffset": 2,
        "getSize": 8,
        "getImage": 4,
        "getDepthComponent": 6,
        "getType": 10,
        "getClipMode": 11,
    }[method]
    getattr(r, method)()
    r.clearCapability(bit)
    compiled(r)
    with pytest.raises(CapabilityNotSetException):
        getattr(r, method)()


def test_set_type_is_refused_once_compiled():
    r = Raster()
    r.setType(Raster.RASTER_DEPTH)
    assert r.getType() == 2
    compiled(r)
    with pytest.raises(RestrictedAccessException):
        r.setType(Raster.RASTER_COLOR)


def test_image_and_depth_component_go_live_with_the_raster():
    from scenegraph import Locale, VirtualUniverse

    img, depth = image(), DepthComponentFloat(4, 3)
    r = Raster(Point3f(), Raster.RASTER_COLOR_DEPTH, 0, 0, 4, 3, img, depth)
    root = BranchGroup()
    root.addChild(Shape3D(r))
    Locale(VirtualUniverse()).addBranchGraph(root)
    assert r.isLive() and img.isLive() and depth.isLive()


def test_live_raster_refuses_an_off_screen_buffer_image():
    from scenegraph import Locale, VirtualUniverse
    from scenegraph.testing.snapshot import offscreen_canvas

    canvas = offscreen_canvas((8, 8))
    r = Raster()
    r.setCapability(Raster.ALLOW_IMAGE_WRITE)
    root = BranchGroup()
    root.addChild(Shape3D(r))
    Locale(VirtualUniverse()).addBranchGraph(root)
    with pytest.raises(IllegalSharingException):
        r.setImage(canvas.getOffScreenBuffer())
    Raster().setImage(canvas.getOffScreenBuffer())  # not live: allowed (Java3D checks only a live Raster)


# -- bounds (RasterRetained.computeBoundingBox) --------------------------------------------------------------
def test_bounds_are_the_position_point():
    shape = Shape3D(Raster(Point3f(1, 2, 3), Raster.RASTER_COLOR, 0, 0, 4, 4, None, None))
    box = shape.getBounds()
    assert isinstance(box, BoundingBox)
    lower, upper = box.get_lower(), box.get_upper()
    assert tuple(lower) == (1.0, 2.0, 3.0) and tuple(upper) == (1.0, 2.0, 3.0)


def test_clip_image_bounds_are_infinite_and_follow_the_clip_mode():
    r = Raster(Point3f(1, 2, 3), Raster.RASTER_COLOR, 0, 0, 4, 4, None, None)
    shape = Shape3D(r)
    r.setClipMode(Raster.CLIP_IMAGE)
    assert shape.getBounds()._infinite
    r.setClipMode(Raster.CLIP_POSITION)
    assert not shape.getBounds()._infinite
    r.setPosition(Point3f(0, 0, 0))
    assert tuple(shape.getBounds().get_upper()) == (0.0, 0.0, 0.0)


def test_group_bounds_through_a_transform():
    t = Transform3D()
    t.setTranslation(Vector3d(1.0, 0.0, 0.0))
    tg = TransformGroup(t)
    tg.addChild(Shape3D(Raster(Point3f(0, 2, 0), Raster.RASTER_COLOR, 0, 0, 1, 1, None, None)))
    root = BranchGroup()
    root.addChild(tg)
    sphere = root.getBounds()
    assert tuple(sphere.getCenter()) == (1.0, 2.0, 0.0) and sphere.getRadius() == 0.0


# -- Shape3D's geometry kinds --------------------------------------------------------------------------------
def test_a_raster_does_not_mix_with_other_geometry_kinds():
    tri = TriangleArray(3, TriangleArray.COORDINATES)
    shape = Shape3D(Raster())
    for other in (tri, PointArray(1, PointArray.COORDINATES), Text3D()):
        with pytest.raises(IllegalArgumentException, match="one kind of geometry"):
            shape.addGeometry(other)
    with pytest.raises(IllegalArgumentException):
        Shape3D(tri).addGeometry(Raster())
    shape.addGeometry(Raster())  # rasters together are fine
    assert shape.numGeometries() == 2


def test_set_geometry_replaces_the_only_raster_with_another_kind():
    shape = Shape3D(Raster())
    shape.setGeometry(TriangleArray(3, TriangleArray.COORDINATES), 0)  # the slot it replaces does not count
    with pytest.raises(IllegalArgumentException):
        shape.insertGeometry(Raster(), 0)


# -- cloning -------------------------------------------------------------------------------------------------
def test_clone_node_component_shares_or_duplicates_the_image():
    img, depth = image(), DepthComponentInt(2, 2)
    r = Raster(
        Point3f(1, 2, 3), Raster.RASTER_COLOR_DEPTH, Raster.CLIP_IMAGE, (1, 1), (2, 2), (3, 3), img, depth
    )
    copy = r.cloneNodeComponent(False)
    assert copy.getImage() is img and copy.getDepthComponent() is depth
    assert (copy.getClipMode(), copy.getSrcOffset(), copy.getSize(), copy.getDstOffset()) == (
        1,
        (1, 1),
        (2, 2),
        (3, 3),
    )
    assert tuple(copy.getPosition()) == (1.0, 2.0, 3.0) and copy.getType() == 3
    deep = r.cloneNodeComponent(True)
    assert deep.getImage() is not img and isinstance(deep.getImage(), ImageComponent2D)
    assert deep.getDepthComponent() is not depth and deep.getDepthComponent().getWidth() == 2


# -- the seam ------------------------------------------------------------------------------------------------
def test_split_rasters_gives_plain_raster_data():
    img = image(4, 3)
    r = Raster(Point3f(1, 2, 3), Raster.RASTER_COLOR, Raster.CLIP_IMAGE, (1, 0), (2, 3), (5, 6), img, None)
    others, rasters, uses = split_rasters([r])
    assert others == [] and uses == [r, img]
    (data,) = rasters
    assert isinstance(data, RasterData)
    assert (data.type, data.clip_mode, data.position, data.src_offset, data.size, data.dst_offset) == (
        1,
        1,
        (1.0, 2.0, 3.0),
        (1, 0),
        (2, 3),
        (5, 6),
    )
    assert data.image is img and data.image_components == 3 and not data.image_y_up and not data.depth
    tri = TriangleArray(3, TriangleArray.COORDINATES)
    assert split_rasters([tri]) == ([tri], (), [])


# -- DepthComponent* ----------------------------------------------------------------------------------------
def test_depth_component_is_abstract():
    with pytest.raises(TypeError):
        DepthComponent(1, 1)


def test_depth_component_float_data():
    d = DepthComponentFloat(3, 2)
    assert (d.getWidth(), d.getHeight()) == (3, 2)
    d.setDepthData([0.5, 0.25])
    out = [9.0] * 7
    assert d.getDepthData(out) is out
    assert out == [0.5, 0.25, 0.0, 0.0, 0.0, 0.0, 9.0]
    np.testing.assert_array_equal(d.getDepthData(), np.array([0.5, 0.25, 0, 0, 0, 0], np.float32))
    with pytest.raises(IndexError):
        d.setDepthData([0.0] * 7)
    with pytest.raises(IndexError):
        d.getDepthData([0.0] * 5)


def test_depth_component_int_data_takes_java_ints_and_unsigned_values():
    d = DepthComponentInt(2, 2)
    d.setDepthData([-1, 0, 2**32 - 1, 7])
    assert d.getDepthData().tolist() == [2**32 - 1, 0, 2**32 - 1, 7]
    arr = np.zeros(4, np.int64)
    d.getDepthData(arr)
    assert arr.tolist() == [2**32 - 1, 0, 2**32 - 1, 7]
    with pytest.raises(IllegalArgumentException):
        d.setDepthData([2**32])
    with pytest.raises(TypeError):
        d.setDepthData([0.5])


def test_depth_data_writes_are_refused_once_compiled_and_reads_need_the_capability():
    d = DepthComponentFloat(1, 1)
    d.clearCapability(DepthComponent.ALLOW_DATA_READ)
    compiled(Raster(Point3f(), Raster.RASTER_DEPTH, 0, 0, 1, 1, None, d))
    assert d.isCompiled()
    with pytest.raises(RestrictedAccessException):
        d.setDepthData([0.5])
    with pytest.raises(CapabilityNotSetException):
        d.getDepthData()
    assert d.getWidth() == 1


def test_depth_component_native_hides_its_data_and_bad_sizes_raise():
    d = DepthComponentNative(4, 2)
    assert (d.getWidth(), d.getHeight()) == (4, 2)
    assert not hasattr(d, "getDepthData") and not hasattr(d, "setDepthData")
    with pytest.raises(IllegalArgumentException):
        DepthComponentFloat(-1, 2)
    with pytest.raises(TypeError):
        DepthComponentInt(1.5, 2)
    empty = DepthComponentFloat(0, 0)
    assert empty.getDepthData().size == 0


def test_depth_component_clone_copies_the_values():
    d = DepthComponentFloat(2, 1)
    d.setDepthData([0.1, 0.2])
    copy = d.cloneNodeComponent(True)
    d.setDepthData([0.9, 0.9])
    np.testing.assert_allclose(copy.getDepthData(), [0.1, 0.2], rtol=1e-6)
