"""Java3D ``ShaderAppearance``: an Appearance drawn with a programmable shader."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core.clone import get_node_component
from .appearance import Appearance, _slot
from .shader import ShaderProgram
from .shader_attribute import ShaderAttributeSet

__all__ = ["ShaderAppearance"]


class ShaderAppearance(Appearance):
    """Java3D ``ShaderAppearance()``: an Appearance with a ShaderProgram and a ShaderAttributeSet.

    A shape whose appearance has a shader program is drawn by that program (the backend compiles it:
    :mod:`scenegraph.backend._user_shaders`); its other components still set the GL state (polygon,
    transparency and rendering attributes, textures bound to their units for the program's
    samplers), but Material, lighting, fog and texture modes are the program's business, as in Java3D.
    A ShaderAppearance without a program draws as a plain Appearance.

    Capabilities (Java3D's bits): ``ALLOW_SHADER_PROGRAM_READ`` (22) / ``_WRITE`` (23),
    ``ALLOW_SHADER_ATTRIBUTE_SET_READ`` (24) / ``_WRITE`` (25); the read bits are set by default.

    Differences from Java3D
    -----------------------
    * Bits 22 and 23 are also :class:`Appearance`'s ``ALLOW_PBR_MATERIAL_READ`` / ``_WRITE`` (this
      project's own slot): on a ShaderAppearance one bit guards both.
    * As in Java3D, ``cloneNodeComponent`` / cloneTree copy the shader program reference (shared or
      duplicated) but not the attribute set: the copy has no ShaderAttributeSet
      (``ShaderAppearance.duplicateAttributes`` sets only the program).
    """

    ALLOW_SHADER_PROGRAM_READ = 22
    ALLOW_SHADER_PROGRAM_WRITE = 23
    ALLOW_SHADER_ATTRIBUTE_SET_READ = 24
    ALLOW_SHADER_ATTRIBUTE_SET_WRITE = 25
    _READ_CAPS = Appearance._READ_CAPS + (ALLOW_SHADER_ATTRIBUTE_SET_READ,)

    def __init__(self, **components) -> None:
        self._shader_program = None
        self._shader_attribute_set = None
        program = components.pop("shader_program", None)
        attributes = components.pop("shader_attribute_set", None)
        super().__init__(**components)
        if program is not None:
            self.set_shader_program(program)
        if attributes is not None:
            self.set_shader_attribute_set(attributes)

    def _live_refs(self):
        return super()._live_refs() + (self._shader_program, self._shader_attribute_set)

    get_shader_program, set_shader_program = _slot("shader_program", "SHADER_PROGRAM", ShaderProgram)
    get_shader_attribute_set, set_shader_attribute_set = _slot(
        "shader_attribute_set", "SHADER_ATTRIBUTE_SET", ShaderAttributeSet
    )

    shader_program = java_property("get_shader_program", "set_shader_program")
    shader_attribute_set = java_property("get_shader_attribute_set", "set_shader_attribute_set")

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._shader_program = get_node_component(original._shader_program, force_duplicate)
        self._shader_attribute_set = None  # Java3D copies the program only

    def _duplicate_child(self) -> bool:
        if super()._duplicate_child():
            return True
        program = self._shader_program
        return program is not None and program._duplicate_child()

    @python_only
    def render_data(self) -> dict:
        """Appearance's entries plus ``shader_program`` and ``shader_attribute_set`` (components or None)."""
        data = super().render_data()
        data["shader_program"] = self._shader_program
        data["shader_attribute_set"] = self._shader_attribute_set
        return data
