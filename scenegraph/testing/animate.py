"""Render an animation off-screen at fixed clock times: an animated GIF, numbered PNGs or an MP4.

:func:`render_animation` draws frame ``k`` at the universe's ManualClock time
``start_ms + k * 1000 / fps`` (ms), the way a Java3D program's behaviors see
time go by (``Alpha`` reads the universe's clock, as Java3D's
``Alpha.value()`` reads ``J3dClock.currentTimeMillis()``), so the same call
writes the same frames on every run.  Each frame is
``Canvas3D.render(time=t)``: the behaviors run at ``t`` (Java3D's
``BehaviorScheduler`` before ``Renderer`` draws the frame), then the canvas
draws.

:func:`render_frame` draws the single frame at one time, and
:func:`assert_frame_matches` compares it with a golden through
:func:`~scenegraph.testing.assert_image_matches`.

Output, chosen by the path:

``*.gif``
    an animated GIF written by Pillow: each frame lasts ``1000 / fps`` ms (GIF
    stores hundredths of a second, so 30 fps becomes 30 ms frames) and the
    animation loops forever.  Pillow needs every frame at once, so memory is
    frames x width x height x 3 bytes (5 s at 25 fps, 256x256: 24 MiB).  Pillow
    merges consecutive identical frames into one longer frame: the timing is
    kept, the frame count in the file may be smaller.
a directory, or a path holding ``%d`` (``%04d``) or ``{frame}`` (``{frame:04d}``)
    numbered PNGs, one per frame, written as they are drawn (a directory gets
    ``frame_0000.png``, ``frame_0001.png``, ...).  A path with no suffix is
    taken as a directory.
``*.mp4``
    an H.264 video through ``imageio-ffmpeg`` (the optional extra:
    ``pip install 'j3dgraph[mp4]'``), frames streamed to ffmpeg as they are drawn.

Frames in parallel
    ``render_animation(make_scene, path, ..., executor=pool)`` takes a *scene
    factory* (a picklable callable returning what ``scene`` may be, since a
    scene graph cannot be pickled) and any :class:`concurrent.futures.Executor`:
    a process pool (:func:`process_pool`) or a Dask cluster
    (``distributed.Client(...).get_executor()``).  The frames are split into
    contiguous chunks; each task builds the scene once, brings it to the state
    the serial run has at its first frame by running the behaviors at every
    earlier frame time without drawing (``VirtualUniverse.process_behaviors``,
    the frame of behaviors ``Canvas3D.render`` runs before it draws), and
    returns its frames as one ``uint8`` array.  The frames are the serial
    ones, bit for bit; the writer stays in the calling process, except for
    numbered PNGs on a ``ProcessPoolExecutor`` (workers on this machine,
    sharing its files): each task then writes its own frames' files, so the
    PNG encoding runs in parallel too and no frame crosses between processes.
"""

from __future__ import annotations

import math
import multiprocessing
import os
import re
import sys
from concurrent.futures import BrokenExecutor, ProcessPoolExecutor
from contextlib import contextmanager
from pathlib import Path

from ..behaviors.clock import ManualClock
from ..components.image_component import ImageComponent, ImageComponent2D
from ..exceptions import IllegalArgumentException
from ..nodes.group import BranchGroup
from ..nodes.node import Node
from ..nodes.universe import VirtualUniverse
from . import assertions
from .snapshot import _size, _views, offscreen_canvas, offscreen_universe

__all__ = [
    "render_animation", "render_frame", "assert_frame_matches", "animation_times", "process_pool",
    "MP4_EXTRA_HINT",
]

#: How to install what ``.mp4`` output needs.
MP4_EXTRA_HINT = "pip install 'j3dgraph[mp4]'"

_PATTERN = re.compile(r"%0?\d*d|\{frame(?::[^}]*)?\}")


