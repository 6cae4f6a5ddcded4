"""The GLU calls compared with libGLU, as plain data, and the GL state the feedback runs use.

This module imports neither PyOpenGL nor fixedgl: the Mesa scripts import it, and everything GL
or GLU is passed in as a module (``OpenGL.GL``/``OpenGL.GLU``, ``fixedgl.GL``/``fixedgl.GLU``, or
the ctypes view of libGLU in :mod:`.libglu_trace`). Enums travel as ints.
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass
from typing import Any

# GLU enum values (as in glu.h); the tests check them against fixedgl.glu.constants.
GLU_ENUMS = {
    "GLU_SMOOTH": 100000, "GLU_FLAT": 100001, "GLU_NONE": 100002,
    "GLU_POINT": 100010, "GLU_LINE": 100011, "GLU_FILL": 100012, "GLU_SILHOUETTE": 100013,
    "GLU_OUTSIDE": 100020, "GLU_INSIDE": 100021, "GLU_ERROR": 100103,
}
NORMALS = ("GLU_NONE", "GLU_FLAT", "GLU_SMOOTH")
ORIENTATIONS = ("GLU_OUTSIDE", "GLU_INSIDE")
STYLES = ("GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT")


@dataclass(frozen=True)
class Case:
    """One quadric drawn with one quadric state."""

    function: str                 # gluSphere, gluCylinder, gluDisk or gluPartialDisk
    args: tuple[float, ...]       # the arguments after the quadric
    normals: str = "GLU_SMOOTH"
    orientation: str = "GLU_OUTSIDE"
    style: str = "GLU_FILL"
    texture: bool = False

    @property
    def name(self) -> str:
        args = ",".join(f"{a:g}" for a in self.args)
        flags = "-".join(s.removeprefix("GLU_").lower() for s in (self.normals, self.orientation, self.style))
        return f"{self.function}({args})-{flags}{'-tex' if self.texture else ''}"

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        data.update({key: GLU_ENUMS[data[key]] for key in ("normals", "orientation", "style")})
        data["args"] = list(self.args)
        return data

    def libglu_garbage(self) -> str | None:
        """Which of libGLU's normals here are read from memory it never wrote (see quadrics.py)."""
        flat = self.normals == "GLU_FLAT"
        if self.function in ("gluSphere", "gluCylinder") and flat and self.style == "GLU_POINT":
            return "all normals"
        if self.function == "gluSphere" and flat and self.style == "GLU_SILHOUETTE":
            return "all normals"
        if self.function == "gluCylinder" and flat and self.style == "GLU_SILHOUETTE":
            return "normals outside glBegin/glEnd"
        slices, stacks = (min(int(self.args[1]), 239), min(int(self.args[2]), 239)) \
            if self.function == "gluSphere" else (0, 0)
        if (self.function == "gluSphere" and self.normals == "GLU_SMOOTH" and self.style == "GLU_FILL"
                and not self.texture and stacks > slices):
            return "x and y of the lower pole's normal"
        return None


def draw(glu: Any, quadric: Any, case: Case | dict[str, Any]) -> None:
    """Set ``quadric``'s state and draw ``case`` with the GLU module ``glu``."""
    data = case.to_json() if isinstance(case, Case) else case
    glu.gluQuadricNormals(quadric, data["normals"])
    glu.gluQuadricOrientation(quadric, data["orientation"])
    glu.gluQuadricDrawStyle(quadric, data["style"])
    glu.gluQuadricTexture(quadric, 1 if data["texture"] else 0)
    getattr(glu, data["function"])(quadric, *data["args"])


def _every_state(function: str, args: tuple[float, ...]) -> list[Case]:
    return [Case(function, args, n, o, s, t)
            for n, o, s, t in itertools.product(NORMALS, ORIENTATIONS, STYLES, (False, True))]


