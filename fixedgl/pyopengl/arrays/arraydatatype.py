"""PyOpenGL's ``ArrayDatatype`` and its typed classes (``GLfloatArray``, ``GLuintArray`` ...).

PyOpenGL converts array arguments through these class methods, and programs call them too:
``ArrayDatatype.arrayByteCount(data)`` for ``glBufferData``'s size, ``GLfloatArray.asArray(seq)``,
``GLuintArray.zeros((n,))``, ``voidDataPointer(a)``. In fixedgl every array is a numpy array:
``asArray`` gives one of the class's type (any dtype for the untyped ``ArrayDatatype``), from
sequences, numpy arrays, ctypes arrays, ``array.array`` and bytes.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl._constant import Constant
from fixedgl.pyopengl import types as t

GL_HALF_FLOAT = Constant("GL_HALF_FLOAT", 0x140B)  # GL 3.0's (ARB_half_float_pixel), as PyOpenGL has it

# numpy dtype -> the GL type constant of that data (as PyOpenGL's ARRAY_TO_GL_TYPE_MAPPING).
GL_TYPE_OF_DTYPE = {
    "float32": gl.GL_FLOAT, "float64": gl.GL_DOUBLE, "int8": gl.GL_BYTE, "uint8": gl.GL_UNSIGNED_BYTE,
    "int16": gl.GL_SHORT, "uint16": gl.GL_UNSIGNED_SHORT, "int32": gl.GL_INT, "uint32": gl.GL_UNSIGNED_INT,
    "int64": gl.GL_INT, "bool": gl.GL_INT, "float16": GL_HALF_FLOAT,
}


def _as_numpy(value: Any, dtype: Any = None) -> np.ndarray:
    if isinstance(value, (bytes, bytearray, memoryview)):
        return np.frombuffer(value, dtype=np.uint8 if dtype is None else dtype)
    if isinstance(value, str):
        raise TypeError(f"expected an array of numbers, got the string {value!r}")
    try:
        return np.asarray(value, dtype=dtype)
    except (TypeError, ValueError):
        raise TypeError(f"expected an array of numbers, got {value!r}") from None


class DataPointer(ctypes.c_void_p):
    """The address of a numpy array's data, holding the array: it stays valid while the pointer
    lives, and fixedgl's functions can read the data from ``.array`` instead of the raw address."""

    def __init__(self, array: np.ndarray) -> None:
        super().__init__(int(array.ctypes.data))
        self.array = array


class ArrayDatatype:
    """The untyped array class: ``asArray`` keeps the value's own element type."""

    baseType: Any = None  # noqa: N815 - PyOpenGL's attribute names
    typeConstant: int | None = None  # noqa: N815
    dtype: Any = None

    @classmethod
    def asArray(cls, value: Any, typeCode: int | None = None) -> np.ndarray:  # noqa: N802, N803
        """``value`` as a numpy array of this class's type (or of ``typeCode``'s)."""
        dtype = cls.dtype if typeCode is None else GL_CONSTANT_TO_ARRAY_TYPE[typeCode].dtype
        return _as_numpy(value, dtype)

    @classmethod
    def arraySize(cls, value: Any, typeCode: int | None = None) -> int:  # noqa: N802, N803
        """The number of elements."""
        return int(cls.asArray(value, typeCode).size)

    @classmethod
    def arrayByteCount(cls, value: Any) -> int:  # noqa: N802
        """The size in bytes (``glBufferData``'s size)."""
        return int(cls.asArray(value).nbytes)

    @classmethod
    def unitSize(cls, value: Any, typeCode: int | None = None) -> int:  # noqa: N802, N803
        """The size of one element in bytes."""
        return int(cls.asArray(value, typeCode).itemsize)

    @classmethod
    def dimensions(cls, value: Any) -> tuple[int, ...]:
        return tuple(cls.asArray(value).shape)

    @classmethod
    def zeros(cls, dims: Any, typeCode: int | None = None) -> np.ndarray:  # noqa: N803
        dtype = cls.dtype if typeCode is None else GL_CONSTANT_TO_ARRAY_TYPE[typeCode].dtype
        return np.zeros(dims, dtype=dtype or np.float64)

    @classmethod
    def arrayToGLType(cls, value: Any) -> int:  # noqa: N802
        """The GL type constant of the array's elements."""
        dtype = cls.asArray(value).dtype
        if dtype.name not in GL_TYPE_OF_DTYPE:
            raise TypeError(f"no GL type for arrays of {dtype}")
        return GL_TYPE_OF_DTYPE[dtype.name]

    @classmethod
    def dataPointer(cls, value: Any) -> int:  # noqa: N802
        """The address of the data; as with PyOpenGL, a converted copy lives only as long as the
        caller keeps the array, so pass a contiguous numpy array to keep the address valid."""
        return int(np.ascontiguousarray(cls.asArray(value)).ctypes.data)

    @classmethod
    def voidDataPointer(cls, value: Any) -> DataPointer:  # noqa: N802
        """The data's address as a ``c_void_p`` that keeps the array (``.array``) alive and findable."""
        array = np.ascontiguousarray(cls.asArray(value))
        return DataPointer(array)

    @classmethod
    def typedPointer(cls, value: Any) -> Any:  # noqa: N802
        base = cls.baseType or np.ctypeslib.as_ctypes_type(cls.asArray(value).dtype)
        return ctypes.cast(cls.dataPointer(value), ctypes.POINTER(base))


