"""TextureCubeMap drawn as Java3D draws it: OpenGL's cube map looked up by (s, t, r) (headless EGL).

The expected pictures are computed here by hand from OpenGL's equations, not read back from GL:

* the view is the nominal one (eye at z = 1 / tan(pi/8) looking down -z, a 45 degree field of view), so
  pixel (row, col) of an S x S canvas is the eye ray (x tan(pi/8), y tan(pi/8), -1) with
  x = (col + 0.5) * 2 / S - 1 and y = 1 - (row + 0.5) * 2 / S; eye space is world space shifted by that
  distance (no rotation), so the eye-space normal is the object normal;
* texgen NORMAL_MAP gives (s, t, r) = the eye-space normal n, REFLECTION_MAP the reflection
  r = u - 2 (n . u) n of the unit eye vector u (GL 1.3's formulas; the sphere's normal at the ray's hit);
* the cube map picks the face of the major axis and the face coordinates
  s' = (sc / |ma| + 1) / 2, t' = (tc / |ma| + 1) / 2 from GL's table (``GL_FACE`` below), and the
  face image reaches GL as a Texture2D image does: with yUp false its top row is t' = 1.

Texture coordinates are computed per vertex and interpolated, so pixels whose direction lies close to
a face edge or a texel edge (within a margin) are not checked; every other one must match exactly
(NEAREST filtering of 8-bit solid colours), and each test checks that enough pixels were checked.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegraph import (
    Appearance,
    ColoringAttributes,
    GeometryArray,
    ImageComponent,
    ImageComponent2D,
    PolygonAttributes,
    QuadArray,
    Shape3D,
    Sphere,
    TexCoordGeneration,
    Texture,
    Texture2D,
    Texture3D,
    TextureAttributes,
    TextureCubeMap,
    TextureUnitState,
    Transform3D,
)
from scenegraph import ImageComponent3D

pytest.importorskip("scenegraph.backend")

from test_texture_render import Live, render  # noqa: E402  (this folder is on sys.path under pytest's prepend mode)

pytestmark = pytest.mark.gl

SIZE = 64
TAN = math.tan(math.pi / 8)
EYE_Z = 1.0 / TAN  # the nominal viewing distance
FACE_COLORS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255)]
NORMAL_MAP, REFLECTION_MAP = TexCoordGeneration.NORMAL_MAP, TexCoordGeneration.REFLECTION_MAP
COORD_3 = TexCoordGeneration.TEXTURE_COORDINATE_3

# major axis -> (sc, tc) as functions of the direction (rx, ry, rz): OpenGL 1.3, table 3.19
GL_FACE = {
    0: lambda d: (-d[2], -d[1]),  # POSITIVE_X
    1: lambda d: (d[2], -d[1]),   # NEGATIVE_X
    2: lambda d: (d[0], d[2]),    # POSITIVE_Y
    3: lambda d: (d[0], -d[2]),   # NEGATIVE_Y
    4: lambda d: (d[0], -d[1]),   # POSITIVE_Z
    5: lambda d: (-d[0], -d[1]),  # NEGATIVE_Z
}


# -- the cube map and OpenGL's lookup, by hand ---------------------------------------------------------------
def cube_map(faces, y_up=False, mode=Texture.BASE_LEVEL, caps=()):
    """A TextureCubeMap whose face f is ``faces[f]`` ((n, n, 3) uint8, top row first), NEAREST filtered."""
    n = np.asarray(faces[0]).shape[0]
    cube = TextureCubeMap(mode, Texture.RGB, n)
    for f, pixels in enumerate(faces):
        image = ImageComponent2D(ImageComponent.FORMAT_RGB, np.asarray(pixels, np.uint8), False, y_up)
        for cap in caps:
            image.setCapability(cap)
        cube.setImage(0, f, image)
    cube.setMinFilter(Texture.BASE_LEVEL_POINT)
    cube.setMagFilter(Texture.BASE_LEVEL_POINT)
    return cube


def solid_faces(n=4, colors=FACE_COLORS):
    return [np.full((n, n, 3), c, np.uint8) for c in colors]


def lookup(direction, margin=0.06):
    """``(face, s', t')`` of a direction by GL's rules, or None within ``margin`` of a face edge."""
    d = np.asarray(direction, float)
    a = np.abs(d)
    axis = int(np.argmax(a))
    second = np.sort(a)[-2]
    if a[axis] - second < margin * a[axis]:
        return None
    face = 2 * axis + (0 if d[axis] > 0 else 1)
    sc, tc = GL_FACE[face](d)
    return face, (sc / a[axis] + 1) / 2, (tc / a[axis] + 1) / 2


