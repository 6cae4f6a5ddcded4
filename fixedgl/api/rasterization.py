"""Rasterization state: glPolygonOffset, glLineStipple, glPolygonStipple / glGetPolygonStipple and
glPointParameter{f,i}[v] (GL 2.1 sections 3.4-3.5 and 3.6.4).

All of it is kept, validated, queryable, saved by GL_POLYGON_BIT, GL_LINE_BIT,
GL_POLYGON_STIPPLE_BIT and GL_POINT_BIT. Polygon offset is drawn (:mod:`fixedgl.raster.offset`);
the rest is state only: the rasterizers do not yet stipple lines or polygons, or attenuate points.

The polygon stipple is a 32 x 32 bitmap read as glDrawPixels reads GL_COLOR_INDEX / GL_BITMAP data:
through the unpack modes (alignment, row length, skipped rows and pixels) when glPolygonStipple
is called, so a display list holds the pattern as it was unpacked at compile time, and written
back through the pack modes by glGetPolygonStipple, which returns a uint8 array as PyOpenGL does.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.context import Context, current_context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum, invalid_value
from fixedgl.raster.state import PixelStoreState

__all__ = ["glGetPolygonStipple", "glLineStipple", "glPointParameterf", "glPointParameterfv",
           "glPointParameteri", "glPointParameteriv", "glPolygonOffset", "glPolygonStipple"]

STIPPLE_SIZE = 32
MAX_STIPPLE_REPEAT = 256
SPRITE_ORIGINS = (gl.GL_LOWER_LEFT, gl.GL_UPPER_LEFT)
# glPointParameter's pnames: the PointState field, and how many values the vector forms read.
POINT_PARAMETERS = {
    gl.GL_POINT_SIZE_MIN: ("size_min", 1),
    gl.GL_POINT_SIZE_MAX: ("size_max", 1),
    gl.GL_POINT_FADE_THRESHOLD_SIZE: ("fade_threshold", 1),
    gl.GL_POINT_DISTANCE_ATTENUATION: ("distance_attenuation", 3),
    gl.GL_POINT_SPRITE_COORD_ORIGIN: ("sprite_coord_origin", 1),
}
NON_NEGATIVE = ("size_min", "size_max", "fade_threshold")


@entry_point()
def glPolygonOffset(ctx: Context, factor: float, units: float) -> None:
    ctx.polygon = replace(ctx.polygon, offset_factor=convert.scalar("glPolygonOffset", factor),
                          offset_units=convert.scalar("glPolygonOffset", units))


@entry_point()
def glLineStipple(ctx: Context, factor: int, pattern: int) -> None:
    """The repeat factor, clamped to [1, 256], and the 16-bit pattern (a GLushort)."""
    repeat = min(max(convert.integer("glLineStipple", factor), 1), MAX_STIPPLE_REPEAT)
    ctx.line = replace(ctx.line, stipple_repeat=repeat,
                       stipple_pattern=convert.integer("glLineStipple", pattern) & 0xFFFF)


# --- glPointParameter ----------------------------------------------------------------------------

def _point_parameter(ctx: Context, call: str, pname: int, values: tuple[float, ...]) -> None:
    entry = POINT_PARAMETERS.get(pname)
    if entry is None:
        raise invalid_enum(f"{call}: {pname!r} is not a point parameter")
    field, count = entry
    value: Any = values[0]
    if field in NON_NEGATIVE and convert.as_gl_float(value) < 0:
        raise invalid_value(f"{call}: {field} must not be negative, got {value}")
    if field == "sprite_coord_origin":
        origin = convert.enum_from_float(value)
        if origin not in SPRITE_ORIGINS:
            raise invalid_value(f"{call}: {value!r} is not GL_LOWER_LEFT or GL_UPPER_LEFT")
        value = convert.named(origin, SPRITE_ORIGINS)
    elif count > 1:
        value = tuple(values[:count])
    ctx.point = replace(ctx.point, **{field: value})


def _count(pname: int) -> int:
    return POINT_PARAMETERS.get(pname, ("", 1))[1]


def _padded(value: float) -> tuple[float, float, float]:
    """The scalar forms pass one value; like Mesa, the others are zero."""
    return (value, 0.0, 0.0)


@entry_point()
def glPointParameterf(ctx: Context, pname: int, param: float) -> None:
    _point_parameter(ctx, "glPointParameterf", pname, _padded(convert.scalar("glPointParameterf", param)))


@entry_point()
def glPointParameteri(ctx: Context, pname: int, param: int) -> None:
    _point_parameter(ctx, "glPointParameteri", pname,
                     _padded(float(convert.integer("glPointParameteri", param))))


@entry_point()
def glPointParameterfv(ctx: Context, pname: int, params: Any) -> None:
    values = convert.vector("glPointParameterfv", params, _count(pname))
    _point_parameter(ctx, "glPointParameterfv", pname, values + (0.0,) * (3 - len(values)))


@entry_point()
def glPointParameteriv(ctx: Context, pname: int, params: Any) -> None:
    values = tuple(float(int(v)) for v in convert.vector("glPointParameteriv", params, _count(pname)))
    _point_parameter(ctx, "glPointParameteriv", pname, values + (0.0,) * (3 - len(values)))


# --- the polygon stipple -----------------------------------------------------------------------------

def _bitmap_layout(store: PixelStoreState, prefix: str) -> tuple[int, int, int]:
    """(bytes per row, byte offset of the first row, bit offset in each row) of a 32 x 32 bitmap
    under the pack or unpack modes (GL 2.1 section 3.6.4 for GL_BITMAP data)."""
    alignment = getattr(store, f"{prefix}_alignment")
    row_bits = getattr(store, f"{prefix}_row_length") or STIPPLE_SIZE
    stride = alignment * -(-row_bits // (8 * alignment))
    return stride, stride * getattr(store, f"{prefix}_skip_rows"), getattr(store, f"{prefix}_skip_pixels")


def _bit_positions(store: PixelStoreState, prefix: str) -> np.ndarray:
    """(32, 32) absolute bit index of each stipple pixel in the client's data (row, column)."""
    stride, first, skip = _bitmap_layout(store, prefix)
    rows = np.arange(STIPPLE_SIZE)[:, None]
    columns = np.arange(STIPPLE_SIZE)[None, :]
    return (first + rows * stride) * 8 + skip + columns


