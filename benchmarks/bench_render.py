"""Render benchmark: our backend against a hand-written pyrender scene of the same meshes.

Prints, side by side in one run:

1. Frame time (render + colour readback, 256x256, best and median of N) of
   1,000 ColorCubes (24-vertex QuadArray, per-vertex colours, scale 0.02),
   each its own Shape3D under its own TransformGroup, drawn through the real
   :class:`scenegraph.compile.SceneExtractor` and our backend; against a
   hand-written pyrender Scene of the same 1,000 meshes (one Mesh per Node,
   the same arrays, camera and ``RenderFlags.FLAT``).  Both render with the
   same GL context and renderer, without MSAA and with colour-only readback;
   the overhead is ours relative to pyrender.  The same pair with pyrender's
   stock settings (4x MSAA + depth readback) is printed for context.
2. The backend cost of one moved TransformGroup among 1,000 shapes against
   among 10: ``tg.setTransform`` then ``renderer.update(compiler)``
   (``sync()`` + diff application, no GL draw), median of N.

    python benchmarks/bench_render.py [--shapes 1000] [--frames 15] [--moves 300]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

from scenegraph import BranchGroup, Locale, Transform3D, TransformGroup, Vector3d, VirtualUniverse
from scenegraph.render.extract import SceneExtractor
from scenegraph.utils.geometry import ColorCube
from scenegraph.render.data import CameraData

SIZE = 256


def _camera(antialias: bool = False) -> CameraData:
    """Java3D's default view: eye at z = 1/tan(π/8), horizontal FOV π/4, square canvas."""
    pose = np.eye(4)
    pose[2, 3] = 1.0 / math.tan(math.pi / 8)
    return CameraData("perspective", math.pi / 4, 1.0, 1.0, 1.0, 0.1, 100.0, pose, SIZE, SIZE, antialias)


def _layout(n: int) -> list[Transform3D]:
    cols = math.ceil(math.sqrt(n))
    out = []
    for i in range(n):
        t = Transform3D()
        t.rot_y(0.3 + 0.01 * i)
        t.set_translation(Vector3d(-0.9 + 1.8 * (i % cols) / cols, -0.9 + 1.8 * (i // cols) / cols, 0.0))
        rx = Transform3D()
        rx.rot_x(0.4)
        t.mul(rx)
        out.append(t)
    return out


def build_universe(n: int):
    """root -> n x (TransformGroup(ALLOW_TRANSFORM_WRITE) -> ColorCube(0.02)); returns (compiler, tgs)."""
    root = BranchGroup()
    tgs = []
    for t in _layout(n):
        tg = TransformGroup(t)
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        tg.add_child(ColorCube(0.02))
        root.add_child(tg)
        tgs.append(tg)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    return SceneExtractor(universe), tgs


def build_pyrender_scene(compiler: SceneExtractor):
    """The same meshes written directly against pyrender: one Mesh per Node, FLAT-ready."""
    import pyrender  # after the backend chose the platform

    scene = pyrender.Scene(bg_color=(0.0, 0.0, 0.0, 1.0), ambient_light=(0.0, 0.0, 0.0))
    for item in compiler.items.values():
        geom = item.geometries[0]
        data = geom._expanded()
        colors = np.column_stack((data["colors"], np.ones(len(data["colors"]), np.float32)))
        prim = pyrender.Primitive(
            positions=data["coords"].astype(np.float32),
            color_0=colors,
            indices=geom._triangles(),
            mode=4,
            material=pyrender.MetallicRoughnessMaterial(baseColorFactor=(1.0, 1.0, 1.0, 1.0),
                                                        metallicFactor=0.0),
        )
        scene.add(pyrender.Mesh([prim]), pose=item.world)
    cam = _camera()
    scene.add(pyrender.PerspectiveCamera(cam.yfov, cam.znear, cam.zfar, cam.aspect), pose=cam.pose)
    return scene


def _times(fn, n: int) -> list[float]:
    fn()  # warm-up (uploads after a scene switch)
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def bench_frames(n_shapes: int, frames: int, rounds: int = 3) -> None:
    from scenegraph.backend import get_offscreen_renderer
    from scenegraph.backend._renderer import FLAT
    from scenegraph.backend.offscreen import _pyrender_offscreen

    renderer = get_offscreen_renderer()
    compiler, _tgs = build_universe(n_shapes)
    renderer.render(compiler, _camera())
    gl = _pyrender_offscreen(SIZE, SIZE)
    scene = build_pyrender_scene(compiler)

    def hand(samples: int, depth: bool):
        def run():
            gl.viewport_width = gl.viewport_height = SIZE
            gl._renderer.samples, gl._renderer.read_depth = samples, depth
            gl.render(scene, FLAT)

        return run

    def ours(antialias: bool, depth: bool):
        cam = _camera(antialias)
        return lambda: renderer.render(compiler, cam, depth=depth)

    ours_rgb, _ = renderer.render(compiler, _camera())
    hand(0, False)()
    hand_rgb = gl.render(scene, FLAT)[0]
    same = int((ours_rgb != hand_rgb).any(axis=2).sum())
    print(f"{n_shapes} ColorCubes, {SIZE}x{SIZE}, frame = render + readback, "
          f"best / median of {frames * rounds}")
    print(f"(the two images differ in {same} pixels)")
    print(f"{'settings':<34}{'ours (ms)':>18}{'pyrender (ms)':>18}{'overhead':>12}")
    for label, aa, depth in (("no MSAA, colour only (Java3D)", False, False),
                             ("4x MSAA + depth (pyrender stock)", True, True)):
        t_ours, t_hand = [], []
        for _ in range(rounds):  # alternate blocks: a scene switch re-uploads meshes
            t_ours += _times(ours(aa, depth), frames)
            t_hand += _times(hand(renderer.antialias_samples if aa else 0, depth), frames)
        mo, mh = statistics.median(t_ours), statistics.median(t_hand)
        print(f"{label:<34}{min(t_ours) * 1e3:>8.1f} / {mo * 1e3:>6.1f}{min(t_hand) * 1e3:>10.1f} / "
              f"{mh * 1e3:>6.1f}{(mo / mh - 1) * 100:>+11.1f}%")


def bench_moves(moves: int) -> None:
    from scenegraph.backend import get_offscreen_renderer

    renderer = get_offscreen_renderer()
    print(f"\none moved TransformGroup: sync + diff application after each setTransform (no draw), "
          f"median of {moves}")
    medians = {}
    for n in (10, 1000):
        compiler, tgs = build_universe(n)
        renderer.update(compiler)
        stats = renderer.scene_stats(compiler)
        before = dict(stats)
        t = Transform3D()
        out = []
        for i in range(moves):
            t.set_translation(Vector3d(0.001 * (i % 7), 0.0, 0.0))
            tgs[i % n].set_transform(t)
            t0 = time.perf_counter()
            renderer.update(compiler)
            out.append(time.perf_counter() - t0)
        medians[n] = statistics.median(out)
        work = {k: stats[k] - before[k] for k in ("pose_updates", "mesh_builds", "nodes_added")}
        print(f"  among {n:>5} shapes: {medians[n] * 1e6:8.1f} µs   (work: {work})")
    print(f"  ratio 1000 / 10: {medians[1000] / medians[10]:.2f}x")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--shapes", type=int, default=1000)
    ap.add_argument("--frames", type=int, default=15)
    ap.add_argument("--moves", type=int, default=300)
    args = ap.parse_args()
    bench_frames(args.shapes, args.frames)
    bench_moves(args.moves)


if __name__ == "__main__":
    main()
