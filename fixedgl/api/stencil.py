"""glStencilFunc, glStencilOp, glStencilMask, glClearStencil and GL 2.0's separate forms
glStencil{Func,Op,Mask}Separate: the stencil state (GL 2.1 sections 4.1.5 and 4.2.3) of the
context's 8-bit stencil buffer (or of none: ``Context(stencil=False)``).

The rasterizer applies the test (:mod:`fixedgl.raster.stages.stencil`); glClear clears the
buffer (:func:`fixedgl.api.framebuffer.glClear`) through the front face's write mask. Values are
kept as Mesa keeps them: the reference and the clear value as given (GLint), the masks as
GLuint; GL_STENCIL_REF reads back clamped to the buffer's range, the masks as unsigned values
(saturated as integers). The forms without a face set both faces.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.framebuffer import DEPTH_FUNCS
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum
from fixedgl.raster.state import StencilState

__all__ = ["glClearStencil", "glStencilFunc", "glStencilFuncSeparate", "glStencilMask",
           "glStencilMaskSeparate", "glStencilOp", "glStencilOpSeparate"]

STENCIL_OPS = (gl.GL_KEEP, gl.GL_ZERO, gl.GL_REPLACE, gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT,
               gl.GL_INCR_WRAP, gl.GL_DECR_WRAP)
# Field-name prefixes of the faces a face argument selects.
FACE_PREFIXES = {gl.GL_FRONT: ("",), gl.GL_BACK: ("back_",), gl.GL_FRONT_AND_BACK: ("", "back_")}
BOTH_FACES = FACE_PREFIXES[gl.GL_FRONT_AND_BACK]


def _uint(call: str, value: object) -> int:
    """A GLuint argument (C's conversion: the low 32 bits)."""
    return convert.integer(call, value) & 0xFFFFFFFF


def _faces(call: str, face: int) -> tuple[str, ...]:
    if face not in FACE_PREFIXES:
        raise invalid_enum(f"{call}: {face!r} is not GL_FRONT, GL_BACK or GL_FRONT_AND_BACK")
    return FACE_PREFIXES[convert.named(face, FACE_PREFIXES)]


def _set_faces(state: StencilState, faces: tuple[str, ...], **fields: int) -> StencilState:
    return replace(state, **{prefix + name: value for prefix in faces for name, value in fields.items()})


def _stencil_func(ctx: Context, call: str, faces: tuple[str, ...], func: int, ref: int, mask: int) -> None:
    if func not in DEPTH_FUNCS:
        raise invalid_enum(f"{call}: {func!r} is not a comparison")
    ctx.stencil = _set_faces(ctx.stencil, faces, func=convert.named(func, DEPTH_FUNCS),
                             ref=convert.integer(call, ref), value_mask=_uint(call, mask))


def _stencil_op(ctx: Context, call: str, faces: tuple[str, ...], fail: int, zfail: int, zpass: int) -> None:
    for op in (fail, zfail, zpass):
        if op not in STENCIL_OPS:
            raise invalid_enum(f"{call}: {op!r} is not a stencil operation")
    fail, zfail, zpass = (convert.named(op, STENCIL_OPS) for op in (fail, zfail, zpass))
    ctx.stencil = _set_faces(ctx.stencil, faces, fail=fail, depth_fail=zfail, depth_pass=zpass)


@entry_point()
def glStencilFunc(ctx: Context, func: int, ref: int, mask: int) -> None:
    _stencil_func(ctx, "glStencilFunc", BOTH_FACES, func, ref, mask)


@entry_point()
def glStencilFuncSeparate(ctx: Context, face: int, func: int, ref: int, mask: int) -> None:
    faces = _faces("glStencilFuncSeparate", face)
    _stencil_func(ctx, "glStencilFuncSeparate", faces, func, ref, mask)


@entry_point()
def glStencilOp(ctx: Context, fail: int, zfail: int, zpass: int) -> None:
    _stencil_op(ctx, "glStencilOp", BOTH_FACES, fail, zfail, zpass)


@entry_point()
def glStencilOpSeparate(ctx: Context, face: int, sfail: int, dpfail: int, dppass: int) -> None:
    faces = _faces("glStencilOpSeparate", face)
    _stencil_op(ctx, "glStencilOpSeparate", faces, sfail, dpfail, dppass)


@entry_point()
def glStencilMask(ctx: Context, mask: int) -> None:
    ctx.stencil = _set_faces(ctx.stencil, BOTH_FACES, write_mask=_uint("glStencilMask", mask))


@entry_point()
def glStencilMaskSeparate(ctx: Context, face: int, mask: int) -> None:
    faces = _faces("glStencilMaskSeparate", face)
    ctx.stencil = _set_faces(ctx.stencil, faces, write_mask=_uint("glStencilMaskSeparate", mask))


@entry_point()
def glClearStencil(ctx: Context, s: int) -> None:
    ctx.stencil = replace(ctx.stencil, clear=convert.integer("glClearStencil", s))


def _face_queries(prefix: str, pnames: tuple[int, ...]) -> dict[int, tuple[Callable[[Context], int], str]]:
    """The queries of one face: function, reference, value mask, the three operations, write mask."""
    func, ref, value_mask, fail, depth_fail, depth_pass, write_mask = pnames

    def field(name: str) -> Callable[[Context], int]:
        return lambda c: getattr(c.stencil, prefix + name)

    def clamped_ref(c: Context) -> int:
        return min(max(getattr(c.stencil, prefix + "ref"), 0), (1 << c.stencil_bits) - 1)

    return {
        func: (field("func"), "exact"),
        ref: (clamped_ref, "integer"),
        value_mask: (field("value_mask"), "integer"),
        fail: (field("fail"), "exact"),
        depth_fail: (field("depth_fail"), "exact"),
        depth_pass: (field("depth_pass"), "exact"),
        write_mask: (field("write_mask"), "integer"),
    }


QUERIES = {
    **_face_queries("", (gl.GL_STENCIL_FUNC, gl.GL_STENCIL_REF, gl.GL_STENCIL_VALUE_MASK, gl.GL_STENCIL_FAIL,
                         gl.GL_STENCIL_PASS_DEPTH_FAIL, gl.GL_STENCIL_PASS_DEPTH_PASS,
                         gl.GL_STENCIL_WRITEMASK)),
    **_face_queries("back_", (gl.GL_STENCIL_BACK_FUNC, gl.GL_STENCIL_BACK_REF, gl.GL_STENCIL_BACK_VALUE_MASK,
                              gl.GL_STENCIL_BACK_FAIL, gl.GL_STENCIL_BACK_PASS_DEPTH_FAIL,
                              gl.GL_STENCIL_BACK_PASS_DEPTH_PASS, gl.GL_STENCIL_BACK_WRITEMASK)),
    gl.GL_STENCIL_CLEAR_VALUE: (lambda c: c.stencil.clear, "integer"),
    gl.GL_STENCIL_BITS: (lambda c: c.stencil_bits, "exact"),
}
