"""SimpleUniverse's other Java3D constructors, PlatformGeometry, ViewerAvatar and createAudioDevice."""

import pytest

import scenegraph.nodes.sound as sound_module
from scenegraph.math import HiResCoord
from scenegraph.nodes import BranchGroup
from scenegraph.nodes.universe import Locale
from scenegraph.utils.audio import AudioDevice, SilentAudioDevice
from scenegraph.utils.universe import PlatformGeometry, SimpleUniverse, Viewer, ViewerAvatar, ViewingPlatform
from scenegraph.view.canvas import Canvas3D


def _canvas():
    return Canvas3D(SimpleUniverse.get_preferred_configuration(), True)


def test_origin_num_transforms_canvas_config_overload():
    canvas = _canvas()
    origin = HiResCoord([0] * 7 + [1], [0] * 8, [0] * 8)
    u = SimpleUniverse(origin, 3, canvas, None)
    got = HiResCoord()
    u.getLocale().getHiRes(got)
    assert got.equals(origin) and u.getCanvas() is canvas
    assert SimpleUniverse(([0] * 7 + [1], [0] * 8, [0] * 8), 1, _canvas(), None).getLocale().getHiRes().equals(origin)
    assert u.getViewingPlatform().getMultiTransformGroup().getNumTransforms() == 3
    assert SimpleUniverse(None, 1, _canvas(), "file:///nowhere.cfg").getLocale().getHiRes().equals(HiResCoord())
    with pytest.raises(TypeError, match="userConfig"):
        SimpleUniverse(None, 1, _canvas(), 42)
    with pytest.raises(TypeError, match="numTransforms"):
        SimpleUniverse(None, "two", _canvas(), None)


def test_locale_factory_overloads():
    made = []

    class Factory:
        def createLocale(self, universe, origin=None):
            made.append(origin)
            return Locale(universe)

    u = SimpleUniverse(_canvas(), 2, Factory())
    assert made == [None] and u.getViewingPlatform().getLocale() is u.getLocale()
    u2 = SimpleUniverse(ViewingPlatform(), Viewer(_canvas()), Factory())
    assert len(made) == 2 and u2.getViewingPlatform().isLive()
    with pytest.raises(TypeError, match="createLocale"):
        SimpleUniverse(_canvas(), 1, object())


def test_platform_geometry_sits_under_the_view_platform_transform():
    u = SimpleUniverse(_canvas())
    platform = u.getViewingPlatform()
    pg = PlatformGeometry()
    assert pg.getCapability(BranchGroup.ALLOW_DETACH)
    platform.setPlatformGeometry(pg)
    assert platform.getPlatformGeometry() is pg and pg.isLive()
    assert pg.getParent().getParent() is platform.getViewPlatformTransform()
    platform.setPlatformGeometry(None)
    assert pg.getParent() is None and not pg.isLive()
    with pytest.raises(TypeError, match="PlatformGeometry"):
        platform.setPlatformGeometry("dashboard")


def test_viewer_avatar_follows_the_viewer_between_platforms():
    u = SimpleUniverse(_canvas())
    viewer, platform = u.getViewer(), u.getViewingPlatform()
    avatar = ViewerAvatar()
    viewer.setAvatar(avatar)
    assert viewer.getAvatar() is avatar and avatar.isLive()
    assert avatar.getParent().getParent() is platform.getViewPlatformTransform()
    other = ViewerAvatar()
    viewer.setAvatar(other)
    assert avatar.getParent() is None and other.getParent().getParent() is platform.getViewPlatformTransform()
    second = ViewingPlatform()
    viewer.setViewingPlatform(second)
    assert other.getParent().getParent() is second.getViewPlatformTransform()
    viewer.setAvatar(None)
    assert other.getParent() is None
    with pytest.raises(TypeError, match="ViewerAvatar"):
        viewer.setAvatar(BranchGroup())


def test_create_audio_device_plays_nothing_and_warns_once(monkeypatch):
    monkeypatch.setattr(sound_module, "_warned", False)
    viewer = SimpleUniverse(_canvas()).getViewer()
    with pytest.warns(RuntimeWarning, match="plays no sound"):
        device = viewer.createAudioDevice()
    assert isinstance(device, SilentAudioDevice) and viewer.getPhysicalEnvironment().getAudioDevice() is device
    assert device.getTotalChannels() == 0 and device.getAudioPlaybackType() == AudioDevice.HEADPHONES
    device.setAudioPlaybackType(AudioDevice.STEREO_SPEAKERS)
    assert device.getAudioPlaybackType() == 2
    with pytest.raises(ValueError, match="setAudioPlaybackType"):
        device.setAudioPlaybackType(7)
    with pytest.raises(TypeError, match="abstract"):
        AudioDevice()
