"""Sound nodes and MediaContainer: Java3D's API, defaults, capabilities and exceptions; they play nothing."""

import warnings

import pytest

import scenegraph.nodes.sound as sound_module
from scenegraph.bounds.sphere import BoundingSphere
from scenegraph.exceptions import CapabilityNotSetException, IllegalArgumentException, SoundException
from scenegraph.math.vecmath import Point2f, Point3f, Vector3f
from scenegraph.nodes import (BackgroundSound, BoundingLeaf, BranchGroup, ConeSound, MediaContainer,
                              PointSound, Sound)
from scenegraph.nodes.universe import Locale, VirtualUniverse


@pytest.fixture
def fresh_warning(monkeypatch):
    monkeypatch.setattr(sound_module, "_warned", False)


def _live(node):
    bg = BranchGroup()
    bg.add_child(node)
    Locale(VirtualUniverse()).add_branch_graph(bg)
    return bg


def test_constants_and_capability_bits_are_java3ds():
    assert (Sound.INFINITE_LOOPS, Sound.DURATION_UNKNOWN, Sound.NO_FILTER) == (-1, -1, -1.0)
    assert (Sound.ALLOW_SOUND_DATA_READ, Sound.ALLOW_CHANNELS_USED_READ, Sound.ALLOW_RATE_SCALE_FACTOR_WRITE) == (12, 31, 45)
    assert (PointSound.ALLOW_POSITION_READ, PointSound.ALLOW_DISTANCE_GAIN_WRITE) == (32, 35)
    assert (ConeSound.ALLOW_DIRECTION_READ, ConeSound.ALLOW_ANGULAR_ATTENUATION_WRITE) == (36, 39)
    assert (MediaContainer.ALLOW_CACHE_READ, MediaContainer.ALLOW_URL_WRITE) == (0, 3)


def test_defaults():
    s = ConeSound()
    assert s.getSoundData() is None and s.getInitialGain() == 1.0 and s.getLoop() == 0
    assert not (s.getReleaseEnable() or s.getContinuousEnable() or s.getEnable() or s.getMute() or s.getPause())
    assert s.getPriority() == 1.0 and s.getRateScaleFactor() == 1.0 and s.getSchedulingBounds() is None
    assert s.getDuration() == Sound.DURATION_UNKNOWN and not s.isReady() and not s.isPlaying()
    assert s.getNumberOfChannelsUsed() == 0 and s.getDistanceGainLength() == 0
    assert tuple(s.getPosition()) == (0.0, 0.0, 0.0) and tuple(s.getDirection()) == (0.0, 0.0, 1.0)
    assert s.getAngularAttenuationLength() == 2 and s.getAngularAttenuation()[1].z == -1.0
    assert all(s.getCapability(b) for b in (12, 14, 16, 18, 20, 22, 24, 26, 28, 29, 30, 31, 40, 42, 44, 32, 34, 36, 38))
    assert not s.getCapability(Sound.ALLOW_ENABLE_WRITE)


def test_sound_is_abstract_and_constructors_check_arguments():
    with pytest.raises(TypeError, match="abstract"):
        Sound()
    with pytest.raises(TypeError, match="MediaContainer"):
        BackgroundSound("not a container", 1.0)
    with pytest.raises(TypeError, match="BackgroundSound"):
        BackgroundSound(None, 1.0, 0)


