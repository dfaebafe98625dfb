"""The Java3D forward pass: what :class:`._renderer.SampledRenderer` draws instead of pyrender's PBR pass.

Imported lazily, after :func:`choose_platform` (see :mod:`._renderer`).

One frame (:func:`draw_frame`), as Java3D's renderer orders it
    1. clear to the active Background's colour (or the camera's), then draw
       its image, if any (:mod:`._background`), then its geometry at infinity
       (:func:`_draw_background`: the view's rotation only, near/far 0.05/1.5, depth writes off);
    2. the opaque primitives, in scene order, then those under OrderedGroups (transparent ones
       included) in the groups' order, each one draw, DecalGroup stages with the stencil buffer
       (:func:`_ordered`; Java3D ``RenderBin.renderOrdered``);
    3. the transparent ones (TransparencyAttributes FASTEST/NICEST/BLENDED):
       with depth writes off when the View's ``depthBufferFreezeTransparent``
       is set (its default), in scene order (TRANSPARENCY_SORT_NONE) or back
       to front by the eye depth of their bounds centre
       (TRANSPARENCY_SORT_GEOMETRY).

Per primitive
    Java3D primitives use ``shaders/j3d.vert`` + ``j3d.frag`` (one program
    per vertex layout x lit x SHADE_FLAT x two-sided x textured), taken from pyrender's
    ``ShaderProgramCache`` pointed at this package's ``shaders/`` folder.
    The opaque draws that share primitive (geometry), style (appearance),
    lights and fog are one instanced draw (:func:`_instance_groups`, drawn at
    the place of the first of them): each shape's world matrix, eye-space
    normal matrix and normalize flag are a row of the instance buffer
    (:mod:`._instances`), computed for the whole frame at once with numpy
    (:func:`._lighting.normal_matrices`) — the same float32 values the shader
    would get one draw at a time, so the same pixels; the shader multiplies
    matrices by vectors only (world, eye, clip coordinates in turn).  Transparent draws stay one per shape, in their order.
    Uniform locations are looked up once per program; the appearance's
    uniforms (material, alpha test, screen door) and the fog's are sent only
    when they differ from what the program last drew this frame, light
    arrays only when the light set changes (a frame packs each distinct set
    once, :func:`._lighting.pack_lights`); GL state (depth, blend, cull,
    polygon mode and offset) is changed only when it differs.  A textured primitive (``PrimitiveStyle.texture``, uploaded by pyrender
    with its mesh, :mod:`._textures`) is bound to texture unit 0; its
    texture-unit uniforms (mode, format, blend colour, boundary clamps,
    transform, texgen planes, COMBINE state) are re-sent only when the unit
    differs from the one last drawn by that program in this frame.  A TextureCubeMap or Texture3D is
    bound to its own GL target and sampled by a program variant (``J3D_SAMPLER_CUBE`` /
    ``J3D_SAMPLER_3D``; on a multitexture unit a sampler of its own, :func:`unit_sampler`).
    Primitives whose appearance is a ShaderAppearance with a program (``ResolvedAppearance.shader``)
    are drawn by that program, one draw call per shape (:mod:`._user_shaders`); when the program does
    not compile or link and the universe has ShaderErrorListeners, they are drawn as above instead.
    Primitives whose material is a glTF PBR material (``PrimitiveStyle.pbr``) are drawn by pyrender's
    own program and
    ``_bind_lighting`` with the lights :class:`._scene_state.SceneState`
    mirrors into the pyrender Scene.

Differences from Java3D
    * A shape takes up to :data:`._lighting.MAX_LIGHTS` (32) directional,
      point and spot lights together (ambient lights are summed: any number);
      Java3D's OpenGL pipeline stops at GL_MAX_LIGHTS (8 on Mesa) per shape.
    * SCREEN_DOOR transparency uses a 4x4 ordered-dither pattern (16 levels
      plus "off"), not Java3D's own stipple patterns.
    * Transparent shapes under TRANSPARENCY_SORT_NONE (and opaque ones) are
      drawn in scene order; Java3D's order is its render bins'.
    * Multitexturing (``PrimitiveStyle.units``): unit ``i`` on GL texture unit ``i``,
      applied in unit order in the fragment shader (:func:`_bind_units`), up to
      :data:`TEXTURE_UNITS` or GL_MAX_TEXTURE_IMAGE_UNITS, whichever is fewer; a
      shape whose last enabled unit is past that is drawn untextured, as Java3D's
      ``TextureBin`` does.  No texture colour table (Mesa has no GL_SGI_texture_color_table,
      so Java3D ignores it there too); see :mod:`._textures` for GL_CLAMP
      and boundary texels.
    * Not drawn yet: line patterns, line and
      point antialiasing, raster ops, stencil.
    * glTF PBR primitives are lit by every enabled light (pyrender's shader:
      no influencing bounds or scopes, at most 4 lights per kind).
    * A ModelClip (``DrawItem.model_clip``) clips the Java3D program's draws: its world planes, negated
      to GL's sense, are the ``model_clip`` uniform and ``gl_ClipDistance`` (``J3D_MODEL_CLIP``), with
      GL_CLIP_DISTANCE0..5 enabled for those draws only; glTF PBR and ShaderAppearance draws are not
      clipped (Java3D clips a GLSL program only when it writes ``gl_ClipVertex``).
"""

from __future__ import annotations

import os

import numpy as np

from .platform import choose_platform

choose_platform()  # before anything imports OpenGL

import pyrender  # noqa: E402
from OpenGL import GL, contextdata  # noqa: E402
from pyrender.constants import GLTF, BufFlags, ProgramFlags, RenderFlags  # noqa: E402

from ._instances import instance_rows  # noqa: E402
from ._merge import merge_key, merged_draw  # noqa: E402
from ._lighting import LightSet, fog_uniforms, normal_matrices, pack_lights  # noqa: E402
from ._oriented import oriented_world  # noqa: E402
from ._rasters import draw_rasters  # noqa: E402
from ._user_shaders import UserPrograms, draw_user  # noqa: E402

__all__ = ["FrameInfo", "Programs", "draw_frame", "reset_gl_state", "SHADER_DIR", "TEXTURE_UNITS"]

SHADER_DIR = os.path.join(os.path.dirname(__file__), "shaders")

_DEPTH_FUNCS = (
    GL.GL_ALWAYS,
    GL.GL_NEVER,
    GL.GL_EQUAL,
    GL.GL_NOTEQUAL,
    GL.GL_LESS,
    GL.GL_LEQUAL,
    GL.GL_GREATER,
    GL.GL_GEQUAL,
)
_BLEND_FUNCS = (
    GL.GL_ZERO,
    GL.GL_ONE,
    GL.GL_SRC_ALPHA,
    GL.GL_ONE_MINUS_SRC_ALPHA,
    GL.GL_DST_COLOR,
    GL.GL_ONE_MINUS_DST_COLOR,
    GL.GL_SRC_COLOR,
    GL.GL_ONE_MINUS_SRC_COLOR,
)
_CULL = {1: GL.GL_BACK, 2: GL.GL_FRONT}
#: The most texture units a multitextured shape draws (the compile-time cap on GL_MAX_TEXTURE_IMAGE_UNITS;
#: 8 is Mesa's fixed-function GL_MAX_TEXTURE_UNITS, what Java3D's pipeline sees there).
TEXTURE_UNITS = 8
#: The fragment shader's define for unit 0's sampler type (none: sampler2D), by ``TextureData.target``.
_SAMPLER_DEFINES = {"cube": "J3D_SAMPLER_CUBE", "3d": "J3D_SAMPLER_3D"}
_GLSL_SAMPLERS = {"cube": "samplerCube", "3d": "sampler3D"}
#: Every target a texture unit may have bound (unbound at the end of a frame).
_TEXTURE_TARGETS = (GL.GL_TEXTURE_2D, GL.GL_TEXTURE_CUBE_MAP, GL.GL_TEXTURE_3D)