# Shapes drawn with all 48 quadric states.
SHAPES: list[tuple[str, tuple[float, ...]]] = [
    ("gluSphere", (1.0, 8, 5)),
    ("gluSphere", (0.75, 3, 2)),
    ("gluSphere", (1.5, 5, 7)),            # stacks > slices
    ("gluSphere", (1.25, 2, 1)),           # the smallest sphere libGLU draws
    ("gluCylinder", (1.0, 0.5, 2.0, 7, 3)),
    ("gluCylinder", (0.0, 1.25, 1.5, 5, 2)),  # a cone, apex at z = 0
    ("gluCylinder", (0.6, 0.6, 1.0, 2, 1)),
    ("gluCylinder", (1.5, 0.25, 0.0, 6, 2)),  # height 0: a flat annulus
    ("gluDisk", (0.0, 1.0, 6, 3)),
    ("gluDisk", (0.5, 1.5, 5, 2)),
    ("gluDisk", (1.0, 1.0, 4, 2)),         # inner == outer: a circle
    ("gluDisk", (0.0, 2.0, 3, 1)),
    ("gluPartialDisk", (0.0, 1.0, 6, 3, 30.0, 100.0)),
    ("gluPartialDisk", (0.5, 1.5, 5, 2, -45.0, -90.0)),   # negative sweep
    ("gluPartialDisk", (0.25, 1.0, 4, 2, 10.0, 400.0)),   # sweep clamped to 360
    ("gluPartialDisk", (0.25, 1.0, 4, 2, 0.0, -500.0)),   # libGLU makes this 360 too
    ("gluPartialDisk", (1.0, 1.0, 4, 2, 15.0, 180.0)),    # inner == outer
    ("gluPartialDisk", (0.0, 1.75, 3, 1, 0.0, 360.0)),
]
# Larger, clamped or invalid calls, drawn with a few states only.
EXTRA: list[tuple[str, tuple[float, ...]]] = [
    ("gluSphere", (1.0, 32, 16)),
    ("gluSphere", (2.0, 300, 3)),          # slices clamped to 239
    ("gluSphere", (1.0, 4, 300)),          # stacks clamped to 239
    ("gluSphere", (1.0, 1, 4)),            # slices < 2: GLU_INVALID_VALUE
    ("gluSphere", (-1.0, 4, 4)),           # radius < 0
    ("gluSphere", (0.0, 4, 4)),
    ("gluCylinder", (1.0, 0.5, 2.0, 32, 8)),
    ("gluCylinder", (1.0, 0.5, 2.0, 250, 1)),
    ("gluCylinder", (1.0, 1.0, 0.0, 4, 1)),   # zero length: GLU_INVALID_VALUE
    ("gluCylinder", (1.0, 0.5, 2.0, 4, 0)),
    ("gluCylinder", (-1.0, 0.5, 2.0, 4, 1)),
    ("gluDisk", (0.2, 1.0, 40, 5)),
    ("gluDisk", (0.0, 1.0, 4, 0)),         # loops < 1
    ("gluDisk", (1.5, 1.0, 4, 2)),         # inner > outer
    ("gluDisk", (0.0, 0.0, 4, 2)),         # outer <= 0
    ("gluPartialDisk", (0.1, 1.0, 30, 4, 123.0, 271.0)),
    ("gluPartialDisk", (0.0, 1.0, 4, 2, 0.0, 0.0)),
]
EXTRA_STATES = [
    ("GLU_SMOOTH", "GLU_OUTSIDE", "GLU_FILL", True), ("GLU_FLAT", "GLU_INSIDE", "GLU_FILL", False),
    ("GLU_SMOOTH", "GLU_INSIDE", "GLU_LINE", True), ("GLU_NONE", "GLU_OUTSIDE", "GLU_POINT", False),
]


def all_cases() -> list[Case]:
    cases = [case for function, args in SHAPES for case in _every_state(function, args)]
    cases += [Case(function, args, n, o, s, t) for function, args in EXTRA for n, o, s, t in EXTRA_STATES]
    return cases


# --- the GL state of the feedback runs ------------------------------------------------------------
# glOrtho(-4, 4, ...) with glViewport(-4, -4, 8, 8) makes window x, y equal eye x, y exactly (the
# viewport scale is 4 and its offset 0); window z = 0.5 - eye z / 8. Run "A" has an identity
# modelview and white diffuse lights along +x, +y, +z coloured red, green, blue, so a vertex's
# color is (max(nx, 0), max(ny, 0), max(nz, 0), 1). Run "B" has lights along -x, -y, -z and a
# modelview that permutes the axes (eye = (z, x, y)), so window x is object z exactly and the color
# is (max(-nz, 0), max(-nx, 0), max(-ny, 0), 1). Together they give every vertex, normal component
# and texture coordinate.
EXTENT = 4.0
PERMUTATION = (0.0, 1.0, 0.0, 0.0,  0.0, 0.0, 1.0, 0.0,  1.0, 0.0, 0.0, 0.0,  0.0, 0.0, 0.0, 1.0)
RUNS = ("A", "B")


