"""Command line: ``python -m scenegraph {snapshot,animate,tree,convert} EXAMPLE.py|MODEL ...`` (also ``scenegraph``).

The commands import a Python file that defines ``build_scene()`` (returning
a BranchGroup, a Node, or a universe), or load a model file (glTF/GLB, OBJ,
PLY, STL, OFF: :func:`scenegraph.load`).  A model is shown through its first
camera, or framed by its bounds when it has none, with a headlight when it
has no lights (:func:`scenegraph.loaders.viewing.model_universe`); its
animations play in ``animate``.

``snapshot`` renders it off-screen, as a SimpleUniverse with the nominal
viewing transform would show it, and writes a PNG:
``python -m scenegraph snapshot examples/transform.py --size 256x256 --out out/transform.png``.

``animate`` renders it frame by frame at fixed clock times (frame k at
``--start`` + k * 1000 / ``--fps`` ms) and writes an animated GIF, numbered
PNGs or an MP4, chosen by ``-o``:
``python -m scenegraph animate examples/rotating_cube.py -o out/cube.gif --seconds 4 --fps 25``.
Its errors (a bad number, an output it cannot tell, a file without
``build_scene()``) are one line on stderr and exit status 2.

``convert`` writes it as GLB (:func:`scenegraph.loaders.export.write_glb`; with
``--seconds`` its interpolators become glTF animations):
``python -m scenegraph convert model.obj out/model.glb``.

``tree`` attaches it to a new VirtualUniverse's Locale (so it is live, as in a
Java3D program) and prints the universe as a tree with each node's bounds.

Output into a pipe that closes early (``scenegraph tree FILE | head``) ends
the command quietly, as a Unix tool killed by SIGPIPE would: no traceback,
nothing more written, exit status 141 (128 + SIGPIPE, what a shell reports for
``yes | head``).  A file given with ``--out`` is written before anything is
printed, so it is complete even then.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import sys
from pathlib import Path

from ..exceptions import IllegalArgumentException, IllegalStateException
from ..loaders import FORMATS, IncorrectFormatException, ParsingErrorException, load
from ..loaders.export import ExportError, write_glb
from ..loaders.viewing import model_universe
from ..nodes.group import BranchGroup
from ..nodes.universe import Locale, VirtualUniverse
from ..testing.animate import render_animation
from ..testing.snapshot import offscreen_canvas, snapshot
from ..bounds.sphere import BoundingSphere
from ..math.vecmath import Point3d
from ..utils.behaviors.vp import OrbitBehavior
from ..utils.viewer import show
from ..view.canvas import Canvas3D
from ..utils.universe import SimpleUniverse
from .tree import format_tree

#: The exit status when stdout is closed before the output is written (128 + SIGPIPE, as a shell reports).
EXIT_BROKEN_PIPE = 141


class _Model:
    """A model file standing in for an example module: ``build_scene(size)`` loads and frames it."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def build_scene(self, size=None):
        try:
            scene = load(self.path)
        except (IncorrectFormatException, ParsingErrorException, OSError) as exc:
            raise SystemExit(f"scenegraph: {exc}") from None
        if size is None:  # tree: the model's own branch graph
            return scene.get_scene_group()
        return model_universe(scene, offscreen_canvas(size))


def load_example(path: str):
    """Import a Python file as a module (it must define ``build_scene()``), or stand in for a model file."""
    file = Path(path)
    if file.suffix.lower() in FORMATS:
        if not file.is_file():
            raise SystemExit(f"scenegraph: no such model file: {file}")
        return _Model(file)
    if not file.is_file():
        raise SystemExit(f"scenegraph: no such example file: {file}")
    spec = importlib.util.spec_from_file_location(f"scenegraph_example_{file.stem}", file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if not callable(getattr(module, "build_scene", None)):
        raise SystemExit(f"scenegraph: {file} does not define build_scene()")
    return module


def _cmd_tree(args) -> int:
    scene = load_example(args.example).build_scene()  # a model: its scene group
    if isinstance(scene, BranchGroup):
        universe = VirtualUniverse()
        Locale(universe).add_branch_graph(scene)
        scene = universe
    text = format_tree(scene, with_bounds=not args.no_bounds)
    out = None
    if args.out:  # written before printing, so a closed pipe cannot leave it unwritten
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text + "\n")
    print(text)
    if out is not None:
        print(f"\nwrote {out.resolve()}")
    return 0


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 256x256, got {text!r}") from None
    if width <= 0 or height <= 0 or width * height > 16384 * 16384:
        raise argparse.ArgumentTypeError(f"size {width}x{height} is out of range")
    return width, height


