"""Scene-graph nodes and node components (Java3D's ``javax.media.j3d`` core classes)."""

from ..core.scene_graph_object import Enumeration, NodeComponent, SceneGraphObject
from .node import Leaf, Node
from .group import BranchGroup, Group, SharedGroup
from .transform_group import TransformGroup
from .transform_group_array import TransformGroupArray
from .switch import BitSet, OrderedGroup, Switch
from .decal_group import DecalGroup
from ..components.geometry import Geometry
from .leaf import Link, Shape3D, ViewPlatform
from ..components.appearance import (
    Appearance,
    ColoringAttributes,
    LineAttributes,
    Material,
    PointAttributes,
    PolygonAttributes,
    RenderingAttributes,
    TransparencyAttributes,
)
from .bounding_leaf import BoundingLeaf
from .light import AmbientLight, DirectionalLight, Light, PointLight, SpotLight
from .fog import ExponentialFog, Fog, LinearFog
from .background import Background
from ..core.clone import NodeReferenceTable
from ..components.geometry_array import *  # noqa: F401,F403  (GeometryArray and its family)
from ..components.geometry_array import __all__ as _geometry_all

__all__ = [
    "SceneGraphObject", "NodeComponent", "Enumeration", "Node", "Leaf", "Group", "BranchGroup",
    "SharedGroup", "TransformGroup", "TransformGroupArray", "Switch", "OrderedGroup", "BitSet", "Geometry", "Shape3D", "Link",
    "ViewPlatform", "Appearance", "Material", "ColoringAttributes", "TransparencyAttributes",
    "PolygonAttributes", "LineAttributes", "PointAttributes", "RenderingAttributes", *_geometry_all,
]
__all__ += [
    "BoundingLeaf", "Light", "AmbientLight", "DirectionalLight", "PointLight", "SpotLight",
    "Fog", "LinearFog", "ExponentialFog", "Background", "NodeReferenceTable",
]
from ..components.texture import TexCoordGeneration, Texture, Texture2D, TextureAttributes, TextureUnitState  # noqa: E402
from ..components.texture import Texture3D, TextureCubeMap  # noqa: E402

__all__ += ["Texture", "Texture2D", "TextureAttributes", "TexCoordGeneration", "TextureUnitState"]
__all__ += ["Texture3D", "TextureCubeMap"]
from .pick_shapes import *  # noqa: E402,F401,F403  (PickShape and its family)
from .pick_shapes import __all__ as _pick_shapes_all  # noqa: E402
from . import _picking  # noqa: E402,F401  (gives BranchGroup and Locale their pick methods)

__all__ += list(_pick_shapes_all)

from .pick_info import PickInfo  # noqa: E402  (Java3D 1.4 pickAll(mode, flags, shape) and the others)

__all__ += ["PickInfo"]

from .sound import BackgroundSound, Sound  # noqa: E402  (play nothing: sound is out of scope)
from .point_sound import ConeSound, PointSound  # noqa: E402
from ..components.media_container import MediaContainer  # noqa: E402

__all__ += ["Sound", "BackgroundSound", "PointSound", "ConeSound", "MediaContainer"]

from .alternate_appearance import AlternateAppearance  # noqa: E402

__all__ += ["DecalGroup", "AlternateAppearance"]

from .clip import Clip  # noqa: E402

__all__ += ["Clip"]

from .model_clip import ModelClip  # noqa: E402

__all__ += ["ModelClip"]
