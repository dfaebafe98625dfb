"""scenegraph.loaders._safety directly: resolve_reference on every kind of reference, read_bytes, open_image."""

from __future__ import annotations

import base64
import json
import os
import subprocess
import sys
import textwrap
import time
import warnings
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import hostile  # noqa: E402

from scenegraph.loaders import _safety  # noqa: E402
from scenegraph.loaders._safety import LoaderWarning, ReferenceRefused, open_image, read_bytes, resolve_reference  # noqa: E402
from scenegraph.loaders.base import ParsingErrorException  # noqa: E402


@pytest.fixture
def model(tmp_path) -> Path:
    """<tmp>/root/model/scene.gltf, with tex.png and sub/inner.png beside it and secrets outside."""
    folder = tmp_path / "root" / "model"
    (folder / "sub").mkdir(parents=True)
    (folder / "scene.gltf").write_text("{}")
    (folder / "tex.png").write_bytes(hostile.tiny_png())
    (folder / "sub" / "inner.png").write_bytes(hostile.tiny_png())
    (tmp_path / "root" / "secret.bin").write_bytes(b"secret")
    (tmp_path / "etc").mkdir()
    (tmp_path / "etc" / "passwd").write_bytes(b"root:x:0:0")
    (folder / "link_out.bin").symlink_to(tmp_path / "root" / "secret.bin")
    (folder / "link_in.png").symlink_to(folder / "tex.png")
    (folder / "link_dir").symlink_to(tmp_path / "root")
    return folder / "scene.gltf"


def test_reference_refused_is_a_parsing_error():
    assert issubclass(ReferenceRefused, ParsingErrorException)
    assert issubclass(LoaderWarning, UserWarning)


# -- resolve_reference: what is allowed --------------------------------------------------------------------------
@pytest.mark.parametrize("uri, relative", [
    ("tex.png", "tex.png"),
    ("sub/inner.png", "sub/inner.png"),
    ("./tex.png", "tex.png"),
    ("sub/../tex.png", "tex.png"),
    ("sub%2Finner.png", "sub/inner.png"),
    ("link_in.png", "tex.png"),  # a symlink that stays inside: its target
    ("not_there.png", "not_there.png"),  # inside, missing: resolving is not reading
])
def test_resolve_inside_the_folder(model, uri, relative):
    kind, where = resolve_reference(model, uri)
    assert kind == "file"
    assert where == os.path.realpath(model.parent / relative)


def test_resolve_relative_to_a_given_folder(model):
    kind, where = resolve_reference(model, "inner.png", folder=model.parent / "sub")
    assert (kind, where) == ("file", os.path.realpath(model.parent / "sub" / "inner.png"))
    with pytest.raises(ReferenceRefused, match="outside"):
        resolve_reference(model, "../tex.png", folder=model.parent / "sub")


@pytest.mark.parametrize("uri, payload", [
    ("data:application/octet-stream;base64," + base64.b64encode(b"\x00\x01binary").decode(), b"\x00\x01binary"),
    ("data:;base64,", b""),
    ("data:text/plain,hello%20world", b"hello world"),
    ("data:image/png;base64," + base64.b64encode(hostile.tiny_png()).decode(), hostile.tiny_png()),
])
def test_resolve_data_uris(model, uri, payload):
    assert resolve_reference(model, uri) == ("data", payload)


# -- resolve_reference: what is refused (a ReferenceRefused naming the model and the reason) -----------------------
def _refused(model, uri, reason: str, folder=None):
    with pytest.raises(ReferenceRefused) as info:
        resolve_reference(model, uri, folder)
    message = str(info.value)
    assert str(model) in message, message
    assert __import__("re").search(reason, message.replace(str(model), ""), __import__("re").IGNORECASE), message
    return message


@pytest.mark.parametrize("uri", [
    "../secret.bin", "../../etc/passwd", "sub/../../secret.bin", "%2e%2e/secret.bin", "%2E%2E%2Fsecret.bin",
    "link_out.bin", "link_dir/secret.bin", "sub/../../model/../secret.bin", "..", "../model_sibling/x.png",
])
def test_resolve_refuses_leaving_the_folder(model, uri):
    _refused(model, uri, r"outside")


def test_resolve_refuses_absolute_paths(model, tmp_path):
    for uri in (str(tmp_path / "root" / "secret.bin"), "/etc/passwd", str(model.parent / "tex.png"),
                "%2Fetc%2Fpasswd", "\\\\server\\share\\x.png", "\\etc\\passwd", "C:\\Windows\\win.ini",
                "c:/windows/win.ini", "//server/share/x.png"):
        _refused(model, uri, r"absolute|not read|outside")


@pytest.mark.parametrize("uri", [
    "file:///etc/passwd", "FILE:///etc/passwd", "file://localhost/etc/passwd", "http://127.0.0.1:9/x.bin",
    "https://example.invalid/x.bin", "HTTP://example.invalid/x.bin", "ftp://example.invalid/x", "smb://host/share",
    "javascript:alert(1)", "jar:file:///x.jar!/a.png", "c:relative.png",
])
def test_resolve_refuses_uri_schemes(model, uri):
    _refused(model, uri, r"not read|scheme|URI|URL")


