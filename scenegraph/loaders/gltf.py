"""``GltfLoader``: glTF 2.0 (``.gltf`` and ``.glb``) into the scene graph (a scenegraph loader, Java3D's interface).

``GltfLoader().load(path)`` returns a :class:`SceneBase` whose scene group (a
BranchGroup) holds one TransformGroup per glTF node of the default scene, in
the file's child order, named with the node's name (``setName``) and holding
the node's local matrix; named nodes are also in ``getNamedObjects()``.

* **Meshes**: one Shape3D per primitive, with indexed geometry
  (``IndexedTriangleArray``, strips, fans, lines, points; a LINE_LOOP becomes an
  IndexedLineArray) holding positions, normals, TEXCOORD_0 and COLOR_0 (RGB or
  RGBA).  glTF's texture origin is the top-left corner, the library's (Java3D's)
  the bottom-left: ``t = 1 - v``.  A mesh used by several nodes shares its
  geometry objects (one per primitive) and its Appearances.
* **Materials**: a :class:`PBRMaterial` per glTF material (glTF's default
  material when a primitive has none) on the Appearance; BLEND also sets
  TransparencyAttributes(BLENDED), doubleSided sets PolygonAttributes(CULL_NONE).
  Textures are decoded through ``_safety.open_image`` and made by TextureLoader
  (non-power-of-two kept, mipmaps when the sampler's minFilter uses them);
  sampler wraps REPEAT -> WRAP, CLAMP_TO_EDGE -> CLAMP_TO_EDGE, MIRRORED_REPEAT
  -> WRAP (there is no mirrored mode); a texture that cannot be read is skipped
  with a LoaderWarning naming it.
* **Cameras** (``LOAD_VIEW_GROUPS``): the camera node's TransformGroup gets a
  ViewPlatform and is a view group (glTF cameras and ViewPlatforms both look
  down -Z).  Its field of view is the horizontal one,
  ``2·atan(aspectRatio·tan(yfov/2))`` (``yfov`` itself when aspectRatio is not
  given).  An orthographic camera has no field of view: it gets Java3D View's
  default, π/4; its ``xmag``/``ymag``/``znear``/``zfar`` are in the
  ViewPlatform's user data (``{"type": "orthographic", ...}``; a perspective
  one's likewise).
* **Lights** (``LOAD_LIGHT_NODES``, KHR_lights_punctual): DirectionalLight,
  PointLight, SpotLight under their node, shining down local -Z.  Colour =
  colour x intensity, each channel clamped to [0, 1] (the fixed-function lights
  take no HDR intensities; glTF's inverse-square fall-off is not reproduced:
  attenuation (1, 0, 0)).  Influencing bounds: a sphere of ``range`` when given,
  else infinite.  Spot spread angle = outerConeAngle, concentration 0.
* **Animations** (``LOAD_BEHAVIOR_NODES``): behaviors made by
  ``gltf_animation.build_animations`` added under the scene group; animated
  nodes' TransformGroups get ALLOW_TRANSFORM_WRITE.  Skins and morph targets:
  the rest pose, with one LoaderWarning.

The file is read by :mod:`._gltf_data` (strict container and accessor
checks), not trimesh: trimesh ignores sparse accessors, drops COLOR_0 when a
material has a texture, and turns Draco meshes it cannot decode into zeros.
Draco and any other ``extensionsRequired`` entry not supported raise
ParsingErrorException naming it; unsupported optional extensions give one
LoaderWarning.  Every failure raises IncorrectFormatException or
ParsingErrorException naming the file; node hierarchies are walked without
recursion.
"""

from __future__ import annotations

import math
import warnings
from itertools import chain, repeat

import numpy as np

from ..bounds import BoundingSphere
from ..components import (
    Appearance, ColoringAttributes, GeometryArray, IndexedLineArray, IndexedLineStripArray, IndexedPointArray,
    IndexedTriangleArray, IndexedTriangleFanArray, IndexedTriangleStripArray, PBRMaterial, PolygonAttributes,
    Texture, TextureAttributes, TransparencyAttributes,
)
from ..math import Color3f, Point3d, Transform3D
from ..math.transform3d import affine_last_row
from ..nodes import BranchGroup, DirectionalLight, PointLight, Shape3D, SpotLight, TransformGroup, ViewPlatform
from ..utils.image.texture_loader import ImageException, TextureLoader
from . import _gltf_data as data
from ._safety import LoaderWarning, open_image, read_bytes, resolve_reference, warn_skipped
from .base import IncorrectFormatException, Loader, LoaderBase, ParsingErrorException, SceneBase

