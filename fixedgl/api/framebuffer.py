"""Framebuffer and per-fragment state: glClear*, glColorMask, glAlphaFunc, glDepthFunc, glDepthMask,
glScissor, glBlendFunc[Separate], glBlendEquation[Separate], glBlendColor, glLogicOp, glDrawBuffer,
glReadBuffer, glIndexMask, glClearIndex, glSampleCoverage, glPointSize, glLineWidth,
glPixelStore*, glFlush, glFinish.

The window has one RGBA color buffer (single-buffered unless ``Context(double_buffered=True)``);
the buffers glDrawBuffer and glReadBuffer accept are those Mesa's OSMesa context accepts (its
framebuffer has front-left and back-left color buffers, which are one buffer, as fixedgl's), the
stereo right and aux buffers are GL_INVALID_OPERATION. Color index state (glIndexMask, glClearIndex) is
kept and queried as an RGBA context keeps it; it changes no pixel. glSampleCoverage is state only
(the framebuffer has no sample buffers).

glReadPixels is in :mod:`fixedgl.api.pixels`.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from fixedgl import constants as gl
from fixedgl import convert, frames
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.raster.framebuffer import Framebuffer
from fixedgl.raster.rasterizer import Rasterizer

__all__ = [
    "glAlphaFunc", "glBlendColor", "glBlendEquation", "glBlendEquationSeparate", "glBlendFunc",
    "glBlendFuncSeparate", "glClear", "glClearColor", "glClearDepth", "glClearIndex", "glColorMask",
    "glDepthFunc", "glDepthMask", "glDrawBuffer", "glFinish", "glFlush", "glIndexMask", "glLineWidth",
    "glLogicOp", "glPixelStoref", "glPixelStorei", "glPointSize", "glReadBuffer",
    "glSampleCoverage", "glScissor",
]

CLEARABLE = (gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT
             | gl.GL_ACCUM_BUFFER_BIT)
DEPTH_FUNCS = (gl.GL_NEVER, gl.GL_LESS, gl.GL_EQUAL, gl.GL_LEQUAL, gl.GL_GREATER, gl.GL_NOTEQUAL,
               gl.GL_GEQUAL, gl.GL_ALWAYS)
BLEND_FACTORS = (
    gl.GL_ZERO, gl.GL_ONE, gl.GL_SRC_COLOR, gl.GL_ONE_MINUS_SRC_COLOR, gl.GL_DST_COLOR,
    gl.GL_ONE_MINUS_DST_COLOR, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_DST_ALPHA,
    gl.GL_ONE_MINUS_DST_ALPHA, gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_COLOR,
    gl.GL_CONSTANT_ALPHA, gl.GL_ONE_MINUS_CONSTANT_ALPHA, gl.GL_SRC_ALPHA_SATURATE,
)
BLEND_EQUATIONS = (gl.GL_FUNC_ADD, gl.GL_FUNC_SUBTRACT, gl.GL_FUNC_REVERSE_SUBTRACT, gl.GL_MIN, gl.GL_MAX)
LOGIC_OPS = (
    gl.GL_CLEAR, gl.GL_AND, gl.GL_AND_REVERSE, gl.GL_COPY, gl.GL_AND_INVERTED, gl.GL_NOOP, gl.GL_XOR,
    gl.GL_OR, gl.GL_NOR, gl.GL_EQUIV, gl.GL_INVERT, gl.GL_OR_REVERSE, gl.GL_COPY_INVERTED,
    gl.GL_OR_INVERTED, gl.GL_NAND, gl.GL_SET,
)
# Color buffers of the window: those the context has, and those it lacks (GL_INVALID_OPERATION).
DRAW_BUFFERS = (gl.GL_NONE, gl.GL_FRONT, gl.GL_FRONT_LEFT, gl.GL_LEFT, gl.GL_FRONT_AND_BACK, gl.GL_BACK,
                gl.GL_BACK_LEFT)
ABSENT_BUFFERS = frozenset({gl.GL_FRONT_RIGHT, gl.GL_BACK_RIGHT, gl.GL_RIGHT, gl.GL_AUX0, gl.GL_AUX1,
                            gl.GL_AUX2, gl.GL_AUX3})
COLOR_ATTACHMENTS = range(0x8CE0, 0x8D00)  # GL_COLOR_ATTACHMENT0..31: a framebuffer object's
PIXEL_STORE = {
    gl.GL_PACK_ALIGNMENT: "pack_alignment", gl.GL_UNPACK_ALIGNMENT: "unpack_alignment",
    gl.GL_PACK_ROW_LENGTH: "pack_row_length", gl.GL_UNPACK_ROW_LENGTH: "unpack_row_length",
    gl.GL_PACK_SKIP_ROWS: "pack_skip_rows", gl.GL_UNPACK_SKIP_ROWS: "unpack_skip_rows",
    gl.GL_PACK_SKIP_PIXELS: "pack_skip_pixels", gl.GL_UNPACK_SKIP_PIXELS: "unpack_skip_pixels",
    gl.GL_PACK_IMAGE_HEIGHT: "pack_image_height", gl.GL_UNPACK_IMAGE_HEIGHT: "unpack_image_height",
    gl.GL_PACK_SKIP_IMAGES: "pack_skip_images", gl.GL_UNPACK_SKIP_IMAGES: "unpack_skip_images",
}
PIXEL_STORE_FLAGS = {
    gl.GL_PACK_SWAP_BYTES: "pack_swap_bytes", gl.GL_UNPACK_SWAP_BYTES: "unpack_swap_bytes",
    gl.GL_PACK_LSB_FIRST: "pack_lsb_first", gl.GL_UNPACK_LSB_FIRST: "unpack_lsb_first",
}


def _unit(call: str, value: Any) -> float:
    return convert.clamp(convert.scalar(call, value), 0.0, 1.0)


def framebuffer_of(ctx: Context) -> Framebuffer:
    """The context's software framebuffer (GL_INVALID_OPERATION if it renders elsewhere)."""
    raster = ctx.raster
    if not isinstance(raster, Rasterizer):
        raise invalid_operation("this context has no software framebuffer")
    return raster.framebuffer


