"""Java3D ``J3DBuffer``: a wrapper of the NIO buffer a by-reference GeometryArray reads (USE_NIO_BUFFER).

Java hands Java3D a ``java.nio.FloatBuffer`` / ``DoubleBuffer`` / ``ByteBuffer`` wrapped in a J3DBuffer.
Here the wrapped object is a numpy array (float32, float64, or uint8/int8 for colours) or anything numpy
reads without copying (bytes, bytearray, memoryview, array.array): the geometry reads it when it draws,
as Java3D reads the buffer, so changes made in an ``updateData`` call show.
"""

from __future__ import annotations

import numpy as np

from .._naming import JavaNames

__all__ = ["J3DBuffer"]

_BYTES = frozenset({np.dtype(np.uint8), np.dtype(np.int8)})


class J3DBuffer(JavaNames):
    """Java3D ``J3DBuffer(buffer)`` (``J3DBuffer()``: no buffer); ``getBuffer`` returns what was given."""

    def __init__(self, buffer=None) -> None:
        self._buffer = None
        self.set_buffer(buffer)

    def set_buffer(self, buffer) -> None:
        """Wrap ``buffer`` (None: none); a TypeError names what numpy cannot read as numbers."""
        if buffer is not None:
            try:
                array = np.asarray(buffer) if isinstance(buffer, np.ndarray) else np.frombuffer(buffer, np.uint8) \
                    if isinstance(buffer, (bytes, bytearray)) else np.asarray(memoryview(buffer))
            except (TypeError, ValueError) as exc:
                raise TypeError(f"J3DBuffer takes a numpy array or a buffer of numbers, got {buffer!r}") from exc
            if array.dtype.kind not in "fiu":
                raise TypeError(f"J3DBuffer: the buffer must hold numbers, got dtype {array.dtype}")
        self._buffer = buffer

    def get_buffer(self):
        return self._buffer

    def _flat(self) -> np.ndarray:
        """The buffer as a flat numpy array (a view where numpy can make one)."""
        b = self._buffer
        if isinstance(b, (bytes, bytearray)):
            return np.frombuffer(b, np.uint8)
        return (b if isinstance(b, np.ndarray) else np.asarray(memoryview(b))).reshape(-1)

    def _is_bytes(self) -> bool:
        return self._buffer is not None and self._flat().dtype in _BYTES
