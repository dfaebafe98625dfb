"""The scenes of ``bench_compile.py`` (issue 12), as plain arrays, and their builders for each system.

One neutral description per row (:func:`describe`) - shared geometries (numpy positions, normals,
triangle indices), appearances (a diffuse colour, or glTF factors for the loaded model), and shapes
(geometry, appearance, world matrix, moving or not) - is turned into:

* a scenegraph branch graph, the Java3D way (:func:`build_ours`): one TransformGroup + Shape3D per
  shape sharing one IndexedTriangleArray with normals, one of 8 Appearances (Material diffuse colours),
  a DirectionalLight + AmbientLight; ``Box`` primitives for row 5; ``scenegraph.load`` for row 7;
* pyrender meshes (:func:`pyrender_naive`, :func:`pyrender_floor`).  Our backend lights per vertex
  (Java3D's fixed-function formula, ``backend/shaders/j3d.vert``) and pyrender's stock shader is PBR,
  so the pyrender scenes carry that per-vertex lighting baked into vertex colours (:func:`bake`,
  the same formula, in numpy) and are drawn with ``RenderFlags.FLAT``: the same pixels, one pyrender
  draw per Node.  Moving boxes only translate (their rotation is fixed), so the baked colours stay
  right.  The loaded glTF model is PBR on our side too (pyrender's own program, lit by pyrender
  lights mirrored from ours), so its pyrender scenes use the same glTF factors and pyrender lights;
* Panda3D nodes (:func:`panda_scene`), lit by Panda's own lights.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

N_APPEARANCES = 8
PALETTE = [(0.9, 0.2, 0.2), (0.2, 0.9, 0.2), (0.2, 0.3, 0.95), (0.9, 0.9, 0.2),
           (0.9, 0.2, 0.9), (0.2, 0.9, 0.9), (0.95, 0.6, 0.2), (0.7, 0.7, 0.7)]
LIGHT_DIR = np.array([-0.4, -0.5, -1.0])      # DirectionalLight direction (where the light goes)
LIGHT_COLOR = np.array([0.9, 0.9, 0.9])
AMBIENT = np.array([0.3, 0.3, 0.3])           # AmbientLight colour
# Java3D's Material() defaults (MaterialData): only the diffuse colour is set here.
MAT_AMBIENT, MAT_SPECULAR, MAT_SHININESS = np.array([0.2, 0.2, 0.2]), np.array([1.0, 1.0, 1.0]), 64.0


def _rot(axis: int, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    m = np.eye(4)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


TILT = _rot(1, 0.5) @ _rot(0, 0.4)            # every box: three faces towards the viewer


@dataclass
class Geometry:
    positions: np.ndarray                     # (V, 3) float32
    normals: np.ndarray | None                # (V, 3) float32
    indices: np.ndarray                       # (T, 3) int32
    colors: np.ndarray | None = None          # (V, 3) float32 (loaded model only)
    faces: list = field(default_factory=list)  # Box primitive: the six faces, each a Geometry


@dataclass
class Shape:
    geometry: int
    appearance: int
    world: np.ndarray                         # (4, 4)
    moving: bool = False
    phase: float = 0.0


@dataclass
class Scene:
    kind: str                                 # "boxes", "boxprims", "mesh", "glb"
    geometries: list
    appearances: list                         # diffuse (3,) per appearance, or glTF dicts ("glb")
    shapes: list
    amplitude: float = 0.0                    # moving boxes: x offset amplitude
    glb_path: str | None = None
    triangles: int = 0

    def moving(self) -> list:
        return [s for s in self.shapes if s.moving]

    def world_at(self, shape: Shape, frame: int) -> np.ndarray:
        """The world matrix of ``shape`` at ``frame`` (moving boxes slide along x)."""
        if not shape.moving:
            return shape.world
        m = shape.world.copy()
        m[0, 3] += self.amplitude * math.sin(0.2 * frame + shape.phase)
        return m


def box_geometry(half: float) -> Geometry:
    """A 24-vertex box (4 vertices a face, face normals), 12 triangles, counter-clockwise outside."""
    pos, nrm, idx, faces = [], [], [], []
    for a in range(3):
        for s in (1.0, -1.0):
            n = np.zeros(3)
            n[a] = s
            u, v = np.zeros(3), np.zeros(3)
            u[(a + 1) % 3 if s > 0 else (a + 2) % 3] = 1.0
            v[(a + 2) % 3 if s > 0 else (a + 1) % 3] = 1.0
            corners = [n + cu * u + cv * v for cu, cv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
            base = len(pos)
            face_pos = np.array(corners, np.float32) * half
            pos.extend(face_pos)
            nrm.extend([n] * 4)
            idx.extend([(base, base + 1, base + 2), (base, base + 2, base + 3)])
            faces.append(Geometry(face_pos, np.array([n] * 4, np.float32), np.array([(0, 1, 2), (0, 2, 3)], np.int32)))
    return Geometry(np.array(pos, np.float32), np.array(nrm, np.float32), np.array(idx, np.int32), faces=faces)


def describe(spec: dict, glb_path: str | None = None) -> Scene:
    """The neutral description of one row (``spec``: kind, static, moving, ... see bench_compile.ROWS)."""
    kind = spec["kind"]
    if kind in ("boxes", "boxprims"):
        static, moving = spec.get("static", 0), spec.get("moving", 0)
        n = static + moving
        cols = math.ceil(math.sqrt(n))
        spacing = 1.8 / cols
        geometry = box_geometry(0.3 * spacing)
        every = n // moving if moving else 0
        shapes = []
        for i in range(n):
            world = TILT.copy()
            world[:3, 3] = (-0.9 + spacing * (i % cols + 0.5), -0.9 + spacing * (i // cols + 0.5), 0.0)
            is_moving = bool(moving) and i % every == 0 and sum(s.moving for s in shapes) < moving
            shapes.append(Shape(0, i % N_APPEARANCES, world, is_moving, 0.37 * i))
        return Scene(kind, [geometry], [np.array(c) for c in PALETTE], shapes, amplitude=0.25 * spacing,
                     triangles=n * 12)
    if kind == "mesh":
        import trimesh

        mesh = trimesh.creation.uv_sphere(radius=0.8, count=[spec["count"], spec["count"]])
        vertices = np.asarray(mesh.vertices, np.float64)
        normals = vertices / np.linalg.norm(vertices, axis=1, keepdims=True)  # a sphere's (trimesh is slow without scipy)
        geometry = Geometry(vertices.astype(np.float32), normals.astype(np.float32), np.asarray(mesh.faces, np.int32))
        return Scene(kind, [geometry], [np.array(PALETTE[2])], [Shape(0, 0, np.eye(4))],
                     triangles=len(mesh.faces))
    if kind == "glb":
        return _describe_glb(glb_path)
    raise ValueError(kind)


def _describe_glb(path: str) -> Scene:
    """The loaded model as drawn: ``scenegraph.load`` then the render seam's draw items (world, arrays)."""
    import scenegraph
    from scenegraph import Locale, VirtualUniverse
    from scenegraph.render.extract import SceneExtractor

    group = scenegraph.load(path).get_scene_group()
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(group)
    extractor = SceneExtractor(universe)
    extractor.sync()
    geometries, appearances, shapes, geo_ids, app_ids = [], [], [], {}, {}
    triangles = 0
    for item in extractor.items.values():
        pbr = item.appearance.pbr_material
        key = (pbr.base_color, pbr.metallic, pbr.roughness, pbr.double_sided)
        if key not in app_ids:
            app_ids[key] = len(appearances)
            appearances.append({"base_color": pbr.base_color, "metallic": pbr.metallic,
                                "roughness": pbr.roughness, "double_sided": pbr.double_sided})
        for geom in item.geometries:
            if id(geom) not in geo_ids:
                data = geom._expanded()
                geo_ids[id(geom)] = len(geometries)
                geometries.append(Geometry(np.asarray(data["coords"], np.float32),
                                           None if data["normals"] is None else np.asarray(data["normals"], np.float32),
                                           np.asarray(geom._triangles(), np.int32),
                                           None if data["colors"] is None else np.asarray(data["colors"], np.float32)))
            triangles += len(geometries[geo_ids[id(geom)]].indices)
            shapes.append(Shape(geo_ids[id(geom)], app_ids[key], np.array(item.world, np.float64)))
    return Scene("glb", geometries, appearances, shapes, glb_path=path, triangles=triangles)


