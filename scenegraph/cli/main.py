"""Command line: ``python -m scenegraph {snapshot,animate,tree} EXAMPLE.py ...`` (also ``scenegraph``).

The commands import a Python file that defines ``build_scene()`` (returning
a BranchGroup, a Node, or a universe).

``snapshot`` renders it off-screen, as a SimpleUniverse with the nominal
viewing transform would show it, and writes a PNG:
``python -m scenegraph snapshot examples/transform.py --size 256x256 --out out/transform.png``.

``animate`` renders it frame by frame at fixed clock times (frame k at
``--start`` + k * 1000 / ``--fps`` ms) and writes an animated GIF, numbered
PNGs or an MP4, chosen by ``-o``:
``python -m scenegraph animate examples/rotating_cube.py -o out/cube.gif --seconds 4 --fps 25``.
Its errors (a bad number, an output it cannot tell, a file without
``build_scene()``) are one line on stderr and exit status 2.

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

from ..exceptions import IllegalStateException
from ..nodes.group import BranchGroup
from ..nodes.universe import Locale, VirtualUniverse
from ..testing.animate import render_animation
from ..testing.snapshot import snapshot
from .tree import format_tree

#: The exit status when stdout is closed before the output is written (128 + SIGPIPE, as a shell reports).
EXIT_BROKEN_PIPE = 141


def load_example(path: str):
    """Import a Python file as a module; it must define ``build_scene()``."""
    file = Path(path)
    if not file.is_file():
        raise SystemExit(f"scenegraph: no such example file: {file}")
    spec = importlib.util.spec_from_file_location(f"scenegraph_example_{file.stem}", file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if not callable(getattr(module, "build_scene", None)):
        raise SystemExit(f"scenegraph: {file} does not define build_scene()")
    return module


def _cmd_tree(args) -> int:
    scene = load_example(args.example).build_scene()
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


def _cmd_snapshot(args) -> int:
    image = snapshot(load_example(args.example).build_scene(), size=args.size)
    out = Path(args.out) if args.out else Path("out") / (Path(args.example).stem + ".png")
    out.parent.mkdir(parents=True, exist_ok=True)
    image.save(out)
    print(f"wrote {out.resolve()} ({args.size[0]}x{args.size[1]})")
    return 0


def _cmd_animate(args) -> int:
    try:
        scene = load_example(args.example).build_scene()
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="scenegraph", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    shot = sub.add_parser("snapshot", help="render an example file (with build_scene()) to a PNG")
    shot.add_argument("example", help="path to a .py file defining build_scene()")
    shot.add_argument("--size", type=_size, default=(256, 256), help="WIDTHxHEIGHT in pixels (default 256x256)")
    shot.add_argument("--out", help="PNG to write (default out/<example>.png)")
    shot.set_defaults(func=_cmd_snapshot)
    anim = sub.add_parser("animate", help="render an example file (with build_scene()) to a GIF, PNGs or MP4")
    anim.add_argument("example", help="path to a .py file defining build_scene()")
    anim.add_argument("-o", "--out", required=True,
                      help="out.gif, out.mp4 (needs j3dgraph[mp4]), a folder, or a .png with %%d or {frame}")
    anim.add_argument("--seconds", type=float, required=True, help="length of the animation in seconds")
    anim.add_argument("--fps", type=float, default=25.0, help="frames per second (default 25)")
    anim.add_argument("--size", type=_size, default=(256, 256), help="WIDTHxHEIGHT (default 256x256)")
    anim.add_argument("--start", type=float, default=0.0, help="clock time of the first frame, ms (default 0)")
    anim.set_defaults(func=_cmd_animate)
    tree = sub.add_parser("tree", help="print the scene graph of an example file (with build_scene())")
    tree.add_argument("example", help="path to a .py file defining build_scene()")
    tree.add_argument("--out", help="also write the tree to this file")
    tree.add_argument("--no-bounds", action="store_true", help="leave out each node's bounds")
    tree.set_defaults(func=_cmd_tree)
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