def unbind_targets() -> None:
    """Unbind the 2D, cube map and 3D textures of the active texture unit."""
    for target in _TEXTURE_TARGETS:
        GL.glBindTexture(target, 0)


def unit_sampler(i: int, kind: str) -> str:
    """The sampler uniform of multitexture unit ``i`` (``kind``: its ``TextureData.target``):
    ``unit_tex[i]`` for a 2D texture, else a sampler of its own (``unit_cube1``, ``unit_volume2``)."""
    return f"unit_tex[{i}]" if kind == "2d" else f"unit_{'cube' if kind == 'cube' else 'volume'}{i}"
_CLAMP = 2  # Texture.CLAMP
_COMBINE = 6  # TextureAttributes.COMBINE
_EMPTY_LIGHTS = LightSet()
_NO_SPHERE = (0.0, 0.0, 0.0, -1.0)  # a draw that is never culled
_UNSET = object()


class Draw:
    """One drawn part of an instance: the pyrender ``node`` (its Mesh has one primitive), that
    primitive's ``style`` (:class:`._meshes.PrimitiveStyle`) and the ``item`` (DrawItem) it draws:
    the world matrix (``item.world``, the only copy), the lights and the fog acting on it."""

    __slots__ = ("node", "style", "item", "stencil")

    def __init__(self, node, style, item) -> None:
        self.node, self.style, self.item = node, style, item
        self.stencil = None  # a DecalGroup stage, set by _ordered (None: no stencil test)


class FrameInfo:
    """What one Java3D frame needs besides the pyrender Scene (made by :class:`._scene_state.SceneState`).

    ``draws``: the :class:`Draw` records to draw, in scene order;
    ``environment``: the compiler's Environment (or None); ``clear_color``;
    ``background_image``: ``(ImageComponent2D, revision, scale mode)`` or None;
    ``sort_transparent`` (TRANSPARENCY_SORT_GEOMETRY) and
    ``freeze_transparent`` (depthBufferFreezeTransparent);
    ``generation``: a number that changes whenever the draws, their world matrices, styles, lights or
    fog may have changed, and ``cache``: a dict kept by the scene between frames, where the draw loop
    keeps its work (groups, order, instance rows) for the same generation and view (None: no cache);
    ``partition``: a number that changes whenever more than world matrices may have changed (the
    merged meshes of static draws are kept while it stays the same);
    ``camera``: the frame's CameraData (OrientedShape3D draws are turned towards its eye), or None;
    ``background_draws``: the Draw records of the active Background's geometry and ``background_env``
    that BackgroundData (its ``lights`` / ``fogs``), set by :meth:`._scene_state.SceneState.prepare`;
    ``rasters``: the shown DrawItems holding Rasters (``DrawItem.rasters``), in scene order, drawn by
    :func:`._rasters.draw_rasters` after the opaque draws (those without blending) and after the
    transparent ones (those with it).
    """

    __slots__ = (
        "draws",
        "environment",
        "clear_color",
        "background_image",
        "sort_transparent",
        "freeze_transparent",
        "generation",
        "cache",
        "partition",
        "camera",
        "background_draws",
        "background_env",
        "rasters",
    )

    def __init__(
        self,
        draws,
        environment=None,
        clear_color=(0.0, 0.0, 0.0),
        background_image=None,
        sort_transparent=False,
        freeze_transparent=True,
        generation=None,
        cache=None,
        partition=None,
        camera=None,
    ) -> None:
        self.draws = draws
        self.camera = camera
        self.generation = generation
        self.cache = cache
        self.partition = partition
        self.environment = environment
        self.clear_color = clear_color
        self.background_image = background_image
        self.sort_transparent = sort_transparent
        self.freeze_transparent = freeze_transparent
        self.background_draws = []  # the active Background's geometry (Draw records), drawn at infinity
        self.background_env = None  # its BackgroundData (the branch's lights and fogs)
        self.rasters = ()  # the shown DrawItems of Rasters (DrawItem.rasters), drawn by ._rasters


def _is_transparent(appearance) -> bool:
    if appearance.pbr_material is not None:  # glTF: only alphaMode BLEND blends
        return appearance.pbr_material.alpha_mode == "BLEND"
    return appearance.blended or appearance.transparency > 0.0


class _Program:
    """A compiled Java3D program with its uniform locations and what is currently bound to it."""

    def __init__(self, program) -> None:
        self.gl = program
        self._locs: dict = {}
        self.frame = None  # the frame whose V/P/lights were last set
        self.lights = None  # the light-set key last uploaded
        self.unit = None  # the TextureUnitData whose uniforms were last uploaded
        self.appearance = None  # the ResolvedAppearance whose uniforms were last uploaded (this frame)
        self.fog = _UNSET  # the fog uniforms last uploaded (this frame)
        self.renormalize = None  # the normalize_normals value last uploaded (this frame)
        self.model_clip = None  # the model clip planes last uploaded (this frame)
        self.sampler_set = False
        self.units = None  # the multitexture key part (Programs.units_key), None: not multitextured

    def forget_frame(self) -> None:
        """Forget what was uploaded from the frame's data (so no scene data is held on after it)."""
        self.unit = self.appearance = None
        self.fog = _UNSET
        self.renormalize = None
        self.model_clip = None

    def loc(self, name: str) -> int:
        loc = self._locs.get(name)
        if loc is None:
            loc = self._locs[name] = GL.glGetUniformLocation(self.gl._program_id, name)
        return loc


class _MaskedMeshProgram(pyrender.shader_program.ShaderProgram):
    """pyrender's ``mesh.frag`` with glTF alphaMode MASK: fragments with alpha below the uniform
    ``sg_alpha_cutoff`` are discarded, the others drawn opaque (alpha 1)."""

    _ANCHOR = "out vec4 frag_color;"

    def _load(self, shader_filename):
        text = super()._load(shader_filename)
        if not shader_filename.endswith("mesh.frag"):
            return text
        if self._ANCHOR not in text or text.rstrip()[-1:] != "}":
            raise RuntimeError(f"{shader_filename}: not the pyrender mesh.frag this MASK patch expects")
        text = text.replace(self._ANCHOR, self._ANCHOR + "\nuniform float sg_alpha_cutoff;", 1)
        end = text.rstrip().rindex("}")
        return text[:end] + "    if (frag_color.a < sg_alpha_cutoff) discard;\n    frag_color.a = 1.0;\n}\n"


class _MaskPrograms:
    """A stand-in for pyrender's ShaderProgramCache making :class:`_MaskedMeshProgram` programs.

    ``Renderer._get_primitive_program`` picks the defines (vertex layout, lights, shadows); this
    cache, put in place of the renderer's own for that call, builds the masked variant of the
    program it asks for, from pyrender's shader folder.
    """

    def __init__(self, shader_dir: str) -> None:
        self.shader_dir = shader_dir
        self._programs: dict = {}

    def get_program(self, vertex_shader, fragment_shader, geometry_shader=None, defines=None):
        defines = dict(defines or {})
        key = (contextdata.getContext(), vertex_shader, fragment_shader, geometry_shader,
               tuple(sorted(defines.items())))  # fmt: skip
        program = self._programs.get(key)
        if program is None:
            path = lambda name: None if name is None else os.path.join(self.shader_dir, name)  # noqa: E731
            program = self._programs[key] = _MaskedMeshProgram(
                vertex_shader=path(vertex_shader), fragment_shader=path(fragment_shader),
                geometry_shader=path(geometry_shader), defines=defines,
            )  # fmt: skip
        return program

    def clear(self) -> None:
        for program in self._programs.values():
            program.delete()
        self._programs = {}