# -- Java3D lighting, per vertex, in numpy ------------------------------------------------------------
def bake(normals_world: np.ndarray, diffuse: np.ndarray) -> np.ndarray:
    """Java3D's per-vertex colour (j3d.vert: non-local viewer, separate specular) for world normals.

    The view of SimpleUniverse's nominal viewing transform only translates, so eye-space directions
    are world directions.
    """
    n = normals_world / np.linalg.norm(normals_world, axis=1, keepdims=True)
    to_light = -LIGHT_DIR / np.linalg.norm(LIGHT_DIR)
    ndotl = n @ to_light
    lit = ndotl > 0.0
    primary = MAT_AMBIENT * AMBIENT + np.where(lit, ndotl, 0.0)[:, None] * (diffuse * LIGHT_COLOR)
    h = to_light + np.array([0.0, 0.0, 1.0])
    h /= np.linalg.norm(h)
    ndoth = np.maximum(n @ h, 0.0)
    secondary = np.where(lit, ndoth ** MAT_SHININESS, 0.0)[:, None] * (MAT_SPECULAR * LIGHT_COLOR)
    return np.clip(np.clip(primary, 0, 1) + np.clip(secondary, 0, 1), 0, 1).astype(np.float32)


def _baked(geometry: Geometry, rotation: np.ndarray, diffuse) -> np.ndarray:
    return bake(geometry.normals @ rotation[:3, :3].T, diffuse)