def animation_times(seconds, fps=25, start_ms=0.0) -> list[float]:
    """The clock times (ms) of the frames: ``start_ms + k * 1000 / fps`` for ``round(seconds * fps)`` frames.

    Raises
    ------
    ValueError
        When ``seconds`` or ``fps`` is not a finite number > 0, ``start_ms``
        is negative, or the animation would have no frame.
    """
    seconds = _positive(seconds, "seconds")
    fps = _positive(fps, "fps")
    start = float(start_ms)
    if not math.isfinite(start) or start < 0:
        raise ValueError(f"render_animation: start_ms must be a finite time >= 0 ms, got {start_ms!r}")
    count = round(seconds * fps)
    if count < 1:
        raise ValueError(
            f"render_animation: {seconds:g} s at {fps:g} fps is less than one frame "
            "(seconds * fps must be >= 0.5)"
        )
    return [start + k * 1000.0 / fps for k in range(count)]


def _positive(value, name: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"render_animation: {name} must be a number > 0, got {value!r}") from None
    if not math.isfinite(number) or number <= 0:
        raise ValueError(f"render_animation: {name} must be a number > 0, got {value!r}")
    return number


def _output_kind(path: Path) -> str:
    text = str(path)
    if _PATTERN.search(path.name):
        if path.suffix.lower() != ".png":
            raise ValueError(f"render_animation: a numbered frame pattern must end in .png, got {text!r}")
        return "pattern"
    if path.is_dir() or text.endswith(("/", "\\")) or path.suffix == "":
        return "dir"
    suffix = path.suffix.lower()
    if suffix in (".gif", ".mp4"):
        return suffix[1:]
    raise ValueError(
        f"render_animation: cannot tell what to write from {text!r} (suffix {path.suffix!r}); "
        "use .gif, .mp4, a directory, or a .png pattern with %d or {frame}"
    )


def _frame_path(path: Path, kind: str, k: int) -> Path:
    if kind == "dir":
        return path / f"frame_{k:04d}.png"
    def number(match):
        text = match.group(0)
        return text % k if text.startswith("%") else text.format(frame=k)

    return path.with_name(_PATTERN.sub(number, path.name))


def _import_imageio_ffmpeg():
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ImportError(
            f"render_animation: writing .mp4 needs imageio-ffmpeg, which is not installed; {MP4_EXTRA_HINT}"
        ) from None
    return imageio_ffmpeg


@contextmanager
def _scene_canvas(scene, size):
    """An off-screen Canvas3D, with a buffer, that draws ``scene``; everything lent is taken back after."""
    if isinstance(scene, VirtualUniverse):
        views = _views(scene)
        canvases = [c for view in views for c in view.get_all_canvas3ds() if c.is_off_screen()]
        ready = [c for c in canvases if c.getOffScreenBuffer() is not None]
        if ready:
            yield ready[0]
        elif canvases:  # an off-screen canvas without a buffer: lend it one
            canvases[0].setOffScreenBuffer(ImageComponent2D(ImageComponent.FORMAT_RGB, *size))
            try:
                yield canvases[0]
            finally:
                canvases[0].setOffScreenBuffer(None)
        elif not views:
            raise ValueError(
                "render_animation: the universe has no View looking from a ViewPlatform "
                "(view.attachViewPlatform(vp) with vp in a live branch graph)"
            )
        else:
            canvas = offscreen_canvas(size)
            views[0].addCanvas3D(canvas)
            try:
                yield canvas
            finally:
                views[0].removeCanvas3D(canvas)
                canvas.setOffScreenBuffer(None)
        return
    if not isinstance(scene, Node):
        raise TypeError(
            f"render_animation takes a Node, a BranchGroup or a VirtualUniverse, got {type(scene).__name__}"
        )
    if scene.is_live() or scene._parent_node() is not None or getattr(scene, "_locale", None) is not None:
        raise ValueError(
            "render_animation: the node is already part of a scene graph; pass its universe instead, "
            "or a detached node"
        )
    root = scene if isinstance(scene, BranchGroup) else BranchGroup()
    if root is not scene:
        root.addChild(scene)
    universe = offscreen_universe(size)
    try:
        universe.addBranchGraph(root)
        try:
            yield universe.getCanvas()
        finally:
            universe.getLocale()._remove(root)  # internal detach, as snapshot does: no ALLOW_DETACH needed
    finally:
        if root is not scene:
            root.removeChild(scene)
        universe.cleanup()


