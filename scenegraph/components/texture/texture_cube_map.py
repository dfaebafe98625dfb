"""Java3D ``TextureCubeMap``: six square ImageComponent2D faces, looked up by a direction (s, t, r)."""

from __future__ import annotations

from ..._naming import python_only
from ...exceptions import IllegalArgumentException
from ..image_component import ImageComponent2D
from ...core._accessors import check_not_live, choice, integer
from ...core.clone import get_node_component
from ...core.scene_graph_object import describe
from .texture import Texture

__all__ = ["TextureCubeMap"]

_FACE_NAMES = ("POSITIVE_X", "NEGATIVE_X", "POSITIVE_Y", "NEGATIVE_Y", "POSITIVE_Z", "NEGATIVE_Z")


class TextureCubeMap(Texture):
    """Java3D ``TextureCubeMap``: a cube of six 2D images, sampled by the direction (s, t, r).

    ``TextureCubeMap()`` (no size, not useful), ``TextureCubeMap(mip_map_mode, format, width)`` and
    ``TextureCubeMap(mip_map_mode, format, width, boundary_width)``, as in Java3D (or the same names as
    keywords): each face is ``width`` x ``width`` (any width >= 1: Java3D 1.5 dropped the power-of-two
    rule, and a modern OpenGL draws any size).  The faces are :data:`POSITIVE_X` (0), :data:`NEGATIVE_X`,
    :data:`POSITIVE_Y`, :data:`NEGATIVE_Y`, :data:`POSITIVE_Z`, :data:`NEGATIVE_Z` (5); each has its own
    mipmap levels, set with ``set_image(level, face, image)`` / ``set_images(face, images)``.  The
    level-only forms of Texture (``setImage(level, image)``, ``setImages(images)``, ``getImage(level)``,
    ``getImages()``) raise NotImplementedError, as Java3D's throw UnsupportedOperationException.

    How it is drawn (OpenGL's cube map, which Java3D hands the faces to unchanged: face ``i`` is
    ``GL_TEXTURE_CUBE_MAP_POSITIVE_X + i``): the texture coordinates (s, t, r) -- usually generated
    by a TexCoordGeneration NORMAL_MAP or REFLECTION_MAP with TEXTURE_COORDINATE_3 -- are a direction;
    its largest component (the major axis, ``ma``) picks the face and the other two give the
    face coordinates ``s' = (sc / |ma| + 1) / 2``, ``t' = (tc / |ma| + 1) / 2``::

        face         sc    tc          face         sc    tc
        POSITIVE_X   -r    -t          NEGATIVE_X   +r    -t
        POSITIVE_Y   +s    +r          NEGATIVE_Y   +s    -r
        POSITIVE_Z   +s    -t          NEGATIVE_Z   -s    -t

    Each face image reaches GL as a Texture2D image does: with ``yUp`` false (the default) its top
    row is ``t' = 1``, with ``yUp`` true its top row is ``t' = 0``.  So for the four side faces
    ``t' = 1`` is the -y direction: a picture whose top is the sky, given with ``yUp`` false, shows
    its sky downwards; give such pictures ``yUp`` true (as Java3D programs do).

    Raises IllegalArgumentException for a bad mode or format, a width < 1, a boundary width other
    than 0 or 1, a face other than 0..5, an image of the wrong size or an ImageComponent3D.
    See :class:`Texture` for the defaults, the level sizes and the other state.
    """

    POSITIVE_X = 0
    NEGATIVE_X = 1
    POSITIVE_Y = 2
    NEGATIVE_Y = 3
    POSITIVE_Z = 4
    NEGATIVE_Z = 5

    _IMAGE_TYPE = ImageComponent2D
    _PARAMS = ("mip_map_mode", "format", "width", "boundary_width")
    _TARGET = "cube"

    def __init__(self, *args, **kwargs) -> None:
        self._faces: list | None = None  # six level lists (POSITIVE_X ..), None: no size
        super().__init__(*args, **kwargs)

    def _construct(self, values: dict) -> None:
        width = values["width"]
        boundary = values.get("boundary_width", 0)
        self._initialize(values["mip_map_mode"], values["format"], width, width, boundary)
        levels = len(self._images or ())
        self._faces = [[None] * levels for _ in _FACE_NAMES]
        self._images = None  # the faces hold the levels

    def _level_lists(self):
        return self._faces

    def _duplicate_attributes(self, original, force_duplicate) -> None:
        super()._duplicate_attributes(original, force_duplicate)
        if original._faces is not None:
            self._faces = [[get_node_component(img, force_duplicate) for img in face]
                           for face in original._faces]

    def _face(self, what: str, face) -> int:
        face = integer(self, what, face)
        if not 0 <= face <= 5:
            raise IllegalArgumentException(  # Java3D's TextureCubeMap4
                f"{describe(self)}: {what}: illegal cube map face {face}: "
                "one of POSITIVE_X (0) .. NEGATIVE_Z (5)"
            )
        return face

    def set_mip_map_mode(self, mip_map_mode) -> None:
        """Java3D ``setMipMapMode``: as Texture's, on every face's levels.

        Raises RestrictedAccessException if live or compiled, IllegalArgumentException for a bad mode.
        """
        check_not_live(self, "setMipMapMode")
        mode = choice(*self._MIPMAP_MODES)(self, "setMipMapMode", mip_map_mode)
        if mode == self._mip_map_mode:
            return
        self._mip_map_mode = mode
        if self._faces is not None:
            keep = self._max_mipmap_levels if mode == Texture.MULTI_LEVEL_MIPMAP else 1
            for i, old in enumerate(self._faces):
                self._faces[i] = (old + [None] * keep)[:keep]
                for dropped in old[keep:]:
                    self._swap_ref(dropped, None)
        if mode == Texture.BASE_LEVEL:
            self._base_level = self._maximum_level = 0
        self._changed()

    def set_image(self, *args) -> None:
        """Java3D ``setImage(level, face, image)``: one face's image of one mipmap level (None clears it).

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_IMAGE_WRITE`` is not set.
        IllegalArgumentException
            If the face is not 0..5, the texture has no size, the image is not ``width >> level``
            square (plus twice the boundary width) or is an ImageComponent3D.
        IndexError
            If ``level`` is not a level of this texture.
        NotImplementedError
            For ``setImage(level, image)`` (Java3D: UnsupportedOperationException).
        TypeError, IllegalSharingException
            As Texture's ``set_image``.
        """
        if len(args) != 3:
            raise NotImplementedError(
                f"{describe(self)}: setImage(level, image) is not supported by a TextureCubeMap "
                "(Java3D: UnsupportedOperationException): use setImage(level, face, image)"
            )
        level, face, image = args
        self._check_cap(self.ALLOW_IMAGE_WRITE, "setImage")
        face = self._face("setImage", face)
        level = self._checked_image("setImage", level, image)  # raises without a size: _faces is set
        levels = self._faces[face]  # type: ignore[index]
        old, levels[level] = levels[level], image
        self._swap_ref(old, image)
        self._changed()

    def set_images(self, *args) -> None:
        """Java3D ``setImages(face, images)``: one face's images of every level, checked before any is stored.

        Raises CapabilityNotSetException (no ``ALLOW_IMAGE_WRITE`` when live or compiled),
        IllegalArgumentException (a bad face, no image array, the wrong number of images, an image of
        the wrong size), NotImplementedError for ``setImages(images)``.
        """
        if len(args) != 2:
            raise NotImplementedError(
                f"{describe(self)}: setImages(images) is not supported by a TextureCubeMap "
                "(Java3D: UnsupportedOperationException): use setImages(face, images)"
            )
        face, images = args
        self._check_cap(self.ALLOW_IMAGE_WRITE, "setImages")
        face = self._face("setImages", face)
        if images is None:
            raise IllegalArgumentException(f"{describe(self)}: setImages: the image array is null")
        images = list(images)
        if self._faces is None:
            raise self._no_size("setImages")
        if len(images) != len(self._faces[face]):
            raise IllegalArgumentException(  # Java3D's Texture20
                f"{describe(self)}: setImages: got {len(images)} images, this texture has "
                f"{len(self._faces[face])} levels"
            )
        for level, image in enumerate(images):
            self._checked_image("setImages", level, image)
        old, self._faces[face] = self._faces[face], images
        for new in images:
            self._swap_ref(None, new)
        for gone in old:
            self._swap_ref(gone, None)
        self._changed()

    def get_image(self, *args):
        """Java3D ``getImage(level, face)``: that face's ImageComponent2D of ``level``, or None.

        None for every level of a texture without size.  Raises CapabilityNotSetException (no
        ``ALLOW_IMAGE_READ`` when live or compiled), IllegalArgumentException for a face other than
        0..5, IndexError for a level out of range, NotImplementedError for ``getImage(level)``.
        """
        if len(args) != 2:
            raise NotImplementedError(
                f"{describe(self)}: getImage(level) is not supported by a TextureCubeMap "
                "(Java3D: UnsupportedOperationException): use getImage(level, face)"
            )
        level, face = args
        self._check_cap(self.ALLOW_IMAGE_READ, "getImage")
        face = self._face("getImage", face)
        if self._faces is None:
            return None
        level = integer(self, "getImage", level)
        levels = self._faces[face]
        if not 0 <= level < len(levels):
            raise IndexError(
                f"{describe(self)}: getImage: mipmap level {level} is out of range 0..{len(levels) - 1}"
            )
        return levels[level]

    def get_images(self, *args):
        """Java3D ``getImages(face)``: a list of that face's level images (None where unset), or None
        without size.  Raises as :meth:`get_image`; NotImplementedError for ``getImages()``."""
        if len(args) != 1:
            raise NotImplementedError(
                f"{describe(self)}: getImages() is not supported by a TextureCubeMap "
                "(Java3D: UnsupportedOperationException): use getImages(face)"
            )
        self._check_cap(self.ALLOW_IMAGE_READ, "getImages")
        if self._faces is None:
            return None
        return list(self._faces[self._face("getImages", args[0])])

    def _level_image(self, level: int, layer: int = 0):
        faces = self._faces
        if faces is None or not 0 <= layer < 6 or not 0 <= level < len(faces[layer]):
            return None
        ic = faces[layer][level]
        if ic is None or ic._image is None:
            return None
        return ic, ic._image

    @python_only
    def render_data(self) -> dict:
        """Java3D ``TextureCubeMapRetained`` state, for the renderer: Texture's, with ``target`` ``"cube"``,
        ``faces`` (six tuples of level ImageComponent2Ds, POSITIVE_X first) and ``images`` (POSITIVE_X's)."""
        data = super().render_data()
        faces = tuple(tuple(face) for face in self._faces or ())
        data["faces"] = faces
        data["images"] = faces[0] if faces else ()
        return data
