"""Write a scene graph to a glTF 2.0 binary (GLB): ``write_glb(source, path, *, seconds=None, fps=30)``.

The container and its JSON are written here with numpy + json (no third-party glTF writer); the graph is
read through the render contract (``render_children``, ``render_selected``, ``render_matrix``,
``render_shared``, ``render_parts``, ``render_arrays``, ``render_data``, ``render_level_rgba``), so no
capability bit is needed and a live graph can be written as it is now.

What maps to what
    * Every Group (BranchGroup, OrderedGroup, SharedGroup, Switch, TransformGroup) is a glTF node named
      ``getName()`` (no name when unnamed), children in index order.  A TransformGroup's transform is
      its ``matrix`` (identity: none); an animated one gets ``translation`` / ``rotation`` / ``scale``.
      A Switch keeps only its selected children.  A Link is a node holding a fresh copy of the nodes of
      its SharedGroup (glTF nodes have one parent); their meshes are shared, so the SharedGroup is
      instanced.
    * A Shape3D is a node with a mesh, one primitive per GeometryArray (points, lines, triangles: strips,
      fans and quads as the library splits them into triangles).  A geometry shared by several Shape3Ds
      with the same appearance is one glTF mesh used by several nodes; its accessors are shared even
      when the appearances differ.  Attributes: POSITION (min / max), NORMAL (normalised), TEXCOORD_0
      (texture unit 0's coordinate set, ``v = 1 - t``: Java3D's t = 0 is the bottom of the image, glTF's
      v = 0 its top row), COLOR_0 (VEC3 / VEC4), all float32; indices uint16 or uint32.
    * A Java3D Material with lighting enabled becomes a pbrMetallicRoughness material: baseColor =
      diffuse (white when the geometry has per-vertex colours, which replace the diffuse colour as in
      Java3D), emissive = emissive colour, metallic 0, roughness = ``(2 / (shininess + 2)) ** 0.25``
      (the Blinn-Phong exponent n as a GGX alpha = sqrt(2 / (n + 2)), and glTF's alpha = roughness^2).
      Ambient and specular colours are dropped.  Without a lit Material the shape is drawn unlit
      (``KHR_materials_unlit``) in its ColoringAttributes colour, its vertex colours, or white.  A
      PBRMaterial is written as it is (an emissive above 1 through ``KHR_materials_emissive_strength``).
      TransparencyAttributes (mode other than NONE, transparency > 0): alphaMode BLEND with alpha
      1 - transparency.  PolygonAttributes CULL_NONE: doubleSided.  An enabled, complete Texture2D
      (unit 0): its base level as a PNG in the BIN chunk, top row first, with a sampler mirroring the
      boundary modes (WRAP -> REPEAT, every clamp -> CLAMP_TO_EDGE) and the filters; the REPLACE or
      DECAL texture mode (Java3D's default) is written unlit with a white base colour.
    * DirectionalLight, PointLight and SpotLight (enabled) are ``KHR_lights_punctual`` lights on a node
      of their own under their parent, turned so that the node's -Z is the light's direction.  A
      SpotLight's spread angle is ``outerConeAngle`` (spread above pi/2: a point light).
    * With ``seconds``, the transforms every Behavior writes are sampled (see :func:`write_glb`) and
      written as one LINEAR animation.

Not written (left out without a word): AmbientLight (glTF has none), light attenuation, scopes and
influencing bounds, Fog, Background, Sound, ViewPlatform, BoundingLeaf, Behaviors themselves,
TexCoordGeneration, texture transforms, texture units beyond 0, Texture3D / TextureCubeMap, polygon
modes LINE / POINT, line and point attributes, and the STEP-like discontinuities of a
SwitchValueInterpolator or of colour / transparency interpolators (only transforms are animated).

Refused (:class:`ExportError`, naming the node; nothing is written): a TransformGroup whose transform is
not affine or, since glTF requires every node matrix to be decomposable to TRS, has a shear; an animated
one whose sampled transform has a shear at some time; a CULL_FRONT appearance; ``seconds`` with a live
source or a compiled one that is not a parentless BranchGroup.
"""

