"""The names PyOpenGL's ``OpenGL.GLU`` has besides GLU's own: its error classes and the ctypes
types of GLU's parameters (``fixedgl.GLU`` star-imports them)."""

from fixedgl.glu.quadrics import GLUQuadric
from fixedgl.pyopengl.error import (  # noqa: F401
    ArgumentError,
    Error,
    GLError,
    GLerror,
    GLUError,
    GLUerror,
    GLUTError,
    GLUTerror,
)
from fixedgl.pyopengl.types import GLboolean, GLdouble, GLenum, GLfloat, GLint, GLsizei, GLubyte, GLvoid  # noqa: F401

GLUquadricObj = GLUQuadric  # PyOpenGL's older name for a quadric

__all__ = ["ArgumentError", "Error", "GLError", "GLUError", "GLUTError", "GLUTerror", "GLUerror", "GLerror",
           "GLUquadricObj", "GLboolean", "GLdouble", "GLenum", "GLfloat", "GLint", "GLsizei", "GLubyte",
           "GLvoid"]
