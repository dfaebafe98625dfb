"""Java3D ``TextureUnitState``: the texture, attributes and coordinate generation of one texture unit."""

from __future__ import annotations

from ..._naming import camel_name, java_property, python_only
from ...core._accessors import init_from, raises_doc, reference_accessors
from ...core.clone import get_node_component
from ...core.scene_graph_object import NodeComponent, describe
from .tex_coord_generation import TexCoordGeneration
from .texture import Texture
from .texture_attributes import TextureAttributes

__all__ = ["TextureUnitState"]


def _unit_slot(stem: str, kind: type):
    """A get/set pair for one component of a TextureUnitState (guarded by ALLOW_STATE_READ/WRITE)."""
    jget, jset = camel_name("get_" + stem), camel_name("set_" + stem)
    label = kind.__name__

    def store(self, component, what):
        self._put(stem, component, what)

    return reference_accessors(
        stem,
        "ALLOW_STATE_READ",
        "ALLOW_STATE_WRITE",
        store,
        f"Java3D ``{jget}()``: the {label}, or None." + raises_doc("ALLOW_STATE_READ"),
        f"Java3D ``{jset}({label})``: set the {label} (None disables it / means defaults).\n\nA live "
        "TextureUnitState takes the new component live." + raises_doc("ALLOW_STATE_WRITE")
        + f"\nTypeError\n    If ``component`` is not a {label}.",
    )


class TextureUnitState(NodeComponent):
    """Java3D ``TextureUnitState``: the texture, its attributes and its coordinate generation of one unit.

    ``TextureUnitState()`` holds three None references;
    ``TextureUnitState(texture, texture_attributes, tex_coord_generation)`` as in
    Java3D.  Every accessor (and ``set``) is guarded by ``ALLOW_STATE_READ`` (0) /
    ``ALLOW_STATE_WRITE`` (1).  The components go live with the unit state.
    """

    ALLOW_STATE_READ = 0
    ALLOW_STATE_WRITE = 1
    _READ_CAPS = (ALLOW_STATE_READ,)
    _KINDS = {
        "texture": Texture,
        "texture_attributes": TextureAttributes,
        "tex_coord_generation": TexCoordGeneration,
    }

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._texture = None
        self._texture_attributes = None
        self._tex_coord_generation = None
        init_from(self, tuple(self._KINDS), (0, 3), args, kwargs)

    def _live_refs(self):
        return (self._texture, self._texture_attributes, self._tex_coord_generation)

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        """The texture, attributes and coordinate generation are shared or copied by the cloneTree rules."""
        super()._duplicate_attributes(original, force_duplicate)
        for stem in self._KINDS:
            setattr(self, "_" + stem, get_node_component(getattr(original, "_" + stem), force_duplicate))

    def _duplicate_child(self) -> bool:
        return self._duplicate_on_clone_tree or any(
            part is not None and part._duplicate_child() for part in self._live_refs()
        )

    def _put(self, stem: str, component, what: str) -> None:
        kind = self._KINDS[stem]
        if component is not None and not isinstance(component, kind):
            raise TypeError(
                f"{describe(self)}: {what}: expects a {kind.__name__} or None, got {type(component).__name__}"
            )
        old = getattr(self, "_" + stem)
        setattr(self, "_" + stem, component)
        self._swap_ref(old, component)

    def set(self, texture, texture_attributes, tex_coord_generation) -> None:
        """Java3D ``set(texture, textureAttributes, texCoordGeneration)``: all three at once.

        Raises CapabilityNotSetException if live or compiled and
        ``ALLOW_STATE_WRITE`` is not set; TypeError for a wrong component type.
        """
        self._check_cap(self.ALLOW_STATE_WRITE, "set")
        for stem, value in zip(self._KINDS, (texture, texture_attributes, tex_coord_generation)):
            kind = self._KINDS[stem]
            if value is not None and not isinstance(value, kind):
                raise TypeError(
                    f"{describe(self)}: set: expects a {kind.__name__} or None, got {type(value).__name__}"
                )
        for stem, value in zip(self._KINDS, (texture, texture_attributes, tex_coord_generation)):
            self._put(stem, value, "set")
        self._changed()

    get_texture, set_texture = _unit_slot("texture", Texture)
    get_texture_attributes, set_texture_attributes = _unit_slot("texture_attributes", TextureAttributes)
    get_tex_coord_generation, set_tex_coord_generation = _unit_slot(
        "tex_coord_generation", TexCoordGeneration
    )

    texture = java_property("get_texture", "set_texture")
    texture_attributes = java_property("get_texture_attributes", "set_texture_attributes")
    tex_coord_generation = java_property("get_tex_coord_generation", "set_tex_coord_generation")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``TextureUnitStateRetained`` state, for the renderer.

        ``texture``, ``texture_attributes`` and ``tex_coord_generation`` of this unit (each may be None), read
        without capability checks.
        """
        return {"texture": self._texture, "texture_attributes": self._texture_attributes,
                "tex_coord_generation": self._tex_coord_generation}
