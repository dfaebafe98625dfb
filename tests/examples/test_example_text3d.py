"""examples/text3d.py (Java3D's Text3DLoad): the extruded string lands where its glyph metrics put it, lit as
the Java3D lighting equation says, on the Background colour.

Expected values are computed here: the glyph metrics are read straight from the bundled font file with
fontTools (advances from ``hmtx``, outline boxes from ``glyf``; Java3D's Font3D uses fractional metrics,
so an advance is ``advanceWidth * size / unitsPerEm``, and Text3D places each glyph at the previous one
plus its advance, no kerning); the placement and scale are the program's (a 2-point font, the string at
(-sl/2, -1, -1), extruded 0.2 towards +z, scaled 1.2/sl); the projection is the nominal view's (eye at
z = 1 / tan(22.5 deg), 45 degree field of view over 256 px)."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from fontTools.ttLib import TTFont

from scenegraph import Background, BranchGroup, Font3D, Shape3D, Text3D
from scenegraph.utils.geometry.font import FONT_DIR

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "text3d.py"
EYE = 1.0 / math.tan(math.pi / 8)
SIZE, DEPTH = 2.0, 0.2  # Font(fontName, Font.PLAIN, 2); the default FontExtrusion is 0.2 long
BACKGROUND = np.array([0.05, 0.05, 0.5]) * 255


def load_example(name: str):
    module_name = f"example_{name}"
    if module_name not in sys.modules:
        spec = importlib.util.spec_from_file_location(module_name, EXAMPLE)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        spec.loader.exec_module(module)
    return sys.modules[module_name]


def walk(node):
    yield node
    for child in getattr(node, "getAllChildren", lambda: [])():
        yield from walk(child)


def front_face_box(text):
    """The world box (x0, x1, y0, y1, z) of the string's front face (the extruded face at z = depth)."""
    font = TTFont(FONT_DIR / "DejaVuSans.ttf")
    cmap, hmtx, glyf = font.getBestCmap(), font["hmtx"], font["glyf"]
    per_unit = SIZE / font["head"].unitsPerEm
    sl = len(text)
    x, xs, ys = -sl / 2.0, [], []
    for ch in text:
        name = cmap[ord(ch)]
        glyph = glyf[name]
        glyph.recalcBounds(glyf)
        xs += [x + glyph.xMin * per_unit, x + glyph.xMax * per_unit]
        ys += [-1.0 + glyph.yMin * per_unit, -1.0 + glyph.yMax * per_unit]
        x += hmtx[name][0] * per_unit
    scale = 1.2 / sl
    return min(xs) * scale, max(xs) * scale, min(ys) * scale, max(ys) * scale, (-1.0 + DEPTH) * scale


def pixel(coordinate, z):
    """The fractional pixel offset (from the image centre) of a world coordinate at depth z."""
    return 128 * coordinate / ((EYE - z) * math.tan(math.pi / 8))


def drawn_box(frame):
    text = np.abs(frame - BACKGROUND.round()).max(axis=2) > 0
    rows, cols = np.nonzero(text)
    return text, cols.min(), cols.max(), rows.min(), rows.max()


def test_scene_is_the_java_graph():
    scene = load_example("text3d").build_scene()
    assert isinstance(scene, BranchGroup) and scene.isCompiled() and not scene.isLive()
    nodes = list(walk(scene))
    (shape,) = [n for n in nodes if isinstance(n, Shape3D)]
    text = shape.getGeometry()
    assert isinstance(text, Text3D) and text.getString() == "Java3D"
    assert isinstance(text.getFont3D(), Font3D)
    assert sum(isinstance(n, Background) for n in nodes) == 1


def test_the_command_line_is_java_s():
    example = load_example("text3d")
    assert example.parse_args([]) == {"textString": "Java3D", "fontName": "TestFont", "tessellation": 0.0}
    assert example.parse_args(["-f", "Serif", "-t", "0.05", "Hi"]) == {
        "textString": "Hi", "fontName": "Serif", "tessellation": 0.05}
    with pytest.raises(SystemExit):
        example.parse_args(["-f"])  # a missing value: usage
    with pytest.raises(SystemExit, match="-t takes a number"):
        example.parse_args(["-t", "fine"])


@pytest.mark.gl
@pytest.mark.parametrize("args", [[], ["-f", "Serif", "-t", "0.05", "Hi"]], ids=["Java3D", "Hi"])
def test_the_string_lands_where_its_metrics_put_it(args):
    example = load_example("text3d")
    options = example.parse_args(args)
    frame = np.asarray(example.render(**options)).astype(int)
    # the background: Background(0.05, 0.05, 0.5) in the corners
    np.testing.assert_array_equal(frame[0, 0], BACKGROUND.round())
    # the front face, nearer than the back face, gives the outline on every side
    x0, x1, y0, y1, z = front_face_box(options["textString"])
    _, c0, c1, r0, r1 = drawn_box(frame)
    # the outermost pixel centres inside an edge lie within a pixel of it (+ 0.25 px for the flattened curves)
    assert abs(c0 + 0.5 - (128 + pixel(x0, z))) <= 1.25
    assert abs(c1 + 0.5 - (128 + pixel(x1, z))) <= 1.25
    assert abs(r0 + 0.5 - (128 - pixel(y1, z))) <= 1.25
    assert abs(r1 + 0.5 - (128 - pixel(y0, z))) <= 1.25


@pytest.mark.gl
def test_the_front_face_is_lit_by_light2_and_the_ambient_light():
    frame = np.asarray(load_example("text3d").render()).astype(int)
    # front face normal (0, 0, 1); light1 goes (1, 1, 1), away from it (N.L < 0); light2 goes (-1, -1, -1):
    # N.L = 1/sqrt(3); the ambient light 0.3 times the Material's ambient 0.2; specular (N.H)^64 with
    # H = normalize(L + (0, 0, 1))
    n = np.array([0.0, 0.0, 1.0])
    to_light = np.ones(3) / math.sqrt(3)
    half = (to_light + n) / np.linalg.norm(to_light + n)
    colour = 0.3 * 0.2 + np.array([1.0, 1.0, 0.9]) * (n @ to_light + (n @ half) ** 64)
    expected = np.round(np.clip(colour, 0, 1) * 255)
    text, *_ = drawn_box(frame)
    front = (np.abs(frame - expected).max(axis=2) <= 1) & text
    assert front.sum() > 0.6 * text.sum()  # most of what is drawn is the front face


@pytest.mark.gl
def test_main_writes_the_png(tmp_path, capsys):
    path = load_example("text3d").main(out_dir=tmp_path)
    assert path == tmp_path / "text3d.png" and path.exists()
    assert capsys.readouterr().out.strip() == str(path)
