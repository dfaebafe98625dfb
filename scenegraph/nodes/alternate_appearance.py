"""Java3D ``AlternateAppearance``: an appearance that replaces the own appearance of the shapes it reaches.

A shape is drawn with an AlternateAppearance's appearance instead of its own when (Java3D's
``AlternateAppearanceRetained`` and ``RenderingEnvironmentStructure.getInfluencingAppearance``):

* the shape allows it: ``Shape3D.setAppearanceOverrideEnable(true)`` (off by default);
* the AlternateAppearance is live and not switched off, and its influencing region (its BoundingLeaf's
  region if it has one, else its influencing bounds, in world coordinates) intersects the shape's world
  bounds; no region (the default) reaches nothing;
* when its scope list is not empty, one of its scope Groups is above the shape.

Of several that reach a shape, the one whose region is closest to the shape's bounds wins
(``closestIntersection``), as for fogs.  An AlternateAppearance with no appearance (null) makes the
shape drawn with no appearance (Java3D's defaults).
"""

from __future__ import annotations

from .._naming import python_only
from ..components.appearance.appearance import Appearance
from ..core.clone import get_node_component
from ..core.scene_graph_object import describe
from .light import RegionScopedLeaf

__all__ = ["AlternateAppearance"]


class AlternateAppearance(RegionScopedLeaf):
    """Java3D ``AlternateAppearance()`` / ``AlternateAppearance(appearance)`` (module doc)."""

    ALLOW_INFLUENCING_BOUNDS_READ = 12
    ALLOW_INFLUENCING_BOUNDS_WRITE = 13
    ALLOW_APPEARANCE_READ = 14
    ALLOW_APPEARANCE_WRITE = 15
    ALLOW_SCOPE_READ = 16
    ALLOW_SCOPE_WRITE = 17
    _READ_CAPS = (12, 14, 16)

    def __init__(self, appearance: Appearance | None = None) -> None:
        super().__init__()
        self._region = None
        self._bounding_leaf = None
        self._appearance = self._valid_appearance(appearance, "AlternateAppearance")

    def _valid_appearance(self, appearance, what: str):
        if appearance is not None and not isinstance(appearance, Appearance):
            raise TypeError(f"{describe(self)}: {what} takes an Appearance or None, got {appearance!r}")
        return appearance

    def set_appearance(self, appearance: Appearance | None) -> None:
        """The appearance the reached shapes are drawn with (ALLOW_APPEARANCE_WRITE when live)."""
        self._check_cap(self.ALLOW_APPEARANCE_WRITE, "setAppearance")
        self._appearance = self._valid_appearance(appearance, "setAppearance")
        self._changed()

    def get_appearance(self) -> Appearance | None:
        self._check_cap(self.ALLOW_APPEARANCE_READ, "getAppearance")
        return self._appearance

    appearance = property(lambda self: self.get_appearance(), lambda self, v: self.set_appearance(v))

    def _live_refs(self):
        return [*super()._live_refs(), self._appearance]

    def clone_node(self, force_duplicate: bool = False) -> "AlternateAppearance":
        return self._clone_as(AlternateAppearance, force_duplicate)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._appearance = get_node_component(original._appearance, force_duplicate)

    @python_only
    def render_data(self) -> dict:
        """:meth:`RegionScopedLeaf.render_data` plus ``appearance`` (an Appearance or None)."""
        return {**super().render_data(), "appearance": self._appearance}