class Programs:
    """The Java3D programs of one renderer, by (vertex layout, lit, flat, two-sided)."""

    def __init__(self) -> None:
        self._cache = pyrender.shader_program.ShaderProgramCache(shader_dir=SHADER_DIR)
        self._programs: dict = {}
        self._masked: _MaskPrograms | None = None
        self._unit_limit: int | None = None
        self.user = UserPrograms()  # ShaderAppearance programs (:mod:`._user_shaders`)

    def masked(self, pyrender_cache) -> _MaskPrograms:
        """The cache of pyrender's PBR programs with alphaMode MASK (see :func:`_draw_pbr`)."""
        if self._masked is None:
            self._masked = _MaskPrograms(pyrender_cache.shader_dir)
        return self._masked

    def get(self, prim, style, lights: LightSet, fog_mode: int, model_clip: bool = False) -> _Program:
        """The program drawing ``prim`` (a pyrender Primitive) as its PrimitiveStyle ``style`` says, lit by
        ``lights`` (when ``style.lit``), with the fog ``fog_mode`` (:func:`fog_uniforms`: 0 none), writing
        the model clip distances when ``model_clip`` (``J3D_MODEL_CLIP``).

        One program per combination met (the lights' kinds in order, the fog, the alpha test and screen
        door on or off, the colour target of vertex colours), each with only the code it needs."""
        app = style.appearance
        lit = style.lit
        textured = style.texture is not None
        sampler = style.texture.sg_data.target if textured else None  # "2d", "cube" or "3d"
        units = self.units_key(style)
        kinds = lights.kinds if lit else None
        colored = prim.buf_flags & BufFlags.COLOR_0
        target = app.material.color_target if lit and colored and app.use_vertex_colors else None
        key = (prim.buf_flags, lit, app.flat, lit and app.two_sided, textured, kinds, fog_mode,
               app.alpha_function != 0, app.screen_door > 0.0, target, units, model_clip, sampler)
        program = self._programs.get(key)
        if program is None:
            defines = {"J3D_MAX_LIGHTS": max(1, len(kinds or ""))}
            loc = 1
            if prim.buf_flags & BufFlags.NORMAL:
                defines["NORMAL_LOC"] = loc
                loc += 1
            loc += 1 if prim.buf_flags & BufFlags.TANGENT else 0
            texcoords = ((BufFlags.TEXCOORD_0, "TEXCOORD_0_LOC"), (BufFlags.TEXCOORD_1, "TEXCOORD_1_LOC"))
            for flag, name in texcoords:
                if prim.buf_flags & flag:
                    if textured:
                        defines[name] = loc
                    loc += 1
            if textured:
                defines["J3D_TEXTURE"] = 1
                if sampler in _SAMPLER_DEFINES:
                    defines[_SAMPLER_DEFINES[sampler]] = 1
            if prim.buf_flags & BufFlags.COLOR_0:
                defines["COLOR_0_LOC"] = loc
                loc += 1
            defines["INST_M_LOC"] = loc
            defines["INST_N_LOC"] = loc + 4
            defines["INST_R_LOC"] = loc + 7
            if units:
                self._unit_defines(defines, units, loc + 8)
            if lit:
                defines["J3D_LIT"] = 1
                if kinds:
                    defines["J3D_LIGHTS"] = " ".join(f"J3D_{kind}({i})" for i, kind in enumerate(kinds))
                if target is not None:
                    defines["J3D_COLOR_TARGET"] = target
            if fog_mode:
                defines["J3D_LINEAR_FOG" if fog_mode == 1 else "J3D_EXPONENTIAL_FOG"] = 1
            if key[7]:
                defines["J3D_ALPHA_TEST"] = 1
            if key[8]:
                defines["J3D_SCREEN_DOOR"] = 1
            if app.flat:
                defines["J3D_FLAT"] = 1
            if key[3]:
                defines["J3D_TWO_SIDED"] = 1
            if model_clip:
                defines["J3D_MODEL_CLIP"] = 1
            gl_program = self._cache.get_program("j3d.vert", "j3d.frag", defines=defines)
            if not gl_program._in_context():
                gl_program._add_to_context()
            program = self._programs[key] = _Program(gl_program)
            program.inst_loc = loc
            program.units = units
        return program

    def unit_limit(self) -> int:
        """How many texture units a multitextured shape may use: GL_MAX_TEXTURE_IMAGE_UNITS, at most
        :data:`TEXTURE_UNITS` (queried once, in the current context)."""
        if self._unit_limit is None:
            self._unit_limit = min(TEXTURE_UNITS, int(GL.glGetIntegerv(GL.GL_MAX_TEXTURE_IMAGE_UNITS)))
        return self._unit_limit

    def units_key(self, style):
        """The multitexture part of a program's key: per unit ``(texture coordinate column (-1: none),
        texture target)`` or None (off); None when ``style`` is not multitextured, or when its last
        enabled unit is past :meth:`unit_limit` (Java3D's ``TextureBin.updateAttributes`` then turns
        texturing off)."""
        if not style.units or len(style.units) > self.unit_limit():
            return None
        units = zip(style.units, style.unit_slots)
        return tuple(None if t is None else (slot, t.sg_data.target) for t, slot in units)

    @staticmethod
    def _unit_defines(defines: dict, units: tuple, coord_loc: int) -> None:
        """The defines of a multitextured program (see ``shaders/j3d.vert``)."""
        defines["J3D_UNITS"] = len(units)
        on = [(i, unit[0], unit[1]) for i, unit in enumerate(units) if unit is not None]
        defines["J3D_UNIT_SOURCES"] = " ".join(
            f"J3D_TC({i}, {k})" if k >= 0 else f"J3D_TC0({i})" for i, k, _ in on
        )
        defines["J3D_UNIT_ENVS"] = " ".join(  # J3D_ENV_S: a cube map or 3D unit, through its own sampler
            f"J3D_ENV({i})" if kind == "2d" else f"J3D_ENV_S({i}, {unit_sampler(i, kind)})" for i, _, kind in on
        )
        # a cube map or 3D unit's own sampler (the sampler2D array holds the 2D ones); always defined
        defines["J3D_UNIT_SAMPLERS"] = " ".join(
            f"uniform {_GLSL_SAMPLERS[kind]} {unit_sampler(i, kind)};" for i, _, kind in on if kind != "2d"
        )
        columns = 1 + max(k for _, k, _ in on)
        if columns:
            most = int(GL.glGetIntegerv(GL.GL_MAX_VERTEX_ATTRIBS))
            if coord_loc + columns > most:
                raise ValueError(
                    f"multitexturing: {columns} distinct texture coordinate sets need vertex attributes "
                    f"{coord_loc}..{coord_loc + columns - 1}, beyond GL_MAX_VERTEX_ATTRIBS ({most})"
                )
            defines["J3D_UNIT_COORD_LOC"] = coord_loc
            defines["J3D_UNIT_COORDS"] = columns

    def forget_units(self) -> None:
        """Drop what the programs remember of the frame's data (end of frame: no scene data held on)."""
        for program in self._programs.values():
            program.forget_frame()

    def clear(self) -> None:
        self._cache.clear()
        self._programs.clear()
        self.user.clear()
        if self._masked is not None:
            self._masked.clear()


