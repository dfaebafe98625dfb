"""Multitexturing: every unit of a TextureUnitState array drawn, in unit order (headless EGL).

The canvas-filling quad of ``test_texture_render`` (pixel (r, c) at s = (c + 0.5) / 64,
t = 1 - (r + 0.5) / 64).  Expected colours are computed by hand from 8-bit texels and allowed one
level of rounding.  Units follow Java3D's ``TextureBin``: unit ``i`` is GL texture unit ``i`` (a null
or disabled unit passes the colour on), reads texture coordinate set ``texCoordSetMap[i]``, and a
shape whose last enabled unit is past the GL's limit (``_forward.TEXTURE_UNITS``, at most
GL_MAX_TEXTURE_IMAGE_UNITS) is drawn untextured.
"""

from __future__ import annotations

import numpy as np
import pytest

from scenegraph import Appearance, ColoringAttributes, Shape3D, TexCoordGeneration, TextureAttributes, TextureUnitState
from scenegraph import Vector4f

pytest.importorskip("scenegraph.backend")

from test_texture_render import (  # noqa: E402  (this folder is on sys.path under pytest's prepend mode)
    QUADRANTS, UNIT_ST, attributes, close, make_texture, quad, quadrant, render,
)  # fmt: skip

MODULATE, DECAL, BLEND, REPLACE, COMBINE = (
    TextureAttributes.MODULATE, TextureAttributes.DECAL, TextureAttributes.BLEND,
    TextureAttributes.REPLACE, TextureAttributes.COMBINE,
)  # fmt: skip
T0 = (200, 100, 50)
T1 = (128, 255, 64)
BASE = (1.0, 0.5, 0.75)


def solid(rgb, alpha=None):
    px = (*rgb, alpha) if alpha is not None else rgb
    return make_texture([[px, px], [px, px]])


def multi(*units, base=BASE):
    ap = Appearance()
    ap.setColoringAttributes(ColoringAttributes(*base, ColoringAttributes.SHADE_GOURAUD))
    ap.setTextureUnitState(list(units))
    return ap


def unit(texture, mode=MODULATE, blend=(0, 0, 0, 0), texgen=None):
    return TextureUnitState(texture, attributes(mode, blend), texgen)


def center(image):
    return image[2:-2, 2:-2].reshape(-1, 3)


def expect(image, rgb, tol=1):
    assert close(center(image), np.broadcast_to(np.asarray(rgb, float), center(image).shape), tol), center(image)[0]


def f(rgb):
    return np.asarray(rgb, float) / 255.0


@pytest.mark.gl
def test_two_modulate_units_multiply_base_and_both_texels():
    image = render(Shape3D(quad(), multi(unit(solid(T0)), unit(solid(T1)))))
    expect(image, 255 * np.asarray(BASE) * f(T0) * f(T1))


@pytest.mark.gl
def test_unit_one_modes_over_unit_zero():
    prev = 255 * np.asarray(BASE) * f(T0)  # unit 0 MODULATE
    t1 = f(T1)
    image = render(Shape3D(quad(), multi(unit(solid(T0)), unit(solid(T1), REPLACE))))
    expect(image, T1)
    image = render(Shape3D(quad(), multi(unit(solid(T0)), unit(solid(T1, 64), DECAL))))  # RGBA, At = 64/255
    a = 64 / 255
    expect(image, prev * (1 - a) + 255 * t1 * a)
    cc = (0.25, 0.5, 1.0, 1.0)
    image = render(Shape3D(quad(), multi(unit(solid(T0)), unit(solid(T1), BLEND, cc))))
    expect(image, prev * (1 - t1) + 255 * np.asarray(cc[:3]) * t1)


@pytest.mark.gl
def test_combine_previous_texture_unit_state_is_the_unit_before():
    ta = TextureAttributes()
    ta.setTextureMode(COMBINE)
    ta.setCombineRgbMode(TextureAttributes.COMBINE_ADD)
    ta.setCombineRgbSource(0, TextureAttributes.COMBINE_PREVIOUS_TEXTURE_UNIT_STATE)
    ta.setCombineRgbSource(1, TextureAttributes.COMBINE_TEXTURE_COLOR)
    low = (40, 60, 80)
    image = render(Shape3D(quad(), multi(unit(solid(T0), REPLACE), TextureUnitState(solid(low), ta, None))))
    expect(image, np.minimum(255, np.asarray(T0) + np.asarray(low)))  # unit 0's REPLACE result + texel
    ta.setCombineRgbSource(0, TextureAttributes.COMBINE_OBJECT_COLOR)  # the fragment colour, not unit 0's
    image = render(Shape3D(quad(), multi(unit(solid(T0), REPLACE), TextureUnitState(solid(low), ta, None))))
    expect(image, np.minimum(255, 255 * np.asarray(BASE) + np.asarray(low)))