def _typed(name: str, base: Any, constant: int | None, dtype: Any) -> type[ArrayDatatype]:
    return type(name, (ArrayDatatype,), {
        "__doc__": f"Arrays of {base.__name__ if base else 'pointers'} ({np.dtype(dtype).name}).",
        "baseType": base, "typeConstant": constant, "dtype": np.dtype(dtype)})


GLfloatArray = _typed("GLfloatArray", t.GLfloat, gl.GL_FLOAT, np.float32)
GLclampfArray = _typed("GLclampfArray", t.GLclampf, gl.GL_FLOAT, np.float32)
GLdoubleArray = _typed("GLdoubleArray", t.GLdouble, gl.GL_DOUBLE, np.float64)
GLclampdArray = _typed("GLclampdArray", t.GLclampd, gl.GL_DOUBLE, np.float64)
GLfloat16Array = _typed("GLfloat16Array", t.GLushort, GL_HALF_FLOAT, np.float16)
GLbyteArray = _typed("GLbyteArray", t.GLbyte, gl.GL_BYTE, np.int8)
GLcharArray = GLcharARBArray = _typed("GLcharArray", t.GLchar, gl.GL_BYTE, np.int8)
GLubyteArray = GLbooleanArray = _typed("GLubyteArray", t.GLubyte, gl.GL_UNSIGNED_BYTE, np.uint8)
GLshortArray = _typed("GLshortArray", t.GLshort, gl.GL_SHORT, np.int16)
GLushortArray = _typed("GLushortArray", t.GLushort, gl.GL_UNSIGNED_SHORT, np.uint16)
GLintArray = _typed("GLintArray", t.GLint, gl.GL_INT, np.int32)
GLsizeiArray = _typed("GLsizeiArray", t.GLsizei, gl.GL_INT, np.int32)
GLuintArray = _typed("GLuintArray", t.GLuint, gl.GL_UNSIGNED_INT, np.uint32)
GLenumArray = _typed("GLenumArray", t.GLenum, gl.GL_UNSIGNED_INT, np.uint32)
GLint64Array = _typed("GLint64Array", t.GLint64, None, np.int64)
GLuint64Array = _typed("GLuint64Array", t.GLuint64, None, np.uint64)
GLintptrArray = _typed("GLintptrArray", t.GLintptr, None, np.intp)
GLsizeiptrArray = _typed("GLsizeiptrArray", t.GLsizeiptr, None, np.uintp)
GLvoidpArray = _typed("GLvoidpArray", t.GLvoidp, None, np.uintp)

# GL type constant -> array class (PyOpenGL's GL_CONSTANT_TO_ARRAY_TYPE).
GL_CONSTANT_TO_ARRAY_TYPE: dict[int, type[ArrayDatatype]] = {
    gl.GL_FLOAT: GLfloatArray, gl.GL_DOUBLE: GLdoubleArray, GL_HALF_FLOAT: GLfloat16Array,
    gl.GL_BYTE: GLbyteArray, gl.GL_UNSIGNED_BYTE: GLubyteArray, gl.GL_SHORT: GLshortArray,
    gl.GL_UNSIGNED_SHORT: GLushortArray, gl.GL_INT: GLintArray, gl.GL_UNSIGNED_INT: GLuintArray,
}


def buffer_offset(value: Any) -> ctypes.c_void_p | None:
    """``value`` as a byte offset into a bound buffer when it is a Python int, else None."""
    return ctypes.c_void_p(value) if type(value) is int else None


def as_offset_or_array(value: Any, typeCode: int | None = None) -> Any:  # noqa: N803
    """An int as a buffer offset, anything else as an array (of ``typeCode``'s type if given)."""
    offset = buffer_offset(value)
    return offset if offset is not None else ArrayDatatype.asArray(value, typeCode)


__all__ = [
    "ArrayDatatype", "DataPointer", "GL_CONSTANT_TO_ARRAY_TYPE", "GLbooleanArray", "GLbyteArray",
    "GLcharARBArray", "GLcharArray", "GLclampdArray", "GLclampfArray", "GLdoubleArray", "GLenumArray",
    "GLfloat16Array", "GLfloatArray", "GLint64Array", "GLintArray", "GLintptrArray", "GLshortArray",
    "GLsizeiArray", "GLsizeiptrArray", "GLubyteArray", "GLuint64Array", "GLuintArray", "GLushortArray",
    "GLvoidpArray", "as_offset_or_array", "buffer_offset",
]
