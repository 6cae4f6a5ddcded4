"""GL errors: the error flag, PyOpenGL-compatible ``GLError``, and how a failing call reports.

A GL entry point that detects an error raises :class:`GLFailure` before it touches any state.
The entry-point wrapper (:func:`fixedgl.entry.entry_point`) catches it and hands it to the
context's :class:`ErrorFlag`, which behaves as Mesa plus PyOpenGL do together:

* the first error is recorded; later ones are dropped until ``glGetError`` reads the flag;
* with error checking on (the default, as in PyOpenGL) the error is read back at once and raised
  as :class:`GLError`; between ``glBegin`` and ``glEnd`` it stays pending and is raised by
  ``glEnd``, because PyOpenGL does not call ``glGetError`` inside a primitive;
* with checking off (``fixedgl.ERROR_CHECKING = False``, or PyOpenGL's ``OpenGL.ERROR_CHECKING``)
  it is only recorded.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any

from fixedgl import constants as gl

DESCRIPTIONS: dict[int, bytes] = {
    gl.GL_INVALID_ENUM: b"invalid enumerant",
    gl.GL_INVALID_VALUE: b"invalid value",
    gl.GL_INVALID_OPERATION: b"invalid operation",
    gl.GL_STACK_OVERFLOW: b"stack overflow",
    gl.GL_STACK_UNDERFLOW: b"stack underflow",
    gl.GL_OUT_OF_MEMORY: b"out of memory",
}

try:  # Be catchable as PyOpenGL's own error class when PyOpenGL is importable.
    from OpenGL.error import GLError as _PyOpenGLError
except Exception:  # noqa: BLE001 - no PyOpenGL, or no libGL behind it: stand alone.

    class _PyOpenGLError(Exception):  # type: ignore[no-redef]
        """Stand-in base class used when PyOpenGL cannot be imported."""

        def __init__(self, err=None, result=None, cArguments=None, baseOperation=None,  # noqa: N803
                     pyArgs=None, cArgs=None, description=None):  # noqa: N803
            super().__init__(err)
            self.err, self.result, self.cArguments = err, result, cArguments
            self.baseOperation, self.pyArgs, self.cArgs = baseOperation, pyArgs, cArgs
            self.description = description


class GLError(_PyOpenGLError):
    """A GL error raised after the call that caused it, as PyOpenGL raises them.

    Attributes follow PyOpenGL: ``err`` (the GL error code), ``description`` (bytes, as
    ``gluErrorString`` gives), ``baseOperation`` (the entry point), ``cArguments`` (its
    arguments). ``detail`` adds fixedgl's explanation of what was wrong.
    """

    def __init__(self, err: int, baseOperation: Callable[..., Any] | None,  # noqa: N803
                 arguments: tuple[Any, ...] = (), detail: str = "") -> None:
        super().__init__(err=err, result=None, cArguments=arguments, baseOperation=baseOperation,
                         pyArgs=arguments, cArgs=arguments, description=DESCRIPTIONS.get(err))
        self.detail = detail

    def __str__(self) -> str:
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        text = f"GLError(err={int(self.err)}, description={self.description!r}, baseOperation={name}"
        if self.cArguments:
            text += f", cArguments={tuple(self.cArguments)!r}"
        text += ")"
        return f"{text}: {self.detail}" if self.detail else text

    __repr__ = __str__


class GLFailure(Exception):
    """Raised inside an entry point to signal a GL error; never escapes to the user."""

    def __init__(self, code: int, detail: str = "") -> None:
        super().__init__(detail)
        self.code = code
        self.detail = detail


def invalid_enum(detail: str) -> GLFailure:
    return GLFailure(gl.GL_INVALID_ENUM, detail)


def invalid_value(detail: str) -> GLFailure:
    return GLFailure(gl.GL_INVALID_VALUE, detail)


def invalid_operation(detail: str) -> GLFailure:
    return GLFailure(gl.GL_INVALID_OPERATION, detail)


def error_checking_enabled() -> bool:
    """True unless ``fixedgl.ERROR_CHECKING`` or a real PyOpenGL's ``OpenGL.ERROR_CHECKING`` is off."""
    fixedgl = sys.modules["fixedgl"]
    if not getattr(fixedgl, "ERROR_CHECKING", True):
        return False
    pyopengl = sys.modules.get("OpenGL")
    return pyopengl is None or pyopengl is fixedgl or bool(getattr(pyopengl, "ERROR_CHECKING", True))


class ErrorFlag:
    """The GL error flag of one context (Mesa keeps only the first error until it is read)."""

    def __init__(self) -> None:
        self.code: int = gl.GL_NO_ERROR
        self._pending: GLError | None = None

    def record(self, error: GLError) -> None:
        if self.code == gl.GL_NO_ERROR:
            self.code = error.err
            self._pending = error

    def take(self) -> int:
        """Read and clear the flag, as ``glGetError`` does."""
        code, self.code, self._pending = self.code, gl.GL_NO_ERROR, None
        return code

    def raise_pending(self, reported_by: Callable[..., Any] | None = None) -> None:
        """Read the flag as PyOpenGL's error checker does, raising what it held.

        ``reported_by`` names the call that read the flag when it is not the one that failed
        (glEnd reports errors from inside the primitive).
        """
        if self.code == gl.GL_NO_ERROR or not error_checking_enabled():
            return
        error = self._pending
        self.take()
        assert error is not None
        if reported_by is not None and reported_by is not error.baseOperation:
            error = GLError(error.err, reported_by, (), f"recorded inside glBegin/glEnd: {error}")
        raise error
