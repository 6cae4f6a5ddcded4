"""Matrix stack commands (GL 2.1 section 2.11.2), composed in float64."""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert, matrices
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum

__all__ = ["glFrustum", "glLoadIdentity", "glLoadMatrixd", "glLoadMatrixf", "glLoadTransposeMatrixd",
    "glLoadTransposeMatrixf", "glMatrixMode", "glMultMatrixd", "glMultMatrixf", "glMultTransposeMatrixd",
    "glMultTransposeMatrixf", "glOrtho", "glPopMatrix", "glPushMatrix", "glRotated", "glRotatef",
    "glScaled", "glScalef", "glTranslated", "glTranslatef"]

MATRIX_MODES = (gl.GL_MODELVIEW, gl.GL_PROJECTION, gl.GL_TEXTURE)


def _multiply(ctx: Context, matrix: np.ndarray) -> None:
    stack = ctx.current_stack
    with np.errstate(invalid="ignore", over="ignore"):  # GL takes NaN / Inf matrices as they are
        stack.top = stack.top @ matrix


def _load(ctx: Context, matrix: np.ndarray) -> None:
    ctx.current_stack.top = matrix


@entry_point()
def glMatrixMode(ctx: Context, mode: int) -> None:
    if mode not in MATRIX_MODES:
        raise invalid_enum(f"{mode!r} is not GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE")
    ctx.matrix_mode = convert.named(mode, MATRIX_MODES)


@entry_point()
def glLoadIdentity(ctx: Context) -> None:
    _load(ctx, np.eye(4))


@entry_point()
def glPushMatrix(ctx: Context) -> None:
    ctx.current_stack.push()


@entry_point()
def glPopMatrix(ctx: Context) -> None:
    ctx.current_stack.pop()


def _matrix_function(name: str, transpose: bool, multiply: bool) -> Any:
    def impl(ctx: Context, m: Any) -> None:
        matrix = convert.matrix(name, m)  # column-major in, row-major out
        if transpose:
            matrix = matrix.T.copy()
        (_multiply if multiply else _load)(ctx, matrix)

    impl.__name__ = impl.__qualname__ = name
    order = "row-major (transposed)" if transpose else "column-major"
    verb = "Multiply" if multiply else "Replace"
    impl.__doc__ = f"{verb} the current matrix by 16 values in {order} order."
    return entry_point()(impl)


glLoadMatrixf = _matrix_function("glLoadMatrixf", transpose=False, multiply=False)
glLoadMatrixd = _matrix_function("glLoadMatrixd", transpose=False, multiply=False)
glMultMatrixf = _matrix_function("glMultMatrixf", transpose=False, multiply=True)
glMultMatrixd = _matrix_function("glMultMatrixd", transpose=False, multiply=True)
glLoadTransposeMatrixf = _matrix_function("glLoadTransposeMatrixf", transpose=True, multiply=False)
glLoadTransposeMatrixd = _matrix_function("glLoadTransposeMatrixd", transpose=True, multiply=False)
glMultTransposeMatrixf = _matrix_function("glMultTransposeMatrixf", transpose=True, multiply=True)
glMultTransposeMatrixd = _matrix_function("glMultTransposeMatrixd", transpose=True, multiply=True)


def _numbers(call: str, *values: Any) -> list[float]:
    return [convert.scalar(call, v) for v in values]


@entry_point()
def glTranslatef(ctx: Context, x: float, y: float, z: float) -> None:
    _multiply(ctx, matrices.translation(*_numbers("glTranslatef", x, y, z)))


@entry_point()
def glTranslated(ctx: Context, x: float, y: float, z: float) -> None:
    _multiply(ctx, matrices.translation(*_numbers("glTranslated", x, y, z)))


@entry_point()
def glScalef(ctx: Context, x: float, y: float, z: float) -> None:
    _multiply(ctx, matrices.scaling(*_numbers("glScalef", x, y, z)))


@entry_point()
def glScaled(ctx: Context, x: float, y: float, z: float) -> None:
    _multiply(ctx, matrices.scaling(*_numbers("glScaled", x, y, z)))


def _rotate(ctx: Context, call: str, angle: float, x: float, y: float, z: float) -> None:
    rotation = matrices.rotation(*_numbers(call, angle, x, y, z))
    if rotation is not None:  # a (near-)zero axis leaves the matrix as it is, as in Mesa
        _multiply(ctx, rotation)


@entry_point()
def glRotatef(ctx: Context, angle: float, x: float, y: float, z: float) -> None:
    """Rotate by ``angle`` degrees about the axis (x, y, z)."""
    _rotate(ctx, "glRotatef", angle, x, y, z)


@entry_point()
def glRotated(ctx: Context, angle: float, x: float, y: float, z: float) -> None:
    _rotate(ctx, "glRotated", angle, x, y, z)


@entry_point()
def glFrustum(ctx: Context, left: float, right: float, bottom: float, top: float,
              near: float, far: float) -> None:
    _multiply(ctx, matrices.frustum(*_numbers("glFrustum", left, right, bottom, top, near, far)))


@entry_point()
def glOrtho(ctx: Context, left: float, right: float, bottom: float, top: float,
            near: float, far: float) -> None:
    _multiply(ctx, matrices.ortho(*_numbers("glOrtho", left, right, bottom, top, near, far)))
