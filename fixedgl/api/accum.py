"""glAccum and glClearAccum: the accumulation buffer (GL 2.1 section 4.2.4).

The context has a 16-bit signed normalized accumulation buffer (GL_ACCUM_*_BITS are 16, as in
the OSMesa context the compatibility tests compare with) unless made with ``Context(accum=False)``,
where glAccum is GL_INVALID_OPERATION as in Mesa; :meth:`Framebuffer.accum` does the operations.
Like Mesa, glAccum works over the draw buffer's region cut by the scissor box, and only in
GL_RENDER mode; GL_ACCUM and GL_LOAD read nothing when the read buffer is GL_NONE, and GL_RETURN
writes nothing when the draw buffer is GL_NONE.
"""

from __future__ import annotations

from dataclasses import replace

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation
from fixedgl.raster.rasterizer import Rasterizer

__all__ = ["glAccum", "glClearAccum"]

ACCUM_OPS = (gl.GL_ACCUM, gl.GL_LOAD, gl.GL_RETURN, gl.GL_MULT, gl.GL_ADD)


@entry_point()
def glClearAccum(ctx: Context, red: float, green: float, blue: float, alpha: float) -> None:
    values = (red, green, blue, alpha)
    rgba = tuple(convert.clamp(convert.scalar("glClearAccum", v), -1.0, 1.0) for v in values)
    ctx.accum = replace(ctx.accum, clear=rgba)


@entry_point()
def glAccum(ctx: Context, op: int, value: float) -> None:
    if op not in ACCUM_OPS:
        raise invalid_enum(f"glAccum: {op!r} is not an accumulation operation")
    if not ctx.accum_bits:
        raise invalid_operation("glAccum: the context has no accumulation buffer")
    value = convert.as_gl_float(convert.scalar("glAccum", value))
    raster = ctx.raster
    if (ctx.render_mode != gl.GL_RENDER or not isinstance(raster, Rasterizer)
            or ctx.enabled[gl.GL_RASTERIZER_DISCARD]):
        return
    raster.framebuffer.accum(convert.named(op, ACCUM_OPS), value, raster.region(),
                             ctx.color_buffer.color_mask, read_color=ctx.read_buffer != gl.GL_NONE,
                             write_color=ctx.color_buffer.draw_buffer != gl.GL_NONE)


QUERIES = {
    gl.GL_ACCUM_CLEAR_VALUE: (lambda c: c.accum.clear, "mapped"),
    **{bits: ((lambda c: c.accum_bits), "exact")
       for bits in (gl.GL_ACCUM_RED_BITS, gl.GL_ACCUM_GREEN_BITS, gl.GL_ACCUM_BLUE_BITS,
                    gl.GL_ACCUM_ALPHA_BITS)},
}
