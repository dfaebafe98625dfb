"""Mesh-cache memory benchmark: RSS over attach/detach cycles of a 20,000-triangle branch.

Each cycle builds a new BranchGroup (ALLOW_DETACH) holding one lit Shape3D,
a 20,000-triangle ``TriangleArray`` (coordinates, normals, colours) with a
Material, attaches it to a live universe, renders one 128x128 frame through
the off-screen Canvas3D, detaches it, renders again and drops every
reference to it.  The resident set size (``VmRSS``) is read after each cycle.

Printed side by side, each mode in its own fresh process (RSS never shrinks
back reliably, so the two cannot share one):

* ``now``: the backend as it is (spares held weakly, bounded to 256 meshes
  and 64 MiB of arrays);
* ``kept``: the same backend while the program itself keeps the last 256
  detached branches: their geometry lives on (that memory is the
  program's), and only the byte bound limits the spare meshes;
* ``old``: the previous behaviour, reproduced: the cache's entries used to
  hold their geometry, so every detached branch's geometry stayed alive for
  as long as its spare mesh did (up to 256 of them, no byte bound).  The
  benchmark keeps the last 256 detached branches referenced, as in ``kept``,
  and lifts the byte bound (``max_spare_bytes = None``), which keeps exactly
  what the old cache kept.

The target: after 300 cycles ``now`` is within 10% of its RSS after cycle 1.

    python benchmarks/bench_mesh_cache.py [--cycles 300] [--triangles 20000]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections import deque

import numpy as np

SIZE = 128
MODES = ("now", "kept", "old")
OLD_SPARES = 256  # the previous cache's spare limit: it kept up to this many geometries alive


def rss_mb() -> float:
    """This process's resident set size, in MB (from /proc/self/status)."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS line in /proc/self/status (Linux only)")


def branch(triangles: int, seed: int):
    """A detachable BranchGroup holding one lit Shape3D of ``triangles`` random small triangles."""
    from scenegraph import Appearance, BranchGroup, GeometryArray, Material, Shape3D, TriangleArray

    rng = np.random.default_rng(seed)
    n = 3 * triangles
    centres = np.repeat(rng.uniform(-0.8, 0.8, (triangles, 3)), 3, axis=0)
    coords = (centres + rng.uniform(-0.02, 0.02, (n, 3))).astype(np.float32)
    normals = np.tile(np.array([0.0, 0.0, 1.0], np.float32), (n, 1))
    colors = rng.uniform(0.2, 1.0, (n, 3)).astype(np.float32)
    geometry = TriangleArray(n, GeometryArray.COORDINATES | GeometryArray.NORMALS | GeometryArray.COLOR_3)
    geometry.setCoordinates(0, coords.ravel())
    geometry.setNormals(0, normals.ravel())
    geometry.setColors(0, colors.ravel())
    appearance = Appearance()
    appearance.setMaterial(Material())
    root = BranchGroup()
    root.setCapability(BranchGroup.ALLOW_DETACH)
    root.addChild(Shape3D(geometry, appearance))
    return root


def run(mode: str, cycles: int, triangles: int) -> dict:
    """Run the cycles in this process; returns RSS samples and the cache's state at the end."""
    from scenegraph import AmbientLight, BoundingSphere, BranchGroup, DirectionalLight, Point3d
    from scenegraph.backend import get_offscreen_renderer
    from scenegraph.testing.snapshot import offscreen_universe

    universe = offscreen_universe((SIZE, SIZE))
    canvas = universe.getCanvas()
    lights = BranchGroup()
    for light in (AmbientLight(), DirectionalLight()):
        light.setInfluencingBounds(BoundingSphere(Point3d(0, 0, 0), 100.0))
        lights.addChild(light)
    universe.addBranchGraph(lights)
    canvas.render()
    renderer = get_offscreen_renderer()
    cache = renderer.state(canvas._compiler).meshes
    if mode == "old":
        cache.max_spare_bytes = None
    kept: deque = deque(maxlen=OLD_SPARES)  # "kept", "old": what the old cache's entries kept alive
    samples = {}
    for cycle in range(1, cycles + 1):
        root = branch(triangles, cycle)
        universe.addBranchGraph(root)
        canvas.render()
        root.detach()
        canvas.render()
        if mode in ("kept", "old"):
            kept.append(root)
        del root
        samples[cycle] = rss_mb()
    stats = renderer.scene_stats(canvas._compiler)
    out = {"rss": samples, "spares": cache.spares, "spare_bytes": cache.spare_bytes,
           "entries": len(cache), "builds": stats["mesh_builds"], "evictions": stats["mesh_evictions"]}
    universe.cleanup()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cycles", type=int, default=300)
    ap.add_argument("--triangles", type=int, default=20000)
    ap.add_argument("--mode", choices=MODES, help=argparse.SUPPRESS)  # one mode, in this process
    args = ap.parse_args()
    if args.mode:
        print(json.dumps(run(args.mode, args.cycles, args.triangles)))
        return
    results = {}
    for mode in MODES:
        cmd = [sys.executable, __file__, "--mode", mode, "--cycles", str(args.cycles),
               "--triangles", str(args.triangles)]
        done = subprocess.run(cmd, capture_output=True, text=True, check=True)
        results[mode] = json.loads(done.stdout.strip().splitlines()[-1])
    last = args.cycles
    marks = sorted({1, 10, 100, last} & set(range(1, last + 1)))
    print(f"{args.cycles} attach/detach cycles of a {args.triangles:,}-triangle lit branch, "
          f"{SIZE}x{SIZE} frames; RSS in MB (VmRSS), each mode in a fresh process")
    print(f"{'after cycle':<14}" + "".join(f"{m:>10}" for m in marks) + f"{'last / 1st':>12}")
    for mode, label in (("now", "now"), ("kept", "kept"), ("old", "old")):
        rss = {int(k): v for k, v in results[mode]["rss"].items()}
        print(f"{label:<14}" + "".join(f"{rss[m]:>10.1f}" for m in marks) + f"{rss[last] / rss[1]:>11.2f}x")
    for mode in MODES:
        r = results[mode]
        print(f"  {mode:<5} {r['spares']} spares holding {r['spare_bytes'] / 2**20:.1f} MiB, "
              f"{r['entries']} cache entries, {r['builds']} mesh builds, {r['evictions']} evictions")


if __name__ == "__main__":
    main()
