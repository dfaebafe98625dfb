"""Rasters for the seam: a Shape3D's Raster geometries as :class:`~scenegraph.render.data.RasterData`.

A Shape3D holding Rasters holds nothing else (Java3D's geometry kinds do not mix), so its DrawItem gets
``rasters`` and no ``geometries``; the backend draws them as screen-aligned images
(:mod:`scenegraph.backend._rasters`).  Read through ``Raster.render_data()`` (the render contract).
"""

from __future__ import annotations

from ..components.raster import Raster
from .data import RasterData

__all__ = ["split_rasters"]


def split_rasters(geometries: list) -> tuple[list, tuple, list]:
    """``(other geometries, RasterData of the Rasters in order, the Rasters and their components)``.

    The last list is what the item uses besides its geometries and appearance: a change to a Raster, its
    ImageComponent2D or its DepthComponent restyles the item.
    """
    if not any(isinstance(g, Raster) for g in geometries):
        return geometries, (), []
    others, rasters, uses = [], [], []
    for geometry in geometries:
        if not isinstance(geometry, Raster):
            others.append(geometry)
            continue
        r = geometry.render_data()
        image, depth = r["image"], r["depth_component"]
        uses.extend(c for c in (geometry, image, depth) if c is not None)
        rasters.append(RasterData(
            type=int(r["type"]), clip_mode=int(r["clip_mode"]),
            position=tuple(float(v) for v in r["position"]),
            src_offset=tuple(r["src_offset"]), size=tuple(r["size"]), dst_offset=tuple(r["dst_offset"]),
            image_id=id(image) if image is not None else 0,
            image_revision=image.revision if image is not None else 0,
            image_components=int(r["image_components"]), image_y_up=bool(r["image_y_up"]),
            depth=depth is not None, image=image,
            depth_id=id(depth) if depth is not None else 0,
            depth_revision=depth.revision if depth is not None else 0, depth_component=depth,
        ))  # fmt: skip
    return others, tuple(rasters), uses
