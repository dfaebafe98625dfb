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

Programs without a fragment shader
    As in Java3D's OpenGL 2 pipeline, where GL's fixed-function fragment stage then colours the
    fragments (Java3D's ``VertexAttrTestGLSL`` has only a vertex shader), a program with vertex
    shaders and no fragment shader is linked with a fragment shader writing the interpolated
    ``gl_FrontColor`` (opaque white when no vertex shader writes it: undefined in GL).  Departure:
    that stage applies neither the appearance's textures nor fog.  A program without a vertex
    shader is a LINK_ERROR (a 3.3 core context has no fixed-function vertex stage).

Vertex attributes (GeometryArray ``VERTEX_ATTRIBUTES``)
    Vertex attribute ``i`` of the geometry (``vertexAttrSizes[i]`` floats a vertex) feeds the GLSL
    input named ``vertexAttrNames[i]`` of the program (``GLSLShaderProgram.setVertexAttrNames``), as
    in Java3D: the name is bound to location ``ATTR_BASE + i`` (6 + i) before the program is linked
    (``glBindAttribLocation``), and the geometry's attribute is uploaded as a GL vertex attribute of
    its size there (``in float`` / ``vec2`` / ``vec3`` / ``vec4``; missing components read GL's
    defaults, 0 and w 1).  A name without data (the geometry has fewer attributes) reads GL's
    current value (0, 0, 0, 1).  At most :data:`MAX_VERTEX_ATTRS` (6) attributes are bound
    (locations 6..11; GL guarantees 16 locations, 0..5 hold the built-ins and 12..15 their
    defaults).  In a ``#version 330`` source, a ``layout(location = ...)`` on such an input
    overrides the binding.

Uniforms
    The matrices above are set for each drawn shape (one draw call per shape: these draws are not
    instanced); each ShaderAttributeSet entry is set by name (a name the program does not use is
    skipped, as GL does for location -1).  The appearance's textures are bound to their units (unit
    0: the Appearance's texture or texture unit state 0), for the sampler uniforms the attribute set
    gives as ints (Java3D's convention).

Errors
    Without a ShaderErrorListener on the universe: a shader that does not compile, or a program
    that does not link, raises :class:`ShaderProgramError` (an IllegalRenderingStateException)
    naming the program and shader and quoting the GLSL compiler's log; the failure is remembered
    (the next frame needing the same program raises again without compiling) and the renderer
    stays usable for other scenes.  The lookup errors below are not reported (a uniform the program
    lacks is skipped, as GL does for location -1; so is a vertex attribute name it lacks).

    With listeners (``VirtualUniverse.addShaderErrorListener``), each error is a Java3D
    ``ShaderError`` reported through the seam (:mod:`scenegraph.render.shader_errors`) and handed
    to them once the frame is drawn, and the frame goes on:

    * ``COMPILE_ERROR`` ("GLSL shader compile error", the Shader, the GLSL log as detail message)
      and ``LINK_ERROR`` ("GLSL shader program link error", the log;
      also a program without a vertex shader, which a 3.3 core context cannot draw):
      the shapes of that program are drawn without it, with the fixed-function pipeline of their
      other appearance components, as Java3D's ``ShaderProgramRetained`` disables the program
      ("shading will be disabled for the objects in error").  Reported once per program and
      vertex layout.
    * ``VERTEX_ATTRIBUTE_LOOKUP_ERROR`` ("Vertex Attribute name lookup failed", the message of
      Java3D's ``ShaderProgramRetained``): only a ``vertexAttrNames`` entry that cannot be bound at
      all, past the :data:`MAX_VERTEX_ATTRS` bound or a reserved ``gl_`` name.  A name the program
      has no active input of (misspelt, or dropped by the compiler as unused) is not reported, as
      Java3D's GLSL lookup (``JoglPipeline.lookupVertexAttrNames``, a no-op) reports nothing;
      ``SHADER_ATTRIBUTE_LOOKUP_ERROR``: a
      ``shaderAttrNames`` entry the program has no active uniform of (Java3D's "Attribute name
      lookup failed"), and a ShaderAttributeSet entry naming a uniform the program lacks (with the
      set and the attribute; Java3D reports those as SHADER_ATTRIBUTE_NAME_NOT_SET_ERROR when the
      name is not in ``shaderAttrNames``, which is not required here); ``SHADER_ATTRIBUTE_TYPE_ERROR``:
      an entry whose value class or array-ness differs from the uniform's GLSL type (not set; without
      listeners GL's own error fails the frame).  These are reported once per program (and
      attribute), and the shape is drawn with its program.
    * ``UNSUPPORTED_LANGUAGE_ERROR`` is never reported: only GLSL programs exist here.
"""

from __future__ import annotations

import re
import weakref

import numpy as np
from OpenGL import GL
from pyrender.constants import BufFlags

from ..exceptions import IllegalRenderingStateException

__all__ = ["ShaderProgramError", "UserPrograms", "draw_user", "translate", "ATTR_BASE", "MAX_VERTEX_ATTRS"]

VERTEX, FRAGMENT = 1, 2
#: ShaderError codes (scenegraph.components.appearance.ShaderError), as the seam takes them.
COMPILE_ERROR, LINK_ERROR, VERTEX_ATTRIBUTE_LOOKUP_ERROR, SHADER_ATTRIBUTE_LOOKUP_ERROR = 1, 2, 3, 4
SHADER_ATTRIBUTE_TYPE_ERROR = 6
#: Java3D's messages (JoglPipeline): the GLSL log is the detail message.
_J3D_MESSAGES = {COMPILE_ERROR: "GLSL shader compile error", LINK_ERROR: "GLSL shader program link error"}
#: The location of a geometry's vertex attribute 0 (vertexAttrNames[0]); attribute i is at ATTR_BASE + i.
ATTR_BASE = 6
#: The most vertex attributes a program binds (locations 6..11, below the built-ins' defaults at 12..15).
MAX_VERTEX_ATTRS = 6
_STAGE = {VERTEX: "vertex", FRAGMENT: "fragment"}
_VERSION = re.compile(r"^[ \t]*#[ \t]*version[ \t]+(\d+)[^\n]*$", re.M)
_SAMPLER_FUNCS = re.compile(r"\b(?:texture2D|texture3D|textureCube|texture1D)\s*\(")
#: Attribute locations of pyrender's vertex arrays are read from the primitive (see :func:`_layout`);
#: an attribute the geometry lacks reads the constant current value of its location here.
_MISSING = {"glColor": 15, "glNormal": 14, "glMultiTexCoord0": 13, "glMultiTexCoord1": 12}


class ShaderProgramError(IllegalRenderingStateException):
    """A ShaderAppearance's GLSL program did not compile or link (Java3D: ShaderError COMPILE_ERROR /
    LINK_ERROR).  ``log`` is the GLSL compiler's or linker's log; ``shader`` the failing shader's
    label (None for a link error); ``code`` the ShaderError code (COMPILE_ERROR or LINK_ERROR),
    ``shader_index`` the failing shader's index in the program's shaders (None for a link error)."""

    def __init__(self, message: str, log: str, shader: str | None, code: int = LINK_ERROR,
                 shader_index: int | None = None) -> None:
        super().__init__(message)
        self.log, self.shader = log, shader
        self.code, self.shader_index = code, shader_index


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
    """One linked user program: its GL name, uniform locations, its active uniforms (name -> (GL type,
    is an array)), the lookup errors found when it was linked (``warnings``: ``(code, message)``), and
    which reports were told of them."""

    def __init__(self, name: int, uniforms: dict | None = None, warnings: tuple = ()) -> None:
        self.name = name
        self._locs: dict = {}
        self.uniforms = uniforms or {}
        self.warnings = warnings
        self.told = weakref.WeakKeyDictionary()  # ShaderErrorReports -> the attribute names reported to it

    def loc(self, uniform: str) -> int:
        loc = self._locs.get(uniform)
        if loc is None:
            loc = self._locs[uniform] = int(GL.glGetUniformLocation(self.name, uniform))
        return loc


class _Failure:
    """A program that did not compile or link: its error, and the reports already told of it."""

    def __init__(self, error: ShaderProgramError) -> None:
        self.error = error
        self.told = weakref.WeakSet()


class UserPrograms:
    """The compiled user programs of one renderer, by (shader sources, vertex attribute names, shader
    attribute names, vertex layout); failures too."""

    def __init__(self) -> None:
        self._programs: dict = {}

    def get(self, data, prim, reports=None, shape=None) -> _UserProgram | None:
        """The program of ``data`` (a ShaderProgramData) for ``prim``'s vertex layout.

        A program that does not compile or link raises :class:`ShaderProgramError` (remembered: raised
        again without compiling), unless ``reports`` (the seam's ShaderErrorReports) has listeners:
        then the error is reported to it (once; ``shape`` is the Shape3D drawn) and None is returned
        (the caller draws without the program)."""
        layout = _layout(prim)
        key = (data.shaders, data.vertex_attr_names, data.shader_attr_names, tuple(sorted(layout.items())))
        program = self._programs.get(key)
        if program is None:
            try:
                program = _build(data, layout)
            except ShaderProgramError as exc:
                program = _Failure(exc)
            self._programs[key] = program
        if isinstance(program, _Failure):
            exc = program.error
            if reports is None or not reports.listening():
                raise ShaderProgramError(str(exc), exc.log, exc.shader, exc.code, exc.shader_index)
            if reports not in program.told:
                program.told.add(reports)
                detail = exc.log or str(exc)
                reports.report(exc.code, _J3D_MESSAGES[exc.code], detail, data, exc.shader_index, None, shape)
            return None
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


#: The fixed-function fragment stage of a program with no fragment shader: the interpolated primary colour.
_FIXED_FRAGMENT = "#version 330 core\n{decl}out vec4 glFragColor;\nvoid main() {{ glFragColor = {colour}; }}\n"
_FRONT_COLOR_OUT = re.compile(r"\bout\s+vec4\s+glFrontColor\b")


def _fixed_fragment(vertex_sources) -> str:
    """The fragment shader standing for GL's fixed-function fragment stage behind ``vertex_sources`` (the
    translated vertex shaders): it writes the interpolated ``gl_FrontColor``; opaque white when no vertex
    shader writes one (undefined in GL).  Textures and fog are not applied."""
    if any(_FRONT_COLOR_OUT.search(source) for source in vertex_sources):
        return _FIXED_FRAGMENT.format(decl="in vec4 glFrontColor;\n", colour="glFrontColor")
    return _FIXED_FRAGMENT.format(decl="", colour="vec4(1.0)")


def _build(data, layout: dict) -> _UserProgram:
    stages = {shader_type for shader_type, _source, _label in data.shaders}
    if not data.shaders or VERTEX not in stages:
        raise ShaderProgramError(
            f"{data.label}: a GLSLShaderProgram needs a vertex shader in a 3.3 core context (it has no "
            "fixed-function vertex stage); it has none", "", None, LINK_ERROR)
    sources = [(shader_type, translate(source, shader_type), label) for shader_type, source, label in data.shaders]
    if FRAGMENT not in stages:  # as GL 2: the fixed-function fragment stage colours the fragments
        vertex_sources = [source for shader_type, source, _label in sources if shader_type == VERTEX]
        sources.append((FRAGMENT, _fixed_fragment(vertex_sources), "(the fixed-function fragment stage)"))
    names = []
    warnings = []
    try:
        for index, (shader_type, source, label) in enumerate(sources):
            shader = GL.glCreateShader(GL.GL_VERTEX_SHADER if shader_type == VERTEX else GL.GL_FRAGMENT_SHADER)
            names.append(shader)
            GL.glShaderSource(shader, source)
            GL.glCompileShader(shader)
            if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
                log = _log(GL.glGetShaderInfoLog(shader))
                raise ShaderProgramError(
                    f"{data.label}: the {_STAGE[shader_type]} shader {label} did not compile (Java3D ShaderError "
                    f"COMPILE_ERROR); GLSL log: {log}", log, label, COMPILE_ERROR, index)
        program = GL.glCreateProgram()
        for shader in names:
            GL.glAttachShader(program, shader)
        for name, loc in layout.items():
            GL.glBindAttribLocation(program, loc, name)
        for name, loc in _MISSING.items():
            if name not in layout:
                GL.glBindAttribLocation(program, loc, name)
        for i, name in enumerate(data.vertex_attr_names):
            if i >= MAX_VERTEX_ATTRS:
                warnings.append((VERTEX_ATTRIBUTE_LOOKUP_ERROR, f"Vertex Attribute name lookup failed: {name} "
                                 f"(vertex attribute {i}: at most {MAX_VERTEX_ATTRS} are bound)"))
            elif name.startswith("gl_"):  # GL refuses to bind its reserved names
                warnings.append((VERTEX_ATTRIBUTE_LOOKUP_ERROR, f"Vertex Attribute name lookup failed: {name} "
                                 "(a reserved gl_ name)"))
            else:
                GL.glBindAttribLocation(program, ATTR_BASE + i, name)
        GL.glLinkProgram(program)
        if not GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
            log = _log(GL.glGetProgramInfoLog(program))
            GL.glDeleteProgram(program)
            raise ShaderProgramError(
                f"{data.label}: the program did not link (Java3D ShaderError LINK_ERROR); GLSL log: {log}",
                log, None, LINK_ERROR)
    finally:
        for shader in names:
            GL.glDeleteShader(shader)
    uniforms = _active_uniforms(program)
    for name in data.shader_attr_names:
        if name not in uniforms:
            warnings.append((SHADER_ATTRIBUTE_LOOKUP_ERROR, f"Attribute name lookup failed: {name}"))
    return _UserProgram(int(program), uniforms, tuple(warnings))


def _active_uniforms(program) -> dict:
    """``{name: (GL type, is an array)}`` of ``program``'s active uniforms (an array's ``[0]`` dropped)."""
    out = {}
    count = int(GL.glGetProgramiv(program, GL.GL_ACTIVE_UNIFORMS))
    for i in range(count):
        name, size, kind = GL.glGetActiveUniform(program, i)
        if isinstance(name, bytes):
            name = name.decode("utf-8", "replace")
        name = str(name).rstrip("\x00")
        array = name.endswith("]") or int(size) > 1
        if name.endswith("[0]"):
            name = name[:-3]
        out[name] = (int(kind), array)
    return out


_GL_KINDS = None


def _gl_kinds() -> dict:
    """GL uniform type -> the ShaderAttribute kind that sets it (samplers and bools: int)."""
    global _GL_KINDS
    if _GL_KINDS is None:
        kinds = {"GL_FLOAT": "float", "GL_FLOAT_VEC2": "vec2", "GL_FLOAT_VEC3": "vec3", "GL_FLOAT_VEC4": "vec4",
                 "GL_INT": "int", "GL_INT_VEC2": "ivec2", "GL_INT_VEC3": "ivec3", "GL_INT_VEC4": "ivec4",
                 "GL_BOOL": "int", "GL_BOOL_VEC2": "ivec2", "GL_BOOL_VEC3": "ivec3", "GL_BOOL_VEC4": "ivec4",
                 "GL_FLOAT_MAT3": "mat3", "GL_FLOAT_MAT4": "mat4"}
        table = {int(getattr(GL, name)): kind for name, kind in kinds.items()}
        for name in dir(GL):
            if re.match(r"GL_(?:UNSIGNED_INT_|INT_)?SAMPLER_[0-9A-Z_]+$", name):
                table.setdefault(int(getattr(GL, name)), "int")
        _GL_KINDS = table
    return _GL_KINDS


def _type_error(program: _UserProgram, name: str, kind: str, array) -> bool:
    """Whether the attribute ``name`` (of ``kind``, a ShaderAttributeArray when ``array``) cannot set the
    program's uniform (Java3D's SHADER_ATTRIBUTE_TYPE_ERROR: another type, or array-ness differs)."""
    info = program.uniforms.get(name)
    if info is None:
        return False
    gl_type, gl_array = info
    return _gl_kinds().get(gl_type) != kind or (array is not None and bool(array) != gl_array)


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


def draw_user(renderer, frame, state, draws, k: int, textures) -> bool:
    """Draw ``draws`` (sharing one primitive and style) with their appearance's user program, one draw
    call each; ``frame.worlds[k:]`` are their world matrices, ``textures`` the GLTextures of texture
    units 0, 1, ... (None where off).  GL state (depth, blend, cull ...) is the caller's.

    Returns False, drawing nothing, when the program failed and the universe's ShaderErrorListeners
    were told (``renderer.sg_errors``, the seam's ShaderErrorReports): the caller draws the shapes
    without it.  Raises :class:`ShaderProgramError` when it failed and nobody listens."""
    draw = draws[0]
    app = draw.style.appearance
    style = draw.style
    prim = draw.node.mesh.primitives[0]
    reports = getattr(renderer, "sg_errors", None)
    data = draw.item.appearance.shader or app.shader  # the shape's own objects name the errors
    program = renderer.sg_programs.user.get(data, prim, reports, draw.item.shape)
    if program is None:
        return False
    listening = reports is not None and reports.listening()
    told = None
    if listening:
        told = program.told.get(reports)
        if told is None:
            told = program.told[reports] = set()
            for code, message in program.warnings:
                reports.report(code, message, None, data, None, None, draw.item.shape)
    GL.glUseProgram(program.name)
    state.values["program"] = None  # the Java3D programs must bind theirs again
    loc = program.loc
    arrays = app.shader.uniform_arrays or (None,) * len(app.shader.uniforms)
    for (name, kind, count, values), array in zip(app.shader.uniforms, arrays):
        where = loc(name)
        if where < 0:
            if listening and name not in told and name not in app.shader.shader_attr_names:
                told.add(name)
                message = f"Attribute name lookup failed: {name}"
                reports.report(SHADER_ATTRIBUTE_LOOKUP_ERROR, message, None, data, None, name, draw.item.shape)
            continue
        if listening and _type_error(program, name, kind, array):
            if name not in told:
                told.add(name)
                message = f"Attribute type mismatch: {name}"
                reports.report(SHADER_ATTRIBUTE_TYPE_ERROR, message, None, data, None, name, draw.item.shape)
            continue
        _UNIFORM[kind](where, count, values)
    for unit, texture in enumerate(textures):
        if texture is not None:
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            GL.glBindTexture(texture.tex_type, texture._texid)  # GL_TEXTURE_2D, _CUBE_MAP or _3D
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
    bound = len(style.vertex_attr_sizes) if style.vertex_attrs is not None else 0
    for i in range(bound, min(len(app.shader.vertex_attr_names), MAX_VERTEX_ATTRS)):
        GL.glVertexAttrib4f(ATTR_BASE + i, 0.0, 0.0, 0.0, 1.0)  # a named attribute the geometry lacks
    P = frame.P
    GL.glUniformMatrix4fv(loc("glProjectionMatrix"), 1, GL.GL_TRUE, np.asarray(P, np.float32))
    if bound:
        sizes = style.vertex_attr_sizes[:MAX_VERTEX_ATTRS]
        renderer.sg_instances.bind_vertex_attrs(prim, style.vertex_attrs, sizes, ATTR_BASE)
    else:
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
    return True
