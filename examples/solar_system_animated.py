"""An animated solar system: a glowing sun, textured planets and moons, each motion its own interpolator.

The flagship demo of behaviours, lighting and texturing together.  Every body
is a ``Sphere`` with generated texture coordinates, textured with a picture
made in code (numpy noise and bands, handed to ``TextureLoader`` as an array)
and MODULATE-d with a white Material, so the light shades the texture.  The
sun carries an emissive Material (it glows whatever the light), a PointLight
sits at its centre and an AmbientLight keeps the night sides faintly visible.

Each body hangs from three TransformGroups, the Java3D way of composing
motions::

    orbit (RotationInterpolator, the year)
      -> place (the distance from the parent)
           -> spin (RotationInterpolator, the day) -> Sphere
           -> the moons' orbits, the same way, under the place

which is, in Java3D terms, for one planet::

    TransformGroup orbit = new TransformGroup();
    orbit.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE);
    RotationInterpolator year = new RotationInterpolator(new Alpha(-1, 6000), orbit);
    year.setSchedulingBounds(bounds);
    orbit.addChild(year);
    Transform3D t = new Transform3D();
    t.setTranslation(new Vector3d(1.6, 0.0, 0.0));
    TransformGroup place = new TransformGroup(t);
    orbit.addChild(place);
    TransformGroup spin = new TransformGroup();      // with its own RotationInterpolator
    spin.addChild(new Sphere(0.3f, Primitive.GENERATE_NORMALS | Primitive.GENERATE_TEXTURE_COORDS, 32, ap));
    place.addChild(spin);

The periods differ (inner planets faster, moons faster than their planets),
so the picture never repeats within the few seconds shown.  The whole system
is tilted towards the viewer (rotX) and scaled to fit the nominal view.

As in the other examples the canvas is off-screen and the universe keeps its
default ManualClock: ``render(time_ms)`` draws the frame at a chosen time (the
same time, the same picture).  ``main()`` writes the frame at 1500 ms as a PNG
and an animated GIF of the first 4 seconds at 12 frames a second, 192x192
(``animate``, through ``scenegraph.testing.animate.render_animation``: one
universe, its clock set frame by frame with ``Canvas3D.render(time=...)``).
"""

import math
from pathlib import Path

import numpy as np

