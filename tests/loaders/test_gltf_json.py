"""The glTF JSON parser (orjson) reads the same values as the standard library's json, and is strict."""

from __future__ import annotations

import json
import math
import random
import struct
from pathlib import Path

import pytest

from scenegraph.loaders._gltf_data import FILE_KEY, read_gltf
from scenegraph.loaders.base import ParsingErrorException

MODELS = Path(__file__).resolve().parents[1] / "data" / "models"


def same(a, b) -> bool:
    """Equal values of equal types, floats bit for bit (signed zeros included)."""
    if type(a) is not type(b):
        return False
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float):
        return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)
    return a == b


def json_text(path: Path) -> bytes:
    data = path.read_bytes()
    if data[:4] == b"glTF":
        (length,) = struct.unpack_from("<I", data, 12)
        return data[20:20 + length]
    return data[3:] if data[:3] == b"\xef\xbb\xbf" else data


GLTF_FILES = sorted(p for p in MODELS.rglob("*") if p.suffix in (".gltf", ".glb"))


def test_there_are_gltf_files_to_compare():
    assert len(GLTF_FILES) >= 10


@pytest.mark.parametrize("path", GLTF_FILES, ids=lambda p: p.name)
def test_every_model_json_reads_as_the_standard_library_reads_it(path):
    gltf, _ = read_gltf(path)
    expected = json.loads(json_text(path).decode("utf-8"))
    del gltf[FILE_KEY]  # the loader's own key: the file's path
    assert same(gltf, expected)


def test_random_doubles_read_alike(tmp_path):
    rng = random.Random(3)
    values = [rng.uniform(-1e6, 1e6) for _ in range(20_000)]
    values += [rng.random() * 10.0 ** rng.randint(-300, 300) for _ in range(20_000)]
    values += [0.0, -0.0, 5e-324, 1.7976931348623157e308]
    text = "[" + ",".join(f"{v:.17g}" for v in values) + "," + ",".join(f"{v:.9g}" for v in values) + "]"
    path = tmp_path / "numbers.gltf"
    path.write_text('{"asset": {"version": "2.0"}, "extras": ' + text + "}")
    gltf, _ = read_gltf(path)
    assert same(gltf["extras"], json.loads(text))


@pytest.mark.parametrize("literal, reason", [
    ("NaN", "cannot be parsed"), ("Infinity", "cannot be parsed"), ("-Infinity", "cannot be parsed"),
    ("1e400", "infinity"), ("[" * 2000 + "]" * 2000, "depth"),
])
def test_non_json_numbers_and_deep_nesting_are_refused_naming_the_file(tmp_path, literal, reason):
    path = tmp_path / "strict.gltf"
    path.write_text('{"asset": {"version": "2.0"}, "extras": ' + literal + "}")
    with pytest.raises(ParsingErrorException, match=reason) as info:
        read_gltf(path)
    assert str(path) in str(info.value)
