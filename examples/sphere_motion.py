"""SphereMotion: a lit Sphere, two coloured point lights, one circling it (the Java3D examples' SphereMotion).

A port of ``org.jdesktop.j3d.examples.sphere_motion.SphereMotion`` (the
Java 3D project's example programs), ``createSceneGraph()`` line by line, in
brief::

    Color3f eColor = new Color3f(0.0f, 0.0f, 0.0f);
    Color3f sColor = new Color3f(1.0f, 1.0f, 1.0f);
    Color3f objColor = new Color3f(0.6f, 0.6f, 0.6f);
    Color3f lColor1 = new Color3f(1.0f, 0.0f, 0.0f);
    Color3f lColor2 = new Color3f(0.0f, 1.0f, 0.0f);
    Color3f alColor = new Color3f(0.2f, 0.2f, 0.2f);
    Color3f bgColor = new Color3f(0.05f, 0.05f, 0.2f);
    BranchGroup objRoot = new BranchGroup();
    TransformGroup objScale = new TransformGroup();          // setScale(0.4)
    BoundingSphere bounds = new BoundingSphere(new Point3d(0.0,0.0,0.0), 100.0);
    Background bg = new Background(bgColor);                  // application bounds: bounds
    Material m = new Material(objColor, eColor, objColor, sColor, 100.0f);
    Sphere sph = new Sphere(1.0f, Sphere.GENERATE_NORMALS, 80, a);
    TransformGroup l1RotTrans, l2RotTrans;                    // ALLOW_TRANSFORM_WRITE
    TransformGroup l1Trans = new TransformGroup(t);           // t.set(new Vector3d(0.0, 0.0, 2.0))
    TransformGroup l2Trans = new TransformGroup(t);           // t.set(new Vector3d(0.5, 0.8, 2.0))
    l1Trans.addChild(new Sphere(0.05f, appL1));               // a small red ball (ColoringAttributes)
    l2Trans.addChild(new Sphere(0.05f, appL2));               // a small green ball
    lgt1 = new PointLight(lColor1, lPoint, atten);            // at (0,0,0) of l1Trans, atten (1, 0, 0)
    lgt2 = new PointLight(lColor2, lPoint, atten);            // (or -dir / -spot: Directional / SpotLights)
    Alpha rotor1Alpha = new Alpha(-1, Alpha.INCREASING_ENABLE, 0, 0, 4000, 0, 0, 0, 0, 0);
    RotationInterpolator rotator1 =
        new RotationInterpolator(rotor1Alpha, l1RotTrans, yAxis, 0.0f, (float) Math.PI*2.0f);
    Alpha rotor2Alpha = new Alpha(-1, Alpha.INCREASING_ENABLE, 0, 0, 1000, 0, 0, 0, 0, 0);
    RotationInterpolator rotator2 =
        new RotationInterpolator(rotor2Alpha, l2RotTrans, yAxis, 0.0f, 0.0f);
    Alpha transAlpha = new Alpha(-1, Alpha.INCREASING_ENABLE | Alpha.DECREASING_ENABLE,
                                 0, 0, 5000, 0, 0, 5000, 0, 0);
    axisOfTranslation.rotY(-Math.PI/2.0);
    PositionInterpolator translator =
        new PositionInterpolator(transAlpha, vpTrans, axisOfTranslation, 2.0f, 3.5f);

The red light circles the sphere once every 4 s, so its highlight sweeps
across the sphere and the light's red ball passes in front of and behind it.
The green light's interpolator turns it from 0 to 0 -- as in the original,
it stays put, lighting the upper right.  The PositionInterpolator moves the
*view* (the ViewPlatform's TransformGroup, along +z: rotY(-π/2) turns the
interpolator's x axis to z) from 2.0 to 3.5 and back every 10 s, so the
sphere shrinks and grows.

Differences from the original: the canvas is off-screen (a 256x256 buffer)
instead of in a 700x700 JFrame, and the universe keeps its default
ManualClock, so ``render(time_ms)`` draws the frame at a chosen time (the
same time gives the same picture on every run).  Java's createSceneGraph
reads ``univ.getViewingPlatform().getViewPlatformTransform()`` from a field;
here ``build_scene(vp_trans)`` takes it as an argument, and without one
(``build_scene()`` alone, as the tests and ``scenegraph snapshot`` call it)
the view translator is left out.  The light type (the original's ``-point``,
``-spot``, ``-dir`` arguments) is ``build_scene``'s ``light_type``.
``main()`` writes the frame at 1000 ms (the red light a quarter turn on, at
the sphere's right) as a PNG.
"""

