"""Box: Java3D's ``com.sun.j3d.utils.geometry.Box``."""

from __future__ import annotations

from .primitive import BOX, Primitive, bind_args, check_appearance, check_int, check_size
from ._geom_buffer import GeomBuffer

__all__ = ["Box"]

# Java's ``verts``: four corners per face, faces in part order FRONT, BACK, RIGHT, LEFT, TOP, BOTTOM.
_VERTS = (
    ((1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1)),  # front (+z)
    ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)),  # back (-z)
    ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)),  # right (+x)
    ((-1, -1, 1), (-1, 1, 1), (-1, 1, -1), (-1, -1, -1)),  # left (-x)
    ((1, 1, 1), (1, 1, -1), (-1, 1, -1), (-1, 1, 1)),  # top (+y)
    ((-1, -1, 1), (-1, -1, -1), (1, -1, -1), (1, -1, 1)),  # bottom (-y)
)
# Java's ``tcoords``: (s, t) per corner.
_TCOORDS = (
    ((1, 0), (1, 1), (0, 1), (0, 0)),
    ((1, 0), (1, 1), (0, 1), (0, 0)),
    ((1, 0), (1, 1), (0, 1), (0, 0)),
    ((1, 0), (1, 1), (0, 1), (0, 0)),
    ((1, 0), (1, 1), (0, 1), (0, 0)),
    ((0, 1), (0, 0), (1, 0), (1, 1)),
)
_NORMALS = ((0, 0, 1), (0, 0, -1), (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0))

_OVERLOADS = (
    (),
    ("xdim", "ydim", "zdim", "appearance"),
    ("xdim", "ydim", "zdim", "primflags", "appearance"),
    ("xdim", "ydim", "zdim", "primflags", "appearance", "num_tex_unit"),
)
_DEFAULTS = {
    "xdim": 1.0, "ydim": 1.0, "zdim": 1.0, "primflags": Primitive.GENERATE_NORMALS,
    "appearance": None, "num_tex_unit": 1,
}  # fmt: skip


class Box(Primitive):
    """Java3D ``Box``: an axis-aligned box centred at the origin, six Shape3D faces.

    Constructors (Java's overloads; keywords of the same names work too)::

        Box()                                    # 1 x 1 x 1 half-extents, GENERATE_NORMALS
        Box(xdim, ydim, zdim, appearance)        # GENERATE_NORMALS
        Box(xdim, ydim, zdim, primflags, appearance)
        Box(xdim, ydim, zdim, primflags, appearance, num_tex_unit)

    Parameters
    ----------
    xdim, ydim, zdim : float
        *Half*-extents: the box spans ``[-xdim, xdim] x [-ydim, ydim] x [-zdim, zdim]``
        (the default box is [-1, 1]^3).  Rounded to float32 like Java's float arguments.
    primflags : int
        OR of the :class:`Primitive` flags.  Default ``GENERATE_NORMALS``.
    appearance : Appearance or None
        Shared by the six faces; None gives the default lit grey appearance.
    num_tex_unit : int
        Length of each face geometry's texCoordSetMap (all entries map to the one
        texture coordinate set).  Default 1.

    Notes
    -----
    Each face is a :class:`TriangleStripArray` of 4 vertices (one strip: corners
    0, 1, 3, 2 of Java's face table), in part order FRONT (+z), BACK (-z),
    RIGHT (+x), LEFT (-x), TOP (+y), BOTTOM (-y); each face is its own cached
    geometry.  Texture coordinates wrap counter-clockwise from the back; the top
    and bottom faces read upright when tilted 90 degrees towards the viewer.

    ``GENERATE_NORMALS_INWARD`` only negates the normals, as in Java3D: the
    faces keep their outward (counter-clockwise from outside) winding, so
    with back-face culling an inward Box is still seen from outside.

    Differences from Java3D: negative or non-finite dimensions raise
    IllegalArgumentException (Java builds an inside-out box).

    Examples
    --------
    >>> box = Box(0.5, 0.25, 0.1, Primitive.GENERATE_NORMALS, None)
    >>> box.getShape(Box.TOP).getGeometry().getVertexCount()
    4
    """

    FRONT = 0
    BACK = 1
    RIGHT = 2
    LEFT = 3
    TOP = 4
    BOTTOM = 5
    _NUM_PARTS = 6
    _PART_NAMES = ("FRONT", "BACK", "RIGHT", "LEFT", "TOP", "BOTTOM")

    def __init__(self, *args, **kwargs) -> None:
        p = bind_args("Box", args, kwargs, _OVERLOADS, _DEFAULTS)
        xdim = check_size("Box", "xdim", p["xdim"])
        ydim = check_size("Box", "ydim", p["ydim"])
        zdim = check_size("Box", "zdim", p["zdim"])
        flags = check_int("Box", "primflags", p["primflags"])
        num_tex_unit = check_int("Box", "num_tex_unit", p["num_tex_unit"], minimum=1)
        appearance = check_appearance("Box", p["appearance"])
        super().__init__()
        self._xdim, self._ydim, self._zdim = xdim, ydim, zdim
        self._flags = flags
        self._num_tex_unit = num_tex_unit
        for face in range(6):
            geometry = self._part_geometry(
                BOX, xdim, ydim, zdim, face, face, lambda face=face: self._build_face(face), accumulate=False
            )
            self.add_child(self._new_part(geometry))
        self._finish(appearance)

    def _build_face(self, face: int) -> GeomBuffer:
        sign = -1.0 if self._flags & Primitive.GENERATE_NORMALS_INWARD else 1.0
        y_up = bool(self._flags & Primitive.GENERATE_TEXTURE_COORDS_Y_UP)
        nx, ny, nz = _NORMALS[face]
        gbuf = GeomBuffer(self._num_tex_unit)
        gbuf.begin(GeomBuffer.QUAD_STRIP)
        for corner in (0, 1, 3, 2):
            gbuf.normal3d(nx * sign, ny * sign, nz * sign)
            s, t = _TCOORDS[face][corner]
            gbuf.tex_coord2d(float(s), 1.0 - t if y_up else float(t))
            vx, vy, vz = _VERTS[face][corner]
            gbuf.vertex3d(vx * self._xdim, vy * self._ydim, vz * self._zdim)
        gbuf.end()
        return gbuf

    def get_xdimension(self) -> float:
        """The x half-extent, as Java's float (Java ``getXdimension``, Java3D 1.2.1)."""
        return self._xdim

    def get_ydimension(self) -> float:
        """The y half-extent, as Java's float (Java ``getYdimension``)."""
        return self._ydim

    def get_zdimension(self) -> float:
        """The z half-extent, as Java's float (Java ``getZdimension``)."""
        return self._zdim

    # snake_case spellings with the word break (their camelCase twins are getXDimension & co.)
    get_x_dimension = get_xdimension
    get_y_dimension = get_ydimension
    get_z_dimension = get_zdimension

    x_dimension = property(lambda self: self.get_xdimension(), doc="Read-only: get_xdimension().")
    y_dimension = property(lambda self: self.get_ydimension(), doc="Read-only: get_ydimension().")
    z_dimension = property(lambda self: self.get_zdimension(), doc="Read-only: get_zdimension().")
