"""Issue 12 benchmark: frame times of the issue's scenes, our backend uncompiled / compiled against pyrender.

Prints one table, every row measured side by side in one run.  Each column runs in its own
subprocess (its own GL context), built once; the parent then interleaves the columns in rounds
(forward, then backward order) so the host's noise spreads over all of them.  A cell is
``best / median`` ms of the frames measured for it; a frame is user code (moving rows: the new
transforms) + render + colour readback, 256x256, no MSAA, the same for every column.

Rows (the issue's list; scenes in ``_scenes.py``): 1,000 / 10,000 static lit boxes with 8
appearances (TransformGroup + Shape3D sharing one IndexedTriangleArray with normals), 1,000 moving
boxes (ALLOW_TRANSFORM_WRITE, a new transform every frame), 10,000 static + 10 moving, 1,000 ``Box``
primitives (six Shape3D faces each; compared with row 1's 1,000 single-shape boxes), one
~100k-triangle mesh, and the multi-node GLB of ``bench_loaders.write_multi_node_glb`` loaded with
``scenegraph.load``.

Columns
    naive pyrender   a hand-written pyrender.Scene, one Node per Shape3D (the Nodes of one geometry and
                     appearance share one Mesh), our camera, drawn by pyrender's OffscreenRenderer (the
                     backend's, MSAA off, colour readback only).  Our backend lights per vertex with
                     Java3D's formula and pyrender's shader is PBR, so the pyrender columns carry that
                     lighting baked into vertex colours and draw with RenderFlags.FLAT (same pixels);
                     the loaded glTF model is PBR on both sides (pyrender lights mirroring ours).
    ours uncompiled  a SimpleUniverse on an off-screen Canvas3D (``scenegraph.snapshot``), ``canvas.render()``.
    ours compiled    the same with ``BranchGroup.compile()`` before ``addBranchGraph``.
    floor            static shapes: one pre-transformed pyrender mesh per appearance; moving shapes:
                     one instanced pyrender mesh per appearance (``poses=``, the pose buffer rewritten
                     every frame).
    Panda3D          optional (``import panda3d``, or ``--panda-path``, default /tmp/p3d): static shapes
                     ``flattenStrong()``, moving ones under a RigidBodyCombiner; headless EGL buffer with
                     a RAM copy of the colour each frame.  "n/a (reason)" where it cannot run.
    peak RSS         ``ru_maxrss`` of the ours-compiled process after its frames (row 1 also: the RSS growth
                     between frame 100 and frame ``--frames-long`` of our compiled case).
    picture          mean absolute difference (0-255 levels, frame 0) of ours uncompiled against the floor
                     (and of the other columns against the floor): near 0 means the same picture.
    targets          the issue's ratios (medians), measured, met / NOT met.

User-side cost of the moving rows (the new transforms, by user code) is printed under the table.

    python benchmarks/bench_compile.py [--rows 1,2,...] [--frames N] [--quick] [--frames-long 10000]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import logging
import math
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

import _scenes  # noqa: E402

logging.getLogger("trimesh").setLevel(logging.ERROR)  # "unable to use sparse matrix" (no scipy): harmless

SIZE = 256
COLUMNS = ["naive", "ours", "ours_c", "floor", "panda"]
TITLES = {"naive": "naive pyrender", "ours": "ours uncompiled", "ours_c": "ours compiled", "floor": "floor",
          "panda": "Panda3D"}
ROWS = {
    1: {"label": "1,000 static boxes, 8 apps", "kind": "boxes", "static": 1000, "frames": 12},
    2: {"label": "10,000 static boxes, 8 apps", "kind": "boxes", "static": 10000, "frames": 6},
    3: {"label": "1,000 moving boxes", "kind": "boxes", "moving": 1000, "frames": 12},
    4: {"label": "10,000 static + 10 moving", "kind": "boxes", "static": 10000, "moving": 10, "frames": 6},
    5: {"label": "1,000 Box primitives (6 faces)", "kind": "boxprims", "static": 1000, "frames": 12},
    6: {"label": "one 100k-triangle mesh", "kind": "mesh", "count": 159, "frames": 12},
    7: {"label": "loaded GLB (600 nodes)", "kind": "glb", "nodes": 600, "meshes": 12, "frames": 12},
}
NEEDS = {4: 2, 5: 1}  # the ratio of row 4 is against row 2, of row 5 against row 1


def tiny(spec: dict, n: int) -> dict:
    """``spec`` at a smoke-test size: at most ``n`` boxes (10 moving), a coarse sphere, a small GLB."""
    out = dict(spec)
    for key in ("static", "moving"):
        if key in out:
            out[key] = min(out[key], n if key == "static" or "static" not in out else 10)
    out["count"] = min(out.get("count", 8), 8)
    out["nodes"], out["meshes"] = min(out.get("nodes", n), n), min(out.get("meshes", 2), 2)
    out["label"] = spec["label"] + f" (tiny {n})"
    return out


def _rss_now_mb() -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


# -- the systems ------------------------------------------------------------------------------------------
class Cell:
    """One system drawing one row: built, frame 0 drawn (uploads) and kept as ``image0``."""

    def __init__(self, scene, size):
        self.scene, self.size, self.frame_no = scene, size, 0

    def move(self, frame: int) -> None:
        pass

    def draw(self):
        raise NotImplementedError

    def frames(self, n: int) -> list:
        """``n`` frames: [(frame seconds, of which user-side seconds)]."""
        out = []
        for _ in range(n):
            self.frame_no += 1
            t0 = time.perf_counter()
            self.move(self.frame_no)
            t1 = time.perf_counter()
            self.draw()
            t2 = time.perf_counter()
            out.append((t2 - t0, t1 - t0))
        return out

    def long(self, n: int) -> dict:
        """RSS at the 100th and the ``n``-th of ``n`` more frames."""
        at100 = None
        t0 = time.perf_counter()
        for k in range(1, n + 1):
            self.frames(1)
            if k == min(100, n):
                at100 = _rss_now_mb()
        return {"frames": n, "rss100": at100, "rssN": _rss_now_mb(), "seconds": time.perf_counter() - t0}

    def close(self) -> None:
        pass


def _camera(size):
    from scenegraph.snapshot import offscreen_universe
    from scenegraph.view.camera import compute_camera

    universe = offscreen_universe((size, size))
    canvas = universe.get_canvas()
    cam = compute_camera(canvas.get_view(), canvas)
    universe.cleanup()
    return cam


class OursCell(Cell):
    def __init__(self, scene, size, compiled: bool):
        super().__init__(scene, size)
        from scenegraph.snapshot import offscreen_universe

        root, self.movers = _scenes.build_ours(scene)
        if compiled:
            root.compile()
        self.universe = offscreen_universe((size, size))
        self.universe.add_branch_graph(root)
        self.canvas = self.universe.get_canvas()
        self.image0 = np.asarray(self.canvas.render())

    def move(self, frame):
        if self.movers:
            _scenes.move_ours(self.scene, self.movers, frame)

    def draw(self):
        return self.canvas.render()

    def close(self):
        self.universe.cleanup()


class PyrenderCell(Cell):
    def __init__(self, scene, size, floor: bool):
        super().__init__(scene, size)
        import pyrender

        from scenegraph.backend.offscreen import _pyrender_offscreen

        camera = _camera(size)
        self.gl = _pyrender_offscreen(size, size)
        self._saved = (self.gl._renderer.samples, self.gl._renderer.read_depth)  # put back by close()
        self.flags = pyrender.RenderFlags.NONE if scene.kind == "glb" else pyrender.RenderFlags.FLAT
        self.floor = floor
        if floor:
            self.ps, self.movers = _scenes.pyrender_floor(scene, camera)
        else:
            self.ps, self.movers = _scenes.pyrender_naive(scene, camera)
        self.image0 = np.array(self.draw())

    def move(self, frame):
        if not self.movers:
            return
        if self.floor:
            _scenes.move_floor(self.scene, self.movers, frame)
        else:
            _scenes.move_naive(self.scene, self.ps, self.movers, frame)

    def draw(self):
        gl = self.gl
        gl.viewport_width = gl.viewport_height = self.size
        gl._renderer.samples, gl._renderer.read_depth = 0, False
        out = gl.render(self.ps, self.flags)
        return out[0] if isinstance(out, tuple) else out

    def close(self):
        self.gl._renderer.samples, self.gl._renderer.read_depth = self._saved


class PandaCell(Cell):
    def __init__(self, scene, size):
        super().__init__(scene, size)
        from panda3d.core import loadPrcFileData

        loadPrcFileData("", f"load-display p3headlessgl\nwindow-type offscreen\nwin-size {size} {size}\n"
                            "audio-library-name null\nsync-video 0\nframebuffer-multisample 0\n"
                            "notify-level error\ndefault-directnotify-level error\n")
        from direct.showbase.ShowBase import ShowBase
        from panda3d.core import GraphicsOutput, Texture

        self.base = ShowBase()
        self.base.set_background_color(0, 0, 0, 1)
        camera = _camera(size)
        self.movers = _scenes.panda_scene(scene, camera, self.base)
        self.tex = Texture()
        self.base.win.add_render_texture(self.tex, GraphicsOutput.RTM_copy_ram)
        self.image0 = self.draw()

    def move(self, frame):
        amp = self.scene.amplitude
        for np_, shape in self.movers:
            w = shape.world
            np_.set_pos(w[0, 3] + amp * math.sin(0.2 * frame + shape.phase), w[1, 3], w[2, 3])

    def draw(self):
        self.base.graphicsEngine.render_frame()
        data = self.tex.get_ram_image_as("RGB")
        img = np.frombuffer(memoryview(data), np.uint8).reshape(self.tex.get_y_size(), self.tex.get_x_size(), 3)
        return img[::-1]


def make_cell(column: str, scene, size: int) -> Cell:
    if column == "naive":
        return PyrenderCell(scene, size, floor=False)
    if column == "floor":
        return PyrenderCell(scene, size, floor=True)
    if column in ("ours", "ours_c"):
        return OursCell(scene, size, compiled=column == "ours_c")
    if column == "panda":
        return PandaCell(scene, size)
    raise ValueError(column)


# -- worker processes -------------------------------------------------------------------------------------
def _worker(config: dict) -> None:
    """Run in a child: build one cell, then answer ``frames`` / ``long`` / ``rss`` / ``quit`` on stdin."""
    def reply(obj):
        sys.stdout.write("@@" + json.dumps(obj) + "\n")
        sys.stdout.flush()

    try:
        scene = _scenes.describe(config["spec"], config.get("glb"))
        cell = make_cell(config["column"], scene, config["size"])
        np.save(config["image"], np.asarray(cell.image0, np.uint8))
    except Exception as exc:  # noqa: BLE001 - reported as the cell's n/a reason
        reply({"error": f"{type(exc).__name__}: {str(exc)[:120]}"})
        return
    reply({"ok": True, "triangles": scene.triangles, "shapes": len(scene.shapes)})
    for line in sys.stdin:
        cmd = json.loads(line)
        op = cmd["op"]
        if op == "frames":
            reply(cell.frames(cmd["n"]))
        elif op == "long":
            reply(cell.long(cmd["n"]))
        elif op == "rss":
            reply({"peak_mb": _peak_mb(), "now_mb": _rss_now_mb()})
        else:
            break
    cell.close()


class Remote:
    """A cell in a child process (same interface as :class:`Cell` for what the parent needs)."""

    def __init__(self, column, spec, size, glb, tmp: Path, panda_path: str | None):
        self.column = column
        self.image_path = tmp / f"{column}-{os.getpid()}-{id(self)}.npy"
        self.log = open(tmp / f"{column}-{id(self)}.log", "w+")
        env = dict(os.environ)
        if column == "panda" and panda_path:
            env["PYTHONPATH"] = panda_path + os.pathsep + env.get("PYTHONPATH", "")
        config = {"column": column, "spec": spec, "size": size, "glb": glb, "image": str(self.image_path)}
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--worker", json.dumps(config)],
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.log, text=True,
                                     env=env)
        self.error = None

    def wait_ready(self):
        answer = self._read()
        if answer is None or "error" in answer:
            self.error = answer["error"] if answer else f"worker died: {self._log_tail()}"
            return
        self.image0 = np.load(self.image_path)
        self.info = answer

    def _log_tail(self) -> str:
        self.log.flush()
        self.log.seek(0)
        lines = [ln.strip() for ln in self.log.read().splitlines() if ln.strip()]
        return (lines[-1] if lines else "no output")[:120]

    def _read(self):
        for line in self.proc.stdout:
            if line.startswith("@@"):
                return json.loads(line[2:])
        return None

    def call(self, op, **kw):
        self.proc.stdin.write(json.dumps({"op": op, **kw}) + "\n")
        self.proc.stdin.flush()
        answer = self._read()
        if answer is None:
            raise RuntimeError(f"{self.column} worker died: {self._log_tail()}")
        return answer

    def frames(self, n):
        return self.call("frames", n=n)

    def close(self):
        try:
            self.proc.stdin.write(json.dumps({"op": "quit"}) + "\n")
            self.proc.stdin.flush()
            self.proc.wait(timeout=60)
        except Exception:  # noqa: BLE001
            self.proc.kill()
        self.log.close()


class Local:
    """A cell in this process (the smoke test): the same calls as :class:`Remote`."""

    def __init__(self, column, scene, size):
        self.column, self.error = column, None
        try:
            self.cell = make_cell(column, scene, size)
            self.image0 = np.asarray(self.cell.image0, np.uint8)
            self.info = {"triangles": scene.triangles, "shapes": len(scene.shapes)}
        except Exception as exc:  # noqa: BLE001
            self.error = f"{type(exc).__name__}: {str(exc)[:120]}"

    def wait_ready(self):
        pass

    def frames(self, n):
        return self.cell.frames(n)

    def call(self, op, **kw):
        if op == "long":
            return self.cell.long(kw["n"])
        if op == "rss":
            return {"peak_mb": _peak_mb(), "now_mb": _rss_now_mb()}
        raise ValueError(op)

    def close(self):
        if self.error is None:
            self.cell.close()


def _panda_path(requested: str | None) -> str | None:
    """Where panda3d imports from: None (this interpreter has it), a path for PYTHONPATH, or False."""
    if importlib.util.find_spec("panda3d") is not None:
        return None
    if requested and (Path(requested) / "panda3d").is_dir():
        return requested
    return False


# -- measuring --------------------------------------------------------------------------------------------
def measure_row(row: int, spec: dict, frames: int, size: int = SIZE, *, local: bool = False, long_frames: int = 0,
                panda_path: str | None = "/tmp/p3d", glb_dir: Path | None = None) -> dict:
    """Every column of one row, interleaved in rounds; returns the row's numbers (see :func:`run`)."""
    tmp = Path(glb_dir or tempfile.mkdtemp(prefix="bench_compile_"))
    glb = None
    if spec["kind"] == "glb":
        from bench_loaders import write_multi_node_glb

        glb = str(tmp / f"multi_node_{spec['nodes']}_{spec['meshes']}.glb")
        if not Path(glb).exists():
            write_multi_node_glb(Path(glb), spec["nodes"], spec["meshes"])
    panda = _panda_path(panda_path)
    t_build = time.perf_counter()
    cells, na = {}, {}
    scene = _scenes.describe(spec, glb) if local else None
    for column in COLUMNS:
        if column == "panda" and (panda is False or (local and panda is not None)):
            na[column] = "panda3d not importable"
            continue
        cells[column] = Local(column, scene, size) if local else Remote(column, spec, size, glb, tmp, panda)
    for column, cell in list(cells.items()):
        cell.wait_ready()
        if cell.error:
            na[column] = cell.error
            cell.close()
            del cells[column]
    build_s = time.perf_counter() - t_build
    rounds = 3 if frames >= 6 else 2 if frames >= 2 else 1
    per_round = max(1, math.ceil(frames / rounds))
    samples = {c: [] for c in cells}
    order = list(cells)
    for r in range(rounds):
        for column in (order if r % 2 == 0 else order[::-1]):
            samples[column] += cells[column].frames(per_round)
    info = next((c.info for c in cells.values() if getattr(c, "info", None)), {})
    result = {"row": row, "label": spec["label"], "triangles": info.get("triangles"), "shapes": info.get("shapes"), "frames": rounds * per_round, "build_s": build_s, "na": na,
              "cells": {}, "mad": {}, "moving": bool(spec.get("moving"))}
    for column, s in samples.items():
        totals = [t for t, _ in s]
        users = [u for _, u in s]
        result["cells"][column] = {"best": min(totals) * 1e3, "median": statistics.median(totals) * 1e3,
                                   "user": statistics.median(users) * 1e3}
    if "floor" in cells:
        ref = cells["floor"].image0.astype(np.int16)
        for column, cell in cells.items():
            if column != "floor":
                result["mad"][column] = float(np.abs(cell.image0.astype(np.int16) - ref).mean())
        result["lit"] = float((ref.sum(axis=2) > 0).mean())
    if "ours_c" in cells:
        if long_frames:
            result["long"] = cells["ours_c"].call("long", n=long_frames)
        result["rss"] = cells["ours_c"].call("rss")
    for cell in cells.values():
        cell.close()
    return result


