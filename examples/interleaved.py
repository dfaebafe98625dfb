"""Interleaved: a lit, vertex-coloured cube whose vertices are one interleaved, by-reference array.

The Java3D program it ports: Java3D's ``InterleavedTest`` demo, which draws its geometry from a single
``float[]`` of per-vertex records with ``GeometryArray.BY_REFERENCE | GeometryArray.INTERLEAVED``, in
brief::

    TriangleStripArray tetra = new TriangleStripArray(vertexCount,
        GeometryArray.COORDINATES | GeometryArray.NORMALS | GeometryArray.COLOR_3
        | GeometryArray.BY_REFERENCE | GeometryArray.INTERLEAVED, stripCounts);
    tetra.setInterleavedVertices(interleaved);  // per vertex: r, g, b, nx, ny, nz, x, y, z
    Appearance app = new Appearance();
    Material mat = new Material();
    mat.setColorTarget(Material.DIFFUSE);      // the vertex colours replace the diffuse colour
    app.setMaterial(mat);

Here the shape is a cube (six strips of four vertices, one colour a face), turned to show three faces,
lit by a white DirectionalLight and a dim AmbientLight.  Differences from the original: the demo also
draws two texture units and animates the data with ``updateData``; only the vertex data path is
shown here (``examples/multitexture.py`` shows two texture units), and the canvas is off-screen, so
``main()`` writes a PNG.
"""

import math
from pathlib import Path

import numpy as np

from scenegraph import (
    AmbientLight, Appearance, BoundingSphere, BranchGroup, Color3f, DirectionalLight, GeometryArray, Material,
    Point3d, Shape3D, Transform3D, TransformGroup, TriangleStripArray, Vector3f,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "interleaved"

#: The six faces: (normal, colour, the strip's four corners)
_FACES = (
    ((0, 0, 1), (1.0, 0.2, 0.2), ((-1, -1, 1), (1, -1, 1), (-1, 1, 1), (1, 1, 1))),
    ((0, 0, -1), (0.2, 1.0, 0.2), ((1, -1, -1), (-1, -1, -1), (1, 1, -1), (-1, 1, -1))),
    ((1, 0, 0), (0.2, 0.2, 1.0), ((1, -1, 1), (1, -1, -1), (1, 1, 1), (1, 1, -1))),
    ((-1, 0, 0), (1.0, 1.0, 0.2), ((-1, -1, -1), (-1, -1, 1), (-1, 1, -1), (-1, 1, 1))),
    ((0, 1, 0), (1.0, 0.2, 1.0), ((-1, 1, 1), (1, 1, 1), (-1, 1, -1), (1, 1, -1))),
    ((0, -1, 0), (0.2, 1.0, 1.0), ((-1, -1, -1), (1, -1, -1), (-1, -1, 1), (1, -1, 1))),
)


def interleaved_records(half: float = 0.35) -> np.ndarray:
    """The interleaved array: per vertex r, g, b, nx, ny, nz, x, y, z (Java3D's order: colour, normal,
    coordinate), as float32."""
    rows = [(*colour, *normal, *(half * c for c in corner)) for normal, colour, corners in _FACES for corner in corners]
    return np.array(rows, dtype=np.float32).ravel()


def cube_geometry() -> TriangleStripArray:
    fmt = (GeometryArray.COORDINATES | GeometryArray.NORMALS | GeometryArray.COLOR_3
           | GeometryArray.BY_REFERENCE | GeometryArray.INTERLEAVED)
    strips = TriangleStripArray(24, fmt, [4] * 6)
    strips.setInterleavedVertices(interleaved_records())
    return strips


def build_scene() -> BranchGroup:
    """The content branch: a turned TransformGroup holding the interleaved cube, and the lights; compiled."""
    root = BranchGroup()
    turn = Transform3D()
    turn.rotX(math.pi / 6)
    spin = Transform3D()
    spin.rotY(math.pi / 5)
    turn.mul(spin)
    tg = TransformGroup(turn)
    material = Material()
    material.setColorTarget(Material.DIFFUSE)
    appearance = Appearance()
    appearance.setMaterial(material)
    tg.addChild(Shape3D(cube_geometry(), appearance))
    root.addChild(tg)
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    light = DirectionalLight(Color3f(1.0, 1.0, 1.0), Vector3f(0.0, -0.6, -1.0))
    light.setInfluencingBounds(bounds)
    ambient = AmbientLight(Color3f(0.25, 0.25, 0.25))
    ambient.setInfluencingBounds(bounds)
    root.addChild(light)
    root.addChild(ambient)
    root.compile()
    return root


def render(size=(256, 256)):
    """Put the scene in a SimpleUniverse, render one frame off-screen, return it (PIL image)."""
    canvas = offscreen_canvas(size)
    universe = SimpleUniverse(canvas)
    try:
        universe.getViewingPlatform().setNominalViewingTransform()
        universe.addBranchGraph(build_scene())
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        universe.cleanup()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
