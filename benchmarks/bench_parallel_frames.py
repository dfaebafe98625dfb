"""Frames in parallel: a 100-frame animation rendered serially, on 1 and on 2 worker processes.

The scene: ``--shapes`` (default 600) lit ``Sphere(0.05, GENERATE_NORMALS, divisions, ap)`` (Material,
``--divisions`` default 48; Java3D's default is 16), each under its own TransformGroup orbiting on a
RotationInterpolator of its own period, four lights, drawn at 256x256 for ``--frames`` frames (default
100) at 25 fps: heavy enough (about 0.1 s a frame on the project's 2-core machine) that drawing, not the
start-up of the workers (1.5 to 2.5 s: interpreter and imports, GL context and shaders, first frame, exit),
dominates.  ``--shapes 2000 --divisions 15`` is the other case docs/testing.md quotes (frames light to
rasterise: one core per worker).  Printed, in one run:

* **serial**: ``render_animation(make_scene(), ...)`` in this process (the GL context already made by a
  warm-up frame, so no start-up);
* **pool(1)** and **pool(2)**: ``render_animation(make_scene, ..., executor=process_pool(n))``, the
  pool made inside the timed region: the time *includes* starting the worker processes (spawn: a fresh
  interpreter importing scenegraph, pyrender and making a GL context) and building the scene once per
  chunk;

then the speed-up pool(1) / pool(2) against the target >= 1.7x, and whether the frames are the serial
ones bit for bit.  Each figure is the best of ``--repeat`` runs (default 1; the three kinds interleaved),
and the load average is printed before and after: the speed-up needs two otherwise idle cores.  Frames
go to numbered PNGs in a temporary folder (the writer runs in this process, as in every run).

    python benchmarks/bench_parallel_frames.py [--shapes 600] [--divisions 48] [--frames 100] [--size 256]
        [--chunks N] [--repeat 1]
"""

from __future__ import annotations

import argparse
import functools
import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

from scenegraph import (
    Alpha,
    AmbientLight,
    Appearance,
    BoundingSphere,
    BranchGroup,
    Color3f,
    DirectionalLight,
    Material,
    Point3d,
    PointLight,
    RotationInterpolator,
    Transform3D,
    TransformGroup,
    Vector3f,
)
from scenegraph.testing import process_pool, render_animation
from scenegraph.utils.geometry import Primitive, Sphere


def make_scene(shapes=600, divisions=48):
    """``shapes`` lit spheres, each orbiting the view axis on a RotationInterpolator of its own period."""
    root = BranchGroup()
    everywhere = BoundingSphere(Point3d(0, 0, 0), 100.0)
    for color, direction in ((Color3f(0.9, 0.9, 0.8), Vector3f(-1, -1, -1)),
                             (Color3f(0.3, 0.3, 0.5), Vector3f(1, 0, -1))):
        light = DirectionalLight(color, direction)
        light.setInfluencingBounds(everywhere)
        root.addChild(light)
    point = PointLight()
    point.setPosition(0.0, 0.0, 1.5)
    point.setInfluencingBounds(everywhere)
    root.addChild(point)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.setInfluencingBounds(everywhere)
    root.addChild(ambient)
    golden = math.pi * (3 - math.sqrt(5))
    for k in range(shapes):
        spin = TransformGroup()
        spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        rotator = RotationInterpolator(Alpha(-1, 2000 + 37 * (k % 50)), spin)
        rotator.setSchedulingBounds(everywhere)
        axis = Transform3D()
        axis.rotX(math.pi / 2)  # turn about the view axis (z)
        rotator.setTransformAxis(axis)
        radius = 0.9 * math.sqrt((k + 0.5) / shapes)
        place = Transform3D()
        place.setTranslation(Vector3f(radius * math.cos(k * golden), radius * math.sin(k * golden), 0.0))
        holder = TransformGroup(place)
        ap = Appearance()
        diffuse = Color3f(*(0.3 + 0.7 * (k % 3 == c) for c in range(3)))
        ap.setMaterial(Material(Color3f(0.1, 0.1, 0.1), Color3f(0, 0, 0), diffuse, Color3f(1, 1, 1), 32.0))
        holder.addChild(Sphere(0.05, Primitive.GENERATE_NORMALS, divisions, ap))
        spin.addChild(holder)
        spin.addChild(rotator)
        root.addChild(spin)
    return root


def _timed(call):
    start = time.perf_counter()
    written = call()
    return time.perf_counter() - start, written


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shapes", type=int, default=600)
    parser.add_argument("--divisions", type=int, default=48, help="of each Sphere")
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--chunks", type=int, default=None, help="chunks per run (default: one per worker)")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each kind; the best is printed")
    args = parser.parse_args()
    factory = functools.partial(make_scene, args.shapes, args.divisions)
    fps = 25.0
    common = dict(seconds=args.frames / fps, fps=fps, size=(args.size, args.size), progress=False)
    load_before = os.getloadavg()
    best = {"serial": math.inf, 1: math.inf, 2: math.inf}
    same = {1: True, 2: True}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        render_animation(factory(), out / "warm", seconds=1 / fps, fps=fps, size=(args.size, args.size))
        for _ in range(args.repeat):
            seconds, serial = _timed(lambda: render_animation(factory(), out / "serial", **common))
            best["serial"] = min(best["serial"], seconds)
            expected = [np.asarray(Image.open(p)) for p in serial]
            for workers in (1, 2):
                def run(workers=workers):
                    with process_pool(workers) as pool:  # started inside the timed region
                        return render_animation(factory, out / f"pool{workers}", executor=pool,
                                                chunks=args.chunks, **common)
                seconds, written = _timed(run)
                best[workers] = min(best[workers], seconds)
                same[workers] &= len(written) == len(expected) and all(
                    np.array_equal(np.asarray(Image.open(p)), frame) for p, frame in zip(written, expected))
    n = args.frames
    chunks = "one per worker" if args.chunks is None else str(args.chunks)
    print(f"{n} frames, {args.shapes} lit spheres ({args.divisions} divisions) on RotationInterpolators, "
          f"{args.size}x{args.size}, "
          f"PNG output, chunks: {chunks}, best of {args.repeat}")
    load_after = os.getloadavg()[0]
    print(f"  load average before {load_before[0]:.2f}, after {load_after:.2f} ({os.cpu_count()} cores)")
    serial = best["serial"]
    print(f"  serial, in this process      {serial:7.2f} s  {serial / n * 1000:6.1f} ms/frame")
    for workers in (1, 2):
        print(f"  process_pool({workers}), spawn      {best[workers]:7.2f} s  "
              f"{best[workers] / n * 1000:6.1f} ms/frame  frames identical to serial: {same[workers]}")
    speedup = best[1] / best[2]
    verdict = "meets" if speedup >= 1.7 else "MISSES"
    print(f"  speed-up pool(2) vs pool(1): {speedup:.2f}x ({verdict} the >= 1.7x target; worker start-up "
          "included in both)")


if __name__ == "__main__":
    main()