def _frames(canvas, times, skip=0):
    """Yield the ``(H, W, 3) uint8`` frame at each time (ms) of ``times[skip:]``, in order.

    The first ``skip`` times are frames whose behaviors run (the clock set to
    each time, then ``VirtualUniverse.process_behaviors``: what
    ``Canvas3D.render(time=t)`` does before it draws) but that are not drawn,
    so the frames yielded are those of a run that drew every frame.  The
    Canvas3D callbacks (``pre_render``, ``post_swap``, ...) are not called for
    the frames not drawn.
    """
    universe = canvas._active_universe()  # None: canvas.render says what is missing
    clock = universe.get_clock() if universe is not None else None
    if isinstance(clock, ManualClock) and times and times[0] < clock.current_time_millis():
        now = clock.current_time_millis()
        raise ValueError(
            f"render_animation: the universe's ManualClock already shows {now:g} ms and cannot go back to "
            f"{times[0]:g} ms; start at {now:g} or later, or pass a fresh scene"
        )
    if skip and not isinstance(clock, ManualClock):
        canvas.render(time=times[0])  # raises before drawing: no universe, or not a ManualClock
    for t in times[:skip]:
        clock.set_time(t)
        universe.process_behaviors()
    for t in times[skip:]:
        yield canvas.render(time=t)


class _Progress:
    """An ``animate: frame k/n`` line on stderr, redrawn in place; only on a terminal unless forced."""

    def __init__(self, total: int, progress, stream=None):
        self.stream = stream if stream is not None else sys.stderr
        if progress is None:
            isatty = getattr(self.stream, "isatty", None)
            progress = bool(isatty and isatty())
        self.on = bool(progress)
        self.total = total

    def step(self, k: int) -> None:
        if self.on:
            self.stream.write(f"\ranimate: frame {k}/{self.total}")
            self.stream.flush()

    def close(self) -> None:
        if self.on:
            self.stream.write("\n")
            self.stream.flush()


def render_animation(
    scene, path, *, seconds, fps=25, size=(256, 256), start_ms=0, progress=None, executor=None, chunks=None
) -> list[Path]:
    """Render ``scene`` at ``fps`` frames per second for ``seconds`` and write the frames to ``path``.

    Parameters
    ----------
    scene : Node, BranchGroup, VirtualUniverse, or a callable returning one
        What :func:`scenegraph.snapshot` takes.  A detached node is put in a
        fresh SimpleUniverse (off-screen canvas of ``size``, nominal viewing
        transform, its ManualClock at 0) for the length of the call and
        detached again.  A universe renders through its first off-screen
        canvas (lent a buffer of ``size`` if it has none, or a new one is
        added to its first View); its clock must be a ManualClock showing at
        most ``start_ms``.  A *scene factory* (a callable taking no argument
        that returns a fresh one of those, e.g. a top-level ``make_scene`` or
        a ``functools.partial`` of one) is what ``executor`` needs; without an
        executor it is called once here and its scene rendered serially.
    path : str or os.PathLike
        Where to write; the kind of output follows from it (module docstring).
        Folders are made as needed.
    seconds, fps : float
        Length and frame rate: ``round(seconds * fps)`` frames, frame ``k`` at
        ``start_ms + k * 1000 / fps`` ms.
    size : (int, int)
        ``(width, height)`` in pixels, when a canvas or buffer is made here.
    start_ms : float
        Clock time of the first frame.
    progress : bool or None
        A progress line on stderr: None (default) only when stderr is a
        terminal, True always, False never.
    executor : concurrent.futures.Executor or None
        Render the frames there, in contiguous chunks (module docstring):
        :func:`process_pool`, a ``ProcessPoolExecutor`` with the ``spawn`` or
        ``forkserver`` context, or ``distributed.Client(...).get_executor()``.
        ``scene`` must then be a factory, picklable by the executor (a
        process pool pickles it: a top-level function or a
        ``functools.partial`` of one; Dask also takes closures).  None
        (default): render in this process.
    chunks : int or None
        How many chunks (tasks) the frames are split into with ``executor``:
        default one per worker (:func:`process_pool`'s and Dask's are known;
        otherwise ``os.cpu_count()``), at most one per frame.  Each chunk
        builds the scene once and runs the behaviors of every frame before it.
        Ignored without an executor.

    Returns
    -------
    list of pathlib.Path
        The files written: the one GIF or MP4, or every PNG in frame order.

    Raises
    ------
    ValueError
        Bad ``seconds``/``fps``/``start_ms``/``size``/``chunks``, a path whose
        kind cannot be told, a clock already past ``start_ms``, or a
        ProcessPoolExecutor using the ``fork`` start method.
    TypeError
        ``executor`` with a scene instead of a factory, something that is not
        an Executor, or a factory returning something else than a scene.
    ImportError
        ``.mp4`` without imageio-ffmpeg installed (the message names the extra).
    concurrent.futures.process.BrokenProcessPool
        A worker process died (the message names the frames it had).

    An exception raised by a chunk (its factory, its behaviors, its drawing)
    is raised here again, of the same type when possible, with the frame range
    and the original message; its worker traceback is the ``__cause__``.
    """
    times = animation_times(seconds, fps, start_ms)
    size = _size(size)
    factory = _factory_of(scene, executor)
    tasks = _chunk_count(executor, chunks, len(times)) if executor is not None else None
    path = Path(path)
    kind = _output_kind(path)
    ffmpeg = _import_imageio_ffmpeg() if kind == "mp4" else None
    (path if kind == "dir" else path.parent).mkdir(parents=True, exist_ok=True)
    bar = _Progress(len(times), progress)
    written: list[Path] = []
    if executor is not None and kind in ("dir", "pattern") and isinstance(executor, ProcessPoolExecutor):
        try:
            for k, files in _parallel_files(executor, factory, size, times, tasks, (str(path), kind)):
                written.extend(files)
                bar.step(k)
        finally:
            bar.close()
        return written
    try:
        with _frame_source(scene, factory, executor, tasks, size, times) as source:
            frames = enumerate(source, 1)
            if kind in ("dir", "pattern"):
                from PIL import Image

                for k, frame in frames:
                    out = _frame_path(path, kind, k - 1)
                    Image.fromarray(frame).save(out)
                    written.append(out)
                    bar.step(k)
            elif kind == "gif":
                written.append(_write_gif(path, frames, float(fps), bar))
            else:
                written.append(_write_mp4(ffmpeg, path, frames, float(fps), bar))
    finally:
        bar.close()
    return written


