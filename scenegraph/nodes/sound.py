"""Sound nodes: Java3D ``Sound`` (abstract) and ``BackgroundSound``; they hold their state and play nothing.

Sound is out of scope for this project.  The nodes exist so that a ported Java3D program that builds a
sound into its scene graph loads and runs unchanged: every constructor, accessor, constant and capability
bit of Java3D is here, with its defaults and its capability checks, but no audio is ever produced.  The
first time in a process that a sound node goes live or is enabled (or ``Viewer.createAudioDevice`` is
called), one RuntimeWarning says so (:func:`warn_no_sound`); later ones are silent.

The renderer ignores sound nodes (``scenegraph.render.extract`` draws shapes and reads environment
leaves only).  :mod:`scenegraph.nodes.point_sound` has ``PointSound`` and ``ConeSound``.
"""

from __future__ import annotations

import numbers
import warnings

import numpy as np

from .._naming import python_only
from ..components.media_container import MediaContainer
from ..core._accessors import accessors, boolean, jfloat
from ..core.clone import get_node_component
from ..core.scene_graph_object import describe
from .bounding_leaf import _copy_bounds, region_accessors
from .node import Leaf

__all__ = ["Sound", "BackgroundSound", "warn_no_sound"]

_warned = False

#: The message of the one warning.
NO_SOUND_MESSAGE = (
    "scenegraph plays no sound: {what}; sound nodes, MediaContainers and audio devices keep their state "
    "(Java3D's API) but produce no audio (warned once per process)"
)


def warn_no_sound(what: str) -> bool:
    """Warn once per process (RuntimeWarning) that sound plays nothing here; True if this call warned.

    ``what`` says what asked for sound (a sound node going live ...).
    """
    global _warned
    if _warned:
        return False
    _warned = True
    warnings.warn(NO_SOUND_MESSAGE.format(what=what), RuntimeWarning, stacklevel=3)
    return True


def _gain(obj, what, value) -> float:
    """Java3D ``SoundRetained.setInitialGain``: a float; a negative gain is stored as 0."""
    value = jfloat(obj, what, value)
    return 0.0 if value < 0.0 else value