def texel(faces, face, s, t, y_up, margin=0.1):
    """The colour GL's NEAREST lookup gives at (s', t') of ``faces[face]``, or None within ``margin``
    texels of an edge between two texels."""
    image = np.asarray(faces[face])
    n = image.shape[0]
    for v in (s * n, t * n):
        k = round(v)
        if 0 < k < n and abs(v - k) < margin:
            return None
    i, j = min(int(s * n), n - 1), min(int(t * n), n - 1)  # j: GL row, from t' = 0
    row = j if y_up else n - 1 - j  # the image is stored top row first
    return image[row, i]


def pixel_rays(size=SIZE):
    """Per pixel (row, col): the unit eye ray (eye space)."""
    c = (np.arange(size) + 0.5) * 2 / size - 1
    x, y = np.meshgrid(c, -c)
    d = np.stack([x * TAN, y * TAN, -np.ones_like(x)], -1)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def sphere_directions(radius, mode, size=SIZE, facing=0.35):
    """Per pixel the texgen direction on a sphere of ``radius`` at the origin (NORMAL_MAP: n,
    REFLECTION_MAP: r), None off the sphere and near its silhouette (n . -u < ``facing``)."""
    rays = pixel_rays(size)
    center = np.array([0.0, 0.0, -EYE_Z])
    out = np.full(rays.shape[:2], None, object)
    for (row, col), u in np.ndenumerate(rays[..., 0]):
        u = rays[row, col]
        b = u @ center
        disc = b * b - (center @ center - radius * radius)
        if disc <= 0:
            continue
        hit = u * (b - math.sqrt(disc))
        n = (hit - center) / radius
        if -(n @ u) < facing:
            continue
        out[row, col] = n if mode == NORMAL_MAP else u - 2 * (n @ u) * n
    return out


def check(image, directions, faces, y_up=False, transform=None, minimum=500, scale=None):
    """Every pixel with a direction (not near an edge) has the texel GL's cube map lookup selects."""
    checked = 0
    for (row, col), d in np.ndenumerate(directions):
        if d is None:
            continue
        if transform is not None:
            d = transform @ d
        found = lookup(d)
        if found is None:
            continue
        expected = texel(faces, *found, y_up)
        if expected is None:
            continue
        expected = np.asarray(expected, float) if scale is None else np.asarray(expected, float) * scale
        assert np.abs(image[row, col] - expected).max() <= 1, (row, col, d, found, image[row, col], expected)
        checked += 1
    assert checked >= minimum, checked


def textured_sphere(cube, mode, radius=0.8, attributes=None, coloring=None):
    ap = Appearance()
    ap.setTexture(cube)
    ap.setTexCoordGeneration(TexCoordGeneration(mode, COORD_3))
    if attributes is not None:
        ap.setTextureAttributes(attributes)
    if coloring is not None:
        ap.setColoringAttributes(ColoringAttributes(*coloring, ColoringAttributes.SHADE_GOURAUD))
    return Sphere(radius, Sphere.GENERATE_NORMALS, 80, ap)


# -- solid faces on a sphere: the face of the major axis -----------------------------------------------------
@pytest.mark.parametrize("mode", [NORMAL_MAP, REFLECTION_MAP], ids=["normal_map", "reflection_map"])
def test_sphere_shows_the_face_of_the_major_axis(mode):
    faces = solid_faces()
    image = render(textured_sphere(cube_map(faces), mode))
    directions = sphere_directions(0.8, mode)
    check(image, directions, faces)
    seen = {tuple(c) for c in image.reshape(-1, 3)}
    # NORMAL_MAP sees the front half (no NEGATIVE_Z); REFLECTION_MAP all six faces
    wanted = FACE_COLORS if mode == REFLECTION_MAP else FACE_COLORS[:5]
    assert all(c in seen for c in wanted), seen


