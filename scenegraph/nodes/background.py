"""Background: Java3D ``Background``, what a canvas is cleared to before the scene is drawn.

The active Background of a View is chosen as Java3D does
(``RenderingEnvironmentStructure.getApplicationBackground``): among the
backgrounds that are not switched off and whose application region (bounds,
or a BoundingLeaf's region, which overrides them; in world coordinates)
intersects the ViewPlatform's activation sphere, the one whose region is
closest (``Bounds.closestIntersection``) wins.  None active -> black.  **A
Background with no application region is never used** (Java3D's default).

Drawn: the colour, then the image (if any) with its scale mode on top, then the geometry branch
(if any) at infinity: with the view's rotation only, a projection whose near/far planes lie at
0.05 and 1.5 (Java3D ``CanvasViewCache`` infinite view), depth writes off, lit only by the lights
of the branch and fogged by one fog of the branch (their regions are infinite; scopes count),
before the scene (Java3D ``RenderBin.renderBackground``).

The branch's nodes are checked when it is set: only Groups, Shape3D (not OrientedShape3D), Light
and Fog nodes may be in it (IllegalSceneGraphException otherwise); it goes live with the Background.

Differences from Java3D
-----------------------
* Illegal nodes in the geometry branch are refused by ``setGeometry`` (and the constructor); Java3D
  refuses them when the branch goes live.  Nodes added to the branch later are not checked: an
  illegal leaf there is not drawn.
* Parallel projection: the background geometry gets the scene's x/y projection (in world units),
  Java3D's uses the window's physical extents.
* A NaN or infinite colour component (as the float32 Java stores) raises
  IllegalArgumentException; Java3D stores it and clears to an undefined colour.
"""

from __future__ import annotations

import numbers

from .._naming import python_only
from ..components.image_component import ImageComponent2D
from ..core.clone import get_node_component
from ..exceptions import IllegalArgumentException, IllegalSceneGraphException, IllegalSharingException
from ..math.vecmath import Color3f
from .bounding_leaf import region_accessors
from .fog import Fog
from .group import BranchGroup, Group
from .leaf import Shape3D
from .light import Light, fill3, vector_args
from .oriented_shape3d import OrientedShape3D
from .node import Leaf
from ..core.scene_graph_object import describe

__all__ = ["Background"]


