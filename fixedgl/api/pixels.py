"""Pixel rectangles: glPixelTransfer*, glPixelMap*, glGetPixelMap*, glPixelZoom, glBitmap,
glDrawPixels, glCopyPixels and glReadPixels (GL 2.1 sections 3.6, 3.7, 4.3).

Drawing commands place their fragments at the current raster position (glDrawPixels and
glCopyPixels at the position rounded to the nearest pixel, glBitmap at ``floor(position -
origin)``, as Mesa) and do nothing while it is invalid; in feedback mode they emit their token and
the raster position's vertex instead. Their data go through the pixel transfer operations
(:mod:`fixedgl.raster.pixels`) and their fragments through the per-fragment operations
(:mod:`fixedgl.raster.rectangles`). Format and type errors are Mesa's (see
:func:`fixedgl.raster.pixel_ops.format_type_error`).

glReadPixels returns what PyOpenGL returns by default: ``bytes`` for GL_UNSIGNED_BYTE
(``OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING``), otherwise a numpy array of shape
(width, height[, components]) holding the rows bottom first in C order (PyOpenGL's layout:
reshape to (height, width, components) for an image; packed types give one value per pixel).
Like PyOpenGL it sets GL_PACK_ALIGNMENT to 1 first when it makes the result, so rows are tightly
packed; into an ``array`` given it writes through the pack modes (row length, skips, alignment), as
GL writes through a pointer.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.api.framebuffer import framebuffer_of
from fixedgl.context import Context, current_context
from fixedgl.entry import entry_point
from fixedgl.errors import GLFailure, invalid_enum, invalid_operation, invalid_value
from fixedgl.pipeline.feedback import emit_feedback, feedback_vertices
from fixedgl.raster import pixels as pixel_ops
from fixedgl.raster import rectangles
from fixedgl.raster.pixel_state import (
    INDEX_MAPS,
    MAX_PIXEL_MAP_TABLE,
    PIXEL_MAP_SIZES,
    POWER_OF_TWO_MAPS,
)

__all__ = [
    "glBitmap", "glCopyPixels", "glDrawPixels", "glGetPixelMapfv", "glGetPixelMapuiv", "glGetPixelMapusv",
    "glPixelMapfv", "glPixelMapuiv", "glPixelMapusv", "glPixelTransferf", "glPixelTransferi",
    "glPixelZoom", "glReadPixels",
]

# glPixelTransfer's parameters: the PixelTransferState field, and the channel of a scale or bias.
PIXEL_TRANSFER: dict[int, tuple[str, int | None]] = {
    gl.GL_MAP_COLOR: ("map_color", None), gl.GL_MAP_STENCIL: ("map_stencil", None),
    gl.GL_INDEX_SHIFT: ("index_shift", None), gl.GL_INDEX_OFFSET: ("index_offset", None),
    gl.GL_RED_SCALE: ("scale", 0), gl.GL_GREEN_SCALE: ("scale", 1), gl.GL_BLUE_SCALE: ("scale", 2),
    gl.GL_ALPHA_SCALE: ("scale", 3), gl.GL_RED_BIAS: ("bias", 0), gl.GL_GREEN_BIAS: ("bias", 1),
    gl.GL_BLUE_BIAS: ("bias", 2), gl.GL_ALPHA_BIAS: ("bias", 3),
    gl.GL_DEPTH_SCALE: ("depth_scale", None), gl.GL_DEPTH_BIAS: ("depth_bias", None),
}
COPY_TYPES = (gl.GL_COLOR, gl.GL_DEPTH, gl.GL_STENCIL)
BITMAP_EPSILON = 1e-4  # Mesa nudges the bitmap origin before flooring it (SGI's conformance rule)


# --- glPixelTransfer, glPixelZoom ---------------------------------------------------------------

def _pixel_transfer(ctx: Context, call: str, pname: int, param: Any) -> None:
    value = convert.as_gl_float(convert.scalar(call, param))
    entry = PIXEL_TRANSFER.get(pname)
    if entry is None:
        raise invalid_enum(f"{call}: {pname!r} is not a pixel transfer parameter")
    field, channel = entry
    state = ctx.pixel_transfer
    if field in ("map_color", "map_stencil"):
        new: Any = value != 0.0
    elif field in ("index_shift", "index_offset"):
        new = int(value)  # (GLint) truncation, as Mesa
    elif channel is not None:
        values = list(getattr(state, field))
        values[channel] = value
        new = tuple(values)
    else:
        new = value
    ctx.pixel_transfer = replace(state, **{field: new})


@entry_point()
def glPixelTransferf(ctx: Context, pname: int, param: float) -> None:
    _pixel_transfer(ctx, "glPixelTransferf", pname, param)


@entry_point()
def glPixelTransferi(ctx: Context, pname: int, param: int) -> None:
    _pixel_transfer(ctx, "glPixelTransferi", pname, convert.integer("glPixelTransferi", param))


@entry_point()
def glPixelZoom(ctx: Context, xfactor: float, yfactor: float) -> None:
    zoom_x, zoom_y = (convert.as_gl_float(convert.scalar("glPixelZoom", v)) for v in (xfactor, yfactor))
    ctx.pixel_transfer = replace(ctx.pixel_transfer, zoom_x=zoom_x, zoom_y=zoom_y)


# --- pixel maps -------------------------------------------------------------------------------

def _set_pixel_map(ctx: Context, call: str, map: int, mapsize: Any, values: Any,
                   to_float: Callable[[np.ndarray], np.ndarray] | None) -> None:
    """Validate and store a map. ``to_float`` turns color-map integers into floats (None: floats)."""
    size = convert.integer(call, mapsize)
    if not 1 <= size <= MAX_PIXEL_MAP_TABLE:
        raise invalid_value(f"{call}: map size {size} is not in 1..{MAX_PIXEL_MAP_TABLE}")
    if map not in PIXEL_MAP_SIZES:
        raise invalid_enum(f"{call}: {map!r} is not a pixel map")
    # Mesa checks S_TO_S and I_TO_R..I_TO_A only (not I_TO_I, which the spec also names).
    if map in POWER_OF_TWO_MAPS - {gl.GL_PIXEL_MAP_I_TO_I} and size & (size - 1):
        raise invalid_value(f"{call}: the size of an index map must be a power of two, not {size}")
    raw = np.asarray(convert.vector(call, values, size), dtype=np.float64)
    if to_float is not None and map not in INDEX_MAPS:
        raw = to_float(raw)
    stored = raw.astype(np.float32).astype(np.float64)
    if map == gl.GL_PIXEL_MAP_S_TO_S:
        stored = np.where(stored >= 0, np.floor(stored + 0.5), np.ceil(stored - 0.5))  # roundf
    elif map != gl.GL_PIXEL_MAP_I_TO_I:
        stored = np.clip(stored, 0.0, 1.0)
    ctx.pixel_maps = ctx.pixel_maps.with_map(convert.named(map, PIXEL_MAP_SIZES), tuple(stored.tolist()))


@entry_point()
def glPixelMapfv(ctx: Context, map: int, mapsize: int, values: Any) -> None:
    _set_pixel_map(ctx, "glPixelMapfv", map, mapsize, values, None)


@entry_point()
def glPixelMapuiv(ctx: Context, map: int, mapsize: int, values: Any) -> None:
    _set_pixel_map(ctx, "glPixelMapuiv", map, mapsize, values, lambda v: v / 4294967295.0)


@entry_point()
def glPixelMapusv(ctx: Context, map: int, mapsize: int, values: Any) -> None:
    _set_pixel_map(ctx, "glPixelMapusv", map, mapsize, values, lambda v: v / 65535.0)


def _map_values(call: str, ctx: Context, map: int) -> np.ndarray:
    if map not in PIXEL_MAP_SIZES:
        raise invalid_enum(f"{call}: {map!r} is not a pixel map")
    return np.asarray(ctx.pixel_maps.get(map), dtype=np.float32)


def _returned(values: np.ndarray, out: Any) -> Any:
    """PyOpenGL's shapes: a scalar for one entry, an array for several (or ``out``, filled)."""
    if out is not None:
        np.asarray(out).reshape(-1)[:values.size] = values
        return out
    return values[0] if values.size == 1 else values


