"""The ctypes types PyOpenGL names for GL's C types (``GLfloat``, ``GLfloat_3``, ``GLuint`` ...).

PyOpenGL defines them in ``OpenGL.raw.GL._types`` as the plain ctypes classes, and programs use
them to build arguments (``(GLfloat * 4)(1, 0, 0, 1)``, ``GLfloat_4(...)``) or to read sizes
(``sizeof(GLfloat)``); fixedgl's functions accept such ctypes arrays wherever PyOpenGL does.
"""

from __future__ import annotations

import ctypes

GLvoid = None
void = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLubyte = ctypes.c_ubyte
GLshort = ctypes.c_short
GLushort = ctypes.c_ushort
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLsizei = ctypes.c_uint  # PyOpenGL's choice (C has int)
GLulong = ctypes.c_ulong
GLfixed = ctypes.c_int32
GLclampx = ctypes.c_int32
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = GLcharARB = ctypes.c_char
GLhalfARB = GLhalfNV = ctypes.c_ushort
GLintptr = GLintptrARB = ctypes.c_ssize_t
GLsizeiptr = GLsizeiptrARB = ctypes.c_size_t
GLint64 = GLint64EXT = ctypes.c_int64
GLuint64 = GLuint64EXT = ctypes.c_uint64
GLhandle = GLhandleARB = ctypes.c_uint
GLvoidp = ctypes.c_void_p
size_t = ctypes.c_size_t
int32_t = ctypes.c_int32
int64_t = ctypes.c_int64
c_int = ctypes.c_int
sizeof = ctypes.sizeof

GLfloat_2 = GLfloat * 2
GLfloat_3 = GLfloat * 3
GLfloat_4 = GLfloat * 4
GLdouble_2 = GLdouble * 2
GLdouble_3 = GLdouble * 3
GLdouble_4 = GLdouble * 4
GLubyte_3 = GLubyte * 3

__all__ = [
    "GLbitfield", "GLboolean", "GLbyte", "GLchar", "GLcharARB", "GLclampd", "GLclampf", "GLclampx",
    "GLdouble", "GLdouble_2", "GLdouble_3", "GLdouble_4", "GLenum", "GLfixed", "GLfloat", "GLfloat_2",
    "GLfloat_3", "GLfloat_4", "GLhalfARB", "GLhalfNV", "GLhandle", "GLhandleARB", "GLint", "GLint64",
    "GLint64EXT", "GLintptr", "GLintptrARB", "GLshort", "GLsizei", "GLsizeiptr", "GLsizeiptrARB",
    "GLubyte", "GLubyte_3", "GLuint", "GLuint64", "GLuint64EXT", "GLulong", "GLushort", "GLvoid",
    "GLvoidp", "c_int", "int32_t", "int64_t", "size_t", "sizeof", "void",
]
