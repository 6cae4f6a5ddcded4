"""A stand-in GL module that records the vertex-array calls GLUT's shapes make.

:class:`ArrayRecorder` has the GL functions :mod:`fixedgl.glut` calls. Client-state and pointer
calls are recorded as they are; a draw call is recorded with the data GL would read: the index
list and, for every vertex drawn (in draw order), the values of each enabled array. So two
recordings are equal exactly when GL would receive the same primitives with the same vertices,
normals and texture coordinates, whatever arrays they came from. Each entry is a tuple
``(name, *arguments)`` in :attr:`ArrayRecorder.calls`; arrays are float32 numpy arrays.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from fixedgl import constants as gl

Call = tuple[Any, ...]
ARRAYS = {gl.GL_VERTEX_ARRAY: "vertex", gl.GL_NORMAL_ARRAY: "normal", gl.GL_TEXTURE_COORD_ARRAY: "texcoord"}


class ArrayRecorder:
    """Records GLUT's GL calls. ``current_color`` is what glGetFloatv(GL_CURRENT_COLOR) returns."""

    def __init__(self, current_color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)) -> None:
        self.calls: list[Call] = []
        self.enabled: set[str] = set()
        self.pointers: dict[str, np.ndarray] = {}
        self.current_color = np.asarray(current_color, dtype=np.float32)

    # --- client state and pointers ----------------------------------------------------------------
    def glEnableClientState(self, array: int) -> None:
        self.calls.append(("glEnableClientState", int(array)))
        self.enabled.add(ARRAYS[int(array)])

    def glDisableClientState(self, array: int) -> None:
        self.calls.append(("glDisableClientState", int(array)))
        self.enabled.discard(ARRAYS[int(array)])

    def _pointer(self, which: str, size: int, type_: int, stride: int, data: Any) -> None:
        if int(type_) != gl.GL_FLOAT or int(stride) != 0:
            raise ValueError("the recorder reads tightly packed GL_FLOAT arrays only")
        self.pointers[which] = np.asarray(data, dtype=np.float32).reshape(-1, size)

    def glVertexPointer(self, size: int, type: int, stride: int, pointer: Any) -> None:
        self.calls.append(("glVertexPointer", int(size), int(type), int(stride)))
        self._pointer("vertex", int(size), type, stride, pointer)

    def glNormalPointer(self, type: int, stride: int, pointer: Any) -> None:
        self.calls.append(("glNormalPointer", int(type), int(stride)))
        self._pointer("normal", 3, type, stride, pointer)

    def glTexCoordPointer(self, size: int, type: int, stride: int, pointer: Any) -> None:
        self.calls.append(("glTexCoordPointer", int(size), int(type), int(stride)))
        self._pointer("texcoord", int(size), type, stride, pointer)

    # --- draws ------------------------------------------------------------------------------------
    def _gathered(self, indices: np.ndarray) -> dict[str, np.ndarray]:
        return {name: self.pointers[name][indices] for name in sorted(self.enabled)}

    def glDrawArrays(self, mode: int, first: int, count: int) -> None:
        indices = np.arange(int(first), int(first) + int(count))
        self.calls.append(("glDrawArrays", int(mode), int(first), int(count), self._gathered(indices)))

    def glDrawElements(self, mode: int, count: int, type: int, indices: Any) -> None:
        if int(type) != gl.GL_UNSIGNED_SHORT:
            raise ValueError("GLUT draws with GL_UNSIGNED_SHORT indices")
        values = np.asarray(indices, dtype=np.uint16)[:int(count)]
        self.calls.append(("glDrawElements", int(mode), int(count), int(type), values.astype(np.int64),
                           self._gathered(values.astype(np.intp))))

    # --- the rest of what GLUT calls -----------------------------------------------------------------
    def glGetFloatv(self, pname: int) -> np.ndarray:
        self.calls.append(("glGetFloatv", int(pname)))
        if int(pname) != gl.GL_CURRENT_COLOR:
            raise ValueError("the recorder answers GL_CURRENT_COLOR only")
        return self.current_color.copy()

    def glColor4f(self, r: float, g: float, b: float, a: float) -> None:
        self.calls.append(("glColor4f", *(float(np.float32(v)) for v in (r, g, b, a))))

    def glViewport(self, x: int, y: int, width: int, height: int) -> None:
        self.calls.append(("glViewport", int(x), int(y), int(width), int(height)))

    def glBegin(self, mode: int) -> None:
        self.calls.append(("glBegin", int(mode)))

    def glEnd(self) -> None:
        self.calls.append(("glEnd",))

    def glVertex2f(self, x: float, y: float) -> None:
        self.calls.append(("glVertex2f", float(np.float32(x)), float(np.float32(y))))

    def glTranslatef(self, x: float, y: float, z: float) -> None:
        self.calls.append(("glTranslatef", *(float(np.float32(v)) for v in (x, y, z))))

    # --- reading the record ---------------------------------------------------------------------------
    def names(self) -> list[str]:
        return [call[0] for call in self.calls]

    def draws(self) -> list[Call]:
        return [call for call in self.calls if call[0] in ("glDrawArrays", "glDrawElements")]

    def to_json(self) -> list[list[Any]]:
        """The record as JSON data (arrays as lists of floats), the form the freeglut trace has."""
        out: list[list[Any]] = []
        for call in self.calls:
            entry: list[Any] = []
            for value in call:
                if isinstance(value, dict):
                    entry.append({k: v.astype(np.float64).reshape(-1).tolist() for k, v in value.items()})
                elif isinstance(value, np.ndarray):
                    entry.append(value.tolist())
                else:
                    entry.append(value)
            out.append(entry)
        return out
