"""Client-side vertex arrays: the pointers' state and reading vertices out of them (GL 2.1 2.8).

An array's elements live in the caller's memory or, when a buffer object was bound to
GL_ARRAY_BUFFER at the gl*Pointer call, in that buffer from a byte offset on (GL 2.1 2.9.1);
either way they are read when a draw needs them.
"""

from __future__ import annotations

import copy
import ctypes
import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.pipeline.buffers import BufferObject
from fixedgl.state import MAX_TEXTURE_UNITS

ARRAY_DTYPES: dict[int, np.dtype] = {
    gl.GL_BYTE: np.dtype(np.int8), gl.GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    gl.GL_SHORT: np.dtype(np.int16), gl.GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    gl.GL_INT: np.dtype(np.int32), gl.GL_UNSIGNED_INT: np.dtype(np.uint32),
    gl.GL_FLOAT: np.dtype(np.float32), gl.GL_DOUBLE: np.dtype(np.float64),
}
SIGNED_BITS = {gl.GL_BYTE: 8, gl.GL_SHORT: 16, gl.GL_INT: 32}
UNSIGNED_BITS = {gl.GL_UNSIGNED_BYTE: 8, gl.GL_UNSIGNED_SHORT: 16, gl.GL_UNSIGNED_INT: 32}


@dataclass(frozen=True)
class ArrayPointer:
    """One client array: its layout and where its elements are. Immutable: a gl*Pointer call or
    an enable replaces it, so glPushClientAttrib saves references.

    ``client_data``: a uint8 view of the caller's memory (None: no client memory); ``buffer``:
    the buffer object sourcing the array (its elements start ``offset`` bytes in).
    """

    size: int
    type: int
    stride: int = 0
    client_data: np.ndarray | None = None
    enabled: bool = False
    normalized: bool = False  # colors and normals map integers to [-1, 1] / [0, 1]
    buffer: BufferObject | None = None
    offset: int = 0

    @property
    def data(self) -> np.ndarray | None:
        """The bytes the first element starts at (None: nothing to read)."""
        if self.buffer is not None:
            return self.buffer.data[self.offset:]
        return self.client_data

    @property
    def buffer_name(self) -> int:
        return 0 if self.buffer is None else self.buffer.name

    @property
    def pointer(self) -> int:
        """What glGetPointerv returns: the client memory's address, else ``offset`` (into the buffer;
        once the buffer is deleted, an address with nothing fixedgl can read behind it)."""
        if self.client_data is not None:
            return int(self.client_data.__array_interface__["data"][0])
        return self.offset

    def read(self, indices: np.ndarray) -> np.ndarray:
        """(len(indices), size) float64 values of the given elements."""
        dtype = ARRAY_DTYPES[self.type]
        element = dtype.itemsize * self.size
        stride = self.stride or element
        data = self.data
        assert data is not None
        count = int(indices.max()) + 1 if len(indices) else 0
        needed = (count - 1) * stride + element if count else 0
        if needed > len(data):
            raise ValueError(f"vertex array holds {len(data)} bytes; drawing element {count - 1} "
                             f"needs {needed}")
        elements = np.lib.stride_tricks.as_strided(data, shape=(count, element), strides=(stride, 1),
                                                   writeable=False)
        chosen = elements[indices[0]:indices[0] + len(indices)] if _is_range(indices) else elements[indices]
        raw = np.ascontiguousarray(chosen).view(dtype).reshape(len(indices), self.size)
        values = raw.astype(np.float64)
        if self.normalized and self.type in SIGNED_BITS:
            values = (2.0 * values + 1.0) / (2.0 ** SIGNED_BITS[self.type] - 1.0)
        elif self.normalized and self.type in UNSIGNED_BITS:
            values = values / (2.0 ** UNSIGNED_BITS[self.type] - 1.0)
        return values

    @property
    def readable(self) -> bool:
        """Enabled, with elements to read."""
        return self.enabled and self.data is not None


def _is_range(indices: np.ndarray) -> bool:
    """Consecutive indices (glDrawArrays): read a slice instead of gathering."""
    return len(indices) > 0 and indices[-1] - indices[0] == len(indices) - 1 and bool(
        np.all(np.diff(indices) == 1))


def as_bytes(call: str, data: Any, dtype: np.dtype, size: int | None = None) -> np.ndarray:
    """The caller's array as a uint8 view; lists and scalars are converted to ``dtype`` first.
    A ctypes pointer (``c_void_p``, ``ArrayDatatype.voidDataPointer``, ``POINTER(T)``) is read
    as C reads it: ``size`` bytes at its address."""
    if isinstance(data, (ctypes.c_void_p, ctypes._Pointer)):  # noqa: SLF001 - ctypes' pointer base
        address = ctypes.cast(data, ctypes.c_void_p).value
        if not address or size is None:
            raise TypeError(f"{call}: a pointer needs a size and a non-null address, got {data!r}")
        return np.frombuffer((ctypes.c_ubyte * size).from_address(address), dtype=np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(data, dtype=np.uint8)
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, str) or data is None:
        raise TypeError(f"{call}: expected an array, a sequence of numbers or bytes, got {data!r}")
    if hasattr(data, "_type_") or hasattr(data, "_length_"):  # a ctypes array
        return np.frombuffer(memoryview(data).cast("B"), dtype=np.uint8)
    values = convert.numeric_array(call, data, "a sequence of numbers")
    return np.ascontiguousarray(values.astype(dtype)).reshape(-1).view(np.uint8)


