"""Java3D ``ShaderAttribute*`` and ``ShaderAttributeSet``: the uniform values of a shader program.

A :class:`ShaderAttributeSet` (on a ShaderAppearance) holds named attributes; each
:class:`ShaderAttributeValue` / :class:`ShaderAttributeArray` sets the uniform of its name each time a
shape using the set is drawn.  Java3D's convention for samplers: an Integer attribute naming a
``sampler2D`` uniform gives the texture unit it reads (0 = texture unit state 0, or the
Appearance's single texture).

Values (Java3D ``ShaderAttributeObjectRetained.classTable``): ``int`` (Java Integer), ``float``
(Float, stored rounded to float32), Tuple2f / Tuple3f / Tuple4f (and their subclasses: points,
vectors, colours, texture coordinates), Matrix3f, Matrix4f; arrays of one of these.

Differences from Java3D
-----------------------
* scenegraph.math has no int tuples: a Python ``tuple`` of 2, 3 or 4 ints stands for Java's
  Tuple2i / Tuple3i / Tuple4i (``getValueClass()`` then answers ``tuple``).
* An unsupported value class is ``TypeError`` (Java: ClassCastException); a None value or name is
  ``TypeError`` (Java: NullPointerException).
* ``getValue()`` returns a copy (Java returns its own wrapper's copy too).
"""

from __future__ import annotations

import copy

import numpy as np

from ..._naming import java_property, python_only
from ...core.clone import get_node_component
from ...core._accessors import integer
from ...core.scene_graph_object import NodeComponent, describe
from ...math import Matrix3f, Matrix4f, Tuple2f, Tuple3f, Tuple4f

__all__ = [
    "ShaderAttribute",
    "ShaderAttributeArray",
    "ShaderAttributeBinding",
    "ShaderAttributeObject",
    "ShaderAttributeSet",
    "ShaderAttributeValue",
]

# (class, GLSL type of the uniform, float32 components) in Java3D's classTable order (a Matrix4f is
# tested before Tuple4f: neither derives from the other here, but the order keeps Java's).
_KINDS = (
    (Tuple2f, "vec2"),
    (Tuple3f, "vec3"),
    (Tuple4f, "vec4"),
    (Matrix3f, "mat3"),
    (Matrix4f, "mat4"),
)


def _classify(obj, what: str, value):
    """``(value class, GLSL kind, flat values)`` of one attribute value, or TypeError."""
    if value is None:
        raise TypeError(f"{obj}: {what}: the value must not be None")
    if isinstance(value, bool):
        raise TypeError(f"{obj}: {what}: a bool is not a shader attribute value (use an int)")
    if isinstance(value, int):
        return int, "int", (int(np.int32(value)),)
    if isinstance(value, float):
        return float, "float", (float(np.float32(value)),)
    if isinstance(value, tuple) and 2 <= len(value) <= 4 and all(
        isinstance(v, int) and not isinstance(v, bool) for v in value
    ):
        return tuple, f"ivec{len(value)}", tuple(int(np.int32(v)) for v in value)
    for cls, kind in _KINDS:
        if isinstance(value, cls):
            flat = np.asarray(value, np.float32).ravel() if kind[:3] == "mat" else np.asarray(list(value), np.float32)
            return cls, kind, tuple(float(v) for v in flat)
    raise TypeError(
        f"{obj}: {what}: {type(value).__name__} is not a shader attribute value (int, float, Tuple2f/3f/4f, "
        "Matrix3f, Matrix4f, or a tuple of 2-4 ints)"
    )


def _copy(value):
    return value if isinstance(value, (int, float, tuple)) else copy.copy(value)


class ShaderAttribute(NodeComponent):
    """Java3D ``ShaderAttribute`` (abstract): a named uniform of a shader program.

    Raises ``TypeError`` for a name that is not a str (Java: NullPointerException for null).
    """

    def __init__(self, attr_name: str) -> None:
        if type(self) in (ShaderAttribute, ShaderAttributeObject):
            raise TypeError(f"{type(self).__name__} is abstract: construct a ShaderAttributeValue or ShaderAttributeArray")
        super().__init__()
        if not isinstance(attr_name, str):
            raise TypeError(f"{type(self).__name__}: the attribute name must be a str, got {type(attr_name).__name__}")
        self._attr_name = attr_name

    def get_attribute_name(self) -> str:
        """Java3D ``getAttributeName()``: the uniform's name (no capability needed)."""
        return self._attr_name

    attribute_name = java_property("get_attribute_name")

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._attr_name = original._attr_name


class ShaderAttributeObject(ShaderAttribute):
    """Java3D ``ShaderAttributeObject`` (abstract): an attribute with an explicit value.

    Capabilities ``ALLOW_VALUE_READ`` (0, set by default) and ``ALLOW_VALUE_WRITE`` (1).
    """

    ALLOW_VALUE_READ = 0
    ALLOW_VALUE_WRITE = 1
    _READ_CAPS = (ALLOW_VALUE_READ,)

    def get_value_class(self) -> type:
        """Java3D ``getValueClass()``: the base class of the value (int, float, Tuple3f, Matrix4f, ...)."""
        return self._value_class

    value_class = java_property("get_value_class")

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._value_class, self._kind = original._value_class, original._kind
        self._store_copy(original)


