"""Builders of Java3D's guarded getter/setter pairs, and the coercions their setters apply.

A node component such as ``Material`` or ``TextureAttributes`` has dozens of Java3D accessor pairs
(``getShininess``/``setShininess`` ...) that all do the same thing: check the capability bit, coerce
the value the way Java's parameter type would, store it, bump the revision.  :func:`accessors`
builds such a pair (with a numpydoc docstring naming the Java3D method and the capability bit);
:func:`fixed_accessors` builds the variant whose setter Java3D allows only before the object is
live or compiled (``Texture.setBoundaryModeS`` ...); :func:`reference_accessors` the pair over a
reference to another component (``Appearance.setMaterial`` ...); :func:`init_from` implements
Java's overloaded constructors on top of the setters.

A coercion is a callable ``coerce(obj, java_method_name, value) -> stored value`` carrying two
attributes used by the docstrings: ``kind`` (``"float"``, ``"int"``, ``"bool"``) and, optionally,
``doc`` (the rule, such as ``"one of POINT, LINE, FILL"``).
"""

from __future__ import annotations

import numbers
import operator

import numpy as np

from .._naming import camel_name
from .._validate import finite_float
from ..exceptions import IllegalArgumentException, RestrictedAccessException
from ._describe import describe

__all__ = [
    "accessors",
    "boolean",
    "check_not_live",
    "choice",
    "choice_of",
    "clamped",
    "fixed_accessors",
    "init_from",
    "int32",
    "integer",
    "jfloat",
    "named",
    "raises_doc",
    "real",
    "reference_accessors",
    "type_error",
]


# -- coercions: (obj, java method name, value) -> stored value ---------------------------------


def type_error(obj, what, expected, value) -> TypeError:
    """The TypeError of a setter ``what`` of ``obj`` given ``value`` where ``expected`` was due."""
    return TypeError(f"{describe(obj)}: {what} expects {expected}, got {type(value).__name__} {value!r}")


def real(obj, what, value) -> float:
    """A Java ``double`` parameter: any real number but a bool, as a Python float."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise type_error(obj, what, "a float", value)
    return float(value)


def jfloat(obj, what, value) -> float:
    """A Java ``float`` parameter: rounded to float32, finite (else IllegalArgumentException)."""
    return finite_float(real(obj, what, value), f"{describe(obj)}: {what}")


def integer(obj, what, value) -> int:
    """A Java ``int`` parameter: anything with ``__index__`` but a bool."""
    if isinstance(value, (bool, np.bool_)):
        raise type_error(obj, what, "an int", value)
    try:
        return operator.index(value)
    except TypeError:
        raise type_error(obj, what, "an int", value) from None


def int32(obj, what, value) -> int:
    """An int wrapped to Java's 32-bit ``int`` (so ``0xFFFFFFFF`` is ``~0 == -1``)."""
    return (integer(obj, what, value) + 2**31) % 2**32 - 2**31


def boolean(obj, what, value) -> bool:
    """A Java ``boolean`` parameter: a bool or an integer (numpy ones included)."""
    if isinstance(value, (bool, np.bool_, numbers.Integral)):
        return bool(value)
    raise type_error(obj, what, "a bool", value)


real.kind, jfloat.kind, integer.kind, int32.kind, boolean.kind = "float", "float", "int", "int", "bool"


def choice(*names: str):
    """Coercion to an int that must equal one of the named class constants."""

    def coerce(obj, what, value):
        value = integer(obj, what, value)
        allowed = {getattr(obj, name): name for name in names}
        if value not in allowed:
            listed = ", ".join(f"{n}={v}" for v, n in allowed.items())
            raise IllegalArgumentException(f"{describe(obj)}: {what}({value}): must be one of {listed}")
        return value

    coerce.kind = "int"
    coerce.doc = "one of " + ", ".join(names)
    return coerce


def choice_of(attr: str, doc: str):
    """Like :func:`choice`, but reading the allowed constant names from ``type(obj).<attr>`` at call time."""

    def coerce(obj, what, value):
        return choice(*getattr(obj, attr))(obj, what, value)

    coerce.kind = "int"
    coerce.doc = doc
    return coerce


def clamped(lo, hi, base=jfloat):
    """Coercion that clamps into [lo, hi] with Java's comparisons, ``v < lo ? lo : v > hi ? hi : v``.

    With the default ``base`` the value is a float32 (Java's float) and so are
    the bounds, so the comparison is Java's float comparison
    (``MaterialRetained.initShininess``); NaN is refused by ``base``.
    """

    low, high = (float(np.float32(lo)), float(np.float32(hi))) if base.kind == "float" else (lo, hi)

    def coerce(obj, what, value):
        value = base(obj, what, value)
        if value < low:
            return low
        return high if value > high else value

    coerce.kind = base.kind
    coerce.doc = f"clamped to [{lo}, {hi}]"
    return coerce


# -- accessor builders ---------------------------------------------------------------------------


