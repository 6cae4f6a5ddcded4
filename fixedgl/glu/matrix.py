"""GLU's matrix helpers (libGLU ``project.c``), composed in float64 through GL's matrix commands.

The formulas and their order of operations are libGLU's. Where libGLU hands GL single-precision
values (gluLookAt builds its matrix in ``float`` and calls glMultMatrixf; gluPickMatrix calls
glTranslatef/glScalef), fixedgl keeps double precision and calls the ``d`` commands instead, so
the results differ from libGLU's by float32 rounding only. gluPerspective, gluOrtho2D and the
projections are libGLU's double arithmetic operation for operation (bit-identical results).

gluProject, gluUnProject and gluUnProject4 have PyOpenGL's Python signatures: the matrices and
viewport are optional and read from the current GL state when omitted, the window or object
coordinates are returned as a tuple, and a singular case raises ``ValueError`` as PyOpenGL does.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.glu import target


def _scalars(call: str, *values: Any) -> list[float]:
    return [convert.scalar(call, v) for v in values]


def _matrix(call: str, value: Any) -> list[float]:
    """16 doubles in memory order (GL's column-major order), as libGLU reads a GLdouble[16]."""
    array = convert.numeric_array(call, value, "16 numbers").reshape(-1)
    if array.size != 16:
        raise ValueError(f"{call}: expected 16 values (a 4x4 matrix), got {array.size}")
    return [float(v) for v in array]


def _viewport(call: str, value: Any) -> list[int]:
    """4 GLints (x, y, width, height); floats are truncated as a C conversion would."""
    if value is None:
        raise TypeError(f"{call}: expected a viewport of 4 integers, got None")
    return [int(v) for v in convert.vector(call, value, 4)]


def _divide(a: float, b: float) -> float:
    """IEEE division (inf or NaN for a zero divisor), as the C code divides."""
    try:
        return a / b
    except ZeroDivisionError:
        with np.errstate(divide="ignore", invalid="ignore"):
            return float(np.float64(a) / np.float64(b))


def _sin(x: float) -> float:
    return math.sin(x) if math.isfinite(x) else math.nan


def _cos(x: float) -> float:
    return math.cos(x) if math.isfinite(x) else math.nan


# --- matrices multiplied onto the current stack -------------------------------------------------

def gluOrtho2D(left: float, right: float, bottom: float, top: float) -> None:
    """``glOrtho(left, right, bottom, top, -1, 1)``."""
    left, right, bottom, top = _scalars("gluOrtho2D", left, right, bottom, top)
    target().glOrtho(left, right, bottom, top, -1.0, 1.0)


def gluPerspective(fovy: float, aspect: float, zNear: float, zFar: float) -> None:
    """Multiply by a perspective projection; ``fovy`` in degrees.

    As in libGLU, nothing happens (no GL call, no error) when ``zFar == zNear``, ``aspect == 0``
    or the sine of half the field of view is 0.
    """
    fovy, aspect, zNear, zFar = _scalars("gluPerspective", fovy, aspect, zNear, zFar)
    radians = fovy / 2 * math.pi / 180
    delta_z = zFar - zNear
    sine = _sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cotangent = _cos(radians) / sine
    m = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    m[0] = cotangent / aspect                  # m[0][0] of libGLU's column-major m[4][4]
    m[5] = cotangent                           # m[1][1]
    m[10] = -(zFar + zNear) / delta_z          # m[2][2]
    m[11] = -1.0                               # m[2][3]
    m[14] = -2 * zNear * zFar / delta_z        # m[3][2]
    m[15] = 0.0                                # m[3][3]
    target().glMultMatrixd(m)


def _normalize(v: list[float]) -> list[float]:
    r = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if r == 0.0:  # libGLU leaves a zero vector as it is
        return v
    return [_divide(v[0], r), _divide(v[1], r), _divide(v[2], r)]


def _cross(a: list[float], b: list[float]) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def gluLookAt(eyeX: float, eyeY: float, eyeZ: float, centerX: float, centerY: float,
              centerZ: float, upX: float, upY: float, upZ: float) -> None:
    """Multiply by a viewing transform: eye at ``eye``, looking at ``center``, ``up`` upwards.

    libGLU's algorithm (normalize forward, side = forward x up normalized, up = side x forward)
    evaluated in float64, then ``glMultMatrixd`` and ``glTranslated(-eye)``; libGLU uses float32
    vectors and ``glMultMatrixf``.
    """
    eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ = _scalars(
        "gluLookAt", eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ)
    forward = _normalize([centerX - eyeX, centerY - eyeY, centerZ - eyeZ])
    side = _normalize(_cross(forward, [upX, upY, upZ]))
    up = _cross(side, forward)
    m = [side[0], up[0], -forward[0], 0.0,
         side[1], up[1], -forward[1], 0.0,
         side[2], up[2], -forward[2], 0.0,
         0.0, 0.0, 0.0, 1.0]
    module = target()
    module.glMultMatrixd(m)
    module.glTranslated(-eyeX, -eyeY, -eyeZ)


def gluPickMatrix(x: float, y: float, delX: float, delY: float, viewport: Any) -> None:
    """Restrict drawing to a ``delX`` x ``delY`` region centred on window point (x, y).

    ``viewport`` is read (4 integers: x, y, width, height), not queried. Nothing happens when a
    delta is not positive. libGLU calls glTranslatef/glScalef; fixedgl the ``d`` forms.
    """
    x, y, delX, delY = _scalars("gluPickMatrix", x, y, delX, delY)
    view = _viewport("gluPickMatrix", viewport)
    if delX <= 0 or delY <= 0:
        return
    module = target()
    module.glTranslated(_divide(view[2] - 2 * (x - view[0]), delX),
                        _divide(view[3] - 2 * (y - view[1]), delY), 0.0)
    module.glScaled(_divide(view[2], delX), _divide(view[3], delY), 1.0)


# --- projections ---------------------------------------------------------------------------------

def _transform(m: list[float], v: list[float]) -> list[float]:
    """``m`` (column-major) times the column ``v``, summed in libGLU's order."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i] for i in range(4)]


def _multiply(a: list[float], b: list[float]) -> list[float]:
    """libGLU's __gluMultMatricesd(a, b): for column-major inputs, the product ``b @ a``."""
    return [a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j]
            + a[i * 4 + 3] * b[12 + j] for i in range(4) for j in range(4)]


