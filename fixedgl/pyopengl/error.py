"""``OpenGL.error`` for fixedgl: PyOpenGL's exception classes, with fixedgl's own where it raises them.

``GLError`` is fixedgl's (what a failing call raises); ``GLUTError`` is the one fixedgl's GLUT
raises; ``NullFunctionError`` is raised by calling a function fixedgl does not provide
(:class:`NullFunction`). ``Error`` is the base of GLError: PyOpenGL's own ``OpenGL.error.Error``
when PyOpenGL was importable as fixedgl loaded, else fixedgl's stand-in base.
"""

from __future__ import annotations

from ctypes import ArgumentError
from typing import Any, NoReturn

from fixedgl.errors import GLError
from fixedgl.glut import GLUTError

# GLError's base below Exception: PyOpenGL's Error, or the stand-in errors.py defines without it.
Error: type[Exception] = GLError.__mro__[GLError.__mro__.index(Exception) - 1]


class NoContext(Error):
    """A GL call made with no current context (PyOpenGL's CONTEXT_CHECKING); fixedgl always has one."""


class CopyError(Error):
    """An argument that would need copying under PyOpenGL's ERROR_ON_COPY (accepted, never raised)."""


class NullFunctionError(Error):
    """A call of a GL function that is not available (PyOpenGL's error for a null entry point)."""


class GLUError(Error):
    """A GLU error, as PyOpenGL raises them."""


GLerror = GLError
GLUerror = GLUError
GLUTerror = GLUTError


class NullFunction:
    """A GL function fixedgl does not provide, as PyOpenGL gives an unavailable one: falsy, so
    ``if glGenBuffersARB:`` takes the fallback, and calling it raises :class:`NullFunctionError`."""

    def __init__(self, name: str, why: str) -> None:
        self.__name__ = self.__qualname__ = name
        self.why = why

    def __bool__(self) -> bool:
        return False

    def __call__(self, *args: Any, **kwargs: Any) -> NoReturn:
        error = NullFunctionError(f"Attempt to call an undefined function {self.__name__}, "
                                  f"check for bool({self.__name__}) before calling: {self.why}")
        error.name = self.__name__  # the function, for ``fixedgl run``'s report
        raise error

    def __repr__(self) -> str:
        return f"<null GL function {self.__name__}>"


__all__ = [
    "ArgumentError", "CopyError", "Error", "GLError", "GLUError", "GLUTError", "GLUTerror", "GLUerror",
    "GLerror", "NoContext", "NullFunction", "NullFunctionError",
]
