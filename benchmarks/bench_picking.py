"""Picking benchmark: a ray against a 100,000-triangle mesh, and against 10,000 shapes.

Bounds picking first (``BranchGroup.pickAllSorted`` through ``PickTool.BOUNDS``), then geometry picking
(``PickTool.GEOMETRY_INTERSECT_INFO``, every triangle of each candidate tested at once with numpy).  No
window and no GL: picking is pure Python + numpy.

    python benchmarks/bench_picking.py [--repeat 20]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from scenegraph import (
    BranchGroup, GeometryArray, IndexedTriangleArray, Locale, PickTool, Point3d, Shape3D, Transform3D,
    TransformGroup, TriangleArray, Vector3d, VirtualUniverse,
)


def grid_mesh(n: int) -> IndexedTriangleArray:
    """An n x n vertex grid over [-1, 1]^2 at z = 0: 2 (n-1)^2 triangles."""
    xs = np.linspace(-1.0, 1.0, n)
    x, y = np.meshgrid(xs, xs)
    coords = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1)
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).ravel()
    mesh = IndexedTriangleArray(n * n, GeometryArray.COORDINATES, len(faces))
    mesh.setCoordinates(0, coords.ravel().tolist())
    mesh.setCoordinateIndices(0, faces.tolist())
    return mesh


def many_shapes(count: int) -> BranchGroup:
    """``count`` small triangles on a grid in the z = 0 plane, each under its own TransformGroup."""
    root = BranchGroup()
    side = int(np.ceil(np.sqrt(count)))
    for k in range(count):
        ta = TriangleArray(3, GeometryArray.COORDINATES)
        ta.setCoordinates(0, [-0.4, -0.4, 0, 0.4, -0.4, 0, 0, 0.4, 0])
        tg = TransformGroup()
        t = Transform3D()
        t.setTranslation(Vector3d(k % side - side / 2, k // side - side / 2, -float(k % 7)))
        tg.setTransform(t)
        tg.addChild(Shape3D(ta))
        root.addChild(tg)
    return root


def live(root: BranchGroup) -> BranchGroup:
    Locale(VirtualUniverse()).addBranchGraph(root)
    return root


def timed(tool: PickTool, mode: int, repeat: int) -> tuple[float, float, object]:
    """(first call ms, best of the next ``repeat`` calls ms, last result): the first geometry pick builds the
    geometry's primitive tables, later ones reuse them until the geometry changes."""
    tool.setMode(mode)
    times, result = [], None
    for _ in range(repeat + 1):
        start = time.perf_counter()
        result = tool.pickClosest()
        times.append(time.perf_counter() - start)
    return times[0] * 1000.0, min(times[1:]) * 1000.0, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    args = parser.parse_args()

    mesh_root = BranchGroup()
    mesh = grid_mesh(225)  # 2 * 224^2 = 100,352 triangles
    mesh_root.addChild(Shape3D(mesh))
    tool = PickTool(live(mesh_root))
    tool.setShapeRay(Point3d(0.123, -0.456, 5.0), Vector3d(0, 0, -1))
    triangles = len(mesh._triangles())
    for label, root in ((f"mesh of {triangles} triangles", None), ("10000 shapes", many_shapes(10_000))):
        if root is not None:
            tool = PickTool(live(root))
            tool.setShapeRay(Point3d(0.0, 0.0, 5.0), Vector3d(0, 0, -1))
        for name, mode in (("bounds", PickTool.BOUNDS), ("geometry", PickTool.GEOMETRY_INTERSECT_INFO)):
            first, best, result = timed(tool, mode, args.repeat)
            extra = f", hit at {result.getIntersection(0).getDistance():.3f}" if mode != PickTool.BOUNDS else ""
            print(f"{label:>28}, {name:>8} pickClosest: first {first:8.3f} ms, then {best:8.3f} ms{extra}")

if __name__ == "__main__":
    main()
