"""The programs of ShaderAppearances (Java3D ``GLSLShaderProgram``): translated, compiled, drawn.

Imported lazily by :mod:`._forward` (after the platform was chosen).

Sources (:func:`translate`)
    A source whose ``#version`` is 130 or more is compiled unchanged.  An older one (``#version 110`` /
    ``120``, or none: what Java3D's shaders are, for its OpenGL 2 pipeline) is rewritten for the 3.3
    core context: ``#version 330 core`` replaces its ``#version`` line; the built-ins become
    declared variables the draw fills, named as Java3D 1.7's GL2ES2 pipeline names its own
    (``gl_X`` -> ``glX``):

    ========================================  =====================================================
    old built-in                              becomes
    ========================================  =====================================================
    ``gl_Vertex``                             ``in vec4 glVertex`` (the geometry's coordinates, w 1)
    ``gl_Normal``                             ``in vec3 glNormal`` (its normals; (0, 0, 1) without)
    ``gl_Color`` (vertex shader)              ``in vec4 glColor`` (its colours; without them the
                                              ColoringAttributes colour, else white)
    ``gl_MultiTexCoord0`` .. ``1``            ``in vec4 glMultiTexCoord0`` .. ``1`` ((s, t, 0, 1))
    ``gl_ModelViewMatrix``                    ``uniform mat4 glModelViewMatrix`` (V x world)
    ``gl_ProjectionMatrix``                   ``uniform mat4 glProjectionMatrix`` (P)
    ``gl_ModelViewProjectionMatrix``          ``uniform mat4 glModelViewProjectionMatrix``
    ``gl_NormalMatrix``                       ``uniform mat3 glNormalMatrix`` (inverse transpose
                                              of the model-view's 3x3)
    ``ftransform()``                          ``(glModelViewProjectionMatrix * glVertex)``
    ``gl_FrontColor`` / ``gl_Color`` (frag)   ``out`` / ``in vec4 glFrontColor``
    ``gl_TexCoord[i]``                        ``out`` / ``in vec4 glTexCoord[4]``
    ``gl_FragColor``                          ``out vec4 glFragColor``
    ``texture2D`` / ``texture3D`` /           ``texture``
    ``textureCube``
    ``varying``                               ``out`` (vertex shader) / ``in`` (fragment shader)
    ``attribute``                             ``in``
    ========================================  =====================================================

    A 330 source uses the same names by declaring them itself (``in vec4 glVertex;``,
    ``uniform mat4 glModelViewProjectionMatrix;`` ...); its vertex attributes are bound to the
    geometry by those names.

Uniforms
    The matrices above are set for each drawn shape (one draw call per shape: these draws are not
    instanced); each ShaderAttributeSet entry is set by name (a name the program does not use is
    skipped, as GL does for location -1).  The appearance's textures are bound to their units (unit
    0: the Appearance's texture or texture unit state 0), for the sampler uniforms the attribute set
    gives as ints (Java3D's convention).

Errors
    A shader that does not compile, or a program that does not link, raises
    :class:`ShaderProgramError` (an IllegalRenderingStateException) naming the program and shader
    and quoting the GLSL compiler's log; the failure is remembered (the next frame needing the same
    program raises again without compiling) and the renderer stays usable for other scenes.
"""

from __future__ import annotations

import re

import numpy as np
from OpenGL import GL
from pyrender.constants import BufFlags

from ..exceptions import IllegalRenderingStateException

__all__ = ["ShaderProgramError", "UserPrograms", "draw_user", "translate"]

VERTEX, FRAGMENT = 1, 2
_STAGE = {VERTEX: "vertex", FRAGMENT: "fragment"}
_VERSION = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)[^\n]*$", re.M)
_SAMPLER_FUNCS = re.compile(r"\b(?:texture2D|texture3D|textureCube|texture1D)\s*\(")
#: Attribute locations of pyrender's vertex arrays are read from the primitive (see :func:`_layout`);
#: an attribute the geometry lacks reads the constant current value of its location here.
_MISSING = {"glColor": 15, "glNormal": 14, "glMultiTexCoord0": 13, "glMultiTexCoord1": 12}


