"""Textures as node components (Java3D ``Texture``, ``Texture2D``, ``TextureAttributes``, ...).

One module per Java3D class: :mod:`.texture` (``Texture``), :mod:`.texture2d`,
:mod:`.texture3d`, :mod:`.texture_cube_map`,
:mod:`.texture_attributes`, :mod:`.tex_coord_generation` and
:mod:`.texture_unit_state`; :mod:`._values` holds the float32 tuple helpers
they share.  ``scenegraph.components.texture`` (and its old path
``scenegraph.nodes.texture``) names them all, as before the split.

This package is the data model only: it holds and validates what Java3D holds,
with Java3D's defaults, capability bits and exceptions.  Drawing textures is
the renderer's job; it reads the state through the public getters or the
package-internal helpers documented on :class:`Texture` (``_level_rgba``,
``_level0_rgba``, ``_is_rgba``, ``_is_complete``).

Capability rule (Java3D's ``SceneGraphObject`` capability bits): on a fresh
object every getter and setter works.  Once the object is live or compiled, a
getter needs its READ bit (all READ bits are set by default) and a
capability-guarded setter its WRITE bit, else
:class:`~scenegraph.exceptions.CapabilityNotSetException`.  Several Texture and
TexCoordGeneration setters have no WRITE bit at all in Java3D (boundary modes,
filters, mipmap mode, boundary colour, anisotropy, generation mode and
format): on a live or compiled object they always raise
:class:`~scenegraph.exceptions.RestrictedAccessException`, as in Java3D.

Non-power-of-two sizes
----------------------
Since Java3D 1.5 a texture's width and height need not be powers of two, and
this mirror accepts any size >= 1 (Java3D 1.3/1.4 threw IllegalArgumentException
for other sizes).  Each mipmap level is ``floor(size / 2)`` of the one above
(at least 1), so a 6x10 texture has 4 levels: 6x10, 3x5, 1x2, 1x1.  Old
graphics cards without NPOT support ignored such textures; a modern OpenGL
renderer draws them.  (``TextureLoader`` still rescales images to a power of
two unless told ``ALLOW_NON_POWER_OF_TWO``; see :mod:`scenegraph.texture_loader`.)

Differences from Java3D (all classes)
-------------------------------------
* Enumerated values are checked everywhere (IllegalArgumentException); Java3D
  does not check ``setMipMapMode``, TexCoordGeneration's constructor generation
  mode or ``setFormat``, and stores whatever it is given there.
* ``Texture()``/``Texture2D()`` (no size) report width = height = 0, as
  Java3D's documentation says (Java3D's code answers 1); they hold no image
  array, so ``set_image`` raises IllegalArgumentException as in Java3D.
* A mipmap level outside ``0 .. levels-1`` raises IndexError (Java3D's
  ArrayIndexOutOfBoundsException), as do combine operand indices outside 0..2
  (IndexOutOfBoundsException).
* ``set_images`` checks every image before storing any; Java3D stores the
  levels one by one and stops at the first bad one.
* Java3D throws IllegalArgumentException when a Texture whose levels are not
  all set goes live; here going live never raises, and :meth:`Texture._is_complete`
  tells the renderer whether the texture can be drawn.
* Colours (boundary, blend) and planes are stored rounded to float32 (Color4f,
  Vector4f); LOD values and the anisotropic degree are kept as Python floats.
* Getters that fill a Java out-parameter (``getBoundaryColor(Color4f)``) fill
  it and also return it; with no argument they return a new object (a copy).
"""

from __future__ import annotations

from ._values import _f32, _fill, _four, _get_pairs, _pairs
from .texture import Texture, _expand_rgba, _levels_npot
from .texture2d import Texture2D
from .texture3d import Texture3D
from .texture_cube_map import TextureCubeMap
from .texture_attributes import TextureAttributes, _combine_scale
from .tex_coord_generation import TexCoordGeneration
from .texture_unit_state import TextureUnitState, _unit_slot

__all__ = [
    "Texture", "Texture2D", "Texture3D", "TextureCubeMap", "TextureAttributes", "TexCoordGeneration",
    "TextureUnitState",
]