def _build(example, size):
    """The scene of an example module, or the framed universe of a model file at ``size``."""
    return example.build_scene(size) if isinstance(example, _Model) else example.build_scene()


def _cmd_snapshot(args) -> int:
    image = snapshot(_build(load_example(args.example), args.size), size=args.size)
    out = Path(args.out) if args.out else Path("out") / (Path(args.example).stem + ".png")
    out.parent.mkdir(parents=True, exist_ok=True)
    image.save(out)
    print(f"wrote {out.resolve()} ({args.size[0]}x{args.size[1]})")
    return 0


def _cmd_animate(args) -> int:
    try:
        scene = _build(load_example(args.example), args.size)
        written = render_animation(
            scene, args.out, seconds=args.seconds, fps=args.fps, size=args.size, start_ms=args.start
        )
    except SystemExit as exc:  # load_example's one-line message
        if not isinstance(exc.code, str):
            raise
        print(f"scenegraph animate: {exc.code.removeprefix('scenegraph: ')}", file=sys.stderr)
        return 2
    except (ValueError, TypeError, ImportError, IllegalStateException) as exc:  # e.g. a RealTimeClock universe
        print(f"scenegraph animate: {exc}", file=sys.stderr)
        return 2
    size = f"{args.size[0]}x{args.size[1]}"
    if len(written) == 1 and written[0] == Path(args.out):
        print(f"wrote {written[0].resolve()} ({size}, {args.seconds:g} s at {args.fps:g} fps)")
    else:
        print(f"wrote {len(written)} frames ({size}) to {written[0].parent.resolve()}")
    return 0


def _cmd_convert(args) -> int:
    out = Path(args.out)
    if out.suffix.lower() != ".glb":
        print(f"scenegraph convert: {out}: the output must be a .glb file", file=sys.stderr)
        return 2
    try:
        example = load_example(args.example)
        scene = example.build_scene() if isinstance(example, _Model) else example.build_scene()
        out.parent.mkdir(parents=True, exist_ok=True)
        write_glb(scene, out, seconds=args.seconds, fps=args.fps)
    except SystemExit as exc:
        if not isinstance(exc.code, str):
            raise
        print(f"scenegraph convert: {exc.code.removeprefix('scenegraph: ')}", file=sys.stderr)
        return 2
    except (ExportError, ValueError, TypeError, IllegalArgumentException, IllegalStateException) as exc:
        print(f"scenegraph convert: {exc}", file=sys.stderr)
        return 2
    print(f"wrote {out.resolve()}")
    return 0


def _cmd_view(args) -> int:
    """Open a window on a model file (framed, with orbit controls) or an example's scene."""
    try:
        example = load_example(args.example)
        if isinstance(example, _Model):
            return _view_model(example, args)
        frames = show(_build(example, args.size), size=args.size, title=f"scenegraph {args.example}",
                      seconds=args.seconds)
    except SystemExit as exc:
        if not isinstance(exc.code, str):
            raise
        print(f"scenegraph view: {exc.code.removeprefix('scenegraph: ')}", file=sys.stderr)
        return 2
    except (TypeError, IllegalStateException) as exc:  # no display, a scene that cannot be shown
        print(f"scenegraph view: {exc}", file=sys.stderr)
        return 2
    print(f"window closed after {frames} frames")
    return 0


