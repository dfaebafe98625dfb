"""Light sets, fog and normal matrices as the Java3D shaders take them (numpy only, no GL).

Java3D sets OpenGL's fixed-function lights in eye coordinates
(``JoglPipeline.updateDirectionalLight/PointLight/SpotLight``): diffuse =
specular = the light colour, ambient black; a directional light's position
is ``(-direction, 0)``; point and spot lights keep their attenuation
``(constant, linear, quadratic)``, spot lights their axis, cut-off
``spreadAngle`` and exponent ``concentration``; directional and point lights
have no cut-off (180°).  AmbientLights are summed into the scene ambient, each
channel clamped to 1.  :func:`pack_lights` does exactly that for one set of
:class:`~scenegraph.render.data.LightData` and a view matrix.

Uniform layout (``j3d.vert``): arrays of :data:`MAX_LIGHTS` entries,
``light_position`` vec4 (eye space; w = 0 for directional, xyz = unit vector
towards the light), ``light_color`` vec3, ``light_attenuation`` vec3,
``light_spot`` vec4 (eye-space unit axis, cos(cut-off) or -2 for none),
``light_exponent`` float; ``scene_ambient`` vec3.  The program drawing a set is made for its
:attr:`LightSet.kinds` (the ``J3D_LIGHTS`` define: each light's code is what its kind needs).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["MAX_LIGHTS", "LightSet", "pack_lights", "normal_matrix", "normal_matrices", "fog_uniforms"]

#: Directional, point and spot lights acting on one shape, all kinds together (ambient lights are
#: summed and do not count).  Java3D's OpenGL pipeline allows 8 (GL_MAX_LIGHTS); 32 lets a shape
#: be lit by 8 or more lights of each kind at once.  Lights beyond this are dropped (in scene order).
MAX_LIGHTS = 32

_NO_CONE = -2.0
_PI_F = float(np.float32(math.pi))


class LightSet:
    """The packed uniforms of one set of lights seen from one view (see the module doc)."""

    __slots__ = ("count", "kinds", "position", "color", "attenuation", "spot", "exponent", "ambient")

    def __init__(self) -> None:
        self.count = 0
        self.kinds = ""  # per light, in order: "D" directional, "P" point (or a spot with no cone), "S" spot
        self.position = np.zeros((MAX_LIGHTS, 4), np.float32)
        self.color = np.zeros((MAX_LIGHTS, 3), np.float32)
        self.attenuation = np.zeros((MAX_LIGHTS, 3), np.float32)
        self.attenuation[:, 0] = 1.0
        self.spot = np.zeros((MAX_LIGHTS, 4), np.float32)
        self.spot[:, 3] = _NO_CONE
        self.exponent = np.zeros(MAX_LIGHTS, np.float32)
        self.ambient = np.zeros(3, np.float32)


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return v / n if n > 0.0 else v


def pack_lights(lights, view: np.ndarray) -> LightSet:
    """Pack ``lights`` (LightData) for the shader, in the eye space of ``view`` (world -> eye, 4x4)."""
    out = LightSet()
    rotation = view[:3, :3]
    ambient = np.zeros(3)
    i = 0
    kinds = []
    for light in lights:
        if light.kind == "ambient":
            ambient += light.color
            continue
        if i == MAX_LIGHTS:
            continue
        out.color[i] = light.color
        if light.kind == "directional":
            out.position[i, :3] = _unit(-(rotation @ np.asarray(light.direction)))
            out.position[i, 3] = 0.0
            kinds.append("D")
        else:
            out.position[i] = view @ np.array([*light.position, 1.0])
            out.attenuation[i] = light.attenuation
            if light.kind == "spot" and light.spread < _PI_F:
                out.spot[i, :3] = _unit(rotation @ np.asarray(light.direction))
                out.spot[i, 3] = math.cos(light.spread)
                out.exponent[i] = light.concentration
                kinds.append("S")
            else:
                kinds.append("P")
        i += 1
    out.count = i
    out.kinds = "".join(kinds)
    out.ambient[:] = np.minimum(ambient, 1.0)
    return out


def normal_matrix(modelview: np.ndarray) -> tuple[np.ndarray, bool]:
    """``(3x3 eye-space normal matrix, normalize?)`` for one modelview matrix: :func:`normal_matrices`."""
    normals, renormalize = normal_matrices(np.eye(4), np.asarray(modelview, np.float64)[None])
    return normals[0], bool(renormalize[0])


def normal_matrices(view: np.ndarray, worlds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The eye-space normal matrices ``(N, 3, 3) float32`` and the normalize flags ``(N,) bool`` of the
    modelviews ``view @ worlds[k]`` (``worlds``: ``(N, 4, 4)`` float64), computed together.

    OpenGL transforms normals by the inverse transpose of the modelview's 3x3;
    Java3D enables GL_RESCALE_NORMAL, which rescales by ``1/|third row of the
    inverse|`` (exact for rotations with a uniform scale, keeping unit normals
    unit).  Under a non-uniform scale the normals are renormalised instead
    (GL_NORMALIZE).  A singular matrix gives zero normals.
    """
    m = (view @ worlds)[:, :3, :3]
    try:
        inverse = np.linalg.inv(m)
        singular = None
    except np.linalg.LinAlgError:  # some are singular: invert the others one by one
        inverse = np.zeros_like(m)
        singular = np.zeros(len(m), bool)
        for k in range(len(m)):
            try:
                inverse[k] = np.linalg.inv(m[k])
            except np.linalg.LinAlgError:
                singular[k] = True
    lengths = np.sqrt((m * m).sum(axis=1))  # column lengths: the scale along each axis
    longest = lengths.max(axis=1)
    uniform = (longest - lengths.min(axis=1)) <= 1e-6 * longest
    third = inverse[:, 2, :]
    row = np.sqrt((third * third).sum(axis=1))
    scale = np.ones(len(m))
    rescaled = uniform & (row > 0.0)
    scale[rescaled] = 1.0 / row[rescaled]
    normals = np.ascontiguousarray(inverse.transpose(0, 2, 1) * scale[:, None, None], np.float32)  # C order
    renormalize = ~uniform
    if singular is not None:
        normals[singular] = 0.0
        renormalize[singular] = False
    return normals, renormalize


def fog_uniforms(fog) -> tuple[int, tuple, tuple]:
    """``(fog_mode, fog_color, fog_params)`` for a FogData (or None: no fog)."""
    if fog is None:
        return 0, (0.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    if fog.kind == "exponential":
        return 2, fog.color, (0.0, 1.0, fog.density)
    return 1, fog.color, (fog.front, fog.back, 0.0)
