"""Per-instance data of the Java3D draws: one buffer per pyrender primitive, refilled before each draw.

The Java3D program (``shaders/j3d.vert``) takes the world matrix, the eye-space normal matrix and the
normalize flag of what it draws as instanced vertex attributes (``inst_m``, ``normal_matrix``,
``inst_renormalize``).  So a primitive's draw is an
instanced draw of as many shapes as share it in one group of the frame (same primitive, style, lights
and fog: :func:`._forward.draw_frame`), one buffer upload and one draw call for all of them, and a
single shape is the same draw with one instance.

:class:`InstanceBuffers` owns those buffers: it points the primitive's vertex array object (made by
pyrender, :meth:`pyrender.Primitive._add_to_context`) at its buffer for the instance attributes (again
after pyrender uploads the primitive anew), uploads rows only when the buffer does not hold them, and
deletes the buffers of primitives that left the context.  A multitextured primitive's texture
coordinate sets (``PrimitiveStyle.unit_coords``, :mod:`._meshes`) are a second buffer of the same
primitive, attached the same way as per-vertex vec4 attributes (:meth:`InstanceBuffers.bind_coords`); so are the
GeometryArray vertex attributes a ShaderAppearance's program reads (``PrimitiveStyle.vertex_attrs``,
:meth:`InstanceBuffers.bind_vertex_attrs`).  The vertex array is left bound after a draw
(the frame unbinds it once, at its end).  Imported lazily, after the platform was
chosen (see :mod:`._renderer`).

Row layout (:data:`ROW_FLOATS` float32 per instance): the world matrix column by column (16, the
mat4 attribute's four vec4 columns), the normal matrix column by column (9, the mat3's three vec3
columns), the normalize flag (1), padding (2).
"""

from __future__ import annotations

import ctypes

import numpy as np
from OpenGL import GL
from OpenGL.raw.GL.VERSION.GL_1_5 import glBufferData as _raw_buffer_data
from OpenGL.raw.GL.VERSION.GL_1_5 import glBufferSubData as _raw_buffer_sub_data

__all__ = ["InstanceBuffers", "ROW_FLOATS", "instance_rows"]

ROW_FLOATS = 28
_ROW_BYTES = ROW_FLOATS * 4


def instance_rows(worlds32: np.ndarray, normals32: np.ndarray, renormalize: np.ndarray) -> np.ndarray:
    """The ``(N, ROW_FLOATS)`` float32 instance rows of ``N`` draws (see the module doc)."""
    n = len(worlds32)
    rows = np.zeros((n, ROW_FLOATS), np.float32)
    rows[:, 0:16] = worlds32.transpose(0, 2, 1).reshape(n, 16)
    rows[:, 16:25] = normals32.transpose(0, 2, 1).reshape(n, 9)
    rows[:, 25] = renormalize
    return rows


class _Buffer:
    """One primitive's instance buffer: its GL name, its capacity in bytes, the upload of the primitive
    whose vertex array reads from it (pyrender's list of the primitive's buffers, a new list at each
    upload), and which rows it holds."""

    __slots__ = ("name", "capacity", "upload", "rows", "start", "count")

    def __init__(self, name: int) -> None:
        self.name, self.capacity, self.upload = name, 0, None
        self.rows, self.start, self.count = None, 0, 0


