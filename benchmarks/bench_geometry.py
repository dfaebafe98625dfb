"""Geometry update benchmark: a 100,000-triangle IndexedTriangleArray changed every frame.

Side by side in one run:

- ours: an ``IndexedTriangleArray(BY_REFERENCE | USE_COORD_INDEX_ONLY)`` whose float32 coordinate array is
  changed in place inside ``updateData`` every frame, then ``canvas.render()`` (the compile step
  restyles the one shape, the backend rebuilds its mesh, draws, reads back colour);
- baseline: a hand-written pyrender loop that rebuilds the same mesh every frame
  (``pyrender.Mesh`` from the same positions, colours and faces; ``scene.remove_node`` /
  ``scene.add``), renders and reads back colour, with the same flags, size and camera.

    python benchmarks/bench_geometry.py [--frames 100] [--size 256]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from scenegraph import (
    BranchGroup,
    GeometryArray,
    IndexedTriangleArray,
    Shape3D,
)
from scenegraph.testing.snapshot import offscreen_universe


def grid(n: int):
    """An n x n vertex grid over [-0.9, 0.9]^2: 2 (n-1)^2 triangles."""
    xs = np.linspace(-0.9, 0.9, n)
    x, y = np.meshgrid(xs, xs)
    coords = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1).astype(np.float32)
    colors = np.stack([(x.ravel() + 1) / 2, (y.ravel() + 1) / 2, np.full(n * n, 0.5)], axis=1).astype(np.float32)
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int32)
    return coords, colors, faces


def wave(coords: np.ndarray, base: np.ndarray, frame: int) -> None:
    coords[:, 2] = 0.05 * np.sin(base[:, 0] * 8 + frame * 0.3)


def run_ours(base, colors, faces, frames, size):
    fmt = (GeometryArray.COORDINATES | GeometryArray.COLOR_3 | GeometryArray.BY_REFERENCE
           | GeometryArray.USE_COORD_INDEX_ONLY)
    geom = IndexedTriangleArray(len(base), fmt, faces.size)
    geom.set_capability(GeometryArray.ALLOW_REF_DATA_WRITE)
    coords = base.copy()
    geom.set_coord_ref_float(coords.ravel())
    geom.set_color_ref_float(colors.ravel())
    geom.set_coordinate_indices(0, faces.ravel())
    root = BranchGroup()
    root.add_child(Shape3D(geom))
    universe = offscreen_universe(size)
    universe.add_branch_graph(root)
    canvas = universe.get_canvas()
    canvas.render()  # first frame: context, shaders
    flat = coords.ravel()
    times = []
    for frame in range(frames):
        start = time.perf_counter()
        geom.update_data(lambda g: wave(flat.reshape(-1, 3), base, frame))
        canvas.render()
        times.append(time.perf_counter() - start)
    universe.cleanup()
    return times


def run_pyrender(base, colors, faces, frames, size):
    """Hand-written pyrender on the same GL context, single-sampled, colour only, RenderFlags.FLAT."""
    import pyrender

    from scenegraph.backend._renderer import FLAT
    from scenegraph.backend.offscreen import _pyrender_offscreen

    gl = _pyrender_offscreen(*size)
    gl.viewport_width, gl.viewport_height = size
    gl._renderer.samples, gl._renderer.read_depth = 0, False  # as Java3D (and ours): no MSAA, no depth
    scene = pyrender.Scene(bg_color=(0, 0, 0, 1.0))
    pose = np.eye(4)
    pose[2, 3] = 1 / math.tan(math.pi / 8)
    scene.add(pyrender.PerspectiveCamera(yfov=math.pi / 4, znear=0.553642, zfar=55.3642, aspectRatio=1.0), pose=pose)
    material = pyrender.MetallicRoughnessMaterial(baseColorFactor=(1, 1, 1, 1))
    rgba = np.c_[colors, np.ones(len(colors), np.float32)]
    coords = base.copy()
    node = None
    times = []
    for frame in range(frames + 1):
        start = time.perf_counter()
        wave(coords, base, frame)
        prim = pyrender.Primitive(positions=coords, color_0=rgba, indices=faces, material=material, mode=4)
        if node is not None:
            scene.remove_node(node)
        node = scene.add(pyrender.Mesh([prim]))
        gl.render(scene, FLAT)
        if frame:  # frame 0 compiles shaders
            times.append(time.perf_counter() - start)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--grid", type=int, default=225, help="vertices per side (225 -> 100,352 triangles)")
    args = parser.parse_args()
    base, colors, faces = grid(args.grid)
    size = (args.size, args.size)
    ours = run_ours(base, colors, faces, args.frames, size)
    theirs = run_pyrender(base, colors, faces, args.frames, size)
    print(f"{len(faces):,} triangles, {len(base):,} vertices, {args.frames} frames at {args.size}x{args.size}")
    print(f"{'':38}{'median':>10}{'best':>10}{'total':>10}")
    for name, t in (("scenegraph (BY_REFERENCE + updateData)", ours), ("pyrender, mesh rebuilt each frame", theirs)):
        print(f"{name:38}{np.median(t) * 1e3:>8.1f}ms{min(t) * 1e3:>8.1f}ms{sum(t):>9.2f}s")
    print(f"ratio (median): {np.median(ours) / np.median(theirs):.2f}x  (target <= 1.5x)")


if __name__ == "__main__":
    main()
