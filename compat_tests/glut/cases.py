"""The shape cases compared with freeglut, and the lit scene they are drawn in.

Importable without side effects (no GL or GLUT imports): the freeglut runner and the test both
import it and pass in the GL module and a GLUT module (``fixedgl.GLUT``, or the ctypes wrapper
around libglut in :mod:`compat_tests.glut.freeglut_runner`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

WIDTH = HEIGHT = 256
FEEDBACK_SIZE = 400_000    # floats: the wire teapot needs 86400


@dataclass(frozen=True)
class ShapeCase:
    name: str
    function: str              # the GLUT entry point
    args: tuple[Any, ...] = ()
    normals_visualized: bool = False   # trace only: glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS)

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "function": self.function, "args": list(self.args),
                "normals_visualized": self.normals_visualized}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> ShapeCase:
        args = tuple(tuple(a) if isinstance(a, list) else a for a in data["args"])
        return cls(data["name"], data["function"], args, data.get("normals_visualized", False))


def _both(function: str, *arg_sets: tuple[Any, ...]) -> list[ShapeCase]:
    cases = []
    for style in ("Solid", "Wire"):
        for args in arg_sets or ((),):
            label = ",".join(_label(a) for a in args)
            name = f"{style}{function}({label})"
            cases.append(ShapeCase(name, f"glut{style}{function}", args))
    return cases


def _label(value: Any) -> str:
    if isinstance(value, tuple):
        return "(" + ",".join(_label(v) for v in value) + ")"
    return f"{value:g}" if isinstance(value, float) else str(value)


# The order matters for the teapot family: freeglut computes each object's normals once, at its
# first call, so both sides draw the same sizes in the same order from fresh caches.
CASES: list[ShapeCase] = [
    *_both("Sphere", (1.0, 16, 8), (1.5, 7, 3), (0.8, 3, 2), (1.0, 1, 5), (1.0, 0, 5), (1.0, 5, 1)),
    *_both("Cone", (1.0, 2.0, 12, 4), (0.7, -1.5, 5, 1), (1.2, 1.0, 3, 2), (1.0, 2.0, 3, 0)),
    *_both("Cylinder", (0.8, 1.5, 10, 3), (1.0, 2.0, 3, 1), (1.0, -1.0, 4, 2)),
    *_both("Torus", (0.3, 1.0, 8, 12), (0.5, 1.5, 3, 4), (0.2, 1.2, 2, 2), (0.2, 1.2, 1, 5)),
    *_both("Cube", (1.0,), (2.0,), (0.5,), (-1.25,)),
    *_both("Tetrahedron"), *_both("Octahedron"), *_both("Dodecahedron"), *_both("Icosahedron"),
    *_both("RhombicDodecahedron"),
    *_both("SierpinskiSponge", (0, (0.0, 0.0, 0.0), 1.0), (2, (0.1, 0.2, -0.3), 1.5),
           (3, (0.0, 0.0, 0.0), 2.0), (-1, (0.0, 0.0, 0.0), 1.0)),
    *_both("Teapot", (1.0,), (0.5,), (1.0,)),
    *_both("Teacup", (1.0,), (2.0,)),
    *_both("Teaspoon", (1.0,), (2.5,)),
]
# Drawn only in the call traces (no feedback): solids with freeglut's normal lines.
TRACE_ONLY: list[ShapeCase] = [
    ShapeCase("SolidSphere(1,6,4)+normals", "glutSolidSphere", (1.0, 6, 4), normals_visualized=True),
    ShapeCase("SolidCube(1)+normals", "glutSolidCube", (1.0,), normals_visualized=True),
    ShapeCase("SolidTeapot(1)+normals", "glutSolidTeapot", (1.0,), normals_visualized=True),
]


def setup(gl: Any) -> None:
    """The scene every shape is drawn in: an orthographic view of the origin, seen from above and
    to the side, two lights (directional and positional, different colours) and a specular
    material, smooth shading, no culling. Each vertex's lit colour depends on its normal."""
    gl.glViewport(0, 0, WIDTH, HEIGHT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(30.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-40.0, 0.0, 1.0, 0.0)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.55, 0.45, 0.35, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.3, 0.3, 0.3, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-3.0, 1.0, 4.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.15, 0.3, 0.5, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.2, 0.2, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.7, 0.5, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)


def draw(glut: Any, case: ShapeCase) -> None:
    """Draw the case's shape with ``glut`` (fixedgl.GLUT or the libglut wrapper)."""
    getattr(glut, case.function)(*case.args)