@entry_point()
def glClearColor(ctx: Context, red: float, green: float, blue: float, alpha: float) -> None:
    rgba = tuple(_unit("glClearColor", v) for v in (red, green, blue, alpha))
    ctx.color_buffer = replace(ctx.color_buffer, clear_color=rgba)


@entry_point()
def glClearDepth(ctx: Context, depth: float) -> None:
    ctx.depth_buffer = replace(ctx.depth_buffer, clear=_unit("glClearDepth", depth))


@entry_point()
def glClear(ctx: Context, mask: int) -> None:
    """Clear the buffers in ``mask`` inside the scissor box, through the color, depth and stencil
    write masks (color only when a draw buffer is selected)."""
    bits = convert.integer("glClear", mask)
    if bits & ~CLEARABLE:
        raise invalid_value(f"glClear: {bits:#x} has bits that name no buffer")
    raster = ctx.raster
    if (ctx.render_mode != gl.GL_RENDER or not isinstance(raster, Rasterizer)
            or ctx.enabled[gl.GL_RASTERIZER_DISCARD]):
        return  # as in Mesa, feedback, selection and rasterizer discard clear nothing
    region = raster.region()
    framebuffer = raster.framebuffer
    if bits & gl.GL_COLOR_BUFFER_BIT and ctx.color_buffer.draw_buffer != gl.GL_NONE:
        framebuffer.clear_color(ctx.color_buffer.clear_color, ctx.color_buffer.color_mask, region)
    if bits & gl.GL_DEPTH_BUFFER_BIT and ctx.depth_buffer.mask:
        framebuffer.clear_depth(ctx.depth_buffer.clear, region)
    if bits & gl.GL_STENCIL_BUFFER_BIT and ctx.stencil_bits:
        framebuffer.clear_stencil(ctx.stencil.clear, ctx.stencil.write_mask, region)
    if bits & gl.GL_ACCUM_BUFFER_BIT and ctx.accum_bits:  # a missing buffer is no error
        framebuffer.clear_accum(ctx.accum.clear, region)


@entry_point()
def glColorMask(ctx: Context, red: Any, green: Any, blue: Any, alpha: Any) -> None:
    mask = tuple(bool(convert.scalar("glColorMask", v)) for v in (red, green, blue, alpha))
    ctx.color_buffer = replace(ctx.color_buffer, color_mask=mask)


@entry_point()
def glDepthFunc(ctx: Context, func: int) -> None:
    if func not in DEPTH_FUNCS:
        raise invalid_enum(f"glDepthFunc: {func!r} is not a depth comparison")
    ctx.depth_buffer = replace(ctx.depth_buffer, func=convert.named(func, DEPTH_FUNCS))


@entry_point()
def glAlphaFunc(ctx: Context, func: int, ref: float) -> None:
    if func not in DEPTH_FUNCS:
        raise invalid_enum(f"glAlphaFunc: {func!r} is not a comparison")
    ctx.color_buffer = replace(ctx.color_buffer, alpha_func=convert.named(func, DEPTH_FUNCS),
                               alpha_ref=_unit("glAlphaFunc", ref))


@entry_point()
def glDepthMask(ctx: Context, flag: Any) -> None:
    ctx.depth_buffer = replace(ctx.depth_buffer, mask=bool(convert.scalar("glDepthMask", flag)))