class ShaderProgramError(IllegalRenderingStateException):
    """A ShaderAppearance's GLSL program did not compile or link (Java3D: ShaderError COMPILE_ERROR /
    LINK_ERROR).  ``log`` is the GLSL compiler's or linker's log; ``shader`` the failing shader's
    label (None for a link error)."""

    def __init__(self, message: str, log: str, shader: str | None) -> None:
        super().__init__(message)
        self.log, self.shader = log, shader


def translate(source: str, stage: int) -> str:
    """``source`` (a shader of ``stage`` VERTEX / FRAGMENT) as GLSL 3.30 core (see the module doc)."""
    match = _VERSION.search(source)
    version = int(match.group(1)) if match else 110
    if version >= 130:
        return source
    body = source[: match.start()] + source[match.end():] if match else source
    vertex = stage == VERTEX
    decls = []

    def use(pattern: str, replacement: str, decl: str | None) -> None:
        nonlocal body
        new = re.sub(pattern, replacement, body)
        if new != body and decl and decl not in decls:
            decls.append(decl)
        body = new

    use(r"\bftransform\s*\(\s*\)", "(glModelViewProjectionMatrix * glVertex)", None)
    for name, kind in (("ModelViewProjectionMatrix", "mat4"), ("ModelViewMatrix", "mat4"),
                       ("ProjectionMatrix", "mat4"), ("NormalMatrix", "mat3")):
        use(rf"\bgl_{name}\b", f"gl{name}", f"uniform {kind} gl{name};")
    body_has = lambda name: re.search(rf"\b{name}\b", body) is not None  # noqa: E731
    if vertex:
        use(r"\bgl_Vertex\b", "glVertex", "in vec4 glVertex;")
        use(r"\bgl_Normal\b", "glNormal", "in vec3 glNormal;")
        use(r"\bgl_Color\b", "glColor", "in vec4 glColor;")
        for i in range(2):
            use(rf"\bgl_MultiTexCoord{i}\b", f"glMultiTexCoord{i}", f"in vec4 glMultiTexCoord{i};")
        use(r"\bgl_FrontColor\b", "glFrontColor", "out vec4 glFrontColor;")
        use(r"\bgl_TexCoord\b", "glTexCoord", "out vec4 glTexCoord[4];")
        use(r"\bvarying\b", "out", None)
        use(r"\battribute\b", "in", None)
    else:
        use(r"\bgl_Color\b", "glFrontColor", "in vec4 glFrontColor;")
        use(r"\bgl_TexCoord\b", "glTexCoord", "in vec4 glTexCoord[4];")
        use(r"\bgl_FragColor\b", "glFragColor", "out vec4 glFragColor;")
        use(r"\bvarying\b", "in", None)
    if "glModelViewProjectionMatrix" in body and "uniform mat4 glModelViewProjectionMatrix;" not in decls:
        decls.append("uniform mat4 glModelViewProjectionMatrix;")
    if vertex and body_has("glVertex") and "in vec4 glVertex;" not in decls:
        decls.append("in vec4 glVertex;")
    body = _SAMPLER_FUNCS.sub("texture(", body)
    # #extension lines must precede every declaration: keep the leading ones first
    lines = body.split("\n")
    head = []
    while lines and (not lines[0].strip() or lines[0].lstrip().startswith("#extension")):
        head.append(lines.pop(0))
    return "\n".join(["#version 330 core", *head, *decls, "#line 1", *lines])


def _layout(prim) -> dict:
    """The attribute locations of ``prim``'s vertex array (pyrender's order: position, normal, tangent,
    texture coordinates 0 and 1, colour), by the names a user program reads them with."""
    flags = prim.buf_flags
    names = {"glVertex": 0}
    loc = 1
    for flag, name in ((BufFlags.NORMAL, "glNormal"), (BufFlags.TANGENT, None),
                       (BufFlags.TEXCOORD_0, "glMultiTexCoord0"), (BufFlags.TEXCOORD_1, "glMultiTexCoord1"),
                       (BufFlags.COLOR_0, "glColor")):
        if flags & flag:
            if name:
                names[name] = loc
            loc += 1
    return names


