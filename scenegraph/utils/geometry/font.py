"""Font: the little of ``java.awt.Font`` that Java3D programs hand to Text2D, and the bundled faces.

Java3D's ``Text2D(text, color, fontName, fontSize, fontStyle)`` takes a font
*name*, a size in points and a style made of :attr:`Font.PLAIN` (0),
:attr:`Font.BOLD` (1) and :attr:`Font.ITALIC` (2), and draws with whatever
font the Java platform finds for that name.  scenegraph draws with fonts
bundled with the package instead (``fonts/``: DejaVu Sans 2.37 Book, Bold,
Oblique and Bold Oblique, licence in ``fonts/LICENSE``), so a label is the
same pixels on every machine.

Name rule (:func:`font_file`)
-----------------------------
Every font name resolves to **DejaVu Sans**, the face picked by the style:
PLAIN -> Book, BOLD -> Bold, ITALIC -> Oblique, BOLD|ITALIC -> Bold Oblique.

* Java's logical fonts ``"Dialog"``, ``"DialogInput"``, ``"SansSerif"``,
  ``"Serif"``, ``"Monospaced"`` and ``"Default"`` (Java's name for ``None``)
  and the common physical names (``"Helvetica"``, ``"Arial"``, ``"Times New
  Roman"``, ``"Courier"`` ...): DejaVu Sans.  On Linux JDKs ``Dialog`` and
  ``SansSerif`` already are DejaVu Sans (through fontconfig), so those labels
  match Java's glyph for glyph; ``Serif`` and ``Monospaced`` labels keep
  their size in points but get sans-serif, proportional glyphs.
* Unknown names: DejaVu Sans, as Java falls back to ``Dialog`` for a name it
  does not know.

Names are compared case-insensitively, as Java's are.  A style with bits
other than BOLD and ITALIC becomes PLAIN (``java.awt.Font``'s constructor
rule).
"""

from __future__ import annotations

from pathlib import Path

from ..._naming import JavaNames, python_only

__all__ = ["Font", "font_file", "family_of", "FONT_DIR", "FAMILIES", "FALLBACK_FAMILY"]

#: The folder of the bundled font files (package data, see pyproject.toml).
FONT_DIR = Path(__file__).resolve().parent / "fonts"

# bundled family -> its files in FONT_DIR, indexed by style (PLAIN, BOLD, ITALIC, BOLD|ITALIC)
_FACES = {
    "DejaVu Sans": ("DejaVuSans.ttf", "DejaVuSans-Bold.ttf", "DejaVuSans-Oblique.ttf", "DejaVuSans-BoldOblique.ttf"),
}
#: The family of a Java font name that :data:`FAMILIES` does not list (Java falls back to Dialog).
FALLBACK_FAMILY = "DejaVu Sans"

#: The bundled family each Java font name resolves to (lower-case keys); a name not listed: DejaVu Sans too.
FAMILIES = {
    name: "DejaVu Sans"
    for name in (
        "default", "dialog", "dialoginput", "sansserif", "serif", "monospaced",
        "helvetica", "arial", "verdana", "times", "times new roman", "courier", "courier new",
        "lucida sans", "dejavu sans",
    )
}  # fmt: skip


def _style_bits(style: int) -> int:
    """``java.awt.Font``'s rule: a style with bits other than BOLD|ITALIC is PLAIN."""
    return style if style & ~0x03 == 0 else 0


def family_of(name: str | None) -> str:
    """The bundled family that draws Java font ``name`` (case-insensitive; unknown names: the fallback).

    >>> family_of("Monospaced"), family_of("NoSuchFont")
    ('DejaVu Sans', 'DejaVu Sans')
    """
    return FAMILIES.get((name or "Default").lower(), FALLBACK_FAMILY)


def font_file(name: str | None, style: int) -> Path:
    """The bundled font file that draws Java font ``name`` in ``style`` (the module's name rule).

    >>> font_file("Serif", Font.BOLD).name
    'DejaVuSans-Bold.ttf'
    >>> font_file("NoSuchFont", Font.BOLD | Font.ITALIC).name
    'DejaVuSans-BoldOblique.ttf'
    """
    return FONT_DIR / _FACES[family_of(name)][_style_bits(int(style))]


class Font(JavaNames):
    """``java.awt.Font`` (the part Java3D programs use): a font name, a style and a size in points.

    Parameters
    ----------
    name : str or None
        The Java font name (``"SansSerif"``, ``"Serif"``, ``"Helvetica"`` ...);
        ``None`` is Java's ``"Default"``.
    style : int
        :attr:`PLAIN`, :attr:`BOLD`, :attr:`ITALIC` or ``BOLD | ITALIC``; any
        other value becomes PLAIN, as in Java.
    size : int
        The size in points (= pixels, Java2D's 72 dpi).

    Differences from java.awt.Font: no glyph, layout or attribute API; the
    face drawn is the bundled one of :func:`font_file` (:meth:`get_font_file`).

    >>> f = Font("Serif", Font.BOLD | Font.ITALIC, 12)
    >>> f.getName(), f.getStyle(), f.getSize(), f.isBold(), f.isItalic(), f.isPlain()
    ('Serif', 3, 12, True, True, False)
    """

    PLAIN = 0
    BOLD = 1
    ITALIC = 2

    def __init__(self, name: str | None, style: int, size: int) -> None:
        if name is not None and not isinstance(name, str):
            raise TypeError(f"Font(name, style, size): name must be a str or None, got {type(name).__name__}")
        for what, value in (("style", style), ("size", size)):
            if isinstance(value, bool) or not isinstance(value, int):
                raise TypeError(f"Font(name, style, size): {what} must be an int, got {type(value).__name__}")
        self._name = "Default" if name is None else name
        self._style = _style_bits(style)
        self._size = size

    def get_name(self) -> str:
        """The font name given (Java ``getName()``)."""
        return self._name

    def get_style(self) -> int:
        """The style, PLAIN, BOLD, ITALIC or BOLD | ITALIC (Java ``getStyle()``)."""
        return self._style

    def get_size(self) -> int:
        """The size in points (Java ``getSize()``)."""
        return self._size

    def is_plain(self) -> bool:
        """True if neither BOLD nor ITALIC (Java ``isPlain()``)."""
        return self._style == Font.PLAIN

    def is_bold(self) -> bool:
        """True if BOLD (Java ``isBold()``)."""
        return bool(self._style & Font.BOLD)

    def is_italic(self) -> bool:
        """True if ITALIC (Java ``isItalic()``)."""
        return bool(self._style & Font.ITALIC)

    @python_only
    def get_font_file(self) -> Path:
        """The bundled font file that draws this font (not Java: see :func:`font_file`)."""
        return font_file(self._name, self._style)

    def __eq__(self, other) -> bool:
        if not isinstance(other, Font):
            return NotImplemented
        return (self._name, self._style, self._size) == (other._name, other._style, other._size)

    def __hash__(self) -> int:
        return hash((self._name, self._style, self._size))

    def __repr__(self) -> str:
        return f"Font({self._name!r}, {self._style}, {self._size})"

    name = property(lambda self: self.get_name(), doc="Read-only: the font name.")
    style = property(lambda self: self.get_style(), doc="Read-only: the style bits.")
    size = property(lambda self: self.get_size(), doc="Read-only: the size in points.")
