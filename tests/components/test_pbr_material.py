"""PBRMaterial: a glTF metallic-roughness material (a scenegraph extension), its API and its drawing."""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import (
    AmbientLight, Appearance, BoundingSphere, BranchGroup, CapabilityNotSetException, Color3f,
    DirectionalLight, GeometryArray, IllegalArgumentException, ImageComponent, ImageComponent2D,
    PBRMaterial, Point3d, QuadArray, Shape3D, SimpleUniverse, Texture, Texture2D, Vector3f, snapshot,
)
from scenegraph.render.data import PBRMaterialData, TextureData
from scenegraph.render.extract import SceneExtractor, resolve_appearance

SIZE = 64


def make_texture(pixels) -> Texture2D:
    arr = np.asarray(pixels, np.uint8)
    h, w, c = arr.shape
    tex = Texture2D(Texture.BASE_LEVEL, Texture.RGBA if c == 4 else Texture.RGB, w, h)
    tex.setImage(0, ImageComponent2D(ImageComponent.FORMAT_RGBA if c == 4 else ImageComponent.FORMAT_RGB, arr))
    tex.setMinFilter(Texture.BASE_LEVEL_POINT)
    tex.setMagFilter(Texture.BASE_LEVEL_POINT)
    return tex


# -- API -----------------------------------------------------------------------------------------------------
def test_defaults_are_gltfs():
    m = PBRMaterial()
    assert m.base_color == (1.0, 1.0, 1.0, 1.0) and m.metallic == 1.0 and m.roughness == 1.0
    assert m.emissive == (0.0, 0.0, 0.0) and m.alpha_mode == "OPAQUE" and m.alpha_cutoff == 0.5
    assert m.double_sided is False and m.normal_scale == 1.0 and m.occlusion_strength == 1.0
    for stem in ("base_color", "metallic_roughness", "normal", "occlusion", "emissive"):
        assert getattr(m, stem + "_texture") is None


def test_constructor_keywords_getters_setters_properties_and_java_twins():
    tex = make_texture(np.zeros((2, 2, 3)))
    m = PBRMaterial(base_color=(1, 0, 0), metallic=0.25, roughness=0.5, emissive=(0.5, 0, 0), alpha_mode="mask",
                    alpha_cutoff=0.3, double_sided=True, base_color_texture=tex, normal_scale=2.0,
                    occlusion_strength=0.5)  # fmt: skip
    assert m.get_base_color() == (1.0, 0.0, 0.0, 1.0) and m.getBaseColor() == m.base_color
    assert m.getMetallic() == 0.25 and m.get_roughness() == 0.5 and m.alpha_mode == "MASK"
    assert m.getAlphaCutoff() == pytest.approx(0.3) and m.getDoubleSided() and m.getNormalScale() == 2.0
    assert m.getBaseColorTexture() is tex and m.get_occlusion_strength() == 0.5
    m.setBaseColor((0.0, 1.0, 0.0, 0.5))
    m.roughness = 0.125
    m.setEmissiveTexture(tex)
    m.alpha_mode = PBRMaterial.BLEND
    assert m.base_color == (0.0, 1.0, 0.0, 0.5) and m.getRoughness() == 0.125
    assert m.emissive_texture is tex and m.getAlphaMode() == "BLEND"
    assert m.render_data()["base_color_texture"] is tex and not hasattr(m, "renderData")


@pytest.mark.parametrize(
    "field, value, error",
    [
        ("base_color", (1, 0), TypeError),
        ("base_color", "red", TypeError),
        ("base_color", (2, 0, 0, 1), IllegalArgumentException),
        ("base_color", (float("nan"), 0, 0, 1), IllegalArgumentException),
        ("metallic", 1.5, IllegalArgumentException),
        ("metallic", "1", TypeError),
        ("roughness", -0.1, IllegalArgumentException),
        ("emissive", (1, 1, 1, 1), TypeError),
        ("emissive", (-1, 0, 0), IllegalArgumentException),
        ("alpha_mode", "CLIP", IllegalArgumentException),
        ("alpha_mode", 1, TypeError),
        ("alpha_cutoff", -0.5, IllegalArgumentException),
        ("double_sided", "yes", TypeError),
        ("occlusion_strength", 2.0, IllegalArgumentException),
        ("normal_scale", float("inf"), IllegalArgumentException),
        ("base_color_texture", "tex.png", TypeError),
        ("normal_texture", object(), TypeError),
    ],
)
def test_validation_names_the_object(field, value, error):
    m = PBRMaterial()
    m.setName("brass")
    with pytest.raises(error, match="brass"):
        getattr(m, "set_" + field)(value)
    with pytest.raises(error):
        PBRMaterial(**{field: value})


