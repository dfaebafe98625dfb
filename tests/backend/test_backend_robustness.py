"""Backend robustness: GL size limits, recovery after a failed frame, rendering threads, mesh-cache memory.

Each GL test compares the frames drawn after a failure (or on another thread)
with a frame drawn before, pixel for pixel: the shared renderer must come out
of every failure as good as new.
"""

from __future__ import annotations

import dataclasses
import gc
import threading
import weakref

import numpy as np
import pytest

from scenegraph import (
    BranchGroup,
    GeometryArray,
    IllegalArgumentException,
    IllegalRenderingStateException,
    IllegalStateException,
    Locale,
    Shape3D,
    TriangleArray,
    VirtualUniverse,
)
from scenegraph.render.extract import SceneExtractor
from scenegraph.utils.geometry import ColorCube
from scenegraph.testing.snapshot import offscreen_canvas, offscreen_universe, snapshot

backend = pytest.importorskip("scenegraph.backend")
from scenegraph.backend import offscreen  # noqa: E402

SIZE = (64, 64)


def cube_frame(size=SIZE) -> np.ndarray:
    return np.asarray(snapshot(ColorCube(0.4), size))


@pytest.fixture
def reference():
    """A ColorCube frame drawn before anything in the test went wrong."""
    frame = cube_frame()
    assert frame.any()
    return frame


def triangles_branch(n: int = 200, seed: int = 0):
    """(BranchGroup with ALLOW_DETACH, its TriangleArray) of ``n`` random triangles."""
    rng = np.random.default_rng(seed)
    geometry = TriangleArray(3 * n, GeometryArray.COORDINATES | GeometryArray.COLOR_3)
    geometry.set_coordinates(0, rng.uniform(-0.8, 0.8, (3 * n, 3)))
    geometry.set_colors(0, rng.uniform(0.0, 1.0, (3 * n, 3)).astype(np.float32))
    root = BranchGroup()
    root.set_capability(BranchGroup.ALLOW_DETACH)
    root.add_child(Shape3D(geometry))
    return root, geometry


# -- 1. sizes beyond the GL limits ----------------------------------------------------------------------
def test_a_non_positive_canvas_size_is_refused_without_gl():
    with pytest.raises(IllegalArgumentException, match="the canvas size must be positive, got 0x5") as info:
        offscreen.check_canvas_size(0, 5)
    assert str(info.value).startswith("OffscreenRenderer.render: ")


@pytest.mark.gl
def test_gl_limits_are_read_once_and_bound_the_canvas(monkeypatch):
    limits = offscreen.gl_limits()
    rb, (vw, vh) = limits["max_renderbuffer_size"], limits["max_viewport_dims"]
    assert rb > 0 and vw > 0 and vh > 0 and limits["max_samples"] >= 0
    assert limits["max_canvas"] == (min(rb, vw), min(rb, vh))
    from scenegraph.backend import _renderer

    def fail():
        raise AssertionError("the limits were read from GL again")

    monkeypatch.setattr(_renderer, "read_gl_limits", fail)
    assert offscreen.gl_limits() == limits
    w, h = limits["max_canvas"]
    assert offscreen.check_canvas_size(w, h) == (w, h)


@pytest.mark.gl
@pytest.mark.parametrize("size", [(20000, 20000), (100000, 100000), (64, 100000)])
def test_an_oversized_buffer_is_refused_by_name_and_the_next_universe_renders(reference, size, gl_renderer):
    gl = offscreen._pyrender_offscreen(1, 1)
    frames = gl_renderer.stats["frames"]
    fb_before = gl._renderer._main_fb_dims
    with pytest.raises(IllegalArgumentException) as info:
        snapshot(ColorCube(0.4), size)
    message = str(info.value)
    assert f"{size[0]}x{size[1]}" in message and "off-screen buffer" in message
    assert "GL_MAX_RENDERBUFFER_SIZE" in message and "GL_MAX_VIEWPORT_DIMS" in message
    limit = offscreen.gl_limits()["max_canvas"]
    assert f"at most {limit[0]}x{limit[1]}" in message
    # refused before any GL work: no frame, the framebuffer untouched
    assert gl_renderer.stats["frames"] == frames
    assert gl._renderer._main_fb_dims == fb_before
    np.testing.assert_array_equal(cube_frame(), reference)


