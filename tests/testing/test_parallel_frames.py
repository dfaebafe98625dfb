"""render_animation(factory, ..., executor=...): frames rendered in worker processes are the serial ones.

The scene factories are top-level functions of this module (importable by a spawned worker: pytest puts
this folder on sys.path, which a spawned process inherits).
"""

import functools
import math
import multiprocessing
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from concurrent.futures.process import BrokenProcessPool

import numpy as np
import pytest
from PIL import Image

from scenegraph import (
    Alpha,
    Behavior,
    BoundingSphere,
    BranchGroup,
    RotationInterpolator,
    Transform3D,
    TransformGroup,
    WakeupOnElapsedFrames,
)
from scenegraph.primitives import ColorCube
from scenegraph.testing import process_pool, render_animation
from scenegraph.testing.animate import _chunks

SIZE = (64, 64)
SECONDS, FPS = 0.8, 10  # 8 frames


def spinning_cubes(count=2):
    """Cubes spun by RotationInterpolators on Alphas of different periods (an Alpha-driven scene)."""
    root = BranchGroup()
    for k in range(count):
        place = Transform3D()
        place.setTranslation((0.5 * k - 0.25 * (count - 1), 0.0, 0.0))
        holder = TransformGroup(place)
        spin = TransformGroup()
        spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
        spin.addChild(ColorCube(0.15))
        rotator = RotationInterpolator(Alpha(-1, 700 + 300 * k), spin)
        rotator.setSchedulingBounds(BoundingSphere())
        spin.addChild(rotator)
        holder.addChild(spin)
        root.addChild(holder)
    return root


class Stepper(Behavior):
    """Turns its TransformGroup by a growing angle every frame: the pose depends on every frame before."""

    def __init__(self, target):
        super().__init__()
        self.target, self.count, self.angle = target, 0, 0.0
        self.setSchedulingBounds(BoundingSphere())

    def initialize(self):
        self.wakeupOn(WakeupOnElapsedFrames(0))

    def processStimulus(self, criteria):
        self.count += 1
        self.angle += 0.05 * self.count  # accumulates: 0.05, 0.15, 0.30, ...
        pose = Transform3D()
        pose.rotY(self.angle)
        if self.count % 3 == 0:  # and a jump every third frame
            pose.setScale(0.7)
        self.target.setTransform(pose)
        self.wakeupOn(WakeupOnElapsedFrames(0))


def stateful_scene():
    root, spin = BranchGroup(), TransformGroup()
    spin.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tilt = Transform3D()
    tilt.rotX(math.pi / 5)
    tilted = TransformGroup(tilt)
    tilted.addChild(ColorCube(0.4))
    spin.addChild(tilted)
    root.addChild(spin)
    root.addChild(Stepper(spin))
    return root


def failing_scene():
    raise RuntimeError("no scene today")


def not_a_scene():
    return 42


def dying_scene():
    import os

    os._exit(3)  # the worker process dies, as if killed


def frames_of(paths):
    return [np.asarray(Image.open(p)) for p in paths]


@pytest.fixture(scope="module")
def pool():
    with process_pool(2) as executor:
        yield executor


@pytest.mark.gl
@pytest.mark.parametrize("factory", [functools.partial(spinning_cubes, 3), stateful_scene],
                         ids=["alpha-interpolators", "stateful-behavior"])
def test_frames_from_two_worker_processes_are_the_serial_ones(tmp_path, pool, factory):
    serial = frames_of(render_animation(factory(), tmp_path / "serial", seconds=SECONDS, fps=FPS, size=SIZE))
    parallel = frames_of(render_animation(factory, tmp_path / "parallel", seconds=SECONDS, fps=FPS, size=SIZE,
                                          executor=pool, chunks=3))
    assert len(serial) == len(parallel) == 8
    for k, (a, b) in enumerate(zip(serial, parallel)):
        assert np.array_equal(a, b), f"frame {k} differs"
    assert not np.array_equal(serial[2], serial[3])  # it moves from frame to frame, across a chunk boundary


@pytest.mark.gl
def test_numbered_pngs_are_written_by_the_workers_under_the_serial_names(tmp_path, pool):
    serial = render_animation(stateful_scene, tmp_path / "s" / "f%03d.png", seconds=SECONDS, fps=FPS, size=SIZE)
    parallel = render_animation(stateful_scene, tmp_path / "p" / "f%03d.png", seconds=SECONDS, fps=FPS,
                                size=SIZE, executor=pool, chunks=3)
    assert [p.name for p in parallel] == [p.name for p in serial] == [f"f{k:03d}.png" for k in range(8)]
    assert all(p.parent == tmp_path / "p" and p.is_file() for p in parallel)
    assert all(a.read_bytes() == b.read_bytes() for a, b in zip(serial, parallel))


@pytest.mark.gl
def test_a_factory_without_an_executor_renders_serially_here(tmp_path):
    direct = frames_of(render_animation(stateful_scene(), tmp_path / "a", seconds=0.3, fps=10, size=SIZE))
    made = frames_of(render_animation(stateful_scene, tmp_path / "b", seconds=0.3, fps=10, size=SIZE,
                                      chunks=2))
    assert all(np.array_equal(a, b) for a, b in zip(direct, made)) and len(made) == 3


