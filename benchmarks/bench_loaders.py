"""Loader benchmark: ``scenegraph.load`` against ``trimesh.load_scene`` alone, and a million-node glTF.

Prints, in one run:

(a) a multi-node GLB written here with trimesh (``--nodes`` nodes, default 600,
    in a three-level hierarchy, sharing ``--meshes`` meshes of about 1,300
    triangles each): best and median of ``--rounds`` loads through
    ``trimesh.load_scene(path)`` and through ``scenegraph.load(path)``
    (interleaved, same process), their ratio, and whether it is within the
    target (at most 1.2x);
(b) a glTF of one million nodes (a chain of groups, no meshes): the time
    ``scenegraph.load`` takes to load or refuse it, what it did, and the peak
    memory of that call (``tracemalloc``; a fresh process each, so one case
    does not inherit the other's heap).

    python benchmarks/bench_loaders.py [--nodes 600] [--meshes 12] [--rounds 7]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_RATIO = 1.2


def write_multi_node_glb(path: Path, nodes: int, meshes: int) -> None:
    """A GLB of ``nodes`` nodes in a hierarchy sharing ``meshes`` meshes, written with ``write_glb``.

    The meshes are trimesh icospheres and cylinders (about 1,300 triangles each, vertex colours),
    made into IndexedTriangleArrays; the file is checked to load in trimesh before it is timed.
    """
    import numpy as np
    import trimesh

    from scenegraph import (Appearance, BranchGroup, IndexedTriangleArray, Material, Shape3D, Transform3D,
                            TransformGroup, Vector3d)
    from scenegraph.loaders import write_glb

    rng = np.random.default_rng(1)
    geometries = []
    for k in range(meshes):
        mesh = (trimesh.creation.icosphere(subdivisions=3, radius=0.1) if k % 2
                else trimesh.creation.cylinder(radius=0.08, height=0.2, sections=320))
        vertices, faces = np.asarray(mesh.vertices, np.float32), np.asarray(mesh.faces, np.int32)
        array = IndexedTriangleArray(len(vertices), IndexedTriangleArray.COORDINATES | IndexedTriangleArray.COLOR_3,
                                     faces.size)
        array.set_coordinates(0, vertices.ravel().tolist())
        array.set_colors(0, rng.uniform(0, 1, (len(vertices), 3)).astype(np.float32).ravel().tolist())
        array.set_coordinate_indices(0, faces.ravel().tolist())
        array.set_color_indices(0, faces.ravel().tolist())
        geometries.append(array)
    appearance = Appearance()
    appearance.set_material(Material())
    root = BranchGroup()
    parents = [root]
    for i in range(nodes):
        parent = parents[rng.integers(0, len(parents))] if i > 10 else root
        t = Transform3D()
        t.set_translation(Vector3d(*rng.uniform(-1, 1, 3)))
        group = TransformGroup(t)
        group.set_name(f"node{i}")
        if i % 3:
            group.add_child(Shape3D(geometries[i % meshes], appearance))
        parent.add_child(group)
        if len(parents) < nodes // 10:
            parents.append(group)
    write_glb(root, path)
    trimesh.load_scene(path)


def write_million_nodes(path: Path, count: int = 1_000_000) -> None:
    nodes = [{"name": f"n{i}", "children": [i + 1]} for i in range(count - 1)] + [{"name": f"n{count - 1}"}]
    path.write_text(json.dumps({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                                "nodes": nodes}))


def _million_case(path: str) -> None:
    """Run in a child process: time and peak memory of scenegraph.load on the million-node file."""
    import tracemalloc

    import scenegraph

    tracemalloc.start()
    t0 = time.perf_counter()
    try:
        scene = scenegraph.load(path)
        outcome = f"loaded ({len(scene.get_named_objects())} named objects)"
    except Exception as exc:  # noqa: BLE001 - the outcome is what is reported
        outcome = f"{type(exc).__name__}: {str(exc)[:160]}"
    elapsed = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    print(json.dumps({"seconds": elapsed, "peak_mb": peak / 2**20, "outcome": outcome}))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--nodes", type=int, default=600)
    ap.add_argument("--meshes", type=int, default=12)
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--million-case", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.million_case:
        _million_case(args.million_case)
        return

    import trimesh

    import scenegraph

    with tempfile.TemporaryDirectory() as tmp:
        glb = Path(tmp) / "multi.glb"
        write_multi_node_glb(glb, args.nodes, args.meshes)
        scenegraph.load(glb)  # warm both (imports, caches)
        trimesh.load_scene(glb)
        ours, theirs = [], []
        for _ in range(args.rounds):
            t0 = time.perf_counter()
            trimesh.load_scene(glb)
            t1 = time.perf_counter()
            scene = scenegraph.load(glb)
            t2 = time.perf_counter()
            theirs.append(t1 - t0)
            ours.append(t2 - t1)
        shapes = sum(1 for _ in _shapes(scene.get_scene_group()))
        ratio = statistics.median(ours) / statistics.median(theirs)
        print(f"(a) {glb.stat().st_size / 2**20:.1f} MiB GLB, {args.nodes} nodes, {args.meshes} shared meshes "
              f"({shapes} Shape3Ds loaded); best / median of {args.rounds} loads (ms):")
        print(f"    trimesh.load_scene   {min(theirs) * 1e3:9.1f} / {statistics.median(theirs) * 1e3:9.1f}")
        print(f"    scenegraph.load      {min(ours) * 1e3:9.1f} / {statistics.median(ours) * 1e3:9.1f}")
        print(f"    ratio {ratio:.2f}x (target <= {TARGET_RATIO}x: {'met' if ratio <= TARGET_RATIO else 'NOT met'})")

        big = Path(tmp) / "million.gltf"
        write_million_nodes(big)
        result = subprocess.run([sys.executable, __file__, "--million-case", str(big)],
                                capture_output=True, text=True, timeout=600)
        if result.returncode != 0:
            print(f"(b) million nodes: the child process failed ({result.returncode}): {result.stderr[-400:]}")
            return
        m = json.loads(result.stdout.strip().splitlines()[-1])
        print(f"(b) {big.stat().st_size / 2**20:.0f} MiB glTF, 1,000,000 nodes: {m['seconds']:.2f} s, "
              f"peak {m['peak_mb']:.0f} MiB (tracemalloc): {m['outcome']}")


def _shapes(group):
    from scenegraph import Shape3D

    stack = [group]
    while stack:
        node = stack.pop()
        if isinstance(node, Shape3D):
            yield node
        stack.extend(c for c in getattr(node, "_children", ()) if c is not None)


if __name__ == "__main__":
    main()
