"""The stencil test (GL 2.1 section 4.1.5): (ref & mask) compared with (stored & mask) by the
stencil function of the fragment's face; then the stencil operation of the outcome (the stencil
test failed, it passed and the depth test failed, both passed) replaces the stored index through
the face's write mask. Points, lines, bitmaps and pixel rectangles are front facing; a polygon's
fragments (filled, or its edges and vertices in line and point mode) take the polygon's facing.
With no stencil buffer the test always passes (GL 2.1 section 4.1.5)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.raster.stages.comparisons import COMPARISONS
from fixedgl.raster.state import StencilState

if TYPE_CHECKING:
    from fixedgl.context import Context


@dataclass(frozen=True)
class StencilFace:
    """One face's stencil function, reference (clamped to the buffer's range), masks and the
    operations for the three outcomes."""

    func: int
    ref: int
    value_mask: int
    fail: int
    depth_fail: int
    depth_pass: int
    write_mask: int

    def passes(self, stored: np.ndarray) -> np.ndarray:
        mask = self.value_mask & 0xFF
        return COMPARISONS[self.func](np.full(stored.shape, self.ref & mask, dtype=np.int32),
                                      stored.astype(np.int32) & mask)

    def operate(self, op: int, stored: np.ndarray) -> np.ndarray:
        """``stored`` (uint8) after ``op``, through the write mask."""
        if op == gl.GL_KEEP or self.write_mask & 0xFF == 0:
            return stored
        value = STENCIL_OPS[op](stored.astype(np.int32), self.ref)
        mask = self.write_mask & 0xFF
        return ((stored & (0xFF & ~mask)) | (value & mask)).astype(np.uint8)


@dataclass(frozen=True)
class Stencil:
    front: StencilFace
    back: StencilFace

    @property
    def same_faces(self) -> bool:
        return self.front == self.back


# glStencilOp's operations on the stored index (int32), given the reference.
STENCIL_OPS: dict[int, Callable[[np.ndarray, int], np.ndarray]] = {
    gl.GL_ZERO: lambda s, ref: np.zeros_like(s),
    gl.GL_REPLACE: lambda s, ref: np.full_like(s, ref),
    gl.GL_INCR: lambda s, ref: np.minimum(s + 1, 0xFF),
    gl.GL_DECR: lambda s, ref: np.maximum(s - 1, 0),
    gl.GL_INVERT: lambda s, ref: ~s & 0xFF,
    gl.GL_INCR_WRAP: lambda s, ref: (s + 1) & 0xFF,
    gl.GL_DECR_WRAP: lambda s, ref: (s - 1) & 0xFF,
}


def _face(state: StencilState, prefix: str, max_value: int) -> StencilFace:
    def field(name: str) -> int:
        return getattr(state, prefix + name)

    return StencilFace(field("func"), min(max(field("ref"), 0), max_value), field("value_mask"),
                       field("fail"), field("depth_fail"), field("depth_pass"), field("write_mask"))


def snapshot(ctx: Context) -> Stencil | None:
    """The stencil test of both faces, or None: disabled, or the framebuffer has no stencil buffer."""
    if not ctx.enabled[gl.GL_STENCIL_TEST] or ctx.stencil_bits == 0:
        return None
    max_value = (1 << ctx.stencil_bits) - 1
    return Stencil(_face(ctx.stencil, "", max_value), _face(ctx.stencil, "back_", max_value))