import math
from pathlib import Path

from scenegraph import (
    Alpha,
    AmbientLight,
    Appearance,
    Background,
    BoundingSphere,
    BranchGroup,
    Color3f,
    ColoringAttributes,
    DirectionalLight,
    Material,
    Point3d,
    Point3f,
    PointLight,
    PositionInterpolator,
    RotationInterpolator,
    Sphere,
    SpotLight,
    Transform3D,
    TransformGroup,
    Vector3d,
    Vector3f,
)
from scenegraph.simple_universe import SimpleUniverse
from scenegraph.snapshot import offscreen_canvas

NAME = "sphere_motion"

# Constants for the type of light to use (the original's -dir, -point, -spot)
DIRECTIONAL_LIGHT = 0
POINT_LIGHT = 1
SPOT_LIGHT = 2


def _lights(light_type, l_color1, l_color2, l_pos1, l_pos2):
    """The two lights of the chosen type, as the original's ``switch (lightType)`` makes them."""
    l_point = Point3f(0.0, 0.0, 0.0)
    atten = Point3f(1.0, 0.0, 0.0)
    l_direct1 = Vector3f(l_pos1)
    l_direct2 = Vector3f(l_pos2)
    l_direct1.negate()
    l_direct2.negate()
    if light_type == DIRECTIONAL_LIGHT:
        return DirectionalLight(l_color1, l_direct1), DirectionalLight(l_color2, l_direct2)
    if light_type == POINT_LIGHT:
        return PointLight(l_color1, l_point, atten), PointLight(l_color2, l_point, atten)
    if light_type == SPOT_LIGHT:
        spread = 25.0 * math.pi / 180.0
        return (
            SpotLight(l_color1, l_point, atten, l_direct1, spread, 10.0),
            SpotLight(l_color2, l_point, atten, l_direct2, spread, 10.0),
        )
    raise ValueError(
        "sphere_motion: light_type must be DIRECTIONAL_LIGHT (0), POINT_LIGHT (1) or SPOT_LIGHT (2), "
        f"got {light_type!r}"
    )


