"""The names PyOpenGL's ``OpenGL.GLUT`` has besides GLUT's own: the ctypes GL types and GL's type
enums, which a program importing only ``from OpenGL.GLUT import *`` may use (``fixedgl.GLUT``
star-imports them)."""

from fixedgl.constants import (  # noqa: F401
    GL_BYTE,
    GL_DOUBLE,
    GL_FALSE,
    GL_FLOAT,
    GL_INT,
    GL_SHORT,
    GL_TRUE,
    GL_UNSIGNED_BYTE,
    GL_UNSIGNED_INT,
    GL_UNSIGNED_SHORT,
)
from fixedgl.pyopengl._bytes import as_8_bit  # noqa: F401
from fixedgl.pyopengl.types import *  # noqa: F403
from fixedgl.pyopengl.types import __all__ as _types

__all__ = [*_types, "as_8_bit", "GL_BYTE", "GL_DOUBLE", "GL_FALSE", "GL_FLOAT", "GL_INT", "GL_SHORT",
           "GL_TRUE", "GL_UNSIGNED_BYTE", "GL_UNSIGNED_INT", "GL_UNSIGNED_SHORT"]