try:  # the animation half is written separately; without it animations are skipped with a warning
    from .gltf_animation import build_animations
except ModuleNotFoundError as _missing:  # pragma: no cover - only while gltf_animation.py is absent
    if _missing.name != f"{__package__}.gltf_animation":
        raise
    build_animations = None

__all__ = ["GltfLoader"]

#: Extensions whose presence changes nothing we cannot read.
_NUMBER_TYPES = frozenset({int, float})
_NO_CHILDREN = ()  # node.get("children", _NO_CHILDREN): the member is absent
SUPPORTED_EXTENSIONS = frozenset({"KHR_lights_punctual", "KHR_mesh_quantization", "KHR_materials_emissive_strength",
                                  "KHR_materials_unlit"})
_DRACO = "KHR_draco_mesh_compression"
_WRAPS = {10497: Texture.WRAP, 33648: Texture.WRAP, 33071: Texture.CLAMP_TO_EDGE}
_MAG = {9728: Texture.BASE_LEVEL_POINT, 9729: Texture.BASE_LEVEL_LINEAR}
_MIN = {9728: Texture.BASE_LEVEL_POINT, 9729: Texture.BASE_LEVEL_LINEAR, 9984: Texture.MULTI_LEVEL_POINT,
        9985: Texture.MULTI_LEVEL_POINT, 9986: Texture.MULTI_LEVEL_LINEAR, 9987: Texture.MULTI_LEVEL_LINEAR}
_ANIMATED_PATHS = ("translation", "rotation", "scale", "weights")
_ORTHOGRAPHIC_FOV = math.pi / 4


class GltfLoader(LoaderBase):
    """A loader of glTF 2.0 files (``.gltf``, ``.glb``): see the module doc for what becomes what.

    ``GltfLoader()`` loads everything; ``GltfLoader(flags)`` lights, view groups and animation
    behaviors only when ``LOAD_LIGHT_NODES``, ``LOAD_VIEW_GROUPS``, ``LOAD_BEHAVIOR_NODES`` are set.
    """

    def load(self, path) -> SceneBase:
        """Read the glTF file at ``path``; IncorrectFormatException / ParsingErrorException name the file."""
        path = self._resolve(path)
        try:
            return _Builder(path, self.get_flags(), self.get_base_path()).build()
        except (IncorrectFormatException, ParsingErrorException, FileNotFoundError):
            raise
        except RecursionError:
            raise ParsingErrorException(f"{path}: nested too deeply to be read") from None
        except MemoryError:
            raise ParsingErrorException(f"{path}: too large to be read (out of memory)") from None
        except Exception as exc:  # a value the scene graph refuses: still a broken glTF file, named
            raise ParsingErrorException(f"{path}: cannot be read as glTF: {type(exc).__name__}: {exc}") from exc


class _MeshParts(list):
    """A mesh's drawable primitives as (geometry, appearance, name); ``deformed``: it has morph targets."""

    deformed = False