@entry_point()
def glScissor(ctx: Context, x: int, y: int, width: int, height: int) -> None:
    x, y, width, height = (convert.integer("glScissor", v) for v in (x, y, width, height))
    if width < 0 or height < 0:
        raise invalid_value(f"glScissor: negative size {width} x {height}")
    ctx.scissor = replace(ctx.scissor, box=(x, y, width, height))


def _blend_factors(call: str, *factors: int) -> list[int]:
    for factor in factors:
        if factor not in BLEND_FACTORS:
            raise invalid_enum(f"{call}: {factor!r} is not a blend factor")
    return [convert.named(factor, BLEND_FACTORS) for factor in factors]


@entry_point()
def glBlendFunc(ctx: Context, sfactor: int, dfactor: int) -> None:
    """The source and destination factors of both the RGB and the alpha blend."""
    src, dst = _blend_factors("glBlendFunc", sfactor, dfactor)
    ctx.color_buffer = replace(ctx.color_buffer, blend_src_rgb=src, blend_dst_rgb=dst, blend_src_alpha=src,
                               blend_dst_alpha=dst)


@entry_point()
def glBlendFuncSeparate(ctx: Context, srcRGB: int, dstRGB: int, srcAlpha: int, dstAlpha: int) -> None:
    src_rgb, dst_rgb, src_alpha, dst_alpha = _blend_factors("glBlendFuncSeparate", srcRGB, dstRGB, srcAlpha,
                                                            dstAlpha)
    ctx.color_buffer = replace(ctx.color_buffer, blend_src_rgb=src_rgb, blend_dst_rgb=dst_rgb,
                               blend_src_alpha=src_alpha, blend_dst_alpha=dst_alpha)


def _blend_equations(call: str, *modes: int) -> list[int]:
    for mode in modes:
        if mode not in BLEND_EQUATIONS:
            raise invalid_enum(f"{call}: {mode!r} is not a blend equation")
    return [convert.named(mode, BLEND_EQUATIONS) for mode in modes]


@entry_point()
def glBlendEquation(ctx: Context, mode: int) -> None:
    (equation,) = _blend_equations("glBlendEquation", mode)
    ctx.color_buffer = replace(ctx.color_buffer, blend_equation_rgb=equation, blend_equation_alpha=equation)


@entry_point()
def glBlendEquationSeparate(ctx: Context, modeRGB: int, modeAlpha: int) -> None:
    rgb, alpha = _blend_equations("glBlendEquationSeparate", modeRGB, modeAlpha)
    ctx.color_buffer = replace(ctx.color_buffer, blend_equation_rgb=rgb, blend_equation_alpha=alpha)


@entry_point()
def glLogicOp(ctx: Context, opcode: int) -> None:
    if opcode not in LOGIC_OPS:
        raise invalid_enum(f"glLogicOp: {opcode!r} is not a logic operation")
    ctx.color_buffer = replace(ctx.color_buffer, logic_op=convert.named(opcode, LOGIC_OPS))


def _color_buffer(call: str, buffer: int, accepted: tuple[int, ...]) -> int:
    """``buffer`` if the window has it; GL_INVALID_OPERATION for one it lacks, else GL_INVALID_ENUM."""
    if buffer in accepted:
        return convert.named(buffer, accepted)
    if buffer in ABSENT_BUFFERS or buffer in COLOR_ATTACHMENTS:
        raise invalid_operation(f"{call}: the window has no color buffer {buffer!r}")
    raise invalid_enum(f"{call}: {buffer!r} is not a color buffer")


@entry_point()
def glDrawBuffer(ctx: Context, mode: int) -> None:
    buffer = _color_buffer("glDrawBuffer", mode, DRAW_BUFFERS)
    ctx.color_buffer = replace(ctx.color_buffer, draw_buffer=buffer)


@entry_point()
def glReadBuffer(ctx: Context, mode: int) -> None:
    ctx.read_buffer = _color_buffer("glReadBuffer", mode, DRAW_BUFFERS)


@entry_point()
def glIndexMask(ctx: Context, mask: int) -> None:
    mask = convert.to_gl_uint_bits(convert.integer("glIndexMask", mask))
    ctx.color_buffer = replace(ctx.color_buffer, index_mask=mask)


@entry_point()
def glClearIndex(ctx: Context, c: float) -> None:
    index = convert.to_gl_uint_bits(convert.as_gl_float(convert.scalar("glClearIndex", c)))
    ctx.color_buffer = replace(ctx.color_buffer, index_clear=index)


