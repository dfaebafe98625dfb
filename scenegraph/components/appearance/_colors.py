"""Colour values of the appearance components, and their guarded colour accessor pair.

Java3D ``Color3f`` parameters: ``(Color3f)``, ``(r, g, b)`` or any 3-sequence, stored rounded to
float32 and refused when not finite; getters fill the colour given (Java's out-parameter).
"""

from __future__ import annotations

import numpy as np

from ..._naming import camel_name
from ..._validate import finite_floats
from ...math.vecmath import Color3f, to_floats
from ...core._accessors import named, raises_doc
from ...core.scene_graph_object import describe


def _color_values(obj, what, args, alpha=False) -> tuple[float, float, float]:
    """Colour from ``(Color3f)``, ``(r, g, b)`` or any 3-sequence; with ``alpha``, 4 values too."""
    label = f"{describe(obj)}: {what}"
    if len(args) == 1:
        value = args[0]
        try:
            size = len(value)
        except TypeError:
            size = 4 if hasattr(value, "w") else 3
        values = to_floats(value, 4 if alpha and size == 4 else 3, label)
    elif len(args) == 3 or (alpha and len(args) == 4):
        values = to_floats(args, len(args), label)
    else:
        forms = "a colour, 3 floats or 4 floats" if alpha else "a colour or 3 floats"
        raise TypeError(f"{label} takes {forms}, got {len(args)} arguments")
    return finite_floats(values[:3], label)


def _rgb(*values) -> tuple[float, float, float]:
    """Colour components rounded to float32, as a Java ``Color3f`` stores them."""
    return tuple(float(np.float32(v)) for v in values)


def _fill(target, values, new=Color3f):
    """Copy ``values`` into ``target`` (a vecmath tuple, or anything indexable), or into ``new(values)``."""
    if target is None:
        return new(values)
    if hasattr(target, "x"):
        target.x, target.y, target.z = values[:3]
    else:
        for i, v in enumerate(values):
            target[i] = v
    return target


def _color_accessors(stem: str, cap: str, doc: str, alpha: bool = False):
    """A guarded colour pair: ``get_<stem>(color=None) -> Color3f``, ``set_<stem>(*args)``."""
    attr, read, write = "_" + stem, f"ALLOW_{cap}_READ", f"ALLOW_{cap}_WRITE"
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self, color=None):
        self._check_cap(getattr(self, read), jget)
        return _fill(color, getattr(self, attr))

    def setter(self, *args):
        self._check_cap(getattr(self, write), jset)
        setattr(self, attr, _color_values(self, jset, args, alpha))
        self._changed()

    forms = "``(color)`` or ``(r, g, b)``" + (
        " or ``(r, g, b, a)`` (alpha ignored, as in Java3D)" if alpha else ""
    )
    getter = named(
        getter,
        "get_" + stem,
        f"Java3D ``{jget}(Color3f)``: {doc}.\n\nParameters\n----------\ncolor : Color3f, optional\n"
        "    Filled with the colour when given.\n\nReturns\n-------\nColor3f\n    ``color``, or a new "
        "Color3f (a copy)." + raises_doc(read),
    )
    setter = named(
        setter,
        "set_" + stem,
        f"Java3D ``{jset}``: set {doc}.\n\nParameters\n----------\n*args\n    {forms}; a colour is a "
        "Color3f or any sequence/array of floats." + raises_doc(write),
    )
    return getter, setter
