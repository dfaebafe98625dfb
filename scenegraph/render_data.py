"""Plain data passed from the pure core to a rendering backend.

The core's compile step (:mod:`scenegraph.compile`) turns the live graph into
these objects; a backend (:mod:`scenegraph.backend`) translates them into
pyrender.  Nothing here imports a renderer, and nothing here refers back to
the scene graph except the ``shape``/``geometries`` references a backend uses
as cache keys (by identity and ``revision``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["ResolvedAppearance", "DrawItem", "FrameDiff", "CameraData"]


@dataclass(frozen=True)
class ResolvedAppearance:
    """What a Shape3D's Appearance means for drawing, with Java3D's defaults filled in.

    ``color`` is the unlit base colour (ColoringAttributes colour, else white);
    ``use_vertex_colors`` is False when RenderingAttributes.ignoreVertexColors
    is set; ``cull`` is a PolygonAttributes cull constant (CULL_NONE=0,
    CULL_BACK=1, CULL_FRONT=2); ``polygon_mode`` POLYGON_POINT=0 / LINE=1 /
    FILL=2; ``visible`` is RenderingAttributes.visible; ``transparency`` is
    TransparencyAttributes' value when its mode blends (else 0.0);
    ``line_width`` / ``point_size`` from Line/PointAttributes.
    """

    color: tuple[float, float, float] = (1.0, 1.0, 1.0)
    use_vertex_colors: bool = True
    cull: int = 1
    polygon_mode: int = 2
    visible: bool = True
    transparency: float = 0.0
    line_width: float = 1.0
    point_size: float = 1.0


@dataclass
class DrawItem:
    """One drawn instance of a Shape3D (a shape reached through two Links is drawn twice).

    ``key`` identifies the instance: the ids of the Links on its path, then the
    shape's id.  ``world`` is the (4, 4) float64 local-to-vworld matrix.
    ``visible`` is False when a Switch above deselects it (or its appearance
    is invisible).  ``geometries`` are the shape's non-None geometries; a
    backend caches meshes by ``(id(geometry), geometry.revision, appearance)``.
    """

    key: tuple
    shape: object
    world: np.ndarray
    visible: bool
    geometries: list
    appearance: ResolvedAppearance = field(default_factory=ResolvedAppearance)


@dataclass
class FrameDiff:
    """What changed since the previous sync.

    ``added``: new instances; ``removed``: keys of instances gone;
    ``moved``: instances whose ``world`` changed (only a pose update is
    needed); ``visibility``: instances whose ``visible`` flipped;
    ``restyled``: instances whose geometry list, geometry data (revision) or
    appearance changed (their mesh must be rebuilt or re-picked from the cache).
    An instance appears in at most one of added/removed, and
    ``moved``/``visibility``/``restyled`` may overlap.
    """

    added: list = field(default_factory=list)
    removed: list = field(default_factory=list)
    moved: list = field(default_factory=list)
    visibility: list = field(default_factory=list)
    restyled: list = field(default_factory=list)

    def is_empty(self) -> bool:
        return not (self.added or self.removed or self.moved or self.visibility or self.restyled)


@dataclass(frozen=True)
class CameraData:
    """Java3D's effective camera for one canvas (FACTS §8.3), ready for pyrender.

    ``projection`` is "perspective" or "parallel".  Perspective: ``yfov``
    (vertical, radians, = 2·atan(tan(fov/2)·H/W)) and ``aspect`` = W/H.
    Parallel: ``xmag`` = 1 and ``ymag`` = H/W in ViewPlatform units (scaled by
    the ViewPlatform's world scale).  ``znear``/``zfar`` are in virtual-world
    units.  ``pose`` is the (4, 4) camera-to-world matrix (the ViewPlatform's
    local-to-vworld; the camera looks down its -Z with +Y up).  ``width`` and
    ``height`` are the canvas size in pixels; ``antialias`` is the View's
    scene antialiasing flag.
    """

    projection: str
    yfov: float
    aspect: float
    xmag: float
    ymag: float
    znear: float
    zfar: float
    pose: np.ndarray
    width: int
    height: int
    antialias: bool = False
    background: tuple[float, float, float] = (0.0, 0.0, 0.0)
