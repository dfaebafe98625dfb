"""Core benchmark: build a 10,000-node scene graph and report its world bounds.

Prints, side by side in one run, our figures and a baseline doing the same job
with trimesh.Scene (a transform tree of the same shape, whose ``bounds`` walks
every node).  Figures are best-of-N wall times on this machine.

    python benchmarks/bench_core.py [--shapes 5000] [--repeat 5]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from scenegraph import (
    BranchGroup,
    GeometryArray,
    Locale,
    Shape3D,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3d,
    VirtualUniverse,
)

# one tetrahedron, 4 triangles
_TETRA = np.array(
    [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0], [0, 0, 1], [1, 0, 0],
     [0, 0, 0], [0, 1, 0], [0, 0, 1], [1, 0, 0], [0, 0, 1], [0, 1, 0]], dtype=float
) * 0.1


def _poses(n: int) -> np.ndarray:
    i = np.arange(n)
    return np.stack([np.cos(i) * (1 + i % 50), np.sin(i) * (1 + i % 50), (i % 7) - 3.0], axis=1)


def build_ours(n_shapes: int):
    """root BranchGroup -> n x (TransformGroup -> Shape3D): 2n + 1 nodes, each shape its own geometry."""
    root = BranchGroup()
    root.set_capability(BranchGroup.ALLOW_DETACH)
    tgs = []
    for i, (x, y, z) in enumerate(_poses(n_shapes)):
        t = Transform3D()
        t.rot_z(0.01 * i)
        t.set_translation(Vector3d(x, y, z))
        tg = TransformGroup(t)
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        geom = TriangleArray(12, GeometryArray.COORDINATES)
        geom.set_coordinates(0, _TETRA)
        tg.add_child(Shape3D(geom))
        root.add_child(tg)
        tgs.append(tg)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    return root, tgs


def world_bounds_ours(root):
    b = root.get_world_bounds()
    return np.array(b.get_center()), b.get_radius()


def build_trimesh(n_shapes: int):
    import trimesh

    scene = trimesh.Scene()
    for i, (x, y, z) in enumerate(_poses(n_shapes)):
        mesh = trimesh.Trimesh(vertices=_TETRA, faces=np.arange(12).reshape(4, 3), process=False)
        m = trimesh.transformations.rotation_matrix(0.01 * i, [0, 0, 1])
        m[:3, 3] = (x, y, z)
        scene.add_geometry(mesh, node_name=f"n{i}", transform=m)
    return scene


def best(fn, repeat: int) -> tuple[float, object]:
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return min(times), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shapes", type=int, default=5000, help="TransformGroup+Shape3D pairs (nodes = 2n+1)")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    n = args.shapes

    builds, colds = [], []
    for _ in range(args.repeat):  # a fresh graph each time: the first query has nothing cached
        start = time.perf_counter()
        root, tgs = build_ours(n)
        mid = time.perf_counter()
        center, radius = world_bounds_ours(root)
        builds.append(mid - start)
        colds.append(time.perf_counter() - mid)
    t_build, t_cold = min(builds), min(colds)
    nodes = 2 * n + 1
    t_warm, _ = best(lambda: world_bounds_ours(root), args.repeat)
    move = Transform3D()

    def move_one():
        move.set_translation(Vector3d(0.0, 0.0, math.sin(time.perf_counter())))
        tgs[n // 2].set_transform(move)
        return world_bounds_ours(root)

    t_move, _ = best(move_one, args.repeat)

    t_tm_build, scene = best(lambda: build_trimesh(n), max(1, args.repeat // 2))

    def tm_bounds():
        scene._cache.clear()  # trimesh caches scene bounds until the graph changes
        return scene.bounds

    t_tm_bounds, tm_box = best(tm_bounds, args.repeat)

    print(f"scene graph of {nodes} nodes ({n} TransformGroup + {n} Shape3D + root), best of {args.repeat}")
    print(f"{'step':<44}{'scenegraph':>12}{'trimesh.Scene':>15}")
    print(f"{'build (incl. addBranchGraph: live)':<44}{t_build * 1e3:>10.1f}ms{t_tm_build * 1e3:>13.1f}ms")
    print(f"{'world bounds, cold (nothing cached)':<44}{t_cold * 1e3:>10.1f}ms{t_tm_bounds * 1e3:>13.1f}ms")
    print(f"{'world bounds, cached':<44}{t_warm * 1e3:>10.3f}ms{'':>15}")
    print(f"{'move one TransformGroup + world bounds':<44}{t_move * 1e3:>10.3f}ms{'':>15}")
    print(f"{'build + first world bounds':<44}{(t_build + t_cold) * 1e3:>10.1f}ms"
          f"{(t_tm_build + t_tm_bounds) * 1e3:>13.1f}ms")
    print(f"world bounds: sphere center {np.round(center, 3)} radius {radius:.3f}; "
          f"trimesh box {np.round(tm_box[0], 3)}..{np.round(tm_box[1], 3)}")


if __name__ == "__main__":
    main()