class ShaderAttributeValue(ShaderAttributeObject):
    """Java3D ``ShaderAttributeValue(attrName, value)``: a uniform set to one value (see the module doc)."""

    def __init__(self, attr_name: str, value) -> None:
        super().__init__(attr_name)
        self._value_class, self._kind, self._flat = _classify(type(self).__name__, "value", value)
        self._value = _copy(value)

    def _store_copy(self, original) -> None:
        self._value, self._flat = _copy(original._value), original._flat

    def get_value(self):
        """Java3D ``getValue()``: a copy of the value (needs ``ALLOW_VALUE_READ`` when live or compiled)."""
        self._check_cap(self.ALLOW_VALUE_READ, "getValue")
        return _copy(self._value)

    def set_value(self, value) -> None:
        """Java3D ``setValue(Object)``: a new value of the same class as the first.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_VALUE_WRITE`` is not set.
        TypeError
            If ``value`` is None or of another class than the attribute's (Java: ClassCastException).
        """
        self._check_cap(self.ALLOW_VALUE_WRITE, "setValue")
        cls, kind, flat = _classify(describe(self), "setValue", value)
        if kind != self._kind:
            raise TypeError(f"{describe(self)}: setValue: a {kind} value for a {self._kind} attribute")
        self._value, self._flat = _copy(value), flat
        self._changed()

    value = java_property("get_value", "set_value")

    @python_only
    def render_data(self) -> dict:
        """``name``, ``kind`` (GLSL type), ``count`` (1), ``values`` (flat, matrices row-major) and
        ``array`` (False)."""
        return {"name": self._attr_name, "kind": self._kind, "count": 1, "values": self._flat, "array": False}


class ShaderAttributeArray(ShaderAttributeObject):
    """Java3D ``ShaderAttributeArray(attrName, values)``: a uniform array set to a sequence of values, all
    of one class (see the module doc).

    Raises ``TypeError`` for an empty sequence, mixed classes, or an unsupported class.
    """

    def __init__(self, attr_name: str, values) -> None:
        super().__init__(attr_name)
        self._set_all(type(self).__name__, values)

    def _set_all(self, who: str, values) -> None:
        if values is None or isinstance(values, (str, bytes)):
            raise TypeError(f"{who}: the values must be a sequence")
        values = list(values)
        if not values:
            raise TypeError(f"{who}: an empty array has no value class")
        kinds = [_classify(who, f"values[{i}]", v) for i, v in enumerate(values)]
        if len({k[1] for k in kinds}) != 1:
            raise TypeError(f"{who}: the array's values are of different classes")
        self._value_class, self._kind = kinds[0][0], kinds[0][1]
        self._values = [_copy(v) for v in values]
        self._flats = [k[2] for k in kinds]

    def _store_copy(self, original) -> None:
        self._values = [_copy(v) for v in original._values]
        self._flats = list(original._flats)

    def get_value(self) -> list:
        """Java3D ``getValue()``: a list of copies of the values (``ALLOW_VALUE_READ`` when live)."""
        self._check_cap(self.ALLOW_VALUE_READ, "getValue")
        return [_copy(v) for v in self._values]

    def set_value(self, *args) -> None:
        """Java3D ``setValue(Object[])`` (all values; the length may change) / ``setValue(index, value)``.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_VALUE_WRITE`` is not set.
        TypeError
            For None, or a value of another class than the array's.
        IndexError
            For an index outside the array (Java: ArrayIndexOutOfBoundsException).
        """
        self._check_cap(self.ALLOW_VALUE_WRITE, "setValue")
        if len(args) == 1:
            kind = self._kind
            old = (self._value_class, self._kind, self._values, self._flats)
            self._set_all(describe(self), args[0])
            if self._kind != kind:
                self._value_class, self._kind, self._values, self._flats = old
                raise TypeError(f"{describe(self)}: setValue: {kind} values expected")
        elif len(args) == 2:
            index = integer(self, "setValue", args[0])
            if not 0 <= index < len(self._values):
                raise IndexError(f"{describe(self)}: setValue: index {index} is outside 0..{len(self._values) - 1}")
            _cls, kind, flat = _classify(describe(self), "setValue", args[1])
            if kind != self._kind:
                raise TypeError(f"{describe(self)}: setValue: a {kind} value for a {self._kind} array")
            self._values[index], self._flats[index] = _copy(args[1]), flat
        else:
            raise TypeError(f"{describe(self)}: setValue takes (values) or (index, value), got {len(args)} arguments")
        self._changed()

    def length(self) -> int:
        """Java3D ``length()``: the number of values (``ALLOW_VALUE_READ`` when live or compiled)."""
        self._check_cap(self.ALLOW_VALUE_READ, "length")
        return len(self._values)

    value = java_property("get_value", "set_value")

    @python_only
    def render_data(self) -> dict:
        """``name``, ``kind`` (GLSL element type), ``count``, ``values`` (all elements, flat) and ``array``
        (True)."""
        flat = tuple(v for element in self._flats for v in element)
        return {"name": self._attr_name, "kind": self._kind, "count": len(self._flats), "values": flat,
                "array": True}