from scenegraph import (
    Alpha,
    AmbientLight,
    Appearance,
    Background,
    BoundingSphere,
    BranchGroup,
    Color3f,
    Material,
    Point3d,
    Point3f,
    PointLight,
    Primitive,
    RotationInterpolator,
    Sphere,
    TextureAttributes,
    TextureLoader,
    Transform3D,
    TransformGroup,
    Vector3d,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas
from scenegraph.testing.animate import render_animation

NAME = "solar_system_animated"
TEXTURE_SIZE = (64, 128)  # rows (latitude) x columns (longitude), powers of two
GIF_SECONDS, GIF_FPS, GIF_SIZE = 4.0, 12, (192, 192)  # what ``make demo`` writes: about 3 s of rendering
FRAME_TIME_MS = 1500  # the PNG's moment
DIVISIONS = 32  # of every Sphere: enough to look round at 256 px, few enough for a quick GIF


# -- textures made in code -----------------------------------------------------------------------
def value_noise(shape, cells, seed, octaves=4):
    """Smooth noise in [0, 1] of ``shape`` (rows, cols): bilinear random lattices, wrapping in longitude."""
    rng = np.random.default_rng(seed)
    rows, cols = shape
    total = np.zeros(shape)
    weight = 0.0
    for octave in range(octaves):
        n = cells * 2**octave
        lattice = rng.random((n + 1, n))  # n columns wrap around; n + 1 rows pole to pole
        y = np.linspace(0.0, n, rows)[:, None]
        x = np.linspace(0.0, n, cols, endpoint=False)[None, :]
        y0 = np.minimum(np.floor(y).astype(int), n - 1)
        x0 = np.floor(x).astype(int)
        fy, fx = y - y0, x - x0
        fy, fx = fy * fy * (3 - 2 * fy), fx * fx * (3 - 2 * fx)  # smoothstep: no creases at the lattice
        x1 = (x0 + 1) % n
        top = lattice[y0, x0] * (1 - fx) + lattice[y0, x1] * fx
        bottom = lattice[y0 + 1, x0] * (1 - fx) + lattice[y0 + 1, x1] * fx
        amplitude = 0.5**octave
        total += amplitude * (top * (1 - fy) + bottom * fy)
        weight += amplitude
    return total / weight


def _colours(t, stops):
    """Map ``t`` in [0, 1] through colour stops ``[(t, (r, g, b)), ...]`` to a uint8 (H, W, 3) image."""
    positions = [p for p, _ in stops]
    channels = [np.interp(t, positions, [c[i] for _, c in stops]) for i in range(3)]
    return np.clip(np.stack(channels, axis=-1), 0, 255).astype(np.uint8)


def sun_image():
    """Orange-yellow granulation."""
    noise = value_noise(TEXTURE_SIZE, 8, seed=1)
    return _colours(noise, [(0.2, (230, 90, 10)), (0.5, (255, 170, 30)), (0.8, (255, 240, 150))])


def rocky_image(seed, dark, light):
    """A cratered-looking rocky surface between two colours."""
    noise = value_noise(TEXTURE_SIZE, 6, seed=seed, octaves=5)
    return _colours(noise, [(0.25, dark), (0.75, light)])


def earth_image():
    """Blue oceans, green-brown continents where the noise is high, white polar caps."""
    noise = value_noise(TEXTURE_SIZE, 4, seed=3, octaves=5)
    stops = [(0.0, (10, 30, 120)), (0.5, (30, 90, 200)), (0.52, (60, 140, 50)), (0.8, (140, 120, 60))]
    image = _colours(noise, stops)
    latitude = np.abs(np.linspace(-1.0, 1.0, TEXTURE_SIZE[0]))[:, None]
    caps = np.broadcast_to(latitude > 0.85 - 0.1 * noise, TEXTURE_SIZE)
    image[caps] = (235, 240, 250)
    return image


def banded_image(seed, stops, bands=7.0):
    """A gas giant: latitude bands, wavy with noise."""
    noise = value_noise(TEXTURE_SIZE, 4, seed=seed)
    latitude = np.linspace(0.0, 1.0, TEXTURE_SIZE[0])[:, None]
    t = 0.5 + 0.5 * np.sin(2 * math.pi * bands * latitude + 3.0 * noise)
    return _colours(0.75 * t + 0.25 * noise, stops)


def appearance(image, emissive=None) -> Appearance:
    """A white Material (or an emissive one) MODULATE-d by a texture made from ``image``."""
    ap = Appearance()
    ap.setTexture(TextureLoader(image).getTexture())
    attributes = TextureAttributes()
    attributes.setTextureMode(TextureAttributes.MODULATE)
    ap.setTextureAttributes(attributes)
    material = Material()
    material.setSpecularColor(Color3f(0.15, 0.15, 0.15))
    material.setShininess(20.0)
    if emissive is not None:
        material.setEmissiveColor(emissive)
        material.setDiffuseColor(Color3f(0.0, 0.0, 0.0))
        material.setAmbientColor(Color3f(0.0, 0.0, 0.0))
        material.setSpecularColor(Color3f(0.0, 0.0, 0.0))
    ap.setMaterial(material)
    return ap


# -- the scene ---------------------------------------------------------------------------------------
def turning(period_ms, bounds, start_angle=0.0) -> TransformGroup:
    """A TransformGroup turned about its Y axis once every ``period_ms`` by its own RotationInterpolator."""
    group = TransformGroup()
    group.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    alpha = Alpha(-1, period_ms)
    rotator = RotationInterpolator(alpha, group, Transform3D(), start_angle, start_angle + 2.0 * math.pi)
    rotator.setSchedulingBounds(bounds)
    group.addChild(rotator)
    return group


def body(radius, image, orbit_ms, distance, spin_ms, bounds, start_angle=0.0, emissive=None):
    """orbit (turning) -> place (distance along x) -> spin (turning) -> Sphere; returns (orbit, place)."""
    orbit = turning(orbit_ms, bounds, start_angle)
    t = Transform3D()
    t.setTranslation(Vector3d(distance, 0.0, 0.0))
    place = TransformGroup(t)
    orbit.addChild(place)
    spin = turning(spin_ms, bounds)
    flags = Primitive.GENERATE_NORMALS | Primitive.GENERATE_TEXTURE_COORDS
    spin.addChild(Sphere(radius, flags, DIVISIONS, appearance(image, emissive)))
    place.addChild(spin)
    return orbit, place


JUPITER_BANDS = [(0.0, (150, 100, 70)), (0.5, (220, 190, 150)), (1.0, (245, 235, 215))]


def planets():
    """Each planet as (name, radius, texture, year ms, distance, day ms, start angle, moons);
    each moon as (radius, texture, month ms, distance from its planet, day ms)."""
    grey_moon = rocky_image(12, (90, 90, 95), (200, 200, 205))
    return [
        ("mercury", 0.17, rocky_image(11, (70, 60, 55), (170, 160, 150)), 3000, 1.05, 2500, 0.5, []),
        ("earth", 0.3, earth_image(), 6000, 1.6, 1500, 2.4, [(0.1, grey_moon, 1500, 0.48, 1500)]),
        ("mars", 0.25, rocky_image(13, (110, 35, 15), (220, 110, 60)), 9000, 2.25, 1600, 4.0, []),
        ("jupiter", 0.55, banded_image(14, JUPITER_BANDS), 16000, 3.1, 1000, 5.5, [
            (0.09, rocky_image(15, (150, 130, 40), (240, 220, 120)), 1200, 0.75, 1200),
            (0.1, rocky_image(16, (80, 75, 70), (180, 175, 165)), 2600, 0.95, 2600),
        ]),
    ]


def build_scene() -> BranchGroup:
    """The sun with its light, four planets and three moons, all turning; compiled."""
    obj_root = BranchGroup()
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    background = Background(Color3f(0.0, 0.0, 0.03))
    background.setApplicationBounds(bounds)
    obj_root.addChild(background)

    tilt = Transform3D()
    tilt.rotX(math.pi / 4.0)
    tilt.setScale(0.23)
    system = TransformGroup(tilt)
    obj_root.addChild(system)

    sun = turning(12000, bounds)  # the sun only spins
    flags = Primitive.GENERATE_NORMALS | Primitive.GENERATE_TEXTURE_COORDS
    glow = Color3f(1.0, 0.85, 0.6)
    sun.addChild(Sphere(0.7, flags, DIVISIONS, appearance(sun_image(), emissive=glow)))
    system.addChild(sun)

    sunlight = PointLight(Color3f(1.0, 1.0, 0.95), Point3f(0.0, 0.0, 0.0), Point3f(1.0, 0.0, 0.0))
    sunlight.setInfluencingBounds(bounds)
    system.addChild(sunlight)
    ambient = AmbientLight(Color3f(0.35, 0.35, 0.38))
    ambient.setInfluencingBounds(bounds)
    system.addChild(ambient)

    for _name, radius, texture, year, distance, day, start, moons in planets():
        orbit, place = body(radius, texture, year, distance, day, bounds, start)
        for moon_radius, moon_texture, month, moon_distance, moon_day in moons:
            moon_orbit, _ = body(moon_radius, moon_texture, month, moon_distance, moon_day, bounds)
            place.addChild(moon_orbit)
        system.addChild(orbit)

    obj_root.compile()
    return obj_root


def render(time_ms=FRAME_TIME_MS, size=(256, 256)):
    """The frame at ``time_ms`` (ms on the universe's ManualClock), off-screen (PIL image)."""
    canvas = offscreen_canvas(size)  # Canvas3D(config, True) on the reference 1280x1024 Screen3D
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build_scene())
        universe.get_clock().set_time(time_ms)
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        universe.cleanup()


def animate(path, seconds=GIF_SECONDS, fps=GIF_FPS, size=GIF_SIZE) -> Path:
    """An animated GIF of the first ``seconds`` of the scene, through ``render_animation``."""
    (written,) = render_animation(build_scene(), path, seconds=seconds, fps=fps, size=size)
    return written


def main(out_dir="out", gif=True) -> Path:
    """Write ``<out_dir>/solar_system_animated.png`` and (with ``gif``) ``.gif``, printing where each went."""
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(f"wrote {path.resolve()}  (the frame at {FRAME_TIME_MS} ms)")
    if gif:
        animation = animate(Path(out_dir) / f"{NAME}.gif")
        width, height = GIF_SIZE
        print(f"wrote {animation.resolve()}  ({GIF_SECONDS:g} s at {GIF_FPS} fps, {width}x{height})")
    return path


if __name__ == "__main__":
    main()