@entry_point(listable=False)
def glGetPixelMapfv(ctx: Context, map: int, values: Any = None) -> Any:
    return _returned(_map_values("glGetPixelMapfv", ctx, map), values)


@entry_point(listable=False)
def glGetPixelMapuiv(ctx: Context, map: int, values: Any = None) -> Any:
    """Color maps as FLOAT_TO_UINT (C's conversion through 64 bits); S_TO_S's float bits, as Mesa
    copies them."""
    stored = _map_values("glGetPixelMapuiv", ctx, map)
    if map == gl.GL_PIXEL_MAP_S_TO_S:
        return _returned(stored.view(np.uint32), values)
    with np.errstate(invalid="ignore"):  # beyond int64, as x86's conversion: INT64_MIN (low bits 0)
        wide = np.trunc(stored.astype(np.float64) * 4294967295.0).astype(np.int64)
    return _returned((wide & 0xFFFFFFFF).astype(np.uint32), values)


@entry_point(listable=False)
def glGetPixelMapusv(ctx: Context, map: int, values: Any = None) -> Any:
    stored = _map_values("glGetPixelMapusv", ctx, map).astype(np.float64)
    if map in INDEX_MAPS:
        result = np.trunc(np.clip(stored, 0.0, 65535.0))
    else:
        result = np.rint(np.clip(stored, 0.0, 1.0) * 65535.0)
    return _returned(result.astype(np.uint16), values)


