"""`import scenegraph` is pure Python + numpy: no pyrender, OpenGL or pyglet."""

import subprocess
import sys

CHECK = """
import sys
import scenegraph
from scenegraph import (BranchGroup, TransformGroup, Transform3D, Switch, SharedGroup, Link, Shape3D,
    BoundingSphere, BoundingBox, Vector3f, Point3d, Color3f, OrderedGroup, ViewPlatform, Appearance,
    Material, NodeComponent, Geometry, Leaf, Node, Group, SceneGraphObject, VirtualUniverse, Locale,
    MultipleParentException, CapabilityNotSetException, RestrictedAccessException, BadTransformException,
    SceneGraphCycleException, Quat4d, AxisAngle4d, Matrix3d, Matrix4d, TexCoord2f, Color4f, Vector3d,
    Point3f, Quat4f, AxisAngle4f, TriangleArray, QuadArray)
import scenegraph.tree, scenegraph.__main__
heavy = sorted(m for m in sys.modules if m.split('.')[0] in ('pyrender', 'OpenGL', 'pyglet', 'trimesh'))
print(heavy)
"""


def test_import_loads_no_renderer():
    out = subprocess.run([sys.executable, "-c", CHECK], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr
