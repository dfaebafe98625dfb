"""Java3D ``Appearance``: the bundle of component references a Shape3D is drawn with."""

from __future__ import annotations

from ..._naming import camel_name, java_property, python_only
from ...exceptions import IllegalStateException
from ...core._accessors import init_from, integer, raises_doc, reference_accessors
from ...core.clone import get_node_component
from ...core.scene_graph_object import NodeComponent, describe
from ..texture import TexCoordGeneration, Texture, TextureAttributes, TextureUnitState
from .coloring_attributes import ColoringAttributes
from .line_attributes import LineAttributes
from .material import Material
from .pbr_material import PBRMaterial
from .point_attributes import PointAttributes
from .polygon_attributes import PolygonAttributes
from .rendering_attributes import RenderingAttributes
from .transparency_attributes import TransparencyAttributes

__all__ = ["Appearance"]


def _slot(stem: str, cap: str, kind: type, check=None):
    """A guarded ``get_<stem>``/``set_<stem>`` pair for one component reference of an Appearance.

    ``kind`` is the component class.  ``check``, if given, is called as
    ``check(self, component, java_name)`` before a store.
    """
    attr, read, write = "_" + stem, f"ALLOW_{cap}_READ", f"ALLOW_{cap}_WRITE"
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)
    label = kind.__name__

    def store(self, component, what):
        if component is not None and not isinstance(component, kind):
            raise TypeError(
                f"{describe(self)}: {stem} must be a {label} or None, got {type(component).__name__}"
            )
        if check is not None:
            check(self, component, what)
        old = getattr(self, attr)
        setattr(self, attr, component)
        self._swap_ref(old, component)

    return reference_accessors(
        stem,
        read,
        write,
        store,
        f"Java3D ``{jget}()``: the {label}, or None (defaults apply).\n\nReturns\n-------\n{label} or None"
        + raises_doc(read),
        f"Java3D ``{jset}()``: set the {label}; None means the defaults.\n\nA live Appearance takes the "
        f"new component live and lets the old one go.\n\nParameters\n----------\ncomponent : {label} or None"
        + raises_doc(write)
        + f"\nTypeError\n    If ``component`` is not a {label}."
        + (f"\n{check.__doc__}" if check is not None and check.__doc__ else ""),
    )