from __future__ import annotations

import io
import json
import math
import os
import struct
import tempfile
from pathlib import Path

import numpy as np

from ..components.appearance import PolygonAttributes, TransparencyAttributes
from ..components.geometry_array import GeometryArray
from ..components.image_component import ImageComponent, ImageComponent2D
from ..components.texture import Texture, Texture2D, TextureAttributes
from ..core.scene_graph_object import describe
from ..exceptions import IllegalStateException
from ..math.transform3d import Transform3D
from ..nodes.group import BranchGroup, Group
from ..nodes.leaf import Link, Shape3D
from ..nodes.light import DirectionalLight, PointLight, SpotLight
from ..nodes.node import Node
from ..nodes.switch import Switch
from ..nodes.transform_group import TransformGroup
from ..utils.universe import SimpleUniverse
from ..view.canvas import Canvas3D
from .base import Scene

__all__ = ["ExportError", "write_glb"]

_FLOAT, _USHORT, _UINT = 5126, 5123, 5125
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_MODES = {"point": 0, "line": 1, "polygon": 4}
_REPEAT, _CLAMP_TO_EDGE = 10497, 33071
_NEAREST, _LINEAR = 9728, 9729
_MIN_FILTERS = {Texture.BASE_LEVEL_POINT: _NEAREST, Texture.MULTI_LEVEL_POINT: 9984,
                Texture.MULTI_LEVEL_LINEAR: 9987}  # anything else: LINEAR, as the renderer does
_UNLIT, _LIGHTS = "KHR_materials_unlit", "KHR_lights_punctual"
_EMISSIVE_STRENGTH = "KHR_materials_emissive_strength"
_TOLERANCE = 1e-6


class ExportError(ValueError):
    """What glTF cannot hold (a non-affine or sheared transform, ...): the message names the node."""


def write_glb(source, path, *, seconds: float | None = None, fps: float = 30) -> Path:
    """Write ``source`` (a Node, or a loader's Scene: its scene group) to ``path`` as a GLB; return the path.

    Parameters
    ----------
    source : Node or Scene
        The root of what to write (it becomes the glTF scene's one root node).
    path : str or os.PathLike
        The file to write; written to a temporary file first, so a refused export leaves nothing.
    seconds : float, optional
        Sample the behaviors for this long and write the transforms they change as an animation.  The
        source is put in a fresh SimpleUniverse (an off-screen canvas that is never drawn, its
        ViewPlatform's activation radius made huge so every scheduling region is active) whose
        ManualClock is stepped at ``1 / fps`` from 0 to ``seconds`` (``set_time``, then
        ``process_behaviors()``), each TransformGroup's transform recorded after each step.  A source
        that is neither live nor compiled is copied first (``cloneTree``) and is not touched.  A
        compiled parentless BranchGroup (cloneTree refuses compiled graphs) is attached itself, then
        detached and every transform the behaviors changed is set back; what stays changed is the
        behaviors' own state (an interpolator's last Alpha value, the clock its Alpha reads).  A live
        source is refused: write it without ``seconds`` (its current state) or detach it first.
    fps : float
        Samples per second (default 30).

    Raises
    ------
    ExportError
        For what glTF cannot hold (see the module docstring), naming the node.
    IllegalStateException
        For ``seconds`` with a live source.
    """
    root = source.get_scene_group() if isinstance(source, Scene) else source
    if not isinstance(root, Node):
        raise TypeError(f"write_glb takes a Node or a Scene, got {type(source).__name__}")
    animation = None
    if seconds is not None:
        animation = sample_transforms(root, float(seconds), float(fps))
    writer = _GlbWriter(animation)
    writer.json["scenes"] = [{"nodes": [writer.node(root)]}]
    writer.write_animation()
    data = writer.glb()
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=path.name, suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    return path