def test_reflection_map_of_a_small_sphere_off_centre():
    """Off the view axis the reflection vectors differ from the centred sphere's: still GL's."""
    from scenegraph import TransformGroup, Vector3d

    faces = solid_faces()
    tg = TransformGroup(Transform3D())
    t = Transform3D()
    t.setTranslation(Vector3d(0.35, -0.3, 0.0))
    tg.setTransform(t)
    tg.addChild(textured_sphere(cube_map(faces), REFLECTION_MAP, radius=0.5))
    image = render(tg)
    rays = pixel_rays()
    center = np.array([0.35, -0.3, -EYE_Z])
    directions = np.full(rays.shape[:2], None, object)
    for (row, col), _ in np.ndenumerate(rays[..., 0]):
        u = rays[row, col]
        b = u @ center
        disc = b * b - (center @ center - 0.25)
        if disc > 0:
            n = (u * (b - math.sqrt(disc)) - center) / 0.5
            if -(n @ u) > 0.35:
                directions[row, col] = u - 2 * (n @ u) * n
    check(image, directions, faces, minimum=300)


def test_the_texture_transform_turns_the_direction():
    """TextureAttributes' texture transform multiplies (s, t, r, q), as for a Texture2D: rotY(90 deg)."""
    faces = solid_faces()
    rot = Transform3D()
    rot.rotY(math.pi / 2)
    ta = TextureAttributes()
    ta.setTextureTransform(rot)
    image = render(textured_sphere(cube_map(faces), NORMAL_MAP, attributes=ta))
    matrix = np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]], float)  # rotY(pi/2)
    check(image, sphere_directions(0.8, NORMAL_MAP), faces, transform=matrix)
    # the front of the sphere now shows POSITIVE_X (the normal (0, 0, 1) turned to (1, 0, 0))
    assert tuple(image[SIZE // 2, SIZE // 2]) == FACE_COLORS[TextureCubeMap.POSITIVE_X]


@pytest.mark.parametrize("mode, expected", [
    (TextureAttributes.MODULATE, lambda c, base: c * base),
    (TextureAttributes.REPLACE, lambda c, base: c),
    (TextureAttributes.DECAL, lambda c, base: c),  # RGB: At = 1
    (TextureAttributes.BLEND, lambda c, base: base * 255 * (1 - c / 255) + np.array([0, 0, 0]) * c),
], ids=["modulate", "replace", "decal", "blend"])
def test_texture_modes_apply_as_for_a_texture2d(mode, expected):
    faces = solid_faces(colors=[(200, 100, 50), (20, 40, 60), (255, 128, 0), (90, 90, 90), (128, 64, 32),
                                (10, 200, 100)])
    base = np.array([0.5, 1.0, 0.25])
    ta = TextureAttributes()
    ta.setTextureMode(mode)
    image = render(textured_sphere(cube_map(faces), NORMAL_MAP, attributes=ta, coloring=base))
    directions = sphere_directions(0.8, NORMAL_MAP)
    checked = 0
    for (row, col), d in np.ndenumerate(directions):
        found = None if d is None else lookup(d)
        if found is None:
            continue
        want = expected(np.asarray(faces[found[0]][0, 0], float), base)
        assert np.abs(image[row, col] - want).max() <= 1.01, (mode, image[row, col], want)
        checked += 1
    assert checked > 500


# -- face orientation: GL's (sc, tc) table and Java3D's yUp ------------------------------------------------
def quadrant_faces():
    """Face f is 2x2 texels of four colours of its own (top row first)."""
    return [np.array([[(40 * f + 20, 60, 60), (40 * f + 20, 60, 180)],
                      [(40 * f + 20, 180, 60), (40 * f + 20, 180, 180)]], np.uint8) for f in range(6)]


def normal_quad(a, b, c):
    """The canvas-filling quad whose corner normals are (+-a, +-b, c): unit vectors, so the interpolated
    normal at (x, y) is exactly (a x, b y, c) (affine over the quad, whichever diagonal splits it)."""
    q = QuadArray(4, GeometryArray.COORDINATES | GeometryArray.NORMALS)
    corners = ((-1, -1), (1, -1), (1, 1), (-1, 1))
    q.setCoordinates(0, [v for x, y in corners for v in (x, y, 0.0)])
    q.setNormals(0, [v for x, y in corners for v in (a * x, b * y, c)])
    return q


@pytest.mark.parametrize("y_up", [False, True], ids=["y_down", "y_up"])
@pytest.mark.parametrize("c", [0.55, -0.55], ids=["front", "back"])
def test_face_orientation_follows_gls_table(y_up, c):
    a = b = math.sqrt((1 - c * c) / 2)
    faces = quadrant_faces()
    ap = Appearance()
    ap.setTexture(cube_map(faces, y_up))
    ap.setTexCoordGeneration(TexCoordGeneration(NORMAL_MAP, COORD_3))
    ap.setPolygonAttributes(PolygonAttributes(PolygonAttributes.POLYGON_FILL, PolygonAttributes.CULL_NONE, 0))
    image = render(Shape3D(normal_quad(a, b, c), ap))
    coords = (np.arange(SIZE) + 0.5) * 2 / SIZE - 1
    directions = np.full((SIZE, SIZE), None, object)
    for row in range(SIZE):
        for col in range(SIZE):
            directions[row, col] = np.array([a * coords[col], -b * coords[row], c])
    check(image, directions, faces, y_up, minimum=2500)
    # the four texels of the face in front (POSITIVE_Z, or NEGATIVE_Z for normals facing away) and the
    # two of each side face next to it
    assert len({tuple(p) for p in image.reshape(-1, 3)}) == 4 + 4 * 2


# -- the rest of a Texture: multitexture units, mipmaps, boundary, live updates ------------------------------
def solid_texture2d(rgb):
    t = Texture2D(Texture.BASE_LEVEL, Texture.RGB, 1, 1)
    t.setImage(0, ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((1, 1, 3), rgb, np.uint8)))
    return t


def unit(texture, mode, texgen=None):
    ta = TextureAttributes()
    ta.setTextureMode(mode)
    return TextureUnitState(texture, ta, texgen)


def test_cube_map_on_a_texture_unit_above_0():
    """Units [2D, cube map]: the cube map's own samplerCube on unit 1, MODULATEd onto unit 0's colour."""
    faces = solid_faces()
    gray = (128, 255, 64)
    ap = Appearance()
    ap.setTextureUnitState([unit(solid_texture2d(gray), TextureAttributes.REPLACE),
                            unit(cube_map(faces), TextureAttributes.MODULATE, TexCoordGeneration(NORMAL_MAP, COORD_3))])
    image = render(Sphere(0.8, Sphere.GENERATE_NORMALS | Sphere.GENERATE_TEXTURE_COORDS, 80, ap))
    check(image, sphere_directions(0.8, NORMAL_MAP), faces, scale=np.asarray(gray) / 255.0)


def test_cube_map_and_texture3d_units_together():
    """Units [cube map, Texture3D]: two sampler types of their own, each on its unit; the 3D unit
    MODULATEs the cube map's colour (its slice from the geometry's r, here r = 0: slice 0)."""
    faces = solid_faces()
    vol = Texture3D(Texture.BASE_LEVEL, Texture.RGB, 1, 1, 2)
    vol.setImage(0, ImageComponent3D(ImageComponent.FORMAT_RGB, [np.full((1, 1, 3), (128, 128, 255), np.uint8),
                                                                np.full((1, 1, 3), (0, 0, 0), np.uint8)]))
    vol.setMinFilter(Texture.BASE_LEVEL_POINT)
    vol.setMagFilter(Texture.BASE_LEVEL_POINT)
    vol.setBoundaryModeR(Texture.CLAMP_TO_EDGE)
    ap = Appearance()
    ap.setTextureUnitState([unit(cube_map(faces), TextureAttributes.REPLACE, TexCoordGeneration(NORMAL_MAP, COORD_3)),
                            unit(vol, TextureAttributes.MODULATE)])
    image = render(Sphere(0.8, Sphere.GENERATE_NORMALS | Sphere.GENERATE_TEXTURE_COORDS, 80, ap))
    check(image, sphere_directions(0.8, NORMAL_MAP), faces, scale=np.array([128, 128, 255]) / 255.0)


def test_mipmap_levels_and_lod_range():
    """A MULTI_LEVEL_MIPMAP cube map drawn from level 1 only (base = maximum level = 1): level 1's faces."""
    cube = TextureCubeMap(Texture.MULTI_LEVEL_MIPMAP, Texture.RGB, 4)
    for f in range(6):
        for level, n in enumerate((4, 2, 1)):
            color = FACE_COLORS[f] if level == 1 else (30, 30, 30)
            cube.setImage(level, f, ImageComponent2D(ImageComponent.FORMAT_RGB, np.full((n, n, 3), color, np.uint8)))
    cube.setMinFilter(Texture.MULTI_LEVEL_POINT)
    cube.setMagFilter(Texture.BASE_LEVEL_POINT)
    cube.setMaximumLevel(1)
    cube.setBaseLevel(1)
    image = render(textured_sphere(cube, NORMAL_MAP))
    check(image, sphere_directions(0.8, NORMAL_MAP), solid_faces())


def test_generated_mipmaps_and_linear_filters():
    """BASE_LEVEL with a multi-level min filter: GL generates the cube map's mipmaps (solid faces stay solid)."""
    cube = cube_map(solid_faces(8))
    cube.setMinFilter(Texture.MULTI_LEVEL_LINEAR)
    cube.setMagFilter(Texture.BASE_LEVEL_LINEAR)
    cube.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    cube.setBoundaryModeT(Texture.CLAMP_TO_EDGE)
    image = render(textured_sphere(cube, NORMAL_MAP))
    check(image, sphere_directions(0.8, NORMAL_MAP), solid_faces(), minimum=300)


def test_boundary_texels_are_not_drawn():
    """Boundary width 1: each face image is 6x6 with a white frame, the texture the 4x4 inside."""
    cube = TextureCubeMap(Texture.BASE_LEVEL, Texture.RGB, 4, 1)
    for f, color in enumerate(FACE_COLORS):
        pixels = np.full((6, 6, 3), 255, np.uint8)
        pixels[1:-1, 1:-1] = color
        cube.setImage(0, f, ImageComponent2D(ImageComponent.FORMAT_RGB, pixels))
    cube.setBoundaryModeS(Texture.CLAMP_TO_EDGE)
    cube.setBoundaryModeT(Texture.CLAMP_TO_EDGE)
    image = render(textured_sphere(cube, NORMAL_MAP))
    assert (255, 255, 255) not in {tuple(p) for p in image.reshape(-1, 3)}
    check(image, sphere_directions(0.8, NORMAL_MAP), solid_faces())


def test_an_incomplete_cube_map_is_not_drawn():
    """A face without an image: Java3D turns texturing off (the sphere is drawn in its plain colour)."""
    cube = cube_map(solid_faces())
    cube.setImage(0, TextureCubeMap.NEGATIVE_Z, None)
    image = render(textured_sphere(cube, NORMAL_MAP))
    assert tuple(image[SIZE // 2, SIZE // 2]) == (255, 255, 255)


def test_a_live_face_image_change_is_drawn():
    faces = solid_faces()
    cube = cube_map(faces, caps=(ImageComponent.ALLOW_IMAGE_WRITE,))
    live = Live(textured_sphere(cube, NORMAL_MAP))
    assert tuple(live.frame()[SIZE // 2, SIZE // 2]) == FACE_COLORS[TextureCubeMap.POSITIVE_Z]
    cube.getImage(0, TextureCubeMap.POSITIVE_Z).set(np.full((4, 4, 3), (10, 20, 30), np.uint8))
    assert tuple(live.frame()[SIZE // 2, SIZE // 2]) == (10, 20, 30)
