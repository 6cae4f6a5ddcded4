"""A stand-in GL module that records the GL calls GLU makes, for tests and inspection.

:class:`Recorder` has the GL functions GLU calls (glBegin, glEnd, glNormal3f, glTexCoord2f,
glVertex3f and the matrix commands); each appends ``(name, *arguments)`` to :attr:`Recorder.calls`
with floats as Python floats. :meth:`Recorder.primitives` replays the calls the way GL would
latch them: every vertex gets the normal and texture coordinates current when it was given.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

Call = tuple[Any, ...]


@dataclass
class Primitive:
    """One glBegin/glEnd block: the mode, and per vertex its position, normal and texcoord."""

    mode: int
    vertices: list[tuple[float, float, float]] = field(default_factory=list)
    normals: list[tuple[float, float, float]] = field(default_factory=list)
    texcoords: list[tuple[float, float, float, float]] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.vertices)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Vertices (N, 3), normals (N, 3) and texture coordinates (N, 4) as float64 arrays."""
        return (np.array(self.vertices, dtype=np.float64).reshape(-1, 3),
                np.array(self.normals, dtype=np.float64).reshape(-1, 3),
                np.array(self.texcoords, dtype=np.float64).reshape(-1, 4))


class Recorder:
    """Records calls instead of drawing. ``normal``/``texcoord``: the current values at the start."""

    def __init__(self, normal: tuple[float, float, float] = (0.0, 0.0, 1.0),
                 texcoord: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)) -> None:
        self.calls: list[Call] = []
        self.initial_normal = tuple(float(v) for v in normal)
        self.initial_texcoord = tuple(float(v) for v in texcoord)

    def _record(self, name: str, *args: Any) -> None:
        self.calls.append((name, *args))

    # --- the functions GLU calls --------------------------------------------------------------
    def glBegin(self, mode: int) -> None:
        self._record("glBegin", int(mode))

    def glEnd(self) -> None:
        self._record("glEnd")

    def glNormal3f(self, x: float, y: float, z: float) -> None:
        self._record("glNormal3f", float(x), float(y), float(z))

    def glTexCoord2f(self, s: float, t: float) -> None:
        self._record("glTexCoord2f", float(s), float(t))

    def glVertex3f(self, x: float, y: float, z: float) -> None:
        self._record("glVertex3f", float(x), float(y), float(z))

    def glMultMatrixd(self, m: Any) -> None:
        self._record("glMultMatrixd", *(float(v) for v in np.asarray(m, dtype=np.float64).reshape(-1)))

    def glMultMatrixf(self, m: Any) -> None:
        self._record("glMultMatrixf", *(float(v) for v in np.asarray(m, dtype=np.float64).reshape(-1)))

    def glTranslated(self, x: float, y: float, z: float) -> None:
        self._record("glTranslated", float(x), float(y), float(z))

    def glTranslatef(self, x: float, y: float, z: float) -> None:
        self._record("glTranslatef", float(x), float(y), float(z))

    def glScaled(self, x: float, y: float, z: float) -> None:
        self._record("glScaled", float(x), float(y), float(z))

    def glScalef(self, x: float, y: float, z: float) -> None:
        self._record("glScalef", float(x), float(y), float(z))

    def glOrtho(self, left: float, right: float, bottom: float, top: float, near: float,
                far: float) -> None:
        self._record("glOrtho", *(float(v) for v in (left, right, bottom, top, near, far)))

    # --- reading the record ---------------------------------------------------------------------
    def names(self) -> list[str]:
        return [call[0] for call in self.calls]

    def primitives(self) -> list[Primitive]:
        """The glBegin/glEnd blocks with each vertex's latched normal and texture coordinates."""
        normal, texcoord = self.initial_normal, self.initial_texcoord
        found: list[Primitive] = []
        current: Primitive | None = None
        for name, *args in self.calls:
            if name == "glBegin":
                current = Primitive(args[0])
            elif name == "glEnd":
                if current is not None:
                    found.append(current)
                current = None
            elif name == "glNormal3f":
                normal = tuple(args)
            elif name == "glTexCoord2f":
                texcoord = (args[0], args[1], 0.0, 1.0)
            elif name == "glVertex3f" and current is not None:
                current.vertices.append(tuple(args))
                current.normals.append(normal)
                current.texcoords.append(texcoord)
        return found
