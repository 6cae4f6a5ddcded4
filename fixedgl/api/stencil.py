"""glStencilFunc, glStencilOp, glStencilMask, glClearStencil: the stencil state (GL 2.1 sections
4.1.5 and 4.2.3) of the context's 8-bit stencil buffer (or of none: ``Context(stencil=False)``).

The stencil test is state only for now (the rasterizer does not apply it yet); glClear clears the
buffer (:func:`fixedgl.api.framebuffer.glClear`). Values are kept as Mesa keeps them: the
reference and the clear value as given (GLint), the masks as GLuint; GL_STENCIL_REF reads back
clamped to the buffer's range, the masks read back as unsigned values (saturated as integers).
"""

from __future__ import annotations

from dataclasses import replace

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.framebuffer import DEPTH_FUNCS
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum

__all__ = ["glClearStencil", "glStencilFunc", "glStencilMask", "glStencilOp"]

STENCIL_OPS = (gl.GL_KEEP, gl.GL_ZERO, gl.GL_REPLACE, gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT,
               gl.GL_INCR_WRAP, gl.GL_DECR_WRAP)


def _uint(call: str, value: object) -> int:
    """A GLuint argument (C's conversion: the low 32 bits)."""
    return convert.integer(call, value) & 0xFFFFFFFF


@entry_point()
def glStencilFunc(ctx: Context, func: int, ref: int, mask: int) -> None:
    if func not in DEPTH_FUNCS:
        raise invalid_enum(f"glStencilFunc: {func!r} is not a comparison")
    ctx.stencil = replace(ctx.stencil, func=convert.named(func, DEPTH_FUNCS),
                          ref=convert.integer("glStencilFunc", ref), value_mask=_uint("glStencilFunc", mask))


@entry_point()
def glStencilOp(ctx: Context, fail: int, zfail: int, zpass: int) -> None:
    for op in (fail, zfail, zpass):
        if op not in STENCIL_OPS:
            raise invalid_enum(f"glStencilOp: {op!r} is not a stencil operation")
    fail, zfail, zpass = (convert.named(op, STENCIL_OPS) for op in (fail, zfail, zpass))
    ctx.stencil = replace(ctx.stencil, fail=fail, depth_fail=zfail, depth_pass=zpass)


@entry_point()
def glStencilMask(ctx: Context, mask: int) -> None:
    ctx.stencil = replace(ctx.stencil, write_mask=_uint("glStencilMask", mask))


@entry_point()
def glClearStencil(ctx: Context, s: int) -> None:
    ctx.stencil = replace(ctx.stencil, clear=convert.integer("glClearStencil", s))


QUERIES = {
    gl.GL_STENCIL_FUNC: (lambda c: c.stencil.func, "exact"),
    gl.GL_STENCIL_REF: (lambda c: min(max(c.stencil.ref, 0), (1 << c.stencil_bits) - 1), "integer"),
    gl.GL_STENCIL_VALUE_MASK: (lambda c: c.stencil.value_mask, "integer"),
    gl.GL_STENCIL_FAIL: (lambda c: c.stencil.fail, "exact"),
    gl.GL_STENCIL_PASS_DEPTH_FAIL: (lambda c: c.stencil.depth_fail, "exact"),
    gl.GL_STENCIL_PASS_DEPTH_PASS: (lambda c: c.stencil.depth_pass, "exact"),
    gl.GL_STENCIL_WRITEMASK: (lambda c: c.stencil.write_mask, "integer"),
    gl.GL_STENCIL_CLEAR_VALUE: (lambda c: c.stencil.clear, "integer"),
    gl.GL_STENCIL_BITS: (lambda c: c.stencil_bits, "exact"),
}