@pytest.mark.gl
def test_the_renderer_refuses_an_oversized_camera_before_updating_the_scene(reference):
    universe = offscreen_universe(SIZE)
    try:
        universe.add_branch_graph(triangles_branch()[0])
        compiler = SceneExtractor(universe)
        renderer = backend.OffscreenRenderer()
        camera = dataclasses.replace(_camera_of(universe, compiler), width=30000)
        with pytest.raises(IllegalArgumentException, match=r"OffscreenRenderer.render: a 30000x64 canvas"):
            renderer.render(compiler, camera)
        assert renderer.stats["mesh_builds"] == 0 and renderer.stats["frames"] == 0
    finally:
        universe.cleanup()
    np.testing.assert_array_equal(cube_frame(), reference)


@pytest.mark.gl
def test_more_msaa_samples_than_gl_allows_is_refused():
    most = offscreen.gl_limits()["max_samples"]
    universe = offscreen_universe(SIZE)
    try:
        compiler = SceneExtractor(universe)
        camera = dataclasses.replace(_camera_of(universe, compiler), antialias=True)
        renderer = backend.OffscreenRenderer(antialias_samples=most + 1)
        expected = f"antialias_samples={most + 1}.*GL_MAX_SAMPLES {most}"
        with pytest.raises(IllegalArgumentException, match=expected):
            renderer.render(compiler, camera)
    finally:
        universe.cleanup()


def test_a_negative_sample_count_is_refused_at_construction():
    with pytest.raises(IllegalArgumentException, match="antialias_samples must be an int >= 0, got -1"):
        backend.OffscreenRenderer(antialias_samples=-1)


def _camera_of(universe, compiler):
    from scenegraph.view.camera import compute_camera

    canvas = universe.get_canvas()
    return compute_camera(canvas.get_view(), canvas)


# -- 1b. recovery after a GL error in a frame --------------------------------------------------------------
@pytest.mark.gl
def test_a_half_built_framebuffer_does_not_poison_later_frames(reference):
    """The original failure: GL refuses the renderbuffer storage half-way through building the framebuffer."""
    import pyrender
    from OpenGL import error as gl_error

    gl = offscreen._pyrender_offscreen(1, 1)
    scene = pyrender.Scene()
    scene.add(pyrender.OrthographicCamera(1.0, 1.0))
    too_big = offscreen.gl_limits()["max_renderbuffer_size"] + 1
    gl.viewport_width, gl.viewport_height = too_big, 8  # below the size check: straight to pyrender
    with pytest.raises(IllegalRenderingStateException) as info:
        gl.render(scene)
    assert isinstance(info.value.__cause__, gl_error.GLError)
    assert "glRenderbufferStorage" in str(info.value) and "GL_INVALID_VALUE" in str(info.value)
    assert isinstance(info.value, IllegalStateException)
    for _ in range(2):
        np.testing.assert_array_equal(cube_frame(), reference)


@pytest.mark.gl
def test_a_gl_error_in_the_middle_of_a_frame_is_reported_and_the_renderer_recovers(reference, monkeypatch):
    from OpenGL import GL
    from OpenGL import error as gl_error

    from scenegraph.backend import _forward

    universe = offscreen_universe(SIZE)
    try:
        universe.add_branch_graph(triangles_branch()[0])
        canvas = universe.get_canvas()
        before = canvas.render()
        draw = _forward._draw

        def failing_draw(*args, **kwargs):
            draw(*args, **kwargs)  # leaves a program bound and GL state changed
            GL.glEnable(0xFFFF)  # GL_INVALID_ENUM: a real GL error

        monkeypatch.setattr(_forward, "_draw", failing_draw)
        with pytest.raises(IllegalRenderingStateException) as info:
            canvas.render()
        assert isinstance(info.value.__cause__, gl_error.GLError)
        assert "GL_INVALID_ENUM" in str(info.value) and "glEnable" in str(info.value)
        monkeypatch.setattr(_forward, "_draw", draw)
        np.testing.assert_array_equal(canvas.render(), before)  # the same universe again
    finally:
        universe.cleanup()
    np.testing.assert_array_equal(cube_frame(), reference)  # and a new one


