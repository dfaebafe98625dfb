"""SimpleUniverse, ViewingPlatform, Viewer, MultiTransformGroup (Java3D ``com.sun.j3d.utils.universe``).

``SimpleUniverse`` builds the view side of a scene in one call: a Locale, a
ViewingPlatform (BranchGroup -> TransformGroup(s) -> ViewPlatform) attached
live to it, and a Viewer (a View with a PhysicalBody, a PhysicalEnvironment
and a Canvas3D)::

    canvas = Canvas3D(SimpleUniverse.getPreferredConfiguration(), True)
    canvas.setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 256, 256))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()   # eye at z = 1/tan(fov/2)
    universe.addBranchGraph(scene)
    frame = canvas.render()
"""

from __future__ import annotations

import math
import numbers

from .._naming import JavaNames
from ..view.canvas import Canvas3D, GraphicsConfiguration, default_configuration
from ..nodes.group import BranchGroup, Group
from ..nodes.leaf import ViewPlatform
from ..nodes.transform_group import TransformGroup
from ..math.transform3d import Transform3D
from ..nodes.universe import Locale, VirtualUniverse
from ..math.hi_res_coord import HiResCoord
from ..math.vecmath import Vector3d
from ..view.physical import PhysicalBody, PhysicalEnvironment
from ..view.view import View
from .audio import SilentAudioDevice
from .behaviors.vp import ViewPlatformBehavior

__all__ = ["MultiTransformGroup", "PlatformGeometry", "SimpleUniverse", "Viewer", "ViewerAvatar", "ViewingPlatform"]


class PlatformGeometry(BranchGroup):
    """Java3D ``PlatformGeometry``: geometry that moves with a ViewingPlatform (a dashboard, a cockpit).

    A BranchGroup with ALLOW_DETACH; ``ViewingPlatform.setPlatformGeometry(pg)`` puts it under the
    platform's bottom TransformGroup (the view platform transform), beside the ViewPlatform, so it is
    drawn fixed relative to the view.
    """

    def __init__(self) -> None:
        super().__init__()
        self.set_capability(BranchGroup.ALLOW_DETACH)

    def clone_node(self, force_duplicate: bool = False) -> "PlatformGeometry":
        """Java3D ``cloneNode``: a new PlatformGeometry."""
        return self._clone_as(PlatformGeometry, force_duplicate)


class ViewerAvatar(BranchGroup):
    """Java3D ``ViewerAvatar``: the geometry that represents a Viewer (its body) in the world.

    A BranchGroup with ALLOW_DETACH; ``Viewer.setAvatar(avatar)`` puts it under the avatar root of the
    Viewer's ViewingPlatform (a BranchGroup under the view platform transform), so it moves with the view.
    """

    def __init__(self) -> None:
        super().__init__()
        self.set_capability(BranchGroup.ALLOW_DETACH)

    def clone_node(self, force_duplicate: bool = False) -> "ViewerAvatar":
        """Java3D ``cloneNode``: a new ViewerAvatar."""
        return self._clone_as(ViewerAvatar, force_duplicate)


class MultiTransformGroup(JavaNames):
    """Java3D ``MultiTransformGroup``: a chain of TransformGroups, index 0 on top.

    ``MultiTransformGroup(num_transforms=1)`` (fewer than 1 means 1).  Every
    TransformGroup has ALLOW_TRANSFORM_READ/WRITE and ALLOW_CHILDREN_WRITE/EXTEND.
    It is not a node itself: add ``get_transform_group(0)`` to a graph.
    """

    def __init__(self, num_transforms: int = 1) -> None:
        count = max(int(num_transforms), 1)
        self._transforms = []
        for i in range(count):
            tg = TransformGroup()
            for bit in (
                TransformGroup.ALLOW_TRANSFORM_WRITE,
                TransformGroup.ALLOW_TRANSFORM_READ,
                Group.ALLOW_CHILDREN_WRITE,
                Group.ALLOW_CHILDREN_EXTEND,
            ):
                tg.set_capability(bit)
            if i:
                self._transforms[-1].add_child(tg)
            self._transforms.append(tg)

    def get_transform_group(self, transform: int) -> TransformGroup | None:
        """The TransformGroup at ``transform`` (0 is the top), or None when out of range."""
        return self._transforms[transform] if 0 <= transform < len(self._transforms) else None

    def get_num_transforms(self) -> int:
        return len(self._transforms)


