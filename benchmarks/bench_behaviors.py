"""Behaviors benchmark: the per-frame cost of behaviors + sync against the draw.

Prints, in one run and side by side, for N RotationInterpolators (default 1,000), each
spinning its own TransformGroup (ALLOW_TRANSFORM_WRITE) with a ColorCube(0.02)
on a grid and its own Alpha (``Alpha(-1, 4000 + i)``), live in a
SimpleUniverse with a 256x256 off-screen Canvas3D and the universe's
ManualClock advanced by 40 ms a frame, best and median of N frames of:

(a) behaviors: ``universe.process_behaviors()`` (every interpolator runs and
    calls ``setTransform``);
(b) sync: ``renderer.update(compiler)`` (the render seam's ``sync()`` + the
    backend's diff application, no GL draw);
(c) draw: ``renderer.draw(compiler, camera)`` (GL draw + colour readback);

then the share (a + b) / (a + b + c) of the median frame, and whether the
targets hold: behaviors + sync at most 10 % of the frame and at most 2 ms.

Two configurations run in the same process, one after the other on the same
scene: "batched" (``RotationInterpolator``: the scheduler runs them together,
``scenegraph.behaviors._batch``) and the baseline "one by one" (a trivial
subclass, which the scheduler runs through ``processStimulus`` each, the path
every interpolator took before the batch).  The targets apply to "batched".

    python benchmarks/bench_behaviors.py [--count 1000] [--frames 60] [--warmup 10]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

from scenegraph import Alpha, BoundingSphere, BranchGroup, Point3d, RotationInterpolator, Transform3D
from scenegraph import TransformGroup, Vector3d
from scenegraph.primitives import ColorCube
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.view.camera import compute_camera

SIZE = 256
STEP_MS = 40
TARGET_SHARE = 0.10
TARGET_MS = 2.0


class OneByOne(RotationInterpolator):
    """A RotationInterpolator the scheduler does not batch (only the exact class is): the baseline."""


def build_scene(n: int, kind=RotationInterpolator) -> BranchGroup:
    """root -> n x (TransformGroup(ALLOW_TRANSFORM_WRITE) -> ColorCube(0.02) + ``kind``)."""
    root = BranchGroup()
    cols = math.ceil(math.sqrt(n))
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    for i in range(n):
        place = Transform3D()
        place.set_translation(Vector3d(-0.9 + 1.8 * (i % cols) / cols, -0.9 + 1.8 * (i // cols) / cols, 0.0))
        tg_place = TransformGroup(place)
        spin = TransformGroup()
        spin.set_capability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        spin.add_child(ColorCube(0.02))
        rotator = kind(Alpha(-1, 4000 + i), spin)
        rotator.set_scheduling_bounds(bounds)
        spin.add_child(rotator)
        tg_place.add_child(spin)
        root.add_child(tg_place)
    return root



def measure(kind, args) -> tuple[list, list, list, float]:
    """(behaviors, sync, draw) seconds per measured frame, and behaviors run per frame, for ``kind``."""
    from scenegraph.backend import get_offscreen_renderer

    canvas = offscreen_canvas((SIZE, SIZE))
    universe = SimpleUniverse(canvas)
    try:
        universe.get_viewing_platform().set_nominal_viewing_transform()
        universe.add_branch_graph(build_scene(args.count, kind))
        clock = universe.get_clock()
        now = 0
        canvas.render(time=now)  # first frame: builds the seam and uploads every mesh
        compiler = canvas._compiler
        renderer = get_offscreen_renderer()
        view = canvas.get_view()
        behaviors, sync, draw = [], [], []
        ran = 0
        for frame in range(args.warmup + args.frames):
            now += STEP_MS
            clock.set_time(now)
            t0 = time.perf_counter()
            done = universe.process_behaviors()
            t1 = time.perf_counter()
            renderer.update(compiler)
            t2 = time.perf_counter()
            renderer.draw(compiler, compute_camera(view, canvas))
            t3 = time.perf_counter()
            if frame >= args.warmup:
                behaviors.append(t1 - t0)
                sync.append(t2 - t1)
                draw.append(t3 - t2)
                ran += len(done)
    finally:
        universe.cleanup()
    return behaviors, sync, draw, ran / args.frames


def _cell(samples: list[float]) -> str:
    return f"{min(samples) * 1e3:>8.3f} / {statistics.median(samples) * 1e3:>8.3f}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--warmup", type=int, default=10)
    args = ap.parse_args()

    runs = {"batched": measure(RotationInterpolator, args), "one by one": measure(OneByOne, args)}
    print(f"{args.count} RotationInterpolators on {args.count} TransformGroups (ColorCube(0.02) each), "
          f"{SIZE}x{SIZE} off-screen, ManualClock +{STEP_MS} ms a frame")
    print(f"per frame, best / median (ms) of {args.frames} after {args.warmup} warm-up frames; behaviors run "
          "a frame: " + ", ".join(f"{name} {r[3]:.0f}" for name, r in runs.items()))
    print(f"  {'stage':<50}" + "".join(f"{name:>20}" for name in runs))
    rows = {
        "(a) behaviors: process_behaviors()": lambda r: r[0],
        "(b) sync: renderer.update (sync + diff, no draw)": lambda r: r[1],
        "(c) draw: renderer.draw (GL + readback)": lambda r: r[2],
        "(a + b) behaviors + sync": lambda r: [x + y for x, y in zip(r[0], r[1])],
        "(a + b + c) frame": lambda r: [x + y + z for x, y, z in zip(*r[:3])],
    }
    for label, pick in rows.items():
        print(f"  {label:<50}" + "".join(f"{_cell(pick(r)):>20}" for r in runs.values()))
    behaviors, sync, draw, _ = runs["batched"]
    ab = [x + y for x, y in zip(behaviors, sync)]
    frames = [x + y for x, y in zip(ab, draw)]
    ab_ms = statistics.median(ab) * 1e3
    share = statistics.median(ab) / statistics.median(frames)
    base = runs["one by one"]
    base_ab = statistics.median([x + y for x, y in zip(base[0], base[1])]) * 1e3
    ok_share, ok_ms = share <= TARGET_SHARE, ab_ms <= TARGET_MS
    print(f"batched behaviors + sync: {share * 100:.1f} % of the median frame (target <= {TARGET_SHARE * 100:.0f} %: "
          f"{'met' if ok_share else 'NOT met'}), {ab_ms:.3f} ms (target <= {TARGET_MS:.0f} ms: "
          f"{'met' if ok_ms else 'NOT met'}); one by one {base_ab:.3f} ms ({base_ab / ab_ms:.1f}x)")


if __name__ == "__main__":
    main()