class _UserProgram:
    """One linked user program: its GL name and uniform locations."""

    def __init__(self, name: int) -> None:
        self.name = name
        self._locs: dict = {}

    def loc(self, uniform: str) -> int:
        loc = self._locs.get(uniform)
        if loc is None:
            loc = self._locs[uniform] = int(GL.glGetUniformLocation(self.name, uniform))
        return loc


class UserPrograms:
    """The compiled user programs of one renderer, by (shader sources, vertex layout); failures too."""

    def __init__(self) -> None:
        self._programs: dict = {}

    def get(self, data, prim) -> _UserProgram:
        """The program of ``data`` (a ShaderProgramData) for ``prim``'s vertex layout, or
        :class:`ShaderProgramError` (remembered: raised again without compiling)."""
        layout = _layout(prim)
        key = (data.shaders, tuple(sorted(layout.items())))
        program = self._programs.get(key)
        if program is None:
            try:
                program = _build(data, layout)
            except ShaderProgramError as exc:
                program = exc
            self._programs[key] = program
        if isinstance(program, ShaderProgramError):
            raise ShaderProgramError(str(program), program.log, program.shader)
        return program

    def clear(self) -> None:
        """Delete every program (the context is current)."""
        for program in self._programs.values():
            if isinstance(program, _UserProgram):
                GL.glDeleteProgram(program.name)
        self._programs.clear()


def _log(text) -> str:
    if isinstance(text, bytes):
        text = text.decode("utf-8", "replace")
    return (text or "").strip() or "(the driver gave no log)"


def _build(data, layout: dict) -> _UserProgram:
    stages = {shader_type for shader_type, _source, _label in data.shaders}
    if not data.shaders or VERTEX not in stages or FRAGMENT not in stages:
        missing = " and ".join(_STAGE[s] for s in (VERTEX, FRAGMENT) if s not in stages)
        raise ShaderProgramError(
            f"{data.label}: a GLSLShaderProgram needs a vertex and a fragment shader in a 3.3 core context; "
            f"it has no {missing} shader", "", None)
    names = []
    try:
        for shader_type, source, label in data.shaders:
            shader = GL.glCreateShader(GL.GL_VERTEX_SHADER if shader_type == VERTEX else GL.GL_FRAGMENT_SHADER)
            names.append(shader)
            GL.glShaderSource(shader, translate(source, shader_type))
            GL.glCompileShader(shader)
            if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
                log = _log(GL.glGetShaderInfoLog(shader))
                raise ShaderProgramError(
                    f"{data.label}: the {_STAGE[shader_type]} shader {label} did not compile (Java3D ShaderError "
                    f"COMPILE_ERROR); GLSL log: {log}", log, label)
        program = GL.glCreateProgram()
        for shader in names:
            GL.glAttachShader(program, shader)
        for name, loc in layout.items():
            GL.glBindAttribLocation(program, loc, name)
        for name, loc in _MISSING.items():
            if name not in layout:
                GL.glBindAttribLocation(program, loc, name)
        GL.glLinkProgram(program)
        if not GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
            log = _log(GL.glGetProgramInfoLog(program))
            GL.glDeleteProgram(program)
            raise ShaderProgramError(
                f"{data.label}: the program did not link (Java3D ShaderError LINK_ERROR); GLSL log: {log}", log, None)
    finally:
        for shader in names:
            GL.glDeleteShader(shader)
    return _UserProgram(int(program))