@pytest.mark.parametrize("uri", ["", None, 7, b"tex.png", ["tex.png"]])
def test_resolve_refuses_empty_and_non_text(model, uri):
    _refused(model, uri, r"empty|non-text|text")


@pytest.mark.parametrize("uri", ["tex.png\x00.txt", "tex.png%00.txt", "%00"])
def test_resolve_refuses_nul_bytes(model, uri):
    """A NUL byte (raw or percent-encoded) is refused, not a ValueError from os.path.realpath."""
    _refused(model, uri, r"\bnul\b|null|\\x00|%00")


def test_resolve_a_very_long_reference(model):
    """A reference of 100,000 characters: a ReferenceRefused or a path, never an OSError/ValueError."""
    try:
        kind, where = resolve_reference(model, "a/" * 50_000 + "x.png")
    except ReferenceRefused as exc:
        assert str(model) in str(exc)
    else:
        assert kind == "file" and where.startswith(os.path.realpath(model.parent))


def test_resolve_data_uri_without_a_comma(model):
    _refused(model, "data:application/octet-stream;base64", r"data|','|comma")


@pytest.mark.parametrize("payload", ["%%%%not base64%%%%", "AAA", "QUJD*RA==", "QUJD RA==\u00e9", "QUJDRA==QUJD"])
def test_resolve_refuses_data_uri_that_is_not_base64(model, payload):
    """Characters outside the base64 alphabet (or bad padding) are refused, not silently dropped."""
    _refused(model, "data:application/octet-stream;base64," + payload, r"base64")


def test_resolve_refuses_data_uri_over_the_limit(model, monkeypatch):
    monkeypatch.setattr(_safety, "MAX_DATA_URI_BYTES", 1000)
    ok = "data:;base64," + base64.b64encode(b"x" * 600).decode()
    assert resolve_reference(model, ok)[0] == "data"
    _refused(model, "data:;base64," + base64.b64encode(b"x" * 5000).decode(), r"limit|characters")
    _refused(model, "data:text/plain," + "x" * 5000, r"limit|characters")  # a plain (percent) data: URI too


