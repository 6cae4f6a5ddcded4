"""Framebuffer and per-fragment state: glClear*, glColorMask, glAlphaFunc, glDepthFunc, glDepthMask,
glScissor, glBlendFunc, glBlendColor, glPointSize, glLineWidth, glReadPixels, glPixelStore*,
glFlush, glFinish.

glReadPixels returns what PyOpenGL returns by default: ``bytes`` for GL_UNSIGNED_BYTE
(``OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING``), otherwise a numpy array of shape
(width, height[, components]) holding the rows bottom first in C order (PyOpenGL's layout:
reshape to (height, width, components) for an image). Like PyOpenGL it sets GL_PACK_ALIGNMENT
to 1 first, so rows are tightly packed.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert, frames
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_operation, invalid_value
from fixedgl.raster import pixels
from fixedgl.raster.framebuffer import Framebuffer
from fixedgl.raster.rasterizer import Rasterizer

__all__ = [
    "glAlphaFunc", "glBlendColor", "glBlendFunc", "glClear", "glClearColor", "glClearDepth", "glColorMask",
    "glDepthFunc", "glDepthMask", "glFinish", "glFlush", "glLineWidth", "glPixelStoref",
    "glPixelStorei", "glPointSize", "glReadPixels", "glScissor",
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
PIXEL_STORE = {
    gl.GL_PACK_ALIGNMENT: "pack_alignment", gl.GL_UNPACK_ALIGNMENT: "unpack_alignment",
    gl.GL_PACK_ROW_LENGTH: "pack_row_length", gl.GL_UNPACK_ROW_LENGTH: "unpack_row_length",
    gl.GL_PACK_SKIP_ROWS: "pack_skip_rows", gl.GL_UNPACK_SKIP_ROWS: "unpack_skip_rows",
    gl.GL_PACK_SKIP_PIXELS: "pack_skip_pixels", gl.GL_UNPACK_SKIP_PIXELS: "unpack_skip_pixels",
}
# Accepted, with no effect on fixedgl's tightly typed data (or no 3D images).
PIXEL_STORE_IGNORED = (gl.GL_PACK_SWAP_BYTES, gl.GL_UNPACK_SWAP_BYTES, gl.GL_PACK_LSB_FIRST,
                       gl.GL_UNPACK_LSB_FIRST, gl.GL_PACK_IMAGE_HEIGHT, gl.GL_UNPACK_IMAGE_HEIGHT,
                       gl.GL_PACK_SKIP_IMAGES, gl.GL_UNPACK_SKIP_IMAGES)


def _unit(call: str, value: Any) -> float:
    return min(max(convert.scalar(call, value), 0.0), 1.0)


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
    """Clear the buffers in ``mask`` inside the scissor box, through the color and depth masks."""
    bits = convert.integer("glClear", mask)
    if bits & ~CLEARABLE:
        raise invalid_value(f"glClear: {bits:#x} has bits that name no buffer")
    raster = ctx.raster
    if not isinstance(raster, Rasterizer):
        return
    region = raster.region()
    if bits & gl.GL_COLOR_BUFFER_BIT:
        raster.framebuffer.clear_color(ctx.color_buffer.clear_color, ctx.color_buffer.color_mask, region)
    if bits & gl.GL_DEPTH_BUFFER_BIT and ctx.depth_buffer.mask:
        raster.framebuffer.clear_depth(ctx.depth_buffer.clear, region)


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


@entry_point()
def glBlendFunc(ctx: Context, sfactor: int, dfactor: int) -> None:
    for factor in (sfactor, dfactor):
        if factor not in BLEND_FACTORS:
            raise invalid_enum(f"glBlendFunc: {factor!r} is not a blend factor")
    ctx.color_buffer = replace(ctx.color_buffer, blend_src=convert.named(sfactor, BLEND_FACTORS),
                               blend_dst=convert.named(dfactor, BLEND_FACTORS))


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
    if pname in PIXEL_STORE_IGNORED:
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


def glReadPixels(x: int, y: int, width: int, height: int, format: int, type: int, array: Any = None,
                 outputType: Any = bytes) -> Any:
    """Read a block of the framebuffer, in PyOpenGL's return conventions (see the module doc):
    ``array`` receives the data when given; ``outputType=bytes`` (the default) gives bytes for
    GL_UNSIGNED_BYTE, anything else an array."""
    return _read_pixels(x, y, width, height, format, type, array, outputType)


@entry_point(listable=False)
def _read_pixels(ctx: Context, x: int, y: int, width: int, height: int, format: int, type: int,
                 array: Any, outputType: Any) -> Any:
    x, y, width, height = (convert.integer("glReadPixels", v) for v in (x, y, width, height))
    if format not in pixels.READ_FORMATS:
        raise invalid_enum(f"glReadPixels: {format!r} is not a pixel format")
    if type not in pixels.TYPES:
        raise invalid_enum(f"glReadPixels: {type!r} is not a pixel type")
    if width < 0 or height < 0:
        raise invalid_value(f"glReadPixels: negative size {width} x {height}")
    framebuffer = framebuffer_of(ctx)
    if format == gl.GL_DEPTH_COMPONENT:
        depth = framebuffer.read_depth24(x, y, width, height)
        data = pixels.pack_depth(depth, type)
    else:
        data = pixels.pack_color(framebuffer.read_color(x, y, width, height), format, type)
    components = data.shape[-1]
    if array is not None:
        target = np.asarray(array)
        flat = np.ascontiguousarray(data).reshape(-1)
        if target.size < flat.size:
            raise ValueError(f"glReadPixels: the array holds {target.size} values, {flat.size} needed")
        target.reshape(-1)[:flat.size] = flat
        return array
    ctx.pixel_store = replace(ctx.pixel_store, pack_alignment=1)  # as PyOpenGL's SetupPixelRead
    shape = (width, height, components) if components > 1 else (width, height)
    result = np.ascontiguousarray(data).reshape(shape)
    if outputType is bytes and type == gl.GL_UNSIGNED_BYTE:
        return result.tobytes()
    return result


_read_pixels.__name__ = _read_pixels.__qualname__ = "glReadPixels"  # as errors name it


@entry_point(listable=False)
def glFlush(ctx: Context) -> None:
    """Rendering is synchronous; tells frame listeners (``fixedgl.frames``) a frame is done."""
    frames.frame_finished(ctx, "glFlush")


@entry_point(listable=False)
def glFinish(ctx: Context) -> None:
    frames.frame_finished(ctx, "glFinish")
