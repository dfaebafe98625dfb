"""Two spellings, one implementation: Java3D camelCase names beside snake_case.

Every public class of the package derives from :class:`JavaNames`.  A class
defines its methods once, in snake_case (``add_child``); ``__init_subclass__``
then gives it the Java3D twin (``addChild``): a thin wrapper around that very
function, carrying its signature and docstring (``help()`` and
``inspect.signature`` show the real ones).

The reverse also holds: a user subclass written the Java way, overriding
``processStimulus`` or ``initialize``, gets a snake_case twin of its override,
so the engine (which always calls the snake_case name) runs the user's code
whichever spelling they chose.

Why this never recurses: each class that defines one spelling of a method gets
the other spelling beside it, in its own ``__dict__``, bound to the same
function.  So the first class of the MRO holding either spelling holds both,
and both reach the most-derived override of either spelling; a ``super()``
call in either spelling starts the lookup after that class, so it reaches the
next override up the MRO, for any mix of Java-style and Python-style
subclasses (Java's ``super.addChild``).

Properties get a docstring when they have none: the summary of their getter
and the Java3D getter/setter names (``getTransform()`` / ``setTransform()``).
"""

from __future__ import annotations

import functools
import inspect
import re

__all__ = ["JavaNames", "camel_name", "snake_name", "java_property"]

# snake_case names whose Java3D spelling is not the mechanical conversion.
_CAMEL_EXCEPTIONS = {
    "normalize_cp": "normalizeCP",
    # "3D" and "3Ds" (Java writes setCoordRef3d with a small d, so no general rule)
    "add_canvas3d": "addCanvas3D",
    "insert_canvas3d": "insertCanvas3D",
    "set_canvas3d": "setCanvas3D",
    "get_canvas3d": "getCanvas3D",
    "get_canvas3ds": "getCanvas3Ds",
    "remove_canvas3d": "removeCanvas3D",
    "remove_all_canvas3ds": "removeAllCanvas3Ds",
    "index_of_canvas3d": "indexOfCanvas3D",
    "num_canvas3ds": "numCanvas3Ds",
    "get_all_canvas3ds": "getAllCanvas3Ds",
    "get_screen3d": "getScreen3D",
    "set_minimum_lod": "setMinimumLOD",
    "get_minimum_lod": "getMinimumLOD",
    "set_maximum_lod": "setMaximumLOD",
    "get_maximum_lod": "getMaximumLOD",
    # picking: "VW" (virtual world)
    "get_point_coordinates_vw": "getPointCoordinatesVW",
    "get_primitive_coordinates_vw": "getPrimitiveCoordinatesVW",
    "get_closest_vertex_coordinates_vw": "getClosestVertexCoordinatesVW",
    # MediaContainer: "URL"
    "set_url": "setURL",
    "get_url": "getURL",
    "set_url_string": "setURLString",
    "get_url_string": "getURLString",
    "set_url_object": "setURLObject",
    "get_url_object": "getURLObject",
    # ShaderError: "Shape3D"
    "get_shape3d": "getShape3D",
    "set_shape3d": "setShape3D",
    # Text3D: "Font3D"
    "get_font3d": "getFont3D",
    "set_font3d": "setFont3D",
}
_SNAKE_EXCEPTIONS = {v: k for k, v in _CAMEL_EXCEPTIONS.items()}

_CAMEL_RE = re.compile(r"^[a-z][a-z0-9]*(?:[A-Z][a-z0-9]*)+$")


def camel_name(snake: str) -> str:
    """Java3D spelling of a snake_case method name (``rot_x`` -> ``rotX``)."""
    if snake in _CAMEL_EXCEPTIONS:
        return _CAMEL_EXCEPTIONS[snake]
    head, *rest = snake.split("_")
    return head + "".join(part[:1].upper() + part[1:] for part in rest)


def snake_name(camel: str) -> str:
    """snake_case spelling of a Java3D method name (``getLocalToVworld`` -> ``get_local_to_vworld``)."""
    if camel in _SNAKE_EXCEPTIONS:
        return _SNAKE_EXCEPTIONS[camel]
    return re.sub(r"(?<=[a-z0-9])([A-Z])", lambda m: "_" + m.group(1).lower(), camel)