def test_capabilities_guard_a_live_material():
    m = PBRMaterial()
    assert m.getCapability(PBRMaterial.ALLOW_COMPONENT_READ) and m.getCapability(PBRMaterial.ALLOW_TEXTURE_READ)
    assert not m.getCapability(PBRMaterial.ALLOW_COMPONENT_WRITE)
    shape = Shape3D(None, Appearance(pbr_material=m))
    universe = SimpleUniverse()
    root = BranchGroup()
    root.addChild(shape)
    universe.addBranchGraph(root)
    try:
        assert m.isLive()
        assert m.getMetallic() == 1.0
        with pytest.raises(CapabilityNotSetException, match="ALLOW_COMPONENT_WRITE"):
            m.setMetallic(0.5)
        with pytest.raises(CapabilityNotSetException, match="ALLOW_TEXTURE_WRITE"):
            m.setNormalTexture(None)
        app = shape.getAppearance()
        assert app.getPbrMaterial() is m
        with pytest.raises(CapabilityNotSetException, match="ALLOW_PBR_MATERIAL_WRITE"):
            app.setPbrMaterial(None)
    finally:
        universe.cleanup()


def test_textures_go_live_with_the_material():
    tex = make_texture(np.zeros((2, 2, 3)))
    m = PBRMaterial(normal_texture=tex)
    universe = SimpleUniverse()
    root = BranchGroup()
    root.addChild(Shape3D(None, Appearance(pbr_material=m)))
    universe.addBranchGraph(root)
    try:
        assert tex.isLive()
    finally:
        universe.cleanup()
    assert not tex.isLive()


def test_appearance_slot_and_its_capability_bits():
    assert Appearance.ALLOW_PBR_MATERIAL_READ == 22 and Appearance.ALLOW_PBR_MATERIAL_WRITE == 23
    app = Appearance()
    assert app.getCapability(Appearance.ALLOW_PBR_MATERIAL_READ)
    assert app.get_pbr_material() is None
    m = PBRMaterial()
    app.set_pbr_material(m)
    assert app.pbr_material is m and app.render_data()["pbr_material"] is m
    with pytest.raises(TypeError, match="PBRMaterial"):
        app.setPbrMaterial("gold")
    app.pbr_material = None
    assert app.getPbrMaterial() is None


def test_clone_copies_the_state_and_shares_or_copies_the_textures():
    tex = make_texture(np.zeros((2, 2, 3)))
    m = PBRMaterial(base_color=(0.5, 0.25, 1, 1), metallic=0.0, alpha_mode="BLEND", base_color_texture=tex)
    m.setCapability(PBRMaterial.ALLOW_COMPONENT_WRITE)
    copy = m.cloneNodeComponent(False)
    assert type(copy) is PBRMaterial and copy is not m
    assert copy.render_data() == m.render_data() and copy.base_color_texture is tex
    assert copy.getCapability(PBRMaterial.ALLOW_COMPONENT_WRITE)
    copy.set_metallic(1.0)
    assert m.metallic == 0.0
    tex.setDuplicateOnCloneTree(True)
    app = Appearance(pbr_material=m)
    app_copy = app.cloneNodeComponent(False)
    copied = app_copy.pbr_material  # the texture asks to be copied, so the material holding it is copied too
    assert copied is not m and copied.base_color_texture is not tex and copied.base_color == m.base_color
    deep = m.cloneNodeComponent(True)
    assert deep.base_color_texture is not tex and isinstance(deep.base_color_texture, Texture2D)


def test_setters_notify_and_bump_the_revision():
    m = PBRMaterial()
    before = m.revision
    m.set_base_color((0.5, 0.5, 0.5, 1.0))
    m.set_base_color_texture(make_texture(np.zeros((2, 2, 3))))
    assert m.revision >= before + 2


# -- the render contract -------------------------------------------------------------------------------------
def test_resolve_appearance_gives_plain_pbr_material_data():
    tex = make_texture(np.full((2, 2, 3), 200))
    tex.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    m = PBRMaterial(base_color=(1, 0.5, 0, 1), metallic=0.0, roughness=0.5, emissive=(0, 0, 1),
                    alpha_mode="MASK", alpha_cutoff=0.25, double_sided=True, base_color_texture=tex)  # fmt: skip
    data = resolve_appearance(Appearance(pbr_material=m)).pbr_material
    assert isinstance(data, PBRMaterialData)
    assert data.base_color == (1.0, 0.5, 0.0, 1.0) and data.metallic == 0.0 and data.roughness == 0.5
    assert data.emissive == (0.0, 0.0, 1.0) and data.alpha_mode == "MASK" and data.alpha_cutoff == 0.25
    assert data.double_sided is True and data.normal_texture is None
    assert isinstance(data.base_color_texture, TextureData)
    assert data.base_color_texture.wrap_s == Texture.CLAMP_TO_EDGE and data.base_color_texture.source is tex
    assert hash(data) == hash(resolve_appearance(Appearance(pbr_material=m)).pbr_material)
    assert resolve_appearance(Appearance()).pbr_material is None
    incomplete = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 2, 2)
    assert resolve_appearance(Appearance(pbr_material=PBRMaterial(normal_texture=incomplete))).pbr_material.normal_texture is None


