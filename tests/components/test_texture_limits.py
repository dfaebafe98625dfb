"""TextureLoader's limits: what is not a regular file, the size limit, and what a texture costs in memory.

No timing here; the memory figures of an 8192x8192 texture are printed by
``benchmarks/bench_texture_memory.py``.  The memory checks below load a
4096x4096 texture in a fresh interpreter and read its peak RSS from
``/proc/self/status`` (``VmHWM``: the peak of that process alone, which
``ru_maxrss`` is not on Linux -- it carries over the peak of the forking
parent, here pytest).
"""

import json
import os
import socket
import stat
import struct
import subprocess
import sys
import threading
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import scenegraph.utils.image.texture_loader as tl_module
from scenegraph import Texture, TextureLoader
from scenegraph.utils.image.texture_loader import (
    MAX_IMAGE_PIXELS,
    MAX_IMAGE_SIDE,
    ImageException,
    ImageFileError,
    ImageTooLargeError,
)

ROOT = Path(__file__).resolve().parents[2]


def _png_header(width: int, height: int) -> bytes:
    """A PNG whose header says width x height (RGBA) and whose pixel data is empty: tiny on disk."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    empty = zlib.compress(b"")
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", empty) + chunk(b"IEND", b"")


# -- what is not a regular file --------------------------------------------------------------------------


def _load_fifo_with_rescue(path: Path):
    """TextureLoader(path) on a FIFO; if it blocks in open() (the old bug), a writer unblocks it after 10 s.

    The call can then not hang the test suite whatever the implementation
    does; the test still fails, because the rescue is recorded.
    """
    rescued = []

    def rescue():
        try:
            fd = os.open(path, os.O_WRONLY | os.O_NONBLOCK)  # succeeds only while someone waits to read
        except OSError:
            return
        rescued.append(True)
        os.close(fd)

    timer = threading.Timer(10.0, rescue)
    timer.start()
    try:
        with pytest.raises(ImageException) as info:
            TextureLoader(str(path))
    finally:
        timer.cancel()
    assert not rescued, "TextureLoader blocked opening a FIFO"
    return info.value


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes on this platform")
def test_fifo_is_refused_at_once_naming_the_path(tmp_path):
    fifo = tmp_path / "texture.png"
    os.mkfifo(fifo)
    error = _load_fifo_with_rescue(fifo)
    assert isinstance(error, ImageFileError) and isinstance(error, OSError)
    assert str(fifo) in str(error) and "FIFO" in str(error) and "regular files only" in str(error)
    assert error.filename == str(fifo)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes on this platform")
def test_symlink_to_a_fifo_is_refused(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    link = tmp_path / "texture.png"
    link.symlink_to(fifo)
    error = _load_fifo_with_rescue(link)
    assert str(link) in str(error) and "FIFO" in str(error)


def test_directory_is_refused(tmp_path):
    folder = tmp_path / "textures.png"
    folder.mkdir()
    with pytest.raises(ImageFileError, match="is a directory, not an image file") as info:
        TextureLoader(folder)
    assert str(folder) in str(info.value)


@pytest.mark.parametrize("device", ["/dev/null", "/dev/zero"])
def test_character_device_is_refused(device):
    if not os.path.exists(device) or not stat.S_ISCHR(os.stat(device).st_mode):
        pytest.skip(f"no character device {device} here")
    with pytest.raises(ImageFileError, match="is a character device") as info:
        TextureLoader(device)  # /dev/zero would otherwise be read forever
    assert device in str(info.value)


@pytest.mark.skipif(not hasattr(socket, "AF_UNIX"), reason="no Unix sockets on this platform")
def test_socket_is_refused(tmp_path):
    path = tmp_path / "s.png"
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        server.bind(str(path))
    except OSError as exc:  # e.g. a path too long for sun_path
        server.close()
        pytest.skip(f"cannot bind a Unix socket here: {exc}")
    try:
        with pytest.raises(ImageFileError, match="is a socket"):
            TextureLoader(path)
    finally:
        server.close()


def test_symlink_to_a_regular_file_is_read(tmp_path):
    real = tmp_path / "real.png"
    Image.new("RGB", (4, 4), (10, 20, 30)).save(real)
    link = tmp_path / "link.png"
    link.symlink_to(real)
    assert tuple(TextureLoader(link).get_texture()._level0_rgba()[0, 0]) == (10, 20, 30, 255)


def test_name_with_a_nul_byte_is_a_clear_error():
    with pytest.raises(ImageFileError, match="cannot read image file"):
        TextureLoader("bad\0name.png")


# -- the size limit --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "width, height, ok",
    [
        (8192, 8192, True),  # the largest square: 2**26 pixels
        (16384, 4096, True),  # the widest at the pixel limit
        (16384, 1, True),
        (8192, 8193, False),  # one row over the pixel count
        (16384, 4097, False),
        (16385, 1, False),  # over the side limit
        (1, 16385, False),
    ],
)
def test_limit_boundaries_from_the_file_header(tmp_path, width, height, ok):
    path = tmp_path / f"header_{width}x{height}.png"
    path.write_bytes(_png_header(width, height))
    if ok:
        # Within the limit the pixels are decoded: the empty pixel data is then the error (not the size).
        with pytest.raises(ImageFileError, match="corrupt or truncated") as info:
            TextureLoader(path)
        assert not isinstance(info.value, ImageTooLargeError)
        return
    with pytest.raises(ImageTooLargeError) as info:
        TextureLoader(path)
    message = str(info.value)
    assert path.name in message and f"{width}x{height}" in message
    assert f"{MAX_IMAGE_SIDE} pixels a side" in message and f"{MAX_IMAGE_PIXELS} pixels in all" in message
    assert f"{width * height * 4 / 2**20:,.0f} MiB of RGBA texels" in message  # what it would have cost
    assert isinstance(info.value, ValueError) and info.value.filename == str(path)


def test_limit_applies_to_arrays_pil_images_and_scaled_images():
    with pytest.raises(ImageTooLargeError, match=r"numpy array \(1, 16385\)"):
        TextureLoader(np.zeros((1, 16385), np.uint8))
    with pytest.raises(ImageTooLargeError, match="PIL image 16385x1"):
        TextureLoader(Image.new("L", (16385, 1)))
    loader = TextureLoader(Image.new("RGB", (2, 2)))
    with pytest.raises(ImageTooLargeError, match="scaled is 8193x8192"):
        loader.get_scaled_image(8193, 8192)


def test_limits_are_the_documented_ones():
    assert (MAX_IMAGE_SIDE, MAX_IMAGE_PIXELS) == (16384, 8192 * 8192)
    assert tl_module.MAX_IMAGE_PIXELS * 4 == 256 * 2**20  # the largest texture: 256 MiB of RGBA texels


# -- memory: no needless copies --------------------------------------------------------------------------


def test_file_texture_shares_the_decoded_image(tmp_path):
    path = tmp_path / "rgba.png"
    Image.new("RGBA", (64, 32), (1, 2, 3, 4)).save(path)
    loader = TextureLoader(path, TextureLoader.ALLOW_NON_POWER_OF_TWO)
    level0 = loader.get_texture().get_image(0)
    assert level0._image is loader._image is loader.get_image()._image  # one decoded image, no copies
    copy = level0.get_image()  # by copy: what a caller gets is still its own
    copy.putpixel((0, 0), (9, 9, 9, 9))
    assert level0._image.getpixel((0, 0)) == (1, 2, 3, 4)


def test_caller_images_are_still_copied(tmp_path):
    mine = Image.new("RGBA", (8, 8), (1, 2, 3, 4))
    level0 = TextureLoader(mine).get_texture().get_image(0)
    mine.putpixel((0, 0), (200, 200, 200, 200))  # the caller changes its image afterwards
    assert level0._image is not mine and level0._image.getpixel((0, 0)) == (1, 2, 3, 4)
    array = np.zeros((8, 8, 4), np.uint8)
    from_array = TextureLoader(array).get_texture().get_image(0)
    array[...] = 77
    assert from_array._image.getpixel((0, 0)) == (0, 0, 0, 0)
    by_ref = TextureLoader(mine, TextureLoader.BY_REFERENCE).get_texture().get_image(0)
    assert by_ref._image is mine  # BY_REFERENCE keeps the caller's image, as in Java3D


@pytest.mark.parametrize("y_up", [False, True])
@pytest.mark.parametrize("fmt", ["RGBA", "RGB", "LUMINANCE", "LUM8_ALPHA8", "ALPHA", "INTENSITY"])
def test_level_rgba_by_rows_matches_the_whole_level(fmt, y_up):
    rng = np.random.default_rng(3)
    pixels = rng.integers(0, 256, (37, 5, 4), dtype=np.uint8)
    flags = TextureLoader.ALLOW_NON_POWER_OF_TWO | (TextureLoader.Y_UP if y_up else 0)
    texture = TextureLoader(pixels, fmt, flags).get_texture()
    whole = texture._level_rgba(0)
    assert whole.shape == (37, 5, 4) and whole.flags.c_contiguous and whole.flags.writeable
    for start, stop in [(0, 37), (0, 1), (36, 37), (5, 18), (30, 99), (-4, 3)]:
        band = texture._level_rgba(0, (start, stop))
        assert band.flags.c_contiguous
        assert np.array_equal(band, whole[max(start, 0):stop]), (start, stop)
    assert texture._level_rgba(0, (20, 10)).shape == (0, 5, 4)


def test_upload_bands_are_bounded_and_reassemble_the_level():
    _textures = pytest.importorskip("scenegraph.backend._textures")
    from scenegraph.render.extract import _texture_data

    pixels = np.random.default_rng(4).integers(0, 256, (300, 200, 4), dtype=np.uint8)
    texture = TextureLoader(pixels, TextureLoader.ALLOW_NON_POWER_OF_TWO | TextureLoader.GENERATE_MIPMAP)
    texture = texture.get_texture()
    texture.set_min_filter(Texture.MULTI_LEVEL_LINEAR)
    data = _texture_data(texture)
    sizes = _textures.level_sizes(data)
    assert sizes[0] == (0, 200, 300) and len(sizes) == texture.num_mip_map_levels()
    band_bytes = 200 * 4 * 7  # seven rows of level 0 at a time
    bands = list(_textures.level_bands(data, 0, 200, 300, band_bytes))
    assert all(band.nbytes <= band_bytes for _, band in bands) and len(bands) == 43
    assert [row for row, _ in bands] == list(range(0, 300, 7))
    assert np.array_equal(np.concatenate([band for _, band in bands]), texture._level_rgba(0))
    for level, rgba in _textures.level_images(data):
        assert np.array_equal(rgba, texture._level_rgba(level))


# Runs in a fresh interpreter: argv = PNG path, "1" to draw; prints the peak each case adds.
# Between cases it resets the process's peak (writing 5 to /proc/self/clear_refs, Linux 4.0+).
_PEAK = r"""
import gc, json, sys
import numpy as np
import scenegraph
from scenegraph import Appearance, Primitive, Sphere, TextureLoader

