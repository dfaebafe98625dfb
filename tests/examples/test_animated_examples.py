"""The animated examples: their frames move with the clock, repeat at the same time, and match goldens.

``hello_universe`` (its RotationInterpolator), ``sphere_motion`` (Java3D's
SphereMotion: a light on a RotationInterpolator, the view on a
PositionInterpolator) and ``solar_system_animated`` (the ``make demo``
animation) each draw through their own ``render(time_ms)``: a fresh
SimpleUniverse whose ManualClock is set to ``time_ms`` before the frame.  So
two times give two pictures, and one time gives the same picture every time.

The goldens (``tests/data/golden/<example>_<time>ms.png``) were rendered by
this project on Mesa llvmpipe, a regression check; rewrite them with
``pytest --update-goldens`` after an intended change, and look at them first.
"""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageSequence

from scenegraph import BranchGroup, PositionInterpolator, RotationInterpolator, TransformGroup
from scenegraph.testing.assertions import load_image

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
ANIMATED = {"hello_universe": 1000, "sphere_motion": 1000, "solar_system_animated": 1500}  # golden times (ms)
OTHER_TIME = {"hello_universe": 500, "sphere_motion": 2500, "solar_system_animated": 3000}

RED, YELLOW, GREEN, BLACK = (255, 0, 0), (255, 255, 0), (0, 255, 0), (0, 0, 0)