def _invert(m: list[float]) -> list[float] | None:
    """The inverse by cofactors, as libGLU computes it; None if the determinant is 0."""
    inv = [0.0] * 16
    inv[0] = (m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15]
              + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10])
    inv[4] = (-m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15]
              - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10])
    inv[8] = (m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15]
              + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9])
    inv[12] = (-m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14]
               - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9])
    inv[1] = (-m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15]
              - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10])
    inv[5] = (m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15]
              + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10])
    inv[9] = (-m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15]
              - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9])
    inv[13] = (m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14]
               + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9])
    inv[2] = (m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15]
              + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6])
    inv[6] = (-m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15]
              - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6])
    inv[10] = (m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15]
               + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5])
    inv[14] = (-m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14]
               - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5])
    inv[3] = (-m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11]
              - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6])
    inv[7] = (m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11]
              + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6])
    inv[11] = (-m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11]
               - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5])
    inv[15] = (m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10]
               + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5])
    det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12]
    if det == 0:
        return None
    det = 1.0 / det
    return [v * det for v in inv]


def _state(call: str, model: Any, proj: Any, view: Any) -> tuple[list[float], list[float], list[int]]:
    """The matrices and viewport given, or (for those omitted) GL's current ones, as PyOpenGL."""
    module = target()
    if model is None:
        model = module.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = module.glGetDoublev(gl.GL_PROJECTION_MATRIX)
    if view is None:
        view = module.glGetIntegerv(gl.GL_VIEWPORT)
    return _matrix(call, model), _matrix(call, proj), _viewport(call, view)


def gluProject(objX: float, objY: float, objZ: float, model: Any = None, proj: Any = None,
               view: Any = None) -> tuple[float, float, float]:
    """Object coordinates to window coordinates ``(winX, winY, winZ)``.

    ``model`` and ``proj`` are 16 doubles in GL's column-major order (what glGetDoublev returns),
    ``view`` 4 integers; each defaults to the current GL state. Raises ``ValueError`` when the
    clip w is 0.
    """
    objX, objY, objZ = _scalars("gluProject", objX, objY, objZ)
    m, p, v = _state("gluProject", model, proj, view)
    clip = _transform(p, _transform(m, [objX, objY, objZ, 1.0]))
    if clip[3] == 0.0:
        raise ValueError("Projection failed!")
    x, y, z = (c / clip[3] * 0.5 + 0.5 for c in clip[:3])
    return x * v[2] + v[0], y * v[3] + v[1], z


def _unproject(window: list[float], m: list[float], p: list[float], v: list[int],
               near: float | None, far: float | None) -> list[float]:
    inverse = _invert(_multiply(m, p))
    if inverse is None:
        raise ValueError("Projection failed!")
    x = _divide(window[0] - v[0], v[2]) * 2 - 1
    y = _divide(window[1] - v[1], v[3]) * 2 - 1
    z = window[2] if near is None else _divide(window[2] - near, far - near)
    out = _transform(inverse, [x, y, z * 2 - 1, window[3]])
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return out


def gluUnProject(winX: float, winY: float, winZ: float, model: Any = None, proj: Any = None,
                 view: Any = None) -> tuple[float, float, float]:
    """Window coordinates to object coordinates ``(objX, objY, objZ)``; see :func:`gluProject`.

    Raises ``ValueError`` when projection times modelview is singular or the result's w is 0.
    """
    winX, winY, winZ = _scalars("gluUnProject", winX, winY, winZ)
    m, p, v = _state("gluUnProject", model, proj, view)
    out = _unproject([winX, winY, winZ, 1.0], m, p, v, None, None)
    return out[0] / out[3], out[1] / out[3], out[2] / out[3]


def gluUnProject4(winX: float, winY: float, winZ: float, clipW: float, model: Any = None,
                  proj: Any = None, view: Any = None, near: float = 0.0,
                  far: float = 1.0) -> tuple[float, float, float, float]:
    """Window coordinates and clip w to homogeneous object coordinates ``(x, y, z, w)``.

    ``near``/``far`` are the depth range. Unlike gluUnProject the result is not divided by w.
    """
    winX, winY, winZ, clipW, near, far = _scalars("gluUnProject4", winX, winY, winZ, clipW, near, far)
    m, p, v = _state("gluUnProject4", model, proj, view)
    out = _unproject([winX, winY, winZ, clipW], m, p, v, near, far)
    return out[0], out[1], out[2], out[3]