@pytest.mark.gl
def test_a_gif_written_from_workers_is_the_serial_gif(tmp_path, pool):
    a = render_animation(spinning_cubes, tmp_path / "a.gif", seconds=0.5, fps=10, size=SIZE)[0]
    b = render_animation(spinning_cubes, tmp_path / "b.gif", seconds=0.5, fps=10, size=SIZE, executor=pool)[0]
    assert a.read_bytes() == b.read_bytes()


def test_chunks_are_contiguous_and_cover_every_frame():
    assert _chunks(10, 3) == [(0, 3), (3, 6), (6, 10)]
    assert _chunks(2, 2) == [(0, 1), (1, 2)]
    for count in range(1, 30):
        for tasks in range(1, count + 1):
            ranges = _chunks(count, tasks)
            assert len(ranges) == tasks and ranges[0][0] == 0 and ranges[-1][1] == count
            assert all(a[1] == b[0] for a, b in zip(ranges, ranges[1:]))


def test_an_executor_needs_a_factory_not_a_scene(tmp_path):
    with ThreadPoolExecutor(1) as executor:
        with pytest.raises(TypeError, match=r"executor=.*needs a scene factory, got a BranchGroup"):
            render_animation(spinning_cubes(), tmp_path / "a.gif", seconds=0.2, fps=10, executor=executor)
    with pytest.raises(TypeError, match="executor must be a concurrent.futures.Executor"):
        render_animation(spinning_cubes, tmp_path / "a.gif", seconds=0.2, fps=10, executor="pool")
    with pytest.raises(TypeError, match="or a scene factory"):
        render_animation(42, tmp_path / "a.gif", seconds=0.2, fps=10)
    assert list(tmp_path.iterdir()) == []


def test_a_fork_pool_is_refused_before_any_worker_starts(tmp_path):
    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("fork")) as executor:
        with pytest.raises(ValueError, match=r"'fork'.*process_pool\(workers\)"):
            render_animation(spinning_cubes, tmp_path / "a.gif", seconds=0.2, fps=10, executor=executor)
        assert not executor._processes  # nothing was submitted
    with pytest.raises(ValueError, match="chunks must be an int >= 1"):
        render_animation(spinning_cubes, tmp_path / "a.gif", seconds=0.2, fps=10,
                         executor=ThreadPoolExecutor(1), chunks=0)
    with pytest.raises(ValueError, match="'spawn' or 'forkserver'"):
        process_pool(1, context="fork")


@pytest.mark.gl
def test_a_factory_that_raises_is_reported_with_the_frame_range(tmp_path, pool):
    failed = r"frames 0\.\.3 of 8 failed in a worker: RuntimeError: no scene today"
    with pytest.raises(RuntimeError, match=failed):
        render_animation(failing_scene, tmp_path / "f", seconds=SECONDS, fps=FPS, size=SIZE, executor=pool)
    with pytest.raises(RuntimeError, match="no scene today"):  # serially: the factory's own exception
        render_animation(failing_scene, tmp_path / "f", seconds=SECONDS, fps=FPS, size=SIZE)
    assert not (tmp_path / "f" / "frame_0000.png").exists()


@pytest.mark.gl
def test_a_factory_returning_something_else_is_a_type_error_naming_it(tmp_path, pool):
    expected = r"scene factory not_a_scene returned a value of type int; it must return a Node"
    with pytest.raises(TypeError, match=r"frames 0\.\.3 of 8 failed in a worker: TypeError: .*" + expected):
        render_animation(not_a_scene, tmp_path / "w", seconds=SECONDS, fps=FPS, size=SIZE, executor=pool,
                         chunks=2)
    with pytest.raises(TypeError, match=expected):
        render_animation(not_a_scene, tmp_path / "w", seconds=SECONDS, fps=FPS, size=SIZE)


def test_a_factory_a_process_pool_cannot_pickle_is_reported_with_a_hint(tmp_path, pool):
    sent = r"frames 0\.\.7 of 8 could not be sent to a worker: .*pickle.*top-level function"
    with pytest.raises(Exception, match=sent):
        render_animation(lambda: spinning_cubes(), tmp_path / "l", seconds=SECONDS, fps=FPS, size=SIZE,
                         executor=pool, chunks=1)


@pytest.mark.gl
def test_the_pool_still_works_after_those_errors(tmp_path, pool):
    frames = render_animation(spinning_cubes, tmp_path / "ok", seconds=0.2, fps=10, size=SIZE, executor=pool)
    assert len(frames) == 2


def test_a_worker_process_that_dies_is_a_broken_pool_naming_the_frames(tmp_path):
    with process_pool(1) as executor:
        with pytest.raises(BrokenProcessPool, match=r"process died while rendering frames 0\.\.7 of 8"):
            render_animation(dying_scene, tmp_path / "d", seconds=SECONDS, fps=FPS, size=SIZE,
                             executor=executor, chunks=1)


@pytest.mark.gl
def test_dask_local_cluster_executor_renders_the_serial_frames(tmp_path):
    distributed = pytest.importorskip("distributed")
    serial = frames_of(render_animation(stateful_scene(), tmp_path / "serial", seconds=SECONDS, fps=FPS,
                                        size=SIZE))
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        parallel = frames_of(render_animation(stateful_scene, tmp_path / "dask", seconds=SECONDS, fps=FPS,
                                              size=SIZE, executor=client.get_executor()))
    assert len(parallel) == len(serial) == 8
    assert all(np.array_equal(a, b) for a, b in zip(serial, parallel))