# -- frames in parallel ------------------------------------------------------------------------------
def _is_scene(obj) -> bool:
    return isinstance(obj, (Node, VirtualUniverse))


def _factory_of(scene, executor):
    """The scene factory, or None for a scene; TypeError/ValueError for what cannot work."""
    if executor is not None:
        if not callable(getattr(executor, "submit", None)):
            raise TypeError(
                "render_animation: executor must be a concurrent.futures.Executor (with submit()), "
                f"got {type(executor).__name__}"
            )
        _refuse_fork(executor)
    if _is_scene(scene):
        if executor is not None:
            raise TypeError(
                f"render_animation(executor=...) needs a scene factory, got a {type(scene).__name__}: "
                "a scene graph cannot be sent to a worker (it holds GL state and weak references); pass a "
                "picklable callable that builds it, such as a top-level make_scene function or "
                "functools.partial(...) of one"
            )
        return None
    if callable(scene):
        return scene
    raise TypeError(
        "render_animation takes a Node, a BranchGroup, a VirtualUniverse or a scene factory (a callable "
        f"returning one), got {type(scene).__name__}"
    )


def _refuse_fork(executor) -> None:
    context = getattr(executor, "_mp_context", None) if isinstance(executor, ProcessPoolExecutor) else None
    if context is not None and context.get_start_method() == "fork":
        raise ValueError(
            "render_animation: the ProcessPoolExecutor starts its workers with 'fork' (Python's default on "
            "Linux before 3.14); a forked copy of a process that has drawn (it holds a GL context) hangs in "
            "its first GL call. Use scenegraph.testing.process_pool(workers), or "
            "ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context('spawn'))"
        )


