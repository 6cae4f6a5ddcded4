"""A lighting scene as plain data, and the GL calls that set it up and draw it.

A :class:`Scene` names everything the lit color depends on: lights, material, light model,
enables, the modelview calls in force when the lights are specified and while drawing, and the
vertices. :func:`apply` issues the GL calls on either GL module (``OpenGL.GL`` on Mesa or
``fixedgl.GL``), :func:`draw` draws the vertices, so both implementations receive identical
inputs; :mod:`fixedgl.stability.equations` evaluates the same data in float64.

Every number is rounded to float32 when a scene is built: the ``f`` entry points round to float32
on Mesa anyway, so rounding first gives both implementations, and the float64 equations, the
same inputs.

Matrix operations are tuples named like the GL calls: ``("rotate", angle, x, y, z)``,
``("translate", x, y, z)``, ``("scale", x, y, z)``, ``("mult", m0, ..., m15)`` (glMultMatrixf,
column-major), ``("ortho", left, right, bottom, top, near, far)``, and ``("repeat", count, op)``
for ``count`` successive calls of ``op``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

MatrixOp = tuple[Any, ...]
Vec = tuple[float, ...]
BLACK: Vec = (0.0, 0.0, 0.0, 1.0)
WHITE: Vec = (1.0, 1.0, 1.0, 1.0)
# The color-material modes, by GL enum name, and the material terms each one tracks.
TRACKED_TERMS = {
    "GL_AMBIENT": ("ambient",), "GL_DIFFUSE": ("diffuse",), "GL_SPECULAR": ("specular",),
    "GL_EMISSION": ("emission",), "GL_AMBIENT_AND_DIFFUSE": ("ambient", "diffuse"),
}
GL_CALLS = {"rotate": "glRotatef", "translate": "glTranslatef", "scale": "glScalef", "ortho": "glOrtho"}
# The viewport points are drawn into (feedback reports window coordinates in it).
VIEWPORT = 100


def f32(value: float) -> float:
    """``value`` rounded to float32, as a Python float."""
    return float(np.float32(value))


def f32s(values: Iterable[float]) -> Vec:
    return tuple(f32(v) for v in values)


def _op32(op: MatrixOp) -> MatrixOp:
    if op[0] == "repeat":
        return ("repeat", int(op[1]), _op32(op[2]))
    return (op[0], *f32s(op[1:]))


def _rounded(record: Any, vectors: tuple[str, ...], scalars: tuple[str, ...]) -> None:
    """Round the named fields of a frozen record to float32, in place (from ``__post_init__``)."""
    for name in vectors:
        object.__setattr__(record, name, f32s(getattr(record, name)))
    for name in scalars:
        object.__setattr__(record, name, f32(getattr(record, name)))


@dataclass(frozen=True)
class Light:
    """One enabled light, in the coordinates it is specified in (``Scene.light_ops`` applies)."""

    index: int = 0
    ambient: Vec = BLACK
    diffuse: Vec = WHITE
    specular: Vec = WHITE
    position: Vec = (0.0, 0.0, 1.0, 0.0)
    spot_direction: Vec = (0.0, 0.0, -1.0)
    spot_exponent: float = 0.0
    spot_cutoff: float = 180.0
    attenuation: Vec = (1.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        _rounded(self, ("ambient", "diffuse", "specular", "position", "spot_direction", "attenuation"),
                 ("spot_exponent", "spot_cutoff"))


@dataclass(frozen=True)
class Material:
    ambient: Vec = (0.2, 0.2, 0.2, 1.0)
    diffuse: Vec = (0.8, 0.8, 0.8, 1.0)
    specular: Vec = BLACK
    emission: Vec = BLACK
    shininess: float = 0.0

    def __post_init__(self) -> None:
        _rounded(self, ("ambient", "diffuse", "specular", "emission"), ("shininess",))


@dataclass(frozen=True)
class Scene:
    """Everything one lit draw depends on; every number is rounded to float32 on construction.

    ``primitive`` is "points" (each vertex drawn as its own point under a projection that keeps
    it inside the view volume, see :func:`point_projection`) or "triangles" (one
    ``GL_TRIANGLES`` under ``projection``, for facing: window coordinates matter there).
    ``normals`` default to (0, 0, 1) and ``colors`` to white, for every vertex.
    """

    name: str
    vertices: tuple[Vec, ...]  # (N, 3) or (N, 4) object coordinates
    normals: tuple[Vec, ...] = ()  # (N, 3)
    colors: tuple[Vec, ...] = ()  # (N, 4): the current color per vertex (feeds GL_COLOR_MATERIAL)
    lights: tuple[Light, ...] = (Light(),)
    material: Material = Material()
    back_material: Material | None = None  # None: the same as the front
    model_ambient: Vec = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_side: bool = False
    normalize: bool = False
    rescale_normal: bool = False
    color_material: str | None = None  # a TRACKED_TERMS mode, for GL_FRONT_AND_BACK
    light_ops: tuple[MatrixOp, ...] = ()  # the modelview when the lights are specified
    draw_ops: tuple[MatrixOp, ...] = ()  # the modelview while drawing
    primitive: str = "points"
    projection: tuple[MatrixOp, ...] = (("ortho", -1.0, 1.0, -1.0, 1.0, -1.0, 1.0),)  # triangles only
    note: str = ""  # what the case shows, for reports
    labels: tuple[str, ...] = ()  # one per vertex (points) or per triangle, for reports

    def __post_init__(self) -> None:
        count = len(self.vertices)
        normals = self.normals or ((0.0, 0.0, 1.0),) * count
        colors = self.colors or (WHITE,) * count
        items = count // 3 if self.primitive == "triangles" else count
        labels = self.labels or tuple(str(k) for k in range(items))
        if not len(normals) == len(colors) == count or len(labels) != items:
            raise ValueError(f"scene {self.name!r}: {count} vertices, {len(normals)} normals, "
                             f"{len(colors)} colors, {len(labels)} labels")
        object.__setattr__(self, "labels", tuple(labels))
        object.__setattr__(self, "vertices", tuple(f32s(v) for v in self.vertices))
        object.__setattr__(self, "normals", tuple(f32s(n) for n in normals))
        object.__setattr__(self, "colors", tuple(f32s(c) for c in colors))
        _rounded(self, ("model_ambient",), ())
        for name in ("light_ops", "draw_ops", "projection"):
            object.__setattr__(self, name, tuple(_op32(op) for op in getattr(self, name)))

    @property
    def back(self) -> Material:
        return self.material if self.back_material is None else self.back_material

    def array(self, name: str) -> np.ndarray:
        return np.array(getattr(self, name), dtype=np.float64)

    def homogeneous_vertices(self) -> np.ndarray:
        v = self.array("vertices")
        return v if v.shape[1] == 4 else np.column_stack([v, np.ones(len(v))])


# --- matrices in float64 -----------------------------------------------------------------------

def _rotation(angle: float, x: float, y: float, z: float) -> np.ndarray:
    """glRotate's matrix, in float64 from the (float32) arguments; identity for a zero axis."""
    length = math.sqrt(x * x + y * y + z * z)
    m = np.eye(4)
    if length == 0:
        return m
    x, y, z = x / length, y / length, z / length
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    t = 1 - c
    m[:3, :3] = ((x * x * t + c, x * y * t - z * s, x * z * t + y * s),
                 (y * x * t + z * s, y * y * t + c, y * z * t - x * s),
                 (z * x * t - y * s, z * y * t + x * s, z * z * t + c))
    return m


