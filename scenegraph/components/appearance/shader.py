"""Java3D ``Shader``, ``SourceCodeShader``, ``ShaderProgram`` and ``GLSLShaderProgram`` (Java3D 1.4+).

A :class:`ShaderProgram` holds the :class:`Shader` objects of one programmable pipeline; a
:class:`~.shader_appearance.ShaderAppearance` draws its shapes with it.  Only GLSL programs exist
here (``CgShaderProgram`` is not mirrored: Java3D's JOGL pipeline dropped Cg).  How the sources are
compiled and what built-in names they may use is documented in :mod:`scenegraph.backend._user_shaders`.

Differences from Java3D
-----------------------
* Java's NullPointerException (a null source, a null entry in an array) is ``TypeError``; a shader
  that is not a SourceCodeShader (Java's ClassCastException in ``setShaders``) is ``TypeError``.
* The shading language and shader type are checked at construction (``IllegalArgumentException``
  for values other than the constants); Java3D stores any int.
"""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import check_not_live
from ...core.clone import get_node_component
from ...core.scene_graph_object import NodeComponent, describe
from ...exceptions import IllegalArgumentException

__all__ = ["GLSLShaderProgram", "Shader", "ShaderProgram", "SourceCodeShader"]


class Shader(NodeComponent):
    """Java3D ``Shader`` (abstract): one shader of a program, in a shading language, of a type.

    Constants as Java3D's: ``SHADING_LANGUAGE_GLSL`` (1), ``SHADING_LANGUAGE_CG`` (2),
    ``SHADER_TYPE_VERTEX`` (1), ``SHADER_TYPE_FRAGMENT`` (2).  Shaders have no capability bits:
    their state is fixed at construction.
    """

    SHADING_LANGUAGE_GLSL = 1
    SHADING_LANGUAGE_CG = 2
    SHADER_TYPE_VERTEX = 1
    SHADER_TYPE_FRAGMENT = 2

    def __init__(self, shading_language: int, shader_type: int) -> None:
        if type(self) is Shader:
            raise TypeError("Shader is abstract: construct a SourceCodeShader")
        super().__init__()
        if shading_language not in (self.SHADING_LANGUAGE_GLSL, self.SHADING_LANGUAGE_CG):
            raise IllegalArgumentException(
                f"{type(self).__name__}: shading language {shading_language!r} is not "
                "SHADING_LANGUAGE_GLSL (1) or SHADING_LANGUAGE_CG (2)"
            )
        if shader_type not in (self.SHADER_TYPE_VERTEX, self.SHADER_TYPE_FRAGMENT):
            raise IllegalArgumentException(
                f"{type(self).__name__}: shader type {shader_type!r} is not SHADER_TYPE_VERTEX (1) or "
                "SHADER_TYPE_FRAGMENT (2)"
            )
        self._shading_language = int(shading_language)
        self._shader_type = int(shader_type)

    def get_shading_language(self) -> int:
        """Java3D ``getShadingLanguage()``: SHADING_LANGUAGE_GLSL or SHADING_LANGUAGE_CG."""
        return self._shading_language

    def get_shader_type(self) -> int:
        """Java3D ``getShaderType()``: SHADER_TYPE_VERTEX or SHADER_TYPE_FRAGMENT."""
        return self._shader_type

    shading_language = java_property("get_shading_language")
    shader_type = java_property("get_shader_type")


class SourceCodeShader(Shader):
    """Java3D ``SourceCodeShader(shadingLanguage, shaderType, shaderSource)``: a shader given as source text.

    Raises ``TypeError`` if ``shader_source`` is not a str (Java: NullPointerException for null).
    """

    def __init__(self, shading_language: int, shader_type: int, shader_source: str) -> None:
        super().__init__(shading_language, shader_type)
        if not isinstance(shader_source, str):
            raise TypeError(
                f"SourceCodeShader: the shader source must be a str, got {type(shader_source).__name__}"
            )
        self._shader_source = shader_source

    def get_shader_source(self) -> str:
        """Java3D ``getShaderSource()``: the source text."""
        return self._shader_source

    shader_source = java_property("get_shader_source")

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        self._shading_language = original._shading_language
        self._shader_type = original._shader_type
        self._shader_source = original._shader_source


def _names(obj, what: str, names) -> tuple | None:
    if names is None:
        return None
    names = tuple(names)
    for name in names:
        if not isinstance(name, str):
            raise TypeError(f"{describe(obj)}: {what}: every name must be a str, got {type(name).__name__}")
    return names