def run(rows, frames=None, size=SIZE, *, quick=False, local=False, long_frames=1000, scale=None,
        panda_path="/tmp/p3d", progress=None) -> list:
    """Measure ``rows`` (row numbers) and return one dict per row.

    ``frames``: frames per cell (default: each row's own count, fewer with ``quick``); ``scale``: run
    the rows at a tiny size (at most ``scale`` boxes, for the smoke test); ``local``: every column in
    this process instead of one subprocess each; ``long_frames``: the memory check's frame count
    (row 1, ours compiled; 0: skipped).
    """
    tmp = Path(tempfile.mkdtemp(prefix="bench_compile_"))
    try:
        return _run(rows, frames, size, quick, local, long_frames, scale, panda_path, progress, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _run(rows, frames, size, quick, local, long_frames, scale, panda_path, progress, tmp) -> list:
    out = []
    for row in rows:
        spec = ROWS[row] if scale is None else tiny(ROWS[row], scale)
        n = frames or (max(2, spec["frames"] // 3) if quick else spec["frames"])
        t0 = time.perf_counter()
        result = measure_row(row, spec, n, size, local=local, long_frames=long_frames if row == 1 else 0,
                             panda_path=panda_path, glb_dir=tmp)
        result["seconds"] = time.perf_counter() - t0
        if progress:
            progress(f"row {row} done in {result['seconds']:.0f} s")
        out.append(result)
    return out


# -- the table --------------------------------------------------------------------------------------------
def _median(results, row, column):
    for r in results:
        if r["row"] == row and column in r["cells"]:
            return r["cells"][column]["median"]
    return None


def _target(name, num, den, limit):
    if num is None or den is None:
        return f"{name} n/a"
    ratio = num / den
    return f"{name} {ratio:.2f}x (<= {limit}x {'met' if ratio <= limit else 'NOT met'})"


def targets(results, r) -> str:
    row = r["row"]
    cmp_ = _median(results, row, "ours_c")
    parts = []
    if row == 1:
        parts.append(_target("cmp/floor", cmp_, _median(results, 1, "floor"), 1.25))
        parts.append(_target("cmp/P3D-flat", cmp_, _median(results, 1, "panda"), 2))
    elif row == 3:
        parts.append(_target("cmp/P3D-RBC", cmp_, _median(results, 3, "panda"), 2))
    elif row == 4:
        parts.append(_target("cmp/row2-cmp", cmp_, _median(results, 2, "ours_c"), 1.5))
    elif row == 5:
        parts.append(_target("cmp/row1-cmp", cmp_, _median(results, 1, "ours_c"), 1.25))
    elif row == 6:
        parts.append(_target("cmp/P3D", cmp_, _median(results, 6, "panda"), 1.5))
    else:
        floor = _median(results, row, "floor")
        parts.append(f"(cmp/floor {cmp_ / floor:.2f}x)" if cmp_ and floor else "-")
    return "; ".join(parts)


def format_table(results) -> str:
    head = f"{'row':<33}" + "".join(f"{TITLES[c]:>17}" for c in COLUMNS)
    head += f"{'peak RSS cmp':>14}{'  picture MAD vs floor (unc|cmp|naive|p3d)':<44}  targets (medians)"
    lines = [head, "-" * len(head)]
    for r in results:
        line = f"{r['row']}. {r['label']:<30}"
        for c in COLUMNS:
            if c in r["cells"]:
                cell = r["cells"][c]
                line += f"{cell['best']:>9.1f}/{cell['median']:<7.1f}"
            else:
                line += f"{'n/a':>17}"
        rss = r.get("rss")
        rss_text = f"{rss['peak_mb']:.0f} MB" if rss else "n/a"
        line += f"{rss_text:>14}"
        mads = "|".join(f"{r['mad'][c]:.2f}" if c in r["mad"] else "-" for c in ("ours", "ours_c", "naive", "panda"))
        ok = r["mad"].get("ours", 99) < 2.0
        lit = f" ({r['lit'] * 100:.0f}% lit)" if "lit" in r else ""
        line += f"  {mads + (' same' if ok else ' DIFFERENT') + lit:<42}  {targets(results, r)}"
        lines.append(line)
    lines.append("")
    lines.append("scenes: " + ", ".join(f"row {r['row']} {r['shapes']} shapes / {r['triangles']} triangles"
                                        for r in results if r.get("triangles")))
    lines.append("picture: mean |difference| (0-255 levels, frame 0) against the floor, 'same' where ours uncompiled "
                 "< 2; % lit: the floor's non-background pixels.  targets: ratios of medians (row 4 against row 2's "
                 "compiled, row 5 against row 1's)")
    lines.append("cells: best/median ms per frame (user code + render + colour readback); frames per cell: "
                 + ", ".join(f"row {r['row']} {r['frames']}" for r in results))
    for r in results:
        if r["moving"]:
            lines.append(f"row {r['row']} user-side cost (new transforms), median ms: "
                         + ", ".join(f"{TITLES[c]} {r['cells'][c]['user']:.2f}" for c in COLUMNS if c in r["cells"]))
        if "long" in r:
            lg = r["long"]
            lines.append(f"row {r['row']} ours compiled, memory over {lg['frames']} more frames: RSS {lg['rss100']:.1f} MB "
                         f"at frame {min(100, lg['frames'])}, {lg['rssN']:.1f} MB at frame {lg['frames']} (growth "
                         f"{lg['rssN'] - lg['rss100']:+.1f} MB, {lg['seconds']:.0f} s)")
    notes = sorted({f"{TITLES[c]}: {why}" for r in results for c, why in r["na"].items()})
    for note in notes:
        lines.append(f"n/a: {note}")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rows", default=",".join(str(k) for k in ROWS), help="comma-separated row numbers")
    ap.add_argument("--frames", type=int, help="frames per cell (default: 12, 6 for the 10,000-box rows)")
    ap.add_argument("--quick", action="store_true", help="fewer frames (smoke run)")
    ap.add_argument("--frames-long", type=int, default=None,
                    help="row 1 memory check: frames of our compiled case (default 1000, 200 with --quick)")
    ap.add_argument("--panda-path", default="/tmp/p3d", help="PYTHONPATH for Panda3D when .venv lacks it")
    ap.add_argument("--size", type=int, default=SIZE)
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        _worker(json.loads(args.worker))
        return
    rows = [int(x) for x in args.rows.split(",") if x.strip()]
    for row, need in NEEDS.items():
        if row in rows and need not in rows:
            rows.insert(0, need)
            print(f"(row {need} added: row {row}'s target is relative to it)")
    rows = sorted(set(rows))
    long_frames = args.frames_long if args.frames_long is not None else (200 if args.quick else 1000)
    t0 = time.perf_counter()
    results = run(rows, args.frames, args.size, quick=args.quick, long_frames=long_frames,
                  panda_path=args.panda_path, progress=lambda s: print(s, file=sys.stderr, flush=True))
    print(f"issue 12: {args.size}x{args.size}, colour readback, no MSAA; each column in its own process, "
          f"interleaved rounds; total {time.perf_counter() - t0:.0f} s")
    print(format_table(results))


if __name__ == "__main__":
    main()