@pytest.mark.gl
def test_a_failed_mesh_upload_is_reported_and_the_meshes_are_uploaded_again(reference, monkeypatch):
    import pyrender
    from OpenGL import GL
    from OpenGL import error as gl_error

    upload = pyrender.Primitive._add_to_context

    def failing_upload(self):
        upload(self)  # half-way: the primitive is in the context, pyrender's bookkeeping is not updated
        GL.glBufferData(GL.GL_ARRAY_BUFFER, -1, None, GL.GL_STATIC_DRAW)  # GL_INVALID_VALUE

    monkeypatch.setattr(pyrender.Primitive, "_add_to_context", failing_upload)
    with pytest.raises(IllegalRenderingStateException) as info:
        cube_frame()
    assert isinstance(info.value.__cause__, gl_error.GLError)
    monkeypatch.setattr(pyrender.Primitive, "_add_to_context", upload)
    np.testing.assert_array_equal(cube_frame(), reference)
    gl = offscreen._pyrender_offscreen(1, 1)
    assert all(p._in_context() for m in gl._renderer._meshes for p in m.primitives)


@pytest.mark.gl
def test_no_gl_error_is_left_pending_after_recovery(monkeypatch):
    from OpenGL import GL

    from scenegraph.backend import _forward

    draw = _forward._draw

    def failing_draw(*args, **kwargs):
        draw(*args, **kwargs)
        GL.glEnable(0xFFFF)

    monkeypatch.setattr(_forward, "_draw", failing_draw)
    with pytest.raises(IllegalRenderingStateException):
        cube_frame()
    monkeypatch.setattr(_forward, "_draw", draw)
    with offscreen.gl_context():
        assert GL.glGetError() == GL.GL_NO_ERROR


# -- 2. threads -----------------------------------------------------------------------------------------
def _on_thread(fn, *args):
    """Run ``fn(*args)`` on a new thread and return (its result, the exception it raised)."""
    out: dict = {}

    def run():
        try:
            out["value"] = fn(*args)
        except BaseException as exc:  # noqa: BLE001 - handed back to the test
            out["error"] = exc

    thread = threading.Thread(target=run)
    thread.start()
    thread.join(120)
    assert not thread.is_alive(), "the rendering thread did not finish"
    return out.get("value"), out.get("error")


@pytest.mark.gl
def test_a_second_thread_renders_and_then_the_main_thread_again(reference):
    frame, error = _on_thread(cube_frame)
    assert error is None, error
    np.testing.assert_array_equal(frame, reference)
    np.testing.assert_array_equal(cube_frame(), reference)


@pytest.mark.gl
def test_a_thread_renders_after_the_first_rendering_thread_exited(reference):
    for _ in range(3):  # each thread exits before the next one starts
        frame, error = _on_thread(cube_frame)
        assert error is None, error
        np.testing.assert_array_equal(frame, reference)


