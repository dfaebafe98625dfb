"""ModelClip drawn (headless EGL): the enabled planes of the one ModelClip reaching a shape clip it as
``glClipPlane`` does (``gl_ClipDistance``); where pixels stop is worked out by hand from the plane and the
nominal camera (eye at z = 1 / tan(pi / 8), 45 degree field of view: at depth z the view spans
``|x|, |y| <= (EYE - z) tan(pi / 8)``, pixel ``i``'s centre at NDC ``(i + 0.5) * 2 / N - 1``).

A pixel is drawn when its centre is kept: ``A x + B y + C z + D <= 0`` in the ModelClip's coordinates.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    AmbientLight, Appearance, BoundingSphere, BranchGroup, Color3f, ColoringAttributes, DirectionalLight, Group,
    Material, ModelClip, Point3d, QuadArray, Shape3D, SimpleUniverse, Sphere, Transform3D, TransformGroup,
    TransparencyAttributes, Vector3d, Vector3f, Vector4d, snapshot,
)
from scenegraph.backend import get_offscreen_renderer
from scenegraph.components.appearance import GLSLShaderProgram, ShaderAppearance, SourceCodeShader
from scenegraph.testing.snapshot import offscreen_canvas

pytestmark = pytest.mark.gl

N = 64
EYE = 1.0 / math.tan(math.pi / 8)
EVERYWHERE = BoundingSphere(Point3d(0, 0, 0), 100.0)
WHITE, RED = (1.0, 1.0, 1.0), (1.0, 0.0, 0.0)


def appearance(rgb=WHITE) -> Appearance:
    app = Appearance()
    app.setColoringAttributes(ColoringAttributes(*rgb, ColoringAttributes.SHADE_FLAT))
    return app


def quad_geometry(x0=-0.8, x1=0.8, y0=-0.8, y1=0.8, z=0.0) -> QuadArray:
    geometry = QuadArray(4, QuadArray.COORDINATES)
    geometry.setCoordinates(0, [x0, y0, z, x1, y0, z, x1, y1, z, x0, y1, z])
    return geometry


def quad(*args, rgb=WHITE, **kwargs) -> Shape3D:
    return Shape3D(quad_geometry(*args, **kwargs), appearance(rgb))


def model_clip(*planes, region=EVERYWHERE, enables=None) -> ModelClip:
    """A ModelClip with ``planes`` as its first planes, enabled, the others off (unless ``enables``)."""
    clip = ModelClip()
    for i, plane in enumerate(planes):
        clip.setPlane(i, Vector4d(*plane))
    clip.setEnables(enables or [i < len(planes) for i in range(6)])
    clip.setInfluencingBounds(region)
    return clip


def image(*nodes, compile_=False) -> np.ndarray:
    root = BranchGroup()
    for node in nodes:
        root.addChild(node)
    if compile_:
        root.compile()
    return np.asarray(snapshot(root, size=(N, N)))


def drawn(pixels) -> np.ndarray:
    """The indices of the lit pixels of a row or column."""
    return np.flatnonzero(np.asarray(pixels).max(axis=-1) > 0)


def kept_columns(x_plane: float, z: float, x0: float, x1: float) -> np.ndarray:
    """By hand: the columns whose centre, on the plane z of a quad from x0 to x1, has x <= x_plane."""
    half = (EYE - z) * math.tan(math.pi / 8)  # half the width the view spans at depth z
    centres = ((np.arange(N) + 0.5) * 2.0 / N - 1.0) * half
    return np.flatnonzero((centres <= x_plane) & (centres >= x0) & (centres <= x1))


def test_one_plane_clips_where_it_says():
    img = image(quad(), model_clip((1.0, 0.0, 0.0, -0.25)))  # keeps x <= 0.25
    row = drawn(img[N // 2])
    assert row[0] == 6 and row[-1] == 39  # (0.25 + 1) / 2 * 64 = 40: column 39's centre is the last kept
    assert np.array_equal(row, kept_columns(0.25, 0.0, -0.8, 0.8))
    assert np.array_equal(drawn(img[:, 20]), np.arange(6, 58))  # the rows are untouched
    # farther away: x <= 0.5 at z = -1 is at NDC 0.5 / (EYE + 1) / tan(pi/8) = 0.3536 -> column 43.3
    far = image(quad(-1.2, 1.2, -1.2, 1.2, z=-1.0), model_clip((1.0, 0.0, 0.0, -0.5)))
    row = drawn(far[N // 2])
    assert row[-1] == 42 and np.array_equal(row, kept_columns(0.5, -1.0, -1.2, 1.2))


def test_the_kept_side_is_below_zero_and_a_disabled_plane_clips_nothing():
    # (-1, 0, 0, -0.25): -x - 0.25 <= 0, so x >= -0.25 is kept (column 24 on)
    img = image(quad(), model_clip((-1.0, 0.0, 0.0, -0.25)))
    assert drawn(img[N // 2])[0] == 24 and drawn(img[N // 2])[-1] == 57
    both = image(quad(), model_clip((1.0, 0.0, 0.0, -0.25), (0.0, 1.0, 0.0, 0.0)))  # and y <= 0
    assert drawn(both[:, 20]).tolist() == list(range(32, 58)) and drawn(both[40])[-1] == 39
    one = image(quad(), model_clip((1.0, 0.0, 0.0, -0.25), (0.0, 1.0, 0.0, 0.0),
                                   enables=[True, False, False, False, False, False]))
    assert drawn(one[:, 20]).tolist() == list(range(6, 58)) and drawn(one[N // 2])[-1] == 39
    none = model_clip((1.0, 0.0, 0.0, -0.25))
    none.setEnables([False] * 6)  # no plane on: the ModelClip is not even a candidate
    assert drawn(image(quad(), none)[N // 2]).tolist() == list(range(6, 58))


def test_the_default_planes_keep_the_unit_cube():
    clip = ModelClip()
    clip.setInfluencingBounds(EVERYWHERE)
    img = image(quad(-0.8, 0.8, -0.8, 0.8, z=1.2), clip)  # beyond z <= 1: clipped away
    assert not img.any()
    img = image(quad(-0.8, 0.8, -0.8, 0.8, z=0.9), clip)
    assert img.any()


def test_scopes_clip_one_shape_and_keep_shared_draws_apart():
    geometry, app = quad_geometry(-0.2, 0.2, -0.4, 0.4), appearance()  # one mesh, two instances
    left, right = Shape3D(geometry, app), Shape3D(geometry, app)
    groups = []
    for shape, x in ((left, -0.5), (right, 0.5)):
        t = Transform3D()
        t.setTranslation(Vector3d(x, 0.0, 0.0))
        group = TransformGroup(t)
        group.addChild(shape)
        groups.append(group)
    clip = model_clip((0.0, 1.0, 0.0, 0.0))  # y <= 0
    clip.addScope(groups[0])
    stats = get_offscreen_renderer().stats
    before = stats["draw_calls"]
    img = image(*groups, clip)
    assert stats["draw_calls"] - before == 2  # not one instanced draw: different ModelClips
    left_column, right_column = int((-0.5 + 1) / 2 * N), int((0.5 + 1) / 2 * N)
    assert drawn(img[:, left_column]).tolist() == list(range(32, 45))  # y from -0.4 to 0: rows 32..44
    assert drawn(img[:, right_column]).tolist() == list(range(19, 45))  # the whole quad


def test_a_model_clip_under_a_rotated_translated_transform_group():
    t = Transform3D()
    t.rotZ(math.pi / 2)
    t.setTranslation(Vector3d(0.2, 0.15, 0.0))
    tg = TransformGroup(t)
    tg.addChild(model_clip((1.0, 0.0, 0.0, -0.1)))  # local x <= 0.1: world y - 0.15 <= 0.1
    img = image(quad(), tg)
    # kept y <= 0.25: row i's centre y = 1 - (i + 0.5) * 2 / N <= 0.25 from i = 24 on
    assert drawn(img[:, 20]).tolist() == list(range(24, 58))
    assert drawn(img[40]).tolist() == list(range(6, 58))


def test_influencing_bounds_that_miss_the_shape_clip_nothing():
    img = image(quad(), model_clip((1.0, 0.0, 0.0, -0.25), region=BoundingSphere(Point3d(5, 5, 5), 1.0)))
    assert drawn(img[N // 2]).tolist() == list(range(6, 58))
    assert drawn(image(quad(), ModelClip())[N // 2]).tolist() == list(range(6, 58))  # no region at all


def test_live_changes_reach_the_next_frame():
    canvas = offscreen_canvas((N, N))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    clip = model_clip((1.0, 0.0, 0.0, -0.25))
    for bit in (ModelClip.ALLOW_PLANE_WRITE, ModelClip.ALLOW_ENABLE_WRITE, ModelClip.ALLOW_INFLUENCING_BOUNDS_WRITE,
                ModelClip.ALLOW_SCOPE_WRITE):
        clip.setCapability(bit)
    tg = TransformGroup()
    tg.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    tg.addChild(clip)
    holder = Group()
    holder.addChild(quad())
    root = BranchGroup()
    root.addChild(holder)
    root.addChild(tg)
    universe.addBranchGraph(root)

    def row():
        return drawn(np.asarray(canvas.render())[N // 2]).tolist()

    try:
        assert row() == list(range(6, 40))
        clip.setPlane(0, Vector4d(1.0, 0.0, 0.0, 0.5))  # x <= -0.5: (-0.5 + 1) / 2 * 64 = 16
        assert row() == list(range(6, 16))
        t = Transform3D()
        t.setTranslation(Vector3d(0.25, 0.0, 0.0))  # the plane moves with its TransformGroup: x <= -0.25
        tg.setTransform(t)
        assert row() == list(range(6, 24))
        clip.setEnable(0, False)
        assert row() == list(range(6, 58))
        clip.setEnable(0, True)
        assert row() == list(range(6, 24))
        clip.addScope(Group())  # a scope that is not above the quad
        assert row() == list(range(6, 58))
        clip.removeAllScopes()
        clip.addScope(holder)
        assert row() == list(range(6, 24))
        clip.setInfluencingBounds(BoundingSphere(Point3d(9, 9, 9), 0.5))
        assert row() == list(range(6, 58))
    finally:
        universe.cleanup()


def merge_scene():
    clipped, free = Group(), Group()
    app = appearance()
    for x in (-0.6, -0.2):
        clipped.addChild(Shape3D(quad_geometry(x - 0.15, x + 0.15, -0.4, 0.4), app))
    for x in (0.2, 0.6):
        free.addChild(Shape3D(quad_geometry(x - 0.15, x + 0.15, -0.4, 0.4), app))
    clip = model_clip((0.0, 1.0, 0.0, 0.0))  # y <= 0
    clip.addScope(clipped)
    return clipped, free, clip


def test_compiled_shapes_merge_only_with_shapes_under_the_same_model_clip():
    stats = get_offscreen_renderer().stats
    before = stats["draw_calls"]
    img = image(*merge_scene(), compile_=True)
    assert stats["draw_calls"] - before == 2  # two merged meshes: the clipped pair and the free pair
    for x in (-0.6, -0.2):
        assert drawn(img[:, int((x + 1) / 2 * N)]).tolist() == list(range(32, 45))
    for x in (0.2, 0.6):
        assert drawn(img[:, int((x + 1) / 2 * N)]).tolist() == list(range(19, 45))
    before = stats["draw_calls"]
    assert np.array_equal(img, image(*merge_scene()))  # uncompiled: one draw per shape, the same picture
    assert stats["draw_calls"] - before == 4


def test_lit_and_transparent_shapes_are_clipped_too():
    app = Appearance()
    app.setMaterial(Material(Color3f(0.2, 0.2, 0.2), Color3f(0, 0, 0), Color3f(1, 0, 0), Color3f(0, 0, 0), 1.0))
    sphere = Sphere(0.5, Sphere.GENERATE_NORMALS, 24, app)
    light = DirectionalLight(Color3f(1, 1, 1), Vector3f(0, 0, -1))
    light.setInfluencingBounds(EVERYWHERE)
    ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
    ambient.setInfluencingBounds(EVERYWHERE)
    img = image(sphere, light, ambient, model_clip((1.0, 0.0, 0.0, 0.0)))  # x <= 0
    row = drawn(img[N // 2])
    assert row[-1] == 31 and row[0] < 24  # the left half only (the sphere spans x from -0.5 on)
    see_through = appearance(RED)
    see_through.setTransparencyAttributes(TransparencyAttributes(TransparencyAttributes.BLENDED, 0.5))
    img = image(Shape3D(quad_geometry(), see_through), model_clip((1.0, 0.0, 0.0, -0.25)))
    assert drawn(img[N // 2]).tolist() == list(range(6, 40))


def test_a_shader_appearance_is_not_clipped_and_the_shapes_around_it_are():
    program = GLSLShaderProgram()
    program.setShaders([SourceCodeShader(1, 1, "#version 120\nvoid main() { gl_Position = ftransform(); }\n"),
                        SourceCodeShader(1, 2, "#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n")])
    own = ShaderAppearance()
    own.setShaderProgram(program)
    top, middle = quad(y0=0.5, y1=0.8), Shape3D(quad_geometry(y0=-0.2, y1=0.2), own)
    bottom = quad(y0=-0.8, y1=-0.5)
    img = image(top, middle, bottom, model_clip((1.0, 0.0, 0.0, -0.25)))
    assert drawn(img[int((1 - 0.65) / 2 * N)]).tolist() == list(range(6, 40))
    assert drawn(img[N // 2]).tolist() == list(range(6, 58))  # its own program: Java3D clips a GLSL program
    assert drawn(img[int((1 + 0.65) / 2 * N)]).tolist() == list(range(6, 40))  # only if it writes gl_ClipVertex


def test_a_shader_appearance_whose_program_failed_is_drawn_fixed_function_and_clipped():
    """With a ShaderErrorListener, a program that does not compile is switched off and its shape drawn
    the fixed-function way (Java3D's ShaderProgramRetained), where glClipPlane, so the ModelClip, applies."""
    from scenegraph import SimpleUniverse

    program = GLSLShaderProgram()
    program.setShaders([SourceCodeShader(1, 1, "#version 120\nvoid main() { gl_Position = ftransform(); }\n"),
                        SourceCodeShader(1, 2, "#version 120\nvoid main() { gl_FragColor = vec4(1.0) }\n")])
    broken = ShaderAppearance()
    broken.setShaderProgram(program)
    broken.setColoringAttributes(ColoringAttributes(*WHITE, ColoringAttributes.SHADE_FLAT))
    canvas = offscreen_canvas((N, N))
    universe = SimpleUniverse(canvas)
    errors = []
    universe.addShaderErrorListener(errors.append)
    root = BranchGroup()
    root.addChild(Shape3D(quad_geometry(y0=-0.2, y1=0.2), broken))
    root.addChild(model_clip((1.0, 0.0, 0.0, -0.25)))
    universe.getViewingPlatform().setNominalViewingTransform()
    universe.addBranchGraph(root)
    try:
        img = np.asarray(canvas.render())
    finally:
        universe.cleanup()
    assert [e.getErrorCode() for e in errors] == [1]  # COMPILE_ERROR
    assert drawn(img[N // 2]).tolist() == kept_columns(0.25, 0.0, -0.8, 0.8).tolist() == list(range(6, 40))
