"""Java3D ``RenderingAttributes``: depth and alpha tests, raster op, stencil, visibility."""

from __future__ import annotations

from ..._naming import java_property, python_only
from ...core._accessors import accessors, boolean, choice, init_from, int32, jfloat
from ...core.scene_graph_object import NodeComponent, describe
from ._colors import _fill

__all__ = ["RenderingAttributes"]


def _triple(obj, what, args) -> tuple:
    if len(args) == 1:
        args = tuple(args[0])
    if len(args) != 3:
        raise TypeError(f"{describe(obj)}: {what} takes 3 ints or one sequence of 3, got {len(args)} values")
    return args


_TESTS = ("ALWAYS", "NEVER", "EQUAL", "NOT_EQUAL", "LESS", "LESS_OR_EQUAL", "GREATER", "GREATER_OR_EQUAL")
_ROPS = (
    "ROP_CLEAR", "ROP_AND", "ROP_AND_REVERSE", "ROP_COPY", "ROP_AND_INVERTED", "ROP_NOOP", "ROP_XOR",
    "ROP_OR", "ROP_NOR", "ROP_EQUIV", "ROP_INVERT", "ROP_OR_REVERSE", "ROP_COPY_INVERTED", "ROP_OR_INVERTED",
    "ROP_NAND", "ROP_SET",
)  # fmt: skip
_STENCIL_OPS = choice(
    "STENCIL_KEEP", "STENCIL_ZERO", "STENCIL_REPLACE", "STENCIL_INCR", "STENCIL_DECR", "STENCIL_INVERT"
)
_TEST_FUNCTION = choice(*_TESTS)