def setup(gl: Any, run: str) -> None:
    """Put ``gl`` (OpenGL.GL or fixedgl.GL) in the state of feedback run ``run``."""
    gl.glViewport(-4, -4, 8, 8)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-EXTENT, EXTENT, -EXTENT, EXTENT, -EXTENT, EXTENT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)
    black = (0.0, 0.0, 0.0, 1.0)
    for pname, value in (("GL_AMBIENT", black), ("GL_DIFFUSE", (1.0, 1.0, 1.0, 1.0)),
                         ("GL_SPECULAR", black), ("GL_EMISSION", black)):
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, getattr(gl, pname), value)
    sign = 1.0 if run == "A" else -1.0
    for k in range(3):
        light = gl.GL_LIGHT0 + k
        axis = [0.0, 0.0, 0.0]
        axis[k] = sign
        color = [0.0, 0.0, 0.0, 1.0]
        color[k] = 1.0
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_AMBIENT, black)
        gl.glLightfv(light, gl.GL_DIFFUSE, color)
        gl.glLightfv(light, gl.GL_SPECULAR, black)
        gl.glLightfv(light, gl.GL_POSITION, (*axis, 0.0))  # directional, in eye space
    if run == "B":
        gl.glLoadMatrixf(PERMUTATION)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glTexCoord4f(0.0, 0.0, 0.0, 1.0)


def window_of(run: str, vertex: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """Where run ``run`` puts object ``vertex`` in feedback: window x, y, z and clip w."""
    x, y, z = vertex
    eye = (x, y, z) if run == "A" else (z, x, y)
    return eye[0], eye[1], 0.5 - eye[2] / 8.0, 1.0


def color_of(run: str, normal: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """The lit color run ``run`` gives a vertex with ``normal`` (components within [-1, 1])."""
    nx, ny, nz = normal
    eye = (nx, ny, nz) if run == "A" else (-nz, -nx, -ny)
    return max(eye[0], 0.0), max(eye[1], 0.0), max(eye[2], 0.0), 1.0


def calibration_setup(gl: Any) -> None:
    """Unlit, identity matrices: for drawing primitives whose texcoord s numbers the vertices."""
    gl.glViewport(-4, -4, 8, 8)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-EXTENT, EXTENT, -EXTENT, EXTENT, -EXTENT, EXTENT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_LIGHTING)


def calibration_vertex(k: int, count: int) -> tuple[float, float, float]:
    """Vertex ``k`` of a calibration primitive: distinct points of a zig-zag (no three collinear)."""
    return -3.0 + 6.0 * k / max(count - 1, 1), (1.0 if k % 2 else -1.0) * (1.0 + 0.5 * (k % 3)), 0.0


# --- feedback streams -----------------------------------------------------------------------------
FLOATS_PER_VERTEX = 12  # GL_4D_COLOR_TEXTURE: x y z w, r g b a, s t r q
PASS_THROUGH_TOKEN, POLYGON_TOKEN = 0x0700, 0x0703
VERTICES_PER_TOKEN = {0x0701: 1, 0x0702: 2, 0x0704: 1, 0x0705: 1, 0x0706: 1, 0x0707: 2}  # point,
# line, bitmap, draw pixel, copy pixel, line reset


def parse_feedback(values: list[float]) -> list[tuple[int, Any]]:
    """A GL_4D_COLOR_TEXTURE feedback stream as records ``(token, [vertex, ...])``, each vertex
    its 12 floats (a pass-through record carries its value instead)."""
    records: list[tuple[int, Any]] = []
    i = 0
    while i < len(values):
        token = int(values[i])
        if token == PASS_THROUGH_TOKEN:
            records.append((token, values[i + 1]))
            i += 2
            continue
        if token == POLYGON_TOKEN:
            count, i = int(values[i + 1]), i + 2
        elif token in VERTICES_PER_TOKEN:
            count, i = VERTICES_PER_TOKEN[token], i + 1
        else:
            raise ValueError(f"unknown feedback token {values[i]!r} at {i}")
        step = FLOATS_PER_VERTEX
        records.append((token, [list(values[i + k * step:i + (k + 1) * step]) for k in range(count)]))
        i += count * step
    return records