def _live_extractor(m):
    universe = SimpleUniverse()
    root = BranchGroup()
    root.addChild(Shape3D(_quad(), Appearance(pbr_material=m)))
    universe.addBranchGraph(root)
    extractor = SceneExtractor(universe)
    extractor.sync()
    return universe, extractor


def test_a_live_change_of_the_material_or_its_texture_restyles_the_shape():
    tex = make_texture(np.zeros((2, 2, 3)))
    tex.setCapability(Texture.ALLOW_IMAGE_WRITE)
    m = PBRMaterial(base_color_texture=tex)
    m.setCapability(PBRMaterial.ALLOW_COMPONENT_WRITE)
    universe, extractor = _live_extractor(m)
    try:
        m.setBaseColor((1.0, 0.0, 0.0, 1.0))
        diff = extractor.sync()
        assert len(diff.restyled) == 1
        assert diff.restyled[0].appearance.pbr_material.base_color == (1.0, 0.0, 0.0, 1.0)
        tex.setImage(0, ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((2, 2, 3), 255, np.uint8)))
        assert len(extractor.sync().restyled) == 1
    finally:
        extractor.close()
        universe.cleanup()


# -- drawn with PBR ------------------------------------------------------------------------------------------
def _quad(front=True):
    """The canvas-filling quad at z = 0 with normals +z and texture coordinates (0..1); ``front``: CCW."""
    q = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.NORMALS | GeometryArray.TEXTURE_COORDINATE_2)
    corners = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    st = [(0, 0), (1, 0), (1, 1), (0, 1)]
    if not front:
        corners, st = corners[::-1], st[::-1]
    q.setCoordinates(0, [v for p in corners for v in p])
    q.setNormals(0, [0, 0, 1 if front else -1] * 4)
    q.setTextureCoordinates(0, 0, [v for p in st for v in p])
    return q


def _lights():
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    sun = DirectionalLight(Color3f(1.5, 1.5, 1.5), Vector3f(0.0, 0.0, -1.0))
    sun.setInfluencingBounds(bounds)
    return [sun]


def _render(*nodes) -> np.ndarray:
    root = BranchGroup()
    for node in nodes:
        root.addChild(node)
    return np.asarray(snapshot(root, size=(SIZE, SIZE))).astype(int)