def _twin(cls: type, implementation, spelling: str):
    """The ``spelling`` name of ``implementation`` (a function of ``cls``): same signature, same doc."""

    def method(self, *args, **kwargs):
        return implementation(self, *args, **kwargs)

    functools.update_wrapper(method, implementation)
    source = implementation.__name__
    kind = "snake_case" if spelling.lower() == spelling else "Java3D"
    method.__name__ = spelling
    method.__qualname__ = f"{cls.__qualname__}.{spelling}"
    body = inspect.getdoc(implementation)
    method.__doc__ = f"{kind} spelling of :meth:`{source}`." + (f"\n\n{body}" if body else "")
    method._alias_of = source
    return method


def java_property(getter: str, setter: str | None = None, doc: str | None = None) -> property:
    """A property that calls the named getter/setter on the instance (so overrides count).

    Without ``doc``, the owning :class:`JavaNames` class documents it from the getter's docstring and the
    Java3D names of the getter and setter.
    """

    def fget(self):
        return getattr(self, getter)()

    fget._getter, fget._setter, fget._generated_doc = getter, setter, doc is None
    fset = None
    if setter is not None:

        def fset(self, value):
            getattr(self, setter)(value)

    return property(fget, fset, doc=doc or _accessor_line(getter, setter))


def _accessor_line(getter: str, setter: str | None) -> str:
    names = f"``{camel_name(getter)}()``" + (f" / ``{camel_name(setter)}()``" if setter else "")
    methods = f":meth:`{getter}`" + (f" / :meth:`{setter}`" if setter else "")
    return f"Property over {methods} (Java3D {names})."


def _accessors(cls: type, name: str, prop: property) -> tuple[str | None, str | None]:
    """The snake_case getter and setter a property stands for, from java_property or its lambdas' calls."""
    if hasattr(prop.fget, "_getter"):
        return prop.fget._getter, prop.fget._setter

    def called(func, prefixes):
        names = getattr(getattr(func, "__code__", None), "co_names", ())
        wanted = [n for n in names if n.startswith(prefixes) and callable(getattr(cls, n, None))]
        candidates = [f"{p}{name}" for p in prefixes]
        return next((n for n in candidates if n in wanted), wanted[0] if wanted else None)

    getter = called(prop.fget, ("get_", "is_"))
    setter = called(prop.fset, ("set_",)) if prop.fset is not None else None
    return getter, setter


def _property_doc(cls: type, name: str, prop: property) -> str | None:
    """A docstring for an undocumented (or java_property-documented) property, or None to keep it."""
    if type(prop) is not property:
        return None
    if (prop.__doc__ or "").strip() and not getattr(prop.fget, "_generated_doc", False):
        return None
    getter, setter = _accessors(cls, name, prop)
    if getter is None:
        return None
    method = getattr(cls, getter)
    summary = (inspect.getdoc(getattr(method, "__wrapped__", method)) or "").split("\n\n")[0].strip()
    line = _accessor_line(getter, setter)
    return f"{summary}\n\n{line}" if summary else line


def python_only(func):
    """Mark a public method as scenegraph's own (not Java3D API): it gets no camelCase twin.

    Used for the render contract (``render_data``, ``render_arrays`` ...), which Java3D does not have.
    """
    func._python_only = True
    return func


def _is_public_function(value) -> bool:
    if isinstance(value, (staticmethod, classmethod)):
        return True
    return callable(value) and not isinstance(value, (type, property)) and not getattr(value, "_alias_of", None)


def _other_spelling(cls: type, name: str, own: dict) -> str | None:
    """The name the twin of ``name`` (defined by ``cls``) gets, or None when it gets none."""
    if getattr(own.get(name), "_python_only", False):
        return None
    if "_" in name and name.lower() == name:
        twin = camel_name(name)
        return twin if twin != name and twin not in own else None
    if _CAMEL_RE.match(name):
        # A subclass written the Java way overrides the camelCase name: the snake_case name (which the
        # engine calls) gets a twin when the class has that name already (user helpers stay as written).
        twin = snake_name(name)
        return twin if twin not in own and hasattr(cls, twin) else None
    return None


class JavaNames:
    """Mixin giving every snake_case method its Java3D twin, and back."""

    __slots__ = ()

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        own = dict(cls.__dict__)
        for name, value in own.items():
            if name.startswith("_"):
                continue
            if isinstance(value, property):
                doc = _property_doc(cls, name, value)
                if doc is not None:
                    setattr(cls, name, property(value.fget, value.fset, value.fdel, doc))
                continue
            if not _is_public_function(value):
                continue
            twin = _other_spelling(cls, name, own)
            if twin is None:
                continue
            if isinstance(value, (staticmethod, classmethod)) or not inspect.isfunction(value):
                setattr(cls, twin, value)  # no instance to dispatch on, or a callable object: share it
            else:
                setattr(cls, twin, _twin(cls, value, twin))
