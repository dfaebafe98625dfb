"""Plain data passed from the pure core to a rendering backend.

The compile seam (:mod:`scenegraph.render.extract`) turns the live graph into
these objects; a backend (:mod:`scenegraph.backend`) translates them into
pyrender.  Nothing here imports a renderer, and nothing here refers back to
the scene graph except ``DrawItem.shape`` (the seam's), ``DrawItem.geometries``,
``TextureData.source`` and ``BackgroundData.image``, which a backend keys its
caches on (by identity and ``revision``) and reads through the render contract
only (see :mod:`scenegraph.render.extract`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "ResolvedAppearance", "MaterialData", "PBRMaterialData", "TextureData", "TexGenData", "TextureUnitData", "DrawItem",
    "OrientData", "ShaderProgramData", "RasterData",
    "FrameDiff", "CameraData", "LightData", "FogData", "BackgroundData", "ClipData", "ModelClipData",
    "Environment",
]


@dataclass(frozen=True)
class MaterialData:
    """A Material with lighting enabled, as the fixed-function lighting model uses it.

    Colours are ``(r, g, b)`` floats; ``shininess`` is the specular exponent;
    ``color_target`` is the Material constant (AMBIENT=0, EMISSIVE=1,
    DIFFUSE=2, SPECULAR=3, AMBIENT_AND_DIFFUSE=4) that per-vertex colours
    replace.
    """

    ambient: tuple[float, float, float] = (0.2, 0.2, 0.2)
    emissive: tuple[float, float, float] = (0.0, 0.0, 0.0)
    diffuse: tuple[float, float, float] = (1.0, 1.0, 1.0)
    specular: tuple[float, float, float] = (1.0, 1.0, 1.0)
    shininess: float = 64.0
    color_target: int = 2


@dataclass(frozen=True)
class TextureData:
    """One Texture (2D, cube map or 3D) as the GPU takes it: which images, and the sampler state Java3D
    gives OpenGL.

    This is the *upload identity*: a backend uploads one GL texture per
    distinct TextureData and shares it between every mesh drawn with it.
    Equality and hashing use ``texture_id`` (the Texture's ``id``), ``levels``
    (``(level, id(image), image revision)`` for every level uploaded: the image
    part of ``Texture._cache_key()``) and the sampler fields below - never the
    Texture's own revision, so a texture whose ``enable`` is flipped off and on
    again compares equal to what it was (cached meshes are reused).  The
    ``images`` field keeps the ImageComponents alive, so their ids cannot be
    reused while this object exists; ``source`` is the Texture itself, read
    only through its render contract (``render_level_size``, ``render_level_rgba``)
    when the backend builds its upload.

    Fields, with Java3D's GL mapping already applied
    (``TextureRetained.updateTextureFields`` / ``updateTextureLOD``,
    ``JoglPipeline.updateTextureFilterModes`` / ``updateTextureBoundary``):
    ``format`` (Texture INTENSITY=1 ... RGBA=6), ``width``/``height`` (level 0,
    without boundary texels), ``boundary_width`` (0 or 1); ``wrap_s``/``wrap_t``
    (CLAMP=2, WRAP=3, CLAMP_TO_EDGE=4, CLAMP_TO_BOUNDARY=5); ``min_filter`` and
    ``mag_filter`` as Texture constants after Java3D's fallbacks (FASTEST =
    BASE_LEVEL_POINT, NICEST = MULTI_LEVEL_LINEAR as min and BASE_LEVEL_LINEAR
    as mag filter; the sharpen, detail and filter4 filters, which Mesa does
    not have, = BASE_LEVEL_LINEAR); ``border_color`` the GL border colour,
    which Java3D sets to the boundary colour only when a boundary mode is CLAMP
    (else GL's default (0, 0, 0, 0)); ``base_level``/``max_level`` (GL
    TEXTURE_BASE_LEVEL / TEXTURE_MAX_LEVEL) and ``min_lod``/``max_lod``;
    ``generate_mipmaps`` (BASE_LEVEL with a multi-level min filter: Java3D asks
    GL to generate the mipmaps); ``anisotropy`` (1.0 unless
    ANISOTROPIC_SINGLE_VALUE; kept as data, the backend does not apply it).

    ``target`` is the GL texture target: ``"2d"`` (Texture2D), ``"cube"`` (TextureCubeMap: each
    ``levels`` entry is then ``(level, ids, revisions)`` with one id and revision per face,
    POSITIVE_X first, ``images`` every face's levels face by face; the source's
    ``render_level_rgba(level, rows, face)`` gives a face) or ``"3d"`` (Texture3D: ``depth`` its level-0
    depth without boundary, ``wrap_r`` its R boundary mode; ``render_level_rgba(level, rows, slice)``
    gives a slice, boundary slices included).
    """

    texture_id: int
    levels: tuple
    format: int
    width: int
    height: int
    boundary_width: int = 0
    wrap_s: int = 3
    wrap_t: int = 3
    min_filter: int = 2
    mag_filter: int = 2
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    base_level: int = 0
    max_level: int = 0
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    generate_mipmaps: bool = False
    anisotropy: float = 1.0
    target: str = "2d"
    depth: int = 1
    wrap_r: int = 3
    source: object = field(default=None, compare=False, repr=False)
    images: tuple = field(default=(), compare=False, repr=False)


@dataclass(frozen=True)
class TexGenData:
    """An enabled TexCoordGeneration: ``mode`` (OBJECT_LINEAR=0, EYE_LINEAR=1, SPHERE_MAP=2,
    NORMAL_MAP=3, REFLECTION_MAP=4), ``count`` (2, 3 or 4 coordinates generated: s, t [, r [, q]])
    and ``planes`` (S, T, R, Q, each ``(a, b, c, d)``; the R and Q planes are zero unless generated).
    """

    mode: int = 0
    count: int = 2
    planes: tuple = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 0.0))


@dataclass(frozen=True)
class TextureUnitData:
    """Texture unit 0: the texture, how it combines with the fragment colour, and its coordinates.

    ``mode`` is the TextureAttributes mode (MODULATE=2, DECAL=3, BLEND=4,
    REPLACE=5, COMBINE=6; REPLACE when the Appearance has no
    TextureAttributes, as Java3D's ``JoglPipeline.resetTextureAttributes``); ``blend_color`` the BLEND /
    COMBINE constant colour; ``transform`` the texture transform as 16
    row-major floats, or None for the identity; ``combine`` (COMBINE only)
    ``(rgb mode, alpha mode, rgb sources, alpha sources, rgb functions, alpha
    functions, rgb scale, alpha scale)`` with TextureAttributes constants;
    ``texgen`` a :class:`TexGenData` or None (coordinates from the geometry).
    """

    texture: TextureData
    mode: int = 5
    blend_color: tuple = (0.0, 0.0, 0.0, 0.0)
    transform: tuple | None = None
    combine: tuple | None = None
    texgen: TexGenData | None = None


@dataclass(frozen=True)
class PBRMaterialData:
    """A PBRMaterial (glTF 2.0 metallic-roughness), as a physically based shader takes it.

    Factors as in glTF: ``base_color`` (r, g, b, a), ``metallic``, ``roughness``, ``emissive``
    (r, g, b); ``alpha_mode`` "OPAQUE", "MASK" or "BLEND" with ``alpha_cutoff`` (MASK only);
    ``double_sided``; ``normal_scale`` and ``occlusion_strength``.  Each texture is the
    :class:`TextureData` of an enabled, complete Texture2D (its upload identity and sampler state,
    the same as for a fixed-function texture), or None.  Equality is by value, so a backend keys
    its material cache on the object itself.
    """

    base_color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    metallic: float = 1.0
    roughness: float = 1.0
    emissive: tuple[float, float, float] = (0.0, 0.0, 0.0)
    alpha_mode: str = "OPAQUE"
    alpha_cutoff: float = 0.5
    double_sided: bool = False
    normal_scale: float = 1.0
    occlusion_strength: float = 1.0
    base_color_texture: TextureData | None = None
    metallic_roughness_texture: TextureData | None = None
    normal_texture: TextureData | None = None
    occlusion_texture: TextureData | None = None
    emissive_texture: TextureData | None = None


@dataclass(frozen=True)
class ResolvedAppearance:
    """What a Shape3D's Appearance means for drawing, with Java3D's defaults filled in.

    ``color`` is the unlit base colour (ColoringAttributes colour, else white);
    ``use_vertex_colors`` is False when RenderingAttributes.ignoreVertexColors
    is set; ``cull`` is a PolygonAttributes cull constant (CULL_NONE=0,
    CULL_BACK=1, CULL_FRONT=2); ``polygon_mode`` POLYGON_POINT=0 / LINE=1 /
    FILL=2; ``visible`` is RenderingAttributes.visible; ``transparency`` is
    TransparencyAttributes' value when its mode blends (else 0.0);
    ``line_width`` / ``point_size`` from Line/PointAttributes.

    Lighting and the rest of the fixed-function state:
    ``material`` is a :class:`MaterialData` when the Appearance has a Material
    with lighting enabled (the shape is then lit if its geometry has normals),
    else None; ``flat`` is ColoringAttributes SHADE_FLAT; ``blended`` puts the
    shape in the transparent pass (mode FASTEST/NICEST/BLENDED, whatever the
    value); ``src_blend``/``dst_blend`` are TransparencyAttributes blend
    constants; ``screen_door`` is the transparency of a SCREEN_DOOR shape
    (0.0 otherwise); ``depth_test``/``depth_write``/``depth_function``/
    ``alpha_function``/``alpha_value`` come from RenderingAttributes (test
    constants ALWAYS=0 ... GREATER_OR_EQUAL=7); ``offset``/``offset_factor``
    and ``two_sided`` (back-face normal flip with culling not BACK) from
    PolygonAttributes.  ``pbr_material`` is a :class:`PBRMaterialData` when the Appearance has a
    PBRMaterial (glTF models): the shape is then drawn with a physically based shader, and
    ``material``, ``texture`` and the transparency fields are not used for it; else None.

    ``texture`` is texture unit 0 (a :class:`TextureUnitData`) when the
    Appearance has an enabled, complete Texture (in its texture slot or in
    texture unit state 0), else None (drawn untextured).

    ``texture_units`` is every texture unit of a TextureUnitState array that
    enables a unit above 0 (multitexturing): unit ``i`` at index ``i``, a
    :class:`TextureUnitData`, or None where the unit state is null or its
    texture is null, disabled or incomplete (that unit passes the colour on
    unchanged), up to the last enabled unit; else ``()`` (``texture`` alone
    is drawn).  Where it is not empty, ``texture`` is its unit 0.

    ``shader`` is a :class:`ShaderProgramData` when the Appearance is a ShaderAppearance with a
    GLSL program (the shape is then drawn with that program), else None.
    """

    color: tuple[float, float, float] = (1.0, 1.0, 1.0)
    use_vertex_colors: bool = True
    cull: int = 1
    polygon_mode: int = 2
    visible: bool = True
    transparency: float = 0.0
    line_width: float = 1.0
    point_size: float = 1.0
    material: MaterialData | None = None
    flat: bool = False
    blended: bool = False
    src_blend: int = 2
    dst_blend: int = 3
    screen_door: float = 0.0
    depth_test: bool = True
    depth_write: bool = True
    depth_function: int = 5
    alpha_function: int = 0
    alpha_value: float = 0.0
    offset: float = 0.0
    offset_factor: float = 0.0
    two_sided: bool = False
    pbr_material: PBRMaterialData | None = None
    texture: TextureUnitData | None = None
    texture_units: tuple = ()
    shader: ShaderProgramData | None = None


@dataclass(frozen=True)
class ShaderProgramData:
    """A ShaderAppearance's GLSL program, as the backend compiles and feeds it.

    ``shaders``: ``(shader_type, source, label)`` per shader (SHADER_TYPE_VERTEX=1, FRAGMENT=2; the label
    names the shader in error messages); ``vertex_attr_names``: the program's vertex attribute names;
    ``uniforms``: ``(name, kind, count, values)`` per ShaderAttributeSet entry, in its order (``kind`` the
    GLSL type: int, float, ivec2..4, vec2..4, mat3, mat4; ``values`` flat, matrices row-major, ``count``
    elements of an array).  ``label`` names the program.  ``shader_attr_names``: the program's shader
    attribute (uniform) names; ``uniform_arrays``: per ``uniforms`` entry, whether it is a
    ShaderAttributeArray (True) or a ShaderAttributeValue.

    ``source`` (not compared, not hashed) is ``(ShaderAppearance, ShaderProgram, ShaderAttributeSet or
    None, the program's Shader objects in the order of ``shaders``, {uniform name: ShaderAttribute})``:
    the scene graph objects the seam names in a ShaderError (:mod:`scenegraph.render.shader_errors`);
    a backend passes the ShaderProgramData back to the seam and never reads ``source`` itself.
    """

    shaders: tuple = ()
    vertex_attr_names: tuple = ()
    uniforms: tuple = ()
    label: str = "GLSLShaderProgram"
    shader_attr_names: tuple = ()
    uniform_arrays: tuple = ()
    source: tuple = field(default=(), compare=False, repr=False)


@dataclass(frozen=True)
class OrientData:
    """An OrientedShape3D's orientation, for the backend to turn the shape towards each camera.

    ``mode`` ROTATE_ABOUT_AXIS=0 / ROTATE_ABOUT_POINT=1 / ROTATE_NONE=2; ``axis`` the alignment axis
    normalized (double); ``point`` the rotation point; ``constant_scale`` and ``scale`` (Java3D's
    constant-scale factor).  The shape's local-to-vworld is its DrawItem's ``world``; the backend
    draws it with ``world @ orientation`` (:mod:`scenegraph.backend._oriented`).
    """

    mode: int = 0
    axis: tuple = (0.0, 1.0, 0.0)
    point: tuple = (0.0, 0.0, 1.0)
    constant_scale: bool = False
    scale: float = 1.0


@dataclass(frozen=True)
class RasterData:
    """One Raster of a Shape3D, as the backend draws it (Java3D's ``RasterRetained``).

    ``type`` RASTER_COLOR=1 / RASTER_DEPTH=2 / RASTER_COLOR_DEPTH=3; ``clip_mode`` CLIP_POSITION=0 /
    CLIP_IMAGE=1; ``position`` the point in the shape's own coordinates (its world position is
    ``DrawItem.world @ position``: the item's matrix stays the one copy of the pose); ``src_offset``,
    ``size``, ``dst_offset`` pixel pairs.  ``image`` is the ImageComponent2D (None: no colour), read
    through ``render_rgba()`` only, with its ``image_revision``, ``image_components`` (1 to 4: its
    texels expand as INTENSITY, LUMINANCE_ALPHA, RGB, RGBA) and ``image_y_up``; ``depth`` is whether a
    DepthComponent is set, ``depth_component`` that component (read through ``render_depth()`` only)
    with its ``depth_id`` and ``depth_revision``.  Equality compares every field but the image and depth
    objects themselves (their identities are in ``image_id`` and ``depth_id``).
    """

    type: int = 1
    clip_mode: int = 0
    position: tuple = (0.0, 0.0, 0.0)
    src_offset: tuple = (0, 0)
    size: tuple = (0, 0)
    dst_offset: tuple = (0, 0)
    image_id: int = 0
    image_revision: int = 0
    image_components: int = 0
    image_y_up: bool = False
    depth: bool = False
    image: object = field(default=None, compare=False, repr=False)
    depth_id: int = 0
    depth_revision: int = 0
    depth_component: object = field(default=None, compare=False, repr=False)


@dataclass
class DrawItem:
    """One drawn instance of a Shape3D (a shape reached through two Links is drawn twice).

    ``key`` identifies the instance: the ids of the Links on its path, then the
    shape's id.  ``world`` is the (4, 4) float64 local-to-vworld matrix, the one
    copy of the instance's pose: the seam replaces it (never edits it in place) when
    the instance moves, and the backend draws with it and keeps no copy.
    ``visible`` is False when a Switch above deselects it (or its appearance
    is invisible).  ``geometries`` are the shape's non-None geometries; a
    backend caches meshes by ``(id(geometry), geometry.revision, appearance)`` and
    draws it from ``geometry.render_arrays()``.
    ``lights`` are the keys (in :attr:`Environment.lights`) of the lights that
    act on this instance (enabled, region intersecting its world bounds, in
    scope); ``fog`` the key of the fog that applies (in
    :attr:`Environment.fogs`), or None; ``model_clip`` the key of the ModelClip that clips it (in
    :attr:`Environment.model_clips`), or None.
    ``static``: the instance is in a compiled branch graph and nothing on its path can move, hide
    or re-report it (see :func:`scenegraph.render.extract.mergeable`): a backend may draw it
    merged with other static instances of the same appearance.
    ``orient``: an :class:`OrientData` for an OrientedShape3D that is turned or scaled per view (the
    backend multiplies its per-camera orientation into ``world`` each frame), else None.
    ``rasters``: the :class:`RasterData` of a Shape3D whose geometries are Rasters (those are not in
    ``geometries``, which is then empty), in the shape's order; ``()`` for any other shape.
    ``order``: one ``(group, position, index, decal)`` per OrderedGroup above the instance, outermost
    first: ``group`` identifies the OrderedGroup instance (Link ids on its path, then its id),
    ``position`` is where the child holding the instance comes in the group's drawing order,
    ``index`` that child's index and ``decal`` whether the group is a DecalGroup.  Empty: not under an
    ordered group.  A backend draws ordered instances after the other opaque ones and before the
    transparent ones, group by group in scene order, each group's children by ``position`` (the
    instances directly in a child before its nested ordered groups), transparent ones included and
    never sorted or merged (Java3D ``RenderBin.renderOrdered``).
    """

    key: tuple
    shape: object
    world: np.ndarray
    visible: bool
    geometries: list
    appearance: ResolvedAppearance = field(default_factory=ResolvedAppearance)
    lights: tuple = ()
    fog: object = None
    static: bool = False
    orient: OrientData | None = None  # OrientedShape3D: turned towards each camera by the backend
    order: tuple = ()  # (group, position, index, decal) per OrderedGroup above, outermost first
    model_clip: object = None  # the key of the ModelClip clipping it (Environment.model_clips), or None
    rasters: tuple = ()  # RasterData of a Shape3D of Rasters (then ``geometries`` is empty)


@dataclass
class FrameDiff:
    """What changed since the previous sync.

    ``added``: new instances; ``removed``: keys of instances gone;
    ``moved``: instances whose ``world`` changed (only a pose update is
    needed); ``visibility``: instances whose ``visible`` flipped;
    ``restyled``: instances whose geometry list, geometry data (revision) or
    appearance changed (their mesh must be rebuilt or re-picked from the cache);
    ``relit``: instances whose ``lights``, ``fog`` or ``model_clip`` changed (uniforms only);
    ``environment``: the lights, fogs or backgrounds themselves changed.
    An instance appears in at most one of added/removed, and
    ``moved``/``visibility``/``restyled``/``relit`` may overlap.
    """

    added: list = field(default_factory=list)
    removed: list = field(default_factory=list)
    moved: list = field(default_factory=list)
    visibility: list = field(default_factory=list)
    restyled: list = field(default_factory=list)
    relit: list = field(default_factory=list)
    environment: bool = False

    def is_empty(self) -> bool:
        return not (
            self.added or self.removed or self.moved or self.visibility or self.restyled or self.relit
            or self.environment
        )


@dataclass(frozen=True)
class CameraData:
    """Java3D's effective camera for one canvas (Java3D's ``CanvasViewCache``), ready for pyrender.

    ``projection`` is "perspective" or "parallel".  Perspective: ``yfov``
    (vertical, radians, = 2·atan(tan(fov/2)·H/W)) and ``aspect`` = W/H.
    Parallel: ``xmag`` = 1 and ``ymag`` = H/W in ViewPlatform units (scaled by
    the ViewPlatform's world scale).  ``znear``/``zfar`` are in virtual-world
    units.  ``pose`` is the (4, 4) camera-to-world matrix (the ViewPlatform's
    local-to-vworld; the camera looks down its -Z with +Y up).  ``width`` and
    ``height`` are the canvas size in pixels; ``antialias`` is the View's
    scene antialiasing flag.  ``background`` is the clear colour used when no
    Background node is active.  ``transparency_sort`` is the View's
    transparencySortingPolicy (TRANSPARENCY_SORT_NONE=0, _GEOMETRY=1) and
    ``depth_freeze_transparent`` its depthBufferFreezeTransparent flag.
    ``activation`` is the ViewPlatform's activation sphere in world
    coordinates ``(x, y, z, radius)`` (Background selection), or None: then
    the eye position with Java3D's default radius 62 is used.  ``matrix``, when not None, is the
    projection of an off-axis frustum (a stereo eye, an eye not over the window centre): camera
    coordinates to OpenGL clip coordinates; the backend uses it instead of ``yfov``/``aspect`` or
    ``xmag``/``ymag``.  ``physical_width`` is the canvas width in metres (Canvas3D
    ``getPhysicalWidth``: OrientedShape3D constant scale), or None: the pixel width at 90 dpi.
    """

    projection: str
    yfov: float
    aspect: float
    xmag: float
    ymag: float
    znear: float
    zfar: float
    pose: np.ndarray
    width: int
    height: int
    antialias: bool = False
    background: tuple[float, float, float] = (0.0, 0.0, 0.0)
    transparency_sort: int = 0
    depth_freeze_transparent: bool = True
    activation: tuple | None = None
    matrix: np.ndarray | None = None  # an off-axis projection (camera coordinates to clip), or None
    physical_width: float | None = None  # the canvas width in metres (OrientedShape3D constant scale)


@dataclass(frozen=True)
class LightData:
    """One enabled light instance in world coordinates, ready for the fixed-function lighting model.

    ``kind`` is "ambient", "directional", "point" or "spot".  ``color`` is the
    light colour; ``position`` (point/spot) the world position; ``direction``
    (directional/spot) the world unit vector the light travels along;
    ``attenuation`` ``(constant, linear, quadratic)`` for distances in world
    units (Java3D's coefficients divided by the light's local-to-world scale
    and its square); ``spread`` the spot half-angle in radians (π = no cone)
    and ``concentration`` the spot exponent.
    """

    key: tuple
    kind: str
    color: tuple[float, float, float]
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    spread: float = float(np.float32(np.pi))
    concentration: float = 0.0


@dataclass(frozen=True)
class FogData:
    """One fog instance: ``kind`` "linear" (``front``, ``back``) or "exponential" (``density``).

    Distances are in world units (the fog's local distances times its
    local-to-world scale; the density divided by it), measured along the
    view axis.
    """

    key: tuple
    kind: str
    color: tuple[float, float, float]
    front: float = 0.1
    back: float = 1.0
    density: float = 1.0


@dataclass(frozen=True)
class BackgroundData:
    """A Background instance that could be active: its colour, image and world application region.

    ``image`` is the ImageComponent2D (or None), ``image_revision`` its
    revision, ``scale_mode`` a Background SCALE_* constant; ``region`` is the
    application region in world coordinates (a Bounds).
    ``geometry``: the background geometry branch as :class:`DrawItem` records whose ``world`` is the
    shape's matrix within the branch (Java3D's unit-sphere background space, drawn with the view's
    rotation only), in scene order; their ``lights`` / ``fog`` keys refer to ``lights`` / ``fogs``
    (the branch's own LightData / FogData, in background space).
    """

    key: tuple
    color: tuple[float, float, float]
    region: object
    image: object = None
    image_revision: int = 0
    scale_mode: int = 0
    geometry: tuple = field(default=(), compare=False)  # background geometry (DrawItem records)
    lights: dict = field(default_factory=dict, compare=False)
    fogs: dict = field(default_factory=dict, compare=False)


@dataclass(frozen=True)
class ClipData:
    """A Clip instance that could be active: its back distance in world units and world application region."""

    key: tuple
    back_distance: float
    region: object


@dataclass(frozen=True)
class ModelClipData:
    """A ModelClip instance that clips something: its six planes in world coordinates and their enables.

    ``planes``: six ``(a, b, c, d)``, Java3D's sense: a world point ``(x, y, z)`` is kept where
    ``a x + b y + c z + d <= 0`` for every enabled plane (the node's local planes carried by the inverse
    transpose of its local-to-vworld); ``enables``: six bools, at least one True.
    """

    key: tuple
    planes: tuple
    enables: tuple


@dataclass
class Environment:
    """The lights, fogs and backgrounds of a universe, as the draw items reference them.

    ``lights`` and ``fogs`` map keys (Link ids on the path, then the node's
    id) to :class:`LightData` / :class:`FogData` of the instances that can
    act (lights enabled and not switched off, with a region); ``backgrounds``
    lists the candidate :class:`BackgroundData`, ``clips`` the candidate :class:`ClipData`;
    ``model_clips`` maps keys to the :class:`ModelClipData` of the ModelClips that can clip (a region, a
    plane enabled, not switched off; ``DrawItem.model_clip`` names one); ``revision`` grows with every change.
    """

    lights: dict = field(default_factory=dict)
    fogs: dict = field(default_factory=dict)
    backgrounds: list = field(default_factory=list)
    clips: list = field(default_factory=list)  # candidate ClipData
    model_clips: dict = field(default_factory=dict)  # key -> ModelClipData
    revision: int = 0