def byte_offset(call: str, pointer: Any) -> int | None:
    """``pointer`` as a byte offset into a bound buffer, as PyOpenGL passes one (None, an int, a
    ctypes c_void_p); None when it is data instead."""
    if pointer is None:
        return 0
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    if isinstance(pointer, (int, np.integer)) and not isinstance(pointer, (bool, np.bool_)):
        if pointer < 0:
            raise ValueError(f"{call}: negative buffer offset {pointer}")
        return int(pointer)
    return None


def _texcoord_arrays() -> tuple[ArrayPointer, ...]:
    return (ArrayPointer(4, gl.GL_FLOAT),) * MAX_TEXTURE_UNITS


@dataclass
class ClientArrays:
    """GL_CLIENT_VERTEX_ARRAY_BIT state: the arrays, each an immutable :class:`ArrayPointer` that
    calls replace (:meth:`replace`), and the client active texture unit, which selects the
    texture coordinate array "texcoord" names (glClientActiveTexture). Initial values: GL 2.1
    tables 6.6-6.8."""

    vertex: ArrayPointer = field(default_factory=lambda: ArrayPointer(4, gl.GL_FLOAT))
    normal: ArrayPointer = field(default_factory=lambda: ArrayPointer(3, gl.GL_FLOAT, normalized=True))
    color: ArrayPointer = field(default_factory=lambda: ArrayPointer(4, gl.GL_FLOAT, normalized=True))
    secondary_color: ArrayPointer = field(
        default_factory=lambda: ArrayPointer(3, gl.GL_FLOAT, normalized=True))
    fog_coord: ArrayPointer = field(default_factory=lambda: ArrayPointer(1, gl.GL_FLOAT))
    index: ArrayPointer = field(default_factory=lambda: ArrayPointer(1, gl.GL_FLOAT))
    texcoords: tuple[ArrayPointer, ...] = field(default_factory=_texcoord_arrays)  # one per unit
    edge_flag: ArrayPointer = field(default_factory=lambda: ArrayPointer(1, gl.GL_UNSIGNED_BYTE))
    client_active_texture: int = 0

    def pointer(self, name: str) -> ArrayPointer:
        """The array ``name`` (a field; "texcoord": the client active unit's)."""
        if name == "texcoord":
            return self.texcoords[self.client_active_texture]
        return getattr(self, name)

    def by_capability(self) -> dict[int, ArrayPointer]:
        return {cap: self.pointer(name) for cap, name in CAPABILITY_ARRAYS.items()}

    def replace(self, name: str, **changes: Any) -> None:
        """Replace the array ``name`` (as :meth:`pointer` names it) by a copy with ``changes``."""
        replaced = dataclasses.replace(self.pointer(name), **changes)
        if name == "texcoord":
            unit = self.client_active_texture
            self.texcoords = (*self.texcoords[:unit], replaced, *self.texcoords[unit + 1:])
        else:
            setattr(self, name, replaced)

    def snapshot(self) -> ClientArrays:
        """A copy to restore later (glPushClientAttrib): every field is immutable."""
        return copy.copy(self)

    def unbind(self, buffer: BufferObject) -> None:
        """Detach ``buffer`` (being deleted) from every array it sources; as in Mesa, the offset
        stays as the array's pointer."""

        def detached(pointer: ArrayPointer) -> ArrayPointer:
            if pointer.buffer is not buffer:
                return pointer
            return dataclasses.replace(pointer, buffer=None, client_data=None)

        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if isinstance(value, ArrayPointer):
                setattr(self, f.name, detached(value))
        self.texcoords = tuple(detached(p) for p in self.texcoords)


# glEnableClientState arrays and the ClientArrays field of each.
CAPABILITY_ARRAYS = {
    gl.GL_VERTEX_ARRAY: "vertex", gl.GL_NORMAL_ARRAY: "normal", gl.GL_COLOR_ARRAY: "color",
    gl.GL_SECONDARY_COLOR_ARRAY: "secondary_color", gl.GL_FOG_COORD_ARRAY: "fog_coord",
    gl.GL_INDEX_ARRAY: "index", gl.GL_TEXTURE_COORD_ARRAY: "texcoord", gl.GL_EDGE_FLAG_ARRAY: "edge_flag",
}
