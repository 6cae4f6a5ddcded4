"""A batch of vertices on their way through the pipeline, and how immediate mode builds one."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from fixedgl.state import CurrentState, MaterialState


@dataclass
class VertexBatch:
    """The vertices of one glBegin/glEnd or one glDraw* call, in object space.

    ``material_runs`` lists (first vertex, front, back) where glMaterial changed the material
    between vertices; empty means every vertex uses the context's material.

    ``runs`` lists (mode, first vertex, vertex count) when the batch holds several consecutive
    polygon primitives of a display list drawn as one (empty: one primitive of ``mode``).

    ``secondary_colors``: (N, 4) per-vertex secondary colors (glSecondaryColor between glBegin and
    glEnd, or the secondary color array), which GL_COLOR_SUM adds when lighting is off; None: the
    current secondary color for every vertex. ``fog_coords``: (N,) per-vertex fog coordinates
    (glFogCoord between glBegin and glEnd, or the fog coordinate array); None: the current one.

    ``static``: the batch is immutable geometry (recorded in a display list), so its lit colors
    can be reused while the state they depend on is unchanged (:mod:`fixedgl.pipeline.reuse`);
    ``source``: for a draw from client arrays, what :mod:`fixedgl.pipeline.reuse` needs to check
    that the arrays are unchanged (None: not reusable).
    """

    mode: int
    positions: np.ndarray  # (N, 4)
    normals: np.ndarray  # (N, 3)
    colors: np.ndarray  # (N, 4)
    texcoords: np.ndarray  # (N, 4)
    edge_flags: np.ndarray  # (N,) bool
    material_runs: list[tuple[int, MaterialState, MaterialState]] = field(default_factory=list)
    runs: tuple[tuple[int, int, int], ...] = ()
    secondary_colors: np.ndarray | None = None
    fog_coords: np.ndarray | None = None
    static: bool = False
    source: Any = None

    def __len__(self) -> int:
        return len(self.positions)

    def freeze(self) -> VertexBatch:
        """Mark the batch static (immutable geometry) and its arrays read-only."""
        for values in (self.positions, self.normals, self.colors, self.texcoords, self.edge_flags,
                       self.secondary_colors, self.fog_coords):
            if values is not None:
                values.flags.writeable = False
        self.static = True
        return self


PER_VERTEX_ARRAYS = ("positions", "normals", "colors", "texcoords", "edge_flags")
OPTIONAL_PER_VERTEX_ARRAYS = ("secondary_colors", "fog_coords")


def merge_batches(parts: list[VertexBatch]) -> VertexBatch | None:
    """Consecutive batches of polygon primitives as one batch (``runs`` keeps each primitive's
    mode and vertices), or None where they cannot be one: a part has per-vertex materials or is
    itself merged, or an optional array is given by some parts only."""
    if any(part.material_runs or part.runs for part in parts):
        return None
    arrays = {name: np.concatenate([getattr(part, name) for part in parts]) for name in PER_VERTEX_ARRAYS}
    for name in OPTIONAL_PER_VERTEX_ARRAYS:
        given = [getattr(part, name) is not None for part in parts]
        if any(given) and not all(given):
            return None
        if all(given):
            arrays[name] = np.concatenate([getattr(part, name) for part in parts])
    firsts = np.cumsum([0, *(len(part) for part in parts[:-1])])
    return VertexBatch(mode=parts[0].mode, **arrays,
                       runs=tuple((part.mode, int(first), len(part)) for part, first in zip(parts, firsts)))


class ImmediateBatch:
    """What glVertex records between glBegin and glEnd: each position with the current
    attributes (an immutable record, so recording is one append) and material changes."""

    def __init__(self, mode: int) -> None:
        self.mode = mode
        self.positions: list[tuple[float, float, float, float]] = []
        self.attributes: list[CurrentState] = []
        self.material_runs: list[tuple[int, MaterialState, MaterialState]] = []
        self.secondary_varies = False  # glSecondaryColor was called inside the primitive
        self.fog_varies = False  # glFogCoord was called inside the primitive

    def add_vertex(self, position: tuple[float, float, float, float], current: CurrentState) -> None:
        self.positions.append(position)
        self.attributes.append(current)

    def material_changed(self, front: MaterialState, back: MaterialState) -> None:
        start = len(self.positions)
        if self.material_runs and self.material_runs[-1][0] == start:
            self.material_runs.pop()
        self.material_runs.append((start, front, back))

    def to_batch(self, initial: tuple[MaterialState, MaterialState]) -> VertexBatch:
        """The recorded vertices as arrays; ``initial`` is the material at glBegin."""
        attributes = self.attributes
        runs = self.material_runs
        if runs and runs[0][0] != 0:
            runs = [(0, *initial), *runs]
        count = len(self.positions)
        return VertexBatch(
            mode=self.mode,
            positions=np.array(self.positions, dtype=np.float64).reshape(count, 4),
            normals=np.array([a.normal for a in attributes], dtype=np.float64).reshape(count, 3),
            colors=np.array([a.color for a in attributes], dtype=np.float64).reshape(count, 4),
            texcoords=np.array([a.texture_coords for a in attributes], dtype=np.float64).reshape(count, 4),
            edge_flags=np.array([a.edge_flag for a in attributes], dtype=bool).reshape(count),
            material_runs=[r for r in runs if r[0] < count],
            secondary_colors=np.array([a.secondary_color for a in attributes],
                                      dtype=np.float64).reshape(count, 4) if self.secondary_varies else None,
            fog_coords=np.array([a.fog_coord for a in attributes],
                                dtype=np.float64).reshape(count) if self.fog_varies else None,
        )


@dataclass
class WindowPrimitives:
    """Primitives ready to rasterize: (M, k, ...) arrays, k = 1, 2 or 3 vertices each.

    ``window`` holds x, y, z in window coordinates and the clip w (for perspective-correct
    interpolation); colors are the ones selected for each primitive (facing, flat shading).
    ``fog``: each vertex's fog coordinate (M, k, 1), given with fog enabled; ``front_facing``:
    (M,) whether each primitive is front facing (None: all are, as points and lines are).
    """

    kind: str  # "points", "lines" or "triangles"
    window: np.ndarray
    primary: np.ndarray
    secondary: np.ndarray
    texcoords: np.ndarray
    fog: np.ndarray | None = None
    front_facing: np.ndarray | None = None
    stipple_resets: np.ndarray | None = None  # (M,) lines that restart the line stipple (None: all)


class RasterSink(Protocol):
    """What GL_RENDER hands its primitives to (the software rasterizer, or a GL backend)."""

    def draw(self, primitives: WindowPrimitives) -> None: ...