def load_example(name: str):
    """Import ``examples/<name>.py`` as a module (the folder is not a package), once."""
    module_name = f"example_{name}"
    if module_name in sys.modules:
        return sys.modules[module_name]
    spec = importlib.util.spec_from_file_location(module_name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    spec.loader.exec_module(module)
    return module


def frame(name, time_ms, **kwargs):
    return np.asarray(load_example(name).render(time_ms, **kwargs))


def colours(image):
    """{colour: pixel count} of an (H, W, 3) frame."""
    values, counts = np.unique(image.reshape(-1, 3), axis=0, return_counts=True)
    return {tuple(int(c) for c in v): int(n) for v, n in zip(values, counts)}


def interpolators(node, kind):
    """Every ``kind`` behavior below ``node``, depth first."""
    found = [node] if isinstance(node, kind) else []
    for child in getattr(node, "getAllChildren", lambda: [])():
        found.extend(interpolators(child, kind))
    return found


@pytest.mark.parametrize("name", sorted(ANIMATED))
def test_build_scene_is_a_compiled_branch_with_rotation_interpolators(name):
    scene = load_example(name).build_scene()
    assert isinstance(scene, BranchGroup)
    assert scene.isCompiled() and not scene.isLive()
    rotators = interpolators(scene, RotationInterpolator)
    assert rotators, f"{name}: no RotationInterpolator in the scene"
    for rotator in rotators:
        assert rotator.getSchedulingBounds() is not None, f"{name}: {rotator} has no scheduling bounds"


def test_solar_system_gives_every_orbit_and_spin_its_own_period():
    rotators = interpolators(load_example("solar_system_animated").build_scene(), RotationInterpolator)
    # the sun's spin, 4 planets x (orbit + spin), 3 moons x (orbit + spin)
    assert len(rotators) == 1 + 4 * 2 + 3 * 2
    periods = [r.getAlpha().getIncreasingAlphaDuration() for r in rotators]
    assert len(set(periods)) >= 8, periods
    assert len({id(r.getTarget()) for r in rotators}) == len(rotators)


@pytest.mark.gl
@pytest.mark.parametrize("name", sorted(ANIMATED))
def test_frames_at_two_times_differ(name):
    first, second = frame(name, ANIMATED[name]), frame(name, OTHER_TIME[name])
    changed = np.count_nonzero((first != second).any(axis=2))
    assert changed > 100, f"{name}: only {changed} pixels differ between {ANIMATED[name]} and {OTHER_TIME[name]} ms"


@pytest.mark.gl
@pytest.mark.parametrize("name", sorted(ANIMATED))
def test_the_same_time_twice_gives_the_same_frame(name):
    np.testing.assert_array_equal(frame(name, OTHER_TIME[name]), frame(name, OTHER_TIME[name]))


@pytest.mark.gl(renderer="llvmpipe")  # goldens rendered on llvmpipe, small tolerance: its edge rules
@pytest.mark.parametrize("name", sorted(ANIMATED))
def test_frame_matches_its_golden(name, assert_snapshot):
    assert_snapshot(frame(name, ANIMATED[name]), f"{name}_{ANIMATED[name]}ms")


@pytest.mark.gl
def test_hello_universe_turns_a_quarter_every_second():
    """Alpha(-1, 4000) -> 0..2π about Y: the left (yellow) face in front at 1 s, the back (green) at 2 s."""
    at_0, at_500, at_1000, at_2000 = (colours(frame("hello_universe", t)) for t in (0, 500, 1000, 2000))
    assert set(at_0) == {BLACK, RED}
    assert set(at_500) == {BLACK, RED, YELLOW}
    assert abs(at_500[RED] - at_500[YELLOW]) <= 2 * 128  # 45°: two faces, equal halves, give or take an edge
    assert set(at_1000) == {BLACK, YELLOW} and set(at_2000) == {BLACK, GREEN}
    assert at_1000[YELLOW] == at_2000[GREEN] == at_0[RED]  # a face square to the view: the same square


@pytest.mark.gl
def test_sphere_motion_red_light_circles_and_view_moves_back():
    """The red ball is right of the sphere at 1 s and left at 3 s; at 5 s (the view at 3.5) the sphere is smaller."""
    def red_ball_columns(image):
        red = (image[:, :, 0] == 255) & (image[:, :, 1] == 0) & (image[:, :, 2] == 0)  # the unlit ColoringAttributes
        return np.nonzero(red)[1]

    def sphere_width(image):
        background = (image == image[0, 0]).all(axis=2)
        return int((~background)[128].sum())

    right, left = red_ball_columns(frame("sphere_motion", 1000)), red_ball_columns(frame("sphere_motion", 3000))
    assert right.size and right.min() > 200, "at 1000 ms the red light should be right of the sphere"
    assert left.size and left.max() < 60, "at 3000 ms the red light should be left of the sphere"
    near, far = frame("sphere_motion", 0), frame("sphere_motion", 5000)
    assert tuple(far[0, 0]) == (13, 13, 51)  # Background(0.05, 0.05, 0.2)
    assert sphere_width(far) < 0.75 * sphere_width(near)


@pytest.mark.gl
@pytest.mark.parametrize("light_type", [0, 2])
def test_sphere_motion_directional_and_spot_lights_draw(light_type):
    module = load_example("sphere_motion")
    image = frame("sphere_motion", 1000, light_type=light_type)
    assert not np.array_equal(image, frame("sphere_motion", 1000, light_type=module.POINT_LIGHT))
    assert len(colours(image)) > 50


def test_sphere_motion_refuses_an_unknown_light_type():
    with pytest.raises(ValueError, match="light_type must be DIRECTIONAL_LIGHT"):
        load_example("sphere_motion").build_scene(light_type=7)


def test_sphere_motion_moves_the_view_only_when_given_it():
    module = load_example("sphere_motion")
    assert not interpolators(module.build_scene(), PositionInterpolator)
    vp_trans = TransformGroup()
    vp_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    (translator,) = interpolators(module.build_scene(vp_trans), PositionInterpolator)
    assert translator.getTarget() is vp_trans
    assert (translator.getStartPosition(), translator.getEndPosition()) == (2.0, 3.5)


@pytest.mark.gl
def test_solar_system_sun_glows_and_planets_are_textured():
    image = frame("solar_system_animated", 1500)
    centre = image[118:138, 118:138].reshape(-1, 3).astype(int)
    assert (centre[:, 0] > 200).all() and (centre[:, 2] < 120).all(), "the sun (emissive, orange) is not at the centre"
    assert len(colours(image)) > 1000, "few colours: the textures or the lighting are missing"


def test_solar_system_textures_are_made_in_code():
    module = load_example("solar_system_animated")
    for image in (module.sun_image(), module.earth_image(), module.banded_image(1, module.JUPITER_BANDS)):
        assert image.shape == (*module.TEXTURE_SIZE, 3) and image.dtype == np.uint8
        assert image.std() > 5
    np.testing.assert_array_equal(module.earth_image(), module.earth_image())  # seeded: the same every run


@pytest.mark.gl
def test_solar_system_main_writes_the_png_and_the_gif(tmp_path, capsys):
    module = load_example("solar_system_animated")
    path = module.main(out_dir=tmp_path)
    gif = tmp_path / "solar_system_animated.gif"
    out = capsys.readouterr().out
    assert str(path.resolve()) in out and str(gif.resolve()) in out
    np.testing.assert_array_equal(load_image(path), frame("solar_system_animated", module.FRAME_TIME_MS))
    with Image.open(gif) as animation:
        frames = [f.convert("RGB") for f in ImageSequence.Iterator(animation)]
        assert animation.size == module.GIF_SIZE
    assert len(frames) == round(module.GIF_SECONDS * module.GIF_FPS)
    assert not np.array_equal(np.asarray(frames[0]), np.asarray(frames[-1]))


@pytest.mark.gl
def test_sphere_motion_main_writes_its_png(tmp_path, capsys):
    path = load_example("sphere_motion").main(out_dir=tmp_path)
    assert capsys.readouterr().out.strip() == str(path) and path == tmp_path / "sphere_motion.png"
    np.testing.assert_array_equal(load_image(path), frame("sphere_motion", 1000))
