"""Layer 2, core: SceneGraphObject and NodeComponent (capability bits, live/compiled rules) and cloneTree.

May import: :mod:`scenegraph.bounds`, :mod:`scenegraph.math` and layer 0.
"""

from .clone import NodeReferenceTable
from .scene_graph_object import Enumeration, NodeComponent, SceneGraphObject

__all__ = ["SceneGraphObject", "NodeComponent", "Enumeration", "NodeReferenceTable"]
