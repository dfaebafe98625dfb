"""javax.vecmath for Python: tuples, points, vectors, colors, quaternions, axis-angles, matrices.

Every class mirrors its javax.vecmath namesake: public mutable fields
(``p.x = 2``), the Java overloads folded into one method (``v.add(v1)`` or
``v.add(v1, v2)``), and each method under both spellings (``length_squared`` /
``lengthSquared``).  Values also behave as Python sequences: ``len``,
iteration, indexing and ``numpy.asarray(v)`` work, and every method that takes
a vecmath value also takes a plain sequence or numpy array of the right length.

The ``...f`` classes store float32 values (each component is rounded to the
nearest float32, as a Java ``float``); the ``...d`` classes store doubles.

Differences from Java3D (all classes):

* ``==`` compares values exactly like Java ``equals``; objects are mutable and
  therefore unhashable (``__hash__ = None``).
* float32 classes compute each single operation in double and round the
  result, which is exact for one operation; a few multi-step formulas
  (matrix/quaternion conversions of float types) may differ from Java's float
  arithmetic in the last float bit.
* Known javax.vecmath bugs that give wrong results are not reproduced:
  ``Tuple4d.clampMax`` setting w from z, ``Quat4d.set(Matrix3f)`` always
  returning (0,0,1,0) in its last branch, ``Quat4f.set(AxisAngle4d)`` scaling
  by the axis length instead of its inverse, and ``Quat.interpolate``
  negating the caller's argument quaternion.

This module gathers them: the tuples live in :mod:`._tuples`, quaternions and
axis-angles in :mod:`._rotations`, matrices in :mod:`._matrices`.
"""

from __future__ import annotations

from ._java_scalars import to_floats
from ._matrices import Matrix3d, Matrix3f, Matrix4d, Matrix4f, _Matrix  # noqa: F401
from ._rotations import AxisAngle4d, AxisAngle4f, Quat4d, Quat4f, _AxisAngleBase, _QuatBase  # noqa: F401
from ._tuples import (  # noqa: F401
    Color3f, Color4f, Point2d, Point2f, Point3d, Point3f, Point4d, Point4f, TexCoord2f, TexCoord3f,
    TexCoord4f, Tuple2d, Tuple2f, Tuple3d, Tuple3f, Tuple4d, Tuple4f, Vector2d, Vector2f, Vector3d, Vector3f,
    Vector4d, Vector4f, _rebuild, _Tuple, _Values,
)
from ..exceptions import SingularMatrixException  # noqa: F401  (javax.vecmath.SingularMatrixException)

__all__ = [
    "to_floats",
    "Tuple2f", "Tuple2d", "Point2f", "Point2d", "Vector2f", "Vector2d", "TexCoord2f",
    "Tuple3f", "Tuple3d", "Point3f", "Point3d", "Vector3f", "Vector3d", "Color3f", "TexCoord3f",
    "Tuple4f", "Tuple4d", "Point4f", "Point4d", "Vector4f", "Vector4d", "Color4f", "TexCoord4f",
    "Quat4f", "Quat4d", "AxisAngle4f", "AxisAngle4d",
    "Matrix3f", "Matrix3d", "Matrix4f", "Matrix4d",
]