class ShaderProgram(NodeComponent):
    """Java3D ``ShaderProgram`` (abstract): the shaders of one program and its attribute names.

    Capabilities ``ALLOW_SHADERS_READ`` (0) and ``ALLOW_NAMES_READ`` (1), both set by default; the
    setters are allowed only before the program is live or compiled (RestrictedAccessException).
    """

    ALLOW_SHADERS_READ = 0
    ALLOW_NAMES_READ = 1
    _READ_CAPS = (ALLOW_SHADERS_READ, ALLOW_NAMES_READ)
    #: The shading language of the shaders this program takes (set by each concrete class).
    _LANGUAGE: int = 0

    def __init__(self) -> None:
        if type(self) is ShaderProgram:
            raise TypeError("ShaderProgram is abstract: construct a GLSLShaderProgram")
        super().__init__()
        self._shaders = None  # None or a tuple of Shader
        self._vertex_attr_names = None
        self._shader_attr_names = None

    def _live_refs(self):
        return self._shaders or ()

    def set_shaders(self, shaders) -> None:
        """Java3D ``setShaders(Shader[])``: a shallow copy of ``shaders`` (None or empty: no shaders).

        Raises
        ------
        RestrictedAccessException
            If the program is live or compiled.
        IllegalArgumentException
            If a shader's shading language is not this program's.
        TypeError
            If an entry is None or not a SourceCodeShader.
        """
        what = "setShaders"
        check_not_live(self, what)
        if shaders is not None:
            shaders = tuple(shaders)
            for shader in shaders:
                if not isinstance(shader, Shader):
                    raise TypeError(
                        f"{describe(self)}: {what}: expects Shader objects, got {type(shader).__name__}"
                    )
                if shader.get_shading_language() != self._LANGUAGE:
                    raise IllegalArgumentException(
                        f"{describe(self)}: {what}: {describe(shader)} has an incompatible shading language "
                        f"({shader.get_shading_language()}; this program takes {self._LANGUAGE})"
                    )
                if not isinstance(shader, SourceCodeShader):
                    raise TypeError(f"{describe(self)}: {what}: {describe(shader)} is not a SourceCodeShader")
        old = self._shaders or ()
        self._shaders = shaders
        for shader in shaders or ():
            self._swap_ref(None, shader)
        for shader in old:
            self._swap_ref(shader, None)
        self._changed()

    def get_shaders(self):
        """Java3D ``getShaders()``: a list copy of the shaders, or None.

        Raises CapabilityNotSetException if live or compiled and ``ALLOW_SHADERS_READ`` is not set.
        """
        self._check_cap(self.ALLOW_SHADERS_READ, "getShaders")
        return None if self._shaders is None else list(self._shaders)

    def set_vertex_attr_names(self, names) -> None:
        """Java3D ``setVertexAttrNames(String[])``: the shader names of the geometry's vertex attributes
        (entry ``i`` names GeometryArray vertex attribute ``i``); a copy is kept.

        Raises RestrictedAccessException if live or compiled, TypeError if an entry is not a str.
        """
        check_not_live(self, "setVertexAttrNames")
        self._vertex_attr_names = _names(self, "setVertexAttrNames", names)
        self._changed()

    def get_vertex_attr_names(self):
        """Java3D ``getVertexAttrNames()``: a list copy, or None (needs ``ALLOW_NAMES_READ`` when live)."""
        self._check_cap(self.ALLOW_NAMES_READ, "getVertexAttrNames")
        return None if self._vertex_attr_names is None else list(self._vertex_attr_names)

    def set_shader_attr_names(self, names) -> None:
        """Java3D ``setShaderAttrNames(String[])``: the uniform names a ShaderAttributeSet may set; a copy is
        kept.  Raises RestrictedAccessException if live or compiled, TypeError if an entry is not a str."""
        check_not_live(self, "setShaderAttrNames")
        self._shader_attr_names = _names(self, "setShaderAttrNames", names)
        self._changed()

    def get_shader_attr_names(self):
        """Java3D ``getShaderAttrNames()``: a list copy, or None (needs ``ALLOW_NAMES_READ`` when live)."""
        self._check_cap(self.ALLOW_NAMES_READ, "getShaderAttrNames")
        return None if self._shader_attr_names is None else list(self._shader_attr_names)

    shaders = java_property("get_shaders", "set_shaders")
    vertex_attr_names = java_property("get_vertex_attr_names", "set_vertex_attr_names")
    shader_attr_names = java_property("get_shader_attr_names", "set_shader_attr_names")

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        shaders = original._shaders
        self._shaders = None if shaders is None else tuple(get_node_component(s, force_duplicate) for s in shaders)
        self._vertex_attr_names = original._vertex_attr_names
        self._shader_attr_names = original._shader_attr_names

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """The program as drawn, read without capability checks: ``language``, ``shaders`` (a tuple of
        ``(shader_type, source, label)``), ``vertex_attr_names`` and ``shader_attr_names`` (tuples), and
        ``shader_objects`` (the Shader objects, in the order of ``shaders``: for error reports)."""
        shaders = tuple(
            (s._shader_type, s._shader_source, f"{describe(s)} #{i}") for i, s in enumerate(self._shaders or ())
        )
        return {"language": self._LANGUAGE, "shaders": shaders,
                "vertex_attr_names": self._vertex_attr_names or (),
                "shader_attr_names": self._shader_attr_names or (),
                "shader_objects": tuple(self._shaders or ())}  # fmt: skip


class GLSLShaderProgram(ShaderProgram):
    """Java3D ``GLSLShaderProgram()``: a program of GLSL shaders (``Shader.SHADING_LANGUAGE_GLSL``).

    Any number of vertex and fragment shaders may be given; they are linked together.
    """

    _LANGUAGE = Shader.SHADING_LANGUAGE_GLSL

    def __init__(self) -> None:
        super().__init__()
