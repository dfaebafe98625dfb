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
from ..math.vecmath import Vector3d
from ..view.physical import PhysicalBody, PhysicalEnvironment
from ..view.view import View
from .behaviors.vp import ViewPlatformBehavior

__all__ = ["MultiTransformGroup", "SimpleUniverse", "Viewer", "ViewingPlatform"]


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
        """Geometry that moves with the platform (a BranchGroup, Java3D's PlatformGeometry); None removes it."""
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


class Viewer(JavaNames):
    """Java3D ``Viewer``: a View with its PhysicalBody, PhysicalEnvironment and Canvas3D(s).

    ``Viewer(canvas=None, physical_body=None, physical_environment=None,
    set_visible=True)``: ``canvas`` is a Canvas3D, a list of them, or None for
    one on-screen ``Canvas3D(getPreferredConfiguration())`` (no frame is
    opened).  The View has front clip 0.1 and back clip 10.0.

    Differences from Java3D: the body and environment belong to the Viewer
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
        else:
            self._view.attach_view_platform(None)

    def get_viewing_platform(self) -> ViewingPlatform | None:
        return self._viewing_platform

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
    ``SimpleUniverse(viewing_platform, viewer)``.  The ViewingPlatform is
    attached live to the Locale at once, as in Java3D.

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
    ) -> None:
        super().__init__()
        if len(args) == 2 and isinstance(args[0], ViewingPlatform):
            viewing_platform, viewer = args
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
                "SimpleUniverse takes (), (canvas), (numTransforms), (canvas, numTransforms) "
                "or (viewingPlatform, viewer)"
            )
        self._locale = Locale(self)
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
