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
from fixedgl.raster import lines, offset, points, stages, stipple, triangles
from fixedgl.raster.framebuffer import Framebuffer, Rect
from fixedgl.raster.stages import scissor

if TYPE_CHECKING:
    from fixedgl.context import Context


class Rasterizer:
    """A framebuffer of the context's size and the stages that draw into it."""

    def __init__(self, ctx: Context, width: int, height: int) -> None:
        self._ctx = weakref.ref(ctx)
        self.framebuffer = Framebuffer(width, height)
        self.line_stipple = stipple.LineStipple()

    @property
    def ctx(self) -> Context:
        ctx = self._ctx()
        if ctx is None:
            raise RuntimeError("the context of this rasterizer no longer exists")
        return ctx

    def region(self) -> Rect:
        """Where fragments may be written: the window, cut by the scissor box when enabled."""
        return scissor.region(scissor.snapshot(self.ctx), self.framebuffer)

    def draw(self, primitives: WindowPrimitives) -> None:
        ctx = self.ctx
        state = stages.snapshot(ctx)
        region = scissor.region(state.scissor, self.framebuffer)
        if primitives.kind == "triangles":
            derivatives = state.texturing is not None and state.texturing.derivatives
            chunks = triangles.rasterize(primitives.window, region, self.framebuffer.height, derivatives)
            polygon_offset = offset.snapshot(ctx, gl.GL_FILL)
            if polygon_offset is not None:
                offsets = offset.depth_offsets(polygon_offset, primitives.window)
                for fragments in chunks:
                    fragments.z = offset.offset_z(fragments.z, offsets[fragments.prim])
            pattern = stipple.snapshot(ctx)
            if pattern is not None:
                chunks = [fragments.take(stipple.kept(pattern, fragments)) for fragments in chunks]
        elif primitives.kind == "lines":
            if ctx.enabled[gl.GL_LINE_STIPPLE]:
                line = ctx.line
                primitives = self.line_stipple.split(primitives, line.stipple_pattern, line.stipple_repeat)
            chunks = [lines.rasterize(primitives.window, ctx.line.width, region, self.framebuffer.height)]
        else:
            chunks = [points.rasterize(primitives.window, ctx.point.size, region)]
        for fragments in chunks:
            if fragments is not None and len(fragments):
                stages.run(state, self.framebuffer, fragments, primitives, ctx.queries.count_samples)

    def image(self) -> np.ndarray:
        """The frame: (height, width, 4) uint8 RGBA, top row first."""
        return self.framebuffer.image()
