"""Primitive: the base of Java3D's Box, Cone, Cylinder and Sphere (``com.sun.j3d.utils.geometry.Primitive``).

A Primitive is a :class:`~scenegraph.nodes.group.Group` whose children are the
parts of the shape, one :class:`~scenegraph.nodes.leaf.Shape3D` per part
(``Box.FRONT`` ... ``Box.BOTTOM``, ``Cone.BODY``/``CAP``, ...).  It also holds
Java3D's static *geometry cache*: primitives built with identical parameters
share their GeometryArray objects, unless ``GEOMETRY_NOT_SHARED`` is given.

The cache key is Java's, character for character: the string
``kind + Float.toString(a) + Float.toString(b) + Float.toString(c) + d + e + flags``
(``Primitive.cacheGeometry``).  So, as in Java3D, a Cone's CAP and a Cylinder's
BOTTOM with the same radius, height, xdivision and flags are the *same*
geometry object (both are keyed ``BOTTOM_DISK, r, r, -h/2, xdiv, xdiv, flags``),
and ``Sphere(r, flags, 15)`` does not share with ``Sphere(r, flags, 16)``
although both are built with 16 divisions (the key holds the divisions as given).

Capability changes on a shared geometry affect every primitive using it, and
once one of them is live the shared geometry's capability bits are frozen.

Limits: a primitive whose divisions would give it more than
:attr:`Primitive.MAX_TRIANGLES` (2,000,000) triangles raises
IllegalArgumentException before building anything (Java3D builds it, at a few
seconds per million triangles here, and ``Sphere(1, flags, 10**6)`` would
never return).
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..._numbers import is_number
from ...exceptions import IllegalArgumentException
from ...components.appearance import Appearance, Material
from ...nodes.group import Group
from ...nodes.leaf import Shape3D
from ...nodes.node import Node
from ._geom_buffer import GeomBuffer

__all__ = ["Primitive"]

# Java's package-private kinds of cached geometry (Primitive.SPHERE ... CONE_DIVISIONS).
SPHERE, CYLINDER, CONE, BOX = 0x01, 0x02, 0x04, 0x08
TOP_DISK, BOTTOM_DISK, CONE_DIVISIONS = 0x10, 0x20, 0x40

# The static geometry cache: key string -> GeomBuffer (which holds the geometry and its counts).
_GEOMETRY_CACHE: dict[str, GeomBuffer] = {}


def f32(value: float) -> float:
    """``value`` rounded to float32, as a Java ``float`` parameter receives it."""
    return float(np.float32(value))


def java_float_string(value: float) -> str:
    """Java's ``Float.toString`` of a float32 value (``1.0``, ``0.4``, ``1.0E-4``, ``-0.0``).

    Digits are the shortest that identify the float32 (what Java prints for
    every value the primitives' cache sees in practice); decimal notation for
    magnitudes in [1e-3, 1e7), computerised scientific notation otherwise.
    """
    x = np.float32(value)
    f = float(x)
    if math.isnan(f):
        return "NaN"
    if math.isinf(f):
        return "Infinity" if f > 0 else "-Infinity"
    if f == 0.0:
        return "-0.0" if math.copysign(1.0, f) < 0 else "0.0"
    if 1e-3 <= abs(f) < 1e7:
        return np.format_float_positional(x, unique=True, trim="0")
    text = np.format_float_scientific(x, unique=True, trim="0", exp_digits=1)
    mantissa, exponent = text.split("e")
    return f"{mantissa}E{int(exponent)}"


def cache_key(kind: int, a: float, b: float, c: float, d: int, e: int, flags: int) -> str:
    """Java's geometry-cache key: ``kind + strfloat(a) + strfloat(b) + strfloat(c) + d + e + flags``."""
    return f"{kind}{java_float_string(a)}{java_float_string(b)}{java_float_string(c)}{d}{e}{flags}"


# -- argument checking shared by the subclasses -----------------------------------------------------
def bind_args(what: str, args: tuple, kwargs: dict, overloads, defaults: dict) -> dict:
    """Match Java's positional overloads (tuples of parameter names) and Python keywords.

    Overloads of the same length are told apart by the type of their arguments
    (only Sphere has two: ``(radius, primflags, appearance)`` and
    ``(radius, primflags, divisions)``); when none fits, the closest one is
    bound, so that its check names the bad argument (``Sphere(1, flags, 16.5)``
    is told that divisions must be an int, not that 16.5 is no Appearance).
    """
    fitting = [names for names in overloads if len(names) == len(args)]
    fitting.sort(key=lambda names: -_fit_score(names, args))  # stable: ties keep the listed order
    if not fitting:
        forms = ", ".join(f"{what}({', '.join(names)})" for names in overloads)
        raise TypeError(f"{what}() takes one of {forms}; got {len(args)} positional arguments")
    bound = dict(zip(fitting[0], args))
    for key, value in kwargs.items():
        if key not in defaults:
            raise TypeError(
                f"{what}() got an unexpected keyword argument {key!r}; expected one of {sorted(defaults)}"
            )
        if key in bound:
            raise TypeError(f"{what}() got multiple values for argument {key!r}")
        bound[key] = value
    return {**defaults, **bound}


_INT_PARAMS = {"primflags", "divisions", "xdivision", "ydivision", "num_tex_unit"}


def _is_int(value) -> bool:
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


def _fits(name: str, value) -> bool:
    if name == "appearance":
        return value is None or isinstance(value, Appearance)
    if name in _INT_PARAMS:
        return _is_int(value)
    return is_number(value)


def _fit_score(names, args) -> int:
    """2 per argument of the right type, 1 per number given where an int goes (``divisions=16.5``)."""
    near = lambda n, v: n in _INT_PARAMS and is_number(v)
    return sum(2 if _fits(n, v) else 1 if near(n, v) else 0 for n, v in zip(names, args))


def check_size(what: str, name: str, value, positive: bool = False) -> float:
    """A finite size ``>= 0`` (``> 0`` with ``positive``), rounded to float32 as Java's float parameter."""
    if not is_number(value):
        raise TypeError(f"{what}: {name} must be a number, got {type(value).__name__} {value!r}")
    value = f32(value)
    if not math.isfinite(value) or value < 0.0 or (positive and value == 0.0):
        rule = "> 0" if positive else ">= 0"
        raise IllegalArgumentException(f"{what}: {name} must be finite and {rule}, got {value!r}")
    return value


def check_int(what: str, name: str, value, minimum: int | None = None) -> int:
    """An int (``>= minimum`` when given)."""
    if not _is_int(value):
        raise TypeError(f"{what}: {name} must be an int, got {type(value).__name__} {value!r}")
    value = int(value)
    if minimum is not None and value < minimum:
        raise IllegalArgumentException(f"{what}: {name} must be >= {minimum}, got {value}")
    return value


def check_triangles(what: str, divisions: str, triangles: int) -> None:
    """IllegalArgumentException when ``triangles`` (what ``divisions`` would build) passes MAX_TRIANGLES."""
    if triangles > Primitive.MAX_TRIANGLES:
        raise IllegalArgumentException(
            f"{what}: {divisions} would make {triangles:,} triangles, more than "
            f"Primitive.MAX_TRIANGLES = {Primitive.MAX_TRIANGLES:,}"
        )


def check_appearance(what: str, appearance):
    if appearance is not None and not isinstance(appearance, Appearance):
        hint = ""
        if _is_int(appearance):
            hint = " (primflags go before the appearance: no Java overload ends with the flags)"
        raise TypeError(
            f"{what}: appearance must be an Appearance or None, got {type(appearance).__name__}{hint}"
        )
    return appearance


_BARE_GROUP_KEYS: frozenset | None = None


def _bare_group_keys() -> frozenset:
    """The attributes every Group has (what is not one of them is a primitive's own parameter)."""
    global _BARE_GROUP_KEYS
    if _BARE_GROUP_KEYS is None:
        _BARE_GROUP_KEYS = frozenset(Group().__dict__)
    return _BARE_GROUP_KEYS


class Primitive(Group):
    """Java3D ``Primitive`` (abstract): a Group of Shape3D parts with shared, cached geometry.

    Subclasses (:class:`Box`, :class:`Cone`, :class:`Cylinder`,
    :class:`Sphere`) build their parts in their constructors; this class holds
    the flags, the triangle and vertex counts, the part and appearance
    accessors and the static geometry cache.

    Flags (OR them into ``primflags``)
    ----------------------------------
    GENERATE_NORMALS (0x01)
        Give the geometry per-vertex normals (needed for lighting).
    GENERATE_TEXTURE_COORDS (0x02)
        Give it texture coordinates (one set, 2D).
    GENERATE_NORMALS_INWARD (0x04)
        Normals point inwards, and the triangles are wound the other way.
    GENERATE_TEXTURE_COORDS_Y_UP (0x08)
        Texture t runs the other way (``1 - t``), for Y-up images (Java3D 1.5.1).
        Without GENERATE_TEXTURE_COORDS it has no visible effect.
    GEOMETRY_NOT_SHARED (0x10)
        Build new geometry: neither take it from nor put it in the cache.
    ENABLE_GEOMETRY_PICKING (0x20)
        Parts get ALLOW_GEOMETRY_READ; newly built geometry gets ALLOW_INTERSECT,
        ALLOW_FORMAT_READ, ALLOW_COUNT_READ and ALLOW_COORDINATE_READ.  All of
        these are READ bits, which Java3D (since 1.4) sets by default anyway.
    ENABLE_APPEARANCE_MODIFY (0x40)
        Parts get ALLOW_APPEARANCE_READ and ALLOW_APPEARANCE_WRITE, so
        :meth:`set_appearance` still works once the primitive is live.

    Notes
    -----
    ``Primitive()`` sets ENABLE_PICK_REPORTING and ALLOW_CHILDREN_READ on the
    group, as Java3D does.  A primitive built with ``appearance=None`` gets
    Java3D's default appearance (:meth:`set_appearance` with no argument): a
    new Appearance whose Material has ambient (0.1, 0.1, 0.1), emissive black,
    diffuse (0.6, 0.6, 0.6), specular white, shininess 100 and lighting on,
    shared by all parts of that primitive.
    """

    MAX_TRIANGLES = 2_000_000
    """Most triangles a primitive may have: larger divisions raise IllegalArgumentException.

    The check counts every part (a Cylinder's body and both caps) and runs
    before anything is built.  At the limit a Sphere (divisions 2000) takes
    about 9 s and 330 MB to build, a 999 x 999 Cylinder about 5 s and 320 MB
    (one CPU core, CPython).  Not in Java3D, which builds whatever it is asked.
    """

    GENERATE_NORMALS = 0x01
    GENERATE_TEXTURE_COORDS = 0x02
    GENERATE_NORMALS_INWARD = 0x04
    GENERATE_TEXTURE_COORDS_Y_UP = 0x08
    GEOMETRY_NOT_SHARED = 0x10
    ENABLE_GEOMETRY_PICKING = 0x20
    ENABLE_APPEARANCE_MODIFY = 0x40

    #: Number of Shape3D parts (children) a subclass builds.
    _NUM_PARTS = 0
    #: Names of the parts, by id, for messages.
    _PART_NAMES: tuple[str, ...] = ()

    def __init__(self) -> None:
        if type(self) is Primitive:
            raise TypeError("Primitive is abstract: use Box, Cone, Cylinder or Sphere")
        super().__init__()
        self._flags = 0
        self._num_tris = 0
        self._num_verts = 0
        self.set_capability(Node.ENABLE_PICK_REPORTING)
        self.set_capability(Group.ALLOW_CHILDREN_READ)

    # -- building (used by the subclasses' constructors) ---------------------------------------
    def _part_geometry(self, kind, a, b, c, d, e, build, accumulate: bool = True):
        """The geometry of one part: from the cache, or ``build()`` a GeomBuffer (and cache it).

        Java adds the counts of a cached part but, in Box and Sphere, *assigns*
        the counts of a freshly built one (``accumulate=False``); both are kept.
        """
        key = cache_key(kind, a, b, c, d, e, self._flags)
        cached = _GEOMETRY_CACHE.get(key)
        if cached is not None:
            self._num_verts += cached.get_num_verts()
            self._num_tris += cached.get_num_tris()
            return cached.get_computed_geometry()
        gbuf = build()
        geometry = gbuf.get_geom(self._flags)
        if accumulate:
            self._num_verts += gbuf.get_num_verts()
            self._num_tris += gbuf.get_num_tris()
        else:
            self._num_verts = gbuf.get_num_verts()
            self._num_tris = gbuf.get_num_tris()
        if not self._flags & Primitive.GEOMETRY_NOT_SHARED:
            _GEOMETRY_CACHE[key] = gbuf
        return geometry

    def _new_part(self, geometry) -> Shape3D:
        """A Shape3D holding ``geometry``, with the capabilities the flags ask for."""
        shape = Shape3D(geometry)
        if self._flags & Primitive.ENABLE_APPEARANCE_MODIFY:
            shape.set_capability(Shape3D.ALLOW_APPEARANCE_READ)
            shape.set_capability(Shape3D.ALLOW_APPEARANCE_WRITE)
        if self._flags & Primitive.ENABLE_GEOMETRY_PICKING:
            shape.set_capability(Shape3D.ALLOW_GEOMETRY_READ)
        return shape

    def _finish(self, appearance) -> None:
        """Java's constructor tail: ``if (ap == null) setAppearance(); else setAppearance(ap);``."""
        if appearance is None:
            self.set_appearance()
        else:
            self.set_appearance(appearance)

    # -- cloneTree ---------------------------------------------------------------------------
    def clone_node(self, force_duplicate: bool = False) -> "Primitive":
        """Java3D ``cloneNode``: a new primitive of this kind (Box, Cone ...) with the same parameters.

        The copy builds no parts of its own: cloneTree adds the copies of this
        primitive's Shape3D parts as its children, so it draws the same (the
        parts share their geometry and appearance with the original's unless
        ``force_duplicate`` or ``duplicateOnCloneTree`` asks for copies), and
        ``get_shape(part_id)`` finds them.  The geometry cache is not touched.
        """
        cls = next(
            k
            for k in type(self).__mro__
            if k.__module__.startswith("scenegraph.utils.geometry") and k is not Primitive
        )
        node = cls.__new__(cls)
        Group.__init__(node)
        node.duplicate_node(self, force_duplicate)
        return node

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        # the primitive's own parameters (flags, counts, sizes, divisions): plain values
        bare = _bare_group_keys()
        for key, value in original.__dict__.items():
            if key not in bare:
                self.__dict__[key] = value

    # -- counts and flags --------------------------------------------------------------------
    def get_num_triangles(self) -> int:
        """Number of triangles in this primitive (Java ``getNumTriangles``).

        As in Java3D, a Box or Sphere whose geometry was *built* (not taken from
        the cache) reports the count of the last part built only: a fresh
        ``Box()`` says 2, a second ``Box()`` (cached faces) says 12.
        """
        return self._num_tris

    def set_num_triangles(self, num: int) -> None:
        """Deprecated in Java3D: has no effect (the count is fixed at construction)."""
        warnings.warn("setNumTriangles has no effect", DeprecationWarning, stacklevel=2)

    def get_num_vertices(self) -> int:
        """Number of vertices in this primitive (Java ``getNumVertices``; see :meth:`get_num_triangles`)."""
        return self._num_verts

    def set_num_vertices(self, num: int) -> None:
        """Deprecated in Java3D: has no effect (the count is fixed at construction)."""
        warnings.warn("setNumVertices has no effect", DeprecationWarning, stacklevel=2)

    def get_primitive_flags(self) -> int:
        """The ``primflags`` given to the constructor (Java ``getPrimitiveFlags``)."""
        return self._flags

    def set_primitive_flags(self, flags: int) -> None:
        """Deprecated in Java3D: has no effect (flags are set at construction)."""
        warnings.warn("setPrimitiveFlags has no effect", DeprecationWarning, stacklevel=2)

    # -- parts and appearance ------------------------------------------------------------------
    def _valid_part(self, part_id) -> bool:
        return _is_int(part_id) and 0 <= part_id < self._NUM_PARTS

    def get_shape(self, part_id: int) -> Shape3D | None:
        """The Shape3D of part ``part_id`` (Java ``getShape``); None for an unknown part id.

        Parameters
        ----------
        part_id : int
            One of the subclass's part constants (``Box.FRONT``, ``Cone.CAP``, ...).
        """
        if isinstance(part_id, bool) or not isinstance(part_id, (int, np.integer)):
            raise TypeError(f"{type(self).__name__}.getShape: partId must be an int, got {part_id!r}")
        if not self._valid_part(part_id):
            return None
        return self.get_child(int(part_id))

    def get_appearance(self, part_id: int | None = None):
        """The Appearance of a part (Java ``getAppearance(partId)``), or of part 0 without an argument.

        An unknown part id gives None, as in Java3D.
        """
        if part_id is None:
            return self.get_shape(0).get_appearance()
        shape = self.get_shape(part_id)
        return None if shape is None else shape.get_appearance()

    def set_appearance(self, *args) -> None:
        """Java's three ``setAppearance`` overloads.

        * ``set_appearance()`` -- a new default appearance (lit grey Material, see
          the class notes) on every part;
        * ``set_appearance(appearance)`` -- the same Appearance (or None) on every part;
        * ``set_appearance(part_id, appearance)`` -- one part only.

        Live parts need ALLOW_APPEARANCE_WRITE (``ENABLE_APPEARANCE_MODIFY``).
        """
        what = f"{type(self).__name__}.setAppearance"
        if not args:
            self.set_appearance(self._default_appearance())
            return
        if len(args) == 1:
            appearance = check_appearance(what, args[0])
            for part in range(self._NUM_PARTS):
                self.get_shape(part).set_appearance(appearance)
            return
        if len(args) == 2:
            part_id, appearance = args
            appearance = check_appearance(what, appearance)
            shape = self.get_shape(part_id)
            if shape is None:
                parts = ", ".join(f"{name}={i}" for i, name in enumerate(self._PART_NAMES))
                raise IllegalArgumentException(f"{what}: no part {part_id!r} (parts: {parts})")
            shape.set_appearance(appearance)
            return
        raise TypeError(f"{what} takes (), (appearance) or (partId, appearance); got {len(args)} arguments")

    @staticmethod
    def _default_appearance() -> Appearance:
        """Java3D's default primitive appearance (``Primitive.setAppearance()``)."""
        material = Material((0.1, 0.1, 0.1), (0.0, 0.0, 0.0), (0.6, 0.6, 0.6), (1.0, 1.0, 1.0), 100.0)
        material.set_lighting_enable(True)
        appearance = Appearance()
        appearance.set_material(material)
        return appearance

    # -- the geometry cache ------------------------------------------------------------------------
    @staticmethod
    def clear_geometry_cache() -> None:
        """Empty the shared geometry cache of every primitive type (Java3D 1.3.2).

        Existing primitives keep (and go on sharing) their geometry; primitives
        built afterwards get new geometry, shared among themselves.
        """
        _GEOMETRY_CACHE.clear()

    # -- Pythonic read-only properties -------------------------------------------------------------
    num_triangles = property(lambda self: self.get_num_triangles(), doc="Read-only: get_num_triangles().")
    num_vertices = property(lambda self: self.get_num_vertices(), doc="Read-only: get_num_vertices().")
    primitive_flags = property(
        lambda self: self.get_primitive_flags(), doc="Read-only: get_primitive_flags()."
    )


class RoundPrimitive(Primitive):
    """What Cone and Cylinder share: a radius, a height, and divisions around and along the axis.

    Subclasses set ``_radius``, ``_height`` (Java floats), ``_xdivisions`` and ``_ydivisions``.
    """

    def __init__(self, *args, **kwargs) -> None:
        if type(self) is RoundPrimitive:
            raise TypeError("RoundPrimitive is abstract: use Cone or Cylinder")
        super().__init__(*args, **kwargs)

    def get_radius(self) -> float:
        """The (base) radius, as Java's float (Java ``getRadius``, Java3D 1.2.1)."""
        return self._radius

    def get_height(self) -> float:
        """The height, as Java's float (Java ``getHeight``)."""
        return self._height

    def get_xdivisions(self) -> int:
        """Divisions around the axis (Java ``getXdivisions``)."""
        return self._xdivisions

    def get_ydivisions(self) -> int:
        """Divisions along the height (Java ``getYdivisions``)."""
        return self._ydivisions

    radius = property(lambda self: self.get_radius(), doc="Read-only: get_radius().")
    height = property(lambda self: self.get_height(), doc="Read-only: get_height().")
    xdivisions = property(lambda self: self.get_xdivisions(), doc="Read-only: get_xdivisions().")
    ydivisions = property(lambda self: self.get_ydivisions(), doc="Read-only: get_ydivisions().")
