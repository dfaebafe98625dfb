"""The per-frame transform product of Java3D's TransformInterpolator, without the Transform3D overhead.

``TransformInterpolator.computeTransform`` writes ``axis · M(α) · axis⁻¹``
with two ``Transform3D.mul(t1, t2)`` calls each frame; :func:`sandwich`
gives the same matrix (the same float operations in the same order) and the
same classification, in about a third of the time.
"""

from __future__ import annotations

import math

from ..math._java_scalars import jcos, jsin
from ..math.transform3d import (
    _AFFINE_BIT, _CLASSIFY_BIT, _CONGRUENT_BIT, _ORTHO, _RIGID_BIT, _ROTATION_BIT, _ROTSCALESVD_DIRTY, _SCALE_BIT,
    AFFINE, CONGRUENT, RIGID, Transform3D, _product,
)

__all__ = ["sandwich", "sandwich_values", "rot_y_values"]

#: The classification ``Transform3D.rotY`` gives a finite angle (``_set_rigid``).
_RIGID_TYPE = CONGRUENT | AFFINE | RIGID | _ORTHO
_RIGID_DIRTY = _CLASSIFY_BIT | _ROTATION_BIT | _SCALE_BIT


def sandwich(out: Transform3D, axis: Transform3D, local: Transform3D, inverse: Transform3D) -> bool:
    """``out.mul(axis, local); out.mul(out, inverse)`` with the same arithmetic and classification, faster.

    The per-frame path of every TransformInterpolator: the two products of
    ``Transform3D.mul(t1, t2)`` are evaluated on plain lists and written once.
    Only when all three operands are known congruent and affine-classified
    (rotations, translations, uniform scales, identity), where ``mul`` sets
    the result's classification from the operands'; returns False (nothing
    done) otherwise, and the caller uses ``mul``.
    """
    return sandwich_values(out, axis, local._mat(), local._type, local._dirty, inverse)


def sandwich_values(out: Transform3D, axis: Transform3D, local: list, local_type: int, local_dirty: int,
                    inverse: Transform3D) -> bool:
    """:func:`sandwich` with the middle operand given as its 16 row-major floats and classification."""
    ta, ti = axis._type, inverse._type
    dirty = axis._dirty | local_dirty | inverse._dirty
    if dirty & (_CONGRUENT_BIT | _AFFINE_BIT) or not ta & local_type & ti & CONGRUENT or out._auto_normalize:
        return False
    first = ta & local_type
    product = _product(axis._mat(), local, bool(ta & AFFINE), bool(local_type & AFFINE))
    out._m.flat = _product(product, inverse._mat(), bool(first & AFFINE), bool(ti & AFFINE))
    out._type = first & ti
    out._dirty = dirty | _CLASSIFY_BIT | _ROTSCALESVD_DIRTY | _RIGID_BIT
    return True


def rot_y_values(angle: float):
    """What ``Transform3D.rotY(angle)`` stores: (16 row-major floats, type, dirty bits); None if not finite."""
    if not math.isfinite(angle):
        return None  # rotY marks a non-finite angle's matrix wholly unclassified: take the general path
    s, c = jsin(angle), jcos(angle)
    return [c, 0.0, s, 0.0, 0.0, 1.0, 0.0, 0.0, -s, 0.0, c, 0.0, 0.0, 0.0, 0.0, 1.0], _RIGID_TYPE, _RIGID_DIRTY
