"""Lighting benchmark: Java3D's fixed-function lighting through our shaders against pyrender's own PBR.

Prints, side by side in one run, the frame time (render + colour readback,
256x256, best and median of N frames) of the same scene drawn two ways:

* **ours**: 200 lit ``Sphere(0.06, GENERATE_NORMALS, ap)`` (Material, 16
  divisions, 128 triangles each), each under its own TransformGroup, and 8
  lights (3 DirectionalLights, 3 PointLights, 2 SpotLights, plus an
  AmbientLight, all bounded by a sphere of radius 100), drawn through the
  real :class:`scenegraph.compile.SceneExtractor` and our backend: per-vertex
  Blinn-Phong in ``shaders/j3d.vert``, the light set chosen per shape by the
  compiler;
* **pyrender PBR**: a hand-written pyrender Scene of the same 200 meshes (one
  Node each, the same vertex arrays and poses, a MetallicRoughnessMaterial)
  with the same 8 lights as pyrender lights (3 directional, 3 point, 2 spot,
  the ambient as ``ambient_light``), drawn by pyrender's stock forward pass
  and PBR shader.

Both use the same GL context and renderer, without MSAA and with colour-only
readback.  The ratio ours / pyrender is the figure of merit (goal: <= 1.3).

    python benchmarks/bench_lighting.py [--spheres 200] [--frames 30]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

from scenegraph import (
    AmbientLight,
    Appearance,
    BoundingSphere,
    BranchGroup,
    Color3f,
    DirectionalLight,
    Locale,
    Material,
    Point3d,
    Point3f,
    PointLight,
    SpotLight,
    Transform3D,
    TransformGroup,
    Vector3d,
    Vector3f,
    VirtualUniverse,
)
from scenegraph.render.extract import SceneExtractor
from scenegraph.utils.geometry import Primitive, Sphere
from scenegraph.render.data import CameraData

SIZE = 256

DIRECTIONS = [(-1.0, -1.0, -1.0), (1.0, -0.5, -1.0), (0.0, 1.0, -1.0)]
POINTS = [(0.8, 0.8, 1.0), (-0.8, 0.5, 1.0), (0.0, -0.9, 0.8)]
SPOTS = [((0.0, 0.0, 2.0), (0.0, 0.0, -1.0)), ((1.5, 0.0, 1.5), (-1.0, 0.0, -1.0))]
COLORS = [
    (0.6, 0.6, 0.6),
    (0.3, 0.3, 0.6),
    (0.5, 0.3, 0.3),
    (0.4, 0.4, 0.2),
    (0.2, 0.4, 0.4),
    (0.5, 0.5, 0.5),
    (0.7, 0.7, 0.7),
    (0.6, 0.2, 0.6),
]


def _camera() -> CameraData:
    """Java3D's default view: eye at z = 1/tan(π/8), horizontal FOV π/4, square canvas."""
    pose = np.eye(4)
    pose[2, 3] = 1.0 / math.tan(math.pi / 8)
    return CameraData("perspective", math.pi / 4, 1.0, 1.0, 1.0, 0.1, 100.0, pose, SIZE, SIZE, False)


def _lights(root: BranchGroup) -> None:
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    colors = iter(COLORS)
    lights = [DirectionalLight(Color3f(*next(colors)), Vector3f(*d)) for d in DIRECTIONS]
    lights += [PointLight(Color3f(*next(colors)), Point3f(*p), Point3f(1.0, 0.0, 0.0)) for p in POINTS]
    lights += [
        SpotLight(Color3f(*next(colors)), Point3f(*p), Point3f(1.0, 0.0, 0.0), Vector3f(*d), 0.6, 4.0)
        for p, d in SPOTS
    ]
    lights.append(AmbientLight(Color3f(0.2, 0.2, 0.2)))
    for light in lights:
        light.setInfluencingBounds(bounds)
        root.addChild(light)


