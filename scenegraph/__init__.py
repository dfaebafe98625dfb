"""scenegraph: Java3D's scene graph in Python.

Java3D programs port line by line (``new TransformGroup(t)`` becomes
``TransformGroup(t)``, ``tg.setTransform(t)`` stays), and every Java3D name has
a snake_case twin (``tg.set_transform(t)``, ``tg.transform = t``).

Importing this package loads only numpy: the renderer (pyrender, OpenGL,
pyglet) is imported lazily by the backend when something is drawn.
"""

from .math import vecmath
from .bounds._bounds import BoundingBox, BoundingPolytope, BoundingSphere, Bounds
from .exceptions import *  # noqa: F401,F403
from .exceptions import __all__ as _exceptions_all
from .nodes import *  # noqa: F401,F403
from .nodes import __all__ as _nodes_all
from .math.hi_res_coord import HiResCoord
from .math.transform3d import Transform3D
from .nodes.universe import Locale, VirtualUniverse
from .nodes.scene_graph_path import SceneGraphPath
from .view.physical import PhysicalBody, PhysicalEnvironment, Screen3D
from .view.view import View
from .components.image_component import ImageComponent, ImageComponent2D, ImageComponent3D
from .view.canvas import Canvas3D, GraphicsConfigTemplate3D, GraphicsConfiguration
from .utils.universe import MultiTransformGroup, SimpleUniverse, Viewer, ViewingPlatform
from .utils.geometry import Box, ColorCube, Cone, Cylinder, Primitive, Sphere
from .testing.snapshot import snapshot
from .math.vecmath import *  # noqa: F401,F403
from .math.vecmath import __all__ as _vecmath_all

__version__ = "0.1.0"

__all__ = [
    "Transform3D", "HiResCoord", "Bounds", "BoundingSphere", "BoundingBox", "BoundingPolytope",
    "VirtualUniverse", "Locale", "SceneGraphPath", "vecmath",
    "View", "PhysicalBody", "PhysicalEnvironment", "Screen3D", "ImageComponent", "ImageComponent2D",
    "ImageComponent3D",
    "Canvas3D", "GraphicsConfiguration", "GraphicsConfigTemplate3D",
    "SimpleUniverse", "ViewingPlatform", "Viewer", "MultiTransformGroup",
    *_exceptions_all, *_nodes_all, *_vecmath_all,
]
__all__ += ["ColorCube", "snapshot"]
from .utils.geometry import GeometryInfo, NormalGenerator, Stripifier, StripifierStats, Triangulator  # noqa: E402

__all__ += ["GeometryInfo", "NormalGenerator", "Stripifier", "StripifierStats", "Triangulator"]
__all__ += ["Primitive", "Box", "Cone", "Cylinder", "Sphere"]
from .utils.image.texture_loader import ImageException, TextureLoader  # noqa: E402

__all__ += ["TextureLoader", "ImageException"]

from .behaviors.awt import AWTEvent, InputEvent, KeyEvent, MouseEvent, MouseWheelEvent, WakeupOnAWTEvent  # noqa: E402
from .behaviors.behavior import Behavior  # noqa: E402
from .behaviors.clock import Clock, ManualClock, RealTimeClock  # noqa: E402
from .behaviors.regions import (  # noqa: E402
    WakeupOnCollisionEntry, WakeupOnCollisionExit, WakeupOnCollisionMovement,
    WakeupOnViewPlatformEntry, WakeupOnViewPlatformExit,
)
from .behaviors.wakeup import (  # noqa: E402
    WakeupAnd, WakeupAndOfOrs, WakeupCondition, WakeupCriterion, WakeupOnActivation, WakeupOnBehaviorPost,
    WakeupOnDeactivation, WakeupOnElapsedFrames, WakeupOnElapsedTime, WakeupOnTransformChange, WakeupOr,
    WakeupOrOfAnds,
)

__all__ += ["InputEvent", "KeyEvent", "MouseEvent", "MouseWheelEvent"]
__all__ += [
    "AWTEvent", "Behavior", "Clock", "ManualClock", "RealTimeClock", "WakeupAnd", "WakeupAndOfOrs",
    "WakeupCondition", "WakeupCriterion", "WakeupOnAWTEvent", "WakeupOnActivation", "WakeupOnBehaviorPost",
    "WakeupOnCollisionEntry", "WakeupOnCollisionExit", "WakeupOnCollisionMovement", "WakeupOnDeactivation",
    "WakeupOnElapsedFrames", "WakeupOnElapsedTime", "WakeupOnTransformChange", "WakeupOnViewPlatformEntry",
    "WakeupOnViewPlatformExit", "WakeupOr", "WakeupOrOfAnds",
]

from .behaviors.alpha import Alpha  # noqa: E402
from .behaviors.interpolators import (  # noqa: E402
    Interpolator, PositionInterpolator, RotationInterpolator, ScaleInterpolator, TransformInterpolator,
)
from .behaviors.path_interpolators import (  # noqa: E402
    PathInterpolator, PositionPathInterpolator, RotationPathInterpolator,
)
from .behaviors.rot_pos_path_interpolators import RotPosPathInterpolator, RotPosScalePathInterpolator  # noqa: E402
from .behaviors.value_interpolators import (  # noqa: E402
    ColorInterpolator, SwitchValueInterpolator, TransparencyInterpolator,
)

__all__ += [
    "Alpha", "ColorInterpolator", "Interpolator", "PathInterpolator", "PositionInterpolator",
    "PositionPathInterpolator", "RotPosPathInterpolator", "RotPosScalePathInterpolator", "RotationInterpolator",
    "RotationPathInterpolator", "ScaleInterpolator", "SwitchValueInterpolator", "TransformInterpolator",
    "TransparencyInterpolator",
]