def named(fn, name: str, doc: str):
    """Give a built accessor its Python name (``JavaNames`` adds the camelCase twin) and docstring."""
    fn.__name__ = fn.__qualname__ = name
    fn.__doc__ = doc
    return fn


def raises_doc(cap: str, extra: str = "") -> str:
    """The numpydoc ``Raises`` section of an accessor guarded by capability ``cap``."""
    text = f"\n\nRaises\n------\nCapabilityNotSetException\n    If live or compiled and ``{cap}`` is not set."
    return text + (f"\nIllegalArgumentException\n    {extra}" if extra else "")


def check_not_live(obj, what: str) -> None:
    """Java3D's ``checkForLiveOrCompiled``: RestrictedAccessException once live or compiled."""
    if obj._live_count or obj._compiled:
        state = "live" if obj._live_count else "compiled"
        raise RestrictedAccessException(
            f"{describe(obj)}: {what} is not allowed on a {state} {type(obj).__name__}; Java3D allows it "
            "only before the object is made live or compiled (no capability bit permits it)"
        )


_FIXED_RAISES = (
    "\n\nRaises\n------\nRestrictedAccessException\n    If the object is live or compiled (Java3D has "
    "no capability bit for this)."
)


def _build(stem: str, read: str, coerce, doc: str, guard_write, write_raises: str):
    """The getter/setter pair both builders share; ``guard_write(obj, java_name)`` guards the setter."""
    attr = "_" + stem
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)
    kind, rule = coerce.kind, getattr(coerce, "doc", "")

    def getter(self):
        self._check_cap(getattr(self, read), jget)
        return getattr(self, attr)

    def setter(self, value):
        guard_write(self, jset)
        setattr(self, attr, coerce(self, jset, value))
        self._changed()

    getter = named(
        getter, "get_" + stem, f"Java3D ``{jget}()``: {doc}.\n\nReturns\n-------\n{kind}" + raises_doc(read)
    )
    setter = named(
        setter,
        "set_" + stem,
        f"Java3D ``{jset}()``: set {doc}.\n\nParameters\n----------\nvalue : {kind}\n    "
        + (rule[:1].upper() + rule[1:] + "." if rule else "The new value.")
        + write_raises,
    )
    return getter, setter


def accessors(stem: str, cap: str, coerce, doc: str):
    """A guarded ``get_<stem>``/``set_<stem>`` pair over ``self._<stem>``.

    ``cap`` names the capability: the pair checks ``ALLOW_<cap>_READ`` / ``_WRITE``.
    """
    read, write = f"ALLOW_{cap}_READ", f"ALLOW_{cap}_WRITE"
    bad = "If the value is not one of these." if getattr(coerce, "doc", "").startswith("one of") else ""

    def guard(obj, what):
        obj._check_cap(getattr(obj, write), what)

    return _build(stem, read, coerce, doc, guard, raises_doc(write, bad))


def fixed_accessors(stem: str, cap: str, coerce, doc: str):
    """A getter guarded by ``ALLOW_<cap>_READ`` and a setter allowed only before live/compiled."""
    bad = getattr(coerce, "doc", "").startswith("one of")
    extra = "\nIllegalArgumentException\n    If the value is not one of these." if bad else ""
    return _build(stem, f"ALLOW_{cap}_READ", coerce, doc, check_not_live, _FIXED_RAISES + extra)


def reference_accessors(stem: str, read: str, write: str, store, getter_doc: str, setter_doc: str):
    """A guarded pair over a reference to another node component (an Appearance's Material ...).

    ``get_<stem>()`` checks the capability ``read`` (a class attribute name) and
    returns ``self._<stem>``; ``set_<stem>(component)`` checks ``write``, then
    ``store(self, component, java_name)`` validates and stores (taking the new
    component live), then the revision is bumped.
    """
    attr = "_" + stem
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)

    def getter(self):
        self._check_cap(getattr(self, read), jget)
        return getattr(self, attr)

    def setter(self, component):
        self._check_cap(getattr(self, write), jset)
        store(self, component, jset)
        self._changed()

    return named(getter, "get_" + stem, getter_doc), named(setter, "set_" + stem, setter_doc)


def init_from(obj, params: tuple[str, ...], counts: tuple[int, ...], args, kwargs) -> None:
    """Java's overloaded constructors: positional ``args`` (a count in ``counts``) or keywords."""
    cls = type(obj).__name__
    if len(args) not in counts:
        raise TypeError(
            f"{cls}() takes {' or '.join(map(str, counts))} positional arguments, got {len(args)}"
        )
    values = dict(zip(params, args))
    for key, value in kwargs.items():
        if key not in params:
            raise TypeError(f"{cls}() got an unexpected keyword argument {key!r}; expected one of {params}")
        if key in values:
            raise TypeError(f"{cls}() got multiple values for argument {key!r}")
        values[key] = value
    for key in params:
        if key in values:
            getattr(obj, "set_" + key)(values[key])