@pytest.mark.gl
def test_threads_rendering_at_the_same_time_each_get_the_right_frame(reference):
    shared = offscreen_universe(SIZE)  # one universe drawn from several threads, and private ones
    try:
        shared.add_branch_graph(triangles_branch(seed=3)[0])
        shared_ref = shared.get_canvas().render()
        barrier = threading.Barrier(4)
        results: dict = {}

        def private(i):
            barrier.wait(30)
            results[i] = [cube_frame() for _ in range(3)]

        def same_universe(i):
            barrier.wait(30)
            results[i] = [shared.get_canvas().render() for _ in range(3)]

        threads = [threading.Thread(target=fn, args=(i,))
                   for i, fn in enumerate((private, private, same_universe, same_universe))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(120)
        assert sorted(results) == [0, 1, 2, 3], "a rendering thread failed"
        for i in (0, 1):
            for frame in results[i]:
                np.testing.assert_array_equal(frame, reference)
        for i in (2, 3):
            for frame in results[i]:
                np.testing.assert_array_equal(frame, shared_ref)
    finally:
        shared.cleanup()


@pytest.mark.gl
def test_the_first_frames_of_one_canvas_asked_by_two_threads_share_one_compiler():
    universe = offscreen_universe(SIZE)
    try:
        universe.add_branch_graph(triangles_branch(seed=4)[0])
        canvas = universe.get_canvas()
        barrier = threading.Barrier(2)
        frames, compilers = {}, set()

        def first_frame(i):
            barrier.wait(30)
            frames[i] = canvas.render()
            compilers.add(id(canvas._compiler))

        threads = [threading.Thread(target=first_frame, args=(i,)) for i in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(120)
        assert sorted(frames) == [0, 1] and len(compilers) == 1
        np.testing.assert_array_equal(frames[0], frames[1])
        np.testing.assert_array_equal(frames[0], canvas.render())
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_no_context_stays_current_on_a_thread_after_it_rendered(reference):
    if backend.gl_info()["platform"] != "egl":
        pytest.skip("checks the EGL current context")
    from OpenGL import EGL

    def current_after_render():
        cube_frame()
        return EGL.eglGetCurrentContext()

    on_thread, error = _on_thread(current_after_render)
    assert error is None, error
    for ctx in (on_thread, current_after_render()):
        assert not ctx or ctx == EGL.EGL_NO_CONTEXT


_HELD_BY_A_DEAD_THREAD = """
import threading
from scenegraph.exceptions import IllegalRenderingStateException
from scenegraph.backend import offscreen
from scenegraph.primitives import ColorCube
from scenegraph.snapshot import snapshot

gl = offscreen._pyrender_offscreen(1, 1)
offscreen.gl_limits()
thief = threading.Thread(target=gl._platform.make_current_now, name="thief")  # bypasses the backend
thief.start()
thief.join()
try:
    snapshot(ColorCube(0.4), (16, 16))
except IllegalRenderingStateException as exc:
    print("REFUSED", exc)
else:
    print("DREW")
"""


@pytest.mark.gl
def test_a_context_kept_by_a_foreign_thread_gives_a_clear_error():
    """Outside code that makes the context current on a thread and lets it exit: named, not a raw EGLError."""
    import subprocess
    import sys

    if backend.gl_info()["platform"] != "egl":
        pytest.skip("EGL refuses a context current on another thread")
    done = subprocess.run([sys.executable, "-c", _HELD_BY_A_DEAD_THREAD], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    out = done.stdout.strip()
    assert out.startswith("REFUSED"), out
    assert "cannot be made current on thread 'MainThread'" in out and "EGL_BAD_ACCESS" in out


@pytest.mark.gl
def test_gl_info_from_another_thread():
    info, error = _on_thread(backend.gl_info)
    assert error is None, error
    assert info == backend.gl_info() and info["renderer"] != "?"


# -- 3. mesh-cache memory -------------------------------------------------------------------------------
def _live_scene():
    """(universe, locale, compiler, a private OffscreenRenderer): nothing here draws."""
    universe = VirtualUniverse()
    locale = Locale(universe)
    return universe, locale, SceneExtractor(universe), backend.OffscreenRenderer()


def test_detached_geometry_is_released_by_the_mesh_cache():
    _universe, locale, compiler, renderer = _live_scene()
    root, geometry = triangles_branch()
    locale.add_branch_graph(root)
    renderer.update(compiler)
    cache = renderer.state(compiler).meshes
    assert len(cache) == 1 and cache.nbytes > 0
    mesh_ref = weakref.ref(next(iter(cache._entries.values())).built.mesh)
    root.detach()
    renderer.update(compiler)
    assert cache.spares == 1 and 0 < cache.spare_bytes <= cache.max_spare_bytes  # while the geometry lives
    geometry_ref = weakref.ref(geometry)
    del root, geometry
    gc.collect()
    assert geometry_ref() is None, "the backend keeps the detached geometry alive"
    assert len(cache) == 0 and cache.spares == 0 and cache.spare_bytes == 0
    assert renderer.scene_stats(compiler)["mesh_evictions"] == 1
    gc.collect()
    assert mesh_ref() is None, "the evicted mesh is still referenced"


def test_spares_stay_within_the_byte_bound_while_their_geometry_lives():
    _universe, locale, compiler, renderer = _live_scene()
    state = renderer.state(compiler)
    branches = []
    one = None
    for seed in range(12):  # every detached branch stays referenced: only the bounds limit the spares
        root, _geometry = triangles_branch(300, seed)
        locale.add_branch_graph(root)
        renderer.update(compiler)
        if one is None:
            one = state.meshes.nbytes
            state.meshes.max_spare_bytes = int(3.5 * one)  # room for 3 spares
        root.detach()
        renderer.update(compiler)
        branches.append(root)
        assert state.meshes.spare_bytes <= state.meshes.max_spare_bytes
    assert state.meshes.spares == 3 and state.meshes.spare_bytes == 3 * one
    assert renderer.scene_stats(compiler)["mesh_evictions"] == 12 - 3
    state.meshes.spare_limit = 1  # lowering a bound trims at once, oldest first
    assert state.meshes.spares == 1
    state.meshes.max_spare_bytes = 0
    assert state.meshes.spares == 0 and state.meshes.spare_bytes == 0


def test_a_spare_is_reused_when_its_branch_comes_back():
    _universe, locale, compiler, renderer = _live_scene()
    root, _geometry = triangles_branch()
    for _ in range(3):
        locale.add_branch_graph(root)
        renderer.update(compiler)
        root.detach()
        renderer.update(compiler)
    stats = renderer.scene_stats(compiler)
    assert stats["mesh_builds"] == 1 and stats["mesh_evictions"] == 0


def test_the_default_byte_bound_and_bad_bounds():
    from scenegraph.backend._scene_state import DEFAULT_MAX_SPARE_BYTES, MeshCache

    assert DEFAULT_MAX_SPARE_BYTES == 64 * 2**20
    cache = MeshCache(lambda name, n=1: None)
    assert cache.max_spare_bytes == DEFAULT_MAX_SPARE_BYTES and cache.spare_limit == 256
    for bad in (-1, 1.5, "big", True):
        with pytest.raises(ValueError, match=r"MeshCache.max_spare_bytes must be an int >= 0 or None"):
            cache.max_spare_bytes = bad
        with pytest.raises(ValueError, match=r"MeshCache.spare_limit must be an int >= 0"):
            cache.spare_limit = bad if bad is not None else -1
    assert cache.max_spare_bytes == DEFAULT_MAX_SPARE_BYTES and cache.spare_limit == 256
    cache.max_spare_bytes = None  # no byte bound
    assert cache.max_spare_bytes is None


@pytest.mark.gl
def test_meshes_of_a_detached_branch_leave_the_gl_context(reference, gl_renderer):
    universe = offscreen_universe(SIZE)
    try:
        canvas = universe.get_canvas()
        empty = canvas.render()
        root, geometry = triangles_branch()
        universe.add_branch_graph(root)
        assert not np.array_equal(canvas.render(), empty)
        cache = gl_renderer.state(canvas._compiler).meshes
        prims = [p for e in cache._entries.values() for p in e.built.mesh.primitives]
        assert prims and all(p._in_context() for p in prims)
        root.detach()
        np.testing.assert_array_equal(canvas.render(), empty)
        assert not any(p._in_context() for p in prims)  # GL buffers deleted at the next frame
        mesh_refs = [weakref.ref(e.built.mesh) for e in cache._entries.values()]
        del root, geometry, prims
        gc.collect()
        canvas.render()
        gc.collect()
        assert all(r() is None for r in mesh_refs)
        assert len(cache) == 0
    finally:
        universe.cleanup()


@pytest.mark.gl
def test_the_texture_of_a_dropped_background_image_is_deleted():
    from scenegraph import Background, BoundingSphere, ImageComponent, ImageComponent2D, Point3d

    drawer = offscreen._pyrender_offscreen(1, 1)._renderer.sg_backgrounds

    def frame_with_background(level: int):
        pixels = np.full((8, 8, 3), level, np.uint8)
        component = ImageComponent2D(ImageComponent.FORMAT_RGB, pixels)
        background = Background(component)
        background.setApplicationBounds(BoundingSphere(Point3d(0, 0, 0), 100.0))
        root = BranchGroup()
        root.addChild(background)
        frame = np.asarray(snapshot(root, (16, 16)))
        assert (frame[:8, :8] == level).all()
        return weakref.ref(component)

    first = frame_with_background(40)
    gc.collect()  # the universe, its compiler ...
    gc.collect()  # ... and then its scene state, freed by the compiler's weak-key entry going away
    assert first() is None
    second = frame_with_background(90)  # the first image's texture is deleted when the next one is drawn
    assert [entry[3]() for entry in drawer._textures.values()] == [second()]