# --- drawing ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class UnpackedImage:
    """Image data a display list holds: unpacked when the list is compiled, with the unpack
    modes of that moment (GL 2.1 section 5.4), as :func:`pixel_ops.unpack_groups` returns it."""

    groups: np.ndarray


def _groups(call: str, data: Any, width: int, height: int, format: int, type: int,
            ctx: Context) -> np.ndarray:
    if isinstance(data, UnpackedImage):
        return data.groups
    return pixel_ops.unpack_groups(call, data, width, height, format, type, ctx.pixel_store)


def _unpacked_when_valid(call: str, args: tuple[Any, ...], size_at: int, format: int, type: int,
                         data_at: int) -> tuple[Any, ...]:
    """``args`` with the image at ``data_at`` unpacked now, if the call can draw it (an erroring
    call keeps its arguments: its error is GL's when the list is executed)."""
    width, height = (convert.integer(call, v) for v in args[size_at:size_at + 2])
    data = args[data_at]
    if (width <= 0 or height <= 0 or data is None
            or pixel_ops.format_type_error(format, type) != gl.GL_NO_ERROR):
        return args
    groups = pixel_ops.unpack_groups(call, data, width, height, format, type, current_context().pixel_store)
    return (*args[:data_at], UnpackedImage(groups), *args[data_at + 1:])


def _record_bitmap(args: tuple[Any, ...]) -> tuple[Any, ...]:
    return _unpacked_when_valid("glBitmap", args, 0, gl.GL_COLOR_INDEX, gl.GL_BITMAP, 6)


def _record_draw_pixels(args: tuple[Any, ...]) -> tuple[Any, ...]:
    return _unpacked_when_valid("glDrawPixels", args, 0, args[2], args[3], 4)

def _check_size(call: str, width: int, height: int) -> None:
    if width < 0 or height < 0:
        raise invalid_value(f"{call}: negative size {width} x {height}")