class _State:
    """GL state set only when it changes (pyrender's own draws reset it: :meth:`forget`).

    :meth:`forget` drops the cache but remembers what the end of the frame must undo (texture units
    bound, a texture on unit 0, clip distances on), which the end of :func:`draw_frame` undoes."""

    def __init__(self) -> None:
        self.values: dict = {}
        self.units_bound = 0
        self.textured = False
        self.clipped = False

    def forget(self) -> None:
        values = self.values
        self.units_bound = max(self.units_bound, values.get("units_bound", 0))
        self.textured = self.textured or "texture" in values
        self.clipped = self.clipped or bool(values.get("model_clip"))
        values.clear()

    def set(self, name, value, apply) -> None:
        if self.values.get(name, _State) != value:
            self.values[name] = value
            apply(value)


def _enable(cap):
    return lambda on: (GL.glEnable if on else GL.glDisable)(cap)


class _Frame:
    """Per-frame data: matrices, environment lookups and the light sets packed so far."""

    def __init__(self, scene, renderer, info) -> None:
        self.V, self.P = renderer._get_camera_matrices(scene)
        self.V32 = np.ascontiguousarray(self.V, np.float32)
        self.P32 = np.ascontiguousarray(self.P, np.float32)
        self.env = info.environment
        self.light_sets: dict = {}
        self.clip_sets: dict = {}
        self.token = object()

    def prepare(self, worlds: np.ndarray) -> None:
        """The instance rows of the draws whose world matrices are ``worlds`` (``(N, 4, 4)``, in drawing
        order; :func:`._instances.instance_rows`): eye-space normal matrices computed for all together."""
        normals, renormalize = normal_matrices(self.V, worlds)
        self.rows = instance_rows(np.asarray(worlds, np.float32), normals, renormalize)

    def lights(self, keys) -> LightSet:
        packed = self.light_sets.get(keys)
        if packed is None:
            if not keys or self.env is None:
                packed = _EMPTY_LIGHTS
            else:
                table = self.env.lights
                packed = pack_lights([table[k] for k in keys if k in table], self.V)
            self.light_sets[keys] = packed
        return packed

    def fog(self, key):
        if key is None or self.env is None:
            return None
        return self.env.fogs.get(key)

    def model_clip(self, key):
        """The ``model_clip`` uniform of the ModelClip ``key`` (``(6, 4)`` float32, see :func:`clip_planes`),
        or None: not clipped."""
        if key is None:
            return None
        planes = self.clip_sets.get(key, _UNSET)
        if planes is _UNSET:
            data = getattr(self.env, "model_clips", {}).get(key)
            planes = self.clip_sets[key] = None if data is None else clip_planes(data)
        return planes


def clip_planes(data) -> np.ndarray:
    """The ``model_clip`` uniform of a :class:`~scenegraph.render.data.ModelClipData`: per plane the world
    plane negated (OpenGL keeps ``dot(plane, point) >= 0``, Java3D ``<= 0``: ``JoglPipeline.updateModelClip``
    negates it too), a disabled plane ``(0, 0, 0, 1)`` (its distance is 1: nothing clipped)."""
    out = np.zeros((6, 4), np.float32)
    out[:, 3] = 1.0
    for i, (plane, on) in enumerate(zip(data.planes, data.enables)):
        if on:
            out[i] = -np.asarray(plane, np.float64)
    return out


_CLIP_DISTANCES = tuple(GL.GL_CLIP_DISTANCE0 + i for i in range(6))


def _set_clip_distances(on) -> None:
    for cap in _CLIP_DISTANCES:
        (GL.glEnable if on else GL.glDisable)(cap)


def draw_frame(renderer, scene, info, flags):
    """Draw ``scene`` the Java3D way into the current framebuffer (``info``: a :class:`FrameInfo`)."""
    renderer._configure_forward_pass_viewport(flags)
    r, g, b = info.clear_color
    GL.glClearColor(r, g, b, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_MULTISAMPLE)
    if info.background_image is not None:
        renderer.sg_backgrounds.draw(info.background_image, renderer.viewport_width, renderer.viewport_height)
    frame = _Frame(scene, renderer, info)
    state = renderer.sg_state
    state.forget()
    if info.background_draws:  # Background geometry: at infinity, after the colour and image
        _draw_background(renderer, scene, frame, state, info, flags)
    groups, transparent = _frame_plan(renderer, scene, frame, info)
    renderer.sg_instances.release_gone()
    start = 0
    for group in groups:  # the opaque draws, those sharing primitive, style, lights and fog together
        _draw(renderer, scene, frame, state, group, start, False, flags)
        start += len(group)
    draw_rasters(renderer, frame, state, info, False)  # Rasters (._rasters): the opaque ones
    for k, draw in enumerate(transparent, start):  # one by one, in order (sorted: back to front)
        _draw(renderer, scene, frame, state, (draw,), k, info.freeze_transparent, flags)
    draw_rasters(renderer, frame, state, info, True)  # the blended ones
    GL.glBindVertexArray(0)
    GL.glUseProgram(0)
    _unbind_units(state)
    if "texture" in state.values or state.textured:
        unbind_targets()
        state.values.pop("texture", None)
        renderer.sg_programs.forget_units()
    state.textured = False
    GL.glDepthMask(GL.GL_TRUE)
    GL.glDisable(GL.GL_STENCIL_TEST)
    GL.glDisable(GL.GL_POLYGON_OFFSET_FILL)
    GL.glDisable(GL.GL_POLYGON_OFFSET_LINE)
    GL.glDisable(GL.GL_POLYGON_OFFSET_POINT)
    if state.values.get("model_clip") or state.clipped:
        _set_clip_distances(False)
        state.values["model_clip"] = False
    state.clipped = False
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glFlush()


#: Java3D's near and far planes for background geometry (``CanvasViewCache``: eye z - 0.05, - 1.5).
_INF_NEAR, _INF_FAR = 0.05, 1.5


class _LightsAndFogs:
    """What ``_Frame.lights`` / ``_Frame.fog`` read: a background branch's ``lights`` and ``fogs``."""

    def __init__(self, background) -> None:
        self.lights, self.fogs = background.lights, background.fogs


def _background_frame(frame, info) -> "_Frame":
    """The frame of the background geometry: the view's rotation only (Java3D ``infVworldToVpc``) and
    the scene's projection with near/far at 0.05 / 1.5 (the unit sphere inside)."""
    bg = object.__new__(_Frame)
    V = np.eye(4)
    V[:3, :3] = frame.V[:3, :3]
    P = np.array(frame.P, np.float64)
    n, f = _INF_NEAR, _INF_FAR
    if P[3, 2] != 0.0:  # perspective (w = -z)
        P[2, 2], P[2, 3] = (f + n) / (n - f), 2.0 * f * n / (n - f)
    else:  # parallel
        P[2, 2], P[2, 3] = -2.0 / (f - n), -(f + n) / (f - n)
    bg.V, bg.P = V, P
    bg.V32, bg.P32 = np.ascontiguousarray(V, np.float32), np.ascontiguousarray(P, np.float32)
    bg.env = _LightsAndFogs(info.background_env)
    bg.light_sets, bg.clip_sets, bg.token = {}, {}, object()
    return bg