class ViewingPlatform(BranchGroup):
    """Java3D ``ViewingPlatform``: the view branch, BranchGroup -> MultiTransformGroup -> ViewPlatform.

    ``ViewingPlatform(num_transforms=1)``.  The BranchGroup has
    ALLOW_CHILDREN_WRITE/EXTEND and ALLOW_DETACH; the bottom TransformGroup
    holds the ViewPlatform (ALLOW_POLICY_READ/WRITE), an avatar BranchGroup
    and a platform-geometry BranchGroup (both ALLOW_CHILDREN_READ/WRITE/EXTEND).
    """

    def __init__(self, num_transforms: int = 1) -> None:
        super().__init__()
        self._viewers: list = []
        self._avatars: dict = {}  # id(viewer) -> the ViewerAvatar under the avatar root for that viewer
        self._universe = None
        self._platform_geometry = None
        self._behaviors: BranchGroup | None = None  # the BranchGroup holding the ViewPlatformBehavior
        for bit in (Group.ALLOW_CHILDREN_WRITE, Group.ALLOW_CHILDREN_EXTEND, BranchGroup.ALLOW_DETACH):
            self.set_capability(bit)
        self._mtg = MultiTransformGroup(num_transforms)
        self.add_child(self._mtg.get_transform_group(0))
        bottom = self.get_view_platform_transform()
        self._view_platform = ViewPlatform()
        self._view_platform.set_capability(ViewPlatform.ALLOW_POLICY_READ)
        self._view_platform.set_capability(ViewPlatform.ALLOW_POLICY_WRITE)
        bottom.add_child(self._view_platform)
        self._avatar_root, self._platform_geometry_root = BranchGroup(), BranchGroup()
        for root in (self._avatar_root, self._platform_geometry_root):
            for bit in (Group.ALLOW_CHILDREN_READ, Group.ALLOW_CHILDREN_WRITE, Group.ALLOW_CHILDREN_EXTEND):
                root.set_capability(bit)
            bottom.add_child(root)

    def get_view_platform(self) -> ViewPlatform:
        return self._view_platform

    def set_view_platform(self, vp: ViewPlatform) -> None:
        """Replace the ViewPlatform under the bottom TransformGroup; every Viewer follows it."""
        bottom = self.get_view_platform_transform()
        bottom.remove_child(self._view_platform)
        bottom.add_child(vp)
        self._view_platform = vp
        for viewer in list(self._viewers):
            viewer.set_viewing_platform(self)

    def get_multi_transform_group(self) -> MultiTransformGroup:
        return self._mtg

    def get_view_platform_transform(self) -> TransformGroup:
        """The bottom TransformGroup, just above the ViewPlatform."""
        return self._mtg.get_transform_group(self._mtg.get_num_transforms() - 1)

    def set_nominal_viewing_transform(self) -> None:
        """Move the ViewPlatform to z = 1/tan(fov/2), so x in [-1, 1] at z = 0 fills the window width.

        Only with the NOMINAL_HEAD attach policy (else nothing happens).  The
        field of view is the Viewer's View's (π/4 without a Viewer).  Raises
        RuntimeError with more than one Viewer, as Java3D does.
        """
        if self._view_platform.get_view_attach_policy() != View.NOMINAL_HEAD:
            return
        if len(self._viewers) > 1:
            raise RuntimeError("ViewingPlatform.setNominalViewingTransform: more than one Viewer is attached")
        fov = self._viewers[0].get_view().get_field_of_view() if self._viewers else math.pi / 4.0
        t3d = Transform3D()
        t3d.set(Vector3d(0.0, 0.0, 1.0 / math.tan(fov / 2.0)))
        self.get_view_platform_transform().set_transform(t3d)

    def set_platform_geometry(self, pg: BranchGroup | None) -> None:
        """Java3D ``setPlatformGeometry``: geometry that moves with the platform; None removes it.

        ``pg`` (a PlatformGeometry; any BranchGroup is accepted) becomes the one child of the platform
        geometry root, a BranchGroup under the view platform transform.
        """
        if pg is not None and not isinstance(pg, BranchGroup):
            raise TypeError(f"ViewingPlatform.setPlatformGeometry takes a PlatformGeometry or None, got {pg!r}")
        if pg is self._platform_geometry:
            return
        root = self._platform_geometry_root
        if pg is None:
            if root.num_children():
                root.remove_child(0)
        elif root.num_children():
            root.set_child(pg, 0)
        else:
            root.add_child(pg)
        self._platform_geometry = pg

    def get_platform_geometry(self) -> BranchGroup | None:
        return self._platform_geometry

    def set_view_platform_behavior(self, behavior) -> None:
        """Java3D ``setViewPlatformBehavior``: ``behavior`` (a ViewPlatformBehavior, such as an
        OrbitBehavior) moves this platform's view platform transform; the one set before is detached and
        told ``setViewingPlatform(None)``; None removes it.  Allowed while live, as in Java3D."""
        if behavior is not None and not isinstance(behavior, ViewPlatformBehavior):
            raise TypeError(f"ViewingPlatform.setViewPlatformBehavior takes a ViewPlatformBehavior, got {behavior!r}")
        if self._behaviors is not None:
            self._remove_view_platform_behavior(self._behaviors.get_child(0))
        if behavior is not None:
            self._add_view_platform_behavior(behavior)

    def get_view_platform_behavior(self):
        """The ViewPlatformBehavior set, or None."""
        return None if self._behaviors is None else self._behaviors.get_child(0)

    def _add_view_platform_behavior(self, behavior) -> None:
        behavior.set_viewing_platform(self)
        if self._behaviors is None:
            self._behaviors = BranchGroup()
            self._behaviors.set_capability(BranchGroup.ALLOW_DETACH)
            self._behaviors.set_capability(Group.ALLOW_CHILDREN_WRITE)
        else:
            self._behaviors.detach()
        self._behaviors.add_child(behavior)
        self.add_child(self._behaviors)

    def _remove_view_platform_behavior(self, behavior) -> None:
        if self._behaviors is None:
            return
        self._behaviors.detach()
        for i in range(self._behaviors.num_children()):
            if self._behaviors.get_child(i) is behavior:
                behavior.set_viewing_platform(None)
                self._behaviors.remove_child(i)
                break
        if self._behaviors.num_children() == 0:
            self._behaviors = None
        else:
            self.add_child(self._behaviors)

    def get_viewers(self) -> list | None:
        """The Viewers using this platform (None when there are none, as in Java3D)."""
        return list(self._viewers) or None

    def get_universe(self):
        return self._universe

    def set_universe(self, universe) -> None:
        self._universe = universe

    def _add_viewer(self, viewer) -> None:
        if viewer not in self._viewers:
            self._viewers.append(viewer)

    def _remove_viewer(self, viewer) -> None:
        if viewer in self._viewers:
            self._viewers.remove(viewer)
        self._set_avatar(viewer, None)

    def _set_avatar(self, viewer, avatar) -> None:
        """Java3D ``ViewingPlatform.setAvatar(viewer, avatar)``: ``viewer``'s avatar under the avatar root."""
        old = self._avatars.pop(id(viewer), None)
        root = self._avatar_root
        index = next((i for i in range(root.num_children()) if root.get_child(i) is old), -1)
        if avatar is None:
            if index >= 0:
                root.remove_child(index)
            return
        if index >= 0:
            root.set_child(avatar, index)
        else:
            root.add_child(avatar)
        self._avatars[id(viewer)] = avatar