def op_matrix(op: MatrixOp) -> np.ndarray:
    """The exact (float64) matrix of one operation; ``repeat`` of a rotation is the rotation by
    the total angle (what the repeated calls mean, without any rounding drift)."""
    kind = op[0]
    if kind == "rotate":
        return _rotation(*op[1:])
    if kind == "translate":
        m = np.eye(4)
        m[:3, 3] = op[1:]
        return m
    if kind == "scale":
        return np.diag((*op[1:], 1.0))
    if kind == "mult":
        return np.array(op[1:], dtype=np.float64).reshape(4, 4).T
    if kind == "ortho":
        left, right, bottom, top, near, far = op[1:]
        m = np.eye(4)
        m[0, 0], m[1, 1], m[2, 2] = 2 / (right - left), 2 / (top - bottom), -2 / (far - near)
        m[:3, 3] = (-(right + left) / (right - left), -(top + bottom) / (top - bottom),
                    -(far + near) / (far - near))
        return m
    if kind == "repeat":
        count, inner = op[1], op[2]
        if inner[0] == "rotate":
            return _rotation(inner[1] * count, *inner[2:])
        return np.linalg.matrix_power(op_matrix(inner), count)
    raise ValueError(f"unknown matrix operation {op!r}")


def compose(ops: Iterable[MatrixOp]) -> np.ndarray:
    """The matrix the calls ``ops`` leave current after glLoadIdentity, in float64."""
    m = np.eye(4)
    for op in ops:
        m = m @ op_matrix(op)
    return m