_UNIFORM = {
    "int": lambda loc, n, v: GL.glUniform1iv(loc, n, np.asarray(v, np.int32)),
    "ivec2": lambda loc, n, v: GL.glUniform2iv(loc, n, np.asarray(v, np.int32)),
    "ivec3": lambda loc, n, v: GL.glUniform3iv(loc, n, np.asarray(v, np.int32)),
    "ivec4": lambda loc, n, v: GL.glUniform4iv(loc, n, np.asarray(v, np.int32)),
    "float": lambda loc, n, v: GL.glUniform1fv(loc, n, np.asarray(v, np.float32)),
    "vec2": lambda loc, n, v: GL.glUniform2fv(loc, n, np.asarray(v, np.float32)),
    "vec3": lambda loc, n, v: GL.glUniform3fv(loc, n, np.asarray(v, np.float32)),
    "vec4": lambda loc, n, v: GL.glUniform4fv(loc, n, np.asarray(v, np.float32)),
    "mat3": lambda loc, n, v: GL.glUniformMatrix3fv(loc, n, GL.GL_TRUE, np.asarray(v, np.float32)),
    "mat4": lambda loc, n, v: GL.glUniformMatrix4fv(loc, n, GL.GL_TRUE, np.asarray(v, np.float32)),
}


def draw_user(programs: UserPrograms, frame, state, draws, k: int, textures) -> None:
    """Draw ``draws`` (sharing one primitive and style) with their appearance's user program, one draw
    call each; ``frame.worlds[k:]`` are their world matrices, ``textures`` the GLTextures of texture
    units 0, 1, ... (None where off).  GL state (depth, blend, cull ...) is the caller's."""
    draw = draws[0]
    app = draw.style.appearance
    prim = draw.node.mesh.primitives[0]
    program = programs.get(app.shader, prim)
    GL.glUseProgram(program.name)
    state.values["program"] = None  # the Java3D programs must bind theirs again
    loc = program.loc
    for name, kind, count, values in app.shader.uniforms:
        where = loc(name)
        if where >= 0:
            _UNIFORM[kind](where, count, values)
    for unit, texture in enumerate(textures):
        if texture is not None:
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            GL.glBindTexture(GL.GL_TEXTURE_2D, texture._texid)
            if unit:
                state.values[f"texture{unit}"] = texture._texid
                state.values["units_bound"] = max(state.values.get("units_bound", 0), unit + 1)
    if textures:
        GL.glActiveTexture(GL.GL_TEXTURE0)
        state.values["texture"] = None if textures[0] is None else textures[0]._texid
    # what a geometry without colours / normals / texture coordinates gives (GL's current values)
    GL.glVertexAttrib4f(_MISSING["glColor"], *app.color, 1.0 - app.transparency)
    GL.glVertexAttrib4f(_MISSING["glNormal"], 0.0, 0.0, 1.0, 1.0)
    GL.glVertexAttrib4f(_MISSING["glMultiTexCoord0"], 0.0, 0.0, 0.0, 1.0)
    GL.glVertexAttrib4f(_MISSING["glMultiTexCoord1"], 0.0, 0.0, 0.0, 1.0)
    P = frame.P
    GL.glUniformMatrix4fv(loc("glProjectionMatrix"), 1, GL.GL_TRUE, np.asarray(P, np.float32))
    GL.glBindVertexArray(prim._vaid)
    for i in range(len(draws)):
        mv = frame.V @ frame.worlds[k + i]
        GL.glUniformMatrix4fv(loc("glModelViewMatrix"), 1, GL.GL_TRUE, np.asarray(mv, np.float32))
        GL.glUniformMatrix4fv(loc("glModelViewProjectionMatrix"), 1, GL.GL_TRUE, np.asarray(P @ mv, np.float32))
        upper = mv[:3, :3]
        det = np.linalg.det(upper)
        normal = np.linalg.inv(upper).T if abs(det) > 1e-300 else np.eye(3)
        GL.glUniformMatrix3fv(loc("glNormalMatrix"), 1, GL.GL_TRUE, np.asarray(normal, np.float32))
        if prim.indices is not None:
            GL.glDrawElements(prim.mode, prim.indices.size, GL.GL_UNSIGNED_INT, None)
        else:
            GL.glDrawArrays(prim.mode, 0, len(prim.positions))