# -- scenegraph ----------------------------------------------------------------------------------------
def _lights(root) -> None:
    from scenegraph import AmbientLight, BoundingSphere, Color3f, DirectionalLight, Point3d, Vector3f

    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1000.0)
    d = DirectionalLight(Color3f(*LIGHT_COLOR), Vector3f(*LIGHT_DIR))
    a = AmbientLight(Color3f(*AMBIENT))
    for light in (d, a):
        light.set_influencing_bounds(bounds)
        root.add_child(light)


def _transform(m: np.ndarray):
    from scenegraph import Transform3D

    return Transform3D([float(v) for v in m.ravel()])


def _j3d_array(g: Geometry):
    from scenegraph import IndexedTriangleArray

    array = IndexedTriangleArray(len(g.positions), IndexedTriangleArray.COORDINATES | IndexedTriangleArray.NORMALS,
                                 g.indices.size)
    array.set_coordinates(0, g.positions.ravel().tolist())
    array.set_normals(0, g.normals.ravel().tolist())
    flat = g.indices.ravel().tolist()
    array.set_coordinate_indices(0, flat)
    array.set_normal_indices(0, flat)
    return array


def build_ours(scene: Scene):
    """(root BranchGroup, movers): movers are (TransformGroup, Transform3D, shape) of the moving shapes."""
    from scenegraph import Appearance, BranchGroup, Color3f, Material, Shape3D, TransformGroup

    if scene.kind == "glb":
        import scenegraph

        root = scenegraph.load(scene.glb_path).get_scene_group()
        _lights(root)
        return root, []
    root = BranchGroup()
    _lights(root)
    appearances = []
    for diffuse in scene.appearances:
        material = Material()
        material.set_diffuse_color(Color3f(*diffuse))
        app = Appearance()
        app.set_material(material)
        appearances.append(app)
    arrays = [_j3d_array(g) for g in scene.geometries] if scene.kind != "boxprims" else []
    movers = []
    for shape in scene.shapes:
        t = _transform(scene.world_at(shape, 0))
        tg = TransformGroup(t)
        if shape.moving:
            tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
            movers.append((tg, t, shape))
        if scene.kind == "boxprims":
            from scenegraph.utils.geometry import Box

            half = float(scene.geometries[0].positions.max())
            tg.add_child(Box(half, half, half, appearances[shape.appearance]))
        else:
            tg.add_child(Shape3D(arrays[shape.geometry], appearances[shape.appearance]))
        root.add_child(tg)
    return root, movers


def move_ours(scene: Scene, movers, frame: int) -> None:
    """User code of a moving frame, the Java3D way: a new translation, ``setTransform``."""
    from scenegraph import Vector3d

    amp = scene.amplitude
    for tg, t, shape in movers:
        w = shape.world
        t.set_translation(Vector3d(w[0, 3] + amp * math.sin(0.2 * frame + shape.phase), w[1, 3], w[2, 3]))
        tg.set_transform(t)


# -- pyrender --------------------------------------------------------------------------------------------
def _light_pose() -> np.ndarray:
    """As the backend mirrors a DirectionalLight for pyrender's PBR program (-Z along the direction)."""
    pose = np.eye(4)
    z = -LIGHT_DIR / np.linalg.norm(LIGHT_DIR)
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    pose[:3, 0], pose[:3, 1], pose[:3, 2] = x, np.cross(z, x), z
    return pose


def _pyrender_scene(scene: Scene, camera):
    import pyrender

    ps = pyrender.Scene(bg_color=(0.0, 0.0, 0.0, 1.0), ambient_light=(0.0, 0.0, 0.0))
    if scene.kind == "glb":
        ps.ambient_light = np.minimum(AMBIENT, 1.0)
        ps.add(pyrender.DirectionalLight(color=LIGHT_COLOR, intensity=1.0), pose=_light_pose())
    cam = pyrender.PerspectiveCamera(camera.yfov, camera.znear, camera.zfar, camera.aspect)
    ps.add(cam, pose=np.array(camera.pose))
    return ps