def test_resolve_reads_nothing(model, tmp_path):
    """Resolving (even an allowed reference) opens no file: the audit log of a child process."""
    code = textwrap.dedent(f"""
        import sys, json
        from scenegraph.loaders._safety import resolve_reference, ReferenceRefused
        opened = []
        sys.addaudithook(lambda event, args: opened.append(str(args[0])) if event == "open" else None)
        for uri in ["tex.png", "../secret.bin", "link_out.bin", "file:///etc/passwd", "../../etc/passwd"]:
            try:
                resolve_reference({str(model)!r}, uri)
            except ReferenceRefused:
                pass
        print(json.dumps(opened))
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []


# -- read_bytes -------------------------------------------------------------------------------------------------
def test_read_bytes_reads_a_file(model):
    assert read_bytes(model, model.parent / "tex.png") == hostile.tiny_png()
    assert read_bytes(model, model.parent / "tex.png", limit=len(hostile.tiny_png())) == hostile.tiny_png()


def test_read_bytes_refuses_a_file_over_the_limit(model):
    with pytest.raises(ReferenceRefused, match=r"limit") as info:
        read_bytes(model, model.parent / "tex.png", limit=10)
    assert str(model) in str(info.value) and "tex.png" in str(info.value)


def test_read_bytes_missing_and_folder(model):
    with pytest.raises(ReferenceRefused, match=r"no such file") as info:
        read_bytes(model, model.parent / "gone.bin")
    assert "gone.bin" in str(info.value) and str(model) in str(info.value)
    with pytest.raises(ReferenceRefused, match=r"cannot be read|director|folder"):
        read_bytes(model, model.parent / "sub")


def test_read_bytes_refuses_a_device_that_never_ends(model):
    """/dev/zero says 0 bytes and never ends: the limit still holds."""
    with pytest.raises(ReferenceRefused, match=r"limit|grew|not a (regular )?file") as info:
        read_bytes(model, "/dev/zero", limit=1000)
    assert str(model) in str(info.value)


def _child(code: str, timeout: float = 10.0, memory: int | None = None) -> subprocess.CompletedProcess:
    prefix = ""
    if memory is not None:
        prefix = f"import resource; resource.setrlimit(resource.RLIMIT_AS, ({memory}, {memory}))\n"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    return subprocess.run([sys.executable, "-c", prefix + textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout, env=env)


def test_read_bytes_does_not_hang_on_a_fifo(model):
    """A FIFO (named pipe) with no writer: opening it blocks forever; read_bytes must refuse it instead."""
    fifo = model.parent / "pipe.bin"
    os.mkfifo(fifo)
    code = f"""
        from scenegraph.loaders._safety import read_bytes, ReferenceRefused
        try:
            read_bytes({str(model)!r}, {str(fifo)!r})
        except ReferenceRefused as exc:
            print("refused:", exc)
    """
    try:
        out = _child(code, timeout=5)
    except subprocess.TimeoutExpired:
        pytest.fail("read_bytes blocked on a FIFO (no writer) for 5 s")
    assert "refused:" in out.stdout, out.stdout + out.stderr


def test_read_bytes_within_1_gib_of_address_space(model):
    """Reading a small file must not reserve MAX_FILE_BYTES (1 GiB) up front: under RLIMIT_AS = 1 GiB it works."""
    out = _child(f"""
        from scenegraph.loaders._safety import read_bytes
        print(len(read_bytes({str(model)!r}, {str(model.parent / 'tex.png')!r})))
    """, memory=1 << 30)
    assert out.returncode == 0 and out.stdout.strip() == str(len(hostile.tiny_png())), out.stderr[-2000:]


# -- open_image -------------------------------------------------------------------------------------------------
def test_open_image_decodes_small_images(model):
    image = open_image(model, hostile.tiny_png(), "tex.png")
    assert image.size == (2, 2) and image.mode == "RGB"
    rgba = open_image(model, hostile.png_bytes(3, 1, color_type=6), "rgba.png")
    assert rgba.mode == "RGBA"
    gray = open_image(model, hostile.png_bytes(4, 4, color_type=0), "gray.png")
    assert gray.mode in ("RGB", "RGBA") and gray.size == (4, 4)


@pytest.mark.parametrize("data, reason", [
    (b"", r"empty|0 bytes"),
    (hostile.truncated_png(), r"cannot be read"),
    (hostile.NOT_IMAGE, r"cannot be read"),
    (b"\xff\xd8\xff\xe0\x00\x10JFIF\x00", r"cannot be read"),
])
def test_open_image_refuses_broken_images(model, data, reason):
    with pytest.raises(ReferenceRefused, match=reason) as info:
        open_image(model, data, "bad.png")
    assert str(model) in str(info.value) and "bad.png" in str(info.value)


@pytest.mark.parametrize("side, color_type", [(100_000, 6), (20_000, 2), (65_535, 0)])
def test_open_image_refuses_a_decompression_bomb_from_its_header(model, side, color_type):
    """Pixels beyond MAX_IMAGE_PIXELS are refused from the header: fast, and nothing is allocated."""
    data = hostile.bomb_png(side, color_type)
    assert len(data) < 2000
    start = time.perf_counter()
    with pytest.raises(ReferenceRefused, match=rf"{side} x {side}|limit|bomb") as info:
        open_image(model, data, "bomb.png")
    assert time.perf_counter() - start < 1.0
    assert "bomb.png" in str(info.value) and str(model) in str(info.value)


def test_open_image_refuses_bombs_of_other_formats(model):
    import struct

    bmp = b"BM" + struct.pack("<IHHI", 54, 0, 0, 54) + struct.pack("<IiiHHIIiiII", 40, 100_000, 100_000, 1, 24, 0,
                                                                      0, 0, 0, 0, 0)
    gif = b"GIF89a" + struct.pack("<HH", 65_535, 65_535) + b"\x00\x00\x00" + b",\x00\x00\x00\x00" \
        + struct.pack("<HH", 65_535, 65_535) + b"\x00\x02\x02\x44\x01\x00;"
    for name, data in (("bomb.bmp", bmp), ("bomb.gif", gif)):
        with pytest.raises(ReferenceRefused) as info:
            open_image(model, data, name)
        assert name in str(info.value)


def test_open_image_bomb_at_the_pixel_limit_within_1_gib():
    """A 16384 x 16384 RGBA PNG (= MAX_IMAGE_PIXELS, 1 GiB decoded) of a few hundred bytes, under RLIMIT_AS 1 GiB:
    a ReferenceRefused (or a decoded image), never a MemoryError or a crash."""
    out = _child("""
        import sys
        sys.path.insert(0, %r)
        import hostile
        from scenegraph.loaders._safety import open_image, ReferenceRefused
        try:
            open_image("model.gltf", hostile.bomb_png(16_384), "limit.png")
            print("decoded")
        except ReferenceRefused as exc:
            print("refused:", exc)
    """ % str(Path(__file__).resolve().parent), timeout=30, memory=1 << 30)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "refused:" in out.stdout or "decoded" in out.stdout, out.stdout + out.stderr[-2000:]


def test_open_image_turns_decompression_bomb_warnings_into_refusals(model, monkeypatch):
    """PIL's DecompressionBombWarning (between its limit and twice it) is a refusal, not a warning that escapes."""
    from PIL import Image

    monkeypatch.setattr(Image, "MAX_IMAGE_PIXELS", 100)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ReferenceRefused, match="cannot be read|limit"):
            open_image(model, hostile.png_bytes(12, 12), "warned.png")


def test_warn_skipped_names_the_model_and_the_part(model):
    with pytest.warns(LoaderWarning, match=r"scene\.gltf: texture tex\.png skipped: too big"):
        _safety.warn_skipped(model, "texture tex.png", "too big")
