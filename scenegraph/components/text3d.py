"""Text3D: Java3D's ``javax.media.j3d.Text3D``, a string of extruded glyphs, as a Geometry of a Shape3D.

``Text3D([font3D[, string[, position[, alignment, path]]]])``: each character's glyph comes from the
Font3D (:mod:`.font3d`: outline at the font's size in points, y up, z from 0 to the extrusion depth) and
is translated to its place, as ``Text3DRetained.updateTransformData`` computes it:

* the first character sits at ``position``; each next one is moved from the previous by
  PATH_RIGHT: + (advance of the previous glyph + characterSpacing) in x; PATH_LEFT: - (advance of this
  glyph + characterSpacing) in x; PATH_UP: + the previous glyph's visual height in y; PATH_DOWN: - this
  glyph's visual height in y (no character spacing along y, as in Java);
* the bounding box starts as the point ``position``; along x the advances (+ spacing) of the glyphs are
  added, and its height is the tallest visual height above ``position.y`` (along y: the heights summed,
  the widest visual width); for PATH_LEFT / PATH_DOWN it starts as the first glyph's visual box;
* ALIGN_FIRST leaves this; ALIGN_LAST moves everything back (along the path) by the box's extent,
  ALIGN_CENTER by half of it;
* the box's z runs from 0 (whatever ``position.z``) to the Font3D's extrusion length (0 without one).

The box is what ``getBoundingBox`` returns and what a Shape3D's auto-computed bounds use, as in Java
(``geoBounds``).  Drawn through :meth:`Text3D.render_arrays`: one triangle list with normals.

Differences from Java3D
-----------------------
* An alignment or path outside Java's constants raises IllegalArgumentException (Java accepts any int:
  an unknown path places nothing, an unknown alignment acts as ALIGN_LAST); wrong types raise TypeError.
* A Text3D without a Font3D places nothing and draws nothing (Java throws a NullPointerException when it
  has a non-empty string).
* No picking or collision against the glyphs (Java intersects each glyph's triangles).
* ``characterSpacing`` is added in the glyph's units (points), as Java's code does; Java's javadoc says
  "1.0 is the width of the largest glyph", which its code does not do.
"""

from __future__ import annotations

import numpy as np

from .._naming import python_only
from .._numbers import is_number
from ..bounds._bounds import BoundingBox
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException
from ..math.vecmath import Point3f
from .font3d import Font3D
from .geometry import Geometry

__all__ = ["Text3D"]


