"""Clip: Java3D ``Clip``, a back clip distance that replaces the View's where it is active.

The active Clip of a View is chosen as the active Background is (Java3D
``RenderingEnvironmentStructure``): among the Clips that are not switched off and whose application
region (bounds, or a BoundingLeaf's region, which overrides them; in world coordinates) intersects
the ViewPlatform's activation sphere, the one whose region is closest (``closestIntersection``) wins.
None active: the View's back clip distance and policy apply.  **A Clip with no application region is
never used** (Java3D's default).

The active Clip's back distance, in its local coordinates scaled to world units by its
local-to-vworld distance scale (``ClipRetained.backDistanceInVworld``), replaces the View's back clip
distance with the VIRTUAL_EYE policy (:func:`scenegraph.view.compute_camera`).

Differences from Java3D
-----------------------
* A NaN or infinite back distance raises IllegalArgumentException; Java3D stores it.
"""

from __future__ import annotations

from .._naming import python_only
from .bounding_leaf import region_accessors
from .fog import _distance
from .node import Leaf

__all__ = ["Clip"]


class Clip(Leaf):
    """Java3D ``Clip()`` / ``Clip(backDistance)``: back distance (default 100) and application region."""

    ALLOW_APPLICATION_BOUNDS_READ = 12
    ALLOW_APPLICATION_BOUNDS_WRITE = 13
    ALLOW_BACK_DISTANCE_READ = 14
    ALLOW_BACK_DISTANCE_WRITE = 15
    _READ_CAPS = (12, 14)

    def __init__(self, back_distance: float = 100.0) -> None:
        super().__init__()
        self._back_distance = _distance(self, "Clip(backDistance)", back_distance)
        self._region = None
        self._bounding_leaf = None

    def set_back_distance(self, back_distance: float) -> None:
        """Java3D ``setBackDistance``: the back clip distance, in this node's local coordinates."""
        self._check_cap(Clip.ALLOW_BACK_DISTANCE_WRITE, "setBackDistance")
        self._back_distance = _distance(self, "setBackDistance", back_distance)
        self._changed()

    def get_back_distance(self) -> float:
        """Java3D ``getBackDistance``."""
        self._check_cap(Clip.ALLOW_BACK_DISTANCE_READ, "getBackDistance")
        return self._back_distance

    (
        set_application_bounds,
        get_application_bounds,
        set_application_bounding_leaf,
        get_application_bounding_leaf,
    ) = region_accessors(
        "application", "ALLOW_APPLICATION_BOUNDS_READ", "ALLOW_APPLICATION_BOUNDS_WRITE", "application region"
    )

    # -- cloneTree ------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Clip":
        """Java3D ``cloneNode``: a new Clip with this one's back distance and application region."""
        return self._clone_as(Clip, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._back_distance = original._back_distance
        self._region = original._region.clone() if original._region is not None else None
        self._bounding_leaf = original._bounding_leaf  # moved to its copy by update_node_references

    def update_node_references(self, reference_table) -> None:
        """Java3D ``updateNodeReferences``: the application bounding leaf becomes its copy (cloneTree)."""
        super().update_node_references(reference_table)
        if self._bounding_leaf is not None:
            self._bounding_leaf = reference_table.get_new_object_reference(self._bounding_leaf)

    back_distance = property(lambda self: self.get_back_distance(), lambda self, v: self.set_back_distance(v))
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
        """Java3D ``ClipRetained`` state, for the renderer: ``back_distance`` (local), ``region`` (the
        application Bounds, local, or None) and ``bounding_leaf`` (the application BoundingLeaf or None)."""
        return {"back_distance": self._back_distance, "region": self._region, "bounding_leaf": self._bounding_leaf}
