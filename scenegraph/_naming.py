"""Two spellings, one implementation: Java3D camelCase names beside snake_case.

Every public class of the package derives from :class:`JavaNames`.  A class
defines its methods once, in snake_case (``add_child``); ``__init_subclass__``
then gives it the Java3D twin (``addChild``) as a thin *dispatcher* that looks
the snake_case name up on the instance at call time, so a subclass that
overrides ``add_child`` is reached through ``addChild`` too.

The reverse also holds: a user subclass written the Java way, overriding
``processStimulus`` or ``initialize``, gets a snake_case dispatcher pointing at
its override, so the engine (which always calls the snake_case name) runs the
user's code whichever spelling they chose.  Such an override may call
``super().addChild(...)`` (Java's ``super.addChild``): a twin reached that way
runs the implementation it stands for instead of coming back to the override.
"""

from __future__ import annotations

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


def _dispatcher(target: str, spelling: str, implementation=None):
    def method(self, *args, **kwargs):
        bound = getattr(self, target)
        alias = getattr(getattr(bound, "__func__", None), "_alias_of", None)
        if implementation is not None and alias == spelling:
            # The instance's class overrides ``spelling`` itself (Java style) and this twin was
            # reached from that override, as ``super().spelling(...)``: run the implementation this
            # twin stands for, not the override again.
            return implementation(self, *args, **kwargs)
        return bound(*args, **kwargs)

    method.__name__ = spelling
    method.__qualname__ = spelling
    method.__doc__ = f"Same as :meth:`{target}` (the other spelling of one implementation)."
    method._alias_of = target
    return method


def java_property(getter: str, setter: str | None = None, doc: str | None = None) -> property:
    """A property that calls the named getter/setter on the instance (so overrides count)."""

    def fget(self):
        return getattr(self, getter)()

    fset = None
    if setter is not None:

        def fset(self, value):
            getattr(self, setter)(value)

    return property(fget, fset, doc=doc or f"Property over :meth:`{getter}`" + (f" / :meth:`{setter}`." if setter else "."))


def _is_public_function(value) -> bool:
    if isinstance(value, (staticmethod, classmethod)):
        return True
    return callable(value) and not isinstance(value, (type, property)) and not getattr(value, "_alias_of", None)


class JavaNames:
    """Mixin giving every snake_case method its Java3D twin, and back."""

    __slots__ = ()

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        own = dict(cls.__dict__)
        for name, value in own.items():
            if name.startswith("_") or not _is_public_function(value):
                continue
            if "_" in name and name.lower() == name:
                twin = camel_name(name)
                if twin != name and twin not in own:
                    if isinstance(value, (staticmethod, classmethod)):
                        setattr(cls, twin, value)  # no instance to dispatch on
                    else:
                        setattr(cls, twin, _dispatcher(name, twin, value))
            elif _CAMEL_RE.match(name):
                twin = snake_name(name)
                if twin not in own and hasattr(cls, twin) and not isinstance(value, (staticmethod, classmethod)):
                    # A subclass written the Java way overrides the camelCase name:
                    # route the snake_case name (which the engine calls) to it.
                    setattr(cls, twin, _dispatcher(name, twin, value))
