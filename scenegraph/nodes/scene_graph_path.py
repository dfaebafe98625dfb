"""SceneGraphPath: Java3D's path from a Locale to one instance of a node.

A node under a SharedGroup appears once per Link that reaches it, so "the
node" alone does not say where it is; a SceneGraphPath does: a Locale, the
terminal node, and the interior nodes on the way - at least every Link, in
order from the Locale (index 0) to the node.  Other interior nodes may be
listed too.  ``node.get_local_to_vworld(path, t)`` gives the node's world
transform for that one instance.

Differences from Java3D
-----------------------
* An empty node array counts as no array (Java keeps ``new Node[0]``, which
  then never ``equals`` a path made without one).
* ``get_node``/``set_node`` without an array, or with an index outside it,
  raise IndexError (Java: NullPointerException / ArrayIndexOutOfBoundsException).
* ``is_same_path`` compares the Links only, as its Java documentation says
  (Java's code also tells a path with no interior nodes from one whose
  interior nodes hold no Link).
* ``hash_code()`` hashes the identities of the Locale and the nodes and the
  transform's value (Java hashes the terminal node's ``toString``); as for
  Transform3D, the path itself is mutable and so not hashable in Python.
"""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames
from ..core.scene_graph_object import describe
from ..exceptions import IllegalArgumentException
from ..math.transform3d import Transform3D
from .group import SharedGroup
from .leaf import Link
from .node import Node
from .universe import Locale

__all__ = ["SceneGraphPath"]

_IDENTITY = np.eye(4)