@pytest.mark.gl
def test_tex_coord_set_map_routes_sets_to_units():
    flipped = ((1, 0), (0, 0), (0, 1), (1, 1))  # s mirrored
    geometry = quad(st=None, sets=[UNIT_ST, flipped], tmap=[1, 0])
    white = solid((255, 255, 255))
    # unit 0 (set 1, mirrored) REPLACE with the quadrants, unit 1 (set 0) MODULATE with white: mirrored
    image = render(Shape3D(geometry, multi(unit(make_texture(QUADRANTS), REPLACE), unit(white))))
    assert (quadrant(image, 0, 0) == (0, 255, 0)).all() and (quadrant(image, 0, 1) == (255, 0, 0)).all()
    # unit 1 reads set 0 (upright) and REPLACEs: upright
    geometry = quad(st=None, sets=[UNIT_ST, flipped], tmap=[1, 0])
    image = render(Shape3D(geometry, multi(unit(white), unit(make_texture(QUADRANTS), REPLACE))))
    assert (quadrant(image, 0, 0) == (255, 0, 0)).all() and (quadrant(image, 1, 1) == (255, 255, 255)).all()


@pytest.mark.gl
def test_tex_coord_generation_on_unit_one():
    gen = TexCoordGeneration(TexCoordGeneration.OBJECT_LINEAR, TexCoordGeneration.TEXTURE_COORDINATE_2,
                             Vector4f(-0.5, 0.0, 0.0, 0.5), Vector4f(0.0, 0.5, 0.0, 0.5))  # s mirrored
    image = render(Shape3D(quad(), multi(unit(solid((255, 255, 255))), unit(make_texture(QUADRANTS), REPLACE, texgen=gen))))
    assert (quadrant(image, 0, 0) == (0, 255, 0)).all() and (quadrant(image, 1, 0) == (255, 255, 255)).all()


@pytest.mark.gl
def test_null_and_disabled_units_pass_the_colour_on():
    off = solid(T0)
    off.setEnable(False)
    image = render(Shape3D(quad(), multi(unit(solid(T0)), None, TextureUnitState(off, None, None), unit(solid(T1)))))
    expect(image, 255 * np.asarray(BASE) * f(T0) * f(T1))


@pytest.mark.gl
def test_four_units_in_order():
    image = render(Shape3D(quad(), multi(unit(solid(T0)), unit(solid(T1)), unit(solid((255, 128, 255))),
                                         unit(solid((64, 64, 64)), DECAL))))  # RGB DECAL: At = 1, replaces
    expect(image, (64, 64, 64))


@pytest.mark.gl
def test_units_past_the_gl_limit_turn_texturing_off():
    from scenegraph.backend._forward import TEXTURE_UNITS

    units = [unit(solid(T0))] + [unit(solid((255, 255, 255))) for _ in range(TEXTURE_UNITS)]
    image = render(Shape3D(quad(), multi(*units)))  # last enabled unit TEXTURE_UNITS: past the limit
    expect(image, 255 * np.asarray(BASE))  # Java3D's TextureBin: no texture at all
    units[-1] = None  # the last enabled unit is now within the limit
    image = render(Shape3D(quad(), multi(*units)))
    expect(image, 255 * np.asarray(BASE) * f(T0))


@pytest.mark.gl
def test_a_frame_with_rasters_still_unbinds_its_units_and_forgets_the_frame():
    """The Raster passes drop the draw loop's GL state cache; the end of the frame must still unbind the
    units above 0 and make the programs forget the frame's appearances (no scene data held on)."""
    from OpenGL import GL

    from scenegraph import ImageComponent, ImageComponent2D, Point3f, Raster
    from scenegraph.backend.offscreen import gl_context

    pixels = np.full((2, 2, 3), 200, np.uint8)
    raster = Raster(Point3f(0.5, 0.5, 0.0), Raster.RASTER_COLOR, 0, 0, 2, 2,
                    ImageComponent2D(ImageComponent.FORMAT_RGB, pixels, False, False), None)
    image = render(Shape3D(quad(), multi(unit(solid(T0)), unit(solid(T1)))), Shape3D(raster))
    assert close(image[40, 10], 255 * np.asarray(BASE) * f(T0) * f(T1))
    with gl_context() as gl:
        programs = gl._renderer.sg_programs._programs.values()
        assert all(p.appearance is None and p.unit is None for p in programs)
        for i in range(1, 8):
            GL.glActiveTexture(GL.GL_TEXTURE0 + i)
            assert GL.glGetIntegerv(GL.GL_TEXTURE_BINDING_2D) == 0, i
        GL.glActiveTexture(GL.GL_TEXTURE0)