def build_universe(n: int) -> SceneExtractor:
    root = BranchGroup()
    cols = math.ceil(math.sqrt(n))
    for i in range(n):
        ap = Appearance()
        material = Material()
        material.setDiffuseColor(Color3f(0.8, 0.3 + 0.5 * (i % 2), 0.3))
        ap.setMaterial(material)
        t = Transform3D()
        t.setTranslation(Vector3d(-0.9 + 1.8 * (i % cols) / cols, -0.9 + 1.8 * (i // cols) / cols, 0.0))
        tg = TransformGroup(t)
        tg.addChild(Sphere(0.06, Primitive.GENERATE_NORMALS, ap))
        root.addChild(tg)
    _lights(root)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    return SceneExtractor(universe)


def build_pyrender_scene(compiler: SceneExtractor):
    """The same meshes and lights written directly against pyrender (its PBR material and shader)."""
    import pyrender  # after the backend chose the platform

    from scenegraph.backend._scene_state import _light_pose

    scene = pyrender.Scene(bg_color=(0.0, 0.0, 0.0, 1.0), ambient_light=(0.2, 0.2, 0.2))
    meshes = {}
    for item in compiler.items.values():
        geom = item.geometries[0]
        key = (id(geom), item.appearance.material.diffuse)
        if key not in meshes:
            data = geom._expanded()
            material = pyrender.MetallicRoughnessMaterial(
                baseColorFactor=(*item.appearance.material.diffuse, 1.0),
                metallicFactor=0.0,
                roughnessFactor=0.5,
            )
            prim = pyrender.Primitive(
                positions=np.asarray(data["coords"], np.float32),
                normals=np.asarray(data["normals"], np.float32),
                indices=np.asarray(geom._triangles(), np.int64).reshape(-1, 3),
                mode=4,
                material=material,
            )
            meshes[key] = pyrender.Mesh([prim])
        scene.add(meshes[key], pose=np.array(item.world))
    for light in compiler.environment.lights.values():
        if light.kind == "directional":
            pl = pyrender.DirectionalLight(color=light.color, intensity=1.0)
        elif light.kind == "point":
            pl = pyrender.PointLight(color=light.color, intensity=1.0)
        elif light.kind == "spot":
            pl = pyrender.SpotLight(
                color=light.color, intensity=1.0, innerConeAngle=0.0, outerConeAngle=light.spread
            )
        else:
            continue
        scene.add(pl, pose=_light_pose(light))
    cam = _camera()
    scene.add(pyrender.PerspectiveCamera(cam.yfov, cam.znear, cam.zfar, cam.aspect), pose=cam.pose)
    return scene


def _time(fn, frames: int) -> tuple[float, float]:
    fn()  # warm up: uploads, shader compilation
    fn()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times)


def main(argv=None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spheres", type=int, default=200)
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args(argv)

    from scenegraph.backend import get_offscreen_renderer
    from scenegraph.backend.offscreen import _pyrender_offscreen

    renderer = get_offscreen_renderer()
    compiler = build_universe(args.spheres)
    camera = _camera()
    renderer.render(compiler, camera)  # builds the scene; the compiler's items and environment exist now
    lit = sum(1 for i in compiler.items.values() if len(i.lights) == 9)
    pr_scene = build_pyrender_scene(compiler)
    gl = _pyrender_offscreen(SIZE, SIZE)
    gl.viewport_width = gl.viewport_height = SIZE
    inner = gl._renderer

    def ours():
        renderer.render(compiler, camera)

    def pbr():
        inner.samples, inner.read_depth, inner.orthographic = 0, False, False
        gl.render(pr_scene)

    ours_best, ours_median = _time(ours, args.frames)
    pbr_best, pbr_median = _time(pbr, args.frames)
    ratio = ours_median / pbr_median
    print(
        f"{args.spheres} lit spheres (128 triangles each), 8 lights + ambient, {SIZE}x{SIZE}, "
        f"no MSAA, colour readback; {lit}/{len(compiler.items)} spheres lit by all 9 lights"
    )
    print(f"  {'':28s} {'best ms':>9s} {'median ms':>10s}")
    print(f"  {'ours (fixed-function GLSL)':28s} {1e3 * ours_best:9.2f} {1e3 * ours_median:10.2f}")
    print(f"  {'pyrender PBR, same meshes':28s} {1e3 * pbr_best:9.2f} {1e3 * pbr_median:10.2f}")
    print(f"  ratio ours / pyrender (median): {ratio:.2f}x  (goal <= 1.3x)")
    compiler.close()
    return {"ours_ms": 1e3 * ours_median, "pyrender_ms": 1e3 * pbr_median, "ratio": ratio}


if __name__ == "__main__":
    main()