class InstanceBuffers:
    """The instance buffer of each primitive the Java3D program draws (see the module doc)."""

    def __init__(self) -> None:
        self._buffers: dict = {}  # pyrender Primitive -> _Buffer
        self._coords: dict = {}  # pyrender Primitive -> _Buffer of its texture coordinate sets
        self._attrs: dict = {}  # pyrender Primitive -> _Buffer of its GeometryArray vertex attributes

    def bind_coords(self, prim, coords: np.ndarray, loc: int) -> None:
        """Bind ``prim``'s vertex array with its texture coordinate sets ``coords`` ((n, 4k) float32) as
        the vec4 attributes ``loc`` .. ``loc + k - 1``, uploaded once per upload of the primitive."""
        entry = self._coords.get(prim)
        if entry is None:
            entry = self._coords[prim] = _Buffer(int(GL.glGenBuffers(1)))
        GL.glBindVertexArray(prim._vaid)
        if entry.upload is prim._buffers:
            return
        data = np.ascontiguousarray(coords, np.float32)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, entry.name)
        _raw_buffer_data(GL.GL_ARRAY_BUFFER, data.nbytes, ctypes.c_void_p(data.ctypes.data), GL.GL_STATIC_DRAW)
        stride = data.shape[1] * 4
        for k in range(data.shape[1] // 4):
            GL.glEnableVertexAttribArray(loc + k)
            GL.glVertexAttribPointer(loc + k, 4, GL.GL_FLOAT, GL.GL_FALSE, stride, ctypes.c_void_p(16 * k))
            GL.glVertexAttribDivisor(loc + k, 0)
        entry.upload = prim._buffers

    def bind_vertex_attrs(self, prim, data: np.ndarray, sizes: tuple, loc: int) -> None:
        """Bind ``prim``'s vertex array with its vertex attributes ``data`` ((n, sum of sizes) float32, the
        attributes side by side) as the attributes ``loc`` .. ``loc + len(sizes) - 1``, of ``sizes``
        components each; the data is uploaded once per upload of the primitive, the pointers set at
        each call (another program drawing the primitive may have used those locations)."""
        entry = self._attrs.get(prim)
        if entry is None:
            entry = self._attrs[prim] = _Buffer(int(GL.glGenBuffers(1)))
        GL.glBindVertexArray(prim._vaid)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, entry.name)
        data = np.ascontiguousarray(data, np.float32)
        if entry.upload is not prim._buffers:
            _raw_buffer_data(GL.GL_ARRAY_BUFFER, data.nbytes, ctypes.c_void_p(data.ctypes.data), GL.GL_STATIC_DRAW)
            entry.upload = prim._buffers
        stride, offset = data.shape[1] * 4, 0
        for i, size in enumerate(sizes):
            GL.glEnableVertexAttribArray(loc + i)
            GL.glVertexAttribPointer(loc + i, size, GL.GL_FLOAT, GL.GL_FALSE, stride, ctypes.c_void_p(offset))
            GL.glVertexAttribDivisor(loc + i, 0)
            offset += 4 * size

    def draw_rows(self, prim, inst_loc: int, rows: np.ndarray, start: int, count: int) -> None:
        """Bind ``prim``'s vertex array with its instance attributes (at ``inst_loc`` ..
        ``inst_loc + 7``) reading ``rows[start:start + count]`` from its instance buffer.

        The rows are uploaded only when the buffer does not hold them already (the same rows array, a
        frame reusing the previous frame's work).  A primitive pyrender uploaded again (a new vertex
        array, perhaps under the old number) is told by its new list of buffers, and attached again."""
        entry = self._buffers.get(prim)
        if entry is None:
            entry = self._buffers[prim] = _Buffer(int(GL.glGenBuffers(1)))
        GL.glBindVertexArray(prim._vaid)
        if entry.upload is not prim._buffers:
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, entry.name)
            self._attach(inst_loc)
            entry.upload = prim._buffers
        elif entry.rows is rows and entry.start == start and entry.count == count:
            return
        else:
            GL.glBindBuffer(GL.GL_ARRAY_BUFFER, entry.name)
        data = rows[start:start + count]  # contiguous rows: a view
        address = ctypes.c_void_p(data.ctypes.data)
        if data.nbytes <= entry.capacity:
            _raw_buffer_sub_data(GL.GL_ARRAY_BUFFER, 0, data.nbytes, address)
        else:
            entry.capacity = max(data.nbytes, 2 * entry.capacity)
            _raw_buffer_data(GL.GL_ARRAY_BUFFER, entry.capacity, None, GL.GL_DYNAMIC_DRAW)
            _raw_buffer_sub_data(GL.GL_ARRAY_BUFFER, 0, data.nbytes, address)
        entry.rows, entry.start, entry.count = rows, start, count

    @staticmethod
    def _attach(inst_loc: int) -> None:
        """Point the bound vertex array's instance attributes at the bound GL_ARRAY_BUFFER."""
        # (location, components, offset in floats): inst_m's 4 columns, normal_matrix's 3, the flag
        layout = [(inst_loc + c, 4, 4 * c) for c in range(4)]
        layout += [(inst_loc + 4 + c, 3, 16 + 3 * c) for c in range(3)] + [(inst_loc + 7, 1, 25)]
        for location, size, offset in layout:
            GL.glEnableVertexAttribArray(location)
            GL.glVertexAttribPointer(location, size, GL.GL_FLOAT, GL.GL_FALSE, _ROW_BYTES,
                                     ctypes.c_void_p(4 * offset))
            GL.glVertexAttribDivisor(location, 1)

    def release_gone(self) -> None:
        """Delete the buffers of primitives that are no longer uploaded (their vertex array is gone)."""
        for buffers in (self._buffers, self._coords, self._attrs):
            gone = [prim for prim in buffers if prim._vaid is None]
            if gone:
                GL.glDeleteBuffers(len(gone), [buffers.pop(prim).name for prim in gone])

    def forget(self) -> None:
        """Forget every buffer without deleting it (its context is gone, or was reset: see sg_recover)."""
        self._buffers.clear()
        self._coords.clear()
        self._attrs.clear()

    def clear(self) -> None:
        """Delete every buffer (the context is current)."""
        for buffers in (self._buffers, self._coords, self._attrs):
            if buffers:
                GL.glDeleteBuffers(len(buffers), [entry.name for entry in buffers.values()])
            buffers.clear()