def _worker_count(executor) -> int:
    if isinstance(executor, ProcessPoolExecutor):
        return int(getattr(executor, "_max_workers", 0) or os.cpu_count() or 1)
    client = getattr(executor, "_client", None)  # distributed's ClientExecutor
    nthreads = getattr(client, "nthreads", None)
    if callable(nthreads):
        try:
            count = sum(nthreads().values())
        except Exception:  # noqa: BLE001 - a client that cannot say: fall back on this machine's count
            count = 0
        if count > 0:
            return count
    return os.cpu_count() or 1


def _chunk_count(executor, chunks, frames: int) -> int:
    if chunks is None:
        return max(1, min(_worker_count(executor), frames))
    if isinstance(chunks, bool) or not isinstance(chunks, int) or chunks < 1:
        raise ValueError(f"render_animation: chunks must be an int >= 1, got {chunks!r}")
    return min(chunks, frames)


def _chunks(count: int, tasks: int) -> list[tuple[int, int]]:
    """``tasks`` contiguous ``(start, stop)`` ranges covering ``range(count)``, sizes differing by <= 1."""
    bounds = [count * i // tasks for i in range(tasks + 1)]
    return [(a, b) for a, b in zip(bounds, bounds[1:]) if b > a]


def _factory_name(factory) -> str:
    inner = getattr(factory, "func", factory)  # functools.partial
    return getattr(inner, "__qualname__", None) or type(factory).__name__


def _build(factory):
    """Call the scene factory; TypeError when it returns something else than a scene."""
    scene = factory()
    if not _is_scene(scene):
        raise TypeError(
            f"render_animation: the scene factory {_factory_name(factory)} returned a value of type "
            f"{type(scene).__name__}; "
            "it must return a Node, a BranchGroup or a VirtualUniverse"
        )
    return scene


def _render_chunk(factory, size, times, start, stop, out=None):
    """The frames ``times[start:stop]`` of a fresh scene as one ``(n, H, W, 3) uint8`` array (one task);
    with ``out`` (``(path, kind)``: numbered PNGs), written to their files instead: their paths."""
    import numpy as np

    with _scene_canvas(_build(factory), size) as canvas:
        frames = _frames(canvas, times[:stop], skip=start)
        if out is None:
            return np.stack(list(frames))
        from PIL import Image

        path, kind = Path(out[0]), out[1]
        files = []
        for k, frame in enumerate(frames, start):
            files.append(_frame_path(path, kind, k))
            Image.fromarray(frame).save(files[-1])
        return files


def _chunk_error(exc: BaseException, start: int, stop: int, total: int) -> BaseException:
    """``exc`` again, with the frame range in its message (of its type when it can be made with one)."""
    where = f"frames {start}..{stop - 1} of {total}"
    if isinstance(exc, BrokenExecutor):
        message = (
            f"render_animation: a worker process died while rendering {where} (killed, out of memory, or a "
            f"crash in native code such as GL); the pool cannot be used again: {exc}"
        )
    else:
        message = f"render_animation: {where} failed in a worker: {type(exc).__name__}: {exc}"
        if "pickle" in str(exc).lower():
            message = (
                f"render_animation: {where} could not be sent to a worker: {type(exc).__name__}: {exc} "
                "(a process pool pickles the scene factory: use a top-level function of an importable "
                "module, or functools.partial of one)"
            )
    try:
        again = type(exc)(message)
    except Exception:  # noqa: BLE001 - an exception type that takes other arguments
        again = RuntimeError(message)
    return again if isinstance(again, Exception) else RuntimeError(message)


def _chunk_results(executor, factory, size, times, tasks, out=None):
    """Yield ``((start, stop), what _render_chunk returned)`` per chunk, in order, as they come back; on an
    error cancel the rest and raise it (with the frame range)."""
    ranges = _chunks(len(times), tasks)
    futures = []
    try:
        for start, stop in ranges:
            futures.append(executor.submit(_render_chunk, factory, size, times, start, stop, out))
        for (start, stop), future in zip(ranges, futures):
            try:
                result = future.result()
            except Exception as exc:
                raise _chunk_error(exc, start, stop, len(times)) from exc
            yield (start, stop), result
    finally:
        for future in futures:
            future.cancel()


def _parallel_frames(executor, factory, size, times, tasks):
    """Yield the frames of the chunks in order as they come back; on an error cancel the rest and raise it."""
    for _range, block in _chunk_results(executor, factory, size, times, tasks):
        yield from block


def _parallel_files(executor, factory, size, times, tasks, out):
    """Yield ``(frames written so far, the files of one chunk)`` as the chunks (each writing its own PNGs:
    ``out``) finish, in order; on an error cancel the rest and raise it."""
    for (_start, stop), files in _chunk_results(executor, factory, size, times, tasks, out):
        yield stop, files


@contextmanager
def _frame_source(scene, factory, executor, tasks, size, times):
    """The frames to write, in order: drawn here, or gathered from ``executor``."""
    if executor is not None:
        yield _parallel_frames(executor, factory, size, times, tasks)
        return
    with _scene_canvas(_build(factory) if factory is not None else scene, size) as canvas:
        yield _frames(canvas, times)


def process_pool(workers=None, context="spawn"):
    """A ``ProcessPoolExecutor`` for :func:`render_animation`, workers started by ``spawn`` or ``forkserver``.

    ``fork`` is refused: a forked copy of a process holding a GL context hangs
    in its first GL call.  ``workers`` defaults to ``os.cpu_count()``; each worker's
    Mesa llvmpipe rasterises on ``cores // workers`` threads (``LP_NUM_THREADS``, unless
    set already), so the workers do not crowd each other's cores.  Use it
    as a context manager (``with process_pool(2) as pool: ...``) so the worker
    processes end with the block.
    """
    if context not in ("spawn", "forkserver"):
        raise ValueError(f"process_pool: context must be 'spawn' or 'forkserver', got {context!r}")
    cores = os.cpu_count() or 1
    count = workers if workers is not None else cores
    # Mesa's llvmpipe rasterises on a thread per core in every process: each worker gets its share
    # (a user's own LP_NUM_THREADS wins)
    threads = str(max(1, cores // max(1, count)))
    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context(context),
                               initializer=_share_cores, initargs=(threads,))


def _share_cores(threads: str) -> None:
    """Worker start-up of :func:`process_pool`: llvmpipe's thread count, before any GL context exists."""
    os.environ.setdefault("LP_NUM_THREADS", threads)


def _write_gif(path: Path, frames, fps: float, bar: _Progress) -> Path:
    from PIL import Image

    images = []
    for k, frame in frames:
        images.append(Image.fromarray(frame))
        bar.step(k)
    images[0].save(path, save_all=True, append_images=images[1:], duration=1000.0 / fps, loop=0)
    return path


def _write_mp4(ffmpeg, path: Path, frames, fps: float, bar: _Progress) -> Path:
    writer = None
    try:
        for k, frame in frames:
            if writer is None:
                height, width = frame.shape[:2]
                # macro_block_size=2: yuv420p needs even sides, nothing larger (16 would rescale 250x250)
                writer = ffmpeg.write_frames(str(path), (width, height), fps=fps, macro_block_size=2)
                writer.send(None)  # start ffmpeg
            writer.send(frame.tobytes())
            bar.step(k)
    finally:
        if writer is not None:
            writer.close()
    return path


def render_frame(scene, time_ms, size=(256, 256)):
    """The frame of ``scene`` (as for :func:`render_animation`) at clock time ``time_ms`` ms, a PIL image."""
    from PIL import Image

    size = _size(size)
    with _scene_canvas(scene, size) as canvas:
        try:
            frame = next(_frames(canvas, [float(time_ms)]))
        except IllegalArgumentException as exc:  # a negative or non-finite time
            raise ValueError(f"render_frame: {exc}") from None
    return Image.fromarray(frame)


def assert_frame_matches(scene, time_ms, golden, size=(256, 256), **knobs):
    """Assert that the frame of ``scene`` at clock time ``time_ms`` matches the golden PNG ``golden``.

    The frame is :func:`render_frame`; the comparison, its knobs
    (``tolerance``, ``max_fraction``, ``max_mean_error``, ``output_dir``,
    ``update``) and golden updating (``--update-goldens``,
    ``SCENEGRAPH_UPDATE_GOLDENS``) are those of
    :func:`~scenegraph.testing.assert_image_matches`, whose result it returns.
    """
    return assertions.assert_image_matches(render_frame(scene, time_ms, size), golden, **knobs)
