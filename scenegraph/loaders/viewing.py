"""Showing a loaded model: a universe that sees it through its own camera, or framed by its bounds.

:func:`model_universe` is what ``scenegraph snapshot|animate|tree MODEL`` use:
a SimpleUniverse on an off-screen canvas holding the model's scene group.
When the file defines cameras (view groups), the first one is the view
(its transform becomes the ViewingPlatform's, its horizontal field of view
the View's); otherwise the view is the nominal one (field of view π/4,
looking down -Z) moved back so that the model's bounding sphere fills the
window (:func:`frame_bounds`).  A model without lights gets a white
DirectionalLight from the viewer and a dim AmbientLight, so that lit
materials are not black (a viewer's headlight, not part of the file;
``lights=False`` leaves the model as it is).
"""

from __future__ import annotations

import math

from ..bounds._bounds import BoundingSphere
from ..math.transform3d import Transform3D
from ..math.vecmath import Color3f, Point3d, Vector3d, Vector3f
from ..nodes.group import BranchGroup
from ..nodes.light import AmbientLight, DirectionalLight
from ..utils.universe import SimpleUniverse
from ..view.canvas import Canvas3D
from .base import SceneBase

__all__ = ["model_universe", "frame_bounds"]

_EVERYWHERE = BoundingSphere(Point3d(0.0, 0.0, 0.0), 1e12)


def frame_bounds(universe: SimpleUniverse, bounds) -> None:
    """Move the viewer back along +Z from the centre of ``bounds`` until its sphere fills the view.

    ``bounds`` is any Bounds (its bounding sphere is used); an empty one leaves the nominal view.
    """
    sphere = BoundingSphere(bounds) if bounds is not None else BoundingSphere()
    if sphere.is_empty() or not math.isfinite(sphere.get_radius()):
        universe.get_viewing_platform().set_nominal_viewing_transform()
        return
    center = Point3d()
    sphere.get_center(center)
    radius = max(sphere.get_radius(), 1e-9)
    fov = universe.get_viewer().get_view().get_field_of_view()
    distance = radius / math.sin(fov / 2.0)
    view = universe.get_viewer().get_view()
    view.set_back_clip_distance(max(view.get_back_clip_distance(), distance + 2.0 * radius))
    view.set_front_clip_distance(min(view.get_front_clip_distance(), max(distance - radius, radius) * 0.1))
    t = Transform3D()
    t.set(Vector3d(center.x, center.y, center.z + distance))
    universe.get_viewing_platform().get_view_platform_transform().set_transform(t)


def model_universe(scene: SceneBase, canvas: Canvas3D, *, lights: bool = True) -> SimpleUniverse:
    """A SimpleUniverse on ``canvas`` showing the loaded ``scene`` (module doc)."""
    group = scene.get_scene_group()
    universe = SimpleUniverse(canvas)
    views, fovs = scene.get_view_groups(), scene.get_horizontal_fovs()
    bounds = group.get_bounds() if group is not None else None
    if views:
        if fovs:
            universe.get_viewer().get_view().set_field_of_view(fovs[0])
        universe.get_viewing_platform().get_view_platform_transform().set_transform(_world_of(views[0]))
    else:
        frame_bounds(universe, bounds)
    root = BranchGroup()
    if lights and not scene.get_light_nodes():
        eye = Transform3D()
        universe.get_viewing_platform().get_view_platform_transform().get_transform(eye)
        forward = Vector3f(0.0, 0.0, -1.0)
        eye.transform(forward)  # the viewer's -Z in the world: the light comes from the eye
        headlight = DirectionalLight(Color3f(1.0, 1.0, 1.0), forward)
        headlight.set_influencing_bounds(_EVERYWHERE)
        ambient = AmbientLight(Color3f(0.2, 0.2, 0.2))
        ambient.set_influencing_bounds(_EVERYWHERE)
        root.add_child(headlight)
        root.add_child(ambient)
    if group is not None:
        root.add_child(group)
    universe.add_branch_graph(root)
    return universe


def _world_of(group) -> Transform3D:
    """A (not yet live) view group's transform to the model's root, its own included: its ViewPlatform's frame."""
    world = group.get_local_to_vworld(Transform3D())
    own = Transform3D()
    group.get_transform(own)
    world.mul(own)
    return world