def _centre(frame) -> np.ndarray:
    return frame[SIZE // 4 : 3 * SIZE // 4, SIZE // 4 : 3 * SIZE // 4].reshape(-1, 3).mean(axis=0)


def _shape(m, front=True):
    return Shape3D(_quad(front), Appearance(pbr_material=m))


gl = pytest.mark.gl


@gl
def test_the_base_colour_factor_sets_the_hue():
    pytest.importorskip("scenegraph.backend")
    red = _centre(_render(_shape(PBRMaterial(base_color=(1, 0, 0, 1), metallic=0.0, roughness=1.0)), *_lights()))
    blue = _centre(_render(_shape(PBRMaterial(base_color=(0, 0, 1, 1), metallic=0.0, roughness=1.0)), *_lights()))
    assert red[0] > 60 and red[0] > 3 * max(red[1], red[2], 1)
    assert blue[2] > 60 and blue[2] > 3 * max(blue[0], blue[1], 1)


@gl
def test_a_base_colour_texture_shows():
    pytest.importorskip("scenegraph.backend")
    pixels = np.zeros((2, 2, 3), np.uint8)
    pixels[0, :] = (0, 255, 0)  # top row green
    pixels[1, :] = (255, 0, 255)  # bottom row magenta
    m = PBRMaterial(metallic=0.0, roughness=1.0, base_color_texture=make_texture(pixels))
    frame = _render(_shape(m), *_lights())
    top, bottom = frame[SIZE // 4, SIZE // 2], frame[3 * SIZE // 4, SIZE // 2]
    assert top[1] > 60 and top[0] < top[1] / 3 and top[2] < top[1] / 3
    assert bottom[0] > 60 and bottom[2] > 60 and bottom[1] < bottom[0] / 3


@gl
def test_alpha_mask_cuts_the_pixels_below_the_cutoff():
    pytest.importorskip("scenegraph.backend")
    pixels = np.full((2, 2, 4), 255, np.uint8)
    pixels[0, :, 3] = 50  # top row: alpha below the cutoff
    pixels[1, :, 3] = 200  # bottom row: above it
    tex = make_texture(pixels)
    m = PBRMaterial(metallic=0.0, roughness=1.0, alpha_mode="MASK", alpha_cutoff=0.5, base_color_texture=tex)
    frame = _render(_shape(m), *_lights())
    top, bottom = frame[SIZE // 4, SIZE // 2], frame[3 * SIZE // 4, SIZE // 2]
    assert top.max() == 0  # cut: the black background
    assert bottom.min() > 60  # kept, drawn opaque
    opaque = _render(_shape(PBRMaterial(metallic=0.0, roughness=1.0, base_color_texture=tex)), *_lights())
    assert opaque[SIZE // 4, SIZE // 2].min() > 60  # OPAQUE ignores alpha


@gl
def test_alpha_blend_blends_over_what_is_behind():
    pytest.importorskip("scenegraph.backend")
    from scenegraph import Transform3D, TransformGroup

    behind = TransformGroup()
    t = Transform3D()
    t.setTranslation(Vector3f(0.0, 0.0, -0.5))
    behind.setTransform(t)
    behind.addChild(_shape(PBRMaterial(base_color=(0, 0, 1, 1), metallic=0.0, roughness=1.0)))
    front = _shape(PBRMaterial(base_color=(1, 0, 0, 0.5), metallic=0.0, roughness=1.0, alpha_mode="BLEND"))
    mixed = _centre(_render(behind, front, *_lights()))
    assert mixed[0] > 40 and mixed[2] > 40  # red over blue, both show
    solid = _shape(PBRMaterial(base_color=(1, 0, 0, 0.5), metallic=0.0, roughness=1.0))  # OPAQUE
    covered = _centre(_render(behind, solid, *_lights()))
    assert covered[0] > 40 and covered[2] < 40 and mixed[2] > covered[2] + 30  # the blue is hidden


@gl
def test_double_sided_shows_back_faces():
    pytest.importorskip("scenegraph.backend")
    single = _render(_shape(PBRMaterial(metallic=0.0, emissive=(1, 1, 1)), front=False))
    double = _render(_shape(PBRMaterial(metallic=0.0, emissive=(1, 1, 1), double_sided=True), front=False))
    assert single.max() == 0  # culled
    assert _centre(double).min() > 200


@gl
def test_emissive_lights_an_unlit_scene():
    pytest.importorskip("scenegraph.backend")
    dark = _render(_shape(PBRMaterial(base_color=(1, 1, 1, 1), metallic=0.0)))
    glowing = _centre(_render(_shape(PBRMaterial(base_color=(1, 1, 1, 1), metallic=0.0, emissive=(1, 0, 0)))))
    assert dark.max() < 5
    assert glowing[0] > 200 and glowing[1] < 5 and glowing[2] < 5


@gl
def test_a_live_set_base_color_changes_the_next_frame():
    pytest.importorskip("scenegraph.backend")
    from scenegraph.testing.snapshot import offscreen_canvas

    m = PBRMaterial(base_color=(1, 0, 0, 1), metallic=0.0, roughness=1.0)
    m.setCapability(PBRMaterial.ALLOW_COMPONENT_WRITE)
    canvas = offscreen_canvas((SIZE, SIZE))
    universe = SimpleUniverse(canvas)
    universe.getViewingPlatform().setNominalViewingTransform()
    root = BranchGroup()
    for node in (_shape(m), *_lights()):
        root.addChild(node)
    universe.addBranchGraph(root)

    def frame():
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return _centre(np.asarray(canvas.getOffScreenBuffer().getImage()).astype(int))

    try:
        first = frame()
        m.setBaseColor((0.0, 1.0, 0.0, 1.0))
        second = frame()
    finally:
        universe.cleanup()
    assert first[0] > 60 and first[0] > 3 * first[1]  # red (plus a little white specular)
    assert second[1] > 60 and second[1] > 3 * second[0]  # green


@gl
def test_ambient_light_reaches_the_pbr_shader():
    pytest.importorskip("scenegraph.backend")
    ambient = AmbientLight(Color3f(1.0, 1.0, 1.0))
    ambient.setInfluencingBounds(BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0))
    lit = _centre(_render(_shape(PBRMaterial(base_color=(1, 1, 1, 1), metallic=0.0)), ambient))
    assert lit.min() > 20