def _loop(obj, what, value) -> int:
    """Java3D ``SoundRetained.setLoop``: an int; below -1 (INFINITE_LOOPS) is stored as -1."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{describe(obj)}: {what} expects an int loop count, got {type(value).__name__}")
    return max(int(value), -1)


_gain.kind, _loop.kind = "float", "int"
_gain.doc, _loop.doc = "negative values are stored as 0", "below -1 (INFINITE_LOOPS) is stored as -1"


class Sound(Leaf):
    """Java3D ``Sound`` (abstract): sound data, gain, loop count, flags, scheduling region and priority.

    Constructors (of the subclasses): ``()``, ``(soundData, initialGain)`` and ``(soundData, initialGain,
    loopCount, release, continuous, enable, region, priority[, rateFactor])``.  Defaults (Java3D's
    ``SoundRetained``): no sound data, gain 1, loop 0, release / continuous / enable / mute / pause
    false, priority 1, rate scale factor 1, no scheduling bounds or bounding leaf, duration
    ``DURATION_UNKNOWN``.  All the read capabilities are set by default, as in Java3D.

    The node plays nothing: ``isReady``, ``isPlaying`` and ``isPlayingSilently`` are always False,
    ``getNumberOfChannelsUsed`` is 0 and ``getDuration`` is ``DURATION_UNKNOWN``.  Going live or being
    enabled warns once per process (:func:`warn_no_sound`).

    Differences from Java3D
    -----------------------
    * No audio at all (see above).
    * A NaN or infinite gain, priority or rate raises IllegalArgumentException (Java3D stores it).
    * A sound under a Background's geometry branch is not refused (Java3D: IllegalSceneGraphException).
    """

    ALLOW_SOUND_DATA_READ = 12
    ALLOW_SOUND_DATA_WRITE = 13
    ALLOW_INITIAL_GAIN_READ = 14
    ALLOW_INITIAL_GAIN_WRITE = 15
    ALLOW_LOOP_READ = 16
    ALLOW_LOOP_WRITE = 17
    ALLOW_RELEASE_READ = 18
    ALLOW_RELEASE_WRITE = 19
    ALLOW_CONT_PLAY_READ = 20
    ALLOW_CONT_PLAY_WRITE = 21
    ALLOW_ENABLE_READ = 22
    ALLOW_ENABLE_WRITE = 23
    ALLOW_SCHEDULING_BOUNDS_READ = 24
    ALLOW_SCHEDULING_BOUNDS_WRITE = 25
    ALLOW_PRIORITY_READ = 26
    ALLOW_PRIORITY_WRITE = 27
    ALLOW_DURATION_READ = 28
    ALLOW_IS_READY_READ = 29
    ALLOW_IS_PLAYING_READ = 30
    ALLOW_CHANNELS_USED_READ = 31
    ALLOW_MUTE_READ = 40
    ALLOW_MUTE_WRITE = 41
    ALLOW_PAUSE_READ = 42
    ALLOW_PAUSE_WRITE = 43
    ALLOW_RATE_SCALE_FACTOR_READ = 44
    ALLOW_RATE_SCALE_FACTOR_WRITE = 45
    NO_FILTER = -1.0
    DURATION_UNKNOWN = -1
    INFINITE_LOOPS = -1
    _READ_CAPS = (31, 20, 28, 22, 14, 30, 29, 16, 40, 42, 26, 44, 18, 24, 12)

    def __init__(self, *args) -> None:
        if type(self) is Sound:
            raise TypeError("Sound is abstract: use BackgroundSound, PointSound or ConeSound")
        super().__init__()
        self._sound_data = None
        self._initial_gain = 1.0
        self._loop = 0
        self._release_enable = False
        self._continuous_enable = False
        self._enable = False
        self._mute = False
        self._pause = False
        self._priority = 1.0
        self._rate_scale_factor = 1.0
        self._region = None
        self._bounding_leaf = None
        self._init_sound(args)

    def _init_sound(self, args) -> None:
        """Java3D's Sound constructors: ``()``, ``(data, gain)``, ``(data, gain, loop, release, continuous,
        enable, region, priority[, rate])``."""
        name = type(self).__name__
        if len(args) not in (0, 2, 8, 9):
            raise TypeError(
                f"{name}() takes (), (soundData, initialGain) or (soundData, initialGain, loopCount, release, "
                f"continuous, enable, region, priority[, rateFactor]), got {len(args)} arguments"
            )
        if not args:
            return
        self._sound_data = self._valid_data(args[0], f"{name}(soundData)")
        self._initial_gain = _gain(self, f"{name}(initialGain)", args[1])
        if len(args) >= 8:
            loop, release, continuous, enable, region, priority = args[2:8]
            self._loop = _loop(self, f"{name}(loopCount)", loop)
            self._release_enable = boolean(self, f"{name}(release)", release)
            self._continuous_enable = boolean(self, f"{name}(continuous)", continuous)
            self._enable = boolean(self, f"{name}(enable)", enable)
            self._region = None
            self._put_region(region, f"{name}(region)")
            self._priority = jfloat(self, f"{name}(priority)", priority)
        if len(args) == 9:
            self._rate_scale_factor = jfloat(self, f"{name}(rateFactor)", args[8])

    def _put_region(self, region, what: str) -> None:
        self._region = _copy_bounds(self, region, what)

    def _valid_data(self, data, what: str):
        if data is not None and not isinstance(data, MediaContainer):
            raise TypeError(f"{describe(self)}: {what} takes a MediaContainer or None, got {type(data).__name__}")
        return data

    # -- sound data ---------------------------------------------------------------------------
    def set_sound_data(self, sound_data: MediaContainer | None) -> None:
        """Java3D ``setSoundData``: the MediaContainer holding the sound (None clears it)."""
        self._check_cap(Sound.ALLOW_SOUND_DATA_WRITE, "setSoundData")
        data = self._valid_data(sound_data, "setSoundData")
        self._swap_ref(self._sound_data, data)
        self._sound_data = data
        self._changed()

    def get_sound_data(self) -> MediaContainer | None:
        """Java3D ``getSoundData``."""
        self._check_cap(Sound.ALLOW_SOUND_DATA_READ, "getSoundData")
        return self._sound_data

    get_initial_gain, set_initial_gain = accessors("initial_gain", "INITIAL_GAIN", _gain, "the initial gain")
    get_loop, set_loop = accessors("loop", "LOOP", _loop, "the loop count (INFINITE_LOOPS = -1: forever)")
    get_release_enable, set_release_enable = accessors(
        "release_enable", "RELEASE", boolean, "whether a disabled sound plays its release to the end"
    )
    get_continuous_enable, set_continuous_enable = accessors(
        "continuous_enable", "CONT_PLAY", boolean, "whether the sound goes on silently while inactive"
    )
    get_priority, set_priority = accessors("priority", "PRIORITY", jfloat, "the playback priority")
    get_mute, set_mute = accessors("mute", "MUTE", boolean, "the mute state")
    get_pause, set_pause = accessors("pause", "PAUSE", boolean, "the pause state")
    get_rate_scale_factor, set_rate_scale_factor = accessors(
        "rate_scale_factor", "RATE_SCALE_FACTOR", jfloat, "the playback rate scale factor"
    )
    (
        set_scheduling_bounds,
        get_scheduling_bounds,
        set_scheduling_bounding_leaf,
        get_scheduling_bounding_leaf,
    ) = region_accessors(
        "scheduling", "ALLOW_SCHEDULING_BOUNDS_READ", "ALLOW_SCHEDULING_BOUNDS_WRITE", "scheduling region"
    )

    def set_enable(self, state: bool) -> None:
        """Java3D ``setEnable``: start (True) or stop (False) the sound.  Enabling warns once: it plays nothing."""
        self._check_cap(Sound.ALLOW_ENABLE_WRITE, "setEnable")
        self._enable = boolean(self, "setEnable", state)
        if self._enable:
            warn_no_sound(f"{describe(self)} was enabled")
        self._changed()

    def get_enable(self) -> bool:
        """Java3D ``getEnable``."""
        self._check_cap(Sound.ALLOW_ENABLE_READ, "getEnable")
        return self._enable

    # -- play status: nothing ever plays ------------------------------------------------------------
    def get_duration(self) -> int:
        """Java3D ``getDuration``: always ``DURATION_UNKNOWN`` (no audio device reads the data)."""
        self._check_cap(Sound.ALLOW_DURATION_READ, "getDuration")
        return Sound.DURATION_UNKNOWN

    def is_ready(self, view=None) -> bool:
        """Java3D ``isReady()`` / ``isReady(View)``: always False (no sound is ever prepared)."""
        self._check_cap(Sound.ALLOW_IS_READY_READ, "isReady")
        return False

    def is_playing(self, view=None) -> bool:
        """Java3D ``isPlaying()`` / ``isPlaying(View)``: always False (nothing plays)."""
        self._check_cap(Sound.ALLOW_IS_PLAYING_READ, "isPlaying")
        return False

    def is_playing_silently(self, view=None) -> bool:
        """Java3D ``isPlayingSilently()`` / ``isPlayingSilently(View)``: always False."""
        self._check_cap(Sound.ALLOW_IS_PLAYING_READ, "isPlayingSilently")
        return False

    def get_number_of_channels_used(self, view=None) -> int:
        """Java3D ``getNumberOfChannelsUsed()`` / ``(View)``: always 0."""
        self._check_cap(Sound.ALLOW_CHANNELS_USED_READ, "getNumberOfChannelsUsed")
        return 0

    initial_gain = property(lambda self: self.get_initial_gain(), lambda self, v: self.set_initial_gain(v))
    loop = property(lambda self: self.get_loop(), lambda self, v: self.set_loop(v))
    enable = property(lambda self: self.get_enable(), lambda self, v: self.set_enable(v))
    priority = property(lambda self: self.get_priority(), lambda self, v: self.set_priority(v))
    sound_data = property(lambda self: self.get_sound_data(), lambda self, v: self.set_sound_data(v))

    # -- live state and cloning ---------------------------------------------------------------------
    def _live_refs(self):
        # Called when this node's live count crosses zero (it goes live, or stops being live): the
        # MediaContainer goes live with it, and going live is where the one warning is given.
        if self._live_count:
            warn_no_sound(f"{describe(self)} went live")
        return (self._sound_data,)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._sound_data = get_node_component(original._sound_data, force_duplicate)
        for attr in ("_initial_gain", "_loop", "_release_enable", "_continuous_enable", "_enable",
                     "_mute", "_pause", "_priority", "_rate_scale_factor"):
            setattr(self, attr, getattr(original, attr))
        self._region = original._region.clone() if original._region is not None else None
        self._bounding_leaf = original._bounding_leaf  # moved to its copy by update_node_references

    def update_node_references(self, reference_table) -> None:
        """Java3D ``updateNodeReferences``: the scheduling bounding leaf becomes its copy."""
        super().update_node_references(reference_table)
        if self._bounding_leaf is not None:
            self._bounding_leaf = reference_table.get_new_object_reference(self._bounding_leaf)

    @python_only
    def render_sound(self) -> dict:
        """The sound state (no renderer reads it: sound plays nothing), without capability checks."""
        return {"sound_data": self._sound_data, "enable": self._enable, "initial_gain": self._initial_gain,
                "region": self._region, "bounding_leaf": self._bounding_leaf}


class BackgroundSound(Sound):
    """Java3D ``BackgroundSound``: a sound with no position (heard the same everywhere); plays nothing.

    ``BackgroundSound()``, ``(soundData, initialGain)`` and ``(soundData, initialGain, loopCount, release,
    continuous, enable, region, priority)``; see :class:`Sound`.
    """

    def __init__(self, *args) -> None:
        if len(args) == 9:
            raise TypeError("BackgroundSound() takes (), (soundData, initialGain) or 8 arguments (no rateFactor)")
        super().__init__(*args)

    def clone_node(self, force_duplicate: bool = False) -> "BackgroundSound":
        """Java3D ``cloneNode``: a new BackgroundSound with this one's state (the MediaContainer by the
        cloneTree rules)."""
        return self._clone_as(BackgroundSound, force_duplicate)