# -- transforms ------------------------------------------------------------------------------------
def decompose(matrix: np.ndarray, what: str):
    """``(translation, rotation xyzw, scale)`` of an affine, shear-free (4, 4) matrix; ExportError otherwise."""
    m = np.asarray(matrix, np.float64)
    if not np.allclose(m[3], (0.0, 0.0, 0.0, 1.0), atol=1e-9):
        raise ExportError(f"{what}: the transform is not affine (last row {m[3].tolist()}); glTF cannot hold it")
    a = m[:3, :3]
    scale = np.linalg.norm(a, axis=0)
    gram = a.T @ a
    off = gram - np.diag(np.diag(gram))
    if np.abs(off).max() > _TOLERANCE * max(float(scale.max()) ** 2, 1e-300):
        raise ExportError(f"{what}: the transform has a shear, which glTF's translation/rotation/scale cannot hold")
    rot = np.zeros((3, 3))
    ok = scale > 1e-12 * max(float(scale.max()), 1e-300)
    rot[:, ok] = a[:, ok] / scale[ok]
    rot = _complete_rotation(rot, ok)
    if np.linalg.det(rot) < 0:
        rot[:, 0], scale[0] = -rot[:, 0], -scale[0]
    return m[:3, 3].copy(), quaternion(rot), scale