def _draw_background(renderer, scene, frame, state, info, flags) -> None:
    """Draw the background geometry one shape at a time in scene order, depth writes off (Java3D
    ``RenderBin.renderBackground``); the scene is drawn after it over the cleared depth buffer."""
    bg = _background_frame(frame, info)
    draws = info.background_draws
    bg.prepare(np.stack([draw.item.world for draw in draws]))
    for k, draw in enumerate(draws):
        _draw(renderer, scene, bg, state, (draw,), k, True, flags)
    renderer.sg_programs.forget_units()  # the programs' per-frame memory is the scene's again
    state.forget()


def reset_gl_state(renderer) -> None:
    """Put the GL state a frame may change back to its defaults (after a failed frame; see :mod:`._renderer`).

    Unbinds framebuffer, program, vertex array and texture; depth test on
    with writes on, no blending, no culling, filled polygons without
    offset, line width and point size 1; forgets what ``renderer.sg_state``
    and the programs remember.
    """
    renderer.sg_state.forget()
    renderer.sg_programs.forget_units()
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
    GL.glUseProgram(0)
    GL.glBindVertexArray(0)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    unbind_targets()
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthMask(GL.GL_TRUE)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glDisable(GL.GL_BLEND)
    GL.glDisable(GL.GL_CULL_FACE)
    GL.glDisable(GL.GL_STENCIL_TEST)
    for cap in (GL.GL_POLYGON_OFFSET_FILL, GL.GL_POLYGON_OFFSET_LINE, GL.GL_POLYGON_OFFSET_POINT):
        GL.glDisable(cap)
    _set_clip_distances(False)
    GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
    GL.glLineWidth(1.0)
    GL.glPointSize(1.0)


def _frame_plan(renderer, scene, frame, info) -> tuple[list, list]:
    """The opaque draws' groups (merged static meshes first, then the instance groups), the
    transparent draws in drawing order, and ``frame.rows``: the frame cache's when nothing changed
    since the frame that made them (same generation and view)."""
    camera = info.camera
    key = None if info.cache is None or info.generation is None else (  # P too: culling, constant scale
        info.generation, frame.V.tobytes(), frame.P.tobytes(), info.sort_transparent,
        None if camera is None else camera.physical_width)
    if key is not None and info.cache.get("key") == key:
        groups, transparent, frame.rows, frame.worlds = info.cache["plan"]
        return groups, transparent
    groups, transparent, draws, spheres = _partition(renderer, scene, info)
    if draws:  # one concatenate of the (4, 4) float64 worlds (np.array of a list of arrays costs twice that)
        worlds = np.concatenate([draw.item.world for draw in draws], dtype=np.float64).reshape(-1, 4, 4)
    else:
        worlds = np.empty((0, 4, 4))
    if camera is not None:  # OrientedShape3D: world @ its orientation for this camera (Java3D, per view)
        vworld_to_clip = None
        for i, draw in enumerate(draws):
            orient = draw.item.orient
            if orient is not None:
                if vworld_to_clip is None:
                    vworld_to_clip = frame.P @ frame.V
                worlds[i] = oriented_world(orient, draw.item.world, camera, vworld_to_clip)
    outside = _outside(frame, spheres, worlds)
    if outside is not None:
        groups, transparent = _without(groups, transparent, outside.tolist())
        worlds = worlds[~outside]
    if transparent and info.sort_transparent:
        V, first = frame.V, len(worlds) - len(transparent)
        depths = [float((V @ (world @ [*draw.style.center, 1.0]))[2])
                  for draw, world in zip(transparent, worlds[first:])]
        order = sorted(range(len(transparent)), key=depths.__getitem__)
        transparent = [transparent[i] for i in order]
        worlds[first:] = worlds[first:][order]
    frame.prepare(worlds)
    frame.worlds = worlds  # the drawn worlds, in drawing order (pyrender's PBR draws take theirs)
    if key is not None:
        info.cache["key"], info.cache["plan"] = key, (groups, transparent, frame.rows, worlds)
    return groups, transparent


def _outside(frame, spheres: np.ndarray, worlds: np.ndarray):
    """Which draws (rows of ``spheres``: ``(cx, cy, cz, r)`` in their own coordinates, ``r < 0``: never
    culled) have a bounding sphere wholly outside the view frustum (a plane of ``P @ V`` has it on its
    outer side): they would draw no pixel.  A bool array, or None when none is."""
    cullable = spheres[:, 3] >= 0.0
    if not cullable.any():
        return None
    centers = np.einsum("nij,nj->ni", worlds[:, :3, :3], spheres[:, :3]) + worlds[:, :3, 3]
    radii = spheres[:, 3] * np.sqrt((worlds[:, :3, :3] ** 2).sum(axis=(1, 2)))  # Frobenius >= any stretch
    m = frame.P @ frame.V
    planes = np.array([m[3] + m[0], m[3] - m[0], m[3] + m[1], m[3] - m[1], m[3] + m[2], m[3] - m[2]])
    planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
    distances = centers @ planes[:, :3].T + planes[:, 3]  # (draws, planes), > 0 inside
    outside = cullable & (distances < -(radii[:, None] * (1.0 + 1e-6) + 1e-9)).any(axis=1)
    return outside if outside.any() else None


def _without(groups, transparent, outside: list) -> tuple[list, list]:
    """``groups`` and ``transparent`` without the draws ``outside`` marks (in their order)."""
    kept_groups, k = [], 0
    for group in groups:
        kept = [draw for draw, out in zip(group, outside[k:k + len(group)]) if not out]
        k += len(group)
        if kept:
            kept_groups.append(kept)
    return kept_groups, [draw for draw, out in zip(transparent, outside[k:]) if not out]


def _partition(renderer, scene, info) -> tuple:
    """``(groups, transparent, draws, spheres)``: the opaque draws' groups — the merged meshes of the
    static draws (:mod:`._merge`), then the instance groups of the others (:func:`_instance_groups`) —
    the transparent draws in scene order, all of them in that order, and their bounding spheres
    (``(N, 4)``; radius -1: never culled); kept in ``info.cache`` while ``info.partition`` stays the
    same (only world matrices changed)."""
    cache = info.cache
    if cache is None or info.partition is None:  # nothing to keep merged meshes in: none made
        return _with_spheres(*_split(info.draws))
    if cache.get("partition_key") == info.partition:
        return cache["partition"]
    merges: dict = {}
    others = []
    for draw in info.draws:
        k = merge_key(draw, _is_transparent(draw.style.appearance))
        if k is None:
            others.append(draw)
        else:
            merges.setdefault(k, []).append(draw)
    old = cache.get("merged", {})
    kept: dict = {}
    merged = []
    for k, members in merges.items():
        if len(members) < 2:
            others.extend(members)
            continue
        ident = (k, tuple((id(d), id(d.node.mesh), id(d.item)) for d in members))
        entry = old.pop(ident, None)
        if entry is None:
            draw = merged_draw(members, Draw)
            scene.add_node(draw.node)  # pyrender deletes its GL objects with the scene's
            draw.node.mesh.primitives[0]._add_to_context()
            renderer._meshes.add(draw.node.mesh)  # uploaded: pyrender's next frame must not upload it again
            entry = (draw, members)  # the members keep their ids from being reused while kept
        kept[ident] = entry
        merged.append(entry[0])
    for stale, _members in old.values():
        scene.remove_node(stale.node)  # pyrender deletes it from the context at the next frame
    groups, transparent = _split(others)
    cache["merged"], cache["partition_key"] = kept, info.partition
    cache["partition"] = _with_spheres([[draw] for draw in merged] + groups, transparent)
    return cache["partition"]