def _primitive(positions, normals, indices, colors, appearance, poses=None):
    import pyrender

    rgba = np.column_stack((colors, np.ones(len(colors), np.float32))).astype(np.float32)
    if isinstance(appearance, dict):  # glTF factors: pyrender's PBR program, as our backend draws it
        material = pyrender.MetallicRoughnessMaterial(baseColorFactor=appearance["base_color"],
                                                      metallicFactor=appearance["metallic"],
                                                      roughnessFactor=appearance["roughness"],
                                                      doubleSided=appearance["double_sided"])
    else:
        material = pyrender.MetallicRoughnessMaterial(baseColorFactor=(1.0, 1.0, 1.0, 1.0), metallicFactor=0.0)
    return pyrender.Primitive(positions=positions.astype(np.float32), normals=normals, color_0=rgba,
                              indices=indices, mode=4, material=material, poses=poses)


def _colors(scene: Scene, g: Geometry, appearance: int, rotation: np.ndarray) -> np.ndarray:
    if scene.kind == "glb":
        return g.colors if g.colors is not None else np.ones((len(g.positions), 3), np.float32)
    return _baked(g, rotation, scene.appearances[appearance])


def pyrender_naive(scene: Scene, camera):
    """One pyrender Node per Shape3D; the Nodes of one (geometry, appearance) share one Mesh.

    Returns (pyrender scene, [(node, shape)] of the moving shapes).
    """
    import pyrender

    ps = _pyrender_scene(scene, camera)
    meshes, movers = {}, []
    for shape in scene.shapes:
        g = scene.geometries[shape.geometry]
        parts = g.faces if scene.kind == "boxprims" else [g]
        for k, part in enumerate(parts):
            key = (shape.geometry, k, shape.appearance)
            if key not in meshes:
                colors = _colors(scene, part, shape.appearance, shape.world)
                meshes[key] = pyrender.Mesh([_primitive(part.positions, part.normals, part.indices, colors,
                                                        scene.appearances[shape.appearance])])
            node = ps.add(meshes[key], pose=scene.world_at(shape, 0))
            if shape.moving:
                movers.append((node, shape))
    return ps, movers


def move_naive(scene: Scene, ps, movers, frame: int) -> None:
    amp = scene.amplitude
    for node, shape in movers:
        pose = shape.world.copy()
        pose[0, 3] += amp * math.sin(0.2 * frame + shape.phase)
        ps.set_pose(node, pose)


def pyrender_floor(scene: Scene, camera):
    """The floor: static shapes merged into one pre-transformed mesh per appearance, moving shapes one
    instanced mesh per appearance (``poses=``).  Returns (scene, [(primitive, shapes)] instanced)."""
    import pyrender

    ps = _pyrender_scene(scene, camera)
    merged, instanced = {}, {}
    for shape in scene.shapes:
        (instanced if shape.moving else merged).setdefault(shape.appearance, []).append(shape)
    for app, shapes in merged.items():
        pos, nrm, idx, col, base = [], [], [], [], 0
        for shape in shapes:
            g = scene.geometries[shape.geometry]
            w = shape.world
            pos.append(g.positions @ w[:3, :3].T.astype(np.float32) + w[:3, 3].astype(np.float32))
            if g.normals is not None:
                nrm.append(g.normals @ w[:3, :3].T.astype(np.float32))
            col.append(_colors(scene, g, app, w))
            idx.append(g.indices + base)
            base += len(g.positions)
        normals = np.concatenate(nrm).astype(np.float32) if nrm and len(nrm) == len(pos) else None
        ps.add(pyrender.Mesh([_primitive(np.concatenate(pos), normals, np.concatenate(idx),
                                         np.concatenate(col), scene.appearances[app])]))
    moving = []
    for app, shapes in instanced.items():
        g = scene.geometries[shapes[0].geometry]
        poses = np.stack([scene.world_at(s, 0) for s in shapes]).astype(np.float32)
        prim = _primitive(g.positions, g.normals, g.indices, _colors(scene, g, app, shapes[0].world),
                          scene.appearances[app], poses=poses)
        ps.add(pyrender.Mesh([prim]))
        moving.append((prim, shapes, np.array([s.world[0, 3] for s in shapes], np.float32),
                       np.array([s.phase for s in shapes])))
    return ps, moving