class RenderingAttributes(NodeComponent):
    """Java3D ``RenderingAttributes``: depth, alpha and stencil tests, visibility, raster op.

    ``RenderingAttributes()`` has depth test and depth write on, alpha test
    ALWAYS with value 0.0, depth test LESS_OR_EQUAL, visible, vertex colours
    used, raster op off (ROP_COPY), stencil off with ops KEEP/KEEP/KEEP,
    function ALWAYS, reference 0 and masks ``~0`` (-1, as Java's int).
    ``(depth_enable, depth_write_enable, alpha_test_value, alpha_test_function)``
    and ``(..., visible, ignore_vertex_colors, raster_op_enable, raster_op)`` as
    in Java3D (or the same names as keywords).  Depth enable and depth write
    enable share ``ALLOW_DEPTH_ENABLE_READ`` (4) / ``ALLOW_DEPTH_ENABLE_WRITE`` (11);
    all stencil state shares ``ALLOW_STENCIL_ATTRIBUTES_READ`` / ``_WRITE``.

    Differences from Java3D
    -----------------------
    Test functions, raster ops and stencil ops are checked against their
    constants (IllegalArgumentException); Java3D stores any int.
    """

    ALLOW_ALPHA_TEST_VALUE_READ = 0
    ALLOW_ALPHA_TEST_VALUE_WRITE = 1
    ALLOW_ALPHA_TEST_FUNCTION_READ = 2
    ALLOW_ALPHA_TEST_FUNCTION_WRITE = 3
    ALLOW_DEPTH_ENABLE_READ = 4
    ALLOW_VISIBLE_READ = 5
    ALLOW_VISIBLE_WRITE = 6
    ALLOW_RASTER_OP_READ = 7
    ALLOW_RASTER_OP_WRITE = 8
    ALLOW_IGNORE_VERTEX_COLORS_READ = 9
    ALLOW_IGNORE_VERTEX_COLORS_WRITE = 10
    ALLOW_DEPTH_ENABLE_WRITE = 11
    ALLOW_DEPTH_TEST_FUNCTION_READ = 12
    ALLOW_DEPTH_TEST_FUNCTION_WRITE = 13
    ALLOW_STENCIL_ATTRIBUTES_READ = 14
    ALLOW_STENCIL_ATTRIBUTES_WRITE = 15
    ALWAYS, NEVER, EQUAL, NOT_EQUAL, LESS, LESS_OR_EQUAL, GREATER, GREATER_OR_EQUAL = range(8)
    (
        ROP_CLEAR, ROP_AND, ROP_AND_REVERSE, ROP_COPY, ROP_AND_INVERTED, ROP_NOOP, ROP_XOR, ROP_OR,
        ROP_NOR, ROP_EQUIV, ROP_INVERT, ROP_OR_REVERSE, ROP_COPY_INVERTED, ROP_OR_INVERTED, ROP_NAND, ROP_SET,
    ) = range(16)  # fmt: skip
    STENCIL_KEEP, STENCIL_ZERO, STENCIL_REPLACE, STENCIL_INCR, STENCIL_DECR, STENCIL_INVERT = range(1, 7)
    _READ_CAPS = (0, 2, 4, 5, 7, 9, 12, 14)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__()
        self._depth_buffer_enable = True
        self._depth_buffer_write_enable = True
        self._alpha_test_value = 0.0
        self._alpha_test_function = RenderingAttributes.ALWAYS
        self._depth_test_function = RenderingAttributes.LESS_OR_EQUAL
        self._visible = True
        self._ignore_vertex_colors = False
        self._raster_op_enable = False
        self._raster_op = RenderingAttributes.ROP_COPY
        self._stencil_enable = False
        self._stencil_op = (self.STENCIL_KEEP,) * 3
        self._stencil_function = (self.ALWAYS, 0, ~0)
        self._stencil_write_mask = ~0
        params = (
            "depth_buffer_enable", "depth_buffer_write_enable", "alpha_test_value", "alpha_test_function",
            "visible", "ignore_vertex_colors", "raster_op_enable", "raster_op",
        )  # fmt: skip
        init_from(self, params, (0, 4, 8), args, kwargs)

    get_depth_buffer_enable, set_depth_buffer_enable = accessors(
        "depth_buffer_enable", "DEPTH_ENABLE", boolean, "whether the depth test is on"
    )
    get_depth_buffer_write_enable, set_depth_buffer_write_enable = accessors(
        "depth_buffer_write_enable", "DEPTH_ENABLE", boolean, "whether the depth buffer is written"
    )
    get_alpha_test_value, set_alpha_test_value = accessors(
        "alpha_test_value", "ALPHA_TEST_VALUE", jfloat, "the value the alpha test compares with"
    )
    get_alpha_test_function, set_alpha_test_function = accessors(
        "alpha_test_function", "ALPHA_TEST_FUNCTION", _TEST_FUNCTION, "the alpha test function"
    )
    get_depth_test_function, set_depth_test_function = accessors(
        "depth_test_function", "DEPTH_TEST_FUNCTION", _TEST_FUNCTION, "the depth test function"
    )
    get_visible, set_visible = accessors("visible", "VISIBLE", boolean, "whether the object is drawn")
    get_ignore_vertex_colors, set_ignore_vertex_colors = accessors(
        "ignore_vertex_colors", "IGNORE_VERTEX_COLORS", boolean, "whether per-vertex colours are ignored"
    )
    get_raster_op_enable, set_raster_op_enable = accessors(
        "raster_op_enable", "RASTER_OP", boolean, "whether the logical raster operation is on"
    )
    get_raster_op, set_raster_op = accessors(
        "raster_op", "RASTER_OP", choice(*_ROPS), "the raster operation"
    )
    get_stencil_enable, set_stencil_enable = accessors(
        "stencil_enable", "STENCIL_ATTRIBUTES", boolean, "whether the stencil test is on"
    )
    get_stencil_write_mask, set_stencil_write_mask = accessors(
        "stencil_write_mask", "STENCIL_ATTRIBUTES", int32, "the mask of stencil bits written"
    )

    def set_stencil_op(self, *ops) -> None:
        """Java3D ``setStencilOp``: the operations on stencil fail, depth fail and depth pass.

        Parameters
        ----------
        *ops
            ``(fail_op, z_fail_op, z_pass_op)`` or one sequence of the three, each one
            of STENCIL_KEEP, STENCIL_ZERO, STENCIL_REPLACE, STENCIL_INCR, STENCIL_DECR,
            STENCIL_INVERT.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_STENCIL_ATTRIBUTES_WRITE`` is not set.
        IllegalArgumentException
            If an operation is not one of the constants.
        """
        self._check_cap(self.ALLOW_STENCIL_ATTRIBUTES_WRITE, "setStencilOp")
        ops = _triple(self, "setStencilOp", ops)
        self._stencil_op = tuple(_STENCIL_OPS(self, "setStencilOp", op) for op in ops)
        self._changed()

    def get_stencil_op(self, ops=None):
        """Java3D ``getStencilOp(int[])``: ``(fail_op, z_fail_op, z_pass_op)``.

        Parameters
        ----------
        ops : list of int, optional
            Filled with the three operations when given.

        Returns
        -------
        tuple of int
            The operations (or ``ops``, filled).
        """
        self._check_cap(self.ALLOW_STENCIL_ATTRIBUTES_READ, "getStencilOp")
        return _fill(ops, self._stencil_op, tuple)

    def set_stencil_function(self, *params) -> None:
        """Java3D ``setStencilFunction``: the stencil test, its reference value and compare mask.

        Parameters
        ----------
        *params
            ``(function, ref_value, compare_mask)`` or one sequence of the three; the
            function is one of ALWAYS, NEVER, EQUAL, NOT_EQUAL, LESS, LESS_OR_EQUAL,
            GREATER, GREATER_OR_EQUAL.

        Raises
        ------
        CapabilityNotSetException
            If live or compiled and ``ALLOW_STENCIL_ATTRIBUTES_WRITE`` is not set.
        IllegalArgumentException
            If the function is not one of the constants.
        """
        what = "setStencilFunction"
        self._check_cap(self.ALLOW_STENCIL_ATTRIBUTES_WRITE, what)
        function, ref, mask = _triple(self, what, params)
        self._stencil_function = (
            _TEST_FUNCTION(self, what, function),
            int32(self, what, ref),
            int32(self, what, mask),
        )
        self._changed()

    def get_stencil_function(self, params=None):
        """Java3D ``getStencilFunction(int[])``: ``(function, ref_value, compare_mask)``.

        Parameters
        ----------
        params : list of int, optional
            Filled with the three values when given.

        Returns
        -------
        tuple of int
            The values (or ``params``, filled).
        """
        self._check_cap(self.ALLOW_STENCIL_ATTRIBUTES_READ, "getStencilFunction")
        return _fill(params, self._stencil_function, tuple)

    depth_buffer_enable = java_property("get_depth_buffer_enable", "set_depth_buffer_enable")
    depth_buffer_write_enable = java_property(
        "get_depth_buffer_write_enable", "set_depth_buffer_write_enable"
    )
    alpha_test_value = java_property("get_alpha_test_value", "set_alpha_test_value")
    alpha_test_function = java_property("get_alpha_test_function", "set_alpha_test_function")
    depth_test_function = java_property("get_depth_test_function", "set_depth_test_function")
    visible = java_property("get_visible", "set_visible")
    ignore_vertex_colors = java_property("get_ignore_vertex_colors", "set_ignore_vertex_colors")
    raster_op_enable = java_property("get_raster_op_enable", "set_raster_op_enable")
    raster_op = java_property("get_raster_op", "set_raster_op")
    stencil_enable = java_property("get_stencil_enable", "set_stencil_enable")
    stencil_write_mask = java_property("get_stencil_write_mask", "set_stencil_write_mask")
    stencil_op = java_property("get_stencil_op", "set_stencil_op")
    stencil_function = java_property("get_stencil_function", "set_stencil_function")

    # -- the render contract (scenegraph.render.extract) ----------------------------------------
    @python_only
    def render_data(self) -> dict:
        """Java3D ``RenderingAttributesRetained`` state, for the renderer.

        ``visible``, ``ignore_vertex_colors``, the depth (``depth_buffer_enable``,
        ``depth_buffer_write_enable``, ``depth_test_function``) and alpha tests (``alpha_test_function``,
        ``alpha_test_value``), read without capability checks (raster ops and stencil are not drawn).
        """
        return {"visible": self._visible, "ignore_vertex_colors": self._ignore_vertex_colors,
                "depth_buffer_enable": self._depth_buffer_enable,
                "depth_buffer_write_enable": self._depth_buffer_write_enable,
                "depth_test_function": self._depth_test_function,
                "alpha_test_function": self._alpha_test_function,
                "alpha_test_value": self._alpha_test_value}