def _with_spheres(groups, transparent) -> tuple:
    draws = [draw for group in groups for draw in group] + transparent
    spheres = np.array([draw.style.sphere or _NO_SPHERE for draw in draws], dtype=np.float64).reshape(-1, 4)
    return groups, transparent, draws, spheres


def _split(draws) -> tuple[list, list]:
    """``(instance groups of the opaque draws, then the ordered draws one per group, the transparent
    draws)``, in scene order: Java3D's ``renderOpaque``, ``renderOrdered``, ``renderTransparent``."""
    opaque, ordered, transparent = [], [], []
    for draw in draws:
        draw.stencil = None
        if draw.item.order:
            ordered.append(draw)
        else:
            (transparent if _is_transparent(draw.style.appearance) else opaque).append(draw)
    return _instance_groups(opaque) + [[draw] for draw in _ordered(ordered)], transparent


def _ordered(draws) -> list:
    """The draws under OrderedGroups in Java3D's drawing order (``RenderBin.renderOrderedBin``), each
    with its DecalGroup stage in ``draw.stencil``.

    Top-level groups come in scene order; a group's children by position in its drawing order; in a
    child, the draws directly in it (scene order) before its nested groups.  A DecalGroup's child index
    0 starts the base stage (``("base", n)``: stencil cleared, then set to 1 where drawn; Java3D
    ``decal1stChildSetup``), index 1 the decal stage (``("decal", n)``: depth test off, drawn where the
    stencil is 1; ``decalNthChildSetup``); the group's end turns the stencil test off and the depth
    test back on (``decalReset``), also for what follows in an enclosing decal child.
    """
    out: list = []
    stage = [None, 0]  # the current stencil stage, and how many base stages began (each clears)

    def emit(members: list, depth: int) -> None:
        groups: dict = {}
        for draw in members:
            order = draw.item.order
            if len(order) <= depth:
                draw.stencil = stage[0]
                out.append(draw)
            else:
                groups.setdefault(order[depth][0], []).append(draw)
        for group in groups.values():
            children: dict = {}
            for draw in group:
                children.setdefault(draw.item.order[depth][1:], []).append(draw)
            decal = group[0].item.order[depth][3]
            for (_position, index, _decal), child in sorted(children.items(), key=lambda kv: kv[0][0]):
                if decal and index == 0:
                    stage[1] += 1
                    stage[0] = ("base", stage[1])
                elif decal and index == 1:
                    stage[0] = ("decal", stage[1] if stage[0] is not None else 0)
                emit(child, depth + 1)
            if decal:
                stage[0] = None

    emit(draws, 0)
    return out


def _instance_groups(draws) -> list[list[Draw]]:
    """``draws`` gathered into groups drawn as one instanced draw: the same primitive and style (so the
    same program, appearance, texture and GL state), lights, fog and model clip; each group keeps its draws'
    order, the groups of one appearance follow each other, appearances in the order of their first
    draw (opaque draws: Java3D's renderer orders them by state too).  glTF PBR draws stay one per group
    (pyrender draws them)."""
    groups: dict = {}
    for draw in draws:
        style = draw.style
        if style.pbr:
            groups[draw] = [draw]
            continue
        item = draw.item
        key = (draw.node.mesh, style, item.lights, item.fog, item.model_clip)
        group = groups.get(key)
        if group is None:
            groups[key] = [draw]
        else:
            group.append(draw)
    # the groups of one appearance together (its uniforms are sent once), in the order of their first draw
    first: dict = {}
    for group in groups.values():
        first.setdefault(group[0].style.appearance, len(first))
    return sorted(groups.values(), key=lambda group: first[group[0].style.appearance])


def _draw(renderer, scene, frame, state, draws, k: int, frozen, flags) -> None:
    """Draw ``draws`` (one group of :func:`_instance_groups`), whose instance rows are ``frame.rows[k:]``."""
    draw = draws[0]
    style, item = draw.style, draw.item
    prim = draw.node.mesh.primitives[0]
    renderer.sg_draw_calls += 1
    clip = None if style.pbr or style.appearance.shader is not None else frame.model_clip(item.model_clip)
    state.set("model_clip", clip is not None, _set_clip_distances)  # not clipped: PBR and user programs
    if style.pbr:
        _draw_pbr(renderer, scene, draw, style, flags, frozen, frame.worlds[k])
        state.forget()
        return
    app = style.appearance
    if app.shader is not None:  # a ShaderAppearance's own program
        if state.values.get("stencil", None) != draw.stencil:
            _set_stencil(state, draw.stencil)
        _gl_state(renderer, state, app, prim, style, frozen, draw.stencil)
        textures = (style.texture,) if style.texture is not None else tuple(style.units)
        if draw_user(renderer, frame, state, draws, k, textures):
            return
        # its program failed and the ShaderErrorListeners were told: drawn without it, as Java3D does
        # (fixed-function, so its ModelClip applies)
        clip = frame.model_clip(item.model_clip)
        state.set("model_clip", clip is not None, _set_clip_distances)
    lights = frame.lights(item.lights) if style.lit else None
    fog = fog_uniforms(frame.fog(item.fog))
    program = renderer.sg_programs.get(prim, style, lights, fog[0], clip is not None)
    glp = program.gl
    if state.values.get("program") is not glp:
        GL.glUseProgram(glp._program_id)
        state.values["program"] = glp
    loc = program.loc
    if program.frame is not frame.token:
        program.frame, program.lights = frame.token, None
        GL.glUniformMatrix4fv(loc("V"), 1, GL.GL_TRUE, frame.V32)
        GL.glUniformMatrix4fv(loc("P"), 1, GL.GL_TRUE, frame.P32)
    if program.appearance is not app:
        program.appearance = app
        _bind_appearance(program, style, app)
    if style.lit:
        _bind_lights(program, item.lights, lights)
    if style.texture is not None:
        _bind_texture(program, state, app.texture, style.texture)
    elif program.units:
        _bind_units(program, state, app.texture_units, style.units)
    if program.fog != fog:
        program.fog = fog
        mode, color, params = fog
        if mode:
            GL.glUniform3f(loc("fog_color"), *color)
            GL.glUniform3f(loc("fog_params"), *params)
    if clip is not None and program.model_clip is not clip:
        program.model_clip = clip
        GL.glUniform4fv(loc("model_clip"), 6, clip)
    if state.values.get("stencil", None) != draw.stencil:
        _set_stencil(state, draw.stencil)
    _gl_state(renderer, state, app, prim, style, frozen, draw.stencil)
    instances = len(draws)
    if program.units and style.unit_coords is not None:
        renderer.sg_instances.bind_coords(prim, style.unit_coords, program.inst_loc + 8)
    renderer.sg_instances.draw_rows(prim, program.inst_loc, frame.rows, k, instances)
    if prim.indices is not None:
        GL.glDrawElementsInstanced(prim.mode, prim.indices.size, GL.GL_UNSIGNED_INT, None, instances)
    else:
        GL.glDrawArraysInstanced(prim.mode, 0, len(prim.positions), instances)


