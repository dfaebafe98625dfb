"""VirtualUniverse and Locale: where branch graphs become live.

A BranchGroup attached to a Locale (``addBranchGraph``) is live, with every
node below it and every node component those nodes use.  The view side of the
universe (View, Canvas3D, SimpleUniverse) comes with the rendering layer.

A universe owns the clock its behaviors and Alphas read (a
:class:`~scenegraph.behaviors.clock.ManualClock` unless set) and the
behavior scheduler (:mod:`scenegraph.behaviors.scheduler`) that runs one
frame of behaviors in :meth:`VirtualUniverse.process_behaviors`, which every
Canvas3D frame calls before drawing.
"""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames, python_only
from ..behaviors.clock import Clock, ManualClock
from ..behaviors.scheduler import BehaviorScheduler
from ..exceptions import IllegalStateException, MultipleParentException
from ..math.hi_res_coord import HiResCoord
from ..math.vecmath import Vector3d
from .group import _PICKING, BranchGroup, check_can_go_live, make_live, make_not_live
from ..core.scene_graph_object import Enumeration, describe, notify

__all__ = ["VirtualUniverse", "Locale"]


class VirtualUniverse(JavaNames):
    """Java3D ``VirtualUniverse``: the top of the scene graph, holding Locales.

    It also owns the behaviors' clock (``get_clock``/``set_clock``, a
    ManualClock by default) and their scheduler: see :meth:`process_behaviors`,
    and the ShaderErrorListeners its canvases report shader errors to
    (:meth:`add_shader_error_listener`).
    """

    def __init__(self) -> None:
        self._locales: list[Locale] = []
        self._clock: Clock = ManualClock()
        self._scheduler = BehaviorScheduler(self, self._clock)
        self._shader_error_listeners: list = []

    # -- behaviors: clock, frames, events (Python extras; Java3D's MasterControl does this) ------
    @python_only
    def get_clock(self) -> Clock:
        """The clock behaviors and Alphas of this universe read (a ManualClock unless set)."""
        return self._clock

    @python_only
    def set_clock(self, clock: Clock) -> None:
        """Use ``clock`` from now on (ManualClock for tests and offscreen, RealTimeClock for windows).

        Behaviors already live get it through their ``_attach_clock`` hook
        (interpolators hand it to their Alpha).
        """
        if not isinstance(clock, Clock):
            raise TypeError(f"VirtualUniverse.set_clock takes a Clock (ManualClock, RealTimeClock), got {clock!r}")
        self._clock = clock
        self._scheduler.set_clock(clock)

    clock = property(lambda self: self.get_clock(), lambda self, c: self.set_clock(c))

    @python_only
    def process_behaviors(self) -> list:
        """Run one frame of behaviors at the clock's current time; returns the behaviors run, in order.

        Every Canvas3D frame (``render``, ``renderOffScreenBuffer``) calls it
        before drawing; call it directly to step behaviors without drawing.
        The order within a frame: scheduling interval 0..9, then the order the
        behaviors went live (``docs/behaviors.md``).  Each Canvas3D frame is
        one behavior frame: a View with two canvases runs two per pair of frames.
        """
        return self._scheduler.process()

    def _before_frame(self) -> None:
        """Called by Canvas3D before it draws a frame: one frame of behaviors."""
        self._scheduler.process()

    @python_only
    def get_frame_count(self) -> int:
        """How many behavior frames have run (the number of the last one; 0 before the first)."""
        return self._scheduler.frame

    @python_only
    def post_awt_event(self, event) -> None:
        """Hand an AWT-style event (an :class:`~scenegraph.behaviors.awt.AWTEvent`) to armed WakeupOnAWTEvents.

        There is no AWT here: a window viewer, or a test, posts its input
        events this way; the waiting behaviors run at the next frame.
        """
        self._scheduler.post_awt_event(event)

    def get_all_locales(self) -> Enumeration:
        return Enumeration(self._locales)

    def num_locales(self) -> int:
        return len(self._locales)

    def remove_locale(self, locale: "Locale") -> None:
        """Detach every branch graph of ``locale`` and remove it from this universe."""
        if locale in self._locales:
            locale._remove_all()
            first = self._locales[0] is locale
            self._locales.remove(locale)
            locale._universe = None
            if first and self._locales:  # the drawing frame was that Locale's: the others move in it
                notify("relocated", self)

    def remove_all_locales(self) -> None:
        for locale in list(self._locales):
            self.remove_locale(locale)

    # -- shader errors (Java3D 1.4) -----------------------------------------------------------
    def add_shader_error_listener(self, listener) -> None:
        """Java3D ``addShaderErrorListener``: ``listener`` (a ShaderErrorListener, or a callable taking
        the ShaderError) is told of every shader error met drawing this universe; None is ignored, a
        listener already added is not added twice.

        With at least one listener, a ShaderAppearance whose program does not compile or link is
        drawn without its program (as a plain Appearance, Java3D's "shading disabled") and the frame
        goes on; with none, the frame raises ``ShaderProgramError`` (see
        :mod:`scenegraph.components.appearance.shader_error` for this departure from Java3D, whose
        default listener prints to stderr).  Listeners are called once the frame is drawn, on the
        thread that drew it; an exception in one is printed to stderr and the others are still called.
        """
        if listener is None:
            return
        if not (callable(listener) or hasattr(listener, "error_occurred") or hasattr(listener, "errorOccurred")):
            raise TypeError(f"addShaderErrorListener takes a ShaderErrorListener or a callable, "
                            f"got {type(listener).__name__}")
        if not any(known is listener for known in self._shader_error_listeners):
            self._shader_error_listeners.append(listener)

    def remove_shader_error_listener(self, listener) -> None:
        """Java3D ``removeShaderErrorListener``: nothing happens for None or a listener not added."""
        listeners = self._shader_error_listeners
        listeners[:] = [known for known in listeners if known is not listener]

    def _has_shader_error_listeners(self) -> bool:
        return bool(getattr(self, "_shader_error_listeners", ()))

    def _notify_shader_error_listeners(self, error) -> bool:
        """Java3D ``notifyShaderErrorListeners``: call each listener with ``error`` (a ShaderError); an
        exception raised by one is printed to stderr, as Java3D does.  Returns whether any was called
        (Java3D then calls its default listener; the caller decides here)."""
        import sys
        import traceback

        listeners = list(getattr(self, "_shader_error_listeners", ()))
        for listener in listeners:
            fn = getattr(listener, "error_occurred", None) or getattr(listener, "errorOccurred", None)
            fn = fn or listener
            try:
                fn(error)
            except Exception:  # noqa: BLE001 - Java3D catches and prints what a listener throws
                print("Exception occurred in ShaderErrorListener:", file=sys.stderr)
                traceback.print_exc()
        return bool(listeners)

    locales = property(lambda self: tuple(self._locales), doc="Read-only tuple of the Locales.")