path, render = sys.argv[1], sys.argv[2] == "1"

def status(key):
    with open("/proc/self/status") as lines:
        return next(int(line.split()[1]) for line in lines if line.startswith(key + ":"))

def draw(texture):
    appearance = Appearance()
    if texture is not None:
        appearance.setTexture(texture)
    scenegraph.snapshot(Sphere(0.4, Primitive.GENERATE_TEXTURE_COORDS, 8, appearance), size=(32, 32))

if render:  # the GL context, pyrender, the driver and the shaders: not the texture's cost
    draw(None)
    for flags in (0, TextureLoader.GENERATE_MIPMAP):
        draw(TextureLoader(np.zeros((8, 8, 4), np.uint8), flags).getTexture())
from PIL import Image
with Image.open(path) as header:
    raw_kib = header.size[0] * header.size[1] * 4 / 1024
out = {}
for mipmap in (False, True):
    gc.collect()
    with open("/proc/self/clear_refs", "w") as clear:
        clear.write("5")  # VmHWM := VmRSS
    start = status("VmRSS")
    texture = TextureLoader(path, TextureLoader.GENERATE_MIPMAP if mipmap else 0).getTexture()
    if render:
        draw(texture)
    out["mipmap" if mipmap else "base"] = (status("VmHWM") - start) / raw_kib
    del texture
