"""The seam a backend reports shader errors through: plain data in, Java3D ``ShaderError`` objects out.

A backend never builds a :class:`~scenegraph.components.appearance.ShaderError` and never sees a
universe: it gets a :class:`ShaderErrorReports` (``SceneExtractor.shader_errors``) and, meeting an
error, asks :meth:`ShaderErrorReports.listening` (whether the universe has ShaderErrorListeners;
without any, it keeps its own behaviour: see :mod:`scenegraph.backend._user_shaders`) and calls
:meth:`ShaderErrorReports.report` with the error code, the messages, the
:class:`~scenegraph.render.data.ShaderProgramData` it was drawing (whose ``source`` names the
ShaderAppearance, ShaderProgram, Shader and ShaderAttribute objects) and the shape.  The reports
are queued; :meth:`ShaderErrorReports.deliver` (called by the backend once the frame is drawn,
outside its GL context) hands each one to the universe's listeners
(``VirtualUniverse._notify_shader_error_listeners``).

Pure Python: this module imports no renderer.
"""

from __future__ import annotations

from ..components.appearance.shader_error import ShaderError

__all__ = ["ShaderErrorReports"]


class ShaderErrorReports:
    """The shader errors of one universe's frames, drawn for ``canvas`` (a Canvas3D, or None)."""

    def __init__(self, universe, canvas=None) -> None:
        self.universe = universe
        self.canvas = canvas
        self._queue: list[ShaderError] = []

    def listening(self) -> bool:
        """Whether the universe has ShaderErrorListeners (errors are then reported and the frame draws on)."""
        has = getattr(self.universe, "_has_shader_error_listeners", None)
        return bool(has is not None and has())

    def report(self, code: int, message: str, detail: str | None = None, program=None,
               shader: int | None = None, attribute: str | None = None, shape=None) -> ShaderError:
        """Queue a ShaderError: ``code`` (ShaderError.COMPILE_ERROR ...), the short ``message``, the
        ``detail`` (a GLSL log), ``program`` the ShaderProgramData drawn, ``shader`` the index of the
        failing shader in ``program.shaders``, ``attribute`` the uniform name of a failing
        ShaderAttribute, ``shape`` the Shape3D drawn.  Returns the error (delivered later)."""
        error = ShaderError(code, message)
        error.set_detail_message(detail)
        error.set_canvas3d(self.canvas)
        error.set_shape3d(shape)
        source = getattr(program, "source", None) or ()
        if source:
            appearance, shader_program, attribute_set, shaders, attributes = source
            error.set_shader_appearance(appearance)
            error.set_shader_program(shader_program)
            if shader is not None and 0 <= shader < len(shaders):
                error.set_shader(shaders[shader])
            if attribute is not None and attribute in attributes:
                error.set_shader_attribute_set(attribute_set)
                error.set_shader_attribute(attributes[attribute])
        self._queue.append(error)
        return error

    def deliver(self) -> None:
        """Hand every queued error to the universe's listeners, in the order reported."""
        queue, self._queue = self._queue, []
        notify = getattr(self.universe, "_notify_shader_error_listeners", None)
        if notify is not None:
            for error in queue:
                notify(error)