def _check_format_type(call: str, format: int, type: int) -> None:
    code = pixel_ops.format_type_error(format, type)
    if code != gl.GL_NO_ERROR:
        raise GLFailure(code, f"{call}: format {format!r} and type {type!r} do not go together")


def _feedback(ctx: Context, token: int) -> None:
    """The raster position as a feedback vertex after ``token``."""
    raster = ctx.raster_position
    vertex = feedback_vertices(ctx, np.array([raster.position]), np.array([raster.color]),
                               np.array([raster.texture_coords]))
    emit_feedback(ctx, token, vertex)


def _rounded_position(ctx: Context) -> tuple[int, int]:
    """The raster position rounded to the nearest pixel, halves away from zero (C's lroundf)."""
    x, y = (int(np.sign(v) * np.floor(abs(v) + 0.5)) for v in ctx.raster_position.position[:2])
    return x, y


@entry_point(record=_record_bitmap)
def glBitmap(ctx: Context, width: int, height: int, xorig: float, yorig: float, xmove: float,
             ymove: float, bitmap: Any) -> None:
    """Draw ``bitmap`` (rows of bits, most significant first, through the unpack state) in the
    raster color where its bits are 1, then move the raster position by (xmove, ymove)."""
    call = "glBitmap"
    width, height = convert.integer(call, width), convert.integer(call, height)
    xorig, yorig, xmove, ymove = (convert.as_gl_float(convert.scalar(call, v))
                                  for v in (xorig, yorig, xmove, ymove))
    _check_size(call, width, height)
    raster = ctx.raster_position
    if not raster.valid or ctx.enabled[gl.GL_RASTERIZER_DISCARD]:
        return  # discarded: no feedback token, and the raster position stays (Mesa)
    if ctx.render_mode == gl.GL_RENDER and width and height and bitmap is not None:
        bits = _groups(call, bitmap, width, height, gl.GL_COLOR_INDEX, gl.GL_BITMAP, ctx)[..., 0]
        x, y = (int(np.floor(p + BITMAP_EPSILON - o)) for p, o in zip(raster.position[:2], (xorig, yorig)))
        rectangles.draw_bitmap(ctx, x, y, bits, raster.color, raster.position[2])
    elif ctx.render_mode == gl.GL_FEEDBACK:
        _feedback(ctx, gl.GL_BITMAP_TOKEN)
    x, y, z, w = raster.position
    position = (convert.as_gl_float(x + xmove), convert.as_gl_float(y + ymove), z, w)
    ctx.raster_position = replace(ctx.raster_position, position=position)


def _draw_groups(ctx: Context, x: int, y: int, groups: np.ndarray, format: int, type: int) -> None:
    """Unpacked ``groups`` of ``format`` through pixel transfer, drawn at window (x, y)."""
    transfer, maps, raster = ctx.pixel_transfer, ctx.pixel_maps, ctx.raster_position
    zoom = (transfer.zoom_x, transfer.zoom_y)
    if format == gl.GL_STENCIL_INDEX:
        stencil = pixel_ops.transfer_stencil(np.rint(groups[..., 0]), transfer, maps)
        rectangles.draw_stencils(ctx, x, y, stencil, zoom)
    elif format == gl.GL_DEPTH_COMPONENT:
        depth = pixel_ops.transfer_depth(pixel_ops.groups_to_unit(groups, type)[..., 0], transfer)
        rectangles.draw_depths(ctx, x, y, depth, raster.color, zoom)
    else:
        if format == gl.GL_COLOR_INDEX:
            rgba = pixel_ops.index_to_rgba(np.rint(groups[..., 0]), transfer, maps)
        else:
            unit = pixel_ops.groups_to_unit(groups, type)
            rgba = pixel_ops.to_rgba(pixel_ops.FORMATS[format], unit)
            rgba = pixel_ops.transfer_color(rgba, transfer, maps)
        rectangles.draw_colors(ctx, x, y, raster.position[2], rgba, zoom)


