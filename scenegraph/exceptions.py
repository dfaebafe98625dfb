"""Java3D's exceptions, as subclasses of Python built-ins.

Each keeps the meaning it has in Java3D (``javax.media.j3d``) and also derives
from the Python exception a Python user would catch for the same mistake, so
``except ValueError`` catches a :class:`MultipleParentException` and
``except RuntimeError`` catches a :class:`CapabilityNotSetException`.

==============================  ==============================  ==========================
Java3D exception                extends (Java3D)                Python base(s)
==============================  ==============================  ==========================
RestrictedAccessException       RuntimeException                RuntimeError
CapabilityNotSetException       RestrictedAccessException       RuntimeError
IllegalSceneGraphException      RuntimeException                RuntimeError
IllegalSharingException         IllegalSceneGraphException      RuntimeError
MultipleParentException         IllegalSharingException         RuntimeError, ValueError
SceneGraphCycleException        IllegalSceneGraphException      RuntimeError, ValueError
BadTransformException           RuntimeException                ValueError
SingularMatrixException         RuntimeException (vecmath)      ArithmeticError
DanglingReferenceException      RuntimeException                RuntimeError
IllegalArgumentException        java.lang                       ValueError
IllegalStateException           java.lang                       RuntimeError
IllegalRenderingStateException  IllegalStateException           RuntimeError
SoundException                  RuntimeException                RuntimeError
==============================  ==============================  ==========================
"""

from __future__ import annotations

__all__ = [
    "RestrictedAccessException",
    "CapabilityNotSetException",
    "IllegalSceneGraphException",
    "IllegalSharingException",
    "MultipleParentException",
    "SceneGraphCycleException",
    "BadTransformException",
    "SingularMatrixException",
    "DanglingReferenceException",
    "IllegalArgumentException",
    "IllegalStateException",
    "IllegalRenderingStateException",
    "SoundException",
]


class RestrictedAccessException(RuntimeError):
    """An operation that is not allowed on a live or compiled object."""


class CapabilityNotSetException(RestrictedAccessException):
    """A guarded read or write on a live or compiled object whose capability bit is not set."""


class IllegalSceneGraphException(RuntimeError):
    """The scene graph is not well formed."""


class IllegalSharingException(IllegalSceneGraphException):
    """An object is used in two places where Java3D allows only one."""


class MultipleParentException(IllegalSharingException, ValueError):
    """A node that already has a parent (or a BranchGroup already attached to a Locale) is added again."""


class SceneGraphCycleException(IllegalSceneGraphException, ValueError):
    """The scene graph contains a cycle."""


class BadTransformException(ValueError):
    """A transform that is not allowed where it is used (a non-affine TransformGroup transform)."""


class SingularMatrixException(ArithmeticError):
    """A matrix that cannot be inverted (``javax.vecmath.SingularMatrixException``)."""


class DanglingReferenceException(RuntimeError):
    """cloneTree found a reference to a node outside the cloned subgraph."""


class IllegalArgumentException(ValueError):
    """Java's ``IllegalArgumentException``: a value out of its allowed range."""


class IllegalStateException(RuntimeError):
    """Java's ``IllegalStateException``: the call is not valid in the object's current state."""


class IllegalRenderingStateException(IllegalStateException):
    """A resource or graphics device error while rendering (Java3D's meaning); the frame was not drawn."""


class SoundException(RuntimeError):
    """Java3D ``SoundException``: sound data that cannot be used (a MediaContainer's bad URL)."""