class Appearance(NodeComponent):
    """Java3D ``Appearance``: the bundle of rendering state a Shape3D is drawn with.

    Every component reference starts as None, which means that component's
    defaults.  Components are shared by reference: one Material may serve many
    Appearances, and it is live while any live Appearance uses it.
    ``Appearance(material=..., polygon_attributes=..., ...)`` sets slots by keyword.

    Texturing uses either the single-unit slots ``texture`` (a Texture2D),
    ``texture_attributes`` and ``tex_coord_generation``, or the multi-texture
    array ``texture_unit_state`` (a list of TextureUnitState, None entries
    disabling a unit): ``set_texture_unit_state(array)``,
    ``set_texture_unit_state(index, unit)``, ``get_texture_unit_state()`` (a
    shallow copy, or None), ``get_texture_unit_state(index)`` and
    ``get_texture_unit_count()`` (0 without an array).  Every texture component
    goes live (and is compiled) with the Appearance and obeys its own bits; the
    Appearance guards each slot with ALLOW_TEXTURE_*, ALLOW_TEXGEN_*,
    ALLOW_TEXTURE_ATTRIBUTES_* and ALLOW_TEXTURE_UNIT_STATE_*.  A texture with
    no TextureAttributes is drawn in REPLACE mode (Java3D's
    ``JoglPipeline.resetTextureAttributes`` sets ``GL_REPLACE``).

    Differences from Java3D
    -----------------------
    Java3D documents, but does not enforce, that the single-unit slots and the
    unit-state array are not used together; here setting a non-null
    texture/texture_attributes/tex_coord_generation while an array is set, or a
    non-null array while any of those is set, raises IllegalStateException.
    ``set_texture_unit_state(index, unit)`` / ``get_texture_unit_state(index)``
    without an array, or with an index outside it, raise IndexError (Java's
    NullPointerException / ArrayIndexOutOfBoundsException).

    Beyond Java3D, ``pbr_material`` (``set_pbr_material`` / ``get_pbr_material``, guarded by
    ``ALLOW_PBR_MATERIAL_READ`` (22) / ``ALLOW_PBR_MATERIAL_WRITE`` (23)) holds a
    :class:`~scenegraph.PBRMaterial` (a glTF metallic-roughness material, set by model loaders): a
    shape with one is drawn with a physically based shader, and the Material, texture and
    transparency slots are not used.
    """

    ALLOW_MATERIAL_READ = 0
    ALLOW_MATERIAL_WRITE = 1
    ALLOW_TEXTURE_READ = 2
    ALLOW_TEXTURE_WRITE = 3
    ALLOW_TEXGEN_READ = 4
    ALLOW_TEXGEN_WRITE = 5
    ALLOW_TEXTURE_ATTRIBUTES_READ = 6
    ALLOW_TEXTURE_ATTRIBUTES_WRITE = 7
    ALLOW_COLORING_ATTRIBUTES_READ = 8
    ALLOW_COLORING_ATTRIBUTES_WRITE = 9
    ALLOW_TRANSPARENCY_ATTRIBUTES_READ = 10
    ALLOW_TRANSPARENCY_ATTRIBUTES_WRITE = 11
    ALLOW_RENDERING_ATTRIBUTES_READ = 12
    ALLOW_RENDERING_ATTRIBUTES_WRITE = 13
    ALLOW_POLYGON_ATTRIBUTES_READ = 14
    ALLOW_POLYGON_ATTRIBUTES_WRITE = 15
    ALLOW_LINE_ATTRIBUTES_READ = 16
    ALLOW_LINE_ATTRIBUTES_WRITE = 17
    ALLOW_POINT_ATTRIBUTES_READ = 18
    ALLOW_POINT_ATTRIBUTES_WRITE = 19
    ALLOW_TEXTURE_UNIT_STATE_READ = 20
    ALLOW_TEXTURE_UNIT_STATE_WRITE = 21
    ALLOW_PBR_MATERIAL_READ = 22
    ALLOW_PBR_MATERIAL_WRITE = 23
    _READ_CAPS = tuple(range(0, 24, 2))

    #: The component slots, in the order ``_live_refs`` reports them (then the texture unit states).
    _SLOTS = (
        "material", "coloring_attributes", "transparency_attributes", "rendering_attributes",
        "polygon_attributes", "line_attributes", "point_attributes",
        "texture", "texture_attributes", "tex_coord_generation", "pbr_material",
    )  # fmt: skip
    _TEXTURE_SLOTS = ("texture", "texture_attributes", "tex_coord_generation")

    def __init__(self, **components) -> None:
        super().__init__()
        for stem in self._SLOTS:
            setattr(self, "_" + stem, None)
        self._texture_unit_state = None  # None or a tuple of TextureUnitState/None
        init_from(self, self._SLOTS + ("texture_unit_state",), (0,), (), components)

    def _live_refs(self):
        return tuple(getattr(self, "_" + stem) for stem in self._SLOTS) + (self._texture_unit_state or ())

    # -- cloneTree ------------------------------------------------------------
    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """Each component (and texture unit state) is shared or copied by the cloneTree rules."""
        super()._duplicate_attributes(original, force_duplicate)
        for stem in self._SLOTS:
            setattr(self, "_" + stem, get_node_component(getattr(original, "_" + stem), force_duplicate))
        units = original._texture_unit_state
        if units is not None:
            self._texture_unit_state = tuple(get_node_component(u, force_duplicate) for u in units)

    def _duplicate_child(self) -> bool:
        """Copied when its own flag is set, or any component's (Java3D forgets two: see docs/core.md)."""
        if self._duplicate_on_clone_tree:
            return True
        parts = [getattr(self, "_" + stem) for stem in self._SLOTS] + list(self._texture_unit_state or ())
        return any(part is not None and part._duplicate_child() for part in parts)

    def _no_unit_array(self, component, what) -> None:
        """IllegalStateException
    If ``component`` is not None and the Appearance uses a texture unit state array."""
        if component is not None and self._texture_unit_state is not None:
            raise IllegalStateException(
                f"{describe(self)}: {what}: this Appearance uses a texture unit state array; set the "
                "texture, texture attributes and texture coordinate generation in its TextureUnitStates "
                "instead (or setTextureUnitState(None) first)"
            )

    get_material, set_material = _slot("material", "MATERIAL", Material)
    get_coloring_attributes, set_coloring_attributes = _slot(
        "coloring_attributes", "COLORING_ATTRIBUTES", ColoringAttributes
    )
    get_transparency_attributes, set_transparency_attributes = _slot(
        "transparency_attributes", "TRANSPARENCY_ATTRIBUTES", TransparencyAttributes
    )
    get_rendering_attributes, set_rendering_attributes = _slot(
        "rendering_attributes", "RENDERING_ATTRIBUTES", RenderingAttributes
    )
    get_polygon_attributes, set_polygon_attributes = _slot(
        "polygon_attributes", "POLYGON_ATTRIBUTES", PolygonAttributes
    )
    get_line_attributes, set_line_attributes = _slot("line_attributes", "LINE_ATTRIBUTES", LineAttributes)
    get_point_attributes, set_point_attributes = _slot(
        "point_attributes", "POINT_ATTRIBUTES", PointAttributes
    )

    get_pbr_material, set_pbr_material = _slot("pbr_material", "PBR_MATERIAL", PBRMaterial)

    get_texture, set_texture = _slot("texture", "TEXTURE", Texture, _no_unit_array)
    get_texture_attributes, set_texture_attributes = _slot(
        "texture_attributes", "TEXTURE_ATTRIBUTES", TextureAttributes, _no_unit_array
    )
    get_tex_coord_generation, set_tex_coord_generation = _slot(
        "tex_coord_generation", "TEXGEN", TexCoordGeneration, _no_unit_array
    )

    def set_texture_unit_state(self, *args) -> None:
        """Java3D ``setTextureUnitState(TextureUnitState[])`` / ``(int index, TextureUnitState)``.

        ``set_texture_unit_state(array)`` stores a shallow copy of the array (None
        or an empty array turns multi-texturing off; a None entry disables that
        unit).  ``set_texture_unit_state(index, unit)`` replaces one entry.  A live
        Appearance takes the new unit states live and lets the old ones go.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_TEXTURE_UNIT_STATE_WRITE`` is not set.
        IllegalStateException
            If a non-null array is set while the texture, texture attributes or
            texture coordinate generation slot is in use.
        IndexError
            For the index form without an array, or with an index outside it.
        TypeError
            If an entry is not a TextureUnitState or None.
        """
        what = "setTextureUnitState"
        self._check_cap(self.ALLOW_TEXTURE_UNIT_STATE_WRITE, what)

        def checked(unit):
            if unit is not None and not isinstance(unit, TextureUnitState):
                raise TypeError(
                    f"{describe(self)}: {what}: expects TextureUnitState objects or None, "
                    f"got {type(unit).__name__}"
                )
            return unit

        old = self._texture_unit_state or ()
        if len(args) == 1:
            array = args[0]
            if array is not None:
                array = tuple(checked(u) for u in array)
                used = [stem for stem in self._TEXTURE_SLOTS if getattr(self, "_" + stem) is not None]
                if used:
                    raise IllegalStateException(
                        f"{describe(self)}: {what}: the Appearance already has {', '.join(used)} set; use "
                        "either those single-unit slots or a texture unit state array, not both"
                    )
            self._texture_unit_state = array
            for unit in array or ():
                self._swap_ref(None, unit)
            for unit in old:
                self._swap_ref(unit, None)
        elif len(args) == 2:
            index, unit = integer(self, what, args[0]), checked(args[1])
            if self._texture_unit_state is None:
                raise IndexError(
                    f"{describe(self)}: {what}({index}, ...): there is no texture unit state array; "
                    "call setTextureUnitState(TextureUnitState[]) first"
                )
            if not 0 <= index < len(old):
                raise IndexError(f"{describe(self)}: {what}: index {index} is outside 0..{len(old) - 1}")
            units = list(old)
            previous, units[index] = units[index], unit
            self._texture_unit_state = tuple(units)
            self._swap_ref(previous, unit)
        else:
            raise TypeError(
                f"{describe(self)}: {what} takes (array) or (index, unit), got {len(args)} arguments"
            )
        self._changed()

    def get_texture_unit_state(self, index=None):
        """Java3D ``getTextureUnitState()`` (a list copy, or None) / ``getTextureUnitState(index)``.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_TEXTURE_UNIT_STATE_READ`` is not set.
        IndexError
            For an index without an array or outside it.
        """
        what = "getTextureUnitState"
        self._check_cap(self.ALLOW_TEXTURE_UNIT_STATE_READ, what)
        units = self._texture_unit_state
        if index is None:
            return None if units is None else list(units)
        index = integer(self, what, index)
        if units is None or not 0 <= index < len(units):
            size = "no array" if units is None else f"indices 0..{len(units) - 1}"
            raise IndexError(f"{describe(self)}: {what}({index}): out of range ({size})")
        return units[index]

    def get_texture_unit_count(self) -> int:
        """Java3D ``getTextureUnitCount()``: the length of the unit state array (0 without one).

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_TEXTURE_UNIT_STATE_READ`` is not set.
        """
        self._check_cap(self.ALLOW_TEXTURE_UNIT_STATE_READ, "getTextureUnitCount")
        return 0 if self._texture_unit_state is None else len(self._texture_unit_state)

    material = java_property("get_material", "set_material")
    pbr_material = java_property("get_pbr_material", "set_pbr_material")
    texture = java_property("get_texture", "set_texture")
    texture_attributes = java_property("get_texture_attributes", "set_texture_attributes")
    tex_coord_generation = java_property("get_tex_coord_generation", "set_tex_coord_generation")
    texture_unit_state = java_property("get_texture_unit_state", "set_texture_unit_state")
    coloring_attributes = java_property("get_coloring_attributes", "set_coloring_attributes")
    transparency_attributes = java_property("get_transparency_attributes", "set_transparency_attributes")
    rendering_attributes = java_property("get_rendering_attributes", "set_rendering_attributes")
    polygon_attributes = java_property("get_polygon_attributes", "set_polygon_attributes")
    line_attributes = java_property("get_line_attributes", "set_line_attributes")
    point_attributes = java_property("get_point_attributes", "set_point_attributes")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``AppearanceRetained`` state, for the renderer.

        The components as drawn, read without capability checks: one entry per slot of ``_SLOTS`` (the
        component or None; ``pbr_material`` is the PBRMaterial or None) and ``texture_unit_state``
        (None or a tuple of TextureUnitState / None).
        """
        data = {stem: getattr(self, "_" + stem) for stem in self._SLOTS}
        data["texture_unit_state"] = self._texture_unit_state
        return data