class ShaderAttributeBinding(ShaderAttribute):
    """Java3D ``ShaderAttributeBinding(attrName, j3dAttrName)``: not supported, as in Java3D.

    Java3D's constructor stores the names and then throws UnsupportedOperationException
    ("ShaderAttributeBinding is not supported"); so does this one (``NotImplementedError``, Python's
    UnsupportedOperationException), after the same null check of the names (``TypeError``).
    """

    def __init__(self, attr_name: str, j3d_attr_name: str) -> None:
        super().__init__(attr_name)
        self._j3d_attr_name = j3d_attr_name
        raise NotImplementedError("ShaderAttributeBinding is not supported (Java3D throws UnsupportedOperationException)")

    def get_j3d_attribute_name(self) -> str:
        """Java3D ``getJ3DAttributeName()`` (unreachable: no instance can be made)."""
        return self._j3d_attr_name


class ShaderAttributeSet(NodeComponent):
    """Java3D ``ShaderAttributeSet()``: the uniform attributes of a ShaderAppearance, unique by name.

    Capabilities ``ALLOW_ATTRIBUTES_READ`` (0, set by default) for ``get`` / ``get_all`` / ``size``
    and ``ALLOW_ATTRIBUTES_WRITE`` (1) for ``put`` / ``remove`` / ``clear`` once live or compiled.
    The attributes go live with the set.  Python extras: ``len(set)``, ``name in set``.
    """

    ALLOW_ATTRIBUTES_READ = 0
    ALLOW_ATTRIBUTES_WRITE = 1
    _READ_CAPS = (ALLOW_ATTRIBUTES_READ,)

    def __init__(self) -> None:
        super().__init__()
        self._attrs: dict = {}

    def _live_refs(self):
        return tuple(self._attrs.values())

    def put(self, attr: ShaderAttribute) -> None:
        """Java3D ``put(ShaderAttribute)``: add ``attr``, replacing the attribute of the same name.

        Raises CapabilityNotSetException (live/compiled without ``ALLOW_ATTRIBUTES_WRITE``), TypeError
        if ``attr`` is not a ShaderAttribute (Java: NullPointerException for null).
        """
        if not isinstance(attr, ShaderAttribute):
            raise TypeError(f"{describe(self)}: put: expects a ShaderAttribute, got {type(attr).__name__}")
        self._check_cap(self.ALLOW_ATTRIBUTES_WRITE, "put")
        old = self._attrs.pop(attr._attr_name, None)
        self._attrs[attr._attr_name] = attr
        self._swap_ref(old, attr)
        self._changed()

    def get(self, attr_name: str):
        """Java3D ``get(String)``: the attribute named ``attr_name``, or None."""
        if not isinstance(attr_name, str):
            raise TypeError(f"{describe(self)}: get: the name must be a str, got {type(attr_name).__name__}")
        self._check_cap(self.ALLOW_ATTRIBUTES_READ, "get")
        return self._attrs.get(attr_name)

    def remove(self, attr) -> None:
        """Java3D ``remove(String)`` (the attribute of that name) / ``remove(ShaderAttribute)`` (that very
        attribute only, not another of the same name); nothing happens if it is not in the set."""
        if not isinstance(attr, (str, ShaderAttribute)):
            raise TypeError(f"{describe(self)}: remove: expects a name or a ShaderAttribute, got {type(attr).__name__}")
        self._check_cap(self.ALLOW_ATTRIBUTES_WRITE, "remove")
        name = attr if isinstance(attr, str) else attr._attr_name
        old = self._attrs.get(name)
        if old is None or (not isinstance(attr, str) and old is not attr):
            return
        del self._attrs[name]
        self._swap_ref(old, None)
        self._changed()

    def clear(self) -> None:
        """Java3D ``clear()``: remove every attribute."""
        self._check_cap(self.ALLOW_ATTRIBUTES_WRITE, "clear")
        old, self._attrs = self._attrs, {}
        for attr in old.values():
            self._swap_ref(attr, None)
        self._changed()

    def get_all(self) -> list:
        """Java3D ``getAll()``: a list of the attributes (a shallow copy), in the order they were put."""
        self._check_cap(self.ALLOW_ATTRIBUTES_READ, "getAll")
        return list(self._attrs.values())

    def size(self) -> int:
        """Java3D ``size()``: the number of attributes."""
        self._check_cap(self.ALLOW_ATTRIBUTES_READ, "size")
        return len(self._attrs)

    def __len__(self) -> int:
        return self.size()

    def __contains__(self, name) -> bool:
        return self.get(name) is not None

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._attrs = {n: get_node_component(a, force_duplicate) for n, a in original._attrs.items()}

    @python_only
    def render_data(self) -> tuple:
        """The attributes' values as drawn: a tuple of their ``render_data()`` dicts, read without checks,
        each with ``attribute``: the ShaderAttribute itself (for error reports)."""
        return tuple({**attr.render_data(), "attribute": attr} for attr in self._attrs.values())