def move_floor(scene: Scene, moving, frame: int) -> None:
    """Per frame: the instance poses recomputed (vectorised) and written into pyrender's pose buffer."""
    if not moving:
        return
    from OpenGL import GL

    from scenegraph.backend.offscreen import gl_context

    with gl_context():
        for prim, _shapes, x0, phase in moving:
            prim.poses[:, 0, 3] = x0 + scene.amplitude * np.sin(0.2 * frame + phase)
            if prim._buffers:  # uploaded: [vertex buffer, pose buffer, element buffer]
                data = np.ascontiguousarray(np.transpose(prim.poses, [0, 2, 1]))
                GL.glBindBuffer(GL.GL_ARRAY_BUFFER, prim._buffers[1])
                GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)
                GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)


# -- Panda3D ---------------------------------------------------------------------------------------------
def panda_geom_node(g: Geometry, name="geom"):
    from panda3d.core import Geom, GeomNode, GeomTriangles, GeomVertexData, GeomVertexFormat

    vdata = GeomVertexData(name, GeomVertexFormat.get_v3n3(), Geom.UH_static)
    vdata.unclean_set_num_rows(len(g.positions))
    arr = np.column_stack((g.positions, g.normals)).astype(np.float32)
    memoryview(vdata.modify_array(0)).cast("B")[:] = arr.tobytes()
    tris = GeomTriangles(Geom.UH_static)
    tris.set_index_type(Geom.NT_uint32)
    handle = tris.modify_vertices()
    handle.unclean_set_num_rows(g.indices.size)
    memoryview(handle).cast("B")[:] = g.indices.astype(np.uint32).tobytes()
    geom = Geom(vdata)
    geom.add_primitive(tris)
    node = GeomNode(name)
    node.add_geom(geom)
    return node


def panda_mat(m: np.ndarray):
    from panda3d.core import LMatrix4f

    return LMatrix4f(*[float(v) for v in m.T.ravel()])  # Panda: row vectors


# Java3D (y up, viewer on +z) to Panda3D (z up, camera looking along +y): x, y, z -> x, -z, y.
J3D_TO_PANDA = np.array([[1.0, 0, 0, 0], [0, 0, -1.0, 0], [0, 1.0, 0, 0], [0, 0, 0, 1.0]])


def panda_scene(scene: Scene, camera, base):
    """The row in Panda3D under ``base.render``: static shapes flattened (``flattenStrong``), moving
    shapes under a RigidBodyCombiner.  Returns the moving (NodePath, shape) pairs."""
    from panda3d.core import (AmbientLight, DirectionalLight, LVector3f, Material, NodePath, PerspectiveLens,
                              RigidBodyCombiner)

    if scene.kind == "glb":
        raise RuntimeError("no glTF loader for Panda3D here")
    render = base.render
    world = render.attach_new_node("j3d-world")
    world.set_mat(panda_mat(J3D_TO_PANDA))
    lens = PerspectiveLens()
    lens.set_fov(math.degrees(camera.yfov), math.degrees(camera.yfov))
    lens.set_near_far(camera.znear, camera.zfar)
    base.cam.node().set_lens(lens)
    base.cam.set_mat(panda_mat(J3D_TO_PANDA @ np.array(camera.pose) @ np.linalg.inv(J3D_TO_PANDA)))
    d = DirectionalLight("sun")
    d.set_color((*LIGHT_COLOR, 1.0))
    d.set_specular_color((*LIGHT_COLOR, 1.0))
    d.set_direction(LVector3f(*(J3D_TO_PANDA[:3, :3] @ LIGHT_DIR)))
    a = AmbientLight("ambient")
    a.set_color((*AMBIENT, 1.0))
    render.set_light(render.attach_new_node(d))
    render.set_light(render.attach_new_node(a))
    materials = []
    for diffuse in scene.appearances:
        m = Material()
        m.set_ambient((*MAT_AMBIENT, 1.0))
        m.set_diffuse((*diffuse, 1.0))
        m.set_specular((*MAT_SPECULAR, 1.0))
        m.set_shininess(MAT_SHININESS)
        m.set_local(False)  # Java3D's non-local viewer
        materials.append(m)
    g = scene.geometries[0]
    parts = [panda_geom_node(p) for p in g.faces] if scene.kind == "boxprims" else [panda_geom_node(g)]
    static = world.attach_new_node("static")
    rbc = RigidBodyCombiner("rbc")
    dynamic = world.attach_new_node(rbc)
    movers = []
    for shape in scene.shapes:
        np_ = (dynamic if shape.moving else static).attach_new_node("shape")
        for part in parts:
            np_.attach_new_node(part.make_copy())
        np_.set_mat(panda_mat(scene.world_at(shape, 0)))
        np_.set_material(materials[shape.appearance], 1)
        if shape.moving:
            movers.append((np_, shape))
    static.flatten_strong()
    if movers:
        rbc.collect()
    return movers