class Viewer(JavaNames):
    """Java3D ``Viewer``: a View with its PhysicalBody, PhysicalEnvironment and Canvas3D(s).

    ``Viewer(canvas=None, physical_body=None, physical_environment=None,
    set_visible=True)``: ``canvas`` is a Canvas3D, a list of them, or None for
    one on-screen ``Canvas3D(getPreferredConfiguration())`` (no frame is
    opened).  The View has front clip 0.1 and back clip 10.0.

    Differences from Java3D: when a Viewer leaves a ViewingPlatform its avatar is taken out of that
    platform's avatar root (Java3D leaves it there); the body and environment belong to the Viewer
    (Java3D keeps them in static fields shared by all Viewers); no JFrame or
    JPanel is created.
    """

    def __init__(
        self,
        canvas=None,
        physical_body: PhysicalBody | None = None,
        physical_environment: PhysicalEnvironment | None = None,
        set_visible: bool = True,
    ) -> None:
        self._physical_body = physical_body if physical_body is not None else PhysicalBody()
        self._physical_environment = (
            physical_environment if physical_environment is not None else PhysicalEnvironment()
        )
        if canvas is None:
            canvases = [Canvas3D(SimpleUniverse.get_preferred_configuration())]
        elif isinstance(canvas, Canvas3D):
            canvases = [canvas]
        else:
            canvases = list(canvas)
        self._canvases = canvases
        self._view = View()
        self._view.set_front_clip_distance(0.1)
        self._view.set_back_clip_distance(10.0)
        for c in canvases:
            self._view.add_canvas3d(c)
        self._view.set_physical_body(self._physical_body)
        self._view.set_physical_environment(self._physical_environment)
        self._viewing_platform: ViewingPlatform | None = None
        self._avatar = None

    def get_view(self) -> View:
        return self._view

    def set_viewing_platform(self, platform: ViewingPlatform | None) -> None:
        """Look through ``platform``'s ViewPlatform (None detaches)."""
        if self._viewing_platform is not None:
            self._viewing_platform._remove_viewer(self)
        self._viewing_platform = platform
        if platform is not None:
            self._view.attach_view_platform(platform.get_view_platform())
            platform._add_viewer(self)
            if self._avatar is not None:
                platform._set_avatar(self, self._avatar)
        else:
            self._view.attach_view_platform(None)

    def get_viewing_platform(self) -> ViewingPlatform | None:
        return self._viewing_platform

    def set_avatar(self, avatar: ViewerAvatar | None) -> None:
        """Java3D ``setAvatar``: the geometry of this viewer's body, put under its ViewingPlatform's avatar
        root (it moves with the view platform transform); None removes it."""
        if avatar is not None and not isinstance(avatar, ViewerAvatar):
            raise TypeError(f"Viewer.setAvatar takes a ViewerAvatar or None, got {avatar!r}")
        if avatar is self._avatar:
            return
        self._avatar = avatar
        if self._viewing_platform is not None:
            self._viewing_platform._set_avatar(self, avatar)

    def get_avatar(self) -> ViewerAvatar | None:
        """Java3D ``getAvatar``."""
        return self._avatar

    def create_audio_device(self):
        """Java3D ``createAudioDevice``: an AudioDevice that plays nothing, set on the PhysicalEnvironment.

        Java3D loads the class named by the ``j3d.audiodevice`` property (and returns null, printing
        "audio is disabled", when there is none); here it is always a
        :class:`~scenegraph.utils.audio.SilentAudioDevice`, initialized, installed with
        ``getPhysicalEnvironment().setAudioDevice(device)``.  Warns once per process that sound plays nothing.
        """
        device = SilentAudioDevice(self._physical_environment)
        device.initialize()
        return device

    def get_physical_body(self) -> PhysicalBody:
        return self._physical_body

    def get_physical_environment(self) -> PhysicalEnvironment:
        return self._physical_environment

    def get_canvas3d(self, canvas_num: int = 0) -> Canvas3D | None:
        """The Canvas3D at ``canvas_num`` (0 by default), or None when out of range."""
        return self._canvases[canvas_num] if 0 <= canvas_num < len(self._canvases) else None

    def get_canvas3ds(self) -> list:
        return list(self._canvases)

    def get_universe(self):
        return self._viewing_platform.get_universe() if self._viewing_platform is not None else None

    def set_visible(self, visible: bool) -> None:
        """No frames are created here: nothing to show or hide."""