@entry_point()
def glSampleCoverage(ctx: Context, value: float, invert: Any) -> None:
    ctx.multisample = replace(ctx.multisample, coverage_value=_unit("glSampleCoverage", value),
                              coverage_invert=bool(convert.scalar("glSampleCoverage", invert)))


@entry_point()
def glBlendColor(ctx: Context, red: float, green: float, blue: float, alpha: float) -> None:
    rgba = tuple(_unit("glBlendColor", v) for v in (red, green, blue, alpha))
    ctx.color_buffer = replace(ctx.color_buffer, blend_color=rgba)


@entry_point()
def glPointSize(ctx: Context, size: float) -> None:
    value = convert.scalar("glPointSize", size)
    if not value > 0:
        raise invalid_value(f"glPointSize: size {value} is not positive")
    ctx.point = replace(ctx.point, size=value)


@entry_point()
def glLineWidth(ctx: Context, width: float) -> None:
    value = convert.scalar("glLineWidth", width)
    if not value > 0:
        raise invalid_value(f"glLineWidth: width {value} is not positive")
    ctx.line = replace(ctx.line, width=value)


def _pixel_store(ctx: Context, call: str, pname: int, param: Any) -> None:
    value = convert.integer(call, param)
    if pname in PIXEL_STORE_FLAGS:
        ctx.pixel_store = replace(ctx.pixel_store, **{PIXEL_STORE_FLAGS[pname]: value != 0})
        return
    field = PIXEL_STORE.get(pname)
    if field is None:
        raise invalid_enum(f"{call}: {pname!r} is not a pixel storage parameter")
    if field.endswith("alignment") and value not in (1, 2, 4, 8):
        raise invalid_value(f"{call}: alignment {value} is not 1, 2, 4 or 8")
    if value < 0:
        raise invalid_value(f"{call}: {pname!r} must not be negative")
    ctx.pixel_store = replace(ctx.pixel_store, **{field: value})


@entry_point(listable=False)
def glPixelStorei(ctx: Context, pname: int, param: int) -> None:
    _pixel_store(ctx, "glPixelStorei", pname, param)


@entry_point(listable=False)
def glPixelStoref(ctx: Context, pname: int, param: float) -> None:
    _pixel_store(ctx, "glPixelStoref", pname, round(convert.scalar("glPixelStoref", param)))


@entry_point(listable=False)
def glFlush(ctx: Context) -> None:
    """Rendering is synchronous; tells frame listeners (``fixedgl.frames``) a frame is done."""
    frames.frame_finished(ctx, "glFlush")


@entry_point(listable=False)
def glFinish(ctx: Context) -> None:
    frames.frame_finished(ctx, "glFinish")


QUERIES = {
    gl.GL_BLEND_SRC: (lambda c: c.color_buffer.blend_src_rgb, "exact"),
    gl.GL_BLEND_DST: (lambda c: c.color_buffer.blend_dst_rgb, "exact"),
    gl.GL_BLEND_SRC_RGB: (lambda c: c.color_buffer.blend_src_rgb, "exact"),
    gl.GL_BLEND_DST_RGB: (lambda c: c.color_buffer.blend_dst_rgb, "exact"),
    gl.GL_BLEND_SRC_ALPHA: (lambda c: c.color_buffer.blend_src_alpha, "exact"),
    gl.GL_BLEND_DST_ALPHA: (lambda c: c.color_buffer.blend_dst_alpha, "exact"),
    gl.GL_BLEND_EQUATION_RGB: (lambda c: c.color_buffer.blend_equation_rgb, "exact"),
    gl.GL_BLEND_EQUATION_ALPHA: (lambda c: c.color_buffer.blend_equation_alpha, "exact"),
    gl.GL_LOGIC_OP_MODE: (lambda c: c.color_buffer.logic_op, "exact"),
    gl.GL_DRAW_BUFFER: (lambda c: c.color_buffer.draw_buffer, "exact"),
    gl.GL_READ_BUFFER: (lambda c: c.read_buffer, "exact"),
    gl.GL_INDEX_WRITEMASK: (lambda c: c.color_buffer.index_mask, "integer"),
    gl.GL_INDEX_CLEAR_VALUE: (lambda c: c.color_buffer.index_clear, "integer"),
    gl.GL_SAMPLE_COVERAGE_VALUE: (lambda c: c.multisample.coverage_value, "rounded"),
    gl.GL_SAMPLE_COVERAGE_INVERT: (lambda c: c.multisample.coverage_invert, "exact"),
    # The framebuffer has no sample buffers and no aux buffers.
    gl.GL_SAMPLE_BUFFERS: (lambda c: 0, "exact"),
    gl.GL_SAMPLES: (lambda c: 0, "exact"),
    gl.GL_AUX_BUFFERS: (lambda c: 0, "exact"),
}