class Locale(JavaNames):
    """Java3D ``Locale``: a high-resolution origin in a universe, holding live branch graphs.

    ``Locale(universe)`` sits at the universe's origin, ``Locale(universe, hiRes)`` and
    ``Locale(universe, x, y, z)`` (int[8] arrays) at a :class:`HiResCoord`.  The coordinates of
    the nodes below a Locale are relative to it: ``getLocalToVworld`` and picking stay in the
    Locale's own frame, as in Java3D.  Drawing places each Locale's branches at the difference
    of its HiResCoord and the drawing frame's (``HiResCoord.difference``, a double translation),
    as Java3D's RenderBin translates the atoms of other Locales.

    Departures from Java3D: the drawing frame is the universe's first Locale (Java3D uses the
    Locale of each View's ViewPlatform; the pictures are the same, but a Locale far from the
    first one is drawn with the precision of doubles at that distance).  Behavior scheduling
    regions, Billboards and LODs compare nodes in their own Locale's frame, as if every Locale
    were at the same HiResCoord.
    """

    def __init__(self, universe: VirtualUniverse, *hi_res) -> None:
        if not isinstance(universe, VirtualUniverse):
            raise TypeError(f"Locale needs a VirtualUniverse, got {type(universe).__name__}")
        self._hires = _hi_res_of("Locale", hi_res)
        self._offset_cache = None  # (first Locale's HiResCoord, this one's, the offset): _drawing_offset
        self._universe = universe
        self._branches: list[BranchGroup] = []
        universe._locales.append(self)

    def _check_usable(self, what: str) -> None:
        if self._universe is None:
            raise IllegalStateException(f"{what}: this Locale has been removed from its universe")

    def get_virtual_universe(self) -> VirtualUniverse | None:
        return self._universe

    def get_hi_res(self, hi_res: HiResCoord | None = None) -> HiResCoord:
        """``getHiRes(hiRes)``: sets ``hi_res`` to this Locale's HiResCoord and returns it (with no
        argument, a new HiResCoord: a Python extra)."""
        if hi_res is None:
            return HiResCoord(self._hires)
        if not isinstance(hi_res, HiResCoord):
            raise TypeError(f"Locale.getHiRes: expected a HiResCoord, got {type(hi_res).__name__}")
        hi_res.set_hi_res_coord(self._hires)
        return hi_res

    def set_hi_res(self, *hi_res) -> None:
        """``setHiRes(hiRes)`` or ``setHiRes(x, y, z)`` (int[8] arrays): move this Locale; its live
        branches are drawn at the new place from the next frame."""
        self._check_usable("setHiRes")
        new = _hi_res_of("Locale.setHiRes", hi_res)
        if new.equals(self._hires):
            return
        self._hires = new
        first = self._universe._locales[0] is self  # the drawing frame moved: every other Locale moves in it
        notify("relocated", self._universe, None if first else self)

    def _drawing_offset(self) -> np.ndarray | None:
        """The translation from this Locale's coordinates to the drawing frame (the universe's first
        Locale's), or None where they coincide.  Kept while both HiResCoords stay the same objects
        (``setHiRes`` replaces a Locale's): the camera asks every frame."""
        universe = self._universe
        if universe is None or not universe._locales or universe._locales[0] is self:
            return None
        first = universe._locales[0]._hires
        cached = self._offset_cache
        if cached is not None and cached[0] is first and cached[1] is self._hires:
            return cached[2]
        m = None
        if not first.equals(self._hires):
            v = Vector3d()
            self._hires.difference(first, v)
            m = np.eye(4)
            m[:3, 3] = (v.x, v.y, v.z)
        self._offset_cache = (first, self._hires, m)
        return m

    def add_branch_graph(self, branch_group: BranchGroup) -> None:
        """Attach a branch graph: it and everything below it become live.

        Raises IllegalStateException for a removed Locale, TypeError for
        anything but a BranchGroup, MultipleParentException for a branch that
        has a parent or is live, SceneGraphCycleException for a cycle through
        a Link and IllegalSharingException for a node that may not be under a
        SharedGroup; then nothing is attached.
        """
        self._check_usable("addBranchGraph")
        self._check_new_branch(branch_group, "addBranchGraph")
        self._insert(branch_group, len(self._branches))

    def _check_new_branch(self, branch_group, what: str) -> None:
        if not isinstance(branch_group, BranchGroup):
            raise TypeError(f"{what} takes a BranchGroup, got {type(branch_group).__name__}")
        if branch_group._parent_node() is not None or branch_group._locale is not None or branch_group._live_count:
            raise MultipleParentException(
                f"{what}({describe(branch_group)}): the BranchGroup already has a parent "
                "or is attached to a Locale"
            )

    def _insert(self, branch_group: BranchGroup, index: int) -> None:
        """Make ``branch_group`` live at ``index`` (make_live checks before it changes anything)."""
        make_live(branch_group)
        branch_group._locale = self
        self._branches.insert(index, branch_group)
        notify("attached", branch_group, self)

    def remove_branch_graph(self, branch_group: BranchGroup) -> None:
        """Detach a branch graph; it always needs ALLOW_DETACH (even when not live, as in Java3D)."""
        self._check_usable("removeBranchGraph")
        if not isinstance(branch_group, BranchGroup):
            raise TypeError(f"removeBranchGraph takes a BranchGroup, got {type(branch_group).__name__}")
        branch_group._require_cap(BranchGroup.ALLOW_DETACH, "removeBranchGraph")
        if branch_group not in self._branches:
            raise ValueError(f"removeBranchGraph({describe(branch_group)}): the branch is not attached to this Locale")
        self._remove(branch_group)

    def replace_branch_graph(self, old: BranchGroup, new: BranchGroup) -> None:
        """Swap a branch graph for another, keeping its place.

        ``old`` needs ALLOW_DETACH and must be attached here; ``new`` is
        checked as by :meth:`add_branch_graph`.  Everything is checked before
        ``old`` is detached: a refused replacement leaves both as they were.
        """
        self._check_usable("replaceBranchGraph")
        if not isinstance(old, BranchGroup):
            raise TypeError(f"replaceBranchGraph takes a BranchGroup to replace, got {type(old).__name__}")
        old._require_cap(BranchGroup.ALLOW_DETACH, "replaceBranchGraph")
        index = self._branches.index(old) if old in self._branches else -1
        if index < 0:
            raise ValueError(f"replaceBranchGraph: {describe(old)} is not attached to this Locale")
        self._check_new_branch(new, "replaceBranchGraph")
        check_can_go_live(new)
        self._remove(old)
        self._insert(new, index)

    def pick_all(self, *args):
        """Java3D ``pickAll(PickShape)``: SceneGraphPaths of every pickable Shape3D of this Locale whose world
        bounds meet ``pick_shape``, or None.

        ``pickAll(mode, flags, pickShape)`` (Java3D 1.4): a list of :class:`PickInfo`, or None."""
        return _PICKING["pick"](self, "pickAll", *args)

    def pick_all_sorted(self, *args):
        """Java3D ``pickAllSorted(PickShape)``: as :meth:`pick_all`, closest first, or None; also
        ``(mode, flags, pickShape)``: PickInfos, closest first."""
        return _PICKING["pick"](self, "pickAllSorted", *args)

    def pick_closest(self, *args):
        """Java3D ``pickClosest(PickShape)``: the SceneGraphPath of the closest hit, or None; also
        ``(mode, flags, pickShape)``: its PickInfo."""
        return _PICKING["pick"](self, "pickClosest", *args)

    def pick_any(self, *args):
        """Java3D ``pickAny(PickShape)``: the SceneGraphPath of one hit, or None; also
        ``(mode, flags, pickShape)``: its PickInfo."""
        return _PICKING["pick"](self, "pickAny", *args)

    def get_all_branch_graphs(self) -> Enumeration:
        return Enumeration(self._branches)

    def num_branch_graphs(self) -> int:
        return len(self._branches)

    branch_graphs = property(lambda self: tuple(self._branches), doc="Read-only tuple of the branch graphs.")

    def _remove(self, branch_group: BranchGroup) -> None:
        self._branches.remove(branch_group)
        branch_group._locale = None
        make_not_live(branch_group)
        notify("detached", branch_group, self)

    def _remove_all(self) -> None:
        for branch_group in list(self._branches):
            self._remove(branch_group)


def _hi_res_of(what: str, args: tuple) -> HiResCoord:
    """A HiResCoord from ``()``, ``(hiRes)``, ``(x, y, z)`` or ``(None, None, None)``."""
    if not args or all(a is None for a in args):
        return HiResCoord()
    if len(args) == 1:
        if not isinstance(args[0], HiResCoord):
            raise TypeError(f"{what}: expected a HiResCoord, got {type(args[0]).__name__}")
        return HiResCoord(args[0])
    if len(args) == 3:
        return HiResCoord(*(a if a is not None else (0,) * 8 for a in args))
    raise TypeError(f"{what} takes a HiResCoord or three int[8] arrays, got {len(args)} arguments")


def drawing_offset(node) -> np.ndarray | None:
    """The drawing frame's translation for the Locale ``node`` is live under (see :class:`Locale`), or None."""
    locale = getattr(node._root(), "_locale", None)
    return None if locale is None else locale._drawing_offset()