def _bind_appearance(program, style, app) -> None:
    """The uniforms that come from the appearance alone: material (or the unlit colour), alpha test and
    screen door."""
    loc = program.loc
    if style.lit:
        m = app.material
        GL.glUniform3f(loc("mat_emissive"), *m.emissive)
        GL.glUniform3f(loc("mat_ambient"), *m.ambient)
        GL.glUniform4f(loc("mat_diffuse"), *m.diffuse, 1.0 - app.transparency)
        GL.glUniform3f(loc("mat_specular"), *m.specular)
        GL.glUniform1f(loc("mat_shininess"), m.shininess)
        GL.glUniform1i(loc("color_target"), m.color_target if app.use_vertex_colors else -1)
    else:
        GL.glUniform4fv(loc("base_color"), 1, style.base_color)
    if app.alpha_function:  # (the program has the test: J3D_ALPHA_TEST)
        GL.glUniform1i(loc("alpha_function"), app.alpha_function)
        GL.glUniform1f(loc("alpha_value"), app.alpha_value)
    if app.screen_door > 0.0:  # (J3D_SCREEN_DOOR)
        GL.glUniform1i(loc("screen_door"), int((1.0 - app.screen_door) * 16))


def _bind_lights(program, keys, lights: LightSet) -> None:
    """Send ``lights`` (the packed set of the light keys ``keys``) unless the program holds them."""
    if program.lights != keys:
        loc = program.loc
        program.lights = keys
        GL.glUniform3fv(loc("scene_ambient"), 1, lights.ambient)
        if lights.count:
            n = lights.count
            GL.glUniform4fv(loc("light_position"), n, lights.position[:n])
            GL.glUniform3fv(loc("light_color"), n, lights.color[:n])
            GL.glUniform3fv(loc("light_attenuation"), n, lights.attenuation[:n])
            GL.glUniform4fv(loc("light_spot"), n, lights.spot[:n])
            GL.glUniform1fv(loc("light_exponent"), n, lights.exponent[:n])


_IDENTITY16 = np.eye(4, dtype=np.float32)
_NO_COMBINE = (1, 1, (1, 3, 2), (1, 3, 2), (0, 0, 0), (2, 2, 2), 1, 1)


def _bind_texture(program, state, unit, texture) -> None:
    """Bind ``texture`` to unit 0 and send the texture-unit uniforms of ``unit`` (a TextureUnitData)."""
    loc = program.loc
    if not program.sampler_set:
        GL.glUniform1i(loc("tex"), 0)
        program.sampler_set = True
    tid = texture._texid
    if state.values.get("texture") != tid:
        if "texture" not in state.values:
            GL.glActiveTexture(GL.GL_TEXTURE0)
        GL.glBindTexture(texture.tex_type, tid)
        state.values["texture"] = tid
    gen = unit.texgen
    if program.unit == unit:
        return
    program.unit = unit
    data = unit.texture
    GL.glUniform1i(loc("tex_mode"), unit.mode)
    GL.glUniform1i(loc("tex_format"), data.format)
    GL.glUniform4f(loc("tex_blend_color"), *unit.blend_color)
    GL.glUniform2i(loc("tex_clamp"), int(data.wrap_s == _CLAMP), int(data.wrap_t == _CLAMP))
    if data.target == "3d":
        GL.glUniform1i(loc("tex_clamp_r"), int(data.wrap_r == _CLAMP))
    transform = _IDENTITY16 if unit.transform is None else np.array(unit.transform, np.float32).reshape(4, 4)
    GL.glUniformMatrix4fv(loc("tex_transform"), 1, GL.GL_TRUE, transform)
    if gen is None:
        GL.glUniform1i(loc("texgen_mode"), -1)
    else:
        GL.glUniform1i(loc("texgen_mode"), gen.mode)
        GL.glUniform1i(loc("texgen_count"), gen.count)
        GL.glUniformMatrix4fv(loc("texgen_planes"), 1, GL.GL_TRUE, np.array(gen.planes, np.float32))
    if unit.mode == _COMBINE:
        rgb_mode, alpha_mode, rgb_src, alpha_src, rgb_fn, alpha_fn, rgb_scale, alpha_scale = (
            unit.combine or _NO_COMBINE
        )
        GL.glUniform4i(loc("combine_mode"), rgb_mode, alpha_mode, rgb_scale, alpha_scale)
        GL.glUniform3i(loc("combine_rgb_src"), *rgb_src)
        GL.glUniform3i(loc("combine_rgb_op"), *rgb_fn)
        GL.glUniform3i(loc("combine_alpha_src"), *alpha_src)
        GL.glUniform3i(loc("combine_alpha_op"), *alpha_fn)


def _bind_units(program, state, units, textures) -> None:
    """Bind each enabled unit's GLTexture of ``textures`` to its texture unit (unit ``i`` to GL texture
    unit ``i``; the active unit is 0 again after) and send the per-unit uniforms of ``units`` (the
    TextureUnitData of ``ResolvedAppearance.texture_units``) unless the program holds them."""
    loc = program.loc
    values = state.values
    if not program.sampler_set:
        # unit i's sampler reads GL texture unit i; the elements of the sampler2D array unit_tex of the
        # other units (off, cube map or 3D) read an unused unit, so that no two sampler types share one
        spare = len(textures)
        for i, texture in enumerate(textures):
            kind = "2d" if texture is None else texture.sg_data.target
            GL.glUniform1i(loc(f"unit_tex[{i}]"), i if texture is not None and kind == "2d" else spare)
            if kind != "2d":
                GL.glUniform1i(loc(unit_sampler(i, kind)), i)
        program.sampler_set = True
    switched = "texture" not in values
    for i, texture in enumerate(textures):
        name = "texture" if i == 0 else f"texture{i}"
        if texture is not None and values.get(name) != texture._texid:
            GL.glActiveTexture(GL.GL_TEXTURE0 + i)
            GL.glBindTexture(texture.tex_type, texture._texid)
            values[name] = texture._texid
            values["units_bound"] = max(values.get("units_bound", 0), i + 1)
            switched = True
    if switched:
        GL.glActiveTexture(GL.GL_TEXTURE0)
        values.setdefault("texture", None)  # unit 0 is the active one (see _bind_texture)
    if program.unit == units:
        return
    program.unit = units
    for i, unit in enumerate(units):
        if unit is None or textures[i] is None:
            continue
        data = unit.texture
        GL.glUniform1i(loc(f"unit_mode[{i}]"), unit.mode)
        GL.glUniform1i(loc(f"unit_format[{i}]"), data.format)
        GL.glUniform4f(loc(f"unit_blend_color[{i}]"), *unit.blend_color)
        GL.glUniform2i(loc(f"unit_clamp[{i}]"), int(data.wrap_s == _CLAMP), int(data.wrap_t == _CLAMP))
        if data.target == "3d":
            GL.glUniform1i(loc(f"unit_clamp_r[{i}]"), int(data.wrap_r == _CLAMP))
        transform = _IDENTITY16 if unit.transform is None else np.array(unit.transform, np.float32).reshape(4, 4)
        GL.glUniformMatrix4fv(loc(f"unit_transform[{i}]"), 1, GL.GL_TRUE, transform)
        gen = unit.texgen
        GL.glUniform1i(loc(f"unit_texgen_mode[{i}]"), -1 if gen is None else gen.mode)
        if gen is not None:
            GL.glUniform1i(loc(f"unit_texgen_count[{i}]"), gen.count)
            GL.glUniformMatrix4fv(loc(f"unit_texgen_planes[{i}]"), 1, GL.GL_TRUE, np.array(gen.planes, np.float32))
        if unit.mode == _COMBINE:
            rgb_mode, alpha_mode, rgb_src, alpha_src, rgb_fn, alpha_fn, rgb_scale, alpha_scale = (
                unit.combine or _NO_COMBINE
            )
            GL.glUniform4i(loc(f"unit_combine_mode[{i}]"), rgb_mode, alpha_mode, rgb_scale, alpha_scale)
            GL.glUniform3i(loc(f"unit_combine_rgb_src[{i}]"), *rgb_src)
            GL.glUniform3i(loc(f"unit_combine_rgb_op[{i}]"), *rgb_fn)
            GL.glUniform3i(loc(f"unit_combine_alpha_src[{i}]"), *alpha_src)
            GL.glUniform3i(loc(f"unit_combine_alpha_op[{i}]"), *alpha_fn)


