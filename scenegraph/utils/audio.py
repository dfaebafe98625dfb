"""A silent Java3D ``AudioDevice``: what ``Viewer.createAudioDevice`` returns here (sound is out of scope)."""

from __future__ import annotations

from .._naming import JavaNames
from ..exceptions import IllegalArgumentException
from ..nodes.sound import warn_no_sound

__all__ = ["AudioDevice", "SilentAudioDevice"]


class AudioDevice(JavaNames):
    """Java3D ``AudioDevice`` (an interface there): the playback type constants and the methods.

    This base is abstract; :class:`SilentAudioDevice` is the one implementation (it plays nothing).
    """

    HEADPHONES = 0
    MONO_SPEAKER = 1
    STEREO_SPEAKERS = 2

    def __init__(self) -> None:
        if type(self) is AudioDevice:
            raise TypeError("AudioDevice is abstract (an interface in Java3D): use SilentAudioDevice")


class SilentAudioDevice(AudioDevice):
    """An AudioDevice that plays nothing; constructing it with a PhysicalEnvironment installs it there.

    ``SilentAudioDevice(physical_environment=None)``: like Java3D's ``AudioEngine(PhysicalEnvironment)``,
    it calls ``physicalEnvironment.setAudioDevice(self)``.  It has no channels (``getTotalChannels`` is 0);
    the playback type (HEADPHONES by default), the ear-to-speaker distance and the speaker angle offset
    (0 and 0, Java3D's ``AudioEngine`` defaults) are kept and returned.  Creating one warns once per
    process that sound plays nothing.
    """

    def __init__(self, physical_environment=None) -> None:
        super().__init__()
        warn_no_sound("an AudioDevice was created")
        self._playback_type = AudioDevice.HEADPHONES
        self._center_ear_to_speaker = 0.0
        self._angle_offset_to_speaker = 0.0
        self._initialized = False
        self._physical_environment = physical_environment
        if physical_environment is not None:
            physical_environment.set_audio_device(self)

    def initialize(self) -> bool:
        """Java3D ``initialize``: nothing to open; True."""
        self._initialized = True
        return True

    def close(self) -> bool:
        """Java3D ``close``: True."""
        self._initialized = False
        return True

    def set_audio_playback_type(self, type_: int) -> None:
        """Java3D ``setAudioPlaybackType``: HEADPHONES, MONO_SPEAKER or STEREO_SPEAKERS."""
        if type_ not in (AudioDevice.HEADPHONES, AudioDevice.MONO_SPEAKER, AudioDevice.STEREO_SPEAKERS):
            raise IllegalArgumentException(
                f"SilentAudioDevice.setAudioPlaybackType({type_!r}): must be HEADPHONES (0), MONO_SPEAKER (1) "
                "or STEREO_SPEAKERS (2)"
            )
        self._playback_type = int(type_)

    def get_audio_playback_type(self) -> int:
        return self._playback_type

    def set_center_ear_to_speaker(self, distance: float) -> None:
        self._center_ear_to_speaker = float(distance)

    def get_center_ear_to_speaker(self) -> float:
        return self._center_ear_to_speaker

    def set_angle_offset_to_speaker(self, angle: float) -> None:
        self._angle_offset_to_speaker = float(angle)

    def get_angle_offset_to_speaker(self) -> float:
        return self._angle_offset_to_speaker

    def get_total_channels(self) -> int:
        """Java3D ``getTotalChannels``: 0 (this device plays nothing)."""
        return 0

    def get_channels_available(self) -> int:
        return 0

    def get_channels_used_for_sound(self, node) -> int:
        return 0