def point_projection(eye: np.ndarray) -> np.ndarray:
    """A projection that keeps a point of eye coordinates near ``eye`` inside the view volume:
    clip x = y = z = 0 and clip w = (unit eye) . eye > 0, so it lands at the viewport's center
    whatever its position (lighting never reads the projection)."""
    m = np.zeros((4, 4))
    scale = np.max(np.abs(eye)) if np.all(np.isfinite(eye)) else 0.0
    if scale > 0:
        direction = eye / scale
        m[3] = direction / np.linalg.norm(direction)
    else:
        m[3, 3] = 1.0
    return m


# --- GL calls ---------------------------------------------------------------------------------

def run_ops(gl: Any, ops: Iterable[MatrixOp]) -> None:
    """Issue ``ops`` on the current matrix (after glLoadIdentity)."""
    gl.glLoadIdentity()
    for op in ops:
        _call(gl, op)


def _call(gl: Any, op: MatrixOp) -> None:
    kind = op[0]
    if kind == "repeat":
        for _ in range(op[1]):
            _call(gl, op[2])
    elif kind == "mult":
        gl.glMultMatrixf(np.asarray(op[1:], dtype=np.float32))
    else:
        getattr(gl, GL_CALLS[kind])(*op[1:])


def apply(gl: Any, s: Scene) -> None:
    """Set ``s`` on the current context of ``gl``: every parameter is set explicitly, so a fresh
    context and a reused one end in the same state. Leaves the draw-time modelview current."""
    gl.glMatrixMode(gl.GL_MODELVIEW)
    run_ops(gl, s.light_ops)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_LIGHTING)
    for cap, on in ((gl.GL_NORMALIZE, s.normalize), (gl.GL_RESCALE_NORMAL, s.rescale_normal)):
        (gl.glEnable if on else gl.glDisable)(cap)
    for i in range(8):
        gl.glDisable(gl.GL_LIGHT0 + i)
    for light in s.lights:
        name = gl.GL_LIGHT0 + light.index
        gl.glEnable(name)
        gl.glLightfv(name, gl.GL_AMBIENT, light.ambient)
        gl.glLightfv(name, gl.GL_DIFFUSE, light.diffuse)
        gl.glLightfv(name, gl.GL_SPECULAR, light.specular)
        gl.glLightfv(name, gl.GL_POSITION, light.position)
        gl.glLightfv(name, gl.GL_SPOT_DIRECTION, light.spot_direction)
        gl.glLightf(name, gl.GL_SPOT_EXPONENT, light.spot_exponent)
        gl.glLightf(name, gl.GL_SPOT_CUTOFF, light.spot_cutoff)
        for pname, value in zip(("GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION",
                                 "GL_QUADRATIC_ATTENUATION"), light.attenuation):
            gl.glLightf(name, getattr(gl, pname), value)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, s.model_ambient)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(s.local_viewer))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(s.two_side))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SINGLE_COLOR)
    for face, material in ((gl.GL_FRONT, s.material), (gl.GL_BACK, s.back)):
        gl.glMaterialfv(face, gl.GL_AMBIENT, material.ambient)
        gl.glMaterialfv(face, gl.GL_DIFFUSE, material.diffuse)
        gl.glMaterialfv(face, gl.GL_SPECULAR, material.specular)
        gl.glMaterialfv(face, gl.GL_EMISSION, material.emission)
        gl.glMaterialf(face, gl.GL_SHININESS, material.shininess)
    if s.color_material is not None:
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, getattr(gl, s.color_material))
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glViewport(0, 0, VIEWPORT, VIEWPORT)
    gl.glDepthRange(0.0, 1.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    run_ops(gl, s.projection if s.primitive == "triangles" else ())
    gl.glMatrixMode(gl.GL_MODELVIEW)
    run_ops(gl, s.draw_ops)


def draw(gl: Any, s: Scene, eye: np.ndarray | None = None) -> None:
    """Draw the vertices of ``s`` (after :func:`apply`). Points are drawn one per glBegin, each
    under its :func:`point_projection` of ``eye`` (its float64 eye coordinates, (N, 4))."""
    vertices, normals, colors = s.homogeneous_vertices(), s.normals, s.colors
    if s.primitive == "triangles":
        gl.glBegin(gl.GL_TRIANGLES)
        for v, n, c in zip(vertices, normals, colors):
            gl.glColor4f(*c)
            gl.glNormal3f(*n)
            gl.glVertex4f(*v)
        gl.glEnd()
        return
    if eye is None:
        raise ValueError("points need their eye coordinates for their projections")
    for k, (v, n, c) in enumerate(zip(vertices, normals, colors)):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(np.asarray(point_projection(eye[k]).T.reshape(-1), dtype=np.float32))
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(*c)
        gl.glNormal3f(*n)
        gl.glVertex4f(*v)
        gl.glEnd()