class SimpleUniverse(VirtualUniverse):
    """Java3D ``SimpleUniverse``: a VirtualUniverse with one Locale, a ViewingPlatform and a Viewer.

    ``SimpleUniverse()``, ``SimpleUniverse(num_transforms)``,
    ``SimpleUniverse(canvas)``, ``SimpleUniverse(canvas, num_transforms)``,
    ``SimpleUniverse(canvas, num_transforms, locale_factory)``,
    ``SimpleUniverse(origin, num_transforms, canvas, user_config[, locale_factory])``,
    ``SimpleUniverse(viewing_platform, viewer[, locale_factory])``.  The ViewingPlatform is
    attached live to the Locale at once, as in Java3D.  ``origin`` is a HiResCoord (an object with
    ``x``, ``y``, ``z`` int[8] arrays, or such a triple) given to the Locale; ``locale_factory`` is any
    object with ``createLocale(universe[, origin])``; ``user_config`` is accepted and ignored, as
    Java3D 1.6 does (only its type is checked).

    Without a canvas the Viewer makes an on-screen Canvas3D, as Java3D does,
    so a ported program builds unchanged; that canvas cannot draw without a
    window (the pyglet viewer, to come).  Headless rendering needs an
    off-screen canvas passed in: ``SimpleUniverse(Canvas3D(config, True))``
    with an off-screen buffer.  An off-screen canvas is not made silently
    because Java3D would not make one, and its size would be a guess.
    """

    def __init__(
        self,
        *args,
        canvas: Canvas3D | None = None,
        num_transforms: int | None = None,
        viewing_platform: ViewingPlatform | None = None,
        viewer: Viewer | None = None,
        origin=None,
        user_config=None,
        locale_factory=None,
    ) -> None:
        super().__init__()
        if args and isinstance(args[0], ViewingPlatform):
            if len(args) not in (2, 3):
                raise TypeError("SimpleUniverse(viewingPlatform, viewer[, localeFactory]) takes 2 or 3 arguments")
            viewing_platform, viewer = args[:2]
            locale_factory = args[2] if len(args) == 3 else locale_factory
        elif len(args) in (4, 5):  # (HiResCoord origin, int numTransforms, Canvas3D canvas, URL userConfig[, factory])
            origin, num_transforms, canvas, user_config = args[:4]
            locale_factory = args[4] if len(args) == 5 else locale_factory
            num_transforms = _count(num_transforms)
            _check_canvas(canvas)
        elif len(args) == 3:  # (Canvas3D canvas, int numTransforms, LocaleFactory factory)
            canvas, num_transforms, locale_factory = args
            num_transforms = _count(num_transforms)
            _check_canvas(canvas)
        elif len(args) <= 2:
            for arg in args:
                if isinstance(arg, numbers.Integral) and not isinstance(arg, bool):
                    num_transforms = int(arg)
                elif arg is None or isinstance(arg, Canvas3D):
                    canvas = arg
                else:
                    raise TypeError(f"SimpleUniverse: unexpected argument {arg!r}")
        else:
            raise TypeError(
                "SimpleUniverse takes (), (canvas), (numTransforms), (canvas, numTransforms), "
                "(canvas, numTransforms, localeFactory), (origin, numTransforms, canvas, userConfig"
                "[, localeFactory]) or (viewingPlatform, viewer[, localeFactory])"
            )
        _check_user_config(user_config)
        self._locale = _create_locale(self, origin, locale_factory)
        if viewing_platform is None:
            viewing_platform = ViewingPlatform(1 if num_transforms is None else num_transforms)
            viewer = Viewer(canvas)
        elif viewer is None:
            raise TypeError("SimpleUniverse(viewingPlatform, viewer) needs both")
        viewing_platform.set_universe(self)
        self._viewer = viewer
        viewer.set_viewing_platform(viewing_platform)
        self._locale.add_branch_graph(viewing_platform)

    @staticmethod
    def get_preferred_configuration() -> GraphicsConfiguration:
        """The default GraphicsConfiguration (a 1280x1024 screen), for ``Canvas3D(config[, off_screen])``."""
        return default_configuration()

    def get_locale(self) -> Locale:
        return self._locale

    def get_viewer(self) -> Viewer:
        return self._viewer

    def get_viewing_platform(self) -> ViewingPlatform | None:
        return self._viewer.get_viewing_platform()

    def get_canvas(self, canvas_num: int = 0) -> Canvas3D | None:
        return self._viewer.get_canvas3d(canvas_num)

    def add_branch_graph(self, bg: BranchGroup) -> None:
        """Attach a branch graph to the universe's Locale (it becomes live)."""
        self._locale.add_branch_graph(bg)

    def cleanup(self) -> None:
        """Release everything: off-screen buffers, canvases, the viewing platform and all Locales."""
        view = self._viewer.get_view()
        for i in range(view.num_canvas3ds() - 1, -1, -1):
            c = view.get_canvas3d(i)
            if c.is_off_screen():
                c.set_off_screen_buffer(None)
            else:
                c.close_window()
        view.remove_all_canvas3ds()
        self._viewer.set_viewing_platform(None)
        self.remove_all_locales()

    locale = property(lambda self: self.get_locale(), doc="Read-only: get_locale().")
    viewer = property(lambda self: self.get_viewer(), doc="Read-only: get_viewer().")
    viewing_platform = property(lambda self: self.get_viewing_platform(), doc="Read-only.")