@entry_point(record=_record_draw_pixels)
def glDrawPixels(ctx: Context, width: int, height: int, format: int, type: int, pixels: Any) -> None:
    """Draw a client image at the raster position (rounded), through pixel transfer and zoom."""
    call = "glDrawPixels"
    width, height = convert.integer(call, width), convert.integer(call, height)
    _check_size(call, width, height)
    _check_format_type(call, format, type)
    if not ctx.raster_position.valid or ctx.enabled[gl.GL_RASTERIZER_DISCARD]:
        return  # discarded: no feedback token either (Mesa)
    if ctx.render_mode == gl.GL_FEEDBACK:
        _feedback(ctx, gl.GL_DRAW_PIXEL_TOKEN)
        return
    if ctx.render_mode != gl.GL_RENDER or width == 0 or height == 0 or pixels is None:
        return
    groups = _groups(call, pixels, width, height, format, type, ctx)
    _draw_groups(ctx, *_rounded_position(ctx), groups, format, type)


@entry_point()
def glCopyPixels(ctx: Context, x: int, y: int, width: int, height: int, type: int) -> None:
    """Copy a block of the framebuffer to the raster position (rounded), through pixel transfer
    and zoom: colors, depths (colored with the raster color) or stencil indices."""
    call = "glCopyPixels"
    x, y, width, height = (convert.integer(call, v) for v in (x, y, width, height))
    _check_size(call, width, height)
    if type not in COPY_TYPES:
        raise invalid_enum(f"{call}: {type!r} is not GL_COLOR, GL_DEPTH or GL_STENCIL")
    if not ctx.raster_position.valid or width == 0 or height == 0 or ctx.enabled[gl.GL_RASTERIZER_DISCARD]:
        return  # discarded: no feedback token either (Mesa)
    if ctx.render_mode == gl.GL_FEEDBACK:
        _feedback(ctx, gl.GL_COPY_PIXEL_TOKEN)
        return
    if ctx.render_mode != gl.GL_RENDER:
        return
    framebuffer = framebuffer_of(ctx)
    transfer, maps, raster = ctx.pixel_transfer, ctx.pixel_maps, ctx.raster_position
    zoom = (transfer.zoom_x, transfer.zoom_y)
    destination = _rounded_position(ctx)
    if type == gl.GL_COLOR:
        rgba = pixel_ops.transfer_color(framebuffer.read_color(x, y, width, height) / 255.0, transfer, maps)
        rectangles.draw_colors(ctx, *destination, raster.position[2], rgba, zoom, textured=False)
    elif type == gl.GL_DEPTH:
        depth = pixel_ops.transfer_depth(framebuffer.read_depth(x, y, width, height), transfer)
        rectangles.draw_depths(ctx, *destination, depth, raster.color, zoom)
    else:
        stencil = pixel_ops.transfer_stencil(framebuffer.read_stencil(x, y, width, height), transfer, maps)
        rectangles.draw_stencils(ctx, *destination, stencil, zoom)


# --- glReadPixels -----------------------------------------------------------------------------

def glReadPixels(x: int, y: int, width: int, height: int, format: int, type: int, array: Any = None,
                 outputType: Any = bytes) -> Any:
    """Read a block of the framebuffer, in PyOpenGL's return conventions (see the module doc):
    ``array`` receives the data when given; ``outputType=bytes`` (the default) gives bytes for
    GL_UNSIGNED_BYTE, anything else an array."""
    return _read_pixels(x, y, width, height, format, type, array, outputType)


def _read_data(ctx: Context, x: int, y: int, width: int, height: int, format: int, type: int) -> np.ndarray:
    """The block as client values: (h, w, components), (h, w) for packed types, (h, bytes) rows
    for GL_BITMAP."""
    framebuffer = framebuffer_of(ctx)
    transfer, maps = ctx.pixel_transfer, ctx.pixel_maps
    if format == gl.GL_DEPTH_COMPONENT:
        return pixel_ops.pack_depth(framebuffer.read_depth24(x, y, width, height), type, transfer)
    if format == gl.GL_STENCIL_INDEX:
        stencil = pixel_ops.transfer_stencil(framebuffer.read_stencil(x, y, width, height), transfer, maps)
        return pixel_ops.pack_index(stencil, type)
    return pixel_ops.pack_color(framebuffer.read_color(x, y, width, height), format, type, transfer, maps)