class SceneGraphPath(JavaNames):
    """Java3D ``SceneGraphPath``: ``SceneGraphPath()``, ``(locale, node)``, ``(locale, nodes, node)``.

    ``nodes`` are the interior nodes from the Locale towards the terminal
    node (neither the Locale nor the terminal node is among them); the array
    is copied.  The path also holds a transform (identity by default; Java3D's
    picking stores the terminal node's local-to-vworld there), copied in and
    out.
    """

    def __init__(self, *args) -> None:
        self._locale = None
        self._nodes: list | None = None
        self._object = None
        self._transform = Transform3D()
        if len(args) == 2:
            self.set_locale(args[0])
            self.set_object(args[1])
        elif len(args) == 3:
            self.set_locale(args[0])
            if args[1] is None:
                raise TypeError("SceneGraphPath(locale, nodes, node): nodes must be a sequence of Nodes")
            self.set_nodes(args[1])
            self.set_object(args[2])
        elif args:
            raise TypeError(
                "SceneGraphPath() takes (), (locale, node) or (locale, nodes, node), "
                f"got {len(args)} arguments"
            )

    # -- validation helpers --------------------------------------------------------------------
    @staticmethod
    def _valid_node(node, what: str):
        if node is not None and not isinstance(node, Node):
            raise TypeError(f"SceneGraphPath.{what} takes a Node, got {type(node).__name__}")
        return node

    def _index(self, index, what: str) -> int:
        if isinstance(index, bool) or not isinstance(index, int):
            raise TypeError(f"SceneGraphPath.{what}: index must be an int, got {index!r}")
        if self._nodes is None:
            raise IndexError(f"SceneGraphPath.{what}({index}): the path has no interior nodes")
        if not 0 <= index < len(self._nodes):
            raise IndexError(
                f"SceneGraphPath.{what}({index}): index out of range (the path has {len(self._nodes)} nodes)"
            )
        return index

    # -- Java3D API ------------------------------------------------------------------------------
    def set(self, new_path: SceneGraphPath) -> None:
        """Java3D ``set(SceneGraphPath)``: take another path's Locale, nodes, terminal node and transform."""
        if not isinstance(new_path, SceneGraphPath):
            raise TypeError(f"SceneGraphPath.set takes a SceneGraphPath, got {type(new_path).__name__}")
        self._locale = new_path._locale
        self._object = new_path._object
        self._nodes = list(new_path._nodes) if new_path._nodes else None
        self._transform.set(new_path._transform)

    def set_locale(self, new_locale) -> None:
        """Java3D ``setLocale``: the Locale the path starts at (None allowed)."""
        if new_locale is not None and not isinstance(new_locale, Locale):
            raise TypeError(f"SceneGraphPath.setLocale takes a Locale, got {type(new_locale).__name__}")
        self._locale = new_locale

    def get_locale(self):
        """Java3D ``getLocale``: the path's Locale, or None."""
        return self._locale

    def set_object(self, object) -> None:
        """Java3D ``setObject``: the terminal node of the path."""
        self._object = self._valid_node(object, "setObject")

    def get_object(self):
        """Java3D ``getObject``: the terminal node, or None."""
        return self._object

    def set_nodes(self, nodes) -> None:
        """Java3D ``setNodes``: the interior nodes (copied); None or an empty sequence clears them."""
        if nodes is None:
            self._nodes = None
            return
        nodes = [self._valid_node(n, "setNodes") for n in nodes]
        self._nodes = nodes or None

    def set_node(self, index: int, new_node) -> None:
        """Java3D ``setNode``: replace the interior node at ``index``."""
        self._nodes[self._index(index, "setNode")] = self._valid_node(new_node, "setNode")

    def get_node(self, index: int):
        """Java3D ``getNode``: the interior node at ``index`` (0 is the closest to the Locale)."""
        return self._nodes[self._index(index, "getNode")]

    def node_count(self) -> int:
        """Java3D ``nodeCount``: the number of interior nodes (neither the Locale nor the terminal node)."""
        return 0 if self._nodes is None else len(self._nodes)

    def set_transform(self, trans: Transform3D) -> None:
        """Java3D ``setTransform``: keep a copy of ``trans`` (the terminal node's local-to-vworld, say)."""
        if not isinstance(trans, Transform3D):
            raise TypeError(f"SceneGraphPath.setTransform takes a Transform3D, got {type(trans).__name__}")
        self._transform.set(trans)

    def get_transform(self) -> Transform3D:
        """Java3D ``getTransform``: a copy of the stored transform."""
        return Transform3D(self._transform)

    def is_same_path(self, test_path: SceneGraphPath) -> bool:
        """Java3D ``isSamePath``: the same Locale, terminal node and Links (other interior nodes may vary)."""
        if not isinstance(test_path, SceneGraphPath):
            return False
        if test_path._object is not self._object or test_path._locale is not self._locale:
            return False
        mine = [n for n in self._nodes or () if isinstance(n, Link)]
        theirs = [n for n in test_path._nodes or () if isinstance(n, Link)]
        return len(mine) == len(theirs) and all(a is b for a, b in zip(mine, theirs))

    def _matrix_of(self, node: Node) -> np.ndarray:
        """The local-to-vworld matrix of ``node`` along this path, which ends at ``node``.

        What Java3D ``Node.getLocalToVworld(SceneGraphPath, Transform3D)`` computes.

        Walks up from ``node``; at the top of a SharedGroup it continues at the
        next Link of the path (from its end) that references that SharedGroup.
        The other nodes of the path must be met on the way, in order, and the
        walk must end at a BranchGroup attached to the path's Locale
        (IllegalArgumentException otherwise).
        """
        path = self
        locale = path._locale
        if locale is None:
            raise IllegalArgumentException("getLocalToVworld(path, t): the SceneGraphPath has no Locale")
        if path._object is not node:
            end = describe(path._object) if path._object is not None else None
            raise IllegalArgumentException(
                f"getLocalToVworld(path, t): the path ends at {end}, not at {describe(node)}"
            )
        interior = path._nodes or ()
        for n in interior:
            if not isinstance(n, Node) or not n._live_count:
                raise IllegalArgumentException(f"getLocalToVworld(path, t): path node {n!r} is not a live node")
        idx = len(interior) - 1
        matrix = _IDENTITY
        current = node
        while True:
            parent = current._parent_node()
            if parent is None:
                if not isinstance(current, SharedGroup):
                    break
                if idx < 0 or not (isinstance(interior[idx], Link) and interior[idx]._shared is current):
                    found = "no Link left" if idx < 0 else f"{describe(interior[idx])}, which is not a Link to it"
                    raise IllegalArgumentException(
                        f"getLocalToVworld(path, t): {describe(current)} is reached through a Link, and the path "
                        f"gives {found}; list the Links from the Locale to the node in the path"
                    )
                parent = interior[idx]
            if idx >= 0 and parent is interior[idx]:
                idx -= 1
            tg = getattr(parent, "_transform", None)
            if tg is not None:
                matrix = tg._m @ matrix
            current = parent
        if idx >= 0:
            raise IllegalArgumentException(
                f"getLocalToVworld(path, t): path node {describe(interior[idx])} is not on the way from the "
                f"Locale to {describe(node)} (or the path's nodes are out of order)"
            )
        if getattr(current, "_locale", None) is not locale:
            raise IllegalArgumentException(
                f"getLocalToVworld(path, t): {describe(node)} is not attached to the path's Locale"
            )
        return matrix

    def equals(self, test_path) -> bool:
        """Java3D ``equals``: the same Locale, terminal node and interior nodes, and equal transforms."""
        if not isinstance(test_path, SceneGraphPath):
            return False
        if test_path._locale is not self._locale or test_path._object is not self._object:
            return False
        if not self._transform.equals(test_path._transform):
            return False
        mine, theirs = self._nodes or [], test_path._nodes or []
        return len(mine) == len(theirs) and all(a is b for a, b in zip(mine, theirs))

    def hash_code(self) -> int:
        """Java3D ``hashCode``: equal paths (``equals``) have equal hash codes."""
        ids = (id(self._locale), id(self._object), *(id(n) for n in self._nodes or ()))
        return hash((ids, self._transform._m.tobytes()))

    def __eq__(self, other):
        if not isinstance(other, SceneGraphPath):
            return NotImplemented
        return self.equals(other)

    __hash__ = None  # mutable, as Transform3D

    def to_string(self) -> str:
        """Java3D ``toString``: the Locale, the class (and user data) of each node, and the transform."""
        if self._locale is None and self._nodes is None and self._object is None:
            return object.__repr__(self)
        parts = []
        if self._locale is not None:
            parts.append(f"{self._locale} : ")
        for node in self._nodes or ():
            data = node.get_user_data() if node is not None else None
            name = type(node).__name__ if node is not None else "None"
            parts.append(f"{name} : " if data is None else f"{name}, {data} : ")
        if self._object is not None:
            parts.append(type(self._object).__name__)
            data = self._object.get_user_data()
            if data is not None:
                parts.append(f", {data}")
        parts.append(f"\nLocalToVworld Transform:\n{self._transform}")
        return "".join(parts)

    def __str__(self) -> str:
        return self.to_string()

    def __repr__(self) -> str:
        nodes = ", ".join(type(n).__name__ for n in self._nodes or ())
        terminal = type(self._object).__name__ if self._object is not None else None
        return f"SceneGraphPath(locale={self._locale!r}, nodes=[{nodes}], object={terminal})"

    locale = property(lambda self: self.get_locale(), lambda self, v: self.set_locale(v))
    object = property(lambda self: self.get_object(), lambda self, v: self.set_object(v))
    transform = property(lambda self: self.get_transform(), lambda self, v: self.set_transform(v))