def test_long_constructors_and_java_clamping():
    region = BoundingSphere()
    s = PointSound(None, -2.0, -7, True, True, False, region, 3.0, 1.0, 2.0, 3.0, [1.0, 2.0, 4.0], [1.0, 0.5])
    assert s.getInitialGain() == 0.0 and s.getLoop() == Sound.INFINITE_LOOPS
    assert s.getReleaseEnable() and s.getContinuousEnable() and s.getPriority() == 3.0
    assert s.getSchedulingBounds() is not region and tuple(s.getPosition()) == (1.0, 2.0, 3.0)
    assert [tuple(p) for p in s.getDistanceGain()] == [(1.0, 1.0), (2.0, 0.5), (4.0, 0.5)]
    d, g = [0.0] * 3, [0.0] * 3
    s.getDistanceGain(d, g)
    assert d == [1.0, 2.0, 4.0] and g == [1.0, 0.5, 0.5]
    c = ConeSound(None, 1.0, 0, False, False, False, None, 1.0, Point3f(0, 0, 0), [Point2f(1, 1)],
                  [Point2f(2, 0.5)], Vector3f(1, 0, 0), [Point3f(0.0, 1.0, 2000.0)])
    assert tuple(c.getBackDistanceGain()[0]) == (2.0, 0.5) and tuple(c.getDirection()) == (1.0, 0.0, 0.0)
    assert [tuple(p) for p in c.getAngularAttenuation()] == [(0.0, 1.0, 2000.0)]
    short = ConeSound(None, 0.5, 1, 2, 3, 0, 1, 0)
    assert tuple(short.getPosition()) == (1.0, 2.0, 3.0) and tuple(short.getDirection()) == (0.0, 1.0, 0.0)


def test_capabilities_enforced_when_live(fresh_warning):
    s = PointSound()
    with pytest.warns(RuntimeWarning):
        _live(s)
    assert s.getInitialGain() == 1.0  # read bits are set by default
    with pytest.raises(CapabilityNotSetException, match="ALLOW_INITIAL_GAIN_WRITE"):
        s.setInitialGain(0.5)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_POSITION_WRITE"):
        s.setPosition(1, 2, 3)


def test_one_warning_per_process(fresh_warning):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        _live(BackgroundSound(MediaContainer(), 0.5))
        _live(ConeSound())
        PointSound().setEnable(True)
    messages = [str(w.message) for w in caught if issubclass(w.category, RuntimeWarning)]
    assert len(messages) == 1 and "plays no sound" in messages[0] and "BackgroundSound" in messages[0]


def test_enable_warns_when_not_live(fresh_warning):
    with pytest.warns(RuntimeWarning, match="enabled"):
        BackgroundSound().setEnable(True)


def test_media_container_goes_live_with_its_sound_and_clones(fresh_warning):
    data = MediaContainer()
    s = BackgroundSound(data, 0.25)
    leaf = BoundingLeaf(BoundingSphere())
    s.setSchedulingBoundingLeaf(leaf)
    root = BranchGroup()
    root.add_child(s)
    root.add_child(leaf)
    copy = root.cloneTree()
    c = copy.getChild(0)
    assert type(c) is BackgroundSound and c.getSoundData() is data and c.getInitialGain() == 0.25
    assert c.getSchedulingBoundingLeaf() is copy.getChild(1)
    with pytest.warns(RuntimeWarning):
        _live(root)
    assert data.isLive()


def test_media_container_api(tmp_path):
    m = MediaContainer()
    assert m.getCacheEnable() and m.getURLString() is None and m.getInputStream() is None
    wav = tmp_path / "a.wav"
    wav.write_bytes(b"RIFF")
    m.setURLString(wav.as_uri())
    assert m.getURL() == wav.as_uri()
    with pytest.raises(IllegalArgumentException, match="only one type"):
        m.setURLObject(wav)
    with pytest.raises(SoundException, match="bad URL"):
        MediaContainer(str(tmp_path / "missing.wav"))
    with open(wav, "rb") as stream:
        assert MediaContainer(stream).getInputStream() is stream
    assert MediaContainer("http://example.invalid/a.wav").getURLString().startswith("http:")
    bg = BranchGroup()
    s = BackgroundSound(m, 1.0)
    bg.add_child(s)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        Locale(VirtualUniverse()).add_branch_graph(bg)
    with pytest.raises(CapabilityNotSetException, match="ALLOW_CACHE_WRITE"):
        m.setCacheEnable(False)
