"""Matrix builders and stacks, all float64 (GL 2.1 section 2.11.2).

Matrices are row-major numpy arrays used as ``M @ v`` on column vectors; GL's column-major
16-value layout appears only at the API boundary (``glLoadMatrix``, ``glGet``). Composing in
float64 keeps far-from-origin scenes accurate where float32 composition (Mesa) loses digits.
"""

from __future__ import annotations

import math

import numpy as np

from fixedgl import constants as gl
from fixedgl.errors import GLFailure, invalid_value

IDENTITY = np.eye(4)
# Mesa leaves the matrix unchanged for a rotation axis shorter than this.
MIN_ROTATION_AXIS = 1.0e-4


def translation(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def scaling(x: float, y: float, z: float) -> np.ndarray:
    return np.diag((x, y, z, 1.0))


def rotation(angle_degrees: float, x: float, y: float, z: float) -> np.ndarray | None:
    """The ``glRotate`` matrix, or None when the axis is too short to define one."""
    length = math.sqrt(x * x + y * y + z * z)
    if not length > MIN_ROTATION_AXIS:
        return None
    x, y, z = x / length, y / length, z / length
    radians = math.radians(angle_degrees)
    if math.isinf(radians):  # no cosine (Python's math raises); C's cosf gives NaN, so does Mesa
        c = s = math.nan
    else:
        c, s = math.cos(radians), math.sin(radians)
    t = 1.0 - c
    m = np.eye(4)
    m[:3, :3] = (
        (x * x * t + c, x * y * t - z * s, x * z * t + y * s),
        (y * x * t + z * s, y * y * t + c, y * z * t - x * s),
        (z * x * t - y * s, z * y * t + x * s, z * z * t + c),
    )
    return m


def frustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        raise invalid_value(
            f"glFrustum needs near > 0, far > 0, left != right, bottom != top, near != far; got "
            f"{(left, right, bottom, top, near, far)}")
    m = np.zeros((4, 4))
    m[0, 0] = 2 * near / (right - left)
    m[0, 2] = (right + left) / (right - left)
    m[1, 1] = 2 * near / (top - bottom)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2 * far * near / (far - near)
    m[3, 2] = -1.0
    return m


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    if left == right or bottom == top or near == far:
        raise invalid_value(
            f"glOrtho needs left != right, bottom != top, near != far; got "
            f"{(left, right, bottom, top, near, far)}")
    m = np.eye(4)
    m[0, 0] = 2 / (right - left)
    m[1, 1] = 2 / (top - bottom)
    m[2, 2] = -2 / (far - near)
    m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom),
                -(far + near) / (far - near))
    return m


class MatrixStack:
    """One of GL's matrix stacks; ``top`` is the current matrix."""

    def __init__(self, max_depth: int) -> None:
        self.max_depth = max_depth
        self._stack: list[np.ndarray] = [IDENTITY.copy()]

    @property
    def top(self) -> np.ndarray:
        return self._stack[-1]

    @top.setter
    def top(self, matrix: np.ndarray) -> None:
        self._stack[-1] = matrix

    @property
    def depth(self) -> int:
        return len(self._stack)

    def push(self) -> None:
        if len(self._stack) >= self.max_depth:
            raise GLFailure(gl.GL_STACK_OVERFLOW, f"matrix stack is full ({self.max_depth} matrices)")
        self._stack.append(self._stack[-1].copy())

    def pop(self) -> None:
        if len(self._stack) == 1:
            raise GLFailure(gl.GL_STACK_UNDERFLOW, "matrix stack holds only the current matrix")
        self._stack.pop()
