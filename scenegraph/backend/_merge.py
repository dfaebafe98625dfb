"""Static shapes of a compiled graph merged into one mesh per appearance: what Java3D's compile may do.

The seam marks a DrawItem ``static`` (:func:`scenegraph.render.extract.mergeable`: compiled, nothing
on its path can move, hide or re-report it).  The draw loop (:func:`._forward.draw_frame`) draws the
opaque static draws that share an appearance, vertex layout, lights, fog and ModelClip as one mesh, their vertices
and normals carried to world coordinates here, once, and drawn with the identity as world matrix:
one draw for all of them, with no per-instance cost in the GL (llvmpipe processes small instances
one at a time).  Positions are transformed in float64 and rounded to float32 once, where the
per-shape draw multiplies float32 matrices in the shader, so pixels may differ in the last bit of a
coordinate (compiled and uncompiled pictures agree within a mean absolute difference of 0.1 levels:
``tests/backend/test_merge.py``).  Normals become world normals with the normal matrix and
renormalisation rule of :func:`._lighting.normal_matrices` (GL_RESCALE_NORMAL under a uniform scale,
GL_NORMALIZE under another), the view then being rigid.

Not merged: transparent draws (sorted one by one), glTF PBR draws (pyrender's program), points and
lines, texture coordinate generation (OBJECT_LINEAR reads object coordinates).  The merged meshes
are nodes of the scene's pyrender Scene (so pyrender deletes their GL objects with the scene's), not
drawn by pyrender: the Java3D pass draws them from its plan.  Imported lazily, after the platform was
chosen (see :mod:`._renderer`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pyrender
from pyrender.constants import GLTF

from ..render.data import DrawItem
from ._lighting import normal_matrices
from ._meshes import bounding_sphere

__all__ = ["merge_key", "merged_draw", "MERGED_KEY"]

#: The first element of a merged DrawItem's key.
MERGED_KEY = "merged"
_IDENTITY = np.eye(4)


def merge_key(draw, transparent: bool):
    """What a static draw is merged by (appearance, vertex layout, lights, fog, ModelClip), or None: not
    merged.  The ModelClip's planes are world planes, so the merged mesh (world coordinates, drawn with the
    identity) is clipped as its members are; draws under different ModelClips are never merged together."""
    item, style = draw.item, draw.style
    if not item.static or transparent or style.pbr or style.units or style.appearance.shader is not None:  # multitexture: its own coordinate buffer
        return None
    prim = draw.node.mesh.primitives[0]
    if prim.mode != GLTF.TRIANGLES or prim.poses is not None:
        return None
    unit = style.appearance.texture
    if unit is not None and unit.texgen is not None:
        return None
    texture = None if style.texture is None else id(style.texture)
    return (style.appearance, style.lit, texture, prim.buf_flags, item.lights, item.fog, item.model_clip)


def merged_draw(draws, draw_class):
    """One ``draw_class`` (``._forward.Draw``) drawing ``draws`` (all of one :func:`merge_key`) as one mesh."""
    positions, normals, colors, uv0, uv1, indices = [], [], [], [], [], []
    first = draws[0].node.mesh.primitives[0]
    offset = 0
    worlds = np.array([draw.item.world for draw in draws], dtype=np.float64).reshape(-1, 4, 4)
    world_normals, renormalize = normal_matrices(_IDENTITY, worlds)
    for draw, world, nm, renorm in zip(draws, worlds, world_normals, renormalize):
        prim = draw.node.mesh.primitives[0]
        p = np.asarray(prim.positions, np.float64)
        positions.append(p @ world[:3, :3].T + world[:3, 3])
        if first.normals is not None:
            n = np.asarray(prim.normals, np.float32) @ nm.T
            if renorm:
                length = np.linalg.norm(n, axis=1, keepdims=True)
                n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
            normals.append(n)
        for out, values in ((colors, prim.color_0), (uv0, prim.texcoord_0), (uv1, prim.texcoord_1)):
            if values is not None:
                out.append(values)
        local = np.arange(len(p), dtype=np.uint32) if prim.indices is None else np.asarray(prim.indices, np.uint32)
        indices.append(local.reshape(-1, 3) + offset)
        offset += len(p)
    merged = pyrender.Primitive(
        positions=np.concatenate(positions).astype(np.float32),
        normals=np.concatenate(normals) if normals else None,
        color_0=np.concatenate(colors) if colors else None,
        texcoord_0=np.concatenate(uv0) if uv0 else None,
        texcoord_1=np.concatenate(uv1) if uv1 else None,
        indices=np.concatenate(indices), mode=GLTF.TRIANGLES, material=first.material,
    )
    head = draws[0].item
    item = DrawItem((MERGED_KEY, head.key), None, _IDENTITY, True, [], head.appearance, head.lights, head.fog,
                    model_clip=head.model_clip)
    style = replace(draws[0].style, sphere=bounding_sphere(merged.positions))  # culled as one
    return draw_class(pyrender.Node(mesh=pyrender.Mesh([merged])), style, item)
