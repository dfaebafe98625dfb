"""Java3D's bounding volumes: ``Bounds``, ``BoundingSphere``, ``BoundingBox``, ``BoundingPolytope``.

A mirror of ``javax.media.j3d.Bounds`` and its three subclasses.  The
algorithms (combine, transform, intersect, closestIntersection) follow
Java3D 1.6 step by step, in the same floating-point order, so the numbers a
Java3D program prints are the numbers this module computes.

Every method is written once in snake_case; :class:`~scenegraph._naming.JavaNames`
adds the Java3D spelling (``is_empty`` / ``isEmpty``,
``closest_intersection`` / ``closestIntersection``, ``get_num_planes`` /
``getNumPlanes`` ...).

Java overloads become one Python method that looks at its arguments:

=====================================  ===========================================
Java3D                                 here
=====================================  ===========================================
``combine(Bounds)``                    ``combine(bounds)``
``combine(Bounds[])``                  ``combine([b1, b2, ...])``
``combine(Point3d)``                   ``combine(point)`` (Point3d, 3-sequence, ndarray)
``combine(Point3d[])``                 ``combine([p1, p2, ...])`` or an (n, 3) ndarray
``intersect(Point3d)``                 ``intersect(point)``
``intersect(Bounds)``                  ``intersect(bounds)`` (``None`` gives False)
``intersect(Bounds[])``                ``intersect([b1, b2, ...])``
``intersect(Point3d, Vector3d)``       ``intersect(origin, direction)`` (ray)
``intersect(Bounds, BoundingSphere)``  ``intersect(bounds, new_bounds)`` (and Box/Polytope)
``intersect(Bounds[], BoundingBox)``   ``intersect([b1, ...], new_bounds)``
``transform(Transform3D)``             ``transform(t3d)`` (Transform3D or (4, 4) ndarray)
``transform(Bounds, Transform3D)``     ``transform(bounds, t3d)``
=====================================  ===========================================

Package-internal fast paths (used by the scene-graph core for world bounds;
all take plain floats, allocate nothing and skip argument checking):

* :func:`_mat16` -- the 16 row-major floats of a Transform3D / (4, 4) array.
* :meth:`BoundingSphere._set_sphere`, :meth:`BoundingSphere._combine_sphere`,
  :meth:`BoundingSphere._combine_xyz`, :meth:`BoundingSphere._transform_m`.
* :meth:`BoundingBox._set_box`, :meth:`BoundingBox._combine_box`,
  :meth:`BoundingBox._combine_xyz`, :meth:`BoundingBox._transform_m`.
* ``Bounds._infinite`` / ``Bounds._empty`` -- Java3D's ``boundsIsInfinite`` /
  ``boundsIsEmpty`` flags, readable directly.
* ``_pick_ray`` / ``_pick_segment`` / ``_pick_point`` on every class -- Java3D's
  package-private ``intersect(..., Point4d position)`` used by picking: they
  return ``None`` or ``(x, y, z, distance)``.

Differences from Java3D (all classes)
-------------------------------------
* Where Java3D has an evident slip, this module does what the code plainly
  meant; each case is listed in the class or method docstring ("Differences
  from Java3D").  Spheres and boxes give Java3D's numbers on all ordinary
  input; a polytope's centroid is kept up to date through ``transform`` and
  ``set``, where Java3D keeps a stale one (this changes the sphere fitted
  around a transformed polytope).
* ``transform`` scales a sphere's radius by the largest column length of the
  matrix's upper 3x3, which is ``Transform3D.getDistanceScale()`` for a
  transform whose scale Java3D has not cached; with a cached SVD scale (after
  ``getScale()``) Java3D can differ in the last bits, or more for a sheared
  matrix.
* Bad arguments raise ``TypeError`` / ``ValueError`` (``IllegalArgumentException``)
  naming the method and the offending value, where Java would throw a
  ``NullPointerException`` / ``ClassCastException`` or compute NaNs.

This module gathers the classes under their historical path: the base class and
the argument checks live in :mod:`.bounds`, the shapes in :mod:`.sphere`,
:mod:`.box` and :mod:`.polytope`, the shared arithmetic in :mod:`._kernels`.
"""

from __future__ import annotations

from .bounds import Bounds, _mat16  # noqa: F401  (_mat16: tests check the transform argument forms)
from .box import BoundingBox
from .polytope import BoundingPolytope
from .sphere import BoundingSphere

__all__ = ["Bounds", "BoundingSphere", "BoundingBox", "BoundingPolytope"]