def _complete_rotation(rot: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """Fill the columns of zero scale so that ``rot`` is orthonormal."""
    if ok.all():
        return rot
    if not ok.any():
        return np.eye(3)
    if ok.sum() == 1:
        i = int(np.flatnonzero(ok)[0])
        helper = np.eye(3)[int(np.argmin(np.abs(rot[:, i])))]
        j, k = (i + 1) % 3, (i + 2) % 3
        rot[:, j] = np.cross(rot[:, i], helper)
        rot[:, j] /= np.linalg.norm(rot[:, j])
        rot[:, k] = np.cross(rot[:, i], rot[:, j])
        return rot
    i = int(np.flatnonzero(~ok)[0])
    rot[:, i] = np.cross(rot[:, (i + 1) % 3], rot[:, (i + 2) % 3])
    return rot


def quaternion(rot: np.ndarray) -> np.ndarray:
    """The unit quaternion (x, y, z, w) of a rotation matrix, w >= 0."""
    r = rot
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
    elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        q = [0.25 * s, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s, (r[2, 1] - r[1, 2]) / s]
    elif r[1, 1] > r[2, 2]:
        s = 2.0 * math.sqrt(1.0 + r[1, 1] - r[0, 0] - r[2, 2])
        q = [(r[0, 1] + r[1, 0]) / s, 0.25 * s, (r[1, 2] + r[2, 1]) / s, (r[0, 2] - r[2, 0]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + r[2, 2] - r[0, 0] - r[1, 1])
        q = [(r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, 0.25 * s, (r[1, 0] - r[0, 1]) / s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return -q if q[3] < 0 else q


def _turn_minus_z_to(direction) -> list[float] | None:
    """The rotation (xyzw) taking -Z to ``direction``, or None when that is -Z already."""
    d = np.asarray(direction, np.float64)
    n = np.linalg.norm(d)
    if n == 0:
        return None
    d = d / n
    v, c = np.cross((0.0, 0.0, -1.0), d), -d[2]
    if c > 1 - 1e-12:
        return None
    if c < -1 + 1e-12:
        return [1.0, 0.0, 0.0, 0.0]  # half a turn about X
    q = np.array([*v, 1.0 + c])
    return (q / np.linalg.norm(q)).tolist()


# -- sampling the behaviors ----------------------------------------------------------------------------
def sample_transforms(root: Node, seconds: float, fps: float):
    """``(times in s, {source TransformGroup: (n, 4, 4) matrices})`` for the transforms that behaviors change."""
    if not (seconds >= 0 and math.isfinite(seconds)) or not (fps > 0 and math.isfinite(fps)):
        raise ValueError(f"write_glb: seconds must be >= 0 and fps > 0, got seconds={seconds}, fps={fps}")
    times = np.arange(0.0, seconds + 0.5 / fps, 1.0 / fps)
    times = times[times <= seconds + 1e-9]
    if times[-1] < seconds - 1e-9:
        times = np.append(times, seconds)
    branch, mapping = _sampling_graph(root)
    canvas = Canvas3D(SimpleUniverse.get_preferred_configuration(), True)
    canvas.set_off_screen_buffer(ImageComponent2D(ImageComponent.FORMAT_RGB, 1, 1))
    universe = SimpleUniverse(canvas)
    universe.get_viewing_platform().get_view_platform().set_activation_radius(1e30)
    groups = list(mapping)
    before = {tg: tg.render_matrix().copy() for tg in groups}
    records = np.zeros((len(groups), len(times), 4, 4))
    try:
        universe.add_branch_graph(branch)
        clock = universe.get_clock()
        for step, t in enumerate(times):
            clock.set_time(float(t) * 1000.0)
            universe.process_behaviors()
            for g, tg in enumerate(groups):
                records[g, step] = tg.render_matrix()
    finally:
        universe.cleanup()
        for tg in groups:  # the source's own groups (a compiled source, SharedGroups) are set back
            if mapping[tg] is tg and not np.array_equal(tg.render_matrix(), before[tg]):
                tg.set_transform(Transform3D(before[tg].copy()))
    moved = {}
    for g, tg in enumerate(groups):
        if np.abs(records[g] - before[tg]).max(initial=0.0) > 0:
            moved.setdefault(mapping[tg], records[g])
    return times, moved


def _sampling_graph(root: Node):
    """``(branch to attach, {its TransformGroup: the source's})``: a copy, or the compiled source itself."""
    if root.is_live():
        raise IllegalStateException(
            f"write_glb(seconds=...): {describe(root)} is live, its behaviors run in its own universe: "
            "write it without seconds (its current state) or detach it first"
        )
    if root.is_compiled():
        if not isinstance(root, BranchGroup) or root.render_parent() is not None:
            raise ExportError(
                f"write_glb(seconds=...): {describe(root)} is compiled and not a parentless BranchGroup: "
                "cloneTree refuses it and it cannot be attached to a universe"
            )
        mapping: dict = {}
        _pair(root, root, mapping)
        return root, mapping
    copy = root.clone_tree()
    mapping = {}
    _pair(copy, root, mapping)
    if not isinstance(copy, BranchGroup):
        branch = BranchGroup()
        branch.add_child(copy)
        copy = branch
    return copy, mapping


def _pair(copy, original, mapping: dict) -> None:
    """Map each TransformGroup below ``copy`` to the one at the same place below ``original``."""
    if isinstance(copy, TransformGroup):
        mapping[copy] = original
    if isinstance(copy, Link):
        shared = copy.render_shared()
        if shared is not None:
            _pair(shared, shared, mapping)
    elif isinstance(copy, Group):
        for a, b in zip(copy.render_children(), original.render_children()):
            if a is not None and b is not None:
                _pair(a, b, mapping)


# -- the writer ------------------------------------------------------------------------------------
class _GlbWriter:
    """The glTF JSON and its BIN buffer, filled one scene-graph node at a time."""

    def __init__(self, animation) -> None:
        self.json: dict = {"asset": {"version": "2.0", "generator": "scenegraph.loaders.export"}, "scene": 0,
                           "nodes": [], "meshes": [], "accessors": [], "bufferViews": [], "materials": [],
                           "textures": [], "images": [], "samplers": []}
        self.bin = bytearray()
        self.used: set[str] = set()
        self.times, self.moved = animation if animation is not None else (None, {})
        self.instances: dict = {}  # TransformGroup -> [node indices]
        self._meshes: dict = {}
        self._primitives: dict = {}
        self._materials: dict = {}
        self._textures: dict = {}
        self._lights: list = []

    # -- buffers and accessors -------------------------------------------------------------------
    def view(self, data: bytes, target: int | None = None) -> int:
        self.bin.extend(b"\0" * (-len(self.bin) % 4))
        entry = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            entry["target"] = target
        self.bin.extend(data)
        self.json["bufferViews"].append(entry)
        return len(self.json["bufferViews"]) - 1

    def accessor(self, array: np.ndarray, kind: str, target: int | None = None, bounds: bool = False) -> int:
        if array.dtype.kind == "f":
            array, ctype = np.ascontiguousarray(array, np.float32), _FLOAT
        else:
            small = array.size == 0 or int(array.max()) < 65535
            array, ctype = np.ascontiguousarray(array, np.uint16 if small else np.uint32), _USHORT if small else _UINT
        entry = {"bufferView": self.view(array.tobytes(), target), "componentType": ctype,
                 "count": int(array.shape[0]), "type": kind}
        if bounds and len(array):
            flat = array.reshape(len(array), -1)
            entry["min"], entry["max"] = flat.min(axis=0).tolist(), flat.max(axis=0).tolist()
        self.json["accessors"].append(entry)
        return len(self.json["accessors"]) - 1

    # -- nodes -----------------------------------------------------------------------------------
    def add_node(self, entry: dict) -> int:
        self.json["nodes"].append(entry)
        return len(self.json["nodes"]) - 1

    def node(self, node) -> int | None:
        """The glTF node of ``node`` (with its subtree), or None for what glTF does not hold."""
        if isinstance(node, Group):
            return self.group(node)
        if isinstance(node, Link):
            entry = _named(node)
            shared = node.render_shared()
            child = self.node(shared) if shared is not None else None
            if child is not None:
                entry["children"] = [child]
            return self.add_node(entry)
        if isinstance(node, Shape3D):
            entry = _named(node)
            mesh = self.mesh(node)
            if mesh is not None:
                entry["mesh"] = mesh
            return self.add_node(entry)
        if isinstance(node, (DirectionalLight, PointLight)):
            return self.light(node)
        return None

    def group(self, group: Group) -> int:
        entry = _named(group)
        if isinstance(group, TransformGroup):
            entry.update(self.transform(group))
        index = self.add_node(entry)
        if isinstance(group, TransformGroup):
            self.instances.setdefault(group, []).append(index)
        kids = group.render_selected() if isinstance(group, Switch) else group.render_children()
        children = [self.node(child) for child in kids if child is not None]
        children = [c for c in children if c is not None]
        if children:
            entry["children"] = children
        return index

    def transform(self, tg: TransformGroup) -> dict:
        matrix = tg.render_matrix()
        t, r, s = decompose(matrix, describe(tg))
        if tg in self.moved:
            return {"translation": t.tolist(), "rotation": r.tolist(), "scale": s.tolist()}
        if np.array_equal(matrix, np.eye(4)):
            return {}
        return {"matrix": matrix.T.reshape(-1).tolist()}  # column-major

    def light(self, light) -> int | None:
        data = light.render_data()
        if not data["enable"]:
            return None
        entry = _named(light)
        spec: dict = {"color": [float(c) for c in data["color"]], "intensity": 1.0}
        if isinstance(light, SpotLight) and data["spread_angle"] <= math.pi / 2:
            spec["type"] = "spot"
            spec["spot"] = {"innerConeAngle": 0.0, "outerConeAngle": max(float(data["spread_angle"]), 1e-6)}
        else:
            spec["type"] = "point" if isinstance(light, PointLight) else "directional"
        if spec["type"] != "point":
            rotation = _turn_minus_z_to(data["direction"])
            if rotation is not None:
                entry["rotation"] = rotation
        if isinstance(light, PointLight) and any(data["position"]):
            entry["translation"] = [float(v) for v in data["position"]]
        if light.get_name():
            spec["name"] = light.get_name()
        self._lights.append(spec)
        self.used.add(_LIGHTS)
        entry["extensions"] = {_LIGHTS: {"light": len(self._lights) - 1}}
        return self.add_node(entry)

    # -- meshes ----------------------------------------------------------------------------------
    def mesh(self, shape: Shape3D) -> int | None:
        geometries, appearance = shape.render_parts()
        geometries = [g for g in geometries if isinstance(g, GeometryArray)]
        parts = [(g, self.primitive(g)) for g in geometries]
        parts = [(g, p) for g, p in parts if p is not None]
        if not parts:
            return None
        key = (tuple(id(g) for g, _ in parts), id(appearance))
        if key not in self._meshes:
            primitives = []
            for _, (attributes, prim) in parts:
                prim = dict(prim)
                prim["material"] = self.material(shape, appearance, "COLOR_0" in attributes, "TEXCOORD_0" in attributes)
                primitives.append(prim)
            mesh = {"primitives": primitives}
            if shape.get_name():
                mesh["name"] = shape.get_name()
            self.json["meshes"].append(mesh)
            self._meshes[key] = (len(self.json["meshes"]) - 1, [g for g, _ in parts], appearance)
        return self._meshes[key][0]

    def primitive(self, geometry: GeometryArray):
        """``(attributes, primitive dict)`` of a geometry, shared by every mesh using it; None when empty."""
        if id(geometry) in self._primitives:
            return self._primitives[id(geometry)][0]
        ra = geometry.render_arrays()
        arrays, prims = ra["arrays"], ra["primitives"]
        result = None
        if arrays["coords"] is not None and prims.size:
            indices = prims.reshape(-1)
            if ra["vertex_map"] is not None:
                indices = ra["vertex_map"][indices]
            attributes = self.attributes(arrays, ra["texcoord_map"])
            prim = {"attributes": attributes, "mode": _MODES[ra["kind"]],
                    "indices": self.accessor(indices.astype(np.int64), "SCALAR", _ELEMENT_ARRAY_BUFFER)}
            result = (attributes, prim)
        self._primitives[id(geometry)] = (result, geometry)  # the geometry kept alive: its id stays unique
        return result

    def attributes(self, arrays: dict, texcoord_map) -> dict:
        out = {"POSITION": self.accessor(arrays["coords"], "VEC3", _ARRAY_BUFFER, bounds=True)}
        normals = arrays["normals"]
        if normals is not None:
            normals = np.asarray(normals, np.float64)
            length = np.linalg.norm(normals, axis=1, keepdims=True)
            normals = np.where(length > 1e-12, normals / np.where(length > 1e-12, length, 1.0), (0.0, 0.0, 1.0))
            out["NORMAL"] = self.accessor(normals, "VEC3", _ARRAY_BUFFER)
        sets = arrays["texcoords"]
        unit0 = texcoord_map[0] if texcoord_map else 0
        if 0 <= unit0 < len(sets) and sets[unit0] is not None:
            st = np.asarray(sets[unit0], np.float64)[:, :2].copy()
            st[:, 1] = 1.0 - st[:, 1]  # Java3D t = 0 is the image's bottom row, glTF v = 0 its top row
            out["TEXCOORD_0"] = self.accessor(st, "VEC2", _ARRAY_BUFFER)
        colors = arrays["colors"]
        if colors is not None:
            out["COLOR_0"] = self.accessor(np.clip(colors, 0.0, 1.0), "VEC4" if colors.shape[1] == 4 else "VEC3",
                                           _ARRAY_BUFFER)
        return out

    # -- materials -------------------------------------------------------------------------------
    def material(self, shape, appearance, has_colors: bool, has_texcoords: bool) -> int:
        key = (id(appearance), has_colors, has_texcoords)
        if key not in self._materials:
            slots = appearance.render_data() if appearance is not None else {}
            if slots.get("pbr_material") is not None:
                entry = self.pbr(slots["pbr_material"], has_texcoords)
            else:
                entry = self.fixed_function(shape, slots, has_colors, has_texcoords)
            if appearance is not None and appearance.get_name():
                entry["name"] = appearance.get_name()
            self.json["materials"].append(entry)
            self._materials[key] = (len(self.json["materials"]) - 1, appearance)
        return self._materials[key][0]

    def fixed_function(self, shape, slots: dict, has_colors: bool, has_texcoords: bool) -> dict:
        """Java3D's Material / ColoringAttributes / TransparencyAttributes / PolygonAttributes / texture."""
        material = slots.get("material")
        m = material.render_data() if material is not None else None
        lit = m is not None and m["lighting_enable"]
        pbr: dict = {"metallicFactor": 0.0}
        entry: dict = {"pbrMetallicRoughness": pbr}
        if lit:
            rgb = [1.0, 1.0, 1.0] if has_colors else [float(c) for c in m["diffuse"]]
            pbr["roughnessFactor"] = (2.0 / (float(m["shininess"]) + 2.0)) ** 0.25
            if any(m["emissive"]):
                entry["emissiveFactor"] = [float(c) for c in m["emissive"]]
        else:
            coloring = slots.get("coloring_attributes")
            rgb = [float(c) for c in coloring.render_data()["color"]] if coloring and not has_colors else [1.0] * 3
        alpha = _alpha(slots.get("transparency_attributes"))
        texture, mode = _texture_unit0(slots)
        if texture is not None and has_texcoords:
            pbr["baseColorTexture"] = {"index": self.texture(texture)}
            if mode in (TextureAttributes.REPLACE, TextureAttributes.DECAL):
                rgb, lit = [1.0, 1.0, 1.0], False
        pbr["baseColorFactor"] = [*rgb, alpha]
        if alpha < 1.0:
            entry["alphaMode"] = "BLEND"
        if not lit:
            entry["extensions"] = {_UNLIT: {}}
            entry.pop("emissiveFactor", None)
            self.used.add(_UNLIT)
        polygon = slots.get("polygon_attributes")
        cull = polygon.render_data()["cull_face"] if polygon is not None else PolygonAttributes.CULL_BACK
        if cull == PolygonAttributes.CULL_FRONT:
            raise ExportError(f"{describe(shape)}: PolygonAttributes CULL_FRONT: glTF can cull only back faces")
        if cull == PolygonAttributes.CULL_NONE:
            entry["doubleSided"] = True
        return entry

    def pbr(self, material, has_texcoords: bool) -> dict:
        """A PBRMaterial, field by field."""
        d = material.render_data()
        pbr = {"baseColorFactor": [float(c) for c in d["base_color"]], "metallicFactor": float(d["metallic"]),
               "roughnessFactor": float(d["roughness"])}
        entry: dict = {"pbrMetallicRoughness": pbr, "alphaMode": d["alpha_mode"]}
        emissive = [float(c) for c in d["emissive"]]
        strength = max(emissive)
        if strength > 1.0:
            entry["extensions"] = {_EMISSIVE_STRENGTH: {"emissiveStrength": strength}}
            emissive = [c / strength for c in emissive]
            self.used.add(_EMISSIVE_STRENGTH)
        if strength > 0:
            entry["emissiveFactor"] = emissive
        if d["alpha_mode"] == "MASK":
            entry["alphaCutoff"] = float(d["alpha_cutoff"])
        if d["double_sided"]:
            entry["doubleSided"] = True
        if has_texcoords:
            for stem, holder, key in (("base_color_texture", pbr, "baseColorTexture"),
                                      ("metallic_roughness_texture", pbr, "metallicRoughnessTexture"),
                                      ("normal_texture", entry, "normalTexture"),
                                      ("occlusion_texture", entry, "occlusionTexture"),
                                      ("emissive_texture", entry, "emissiveTexture")):
                texture = d[stem]
                if isinstance(texture, Texture2D) and texture.render_data()["complete"]:
                    holder[key] = {"index": self.texture(texture)}
            if "normalTexture" in entry:
                entry["normalTexture"]["scale"] = float(d["normal_scale"])
            if "occlusionTexture" in entry:
                entry["occlusionTexture"]["strength"] = float(d["occlusion_strength"])
        return entry

    def texture(self, texture: Texture2D) -> int:
        if id(texture) not in self._textures:
            d = texture.render_data()
            rgba = texture.render_level_rgba(d["base_level"])[::-1]  # bottom row first -> top row first
            image = {"bufferView": self.view(_png(rgba)), "mimeType": "image/png"}
            if d["images"] and d["images"][0] is not None and d["images"][0].get_name():
                image["name"] = d["images"][0].get_name()
            self.json["images"].append(image)
            wrap = {Texture.WRAP: _REPEAT}
            self.json["samplers"].append({
                "magFilter": _NEAREST if d["mag_filter"] == Texture.BASE_LEVEL_POINT else _LINEAR,
                "minFilter": _MIN_FILTERS.get(d["min_filter"], _LINEAR),
                "wrapS": wrap.get(d["boundary_mode_s"], _CLAMP_TO_EDGE),
                "wrapT": wrap.get(d["boundary_mode_t"], _CLAMP_TO_EDGE)})
            self.json["textures"].append({"sampler": len(self.json["samplers"]) - 1,
                                          "source": len(self.json["images"]) - 1})
            self._textures[id(texture)] = (len(self.json["textures"]) - 1, texture)
        return self._textures[id(texture)][0]

    # -- animation -------------------------------------------------------------------------------
    def write_animation(self) -> None:
        if self.times is None:
            return
        samplers, channels = [], []
        times = self.accessor(self.times, "SCALAR", bounds=True)
        for tg, matrices in self.moved.items():
            nodes = self.instances.get(tg)
            if not nodes:
                continue  # not written (under an unselected Switch child)
            t, r, s = _channels(matrices, self.times, describe(tg))
            for path, values, kind in (("translation", t, "VEC3"), ("rotation", r, "VEC4"), ("scale", s, "VEC3")):
                samplers.append({"input": times, "output": self.accessor(values, kind), "interpolation": "LINEAR"})
                for node in nodes:
                    channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})
        if channels:
            self.json["animations"] = [{"name": "behaviors", "samplers": samplers, "channels": channels}]

    # -- the container ---------------------------------------------------------------------------
    def glb(self) -> bytes:
        doc = {k: v for k, v in self.json.items() if v != []}
        if self._lights:
            doc["extensions"] = {_LIGHTS: {"lights": self._lights}}
        if self.used:
            doc["extensionsUsed"] = sorted(self.used)
        if self.bin:
            self.bin.extend(b"\0" * (-len(self.bin) % 4))
            doc["buffers"] = [{"byteLength": len(self.bin)}]
        text = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode("utf-8")
        text += b" " * (-len(text) % 4)
        chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
        if self.bin:
            chunks += struct.pack("<II", len(self.bin), 0x004E4942) + bytes(self.bin)
        return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def _named(node) -> dict:
    name = node.get_name()
    return {"name": name} if name else {}


def _alpha(transparency) -> float:
    if transparency is None:
        return 1.0
    d = transparency.render_data()
    if d["transparency_mode"] == TransparencyAttributes.NONE:
        return 1.0
    return float(min(max(1.0 - float(d["transparency"]), 0.0), 1.0))


def _texture_unit0(slots: dict):
    """``(Texture2D or None, texture mode)`` of texture unit 0, as the renderer picks it."""
    units = slots.get("texture_unit_state")
    if units is not None:
        unit = units[0].render_data() if units and units[0] is not None else {}
        texture, attributes = unit.get("texture"), unit.get("texture_attributes")
    else:
        texture, attributes = slots.get("texture"), slots.get("texture_attributes")
    if not isinstance(texture, Texture2D) or not texture.render_data()["complete"]:
        return None, None
    mode = attributes.render_data()["texture_mode"] if attributes is not None else TextureAttributes.REPLACE
    return texture, mode


def _png(rgba: np.ndarray) -> bytes:
    image = _pil().fromarray(np.ascontiguousarray(rgba, np.uint8), "RGBA")
    out = io.BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def _pil():
    """Pillow's ``Image`` module, imported on first use (a third-party import, not a cycle dodge)."""
    from PIL import Image  # lazy: only textures need Pillow, and it is slow to import

    return Image


def _channels(matrices: np.ndarray, times: np.ndarray, what: str):
    """Translations, rotations (sign kept continuous) and scales of the sampled matrices."""
    t, r, s = (np.zeros((len(matrices), n)) for n in (3, 4, 3))
    for i, m in enumerate(matrices):
        try:
            t[i], r[i], s[i] = decompose(m, what)
        except ExportError as error:
            raise ExportError(f"{error} (animated, at {times[i]:.4g} s)") from None
        if i and np.dot(r[i], r[i - 1]) < 0:
            r[i] = -r[i]
    return t, r, s
