"""The coercions and accessor builders of the view model's classes (View, Screen3D, PhysicalBody ...)."""

from __future__ import annotations

import math


from .._naming import camel_name
from ..core._accessors import boolean as _bool
from ..core._accessors import choice as _choice
from ..core._accessors import integer as _index_coerce
from ..core._accessors import real as _float
from ..exceptions import BadTransformException, IllegalArgumentException
from ..math.transform3d import Transform3D
from ..math.vecmath import Point3d

# -- coercions (the shared ones of core/_accessors.py, under the names the view classes use) ---------


def _field_of_view(owner, what, value) -> float:
    """A field of view in (0, π) radians (NaN fails too)."""
    value = _float(owner, what, value)
    if not 0.0 < value < math.pi:
        raise IllegalArgumentException(
            f"{type(owner).__name__}.{what}({value!r}): the field of view must be in (0, π) radians"
        )
    return value


_field_of_view.doc = "radians, in (0, π)"


def _clip_distance(plane: str):
    """Coercion of the ``plane`` ('front' / 'back') clip distance: finite, > 0 under an eye policy."""

    def coerce(owner, what, value):
        value = _float(owner, what, value)
        if not math.isfinite(value):
            raise IllegalArgumentException(f"{type(owner).__name__}.{what}({value!r}): must be finite")
        policy = getattr(owner, f"_{plane}_clip_policy")
        if value <= 0.0 and policy in (owner.PHYSICAL_EYE, owner.VIRTUAL_EYE):
            raise IllegalArgumentException(
                f"{type(owner).__name__}.{what}({value!r}): must be > 0 under the {plane} clip policy "
                f"{_POLICY_NAMES[policy]}, which measures from the eye"
            )
        return value

    coerce.doc = "finite; > 0 when measured from the eye"
    return coerce


_POLICY_NAMES = {0: "VIRTUAL_SCREEN", 1: "PHYSICAL_SCREEN", 2: "VIRTUAL_EYE", 3: "PHYSICAL_EYE"}






def _pair(stem: str, coerce, doc: str):
    """A plain ``get_<stem>``/``set_<stem>`` pair over ``self._<stem>`` (no capability bits here)."""
    attr, jget, jset = "_" + stem, camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self):
        return getattr(self, attr)

    def setter(self, value):
        setattr(self, attr, coerce(self, jset, value))

    getter.__name__ = getter.__qualname__ = "get_" + stem
    setter.__name__ = setter.__qualname__ = "set_" + stem
    getter.__doc__ = f"Java3D ``{jget}()``: {doc}."
    setter.__doc__ = f"Java3D ``{jset}()``: set {doc}" + (
        f" ({coerce.doc})." if hasattr(coerce, "doc") else "."
    )
    return getter, setter




def _point(value, what) -> tuple[float, float, float]:
    try:
        x, y, z = (
            (float(value.x), float(value.y), float(value.z)) if hasattr(value, "x") else map(float, value)
        )
    except (TypeError, ValueError):
        raise TypeError(f"{what} expects a Point3d or 3 numbers, got {value!r}") from None
    return (x, y, z)


def _fill_point(target, values):
    """Copy ``values`` into ``target`` (a Point3d) and return it, or a new Point3d."""
    if target is None:
        return Point3d(*values)
    target.set(Point3d(*values))
    return target


def _point_pair(stem: str, doc: str):
    """``get_<stem>(position=None) -> Point3d`` (fills ``position``) and ``set_<stem>(position)``."""
    attr, jget, jset = "_" + stem, camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self, position=None):
        return _fill_point(position, getattr(self, attr))

    def setter(self, position):
        setattr(self, attr, _point(position, jset))

    getter.__name__ = getter.__qualname__ = "get_" + stem
    setter.__name__ = setter.__qualname__ = "set_" + stem
    getter.__doc__ = f"Java3D ``{jget}(Point3d)``: {doc}; fills ``position`` when given and returns it."
    setter.__doc__ = f"Java3D ``{jset}(Point3d)``: set {doc}."
    return getter, setter


def _rigid_copy(t, what) -> Transform3D:
    if not isinstance(t, Transform3D):
        raise TypeError(f"{what} expects a Transform3D, got {type(t).__name__}")
    if not t.get_type() & Transform3D.RIGID:
        raise BadTransformException(f"{what}: the transform is not rigid\n{t.to_array()}")
    return Transform3D(t)


def _transform_pair(stem: str, doc: str):
    """``get_<stem>(t=None) -> Transform3D`` (fills ``t``) and ``set_<stem>(t)`` (rigid only)."""
    attr, jget, jset = "_" + stem, camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self, t=None):
        if t is None:
            return Transform3D(getattr(self, attr))
        t.set(getattr(self, attr))
        return t

    def setter(self, t):
        setattr(self, attr, _rigid_copy(t, jset))

    getter.__name__ = getter.__qualname__ = "get_" + stem
    setter.__name__ = setter.__qualname__ = "set_" + stem
    getter.__doc__ = f"Java3D ``{jget}(Transform3D)``: {doc}; fills ``t`` when given and returns it."
    setter.__doc__ = f"Java3D ``{jset}(Transform3D)``: set {doc} (BadTransformException unless rigid)."
    return getter, setter


# -- Screen3D ----------------------------------------------------------------------------------


def _copy_into(target: Transform3D | None, source: Transform3D) -> Transform3D:
    if target is None:
        return Transform3D(source)
    target.set(source)
    return target
