"""A Background's geometry branch as plain draw data (pure Python + numpy; used by :mod:`._environment`).

Java3D draws a background geometry branch in its own "background" space: the branch root is the
origin, shapes are placed by the TransformGroups of the branch only, and the view's rotation alone
turns them (``RenderBin.renderBackground``).  Lights and fogs of the branch act on its shapes only,
with infinite influencing regions (their scopes, if any, still count: one of the scope Groups must be
above the shape); of several fogs one is taken (Java3D: "an arbitrary fog"; here the first in scene
order).  Switches select, OrderedGroups give their drawing order; leaves Java3D refuses there (see
:mod:`scenegraph.nodes.background`) are skipped.
"""

from __future__ import annotations

import numpy as np

from ..nodes.fog import Fog
from ..nodes.group import Group
from ..nodes.leaf import Shape3D
from ..nodes.light import Light
from ..nodes.oriented_shape3d import OrientedShape3D
from ..nodes.switch import OrderedGroup, Switch
from ..nodes.transform_group import TransformGroup
from .data import DrawItem

__all__ = ["background_geometry"]


def _walk(branch):
    """``(node, matrix in the branch, ids of the Groups above)`` for every node shown, in scene order."""
    out = []
    stack = [(branch, np.eye(4), frozenset())]
    while stack:
        node, matrix, above = stack.pop()
        out.append((node, matrix, above))
        if not isinstance(node, Group):
            continue
        inner = above | {id(node)}
        child_matrix = matrix @ node.render_matrix() if isinstance(node, TransformGroup) else matrix
        if isinstance(node, OrderedGroup):
            children = [child for _index, child in node.render_child_index_order()]
        elif isinstance(node, Switch):
            children = list(node.render_selected())
        else:
            children = list(node.render_children())
        for child in reversed(children):  # popped in scene order
            if child is not None:
                stack.append((child, child_matrix, inner))
    return out


def background_geometry(branch, key: tuple, light_data, fog_data, resolve, components):
    """``(items, lights, fogs, ids)`` of a background geometry ``branch`` (a BranchGroup).

    ``items``: one DrawItem per Shape3D (``world``: its matrix in the branch), in scene order, naming
    the lights and the fog (keys ``key + (id(leaf),)``) that act on it; ``lights`` / ``fogs``: those
    keys' LightData / FogData (made by ``light_data(key, node, data, matrix)`` / ``fog_data(...)``) in
    background space (appearances by ``resolve(appearance)``, the components they use by
    ``components(appearance)``: :mod:`.extract`'s); ``ids``: the ids of the branch's nodes and of the components its shapes use (a
    change to any of them changes the background).
    """
    nodes = _walk(branch)
    ids: set = {id(node) for node, _m, _a in nodes}
    lights, fogs, light_scopes, fog_scopes = {}, {}, [], []
    for node, matrix, _above in nodes:
        if isinstance(node, Light):
            data = node.render_data()
            if data["enable"]:
                lkey = key + (id(node),)
                lights[lkey] = light_data(lkey, node, data, matrix)
                light_scopes.append((lkey, frozenset(id(g) for g in data["scopes"])))
        elif isinstance(node, Fog):
            data = node.render_data()
            fkey = key + (id(node),)
            fogs[fkey] = fog_data(fkey, node, data, matrix)
            fog_scopes.append((fkey, frozenset(id(g) for g in data["scopes"])))
    items = []
    for node, matrix, above in nodes:
        if not isinstance(node, Shape3D) or isinstance(node, OrientedShape3D):
            continue
        geometries, source = node.render_parts()
        geometries = [g for g in geometries if g is not None]
        ids.update(id(c) for c in (*geometries, *components(source)))
        reach = [k for k, scopes in light_scopes if not scopes or not scopes.isdisjoint(above)]
        fog = next((k for k, scopes in fog_scopes if not scopes or not scopes.isdisjoint(above)), None)
        appearance = resolve(source)
        items.append(DrawItem(key + (id(node),), node, matrix, appearance.visible, geometries, appearance,
                              lights=tuple(reach), fog=fog))
    return tuple(items), lights, fogs, ids