@entry_point(listable=False)
def _read_pixels(ctx: Context, x: int, y: int, width: int, height: int, format: int, type: int,
                 array: Any, outputType: Any) -> Any:
    call = "glReadPixels"
    x, y, width, height = (convert.integer(call, v) for v in (x, y, width, height))
    _check_size(call, width, height)
    _check_format_type(call, format, type)
    if format == gl.GL_COLOR_INDEX:
        raise invalid_operation(f"{call}: an RGBA framebuffer has no color indices")
    if format in pixel_ops.FORMATS and ctx.read_buffer == gl.GL_NONE:
        raise invalid_operation(f"{call}: the read buffer is GL_NONE")
    data = _read_data(ctx, x, y, width, height, format, type)
    if array is not None and type != gl.GL_BITMAP:
        pixel_ops.pack_into(call, data, ctx.pixel_store, array)
        return array
    if array is not None:  # bitmap rows, tightly packed
        target = np.asarray(array).reshape(-1).view(np.uint8)
        if target.size < data.size:
            raise ValueError(f"{call}: the array holds {target.size} bytes, {data.size} needed")
        target[:data.size] = data.reshape(-1)
        return array
    ctx.pixel_store = replace(ctx.pixel_store, pack_alignment=1)  # as PyOpenGL's SetupPixelRead
    if type == gl.GL_BITMAP:  # PyOpenGL's array has a byte per pixel; GL fills the first bytes
        result = np.zeros(width * height, dtype=np.uint8)
        result[:data.size] = data.reshape(-1)
        return result.reshape(width, height)
    components = 1 if data.ndim == 2 else data.shape[-1]
    shape = (width, height, components) if components > 1 else (width, height)
    result = np.ascontiguousarray(data).reshape(shape)
    if outputType is bytes and type == gl.GL_UNSIGNED_BYTE:
        return result.tobytes()
    return result


_read_pixels.__name__ = _read_pixels.__qualname__ = "glReadPixels"  # as errors name it


# --- queries ----------------------------------------------------------------------------------

QUERIES: dict[int, tuple[Callable[[Context], Any], str]] = {
    gl.GL_MAP_COLOR: (lambda c: c.pixel_transfer.map_color, "exact"),
    gl.GL_MAP_STENCIL: (lambda c: c.pixel_transfer.map_stencil, "exact"),
    gl.GL_INDEX_SHIFT: (lambda c: c.pixel_transfer.index_shift, "exact"),
    gl.GL_INDEX_OFFSET: (lambda c: c.pixel_transfer.index_offset, "exact"),
    gl.GL_DEPTH_SCALE: (lambda c: c.pixel_transfer.depth_scale, "rounded"),
    gl.GL_DEPTH_BIAS: (lambda c: c.pixel_transfer.depth_bias, "rounded"),
    gl.GL_ZOOM_X: (lambda c: c.pixel_transfer.zoom_x, "rounded"),
    gl.GL_ZOOM_Y: (lambda c: c.pixel_transfer.zoom_y, "rounded"),
    gl.GL_MAX_PIXEL_MAP_TABLE: (lambda c: MAX_PIXEL_MAP_TABLE, "exact"),
    **{pname: ((lambda c, field=field, channel=channel: getattr(c.pixel_transfer, field)[channel]), "rounded")
       for pname, (field, channel) in PIXEL_TRANSFER.items() if channel is not None},
    **{size: ((lambda c, name=name: len(c.pixel_maps.get(name))), "exact")
       for name, size in PIXEL_MAP_SIZES.items()},
}