from .behaviors.billboard import Billboard  # noqa: E402
from .behaviors.lod import LOD, DistanceLOD  # noqa: E402

__all__ += ["Billboard", "DistanceLOD", "LOD"]

from .utils.behaviors.interpolators import (  # noqa: E402
    CubicSplineCurve, CubicSplineSegment, KBCubicSplineCurve, KBCubicSplineSegment, KBKeyFrame,
    KBRotPosScaleSplinePathInterpolator, KBSplinePathInterpolator, RotPosScaleTCBSplinePathInterpolator,
    TCBKeyFrame, TCBSplinePathInterpolator,
)

__all__ += [
    "CubicSplineCurve", "CubicSplineSegment", "KBCubicSplineCurve", "KBCubicSplineSegment", "KBKeyFrame",
    "KBRotPosScaleSplinePathInterpolator", "KBSplinePathInterpolator", "RotPosScaleTCBSplinePathInterpolator",
    "TCBKeyFrame", "TCBSplinePathInterpolator",
]

from .utils.behaviors.mouse import (  # noqa: E402
    MouseBehavior, MouseBehaviorCallback, MouseRotate, MouseTranslate, MouseWheelZoom, MouseZoom,
)
from .utils.behaviors.vp import OrbitBehavior, ViewPlatformAWTBehavior, ViewPlatformBehavior  # noqa: E402

__all__ += [
    "MouseBehavior", "MouseBehaviorCallback", "MouseRotate", "MouseTranslate", "MouseWheelZoom", "MouseZoom",
    "OrbitBehavior", "ViewPlatformAWTBehavior", "ViewPlatformBehavior",
]

from .utils.viewer import show  # noqa: E402  (not a Java3D function)

__all__ += ["show"]

from .components.appearance.pbr_material import PBRMaterial  # noqa: E402  (not a Java3D class)

__all__ += ["PBRMaterial"]

from .loaders import (  # noqa: E402
    GltfLoader, IncorrectFormatException, Loader, LoaderBase, LoaderWarning, MeshFileLoader, ObjectFile,
    ParsingErrorException, Scene, SceneBase, load,
)

__all__ += [
    "load", "Loader", "LoaderBase", "Scene", "SceneBase", "IncorrectFormatException", "ParsingErrorException",
    "ObjectFile", "GltfLoader", "MeshFileLoader", "LoaderWarning",
]

from .utils.picking import PickCanvas, PickIntersection, PickResult, PickTool  # noqa: E402

__all__ += ["PickTool", "PickCanvas", "PickResult", "PickIntersection"]

from .nodes.pick_info import PickInfo  # noqa: E402,F811  (Java3D 1.4 picking; listed by nodes.__all__)

if "PickInfo" not in __all__:
    __all__ += ["PickInfo"]

from .nodes.oriented_shape3d import OrientedShape3D  # noqa: E402

__all__ += ["OrientedShape3D"]

from .utils.geometry import Font, Text2D  # noqa: E402
from .utils.universe import PlatformGeometry, ViewerAvatar  # noqa: E402
from .utils.audio import AudioDevice, SilentAudioDevice  # noqa: E402
from .components.j3d_buffer import J3DBuffer  # noqa: E402
from .exceptions import SoundException  # noqa: E402

__all__ += ["Font", "Text2D", "PlatformGeometry", "ViewerAvatar", "AudioDevice", "SilentAudioDevice", "J3DBuffer"]
__all__ += [name for name in ("SoundException", "Clip", "AlternateAppearance", "DecalGroup") if name not in __all__]

from .components.text3d import Text3D  # noqa: E402
from .components.font3d import Font3D  # noqa: E402
from .components.font_extrusion import FontExtrusion  # noqa: E402
from .components.appearance import (  # noqa: E402
    GLSLShaderProgram, Shader, ShaderAppearance, ShaderAttribute, ShaderAttributeArray, ShaderAttributeBinding,
    ShaderAttributeObject, ShaderAttributeSet, ShaderAttributeValue, ShaderError, ShaderErrorListener, ShaderProgram,
    SourceCodeShader,
)

__all__ += [
    "Text3D", "Font3D", "FontExtrusion", "Shader", "SourceCodeShader", "ShaderProgram", "GLSLShaderProgram",
    "ShaderAttribute", "ShaderAttributeObject", "ShaderAttributeValue", "ShaderAttributeArray",
    "ShaderAttributeBinding", "ShaderAttributeSet", "ShaderAppearance", "ShaderError", "ShaderErrorListener",
]

from .utils.behaviors.keyboard import KeyNavigator, KeyNavigatorBehavior  # noqa: E402

__all__ += ["KeyNavigator", "KeyNavigatorBehavior"]

from .components.raster import Raster  # noqa: E402
from .components.depth_component import (  # noqa: E402
    DepthComponent, DepthComponentFloat, DepthComponentInt, DepthComponentNative,
)

__all__ += ["Raster", "DepthComponent", "DepthComponentFloat", "DepthComponentInt", "DepthComponentNative"]

from . import _notebook  # noqa: E402  (Jupyter display: a Python extra)

for _shown in (Node, VirtualUniverse):
    _shown._repr_png_ = _notebook.repr_png
Node._repr_html_ = _notebook.repr_html
del _shown

from . import _compat  # noqa: E402  (the flat layout's module paths, see docs/architecture.md)

_compat.install()