def _view_model(example, args) -> int:
    scene = load(example.path)
    canvas = Canvas3D(SimpleUniverse.get_preferred_configuration())
    canvas.set_size(*args.size)
    universe = model_universe(scene, canvas)
    try:
        group = scene.get_scene_group()
        orbit = OrbitBehavior(canvas)
        orbit.set_scheduling_bounds(BoundingSphere(Point3d(0.0, 0.0, 0.0), 1.0e9))
        bounds = group.get_bounds() if group is not None else None
        if bounds is not None and not bounds.is_empty():
            center = Point3d()
            BoundingSphere(bounds).get_center(center)
            orbit.set_rotation_center(center)  # orbit the model, not the origin
        universe.get_viewing_platform().set_view_platform_behavior(orbit)
        window = canvas.open_window(f"scenegraph {args.example}")
        if args.screenshot:
            deadline = 30.0
            while window.frames < 2 and deadline > 0 and window.is_open:
                window.wait_closed(0.05)
                deadline -= 0.05
            out = Path(args.screenshot)
            out.parent.mkdir(parents=True, exist_ok=True)
            from PIL import Image

            Image.fromarray(window.read_pixels()).save(out)
            print(f"wrote {out.resolve()} (the window's frame, {args.size[0]}x{args.size[1]})")
        window.wait_closed(args.seconds)
        frames = window.frames
    finally:
        universe.cleanup()
    print(f"window closed after {frames} frames")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="scenegraph", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    shot = sub.add_parser("snapshot", help="render an example file (with build_scene()) or a model file to a PNG")
    shot.add_argument("example", help="a .py file defining build_scene(), or a model (.gltf .glb .obj .ply .stl .off)")
    shot.add_argument("--size", type=_size, default=(256, 256), help="WIDTHxHEIGHT in pixels (default 256x256)")
    shot.add_argument("--out", help="PNG to write (default out/<example>.png)")
    shot.set_defaults(func=_cmd_snapshot)
    anim = sub.add_parser("animate", help="render an example file (with build_scene()) or a model to a GIF, PNGs or MP4")
    anim.add_argument("example", help="a .py file defining build_scene(), or a model (.gltf .glb .obj .ply .stl .off)")
    anim.add_argument("-o", "--out", required=True,
                      help="out.gif, out.mp4 (needs j3dgraph[mp4]), a folder, or a .png with %%d or {frame}")
    anim.add_argument("--seconds", type=float, required=True, help="length of the animation in seconds")
    anim.add_argument("--fps", type=float, default=25.0, help="frames per second (default 25)")
    anim.add_argument("--size", type=_size, default=(256, 256), help="WIDTHxHEIGHT (default 256x256)")
    anim.add_argument("--start", type=float, default=0.0, help="clock time of the first frame, ms (default 0)")
    anim.set_defaults(func=_cmd_animate)
    tree = sub.add_parser("tree", help="print the scene graph of an example file (with build_scene()) or a model")
    tree.add_argument("example", help="a .py file defining build_scene(), or a model (.gltf .glb .obj .ply .stl .off)")
    tree.add_argument("--out", help="also write the tree to this file")
    tree.add_argument("--no-bounds", action="store_true", help="leave out each node's bounds")
    tree.set_defaults(func=_cmd_tree)
    view = sub.add_parser("view", help="open a window on a model file (orbit controls) or an example's scene")
    view.add_argument("example", help="a model (.gltf .glb .obj .ply .stl .off) or a .py file defining build_scene()")
    view.add_argument("--size", type=_size, default=(640, 480), help="WIDTHxHEIGHT of the window (default 640x480)")
    view.add_argument("--seconds", type=float, default=None, help="close the window after this many seconds")
    view.add_argument("--screenshot", help="write the window's first frame to this PNG (model files)")
    view.set_defaults(func=_cmd_view)
    conv = sub.add_parser("convert", help="write a model file or an example's scene as GLB")
    conv.add_argument("example", help="a model (.gltf .glb .obj .ply .stl .off) or a .py file defining build_scene()")
    conv.add_argument("out", help="the .glb to write")
    conv.add_argument("--seconds", type=float, default=None,
                      help="also sample the interpolators for this many seconds as glTF animations")
    conv.add_argument("--fps", type=float, default=30.0, help="animation samples per second (default 30)")
    conv.set_defaults(func=_cmd_convert)
    try:
        args = parser.parse_args(argv)  # inside: --help into a closed pipe fails here
        status = args.func(args)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit flush
    except BrokenPipeError:
        _discard_stdout()
        return EXIT_BROKEN_PIPE
    return status


def _discard_stdout() -> None:
    """Point stdout's file descriptor at the null device, so the exit flush does not fail again.

    (The recipe of the Python documentation, "Note on SIGPIPE".)  A stdout
    without a file descriptor (captured in-process) is left alone.
    """
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
    finally:
        os.close(devnull)


if __name__ == "__main__":
    sys.exit(main())