class Text3D(Geometry):
    """Java3D ``Text3D``: a string drawn with a Font3D's extruded glyphs (see the module docstring)."""

    ALLOW_FONT3D_READ, ALLOW_FONT3D_WRITE = 0, 1
    ALLOW_STRING_READ, ALLOW_STRING_WRITE = 2, 3
    ALLOW_POSITION_READ, ALLOW_POSITION_WRITE = 4, 5
    ALLOW_ALIGNMENT_READ, ALLOW_ALIGNMENT_WRITE = 6, 7
    ALLOW_PATH_READ, ALLOW_PATH_WRITE = 8, 9
    ALLOW_CHARACTER_SPACING_READ, ALLOW_CHARACTER_SPACING_WRITE = 10, 11
    ALLOW_BOUNDING_BOX_READ = 12
    _READ_CAPS = (0, 2, 4, 6, 8, 10, 12)

    ALIGN_CENTER, ALIGN_FIRST, ALIGN_LAST = 0, 1, 2
    PATH_LEFT, PATH_RIGHT, PATH_UP, PATH_DOWN = 0, 1, 2, 3

    _equivalence = "text3d"

    def __init__(self, font3d: Font3D | None = None, string: str | None = None, position=None,
                 alignment: int = 1, path: int = 1) -> None:  # fmt: skip
        super().__init__()
        self._font3d: Font3D | None = None
        self._string: str | None = None
        self._position = (0.0, 0.0, 0.0)
        self._alignment = Text3D.ALIGN_FIRST
        self._path = Text3D.PATH_RIGHT
        self._spacing = 0.0
        self._mesh = None
        self._put("_font3d", self._font3d_arg(font3d, "Text3D(font3D)"))
        self._put("_string", self._string_arg(string, "Text3D(font3D, string)"))
        if position is not None:
            self._put("_position", self._position_arg(position, "Text3D(..., position)"))
        what = "Text3D(..., alignment, path)"
        self._put("_alignment", self._choice(alignment, (0, 1, 2), "alignment", what))
        self._put("_path", self._choice(path, (0, 1, 2, 3), "path", what))

    # -- arguments ---------------------------------------------------------------------------------
    def _font3d_arg(self, font3d, what: str):
        if font3d is not None and not isinstance(font3d, Font3D):
            raise TypeError(
                f"{describe(self)}: {what}: expected a Font3D or None, got {type(font3d).__name__}"
            )
        return font3d

    def _string_arg(self, string, what: str):
        if string is not None and not isinstance(string, str):
            raise TypeError(f"{describe(self)}: {what}: expected a str or None, got {type(string).__name__}")
        return string

    def _position_arg(self, position, what: str) -> tuple:
        bad = f"{describe(self)}: {what}: expected a Point3f or 3 numbers, got {position!r}"
        try:
            values = tuple(position.get()) if hasattr(position, "get") else tuple(position)
        except TypeError:
            raise TypeError(bad) from None
        if len(values) != 3 or not all(is_number(v) and not isinstance(v, bool) for v in values):
            raise TypeError(bad)
        if not np.isfinite(values).all():
            raise IllegalArgumentException(f"{describe(self)}: {what}: the position must be finite: {values}")
        return tuple(float(np.float32(v)) for v in values)

    def _choice(self, value, allowed: tuple, noun: str, what: str) -> int:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{describe(self)}: {what}: {noun} must be an int, got {type(value).__name__}")
        if int(value) not in allowed:
            names = {"alignment": "ALIGN_CENTER (0), ALIGN_FIRST (1) or ALIGN_LAST (2)",
                     "path": "PATH_LEFT (0), PATH_RIGHT (1), PATH_UP (2) or PATH_DOWN (3)"}[noun]  # fmt: skip
            raise IllegalArgumentException(f"{describe(self)}: {what}: {noun} must be {names}, got {value}")
        return int(value)

    def _put(self, attr: str, value) -> None:
        setattr(self, attr, value)
        self._mesh = None
        self._geometry_changed()

    # -- the Java API ------------------------------------------------------------------------------
    def get_font3d(self) -> Font3D | None:
        """Java ``getFont3D``."""
        self._check_cap(Text3D.ALLOW_FONT3D_READ, "getFont3D")
        return self._font3d

    def set_font3d(self, font3d: Font3D | None) -> None:
        """Java ``setFont3D``: the glyphs are rebuilt from the new Font3D."""
        self._check_cap(Text3D.ALLOW_FONT3D_WRITE, "setFont3D")
        self._put("_font3d", self._font3d_arg(font3d, "setFont3D"))

    def get_string(self) -> str | None:
        """Java ``getString``."""
        self._check_cap(Text3D.ALLOW_STRING_READ, "getString")
        return self._string

    def set_string(self, string: str | None) -> None:
        """Java ``setString`` (None: no characters)."""
        self._check_cap(Text3D.ALLOW_STRING_WRITE, "setString")
        self._put("_string", self._string_arg(string, "setString"))

    def get_position(self, position: Point3f | None = None) -> Point3f:
        """Java ``getPosition(Point3f)``: fills ``position`` when given; always returns the position."""
        self._check_cap(Text3D.ALLOW_POSITION_READ, "getPosition")
        if position is None:
            return Point3f(*self._position)
        position.set(*self._position)
        return position

    def set_position(self, position) -> None:
        """Java ``setPosition(Point3f)`` (a Point3f or 3 numbers)."""
        self._check_cap(Text3D.ALLOW_POSITION_WRITE, "setPosition")
        self._put("_position", self._position_arg(position, "setPosition"))

    def get_alignment(self) -> int:
        """Java ``getAlignment``: ALIGN_CENTER, ALIGN_FIRST (the default) or ALIGN_LAST."""
        self._check_cap(Text3D.ALLOW_ALIGNMENT_READ, "getAlignment")
        return self._alignment

    def set_alignment(self, alignment: int) -> None:
        """Java ``setAlignment``."""
        self._check_cap(Text3D.ALLOW_ALIGNMENT_WRITE, "setAlignment")
        self._put("_alignment", self._choice(alignment, (0, 1, 2), "alignment", "setAlignment"))

    def get_path(self) -> int:
        """Java ``getPath``: PATH_LEFT, PATH_RIGHT (the default), PATH_UP or PATH_DOWN."""
        self._check_cap(Text3D.ALLOW_PATH_READ, "getPath")
        return self._path

    def set_path(self, path: int) -> None:
        """Java ``setPath``."""
        self._check_cap(Text3D.ALLOW_PATH_WRITE, "setPath")
        self._put("_path", self._choice(path, (0, 1, 2, 3), "path", "setPath"))

    def get_character_spacing(self) -> float:
        """Java ``getCharacterSpacing`` (default 0)."""
        self._check_cap(Text3D.ALLOW_CHARACTER_SPACING_READ, "getCharacterSpacing")
        return self._spacing

    def set_character_spacing(self, character_spacing: float) -> None:
        """Java ``setCharacterSpacing``: extra space between glyphs along x, in the glyph's units."""
        self._check_cap(Text3D.ALLOW_CHARACTER_SPACING_WRITE, "setCharacterSpacing")
        what = f"{describe(self)}: setCharacterSpacing"
        if isinstance(character_spacing, bool) or not is_number(character_spacing):
            raise TypeError(f"{what}: expected a number, got {character_spacing!r}")
        if not np.isfinite(float(character_spacing)):
            raise IllegalArgumentException(f"{what}: must be finite, got {character_spacing}")
        self._put("_spacing", float(np.float32(character_spacing)))

    def get_bounding_box(self, bounds: BoundingBox | None = None) -> BoundingBox:
        """Java ``getBoundingBox(BoundingBox)``: fills ``bounds`` when given; always returns the box."""
        self._check_cap(Text3D.ALLOW_BOUNDING_BOX_READ, "getBoundingBox")
        lower, upper = self._layout()[1:]
        box = bounds if bounds is not None else BoundingBox()
        box.set_lower(*lower)
        box.set_upper(*upper)
        return box

    font3d = property(lambda self: self.get_font3d(), lambda self, v: self.set_font3d(v))
    string = property(lambda self: self.get_string(), lambda self, v: self.set_string(v))
    position = property(lambda self: self.get_position(), lambda self, v: self.set_position(v))
    alignment = property(lambda self: self.get_alignment(), lambda self, v: self.set_alignment(v))
    path = property(lambda self: self.get_path(), lambda self, v: self.set_path(v))
    character_spacing = property(
        lambda self: self.get_character_spacing(), lambda self, v: self.set_character_spacing(v)
    )
    bounding_box = property(lambda self: self.get_bounding_box())

    # -- layout (Text3DRetained.updateTransformData) --------------------------------------------------
    def _layout(self) -> tuple[list, list, list]:
        """``(offsets, lower, upper)``: each character's translation and the bounding box corners."""
        loc = list(self._position)
        lower, upper = list(loc), list(loc)
        font3d, text = self._font3d, self._string or ""
        if font3d is None or not text:
            lower[2] = upper[2] = 0.0
            return [], lower, upper
        glyphs = [font3d._glyph(c) for c in text]
        offsets = [tuple(loc)]
        path, spacing = self._path, self._spacing
        if path in (Text3D.PATH_LEFT, Text3D.PATH_DOWN):
            upper[0] += glyphs[0].width
            upper[1] += glyphs[0].height
            order = range(1, len(glyphs))
        else:
            order = range(len(glyphs))
        for k in order:
            g = glyphs[k]
            width, height = g.advance + spacing, g.height
            if path == Text3D.PATH_RIGHT:
                loc[0] += width
                upper[0] += width
                upper[1] = max(upper[1], loc[1] + height)
            elif path == Text3D.PATH_LEFT:
                loc[0] -= width
                lower[0] -= width
                upper[1] = max(upper[1], loc[1] + height)
            elif path == Text3D.PATH_UP:
                loc[1] += height
                upper[1] += height
                upper[0] = max(upper[0], loc[0] + g.width)
            else:
                loc[1] -= height
                lower[1] -= height
                upper[0] = max(upper[0], loc[0] + g.width)
            if len(offsets) < len(glyphs):
                offsets.append(tuple(loc))
        self._align(offsets, lower, upper)
        lower[2] = 0.0
        extrusion = font3d.get_font_extrusion()
        upper[2] = 0.0 if extrusion is None else extrusion.length
        return offsets, lower, upper

    def _align(self, offsets: list, lower: list, upper: list) -> None:
        if self._alignment == Text3D.ALIGN_FIRST:
            return
        half = 0.5 if self._alignment == Text3D.ALIGN_CENTER else 1.0
        axis = 0 if self._path in (Text3D.PATH_RIGHT, Text3D.PATH_LEFT) else 1
        shift = (upper[axis] - lower[axis]) * half
        if self._path in (Text3D.PATH_RIGHT, Text3D.PATH_UP):
            shift = -shift
        for i, off in enumerate(offsets):
            moved = list(off)
            moved[axis] += shift
            offsets[i] = tuple(moved)
        lower[axis] += shift
        upper[axis] += shift

    # -- Geometry ---------------------------------------------------------------------------------
    def _compute_bounds(self) -> BoundingBox:
        lower, upper = self._layout()[1:]
        box = BoundingBox()
        box.set_lower(*lower)
        box.set_upper(*upper)
        return box

    def _triangles_mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """``(coords float64, normals float32)``: every glyph's triangles at its place (cached)."""
        if self._mesh is None:
            offsets = self._layout()[0]
            coords, normals = [], []
            for c, offset in zip(self._string or "", offsets):
                glyph_coords, glyph_normals = self._font3d._glyph_mesh(c)
                if len(glyph_coords):
                    coords.append(glyph_coords.astype(np.float64) + offset)
                    normals.append(glyph_normals)
            if coords:
                self._mesh = (np.concatenate(coords), np.concatenate(normals))
            else:
                self._mesh = (np.zeros((0, 3)), np.zeros((0, 3), np.float32))
        return self._mesh

    @python_only
    def render_arrays(self) -> dict:
        """Java3D ``Text3DRetained`` state, for the renderer, in :meth:`GeometryArray.render_arrays`'s form.

        ``kind`` "polygon"; ``arrays``: ``coords`` (n, 3) float64 (the glyphs at their places),
        ``normals`` (n, 3) float32, no colours or texture coordinates; ``primitives`` the triangles
        (n / 3, 3) int64 numbering the vertices in order.  No capability is checked.
        """
        coords, normals = self._triangles_mesh()
        primitives = np.arange(len(coords), dtype=np.int64).reshape(-1, 3)
        arrays = {"coords": coords.copy(), "colors": None, "normals": normals.copy(), "texcoords": []}
        return {"kind": "polygon", "quads": False, "arrays": arrays, "primitives": primitives,
                "vertex_map": None, "texcoord_map": ()}  # fmt: skip