def _unbind_units(state) -> None:
    """Unbind the textures :func:`_bind_units` left on texture units above 0 (end of frame)."""
    values = state.values
    lost = state.units_bound  # bound before a forget() (PBR draws, Rasters) dropped the cache
    bound = max(values.pop("units_bound", 0), lost)
    for i in range(1, bound):
        if values.pop(f"texture{i}", None) is not None or i < lost:
            GL.glActiveTexture(GL.GL_TEXTURE0 + i)
            unbind_targets()
    if bound > 1:
        GL.glActiveTexture(GL.GL_TEXTURE0)
    state.units_bound = 0


def _set_stencil(state, stencil) -> None:
    """A DecalGroup stage (see :func:`_ordered`): Java3D ``decal1stChildSetup`` / ``decalNthChildSetup`` /
    ``decalReset`` (the depth test of the decal stage is :func:`_gl_state`'s)."""
    values = state.values
    if stencil is None:
        GL.glDisable(GL.GL_STENCIL_TEST)
    else:
        GL.glEnable(GL.GL_STENCIL_TEST)
        if stencil[0] == "base":
            if values.get("stencil_cleared") != stencil[1]:
                GL.glClearStencil(0)
                GL.glClear(GL.GL_STENCIL_BUFFER_BIT)
                values["stencil_cleared"] = stencil[1]
            GL.glStencilFunc(GL.GL_ALWAYS, 1, 1)
            GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_REPLACE)
        else:
            if stencil[1] == 0:  # index 1 before any index 0: Java3D's stencil test is not on
                GL.glDisable(GL.GL_STENCIL_TEST)
            GL.glStencilFunc(GL.GL_EQUAL, 1, 1)
            GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
    values["stencil"] = stencil


def _gl_state(renderer, state, app, prim, style, frozen, stencil=None) -> None:
    points = prim.mode == GLTF.POINTS
    # a DecalGroup's depth test is its own (Java3D's depthBufferEnableOverride): on for the base, off for decals
    depth_test = app.depth_test if stencil is None else stencil[0] == "base"
    wanted = (depth_test, app.depth_function, app.depth_write and not frozen,
              (app.src_blend, app.dst_blend) if _is_transparent(app) else None, app.cull,
              prim.mode == GLTF.TRIANGLES and app.polygon_mode == 1, (app.offset_factor, app.offset),
              style.point_size if points else style.line_width, points)
    values = state.values
    if values.get("draw_state") == wanted:  # what the last draw set, unchanged since
        return
    depth_test, depth_func, depth_write, blend, cull, wire, offset, size, _ = wanted
    state.set("depth_test", depth_test, _enable(GL.GL_DEPTH_TEST))
    state.set("depth_func", depth_func, lambda f: GL.glDepthFunc(_DEPTH_FUNCS[f]))
    state.set("depth_write", depth_write, lambda on: GL.glDepthMask(bool(on)))
    state.set("blend", blend, _set_blend)
    state.set("cull", cull, _set_cull)
    state.set("polygon_mode", wire,
              lambda w: GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE if w else GL.GL_FILL))
    state.set("offset", offset, _set_offset)
    if points:
        state.set("point_size", size, lambda s: GL.glPointSize(s))
        state.set("program_point_size", False, _enable(GL.GL_PROGRAM_POINT_SIZE))
    else:
        state.set("line_width", size, lambda w: GL.glLineWidth(w))
    values["draw_state"] = wanted


def _set_blend(blend) -> None:
    if blend is None:
        GL.glDisable(GL.GL_BLEND)
    else:
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFunc(_BLEND_FUNCS[blend[0]], _BLEND_FUNCS[blend[1]])


def _set_cull(cull) -> None:
    if cull in _CULL:
        GL.glEnable(GL.GL_CULL_FACE)
        GL.glCullFace(_CULL[cull])
    else:
        GL.glDisable(GL.GL_CULL_FACE)


def _set_offset(offset) -> None:
    factor, units = offset
    on = factor != 0.0 or units != 0.0
    for cap in (GL.GL_POLYGON_OFFSET_FILL, GL.GL_POLYGON_OFFSET_LINE, GL.GL_POLYGON_OFFSET_POINT):
        (GL.glEnable if on else GL.glDisable)(cap)
    if on:
        GL.glPolygonOffset(factor, units)


def _draw_pbr(renderer, scene, draw: Draw, style, flags, frozen=False, pose=None) -> None:
    """pyrender's own PBR draw of one primitive (glTF materials), lit by the mirrored pyrender lights.

    pyrender sets blending (alphaMode BLEND), culling (doubleSided) and the polygon mode; the depth
    test is on, with writes off for a BLEND primitive when the View freezes the depth buffer for
    transparent ones.  alphaMode MASK uses the same program with a discard of the fragments whose
    alpha is below the cutoff (:class:`_MaskPrograms`; pyrender's shader has no alpha cutoff).
    """
    prim = draw.node.mesh.primitives[0]
    pose = draw.item.world if pose is None else pose  # the frame's drawn world (an OrientedShape3D's turned)
    pbr = style.appearance.pbr_material
    flags = flags & ~RenderFlags.FLAT
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LESS)
    GL.glDepthMask(not (frozen and pbr.alpha_mode == "BLEND"))
    mask = pbr.alpha_mode == "MASK"
    if mask:
        own, renderer._program_cache = renderer._program_cache, renderer.sg_programs.masked(renderer._program_cache)
        try:
            program = renderer._get_primitive_program(prim, flags, ProgramFlags.USE_MATERIAL)
        finally:
            renderer._program_cache = own
    else:
        program = renderer._get_primitive_program(prim, flags, ProgramFlags.USE_MATERIAL)
    program._bind()
    if mask:
        program.set_uniform("sg_alpha_cutoff", float(pbr.alpha_cutoff))
    V, P = renderer._get_camera_matrices(scene)
    program.set_uniform("V", V)
    program.set_uniform("P", P)
    program.set_uniform("cam_pos", scene.get_pose(scene.main_camera_node)[:3, 3])
    renderer.sg_pbr_pose = pose  # pyrender sorts the lights by their distance to the drawn node
    try:
        renderer._bind_lighting(scene, program, draw.node, flags)
    finally:
        renderer.sg_pbr_pose = None
    if prim.mode == GLTF.POINTS:
        renderer.point_size = style.point_size
    elif style.line_width != 1.0:
        GL.glLineWidth(style.line_width)
    renderer._bind_and_draw_primitive(prim, pose, program, flags)
    if prim.mode != GLTF.POINTS and style.line_width != 1.0:
        GL.glLineWidth(1.0)
    renderer._reset_active_textures()
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glDepthMask(GL.GL_TRUE)
