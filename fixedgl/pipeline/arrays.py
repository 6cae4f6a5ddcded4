"""Client-side vertex arrays: the pointers' state and reading vertices out of them (GL 2.1 2.8)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert

ARRAY_DTYPES: dict[int, np.dtype] = {
    gl.GL_BYTE: np.dtype(np.int8), gl.GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    gl.GL_SHORT: np.dtype(np.int16), gl.GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    gl.GL_INT: np.dtype(np.int32), gl.GL_UNSIGNED_INT: np.dtype(np.uint32),
    gl.GL_FLOAT: np.dtype(np.float32), gl.GL_DOUBLE: np.dtype(np.float64),
}
SIGNED_BITS = {gl.GL_BYTE: 8, gl.GL_SHORT: 16, gl.GL_INT: 32}
UNSIGNED_BITS = {gl.GL_UNSIGNED_BYTE: 8, gl.GL_UNSIGNED_SHORT: 16, gl.GL_UNSIGNED_INT: 32}


@dataclass
class ArrayPointer:
    """One client array: its layout and the caller's data (kept as bytes, read on draw)."""

    size: int
    type: int
    stride: int = 0
    data: np.ndarray | None = None  # uint8 view of the caller's memory
    enabled: bool = False
    normalized: bool = False  # colors and normals map integers to [-1, 1] / [0, 1]

    def read(self, indices: np.ndarray) -> np.ndarray:
        """(len(indices), size) float64 values of the given elements."""
        dtype = ARRAY_DTYPES[self.type]
        element = dtype.itemsize * self.size
        stride = self.stride or element
        assert self.data is not None
        count = int(indices.max()) + 1 if len(indices) else 0
        needed = (count - 1) * stride + element if count else 0
        if needed > len(self.data):
            raise ValueError(f"vertex array holds {len(self.data)} bytes; drawing element {count - 1} "
                             f"needs {needed}")
        elements = np.lib.stride_tricks.as_strided(self.data, shape=(count, element), strides=(stride, 1),
                                                   writeable=False)
        chosen = elements[indices[0]:indices[0] + len(indices)] if _is_range(indices) else elements[indices]
        raw = np.ascontiguousarray(chosen).view(dtype).reshape(len(indices), self.size)
        values = raw.astype(np.float64)
        if self.normalized and self.type in SIGNED_BITS:
            values = (2.0 * values + 1.0) / (2.0 ** SIGNED_BITS[self.type] - 1.0)
        elif self.normalized and self.type in UNSIGNED_BITS:
            values = values / (2.0 ** UNSIGNED_BITS[self.type] - 1.0)
        return values


def _is_range(indices: np.ndarray) -> bool:
    """Consecutive indices (glDrawArrays): read a slice instead of gathering."""
    return len(indices) > 0 and indices[-1] - indices[0] == len(indices) - 1 and bool(
        np.all(np.diff(indices) == 1))


def as_bytes(call: str, data: Any, dtype: np.dtype) -> np.ndarray:
    """The caller's array as a uint8 view; lists and scalars are converted to ``dtype`` first."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, dtype=np.uint8)
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, str) or data is None:
        raise TypeError(f"{call}: expected an array, a sequence of numbers or bytes, got {data!r}")
    values = convert.numeric_array(call, data, "a sequence of numbers")
    return np.ascontiguousarray(values.astype(dtype)).reshape(-1).view(np.uint8)


@dataclass
class ClientArrays:
    """GL_CLIENT_VERTEX_ARRAY_BIT state."""

    vertex: ArrayPointer = field(default_factory=lambda: ArrayPointer(4, gl.GL_FLOAT))
    normal: ArrayPointer = field(default_factory=lambda: ArrayPointer(3, gl.GL_FLOAT, normalized=True))
    color: ArrayPointer = field(default_factory=lambda: ArrayPointer(4, gl.GL_FLOAT, normalized=True))
    texcoord: ArrayPointer = field(default_factory=lambda: ArrayPointer(4, gl.GL_FLOAT))
    edge_flag: ArrayPointer = field(default_factory=lambda: ArrayPointer(1, gl.GL_UNSIGNED_BYTE))

    def by_capability(self) -> dict[int, ArrayPointer]:
        return {gl.GL_VERTEX_ARRAY: self.vertex, gl.GL_NORMAL_ARRAY: self.normal,
                gl.GL_COLOR_ARRAY: self.color, gl.GL_TEXTURE_COORD_ARRAY: self.texcoord,
                gl.GL_EDGE_FLAG_ARRAY: self.edge_flag}
