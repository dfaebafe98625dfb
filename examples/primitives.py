"""Primitives: a sphere, two points, the x and y axes as coloured lines, a colour-interpolated triangle.

Ports the textbook's geometry program (Java3D, in brief)::

    Appearance ap = new Appearance();
    ap.setColoringAttributes(new ColoringAttributes(0.3f, 0.5f, 0.9f, ColoringAttributes.SHADE_GOURAUD));
    TransformGroup tg = new TransformGroup(T(-0.45, 0.45, 0));
    tg.addChild(new Sphere(0.25f, Sphere.GENERATE_NORMALS, 32, ap));

    PointArray points = new PointArray(2, GeometryArray.COORDINATES | GeometryArray.COLOR_3);
    ...                                   // drawn with PointAttributes(6, false)
    LineArray axes = new LineArray(4, GeometryArray.COORDINATES | GeometryArray.COLOR_3);
    axes.setCoordinate(0, new Point3f(-1, 0, 0)); axes.setCoordinate(1, new Point3f(1, 0, 0));   // x: red
    axes.setCoordinate(2, new Point3f(0, -1, 0)); axes.setCoordinate(3, new Point3f(0, 1, 0));   // y: green
    TriangleArray triangle = new TriangleArray(3, GeometryArray.COORDINATES | GeometryArray.COLOR_3);
    ...                                   // red, green and blue corners: Gouraud-interpolated

The sphere has no Material, so it is drawn unlit in its ColoringAttributes colour (a Sphere with
the default lit appearance and no lights would be black, as in Java3D).
"""

from pathlib import Path

from scenegraph import (
    Appearance,
    BranchGroup,
    Color3f,
    ColoringAttributes,
    GeometryArray,
    LineArray,
    LineAttributes,
    Point3f,
    PointArray,
    PointAttributes,
    Primitive,
    Shape3D,
    Sphere,
    Transform3D,
    TransformGroup,
    TriangleArray,
    Vector3d,
    snapshot,
)

RGB = GeometryArray.COORDINATES | GeometryArray.COLOR_3


def sphere() -> TransformGroup:
    ap = Appearance()
    ap.setColoringAttributes(ColoringAttributes(0.3, 0.5, 0.9, ColoringAttributes.SHADE_GOURAUD))
    t = Transform3D()
    t.setTranslation(Vector3d(-0.45, 0.45, 0.0))
    tg = TransformGroup(t)
    tg.addChild(Sphere(0.25, Primitive.GENERATE_NORMALS, 32, ap))
    return tg


def points() -> Shape3D:
    pa = PointArray(2, RGB)
    pa.setCoordinate(0, Point3f(0.45, 0.6, 0.0))
    pa.setCoordinate(1, Point3f(0.7, 0.35, 0.0))
    pa.setColor(0, Color3f(1.0, 1.0, 0.0))
    pa.setColor(1, Color3f(0.0, 1.0, 1.0))
    ap = Appearance()
    ap.setPointAttributes(PointAttributes(6.0, False))
    return Shape3D(pa, ap)


def axes() -> Shape3D:
    la = LineArray(4, RGB)
    la.setCoordinates(0, [Point3f(-1, 0, 0), Point3f(1, 0, 0), Point3f(0, -1, 0), Point3f(0, 1, 0)])
    la.setColors(0, [Color3f(1, 0, 0), Color3f(1, 0, 0), Color3f(0, 1, 0), Color3f(0, 1, 0)])
    ap = Appearance()
    ap.setLineAttributes(LineAttributes(2.0, LineAttributes.PATTERN_SOLID, False))
    return Shape3D(la, ap)


def triangle() -> Shape3D:
    ta = TriangleArray(3, RGB)
    ta.setCoordinates(0, [Point3f(0.1, -0.8, 0), Point3f(0.85, -0.8, 0), Point3f(0.45, -0.15, 0)])
    ta.setColors(0, [Color3f(1, 0, 0), Color3f(0, 1, 0), Color3f(0, 0, 1)])
    return Shape3D(ta)


def build_scene() -> BranchGroup:
    root = BranchGroup()
    for part in (sphere(), points(), axes(), triangle()):
        root.addChild(part)
    root.compile()
    return root


def main(out_dir: str = "out") -> Path:
    path = Path(out_dir) / "primitives.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    snapshot(build_scene(), size=(256, 256)).save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
