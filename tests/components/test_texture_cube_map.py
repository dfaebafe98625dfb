"""TextureCubeMap, Texture3D and ImageComponent3D as data (Java3D's API, capabilities and exceptions; no rendering).

What Java3D 1.6's code does (``TextureCubeMap.java`` / ``TextureCubeMapRetained.java``,
``Texture3D.java`` / ``Texture3DRetained.java``, ``ImageComponent3D.java`` / ``ImageComponent3DRetained.java``,
``TextureRetained.checkImageSize``), with the exception strings it throws quoted where a test checks one.
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    CapabilityNotSetException,
    IllegalArgumentException,
    IllegalSharingException,
    ImageComponent,
    ImageComponent2D,
    ImageComponent3D,
    RestrictedAccessException,
    Texture,
    Texture2D,
    Texture3D,
    TextureCubeMap,
)
from scenegraph.core.scene_graph_object import _change_live, _mark_compiled
from scenegraph.render.extract import _texture_data

RGB = ImageComponent.FORMAT_RGB
FREEZE = pytest.mark.parametrize("freeze", [lambda o: _change_live(o, +1), _mark_compiled], ids=["live", "compiled"])


def face(size, color=(10, 20, 30)):
    return ImageComponent2D(RGB, np.full((size, size, 3), color, np.uint8))


def volume(width, height, depth, fmt=RGB, **kw):
    return ImageComponent3D(fmt, [np.full((height, width, 3), 10 * k, np.uint8) for k in range(depth)], **kw)


def full_cube(size=4, mode=Texture.BASE_LEVEL):
    cube = TextureCubeMap(mode, Texture.RGB, size)
    for f in range(6):
        level, s = 0, size
        while True:
            cube.setImage(level, f, face(s, (f * 40, level, 0)))
            if mode == Texture.BASE_LEVEL or s == 1:
                break
            level, s = level + 1, s // 2
    return cube


# -- TextureCubeMap ------------------------------------------------------------------------------------------
def test_face_constants_are_java3ds():
    assert (TextureCubeMap.POSITIVE_X, TextureCubeMap.NEGATIVE_X, TextureCubeMap.POSITIVE_Y,
            TextureCubeMap.NEGATIVE_Y, TextureCubeMap.POSITIVE_Z, TextureCubeMap.NEGATIVE_Z) == (0, 1, 2, 3, 4, 5)
    assert issubclass(TextureCubeMap, Texture) and not issubclass(TextureCubeMap, Texture2D)


def test_constructors_make_square_textures():
    cube = TextureCubeMap(Texture.MULTI_LEVEL_MIPMAP, Texture.RGBA, 8)
    assert (cube.getWidth(), cube.getHeight(), cube.getFormat(), cube.getBoundaryWidth()) == (8, 8, Texture.RGBA, 0)
    assert cube.numMipMapLevels() == 4 and cube.getMaximumLevel() == 3
    assert TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4, 1).getBoundaryWidth() == 1
    kw = TextureCubeMap(mip_map_mode=Texture.BASE_LEVEL, format=Texture.RGB, width=2)
    assert kw.getHeight() == 2
    empty = TextureCubeMap()
    assert empty.getWidth() == 0 and empty.getImage(0, TextureCubeMap.POSITIVE_X) is None
    assert empty.getImages(TextureCubeMap.NEGATIVE_Z) is None


def test_non_power_of_two_widths_are_accepted_as_since_java3d_1_5():
    assert TextureCubeMap(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 6).numMipMapLevels() == 3  # 6, 3, 1


@pytest.mark.parametrize("args", [(Texture.BASE_LEVEL, Texture.RGB, 0), (Texture.BASE_LEVEL, 99, 4),
                                  (7, Texture.RGB, 4), (Texture.BASE_LEVEL, Texture.RGB, 4, 2)])
def test_bad_constructor_arguments(args):
    with pytest.raises(IllegalArgumentException):
        TextureCubeMap(*args)


def test_constructor_takes_cube_map_arities_only():
    with pytest.raises(TypeError, match="takes 0, 3"):
        TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4, 4, 0)  # Texture2D's (.., width, height, boundary)
    with pytest.raises(TypeError):
        TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, height=4)


def test_set_and_get_each_face():
    cube = TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4)
    images = [face(4) for _ in range(6)]
    for f, image in enumerate(images):
        cube.setImage(0, f, image)
    assert [cube.getImage(0, f) for f in range(6)] == images
    assert cube.getImages(TextureCubeMap.POSITIVE_Y) == [images[2]]
    cube.set_image(0, TextureCubeMap.POSITIVE_Y, None)
    assert cube.get_image(0, 2) is None and cube.getImage(0, 3) is images[3]


def test_set_images_per_face_checks_every_image_first():
    cube = TextureCubeMap(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 4)
    good = [face(4), face(2), face(1)]
    cube.setImages(TextureCubeMap.NEGATIVE_X, good)
    assert cube.getImages(1) == good and cube.getImages(0) == [None, None, None]
    with pytest.raises(IllegalArgumentException, match="3 levels"):  # Java3D "Texture20"
        cube.setImages(0, good[:2])
    with pytest.raises(IllegalArgumentException, match="level 1"):
        cube.setImages(0, [face(4), face(4), face(1)])
    assert cube.getImages(0) == [None, None, None]  # nothing stored


@pytest.mark.parametrize("f", [-1, 6])
def test_an_illegal_face_raises_illegal_argument(f):  # Java3D "TextureCubeMap4: illegal cube map face"
    cube = TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4)
    for call in (lambda: cube.setImage(0, f, face(4)), lambda: cube.getImage(0, f),
                 lambda: cube.setImages(f, [face(4)]), lambda: cube.getImages(f)):
        with pytest.raises(IllegalArgumentException, match="illegal cube map face"):
            call()


def test_image_size_must_match_the_level():  # Java3D "TextureRetained1: Texture:illegal image size"
    cube = TextureCubeMap(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 8)
    with pytest.raises(IllegalArgumentException, match="must be 8x8"):
        cube.setImage(0, 0, face(4))
    with pytest.raises(IllegalArgumentException, match="must be 4x4"):
        cube.setImage(1, 0, ImageComponent2D(RGB, np.zeros((4, 2, 3), np.uint8)))
    bordered = TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4, 1)
    bordered.setImage(0, 5, face(6))  # plus the boundary texels
    with pytest.raises(IllegalArgumentException, match="boundary"):
        bordered.setImage(0, 5, face(4))


def test_level_out_of_range_and_wrong_image_classes():
    cube = TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 2)
    with pytest.raises(IndexError):
        cube.setImage(1, 0, face(1))
    with pytest.raises(IndexError):
        cube.getImage(1, 0)
    with pytest.raises(IllegalArgumentException, match="cannot use ImageComponent3D"):  # "TextureCubeMap3"
        cube.setImage(0, 0, volume(2, 2, 2))
    with pytest.raises(TypeError):
        cube.setImage(0, 0, "not an image")
    with pytest.raises(IllegalArgumentException, match="no size"):  # "TextureRetained0"
        TextureCubeMap().setImage(0, 0, face(2))


def test_the_level_only_image_methods_are_unsupported():  # Java3D: UnsupportedOperationException
    cube = full_cube()
    for call in (lambda: cube.setImage(0, face(4)), lambda: cube.setImages([face(4)]),
                 lambda: cube.getImage(0), lambda: cube.getImages(), lambda: cube.images):
        with pytest.raises(NotImplementedError, match="not supported"):
            call()


@FREEZE
def test_image_capabilities(freeze):
    cube = full_cube()
    freeze(cube)
    assert cube.getImage(0, 1) is not None  # ALLOW_IMAGE_READ is set by default
    with pytest.raises(CapabilityNotSetException):
        cube.setImage(0, 1, face(4))
    with pytest.raises(CapabilityNotSetException):
        cube.setImages(1, [face(4)])
    other = full_cube()
    other.clearCapability(Texture.ALLOW_IMAGE_READ)
    other.setCapability(Texture.ALLOW_IMAGE_WRITE)
    freeze(other)
    other.setImage(0, 1, face(4))
    with pytest.raises(CapabilityNotSetException):
        other.getImage(0, 1)
    with pytest.raises(CapabilityNotSetException):
        other.getImages(1)
    with pytest.raises(RestrictedAccessException):
        other.setMipMapMode(Texture.MULTI_LEVEL_MIPMAP)


def test_a_live_cube_map_refuses_an_off_screen_buffer_and_takes_its_faces_live():
    cube = full_cube()
    cube.setCapability(Texture.ALLOW_IMAGE_WRITE)
    _change_live(cube, +1)
    assert all(cube.getImage(0, f)._live_count == 1 for f in range(6))
    buffer = face(4)
    buffer._used_by_off_screen = True
    with pytest.raises(IllegalSharingException):
        cube.setImage(0, 3, buffer)
    old, new = cube.getImage(0, 3), face(4)
    cube.setImage(0, 3, new)
    assert old._live_count == 0 and new._live_count == 1


def test_complete_only_with_every_face_and_level():
    cube = full_cube(4, Texture.MULTI_LEVEL_MIPMAP)
    assert cube.render_data()["complete"]
    cube.setImage(2, TextureCubeMap.NEGATIVE_Y, None)
    assert not cube.render_data()["complete"]
    cube.setMaximumLevel(1)  # levels 0..1 are enough now
    assert cube.render_data()["complete"]
    assert not TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4).render_data()["complete"]


def test_mip_map_mode_resizes_every_face():
    cube = full_cube(4, Texture.BASE_LEVEL)
    cube.setMipMapMode(Texture.MULTI_LEVEL_MIPMAP)
    assert all(len(cube.getImages(f)) == 3 for f in range(6))
    cube.setMipMapMode(Texture.BASE_LEVEL)
    assert all(len(cube.getImages(f)) == 1 and cube.getImage(0, f) is not None for f in range(6))


def test_clone_shares_or_copies_every_face():
    cube = full_cube()
    shared = cube.cloneNodeComponent(False)
    assert isinstance(shared, TextureCubeMap) and shared.getWidth() == 4
    assert all(shared.getImage(0, f) is cube.getImage(0, f) for f in range(6))
    for f in range(6):
        cube.getImage(0, f).setDuplicateOnCloneTree(True)
    copied = cube.cloneNodeComponent(True)
    assert all(copied.getImage(0, f) is not cube.getImage(0, f) for f in range(6))
    copied.setImage(0, 0, None)
    assert cube.getImage(0, 0) is not None  # the face lists are the copy's own


def test_render_data_and_texture_data_name_each_face():
    cube = full_cube()
    data = cube.render_data()
    assert data["target"] == "cube" and len(data["faces"]) == 6
    assert data["images"] == data["faces"][0]
    td = _texture_data(cube)
    assert td.target == "cube" and td.levels[0][0] == 0
    assert td.levels[0][1] == tuple(id(cube.getImage(0, f)) for f in range(6))
    before = td
    cube.getImage(0, 4).set(np.zeros((4, 4, 3), np.uint8))  # a new image revision: a new upload identity
    assert _texture_data(cube) != before
    # face f is layer f of the render contract, bottom row first
    rgba = cube.render_level_rgba(0, layer=TextureCubeMap.NEGATIVE_Z)
    assert rgba.shape == (4, 4, 4) and tuple(rgba[0, 0, :3]) == (200, 0, 0)


# -- Texture3D -----------------------------------------------------------------------------------------------
def test_texture3d_constructors_and_defaults():
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 4, 2, 8)
    assert (t.getWidth(), t.getHeight(), t.getDepth(), t.getBoundaryWidth()) == (4, 2, 8, 0)
    assert t.getBoundaryModeR() == Texture.WRAP and t.boundary_mode_r == Texture.WRAP and t.depth == 8
    assert Texture3D(Texture.BASE_LEVEL, Texture.RGB, 4, 4, 4, 1).getBoundaryWidth() == 1
    assert Texture3D().getDepth() == 0 and Texture3D().getImage(0) is None
    # mipmap levels counted from width and height only, as Java3D does
    assert Texture3D(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 2, 2, 64).numMipMapLevels() == 2
    assert Texture3D(depth=3, mip_map_mode=Texture.BASE_LEVEL, format=Texture.RGB, width=2, height=2).getDepth() == 3


@pytest.mark.parametrize("depth", [0, -2])
def test_texture3d_depth_must_be_positive(depth):
    with pytest.raises(IllegalArgumentException, match="depth"):
        Texture3D(Texture.BASE_LEVEL, Texture.RGB, 4, 4, depth)


def test_boundary_mode_r():
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 2)
    for mode in (Texture.CLAMP, Texture.CLAMP_TO_EDGE, Texture.CLAMP_TO_BOUNDARY, Texture.WRAP):
        t.setBoundaryModeR(mode)
        assert t.getBoundaryModeR() == mode
    with pytest.raises(IllegalArgumentException):  # Java3D "Texture31"
        t.setBoundaryModeR(99)


@FREEZE
def test_texture3d_capabilities(freeze):
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 2)
    t.clearCapability(Texture.ALLOW_SIZE_READ)
    t.clearCapability(Texture.ALLOW_BOUNDARY_MODE_READ)
    freeze(t)
    with pytest.raises(RestrictedAccessException):  # no capability bit writes it (checkForLiveOrCompiled)
        t.setBoundaryModeR(Texture.CLAMP)
    with pytest.raises(CapabilityNotSetException):
        t.getBoundaryModeR()
    with pytest.raises(CapabilityNotSetException):
        t.getDepth()
    with pytest.raises(CapabilityNotSetException):
        t.setImage(0, volume(2, 2, 2))


def test_texture3d_levels_take_image_component_3ds_of_their_size():
    t = Texture3D(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 4, 4, 2)
    t.setImages([volume(4, 4, 2), volume(2, 2, 1), volume(1, 1, 1)])
    assert t.render_data()["complete"] and t.getImage(1).getDepth() == 1
    with pytest.raises(IllegalArgumentException, match="cannot use ImageComponent2D"):  # "Texture14"
        t.setImage(0, face(4))
    with pytest.raises(IllegalArgumentException, match="must be 2x2"):  # width / height: checkImageSize
        t.setImage(1, volume(4, 4, 1))
    with pytest.raises(IllegalArgumentException, match="slices"):  # the depth (Java3D does not check it)
        t.setImage(0, volume(4, 4, 3))
    with pytest.raises(IllegalArgumentException, match="cannot use ImageComponent3D"):  # "Texture8"
        Texture2D(Texture.BASE_LEVEL, Texture.RGB, 4, 4).setImage(0, volume(4, 4, 1))


def test_texture3d_slices_in_the_render_contract():
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 3, 4)
    t.setImage(0, volume(2, 3, 4))
    data = t.render_data()
    assert (data["target"], data["depth"], data["boundary_mode_r"]) == ("3d", 4, Texture.WRAP)
    assert t.render_level_depth(0) == 4 and t.render_level_size(0, 3) == (2, 3)
    assert [int(t.render_level_rgba(0, layer=k)[0, 0, 0]) for k in range(4)] == [0, 10, 20, 30]
    assert t.render_level_rgba(0, layer=4) is None
    t.setBoundaryModeR(Texture.CLAMP)
    t.setBoundaryColor(1, 0, 0, 1)
    td = _texture_data(t)
    assert (td.target, td.depth, td.wrap_r, td.border_color) == ("3d", 4, Texture.CLAMP, (1.0, 0.0, 0.0, 1.0))


def test_texture3d_incomplete_until_every_slice_is_set():
    ic = ImageComponent3D(RGB, 2, 2, 3)
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 3)
    t.setImage(0, ic)
    assert not t.render_data()["complete"]
    ic.set(0, np.zeros((2, 2, 3), np.uint8))
    ic.set(2, np.zeros((2, 2, 3), np.uint8))
    assert not t.render_data()["complete"]
    ic.set(1, np.zeros((2, 2, 3), np.uint8))
    assert t.render_data()["complete"]


def test_texture3d_clone_keeps_depth_boundary_and_r_mode():
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 4, 1)
    t.setBoundaryModeR(Texture.CLAMP_TO_EDGE)
    copy = t.cloneNodeComponent(True)
    assert (copy.getDepth(), copy.getBoundaryWidth(), copy.getBoundaryModeR()) == (4, 1, Texture.CLAMP_TO_EDGE)


# -- ImageComponent3D ----------------------------------------------------------------------------------------
def test_image_component_3d_constructors():
    ic = ImageComponent3D(RGB, 4, 2, 3)
    assert (ic.getWidth(), ic.getHeight(), ic.getDepth(), ic.isByReference(), ic.isYUp()) == (4, 2, 3, False, False)
    assert ic.getImage() == [None, None, None] and ic.getImage(1) is None
    flagged = ImageComponent3D(RGB, 4, 2, 3, True, True)
    assert flagged.isByReference() and flagged.isYUp()
    from_images = ImageComponent3D(ImageComponent.FORMAT_RGBA, [np.zeros((2, 4, 4), np.uint8)] * 5)
    assert (from_images.getWidth(), from_images.getHeight(), from_images.getDepth()) == (4, 2, 5)
    kw = ImageComponent3D(RGB, images=[np.zeros((1, 1, 3), np.uint8)], y_up=True)
    assert kw.depth == 1 and kw.isYUp()
    assert ImageComponent3D(RGB, [np.zeros((1, 1, 3), np.uint8)], True, False).isByReference()


@pytest.mark.parametrize("args", [(RGB, 0, 2, 2), (RGB, 2, 2, 0), (RGB, 2, -1, 2), (99, 2, 2, 2), (RGB, [])])
def test_image_component_3d_bad_sizes(args):
    with pytest.raises(IllegalArgumentException):
        ImageComponent3D(*args)


def test_image_component_3d_images_must_share_the_size():
    with pytest.raises(IllegalArgumentException, match="incompatible width"):  # "ImageComponent3D2"
        ImageComponent3D(RGB, [np.zeros((2, 2, 3), np.uint8), np.zeros((2, 3, 3), np.uint8)])
    ic = ImageComponent3D(RGB, 2, 2, 2)
    with pytest.raises(IllegalArgumentException, match="incompatible height"):  # "ImageComponent3D4"
        ic.set(0, np.zeros((3, 2, 3), np.uint8))
    with pytest.raises(IllegalArgumentException, match="incompatible depth"):  # "ImageComponent3D1"
        ic.set([np.zeros((2, 2, 3), np.uint8)])
    with pytest.raises(IndexError):
        ic.set(2, np.zeros((2, 2, 3), np.uint8))
    with pytest.raises(TypeError):
        ic.set(0, "pixels")


def test_image_component_3d_by_copy_and_by_reference():
    from PIL import Image

    source = Image.fromarray(np.full((2, 2, 3), 7, np.uint8))
    copy = ImageComponent3D(RGB, [source])
    assert copy.getImage(0) is not source and copy.getImage(0) is not copy.getImage(0)
    assert np.array_equal(np.asarray(copy.getImage(0)), np.asarray(source))
    ref = ImageComponent3D(RGB, [source], True, False)
    assert ref.getImage(0) is source and ref.getRenderedImage()[0] is source
    ref.set([np.zeros((2, 2, 3), np.uint8)])
    assert ref.getImage(0) is not source


@FREEZE
def test_image_component_3d_capabilities(freeze):
    ic = ImageComponent3D(RGB, 2, 2, 2)
    ic.setCapability(ImageComponent.ALLOW_IMAGE_WRITE)
    ic.clearCapability(ImageComponent.ALLOW_SIZE_READ)
    ic.clearCapability(ImageComponent.ALLOW_IMAGE_READ)
    freeze(ic)
    with pytest.raises(CapabilityNotSetException):
        ic.getDepth()
    with pytest.raises(CapabilityNotSetException):
        ic.getImage(0)
    # Java3D's set() calls checkForLiveOrCompiled(): never allowed once live or compiled
    with pytest.raises(RestrictedAccessException):
        ic.set(0, np.zeros((2, 2, 3), np.uint8))


def test_a_new_slice_changes_the_texture3d_upload_identity():
    ic = volume(2, 2, 2)
    t = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 2, 2, 2)
    t.setImage(0, ic)
    before = _texture_data(t)
    ic.set(1, np.full((2, 2, 3), 99, np.uint8))
    assert _texture_data(t) != before
    assert ic in t.render_components()