def unpack_stipple(data: Any, store: PixelStoreState) -> tuple[int, ...]:
    """The pattern in ``data`` (bytes, or a sequence or array of byte values) as 32 row words."""
    if isinstance(data, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(data), dtype=np.uint8)
    else:
        array = convert.numeric_array("glPolygonStipple", data, "bytes of a 32 x 32 bitmap").reshape(-1)
        raw = array.astype(np.uint8)
    positions = _bit_positions(store, "unpack")
    needed = int(positions.max()) // 8 + 1
    if raw.size < needed:
        raise ValueError(f"glPolygonStipple: the pattern needs {needed} bytes with these unpack modes, "
                         f"got {raw.size}")
    bits = (raw[positions // 8] >> (7 - positions % 8)) & 1
    weights = 1 << np.arange(STIPPLE_SIZE - 1, -1, -1, dtype=np.uint64)
    return tuple(int(v) for v in (bits.astype(np.uint64) * weights).sum(axis=1))


@dataclass(frozen=True)
class UnpackedStipple:
    """A pattern already unpacked, as a display list holds it."""

    rows: tuple[int, ...]


def _unpack_now(args: tuple[Any, ...]) -> tuple[Any, ...]:
    """What a display list keeps of glPolygonStipple: the pattern unpacked at compile time."""
    return (UnpackedStipple(unpack_stipple(args[0], current_context().pixel_store)),)


@entry_point(record=_unpack_now)
def glPolygonStipple(ctx: Context, mask: Any) -> None:
    """Set the polygon stipple from ``mask``, unpacked with the current unpack modes."""
    rows = mask.rows if isinstance(mask, UnpackedStipple) else unpack_stipple(mask, ctx.pixel_store)
    ctx.polygon_stipple = replace(ctx.polygon_stipple, rows=rows)


@entry_point(listable=False)
def glGetPolygonStipple(ctx: Context, mask: Any = None) -> Any:
    """The pattern as uint8 bytes written through the pack modes (128 bytes with the defaults);
    as in PyOpenGL, into ``mask`` (an array, returned) when one is passed."""
    positions = _bit_positions(ctx.pixel_store, "pack")
    out = np.zeros(int(positions.max()) // 8 + 1, dtype=np.uint8)
    target = None
    if mask is not None:
        target = np.asarray(mask).reshape(-1)
        if target.size < out.size:
            raise ValueError(f"glGetPolygonStipple: the array holds {target.size} bytes, {out.size} needed")
    rows = np.array(ctx.polygon_stipple.rows, dtype=np.uint64)[:, None]
    bits = (rows >> np.arange(STIPPLE_SIZE - 1, -1, -1, dtype=np.uint64)[None, :]) & np.uint64(1)
    np.bitwise_or.at(out, (positions // 8).reshape(-1),
                     (bits.reshape(-1).astype(np.uint8) << (7 - positions % 8).reshape(-1).astype(np.uint8)))
    if target is None:
        return out
    target[:out.size] = out
    return mask


QUERIES = {
    gl.GL_POLYGON_OFFSET_FACTOR: (lambda c: c.polygon.offset_factor, "rounded"),
    gl.GL_POLYGON_OFFSET_UNITS: (lambda c: c.polygon.offset_units, "rounded"),
    gl.GL_LINE_STIPPLE_PATTERN: (lambda c: c.line.stipple_pattern, "exact"),
    gl.GL_LINE_STIPPLE_REPEAT: (lambda c: c.line.stipple_repeat, "exact"),
    gl.GL_POINT_SIZE_MIN: (lambda c: c.point.size_min, "rounded"),
    gl.GL_POINT_SIZE_MAX: (lambda c: c.point.size_max, "rounded"),
    gl.GL_POINT_FADE_THRESHOLD_SIZE: (lambda c: c.point.fade_threshold, "rounded"),
    gl.GL_POINT_DISTANCE_ATTENUATION: (lambda c: c.point.distance_attenuation, "rounded"),
    gl.GL_POINT_SPRITE_COORD_ORIGIN: (lambda c: c.point.sprite_coord_origin, "exact"),
}
