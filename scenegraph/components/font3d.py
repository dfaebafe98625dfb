"""Font3D: Java3D's ``javax.media.j3d.Font3D``, the extruded glyphs a Text3D is built from.

``Font3D(font, [tessellationTolerance,] extrudePath)``: a 2D font, the flatness used to flatten its
glyph outlines (default 0.01, in the glyph's units) and a :class:`FontExtrusion` (None: flat glyphs, no
depth).  Each character's glyph is built once and cached (Java's ``geomHash``), as
``Font3D.triangulateGlyphs`` builds it (:mod:`._glyph_outline`, :mod:`._glyph_mesh`): the glyph outline
at the font's size, in points, baseline at y = 0, y up; the face at z = 0 facing -z and the face at
z = depth facing +z (one face at z = 0 facing +z without an extrusion); the sides along the extrusion.

The font
--------
Any object with ``get_name()``, ``get_style()``, ``get_size()`` and ``get_font_file()`` (the path of the
TrueType file drawing it): :class:`scenegraph.utils.geometry.Font` is one, and draws every name with the
bundled DejaVu Sans faces (its module gives the rule).  The glyphs are read with fontTools.

Differences from Java3D
-----------------------
* Java's ``getFontExtrusion(FontExtrusion)`` fills nothing (it assigns its parameter); here
  ``get_font_extrusion()`` returns the FontExtrusion (an argument, if given, is ignored).
* ``getBoundingBox(glyphCode, bounds)`` keeps Java's quirk: the box is the glyph's Java2D metrics bounds
  in Java2D's y-down axes (lower y = -top of the glyph), z from 0 to the extrusion length.
* A font that is not of the shape above raises TypeError at once (Java's NullPointerException comes later).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._numbers import is_number
from ..bounds._bounds import BoundingBox
from ..core.scene_graph_object import NodeComponent, describe
from ..exceptions import IllegalArgumentException
from ._glyph_mesh import glyph_mesh
from ._glyph_outline import Glyph, flatten, glyph_face, islands
from .font_extrusion import FontExtrusion
from .geometry_array import GeometryArray, TriangleArray

__all__ = ["Font3D"]

_FONT_METHODS = ("get_name", "get_style", "get_size", "get_font_file")


class Font3D(NodeComponent):
    """Java3D ``Font3D(font, extrudePath)`` / ``Font3D(font, tessellationTolerance, extrudePath)``.

    Parameters
    ----------
    font : Font
        The 2D font (see the module docstring); its size in points is the glyphs' size.
    tessellation_tolerance : float, optional
        The flatness of the glyph outlines (Java's ``PathIterator`` flatness), default 0.01.
    extrude_path : FontExtrusion or None
        How the glyph's edge runs in depth; None gives flat glyphs.
    """

    def __init__(self, font, *args) -> None:
        super().__init__()
        if len(args) == 1:
            tolerance, extrusion = 0.01, args[0]
        elif len(args) == 2:
            tolerance, extrusion = args
        else:
            raise TypeError(
                f"Font3D takes (font, extrudePath) or (font, tessellationTolerance, extrudePath), got "
                f"{1 + len(args)} arguments"
            )
        missing = [m for m in _FONT_METHODS if not callable(getattr(font, m, None))]
        if missing:
            raise TypeError(
                f"Font3D: font must be a Font (with {', '.join(_FONT_METHODS)}), got "
                f"{type(font).__name__} lacking {', '.join(missing)}"
            )
        if isinstance(tolerance, bool) or not is_number(tolerance) or not float(tolerance) > 0:
            raise TypeError(f"Font3D: tessellationTolerance must be a number > 0, got {tolerance!r}")
        if extrusion is not None and not isinstance(extrusion, FontExtrusion):
            raise TypeError(
                f"Font3D: extrudePath must be a FontExtrusion or None, got {type(extrusion).__name__}"
            )
        self._font = font
        self._tolerance = float(tolerance)
        self._extrusion = extrusion
        self._face = glyph_face(str(Path(font.get_font_file())))
        self._glyphs: dict[str, Glyph] = {}
        self._meshes: dict[str, tuple] = {}

    def get_font(self):
        """Java ``getFont``: the 2D font."""
        return self._font

    def get_tessellation_tolerance(self) -> float:
        """Java ``getTessellationTolerance``."""
        return self._tolerance

    def get_font_extrusion(self, extrude_path=None) -> FontExtrusion | None:
        """Java ``getFontExtrusion(extrudePath)``: here the FontExtrusion is returned (see the module doc)."""
        return self._extrusion

    def get_bounding_box(self, glyph_code: int, bounds: BoundingBox | None = None) -> BoundingBox:
        """Java ``getBoundingBox(glyphCode, bounds)``: the glyph's Java2D bounds (y down), z 0..length.

        Fills ``bounds`` when given and returns it (a new BoundingBox otherwise).
        """
        if isinstance(glyph_code, bool) or not isinstance(glyph_code, (int, np.integer)):
            raise TypeError(f"{describe(self)}: getBoundingBox: glyphCode must be an int, got {glyph_code!r}")
        try:
            name = self._face.glyph_name_of_code(int(glyph_code))
        except IndexError:
            raise IllegalArgumentException(
                f"{describe(self)}: getBoundingBox: no glyph code {glyph_code} in {self._face.path.name}"
            ) from None
        glyph = self._face.glyph(name, self._font.get_size())
        x0, y0, x1, y1 = glyph.bounds if glyph.bounds is not None else (0.0, 0.0, 0.0, 0.0)
        depth = 0.0 if self._extrusion is None else self._extrusion.length
        box = bounds if bounds is not None else BoundingBox()
        box.set_lower(x0, -y1, 0.0)
        box.set_upper(x1, -y0, depth)
        return box

    def get_glyph_geometry(self, c: str):
        """Java ``getGlyphGeometry(char)``: the glyph as a TriangleArray (COORDINATES | NORMALS).

        A glyph with no outline (a space) gives a TriangleArray of 0 vertices (Java fails on it).
        """
        coords, normals = self._glyph_mesh(self._char(c, "getGlyphGeometry"))
        array = TriangleArray(len(coords), GeometryArray.COORDINATES | GeometryArray.NORMALS)
        if len(coords):
            array.set_coordinates(0, coords.astype(np.float64))
            array.set_normals(0, normals)
        return array

    # -- for Text3D ------------------------------------------------------------------------------
    def _char(self, c, what: str) -> str:
        if not isinstance(c, str) or len(c) != 1:
            raise TypeError(f"{describe(self)}: {what} takes one character, got {c!r}")
        return c

    def _glyph(self, c: str) -> Glyph:
        """The glyph of character ``c`` at the font's size (advance, visual bounds, path)."""
        glyph = self._glyphs.get(c)
        if glyph is None:
            glyph = self._face.glyph(self._face.glyph_name(c), self._font.get_size())
            self._glyphs[c] = glyph
        return glyph

    def _glyph_mesh(self, c: str) -> tuple[np.ndarray, np.ndarray]:
        """``(coords, normals)`` (float32, one row per triangle corner) of character ``c``'s glyph."""
        mesh = self._meshes.get(c)
        if mesh is None:
            contours = flatten(self._glyph(c).segments, self._tolerance)
            mesh = glyph_mesh(islands(contours), self._extrusion)
            for array in mesh:
                array.setflags(write=False)
            self._meshes[c] = mesh
        return mesh

    def __repr__(self) -> str:
        return f"Font3D({self._font!r}, {self._tolerance!r}, {self._extrusion!r})"

    font = property(lambda self: self.get_font(), doc="Read-only: the 2D font.")
    tessellation_tolerance = property(lambda self: self.get_tessellation_tolerance())
    font_extrusion = property(lambda self: self.get_font_extrusion())