class _Builder:
    """One load: the JSON, the buffers, the caches of shared geometry, appearances and textures."""

    def __init__(self, path: str, flags: int, base_path) -> None:
        self.path, self.flags = path, flags
        self.folder = base_path
        self.scene = SceneBase()
        self.mesh_parts: dict[int, _MeshParts] = {}
        self.matrices: dict = {}  # node index -> its row-major matrix, read before the walk
        self.appearances: dict = {}
        self.textures: dict = {}
        self.node_groups: dict[int, TransformGroup] = {}
        self.warned: set = set()

    def fail(self, reason: str):
        return ParsingErrorException(f"{self.path}: {reason}")

    def warn_once(self, key: str, message: str) -> None:
        if key not in self.warned:
            self.warned.add(key)
            warnings.warn(f"{self.path}: {message}", LoaderWarning, stacklevel=5)

    def build(self) -> SceneBase:
        self.gltf, self.buffers = data.read_gltf(self.path)
        self.check_extensions()
        group = BranchGroup()
        self.scene.set_scene_group(group)
        asset = self.gltf.get("asset", {})
        if isinstance(asset.get("copyright"), str):
            self.scene.add_description(asset["copyright"])
        self.animated = self.animated_nodes()
        self.walk(group, self.scene_roots())
        if self.flags & Loader.LOAD_BEHAVIOR_NODES and data.gltf_list(self.gltf, "animations"):
            self.add_animations(group)
        return self.scene

    # -- extensions ------------------------------------------------------------------------------------------
    def check_extensions(self) -> None:
        required = self.string_list("extensionsRequired")
        used = self.string_list("extensionsUsed")
        if _DRACO in required:
            raise self.fail(f"{_DRACO} (Draco mesh compression) is required and there is no Draco decoder")
        unsupported = [name for name in required if name not in SUPPORTED_EXTENSIONS]
        if unsupported:
            raise self.fail(f"required extension(s) not supported: {', '.join(unsupported)}")
        ignored = sorted({name for name in used if name not in SUPPORTED_EXTENSIONS})
        if ignored:
            self.warn_once("extensions", f"optional extension(s) not supported, ignored: {', '.join(ignored)}")

    def string_list(self, key: str) -> list[str]:
        values = data.gltf_list(self.gltf, key)
        if not all(isinstance(v, str) for v in values):
            raise self.fail(f"'{key}' must be an array of strings")
        return values

    # -- the node hierarchy ----------------------------------------------------------------------------------
    def scene_roots(self) -> list[int]:
        scenes = data.gltf_list(self.gltf, "scenes")
        if not scenes:
            children = {c for node in data.gltf_list(self.gltf, "nodes") if isinstance(node, dict)
                        for c in node.get("children", []) if isinstance(c, int)}
            return [i for i in range(len(data.gltf_list(self.gltf, "nodes"))) if i not in children]
        chosen = data.gltf_index(self.gltf, "scenes", self.gltf.get("scene", 0), "'scene'")
        roots = chosen.get("nodes", [])
        if not isinstance(roots, list):
            raise self.fail("a scene's 'nodes' is not an array")
        return roots

    def walk(self, group: BranchGroup, roots: list[int]) -> None:
        """Depth first, without recursion; a node met twice (a cycle, two parents) is an error."""
        seen: set[int] = set()
        stack = [(index, group) for index in reversed(roots)]
        pop, extend, node_group = stack.pop, stack.extend, self.node_group
        nodes = data.gltf_list(self.gltf, "nodes")
        count = len(nodes)
        self.matrices = self.node_matrices(nodes)
        while stack:
            index, parent = pop()
            if type(index) is int and 0 <= index < count and type(nodes[index]) is dict:
                node = nodes[index]
            else:  # the checked lookup, for its message
                node = data.gltf_index(self.gltf, "nodes", index, "a scene or node child")
            if index in seen:
                raise self.fail(f"nodes[{index}] is reached twice (a node cycle, or a node with two parents)")
            seen.add(index)
            tg = node_group(index, node)
            parent._append_fresh_child(tg)  # a fresh node under a group being built: no checks needed
            children = node.get("children", _NO_CHILDREN)
            if children is not _NO_CHILDREN:
                if type(children) is not list:
                    raise self.fail(f"nodes[{index}].children is not an array")
                extend(zip(reversed(children), repeat(tg)))

    def node_group(self, index: int, node: dict) -> TransformGroup:
        tg = self.node_transform_group(index, node)
        self.node_groups[index] = tg
        get = node.get
        name = get("name")
        if type(name) is str and name:
            tg.set_name(name)
            self.scene.add_named_object(name, tg)
        if index in self.animated:
            tg.set_capability(TransformGroup.ALLOW_TRANSFORM_READ)
            tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        if get("mesh") is not None:
            self.add_mesh(tg, index, node)
        if "camera" in node or "extensions" in node:
            self.node_extras(tg, index, node)
        return tg

    def node_extras(self, tg: TransformGroup, index: int, node: dict) -> None:
        """A node's camera and light (what the loader's flags ask for)."""
        if node.get("camera") is not None and self.flags & Loader.LOAD_VIEW_GROUPS:
            self.add_camera(tg, index, node["camera"])
        extensions = node.get("extensions")
        light = extensions.get("KHR_lights_punctual") if isinstance(extensions, dict) else None
        if isinstance(light, dict) and self.flags & Loader.LOAD_LIGHT_NODES:
            self.add_light(tg, index, light.get("light"))

    def node_transform_group(self, index: int, node: dict) -> TransformGroup:
        """The node's TransformGroup, its transform from ``matrix`` or translation/rotation/scale (checked
        here, as TransformGroup would: the group then holds the matrix without copying or checking it)."""
        matrix = node.get("matrix")
        if matrix is not None and index in self.matrices:
            return TransformGroup._adopting(Transform3D._from_affine_array(self.matrices[index]))
        if matrix is not None:
            v = self.numbers(matrix, 16, f"nodes[{index}].matrix")  # column-major
            if not affine_last_row(v[3], v[7], v[11], v[15]):
                raise self.fail(f"nodes[{index}]: its transform is not affine (matrix last row not 0, 0, 0, 1)")
            m = np.array(v, dtype=np.float64).reshape(4, 4).T.copy()
        elif "translation" not in node and "rotation" not in node and "scale" not in node:
            return TransformGroup()
        else:
            what = f"nodes[{index}]"
            tx, ty, tz = self.numbers(node.get("translation", (0, 0, 0)), 3, f"{what}.translation")
            x, y, z, w = self.numbers(node.get("rotation", (0, 0, 0, 1)), 4, f"{what}.rotation")
            sx, sy, sz = self.numbers(node.get("scale", (1, 1, 1)), 3, f"{what}.scale")
            norm = math.sqrt(x * x + y * y + z * z + w * w)
            if norm < 1e-12:
                raise self.fail(f"{what}.rotation is a zero quaternion")
            x, y, z, w = x / norm, y / norm, z / norm, w / norm
            # the unit quaternion's rotation, its columns scaled (finite: |entries| <= 1, finite scales)
            m = np.array([
                (1 - 2 * (y * y + z * z)) * sx, 2 * (x * y - z * w) * sy, 2 * (x * z + y * w) * sz, tx,
                2 * (x * y + z * w) * sx, (1 - 2 * (x * x + z * z)) * sy, 2 * (y * z - x * w) * sz, ty,
                2 * (x * z - y * w) * sx, 2 * (y * z + x * w) * sy, (1 - 2 * (x * x + y * y)) * sz, tz,
                0.0, 0.0, 0.0, 1.0], dtype=np.float64).reshape(4, 4)
        return TransformGroup._adopting(Transform3D._from_affine_array(m))

    def node_matrices(self, nodes: list) -> dict:
        """Every node's ``matrix`` as its own row-major (4, 4) array, read and checked in one step when
        they are all well formed (16 finite numbers, an affine last row); else {} (each is then read
        and checked by itself, when the walk reaches it, for its message)."""
        indices = [i for i, node in enumerate(nodes) if type(node) is dict and node.get("matrix") is not None]
        if not indices:
            return {}
        values = [nodes[i]["matrix"] for i in indices]
        if not all(type(v) is list and len(v) == 16 for v in values):
            return {}
        if not set(map(type, chain.from_iterable(values))) <= _NUMBER_TYPES:
            return {}
        try:
            columns = np.array(values, dtype=np.float64)
        except OverflowError:  # an integer too large for a float
            return {}
        last = columns[:, 3::4]  # the last row of each column-major matrix
        low, high = 1.0 - 1.0e-5, 1.0 + 1.0e-5  # affine_last_row's test, on every matrix at once
        if not (np.isfinite(columns).all() and ((-1.0e-5 < last[:, :3]) & (last[:, :3] < 1.0e-5)).all()
                and ((low < last[:, 3]) & (last[:, 3] < high)).all()):
            return {}
        return dict(zip(indices, columns.reshape(-1, 4, 4).transpose(0, 2, 1).copy()))

    def numbers(self, values, count: int, what: str) -> list:
        """``values`` checked to be a JSON array of ``count`` finite numbers."""
        if (type(values) is not list and type(values) is not tuple) or len(values) != count:
            raise self.fail(f"{what} must be {count} numbers, got {values!r:.80}")
        if not set(map(type, values)) <= _NUMBER_TYPES:  # JSON numbers only (not true/false, strings, ...)
            raise self.fail(f"{what} must be {count} numbers, got {values!r:.80}")
        if not math.isfinite(sum(values)) and not all(map(math.isfinite, values)):  # 1e999 in JSON is inf
            raise self.fail(f"{what} holds NaN or infinite values")
        return values

    def floats(self, values, count: int, what: str) -> np.ndarray:
        return np.array(self.numbers(values, count, what), dtype=np.float64)

    def animated_nodes(self) -> set[int]:
        nodes = set()
        for animation in data.gltf_list(self.gltf, "animations"):
            channels = animation.get("channels", []) if isinstance(animation, dict) else []
            for channel in channels if isinstance(channels, list) else []:
                target = channel.get("target") if isinstance(channel, dict) else None
                if isinstance(target, dict) and target.get("path") in _ANIMATED_PATHS:
                    nodes.add(target.get("node"))
        return nodes

    def add_animations(self, group: BranchGroup) -> None:
        if build_animations is None:
            self.warn_once("animations", "animations skipped: scenegraph.loaders.gltf_animation is not available")
            return
        for behavior in build_animations(self.gltf, self.buffers, self.node_groups, self.path):
            group.add_child(behavior)
            self.scene.add_behavior_node(behavior)

    # -- meshes ----------------------------------------------------------------------------------------------
    def add_mesh(self, tg: TransformGroup, index: int, node: dict) -> None:
        mesh_index = node["mesh"]
        parts = self.mesh_parts.get(mesh_index) if type(mesh_index) is int else None
        if parts is None:
            parts = self.read_mesh(index, mesh_index)
        if node.get("skin") is not None or parts.deformed:
            self.warn_once("rest pose", "skins and morph targets are not supported: loaded in the rest pose")
        for geometry, appearance, name in parts:
            shape = Shape3D(geometry, appearance)
            if name is not None:
                shape.set_name(name)
            tg._append_fresh_child(shape)

    def read_mesh(self, index: int, mesh_index) -> "_MeshParts":
        """The (geometry, appearance, name) of each drawable primitive of ``meshes[mesh_index]``, read
        once for every node that uses the mesh."""
        mesh = data.gltf_index(self.gltf, "meshes", mesh_index, f"nodes[{index}].mesh")
        primitives = mesh.get("primitives")
        if not isinstance(primitives, list) or not primitives:
            raise self.fail(f"meshes[{mesh_index}].primitives must be a non-empty array")
        name = mesh.get("name")
        parts = _MeshParts()
        parts.deformed = bool(mesh.get("weights")) or any(isinstance(p, dict) and p.get("targets") for p in primitives)
        for number, primitive in enumerate(primitives):
            geometry, material = self.primitive_geometry(primitive, f"meshes[{mesh_index}].primitives[{number}]")
            if geometry is None:
                continue
            part_name = (name if len(primitives) == 1 else f"{name}[{number}]") if isinstance(name, str) and name else None
            parts.append((geometry, self.appearance(material), part_name))
        self.mesh_parts[mesh_index] = parts
        return parts

    def primitive_geometry(self, primitive, what: str):
        if not isinstance(primitive, dict) or not isinstance(primitive.get("attributes"), dict):
            raise self.fail(f"{what} has no 'attributes' object")
        if _DRACO in (primitive.get("extensions") or {}) and "POSITION" not in primitive["attributes"]:
            raise self.fail(f"{what} is {_DRACO}-compressed and there is no Draco decoder")
        attributes = primitive["attributes"]
        if "POSITION" not in attributes:
            self.warn_once(f"noposition{what}", f"{what} has no POSITION: skipped")
            return None, None
        positions = self.attribute(attributes, "POSITION", what, (3,))
        count = len(positions)
        normals = self.attribute(attributes, "NORMAL", what, (3,), count)
        uvs = self.attribute(attributes, "TEXCOORD_0", what, (2,), count)
        colors = self.attribute(attributes, "COLOR_0", what, (3, 4), count)
        indices = self.indices(primitive, what, count)
        fmt = GeometryArray.COORDINATES | GeometryArray.USE_COORD_INDEX_ONLY
        fmt |= GeometryArray.NORMALS if normals is not None else 0
        fmt |= GeometryArray.TEXTURE_COORDINATE_2 if uvs is not None else 0
        if colors is not None:
            fmt |= GeometryArray.COLOR_4 if colors.shape[1] == 4 else GeometryArray.COLOR_3
        geometry = self.indexed_array(primitive.get("mode", 4), count, fmt, indices, what)
        if geometry is None:
            return None, None
        geometry.set_coordinates(0, positions)
        if normals is not None:
            geometry.set_normals(0, normals)
        if uvs is not None:
            geometry.set_texture_coordinates(0, 0, np.column_stack([uvs[:, 0], 1.0 - uvs[:, 1]]))
        if colors is not None:
            geometry.set_colors(0, np.clip(colors, 0.0, 1.0))
        return geometry, primitive.get("material")

    def attribute(self, attributes: dict, name: str, what: str, widths: tuple, count: int | None = None):
        if name not in attributes:
            return None
        values = data.read_accessor(self.gltf, self.buffers, attributes[name])
        label = f"{what}.attributes.{name} (accessors[{attributes[name]}])"
        if values.ndim != 2 or values.shape[1] not in widths:
            raise self.fail(f"{label} has the wrong type for {name} (shape {values.shape})")
        if count is not None and len(values) != count:
            raise self.fail(f"{label} has {len(values)} elements, POSITION has {count}")
        if values.dtype.kind != "f":
            raise self.fail(f"{label} is an integer accessor that is not normalized")
        data.finite_or_raise(self.gltf, values, label)
        return values

    def indices(self, primitive: dict, what: str, count: int) -> np.ndarray:
        if primitive.get("indices") is None:
            return np.arange(count, dtype=np.int64)
        values = data.read_accessor(self.gltf, self.buffers, primitive["indices"])
        label = f"{what}.indices (accessors[{primitive['indices']}])"
        if values.ndim != 1 or values.dtype.kind != "u":
            raise self.fail(f"{label} must be an unsigned integer SCALAR accessor")
        values = values.astype(np.int64)
        if len(values) and int(values.max()) >= count:
            raise self.fail(f"{label}: index {int(values.max())} out of range ({count} vertices)")
        return values

    def indexed_array(self, mode, count: int, fmt: int, indices: np.ndarray, what: str):
        n = len(indices)
        if mode == 2 and n >= 2:  # LINE_LOOP: closed line segments
            indices = np.column_stack([indices, np.roll(indices, -1)]).reshape(-1)
            mode, n = 1, 2 * n
        simple = {0: (IndexedPointArray, 1), 1: (IndexedLineArray, 2), 4: (IndexedTriangleArray, 3)}
        strips = {3: (IndexedLineStripArray, 2), 5: (IndexedTriangleStripArray, 3), 6: (IndexedTriangleFanArray, 3)}
        if mode in simple:
            cls, multiple = simple[mode]
            n -= n % multiple
            if n == 0:
                return None
            geometry = cls(count, fmt, n)
        elif mode in strips:
            cls, least = strips[mode]
            if n < least:
                return None
            geometry = cls(count, fmt, n, [n])
        else:
            raise self.fail(f"{what}.mode {mode!r} is not a glTF primitive mode (0..6)")
        geometry.set_coordinate_indices(0, indices[:n])
        return geometry

    # -- materials and textures ------------------------------------------------------------------------------
    def appearance(self, material_index) -> Appearance:
        if material_index in self.appearances:
            return self.appearances[material_index]
        material = {} if material_index is None else data.gltf_index(
            self.gltf, "materials", material_index, "a primitive's material")
        what = "the default material" if material_index is None else f"materials[{material_index}]"
        pbr = material.get("pbrMetallicRoughness") or {}
        if not isinstance(pbr, dict):
            raise self.fail(f"{what}.pbrMetallicRoughness is not an object")
        mode = material.get("alphaMode", "OPAQUE")
        emissive = self.floats(material.get("emissiveFactor", (0, 0, 0)), 3, f"{what}.emissiveFactor")
        strength = ((material.get("extensions") or {}).get("KHR_materials_emissive_strength") or {}).get(
            "emissiveStrength", 1.0) if isinstance(material.get("extensions"), dict) else 1.0
        extensions = material.get("extensions") if isinstance(material.get("extensions"), dict) else {}
        if "KHR_materials_unlit" in extensions:
            return self.unlit_appearance(material_index, material, pbr, what)
        normal = material.get("normalTexture") or {}
        occlusion = material.get("occlusionTexture") or {}
        m = PBRMaterial(
            base_color=tuple(self.floats(pbr.get("baseColorFactor", (1, 1, 1, 1)), 4, f"{what}.baseColorFactor")),
            metallic=pbr.get("metallicFactor", 1.0),
            roughness=pbr.get("roughnessFactor", 1.0),
            emissive=tuple(emissive * strength) if isinstance(strength, (int, float)) else tuple(emissive),
            alpha_mode=mode,
            alpha_cutoff=material.get("alphaCutoff", 0.5),
            double_sided=bool(material.get("doubleSided", False)),
            base_color_texture=self.texture(pbr.get("baseColorTexture"), f"{what}.baseColorTexture"),
            metallic_roughness_texture=self.texture(
                pbr.get("metallicRoughnessTexture"), f"{what}.metallicRoughnessTexture"),
            normal_texture=self.texture(material.get("normalTexture"), f"{what}.normalTexture"),
            normal_scale=normal.get("scale", 1.0) if isinstance(normal, dict) else 1.0,
            occlusion_texture=self.texture(material.get("occlusionTexture"), f"{what}.occlusionTexture"),
            occlusion_strength=occlusion.get("strength", 1.0) if isinstance(occlusion, dict) else 1.0,
            emissive_texture=self.texture(material.get("emissiveTexture"), f"{what}.emissiveTexture"),
        )
        if isinstance(material.get("name"), str):
            m.set_name(material["name"])
        app = Appearance()
        app.set_pbr_material(m)
        if m.get_alpha_mode() == "BLEND":
            app.set_transparency_attributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.0))
        return self.keep_appearance(material_index, material, app)

    def keep_appearance(self, material_index, material: dict, app: Appearance) -> Appearance:
        """The Appearance of a material, double-sided as it says (PolygonAttributes CULL_NONE), cached."""
        if material.get("doubleSided"):
            polygons = PolygonAttributes()
            polygons.set_cull_face(PolygonAttributes.CULL_NONE)
            app.set_polygon_attributes(polygons)
        self.appearances[material_index] = app
        return app

    def unlit_appearance(self, material_index, material: dict, pbr: dict, what: str) -> Appearance:
        """KHR_materials_unlit: Java3D's unlit shading -- an Appearance without a Material.

        The base colour factor is the ColoringAttributes colour (vertex colours, when the primitive
        has them, replace it as they do in Java3D without a Material), its alpha a transparency; the
        base colour texture is applied with MODULATE.  What the exporter writes for shapes without a
        lit Material comes back as it was.
        """
        base = self.floats(pbr.get("baseColorFactor", (1, 1, 1, 1)), 4, f"{what}.baseColorFactor")
        app = Appearance()
        app.set_coloring_attributes(ColoringAttributes(Color3f(*(float(c) for c in base[:3])),
                                                       ColoringAttributes.SHADE_GOURAUD))
        mode = material.get("alphaMode", "OPAQUE")
        if mode == "BLEND" or base[3] < 1.0:
            app.set_transparency_attributes(
                TransparencyAttributes(TransparencyAttributes.BLENDED, float(1.0 - base[3])))
        texture = self.texture(pbr.get("baseColorTexture"), f"{what}.baseColorTexture")
        if texture is not None:
            app.set_texture(texture)
            attributes = TextureAttributes()
            attributes.set_texture_mode(TextureAttributes.MODULATE)
            app.set_texture_attributes(attributes)
        return self.keep_appearance(material_index, material, app)

    def texture(self, info, what: str):
        if info is None:
            return None
        if not isinstance(info, dict):
            raise self.fail(f"{what} is not an object")
        index = info.get("index")
        if info.get("texCoord", 0) != 0:
            self.warn_once(f"texcoord{what}", f"{what}: only TEXCOORD_0 is loaded; TEXCOORD_{info['texCoord']} used as it")
        if index not in self.textures:
            self.textures[index] = self.make_texture(index, what)
        return self.textures[index]

    def make_texture(self, index, what: str):
        texture = data.gltf_index(self.gltf, "textures", index, what)
        source = texture.get("source")
        if source is None:
            warn_skipped(self.path, f"textures[{index}]", "it has no source image (or only an extension's)")
            return None
        image = data.gltf_index(self.gltf, "images", source, f"textures[{index}].source")
        name = image.get("uri", image.get("name", f"images[{source}]"))
        name = name if not str(name).startswith("data:") else f"images[{source}] (data: URI)"
        sampler = {} if texture.get("sampler") is None else data.gltf_index(
            self.gltf, "samplers", texture["sampler"], f"textures[{index}].sampler")
        min_filter = _MIN.get(sampler.get("minFilter"), Texture.MULTI_LEVEL_LINEAR)
        try:
            pil = open_image(self.path, self.image_bytes(image, source), str(name))
            flags = TextureLoader.ALLOW_NON_POWER_OF_TWO
            flags |= TextureLoader.GENERATE_MIPMAP if min_filter in (Texture.MULTI_LEVEL_POINT, Texture.MULTI_LEVEL_LINEAR) else 0
            result = TextureLoader(pil, flags=flags).get_texture()
        except (ParsingErrorException, ImageException) as exc:
            warn_skipped(self.path, f"texture {name} (textures[{index}])", str(exc))
            return None
        result.set_boundary_mode_s(_WRAPS.get(sampler.get("wrapS", 10497), Texture.WRAP))
        result.set_boundary_mode_t(_WRAPS.get(sampler.get("wrapT", 10497), Texture.WRAP))
        result.set_min_filter(min_filter)
        result.set_mag_filter(_MAG.get(sampler.get("magFilter"), Texture.BASE_LEVEL_LINEAR))
        return result

    def image_bytes(self, image: dict, source: int) -> bytes:
        if image.get("uri") is not None:
            kind, where = resolve_reference(self.path, image["uri"], self.folder)
            return where if kind == "data" else read_bytes(self.path, where)
        if image.get("bufferView") is None:
            raise self.fail(f"images[{source}] has neither a uri nor a bufferView")
        buffer, offset, length, _ = data._view(self.gltf, self.buffers, image["bufferView"], f"images[{source}]")
        return buffer[offset:offset + length]

    # -- cameras and lights ----------------------------------------------------------------------------------
    def add_camera(self, tg: TransformGroup, node_index: int, camera_index) -> None:
        camera = data.gltf_index(self.gltf, "cameras", camera_index, f"nodes[{node_index}].camera")
        kind = camera.get("type")
        fields = camera.get(kind) if kind in ("perspective", "orthographic") else None
        if not isinstance(fields, dict):
            raise self.fail(f"cameras[{camera_index}] has no '{kind}' object (type must be perspective or orthographic)")
        if kind == "perspective":
            yfov = self.floats([fields.get("yfov")], 1, f"cameras[{camera_index}].perspective.yfov")[0]
            aspect = fields.get("aspectRatio")
            if aspect is not None:
                aspect = self.floats([aspect], 1, f"cameras[{camera_index}].perspective.aspectRatio")[0]
            if not 0.0 < yfov < math.pi or (aspect is not None and aspect <= 0.0):
                raise self.fail(f"cameras[{camera_index}]: yfov must lie in (0, π) and aspectRatio be > 0")
            hfov = yfov if aspect is None else 2.0 * math.atan(aspect * math.tan(yfov / 2.0))
        else:
            hfov = _ORTHOGRAPHIC_FOV
        platform = ViewPlatform()
        platform.set_user_data({"type": kind, **{k: v for k, v in fields.items() if isinstance(v, (int, float))}})
        if isinstance(camera.get("name"), str):
            platform.set_name(camera["name"])
        tg.add_child(platform)
        self.scene.add_view_group(tg)
        self.scene.add_horizontal_fov(hfov)

    def add_light(self, tg: TransformGroup, node_index: int, light_index) -> None:
        lights = ((self.gltf.get("extensions") or {}).get("KHR_lights_punctual") or {}).get("lights", [])
        if not isinstance(lights, list) or isinstance(light_index, bool) or not isinstance(light_index, int) \
                or not 0 <= light_index < len(lights) or not isinstance(lights[light_index], dict):
            raise self.fail(f"nodes[{node_index}]: KHR_lights_punctual light {light_index!r} out of range")
        spec, what = lights[light_index], f"KHR_lights_punctual.lights[{light_index}]"
        color = self.floats(spec.get("color", (1, 1, 1)), 3, f"{what}.color")
        intensity = self.floats([spec.get("intensity", 1.0)], 1, f"{what}.intensity")[0]
        color = tuple(float(c) for c in np.clip(color * intensity, 0.0, 1.0))
        kind = spec.get("type")
        if kind == "directional":
            light = DirectionalLight(color, (0.0, 0.0, -1.0))
        elif kind == "point":
            light = PointLight(color, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0))
        elif kind == "spot":
            cone = spec.get("spot") if isinstance(spec.get("spot"), dict) else {}
            outer = self.floats([cone.get("outerConeAngle", math.pi / 4)], 1, f"{what}.spot.outerConeAngle")[0]
            light = SpotLight(color, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, -1.0), float(outer), 0.0)
        else:
            raise self.fail(f"{what}.type {kind!r} is not directional, point or spot")
        reach = spec.get("range")
        radius = float(reach) if isinstance(reach, (int, float)) and not isinstance(reach, bool) and reach > 0 else math.inf
        light.set_influencing_bounds(BoundingSphere(Point3d(0.0, 0.0, 0.0), radius))
        if isinstance(spec.get("name"), str):
            light.set_name(spec["name"])
        tg.add_child(light)
        self.scene.add_light_node(light)