print(json.dumps(out))
"""

SIDE = 4096  # 64 MiB of RGBA texels


@pytest.fixture(scope="module")
def big_png(tmp_path_factory):
    ramp = np.linspace(0, 255, SIDE).astype(np.uint8)
    pixels = np.empty((SIDE, SIDE, 4), np.uint8)
    pixels[..., 0], pixels[..., 1], pixels[..., 2], pixels[..., 3] = ramp[None, :], ramp[:, None], 50, 255
    path = tmp_path_factory.mktemp("texture_memory") / "big.png"
    Image.fromarray(pixels, "RGBA").save(path, compress_level=1)
    return path


def _peaks(path: Path, render: bool) -> dict:
    """The peak RSS loading (and drawing) the texture adds, in raw RGBA sizes: {"base": .., "mipmap": ..}."""
    if not os.access("/proc/self/clear_refs", os.W_OK):
        pytest.skip("needs Linux's /proc/self/clear_refs to reset the peak RSS between cases")
    done = subprocess.run(
        [sys.executable, "-c", _PEAK, str(path), "1" if render else "0"],
        capture_output=True, text=True, timeout=300, cwd=ROOT,
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_loading_a_texture_costs_its_texels_once(big_png):
    """A 4096x4096 RGBA file: decoded once, shared by the loader and level 0 (no copy).

    The texture costs its raw RGBA bytes, +1/3 for the mip chain (measured
    1.01 and 1.33 here); before, every level was copied once more (2.0 and 2.6).
    """
    peaks = _peaks(big_png, render=False)
    # bounds halfway between the measured cost and the old one: a lost copy fails, allocator noise does not
    assert peaks["base"] < 1.5 and peaks["mipmap"] < 2.0, peaks


@pytest.mark.gl
def test_drawing_a_texture_adds_no_more_than_the_drivers_copy(big_png):
    """Loading plus the upload: the images (1, or 4/3 with mipmaps) and the GL driver's copy, as much again.

    With llvmpipe the driver's copy is in the process's memory; the upload
    converts 2 MiB bands one at a time and allocates every level at once, so
    little else adds up (measured 2.15 and 2.66 here; before: 5.2 and 6.6).  A
    GPU driver keeps its copy in video memory, and the figures are lower.
    """
    peaks = _peaks(big_png, render=True)
    # bounds well under the old cost (5.2, 6.6) with room for the driver's allocator (2.15 / 2.66 seen, 2.51 once)
    assert peaks["base"] < 3.5 and peaks["mipmap"] < 4.5, peaks


def _minified_sphere_images(storage: bool):
    """Small textured spheres (so the mip levels are sampled), drawn with or without glTexStorage2D."""
    import scenegraph
    from scenegraph import Appearance, Primitive, Sphere
    from scenegraph.backend import _textures

    rng = np.random.default_rng(5)
    images = []
    for flags, min_filter, base in [
        (TextureLoader.GENERATE_MIPMAP, Texture.MULTI_LEVEL_LINEAR, 0),  # uploaded levels
        (TextureLoader.GENERATE_MIPMAP, Texture.MULTI_LEVEL_POINT, 2),  # base level 2: levels 2.. only
        (0, Texture.MULTI_LEVEL_LINEAR, 0),  # BASE_LEVEL + multi-level filter: GL generates the levels
    ]:
        texture = TextureLoader(rng.integers(0, 256, (64, 64, 3), dtype=np.uint8), flags).getTexture()
        texture.setMinFilter(min_filter)
        if base:
            texture.setBaseLevel(base)
        appearance = Appearance()
        appearance.setTexture(texture)
        if storage:
            image = scenegraph.snapshot(Sphere(0.3, Primitive.GENERATE_TEXTURE_COORDS, 16, appearance), (32, 32))
        else:
            saved = list(_textures._TEXTURE_STORAGE)
            _textures._TEXTURE_STORAGE[:] = [False]  # as on a context without GL 4.2 / ARB_texture_storage
            try:
                image = scenegraph.snapshot(
                    Sphere(0.3, Primitive.GENERATE_TEXTURE_COORDS, 16, appearance), (32, 32)
                )
            finally:
                _textures._TEXTURE_STORAGE[:] = saved
        images.append(np.asarray(image))
    return images


@pytest.mark.gl
def test_immutable_storage_draws_what_level_by_level_upload_draws():
    from scenegraph.backend import _textures

    with_storage = _minified_sphere_images(True)
    if _textures._TEXTURE_STORAGE != [True]:
        pytest.skip("this GL context has no glTexStorage2D: there is only the level-by-level upload")
    level_by_level = _minified_sphere_images(False)
    for a, b in zip(with_storage, level_by_level):
        assert (a.max(axis=2) > 0).mean() > 0.04  # the sphere (a 10-pixel disc) was drawn
        assert np.array_equal(a, b)
    assert not np.array_equal(with_storage[0], with_storage[1])  # the base level 2 texture is coarser