def build_scene(vp_trans=None, light_type=POINT_LIGHT) -> BranchGroup:
    """createSceneGraph(): the sphere, two lights on RotationInterpolators, the view translator; compiled."""
    e_color = Color3f(0.0, 0.0, 0.0)
    s_color = Color3f(1.0, 1.0, 1.0)
    obj_color = Color3f(0.6, 0.6, 0.6)
    l_color1 = Color3f(1.0, 0.0, 0.0)
    l_color2 = Color3f(0.0, 1.0, 0.0)
    al_color = Color3f(0.2, 0.2, 0.2)
    bg_color = Color3f(0.05, 0.05, 0.2)

    # Create the root of the branch graph
    obj_root = BranchGroup()

    # Create a TransformGroup to scale all objects so they appear in the scene.
    obj_scale = TransformGroup()
    t3d = Transform3D()
    t3d.setScale(0.4)
    obj_scale.setTransform(t3d)
    obj_root.addChild(obj_scale)

    # Create a bounds for the background and lights
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)

    # Set up the background
    bg = Background(bg_color)
    bg.setApplicationBounds(bounds)
    obj_scale.addChild(bg)

    # Create a Sphere object, generate one copy of the sphere, and add it into the scene graph.
    m = Material(obj_color, e_color, obj_color, s_color, 100.0)
    a = Appearance()
    m.setLightingEnable(True)
    a.setMaterial(m)
    sph = Sphere(1.0, Sphere.GENERATE_NORMALS, 80, a)
    obj_scale.addChild(sph)

    # The transform group node for each light, writable by its behavior.
    l1_rot_trans = TransformGroup()
    l1_rot_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    obj_scale.addChild(l1_rot_trans)

    l2_rot_trans = TransformGroup()
    l2_rot_trans.setCapability(TransformGroup.ALLOW_TRANSFORM_WRITE)
    obj_scale.addChild(l2_rot_trans)

    # Create transformations for the positional lights
    t = Transform3D()
    l_pos1 = Vector3d(0.0, 0.0, 2.0)
    t.set(l_pos1)
    l1_trans = TransformGroup(t)
    l1_rot_trans.addChild(l1_trans)

    t = Transform3D()
    l_pos2 = Vector3d(0.5, 0.8, 2.0)
    t.set(l_pos2)
    l2_trans = TransformGroup(t)
    l2_rot_trans.addChild(l2_trans)

    # Create Geometry for point lights
    ca_l1 = ColoringAttributes()
    ca_l2 = ColoringAttributes()
    ca_l1.setColor(l_color1)
    ca_l2.setColor(l_color2)
    app_l1 = Appearance()
    app_l2 = Appearance()
    app_l1.setColoringAttributes(ca_l1)
    app_l2.setColoringAttributes(ca_l2)
    l1_trans.addChild(Sphere(0.05, app_l1))
    l2_trans.addChild(Sphere(0.05, app_l2))

    # Create lights
    a_lgt = AmbientLight(al_color)
    lgt1, lgt2 = _lights(light_type, l_color1, l_color2, l_pos1, l_pos2)

    # Set the influencing bounds
    a_lgt.setInfluencingBounds(bounds)
    lgt1.setInfluencingBounds(bounds)
    lgt2.setInfluencingBounds(bounds)

    # Add the lights into the scene graph
    obj_scale.addChild(a_lgt)
    l1_trans.addChild(lgt1)
    l2_trans.addChild(lgt2)

    # The behavior turning the first light about the Y axis, once every 4 s
    y_axis = Transform3D()
    rotor1_alpha = Alpha(-1, Alpha.INCREASING_ENABLE, 0, 0, 4000, 0, 0, 0, 0, 0)
    rotator1 = RotationInterpolator(rotor1_alpha, l1_rot_trans, y_axis, 0.0, math.pi * 2.0)
    rotator1.setSchedulingBounds(bounds)
    l1_rot_trans.addChild(rotator1)

    # The behavior of the second light: from 0 to 0, as in the original
    rotor2_alpha = Alpha(-1, Alpha.INCREASING_ENABLE, 0, 0, 1000, 0, 0, 0, 0, 0)
    rotator2 = RotationInterpolator(rotor2_alpha, l2_rot_trans, y_axis, 0.0, 0.0)
    bounds = BoundingSphere(Point3d(0.0, 0.0, 0.0), 100.0)
    rotator2.setSchedulingBounds(bounds)
    l2_rot_trans.addChild(rotator2)

    # A position interpolator moving the view platform back and forth
    if vp_trans is not None:
        axis_of_translation = Transform3D()
        trans_alpha = Alpha(
            -1, Alpha.INCREASING_ENABLE | Alpha.DECREASING_ENABLE, 0, 0, 5000, 0, 0, 5000, 0, 0
        )
        axis_of_translation.rotY(-math.pi / 2.0)
        translator = PositionInterpolator(trans_alpha, vp_trans, axis_of_translation, 2.0, 3.5)
        translator.setSchedulingBounds(bounds)
        obj_scale.addChild(translator)

    # Let the scene graph perform optimizations on this branch.
    obj_root.compile()
    return obj_root


def render(time_ms=1000, size=(256, 256), light_type=POINT_LIGHT):
    """createUniverse() + the content branch, the frame at ``time_ms`` off-screen (PIL image)."""
    canvas = offscreen_canvas(size)  # Canvas3D(config, True) on the reference 1280x1024 Screen3D
    univ = SimpleUniverse(canvas)
    try:
        univ.getViewingPlatform().setNominalViewingTransform()
        univ.getViewer().getView().setMinimumFrameCycleTime(5)  # ignored by the ManualClock
        vp_trans = univ.getViewingPlatform().getViewPlatformTransform()
        univ.addBranchGraph(build_scene(vp_trans, light_type))
        univ.get_clock().set_time(time_ms)  # the universe's ManualClock: ms since its start
        canvas.renderOffScreenBuffer()
        canvas.waitForOffScreenRendering()
        return canvas.getOffScreenBuffer().getImage()
    finally:
        univ.cleanup()


def main(out_dir="out") -> Path:
    path = Path(out_dir) / f"{NAME}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    render().save(path)
    print(path)
    return path


if __name__ == "__main__":
    main()