class Background(Leaf):
    """Java3D ``Background``: colour, image (with a scale mode), geometry and application region.

    ``Background()``, ``(color)``, ``(r, g, b)``, ``(ImageComponent2D)``,
    ``(BranchGroup geometry)``.  Defaults: black, no image, no geometry,
    SCALE_NONE, no application bounds (so it is never active).
    """

    ALLOW_APPLICATION_BOUNDS_READ = 12
    ALLOW_APPLICATION_BOUNDS_WRITE = 13
    ALLOW_IMAGE_READ = 14
    ALLOW_IMAGE_WRITE = 15
    ALLOW_COLOR_READ = 16
    ALLOW_COLOR_WRITE = 17
    ALLOW_GEOMETRY_READ = 18
    ALLOW_GEOMETRY_WRITE = 19
    ALLOW_IMAGE_SCALE_MODE_READ = 20
    ALLOW_IMAGE_SCALE_MODE_WRITE = 21
    SCALE_NONE = 0
    SCALE_FIT_MIN = 1
    SCALE_FIT_MAX = 2
    SCALE_FIT_ALL = 3
    SCALE_REPEAT = 4
    SCALE_NONE_CENTER = 5
    _READ_CAPS = (12, 14, 16, 18, 20)

    def __init__(self, *args) -> None:
        super().__init__()
        self._color = (0.0, 0.0, 0.0)
        self._image = None
        self._geometry = None
        self._image_scale_mode = Background.SCALE_NONE
        self._region = None
        self._bounding_leaf = None
        if len(args) == 3 or (len(args) == 1 and _is_colour(args[0])):
            self._color = vector_args(self, "Background(color)", args)
        elif len(args) == 1 and isinstance(args[0], ImageComponent2D):
            self._image = args[0]
        elif len(args) == 1 and args[0] is not None:
            self._geometry = self._valid_geometry(args[0])
        elif len(args) > 1:
            raise TypeError("Background() takes (), (color), (r, g, b), (ImageComponent2D) or (BranchGroup)")

    def _valid_geometry(self, branch):
        if branch is None:
            return None
        if not isinstance(branch, BranchGroup):
            raise TypeError(
                f"{describe(self)}: background geometry must be a BranchGroup, got {type(branch).__name__}"
            )
        if branch._parent_node() is not None or getattr(branch, "_locale", None) is not None:
            raise IllegalSharingException(
                f"{describe(self)}: background geometry {describe(branch)} is already in a scene graph"
            )
        if branch._live_count and branch is not self._geometry:
            raise IllegalSharingException(
                f"{describe(self)}: background geometry {describe(branch)} is already another Background's"
            )
        _check_branch(self, branch)
        return branch

    def set_color(self, *color) -> None:
        """Java3D ``setColor``: ``(Color3f)`` or ``(r, g, b)``; fills the window first."""
        self._check_cap(Background.ALLOW_COLOR_WRITE, "setColor")
        self._color = vector_args(self, "setColor", color)
        self._changed()

    def get_color(self, color=None) -> Color3f:
        """Java3D ``getColor(Color3f)``."""
        self._check_cap(Background.ALLOW_COLOR_READ, "getColor")
        return fill3(color, self._color, Color3f)

    def set_image(self, image) -> None:
        """Java3D ``setImage``: an ImageComponent2D drawn over the colour (None for none)."""
        self._check_cap(Background.ALLOW_IMAGE_WRITE, "setImage")
        if image is not None and not isinstance(image, ImageComponent2D):
            raise TypeError(
                f"{describe(self)}: setImage takes an ImageComponent2D, got {type(image).__name__}"
            )
        if image is not None and self._live_count and getattr(image, "_used_by_off_screen", False):
            raise IllegalSharingException(
                f"{describe(self)}: setImage: the image is a Canvas3D's off-screen buffer"
            )
        old, self._image = self._image, image
        self._swap_ref(old, image)
        self._changed()

    def get_image(self):
        """Java3D ``getImage``: the ImageComponent2D, or None."""
        self._check_cap(Background.ALLOW_IMAGE_READ, "getImage")
        return self._image

    def set_image_scale_mode(self, mode: int) -> None:
        """Java3D ``setImageScaleMode``: SCALE_NONE, FIT_MIN, FIT_MAX, FIT_ALL, REPEAT or NONE_CENTER."""
        self._check_cap(Background.ALLOW_IMAGE_SCALE_MODE_WRITE, "setImageScaleMode")
        if isinstance(mode, bool) or not isinstance(mode, numbers.Integral) or not 0 <= mode <= 5:
            raise IllegalArgumentException(
                f"{describe(self)}: setImageScaleMode({mode!r}): must be SCALE_NONE, SCALE_FIT_MIN, "
                "SCALE_FIT_MAX, SCALE_FIT_ALL, SCALE_REPEAT or SCALE_NONE_CENTER"
            )
        self._image_scale_mode = int(mode)
        self._changed()

    def get_image_scale_mode(self) -> int:
        """Java3D ``getImageScaleMode``."""
        self._check_cap(Background.ALLOW_IMAGE_SCALE_MODE_READ, "getImageScaleMode")
        return self._image_scale_mode

    def set_geometry(self, branch) -> None:
        """Java3D ``setGeometry``: a BranchGroup of background geometry, drawn at infinity (None: none).

        Raises IllegalSharingException when the branch has a parent, a Locale or another Background,
        IllegalSceneGraphException when it holds a node Java3D refuses there (module doc).
        """
        self._check_cap(Background.ALLOW_GEOMETRY_WRITE, "setGeometry")
        old, self._geometry = self._geometry, self._valid_geometry(branch)
        self._swap_ref(old, self._geometry)  # the branch is live while the Background is
        self._changed()

    def get_geometry(self):
        """Java3D ``getGeometry``."""
        self._check_cap(Background.ALLOW_GEOMETRY_READ, "getGeometry")
        return self._geometry

    (
        set_application_bounds,
        get_application_bounds,
        set_application_bounding_leaf,
        get_application_bounding_leaf,
    ) = region_accessors(
        "application", "ALLOW_APPLICATION_BOUNDS_READ", "ALLOW_APPLICATION_BOUNDS_WRITE", "application region"
    )

    def _live_refs(self):
        return (self._image, self._geometry)

    # -- cloneTree ------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Background":
        """Java3D ``cloneNode``: a new Background with this one's state.

        The image is shared or copied by the cloneTree rules; the geometry
        branch, if any, is copied with ``cloneTree(True)`` (Java3D issue 563).
        """
        return self._clone_as(Background, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._color = original._color
        self._region = original._region.clone() if original._region is not None else None
        self._image = get_node_component(original._image, force_duplicate)
        self._image_scale_mode = original._image_scale_mode
        self._geometry = original._geometry.clone_tree(True) if original._geometry is not None else None
        self._bounding_leaf = original._bounding_leaf  # moved to its copy by update_node_references

    def update_node_references(self, reference_table) -> None:
        """Java3D ``updateNodeReferences``: the application bounding leaf becomes its copy (cloneTree)."""
        super().update_node_references(reference_table)
        if self._bounding_leaf is not None:
            self._bounding_leaf = reference_table.get_new_object_reference(self._bounding_leaf)

    color = property(lambda self: self.get_color(), lambda self, v: self.set_color(v))
    image = property(lambda self: self.get_image(), lambda self, v: self.set_image(v))
    image_scale_mode = property(
        lambda self: self.get_image_scale_mode(), lambda self, v: self.set_image_scale_mode(v)
    )
    geometry = property(lambda self: self.get_geometry(), lambda self, v: self.set_geometry(v))
    application_bounds = property(
        lambda self: self.get_application_bounds(), lambda self, v: self.set_application_bounds(v)
    )
    application_bounding_leaf = property(
        lambda self: self.get_application_bounding_leaf(),
        lambda self, v: self.set_application_bounding_leaf(v),
    )

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``BackgroundRetained`` state, for the renderer.

        What this Background contributes, read without capability checks: ``color``, ``image``
        (ImageComponent2D or None), ``scale_mode`` (``SCALE_*``), ``region`` (the application Bounds, local,
        or None), ``bounding_leaf`` (the application BoundingLeaf or None) and ``geometry`` (the
        background geometry BranchGroup or None).
        """
        return {"color": self._color, "image": self._image, "scale_mode": self._image_scale_mode,
                "region": self._region, "bounding_leaf": self._bounding_leaf, "geometry": self._geometry}


def _check_branch(background, branch) -> None:
    """IllegalSceneGraphException unless every node of ``branch`` may be in a background geometry branch
    (Java3D: Groups but ViewSpecificGroup, Shape3D but OrientedShape3D, Morph, Light, Fog)."""
    stack = [branch]
    while stack:
        node = stack.pop()
        if isinstance(node, Group) and type(node).__name__ != "ViewSpecificGroup":
            stack.extend(c for c in node.render_children() if c is not None)
        elif not (isinstance(node, (Light, Fog)) or
                  (isinstance(node, Shape3D) and not isinstance(node, OrientedShape3D))):
            raise IllegalSceneGraphException(
                f"{describe(background)}: illegal node under Background geometry Branch: {describe(node)} "
                "(only Groups, Shape3D, Light and Fog nodes may be there)"
            )


def _is_colour(value) -> bool:
    if hasattr(value, "x") and hasattr(value, "z"):
        return True
    try:
        return len(value) == 3 and all(isinstance(v, numbers.Real) for v in value)
    except TypeError:
        return False
