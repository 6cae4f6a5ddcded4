"""Stipples.

Polygon stipple (GL 2.1 section 3.5.6): a filled polygon's fragment at window (x, y) is kept
only where bit (x mod 32, y mod 32) of the 32 x 32 pattern is set (row 0 the bottom one, bit 31
of a row its leftmost pixel: :class:`fixedgl.raster.state.PolygonStippleState`). Lines and points,
including the edges and vertices of polygons in GL_LINE / GL_POINT mode, are not stippled.

Line stipple (section 3.4.2), as llvmpipe's draw module does it: a line of length
``max(|dx|, |dy|)`` pixels counts ``ceil(length)`` steps of the stipple counter (kept from one
line to the next, reset where a line restarts the pattern); each run of steps whose pattern bit
``(counter / factor) mod 16`` is set becomes a segment of its own, its ends and attributes
interpolated linearly along the line, rasterized as any line."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.pipeline.batch import WindowPrimitives

if TYPE_CHECKING:
    from fixedgl.context import Context
    from fixedgl.raster.fragments import Fragments


def snapshot(ctx: Context) -> np.ndarray | None:
    """The pattern's rows as uint32 when GL_POLYGON_STIPPLE is on, else None."""
    if not ctx.enabled[gl.GL_POLYGON_STIPPLE]:
        return None
    return np.array(ctx.polygon_stipple.rows, dtype=np.uint32)


def kept(rows: np.ndarray, fragments: Fragments) -> np.ndarray:
    """The indices of the fragments the pattern keeps."""
    bits = (rows[fragments.y & 31] >> (31 - (fragments.x & 31)).astype(np.uint32)) & 1
    return np.flatnonzero(bits)


class LineStipple:
    """The line stipple counter of a framebuffer, carried from line to line."""

    def __init__(self) -> None:
        self.counter = 0

    def split(self, primitives: WindowPrimitives, pattern: int, factor: int) -> WindowPrimitives:
        """The "on" pieces of ``primitives`` (lines), in order, with their attributes."""
        window = primitives.window
        resets = primitives.stipple_resets
        pieces: list[tuple[int, float, float]] = []
        for m in range(len(window)):
            if resets is None or resets[m]:
                self.counter = 0
            dx, dy = np.abs(np.float32(window[m, 1, 0] - window[m, 0, 0])), \
                np.abs(np.float32(window[m, 1, 1] - window[m, 0, 1]))
            length = float(max(dx, dy))
            if not np.isfinite(length) or length <= 0:
                continue
            steps = int(np.ceil(length))
            counters = self.counter + np.arange(steps)
            on = ((pattern >> ((counters // factor) & 15)) & 1).astype(bool)
            self.counter += steps
            edges = np.diff(np.concatenate([[False], on, [False]]).astype(np.int8))
            for start, stop in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
                pieces.append((m, start / length, min(stop / length, 1.0)))
        source = np.array([m for m, _, _ in pieces], dtype=np.intp)
        t = np.array([[t0, t1] for _, t0, t1 in pieces], dtype=np.float64).reshape(-1, 2, 1)

        def along(values: np.ndarray | None) -> np.ndarray | None:
            if values is None:
                return None
            ends = values[source]
            return ends[:, :1] + (ends[:, 1:] - ends[:, :1]) * t

        return WindowPrimitives("lines", along(window), along(primitives.primary),
                                along(primitives.secondary), along(primitives.texcoords),
                                fog=along(primitives.fog))
