"""DecalGroup: Java3D ``DecalGroup``, an OrderedGroup whose first child is a surface the others lie on."""

from __future__ import annotations

from .switch import OrderedGroup

__all__ = ["DecalGroup"]


class DecalGroup(OrderedGroup):
    """Java3D ``DecalGroup``: children drawn in order, child 0 the base, the later ones decals on it.

    The decals are coplanar with the base (Java3D's contract: the application makes them so) and
    drawn without z-fighting the way Java3D's OpenGL pipeline does it
    (``RenderBin.renderOrderedBin`` with ``decal1stChildSetup`` / ``decalNthChildSetup`` /
    ``decalReset``): when child index 0 is drawn the stencil buffer is cleared and the base writes 1
    wherever it passes the depth test; from child index 1 on, the depth test is off and only pixels
    whose stencil is 1 are drawn, so a later child wins over an earlier one wherever the base is
    visible, whatever their depths.  The stages follow the child *index*, as Java3D's do, so with a
    ``childIndexOrder`` that does not start with 0, 1 the children before them are drawn normally.
    Everything else (capabilities, ``setChildIndexOrder``, ``insertChild`` rules) is OrderedGroup's.
    """

    def clone_node(self, force_duplicate: bool = False) -> "DecalGroup":
        """Java3D ``cloneNode``: a new DecalGroup with this one's childIndexOrder."""
        return self._clone_as(DecalGroup, force_duplicate)
