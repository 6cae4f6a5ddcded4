"""``OpenGL.arrays.vbo`` for fixedgl: PyOpenGL's ``VBO`` wrapper over fixedgl's buffer objects.

``VBO(data)`` holds a numpy array; ``bind()`` (or ``with vbo:``) generates the buffer on first use,
binds it to its target and uploads the data with ``glBufferData`` (later slice assignments with
``glBufferSubData``); ``unbind()`` binds 0. Passed where GL takes a pointer, a bound VBO is the
byte offset 0 and ``vbo + 12`` the offset 12: both are ``c_void_p`` of that value, the form GL
functions take a buffer offset in (PyOpenGL's array handlers turn them into the same pointer).
The GL functions are fixedgl's core ``glGenBuffers`` / ``glBindBuffer`` / ``glBufferData`` ...,
looked up when first used.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.pyopengl.arrays.arraydatatype import ArrayDatatype
from fixedgl.pyopengl.error import NullFunctionError


def _gl(name: str) -> Any:
    from fixedgl.pyopengl.modules import core_function

    function = core_function(name)
    if function is None:
        raise NullFunctionError(f"OpenGL.arrays.vbo needs {name}, which fixedgl does not provide yet")
    return function


def _constant(value: Any) -> int:
    """A target or usage given as a GL constant or by name (``"GL_STATIC_DRAW"``, ``"..._ARB"``)."""
    if isinstance(value, bytes):
        value = value.decode()
    if isinstance(value, str):
        name = value.removesuffix("_ARB")
        if not hasattr(gl, name):
            raise ValueError(f"VBO: {value!r} is not a GL constant")
        return getattr(gl, name)
    return value


class VBO(ctypes.c_void_p):
    """A buffer object holding ``data`` (PyOpenGL's ``OpenGL.arrays.vbo.VBO``); as a pointer, offset 0."""

    def __init__(self, data: Any, usage: Any = "GL_DYNAMIC_DRAW", target: Any = "GL_ARRAY_BUFFER",
                 size: int | None = None) -> None:
        super().__init__(None)
        self.usage = _constant(usage)
        self.target = _constant(target)
        self.buffers: list[int] = []
        self._copy_segments: list[tuple[int, int, np.ndarray]] = []
        self.set_array(data, size)

    def set_array(self, data: Any, size: int | None = None) -> None:
        """Replace the whole data (uploaded at the next ``bind``)."""
        self.data = None if data is None else ArrayDatatype.asArray(data)
        self.copied = False
        self.size = size if size is not None or self.data is None else int(self.data.nbytes)

    def __setitem__(self, index: slice, array: Any) -> None:
        """Change a slice of the data; a bound-before buffer gets it at the next ``bind``."""
        if index.step not in (None, 1):
            raise NotImplementedError("VBO: stepped slices are not supported")
        self.data[index] = array
        if self.copied:
            start, stop, _ = index.indices(len(self.data))
            row = int(self.data[0:1].nbytes)
            self._copy_segments.append((start * row, (stop - start) * row,
                                        np.ascontiguousarray(self.data[start:stop])))

    def __len__(self) -> int:
        return len(self.data)

    def __bool__(self) -> bool:  # the data's truth, not the (null) pointer's
        return len(self.data) > 0

    def __getattr__(self, key: str) -> Any:
        """Other attributes are the data array's (``vbo.shape``, ``vbo.dtype``), as in PyOpenGL."""
        if key in ("data", "usage", "target", "buffers", "copied", "_copy_segments", "size"):
            raise AttributeError(key)
        return getattr(self.data, key)

    def create_buffers(self) -> list[int]:
        if self.buffers:
            raise RuntimeError("VBO: the buffer was already created")
        self.buffers = [int(_gl("glGenBuffers")(1))]
        return self.buffers

    def copy_data(self) -> None:
        """Upload the data: all of it the first time, changed slices after."""
        if not self.copied:
            _gl("glBufferData")(self.target, self.size, self.data, self.usage)
            self.copied = True
            self._copy_segments.clear()
        while self._copy_segments:
            start, size, data = self._copy_segments.pop(0)
            _gl("glBufferSubData")(self.target, start, size, data)

    def bind(self) -> None:
        """Bind (creating the buffer on first use) and upload what changed."""
        if not self.buffers:
            self.create_buffers()
        _gl("glBindBuffer")(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self) -> None:
        _gl("glBindBuffer")(self.target, 0)

    def delete(self) -> None:
        if self.buffers:
            _gl("glDeleteBuffers")(1, [self.buffers.pop()])

    def __int__(self) -> int:
        """The buffer's name."""
        if not self.buffers:
            self.create_buffers()
        return self.buffers[0]

    def __add__(self, other: Any) -> VBOOffset:
        return VBOOffset(self, getattr(other, "offset", other))

    def __enter__(self) -> VBO:
        self.bind()
        return self

    def __exit__(self, *exc: Any) -> bool:
        self.unbind()
        return False


class VBOOffset(ctypes.c_void_p):
    """``vbo + offset``: a byte offset into a VBO, passed where GL takes a pointer."""

    def __init__(self, vbo: VBO, offset: int) -> None:
        if not isinstance(offset, int) or offset < 0:
            raise TypeError(f"VBO offsets are non-negative integers, got {offset!r}")
        super().__init__(offset)
        self.vbo = vbo
        self.offset = offset

    def __getattr__(self, key: str) -> Any:
        if key == "vbo":
            raise AttributeError(key)
        return getattr(self.vbo, key)

    def __add__(self, other: Any) -> VBOOffset:
        return VBOOffset(self.vbo, self.offset + getattr(other, "offset", other))


__all__ = ["VBO", "VBOOffset"]
