"""Move benchmark: a frame in which user code moves 1,000 TransformGroups, without the draw.

The scene: 1,000 lit boxes, each a TransformGroup (ALLOW_TRANSFORM_WRITE) with a
Shape3D below it, all sharing one QuadArray (24 vertices, normals) and one
Appearance with a Material; one DirectionalLight and one AmbientLight.  Per
frame:

- **user side**: for each box, ``t.set(matrix_k)`` on one reused Transform3D
  then ``tg.setTransform(t)``; the (1000, 4, 4) matrices of each frame are
  computed up front, outside the timing;
- **sync**: ``renderer.update(extractor)``, the extractor's ``sync()`` and the
  backend's application of the diff (everything up to, not including, the GL draw).

- **bulk**: the same moves written by ``TransformGroupArray.set_transforms`` (one (K, 4, 4) array a
  frame), then the sync (where the scenegraph measured has it; the baseline may not).

Also timed per 1,000 calls: ``tg.setTransform(ndarray)`` directly (a (4, 4)
float64 array) and ``Transform3D.set(ndarray)`` alone.

The same measurement runs on the code at ``--base`` (default /tmp/base: a clean
copy from before the change) in a subprocess, in the same run, and both are
printed side by side with the 3 ms target for user side + sync.

    python benchmarks/bench_moves.py [--boxes 1000] [--frames 40] [--base /tmp/base]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np

TARGET_MS = 3.0


def build(n: int):
    """root -> n x (TransformGroup(ALLOW_TRANSFORM_WRITE) -> Shape3D(shared box, lit)); (extractor, tgs)."""
    from scenegraph import (
        AmbientLight, Appearance, BoundingSphere, BranchGroup, Color3f, DirectionalLight, Locale, Material,
        Point3d, Shape3D, Transform3D, TransformGroup, Vector3d, Vector3f, VirtualUniverse,
    )
    from scenegraph.components.geometry_array import GeometryArray, QuadArray
    from scenegraph.render.extract import SceneExtractor
    from scenegraph.utils.geometry.color_cube import _VERTS

    box = QuadArray(24, GeometryArray.COORDINATES | GeometryArray.NORMALS)
    box.set_coordinates(0, (_VERTS * np.float32(0.02)).astype(np.float64))
    normals = np.repeat(np.array([(0, 0, 1), (0, 0, -1), (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)],
                                 np.float32), 4, axis=0)
    box.set_normals(0, normals)
    ap = Appearance()
    material = Material()
    material.set_diffuse_color(Color3f(0.8, 0.5, 0.3))
    ap.set_material(material)

    root = BranchGroup()
    cols = math.ceil(math.sqrt(n))
    tgs = []
    for i in range(n):
        t = Transform3D()
        t.set_translation(Vector3d(-0.9 + 1.8 * (i % cols) / cols, -0.9 + 1.8 * (i // cols) / cols, 0.0))
        tg = TransformGroup(t)
        tg.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        tg.add_child(Shape3D(box, ap))
        root.add_child(tg)
        tgs.append(tg)
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    for light in (DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(-0.3, -0.4, -1.0)),
                  AmbientLight(Color3f(0.2, 0.2, 0.2))):
        light.set_influencing_bounds(bounds)
        root.add_child(light)
    universe = VirtualUniverse()
    Locale(universe).add_branch_graph(root)
    return SceneExtractor(universe), tgs


def frame_matrices(n: int, frames: int) -> np.ndarray:
    """(frames, n, 4, 4) rigid matrices: each box turned about y and shifted a little, frame by frame."""
    cols = math.ceil(math.sqrt(n))
    i = np.arange(n)
    out = np.zeros((frames, n, 4, 4))
    for f in range(frames):
        a = 0.05 * f + 0.01 * i
        c, s = np.cos(a), np.sin(a)
        m = out[f]
        m[:, 0, 0], m[:, 0, 2], m[:, 1, 1], m[:, 2, 0], m[:, 2, 2] = c, s, 1.0, -s, c
        m[:, 0, 3] = -0.9 + 1.8 * (i % cols) / cols + 0.001 * f
        m[:, 1, 3] = -0.9 + 1.8 * (i // cols) / cols
        m[:, 3, 3] = 1.0
    return out


def measure(n: int, frames: int) -> dict:
    """Per-frame seconds (lists) of the user side and the sync, plus the direct-call timings."""
    from scenegraph import Transform3D
    from scenegraph.backend import get_offscreen_renderer

    renderer = get_offscreen_renderer()
    extractor, tgs = build(n)
    renderer.update(extractor)
    stats = renderer.scene_stats(extractor)
    before = dict(stats)
    mats = frame_matrices(n, frames + 1)
    rows = [[mats[f, k] for k in range(n)] for f in range(frames + 1)]  # (4, 4) views, C-contiguous
    t = Transform3D()
    user, sync = [], []
    for f in range(frames + 1):
        frame = rows[f]
        t0 = time.perf_counter()
        for tg, m in zip(tgs, frame):
            t.set(m)
            tg.setTransform(t)
        t1 = time.perf_counter()
        renderer.update(extractor)
        t2 = time.perf_counter()
        if f:  # frame 0 is a warm-up
            user.append(t1 - t0)
            sync.append(t2 - t1)
    # the result: every item where a fresh extraction puts it
    last = mats[frames]
    worlds = np.stack([extractor.items[(id(tg.render_children()[0]),)].world for tg in tgs])
    exact = bool(np.array_equal(worlds, last))
    work = {k: stats[k] - before[k] for k in ("pose_updates", "mesh_builds", "nodes_added")}

    direct, set_only = [], []
    for f in range(frames):
        frame = rows[f]
        t0 = time.perf_counter()
        for tg, m in zip(tgs, frame):
            tg.setTransform(m)
        t1 = time.perf_counter()
        for m in frame:
            t.set(m)
        t2 = time.perf_counter()
        direct.append(t1 - t0)
        set_only.append(t2 - t1)
        renderer.update(extractor)
    bulk, bulk_sync, bulk_exact = [], [], None
    try:
        from scenegraph import TransformGroupArray
    except ImportError:  # an older scenegraph (the baseline)
        TransformGroupArray = None
    if TransformGroupArray is not None:
        with TransformGroupArray(tgs) as array:
            for f in range(frames + 1):
                t0 = time.perf_counter()
                array.set_transforms(mats[f])
                t1 = time.perf_counter()
                renderer.update(extractor)
                t2 = time.perf_counter()
                if f:
                    bulk.append(t1 - t0)
                    bulk_sync.append(t2 - t1)
            worlds = np.stack([extractor.items[(id(tg.render_children()[0]),)].world for tg in tgs])
            bulk_exact = bool(np.array_equal(worlds, mats[frames]))
    return {"user": user, "sync": sync, "direct": direct, "set": set_only, "exact": exact, "work": work,
            "bulk": bulk, "bulk_sync": bulk_sync, "bulk_exact": bulk_exact,
            "where": os.path.dirname(os.path.dirname(sys.modules["scenegraph"].__file__))}


def _ms(values) -> tuple[float, float]:
    return statistics.median(values) * 1e3, min(values) * 1e3


def report(results: dict, n: int, frames: int) -> None:
    names = list(results)
    print(f"{n} lit boxes, one moved TransformGroup each per frame; per-frame ms, median / best of {frames}")
    for name in names:
        r = results[name]
        print(f"  {name}: scenegraph from {r['where']}; worlds exact: {r['exact']}; work: {r['work']}")
    head = f"{'':<46}" + "".join(f"{name:>22}" for name in names)
    print(head)

    def row(label, key=None, values=None):
        cells = []
        for name in names:
            v = values(results[name]) if values else results[name][key]
            if not v:
                cells.append("n/a")
                continue
            med, best = _ms(v)
            cells.append(f"{med:>11.2f} / {best:>6.2f}")
        print(f"{label:<46}" + "".join(f"{c:>22}" for c in cells))

    row("user side: t.set(m); tg.setTransform(t)", "user")
    row("sync: renderer.update (sync + apply)", "sync")
    row(f"user side + sync (target {TARGET_MS:.0f} ms)",
        values=lambda r: [a + b for a, b in zip(r["user"], r["sync"])])
    row("tg.setTransform(ndarray) x n", "direct")
    row("t.set(ndarray) x n", "set")
    row("bulk: TransformGroupArray.set_transforms", "bulk")
    row("sync after the bulk write", "bulk_sync")
    row(f"bulk + sync (target {TARGET_MS:.0f} ms)", values=lambda r: [a + b for a, b in zip(r["bulk"], r["bulk_sync"])])
    for name in names:
        if results[name]["bulk_exact"] is not None:
            print(f"  {name}: worlds after the bulk writes exact: {results[name]['bulk_exact']}")
    if len(names) == 2:
        a, b = (results[k] for k in names)
        tot = [statistics.median([x + y for x, y in zip(r["user"], r["sync"])]) for r in (a, b)]
        print(f"total speed-up {names[0]} / {names[1]}: {tot[0] / tot[1]:.2f}x; "
              f"{names[1]} {'meets' if tot[1] * 1e3 <= TARGET_MS else 'misses'} the {TARGET_MS:.0f} ms target")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--boxes", type=int, default=1000)
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--base", default="/tmp/base", help="a clean copy to compare against ('' for none)")
    ap.add_argument("--json", action="store_true", help=argparse.SUPPRESS)  # the subprocess's output
    args = ap.parse_args()
    if args.json:
        print(json.dumps(measure(args.boxes, args.frames)))
        return
    results = {}
    if args.base and os.path.isdir(args.base):
        env = dict(os.environ, PYTHONPATH=args.base)
        out = subprocess.run([sys.executable, os.path.abspath(__file__), "--json", "--boxes", str(args.boxes),
                              "--frames", str(args.frames)], env=env, capture_output=True, text=True,
                             check=True, cwd=args.base)
        results["base"] = json.loads(out.stdout.strip().splitlines()[-1])
    results["this"] = measure(args.boxes, args.frames)
    report(results, args.boxes, args.frames)


if __name__ == "__main__":
    main()
