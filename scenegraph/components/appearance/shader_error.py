"""Java3D ``ShaderError`` and ``ShaderErrorListener`` (Java3D 1.4): what went wrong with a shader program.

A :class:`ShaderError` describes one error met while a ShaderAppearance's program was compiled,
linked or fed; the renderer hands it to the :class:`ShaderErrorListener` objects of the universe
(:meth:`VirtualUniverse.add_shader_error_listener
<scenegraph.nodes.universe.VirtualUniverse.add_shader_error_listener>`),
and draws on.  Which errors are reported, and when, is documented in
:mod:`scenegraph.backend._user_shaders`.

Differences from Java3D
-----------------------
* With no listener registered, Java3D's default listener prints the error to stderr and the
  renderer draws on; here a compile or link error raises ``ShaderProgramError`` (an
  IllegalRenderingStateException) from the frame instead, and the attribute lookup errors are
  not reported at all.  Register a listener to get Java3D's behaviour (``print_verbose`` prints
  what Java3D's default listener prints).
* Listeners are called on the thread that drew the frame, once the frame is drawn (Java3D calls
  them from its notification thread, asynchronously).
* ``get_shape3d`` and ``get_shader_appearance`` name the shape being drawn and its appearance
  (Java3D leaves both null); ``get_geometry`` stays None, as in Java3D.
* ``print_verbose(stream)`` takes any text stream (Java: a PrintStream); ``str(error)`` is
  Java's ``toString()``.
"""

from __future__ import annotations

import sys

from ..._naming import JavaNames, java_property

__all__ = ["ShaderError", "ShaderErrorListener"]

_CODES = ("NO_ERROR", "COMPILE_ERROR", "LINK_ERROR", "VERTEX_ATTRIBUTE_LOOKUP_ERROR",
          "SHADER_ATTRIBUTE_LOOKUP_ERROR", "SHADER_ATTRIBUTE_NAME_NOT_SET_ERROR",
          "SHADER_ATTRIBUTE_TYPE_ERROR", "UNSUPPORTED_LANGUAGE_ERROR")


class ShaderError(JavaNames):
    """Java3D ``ShaderError()`` / ``ShaderError(errorCode, errorMessage)``: the details of one shader error.

    ``error_code`` is one of the constants below, ``error_message`` a short description (part of
    ``str(error)``), ``detail_message`` the longer text (the GLSL compiler's or linker's log); the
    other fields name the Java3D objects involved (None when not known).  Every field has a getter
    and a setter, as in Java3D.
    """

    NO_ERROR = 0
    COMPILE_ERROR = 1
    LINK_ERROR = 2
    VERTEX_ATTRIBUTE_LOOKUP_ERROR = 3
    SHADER_ATTRIBUTE_LOOKUP_ERROR = 4
    SHADER_ATTRIBUTE_NAME_NOT_SET_ERROR = 5
    SHADER_ATTRIBUTE_TYPE_ERROR = 6
    UNSUPPORTED_LANGUAGE_ERROR = 7

    def __init__(self, error_code: int = NO_ERROR, error_message: str | None = None) -> None:
        self._error_code = error_code
        self._error_message = error_message
        self._detail_message = None
        self._canvas = self._shape = self._geometry = self._shader_app = None
        self._shader_program = self._shader = self._shader_attribute_set = self._shader_attribute = None

    def get_error_code(self) -> int:
        return self._error_code

    def set_error_code(self, error_code: int) -> None:
        self._error_code = error_code

    def get_error_message(self) -> str | None:
        """The short message (part of ``str(error)``)."""
        return self._error_message

    def set_error_message(self, error_message: str | None) -> None:
        self._error_message = error_message

    def get_detail_message(self) -> str | None:
        """The detailed message: for compile and link errors, the GLSL log (not part of ``str(error)``)."""
        return self._detail_message

    def set_detail_message(self, detail_message: str | None) -> None:
        self._detail_message = detail_message

    def get_canvas3d(self):
        """The Canvas3D whose frame met the error (None when drawn without a canvas)."""
        return self._canvas

    def set_canvas3d(self, canvas) -> None:
        self._canvas = canvas

    def get_shape3d(self):
        return self._shape

    def set_shape3d(self, shape) -> None:
        self._shape = shape

    def get_geometry(self):
        return self._geometry

    def set_geometry(self, geometry) -> None:
        self._geometry = geometry

    def get_shader_appearance(self):
        return self._shader_app

    def set_shader_appearance(self, shader_app) -> None:
        self._shader_app = shader_app

    def get_shader_program(self):
        return self._shader_program

    def set_shader_program(self, shader_program) -> None:
        self._shader_program = shader_program

    def get_shader(self):
        """The shader that did not compile (COMPILE_ERROR), else None."""
        return self._shader

    def set_shader(self, shader) -> None:
        self._shader = shader

    def get_shader_attribute_set(self):
        return self._shader_attribute_set

    def set_shader_attribute_set(self, shader_attribute_set) -> None:
        self._shader_attribute_set = shader_attribute_set

    def get_shader_attribute(self):
        return self._shader_attribute

    def set_shader_attribute(self, shader_attribute) -> None:
        self._shader_attribute = shader_attribute

    def print_verbose(self, print_stream=None) -> None:
        """Java3D ``printVerbose()`` / ``printVerbose(PrintStream)``: the error, every object set and the
        detail message, to ``print_stream`` (default ``sys.stderr``)."""
        out = sys.stderr if print_stream is None else print_stream
        lines = [str(self)]
        for label, value in (("canvas", self._canvas), ("shape", self._shape), ("geometry", self._geometry),
                             ("shaderApp", self._shader_app), ("shaderProgram", self._shader_program),
                             ("shader", self._shader), ("shaderAttributeSet", self._shader_attribute_set),
                             ("shaderAttribute", self._shader_attribute)):
            if value is not None:
                lines.append(f"{label} = {value}")
        if self._detail_message is not None:
            lines += ["", "Detail Message", "--------------", str(self._detail_message)]
        out.write("\n".join(lines) + "\n")

    def __str__(self) -> str:
        code = self._error_code
        known = isinstance(code, int) and 0 <= code < len(_CODES)
        name = _CODES[code] if known else f"UNKNOWN ERROR CODE ({code})"
        return name if self._error_message is None else f"{name}: {self._error_message}"

    def __repr__(self) -> str:
        return f"ShaderError({self})"

    error_code = java_property("get_error_code", "set_error_code")
    error_message = java_property("get_error_message", "set_error_message")
    detail_message = java_property("get_detail_message", "set_detail_message")


class ShaderErrorListener(JavaNames):
    """Java3D ``ShaderErrorListener`` (interface): override ``error_occurred(error)`` or ``errorOccurred``.

    A plain callable taking the :class:`ShaderError` may be registered instead.
    """

    def error_occurred(self, error: ShaderError) -> None:
        raise NotImplementedError(f"{type(self).__name__} must implement error_occurred(error)")