def _count(value) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"SimpleUniverse: numTransforms must be an int, got {value!r}")
    return int(value)


def _check_canvas(canvas) -> None:
    if canvas is not None and not isinstance(canvas, Canvas3D):
        raise TypeError(f"SimpleUniverse: canvas must be a Canvas3D or None, got {canvas!r}")


def _check_user_config(config) -> None:
    """Java3D 1.6 ignores ``userConfig`` (its use is commented out in SimpleUniverse): so does this.

    Only the type is checked (None, a str, an ``os.PathLike`` or a ``urllib.parse`` result), so a
    misplaced argument is still reported.  ConfiguredUniverse, which reads such files, is not ported.
    """
    import os
    import urllib.parse

    if config is None or isinstance(config, (str, os.PathLike, urllib.parse.ParseResult, urllib.parse.SplitResult)):
        return
    raise TypeError(f"SimpleUniverse: userConfig must be a URL (str, path or urllib.parse result) or None, "
                    f"got {config!r}")


def _hi_res(origin) -> tuple:
    """Locale arguments for a HiResCoord origin (or an object with ``x``, ``y``, ``z`` int[8] arrays,
    or a (x, y, z) tuple)."""
    if isinstance(origin, HiResCoord):
        return (origin,)
    if all(hasattr(origin, c) for c in "xyz"):
        return origin.x, origin.y, origin.z
    try:
        x, y, z = origin
        return x, y, z
    except (TypeError, ValueError):
        raise TypeError(f"SimpleUniverse: origin must be a HiResCoord (x, y, z int[8] arrays) or None, "
                        f"got {origin!r}") from None


def _create_locale(universe, origin, factory) -> Locale:
    """Java3D ``SimpleUniverse.createLocale``: through the LocaleFactory when given, at ``origin`` when given."""
    if factory is None:
        return Locale(universe) if origin is None else Locale(universe, *_hi_res(origin))
    create = getattr(factory, "create_locale", None) or getattr(factory, "createLocale", None)
    if create is None:
        raise TypeError(f"SimpleUniverse: localeFactory must have createLocale(universe[, origin]), got {factory!r}")
    locale = create(universe) if origin is None else create(universe, origin)
    if not isinstance(locale, Locale):
        raise TypeError(f"SimpleUniverse: localeFactory.createLocale returned {locale!r}, not a Locale")
    return locale
