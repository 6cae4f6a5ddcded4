"""The software rasterizer: the :class:`~fixedgl.pipeline.batch.RasterSink` of a context.

``draw`` takes the primitives of one batch in window coordinates, rasterizes them (points,
lines, triangles), colors the fragments and applies the per-fragment operations, reading the
context's state at that moment. ``image`` gives the frame.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING

import numpy as np

from fixedgl import constants as gl
from fixedgl.pipeline.batch import WindowPrimitives
from fixedgl.raster import lines, points, triangles
from fixedgl.raster.fragments import Fragments, active_texture, needs_lod, process
from fixedgl.raster.framebuffer import Framebuffer, Rect

if TYPE_CHECKING:
    from fixedgl.context import Context


class Rasterizer:
    """A framebuffer of the context's size and the stages that draw into it."""

    def __init__(self, ctx: Context, width: int, height: int) -> None:
        self._ctx = weakref.ref(ctx)
        self.framebuffer = Framebuffer(width, height)

    @property
    def ctx(self) -> Context:
        ctx = self._ctx()
        if ctx is None:
            raise RuntimeError("the context of this rasterizer no longer exists")
        return ctx

    def region(self) -> Rect:
        """Where fragments may be written: the window, cut by the scissor box when enabled."""
        ctx = self.ctx
        box = ctx.scissor.box if ctx.enabled[gl.GL_SCISSOR_TEST] else None
        return self.framebuffer.rect(box)

    def draw(self, primitives: WindowPrimitives) -> None:
        ctx = self.ctx
        region = self.region()
        if primitives.kind == "triangles":
            derivatives = needs_lod(active_texture(ctx))
            chunks = triangles.rasterize(primitives.window, region, self.framebuffer.height, derivatives)
        elif primitives.kind == "lines":
            chunks = [lines.rasterize(primitives.window, ctx.line.width, region, self.framebuffer.height)]
        else:
            chunks = [points.rasterize(primitives.window, ctx.point.size, region)]
        for fragments in chunks:
            if fragments is not None and len(fragments):
                self._apply(fragments, primitives)

    def _apply(self, fragments: Fragments, primitives: WindowPrimitives) -> None:
        process(self.ctx, self.framebuffer, fragments, primitives)

    def image(self) -> np.ndarray:
        """The frame: (height, width, 4) uint8 RGBA, top row first."""
        return self.framebuffer.image()
